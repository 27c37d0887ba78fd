//! The fold's natural frequencies: 3D against 2D, dense against sparse.
//!
//! The 2D section with the anterior–posterior string term assumes u_x, u_y ∝
//! sin(πz/L) with no motion along z. The 3D fold can relax its longitudinal shear
//! through u_z, so it is softer. Second, independent models test that reading:
//! the 3D fold with u_z ≡ 0 must come close to the string model, the 3D fold
//! between diaphragms to the Fourier section, and the clamped Ritz section
//! (w ∝ sin 2πz/L) to the clamped 3D fold.

use vocalfold::assembly::{tet_matrices, DofMap, FoldMatrices};
use vocalfold::geometry::LayerProfile;
use vocalfold::mesh::{extrude, mesh_section};
use vocalfold::modal::{fold_modes, ApModel, Dim, ModalSpec};
use vocalfold::model::{Parameters, LEFT};
use vocalfold::solver::{dense_modes, lanczos_modes, lowest_modes};

fn spec(dim: Dim, section_size: f64, z_size: f64, ap: ApModel) -> ModalSpec {
    let p = Parameters::default();
    ModalSpec {
        dim,
        section_size,
        z_size,
        materials: p.region_materials(LEFT),
        length: p.posture_length(),
        ap,
        prestress: [0.0; 3],
        polyp: None,
    }
}

#[test]
fn dense_and_sparse_eigensolvers_agree_to_1e_8() {
    let profile = LayerProfile::default_profile();
    // A 3D fold small enough for the dense path (1,107 DOFs) but a real one.
    let r = fold_modes(&profile, &spec(Dim::Three, 1e-3, 2.8e-3, ApModel::None), 1).unwrap();
    let dense = dense_modes(&r.k, &r.m, 8).unwrap();
    let sparse = lanczos_modes(&r.k, &r.m, 8, 0.0).unwrap();
    for (d, s) in dense.eigenvalues.iter().zip(&sparse.eigenvalues) {
        assert!((d - s).abs() <= 1e-8 * d, "dense {d} vs sparse {s}");
    }
    // Same shapes up to sign, both M-normalised: |φ_dᵀ M φ_s| = 1.
    for (pd, ps) in dense.vectors.iter().zip(&sparse.vectors) {
        let mut mps = vec![0.0; ps.len()];
        r.m.mul_add(ps, 1.0, &mut mps);
        let c: f64 = pd.iter().zip(&mps).map(|(a, b)| a * b).sum();
        assert!((c.abs() - 1.0).abs() < 1e-6, "overlap {c}");
    }
}

#[test]
fn the_2d_fundamental_against_the_3d_fold() {
    let profile = LayerProfile::default_profile();
    let p = Parameters::default();
    let mats = p.region_materials(LEFT);
    let f2 = fold_modes(&profile, &spec(Dim::Two, 3e-4, 0.0, ApModel::String), 1)
        .unwrap()
        .modes
        .frequencies_hz()[0];
    let f2_no_ap = fold_modes(&profile, &spec(Dim::Two, 3e-4, 0.0, ApModel::None), 1)
        .unwrap()
        .modes
        .frequencies_hz()[0];
    let section = mesh_section(&profile, 4e-4).unwrap();
    let tets = extrude(&section, p.posture_length(), 14);
    let mut fixed = vec![false; tets.nodes.len()];
    tets.fixed_nodes.iter().for_each(|&n| fixed[n] = true);
    let free3 = DofMap::new(tets.nodes.len(), 3, &tets.fixed_nodes);
    let no_uz = DofMap::with_fixed(tets.nodes.len(), 3, |n, c| fixed[n] || c == 2);
    let f3 = |dofs: &DofMap| {
        let FoldMatrices { k, m, .. } = tet_matrices(&tets, dofs, &mats);
        lowest_modes(&k, &m, 1).unwrap().frequencies_hz()[0]
    };
    let (f3_free, f3_no_uz) = (f3(&free3), f3(&no_uz));
    let f2_clamped = fold_modes(&profile, &spec(Dim::Two, 3e-4, 0.0, ApModel::Clamped), 1)
        .unwrap()
        .modes
        .frequencies_hz()[0];
    eprintln!(
        "2D: string term {f2:.1} Hz, clamped Ritz section {f2_clamped:.1} Hz, no term {f2_no_ap:.1} Hz; \
         3D: {f3_free:.1} Hz, with u_z = 0 {f3_no_uz:.1} Hz"
    );
    // The 2D section whose anterior–posterior term lets w relax (w ∝ sin 2πz/L,
    // clamped ends) reproduces the 3D fundamental within 10 %.
    assert!(
        (f2_clamped - f3_free).abs() < 0.10 * f3_free,
        "{f2_clamped} vs {f3_free}"
    );
    // The string term is what carries the 2D fundamental.
    assert!(f2 > 4.0 * f2_no_ap);
    // 3D without longitudinal motion: within 10 % of 2D (a sin(πz/L) shape, but clamped ends).
    assert!((f3_no_uz - f2).abs() < 0.10 * f2, "{f3_no_uz} vs {f2}");
    // Longitudinal motion softens the 3D fold.
    assert!(f3_free < f3_no_uz);
}

#[test]
fn the_fourier_section_matches_the_3d_fold_between_diaphragms() {
    // u, v ∝ sin(πz/L), w ∝ cos(πz/L) is exact for ends with u = v = 0 and w free;
    // the 3D fold with those end conditions is an independent discretisation of it.
    let profile = LayerProfile::default_profile();
    let p = Parameters::default();
    let mats = p.region_materials(LEFT);
    let f2 = fold_modes(&profile, &spec(Dim::Two, 4e-4, 0.0, ApModel::Fourier), 3)
        .unwrap()
        .modes
        .frequencies_hz();
    let section = mesh_section(&profile, 4e-4).unwrap();
    let tets = extrude(&section, p.posture_length(), 14);
    let mut lateral = vec![false; tets.nodes.len()];
    for k in 0..tets.levels {
        section
            .fixed_nodes
            .iter()
            .for_each(|&n| lateral[tets.node_at(k, n)] = true);
    }
    let end = |n: usize| n / tets.per_level == 0 || n / tets.per_level == tets.levels - 1;
    let diaphragm = DofMap::with_fixed(tets.nodes.len(), 3, |n, c| lateral[n] || (end(n) && c < 2));
    let FoldMatrices { k, m, .. } = tet_matrices(&tets, &diaphragm, &mats);
    let f3 = lowest_modes(&k, &m, 1).unwrap().frequencies_hz()[0];
    eprintln!(
        "Fourier section {:.2} Hz, 3D between diaphragms {f3:.2} Hz",
        f2[0]
    );
    // The 3D tetrahedra are stiffer at this size (they converge from above): a few per cent.
    assert!(f3 >= f2[0] && f3 < 1.05 * f2[0], "{f3} vs {}", f2[0]);
}

#[test]
fn the_fmu_section_has_f1_to_f4_within_5_percent_of_the_3d_fold() {
    // The FMU's 2D model (clamped Ritz section) against the 3D fold with the same
    // materials and the same fibre prestress of the default posture. The 3D fold
    // converges from above (linear tetrahedra), so it is taken at a fine mesh
    // (section 0.3 mm, z 0.6 mm) and its error estimated from a coarser one.
    let profile =
        vocalfold::model::pair::load_profile(&Parameters::default().profile_file, None).unwrap();
    let p = Parameters::default();
    let with_prestress = |dim, h, z| ModalSpec {
        prestress: p.prestress(LEFT),
        ..spec(dim, h, z, ApModel::Clamped)
    };
    let f2 = fold_modes(&profile, &with_prestress(Dim::Two, p.mesh_size, 0.0), 4)
        .unwrap()
        .modes
        .frequencies_hz();
    let f3 = fold_modes(&profile, &with_prestress(Dim::Three, 3e-4, 6e-4), 4)
        .unwrap()
        .modes
        .frequencies_hz();
    eprintln!("2D {f2:.1?} Hz, 3D {f3:.1?} Hz");
    for k in 0..4 {
        assert!(
            (f2[k] - f3[k]).abs() < 0.05 * f3[k],
            "mode {}: 2D {:.2} Hz vs 3D {:.2} Hz",
            k + 1,
            f2[k],
            f3[k]
        );
    }
}
