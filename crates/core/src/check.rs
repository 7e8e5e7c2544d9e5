//! `polybound check`: fixture sign-off over the file's wrench set, as the report of
//! docs/format.md ("check report") and a certificate (docs/certificate.md). The math is in
//! `polybound-signoff`; here the field is chosen and the results are written out as exact
//! strings.

use crate::strings;
use crate::{grasp_matrix, CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_model::report::{
    AttainedAt, Certificate, CertificateContact, CertificateVertex, CertificateWitness,
    CheckReport, CheckWitness, ContactCheck, Statistics, StiffnessReport,
};
use polybound_model::{coordinate_labels, Grasp, WrenchSet};
use polybound_signoff::{sign_off, Setup, Signoff, Unbalanced};

#[derive(Clone, Debug, Default)]
pub struct CheckOptions {
    pub engine: Engine,
}

/// The check report and its certificate (whose `input` the caller fills with the file's
/// JSON; it is `null` here).
#[derive(Clone, Debug)]
pub struct CheckOutput {
    pub report: CheckReport<String>,
    pub certificate: Certificate,
}

/// Signs the file's grasp off over its wrench set.
pub fn check_report(g: &Grasp<Quadratic>, opts: &CheckOptions) -> Result<CheckOutput, CoreError> {
    if opts.engine == Engine::Float {
        crate::stiffness::refuse_float(g, "check")?;
    }
    if opts.engine == Engine::Float {
        return crate::float_signoff::check_output(g);
    }
    match g.radicand {
        None => check_in::<Rational>(g),
        Some(_) => check_in::<Quadratic>(g),
    }
}

/// The sign-off setup in field `F`: Ḡ, μ per contact (required), preload, wrench vertices.
pub fn setup<F: OrderedField>(g: &Grasp<Quadratic>, command: &str) -> Result<Setup<F>, CoreError> {
    let gf: Grasp<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let friction = gf
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            c.friction.clone().ok_or_else(|| {
                CoreError::at(
                    format!("contacts[{i}].friction"),
                    format!("`{command}` needs a friction coefficient for every contact: give `friction` for this contact or for the whole file"),
                )
            })
        })
        .collect::<Result<Vec<F>, CoreError>>()?;
    Ok(Setup {
        grasp: grasp_matrix(&gf),
        friction,
        preload: gf.preload.clone(),
        wrench_vertices: gf.wrench.vertices(),
    })
}

/// The field of the file that wrench vertex `index` (0-based, of `vertices()`) comes from.
pub fn unbalanced_error(g: &Grasp<Quadratic>, e: &Unbalanced) -> CoreError {
    let vs = g.wrench.vertices();
    let w = &vs[e.wrench_vertex];
    let shown = format!("({}, {}, {})", w[0], w[1], w[2]);
    let why = format!(
        "the contacts cannot balance the wrench {shown}: the grasp matrix has rank {} and the wrench is outside its range",
        e.rank
    );
    match &g.wrench {
        WrenchSet::Single(_) => CoreError::at("wrench", why),
        WrenchSet::Hull(list) => {
            let i = list.iter().position(|x| x == w).unwrap_or(e.wrench_vertex);
            CoreError::at(format!("wrenches[{i}]"), why)
        }
        WrenchSet::Box { .. } => CoreError::at(
            "wrench_box",
            format!("corner {} of the box: {why}", e.wrench_vertex + 1),
        ),
    }
}

fn check_in<F: OrderedField>(g: &Grasp<Quadratic>) -> Result<CheckOutput, CoreError> {
    let s: Setup<F> = setup(g, "check")?;
    let r = match crate::stiffness::intervals(&g.convert::<F>().expect("same field")) {
        None => sign_off(&s).map_err(|e| unbalanced_error(g, &e))?,
        // Over P̄_S(W) (Corollary 3.2): the listed "vertices" are the LP optima that decide
        // (polybound_signoff::stiffness), not basic solutions.
        Some(iv) => {
            polybound_signoff::stiffness::sign_off_sharpened(&s, &iv)
                .map_err(|e| crate::stiffness::error(g, &e))?
                .0
        }
    };
    Ok(CheckOutput {
        report: report(g, &s, &r),
        certificate: certificate(g, &s, &r),
    })
}

fn attained<F: OrderedField>(r: &Signoff<F>, idx: usize) -> AttainedAt<String> {
    let v = &r.vertices[idx];
    AttainedAt {
        vertex: idx + 1,
        wrench_vertex: v.wrench_vertex + 1,
        force_change: strings(&v.y),
    }
}

fn verdict(pass: bool) -> String {
    if pass { "pass" } else { "fail" }.to_string()
}

/// The report of a sign-off (docs/format.md, "check report").
pub fn report<F: OrderedField>(
    g: &Grasp<Quadratic>,
    s: &Setup<F>,
    r: &Signoff<F>,
) -> CheckReport<String> {
    let k = s.contacts();
    let f0 = s.preload_or_zero();
    let opt = |v: &Option<F>| v.as_ref().map(|x| x.exact_string());
    let contacts = (0..k)
        .map(|i| {
            let e = &r.extremes[i];
            let l = &r.lemma_5_1[i];
            ContactCheck {
                contact: i + 1,
                min_normal_change: e.min_normal.exact_string(),
                max_tangential_change: e.max_tangential.exact_string(),
                lemma_5_1_preload: opt(&l.printed),
                verdict: verdict(r.evaluation.per_contact[i].is_none()),
                friction: s.friction[i].exact_string(),
                preload: strings(&f0[i]),
                min_normal_change_at: attained(r, e.min_normal_at),
                max_tangential_change_at: attained(r, e.max_tangential_at),
                lemma_5_1_s: opt(&l.s),
                lemma_5_1_preload_as_proved: opt(&l.as_proved),
            }
        })
        .collect();
    let witness = r.evaluation.worst.as_ref().map(|v| {
        let vx = &r.vertices[v.vertex];
        let w = &s.wrench_vertices[vx.wrench_vertex];
        let sw = r
            .stiffness_witness
            .as_ref()
            .expect("a failing sign-off carries a stiffness witness");
        let response_violates = sw.response.as_ref().map(|y| {
            let i = v.contact;
            let ft = f0[i][0].clone() + &y[2 * i];
            let fnn = f0[i][1].clone() + &y[2 * i + 1];
            v.inequality.slack(&s.friction[i], &ft, &fnn).is_negative()
        });
        CheckWitness {
            wrench_vertex: vx.wrench_vertex + 1,
            wrench: strings(w),
            force_change: strings(&vx.y),
            vertex: v.vertex + 1,
            contact: v.contact + 1,
            inequality: v.inequality.text().to_string(),
            meaning: v.inequality.meaning().to_string(),
            value: v.slack.exact_string(),
            force: strings(&v.force),
            friction: s.friction[v.contact].exact_string(),
            stiffness: StiffnessReport {
                found: sw.found(),
                tope: sw.tope.as_ref().map(|t| t.to_string()),
                sigma: sw.stiffness.as_ref().map(|v| strings(v)),
                epsilon: sw.epsilon_exponent.map(|e| format!("1e-{e}")),
                response: sw.response.as_ref().map(|v| strings(v)),
                distance: opt(&sw.distance),
                tolerance: sw.tolerance.exact_string(),
                response_violates,
            },
        }
    });
    CheckReport {
        verdict: verdict(r.passes()),
        contacts,
        min_preload_scale: r.preload_scale.as_ref().map(|p| p.least.exact_string()),
        witness,
        engine: "exact".into(),
        field: g.field_name(),
        coordinates: coordinate_labels(k),
        preload_given: s.preload.is_some(),
        max_preload_scale: r
            .preload_scale
            .as_ref()
            .and_then(|p| p.greatest.as_ref().map(|x| x.exact_string())),
        wrench_vertices: s.wrench_vertices.iter().map(|w| strings(w)).collect(),
        vertex_count: r.vertices.len(),
        violations: r.evaluation.violations,
    }
}

/// The certificate of a sign-off (with `input` = null: the caller sets the file's JSON).
pub fn certificate<F: OrderedField>(
    g: &Grasp<Quadratic>,
    s: &Setup<F>,
    r: &Signoff<F>,
) -> Certificate {
    let k = s.contacts();
    let labels = coordinate_labels(k);
    Certificate {
        format: "polybound-certificate".into(),
        version: 1,
        input: serde_json::Value::Null,
        field: g.field_name(),
        coordinates: labels.clone(),
        rank: s.grasp.rank(),
        wrench_vertices: s.wrench_vertices.iter().map(|w| strings(w)).collect(),
        friction: strings(&s.friction),
        preload: s.preload_or_zero().iter().map(|p| strings(p)).collect(),
        vertices: r
            .vertices
            .iter()
            .map(|v| CertificateVertex {
                wrench_vertex: v.wrench_vertex + 1,
                basis: v.basis.iter().map(|&j| labels[j].clone()).collect(),
                force_change: strings(&v.y),
            })
            .collect(),
        contacts: r
            .extremes
            .iter()
            .enumerate()
            .map(|(i, e)| CertificateContact {
                contact: i + 1,
                min_normal_change: e.min_normal.exact_string(),
                min_normal_change_at: e.min_normal_at + 1,
                max_tangential_change: e.max_tangential.exact_string(),
                max_tangential_change_at: e.max_tangential_at + 1,
            })
            .collect(),
        verdict: verdict(r.passes()),
        witness: r.evaluation.worst.as_ref().map(|v| CertificateWitness {
            vertex: v.vertex + 1,
            contact: v.contact + 1,
            inequality: v.inequality.text().to_string(),
            value: v.slack.exact_string(),
        }),
        min_preload_scale: r.preload_scale.as_ref().map(|p| p.least.exact_string()),
    }
}

/// The sign-off report by the stream (the kernel's filtered basis enumeration, Q and Q(√d))
/// with its filter statistics, when it applies — every file without stiffness knowledge —
/// else `Ok(None)`. `full` also computes the stiffness witness and the vertex positions the
/// full report prints. Input errors (a contact without friction) and an unbalanced wrench
/// are errors here, with the generic route's messages, so that they come before any size
/// guard of a caller.
pub fn stream_report(
    g: &Grasp<polybound_exact::Quadratic>,
    full: bool,
) -> Result<Option<(CheckReport<String>, Statistics)>, CoreError> {
    if crate::stiffness::is_known(g) {
        return Ok(None);
    }
    match g.radicand {
        None => stream_report_in::<Rational>(g, full),
        Some(_) => stream_report_in::<polybound_exact::Quadratic>(g, full),
    }
}

fn stream_report_in<F: polybound_exact::OrderedField>(
    g: &Grasp<polybound_exact::Quadratic>,
    full: bool,
) -> Result<Option<(CheckReport<String>, Statistics)>, CoreError> {
    let s: Setup<F> = setup(g, "check")?;
    let opts = polybound_signoff::planar::FastOptions {
        witness: full,
        positions: full,
        requirements: false,
    };
    let Some(fs) = polybound_signoff::planar::fast_sign_off_with(&s, opts)
        .map_err(|e| unbalanced_error(g, &e))?
    else {
        return Ok(None);
    };
    let stats = statistics(&fs.stats);
    if !full {
        // Only the verdict and the scales are read (and the extremes' values).
        let mut r = report(g, &s, &with_witness_placeholder(fs.signoff));
        r.vertex_count = fs.vertex_count;
        r.witness = None;
        return Ok(Some((r, stats)));
    }
    let mut r = report(g, &s, &fs.signoff);
    let pos = |i: usize| fs.index[i] + 1;
    for (c, e) in r.contacts.iter_mut().zip(&fs.signoff.extremes) {
        c.min_normal_change_at.vertex = pos(e.min_normal_at);
        c.max_tangential_change_at.vertex = pos(e.max_tangential_at);
    }
    if let (Some(w), Some(v)) = (r.witness.as_mut(), fs.signoff.evaluation.worst.as_ref()) {
        w.vertex = pos(v.vertex);
    }
    r.vertex_count = fs.vertex_count;
    Ok(Some((r, stats)))
}

/// The report's view of the stream's counters (the schedule-independent ones).
pub fn statistics(s: &polybound_signoff::stream::StreamStats) -> Statistics {
    Statistics {
        bases: s.bases,
        filter_failures: s.exact_solves,
    }
}

/// The report builder expects a witness for a failure; the summary does not print it, so an
/// empty one (no stiffness found) stands in.
fn with_witness_placeholder<F: polybound_exact::OrderedField>(
    mut r: polybound_signoff::Signoff<F>,
) -> polybound_signoff::Signoff<F> {
    if r.evaluation.worst.is_some() && r.stiffness_witness.is_none() {
        r.stiffness_witness = Some(polybound_signoff::StiffnessWitness {
            tope: None,
            stiffness: None,
            epsilon_exponent: None,
            response: None,
            distance: None,
            tolerance: F::zero(),
        });
    }
    r
}
