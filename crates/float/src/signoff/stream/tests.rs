//! Unit tests of the fast float sign-off (crates/float/src/signoff/stream/).

use super::*;
use crate::basis::{self, lexicographic};
use crate::FloatGrasp;

/// The enumeration of [`fold_bases`] gives the solutions of `basis::basic_solutions`,
/// bit for bit, in the same supports (the shared cross products change no bit).
#[test]
fn enumeration_equals_basic_solutions() {
    let mut state: u64 = 0x1234_5678_9abc_def1;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut compared = 0;
    for case in 0..20 {
        let k = 3 + case % 5;
        let grid = case % 2 == 1;
        let mut c = |s: f64| {
            if grid {
                ((next() * 5.0).floor() - 2.0) * s
            } else {
                (next() * 2.0 - 1.0) * s
            }
        };
        let positions: Vec<[f64; 2]> = (0..k).map(|_| [c(1.0), c(1.0)]).collect();
        let normals: Vec<[f64; 2]> = (0..k)
            .map(|_| loop {
                let n = [c(1.0), c(1.0)];
                if n != [0.0, 0.0] {
                    break n;
                }
            })
            .collect();
        let w = [c(1.0), c(1.0), c(1.0)];
        let g = FloatGrasp { positions, normals };
        let eps = Tolerances::default().rel;
        let Ok((prep, rank)) = prepare_balanced(&g, w, eps) else {
            continue;
        };
        if rank != 3 {
            continue;
        }
        let want = basis::basic_solutions(&prep, rank, eps);
        let s = FloatSetup {
            grasp: g.clone(),
            friction: vec![0.5; k],
            preload: None,
            wrench_vertices: vec![w],
        };
        let d = Data {
            s: &s,
            eps,
            n: 2 * k,
            ws: vec![prepare_wrench(prep)],
            len: vec![1.0; k],
            f0: vec![[0.0; 2]; k],
        };
        let mut got = fold_bases(
            &d,
            0,
            Vec::new,
            |acc: &mut Vec<Sv>, v| acc.push(*v),
            |mut a, b| {
                a.extend(b);
                a
            },
        );
        got.sort_by_key(|v| v.basis);
        assert_eq!(got.len(), want.len(), "case {case}");
        for (a, b) in got.iter().zip(&want) {
            let bs: Vec<usize> = a.basis.iter().map(|&x| x as usize).collect();
            assert_eq!(bs, b.basis);
            let mut y = vec![0.0; 2 * k];
            for t in 0..a.len as usize {
                y[a.idx[t] as usize] = a.val[t];
            }
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&y), bits(&b.y), "case {case}");
            compared += 1;
        }
    }
    assert!(compared > 100, "{compared}");
}

/// [`Low::decide`] against the route's scan itself: candidates in clusters of slacks a
/// fraction of τ apart (chains, exact ties, isolated values), scanned in a random order
/// and folded in another (split in two halves and merged, as threads do). Whenever
/// `decide` answers, the scan ends with that candidate; both outcomes occur.
#[test]
fn low_decides_as_the_scan_or_declines() {
    let mut state: u64 = 0x0dd_ba11;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let tau = 1e-3;
    let (mut answered, mut declined) = (0, 0);
    for _ in 0..2000 {
        let m = 1 + (next() * 60.0) as usize; // up to 32 distinct values: truncation too
                                              // slack −1 − c·τ − j·τ: clusters 3τ apart, within them steps of 0.45τ (chains
                                              // longer than τ when 0 and 1.35 both occur)
        let slacks: Vec<f64> = (0..m)
            .map(|_| {
                let c = (next() * 8.0).floor() * 3.0;
                let j = (next() * 4.0).floor() * 0.45 * (next() < 0.5) as u8 as f64;
                -1.0 - (c + j) * tau
            })
            .collect();
        // candidate t is scanned t-th: its vertex's r is its scan position
        let cand = |t: usize| Cand {
            slack: slacks[t],
            v: Sv {
                r: t as u32,
                len: 0,
                idx: [0; 3],
                val: [0.0; 3],
                user: [0.0; 3],
                basis: [0; 3],
                ord: 0,
            },
            q: 0,
            force: [0.0; 2],
        };
        let mut w = cand(0);
        for t in 1..m {
            if slacks[t] < w.slack - tau {
                w = cand(t);
            }
        }
        let mut order: Vec<usize> = (0..m).collect();
        for i in (1..m).rev() {
            order.swap(i, (next() * (i + 1) as f64) as usize % (i + 1));
        }
        let (mut a, mut b) = (Low::default(), Low::default());
        for (x, &t) in order.iter().enumerate() {
            if x % 2 == 0 {
                a.insert(cand(t))
            } else {
                b.insert(cand(t))
            }
        }
        a.merge(&b);
        match a.decide(tau) {
            Some(Some(c)) => {
                assert_eq!(c.v.r, w.v.r, "{slacks:?}");
                answered += 1;
            }
            Some(None) => panic!("candidates exist"),
            None => declined += 1,
        }
    }
    assert!(
        answered > 200 && declined > 200,
        "{answered} answered, {declined} declined"
    );
}

/// `cmp_sv` is the materialised route's order (`lexicographic` on the dense engine
/// values) on solutions with shared and disjoint supports.
#[test]
fn cmp_sv_is_the_dense_lexicographic_order() {
    let vals = [-2.0, -1.0, 0.5, 1.0, 3.0];
    let mut all = Vec::new();
    for a in 0..4u32 {
        for b in a + 1..5 {
            for (x, y) in [(0, 1), (2, 1), (3, 4), (1, 0)] {
                let mut v = Sv {
                    r: 0,
                    len: 2,
                    idx: [a, b, 0],
                    val: [vals[x], vals[y], 0.0],
                    user: [0.0; 3],
                    basis: [0; 3],
                    ord: 0,
                };
                v.ord = bucket(v.len, v.idx[0], v.val[0], 5) as u64;
                all.push(v);
            }
        }
    }
    let dense = |v: &Sv| {
        let mut y = vec![0.0; 5];
        for t in 0..v.len as usize {
            y[v.idx[t] as usize] = v.val[t];
        }
        y
    };
    let mut seen_less = 0;
    for u in &all {
        for v in &all {
            let want = lexicographic(&dense(u), &dense(v));
            assert_eq!(cmp_sv(u, v), want);
            if u.ord < v.ord {
                assert_eq!(want, Ordering::Less, "the bucket coarsens the order");
            }
            seen_less += (want == Ordering::Less) as usize;
        }
    }
    assert!(seen_less > 100);
}
