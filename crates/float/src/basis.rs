//! Rank, balance and the basic solutions of Ḡ y = −w (MATH.md fact 3), in engine units.
//!
//! A basic solution picks r = rank(Ḡ) independent columns B, solves Ĝ_B ŷ_B = −ŵ and puts
//! zeros elsewhere. r is 3 except when all contacts coincide (then r = 2: the columns
//! (v, p × v) all lie in one plane). The 2 × 2 and 3 × 3 solves are closed formulas in
//! cross products (Cramer's rule) on unit columns whose determinant passed |det| > ε, so
//! they are well conditioned up to 1/ε.

use crate::prepare::Prepared;
use crate::vec3::{column_rank, cross, det3, dot, norm, scale, unit, V3};
use crate::FloatError;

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
fn zero_threshold(y: &[f64], eps: f64) -> f64 {
    eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()))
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
/// by at most ε · max(1, |a|∞, |b|∞) in every coordinate. Sorted by the first
/// coordinate, a point can only equal kept points whose first coordinate is within the
/// largest such threshold, a suffix of the kept list, so this is O(s log s + s · w) for
/// s solutions and w points in such a window.
pub(crate) fn distinct_points(solutions: &[BasicSolution], eps: f64) -> Vec<Vec<f64>> {
    let mut points: Vec<&Vec<f64>> = solutions.iter().map(|s| &s.y).collect();
    points.sort_by(|a, b| lexicographic(a, b));
    let window = points
        .iter()
        .map(|p| zero_threshold(p, eps))
        .fold(0.0, f64::max);
    let mut kept: Vec<Vec<f64>> = Vec::new();
    for p in points {
        let first = p.first().copied().unwrap_or(0.0);
        let zeta_p = zero_threshold(p, eps);
        let duplicate = kept
            .iter()
            .rev()
            .take_while(|q| q.first().copied().unwrap_or(0.0) >= first - window)
            .any(|q| {
                let zeta = zeta_p.max(zero_threshold(q, eps));
                q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
            });
        if !duplicate {
            kept.push(p.clone());
        }
    }
    kept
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
