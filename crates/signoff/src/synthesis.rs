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
//!
//! The LP, its margin LP and the deletion filter are written once for both dimensions
//! (`PreloadLp`); the three-dimensional synthesis (`spatial::synthesis`) builds the same
//! LP with three variables per contact and a linear cone's rows.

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

/// The synthesis LP of either dimension. The variables are f0 (`per` per contact, the
/// normal component last), then the bound m of the max objective; all free. The rows, in
/// this order: `equilibrium` (each = 0), the cone rows of each active contact (each ≥ its
/// requirement), then the objective's (m ≥ f0_n per contact for `Max`, m = 0 for `Sum`).
pub(crate) struct PreloadLp<F> {
    /// Variables per contact.
    pub(crate) per: usize,
    /// Sparse rows whose value must be 0.
    pub(crate) equilibrium: Vec<Vec<(usize, F)>>,
    /// Per contact, its cone rows (sparse over f0), in the order of its requirements.
    pub(crate) cones: Vec<Vec<Vec<(usize, F)>>>,
}

impl<F: OrderedField> PreloadLp<F> {
    /// Row r of Ḡ f0 = 0 for each r < W, sparse: (column, coefficient) for the nonzero
    /// coefficients.
    pub(crate) fn equilibrium_rows<const W: usize>(g: &GraspMatrix<F, W>) -> Vec<Vec<(usize, F)>> {
        (0..W)
            .map(|r| {
                g.columns
                    .iter()
                    .enumerate()
                    .filter(|(_, c)| !c[r].is_zero())
                    .map(|(j, c)| (j, c[r].clone()))
                    .collect()
            })
            .collect()
    }

    /// The planar LP: Ḡ's three rows and each contact's three [`Inequality`] rows.
    fn planar(g: &GraspMatrix<F>, friction: &[F]) -> Self {
        let equilibrium = Self::equilibrium_rows(g);
        let cones = friction
            .iter()
            .enumerate()
            .map(|(i, mu)| Inequality::ALL.map(|q| slack_row(q, i, mu)).to_vec())
            .collect();
        PreloadLp {
            per: 2,
            equilibrium,
            cones,
        }
    }

    fn dim(&self) -> usize {
        self.per * self.cones.len()
    }

    /// The normal component of contact i's preload.
    fn normal(&self, i: usize) -> usize {
        self.per * i + self.per - 1
    }

    fn free_with_equilibrium(&self) -> Problem<F> {
        let n = self.dim();
        let mut lp = Problem::new(n + 1);
        for v in 0..=n {
            lp.set_free(v);
        }
        for row in &self.equilibrium {
            lp.add_constraint(row.clone(), Relation::Eq, F::zero());
        }
        lp
    }

    /// The LP with the cone rows of the contacts in `active`; without an objective, a
    /// feasibility problem.
    pub(crate) fn problem<R: AsRef<[F]>>(
        &self,
        req: &[R],
        active: &[usize],
        objective: Option<Objective>,
    ) -> Problem<F> {
        let n = self.dim();
        let k = self.cones.len();
        let mut lp = self.free_with_equilibrium();
        for &i in active {
            for (row, rhs) in self.cones[i].iter().zip(req[i].as_ref()) {
                lp.add_constraint(row.clone(), Relation::Ge, rhs.clone());
            }
        }
        match objective {
            None => {}
            Some(Objective::Max) => {
                for i in 0..k {
                    lp.add_constraint(
                        vec![(n, F::one()), (self.normal(i), -F::one())],
                        Relation::Ge,
                        F::zero(),
                    );
                }
                lp.set_objective(Sense::Minimize, vec![(n, F::one())]);
            }
            Some(Objective::Sum) => {
                lp.add_constraint(vec![(n, F::one())], Relation::Eq, F::zero());
                let c = (0..k).map(|i| (self.normal(i), F::one())).collect();
                lp.set_objective(Sense::Minimize, c);
            }
        }
        lp
    }

    /// The largest s ≤ 1 with some equilibrium f0 whose every cone slack is ≥ s.
    fn interior_margin(&self) -> F {
        let n = self.dim();
        let mut lp = self.free_with_equilibrium();
        for rows in &self.cones {
            for row in rows {
                let mut r = row.clone();
                r.push((n, -F::one()));
                lp.add_constraint(r, Relation::Ge, F::zero());
            }
        }
        lp.add_constraint(vec![(n, F::one())], Relation::Le, F::one());
        lp.set_objective(Sense::Maximize, vec![(n, F::one())]);
        match lp.solve() {
            Outcome::Optimal(s) => s.value,
            // f0 = 0, s = 0 is always feasible and s ≤ 1 bounds it; unreachable in exact
            // arithmetic.
            _ => F::zero(),
        }
    }

    /// An optimal f0 (`per` values per contact) with the objective's value; or, when none
    /// exists, the interior margin and a minimal set of contacts whose cone rows conflict
    /// (a deletion filter: each contact's rows are dropped if the rest stay infeasible).
    pub(crate) fn solve<R: AsRef<[F]>>(
        &self,
        req: &[R],
        objective: Objective,
    ) -> Result<(Vec<F>, F), (F, Vec<usize>)> {
        let all: Vec<usize> = (0..self.cones.len()).collect();
        match self.problem(req, &all, Some(objective)).solve() {
            Outcome::Optimal(mut s) => {
                s.x.truncate(self.dim());
                Ok((s.x, s.value))
            }
            _ => {
                let mut keep = all;
                let mut i = 0;
                while i < keep.len() {
                    let mut trial = keep.clone();
                    trial.remove(i);
                    let feasible =
                        matches!(self.problem(req, &trial, None).solve(), Outcome::Optimal(_));
                    if feasible {
                        i += 1;
                    } else {
                        keep = trial;
                    }
                }
                Err((self.interior_margin(), keep))
            }
        }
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
    match PreloadLp::planar(g, friction).solve(&req, objective) {
        Ok((x, value)) => Ok(Synthesis {
            preload: x.chunks(2).map(|c| [c[0].clone(), c[1].clone()]).collect(),
            value,
            requirements: req,
        }),
        Err((interior_margin, conflicting_contacts)) => Err(SynthesisFailure {
            interior_margin,
            conflicting_contacts,
            requirements: req,
        }),
    }
}
