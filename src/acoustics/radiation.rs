//! Lip radiation: the piston in an infinite baffle as a parallel resistance and
//! inductance (Flanagan 1972; Ishizaka & Flanagan 1972, pp. 1242–3), normalised by
//! the lip section's impedance ρc/A: R = 128/(9π²), L = 8 a/(3π c) with a = √(A/π).
//! The pressure-wave reflection r(s) = (z − 1)/(z + 1), z = R sL/(R + sL), is
//! discretised by the bilinear transform at the tube's update rate 1/τ (the same
//! one-pole filter as LeTalker's, there at its own rate).

#[derive(Debug, Clone, PartialEq)]
pub struct LipRadiation {
    num0: f64,
    num1: f64,
    den0: f64,
    den1: f64,
    last_in: f64,
    last_out: f64,
}

impl LipRadiation {
    /// The filter's memory (last input and output), what an FMU state saves.
    pub fn memory(&self) -> [f64; 2] {
        [self.last_in, self.last_out]
    }

    pub fn set_memory(&mut self, m: [f64; 2]) {
        [self.last_in, self.last_out] = m;
    }

    /// For a lip section of area `area` [m²], sound speed `c` [m/s], update step `tau` [s].
    pub fn new(area: f64, c: f64, tau: f64) -> Self {
        let r = 128.0 / (9.0 * std::f64::consts::PI.powi(2));
        let a = (area / std::f64::consts::PI).sqrt();
        let k = 2.0 / tau * 8.0 * a / (3.0 * std::f64::consts::PI * c);
        Self {
            num0: r * k - r - k,
            num1: -r * k - r + k,
            den0: r * k + r + k,
            den1: -r * k + r - k,
            last_in: 0.0,
            last_out: 0.0,
        }
    }

    /// The reflected wave for the incident wave `f` of this step.
    pub fn reflect(&mut self, f: f64) -> f64 {
        let b = (self.num0 * f + self.num1 * self.last_in - self.den1 * self.last_out) / self.den0;
        self.last_in = f;
        self.last_out = b;
        b
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn low_frequencies_reflect_as_from_an_open_end_and_high_ones_pass() {
        // DC: the inductance shorts the load, r = −1. At high frequency z → R: r → (R−1)/(R+1).
        let mut l = LipRadiation::new(4e-4, 350.0, 1.0 / 88200.0);
        let mut b = 0.0;
        for _ in 0..200_000 {
            b = l.reflect(1.0);
        }
        assert!((b + 1.0).abs() < 1e-6, "{b}");
        let mut l = LipRadiation::new(4e-4, 350.0, 1.0 / 88200.0);
        let mut last = 0.0;
        for k in 0..2000 {
            last = l.reflect(if k % 2 == 0 { 1.0 } else { -1.0 }); // Nyquist
        }
        let r = 128.0 / (9.0 * std::f64::consts::PI.powi(2));
        assert!((last.abs() - (r - 1.0) / (r + 1.0)).abs() < 0.05, "{last}");
    }
}
