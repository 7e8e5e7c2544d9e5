//! Integer fast paths for the exact engine, for grasps whose entries are rational.
//!
//! Each column of Ḡ is multiplied by a positive integer (the lcm of its denominators). That
//! changes no sign of Ḡᵀp for any p, so the topes are those of the integer columns. With
//! entries of at most [`TOPE_ENTRY_BITS`] bits every predicate below is exact in `i128`
//! without overflow (bounds in the comments). The tope sweep (`sweep_of`) also takes
//! larger rational entries as scaled `BigInt` columns ([`big_integer_columns`]) and Q(√d)
//! entries as scaled Z[√d] columns ([`surd_integer_columns`]), so that no operation reduces
//! a fraction (tested against the field's lexicographic construction in
//! `tests/sweep_rings.rs`). No floating point.

use polybound_exact::{BigInt, OrderedField};
use std::collections::HashSet;

/// Largest bit size of a scaled integer column entry for [`topes_integer`].
pub const TOPE_ENTRY_BITS: u64 = 30;

fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    let (mut x, mut y) = (a.clone(), b.clone());
    while y != BigInt::from(0) {
        let t = &x % &y;
        x = y;
        y = t;
    }
    a / &x * b
}

/// The columns scaled by positive integers to integers of at most `max_bits` bits, or
/// `None` (a value with √d, or entries too large).
pub fn integer_columns<F: OrderedField>(cols: &[[F; 3]], max_bits: u64) -> Option<Vec<[i128; 3]>> {
    narrow(&big_integer_columns(cols)?, max_bits)
}

/// Integer columns as `i128`, or `None` when some entry has more than `max_bits` bits.
pub fn narrow(cols: &[[BigInt; 3]], max_bits: u64) -> Option<Vec<[i128; 3]>> {
    cols.iter()
        .map(|c| {
            let mut col = [0i128; 3];
            for (t, v) in c.iter().enumerate() {
                if v.bits() > max_bits {
                    return None;
                }
                col[t] = i128::try_from(v).ok()?;
            }
            Some(col)
        })
        .collect()
}

/// The columns scaled by positive integers (the lcm of each column's denominators) to
/// unbounded integers, or `None` for a value with √d. The sweep on these decides the same
/// signs as on the field's columns without a gcd per operation.
pub fn big_integer_columns<F: OrderedField, const W: usize>(
    cols: &[[F; W]],
) -> Option<Vec<[BigInt; W]>> {
    let mut out = Vec::with_capacity(cols.len());
    for c in cols {
        let q: Vec<_> = c.iter().map(|x| x.to_quadratic()).collect();
        let r: Vec<_> = q
            .iter()
            .map(|x| x.as_rational().cloned())
            .collect::<Option<_>>()?;
        let m = r.iter().fold(BigInt::from(1), |m, x| lcm(&m, x.denom()));
        out.push(std::array::from_fn(|t| r[t].numer() * (&m / r[t].denom())));
    }
    Some(out)
}

/// The columns of a Q(√d) grasp scaled by positive integers (the lcm of each column's
/// denominators) into Z[√d], or `None` when some entry is outside Q(√d) for one d.
pub fn surd_integer_columns<F: OrderedField, const W: usize>(
    cols: &[[F; W]],
) -> Option<Vec<[crate::sweep::InZSqrt; W]>> {
    let qs: Vec<[polybound_exact::Quadratic; W]> = cols
        .iter()
        .map(|c| c.clone().map(|x| x.to_quadratic()))
        .collect();
    let d = qs.iter().flatten().find_map(|x| x.radicand())?;
    if qs
        .iter()
        .flatten()
        .any(|x| x.radicand().is_some_and(|e| e != d))
    {
        return None;
    }
    let d = i64::try_from(d).ok()?;
    let mut out = Vec::with_capacity(qs.len());
    for c in &qs {
        let m = c.iter().fold(BigInt::from(1), |m, x| {
            lcm(
                &lcm(&m, x.rational_part().denom()),
                x.sqrt_coefficient().denom(),
            )
        });
        let scaled = |x: &polybound_exact::BigRational| x.numer() * (&m / x.denom());
        out.push(std::array::from_fn(|t| crate::sweep::InZSqrt {
            a: scaled(c[t].rational_part()),
            b: scaled(c[t].sqrt_coefficient()),
            d,
        }));
    }
    Some(out)
}

fn cross(u: &[i128; 3], v: &[i128; 3]) -> [i128; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn dot(u: &[i128; 3], v: &[i128; 3]) -> i128 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

fn sgn(x: i128) -> i8 {
    x.signum() as i8
}

/// The topes of the integer columns `g` (entries ≤ 2^30), sorted: the same set as
/// [`crate::topes::topes`] computes by lexicographic signs, with the same candidates
/// u = ±ḡ_a × ḡ_b, e = ±u × ḡ_l, f = ±u × e, but with the signs as integer predicates:
/// ḡ_j·u = ±det(ḡ_j, ḡ_a, ḡ_b) (< 2^95), ḡ_j·e = ±[(ḡ_a·ḡ_l)(ḡ_b·ḡ_j) − (ḡ_a·ḡ_j)(ḡ_b·ḡ_l)]
/// (Binet–Cauchy, < 2^126) and, since u ⊥ ḡ_l, f = ∓|u|² ḡ_l so ḡ_j·f = ∓ḡ_j·ḡ_l. Each
/// line ḡ_a × ḡ_b is handled once, at its first non-parallel pair, with every plane l
/// through it (the union over the line's pairs of l ∈ {a, b} in the generic code).
///
/// Work: C(2k, 2) lines × 2k determinants, plus 16 candidates per line written out.
pub fn topes_integer(g: &[[i128; 3]]) -> Vec<Vec<i8>> {
    let n = g.len();
    let mut found: HashSet<Vec<i8>> = HashSet::new();
    let mut d = vec![0i128; n];
    for a in 0..n {
        for b in a + 1..n {
            let u = cross(&g[a], &g[b]);
            if u == [0, 0, 0] {
                continue;
            }
            let mut z = Vec::new();
            let mut first = true;
            for j in 0..n {
                d[j] = dot(&g[j], &u);
                if d[j] == 0 {
                    // Not the line's first non-parallel pair?
                    if j < a || (j > a && j < b && cross(&g[j], &g[a]) != [0, 0, 0]) {
                        first = false;
                        break;
                    }
                    z.push(j);
                }
            }
            if !first {
                continue;
            }
            let base: Vec<i8> = d.iter().map(|&x| sgn(x)).collect();
            for &l in &z {
                let (al, bl) = (dot(&g[a], &g[l]), dot(&g[b], &g[l]));
                // Per plane j through the line: (sign of ḡ_j·(u×ḡ_l), sign of ḡ_j·ḡ_l).
                let second: Vec<(i8, i8)> = z
                    .iter()
                    .map(|&j| {
                        (
                            sgn(al * dot(&g[b], &g[j]) - dot(&g[a], &g[j]) * bl),
                            sgn(dot(&g[j], &g[l])),
                        )
                    })
                    .collect();
                for su in [1i8, -1] {
                    for se in [1i8, -1] {
                        for sf in [1i8, -1] {
                            let mut s: Vec<i8> = base.iter().map(|&x| su * x).collect();
                            for (&j, &(e, f)) in z.iter().zip(&second) {
                                s[j] = if e != 0 { su * se * e } else { -sf * se * f };
                            }
                            found.insert(s);
                        }
                    }
                }
            }
        }
    }
    let mut v: Vec<Vec<i8>> = found.into_iter().collect();
    v.sort();
    v
}
