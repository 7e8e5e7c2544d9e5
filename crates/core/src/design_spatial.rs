//! `design` for three-dimensional files: each layout's requirements on a preload by the
//! stream (`stream_requirements3`, as `preload` takes them, no vertex list), a proven lower
//! bound on its objective from them, and the optimal value of its preload LP (certified:
//! `crate::lp`), in the same two passes as the planar search (`crate::design`;
//! docs/design.md, "The bound" and "Three dimensions").
//!
//! The bound, per contact, from the rows of its synthesis cone (forms a with
//! a·f0 ≥ r_a): the normal row gives f0_n ≥ r_n; two rows a, b whose tangential parts are
//! opposite, (a_u, a_v) = −c·(b_u, b_v) with c > 0, add to (a_n + c·b_n)·f0_n ≥ r_a + c·r_b,
//! so f0_n ≥ (r_a + c·r_b)/(a_n + c·b_n) when a_n + c·b_n > 0 (opposite faces of a pyramid
//! with an even number of sides). The max (sum) over contacts of the largest of these bounds
//! the max (sum) objective, since the LP's preload meets every row.

use crate::design::Bound;
use crate::spatial_certificate::{cones_and_frames, unbalanced_error3};
use crate::spatial_common::grasp_matrix3;
use crate::spatial_preload::synthesis_cones;
use crate::CoreError;
use crate::Objective;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::GraspMatrix;
use polybound_model::spatial::Grasp3;
use polybound_signoff::spatial::cones::Prepared;
use polybound_signoff::spatial::stream::{requirement_bounds3, stream_requirements3};
use polybound_signoff::spatial::synthesis::{
    optimum_problem, requirements, LinearCone, PreloadProblem,
};
use polybound_signoff::spatial::vertices::set_vertices;

/// A bounded 3-D layout: what its exact requirements and preload LP need.
pub struct Layout3<F> {
    grasp: GraspMatrix<F, 6>,
    cones: Vec<LinearCone<F>>,
    rho: Vec<[F; 2]>,
    wrenches: Vec<[F; 6]>,
}

/// Contact i's lower bound on f0_n from its rows `forms` and requirements `req` (module
/// docs).
pub fn contact_bound<F: OrderedField>(forms: &[[F; 3]], req: &[F]) -> F {
    let mut best = F::zero();
    let mut keep = |b: F| {
        if b > best {
            best = b;
        }
    };
    for (a, ra) in forms.iter().zip(req) {
        if a[0].is_zero() && a[1].is_zero() && a[2].is_positive() {
            keep(ra.clone() / &a[2]);
        }
    }
    for (x, (a, ra)) in forms.iter().zip(req).enumerate() {
        for (b, rb) in forms.iter().zip(req).skip(x + 1) {
            let parallel = (a[0].clone() * &b[1] - a[1].clone() * &b[0]).is_zero();
            let dot = a[0].clone() * &b[0] + a[1].clone() * &b[1];
            if !parallel || !dot.is_negative() {
                continue;
            }
            let c = -dot / &(b[0].clone() * &b[0] + b[1].clone() * &b[1]);
            let n = a[2].clone() + &(c.clone() * &b[2]);
            if n.is_positive() {
                keep((ra.clone() + &(c * rb)) / &n);
            }
        }
    }
    best
}

/// The layout's lower bound under `objective`.
pub fn lower_bound3<F: OrderedField>(
    cones: &[LinearCone<F>],
    req: &[Vec<F>],
    objective: Objective,
) -> F {
    let per = cones
        .iter()
        .zip(req)
        .map(|(c, r)| contact_bound(&c.forms, r));
    match objective {
        Objective::Max => per.fold(F::zero(), |a, b| if b > a { b } else { a }),
        Objective::Sum => per.fold(F::zero(), |a, b| a + &b),
    }
}

/// A requirement's lower bound (a finite double ≥ 0) as the rational it is.
fn exact_f64<F: OrderedField>(x: &f64) -> F {
    Rational::from_float(*x).map_or_else(F::zero, |r| F::from_rational(&r))
}

/// Pass 1 for one layout: a proven lower bound on its objective from the filter's
/// enclosures of its requirements (`requirement_bounds3`: no exact arithmetic), or why its
/// contacts cannot hold the object (the wrench set is not balanced).
pub fn bound_of3<F: OrderedField>(
    g: &Grasp3<Quadratic>,
    layout: &[usize],
    objective: Objective,
) -> Result<Bound<F, Layout3<F>>, CoreError> {
    let sub = g.select(layout);
    let gf: Grasp3<F> = sub
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let (cones, frames) = cones_and_frames(&gf, "design")?;
    let linear = synthesis_cones(&gf, &cones, &frames);
    let rho: Vec<[F; 2]> = cones
        .iter()
        .zip(&frames)
        .map(|(c, f)| Prepared::new(c, f).ratios_squared)
        .collect();
    let grasp = grasp_matrix3(&gf);
    let wrenches = gf.wrench.vertices();
    let lb = match requirement_bounds3(&grasp, &wrenches, &linear, &rho) {
        Ok(Some(r)) => {
            let r: Vec<Vec<F>> = r
                .iter()
                .map(|c| c.iter().map(exact_f64).collect())
                .collect();
            lower_bound3(&linear, &r, objective)
        }
        // No basis: 0 bounds every objective (pass 2 lists the vertices).
        Ok(None) => F::zero(),
        Err(e) => return Ok(Bound::Fails(unbalanced_error3(&gf, &e).message)),
    };
    Ok(Bound::Req {
        lb,
        layout: Layout3 {
            grasp,
            cones: linear,
            rho,
            wrenches,
        },
    })
}

/// Pass 2 for one layout: its exact requirements (the stream, or the listed vertices) and
/// the exact optimal objective of its preload LP (`None`: no preload passes).
pub fn objective_of3<F: OrderedField>(l: &Layout3<F>, objective: Objective) -> Option<F> {
    let p = PreloadProblem {
        grasp: &l.grasp,
        cones: &l.cones,
    };
    let req = match stream_requirements3(&l.grasp, &l.wrenches, &l.cones, &l.rho) {
        Ok(Some((req, _))) => req,
        Ok(None) => requirements(&p, &set_vertices(&l.grasp, &l.wrenches).ok()?),
        Err(_) => return None, // pass 1 found the wrenches balanced
    };
    crate::lp::optimal_value(&optimum_problem(&p, &req, objective)).0
}
