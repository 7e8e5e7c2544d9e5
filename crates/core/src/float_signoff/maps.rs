//! The report maps: every value of a check or preload report through a function, the
//! finiteness guards built on them ("never NaN") and the reports with every double as its
//! shortest round-trip decimal.

use super::decimal;
use crate::CoreError;
use polybound_model::report::{
    AttainedAt, CheckReport, CheckWitness, ContactCheck, OptimalPreload, PreloadEntry,
    PreloadReport, PreloadRequirement, StiffnessReport,
};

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
