//! The finite point set of the 3-D sign-off (docs/math.md facts 4 and 7): the distinct basic
//! solutions at every wrench vertex, each with the wrench vertex and the basis that produced
//! it.

#[cfg(test)]
use super::basic::basic_solutions_prepared;
use super::basic::for_each_basic_solution;
use super::grasp::{check_tolerance, prepare, rank_and_balance};
use super::{ensure_finite, FloatGrasp3, V6};
use crate::basis::{same_point, zero_threshold, Distinct};
use crate::{FloatError, Tolerances};
use std::collections::HashMap;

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
/// [`bound3`](super::bound3) does, then across wrench vertices by the same rule: in
/// enumeration order (wrench vertex, then basis), a solution is kept iff it equals no
/// solution kept before it (equal: `basis::same_point`). The result is that of comparing
/// each solution with every kept one (tested against it), found in O(1) or O(log V) per
/// solution instead of O(V) (at k = 8 that took minutes):
///
/// - A solution p is **separated** when its support (nonzero coordinates, user units) has
///   r = rank entries, each with |p_j| > 2ζ(p) (ζ(p) = ε · max(1, |p|∞), as rounded), and
///   ε ≤ 1/4 is 0 or a normal double. A separated p equals no solution q of another
///   support. Every support has at most r entries (it lies in a basis), so some j is in p's
///   support and not in q's: if max(1, |q|∞) ≤ 2·max(1, |p|∞), the test's threshold is at
///   most 2ζ(p) < |p_j − q_j| = |p_j| (rounding is monotone; doubling commutes with it for
///   ε·max(1, |p|∞) ≥ ε in the normal range, and an overflow to ∞ separates nothing);
///   otherwise |q|∞ > 2 and at q's largest coordinate m, |q_m − p_m| > |q|∞/2 (an exact
///   bound, kept by the rounded difference) > ε|q|∞, the threshold. So a separated solution
///   is compared only with the kept solutions of its own support — and with one wrench
///   vertex there are none (a support of r entries is its basis, enumerated once): it is
///   kept outright.
/// - Every other solution goes through `basis::Distinct` (the key window), which holds the
///   kept solutions that are not separated, and, if its support has r entries, is compared
///   with the kept separated solutions of that support too.
pub fn vertices3(
    g: &FloatGrasp3,
    wrench_vertices: &[V6],
    tol: &Tolerances,
) -> Result<Vec<FloatVertex3>, FloatError> {
    let eps = check_tolerance(tol)?;
    let several = wrench_vertices.len() > 1;
    // The lemma above needs ε ≤ 1/4, and 2ζ exact (ε zero or normal).
    let separable = eps <= 0.25 && (eps == 0.0 || eps >= f64::MIN_POSITIVE);
    let mut distinct = Distinct::new(3 * g.contacts.len(), eps);
    let mut out: Vec<FloatVertex3> = Vec::new();
    // With several wrench vertices: the kept solutions whose support has r entries, by
    // support (indices into `out`).
    let mut by_support: HashMap<Vec<usize>, Vec<usize>> = HashMap::new();
    let mut user = Vec::with_capacity(3 * g.contacts.len());
    let mut support = Vec::with_capacity(6);
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let prep = prepare(g, Some(w))?;
        let rank = rank_and_balance(&prep, eps, true)?;
        for_each_basic_solution(&prep, rank, eps, |basis, y| {
            prep.to_user_units_into(y, &mut user);
            support.clear();
            support.extend(basis.iter().copied().filter(|&j| user[j] != 0.0));
            let full = support.len() == rank;
            let twice = 2.0 * zero_threshold(&user, eps);
            let separated = separable && full && support.iter().all(|&j| user[j].abs() > twice);
            let same_support = |out: &[FloatVertex3]| {
                by_support
                    .get(&support)
                    .is_some_and(|qs| qs.iter().any(|&q| same_point(&user, &out[q].y, eps)))
            };
            let keep = match (separated, several) {
                (true, false) => true,
                (true, true) => !same_support(&out),
                (false, _) => !(full && several && same_support(&out)) && distinct.offer(&user),
            };
            if keep {
                if full && several {
                    by_support
                        .entry(support.clone())
                        .or_default()
                        .push(out.len());
                }
                out.push(FloatVertex3 {
                    wrench_vertex: r,
                    basis: basis.to_vec(),
                    y: user.clone(),
                });
            }
        });
    }
    ensure_finite(out.iter().flat_map(|v| v.y.iter()))?;
    Ok(out)
}

/// The rule of [`vertices3`] by the plain route: each solution compared with every solution
/// kept before it. O(s · V · 3k); the reference of the tests.
#[cfg(test)]
pub(super) fn vertices3_all_pairs(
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
