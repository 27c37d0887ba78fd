//! The unilateral sessile polyp (thesis ch. 4; PARAMETERS.md "Polyp"): a half
//! ellipsoid (z/A)² + (x/B)² + (y/C)² ≤ 1 on the cover's medial surface, centred
//! at the surface's point of closest approach to the midline (plus an offset in
//! x) and at a distance c from mid-length toward the anterior wall z = 0.
//!
//! The medial surface is curved, so "the part inside the fold removed" needs a
//! reading. Here the polyp is the half ellipsoid laid on the surface along y: at
//! (x, z) its medial–lateral height above the surface is
//! h(x, z) = C √(1 − ((x − x₀)/B)² − ((z − z₀)/A)²). On a flat surface this is
//! exactly the half ellipsoid; on the curved one it keeps the thesis's volume
//! (2/3)πABC (its mass formula m = (2/3)πABCρ), and the wetted surface stays a
//! graph y(x) at every z, as the flow model needs. Where the footprint runs past
//! the fold (x < 0 or x > T, z < 0 or z > L) it is cut off there, and
//! `volume` integrates what is left.

use super::LayerProfile;
use crate::material::TransverselyIsotropic;

/// Polyp parameters, SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Polyp {
    /// Semi-axis A along z (anterior–posterior) [m].
    pub a: f64,
    /// Semi-axis B along x (inferior–superior) [m].
    pub b: f64,
    /// Semi-axis C along y (medial–lateral: the height it stands out) [m].
    pub c: f64,
    /// Distance c of the centre from mid-length toward the wall z = 0 [m].
    pub shift: f64,
    /// Offset of the centre in x from the medial surface's closest approach [m].
    pub x_offset: f64,
    /// Stiffness ratio α_P: E = α_P · E_L, E_L the ligament's longitudinal modulus [-].
    pub alpha: f64,
    /// Poisson's ratio ν [-] (PARAMETERS.md: 0.3).
    pub nu: f64,
    /// Density ρ [kg/m³] (PARAMETERS.md: 1.03 g/cm³).
    pub rho: f64,
}

/// Where a polyp sits on a particular fold: its centre and clipping box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlacedPolyp {
    pub polyp: Polyp,
    /// Centre x₀ (on the medial surface) and z₀ [m].
    pub x0: f64,
    pub z0: f64,
    /// The fold's extent: 0 ≤ x ≤ thickness, 0 ≤ z ≤ length [m].
    pub thickness: f64,
    pub length: f64,
}

/// The x [m] at which the medial surface comes closest to the midline: the
/// middle of the stretch within 1 nm of the smallest half-gap (the default
/// profile's closest approach is a flat strip, 1.2–3.3 mm).
pub fn closest_approach_x(profile: &LayerProfile) -> f64 {
    let t = profile.thickness;
    let n = 4000;
    let xs: Vec<f64> = (0..=n).map(|i| t * i as f64 / n as f64).collect();
    let ys: Vec<f64> = xs.iter().map(|&x| profile.medial(x)).collect();
    let min = ys.iter().copied().fold(f64::INFINITY, f64::min);
    let near: Vec<f64> = xs
        .iter()
        .zip(&ys)
        .filter(|(_, &y)| y <= min + 1e-9)
        .map(|(&x, _)| x)
        .collect();
    match (near.first(), near.last()) {
        (Some(a), Some(b)) => 0.5 * (a + b),
        _ => 0.5 * t,
    }
}

impl Polyp {
    /// A polyp of semi-axes A, B, C at distance `shift` from mid-length, centred
    /// at the closest approach, with PARAMETERS.md's material: α_P = 3 (the
    /// middle of its 2–5), ν = 0.3, ρ = 1030 kg/m³.
    pub fn new(a: f64, b: f64, c: f64, shift: f64) -> Self {
        Polyp {
            a,
            b,
            c,
            shift,
            x_offset: 0.0,
            alpha: 3.0,
            nu: 0.3,
            rho: 1030.0,
        }
    }

    /// The polyp's isotropic material, E = α_P E_L.
    pub fn material(&self, ligament_e_z: f64) -> TransverselyIsotropic {
        TransverselyIsotropic::isotropic(self.alpha * ligament_e_z, self.nu, self.rho)
    }

    /// The thesis's volume (2/3)πABC [m³] (the whole half ellipsoid).
    pub fn nominal_volume(&self) -> f64 {
        2.0 / 3.0 * std::f64::consts::PI * self.a * self.b * self.c
    }

    /// The polyp placed on a fold with `profile` and length `length` [m] (in
    /// phonation), its axes and position checked against the fold.
    pub fn place(&self, profile: &LayerProfile, length: f64) -> Result<PlacedPolyp, String> {
        for (name, v) in [("A", self.a), ("B", self.b), ("C", self.c)] {
            if !(v.is_finite() && v > 0.0) {
                return Err(format!("polyp.{name} = {v} m must be > 0"));
            }
        }
        if !(self.shift.is_finite() && self.shift >= 0.0 && self.shift < 0.5 * length) {
            return Err(format!(
                "polyp.c = {} m must be in [0, L/2) = [0, {} m): the centre must lie on the fold",
                self.shift,
                0.5 * length
            ));
        }
        let x0 = closest_approach_x(profile) + self.x_offset;
        if !(x0 > 0.0 && x0 < profile.thickness) {
            return Err(format!(
                "polyp centre x = {x0} m (x_offset {} m) is off the medial surface 0 < x < {} m",
                self.x_offset, profile.thickness
            ));
        }
        Ok(PlacedPolyp {
            polyp: *self,
            x0,
            z0: 0.5 * length - self.shift,
            thickness: profile.thickness,
            length,
        })
    }
}

impl PlacedPolyp {
    /// Height h(x, z) [m] of the polyp above the medial surface (0 off its footprint).
    pub fn height(&self, x: f64, z: f64) -> f64 {
        if !(0.0..=self.thickness).contains(&x) || !(0.0..=self.length).contains(&z) {
            return 0.0;
        }
        let p = &self.polyp;
        let r2 = ((x - self.x0) / p.b).powi(2) + ((z - self.z0) / p.a).powi(2);
        // On the rim (a station at x₀ ± B rounds 1 − r² to ~1e-16) the height is
        // zero, not picometres: no needle elements.
        let s = 1.0 - r2;
        if s < 1e-9 {
            0.0
        } else {
            p.c * s.sqrt()
        }
    }

    /// Height of the section through the centre, h(x, z₀) [m] (the 2D polyp).
    pub fn section_height(&self, x: f64) -> f64 {
        self.height(x, self.z0)
    }

    /// The footprint's x range on the fold [m].
    pub fn x_range(&self) -> (f64, f64) {
        let b = self.polyp.b;
        ((self.x0 - b).max(0.0), (self.x0 + b).min(self.thickness))
    }

    /// The footprint's z range on the fold [m].
    pub fn z_range(&self) -> (f64, f64) {
        let a = self.polyp.a;
        ((self.z0 - a).max(0.0), (self.z0 + a).min(self.length))
    }

    /// Volume ∫∫ h dx dz of the polyp as cut by the fold's extent [m³]: the
    /// z-integral in closed form, x by Simpson's rule in θ (x = x₀ + B sin θ),
    /// where the integrand is smooth. Equals (2/3)πABC when nothing is cut.
    pub fn volume(&self) -> f64 {
        let p = &self.polyp;
        let (z_lo, z_hi) = (self.z_range().0 - self.z0, self.z_range().1 - self.z0);
        // ∫ √(s² − t²) dt from t0 to t1 (|t| ≤ s), t = (z − z₀)/A.
        let chord = |s: f64| {
            if s <= 0.0 {
                return 0.0;
            }
            let f = |t: f64| {
                let t = t.clamp(-s, s);
                0.5 * (t * (s * s - t * t).max(0.0).sqrt() + s * s * (t / s).asin())
            };
            f(z_hi / p.a) - f(z_lo / p.a)
        };
        let (x_lo, x_hi) = self.x_range();
        let th = |x: f64| ((x - self.x0) / p.b).clamp(-1.0, 1.0).asin();
        let (t0, t1) = (th(x_lo), th(x_hi));
        let n = 4000;
        let dt = (t1 - t0) / n as f64;
        let g = |t: f64| {
            let s = t.cos(); // √(1 − ((x − x₀)/B)²)
            p.c * p.a * chord(s) * p.b * t.cos()
        };
        (0..n)
            .map(|k| {
                let a = t0 + k as f64 * dt;
                dt / 6.0 * (g(a) + 4.0 * g(a + 0.5 * dt) + g(a + dt))
            })
            .sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn polyp(a: f64, b: f64, c: f64, shift: f64) -> Polyp {
        Polyp::new(a, b, c, shift)
    }

    #[test]
    fn an_uncut_polyp_has_the_half_ellipsoid_volume() {
        let profile = LayerProfile::default_profile();
        let p = polyp(1.5e-3, 1.0e-3, 0.5e-3, 1.17e-3)
            .place(&profile, 0.014)
            .unwrap();
        let rel = p.volume() / p.polyp.nominal_volume() - 1.0;
        assert!(rel.abs() < 1e-9, "{rel}");
    }

    #[test]
    fn a_cut_polyp_loses_what_lies_past_the_wall() {
        // Centred on the wall z = 0 (shift = L/2 would be refused; build by hand):
        // exactly half of it remains.
        let profile = LayerProfile::default_profile();
        let mut p = polyp(2.5e-3, 1.0e-3, 0.5e-3, 0.0)
            .place(&profile, 0.014)
            .unwrap();
        p.z0 = 0.0;
        let rel = p.volume() / (0.5 * p.polyp.nominal_volume()) - 1.0;
        assert!(rel.abs() < 1e-9, "{rel}");
    }

    #[test]
    fn the_centre_is_the_middle_of_the_closest_approach() {
        let profile = LayerProfile::default_profile();
        let x = closest_approach_x(&profile);
        let t = profile.thickness;
        let min = (0..=500)
            .map(|k| profile.medial(k as f64 * t / 500.0))
            .fold(f64::INFINITY, f64::min);
        assert!(profile.medial(x) <= min + 1e-15);
        // Equally far inside the flat strip on both sides.
        let flat = |d: f64| profile.medial(x + d) <= min + 1e-9;
        let reach = |dir: f64| {
            (1..=4000)
                .take_while(|&k| flat(dir * k as f64 * 1e-6))
                .count()
        };
        let (down, up) = (reach(-1.0), reach(1.0));
        assert!(
            (down as i64 - up as i64).abs() <= 2,
            "{down} µm below, {up} µm above"
        );
    }

    #[test]
    fn positions_off_the_fold_are_refused() {
        let profile = LayerProfile::default_profile();
        assert!(polyp(1e-3, 1e-3, 1e-3, 7e-3)
            .place(&profile, 0.014)
            .is_err());
        assert!(polyp(0.0, 1e-3, 1e-3, 0.0).place(&profile, 0.014).is_err());
        assert!(polyp(1e-3, 1e-3, 1e-3, 3.5e-3)
            .place(&profile, 0.014)
            .is_ok());
    }
}
