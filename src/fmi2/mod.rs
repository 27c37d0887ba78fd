//! The FMI 2.0 C interface: the only module with `unsafe`. It is thin: C types,
//! the call-order state machine (Co-Simulation and Model Exchange), the logger,
//! resource-URI parsing, the byte form of FMU states, an instance that forwards
//! to the model behind the `FmuModel` trait, and the 44 exported functions.

pub mod exports;
pub mod instance;
pub mod logger;
pub mod model;
pub mod serialized_state;
pub mod state_machine;
pub mod types;
pub mod uri;
