//! The polyp's mesh: conforming to the fold and confined to its own region, its
//! volume (mass) against the exact integral of the half ellipsoid, converging
//! with the footprint's resolution; and the 2D section through its centre.

use std::collections::HashMap;
use vocalfold::geometry::{LayerProfile, Polyp};
use vocalfold::mesh::{
    fold_section, fold_tets, Layer, PolypJoint, PolypMeshing, TetMesh, DEFAULT_POLYP_INTERVALS,
};

const L: f64 = 0.014;
const H: f64 = 4.5e-4; // the modal study's default section size
const Z_LAYERS: usize = 14; // and z-size 1 mm

fn polyp(a: f64, b: f64, c: f64, shift: f64) -> Polyp {
    Polyp::new(a, b, c, shift)
}

fn meshing(p: Polyp, intervals: usize) -> PolypMeshing {
    joined(p, intervals, PolypJoint::Matched)
}

fn joined(p: Polyp, intervals: usize, joint: PolypJoint) -> PolypMeshing {
    PolypMeshing {
        placed: p.place(&LayerProfile::default_profile(), L).unwrap(),
        intervals,
        attach: true,
        joint,
    }
}

const JOINTS: [PolypJoint; 2] = [PolypJoint::Matched, PolypJoint::Tied];

/// The four faces of a tetrahedron, each's node indices sorted (a face's key).
fn sorted_faces(tet: &[usize; 4]) -> [[usize; 3]; 4] {
    [0, 1, 2, 3].map(|skip| {
        let mut f = [0; 3];
        for (slot, i) in (0..4).filter(|&i| i != skip).enumerate() {
            f[slot] = tet[i];
        }
        f.sort_unstable();
        f
    })
}

fn polyp_volume(m: &TetMesh) -> f64 {
    (0..m.tets.len())
        .filter(|&t| m.layers[t] == Layer::Polyp)
        .map(|t| m.volume(t))
        .sum()
}

/// Polyps that fit on the default fold's medial surface (its closest approach
/// is the middle of a flat strip, x = 2.25 mm, so B ≤ 2.25 mm), over the
/// thesis's states of A, B, C and c.
const FITTING: [(f64, f64, f64, f64); 5] = [
    (0.5e-3, 0.5e-3, 0.5e-3, 0.0),
    (1.5e-3, 1.5e-3, 1.5e-3, 1.17e-3),
    (0.5e-3, 1.5e-3, 2.5e-3, 2.3e-3),
    (2.5e-3, 0.5e-3, 0.5e-3, 3.5e-3),
    (3.5e-3, 2.2e-3, 3.5e-3, 3.5e-3),
];

#[test]
fn polyp_mass_is_within_one_percent_of_two_thirds_pi_abc_rho_and_converges() {
    let profile = LayerProfile::default_profile();
    for ((a, b, c, shift), joint) in FITTING.into_iter().flat_map(|f| JOINTS.map(|j| (f, j))) {
        let p = polyp(a, b, c, shift);
        let nominal = p.nominal_volume() * p.rho;
        let err = |n: usize| {
            let pm = joined(p, n, joint);
            assert!(
                (pm.placed.volume() / p.nominal_volume() - 1.0).abs() < 1e-9,
                "uncut"
            );
            let (_, m) = fold_tets(&profile, H, L, Z_LAYERS, Some(&pm)).unwrap();
            (polyp_volume(&m) * p.rho - nominal).abs() / nominal
        };
        let (default, fine, finer) = (err(DEFAULT_POLYP_INTERVALS), err(32), err(64));
        println!("{joint:?} {p:?}: {default} → {fine} → {finer}");
        assert!(default < 0.01, "{p:?}: mass off by {default}");
        // Converging (the rim's √ makes single steps irregular: over two
        // doublings the error must at least halve).
        assert!(
            finer < 0.5 * default && fine < default,
            "{p:?}: {default} → {fine} → {finer}"
        );
    }
}

#[test]
fn a_polyp_cut_by_the_fold_keeps_the_volume_of_what_is_left() {
    // B = 3.5 mm runs past both edges of the 4.5 mm medial surface.
    let profile = LayerProfile::default_profile();
    let p = polyp(2.5e-3, 3.5e-3, 1.5e-3, 0.0);
    let pm = meshing(p, DEFAULT_POLYP_INTERVALS);
    let exact = pm.placed.volume();
    assert!(exact < 0.9 * p.nominal_volume());
    let (_, m) = fold_tets(&profile, H, L, Z_LAYERS, Some(&pm)).unwrap();
    let rel = polyp_volume(&m) / exact - 1.0;
    assert!(rel.abs() < 0.01, "{rel}");
}

#[test]
fn the_polyp_mesh_conforms_and_stays_in_its_region() {
    let profile = LayerProfile::default_profile();
    let pm = meshing(
        polyp(1.5e-3, 1.0e-3, 1.0e-3, 2.3e-3),
        DEFAULT_POLYP_INTERVALS,
    );
    let (_, m) = fold_tets(&profile, H, L, Z_LAYERS, Some(&pm)).unwrap();
    assert!((0..m.tets.len()).all(|t| m.volume(t) > 0.0));
    // Conforming: no face is shared by more than two tetrahedra, and the faces
    // of the polyp's base are shared by exactly two (one fold, one polyp): no
    // hanging nodes, no gap.
    let mut faces: HashMap<[usize; 3], Vec<Layer>> = HashMap::new();
    for (t, tet) in m.tets.iter().enumerate() {
        for f in sorted_faces(tet) {
            faces.entry(f).or_default().push(m.layers[t]);
        }
    }
    assert!(faces.values().all(|v| v.len() <= 2));
    let interface = faces
        .values()
        .filter(|v| v.len() == 2 && v.contains(&Layer::Polyp) && v.contains(&Layer::Cover))
        .count();
    assert!(interface > 100, "{interface} interface faces");
    // A boundary face of the fold with all nodes under the polyp (h > 0) would
    // be a gap between fold and polyp.
    let placed = pm.placed;
    let fold_nodes = m.levels * m.per_level;
    for (f, v) in &faces {
        if v.len() == 1 && v[0] != Layer::Polyp && f.iter().all(|&n| n < fold_nodes) {
            let under = f.iter().all(|&n| {
                let p = m.nodes[n];
                placed.height(p[0], p[2]) > 0.0 && (p[1] - profile.medial(p[0])).abs() < 1e-12
            });
            assert!(!under, "the fold's face {f:?} under the polyp is exposed");
        }
    }
    // Region: every polyp node lies between the medial surface and the polyp's
    // outer surface; every fold element inside the fold.
    for (t, tet) in m.tets.iter().enumerate() {
        for &n in tet {
            let [x, y, z] = m.nodes[n];
            let surface = profile.medial(x);
            if m.layers[t] == Layer::Polyp {
                assert!(y <= surface + 1e-12 && y >= surface - placed.height(x, z) - 1e-12);
            } else {
                assert!(y >= surface - 1e-12);
            }
        }
    }
    // The wetted surface moved onto the polyp: at the centre it stands C out.
    let k = m.level_nearest(placed.z0);
    let outermost = m.medial[k]
        .iter()
        .map(|&n| profile.medial(m.nodes[n][0]) - m.nodes[n][1])
        .fold(0.0, f64::max);
    assert!((outermost - 1.0e-3).abs() < 0.05e-3, "{outermost}");
}

#[test]
fn the_section_polyp_has_the_half_ellipse_area_and_a_graph_surface() {
    let profile = LayerProfile::default_profile();
    let p = polyp(1.5e-3, 1.0e-3, 0.8e-3, 0.0);
    let pm = meshing(p, DEFAULT_POLYP_INTERVALS);
    let s = fold_section(&profile, H, Some(&pm)).unwrap();
    let area: f64 = (0..s.triangles.len())
        .filter(|&t| s.layers[t] == Layer::Polyp)
        .map(|t| 0.5 * s.twice_area(t))
        .sum();
    let exact = 0.5 * std::f64::consts::PI * p.b * p.c;
    assert!((area / exact - 1.0).abs() < 0.01, "{}", area / exact - 1.0);
    assert!((0..s.triangles.len()).all(|t| s.twice_area(t) > 0.0));
    // The flow model needs the wetted surface as y(x): x strictly increasing.
    let xs: Vec<f64> = s.medial_nodes.iter().map(|&n| s.nodes[n][0]).collect();
    assert!(xs.windows(2).all(|w| w[1] > w[0]));
}

/// The x–z projected area of a triangle (the polyp's columns rise along y).
fn projected_area(m: &TetMesh, f: [usize; 3]) -> f64 {
    let [a, b, c] = f.map(|n| m.nodes[n]);
    0.5 * ((b[0] - a[0]) * (c[2] - a[2]) - (c[0] - a[0]) * (b[2] - a[2])).abs()
}

#[test]
fn the_tied_polyp_is_watertight_over_its_base_and_its_ties_interpolate_fold_faces() {
    let profile = LayerProfile::default_profile();
    for (a, b, c, shift) in FITTING {
        let pm = joined(
            polyp(a, b, c, shift),
            DEFAULT_POLYP_INTERVALS,
            PolypJoint::Tied,
        );
        let (_, m) = fold_tets(&profile, H, L, Z_LAYERS, Some(&pm)).unwrap();
        assert!((0..m.tets.len()).all(|t| m.volume(t) > 0.0));
        assert!(!m.ties.is_empty());
        // Each tie: weights in (0, 1] summing to 1, the node at the weighted
        // masters, the masters fold nodes of the medial surface.
        let fold_nodes = m.levels * m.per_level;
        let medial: std::collections::HashSet<usize> = m.medial.iter().flatten().copied().collect();
        for t in &m.ties {
            let sum: f64 = t.masters.iter().map(|&(_, w)| w).sum();
            assert!((sum - 1.0).abs() < 1e-14 && t.masters.iter().all(|&(_, w)| w > 0.0));
            assert!(t
                .masters
                .iter()
                .all(|&(n, _)| n < fold_nodes && medial.contains(&n)));
            for c in 0..3 {
                let x: f64 = t.masters.iter().map(|&(n, w)| w * m.nodes[n][c]).sum();
                assert!((x - m.nodes[t.node][c]).abs() < 1e-15, "tie position");
            }
        }
        // The polyp region's boundary: the faces on the fold (all nodes fold or
        // tied nodes) and the rest (its outer surface, and a wall where cut).
        // Over the footprint both cover the x–z plane once: equal projected
        // areas, so no overlap and no gap between the stacks.
        let tied: std::collections::HashSet<usize> = m.ties.iter().map(|t| t.node).collect();
        let mut faces: HashMap<[usize; 3], usize> = HashMap::new();
        for (t, tet) in m.tets.iter().enumerate() {
            if m.layers[t] != Layer::Polyp {
                continue;
            }
            for f in sorted_faces(tet) {
                *faces.entry(f).or_default() += 1;
            }
        }
        assert!(faces.values().all(|&c| c <= 2));
        let (mut base, mut outer) = (0.0, 0.0);
        for (f, &count) in &faces {
            if count == 1 {
                if f.iter().all(|n| *n < fold_nodes || tied.contains(n)) {
                    base += projected_area(&m, *f);
                } else {
                    outer += projected_area(&m, *f);
                }
            }
        }
        assert!(
            base > 0.0 && (outer / base - 1.0).abs() < 1e-9,
            "base {base}, outer {outer}"
        );
    }
}

#[test]
fn the_tied_fold_has_no_strain_energy_in_a_rigid_motion() {
    // Every element, fold or polyp, sees a linear field exactly through the
    // ties only if their weights interpolate the fold's faces: K (condensed, no
    // supports) must annihilate the six rigid motions.
    use vocalfold::assembly::tet_matrices_tied;
    use vocalfold::model::{Parameters, LEFT};
    let profile = LayerProfile::default_profile();
    let pm = joined(polyp(1.5e-3, 1.0e-3, 1.0e-3, 1.17e-3), 8, PolypJoint::Tied);
    let (_, mut m) = fold_tets(&profile, 6e-4, L, 8, Some(&pm)).unwrap();
    m.fixed_nodes.clear();
    let (dofs, fm) = tet_matrices_tied(&m, &Parameters::default().region_materials(LEFT));
    assert!(dofs.n_free() < 3 * m.nodes.len(), "tied nodes have no DOFs");
    let scale = fm.k.values().iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for motion in 0..6 {
        let r: Vec<f64> = (0..dofs.n_free())
            .map(|e| {
                let (node, c) = dofs.dof_of(e);
                let p = m.nodes[node];
                if motion < 3 {
                    f64::from(c == motion)
                } else {
                    // Rotation about axis motion − 3: ω × p.
                    let mut w = [0.0; 3];
                    w[motion - 3] = 1.0;
                    let cross = [
                        w[1] * p[2] - w[2] * p[1],
                        w[2] * p[0] - w[0] * p[2],
                        w[0] * p[1] - w[1] * p[0],
                    ];
                    cross[c] / L
                }
            })
            .collect();
        let mut kr = vec![0.0; dofs.n_free()];
        fm.k.mul_add(&r, 1.0, &mut kr);
        let worst = kr.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        assert!(
            worst < 1e-9 * scale,
            "rigid motion {motion}: |K r| = {worst}, max K {scale}"
        );
        // Mass: rᵀ M r of a translation is the total mass, fold + polyp.
        if motion == 0 {
            let mut mr = vec![0.0; dofs.n_free()];
            fm.m.mul_add(&r, 1.0, &mut mr);
            let mass: f64 = r.iter().zip(&mr).map(|(a, b)| a * b).sum();
            let materials = Parameters::default().region_materials(LEFT);
            let exact: f64 = (0..m.tets.len())
                .map(|t| m.volume(t) * materials[m.layers[t] as usize].rho)
                .sum();
            assert!(
                (mass / exact - 1.0).abs() < 1e-12,
                "mass {mass} against {exact}"
            );
        }
    }
}
