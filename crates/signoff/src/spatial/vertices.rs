//! The finite point set whose convex hull is conv P̄(W) of a three-dimensional grasp
//! (docs/math.md facts 4 and 7): the distinct basic solutions at every wrench vertex, each with
//! the wrench vertex and the basis that produced it.
//!
//! Cost: per wrench vertex, C(n, r) r × r eliminations (n ≤ 3k active columns, r = rank Ḡ
//! ≤ 6; `polybound_geometry::basic_solutions`), then O(C(n, r) log C(n, r)) comparisons to
//! drop repeated points.

use polybound_exact::OrderedField;
use polybound_geometry::{basic_solutions, GraspMatrix};
use std::collections::BTreeMap;
use std::fmt;

/// A basic solution y_B(w_r) ∈ P̄(w_r): a point of the finite set whose hull is conv P̄(W).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SetVertex<F> {
    /// 0-based index into the wrench vertices.
    pub wrench: usize,
    /// The first basis (sorted column indices, in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change, 3 coordinates per contact (u1, v1, n1, u2, …).
    pub y: Vec<F>,
}

/// A wrench vertex the contacts cannot balance (w outside the range of Ḡ).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unbalanced {
    /// 0-based index into the wrench vertices.
    pub wrench: usize,
    /// rank Ḡ (< 6, else every wrench is balanced).
    pub rank: usize,
}

impl fmt::Display for Unbalanced {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the contacts cannot balance wrench vertex {}: the grasp matrix has rank {} and the wrench is outside its range",
            self.wrench + 1,
            self.rank
        )
    }
}
impl std::error::Error for Unbalanced {}

/// The distinct basic solutions at every wrench vertex, ordered by wrench vertex and then
/// lexicographically by value. A point cannot come from two wrench vertices (Ḡy = −w
/// determines w), so the list has no repeats.
///
/// A grasp matrix of rank 0 (every column zero) has no basis; its only "basic solution" of
/// Ḡy = 0 is y = 0 (listed with an empty basis), and it balances only w = 0.
pub fn set_vertices<F: OrderedField>(
    g: &GraspMatrix<F, 6>,
    wrenches: &[[F; 6]],
) -> Result<Vec<SetVertex<F>>, Unbalanced> {
    let mut out = Vec::new();
    let rank = g.rank();
    for (r, w) in wrenches.iter().enumerate() {
        if !g.balances(w) {
            return Err(Unbalanced { wrench: r, rank });
        }
        let mut first: BTreeMap<Vec<F>, Vec<usize>> = BTreeMap::new();
        for s in basic_solutions(g, w) {
            first.entry(s.y).or_insert(s.basis);
        }
        if first.is_empty() {
            first.insert(vec![F::zero(); g.dim()], Vec::new());
        }
        out.extend(first.into_iter().map(|(y, basis)| SetVertex {
            wrench: r,
            basis,
            y,
        }));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;
    use polybound_geometry::SpatialContact;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }
    fn v3(a: i64, b: i64, c: i64) -> [Rational; 3] {
        [r(a), r(b), r(c)]
    }

    /// Three vertical frictionless contacts under a table: rank 3, so a horizontal force is
    /// not balanced.
    fn three_legs() -> GraspMatrix<Rational, 6> {
        let c = |x: i64, y: i64| SpatialContact {
            position: v3(x, y, 0),
            normal: v3(0, 0, 1),
            tangents: [v3(1, 0, 0), v3(0, 1, 0)],
            frictionless: true,
        };
        GraspMatrix::spatial(&[c(0, 0), c(1, 0), c(0, 1)])
    }

    #[test]
    fn unbalanced_wrench_is_named() {
        let g = three_legs();
        let down = [r(0), r(0), r(-3), r(0), r(0), r(0)];
        let side = [r(1), r(0), r(0), r(0), r(0), r(0)];
        let e = set_vertices(&g, &[down.clone(), side]).unwrap_err();
        assert_eq!(e, Unbalanced { wrench: 1, rank: 3 });
        assert!(e.to_string().contains("wrench vertex 2"));
        // Gravity 3 through (0, 0): the legs carry (3, 0, 0) — by hand: the moments about
        // the x and y axes vanish only with the load on the first leg.
        let vs = set_vertices(&g, &[down]).unwrap();
        assert_eq!(vs.len(), 1);
        let mut y = vec![r(0); 9];
        y[2] = r(3);
        assert_eq!(vs[0].y, y);
        assert_eq!(vs[0].basis, vec![2, 5, 8]);
    }
}
