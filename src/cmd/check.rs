//! `polybound check FILE`: fixture sign-off over the file's wrench set. Exit 0 pass, 1 fail.

use super::{core_err, load, Common};
use polybound_core::{check_report, CheckOptions};
use polybound_exact::{approx_decimal, parse_number};
use polybound_model::report::{CheckReport, ContactCheck};
use polybound_model::Grasp;
use std::fmt::Write;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    #[command(flatten)]
    pub common: Common,
    /// Also write a certificate (every vertex with its basis, the extremes, the verdict) that
    /// `polybound verify` re-checks independently.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
}

pub fn run(a: CheckArgs) -> Result<u8, String> {
    let file = &a.common.file;
    let g = load(file)?;
    let opts = CheckOptions {
        engine: a.common.engine.engine(),
    };
    let out = check_report(&g, &opts).map_err(core_err(file))?;
    if let Some(path) = &a.certificate {
        let text = std::fs::read_to_string(file)
            .map_err(|e| format!("{}: cannot read: {e}", file.display()))?;
        let input = polybound_model::json::parse_json(&text).map_err(|e| {
            format!(
                "{}: line {}, column {}: {}",
                file.display(),
                e.line,
                e.column,
                e.message
            )
        })?;
        let mut cert = out.certificate.clone();
        cert.input = input;
        let mut json = serde_json::to_string_pretty(&cert).expect("certificates serialize");
        json.push('\n');
        std::fs::write(path, json)
            .map_err(|e| format!("{}: cannot write the certificate: {e}", path.display()))?;
    }
    if a.common.json {
        let mut s = serde_json::to_string_pretty(&out.report).expect("reports serialize");
        s.push('\n');
        crate::cmd::emit(&s);
    } else {
        crate::cmd::emit(&text(&g, &out.report));
    }
    Ok(if out.report.verdict == "pass" { 0 } else { 1 })
}

/// `exact ≈ decimal` for an exact value in the input grammar.
pub(crate) fn approx(v: &str) -> String {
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

/// The readable report.
pub fn text(g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "sign-off (exact, in {}): {}",
        r.field,
        r.verdict.to_uppercase()
    );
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
    match (&r.min_preload_scale, r.preload_given) {
        (Some(l), true) => {
            let range = match &r.max_preload_scale {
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
        let st = &w.stiffness;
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
                polybound_signoff::witness::MAX_EPSILON_EXPONENT
            );
        }
    }
    s
}
