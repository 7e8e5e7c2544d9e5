//! Topes of the central arrangement {p ∈ R^W : ḡ_j · p = 0} over the active coordinates j
//! with a nonzero column (docs/math.md facts 1 and 7): the closed orthants closure(V) occupies,
//! in any wrench dimension (the planar grasps use the faster great-circle sweep,
//! [`crate::sweep`]; this is their cross-check and the spatial route).
//!
//! A tope is written over all coordinates; an inactive coordinate (the tangential ones of
//! a frictionless contact, whose column is zero) has sign 0 in every tope.
//!
//! # Algorithm: incremental construction
//! Hyperplanes are added one at a time, keeping every tope of the arrangement built so far
//! together with a point p strictly inside it. When hyperplane j is added, a tope whose
//! point has ḡ_j·p ≠ 0 keeps that side for free (p is still strictly inside the refined
//! cell); the other side — both sides when ḡ_j·p = 0 — exists iff the exact LP
//!   free p ∈ R^W,  X_i ḡ_i·p ≥ 1 (the hyperplanes so far),  s ḡ_j·p ≥ 1
//! is feasible (open cones are invariant under scaling, so "> 0" may be written "≥ 1"), and
//! its solution is the new cell's interior point. Every tope of the refined arrangement
//! restricts to a tope of the coarser one, so nothing is missed; parallel or repeated
//! hyperplanes (the LP of the impossible side is infeasible) and rank < W (cells are then
//! products with a line space, which the free p absorbs) need no special case.
//!
//! # Cost
//! With T_j topes after j hyperplanes, step j solves at most T_{j−1} LPs (2 for a cell whose
//! point lies on the new hyperplane, which happens only for the first hyperplane and for
//! degenerate data), each with j rows and W free variables (2W standard-form columns plus
//! j slacks). T_n ≤ 2 Σ_{i<r} C(n−1, i) = O(n^{r−1}) for n hyperplanes of rank r ≤ W
//! (equality in general position), so at most n·T_n LPs of ≤ n rows.
//! [`topes_brute_force`] (2ⁿ LPs of n rows) is the reference for tests.

use crate::grasp::GraspMatrix;
use crate::signs::{sign_of, SignVector};
use polybound_exact::OrderedField;
use polybound_simplex::{Outcome, Problem, Relation};

pub(crate) fn dot<F: OrderedField, const W: usize>(a: &[F; W], p: &[F; W]) -> F {
    a.iter().zip(p).fold(
        F::zero(),
        |s, (x, y)| if x.is_zero() { s } else { s + x.clone() * y },
    )
}

/// A point p with s_i ḡ_{j_i}·p ≥ 1 for every (j_i, s_i) in `sides`, if there is one.
pub fn strict_point<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    sides: &[(usize, i8)],
) -> Option<[F; W]> {
    let mut lp = Problem::new(W);
    for v in 0..W {
        lp.set_free(v);
    }
    for &(j, s) in sides {
        let s = F::from_i64(s as i64);
        let row: Vec<(usize, F)> = (0..W)
            .filter(|&r| !g.columns[j][r].is_zero())
            .map(|r| (r, s.clone() * &g.columns[j][r]))
            .collect();
        lp.add_constraint(row, Relation::Ge, F::one());
    }
    match lp.solve() {
        Outcome::Optimal(sol) => Some(std::array::from_fn(|i| sol.x[i].clone())),
        _ => None,
    }
}

/// The topes with an interior point each, in the order of construction.
pub fn topes_with_points<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
) -> Vec<(SignVector, [F; W])> {
    let hyps = g.hyperplanes();
    // Each cell: its signs on hyps[..done] and a strict interior point.
    let mut cells: Vec<(Vec<i8>, [F; W])> = vec![(Vec::new(), std::array::from_fn(|_| F::zero()))];
    for (done, &j) in hyps.iter().enumerate() {
        let mut next = Vec::with_capacity(cells.len() * 2);
        for (signs, p) in cells {
            let here = sign_of(&dot(&g.columns[j], &p));
            for s in [1i8, -1] {
                if here == s {
                    let mut t = signs.clone();
                    t.push(s);
                    next.push((t, p.clone()));
                    continue;
                }
                let mut sides: Vec<(usize, i8)> = hyps[..done]
                    .iter()
                    .copied()
                    .zip(signs.iter().copied())
                    .collect();
                sides.push((j, s));
                if let Some(q) = strict_point(g, &sides) {
                    let mut t = signs.clone();
                    t.push(s);
                    next.push((t, q));
                }
            }
        }
        cells = next;
    }
    cells
        .into_iter()
        .map(|(signs, p)| (spread(g.dim(), &hyps, &signs), p))
        .collect()
}

/// Signs on the hyperplanes written over all coordinates (0 elsewhere).
fn spread(n: usize, hyps: &[usize], signs: &[i8]) -> SignVector {
    let mut out = vec![0i8; n];
    for (&j, &s) in hyps.iter().zip(signs) {
        out[j] = s;
    }
    SignVector(out)
}

/// The sorted tope sign vectors (see the module doc for the algorithm and its cost).
pub fn topes<F: OrderedField, const W: usize>(g: &GraspMatrix<F, W>) -> Vec<SignVector> {
    let mut out: Vec<SignVector> = topes_with_points(g).into_iter().map(|(s, _)| s).collect();
    out.sort();
    out
}

/// The reference: every one of the 2ⁿ sign vectors over the n hyperplanes, one LP each.
/// For tests (n ≤ 12 or so); `None` when n > 20.
pub fn topes_brute_force<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
) -> Option<Vec<SignVector>> {
    let hyps = g.hyperplanes();
    let n = hyps.len();
    if n > 20 {
        return None;
    }
    let mut out = Vec::new();
    for mask in 0u32..(1u32 << n) {
        let signs: Vec<i8> = (0..n)
            .map(|i| if mask >> i & 1 == 1 { -1 } else { 1 })
            .collect();
        let sides: Vec<(usize, i8)> = hyps.iter().copied().zip(signs.iter().copied()).collect();
        if strict_point(g, &sides).is_some() {
            out.push(spread(g.dim(), &hyps, &signs));
        }
    }
    out.sort();
    Some(out)
}
