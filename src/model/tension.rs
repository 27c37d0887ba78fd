//! The growth of the fibre stress with the fold's own deformation (Titze 1989:
//! the longitudinal tension rises with the vibration amplitude, which makes the
//! pitch rise with subglottal pressure).
//!
//! A fibre at (x, y) of the section spans the whole fold length, so it carries
//! one stress, set by its mean Green strain ε₀ + ē with
//! ē = (1/L) ∫₀ᴸ ½ |∂u/∂z|² dz (the linear part ∫ ∂w/∂z dz vanishes for ends
//! held in place). Per element, ē_e = uₑᵀ Gₑ uₑ / (2 Aₑ L) with Gₑ the element's
//! fibre matrix (per unit stress). The posture stress σ(ε₀) is in the stiffness;
//! this module adds the rest, −(σ(ε₀ + ē_e) − σ(ε₀)) Gₑ uₑ, as a force. The
//! energy ∫ W(ε₀ + ē) dV is its potential, so the model stays conservative. The
//! force is applied explicitly (from the state at the start of the step): Gₑ is
//! mass-shaped, so its frequency √(Δσ (π/L)²/ρ) is far below 2/Δt.

use crate::material::FibreStress;

/// One element's data: its equations (None = fixed), area, fibre-matrix
/// weights per component, and its layer's law.
#[derive(Debug, Clone)]
struct Element {
    eqs: [Option<usize>; 9],
    /// Aₑ/12 [m²].
    area_12: f64,
    layer: usize,
}

/// What the fibres of a section are: its DOFs per node (2 or 3), the weights
/// ∫ (φ_c′)² dz of each component [1/m], the layers' laws, the posture strain ε₀
/// and the fold length L [m].
#[derive(Debug, Clone, Copy)]
pub struct FibreSection {
    pub per_node: usize,
    pub weights: [f64; 3],
    pub laws: [FibreStress; 3],
    pub eps0: f64,
    pub length: f64,
}

#[derive(Debug, Clone)]
pub struct FibreTension {
    elements: Vec<Element>,
    per_node: usize,
    /// ∫ (φ_c′)² dz per component [1/m].
    weights: [f64; 3],
    laws: [FibreStress; 3],
    /// Posture strain ε₀ and stress σ(ε₀) per layer.
    eps0: f64,
    sigma0: [f64; 3],
    /// Fold length L [m].
    length: f64,
}

impl FibreTension {
    /// `eqs[e]` are element e's equations (node-major, `per_node` per node),
    /// `areas[e]` its area [m²], `layers[e]` its layer.
    pub fn new(
        eqs: Vec<[Option<usize>; 9]>,
        areas: Vec<f64>,
        layers: Vec<usize>,
        section: FibreSection,
    ) -> Self {
        let FibreSection {
            per_node,
            weights,
            laws,
            eps0,
            length,
        } = section;
        let elements = eqs
            .into_iter()
            .zip(areas)
            .zip(layers)
            .map(|((eqs, a), layer)| Element {
                eqs,
                area_12: a / 12.0,
                layer,
            })
            .collect();
        Self {
            elements,
            per_node,
            weights,
            sigma0: [0, 1, 2].map(|l| laws[l].stress(eps0)),
            laws,
            eps0,
            length,
        }
    }

    /// uₑᵀ Gₑ uₑ and Gₑ uₑ of one element, from its nodal values.
    fn element_product(&self, e: &Element, u: &[f64], gu: &mut [f64; 9]) -> f64 {
        let p = self.per_node;
        let val = |k: usize| e.eqs[k].map_or(0.0, |i| u[i]);
        let mut quad = 0.0;
        for c in 0..p {
            let (a, b, d) = (val(c), val(p + c), val(2 * p + c));
            let sum = a + b + d;
            let w = e.area_12 * self.weights[c];
            // ∫NᵀN = (A/12)(I + 11ᵀ) per component.
            for (node, x) in [a, b, d].into_iter().enumerate() {
                gu[node * p + c] = w * (x + sum);
            }
            quad += w * (a * a + b * b + d * d + sum * sum);
        }
        quad
    }

    /// Adds −Δσₑ Gₑ uₑ of every element to `f`.
    pub fn add_forces(&self, u: &[f64], f: &mut [f64]) {
        let mut gu = [0.0; 9];
        let volume_factor = 1.0 / (2.0 * self.length);
        for e in &self.elements {
            let quad = self.element_product(e, u, &mut gu);
            let e_bar = quad * volume_factor / (12.0 * e.area_12);
            let d_sigma = self.laws[e.layer].stress(self.eps0 + e_bar) - self.sigma0[e.layer];
            if d_sigma == 0.0 {
                continue;
            }
            for (k, eq) in e.eqs.iter().take(3 * self.per_node).enumerate() {
                if let Some(i) = eq {
                    f[*i] -= d_sigma * gu[k];
                }
            }
        }
    }
}

/// The fibre-stress growth of a reduced fold, one stress per layer: each layer
/// carries the stress of its area-weighted mean fibre strain
/// ē_l = qᵀ R_l q / (2 L A_l), R_l = Ψᵀ G_l Ψ with G_l the layer's fibre matrix
/// (the assembled Gₑ of `FibreTension`), and adds −Δσ_l R_l q. The per-element
/// law of the full-order fold needs u = Ψq on every DOF and Ψᵀf back, O(n·N) a
/// step; this costs 3 N² and does not grow with the mesh. It is the fibre model
/// of body–cover models (one stress per layer; Titze & Story 2002) and an
/// approximation of the per-element one, measured in README (Reduced folds).
#[derive(Debug, Clone)]
pub struct LayerTension {
    /// R_l (N × N), column-major, per layer.
    r: [nalgebra::DMatrix<f64>; 3],
    /// Layer areas A_l [m²].
    area: [f64; 3],
    laws: [FibreStress; 3],
    sigma0: [f64; 3],
    eps0: f64,
    length: f64,
}

impl LayerTension {
    /// From the reduced basis Ψ (n × N), the layers' fibre matrices and areas.
    pub fn new(
        psi: &nalgebra::DMatrix<f64>,
        fibre: &[crate::assembly::SymMatrix; 3],
        area: [f64; 3],
        section: &FibreSection,
    ) -> Self {
        let r = [0, 1, 2].map(|l| {
            let mut gpsi = nalgebra::DMatrix::zeros(psi.nrows(), psi.ncols());
            for j in 0..psi.ncols() {
                let mut y = vec![0.0; psi.nrows()];
                fibre[l].mul_add(psi.column(j).as_slice(), 1.0, &mut y);
                gpsi.set_column(j, &nalgebra::DVector::from_vec(y));
            }
            let r = psi.transpose() * gpsi;
            (&r + r.transpose()) * 0.5
        });
        Self {
            r,
            area,
            laws: section.laws,
            sigma0: [0, 1, 2].map(|l| section.laws[l].stress(section.eps0)),
            eps0: section.eps0,
            length: section.length,
        }
    }

    /// Adds −Δσ_l R_l q of every layer to `out`; `work` holds N values.
    pub fn add_forces(&self, q: &[f64], out: &mut [f64], work: &mut [f64]) {
        for l in 0..3 {
            if self.area[l] <= 0.0 {
                continue;
            }
            crate::solver::dense::mul(self.r[l].as_slice(), q.len(), q, work);
            let quad: f64 = q.iter().zip(work.iter()).map(|(a, b)| a * b).sum();
            let e_bar = quad / (2.0 * self.length * self.area[l]);
            let d_sigma = self.laws[l].stress(self.eps0 + e_bar) - self.sigma0[l];
            for (o, w) in out.iter_mut().zip(work.iter()) {
                *o -= d_sigma * w;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::element::simplex_mass_weighted;
    use crate::material::FibreLaw;

    /// ∫NᵀN ⊗ diag(w) of a triangle as a dense matrix: the independent form of
    /// what `element_product` evaluates in place.
    fn element_matrix<const N: usize>(
        area: f64,
        weights: &[f64; 3],
    ) -> nalgebra::SMatrix<f64, N, N> {
        simplex_mass_weighted::<N>(N / 3, area / 12.0, weights)
    }

    #[test]
    fn the_layer_force_is_minus_the_gradient_of_the_layer_energy() {
        // W(q) = Σ_l A_l L ∫₀^ē_l (σ_l(ε₀ + e) − σ_l(ε₀)) de with ē_l = qᵀR_l q/(2 L A_l):
        // a random symmetric positive R per layer, against central differences of W.
        use nalgebra::DMatrix;
        let n = 5;
        let laws = [
            FibreStress::passive(FibreLaw::MUCOSA),
            FibreStress::passive(FibreLaw::LIGAMENT),
            FibreStress::passive(FibreLaw::MUCOSA),
        ];
        let (length, eps0, area) = (0.014, -0.05, [2e-6, 3e-6, 5e-6]);
        let r = [0.3, 0.7, 1.1].map(|s: f64| {
            let a = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j * 3) as f64 * s).sin());
            &a * a.transpose() * 1e-6 + DMatrix::identity(n, n) * 1e-7
        });
        let t = LayerTension {
            r: r.clone(),
            area,
            laws,
            sigma0: [0, 1, 2].map(|l| laws[l].stress(eps0)),
            eps0,
            length,
        };
        let q: Vec<f64> = (0..n).map(|i| 1e-3 * (1.0 + i as f64).cos()).collect();
        let energy = |q: &[f64]| {
            let v = nalgebra::DVector::from_column_slice(q);
            (0..3)
                .map(|l| {
                    let e_bar = (v.transpose() * &r[l] * &v)[(0, 0)] / (2.0 * length * area[l]);
                    let (steps, s0) = (2000, laws[l].stress(eps0));
                    let h = e_bar / steps as f64;
                    let f = |e: f64| laws[l].stress(eps0 + e) - s0;
                    let mut sum = f(0.0) + f(e_bar);
                    for k in 1..steps {
                        sum += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * h);
                    }
                    area[l] * length * sum * h / 3.0
                })
                .sum::<f64>()
        };
        let mut f = vec![0.0; n];
        let mut work = vec![0.0; n];
        t.add_forces(&q, &mut f, &mut work);
        let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(scale > 0.0);
        for i in 0..n {
            let h = 1e-8;
            let (mut up, mut dn) = (q.clone(), q.clone());
            up[i] += h;
            dn[i] -= h;
            let grad = (energy(&up) - energy(&dn)) / (2.0 * h);
            assert!(
                (f[i] + grad).abs() < 1e-5 * scale,
                "{i}: {} vs {}",
                f[i],
                -grad
            );
        }
    }

    #[test]
    fn the_force_is_minus_the_gradient_of_the_fibre_energy() {
        // One element, three DOFs per node: W(u) = A L ∫₀^ē σ(ε₀ + e) de, F = −∇W.
        let law = FibreStress::passive(FibreLaw::MUCOSA);
        let (area, length, eps0) = (2e-7, 0.014, -0.1);
        let w = [2.5e3, 2.5e3, 1.0e4];
        let t = FibreTension::new(
            vec![[
                Some(0),
                Some(1),
                Some(2),
                Some(3),
                Some(4),
                Some(5),
                Some(6),
                Some(7),
                Some(8),
            ]],
            vec![area],
            vec![0],
            FibreSection {
                per_node: 3,
                weights: w,
                laws: [law; 3],
                eps0,
                length,
            },
        );
        let u = [1e-4, -2e-4, 5e-5, 3e-4, 1e-4, -1e-4, 2e-4, 2.5e-4, 0.0];
        let energy = |u: &[f64; 9]| {
            let g = element_matrix::<9>(area, &w);
            let v = nalgebra::SVector::<f64, 9>::from_column_slice(u);
            let e_bar = (v.transpose() * g * v)[(0, 0)] / (2.0 * area * length);
            // ∫₀^ē (σ(ε₀+e) − σ(ε₀)) de by Simpson (fine steps): the part this force carries.
            let n = 2000;
            let h = e_bar / n as f64;
            let s0 = law.stress(eps0);
            let f = |e: f64| law.stress(eps0 + e) - s0;
            let mut sum = f(0.0) + f(e_bar);
            for k in 1..n {
                sum += if k % 2 == 1 { 4.0 } else { 2.0 } * f(k as f64 * h);
            }
            area * length * sum * h / 3.0
        };
        let mut f = vec![0.0; 9];
        t.add_forces(&u, &mut f);
        for i in 0..9 {
            let h = 1e-9;
            let (mut up, mut dn) = (u, u);
            up[i] += h;
            dn[i] -= h;
            let grad = (energy(&up) - energy(&dn)) / (2.0 * h);
            assert!(
                (f[i] + grad).abs() < 1e-6 * f.iter().fold(0.0f64, |m, v| m.max(v.abs())),
                "{i}: {} vs {}",
                f[i],
                -grad
            );
        }
    }
}
