//! Rank, balance and the basic solutions of Ḡ y = −w (docs/math.md fact 3), in engine units.
//!
//! A basic solution picks r = rank(Ḡ) independent columns B, solves Ĝ_B ŷ_B = −ŵ and puts
//! zeros elsewhere. r is 3 except when all contacts coincide (then r = 2: the columns
//! (v, p × v) all lie in one plane). The 2 × 2 and 3 × 3 solves are closed formulas in
//! cross products (Cramer's rule) on unit columns whose determinant passed |det| > ε, so
//! they are well conditioned up to 1/ε.

use crate::prepare::Prepared;
use crate::vec3::{column_rank, cross, det3, dot, norm, scale, unit, V3};
use crate::FloatError;
use std::collections::BTreeSet;

/// One basis B and its solution ŷ (engine units, length 2k, zero off B).
#[derive(Clone, Debug)]
pub(crate) struct BasicSolution {
    pub basis: Vec<usize>,
    pub y: Vec<f64>,
}

/// rank(Ḡ) by the crate's independence tests (see [`column_rank`]); 2 or 3 for a valid
/// grasp, because t_i and n_i of one contact are never parallel.
pub(crate) fn rank(prep: &Prepared, eps: f64) -> usize {
    column_rank(&prep.cols, eps)
}

/// For r = 2, −w must lie in the column plane of Ḡ, or U is empty. The plane is spanned
/// by the best-conditioned pair; its unit normal a gives the distance |a · ŵ|. O(k²).
pub(crate) fn check_balanced(prep: &Prepared, rank: usize, eps: f64) -> Result<(), FloatError> {
    if rank >= 3 {
        return Ok(());
    }
    let n = prep.cols.len();
    let best_normal = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .map(|(i, j)| cross(prep.cols[i], prep.cols[j]))
        .max_by(|a, b| norm(*a).total_cmp(&norm(*b)))
        .and_then(unit);
    match best_normal {
        Some(a) if dot(a, prep.wrench).abs() <= eps => Ok(()),
        _ => Err(FloatError::Unbalanced),
    }
}

/// Ĝ_B ŷ_B = −ŵ for three columns by Cramer's rule; `None` if |det| ≤ ε.
fn solve_triple(a: V3, b: V3, c: V3, w: V3, eps: f64) -> Option<[f64; 3]> {
    let d = det3(a, b, c);
    if d.abs() <= eps {
        return None;
    }
    let rhs = scale(w, -1.0);
    Some([
        det3(rhs, b, c) / d,
        det3(a, rhs, c) / d,
        det3(a, b, rhs) / d,
    ])
}

/// Ĝ_B ŷ_B = −ŵ for two columns, solved in their plane (least squares: the component of
/// ŵ along the plane's normal is ignored and checked afterwards by the residual).
/// With m = a × b: ŷ_a = ((−ŵ) × b)·m / |m|², ŷ_b = (a × (−ŵ))·m / |m|².
fn solve_pair(a: V3, b: V3, w: V3, eps: f64) -> Option<[f64; 2]> {
    let m = cross(a, b);
    let mm = dot(m, m);
    if mm.sqrt() <= eps {
        return None;
    }
    let rhs = scale(w, -1.0);
    Some([dot(cross(rhs, b), m) / mm, dot(cross(a, rhs), m) / mm])
}

/// |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, Σ|ŷ_j|): the solution really solves the full system.
fn residual_ok(prep: &Prepared, basis: &[usize], y_b: &[f64], eps: f64) -> bool {
    let mut r = prep.wrench;
    for (&j, &y) in basis.iter().zip(y_b) {
        for (ri, gi) in r.iter_mut().zip(prep.cols[j]) {
            *ri += y * gi;
        }
    }
    let size: f64 = y_b.iter().map(|y| y.abs()).sum();
    norm(r) <= eps * size.max(1.0) && y_b.iter().all(|y| y.is_finite())
}

fn embed(n: usize, basis: &[usize], y_b: &[f64]) -> Vec<f64> {
    let mut y = vec![0.0; n];
    for (&j, &v) in basis.iter().zip(y_b) {
        y[j] = v;
    }
    y
}

/// The zero threshold of one solution: ζ(ŷ) = ε · max(1, |ŷ|∞). Its rounding errors
/// scale with its own size, not with that of other (possibly huge, ill-conditioned)
/// vertices.
pub(crate) fn zero_threshold(y: &[f64], eps: f64) -> f64 {
    eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()))
}

/// Whether two solutions are one vertex: within ε · max(1, |p|∞, |q|∞) in every coordinate.
pub(crate) fn same_point(p: &[f64], q: &[f64], eps: f64) -> bool {
    let zeta = zero_threshold(p, eps).max(zero_threshold(q, eps));
    q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
}

/// Every basis B of size `rank` with an accepted solution, in lexicographic order of B,
/// with entries |ŷ_j| ≤ ζ(ŷ) set to exactly 0. O(C(2k, r)) solves of O(1) each.
pub(crate) fn basic_solutions(prep: &Prepared, rank: usize, eps: f64) -> Vec<BasicSolution> {
    let n = prep.cols.len();
    let g = &prep.cols;
    let w = prep.wrench;
    let mut list = Vec::new();
    let mut accept = |basis: Vec<usize>, y_b: &[f64]| {
        if residual_ok(prep, &basis, y_b, eps) {
            let mut y = embed(n, &basis, y_b);
            let zeta = zero_threshold(&y, eps);
            for v in &mut y {
                if v.abs() <= zeta {
                    *v = 0.0;
                }
            }
            list.push(BasicSolution { basis, y });
        }
    };
    for i in 0..n {
        for j in i + 1..n {
            if rank == 2 {
                if let Some(y_b) = solve_pair(g[i], g[j], w, eps) {
                    accept(vec![i, j], &y_b);
                }
                continue;
            }
            for l in j + 1..n {
                if let Some(y_b) = solve_triple(g[i], g[j], g[l], w, eps) {
                    accept(vec![i, j, l], &y_b);
                }
            }
        }
    }
    list
}

/// The distinct points among the solutions: a and b are the same vertex iff they differ
/// by at most ε · max(1, |a|∞, |b|∞) in every coordinate. Points are taken in
/// lexicographic order and a point is kept iff it equals no point kept before it, so each
/// vertex is represented by the first of its basic solutions in that order.
///
/// Finding the kept points a point may equal: a key κ(y) = Σ c_j y_j (fixed weights
/// c_j ∈ [1, 2)) moves by at most C · ζ between two equal points (C = Σ c_j, ζ their
/// threshold), plus the rounding of the two sums, so only points whose keys lie within a
/// radius of κ(p) are compared. (Sorting by the first coordinate alone, as before, fails
/// here: most basic solutions are 0 there, so the window held nearly every point and the
/// step was O(s²·2k), more than half the float `bound` at k = 20.) The radius only
/// prunes, the full test decides, so the result is the same as comparing all pairs.
/// O(s log s) for the sort, then [`Distinct`]'s cost per point.
pub(crate) fn distinct_points(solutions: &[BasicSolution], eps: f64) -> Vec<Vec<f64>> {
    let mut points: Vec<&[f64]> = solutions.iter().map(|s| s.y.as_slice()).collect();
    points.sort_by(|a, b| lexicographic(a, b));
    let mut distinct = Distinct::new(points.first().map_or(0, |p| p.len()), eps);
    for p in points {
        distinct.offer(p);
    }
    distinct.into_kept()
}

/// The points kept so far when points (all of length n) are offered one by one and a point
/// is kept iff it equals no point kept before it (equal: within ε · max(1, |a|∞, |b|∞) in
/// every coordinate).
///
/// The key κ of [`distinct_points`] finds the kept points a point may equal: two equal
/// points p, q have |κ(p) − κ(q)| ≤ r(p) + r(q), with r(p) = C·ζ(p) + γ·Σ|c_j p_j| (C·max(ζp,
/// ζq) ≤ the sum; γ bounds the rounding of the two sums, doubled for margin). The kept
/// points are held by the binary exponent of their radius, four exponents a class, each
/// class in a map by key, so a point p searches, per class e (biased exponents 4e … 4e + 3,
/// radii below 2^(4(e+1)−1023)), the keys within r(p) + 2^(4(e+1)−1023) of κ(p) (widened by
/// 1/64 against the rounding of that bound). A global largest radius instead (as before)
/// let one huge, ill-conditioned basic solution widen every window to nearly every point:
/// O(s²) in 3-D. The window only prunes, the full test decides, so the result is that of
/// comparing all pairs (tested against it). Points whose key or radius overflows are
/// compared with every kept point, and every point with them. O(E log V + w · n) per point
/// for V kept points, E radius classes in use and w kept points in a window (O(1) for
/// generic data); memory O(V · n).
pub(crate) struct Distinct {
    eps: f64,
    /// c_j = 1 + frac(j · golden ratio): distinct, so generic distinct points rarely share
    /// a key, and all in [1, 2), so C ≤ 2n.
    weights: Vec<f64>,
    weight_sum: f64,
    /// Rounding bound of an n-term sum: γ_n = n·u/(1 − n·u) ≤ 2n·u, doubled for margin.
    gamma: f64,
    /// Per radius class: the kept points as (key, index into `kept`), in total order.
    classes: Vec<(u64, BTreeSet<(Key, usize)>)>,
    /// Kept points whose key or radius overflows.
    unbounded: Vec<usize>,
    kept: Vec<Vec<f64>>,
}

impl Distinct {
    pub(crate) fn new(n: usize, eps: f64) -> Self {
        let weights: Vec<f64> = (0..n)
            .map(|j| 1.0 + (j as f64 * 0.618_033_988_749_895).fract())
            .collect();
        Distinct {
            eps,
            weight_sum: weights.iter().sum(),
            weights,
            gamma: 4.0 * n as f64 * f64::EPSILON,
            classes: Vec::new(),
            unbounded: Vec::new(),
            kept: Vec::new(),
        }
    }

    /// Keeps a copy of `p` iff it equals no point kept so far; whether it did.
    pub(crate) fn offer(&mut self, p: &[f64]) -> bool {
        let eps = self.eps;
        let key: f64 = p.iter().zip(&self.weights).map(|(y, c)| y * c).sum();
        let size: f64 = p
            .iter()
            .zip(&self.weights)
            .map(|(y, c)| (y * c).abs())
            .sum();
        let radius = self.weight_sum * zero_threshold(p, eps) + self.gamma * size;
        let finite = key.is_finite() && radius.is_finite();
        let kept = &self.kept;
        let equal = |q: usize| same_point(p, &kept[q], eps);
        if self.unbounded.iter().any(|&q| equal(q)) {
            return false;
        }
        for (e, map) in &self.classes {
            // 2^(4(e+1)−1023), above every radius of class e (infinite past the largest).
            let above = if 4 * (*e + 1) < 0x7ff {
                f64::from_bits((4 * (e + 1)) << 52)
            } else {
                f64::INFINITY
            };
            let reach = (radius + above) * (1.0 + 1.0 / 64.0);
            let duplicate = if finite && reach.is_finite() {
                let window = (Key(key - reach), 0)..=(Key(key + reach), usize::MAX);
                map.range(window).any(|&(_, q)| equal(q))
            } else {
                map.iter().any(|&(_, q)| equal(q))
            };
            if duplicate {
                return false;
            }
        }
        let at = self.kept.len();
        self.kept.push(p.to_vec());
        if finite {
            // Four binary exponents a class (radius > 0: the sign bit is clear).
            let e = (radius.to_bits() >> 52) / 4;
            let class = match self.classes.iter().position(|(x, _)| *x == e) {
                Some(c) => c,
                None => {
                    self.classes.push((e, BTreeSet::new()));
                    self.classes.len() - 1
                }
            };
            self.classes[class].1.insert((Key(key), at));
        } else {
            self.unbounded.push(at);
        }
        true
    }

    /// The kept points, in the order they were offered.
    pub(crate) fn into_kept(self) -> Vec<Vec<f64>> {
        self.kept
    }
}

/// An f64 ordered by `total_cmp`, as a map key.
#[derive(Clone, Copy, Debug)]
struct Key(f64);

impl PartialEq for Key {
    fn eq(&self, o: &Self) -> bool {
        self.0.total_cmp(&o.0).is_eq()
    }
}
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Key {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// Lexicographic order of vectors by value (no NaN reaches here: inputs are checked).
pub(crate) fn lexicographic(a: &[f64], b: &[f64]) -> std::cmp::Ordering {
    for (x, y) in a.iter().zip(b) {
        match x.total_cmp(y) {
            std::cmp::Ordering::Equal => continue,
            other => return other,
        }
    }
    a.len().cmp(&b.len())
}

/// The vertices sorted lexicographically by value, and each one's position in that order
/// (by its index in `vertices`): one O(V log V · n) sort, after which a piece's vertex list
/// is its members' positions sorted — the order of sorting copies of its vertices by value
/// (distinct vertices are never bit-identical). Each vertex is moved, not copied.
pub(crate) fn sorted_with_ranks(mut vertices: Vec<Vec<f64>>) -> (Vec<Vec<f64>>, Vec<usize>) {
    let mut order: Vec<usize> = (0..vertices.len()).collect();
    order.sort_by(|&a, &b| lexicographic(&vertices[a], &vertices[b]));
    let mut rank_of = vec![0usize; order.len()];
    for (rank, &i) in order.iter().enumerate() {
        rank_of[i] = rank;
    }
    let sorted = order
        .iter()
        .map(|&i| std::mem::take(&mut vertices[i]))
        .collect();
    (sorted, rank_of)
}

/// A piece's members (indices into the unsorted vertices) as positions in the sorted list,
/// increasing.
pub(crate) fn ranked_members(ids: &[usize], rank_of: &[usize]) -> Vec<usize> {
    let mut members: Vec<usize> = ids.iter().map(|&i| rank_of[i]).collect();
    members.sort_unstable();
    members
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule of [`distinct_points`] by the plain route: lexicographic order, each point
    /// compared with every point kept before it. O(s² · n).
    fn distinct_points_all_pairs(solutions: &[BasicSolution], eps: f64) -> Vec<Vec<f64>> {
        let mut points: Vec<&Vec<f64>> = solutions.iter().map(|s| &s.y).collect();
        points.sort_by(|a, b| lexicographic(a, b));
        let mut kept: Vec<Vec<f64>> = Vec::new();
        for p in points {
            let duplicate = kept.iter().any(|q| {
                let zeta = zero_threshold(p, eps).max(zero_threshold(q, eps));
                q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
            });
            if !duplicate {
                kept.push(p.clone());
            }
        }
        kept
    }

    /// Sparse points (three nonzeros of n, as basic solutions are), most sharing a zero
    /// first coordinate, with near-copies inside and just outside the tolerance, some
    /// huge (a large threshold) and some tiny; the key-window search must keep exactly
    /// the points the all-pairs scan keeps, bit for bit.
    #[test]
    fn key_window_keeps_the_same_points_as_all_pairs() {
        let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
        let mut next = move || {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for &eps in &[0.0, 1e-9, 1e-3] {
            let n = 12;
            let mut solutions = Vec::new();
            for _ in 0..400 {
                let mut y = vec![0.0; n];
                for _ in 0..3 {
                    let j = (next() * n as f64) as usize % n;
                    let scale = [1e-6, 1.0, 1e6][(next() * 3.0) as usize % 3];
                    y[j] = (next() - 0.5) * scale;
                }
                let copies = (next() * 3.0) as usize;
                for _ in 0..copies {
                    let mut z = y.clone();
                    let jitter = [0.5, 0.99, 1.01, 2.0][(next() * 4.0) as usize % 4];
                    let j = (next() * n as f64) as usize % n;
                    if z[j] != 0.0 {
                        z[j] += jitter * zero_threshold(&y, eps);
                    }
                    solutions.push(BasicSolution {
                        basis: vec![],
                        y: z,
                    });
                }
                solutions.push(BasicSolution { basis: vec![], y });
            }
            let fast = distinct_points(&solutions, eps);
            let plain = distinct_points_all_pairs(&solutions, eps);
            // A test that could fail: near-copies exist, so some points must merge.
            assert!(plain.len() < solutions.len(), "eps = {eps}");
            assert_eq!(fast.len(), plain.len(), "eps = {eps}");
            for (a, b) in fast.iter().zip(&plain) {
                let bits = |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(a), bits(b), "eps = {eps}");
            }
        }
    }
}
