//! Closed friction cones on the vertex set: extremes, verdict, least preload scale and the
//! paper's rule (18).
//!
//! With preload f0 and force change y, contact i carries f = f0_i + y_i with components
//! (f_t, f_n) = (α_t, α_n). The closed cone FC_i is three linear inequalities, each written
//! as a slack that must be ≥ 0 ([`Inequality`]): f_n, μ f_n − f_t and μ f_n + f_t. Each is
//! linear in y, so it holds on conv P̄(W) iff it holds at every vertex.

use crate::vertices::Vertex;
use polybound_exact::OrderedField;

/// Per contact: m_i = min Δα_n and M_i = max |Δα_t| over P̄(W), and where they are attained
/// (indices into the vertex list).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Extremes<F> {
    pub min_normal: F,
    pub min_normal_at: usize,
    pub max_tangential: F,
    pub max_tangential_at: usize,
}

/// Extremes per contact (the first vertex attaining each is recorded). `vertices` must be
/// nonempty (a balanced wrench has at least one basic solution).
pub fn extremes<F: OrderedField>(vertices: &[Vertex<F>], k: usize) -> Vec<Extremes<F>> {
    (0..k)
        .map(|i| {
            let mut e = Extremes {
                min_normal: vertices[0].y[2 * i + 1].clone(),
                min_normal_at: 0,
                max_tangential: vertices[0].y[2 * i].abs(),
                max_tangential_at: 0,
            };
            for (idx, v) in vertices.iter().enumerate().skip(1) {
                if v.y[2 * i + 1] < e.min_normal {
                    e.min_normal = v.y[2 * i + 1].clone();
                    e.min_normal_at = idx;
                }
                let t = v.y[2 * i].abs();
                if t > e.max_tangential {
                    e.max_tangential = t;
                    e.max_tangential_at = idx;
                }
            }
            e
        })
        .collect()
}

/// One of the three inequalities of a closed friction cone, as a slack ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Inequality {
    /// f_n ≥ 0 (the contact does not separate).
    Normal,
    /// f_t ≤ μ f_n, slack μ f_n − f_t (no slip along +t).
    SlipPositive,
    /// −f_t ≤ μ f_n, slack μ f_n + f_t (no slip along −t).
    SlipNegative,
}

impl Inequality {
    pub const ALL: [Inequality; 3] = [
        Inequality::Normal,
        Inequality::SlipPositive,
        Inequality::SlipNegative,
    ];

    /// The inequality as reports print it.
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

    /// The slack of this inequality for the force (f_t, f_n) and friction μ.
    pub fn slack<F: OrderedField>(self, mu: &F, ft: &F, fn_: &F) -> F {
        match self {
            Inequality::Normal => fn_.clone(),
            Inequality::SlipPositive => mu.clone() * fn_ - ft,
            Inequality::SlipNegative => mu.clone() * fn_ + ft,
        }
    }
}

/// An inequality that fails at a vertex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Violation<F> {
    /// Index into the vertex list.
    pub vertex: usize,
    /// 0-based contact.
    pub contact: usize,
    pub inequality: Inequality,
    /// The slack, < 0.
    pub slack: F,
    /// The contact's total force f0_i + y_i, (f_t, f_n).
    pub force: [F; 2],
}

/// The verdict on every vertex and contact.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Evaluation<F> {
    /// The worst violation: a separation (f_n < 0) if there is one, else a slip; among those
    /// the most negative slack (the first in vertex, contact, inequality order on ties).
    /// `None` when everything holds.
    pub worst: Option<Violation<F>>,
    /// The worst violation per contact (`None` where the contact passes).
    pub per_contact: Vec<Option<Violation<F>>>,
    /// How many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// Is a violation of `q` with `slack` worse than `w`? Separations come before slips (a
/// contact with f_n < 0 also fails its friction inequalities, but it separates), then the
/// more negative slack.
fn precedes<F: OrderedField>(q: Inequality, slack: &F, w: &Violation<F>) -> bool {
    let sep = |x: Inequality| x == Inequality::Normal;
    match (sep(q), sep(w.inequality)) {
        (true, false) => true,
        (false, true) => false,
        _ => *slack < w.slack,
    }
}

/// Evaluates the closed cones at every vertex with preload `f0` (zeros for none).
pub fn evaluate<F: OrderedField>(
    vertices: &[Vertex<F>],
    friction: &[F],
    f0: &[[F; 2]],
) -> Evaluation<F> {
    let k = friction.len();
    let mut per_contact: Vec<Option<Violation<F>>> = vec![None; k];
    let mut violations = 0;
    for (idx, v) in vertices.iter().enumerate() {
        for i in 0..k {
            let ft = f0[i][0].clone() + &v.y[2 * i];
            let fnn = f0[i][1].clone() + &v.y[2 * i + 1];
            for q in Inequality::ALL {
                let s = q.slack(&friction[i], &ft, &fnn);
                if !s.is_negative() {
                    continue;
                }
                violations += 1;
                let worse = match &per_contact[i] {
                    None => true,
                    Some(w) => precedes(q, &s, w),
                };
                if worse {
                    per_contact[i] = Some(Violation {
                        vertex: idx,
                        contact: i,
                        inequality: q,
                        slack: s,
                        force: [ft.clone(), fnn.clone()],
                    });
                }
            }
        }
    }
    Evaluation {
        worst: overall_worst(&per_contact),
        per_contact,
        violations,
    }
}

/// The worst of the contacts' worst violations: a separation before a slip, then the more
/// negative slack; among equal slacks of the same inequality the earlier vertex, else the
/// first contact.
pub fn overall_worst<F: OrderedField>(
    per_contact: &[Option<Violation<F>>],
) -> Option<Violation<F>> {
    let mut worst: Option<Violation<F>> = None;
    for v in per_contact.iter().flatten() {
        let better = match &worst {
            None => true,
            Some(w) => {
                precedes(v.inequality, &v.slack, w)
                    || (v.inequality == w.inequality && v.slack == w.slack && v.vertex < w.vertex)
            }
        };
        if better {
            worst = Some(v.clone());
        }
    }
    worst
}

/// The scales λ ≥ 0 with which λ·f0 passes: an interval [least, greatest] (greatest `None`
/// for unbounded).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PreloadScale<F> {
    pub least: F,
    pub greatest: Option<F>,
}

/// The scales λ ≥ 0 such that λ·f0 + y lies in every closed cone for every vertex y, or
/// `None` when no λ ≥ 0 works.
///
/// Each inequality's slack at λ·f0 + y is a·λ + b with a its slack at f0 and b at y (the
/// slacks are linear). a > 0 gives λ ≥ −b/a, a < 0 gives λ ≤ −b/a, a = 0 needs b ≥ 0 (a
/// preload on the cone's edge cannot be scaled into the cone's interior).
pub fn preload_scale<F: OrderedField>(
    vertices: &[Vertex<F>],
    friction: &[F],
    f0: &[[F; 2]],
) -> Option<PreloadScale<F>> {
    let mut lower = F::zero();
    let mut upper: Option<F> = None;
    for v in vertices {
        for (i, mu) in friction.iter().enumerate() {
            for q in Inequality::ALL {
                let a = q.slack(mu, &f0[i][0], &f0[i][1]);
                let b = q.slack(mu, &v.y[2 * i], &v.y[2 * i + 1]);
                if a.is_zero() {
                    if b.is_negative() {
                        return None;
                    }
                    continue;
                }
                let r = -b / &a;
                if a.is_positive() {
                    if r > lower {
                        lower = r;
                    }
                } else if !matches!(&upper, Some(u) if *u <= r) {
                    upper = Some(r);
                }
            }
        }
    }
    match upper {
        Some(u) if u < lower => None,
        greatest => Some(PreloadScale {
            least: lower,
            greatest,
        }),
    }
}

/// The least λ ≥ 0 with which λ·f0 passes (`min_preload_scale` of docs/format.md,
/// "check report"), or `None`.
pub fn min_preload_scale<F: OrderedField>(
    vertices: &[Vertex<F>],
    friction: &[F],
    f0: &[[F; 2]],
) -> Option<F> {
    preload_scale(vertices, friction, f0).map(|s| s.least)
}

/// The paper's rule (18) for one contact: with s_i = |f0_t|/(μ_i f0_n),
/// f_i^n(q0) > 2·max(−m_i, M_i)/((1 − s_i) μ_i) — a strict threshold on the normal preload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Lemma51<F> {
    /// s_i (0 without a preload); `None` when undefined (μ_i = 0 or f0_n ≤ 0).
    pub s: Option<F>,
    /// The printed rule (18): 2·max(−m, M)/((1 − s) μ); `None` when μ = 0, s ≥ 1, or the
    /// given preload has f0_n ≤ 0.
    pub printed: Option<F>,
    /// The rule as the proof of Lemma 5.1 derives it: f0_n > (2/(1 − s))·max(−m, M/μ)
    /// (the printed (18) divides −m by μ too, which the proof does not). Same conditions.
    pub as_proved: Option<F>,
}

/// Rule (18) per contact, from the extremes and the preload (`None`: s_i = 0).
pub fn lemma_5_1<F: OrderedField>(
    extremes: &[Extremes<F>],
    friction: &[F],
    preload: Option<&[[F; 2]]>,
) -> Vec<Lemma51<F>> {
    extremes
        .iter()
        .zip(friction)
        .enumerate()
        .map(|(i, (e, mu))| {
            let none = Lemma51 {
                s: None,
                printed: None,
                as_proved: None,
            };
            if !mu.is_positive() {
                return none;
            }
            let s = match preload {
                None => F::zero(),
                Some(p) => {
                    let [ft, fnn] = &p[i];
                    if !fnn.is_positive() {
                        return none;
                    }
                    ft.abs() / &(mu.clone() * fnn)
                }
            };
            if s >= F::one() {
                return Lemma51 {
                    s: Some(s),
                    printed: None,
                    as_proved: None,
                };
            }
            let neg_m = -e.min_normal.clone();
            let two = F::from_i64(2);
            let one_minus_s = F::one() - &s;
            let big = if neg_m > e.max_tangential {
                neg_m.clone()
            } else {
                e.max_tangential.clone()
            };
            let printed = two.clone() * &big / &(one_minus_s.clone() * mu);
            let m_over = e.max_tangential.clone() / mu;
            let big2 = if neg_m > m_over { neg_m } else { m_over };
            let as_proved = two * &big2 / &one_minus_s;
            Lemma51 {
                s: Some(s),
                printed: Some(printed),
                as_proved: Some(as_proved),
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }
    fn vertex(y: &[i64]) -> Vertex<Rational> {
        Vertex {
            wrench_vertex: 0,
            basis: vec![],
            y: y.iter().map(|&v| r(v)).collect(),
        }
    }
    fn ext(m: i64, big: i64) -> Extremes<Rational> {
        Extremes {
            min_normal: r(m),
            min_normal_at: 0,
            max_tangential: r(big),
            max_tangential_at: 0,
        }
    }

    #[test]
    fn slacks_by_hand() {
        let mu = r(1) / r(2);
        assert_eq!(Inequality::Normal.slack(&mu, &r(3), &r(4)), r(4));
        assert_eq!(Inequality::SlipPositive.slack(&mu, &r(3), &r(4)), r(-1));
        assert_eq!(Inequality::SlipNegative.slack(&mu, &r(3), &r(4)), r(5));
    }

    #[test]
    fn scale_interval_and_its_empty_cases() {
        let mu = [r(1)];
        // f0 = (0, 2), y = (1, −1): normal 2λ − 1 ≥ 0, sides 2λ − 2 ≥ 0 and 2λ ≥ 0 → λ ≥ 1.
        let s = preload_scale(&[vertex(&[1, -1])], &mu, &[[r(0), r(2)]]).unwrap();
        assert_eq!((s.least, s.greatest), (r(1), None));
        // f0 = (3, 1) is outside the cone (μf_n − f_t = −2 < 0): λ ≤ −b/a.
        let s = preload_scale(&[vertex(&[0, 2])], &mu, &[[r(3), r(1)]]).unwrap();
        assert_eq!((s.least, s.greatest), (r(0), Some(r(1))));
        assert_eq!(
            preload_scale(&[vertex(&[0, -2])], &mu, &[[r(3), r(1)]]),
            None,
            "upper bound below the lower"
        );
        // On the cone's edge (a = 0 for μf_n − f_t) with the load pushing out: no λ.
        assert_eq!(
            min_preload_scale(&[vertex(&[1, 0])], &mu, &[[r(1), r(1)]]),
            None
        );
        // No preload: 0 when y passes, none otherwise.
        let zero = [[r(0), r(0)]];
        assert_eq!(
            min_preload_scale(&[vertex(&[0, 1])], &mu, &zero),
            Some(r(0))
        );
        assert_eq!(min_preload_scale(&[vertex(&[0, -1])], &mu, &zero), None);
    }

    #[test]
    fn rule_18_values_and_where_it_does_not_apply() {
        let e = [ext(-1, 3)];
        // μ = 2, no preload: s = 0, printed 2·3/2 = 3, as proved 2·max(1, 3/2) = 3.
        let l = lemma_5_1(&e, &[r(2)], None);
        assert_eq!(l[0].s, Some(r(0)));
        assert_eq!(l[0].printed, Some(r(3)));
        assert_eq!(l[0].as_proved, Some(r(3)));
        // m dominates: m = −4, M = 1, μ = 2: printed 2·4/2 = 4, as proved 2·4 = 8.
        let l = lemma_5_1(&[ext(-4, 1)], &[r(2)], None);
        assert_eq!(
            (l[0].printed.clone(), l[0].as_proved.clone()),
            (Some(r(4)), Some(r(8)))
        );
        // s = 1/2 doubles both.
        let l = lemma_5_1(&[ext(-4, 1)], &[r(2)], Some(&[[r(1), r(1)]]));
        assert_eq!(l[0].s, Some(r(1) / r(2)));
        assert_eq!(l[0].printed, Some(r(8)));
        let none = |l: &Lemma51<Rational>| l.printed.is_none() && l.as_proved.is_none();
        assert!(none(&lemma_5_1(&e, &[r(0)], None)[0]), "μ = 0");
        assert!(
            none(&lemma_5_1(&e, &[r(1)], Some(&[[r(1), r(1)]]))[0]),
            "s = 1"
        );
        assert!(
            none(&lemma_5_1(&e, &[r(1)], Some(&[[r(0), r(0)]]))[0]),
            "f0_n = 0"
        );
        assert!(
            none(&lemma_5_1(&e, &[r(1)], Some(&[[r(0), r(-1)]]))[0]),
            "f0_n < 0"
        );
    }

    #[test]
    fn separations_come_before_slips_in_the_witness() {
        // contact 0 slips badly at vertex 0; contact 0 separates mildly at vertex 1.
        let vs = [vertex(&[10, 1]), vertex(&[0, -1])];
        let e = evaluate(&vs, &[r(1)], &[[r(0), r(0)]]);
        let w = e.worst.unwrap();
        assert_eq!(
            (w.vertex, w.inequality, w.slack),
            (1, Inequality::Normal, r(-1))
        );
        assert_eq!(e.violations, 4);
    }
}
