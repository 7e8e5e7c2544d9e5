//! Exact values written for a figure: `−3√2/4`, `1/2+√3/6`, with a true minus sign.
//! (Reports keep the grammar of docs/format.md, "Numbers": `-3/4*sqrt(2)`; this is only for
//! labels.)

use num_traits_shim::{is_neg, is_one, is_zero};
use polybound_exact::{approx_decimal, BigRational, OrderedField};

/// Labels longer than this fall back to a decimal.
pub const MAX_EXACT_LABEL: usize = 22;

pub fn exact<F: OrderedField>(v: &F) -> String {
    let q = v.to_quadratic();
    let a = q.rational_part();
    let b = q.sqrt_coefficient();
    let Some(d) = q.radicand() else {
        return signed_rational(a);
    };
    let root = {
        let mag = abs(b);
        let (num, den) = (mag.numer().clone(), mag.denom().clone());
        let num_s = if num == 1.into() {
            String::new()
        } else {
            num.to_string()
        };
        if is_one(&den) {
            format!("{num_s}√{d}")
        } else {
            format!("{num_s}√{d}/{den}")
        }
    };
    let neg = is_neg(b);
    if is_zero(a) {
        format!("{}{root}", if neg { "−" } else { "" })
    } else {
        format!(
            "{}{}{root}",
            signed_rational(a),
            if neg { "−" } else { "+" }
        )
    }
}

/// The exact label if it is short, else a decimal with `≈`.
pub fn label<F: OrderedField>(v: &F) -> String {
    let e = exact(v);
    if e.chars().count() <= MAX_EXACT_LABEL {
        e
    } else {
        format!("≈{}", decimal(v))
    }
}

/// 4 significant digits, true minus.
pub fn decimal<F: OrderedField>(v: &F) -> String {
    approx_decimal(v, 4).replace('-', "−")
}

fn signed_rational(r: &BigRational) -> String {
    let s = if is_one(r.denom()) {
        r.numer().to_string()
    } else {
        format!("{}/{}", r.numer(), r.denom())
    };
    s.replace('-', "−")
}

fn abs(r: &BigRational) -> BigRational {
    if is_neg(r) {
        -r.clone()
    } else {
        r.clone()
    }
}

/// The few numeric predicates we need on big rationals and integers, without a direct
/// dependency on num-traits.
mod num_traits_shim {
    use polybound_exact::{BigInt, BigRational};

    pub fn is_zero(r: &BigRational) -> bool {
        *r.numer() == BigInt::from(0)
    }
    pub fn is_neg(r: &BigRational) -> bool {
        // BigRational keeps the denominator positive.
        *r.numer() < BigInt::from(0)
    }
    pub fn is_one(i: &BigInt) -> bool {
        *i == BigInt::from(1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::parse_number;

    fn p(t: &str) -> String {
        exact(&parse_number(t).unwrap().value)
    }

    #[test]
    fn labels_by_hand() {
        assert_eq!(p("-3/4*sqrt(2)"), "−3√2/4");
        assert_eq!(p("sqrt(3)"), "√3");
        assert_eq!(p("1/3*sqrt(3)"), "√3/3");
        assert_eq!(p("1/2-1/6*sqrt(3)"), "1/2−√3/6");
        assert_eq!(p("-2/3"), "−2/3");
        assert_eq!(p("0"), "0");
        assert_eq!(p("5"), "5");
    }
}
