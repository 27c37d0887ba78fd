//! The outline of the coronal section and a PNG of mode shapes on it, positive
//! and negative (as the thesis's Fig. 2.13). Drawn with plotters' bitmap
//! backend without text (no font dependency); the README explains the panels.

use crate::mesh::TriMesh;
use plotters::prelude::*;
use std::collections::HashMap;
use std::path::Path;

/// The section's boundary nodes as one closed loop (counter-clockwise).
pub fn boundary_loop(mesh: &TriMesh) -> Vec<usize> {
    // Boundary edges are used by one triangle; keep them in that triangle's direction.
    let mut count: HashMap<(usize, usize), usize> = HashMap::new();
    for t in &mesh.triangles {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            *count.entry((a.min(b), a.max(b))).or_default() += 1;
        }
    }
    let mut next: HashMap<usize, usize> = HashMap::new();
    for t in &mesh.triangles {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            if count[&(a.min(b), a.max(b))] == 1 {
                next.insert(a, b);
            }
        }
    }
    let start = mesh.medial_nodes[0];
    let mut lp = vec![start];
    let mut cur = next[&start];
    while cur != start && lp.len() <= next.len() {
        lp.push(cur);
        cur = next[&cur];
    }
    lp
}

/// Draws, for each mode, the rest outline (grey) and the outline displaced by
/// ±`scale`·φ (blue +, red −), panels left to right, in section coordinates
/// (x up, medial surface on the left).
pub fn plot_mode_outlines(
    path: &Path,
    section: &TriMesh,
    shapes: &[Vec<[f64; 2]>],
) -> Result<(), String> {
    let lp = boundary_loop(section);
    let (w, h) = (340u32 * shapes.len().max(1) as u32, 260u32);
    let root = BitMapBackend::new(path, (w, h)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let panels = root.split_evenly((1, shapes.len().max(1)));
    let (ymin, ymax) = lp
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &n| {
            (a.min(section.nodes[n][1]), b.max(section.nodes[n][1]))
        });
    let (xmin, xmax) = lp
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &n| {
            (a.min(section.nodes[n][0]), b.max(section.nodes[n][0]))
        });
    let size = (ymax - ymin).max(xmax - xmin);
    for (panel, shape) in panels.iter().zip(shapes) {
        let umax = shape.iter().fold(0.0f64, |m, u| m.max(u[0].hypot(u[1])));
        let scale = if umax > 0.0 { 0.15 * size / umax } else { 0.0 };
        let (pw, ph) = panel.dim_in_pixel();
        let pad = 20.0;
        let s = ((pw as f64 - 2.0 * pad) / (1.3 * (ymax - ymin)))
            .min((ph as f64 - 2.0 * pad) / (1.5 * (xmax - xmin)));
        let px = |p: [f64; 2]| -> (i32, i32) {
            // Horizontal: y (medial on the left, lateral on the right); vertical: x (inferior at the bottom).
            let cx = pw as f64 / 2.0 + (p[1] - 0.5 * (ymin + ymax)) * s;
            let cy = ph as f64 / 2.0 - (p[0] - 0.5 * (xmin + xmax)) * s;
            (cx as i32, cy as i32)
        };
        for (sign, color) in [
            (0.0, RGBColor(160, 160, 160)),
            (1.0, RGBColor(30, 80, 200)),
            (-1.0, RGBColor(210, 40, 40)),
        ] {
            let mut pts: Vec<(i32, i32)> = lp
                .iter()
                .map(|&n| {
                    let p = section.nodes[n];
                    px([
                        p[0] + sign * scale * shape[n][0],
                        p[1] + sign * scale * shape[n][1],
                    ])
                })
                .collect();
            pts.push(pts[0]);
            panel
                .draw(&PathElement::new(pts, color.stroke_width(2)))
                .map_err(|e| e.to_string())?;
        }
    }
    root.present().map_err(|e| e.to_string())
}
