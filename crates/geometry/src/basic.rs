//! Basic solutions of Ḡ y = −w (docs/math.md fact 3): for each set B of r = rank(Ḡ)
//! linearly independent columns, y_B = −Ḡ_B⁻¹ w on B (restricted to r independent rows of
//! Ḡ, which solve all W rows when w is in the range) and 0 elsewhere. The distinct ones are exactly
//! the vertices of P̄; the ones conforming to a tope X are the vertices of U ∩ K̄_X.
//!
//! Cost: C(n, r) candidate bases over the n hyperplane columns (active, nonzero), each an
//! r × r elimination — O(k³) planar, O(k⁶) spatial. The streamed route
//! (`polybound_kernel::Stream`) enumerates the same bases in the same order without
//! elimination; this one is the reference and the route of reports that list vertices.

use crate::grasp::GraspMatrix;
use crate::linalg::solve_square;
use polybound_exact::OrderedField;

/// A basic solution and the basis (sorted column indices) that produced it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BasicSolution<F> {
    pub basis: Vec<usize>,
    pub y: Vec<F>,
}

/// Every basic solution, one per basis in lexicographic order of the basis (the same point
/// may come from several bases). `w` must be in the range of Ḡ (check with
/// [`GraspMatrix::balances`]).
pub fn basic_solutions<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
) -> Vec<BasicSolution<F>> {
    let rows = g.independent_rows();
    let r = rows.len();
    let cols = g.hyperplanes();
    let rhs: Vec<F> = rows.iter().map(|&i| -w[i].clone()).collect();
    let mut out = Vec::new();
    if r == 0 || cols.len() < r {
        return out;
    }
    let n = cols.len();
    let mut pick: Vec<usize> = (0..r).collect();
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
        // next r-subset of 0..n in lexicographic order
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
