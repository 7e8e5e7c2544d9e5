//! `check --engine float` and `preload --engine float`: the sign-off of
//! `polybound_float::signoff` (the f64 mirror of `polybound-signoff`) as the same reports the
//! exact engine writes, with `engine: "float"` and `field: "f64"`.
//!
//! - The file's exact values are rounded to the nearest f64 here, at the float engine's door
//!   ([`crate::floats`]); a value outside f64's range is an error naming its field. Files that
//!   restrict stiffnesses (`stiffness`, `stiffness_ratio`) are refused: the float sign-off is
//!   over every stiffness, and silently ignoring a restriction would change the question.
//! - Verdict rules and tolerances are those of `polybound_float::signoff` (its module doc:
//!   a slack counts as a violation only below −ε(1 + μ_i)F/|n_i|, F the data's physical force
//!   scale, ε = 1e-9).
//! - [`float_check`] / [`float_preload`] give `CheckReport<f64>` / `PreloadReport<f64>`:
//!   the binary prints every value with `--json` as a string, the double's exact value as
//!   an integer or `p/q` ([`crate::floats::float_values_as_text`]), as exact reports print
//!   values (docs/format.md, "Numbers") and as `bound --engine float` does;
//!   `"engine": "float"` marks them as the mirror's. Every value is checked finite here
//!   ([`ensure_finite`]), so the JSON never holds `null` for a NaN.
//! - Through the engine-agnostic entry points (`check_report`, `preload_report`, whose
//!   reports are `String`-valued) each double is its shortest round-trip decimal
//!   ([`decimal`]): a value in the input grammar that reads back as the same double, bit
//!   for bit. The binary's text reports use these strings.
//! - [`float_check`] runs the streaming sign-off (`polybound_float::signoff_fast`) first,
//!   which gives the materialised route's report bit for bit or declines; only then the
//!   materialised route (`signoff::sign_off`), refused by [`float_check_within`] when its
//!   vertex list would exceed a byte limit. Report vertex indices come from the streaming
//!   path's `index` ([`report_indexed`]).
//! - There is no float certificate: `CheckOutput::certificate` of a float check is a
//!   placeholder whose `format` is [`NO_CERTIFICATE`] (and which `verify` rejects); the
//!   binary refuses `check --engine float --certificate`.
//!
//! Why one file: not yet split; candidates: the conversion to a `FloatSetup` (`decimal`,
//! `convert`, `float_setup`, `signoff_error`), the check and its report (`float_check` …
//! `report_indexed`, `check_output`), the report maps and finiteness checks
//! (`map_check_report`, `map_preload_report`, `ensure_finite*`, `*_strings`) and the preload
//! (`float_preload`, `preload_output`).

use crate::check::{unbalanced_error, CheckOutput};
use crate::preload::PreloadOutput;
use crate::{floats, CoreError, Objective};
use polybound_exact::Quadratic;
use polybound_float::signoff::{
    self as fs, FloatSetup, FloatSignoff, FloatSynthesisFailure, SignoffError, SynthesisObjective,
};
use polybound_float::{FloatError, FloatGrasp, Tolerances};
use polybound_model::report::{
    AttainedAt, Certificate, CheckReport, CheckWitness, ContactCheck, OptimalPreload, PreloadEntry,
    PreloadReport, PreloadRequirement, StiffnessReport,
};
use polybound_model::{coordinate_labels, Grasp, WrenchSet};

/// The `format` of the placeholder certificate of a float check (never written).
pub const NO_CERTIFICATE: &str = "none: the float engine writes no certificate";

/// How small the float witness's ε may get (10^−this), for the text report.
pub use polybound_float::signoff::MAX_EPSILON_EXPONENT as FLOAT_MAX_EPSILON_EXPONENT;

/// The float sign-off and its report.
///
/// From the streaming path (`polybound_float::signoff_fast`) `signoff.vertices` holds only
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

/// A double as the shortest decimal that reads back as the same double (Rust's round-trip
/// form), in scientific notation outside [1e-5, 1e16): a value in the input grammar, and
/// short enough for people. −0 prints as `0`.
pub fn decimal(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

pub(crate) fn convert(v: &Quadratic, field: impl Fn() -> String) -> Result<f64, CoreError> {
    let x = floats::to_f64(v);
    if x.is_finite() {
        Ok(x + 0.0)
    } else {
        Err(CoreError::at(
            field(),
            // a short decimal: the exact value may have hundreds of digits
            format!(
                "{} is outside the range of f64: the float engine cannot take it (use --engine exact)",
                polybound_exact::approx_decimal(v, 6)
            ),
        ))
    }
}

pub(crate) fn convert2(
    v: &[Quadratic; 2],
    field: impl Fn() -> String,
) -> Result<[f64; 2], CoreError> {
    Ok([convert(&v[0], &field)?, convert(&v[1], &field)?])
}

/// The field a wrench vertex comes from (as `check::unbalanced_error` names it).
pub(crate) fn wrench_field(g: &Grasp<Quadratic>, r: usize, w: &[Quadratic; 3]) -> String {
    match &g.wrench {
        WrenchSet::Single(_) => "wrench".into(),
        WrenchSet::Hull(list) => format!(
            "wrenches[{}]",
            list.iter().position(|x| x == w).unwrap_or(r)
        ),
        WrenchSet::Box { .. } => "wrench_box".into(),
    }
}

/// The f64 sign-off setup: μ per contact (required, as in the exact `setup`), the preload,
/// the wrench vertices, every value rounded to the nearest double.
pub fn float_setup(g: &Grasp<Quadratic>, command: &str) -> Result<FloatSetup, CoreError> {
    // one refusal, worded as for `bound` and the engine-agnostic entry points
    crate::stiffness::refuse_float(g, command)?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut friction = Vec::new();
    for (i, c) in g.contacts.iter().enumerate() {
        positions.push(convert2(&c.position, || format!("contacts[{i}].position"))?);
        normals.push(convert2(&c.normal, || format!("contacts[{i}].normal"))?);
        let mu = c.friction.as_ref().ok_or_else(|| {
            CoreError::at(
                format!("contacts[{i}].friction"),
                format!("`{command}` needs a friction coefficient for every contact: give `friction` for this contact or for the whole file"),
            )
        })?;
        friction.push(convert(mu, || format!("contacts[{i}].friction"))?);
    }
    let preload = match &g.preload {
        None => None,
        Some(p) => Some(
            p.iter()
                .enumerate()
                .map(|(i, c)| convert2(c, || format!("preload[{i}]")))
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    let wrench_vertices = g
        .wrench
        .vertices()
        .iter()
        .enumerate()
        .map(|(r, w)| {
            let field = || wrench_field(g, r, w);
            Ok([
                convert(&w[0], field)?,
                convert(&w[1], field)?,
                convert(&w[2], field)?,
            ])
        })
        .collect::<Result<Vec<_>, CoreError>>()?;
    Ok(FloatSetup {
        grasp: FloatGrasp { positions, normals },
        friction,
        preload,
        wrench_vertices,
    })
}

/// A float sign-off error as a core error naming its field.
fn signoff_error(g: &Grasp<Quadratic>, e: SignoffError) -> CoreError {
    match e {
        SignoffError::Unbalanced {
            wrench_vertex,
            rank,
        } => unbalanced_error(
            g,
            &polybound_signoff::Unbalanced {
                wrench_vertex,
                rank,
            },
        ),
        SignoffError::Invalid(FloatError::ZeroNormal(i)) => CoreError::at(
            format!("contacts[{i}].normal"),
            "the normal rounds to (0, 0) in f64: use --engine exact",
        ),
        other => CoreError::at(
            "",
            format!("the float engine cannot sign this file off: {other} (use --engine exact)"),
        ),
    }
}

fn tolerances() -> Tolerances {
    Tolerances::default()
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

/// The f64 sign-off by the streaming path (`polybound_float::signoff_fast`), which gives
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
    let opts = polybound_float::signoff_fast::FloatFastOptions {
        witness: full,
        positions: full,
    };
    let fast = polybound_float::signoff_fast::fast_sign_off_with(&s, &tol, opts)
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

/// Every value of a check report through `f`.
pub fn map_check_report<V, W>(r: &CheckReport<V>, f: &impl Fn(&V) -> W) -> CheckReport<W> {
    let all = |v: &[V]| v.iter().map(f).collect::<Vec<W>>();
    let at = |a: &AttainedAt<V>| AttainedAt {
        vertex: a.vertex,
        wrench_vertex: a.wrench_vertex,
        force_change: all(&a.force_change),
    };
    CheckReport {
        verdict: r.verdict.clone(),
        contacts: r
            .contacts
            .iter()
            .map(|c| ContactCheck {
                contact: c.contact,
                min_normal_change: f(&c.min_normal_change),
                max_tangential_change: f(&c.max_tangential_change),
                lemma_5_1_preload: c.lemma_5_1_preload.as_ref().map(f),
                verdict: c.verdict.clone(),
                friction: f(&c.friction),
                preload: all(&c.preload),
                min_normal_change_at: at(&c.min_normal_change_at),
                max_tangential_change_at: at(&c.max_tangential_change_at),
                lemma_5_1_s: c.lemma_5_1_s.as_ref().map(f),
                lemma_5_1_preload_as_proved: c.lemma_5_1_preload_as_proved.as_ref().map(f),
            })
            .collect(),
        min_preload_scale: r.min_preload_scale.as_ref().map(f),
        witness: r.witness.as_ref().map(|w| CheckWitness {
            wrench_vertex: w.wrench_vertex,
            wrench: all(&w.wrench),
            force_change: all(&w.force_change),
            vertex: w.vertex,
            contact: w.contact,
            inequality: w.inequality.clone(),
            meaning: w.meaning.clone(),
            value: f(&w.value),
            force: all(&w.force),
            friction: f(&w.friction),
            stiffness: StiffnessReport {
                found: w.stiffness.found,
                tope: w.stiffness.tope.clone(),
                sigma: w.stiffness.sigma.as_deref().map(all),
                epsilon: w.stiffness.epsilon.clone(),
                response: w.stiffness.response.as_deref().map(all),
                distance: w.stiffness.distance.as_ref().map(f),
                tolerance: f(&w.stiffness.tolerance),
                response_violates: w.stiffness.response_violates,
            },
        }),
        engine: r.engine.clone(),
        field: r.field.clone(),
        coordinates: r.coordinates.clone(),
        preload_given: r.preload_given,
        max_preload_scale: r.max_preload_scale.as_ref().map(f),
        wrench_vertices: r.wrench_vertices.iter().map(|w| all(w)).collect(),
        vertex_count: r.vertex_count,
        violations: r.violations,
    }
}

/// Every value of a preload report through `f`.
pub fn map_preload_report<V, W>(r: &PreloadReport<V>, f: &impl Fn(&V) -> W) -> PreloadReport<W> {
    let all = |v: &[V]| v.iter().map(f).collect::<Vec<W>>();
    let rows = |v: &[Vec<V>]| v.iter().map(|x| all(x)).collect::<Vec<Vec<W>>>();
    let o = &r.optimal;
    PreloadReport {
        engine: r.engine.clone(),
        field: r.field.clone(),
        coordinates: r.coordinates.clone(),
        objective: r.objective.clone(),
        given_preload: r.given_preload.as_deref().map(rows),
        min_preload_scale: r.min_preload_scale.as_ref().map(f),
        scaled_preload: r.scaled_preload.as_deref().map(rows),
        requirements: r
            .requirements
            .iter()
            .map(|q| PreloadRequirement {
                contact: q.contact,
                friction: f(&q.friction),
                normal: f(&q.normal),
                slip_positive: f(&q.slip_positive),
                slip_negative: f(&q.slip_negative),
            })
            .collect(),
        optimal: OptimalPreload {
            feasible: o.feasible,
            value: o.value.as_ref().map(f),
            preload: o.preload.as_ref().map(|p| {
                p.iter()
                    .map(|e| PreloadEntry {
                        contact: e.contact,
                        tangential: f(&e.tangential),
                        normal: f(&e.normal),
                        force: all(&e.force),
                    })
                    .collect()
            }),
            reason: o.reason.clone(),
            conflicting_contacts: o.conflicting_contacts.clone(),
            interior_margin: o.interior_margin.as_ref().map(f),
        },
    }
}

/// Whether every value `visit` hands to its callback is finite.
fn all_finite(visit: impl FnOnce(&dyn Fn(&f64))) -> bool {
    let ok = std::cell::Cell::new(true);
    visit(&|x: &f64| {
        if !x.is_finite() {
            ok.set(false);
        }
    });
    ok.get()
}

fn non_finite() -> CoreError {
    CoreError::at(
        "",
        "internal: the float engine produced a non-finite value; please report this file (use --engine exact)",
    )
}

/// The guard behind "never NaN": an error, not a report, if any value is NaN or infinite
/// (`serde_json` would print it as `null`). The float engine promises finite outputs; this
/// makes a broken promise an exit 2 instead of a silent `null`.
pub fn ensure_finite(r: &CheckReport<f64>) -> Result<(), CoreError> {
    if all_finite(|f| {
        map_check_report(r, &|x| f(x));
    }) {
        Ok(())
    } else {
        Err(non_finite())
    }
}

/// [`ensure_finite`] for a preload report.
pub fn ensure_finite_preload(r: &PreloadReport<f64>) -> Result<(), CoreError> {
    if all_finite(|f| {
        map_preload_report(r, &|x| f(x));
    }) {
        Ok(())
    } else {
        Err(non_finite())
    }
}

/// The report with every double as its [`decimal`] string.
pub fn check_report_strings(r: &CheckReport<f64>) -> CheckReport<String> {
    map_check_report(r, &|x| decimal(*x))
}

/// The report with every double as its [`decimal`] string.
pub fn preload_report_strings(r: &PreloadReport<f64>) -> PreloadReport<String> {
    map_preload_report(r, &|x| decimal(*x))
}

/// The placeholder certificate of a float check (see the module doc).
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

/// `check --engine float` through `check_report`: the report with [`decimal`] strings and a
/// placeholder certificate.
pub fn check_output(g: &Grasp<Quadratic>) -> Result<CheckOutput, CoreError> {
    let c = float_check(g)?;
    Ok(CheckOutput {
        report: check_report_strings(&c.report),
        certificate: no_certificate(c.setup.contacts()),
    })
}

/// The float preload report, and whether the optimal preload passes the float sign-off
/// (with its own tolerances).
#[derive(Clone, Debug)]
pub struct FloatPreload {
    pub report: PreloadReport<f64>,
    pub optimal_passes: Option<bool>,
}

fn objective(o: Objective) -> SynthesisObjective {
    match o {
        Objective::Max => SynthesisObjective::Max,
        Objective::Sum => SynthesisObjective::Sum,
    }
}

/// (α_t, α_n) as the world force α_t t + α_n n, t = (n_y, −n_x).
fn world_force(n: [f64; 2], p: [f64; 2]) -> Vec<f64> {
    vec![
        p[0] * n[1] + p[1] * n[0] + 0.0,
        -p[0] * n[0] + p[1] * n[1] + 0.0,
    ]
}

/// `preload --engine float` as `PreloadReport<f64>` (the exact `preload_report`, value for
/// value).
pub fn float_preload(g: &Grasp<Quadratic>, obj: Objective) -> Result<FloatPreload, CoreError> {
    let s = float_setup(g, "preload")?;
    let tol = tolerances();
    let err = |e| signoff_error(g, e);
    fs::validate(&s, &tol).map_err(err)?;
    let vs = fs::vertices(&s.grasp, &s.wrench_vertices, &tol).map_err(err)?;
    let k = s.contacts();
    let scale = match &s.preload {
        None => None,
        Some(p) => {
            let st = fs::SlackTolerances::new(tol.rel, &s.grasp, &s.friction, &vs, p);
            fs::preload_scale(&vs, &s.friction, p, &st)
                .map_err(err)?
                .map(|x| x.least)
        }
    };
    let scaled = match (&s.preload, scale) {
        (Some(p), Some(l)) => Some(
            p.iter()
                .map(|c| vec![l * c[0] + 0.0, l * c[1] + 0.0])
                .collect(),
        ),
        _ => None,
    };
    let result = fs::synthesize(&s.grasp, &vs, &s.friction, objective(obj), &tol).map_err(err)?;
    let req = match &result {
        Ok(x) => x.requirements.clone(),
        Err(f) => f.requirements.clone(),
    };
    let requirements = req
        .iter()
        .enumerate()
        .map(|(i, r)| PreloadRequirement {
            contact: i + 1,
            friction: s.friction[i],
            normal: r[0],
            slip_positive: r[1],
            slip_negative: r[2],
        })
        .collect();
    let (optimal, optimal_passes) = match result {
        Ok(x) => {
            let st = fs::SlackTolerances::new(tol.rel, &s.grasp, &s.friction, &vs, &x.preload);
            let passes = fs::evaluate(&vs, &s.friction, &x.preload, &st)
                .worst
                .is_none();
            if !passes {
                // The f64 simplex accepts points within its feasibility tolerance; on a
                // problem at the edge of feasibility (largest common slack ~0) that point
                // can fail the sign-off's stricter slack test. Say so instead of printing
                // a preload that does not pass.
                return Err(CoreError::at(
                    "",
                    "the f64 simplex found an optimal preload that fails the f64 sign-off: the preload problem is at the edge of feasibility for f64 (use --engine exact)",
                ));
            }
            let entries = x
                .preload
                .iter()
                .enumerate()
                .map(|(i, p)| PreloadEntry {
                    contact: i + 1,
                    tangential: p[0],
                    normal: p[1],
                    force: world_force(s.grasp.normals[i], *p),
                })
                .collect();
            (
                OptimalPreload {
                    feasible: true,
                    value: Some(x.value),
                    preload: Some(entries),
                    reason: None,
                    conflicting_contacts: None,
                    interior_margin: None,
                },
                Some(passes),
            )
        }
        Err(f) => (infeasible(&f), None),
    };
    let report = PreloadReport {
        engine: "float".into(),
        field: "f64".into(),
        coordinates: coordinate_labels(k),
        objective: obj.name().into(),
        given_preload: s
            .preload
            .as_ref()
            .map(|p| p.iter().map(|c| c.to_vec()).collect()),
        min_preload_scale: scale,
        scaled_preload: scaled,
        requirements,
        optimal,
    };
    ensure_finite_preload(&report)?;
    Ok(FloatPreload {
        report,
        optimal_passes,
    })
}

fn infeasible(f: &FloatSynthesisFailure) -> OptimalPreload<f64> {
    let reason =
        crate::preload::infeasible_reason(&f.conflicting_contacts, &decimal(f.interior_margin));
    OptimalPreload {
        feasible: false,
        value: None,
        preload: None,
        reason: Some(reason),
        conflicting_contacts: Some(f.conflicting_contacts.iter().map(|i| i + 1).collect()),
        interior_margin: Some(f.interior_margin),
    }
}

/// `preload --engine float` through `preload_report`: the report with [`decimal`] strings.
pub fn preload_output(g: &Grasp<Quadratic>, obj: Objective) -> Result<PreloadOutput, CoreError> {
    let p = float_preload(g, obj)?;
    Ok(PreloadOutput {
        report: preload_report_strings(&p.report),
        optimal_passes: p.optimal_passes,
    })
}

#[cfg(test)]
mod tests;
