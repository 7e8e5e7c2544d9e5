//! The readable `check` report and the `--summary` views of a three-dimensional check
//! report.

use super::check::{approx, tuple};
use polybound_core::spatial_check::{CheckReport3, ContactCheck3};
use polybound_exact::{parse_number, OrderedField, Quadratic};
use polybound_model::report::Statistics;
use polybound_model::spatial::Grasp3;
use polybound_model::summary::{CheckSummary, ContactExtremes};
use std::fmt::Write;

/// The `--summary --json` object of a 3-D file: counts and extremes only, and the filter's
/// statistics when the stream computed the report.
pub fn summary_json(r: &CheckReport3, stats: Option<Statistics>) -> CheckSummary<String> {
    CheckSummary {
        dimension: Some(3),
        verdict: r.verdict.clone(),
        field: r.field.clone(),
        cone: Some(r.cone.clone()),
        contacts: r.contacts.len(),
        wrench_vertices: r.wrench_vertices.len(),
        vertex_count: r.vertex_count,
        violations: r.violations,
        min_preload_scale: r.min_preload_scale.clone(),
        max_preload_scale: r.max_preload_scale.clone(),
        extremes: r
            .contacts
            .iter()
            .map(|c| ContactExtremes {
                contact: c.contact,
                verdict: c.verdict.clone(),
                min_normal_change: c.min_normal_change.clone(),
                max_tangential_change: None,
                max_tangential_change_squared: Some(c.max_tangential_change_squared.clone()),
            })
            .collect(),
        statistics: stats,
    }
}

fn header(s: &mut String, g: &Grasp3<Quadratic>, r: &CheckReport3) {
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let cones = match r.cone.as_str() {
        "circular" => "circular friction cones".to_string(),
        p => format!(
            "inscribed {}-sided friction pyramids",
            p.trim_start_matches("pyramid ")
        ),
    };
    let _ = writeln!(
        s,
        "sign-off (3-D, {}, in {}, {cones}): {}",
        r.engine,
        r.field,
        r.verdict.to_uppercase()
    );
}

fn scale_line(s: &mut String, r: &CheckReport3) {
    super::check::scale_line(
        s,
        &r.min_preload_scale,
        &r.max_preload_scale,
        r.preload_given,
    );
}

/// The `--summary` text of a 3-D file.
pub fn summary_text(g: &Grasp3<Quadratic>, r: &CheckReport3) -> String {
    let mut s = String::new();
    header(&mut s, g, r);
    let _ = writeln!(
        s,
        "  {} contacts; {} wrench vertex(es); {} vertices checked; {} failing vertex/contact/inequality triples",
        r.contacts.len(),
        r.wrench_vertices.len(),
        r.vertex_count,
        r.violations
    );
    let _ = writeln!(s, "  contact  verdict  m = min Δα_n  M² = max |Δf_t|²/|n|²");
    for c in &r.contacts {
        let _ = writeln!(
            s,
            "  {:>7}  {:<7}  {}  {}",
            c.contact,
            c.verdict,
            approx(&c.min_normal_change),
            approx(&c.max_tangential_change_squared)
        );
    }
    scale_line(&mut s, r);
    s
}

fn contact_block(s: &mut String, c: &ContactCheck3) {
    let mu = c
        .friction
        .as_deref()
        .map(|m| format!(", mu = {m}"))
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "\ncontact {}: {}   ({}{mu}; preload (α_u, α_v, α_n) = {})",
        c.contact,
        c.verdict,
        c.cone,
        tuple(&c.preload)
    );
    let _ = writeln!(
        s,
        "  frame u = {}, v = {}, n = {}",
        tuple(&c.frame.u),
        tuple(&c.frame.v),
        tuple(&c.frame.n)
    );
    let _ = writeln!(
        s,
        "  m  = min Δα_n          = {}   at vertex {} (wrench vertex {})",
        approx(&c.min_normal_change),
        c.min_normal_change_at.vertex,
        c.min_normal_change_at.wrench_vertex
    );
    let _ = writeln!(
        s,
        "  M² = max |Δf_t|²/|n|²  = {}   at vertex {} (wrench vertex {})",
        approx(&c.max_tangential_change_squared),
        c.max_tangential_change_squared_at.vertex,
        c.max_tangential_change_squared_at.wrench_vertex
    );
    match (
        &c.lemma_5_1_preload_squared,
        &c.lemma_5_1_preload_as_proved_squared,
    ) {
        (Some(p), Some(q)) => {
            let _ = writeln!(
                s,
                "  rule (18), squared, strict: f0_n² > {}   (as the proof derives it: f0_n² > {}; s² = {})",
                approx(p),
                approx(q),
                c.lemma_5_1_s_squared.as_deref().unwrap_or("?")
            );
        }
        _ => {
            let at_least_one =
                |v: &str| parse_number(v).is_ok_and(|p| p.value >= Quadratic::from_i64(1));
            let why = match (&c.lemma_5_1_s_squared, c.friction.as_deref()) {
                (_, None) => "frictionless".to_string(),
                _ if c.cone.starts_with("pyramid") => {
                    "the rule is stated for circular cones".to_string()
                }
                (_, Some("0")) => "mu = 0".to_string(),
                (Some(sv), _) if at_least_one(sv) => {
                    format!("s² = {sv} ≥ 1: the preload is not inside the cone")
                }
                (Some(sv), _) => format!(
                    "s² = {sv}: the squared threshold needs √(s²), a second square root outside the file's field"
                ),
                (None, _) => "the preload's normal component is ≤ 0".to_string(),
            };
            let _ = writeln!(s, "  rule (18): does not apply ({why})");
        }
    }
}

/// The readable report of a 3-D file.
pub fn text(g: &Grasp3<Quadratic>, r: &CheckReport3) -> String {
    let mut s = String::new();
    header(&mut s, g, r);
    let _ = writeln!(
        s,
        "  {} contacts; wrench set with {} vertex(es); {} vertices y_B(w_r) of P̄ checked (their hull is conv P̄)",
        r.contacts.len(),
        r.wrench_vertices.len(),
        r.vertex_count
    );
    for (i, w) in r.wrench_vertices.iter().enumerate() {
        let _ = writeln!(s, "    wrench vertex {}: {}", i + 1, tuple(w));
    }
    let _ = writeln!(
        s,
        "  closed cones, equality allowed: f_n >= 0 and |f_t| <= mu*f_n, i.e. a_u²|u|² + a_v²|v|² <= mu²a_n²|n|² (circular){}; force changes in α coordinates (u, v, n per contact)",
        if r.cone.starts_with("pyramid") {
            ", here replaced by the inscribed pyramid of docs/spatial.md"
        } else {
            ""
        }
    );
    if !r.preload_given {
        let _ = writeln!(s, "  no preload in the file: f0 = 0");
    }
    for c in &r.contacts {
        contact_block(&mut s, c);
    }
    let _ = writeln!(s);
    scale_line(&mut s, r);
    if let Some(w) = &r.witness {
        let _ = writeln!(
            s,
            "\nwitness ({} failing vertex/contact/inequality triples; the worst):",
            r.violations
        );
        let _ = writeln!(
            s,
            "  wrench vertex {} {}, force change y = vertex {} of P̄:\n    {}",
            w.wrench_vertex,
            tuple(&w.wrench),
            w.vertex,
            tuple(&w.force_change)
        );
        let _ = writeln!(
            s,
            "  contact {}: {} fails ({}){}",
            w.contact,
            w.inequality,
            w.meaning,
            w.value
                .as_deref()
                .map(|v| format!(": slack = {}", approx(v)))
                .unwrap_or_default()
        );
        let _ = writeln!(
            s,
            "    total force (α_u, α_v, α_n) = {}, as a world vector {}{}",
            tuple(&w.force),
            tuple(&w.world_force),
            w.friction
                .as_deref()
                .map(|m| format!(", mu = {m}"))
                .unwrap_or_default()
        );
        if let Some(st) = &w.stiffness {
            super::check::stiffness_lines(&mut s, st, false);
        }
    }
    s
}
