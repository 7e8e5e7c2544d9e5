//! A stiffness that realises a vertex of P̄, in f64: a diagonal Σ whose eq.-(25) response
//! is within 1 % of the failing vertex, found as the exact code finds it (the mirror of
//! `polybound_signoff::witness`).

use super::lp::{GeneralLp, GeneralOutcome, Rel};
use super::SignoffError;
use crate::prepare::{self, Prepared};
use crate::simplex::{minimize, LpOutcome, StandardLp};
use crate::vec3::{dot, V3};
use crate::{topes, FloatError, FloatGrasp, Tolerances};

/// How small the stiffness witness's ε may get (10^−MAX_EPSILON_EXPONENT), as in the exact
/// code.
pub const MAX_EPSILON_EXPONENT: u32 = 60;

/// A stiffness realising (within 1 %) a vertex, in f64.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatStiffnessWitness {
    /// The tope X (over `+-`) whose closed orthant holds y.
    pub tope: Option<String>,
    /// σ_j in α coordinates (physical σ_j·|n_i|²); `None` when no ε worked.
    pub stiffness: Option<Vec<f64>>,
    /// ε relative to the smallest support stiffness, as 10^−exponent.
    pub epsilon_exponent: Option<u32>,
    /// The eq.-(25) response of `stiffness`, computed in f64.
    pub response: Option<Vec<f64>>,
    /// max_j |response_j − y_j|.
    pub distance: Option<f64>,
    /// max|y|/100 (1/100 when y = 0).
    pub tolerance: f64,
}

impl FloatStiffnessWitness {
    pub fn found(&self) -> bool {
        self.stiffness.is_some()
    }
}

/// A point p̂ (engine frame, |p̂_i| ≤ 1) with X_j ĝ_j·p̂ ≥ t for every column, t as large
/// as possible (≤ 1); `None` unless t > ε. The exact `interior_point` LP, on unit columns.
fn interior_point(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<V3>, SignoffError> {
    if let Some(answer) = interior_point_by_dual(prep, x, tol)? {
        return Ok(answer);
    }
    interior_point_primal(prep, x, tol)
}

/// [`interior_point`] by its dual, as the exact code does: min h·y s.t. Mᵀy = (0, 0, 0, 1),
/// y ≥ 0 has 4 rows where the primal has 2k + 7, so the tableau is 4 × (2k + 7) instead
/// of (2k + 7) × (2k + 11) (k = 200: the primal stalled at its iteration cap). The optimal
/// value is t*. When exactly four y's are clearly positive, complementary slackness makes
/// their primal rows tight: (p, t) solves that 4 × 4 system, which is accepted only if it
/// satisfies every primal row to within ε (relative). `Ok(None)` when the dual is
/// degenerate or the check fails: the caller solves the primal.
pub(super) fn interior_point_by_dual(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<Option<V3>>, SignoffError> {
    // Primal rows M·(p, t) ≤ h.
    let mut rows: Vec<[f64; 4]> = prep
        .cols
        .iter()
        .zip(x)
        .map(|(g, s)| [-s * g[0], -s * g[1], -s * g[2], 1.0])
        .collect();
    let mut h = vec![0.0; rows.len()];
    for i in 0..3 {
        for sign in [1.0, -1.0] {
            let mut r = [0.0; 4];
            r[i] = sign;
            rows.push(r);
            h.push(1.0);
        }
    }
    rows.push([0.0, 0.0, 0.0, 1.0]);
    h.push(1.0);
    let lp = StandardLp {
        a: (0..4)
            .map(|i| rows.iter().map(|r| r[i]).collect())
            .collect(),
        b: vec![0.0, 0.0, 0.0, 1.0],
        c: h.clone(),
    };
    let LpOutcome::Optimal { x: dual, value } = minimize(&lp, tol)? else {
        return Ok(None);
    };
    if value <= tol.rel {
        // t* ≤ ε: the primal gives up too (it needs t > ε); confirm there.
        return Ok(None);
    }
    let basis: Vec<usize> = (0..dual.len()).filter(|&j| dual[j] > tol.rel).collect();
    if basis.len() != 4 {
        return Ok(None);
    }
    let m: Vec<[f64; 4]> = basis.iter().map(|&j| rows[j]).collect();
    let rhs: Vec<f64> = basis.iter().map(|&j| h[j]).collect();
    let Some(z) = solve4(m, rhs) else {
        return Ok(None);
    };
    let feasible = rows.iter().zip(&h).all(|(r, hj)| {
        let lhs = r[0] * z[0] + r[1] * z[1] + r[2] * z[2] + r[3] * z[3];
        lhs <= hj + tol.rel * (1.0 + hj.abs())
    });
    if !feasible || !(z[3] > tol.rel) {
        return Ok(None);
    }
    Ok(Some(Some([z[0], z[1], z[2]])))
}

/// A 4 × 4 system by Gaussian elimination with partial pivoting; `None` when a pivot is
/// below 1e-12 of the largest entry (numerically singular) or a value is not finite.
fn solve4(mut m: Vec<[f64; 4]>, mut r: Vec<f64>) -> Option<[f64; 4]> {
    let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if !(scale > 0.0) {
        return None;
    }
    for c in 0..4 {
        let p = (c..4).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))?;
        if !(m[p][c].abs() > 1e-12 * scale) {
            return None;
        }
        m.swap(c, p);
        r.swap(c, p);
        for i in c + 1..4 {
            let f = m[i][c] / m[c][c];
            for d in c..4 {
                m[i][d] -= f * m[c][d];
            }
            r[i] -= f * r[c];
        }
    }
    let mut z = [0.0; 4];
    for c in (0..4).rev() {
        let mut v = r[c];
        for d in c + 1..4 {
            v -= m[c][d] * z[d];
        }
        z[c] = v / m[c][c];
    }
    z.iter().all(|v| v.is_finite()).then_some(z)
}

/// [`interior_point`] by the primal LP (2k + 7 rows).
pub(super) fn interior_point_primal(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<V3>, SignoffError> {
    // variables p0 p1 p2 (free), t (free)
    let mut lp = GeneralLp::new(4, true);
    for (g, s) in prep.cols.iter().zip(x) {
        let mut row: Vec<(usize, f64)> = (0..3).map(|i| (i, s * g[i])).collect();
        row.push((3, -1.0));
        lp.add(row, Rel::Ge, 0.0);
    }
    for i in 0..3 {
        lp.add(vec![(i, 1.0)], Rel::Le, 1.0);
        lp.add(vec![(i, 1.0)], Rel::Ge, -1.0);
    }
    lp.add(vec![(3, 1.0)], Rel::Le, 1.0);
    lp.cost = vec![(3, -1.0)];
    Ok(match lp.solve(tol)? {
        GeneralOutcome::Optimal { x, .. } if x[3] > tol.rel => Some([x[0], x[1], x[2]]),
        _ => None,
    })
}

/// K q = b for a symmetric positive semidefinite 3 × 3 K by Gaussian elimination with full
/// pivoting; pivots ≤ 1e-14·max|K| end the elimination (the remaining unknowns are 0: any
/// solution gives the same response when b is in the range). `None` on non-finite data.
pub(super) fn solve3(k: [[f64; 3]; 3], b: V3) -> Option<V3> {
    let mut m = k;
    let mut r = b;
    let mut col_of = [0usize, 1, 2];
    let scale = m.iter().flatten().fold(0.0_f64, |s, v| s.max(v.abs()));
    if !(scale.is_finite() && r.iter().all(|v| v.is_finite())) {
        return None;
    }
    let mut rank = 0;
    for step in 0..3 {
        let mut best = (step, step, 0.0);
        for (i, row) in m.iter().enumerate().skip(step) {
            for (j, v) in row.iter().enumerate().skip(step) {
                if v.abs() > best.2 {
                    best = (i, j, v.abs());
                }
            }
        }
        if best.2 <= 1e-14 * scale || best.2 == 0.0 {
            break;
        }
        m.swap(step, best.0);
        r.swap(step, best.0);
        for row in m.iter_mut() {
            row.swap(step, best.1);
        }
        col_of.swap(step, best.1);
        let pivot_row = m[step];
        for i in step + 1..3 {
            let f = m[i][step] / pivot_row[step];
            for (v, p) in m[i].iter_mut().zip(&pivot_row).skip(step) {
                *v -= f * p;
            }
            r[i] -= f * r[step];
        }
        rank += 1;
    }
    let mut z = [0.0; 3];
    for i in (0..rank).rev() {
        let s: f64 = (i + 1..rank).map(|j| m[i][j] * z[j]).sum();
        z[i] = (r[i] - s) / m[i][i];
    }
    let mut q = [0.0; 3];
    for (i, &c) in col_of.iter().enumerate() {
        q[c] = z[i];
    }
    q.iter().all(|v| v.is_finite()).then_some(q)
}

/// The eq.-(25) response y_j = −σ_j ḡ_j·q̇ with ḠΣḠᵀq̇ = w, in the engine frame (TḠ, Tw:
/// the same y). `None` if the solve fails or its residual is not small.
fn response(prep: &Prepared, sigma: &[f64]) -> Option<Vec<f64>> {
    let mut k = [[0.0; 3]; 3];
    for (g, s) in prep.raw.iter().zip(sigma) {
        for (a, row) in k.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate() {
                *v += s * g[a] * g[b];
            }
        }
    }
    let q = solve3(k, prep.raw_wrench)?;
    let y: Vec<f64> = prep
        .raw
        .iter()
        .zip(sigma)
        .map(|(g, s)| -s * dot(*g, q) + 0.0)
        .collect();
    // Ḡy = −w, up to rounding relative to the terms' size.
    let mut res = prep.raw_wrench;
    let mut size = prep.raw_wrench.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (g, v) in prep.raw.iter().zip(&y) {
        for (ri, gi) in res.iter_mut().zip(g) {
            *ri += v * gi;
            size = size.max((v * gi).abs());
        }
    }
    let ok = res
        .iter()
        .all(|r| r.abs() <= 1e-8 * size.max(f64::MIN_POSITIVE));
    (ok && y.iter().all(|v| v.is_finite())).then_some(y)
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// Finds Σ whose response to `w` is within 1 % of `y` (a point of P̄(w), e.g. a vertex), as
/// the exact `stiffness_witness` does, in f64.
pub fn stiffness_witness(
    g: &FloatGrasp,
    y: &[f64],
    w: [f64; 3],
    tol: &Tolerances,
) -> Result<FloatStiffnessWitness, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, Some(w))?;
    let size = max_abs(y.iter().copied());
    let mut out = FloatStiffnessWitness {
        tope: None,
        stiffness: None,
        epsilon_exponent: None,
        response: None,
        distance: None,
        tolerance: if size == 0.0 { 0.01 } else { size / 100.0 },
    };
    if y.len() != prep.cols.len() || !y.iter().all(|v| v.is_finite()) {
        return Err(FloatError::InvalidInput("the witness vertex".into()).into());
    }
    // The first conforming tope of the sorted list, without writing the list out.
    let Some(x) = topes::first_conforming_tope(&prep.cols, eps, y) else {
        return Ok(out);
    };
    let signs: Vec<f64> = x
        .bytes()
        .map(|s| if s == b'+' { -1.0 } else { 1.0 })
        .collect();
    out.tope = Some(x);
    // p inside the cell of −X: sign(ḡ_j·p) = −X_j.
    let Some(p) = interior_point(&prep, &signs, tol)? else {
        return Ok(out);
    };
    let gp: Vec<f64> = prep.raw.iter().map(|c| dot(*c, p)).collect();
    let support: Vec<Option<f64>> = y
        .iter()
        .zip(&gp)
        .map(|(&yj, &gj)| (yj != 0.0).then(|| -yj / gj))
        .collect();
    if support
        .iter()
        .flatten()
        .any(|s| !(s.is_finite() && *s > 0.0))
    {
        return Ok(out);
    }
    let smallest = support
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let mut small = if smallest.is_finite() { smallest } else { 1.0 };
    for e in 1..=MAX_EPSILON_EXPONENT {
        small /= 10.0;
        let sigma: Vec<f64> = support.iter().map(|s| s.unwrap_or(small)).collect();
        let Some(resp) = response(&prep, &sigma) else {
            continue;
        };
        let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a - b));
        if dist <= out.tolerance {
            out.stiffness = Some(sigma);
            out.epsilon_exponent = Some(e);
            out.response = Some(resp);
            out.distance = Some(dist + 0.0);
            return Ok(out);
        }
    }
    Ok(out)
}
