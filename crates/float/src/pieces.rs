//! The pieces U ∩ K̄_X of P̄ and their faces (docs/math.md facts 3 and 5).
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

/// Sign masks of a vector over `+ - 0` or of a point: bit j of `plus` (`minus`) is set
/// iff entry j is positive (negative). ⌈2k/64⌉ words each, so the conformity and support
/// tests below cost O(2k/64) instead of O(2k) per point (one word for k ≤ 32).
#[derive(Clone)]
struct SignMask {
    plus: Vec<u64>,
    minus: Vec<u64>,
}

impl SignMask {
    fn empty(n: usize) -> Self {
        let words = n.div_ceil(64);
        SignMask {
            plus: vec![0; words],
            minus: vec![0; words],
        }
    }

    /// O(2k).
    fn of_point(y: &[f64]) -> Self {
        let mut m = SignMask::empty(y.len());
        for (j, &v) in y.iter().enumerate() {
            if v > 0.0 {
                m.plus[j / 64] |= 1 << (j % 64);
            } else if v < 0.0 {
                m.minus[j / 64] |= 1 << (j % 64);
            }
        }
        m
    }

    /// O(2k).
    fn of_signs(signs: &[u8]) -> Self {
        let mut m = SignMask::empty(signs.len());
        for (j, &c) in signs.iter().enumerate() {
            match c {
                b'+' => m.plus[j / 64] |= 1 << (j % 64),
                b'-' => m.minus[j / 64] |= 1 << (j % 64),
                _ => {}
            }
        }
        m
    }

    /// The point lies in the closed face of the orthant `self` (same test as
    /// [`conforms`]): its positive entries are `+` there, its negative ones `-`. O(2k/64).
    fn admits(&self, point: &SignMask) -> bool {
        (0..self.plus.len())
            .all(|w| point.plus[w] & !self.plus[w] == 0 && point.minus[w] & !self.minus[w] == 0)
    }

    /// Bits of the nonzero entries. O(2k/64).
    fn or_support_into(&self, support: &mut [u64]) {
        for (s, (p, m)) in support.iter_mut().zip(self.plus.iter().zip(&self.minus)) {
            *s |= p | m;
        }
    }
}

fn bit(mask: &[u64], j: usize) -> bool {
    mask[j / 64] >> (j % 64) & 1 == 1
}

/// Sign vector of the relative interior of the hull of some points conforming to
/// `orthant`, from the union of their supports: `0` where every point is zero. O(2k).
fn support_signs(orthant: &[u8], support: &[u64]) -> String {
    (0..orthant.len())
        .map(|j| {
            if bit(support, j) {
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

/// Builds the maximal pieces from the topes and the snapped vertices (each distinct
/// vertex once; pieces refer to it by index). For t topes, V vertices, n = 2k
/// coordinates and W = ⌈n/64⌉ words:
/// - sign masks of the vertices, O(V · n), once;
/// - relative interiors, O(t · (n + V · W)): one mask test per (tope, vertex);
/// - maximality, O(c² · n) for c distinct candidate sign vectors (c ≤ t);
/// - per piece, O(n + V · W) for its vertex indices, O(n · (V_X · W + n³)) for its facets
///   (V_X its vertices, n³ the worst case of one rank test).
pub(crate) fn build(cols: &[V3], vertices: &[Vec<f64>], topes: &[String], eps: f64) -> PieceSet {
    let n = cols.len();
    let masks: Vec<SignMask> = vertices.iter().map(|v| SignMask::of_point(v)).collect();
    let mut interior_quadrants = 0;
    let mut candidates = BTreeSet::new();
    let mut support = vec![0u64; n.div_ceil(64)];
    for tope in topes {
        let x = tope.as_bytes();
        let orthant = SignMask::of_signs(x);
        support.iter_mut().for_each(|w| *w = 0);
        let mut any = false;
        for m in masks.iter().filter(|m| orthant.admits(m)) {
            any = true;
            m.or_support_into(&mut support);
        }
        if !any {
            continue; // U misses this closed orthant.
        }
        let s = support_signs(x, &support);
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
        .map(|s| describe_piece(cols, &masks, s, eps))
        .collect();
    PieceSet {
        pieces,
        interior_quadrants,
    }
}

/// Vertex indices, dimension and facets of the piece U ∩ K̄_s, from the vertices' sign
/// masks. O(n + V · W) for the indices, O(n · (V_X · W + n³)) for the facets.
fn describe_piece(cols: &[V3], masks: &[SignMask], signs: &str, eps: f64) -> Piece {
    let s = signs.as_bytes();
    let orthant = SignMask::of_signs(s);
    let vertex_ids: Vec<usize> = (0..masks.len())
        .filter(|&i| orthant.admits(&masks[i]))
        .collect();
    let dimension = flat_dimension(cols, s, eps);
    let words = s.len().div_ceil(64);
    let facets = (0..s.len())
        .filter(|&j| s[j] != b'0')
        .filter(|&j| {
            // The face on y_j = 0 is the hull of the piece's vertices with y_j = 0.
            let mut face_support = vec![0u64; words];
            let mut nonempty = false;
            for &i in &vertex_ids {
                let m = &masks[i];
                if !bit(&m.plus, j) && !bit(&m.minus, j) {
                    nonempty = true;
                    m.or_support_into(&mut face_support);
                }
            }
            // An empty face (dimension −1) is not counted, even for a point piece.
            nonempty
                && flat_dimension(cols, support_signs(s, &face_support).as_bytes(), eps) + 1
                    == dimension
        })
        .collect();
    Piece {
        signs: signs.to_string(),
        dimension,
        facets,
        vertex_ids,
    }
}
