//! `bound --summary`: counts and per-coordinate extremes of P̄(w) for one wrench, in O(k)
//! memory (no pieces, no vertex list), and the counts the size guards of the full report
//! need. Exact only: the stream (the kernel's filtered basis enumeration) where it has a
//! basis, else every basic solution (docs/math.md fact 3).

use crate::bound::chosen_wrenches;
use crate::{grasp_matrix, CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::topes::tope_count;
use polybound_geometry::{basic_solutions, GraspMatrix};
use polybound_model::summary::BoundSummary;
use polybound_model::{coordinate_labels, Grasp};
use std::collections::BTreeSet;

/// The one wrench the summary is for (the file's, a set's vertex, or its nominal wrench),
/// with how it was chosen; errors name their field.
pub fn summary_wrench(
    g: &Grasp<Quadratic>,
    engine: Engine,
    wrench_vertex: Option<usize>,
) -> Result<([Quadratic; 3], String), CoreError> {
    if engine == Engine::Float {
        return Err(CoreError::at("", "--summary is exact: drop --engine float"));
    }
    if crate::stiffness::is_known(g) {
        return Err(CoreError::at(
            "stiffness",
            "--summary covers the unrestricted bound P̄; drop --summary for the stiffness-sharpened bound, or drop the file's stiffness knowledge",
        ));
    }
    let (ws, choice) = chosen_wrenches(g, wrench_vertex, false)?;
    Ok((ws[0].clone(), choice))
}

/// The summary report of P̄ for the wrench [`summary_wrench`] chooses.
pub fn bound_summary(
    g: &Grasp<Quadratic>,
    engine: Engine,
    wrench_vertex: Option<usize>,
) -> Result<BoundSummary<String>, CoreError> {
    let (w, choice) = summary_wrench(g, engine, wrench_vertex)?;
    match g.radicand {
        None => build::<Rational>(g, &w, choice),
        Some(_) => build::<Quadratic>(g, &w, choice),
    }
}

/// The number of distinct vertices of P̄(w), counted by the stream; `None` where the
/// stream has no basis (the caller bounds it by the number of bases).
pub fn vertex_count(g: &Grasp<Quadratic>, w: &[Quadratic; 3]) -> Option<usize> {
    match g.radicand {
        None => {
            let (gm, wf) = in_field::<Rational>(g, w);
            streamed(&gm, &wf).map(|s| s.0)
        }
        Some(_) => {
            let (gm, wf) = in_field::<Quadratic>(g, w);
            streamed(&gm, &wf).map(|s| s.0)
        }
    }
}

/// Σ over the pieces of P̄(w) of their vertex counts (what the in-memory report lists),
/// counted by the lean route (`geometry::lean`, which holds the vertices once); `None`
/// when w is not balanced.
pub fn piece_vertex_entries(g: &Grasp<Quadratic>, w: &[Quadratic; 3]) -> Option<u64> {
    fn entries<F: OrderedField>(g: &Grasp<Quadratic>, w: &[Quadratic; 3]) -> Option<u64> {
        let (gm, wf) = in_field::<F>(g, w);
        polybound_geometry::lean::lean_bound(&gm, &wf)
            .ok()
            .map(|b| b.entry_count() as u64)
    }
    match g.radicand {
        None => entries::<Rational>(g, w),
        Some(_) => entries::<Quadratic>(g, w),
    }
}

fn in_field<F: OrderedField>(g: &Grasp<Quadratic>, w: &[Quadratic; 3]) -> (GraspMatrix<F>, [F; 3]) {
    let gf: Grasp<F> = g.convert().expect("values lie in the file's field");
    let wf = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    (grasp_matrix(&gf), wf)
}

/// The summary in any field from the basic solutions themselves: the route for files the
/// stream does not take, and the cross-check of it.
fn generic<F: OrderedField>(gm: &GraspMatrix<F>, w: &[F; 3]) -> (usize, Vec<F>, Vec<F>) {
    let distinct: BTreeSet<Vec<F>> = basic_solutions(gm, w).into_iter().map(|b| b.y).collect();
    let n = gm.dim();
    let mut min = vec![None::<F>; n];
    let mut max = vec![None::<F>; n];
    for v in &distinct {
        for j in 0..n {
            if min[j].as_ref().is_none_or(|m| v[j] < *m) {
                min[j] = Some(v[j].clone());
            }
            if max[j].as_ref().is_none_or(|m| v[j] > *m) {
                max[j] = Some(v[j].clone());
            }
        }
    }
    let un = |v: Vec<Option<F>>| v.into_iter().map(|x| x.unwrap_or_else(F::zero)).collect();
    (distinct.len(), un(min), un(max))
}

/// The summary by the stream: `None` only where it has no basis at all.
fn streamed<F: OrderedField>(gm: &GraspMatrix<F>, w: &[F; 3]) -> Option<(usize, Vec<F>, Vec<F>)> {
    let active = vec![true; gm.dim()];
    polybound_signoff::stream::summary(&gm.columns, &active, w)
        .ok()
        .map(|s| (s.vertex_count, s.min, s.max))
}

fn build<F: OrderedField>(
    g: &Grasp<Quadratic>,
    w: &[Quadratic; 3],
    choice: String,
) -> Result<BoundSummary<String>, CoreError> {
    let (gm, wf) = in_field::<F>(g, w);
    let Some(mn) = gm.min_norm_solution(&wf) else {
        return Err(CoreError::at(
            "wrench",
            "the contacts cannot balance this wrench (it is not in the range of Ḡ)",
        ));
    };
    let (vertex_count, min, max) = streamed(&gm, &wf).unwrap_or_else(|| generic(&gm, &wf));
    let s = |v: &[F]| v.iter().map(|x| x.exact_string()).collect::<Vec<_>>();
    Ok(BoundSummary {
        summary: true,
        contacts: g.contacts.len(),
        field: g.field_name(),
        coordinates: coordinate_labels(g.contacts.len()),
        kernel_dimension: gm.dim() - gm.rank(),
        topes: tope_count(&gm),
        vertex_count,
        min: s(&min),
        max: s(&max),
        engine: "exact".into(),
        rank: gm.rank(),
        min_norm_solution: s(&mn),
        wrenches: vec![crate::strings(w)],
        wrench_choice: choice,
    })
}
