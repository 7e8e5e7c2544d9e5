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
//! small denominator). `num_integer`'s gcd of big integers is Stein's binary algorithm:
//! a shift and a subtraction of the whole numbers per bit. [`gcd`] takes Lehmer's steps
//! instead (Knuth, §4.5.2, Algorithm L): Euclid's quotients from the leading 63 bits,
//! applied to the full numbers once per run of certain quotients; a full division
//! (Euclid, O(n·m)) when the leading bits decide none (lengths far apart); machine words
//! when the numbers fit.
//!
//! Nothing is allocated for a gcd with an operand of one word (the remainder of the other
//! is read from its digits in place) or of two operands of at most two words (Stein's
//! algorithm in `u128`), and a gcd of one word divides digit by digit; a gcd of 1 leaves
//! its operands borrowed, not copied. These are the common cases of exact tableaux and
//! solutions: with Lehmer's steps, the planar preload synthesis takes 39 % fewer
//! instructions on the integer ring at 50 contacts and 64 % fewer on the 4-decimal ring
//! at 20 (docs/performance.md, "Cheaper exact arithmetic").

use num_bigint::{BigInt, BigUint};
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// gcd(|a|, |b|) (0 when both are 0), as `num_integer` gives it.
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    match factor(a, b) {
        Factor::Word(w) => BigInt::from(w),
        Factor::Long(g) => g,
    }
}

/// A gcd as the operations use it: a word (most of them, often 1) or a long integer.
enum Factor {
    Word(u64),
    Long(BigInt),
}

impl Factor {
    fn of_u128(g: u128) -> Factor {
        match u64::try_from(g) {
            Ok(w) => Factor::Word(w),
            Err(_) => Factor::Long(BigInt::from(g)),
        }
    }

    fn is_one(&self) -> bool {
        matches!(self, Factor::Word(1))
    }

    /// v / self (an exact division; self ≠ 0), or `None` when self is 1 (v stays as it
    /// is). A word divides digit by digit.
    fn cut(&self, v: &BigInt) -> Option<BigInt> {
        debug_assert!(
            !matches!(self, Factor::Word(0)),
            "a gcd of zeros divides nothing"
        );
        match self {
            Factor::Word(1) => None,
            Factor::Word(w) => Some(v / *w),
            Factor::Long(g) => Some(v / g),
        }
    }
}

/// gcd(|a|, |b|) as a [`Factor`].
fn factor(a: &BigInt, b: &BigInt) -> Factor {
    let (ma, mb) = (a.magnitude(), b.magnitude());
    // An operand of one word (the common case: a short denominator): one remainder of the
    // other by it, read from the digits in place, then words. No copy of either operand.
    for (long, short) in [(ma, mb), (mb, ma)] {
        if let Some(s) = u64_of(short) {
            return if s == 0 {
                match u64_of(long) {
                    Some(w) => Factor::Word(w),
                    None => Factor::Long(BigInt::from(long.clone())),
                }
            } else {
                Factor::Word(gcd_u64(s, rem_u64(long, s)))
            };
        }
    }
    if let (Some(p), Some(q)) = (u128_of(ma), u128_of(mb)) {
        return Factor::of_u128(gcd_u128(p, q));
    }
    let (mut x, mut y): (BigUint, BigUint) = (ma.clone(), mb.clone());
    if x < y {
        std::mem::swap(&mut x, &mut y);
    }
    loop {
        if let (Some(p), Some(q)) = (u128_of(&x), u128_of(&y)) {
            return Factor::of_u128(gcd_u128(p, q));
        }
        if let Some(small) = u64_of(&y) {
            return if small == 0 {
                Factor::Long(BigInt::from(x))
            } else {
                Factor::Word(gcd_u64(small, rem_u64(&x, small)))
            };
        }
        lehmer_step(&mut x, &mut y);
    }
}

/// One step of Lehmer's gcd (Knuth, TAOCP vol. 2, §4.5.2, Algorithm L) on x ≥ y > 2^64:
/// Euclid's quotients taken from the leading 63 bits of x (and the same bits of y) while
/// they are certain (both bounds give the same quotient), applied to the full numbers as
/// one 2×2 matrix; one full division step when no quotient is certain. The matrix is a
/// product of [[0, 1], [1, −q]], so it has determinant ±1 and keeps gcd(x, y) whatever
/// the quotients; Knuth's condition makes them Euclid's, so both results are ≥ 0 and
/// smaller. Cofactors stay below 2^63 in magnitude; every product fits an i128.
fn lehmer_step(x: &mut BigUint, y: &mut BigUint) {
    let shift = x.bits().saturating_sub(63);
    let (mut u, mut v) = (top(x, shift) as i128, top(y, shift) as i128);
    let (mut a, mut b, mut c, mut d) = (1i128, 0i128, 0i128, 1i128);
    while v + c > 0 && v + d > 0 {
        let q = (u + a) / (v + c);
        if q != (u + b) / (v + d) {
            break;
        }
        (a, c) = (c, a - q * c);
        (b, d) = (d, b - q * d);
        (u, v) = (v, u - q * v);
    }
    if b == 0 {
        let r = &*x % &*y;
        *x = std::mem::replace(y, r);
        return;
    }
    let (xi, yi) = (
        BigInt::from(std::mem::take(x)),
        BigInt::from(std::mem::take(y)),
    );
    let nx = &xi * BigInt::from(a) + &yi * BigInt::from(b);
    let ny = xi * BigInt::from(c) + yi * BigInt::from(d);
    *x = nx.into_parts().1;
    *y = ny.into_parts().1;
    if *x < *y {
        std::mem::swap(x, y);
    }
}

/// ⌊v / 2^shift⌋ for v < 2^(shift + 64), read from the digits.
fn top(v: &BigUint, shift: u64) -> u64 {
    let (word, bit) = ((shift / 64) as usize, (shift % 64) as u32);
    let mut d = v.iter_u64_digits().skip(word);
    let lo = d.next().unwrap_or(0);
    let hi = d.next().unwrap_or(0);
    if bit == 0 {
        lo
    } else {
        (lo >> bit) | (hi << (64 - bit))
    }
}

/// gcd(|t|, g) for a gcd g ≠ 0 of earlier operands (of denominators, in [`add`]).
fn factor_with(t: &BigInt, g: &Factor) -> Factor {
    match g {
        Factor::Word(w) => Factor::Word(gcd_u64(*w, rem_u64(t.magnitude(), *w))),
        Factor::Long(g) => factor(t, g),
    }
}

/// x as one word, if it fits (without allocating).
fn u64_of(x: &BigUint) -> Option<u64> {
    u128_of(x).and_then(|v| u64::try_from(v).ok())
}

/// x as two words, if it fits (without allocating).
fn u128_of(x: &BigUint) -> Option<u128> {
    let mut d = x.iter_u64_digits();
    match (d.next(), d.next(), d.next()) {
        (None, _, _) => Some(0),
        (Some(w), None, _) => Some(w as u128),
        (Some(lo), Some(hi), None) => Some(((hi as u128) << 64) | lo as u128),
        _ => None,
    }
}

/// Stein's binary gcd in two words.
fn gcd_u128(mut a: u128, mut b: u128) -> u128 {
    if a == 0 || b == 0 {
        return a | b;
    }
    let shift = (a | b).trailing_zeros();
    a >>= a.trailing_zeros();
    loop {
        b >>= b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b -= a;
        if b == 0 {
            return a << shift;
        }
    }
}

/// x mod s (s ≠ 0), digit by digit from the most significant (without allocating).
fn rem_u64(x: &BigUint, s: u64) -> u64 {
    x.iter_u64_digits().rev().fold(0u64, |r, w| {
        ((((r as u128) << 64) | w as u128) % s as u128) as u64
    })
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
    let g1 = factor(x.numer(), y.denom());
    let g2 = factor(y.numer(), x.denom());
    // Borrow the operands a gcd of 1 leaves as they are (the common case).
    let (n1, d2) = (g1.cut(x.numer()), g1.cut(y.denom()));
    let (n2, d1) = (g2.cut(y.numer()), g2.cut(x.denom()));
    let n1 = n1.as_ref().unwrap_or(x.numer());
    let d2 = d2.as_ref().unwrap_or(y.denom());
    let n2 = n2.as_ref().unwrap_or(y.numer());
    let d1 = d1.as_ref().unwrap_or(x.denom());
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
    let g = factor(b, d);
    if g.is_one() {
        // gcd(ad + cb, bd) = 1 when gcd(a, b) = gcd(c, d) = gcd(b, d) = 1.
        return BigRational::new_raw(a * d + c * b, b * d);
    }
    let bg = g.cut(b).expect("g is not 1");
    let t: BigInt = a * g.cut(d).expect("g is not 1") + c * &bg;
    if t.is_zero() {
        return BigRational::zero();
    }
    let g2 = factor_with(&t, &g);
    let d2 = g2.cut(d);
    let den = bg * d2.as_ref().unwrap_or(d);
    BigRational::new_raw(g2.cut(&t).unwrap_or(t), den)
}

/// n/d (d ≠ 0) in lowest terms with a positive denominator: `BigRational::new(n, d)`,
/// reduced by this module's gcd.
pub fn new(n: BigInt, d: BigInt) -> BigRational {
    assert!(!d.is_zero(), "denominator == 0");
    if n.is_zero() {
        return BigRational::zero();
    }
    let g = factor(&n, &d);
    let (n, d) = match (g.cut(&n), g.cut(&d)) {
        (Some(n), Some(d)) => (n, d),
        _ => (n, d),
    };
    if d.is_negative() {
        BigRational::new_raw(-n, -d)
    } else {
        BigRational::new_raw(n, d)
    }
}

/// x + a·b, reduced (a dot product's step).
pub fn add_mul(x: &BigRational, a: &BigRational, b: &BigRational) -> BigRational {
    add(x, &mul(a, b))
}

/// x − a·b, reduced: the update of a simplex tableau entry.
pub fn sub_mul(x: &BigRational, a: &BigRational, b: &BigRational) -> BigRational {
    let p = mul(a, b);
    if p.is_zero() {
        return x.clone();
    }
    add(x, &-p)
}

/// x / y (y ≠ 0), reduced: x · (1/y) as [`mul`] computes it (the same gcds, of the
/// numerators and of the denominators), without building 1/y.
pub fn div(x: &BigRational, y: &BigRational) -> BigRational {
    assert!(!y.is_zero(), "division by zero");
    if x.is_zero() {
        return BigRational::zero();
    }
    let (a, b) = (x.numer(), x.denom());
    let (c, d) = (y.numer(), y.denom());
    let g1 = factor(a, c);
    let g2 = factor(d, b);
    let (a1, c1) = (g1.cut(a), g1.cut(c));
    let (d1, b1) = (g2.cut(d), g2.cut(b));
    let num = a1.as_ref().unwrap_or(a) * d1.as_ref().unwrap_or(d);
    let den = b1.as_ref().unwrap_or(b) * c1.as_ref().unwrap_or(c);
    if den.is_negative() {
        BigRational::new_raw(-num, -den)
    } else {
        BigRational::new_raw(num, den)
    }
}
