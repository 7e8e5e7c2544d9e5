//! The gcd-saving rational operations give the fractions num_rational gives, and the
//! fused simplex update of Q(√d) the value of the plain operators.

use num_bigint::BigInt;
use num_rational::BigRational;
use polybound_exact::{ratio, OrderedField, Quadratic};
use proptest::prelude::*;

/// Fractions with shared factors in numerators and denominators (so the gcd steps matter),
/// and large ones.
fn frac() -> impl Strategy<Value = BigRational> {
    (
        -200i64..200,
        1i64..200,
        0u32..3,
        prop::sample::select(vec![1i64, 2, 6, 30, 210, 1 << 20]),
    )
        .prop_map(|(n, d, e, f)| {
            let big = BigInt::from(10).pow(e * 20);
            BigRational::new(BigInt::from(n) * &big * f, BigInt::from(d) * f)
        })
}

fn quad() -> impl Strategy<Value = Quadratic> {
    (frac(), frac(), any::<bool>()).prop_map(|(a, b, irr)| {
        if irr {
            Quadratic::new(a, b, 3)
        } else {
            Quadratic::from_rational(a)
        }
    })
}

proptest! {
    #[test]
    fn operations_agree_with_num_rational(x in frac(), y in frac(), z in frac()) {
        prop_assert_eq!(ratio::mul(&x, &y), &x * &y);
        prop_assert_eq!(ratio::add(&x, &y), &x + &y);
        prop_assert_eq!(ratio::sub_mul(&x, &y, &z), &x - &y * &z);
        prop_assert_eq!(ratio::add_mul(&x, &y, &z), &x + &y * &z);
        prop_assert_eq!(x.clone().add_mul(&y, &z), &x + &y * &z);
        // n/d from unreduced parts of either sign, as BigRational::new reduces them.
        let (n, d) = (x.numer() * z.denom(), -(y.denom() * z.numer()));
        if !num_traits::Zero::is_zero(&d) {
            prop_assert_eq!(ratio::new(n.clone(), d.clone()), BigRational::new(n, d));
        }
        if !num_traits::Zero::is_zero(&y) {
            prop_assert_eq!(ratio::div(&x, &y), &x / &y);
            prop_assert_eq!(x.clone().div_by(&y), &x / &y);
        }
        prop_assert_eq!(x.clone().sub_mul(&y, &z), &x - &y * &z);
        // Reduced, with a positive denominator, as num_rational keeps them.
        let r = ratio::sub_mul(&x, &y, &z);
        prop_assert_eq!(r.clone(), BigRational::new(r.numer().clone(), r.denom().clone()));
        prop_assert!(num_traits::Signed::is_positive(r.denom()));
        prop_assert!(num_integer::Integer::gcd(r.numer(), r.denom()) == BigInt::from(1)
            || num_traits::Zero::is_zero(r.numer()));
    }

    #[test]
    fn gcd_agrees_with_num_integer(x in frac(), y in frac(), e in 0u32..4) {
        let a = x.numer() * BigInt::from(7).pow(e * 30);
        let b = y.numer().clone();
        prop_assert_eq!(ratio::gcd(&a, &b), num_integer::Integer::gcd(&a, &b));
        prop_assert_eq!(ratio::gcd(&b, &a), num_integer::Integer::gcd(&a, &b));
        prop_assert_eq!(ratio::gcd(&a, y.denom()), num_integer::Integer::gcd(&a, y.denom()));
    }

    /// Long operands of similar lengths (Lehmer's steps) with a long common factor, and of
    /// different lengths (division steps), against num_integer's gcd.
    #[test]
    fn long_gcds_agree_with_num_integer(
        x in prop::collection::vec(any::<u64>(), 1..8),
        y in prop::collection::vec(any::<u64>(), 1..8),
        f in prop::collection::vec(any::<u64>(), 0..4),
        neg in any::<bool>(),
    ) {
        let big = |d: &[u64]| d.iter().rev().fold(BigInt::from(0), |acc, w| (acc << 64) + BigInt::from(*w));
        let g = big(&f) + BigInt::from(1);
        let (a, b) = (big(&x) * &g, big(&y) * &g);
        let a = if neg { -a } else { a };
        let want = num_integer::Integer::gcd(&a, &b);
        prop_assert_eq!(ratio::gcd(&a, &b), want.clone());
        prop_assert_eq!(ratio::gcd(&b, &a), want);
    }

    #[test]
    fn quadratic_sub_mul_is_the_plain_update(x in quad(), y in quad(), z in quad()) {
        prop_assert_eq!(x.clone().sub_mul(&y, &z), x - y * &z);
    }
}

#[test]
fn cancelling_and_zero_cases() {
    let q = |n: i64, d: i64| BigRational::new(n.into(), d.into());
    // 1/6 − (1/2)(1/3) = 0; 5/6 − (−1/4)(2/3) = 5/6 + 1/6 = 1; 0 − 0·(7/3) = 0;
    // (3/4)/(−9/2) = −6/36 = −1/6.
    assert_eq!(ratio::sub_mul(&q(1, 6), &q(1, 2), &q(1, 3)), q(0, 1));
    assert_eq!(ratio::sub_mul(&q(5, 6), &q(-1, 4), &q(2, 3)), q(1, 1));
    assert_eq!(ratio::sub_mul(&q(0, 1), &q(0, 1), &q(7, 3)), q(0, 1));
    assert_eq!(ratio::div(&q(3, 4), &q(-9, 2)), q(-1, 6));
    let z = BigInt::from(0);
    let big = BigInt::from(3).pow(200) * 12;
    assert_eq!(ratio::gcd(&z, &z), z);
    assert_eq!(ratio::gcd(&big, &z), big);
    assert_eq!(
        ratio::gcd(&-big.clone(), &BigInt::from(-8)),
        BigInt::from(4)
    );
    // The one- and two-word paths at their edges: operands of exactly one word
    // (u64::MAX), of just two (2^64, 2^64 + 1), of exactly two (u128::MAX, 2^127) and of
    // just three (3·u128::MAX), against num_integer's gcd.
    let w = BigInt::from(u64::MAX);
    let two = BigInt::from(1u128 << 64);
    for (a, b) in [
        (w.clone(), two.clone()),
        (&two * BigInt::from(6), &w * BigInt::from(3)),
        (&two + BigInt::from(1), w.clone()),
        (&big * &w, w.clone()),
        (-(&big * BigInt::from(5)), BigInt::from(u64::MAX - 4)),
        (BigInt::from(u128::MAX), BigInt::from(u128::MAX / 5 * 3)),
        (BigInt::from(1u128 << 127), BigInt::from(3u128 << 100)),
        (
            BigInt::from(u128::MAX) * BigInt::from(3),
            BigInt::from(u128::MAX),
        ),
        (
            BigInt::from(u128::MAX) * BigInt::from(6),
            &two * BigInt::from(9),
        ),
    ] {
        let g = num_integer::Integer::gcd(&a, &b);
        assert_eq!(ratio::gcd(&a, &b), g);
        assert_eq!(ratio::gcd(&b, &a), g);
    }
}
