//! `vocalfold mesh`: one fold's section as VTU, with its size and quality.

use super::CliResult;
use crate::mesh::{extrude, mesh_section, write_tet_vtu, write_vtu};
use crate::model::pair::load_profile;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct MeshArgs {
    /// Element size at the medial surface [m].
    #[arg(long, default_value_t = 3e-4)]
    pub mesh_size: f64,
    /// Profile JSON (default: the shipped profile).
    #[arg(long, default_value = "")]
    pub profile: String,
    #[arg(long, default_value = "results/mesh.vtu")]
    pub out: PathBuf,
    /// 2 (section) or 3 (the section extruded along z over the fold length).
    #[arg(long, default_value_t = 2)]
    pub dim: u8,
    /// Element length along z [m] (3D).
    #[arg(long, default_value_t = 1.0e-3)]
    pub z_size: f64,
}

pub fn mesh(a: &MeshArgs) -> CliResult {
    let profile = load_profile(&a.profile, None)?;
    let m = mesh_section(&profile, a.mesh_size)?;
    if let Some(dir) = a.out.parent() {
        std::fs::create_dir_all(dir)?;
    }
    if a.dim == 3 {
        let length = crate::model::Parameters::default().fold_length;
        let t = extrude(&m, length, crate::modal::z_layers(length, a.z_size));
        write_tet_vtu(&a.out, &t, &[])?;
        println!(
            "{} nodes, {} tetrahedra, {} free DOFs (lateral face, anterior and posterior planes fixed), wrote {}",
            t.nodes.len(),
            t.tets.len(),
            3 * (t.nodes.len() - t.fixed_nodes.len()),
            a.out.display()
        );
        return Ok(());
    }
    write_vtu(&a.out, &m, &[])?;
    println!(
        "{} nodes, {} triangles, {} free DOFs, minimum angle {:.1}°, wrote {}",
        m.nodes.len(),
        m.triangles.len(),
        2 * (m.nodes.len() - m.fixed_nodes.len()),
        m.min_angle_deg(),
        a.out.display()
    );
    Ok(())
}
