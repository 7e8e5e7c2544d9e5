//! The finite point set of the 3-D sign-off (docs/math.md facts 4 and 7): the distinct basic
//! solutions at every wrench vertex, each with the wrench vertex and the basis that produced
//! it.

use super::basic::basic_solutions_prepared;
use super::grasp::{check_tolerance, prepare, rank_and_balance};
use super::{ensure_finite, FloatGrasp3, V6};
use crate::{FloatError, Tolerances};

/// A distinct basic solution over the wrench set.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatVertex3 {
    /// 0-based wrench vertex.
    pub wrench_vertex: usize,
    /// The first basis (in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change (u1, v1, n1, …).
    pub y: Vec<f64>,
}

/// The distinct basic solutions at every wrench vertex, deduplicated per wrench vertex as
/// [`bound3`](super::bound3) does, then across wrench vertices by the same rule. O(R · bases).
pub fn vertices3(
    g: &FloatGrasp3,
    wrench_vertices: &[V6],
    tol: &Tolerances,
) -> Result<Vec<FloatVertex3>, FloatError> {
    let eps = check_tolerance(tol)?;
    let mut out: Vec<FloatVertex3> = Vec::new();
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let prep = prepare(g, Some(w))?;
        let rank = rank_and_balance(&prep, eps, true)?;
        let sols = basic_solutions_prepared(&prep, rank, eps);
        for s in &sols {
            let y = prep.to_user_units(&s.y);
            let size = |v: &[f64]| v.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
            let dup = out.iter().any(|o| {
                let zeta = eps * size(&o.y).max(size(&y));
                o.y.iter().zip(&y).all(|(a, b)| (a - b).abs() <= zeta)
            });
            if !dup {
                out.push(FloatVertex3 {
                    wrench_vertex: r,
                    basis: s.basis.clone(),
                    y,
                });
            }
        }
    }
    ensure_finite(out.iter().flat_map(|v| v.y.iter()))?;
    Ok(out)
}
