//! The least basic solution (in list order) whose key set misses j, for every j, in O(1)
//! space (`Excluding`, the structure of the exact stream's `excluding.rs`): what the extremes
//! and the verdict need of the vertices that do not touch a coordinate or contact.

use super::bases::{cmp_sv, Sv};
use std::cmp::Ordering;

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
pub(super) struct Excluding {
    contact: bool,
    pub(super) g: Option<Sv>,
    ex: [(u32, Option<Sv>); 3],
    n: usize,
    limit: u64,
}

impl Excluding {
    pub(super) fn empty(contact: bool) -> Self {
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
    pub(super) fn missing(&self, j: u32) -> Option<Sv> {
        for t in 0..self.n {
            if self.ex[t].0 == j {
                return self.ex[t].1;
            }
        }
        self.g
    }
    pub(super) fn insert(&mut self, v: &Sv) {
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
    pub(super) fn merge(self, o: Excluding) -> Excluding {
        match min_sv(self.g, o.g) {
            None => Excluding::empty(self.contact),
            Some(g) => Excluding::build(self.contact, g, |j| min_sv(self.missing(j), o.missing(j))),
        }
    }
}
