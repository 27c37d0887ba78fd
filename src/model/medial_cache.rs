//! A fold's medial displacements at one state, kept until the state changes.
//!
//! A reduced fold finds its medial (U, V) displacements by a dense product Ψ_m q
//! (34 × 74 at the default 2D fold). Within one time step the blow-up check, the
//! flow of the outputs, their contact coordinates and the probe all ask for them at
//! the same u_{n+1}: the product is made once, and made again only when u differs
//! in any bit. A full-order fold reads them straight from u (a gather, cheaper than
//! the comparison), so nothing is kept for it.

use super::fold::Fold;
use crate::solver::same_bits;

#[derive(Debug, Clone, Default)]
pub struct MedialCache {
    /// The coordinates `d` is for (empty: nothing kept).
    u: Vec<f64>,
    /// Medial (U, V) displacements, node-major [m].
    d: Vec<f64>,
}

impl MedialCache {
    /// The medial displacements of `fold` at `u`.
    pub fn at(&mut self, fold: &Fold, u: &[f64]) -> &[f64] {
        let keep = fold.reduced_basis().is_some();
        if !(keep && self.holds(u)) {
            fold.medial_displacements(u, &mut self.d);
            self.u.clear();
            if keep {
                self.u.extend_from_slice(u);
            }
        }
        &self.d
    }

    /// Whether the kept displacements are those at `u` (to the bit).
    pub fn holds(&self, u: &[f64]) -> bool {
        !self.u.is_empty() && same_bits(u, &self.u)
    }

    /// The displacements last found (by `at`).
    pub fn last(&self) -> &[f64] {
        &self.d
    }

    /// Takes over `other`'s displacements and the state they are for (the mirrored
    /// twin of a symmetric pair, whose u is the other's to the bit).
    pub fn copy_from(&mut self, other: &MedialCache) {
        self.u.clone_from(&other.u);
        self.d.clone_from(&other.d);
    }
}
