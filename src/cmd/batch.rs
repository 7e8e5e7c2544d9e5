//! `check --batch`: many grasps on all cores, one JSON line each (docs/scale.md).

use super::{batch_items as items, BatchItem as Item};
use polybound_core::float_signoff::float_check_with;
use polybound_core::route::{Request, Route};
use polybound_core::{check_report, CheckOptions};
use polybound_model::spatial::AnyGrasp;
use polybound_model::summary::{BatchChecked, BatchError, BatchLine};
use rayon::prelude::*;
use std::io::{IsTerminal, Write};
use std::path::Path;
use std::time::Instant;

/// 0 pass, 1 fail, 2 error; and the JSON line. The route is the route table's
/// (`polybound_core::route`), as for `check` on the file alone.
fn one(item: &Item, request: Request) -> (u8, BatchLine) {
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
        let route = request.choose(&any).map_err(|e| format!("{name}: {e}"))?;
        let g = match any {
            AnyGrasp::Planar(g) => g,
            // A three-dimensional grasp: the exact 3-D sign-off (docs/spatial.md).
            AnyGrasp::Spatial(g3) => {
                let r = match route {
                    Route::Float => polybound_core::spatial_float::check_report3_float(&g3),
                    Route::Listed => polybound_core::spatial_check::check_report3_listed(&g3),
                    Route::Stream => polybound_core::spatial_check::check_report3_with(&g3, false),
                }
                .map_err(|e| format!("{name}: {e}"))?;
                return Ok(line(r.verdict, r.min_preload_scale.into(), r.vertex_count));
            }
        };
        if route == Route::Float {
            // Grasps run side by side: each fallback gets its share of the budget.
            let share = crate::cmd::available_memory() / 2 / rayon::current_num_threads() as u64;
            return float_check_with(&g, share, false)
                .map(|c| {
                    let r = c.report;
                    let mut scale = serde_json::Value::from(r.min_preload_scale);
                    polybound_core::floats::float_values_as_text(&mut scale);
                    line(r.verdict, scale, r.vertex_count)
                })
                .map_err(|e| format!("{name}: {e}"));
        }
        let streamed = if route == Route::Stream {
            polybound_core::check::stream_report(&g, false).map_err(|e| format!("{name}: {e}"))?
        } else {
            None
        };
        let r = match streamed {
            Some((r, _)) => r,
            None => check_report(
                &g,
                &CheckOptions {
                    engine: request.engine,
                },
            )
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

/// Signs off every item on all cores; in input order, each item's exit code (0 pass, 1 fail,
/// 2 error) and JSON line. `done` is called as each item finishes. The Python package's
/// `sweep` calls this too.
pub fn check_items(
    items: &[Item],
    request: Request,
    done: impl Fn() + Sync,
) -> Vec<(u8, BatchLine)> {
    items
        .par_iter()
        .map(|it| {
            let r = one(it, request);
            done();
            r
        })
        .collect()
}

pub fn run(path: &Path, request: Request) -> Result<u8, String> {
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
    let results = check_items(&items, request, || bar.inc(1));
    bar.finish_and_clear();
    let mut out = std::io::BufWriter::new(crate::io::stdout());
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
