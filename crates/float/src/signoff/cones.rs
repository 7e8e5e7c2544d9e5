//! Closed friction cones on the vertex set, in f64: extremes, verdict (worst violation),
//! preload scale and the paper's rule (18) (the mirror of `polybound_signoff::cones`; the
//! tolerances are those of the module doc of [`super`], "Tolerances").

use super::{FloatVertex, SignoffError, SlackTolerances};
use crate::FloatError;

/// Per contact: m_i, M_i and where they are attained (indices into the vertex list).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatExtremes {
    pub min_normal: f64,
    pub min_normal_at: usize,
    pub max_tangential: f64,
    pub max_tangential_at: usize,
}

/// One of the three inequalities of a closed friction cone, as a slack ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Inequality {
    /// f_n ≥ 0 (the contact does not separate).
    Normal,
    /// f_t ≤ μ f_n, slack μ f_n − f_t.
    SlipPositive,
    /// −f_t ≤ μ f_n, slack μ f_n + f_t.
    SlipNegative,
}

impl Inequality {
    pub const ALL: [Inequality; 3] = [
        Inequality::Normal,
        Inequality::SlipPositive,
        Inequality::SlipNegative,
    ];

    /// The inequality as reports print it (the exact engine's text).
    pub fn text(self) -> &'static str {
        match self {
            Inequality::Normal => "f_n >= 0",
            Inequality::SlipPositive => "f_t <= mu*f_n",
            Inequality::SlipNegative => "-f_t <= mu*f_n",
        }
    }

    /// What a violation means physically.
    pub fn meaning(self) -> &'static str {
        match self {
            Inequality::Normal => "the contact separates",
            Inequality::SlipPositive => "the contact slips along +t",
            Inequality::SlipNegative => "the contact slips along -t",
        }
    }

    /// The slack for the force (f_t, f_n) and friction μ.
    pub fn slack(self, mu: f64, ft: f64, fn_: f64) -> f64 {
        match self {
            Inequality::Normal => fn_,
            Inequality::SlipPositive => mu * fn_ - ft,
            Inequality::SlipNegative => mu * fn_ + ft,
        }
    }
}

/// An inequality that fails at a vertex (slack < −τ_i).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatViolation {
    pub vertex: usize,
    /// 0-based contact.
    pub contact: usize,
    pub inequality: Inequality,
    /// The slack, < −τ_i.
    pub slack: f64,
    /// The contact's total force f0_i + y_i, (f_t, f_n).
    pub force: [f64; 2],
}

/// The verdict on every vertex and contact.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatEvaluation {
    /// The worst violation; `None` when everything holds (within the tolerances).
    pub worst: Option<FloatViolation>,
    /// The worst violation per contact.
    pub per_contact: Vec<Option<FloatViolation>>,
    /// How many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// The scales λ ≥ 0 with which λ·f0 passes: [least, greatest] (`None`: unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPreloadScale {
    pub least: f64,
    pub greatest: Option<f64>,
}

/// Rule (18) for one contact (see the exact `Lemma51`).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatLemma51 {
    pub s: Option<f64>,
    pub printed: Option<f64>,
    pub as_proved: Option<f64>,
}

/// m_i, M_i per contact (first vertex attaining each, strict comparisons as in the exact
/// code). `vertices` must be nonempty.
pub fn extremes(vertices: &[FloatVertex], k: usize) -> Vec<FloatExtremes> {
    (0..k)
        .map(|i| {
            let mut e = FloatExtremes {
                min_normal: vertices[0].y[2 * i + 1],
                min_normal_at: 0,
                max_tangential: vertices[0].y[2 * i].abs(),
                max_tangential_at: 0,
            };
            for (idx, v) in vertices.iter().enumerate().skip(1) {
                if v.y[2 * i + 1] < e.min_normal {
                    e.min_normal = v.y[2 * i + 1];
                    e.min_normal_at = idx;
                }
                let t = v.y[2 * i].abs();
                if t > e.max_tangential {
                    e.max_tangential = t;
                    e.max_tangential_at = idx;
                }
            }
            e.min_normal += 0.0;
            e
        })
        .collect()
}

/// Is a violation (q, slack, tolerance τ) worse than `w` (tolerance τ_w)? Separations come
/// first, then a slack smaller by more than max(τ, τ_w).
pub(crate) fn precedes(
    q: Inequality,
    slack: f64,
    tau: f64,
    w: &FloatViolation,
    tau_w: f64,
) -> bool {
    let sep = |x: Inequality| x == Inequality::Normal;
    match (sep(q), sep(w.inequality)) {
        (true, false) => true,
        (false, true) => false,
        _ => slack < w.slack - tau.max(tau_w),
    }
}

/// The closed cones at every vertex with preload `f0`, violations being slacks < −τ_i.
pub fn evaluate(
    vertices: &[FloatVertex],
    friction: &[f64],
    f0: &[[f64; 2]],
    tol: &SlackTolerances,
) -> FloatEvaluation {
    let k = friction.len();
    let mut per_contact: Vec<Option<FloatViolation>> = vec![None; k];
    let mut violations = 0;
    for (idx, v) in vertices.iter().enumerate() {
        for i in 0..k {
            let ft = f0[i][0] + v.y[2 * i] + 0.0;
            let fnn = f0[i][1] + v.y[2 * i + 1] + 0.0;
            let tau = tol.slack[i];
            for q in Inequality::ALL {
                let s = q.slack(friction[i], ft, fnn);
                if s >= -tau {
                    continue;
                }
                violations += 1;
                let worse = match &per_contact[i] {
                    None => true,
                    Some(w) => precedes(q, s, tau, w, tau),
                };
                if worse {
                    per_contact[i] = Some(FloatViolation {
                        vertex: idx,
                        contact: i,
                        inequality: q,
                        slack: s,
                        force: [ft, fnn],
                    });
                }
            }
        }
    }
    FloatEvaluation {
        worst: overall_worst(&per_contact, tol),
        per_contact,
        violations,
    }
}

/// The worst of the per-contact worst violations: separations first, then a slack smaller
/// by more than the larger τ; within that of each other, with the same inequality, the
/// earlier vertex.
pub(crate) fn overall_worst(
    per_contact: &[Option<FloatViolation>],
    tol: &SlackTolerances,
) -> Option<FloatViolation> {
    let mut worst: Option<FloatViolation> = None;
    for v in per_contact.iter().flatten() {
        let better = match &worst {
            None => true,
            Some(w) => {
                let tie = tol.slack[v.contact].max(tol.slack[w.contact]);
                precedes(
                    v.inequality,
                    v.slack,
                    tol.slack[v.contact],
                    w,
                    tol.slack[w.contact],
                ) || (v.inequality == w.inequality
                    && (v.slack - w.slack).abs() <= tie
                    && v.vertex < w.vertex)
            }
        };
        if better {
            worst = Some(v.clone());
        }
    }
    worst
}

/// The scales λ ≥ 0 with which λ·f0 + y passes for every vertex y, or `None`
/// (module doc for the tolerances). Errors only if a ratio overflows f64.
pub fn preload_scale(
    vertices: &[FloatVertex],
    friction: &[f64],
    f0: &[[f64; 2]],
    tol: &SlackTolerances,
) -> Result<Option<FloatPreloadScale>, SignoffError> {
    let mut lower = 0.0_f64;
    let mut upper: Option<f64> = None;
    for v in vertices {
        for (i, &mu) in friction.iter().enumerate() {
            for q in Inequality::ALL {
                let a = q.slack(mu, f0[i][0], f0[i][1]);
                let mut b = q.slack(mu, v.y[2 * i], v.y[2 * i + 1]);
                if b.abs() <= tol.load_slack[i] {
                    b = 0.0;
                }
                if a.abs() <= tol.preload_slack[i] {
                    if b < 0.0 {
                        return Ok(None);
                    }
                    continue;
                }
                let r = -b / a + 0.0;
                if !r.is_finite() {
                    return Err(FloatError::NonFinite(
                        "a preload scale overflows f64 (the preload is negligible against the load)"
                            .into(),
                    )
                    .into());
                }
                if a > 0.0 {
                    lower = lower.max(r);
                } else if !matches!(upper, Some(u) if u <= r) {
                    upper = Some(r);
                }
            }
        }
    }
    Ok(match upper {
        Some(u) if u < lower - tol.rel * lower.max(u.abs()) => None,
        greatest => Some(FloatPreloadScale {
            least: lower,
            greatest: greatest.map(|u| u.max(lower)),
        }),
    })
}

/// Rule (18) per contact (`None` preload: s = 0).
pub fn lemma_5_1(
    extremes: &[FloatExtremes],
    friction: &[f64],
    preload: Option<&[[f64; 2]]>,
    rel: f64,
) -> Vec<FloatLemma51> {
    extremes
        .iter()
        .zip(friction)
        .enumerate()
        .map(|(i, (e, &mu))| {
            let none = FloatLemma51 {
                s: None,
                printed: None,
                as_proved: None,
            };
            if mu <= 0.0 {
                return none;
            }
            let s = match preload {
                None => 0.0,
                Some(p) => {
                    let [ft, fnn] = p[i];
                    if fnn <= 0.0 {
                        return none;
                    }
                    ft.abs() / (mu * fnn)
                }
            };
            if !s.is_finite() || s >= 1.0 - rel {
                return FloatLemma51 {
                    s: s.is_finite().then_some(s),
                    printed: None,
                    as_proved: None,
                };
            }
            let neg_m = -e.min_normal + 0.0;
            let one_minus_s = 1.0 - s;
            let printed = 2.0 * neg_m.max(e.max_tangential) / (one_minus_s * mu);
            let as_proved = 2.0 * neg_m.max(e.max_tangential / mu) / one_minus_s;
            let finite = |x: f64| x.is_finite().then_some(x + 0.0);
            FloatLemma51 {
                s: Some(s),
                printed: finite(printed),
                as_proved: finite(as_proved),
            }
        })
        .collect()
}
