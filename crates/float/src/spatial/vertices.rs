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
use std::ops::ControlFlow;

/// A distinct basic solution over the wrench set.
#[derive(Clone, Debug, Default, PartialEq)]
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
    let mut dedup = Dedup::new(3 * g.contacts.len(), eps, wrench_vertices.len() > 1);
    let mut out: Vec<FloatVertex3> = Vec::new();
    let mut user = Vec::with_capacity(3 * g.contacts.len());
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let prep = prepare(g, Some(w))?;
        let rank = rank_and_balance(&prep, eps, true)?;
        for_each_basic_solution(&prep, rank, eps, |basis, y| {
            prep.to_user_units_into(y, &mut user);
            if dedup.offer(basis, rank, &user) {
                out.push(FloatVertex3 {
                    wrench_vertex: r,
                    basis: basis.to_vec(),
                    y: user.clone(),
                });
            }
            ControlFlow::Continue(())
        });
    }
    ensure_finite(out.iter().flat_map(|v| v.y.iter()))?;
    Ok(out)
}

/// The rule of [`vertices3`], one solution at a time, in enumeration order: what it holds
/// is the kept solutions that are not separated (in `basis::Distinct`) and, with several
/// wrench vertices, the kept ones whose support has r entries (by support) — with one
/// wrench vertex nothing of a separated solution.
pub(super) struct Dedup {
    eps: f64,
    /// The separation lemma applies: ε ≤ 1/4, and 2ζ exact (ε zero or normal).
    separable: bool,
    several: bool,
    distinct: Distinct,
    by_support: HashMap<Vec<usize>, Vec<Vec<f64>>>,
    support: Vec<usize>,
}

impl Dedup {
    /// For solutions of `n` coordinates; `several`: more than one wrench vertex.
    pub(super) fn new(n: usize, eps: f64, several: bool) -> Dedup {
        Dedup {
            eps,
            separable: eps <= 0.25 && (eps == 0.0 || eps >= f64::MIN_POSITIVE),
            several,
            distinct: Distinct::new(n, eps),
            by_support: HashMap::new(),
            support: Vec::with_capacity(6),
        }
    }

    /// Whether the solution `user` (caller's units) of `basis` (rank entries) is kept,
    /// i.e. equals no solution kept before it; a kept one is remembered as needed.
    pub(super) fn offer(&mut self, basis: &[usize], rank: usize, user: &[f64]) -> bool {
        let eps = self.eps;
        self.support.clear();
        self.support
            .extend(basis.iter().copied().filter(|&j| user[j] != 0.0));
        let full = self.support.len() == rank;
        let twice = 2.0 * zero_threshold(user, eps);
        let separated =
            self.separable && full && self.support.iter().all(|&j| user[j].abs() > twice);
        let same_support = |by: &HashMap<Vec<usize>, Vec<Vec<f64>>>, support: &Vec<usize>| {
            by.get(support)
                .is_some_and(|qs| qs.iter().any(|q| same_point(user, q, eps)))
        };
        let keep = match (separated, self.several) {
            (true, false) => true,
            (true, true) => !same_support(&self.by_support, &self.support),
            (false, several) => {
                !(full && several && same_support(&self.by_support, &self.support))
                    && self.distinct.offer(user)
            }
        };
        if keep && full && self.several {
            self.by_support
                .entry(self.support.clone())
                .or_default()
                .push(user.to_vec());
        }
        keep
    }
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
