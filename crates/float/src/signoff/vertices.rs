//! The finite point set whose convex hull is conv P̄(W), in f64: the distinct basic
//! solutions at each wrench vertex, with the wrench vertex and first basis producing each,
//! deduplicated as [`crate::bound`] does (the mirror of `polybound_signoff::vertices`).

use super::SignoffError;
use crate::basis::{self, lexicographic};
use crate::prepare::{self, Prepared};
use crate::{prepare_balanced, FloatError, FloatGrasp, Tolerances};

/// A basic solution y_B(w_r) ∈ P̄(w_r), in the caller's α coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatVertex {
    /// 0-based index into the wrench vertices.
    pub wrench_vertex: usize,
    /// The first basis (sorted column indices, in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change, interleaved (t1, n1, …).
    pub y: Vec<f64>,
}

/// The zero threshold of one engine-unit solution, as in `basis`: ε · max(1, |ŷ|∞).
pub(super) fn zero_threshold(y: &[f64], eps: f64) -> f64 {
    eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()))
}

/// The distinct basic solutions at one prepared wrench, with the first basis producing
/// each: the same rule and order as `basis::distinct_points` (sorted lexicographically,
/// the first of a cluster is its value), plus provenance. O(C(2k, r)) solves, then
/// [`merge_with_bases`].
fn distinct_with_bases(prep: &Prepared, rank: usize, eps: f64) -> Vec<(Vec<usize>, Vec<f64>)> {
    merge_with_bases(&basis::basic_solutions(prep, rank, eps), eps)
}

/// The merge of [`distinct_with_bases`]: solutions are taken in lexicographic order of
/// value (ties in enumeration order); p joins the latest kept point q with
/// q₁ ≥ p₁ − ω (ω the largest threshold ζ of all solutions) and |q_j − p_j| ≤
/// max(ζ(p), ζ(q)) for every j, which then takes the smaller enumeration index of the
/// two; otherwise p is kept. Each kept point returns with the basis of the smallest
/// enumeration index that joined it.
///
/// The candidates q are found as in `basis::distinct_points`: a key κ(y) = Σ c_j y_j
/// (weights c_j ∈ [1, 2)) moves by at most C·ζ between two points within ζ of each other
/// (C = Σ c_j), plus the rounding of the two sums, so only kept points q whose keys lie
/// within radius(p) + radius(q) of κ(p) can match. Points are grouped by the binary
/// exponent of their radius and each group is searched with its own largest radius.
/// (Pruning by the first coordinate alone, as before, fails: most basic solutions are 0
/// there, so nearly every kept point was compared, O(s²·2k): over 220 s of
/// `check --engine float` at k = 50. One window for all, with the largest radius of all,
/// still took 78 s there: a few huge, ill-conditioned solutions widened every search.)
/// The windows only prune; the tests above decide, so the result is that of the plain
/// scan. O(s log s) for the sorts, O(s · (g log s + w · 2k)) for the scan, for s
/// solutions, g groups (≤ the exponent range, about 60 for real data) and w points whose
/// keys fall in the windows (O(1) for generic data).
pub(super) fn merge_with_bases(
    solutions: &[basis::BasicSolution],
    eps: f64,
) -> Vec<(Vec<usize>, Vec<f64>)> {
    let mut order: Vec<usize> = (0..solutions.len()).collect();
    order.sort_by(|&a, &b| lexicographic(&solutions[a].y, &solutions[b].y));
    let window = solutions
        .iter()
        .map(|s| zero_threshold(&s.y, eps))
        .fold(0.0, f64::max);
    let n = solutions.first().map_or(0, |s| s.y.len());
    // Weights 1 + frac(j · golden ratio): distinct, so generic distinct points rarely
    // share a key, and all in [1, 2), so C ≤ 2n. O(n).
    let weights: Vec<f64> = (0..n)
        .map(|j| 1.0 + (j as f64 * 0.618_033_988_749_895).fract())
        .collect();
    let weight_sum: f64 = weights.iter().sum();
    // Rounding bound of an n-term sum: γ_n = n·u/(1 − n·u) ≤ 2n·u, doubled for margin.
    let gamma = 4.0 * n as f64 * f64::EPSILON;
    // Per position in `order`, O(s · n): the key and the radius C·ζ(p) + γ·Σ|c_j p_j|;
    // p, q within max(ζp, ζq) of each other have |κ(p) − κ(q)| ≤ radius(p) + radius(q).
    let keyed: Vec<(f64, f64)> = order
        .iter()
        .map(|&idx| {
            let p = &solutions[idx].y;
            let key: f64 = p.iter().zip(&weights).map(|(y, c)| y * c).sum();
            let size: f64 = p.iter().zip(&weights).map(|(y, c)| (y * c).abs()).sum();
            (key, weight_sum * zero_threshold(p, eps) + gamma * size)
        })
        .collect();
    // Positions grouped by the binary exponent of their radius (one group for non-finite
    // keys or radii, always scanned whole), each group sorted by key with its largest
    // radius: a few huge, ill-conditioned solutions then widen only their own group's
    // window, not every search. O(s log s).
    let group_of = |(key, radius): (f64, f64)| -> i64 {
        if !(key.is_finite() && radius.is_finite()) {
            i64::MAX
        } else if radius > 0.0 {
            radius.log2().floor() as i64
        } else {
            i64::MIN
        }
    };
    let mut grouped: std::collections::BTreeMap<i64, Vec<usize>> = Default::default();
    for (pos, &kr) in keyed.iter().enumerate() {
        grouped.entry(group_of(kr)).or_default().push(pos);
    }
    // (largest radius, positions by key, their keys)
    let groups: Vec<(f64, Vec<usize>, Vec<f64>)> = grouped
        .into_iter()
        .map(|(g, mut members)| {
            members.sort_by(|&a, &b| keyed[a].0.total_cmp(&keyed[b].0));
            let largest = if g == i64::MAX {
                f64::INFINITY
            } else {
                members.iter().map(|&i| keyed[i].1).fold(0.0, f64::max)
            };
            let keys = members.iter().map(|&i| keyed[i].0).collect();
            (largest, members, keys)
        })
        .collect();
    // Per position: its slot in `kept` if it was kept. Slots grow with the position, so
    // the latest kept match is the one at the largest position.
    let mut slot_of: Vec<Option<usize>> = vec![None; order.len()];
    // (value, smallest enumeration index of the cluster)
    let mut kept: Vec<(&[f64], usize)> = Vec::new();
    for (pos, &idx) in order.iter().enumerate() {
        let p = &solutions[idx].y;
        let first = p.first().copied().unwrap_or(0.0);
        let zeta_p = zero_threshold(p, eps);
        let (key, radius) = keyed[pos];
        let candidates = groups.iter().flat_map(|(largest, members, keys)| {
            let reach = radius + largest;
            // An overflowing key (|y| near f64::MAX) prunes nothing: compare with all.
            let (lo, hi) = if key.is_finite() && reach.is_finite() {
                (
                    keys.partition_point(|&x| x < key - reach),
                    keys.partition_point(|&x| x <= key + reach),
                )
            } else {
                (0, members.len())
            };
            &members[lo..hi]
        });
        let hit = candidates
            .filter_map(|&q_pos| slot_of[q_pos].map(|slot| (q_pos, slot)))
            .filter(|&(_, slot)| {
                let q = kept[slot].0;
                // Lexicographic order makes q₁ non-decreasing along `kept` (no −0 or NaN
                // reaches here), so this is the old reverse scan's stopping rule.
                q.first().copied().unwrap_or(0.0) >= first - window && {
                    let zeta = zeta_p.max(zero_threshold(q, eps));
                    q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
                }
            })
            .max_by_key(|&(q_pos, _)| q_pos)
            .map(|(_, slot)| slot);
        match hit {
            Some(slot) => kept[slot].1 = kept[slot].1.min(idx),
            None => {
                slot_of[pos] = Some(kept.len());
                kept.push((p, idx));
            }
        }
    }
    kept.into_iter()
        .map(|(y, idx)| (solutions[idx].basis.clone(), y.to_vec()))
        .collect()
}

/// The distinct basic solutions at every wrench vertex, ordered by wrench vertex and then
/// lexicographically by value. O(r · C(2k, 3)).
pub fn vertices(
    g: &FloatGrasp,
    wrench_vertices: &[[f64; 3]],
    tol: &Tolerances,
) -> Result<Vec<FloatVertex>, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let mut out = Vec::new();
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let (prep, rank) = match prepare_balanced(g, w, eps) {
            Ok(x) => x,
            Err(FloatError::Unbalanced) => {
                return Err(SignoffError::Unbalanced {
                    wrench_vertex: r,
                    rank: 2,
                })
            }
            Err(e) => return Err(e.into()),
        };
        for (basis, y_hat) in distinct_with_bases(&prep, rank, eps) {
            let y = prep.to_user_units(&y_hat);
            if !y.iter().all(|v| v.is_finite()) {
                return Err(FloatError::NonFinite(format!(
                    "a vertex at wrench vertex {} overflows f64",
                    r + 1
                ))
                .into());
            }
            out.push(FloatVertex {
                wrench_vertex: r,
                basis,
                y,
            });
        }
    }
    if out.is_empty() {
        // A balanced wrench always has a basic solution; an empty list means every basis
        // failed the residual test (hopeless conditioning).
        return Err(FloatError::InvalidInput(
            "no basic solution passed the residual test: the grasp is too ill-conditioned for f64"
                .into(),
        )
        .into());
    }
    Ok(out)
}
