//! The maximal pieces U ∩ K̄_X of P̄ in three dimensions (docs/math.md facts 3 and 5), from the
//! snapped engine-unit vertices and the topes: relative-interior signs, dimensions, facets and
//! vertex indices, and the count of interior quadrants.
//!
//! Signs are bit masks (a vertex's coordinates > 0 and < 0; a sign string's `+` and `-`
//! positions), so a conformance test is O(n/64) word operations, and the rank of a support
//! (an SVD) is computed once per distinct support. Every decision is the one of the
//! character-by-character rules it replaces (`v ≥ 0` at `+`, `v ≤ 0` at `-`, `v = 0` at `0`),
//! on the same snapped values.

use super::grasp::{subset_rank, Prepared3};
use super::V6;
use std::collections::{BTreeSet, HashMap};

/// A piece before its vertices are materialised: signs, dimension, facets, vertex indices.
pub(super) type RawPiece = (String, usize, Vec<usize>, Vec<usize>);

/// Positions with a positive and with a negative sign, one bit per coordinate.
#[derive(Clone, PartialEq, Eq, Hash)]
struct Mask {
    pos: Vec<u64>,
    neg: Vec<u64>,
}

impl Mask {
    fn of_values(v: &[f64]) -> Mask {
        Mask::from_signs(v.len(), |j| (v[j] > 0.0, v[j] < 0.0))
    }

    fn of_string(s: &[u8]) -> Mask {
        Mask::from_signs(s.len(), |j| (s[j] == b'+', s[j] == b'-'))
    }

    fn from_signs(n: usize, sign: impl Fn(usize) -> (bool, bool)) -> Mask {
        let words = n.div_ceil(64).max(1);
        let (mut pos, mut neg) = (vec![0u64; words], vec![0u64; words]);
        for j in 0..n {
            let (p, m) = sign(j);
            pos[j / 64] |= u64::from(p) << (j % 64);
            neg[j / 64] |= u64::from(m) << (j % 64);
        }
        Mask { pos, neg }
    }

    /// Every nonzero sign of `self` is the same in `other` (a vertex in the closed orthant
    /// of a sign string; a sign string a face of another).
    fn within(&self, other: &Mask) -> bool {
        self.pos.iter().zip(&other.pos).all(|(a, b)| a & !b == 0)
            && self.neg.iter().zip(&other.neg).all(|(a, b)| a & !b == 0)
    }

    fn support(&self) -> Vec<u64> {
        self.pos.iter().zip(&self.neg).map(|(p, n)| p | n).collect()
    }
}

fn bit(m: &[u64], j: usize) -> bool {
    m[j / 64] >> (j % 64) & 1 == 1
}

/// The pieces from the snapped engine-unit vertices (the planar `pieces::build` in R⁶;
/// every sign decision is exact on the snapped values). O(T · V · n/64) for the relative
/// interiors, O(c² · n/64) for maximality (c candidates), per piece O(n · V_X) and an SVD
/// per distinct support.
pub(super) fn pieces_prepared(
    prep: &Prepared3,
    vertices: &[Vec<f64>],
    topes: &[String],
    eps: f64,
) -> (usize, Vec<RawPiece>) {
    let n = prep.cols.len();
    let masks: Vec<Mask> = vertices.iter().map(|v| Mask::of_values(v)).collect();
    let supports: Vec<Vec<u64>> = masks.iter().map(Mask::support).collect();
    let members = |s: &Mask| -> Vec<usize> {
        (0..vertices.len())
            .filter(|&i| masks[i].within(s))
            .collect()
    };
    // A sign string's signs where some of `ids` is nonzero, `0` elsewhere.
    let support_signs = |s: &[u8], ids: &[usize]| -> String {
        let mut union = vec![0u64; supports.first().map_or(1, Vec::len)];
        for &i in ids {
            for (u, w) in union.iter_mut().zip(&supports[i]) {
                *u |= w;
            }
        }
        (0..n)
            .map(|j| if bit(&union, j) { s[j] as char } else { '0' })
            .collect()
    };
    let mut ranks: HashMap<Vec<bool>, usize> = HashMap::new();
    let mut dimension = |s: &[u8]| -> usize {
        let free: Vec<bool> = s.iter().map(|&c| c != b'0').collect();
        let count = free.iter().filter(|&&f| f).count();
        let rank = *ranks.entry(free).or_insert_with_key(|free| {
            let cols: Vec<&V6> = (0..n).filter(|&j| free[j]).map(|j| &prep.cols[j]).collect();
            subset_rank(&cols, eps)
        });
        count - rank
    };
    let mut interior = 0;
    let mut candidates = BTreeSet::new();
    for tope in topes {
        let x = tope.as_bytes();
        let ids = members(&Mask::of_string(x));
        if ids.is_empty() {
            continue;
        }
        let s = support_signs(x, &ids);
        if (0..n).all(|j| !prep.active[j] || s.as_bytes()[j] != b'0') {
            interior += 1;
        }
        candidates.insert(s);
    }
    let listed: Vec<(&String, Mask)> = candidates
        .iter()
        .map(|s| (s, Mask::of_string(s.as_bytes())))
        .collect();
    let mut pieces = Vec::new();
    for (s, m) in &listed {
        // A face of another candidate is not maximal.
        if listed.iter().any(|(t, o)| t != s && m.within(o)) {
            continue;
        }
        let sb = s.as_bytes();
        let ids = members(m);
        let dim = dimension(sb);
        let facets = (0..n)
            .filter(|&j| sb[j] != b'0')
            .filter(|&j| {
                let face: Vec<usize> = ids
                    .iter()
                    .copied()
                    .filter(|&i| !bit(&supports[i], j))
                    .collect();
                !face.is_empty() && dimension(support_signs(sb, &face).as_bytes()) + 1 == dim
            })
            .collect();
        pieces.push(((*s).clone(), dim, facets, ids));
    }
    (interior, pieces)
}
