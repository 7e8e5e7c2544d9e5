//! The filter's version of [`crate::span::circular_span`]: the set of λ with which
//! λa + y lies in a closed circular cone, in interval arithmetic. It answers only when every
//! sign and comparison the exact case analysis makes is certain; otherwise the caller
//! computes the exact set (docs/kernel.md, "When the filter cannot decide").

use super::state::ContactCtx;
use crate::surd::Root;
use polybound_kernel::Interval;
use std::cmp::Ordering;

/// The per-contact constants of the circle's quadratic q(λ) = Aλ² + 2Bλ + C (A depends on
/// the preload only).
#[derive(Clone, Debug)]
pub struct CircleConst {
    /// sign and enclosure of a_n, and of 1/a_n (a_n ≠ 0).
    pub an_sign: Ordering,
    pub inv_an: Interval,
    /// sign and enclosures of A and 1/A (A ≠ 0).
    pub qa_sign: Ordering,
    pub inv_qa: Interval,
    pub qa: Interval,
}

type Ends<F> = (
    Option<(Interval, Option<Root<F>>)>,
    Option<(Interval, Option<Root<F>>)>,
);

/// A piece (lo, hi) of λ with enclosed ends (`None`: infinite).
type Piece = (Option<Interval>, Option<Interval>);

fn meet(x: Piece, h: Piece) -> Option<Piece> {
    let lo = match (x.0, h.0) {
        (Some(a), Some(b)) => Some(match a.cmp(b)? {
            Ordering::Less => b,
            _ => a,
        }),
        (a, b) => a.or(b),
    };
    let hi = match (x.1, h.1) {
        (Some(a), Some(b)) => Some(match a.cmp(b)? {
            Ordering::Greater => b,
            _ => a,
        }),
        (a, b) => a.or(b),
    };
    Some((lo, hi))
}

/// `Some(true)` when the piece is certainly empty, `Some(false)` certainly not.
fn empty(p: &Piece) -> Option<bool> {
    match (p.0, p.1) {
        (Some(l), Some(h)) => match l.cmp(h)? {
            Ordering::Greater => Some(true),
            _ => Some(false),
        },
        _ => Some(false),
    }
}

/// The set for force change y (the contact's coordinates u, v, n): `Some(Some(ends))`,
/// `Some(None)` when certainly empty, `None` when the filter cannot decide.
pub fn span_filter<F>(c: &ContactCtx<F>, y: &[Interval]) -> Option<Option<Ends<F>>> {
    let k = c.circle.as_ref().expect("a circular contact");
    if !(k.inv_an.is_finite() && k.inv_qa.is_finite()) {
        return None; // a reciprocal not enclosed: the exact set
    }
    let a = &c.ai;
    let (bn, an) = (y[2], a[2]);
    // The nappe f_n ≥ 0: λ a_n + b_n ≥ 0.
    let h: Piece = match k.an_sign {
        Ordering::Equal => match bn.sign()? {
            Ordering::Less => return Some(None),
            _ => (None, None),
        },
        Ordering::Greater => (Some(-(bn * k.inv_an)), None),
        Ordering::Less => (None, Some(-(bn * k.inv_an))),
    };
    let _ = an;
    let f = &c.filter;
    let t = |x: &[Interval], z: &[Interval]| f.rho_u() * x[0] * z[0] + f.rho_v() * x[1] * z[1];
    let mu2 = f.mu_squared();
    let qb = mu2 * a[2] * bn - t(a, y);
    let qc = mu2 * bn * bn - t(y, y);
    let disc = qb.sqr() - k.qa * qc;
    let pieces: Vec<Piece> = match k.qa_sign {
        Ordering::Equal => {
            // 2Bλ + C ≥ 0.
            match qb.sign()? {
                Ordering::Equal => match qc.sign()? {
                    Ordering::Less => vec![],
                    _ => vec![(None, None)],
                },
                Ordering::Greater => {
                    vec![(Some(-(qc * (qb * Interval::point(2.0)).recip()?)), None)]
                }
                Ordering::Less => vec![(None, Some(-(qc * (qb * Interval::point(2.0)).recip()?)))],
            }
        }
        qa => match disc.sign()? {
            Ordering::Less => {
                if qa == Ordering::Greater {
                    vec![(None, None)]
                } else {
                    vec![]
                }
            }
            Ordering::Equal if qa == Ordering::Greater => vec![(None, None)],
            _ => {
                let mid = -(qb * k.inv_qa);
                let root = disc.sqrt() * k.inv_qa;
                let (rm, rp) = (mid - root, mid + root);
                if qa == Ordering::Greater {
                    vec![(None, Some(rm)), (Some(rp), None)]
                } else {
                    vec![(Some(rp), Some(rm))]
                }
            }
        },
    };
    let mut out: Option<Piece> = None;
    for p in pieces {
        let m = meet(p, h)?;
        if empty(&m)? {
            continue;
        }
        if out.is_some() {
            return None; // impossible for a convex cone; let the exact case analysis say
        }
        out = Some(m);
    }
    Some(out.map(|(lo, hi)| (lo.map(|x| (x, None)), hi.map(|x| (x, None)))))
}
