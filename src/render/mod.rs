//! Rendering of reports: JSON for scripts, text for people.

pub mod bound3;
pub mod check;
pub mod check3;
pub mod plot;
pub mod preload;
pub mod response;

use polybound_core::BoundOutput;
use polybound_exact::Quadratic;
use polybound_model::Grasp;
use std::fmt::Write;

/// The `bound --json` report, with the file's stiffness knowledge.
pub fn bound_json(out: &BoundOutput, g: &Grasp<Quadratic>) -> String {
    use polybound_core::stiffness::with_knowledge;
    let mut s = match out {
        BoundOutput::Exact(e) => serde_json::to_string_pretty(&with_knowledge(&e.report, g)),
        BoundOutput::Float(r) => return crate::cmd::report_json(&with_knowledge(r, g)),
    }
    .expect("reports serialize");
    s.push('\n');
    s
}

pub fn bound_text(g: &Grasp<Quadratic>, out: &BoundOutput) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    match out {
        BoundOutput::Exact(e) => {
            let r = &e.report;
            let _ = writeln!(
                s,
                "polyhedral bound P̄ (exact, in {}), {}",
                r.field, e.wrench
            );
            if r.wrench_choice != "the file's wrench" {
                let _ = writeln!(s, "  computed for {}", r.wrench_choice);
            }
            let _ = writeln!(
                s,
                "  contacts {}, rank of Ḡ {}, kernel dimension m = {}",
                r.contacts, r.rank, r.kernel_dimension
            );
            let _ = writeln!(
                s,
                "  topes (orthants occupied by V): {}; met in their interior by U: {}",
                r.topes, r.interior_quadrants
            );
            let _ = writeln!(s, "  coordinates: {}", r.coordinates.join(" "));
            let _ = writeln!(s, "  -Ḡ†w = ({})", r.min_norm_solution.join(", "));
            let _ = writeln!(s, "\n{} pieces:", r.pieces.len());
            for p in &r.pieces {
                let facets = if p.facets.is_empty() {
                    "none".to_string()
                } else {
                    p.facets.join(" ")
                };
                let _ = writeln!(
                    s,
                    "  {}  dimension {}, facets on y = 0 for: {}",
                    p.signs, p.dimension, facets
                );
                for v in &p.vertices {
                    let _ = writeln!(s, "      ({})", v.join(", "));
                }
            }
            let _ = writeln!(
                s,
                "\n{} vertices of P̄ (exact  ≈ decimal):",
                r.vertices.len()
            );
            for (v, d) in r.vertices.iter().zip(&e.vertex_decimals) {
                let _ = writeln!(s, "  ({})  ≈ ({})", v.join(", "), d.join(", "));
            }
        }
        BoundOutput::Float(r) => {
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
            let _ = writeln!(s, "\n{} pieces:", r.pieces.len());
            for p in &r.pieces {
                let _ = writeln!(
                    s,
                    "  {}  dimension {}, facets: {}",
                    p.signs,
                    p.dimension,
                    p.facets.join(" ")
                );
            }
            let _ = writeln!(s, "\n{} vertices:", r.vertices.len());
            for v in &r.vertices {
                let _ = writeln!(
                    s,
                    "  ({})",
                    v.iter()
                        .map(|x| format!("{x:.6}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
        }
    }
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
