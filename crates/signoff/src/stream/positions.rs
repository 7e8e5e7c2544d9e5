//! Where the named vertices stand in the full list (their 1-based indices in reports): a
//! second enumeration counts, for each target, the vertices before it.
//!
//! The list order compares vertices lexicographically, so a vertex's bucket ([`Sv::ord`])
//! orders it against every vertex of another bucket. A basis whose bucket holds no target
//! is placed by its bucket alone; the others are compared only with the targets of their
//! bucket. Degenerate vertices (fewer nonzeros than the rank) are counted once each, from
//! the deduplicated set.

use polybound_kernel::{Stream, Sv};
use std::cmp::Ordering;

/// acc[u] = the number of vertices v with exactly u targets ≤ v (targets sorted, distinct).
fn place<const W: usize>(s: &Stream<W>, targets: &[Sv<W>], acc: &mut [usize], v: &Sv<W>) {
    let lo = targets.partition_point(|t| t.ord < v.ord);
    let hi = targets.partition_point(|t| t.ord <= v.ord);
    let within = if lo == hi {
        0
    } else {
        targets[lo..hi].partition_point(|t| s.cmp_list(t, v) != Ordering::Greater)
    };
    acc[lo + within] += 1;
}

/// The 0-based position of each target in the full list of distinct vertices.
pub fn positions<const W: usize>(s: &Stream<W>, targets: &[Sv<W>], degenerate: &[Vec<Sv<W>>]) -> Vec<usize> {
    let rank = s.prep.rank;
    let mut before = vec![0usize; targets.len() + 1];
    for (ri, deg) in degenerate.iter().enumerate() {
        let counts = s.fold(
            ri,
            || vec![0usize; targets.len() + 1],
            |acc, v| {
                if v.len as usize == rank {
                    place(s, targets, acc, v);
                }
            },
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
            place(s, targets, &mut before, v);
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
