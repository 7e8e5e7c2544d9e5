//! Preload synthesis in three dimensions: an equilibrium preload f0 ∈ ker Ḡ with f0 + y in
//! every contact's cone for every set vertex y of P̄(W), minimising max_i f0_{n_i} or
//! Σ_i f0_{n_i}, by the exact simplex: the planar synthesis's LP (`crate::synthesis`,
//! `PreloadLp`) with 3 coordinates per contact and 6 equilibrium rows.
//!
//! The LP needs linear cones ([`linear_cone`]): a circular cone is replaced by its
//! inscribed pyramid ([`Cone::Pyramid`], N sides from `friction_pyramid`,
//! [`DEFAULT_SIDES`] otherwise). The pyramid lies inside the circular cone, so a preload
//! that keeps every force in the pyramids keeps it in the circular cones too: the result is
//! feasible for the circular cones and conservative (its value is ≥ the circular optimum,
//! which is not an LP). A pyramid's faces are linear over the field only when |u|/|n| and
//! |v|/|n| lie in it; otherwise the cone over N rational generators inside the pyramid
//! (each tested inside exactly) is used: conservative again.
//!
//! Each face's slack is linear in the force, slack(f0 + y) = slack(f0) + slack(y), so "for
//! every vertex" aggregates to one row per contact and face: slack_q(f0_i) ≥
//! max(0, max_y −slack_q(y_i)) (the preload alone must lie in the cones too: it is the load
//! before any wrench acts). A frictionless contact has only its normal row, and its
//! tangential preload is fixed at 0. Rows: Σ_i (N_i + 1) cone rows, 6 equilibrium rows;
//! 3k (+1) free variables, whatever the number of vertices. Building the requirements is
//! O(#vertices · Σ_i N_i).
//!
//! When the LP is infeasible a deletion filter names a minimal set of contacts whose cone
//! constraints conflict (k + 1 feasibility LPs), and a margin LP says how far the best
//! equilibrium preload is from the cones' interiors.

use crate::spatial::cones::{pyramid_directions, violation, Cone, Frame, Prepared};
use crate::spatial::vertices::SetVertex;
use crate::synthesis::PreloadLp;
use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;
use polybound_simplex::Problem;

/// Sides of the inscribed pyramid that replaces a circular cone when the file gives no
/// `friction_pyramid`.
pub const DEFAULT_SIDES: u32 = 8;

pub use crate::synthesis::Objective;

/// A linear cone the LP can use: every `form` · α ≥ 0 (α = (α_u, α_v, α_n)); the first
/// form is the normal row (0, 0, 1).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LinearCone<F> {
    pub forms: Vec<[F; 3]>,
    pub kind: LinearKind,
}

/// Which linear cone a contact's synthesis uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LinearKind {
    /// α_n ≥ 0, tangential α fixed at 0.
    Frictionless,
    /// Exactly the N-sided pyramid of `cones` (its faces h_k, in α with |u|/|n| and
    /// |v|/|n| in the field).
    Pyramid { sides: u32 },
    /// The frame's ratios |u|/|n|, |v|/|n| are not in the field, so the pyramid's faces are
    /// not linear over it: the cone over N rational generators inside that pyramid, each
    /// tested inside exactly (`cones::violation`) — a slightly smaller pyramid.
    InnerPyramid { sides: u32 },
    /// μ = 0: α_u = α_v = 0 (forms ±α_u, ±α_v).
    Ray,
}

impl LinearKind {
    /// The name reports print: `frictionless`, `pyramid N`, `inner pyramid N`, `ray`.
    pub fn name(self) -> String {
        match self {
            LinearKind::Frictionless => "frictionless".into(),
            LinearKind::Pyramid { sides } => format!("pyramid {sides}"),
            LinearKind::InnerPyramid { sides } => format!("inner pyramid {sides}"),
            LinearKind::Ray => "ray (mu = 0)".into(),
        }
    }
}

fn cross3<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

/// A rational q with q ≈ √x (x > 0) to about 10⁻¹², by the integer square root of
/// ⌊x·10²⁴⌋: exact arithmetic only.
fn approx_sqrt<F: OrderedField>(x: &F) -> F {
    let scale = num_bigint::BigInt::from(10u64).pow(24);
    let root = x.floor_scaled(&scale).sqrt();
    F::from_rational(&polybound_exact::Rational::new(
        root,
        num_bigint::BigInt::from(10u64).pow(12),
    ))
}

/// The linear cone the LP uses for a contact whose `check` cone is `cone`: frictionless
/// stays; a circular cone becomes the inscribed pyramid of `sides` faces (inside the
/// circle, so conservative); a pyramid stays. When the pyramid's faces are not linear over
/// the field (`field_radicand` as in `surd::exact_sqrt_in`), the cone over rational
/// generators inside it ([`LinearKind::InnerPyramid`]). O(N) plus O(N) exact cone tests.
pub fn linear_cone<F: OrderedField>(
    cone: &Cone<F>,
    frame: &Frame<F>,
    sides: u32,
    field_radicand: Option<u64>,
) -> LinearCone<F> {
    let normal = [F::zero(), F::zero(), F::one()];
    let (mu, sides) = match cone {
        Cone::Frictionless => {
            return LinearCone {
                forms: vec![normal],
                kind: LinearKind::Frictionless,
            }
        }
        Cone::Circular { mu } => (mu.clone(), sides),
        Cone::Pyramid { mu, sides } => (mu.clone(), *sides),
    };
    if mu.is_zero() {
        let (o, z) = (F::one(), F::zero());
        return LinearCone {
            forms: vec![
                normal,
                [o.clone(), z.clone(), z.clone()],
                [-o.clone(), z.clone(), z.clone()],
                [z.clone(), o.clone(), z.clone()],
                [z.clone(), -o, z],
            ],
            kind: LinearKind::Ray,
        };
    }
    let pyramid = Cone::Pyramid {
        mu: mu.clone(),
        sides,
    };
    let prepared = Prepared::new(&pyramid, frame);
    if let Some(rho) = prepared.face_ratios(field_radicand) {
        // Face k's slack h_k0 α_u ρ_u + h_k1 α_v ρ_v + h_k2 α_n (cones' module doc).
        let mut forms = vec![normal];
        forms.extend(
            prepared
                .faces
                .iter()
                .map(|h| [h[0].clone() * &rho[0], h[1].clone() * &rho[1], h[2].clone()]),
        );
        return LinearCone {
            forms,
            kind: LinearKind::Pyramid { sides },
        };
    }
    // Generator k of the pyramid is μ(c_k/ρ_u, s_k/ρ_v, 1) in α; take (1 − ε) times rational
    // approximations of 1/ρ (ε = 10⁻³, then doubled until every generator tests inside the
    // pyramid exactly). The cone over them is the image of the pyramid's generators under a
    // positive diagonal map, so consecutive generators span its faces, inward.
    let inv: [F; 2] =
        std::array::from_fn(|a| approx_sqrt(&(F::one() / &prepared.ratios_squared[a])));
    let dirs = pyramid_directions(sides);
    let mut eps = F::from_rational(&polybound_exact::Rational::new(1.into(), 1000.into()));
    let half = F::one() / &F::from_i64(2);
    while eps <= half {
        let shrink = F::one() - &eps;
        let gens: Vec<[F; 3]> = dirs
            .iter()
            .map(|[c, s]| {
                [
                    mu.clone() * &F::from_rational(c) * &inv[0] * &shrink,
                    mu.clone() * &F::from_rational(s) * &inv[1] * &shrink,
                    F::one(),
                ]
            })
            .collect();
        if gens.iter().all(|g| violation(&pyramid, frame, g).is_none()) {
            let n = gens.len();
            let mut forms = vec![normal.clone()];
            forms.extend((0..n).map(|k| cross3(&gens[k], &gens[(k + 1) % n])));
            return LinearCone {
                forms,
                kind: LinearKind::InnerPyramid { sides },
            };
        }
        eps = eps.clone() + &eps;
    }
    // Unreachable for μ > 0 (the pyramid contains a neighbourhood of its axis); the ray is
    // inside every cone, so the answer stays sound.
    linear_cone(
        &Cone::Circular { mu: F::zero() },
        frame,
        sides,
        field_radicand,
    )
}

fn dot3<F: OrderedField>(a: &[F; 3], x: &[F]) -> F {
    a[0].clone() * &x[0] + a[1].clone() * &x[1] + a[2].clone() * &x[2]
}

/// An optimal preload.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Synthesis<F> {
    /// (α_u, α_v, α_n) per contact; Ḡ f0 = 0.
    pub preload: Vec<[F; 3]>,
    /// The optimal value of the objective.
    pub value: F,
    /// Per contact, per form of its [`LinearCone`]: form · f0_i ≥ this.
    pub requirements: Vec<Vec<F>>,
}

/// Why no preload exists.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SynthesisFailure<F> {
    /// The largest s ≤ 1 such that some equilibrium preload has every cone slack ≥ s
    /// (≤ 0 here: no equilibrium preload is strictly inside every cone).
    pub interior_margin: F,
    /// A minimal set of contacts (0-based) whose cone constraints cannot all hold.
    pub conflicting_contacts: Vec<usize>,
    pub requirements: Vec<Vec<F>>,
}

/// The problem: Ḡ, and per contact its linear cone ([`linear_cone`]).
pub struct PreloadProblem<'a, F> {
    pub grasp: &'a GraspMatrix<F, 6>,
    pub cones: &'a [LinearCone<F>],
}

impl<F: OrderedField> PreloadProblem<'_, F> {
    fn forms(&self) -> Vec<Vec<[F; 3]>> {
        self.cones.iter().map(|c| c.forms.clone()).collect()
    }
}

/// Per contact and slack form: max(0, max_y −(form · y_i)).
pub fn requirements<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    vertices: &[SetVertex<F>],
) -> Vec<Vec<F>> {
    p.forms()
        .iter()
        .enumerate()
        .map(|(i, forms)| {
            forms
                .iter()
                .map(|form| {
                    vertices.iter().fold(F::zero(), |acc, v| {
                        let need = -dot3(form, &v.y[3 * i..3 * i + 3]);
                        if need > acc {
                            need
                        } else {
                            acc
                        }
                    })
                })
                .collect()
        })
        .collect()
}

fn row<F: OrderedField>(form: &[F; 3], i: usize) -> Vec<(usize, F)> {
    (0..3)
        .filter(|&a| !form[a].is_zero())
        .map(|a| (3 * i + a, form[a].clone()))
        .collect()
}

/// The LP ([`PreloadLp`]): the rows of Ḡ f0 = 0 that are not all zero and, for frictionless
/// contacts, f0_u = f0_v = 0; per contact, one row per form of its linear cone.
fn lp<F: OrderedField>(p: &PreloadProblem<'_, F>) -> PreloadLp<F> {
    let g = p.grasp;
    let mut equilibrium: Vec<Vec<(usize, F)>> = PreloadLp::equilibrium_rows(g)
        .into_iter()
        .filter(|coeffs| !coeffs.is_empty())
        .collect();
    for (j, on) in g.active.iter().enumerate() {
        if !on {
            equilibrium.push(vec![(j, F::one())]);
        }
    }
    let cones = p
        .cones
        .iter()
        .enumerate()
        .map(|(i, c)| c.forms.iter().map(|form| row(form, i)).collect())
        .collect();
    PreloadLp {
        per: 3,
        equilibrium,
        cones,
    }
}

/// An optimal equilibrium preload for the set vertices, or why there is none.
pub fn synthesize<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    vertices: &[SetVertex<F>],
    objective: Objective,
) -> Result<Synthesis<F>, SynthesisFailure<F>> {
    synthesize_for(p, requirements(p, vertices), objective)
}

/// The LP whose optimal value is the optimal objective for the requirements `req`
/// (variables: 3 per contact, then the max objective's bound; all free).
pub fn optimum_problem<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    req: &[Vec<F>],
    objective: Objective,
) -> Problem<F> {
    let all: Vec<usize> = (0..p.cones.len()).collect();
    lp(p).problem(req, &all, Some(objective))
}

/// [`synthesize`] from the requirements (listed or streamed: `stream_requirements3`).
pub fn synthesize_for<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    req: Vec<Vec<F>>,
    objective: Objective,
) -> Result<Synthesis<F>, SynthesisFailure<F>> {
    match lp(p).solve(&req, objective) {
        Ok((x, value)) => Ok(Synthesis {
            preload: x
                .chunks(3)
                .map(|c| [c[0].clone(), c[1].clone(), c[2].clone()])
                .collect(),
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

/// The least λ ≥ 0 with λ·f0 + y in every linear cone at every set vertex, and the
/// greatest (`None`: unbounded); `None` overall when no λ ≥ 0 works. Each slack is
/// a·λ + b (a = slack of f0, b = slack of y): a > 0 gives λ ≥ −b/a, a < 0 gives λ ≤ −b/a,
/// a = 0 needs b ≥ 0. O(#vertices · Σ_i N_i).
pub fn preload_scale<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    vertices: &[SetVertex<F>],
    f0: &[[F; 3]],
) -> Option<(F, Option<F>)> {
    let forms = p.forms();
    let mut lower = F::zero();
    let mut upper: Option<F> = None;
    for (i, fs) in forms.iter().enumerate() {
        for form in fs {
            let a = dot3(form, &f0[i]);
            for v in vertices {
                let b = dot3(form, &v.y[3 * i..3 * i + 3]);
                if a.is_zero() {
                    if b.is_negative() {
                        return None;
                    }
                } else {
                    let ratio = -b / &a;
                    if a.is_positive() {
                        if ratio > lower {
                            lower = ratio;
                        }
                    } else if !matches!(&upper, Some(u) if *u <= ratio) {
                        upper = Some(ratio);
                    }
                }
            }
        }
    }
    match &upper {
        Some(u) if *u < lower => None,
        _ => Some((lower, upper)),
    }
}

#[cfg(test)]
mod tests;
