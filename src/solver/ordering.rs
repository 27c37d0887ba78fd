//! Geometric nested dissection: a fill-reducing ordering for the 3D meshes,
//! whose sparse Cholesky fills badly under AMD (≈ 1,000 entries a row at 40k
//! DOFs). Nodes are split at the median coordinate along the axis whose vertex
//! separator (the nodes of one half adjacent to the other) is smallest; both
//! halves are ordered recursively, the separator last. DOFs follow their node.

use crate::assembly::{DofMap, SymMatrix};

/// Sets of this many nodes or fewer are ordered as they come.
const LEAF: usize = 48;

/// An ordering of the free equations, `order[new] = old`.
pub fn nested_dissection(points: &[[f64; 3]], dofs: &DofMap, a: &SymMatrix) -> Vec<usize> {
    let n_nodes = points.len();
    // Node adjacency from the matrix pattern.
    let sym = a.mat.symbolic();
    let (ptr, rows) = (sym.col_ptr(), sym.row_idx());
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n_nodes];
    for j in 0..a.n() {
        let nj = dofs.dof_of(j).0;
        for &i in &rows[ptr[j]..ptr[j + 1]] {
            let ni = dofs.dof_of(i).0;
            if ni != nj {
                adj[nj].push(ni);
            }
        }
    }
    for l in &mut adj {
        l.sort_unstable();
        l.dedup();
    }
    let free_nodes: Vec<usize> = (0..n_nodes)
        .filter(|&n| (0..dofs.per_node()).any(|c| dofs.eq(n, c).is_some()))
        .collect();
    let mut side = vec![0u8; n_nodes];
    let mut node_order = Vec::with_capacity(free_nodes.len());
    dissect(free_nodes, points, &adj, &mut side, &mut node_order);
    node_order
        .iter()
        .flat_map(|&n| (0..dofs.per_node()).filter_map(move |c| dofs.eq(n, c)))
        .collect()
}

type Split = (usize, Vec<usize>, Vec<usize>, Vec<usize>);

fn dissect(
    nodes: Vec<usize>,
    points: &[[f64; 3]],
    adj: &[Vec<usize>],
    side: &mut [u8],
    out: &mut Vec<usize>,
) {
    if nodes.len() <= LEAF {
        out.extend(nodes);
        return;
    }
    // (separator size, A, B without the separator, separator) of the best axis.
    let mut best: Option<Split> = None;
    for axis in [0usize, 1, 2] {
        let coord = |n: usize| points[n][axis];
        let mut coords: Vec<f64> = nodes.iter().map(|&n| coord(n)).collect();
        let mid = coords.len() / 2;
        let (_, &mut median, _) = coords.select_nth_unstable_by(mid, f64::total_cmp);
        let (mut a, mut b): (Vec<usize>, Vec<usize>) =
            nodes.iter().partition(|&&n| coord(n) < median);
        if a.is_empty() || b.is_empty() {
            continue;
        }
        // Mark sides: 1 = A, 2 = B; the separator is B's nodes with a neighbour in A.
        a.iter().for_each(|&n| side[n] = 1);
        b.iter().for_each(|&n| side[n] = 2);
        let (sep, rest): (Vec<usize>, Vec<usize>) = b
            .drain(..)
            .partition(|&n| adj[n].iter().any(|&m| side[m] == 1));
        nodes.iter().for_each(|&n| side[n] = 0);
        b = rest;
        a.shrink_to_fit();
        if best.as_ref().is_none_or(|(s, ..)| sep.len() < *s) {
            best = Some((sep.len(), a, b, sep));
        }
    }
    match best {
        Some((_, a, b, sep)) => {
            dissect(a, points, adj, side, out);
            dissect(b, points, adj, side, out);
            out.extend(sep);
        }
        None => out.extend(nodes),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::assembly::tet_matrices;
    use crate::geometry::LayerProfile;
    use crate::mesh::{extrude, mesh_section};
    use crate::model::{Parameters, LEFT};
    use crate::solver::SparseCholesky;
    use faer::sparse::linalg::cholesky::{factorize_symbolic_cholesky, SymmetricOrdering};
    use faer::Side;

    #[test]
    fn nested_dissection_is_a_permutation_that_fills_less_than_amd_and_solves() {
        let section = mesh_section(&LayerProfile::default_profile(), 3.5e-4).unwrap();
        let mesh = extrude(&section, 0.014, 20);
        let dofs = DofMap::new(mesh.nodes.len(), 3, &mesh.fixed_nodes);
        let p = Parameters::default();
        let k = tet_matrices(&mesh, &dofs, &p.region_materials(LEFT)).k;
        let order = nested_dissection(&mesh.nodes, &dofs, &k);
        let mut seen = vec![false; k.n()];
        order.iter().for_each(|&i| seen[i] = true);
        assert!(order.len() == k.n() && seen.iter().all(|&s| s));
        let amd = factorize_symbolic_cholesky(
            k.mat.symbolic(),
            Side::Lower,
            SymmetricOrdering::Amd,
            Default::default(),
        )
        .unwrap();
        let symbolic = SparseCholesky::analyse_with(&k, Some(&order)).unwrap();
        assert!(
            symbolic.len_val() < amd.len_val(),
            "ND {} vs AMD {}",
            symbolic.len_val(),
            amd.len_val()
        );
        // The factor with that ordering solves K x = b.
        let factor = SparseCholesky::factor(symbolic, &k).unwrap();
        let x: Vec<f64> = (0..k.n())
            .map(|i| ((i * 7919) % 101) as f64 / 101.0 - 0.5)
            .collect();
        let mut b = vec![0.0; k.n()];
        k.mul_add(&x, 1.0, &mut b);
        factor.solve_in_place(&mut b, &mut factor.workspace());
        let err = b
            .iter()
            .zip(&x)
            .map(|(a, c)| (a - c).abs())
            .fold(0.0, f64::max);
        assert!(err < 1e-6, "solution error {err:e}");
    }
}
