//! Rendering of reports: JSON for scripts, text for people.

pub mod bound;
pub mod bound3;
pub mod check;
pub mod check3;
pub mod design;
pub mod design_plot;
pub mod plot;
pub mod preload;
pub mod response;

use polybound_core::BoundOutput;
use polybound_exact::Quadratic;
use polybound_model::Grasp;

pub use bound::{bound_text, pieces_and_vertices, write_bound_text};

/// A report as pretty JSON with a final newline. A float-engine report's values (its
/// `f64`s) become strings, each double's exact value as an integer or `p/q`
/// (`polybound_core::floats::float_text`): reports print every value as a string in the input
/// grammar, and scripts read float and exact reports alike. Exact reports hold no `f64`, so
/// this changes nothing for them.
pub fn report_json<T: serde::Serialize>(report: &T) -> String {
    let mut s = polybound_core::floats::float_json(report);
    s.push('\n');
    s
}

/// Writes a report to stdout. A closed pipe (`polybound … | head`) ends the output quietly
/// instead of panicking.
pub fn emit(text: &str) {
    use std::io::Write;
    let mut out = crate::io::stdout();
    if let Err(e) = out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("polybound: cannot write the report: {e}");
        std::process::exit(2);
    }
}

/// [`emit`] with a newline.
pub fn emitln(text: &str) {
    emit(&format!("{text}\n"));
}

/// The `bound --json` report, with the file's stiffness knowledge.
pub fn bound_json(out: &BoundOutput, g: &Grasp<Quadratic>) -> String {
    use polybound_core::stiffness::with_knowledge;
    let mut s = match out {
        BoundOutput::Exact(e) => serde_json::to_string_pretty(&with_knowledge(&e.report, g)),
        BoundOutput::Float(r) => return crate::render::report_json(&with_knowledge(r, g)),
    }
    .expect("reports serialize");
    s.push('\n');
    s
}

/// The readable `bound --summary`.
pub fn bound_summary_text(
    g: &Grasp<Quadratic>,
    s: &polybound_model::summary::BoundSummary<String>,
) -> String {
    let mut t = String::new();
    if let Some(n) = &g.name {
        t += &format!("{n}\n");
    }
    t += &format!(
        "polyhedral bound P̄ (exact, in {}), summary, wrench ({})\n",
        s.field,
        s.wrenches[0].join(", ")
    );
    if s.wrench_choice != "the file's wrench" {
        t += &format!("  computed for {}\n", s.wrench_choice);
    }
    t += &format!(
        "  contacts {}, rank of Ḡ {}, kernel dimension m = {}\n",
        s.contacts, s.rank, s.kernel_dimension
    );
    t += &format!("  topes (orthants occupied by V): {}\n", s.topes);
    t += &format!("  vertices of P̄: {}\n", s.vertex_count);
    t += &format!("  -Ḡ†w = ({})\n", s.min_norm_solution.join(", "));
    t += "\n  coordinate  least over P̄  greatest over P̄\n";
    for ((l, lo), hi) in s.coordinates.iter().zip(&s.min).zip(&s.max) {
        t += &format!("  {l}  {lo}  {hi}\n");
    }
    t
}
