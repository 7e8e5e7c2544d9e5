//! A grasp matrix and its wrench vertices prepared for the kernel (docs/kernel.md,
//! "Scaling"): every value scaled to integers once, in Z or Z[√d]; r = rank Ḡ independent
//! rows chosen; f64 approximations with magnitude bounds for the filter; the exact integer
//! type sized from a Hadamard bound.
//!
//! Column j of Ḡ is multiplied by m_j > 0, the lcm of its entries' denominators; all wrench
//! vertices by one d > 0. On a basis B, Cramer's rule on the scaled system gives
//! y_j = κ_j · N_j / D with κ_j = m_j / d, N_j and D integer determinants (in Z[√d] for a
//! Q(√d) grasp). Only the r chosen rows are used: they span the row space, so Ḡ_{R,B} is
//! nonsingular iff Ḡ_B has rank r, and a balanced wrench is solved on them exactly.

use crate::interval::Interval;
use crate::ring::Surd;
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};
use polybound_exact::{OrderedField, Quadratic};

/// 2⁵³: integers of at most this magnitude are exact in f64, and so are sums and products
/// that stay within it.
pub const EXACT_F64: f64 = 9_007_199_254_740_992.0;

/// The unit roundoff of f64, 2⁻⁵³.
pub const U: f64 = 1.1102230246251565e-16;

/// Why a grasp is not prepared for the kernel.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotPrepared {
    /// A wrench vertex (0-based) is outside the range of Ḡ.
    Unbalanced(usize),
    /// No column can be nonzero: nothing to enumerate.
    Empty,
}

/// The exact integer type the grasp's determinants and their comparisons need.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Tier {
    I128,
    W256,
    W384,
    W512,
    W640,
    W768,
    W1024,
    W2048,
    Big,
}

impl Tier {
    /// The narrowest type holding `bits` magnitude bits.
    pub fn for_bits(bits: u64) -> Tier {
        match bits {
            0..=126 => Tier::I128,
            127..=254 => Tier::W256,
            255..=382 => Tier::W384,
            383..=510 => Tier::W512,
            511..=638 => Tier::W640,
            639..=766 => Tier::W768,
            767..=1022 => Tier::W1024,
            1023..=2046 => Tier::W2048,
            _ => Tier::Big,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            Tier::I128 => "i128",
            Tier::W256 => "256-bit",
            Tier::W384 => "384-bit",
            Tier::W512 => "512-bit",
            Tier::W640 => "640-bit",
            Tier::W768 => "768-bit",
            Tier::W1024 => "1024-bit",
            Tier::W2048 => "2048-bit",
            Tier::Big => "big integers",
        }
    }
}

/// Ḡ (W × n) and the wrench vertices, scaled to integers, with f64 approximations.
#[derive(Clone, Debug)]
pub struct Prepared<const W: usize> {
    /// Number of coordinates (columns of Ḡ, inactive ones included).
    pub n: usize,
    /// rank Ḡ: every basis has this many columns.
    pub rank: usize,
    /// The r independent rows used (the first ones in order that are independent).
    pub rows: Vec<usize>,
    /// The columns a basis may use (active and nonzero), increasing.
    pub candidates: Vec<u32>,
    /// The file's radicand d (Q(√d)), `None` for Q.
    pub radicand: Option<u64>,
    /// Per column, the scaled entries on the chosen rows (first `rank` meaningful).
    pub(crate) col_int: Vec<[Surd<BigInt>; W]>,
    /// m_j > 0 per column.
    pub(crate) col_scale: Vec<BigInt>,
    /// −d·w_r per wrench vertex, on the chosen rows.
    pub(crate) mw_int: Vec<[Surd<BigInt>; W]>,
    /// d > 0.
    pub(crate) w_scale: BigInt,
    /// f64 approximations of `col_int` and `mw_int`.
    pub(crate) col_f: Vec<[f64; W]>,
    pub(crate) mw_f: Vec<[f64; W]>,
    /// Σ_rows of a magnitude bound per entry (≥ |entry|), rounded up: the column's 1-norm.
    pub(crate) col_s: Vec<f64>,
    pub(crate) mw_s: Vec<f64>,
    /// Every approximation is within `delta` × its magnitude bound of the exact entry; 0
    /// when every entry is an integer of at most 2⁵³ (exact in f64).
    pub(crate) delta: f64,
    /// κ_j = m_j / d, enclosed.
    pub(crate) kappa: Vec<Interval>,
    /// Bits of every minor of [Ḡ_R | −w] (Hadamard), +1.
    pub minor_bits: u64,
    /// The exact type of the fallback: comparisons of minors' quotients need 2·bits (Q) or
    /// 4·bits + 3·bits(d) (Q(√d)).
    pub tier: Tier,
}

fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    a.lcm(b)
}

/// The scaled integer (a, b) of x·m for x = p + q√d with m a multiple of both denominators.
fn scaled(x: &Quadratic, m: &BigInt) -> Surd<BigInt> {
    let (p, q) = (x.rational_part(), x.sqrt_coefficient());
    Surd {
        a: p.numer() * (m / p.denom()),
        b: q.numer() * (m / q.denom()),
    }
}

/// An enclosure of the integer x: its top 64 bits (truncated) converted and scaled by a
/// power of two; exact for |x| ≤ 2⁵³.
pub fn big_interval(x: &BigInt) -> Interval {
    if let Some(v) = x.to_i64() {
        if v.unsigned_abs() <= 1u64 << 53 {
            return Interval::point(v as f64);
        }
    }
    let bits = x.bits();
    let shift = bits.saturating_sub(64);
    let top: u64 = (x.abs() >> shift).to_u64().expect("64 bits");
    // |x| ∈ [top, top + 1) · 2^shift; u64 → f64 rounds to nearest, hence next_down/up.
    let scale = 2f64.powi(shift.min(2000) as i32);
    let lo = (top as f64).next_down() * scale;
    let hi = ((top as f64) + 1.0).next_up() * scale;
    // Past f64's range the lower end is f64::MAX (top · 2^shift overflows to ∞, which is no
    // lower bound of a finite value).
    let i = Interval {
        // Not `clamp`: a NaN `lo` must become 0 (f64::max drops NaN), which clamp keeps.
        #[allow(clippy::manual_clamp)]
        lo: lo.max(0.0).min(f64::MAX),
        hi,
    };
    if x.is_negative() {
        -i
    } else {
        i
    }
}

/// An enclosure of √d (f64::sqrt is correctly rounded).
pub fn sqrt_interval(d: u64) -> Interval {
    Interval::point(d as f64).sqrt()
}

/// An enclosure of a + b√d. When a and b√d nearly cancel (a ≈ −b√d: a rational cut of √d
/// beside √d itself), the sum's enclosure holds 0 for a nonzero value; then it is taken as
/// (a² − b²d)/(a − b√d) instead — an exact integer over a sum without cancellation — so a
/// nonzero value keeps its sign (docs/kernel.md, "Values past f64's range").
pub fn surd_interval(x: &Surd<BigInt>, d: Option<u64>) -> Interval {
    let a = big_interval(&x.a);
    match d {
        Some(d) if !x.b.is_zero() => {
            let sum = a + big_interval(&x.b) * sqrt_interval(d);
            if sum.sign().is_some() || x.a.is_zero() {
                return sum;
            }
            let norm = &x.a * &x.a - &x.b * &x.b * BigInt::from(d);
            let conj = a - big_interval(&x.b) * sqrt_interval(d);
            match conj.recip() {
                Some(inv) if !norm.is_zero() => big_interval(&norm) * inv,
                _ => sum,
            }
        }
        _ => a,
    }
}

/// An enclosure of p/q for BigInts (q > 0).
pub fn ratio_interval(p: &BigInt, q: &BigInt) -> Interval {
    // Numerators and denominators past f64's range (a synthesised preload, say): drop the
    // same s low bits of both, so that |p|/2^s ∈ [p', p' + 1] and q/2^s ∈ [q', q' + 1]
    // with p' = ⌊|p|/2^s⌋, q' = ⌊q/2^s⌋ below 2^1000.
    let s = p.bits().max(q.bits()).saturating_sub(1000);
    if s == 0 {
        let qi = big_interval(q);
        return big_interval(p) * qi.recip().expect("q > 0");
    }
    let (pt, qt) = (p.abs() >> s, q >> s);
    let pi = Interval {
        lo: big_interval(&pt).lo,
        hi: big_interval(&(&pt + 1u32)).hi,
    };
    let qi = Interval {
        lo: big_interval(&qt).lo,
        hi: big_interval(&(&qt + 1u32)).hi,
    };
    let r = match qi.recip() {
        Some(inv) => pi * inv,
        // q < 2^s: |p|/q > p'.
        None => Interval {
            lo: pi.lo,
            hi: f64::INFINITY,
        },
    };
    let r = Interval {
        lo: r.lo.max(0.0),
        hi: r.hi,
    };
    if p.is_negative() {
        -r
    } else {
        r
    }
}

/// An enclosure of an exact field value.
/// A nonzero a + b√d keeps its sign, as in [`surd_interval`] (the conjugate where the sum
/// cancels).
pub fn field_interval<F: OrderedField>(x: &F) -> Interval {
    let q = x.to_quadratic();
    let (a, b) = (q.rational_part(), q.sqrt_coefficient());
    let ia = ratio_interval(a.numer(), a.denom());
    match q.radicand() {
        Some(d) => {
            let ib = ratio_interval(b.numer(), b.denom()) * sqrt_interval(d);
            let sum = ia + ib;
            if sum.sign().is_some() || Zero::is_zero(a) {
                return sum;
            }
            let norm = a * a - b * b * num_rational::BigRational::from_integer(BigInt::from(d));
            match (ia - ib).recip() {
                Some(inv) if !Zero::is_zero(&norm) => {
                    ratio_interval(norm.numer(), norm.denom()) * inv
                }
                _ => sum,
            }
        }
        None => ia,
    }
}

/// Indices of the first rows (in order) that are linearly independent, exactly.
fn independent_rows<F: OrderedField, const W: usize>(columns: &[[F; W]]) -> Vec<usize> {
    // Reduce each row against the kept ones (as vectors over the columns).
    let mut kept: Vec<(usize, Vec<F>, usize)> = Vec::new(); // (row, reduced, pivot column)
    for row in 0..W {
        let mut v: Vec<F> = columns.iter().map(|c| c[row].clone()).collect();
        for (_, k, p) in &kept {
            if !v[*p].is_zero() {
                let f = v[*p].clone().div_by(&k[*p]);
                for (x, y) in v.iter_mut().zip(k) {
                    if !y.is_zero() {
                        *x = std::mem::replace(x, F::zero()).sub_mul(&f, y);
                    }
                }
            }
        }
        if let Some(p) = v.iter().position(|x| !x.is_zero()) {
            kept.push((row, v, p));
        }
    }
    kept.into_iter().map(|(r, _, _)| r).collect()
}

/// Does w lie in the span of the columns (on all W rows)? Exact.
fn balances<F: OrderedField, const W: usize>(columns: &[[F; W]], w: &[F; W]) -> bool {
    let mut with = columns.to_vec();
    with.push(w.clone());
    independent_rank(&with) == independent_rank(columns)
}

fn independent_rank<F: OrderedField, const W: usize>(columns: &[[F; W]]) -> usize {
    independent_rows(columns).len()
}

impl<const W: usize> Prepared<W> {
    /// Prepares Ḡ (its columns, with `active[j]` false for a coordinate that must stay 0)
    /// and the wrench vertices. O(W²·n) exact operations for the rank, O(n·W) for the rest.
    pub fn new<F: OrderedField>(
        columns: &[[F; W]],
        active: &[bool],
        wrenches: &[[F; W]],
    ) -> Result<Self, NotPrepared> {
        let n = columns.len();
        let usable: Vec<[F; W]> = columns
            .iter()
            .zip(active)
            .map(|(c, &a)| {
                if a {
                    c.clone()
                } else {
                    std::array::from_fn(|_| F::zero())
                }
            })
            .collect();
        for (i, w) in wrenches.iter().enumerate() {
            if !balances(&usable, w) {
                return Err(NotPrepared::Unbalanced(i));
            }
        }
        let rows = independent_rows(&usable);
        let rank = rows.len();
        let candidates: Vec<u32> = (0..n)
            .filter(|&j| active[j] && usable[j].iter().any(|x| !x.is_zero()))
            .map(|j| j as u32)
            .collect();
        if rank == 0 || candidates.is_empty() {
            return Err(NotPrepared::Empty);
        }
        let qcols: Vec<Vec<Quadratic>> = usable
            .iter()
            .map(|c| rows.iter().map(|&r| c[r].to_quadratic()).collect())
            .collect();
        let qws: Vec<Vec<Quadratic>> = wrenches
            .iter()
            .map(|w| rows.iter().map(|&r| w[r].to_quadratic()).collect())
            .collect();
        let radicand = qcols
            .iter()
            .chain(&qws)
            .flatten()
            .find_map(|x| x.radicand());
        let den_lcm = |xs: &[Quadratic], m: BigInt| {
            xs.iter().fold(m, |m, x| {
                lcm(
                    &lcm(&m, x.rational_part().denom()),
                    x.sqrt_coefficient().denom(),
                )
            })
        };
        let one = BigInt::one();
        let col_scale: Vec<BigInt> = qcols.iter().map(|c| den_lcm(c, one.clone())).collect();
        let w_scale = qws.iter().fold(one.clone(), |m, w| den_lcm(w, m));
        let zero = || Surd {
            a: BigInt::zero(),
            b: BigInt::zero(),
        };
        let col_int: Vec<[Surd<BigInt>; W]> = qcols
            .iter()
            .zip(&col_scale)
            .map(|(c, m)| std::array::from_fn(|t| if t < rank { scaled(&c[t], m) } else { zero() }))
            .collect();
        let mw_int: Vec<[Surd<BigInt>; W]> = qws
            .iter()
            .map(|w| {
                std::array::from_fn(|t| {
                    if t < rank {
                        let s = scaled(&w[t], &w_scale);
                        Surd { a: -s.a, b: -s.b }
                    } else {
                        zero()
                    }
                })
            })
            .collect();
        // Floats and magnitude bounds. An entry a + b√d is approximated by the midpoint of
        // its enclosure, within half the enclosure's width; its magnitude bound is the
        // enclosure's largest |·|. delta = max (half width / magnitude bound), 0 when every
        // entry is exact.
        let mut delta: f64 = 0.0;
        let mut approx = |x: &Surd<BigInt>| -> (f64, f64) {
            let i = surd_interval(x, radicand);
            if i.lo == i.hi {
                return (i.lo, i.lo.abs());
            }
            let mid = 0.5 * i.lo + 0.5 * i.hi;
            let mag = i.lo.abs().max(i.hi.abs());
            let half = (i.hi - mid).max(mid - i.lo);
            if mag > 0.0 {
                delta = delta.max((half / mag).next_up());
            }
            (mid, mag)
        };
        let mut conv = |v: &[Surd<BigInt>; W]| -> ([f64; W], f64) {
            let mut f = [0.0; W];
            let mut s = 0.0f64;
            for t in 0..rank {
                let (x, m) = approx(&v[t]);
                f[t] = x;
                s = (s + m).next_up();
            }
            (f, s)
        };
        let (col_f, col_s): (Vec<[f64; W]>, Vec<f64>) = col_int.iter().map(&mut conv).unzip();
        let (mw_f, mw_s): (Vec<[f64; W]>, Vec<f64>) = mw_int.iter().map(&mut conv).unzip();
        let kappa = col_scale
            .iter()
            .map(|m| ratio_interval(m, &w_scale))
            .collect();
        // Hadamard: every minor of [Ḡ_R | −w] is at most the product of its columns'
        // Euclidean norms, with |a + b√d| ≤ |a| + |b|·⌈√d⌉.
        let root = radicand.map_or(BigInt::zero(), |d| {
            BigInt::from((d as f64).sqrt().ceil() as u64 + 1)
        });
        let norm_bits = |v: &[Surd<BigInt>; W]| -> u64 {
            let s: BigInt = v[..rank]
                .iter()
                .map(|x| {
                    let m = x.a.abs() + x.b.abs() * &root;
                    &m * &m
                })
                .sum();
            s.bits().div_ceil(2)
        };
        let mut nb: Vec<u64> = col_int.iter().map(norm_bits).collect();
        nb.extend(mw_int.iter().map(norm_bits));
        nb.sort_unstable_by(|a, b| b.cmp(a));
        let minor_bits = nb.iter().take(rank).sum::<u64>() + 8;
        let need = match radicand {
            None => 2 * minor_bits + 2,
            Some(d) => 4 * minor_bits + 3 * (64 - d.leading_zeros() as u64) + 8,
        };
        Ok(Prepared {
            n,
            rank,
            rows,
            candidates,
            radicand,
            col_int,
            col_scale,
            mw_int,
            w_scale,
            col_f,
            mw_f,
            col_s,
            mw_s,
            delta,
            kappa,
            minor_bits,
            tier: Tier::for_bits(need),
        })
    }

    /// Number of wrench vertices.
    pub fn wrench_count(&self) -> usize {
        self.mw_int.len()
    }

    /// κ_j = m_j/d exactly (y_j = κ_j N_j / D).
    pub fn kappa_exact(&self, j: usize) -> (BigInt, BigInt) {
        (self.col_scale[j].clone(), self.w_scale.clone())
    }
}

#[cfg(test)]
mod tests;
