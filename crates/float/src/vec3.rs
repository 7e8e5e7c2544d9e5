//! Small dense linear algebra on 3-vectors (columns of Ḡ live in wrench space R³).
//!
//! Everything here is O(1) except [`column_rank`], which is O(n³) in the worst case over
//! the n columns it is given (it stops at the first independent triple).

/// A vector of wrench space R³ (or of the arrangement's dual space, which is the same R³).
pub(crate) type V3 = [f64; 3];

pub(crate) fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// det[a b c] = a · (b × c).
pub(crate) fn det3(a: V3, b: V3, c: V3) -> f64 {
    dot(a, cross(b, c))
}

/// Euclidean length computed without intermediate overflow or underflow (scale by the
/// largest entry first), so that tiny or huge but finite data keep their direction.
pub(crate) fn norm(a: V3) -> f64 {
    let m = a[0].abs().max(a[1].abs()).max(a[2].abs());
    if m == 0.0 || !m.is_finite() {
        return m;
    }
    let b = scale(a, 1.0 / m);
    m * dot(b, b).sqrt()
}

/// `a / |a|`, or `None` for the zero vector.
pub(crate) fn unit(a: V3) -> Option<V3> {
    let n = norm(a);
    (n > 0.0 && n.is_finite()).then(|| scale(a, 1.0 / n))
}

/// Numerical rank of a set of **unit** columns, with the crate's tests: two columns are
/// independent iff |a × b| > eps, three iff |det| > eps. These are the same tests that
/// decide which pairs and triples are bases, so rank and bases never disagree.
/// An independent triple i < j < l always has an independent leading pair (i, j), since
/// |det[a b c]| ≤ |a × b| for unit c; so triples are only tried after such a pair.
/// O(n²) pairs and O(n³) triples in the worst case, early exit on success.
pub(crate) fn column_rank(cols: &[V3], eps: f64) -> usize {
    if cols.is_empty() {
        return 0;
    }
    let n = cols.len();
    let mut rank = 1;
    for i in 0..n {
        for j in i + 1..n {
            if norm(cross(cols[i], cols[j])) > eps {
                rank = 2;
                for c in cols.iter().skip(j + 1) {
                    if det3(cols[i], cols[j], *c).abs() > eps {
                        return 3;
                    }
                }
            }
        }
    }
    rank
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_survives_tiny_and_huge_entries() {
        assert_eq!(norm([3e-200, 4e-200, 0.0]), 5e-200);
        assert!((norm([3e200, 4e200, 0.0]) / 5e200 - 1.0).abs() < 1e-15);
    }

    #[test]
    fn rank_of_planar_and_spatial_sets() {
        let x = [1.0, 0.0, 0.0];
        let y = [0.0, 1.0, 0.0];
        let d = unit([1.0, 1.0, 0.0]).unwrap();
        let z = [0.0, 0.0, 1.0];
        assert_eq!(column_rank(&[], 1e-9), 0);
        assert_eq!(column_rank(&[x, x], 1e-9), 1);
        assert_eq!(column_rank(&[x, y, d], 1e-9), 2);
        // The only independent triple starts with a dependent pair (x, x).
        assert_eq!(column_rank(&[x, x, y, z], 1e-9), 3);
        assert_eq!(column_rank(&[x, d, y, z], 1e-9), 3);
    }
}
