//! `check --engine float`: the float sign-off (streaming path first, the materialised route
//! within a byte limit) and its `CheckReport<f64>`, and the placeholder certificate of
//! `check_output`.

use super::NO_CERTIFICATE;
use super::{check_report_strings, ensure_finite, float_setup, signoff_error, tolerances};
use crate::check::CheckOutput;
use crate::CoreError;
use polybound_exact::Quadratic;
use polybound_float::signoff::{self as fs, FloatSetup, FloatSignoff};
use polybound_model::report::{
    AttainedAt, Certificate, CheckReport, CheckWitness, ContactCheck, StiffnessReport,
};
use polybound_model::{coordinate_labels, Grasp};

/// The float sign-off and its report.
///
/// From the streaming path (`polybound_float::signoff::stream`) `signoff.vertices` holds only
/// the vertices the report names; `vertex_index[i]` is the 0-based position of
/// `signoff.vertices[i]` in the full list of `vertex_count` vertices (from the materialised
/// route: 0, 1, 2, …).
#[derive(Clone, Debug)]
pub struct FloatCheck {
    pub report: CheckReport<f64>,
    pub signoff: FloatSignoff,
    pub setup: FloatSetup,
    pub vertex_index: Vec<usize>,
    pub vertex_count: usize,
    /// Whether the streaming path answered (else the materialised route did).
    pub streamed: bool,
}

fn verdict(pass: bool) -> String {
    if pass { "pass" } else { "fail" }.to_string()
}

/// The f64 sign-off of the file, as `CheckReport<f64>`: [`float_check_within`] without a
/// memory limit.
pub fn float_check(g: &Grasp<Quadratic>) -> Result<FloatCheck, CoreError> {
    float_check_within(g, u64::MAX)
}

/// A lower bound on the bytes of the materialised route's vertex list: C(2k, 3) basic
/// solutions of 2k doubles per wrench vertex (saturating).
pub fn materialised_bytes(s: &FloatSetup) -> u64 {
    let n = 2 * s.contacts() as u128;
    let bases = n * n.saturating_sub(1) * n.saturating_sub(2) / 6;
    let bytes = bases * n * 8 * s.wrench_vertices.len() as u128;
    u64::try_from(bytes).unwrap_or(u64::MAX)
}

/// The f64 sign-off by the streaming path (`polybound_float::signoff::stream`), which gives
/// the materialised route's report bit for bit wherever it answers; where it declines, by
/// the materialised route (`signoff::sign_off`) — unless that would need more than
/// `limit_bytes` for its vertex list ([`materialised_bytes`]): then an error suggesting the
/// exact engine, which streams, instead of an allocation the kernel kills.
pub fn float_check_within(g: &Grasp<Quadratic>, limit_bytes: u64) -> Result<FloatCheck, CoreError> {
    float_check_with(g, limit_bytes, true)
}

/// [`float_check_within`]; without `full` the streaming path skips the stiffness witness and
/// the vertex positions (`check --summary` and `--batch` print neither: the report then has
/// no witness stiffness and vertex indices 1). The materialised fallback computes them anyway.
pub fn float_check_with(
    g: &Grasp<Quadratic>,
    limit_bytes: u64,
    full: bool,
) -> Result<FloatCheck, CoreError> {
    let s = float_setup(g, "check")?;
    let tol = tolerances();
    let opts = polybound_float::signoff::stream::FloatFastOptions {
        witness: full,
        positions: full,
    };
    let fast = polybound_float::signoff::stream::fast_sign_off_with(&s, &tol, opts)
        .map_err(|e| signoff_error(g, e))?;
    let (r, vertex_index, vertex_count, streamed) = match fast {
        Some(f) => (f.signoff, f.index, f.vertex_count, true),
        None => {
            let need = materialised_bytes(&s);
            if need > limit_bytes {
                // the need rounded up, the limit down: never "1 MiB, more than 1 MiB"
                return Err(CoreError::at(
                    "",
                    format!(
                        "the float engine's streaming path cannot decide this file (a near-tie inside its tolerances, or a rank-2 grasp), and its fallback would need {} MiB for the vertex list, more than the limit of {} MiB: use --engine exact, which streams",
                        need.div_ceil(1 << 20),
                        limit_bytes >> 20
                    ),
                ));
            }
            let r = fs::sign_off(&s, &tol).map_err(|e| signoff_error(g, e))?;
            let n = r.vertices.len();
            (r, (0..n).collect(), n, false)
        }
    };
    let report = report_indexed(&s, &r, &vertex_index, vertex_count);
    ensure_finite(&report)?;
    Ok(FloatCheck {
        report,
        signoff: r,
        setup: s,
        vertex_index,
        vertex_count,
        streamed,
    })
}

/// Where a vertex is attained; `index` maps positions in `r.vertices` to positions in the
/// full list.
fn attained(r: &FloatSignoff, index: &[usize], idx: usize) -> AttainedAt<f64> {
    let v = &r.vertices[idx];
    AttainedAt {
        vertex: index[idx] + 1,
        wrench_vertex: v.wrench_vertex + 1,
        force_change: v.y.clone(),
    }
}

/// The check report (docs/format.md, "check report") of a float sign-off whose `vertices`
/// is the full list (the exact `check::report`, value for value).
pub fn report(s: &FloatSetup, r: &FloatSignoff) -> CheckReport<f64> {
    let n = r.vertices.len();
    report_indexed(s, r, &(0..n).collect::<Vec<_>>(), n)
}

/// [`report`] for a sign-off whose `vertices` are the named ones only: `index[i]` is the
/// 0-based position of `r.vertices[i]` in the full list of `vertex_count` vertices (the
/// streaming path's `FastFloatSignoff`).
pub fn report_indexed(
    s: &FloatSetup,
    r: &FloatSignoff,
    index: &[usize],
    vertex_count: usize,
) -> CheckReport<f64> {
    let k = s.contacts();
    let f0 = s.preload_or_zero();
    let contacts = (0..k)
        .map(|i| {
            let e = &r.extremes[i];
            let l = &r.lemma_5_1[i];
            ContactCheck {
                contact: i + 1,
                min_normal_change: e.min_normal,
                max_tangential_change: e.max_tangential,
                lemma_5_1_preload: l.printed,
                verdict: verdict(r.evaluation.per_contact[i].is_none()),
                friction: s.friction[i],
                preload: f0[i].to_vec(),
                min_normal_change_at: attained(r, index, e.min_normal_at),
                max_tangential_change_at: attained(r, index, e.max_tangential_at),
                lemma_5_1_s: l.s,
                lemma_5_1_preload_as_proved: l.as_proved,
            }
        })
        .collect();
    let witness = r.evaluation.worst.as_ref().map(|v| {
        let vx = &r.vertices[v.vertex];
        let i = v.contact;
        let none = fs::FloatStiffnessWitness {
            tope: None,
            stiffness: None,
            epsilon_exponent: None,
            response: None,
            distance: None,
            tolerance: 0.01,
        };
        let sw = r.stiffness_witness.as_ref().unwrap_or(&none);
        let response_violates = sw.response.as_ref().map(|y| {
            let ft = f0[i][0] + y[2 * i];
            let fnn = f0[i][1] + y[2 * i + 1];
            v.inequality.slack(s.friction[i], ft, fnn) < -r.tolerances.slack[i]
        });
        CheckWitness {
            wrench_vertex: vx.wrench_vertex + 1,
            wrench: s.wrench_vertices[vx.wrench_vertex].to_vec(),
            force_change: vx.y.clone(),
            vertex: index[v.vertex] + 1,
            contact: i + 1,
            inequality: v.inequality.text().to_string(),
            meaning: v.inequality.meaning().to_string(),
            value: v.slack,
            force: v.force.to_vec(),
            friction: s.friction[i],
            stiffness: StiffnessReport {
                found: sw.found(),
                tope: sw.tope.clone(),
                sigma: sw.stiffness.clone(),
                epsilon: sw.epsilon_exponent.map(|e| format!("1e-{e}")),
                response: sw.response.clone(),
                distance: sw.distance,
                tolerance: sw.tolerance,
                response_violates,
            },
        }
    });
    CheckReport {
        verdict: verdict(r.passes()),
        contacts,
        min_preload_scale: r.preload_scale.as_ref().map(|p| p.least),
        witness,
        engine: "float".into(),
        field: "f64".into(),
        coordinates: coordinate_labels(k),
        preload_given: s.preload.is_some(),
        max_preload_scale: r.preload_scale.as_ref().and_then(|p| p.greatest),
        wrench_vertices: s.wrench_vertices.iter().map(|w| w.to_vec()).collect(),
        vertex_count,
        violations: r.evaluation.violations,
    }
}

/// The placeholder certificate of a float check (see the `float_signoff` module doc).
fn no_certificate(k: usize) -> Certificate {
    Certificate {
        format: NO_CERTIFICATE.into(),
        version: 0,
        input: serde_json::Value::Null,
        field: "f64".into(),
        coordinates: coordinate_labels(k),
        rank: 0,
        wrench_vertices: Vec::new(),
        friction: Vec::new(),
        preload: Vec::new(),
        vertices: Vec::new(),
        contacts: Vec::new(),
        verdict: "none".into(),
        witness: None,
        min_preload_scale: None,
    }
}

/// `check --engine float` through `check_report`: the report with
/// [`decimal`](super::decimal) strings and a placeholder certificate.
pub fn check_output(g: &Grasp<Quadratic>) -> Result<CheckOutput, CoreError> {
    let c = float_check(g)?;
    Ok(CheckOutput {
        report: check_report_strings(&c.report),
        certificate: no_certificate(c.setup.contacts()),
    })
}
