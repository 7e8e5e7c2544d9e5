//! `polybound preload`: preload synthesis — the least scale of the file's preload and an
//! optimal equilibrium preload (`polybound-signoff::synthesis`), as a report.

use crate::check::{setup, unbalanced_error};
use crate::strings;
use crate::{CoreError, Engine};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_model::report::{OptimalPreload, PreloadEntry, PreloadReport, PreloadRequirement};
use polybound_model::{coordinate_labels, Grasp};
use polybound_signoff::planar::{fast_sign_off_with, FastOptions};
use polybound_signoff::synthesis::requirements;
use polybound_signoff::{
    evaluate, min_preload_scale, synthesize_for, vertices, Objective, Setup, SynthesisFailure,
    Unbalanced, Vertex,
};

#[derive(Clone, Debug, Default)]
pub struct PreloadOptions {
    pub engine: Engine,
    pub objective: Objective,
    /// List every vertex (the reference route) instead of streaming what synthesis needs.
    pub generic: bool,
}

/// The preload report; `optimal_passes` re-checks the optimal preload with the sign-off's
/// own evaluation (it must pass: closed cones, exact).
#[derive(Clone, Debug)]
pub struct PreloadOutput {
    pub report: PreloadReport<String>,
    pub optimal_passes: Option<bool>,
}

pub fn preload_report(
    g: &Grasp<Quadratic>,
    opts: &PreloadOptions,
) -> Result<PreloadOutput, CoreError> {
    if opts.engine == Engine::Float {
        crate::stiffness::refuse_float(g, "preload")?;
    }
    if opts.engine == Engine::Float {
        return crate::float_signoff::preload_output(g, opts.objective);
    }
    match g.radicand {
        None => preload_in::<Rational>(g, opts.objective, opts.generic),
        Some(_) => preload_in::<Quadratic>(g, opts.objective, opts.generic),
    }
}

/// (α_t, α_n) as the world force α_t t + α_n n.
fn world_force<F: OrderedField>(normal: &[F; 2], p: &[F; 2]) -> [F; 2] {
    let t = [normal[1].clone(), -normal[0].clone()];
    [
        p[0].clone() * &t[0] + p[1].clone() * &normal[0],
        p[0].clone() * &t[1] + p[1].clone() * &normal[1],
    ]
}

fn preload_in<F: OrderedField>(
    g: &Grasp<Quadratic>,
    objective: Objective,
    generic: bool,
) -> Result<PreloadOutput, CoreError> {
    let s: Setup<F> = setup(g, "preload")?;
    let gf: Grasp<F> = g
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let k = s.contacts();
    // Without stiffness intervals the stream gives all synthesis needs of the vertices
    // (the requirements, the least scale) without a vertex list; with them, or where the
    // stream does not apply, the vertex list does.
    let streamed = match crate::stiffness::intervals(&gf) {
        None if !generic => streamed_needs(&s).map_err(|e| unbalanced_error(g, &e))?,
        _ => None,
    };
    let (scale, req, vs) = match streamed {
        Some((scale, req)) => (scale, req, None),
        None => {
            let vs = vertex_list(g, &gf, &s)?;
            let scale = s
                .preload
                .as_ref()
                .and_then(|p| min_preload_scale(&vs, &s.friction, p));
            (scale, requirements(&vs, &s.friction), Some(vs))
        }
    };
    let scaled = match (&s.preload, &scale) {
        (Some(p), Some(l)) => Some(
            p.iter()
                .map(|c| {
                    vec![
                        (l.clone() * &c[0]).exact_string(),
                        (l.clone() * &c[1]).exact_string(),
                    ]
                })
                .collect(),
        ),
        _ => None,
    };
    let result = synthesize_for(&s.grasp, req, &s.friction, objective);
    let req = match &result {
        Ok(x) => x.requirements.clone(),
        Err(f) => f.requirements.clone(),
    };
    let requirements = req
        .iter()
        .enumerate()
        .map(|(i, r)| PreloadRequirement {
            contact: i + 1,
            friction: s.friction[i].exact_string(),
            normal: r[0].exact_string(),
            slip_positive: r[1].exact_string(),
            slip_negative: r[2].exact_string(),
        })
        .collect();
    let (optimal, optimal_passes) = match result {
        Ok(x) => {
            let passes = passes(g, &gf, &s, vs.as_deref(), &x.preload)?;
            let entries = x
                .preload
                .iter()
                .enumerate()
                .map(|(i, p)| PreloadEntry {
                    contact: i + 1,
                    tangential: p[0].exact_string(),
                    normal: p[1].exact_string(),
                    force: strings(&world_force(&gf.contacts[i].normal, p)),
                })
                .collect();
            (
                OptimalPreload {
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
        Err(f) => (infeasible(&f), None),
    };
    Ok(PreloadOutput {
        report: PreloadReport {
            engine: "exact".into(),
            field: g.field_name(),
            coordinates: coordinate_labels(k),
            objective: objective.name().into(),
            given_preload: s
                .preload
                .as_ref()
                .map(|p| p.iter().map(|c| strings(c)).collect()),
            min_preload_scale: scale.map(|l| l.exact_string()),
            scaled_preload: scaled,
            requirements,
            optimal,
        },
        optimal_passes,
    })
}

/// The list of distinct vertices of P̄(W), or with stiffness intervals the LP optima of every
/// decision form over P̄_S(W) (polybound_signoff::stiffness), which give the same
/// requirements as the whole sharpened bound.
pub(crate) fn vertex_list<F: OrderedField>(
    g: &Grasp<Quadratic>,
    gf: &Grasp<F>,
    s: &Setup<F>,
) -> Result<Vec<Vertex<F>>, CoreError> {
    Ok(match crate::stiffness::intervals(gf) {
        None => vertices(&s.grasp, &s.wrench_vertices).map_err(|e| unbalanced_error(g, &e))?,
        Some(iv) => polybound_signoff::stiffness::attainers(s, &iv)
            .map_err(|e| crate::stiffness::error(g, &e))?
            .into_iter()
            .map(|a| a.vertex)
            .collect(),
    })
}

/// The least scale of the file's preload and the synthesis requirements by one streaming
/// pass; `None` where the stream does not apply.
#[allow(clippy::type_complexity)]
pub(crate) fn streamed_needs<F: OrderedField>(
    s: &Setup<F>,
) -> Result<Option<(Option<F>, Vec<[F; 3]>)>, Unbalanced> {
    let opts = FastOptions {
        witness: false,
        positions: false,
        requirements: true,
    };
    Ok(fast_sign_off_with(s, opts)?.map(|fs| {
        let scale = s
            .preload
            .as_ref()
            .and_then(|_| fs.signoff.preload_scale.map(|p| p.least));
        (scale, fs.requirements.expect("asked for"))
    }))
}

/// Does `f0` pass the sign-off (closed cones, every vertex)? On the vertex list when there
/// is one, else by the stream (the vertex list where the stream does not apply).
fn passes<F: OrderedField>(
    g: &Grasp<Quadratic>,
    gf: &Grasp<F>,
    s: &Setup<F>,
    vs: Option<&[Vertex<F>]>,
    f0: &[[F; 2]],
) -> Result<bool, CoreError> {
    if let Some(vs) = vs {
        return Ok(evaluate(vs, &s.friction, f0).worst.is_none());
    }
    let with = Setup {
        preload: Some(f0.to_vec()),
        ..s.clone()
    };
    let opts = FastOptions {
        witness: false,
        positions: false,
        requirements: false,
    };
    match fast_sign_off_with(&with, opts).map_err(|e| unbalanced_error(g, &e))? {
        Some(fs) => Ok(fs.signoff.passes()),
        None => {
            let vs = vertex_list(g, gf, s)?;
            Ok(evaluate(&vs, &s.friction, f0).worst.is_none())
        }
    }
}

/// Why no equilibrium preload exists, for both engines: `conflicting` 0-based contacts,
/// `margin` the largest common cone slack as the engine prints it.
pub(crate) fn infeasible_reason(conflicting: &[usize], margin: &str) -> String {
    let list = conflicting
        .iter()
        .map(|i| (i + 1).to_string())
        .collect::<Vec<_>>()
        .join(", ");
    format!(
        "no equilibrium preload keeps every contact in its friction cone for the whole wrench set: \
         no preload in the kernel of the grasp matrix lies strictly inside every cone \
         (largest common slack {margin}; Lemma 5.1 needs a force-closure preload), so the friction \
         is too small for this geometry; the cone constraints of contacts {{{list}}} already \
         conflict (a larger friction coefficient there, or a different contact layout, is needed)"
    )
}

fn infeasible<F: OrderedField>(f: &SynthesisFailure<F>) -> OptimalPreload<String> {
    let reason = infeasible_reason(&f.conflicting_contacts, &f.interior_margin.exact_string());
    OptimalPreload {
        feasible: false,
        value: None,
        preload: None,
        reason: Some(reason),
        conflicting_contacts: Some(f.conflicting_contacts.iter().map(|i| i + 1).collect()),
        interior_margin: Some(f.interior_margin.exact_string()),
    }
}
