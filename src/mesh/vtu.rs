//! VTK XML unstructured-grid (.vtu) output, ASCII, readable by ParaView.

use super::{Layer, TetMesh, TriMesh};
use std::fmt::Write as _;
use std::io;
use std::path::Path;

/// A per-node field: 1 or 3 components, `values.len() == n_nodes * components`.
pub struct VtuField<'a> {
    pub name: &'a str,
    pub components: usize,
    pub values: &'a [f64],
}

/// VTK cell types.
const VTK_TRIANGLE: u8 = 5;
const VTK_TETRA: u8 = 10;

fn write_cells(
    path: &Path,
    points: &[[f64; 3]],
    cells: &[&[usize]],
    cell_type: u8,
    layers: &[Layer],
    point_fields: &[VtuField],
) -> io::Result<()> {
    let mut s = String::new();
    let (nn, ne) = (points.len(), cells.len());
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    let _ = writeln!(
        s,
        "<UnstructuredGrid><Piece NumberOfPoints=\"{nn}\" NumberOfCells=\"{ne}\">"
    );
    s.push_str("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in points {
        let _ = writeln!(s, "{:e} {:e} {:e}", p[0], p[1], p[2]);
    }
    s.push_str("</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    let mut offset = 0;
    let mut offsets = String::new();
    for c in cells {
        for n in c.iter() {
            let _ = write!(s, "{n} ");
        }
        s.push('\n');
        offset += c.len();
        let _ = write!(offsets, "{offset} ");
    }
    s.push_str("</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    s.push_str(&offsets);
    s.push_str("\n</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    s.push_str(&format!("{cell_type} ").repeat(ne));
    s.push_str("\n</DataArray></Cells>\n<CellData Scalars=\"layer\"><DataArray type=\"Int32\" Name=\"layer\" format=\"ascii\">\n");
    for l in layers {
        let _ = write!(s, "{} ", *l as i32);
    }
    s.push_str("\n</DataArray></CellData>\n<PointData>\n");
    for f in point_fields {
        if f.values.len() != nn * f.components {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "field {} has {} values, expected {}",
                    f.name,
                    f.values.len(),
                    nn * f.components
                ),
            ));
        }
        let _ = writeln!(
            s,
            "<DataArray type=\"Float64\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">",
            f.name, f.components
        );
        for v in f.values {
            let _ = write!(s, "{v:e} ");
        }
        s.push_str("\n</DataArray>\n");
    }
    s.push_str("</PointData>\n</Piece></UnstructuredGrid></VTKFile>\n");
    std::fs::write(path, s)
}

/// Writes a triangle mesh (z = 0) with its layer tags as cell data and the given point data.
pub fn write_vtu(path: &Path, mesh: &TriMesh, point_fields: &[VtuField]) -> io::Result<()> {
    let points: Vec<[f64; 3]> = mesh.nodes.iter().map(|p| [p[0], p[1], 0.0]).collect();
    let cells: Vec<&[usize]> = mesh.triangles.iter().map(|t| &t[..]).collect();
    write_cells(
        path,
        &points,
        &cells,
        VTK_TRIANGLE,
        &mesh.layers,
        point_fields,
    )
}

/// Writes a tetrahedral mesh with its layer tags and the given point data.
pub fn write_tet_vtu(path: &Path, mesh: &TetMesh, point_fields: &[VtuField]) -> io::Result<()> {
    let cells: Vec<&[usize]> = mesh.tets.iter().map(|t| &t[..]).collect();
    write_cells(
        path,
        &mesh.nodes,
        &cells,
        VTK_TETRA,
        &mesh.layers,
        point_fields,
    )
}
