//! Exact integers of a width chosen from proven bounds (docs/kernel.md, "When the filter cannot decide"):
//! `i128`, the fixed-width two's-complement [`Wide`] (256 to 2048 bits, no allocation) and
//! `BigInt` beyond; and the ring Z[√d] over any of them ([`Surd`]).
//!
//! The caller sizes the type so that no result overflows (a Hadamard bound on every value
//! it computes, [`crate::prepare`]); arithmetic is then exact. [`Wide`] wraps modulo
//! 2^(64L) — within the bound that is the exact result — and checks nothing, like `i128` in
//! a release build.
//!
//! Why not a crate's type: `bnum` 0.14 (stores bytes, chunks them per operation) measured
//! 14 ns per 256-bit and 59 ns per 512-bit multiply-add on this machine; [`Wide`]'s
//! schoolbook on u64 limbs is a few times faster (a one-off criterion measurement, not
//! kept as a bench), and 120 lines tested against `BigInt` below.

use num_bigint::{BigInt, Sign};
use std::cmp::Ordering;
use std::fmt::Debug;

/// An exact integer type of the kernel (values sized by the caller to fit).
pub trait Int: Clone + Debug + Send + Sync + 'static {
    /// Largest number of magnitude bits this type holds exactly.
    const BITS: u64;
    fn zero() -> Self;
    fn from_big(b: &BigInt) -> Self;
    fn to_big(&self) -> BigInt;
    fn add(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn mul(&self, o: &Self) -> Self;
    fn neg(&self) -> Self;
    fn sign(&self) -> Ordering;
    fn is_zero(&self) -> bool {
        self.sign() == Ordering::Equal
    }
}

impl Int for i128 {
    const BITS: u64 = 126;
    fn zero() -> Self {
        0
    }
    fn from_big(b: &BigInt) -> Self {
        i128::try_from(b).expect("sized by the caller")
    }
    fn to_big(&self) -> BigInt {
        BigInt::from(*self)
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    #[inline]
    fn neg(&self) -> Self {
        -self
    }
    #[inline]
    fn sign(&self) -> Ordering {
        self.cmp(&0)
    }
}

impl Int for BigInt {
    const BITS: u64 = u64::MAX;
    fn zero() -> Self {
        BigInt::from(0)
    }
    fn from_big(b: &BigInt) -> Self {
        b.clone()
    }
    fn to_big(&self) -> BigInt {
        self.clone()
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn neg(&self) -> Self {
        -self
    }
    fn sign(&self) -> Ordering {
        match self.sign() {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        }
    }
}

/// A signed integer of 64·L bits in two's complement, little-endian u64 limbs. Copy, no
/// allocation; arithmetic wraps modulo 2^(64L) (exact while results fit).
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub struct Wide<const L: usize>(pub [u64; L]);

impl<const L: usize> Wide<L> {
    #[inline]
    fn negative(&self) -> bool {
        (self.0[L - 1] as i64) < 0
    }

    /// |x| (as unsigned limbs; −2^(64L−1) maps to itself, which is its magnitude read
    /// unsigned) and whether x < 0.
    #[inline]
    fn magnitude(&self) -> (Self, bool) {
        if self.negative() {
            (Int::neg(self), true)
        } else {
            (*self, false)
        }
    }
}

/// The number of limbs up to the highest nonzero one.
#[inline]
fn used_limbs(x: &[u64]) -> usize {
    x.iter().rposition(|&l| l != 0).map_or(0, |i| i + 1)
}

impl<const L: usize> Int for Wide<L> {
    const BITS: u64 = 64 * L as u64 - 2;
    fn zero() -> Self {
        Wide([0; L])
    }
    fn from_big(b: &BigInt) -> Self {
        let mut out = [0u64; L];
        let (sign, digits) = b.to_u64_digits();
        assert!(digits.len() <= L, "sized by the caller");
        out[..digits.len()].copy_from_slice(&digits);
        let w = Wide(out);
        if sign == Sign::Minus {
            w.neg()
        } else {
            w
        }
    }
    fn to_big(&self) -> BigInt {
        let neg = self.negative();
        let m = if neg { Int::neg(self) } else { *self };
        let b = BigInt::from_slice(
            Sign::Plus,
            &m.0.iter()
                .flat_map(|&x| [x as u32, (x >> 32) as u32])
                .collect::<Vec<u32>>(),
        );
        if neg {
            -b
        } else {
            b
        }
    }
    #[inline]
    fn add(&self, o: &Self) -> Self {
        let mut out = [0u64; L];
        let mut carry = false;
        for i in 0..L {
            let (s, c1) = self.0[i].overflowing_add(o.0[i]);
            let (s, c2) = s.overflowing_add(carry as u64);
            out[i] = s;
            carry = c1 | c2;
        }
        Wide(out)
    }
    #[inline]
    fn sub(&self, o: &Self) -> Self {
        let mut out = [0u64; L];
        let mut borrow = false;
        for i in 0..L {
            let (s, b1) = self.0[i].overflowing_sub(o.0[i]);
            let (s, b2) = s.overflowing_sub(borrow as u64);
            out[i] = s;
            borrow = b1 | b2;
        }
        Wide(out)
    }
    #[inline]
    fn mul(&self, o: &Self) -> Self {
        // Schoolbook on the magnitudes' nonzero limbs, keeping the low L limbs, then the
        // sign: the product modulo 2^(64L), which is the signed product when it fits. Values
        // are mostly far below the width sized for the largest one (the early levels of a
        // determinant hold products of few entries), so trimming to the used limbs makes a
        // multiply O(used²) instead of O(L²).
        let (a, na) = self.magnitude();
        let (b, nb) = o.magnitude();
        let la = used_limbs(&a.0);
        let lb = used_limbs(&b.0);
        let mut out = [0u64; L];
        for i in 0..la {
            let ai = a.0[i] as u128;
            if ai == 0 {
                continue;
            }
            let mut carry: u128 = 0;
            let end = lb.min(L - i);
            for j in 0..end {
                let t = ai * (b.0[j] as u128) + out[i + j] as u128 + carry;
                out[i + j] = t as u64;
                carry = t >> 64;
            }
            if i + end < L {
                // Row i has not reached limb i + lb before: it is still 0.
                out[i + end] = carry as u64;
            }
        }
        let w = Wide(out);
        if na != nb {
            Int::neg(&w)
        } else {
            w
        }
    }
    #[inline]
    fn neg(&self) -> Self {
        let mut out = [0u64; L];
        let mut carry = true;
        for i in 0..L {
            let (s, c) = (!self.0[i]).overflowing_add(carry as u64);
            out[i] = s;
            carry = c;
        }
        Wide(out)
    }
    #[inline]
    fn sign(&self) -> Ordering {
        if self.negative() {
            Ordering::Less
        } else if self.0.iter().all(|&x| x == 0) {
            Ordering::Equal
        } else {
            Ordering::Greater
        }
    }
}

/// An element a + b√d of Z[√d] over the integer type I (d > 1 square-free, the grasp's
/// radicand; `b` is zero for rational grasps, where d is unused).
#[derive(Clone, Debug)]
pub struct Surd<I> {
    pub a: I,
    pub b: I,
}

/// Ring operations on [`Surd`] with the radicand d in I.
#[derive(Clone, Debug)]
pub struct SurdRing<I> {
    pub d: I,
}

impl<I: Int> SurdRing<I> {
    pub fn zero(&self) -> Surd<I> {
        Surd {
            a: I::zero(),
            b: I::zero(),
        }
    }
    #[inline]
    pub fn add(&self, x: &Surd<I>, y: &Surd<I>) -> Surd<I> {
        Surd {
            a: x.a.add(&y.a),
            b: x.b.add(&y.b),
        }
    }
    #[inline]
    pub fn sub(&self, x: &Surd<I>, y: &Surd<I>) -> Surd<I> {
        Surd {
            a: x.a.sub(&y.a),
            b: x.b.sub(&y.b),
        }
    }
    #[inline]
    pub fn neg(&self, x: &Surd<I>) -> Surd<I> {
        Surd {
            a: x.a.neg(),
            b: x.b.neg(),
        }
    }
    /// (a + b√d)(c + e√d) = (ac + d·be) + (ae + bc)√d.
    #[inline]
    pub fn mul(&self, x: &Surd<I>, y: &Surd<I>) -> Surd<I> {
        if y.b.is_zero() && x.b.is_zero() {
            return Surd {
                a: x.a.mul(&y.a),
                b: I::zero(),
            };
        }
        Surd {
            a: x.a.mul(&y.a).add(&self.d.mul(&x.b.mul(&y.b))),
            b: x.a.mul(&y.b).add(&x.b.mul(&y.a)),
        }
    }
    /// The sign of a + b√d: that of a or b when they agree (or one is 0), else that of
    /// a² − d·b² times the sign of a (|a| > |b|√d ⇔ a² > d b²). Needs 2·bits + bits(d) in I.
    pub fn sign(&self, x: &Surd<I>) -> Ordering {
        let (sa, sb) = (x.a.sign(), x.b.sign());
        if sb == Ordering::Equal || sa == sb {
            return sa;
        }
        if sa == Ordering::Equal {
            return sb;
        }
        let q = x.a.mul(&x.a).sub(&self.d.mul(&x.b.mul(&x.b)));
        match q.sign() {
            Ordering::Equal => Ordering::Equal, // impossible for square-free d > 1, a ≠ 0
            Ordering::Greater => sa,
            Ordering::Less => sb,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn samples() -> Vec<BigInt> {
        let mut z: u64 = 0x2545_f491_4f6c_dd1d;
        let mut out: Vec<BigInt> = vec![0.into(), 1.into(), (-1).into(), i64::MAX.into()];
        for bits in [1u32, 7, 31, 63, 64, 65, 100, 127, 128, 200, 250] {
            for _ in 0..6 {
                let mut v = BigInt::from(0);
                for _ in 0..bits.div_ceil(64) {
                    z ^= z << 13;
                    z ^= z >> 7;
                    z ^= z << 17;
                    v = (v << 64) + BigInt::from(z);
                }
                let v = v >> (64 * bits.div_ceil(64) - bits);
                out.push(if z & 1 == 0 { v.clone() } else { -v });
            }
        }
        out
    }

    fn check<I: Int>(limit_bits: u64) {
        let s: Vec<BigInt> = samples()
            .into_iter()
            .filter(|x| x.bits() <= limit_bits / 2)
            .collect();
        for a in &s {
            assert_eq!(I::from_big(a).to_big(), *a);
            for b in &s {
                let (x, y) = (I::from_big(a), I::from_big(b));
                assert_eq!(x.add(&y).to_big(), a + b);
                assert_eq!(x.sub(&y).to_big(), a - b);
                assert_eq!(x.mul(&y).to_big(), a * b);
                assert_eq!(x.neg().to_big(), -a);
                assert_eq!(x.mul(&y).sign(), Int::sign(&(a * b)));
            }
        }
    }

    /// Every operation of every width equals BigInt's on operands of up to half its bits
    /// (so products fit), including zeros, ±1 and values at limb boundaries.
    #[test]
    fn widths_agree_with_bigint() {
        check::<i128>(126);
        check::<Wide<4>>(254);
        check::<Wide<6>>(382);
        check::<Wide<8>>(510);
        check::<Wide<10>>(638);
        check::<Wide<16>>(1022);
        check::<BigInt>(1000);
    }

    #[test]
    fn surd_signs_by_squaring() {
        let r = SurdRing { d: 3i128 };
        let s = |a: i128, b: i128| r.sign(&Surd { a, b });
        // 2 − √3 > 0, 1 − √3 < 0, −7 + 4√3 = −(7 − √48) < 0, 7 − 4√3 > 0.
        assert_eq!(s(2, -1), Ordering::Greater);
        assert_eq!(s(1, -1), Ordering::Less);
        assert_eq!(s(-7, 4), Ordering::Less);
        assert_eq!(s(7, -4), Ordering::Greater);
        assert_eq!(s(0, 0), Ordering::Equal);
        assert_eq!(s(0, -2), Ordering::Less);
        // (1 + √3)(1 − √3) = −2.
        let p = r.mul(&Surd { a: 1, b: 1 }, &Surd { a: 1, b: -1 });
        assert_eq!((p.a, p.b), (-2, 0));
    }
}
