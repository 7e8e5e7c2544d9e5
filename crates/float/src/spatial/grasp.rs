//! The grasp matrix Ḡ of the 3-D mirror in engine units: validation of the grasp, the changes
//! of units (the `spatial` module doc, "Engine units"), the rank and balance tests by the
//! singular values, the rank of a set of columns, and −Ḡ†w; with the small vector helpers
//! every stage uses.

use super::{FloatContact3, FloatGrasp3, V6};
use crate::{FloatError, Tolerances};
use faer::Mat;

pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(super) fn dot6(a: &V6, b: &V6) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Euclidean length without intermediate overflow (scaled by the largest entry).
pub(super) fn norm(a: &[f64]) -> f64 {
    let m = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    m * a.iter().map(|x| (x / m) * (x / m)).sum::<f64>().sqrt()
}

fn norm3(a: [f64; 3]) -> f64 {
    norm(&a)
}

/// The column (v, p × v) of a direction v at p.
fn column(p: [f64; 3], v: [f64; 3]) -> V6 {
    let t = cross(p, v);
    [v[0], v[1], v[2], t[0], t[1], t[2]]
}

/// The data in engine units (see the `spatial` module doc).
pub(super) struct Prepared3 {
    pub(super) k: usize,
    /// Unit columns ĝ_j (zero for inactive ones), 3k of them.
    pub(super) cols: Vec<V6>,
    pub(super) active: Vec<bool>,
    /// c_j = |Tḡ_j| (1 for inactive columns).
    pub(super) col_norm: Vec<f64>,
    /// ŵ = Tw / s_w, or zero.
    pub(super) wrench: V6,
    pub(super) wrench_norm: f64,
}

impl Prepared3 {
    pub(super) fn to_user_units(&self, y_hat: &[f64]) -> Vec<f64> {
        let mut y = Vec::with_capacity(y_hat.len());
        self.to_user_units_into(y_hat, &mut y);
        y
    }

    /// [`Prepared3::to_user_units`] into a reused buffer.
    pub(super) fn to_user_units_into(&self, y_hat: &[f64], out: &mut Vec<f64>) {
        out.clear();
        out.extend(
            y_hat
                .iter()
                .zip(&self.col_norm)
                .map(|(&y, &c)| y * (self.wrench_norm / c) + 0.0),
        );
    }

    pub(super) fn active_indices(&self) -> Vec<usize> {
        (0..self.cols.len()).filter(|&j| self.active[j]).collect()
    }
}

pub(super) fn check_tolerance(tol: &Tolerances) -> Result<f64, FloatError> {
    if tol.rel.is_finite() && (0.0..1.0).contains(&tol.rel) {
        Ok(tol.rel)
    } else {
        Err(FloatError::InvalidTolerance(format!("rel = {}", tol.rel)))
    }
}

/// Validates the grasp: k ≥ 1, finite data, nonzero normals and (frictional) tangents.
pub(super) fn check_grasp(g: &FloatGrasp3) -> Result<(), FloatError> {
    if g.contacts.is_empty() {
        return Err(FloatError::TooFewContacts(0));
    }
    for (i, c) in g.contacts.iter().enumerate() {
        let all = c
            .position
            .iter()
            .chain(&c.normal)
            .chain(c.tangents.iter().flatten());
        if !all.into_iter().all(|x| x.is_finite()) {
            return Err(FloatError::NonFinite(format!("contact {}", i + 1)));
        }
        if c.normal.iter().all(|&x| x == 0.0) {
            return Err(FloatError::ZeroNormal(i));
        }
        if !c.frictionless && c.tangents.iter().any(|t| t.iter().all(|&x| x == 0.0)) {
            return Err(FloatError::InvalidInput(format!(
                "contact {}: a zero tangent",
                i + 1
            )));
        }
    }
    Ok(())
}

/// The 3k columns of Ḡ in the caller's frame (zero for inactive ones) and the active flags.
pub fn grasp_matrix3(g: &FloatGrasp3) -> (Vec<V6>, Vec<bool>) {
    let mut cols = Vec::with_capacity(3 * g.contacts.len());
    let mut active = Vec::with_capacity(3 * g.contacts.len());
    for c in &g.contacts {
        for t in c.tangents {
            cols.push(if c.frictionless {
                [0.0; 6]
            } else {
                column(c.position, t)
            });
            active.push(!c.frictionless);
        }
        cols.push(column(c.position, c.normal));
        active.push(true);
    }
    (cols, active)
}

/// Validates and brings the data to engine units. O(k).
pub(super) fn prepare(g: &FloatGrasp3, wrench: Option<V6>) -> Result<Prepared3, FloatError> {
    check_grasp(g)?;
    let w = wrench.unwrap_or([0.0; 6]);
    if !w.iter().all(|x| x.is_finite()) {
        return Err(FloatError::NonFinite("wrench".into()));
    }
    let k = g.contacts.len();
    let kf = k as f64;
    let c = g.contacts.iter().fold([0.0; 3], |acc, ct| {
        [
            acc[0] + ct.position[0] / kf,
            acc[1] + ct.position[1] / kf,
            acc[2] + ct.position[2] / kf,
        ]
    });
    let spread = g
        .contacts
        .iter()
        .map(|ct| norm3(std::array::from_fn(|a| ct.position[a] - c[a])))
        .fold(0.0, f64::max);
    if !spread.is_finite() {
        return Err(FloatError::NonFinite(
            "contact positions overflow f64".into(),
        ));
    }
    let spread = if spread > 0.0 { spread } else { 1.0 };
    let local = |p: [f64; 3]| -> [f64; 3] { std::array::from_fn(|a| (p[a] - c[a]) / spread) };
    let moved = FloatGrasp3 {
        contacts: g
            .contacts
            .iter()
            .map(|ct| FloatContact3 {
                position: local(ct.position),
                ..ct.clone()
            })
            .collect(),
    };
    let (raw, active) = grasp_matrix3(&moved);
    let mut cols = Vec::with_capacity(raw.len());
    let mut col_norm = Vec::with_capacity(raw.len());
    for (g, &a) in raw.iter().zip(&active) {
        if !a {
            cols.push([0.0; 6]);
            col_norm.push(1.0);
            continue;
        }
        let n = norm(g);
        if !(n.is_finite() && n > 0.0) {
            return Err(FloatError::NonFinite(
                "a column of the grasp matrix overflows f64".into(),
            ));
        }
        cols.push(g.map(|x| x / n));
        col_norm.push(n);
    }
    // τ about c, in units of L: (τ − c × f) / L.
    let f = [w[0], w[1], w[2]];
    let shift = cross(c, f);
    let raw_wrench: V6 = [
        w[0],
        w[1],
        w[2],
        (w[3] - shift[0]) / spread,
        (w[4] - shift[1]) / spread,
        (w[5] - shift[2]) / spread,
    ];
    let wrench_norm = norm(&raw_wrench);
    if !wrench_norm.is_finite() {
        return Err(FloatError::NonFinite(
            "the wrench overflows f64 when moved to the centroid".into(),
        ));
    }
    let wrench = if wrench_norm > 0.0 {
        raw_wrench.map(|x| x / wrench_norm)
    } else {
        [0.0; 6]
    };
    Ok(Prepared3 {
        k,
        cols,
        active,
        col_norm,
        wrench,
        wrench_norm,
    })
}

/// Ĝ (active unit columns) as a 6 × n_a faer matrix.
fn matrix(prep: &Prepared3) -> Mat<f64> {
    let act = prep.active_indices();
    Mat::from_fn(6, act.len(), |i, j| prep.cols[act[j]][i])
}

/// rank(Ĝ) = #{σ > ε} (`spatial` module doc) and, when a wrench is given and r < 6, the balance
/// test. O(n) for the thin SVD of a 6 × n matrix.
pub(super) fn rank_and_balance(
    prep: &Prepared3,
    eps: f64,
    check_wrench: bool,
) -> Result<usize, FloatError> {
    let m = matrix(prep);
    if m.ncols() == 0 {
        return Ok(0);
    }
    let svd = m.thin_svd().map_err(|_| FloatError::NoConvergence)?;
    let s = svd.S().column_vector();
    let rank = (0..s.nrows()).filter(|&i| s[i] > eps).count();
    if s.iter().any(|x| x.is_nan()) {
        return Err(FloatError::NoConvergence);
    }
    if check_wrench && rank < 6 {
        // The residual of ŵ after projection on the span of the first r left singular
        // vectors (faer orders singular values non-increasingly).
        let u = svd.U();
        let mut r = prep.wrench;
        for c in 0..rank {
            let coef: f64 = (0..6).map(|i| u[(i, c)] * prep.wrench[i]).sum();
            for (i, ri) in r.iter_mut().enumerate() {
                *ri -= coef * u[(i, c)];
            }
        }
        if norm(&r) > eps {
            return Err(FloatError::Unbalanced);
        }
    }
    Ok(rank)
}

/// rank(Ḡ) by the mirror's rule (`spatial` module doc).
pub fn rank3(g: &FloatGrasp3, tol: &Tolerances) -> Result<usize, FloatError> {
    let eps = check_tolerance(tol)?;
    rank_and_balance(&prepare(g, None)?, eps, false)
}

/// rank of a set of unit columns by the mirror's rule (#σ > ε). O(m) for m columns.
pub(super) fn subset_rank(cols: &[&V6], eps: f64) -> usize {
    if cols.is_empty() {
        return 0;
    }
    let m = Mat::from_fn(6, cols.len(), |i, j| cols[j][i]);
    match m.singular_values() {
        Ok(s) => s.iter().filter(|&&x| x > eps).count(),
        Err(_) => cols.len().min(6),
    }
}

/// −Ḡ†w = −V_r S_r⁻¹ U_rᵀ (Tw) on TḠ (un-normalised columns: the minimum-norm point in the
/// caller's α coordinates), keeping the r largest singular values.
pub(super) fn min_norm_prepared(prep: &Prepared3, rank: usize) -> Result<Vec<f64>, FloatError> {
    let act = prep.active_indices();
    let n = prep.cols.len();
    let mut y = vec![0.0; n];
    if act.is_empty() || rank == 0 {
        return Ok(y);
    }
    let m = Mat::from_fn(6, act.len(), |i, j| {
        prep.cols[act[j]][i] * prep.col_norm[act[j]]
    });
    let svd = m.thin_svd().map_err(|_| FloatError::NoConvergence)?;
    let (u, s, v) = (svd.U(), svd.S().column_vector(), svd.V());
    let w: V6 = prep.wrench.map(|x| x * prep.wrench_norm);
    for i in 0..rank.min(s.nrows()) {
        let sigma = s[i];
        if sigma.is_nan() || sigma <= 0.0 {
            return Err(FloatError::NoConvergence);
        }
        let coef = -(0..6).map(|r| u[(r, i)] * w[r]).sum::<f64>() / sigma;
        for (jj, &j) in act.iter().enumerate() {
            y[j] += coef * v[(jj, i)];
        }
    }
    Ok(y.into_iter().map(|x| x + 0.0).collect())
}
