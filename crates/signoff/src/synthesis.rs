//! Preload synthesis: an equilibrium preload f0 ∈ ker Ḡ with f0 + y in every closed friction
//! cone for every vertex y of P̄(W), minimising max_i f0_{n_i} or Σ_i f0_{n_i}, by the exact
//! simplex.
//!
//! Each cone inequality's slack is linear, slack(f0 + y) = slack(f0) + slack(y), so "for
//! every vertex" aggregates to one row per contact and inequality:
//! slack_q(f0_i) ≥ max_y −slack_q(y_i). The preload alone must lie in the cones too (it is
//! the load before any wrench acts): the right-hand side is max(0, ·). That is 3k rows, 3
//! equilibrium rows and 2k (+1) free variables, whatever the number of vertices.
//!
//! When the LP is infeasible no equilibrium preload lies strictly inside every cone (else a
//! large multiple of it would do), so the hypothesis of Lemma 5.1 fails; a deletion filter
//! then names a minimal set of contacts whose cone constraints conflict.

use crate::cones::Inequality;
use crate::vertices::Vertex;
use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;
use polybound_simplex::{Outcome, Problem, Relation, Sense};

/// What the synthesis minimises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Objective {
    /// max_i f0_{n_i}: the strongest clamp or locator load.
    #[default]
    Max,
    /// Σ_i f0_{n_i}: the total normal preload.
    Sum,
}

impl Objective {
    pub fn name(self) -> &'static str {
        match self {
            Objective::Max => "max",
            Objective::Sum => "sum",
        }
    }
}

/// An optimal preload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Synthesis<F> {
    /// (α_t, α_n) per contact; Ḡ f0 = 0.
    pub preload: Vec<[F; 2]>,
    /// The optimal value of the objective.
    pub value: F,
    /// Per contact, the right-hand sides [f_n, μf_n − f_t, μf_n + f_t] ≥ … the preload must meet.
    pub requirements: Vec<[F; 3]>,
}

/// Why no preload exists.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SynthesisFailure<F> {
    /// The largest s ≤ 1 such that some equilibrium preload has every cone slack ≥ s
    /// (always ≤ 0 here: no equilibrium preload is strictly inside every cone).
    pub interior_margin: F,
    /// A minimal set of contacts (0-based) whose cone constraints cannot all hold.
    pub conflicting_contacts: Vec<usize>,
    pub requirements: Vec<[F; 3]>,
}

/// Per contact and inequality (in [`Inequality::ALL`] order): max(0, max_y −slack(y)).
pub fn requirements<F: OrderedField>(vertices: &[Vertex<F>], friction: &[F]) -> Vec<[F; 3]> {
    friction
        .iter()
        .enumerate()
        .map(|(i, mu)| {
            Inequality::ALL.map(|q| {
                vertices.iter().fold(F::zero(), |acc, v| {
                    let need = -q.slack(mu, &v.y[2 * i], &v.y[2 * i + 1]);
                    if need > acc {
                        need
                    } else {
                        acc
                    }
                })
            })
        })
        .collect()
}

/// The coefficients of slack_q(f0_i) over the variables f0 (t_i at 2i, n_i at 2i+1).
fn slack_row<F: OrderedField>(q: Inequality, i: usize, mu: &F) -> Vec<(usize, F)> {
    match q {
        Inequality::Normal => vec![(2 * i + 1, F::one())],
        Inequality::SlipPositive => vec![(2 * i + 1, mu.clone()), (2 * i, -F::one())],
        Inequality::SlipNegative => vec![(2 * i + 1, mu.clone()), (2 * i, F::one())],
    }
}

fn equilibrium<F: OrderedField>(lp: &mut Problem<F>, g: &GraspMatrix<F>) {
    for r in 0..3 {
        let row = g
            .columns
            .iter()
            .enumerate()
            .filter(|(_, c)| !c[r].is_zero())
            .map(|(j, c)| (j, c[r].clone()))
            .collect();
        lp.add_constraint(row, Relation::Eq, F::zero());
    }
}

/// The LP over f0 (and t) with the cone rows of the contacts in `active`; without an
/// objective, a feasibility problem.
fn preload_lp<F: OrderedField>(
    g: &GraspMatrix<F>,
    friction: &[F],
    req: &[[F; 3]],
    active: &[usize],
    objective: Option<Objective>,
) -> Problem<F> {
    let n = g.dim();
    let mut lp = Problem::new(n + 1);
    for v in 0..=n {
        lp.set_free(v);
    }
    equilibrium(&mut lp, g);
    for &i in active {
        for (q, rhs) in Inequality::ALL.iter().zip(&req[i]) {
            lp.add_constraint(slack_row(*q, i, &friction[i]), Relation::Ge, rhs.clone());
        }
    }
    match objective {
        None => {}
        Some(Objective::Max) => {
            for i in 0..friction.len() {
                lp.add_constraint(
                    vec![(n, F::one()), (2 * i + 1, -F::one())],
                    Relation::Ge,
                    F::zero(),
                );
            }
            lp.set_objective(Sense::Minimize, vec![(n, F::one())]);
        }
        Some(Objective::Sum) => {
            lp.add_constraint(vec![(n, F::one())], Relation::Eq, F::zero());
            let c = (0..friction.len()).map(|i| (2 * i + 1, F::one())).collect();
            lp.set_objective(Sense::Minimize, c);
        }
    }
    lp
}

/// The largest s ≤ 1 with some f0 ∈ ker Ḡ whose every cone slack is ≥ s.
fn interior_margin<F: OrderedField>(g: &GraspMatrix<F>, friction: &[F]) -> F {
    let n = g.dim();
    let mut lp = Problem::new(n + 1);
    for v in 0..=n {
        lp.set_free(v);
    }
    equilibrium(&mut lp, g);
    for (i, mu) in friction.iter().enumerate() {
        for q in Inequality::ALL {
            let mut row = slack_row(q, i, mu);
            row.push((n, -F::one()));
            lp.add_constraint(row, Relation::Ge, F::zero());
        }
    }
    lp.add_constraint(vec![(n, F::one())], Relation::Le, F::one());
    lp.set_objective(Sense::Maximize, vec![(n, F::one())]);
    match lp.solve() {
        Outcome::Optimal(s) => s.value,
        // f0 = 0, s = 0 is always feasible and s ≤ 1 bounds it; unreachable in exact arithmetic.
        _ => F::zero(),
    }
}

/// An optimal equilibrium preload for the vertex set, or why there is none.
pub fn synthesize<F: OrderedField>(
    g: &GraspMatrix<F>,
    vertices: &[Vertex<F>],
    friction: &[F],
    objective: Objective,
) -> Result<Synthesis<F>, SynthesisFailure<F>> {
    synthesize_for(g, requirements(vertices, friction), friction, objective)
}

/// [`synthesize`] from the requirements alone (as [`requirements`] computes them; the
/// streaming sign-off gives them without a vertex list): all the LP needs of the vertices.
pub fn synthesize_for<F: OrderedField>(
    g: &GraspMatrix<F>,
    req: Vec<[F; 3]>,
    friction: &[F],
    objective: Objective,
) -> Result<Synthesis<F>, SynthesisFailure<F>> {
    let k = friction.len();
    let all: Vec<usize> = (0..k).collect();
    match preload_lp(g, friction, &req, &all, Some(objective)).solve() {
        Outcome::Optimal(s) => Ok(Synthesis {
            preload: (0..k)
                .map(|i| [s.x[2 * i].clone(), s.x[2 * i + 1].clone()])
                .collect(),
            value: s.value,
            requirements: req,
        }),
        _ => {
            // Deletion filter: drop each contact's rows if the rest stay infeasible.
            let mut keep = all;
            let mut i = 0;
            while i < keep.len() {
                let mut trial = keep.clone();
                trial.remove(i);
                let feasible = matches!(
                    preload_lp(g, friction, &req, &trial, None).solve(),
                    Outcome::Optimal(_)
                );
                if feasible {
                    i += 1;
                } else {
                    keep = trial;
                }
            }
            Err(SynthesisFailure {
                interior_margin: interior_margin(g, friction),
                conflicting_contacts: keep,
                requirements: req,
            })
        }
    }
}
