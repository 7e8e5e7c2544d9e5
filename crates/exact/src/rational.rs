//! `OrderedField` for the rationals (`BigRational`).

use crate::{OrderedField, Quadratic};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;

impl OrderedField for BigRational {
    fn zero() -> Self {
        Zero::zero()
    }
    fn one() -> Self {
        One::one()
    }
    fn from_i64(v: i64) -> Self {
        BigRational::from_integer(BigInt::from(v))
    }
    fn from_rational(r: &BigRational) -> Self {
        r.clone()
    }
    fn from_quadratic(q: &Quadratic) -> Option<Self> {
        q.as_rational().cloned()
    }
    fn to_quadratic(&self) -> Quadratic {
        Quadratic::from_rational(self.clone())
    }
    fn is_zero(&self) -> bool {
        Zero::is_zero(self)
    }
    fn sign(&self) -> Ordering {
        if Signed::is_positive(self) {
            Ordering::Greater
        } else if Signed::is_negative(self) {
            Ordering::Less
        } else {
            Ordering::Equal
        }
    }
    fn floor_scaled(&self, scale: &BigInt) -> BigInt {
        (self.numer() * scale).div_floor(self.denom())
    }
    fn exact_string(&self) -> String {
        format_rational(self)
    }
    fn bit_size(&self) -> u64 {
        self.numer().bits() + self.denom().bits()
    }
    fn sub_mul(self, a: &Self, b: &Self) -> Self {
        crate::ratio::sub_mul(&self, a, b)
    }
    fn add_mul(self, a: &Self, b: &Self) -> Self {
        crate::ratio::add_mul(&self, a, b)
    }
    fn div_by(self, p: &Self) -> Self {
        crate::ratio::div(&self, p)
    }
}

/// `p/q` in lowest terms, `p` alone when q = 1.
pub(crate) fn format_rational(r: &BigRational) -> String {
    if r.denom().is_one() {
        r.numer().to_string()
    } else {
        format!("{}/{}", r.numer(), r.denom())
    }
}
