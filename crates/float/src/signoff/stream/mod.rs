//! The streaming fast path of [`crate::signoff::sign_off`]: the same report, bit for bit,
//! without a stored vertex list — or `None` where it cannot prove that, and then the caller
//! runs the materialised route.
//!
//! This is the f64 mirror of the exact streaming sign-off (`polybound_signoff::stream`). A basic solution has at most three
//! nonzero coordinates, so it is kept as its support and values (`Sv`, `Copy`, a few dozen
//! bytes) and folded into running per-contact state as it is produced; nothing of size
//! C(2k, 3) × 2k is ever held.
//!
//! # Same arithmetic
//!
//! Each basic solution is computed with the operations of `basis::basic_solutions`, in the
//! same order (Cramer's rule as dot products with cross products, the same determinant test,
//! residual test and zero snap ζ(ŷ) = ε·max(1, |ŷ|∞)); only the cross products ĝ_j × ĝ_l,
//! −ŵ × ĝ_l and ĝ_j × (−ŵ) are computed once and shared, which gives the same bits. Engine
//! values go to user units with the same `ŷ_j · (s_w / c_j) + 0` of `Prepared::to_user_units`.
//! Every later decision (extremes, slacks against τ, ratios) is then the materialised
//! route's comparison on the same doubles.
//!
//! # Which basic solutions the merge joins (no window but one)
//!
//! The materialised route merges solutions within max(ζ(p), ζ(q)) of each other in every
//! coordinate (`signoff::merge_with_bases`). The fast path **declines if some nonzero (snapped)
//! coordinate of some solution is at most 2ζ of its solution** (the near-zero window). Outside
//! it, two solutions with different supports are never merged: take j in one support and
//! not the other, say p_j ≠ 0 = q_j; if ζ(q) ≤ 2ζ(p) then |p_j − q_j| = |p_j| > 2ζ(p) ≥
//! max(ζ(p), ζ(q)); if ζ(q) > 2ζ(p) then |q|∞ > 2·max(1, |p|∞) and at q's largest coordinate
//! m, |q_m − p_m| > |q|∞/2 > ε|q|∞ = ζ(q) (for ε ≤ 1/4; a larger ε declines). Hence
//! - a nondegenerate solution (three nonzeros: its support is its basis, so no other
//!   solution shares it) is a vertex of its own, with its own basis;
//! - degenerate solutions (fewer nonzeros) merge only with solutions of the same support and
//!   wrench vertex. They are collected (bit-identical copies once, with the least basis) and
//!   each group is merged by the materialised rule itself: lexicographic order, ties in
//!   enumeration order, p joins the latest kept q within max(ζ(p), ζ(q)) with q₁ ≥ p₁ − ω
//!   (ω the largest ζ of all solutions, computed as the route computes it), a cluster keeps
//!   its first value and its least basis. Bit-identical copies always join the same cluster
//!   (they are adjacent in that order), so keeping one of them with the least basis changes
//!   nothing.
//!
//! So the vertex set, every value and every basis are the materialised route's. The list
//! order (wrench vertex, then lexicographic by engine value, exact `total_cmp`) is a total
//! order on these sparse values (`cmp_sv`); no vertex equals another.
//!
//! # The other windows
//!
//! - **Worst violation per contact.** The route scans the list and lets a candidate displace
//!   the current worst only if its slack is smaller by more than τ_i (separations first):
//!   order-dependent when slacks lie within τ_i. Per contact and class the fast path keeps
//!   the 16 least distinct slack values, each with its first candidate in scan order (list
//!   order, then inequality order) (`Low`). If the t least values v₁ < … < v_t lie within
//!   τ_i of each other (v₁ ≥ v_t − τ_i) and v_t < v_{t+1} − τ_i for some t, the route ends
//!   with the first candidate among those t values, whatever the order of the others (the
//!   first of them to arrive displaces any greater candidate, and none displaces it).
//!   **Otherwise the fast path declines.** Grids, whose exactly equal slacks arrive as
//!   values a few ulps apart, are the common case of t > 1. The choice among contacts is the
//!   route's own loop on these per-contact results.
//! - **Preload scale.** The route returns `Err` on a non-finite ratio and `Ok(None)` on an
//!   infeasible zero-preload inequality, whichever comes first in the list: the fast path
//!   **declines on any non-finite ratio**, and the rest (max, min, flags) is order-free.
//! - **Underflow.** A nonzero engine value whose user value is 0 (or not finite) declines:
//!   "touching a coordinate" must mean the same in both units (and the route errs on
//!   overflow).
//! - rank 2, a tolerance ε > 1/4: decline.
//!
//! Extremes need no window: min/max with "first in list order" on ties are order-free on
//! the same doubles; coordinates a vertex does not touch are 0 there, and the first vertex
//! missing a coordinate (or contact) is kept in O(1) space by `Excluding`. τ_i comes from
//! `SlackTolerances::new` on the one vertex attaining the load scale (a max, the same).
//! Errors the route would give first (validation, an unbalanced wrench vertex before any
//! declined one, no basic solution at all, a simplex failure of the witness) are returned
//! as the same `Err`.
//!
//! # Work
//!
//! Three enumerations of the C(2k, 3) bases per wrench vertex (split over threads with rayon):
//! (1) the load scale, the declines and the degenerate set; (2) extremes, verdict, counts,
//! preload scale, once τ is known; (3) the 1-based positions of the ≤ 3k named vertices,
//! each solution placed among them by its bucket (O(1) when the bucket names none, else a
//! binary search). O(1) amortised work per basis and per pass (a violation costs at most
//! O(`LOW`) when it is among the least slacks so far), O(k) state per thread besides the
//! degenerate set; the stiffness witness is the route's own (topes, O(k³)), and the
//! degenerate clusters cost O(g²) per group of g distinct values. The declines only make
//! the fast path answer less often: `crates/crosscheck/tests/float_signoff_fast.rs` compares both routes.
//!
//! # Layout
//!
//! This file holds the entry points ([`fast_sign_off`], [`fast_sign_off_with`]) and the
//! steps that turn the passes into the report; the parts follow the seams of the exact
//! stream it mirrors: `bases` (the sparse solution `Sv`, the list order and the basis
//! enumeration; cf. `polybound_kernel::stream`), `scan` (pass 1: the load scale, the declines
//! and the degenerate clusters), `state` (pass 2's running results, `Low` and `State`),
//! `excluding` (`Excluding`) and `positions` (`count_before`).

mod bases;
mod excluding;
mod positions;
mod scan;
mod state;

use crate::signoff::{
    self as fs, FloatEvaluation, FloatExtremes, FloatPreloadScale, FloatSetup, FloatSignoff,
    FloatVertex, FloatViolation, Inequality, SignoffError, SlackTolerances,
};
use crate::{prepare_balanced, FloatError, Tolerances};
use bases::{cmp_sv, dense, fold_bases, prepare_wrench, Data, Sv};
use positions::count_before;
use scan::{merge_group, Scan};
use state::{Cand, State};
use std::cmp::Ordering;
use std::collections::HashMap;

// The private items the unit tests (`tests.rs`, `use super::*`) reach.
#[cfg(test)]
use bases::bucket;
#[cfg(test)]
use state::Low;

/// A sign-off from the fast path: `signoff.vertices` holds only the vertices the results
/// name (in list order, so indices compare as in the full list); `index[i]` is the 0-based
/// position of `signoff.vertices[i]` in the full list of `vertex_count` vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct FastFloatSignoff {
    pub signoff: FloatSignoff,
    pub index: Vec<usize>,
    pub vertex_count: usize,
}

/// The sign-off of `s` by the streaming path: `Ok(Some)` equal to [`fs::sign_off`] (but for
/// the vertex list, see [`FastFloatSignoff`]), `Ok(None)` when a decision falls in a window
/// where the routes could differ (module doc), `Err` exactly where [`fs::sign_off`] errs
/// first.
pub fn fast_sign_off(
    s: &FloatSetup,
    tol: &Tolerances,
) -> Result<Option<FastFloatSignoff>, SignoffError> {
    fast_sign_off_with(s, tol, FloatFastOptions::default())
}

/// What [`fast_sign_off_with`] computes besides the verdict, extremes, counts and scales
/// (`check --summary` and `check --batch` print neither).
#[derive(Clone, Copy, Debug)]
pub struct FloatFastOptions {
    /// The stiffness witness of a failure (else `stiffness_witness` is `None`).
    pub witness: bool,
    /// The named vertices' positions in the full list, a third enumeration (else `index`
    /// is all zeros).
    pub positions: bool,
}

impl Default for FloatFastOptions {
    fn default() -> Self {
        FloatFastOptions {
            witness: true,
            positions: true,
        }
    }
}

/// [`fast_sign_off`] computing only what `opts` asks for besides the verdict.
pub fn fast_sign_off_with(
    s: &FloatSetup,
    tol: &Tolerances,
    opts: FloatFastOptions,
) -> Result<Option<FastFloatSignoff>, SignoffError> {
    let eps = fs::validate(s, tol)?;
    if !(eps <= 0.25) {
        return Ok(None);
    }
    let k = s.contacts();
    let mut data = Data {
        s,
        eps,
        n: 2 * k,
        ws: Vec::with_capacity(s.wrench_vertices.len()),
        len: s.grasp.normals.iter().map(|n| n[0].hypot(n[1])).collect(),
        f0: s.preload_or_zero(),
    };
    // Pass 1, wrench vertex by wrench vertex as `fs::vertices` goes (its errors first).
    let mut scan = Scan::default();
    for (r, &w) in s.wrench_vertices.iter().enumerate() {
        let (prep, rank) = match prepare_balanced(&s.grasp, w, eps) {
            Ok(x) => x,
            Err(FloatError::Unbalanced) => {
                return Err(SignoffError::Unbalanced {
                    wrench_vertex: r,
                    rank: 2,
                })
            }
            Err(e) => return Err(e.into()),
        };
        if rank != 3 {
            return Ok(None);
        }
        data.ws.push(prepare_wrench(prep));
        let d = &data;
        let part = fold_bases(d, r, Scan::default, |acc, v| acc.add(d, v), Scan::merge);
        if part.decline {
            return Ok(None);
        }
        scan = scan.merge(part);
    }
    let d = &data;
    // The degenerate clusters, by wrench vertex and support.
    let mut groups: HashMap<(u32, u8, [u32; 3]), Vec<Sv>> = HashMap::new();
    for v in scan.degenerate.values() {
        groups.entry((v.r, v.len, v.idx)).or_default().push(*v);
    }
    let omega = scan.omega;
    let mut reps: Vec<Sv> = groups
        .into_values()
        .flat_map(|g| merge_group(g, eps, omega))
        .collect();
    reps.sort_by(cmp_sv);
    for v in &reps {
        scan.fold_load(Scan::physical(d, v), v);
    }
    let vertex_count = scan.nondegenerate + reps.len();
    let Some((_, load_vertex)) = scan.load.or_else(|| reps.first().map(|v| (0.0, *v))) else {
        return Err(FloatError::InvalidInput(
            "no basic solution passed the residual test: the grasp is too ill-conditioned for f64"
                .into(),
        )
        .into());
    };
    let tolerances =
        SlackTolerances::new(eps, &s.grasp, &s.friction, &[dense(d, &load_vertex)], &d.f0);

    // Pass 2.
    let tl = &tolerances;
    let mut state = State::new(k);
    for r in 0..d.ws.len() {
        let part = fold_bases(
            d,
            r,
            || State::new(k),
            |acc, v| {
                if v.len == 3 {
                    acc.add(d, tl, v)
                }
            },
            |a, b| a.merge(b, d),
        );
        state = state.merge(part, d);
    }
    for v in &reps {
        state.add(d, tl, v);
    }
    if state.decline || state.count != vertex_count {
        return Ok(None);
    }

    // Extremes, as (value, vertex).
    let mut targets: Vec<Sv> = Vec::new();
    let mut ext_raw = Vec::with_capacity(k);
    for i in 0..k {
        let zn = state.coord.missing(2 * i as u32 + 1);
        let mn = match (state.min_n[i], zn) {
            (Some((a, v)), _) if a < 0.0 => (a, v),
            (_, Some(z)) => (0.0, z),
            (Some(x), None) => x,
            (None, None) => return Ok(None),
        };
        let mt = match state.max_t[i] {
            Some(x) => x,
            None => match state.coord.g {
                Some(g) => (0.0, g),
                None => return Ok(None),
            },
        };
        targets.push(mn.1);
        targets.push(mt.1);
        ext_raw.push((mn, mt));
    }
    // Worst violation per contact: touching vertices vs the preload alone at the first
    // vertex not touching the contact.
    let mut per_raw: Vec<Option<Cand>> = Vec::with_capacity(k);
    let mut base_fails = 0usize;
    for i in 0..k {
        let mut worst = state.worst[i].clone();
        let ft = d.f0[i][0] + 0.0 + 0.0;
        let fnn = d.f0[i][1] + 0.0 + 0.0;
        let tau = tolerances.slack[i];
        let untouched = vertex_count - state.touched[i];
        if let Some(z) = state.contact.missing(i as u32) {
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let sl = q.slack(s.friction[i], ft, fnn);
                if sl < -tau {
                    base_fails += untouched;
                    let class = (q != Inequality::Normal) as usize;
                    worst[class].insert(Cand {
                        slack: sl,
                        v: z,
                        q: qi as u8,
                        force: [ft, fnn],
                    });
                }
            }
        }
        // a separation outranks every slip (the route's `precedes`)
        let class = if worst[0].list.is_empty() { 1 } else { 0 };
        let Some(pick) = worst[class].decide(tau) else {
            return Ok(None);
        };
        if let Some(b) = &pick {
            targets.push(b.v);
        }
        per_raw.push(pick);
    }
    targets.sort_by(cmp_sv);
    targets.dedup_by(|a, b| cmp_sv(a, b) == Ordering::Equal);
    let pos = |v: &Sv| targets.partition_point(|t| cmp_sv(t, v) == Ordering::Less);
    let vertices: Vec<FloatVertex> = targets.iter().map(|v| dense(d, v)).collect();
    let extremes: Vec<FloatExtremes> = ext_raw
        .iter()
        .map(|&((mn, vn), (mt, vt))| FloatExtremes {
            min_normal: mn + 0.0,
            min_normal_at: pos(&vn),
            max_tangential: mt,
            max_tangential_at: pos(&vt),
        })
        .collect();
    let per_contact: Vec<Option<FloatViolation>> = per_raw
        .iter()
        .enumerate()
        .map(|(i, b)| {
            b.map(|b| FloatViolation {
                vertex: pos(&b.v),
                contact: i,
                inequality: Inequality::ALL[b.q as usize],
                slack: b.slack,
                force: b.force,
            })
        })
        .collect();
    // The overall worst: the route's own loop over the per-contact results.
    let evaluation = FloatEvaluation {
        worst: fs::overall_worst(&per_contact, &tolerances),
        per_contact,
        violations: state.fails + base_fails,
    };
    // Preload scale: the route's fold, in another order (max and min are order-free).
    let preload_scale = if state.infeasible {
        None
    } else {
        let mut lower = 0.0_f64;
        let mut upper: Option<f64> = None;
        let mut fold = |a: f64, r: f64| {
            if a > 0.0 {
                lower = lower.max(r);
            } else if !matches!(upper, Some(u) if u <= r) {
                upper = Some(r);
            }
        };
        for i in 0..k {
            let untouched = vertex_count > state.touched[i];
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let a = q.slack(s.friction[i], d.f0[i][0], d.f0[i][1]);
                if a.abs() <= tolerances.preload_slack[i] {
                    continue;
                }
                if let Some(r) = state.ratio[i][qi] {
                    fold(a, r);
                }
                if untouched {
                    // b = 0 at a vertex off the contact
                    fold(a, -0.0 / a + 0.0);
                }
            }
        }
        match upper {
            Some(u) if u < lower - tolerances.rel * lower.max(u.abs()) => None,
            greatest => Some(FloatPreloadScale {
                least: lower,
                greatest: greatest.map(|u| u.max(lower)),
            }),
        }
    };
    let lemma = fs::lemma_5_1(&extremes, &s.friction, s.preload.as_deref(), eps);
    // The witness (one LP and the topes) and the positions (a third enumeration) are
    // independent: side by side.
    let witness = || {
        evaluation
            .worst
            .as_ref()
            .filter(|_| opts.witness)
            .map(|v| {
                let vx = &vertices[v.vertex];
                fs::stiffness_witness(&s.grasp, &vx.y, s.wrench_vertices[vx.wrench_vertex], tol)
            })
            .transpose()
    };
    let positions = || {
        let mut before = vec![0usize; targets.len() + 1];
        if !opts.positions {
            return before;
        }
        for r in 0..d.ws.len() {
            for (a, b) in before.iter_mut().zip(count_before(d, r, &targets)) {
                *a += b;
            }
        }
        for v in &reps {
            before[targets.partition_point(|t| cmp_sv(t, v) != Ordering::Greater)] += 1;
        }
        before
    };
    let (stiffness_witness, before) = rayon::join(witness, positions);
    let stiffness_witness = stiffness_witness?;
    // before[t] counts the vertices v with exactly t targets ≤ v; the vertices before
    // target t are those with at most t targets ≤ them.
    let mut index = Vec::with_capacity(targets.len());
    let mut acc = 0;
    for b in before.iter().take(targets.len()) {
        acc += b;
        index.push(acc);
    }
    Ok(Some(FastFloatSignoff {
        signoff: FloatSignoff {
            vertices,
            extremes,
            evaluation,
            preload_scale,
            lemma_5_1: lemma,
            stiffness_witness,
            tolerances,
        },
        index,
        vertex_count,
    }))
}

#[cfg(test)]
mod tests;
