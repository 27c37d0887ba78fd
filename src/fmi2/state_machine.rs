//! The FMI 2.0 call-order state machine (Co-Simulation and Model Exchange), as a table: each
//! function has the set of states in which it may be called (cf. the masks of
//! modelica/Reference-FMUs). One check at the top of every entry point.

/// Instance states, one bit each.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
    Fatal = 1 << 6,
    /// Model Exchange only: event mode and continuous-time mode.
    EventMode = 1 << 7,
    ContinuousTimeMode = 1 << 8,
}

const INST: u32 = State::Instantiated as u32;
const INIT: u32 = State::InitializationMode as u32;
const DONE: u32 = State::StepComplete as u32;
const FAIL: u32 = State::StepFailed as u32;
const TERM: u32 = State::Terminated as u32;
const ERR: u32 = State::Error as u32;
const FATAL: u32 = State::Fatal as u32;
const EVENT: u32 = State::EventMode as u32;
const CONT: u32 = State::ContinuousTimeMode as u32;
const ALL_BUT_FATAL: u32 = INST | INIT | DONE | FAIL | TERM | ERR | EVENT | CONT;

/// The functions whose legality depends on the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    FreeInstance,
    Get,
    Set,
    FmuState,
    DirectionalDerivative,
    DoStep,
    CancelStep,
    Status,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi2GetDerivatives, fmi2GetEventIndicators, fmi2GetContinuousStates.
    GetContinuous,
    GetNominals,
}

impl Call {
    pub fn allowed(self) -> u32 {
        match self {
            Call::SetDebugLogging => ALL_BUT_FATAL,
            Call::SetupExperiment | Call::EnterInitializationMode => INST,
            Call::ExitInitializationMode => INIT,
            Call::Terminate => DONE | FAIL | EVENT | CONT,
            Call::Reset => ALL_BUT_FATAL,
            Call::FreeInstance => ALL_BUT_FATAL | FATAL,
            Call::Get => INIT | DONE | FAIL | TERM | ERR | EVENT | CONT,
            Call::Set => INST | INIT | DONE | EVENT | CONT,
            Call::FmuState => ALL_BUT_FATAL,
            Call::DirectionalDerivative => INIT | DONE | FAIL | TERM | ERR | EVENT | CONT,
            Call::DoStep => DONE,
            Call::CancelStep => DONE | FAIL,
            Call::Status => DONE | FAIL | TERM,
            Call::SetRealInputDerivatives => INST | INIT | DONE,
            Call::GetRealOutputDerivatives => DONE | FAIL | TERM | ERR,
            // Model Exchange (a CS instance is never in EVENT or CONT, an ME one never in DONE).
            Call::EnterEventMode => EVENT | CONT,
            Call::NewDiscreteStates => EVENT,
            Call::EnterContinuousTimeMode => EVENT,
            Call::CompletedIntegratorStep => CONT,
            Call::SetTime => EVENT | CONT,
            Call::SetContinuousStates => CONT,
            Call::GetContinuous => INIT | EVENT | CONT | TERM | ERR,
            Call::GetNominals => INST | EVENT | CONT | TERM | ERR,
        }
    }

    pub fn is_allowed_in(self, s: State) -> bool {
        self.allowed() & s as u32 != 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_co_simulation_sequence_is_legal_and_its_violations_are_not() {
        use State::*;
        assert!(Call::SetupExperiment.is_allowed_in(Instantiated));
        assert!(Call::ExitInitializationMode.is_allowed_in(InitializationMode));
        assert!(Call::DoStep.is_allowed_in(StepComplete));
        assert!(!Call::DoStep.is_allowed_in(Instantiated));
        assert!(!Call::DoStep.is_allowed_in(InitializationMode));
        assert!(!Call::DoStep.is_allowed_in(Error));
        assert!(!Call::Get.is_allowed_in(Instantiated) && Call::Get.is_allowed_in(Error));
        assert!(!Call::Set.is_allowed_in(Terminated));
        assert!(Call::Reset.is_allowed_in(Error) && !Call::Reset.is_allowed_in(Fatal));
        assert!(Call::FreeInstance.is_allowed_in(Fatal));
    }

    #[test]
    fn the_model_exchange_sequence_is_legal_and_its_violations_are_not() {
        use State::*;
        assert!(Call::NewDiscreteStates.is_allowed_in(EventMode));
        assert!(Call::EnterContinuousTimeMode.is_allowed_in(EventMode));
        assert!(Call::SetContinuousStates.is_allowed_in(ContinuousTimeMode));
        assert!(!Call::SetContinuousStates.is_allowed_in(EventMode));
        assert!(!Call::CompletedIntegratorStep.is_allowed_in(EventMode));
        assert!(!Call::DoStep.is_allowed_in(ContinuousTimeMode));
        assert!(!Call::SetTime.is_allowed_in(StepComplete));
        assert!(Call::Terminate.is_allowed_in(ContinuousTimeMode));
        assert!(Call::GetNominals.is_allowed_in(Instantiated));
        assert!(!Call::GetContinuous.is_allowed_in(Instantiated));
    }
}
