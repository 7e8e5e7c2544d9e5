//! The streaming, integer fast path of [`crate::sign_off`] for rational files: the same
//! extremes, verdict, violation count and preload scale, without a stored vertex list.
//!
//! Exactness: each column of Ḡ is multiplied by a positive integer s_j and the wrench
//! vertices by a common positive integer d so that every entry is an integer of at most
//! [`MAX_ENTRY_BITS`] bits (otherwise [`fast_sign_off`] returns `None` and the caller uses
//! the generic route). Then Cramer's rule on a basis B gives y_j = s_j N_j / (d D) with
//! integer determinants |N_j|, |D| < 2¹²³: exact in `i128` without overflow checks. Every
//! comparison of two such values is a comparison of fractions N/D (the factor s_j/d is common
//! to a coordinate) by cross multiplication, in `i128` when it fits and in `BigInt`
//! otherwise. Slacks and preload-scale ratios use checked `i128` arithmetic; an overflow
//! there abandons the fast path (`None`). No floating point.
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
/// s_j num_j / (d den) with den > 0.
#[derive(Clone, Copy, Debug)]
struct Sv {
    r: u32,
    len: u8,
    idx: [u32; 3],
    num: [i128; 3],
    den: i128,
}

impl Sv {
    fn get(&self, j: u32) -> i128 {
        for t in 0..self.len as usize {
            if self.idx[t] == j {
                return self.num[t];
            }
        }
        0
    }
}

fn big(v: i128) -> BigInt {
    BigInt::from(v)
}

/// Bits of |x|.
#[inline]
fn bits(x: i128) -> u32 {
    128 - x.unsigned_abs().leading_zeros()
}

/// n1/d1 vs n2/d2 with d1, d2 > 0.
#[inline]
fn cmp_frac(n1: i128, d1: i128, n2: i128, d2: i128) -> Ordering {
    if d1 == d2 {
        return n1.cmp(&n2);
    }
    let (s1, s2) = (n1.signum(), n2.signum());
    if s1 != s2 {
        return s1.cmp(&s2);
    }
    if bits(n1) + bits(d2) <= 126 && bits(n2) + bits(d1) <= 126 {
        return (n1 * d2).cmp(&(n2 * d1));
    }
    (big(n1) * big(d2)).cmp(&(big(n2) * big(d1)))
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
#[derive(Clone, Copy, Debug, Default)]
struct Excluding {
    contact: bool,
    g: Option<Sv>,
    ex: [(u32, Option<Sv>); 3],
    n: usize,
}

impl Excluding {
    fn empty(contact: bool) -> Self {
        Excluding {
            contact,
            ..Default::default()
        }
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
        }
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
            };
            return;
        }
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
            }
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
        }
    }
}

/// Per (contact, inequality) integer data: slack·Q_i·D = p·D + kn·N_n + kt·N_t.
#[derive(Clone, Copy, Debug)]
struct Ineq {
    p: i128,
    kn: i128,
    kt: i128,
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
            bits: 0,
        }; 3];
        for t in 0..3 {
            let p = a[t].numer() * (&l / a[t].denom()) * &d * &mq;
            let (p, kn, kt) = (fits(&p)?, fits(&(&l * &cs[t].0))?, fits(&(&l * &cs[t].1))?);
            row[t] = Ineq {
                p,
                kn,
                kt,
                bits: bits(p).max(bits(kn)).max(bits(kt)),
            };
        }
        ineq.push(row);
        q.push(&d * &mq * &l);
        a_sign.push([a[0].sign(), a[1].sign(), a[2].sign()]);
        base_fails.push(a.iter().filter(|x| x.is_negative()).count() as u8);
        a_all.push(a);
    }
    Some(Prep {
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
    })
}

/// u × v in i128 (entries are bit-bounded by `prepare`, so this cannot overflow).
fn cross(u: &[i128; 3], v: &[i128; 3]) -> [i128; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

/// u · v in i128 (bit-bounded as for [`cross`]).
fn dot(u: &[i128; 3], v: &[i128; 3]) -> i128 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// Every basic solution of wrench vertex r (rank 3), folded with rayon.
fn fold_bases<A: Send>(
    p: &Prep,
    r: usize,
    init: impl Fn() -> A + Sync + Send,
    step: impl Fn(&mut A, Sv) + Sync + Send,
    merge: impl Fn(A, A) -> A + Sync + Send,
) -> A {
    let n = p.cols.len();
    let g = &p.cols;
    let mw = p.ws[r].map(|x| -x);
    // x[c] = −w × ḡ_c, once per wrench vertex (shared by every basis through c)
    let x: Vec<[i128; 3]> = g.iter().map(|c| cross(&mw, c)).collect();
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(&init, |mut acc, b| {
            for c in b + 1..n {
                let cbc = cross(&g[b], &g[c]);
                if cbc == [0, 0, 0] {
                    continue;
                }
                let na = dot(&mw, &cbc);
                for a in 0..b {
                    let dd = dot(&g[a], &cbc);
                    if dd == 0 {
                        continue;
                    }
                    let nb = dot(&g[a], &x[c]);
                    let nc = -dot(&g[a], &x[b]);
                    let (sg, den) = if dd < 0 { (-1, -dd) } else { (1, dd) };
                    let mut v = Sv {
                        r: r as u32,
                        len: 0,
                        idx: [0; 3],
                        num: [0; 3],
                        den,
                    };
                    for (j, nj) in [(a, na), (b, nb), (c, nc)] {
                        if nj != 0 {
                            v.idx[v.len as usize] = j as u32;
                            v.num[v.len as usize] = sg * nj;
                            v.len += 1;
                        }
                    }
                    step(&mut acc, v);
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
    let n = p.cols.len();
    let key = |t: &Sv| (t.r as usize, bucket(t, n));
    // below[c]: targets in an earlier bucket, so targets[below[c]..below[c + 1]] are those
    // in bucket c.
    let below: Vec<usize> = (0..=2 * n + 1)
        .map(|c| targets.partition_point(|t| key(t) < (r, c)))
        .collect();
    let g = &p.cols;
    let mw = p.ws[r].map(|x| -x);
    // x[c] = −w × ḡ_c, once per wrench vertex (shared by every basis through c)
    let x: Vec<[i128; 3]> = g.iter().map(|c| cross(&mw, c)).collect();
    let init = || vec![0usize; targets.len() + 1];
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(init, |mut acc, b| {
            for c in b + 1..n {
                let cbc = cross(&g[b], &g[c]);
                if cbc == [0, 0, 0] {
                    continue;
                }
                let na = dot(&mw, &cbc);
                if na == 0 {
                    // Every solution on this (b, c) is degenerate: counted from the set.
                    continue;
                }
                for a in 0..b {
                    let dd = dot(&g[a], &cbc);
                    if dd == 0 {
                        continue;
                    }
                    let nb = dot(&g[a], &x[c]);
                    let nc = -dot(&g[a], &x[b]);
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
                    let sg = if dd < 0 { -1 } else { 1 };
                    let v = Sv {
                        r: r as u32,
                        len: 3,
                        idx: [a as u32, b as u32, c as u32],
                        num: [sg * na, sg * nb, sg * nc],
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

/// The running results over the vertices seen so far.
#[derive(Clone, Debug)]
struct State {
    count: usize,
    /// Σ over vertices of (failing triples − failing triples at f0 alone) on touched contacts.
    fail_delta: i64,
    coord: Excluding,
    contact: Excluding,
    /// (num, den, vertex) of the least nonzero y_n per contact.
    min_n: Vec<Option<(i128, i128, Sv)>>,
    /// (|num|, den, vertex) of the greatest nonzero |y_t| per contact.
    max_t: Vec<Option<(i128, i128, Sv)>>,
    /// Worst violation from a touching vertex per contact: (separation? 0 : 1, X, D, q, vertex).
    worst: Vec<Option<(u8, i128, i128, u8, Sv)>>,
    /// Per (contact, inequality): max of −L/D (a > 0) or min of L/D (a < 0), L = kn N_n + kt N_t.
    ratio: Vec<[Option<(i128, i128)>; 3]>,
    infeasible: bool,
    overflow: bool,
}

impl State {
    fn new(k: usize) -> Self {
        State {
            count: 0,
            fail_delta: 0,
            coord: Excluding::empty(false),
            contact: Excluding::empty(true),
            min_n: vec![None; k],
            max_t: vec![None; k],
            worst: vec![None; k],
            ratio: vec![[None; 3]; k],
            infeasible: false,
            overflow: false,
        }
    }

    fn add(&mut self, p: &Prep, v: Sv) {
        self.count += 1;
        self.coord.insert(&v);
        self.contact.insert(&v);
        let mut done = [u32::MAX; 3];
        for t in 0..v.len as usize {
            let j = v.idx[t];
            let i = j / 2;
            if done.contains(&i) {
                continue;
            }
            done[t] = i;
            let iu = i as usize;
            let (nt, nn) = (v.get(2 * i), v.get(2 * i + 1));
            if nn != 0 {
                let better = match &self.min_n[iu] {
                    None => true,
                    Some((a, b, w)) => match cmp_frac(nn, v.den, *a, *b) {
                        Ordering::Less => true,
                        Ordering::Equal => cmp_sv(&v, w) == Ordering::Less,
                        Ordering::Greater => false,
                    },
                };
                if better {
                    self.min_n[iu] = Some((nn, v.den, v));
                }
            }
            if nt != 0 {
                let better = match &self.max_t[iu] {
                    None => true,
                    Some((a, b, w)) => match cmp_frac(nt.abs(), v.den, *a, *b) {
                        Ordering::Greater => true,
                        Ordering::Equal => cmp_sv(&v, w) == Ordering::Less,
                        Ordering::Less => false,
                    },
                };
                if better {
                    self.max_t[iu] = Some((nt.abs(), v.den, v));
                }
            }
            let mut fails = 0i64;
            let vb = bits(nn).max(bits(nt)).max(bits(v.den));
            for (qi, c) in p.ineq[iu].iter().enumerate() {
                // |kn·nn + kt·nt + p·den| < 3·2^(cb+vb) ≤ 2^126: no overflow possible.
                let (l, x) = if c.bits + vb <= 124 {
                    let l = c.kn * nn + c.kt * nt;
                    (l, c.p * v.den + l)
                } else {
                    let l =
                        c.kn.checked_mul(nn)
                            .and_then(|x| c.kt.checked_mul(nt).and_then(|y| x.checked_add(y)));
                    let x = l.and_then(|l| c.p.checked_mul(v.den).and_then(|pd| pd.checked_add(l)));
                    let (Some(l), Some(x)) = (l, x) else {
                        self.overflow = true;
                        return;
                    };
                    (l, x)
                };
                // preload scale
                match p.a_sign[iu][qi] {
                    Ordering::Equal => {
                        if l < 0 {
                            self.infeasible = true;
                        }
                    }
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
                if x < 0 {
                    fails += 1;
                    let class = if qi == 0 { 0u8 } else { 1 };
                    let cand = (class, x, v.den, qi as u8, v);
                    if worst_better(&cand, &self.worst[iu]) {
                        self.worst[iu] = Some(cand);
                    }
                }
            }
            self.fail_delta += fails - p.base_fails[iu] as i64;
        }
    }

    fn merge(mut self, o: State, p: &Prep) -> State {
        self.count += o.count;
        self.fail_delta += o.fail_delta;
        self.coord = self.coord.merge(o.coord);
        self.contact = self.contact.merge(o.contact);
        self.infeasible |= o.infeasible;
        self.overflow |= o.overflow;
        for i in 0..self.min_n.len() {
            if let Some((a, b, w)) = o.min_n[i] {
                let better = match &self.min_n[i] {
                    None => true,
                    Some((a2, b2, w2)) => match cmp_frac(a, b, *a2, *b2) {
                        Ordering::Less => true,
                        Ordering::Equal => cmp_sv(&w, w2) == Ordering::Less,
                        _ => false,
                    },
                };
                if better {
                    self.min_n[i] = o.min_n[i];
                }
            }
            if let Some((a, b, w)) = o.max_t[i] {
                let better = match &self.max_t[i] {
                    None => true,
                    Some((a2, b2, w2)) => match cmp_frac(a, b, *a2, *b2) {
                        Ordering::Greater => true,
                        Ordering::Equal => cmp_sv(&w, w2) == Ordering::Less,
                        _ => false,
                    },
                };
                if better {
                    self.max_t[i] = o.max_t[i];
                }
            }
            if let Some(c) = o.worst[i] {
                if worst_better(&c, &self.worst[i]) {
                    self.worst[i] = Some(c);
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
fn worst_better(c: &(u8, i128, i128, u8, Sv), cur: &Option<(u8, i128, i128, u8, Sv)>) -> bool {
    let Some(w) = cur else { return true };
    if c.0 != w.0 {
        return c.0 < w.0;
    }
    match cmp_frac(c.1, c.2, w.1, w.2) {
        Ordering::Less => true,
        Ordering::Greater => false,
        Ordering::Equal => match cmp_sv(&c.4, &w.4) {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => c.3 < w.3,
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
                        acc.1.entry(key(&v)).or_insert(v);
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
                state.add(&p, *v);
            }
            degenerate.push(deg);
        }
    }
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
        let mn = match (state.min_n[i], zn) {
            (Some((a, b, v)), _) if a < 0 => (val(jn, a, b), v),
            (_, Some(z)) => (<Rational as OrderedField>::zero(), z),
            (Some((a, b, v)), None) => (val(jn, a, b), v),
            (None, None) => return None,
        };
        let mt = match state.max_t[i] {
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
        let touch = state.worst[i]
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
    let stiffness_witness = evaluation.worst.as_ref().filter(|_| opts.witness).map(|v| {
        let vx = &vertices[v.vertex];
        crate::witness::stiffness_witness(&s.grasp, &vx.y, &s.wrench_vertices[vx.wrench_vertex])
    });
    // Positions in the full list: count the vertices before each target.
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
    let e = fold_bases(&p, 0, || Extent::new(n), |acc, v| acc.add(v), Extent::merge);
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
