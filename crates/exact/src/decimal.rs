//! Decimal approximations of exact values for human-readable output, computed with
//! integers only (no floating point touches an exact value).

use crate::OrderedField;
use num_bigint::BigInt;
use num_traits::{Pow, Zero};

/// `v` rounded to `sig` significant digits (half away from zero), like `%g`:
/// `0.353553`, `-12.5`, `1.5e-7`, `2.5e8`. Exact values stay exact elsewhere; this is for eyes.
pub fn approx_decimal<F: OrderedField>(v: &F, sig: usize) -> String {
    approx_from(v, sig, true)
}

/// The scan starts from the estimate (`estimate`) or from 0 (the reference the tests
/// compare with).
fn approx_from<F: OrderedField>(v: &F, sig: usize, estimate: bool) -> String {
    let sig = sig.clamp(1, 30);
    if v.is_zero() {
        return "0".to_string();
    }
    let neg = v.is_negative();
    let x = v.abs();
    let ten = BigInt::from(10);
    // Find e with 10^e ≤ x < 10^(e+1) by scanning, exactly, from an estimate (the scan
    // decides; the estimate only shortens it); values are bounded by input limits.
    let mut e: i64 = if estimate {
        decimal_exponent_estimate(&x.to_quadratic())
    } else {
        0
    };
    let pow = |k: i64| -> BigInt { Pow::pow(&ten, k.unsigned_abs()) };
    // ⌊x·10^(-e)⌋ ≥ 1 and < 10
    loop {
        let f = scaled_floor(&x, -e, &pow);
        if f.is_zero() {
            e -= 1;
            if e < -2000 {
                return "0".into();
            }
        } else if f >= ten {
            e += 1;
            if e > 2000 {
                break;
            }
        } else {
            break;
        }
    }
    // n = round(x · 10^(sig−1−e))
    let shift = sig as i64 - 1 - e;
    let twice = scaled_floor_times(&x, shift, 2, &pow);
    let mut n: BigInt = (twice + 1) / 2;
    if n >= pow(sig as i64) {
        n /= 10;
        e += 1;
    }
    let digits = n.to_string();
    let body = if (-5..sig as i64).contains(&e) {
        if e >= 0 {
            let (ip, fp) = digits.split_at((e + 1) as usize);
            join(ip, fp)
        } else {
            let zeros = "0".repeat((-e - 1) as usize);
            join("0", &format!("{zeros}{digits}"))
        }
    } else {
        let (ip, fp) = digits.split_at(1);
        format!("{}e{}", join(ip, fp), e)
    };
    if neg {
        format!("-{body}")
    } else {
        body
    }
}

/// About log10 |x| (within a few units unless the two parts of a + b√d nearly cancel), from
/// bit lengths: log2 |p/q| is bits(p) − bits(q) within 1. Clamped to the scan's range, so
/// that the scan's stops are reached as they would be from 0.
fn decimal_exponent_estimate(x: &crate::Quadratic) -> i64 {
    let log2 = |r: &num_rational::BigRational| -> Option<i64> {
        (!Zero::is_zero(r)).then(|| r.numer().bits() as i64 - r.denom().bits() as i64)
    };
    let a = log2(x.rational_part());
    let b = log2(x.sqrt_coefficient()).map(|l| {
        l + x
            .radicand()
            .map_or(0, |d| (64 - d.leading_zeros() as i64) / 2)
    });
    match a.max(b) {
        Some(l) => (l * 30103 / 100000).clamp(-2000, 2000),
        None => 0,
    }
}

fn join(ip: &str, fp: &str) -> String {
    let fp = fp.trim_end_matches('0');
    if fp.is_empty() {
        ip.to_string()
    } else {
        format!("{ip}.{fp}")
    }
}

fn scaled_floor<F: OrderedField>(x: &F, k: i64, pow: &dyn Fn(i64) -> BigInt) -> BigInt {
    scaled_floor_times(x, k, 1, pow)
}

/// ⌊x · m · 10^k⌋ for k of either sign.
fn scaled_floor_times<F: OrderedField>(
    x: &F,
    k: i64,
    m: i64,
    pow: &dyn Fn(i64) -> BigInt,
) -> BigInt {
    if k >= 0 {
        x.floor_scaled(&(pow(k) * m))
    } else {
        let d = F::from_rational(&num_rational::BigRational::from_integer(pow(-k)));
        (x.clone() / d).floor_scaled(&BigInt::from(m))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse_number;

    fn a(t: &str) -> String {
        approx_decimal(&parse_number(t).unwrap().value, 6)
    }

    #[test]
    fn decimals_by_hand() {
        assert_eq!(a("1/3"), "0.333333");
        assert_eq!(a("-2/3"), "-0.666667");
        assert_eq!(a("sqrt(2)"), "1.41421");
        assert_eq!(a("-sqrt(2)/4"), "-0.353553");
        assert_eq!(a("12.5"), "12.5");
        assert_eq!(a("1e-7*3/2"), "1.5e-7");
        assert_eq!(a("250000000"), "2.5e8");
        assert_eq!(a("999999.7"), "1e6");
        assert_eq!(a("0"), "0");
        assert_eq!(a("1-sqrt(2)"), "-0.414214");
    }

    /// The scan from the estimate ends where the scan from 0 ends: huge, tiny, powers of
    /// ten and their neighbours (where the estimate is off by one), nearly cancelling
    /// a + b√d (where it is far off), and the stops beyond 10^±2000.
    #[test]
    fn estimate_changes_no_output() {
        use crate::Quadratic;
        use num_rational::BigRational;
        let ten = BigInt::from(10);
        let pow = |k: u32| BigRational::from_integer(Pow::pow(&ten, k));
        let int = |v: i64| BigRational::from_integer(v.into());
        let mut values: Vec<Quadratic> = Vec::new();
        for k in [0u32, 1, 7, 30, 49, 120, 300] {
            let p = pow(k);
            for r in [
                p.clone(),
                p.recip(),
                &p - int(1),
                (&p + int(1)).recip(),
                &p * int(7) / int(3),
                -&p / int(9),
                p.recip() * int(3),
            ] {
                if !Zero::is_zero(&r) {
                    values.push(Quadratic::from_rational(r));
                }
            }
            values.push(Quadratic::new(int(0), p.clone(), 3));
            values.push(Quadratic::new(p.clone(), -p.clone(), 2));
        }
        // 1351/780 − √3 ≈ 2.5e-7 and 18817 − 10864√3 ≈ 2.7e-5: parts of size 1e0 and 1e4.
        values.push(Quadratic::new(int(1351) / int(780), int(-1), 3));
        values.push(Quadratic::new(int(18817), int(-10864), 3));
        // Beyond the scan's stops (the reference scans 2 000 steps: once each).
        values.push(Quadratic::from_rational(pow(2001)));
        values.push(Quadratic::from_rational(pow(2001).recip()));
        for v in &values {
            for sig in [1, 6, 12] {
                assert_eq!(approx_from(v, sig, true), approx_from(v, sig, false), "{v}");
            }
        }
    }
}
