//! The sweep's report: a markdown table (one row per case), a per-family summary with
//! the parameter at which float stops agreeing, and the same as JSON.

use crate::cases::Family;
use crate::compare::{CaseReport, Summary, Verdict};
use crate::conditioning::limits;
use serde::Serialize;
use std::collections::BTreeMap;

/// Where a parametrised family (ε or δ = 10⁻¹, 10⁻², …) stops agreeing.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Threshold {
    pub family: String,
    /// Smallest parameter down to which every case agrees (`None` if the largest fails).
    pub agrees_down_to: Option<String>,
    /// Largest parameter at which float disagrees (`None` if it never does).
    pub first_disagreement: Option<String>,
    /// Some case below the first disagreement agrees again (the breakdown is not clean).
    pub recovers_below: bool,
    /// Verdict on the exact limit (parameter 0), if the family has one.
    pub limit: Option<Verdict>,
    /// Largest parameter from which on (down to the smallest) the float answer equals
    /// the exact answer of the unperturbed limit: float computes the degenerate grasp.
    pub float_is_exact_limit_from: Option<String>,
}

/// Totals and thresholds.
#[derive(Clone, Debug, Serialize)]
pub struct SweepSummary {
    pub cases: usize,
    pub agree: usize,
    pub disagree: usize,
    pub well_conditioned: usize,
    /// Well-conditioned cases that disagree: each is a bug in one of the engines.
    pub well_conditioned_disagreements: Vec<String>,
    pub thresholds: Vec<Threshold>,
    /// Per family: counts, the largest relative vertex error, each engine's total time.
    pub families: Vec<FamilyTotals>,
}

/// One family's line of the summary.
#[derive(Clone, Debug, Serialize)]
pub struct FamilyTotals {
    pub family: String,
    pub cases: usize,
    pub agree: usize,
    pub disagree: usize,
    pub well_conditioned_disagreements: usize,
    /// The largest worst relative vertex error over the family's matched cases.
    pub largest_error: Option<f64>,
    pub exact_seconds: f64,
    pub float_seconds: f64,
}

/// What the totals read of one case: its family, whether the engines agree, whether a
/// disagreement is a bug (well-conditioned, or expected to agree in 3-D), its worst
/// relative vertex error and both engines' times.
pub struct TotalsRow<'a> {
    pub family: &'a str,
    pub agree: bool,
    pub bug: bool,
    pub worst_error: Option<f64>,
    pub exact_seconds: f64,
    pub float_seconds: f64,
}

/// The families in order of first appearance, each totalled (the planar and 3-D sweeps).
pub fn family_totals<'a>(rows: impl Iterator<Item = TotalsRow<'a>>) -> Vec<FamilyTotals> {
    let mut out: Vec<FamilyTotals> = Vec::new();
    for r in rows {
        let i = match out.iter().position(|t| t.family == r.family) {
            Some(i) => i,
            None => {
                out.push(FamilyTotals {
                    family: r.family.to_string(),
                    cases: 0,
                    agree: 0,
                    disagree: 0,
                    well_conditioned_disagreements: 0,
                    largest_error: None,
                    exact_seconds: 0.0,
                    float_seconds: 0.0,
                });
                out.len() - 1
            }
        };
        let t = &mut out[i];
        t.cases += 1;
        if r.agree {
            t.agree += 1;
        } else {
            t.disagree += 1;
            t.well_conditioned_disagreements += usize::from(r.bug);
        }
        if let Some(e) = r.worst_error {
            t.largest_error = Some(t.largest_error.map_or(e, |m: f64| m.max(e)));
        }
        t.exact_seconds += r.exact_seconds;
        t.float_seconds += r.float_seconds;
    }
    out
}

/// The totals as a markdown table (`bugs` names the disagreements that are bugs).
pub fn totals_markdown(totals: &[FamilyTotals], bugs: &str) -> String {
    let mut out = format!(
        "| family | cases | agree | disagree ({bugs}) | largest relative vertex error | exact (s) | float (s) | exact / float |\n"
    );
    out += "|---|---|---|---|---|---|---|---|\n";
    for t in totals {
        out += &format!(
            "| {} | {} | {} | {} ({}) | {} | {:.3} | {:.3} | {} |\n",
            t.family,
            t.cases,
            t.agree,
            t.disagree,
            t.well_conditioned_disagreements,
            t.largest_error.map_or("—".into(), sci),
            t.exact_seconds,
            t.float_seconds,
            if t.float_seconds > 0.0 {
                format!("{:.1}", t.exact_seconds / t.float_seconds)
            } else {
                "—".into()
            },
        );
    }
    out + "\n"
}

pub fn summarise(reports: &[CaseReport]) -> SweepSummary {
    let agree = reports
        .iter()
        .filter(|r| r.verdict == Verdict::Agree)
        .count();
    let mut by_family: BTreeMap<&str, Vec<&CaseReport>> = BTreeMap::new();
    for r in reports {
        if !r.parameter.is_empty() {
            by_family.entry(r.family).or_default().push(r);
        }
    }
    let thresholds = by_family
        .into_iter()
        .map(|(family, rs)| {
            let mut t = threshold(family, &rs);
            // The perturbed triangle's limit is the exact triangle, a family of its own.
            if family == Family::TrianglePerturbed.name() {
                t.limit = reports
                    .iter()
                    .find(|r| r.family == Family::Triangle.name())
                    .map(|r| r.verdict);
            }
            t
        })
        .collect();
    SweepSummary {
        cases: reports.len(),
        agree,
        disagree: reports.len() - agree,
        well_conditioned: reports.iter().filter(|r| r.well_conditioned).count(),
        well_conditioned_disagreements: reports
            .iter()
            .filter(|r| r.well_conditioned && r.verdict == Verdict::Disagree)
            .map(|r| r.id.clone())
            .collect(),
        thresholds,
        families: family_totals(reports.iter().map(|r| TotalsRow {
            family: r.family,
            agree: r.verdict == Verdict::Agree,
            bug: r.well_conditioned,
            worst_error: r.worst_error,
            exact_seconds: r.exact_seconds,
            float_seconds: r.float_seconds,
        })),
    }
}

/// The exponent m of a parameter `1e-m` (larger m = smaller parameter).
fn exponent(p: &str) -> Option<u32> {
    p.strip_prefix("1e-")?.parse().ok()
}

fn threshold(family: &str, rs: &[&CaseReport]) -> Threshold {
    let mut swept: Vec<(u32, &CaseReport)> = rs
        .iter()
        .filter_map(|r| exponent(&r.parameter).map(|m| (m, *r)))
        .collect();
    swept.sort_by_key(|(m, _)| *m);
    let first_bad = swept
        .iter()
        .position(|(_, r)| r.verdict == Verdict::Disagree);
    let agrees_down_to = match first_bad {
        Some(0) => None,
        Some(i) => Some(swept[i - 1].1.parameter.clone()),
        None => swept.last().map(|(_, r)| r.parameter.clone()),
    };
    Threshold {
        family: family.to_string(),
        agrees_down_to,
        first_disagreement: first_bad.map(|i| swept[i].1.parameter.clone()),
        recovers_below: first_bad
            .is_some_and(|i| swept[i..].iter().any(|(_, r)| r.verdict == Verdict::Agree)),
        limit: rs.iter().find(|r| r.parameter == "0").map(|r| r.verdict),
        float_is_exact_limit_from: swept
            .iter()
            .rev()
            .take_while(|(_, r)| {
                r.float_vs_exact_limit
                    .as_ref()
                    .is_some_and(|d| d.is_empty())
            })
            .last()
            .map(|(_, r)| r.parameter.clone()),
    }
}

fn counts(s: &Result<Summary, String>) -> String {
    match s {
        Ok(s) => format!("{}/{}/{}", s.topes, s.pieces, s.vertices),
        Err(_) => "refused".into(),
    }
}

fn sci(x: f64) -> String {
    if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.1e}")
    }
}

fn escape(s: &str) -> String {
    s.replace('|', "\\|")
}

/// The markdown report: summary, thresholds, then one row per case.
pub fn markdown(reports: &[CaseReport]) -> String {
    let s = summarise(reports);
    let tolerance = reports.first().map_or(1e-9, |r| r.float_tolerance);
    let (least_margin, largest_resolution) = limits(tolerance);
    let mut out = String::new();
    out += &format!(
        "# Cross-check: exact vs float\n\nFloat tolerance ε = {:.0e}. {} cases: {} agree, {} \
         disagree. {} well-conditioned (margin ≥ {:.0e}, resolution ≤ {:.0e}); disagreements \
         among them: {}.\n\n",
        tolerance,
        s.cases,
        s.agree,
        s.disagree,
        s.well_conditioned,
        least_margin,
        largest_resolution,
        if s.well_conditioned_disagreements.is_empty() {
            "none".to_string()
        } else {
            s.well_conditioned_disagreements.join(", ")
        }
    );
    out += &totals_markdown(&s.families, "well-conditioned");
    if !s.thresholds.is_empty() {
        out += "| family | float agrees down to | first disagreement | agrees again below | float = exact answer of the limit (0) from | limit (0) itself |\n";
        out += "|---|---|---|---|---|---|\n";
        for t in &s.thresholds {
            out += &format!(
                "| {} | {} | {} | {} | {} | {} |\n",
                t.family,
                t.agrees_down_to.as_deref().unwrap_or("—"),
                t.first_disagreement
                    .as_deref()
                    .map_or("none".to_string(), |p| format!("**{p}**")),
                if t.recovers_below { "yes" } else { "no" },
                t.float_is_exact_limit_from.as_deref().unwrap_or("never"),
                match t.limit {
                    Some(Verdict::Agree) => "agree",
                    Some(Verdict::Disagree) => "**DISAGREE**",
                    None => "—",
                }
            );
        }
        out += "\n";
    }
    out += "Counts are topes/pieces/vertices. Margin: smallest exactly-nonzero decision \
            quantity in the float engine's units; ρ: f64's resolution of the data in those units; \
            zeros: exact degeneracies (parallel pairs + dependent triples + wrench-coplanar \
            pairs). Error: worst relative vertex error of the one-to-one matching.\n\n";
    out += "| case | k | field | margin | ρ | zeros | exact | float | verdict | worst error | what differs |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for r in reports {
        let margin = r.conditioning.margin.map_or("—".into(), sci);
        let mut what = r.differences.join("; ");
        if r.verdict == Verdict::Disagree
            && r.float_vs_exact_limit
                .as_ref()
                .is_some_and(|d| d.is_empty())
        {
            what += " — float's answer is the exact answer of the unperturbed limit";
        }
        let verdict = match (r.verdict, r.well_conditioned) {
            (Verdict::Agree, _) => "agree".to_string(),
            (Verdict::Disagree, true) => "**DISAGREE (well-conditioned: bug)**".to_string(),
            (Verdict::Disagree, false) => "**DISAGREE**".to_string(),
        };
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            escape(&r.id),
            r.contacts,
            r.field,
            margin,
            sci(r.conditioning.resolution),
            r.conditioning.exact_zeros(),
            counts(&r.exact),
            counts(&r.float),
            verdict,
            r.worst_error.map_or("—".into(), sci),
            escape(&what),
        );
    }
    out
}

/// The JSON report: `{"summary": …, "cases": […]}`.
pub fn json(reports: &[CaseReport]) -> serde_json::Value {
    #[derive(Serialize)]
    struct Out<'a> {
        summary: SweepSummary,
        cases: &'a [CaseReport],
    }
    serde_json::to_value(Out {
        summary: summarise(reports),
        cases: reports,
    })
    .unwrap_or(serde_json::Value::Null)
}
