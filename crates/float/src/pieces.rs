//! The pieces U ∩ K̄_X of P̄ and their faces (MATH.md facts 3 and 5).
//!
//! Input: the distinct vertices of P̄ in engine units, already snapped (entries judged
//! zero are exactly 0), so every sign decision below is exact on those values.
//!
//! For a tope X, Q_X = U ∩ K̄_X is bounded, and its vertices are the vertices of P̄ that
//! conform to X. The sign vector s of its relative interior is X_j where some vertex is
//! nonzero, `0` elsewhere; Q_X is then U ∩ K̄_s, and its affine hull is
//! U ∩ {y_j = 0 : s_j = 0}, of dimension |supp s| − rank(Ĝ_supp s). The same formula
//! gives the dimension of a face {y_j = 0} from the support of that face's vertices.

use crate::vec3::{column_rank, V3};
use std::collections::BTreeSet;

/// One maximal piece: its relative-interior signs, dimension, facet coordinates and the
/// indices of its vertices in the vertex list it was built from.
pub(crate) struct Piece {
    pub signs: String,
    pub dimension: usize,
    pub facets: Vec<usize>,
    pub vertex_ids: Vec<usize>,
}

/// The pieces (maximal, sorted by signs) and the number of topes whose open orthant U
/// meets.
pub(crate) struct PieceSet {
    pub pieces: Vec<Piece>,
    pub interior_quadrants: usize,
}

/// Does y lie in the closed face of the orthant given by s (`0` means y_j = 0)? O(2k).
pub(crate) fn conforms(y: &[f64], signs: &[u8]) -> bool {
    y.iter().zip(signs).all(|(&v, &s)| match s {
        b'+' => v >= 0.0,
        b'-' => v <= 0.0,
        _ => v == 0.0,
    })
}

/// Sign vector of the relative interior of conv(points), restricted to the signs of
/// `orthant` (the points conform to it): `0` where every point is zero. O(points × 2k).
fn support_signs(orthant: &[u8], points: &[&Vec<f64>]) -> String {
    (0..orthant.len())
        .map(|j| {
            if points.iter().any(|p| p[j] != 0.0) {
                orthant[j] as char
            } else {
                '0'
            }
        })
        .collect()
}

/// Affine dimension of U ∩ {y_j = 0 : s_j = 0} for a nonempty such set. O(n³) worst case.
fn flat_dimension(cols: &[V3], signs: &[u8], eps: f64) -> usize {
    let support: Vec<V3> = cols
        .iter()
        .zip(signs)
        .filter(|(_, &s)| s != b'0')
        .map(|(&g, _)| g)
        .collect();
    support.len() - column_rank(&support, eps)
}

/// s ≤ t: every nonzero entry of s equals the entry of t (the piece of s is a face of t's).
fn is_face_of(s: &[u8], t: &[u8]) -> bool {
    s.iter().zip(t).all(|(&a, &b)| a == b'0' || a == b)
}

/// Builds the maximal pieces from the topes and the snapped vertices.
/// O(topes × vertices × 2k) for the relative interiors, O(pieces² × 2k) for maximality,
/// O(pieces × 2k × (vertices × 2k + k³)) for facets.
pub(crate) fn build(cols: &[V3], vertices: &[Vec<f64>], topes: &[String], eps: f64) -> PieceSet {
    let mut interior_quadrants = 0;
    let mut candidates = BTreeSet::new();
    for tope in topes {
        let x = tope.as_bytes();
        let inside: Vec<&Vec<f64>> = vertices.iter().filter(|v| conforms(v, x)).collect();
        if inside.is_empty() {
            continue; // U misses this closed orthant.
        }
        let s = support_signs(x, &inside);
        if !s.contains('0') {
            interior_quadrants += 1;
        }
        candidates.insert(s);
    }
    let maximal: Vec<&String> = candidates
        .iter()
        .filter(|s| {
            !candidates
                .iter()
                .any(|t| t != *s && is_face_of(s.as_bytes(), t.as_bytes()))
        })
        .collect();
    let pieces = maximal
        .into_iter()
        .map(|s| describe_piece(cols, vertices, s, eps))
        .collect();
    PieceSet {
        pieces,
        interior_quadrants,
    }
}

/// Vertices, dimension and facets of the piece U ∩ K̄_s.
fn describe_piece(cols: &[V3], vertices: &[Vec<f64>], signs: &str, eps: f64) -> Piece {
    let s = signs.as_bytes();
    let vertex_ids: Vec<usize> = (0..vertices.len())
        .filter(|&i| conforms(&vertices[i], s))
        .collect();
    let dimension = flat_dimension(cols, s, eps);
    let facets = (0..s.len())
        .filter(|&j| s[j] != b'0')
        .filter(|&j| {
            // The face on y_j = 0 is the hull of the piece's vertices with y_j = 0.
            let face: Vec<&Vec<f64>> = vertex_ids
                .iter()
                .map(|&i| &vertices[i])
                .filter(|v| v[j] == 0.0)
                .collect();
            // An empty face (dimension −1) is not counted, even for a point piece.
            !face.is_empty()
                && flat_dimension(cols, support_signs(s, &face).as_bytes(), eps) + 1 == dimension
        })
        .collect();
    Piece {
        signs: signs.to_string(),
        dimension,
        facets,
        vertex_ids,
    }
}
