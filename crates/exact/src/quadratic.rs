//! Elements a + b√d of a real quadratic field Q(√d), d a square-free integer > 1.
//!
//! The radicand travels with the value (`d`), so that the field can be chosen at run time
//! from the input file. Invariant: `b == 0` ⇔ `d == 0` (a rational carries no radicand), so
//! derived equality and hashing are mathematical. Combining two values with different
//! nonzero radicands is a logic error: the parser rejects files that mix radicands.

use crate::rational::format_rational;
use crate::OrderedField;
use num_bigint::{BigInt, Sign};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::fmt;
use std::ops::{Add, Div, Mul, Neg, Sub};

#[derive(Clone, PartialEq, Eq, Hash, Debug)]
pub struct Quadratic {
    a: BigRational,
    b: BigRational,
    d: u64,
}

impl Quadratic {
    pub fn from_rational(a: BigRational) -> Self {
        Quadratic {
            a,
            b: <BigRational as Zero>::zero(),
            d: 0,
        }
    }

    /// a + b√d. `d` must be square-free and > 1 when `b ≠ 0` (checked in debug builds).
    pub fn new(a: BigRational, b: BigRational, d: u64) -> Self {
        debug_assert!(Zero::is_zero(&b) || d > 1, "radicand must be > 1");
        let mut q = Quadratic { a, b, d };
        q.normalize();
        q
    }

    fn normalize(&mut self) {
        if Zero::is_zero(&self.b) {
            self.d = 0;
        }
    }

    pub fn rational_part(&self) -> &BigRational {
        &self.a
    }
    pub fn sqrt_coefficient(&self) -> &BigRational {
        &self.b
    }
    /// The radicand d, or `None` for a rational value.
    pub fn radicand(&self) -> Option<u64> {
        if self.d == 0 {
            None
        } else {
            Some(self.d)
        }
    }
    pub fn as_rational(&self) -> Option<&BigRational> {
        if Zero::is_zero(&self.b) {
            Some(&self.a)
        } else {
            None
        }
    }

    fn common_d(&self, other: &Self) -> u64 {
        debug_assert!(
            self.d == 0 || other.d == 0 || self.d == other.d,
            "mixed radicands {} and {}",
            self.d,
            other.d
        );
        self.d.max(other.d)
    }

    /// a² − b²d, the field norm (nonzero for a nonzero value since √d is irrational).
    fn norm(&self) -> BigRational {
        &self.a * &self.a - &self.b * &self.b * BigRational::from_integer(BigInt::from(self.d))
    }
}

impl fmt::Display for Quadratic {
    /// The input grammar: `a`, `b*sqrt(d)`, `a+b*sqrt(d)`, `a-b*sqrt(d)`, with b = ±1 written
    /// as `sqrt(d)` / `-sqrt(d)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if Zero::is_zero(&self.b) {
            return write!(f, "{}", format_rational(&self.a));
        }
        let mag = Signed::abs(&self.b);
        let root = if mag.is_one() {
            format!("sqrt({})", self.d)
        } else {
            format!("{}*sqrt({})", format_rational(&mag), self.d)
        };
        let neg = Signed::is_negative(&self.b);
        if Zero::is_zero(&self.a) {
            write!(f, "{}{}", if neg { "-" } else { "" }, root)
        } else {
            write!(
                f,
                "{}{}{}",
                format_rational(&self.a),
                if neg { "-" } else { "+" },
                root
            )
        }
    }
}

impl Neg for Quadratic {
    type Output = Quadratic;
    fn neg(self) -> Quadratic {
        Quadratic {
            a: -self.a,
            b: -self.b,
            d: self.d,
        }
    }
}

impl<'a> Add<&'a Quadratic> for Quadratic {
    type Output = Quadratic;
    fn add(self, o: &'a Quadratic) -> Quadratic {
        let d = self.common_d(o);
        Quadratic::new(self.a + &o.a, self.b + &o.b, d)
    }
}
impl<'a> Sub<&'a Quadratic> for Quadratic {
    type Output = Quadratic;
    fn sub(self, o: &'a Quadratic) -> Quadratic {
        let d = self.common_d(o);
        Quadratic::new(self.a - &o.a, self.b - &o.b, d)
    }
}
impl<'a> Mul<&'a Quadratic> for Quadratic {
    type Output = Quadratic;
    fn mul(self, o: &'a Quadratic) -> Quadratic {
        let d = self.common_d(o);
        if Zero::is_zero(&self.b) && Zero::is_zero(&o.b) {
            return Quadratic::from_rational(self.a * &o.a);
        }
        let dd = BigRational::from_integer(BigInt::from(d));
        let a = &self.a * &o.a + &self.b * &o.b * dd;
        let b = &self.a * &o.b + &self.b * &o.a;
        Quadratic::new(a, b, d)
    }
}
impl<'a> Div<&'a Quadratic> for Quadratic {
    type Output = Quadratic;
    fn div(self, o: &'a Quadratic) -> Quadratic {
        if Zero::is_zero(&o.b) {
            let d = self.d;
            return Quadratic::new(self.a / &o.a, self.b / &o.a, d);
        }
        // (a + b√d)/(c + e√d) = (a + b√d)(c − e√d)/(c² − e²d)
        let n = o.norm();
        let conj = Quadratic {
            a: o.a.clone(),
            b: -o.b.clone(),
            d: o.d,
        };
        let p = self * &conj;
        let d = p.d;
        Quadratic::new(p.a / &n, p.b / &n, d)
    }
}

macro_rules! by_value {
    ($($tr:ident $m:ident),*) => {$(
        impl $tr<Quadratic> for Quadratic {
            type Output = Quadratic;
            fn $m(self, o: Quadratic) -> Quadratic { $tr::$m(self, &o) }
        }
    )*};
}
by_value!(Add add, Sub sub, Mul mul, Div div);

impl PartialOrd for Quadratic {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Quadratic {
    fn cmp(&self, other: &Self) -> Ordering {
        (self.clone() - other).sign()
    }
}

fn rat_sign(r: &BigRational) -> Ordering {
    r.cmp(&<BigRational as Zero>::zero())
}

impl OrderedField for Quadratic {
    fn zero() -> Self {
        Quadratic::from_rational(<BigRational as Zero>::zero())
    }
    fn one() -> Self {
        Quadratic::from_rational(<BigRational as One>::one())
    }
    fn from_i64(v: i64) -> Self {
        Quadratic::from_rational(BigRational::from_integer(BigInt::from(v)))
    }
    fn from_rational(r: &BigRational) -> Self {
        Quadratic::from_rational(r.clone())
    }
    fn from_quadratic(q: &Quadratic) -> Option<Self> {
        Some(q.clone())
    }
    fn to_quadratic(&self) -> Quadratic {
        self.clone()
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(&self.a) && Zero::is_zero(&self.b)
    }
    /// sign(a + b√d): when a and b disagree in sign, compare a² with b²d.
    fn sign(&self) -> Ordering {
        let sa = rat_sign(&self.a);
        let sb = rat_sign(&self.b);
        if sb == Ordering::Equal || sa == sb {
            return if sa == Ordering::Equal { sb } else { sa };
        }
        if sa == Ordering::Equal {
            return sb;
        }
        let a2 = &self.a * &self.a;
        let b2d = &self.b * &self.b * BigRational::from_integer(BigInt::from(self.d));
        if a2 > b2d {
            sa
        } else {
            sb
        }
    }
    /// ⌊(a + b√d)·s⌋ with integer square roots: write (a + b√d)s = (M + σ√T)/D with integers
    /// M, T ≥ 0, D > 0, σ = ±1; then ⌊·⌋ = ⌊(M + ⌊σ√T⌋)/D⌋ because no multiple of D lies
    /// strictly between ⌊N⌋ and N.
    fn floor_scaled(&self, scale: &BigInt) -> BigInt {
        let s = BigRational::from_integer(scale.clone());
        let c = &self.a * &s;
        let r = &self.b * &s;
        if Zero::is_zero(&r) {
            return c.numer().div_floor(c.denom());
        }
        let (u, v) = (c.numer().clone(), c.denom().clone());
        let (p, q) = (r.numer().clone(), r.denom().clone());
        let den = &q * &v;
        let m = &u * &q;
        let t = &v * &v * &p * &p * BigInt::from(self.d);
        let root = t.sqrt();
        let exact = &root * &root == t;
        let signed_floor = if p.sign() == Sign::Minus {
            -(if exact { root } else { root + 1 })
        } else {
            root
        };
        (m + signed_floor).div_floor(&den)
    }
    fn bit_size(&self) -> u64 {
        self.a.numer().bits()
            + self.a.denom().bits()
            + self.b.numer().bits()
            + self.b.denom().bits()
    }
    /// By components: (x_a + x_b√d) − (a_a + a_b√d)(b_a + b_b√d) with the gcd-saving
    /// rational products and sums of [`crate::ratio`].
    fn sub_mul(self, x: &Self, y: &Self) -> Self {
        use crate::ratio::{mul, sub_mul};
        let d = self.common_d(x).max(y.d);
        if Zero::is_zero(&x.b) && Zero::is_zero(&y.b) {
            return Quadratic::new(sub_mul(&self.a, &x.a, &y.a), self.b, d);
        }
        let dd = BigRational::from_integer(BigInt::from(d));
        let a = sub_mul(&sub_mul(&self.a, &x.a, &y.a), &mul(&x.b, &y.b), &dd);
        let b = sub_mul(&sub_mul(&self.b, &x.a, &y.b), &x.b, &y.a);
        Quadratic::new(a, b, d)
    }
}
