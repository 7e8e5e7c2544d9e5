//! The closed circular friction cones of the 3-D sign-off in f64: the two cone conditions,
//! their slacks at one contact force, and the interval of preload scales λ with which λf0 + y
//! lies in one contact's cone (roots of the quadratic, the cancellation-free formula).

use super::FloatContact3;

/// The two conditions of a closed circular cone.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Cone3Inequality {
    /// α_n ≥ 0: the contact does not separate.
    Normal,
    /// |α_u u + α_v v| ≤ μ α_n |n|: the contact does not slip.
    Friction,
}

/// (|u|², |v|², |n|²) of contact i.
pub(super) fn frame_sq(c: &FloatContact3) -> [f64; 3] {
    let sq = |a: [f64; 3]| a.iter().map(|x| x * x).sum::<f64>();
    [sq(c.tangents[0]), sq(c.tangents[1]), sq(c.normal)]
}

/// A contact's frame constants, computed once per sign-off: the squared lengths
/// ([`frame_sq`]) and the lengths (their square roots) of u, v, n.
#[derive(Clone, Copy, Debug)]
pub(super) struct Frame {
    pub(super) sq: [f64; 3],
    pub(super) len: [f64; 3],
    pub(super) frictionless: bool,
}

impl Frame {
    pub(super) fn of(c: &FloatContact3) -> Frame {
        let sq = frame_sq(c);
        Frame {
            sq,
            len: sq.map(f64::sqrt),
            frictionless: c.frictionless,
        }
    }
}

/// The normal slack |n| α_n and the friction slack μ²α_n²|n|² − α_u²|u|² − α_v²|v|².
pub(super) fn slacks(c: &Frame, mu: f64, a: [f64; 3]) -> (f64, f64) {
    let [uu, vv, nn] = c.sq;
    let normal = c.len[2] * a[2];
    if c.frictionless {
        return (normal, 0.0);
    }
    (
        normal,
        mu * mu * a[2] * a[2] * nn - a[0] * a[0] * uu - a[1] * a[1] * vv,
    )
}

/// An interval of λ (hi `None` = +∞); `None` for the empty set.
pub(super) type Interval = Option<(f64, Option<f64>)>;

pub(super) fn intersect(a: Interval, b: Interval) -> Interval {
    let (lo1, hi1) = a?;
    let (lo2, hi2) = b?;
    let lo = lo1.max(lo2);
    let hi = match (hi1, hi2) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, None) => x,
        (None, y) => y,
    };
    match hi {
        Some(h) if h < lo => None,
        _ => Some((lo, hi)),
    }
}

/// {λ : aλ + b ≥ 0}, a and b already snapped.
pub(super) fn linear_set(a: f64, b: f64) -> Interval {
    if a > 0.0 {
        Some((-b / a, None))
    } else if a < 0.0 {
        Some((f64::NEG_INFINITY, Some(-b / a)))
    } else if b >= 0.0 {
        Some((f64::NEG_INFINITY, None))
    } else {
        None
    }
}

/// Roots r1 ≤ r2 of Aλ² + Bλ + C (A ≠ 0, discriminant clamped at 0), by the
/// cancellation-free formula q = −(B + sign(B)√D)/2, roots q/A and C/q.
pub(super) fn roots(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    let d = b * b - 4.0 * a * c;
    if d < 0.0 {
        return None;
    }
    let sd = d.sqrt();
    let q = -0.5 * (b + if b >= 0.0 { sd } else { -sd });
    let (x, y) = if q == 0.0 { (0.0, 0.0) } else { (q / a, c / q) };
    Some((x.min(y), x.max(y)))
}

/// The λ with λf0 + y in contact i's closed cone, intersected with `linear` (the normal
/// condition), for the snapped quadratic Aλ² + Bλ + C ≥ 0. Convex in exact arithmetic
/// (a line meets a convex cone in an interval); of the two pieces outside the roots the
/// one inside the normal half-line is taken, the upper one on a numerical tie.
pub(super) fn cone_set(a: f64, b: f64, c: f64, linear: Interval) -> Interval {
    if a == 0.0 {
        return intersect(linear, linear_set(b, c));
    }
    match roots(a, b, c) {
        None if a > 0.0 => linear,
        None => None,
        Some((r1, r2)) if a > 0.0 => {
            let upper = intersect(linear, Some((r2, None)));
            if upper.is_some() {
                upper
            } else {
                intersect(linear, Some((f64::NEG_INFINITY, Some(r1))))
            }
        }
        Some((r1, r2)) => intersect(linear, Some((r1, Some(r2)))),
    }
}
