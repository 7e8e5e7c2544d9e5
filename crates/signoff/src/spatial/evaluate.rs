//! The three-dimensional sign-off on the set vertices (docs/math.md facts 4 and 7):
//! per-contact extremes, the closed-cone verdict with a preload, the least preload scale λ,
//! and the 3-D analogue of the paper's rule (18).
//!
//! Contact i carries f = f0_i + y_i, α coordinates (α_u, α_v, α_n) in its frame. Every
//! cone is convex, so it holds on conv P̄(W) iff it holds at every set vertex.
//!
//! Cost: with V set vertices and k contacts, the extremes and the verdict are O(V·k)
//! cone evaluations (O(1) each, O(N) for an N-sided pyramid); the preload scale is O(V·k)
//! intervals, each from one quadratic (circular) or O(N) linear terms (pyramid), combined by
//! O(V·k) exact comparisons of values a + b√d ([`crate::surd::Root`]).

use crate::span::{circular_span, linear_span, Span};
use crate::spatial::cones::{Cone, Frame, Prepared, Violated};
use crate::spatial::vertices::{set_vertices, SetVertex, Unbalanced};
use crate::surd::{RationalSurd, Root};
use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;
use std::cmp::Ordering;

/// Everything a 3-D sign-off needs, in the engine's field.
#[derive(Clone, Debug)]
pub struct Setup3<F> {
    pub grasp: GraspMatrix<F, 6>,
    /// Per contact.
    pub cones: Vec<Cone<F>>,
    /// Per contact: (u, v, n) as given.
    pub frames: Vec<Frame<F>>,
    /// α per contact, in equilibrium (Ḡ f0 = 0); `None` means f0 = 0.
    pub preload: Option<Vec<[F; 3]>>,
    /// The vertices of the wrench set (distinct).
    pub wrenches: Vec<[F; 6]>,
    /// The file's radicand d (F = Q(√d)), `None` for Q: which square roots lie in F.
    pub field_radicand: Option<u64>,
}

impl<F: OrderedField> Setup3<F> {
    pub fn contacts(&self) -> usize {
        self.cones.len()
    }
    pub fn preload_or_zero(&self) -> Vec<[F; 3]> {
        self.preload
            .clone()
            .unwrap_or_else(|| vec![[F::zero(), F::zero(), F::zero()]; self.contacts()])
    }
    pub fn prepared(&self) -> Vec<Prepared<F>> {
        self.cones
            .iter()
            .zip(&self.frames)
            .map(|(c, f)| Prepared::new(c, f))
            .collect()
    }
}

/// Contact i's α triple of a full coordinate vector.
pub fn alpha_of<F: OrderedField>(y: &[F], i: usize) -> [F; 3] {
    [y[3 * i].clone(), y[3 * i + 1].clone(), y[3 * i + 2].clone()]
}

fn add3<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[0].clone() + &b[0],
        a[1].clone() + &b[1],
        a[2].clone() + &b[2],
    ]
}

/// Per contact over the set vertices: m = min Δα_n and
/// M² = max (Δα_u²|u|² + Δα_v²|v|²)/|n|² (the squared tangential change in units of α_n,
/// comparable with μ²α_n²; its root would leave the field), with the first vertex (index
/// into the list) attaining each.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Extremes3<F> {
    pub min_normal: F,
    pub min_normal_at: usize,
    pub max_tangential_squared: F,
    pub max_tangential_squared_at: usize,
}

/// Extremes per contact; `vertices` nonempty. O(V·k).
pub fn extremes<F: OrderedField>(
    prepared: &[Prepared<F>],
    vertices: &[SetVertex<F>],
) -> Vec<Extremes3<F>> {
    prepared
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let a0 = alpha_of(&vertices[0].y, i);
            let mut e = Extremes3 {
                min_normal: a0[2].clone(),
                min_normal_at: 0,
                max_tangential_squared: p.tangential_squared(&a0),
                max_tangential_squared_at: 0,
            };
            for (idx, v) in vertices.iter().enumerate().skip(1) {
                let a = alpha_of(&v.y, i);
                if a[2] < e.min_normal {
                    e.min_normal = a[2].clone();
                    e.min_normal_at = idx;
                }
                let t = p.tangential_squared(&a);
                if t > e.max_tangential_squared {
                    e.max_tangential_squared = t;
                    e.max_tangential_squared_at = idx;
                }
            }
            e
        })
        .collect()
}

/// A failing (vertex, contact).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation3<F> {
    /// Index into the vertex list.
    pub vertex: usize,
    /// 0-based contact.
    pub contact: usize,
    /// The inequality reported: a separation if α_n < 0, else the slip inequality (the
    /// circle, the frictionless equality, or the most violated pyramid face).
    pub inequality: Violated,
    /// The inequality's slack when it is in the field (< 0): α_n (separation);
    /// μ²α_n² − (α_u²|u|² + α_v²|v|²)/|n|² (circle); the face's h·X/|n| (pyramid, when
    /// |u|/|n| and |v|/|n| are in F); the largest |α_u| or |α_v|, negated (frictionless).
    pub slack: Option<F>,
    /// The contact's total force f0_i + y_i, α coordinates.
    pub force: [F; 3],
}

/// The verdict on every set vertex and contact.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Evaluation3<F> {
    /// The worst violation: a separation before a slip, then the more negative slack (the
    /// first in vertex, contact order on ties or when slacks are not in the field).
    pub worst: Option<Violation3<F>>,
    /// The worst violation per contact.
    pub per_contact: Vec<Option<Violation3<F>>>,
    /// How many (vertex, contact, inequality) triples fail (each pyramid face counts).
    pub violations: usize,
}

fn worse<F: OrderedField>(a: &Violation3<F>, b: &Violation3<F>) -> bool {
    match (a.inequality.is_separation(), b.inequality.is_separation()) {
        (true, false) => return true,
        (false, true) => return false,
        _ => {}
    }
    match (&a.slack, &b.slack) {
        (Some(x), Some(y)) => x < y,
        _ => false,
    }
}

/// Every inequality of `p` that α fails, with its slack when in F (`ratios` = |u|/|n|,
/// |v|/|n| for pyramid slacks).
fn failures<F: OrderedField>(
    p: &Prepared<F>,
    ratios: Option<&[F; 2]>,
    a: &[F; 3],
) -> Vec<(Violated, Option<F>)> {
    let mut out = Vec::new();
    if a[2].is_negative() {
        out.push((Violated::Normal, Some(a[2].clone())));
    }
    match &p.cone {
        Cone::Frictionless => {
            if !a[0].is_zero() || !a[1].is_zero() {
                let m = if a[0].abs() > a[1].abs() {
                    a[0].abs()
                } else {
                    a[1].abs()
                };
                out.push((Violated::Frictionless, Some(-m)));
            }
        }
        Cone::Circular { mu } => {
            let s = p.circular_slack(mu, a);
            // With α_n < 0 the point may be in the mirrored cone (slack ≥ 0): it still
            // separates, which is reported above.
            if s.is_negative() {
                out.push((Violated::Circular, Some(s)));
            }
        }
        Cone::Pyramid { sides, .. } => {
            for k in 0..p.faces.len() {
                if p.face_sign(k, a) == Ordering::Less {
                    out.push((
                        Violated::Face {
                            face: k as u32,
                            sides: *sides,
                        },
                        ratios.map(|r| p.face_slack(k, r, a)),
                    ));
                }
            }
        }
    }
    out
}

/// Evaluates every cone at every set vertex with preload `f0`. O(V·k) cone evaluations.
pub fn evaluate<F: OrderedField>(
    prepared: &[Prepared<F>],
    field_radicand: Option<u64>,
    vertices: &[SetVertex<F>],
    f0: &[[F; 3]],
) -> Evaluation3<F> {
    let k = prepared.len();
    let ratios: Vec<Option<[F; 2]>> = prepared
        .iter()
        .map(|p| match p.cone {
            Cone::Pyramid { .. } => p.face_ratios(field_radicand),
            _ => None,
        })
        .collect();
    let mut per_contact: Vec<Option<Violation3<F>>> = vec![None; k];
    let mut violations = 0;
    for (idx, v) in vertices.iter().enumerate() {
        for i in 0..k {
            let force = add3(&f0[i], &alpha_of(&v.y, i));
            let fails = failures(&prepared[i], ratios[i].as_ref(), &force);
            violations += fails.len();
            // This pair's reported inequality: the first failure if it is a separation,
            // else the one with the most negative slack.
            let mut best: Option<Violation3<F>> = None;
            for (q, s) in fails {
                let cand = Violation3 {
                    vertex: idx,
                    contact: i,
                    inequality: q,
                    slack: s,
                    force: force.clone(),
                };
                if best.as_ref().is_none() || worse(&cand, best.as_ref().expect("some")) {
                    best = Some(cand);
                }
            }
            if let Some(b) = best {
                if per_contact[i].as_ref().is_none()
                    || worse(&b, per_contact[i].as_ref().expect("some"))
                {
                    per_contact[i] = Some(b);
                }
            }
        }
    }
    Evaluation3 {
        worst: overall_worst3(&per_contact),
        per_contact,
        violations,
    }
}

/// The worst of the contacts' worst violations: a separation before a slip, then the more
/// negative slack; the first contact on ties (or when slacks are outside the field).
pub fn overall_worst3<F: OrderedField>(
    per_contact: &[Option<Violation3<F>>],
) -> Option<Violation3<F>> {
    let mut worst: Option<Violation3<F>> = None;
    for v in per_contact.iter().flatten() {
        if worst.as_ref().is_none() || worse(v, worst.as_ref().expect("some")) {
            worst = Some(v.clone());
        }
    }
    worst
}

/// The scales λ ≥ 0 with which λ·f0 passes: [least, greatest] (greatest `None`: unbounded).
#[derive(Clone, Debug)]
pub struct PreloadScale3<F> {
    pub least: Root<F>,
    pub greatest: Option<Root<F>>,
}

/// Why the preload scale cannot be computed (it is well defined; its value is not in the
/// field's terms).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ScaleError {
    /// A pyramid contact (0-based) whose |u|/|n| or |v|/|n| is not in the field: the face
    /// slacks, linear in λ, have coefficients outside F.
    PyramidRatio { contact: usize },
}

/// The scales λ ≥ 0 such that λ·f0 + y lies in every closed cone for every set vertex y;
/// `Ok(None)` when no λ ≥ 0 works.
///
/// Linear cones (pyramid faces, α_n ≥ 0): the slack at λf0 + y is λ·slack(f0) + slack(y),
/// as planar (values need |u|/|n|, |v|/|n| in F, else [`ScaleError::PyramidRatio`] — unless
/// the contact has no preload, when only y's verdict matters). A frictionless contact's tangential equality λf0_u + y_u = 0 (y_u = 0)
/// forces λ = 0 when f0_u ≠ 0. Circular cones: [`circular_span`] per vertex. The least λ is
/// the largest left endpoint (and 0), the greatest the smallest right endpoint.
pub fn preload_scale<F: OrderedField>(
    prepared: &[Prepared<F>],
    field_radicand: Option<u64>,
    vertices: &[SetVertex<F>],
    f0: &[[F; 3]],
) -> Result<Option<PreloadScale3<F>>, ScaleError> {
    let zero = F::zero();
    let mut span = Span {
        lo: Some(Root::of(zero.clone())),
        hi: None,
    };
    for (i, p) in prepared.iter().enumerate() {
        let a = &f0[i];
        let unloaded = a.iter().all(|x| x.is_zero());
        // Face slacks as values need |u|/|n|, |v|/|n| ∈ F; without a preload at this
        // contact only their signs at y matter (λ does not act), which are exact anyway.
        let ratios = match p.cone {
            Cone::Pyramid { .. } if !unloaded => Some(
                p.face_ratios(field_radicand)
                    .ok_or(ScaleError::PyramidRatio { contact: i })?,
            ),
            _ => None,
        };
        if matches!(p.cone, Cone::Frictionless) && (!a[0].is_zero() || !a[1].is_zero()) {
            span = span.meet(&Span {
                lo: None,
                hi: Some(Root::of(zero.clone())),
            });
        }
        for v in vertices {
            let b = alpha_of(&v.y, i);
            let s = match &p.cone {
                Cone::Circular { mu } => circular_span(&p.ratios_squared, mu, a, &b),
                Cone::Frictionless => linear_span(&a[2], &b[2]),
                Cone::Pyramid { .. } if unloaded => (p.violation(&b).is_none()).then(Span::all),
                Cone::Pyramid { .. } => {
                    let r = ratios.as_ref().expect("pyramid ratios");
                    let mut s = linear_span(&a[2], &b[2]);
                    for k in 0..p.faces.len() {
                        s = match (
                            s,
                            linear_span(&p.face_slack(k, r, a), &p.face_slack(k, r, &b)),
                        ) {
                            (Some(x), Some(y)) => Some(x.meet(&y)),
                            _ => None,
                        };
                    }
                    s
                }
            };
            let Some(s) = s else {
                return Ok(None);
            };
            span = span.meet(&s);
            if span.is_empty() {
                return Ok(None);
            }
        }
    }
    Ok(Some(PreloadScale3 {
        least: span.lo.expect("bounded below by 0"),
        greatest: span.hi,
    }))
}

/// A value a + b√d in the report grammar: in F when it lies there (printed as F prints),
/// else over Q as `a+b*sqrt(D)` (D square-free, [`RationalSurd`]); `None` when F = Q(√d)
/// and the value is outside it (a nested or second radical).
pub fn root_text<F: OrderedField>(r: &Root<F>, field_radicand: Option<u64>) -> Option<String> {
    if let Some(x) = r.in_field(field_radicand) {
        return Some(x.exact_string());
    }
    if field_radicand.is_some() {
        return None;
    }
    r.over_q().map(|s: RationalSurd| s.text())
}

/// The 3-D analogue of the paper's rule (18) (Lemma 5.1) for one contact, squared.
///
/// Planar (18): f0_n > 2·max(−m, M)/((1 − s)μ), s = |f0_t|/(μ f0_n); the proof's version
/// f0_n > (2/(1 − s))·max(−m, M/μ). The proof carries over to a circular cone word for word
/// with |f_t| the Euclidean norm of the tangential force (a norm: the triangle inequality
/// |f0_t + y_t| ≤ |f0_t| + |y_t| is all it uses), in α units: |f_t|/|n| =
/// √((α_u²|u|² + α_v²|v|²)/|n|²). M = max |Δf_t|/|n| and s are square roots of field values
/// (M² = `max_tangential_squared`, s² = σ = T(f0)/(μ² f0_n²)), so the thresholds are given
/// squared (f0_n > 0, so f0_n > θ ⇔ f0_n² > θ²):
/// θ² = 4·max(−m, M)²/((1 − s)²μ²) and θ² = 4·max(m², M²/μ²)/(1 − s)² (m² only when
/// m < 0), with 1/(1 − s)² = (1 + σ + 2√σ)/(1 − σ)²: values a + b√σ.
#[derive(Clone, Debug)]
pub struct Lemma51Squared<F> {
    /// σ = s²; `None` when undefined (μ = 0, frictionless or pyramid contact, or f0_n ≤ 0).
    pub s_squared: Option<F>,
    /// Rule (18) as printed, squared; `None` when σ is undefined or ≥ 1.
    pub printed_squared: Option<Root<F>>,
    /// As the proof derives it, squared; same conditions.
    pub as_proved_squared: Option<Root<F>>,
}

/// The squared rule (18) per contact ([`Lemma51Squared`]); `preload` `None`: s = 0.
pub fn lemma_5_1_squared<F: OrderedField>(
    prepared: &[Prepared<F>],
    extremes: &[Extremes3<F>],
    preload: Option<&[[F; 3]]>,
) -> Vec<Lemma51Squared<F>> {
    prepared
        .iter()
        .zip(extremes)
        .enumerate()
        .map(|(i, (p, e))| {
            let none = Lemma51Squared {
                s_squared: None,
                printed_squared: None,
                as_proved_squared: None,
            };
            // For circular cones only: the proof bounds |f_t| by the Euclidean norm, which an
            // inscribed pyramid does not bound by μ f_n.
            let Cone::Circular { mu } = &p.cone else {
                return none;
            };
            if !mu.is_positive() {
                return none;
            }
            let mu2 = mu.clone() * mu;
            let sigma = match preload {
                None => F::zero(),
                Some(f0) => {
                    let a = &f0[i];
                    if !a[2].is_positive() {
                        return none;
                    }
                    p.tangential_squared(a) / &(mu2.clone() * &a[2] * &a[2])
                }
            };
            if sigma >= F::one() {
                return Lemma51Squared {
                    s_squared: Some(sigma),
                    printed_squared: None,
                    as_proved_squared: None,
                };
            }
            let m2 = if e.min_normal.is_negative() {
                e.min_normal.clone() * &e.min_normal
            } else {
                F::zero()
            };
            let big2 = &e.max_tangential_squared;
            let max2 = |x: &F, y: &F| if x > y { x.clone() } else { y.clone() };
            let four = F::from_i64(4);
            // 1/(1 − s)² = (1 + σ)/(1 − σ)² + (2/(1 − σ)²)√σ.
            let om = F::one() - &sigma;
            let om2 = om.clone() * &om;
            let scaled = |k: F| Root {
                a: k.clone() * &(F::one() + &sigma) / &om2,
                b: k * &F::from_i64(2) / &om2,
                d: sigma.clone(),
            };
            let printed = scaled(four.clone() * &max2(&m2, big2) / &mu2);
            let as_proved = scaled(four * &max2(&m2, &(big2.clone() / &mu2)));
            Lemma51Squared {
                s_squared: Some(sigma),
                printed_squared: Some(printed),
                as_proved_squared: Some(as_proved),
            }
        })
        .collect()
}

/// The complete 3-D sign-off.
#[derive(Clone, Debug)]
pub struct Signoff3<F> {
    pub vertices: Vec<SetVertex<F>>,
    pub extremes: Vec<Extremes3<F>>,
    pub evaluation: Evaluation3<F>,
    /// `Ok(None)`: no λ ≥ 0 passes.
    pub preload_scale: Result<Option<PreloadScale3<F>>, ScaleError>,
    pub lemma_5_1: Vec<Lemma51Squared<F>>,
}

impl<F: OrderedField> Signoff3<F> {
    pub fn passes(&self) -> bool {
        self.evaluation.worst.is_none()
    }
}

/// Runs the whole sign-off: set vertices, extremes, verdict, preload scale, rule (18).
pub fn sign_off3<F: OrderedField>(s: &Setup3<F>) -> Result<Signoff3<F>, Unbalanced> {
    let vertices = set_vertices(&s.grasp, &s.wrenches)?;
    let prepared = s.prepared();
    let f0 = s.preload_or_zero();
    let ext = extremes(&prepared, &vertices);
    let evaluation = evaluate(&prepared, s.field_radicand, &vertices, &f0);
    let preload_scale = preload_scale(&prepared, s.field_radicand, &vertices, &f0);
    let lemma = lemma_5_1_squared(&prepared, &ext, s.preload.as_deref());
    Ok(Signoff3 {
        vertices,
        extremes: ext,
        evaluation,
        preload_scale,
        lemma_5_1: lemma,
    })
}

#[cfg(test)]
mod tests;
