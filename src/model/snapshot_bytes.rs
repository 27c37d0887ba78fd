//! A simulation's FMU state as bytes (fmi2SerializeFMUstate) and back.
//!
//! The parameters are stored by value reference, not as the in-memory struct,
//! and read back through the same setters the FMI layer uses: a stored state
//! passes every range check a master's values pass, and a state written by an
//! older build still reads if its variables exist. The integrator history is
//! stored as it is (f64 bit patterns, so a restored run continues bit for bit);
//! whether it fits the model is checked when it is restored (`restore`).
//! The envelope (format version, model GUID, checksum) is the FMI layer's.

use super::pair::{Inputs, Outputs, PairState};
use super::params::Parameters;
use super::simulation::Snapshot;
use crate::model_description::{Causality, VarType, VARIABLES};
use serde::{Deserialize, Serialize};

#[derive(Serialize, Deserialize)]
struct Stored {
    reals: Vec<(u32, f64)>,
    integers: Vec<(u32, i32)>,
    booleans: Vec<(u32, bool)>,
    strings: Vec<(u32, String)>,
    inputs: Inputs,
    start_time: f64,
    initialized: bool,
    state: Option<(PairState, Outputs)>,
}

/// The FMU's parameters (fixed and tunable), in XML order.
fn parameters() -> impl Iterator<Item = &'static crate::model_description::Variable> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
}

impl Snapshot {
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut p = self.params.clone();
        let mut stored = Stored {
            reals: Vec::new(),
            integers: Vec::new(),
            booleans: Vec::new(),
            strings: Vec::new(),
            inputs: self.inputs,
            start_time: self.start_time,
            initialized: self.initialized,
            state: self.state.clone(),
        };
        for v in parameters() {
            match v.ty {
                VarType::Real => stored.reals.extend(p.get_real(v.vr).map(|x| (v.vr, x))),
                VarType::Integer => stored
                    .integers
                    .extend(p.get_integer(v.vr).map(|x| (v.vr, x))),
                VarType::Boolean => stored.booleans.extend(p.get_bool(v.vr).map(|x| (v.vr, x))),
                VarType::String => stored
                    .strings
                    .extend(p.get_string(v.vr).map(|x| (v.vr, x.to_string()))),
            }
        }
        postcard::to_stdvec(&stored).expect("plain data always serializes")
    }

    /// Reads what `to_bytes` wrote; every parameter is checked as a master's value is.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let s: Stored = postcard::from_bytes(bytes)
            .map_err(|e| format!("the stored simulation does not decode: {e}"))?;
        let mut params = Parameters::default();
        let named = |vr: u32, ty: VarType| {
            crate::model_description::find(vr, ty)
                .map_or(format!("value reference {vr}"), |v| v.name.to_string())
        };
        let stored_err = |vr: u32, ty: VarType, e: super::params::ParamError| {
            format!("stored parameter {}: {}", named(vr, ty), e.0)
        };
        for &(vr, x) in &s.reals {
            params
                .set_real(vr, x)
                .map_err(|e| stored_err(vr, VarType::Real, e))?;
        }
        for &(vr, x) in &s.integers {
            params
                .set_integer(vr, x)
                .map_err(|e| stored_err(vr, VarType::Integer, e))?;
        }
        for &(vr, x) in &s.booleans {
            params
                .set_bool(vr, x)
                .map_err(|e| stored_err(vr, VarType::Boolean, e))?;
        }
        for (vr, x) in &s.strings {
            params
                .set_string(*vr, x)
                .map_err(|e| stored_err(*vr, VarType::String, e))?;
        }
        params
            .validate()
            .map_err(|e| format!("stored parameters: {}", e.0))?;
        let inputs = [
            s.inputs.p_sub,
            s.inputs.p_supra,
            s.inputs.wave_sub_in,
            s.inputs.wave_supra_in,
        ];
        if !(s.start_time.is_finite() && inputs.iter().all(|x| x.is_finite())) {
            return Err("the stored start time or inputs are not finite".into());
        }
        Ok(Snapshot {
            params,
            inputs: s.inputs,
            start_time: s.start_time,
            initialized: s.initialized,
            state: s.state,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Simulation;
    use crate::model_description::vr;

    #[test]
    fn a_snapshot_survives_bytes_bit_for_bit() {
        let mut sim = Simulation::new(None);
        sim.set_real(vr::P_SUB, 800.0).unwrap();
        sim.set_real(vr::ELONGATION, 0.05).unwrap();
        sim.initialize().unwrap();
        sim.do_step(2e-3).unwrap();
        let snap = sim.snapshot();
        let back = Snapshot::from_bytes(&snap.to_bytes()).unwrap();
        assert!(back.params == snap.params && back.inputs == snap.inputs);
        assert!(back.state == snap.state && back.initialized && back.start_time == snap.start_time);
    }

    #[test]
    fn an_out_of_range_stored_parameter_is_refused_by_name() {
        let snap = Simulation::new(None).snapshot();
        let mut stored: Stored = postcard::from_bytes(&snap.to_bytes()).unwrap();
        let slot = stored
            .reals
            .iter_mut()
            .find(|(r, _)| *r == vr::ELONGATION)
            .unwrap();
        slot.1 = 7.0;
        let e = Snapshot::from_bytes(&postcard::to_stdvec(&stored).unwrap())
            .err()
            .unwrap();
        assert!(e.contains("elongation"), "{e}");
    }

    #[test]
    fn truncated_bytes_are_refused() {
        let bytes = Simulation::new(None).snapshot().to_bytes();
        for n in [0, 1, bytes.len() / 2, bytes.len() - 1] {
            assert!(Snapshot::from_bytes(&bytes[..n]).is_err(), "{n} bytes");
        }
    }
}

#[cfg(test)]
mod restore_tests {
    use crate::model::{Simulation, Snapshot};
    use crate::model_description::vr;

    #[test]
    fn a_state_that_does_not_fit_the_model_is_refused_and_nothing_changes() {
        let mut sim = Simulation::new(None);
        sim.set_real(vr::P_SUB, 800.0).unwrap();
        sim.initialize().unwrap();
        sim.do_step(1e-3).unwrap();
        let good = sim.snapshot();
        let mut bad = good.clone();
        let (state, _) = bad.state.as_mut().unwrap();
        state.folds[1].v.pop();
        let mut other = Simulation::new(None);
        other.initialize().unwrap();
        let before = other.snapshot();
        let e = other
            .restore(&Snapshot::from_bytes(&bad.to_bytes()).unwrap())
            .unwrap_err();
        assert!(e.to_string().contains("right v"), "{e}");
        let after = other.snapshot();
        assert!(after.params == before.params && after.state == before.state);
        assert!(after.inputs == before.inputs && after.initialized);
        other
            .restore(&Snapshot::from_bytes(&good.to_bytes()).unwrap())
            .unwrap();
        assert!(other.snapshot().state == good.state);
    }
}
