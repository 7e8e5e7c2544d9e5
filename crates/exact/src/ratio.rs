//! Rational arithmetic with smaller gcds (Knuth, TAOCP vol. 2, §4.5.1): the products and
//! sums of reduced fractions, computed so that every gcd is taken of the operands or of
//! the gcd of the denominators, never of the full product. The results are the reduced
//! fractions `num_rational` computes (tests/ratio.rs checks them against it); only the
//! work differs: `num_rational` reduces each product and sum by a gcd of the full result.
//!
//! For a/b · c/d with both reduced: with g₁ = gcd(a, d) and g₂ = gcd(c, b), the fraction
//! (a/g₁)(c/g₂) / ((b/g₂)(d/g₁)) is already reduced. For a/b + c/d: with g = gcd(b, d) and
//! t = a(d/g) + c(b/g), every common factor of t and (b/g)·d divides g, so with
//! g₂ = gcd(t, g) the sum is (t/g₂) / ((b/g)(d/g₂)).
//!
//! Most of these gcds pair a long integer with a short one (a huge numerator with a
//! small denominator). `num_integer`'s gcd of big integers is Stein's binary algorithm,
//! which spends O(n²) on such a pair; [`gcd`] takes remainders (Euclid, one division
//! O(n·m) per step) while the lengths differ and finishes in machine words when the
//! numbers fit.

use num_bigint::{BigInt, BigUint};
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// gcd(|a|, |b|) (0 when both are 0), as `num_integer` gives it.
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (mut x, mut y): (BigUint, BigUint) = (a.magnitude().clone(), b.magnitude().clone());
    if x < y {
        std::mem::swap(&mut x, &mut y);
    }
    loop {
        if y.is_zero() {
            return BigInt::from(x);
        }
        if let Some(small) = u64_of(&y) {
            let r = u64_of(&(&x % &y)).expect("a remainder below a word");
            return BigInt::from(gcd_u64(small, r));
        }
        if x.bits() > y.bits() {
            // Euclid's step (measured faster here than Stein's from one bit of difference
            // on: preload synthesis at k = 30 on 4-decimal data, 4.2 s → 3.6 s).
            let r = &x % &y;
            x = y;
            y = r;
        } else {
            // Equal lengths: Stein's algorithm, which needs no division.
            return BigInt::from(x.gcd(&y));
        }
    }
}

fn u64_of(x: &BigUint) -> Option<u64> {
    let d = x.to_u64_digits();
    match d.len() {
        0 => Some(0),
        1 => Some(d[0]),
        _ => None,
    }
}

fn gcd_u64(mut a: u64, mut b: u64) -> u64 {
    while b != 0 {
        (a, b) = (b, a % b);
    }
    a
}

/// a · b, reduced.
pub fn mul(x: &BigRational, y: &BigRational) -> BigRational {
    if x.is_zero() || y.is_zero() {
        return BigRational::zero();
    }
    let g1 = gcd(x.numer(), y.denom());
    let g2 = gcd(y.numer(), x.denom());
    let (n1, d2) = if g1.is_one() {
        (x.numer().clone(), y.denom().clone())
    } else {
        (x.numer() / &g1, y.denom() / &g1)
    };
    let (n2, d1) = if g2.is_one() {
        (y.numer().clone(), x.denom().clone())
    } else {
        (y.numer() / &g2, x.denom() / &g2)
    };
    BigRational::new_raw(n1 * n2, d1 * d2)
}

/// x + y, reduced.
pub fn add(x: &BigRational, y: &BigRational) -> BigRational {
    if x.is_zero() {
        return y.clone();
    }
    if y.is_zero() {
        return x.clone();
    }
    let (a, b) = (x.numer(), x.denom());
    let (c, d) = (y.numer(), y.denom());
    let g = gcd(b, d);
    if g.is_one() {
        // gcd(ad + cb, bd) = 1 when gcd(a, b) = gcd(c, d) = gcd(b, d) = 1.
        return BigRational::new_raw(a * d + c * b, b * d);
    }
    let bg = b / &g;
    let t: BigInt = a * (d / &g) + c * &bg;
    if t.is_zero() {
        return BigRational::zero();
    }
    let g2 = gcd(&t, &g);
    if g2.is_one() {
        BigRational::new_raw(t, bg * d)
    } else {
        BigRational::new_raw(t / &g2, bg * (d / g2))
    }
}

/// x − a·b, reduced: the update of a simplex tableau entry.
pub fn sub_mul(x: &BigRational, a: &BigRational, b: &BigRational) -> BigRational {
    let p = mul(a, b);
    if p.is_zero() {
        return x.clone();
    }
    add(x, &-p)
}

/// x / y (y ≠ 0), reduced.
pub fn div(x: &BigRational, y: &BigRational) -> BigRational {
    assert!(!y.is_zero(), "division by zero");
    let inv = if y.numer().is_negative() {
        BigRational::new_raw(-y.denom().clone(), -y.numer().clone())
    } else {
        BigRational::new_raw(y.denom().clone(), y.numer().clone())
    };
    mul(x, &inv)
}
