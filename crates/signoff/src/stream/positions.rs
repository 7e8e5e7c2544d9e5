//! Where the named vertices stand in the full list (their 1-based indices in reports): a
//! second enumeration counts, for each target, the vertices before it.
//!
//! The list order compares vertices lexicographically, so a vertex's bucket ([`Sv::ord`])
//! orders it against every vertex of another bucket. A basis whose bucket holds no target
//! is placed by its bucket alone; the others are compared only with the targets of their
//! bucket. Degenerate vertices (fewer nonzeros than the rank) are counted once each, from
//! the deduplicated set.

use polybound_kernel::{Sink, Stream, Sv};
use std::cmp::Ordering;

/// acc[u] = the number of vertices v with exactly u targets ≤ v (targets sorted, distinct);
/// `below[b]` = the number of targets before bucket b of v's wrench vertex.
fn place<const W: usize>(
    s: &Stream<W>,
    targets: &[Sv<W>],
    below: &[usize],
    acc: &mut [usize],
    v: &Sv<W>,
) {
    let b = (v.ord & 0xffff_ffff) as usize;
    let (lo, hi) = (below[b], below[b + 1]);
    let within = if lo == hi {
        0
    } else {
        targets[lo..hi].partition_point(|t| s.cmp_list(t, v) != Ordering::Greater)
    };
    acc[lo + within] += 1;
}

/// Counts nondegenerate solutions by their place among the targets: a solution whose bucket
/// holds no target is counted from its bucket alone, without its quotients.
struct Count<'a, const W: usize> {
    s: &'a Stream<W>,
    targets: &'a [Sv<W>],
    below: &'a [usize],
    rank: usize,
}

impl<const W: usize> Sink<Vec<usize>, W> for Count<'_, W> {
    fn full(&self, acc: &mut Vec<usize>, v: &Sv<W>) {
        if v.len as usize == self.rank {
            place(self.s, self.targets, self.below, acc, v);
        }
    }
    #[inline(always)]
    fn wants(&self, ord: u64, len: u8) -> bool {
        let b = (ord & 0xffff_ffff) as usize;
        len as usize == self.rank && self.below[b] != self.below[b + 1]
    }
    #[inline(always)]
    fn brief(&self, acc: &mut Vec<usize>, ord: u64, len: u8) {
        if len as usize == self.rank {
            acc[self.below[(ord & 0xffff_ffff) as usize]] += 1;
        }
    }
}

/// The 0-based position of each target in the full list of distinct vertices.
pub fn positions<const W: usize>(
    s: &Stream<W>,
    targets: &[Sv<W>],
    degenerate: &[Vec<Sv<W>>],
) -> Vec<usize> {
    let rank = s.prep.rank;
    let mut before = vec![0usize; targets.len() + 1];
    let n = s.prep.n as u64;
    for (ri, deg) in degenerate.iter().enumerate() {
        let below: Vec<usize> = (0..=2 * n + 1)
            .map(|b| targets.partition_point(|t| t.ord < ((ri as u64) << 32 | b)))
            .collect();
        let sink = Count {
            s,
            targets,
            below: &below,
            rank,
        };
        let counts = s.fold_sink(
            ri,
            || vec![0usize; targets.len() + 1],
            sink,
            |mut x, y| {
                for (a, b) in x.iter_mut().zip(y) {
                    *a += b;
                }
                x
            },
        );
        for (a, b) in before.iter_mut().zip(counts) {
            *a += b;
        }
        for v in deg {
            place(s, targets, &below, &mut before, v);
        }
    }
    let mut out = Vec::with_capacity(targets.len());
    let mut acc = 0;
    for b in before.iter().take(targets.len()) {
        acc += b;
        out.push(acc);
    }
    out
}
