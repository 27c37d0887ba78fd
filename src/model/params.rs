//! The model's parameters: one field per FMU parameter, defaults taken from the
//! start values of modelDescription.xml (where each default's source is
//! written), and validation with messages that say what is allowed.

use crate::material::TransverselyIsotropic;
use crate::model_description::{vr, Causality, VarType, VARIABLES};

/// Fold sides. Index 0 is the left fold, 1 the right.
pub const LEFT: usize = 0;
pub const RIGHT: usize = 1;

#[derive(Debug, Clone, PartialEq)]
pub struct Parameters {
    /// Air density [kg/m³].
    pub rho_air: f64,
    /// Air viscosity [Pa·s].
    pub mu_air: f64,
    /// Vena-contracta factor [-].
    pub alpha_vc: f64,
    /// Separation area ratio [-].
    pub gamma_sep: f64,
    pub viscous_loss: bool,
    /// Fold length (plane-strain thickness, glottal length) [m].
    pub fold_length: f64,
    /// Rayleigh a [1/s].
    pub rayleigh_alpha: f64,
    /// Rayleigh b [s].
    pub rayleigh_beta: f64,
    pub ap_term: bool,
    /// Element size at the medial surface [m].
    pub mesh_size: f64,
    /// Largest internal step [s].
    pub dt: f64,
    /// Contact line offset from the midline [m].
    pub contact_offset: f64,
    /// Factor on all moduli, per fold [-].
    pub stiffness_factor: [f64; 2],
    /// Cover, ligament, body.
    pub layers: [TransverselyIsotropic; 3],
    /// Profile JSON path; empty for the default.
    pub profile_file: String,
}

/// Error from setting or validating a parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError(pub String);

impl std::fmt::Display for ParamError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ParamError {}

/// Value references of each layer's constants, in the order
/// (E_p, E_z, G_z, ν_p, ν_zp, ρ); rows cover, ligament, body.
const LAYER_VRS: [[u32; 6]; 3] = [
    [
        vr::COVER_E_P,
        vr::COVER_E_Z,
        vr::COVER_G_Z,
        vr::COVER_NU_P,
        vr::COVER_NU_ZP,
        vr::COVER_RHO,
    ],
    [
        vr::LIGAMENT_E_P,
        vr::LIGAMENT_E_Z,
        vr::LIGAMENT_G_Z,
        vr::LIGAMENT_NU_P,
        vr::LIGAMENT_NU_ZP,
        vr::LIGAMENT_RHO,
    ],
    [
        vr::BODY_E_P,
        vr::BODY_E_Z,
        vr::BODY_G_Z,
        vr::BODY_NU_P,
        vr::BODY_NU_ZP,
        vr::BODY_RHO,
    ],
];

/// Allowed closed range of each real parameter, in its SI unit.
fn real_range(r: u32) -> Option<(f64, f64)> {
    Some(match r {
        vr::RHO_AIR => (0.1, 10.0),
        vr::MU_AIR => (0.0, 1e-3),
        vr::ALPHA_VC => (0.5, 3.0),
        vr::GAMMA_SEP => (1.0, 3.0),
        vr::FOLD_LENGTH => (1e-3, 0.05),
        vr::RAYLEIGH_ALPHA => (0.0, 1e4),
        vr::RAYLEIGH_BETA => (0.0, 1e-2),
        vr::MESH_SIZE => (1e-5, 2e-3),
        vr::DT => (1e-7, 1e-3),
        vr::CONTACT_OFFSET => (0.0, 1e-3),
        vr::LEFT_STIFFNESS_FACTOR | vr::RIGHT_STIFFNESS_FACTOR => (0.05, 20.0),
        vr::COVER_E_P | vr::LIGAMENT_E_P | vr::BODY_E_P => (10.0, 1e7),
        vr::COVER_E_Z | vr::LIGAMENT_E_Z | vr::BODY_E_Z => (10.0, 1e8),
        vr::COVER_G_Z | vr::LIGAMENT_G_Z | vr::BODY_G_Z => (1.0, 1e8),
        vr::COVER_NU_P | vr::LIGAMENT_NU_P | vr::BODY_NU_P => (0.0, 0.499),
        vr::COVER_NU_ZP | vr::LIGAMENT_NU_ZP | vr::BODY_NU_ZP => (0.0, 0.499),
        vr::COVER_RHO | vr::LIGAMENT_RHO | vr::BODY_RHO => (100.0, 1e4),
        _ => return None,
    })
}

fn name_of(r: u32) -> &'static str {
    crate::model_description::find(r, VarType::Real).map_or("?", |v| v.name)
}

impl Default for Parameters {
    /// The start values of modelDescription.xml.
    fn default() -> Self {
        let blank = TransverselyIsotropic::isotropic(1.0, 0.0, 1.0);
        let mut p = Parameters {
            rho_air: 0.0,
            mu_air: 0.0,
            alpha_vc: 0.0,
            gamma_sep: 0.0,
            viscous_loss: false,
            fold_length: 0.0,
            rayleigh_alpha: 0.0,
            rayleigh_beta: 0.0,
            ap_term: false,
            mesh_size: 0.0,
            dt: 0.0,
            contact_offset: 0.0,
            stiffness_factor: [0.0; 2],
            layers: [blank; 3],
            profile_file: String::new(),
        };
        for v in VARIABLES
            .iter()
            .filter(|v| v.causality == Causality::Parameter)
        {
            let start = v
                .start
                .expect("build.rs checks that parameters have a start");
            let result = match v.ty {
                VarType::Real => p.set_real(v.vr, start.parse().expect("numeric start")),
                VarType::Boolean => p.set_bool(v.vr, start == "true" || start == "1"),
                VarType::String => p.set_string(v.vr, start),
                VarType::Integer => p.set_integer(v.vr, start.parse().expect("integer start")),
            };
            result.expect("start values of modelDescription.xml are valid");
        }
        p
    }
}

impl Parameters {
    fn real_slot(&mut self, r: u32) -> Option<&mut f64> {
        Some(match r {
            vr::RHO_AIR => &mut self.rho_air,
            vr::MU_AIR => &mut self.mu_air,
            vr::ALPHA_VC => &mut self.alpha_vc,
            vr::GAMMA_SEP => &mut self.gamma_sep,
            vr::FOLD_LENGTH => &mut self.fold_length,
            vr::RAYLEIGH_ALPHA => &mut self.rayleigh_alpha,
            vr::RAYLEIGH_BETA => &mut self.rayleigh_beta,
            vr::MESH_SIZE => &mut self.mesh_size,
            vr::DT => &mut self.dt,
            vr::CONTACT_OFFSET => &mut self.contact_offset,
            vr::LEFT_STIFFNESS_FACTOR => &mut self.stiffness_factor[0],
            vr::RIGHT_STIFFNESS_FACTOR => &mut self.stiffness_factor[1],
            _ => {
                let (i, k) = (0..3)
                    .flat_map(|i| (0..6).map(move |k| (i, k)))
                    .find(|&(i, k)| LAYER_VRS[i][k] == r)?;
                let m = &mut self.layers[i];
                match k {
                    0 => &mut m.e_p,
                    1 => &mut m.e_z,
                    2 => &mut m.g_z,
                    3 => &mut m.nu_p,
                    4 => &mut m.nu_zp,
                    _ => &mut m.rho,
                }
            }
        })
    }

    /// Sets a real parameter, rejecting non-finite and out-of-range values.
    pub fn set_real(&mut self, r: u32, value: f64) -> Result<(), ParamError> {
        let name = name_of(r);
        if !value.is_finite() {
            return Err(ParamError(format!(
                "{name} = {value} is not a finite number"
            )));
        }
        if let Some((lo, hi)) = real_range(r) {
            if !(lo..=hi).contains(&value) {
                return Err(ParamError(format!(
                    "{name} = {value} is out of range; it must be {lo} ≤ {name} ≤ {hi}"
                )));
            }
        }
        let slot = self
            .real_slot(r)
            .ok_or_else(|| ParamError(format!("value reference {r} is not a real parameter")))?;
        *slot = value;
        Ok(())
    }

    pub fn get_real(&mut self, r: u32) -> Option<f64> {
        self.real_slot(r).map(|v| *v)
    }

    pub fn set_bool(&mut self, r: u32, value: bool) -> Result<(), ParamError> {
        match r {
            vr::VISCOUS_LOSS => self.viscous_loss = value,
            vr::AP_TERM => self.ap_term = value,
            _ => {
                return Err(ParamError(format!(
                    "value reference {r} is not a boolean parameter"
                )))
            }
        }
        Ok(())
    }

    pub fn get_bool(&self, r: u32) -> Option<bool> {
        match r {
            vr::VISCOUS_LOSS => Some(self.viscous_loss),
            vr::AP_TERM => Some(self.ap_term),
            _ => None,
        }
    }

    pub fn set_integer(&mut self, r: u32, _value: i32) -> Result<(), ParamError> {
        Err(ParamError(format!(
            "value reference {r} is not an integer parameter"
        )))
    }

    pub fn set_string(&mut self, r: u32, value: &str) -> Result<(), ParamError> {
        match r {
            vr::PROFILE_FILE => self.profile_file = value.to_string(),
            _ => {
                return Err(ParamError(format!(
                    "value reference {r} is not a string parameter"
                )))
            }
        }
        Ok(())
    }

    pub fn get_string(&self, r: u32) -> Option<&str> {
        (r == vr::PROFILE_FILE).then_some(self.profile_file.as_str())
    }

    /// The material of `layer` (0 cover, 1 ligament, 2 body) of fold `side`.
    pub fn material(&self, side: usize, layer: usize) -> TransverselyIsotropic {
        let f = self.stiffness_factor[side];
        let m = self.layers[layer];
        TransverselyIsotropic {
            e_p: m.e_p * f,
            e_z: m.e_z * f,
            g_z: m.g_z * f,
            ..m
        }
    }

    /// Checks the combinations that single-value ranges cannot.
    pub fn validate(&self) -> Result<(), ParamError> {
        for (i, name) in ["cover", "ligament", "body"].iter().enumerate() {
            self.layers[i]
                .check()
                .map_err(|m| ParamError(format!("{name}: {m}")))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_come_from_the_model_description() {
        let p = Parameters::default();
        assert_eq!(p.alpha_vc, 1.25);
        assert_eq!(p.layers[0].e_p, 1020.0); // calibrated: half of Alipour 2000
        assert_eq!(p.layers[2].g_z, 12000.0);
        assert!((p.dt - 1.0 / 44100.0).abs() < 1e-18);
        assert!(p.validate().is_ok());
    }

    #[test]
    fn out_of_range_values_are_rejected_with_the_allowed_range() {
        let mut p = Parameters::default();
        let e = p.set_real(vr::GAMMA_SEP, 0.5).unwrap_err();
        assert_eq!(
            e.0,
            "gamma_sep = 0.5 is out of range; it must be 1 ≤ gamma_sep ≤ 3"
        );
        let e = p.set_real(vr::COVER_E_P, f64::NAN).unwrap_err();
        assert_eq!(e.0, "cover.E_p = NaN is not a finite number");
        assert_eq!(p, Parameters::default(), "a rejected value changes nothing");
        assert!(
            p.set_real(vr::P_SUB, 100.0).is_err(),
            "an input is not a parameter"
        );
    }
}
