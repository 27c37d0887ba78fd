//! The vocal-fold model: parameters, one fold, the coupled pair, and a
//! simulation run addressed by value reference.

pub mod basis_cache;
pub mod exchange;
pub mod fold;
pub mod large_strain;
pub mod medial_cache;
pub mod onset;
pub mod pair;
pub mod params;
pub mod reduction;
pub mod simulation;
pub mod snapshot_bytes;
pub mod tension;

pub use pair::{Inputs, ModelError, Outputs, PairState, VocalFoldPair};
pub use params::{Parameters, LEFT, RIGHT};
pub use simulation::{Simulation, Snapshot};
