//! The exact side of the 3-D comparison: rank, topes, pieces and vertices of the exact
//! engine reduced to what is compared, the exact circular-cone sign-off and its margin, and
//! the exact test of a float least preload scale.

use num_rational::BigRational;
use polybound_core::floats::to_f64;
use polybound_core::spatial_common::grasp_matrix3;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::basic::distinct_points;
use polybound_geometry::basic_solutions;
use polybound_geometry::topes::topes;
use polybound_model::spatial::Grasp3;
use polybound_signoff::spatial::{set_vertices, Cone, Frame, Prepared};

/// A piece as compared: signs, dimension, facets, vertex count.
pub(super) type PieceKey = (String, usize, Vec<usize>, usize);

/// The exact answers reduced to what is compared (values rounded to f64).
#[derive(Clone, Debug)]
pub(super) struct ExactView3 {
    pub(super) rank: usize,
    pub(super) topes: Vec<String>,
    /// At the first wrench vertex (when topes are compared and it is balanced): interior
    /// quadrants and the pieces as (signs, dimension, facets, vertex count), sorted.
    pub(super) pieces: Option<(usize, Vec<PieceKey>)>,
    /// Per wrench vertex: the distinct vertices, or the refusal.
    pub(super) vertices: Vec<Result<Vec<Vec<f64>>, String>>,
    pub(super) bases: Vec<usize>,
    pub(super) check: Option<ExactCheck3>,
}

/// The exact sign-off, rounded.
#[derive(Clone, Debug)]
pub(super) struct ExactCheck3 {
    pub(super) pass: bool,
    pub(super) margin: f64,
    pub(super) min_normal: Vec<f64>,
    /// (α_u²|u|² + α_v²|v|²)/|n|² maxima (the exact engine's units).
    pub(super) max_tangential_sq_over_n2: Vec<f64>,
}

fn f64_of<F: OrderedField>(x: &F) -> f64 {
    to_f64(&x.to_quadratic())
}

fn cone_of<F: OrderedField>(g: &Grasp3<F>, i: usize) -> Option<Cone<F>> {
    let c = &g.contacts[i];
    if c.frictionless {
        Some(Cone::Frictionless)
    } else {
        Some(Cone::Circular {
            mu: g.mu(i)?.clone(),
        })
    }
}

/// Every force f0 + y passes at λ (f0 scaled by λ), exactly.
fn passes_at<F: OrderedField>(g: &Grasp3<F>, ys: &[Vec<F>], lambda: &F) -> Option<bool> {
    let f0 = g.preload.as_ref()?;
    let prepared: Vec<Prepared<F>> = (0..g.contacts.len())
        .map(|i| {
            let c = &g.contacts[i];
            let frame = Frame {
                u: c.tangents[0].clone(),
                v: c.tangents[1].clone(),
                n: c.normal.clone(),
            };
            Some(Prepared::new(&cone_of(g, i)?, &frame))
        })
        .collect::<Option<_>>()?;
    Some(ys.iter().all(|y| {
        prepared.iter().enumerate().all(|(i, p)| {
            let a: [F; 3] = std::array::from_fn(|c| lambda.clone() * &f0[i][c] + &y[3 * i + c]);
            p.violation(&a).is_none()
        })
    }))
}

pub(super) fn exact_side<F: OrderedField>(g: &Grasp3<F>, with_topes: bool) -> ExactView3 {
    let gm = grasp_matrix3(g);
    let rank = gm.rank();
    let ws = g.wrench.vertices();
    // The exact bound at the first wrench vertex computes the topes once for both.
    let bound = (with_topes && gm.balances(&ws[0]))
        .then(|| polybound_geometry::bound(&gm, &ws[0], polybound_geometry::Algorithm::Basis).ok())
        .flatten();
    let topes: Vec<String> = match (&bound, with_topes) {
        (Some(b), _) => b.topes.iter().map(|t| t.to_string()).collect(),
        (None, true) => topes(&gm).iter().map(|t| t.to_string()).collect(),
        (None, false) => Vec::new(),
    };
    let pieces = bound.map(|b| {
        let mut ps: Vec<PieceKey> = b
            .pieces
            .iter()
            .map(|p| {
                (
                    p.signs.to_string(),
                    p.dimension,
                    p.facets.clone(),
                    p.vertices.len(),
                )
            })
            .collect();
        ps.sort();
        (b.interior_quadrants, ps)
    });
    let mut bases = Vec::new();
    let vertices = ws
        .iter()
        .map(|w| {
            if !gm.balances(w) {
                return Err(format!("unbalanced (rank {rank})"));
            }
            let sols = basic_solutions(&gm, w);
            bases.push(sols.len());
            Ok(distinct_points(&sols)
                .iter()
                .map(|v| v.iter().map(f64_of).collect())
                .collect())
        })
        .collect();
    let check = if g.friction_pyramid.is_none() {
        exact_check(g, &gm, &ws)
    } else {
        None
    };
    ExactView3 {
        rank,
        topes,
        pieces,
        vertices,
        bases,
        check,
    }
}

fn exact_check<F: OrderedField>(
    g: &Grasp3<F>,
    gm: &polybound_geometry::GraspMatrix<F, 6>,
    ws: &[[F; 6]],
) -> Option<ExactCheck3> {
    let k = g.contacts.len();
    let cones: Vec<Cone<F>> = (0..k).map(|i| cone_of(g, i)).collect::<Option<_>>()?;
    let vs = set_vertices(gm, ws).ok()?;
    let zero = || [F::zero(), F::zero(), F::zero()];
    let f0 = g.preload.clone().unwrap_or_else(|| vec![zero(); k]);
    let norms: Vec<[f64; 3]> = g
        .contacts
        .iter()
        .map(|c| {
            let n2 = |a: &[F; 3]| f64_of(&polybound_model::spatial::dot(a, a)).sqrt();
            [n2(&c.tangents[0]), n2(&c.tangents[1]), n2(&c.normal)]
        })
        .collect();
    // The physical force scale F, as the float engine defines it (module doc there).
    let physical = |i: usize, a: &[F]| -> f64 {
        (0..3)
            .map(|c| f64_of(&a[c]).abs() * norms[i][c])
            .fold(0.0, f64::max)
    };
    let mut force = 0.0_f64;
    for v in &vs {
        for i in 0..k {
            force = force.max(physical(i, &v.y[3 * i..3 * i + 3]));
        }
    }
    for (i, a) in f0.iter().enumerate() {
        force = force.max(physical(i, a));
    }
    let force = force.max(f64::MIN_POSITIVE);
    let mut pass = true;
    let mut margin = f64::INFINITY;
    let mut min_normal = vec![f64::INFINITY; k];
    let mut max_t = vec![0.0_f64; k];
    for v in &vs {
        for i in 0..k {
            let c = &g.contacts[i];
            let frame = Frame {
                u: c.tangents[0].clone(),
                v: c.tangents[1].clone(),
                n: c.normal.clone(),
            };
            let p = Prepared::new(&cones[i], &frame);
            let y: [F; 3] = std::array::from_fn(|a| v.y[3 * i + a].clone());
            min_normal[i] = min_normal[i].min(f64_of(&y[2]));
            max_t[i] = max_t[i].max(f64_of(&p.tangential_squared(&y)));
            let a: [F; 3] = std::array::from_fn(|c| f0[i][c].clone() + &y[c]);
            if p.violation(&a).is_some() {
                pass = false;
            }
            let nn = norms[i][2];
            margin = margin.min(f64_of(&a[2]) * nn / force);
            if let Cone::Circular { mu } = &cones[i] {
                margin = margin.min(f64_of(&p.circular_slack(mu, &a)) * nn * nn / force / force);
            }
        }
    }
    Some(ExactCheck3 {
        pass,
        margin,
        min_normal,
        max_tangential_sq_over_n2: max_t,
    })
}

/// The exact test of a float least preload scale λ: λ(1 + 10⁻⁶) + 10⁻⁹ passes every
/// vertex; λ(1 − 10⁻⁶) fails one when λ > 10⁻⁶. `Some(difference)` when not.
pub(super) fn check_scale(g: &Grasp3<Quadratic>, least: f64) -> Option<String> {
    fn run<F: OrderedField>(g: &Grasp3<F>, least: f64) -> Option<String> {
        let gm = grasp_matrix3(g);
        let ws = g.wrench.vertices();
        let vs = set_vertices(&gm, &ws).ok()?;
        let ys: Vec<Vec<F>> = vs.into_iter().map(|v| v.y).collect();
        let exact = |x: f64| -> Option<F> {
            let r = BigRational::from_float(x)?;
            F::from_quadratic(&Quadratic::from_rational(r))
        };
        let above = exact(least * (1.0 + 1e-6) + 1e-9)?;
        if passes_at(g, &ys, &above) == Some(false) {
            return Some(format!(
                "least preload scale: float {least:e}, but the exact sign-off fails just above it"
            ));
        }
        if least > 1e-6 {
            let below = exact(least * (1.0 - 1e-6))?;
            if passes_at(g, &ys, &below) == Some(true) {
                return Some(format!(
                    "least preload scale: float {least:e}, but the exact sign-off passes just below it"
                ));
            }
        }
        None
    }
    match g.radicand {
        None => run(&g.convert::<Rational>()?, least),
        Some(_) => run(g, least),
    }
}
