//! Unit tests of the kernel preparation (crates/kernel/src/prepare.rs).

use super::*;
use polybound_exact::{parse_number, Rational};
use std::cmp::Ordering;

fn q(s: &str) -> Quadratic {
    parse_number(s).unwrap().value
}

#[test]
fn big_intervals_enclose() {
    for s in [
        "0",
        "1",
        "-7",
        "9007199254740993",
        "-123456789012345678901234567890",
        "340282366920938463463374607431768211457",
    ] {
        let x: BigInt = s.parse().unwrap();
        let i = big_interval(&x);
        let lo = num_rational::BigRational::from_float(i.lo).unwrap();
        let hi = num_rational::BigRational::from_float(i.hi).unwrap();
        let xr = Rational::from_integer(x.clone());
        assert!(lo <= xr && xr <= hi, "{s}: {i:?}");
        if x.bits() <= 53 {
            assert_eq!(i.lo, i.hi);
        }
    }
    let r = field_interval(&q("sqrt(3)/2"));
    assert!(r.lo < 0.8660254037844386 + 1e-15 && r.hi > 0.8660254037844386 - 1e-15);
}

/// Fractions past f64's range: every enclosure holds the value (checked exactly where
/// its ends are finite), keeps the sign where the value is within range, and is never
/// an interval of infinities or NaN.
#[test]
fn ratio_intervals_past_the_range_of_f64_enclose() {
    let ten = BigInt::from(10);
    let cases: Vec<(BigInt, BigInt)> = vec![
        (ten.pow(400) + 7u32, ten.pow(399) * 3u32), // ≈ 3.33, 1 330-bit parts
        (-(ten.pow(320) * 5u32 + 1u32), ten.pow(321)), // ≈ −0.5
        (ten.pow(400), BigInt::from(1)),            // above f64::MAX
        (BigInt::from(-1), ten.pow(400)),           // below the least subnormal
        (ten.pow(350), ten.pow(30) + 1u32),         // ≈ 1e320: past f64::MAX
        (ten.pow(2000) + 1u32, ten.pow(2000)),      // shift far past 2^1023
    ];
    for (p, q) in cases {
        let i = ratio_interval(&p, &q);
        assert!(
            !i.lo.is_nan() && !i.hi.is_nan() && i.lo <= i.hi,
            "{p}/{q}: {i:?}"
        );
        let x = Rational::new(p.clone(), q.clone());
        if i.lo.is_finite() {
            assert!(Rational::from_float(i.lo).unwrap() <= x, "{p}/{q}: {i:?}");
        }
        if i.hi.is_finite() {
            assert!(x <= Rational::from_float(i.hi).unwrap(), "{p}/{q}: {i:?}");
        }
        let f = x.numer().bits() as i64 - x.denom().bits() as i64;
        if f.abs() < 1000 {
            let want = if p.is_negative() {
                Ordering::Less
            } else {
                Ordering::Greater
            };
            assert_eq!(i.sign(), Some(want), "{p}/{q}: {i:?}");
        }
    }
    let huge = big_interval(&ten.pow(400));
    assert!(huge.lo == f64::MAX && huge.hi == f64::INFINITY, "{huge:?}");
}

/// a + b√3 with a a cut of −b√3: 10^k·√3 − ⌊10^k·√3⌋ is the fractional part of
/// 10^k·√3, from √3 = 1.732050807568877 2935274463415058 7236694280525381 0380628…:
/// 0.29352744634150587 (k = 15), 0.74463415058723669 (k = 20), 0.87236694280525381
/// (k = 30) — far below the f64 error of either term. The enclosure must agree with
/// the value (to 1e−16), be narrow, and keep the sign.
#[test]
fn cancelling_surds_keep_their_sign() {
    for (k, cut, frac) in [
        (15u32, "1732050807568877", 0.29352744634150587),
        (20, "173205080756887729352", 0.744_634_150_587_236_7),
        (
            30,
            "1732050807568877293527446341505",
            0.872_366_942_805_253_8,
        ),
    ] {
        let b = BigInt::from(10).pow(k);
        let a: BigInt = cut.parse::<BigInt>().unwrap();
        for sign in [1i32, -1] {
            let x = Surd {
                a: -&a * sign,
                b: &b * sign,
            };
            let v = frac * sign as f64;
            let want = if sign > 0 {
                Ordering::Greater
            } else {
                Ordering::Less
            };
            let q = Quadratic::new(
                Rational::from_integer(-&a * sign),
                Rational::from_integer(&b * sign),
                3,
            );
            for i in [surd_interval(&x, Some(3)), field_interval(&q)] {
                assert!(i.lo <= v + 1e-16 && v - 1e-16 <= i.hi, "k = {k}: {i:?}");
                assert!(i.hi - i.lo < 1e-12, "k = {k}: {i:?}");
                assert_eq!(i.sign(), Some(want), "k = {k}: {i:?}");
            }
        }
    }
}

#[test]
fn rows_rank_and_scales() {
    // Three frictionless legs: columns (0,0,1, y, −x, 0) at (x, y): rank 3, rows 2, 3, 4.
    let z = Rational::from_i64(0);
    let one = Rational::from_i64(1);
    let col = |x: i64, y: i64| -> [Rational; 6] {
        [
            z.clone(),
            z.clone(),
            one.clone(),
            Rational::from_i64(y),
            Rational::from_i64(-x),
            z.clone(),
        ]
    };
    let cols = vec![col(0, 0), col(1, 0), col(0, 1)];
    let down = [
        z.clone(),
        z.clone(),
        Rational::new((-3).into(), 2.into()),
        z.clone(),
        z.clone(),
        z.clone(),
    ];
    let p = Prepared::<6>::new(&cols, &[true; 3], std::slice::from_ref(&down)).unwrap();
    assert_eq!(p.rank, 3);
    assert_eq!(p.rows, vec![2, 3, 4]);
    assert_eq!(p.w_scale, BigInt::from(2));
    assert_eq!(p.mw_int[0][0].a, BigInt::from(3));
    assert_eq!(p.delta, 0.0);
    let side = [
        one.clone(),
        z.clone(),
        z.clone(),
        z.clone(),
        z.clone(),
        z.clone(),
    ];
    assert_eq!(
        Prepared::<6>::new(&cols, &[true; 3], &[down, side]).unwrap_err(),
        NotPrepared::Unbalanced(1)
    );
}
