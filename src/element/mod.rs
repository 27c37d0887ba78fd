//! Element matrices. Kernels take node coordinates and return small fixed-size
//! matrices; assembly scatters them.

pub mod tet4;
pub mod tri3;
