//! Preload synthesis in f64: an optimal equilibrium preload f0 ∈ ker Ḡ with f0 + y in every
//! closed friction cone for every vertex y, by the f64 simplex, or the largest common slack
//! and a minimal conflicting set of contacts when there is none (the mirror of
//! `polybound_signoff::synthesis`).

use super::lp::{GeneralLp, GeneralOutcome, Rel};
use super::{FloatVertex, Inequality, SignoffError, SlackTolerances};
use crate::prepare::{self, Prepared};
use crate::{FloatError, FloatGrasp, Tolerances};

/// What the synthesis minimises (the exact `Objective`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SynthesisObjective {
    /// max_i f0_{n_i}.
    #[default]
    Max,
    /// Σ_i f0_{n_i}.
    Sum,
}

/// An optimal preload.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSynthesis {
    /// (α_t, α_n) per contact; Ḡ f0 = 0 up to rounding.
    pub preload: Vec<[f64; 2]>,
    pub value: f64,
    /// Per contact, the right-hand sides [f_n, μf_n − f_t, μf_n + f_t] ≥ ….
    pub requirements: Vec<[f64; 3]>,
}

/// Why no preload exists.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSynthesisFailure {
    /// The largest s ≤ 1 such that some equilibrium preload has every cone slack ≥ s.
    pub interior_margin: f64,
    /// A minimal set of contacts (0-based) whose cone constraints cannot all hold.
    pub conflicting_contacts: Vec<usize>,
    pub requirements: Vec<[f64; 3]>,
}

/// Per contact and inequality: max(0, max_y −slack(y)), zero when within the load
/// tolerance.
pub fn requirements(
    vertices: &[FloatVertex],
    friction: &[f64],
    tol: &SlackTolerances,
) -> Vec<[f64; 3]> {
    friction
        .iter()
        .enumerate()
        .map(|(i, &mu)| {
            Inequality::ALL.map(|q| {
                let need = vertices
                    .iter()
                    .map(|v| -q.slack(mu, v.y[2 * i], v.y[2 * i + 1]))
                    .fold(0.0, f64::max);
                if need <= tol.load_slack[i] {
                    0.0
                } else {
                    need
                }
            })
        })
        .collect()
}

fn slack_row(q: Inequality, i: usize, mu: f64) -> Vec<(usize, f64)> {
    match q {
        Inequality::Normal => vec![(2 * i + 1, 1.0)],
        Inequality::SlipPositive => vec![(2 * i + 1, mu), (2 * i, -1.0)],
        Inequality::SlipNegative => vec![(2 * i + 1, mu), (2 * i, 1.0)],
    }
}

/// Ḡ f0 = 0 as three rows, in the engine frame (TḠ f0 = 0 is the same equation).
fn equilibrium(lp: &mut GeneralLp, prep: &Prepared) {
    for r in 0..3 {
        let row = prep
            .raw
            .iter()
            .enumerate()
            .filter(|(_, c)| c[r] != 0.0)
            .map(|(j, c)| (j, c[r]))
            .collect();
        lp.add(row, Rel::Eq, 0.0);
    }
}

/// The preload LP over f̂0 = f0/scale (and t̂), cone rows for the contacts in `active`.
fn preload_lp(
    prep: &Prepared,
    friction: &[f64],
    req: &[[f64; 3]],
    scale: f64,
    active: &[usize],
    objective: Option<SynthesisObjective>,
) -> GeneralLp {
    let n = 2 * friction.len();
    let mut lp = GeneralLp::new(n + 1, true);
    equilibrium(&mut lp, prep);
    for &i in active {
        for (q, rhs) in Inequality::ALL.iter().zip(&req[i]) {
            lp.add(slack_row(*q, i, friction[i]), Rel::Ge, rhs / scale);
        }
    }
    match objective {
        None => {}
        Some(SynthesisObjective::Max) => {
            for i in 0..friction.len() {
                lp.add(vec![(n, 1.0), (2 * i + 1, -1.0)], Rel::Ge, 0.0);
            }
            lp.cost = vec![(n, 1.0)];
        }
        Some(SynthesisObjective::Sum) => {
            lp.add(vec![(n, 1.0)], Rel::Eq, 0.0);
            lp.cost = (0..friction.len()).map(|i| (2 * i + 1, 1.0)).collect();
        }
    }
    lp
}

/// The largest s ≤ 1 with some f0 ∈ ker Ḡ whose every cone slack is ≥ s (0 or 1 in exact
/// arithmetic: the LP is homogeneous but for s ≤ 1); snapped to 0 when |s| ≤ ε.
fn interior_margin(
    prep: &Prepared,
    friction: &[f64],
    tol: &Tolerances,
) -> Result<f64, SignoffError> {
    let n = 2 * friction.len();
    let mut lp = GeneralLp::new(n + 1, true);
    equilibrium(&mut lp, prep);
    for (i, &mu) in friction.iter().enumerate() {
        for q in Inequality::ALL {
            let mut row = slack_row(q, i, mu);
            row.push((n, -1.0));
            lp.add(row, Rel::Ge, 0.0);
        }
    }
    lp.add(vec![(n, 1.0)], Rel::Le, 1.0);
    lp.cost = vec![(n, -1.0)];
    Ok(match lp.solve(tol)? {
        GeneralOutcome::Optimal { x, .. } if x[n].abs() > tol.rel => x[n],
        _ => 0.0,
    })
}

/// An optimal equilibrium preload for the vertex set, or why there is none (the outer
/// `Err` only for invalid data or a simplex failure).
pub fn synthesize(
    g: &FloatGrasp,
    vertices: &[FloatVertex],
    friction: &[f64],
    objective: SynthesisObjective,
    tol: &Tolerances,
) -> Result<Result<FloatSynthesis, FloatSynthesisFailure>, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, None)?;
    let k = friction.len();
    if k != prep.k {
        return Err(FloatError::InvalidInput(format!(
            "{} friction coefficients for {} contacts",
            k, prep.k
        ))
        .into());
    }
    let zeros = vec![[0.0, 0.0]; k];
    let st = SlackTolerances::new(eps, g, friction, vertices, &zeros);
    let req = requirements(vertices, friction, &st);
    // Forces in units of the largest requirement: O(1) data for the simplex.
    let scale = req.iter().flatten().fold(0.0_f64, |m, v| m.max(*v));
    let scale = if scale > 0.0 { scale } else { 1.0 };
    let all: Vec<usize> = (0..k).collect();
    match preload_lp(&prep, friction, &req, scale, &all, Some(objective)).solve(tol)? {
        GeneralOutcome::Optimal { x, value } => {
            let preload: Vec<[f64; 2]> = (0..k)
                .map(|i| [x[2 * i] * scale + 0.0, x[2 * i + 1] * scale + 0.0])
                .collect();
            let value = value * scale + 0.0;
            if !(value.is_finite() && preload.iter().flatten().all(|v| v.is_finite())) {
                return Err(
                    FloatError::NonFinite("the optimal preload overflows f64".into()).into(),
                );
            }
            Ok(Ok(FloatSynthesis {
                preload,
                value,
                requirements: req,
            }))
        }
        GeneralOutcome::Infeasible => {
            let mut keep = all;
            let mut i = 0;
            while i < keep.len() {
                let mut trial = keep.clone();
                trial.remove(i);
                let feasible = matches!(
                    preload_lp(&prep, friction, &req, scale, &trial, None).solve(tol)?,
                    GeneralOutcome::Optimal { .. }
                );
                if feasible {
                    i += 1;
                } else {
                    keep = trial;
                }
            }
            Ok(Err(FloatSynthesisFailure {
                interior_margin: interior_margin(&prep, friction, tol)?,
                conflicting_contacts: keep,
                requirements: req,
            }))
        }
    }
}
