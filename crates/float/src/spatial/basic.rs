//! The basic solutions of Ḡ y = −w in three dimensions (docs/math.md fact 3): each set B of
//! r = rank(Ḡ) active unit columns whose r-volume exceeds ε (Householder QR), its least-squares
//! solution kept by the residual rule and snapped (the `spatial` module doc, "bases" and
//! "zeros and vertices"), in lexicographic order of the basis.

use super::grasp::{check_tolerance, norm, prepare, rank_and_balance, Prepared3};
use super::{ensure_finite, BasisSolution3, FloatGrasp3, V6};
use crate::basis::BasicSolution;
use crate::{FloatError, Tolerances};

/// Householder QR of the 6 × r matrix with columns `a`; solves min |A y + w| and returns
/// y, or `None` if the r-volume of the columns (|det R|) is ≤ ε. O(36 r). The test's form
/// of [`solve_into`].
#[cfg(test)]
pub(super) fn solve_basis(a: &[&V6], w: &V6, eps: f64) -> Option<Vec<f64>> {
    let mut y = [0.0; 6];
    solve_into(a, w, eps, &mut y).then(|| y[..a.len()].to_vec())
}

/// [`solve_basis`] into `y[..r]`, on the stack (no allocation): whether the columns'
/// r-volume exceeds ε.
fn solve_into(a: &[&V6], w: &V6, eps: f64, y: &mut [f64; 6]) -> bool {
    let r = a.len();
    // Column-major copy, and the right-hand side −ŵ.
    let mut m = [[0.0; 6]; 6];
    for (mc, c) in m.iter_mut().zip(a) {
        *mc = **c;
    }
    let mut b: V6 = w.map(|x| -x);
    let mut volume = 1.0;
    for c in 0..r {
        // Reflect rows c..6 of column c onto e_c.
        let mut v = [0.0; 6];
        let v = &mut v[..6 - c];
        v.copy_from_slice(&m[c][c..6]);
        let alpha = norm(v);
        volume *= alpha;
        if alpha == 0.0 {
            return false;
        }
        let sign = if m[c][c] >= 0.0 { 1.0 } else { -1.0 };
        v[0] += sign * alpha;
        let vv: f64 = v.iter().map(|x| x * x).sum();
        if vv > 0.0 {
            for col in m[..r].iter_mut().skip(c) {
                let d: f64 = (c..6).map(|i| v[i - c] * col[i]).sum::<f64>() * 2.0 / vv;
                for i in c..6 {
                    col[i] -= d * v[i - c];
                }
            }
            let d: f64 = (c..6).map(|i| v[i - c] * b[i]).sum::<f64>() * 2.0 / vv;
            for i in c..6 {
                b[i] -= d * v[i - c];
            }
        }
    }
    if volume <= eps {
        return false;
    }
    // Back substitution R y = (Qᵀ(−ŵ))_{0..r}.
    for i in (0..r).rev() {
        let s: f64 = (i + 1..r).map(|j| m[j][i] * y[j]).sum();
        y[i] = (b[i] - s) / m[i][i];
    }
    true
}

/// |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, Σ|ŷ_j|), as in the planar mirror.
fn residual_ok(a: &[&V6], w: &V6, y: &[f64], eps: f64) -> bool {
    let mut r = *w;
    for (c, &yj) in a.iter().zip(y) {
        for (ri, gi) in r.iter_mut().zip(c.iter()) {
            *ri += yj * gi;
        }
    }
    let size: f64 = y.iter().map(|v| v.abs()).sum();
    y.iter().all(|v| v.is_finite()) && norm(&r) <= eps * size.max(1.0)
}

/// Every accepted basis of r active columns with its snapped solution (engine units), in
/// lexicographic order of the basis. O(C(n_a, r)) solves; [`for_each_basic_solution`]
/// collected.
pub(super) fn basic_solutions_prepared(
    prep: &Prepared3,
    rank: usize,
    eps: f64,
) -> Vec<BasicSolution> {
    let mut out = Vec::new();
    for_each_basic_solution(prep, rank, eps, |basis, y| {
        out.push(BasicSolution {
            basis: basis.to_vec(),
            y: y.to_vec(),
        })
    });
    out
}

/// Calls `f(basis, ŷ)` for every accepted basis of r active columns, in lexicographic order
/// of the basis, with its snapped solution (engine units, length 3k). O(C(n_a, r)) solves of
/// O(36 r) each; no allocation per basis (one buffer of 3k values, reset at the basis's own
/// entries).
pub(super) fn for_each_basic_solution(
    prep: &Prepared3,
    rank: usize,
    eps: f64,
    mut f: impl FnMut(&[usize], &[f64]),
) {
    let act = prep.active_indices();
    let n = prep.cols.len();
    if rank == 0 || act.len() < rank || rank > 6 {
        return;
    }
    let mut pick: Vec<usize> = (0..rank).collect();
    let mut basis = [0usize; 6];
    let mut y = vec![0.0; n];
    let mut y_b = [0.0; 6];
    loop {
        for (b, &p) in basis.iter_mut().zip(&pick) {
            *b = act[p];
        }
        let basis = &basis[..rank];
        let mut a: [&V6; 6] = [&prep.cols[basis[0]]; 6];
        for (slot, &j) in a.iter_mut().zip(basis) {
            *slot = &prep.cols[j];
        }
        let a = &a[..rank];
        if solve_into(a, &prep.wrench, eps, &mut y_b)
            && residual_ok(a, &prep.wrench, &y_b[..rank], eps)
        {
            for (&j, &v) in basis.iter().zip(&y_b) {
                y[j] = v;
            }
            let zeta = eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            for &j in basis {
                if y[j].abs() <= zeta {
                    y[j] = 0.0;
                }
            }
            f(basis, &y);
            for &j in basis {
                y[j] = 0.0;
            }
        }
        // Next r-subset of 0..act.len() in lexicographic order.
        let na = act.len();
        let mut i = rank;
        while i > 0 && pick[i - 1] == na - rank + i - 1 {
            i -= 1;
        }
        if i == 0 {
            break;
        }
        pick[i - 1] += 1;
        for j in i..rank {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// Every accepted basis and its solution y (caller's units, length 3k), in lexicographic
/// order of the basis; not deduplicated. `Unbalanced` when U is empty.
pub fn basic_solutions3(
    g: &FloatGrasp3,
    wrench: V6,
    tol: &Tolerances,
) -> Result<Vec<BasisSolution3>, FloatError> {
    let eps = check_tolerance(tol)?;
    let prep = prepare(g, Some(wrench))?;
    let rank = rank_and_balance(&prep, eps, true)?;
    let out: Vec<BasisSolution3> = basic_solutions_prepared(&prep, rank, eps)
        .into_iter()
        .map(|s| {
            let y = prep.to_user_units(&s.y);
            (s.basis, y)
        })
        .collect();
    ensure_finite(out.iter().flat_map(|(_, y)| y.iter()))?;
    Ok(out)
}
