//! Basic solutions of Ḡ y = −w in R⁶ (MATH.md facts 3 and 7): for each set B of
//! r = rank(Ḡ) linearly independent columns, y_B = −Ḡ_B⁻¹ w on B (restricted to r
//! independent rows of Ḡ) and 0 elsewhere. The distinct ones are the vertices of P̄.
//!
//! Cost: C(n, r) candidate bases over the n active columns (n ≤ 3k, r ≤ 6), each an r × r
//! elimination: O(C(3k, 6)) small solves.

use crate::grasp::GraspMatrix;
use polybound_exact::OrderedField;
use polybound_geometry::linalg::{row_reduce, solve_square};

/// A basic solution and the basis (sorted column indices) that produced it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BasicSolution<F> {
    pub basis: Vec<usize>,
    pub y: Vec<F>,
}

/// Indices of r linearly independent rows of Ḡ (r = rank).
pub fn independent_rows<F: OrderedField>(g: &GraspMatrix<F>) -> Vec<usize> {
    // Row-reduce Ḡᵀ (columns of Ḡ as rows): its pivot columns are independent rows of Ḡ.
    let mut t: Vec<Vec<F>> = g.columns.iter().map(|c| c.to_vec()).collect();
    row_reduce(&mut t)
}

/// Every basic solution, one per basis (the same point may come from several bases).
/// `w` must be in the range of Ḡ (check with [`GraspMatrix::balances`]).
pub fn basic_solutions<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 6]) -> Vec<BasicSolution<F>> {
    let rows = independent_rows(g);
    let r = rows.len();
    let cols: Vec<usize> = (0..g.dim())
        .filter(|&j| g.active[j] && g.columns[j].iter().any(|x| !x.is_zero()))
        .collect();
    let rhs: Vec<F> = rows.iter().map(|&i| -w[i].clone()).collect();
    let mut out = Vec::new();
    if r == 0 {
        return out;
    }
    let mut pick: Vec<usize> = (0..r).collect();
    if cols.len() < r {
        return out;
    }
    loop {
        let basis: Vec<usize> = pick.iter().map(|&p| cols[p]).collect();
        let m: Vec<Vec<F>> = rows
            .iter()
            .map(|&i| basis.iter().map(|&j| g.columns[j][i].clone()).collect())
            .collect();
        if let Some(s) = solve_square(&m, &rhs) {
            let mut y = vec![F::zero(); g.dim()];
            for (&j, v) in basis.iter().zip(s) {
                y[j] = v;
            }
            out.push(BasicSolution { basis, y });
        }
        // next r-subset of 0..cols.len() in lexicographic order
        let n = cols.len();
        let mut i = r;
        while i > 0 && pick[i - 1] == n - r + i - 1 {
            i -= 1;
        }
        if i == 0 {
            break;
        }
        pick[i - 1] += 1;
        for j in i..r {
            pick[j] = pick[j - 1] + 1;
        }
    }
    out
}

/// The distinct points among `sols`, sorted lexicographically.
pub fn distinct_points<F: OrderedField>(sols: &[BasicSolution<F>]) -> Vec<Vec<F>> {
    let mut pts: Vec<Vec<F>> = sols.iter().map(|s| s.y.clone()).collect();
    pts.sort();
    pts.dedup();
    pts
}
