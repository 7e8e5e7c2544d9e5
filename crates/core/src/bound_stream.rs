//! `bound --json` written piece by piece (large reports stream).
//!
//! The report of [`crate::bound_report`] holds every piece with its own vertex list: at
//! k = 40 some 3·10⁷ vertex entries of 80 values, more than this machine's memory. Here the
//! exact basis route runs through [`polybound_geometry::lean::lean_bound`] (distinct
//! vertices once, pieces described) and each piece is formatted and written on its own, so
//! memory holds the vertices once and one piece's text at a time. The bytes written are
//! exactly those of `serde_json::to_string_pretty` of the in-memory report plus a newline
//! (tested on every fixture and on random grasps): one report, two ways to produce it.
//!
//! The float engine's report is written the same way from `polybound_float::lean_bound`
//! (pieces by vertex index, the distinct vertices once), its values as the in-memory float
//! report prints them ([`crate::floats::float_json`]); tested the same way.

use crate::bound::{chosen_wrenches, exact_report, float_lean, float_skeleton, BoundOptions};
use crate::floats::{float_json, float_text};
use crate::{grasp_matrix, CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::lean::lean_bound;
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

/// Whether [`write_json`] takes this request: one wrench (the file's, a chosen vertex or
/// the nominal wrench of a set), no stiffness knowledge, and the float engine or the exact
/// engine's basis route. Everything else goes through the in-memory report.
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
    match (opts.engine, g.radicand) {
        (Engine::Float, _) => write_float(g, w, &choice, out),
        (Engine::Exact, None) => write_in::<Rational>(g, w, &choice, out),
        (Engine::Exact, Some(_)) => write_in::<Quadratic>(g, w, &choice, out),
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
    report.wrenches = vec![crate::strings(w)];
    report.wrench_choice = choice.to_string();
    let labels = coordinate_labels(k);
    let pieces = lean.pieces.iter().map(|p| {
        let header = piece_header(p.signs.to_string(), p.dimension, &p.facets, &labels);
        (header, lean.piece_members(p))
    });
    let vertices = vertex_blocks(&lean.vertices, |x| x.exact_string());
    write_around(&pretty(&report), pieces, &vertices, out)
}

/// A piece's pretty text with an empty vertex list, where [`write_around`] puts them.
fn piece_header(signs: String, dimension: usize, facets: &[usize], labels: &[String]) -> String {
    pretty(&PieceReport::<String> {
        signs,
        dimension,
        facets: facets.iter().map(|&j| labels[j].clone()).collect(),
        vertices: Vec::new(),
    })
}

fn pretty<T: serde::Serialize>(x: &T) -> String {
    serde_json::to_string_pretty(x).expect("reports serialize")
}

/// The float engine's report: the same layout, each value written as [`float_json`] writes
/// it ([`crate::floats::float_text`]: the rewrite changes each number where it stands, so
/// writing the values' texts directly gives the whole report's bytes).
fn write_float(
    g: &Grasp<Quadratic>,
    w: &[Quadratic; 3],
    choice: &str,
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let (lean, mns, wf) = float_lean(g, w).map_err(StreamError::Core)?;
    let skeleton = float_skeleton(&lean, mns, wf, choice);
    let labels = coordinate_labels(lean.contacts);
    let pieces = lean.pieces.iter().map(|p| {
        let header = piece_header(p.signs.clone(), p.dimension, &p.facets, &labels);
        (header, &p.members)
    });
    let vertices = vertex_blocks(&lean.vertices, |&x| float_text(x));
    write_around(&float_json(&skeleton), pieces, &vertices, out)
}

/// Each distinct vertex's JSON list as it stands in a piece's `vertices` (from its `[` to
/// its `]`, the entries at ten spaces), made once: a vertex belongs to many pieces (at
/// k = 20, 9 880 vertices make 916 002 piece entries), so formatting it per piece was most of
/// the writing time. O(V · 2k) texts held, a few times the vertices' own size.
fn vertex_blocks<T>(vertices: &[Vec<T>], text: impl Fn(&T) -> String) -> Vec<String> {
    vertices
        .iter()
        .map(|v| {
            if v.is_empty() {
                return "[]".to_string();
            }
            let mut block = String::from("[");
            for (i, x) in v.iter().enumerate() {
                block.push_str(if i == 0 { "\n" } else { ",\n" });
                block.push_str("          ");
                block.push_str(&serde_json::to_string(&text(x)).expect("strings serialize"));
            }
            block.push_str("\n        ]");
            block
        })
        .collect()
}

/// The skeleton `text` (a report whose `pieces` and `vertices` are empty) with those two
/// lists written in place, and a final newline: each piece from its pretty text without
/// vertices (`"vertices": []`) and its members' blocks, the report's `vertices` from the
/// blocks moved four spaces left. The bytes of serde_json's pretty printer on the whole
/// report (tested against it).
fn write_around<M: AsRef<[usize]>>(
    text: &str,
    pieces: impl Iterator<Item = (String, M)>,
    blocks: &[String],
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    // serde_json writes an empty list as `[]`; each of these keys appears once.
    let (head, rest) = split_once(text, EMPTY_PIECES);
    let (middle, tail) = split_once(rest, EMPTY_VERTICES);
    out.write_all(head.as_bytes())?;
    out.write_all(b"\"pieces\": [")?;
    let mut first = true;
    for (header, members) in pieces {
        let members = members.as_ref();
        out.write_all(if first { b"\n" } else { b",\n" })?;
        first = false;
        // The piece one level in: four more spaces at each line's start.
        let (p_head, p_tail) = split_once(&header, EMPTY_VERTICES);
        indented(p_head, true, out)?;
        out.write_all(b"\"vertices\": [")?;
        for (i, &m) in members.iter().enumerate() {
            out.write_all(if i == 0 {
                b"\n        "
            } else {
                b",\n        "
            })?;
            out.write_all(blocks[m].as_bytes())?;
        }
        out.write_all(if members.is_empty() {
            b"]"
        } else {
            b"\n      ]"
        })?;
        indented(p_tail, false, out)?;
    }
    out.write_all(if first { b"]" } else { b"\n  ]" })?;
    out.write_all(middle.as_bytes())?;
    out.write_all(b"\"vertices\": [")?;
    for (i, block) in blocks.iter().enumerate() {
        out.write_all(if i == 0 { b"\n    " } else { b",\n    " })?;
        // A block's lines after its `[` stand four spaces deeper than here.
        let mut lines = block.split('\n');
        out.write_all(lines.next().unwrap_or_default().as_bytes())?;
        for line in lines {
            out.write_all(b"\n")?;
            out.write_all(&line.as_bytes()[4..])?;
        }
    }
    out.write_all(if blocks.is_empty() { b"]" } else { b"\n  ]" })?;
    out.write_all(tail.as_bytes())?;
    out.write_all(b"\n")?;
    Ok(())
}

const EMPTY_PIECES: &str = "\"pieces\": []";
const EMPTY_VERTICES: &str = "\"vertices\": []";

/// `text` with four spaces after each newline (and before it, when it starts a line).
fn indented(text: &str, at_line_start: bool, out: &mut dyn Write) -> io::Result<()> {
    for (i, line) in text.split('\n').enumerate() {
        if i > 0 {
            out.write_all(b"\n")?;
        }
        if i > 0 || at_line_start {
            out.write_all(b"    ")?;
        }
        out.write_all(line.as_bytes())?;
    }
    Ok(())
}

fn split_once<'a>(text: &'a str, key: &str) -> (&'a str, &'a str) {
    let at = text.find(key).expect("the skeleton has the key");
    (&text[..at], &text[at + key.len()..])
}
