//! Basic solutions of Ḡ y = −w (MATH.md fact 3): for each set B of r = rank(Ḡ) linearly
//! independent columns, y_B = −Ḡ_B⁻¹ w on B and 0 elsewhere. The distinct ones are exactly
//! the vertices of P̄; the ones conforming to a tope X are the vertices of U ∩ K̄_X.
//!
//! Cost: C(2k, r) bases, each a 3×3 determinant and solve (Cramer's rule) — O(k³) solves.

use crate::grasp::GraspMatrix;
use crate::linalg::{cross, det3, dot3, rank, solve_square};
use polybound_exact::OrderedField;

/// A basic solution and the basis (sorted column indices) that produced it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BasicSolution<F> {
    pub basis: Vec<usize>,
    pub y: Vec<F>,
}

/// Every basic solution, one per basis (the same point may come from several bases).
/// `w` must be in the range of Ḡ (check with [`GraspMatrix::balances`]).
pub fn basic_solutions<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 3]) -> Vec<BasicSolution<F>> {
    let n = g.dim();
    let r = g.rank();
    let mut out = Vec::new();
    if r == 3 {
        for a in 0..n {
            for b in a + 1..n {
                let bc = cross(&g.columns[a], &g.columns[b]);
                if bc.iter().all(|x| x.is_zero()) {
                    continue;
                }
                for c in b + 1..n {
                    if let Some(y) = cramer(g, [a, b, c], w) {
                        out.push(BasicSolution {
                            basis: vec![a, b, c],
                            y,
                        });
                    }
                }
            }
        }
    } else {
        // Rank 2 (the contacts cannot resist some wrench): pick two independent rows; since
        // w is in the range, solving those rows solves all three.
        let rows = g.rows();
        let pair = [(0, 1), (0, 2), (1, 2)]
            .into_iter()
            .find(|&(i, j)| rank(&[rows[i].clone(), rows[j].clone()]) == r);
        let Some((i, j)) = pair else { return out };
        for a in 0..n {
            for b in a + 1..n {
                let m = vec![
                    vec![rows[i][a].clone(), rows[i][b].clone()],
                    vec![rows[j][a].clone(), rows[j][b].clone()],
                ];
                if let Some(s) = solve_square(&m, &[-w[i].clone(), -w[j].clone()]) {
                    let mut y = vec![F::zero(); n];
                    y[a] = s[0].clone();
                    y[b] = s[1].clone();
                    out.push(BasicSolution {
                        basis: vec![a, b],
                        y,
                    });
                }
            }
        }
    }
    out
}

/// y with Ḡ_B y_B = −w by Cramer's rule; `None` when the columns are dependent.
fn cramer<F: OrderedField>(
    g: &GraspMatrix<F>,
    [a, b, c]: [usize; 3],
    w: &[F; 3],
) -> Option<Vec<F>> {
    let (ga, gb, gc) = (&g.columns[a], &g.columns[b], &g.columns[c]);
    let d = det3(ga, gb, gc);
    if d.is_zero() {
        return None;
    }
    let mw = [-w[0].clone(), -w[1].clone(), -w[2].clone()];
    // x_a = det(−w, gb, gc)/d etc.
    let ya = dot3(&mw, &cross(gb, gc)) / &d;
    let yb = dot3(ga, &cross(&mw, gc)) / &d;
    let yc = dot3(ga, &cross(gb, &mw)) / &d;
    let mut y = vec![F::zero(); g.dim()];
    y[a] = ya;
    y[b] = yb;
    y[c] = yc;
    Some(y)
}

/// The distinct points among `sols`, sorted lexicographically.
pub fn distinct_points<F: OrderedField>(sols: &[BasicSolution<F>]) -> Vec<Vec<F>> {
    let mut pts: Vec<Vec<F>> = sols.iter().map(|s| s.y.clone()).collect();
    pts.sort();
    pts.dedup();
    pts
}
