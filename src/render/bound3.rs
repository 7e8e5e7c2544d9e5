//! The readable `bound` report of a three-dimensional file (from the in-memory report, or
//! streamed from the lean one: the same bytes), and its `--summary`.

use polybound_core::spatial::{BoundReport3, BoundSummary3, CONJECTURE};
use polybound_core::spatial_stream::{LeanBody3, LeanReport3};
use polybound_exact::Quadratic;
use polybound_model::spatial::Grasp3;
use std::borrow::Cow;
use std::fmt::Write;
use std::io;

/// The readable `bound --summary` of a three-dimensional file.
pub fn summary_text3(g: &Grasp3<Quadratic>, s: &BoundSummary3) -> String {
    let mut t = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(t, "{n}");
    }
    let _ = writeln!(
        t,
        "polyhedral bound P̄ (exact, in {}), three-dimensional grasp, summary, wrench ({})",
        s.field,
        s.wrenches[0].join(", ")
    );
    if s.wrench_choice != "the file's wrench" {
        let _ = writeln!(t, "  computed for {}", s.wrench_choice);
    }
    let _ = writeln!(
        t,
        "  contacts {}, rank of Ḡ {}, kernel dimension m = {}",
        s.contacts, s.rank, s.kernel_dimension
    );
    let _ = writeln!(t, "  topes (orthants occupied by V): {}", s.topes);
    let _ = writeln!(t, "  vertices of P̄: {}", s.vertex_count);
    t
}

/// The readable report: counts, tangent frames, pieces, vertices, the conjecture.
pub fn text_report(g: &Grasp3<Quadratic>, r: &BoundReport3) -> String {
    let mut s = head(g, r);
    super::pieces_and_vertices(&mut s, &r.pieces, &r.vertices, &r.vertex_decimals);
    let _ = writeln!(s, "\n{CONJECTURE}");
    s
}

/// [`text_report`] written piece by piece from the streamed report (the same bytes as on
/// the in-memory report of the same request), each vertex's text made once.
pub fn write_text3(
    g: &Grasp3<Quadratic>,
    lean: &LeanReport3,
    out: &mut dyn io::Write,
) -> io::Result<()> {
    let (skeleton, vertices, decimals) = match &lean.body {
        LeanBody3::Exact {
            skeleton,
            vertices,
            decimals,
        } => (
            Cow::Borrowed(skeleton),
            Cow::Borrowed(vertices),
            Cow::Borrowed(decimals),
        ),
        LeanBody3::Float { skeleton, vertices } => {
            // As [`as_text`] prints a float report: each value by Display, its "decimals" the
            // same text.
            let texts: Vec<Vec<String>> = vertices
                .iter()
                .map(|v| v.iter().map(|x| format!("{x}")).collect())
                .collect();
            (
                Cow::Owned(as_text(skeleton.clone())),
                Cow::Owned(texts.clone()),
                Cow::Owned(texts),
            )
        }
    };
    out.write_all(head(g, &skeleton).as_bytes())?;
    let labels = &skeleton.coordinates;
    super::bound::write_pieces_and_vertices(out, &lean.pieces, labels, &vertices, &decimals)?;
    writeln!(out, "\n{CONJECTURE}")
}

/// The report up to its pieces: name, counts, tangent frames.
fn head(g: &Grasp3<Quadratic>, r: &BoundReport3) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "polyhedral bound P̄ ({}), three-dimensional grasp, wrench ({})",
        if r.engine == "float" {
            "float mirror, f64: not certified".to_string()
        } else {
            format!("exact, in {}", r.field)
        },
        r.wrenches[0].join(", ")
    );
    let counts = super::bound::Counts {
        contacts: r.contacts,
        rank: r.rank,
        kernel_dimension: r.kernel_dimension,
        topes: r.topes,
        interior_quadrants: r.interior_quadrants,
    };
    let (choice, labels) = (&r.wrench_choice, &r.coordinates);
    super::bound::counts_lines(&mut s, choice, &counts, labels, &r.min_norm_solution);
    let _ = writeln!(
        s,
        "\ntangent frames (u_i, v_i, n_i; Σ is taken diagonal in these):"
    );
    for (i, f) in r.tangent_frames.iter().enumerate() {
        let frictionless = g.contacts.get(i).is_some_and(|c| c.frictionless);
        let _ = writeln!(
            s,
            "  contact {}: u = ({}), v = ({}), n = ({}){}{}",
            i + 1,
            f[0].join(", "),
            f[1].join(", "),
            r.normals[i].join(", "),
            if r.tangents_given[i] {
                "  (given)"
            } else {
                "  (default frame)"
            },
            if frictionless {
                ", frictionless: u and v forces are 0"
            } else {
                ""
            }
        );
    }
    s
}

/// A float report's values as shortest round-trip decimals, for the readable report.
pub fn as_text(r: BoundReport3<f64>) -> BoundReport3 {
    let t = |v: &f64| format!("{v}");
    let list = |v: &Vec<f64>| v.iter().map(t).collect::<Vec<String>>();
    BoundReport3 {
        dimension: r.dimension,
        contacts: r.contacts,
        field: r.field,
        coordinates: r.coordinates,
        kernel_dimension: r.kernel_dimension,
        topes: r.topes,
        interior_quadrants: r.interior_quadrants,
        pieces: r
            .pieces
            .into_iter()
            .map(|p| polybound_model::report::PieceReport {
                signs: p.signs,
                dimension: p.dimension,
                facets: p.facets,
                vertices: p.vertices.iter().map(list).collect(),
            })
            .collect(),
        vertex_decimals: r.vertices.iter().map(list).collect(),
        vertices: r.vertices.iter().map(list).collect(),
        engine: r.engine,
        rank: r.rank,
        min_norm_solution: list(&r.min_norm_solution),
        wrenches: r.wrenches.iter().map(list).collect(),
        wrench_choice: r.wrench_choice,
        tangent_frames: r
            .tangent_frames
            .iter()
            .map(|f| f.each_ref().map(|v| v.each_ref().map(t)))
            .collect(),
        tangents_given: r.tangents_given,
        normals: r.normals,
    }
}
