//! `bound` of a three-dimensional file written piece by piece, as the planar report is
//! ([`crate::bound_stream`], whose writer this uses): P̄'s distinct vertices held once, each
//! piece by the indices of its vertices, the bytes those of the in-memory report
//! ([`crate::spatial::bound_report3_with`], [`crate::spatial_float::bound_report3_float`]),
//! tested on every 3-D fixture and on generated grasps.
//!
//! Memory: O(V · 3k) values and Σ_pieces |vertices| indices, instead of a vertex list per
//! piece (at sphere-int k = 5, 64 MB of JSON whose pieces repeat each vertex many times).

use crate::bound_stream::{
    piece_header, pretty, vertex_blocks, write_around, LeanPieceReport, StreamError,
};
use crate::floats::{float_json, float_text};
use crate::spatial::{chosen_wrench3, exact_report3, BoundReport3};
use crate::spatial_common::{grasp_matrix3, labels3, require_balanced};
use crate::{CoreError, Engine};
use polybound_exact::{approx_decimal, OrderedField, Quadratic, Rational};
use polybound_geometry::lean::lean_bound;
use polybound_geometry::Bound;
use polybound_model::spatial::{Grasp3, Wrench6};
use std::borrow::Cow;
use std::io::Write;

/// A streamed 3-D report's data: the report without pieces and vertices, the pieces by
/// vertex index (sorted as the in-memory report's), and P̄'s distinct vertices once.
#[derive(Clone, Debug)]
pub struct LeanReport3 {
    pub body: LeanBody3,
    pub pieces: Vec<LeanPieceReport>,
}

/// The engine's part of a [`LeanReport3`].
#[derive(Clone, Debug)]
pub enum LeanBody3 {
    Exact {
        /// `pieces`, `vertices` and `vertex_decimals` empty.
        skeleton: BoundReport3<String>,
        /// Each distinct vertex as exact strings, sorted as the in-memory report's.
        vertices: Vec<Vec<String>>,
        /// The same vertices to six decimals (for the readable report), or empty.
        decimals: Vec<Vec<String>>,
    },
    Float {
        /// `pieces`, `vertices` and `vertex_decimals` empty.
        skeleton: BoundReport3<f64>,
        vertices: Vec<Vec<f64>>,
    },
}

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
    let labels = labels3(g.contacts.len());
    let pieces = lean.pieces.iter().map(|p| {
        let header = piece_header(p.signs.clone(), p.dimension, &p.facets, &labels);
        (header, &p.members)
    });
    match &lean.body {
        LeanBody3::Exact {
            skeleton, vertices, ..
        } => {
            let blocks = vertex_blocks(vertices, |x: &String| Cow::Borrowed(x));
            write_around(&pretty(skeleton), pieces, &blocks, out)
        }
        LeanBody3::Float { skeleton, vertices } => {
            let blocks = vertex_blocks(vertices, |&x| Cow::Owned(float_text(x)));
            write_around(&float_json(skeleton), pieces, &blocks, out)
        }
    }
}

fn exact_body<F: OrderedField>(
    g: &Grasp3<Quadratic>,
    w: &Wrench6<Quadratic>,
    field: &str,
    choice: &str,
    decimals: bool,
) -> Result<LeanReport3, CoreError> {
    let gf: Grasp3<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let wf: [F; 6] = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    let gm = grasp_matrix3(&gf);
    require_balanced(&gm, &wf, field)?;
    let mut lean = lean_bound(&gm, &wf).map_err(|e| CoreError::at(field, e.to_string()))?;
    // The report without pieces and vertices, from the same function as the in-memory one.
    let skeleton = Bound {
        rank: lean.rank,
        kernel_dimension: lean.kernel_dimension,
        topes: std::mem::take(&mut lean.topes),
        interior_quadrants: lean.interior_quadrants,
        pieces: Vec::new(),
        vertices: Vec::new(),
        min_norm_solution: std::mem::take(&mut lean.min_norm_solution),
    };
    let report = exact_report3(&skeleton, g, w, choice);
    let pieces = lean
        .pieces
        .iter()
        .map(|p| LeanPieceReport {
            signs: p.signs.to_string(),
            dimension: p.dimension,
            facets: p.facets.clone(),
            members: lean.piece_members(p),
        })
        .collect();
    let decimals = match decimals {
        true => lean
            .vertices
            .iter()
            .map(|v| v.iter().map(|x| approx_decimal(x, 6)).collect())
            .collect(),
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
    let pieces = lean
        .pieces
        .into_iter()
        .map(|p| LeanPieceReport {
            signs: p.signs,
            dimension: p.dimension,
            facets: p.facets,
            members: p.members,
        })
        .collect();
    let body = LeanBody3::Float {
        skeleton,
        vertices: lean.vertices,
    };
    Ok(LeanReport3 { body, pieces })
}
