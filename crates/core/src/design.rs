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
//! Three-dimensional layouts take the same two passes (`crate::design_spatial`: the
//! streamed 3-D requirements, a bound from opposite faces of the synthesis pyramids, and the
//! preload LP's value certified by `crate::lp`).

use crate::check::{setup, unbalanced_error};
use crate::design_spatial::{bound_of3, objective_of3, Layout3};
use crate::preload::{preload_report, streamed_needs, vertex_list, PreloadOptions};
use crate::{CoreError, Engine, Objective};
use polybound_exact::{parse_number, OrderedField, Quadratic, Rational};
use polybound_model::design::Design;
use polybound_model::spatial::{AnyGrasp, Grasp3};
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
        AnyGrasp::Spatial(g) => match g.radicand {
            None => spatial::<Rational>(g, layouts, opts),
            Some(_) => spatial::<Quadratic>(g, layouts, opts),
        },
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
        Bound::Fails(_) => Ok((None, None)),
        Bound::Req {
            lb,
            layout: (req, s),
        } => {
            let v = synthesize_for(&s.grasp, req, &s.friction, objective)
                .ok()
                .map(|x| x.value);
            Ok((Some(lb), v))
        }
    }
}

/// Pass 1's result for one layout: its lower bound and what pass 2 needs (`layout`), or why
/// its contacts cannot hold the object.
pub enum Bound<F, L> {
    Req { lb: F, layout: L },
    Fails(String),
}

/// A bounded planar layout: its requirements and setup.
type Planar<F> = (Vec<[F; 3]>, Setup<F>);

fn bound_of<F: OrderedField>(
    g: &Grasp<Quadratic>,
    layout: &[usize],
    objective: Objective,
) -> Result<Bound<F, Planar<F>>, CoreError> {
    let sub = g.select(layout);
    let s = setup::<F>(&sub, "design")?;
    let gf: Grasp<F> = sub
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let streamed = match crate::stiffness::intervals(&gf) {
        None => match streamed_needs(&s) {
            Ok(x) => x.map(|(_, req)| req),
            Err(e) => return Ok(Bound::Fails(unbalanced_error(&sub, &e).message)),
        },
        Some(_) => None,
    };
    let req = match streamed {
        Some(req) => req,
        None => match vertex_list(&sub, &gf, &s) {
            Ok(vs) => requirements(&vs, &s.friction),
            Err(e) => return Ok(Bound::Fails(e.message)),
        },
    };
    Ok(Bound::Req {
        lb: lower_bound(&req, &s.friction, objective),
        layout: (req, s),
    })
}

fn planar<F: OrderedField + Send + Sync>(
    g: &Grasp<Quadratic>,
    layouts: &[Vec<usize>],
    opts: &DesignOptions,
) -> Result<DesignOutcome, CoreError> {
    let bounded: Vec<Bound<F, Planar<F>>> = layouts
        .par_iter()
        .map(|l| bound_of::<F>(g, l, opts.objective))
        .collect::<Result<_, _>>()?;
    let eval = |(req, s): &Planar<F>| {
        synthesize_for(&s.grasp, req.clone(), &s.friction, opts.objective)
            .ok()
            .map(|x| x.value)
    };
    let reason = |l: &[usize]| -> Result<String, CoreError> {
        let r = preload_report(&g.select(l), &PreloadOptions::default())?;
        Ok(r.report.optimal.reason.unwrap_or_default())
    };
    two_pass(layouts, &bounded, opts, eval, reason)
}

fn spatial<F: OrderedField + Send + Sync>(
    g: &Grasp3<Quadratic>,
    layouts: &[Vec<usize>],
    opts: &DesignOptions,
) -> Result<DesignOutcome, CoreError> {
    let bounded: Vec<Bound<F, Layout3<F>>> = layouts
        .par_iter()
        .map(|l| bound_of3::<F>(g, l, opts.objective))
        .collect::<Result<_, _>>()?;
    let eval = |l: &Layout3<F>| objective_of3(l, opts.objective);
    let reason = |l: &[usize]| -> Result<String, CoreError> {
        let r =
            crate::spatial_preload::preload_report3(&g.select(l), Engine::Exact, opts.objective)?;
        Ok(r.report.optimal.reason.unwrap_or_default())
    };
    two_pass(layouts, &bounded, opts, eval, reason)
}

/// Pass 2 (module docs): exact objectives in increasing order of the lower bounds, in
/// batches on all cores, until the next bound exceeds the N-th best; then, if no layout
/// passes, the reasons of the N layouts of least bound (and of layouts that cannot balance
/// the wrench).
fn two_pass<F, L>(
    layouts: &[Vec<usize>],
    bounded: &[Bound<F, L>],
    opts: &DesignOptions,
    eval: impl Fn(&L) -> Option<F> + Sync,
    reason: impl Fn(&[usize]) -> Result<String, CoreError>,
) -> Result<DesignOutcome, CoreError>
where
    F: OrderedField + Send + Sync,
    L: Sync,
{
    let mut order: Vec<usize> = (0..layouts.len())
        .filter(|&i| matches!(bounded[i], Bound::Req { .. }))
        .collect();
    let lb = |i: usize| match &bounded[i] {
        Bound::Req { lb, .. } => lb,
        Bound::Fails(_) => unreachable!("filtered"),
    };
    order.sort_by(|&a, &b| lb(a).partial_cmp(lb(b)).expect("ordered").then(a.cmp(&b)));
    let n = opts.top.max(1);
    let chunk = 2 * rayon::current_num_threads();
    let mut best: Vec<(F, usize)> = Vec::new();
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
                let Bound::Req { layout, .. } = &bounded[i] else {
                    unreachable!("filtered")
                };
                (i, eval(layout))
            })
            .collect();
        evaluated += values.len();
        best.extend(values.into_iter().filter_map(|(i, v)| v.map(|v| (v, i))));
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
    let mut failures = Vec::new();
    if top.is_empty() {
        for &i in order.iter().take(n) {
            failures.push(Failed {
                layout: layouts[i].clone(),
                reason: reason(&layouts[i])?,
            });
        }
        for (i, b) in bounded.iter().enumerate() {
            if failures.len() >= n {
                break;
            }
            if let Bound::Fails(r) = b {
                failures.push(Failed {
                    layout: layouts[i].clone(),
                    reason: r.clone(),
                });
            }
        }
    }
    Ok(DesignOutcome {
        top,
        optimal: true,
        layouts_total: layouts.len() as u128,
        layouts_bounded: layouts.len(),
        layouts_evaluated: evaluated,
        failures,
    })
}
