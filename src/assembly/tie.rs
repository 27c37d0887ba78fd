//! Matrices of a fold with tied nodes (a tied polyp, `mesh::tied_polyp`; the medial
//! nodes between the fold-air interface's stations, `model::fold::interface_ties`).
//! A tied node has no DOFs of its own: u_tied = Σ w_k u(master_k). With the
//! free DOFs of the extended mesh (tied nodes included) written as u_ext = P u,
//! every matrix becomes Pᵀ A_ext P: the energy of the tied field, exactly. The
//! condensed matrices share one pattern, as the assembled ones do.

use super::{tet_matrices, DofMap, FoldMatrices, RegionMaterials, SymMatrix};
use crate::mesh::{TetMesh, Tie};
use faer::sparse::{Pair, SparseColMat, SymbolicSparseColMat};

/// The free DOFs (fixed and tied nodes eliminated) and K, M and the fibre
/// matrices of `mesh` on them. Without ties: `tet_matrices` as it is.
pub fn tet_matrices_tied(mesh: &TetMesh, materials: &RegionMaterials) -> (DofMap, FoldMatrices) {
    let dofs = DofMap::new(mesh.nodes.len(), 3, &mesh.fixed_nodes);
    let ext = tet_matrices(mesh, &dofs, materials);
    condense_ties(mesh.nodes.len(), dofs, ext, &mesh.ties)
}

/// The matrices `ext` on the free DOFs `dofs` of `n_nodes` nodes, with the
/// `ties`' nodes eliminated (every component of a tied node the same weighted
/// sum of its masters' components; masters are not tied): the reduced DOF map
/// and Pᵀ A P of each matrix. Without ties: `dofs` and `ext` as they are.
pub fn condense_ties(
    n_nodes: usize,
    dofs: DofMap,
    ext: FoldMatrices,
    ties: &[Tie],
) -> (DofMap, FoldMatrices) {
    if ties.is_empty() {
        return (dofs, ext);
    }
    let mut tie_of = vec![None; n_nodes];
    for (i, t) in ties.iter().enumerate() {
        tie_of[t.node] = Some(i);
    }
    let reduced = DofMap::with_fixed(n_nodes, dofs.per_node(), |node, c| {
        dofs.eq(node, c).is_none() || tie_of[node].is_some()
    });
    // P by rows: each extended equation as a weighted sum of free ones.
    let image: Vec<Vec<(usize, f64)>> = (0..dofs.n_free())
        .map(|e| {
            let (node, c) = dofs.dof_of(e);
            match tie_of[node] {
                Some(t) => ties[t]
                    .masters
                    .iter()
                    .filter_map(|&(m, w)| reduced.eq(m, c).map(|i| (i, w)))
                    .collect(),
                None => vec![(reduced.eq(node, c).expect("a free node"), 1.0)],
            }
        })
        .collect();
    let condensed = Condensation::new(&ext.k, &image, reduced.n_free());
    let fm = FoldMatrices {
        k: condensed.apply(&ext.k),
        m: condensed.apply(&ext.m),
        fibre: [0, 1, 2].map(|l| condensed.apply(&ext.fibre[l])),
    };
    (reduced, fm)
}

/// Pᵀ A P for matrices A on one pattern: the target pattern and, for each of
/// its contributions, the source entry and the weight wᵢ wⱼ.
struct Condensation {
    symbolic: SymbolicSparseColMat<usize>,
    argsort: faer::sparse::Argsort<usize>,
    source: Vec<usize>,
    weight: Vec<f64>,
}

impl Condensation {
    fn new(pattern: &SymMatrix, image: &[Vec<(usize, f64)>], n: usize) -> Self {
        let sym = pattern.mat.symbolic();
        let (ptr, rows) = (sym.col_ptr(), sym.row_idx());
        let (mut pairs, mut source, mut weight) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..pattern.n() {
            for (k, &i) in rows.iter().enumerate().take(ptr[j + 1]).skip(ptr[j]) {
                for &(jj, wj) in &image[j] {
                    for &(ii, wi) in &image[i] {
                        pairs.push(Pair { row: ii, col: jj });
                        source.push(k);
                        weight.push(wi * wj);
                    }
                }
            }
        }
        let (symbolic, argsort) =
            SymbolicSparseColMat::try_new_from_indices(n, n, &pairs).expect("condensed pattern");
        Self {
            symbolic,
            argsort,
            source,
            weight,
        }
    }

    fn apply(&self, a: &SymMatrix) -> SymMatrix {
        let v = a.values();
        let vals: Vec<f64> = self
            .source
            .iter()
            .zip(&self.weight)
            .map(|(&k, &w)| w * v[k])
            .collect();
        SymMatrix {
            mat: SparseColMat::new_from_argsort(self.symbolic.clone(), &self.argsort, &vals)
                .expect("condensed values"),
        }
    }
}
