//! The `design` report (`model::summary::DesignReport`) from a search's outcome, the winner's
//! optimal preload (by `preload`'s own synthesis on the winner's grasp) and its sign-off
//! certificate (the winner's grasp file with that preload, as `check --certificate` writes
//! it; `verify` accepts it).

use crate::design::{DesignOptions, DesignOutcome};
use crate::preload::{preload_report, PreloadOptions};
use crate::{CoreError, Engine, Objective};
use polybound_exact::OrderedField;
use polybound_model::design::Design;
use polybound_model::spatial::AnyGrasp;
use polybound_model::summary::{
    DesignFailure, DesignPreload, DesignRanked, DesignReport, DesignStatistics,
};
use serde_json::{json, Value};

/// The winner: its grasp file with the optimal preload, and that preload per contact.
pub struct Winner {
    pub document: String,
    pub preload: Vec<DesignPreload>,
}

fn labels(d: &Design, l: &[usize]) -> Vec<String> {
    l.iter().map(|&i| d.label(i)).collect()
}

/// One contact's preload: the report's entry and the grasp file's `preload` entry
/// (`tangential` as the file gives it: a number planar, a pair in 3-D).
fn entry(
    d: &Design,
    candidate: usize,
    contact: usize,
    file_tangential: Value,
    tangential: Vec<String>,
    normal: String,
    force: Vec<String>,
) -> (DesignPreload, Value) {
    let j = json!({"tangential": file_tangential, "normal": normal});
    let e = DesignPreload {
        contact,
        candidate,
        label: d.label(candidate),
        tangential,
        normal,
        force,
    };
    (e, j)
}

/// The optimal preload of layout `l` and its grasp file with that preload.
pub fn winner(d: &Design, l: &[usize], objective: Objective) -> Result<Winner, CoreError> {
    let (entries, preload_json): (Vec<DesignPreload>, Vec<Value>) = match &d.grasp {
        AnyGrasp::Planar(g) => {
            let opts = PreloadOptions {
                engine: Engine::Exact,
                objective,
                generic: false,
            };
            let r = preload_report(&g.select(l), &opts)?;
            let p = r.report.optimal.preload.unwrap_or_default();
            p.into_iter()
                .zip(l)
                .map(|(e, &c)| {
                    entry(
                        d,
                        c,
                        e.contact,
                        json!(e.tangential),
                        vec![e.tangential],
                        e.normal,
                        e.force,
                    )
                })
                .unzip()
        }
        AnyGrasp::Spatial(g) => {
            let r =
                crate::spatial_preload::preload_report3(&g.select(l), Engine::Exact, objective)?;
            let p = r.report.optimal.preload.unwrap_or_default();
            p.into_iter()
                .zip(l)
                .map(|(e, &c)| {
                    let t = json!(e.tangential);
                    entry(d, c, e.contact, t, e.tangential, e.normal, e.force)
                })
                .unzip()
        }
    };
    Ok(Winner {
        document: d.layout_document(l, Some(Value::Array(preload_json))),
        preload: entries,
    })
}

/// The sign-off certificate of the winner's grasp file (it must pass: the preload is
/// optimal in closed cones).
pub fn certificate(w: &Winner) -> Result<String, CoreError> {
    let reread = |e: polybound_model::InputError| {
        CoreError::at(
            "",
            format!("internal: the winner's grasp file does not read back: {e}"),
        )
    };
    match polybound_model::spatial::parse_any(&w.document).map_err(reread)? {
        AnyGrasp::Planar(g) => {
            let out = crate::check_report(&g, &crate::CheckOptions::default())?;
            let mut cert = out.certificate;
            cert.input = polybound_model::json::parse_json(&w.document)
                .map_err(|e| CoreError::at("", format!("internal: {}", e.message)))?;
            let mut s = serde_json::to_string_pretty(&cert).expect("certificates serialize");
            s.push('\n');
            Ok(s)
        }
        AnyGrasp::Spatial(g3) => crate::spatial_certificate::write_certificate3(&g3),
    }
}

/// The report of a finished search.
pub fn report(
    d: &Design,
    opts: &DesignOptions,
    out: &DesignOutcome,
    winner: Option<&Winner>,
    seconds: f64,
) -> DesignReport {
    let (dimension, field) = match &d.grasp {
        AnyGrasp::Planar(g) => (2, g.field_name()),
        AnyGrasp::Spatial(g) => (3, g.field_name()),
    };
    let best = out.top.first();
    DesignReport {
        name: d.name.clone(),
        dimension,
        engine: "exact".into(),
        field,
        candidates: d.candidates(),
        minimises: opts.objective.name().into(),
        optimal: out.optimal,
        chosen: best.map(|b| b.layout.clone()),
        labels: best.map(|b| labels(d, &b.layout)),
        objective: best.map(|b| b.value.exact_string()),
        preload: winner.map(|w| w.preload.clone()),
        layouts_total: out.layouts_total,
        layouts_evaluated: out.layouts_evaluated,
        top: out
            .top
            .iter()
            .map(|r| DesignRanked {
                chosen: r.layout.clone(),
                labels: labels(d, &r.layout),
                objective: r.value.exact_string(),
            })
            .collect(),
        failures: out
            .failures
            .iter()
            .map(|f| DesignFailure {
                chosen: f.layout.clone(),
                labels: labels(d, &f.layout),
                reason: f.reason.clone(),
            })
            .collect(),
        statistics: DesignStatistics {
            seconds,
            threads: rayon::current_num_threads(),
            layouts_bounded: out.layouts_bounded,
            pruned: out
                .layouts_total
                .saturating_sub(out.layouts_evaluated as u128),
        },
    }
}
