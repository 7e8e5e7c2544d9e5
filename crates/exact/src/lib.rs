//! Exact ordered fields for polybound.
//!
//! Everything polybound certifies is computed in an exact ordered field: the rationals
//! [`Rational`] (= `BigRational`) or a real quadratic field Q(√d) ([`Quadratic`]). The
//! engine is generic over [`OrderedField`]; this crate also owns the number grammar of
//! docs/format.md, "Numbers" ([`parse_number`]) and the exact printing of values
//! ([`OrderedField::exact_string`]), so that what a report prints reads back to the same
//! value.
//!
//! There is no floating point in this crate: decimal approximations for human-readable
//! output are computed with integer arithmetic ([`approx_decimal`]).

mod decimal;
mod parse;
mod quadratic;
pub mod ratio;
mod rational;

pub use decimal::approx_decimal;
pub use num_bigint::BigInt;
pub use num_rational::BigRational;
pub use parse::{
    parse_number, parse_value, NumberError, ParsedNumber, MAX_EXPONENT, MAX_NUMBER_BITS,
    MAX_NUMBER_CHARS, MAX_RADICAND, MAX_VALUE_BITS, MAX_VALUE_CHARS,
};
pub use quadratic::Quadratic;

use std::cmp::Ordering;
use std::fmt::{Debug, Display};
use std::hash::Hash;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// The rationals, exactly.
pub type Rational = BigRational;

/// An exact ordered field: the number type the whole exact engine is generic over.
///
/// Implementations must be exact: `sign` never errs, `==` is mathematical equality and
/// `Hash` agrees with it. Division by zero is a logic error (panics); the engine only
/// divides by values it has tested to be nonzero.
pub trait OrderedField:
    Clone
    + Eq
    + Ord
    + Hash
    + Debug
    + Display
    + Send
    + Sync
    + 'static
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + for<'a> Div<&'a Self, Output = Self>
{
    fn zero() -> Self;
    fn one() -> Self;
    fn from_i64(v: i64) -> Self;
    fn from_rational(r: &BigRational) -> Self;
    /// Converts a parsed number of the file's field; `None` if it does not belong to the field
    /// (a value with √d handed to the rationals).
    fn from_quadratic(q: &Quadratic) -> Option<Self>;
    /// The value as an element of Q(√d) (every field here embeds in one).
    fn to_quadratic(&self) -> Quadratic;
    fn is_zero(&self) -> bool;
    /// The sign, exactly: `Less`, `Equal` or `Greater` than zero.
    fn sign(&self) -> Ordering;
    fn abs(&self) -> Self {
        if self.sign() == Ordering::Less {
            -self.clone()
        } else {
            self.clone()
        }
    }
    fn is_positive(&self) -> bool {
        self.sign() == Ordering::Greater
    }
    fn is_negative(&self) -> bool {
        self.sign() == Ordering::Less
    }
    /// ⌊self · scale⌋, exactly (used for decimal approximations without floating point).
    fn floor_scaled(&self, scale: &BigInt) -> BigInt;
    /// The value in the input grammar of docs/format.md, "Numbers" (`"-1/2"`,
    /// `"1/3*sqrt(3)"`, `"-1/2+sqrt(3)"`).
    fn exact_string(&self) -> String {
        self.to_quadratic().to_string()
    }
    /// Rough size of the value in bits (numerators and denominators), for limits on growth.
    fn bit_size(&self) -> u64;
    /// self − a·b (the simplex's elimination step); fields may compute it with less work.
    fn sub_mul(self, a: &Self, b: &Self) -> Self {
        self - a.clone() * b
    }
    /// self + a·b (a dot product's step); fields may compute it with less work.
    fn add_mul(self, a: &Self, b: &Self) -> Self {
        self + a.clone() * b
    }
    /// self / p for p ≠ 0; fields may compute it with less work.
    fn div_by(self, p: &Self) -> Self {
        self / p
    }
}

/// The sign of `v` as a character of a sign vector: `+`, `-` or `0`.
pub fn sign_char<F: OrderedField>(v: &F) -> char {
    match v.sign() {
        Ordering::Greater => '+',
        Ordering::Less => '-',
        Ordering::Equal => '0',
    }
}
