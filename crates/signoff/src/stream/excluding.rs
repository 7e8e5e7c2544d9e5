//! The least basic solution (in list order) whose key set misses j, for every j, in O(1)
//! space: the least solution g overall, and for each of g's ≤ W keys the least solution
//! missing it. Keys are coordinates (y_j ≠ 0) or contacts (some coordinate of contact i
//! nonzero). "The first vertex with y_j = 0" — where an untouched coordinate attains an
//! extreme, or where a contact carries its preload alone — is [`Excluding::missing`].
//!
//! Why it suffices: for j not a key of g, g itself misses j and comes first. For a key j of
//! g, the answer is the least solution missing j, kept in `ex`.
//!
//! `limit` is the greatest [`Sv::ord`] among g and the `ex` entries (`u64::MAX` while one
//! is missing): a solution with a greater `ord` comes after all of them and changes
//! nothing, so [`Excluding::insert`] rejects most solutions with one integer comparison.

use polybound_kernel::{Stream, Sv};
use std::cmp::Ordering;

#[derive(Clone, Copy, Debug)]
pub struct Excluding<const W: usize> {
    /// Coordinates per key: 1 (coordinates) or the contact's coordinate count.
    per: u32,
    g: Option<Sv<W>>,
    ex: [(u32, Option<Sv<W>>); W],
    n: usize,
    limit: u64,
}

fn min_sv<const W: usize>(s: &Stream<W>, a: Option<Sv<W>>, b: Option<Sv<W>>) -> Option<Sv<W>> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if s.cmp_list(&y, &x) == Ordering::Less {
            y
        } else {
            x
        }),
        (x, None) => x,
        (None, y) => y,
    }
}

impl<const W: usize> Excluding<W> {
    pub fn empty(per: u32) -> Self {
        Excluding {
            per,
            g: None,
            ex: [(0, None); W],
            n: 0,
            limit: u64::MAX,
        }
    }

    /// The least solution overall.
    pub fn least(&self) -> Option<Sv<W>> {
        self.g
    }

    fn with_limit(mut self) -> Self {
        self.limit = self.compute_limit();
        self
    }

    fn compute_limit(&self) -> u64 {
        match &self.g {
            None => u64::MAX,
            Some(g) => self.ex[..self.n]
                .iter()
                .try_fold(g.ord, |m, (_, e)| e.as_ref().map(|e| m.max(e.ord)))
                .unwrap_or(u64::MAX),
        }
    }

    fn keys(&self, v: &Sv<W>) -> ([u32; W], usize) {
        let mut out = [0u32; W];
        let mut n = 0;
        for &j in v.support() {
            let key = self.key(j);
            if !out[..n].contains(&key) {
                out[n] = key;
                n += 1;
            }
        }
        (out, n)
    }

    fn single(v: Sv<W>, per: u32) -> Self {
        let mut e = Excluding::empty(per);
        let (keys, n) = e.keys(&v);
        for t in 0..n {
            e.ex[t] = (keys[t], None);
        }
        e.g = Some(v);
        e.n = n;
        e.with_limit()
    }

    /// The least solution missing key j.
    pub fn missing(&self, j: u32) -> Option<Sv<W>> {
        for t in 0..self.n {
            if self.ex[t].0 == j {
                return self.ex[t].1;
            }
        }
        self.g
    }

    /// Adds one solution (the same as merging with its singleton). [`Sv::ord`] decides
    /// most comparisons before the list order is consulted.
    pub fn insert(&mut self, s: &Stream<W>, v: &Sv<W>) {
        if v.ord > self.limit {
            return;
        }
        let Some(g) = self.g.as_ref() else {
            *self = Excluding::single(*v, self.per);
            return;
        };
        let before = |a: &Sv<W>, b: &Sv<W>| {
            a.ord < b.ord || (a.ord == b.ord && s.cmp_list(a, b) == Ordering::Less)
        };
        if before(v, g) {
            let (vk, vn) = self.keys(v);
            let mut e = Excluding::empty(self.per);
            for t in 0..vn {
                e.ex[t] = (vk[t], self.missing(vk[t]));
            }
            e.g = Some(*v);
            e.n = vn;
            *self = e.with_limit();
            return;
        }
        let mut changed = false;
        for t in 0..self.n {
            let j = self.ex[t].0;
            let better = match &self.ex[t].1 {
                None => true,
                Some(c) => before(v, c),
            };
            if better && !self.has_key(v, j) {
                self.ex[t].1 = Some(*v);
                changed = true;
            }
        }
        if changed {
            self.limit = self.compute_limit();
        }
    }

    /// Is key j one of v's?
    #[inline]
    fn has_key(&self, v: &Sv<W>, j: u32) -> bool {
        v.support().iter().any(|&x| self.key(x) == j)
    }

    #[inline]
    fn key(&self, j: u32) -> u32 {
        // per is 1, 2 or 3: no division instruction
        match self.per {
            1 => j,
            2 => j >> 1,
            _ => j / 3,
        }
    }

    pub fn merge(self, s: &Stream<W>, o: Excluding<W>) -> Excluding<W> {
        let g = min_sv(s, self.g, o.g);
        let Some(gv) = g else {
            return Excluding::empty(self.per);
        };
        let mut e = Excluding::empty(self.per);
        let (keys, n) = e.keys(&gv);
        for t in 0..n {
            e.ex[t] = (
                keys[t],
                min_sv(s, self.missing(keys[t]), o.missing(keys[t])),
            );
        }
        e.g = g;
        e.n = n;
        e.with_limit()
    }
}
