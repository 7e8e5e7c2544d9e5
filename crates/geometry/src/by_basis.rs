//! Pieces from basic solutions (MATH.md facts 3 and 5), the default route.
//!
//! For tope X the vertices of U ∩ K̄_X are the distinct basic solutions whose signs conform
//! to X; the relative interior has sign X_j where some vertex has y_j ≠ 0 and 0 elsewhere; the
//! face on y_j = 0 is the hull of the vertices with y_j = 0, and the affine hull of a face with
//! zero set Z is U ∩ {y_Z = 0}, so dimensions are 3-row ranks (`affine_hull_dimension`).
//!
//! Cost: signs are bit masks, so the conformance test of a vertex against a tope is
//! O(k/64) word operations: O(#topes · #vertices · k/64) in all, plus per piece O(k) masks
//! and ranks of 3 × 2k matrices.

use crate::basic::{basic_solutions, distinct_points};
use crate::bound::{affine_hull_dimension, TopePiece};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use polybound_exact::OrderedField;

/// A sign vector as two bit masks (positive coordinates, negative coordinates).
#[derive(Clone, Debug, PartialEq, Eq)]
struct Mask {
    pos: Vec<u64>,
    neg: Vec<u64>,
}

impl Mask {
    fn of(s: &SignVector) -> Mask {
        let words = s.len().div_ceil(64).max(1);
        let (mut pos, mut neg) = (vec![0u64; words], vec![0u64; words]);
        for (j, &v) in s.0.iter().enumerate() {
            match v {
                1 => pos[j / 64] |= 1 << (j % 64),
                -1 => neg[j / 64] |= 1 << (j % 64),
                _ => {}
            }
        }
        Mask { pos, neg }
    }

    /// Nonzero signs of `self` agree with tope `x` (which has no zeros).
    fn conforms_to(&self, x: &Mask) -> bool {
        self.pos.iter().zip(&x.neg).all(|(p, n)| p & n == 0)
            && self.neg.iter().zip(&x.pos).all(|(n, p)| n & p == 0)
    }

    fn support(&self) -> Vec<u64> {
        self.pos.iter().zip(&self.neg).map(|(p, n)| p | n).collect()
    }
}

fn bit(m: &[u64], j: usize) -> bool {
    m[j / 64] >> (j % 64) & 1 == 1
}

pub(crate) fn tope_pieces<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    topes: &[SignVector],
) -> Vec<(SignVector, TopePiece<F>)> {
    let vertices = distinct_points(&basic_solutions(g, w));
    let masks: Vec<Mask> = vertices
        .iter()
        .map(|v| Mask::of(&SignVector::of(v)))
        .collect();
    let supports: Vec<Vec<u64>> = masks.iter().map(Mask::support).collect();
    let n = g.dim();
    let mut out = Vec::new();
    for x in topes {
        let xm = Mask::of(x);
        let members: Vec<usize> = (0..vertices.len())
            .filter(|&i| masks[i].conforms_to(&xm))
            .collect();
        if members.is_empty() {
            continue; // U misses K̄_X: a nonempty bounded polytope has a vertex
        }
        // Coordinates that are nonzero at some member vertex.
        let mut union = vec![0u64; supports[0].len()];
        for &i in &members {
            for (u, s) in union.iter_mut().zip(&supports[i]) {
                *u |= s;
            }
        }
        let relint = SignVector(
            (0..n)
                .map(|j| if bit(&union, j) { x.0[j] } else { 0 })
                .collect(),
        );
        let dimension = affine_hull_dimension(g, &relint);
        let facets = if dimension == 0 {
            Vec::new()
        } else {
            (0..n)
                .filter(|&j| relint.0[j] != 0)
                .filter(|&j| {
                    // The face on y_j = 0: members with y_j = 0, and its zero set.
                    let mut face_union = vec![0u64; union.len()];
                    let mut any = false;
                    for &i in &members {
                        if !bit(&supports[i], j) {
                            any = true;
                            for (u, s) in face_union.iter_mut().zip(&supports[i]) {
                                *u |= s;
                            }
                        }
                    }
                    any && {
                        let face = SignVector(
                            (0..n)
                                .map(|c| if bit(&face_union, c) { 1 } else { 0 })
                                .collect(),
                        );
                        affine_hull_dimension(g, &face) + 1 == dimension
                    }
                })
                .collect()
        };
        let piece = TopePiece {
            signs: relint,
            dimension,
            facets,
            vertices: members.iter().map(|&i| vertices[i].clone()).collect(),
        };
        out.push((x.clone(), piece));
    }
    out
}
