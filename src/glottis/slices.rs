//! Coronal slices of the glottis along the fold length z. Each slice is a
//! channel of width w_j whose walls are the medial surfaces at z_j; the section
//! model's displacement there is s_j = φ(z_j) times its mid-length value
//! (φ = sin(πz/L) for a fold fixed at both ends). A 2D section's flow, forces
//! and contact are the sums over its slices (Kantorovich projection); a 3D
//! fold's slices are its node planes.

use std::f64::consts::PI;

/// Slices of equal width, z-symmetric pairs merged: slice j stands for the two
/// slices at z_j and L − z_j (same shape value), with twice the width.
#[derive(Debug, Clone, PartialEq)]
pub struct Slices {
    /// z of each slice's centre [m] (the lower one of each symmetric pair).
    pub z: Vec<f64>,
    /// Total z-width each slice stands for [m]; Σ w = L.
    pub width: Vec<f64>,
    /// The section's shape function at the slice, sin(π z/L) [-].
    pub shape: Vec<f64>,
    /// Fold length L [m].
    pub length: f64,
    /// The slice nearest mid-length (where the probe and `x_sep` are reported).
    pub middle: usize,
}

impl Slices {
    /// `n` (even) equal slices of a fold of length `length`, by the midpoint rule.
    /// Σ w s² = L/2 exactly (the mass weight of the sine mode) for any n ≥ 2.
    pub fn sine(length: f64, n: usize) -> Self {
        assert!(
            n >= 2 && n.is_multiple_of(2),
            "n_slices must be even and ≥ 2"
        );
        let dz = length / n as f64;
        let z: Vec<f64> = (0..n / 2).map(|j| (j as f64 + 0.5) * dz).collect();
        Self {
            shape: z.iter().map(|&z| (PI * z / length).sin()).collect(),
            width: vec![2.0 * dz; n / 2],
            middle: n / 2 - 1,
            z,
            length,
        }
    }

    /// `n` (even) equal slices over the whole length, each its own (no symmetric
    /// pairs merged): for a section whose slices are not mirror images about
    /// mid-length (a 2D polyp off the middle, whose height differs at z and
    /// L − z). The same Σ w s² = L/2 and the same middle z as `sine`.
    pub fn sine_each(length: f64, n: usize) -> Self {
        assert!(
            n >= 2 && n.is_multiple_of(2),
            "n_slices must be even and ≥ 2"
        );
        let dz = length / n as f64;
        let z: Vec<f64> = (0..n).map(|j| (j as f64 + 0.5) * dz).collect();
        Self {
            shape: z.iter().map(|&z| (PI * z / length).sin()).collect(),
            width: vec![dz; n],
            middle: n / 2 - 1,
            z,
            length,
        }
    }

    /// The node planes of a 3D fold: one slice at each level `zs` [m] (the
    /// interior levels, ascending), of its tributary width (half the distance
    /// to each neighbour; the fixed end planes at 0 and `length` bound the
    /// first and last), shape value 1 (the slice moves with its own nodes).
    pub fn planes(zs: &[f64], length: f64) -> Self {
        assert!(!zs.is_empty(), "a 3D fold has at least one interior level");
        let n = zs.len();
        let width = (0..n)
            .map(|j| {
                let lo = if j > 0 { zs[j - 1] } else { 0.0 };
                let hi = if j + 1 < n { zs[j + 1] } else { length };
                0.5 * (hi - lo)
            })
            .collect();
        let middle = (0..n)
            .min_by(|&a, &b| {
                (zs[a] - 0.5 * length)
                    .abs()
                    .total_cmp(&(zs[b] - 0.5 * length).abs())
            })
            .expect("not empty");
        Self {
            z: zs.to_vec(),
            width,
            shape: vec![1.0; n],
            length,
            middle,
        }
    }

    pub fn len(&self) -> usize {
        self.z.len()
    }

    pub fn is_empty(&self) -> bool {
        self.z.is_empty()
    }

    /// The slice nearest mid-length (where the probe and `x_sep` are reported).
    pub fn middle(&self) -> usize {
        self.middle
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn widths_sum_to_the_length_and_the_sine_mass_weight_is_exact() {
        for n in [2, 4, 16, 64] {
            let s = Slices::sine(0.014, n);
            let total: f64 = s.width.iter().sum();
            assert!((total - 0.014).abs() < 1e-15);
            let m: f64 = s.width.iter().zip(&s.shape).map(|(w, f)| w * f * f).sum();
            assert!((m - 0.007).abs() < 1e-15, "n = {n}: {m}");
            // ∫ sin = 2L/π, by the midpoint rule to O(1/n²).
            let f: f64 = s.width.iter().zip(&s.shape).map(|(w, f)| w * f).sum();
            let exact = 2.0 * 0.014 / PI;
            assert!((f - exact).abs() < 0.5 / (n * n) as f64 * exact, "n = {n}");
        }
    }

    #[test]
    fn unmerged_slices_weigh_the_sine_as_the_merged_ones() {
        for n in [2, 4, 16, 64] {
            let (a, b) = (Slices::sine(0.014, n), Slices::sine_each(0.014, n));
            assert_eq!(b.len(), 2 * a.len());
            assert_eq!(b.z[b.middle()], a.z[a.middle()]);
            for k in [0, 1, 2] {
                let moment = |s: &Slices| -> f64 {
                    s.width
                        .iter()
                        .zip(&s.shape)
                        .map(|(w, f)| w * f.powi(k))
                        .sum()
                };
                assert!(
                    (moment(&a) - moment(&b)).abs() < 1e-16,
                    "n = {n}, ∫ sin^{k}"
                );
            }
            // Slice j and n − 1 − j are mirror images.
            for j in 0..n {
                assert!((b.z[j] + b.z[n - 1 - j] - 0.014).abs() < 1e-15);
            }
        }
    }

    #[test]
    fn node_planes_cover_the_length_between_the_fixed_ends() {
        // Levels 1..=5 of 0, 2, …, 12 mm (fixed ends at 0 and 12 mm): the
        // tributary widths are 2 mm each, Σ w = L − the two end half-cells.
        let zs: Vec<f64> = (1..=5).map(|k| 2e-3 * k as f64).collect();
        let s = Slices::planes(&zs, 12e-3);
        assert!(s.width.iter().all(|w| (w - 2e-3).abs() < 1e-15));
        assert_eq!(s.middle(), 2);
        assert!(s.shape.iter().all(|&f| f == 1.0));
    }
}
