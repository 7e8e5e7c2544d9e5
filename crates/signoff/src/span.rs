//! Sets of preload scales λ: closed intervals of reals with endpoints a + b√d, and the
//! set of λ with which λ·a + b lies in a cone — a half-line for a linear inequality, the
//! intersection of a line with a circular cone for the circle (docs/signoff.md, "Least
//! preload scale"). Used by the planar and the three-dimensional sign-off alike.

use crate::surd::Root;
use polybound_exact::OrderedField;
use std::cmp::Ordering;

/// A closed interval of reals with endpoints a + b√d (`None`: infinite).
#[derive(Clone, Debug)]
pub struct Span<F> {
    pub lo: Option<Root<F>>,
    pub hi: Option<Root<F>>,
}

impl<F: OrderedField> Span<F> {
    pub fn all() -> Self {
        Span { lo: None, hi: None }
    }
    pub fn is_empty(&self) -> bool {
        matches!((&self.lo, &self.hi), (Some(l), Some(h)) if l > h)
    }
    pub fn meet(&self, o: &Span<F>) -> Span<F> {
        let lo = match (&self.lo, &o.lo) {
            (Some(a), Some(b)) => Some(if a >= b { a.clone() } else { b.clone() }),
            (a, b) => a.clone().or(b.clone()),
        };
        let hi = match (&self.hi, &o.hi) {
            (Some(a), Some(b)) => Some(if a <= b { a.clone() } else { b.clone() }),
            (a, b) => a.clone().or(b.clone()),
        };
        Span { lo, hi }
    }
    /// The smallest span containing both (both nonempty).
    pub fn hull(&self, o: &Span<F>) -> Span<F> {
        let lo = match (&self.lo, &o.lo) {
            (Some(a), Some(b)) => Some(if a <= b { a.clone() } else { b.clone() }),
            _ => None,
        };
        let hi = match (&self.hi, &o.hi) {
            (Some(a), Some(b)) => Some(if a >= b { a.clone() } else { b.clone() }),
            _ => None,
        };
        Span { lo, hi }
    }
}

/// {λ : aλ + b ≥ 0}, or `None` when empty.
pub fn linear_span<F: OrderedField>(a: &F, b: &F) -> Option<Span<F>> {
    if a.is_zero() {
        return (!b.is_negative()).then(Span::all);
    }
    let r = Root::of(-b.clone() / a);
    Some(if a.is_positive() {
        Span {
            lo: Some(r),
            hi: None,
        }
    } else {
        Span {
            lo: None,
            hi: Some(r),
        }
    })
}

/// {λ : λa + b in the closed circular cone of μ}, a closed interval (the cone is convex)
/// or `None` when empty.
///
/// With T(x, z) = ρ_u x_u z_u + ρ_v x_v z_v (ρ = |u|²/|n|², |v|²/|n|², `rho`), the slip slack at λa + b is
/// q(λ) = Aλ² + 2Bλ + C, A = μ²a_n² − T(a, a), B = μ²a_n b_n − T(a, b),
/// C = μ²b_n² − T(b, b), with roots (−B ± √Δ)/A, Δ = B² − AC. {q ≥ 0} is the line's
/// intersection with the double cone (both nappes): for A > 0 (a inside a nappe) ℝ when
/// Δ ≤ 0, else (−∞, r₁] ∪ [r₂, ∞); for A < 0 empty when Δ < 0, else [r₁, r₂]; for A = 0 a
/// half-line from −C/(2B) (or ℝ or ∅ when B = 0). Intersected with {λa_n + b_n ≥ 0} (the
/// nappe of f_n ≥ 0) at most one piece remains (the result is convex).
pub fn circular_span<F: OrderedField>(
    rho: &[F; 2],
    mu: &F,
    a: &[F; 3],
    b: &[F; 3],
) -> Option<Span<F>> {
    let h = linear_span(&a[2], &b[2])?;
    let mu2 = mu.clone() * mu;
    let [ru, rv] = rho;
    let t = |x: &[F; 3], z: &[F; 3]| x[0].clone() * &z[0] * ru + x[1].clone() * &z[1] * rv;
    let qa = mu2.clone() * &a[2] * &a[2] - t(a, a);
    let qb = mu2.clone() * &a[2] * &b[2] - t(a, b);
    let qc = mu2 * &b[2] * &b[2] - t(b, b);
    let disc = qb.clone() * &qb - qa.clone() * &qc;
    let pieces: Vec<Span<F>> = match qa.sign() {
        Ordering::Greater | Ordering::Less if disc.is_negative() => {
            if qa.is_positive() {
                vec![Span::all()]
            } else {
                vec![]
            }
        }
        Ordering::Greater if disc.is_zero() => vec![Span::all()],
        Ordering::Greater | Ordering::Less => {
            let mid = -qb.clone() / &qa;
            let w = F::one() / &qa;
            // r_minus = mid − w√Δ, r_plus = mid + w√Δ; r_minus < r_plus iff A > 0.
            let r_minus = Root {
                a: mid.clone(),
                b: -w.clone(),
                d: disc.clone(),
            };
            let r_plus = Root {
                a: mid,
                b: w,
                d: disc,
            };
            if qa.is_positive() {
                vec![
                    Span {
                        lo: None,
                        hi: Some(r_minus),
                    },
                    Span {
                        lo: Some(r_plus),
                        hi: None,
                    },
                ]
            } else {
                vec![Span {
                    lo: Some(r_plus),
                    hi: Some(r_minus),
                }]
            }
        }
        Ordering::Equal => {
            let two_b = F::from_i64(2) * &qb;
            linear_span(&two_b, &qc).into_iter().collect()
        }
    };
    let mut out: Option<Span<F>> = None;
    for piece in pieces {
        let m = piece.meet(&h);
        if m.is_empty() {
            continue;
        }
        // Two nonempty pieces would make the set non-convex: impossible for a convex cone.
        debug_assert!(out.is_none(), "the line meets the cone in one interval");
        out = Some(match out {
            None => m,
            Some(o) => o.hull(&m),
        });
    }
    out
}
