//! The number of topes — cells of the central arrangement {p : ḡ_j·p = 0} — without
//! listing them, in any dimension (docs/kernel.md, "Counting topes without listing them").
//!
//! By Zaslavsky's theorem a central real arrangement has |χ(−1)| regions, and by
//! Björner's theorem |χ(−1)| is the number of NBC sets of the matroid of the normals: the
//! independent sets S that contain no broken circuit (a circuit minus its least element).
//! An independent S = {s_1 < … < s_m} holds a broken circuit iff some column f < s_i lies
//! in span(s_i, …, s_m) for some i (take the circuit inside {f} ∪ S_{≥ s_i}); so the NBC
//! sets are built from the largest element down, adding e below the current least only
//! when no column f ≤ e other than e lies in span(S ∪ {e}) — e is the least column of the
//! flat it spans with S. Parallel columns (one hyperplane) and rank < W need nothing
//! special: a second parallel column is never the least of its flat.
//!
//! Span tests are wedges Λ_S ∧ f: f ∈ span(S) iff every component (a minor of size
//! |S| + 1) is 0. The filter decides "not in the span" when some component exceeds its
//! bound ([`crate::stream`]'s bound, the same chain of dot products); otherwise the exact
//! solver decides. Cost: O(#topes · n) span tests of O(C(r, m)·m) operations, n the
//! columns, r the rank; memory O(r) forms.

use crate::forms::{MAX_COMPONENTS, MAX_RANK};
use crate::prepare::{EXACT_F64, U};
use crate::stream::Stream;

struct Walk<'a, const W: usize> {
    s: &'a Stream<W>,
    /// Forms of the prefix (levels 0..=m), Π s_j per level, the set itself.
    forms: [[f64; MAX_COMPONENTS]; MAX_RANK + 1],
    prod: [f64; MAX_RANK + 1],
    set: [u32; MAX_RANK],
    count: u64,
}

impl<const W: usize> Walk<'_, W> {
    /// Is candidate column f in the span of the current set (level m)? Exact.
    fn in_span(&self, m: usize, f: u32) -> bool {
        let s = self.s;
        let p = &s.prep;
        let r = p.rank;
        if m == r {
            return true;
        }
        let v = &p.col_f[f as usize];
        let bound = p.col_s[f as usize] * self.prod[m];
        let sum_l = ((m + 1) * (m + 2) / 2) as f64 - 1.0;
        let err = if p.delta == 0.0 && bound * (1.0 + 16.0 * U) <= EXACT_F64 {
            0.0
        } else {
            1.01 * ((m + 1) as f64 * p.delta + U * sum_l) * bound
        };
        let flat = &s.tables().flat[m + 1];
        let mut undecided = false;
        for terms in flat.chunks_exact(m + 1) {
            let mut acc = 0.0;
            for &(row, sub, sign) in terms {
                acc += sign * (v[row as usize] * self.forms[m][sub as usize]);
            }
            if acc.abs() > err {
                return false;
            }
            undecided |= acc != 0.0 || err != 0.0;
        }
        if !undecided {
            return true; // every component exactly 0
        }
        crate::stream::Stats::bump(&s.stats.exact_solves);
        s.solver.in_span(&self.set[..m], f)
    }

    /// Counts the current set (level m, least column `least`) and every NBC set it extends.
    fn visit(&mut self, m: usize, least: usize) {
        self.count += 1;
        let s = self.s;
        let p = &s.prep;
        if m == p.rank {
            return;
        }
        for ci in (0..least).rev() {
            let e = p.candidates[ci];
            if self.in_span(m, e) {
                continue;
            }
            // Add e; it must be the least column of span(S ∪ {e}).
            let v = p.col_f[e as usize];
            let mut next = [0.0; MAX_COMPONENTS];
            s.wedge_into(m + 1, &self.forms[m], &v, &mut next);
            self.forms[m + 1] = next;
            self.prod[m + 1] = self.prod[m] * p.col_s[e as usize];
            self.set[m] = e;
            let least_of_flat = (0..ci).all(|cf| !self.in_span(m + 1, p.candidates[cf]));
            if least_of_flat {
                self.visit(m + 1, ci);
            }
        }
    }
}

impl<const W: usize> Stream<W> {
    /// The number of topes of the arrangement of the candidate columns' hyperplanes
    /// (module doc). Sequential.
    pub fn tope_count(&self) -> u64 {
        let mut walk = Walk {
            s: self,
            forms: [[0.0; MAX_COMPONENTS]; MAX_RANK + 1],
            prod: [1.0; MAX_RANK + 1],
            set: [0; MAX_RANK],
            count: 0,
        };
        walk.forms[0][0] = 1.0;
        walk.visit(0, self.prep.candidates.len());
        walk.count
    }
}
