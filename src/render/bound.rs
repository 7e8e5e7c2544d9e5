//! The readable `bound` report, two ways from one layout: from the in-memory report
//! ([`bound_text`]: `--algorithm simplex`, `--whole-set`, stiffness knowledge, and the 3-D
//! report's pieces) and streamed from the lean report ([`write_bound_text`]: every other
//! planar request, memory holding P̄'s distinct vertices once). Every line is made by the
//! same helpers here, and a test compares the two on every fixture and on random grasps
//! (`tests/bound_text_stream.rs`).

use polybound_core::bound_stream::{LeanBody, LeanPieceReport, LeanReport};
use polybound_core::BoundOutput;
use polybound_exact::Quadratic;
use polybound_model::report::{BoundReport, PieceReport};
use polybound_model::{coordinate_labels, Grasp};
use std::fmt::Write as _;
use std::io::{self, Write};

/// The readable report of an in-memory bound.
pub fn bound_text(g: &Grasp<Quadratic>, out: &BoundOutput) -> String {
    let mut s = name_line(g);
    match out {
        BoundOutput::Exact(e) => {
            exact_head(&mut s, &e.report, &e.wrench);
            pieces_and_vertices(
                &mut s,
                &e.report.pieces,
                &e.report.vertices,
                &e.vertex_decimals,
            );
        }
        BoundOutput::Float(r) => {
            float_head(&mut s, r);
            let _ = writeln!(s, "\n{} pieces:", r.pieces.len());
            for p in &r.pieces {
                s.push_str(&float_piece_line(&p.signs, p.dimension, &p.facets));
            }
            let _ = writeln!(s, "\n{} vertices:", r.vertices.len());
            for v in &r.vertices {
                s.push_str(&float_vertex_line(v));
            }
        }
    }
    s
}

/// The readable report of a lean bound, written to `out` piece by piece: the bytes of
/// [`bound_text`] on the in-memory report of the same request. Each vertex's text is made
/// once (a vertex stands in many pieces).
pub fn write_bound_text(
    g: &Grasp<Quadratic>,
    lean: &LeanReport,
    out: &mut dyn Write,
) -> io::Result<()> {
    let labels = coordinate_labels(lean.body.contacts());
    let facets = |f: &[usize]| f.iter().map(|&j| labels[j].clone()).collect::<Vec<_>>();
    let mut s = name_line(g);
    match &lean.body {
        LeanBody::Exact {
            skeleton,
            vertices,
            decimals,
        } => {
            exact_head(&mut s, skeleton, &lean.wrench);
            out.write_all(s.as_bytes())?;
            write_pieces_and_vertices(out, &lean.pieces, &labels, vertices, decimals)?;
        }
        LeanBody::Float { skeleton, vertices } => {
            float_head(&mut s, skeleton);
            let _ = writeln!(s, "\n{} pieces:", lean.pieces.len());
            out.write_all(s.as_bytes())?;
            for p in &lean.pieces {
                let line = float_piece_line(&p.signs, p.dimension, &facets(&p.facets));
                out.write_all(line.as_bytes())?;
            }
            writeln!(out, "\n{} vertices:", vertices.len())?;
            for v in vertices {
                out.write_all(float_vertex_line(v).as_bytes())?;
            }
        }
    }
    Ok(())
}

/// [`pieces_and_vertices`] written to `out` from pieces by vertex index (the same bytes),
/// each vertex's text made once: the streamed readable report of both dimensions.
pub fn write_pieces_and_vertices(
    out: &mut dyn Write,
    pieces: &[LeanPieceReport],
    labels: &[String],
    vertices: &[Vec<String>],
    decimals: &[Vec<String>],
) -> io::Result<()> {
    writeln!(out, "\n{} pieces:", pieces.len())?;
    let texts: Vec<String> = vertices.iter().map(|v| vertex_text(v)).collect();
    for p in pieces {
        let facets: Vec<String> = p.facets.iter().map(|&j| labels[j].clone()).collect();
        out.write_all(exact_piece_line(&p.signs, p.dimension, &facets).as_bytes())?;
        for &m in &p.members {
            writeln!(out, "      {}", texts[m])?;
        }
    }
    writeln!(out, "{}", listing_head(vertices.len()))?;
    for (t, d) in texts.iter().zip(decimals) {
        writeln!(out, "  {t}  ≈ {}", vertex_text(d))?;
    }
    Ok(())
}

/// The pieces (sign vector, dimension, facets, vertices) and the vertices of P̄ with their
/// decimals, as the readable `bound` report lists them in both dimensions.
pub fn pieces_and_vertices(
    s: &mut String,
    pieces: &[PieceReport<String>],
    vertices: &[Vec<String>],
    decimals: &[Vec<String>],
) {
    let _ = writeln!(s, "\n{} pieces:", pieces.len());
    for p in pieces {
        s.push_str(&exact_piece_line(&p.signs, p.dimension, &p.facets));
        for v in &p.vertices {
            let _ = writeln!(s, "      {}", vertex_text(v));
        }
    }
    let _ = writeln!(s, "{}", listing_head(vertices.len()));
    for (v, d) in vertices.iter().zip(decimals) {
        let _ = writeln!(s, "  {}  ≈ {}", vertex_text(v), vertex_text(d));
    }
}

fn name_line(g: &Grasp<Quadratic>) -> String {
    match &g.name {
        Some(n) => format!("{n}\n"),
        None => String::new(),
    }
}

fn exact_head(s: &mut String, r: &BoundReport<String>, wrench: &str) {
    let _ = writeln!(s, "polyhedral bound P̄ (exact, in {}), {}", r.field, wrench);
    let counts = Counts {
        contacts: r.contacts,
        rank: r.rank,
        kernel_dimension: r.kernel_dimension,
        topes: r.topes,
        interior_quadrants: r.interior_quadrants,
    };
    counts_lines(
        s,
        &r.wrench_choice,
        &counts,
        &r.coordinates,
        &r.min_norm_solution,
    );
}

/// What the readable report's head counts, in both dimensions.
pub struct Counts {
    pub contacts: usize,
    pub rank: usize,
    pub kernel_dimension: usize,
    pub topes: usize,
    pub interior_quadrants: usize,
}

/// The head's lines after its title, in both dimensions: how the wrench was chosen (unless
/// it is the file's), the counts, the coordinates and −Ḡ†w.
pub fn counts_lines(
    s: &mut String,
    wrench_choice: &str,
    c: &Counts,
    coordinates: &[String],
    min_norm_solution: &[String],
) {
    if wrench_choice != "the file's wrench" {
        let _ = writeln!(s, "  computed for {wrench_choice}");
    }
    let _ = writeln!(
        s,
        "  contacts {}, rank of Ḡ {}, kernel dimension m = {}",
        c.contacts, c.rank, c.kernel_dimension
    );
    let _ = writeln!(
        s,
        "  topes (orthants occupied by V): {}; met in their interior by U: {}",
        c.topes, c.interior_quadrants
    );
    let _ = writeln!(s, "  coordinates: {}", coordinates.join(" "));
    let _ = writeln!(s, "  -Ḡ†w = ({})", min_norm_solution.join(", "));
}

fn float_head(s: &mut String, r: &BoundReport<f64>) {
    let _ = writeln!(s, "polyhedral bound P̄ (float engine, f64: not certified)");
    let _ = writeln!(
        s,
        "  contacts {}, rank of Ḡ {}, kernel dimension m = {}",
        r.contacts, r.rank, r.kernel_dimension
    );
    let _ = writeln!(
        s,
        "  topes: {}; met in their interior by U: {}",
        r.topes, r.interior_quadrants
    );
}

fn exact_piece_line(signs: &str, dimension: usize, facets: &[String]) -> String {
    let facets = if facets.is_empty() {
        "none".to_string()
    } else {
        facets.join(" ")
    };
    format!("  {signs}  dimension {dimension}, facets on y = 0 for: {facets}\n")
}

fn float_piece_line(signs: &str, dimension: usize, facets: &[String]) -> String {
    format!(
        "  {signs}  dimension {dimension}, facets: {}\n",
        facets.join(" ")
    )
}

/// `(a, b, …)`.
fn vertex_text(v: &[String]) -> String {
    format!("({})", v.join(", "))
}

fn float_vertex_line(v: &[f64]) -> String {
    let xs: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    format!("  ({})\n", xs.join(", "))
}

fn listing_head(count: usize) -> String {
    format!("\n{count} vertices of P̄ (exact  ≈ decimal):")
}
