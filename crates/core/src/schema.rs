//! JSON Schemas (draft 2020-12) of the reports, derived from their serde types with
//! schemars, one per report name (`polybound schema NAME`). A name covers both dimensions
//! where the command takes both: its schema is `anyOf` the planar and the spatial report.
//! Every value prints as text ([`ExactValue`]); objects admit no undocumented field.
//! docs/format.md ("Schemas") describes them; tests/schema.rs validates every stored report
//! of the golden suite against them.

use crate::spatial::{BoundReport3, BoundSummary3};
use crate::spatial_check::CheckReport3;
use crate::spatial_preload::Preload3Report;
use polybound_model::report::{
    BoundReport, Certificate, Certificate3, CheckReport, ExactValue, PreloadReport,
};
use polybound_model::summary::{
    BatchLine, BoundSummary, CheckSummary, PlotReport, PlotReport3, ResponseReport, VerifyReport,
    WithStiffness,
};
use schemars::JsonSchema;

/// A report of either dimension.
#[derive(JsonSchema)]
#[serde(untagged)]
#[allow(dead_code)] // a schema shape only
enum EitherDimension<P, S> {
    Planar(P),
    Spatial(S),
}

/// The report names, each with the command that prints it.
pub const NAMES: &[(&str, &str)] = &[
    ("bound", "bound --json"),
    ("bound-summary", "bound --summary --json"),
    ("check", "check --json"),
    ("check-summary", "check --summary --json"),
    ("check-batch", "check --batch (one line)"),
    ("design", "design --json"),
    ("preload", "preload --json"),
    ("response", "response --json"),
    ("verify", "verify --json"),
    ("plot", "plot --json"),
    ("certificate", "the file check --certificate writes"),
];

/// The schema of a report, by its name in [`NAMES`]; `None` for an unknown name.
pub fn schema(name: &str) -> Option<serde_json::Value> {
    type V = ExactValue;
    let s = match name {
        "bound" => {
            schemars::schema_for!(EitherDimension<WithStiffness<BoundReport<V>>, BoundReport3<V>>)
        }
        "bound-summary" => schemars::schema_for!(EitherDimension<BoundSummary<V>, BoundSummary3>),
        "check" => {
            schemars::schema_for!(EitherDimension<WithStiffness<CheckReport<V>>, CheckReport3>)
        }
        "check-summary" => schemars::schema_for!(WithStiffness<CheckSummary<V>>),
        "check-batch" => schemars::schema_for!(BatchLine),
        "design" => schemars::schema_for!(polybound_model::summary::DesignReport),
        "preload" => {
            schemars::schema_for!(EitherDimension<WithStiffness<PreloadReport<V>>, Preload3Report>)
        }
        "response" => schemars::schema_for!(ResponseReport),
        "verify" => schemars::schema_for!(VerifyReport),
        "plot" => schemars::schema_for!(EitherDimension<PlotReport, PlotReport3>),
        "certificate" => schemars::schema_for!(EitherDimension<Certificate, Certificate3>),
        _ => return None,
    };
    let mut v = s.to_value();
    if let Some(o) = v.as_object_mut() {
        let title = NAMES.iter().find(|(n, _)| *n == name).map(|(_, c)| *c);
        o.insert(
            "title".into(),
            format!("polybound {}", title.unwrap_or(name)).into(),
        );
        o.insert(
            "description".into(),
            format!(
                "The report `polybound {}` prints (docs/format.md). Values are exact text.",
                title.unwrap_or(name)
            )
            .into(),
        );
    }
    Some(v)
}
