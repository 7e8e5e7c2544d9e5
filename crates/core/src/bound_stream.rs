//! `bound --json` written piece by piece (large reports stream).
//!
//! The report of [`crate::bound_report`] holds every piece with its own vertex list: at
//! k = 40 some 3·10⁷ vertex entries of 80 values, more than this machine's memory. Here the
//! exact basis route runs through [`polybound_geometry::lean::lean_bound`] (distinct
//! vertices once, pieces described) and each piece is formatted and written on its own, so
//! memory holds the vertices once and one piece's text at a time. The bytes written are
//! exactly those of `serde_json::to_string_pretty` of the in-memory report plus a newline
//! (tested on every fixture and on random grasps): one report, two ways to produce it.

use crate::bound::{chosen_wrenches, exact_report, BoundOptions};
use crate::{grasp_matrix, CoreError};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::lean::{lean_bound, LeanBound};
use polybound_geometry::Bound;
use polybound_model::report::PieceReport;
use polybound_model::{coordinate_labels, Grasp};
use std::io::{self, Write};

/// What can stop a streamed report.
#[derive(Debug)]
pub enum StreamError {
    /// The input (names its field), before anything is written.
    Core(CoreError),
    /// Writing failed (a closed pipe, a full disk), possibly mid-report.
    Io(io::Error),
}

impl From<io::Error> for StreamError {
    fn from(e: io::Error) -> Self {
        StreamError::Io(e)
    }
}

/// Whether [`write_json`] takes this request: the exact engine, the basis route, one
/// wrench (the file's, a chosen vertex or the nominal wrench of a set) and no stiffness
/// knowledge. Everything else goes through the in-memory report.
pub fn streams(g: &Grasp<Quadratic>, opts: &BoundOptions) -> bool {
    crate::route::BoundRoute::choose(g, opts, false, true) == crate::route::BoundRoute::StreamJson
}

/// Writes the `bound --json` report to `out`, one piece at a time. Call only when
/// [`streams`] holds. Input errors come before the first byte.
pub fn write_json(
    g: &Grasp<Quadratic>,
    opts: &BoundOptions,
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let (ws, choice) = chosen_wrenches(g, opts.wrench_vertex, false).map_err(StreamError::Core)?;
    let [w] = ws.as_slice() else {
        return Err(StreamError::Core(CoreError::at(
            "wrench",
            "internal: a streamed report is for one wrench",
        )));
    };
    match g.radicand {
        None => write_in::<Rational>(g, w, &choice, out),
        Some(_) => write_in::<Quadratic>(g, w, &choice, out),
    }
}

fn write_in<F: OrderedField>(
    g: &Grasp<Quadratic>,
    w: &[Quadratic; 3],
    choice: &str,
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let internal = || {
        StreamError::Core(CoreError::at(
            "",
            "internal: value outside the file's field",
        ))
    };
    let gf: Grasp<F> = g.convert().ok_or_else(internal)?;
    let wf: [F; 3] = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    let gm = grasp_matrix(&gf);
    let lean = lean_bound(&gm, &wf)
        .map_err(|e| StreamError::Core(CoreError::at("wrench", e.to_string())))?;
    let k = gf.contacts.len();
    // The report without pieces and vertices, from the same function as the in-memory one.
    let skeleton = Bound {
        rank: lean.rank,
        kernel_dimension: lean.kernel_dimension,
        topes: lean.topes.clone(),
        interior_quadrants: lean.interior_quadrants,
        pieces: Vec::new(),
        vertices: Vec::new(),
        min_norm_solution: lean.min_norm_solution.clone(),
    };
    let mut report = exact_report(&skeleton, k, &g.field_name());
    report.wrenches = vec![w.iter().map(|x| x.exact_string()).collect()];
    report.wrench_choice = choice.to_string();
    let text = serde_json::to_string_pretty(&report).expect("reports serialize");
    // serde_json writes an empty list as `[]`; each of these keys appears once.
    let (head, rest) = split_once(&text, "\"pieces\": []");
    let (middle, tail) = split_once(rest, "\"vertices\": []");
    out.write_all(head.as_bytes())?;
    write_pieces(&lean, &coordinate_labels(k), out)?;
    out.write_all(middle.as_bytes())?;
    write_list("vertices", lean.vertices.iter().map(|v| strings(v)), out)?;
    out.write_all(tail.as_bytes())?;
    out.write_all(b"\n")?;
    Ok(())
}

fn split_once<'a>(text: &'a str, key: &str) -> (&'a str, &'a str) {
    let at = text.find(key).expect("the skeleton has the key");
    (&text[..at], &text[at + key.len()..])
}

fn strings<F: OrderedField>(v: &[F]) -> Vec<String> {
    v.iter().map(|x| x.exact_string()).collect()
}

fn write_pieces<F: OrderedField>(
    lean: &LeanBound<F>,
    labels: &[String],
    out: &mut dyn Write,
) -> io::Result<()> {
    let reports = lean.pieces.iter().map(|p| PieceReport {
        signs: p.signs.to_string(),
        dimension: p.dimension,
        facets: p.facets.iter().map(|&j| labels[j].clone()).collect(),
        vertices: lean.piece_vertices(p).map(|v| strings(v)).collect(),
    });
    write_list("pieces", reports, out)
}

/// `"key": [ … ]` as serde_json's pretty printer writes it one level inside the top
/// object: elements indented by four spaces, `[]` when empty.
fn write_list<T: serde::Serialize>(
    key: &str,
    items: impl Iterator<Item = T>,
    out: &mut dyn Write,
) -> io::Result<()> {
    write!(out, "\"{key}\": [")?;
    let mut first = true;
    for item in items {
        out.write_all(if first { b"\n" } else { b",\n" })?;
        first = false;
        let text = serde_json::to_string_pretty(&item).expect("reports serialize");
        for (i, line) in text.lines().enumerate() {
            if i > 0 {
                out.write_all(b"\n")?;
            }
            out.write_all(b"    ")?;
            out.write_all(line.as_bytes())?;
        }
    }
    out.write_all(if first { b"]" } else { b"\n  ]" })
}
