//! The streaming fast path of [`crate::signoff::sign_off`]: the same report, bit for bit,
//! without a stored vertex list — or `None` where it cannot prove that, and then the caller
//! runs the materialised route.
//!
//! This is the f64 mirror of the exact streaming sign-off (`polybound_signoff::stream`). A basic solution has at most three
//! nonzero coordinates, so it is kept as its support and values (`Sv`, `Copy`, a few dozen
//! bytes) and folded into running per-contact state as it is produced; nothing of size
//! C(2k, 3) × 2k is ever held.
//!
//! # Same arithmetic
//!
//! Each basic solution is computed with the operations of `basis::basic_solutions`, in the
//! same order (Cramer's rule as dot products with cross products, the same determinant test,
//! residual test and zero snap ζ(ŷ) = ε·max(1, |ŷ|∞)); only the cross products ĝ_j × ĝ_l,
//! −ŵ × ĝ_l and ĝ_j × (−ŵ) are computed once and shared, which gives the same bits. Engine
//! values go to user units with the same `ŷ_j · (s_w / c_j) + 0` of `Prepared::to_user_units`.
//! Every later decision (extremes, slacks against τ, ratios) is then the materialised
//! route's comparison on the same doubles.
//!
//! # Which basic solutions the merge joins (no window but one)
//!
//! The materialised route merges solutions within max(ζ(p), ζ(q)) of each other in every
//! coordinate (`signoff::merge_with_bases`). The fast path **declines if some nonzero (snapped)
//! coordinate of some solution is at most 2ζ of its solution** (the near-zero window). Outside
//! it, two solutions with different supports are never merged: take j in one support and
//! not the other, say p_j ≠ 0 = q_j; if ζ(q) ≤ 2ζ(p) then |p_j − q_j| = |p_j| > 2ζ(p) ≥
//! max(ζ(p), ζ(q)); if ζ(q) > 2ζ(p) then |q|∞ > 2·max(1, |p|∞) and at q's largest coordinate
//! m, |q_m − p_m| > |q|∞/2 > ε|q|∞ = ζ(q) (for ε ≤ 1/4; a larger ε declines). Hence
//! - a nondegenerate solution (three nonzeros: its support is its basis, so no other
//!   solution shares it) is a vertex of its own, with its own basis;
//! - degenerate solutions (fewer nonzeros) merge only with solutions of the same support and
//!   wrench vertex. They are collected (bit-identical copies once, with the least basis) and
//!   each group is merged by the materialised rule itself: lexicographic order, ties in
//!   enumeration order, p joins the latest kept q within max(ζ(p), ζ(q)) with q₁ ≥ p₁ − ω
//!   (ω the largest ζ of all solutions, computed as the route computes it), a cluster keeps
//!   its first value and its least basis. Bit-identical copies always join the same cluster
//!   (they are adjacent in that order), so keeping one of them with the least basis changes
//!   nothing.
//!
//! So the vertex set, every value and every basis are the materialised route's. The list
//! order (wrench vertex, then lexicographic by engine value, exact `total_cmp`) is a total
//! order on these sparse values (`cmp_sv`); no vertex equals another.
//!
//! # The other windows
//!
//! - **Worst violation per contact.** The route scans the list and lets a candidate displace
//!   the current worst only if its slack is smaller by more than τ_i (separations first):
//!   order-dependent when slacks lie within τ_i. Per contact and class the fast path keeps
//!   the 16 least distinct slack values, each with its first candidate in scan order (list
//!   order, then inequality order) (`Low`). If the t least values v₁ < … < v_t lie within
//!   τ_i of each other (v₁ ≥ v_t − τ_i) and v_t < v_{t+1} − τ_i for some t, the route ends
//!   with the first candidate among those t values, whatever the order of the others (the
//!   first of them to arrive displaces any greater candidate, and none displaces it).
//!   **Otherwise the fast path declines.** Grids, whose exactly equal slacks arrive as
//!   values a few ulps apart, are the common case of t > 1. The choice among contacts is the
//!   route's own loop on these per-contact results.
//! - **Preload scale.** The route returns `Err` on a non-finite ratio and `Ok(None)` on an
//!   infeasible zero-preload inequality, whichever comes first in the list: the fast path
//!   **declines on any non-finite ratio**, and the rest (max, min, flags) is order-free.
//! - **Underflow.** A nonzero engine value whose user value is 0 (or not finite) declines:
//!   "touching a coordinate" must mean the same in both units (and the route errs on
//!   overflow).
//! - rank 2, a tolerance ε > 1/4: decline.
//!
//! Extremes need no window: min/max with "first in list order" on ties are order-free on
//! the same doubles; coordinates a vertex does not touch are 0 there, and the first vertex
//! missing a coordinate (or contact) is kept in O(1) space by `Excluding`. τ_i comes from
//! `SlackTolerances::new` on the one vertex attaining the load scale (a max, the same).
//! Errors the route would give first (validation, an unbalanced wrench vertex before any
//! declined one, no basic solution at all, a simplex failure of the witness) are returned
//! as the same `Err`.
//!
//! # Work
//!
//! Three enumerations of the C(2k, 3) bases per wrench vertex (split over threads with rayon):
//! (1) the load scale, the declines and the degenerate set; (2) extremes, verdict, counts,
//! preload scale, once τ is known; (3) the 1-based positions of the ≤ 3k named vertices,
//! each solution placed among them by its bucket (O(1) when the bucket names none, else a
//! binary search). O(1) amortised work per basis and per pass (a violation costs at most
//! O(`LOW`) when it is among the least slacks so far), O(k) state per thread besides the
//! degenerate set; the stiffness witness is the route's own (topes, O(k³)), and the
//! degenerate clusters cost O(g²) per group of g distinct values. The declines only make
//! the fast path answer less often: `crates/crosscheck/tests/float_signoff_fast.rs` compares both routes.
//!
//! Why one file: not yet split. Its private types (`Sv`, `Excluding`, `Scan`, `Low`, `State`)
//! exist only for the entry points (`fast_sign_off`, `fast_sign_off_with`), and the argument
//! above is about all of them together; candidates are the seams of the exact stream it
//! mirrors (`polybound_signoff::stream`): `Excluding` (cf. `excluding.rs`), `Low` and `State`
//! (cf. `state.rs`), `count_before` (cf. `positions.rs`).

use crate::prepare::Prepared;
use crate::signoff::{
    self as fs, FloatEvaluation, FloatExtremes, FloatPreloadScale, FloatSetup, FloatSignoff,
    FloatVertex, FloatViolation, Inequality, SignoffError, SlackTolerances,
};
use crate::vec3::{cross, dot, norm, scale, V3};
use crate::{prepare_balanced, FloatError, Tolerances};
use rayon::prelude::*;
use std::cmp::Ordering;
use std::collections::HashMap;

/// A sign-off from the fast path: `signoff.vertices` holds only the vertices the results
/// name (in list order, so indices compare as in the full list); `index[i]` is the 0-based
/// position of `signoff.vertices[i]` in the full list of `vertex_count` vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct FastFloatSignoff {
    pub signoff: FloatSignoff,
    pub index: Vec<usize>,
    pub vertex_count: usize,
}

/// A basic solution: wrench vertex, support (ascending, nonzero entries only) with engine
/// values `val` and user values `user`; `basis` the (least) basis producing it; `ord` =
/// r·2³² + [`bucket`], a coarsening of [`cmp_sv`].
#[derive(Clone, Copy, Debug)]
struct Sv {
    r: u32,
    len: u8,
    idx: [u32; 3],
    val: [f64; 3],
    user: [f64; 3],
    basis: [u32; 3],
    ord: u64,
}

/// The list order: wrench vertex, then lexicographic on the dense engine values (absent =
/// +0; no −0 or NaN reaches here).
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
            p += 1;
            q += 1;
            u.val[p - 1].total_cmp(&v.val[q - 1])
        } else if ju < jv {
            p += 1;
            u.val[p - 1].total_cmp(&0.0)
        } else {
            q += 1;
            0.0f64.total_cmp(&v.val[q - 1])
        };
        if o != Ordering::Equal {
            return o;
        }
    }
    Ordering::Equal
}

/// The bucket of a vertex among the n coordinates: with a the first index of its support,
/// `a` if ŷ_a < 0, `2n − a` if ŷ_a > 0, `n` for y = 0. Vertices in a smaller bucket come
/// first in the list order.
fn bucket(len: u8, idx0: u32, val0: f64, n: usize) -> usize {
    match len {
        0 => n,
        _ if val0 < 0.0 => idx0 as usize,
        _ => 2 * n - idx0 as usize,
    }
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
/// Keys are coordinates or, with `contact`, contacts. `limit` (the greatest `ord` among g
/// and the ex entries, `u64::MAX` while one is missing) rejects most vertices with one
/// integer comparison. (The structure of the exact stream's `Excluding`.)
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
    fn build(contact: bool, g: Sv, missing: impl Fn(u32) -> Option<Sv>) -> Self {
        let (keys, n) = Self::keys(&g, contact);
        let mut ex = [(0u32, None); 3];
        for t in 0..n {
            ex[t] = (keys[t], missing(keys[t]));
        }
        Excluding {
            contact,
            g: Some(g),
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
    fn insert(&mut self, v: &Sv) {
        if v.ord > self.limit {
            return;
        }
        let Some(g) = self.g else {
            *self = Excluding::build(self.contact, *v, |_| None);
            return;
        };
        if cmp_sv(v, &g) == Ordering::Less {
            let old = *self;
            *self = Excluding::build(self.contact, *v, |j| old.missing(j));
            return;
        }
        let (vk, vn) = Self::keys(v, self.contact);
        let mut changed = false;
        for t in 0..self.n {
            let (j, cur) = self.ex[t];
            if vk[..vn].contains(&j) {
                continue;
            }
            if cur.is_none_or(|c| cmp_sv(v, &c) == Ordering::Less) {
                self.ex[t].1 = Some(*v);
                changed = true;
            }
        }
        if changed {
            *self = self.with_limit();
        }
    }
    fn merge(self, o: Excluding) -> Excluding {
        match min_sv(self.g, o.g) {
            None => Excluding::empty(self.contact),
            Some(g) => Excluding::build(self.contact, g, |j| min_sv(self.missing(j), o.missing(j))),
        }
    }
}

/// One wrench vertex in engine units, with the shared cross products of the basis loop.
struct Wrench {
    prep: Prepared,
    /// −ŵ, as `scale(w, −1)` in `basis::solve_triple`.
    rhs: V3,
    /// −ŵ × ĝ_l per column (`det3(a, rhs, c)` = a · (rhs × c)).
    rhs_x: Vec<V3>,
    /// ĝ_j × (−ŵ) per column (`det3(a, b, rhs)` = a · (b × rhs)).
    x_rhs: Vec<V3>,
    /// s_w / c_j per coordinate (`to_user_units`).
    factor: Vec<f64>,
}

/// The setup's data the passes read.
struct Data<'a> {
    s: &'a FloatSetup,
    eps: f64,
    n: usize,
    ws: Vec<Wrench>,
    /// |n_i| as `SlackTolerances::new` computes it.
    len: Vec<f64>,
    f0: Vec<[f64; 2]>,
}

/// Every accepted basic solution of wrench vertex r, folded with rayon over the middle
/// index of the basis. Identical arithmetic to `basis::basic_solutions` (module doc).
/// O(C(2k, 3)) solves.
fn fold_bases<A: Send>(
    d: &Data,
    r: usize,
    init: impl Fn() -> A + Sync + Send,
    step: impl Fn(&mut A, &Sv) + Sync + Send,
    merge: impl Fn(A, A) -> A + Sync + Send,
) -> A {
    let w = &d.ws[r];
    let g = &w.prep.cols;
    let n = g.len();
    let eps = d.eps;
    let wrench = w.prep.wrench;
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(&init, |mut acc, j| {
            for l in j + 1..n {
                let cbc = cross(g[j], g[l]);
                let na = dot(w.rhs, cbc);
                let (xl, xj) = (w.rhs_x[l], w.x_rhs[j]);
                for (i, gi) in g[..j].iter().enumerate() {
                    let det = dot(*gi, cbc);
                    if det.abs() <= eps {
                        continue;
                    }
                    let yb = [na / det, dot(*gi, xl) / det, dot(*gi, xj) / det];
                    // residual_ok
                    let mut res = wrench;
                    for (&c, &y) in [i, j, l].iter().zip(&yb) {
                        for (ri, gc) in res.iter_mut().zip(g[c]) {
                            *ri += y * gc;
                        }
                    }
                    let size: f64 = yb.iter().map(|y| y.abs()).sum();
                    if !(norm(res) <= eps * size.max(1.0) && yb.iter().all(|y| y.is_finite())) {
                        continue;
                    }
                    // the snap, ζ over the embedded vector (its zeros change no maximum)
                    let zeta = eps * yb.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
                    let mut v = Sv {
                        r: r as u32,
                        len: 0,
                        idx: [0; 3],
                        val: [0.0; 3],
                        user: [0.0; 3],
                        basis: [i as u32, j as u32, l as u32],
                        ord: 0,
                    };
                    for (c, y) in [i, j, l].into_iter().zip(yb) {
                        if y.abs() > zeta {
                            let t = v.len as usize;
                            v.idx[t] = c as u32;
                            v.val[t] = y;
                            v.user[t] = y * w.factor[c] + 0.0;
                            v.len += 1;
                        }
                    }
                    v.ord = ((r as u64) << 32) | bucket(v.len, v.idx[0], v.val[0], n) as u64;
                    step(&mut acc, &v);
                }
            }
            acc
        })
        .reduce(&init, &merge)
}

/// ζ of a snapped solution, as `merge_with_bases` computes it: ε·max(1, |ŷ|∞).
fn zeta(v: &Sv, eps: f64) -> f64 {
    eps * v.val[..v.len as usize]
        .iter()
        .fold(1.0_f64, |m, x| m.max(x.abs()))
}

/// Does this solution fall in a window where the routes could differ (module doc)?
fn declines(v: &Sv, eps: f64) -> bool {
    let z = zeta(v, eps);
    (0..v.len as usize).any(|t| {
        let u = v.user[t];
        v.val[t].abs() <= 2.0 * z || !u.is_finite() || u == 0.0
    })
}

/// Hash key of a solution's value: wrench vertex, support and value bits.
type DegKey = (u32, u8, [u32; 3], [u64; 3]);

fn deg_key(v: &Sv) -> DegKey {
    (v.r, v.len, v.idx, v.val.map(f64::to_bits))
}

/// Pass 1: the load scale (and one vertex attaining it), the declines, the count of
/// nondegenerate solutions, and the degenerate solutions (one per value, least basis).
#[derive(Default)]
struct Scan {
    decline: bool,
    nondegenerate: usize,
    /// ω: the largest ζ of all solutions (the route's merge window).
    omega: f64,
    load: Option<(f64, Sv)>,
    degenerate: HashMap<DegKey, Sv>,
}

impl Scan {
    fn physical(d: &Data, v: &Sv) -> f64 {
        (0..v.len as usize)
            .map(|t| d.len[v.idx[t] as usize / 2] * v.user[t].abs())
            .fold(0.0, f64::max)
    }
    fn fold_load(&mut self, x: f64, v: &Sv) {
        if self.load.is_none_or(|(m, _)| x > m) {
            self.load = Some((x, *v));
        }
    }
    fn add(&mut self, d: &Data, v: &Sv) {
        self.omega = self.omega.max(zeta(v, d.eps));
        if declines(v, d.eps) {
            self.decline = true;
            return;
        }
        if v.len < 3 {
            let e = self.degenerate.entry(deg_key(v)).or_insert(*v);
            if v.basis < e.basis {
                e.basis = v.basis;
            }
        } else {
            self.nondegenerate += 1;
            self.fold_load(Self::physical(d, v), v);
        }
    }
    fn merge(mut self, o: Scan) -> Scan {
        self.decline |= o.decline;
        self.nondegenerate += o.nondegenerate;
        self.omega = self.omega.max(o.omega);
        if let Some((x, v)) = o.load {
            self.fold_load(x, &v);
        }
        for (key, v) in o.degenerate {
            let e = self.degenerate.entry(key).or_insert(v);
            if v.basis < e.basis {
                e.basis = v.basis;
            }
        }
        self
    }
}

/// The materialised merge on one group of degenerate solutions (same wrench vertex and
/// support): lexicographic order, ties by basis (the enumeration order); p joins the latest
/// kept q with q₁ ≥ p₁ − ω (ω the largest ζ of all solutions, as the route computes it; it
/// never binds but at the last ulp) within max(ζp, ζq) in every coordinate; a cluster
/// keeps its first value and its least basis. O(g²) for a group of g distinct values (a
/// handful in practice).
fn merge_group(mut group: Vec<Sv>, eps: f64, omega: f64) -> Vec<Sv> {
    group.sort_by(|a, b| cmp_sv(a, b).then(a.basis.cmp(&b.basis)));
    let first = |v: &Sv| {
        if v.len > 0 && v.idx[0] == 0 {
            v.val[0]
        } else {
            0.0
        }
    };
    let mut kept: Vec<Sv> = Vec::new();
    for p in group {
        let zp = zeta(&p, eps);
        let hit = kept.iter_mut().rev().find(|q| {
            let z = zp.max(zeta(q, eps));
            first(q) >= first(&p) - omega
                && (0..p.len as usize).all(|t| (q.val[t] - p.val[t]).abs() <= z)
        });
        match hit {
            Some(q) => q.basis = q.basis.min(p.basis),
            None => kept.push(p),
        }
    }
    kept
}

/// A violation candidate: slack, vertex, inequality (0, 1, 2) and the contact's force.
#[derive(Clone, Copy, Debug)]
struct Cand {
    slack: f64,
    v: Sv,
    q: u8,
    force: [f64; 2],
}

/// Earlier in the route's scan: list order, then inequality order.
fn scanned_before(a: &Cand, b: &Cand) -> bool {
    let o = cmp_sv(&a.v, &b.v);
    o == Ordering::Less || (o == Ordering::Equal && a.q < b.q)
}

/// How many distinct least slacks [`Low`] keeps per contact and class.
const LOW: usize = 16;

/// Per (contact, class): the [`LOW`] least distinct violating slack values, each with its
/// first candidate in scan order, ascending; `truncated` when further values exist (all
/// greater than the last kept one: also after merges, since a truncated side contributes
/// `LOW` values below everything it dropped).
#[derive(Clone, Debug, Default)]
struct Low {
    list: Vec<Cand>,
    truncated: bool,
}

impl Low {
    fn insert(&mut self, c: Cand) {
        if self.list.len() == LOW && c.slack > self.list[LOW - 1].slack {
            self.truncated = true;
            return;
        }
        let p = self.list.partition_point(|x| x.slack < c.slack);
        if p < self.list.len() && self.list[p].slack == c.slack {
            if scanned_before(&c, &self.list[p]) {
                self.list[p] = c;
            }
            return;
        }
        self.list.insert(p, c);
        if self.list.len() > LOW {
            self.list.pop();
            self.truncated = true;
        }
    }

    fn merge(&mut self, o: &Low) {
        self.truncated |= o.truncated;
        for c in &o.list {
            self.insert(*c);
        }
    }

    /// The candidate the route's scan ends with, or `None` (decline) when that is not
    /// certain. The scan lets c displace the current worst w iff c.slack < w.slack − τ.
    /// Let L be the t least values v₁ < … < v_t. If v₁ ≥ v_t − τ (no member of L displaces
    /// another) and v_t < v_{t+1} − τ (the first member of L to arrive displaces any
    /// greater candidate; none displaces it), the scan ends with the first candidate of L
    /// in scan order. (Subtractions rounded as the route rounds them: rounding is monotone.)
    /// `Some(None)` when there is no violation.
    fn decide(&self, tau: f64) -> Option<Option<Cand>> {
        let v = &self.list;
        if v.is_empty() {
            return Some(None);
        }
        let mut first = v[0];
        for t in 0..v.len() {
            if !(v[0].slack >= v[t].slack - tau) {
                return None;
            }
            if scanned_before(&v[t], &first) {
                first = v[t];
            }
            let gap = match v.get(t + 1) {
                Some(next) => v[t].slack < next.slack - tau,
                None => !self.truncated,
            };
            if gap {
                return Some(Some(first));
            }
        }
        None
    }
}

/// Pass 2: everything but the positions, per contact.
#[derive(Clone)]
struct State {
    count: usize,
    coord: Excluding,
    contact: Excluding,
    min_n: Vec<Option<(f64, Sv)>>,
    max_t: Vec<Option<(f64, Sv)>>,
    touched: Vec<usize>,
    fails: usize,
    /// [separations, slips] per contact.
    worst: Vec<[Low; 2]>,
    /// Per (contact, inequality) with a nonzero slack at f0: the max ratio (a > 0) or the
    /// min ratio (a < 0) over touching vertices.
    ratio: Vec<[Option<f64>; 3]>,
    infeasible: bool,
    decline: bool,
}

fn better_extreme(x: f64, v: &Sv, cur: &Option<(f64, Sv)>, less: bool) -> bool {
    match cur {
        None => true,
        Some((m, w)) => {
            (if less { x < *m } else { x > *m }) || (x == *m && cmp_sv(v, w) == Ordering::Less)
        }
    }
}

impl State {
    fn new(k: usize) -> Self {
        State {
            count: 0,
            coord: Excluding::empty(false),
            contact: Excluding::empty(true),
            min_n: vec![None; k],
            max_t: vec![None; k],
            touched: vec![0; k],
            fails: 0,
            worst: vec![[Low::default(), Low::default()]; k],
            ratio: vec![[None; 3]; k],
            infeasible: false,
            decline: false,
        }
    }

    fn add(&mut self, d: &Data, tol: &SlackTolerances, v: &Sv) {
        self.count += 1;
        self.coord.insert(v);
        self.contact.insert(v);
        let len = v.len as usize;
        let mut t = 0;
        while t < len {
            let i = v.idx[t] as usize / 2;
            let (mut yt, mut yn) = (0.0, 0.0);
            while t < len && v.idx[t] as usize / 2 == i {
                if v.idx[t].is_multiple_of(2) {
                    yt = v.user[t];
                } else {
                    yn = v.user[t];
                }
                t += 1;
            }
            self.touched[i] += 1;
            if yn != 0.0 && better_extreme(yn, v, &self.min_n[i], true) {
                self.min_n[i] = Some((yn, *v));
            }
            if yt != 0.0 && better_extreme(yt.abs(), v, &self.max_t[i], false) {
                self.max_t[i] = Some((yt.abs(), *v));
            }
            // evaluate
            let mu = d.s.friction[i];
            let ft = d.f0[i][0] + yt + 0.0;
            let fnn = d.f0[i][1] + yn + 0.0;
            let tau = tol.slack[i];
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let s = q.slack(mu, ft, fnn);
                if s >= -tau {
                    continue;
                }
                self.fails += 1;
                let class = (q != Inequality::Normal) as usize;
                self.worst[i][class].insert(Cand {
                    slack: s,
                    v: *v,
                    q: qi as u8,
                    force: [ft, fnn],
                });
            }
            // preload scale
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let a = q.slack(mu, d.f0[i][0], d.f0[i][1]);
                let mut b = q.slack(mu, yt, yn);
                if b.abs() <= tol.load_slack[i] {
                    b = 0.0;
                }
                if a.abs() <= tol.preload_slack[i] {
                    self.infeasible |= b < 0.0;
                    continue;
                }
                let r = -b / a + 0.0;
                if !r.is_finite() {
                    self.decline = true;
                    continue;
                }
                let slot = &mut self.ratio[i][qi];
                let keep = match slot {
                    None => false,
                    Some(u) => (a > 0.0 && *u >= r) || (a < 0.0 && *u <= r),
                };
                if !keep {
                    *slot = Some(r);
                }
            }
        }
    }

    fn merge(mut self, o: State, d: &Data) -> State {
        self.count += o.count;
        self.coord = self.coord.merge(o.coord);
        self.contact = self.contact.merge(o.contact);
        self.fails += o.fails;
        self.infeasible |= o.infeasible;
        self.decline |= o.decline;
        for i in 0..self.min_n.len() {
            if let Some((x, v)) = o.min_n[i] {
                if better_extreme(x, &v, &self.min_n[i], true) {
                    self.min_n[i] = Some((x, v));
                }
            }
            if let Some((x, v)) = o.max_t[i] {
                if better_extreme(x, &v, &self.max_t[i], false) {
                    self.max_t[i] = Some((x, v));
                }
            }
            self.touched[i] += o.touched[i];
            for c in 0..2 {
                self.worst[i][c].merge(&o.worst[i][c]);
            }
            let a: [f64; 3] =
                Inequality::ALL.map(|q| q.slack(d.s.friction[i], d.f0[i][0], d.f0[i][1]));
            for q in 0..3 {
                if let Some(r) = o.ratio[i][q] {
                    let keep = match self.ratio[i][q] {
                        None => false,
                        Some(u) => (a[q] > 0.0 && u >= r) || (a[q] < 0.0 && u <= r),
                    };
                    if !keep {
                        self.ratio[i][q] = Some(r);
                    }
                }
            }
        }
        self
    }
}

/// The dense user-unit vertex (`FloatVertex`) of a sparse one.
fn dense(d: &Data, v: &Sv) -> FloatVertex {
    let mut y = vec![0.0; d.n];
    for t in 0..v.len as usize {
        y[v.idx[t] as usize] = v.user[t];
    }
    FloatVertex {
        wrench_vertex: v.r as usize,
        basis: v.basis.iter().map(|&b| b as usize).collect(),
        y,
    }
}

fn prepare_wrench(prep: Prepared) -> Wrench {
    let rhs = scale(prep.wrench, -1.0);
    let rhs_x = prep.cols.iter().map(|&c| cross(rhs, c)).collect();
    let x_rhs = prep.cols.iter().map(|&c| cross(c, rhs)).collect();
    let factor = prep
        .col_norm
        .iter()
        .map(|&c| prep.wrench_norm / c)
        .collect();
    Wrench {
        prep,
        rhs,
        rhs_x,
        x_rhs,
        factor,
    }
}

/// The sign-off of `s` by the streaming path: `Ok(Some)` equal to [`fs::sign_off`] (but for
/// the vertex list, see [`FastFloatSignoff`]), `Ok(None)` when a decision falls in a window
/// where the routes could differ (module doc), `Err` exactly where [`fs::sign_off`] errs
/// first.
pub fn fast_sign_off(
    s: &FloatSetup,
    tol: &Tolerances,
) -> Result<Option<FastFloatSignoff>, SignoffError> {
    fast_sign_off_with(s, tol, FloatFastOptions::default())
}

/// What [`fast_sign_off_with`] computes besides the verdict, extremes, counts and scales
/// (`check --summary` and `check --batch` print neither).
#[derive(Clone, Copy, Debug)]
pub struct FloatFastOptions {
    /// The stiffness witness of a failure (else `stiffness_witness` is `None`).
    pub witness: bool,
    /// The named vertices' positions in the full list, a third enumeration (else `index`
    /// is all zeros).
    pub positions: bool,
}

impl Default for FloatFastOptions {
    fn default() -> Self {
        FloatFastOptions {
            witness: true,
            positions: true,
        }
    }
}

/// [`fast_sign_off`] computing only what `opts` asks for besides the verdict.
pub fn fast_sign_off_with(
    s: &FloatSetup,
    tol: &Tolerances,
    opts: FloatFastOptions,
) -> Result<Option<FastFloatSignoff>, SignoffError> {
    let eps = fs::validate(s, tol)?;
    if !(eps <= 0.25) {
        return Ok(None);
    }
    let k = s.contacts();
    let mut data = Data {
        s,
        eps,
        n: 2 * k,
        ws: Vec::with_capacity(s.wrench_vertices.len()),
        len: s.grasp.normals.iter().map(|n| n[0].hypot(n[1])).collect(),
        f0: s.preload_or_zero(),
    };
    // Pass 1, wrench vertex by wrench vertex as `fs::vertices` goes (its errors first).
    let mut scan = Scan::default();
    for (r, &w) in s.wrench_vertices.iter().enumerate() {
        let (prep, rank) = match prepare_balanced(&s.grasp, w, eps) {
            Ok(x) => x,
            Err(FloatError::Unbalanced) => {
                return Err(SignoffError::Unbalanced {
                    wrench_vertex: r,
                    rank: 2,
                })
            }
            Err(e) => return Err(e.into()),
        };
        if rank != 3 {
            return Ok(None);
        }
        data.ws.push(prepare_wrench(prep));
        let d = &data;
        let part = fold_bases(d, r, Scan::default, |acc, v| acc.add(d, v), Scan::merge);
        if part.decline {
            return Ok(None);
        }
        scan = scan.merge(part);
    }
    let d = &data;
    // The degenerate clusters, by wrench vertex and support.
    let mut groups: HashMap<(u32, u8, [u32; 3]), Vec<Sv>> = HashMap::new();
    for v in scan.degenerate.values() {
        groups.entry((v.r, v.len, v.idx)).or_default().push(*v);
    }
    let omega = scan.omega;
    let mut reps: Vec<Sv> = groups
        .into_values()
        .flat_map(|g| merge_group(g, eps, omega))
        .collect();
    reps.sort_by(cmp_sv);
    for v in &reps {
        scan.fold_load(Scan::physical(d, v), v);
    }
    let vertex_count = scan.nondegenerate + reps.len();
    let Some((_, load_vertex)) = scan.load.or_else(|| reps.first().map(|v| (0.0, *v))) else {
        return Err(FloatError::InvalidInput(
            "no basic solution passed the residual test: the grasp is too ill-conditioned for f64"
                .into(),
        )
        .into());
    };
    let tolerances =
        SlackTolerances::new(eps, &s.grasp, &s.friction, &[dense(d, &load_vertex)], &d.f0);

    // Pass 2.
    let tl = &tolerances;
    let mut state = State::new(k);
    for r in 0..d.ws.len() {
        let part = fold_bases(
            d,
            r,
            || State::new(k),
            |acc, v| {
                if v.len == 3 {
                    acc.add(d, tl, v)
                }
            },
            |a, b| a.merge(b, d),
        );
        state = state.merge(part, d);
    }
    for v in &reps {
        state.add(d, tl, v);
    }
    if state.decline || state.count != vertex_count {
        return Ok(None);
    }

    // Extremes, as (value, vertex).
    let mut targets: Vec<Sv> = Vec::new();
    let mut ext_raw = Vec::with_capacity(k);
    for i in 0..k {
        let zn = state.coord.missing(2 * i as u32 + 1);
        let mn = match (state.min_n[i], zn) {
            (Some((a, v)), _) if a < 0.0 => (a, v),
            (_, Some(z)) => (0.0, z),
            (Some(x), None) => x,
            (None, None) => return Ok(None),
        };
        let mt = match state.max_t[i] {
            Some(x) => x,
            None => match state.coord.g {
                Some(g) => (0.0, g),
                None => return Ok(None),
            },
        };
        targets.push(mn.1);
        targets.push(mt.1);
        ext_raw.push((mn, mt));
    }
    // Worst violation per contact: touching vertices vs the preload alone at the first
    // vertex not touching the contact.
    let mut per_raw: Vec<Option<Cand>> = Vec::with_capacity(k);
    let mut base_fails = 0usize;
    for i in 0..k {
        let mut worst = state.worst[i].clone();
        let ft = d.f0[i][0] + 0.0 + 0.0;
        let fnn = d.f0[i][1] + 0.0 + 0.0;
        let tau = tolerances.slack[i];
        let untouched = vertex_count - state.touched[i];
        if let Some(z) = state.contact.missing(i as u32) {
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let sl = q.slack(s.friction[i], ft, fnn);
                if sl < -tau {
                    base_fails += untouched;
                    let class = (q != Inequality::Normal) as usize;
                    worst[class].insert(Cand {
                        slack: sl,
                        v: z,
                        q: qi as u8,
                        force: [ft, fnn],
                    });
                }
            }
        }
        // a separation outranks every slip (the route's `precedes`)
        let class = if worst[0].list.is_empty() { 1 } else { 0 };
        let Some(pick) = worst[class].decide(tau) else {
            return Ok(None);
        };
        if let Some(b) = &pick {
            targets.push(b.v);
        }
        per_raw.push(pick);
    }
    targets.sort_by(cmp_sv);
    targets.dedup_by(|a, b| cmp_sv(a, b) == Ordering::Equal);
    let pos = |v: &Sv| targets.partition_point(|t| cmp_sv(t, v) == Ordering::Less);
    let vertices: Vec<FloatVertex> = targets.iter().map(|v| dense(d, v)).collect();
    let extremes: Vec<FloatExtremes> = ext_raw
        .iter()
        .map(|&((mn, vn), (mt, vt))| FloatExtremes {
            min_normal: mn + 0.0,
            min_normal_at: pos(&vn),
            max_tangential: mt,
            max_tangential_at: pos(&vt),
        })
        .collect();
    let per_contact: Vec<Option<FloatViolation>> = per_raw
        .iter()
        .enumerate()
        .map(|(i, b)| {
            b.map(|b| FloatViolation {
                vertex: pos(&b.v),
                contact: i,
                inequality: Inequality::ALL[b.q as usize],
                slack: b.slack,
                force: b.force,
            })
        })
        .collect();
    // The overall worst: the route's own loop over the per-contact results.
    let evaluation = FloatEvaluation {
        worst: fs::overall_worst(&per_contact, &tolerances),
        per_contact,
        violations: state.fails + base_fails,
    };
    // Preload scale: the route's fold, in another order (max and min are order-free).
    let preload_scale = if state.infeasible {
        None
    } else {
        let mut lower = 0.0_f64;
        let mut upper: Option<f64> = None;
        let mut fold = |a: f64, r: f64| {
            if a > 0.0 {
                lower = lower.max(r);
            } else if !matches!(upper, Some(u) if u <= r) {
                upper = Some(r);
            }
        };
        for i in 0..k {
            let untouched = vertex_count > state.touched[i];
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let a = q.slack(s.friction[i], d.f0[i][0], d.f0[i][1]);
                if a.abs() <= tolerances.preload_slack[i] {
                    continue;
                }
                if let Some(r) = state.ratio[i][qi] {
                    fold(a, r);
                }
                if untouched {
                    // b = 0 at a vertex off the contact
                    fold(a, -0.0 / a + 0.0);
                }
            }
        }
        match upper {
            Some(u) if u < lower - tolerances.rel * lower.max(u.abs()) => None,
            greatest => Some(FloatPreloadScale {
                least: lower,
                greatest: greatest.map(|u| u.max(lower)),
            }),
        }
    };
    let lemma = fs::lemma_5_1(&extremes, &s.friction, s.preload.as_deref(), eps);
    // The witness (one LP and the topes) and the positions (a third enumeration) are
    // independent: side by side.
    let witness = || {
        evaluation
            .worst
            .as_ref()
            .filter(|_| opts.witness)
            .map(|v| {
                let vx = &vertices[v.vertex];
                fs::stiffness_witness(&s.grasp, &vx.y, s.wrench_vertices[vx.wrench_vertex], tol)
            })
            .transpose()
    };
    let positions = || {
        let mut before = vec![0usize; targets.len() + 1];
        if !opts.positions {
            return before;
        }
        for r in 0..d.ws.len() {
            for (a, b) in before.iter_mut().zip(count_before(d, r, &targets)) {
                *a += b;
            }
        }
        for v in &reps {
            before[targets.partition_point(|t| cmp_sv(t, v) != Ordering::Greater)] += 1;
        }
        before
    };
    let (stiffness_witness, before) = rayon::join(witness, positions);
    let stiffness_witness = stiffness_witness?;
    // before[t] counts the vertices v with exactly t targets ≤ v; the vertices before
    // target t are those with at most t targets ≤ them.
    let mut index = Vec::with_capacity(targets.len());
    let mut acc = 0;
    for b in before.iter().take(targets.len()) {
        acc += b;
        index.push(acc);
    }
    Ok(Some(FastFloatSignoff {
        signoff: FloatSignoff {
            vertices,
            extremes,
            evaluation,
            preload_scale,
            lemma_5_1: lemma,
            stiffness_witness,
            tolerances,
        },
        index,
        vertex_count,
    }))
}

/// For every nondegenerate solution v of wrench vertex r, adds 1 to `acc[#targets ≤ v]`
/// (`targets` sorted by [`cmp_sv`]): by its bucket alone when the bucket holds no target,
/// else by a binary search among that bucket's targets.
fn count_before(d: &Data, r: usize, targets: &[Sv]) -> Vec<usize> {
    let n = d.n;
    let key = |t: &Sv| (t.r as usize, bucket(t.len, t.idx[0], t.val[0], n));
    let below: Vec<usize> = (0..=2 * n + 1)
        .map(|c| targets.partition_point(|t| key(t) < (r, c)))
        .collect();
    let init = || vec![0usize; targets.len() + 1];
    fold_bases(
        d,
        r,
        init,
        |acc, v| {
            if v.len < 3 {
                return;
            }
            let cls = bucket(v.len, v.idx[0], v.val[0], n);
            let (lo, hi) = (below[cls], below[cls + 1]);
            if lo == hi {
                acc[lo] += 1;
            } else {
                acc[lo + targets[lo..hi].partition_point(|t| cmp_sv(t, v) != Ordering::Greater)] +=
                    1;
            }
        },
        |mut x, y| {
            for (a, b) in x.iter_mut().zip(y) {
                *a += b;
            }
            x
        },
    )
}

#[cfg(test)]
mod tests;
