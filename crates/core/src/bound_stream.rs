//! `bound` written piece by piece (large reports stream): the JSON report here, and the
//! data ([`LeanReport`]) the readable report is written from (the binary's `render::bound`).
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
//!
//! The readable report is written from the same [`LeanReport`], each distinct vertex's text
//! made once; its streamed bytes are compared with the in-memory report's the same way
//! (the binary's `tests/bound_text_stream.rs`).

use crate::bound::{
    chosen_wrenches, exact_report, float_lean, float_skeleton, vertex_decimals, wrench_for_people,
    BoundOptions,
};
use crate::floats::{float_json, float_text};
use crate::{grasp_matrix, CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::lean::{lean_bound, LeanBound};
use polybound_geometry::Bound;
use polybound_model::report::{BoundReport, PieceReport};
use polybound_model::{coordinate_labels, Grasp};
use std::borrow::Cow;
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

/// Whether [`lean_report`] (and so [`write_json`]) takes this request: one wrench (the file's, a chosen vertex or
/// the nominal wrench of a set), no stiffness knowledge, and the float engine or the exact
/// engine's basis route. Everything else goes through the in-memory report.
pub fn streams(g: &Grasp<Quadratic>, opts: &BoundOptions) -> bool {
    crate::route::BoundRoute::choose(g, opts, false) == crate::route::BoundRoute::Stream
}

/// A streamed report's data: the report without its pieces and vertices (the skeleton both
/// writers fill in), each piece by the indices of its vertices, and P̄'s distinct vertices
/// once. O(V · 2k) values and Σ_pieces |vertices| indices: a few times the vertices' own
/// size, never a vertex list per piece.
#[derive(Clone, Debug)]
pub struct LeanReport {
    pub body: LeanBody,
    /// Sorted as the in-memory report's pieces.
    pub pieces: Vec<LeanPieceReport>,
    /// The wrench, for people (`wrench (a, b, c)`), as the exact in-memory report gives it.
    pub wrench: String,
}

/// One piece of a [`LeanReport`]: facets by coordinate index, vertices by index into the
/// report's vertex list (increasing).
#[derive(Clone, Debug)]
pub struct LeanPieceReport {
    pub signs: String,
    pub dimension: usize,
    pub facets: Vec<usize>,
    pub members: Vec<usize>,
}

/// The engine's part of a [`LeanReport`] (`E`, `L`: the exact and the float report
/// skeletons; the 3-D report uses its own, `core::spatial_stream`).
#[derive(Clone, Debug)]
pub enum LeanBody<E = BoundReport<String>, L = BoundReport<f64>> {
    Exact {
        /// `pieces` and `vertices` empty.
        skeleton: E,
        /// Each distinct vertex as exact strings, sorted as the in-memory report's.
        vertices: Vec<Vec<String>>,
        /// The same vertices to six decimals, when asked for (the readable report prints
        /// them; JSON does not); else empty.
        decimals: Vec<Vec<String>>,
    },
    Float {
        /// `pieces` and `vertices` empty.
        skeleton: L,
        vertices: Vec<Vec<f64>>,
    },
}

impl From<polybound_float::FloatLeanPiece> for LeanPieceReport {
    fn from(p: polybound_float::FloatLeanPiece) -> Self {
        LeanPieceReport {
            signs: p.signs,
            dimension: p.dimension,
            facets: p.facets,
            members: p.members,
        }
    }
}

impl LeanBody {
    /// The number of contacts k (the vertices have 2k coordinates).
    pub fn contacts(&self) -> usize {
        match self {
            LeanBody::Exact { skeleton, .. } => skeleton.contacts,
            LeanBody::Float { skeleton, .. } => skeleton.contacts,
        }
    }
}

/// The data of the streamed report for `g` (call only when [`streams`] holds); `decimals`
/// adds the exact vertices' decimal renderings. Input errors name their field.
pub fn lean_report(
    g: &Grasp<Quadratic>,
    opts: &BoundOptions,
    decimals: bool,
) -> Result<LeanReport, CoreError> {
    let (ws, choice) = chosen_wrenches(g, opts.wrench_vertex, false)?;
    let [w] = ws.as_slice() else {
        return Err(CoreError::at(
            "wrench",
            "internal: a streamed report is for one wrench",
        ));
    };
    let (body, pieces) = match (opts.engine, g.radicand) {
        (Engine::Float, _) => float_body(g, w, &choice)?,
        (Engine::Exact, None) => exact_body::<Rational>(g, w, &choice, decimals)?,
        (Engine::Exact, Some(_)) => exact_body::<Quadratic>(g, w, &choice, decimals)?,
    };
    Ok(LeanReport {
        body,
        pieces,
        wrench: wrench_for_people(&ws),
    })
}

/// Writes the `bound --json` report to `out`, one piece at a time. Call only when
/// [`streams`] holds. Input errors come before the first byte.
pub fn write_json(
    g: &Grasp<Quadratic>,
    opts: &BoundOptions,
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let lean = lean_report(g, opts, false).map_err(StreamError::Core)?;
    let labels = coordinate_labels(lean.body.contacts());
    let (text, blocks) = match &lean.body {
        LeanBody::Exact {
            skeleton, vertices, ..
        } => (pretty(skeleton), exact_blocks(vertices)),
        LeanBody::Float { skeleton, vertices } => (float_json(skeleton), float_blocks(vertices)),
    };
    write_lean_json(&text, &lean.pieces, &labels, &blocks, out)
}

/// The JSON report of both dimensions from its skeleton's text (`pieces` and `vertices`
/// empty), its pieces by vertex index and each vertex's block ([`exact_blocks`],
/// [`float_blocks`]).
pub(crate) fn write_lean_json(
    skeleton: &str,
    pieces: &[LeanPieceReport],
    labels: &[String],
    blocks: &[String],
    out: &mut dyn Write,
) -> Result<(), StreamError> {
    let pieces = pieces.iter().map(|p| {
        let header = piece_header(p.signs.clone(), p.dimension, &p.facets, labels);
        (header, &p.members)
    });
    write_around(skeleton, pieces, blocks, out)
}

/// The exact vertices' blocks: each value's text as it stands.
pub(crate) fn exact_blocks(vertices: &[Vec<String>]) -> Vec<String> {
    vertex_blocks(vertices, |x: &String| Cow::Borrowed(x))
}

/// The float vertices' blocks: each value written as [`float_json`] writes it
/// ([`crate::floats::float_text`]: the rewrite changes each number where it stands, so
/// writing the values' texts directly gives the whole report's bytes).
pub(crate) fn float_blocks(vertices: &[Vec<f64>]) -> Vec<String> {
    vertex_blocks(vertices, |&x| Cow::Owned(float_text(x)))
}

fn exact_body<F: OrderedField>(
    g: &Grasp<Quadratic>,
    w: &[Quadratic; 3],
    choice: &str,
    decimals: bool,
) -> Result<(LeanBody, Vec<LeanPieceReport>), CoreError> {
    let internal = || CoreError::at("", "internal: value outside the file's field");
    let gf: Grasp<F> = g.convert().ok_or_else(internal)?;
    let wf: [F; 3] = std::array::from_fn(|i| F::from_quadratic(&w[i]).expect("same field"));
    let gm = grasp_matrix(&gf);
    let mut lean = lean_bound(&gm, &wf).map_err(|e| CoreError::at("wrench", e.to_string()))?;
    // The report without pieces and vertices, from the same function as the in-memory one.
    let (skeleton, pieces) = split_lean(&mut lean);
    let mut report = exact_report(&skeleton, gf.contacts.len(), &g.field_name());
    report.wrenches = vec![crate::strings(w)];
    report.wrench_choice = choice.to_string();
    let decimals = match decimals {
        true => vertex_decimals(&lean.vertices),
        false => Vec::new(),
    };
    let body = LeanBody::Exact {
        skeleton: report,
        vertices: lean.vertices.iter().map(|v| crate::strings(v)).collect(),
        decimals,
    };
    Ok((body, pieces))
}

fn float_body(
    g: &Grasp<Quadratic>,
    w: &[Quadratic; 3],
    choice: &str,
) -> Result<(LeanBody, Vec<LeanPieceReport>), CoreError> {
    let (mut lean, mns, wf) = float_lean(g, w)?;
    let skeleton = float_skeleton(&lean, mns, wf, choice);
    let pieces = std::mem::take(&mut lean.pieces)
        .into_iter()
        .map(LeanPieceReport::from)
        .collect();
    let body = LeanBody::Float {
        skeleton,
        vertices: lean.vertices,
    };
    Ok((body, pieces))
}

/// A lean bound as the report's parts: the bound without pieces and vertices (what the
/// in-memory report's function makes the skeleton from; the topes and −Ḡ†w are moved out
/// of `lean`) and the pieces by vertex index. Both dimensions.
pub(crate) fn split_lean<F: OrderedField>(
    lean: &mut LeanBound<F>,
) -> (Bound<F>, Vec<LeanPieceReport>) {
    let skeleton = Bound {
        rank: lean.rank,
        kernel_dimension: lean.kernel_dimension,
        topes: std::mem::take(&mut lean.topes),
        interior_quadrants: lean.interior_quadrants,
        pieces: Vec::new(),
        vertices: Vec::new(),
        min_norm_solution: std::mem::take(&mut lean.min_norm_solution),
    };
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
    (skeleton, pieces)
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

pub(crate) fn pretty<T: serde::Serialize>(x: &T) -> String {
    serde_json::to_string_pretty(x).expect("reports serialize")
}

/// Each distinct vertex's JSON list as it stands in a piece's `vertices` (from its `[` to
/// its `]`, the entries at ten spaces), made once: a vertex belongs to many pieces (at
/// k = 20, 9 880 vertices make 916 002 piece entries), so formatting it per piece was most of
/// the writing time. O(V · 2k) texts held, a few times the vertices' own size.
fn vertex_blocks<T>(
    vertices: &[Vec<T>],
    text: impl for<'a> Fn(&'a T) -> Cow<'a, str>,
) -> Vec<String> {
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
                block.push_str(&serde_json::to_string(&*text(x)).expect("strings serialize"));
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
