//! `polybound check FILE`: fixture sign-off over the file's wrench set. Exit 0 pass, 1 fail.
//!
//! Files without `--certificate` or stiffness knowledge take the stream
//! (`polybound_signoff::planar`: the kernel's filtered basis enumeration, no vertex list,
//! the same report byte for byte, in Q and Q(√d)); the others the generic route.
//! `--batch DIR_OR_JSONL` checks many grasps on all cores, one JSON line each (docs/scale.md).

use super::{core_err, Common};
use polybound_core::float_signoff::{check_report_strings, float_check_with};
use polybound_core::{check_report, CheckOptions, Engine};
use polybound_exact::Rational;
use polybound_exact::{approx_decimal, parse_number};
use polybound_model::report::{CheckReport, ContactCheck, Statistics};
use polybound_model::summary::{CheckSummary, ContactExtremes};
use polybound_model::Grasp;
use polybound_signoff::planar::{fast_sign_off_with, FastOptions};
use polybound_signoff::Setup;
use std::fmt::Write;
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct CheckArgs {
    #[command(flatten)]
    pub common: Common,
    /// Also write a certificate (every vertex with its basis, the extremes, the verdict) that
    /// `polybound verify` re-checks independently. It lists C(2k, 3) vertices or so per
    /// wrench vertex: a list beyond half of the available memory (POLYBOUND_AVAILABLE_MEMORY
    /// bytes, else the system's) is refused with exit 2 before any work.
    #[arg(long, value_name = "OUT.json")]
    pub certificate: Option<PathBuf>,
    /// Print counts and extremes only (verdict, vertex and violation counts, m and M per
    /// contact, the preload scales).
    #[arg(long, conflicts_with = "certificate")]
    pub summary: bool,
    /// FILE is a directory of grasp files (`*.json`) or a JSON Lines file (one grasp per
    /// line): check each on all cores and write one JSON line per grasp (name, verdict,
    /// least preload scale, vertex count, seconds; `polybound schema check-batch`). Exit 0
    /// if all pass, 1 if any fails, 2 if any cannot be read or checked.
    #[arg(long, conflicts_with_all = ["certificate", "summary"])]
    pub batch: bool,
    /// The exact engine's route: `auto` (the stream where it applies) or `generic`
    ///
    /// `auto` streams every basis through the filtered number kernel (no vertex list; every
    /// file without stiffness knowledge, unless --certificate); `generic` lists every vertex
    /// in exact field arithmetic, the reference route (slower, and refused by the memory
    /// guard on large grasps). Both give the same report; only `--summary --json`'s filter
    /// statistics are the stream's alone.
    #[arg(long, value_enum, default_value = "auto")]
    pub route: RouteArg,
}

/// `check --route`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum RouteArg {
    Auto,
    Generic,
}

/// Bytes the generic route holds per vertex coordinate, at the least: the exact value in
/// the vertex list (`Rational`: two `BigInt`s).
const BYTES_PER_COORDINATE: u64 = std::mem::size_of::<Rational>() as u64;
/// With `--certificate`, also the certificate's string for the value (a `String` with at
/// least one byte of text on the heap) and at least two bytes of its JSON text (`"0"` is 3).
const BYTES_PER_CERTIFIED_COORDINATE: u64 =
    BYTES_PER_COORDINATE + std::mem::size_of::<String>() as u64 + 1 + 2;

/// Refuses (exit 2), before it is built, a generic-route sign-off whose vertex list would
/// not fit in memory: the streaming fast path holds no list, but `--certificate` (which
/// lists every vertex), Q(√d) files and grasps outside the fast path's bit bounds do.
/// V vertices × 2k coordinates × bytes per coordinate is a lower bound on what the route
/// holds, with V counted exactly by the fast path's summary where it applies, else bounded
/// by C(2k, 3) bases per wrench vertex. Fires above half of [`super::available_memory`].
fn size_guard(a: &CheckArgs, g: &Grasp<polybound_exact::Quadratic>) -> Result<(), String> {
    let n = 2 * g.contacts.len() as u64;
    let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let wrench_vertices = g.wrench.vertices().len() as u64;
    let per = if a.certificate.is_some() {
        BYTES_PER_CERTIFIED_COORDINATE
    } else {
        BYTES_PER_COORDINATE
    };
    let need = |v: u64| v.saturating_mul(n).saturating_mul(per);
    let limit = super::available_memory() / 2;
    if need(bases.saturating_mul(wrench_vertices)) <= limit {
        return Ok(());
    }
    let count_in = |s: Setup<Rational>| {
        let opts = FastOptions {
            witness: false,
            positions: false,
            requirements: false,
        };
        fast_sign_off_with(&s, opts)
            .ok()
            .flatten()
            .map(|f| f.vertex_count as u64)
    };
    let counted = (g.radicand.is_none() && !polybound_core::stiffness::is_known(g))
        .then(|| polybound_core::check::setup::<Rational>(g, "check").ok())
        .flatten()
        .and_then(count_in);
    let (count, exact) = match counted {
        Some(c) => (c, true),
        None => (bases.saturating_mul(wrench_vertices), false),
    };
    if need(count) <= limit {
        return Ok(());
    }
    let size = |b: u64| match b >> 20 {
        0 => format!("{b} bytes"),
        m => format!("{m} MiB"),
    };
    let what = if a.certificate.is_some() {
        "the certificate lists every vertex"
    } else {
        "this file takes the generic route, which lists every vertex (the stream covers every file without stiffness knowledge)"
    };
    let advice = if a.certificate.is_some() {
        "drop --certificate (the report alone is computed streaming), or certify a smaller grasp"
    } else {
        "check a smaller grasp, or give the file's data as rationals"
    };
    Err(format!(
        "{}: contacts: {what}: {}{count} vertices of P̄ with {n} coordinates each, at least {} in memory ({count} × {n} × {per} bytes), more than half of the {} available; {advice}",
        a.common.file.display(),
        if exact { "" } else { "up to " },
        size(need(count)),
        size(limit * 2),
    ))
}

pub fn run(a: CheckArgs) -> Result<u8, String> {
    if a.common.engine.engine() == Engine::Float && a.route == RouteArg::Generic {
        return Err(format!(
            "{}: --route generic is a route of the exact engine: drop --engine float",
            a.common.file.display()
        ));
    }
    if a.batch {
        return batch::run(
            &a.common.file,
            a.common.engine.engine(),
            a.route == RouteArg::Generic,
        );
    }
    let file = &a.common.file;
    // A three-dimensional file goes to its own module (docs/spatial.md); a planar file
    // reads exactly as with `load`.
    let g = match super::load_any(file)? {
        polybound_model::spatial::AnyGrasp::Planar(g) => g,
        polybound_model::spatial::AnyGrasp::Spatial(g3) => return super::check3::run(&a, &g3),
    };
    let engine = a.common.engine.engine();
    if a.certificate.is_some() && polybound_core::stiffness::is_known(&g) {
        let field = if g.stiffness_ratio.is_some() {
            "stiffness_ratio"
        } else {
            "stiffness"
        };
        return Err(format!("{}: {field}: --certificate covers the unrestricted bound only (a certificate lists basic solutions, which the stiffness-sharpened bound does not have): drop --certificate, or drop the file's stiffness knowledge", file.display(), field = field));
    }
    if engine == Engine::Float && a.certificate.is_some() {
        return Err(format!("{}: --certificate needs --engine exact: a certificate is an exact proof, and f64 arithmetic certifies nothing (drop --engine float)", file.display()));
    }
    if engine == Engine::Float {
        // JSON: each value a string, the double as p/q (cmd::report_json); text: short decimals.
        // The streaming f64 path holds no vertex list; its fallback does, so it gets the
        // same memory budget as the exact engine's guard.
        let fc = float_check_with(&g, super::available_memory() / 2, !a.summary)
            .map_err(core_err(file))?;
        let readable = check_report_strings(&fc.report);
        return Ok(finish(&a, &g, &fc.report, &readable, None));
    }
    if a.certificate.is_none() && a.route == RouteArg::Auto {
        let streamed =
            polybound_core::check::stream_report(&g, !a.summary).map_err(core_err(file))?;
        if let Some((r, stats)) = streamed {
            return Ok(finish(&a, &g, &r, &r, Some(stats)));
        }
    }
    // Input errors (a contact without friction) before the size guard.
    polybound_core::check::setup::<polybound_exact::Quadratic>(&g, "check")
        .map_err(core_err(file))?;
    size_guard(&a, &g)?;
    let opts = CheckOptions { engine };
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
    Ok(finish(&a, &g, &out.report, &out.report, None))
}

/// Writes the report (full or summary, text or JSON); the exit code of its verdict. `r` is
/// the machine report (exact strings, or the float engine's numbers), `readable` the same
/// report with every value as a string in the input grammar, for the text; `stats` the
/// stream's filter statistics when the stream computed it (`--summary --json` prints them).
fn finish<V: serde::Serialize + Clone>(
    a: &CheckArgs,
    g: &Grasp<polybound_exact::Quadratic>,
    r: &CheckReport<V>,
    readable: &CheckReport<String>,
    stats: Option<Statistics>,
) -> u8 {
    match (a.summary, a.common.json) {
        (false, true) => {
            let s = crate::cmd::report_json(r);
            let s = polybound_core::stiffness::annotate_json(s, g);
            crate::cmd::emit(&s);
        }
        (false, false) => {
            crate::cmd::emit(&text(g, readable));
            if let Some(l) = polybound_core::stiffness::knowledge_line(g) {
                crate::cmd::emitln(&l);
            }
        }
        (true, true) => {
            let s = crate::cmd::report_json(&summary_json(r, stats));
            crate::cmd::emit(&polybound_core::stiffness::annotate_json(s, g));
        }
        (true, false) => crate::cmd::emit(&summary_text(g, readable)),
    }
    if r.verdict == "pass" {
        0
    } else {
        1
    }
}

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

/// The `--summary` text: counts and extremes only.
pub fn summary_text(g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) -> String {
    let mut s = String::new();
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

/// The readable report.
pub fn text(g: &Grasp<polybound_exact::Quadratic>, r: &CheckReport<String>) -> String {
    let float = r.engine == "float";
    let mut s = String::new();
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
    if float {
        let _ = writeln!(s, "  {FLOAT_NOTICE}");
    }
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

/// `check --batch`: many grasps on all cores, one JSON line each.
pub mod batch {
    use polybound_core::float_signoff::float_check_with;
    use polybound_core::{check_report, CheckOptions, Engine};
    use polybound_model::summary::{BatchChecked, BatchError, BatchLine};
    use rayon::prelude::*;
    use std::io::{IsTerminal, Write};
    use std::path::{Path, PathBuf};
    use std::time::Instant;

    /// One grasp of a batch: its name in the output and where its text comes from.
    enum Item {
        File(PathBuf),
        Line { name: String, text: String },
    }

    /// The items of a directory (its `*.json` files, sorted by name) or of a JSON Lines file
    /// (its nonblank lines, named `FILE:LINE`).
    fn items(path: &Path) -> Result<Vec<Item>, String> {
        if path.is_dir() {
            let mut v: Vec<PathBuf> = std::fs::read_dir(path)
                .map_err(|e| format!("{}: cannot read the directory: {e}", path.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "json") && p.is_file())
                .collect();
            v.sort();
            return Ok(v.into_iter().map(Item::File).collect());
        }
        crate::cmd::refuse_beyond(path, crate::cmd::MAX_BATCH_FILE_BYTES, "a batch file")?;
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        Ok(text
            .lines()
            .enumerate()
            .filter(|(_, l)| !l.trim().is_empty())
            .map(|(i, l)| Item::Line {
                name: format!("{}:{}", path.display(), i + 1),
                text: l.to_string(),
            })
            .collect())
    }

    /// 0 pass, 1 fail, 2 error; and the JSON line. `generic`: the exact engine's listing
    /// route (`--route generic`) instead of the stream.
    fn one(item: &Item, engine: Engine, generic: bool) -> (u8, BatchLine) {
        let start = Instant::now();
        let (name, loaded) = match item {
            Item::File(p) => (p.display().to_string(), crate::cmd::load_any(p)),
            Item::Line { name, text } => (
                name.clone(),
                polybound_model::spatial::parse_any(text).map_err(|e| format!("{name}: {e}")),
            ),
        };
        // (verdict, least preload scale as JSON: an exact string or a float number, count)
        let result = loaded.and_then(|any| {
            let line =
                |verdict: String, scale: serde_json::Value, count: usize| (verdict, scale, count);
            let g = match any {
                polybound_model::spatial::AnyGrasp::Planar(g) => g,
                // A three-dimensional grasp: the exact 3-D sign-off (docs/spatial.md).
                polybound_model::spatial::AnyGrasp::Spatial(g3) => {
                    let r = if engine == Engine::Float {
                        polybound_core::spatial_float::check_report3_float(&g3)
                    } else if generic {
                        polybound_core::spatial_check::check_report3_listed(&g3)
                    } else {
                        polybound_core::spatial_check::check_report3_with(&g3, false)
                    }
                    .map_err(|e| format!("{name}: {e}"))?;
                    return Ok(line(r.verdict, r.min_preload_scale.into(), r.vertex_count));
                }
            };
            if engine == Engine::Float {
                // Grasps run side by side: each fallback gets its share of the budget.
                let share =
                    crate::cmd::available_memory() / 2 / rayon::current_num_threads() as u64;
                return float_check_with(&g, share, false)
                    .map(|c| {
                        let r = c.report;
                        let mut scale = serde_json::Value::from(r.min_preload_scale);
                        polybound_core::floats::float_values_as_text(&mut scale);
                        line(r.verdict, scale, r.vertex_count)
                    })
                    .map_err(|e| format!("{name}: {e}"));
            }
            let streamed = if generic {
                None
            } else {
                polybound_core::check::stream_report(&g, false)
                    .map_err(|e| format!("{name}: {e}"))?
            };
            let r = match streamed {
                Some((r, _)) => r,
                None => check_report(&g, &CheckOptions { engine })
                    .map(|o| o.report)
                    .map_err(|e| format!("{name}: {e}"))?,
            };
            Ok(line(r.verdict, r.min_preload_scale.into(), r.vertex_count))
        });
        let seconds = start.elapsed().as_secs_f64();
        match result {
            Ok((verdict, scale, count)) => (
                if verdict == "pass" { 0 } else { 1 },
                BatchLine::Checked(BatchChecked {
                    name,
                    verdict: verdict.to_string(),
                    min_preload_scale: scale.as_str().map(str::to_string),
                    vertex_count: count,
                    seconds,
                }),
            ),
            Err(e) => (
                2,
                BatchLine::Error(BatchError {
                    name,
                    verdict: "error".into(),
                    error: e,
                    seconds,
                }),
            ),
        }
    }

    pub fn run(path: &Path, engine: Engine, generic: bool) -> Result<u8, String> {
        let items = items(path)?;
        let bar = if std::io::stderr().is_terminal() {
            let b = indicatif::ProgressBar::new(items.len() as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template(
                    "{elapsed_precise} [{bar:40}] {pos}/{len} ({per_sec}, eta {eta})",
                )
                .expect("a valid template")
                .progress_chars("=> "),
            );
            b
        } else {
            indicatif::ProgressBar::hidden()
        };
        // Results are small; they are collected and written in input order.
        let results: Vec<(u8, BatchLine)> = items
            .par_iter()
            .map(|it| {
                let r = one(it, engine, generic);
                bar.inc(1);
                r
            })
            .collect();
        bar.finish_and_clear();
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        let mut code = 0u8;
        for (c, line) in &results {
            code = code.max(*c);
            let text = serde_json::to_string(line).expect("lines serialize");
            if let Err(e) = writeln!(out, "{text}") {
                if e.kind() == std::io::ErrorKind::BrokenPipe {
                    return Ok(code);
                }
                return Err(format!("cannot write the batch report: {e}"));
            }
        }
        let _ = out.flush();
        Ok(code)
    }
}
