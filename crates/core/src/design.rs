//! `polybound design`: the layout of candidate contacts whose optimal equilibrium preload
//! (`polybound preload`'s objective: max or sum of the normal preloads) is least, exactly
//! (docs/design.md).
//!
//! Planar search, exhaustive and certified, in two passes over the layouts, both on all
//! cores:
//! 1. per layout, the requirements on a preload (the streamed sign-off, as `preload` takes
//!    them) and from them a **proven lower bound** on the layout's objective
//!    (docs/design.md, "The bound"): each contact's normal preload is at least its normal
//!    requirement and at least (s⁺ + s⁻)/(2μ) (adding its two slip requirements), so
//!    max (sum) over contacts of the larger of the two bounds the max (sum) objective;
//! 2. the exact preload LP for layouts in increasing order of that bound, until the bound of
//!    the next layout exceeds the N-th best objective found: every layout left has a larger
//!    objective, so the N best are exact.
//!
//! Three-dimensional layouts take `preload`'s 3-D synthesis for every layout (no bound yet).

use crate::check::{setup, unbalanced_error};
use crate::preload::{preload_report, streamed_needs, vertex_list, PreloadOptions};
use crate::{CoreError, Engine, Objective};
use polybound_exact::{parse_number, OrderedField, Quadratic, Rational};
use polybound_model::design::Design;
use polybound_model::spatial::AnyGrasp;
use polybound_model::Grasp;
use polybound_signoff::synthesis::{requirements, synthesize_for};
use polybound_signoff::Setup;
use rayon::prelude::*;

/// How `design` searches.
#[derive(Clone, Debug)]
pub struct DesignOptions {
    pub objective: Objective,
    /// How many of the best layouts to rank (at least 1).
    pub top: usize,
    /// Search a sample and its neighbourhood instead of every layout.
    pub heuristic: bool,
}

/// One layout with its exact objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Ranked {
    /// Candidate indices, ascending.
    pub layout: Vec<usize>,
    pub value: Quadratic,
}

/// A layout no preload can make pass, and why (the reason `preload` gives).
#[derive(Clone, Debug, PartialEq)]
pub struct Failed {
    pub layout: Vec<usize>,
    pub reason: String,
}

/// What the search found.
#[derive(Clone, Debug)]
pub struct DesignOutcome {
    /// The best layouts, best first (ties by layout order); empty when none passes.
    pub top: Vec<Ranked>,
    /// Whether `top` is exact over every layout (an exhaustive search).
    pub optimal: bool,
    pub layouts_total: u128,
    /// Layouts whose requirements (and lower bound) were computed.
    pub layouts_bounded: usize,
    /// Layouts whose exact optimal preload was computed.
    pub layouts_evaluated: usize,
    /// When no layout passes: the layouts with the least lower bound, with their reasons.
    pub failures: Vec<Failed>,
}

/// Runs the search. Input errors (a candidate without friction) come first, named at the
/// candidate.
pub fn search(d: &Design, opts: &DesignOptions) -> Result<DesignOutcome, CoreError> {
    check_inputs(d)?;
    let layouts = if opts.heuristic {
        crate::design_heuristic::sample(d)
    } else {
        d.layouts()
    };
    let mut out = run(d, &layouts, opts)?;
    out.layouts_total = d.layouts_total();
    if opts.heuristic {
        // the neighbourhoods are ranked whole (no pruning)
        let eval = |ls: &[Vec<usize>]| {
            let all = DesignOptions {
                top: ls.len().max(1),
                ..opts.clone()
            };
            run(d, ls, &all)
        };
        out = crate::design_heuristic::improve(d, opts, out, eval)?;
    }
    out.optimal = !opts.heuristic;
    Ok(out)
}

/// The input errors a search would meet, without searching: every candidate with friction
/// needs μ (as `preload` says it, named at the candidate).
pub fn check_inputs(d: &Design) -> Result<(), CoreError> {
    match &d.grasp {
        AnyGrasp::Planar(g) => setup::<Quadratic>(g, "design")
            .map(|_| ())
            .map_err(candidate_error),
        AnyGrasp::Spatial(g) => {
            for (i, c) in g.contacts.iter().enumerate() {
                if !c.frictionless && g.mu(i).is_none() {
                    return Err(CoreError::at(
                        format!("candidates[{i}].friction"),
                        "`design` needs a friction coefficient for every contact with friction: give `friction` for this candidate or for the whole file, or mark it `frictionless`",
                    ));
                }
            }
            Ok(())
        }
    }
}

/// The top `opts.top` of `layouts`, in the file's field.
fn run(
    d: &Design,
    layouts: &[Vec<usize>],
    opts: &DesignOptions,
) -> Result<DesignOutcome, CoreError> {
    match &d.grasp {
        AnyGrasp::Planar(g) => match g.radicand {
            None => planar::<Rational>(g, layouts, opts),
            Some(_) => planar::<Quadratic>(g, layouts, opts),
        },
        AnyGrasp::Spatial(_) => spatial(d, layouts, opts),
    }
}

fn candidate_error(e: CoreError) -> CoreError {
    match e.field.strip_prefix("contacts") {
        Some(tail) => CoreError::at(format!("candidates{tail}"), e.message),
        None => e,
    }
}

fn to_quadratic<F: OrderedField>(v: &F) -> Quadratic {
    parse_number(&v.exact_string())
        .expect("an exact string reads back")
        .value
}

/// The proven lower bound on a layout's objective from its requirements (module docs).
pub fn lower_bound<F: OrderedField>(req: &[[F; 3]], friction: &[F], objective: Objective) -> F {
    let per_contact = req.iter().zip(friction).map(|(r, mu)| {
        let mut b = r[0].clone();
        if mu.sign() == std::cmp::Ordering::Greater {
            let slip = (r[1].clone() + &r[2]) / (mu.clone() + mu);
            if slip > b {
                b = slip;
            }
        }
        b
    });
    match objective {
        Objective::Max => per_contact.fold(F::zero(), |a, b| if b > a { b } else { a }),
        Objective::Sum => per_contact.fold(F::zero(), |a, b| a + &b),
    }
}

/// A planar layout's lower bound and exact objective (`None`: the contacts cannot balance
/// the wrench, or no preload passes), in the field of `Quadratic`; for tests of the bound.
pub fn layout_bound_and_objective(
    g: &Grasp<Quadratic>,
    layout: &[usize],
    objective: Objective,
) -> Result<(Option<Quadratic>, Option<Quadratic>), CoreError> {
    match bound_of::<Quadratic>(g, layout, objective)? {
        Bounded::Fails(_) => Ok((None, None)),
        Bounded::Req { lb, req, setup: s } => {
            let v = synthesize_for(&s.grasp, req, &s.friction, objective)
                .ok()
                .map(|x| x.value);
            Ok((Some(lb), v))
        }
    }
}

enum Bounded<F> {
    Req {
        lb: F,
        req: Vec<[F; 3]>,
        setup: Setup<F>,
    },
    Fails(String),
}

fn bound_of<F: OrderedField>(
    g: &Grasp<Quadratic>,
    layout: &[usize],
    objective: Objective,
) -> Result<Bounded<F>, CoreError> {
    let sub = g.select(layout);
    let s = setup::<F>(&sub, "design")?;
    let gf: Grasp<F> = sub
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let streamed = match crate::stiffness::intervals(&gf) {
        None => match streamed_needs(&s) {
            Ok(x) => x.map(|(_, req)| req),
            Err(e) => return Ok(Bounded::Fails(unbalanced_error(&sub, &e).message)),
        },
        Some(_) => None,
    };
    let req = match streamed {
        Some(req) => req,
        None => match vertex_list(&sub, &gf, &s) {
            Ok(vs) => requirements(&vs, &s.friction),
            Err(e) => return Ok(Bounded::Fails(e.message)),
        },
    };
    Ok(Bounded::Req {
        lb: lower_bound(&req, &s.friction, objective),
        req,
        setup: s,
    })
}

fn planar<F: OrderedField + Send + Sync>(
    g: &Grasp<Quadratic>,
    layouts: &[Vec<usize>],
    opts: &DesignOptions,
) -> Result<DesignOutcome, CoreError> {
    let bounded: Vec<Bounded<F>> = layouts
        .par_iter()
        .map(|l| bound_of::<F>(g, l, opts.objective))
        .collect::<Result<_, _>>()?;
    let mut order: Vec<usize> = (0..layouts.len())
        .filter(|&i| matches!(bounded[i], Bounded::Req { .. }))
        .collect();
    let lb = |i: usize| match &bounded[i] {
        Bounded::Req { lb, .. } => lb,
        Bounded::Fails(_) => unreachable!("filtered"),
    };
    order.sort_by(|&a, &b| lb(a).partial_cmp(lb(b)).expect("ordered").then(a.cmp(&b)));
    let n = opts.top.max(1);
    let chunk = 2 * rayon::current_num_threads();
    let mut best: Vec<(F, usize)> = Vec::new();
    let mut infeasible: Vec<usize> = Vec::new();
    let mut evaluated = 0;
    let mut pos = 0;
    while pos < order.len() {
        if best.len() >= n && *lb(order[pos]) > best[n - 1].0 {
            break; // every layout left has a larger objective than the N-th best
        }
        let batch = &order[pos..(pos + chunk).min(order.len())];
        let values: Vec<(usize, Option<F>)> = batch
            .par_iter()
            .map(|&i| {
                let Bounded::Req { req, setup: s, .. } = &bounded[i] else {
                    unreachable!("filtered")
                };
                let v = synthesize_for(&s.grasp, req.clone(), &s.friction, opts.objective)
                    .ok()
                    .map(|x| x.value);
                (i, v)
            })
            .collect();
        evaluated += values.len();
        for (i, v) in values {
            match v {
                Some(v) => best.push((v, i)),
                None => infeasible.push(i),
            }
        }
        best.sort_by(|a, b| a.0.partial_cmp(&b.0).expect("ordered").then(a.1.cmp(&b.1)));
        best.truncate(n);
        pos += batch.len();
    }
    let top: Vec<Ranked> = best
        .iter()
        .map(|(v, i)| Ranked {
            layout: layouts[*i].clone(),
            value: to_quadratic(v),
        })
        .collect();
    let failures = if top.is_empty() {
        planar_failures(g, layouts, &bounded, &order, n)?
    } else {
        Vec::new()
    };
    Ok(DesignOutcome {
        top,
        optimal: true,
        layouts_total: layouts.len() as u128,
        layouts_bounded: layouts.len(),
        layouts_evaluated: evaluated,
        failures,
    })
}

/// When no layout passes: the `n` layouts of least lower bound (then those the contacts
/// cannot balance the wrench with), each with the reason `preload` gives.
fn planar_failures<F: OrderedField>(
    g: &Grasp<Quadratic>,
    layouts: &[Vec<usize>],
    bounded: &[Bounded<F>],
    order: &[usize],
    n: usize,
) -> Result<Vec<Failed>, CoreError> {
    let mut out = Vec::new();
    for &i in order.iter().take(n) {
        let sub = g.select(&layouts[i]);
        let r = preload_report(&sub, &PreloadOptions::default())?;
        out.push(Failed {
            layout: layouts[i].clone(),
            reason: r.report.optimal.reason.unwrap_or_default(),
        });
    }
    for (i, b) in bounded.iter().enumerate() {
        if out.len() >= n {
            break;
        }
        if let Bounded::Fails(reason) = b {
            out.push(Failed {
                layout: layouts[i].clone(),
                reason: reason.clone(),
            });
        }
    }
    Ok(out)
}

fn spatial(
    d: &Design,
    layouts: &[Vec<usize>],
    opts: &DesignOptions,
) -> Result<DesignOutcome, CoreError> {
    let AnyGrasp::Spatial(g) = &d.grasp else {
        unreachable!("called for 3-D designs")
    };
    let results: Vec<Result<Quadratic, String>> = layouts
        .par_iter()
        .map(|l| {
            let sub = g.select(l);
            let objective = match opts.objective {
                Objective::Max => polybound_signoff::spatial::synthesis::Objective::Max,
                Objective::Sum => polybound_signoff::spatial::synthesis::Objective::Sum,
            };
            match crate::spatial_preload::preload_report3(&sub, Engine::Exact, objective) {
                Ok(o) => match (o.report.optimal.value, o.report.optimal.reason) {
                    (Some(v), _) => Ok(parse_number(&v).expect("exact text").value),
                    (None, r) => Err(r.unwrap_or_default()),
                },
                Err(e) => Err(e.message),
            }
        })
        .collect();
    let mut best: Vec<(Quadratic, usize)> = results
        .iter()
        .enumerate()
        .filter_map(|(i, r)| r.as_ref().ok().map(|v| (v.clone(), i)))
        .collect();
    best.sort_by(|a, b| a.0.partial_cmp(&b.0).expect("ordered").then(a.1.cmp(&b.1)));
    let n = opts.top.max(1);
    best.truncate(n);
    let failures = if best.is_empty() {
        results
            .iter()
            .enumerate()
            .take(n)
            .map(|(i, r)| Failed {
                layout: layouts[i].clone(),
                reason: r.clone().err().unwrap_or_default(),
            })
            .collect()
    } else {
        Vec::new()
    };
    Ok(DesignOutcome {
        top: best
            .into_iter()
            .map(|(value, i)| Ranked {
                layout: layouts[i].clone(),
                value,
            })
            .collect(),
        optimal: true,
        layouts_total: layouts.len() as u128,
        layouts_bounded: 0,
        layouts_evaluated: layouts.len(),
        failures,
    })
}
