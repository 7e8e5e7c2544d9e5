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

/// The sign masks of an orthant given over `+ - 0`: bit j of `plus` (`minus`) is set iff
/// entry j is `+` (`-`). ⌈2k/64⌉ words each, so the conformity test below costs O(2k/64)
/// instead of O(2k) per point (one word for k ≤ 32).
struct SignMask {
    plus: Vec<u64>,
    minus: Vec<u64>,
}

impl SignMask {
    /// O(2k).
    fn of_signs(signs: &[u8]) -> Self {
        let words = signs.len().div_ceil(64);
        let (mut plus, mut minus) = (vec![0; words], vec![0; words]);
        for (j, &c) in signs.iter().enumerate() {
            match c {
                b'+' => plus[j / 64] |= 1 << (j % 64),
                b'-' => minus[j / 64] |= 1 << (j % 64),
                _ => {}
            }
        }
        SignMask { plus, minus }
    }
}

/// The vertices' sign masks in two flat arrays (`words` words per vertex: no pointer per
/// vertex in the scans), and each vertex's nonzero coordinates (its support: at most
/// rank(Ĝ) ≤ 3 of them for a basic solution).
struct PointMasks {
    words: usize,
    plus: Vec<u64>,
    minus: Vec<u64>,
    supports: Vec<Vec<usize>>,
}

impl PointMasks {
    /// O(V · 2k).
    fn of(vertices: &[Vec<f64>], n: usize) -> Self {
        let words = n.div_ceil(64);
        let mut plus = vec![0u64; vertices.len() * words];
        let mut minus = vec![0u64; vertices.len() * words];
        let mut supports = Vec::with_capacity(vertices.len());
        for (i, y) in vertices.iter().enumerate() {
            let mut support = Vec::new();
            for (j, &v) in y.iter().enumerate() {
                if v > 0.0 {
                    plus[i * words + j / 64] |= 1 << (j % 64);
                } else if v < 0.0 {
                    minus[i * words + j / 64] |= 1 << (j % 64);
                } else {
                    continue;
                }
                support.push(j);
            }
            supports.push(support);
        }
        PointMasks {
            words,
            plus,
            minus,
            supports,
        }
    }

    /// The vertices in the closed face of the orthant `o` (same test as [`conforms`]: each
    /// one's positive entries are `+` there, its negative ones `-`), increasing, into `out`
    /// (cleared first). O(V · 2k/64); one word per vertex (k ≤ 32) is a loop of its own.
    fn admitted(&self, o: &SignMask, out: &mut Vec<usize>) {
        out.clear();
        let w = self.words;
        if w == 1 {
            let (op, om) = (!o.plus[0], !o.minus[0]);
            for (i, (&p, &m)) in self.plus.iter().zip(&self.minus).enumerate() {
                if (p & op) | (m & om) == 0 {
                    out.push(i);
                }
            }
            return;
        }
        for i in 0..self.plus.len() / w {
            let (p, m) = (&self.plus[i * w..][..w], &self.minus[i * w..][..w]);
            if (0..w).all(|x| (p[x] & !o.plus[x]) | (m[x] & !o.minus[x]) == 0) {
                out.push(i);
            }
        }
    }

    /// Bits of vertex `i`'s nonzero entries. O(2k/64).
    #[inline]
    fn or_support_into(&self, i: usize, support: &mut [u64]) {
        let at = i * self.words;
        for (w, s) in support.iter_mut().enumerate() {
            *s |= self.plus[at + w] | self.minus[at + w];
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
/// - per piece, O(n + V · W) for its vertex indices, O(V_X · r² + n² + n · n³) for its
///   facets (V_X its vertices, r ≤ 3 the nonzeros of one, n³ the worst case of one rank
///   test): [`describe_piece`]. Memory O(V · (W + r)) for the masks, O(n²) per piece.
pub(crate) fn build(cols: &[V3], vertices: &[Vec<f64>], topes: &[String], eps: f64) -> PieceSet {
    let n = cols.len();
    let masks = PointMasks::of(vertices, n);
    let mut interior_quadrants = 0;
    let mut candidates = BTreeSet::new();
    let mut support = vec![0u64; n.div_ceil(64)];
    let mut admitted = Vec::new();
    for tope in topes {
        let x = tope.as_bytes();
        let orthant = SignMask::of_signs(x);
        masks.admitted(&orthant, &mut admitted);
        if admitted.is_empty() {
            continue; // U misses this closed orthant.
        }
        support.iter_mut().for_each(|w| *w = 0);
        for &i in &admitted {
            masks.or_support_into(i, &mut support);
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
/// masks. O(n + V · W) for the indices; for the facets, O(V_X · r²  + n²) to count how often
/// coordinates occur together in the members' supports (r ≤ 3 nonzeros each) and
/// O(n · (n + n³)) for the faces' support signs and rank tests.
fn describe_piece(cols: &[V3], masks: &PointMasks, signs: &str, eps: f64) -> Piece {
    let s = signs.as_bytes();
    let n = s.len();
    let orthant = SignMask::of_signs(s);
    let mut vertex_ids = Vec::new();
    masks.admitted(&orthant, &mut vertex_ids);
    let dimension = flat_dimension(cols, s, eps);
    // count[c]: members with y_c ≠ 0; co[c·n + j]: members with y_c ≠ 0 and y_j ≠ 0. The
    // face on y_j = 0 is the hull of the members with y_j = 0 (there are
    // |members| − count[j]), and its support is {c : count[c] > co[c·n + j]}, the
    // coordinates nonzero at one of them.
    let mut count = vec![0u32; n];
    let mut co = vec![0u32; n * n];
    for &i in &vertex_ids {
        let l = &masks.supports[i];
        for &c in l {
            count[c] += 1;
            for &j in l {
                co[c * n + j] += 1;
            }
        }
    }
    let members = vertex_ids.len() as u32;
    let mut face_support = vec![0u64; masks.words];
    let facets = (0..n)
        .filter(|&j| s[j] != b'0')
        .filter(|&j| {
            // An empty face (dimension −1) is not counted, even for a point piece.
            if count[j] == members {
                return false;
            }
            face_support.iter_mut().for_each(|w| *w = 0);
            for c in (0..n).filter(|&c| count[c] > co[c * n + j]) {
                face_support[c / 64] |= 1 << (c % 64);
            }
            flat_dimension(cols, support_signs(s, &face_support).as_bytes(), eps) + 1 == dimension
        })
        .collect();
    Piece {
        signs: signs.to_string(),
        dimension,
        facets,
        vertex_ids,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A point's entries from small integers (−1, 0, 1 scaled), `support` of them nonzero.
    fn points(n: usize, supports: &[Vec<(usize, i8)>]) -> Vec<Vec<f64>> {
        supports
            .iter()
            .map(|s| {
                let mut y = vec![0.0; n];
                for &(j, v) in s {
                    y[j % n] = f64::from(v) * 0.5;
                }
                y
            })
            .collect()
    }

    fn signs(n: usize, seed: &[u8]) -> Vec<u8> {
        (0..n)
            .map(|j| b"+-0+-"[seed[j % seed.len()] as usize % 5])
            .collect()
    }

    /// The facets of U ∩ K̄_s by their definition: for each nonzero coordinate j, the face
    /// on y_j = 0 is the hull of the members with y_j = 0; a facet when it is nonempty and
    /// one dimension down.
    fn facets_by_scan(cols: &[V3], vertices: &[Vec<f64>], s: &[u8], eps: f64) -> Vec<usize> {
        let members: Vec<&Vec<f64>> = vertices.iter().filter(|v| conforms(v, s)).collect();
        let dimension = flat_dimension(cols, s, eps);
        (0..s.len())
            .filter(|&j| s[j] != b'0')
            .filter(|&j| {
                let face: Vec<&&Vec<f64>> = members.iter().filter(|v| v[j] == 0.0).collect();
                let support: Vec<u8> = (0..s.len())
                    .map(|c| {
                        if face.iter().any(|v| v[c] != 0.0) {
                            s[c]
                        } else {
                            b'0'
                        }
                    })
                    .collect();
                !face.is_empty() && flat_dimension(cols, &support, eps) + 1 == dimension
            })
            .collect()
    }

    proptest! {
        /// The mask scan admits exactly the points `conforms` accepts, with one word per
        /// point (n ≤ 64) and with several (n up to 150).
        #[test]
        fn admitted_is_the_closed_orthant_test(
            n in 1usize..150,
            supports in prop::collection::vec(
                prop::collection::vec((0usize..150, -1i8..=1), 0..5), 0..40),
            seed in prop::collection::vec(any::<u8>(), 1..20),
        ) {
            let ys = points(n, &supports);
            let s = signs(n, &seed);
            let mut got = Vec::new();
            PointMasks::of(&ys, n).admitted(&SignMask::of_signs(&s), &mut got);
            let want: Vec<usize> = (0..ys.len()).filter(|&i| conforms(&ys[i], &s)).collect();
            prop_assert_eq!(got, want);
        }

        /// The facets from co-occurrence counts are those of the face-by-face scan.
        #[test]
        fn facets_from_counts_are_the_scanned_ones(
            n in 3usize..12,
            cols in prop::collection::vec(prop::array::uniform3(-3i8..=3), 12),
            supports in prop::collection::vec(
                prop::collection::vec((0usize..12, -1i8..=1), 1..4), 1..30),
            seed in prop::collection::vec(any::<u8>(), 1..12),
        ) {
            let cols: Vec<V3> = cols[..n].iter().map(|c| c.map(f64::from)).collect();
            let ys = points(n, &supports);
            let s = signs(n, &seed);
            // describe_piece is called on a nonempty piece
            prop_assume!(ys.iter().any(|y| conforms(y, &s)));
            let masks = PointMasks::of(&ys, n);
            let p = describe_piece(&cols, &masks, std::str::from_utf8(&s).unwrap(), 1e-9);
            prop_assert_eq!(p.facets, facets_by_scan(&cols, &ys, &s, 1e-9));
        }
    }
}
