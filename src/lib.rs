//! VocalFold: a finite-element model of the human vocal folds exported as an
//! FMI 2.0 Co-Simulation FMU. The data flow, top to bottom:
//!
//! geometry (layer profile) → mesh (triangles, node sets) → material (D) →
//! element (tri3) → assembly (sparse K, M) → solver (Cholesky, Newmark) +
//! flow (Bernoulli) + contact → model (pair of folds, simulation) → fmi2 (C ABI)
//! → packaging (`vocalfold package`).

pub mod assembly;
pub mod cli;
pub mod contact;
pub mod element;
pub mod flow;
pub mod fmi2;
pub mod geometry;
pub mod material;
pub mod mesh;
pub mod modal;
pub mod model;
pub mod model_description;
pub mod package;
pub mod solver;
