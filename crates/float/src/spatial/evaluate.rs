//! The 3-D sign-off in f64 on the vertices of P̄ over the wrench set: per-contact extremes, the
//! closed-cone verdict with a preload and its worst violation, and the least preload scale λ
//! (the `spatial` module doc, "sign-off" and "least preload scale").

use super::cones::{cone_set, frame_sq, intersect, linear_set, slacks, Cone3Inequality, Interval};
use super::grasp::{check_grasp, check_tolerance};
use super::vertices::{vertices3, FloatVertex3};
use super::{FloatContact3, FloatGrasp3, V6};
use crate::{FloatError, Tolerances};

/// Everything the 3-D sign-off needs, in f64.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSetup3 {
    pub grasp: FloatGrasp3,
    /// μ_i per contact (finite, ≥ 0; ignored for frictionless contacts).
    pub friction: Vec<f64>,
    /// (α_u, α_v, α_n) per contact, in equilibrium (checked exactly by the caller); `None`:
    /// f0 = 0.
    pub preload: Option<Vec<[f64; 3]>>,
    /// The vertices of the wrench set.
    pub wrench_vertices: Vec<V6>,
}

/// Per contact: the least normal change and the largest squared tangential change, with
/// the first vertex (index into the vertex list) attaining each.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatExtremes3 {
    /// min Δα_n (α units).
    pub min_normal: f64,
    pub min_normal_at: usize,
    /// max |Δα_u u + Δα_v v|² = Δα_u²|u|² + Δα_v²|v|² (physical force²).
    pub max_tangential_sq: f64,
    pub max_tangential_at: usize,
}

/// A violated condition at one vertex and contact, with its slack (|n| α_n for `Normal`,
/// μ²α_n²|n|² − α_u²|u|² − α_v²|v|² for `Friction`, both physical).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatViolation3 {
    pub vertex: usize,
    pub contact: usize,
    pub inequality: Cone3Inequality,
    pub slack: f64,
}

/// The λ ≥ 0 with which λ·f0 passes: [least, greatest] (`greatest: None`: unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPreloadScale3 {
    pub least: f64,
    pub greatest: Option<f64>,
}

/// The 3-D float sign-off.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSignoff3 {
    pub vertices: Vec<FloatVertex3>,
    pub extremes: Vec<FloatExtremes3>,
    /// Every vertex, every contact passes (within the tolerances).
    pub pass: bool,
    /// The worst violation: a separation before any slip, then the smallest slack relative
    /// to its tolerance scale (F or F²), earlier vertex and contact on ties.
    pub worst: Option<FloatViolation3>,
    /// `None` when no λ ≥ 0 makes λ·f0 pass (f0 = 0 without a preload: then [0, ∞) or
    /// `None`, by the verdict).
    pub preload_scale: Option<FloatPreloadScale3>,
    /// The physical force scale F of the `spatial` module doc.
    pub force_scale: f64,
    /// Per contact: no violation at any vertex.
    pub per_contact_pass: Vec<bool>,
    /// How many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// Validates the setup and returns ε.
fn validate3(s: &FloatSetup3, tol: &Tolerances) -> Result<f64, FloatError> {
    let eps = check_tolerance(tol)?;
    check_grasp(&s.grasp)?;
    let k = s.grasp.contacts.len();
    if s.friction.len() != k {
        return Err(FloatError::InvalidInput(format!(
            "{} friction coefficients for {k} contacts",
            s.friction.len()
        )));
    }
    if s.friction.iter().any(|m| !m.is_finite() || *m < 0.0) {
        return Err(FloatError::InvalidInput(
            "a friction coefficient is negative or not finite".into(),
        ));
    }
    if let Some(p) = &s.preload {
        if p.len() != k || !p.iter().flatten().all(|x| x.is_finite()) {
            return Err(FloatError::InvalidInput(
                "the preload has the wrong length or non-finite values".into(),
            ));
        }
    }
    if s.wrench_vertices.is_empty() {
        return Err(FloatError::InvalidInput("no wrench vertex".into()));
    }
    Ok(eps)
}

/// The 3-D sign-off with circular cones (`spatial` module doc, "sign-off"). O(V · k) after the
/// vertices.
pub fn sign_off3(s: &FloatSetup3, tol: &Tolerances) -> Result<FloatSignoff3, FloatError> {
    let eps = validate3(s, tol)?;
    let vs = vertices3(&s.grasp, &s.wrench_vertices, tol)?;
    let contacts = &s.grasp.contacts;
    let k = contacts.len();
    let f0 = s.preload.clone().unwrap_or_else(|| vec![[0.0; 3]; k]);
    let physical = |c: &FloatContact3, a: &[f64]| -> f64 {
        let [uu, vv, nn] = frame_sq(c);
        (a[0].abs() * uu.sqrt())
            .max(a[1].abs() * vv.sqrt())
            .max(a[2].abs() * nn.sqrt())
    };
    let f_y = vs
        .iter()
        .flat_map(|v| (0..k).map(move |i| (i, v)))
        .map(|(i, v)| physical(&contacts[i], &v.y[3 * i..3 * i + 3]))
        .fold(0.0, f64::max);
    let f_0 = (0..k)
        .map(|i| physical(&contacts[i], &f0[i]))
        .fold(0.0, f64::max);
    let force = f_y.max(f_0);
    let mut extremes: Vec<FloatExtremes3> = (0..k)
        .map(|_| FloatExtremes3 {
            min_normal: 0.0,
            min_normal_at: 0,
            max_tangential_sq: 0.0,
            max_tangential_at: 0,
        })
        .collect();
    let mut worst: Option<(FloatViolation3, f64)> = None;
    let mut per_contact_pass = vec![true; k];
    let mut violations = 0;
    for (vi, v) in vs.iter().enumerate() {
        for (i, c) in contacts.iter().enumerate() {
            let y = &v.y[3 * i..3 * i + 3];
            let [uu, vv, _] = frame_sq(c);
            let e = &mut extremes[i];
            let tsq = y[0] * y[0] * uu + y[1] * y[1] * vv;
            if vi == 0 || y[2] < e.min_normal {
                e.min_normal = y[2];
                e.min_normal_at = vi;
            }
            if vi == 0 || tsq > e.max_tangential_sq {
                e.max_tangential_sq = tsq;
                e.max_tangential_at = vi;
            }
            let mu = s.friction[i];
            let f: [f64; 3] = std::array::from_fn(|a| f0[i][a] + y[a]);
            let (sn, sf) = slacks(c, mu, f);
            let tau_n = eps * (1.0 + mu) * force;
            let tau_q = 2.0 * eps * (1.0 + mu) * (1.0 + mu) * force * force;
            let normal_fails = sn < -tau_n;
            let friction_fails = !c.frictionless && sf < -tau_q;
            violations += normal_fails as usize + friction_fails as usize;
            if normal_fails || friction_fails {
                per_contact_pass[i] = false;
            }
            let candidate = if normal_fails {
                Some((
                    Cone3Inequality::Normal,
                    sn,
                    sn / force.max(f64::MIN_POSITIVE),
                ))
            } else if friction_fails {
                let scale = (force * force).max(f64::MIN_POSITIVE);
                Some((Cone3Inequality::Friction, sf, sf / scale))
            } else {
                None
            };
            if let Some((inequality, slack, relative)) = candidate {
                let better = match &worst {
                    None => true,
                    Some((w, r)) => {
                        inequality < w.inequality || inequality == w.inequality && relative < *r
                    }
                };
                if better {
                    worst = Some((
                        FloatViolation3 {
                            vertex: vi,
                            contact: i,
                            inequality,
                            slack,
                        },
                        relative,
                    ));
                }
            }
        }
    }
    // Without a preload f0 = 0: every λ passes iff the loads alone pass (least 0), as the
    // exact engine reports it.
    let preload_scale = preload_scale3(contacts, &s.friction, &f0, &vs, eps, f_y, f_0);
    for e in &mut extremes {
        e.min_normal += 0.0;
    }
    Ok(FloatSignoff3 {
        pass: worst.is_none(),
        worst: worst.map(|(w, _)| w),
        vertices: vs,
        extremes,
        preload_scale,
        force_scale: force,
        per_contact_pass,
        violations,
    })
}

/// The interval of λ ≥ 0 with which λ·f0 passes at every vertex (`spatial` module doc).
fn preload_scale3(
    contacts: &[FloatContact3],
    friction: &[f64],
    f0: &[[f64; 3]],
    vs: &[FloatVertex3],
    eps: f64,
    f_y: f64,
    f_0: f64,
) -> Option<FloatPreloadScale3> {
    let mut set: Interval = Some((0.0, None));
    for v in vs {
        for (i, c) in contacts.iter().enumerate() {
            let y = &v.y[3 * i..3 * i + 3];
            let a0 = f0[i];
            let mu = friction[i];
            let [uu, vv, nn] = frame_sq(c);
            let grow = 1.0 + mu;
            // Normal: |n|(λ a_n + y_n) ≥ 0, each term snapped at its own scale.
            let snap = |x: f64, t: f64| if x.abs() <= t { 0.0 } else { x };
            let la = snap(nn.sqrt() * a0[2], eps * grow * f_0);
            let lb = snap(nn.sqrt() * y[2], eps * grow * f_y);
            let linear = linear_set(la, lb);
            let piece = if c.frictionless {
                linear
            } else {
                let m2n = mu * mu * nn;
                let qa = m2n * a0[2] * a0[2] - uu * a0[0] * a0[0] - vv * a0[1] * a0[1];
                let qb = 2.0 * (m2n * a0[2] * y[2] - uu * a0[0] * y[0] - vv * a0[1] * y[1]);
                let qc = m2n * y[2] * y[2] - uu * y[0] * y[0] - vv * y[1] * y[1];
                let g2 = grow * grow;
                cone_set(
                    snap(qa, eps * g2 * f_0 * f_0),
                    snap(qb, 2.0 * eps * g2 * f_0 * f_y),
                    snap(qc, eps * g2 * f_y * f_y),
                    linear,
                )
            };
            set = intersect(set, piece);
            set?;
        }
    }
    let (lo, hi) = set?;
    if !lo.is_finite() || hi.is_some_and(|h| !h.is_finite()) {
        return None;
    }
    Some(FloatPreloadScale3 {
        least: lo + 0.0,
        greatest: hi.map(|h| h.max(lo) + 0.0),
    })
}
