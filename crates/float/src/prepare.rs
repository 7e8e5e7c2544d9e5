//! Input validation and the exact-in-meaning preconditioning of the data.
//!
//! The engine never works on Ḡ as given. Three changes of units leave every answer the
//! same in exact arithmetic and make every quantity O(1) in floating point:
//!
//! 1. **Origin and length.** Torques are taken about the contact centroid c and lengths
//!    measured in units of the contact spread L = max |p_i − c|. This is Ḡ ↦ TḠ,
//!    w ↦ Tw for an invertible 3 × 3 T, so U = {y : TḠy = −Tw} and every sign vector
//!    sign(ḡ_j · q) = sign((Tḡ_j) · T⁻ᵀq) are unchanged.
//! 2. **Columns.** Column j is divided by c_j = |Tḡ_j|: coordinate y_j becomes
//!    ŷ_j = c_j y_j, a positive rescaling that keeps signs, zeros and vertices.
//! 3. **Wrench.** Tw is divided by s_w = |Tw| (if nonzero): ŷ scales by 1/s_w.
//!
//! Hence y_j = ŷ_j · s_w / c_j on output.

use crate::vec3::{cross, norm, scale, V3};
use crate::{FloatError, FloatGrasp, Tolerances};

/// The data in engine units (see the module doc).
pub(crate) struct Prepared {
    /// Number of contacts k.
    pub k: usize,
    /// Tḡ_j: columns with the origin at the centroid and unit contact spread (2k of them).
    pub raw: Vec<V3>,
    /// ĝ_j = Tḡ_j / c_j, unit columns.
    pub cols: Vec<V3>,
    /// c_j = |Tḡ_j|.
    pub col_norm: Vec<f64>,
    /// Tw (zero when no wrench was given).
    pub raw_wrench: V3,
    /// ŵ = Tw / s_w, a unit vector, or zero.
    pub wrench: V3,
    /// s_w = |Tw|.
    pub wrench_norm: f64,
}

impl Prepared {
    /// Back from engine units ŷ to the caller's α coordinates y.
    pub fn to_user_units(&self, y_hat: &[f64]) -> Vec<f64> {
        y_hat
            .iter()
            .zip(&self.col_norm)
            // `+ 0.0` turns −0 into +0 so that printed zeros are plain zeros.
            .map(|(&y, &c)| y * (self.wrench_norm / c) + 0.0)
            .collect()
    }
}

/// Checks the tolerance: `rel` finite and in [0, 1).
pub(crate) fn check_tolerances(tol: &Tolerances) -> Result<f64, FloatError> {
    if tol.rel.is_finite() && (0.0..1.0).contains(&tol.rel) {
        Ok(tol.rel)
    } else {
        Err(FloatError::InvalidTolerance(format!("rel = {}", tol.rel)))
    }
}

/// Validates the grasp: k ≥ 2, matching lengths, finite data, nonzero normals. O(k).
pub(crate) fn check_grasp(g: &FloatGrasp) -> Result<(), FloatError> {
    if g.positions.len() != g.normals.len() {
        return Err(FloatError::LengthMismatch {
            positions: g.positions.len(),
            normals: g.normals.len(),
        });
    }
    if g.positions.len() < 2 {
        return Err(FloatError::TooFewContacts(g.positions.len()));
    }
    for (i, (p, n)) in g.positions.iter().zip(&g.normals).enumerate() {
        if !p.iter().all(|x| x.is_finite()) {
            return Err(FloatError::NonFinite(format!(
                "position of contact {}",
                i + 1
            )));
        }
        if !n.iter().all(|x| x.is_finite()) {
            return Err(FloatError::NonFinite(format!(
                "normal of contact {}",
                i + 1
            )));
        }
        if n[0] == 0.0 && n[1] == 0.0 {
            return Err(FloatError::ZeroNormal(i));
        }
    }
    Ok(())
}

fn check_wrench(w: [f64; 3]) -> Result<(), FloatError> {
    if w.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(FloatError::NonFinite("wrench".into()))
    }
}

/// The column ḡ = (v_x, v_y, p_x v_y − p_y v_x) of a direction v acting at p.
pub(crate) fn column(p: [f64; 2], v: [f64; 2]) -> V3 {
    [v[0], v[1], p[0] * v[1] - p[1] * v[0]]
}

/// The tangent t = (n_y, −n_x), so that (t, n) is right-handed.
pub(crate) fn tangent(n: [f64; 2]) -> [f64; 2] {
    [n[1], -n[0]]
}

/// The 2k columns of Ḡ in the caller's frame, interleaved (t_1, n_1, t_2, n_2, …).
/// Assumes a checked grasp; may hold ±inf if products overflow (the caller checks).
pub(crate) fn user_columns(g: &FloatGrasp) -> Vec<V3> {
    g.positions
        .iter()
        .zip(&g.normals)
        .flat_map(|(&p, &n)| [column(p, tangent(n)), column(p, n)])
        .collect()
}

/// Centroid c and spread L of the contact positions; L = 1 when all contacts coincide.
/// The mean is accumulated as Σ p_i / k, which cannot overflow for finite input. O(k).
fn centroid_and_spread(positions: &[[f64; 2]]) -> Result<([f64; 2], f64), FloatError> {
    let k = positions.len() as f64;
    let c = positions
        .iter()
        .fold([0.0, 0.0], |acc, p| [acc[0] + p[0] / k, acc[1] + p[1] / k]);
    let spread = positions
        .iter()
        .map(|p| norm([p[0] - c[0], p[1] - c[1], 0.0]))
        .fold(0.0, f64::max);
    if !spread.is_finite() {
        return Err(FloatError::NonFinite(
            "contact positions overflow f64".into(),
        ));
    }
    Ok((c, if spread > 0.0 { spread } else { 1.0 }))
}

/// Validates and brings the data to engine units. O(k).
pub(crate) fn prepare(g: &FloatGrasp, wrench: Option<[f64; 3]>) -> Result<Prepared, FloatError> {
    check_grasp(g)?;
    let w = wrench.unwrap_or([0.0; 3]);
    check_wrench(w)?;
    let (c, spread) = centroid_and_spread(&g.positions)?;
    let local = |p: [f64; 2]| [(p[0] - c[0]) / spread, (p[1] - c[1]) / spread];
    let raw: Vec<V3> = g
        .positions
        .iter()
        .zip(&g.normals)
        .flat_map(|(&p, &n)| [column(local(p), tangent(n)), column(local(p), n)])
        .collect();
    let col_norm: Vec<f64> = raw.iter().map(|&g| norm(g)).collect();
    if !col_norm.iter().all(|c| c.is_finite() && *c > 0.0) {
        return Err(FloatError::NonFinite(
            "a column of the grasp matrix overflows f64".into(),
        ));
    }
    let cols = raw
        .iter()
        .zip(&col_norm)
        .map(|(&g, &c)| scale(g, 1.0 / c))
        .collect();
    // τ about c, in units of L: (τ − c × f) / L.
    let moment_shift = cross([c[0], c[1], 0.0], [w[0], w[1], 0.0])[2];
    let raw_wrench = [w[0], w[1], (w[2] - moment_shift) / spread];
    let wrench_norm = norm(raw_wrench);
    if !wrench_norm.is_finite() {
        return Err(FloatError::NonFinite(
            "the wrench overflows f64 when moved to the centroid".into(),
        ));
    }
    let unit_wrench = if wrench_norm > 0.0 {
        scale(raw_wrench, 1.0 / wrench_norm)
    } else {
        [0.0; 3]
    };
    Ok(Prepared {
        k: g.positions.len(),
        raw,
        cols,
        col_norm,
        raw_wrench,
        wrench: unit_wrench,
        wrench_norm,
    })
}
