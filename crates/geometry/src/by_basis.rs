//! Pieces from basic solutions (docs/math.md facts 3 and 5), the default route.
//!
//! For tope X the vertices of U ∩ K̄_X are the distinct basic solutions whose signs conform
//! to X; the relative interior has sign X_j where some vertex has y_j ≠ 0 and 0 elsewhere; the
//! face on y_j = 0 is the hull of the vertices with y_j = 0, and the affine hull of a face with
//! zero set Z is U ∩ {y_Z = 0}, so dimensions are W-row ranks (`affine_hull_dimension`).
//!
//! Cost: signs are bit masks, so the conformance test of a vertex against a tope is
//! O(k/64) word operations: O(#topes · #vertices · k/64) in all, plus per piece O(k) masks
//! and ranks of W × n matrices.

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

pub(crate) fn tope_pieces<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
    topes: &[SignVector],
) -> Vec<(SignVector, TopePiece<F>)> {
    let vertices = distinct_points(&basic_solutions(g, w));
    let index = VertexIndex::new(&vertices);
    let rank = g.rank();
    let mut out = Vec::new();
    for x in topes {
        let Some((members, d)) = index.describe(g, rank, x) else {
            continue; // U misses K̄_X: a nonempty bounded polytope has a vertex
        };
        let piece = TopePiece {
            signs: d.signs,
            dimension: d.dimension,
            facets: d.facets,
            vertices: members.iter().map(|&i| vertices[i].clone()).collect(),
        };
        out.push((x.clone(), piece));
    }
    out
}

/// A piece described without its vertex list: relative-interior signs, dimension, facets.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Description {
    pub signs: SignVector,
    pub dimension: usize,
    pub facets: Vec<usize>,
}

/// The sign masks of P̄'s distinct vertices, for conformance tests against topes.
#[derive(Clone, Debug)]
pub(crate) struct VertexIndex {
    masks: Vec<Mask>,
    supports: Vec<Vec<u64>>,
    /// Number of nonzero coordinates of each vertex.
    sizes: Vec<usize>,
    /// The nonzero coordinates of each vertex (at most rank(Ḡ) ≤ W of them).
    lists: Vec<Vec<usize>>,
}

impl VertexIndex {
    pub fn new<F: OrderedField>(vertices: &[Vec<F>]) -> Self {
        let masks: Vec<Mask> = vertices
            .iter()
            .map(|v| Mask::of(&SignVector::of(v)))
            .collect();
        let supports: Vec<Vec<u64>> = masks.iter().map(Mask::support).collect();
        let sizes = supports
            .iter()
            .map(|s| s.iter().map(|w| w.count_ones() as usize).sum())
            .collect();
        let lists = vertices
            .iter()
            .map(|v| (0..v.len()).filter(|&j| !v[j].is_zero()).collect())
            .collect();
        VertexIndex {
            masks,
            supports,
            sizes,
            lists,
        }
    }

    /// Indices of the vertices in the closed orthant of tope `x` (the vertices of
    /// U ∩ K̄_X), increasing. O(#vertices · k/64).
    pub fn members(&self, x: &SignVector) -> Vec<usize> {
        let xm = Mask::of(x);
        (0..self.masks.len())
            .filter(|&i| self.masks[i].conforms_to(&xm))
            .collect()
    }

    /// The piece U ∩ K̄_X: its member vertices and description, `None` when empty.
    /// `rank` is rank(Ḡ) (computed once by the caller, not per tope).
    pub fn describe<F: OrderedField, const W: usize>(
        &self,
        g: &GraspMatrix<F, W>,
        rank: usize,
        x: &SignVector,
    ) -> Option<(Vec<usize>, Description)> {
        let members = self.members(x);
        if members.is_empty() {
            return None;
        }
        let supports = &self.supports;
        let n = g.dim();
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
        // dim U ∩ {y_Z = 0} = |free| − rank(Ḡ on the free columns). A vertex's support lies
        // in a basis, so its columns are independent: when some vertex of the face has
        // rank(Ḡ) nonzero coordinates, the free columns have full rank and no elimination
        // is needed (the common case; the rank computation is the fallback).
        let dimension_of_face = |union: &[u64], widest: usize, zero: &SignVector| {
            if widest == rank {
                union.iter().map(|u| u.count_ones() as usize).sum::<usize>() - rank
            } else {
                affine_hull_dimension(g, zero)
            }
        };
        let widest = members.iter().map(|&i| self.sizes[i]).max().unwrap_or(0);
        let dimension = dimension_of_face(&union, widest, &relint);
        // Per piece, co-occurrence counts of coordinates in the members' supports (each
        // support has at most rank(Ḡ) ≤ W coordinates): the face on y_j = 0 has free
        // coordinates {c : some member has c and not j} = {c : count[c] > co[c][j]}, and a
        // member of full support without j makes its dimension a count. O(|members|·r² + n²)
        // per piece instead of O(|members|·n); faces without such a member take the
        // member scan and an elimination (the fallback below).
        let mut count = vec![0u32; n];
        let mut co = vec![0u32; n * n];
        let (mut full, mut full_with) = (0u32, vec![0u32; n]);
        for &i in &members {
            let l = &self.lists[i];
            for &a in l {
                count[a] += 1;
                for &b in l {
                    co[a * n + b] += 1;
                }
                if l.len() == rank {
                    full_with[a] += 1;
                }
            }
            full += u32::from(l.len() == rank);
        }
        let facets = if dimension == 0 {
            Vec::new()
        } else {
            (0..n)
                .filter(|&j| relint.0[j] != 0)
                .filter(|&j| {
                    if members.len() as u32 == count[j] {
                        return false; // every vertex has y_j ≠ 0: the face is empty
                    }
                    if full > full_with[j] {
                        let free = (0..n).filter(|&c| count[c] > co[c * n + j]).count();
                        return free - rank + 1 == dimension;
                    }
                    // The face on y_j = 0: members with y_j = 0, and its zero set.
                    let mut face_union = vec![0u64; union.len()];
                    let mut widest = 0;
                    for &i in &members {
                        if !bit(&supports[i], j) {
                            widest = widest.max(self.sizes[i]);
                            for (u, s) in face_union.iter_mut().zip(&supports[i]) {
                                *u |= s;
                            }
                        }
                    }
                    let face = SignVector(
                        (0..n)
                            .map(|c| if bit(&face_union, c) { 1 } else { 0 })
                            .collect(),
                    );
                    dimension_of_face(&face_union, widest, &face) + 1 == dimension
                })
                .collect()
        };
        Some((
            members,
            Description {
                signs: relint,
                dimension,
                facets,
            },
        ))
    }
}
