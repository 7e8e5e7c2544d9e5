//! `bound` of a three-dimensional file written piece by piece, as the planar report is
//! ([`crate::bound_stream`], whose writer this uses): P̄'s distinct vertices held once, each
//! piece by the indices of its vertices, the bytes those of the in-memory report
//! ([`crate::spatial::bound_report3_with`], [`crate::spatial_float::bound_report3_float`]),
//! tested on every 3-D fixture and on generated grasps.
//!
//! Memory: O(V · 3k) values and Σ_pieces |vertices| indices, instead of a vertex list per
//! piece (at sphere-int k = 5, 64 MB of JSON whose pieces repeat each vertex many times).

use crate::bound::vertex_decimals;
use crate::bound_stream::{
    exact_blocks, float_blocks, pretty, split_lean, write_lean_json, LeanBody, LeanPieceReport,
    StreamError,
};
use crate::floats::float_json;
use crate::spatial::{chosen_wrench3, exact_report3, BoundReport3};
use crate::spatial_common::{balanced_in, labels3};
use crate::{CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::lean::lean_bound;
use polybound_model::spatial::{Grasp3, Wrench6};
use std::io::Write;

/// A streamed 3-D report's data: the report without pieces and vertices, the pieces by
/// vertex index (sorted as the in-memory report's), and P̄'s distinct vertices once.
#[derive(Clone, Debug)]
pub struct LeanReport3 {
    pub body: LeanBody3,
    pub pieces: Vec<LeanPieceReport>,
}

/// The engine's part of a [`LeanReport3`]: the planar one's with the 3-D skeletons.
pub type LeanBody3 = LeanBody<BoundReport3<String>, BoundReport3<f64>>;

/// The data of the streamed `bound` report of a 3-D file (basis route, one wrench: the
/// file's, a chosen vertex of its set, or the set's nominal wrench). `decimals` adds the
/// exact vertices' six-decimal renderings. Input errors name their field.
pub fn lean_report3(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
    engine: Engine,
    decimals: bool,
) -> Result<LeanReport3, CoreError> {
    let (w, field, choice) = chosen_wrench3(g, wrench_vertex)?;
    match (engine, g.radicand) {
        (Engine::Float, _) => float_body(g, wrench_vertex),
        (Engine::Exact, None) => exact_body::<Rational>(g, &w, &field, &choice, decimals),
        (Engine::Exact, Some(_)) => exact_body::<Quadratic>(g, &w, &field, &choice, decimals),
    }
}

/// Writes the `bound --json` report of a 3-D file to `out`, one piece at a time: the bytes
/// of the in-memory report printed by serde_json (the float engine's values as their exact
/// p/q text), and a newline. Input errors come before the first byte.
pub fn write_json3(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
    engine: Engine,
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let lean = lean_report3(g, wrench_vertex, engine, false).map_err(StreamError::Core)?;
    let (text, blocks) = match &lean.body {
        LeanBody3::Exact {
            skeleton, vertices, ..
        } => (pretty(skeleton), exact_blocks(vertices)),
        LeanBody3::Float { skeleton, vertices } => (float_json(skeleton), float_blocks(vertices)),
    };
    let labels = labels3(g.contacts.len());
    write_lean_json(&text, &lean.pieces, &labels, &blocks, out)
}

fn exact_body<F: OrderedField>(
    g: &Grasp3<Quadratic>,
    w: &Wrench6<Quadratic>,
    field: &str,
    choice: &str,
    decimals: bool,
) -> Result<LeanReport3, CoreError> {
    let (gm, wf) = balanced_in::<F>(g, w, field)?;
    let mut lean = lean_bound(&gm, &wf).map_err(|e| CoreError::at(field, e.to_string()))?;
    // The report without pieces and vertices, from the same function as the in-memory one.
    let (skeleton, pieces) = split_lean(&mut lean);
    let report = exact_report3(&skeleton, g, w, choice);
    let decimals = match decimals {
        true => vertex_decimals(&lean.vertices),
        false => Vec::new(),
    };
    let body = LeanBody3::Exact {
        skeleton: report,
        vertices: lean.vertices.iter().map(|v| crate::strings(v)).collect(),
        decimals,
    };
    Ok(LeanReport3 { body, pieces })
}

fn float_body(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
) -> Result<LeanReport3, CoreError> {
    let (skeleton, lean) = crate::spatial_float::lean_bound3_float(g, wrench_vertex)?;
    let pieces = lean.pieces.into_iter().map(LeanPieceReport::from).collect();
    let body = LeanBody3::Float {
        skeleton,
        vertices: lean.vertices,
    };
    Ok(LeanReport3 { body, pieces })
}
