//! The finite point set whose convex hull is conv P̄(W): the distinct basic solutions at
//! each wrench vertex, with provenance.

use polybound_exact::OrderedField;
use polybound_geometry::{basic_solutions, GraspMatrix};
use std::collections::BTreeMap;
use std::fmt;

/// A basic solution y_B(w_r) ∈ P̄(w_r).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Vertex<F> {
    /// 0-based index into the wrench vertices.
    pub wrench_vertex: usize,
    /// The first basis (sorted column indices, in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change, interleaved (t1, n1, …).
    pub y: Vec<F>,
}

/// A wrench vertex the contacts cannot balance (Ḡ has rank 2 and w is outside its range).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unbalanced {
    /// 0-based index into the wrench vertices.
    pub wrench_vertex: usize,
    pub rank: usize,
}

impl fmt::Display for Unbalanced {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the contacts cannot balance wrench vertex {}: the grasp matrix has rank {} and the wrench is outside its range",
            self.wrench_vertex + 1,
            self.rank
        )
    }
}
impl std::error::Error for Unbalanced {}

/// The distinct basic solutions at every wrench vertex, ordered by wrench vertex and then
/// lexicographically by value. A point cannot come from two wrench vertices (Ḡy = −w
/// determines w), so the list has no repeats.
pub fn vertices<F: OrderedField>(
    g: &GraspMatrix<F>,
    wrench_vertices: &[[F; 3]],
) -> Result<Vec<Vertex<F>>, Unbalanced> {
    let mut out = Vec::new();
    for (r, w) in wrench_vertices.iter().enumerate() {
        if !g.balances(w) {
            return Err(Unbalanced {
                wrench_vertex: r,
                rank: g.rank(),
            });
        }
        let mut first: BTreeMap<Vec<F>, Vec<usize>> = BTreeMap::new();
        for s in basic_solutions(g, w) {
            first.entry(s.y).or_insert(s.basis);
        }
        out.extend(first.into_iter().map(|(y, basis)| Vertex {
            wrench_vertex: r,
            basis,
            y,
        }));
    }
    Ok(out)
}
