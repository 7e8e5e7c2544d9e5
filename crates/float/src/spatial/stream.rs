//! The 3-D float sign-off by the stream: the results of [`sign_off3`](super::sign_off3) on
//! the vertex list, with the basic solutions folded as they are produced and only the
//! vertices the results name held (the `spatial` module doc, "sign-off"; docs/spatial.md,
//! "The float mirror and the cross-check", "Streamed `check`").
//!
//! The per-contact extremes do not depend on the force scale F; the verdicts, the worst
//! violation and the preload scales do, through tolerances made of F_y (the largest
//! physical force change over the vertices), which is known only at the end. So the first
//! pass folds the extremes and keeps a running F_y; every time F_y grows it starts the
//! F-dependent results afresh at that vertex, whose results are then those of the final
//! F_y. If the last growth was at vertex i_F > 0, a second pass enumerates again (the same
//! order, the same deduplication) up to vertex i_F and folds the vertices before it with
//! the final scales; its results come first ([`Verdicts::then`]). Every tolerance and
//! comparison is the listed route's, so the results are the same, bit for bit (tested
//! against it).
//!
//! Memory: O(k) for the results and the named vertices, and the deduplication's state
//! ([`Dedup`]: the kept solutions that are not separated, and with several wrench
//! vertices the kept solutions with r nonzeros). Work: one enumeration, and the part of a
//! second one before the last growth of F_y.

use super::basic::for_each_basic_solution;
use super::cones::Frame;
use super::evaluate::{
    fold_extremes, new_extremes, preload_scale_of, validate3, vertex_scale, Scales, Verdicts,
};
use super::grasp::{prepare, rank_and_balance};
use super::vertices::{Dedup, FloatVertex3};
use super::{ensure_finite, FloatSetup3, FloatSignoff3};
use crate::{FloatError, Tolerances};
use std::ops::ControlFlow;

/// A 3-D float sign-off from the stream: `signoff.vertices` holds the named vertices (in
/// list order), `index[i]` the 0-based position of `signoff.vertices[i]` in the full list
/// of `vertex_count` vertices (what [`sign_off3`](super::sign_off3) lists).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatStreamSignoff3 {
    pub signoff: FloatSignoff3,
    pub index: Vec<usize>,
    pub vertex_count: usize,
}

impl FloatStreamSignoff3 {
    /// The named vertex at 0-based list position `at`.
    pub fn vertex(&self, at: usize) -> Option<&FloatVertex3> {
        let i = self.index.binary_search(&at).ok()?;
        self.signoff.vertices.get(i)
    }
}

/// A held copy of one vertex (its buffers reused when another vertex takes its place).
#[derive(Clone, Debug, Default)]
struct Slot {
    at: Option<usize>,
    vertex: FloatVertex3,
}

impl Slot {
    fn hold(&mut self, at: usize, r: usize, basis: &[usize], y: &[f64]) {
        if self.at == Some(at) {
            return;
        }
        self.at = Some(at);
        self.vertex.wrench_vertex = r;
        self.vertex.basis.clear();
        self.vertex.basis.extend_from_slice(basis);
        self.vertex.y.clear();
        self.vertex.y.extend_from_slice(y);
    }
}

/// Each kept vertex of the listed route, in list order, until `f` breaks: `f(position,
/// wrench vertex, basis, y)` (y in the caller's units). Errors as `vertices3`'s; a
/// non-finite kept value is reported after the enumeration, as there.
fn for_each_vertex(
    s: &FloatSetup3,
    eps: f64,
    mut f: impl FnMut(usize, usize, &[usize], &[f64]) -> ControlFlow<()>,
) -> Result<usize, FloatError> {
    let g = &s.grasp;
    let mut dedup = Dedup::new(3 * g.contacts.len(), eps, s.wrench_vertices.len() > 1);
    let mut user = Vec::with_capacity(3 * g.contacts.len());
    let (mut count, mut finite, mut stopped) = (0usize, true, false);
    for (r, &w) in s.wrench_vertices.iter().enumerate() {
        let prep = prepare(g, Some(w))?;
        let rank = rank_and_balance(&prep, eps, true)?;
        for_each_basic_solution(&prep, rank, eps, |basis, y| {
            prep.to_user_units_into(y, &mut user);
            if !dedup.offer(basis, rank, &user) {
                return ControlFlow::Continue(());
            }
            finite &= user.iter().all(|x| x.is_finite());
            count += 1;
            let flow = f(count - 1, r, basis, &user);
            stopped = flow.is_break();
            flow
        });
        if stopped {
            break;
        }
    }
    if !finite {
        // vertices3's error, after the enumeration as there.
        ensure_finite([f64::INFINITY].iter())?;
    }
    Ok(count)
}

/// The 3-D sign-off of [`sign_off3`](super::sign_off3) by the stream (module doc).
/// `Unbalanced` when no basic solution is accepted.
pub fn stream_sign_off3(
    s: &FloatSetup3,
    tol: &Tolerances,
) -> Result<FloatStreamSignoff3, FloatError> {
    let eps = validate3(s, tol)?;
    let contacts = &s.grasp.contacts;
    let k = contacts.len();
    let f0 = s.preload.clone().unwrap_or_else(|| vec![[0.0; 3]; k]);
    let frames: Vec<Frame> = contacts.iter().map(Frame::of).collect();
    let f_0 = preload_scale_of(&frames, &f0);
    let mut extremes = new_extremes(k);
    let mut held = vec![Slot::default(); 2 * k];
    let mut worst = Slot::default();
    let mut f_y = 0.0_f64;
    let mut scales = Scales::new(eps, f_y, f_0);
    let mut suffix = Verdicts::new(k);
    let mut suffix_from = 0;
    let count = for_each_vertex(s, eps, |vi, r, basis, y| {
        let size = vertex_scale(&frames, y);
        if size > f_y {
            f_y = size;
            scales = Scales::new(eps, f_y, f_0);
            suffix = Verdicts::new(k);
            suffix_from = vi;
        }
        fold_extremes(&mut extremes, &frames, vi, y);
        for (i, e) in extremes.iter().enumerate() {
            if e.min_normal_at == vi {
                held[2 * i].hold(vi, r, basis, y);
            }
            if e.max_tangential_at == vi {
                held[2 * i + 1].hold(vi, r, basis, y);
            }
        }
        suffix.add(s, &frames, &f0, &scales, vi, y);
        if suffix.worst_vertex() == Some(vi) {
            worst.hold(vi, r, basis, y);
        }
        ControlFlow::Continue(())
    })?;
    if count == 0 {
        return Err(FloatError::Unbalanced);
    }
    let mut verdicts = suffix;
    if suffix_from > 0 {
        let mut prefix = Verdicts::new(k);
        let mut prefix_worst = Slot::default();
        for_each_vertex(s, eps, |vi, r, basis, y| {
            if vi == suffix_from {
                return ControlFlow::Break(());
            }
            prefix.add(s, &frames, &f0, &scales, vi, y);
            if prefix.worst_vertex() == Some(vi) {
                prefix_worst.hold(vi, r, basis, y);
            }
            ControlFlow::Continue(())
        })?;
        verdicts = prefix.then(verdicts);
        if prefix_worst.at.is_some() && verdicts.worst_vertex() == prefix_worst.at {
            worst = prefix_worst;
        }
    }
    // The named vertices, once each, in list order.
    let mut named: Vec<&Slot> = held.iter().chain(std::iter::once(&worst)).collect();
    named.retain(|h| {
        h.at.is_some()
            && (h.at == verdicts.worst_vertex()
                || extremes
                    .iter()
                    .any(|e| Some(e.min_normal_at) == h.at || Some(e.max_tangential_at) == h.at))
    });
    named.sort_by_key(|h| h.at);
    named.dedup_by_key(|h| h.at);
    let index = named.iter().filter_map(|h| h.at).collect();
    let vertices = named.into_iter().map(|h| h.vertex.clone()).collect();
    Ok(FloatStreamSignoff3 {
        signoff: verdicts.finish(vertices, extremes, &scales),
        index,
        vertex_count: count,
    })
}
