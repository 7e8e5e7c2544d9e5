//! The basic solutions of Ḡ y = −w in three dimensions (docs/math.md fact 3): each set B of
//! r = rank(Ḡ) active unit columns whose r-volume exceeds ε (Householder QR), its least-squares
//! solution kept by the residual rule and snapped (the `spatial` module doc, "bases" and
//! "zeros and vertices"), in lexicographic order of the basis.

use super::grasp::{check_tolerance, norm, prepare, rank_and_balance, Prepared3};
use super::{ensure_finite, BasisSolution3, FloatGrasp3, V6};
use crate::basis::BasicSolution;
use crate::{FloatError, Tolerances};
use std::ops::ControlFlow;

/// Householder QR of the 6 × r matrix with columns `a`; solves min |A y + w| and returns
/// y, or `None` if the r-volume of the columns (|det R|) is ≤ ε. O(36 r). The test's form
/// of [`solve_into`].
#[cfg(test)]
pub(super) fn solve_basis(a: &[&V6], w: &V6, eps: f64) -> Option<Vec<f64>> {
    let mut y = [0.0; 6];
    solve_into(a, w, eps, &mut y).then(|| y[..a.len()].to_vec())
}

/// [`solve_basis`] into `y[..r]`, on the stack (no allocation): whether the columns'
/// r-volume exceeds ε. The one-basis QR that [`for_each_basic_solution`] shares out over
/// prefixes (the tests compare the two).
#[cfg(test)]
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
        });
        ControlFlow::Continue(())
    });
    out
}

/// Calls `f(basis, ŷ)` for every accepted basis of r active columns, in lexicographic order
/// of the basis, with its snapped solution (engine units, length 3k), until `f` breaks.
///
/// The bases are visited depth first and share their prefixes: Householder QR is column by
/// column (reflection c is made from column c after reflections 0 … c − 1, and a column's
/// entries are changed only by the reflections before it and its own), so a prefix's
/// reflections, its reflected −ŵ and its volume are computed once for every basis that
/// starts with it. Each column then undergoes, in the same order, the same floating-point
/// operations as in the one-basis QR ([`solve_into`], the tests' reference), so every
/// solution is bitwise the same; a prefix with a zero column norm rejects its whole
/// subtree, as the one-basis QR rejects each of its bases. Per basis at the last level:
/// r − 1 reflections of one column (O(6r)), its own, the back substitution (O(r²)) and the
/// residual (O(6r)), against O(36r) for a QR from scratch. No allocation per basis (one
/// buffer of 3k values, reset at the basis's own entries).
pub(super) fn for_each_basic_solution(
    prep: &Prepared3,
    rank: usize,
    eps: f64,
    mut f: impl FnMut(&[usize], &[f64]) -> ControlFlow<()>,
) {
    let act = prep.active_indices();
    if rank == 0 || act.len() < rank || rank > 6 {
        return;
    }
    let mut sweep = Sweep {
        prep,
        act: &act,
        rank,
        eps,
        basis: [0; 6],
        refl: [[0.0; 6]; 6],
        vv: [0.0; 6],
        b: [[0.0; 6]; 7],
        volume: [1.0; 7],
        r_cols: [[0.0; 6]; 6],
        y: vec![0.0; prep.cols.len()],
        y_b: [0.0; 6],
    };
    sweep.b[0] = prep.wrench.map(|x| -x);
    let _ = sweep.descend(0, 0, &mut f);
}

/// The depth-first state of [`for_each_basic_solution`]: for each prefix level c, the
/// reflection vector (rows c … 5, stored from 0) and its squared length, −ŵ after the
/// reflections before c, the volume so far, and R's column c.
struct Sweep<'a> {
    prep: &'a Prepared3,
    act: &'a [usize],
    rank: usize,
    eps: f64,
    basis: [usize; 6],
    refl: [[f64; 6]; 6],
    vv: [f64; 6],
    b: [[f64; 6]; 7],
    volume: [f64; 7],
    r_cols: [[f64; 6]; 6],
    y: Vec<f64>,
    y_b: [f64; 6],
}

/// x ← H x on rows c … 5 for the reflection (v, vv) of level c, as [`solve_into`] applies it.
#[inline(always)]
fn reflect(c: usize, v: &[f64; 6], vv: f64, x: &mut [f64; 6]) {
    if vv > 0.0 {
        let d: f64 = (c..6).map(|i| v[i - c] * x[i]).sum::<f64>() * 2.0 / vv;
        for i in c..6 {
            x[i] -= d * v[i - c];
        }
    }
}

impl Sweep<'_> {
    fn descend(
        &mut self,
        c: usize,
        from: usize,
        f: &mut impl FnMut(&[usize], &[f64]) -> ControlFlow<()>,
    ) -> ControlFlow<()> {
        let (r, na) = (self.rank, self.act.len());
        for p in from..=na - (r - c) {
            let j = self.act[p];
            let mut t = self.prep.cols[j];
            for l in 0..c {
                reflect(l, &self.refl[l], self.vv[l], &mut t);
            }
            let mut v = [0.0; 6];
            v[..6 - c].copy_from_slice(&t[c..6]);
            let alpha = norm(&v[..6 - c]);
            if alpha == 0.0 {
                continue;
            }
            self.volume[c + 1] = self.volume[c] * alpha;
            let sign = if t[c] >= 0.0 { 1.0 } else { -1.0 };
            v[0] += sign * alpha;
            let vv: f64 = v[..6 - c].iter().map(|x| x * x).sum();
            reflect(c, &v, vv, &mut t);
            let mut b = self.b[c];
            reflect(c, &v, vv, &mut b);
            (self.refl[c], self.vv[c], self.b[c + 1]) = (v, vv, b);
            self.r_cols[c] = t;
            self.basis[c] = j;
            if c + 1 < r {
                self.descend(c + 1, p + 1, f)?;
            } else if self.volume[r] > self.eps {
                self.leaf(f)?;
            }
        }
        ControlFlow::Continue(())
    }

    /// The basis in `basis[..r]` has passed the volume test: back substitution, the
    /// residual rule, snapping, and the call.
    fn leaf(&mut self, f: &mut impl FnMut(&[usize], &[f64]) -> ControlFlow<()>) -> ControlFlow<()> {
        let r = self.rank;
        let (m, b, y) = (&self.r_cols, &self.b[r], &mut self.y_b);
        for i in (0..r).rev() {
            let s: f64 = (i + 1..r).map(|j| m[j][i] * y[j]).sum();
            y[i] = (b[i] - s) / m[i][i];
        }
        let basis = &self.basis[..r];
        let mut a: [&V6; 6] = [&self.prep.cols[basis[0]]; 6];
        for (slot, &j) in a.iter_mut().zip(basis) {
            *slot = &self.prep.cols[j];
        }
        if !residual_ok(&a[..r], &self.prep.wrench, &y[..r], self.eps) {
            return ControlFlow::Continue(());
        }
        for (&j, &v) in basis.iter().zip(y.iter()) {
            self.y[j] = v;
        }
        let zeta = self.eps * self.y.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
        for &j in basis {
            if self.y[j].abs() <= zeta {
                self.y[j] = 0.0;
            }
        }
        let flow = f(basis, &self.y);
        for &j in basis {
            self.y[j] = 0.0;
        }
        flow
    }
}

/// [`for_each_basic_solution`] by a QR from scratch per basis ([`solve_into`]): the
/// tests' reference, which the sweep must match bit for bit.
#[cfg(test)]
pub(super) fn for_each_basic_solution_plain(
    prep: &Prepared3,
    rank: usize,
    eps: f64,
    mut f: impl FnMut(&[usize], &[f64]) -> ControlFlow<()>,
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
            let flow = f(basis, &y);
            for &j in basis {
                y[j] = 0.0;
            }
            if flow.is_break() {
                return;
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
