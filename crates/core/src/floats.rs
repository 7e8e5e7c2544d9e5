//! The float mirror's input: exact values rounded to the nearest f64, at the edge of the
//! float engine only (the exact engine never sees these).

use polybound_exact::{approx_decimal, BigInt, OrderedField, Quadratic};

/// The f64 nearest to `v` (17 significant digits round-trip a double).
pub fn to_f64(v: &Quadratic) -> f64 {
    approx_decimal(v, 17).parse().unwrap_or(f64::NAN)
}

pub fn vec_f64<const N: usize>(v: &[Quadratic; N]) -> [f64; N] {
    std::array::from_fn(|i| to_f64(&v[i]))
}

pub fn is_zero(v: &Quadratic) -> bool {
    v.is_zero()
}

/// A float-engine value as report text: the double's exact value as an integer or `p/q`
/// with q a power of two (0.1 prints as `3602879701896397/36028797018963968`). Reports
/// print every value as a string in the input grammar (docs/format.md, "Numbers"), and the
/// contract tool accepts integers, fractions and square-root terms only; a double *is* that
/// rational, so the text is exact about the double and reads back to it bit for bit. −0
/// prints as `0`. Callers pass finite values only (the float engine rejects NaN and
/// infinities before any report exists); a non-finite value prints as `NaN`/`inf`, which no
/// reader accepts.
pub fn float_text(x: f64) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let bits = x.to_bits();
    let negative = bits >> 63 == 1;
    let biased = ((bits >> 52) & 0x7ff) as i64;
    let fraction = bits & ((1u64 << 52) - 1);
    // x = ±m · 2^e, m < 2⁵³ (subnormals have no implicit bit)
    let (mut m, mut e) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1u64 << 52), biased - 1075)
    };
    while m % 2 == 0 && e < 0 {
        m /= 2;
        e += 1;
    }
    let sign = if negative { "-" } else { "" };
    // m < 2⁵³: m · 2^e below 2¹²⁸ when e < 75, and 2^−e when −e < 128, need no big integer.
    if (0..75).contains(&e) {
        return format!("{sign}{}", u128::from(m) << e);
    }
    if (-127..0).contains(&e) {
        return format!("{sign}{m}/{}", 1u128 << -e);
    }
    let m = BigInt::from(m);
    if e >= 0 {
        format!("{sign}{}", m << (e as usize))
    } else {
        format!("{sign}{m}/{}", BigInt::from(1) << ((-e) as usize))
    }
}

/// Rewrites, in a float-engine report, every JSON number that is not an integer as
/// [`float_text`]: the report types are generic over the value, the float engine fills them
/// with `f64`, and every `f64` in a report is a value (counts and indices are integers and
/// stay numbers). serde_json prints an `f64` with a point or an exponent, so it is never
/// mistaken for an integer here.
pub fn float_values_as_text(v: &mut serde_json::Value) {
    match v {
        serde_json::Value::Number(n) if !(n.is_i64() || n.is_u64()) => {
            if let Some(x) = n.as_f64() {
                *v = serde_json::Value::String(float_text(x));
            }
        }
        serde_json::Value::Array(items) => items.iter_mut().for_each(float_values_as_text),
        serde_json::Value::Object(m) => m.values_mut().for_each(float_values_as_text),
        _ => {}
    }
}

/// A float-engine report as JSON text: serde_json's pretty printer after
/// [`float_values_as_text`] (no trailing newline).
pub fn float_json<T: serde::Serialize>(report: &T) -> String {
    let mut v = serde_json::to_value(report).expect("reports serialize");
    float_values_as_text(&mut v);
    serde_json::to_string_pretty(&v).expect("reports serialize")
}

#[cfg(test)]
mod float_text_tests {
    use super::*;
    use polybound_exact::{parse_number, Quadratic};

    #[test]
    fn float_text_is_the_doubles_exact_value() {
        // 0.1 = 0x3FB999999999999A = 7205759403792794 · 2⁻⁵⁶ = 3602879701896397 / 2⁵⁵
        assert_eq!(float_text(0.1), "3602879701896397/36028797018963968");
        assert_eq!(float_text(-1450.0), "-1450");
        assert_eq!(float_text(-0.5), "-1/2");
        assert_eq!(float_text(-0.0), "0");
        assert_eq!(float_text(2f64.powi(60)), "1152921504606846976");
        // the least subnormal is 2⁻¹⁰⁷⁴
        assert!(float_text(5e-324).starts_with("1/2024022533073106183524953467"));
        // the edges of the word paths: 2^74·m and 2^75·m, 2^−127 and 2^−128
        // x = m · 2^e read from the bits of a normal double.
        let big = |x: f64| {
            let bits = x.to_bits();
            let m = (bits & ((1u64 << 52) - 1)) | (1u64 << 52);
            (BigInt::from(m), ((bits >> 52) & 0x7ff) as i64 - 1075)
        };
        for x in [
            (2f64.powi(53) - 1.0) * 2f64.powi(74),
            (2f64.powi(53) - 1.0) * 2f64.powi(75),
            3.0 * 2f64.powi(75),
        ] {
            let (m, e) = big(x);
            assert_eq!(float_text(x), (m << (e as usize)).to_string(), "{x:e}");
            assert_eq!(float_text(-x), format!("-{}", float_text(x)));
        }
        assert_eq!(
            float_text(2f64.powi(-127)),
            format!("1/{}", BigInt::from(1) << 127usize)
        );
        assert_eq!(
            float_text(2f64.powi(-128)),
            format!("1/{}", BigInt::from(1) << 128usize)
        );
        assert_eq!(
            float_text(-3.0 * 2f64.powi(-127)),
            format!("-3/{}", BigInt::from(1) << 127usize)
        );
    }

    #[test]
    fn float_text_reads_back_bit_for_bit() {
        let mut x = 1.0e-300f64;
        let samples = std::iter::from_fn(|| {
            x *= -7.3;
            (x.abs() < 1e300).then_some(x)
        });
        for x in samples.chain([0.1, 1.0 / 3.0, f64::MAX, f64::MIN_POSITIVE, 5e-324]) {
            let t = float_text(x);
            let p = polybound_exact::parse_value(&t).unwrap_or_else(|e| panic!("{t}: {e}"));
            let back: Quadratic = p.value;
            assert_eq!(to_f64(&back), x, "{t}");
            if t.len() <= 200 {
                parse_number(&t).unwrap_or_else(|e| panic!("{t}: {e}"));
            }
        }
    }

    #[test]
    fn only_non_integers_become_text() {
        let mut v = serde_json::json!({"contacts": 3, "vertices": [[-1.0, 0.25]], "x": {"y": 1.5}});
        float_values_as_text(&mut v);
        assert_eq!(
            v,
            serde_json::json!({"contacts": 3, "vertices": [["-1", "1/4"]], "x": {"y": "3/2"}})
        );
    }
}
