//! `polybound check FILE`: fixture sign-off over the file's wrench set. Exit 0 pass, 1 fail.
//!
//! The route (`polybound_core::route`): files without `--certificate` or stiffness knowledge
//! take the stream (`polybound_signoff::planar`: the kernel's filtered basis enumeration, no
//! vertex list, the same report byte for byte, in Q and Q(√d)); the others the listed route.
//! `--batch DIR_OR_JSONL` checks many grasps on all cores, one JSON line each (docs/scale.md).

use super::{core_err, Common};
use crate::render::check as render;
use polybound_core::float_signoff::{check_report_strings, float_check_with};
use polybound_core::route::{Request, Route};
use polybound_core::{check_report, CheckOptions};
use polybound_model::report::Certificate;
use polybound_model::spatial::AnyGrasp;
use std::path::{Path, PathBuf};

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
    /// least preload scale, vertex count, seconds; `polybound schema check-batch`), with or
    /// without --json. Exit 0 if all pass, 1 if any fails, 2 if any cannot be read or
    /// checked.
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

pub fn run(a: CheckArgs) -> Result<u8, String> {
    let file = &a.common.file;
    let request = Request {
        engine: a.common.engine.engine(),
        generic: a.route == RouteArg::Generic,
        certificate: a.certificate.is_some(),
    };
    request.validate().map_err(core_err(file))?;
    if a.batch {
        return super::batch::run(file, request);
    }
    let any = super::load_any(file)?;
    let route = request.choose(&any).map_err(core_err(file))?;
    // A three-dimensional file goes to its own module (docs/spatial.md).
    let g = match any {
        AnyGrasp::Planar(g) => g,
        AnyGrasp::Spatial(g3) => return super::check3::run(&a, &g3, route),
    };
    if route == Route::Float {
        // JSON: each value a string, the double as p/q (cmd::report_json); text: short decimals.
        // The streaming f64 path holds no vertex list; its fallback does, so it gets the
        // same memory budget as the exact engine's guard.
        let fc = float_check_with(&g, super::available_memory() / 2, !a.summary)
            .map_err(core_err(file))?;
        let readable = check_report_strings(&fc.report);
        return Ok(render::write(
            a.summary,
            a.common.json,
            &g,
            &fc.report,
            &readable,
            None,
        ));
    }
    if route == Route::Stream {
        let streamed =
            polybound_core::check::stream_report(&g, !a.summary).map_err(core_err(file))?;
        if let Some((r, stats)) = streamed {
            return Ok(render::write(
                a.summary,
                a.common.json,
                &g,
                &r,
                &r,
                Some(stats),
            ));
        }
    }
    // Input errors (a contact without friction) before the size guard.
    polybound_core::check::setup::<polybound_exact::Quadratic>(&g, "check")
        .map_err(core_err(file))?;
    super::guard::check(file, &g, a.certificate.is_some())?;
    let out = check_report(
        &g,
        &CheckOptions {
            engine: request.engine,
        },
    )
    .map_err(core_err(file))?;
    if let Some(path) = &a.certificate {
        write_certificate(file, path, out.certificate.clone())?;
    }
    Ok(render::write(
        a.summary,
        a.common.json,
        &g,
        &out.report,
        &out.report,
        None,
    ))
}

/// Writes the certificate with the grasp file verbatim as its `input`.
fn write_certificate(file: &Path, path: &Path, mut cert: Certificate) -> Result<(), String> {
    let text = crate::io::read_to_string(file)
        .map_err(|e| format!("{}: cannot read: {e}", file.display()))?;
    cert.input = polybound_model::json::parse_json(&text).map_err(|e| {
        format!(
            "{}: line {}, column {}: {}",
            file.display(),
            e.line,
            e.column,
            e.message
        )
    })?;
    let mut json = serde_json::to_string_pretty(&cert).expect("certificates serialize");
    json.push('\n');
    crate::io::write_file(path, json.as_bytes())
        .map_err(|e| format!("{}: cannot write the certificate: {e}", path.display()))
}
