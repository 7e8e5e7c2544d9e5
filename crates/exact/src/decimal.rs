//! Decimal approximations of exact values for human-readable output, computed with
//! integers only (no floating point touches an exact value).

use crate::OrderedField;
use num_bigint::BigInt;
use num_traits::{Pow, Zero};

/// `v` rounded to `sig` significant digits (half away from zero), like `%g`:
/// `0.353553`, `-12.5`, `1.5e-7`, `2.5e8`. Exact values stay exact elsewhere; this is for eyes.
pub fn approx_decimal<F: OrderedField>(v: &F, sig: usize) -> String {
    let sig = sig.clamp(1, 30);
    if v.is_zero() {
        return "0".to_string();
    }
    let neg = v.is_negative();
    let x = v.abs();
    let ten = BigInt::from(10);
    // Find e with 10^e ≤ x < 10^(e+1) by scanning; values are bounded by input limits.
    let mut e: i64 = 0;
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
}
