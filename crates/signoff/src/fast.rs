//! The streaming, integer fast path of [`crate::sign_off`] for rational files: the same
//! extremes, verdict, violation count and preload scale, without a stored vertex list.
//!
//! Exactness: each column of Ḡ is multiplied by a positive integer s_j and the wrench
//! vertices by a common positive integer d so that every entry is an integer of at most
//! [`MAX_ENTRY_BITS`] bits (otherwise [`fast_sign_off`] returns `None` and the caller uses
//! the generic route). Then Cramer's rule on a basis B gives y_j = s_j N_j / (d D) with
//! integer determinants |N_j|, |D| < 2¹²³: exact in `i128` without overflow checks (and in
//! `i64` entries when every scaled entry is below 2³¹). Every comparison of two such values
//! is a comparison of fractions N/D (the factor s_j/d is common to a coordinate) by cross
//! multiplication: 64 × 64-bit products when all four numbers are below 2⁶³, else exact
//! 256-bit products. Slacks use 64-bit or unchecked `i128` products where bit bounds (a
//! Hadamard bound on the determinants, [`vb_bound`]) prove them safe, else checked `i128`
//! arithmetic; an overflow there abandons the fast path (`None`). No floating point.
//!
//! Streaming: a basic solution has at most 3 nonzero coordinates, so a vertex is stored as
//! its support and numerators (a few dozen bytes, `Copy`) and is folded into per-contact
//! running extremes as it is produced; only degenerate solutions (fewer than 3 nonzeros,
//! the only ones several bases can produce) are kept, in a set, to count them once. The
//! report's tie-breaking ("the first vertex in the list attaining it", the list ordered by
//! wrench vertex and then lexicographically) is reproduced with a total order on vertices;
//! coordinates a vertex does not touch are 0 there, and "the first vertex with y_j = 0" is
//! kept in O(1) per vertex by [`Excluding`]. A second enumeration counts, for the few
//! vertices a report names, how many vertices precede them (their 1-based index).
//!
//! Work: C(2k, 3) integer 3×3 solves per wrench vertex and pass (split over threads with
//! rayon), O(1) state updates per vertex, O(k) memory besides the degenerate set.

use crate::cones::{lemma_5_1, Evaluation, Extremes, Inequality, PreloadScale, Violation};
use crate::vertices::Vertex;
use crate::{Setup, Signoff};
use polybound_exact::{BigInt, BigRational, OrderedField, Rational};
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::HashMap;

/// Largest bit size of a scaled integer entry of Ḡ or of a wrench vertex on the fast path.
pub const MAX_ENTRY_BITS: u64 = 40;

/// A sign-off from the fast path: `signoff.vertices` holds only the vertices the results
/// refer to (in list order, so indices compare as in the full list); `index[i]` is the
/// 0-based position of `signoff.vertices[i]` in the full list of `vertex_count` vertices.
#[derive(Clone, Debug)]
pub struct FastSignoff {
    pub signoff: Signoff<Rational>,
    pub index: Vec<usize>,
    pub vertex_count: usize,
}

/// What [`fast_sign_off_with`] computes besides the extremes, verdict and scale.
#[derive(Clone, Copy, Debug)]
pub struct FastOptions {
    /// A stiffness witness for a failure (as [`crate::sign_off`] gives).
    pub witness: bool,
    /// The positions of the named vertices in the full list (a second enumeration);
    /// without it `index` is all zeros.
    pub positions: bool,
}

impl Default for FastOptions {
    fn default() -> Self {
        FastOptions {
            witness: true,
            positions: true,
        }
    }
}

/// A basic solution: wrench vertex, support (sorted, nonzero entries only) and y_j =
/// s_j num_j / (d den) with den > 0; `ord` = (r, [`bucket`]) packed as r·2³² + bucket, a
/// coarsening of the list order [`cmp_sv`] (a smaller `ord` comes first).
#[derive(Clone, Copy, Debug)]
struct Sv {
    r: u32,
    len: u8,
    idx: [u32; 3],
    ord: u64,
    num: [i128; 3],
    den: i128,
}

fn big(v: i128) -> BigInt {
    BigInt::from(v)
}

/// Bits of |x|.
#[inline]
fn bits(x: i128) -> u32 {
    128 - x.unsigned_abs().leading_zeros()
}

/// The exact 256-bit product of a and b, as (high, low) 128-bit halves (schoolbook on 64-bit
/// limbs: four 64 × 64 → 128-bit products, no overflow possible).
#[inline]
fn mul_wide(a: u128, b: u128) -> (u128, u128) {
    const M: u128 = u64::MAX as u128;
    let (a0, a1, b0, b1) = (a & M, a >> 64, b & M, b >> 64);
    let (p00, p01, p10, p11) = (a0 * b0, a0 * b1, a1 * b0, a1 * b1);
    // < 3 · 2⁶⁴: no overflow
    let mid = (p00 >> 64) + (p01 & M) + (p10 & M);
    let lo = (p00 & M) | (mid << 64);
    let hi = p11 + (p01 >> 64) + (p10 >> 64) + (mid >> 64);
    (hi, lo)
}

/// a·d vs b·c for nonnegative a, b, c, d, exactly: one 64-bit multiplication each when all
/// four are below 2⁶³ (the common case), else the 256-bit products of [`mul_wide`].
#[inline]
fn cmp_products(a: u128, d: u128, b: u128, c: u128) -> Ordering {
    if (a | b | c | d) >> 63 == 0 {
        let m = |x: u128, y: u128| (x as u64 as u128) * (y as u64 as u128);
        return m(a, d).cmp(&m(b, c));
    }
    mul_wide(a, d).cmp(&mul_wide(b, c))
}

/// n1/d1 vs n2/d2 with d1, d2 > 0, exactly. When all four are below 2⁶³ in magnitude,
/// n1·d2 vs n2·d1 in i128 (products below 2¹²⁶), with no branch on the signs; otherwise
/// [`cmp_frac_wide`].
#[inline(always)]
fn cmp_frac(n1: i128, d1: i128, n2: i128, d2: i128) -> Ordering {
    let fit = |x: i128| x as i64 as i128 == x;
    if fit(n1) & fit(d1) & fit(n2) & fit(d2) {
        let (a, b, c, d) = (n1 as i64, d1 as i64, n2 as i64, d2 as i64);
        return (a.mul(d)).cmp(&c.mul(b));
    }
    cmp_frac_wide(n1, d1, n2, d2)
}

/// n1/d1 vs n2/d2 with d1, d2 > 0, exactly (signs first, then |n1|·d2 vs |n2|·d1 by
/// [`cmp_products`]).
#[inline(never)]
fn cmp_frac_wide(n1: i128, d1: i128, n2: i128, d2: i128) -> Ordering {
    let (s1, s2) = (n1.signum(), n2.signum());
    if s1 != s2 {
        return s1.cmp(&s2);
    }
    let o = cmp_products(n1.unsigned_abs(), d2 as u128, n2.unsigned_abs(), d1 as u128);
    if s1 < 0 {
        o.reverse()
    } else {
        o
    }
}

/// The list order: wrench vertex, then lexicographic on the dense y (absent = 0).
fn cmp_sv(u: &Sv, v: &Sv) -> Ordering {
    if u.r != v.r {
        return u.r.cmp(&v.r);
    }
    let (mut p, mut q) = (0usize, 0usize);
    let (lu, lv) = (u.len as usize, v.len as usize);
    while p < lu || q < lv {
        let ju = if p < lu { u.idx[p] } else { u32::MAX };
        let jv = if q < lv { v.idx[q] } else { u32::MAX };
        let o = if ju == jv {
            let o = cmp_frac(u.num[p], u.den, v.num[q], v.den);
            p += 1;
            q += 1;
            o
        } else if ju < jv {
            p += 1;
            u.num[p - 1].cmp(&0)
        } else {
            q += 1;
            0.cmp(&v.num[q - 1])
        };
        if o != Ordering::Equal {
            return o;
        }
    }
    Ordering::Equal
}

fn min_sv(a: Option<Sv>, b: Option<Sv>) -> Option<Sv> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if cmp_sv(&y, &x) == Ordering::Less {
            y
        } else {
            x
        }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// The least vertex (in list order) whose key set misses j, for every j, in O(1) space:
/// the least vertex g overall, and for the ≤ 3 keys of g the least vertex missing each.
/// Keys are coordinates (y_j ≠ 0) or, with `contact`, contacts (y_2i or y_2i+1 ≠ 0).
///
/// `limit` is the greatest `ord` among g and the ex entries (`u64::MAX` while one is
/// missing): a vertex with a greater `ord` comes after all of them and changes nothing, so
/// [`Excluding::insert`] rejects most vertices with one integer comparison.
#[derive(Clone, Copy, Debug)]
struct Excluding {
    contact: bool,
    g: Option<Sv>,
    ex: [(u32, Option<Sv>); 3],
    n: usize,
    limit: u64,
}

impl Excluding {
    fn empty(contact: bool) -> Self {
        Excluding {
            contact,
            g: None,
            ex: [(0, None); 3],
            n: 0,
            limit: u64::MAX,
        }
    }
    fn with_limit(mut self) -> Self {
        self.limit = match self.g {
            None => u64::MAX,
            Some(g) => self.ex[..self.n]
                .iter()
                .try_fold(g.ord, |m, (_, e)| e.map(|e| m.max(e.ord)))
                .unwrap_or(u64::MAX),
        };
        self
    }
    fn keys(v: &Sv, contact: bool) -> ([u32; 3], usize) {
        let mut out = [0u32; 3];
        let mut n = 0;
        for &j in &v.idx[..v.len as usize] {
            let key = if contact { j / 2 } else { j };
            if !out[..n].contains(&key) {
                out[n] = key;
                n += 1;
            }
        }
        (out, n)
    }
    fn single(v: Sv, contact: bool) -> Self {
        let (keys, n) = Self::keys(&v, contact);
        let mut ex = [(0u32, None); 3];
        for t in 0..n {
            ex[t] = (keys[t], None);
        }
        Excluding {
            contact,
            g: Some(v),
            ex,
            n,
            limit: u64::MAX,
        }
        .with_limit()
    }
    /// The least vertex missing key j.
    fn missing(&self, j: u32) -> Option<Sv> {
        for t in 0..self.n {
            if self.ex[t].0 == j {
                return self.ex[t].1;
            }
        }
        self.g
    }
    /// Adds one vertex in place (the same as merging with its singleton).
    fn insert(&mut self, v: &Sv) {
        if v.ord > self.limit {
            return;
        }
        let Some(g) = self.g else {
            *self = Excluding::single(*v, self.contact);
            return;
        };
        let (vk, vn) = Self::keys(v, self.contact);
        if cmp_sv(v, &g) == Ordering::Less {
            let mut ex = [(0u32, None); 3];
            for t in 0..vn {
                ex[t] = (vk[t], self.missing(vk[t]));
            }
            *self = Excluding {
                contact: self.contact,
                g: Some(*v),
                ex,
                n: vn,
                limit: u64::MAX,
            }
            .with_limit();
            return;
        }
        let mut changed = false;
        for t in 0..self.n {
            let (j, cur) = self.ex[t];
            if vk[..vn].contains(&j) {
                continue;
            }
            let better = match &cur {
                None => true,
                Some(c) => cmp_sv(v, c) == Ordering::Less,
            };
            if better {
                self.ex[t].1 = Some(*v);
                changed = true;
            }
        }
        if changed {
            *self = self.with_limit();
        }
    }
    fn merge(self, o: Excluding) -> Excluding {
        let g = min_sv(self.g, o.g);
        let Some(gv) = g else {
            return Excluding::empty(self.contact);
        };
        let (keys, n) = Self::keys(&gv, self.contact);
        let mut ex = [(0u32, None); 3];
        for t in 0..n {
            ex[t] = (keys[t], min_sv(self.missing(keys[t]), o.missing(keys[t])));
        }
        Excluding {
            contact: self.contact,
            g,
            ex,
            n,
            limit: u64::MAX,
        }
        .with_limit()
    }
}

/// Per (contact, inequality) integer data: slack·Q_i·D = p·D + kn·N_n + kt·N_t.
#[derive(Clone, Copy, Debug)]
struct Ineq {
    p: i128,
    kn: i128,
    kt: i128,
    /// p, kn, kt as i64 (exact when `bits` ≤ 60, the only case they are read).
    p64: i64,
    kn64: i64,
    kt64: i64,
    /// The largest bit size of p, kn, kt.
    bits: u32,
}

struct Prep {
    k: usize,
    cols: Vec<[i128; 3]>,
    scale: Vec<BigInt>,
    d: BigInt,
    ws: Vec<[i128; 3]>,
    ineq: Vec<[Ineq; 3]>,
    /// Q_i > 0 per contact.
    q: Vec<BigInt>,
    /// sign of the slack at f0 alone, per (contact, inequality).
    a_sign: Vec<[Ordering; 3]>,
    /// slack at f0 alone, exact.
    a: Vec<[Rational; 3]>,
    base_fails: Vec<u8>,
    /// Every scaled entry of Ḡ and of the wrench vertices is below 2³¹ in magnitude.
    narrow: bool,
    /// What the first pass reads per touched contact, packed together ([`ContactPrep`]).
    hot: Vec<ContactPrep>,
}

/// The per-contact data the first pass reads for every touched contact, in one 80-byte
/// record (`Prep`'s `ineq` as i64, its `a_sign` and `base_fails`, and two bit-size flags):
/// at k = 200 the table is 16 KB, where separate vectors spread it over ~60 KB.
#[derive(Clone, Copy, Debug)]
struct ContactPrep {
    /// (p64, kn64, kt64) per inequality (exact when `narrow_ineq`, the only case they are read).
    k64: [[i64; 3]; 3],
    /// c.bits ≤ 60 for the three inequalities (64-bit products in the slacks of vertices
    /// whose values are below 2⁶³).
    narrow_ineq: bool,
    /// c.bits + [`vb_bound`] ≤ 124 for the three inequalities, so the slacks of every basic
    /// solution are computed in unchecked `i128` without a per-vertex bit count.
    unchecked: bool,
    a_sign: [Ordering; 3],
    base_fails: u8,
}

fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    let (mut x, mut y) = (a.clone(), b.clone());
    while y != BigInt::from(0) {
        let t = &x % &y;
        x = y;
        y = t;
    }
    a / &x * b
}

fn small(b: &BigInt) -> Option<i128> {
    if b.bits() > MAX_ENTRY_BITS {
        return None;
    }
    i128::try_from(b).ok()
}

fn fits(b: &BigInt) -> Option<i128> {
    i128::try_from(b).ok()
}

fn prepare(s: &Setup<Rational>) -> Option<Prep> {
    let k = s.contacts();
    let one = BigInt::from(1);
    let mut cols = Vec::with_capacity(2 * k);
    let mut scale = Vec::with_capacity(2 * k);
    for c in &s.grasp.columns {
        let m = c.iter().fold(one.clone(), |m, x| lcm(&m, x.denom()));
        let mut col = [0i128; 3];
        for (t, x) in c.iter().enumerate() {
            col[t] = small(&(x.numer() * (&m / x.denom())))?;
        }
        cols.push(col);
        scale.push(m);
    }
    let d = s
        .wrench_vertices
        .iter()
        .flatten()
        .fold(one.clone(), |m, x| lcm(&m, x.denom()));
    let mut ws = Vec::new();
    for w in &s.wrench_vertices {
        let mut out = [0i128; 3];
        for t in 0..3 {
            out[t] = small(&(w[t].numer() * (&d / w[t].denom())))?;
        }
        ws.push(out);
    }
    let f0 = s.preload_or_zero();
    let mut ineq = Vec::with_capacity(k);
    let mut q = Vec::with_capacity(k);
    let mut a_sign = Vec::with_capacity(k);
    let mut a_all = Vec::with_capacity(k);
    let mut base_fails = Vec::with_capacity(k);
    for i in 0..k {
        let mu = &s.friction[i];
        let (mp, mq) = (mu.numer().clone(), mu.denom().clone());
        let a: [Rational; 3] = Inequality::ALL.map(|x| x.slack(mu, &f0[i][0], &f0[i][1]));
        let l = a.iter().fold(one.clone(), |m, x| lcm(&m, x.denom()));
        let (st, sn) = (&scale[2 * i], &scale[2 * i + 1]);
        // slack·dD·mq·l = a·d·mq·l·D + l·(cn·N_n + ct·N_t)
        let cs: [(BigInt, BigInt); 3] = [
            (&mq * sn, BigInt::from(0)),
            (&mp * sn, -(&mq * st)),
            (&mp * sn, &mq * st),
        ];
        let mut row = [Ineq {
            p: 0,
            kn: 0,
            kt: 0,
            p64: 0,
            kn64: 0,
            kt64: 0,
            bits: 0,
        }; 3];
        for t in 0..3 {
            let p = a[t].numer() * (&l / a[t].denom()) * &d * &mq;
            let (p, kn, kt) = (fits(&p)?, fits(&(&l * &cs[t].0))?, fits(&(&l * &cs[t].1))?);
            row[t] = Ineq {
                p,
                kn,
                kt,
                p64: p as i64,
                kn64: kn as i64,
                kt64: kt as i64,
                bits: bits(p).max(bits(kn)).max(bits(kt)),
            };
        }
        ineq.push(row);
        q.push(&d * &mq * &l);
        a_sign.push([a[0].sign(), a[1].sign(), a[2].sign()]);
        base_fails.push(a.iter().filter(|x| x.is_negative()).count() as u8);
        a_all.push(a);
    }
    let vb = vb_bound(&cols, &ws);
    let narrow = cols
        .iter()
        .chain(&ws)
        .flatten()
        .all(|x| x.unsigned_abs() < 1 << 31);
    let unchecked: Vec<bool> = ineq
        .iter()
        .map(|row: &[Ineq; 3]| row.iter().all(|c| c.bits + vb <= 124))
        .collect();
    let narrow_ineq: Vec<bool> = ineq
        .iter()
        .map(|row: &[Ineq; 3]| row.iter().all(|c| c.bits <= 60))
        .collect();
    let hot = (0..k)
        .map(|i| ContactPrep {
            k64: ineq[i].map(|c: Ineq| [c.p64, c.kn64, c.kt64]),
            narrow_ineq: narrow_ineq[i],
            unchecked: unchecked[i],
            a_sign: a_sign[i],
            base_fails: base_fails[i],
        })
        .collect();
    Some(Prep {
        hot,
        k,
        cols,
        scale,
        d,
        ws,
        ineq,
        q,
        a_sign,
        a: a_all,
        base_fails,
        narrow,
    })
}

/// A bound on the bit size of every Cramer determinant of the scaled system: with M2 the
/// greatest ‖ḡ_c‖² and W2 the greatest ‖w‖², Hadamard's inequality gives D² ≤ M2³ and
/// N_j² ≤ W2·M2² (one column replaced by −w), so |N_j|, |D| ≤ √X < 2^⌈bits(X)/2⌉ for
/// X = max(M2³, W2·M2²).
fn vb_bound(cols: &[[i128; 3]], ws: &[[i128; 3]]) -> u32 {
    let norm2 = |c: &[i128; 3]| c.iter().map(|x| big(*x) * big(*x)).sum::<BigInt>();
    let m2 = cols.iter().map(norm2).max().unwrap_or_default();
    let w2 = ws.iter().map(norm2).max().unwrap_or_default();
    let x = (&m2 * &m2 * &m2).max(&w2 * &m2 * &m2);
    (x.bits() as u32).div_ceil(2)
}

/// u × v in i128 (entries are bit-bounded by `prepare`, so this cannot overflow).
fn cross(u: &[i128; 3], v: &[i128; 3]) -> [i128; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// An integer entry type of the basis loop: `i64` when `prepare` has proven every value of
/// the loop (entries, cross products) below 2⁶³ in magnitude, else `i128`. Products widen to
/// `i128` (for `i64` one 64 × 64 → 128-bit multiplication).
trait Entry: Copy + Send + Sync + PartialEq {
    fn from_i128(x: i128) -> Self;
    fn wide(self) -> i128;
    fn mul(self, o: Self) -> i128;
}

impl Entry for i64 {
    #[inline(always)]
    fn from_i128(x: i128) -> Self {
        x as i64
    }
    #[inline(always)]
    fn wide(self) -> i128 {
        self as i128
    }
    #[inline(always)]
    fn mul(self, o: Self) -> i128 {
        (self as i128) * (o as i128)
    }
}

impl Entry for i128 {
    #[inline(always)]
    fn from_i128(x: i128) -> Self {
        x
    }
    #[inline(always)]
    fn wide(self) -> i128 {
        self
    }
    #[inline(always)]
    fn mul(self, o: Self) -> i128 {
        self * o
    }
}

/// u · v widened to i128.
#[inline(always)]
fn dot_n<E: Entry>(u: &[E; 3], v: &[E; 3]) -> i128 {
    u[0].mul(v[0]) + u[1].mul(v[1]) + u[2].mul(v[2])
}

/// Every basic solution of wrench vertex r (rank 3), folded with rayon. When every scaled
/// entry of Ḡ and w is below 2³¹ in magnitude (`Prep::narrow`), the cross products
/// ḡ_b × ḡ_c and −w × ḡ_c are below 2 · 2⁶² = 2⁶³, so the loop runs on `i64` and each
/// per-basis dot product term is one 64-bit multiplication.
fn fold_bases<A: Send>(
    p: &Prep,
    r: usize,
    init: impl Fn() -> A + Sync + Send,
    step: impl Fn(&mut A, &Sv) + Sync + Send,
    merge: impl Fn(A, A) -> A + Sync + Send,
) -> A {
    if p.narrow {
        fold_bases_in::<A, i64>(p, r, init, step, merge)
    } else {
        fold_bases_in::<A, i128>(p, r, init, step, merge)
    }
}

/// The loop's data in entry type E: columns, −w, −w × ḡ_c per column.
fn loop_data<E: Entry>(p: &Prep, r: usize) -> (Vec<[E; 3]>, [E; 3], Vec<[E; 3]>) {
    let mw = p.ws[r].map(|x| -x);
    let g = p.cols.iter().map(|c| c.map(E::from_i128)).collect();
    // x[c] = −w × ḡ_c, once per wrench vertex (shared by every basis through c)
    let x = p
        .cols
        .iter()
        .map(|c| cross(&mw, c).map(E::from_i128))
        .collect();
    (g, mw.map(E::from_i128), x)
}

/// ḡ_b × ḡ_c in E (computed in i128; it fits E by `prepare`'s bound).
#[inline(always)]
fn cross_e<E: Entry>(u: &[E; 3], v: &[E; 3]) -> [E; 3] {
    cross(&u.map(E::wide), &v.map(E::wide)).map(E::from_i128)
}

fn fold_bases_in<A: Send, E: Entry>(
    p: &Prep,
    r: usize,
    init: impl Fn() -> A + Sync + Send,
    step: impl Fn(&mut A, &Sv) + Sync + Send,
    merge: impl Fn(A, A) -> A + Sync + Send,
) -> A {
    let n = p.cols.len();
    let (g, mw, x) = loop_data::<E>(p, r);
    let zero = E::from_i128(0);
    let rk = (r as u64) << 32;
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(&init, |mut acc, b| {
            for c in b + 1..n {
                let cbc = cross_e(&g[b], &g[c]);
                if cbc == [zero; 3] {
                    continue;
                }
                let na = dot_n(&mw, &cbc);
                let (xb, xc) = (&x[b], &x[c]);
                for (a, ga) in g[..b].iter().enumerate() {
                    let dd = dot_n(ga, &cbc);
                    if dd == 0 {
                        continue;
                    }
                    let nb = dot_n(ga, xc);
                    let nc = -dot_n(ga, xb);
                    let neg = dd < 0;
                    let mut v = Sv {
                        r: r as u32,
                        len: 0,
                        idx: [0; 3],
                        ord: 0,
                        num: [0; 3],
                        den: dd.abs(),
                    };
                    for (j, nj) in [(a, na), (b, nb), (c, nc)] {
                        if nj != 0 {
                            v.idx[v.len as usize] = j as u32;
                            v.num[v.len as usize] = if neg { -nj } else { nj };
                            v.len += 1;
                        }
                    }
                    v.ord = rk | bucket(&v, n) as u64;
                    step(&mut acc, &v);
                }
            }
            acc
        })
        .reduce(&init, &merge)
}

/// The bucket of a vertex in the list order of wrench vertex `r`: with a the first index of
/// its support, `a` if y_a < 0, `2n − a` if y_a > 0 and `n` for y = 0. The list order
/// compares y lexicographically, so vertices in a smaller bucket come first (y_a < 0 beats
/// every vertex with y_a = 0; y_a > 0 loses to every one) — a coarsening of [`cmp_sv`].
fn bucket(v: &Sv, n: usize) -> usize {
    match v.len {
        0 => n,
        _ if v.num[0] < 0 => v.idx[0] as usize,
        _ => 2 * n - v.idx[0] as usize,
    }
}

/// For every nondegenerate basic solution v of wrench vertex r, adds 1 to
/// `acc[#targets ≤ v]` (`targets` sorted by [`cmp_sv`]). A vertex whose [`bucket`] holds no
/// target is placed by its bucket alone (O(1), no fraction comparisons); the others are
/// compared only with the targets in their bucket.
fn count_before(p: &Prep, r: usize, targets: &[Sv]) -> Vec<usize> {
    if p.narrow {
        count_before_in::<i64>(p, r, targets)
    } else {
        count_before_in::<i128>(p, r, targets)
    }
}

fn count_before_in<E: Entry>(p: &Prep, r: usize, targets: &[Sv]) -> Vec<usize> {
    let n = p.cols.len();
    let key = |t: &Sv| (t.r as usize, bucket(t, n));
    // below[c]: targets in an earlier bucket, so targets[below[c]..below[c + 1]] are those
    // in bucket c.
    let below: Vec<usize> = (0..=2 * n + 1)
        .map(|c| targets.partition_point(|t| key(t) < (r, c)))
        .collect();
    let (g, mw, x) = loop_data::<E>(p, r);
    let zero = E::from_i128(0);
    let init = || vec![0usize; targets.len() + 1];
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(init, |mut acc, b| {
            for c in b + 1..n {
                let cbc = cross_e(&g[b], &g[c]);
                if cbc == [zero; 3] {
                    continue;
                }
                let na = dot_n(&mw, &cbc);
                if na == 0 {
                    // Every solution on this (b, c) is degenerate: counted from the set.
                    continue;
                }
                let (xb, xc) = (&x[b], &x[c]);
                for (a, ga) in g[..b].iter().enumerate() {
                    let dd = dot_n(ga, &cbc);
                    if dd == 0 {
                        continue;
                    }
                    let nb = dot_n(ga, xc);
                    let nc = -dot_n(ga, xb);
                    if nb == 0 || nc == 0 {
                        continue;
                    }
                    // The support is {a, b, c}; y_a < 0 iff na and dd differ in sign.
                    let cls = if (dd < 0) != (na < 0) { a } else { 2 * n - a };
                    let (lo, hi) = (below[cls], below[cls + 1]);
                    if lo == hi {
                        acc[lo] += 1;
                        continue;
                    }
                    let sg = |x: i128| if dd < 0 { -x } else { x };
                    let v = Sv {
                        r: r as u32,
                        len: 3,
                        idx: [a as u32, b as u32, c as u32],
                        ord: ((r as u64) << 32) | cls as u64,
                        num: [sg(na), sg(nb), sg(nc)],
                        den: dd.abs(),
                    };
                    let within =
                        targets[lo..hi].partition_point(|t| cmp_sv(t, &v) != Ordering::Greater);
                    acc[lo + within] += 1;
                }
            }
            acc
        })
        .reduce(init, |mut x, y| {
            for (a, b) in x.iter_mut().zip(y) {
                *a += b;
            }
            x
        })
}

fn gcd(mut a: i128, mut b: i128) -> i128 {
    a = a.abs();
    b = b.abs();
    while b != 0 {
        let t = a % b;
        a = b;
        b = t;
    }
    a
}

/// Hash key of a degenerate solution: support and reduced values.
fn key(v: &Sv) -> (u32, u8, [u32; 3], [(i128, i128); 3]) {
    let mut vals = [(0i128, 0i128); 3];
    for t in 0..v.len as usize {
        let g = gcd(v.num[t], v.den);
        vals[t] = (v.num[t] / g, v.den / g);
    }
    (v.r, v.len, v.idx, vals)
}

type DegSet = HashMap<(u32, u8, [u32; 3], [(i128, i128); 3]), Sv>;

/// The hot per-contact running results of [`State`], packed in one 112-byte record so that a
/// touched contact costs one or two cache lines (k = 200: 22 KB, within L1); the vertices
/// attaining them, read only on a tie or an update, are kept apart in [`State::at`].
/// A denominator 0 means "none yet" (real denominators are > 0).
#[derive(Clone, Copy, Debug, Default)]
struct Hot {
    /// (num, den) of the least nonzero y_n.
    min_num: i128,
    min_den: i128,
    /// (|num|, den) of the greatest nonzero |y_t|.
    max_num: i128,
    max_den: i128,
    /// Worst violation from a touching vertex: slack numerator X over D, its class
    /// (0 separation, 1 slip) and inequality.
    worst_x: i128,
    worst_d: i128,
    worst_class: u8,
    worst_q: u8,
}

/// Where in [`State::at`] each extreme's vertex is.
const AT_MIN: usize = 0;
const AT_MAX: usize = 1;
const AT_WORST: usize = 2;

/// The running results over the vertices seen so far.
#[derive(Clone, Debug)]
struct State {
    count: usize,
    /// Σ over vertices of (failing triples − failing triples at f0 alone) on touched contacts.
    fail_delta: i64,
    coord: Excluding,
    contact: Excluding,
    hot: Vec<Hot>,
    /// Per contact, the vertices attaining min_n, max_t and worst ([`AT_MIN`], …).
    at: Vec<[Sv; 3]>,
    /// Per (contact, inequality): max of −L/D (a > 0) or min of L/D (a < 0), L = kn N_n + kt N_t.
    ratio: Vec<[Option<(i128, i128)>; 3]>,
    infeasible: bool,
    overflow: bool,
}

const NO_SV: Sv = Sv {
    r: 0,
    len: 0,
    idx: [0; 3],
    ord: 0,
    num: [0; 3],
    den: 0,
};

impl State {
    fn new(k: usize) -> Self {
        State {
            count: 0,
            fail_delta: 0,
            coord: Excluding::empty(false),
            contact: Excluding::empty(true),
            hot: vec![Hot::default(); k],
            at: vec![[NO_SV; 3]; k],
            ratio: vec![[None; 3]; k],
            infeasible: false,
            overflow: false,
        }
    }

    /// (num, den, vertex) of the least nonzero y_n of contact i.
    fn min_n(&self, i: usize) -> Option<(i128, i128, Sv)> {
        let h = &self.hot[i];
        (h.min_den != 0).then(|| (h.min_num, h.min_den, self.at[i][AT_MIN]))
    }

    /// (|num|, den, vertex) of the greatest nonzero |y_t| of contact i.
    fn max_t(&self, i: usize) -> Option<(i128, i128, Sv)> {
        let h = &self.hot[i];
        (h.max_den != 0).then(|| (h.max_num, h.max_den, self.at[i][AT_MAX]))
    }

    /// (class, X, D, inequality, vertex) of contact i's worst violation by a touching vertex.
    fn worst(&self, i: usize) -> Option<(u8, i128, i128, u8, Sv)> {
        let h = &self.hot[i];
        (h.worst_d != 0).then(|| {
            (
                h.worst_class,
                h.worst_x,
                h.worst_d,
                h.worst_q,
                self.at[i][AT_WORST],
            )
        })
    }

    fn set_worst(&mut self, i: usize, w: (u8, i128, i128, u8, Sv)) {
        let h = &mut self.hot[i];
        (h.worst_class, h.worst_x, h.worst_d, h.worst_q) = (w.0, w.1, w.2, w.3);
        self.at[i][AT_WORST] = w.4;
    }

    fn add(&mut self, p: &Prep, v: &Sv) {
        self.count += 1;
        self.coord.insert(v);
        self.contact.insert(v);
        // The support is sorted, so a contact's two coordinates are adjacent in it.
        let len = v.len as usize;
        let mut t = 0;
        while t < len {
            let j = v.idx[t];
            let iu = (j / 2) as usize;
            let (nt, nn) = if t + 1 < len && v.idx[t + 1] / 2 == j / 2 {
                t += 2;
                (v.num[t - 2], v.num[t - 1])
            } else {
                t += 1;
                // Which coordinate of the contact is random: select by mask, not by branch.
                let odd = -((j & 1) as i128);
                (v.num[t - 1] & !odd, v.num[t - 1] & odd)
            };
            let cp = &p.hot[iu];
            let h = &mut self.hot[iu];
            // `nn != 0 &&` after the comparison (computed either way, without branches on
            // the narrow path): the rarely true outcome is the one branched on.
            let better = if h.min_den == 0 {
                nn != 0
            } else {
                match cmp_frac(nn, v.den, h.min_num, h.min_den) {
                    Ordering::Less => nn != 0,
                    Ordering::Equal => nn != 0 && cmp_sv(v, &self.at[iu][AT_MIN]) == Ordering::Less,
                    Ordering::Greater => false,
                }
            };
            if better {
                (h.min_num, h.min_den) = (nn, v.den);
                self.at[iu][AT_MIN] = *v;
            }
            let better = if h.max_den == 0 {
                nt != 0
            } else {
                match cmp_frac(nt.abs(), v.den, h.max_num, h.max_den) {
                    Ordering::Greater => nt != 0,
                    Ordering::Equal => nt != 0 && cmp_sv(v, &self.at[iu][AT_MAX]) == Ordering::Less,
                    Ordering::Less => false,
                }
            };
            if better {
                (h.max_num, h.max_den) = (nt.abs(), v.den);
                self.at[iu][AT_MAX] = *v;
            }
            let mut fails = 0i64;
            let fit = |x: i128| x as i64 as i128 == x;
            // cb ≤ 60 and nn, nt, den below 2⁶³: each product below 2¹²³, one 64-bit
            // multiplication each.
            let narrow = cp.narrow_ineq && fit(nn) && fit(nt) && fit(v.den);
            let vb = if narrow || cp.unchecked {
                0
            } else {
                bits(nn).max(bits(nt)).max(bits(v.den))
            };
            // Without preload on the normal inequality (a = 0, so p = 0 and kt = 0), its slack
            // is kn·nn with kn > 0: it fails iff nn < 0, and its worst violation is the
            // least y_n (the same order and tie-break as `min_n`), set by `finish`.
            let zero_normal = cp.a_sign[0] == Ordering::Equal;
            let normal_fails = zero_normal && h.min_den != 0 && h.min_num < 0;
            // Kept in a register and written once: `self.infeasible` is behind `&mut self`.
            let mut infeasible = false;
            for qi in 0..3 {
                if qi == 0 && zero_normal {
                    infeasible |= nn < 0;
                    fails += (nn < 0) as i64;
                    continue;
                }
                // |kn·nn + kt·nt + p·den| < 3·2^(cb+vb) ≤ 2^126: no overflow possible.
                let (l, x) = if narrow {
                    let [p64, kn64, kt64] = cp.k64[qi];
                    let l = kn64.mul(nn as i64) + kt64.mul(nt as i64);
                    (
                        l,
                        if p64 == 0 {
                            l
                        } else {
                            p64.mul(v.den as i64) + l
                        },
                    )
                } else {
                    let c = &p.ineq[iu][qi];
                    if c.bits + vb <= 124 {
                        let l = c.kn * nn + c.kt * nt;
                        (l, c.p * v.den + l)
                    } else {
                        let l =
                            c.kn.checked_mul(nn)
                                .and_then(|x| c.kt.checked_mul(nt).and_then(|y| x.checked_add(y)));
                        let x =
                            l.and_then(|l| c.p.checked_mul(v.den).and_then(|pd| pd.checked_add(l)));
                        let (Some(l), Some(x)) = (l, x) else {
                            self.overflow = true;
                            return;
                        };
                        (l, x)
                    }
                };
                // preload scale
                match cp.a_sign[qi] {
                    Ordering::Equal => infeasible |= l < 0,
                    Ordering::Greater => {
                        let cand = (-l, v.den);
                        let slot = &mut self.ratio[iu][qi];
                        if slot.map_or(true, |(a, b)| {
                            cmp_frac(cand.0, cand.1, a, b) == Ordering::Greater
                        }) {
                            *slot = Some(cand);
                        }
                    }
                    Ordering::Less => {
                        let cand = (l, v.den);
                        let slot = &mut self.ratio[iu][qi];
                        if slot.map_or(true, |(a, b)| {
                            cmp_frac(cand.0, cand.1, a, b) == Ordering::Less
                        }) {
                            *slot = Some(cand);
                        }
                    }
                }
                fails += (x < 0) as i64;
                // A normal violation at this contact outranks any friction one.
                if x < 0 && !normal_fails {
                    let class = if qi == 0 { 0u8 } else { 1 };
                    if worst_better(class, x, v.den, qi as u8, v, &self.worst(iu)) {
                        self.set_worst(iu, (class, x, v.den, qi as u8, *v));
                    }
                }
            }
            self.fail_delta += fails - cp.base_fails as i64;
            self.infeasible |= infeasible;
        }
    }

    /// After the last vertex: the worst violation of contacts whose normal inequality was
    /// left to `min_n` by [`State::add`] (no preload there) — the least y_n if it is
    /// negative (class 0 outranks the friction violations kept in `worst`).
    fn finish(&mut self, p: &Prep) {
        for i in 0..p.k {
            if p.a_sign[i][0] != Ordering::Equal {
                continue;
            }
            if let Some((nn, den, v)) = self.min_n(i) {
                if nn < 0 {
                    let Some(x) = p.ineq[i][0].kn.checked_mul(nn) else {
                        self.overflow = true;
                        return;
                    };
                    self.set_worst(i, (0, x, den, 0, v));
                }
            }
        }
    }

    fn merge(mut self, o: State, p: &Prep) -> State {
        self.count += o.count;
        self.fail_delta += o.fail_delta;
        self.coord = self.coord.merge(o.coord);
        self.contact = self.contact.merge(o.contact);
        self.infeasible |= o.infeasible;
        self.overflow |= o.overflow;
        for i in 0..self.hot.len() {
            if let Some((a, b, w)) = o.min_n(i) {
                let better = match self.min_n(i) {
                    None => true,
                    Some((a2, b2, w2)) => match cmp_frac(a, b, a2, b2) {
                        Ordering::Less => true,
                        Ordering::Equal => cmp_sv(&w, &w2) == Ordering::Less,
                        _ => false,
                    },
                };
                if better {
                    (self.hot[i].min_num, self.hot[i].min_den) = (a, b);
                    self.at[i][AT_MIN] = w;
                }
            }
            if let Some((a, b, w)) = o.max_t(i) {
                let better = match self.max_t(i) {
                    None => true,
                    Some((a2, b2, w2)) => match cmp_frac(a, b, a2, b2) {
                        Ordering::Greater => true,
                        Ordering::Equal => cmp_sv(&w, &w2) == Ordering::Less,
                        _ => false,
                    },
                };
                if better {
                    (self.hot[i].max_num, self.hot[i].max_den) = (a, b);
                    self.at[i][AT_MAX] = w;
                }
            }
            if let Some(c) = o.worst(i) {
                if worst_better(c.0, c.1, c.2, c.3, &c.4, &self.worst(i)) {
                    self.set_worst(i, c);
                }
            }
            for q in 0..3 {
                if let Some((a, b)) = o.ratio[i][q] {
                    let want = if self.ratio[i][q].is_none() {
                        true
                    } else {
                        let (a2, b2) = self.ratio[i][q].unwrap();
                        let c = cmp_frac(a, b, a2, b2);
                        // a > 0 keeps the max of −L/D, a < 0 the min of L/D
                        let positive = p.a_sign[i][q] == Ordering::Greater;
                        (positive && c == Ordering::Greater) || (!positive && c == Ordering::Less)
                    };
                    if want {
                        self.ratio[i][q] = Some((a, b));
                    }
                }
            }
        }
        self
    }
}

/// Is candidate c worse (comes first) than the current worst?
#[inline]
fn worst_better(
    class: u8,
    x: i128,
    den: i128,
    q: u8,
    v: &Sv,
    cur: &Option<(u8, i128, i128, u8, Sv)>,
) -> bool {
    let Some(w) = cur else { return true };
    if class != w.0 {
        return class < w.0;
    }
    match cmp_frac(x, den, w.1, w.2) {
        Ordering::Less => true,
        Ordering::Greater => false,
        Ordering::Equal => match cmp_sv(v, &w.4) {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => q < w.3,
        },
    }
}

fn dense(p: &Prep, v: &Sv) -> Vec<Rational> {
    let mut y = vec![<Rational as OrderedField>::zero(); 2 * p.k];
    for t in 0..v.len as usize {
        let j = v.idx[t] as usize;
        y[j] = BigRational::new(&p.scale[j] * big(v.num[t]), &p.d * big(v.den));
    }
    y
}

/// The sign-off of `s` by the fast path, or `None` when it does not apply (rank < 3, an
/// unbalanced wrench, entries too large, an overflow in a slack): then use [`crate::sign_off`].
pub fn fast_sign_off(s: &Setup<Rational>) -> Option<FastSignoff> {
    fast_sign_off_with(s, FastOptions::default())
}

/// [`fast_sign_off`] computing only what `opts` asks for besides the verdict.
pub fn fast_sign_off_with(s: &Setup<Rational>, opts: FastOptions) -> Option<FastSignoff> {
    if s.grasp.rank() != 3 || s.wrench_vertices.is_empty() || s.contacts() == 0 {
        return None;
    }
    let p = prepare(s)?;
    let k = p.k;
    let mut state = State::new(k);
    let mut degenerate: Vec<DegSet> = Vec::new();
    {
        for r in 0..p.ws.len() {
            let (st, deg) = fold_bases(
                &p,
                r,
                || (State::new(k), DegSet::new()),
                |acc, v| {
                    if v.len < 3 {
                        acc.1.entry(key(v)).or_insert(*v);
                    } else {
                        acc.0.add(&p, v);
                    }
                },
                |mut x, y| {
                    x.0 = x.0.merge(y.0, &p);
                    for (kk, v) in y.1 {
                        x.1.entry(kk).or_insert(v);
                    }
                    x
                },
            );
            state = std::mem::replace(&mut state, State::new(k)).merge(st, &p);
            for v in deg.values() {
                state.add(&p, v);
            }
            degenerate.push(deg);
        }
    }
    state.finish(&p);
    if state.overflow || state.count == 0 {
        return None;
    }
    let f0 = s.preload_or_zero();
    // Extremes, as (value, vertex).
    let mut targets: Vec<Sv> = Vec::new();
    let mut ext_raw: Vec<((Rational, Sv), (Rational, Sv))> = Vec::with_capacity(k);
    let val =
        |j: usize, num: i128, den: i128| BigRational::new(&p.scale[j] * big(num), &p.d * big(den));
    for i in 0..k {
        let (jt, jn) = (2 * i, 2 * i + 1);
        let zn = state.coord.missing(jn as u32);
        let mn = match (state.min_n(i), zn) {
            (Some((a, b, v)), _) if a < 0 => (val(jn, a, b), v),
            (_, Some(z)) => (<Rational as OrderedField>::zero(), z),
            (Some((a, b, v)), None) => (val(jn, a, b), v),
            (None, None) => return None,
        };
        let mt = match state.max_t(i) {
            Some((a, b, v)) => (val(jt, a, b), v),
            None => (<Rational as OrderedField>::zero(), state.coord.g?),
        };
        targets.push(mn.1);
        targets.push(mt.1);
        ext_raw.push((mn, mt));
    }
    // Worst violation per contact: touching vertices vs the preload alone at the first
    // vertex not touching the contact.
    let mut per_raw: Vec<Option<(u8, Rational, u8, Sv)>> = Vec::with_capacity(k);
    for i in 0..k {
        let touch = state
            .worst(i)
            .map(|(c, x, d, q, v)| (c, BigRational::new(big(x), &p.q[i] * big(d)), q, v));
        let alone = state.contact.missing(i as u32).and_then(|z| {
            let mut best: Option<(u8, Rational, u8, Sv)> = None;
            for q in 0..3 {
                if p.a[i][q].is_negative() {
                    let c = if q == 0 { 0 } else { 1 };
                    let cand = (c, p.a[i][q].clone(), q as u8, z);
                    if best
                        .as_ref()
                        .map_or(true, |b| (cand.0, &cand.1) < (b.0, &b.1))
                    {
                        best = Some(cand);
                    }
                }
            }
            best
        });
        let pick = match (touch, alone) {
            (Some(t), Some(a)) => {
                let o = (t.0, &t.1)
                    .cmp(&(a.0, &a.1))
                    .then_with(|| cmp_sv(&t.3, &a.3))
                    .then(t.2.cmp(&a.2));
                Some(if o == Ordering::Greater { a } else { t })
            }
            (t, a) => t.or(a),
        };
        if let Some(x) = &pick {
            targets.push(x.3);
        }
        per_raw.push(pick);
    }
    targets.sort_by(cmp_sv);
    targets.dedup_by(|a, b| cmp_sv(a, b) == Ordering::Equal);
    let pos = |v: &Sv| {
        targets
            .binary_search_by(|t| cmp_sv(t, v))
            .expect("a target")
    };
    let vertices: Vec<Vertex<Rational>> = targets
        .iter()
        .map(|v| Vertex {
            wrench_vertex: v.r as usize,
            basis: v.idx[..v.len as usize]
                .iter()
                .map(|&j| j as usize)
                .collect(),
            y: dense(&p, v),
        })
        .collect();
    let extremes: Vec<Extremes<Rational>> = ext_raw
        .into_iter()
        .map(|((mn, vn), (mt, vt))| Extremes {
            min_normal: mn,
            min_normal_at: pos(&vn),
            max_tangential: mt,
            max_tangential_at: pos(&vt),
        })
        .collect();
    let per_contact: Vec<Option<Violation<Rational>>> = per_raw
        .into_iter()
        .enumerate()
        .map(|(i, x)| {
            x.map(|(_, slack, q, v)| {
                let vi = pos(&v);
                let y = &vertices[vi].y;
                Violation {
                    vertex: vi,
                    contact: i,
                    inequality: Inequality::ALL[q as usize],
                    slack,
                    force: [
                        f0[i][0].clone() + &y[2 * i],
                        f0[i][1].clone() + &y[2 * i + 1],
                    ],
                }
            })
        })
        .collect();
    // The overall worst, exactly as `evaluate` picks it.
    let mut worst: Option<Violation<Rational>> = None;
    for v in per_contact.iter().flatten() {
        let better = match &worst {
            None => true,
            Some(w) => {
                let sep = |x: Inequality| x == Inequality::Normal;
                let precedes = match (sep(v.inequality), sep(w.inequality)) {
                    (true, false) => true,
                    (false, true) => false,
                    _ => v.slack < w.slack,
                };
                precedes
                    || (v.inequality == w.inequality && v.slack == w.slack && v.vertex < w.vertex)
            }
        };
        if better {
            worst = Some(v.clone());
        }
    }
    let base: i64 = p.base_fails.iter().map(|&x| x as i64).sum();
    let violations = (state.count as i64 * base + state.fail_delta) as usize;
    let evaluation = Evaluation {
        worst,
        per_contact,
        violations,
    };
    // Preload scale.
    let preload_scale = if state.infeasible {
        None
    } else {
        let mut lower = <Rational as OrderedField>::zero();
        let mut upper: Option<Rational> = None;
        for i in 0..k {
            let untouched = state.contact.missing(i as u32).is_some();
            for q in 0..3 {
                let a = &p.a[i][q];
                let denom = |d: i128| BigRational::from_integer(&p.q[i] * big(d)) * a.abs();
                match a.sign() {
                    Ordering::Equal => {}
                    Ordering::Greater => {
                        if let Some((x, d)) = state.ratio[i][q] {
                            let r = BigRational::from_integer(big(x)) / denom(d);
                            if r > lower {
                                lower = r;
                            }
                        }
                    }
                    Ordering::Less => {
                        let mut cands = Vec::new();
                        if let Some((x, d)) = state.ratio[i][q] {
                            cands.push(BigRational::from_integer(big(x)) / denom(d));
                        }
                        if untouched {
                            cands.push(<Rational as OrderedField>::zero());
                        }
                        for r in cands {
                            if !matches!(&upper, Some(u) if *u <= r) {
                                upper = Some(r);
                            }
                        }
                    }
                }
            }
        }
        match upper {
            Some(u) if u < lower => None,
            greatest => Some(PreloadScale {
                least: lower,
                greatest,
            }),
        }
    };
    let lemma = lemma_5_1(&extremes, &s.friction, s.preload.as_deref());
    // The witness (one LP and a sweep, sequential) and the positions (a second enumeration,
    // itself parallel) are independent: run side by side.
    let witness = || {
        evaluation.worst.as_ref().filter(|_| opts.witness).map(|v| {
            let vx = &vertices[v.vertex];
            crate::witness::stiffness_witness(&s.grasp, &vx.y, &s.wrench_vertices[vx.wrench_vertex])
        })
    };
    // Positions in the full list: count the vertices before each target.
    let positions = || {
        let mut before = vec![0usize; targets.len() + 1];
        if opts.positions {
            for r in 0..p.ws.len() {
                let counts = count_before(&p, r, &targets);
                for (a, b) in before.iter_mut().zip(counts) {
                    *a += b;
                }
                for v in degenerate[r].values() {
                    before[targets.partition_point(|t| cmp_sv(t, v) != Ordering::Greater)] += 1;
                }
            }
        }
        before
    };
    let (stiffness_witness, before) = rayon::join(witness, positions);
    // before[t] counts vertices v with targets[t-1] < v <= ... ; a vertex equal to a target
    // goes after it, so the number of vertices before target t is Σ_{u ≤ t} before[u].
    let mut index = Vec::with_capacity(targets.len());
    let mut acc = 0;
    for b in before.iter().take(targets.len()) {
        acc += b;
        index.push(acc);
    }
    Some(FastSignoff {
        signoff: Signoff {
            vertices,
            extremes,
            evaluation,
            preload_scale,
            lemma_5_1: lemma,
            stiffness_witness,
        },
        index,
        vertex_count: state.count,
    })
}

/// Counts and extremes of P̄(w) for `bound --summary`: the number of vertices (distinct
/// basic solutions, MATH.md fact 3) and, per coordinate, the least and greatest value over
/// them — over P̄(w) itself, since a linear function on a bounded union of polytopes whose
/// vertices are basic solutions attains its extremes at one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BoundSummary {
    pub vertex_count: usize,
    pub min: Vec<Rational>,
    pub max: Vec<Rational>,
}

/// Running state of [`bound_summary`]: per coordinate the extremes over the solutions with
/// it in their support, and how many solutions (with repeats) have it there.
#[derive(Clone)]
struct Extent {
    produced: u64,
    nondegenerate: usize,
    with: Vec<u64>,
    min: Vec<Option<(i128, i128)>>,
    max: Vec<Option<(i128, i128)>>,
    degenerate: HashMap<(u32, u8, [u32; 3], [(i128, i128); 3]), ()>,
}

impl Extent {
    fn new(n: usize) -> Self {
        Extent {
            produced: 0,
            nondegenerate: 0,
            with: vec![0; n],
            min: vec![None; n],
            max: vec![None; n],
            degenerate: HashMap::new(),
        }
    }

    fn add(&mut self, v: Sv) {
        self.produced += 1;
        if v.len < 3 {
            self.degenerate.insert(key(&v), ());
        } else {
            self.nondegenerate += 1;
        }
        for t in 0..v.len as usize {
            let j = v.idx[t] as usize;
            self.with[j] += 1;
            let x = (v.num[t], v.den);
            self.fold(j, x);
        }
    }

    fn fold(&mut self, j: usize, x: (i128, i128)) {
        if self.min[j].map_or(true, |m| cmp_frac(x.0, x.1, m.0, m.1) == Ordering::Less) {
            self.min[j] = Some(x);
        }
        if self.max[j].map_or(true, |m| cmp_frac(x.0, x.1, m.0, m.1) == Ordering::Greater) {
            self.max[j] = Some(x);
        }
    }

    fn merge(mut self, o: Extent) -> Extent {
        self.produced += o.produced;
        self.nondegenerate += o.nondegenerate;
        for j in 0..self.with.len() {
            self.with[j] += o.with[j];
            for x in [o.min[j], o.max[j]].into_iter().flatten() {
                self.fold(j, x);
            }
        }
        self.degenerate.extend(o.degenerate);
        self
    }
}

/// [`BoundSummary`] by the streaming integer path (every basis once, no vertex list), or
/// `None` when it does not apply (rank < 3, w not balanced by Ḡ, entries too large).
pub fn bound_summary(
    g: &polybound_geometry::GraspMatrix<Rational>,
    w: &[Rational; 3],
) -> Option<BoundSummary> {
    if g.rank() != 3 || g.dim() == 0 || g.dim() % 2 != 0 {
        return None;
    }
    let k = g.dim() / 2;
    let setup = Setup {
        grasp: g.clone(),
        friction: vec![<Rational as OrderedField>::one(); k],
        preload: None,
        wrench_vertices: vec![w.clone()],
    };
    let p = prepare(&setup)?;
    let n = p.cols.len();
    let e = fold_bases(
        &p,
        0,
        || Extent::new(n),
        |acc, v| acc.add(*v),
        Extent::merge,
    );
    let count = e.nondegenerate + e.degenerate.len();
    if count == 0 {
        return None;
    }
    let zero = <Rational as OrderedField>::zero();
    let val = |j: usize, x: (i128, i128)| BigRational::new(&p.scale[j] * big(x.0), &p.d * big(x.1));
    let mut min = Vec::with_capacity(n);
    let mut max = Vec::with_capacity(n);
    for j in 0..n {
        // Some solution without j in its support has y_j = 0.
        let zero_seen = e.with[j] < e.produced;
        let lo = e.min[j].map(|x| val(j, x));
        let hi = e.max[j].map(|x| val(j, x));
        let pick = |v: Option<Rational>, better: Ordering| match v {
            Some(v) if !zero_seen || v.cmp(&zero) == better => v,
            _ => zero.clone(),
        };
        min.push(pick(lo, Ordering::Less));
        max.push(pick(hi, Ordering::Greater));
    }
    Some(BoundSummary {
        vertex_count: count,
        min,
        max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values near every limit the fast paths switch on (2⁶³, 2⁶⁴, 2¹²⁶), small ones, and
    /// pseudo-random ones of every bit size up to 126.
    fn samples() -> Vec<i128> {
        let mut v: Vec<i128> = vec![0, 1, 2, 3, 7, (1 << 62) - 1, 1 << 62];
        for e in [31u32, 62, 63, 64, 65, 100, 122, 123, 125, 126] {
            let x = 1i128 << e;
            v.extend([x - 1, x, x + 1]);
        }
        let mut z: u64 = 0x2545_f491_4f6c_dd1d;
        for bits in 1..=126u32 {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            let hi = z as u128 | ((z.rotate_left(29) as u128) << 64);
            v.push((hi >> (128 - bits)) as i128);
        }
        let neg: Vec<i128> = v.iter().map(|x| -x).collect();
        v.extend(neg);
        v
    }

    #[test]
    fn mul_wide_equals_bigint() {
        let s = samples();
        for &a in &s {
            for &b in s.iter().step_by(3) {
                let (a, b) = (a.unsigned_abs(), b.unsigned_abs());
                let (hi, lo) = mul_wide(a, b);
                let got = (BigInt::from(hi) << 128) + BigInt::from(lo);
                assert_eq!(got, BigInt::from(a) * BigInt::from(b), "{a} * {b}");
            }
        }
    }

    /// Every path of `cmp_frac` (64-bit products, 256-bit products, signs) against the
    /// comparison of BigInt cross products, including equal fractions (ties).
    #[test]
    fn cmp_frac_equals_bigint_cross_multiplication() {
        let s = samples();
        let dens: Vec<i128> = s.iter().filter(|&&d| d > 0).copied().step_by(2).collect();
        let mut ties = 0;
        for &n1 in s.iter().step_by(2) {
            for &d1 in &dens {
                for (n2, d2) in [(n1, d1), (n1 / 2, (d1 / 2).max(1)), (n1 - 1, d1), (3, 5)] {
                    for &(x, dx, y, dy) in &[(n1, d1, n2, d2), (n2, d2, n1, d1)] {
                        let want = (BigInt::from(x) * BigInt::from(dy))
                            .cmp(&(BigInt::from(y) * BigInt::from(dx)));
                        assert_eq!(cmp_frac(x, dx, y, dy), want, "{x}/{dx} vs {y}/{dy}");
                        assert_eq!(cmp_frac_wide(x, dx, y, dy), want, "{x}/{dx} vs {y}/{dy}");
                        ties += (want == Ordering::Equal) as usize;
                    }
                }
            }
        }
        assert!(ties > 1000, "only {ties} ties");
    }

    /// The Hadamard bound of `vb_bound` holds for every basis of a few small systems with
    /// large entries (brute force over all bases).
    #[test]
    fn vb_bound_bounds_every_determinant() {
        let cols: Vec<[i128; 3]> = vec![
            [(1 << 40) - 1, -(1 << 39), 12345],
            [-(1 << 40) + 3, 1 << 40, -(1 << 38)],
            [7, (1 << 40) - 5, (1 << 40) - 1],
            [1 << 40, 1 << 40, -(1 << 40)],
            [-3, 5, (1 << 40) - 9],
        ];
        let ws = vec![[(1 << 40) - 1, -(1 << 40) + 1, 1 << 39]];
        let vb = vb_bound(&cols, &ws);
        let det = |a: &[i128; 3], b: &[i128; 3], c: &[i128; 3]| {
            let ab = cross(&b.map(|x| x), c);
            BigInt::from(a[0]) * ab[0] + BigInt::from(a[1]) * ab[1] + BigInt::from(a[2]) * ab[2]
        };
        let mw = ws[0].map(|x| -x);
        let mut seen = 0;
        for a in 0..cols.len() {
            for b in a + 1..cols.len() {
                for c in b + 1..cols.len() {
                    for d in [
                        det(&cols[a], &cols[b], &cols[c]),
                        det(&mw, &cols[b], &cols[c]),
                        det(&cols[a], &mw, &cols[c]),
                        det(&cols[a], &cols[b], &mw),
                    ] {
                        assert!(d.bits() as u32 <= vb, "{d} has more than {vb} bits");
                        seen += 1;
                    }
                }
            }
        }
        assert_eq!(seen, 40);
        assert!(vb >= 120 && vb <= 123, "vb = {vb}");
    }
}
