//! The readable `check` report and the `--summary` views of a planar check report.

use polybound_exact::{approx_decimal, parse_number};
use polybound_model::report::{CheckReport, ContactCheck, Statistics};
use polybound_model::summary::{CheckSummary, ContactExtremes};
use polybound_model::Grasp;
use std::fmt::Write;

/// The `--summary --json` object: counts and extremes only, and the filter's statistics
/// when the stream computed the report.
pub fn summary_json<V: Clone>(r: &CheckReport<V>, stats: Option<Statistics>) -> CheckSummary<V> {
    CheckSummary {
        dimension: None,
        verdict: r.verdict.clone(),
        field: r.field.clone(),
        cone: None,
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
                max_tangential_change: Some(c.max_tangential_change.clone()),
                max_tangential_change_squared: None,
            })
            .collect(),
        statistics: stats,
    }
}

/// The name, the verdict line and, for the float engine, what the verdict is worth.
fn header(s: &mut String, g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) {
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "sign-off ({}, in {}): {}",
        r.engine,
        r.field,
        r.verdict.to_uppercase()
    );
    if r.engine == "float" {
        let _ = writeln!(s, "  {FLOAT_NOTICE}");
    }
}

/// The `--summary` text: counts and extremes only.
pub fn summary_text(g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) -> String {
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
    let _ = writeln!(s, "  contact  verdict  m = min Δα_n  M = max |Δα_t|");
    for c in &r.contacts {
        let _ = writeln!(
            s,
            "  {:>7}  {:<7}  {}  {}",
            c.contact,
            c.verdict,
            approx(&c.min_normal_change),
            approx(&c.max_tangential_change)
        );
    }
    let _ = writeln!(
        s,
        "least preload scale: {}{}",
        r.min_preload_scale
            .as_deref()
            .map(approx)
            .unwrap_or_else(|| "none".into()),
        r.max_preload_scale
            .as_deref()
            .map(|u| format!(" (up to {})", approx(u)))
            .unwrap_or_default()
    );
    s
}

/// The line a float report opens with: what the verdict is worth (docs/signoff.md, "Float
/// engine").
const FLOAT_NOTICE: &str = "not certified: f64 arithmetic; a slack counts as violated only below -1e-9*(1+mu)*F/|n| (F the largest force in the report; docs/signoff.md, \"Float engine\"); use --engine exact for a certified verdict";

/// `exact ≈ decimal` for an exact value in the input grammar; a float report's decimal
/// (exact values never print with `.` or `e`) as it is.
pub(crate) fn approx(v: &str) -> String {
    if v.contains(['.', 'e']) {
        return v.to_string();
    }
    match parse_number(v) {
        Ok(p) if p.value.as_rational().is_some_and(|r| r.is_integer()) => v.to_string(),
        Ok(p) => format!("{v} ≈ {}", approx_decimal(&p.value, 6)),
        Err(_) => v.to_string(),
    }
}

pub(crate) fn tuple(v: &[String]) -> String {
    format!("({})", v.join(", "))
}

fn contact_block(s: &mut String, c: &ContactCheck<String>, preload_given: bool) {
    let _ = writeln!(
        s,
        "\ncontact {}: {}   (mu = {}, preload (α_t, α_n) = {})",
        c.contact,
        c.verdict,
        c.friction,
        if preload_given {
            tuple(&c.preload)
        } else {
            "(0, 0)".to_string()
        }
    );
    let _ = writeln!(
        s,
        "  m = min Δα_n   = {}   at vertex {} (wrench vertex {})",
        approx(&c.min_normal_change),
        c.min_normal_change_at.vertex,
        c.min_normal_change_at.wrench_vertex
    );
    let _ = writeln!(
        s,
        "  M = max |Δα_t| = {}   at vertex {} (wrench vertex {})",
        approx(&c.max_tangential_change),
        c.max_tangential_change_at.vertex,
        c.max_tangential_change_at.wrench_vertex
    );
    match (&c.lemma_5_1_preload, &c.lemma_5_1_preload_as_proved) {
        (Some(p), Some(q)) => {
            let _ = writeln!(
                s,
                "  rule (18), strict: f0_n > {}   (as the proof derives it: f0_n > {}; s = {})",
                approx(p),
                approx(q),
                c.lemma_5_1_s.as_deref().unwrap_or("?")
            );
        }
        _ => {
            let why = match &c.lemma_5_1_s {
                Some(sv) => format!("s = {sv} ≥ 1: the preload is not inside the cone"),
                None if c.friction == "0" => "mu = 0".to_string(),
                None => "the preload's normal component is ≤ 0".to_string(),
            };
            let _ = writeln!(s, "  rule (18): does not apply ({why})");
        }
    }
}

/// The least-preload-scale line of a readable check report (planar and 3-D alike).
pub fn scale_line(s: &mut String, min: &Option<String>, max: &Option<String>, preload_given: bool) {
    match (min, preload_given) {
        (Some(l), true) => {
            let range = match max {
                None => "every larger λ passes too".to_string(),
                Some(u) => format!("λ·preload passes for λ up to {}, not beyond", approx(u)),
            };
            let _ = writeln!(s, "least preload scale: λ = {}  ({range})", approx(l));
        }
        (None, true) => {
            let _ = writeln!(
                s,
                "least preload scale: none — no multiple λ ≥ 0 of the preload passes"
            );
        }
        (Some(_), false) => {
            let _ = writeln!(s, "least preload scale: 0 (passes without preload)");
        }
        (None, false) => {
            let _ = writeln!(
                s,
                "least preload scale: none (no preload in the file; run `polybound preload` to synthesise one)"
            );
        }
    }
}

/// The readable report.
pub fn text(g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) -> String {
    let float = r.engine == "float";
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
        "  closed friction cones: |f_t| <= mu*f_n and f_n >= 0, equality allowed; force changes in α coordinates"
    );
    if !r.preload_given {
        let _ = writeln!(s, "  no preload in the file: f0 = 0");
    }
    for c in &r.contacts {
        contact_block(&mut s, c, r.preload_given);
    }
    let _ = writeln!(s);
    scale_line(
        &mut s,
        &r.min_preload_scale,
        &r.max_preload_scale,
        r.preload_given,
    );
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
            "  contact {}: {} fails ({}): slack = {}",
            w.contact,
            w.inequality,
            w.meaning,
            approx(&w.value)
        );
        let _ = writeln!(
            s,
            "    total force (f_t, f_n) = ({}, {}), mu = {}",
            approx(&w.force[0]),
            approx(&w.force[1]),
            w.friction
        );
        stiffness_lines(&mut s, &w.stiffness, float);
    }
    s
}

/// The witness's stiffness lines of a text report (planar and 3-D alike).
pub fn stiffness_lines(
    s: &mut String,
    st: &polybound_model::report::StiffnessReport<String>,
    float: bool,
) {
    if let (true, Some(sigma)) = (st.found, &st.sigma) {
        let _ = writeln!(
            s,
            "  a stiffness that produces it (α coordinates, eq. 25; tope {}, ε = {} × smallest):",
            st.tope.as_deref().unwrap_or("?"),
            st.epsilon.as_deref().unwrap_or("?")
        );
        let _ = writeln!(
            s,
            "    σ = ({})",
            sigma
                .iter()
                .map(|x| approx(x))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            s,
            "    response within 1 %: max |y(Σ) − y| = {} ≤ {}; the response itself {} the inequality",
            approx(st.distance.as_deref().unwrap_or("?")),
            approx(&st.tolerance),
            if st.response_violates == Some(true) {
                "violates"
            } else {
                "does not violate"
            }
        );
    } else {
        let _ = writeln!(
            s,
            "  no stiffness within 1 % of this vertex was found (ε down to 1e-{})",
            if float {
                polybound_core::float_signoff::FLOAT_MAX_EPSILON_EXPONENT
            } else {
                polybound_signoff::witness::MAX_EPSILON_EXPONENT
            }
        );
    }
}

/// Writes the report (full or summary, text or JSON); the exit code of its verdict. `r` is
/// the machine report (exact strings, or the float engine's numbers), `readable` the same
/// report with every value as a string in the input grammar, for the text; `stats` the
/// stream's filter statistics when the stream computed it (`--summary --json` prints them).
pub fn write<V: serde::Serialize + Clone>(
    summary: bool,
    json: bool,
    g: &Grasp<polybound_exact::Quadratic>,
    r: &CheckReport<V>,
    readable: &CheckReport<String>,
    stats: Option<Statistics>,
) -> u8 {
    match (summary, json) {
        (false, true) => {
            let s = crate::render::report_json(&polybound_core::stiffness::with_knowledge(r, g));
            crate::render::emit(&s);
        }
        (false, false) => {
            crate::render::emit(&text(g, readable));
            if let Some(l) = polybound_core::stiffness::knowledge_line(g) {
                crate::render::emitln(&l);
            }
        }
        (true, true) => {
            let s = crate::render::report_json(&polybound_core::stiffness::with_knowledge(
                summary_json(r, stats),
                g,
            ));
            crate::render::emit(&s);
        }
        (true, false) => crate::render::emit(&summary_text(g, readable)),
    }
    if r.verdict == "pass" {
        0
    } else {
        1
    }
}
