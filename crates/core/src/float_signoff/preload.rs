//! `preload --engine float`: the float preload synthesis as `PreloadReport<f64>` (the exact
//! `preload_report`, value for value), and whether its optimal preload passes the float
//! sign-off.

use super::{decimal, ensure_finite_preload, float_setup, preload_report_strings};
use super::{signoff_error, tolerances};
use crate::preload::PreloadOutput;
use crate::{CoreError, Objective};
use polybound_exact::Quadratic;
use polybound_float::signoff::{self as fs, FloatSynthesisFailure, SynthesisObjective};
use polybound_model::report::{OptimalPreload, PreloadEntry, PreloadReport, PreloadRequirement};
use polybound_model::{coordinate_labels, Grasp};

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
