//! One-to-one matching of the exact vertices (converted to f64) with the float ones.
//!
//! The distance of an exact vertex a to a float vertex b is the relative error
//! ‖a − b‖∞ / ‖a‖∞: each vertex is compared at its own size, so one huge,
//! ill-conditioned vertex does not make the errors of the others look small, and the
//! error does not change when the data are scaled (normals × 10¹², say, scale every α by
//! 10⁻¹²). Only the exact vertex 0 is measured against the size of the whole set
//! (max ‖a_i‖∞; absolute if every vertex is 0).
//!
//! The matching is a *bottleneck* assignment: among all bijections, one whose largest
//! distance is least, so the reported worst error is the error of the best pairing, not
//! an artefact of a greedy choice. Found by bisection on the threshold t with a
//! Hopcroft–Karp perfect-matching test on the pairs closer than t; the starting t is the
//! largest nearest-neighbour distance, which is a lower bound and usually the answer.

/// Relative error of float vertex `b` against exact vertex `a`; `scale` (the size of the
/// whole exact set) stands in for ‖a‖∞ when a = 0.
pub fn relative_error(a: &[f64], b: &[f64], scale: f64) -> f64 {
    let own = a.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
    let size = if own > 0.0 {
        own
    } else if scale > 0.0 {
        scale
    } else {
        1.0
    };
    let mut diff = 0.0_f64;
    for (x, y) in a.iter().zip(b) {
        let d = (x - y).abs();
        if d.is_nan() {
            return f64::INFINITY;
        }
        diff = diff.max(d);
    }
    diff / size
}

/// A bottleneck matching: `pairs[i]` is the float vertex matched to exact vertex i, and
/// `worst` the largest relative error over the pairs. `None` when the counts differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Matching {
    pub pairs: Vec<usize>,
    pub worst: f64,
    /// Exact vertex attaining `worst` (index into the exact list).
    pub worst_index: Option<usize>,
}

/// Matches `exact` to `float` one to one. O(n² · dim) per threshold test, O(log) tests.
#[allow(clippy::needless_range_loop)] // i, j index both lists and the distance
pub fn match_vertices(exact: &[Vec<f64>], float: &[Vec<f64>]) -> Option<Matching> {
    let n = exact.len();
    if n != float.len() {
        return None;
    }
    if n == 0 {
        return Some(Matching {
            pairs: Vec::new(),
            worst: 0.0,
            worst_index: None,
        });
    }
    let scale = exact.iter().flatten().fold(0.0_f64, |m, x| m.max(x.abs()));
    let dist = |i: usize, j: usize| relative_error(&exact[i], &float[j], scale);
    // Lower bound: every exact vertex needs some partner, and every float vertex too.
    let mut row_min = vec![f64::INFINITY; n];
    let mut col_min = vec![f64::INFINITY; n];
    let mut max_d: f64 = 0.0;
    for i in 0..n {
        for j in 0..n {
            let d = dist(i, j);
            row_min[i] = row_min[i].min(d);
            col_min[j] = col_min[j].min(d);
            max_d = max_d.max(d);
        }
    }
    let lo = row_min
        .iter()
        .chain(&col_min)
        .fold(0.0_f64, |m, &d| m.max(d));
    let try_at = |t: f64| -> Option<Vec<usize>> {
        let adj: Vec<Vec<usize>> = (0..n)
            .map(|i| (0..n).filter(|&j| dist(i, j) <= t).collect())
            .collect();
        perfect_matching(&adj, n)
    };
    let pairs = match try_at(lo) {
        Some(p) => p,
        None => {
            // Bisection between a failing and a succeeding threshold.
            let (mut bad, mut good) = (lo, max_d);
            let mut best = try_at(good)?;
            for _ in 0..60 {
                if good - bad <= 1e-3 * good.max(f64::MIN_POSITIVE) {
                    break;
                }
                let mid = 0.5 * (bad + good);
                match try_at(mid) {
                    Some(p) => {
                        good = mid;
                        best = p;
                    }
                    None => bad = mid,
                }
            }
            best
        }
    };
    let (worst_index, worst) = pairs
        .iter()
        .enumerate()
        .map(|(i, &j)| (i, dist(i, j)))
        .fold((None, 0.0_f64), |(wi, w), (i, d)| {
            if d > w || wi.is_none() {
                (Some(i), d.max(w))
            } else {
                (wi, w)
            }
        });
    Some(Matching {
        pairs,
        worst,
        worst_index,
    })
}

/// Hopcroft–Karp: a perfect matching of the left vertices 0..n into the right ones
/// (`adj[i]`: right neighbours of i), as `match_of_left`, or `None`.
fn perfect_matching(adj: &[Vec<usize>], n_right: usize) -> Option<Vec<usize>> {
    const NIL: usize = usize::MAX;
    let n = adj.len();
    if adj.iter().any(|a| a.is_empty()) {
        return None;
    }
    let mut left = vec![NIL; n];
    let mut right = vec![NIL; n_right];
    let mut dist = vec![0usize; n];
    loop {
        // BFS from free left vertices, layering by alternating paths.
        let mut queue = std::collections::VecDeque::new();
        for i in 0..n {
            if left[i] == NIL {
                dist[i] = 0;
                queue.push_back(i);
            } else {
                dist[i] = usize::MAX;
            }
        }
        let mut found = false;
        while let Some(i) = queue.pop_front() {
            for &j in &adj[i] {
                let k = right[j];
                if k == NIL {
                    found = true;
                } else if dist[k] == usize::MAX {
                    dist[k] = dist[i] + 1;
                    queue.push_back(k);
                }
            }
        }
        if !found {
            break;
        }
        // DFS along the layers (iterative, to bound the stack).
        for start in 0..n {
            if left[start] != NIL {
                continue;
            }
            let mut stack: Vec<(usize, usize)> = vec![(start, 0)];
            let mut path: Vec<(usize, usize)> = Vec::new();
            while let Some(&mut (i, ref mut next)) = stack.last_mut() {
                if *next >= adj[i].len() {
                    dist[i] = usize::MAX; // dead end
                    stack.pop();
                    path.pop();
                    continue;
                }
                let j = adj[i][*next];
                *next += 1;
                let k = right[j];
                if k == NIL {
                    path.push((i, j));
                    for &(a, b) in &path {
                        left[a] = b;
                        right[b] = a;
                    }
                    break;
                } else if dist[k] == dist[i] + 1 {
                    path.push((i, j));
                    stack.push((k, 0));
                }
            }
        }
    }
    left.iter().all(|&j| j != NIL).then_some(left)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_permuted_points() {
        let a = vec![vec![0.0, 1.0], vec![2.0, 0.0], vec![5.0, 5.0]];
        let b = vec![vec![5.0, 5.0 + 1e-9], vec![0.0, 1.0], vec![2.0, 0.0]];
        let m = match_vertices(&a, &b).unwrap();
        assert_eq!(m.pairs, vec![1, 2, 0]);
        assert!(m.worst > 0.0 && m.worst < 1e-9);
        assert_eq!(m.worst_index, Some(2));
        assert!(match_vertices(&a, &b[..2]).is_none());
    }

    #[test]
    fn bottleneck_beats_greedy() {
        // Greedy takes the closest pair a1–b0 (0.4) first and is left with a0–b1 (2.0);
        // the bottleneck pairing a0–b0, a1–b1 has worst 1.0.
        let a = vec![vec![0.0], vec![1.0]];
        let b = vec![vec![0.6], vec![2.0]];
        let m = match_vertices(&a, &b).unwrap();
        assert_eq!(m.pairs, vec![0, 1]);
        assert!((m.worst - 1.0).abs() < 1e-12, "{m:?}");
    }

    #[test]
    fn relative_error_is_per_vertex() {
        // |1e6 − (1e6 + 1)| / 1e6 = 1e-6, whatever the rest of the set.
        assert!((relative_error(&[1e6, 0.0], &[1e6 + 1.0, 0.0], 1e9) - 1e-6).abs() < 1e-15);
        // Scale-free: 1e-3 against 2e-3 is off by 100 %, as 1 against 2 is.
        assert_eq!(relative_error(&[1e-3], &[2e-3], 1.0), 1.0);
        assert_eq!(relative_error(&[1.0], &[2.0], 1.0), 1.0);
        // The exact vertex 0 is measured against the set's size.
        assert_eq!(relative_error(&[0.0, 0.0], &[0.0, 1e-3], 10.0), 1e-4);
        assert_eq!(relative_error(&[1.0], &[f64::NAN], 1.0), f64::INFINITY);
    }
}
