//! VTK XML unstructured-grid (.vtu) output, ASCII, readable by ParaView.

use super::TriMesh;
use std::fmt::Write as _;
use std::io;
use std::path::Path;

/// A per-node field: 1 or 3 components, `values.len() == n_nodes * components`.
pub struct VtuField<'a> {
    pub name: &'a str,
    pub components: usize,
    pub values: &'a [f64],
}

/// Writes the mesh (z = 0) with its layer tags as cell data and the given point data.
pub fn write_vtu(path: &Path, mesh: &TriMesh, point_fields: &[VtuField]) -> io::Result<()> {
    let mut s = String::new();
    let (nn, ne) = (mesh.nodes.len(), mesh.triangles.len());
    s.push_str("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
    let _ = writeln!(
        s,
        "<UnstructuredGrid><Piece NumberOfPoints=\"{nn}\" NumberOfCells=\"{ne}\">"
    );
    s.push_str("<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
    for p in &mesh.nodes {
        let _ = writeln!(s, "{:e} {:e} 0", p[0], p[1]);
    }
    s.push_str("</DataArray></Points>\n<Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for t in &mesh.triangles {
        let _ = writeln!(s, "{} {} {}", t[0], t[1], t[2]);
    }
    s.push_str("</DataArray><DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for e in 0..ne {
        let _ = write!(s, "{} ", 3 * (e + 1));
    }
    s.push_str("\n</DataArray><DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    s.push_str(&"5 ".repeat(ne)); // VTK_TRIANGLE
    s.push_str("\n</DataArray></Cells>\n<CellData Scalars=\"layer\"><DataArray type=\"Int32\" Name=\"layer\" format=\"ascii\">\n");
    for l in &mesh.layers {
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
