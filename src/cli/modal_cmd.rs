//! `vocalfold modal`: natural frequencies and mode shapes of one fold, 2D or 3D.

use super::CliResult;
use crate::assembly::SymMatrix;
use crate::geometry::Polyp;
use crate::mesh::{write_tet_vtu, write_vtu, Layer, PolypJoint, VtuField, DEFAULT_POLYP_INTERVALS};
use crate::modal::{
    fold_modes, fold_modes_polyp_alphas, plot_mode_outlines, ApModel, Dim, FoldMesh, FoldModal,
    ModalPolyp, ModalSpec,
};
use crate::model::pair::load_profile;
use crate::model::{Simulation, LEFT};
use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(clap::Args)]
pub struct ModalArgs {
    /// 2 (plane-strain section) or 3 (extruded fold).
    #[arg(long, default_value_t = 3)]
    pub dim: u8,
    /// Number of modes.
    #[arg(long, default_value_t = 4)]
    pub modes: usize,
    /// Section element size at the medial surface [m].
    #[arg(long, default_value_t = 4.5e-4)]
    pub mesh_size: f64,
    /// Element length along z [m] (3D). The defaults give 7,488 DOFs in 3D
    /// (the thesis's converged mesh had 7,314).
    #[arg(long, default_value_t = 1.0e-3)]
    pub z_size: f64,
    /// 2D: the anterior–posterior model: none, string (G_z (π/L)² ∫NᵀN dA, as the
    /// FMU), fourier (u, v ∝ sin(πz/L), w ∝ cos(πz/L): diaphragm ends) or clamped
    /// (u, v ∝ sin(πz/L), w ∝ sin(2πz/L): a Ritz model of clamped ends).
    #[arg(long, default_value = "string")]
    pub ap: String,
    /// Material and geometry parameters as NAME=VALUE (as `simulate --set`).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output folder for modes.json, modes.vtu and modes.png.
    #[arg(long, default_value = "results/modal")]
    pub out_dir: PathBuf,
    /// Also write K, M (Matrix Market) and the mesh for outside tools to DIR.
    #[arg(long, value_name = "DIR")]
    pub export_matrices: Option<PathBuf>,
    /// Intervals across the polyp's footprint (with `--set left.polyp=true`).
    #[arg(long, default_value_t = DEFAULT_POLYP_INTERVALS)]
    pub polyp_intervals: usize,
    /// 3D: how the polyp's mesh joins the fold's: matched (the fold refined over
    /// the footprint, sharing the polyp's base nodes; as the fold in time) or tied
    /// (the fold's own unrefined mesh, the polyp on a subdivision of the faces
    /// under it, its base nodes tied to them: a cheaper check, right for small and
    /// flat polyps, half the shift of tall ones; README, The polyp).
    #[arg(long, default_value = "matched")]
    pub polyp_mesh: String,
    /// With a polyp set: mesh as for it but leave it off (the healthy fold on
    /// the same mesh, the reference for the polyp's frequency shifts).
    #[arg(long)]
    pub healthy_reference: bool,
    /// Write modes.json only (no VTU, no PNG): for studies of many cases.
    #[arg(long)]
    pub json_only: bool,
    /// 3D, with a polyp: solve at each of these polyp stiffnesses α_P
    /// (comma-separated) on the one mesh they share, the first directly, the
    /// others from its factor and Ritz vectors (to the same backward error, a
    /// fraction of the time); writes alpha_sweep.json (one modes.json entry per value) and
    /// modes.json of the first.
    #[arg(long, value_delimiter = ',', value_name = "A1,A2,...")]
    pub polyp_alphas: Vec<f64>,
    /// Instead of one mesh: the convergence study (3D, section sizes 1.2 → 0.23 mm,
    /// z-size twice the section size), written as convergence.csv and convergence.json.
    #[arg(long)]
    pub convergence: bool,
}

/// Section sizes [m] of the convergence series (z-size = 2 × section size).
pub const CONVERGENCE_SERIES: [f64; 7] = [1.2e-3, 8e-4, 6e-4, 4.5e-4, 3.5e-4, 2.8e-4, 2.3e-4];

/// The spec from the model's parameters (materials of the left fold, fold length).
pub fn spec_from(
    sim: &Simulation,
    dim: Dim,
    mesh_size: f64,
    z_size: f64,
    ap: ApModel,
) -> ModalSpec {
    let p = &sim.params;
    ModalSpec {
        dim,
        section_size: mesh_size,
        z_size,
        materials: p.region_materials(LEFT),
        length: p.posture_length(),
        ap,
        prestress: p.prestress(LEFT),
        polyp: p.polyp_of(LEFT).map(|polyp| ModalPolyp {
            polyp,
            intervals: DEFAULT_POLYP_INTERVALS,
            attach: true,
            joint: PolypJoint::Matched,
        }),
    }
}

pub fn modal(a: &ModalArgs) -> CliResult {
    let dim = match a.dim {
        2 => Dim::Two,
        3 => Dim::Three,
        d => return Err(format!("--dim {d}: must be 2 or 3").into()),
    };
    let mut sim = Simulation::new(None);
    super::apply_settings(&mut sim, &a.set)?;
    let profile = load_profile(&sim.params.profile_file, None)?;
    std::fs::create_dir_all(&a.out_dir)?;
    if a.convergence {
        return convergence(&sim, &profile, a);
    }
    let ap = match a.ap.as_str() {
        "none" => ApModel::None,
        "string" => ApModel::String,
        "fourier" => ApModel::Fourier,
        "clamped" => ApModel::Clamped,
        other => {
            return Err(format!("--ap {other}: must be none, string, fourier or clamped").into())
        }
    };
    let mut spec = spec_from(&sim, dim, a.mesh_size, a.z_size, ap);
    if sim.params.polyp_on[1] {
        return Err("modal analyses one fold, the left: set the polyp as left.polyp".into());
    }
    let joint = match a.polyp_mesh.as_str() {
        "tied" => PolypJoint::Tied,
        "matched" => PolypJoint::Matched,
        other => return Err(format!("--polyp-mesh {other}: must be tied or matched").into()),
    };
    if let Some(mp) = spec.polyp.as_mut() {
        if !(2..=200).contains(&a.polyp_intervals) {
            return Err(
                format!("--polyp-intervals {}: must be 2 to 200", a.polyp_intervals).into(),
            );
        }
        mp.intervals = a.polyp_intervals;
        mp.attach = !a.healthy_reference;
        mp.joint = joint;
        if joint == PolypJoint::Tied && dim == Dim::Three && a.export_matrices.is_some() {
            return Err(
                "--export-matrices writes the matrices of node-matched meshes: add \
                        --polyp-mesh matched"
                    .into(),
            );
        }
    } else if a.healthy_reference {
        return Err("--healthy-reference needs a polyp to mesh for (--set left.polyp=true)".into());
    }
    let results = if a.polyp_alphas.is_empty() {
        vec![(spec.clone(), fold_modes(&profile, &spec, a.modes)?)]
    } else {
        let mp = match (dim, spec.polyp) {
            (Dim::Three, Some(mp)) if !a.healthy_reference => mp,
            _ => {
                return Err(
                    "--polyp-alphas needs --dim 3 and a polyp (--set left.polyp=true), \
                            without --healthy-reference"
                        .into(),
                )
            }
        };
        let levels = fold_modes_polyp_alphas(&profile, &spec, a.modes, &a.polyp_alphas)?;
        a.polyp_alphas
            .iter()
            .zip(levels)
            .map(|(&alpha, r)| {
                let mut s = spec.clone();
                s.polyp = Some(ModalPolyp {
                    polyp: Polyp { alpha, ..mp.polyp },
                    ..mp
                });
                (s, r)
            })
            .collect()
    };
    for (_, r) in &results {
        print_modes(a, r);
    }
    let entries: Vec<serde_json::Value> = results
        .iter()
        .map(|(s, r)| modes_json(a, dim, s, r))
        .collect();
    if !a.polyp_alphas.is_empty() {
        std::fs::write(
            a.out_dir.join("alpha_sweep.json"),
            serde_json::to_string_pretty(&serde_json::json!({ "cases": entries }))?,
        )?;
    }
    let (_, r) = &results[0];
    std::fs::write(
        a.out_dir.join("modes.json"),
        serde_json::to_string_pretty(&entries[0])?,
    )?;
    if a.json_only {
        println!("wrote {}/modes.json", a.out_dir.display());
        return Ok(());
    }
    write_shapes_vtu(&a.out_dir.join("modes.vtu"), r)?;
    let shapes: Vec<_> = (0..a.modes.min(4))
        .map(|i| r.mid_coronal_shape(i))
        .collect();
    plot_mode_outlines(&a.out_dir.join("modes.png"), &r.section, &shapes)?;
    if let Some(dir) = &a.export_matrices {
        export_matrices(dir, r)?;
        println!(
            "wrote K.mtx, M.mtx, nodes.csv, elements.csv, dofs.csv to {}",
            dir.display()
        );
    }
    println!(
        "wrote {}/modes.json, modes.vtu, modes.png",
        a.out_dir.display()
    );
    Ok(())
}

/// The frequencies of one solution, on stdout.
fn print_modes(a: &ModalArgs, r: &FoldModal) {
    println!(
        "{}D fold, {} DOFs, eigen-solution {:.3} s (assembly {:.3} s)",
        a.dim,
        r.dofs.n_free(),
        r.solve_seconds,
        r.assembly_seconds
    );
    println!("mode  frequency [Hz]");
    for (i, fi) in r.modes.frequencies_hz().iter().enumerate() {
        println!("{:4}  {:12.3}", i + 1, fi);
    }
}

/// modes.json of one solution `r` of `spec`.
fn modes_json(a: &ModalArgs, dim: Dim, spec: &ModalSpec, r: &FoldModal) -> serde_json::Value {
    let f = r.modes.frequencies_hz();
    serde_json::json!({
        "dim": a.dim,
        "dofs": r.dofs.n_free(),
        "mesh_size_m": a.mesh_size,
        "z_size_m": if dim == Dim::Three { Some(a.z_size) } else { None },
        "ap_model": if dim == Dim::Two { Some(a.ap.as_str()) } else { None },
        "frequencies_hz": f,
        "eigenvalues_rad2_per_s2": r.modes.eigenvalues,
        "assembly_seconds": r.assembly_seconds,
        "solve_seconds": r.solve_seconds,
        "nnz_K": r.k.values().len(),
        "healthy_reference": a.healthy_reference,
        "polyp": spec.polyp.zip(r.polyp).map(|(mp, placed)| {
            let (p, n) = (mp.polyp, mp.intervals);
            // The 2D section stands for a polyp uniform along the fold length.
            let mesh_mass = r.region_volume(Layer::Polyp) * p.rho;
            serde_json::json!({
                "A_m": p.a, "B_m": p.b, "C_m": p.c, "c_m": p.shift, "x_offset_m": p.x_offset,
                "alpha": p.alpha, "rho_kg_m3": p.rho, "nu": p.nu,
                "centre_x_m": placed.x0, "centre_z_m": placed.z0,
                "footprint_intervals": n,
                "mesh_joint": if dim == Dim::Three { Some(a.polyp_mesh.as_str()) } else { None },
                "mass_mesh_kg": mesh_mass,
                "mass_exact_kg": if dim == Dim::Three { Some(placed.volume() * p.rho) } else { None },
                "mass_two_thirds_pi_abc_rho_kg": p.nominal_volume() * p.rho,
            })
        }),
    })
}

/// The first four 3D frequencies against DOFs, and where they settle within 1 %.
fn convergence(
    sim: &Simulation,
    profile: &crate::geometry::LayerProfile,
    a: &ModalArgs,
) -> CliResult {
    let bar = indicatif::ProgressBar::new(CONVERGENCE_SERIES.len() as u64);
    let mut rows: Vec<(usize, f64, Vec<f64>, f64)> = vec![];
    for &h in &CONVERGENCE_SERIES {
        let r = fold_modes(
            profile,
            &spec_from(sim, Dim::Three, h, 2.0 * h, ApModel::None),
            4,
        )?;
        rows.push((
            r.dofs.n_free(),
            h,
            r.modes.frequencies_hz(),
            r.solve_seconds,
        ));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mut csv = std::fs::File::create(a.out_dir.join("convergence.csv"))?;
    writeln!(
        csv,
        "dofs,mesh_size_m,z_size_m,f1_hz,f2_hz,f3_hz,f4_hz,solve_seconds"
    )?;
    println!("    DOFs   h [mm]   f1       f2       f3       f4 [Hz]   max change");
    let mut settled: Option<usize> = None;
    for (i, (dofs, h, f, t)) in rows.iter().enumerate() {
        writeln!(
            csv,
            "{dofs},{h:e},{:e},{},{},{},{},{t}",
            2.0 * h,
            f[0],
            f[1],
            f[2],
            f[3]
        )?;
        let change = (i > 0).then(|| {
            (0..4)
                .map(|k| (f[k] - rows[i - 1].2[k]).abs() / f[k])
                .fold(0.0, f64::max)
        });
        if settled.is_none() && change.is_some_and(|c| c < 0.01) {
            settled = Some(rows[i - 1].0);
        }
        println!(
            "{dofs:8}  {:6.3}  {:7.2}  {:7.2}  {:7.2}  {:7.2}   {}",
            h * 1e3,
            f[0],
            f[1],
            f[2],
            f[3],
            change.map_or("-".into(), |c| format!("{:.2} %", 100.0 * c))
        );
    }
    let json = serde_json::json!({
        "series": rows.iter().map(|(d, h, f, t)| serde_json::json!({"dofs": d, "mesh_size_m": h, "z_size_m": 2.0 * h, "frequencies_hz": f, "solve_seconds": t})).collect::<Vec<_>>(),
        "dofs_from_which_next_refinement_changes_all_four_by_less_than_1_percent": settled,
    });
    std::fs::write(
        a.out_dir.join("convergence.json"),
        serde_json::to_string_pretty(&json)?,
    )?;
    match settled {
        Some(d) => {
            println!("the first four frequencies change by < 1 % on refining beyond {d} DOFs")
        }
        None => println!("no refinement in the series changed all four frequencies by < 1 %"),
    }
    println!(
        "wrote {}/convergence.csv, convergence.json",
        a.out_dir.display()
    );
    Ok(())
}

fn write_shapes_vtu(path: &Path, r: &FoldModal) -> std::io::Result<()> {
    let shapes: Vec<Vec<f64>> = (0..r.modes.vectors.len())
        .map(|i| r.nodal_shape(i))
        .collect();
    let names: Vec<String> = (0..shapes.len())
        .map(|i| format!("mode{}", i + 1))
        .collect();
    let fields: Vec<VtuField> = shapes
        .iter()
        .zip(&names)
        .map(|(s, n)| VtuField {
            name: n,
            components: 3,
            values: s,
        })
        .collect();
    match &r.mesh {
        FoldMesh::Two(m) => write_vtu(path, m, &fields),
        FoldMesh::Three(m) => write_tet_vtu(path, m, &fields),
    }
}

/// Matrix Market, symmetric, lower triangle, 1-based.
fn write_mtx(path: &Path, a: &SymMatrix) -> std::io::Result<()> {
    let mut w = std::io::BufWriter::new(std::fs::File::create(path)?);
    let sym = a.mat.symbolic();
    let (ptr, rows, vals) = (sym.col_ptr(), sym.row_idx(), a.values());
    let entries: Vec<(usize, usize, f64)> = (0..a.n())
        .flat_map(|j| {
            (ptr[j]..ptr[j + 1])
                .filter(move |&k| rows[k] >= j)
                .map(move |k| (rows[k], j, vals[k]))
        })
        .collect();
    writeln!(w, "%%MatrixMarket matrix coordinate real symmetric")?;
    writeln!(w, "% written by vocalfold; free DOFs only (see dofs.csv)")?;
    writeln!(w, "{} {} {}", a.n(), a.n(), entries.len())?;
    for (i, j, v) in entries {
        writeln!(w, "{} {} {:.17e}", i + 1, j + 1, v)?;
    }
    w.flush()
}

fn export_matrices(dir: &Path, r: &FoldModal) -> std::io::Result<()> {
    std::fs::create_dir_all(dir)?;
    write_mtx(&dir.join("K.mtx"), &r.k)?;
    write_mtx(&dir.join("M.mtx"), &r.m)?;
    let mut nodes = std::io::BufWriter::new(std::fs::File::create(dir.join("nodes.csv"))?);
    let mut elems = std::io::BufWriter::new(std::fs::File::create(dir.join("elements.csv"))?);
    match &r.mesh {
        FoldMesh::Two(m) => {
            writeln!(nodes, "x_m,y_m")?;
            for p in &m.nodes {
                writeln!(nodes, "{:e},{:e}", p[0], p[1])?;
            }
            writeln!(elems, "n0,n1,n2,layer")?;
            for (t, l) in m.triangles.iter().zip(&m.layers) {
                writeln!(elems, "{},{},{},{}", t[0], t[1], t[2], *l as i32)?;
            }
        }
        FoldMesh::Three(m) => {
            writeln!(nodes, "x_m,y_m,z_m")?;
            for p in &m.nodes {
                writeln!(nodes, "{:e},{:e},{:e}", p[0], p[1], p[2])?;
            }
            writeln!(elems, "n0,n1,n2,n3,layer")?;
            for (t, l) in m.tets.iter().zip(&m.layers) {
                writeln!(elems, "{},{},{},{},{}", t[0], t[1], t[2], t[3], *l as i32)?;
            }
        }
    }
    // Every nodal DOF and its equation (-1: fixed), so K and M map back to the mesh.
    let mut dofs = std::io::BufWriter::new(std::fs::File::create(dir.join("dofs.csv"))?);
    writeln!(dofs, "node,component,equation")?;
    let n_nodes = match &r.mesh {
        FoldMesh::Two(m) => m.nodes.len(),
        FoldMesh::Three(m) => m.nodes.len(),
    };
    for n in 0..n_nodes {
        for c in 0..r.dofs.per_node() {
            writeln!(dofs, "{n},{c},{}", r.dofs.eq(n, c).map_or(-1, |e| e as i64))?;
        }
    }
    nodes.flush()?;
    elems.flush()?;
    dofs.flush()
}
