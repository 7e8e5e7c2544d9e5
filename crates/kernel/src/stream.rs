//! Every basic solution of Ḡ y = −w, streamed: the bases in lexicographic order through
//! shared prefix forms, each decided by the f64 filter with a proven error bound or, where
//! it cannot decide, by the exact solver (docs/kernel.md, "The filter's bound").
//!
//! # The filter
//! Every determinant the enumeration computes (D = det Ḡ_{R,B}, the Cramer numerators N_i
//! with column i replaced by −w) is a chain of dot products of lengths 2, …, r over the
//! approximate entries ([`crate::forms`]). With each entry within δ·m of the exact one
//! (m ≥ |entry| its magnitude bound) and Higham's bound γ_l = l·u/(1 − l·u) for a dot
//! product of length l, induction over the levels gives
//!   |computed − exact| ≤ ((1 + δ)^r · Π_{l=2}^{r} (1 + γ_l) − 1) · perm(M_B),
//! where perm(M_B) ≤ Π_{j ∈ B} s_j, s_j = Σ_rows m_ij (the permanent of the magnitude
//! bounds is at most the product of their column sums). [`Stream::err`] uses
//! C_r = 1.01·(r·δ + u·(r(r+1)/2 − 1)), which exceeds the bracket by far more than the
//! second-order terms and the rounding of the product Π s_j itself. When every entry is an
//! integer exact in f64 (δ = 0) and Π s_j ≤ 2⁵³, every partial sum and product of the chain
//! is an integer of at most that size, so the computed value is exact: the bound is 0.
//!
//! A basis is decided by the filter when |D| and every |N_i| exceed their bounds (signs and
//! nonzero pattern are then certain); otherwise the exact solver recomputes it. The
//! coordinates are then enclosed: y_i = κ_i·N_i/D in interval arithmetic.
//!
//! # Cost
//! Per prefix of length l: (l + 1) wedges of C(r, l)·l multiplications; per basis: r² for
//! the determinants, r + 1 for the bounds, one reciprocal and 2r interval products. No
//! allocation per basis; the exact solver allocates only for BigInt grasps.
//!
//! Layout: this file holds the enumeration (`first`, `descend`, `leaves`), one recursion
//! over private prefix state (`Level`) under the error bound (`err`) proved above;
//! `stream/quotients.rs` turns a decided basis into its solution (`finish`, `from_floats`),
//! and `stream/predicates.rs` holds the exact comparisons and values of a solution that
//! the consumers use.

use crate::exact::{solver, Solver};
use crate::forms::{Tables, MAX_COMPONENTS, MAX_RANK};
use crate::interval::Interval;
use crate::prepare::{Prepared, EXACT_F64, U};
use rayon::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering as AtomicOrdering};

/// A basic solution: wrench vertex `r`, its nonzero coordinates `idx[..len]` (increasing)
/// with enclosures `y`, the basis (increasing, `rank` columns) and for each support entry
/// its position in the basis.
#[derive(Clone, Copy, Debug)]
pub struct Sv<const W: usize> {
    pub r: u32,
    pub len: u8,
    pub rank: u8,
    pub idx: [u32; W],
    pub pos: [u8; W],
    pub basis: [u32; W],
    /// Enclosures of N_i/D on the support (y_j = κ_j·N_j/D, κ_j = [`Stream::kappa`] > 0):
    /// the same order as y_j among solutions, for each coordinate.
    pub y: [Interval; W],
    /// `num[t]` and `den` are the exact N and D (integers of at most 2⁵³, D > 0): the filter
    /// computed them without rounding.
    pub exact: bool,
    pub num: [f64; W],
    pub den: f64,
    /// (r, bucket) packed as r·2³² + bucket: with a the first support index, `a` if
    /// y_a < 0, `2n − a` if y_a > 0, `n` for y = 0 — a coarsening of the list order
    /// (wrench vertex, then lexicographic): a smaller `ord` comes first.
    pub ord: u64,
}

impl<const W: usize> Sv<W> {
    /// Empties the support; entries beyond it are kept 0, so that equal solutions are
    /// equal arrays (the degenerate set hashes them).
    #[inline]
    fn clear(&mut self) {
        self.len = 0;
        self.idx = [0; W];
        self.pos = [0; W];
        self.y = [Interval::ZERO; W];
        self.num = [0.0; W];
    }

    pub fn support(&self) -> &[u32] {
        &self.idx[..self.len as usize]
    }
    pub fn basis(&self) -> &[u32] {
        &self.basis[..self.rank as usize]
    }
    /// The enclosure of N_j/D (0 off the support).
    pub fn quotient(&self, j: u32) -> Interval {
        match self.support().iter().position(|&x| x == j) {
            Some(t) => self.y[t],
            None => Interval::ZERO,
        }
    }
}

/// What a fold does with each basis: [`Sink::full`] gets the solution with its enclosures;
/// a sink that needs only the list-order bucket and the support size of most solutions
/// says so in [`Sink::wants`] and gets [`Sink::brief`] for the others, which then skip the
/// quotients.
pub trait Sink<A, const W: usize>: Sync {
    fn full(&self, acc: &mut A, v: &Sv<W>);
    /// Whether a solution with this `ord` and support size needs `full`.
    #[inline(always)]
    fn wants(&self, _ord: u64, _len: u8) -> bool {
        true
    }
    #[inline(always)]
    fn brief(&self, _acc: &mut A, _ord: u64, _len: u8) {}
}

impl<A, const W: usize, T: Fn(&mut A, &Sv<W>) + Sync> Sink<A, W> for T {
    #[inline(always)]
    fn full(&self, acc: &mut A, v: &Sv<W>) {
        self(acc, v)
    }
}

/// How often the filter could not decide (statistics for reports and benchmarks).
#[derive(Debug, Default)]
pub struct Stats {
    /// Bases the enumeration visited at the last level (each one the filter tried, exactly
    /// singular ones included).
    pub bases: AtomicU64,
    /// Bases whose signs needed the exact solver.
    pub exact_solves: AtomicU64,
    /// Comparisons of coordinates that needed the exact solver.
    pub exact_comparisons: AtomicU64,
    /// Other decisions (slacks, scales) that needed exact values.
    pub exact_values: AtomicU64,
}

impl Stats {
    pub fn bump(c: &AtomicU64) {
        c.fetch_add(1, AtomicOrdering::Relaxed);
    }
    pub fn get(c: &AtomicU64) -> u64 {
        c.load(AtomicOrdering::Relaxed)
    }
}

/// The prepared grasp with its enumeration tables and exact solver.
pub struct Stream<const W: usize> {
    pub prep: Prepared<W>,
    tables: Tables,
    leaf: Vec<(bool, u8)>,
    pub(crate) solver: Box<dyn Solver<W>>,
    c_err: f64,
    pub stats: Stats,
}

/// Forms of a prefix: [0] = Λ_l, [i] = Λ_l with its i-th column replaced by −w.
#[derive(Clone, Copy)]
struct Level {
    forms: [[f64; MAX_COMPONENTS]; MAX_RANK + 1],
    /// Π s_j over the prefix.
    prod: f64,
    /// Π s_j over the prefix with column i replaced by −w, i = 1..=l.
    prod_w: [f64; MAX_RANK + 1],
}

const EMPTY: Level = Level {
    forms: [[0.0; MAX_COMPONENTS]; MAX_RANK + 1],
    prod: 1.0,
    prod_w: [0.0; MAX_RANK + 1],
};

impl<const W: usize> Stream<W> {
    pub fn new(prep: Prepared<W>) -> Self {
        let r = prep.rank;
        let tables = Tables::new(r);
        let leaf = tables.leaf();
        let solver = solver(&prep);
        let sum_l = (r * (r + 1) / 2) as f64 - 1.0;
        let c_err = 1.01 * (r as f64 * prep.delta + U * sum_l);
        Stream {
            prep,
            tables,
            leaf,
            solver,
            c_err,
            stats: Stats::default(),
        }
    }

    /// The error bound of a determinant whose columns' 1-norms multiply to `p` (module doc).
    #[inline(always)]
    fn err(&self, p: f64) -> f64 {
        if self.prep.delta == 0.0 && p * (1.0 + 16.0 * U) <= EXACT_F64 {
            0.0
        } else {
            self.c_err * p
        }
    }

    /// Λ ∧ v at level l (v's first r entries) into `out`. The signs are factors ±1, so
    /// the sums are the same floating-point sums as with subtraction.
    #[inline(always)]
    pub(crate) fn wedge_into(
        &self,
        l: usize,
        prev: &[f64; MAX_COMPONENTS],
        v: &[f64; W],
        out: &mut [f64; MAX_COMPONENTS],
    ) {
        let flat = &self.tables.flat[l];
        for (c, terms) in flat.chunks_exact(l).enumerate() {
            let mut acc = 0.0;
            for &(row, sub, sign) in terms {
                acc += sign * (v[row as usize] * prev[sub as usize]);
            }
            out[c] = acc;
        }
    }

    pub(crate) fn tables(&self) -> &Tables {
        &self.tables
    }

    /// Folds every basic solution of wrench vertex `ri` (each basis once; a point produced
    /// by several bases — a degenerate one — is passed once per basis), split over
    /// threads by the first column of the basis.
    pub fn fold<A: Send>(
        &self,
        ri: usize,
        init: impl Fn() -> A + Sync + Send,
        step: impl Fn(&mut A, &Sv<W>) + Sync + Send,
        merge: impl Fn(A, A) -> A + Sync + Send,
    ) -> A {
        self.fold_sink(ri, init, step, merge)
    }

    /// [`Stream::fold`] into a [`Sink`].
    pub fn fold_sink<A: Send>(
        &self,
        ri: usize,
        init: impl Fn() -> A + Sync + Send,
        step: impl Sink<A, W> + Send,
        merge: impl Fn(A, A) -> A + Sync + Send,
    ) -> A {
        let r = self.prep.rank;
        let nc = self.prep.candidates.len();
        if nc < r {
            return init();
        }
        (0..=nc - r)
            .into_par_iter()
            .fold(&init, |mut acc, i0| {
                let mut basis = [0u32; W];
                let mut levels = [EMPTY; MAX_RANK];
                levels[0].forms[0][0] = 1.0;
                self.first(r, ri, i0, &mut levels, &mut basis, &mut acc, &step);
                acc
            })
            .reduce(&init, &merge)
    }

    /// Sequential [`Stream::fold`] (for tests and small grasps).
    pub fn for_each(&self, ri: usize, mut f: impl FnMut(&Sv<W>)) {
        let r = self.prep.rank;
        let nc = self.prep.candidates.len();
        if nc < r {
            return;
        }
        let step = |acc: &mut Vec<Sv<W>>, v: &Sv<W>| acc.push(*v);
        for i0 in 0..=nc - r {
            let mut basis = [0u32; W];
            let mut levels = [EMPTY; MAX_RANK];
            levels[0].forms[0][0] = 1.0;
            let mut acc = Vec::new();
            self.first(r, ri, i0, &mut levels, &mut basis, &mut acc, &step);
            acc.iter().for_each(&mut f);
        }
    }

    /// Every basis whose first column is candidate i0, with the loops unrolled for the
    /// rank (a compile-time R).
    #[allow(clippy::too_many_arguments)]
    fn first<A>(
        &self,
        r: usize,
        ri: usize,
        i0: usize,
        levels: &mut [Level; MAX_RANK],
        basis: &mut [u32; W],
        acc: &mut A,
        step: &impl Sink<A, W>,
    ) {
        match r {
            1 => self.descend::<A, 1>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
            2 => self.descend::<A, 2>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
            3 => self.descend::<A, 3>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
            4 => self.descend::<A, 4>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
            5 => self.descend::<A, 5>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
            _ => self.descend::<A, 6>(ri, 0, i0, i0 + 1, levels, basis, acc, step),
        }
    }

    /// Adds candidate `ci` as column l + 1 of the prefix (levels[l] holds level l), then
    /// goes on to the leaves or the next column.
    #[allow(clippy::too_many_arguments)]
    fn descend<A, const R: usize>(
        &self,
        ri: usize,
        l: usize,
        ci: usize,
        next: usize,
        levels: &mut [Level; MAX_RANK],
        basis: &mut [u32; W],
        acc: &mut A,
        step: &impl Sink<A, W>,
    ) {
        let r = R;
        let p = &self.prep;
        let j = p.candidates[ci] as usize;
        basis[l] = j as u32;
        if l + 1 == r {
            // r = 1: the candidate is the whole basis.
            self.leaves::<A, R>(ri, 0, ci..ci + 1, levels, basis, acc, step);
            return;
        }
        let (cur, rest) = levels.split_at_mut(l + 1);
        let prev = &cur[l];
        let lv = &mut rest[0];
        let v = &p.col_f[j];
        let mw = &p.mw_f[ri];
        for i in 1..=l {
            self.wedge_into(l + 1, &prev.forms[i], v, &mut lv.forms[i]);
            lv.prod_w[i] = prev.prod_w[i] * p.col_s[j];
        }
        self.wedge_into(l + 1, &prev.forms[0], mw, &mut lv.forms[l + 1]);
        lv.prod_w[l + 1] = prev.prod * p.mw_s[ri];
        self.wedge_into(l + 1, &prev.forms[0], v, &mut lv.forms[0]);
        lv.prod = prev.prod * p.col_s[j];
        let nc = p.candidates.len();
        if l + 2 == r {
            self.leaves::<A, R>(ri, l + 1, next..nc, levels, basis, acc, step);
            return;
        }
        for c2 in next..=nc - (r - l - 1) {
            self.descend::<A, R>(ri, l + 1, c2, c2 + 1, levels, basis, acc, step);
        }
    }

    /// Every basis that completes the prefix of length l (levels[l]) with one candidate of
    /// `range`.
    #[allow(clippy::too_many_arguments)]
    fn leaves<A, const R: usize>(
        &self,
        ri: usize,
        l: usize,
        range: std::ops::Range<usize>,
        levels: &[Level; MAX_RANK],
        basis: &mut [u32; W],
        acc: &mut A,
        step: &impl Sink<A, W>,
    ) {
        let r = R;
        let p = &self.prep;
        let lv = &levels[l];
        self.stats
            .bases
            .fetch_add(range.len() as u64, AtomicOrdering::Relaxed);
        // Leaf vectors: X_i · v is the determinant with v appended to form i.
        let mut x = [[0.0f64; W]; MAX_RANK];
        for i in 0..r {
            for (t, &(neg, c)) in self.leaf.iter().enumerate() {
                let f = lv.forms[i][c as usize];
                x[i][t] = if neg { -f } else { f };
            }
        }
        let mw = &p.mw_f[ri];
        let dot = |a: &[f64; W], b: &[f64; W]| {
            let mut s = 0.0;
            for t in 0..r {
                s += a[t] * b[t];
            }
            s
        };
        // The last column replaced by −w: constant over the leaves.
        let n_last = dot(&x[0], mw);
        let e_last = self.err(lv.prod * p.mw_s[ri]);
        let mut sv = Sv {
            r: ri as u32,
            len: 0,
            rank: r as u8,
            idx: [0; W],
            pos: [0; W],
            basis: *basis,
            y: [Interval::ZERO; W],
            exact: false,
            num: [0.0; W],
            den: 0.0,
            ord: 0,
        };
        for ci in range {
            let j = p.candidates[ci] as usize;
            let v = &p.col_f[j];
            basis[r - 1] = j as u32;
            let s_c = p.col_s[j];
            let d = dot(&x[0], v);
            let ed = self.err(lv.prod * s_c);
            if d == 0.0 && ed == 0.0 {
                continue; // exactly singular
            }
            let mut num = [0.0f64; W];
            let mut en = [0.0f64; W];
            let mut decided = d.abs() > ed;
            if decided {
                for i in 1..r {
                    num[i - 1] = dot(&x[i], v);
                    en[i - 1] = self.err(lv.prod_w[i] * s_c);
                    decided &=
                        num[i - 1].abs() > en[i - 1] || (num[i - 1] == 0.0 && en[i - 1] == 0.0);
                }
                num[r - 1] = n_last;
                en[r - 1] = e_last;
                decided &= n_last.abs() > e_last || (n_last == 0.0 && e_last == 0.0);
            }
            sv.basis[r - 1] = j as u32;
            if decided {
                // The bucket and support size from the signs alone, for a sink that skips
                // most solutions.
                let mut len = 0u8;
                let mut first: Option<(usize, bool)> = None;
                for i in 0..r {
                    if num[i] != 0.0 {
                        len += 1;
                        if first.is_none() {
                            first = Some((i, (num[i] < 0.0) != (d < 0.0)));
                        }
                    }
                }
                let n = p.n as u64;
                let bucket = match first {
                    None => n,
                    Some((i, true)) => basis[i] as u64,
                    Some((i, false)) => 2 * n - basis[i] as u64,
                };
                let ord = ((ri as u64) << 32) | bucket;
                if !step.wants(ord, len) {
                    step.brief(acc, ord, len);
                    continue;
                }
                self.from_floats::<R>(&mut sv, d, ed, &num, &en);
                debug_assert_eq!((sv.ord, sv.len), (ord, len));
            } else {
                Stats::bump(&self.stats.exact_solves);
                let Some((signs, q)) = self.solver.signs_and_quotients(ri, &basis[..r]) else {
                    continue;
                };
                self.finish(&mut sv, &signs, &q);
            }
            step.full(acc, &sv);
        }
    }
}

mod predicates;
mod quotients;

#[cfg(test)]
mod tests;
