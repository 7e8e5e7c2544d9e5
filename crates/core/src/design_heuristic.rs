//! `design --heuristic` (docs/design.md, "Heuristic"): for layout spaces too large to
//! search, the best of a deterministic sample, improved by local search (swap one chosen
//! candidate for another, add or drop one within the allowed sizes) until no neighbour is
//! better. The result is a real layout with its exact objective and certificate, so its
//! objective is a proven upper bound on the optimum; it is not claimed optimal.

use crate::design::{DesignOptions, DesignOutcome, Ranked};
use crate::CoreError;
use polybound_model::design::Design;
use std::collections::BTreeSet;

/// How many layouts the heuristic samples (all of them when there are fewer).
pub const SAMPLE: usize = 2000;
/// Most local-search moves.
pub const MAX_MOVES: usize = 100;

/// A deterministic sample of distinct layouts (xorshift64*, fixed seed).
pub fn sample(d: &Design) -> Vec<Vec<usize>> {
    if d.layouts_total() <= SAMPLE as u128 {
        return d.layouts();
    }
    let free: Vec<usize> = (0..d.candidates())
        .filter(|i| !d.fixed.contains(i))
        .collect();
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move |m: usize| -> usize {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) % m as u64) as usize
    };
    let lo = d.choose.0.max(d.fixed.len());
    let mut seen = BTreeSet::new();
    let mut tries = 0;
    while seen.len() < SAMPLE && tries < 20 * SAMPLE {
        tries += 1;
        let size = lo + next(d.choose.1 - lo + 1);
        let mut pool = free.clone();
        let mut l = d.fixed.clone();
        for _ in 0..size - d.fixed.len() {
            let j = next(pool.len());
            l.push(pool.swap_remove(j));
        }
        l.sort_unstable();
        seen.insert(l);
    }
    seen.into_iter().collect()
}

/// The neighbours of a layout: one chosen candidate (not fixed) swapped for one not chosen,
/// or one added or dropped where the sizes allow.
pub fn neighbours(d: &Design, l: &[usize]) -> Vec<Vec<usize>> {
    let chosen: BTreeSet<usize> = l.iter().copied().collect();
    let out_of: Vec<usize> = (0..d.candidates())
        .filter(|i| !chosen.contains(i))
        .collect();
    let movable: Vec<usize> = l.iter().copied().filter(|i| !d.fixed.contains(i)).collect();
    let mut v = BTreeSet::new();
    for &c in &movable {
        for &x in &out_of {
            let mut n: Vec<usize> = l.iter().copied().filter(|&i| i != c).collect();
            n.push(x);
            n.sort_unstable();
            v.insert(n);
        }
        if l.len() > d.choose.0 {
            v.insert(l.iter().copied().filter(|&i| i != c).collect());
        }
    }
    if l.len() < d.choose.1 {
        for &x in &out_of {
            let mut n = l.to_vec();
            n.push(x);
            n.sort_unstable();
            v.insert(n);
        }
    }
    v.into_iter().collect()
}

/// Local search from the best layout of `out`; `eval` evaluates a list of layouts exactly.
pub fn improve(
    d: &Design,
    opts: &DesignOptions,
    mut out: DesignOutcome,
    eval: impl Fn(&[Vec<usize>]) -> Result<DesignOutcome, CoreError>,
) -> Result<DesignOutcome, CoreError> {
    let mut all: Vec<Ranked> = out.top.clone();
    for _ in 0..MAX_MOVES {
        let Some(current) = all.first().cloned() else {
            break;
        };
        let ns = neighbours(d, &current.layout);
        let r = eval(&ns)?;
        out.layouts_bounded += r.layouts_bounded;
        out.layouts_evaluated += r.layouts_evaluated;
        for x in r.top {
            if !all.iter().any(|y| y.layout == x.layout) {
                all.push(x);
            }
        }
        all.sort_by(|a, b| {
            a.value
                .partial_cmp(&b.value)
                .expect("ordered")
                .then(a.layout.cmp(&b.layout))
        });
        if all[0].layout == current.layout {
            break; // a local optimum
        }
    }
    all.truncate(opts.top.max(1));
    out.top = all;
    Ok(out)
}
