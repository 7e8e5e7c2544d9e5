//! Where the named vertices stand in the full list: a further enumeration counts, for each
//! target, the nondegenerate solutions before it (`count_before`; cf. the exact stream's
//! `positions.rs`).

use super::bases::{bucket, cmp_sv, fold_bases, Data, Sv};
use std::cmp::Ordering;

/// For every nondegenerate solution v of wrench vertex r, adds 1 to `acc[#targets ≤ v]`
/// (`targets` sorted by [`cmp_sv`]): by its bucket alone when the bucket holds no target,
/// else by a binary search among that bucket's targets.
pub(super) fn count_before(d: &Data, r: usize, targets: &[Sv]) -> Vec<usize> {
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
