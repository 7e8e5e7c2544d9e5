//! The 3-D sign-off in f64 on the vertices of P̄ over the wrench set: per-contact extremes, the
//! closed-cone verdict with a preload and its worst violation, and the least preload scale λ
//! (the `spatial` module doc, "sign-off" and "least preload scale").

use super::cones::{cone_set, intersect, linear_set, slacks, Cone3Inequality, Frame, Interval};
use super::grasp::{check_grasp, check_tolerance};
use super::vertices::{vertices3, FloatVertex3};
use super::{FloatGrasp3, V6};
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
pub(super) fn validate3(s: &FloatSetup3, tol: &Tolerances) -> Result<f64, FloatError> {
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

/// The 3-D sign-off with circular cones (`spatial` module doc, "sign-off"), on the listed
/// vertices: the reference of [`stream_sign_off3`](super::stream_sign_off3), which gives the
/// same results holding only the vertices they name. O(V · k) after the vertices.
pub fn sign_off3(s: &FloatSetup3, tol: &Tolerances) -> Result<FloatSignoff3, FloatError> {
    let eps = validate3(s, tol)?;
    let vs = vertices3(&s.grasp, &s.wrench_vertices, tol)?;
    let contacts = &s.grasp.contacts;
    let k = contacts.len();
    let f0 = s.preload.clone().unwrap_or_else(|| vec![[0.0; 3]; k]);
    let frames: Vec<Frame> = contacts.iter().map(Frame::of).collect();
    let f_y = (vs.iter())
        .map(|v| vertex_scale(&frames, &v.y))
        .fold(0.0, f64::max);
    let scales = Scales::new(eps, f_y, preload_scale_of(&frames, &f0));
    let mut extremes = new_extremes(k);
    let mut verdicts = Verdicts::new(k);
    for (vi, v) in vs.iter().enumerate() {
        fold_extremes(&mut extremes, &frames, vi, &v.y);
        verdicts.add(s, &frames, &f0, &scales, vi, &v.y);
    }
    Ok(verdicts.finish(vs, extremes, &scales))
}

/// The physical size of a contact's (α_u, α_v, α_n): max(|α_u||u|, |α_v||v|, |α_n||n|).
fn physical(c: &Frame, a: &[f64]) -> f64 {
    let [u, v, n] = c.len;
    (a[0].abs() * u).max(a[1].abs() * v).max(a[2].abs() * n)
}

/// The physical size of a force change: the largest [`physical`] over the contacts (its
/// maximum over the vertices is F_y).
pub(super) fn vertex_scale(frames: &[Frame], y: &[f64]) -> f64 {
    (frames.iter().enumerate())
        .map(|(i, c)| physical(c, &y[3 * i..3 * i + 3]))
        .fold(0.0, f64::max)
}

/// F_0: the physical size of the preload.
pub(super) fn preload_scale_of(frames: &[Frame], f0: &[[f64; 3]]) -> f64 {
    (frames.iter().zip(f0))
        .map(|(c, a)| physical(c, a))
        .fold(0.0, f64::max)
}

/// ε and the force scales F_y, F_0 and F = max(F_y, F_0) the tolerances are made of.
#[derive(Clone, Copy, Debug)]
pub(super) struct Scales {
    eps: f64,
    f_y: f64,
    f_0: f64,
    force: f64,
}

impl Scales {
    pub(super) fn new(eps: f64, f_y: f64, f_0: f64) -> Scales {
        Scales {
            eps,
            f_y,
            f_0,
            force: f_y.max(f_0),
        }
    }
}

pub(super) fn new_extremes(k: usize) -> Vec<FloatExtremes3> {
    (0..k)
        .map(|_| FloatExtremes3 {
            min_normal: 0.0,
            min_normal_at: 0,
            max_tangential_sq: 0.0,
            max_tangential_at: 0,
        })
        .collect()
}

/// Folds vertex `vi` (0-based, in list order) into the per-contact extremes: a vertex
/// replaces the holder only when strictly better, so the first vertex attaining each wins.
pub(super) fn fold_extremes(
    extremes: &mut [FloatExtremes3],
    frames: &[Frame],
    vi: usize,
    y: &[f64],
) {
    for (i, (c, e)) in frames.iter().zip(extremes.iter_mut()).enumerate() {
        let y = &y[3 * i..3 * i + 3];
        let [uu, vv, _] = c.sq;
        let tsq = y[0] * y[0] * uu + y[1] * y[1] * vv;
        if vi == 0 || y[2] < e.min_normal {
            e.min_normal = y[2];
            e.min_normal_at = vi;
        }
        if vi == 0 || tsq > e.max_tangential_sq {
            e.max_tangential_sq = tsq;
            e.max_tangential_at = vi;
        }
    }
}

/// The results that depend on the force scale, folded vertex by vertex: the worst
/// violation (with its relative slack), the per-contact verdicts, the number of failing
/// triples and the set of passing preload scales.
#[derive(Clone, Debug)]
pub(super) struct Verdicts {
    worst: Option<(FloatViolation3, f64)>,
    per_contact_pass: Vec<bool>,
    violations: usize,
    scale_set: Interval,
}

impl Verdicts {
    pub(super) fn new(k: usize) -> Verdicts {
        Verdicts {
            worst: None,
            per_contact_pass: vec![true; k],
            violations: 0,
            scale_set: Some((0.0, None)),
        }
    }

    /// The vertex of the worst violation so far.
    pub(super) fn worst_vertex(&self) -> Option<usize> {
        self.worst.as_ref().map(|(w, _)| w.vertex)
    }

    /// Folds vertex `vi` with force change `y`, at every contact.
    pub(super) fn add(
        &mut self,
        s: &FloatSetup3,
        frames: &[Frame],
        f0: &[[f64; 3]],
        sc: &Scales,
        vi: usize,
        y: &[f64],
    ) {
        let (eps, force) = (sc.eps, sc.force);
        for (i, c) in frames.iter().enumerate() {
            let yi = &y[3 * i..3 * i + 3];
            let mu = s.friction[i];
            let f: [f64; 3] = std::array::from_fn(|a| f0[i][a] + yi[a]);
            let (sn, sf) = slacks(c, mu, f);
            let tau_n = eps * (1.0 + mu) * force;
            let tau_q = 2.0 * eps * (1.0 + mu) * (1.0 + mu) * force * force;
            let normal_fails = sn < -tau_n;
            let friction_fails = !c.frictionless && sf < -tau_q;
            self.violations += normal_fails as usize + friction_fails as usize;
            if normal_fails || friction_fails {
                self.per_contact_pass[i] = false;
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
                let better = match &self.worst {
                    None => true,
                    Some((w, r)) => {
                        inequality < w.inequality || inequality == w.inequality && relative < *r
                    }
                };
                if better {
                    let v = FloatViolation3 {
                        vertex: vi,
                        contact: i,
                        inequality,
                        slack,
                    };
                    self.worst = Some((v, relative));
                }
            }
            if self.scale_set.is_some() {
                let piece = scale_piece(c, mu, f0[i], yi, sc);
                self.scale_set = intersect(self.scale_set, piece);
            }
        }
    }

    /// These results (of earlier vertices) followed by `later`'s: what folding both runs
    /// in order gives (the worst moves to `later` only when strictly worse; the set of
    /// scales is an intersection).
    pub(super) fn then(self, later: Verdicts) -> Verdicts {
        let worst = match (self.worst, later.worst) {
            (Some(a), Some(b)) => {
                let better = b.0.inequality < a.0.inequality
                    || b.0.inequality == a.0.inequality && b.1 < a.1;
                Some(if better { b } else { a })
            }
            (a, b) => a.or(b),
        };
        Verdicts {
            worst,
            per_contact_pass: (self.per_contact_pass.iter().zip(&later.per_contact_pass))
                .map(|(a, b)| *a && *b)
                .collect(),
            violations: self.violations + later.violations,
            scale_set: intersect(self.scale_set, later.scale_set),
        }
    }

    /// The sign-off with these results, the given vertices and extremes.
    pub(super) fn finish(
        self,
        vertices: Vec<FloatVertex3>,
        mut extremes: Vec<FloatExtremes3>,
        sc: &Scales,
    ) -> FloatSignoff3 {
        for e in &mut extremes {
            e.min_normal += 0.0;
        }
        FloatSignoff3 {
            pass: self.worst.is_none(),
            worst: self.worst.map(|(w, _)| w),
            vertices,
            extremes,
            preload_scale: preload_scale3(self.scale_set),
            force_scale: sc.force,
            per_contact_pass: self.per_contact_pass,
            violations: self.violations,
        }
    }
}

/// The λ ≥ 0 with which λ·f0 + y passes at one contact (`spatial` module doc, "least
/// preload scale"): each coefficient snapped at its own scale. Without a preload f0 = 0:
/// every λ passes iff the loads alone pass (least 0), as the exact engine reports it.
fn scale_piece(c: &Frame, mu: f64, a0: [f64; 3], y: &[f64], sc: &Scales) -> Interval {
    let (eps, f_y, f_0) = (sc.eps, sc.f_y, sc.f_0);
    let [uu, vv, nn] = c.sq;
    let grow = 1.0 + mu;
    // Normal: |n|(λ a_n + y_n) ≥ 0, each term snapped at its own scale.
    let snap = |x: f64, t: f64| if x.abs() <= t { 0.0 } else { x };
    let la = snap(c.len[2] * a0[2], eps * grow * f_0);
    let lb = snap(c.len[2] * y[2], eps * grow * f_y);
    let linear = linear_set(la, lb);
    if c.frictionless {
        return linear;
    }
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
}

/// The interval of λ ≥ 0 with which λ·f0 passes at every vertex, from the intersection
/// of the per-vertex, per-contact pieces (`spatial` module doc).
fn preload_scale3(set: Interval) -> Option<FloatPreloadScale3> {
    let (lo, hi) = set?;
    if !lo.is_finite() || hi.is_some_and(|h| !h.is_finite()) {
        return None;
    }
    Some(FloatPreloadScale3 {
        least: lo + 0.0,
        greatest: hi.map(|h| h.max(lo) + 0.0),
    })
}
