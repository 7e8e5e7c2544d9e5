//! Preload synthesis in three dimensions: an equilibrium preload f0 ∈ ker Ḡ with f0 + y in
//! every contact's cone for every set vertex y of P̄(W), minimising max_i f0_{n_i} or
//! Σ_i f0_{n_i}, by the exact simplex (the planar `polybound-signoff::synthesis` with
//! 3 coordinates per contact and 6 equilibrium rows).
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
use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;
use polybound_simplex::{Outcome, Problem, Relation, Sense};

/// Sides of the inscribed pyramid that replaces a circular cone when the file gives no
/// `friction_pyramid`.
pub const DEFAULT_SIDES: u32 = 8;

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

/// The equilibrium rows Ḡ f0 = 0 and, for frictionless contacts, f0_u = f0_v = 0.
fn equilibrium<F: OrderedField>(lp: &mut Problem<F>, p: &PreloadProblem<'_, F>) {
    let g = p.grasp;
    for r in 0..6 {
        let coeffs: Vec<(usize, F)> = g
            .columns
            .iter()
            .enumerate()
            .filter(|(_, c)| !c[r].is_zero())
            .map(|(j, c)| (j, c[r].clone()))
            .collect();
        if !coeffs.is_empty() {
            lp.add_constraint(coeffs, Relation::Eq, F::zero());
        }
    }
    for (j, on) in g.active.iter().enumerate() {
        if !on {
            lp.add_constraint(vec![(j, F::one())], Relation::Eq, F::zero());
        }
    }
}

fn preload_lp<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    forms: &[Vec<[F; 3]>],
    req: &[Vec<F>],
    active: &[usize],
    objective: Option<Objective>,
) -> Problem<F> {
    let n = p.grasp.dim();
    let k = p.cones.len();
    let mut lp = Problem::new(n + 1);
    for v in 0..=n {
        lp.set_free(v);
    }
    equilibrium(&mut lp, p);
    for &i in active {
        for (form, rhs) in forms[i].iter().zip(&req[i]) {
            lp.add_constraint(row(form, i), Relation::Ge, rhs.clone());
        }
    }
    match objective {
        None => {}
        Some(Objective::Max) => {
            for i in 0..k {
                lp.add_constraint(
                    vec![(n, F::one()), (3 * i + 2, -F::one())],
                    Relation::Ge,
                    F::zero(),
                );
            }
            lp.set_objective(Sense::Minimize, vec![(n, F::one())]);
        }
        Some(Objective::Sum) => {
            lp.add_constraint(vec![(n, F::one())], Relation::Eq, F::zero());
            let c = (0..k).map(|i| (3 * i + 2, F::one())).collect();
            lp.set_objective(Sense::Minimize, c);
        }
    }
    lp
}

/// The largest s ≤ 1 with some equilibrium f0 whose every cone slack is ≥ s.
fn interior_margin<F: OrderedField>(p: &PreloadProblem<'_, F>, forms: &[Vec<[F; 3]>]) -> F {
    let n = p.grasp.dim();
    let mut lp = Problem::new(n + 1);
    for v in 0..=n {
        lp.set_free(v);
    }
    equilibrium(&mut lp, p);
    for (i, fs) in forms.iter().enumerate() {
        for form in fs {
            let mut r = row(form, i);
            r.push((n, -F::one()));
            lp.add_constraint(r, Relation::Ge, F::zero());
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

/// An optimal equilibrium preload for the set vertices, or why there is none.
pub fn synthesize<F: OrderedField>(
    p: &PreloadProblem<'_, F>,
    vertices: &[SetVertex<F>],
    objective: Objective,
) -> Result<Synthesis<F>, SynthesisFailure<F>> {
    let k = p.cones.len();
    let forms = p.forms();
    let req = requirements(p, vertices);
    let all: Vec<usize> = (0..k).collect();
    match preload_lp(p, &forms, &req, &all, Some(objective)).solve() {
        Outcome::Optimal(s) => Ok(Synthesis {
            preload: (0..k)
                .map(|i| std::array::from_fn(|a| s.x[3 * i + a].clone()))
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
                    preload_lp(p, &forms, &req, &trial, None).solve(),
                    Outcome::Optimal(_)
                );
                if feasible {
                    i += 1;
                } else {
                    keep = trial;
                }
            }
            Err(SynthesisFailure {
                interior_margin: interior_margin(p, &forms),
                conflicting_contacts: keep,
                requirements: req,
            })
        }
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
mod tests {
    use super::*;
    use crate::spatial::vertices::set_vertices;
    use polybound_exact::Rational;
    use polybound_geometry::SpatialContact;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }
    fn q(p: i64, d: i64) -> Rational {
        Rational::new(p.into(), d.into())
    }
    fn v3(a: i64, b: i64, c: i64) -> [Rational; 3] {
        [r(a), r(b), r(c)]
    }
    fn w6(v: [Rational; 6]) -> [Rational; 6] {
        v
    }

    /// The cube [-1, 1]³ squeezed by four frictional contacts at the centres of the faces
    /// x = ±1, y = ±1 (frames right-handed: u × v = n, all unit).
    fn box4() -> (Vec<SpatialContact<Rational>>, Vec<Frame<Rational>>) {
        let specs = [
            (v3(1, 0, 0), v3(-1, 0, 0), v3(0, 0, -1)),
            (v3(-1, 0, 0), v3(1, 0, 0), v3(0, 0, 1)),
            (v3(0, 1, 0), v3(0, -1, 0), v3(0, 0, 1)),
            (v3(0, -1, 0), v3(0, 1, 0), v3(0, 0, -1)),
        ];
        let mut cs = Vec::new();
        let mut fs = Vec::new();
        for (p, n, u) in specs {
            // v = n × u makes (u, v, n) right-handed for unit orthogonal n, u.
            let v = [
                n[1].clone() * &u[2] - n[2].clone() * &u[1],
                n[2].clone() * &u[0] - n[0].clone() * &u[2],
                n[0].clone() * &u[1] - n[1].clone() * &u[0],
            ];
            cs.push(SpatialContact {
                position: p,
                normal: n.clone(),
                tangents: [u.clone(), v.clone()],
                frictionless: false,
            });
            fs.push(Frame { u, v, n });
        }
        (cs, fs)
    }

    /// The tripod of the 3-D test grasps: contacts under the object at (2,0,0), (−1,1,0),
    /// (−1,−1,0) (centroid at the origin), normals (0,0,1), the default frame u = (0,1,0),
    /// v = (−1,0,0).
    fn tripod() -> (Vec<SpatialContact<Rational>>, Vec<Frame<Rational>>) {
        let mut cs = Vec::new();
        let mut fs = Vec::new();
        for p in [v3(2, 0, 0), v3(-1, 1, 0), v3(-1, -1, 0)] {
            let (u, v, n) = (v3(0, 1, 0), v3(-1, 0, 0), v3(0, 0, 1));
            cs.push(SpatialContact {
                position: p,
                normal: n.clone(),
                tangents: [u.clone(), v.clone()],
                frictionless: false,
            });
            fs.push(Frame { u, v, n });
        }
        (cs, fs)
    }

    fn forms_hold(c: &LinearCone<Rational>, a: &[Rational; 3]) -> bool {
        c.forms.iter().all(|f| !dot3(f, a).is_negative())
    }

    fn alpha(f0: &[[Rational; 3]], y: &[Rational], i: usize) -> [Rational; 3] {
        std::array::from_fn(|c| f0[i][c].clone() + &y[3 * i + c])
    }

    #[test]
    fn linear_cone_lies_inside_the_circle_and_is_the_checked_pyramid() {
        let (_, fs) = box4();
        let circle = Cone::Circular { mu: q(1, 2) };
        let lc = linear_cone(&circle, &fs[0], 8, None);
        assert_eq!(lc.kind, LinearKind::Pyramid { sides: 8 });
        assert_eq!(lc.forms.len(), 9);
        // Its forms agree with `cones::violation` on the pyramid, and imply the circle, on
        // a grid of forces (α_u, α_v) ∈ [−1/2, 1/2]² at α_n = 1, step 1/40.
        let pyramid = Cone::Pyramid {
            mu: q(1, 2),
            sides: 8,
        };
        let mut inside = 0;
        for a in -20..=20 {
            for b in -20..=20 {
                let x = [q(a, 40), q(b, 40), r(1)];
                let lin = forms_hold(&lc, &x);
                assert_eq!(lin, violation(&pyramid, &fs[0], &x).is_none(), "{a} {b}");
                if lin {
                    inside += 1;
                    assert!(violation(&circle, &fs[0], &x).is_none(), "{a} {b}");
                }
            }
        }
        assert!(
            inside > 100,
            "the pyramid is not degenerate ({inside} grid points)"
        );
    }

    #[test]
    fn inner_pyramid_when_the_frame_ratios_are_irrational() {
        // n = (1, 1, 0), u = (0, 0, 1), v = n × u = (1, −1, 0): |u|/|n| = 1/√2 ∉ Q.
        let f = Frame {
            u: v3(0, 0, 1),
            v: v3(1, -1, 0),
            n: v3(1, 1, 0),
        };
        let pyramid = Cone::Pyramid { mu: r(1), sides: 6 };
        let lc = linear_cone(&pyramid, &f, 8, None);
        assert_eq!(lc.kind, LinearKind::InnerPyramid { sides: 6 });
        let mut inside = 0;
        for a in -30..=30 {
            for b in -30..=30 {
                let x = [q(a, 20), q(b, 20), r(1)];
                if forms_hold(&lc, &x) {
                    inside += 1;
                    assert!(violation(&pyramid, &f, &x).is_none(), "{a} {b}");
                }
            }
        }
        assert!(
            inside > 100,
            "the inner pyramid is not degenerate ({inside})"
        );
        // μ = 0: only the normal direction.
        let ray = linear_cone(&Cone::Circular { mu: r(0) }, &f, 8, None);
        assert_eq!(ray.kind, LinearKind::Ray);
        assert!(forms_hold(&ray, &[r(0), r(0), r(1)]));
        assert!(!forms_hold(&ray, &[q(1, 100), r(0), r(1)]));
    }

    #[test]
    fn box4_optimal_preload_passes_the_circular_cones_exactly() {
        let (cs, fs) = box4();
        let g = GraspMatrix::spatial(&cs);
        assert_eq!(g.rank(), 6);
        // Gravity through the centre, and a sideways push with a twist.
        let ws = vec![
            w6([r(0), r(0), r(-1), r(0), r(0), r(0)]),
            w6([q(1, 4), r(0), r(-1), r(0), r(0), q(1, 10)]),
        ];
        let vs = set_vertices(&g, &ws).unwrap();
        let mu = q(1, 2);
        let circles: Vec<Cone<Rational>> =
            (0..4).map(|_| Cone::Circular { mu: mu.clone() }).collect();
        let cones: Vec<LinearCone<Rational>> = circles
            .iter()
            .zip(&fs)
            .map(|(c, f)| linear_cone(c, f, 8, None))
            .collect();
        let p = PreloadProblem {
            grasp: &g,
            cones: &cones,
        };
        for objective in [Objective::Max, Objective::Sum] {
            let s = synthesize(&p, &vs, objective).expect("a squeeze exists");
            let flat: Vec<Rational> = s.preload.concat();
            assert!(g.apply(&flat).iter().all(|x| x.is_zero()), "Ḡ f0 = 0");
            for v in &vs {
                for i in 0..4 {
                    let a = alpha(&s.preload, &v.y, i);
                    assert_eq!(violation(&circles[i], &fs[i], &a), None, "{objective:?}");
                    assert!(forms_hold(&cones[i], &a));
                }
            }
            // The value is the objective of the preload; every normal meets its requirement.
            let normals: Vec<Rational> = s.preload.iter().map(|x| x[2].clone()).collect();
            let expect = match objective {
                Objective::Max => normals.iter().max().unwrap().clone(),
                Objective::Sum => normals.iter().fold(r(0), |a, b| a + b),
            };
            assert_eq!(s.value, expect);
            assert!(s.value.is_positive(), "the push needs a squeeze");
            // Upper bound from a second, hand-made preload: the uniform squeeze (every
            // α_n = 1, in equilibrium: opposite contacts cancel) scaled by its least λ.
            let squeeze = vec![[r(0), r(0), r(1)]; 4];
            let (lambda, _) = preload_scale(&p, &vs, &squeeze).expect("the squeeze scales");
            let bound = match objective {
                Objective::Max => lambda.clone(),
                Objective::Sum => lambda.clone() * r(4),
            };
            assert!(s.value <= bound, "{objective:?}: {} > {}", s.value, bound);
            // λ is the least: λ passes, λ − 1/1000 does not.
            let scaled = |l: &Rational| -> Vec<[Rational; 3]> {
                squeeze
                    .iter()
                    .map(|c| std::array::from_fn(|a| c[a].clone() * l))
                    .collect()
            };
            let passes = |f0: &[[Rational; 3]]| {
                vs.iter()
                    .all(|v| (0..4).all(|i| forms_hold(&cones[i], &alpha(f0, &v.y, i))))
            };
            assert!(passes(&scaled(&lambda)));
            assert!(!passes(&scaled(&(lambda.clone() - q(1, 1000)))));
        }
    }

    #[test]
    fn preload_scale_agrees_with_the_sign_offs_on_pyramids_and_bounds_it_on_circles() {
        let (cs, fs) = box4();
        let g = GraspMatrix::spatial(&cs);
        let ws = vec![
            w6([r(0), r(0), r(-1), r(0), r(0), r(0)]),
            w6([q(1, 4), q(-1, 8), r(-1), q(1, 20), r(0), q(1, 10)]),
        ];
        let vs = set_vertices(&g, &ws).unwrap();
        let mu = q(1, 2);
        // An uneven squeeze (3 along x, 2 along y), in equilibrium (opposite pairs cancel).
        let f0 = vec![
            [r(0), r(0), r(3)],
            [r(0), r(0), r(3)],
            [r(0), r(0), r(2)],
            [r(0), r(0), r(2)],
        ];
        assert!(g.apply(&f0.concat()).iter().all(|x| x.is_zero()));
        for sides in [4, 8, 13] {
            let pyramids: Vec<Cone<Rational>> = (0..4)
                .map(|_| Cone::Pyramid {
                    mu: mu.clone(),
                    sides,
                })
                .collect();
            let lin: Vec<LinearCone<Rational>> = pyramids
                .iter()
                .zip(&fs)
                .map(|(c, f)| linear_cone(c, f, 8, None))
                .collect();
            let p = PreloadProblem {
                grasp: &g,
                cones: &lin,
            };
            let mine = preload_scale(&p, &vs, &f0).unwrap().0;
            let prepared: Vec<Prepared<Rational>> = pyramids
                .iter()
                .zip(&fs)
                .map(|(c, f)| Prepared::new(c, f))
                .collect();
            let theirs = crate::spatial::evaluate::preload_scale(&prepared, None, &vs, &f0)
                .unwrap()
                .unwrap()
                .least;
            assert_eq!(theirs.in_field(None), Some(mine.clone()), "N = {sides}");
            // The circle's least scale is no larger (the pyramid is inside it).
            let circles: Vec<Prepared<Rational>> = fs
                .iter()
                .map(|f| Prepared::new(&Cone::Circular { mu: mu.clone() }, f))
                .collect();
            let circle = crate::spatial::evaluate::preload_scale(&circles, None, &vs, &f0)
                .unwrap()
                .unwrap()
                .least;
            assert!(circle <= crate::surd::Root::of(mine.clone()), "N = {sides}");
        }
    }

    #[test]
    fn tripod_cannot_be_preloaded_and_pure_gravity_needs_none() {
        let (cs, fs) = tripod();
        let g = GraspMatrix::spatial(&cs);
        assert_eq!(g.rank(), 6);
        let mu = q(1, 2);
        let cones: Vec<LinearCone<Rational>> = fs
            .iter()
            .map(|f| linear_cone(&Cone::Circular { mu: mu.clone() }, f, 8, None))
            .collect();
        let p = PreloadProblem {
            grasp: &g,
            cones: &cones,
        };
        // Gravity through the centroid: every basic solution is (0, 0, 1/3) per contact (the
        // normals are fixed by f_z, τ_x, τ_y; the tangential system is homogeneous), so
        // nothing is required and the optimal preload is 0.
        let gravity = vec![w6([r(0), r(0), r(-1), r(0), r(0), r(0)])];
        let vs = set_vertices(&g, &gravity).unwrap();
        assert_eq!(vs.len(), 1);
        let s = synthesize(&p, &vs, Objective::Max).unwrap();
        assert_eq!(s.value, r(0));
        assert!(s.preload.iter().flatten().all(|x| x.is_zero()));
        // With a sideways push the tangential load concentrates on some contacts beyond
        // μ/3; parallel normals admit no normal preload in equilibrium (Σ f0_n = 0 and both
        // moments vanish force f0_n = 0), so no preload helps: infeasible, margin ≤ 0.
        let push = vec![w6([q(1, 4), r(0), r(-1), r(0), r(0), r(0)])];
        let vs = set_vertices(&g, &push).unwrap();
        let e = synthesize(&p, &vs, Objective::Max).unwrap_err();
        assert!(!e.interior_margin.is_positive());
        assert!(!e.conflicting_contacts.is_empty());
        // Second opinion: some set vertex already violates a circular cone with f0 = 0.
        let zero = vec![[r(0), r(0), r(0)]; 3];
        assert!(vs.iter().any(|v| (0..3).any(|i| {
            violation(
                &Cone::Circular { mu: mu.clone() },
                &fs[i],
                &alpha(&zero, &v.y, i),
            )
            .is_some()
        })));
    }
}
