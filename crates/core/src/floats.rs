//! The float mirror's input: exact values rounded to the nearest f64, at the edge of the
//! float engine only (the exact engine never sees these).

use polybound_exact::{approx_decimal, OrderedField, Quadratic};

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
