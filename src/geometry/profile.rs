//! The three-layer profile as data: piecewise polynomials y_C(x), y_L(x), y_B(x)
//! (thesis §2.2, "cover, ligament and body surface definition curves"), read
//! from JSON with serde. Inside the program everything is in metres.

use crate::input_file::{read_bounded, ReadError};
use crate::number_format::readable;
use serde::Deserialize;
use std::fmt;
use std::path::Path;

/// The default profile shipped with the model (provenance in its `source` field).
pub const DEFAULT_PROFILE_JSON: &str = include_str!("../resources/default_profile.json");
/// The double-parabola profile of PARAMETERS.md (the default before the flat strip).
pub const PARABOLIC_PROFILE_JSON: &str = include_str!("../resources/parabolic_profile.json");
/// The profile whose closest approach is in the lower quarter of the medial surface,
/// on which the fold phonates on its low modes (README, Calibration).
pub const LOWER_CONSTRICTION_PROFILE_JSON: &str =
    include_str!("../resources/lower_constriction_profile.json");

/// Bounds on what a profile may describe [m] and on its file [bytes]: a human
/// fold is about 0.3–0.5 cm thick and 0.8–1 cm deep (PARAMETERS.md); ten times
/// that still meshes in well under a second.
pub const MAX_THICKNESS: f64 = 0.05;
pub const MAX_DEPTH: f64 = 0.1;
pub const MAX_PROFILE_BYTES: u64 = 1 << 20;

/// One polynomial piece y = Σ c_k x^k on [x0, x1], x and y in the file's unit.
#[derive(Debug, Clone, Deserialize)]
pub struct PolyPiece {
    pub x0: f64,
    pub x1: f64,
    pub coeffs: Vec<f64>,
}

#[derive(Debug, Clone, Deserialize)]
struct ProfileFile {
    name: String,
    #[serde(default)]
    source: String,
    unit: String,
    thickness: f64,
    depth: f64,
    medial: Vec<PolyPiece>,
    ligament: Vec<PolyPiece>,
    body: Vec<PolyPiece>,
}

/// A validated three-layer profile, in metres.
#[derive(Debug, Clone)]
pub struct LayerProfile {
    pub name: String,
    pub source: String,
    /// Inferior–superior extent [m]; the fold spans 0 ≤ x ≤ thickness.
    pub thickness: f64,
    /// y of the fixed lateral face [m].
    pub depth: f64,
    medial: Vec<PolyPiece>,
    ligament: Vec<PolyPiece>,
    body: Vec<PolyPiece>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ProfileError {
    Io(String),
    Parse(String),
    Invalid(String),
}

impl fmt::Display for ProfileError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ProfileError::Io(m) => write!(f, "cannot read profile: {m}"),
            ProfileError::Parse(m) => {
                write!(f, "profile is not valid JSON of the expected form: {m}")
            }
            ProfileError::Invalid(m) => write!(f, "profile is inconsistent: {m}"),
        }
    }
}

impl std::error::Error for ProfileError {}

fn eval_pieces(pieces: &[PolyPiece], x: f64) -> f64 {
    let piece = pieces
        .iter()
        .find(|p| x <= p.x1)
        .unwrap_or_else(|| pieces.last().expect("validated: at least one piece"));
    // Horner's rule.
    piece.coeffs.iter().rev().fold(0.0, |acc, c| acc * x + c)
}

impl LayerProfile {
    /// The profile shipped with the model.
    pub fn default_profile() -> Self {
        Self::from_json(DEFAULT_PROFILE_JSON).expect("the shipped default profile is valid")
    }

    /// Reads a profile file: a regular file (never a FIFO or a device, which could
    /// block or never end) of at most `MAX_PROFILE_BYTES`, checked before reading.
    pub fn from_file(path: &Path) -> Result<Self, ProfileError> {
        let text = read_bounded(path, MAX_PROFILE_BYTES).map_err(|e| {
            let why = match e {
                ReadError::Io(e) => e,
                ReadError::NotRegular => "not a regular file".into(),
                ReadError::TooLarge { bytes } => {
                    format!("{bytes} bytes; a profile has at most {MAX_PROFILE_BYTES} bytes")
                }
            };
            ProfileError::Io(format!("{}: {why}", path.display()))
        })?;
        Self::from_json(&text).map_err(|e| match e {
            ProfileError::Parse(m) => ProfileError::Parse(format!("{}: {m}", path.display())),
            ProfileError::Invalid(m) => ProfileError::Invalid(format!("{}: {m}", path.display())),
            other => other,
        })
    }

    pub fn from_json(text: &str) -> Result<Self, ProfileError> {
        let file: ProfileFile =
            serde_json::from_str(text).map_err(|e| ProfileError::Parse(e.to_string()))?;
        let scale = match file.unit.as_str() {
            "m" => 1.0,
            "cm" => 1e-2,
            "mm" => 1e-3,
            other => {
                return Err(ProfileError::Invalid(format!(
                    "unit = \"{other}\"; it must be \"m\", \"cm\" or \"mm\""
                )))
            }
        };
        let to_m = |pieces: Vec<PolyPiece>| -> Vec<PolyPiece> {
            pieces
                .into_iter()
                .map(|p| PolyPiece {
                    x0: p.x0 * scale,
                    x1: p.x1 * scale,
                    // y/s = Σ c_k (x/s)^k  ⇒  y = Σ c_k s^(1-k) x^k
                    coeffs: p
                        .coeffs
                        .iter()
                        .enumerate()
                        .map(|(k, c)| c * scale.powi(1 - k as i32))
                        .collect(),
                })
                .collect()
        };
        let profile = LayerProfile {
            name: file.name,
            source: file.source,
            thickness: file.thickness * scale,
            depth: file.depth * scale,
            medial: to_m(file.medial),
            ligament: to_m(file.ligament),
            body: to_m(file.body),
        };
        profile.validate()?;
        Ok(profile)
    }

    fn validate(&self) -> Result<(), ProfileError> {
        let bad = |m: String| Err(ProfileError::Invalid(m));
        // What a vocal fold's coronal section may be: checked before anything is meshed.
        if !(self.thickness.is_finite() && self.thickness > 0.0 && self.thickness <= MAX_THICKNESS)
        {
            return bad(format!(
                "thickness = {} m; it must be > 0 and ≤ {MAX_THICKNESS} m",
                readable(self.thickness)
            ));
        }
        if !(self.depth.is_finite() && self.depth > 0.0 && self.depth <= MAX_DEPTH) {
            return bad(format!(
                "depth = {} m; it must be > 0 and ≤ {MAX_DEPTH} m",
                readable(self.depth)
            ));
        }
        for (name, pieces) in [
            ("medial", &self.medial),
            ("ligament", &self.ligament),
            ("body", &self.body),
        ] {
            if pieces.is_empty() {
                return bad(format!("curve '{name}' has no pieces"));
            }
            let mut x = 0.0;
            for (i, p) in pieces.iter().enumerate() {
                if p.coeffs.is_empty() || p.coeffs.iter().any(|c| !c.is_finite()) {
                    return bad(format!(
                        "curve '{name}' piece {i}: coefficients must be finite and non-empty"
                    ));
                }
                if (p.x0 - x).abs() > 1e-9 * self.thickness || p.x1 <= p.x0 {
                    return bad(format!(
                        "curve '{name}' piece {i} spans [{}, {}] m; pieces must be contiguous from x = 0",
                        p.x0, p.x1
                    ));
                }
                x = p.x1;
            }
            if (x - self.thickness).abs() > 1e-9 * self.thickness {
                return bad(format!(
                    "curve '{name}' ends at x = {x} m, not at the thickness {} m",
                    self.thickness
                ));
            }
        }
        // The layers must be ordered medial < ligament < body < depth everywhere.
        for k in 0..=200 {
            let x = self.thickness * k as f64 / 200.0;
            let (c, l, b) = (self.medial(x), self.ligament(x), self.body(x));
            if !(0.0 < c && c < l && l < b && b < self.depth) {
                return bad(format!(
                    "at x = {x:.6} m the curves are medial {c:.6}, ligament {l:.6}, body {b:.6}, depth {:.6} m; \
                     they must satisfy 0 < medial < ligament < body < depth",
                    self.depth
                ));
            }
        }
        Ok(())
    }

    /// y_C(x): the medial (cover) surface, i.e. the half-gap to the midline [m].
    pub fn medial(&self, x: f64) -> f64 {
        eval_pieces(&self.medial, x)
    }
    /// y_L(x): the cover–ligament interface [m].
    pub fn ligament(&self, x: f64) -> f64 {
        eval_pieces(&self.ligament, x)
    }
    /// y_B(x): the ligament–body interface [m].
    pub fn body(&self, x: f64) -> f64 {
        eval_pieces(&self.body, x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_profile_has_the_documented_dimensions() {
        let p = LayerProfile::default_profile();
        let close = |a: f64, b: f64| (a - b).abs() < 1e-9;
        assert!(close(p.thickness, 0.45e-2) && close(p.depth, 0.9e-2));
        assert!(close(p.medial(0.0), 0.08e-2));
        // The flat medial strip from 0.12 to 0.33 cm.
        for x in [0.12e-2, 0.2e-2, 0.33e-2] {
            assert!(close(p.medial(x), 0.005e-2), "x = {x}");
        }
        assert!(close(p.medial(0.45e-2), 0.04e-2));
        assert!(close(p.ligament(0.1e-2) - p.medial(0.1e-2), 0.05e-2));
        assert!(close(p.body(0.3e-2) - p.medial(0.3e-2), 0.15e-2));
        // C¹ at both joints: one-sided slopes agree.
        for xm in [0.12e-2, 0.33e-2] {
            let e = 1e-7;
            let left = (p.medial(xm) - p.medial(xm - e)) / e;
            let right = (p.medial(xm + e) - p.medial(xm)) / e;
            assert!((left - right).abs() < 1e-3, "{left} vs {right}");
        }
        // The PARAMETERS.md double parabola ships as a resource.
        let q = LayerProfile::from_json(PARABOLIC_PROFILE_JSON).unwrap();
        assert!(close(q.medial(0.6 * 0.45e-2), 0.005e-2));
        // So does the lower-constriction profile: its stated dimensions, C¹ at the
        // closest approach, and the layers' depths under the medial surface.
        let r = LayerProfile::from_json(LOWER_CONSTRICTION_PROFILE_JSON).unwrap();
        assert!(close(r.thickness, 0.49e-2) && close(r.depth, 0.9e-2));
        for (x, y) in [(0.0, 0.10e-2), (0.115e-2, 0.005e-2), (0.49e-2, 0.02e-2)] {
            assert!(close(r.medial(x), y), "y({x}) = {}", r.medial(x));
        }
        let (xm, e) = (0.115e-2, 1e-7);
        assert!(((r.medial(xm) - r.medial(xm - e)) / e).abs() < 1e-3);
        assert!(((r.medial(xm + e) - r.medial(xm)) / e).abs() < 1e-3);
        assert!(close(r.ligament(0.3e-2) - r.medial(0.3e-2), 0.05e-2));
        assert!(close(r.body(0.05e-2) - r.medial(0.05e-2), 0.15e-2));
    }

    #[test]
    fn bad_profiles_are_rejected_with_a_reason() {
        let bad_unit = DEFAULT_PROFILE_JSON.replace("\"cm\"", "\"inch\"");
        let e = LayerProfile::from_json(&bad_unit).unwrap_err();
        assert!(e.to_string().contains("unit = \"inch\""), "{e}");
        let crossing = DEFAULT_PROFILE_JSON.replace("\"depth\": 0.9", "\"depth\": 0.2");
        let e = LayerProfile::from_json(&crossing).unwrap_err();
        assert!(e.to_string().contains("must satisfy"), "{e}");
        let e = LayerProfile::from_json("{ not json").unwrap_err();
        assert!(matches!(e, ProfileError::Parse(_)));
    }
}
