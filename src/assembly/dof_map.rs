//! Numbering of the free degrees of freedom. Fixed DOFs (Dirichlet q = 0,
//! thesis eq. 2.49) get no equation: "neglect mapping the element values".

/// Maps (node, component) to the index of a free equation.
#[derive(Debug, Clone)]
pub struct DofMap {
    per_node: usize,
    map: Vec<Option<usize>>,
    /// (node, component) of each free equation.
    inverse: Vec<(usize, usize)>,
    n_free: usize,
}

impl DofMap {
    /// `fixed_nodes` have all `per_node` components fixed.
    pub fn new(n_nodes: usize, per_node: usize, fixed_nodes: &[usize]) -> Self {
        let mut fixed = vec![false; n_nodes];
        for &n in fixed_nodes {
            fixed[n] = true;
        }
        Self::with_fixed(n_nodes, per_node, |node, _| fixed[node])
    }

    /// Component `c` of `node` is fixed where `is_fixed(node, c)`.
    pub fn with_fixed(
        n_nodes: usize,
        per_node: usize,
        is_fixed: impl Fn(usize, usize) -> bool,
    ) -> Self {
        let mut map = Vec::with_capacity(n_nodes * per_node);
        let mut inverse = Vec::new();
        for node in 0..n_nodes {
            for c in 0..per_node {
                map.push(if is_fixed(node, c) {
                    None
                } else {
                    inverse.push((node, c));
                    Some(inverse.len() - 1)
                });
            }
        }
        let n_free = inverse.len();
        Self {
            per_node,
            map,
            inverse,
            n_free,
        }
    }

    pub fn n_free(&self) -> usize {
        self.n_free
    }
    pub fn per_node(&self) -> usize {
        self.per_node
    }
    /// The free equation of component `c` of `node`, or None if fixed.
    pub fn eq(&self, node: usize, c: usize) -> Option<usize> {
        self.map[node * self.per_node + c]
    }
    /// The (node, component) of free equation `eq`.
    pub fn dof_of(&self, eq: usize) -> (usize, usize) {
        self.inverse[eq]
    }
    /// Equations of an element's DOFs in element order (node-major).
    pub fn element_eqs<const N: usize>(&self, nodes: &[usize]) -> [Option<usize>; N] {
        std::array::from_fn(|k| self.eq(nodes[k / self.per_node], k % self.per_node))
    }
    /// Expands a free-DOF vector to all nodal DOFs (fixed ones are 0).
    pub fn expand(&self, free: &[f64]) -> Vec<f64> {
        self.map
            .iter()
            .map(|e| e.map_or(0.0, |i| free[i]))
            .collect()
    }
}
