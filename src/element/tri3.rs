//! The 3-node linear triangle in plane strain (constant-strain triangle),
//! thesis Appendix A. DOF order per element: (u_x, u_y) of node 0, 1, 2.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, SMatrix};

pub type Mat6 = SMatrix<f64, 6, 6>;

/// Twice the signed area of the triangle.
fn twice_area(p: &[[f64; 2]; 3]) -> f64 {
    (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1])
}

/// The strain–displacement matrix B (ε = B q, ε = (ε_xx, ε_yy, γ_xy)) and the area.
pub fn strain_displacement(p: &[[f64; 2]; 3]) -> (SMatrix<f64, 3, 6>, f64) {
    let two_a = twice_area(p);
    let mut B = SMatrix::<f64, 3, 6>::zeros();
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let b = (p[j][1] - p[k][1]) / two_a; // ∂N_i/∂x
        let c = (p[k][0] - p[j][0]) / two_a; // ∂N_i/∂y
        B[(0, 2 * i)] = b;
        B[(1, 2 * i + 1)] = c;
        B[(2, 2 * i)] = c;
        B[(2, 2 * i + 1)] = b;
    }
    (B, 0.5 * two_a)
}

/// k_e = Bᵀ D B A t: constant strain, so the one-point rule is exact.
pub fn stiffness(p: &[[f64; 2]; 3], D: &Matrix3<f64>, thickness: f64) -> Mat6 {
    let (B, area) = strain_displacement(p);
    B.transpose() * D * B * (area * thickness)
}

/// ∫ Nᵀ N dA · t = (A t / 12) [2 1 1; 1 2 1; 1 1 2] ⊗ I₂, exact for linear N.
/// Times ρ it is the consistent mass; times G_z (π/L)² it is the
/// anterior–posterior string term.
pub fn mass_shaped(p: &[[f64; 2]; 3], thickness: f64) -> Mat6 {
    let f = 0.5 * twice_area(p) * thickness / 12.0;
    Mat6::from_fn(|r, c| {
        if r % 2 != c % 2 {
            0.0
        } else if r == c {
            2.0 * f
        } else {
            f
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::material::TransverselyIsotropic;
    use nalgebra::SVector;

    const TRI: [[f64; 2]; 3] = [[0.1, 0.2], [1.3, 0.4], [0.5, 1.1]];

    fn d() -> Matrix3<f64> {
        TransverselyIsotropic {
            e_p: 2e3,
            nu_p: 0.3,
            e_z: 40e3,
            nu_zp: 0.3,
            g_z: 10e3,
            rho: 1030.0,
        }
        .plane_strain()
    }

    #[test]
    fn rigid_body_modes_have_zero_strain_energy() {
        let k = stiffness(&TRI, &d(), 0.014);
        let tx = SVector::<f64, 6>::from_column_slice(&[1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
        let ty = SVector::<f64, 6>::from_column_slice(&[0.0, 1.0, 0.0, 1.0, 0.0, 1.0]);
        // Infinitesimal rotation about the origin: u = (−y, x).
        let rot = SVector::<f64, 6>::from_fn(|i, _| {
            if i % 2 == 0 {
                -TRI[i / 2][1]
            } else {
                TRI[i / 2][0]
            }
        });
        for mode in [tx, ty, rot] {
            assert!((k * mode).norm() < 1e-12 * k.norm() * mode.norm());
        }
        // ...and exactly three zero eigenvalues: the other three are positive.
        let eig = k.symmetric_eigen().eigenvalues;
        let positive = eig.iter().filter(|&&e| e > 1e-9 * k.norm()).count();
        assert_eq!(positive, 3);
    }

    #[test]
    fn linear_field_gives_its_exact_constant_strain() {
        // u_x = a x + b y, u_y = c x + e y  ⇒  ε = (a, e, b + c).
        let (a, b, c, e) = (0.01, -0.02, 0.03, 0.005);
        let q = SVector::<f64, 6>::from_fn(|i, _| {
            let [x, y] = TRI[i / 2];
            if i % 2 == 0 {
                a * x + b * y
            } else {
                c * x + e * y
            }
        });
        let (B, _) = strain_displacement(&TRI);
        let eps = B * q;
        assert!((eps - nalgebra::Vector3::new(a, e, b + c)).norm() < 1e-14);
    }

    #[test]
    fn consistent_mass_sums_to_the_element_mass() {
        let (rho, t) = (1030.0, 0.014);
        let m = mass_shaped(&TRI, t) * rho;
        let area = 0.5 * twice_area(&TRI);
        let ones_x = SVector::<f64, 6>::from_column_slice(&[1.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
        let total = (ones_x.transpose() * m * ones_x)[(0, 0)];
        assert!((total - rho * area * t).abs() < 1e-12 * total);
    }
}
