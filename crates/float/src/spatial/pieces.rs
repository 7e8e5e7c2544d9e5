//! The maximal pieces U ∩ K̄_X of P̄ in three dimensions (docs/math.md facts 3 and 5), from the
//! snapped engine-unit vertices and the topes: relative-interior signs, dimensions, facets and
//! vertex indices, and the count of interior quadrants.

use super::grasp::{subset_rank, Prepared3};
use super::V6;

/// A piece before its vertices are materialised: signs, dimension, facets, vertex indices.
pub(super) type RawPiece = (String, usize, Vec<usize>, Vec<usize>);

/// The pieces from the snapped engine-unit vertices (the planar `pieces::build` in R⁶;
/// every sign decision is exact on the snapped values). O(T · V · n) for the relative
/// interiors, O(c² · n) for maximality (c candidates), per piece O(n · (V_X · n + SVD)).
pub(super) fn pieces_prepared(
    prep: &Prepared3,
    vertices: &[Vec<f64>],
    topes: &[String],
    eps: f64,
) -> (usize, Vec<RawPiece>) {
    let n = prep.cols.len();
    let conforms = |y: &[f64], s: &[u8]| {
        y.iter().zip(s).all(|(&v, &c)| match c {
            b'+' => v >= 0.0,
            b'-' => v <= 0.0,
            _ => v == 0.0,
        })
    };
    let support_signs = |s: &[u8], ids: &[usize]| -> String {
        (0..n)
            .map(|j| {
                if ids.iter().any(|&i| vertices[i][j] != 0.0) {
                    s[j] as char
                } else {
                    '0'
                }
            })
            .collect()
    };
    let dimension = |s: &[u8]| -> usize {
        let cols: Vec<&V6> = (0..n)
            .filter(|&j| s[j] != b'0')
            .map(|j| &prep.cols[j])
            .collect();
        cols.len() - subset_rank(&cols, eps)
    };
    let mut interior = 0;
    let mut candidates = std::collections::BTreeSet::new();
    for tope in topes {
        let x = tope.as_bytes();
        let ids: Vec<usize> = (0..vertices.len())
            .filter(|&i| conforms(&vertices[i], x))
            .collect();
        if ids.is_empty() {
            continue;
        }
        let s = support_signs(x, &ids);
        if (0..n).all(|j| !prep.active[j] || s.as_bytes()[j] != b'0') {
            interior += 1;
        }
        candidates.insert(s);
    }
    let face_of = |s: &[u8], t: &[u8]| s.iter().zip(t).all(|(&a, &b)| a == b'0' || a == b);
    let pieces = candidates
        .iter()
        .filter(|s| {
            !candidates
                .iter()
                .any(|t| t != *s && face_of(s.as_bytes(), t.as_bytes()))
        })
        .map(|s| {
            let sb = s.as_bytes();
            let ids: Vec<usize> = (0..vertices.len())
                .filter(|&i| conforms(&vertices[i], sb))
                .collect();
            let dim = dimension(sb);
            let facets = (0..n)
                .filter(|&j| sb[j] != b'0')
                .filter(|&j| {
                    let face: Vec<usize> = ids
                        .iter()
                        .copied()
                        .filter(|&i| vertices[i][j] == 0.0)
                        .collect();
                    !face.is_empty() && dimension(support_signs(sb, &face).as_bytes()) + 1 == dim
                })
                .collect();
            (s.clone(), dim, facets, ids)
        })
        .collect();
    (interior, pieces)
}
