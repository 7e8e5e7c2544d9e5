//! The 3-D sweep's report: the unexpected disagreements and the markdown table.

use super::compare::CaseReport3;
use super::NEAR_BOUNDARY;
use crate::Verdict;

/// Expected-to-agree cases that disagree: each is a bug in one engine.
pub fn unexpected_disagreements(reports: &[CaseReport3]) -> Vec<String> {
    reports
        .iter()
        .filter(|r| r.expected_to_agree && r.verdict == Verdict::Disagree)
        .map(|r| format!("{}: {}", r.id, r.differences.join("; ")))
        .collect()
}

fn pair(p: Option<(usize, usize)>) -> String {
    p.map_or("—".into(), |(a, b)| {
        if a == b {
            a.to_string()
        } else {
            format!("{a} vs {b}")
        }
    })
}

/// The markdown report of a 3-D sweep.
pub fn markdown3(reports: &[CaseReport3]) -> String {
    let agree = reports
        .iter()
        .filter(|r| r.verdict == Verdict::Agree)
        .count();
    let near = reports.iter().filter(|r| r.near_boundary).count();
    let bad = unexpected_disagreements(reports);
    let mut out = format!(
        "# Cross-check 3-D: exact vs float\n\n{} cases: {} agree, {} disagree; {} near-boundary \
         sign-offs (exact margin within {:.0e}); unexpected disagreements: {}.\n\n",
        reports.len(),
        agree,
        reports.len() - agree,
        near,
        NEAR_BOUNDARY,
        if bad.is_empty() {
            "none".into()
        } else {
            bad.len().to_string()
        }
    );
    out += &crate::report::totals_markdown(
        &crate::report::family_totals(reports.iter().map(|r| crate::report::TotalsRow {
            family: r.family,
            agree: r.verdict == Verdict::Agree,
            bug: r.expected_to_agree,
            worst_error: r.worst_error,
            exact_seconds: r.exact_seconds,
            float_seconds: r.float_seconds,
        })),
        "expected to agree",
    );
    out += "Counts exact vs float (one number when equal). Check: exact/float verdict.\n\n";
    out += "| case | k | field | rank | topes | pieces | vertices | bases | check | margin | verdict | worst error | exact s | float s | what differs |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for r in reports {
        let check = r.check.map_or("—".into(), |(a, b)| {
            let v = |p: bool| if p { "pass" } else { "fail" };
            format!("{}/{}", v(a), v(b))
        });
        let verdict = match (r.verdict, r.expected_to_agree, r.near_boundary) {
            (Verdict::Agree, _, true) => "agree (near-boundary)",
            (Verdict::Agree, _, false) => "agree",
            (Verdict::Disagree, true, _) => "**DISAGREE (expected to agree: bug)**",
            (Verdict::Disagree, false, _) => "**DISAGREE**",
        };
        out += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.3} | {:.3} | {} |\n",
            r.id,
            r.contacts,
            r.field,
            pair(r.rank),
            pair(r.topes),
            pair(r.pieces),
            pair(r.vertices),
            pair(r.bases),
            check,
            r.exact_margin.map_or("—".into(), |m| format!("{m:.1e}")),
            verdict,
            r.worst_error.map_or("—".into(), |e| format!("{e:.1e}")),
            r.exact_seconds,
            r.float_seconds,
            r.differences.join("; ").replace('|', "\\|"),
        );
    }
    out
}
