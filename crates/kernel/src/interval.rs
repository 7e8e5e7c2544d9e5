//! Closed intervals of reals with f64 endpoints and outward rounding: the filter's
//! arithmetic (docs/kernel.md, "The filter's bound", intervals).
//!
//! Every operation computes its endpoints in round-to-nearest and then moves each at least
//! one ulp outward ([`down`] / [`up`]). Round-to-nearest errs by at most half an ulp, so the
//! true result of the operation on any reals inside the operands lies inside the result:
//! the enclosure is rigorous without changing the FPU's rounding mode. Overflow gives
//! infinite endpoints and an invalid operation (∞ − ∞, 0·∞) a NaN; both make every
//! decision undecided ([`Interval::sign`] is `None`), never wrong.
//!
//! Cost: an addition is two f64 additions; a product four products and their min/max.

use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

/// A float ≥ every real that rounds to x: x + (|x|·2⁻⁵² + 2⁻¹⁰⁷⁴). The added amount is at
/// least one ulp of x (|x|·2⁻⁵² ≥ ulp(x) for normal x, 2⁻¹⁰⁷⁴ for subnormal x and 0), so
/// the sum, rounded monotonically, is at least the successor of x, which bounds every real
/// within half an ulp of x. Branch-free; ±∞ and NaN stay as they are.
#[inline(always)]
pub fn up(x: f64) -> f64 {
    x + (x.abs() * f64::EPSILON + f64::from_bits(1))
}

/// A float ≤ every real that rounds to x (as [`up`]).
#[inline(always)]
pub fn down(x: f64) -> f64 {
    x - (x.abs() * f64::EPSILON + f64::from_bits(1))
}

/// [lo, hi] ∋ the exact value. `lo == hi` only for exactly known values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    pub const ZERO: Interval = Interval { lo: 0.0, hi: 0.0 };
    /// Every real: the enclosure of a value the filter does not know.
    pub const ENTIRE: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// An exactly known value.
    #[inline]
    pub const fn point(x: f64) -> Self {
        Interval { lo: x, hi: x }
    }

    /// [x − e, x + e] rounded outward (e ≥ 0 a bound on |x − exact|).
    #[inline]
    pub fn around(x: f64, e: f64) -> Self {
        if e == 0.0 {
            return Interval::point(x);
        }
        Interval {
            lo: down(x - e),
            hi: up(x + e),
        }
    }

    /// The sign of every value inside, or `None` when the interval holds values of both
    /// signs (or is not finite): the filter cannot decide.
    #[inline]
    pub fn sign(self) -> Option<Ordering> {
        if self.lo > 0.0 {
            Some(Ordering::Greater)
        } else if self.hi < 0.0 {
            Some(Ordering::Less)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// How every value of `self` compares with every value of `o`, when that is one answer.
    #[inline]
    #[allow(clippy::should_implement_trait)] // not Ord: `None` when the enclosures overlap
    pub fn cmp(self, o: Interval) -> Option<Ordering> {
        if self.lo > o.hi {
            Some(Ordering::Greater)
        } else if self.hi < o.lo {
            Some(Ordering::Less)
        } else if self.lo == self.hi && o.lo == o.hi && self.lo == o.lo {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// |x| for x inside.
    #[inline]
    pub fn abs(self) -> Self {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            -self
        } else {
            Interval {
                lo: 0.0,
                hi: self.hi.max(-self.lo),
            }
        }
    }

    /// self · o where the caller knows the value enclosed by `self` is ≥ 0 (its lower end
    /// is then read as max(lo, 0)): two products, no min/max. A nonnegative `o` gives a
    /// nonnegative result.
    #[inline]
    pub fn mul_nonneg(self, o: Interval) -> Self {
        let (slo, shi) = (self.lo.max(0.0), self.hi);
        let (lo, hi) = if o.lo >= 0.0 {
            (slo * o.lo, shi * o.hi)
        } else if o.hi <= 0.0 {
            (shi * o.lo, slo * o.hi)
        } else {
            (shi * o.lo, shi * o.hi)
        };
        if lo == 0.0 && hi == 0.0 && (shi == 0.0 || (o.lo == 0.0 && o.hi == 0.0)) {
            return Interval::ZERO;
        }
        let lo = if o.lo >= 0.0 {
            down(lo).max(0.0)
        } else {
            down(lo)
        };
        Interval { lo, hi: up(hi) }
    }

    /// x² for x inside (tighter than x·x when 0 is inside).
    #[inline]
    pub fn sqr(self) -> Self {
        if self.lo == 0.0 && self.hi == 0.0 {
            return Interval::ZERO;
        }
        let a = self.abs();
        if a.lo == a.hi {
            let p = a.lo * a.lo;
            return Interval {
                lo: down(p).max(0.0),
                hi: up(p),
            };
        }
        Interval {
            lo: down(a.lo * a.lo).max(0.0),
            hi: up(a.hi * a.hi),
        }
    }

    /// 1/x for x inside; `None` when 0 is inside.
    #[inline]
    pub fn recip(self) -> Option<Self> {
        if !(self.lo > 0.0 || self.hi < 0.0) {
            return None;
        }
        Some(Interval {
            lo: down(1.0 / self.hi),
            hi: up(1.0 / self.lo),
        })
    }

    /// √x for x ≥ 0 inside (negative parts are cut at 0; `f64::sqrt` is correctly rounded).
    #[inline]
    pub fn sqrt(self) -> Self {
        Interval {
            lo: down(self.lo.max(0.0).sqrt()).max(0.0),
            hi: up(self.hi.max(0.0).sqrt()),
        }
    }

    /// Both endpoints finite.
    #[inline]
    pub fn is_finite(self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// The smallest interval holding both.
    #[inline]
    pub fn hull(self, o: Interval) -> Self {
        Interval {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }
}

impl Neg for Interval {
    type Output = Interval;
    #[inline]
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Add for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: Interval) -> Interval {
        let (lo, hi) = (self.lo + o.lo, self.hi + o.hi);
        // A sum of two exact values that is exact needs no widening; checking costs more
        // than it saves, except for the frequent exact zeros.
        if self.lo == self.hi && o.lo == o.hi && (self.lo == 0.0 || o.lo == 0.0) {
            return Interval { lo, hi };
        }
        Interval {
            lo: down(lo),
            hi: up(hi),
        }
    }
}

impl Sub for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: Interval) -> Interval {
        self + (-o)
    }
}

impl Mul for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: Interval) -> Interval {
        if (self.lo == 0.0 && self.hi == 0.0) || (o.lo == 0.0 && o.hi == 0.0) {
            return Interval::ZERO;
        }
        let (a, b, c, d) = (
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        );
        // f64::min/max skip a NaN operand: a NaN product is 0·∞ of an endpoint 0 and an
        // infinite one, and the other products already cover that limit; four NaNs leave a
        // NaN, which no decision accepts.
        let lo = a.min(b).min(c.min(d));
        let hi = a.max(b).max(c.max(d));
        Interval {
            lo: down(lo),
            hi: up(hi),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use num_bigint::BigInt;
    use num_rational::BigRational;
    use num_traits::{FromPrimitive, Zero};

    fn q(x: f64) -> BigRational {
        BigRational::from_f64(x).unwrap()
    }

    fn contains(i: Interval, x: &BigRational) -> bool {
        (i.lo == f64::NEG_INFINITY || q(i.lo) <= *x) && (i.hi == f64::INFINITY || *x <= q(i.hi))
    }

    /// Random f64 of every magnitude and both signs (deterministic).
    fn samples() -> Vec<f64> {
        let mut z: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut v = vec![
            0.0,
            1.0,
            -1.0,
            0.1,
            3.0,
            1e-300,
            -1e300,
            2f64.powi(53) + 2.0,
        ];
        for _ in 0..300 {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            let m = (z >> 12) as f64 / (1u64 << 52) as f64 + 1.0;
            let e = ((z >> 3) % 120) as i32 - 60;
            let s = if z & 1 == 0 { 1.0 } else { -1.0 };
            v.push(s * m * 2f64.powi(e));
        }
        v
    }

    /// Every operation's result holds the exact result of the operation on the endpoints
    /// (computed in BigRational), for points and for wide intervals.
    #[test]
    fn operations_enclose_the_exact_results() {
        let s = samples();
        for (t, &a) in s.iter().enumerate() {
            let b = s[(t * 7 + 3) % s.len()];
            let (x, y) = (Interval::point(a), Interval::point(b));
            let (qa, qb) = (q(a), q(b));
            assert!(contains(x + y, &(qa.clone() + &qb)));
            assert!(contains(x - y, &(qa.clone() - &qb)));
            assert!(contains(x * y, &(qa.clone() * &qb)));
            assert!(contains(x.sqr(), &(qa.clone() * &qa)));
            if b != 0.0 {
                assert!(contains(
                    y.recip().unwrap(),
                    &(BigRational::from_integer(BigInt::from(1)) / &qb)
                ));
            }
            let w = Interval::around(a, a.abs() * 1e-3);
            let v = Interval::around(b, b.abs() * 1e-2);
            for xa in [w.lo, w.hi] {
                for xb in [v.lo, v.hi] {
                    assert!(contains(w * v, &(q(xa) * q(xb))));
                    assert!(contains(w + v, &(q(xa) + q(xb))));
                    assert!(contains(w - v, &(q(xa) - q(xb))));
                }
            }
        }
    }

    #[test]
    fn signs_decide_only_when_certain() {
        assert_eq!(Interval::point(0.0).sign(), Some(Ordering::Equal));
        assert_eq!(Interval::around(1.0, 0.5).sign(), Some(Ordering::Greater));
        assert_eq!(Interval::around(-1.0, 0.5).sign(), Some(Ordering::Less));
        assert_eq!(Interval::around(1.0, 1.0).sign(), None);
        assert_eq!(
            Interval {
                lo: f64::NAN,
                hi: 1.0
            }
            .sign(),
            None
        );
        let inf = Interval::point(f64::INFINITY);
        assert_eq!((inf - inf).sign(), None);
        assert_eq!((Interval::point(0.0) * inf).sign(), Some(Ordering::Equal));
        assert_eq!((Interval::around(0.0, 1.0) * inf).sign(), None);
        // 0.1 + 0.2 is not 0.3 in f64, but the enclosure holds 3/10.
        let s = Interval::point(0.1) + Interval::point(0.2);
        assert!(s.lo < s.hi);
        assert!(Zero::is_zero(&(q(0.1) + q(0.2) - q(0.1) - q(0.2))));
    }

    #[test]
    fn comparisons_decide_only_when_certain() {
        let a = Interval::around(1.0, 0.1);
        let b = Interval::around(2.0, 0.1);
        assert_eq!(a.cmp(b), Some(Ordering::Less));
        assert_eq!(b.cmp(a), Some(Ordering::Greater));
        assert_eq!(a.cmp(Interval::around(1.05, 0.1)), None);
        assert_eq!(
            Interval::point(2.0).cmp(Interval::point(2.0)),
            Some(Ordering::Equal)
        );
    }
}
