//! `polybound preload` for a three-dimensional file: the least scale of the file's preload
//! and an optimal equilibrium preload (`polybound_signoff::spatial::synthesis`), as a report
//! mirroring the planar one (`"dimension": 3`, three components per contact).
//!
//! The optimal preload is an LP, so it is computed over linear cones: a circular cone is
//! replaced by its inscribed pyramid (`friction_pyramid` sides, 8 when the file gives
//! none; where the pyramid's faces are not linear over the field, a slightly smaller
//! pyramid of rational generators inside it). It then passes the circular cones too
//! (re-checked exactly with `cones::violation`), but it is conservative there. The least
//! scale of the file's preload is the sign-off's own λ (`signoff::preload_scale`, exact
//! over the cones `check` tests, a + b√d for circular ones), so it equals `check`'s; only
//! where that value cannot be written, the synthesis cones' λ (an upper bound; the report
//! says which).
//!
//! Cost: the requirements by the stream (`stream_requirements3`: one pass over the bases
//! per wrench vertex, no vertex list), one LP of Σ(N_i + 1) + 6 rows (and k + 1 more when it
//! is infeasible: the deletion filter), and the optimum re-checked by two more streams. The
//! set vertices are listed only where a stream does not apply, or for the least scale of a
//! file's preload (O(#vertices · Σ N_i)).

use crate::spatial_certificate::{cone_name, cones_and_frames, unbalanced_error3};
use crate::spatial_common::{grasp_matrix3, labels3};
use crate::strings;
use crate::{CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::GraspMatrix;
use polybound_model::spatial::Grasp3;
use polybound_signoff::spatial::cones::{violation, Cone, Prepared};
use polybound_signoff::spatial::evaluate::Setup3;
use polybound_signoff::spatial::evaluate::{preload_scale as check_scale, root_text};
use polybound_signoff::spatial::stream::{stream_requirements3, stream_sign_off3, synthesis_setup};
use polybound_signoff::spatial::synthesis::{
    linear_cone, preload_scale, requirements, synthesize_for, LinearCone, LinearKind, Objective,
    PreloadProblem, Synthesis, SynthesisFailure, DEFAULT_SIDES,
};
use polybound_signoff::spatial::vertices::{set_vertices, SetVertex};
use polybound_signoff::spatial::Frame;
use polybound_signoff::stream::{sign_off, StreamOptions};
use serde::Serialize;

/// Per contact, the linear cone the synthesis uses for the cone `check` tests
/// (`friction_pyramid` sides, [`DEFAULT_SIDES`] when the file gives none).
pub(crate) fn synthesis_cones<F: OrderedField>(
    g: &Grasp3<F>,
    cones: &[Cone<F>],
    frames: &[Frame<F>],
) -> Vec<LinearCone<F>> {
    let sides = g.friction_pyramid.unwrap_or(DEFAULT_SIDES);
    cones
        .iter()
        .zip(frames)
        .map(|(c, f)| linear_cone(c, f, sides, g.radicand))
        .collect()
}

/// `polybound preload --json` for a three-dimensional file.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct Preload3Report {
    /// 3.
    pub dimension: u32,
    pub engine: String,
    pub field: String,
    pub coordinates: Vec<String>,
    pub objective: String,
    /// Per contact, the cone `check` tests (`circular`, `pyramid N`, `frictionless`).
    pub cones: Vec<String>,
    /// Per contact, the linear cone the synthesis and the scale use.
    pub synthesis_cones: Vec<String>,
    /// Whether some circular cone was replaced by its inscribed pyramid: the results then
    /// pass the circular cones but are conservative there.
    pub conservative: bool,
    /// The file's preload (α_u, α_v, α_n) per contact, `null` when none is given.
    pub given_preload: Option<Vec<Vec<String>>>,
    /// The least λ ≥ 0 with which λ·(given preload) passes; `null` without a preload or
    /// where no scaling can. Exact; over the cones `check` tests (a value a + b√d for a
    /// circular cone, `check`'s own min_preload_scale) when `min_preload_scale_from` is
    /// `check`, over the synthesis cones (an upper bound) when it is `synthesis`.
    pub min_preload_scale: Option<String>,
    /// `check` or `synthesis` (see `min_preload_scale`); `null` without a preload.
    pub min_preload_scale_from: Option<String>,
    /// λ·(given preload), when λ exists and lies in the file's field.
    pub scaled_preload: Option<Vec<Vec<String>>>,
    pub requirements: Vec<Requirement3>,
    pub optimal: OptimalPreload3,
}

/// What an equilibrium preload must meet at one contact: f0_n ≥ `normal`, and
/// face_j(f0) ≥ `faces[j]` for the synthesis pyramid's faces (docs/spatial.md).
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct Requirement3 {
    pub contact: usize,
    /// μ, `null` for a frictionless contact.
    pub friction: Option<String>,
    pub cone: String,
    pub normal: String,
    pub faces: Vec<String>,
}

/// The optimal equilibrium preload, or why none exists.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct OptimalPreload3 {
    pub feasible: bool,
    pub value: Option<String>,
    pub preload: Option<Vec<PreloadEntry3>>,
    pub reason: Option<String>,
    pub conflicting_contacts: Option<Vec<usize>>,
    pub interior_margin: Option<String>,
}

/// One contact's preload in α components and as a world force α_u u + α_v v + α_n n.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct PreloadEntry3 {
    pub contact: usize,
    pub tangential: Vec<String>,
    pub normal: String,
    pub force: Vec<String>,
}

/// The report; `optimal_passes` re-checks the optimal preload with the sign-off's own cone
/// test (`cones::violation`) on the cones `check` uses — circular ones included. It must
/// pass.
#[derive(Clone, Debug)]
pub struct Preload3Output {
    pub report: Preload3Report,
    pub optimal_passes: Option<bool>,
}

pub fn preload_report3(
    g: &Grasp3<Quadratic>,
    engine: Engine,
    objective: Objective,
) -> Result<Preload3Output, CoreError> {
    if engine == Engine::Float {
        return Err(CoreError::at(
            "",
            "`preload --engine float` is not available for three-dimensional files: use the exact engine (the default)",
        ));
    }
    match g.radicand {
        None => preload_in::<Rational>(g, objective),
        Some(_) => preload_in::<Quadratic>(g, objective),
    }
}

fn preload_in<F: OrderedField>(
    g3: &Grasp3<Quadratic>,
    objective: Objective,
) -> Result<Preload3Output, CoreError> {
    let g: Grasp3<F> = g3
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let k = g.contacts.len();
    let (cones, frames) = cones_and_frames(&g, "preload")?;
    let linear = synthesis_cones(&g, &cones, &frames);
    let conservative = cones.iter().any(|c| matches!(c, Cone::Circular { .. }))
        || linear
            .iter()
            .any(|c| matches!(c.kind, LinearKind::InnerPyramid { .. }));
    let gm = grasp_matrix3(&g);
    let wrenches = g.wrench.vertices();
    let prepared: Vec<Prepared<F>> = cones
        .iter()
        .zip(&frames)
        .map(|(c, f)| Prepared::new(c, f))
        .collect();
    // The set vertices are listed only where the stream does not answer (or for the least
    // scale of a file's preload).
    let mut listed: Option<Vec<SetVertex<F>>> = None;
    let vertices = |slot: &mut Option<Vec<SetVertex<F>>>| -> Result<(), CoreError> {
        if slot.is_none() {
            *slot = Some(set_vertices(&gm, &wrenches).map_err(|e| unbalanced_error3(&g, &e))?);
        }
        Ok(())
    };
    let problem = PreloadProblem {
        grasp: &gm,
        cones: &linear,
    };
    // The least scale: the sign-off's own λ over the cones `check` tests (circular ones
    // included: a value a + b√d), so it equals `check`'s min_preload_scale; only where that
    // cannot be written (a pyramid whose faces are not linear over the field, or a root
    // outside the file's field) the synthesis cones' λ, an upper bound (conservative).
    let mut scale_source = None;
    let mut scale_text: Option<String> = None;
    let mut scale_value: Option<F> = None;
    if let Some(p) = &g.preload {
        vertices(&mut listed)?;
        let vs = listed.as_deref().expect("listed");
        let fallback = |scale_source: &mut Option<String>| {
            *scale_source = Some("synthesis".to_string());
            preload_scale(&problem, vs, p).map(|(least, _)| least)
        };
        match check_scale(&prepared, g.radicand, vs, p) {
            Ok(None) => scale_source = Some("check".into()),
            Ok(Some(sc)) => match root_text(&sc.least, g.radicand) {
                Some(t) => {
                    scale_source = Some("check".into());
                    scale_text = Some(t);
                    scale_value = sc.least.in_field(g.radicand);
                }
                None => {
                    scale_value = fallback(&mut scale_source);
                    scale_text = scale_value.as_ref().map(|l| l.exact_string());
                }
            },
            Err(_) => {
                scale_value = fallback(&mut scale_source);
                scale_text = scale_value.as_ref().map(|l| l.exact_string());
            }
        }
    }
    let scaled = match (&g.preload, &scale_value) {
        (Some(p), Some(l)) => Some(
            p.iter()
                .map(|c| c.iter().map(|x| (l.clone() * x).exact_string()).collect())
                .collect(),
        ),
        _ => None,
    };
    let rho: Vec<[F; 2]> = prepared.iter().map(|p| p.ratios_squared.clone()).collect();
    let req = match stream_requirements3(&gm, &wrenches, &linear, &rho) {
        Ok(Some((req, _))) => req,
        Ok(None) => {
            vertices(&mut listed)?;
            requirements(&problem, listed.as_deref().expect("listed"))
        }
        Err(e) => return Err(unbalanced_error3(&g, &e)),
    };
    let result = synthesize_for(&problem, req, objective);
    let req = match &result {
        Ok(x) => &x.requirements,
        Err(f) => &f.requirements,
    };
    let requirements = req
        .iter()
        .enumerate()
        .map(|(i, r)| Requirement3 {
            contact: i + 1,
            friction: cones[i].mu().map(|m| m.exact_string()),
            cone: linear[i].kind.name(),
            normal: r[0].exact_string(),
            faces: strings(&r[1..]),
        })
        .collect();
    let (optimal, optimal_passes) = match &result {
        Ok(x) => {
            let passes = match streamed_passes(&g, &gm, &cones, &frames, &linear, &rho, x) {
                Some(p) => p,
                None => {
                    vertices(&mut listed)?;
                    let vs = listed.as_deref().expect("listed");
                    listed_passes(&gm, &cones, &frames, &linear, vs, x)
                }
            };
            let entries = x
                .preload
                .iter()
                .enumerate()
                .map(|(i, p)| {
                    let f = &frames[i];
                    let force: [F; 3] = std::array::from_fn(|c| {
                        p[0].clone() * &f.u[c] + p[1].clone() * &f.v[c] + p[2].clone() * &f.n[c]
                    });
                    PreloadEntry3 {
                        contact: i + 1,
                        tangential: strings(&p[..2]),
                        normal: p[2].exact_string(),
                        force: strings(&force),
                    }
                })
                .collect();
            (
                OptimalPreload3 {
                    feasible: true,
                    value: Some(x.value.exact_string()),
                    preload: Some(entries),
                    reason: None,
                    conflicting_contacts: None,
                    interior_margin: None,
                },
                Some(passes),
            )
        }
        Err(f) => (infeasible(f), None),
    };
    Ok(Preload3Output {
        report: Preload3Report {
            dimension: 3,
            engine: "exact".into(),
            field: g.field_name(),
            coordinates: labels3(k),
            objective: objective.name().into(),
            cones: cones.iter().map(cone_name).collect(),
            synthesis_cones: linear.iter().map(|c| c.kind.name()).collect(),
            conservative,
            given_preload: g
                .preload
                .as_ref()
                .map(|p| p.iter().map(|c| strings(c)).collect()),
            min_preload_scale: scale_text,
            min_preload_scale_from: scale_source,
            scaled_preload: scaled,
            requirements,
            optimal,
        },
        optimal_passes,
    })
}

/// Whether the optimal preload passes at every set vertex, by the stream: the cones `check`
/// tests (circular ones included) and the synthesis cones, each with the preload; `None`
/// where a stream does not apply (then [`listed_passes`]).
fn streamed_passes<F: OrderedField>(
    g: &Grasp3<F>,
    gm: &GraspMatrix<F, 6>,
    cones: &[Cone<F>],
    frames: &[Frame<F>],
    linear: &[LinearCone<F>],
    rho: &[[F; 2]],
    x: &Synthesis<F>,
) -> Option<bool> {
    let setup = Setup3 {
        grasp: gm.clone(),
        cones: cones.to_vec(),
        frames: frames.to_vec(),
        preload: Some(x.preload.clone()),
        wrenches: g.wrench.vertices(),
        field_radicand: g.radicand,
    };
    let check = stream_sign_off3(&setup, false).ok()??;
    let synthesis = synthesis_setup(gm, &setup.wrenches, linear, rho, Some(x.preload.concat()));
    let opts = StreamOptions {
        positions: false,
        least_slacks: false,
    };
    let linear_ok = sign_off(&synthesis, opts).ok()?.violations == 0;
    Some(
        check.signoff.evaluation.violations == 0
            && linear_ok
            && gm.apply(&x.preload.concat()).iter().all(|w| w.is_zero()),
    )
}

/// [`streamed_passes`] on the listed set vertices.
fn listed_passes<F: OrderedField>(
    gm: &GraspMatrix<F, 6>,
    cones: &[Cone<F>],
    frames: &[Frame<F>],
    linear: &[LinearCone<F>],
    vs: &[SetVertex<F>],
    x: &Synthesis<F>,
) -> bool {
    vs.iter().all(|v| {
        (0..cones.len()).all(|i| {
            let a: [F; 3] = std::array::from_fn(|c| x.preload[i][c].clone() + &v.y[3 * i + c]);
            violation(&cones[i], &frames[i], &a).is_none()
                && linear[i].forms.iter().all(|q| {
                    !(q[0].clone() * &a[0] + q[1].clone() * &a[1] + q[2].clone() * &a[2])
                        .is_negative()
                })
        })
    }) && gm.apply(&x.preload.concat()).iter().all(|w| w.is_zero())
}

fn infeasible<F: OrderedField>(f: &SynthesisFailure<F>) -> OptimalPreload3 {
    let reason = crate::preload::infeasible_reason(
        &f.conflicting_contacts,
        &f.interior_margin.exact_string(),
    );
    OptimalPreload3 {
        feasible: false,
        value: None,
        preload: None,
        reason: Some(reason),
        conflicting_contacts: Some(f.conflicting_contacts.iter().map(|i| i + 1).collect()),
        interior_margin: Some(f.interior_margin.exact_string()),
    }
}
