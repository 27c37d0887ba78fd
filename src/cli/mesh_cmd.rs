//! `vocalfold mesh`: one fold's section as VTU, with its size and quality.

use super::CliResult;
use crate::mesh::{mesh_section, write_vtu};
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
}

pub fn mesh(a: &MeshArgs) -> CliResult {
    let profile = load_profile(&a.profile, None)?;
    let m = mesh_section(&profile, a.mesh_size)?;
    if let Some(dir) = a.out.parent() {
        std::fs::create_dir_all(dir)?;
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
