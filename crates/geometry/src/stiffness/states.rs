//! The state enumeration: every square system a vertex of some L_X solves, solved once for
//! all topes, with the feasible points it finds and the sign vectors that place them.

use super::line_states::line_states;
use super::Intervals;
use crate::basic::basic_solutions;
use crate::grasp::GraspMatrix;
use crate::linalg::{det3, dot3, null_space, row_reduce};
use crate::signs::{sign_of, SignVector};
use polybound_exact::OrderedField;
use std::collections::{BTreeMap, BTreeSet};

/// How many linear systems [`sharpened_bound`](super::sharpened_bound) solves for these
/// intervals and rank.
pub fn state_systems<F: OrderedField>(iv: &Intervals<F>, rank: usize) -> u128 {
    let max_p = rank.saturating_sub(1).min(2);
    // dp[a][f][i]: ways over the coordinates so far, weighted by the lo/hi options.
    let mut dp = [[[0u128; 3]; 3]; 3];
    dp[0][0][0] = 1;
    for j in 0..iv.len() {
        let opts = options(iv, j).len() as u128;
        let mut next = [[[0u128; 3]; 3]; 3];
        for a in 0..3 {
            for f in 0..3 {
                for i in 0..3 {
                    let v = dp[a][f][i];
                    if v == 0 {
                        continue;
                    }
                    next[a][f][i] = next[a][f][i].saturating_add(v.saturating_mul(opts));
                    if a + 1 + i <= max_p {
                        next[a + 1][f][i] = next[a + 1][f][i].saturating_add(v);
                    }
                    if f < 2 {
                        next[a][f + 1][i] = next[a][f + 1][i].saturating_add(v);
                    }
                    if a + i < max_p {
                        next[a][f][i + 1] = next[a][f][i + 1].saturating_add(v);
                    }
                }
            }
        }
        dp = next;
    }
    let mut total = 0u128;
    for a in 0..3 {
        for i in 0..3 {
            if a + i <= max_p {
                total = total.saturating_add(dp[a][a][i]);
            }
        }
    }
    total
}

/// The values σ_j a lo/hi coordinate can take (one when a = b or b = ∞).
fn options<F: OrderedField>(iv: &Intervals<F>, j: usize) -> Vec<F> {
    match &iv.hi[j] {
        Some(h) if *h != iv.lo[j] => vec![iv.lo[j].clone(), h.clone()],
        _ => vec![iv.lo[j].clone()],
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum State {
    /// lo or hi: y_j = σ_j ḡ_j·p.
    Ends,
    Apex,
    Free,
    Inf,
}

/// A feasible lifted point's y with the signs that say which topes it belongs to.
pub(super) type Candidates<F> = BTreeMap<Vec<F>, BTreeSet<SignVector>>;

/// Records (y, p) if it lies in some L_X: returns false if not.
pub(super) fn record<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    y: Vec<F>,
    p: &[F; 3],
    out: &mut Candidates<F>,
) -> bool {
    let mut s = Vec::with_capacity(y.len());
    for (j, yj) in y.iter().enumerate() {
        let gp = dot3(&g.columns[j], p);
        if gp.is_zero() {
            if yj.is_zero() {
                s.push(0);
            } else if iv.hi[j].is_none() {
                s.push(sign_of(yj));
            } else {
                return false;
            }
        } else {
            // σ = y_j/ḡ_j·p ∈ [lo, hi], without dividing: with t = sign(gp),
            // lo·|gp| ≤ t·y_j ≤ hi·|gp|.
            let t = sign_of(&gp);
            let (ty, agp) = if t > 0 {
                (yj.clone(), gp)
            } else {
                (-yj.clone(), -gp)
            };
            if ty < iv.lo[j].clone() * &agp {
                return false;
            }
            if let Some(h) = &iv.hi[j] {
                if ty > h.clone() * &agp {
                    return false;
                }
            }
            s.push(t);
        }
    }
    let s = SignVector(s);
    let set = out.entry(y).or_default();
    // Keep only the sign vectors no other conforms to (they reach the fewest topes).
    if set.iter().any(|o| o.conforms_to(&s)) {
        return true;
    }
    set.retain(|o| !s.conforms_to(o));
    set.insert(s);
    true
}

/// The unique solution of the system with these rows and right-hand side, or `None`.
pub(super) fn solve_unique<F: OrderedField>(rows: Vec<Vec<F>>, cols: usize) -> Option<Vec<F>> {
    let mut m = rows;
    let pivots = row_reduce(&mut m);
    if pivots.len() != cols || pivots.last() == Some(&cols) {
        return None;
    }
    Some((0..cols).map(|r| m[r][cols].clone()).collect())
}

/// Solves every state system and records the feasible points.
///
/// Per state, p ranges over the subspace {ḡ_j·p = 0 (apex, inf), u·p = 0 (rank 2)} with a
/// basis b_1..b_m, and the unknowns are its coordinates z and the y_j of the free and inf
/// coordinates: Σ_{lo,hi} σ_j ḡ_j (ḡ_j·Bz) + Σ_{free,inf} ḡ_j y_j = −w. With independent
/// constraints that is a 3 × 3 system, solved by Cramer's rule; the corners of the lo/hi
/// choices are walked in Gray-code order, one rank-one update per step.
pub(super) fn enumerate<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    w: &[F; 3],
    rank: usize,
    out: &mut Candidates<F>,
) -> u128 {
    let n = g.dim();
    let cols = &g.columns;
    let u: Option<Vec<F>> = (rank < 3).then(|| {
        let rows: Vec<Vec<F>> = cols.iter().map(|c| c.to_vec()).collect();
        null_space(&rows, 3).swap_remove(0)
    });
    let opts: Vec<Vec<F>> = (0..n).map(|j| options(iv, j)).collect();
    let max_p = rank.saturating_sub(1).min(2);
    let mw = [-w[0].clone(), -w[1].clone(), -w[2].clone()];
    let mut states = vec![State::Ends; n];
    let mut solved: u128 = 0;

    // Depth-first over the coordinates; at a leaf with #apex = #free, run the lo/hi corners.
    fn walk(
        j: usize,
        counts: (usize, usize, usize),
        max_p: usize,
        states: &mut Vec<State>,
        leaf: &mut dyn FnMut(&[State]),
    ) {
        let (a, f, i) = counts;
        if j == states.len() {
            if a == f {
                leaf(states);
            }
            return;
        }
        states[j] = State::Ends;
        walk(j + 1, counts, max_p, states, leaf);
        if a + i < max_p {
            states[j] = State::Apex;
            walk(j + 1, (a + 1, f, i), max_p, states, leaf);
            states[j] = State::Inf;
            walk(j + 1, (a, f, i + 1), max_p, states, leaf);
        }
        if f + i < max_p {
            states[j] = State::Free;
            walk(j + 1, (a, f + 1, i), max_p, states, leaf);
        }
        states[j] = State::Ends;
    }

    let mut leaf = |st: &[State]| {
        let ends: Vec<usize> = (0..n).filter(|&j| st[j] == State::Ends).collect();
        let unknown: Vec<usize> = (0..n)
            .filter(|&j| matches!(st[j], State::Free | State::Inf))
            .collect();
        let two: Vec<usize> = ends
            .iter()
            .copied()
            .filter(|&j| opts[j].len() == 2)
            .collect();
        solved += 1u128 << two.len();
        if rank == 3 && line_states(g, iv, w, st, &ends, &unknown, &two, &opts, out) {
            return;
        }
        // The subspace p lives in.
        let mut cons: Vec<Vec<F>> = (0..n)
            .filter(|&j| matches!(st[j], State::Apex | State::Inf))
            .map(|j| cols[j].to_vec())
            .collect();
        if let Some(u) = &u {
            cons.push(u.clone());
        }
        let basis: Vec<[F; 3]> = if cons.is_empty() {
            (0..3)
                .map(|i| std::array::from_fn(|a| if a == i { F::one() } else { F::zero() }))
                .collect()
        } else {
            null_space(&cons, 3)
                .into_iter()
                .map(|v| [v[0].clone(), v[1].clone(), v[2].clone()])
                .collect()
        };
        let m = basis.len();
        let width = m + unknown.len();
        if rank == 3 && width != 3 {
            return; // dependent constraints: not a vertex state
        }
        // v_j[l] = ḡ_j (ḡ_j·b_l): the column l of the system for σ_j = 1.
        let v: Vec<Vec<[F; 3]>> = (0..n)
            .map(|j| {
                if st[j] != State::Ends {
                    return Vec::new();
                }
                basis
                    .iter()
                    .map(|b| {
                        let t = dot3(&cols[j], b);
                        std::array::from_fn(|a| cols[j][a].clone() * &t)
                    })
                    .collect()
            })
            .collect();
        // K = [Σ σ_j v_j | ḡ_U], by columns.
        let mut k: Vec<[F; 3]> = vec![[F::zero(), F::zero(), F::zero()]; m];
        for &j in &ends {
            if opts[j][0].is_zero() {
                continue;
            }
            for (l, col) in k.iter_mut().enumerate() {
                for a in 0..3 {
                    if !v[j][l][a].is_zero() {
                        col[a] = col[a].clone() + opts[j][0].clone() * &v[j][l][a];
                    }
                }
            }
        }
        let mut high = vec![false; n];
        for step in 0u64..(1u64 << two.len()) {
            if step > 0 {
                let j = two[step.trailing_zeros() as usize];
                let delta = opts[j][1].clone() - &opts[j][0];
                high[j] = !high[j];
                let add = high[j];
                for (l, col) in k.iter_mut().enumerate() {
                    for a in 0..3 {
                        if v[j][l][a].is_zero() {
                            continue;
                        }
                        let d = delta.clone() * &v[j][l][a];
                        col[a] = if add {
                            col[a].clone() + d
                        } else {
                            col[a].clone() - d
                        };
                    }
                }
            }
            let mut full: Vec<[F; 3]> = k.clone();
            full.extend(unknown.iter().map(|&j| cols[j].clone()));
            let x = if width == 3 {
                let d = det3(&full[0], &full[1], &full[2]);
                if d.is_zero() {
                    continue;
                }
                vec![
                    det3(&mw, &full[1], &full[2]) / &d,
                    det3(&full[0], &mw, &full[2]) / &d,
                    det3(&full[0], &full[1], &mw) / &d,
                ]
            } else {
                let rows: Vec<Vec<F>> = (0..3)
                    .map(|a| {
                        full.iter()
                            .map(|c| c[a].clone())
                            .chain([mw[a].clone()])
                            .collect()
                    })
                    .collect();
                match solve_unique(rows, width) {
                    Some(x) => x,
                    None => continue,
                }
            };
            let mut p = [F::zero(), F::zero(), F::zero()];
            for (l, b) in basis.iter().enumerate() {
                if x[l].is_zero() {
                    continue;
                }
                for a in 0..3 {
                    p[a] = p[a].clone() + x[l].clone() * &b[a];
                }
            }
            let mut y = vec![F::zero(); n];
            for &j in &ends {
                let sigma = &opts[j][usize::from(high[j])];
                if !sigma.is_zero() {
                    y[j] = sigma.clone() * &dot3(&cols[j], &p);
                }
            }
            for (idx, &j) in unknown.iter().enumerate() {
                y[j] = x[m + idx].clone();
            }
            record(g, iv, y, &p, out);
        }
    };
    walk(0, (0, 0, 0), max_p, &mut states, &mut leaf);

    // p = 0: basic solutions on the columns with b_j = ∞.
    let inf: Vec<usize> = (0..n).filter(|&j| iv.hi[j].is_none()).collect();
    let zero = [F::zero(), F::zero(), F::zero()];
    if inf.is_empty() {
        if w.iter().all(|x| x.is_zero()) {
            record(g, iv, vec![F::zero(); n], &zero, out);
        }
    } else {
        let sub = GraspMatrix::from_columns(inf.iter().map(|&j| cols[j].clone()).collect());
        if sub.balances(w) {
            for b in basic_on(&sub, w) {
                solved += 1;
                let mut y = vec![F::zero(); n];
                for (idx, &j) in inf.iter().enumerate() {
                    y[j] = b[idx].clone();
                }
                record(g, iv, y, &zero, out);
            }
        }
    }
    solved
}

/// Basic solutions of `sub` y = −w for any rank of `sub` (w in its range).
fn basic_on<F: OrderedField>(sub: &GraspMatrix<F>, w: &[F; 3]) -> Vec<Vec<F>> {
    let r = sub.rank();
    if r >= 2 {
        return basic_solutions(sub, w).into_iter().map(|s| s.y).collect();
    }
    // rank 0 (no columns) or 1: single columns that solve it.
    let n = sub.dim();
    let mut out = Vec::new();
    if r == 0 {
        out.push(vec![F::zero(); n]);
        return out;
    }
    for j in 0..n {
        let c = &sub.columns[j];
        let Some(i) = (0..3).find(|&i| !c[i].is_zero()) else {
            continue;
        };
        let t = -w[i].clone() / &c[i];
        if (0..3).all(|a| (c[a].clone() * &t + &w[a]).is_zero()) {
            let mut y = vec![F::zero(); n];
            y[j] = t;
            out.push(y);
        }
    }
    out
}
