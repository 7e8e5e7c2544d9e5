//! Topes of the central arrangement {p ∈ R^W : ḡ_j · p = 0} from its rays (docs/math.md
//! fact 12): the spatial route of [`crate::topes::topes`], with [`crate::incremental`] as
//! its reference and its fallback.
//!
//! # Why the rays give every tope
//! Let H be the hyperplanes (active coordinates with a nonzero column) and suppose their
//! normals span R^W (rank W: the arrangement is essential). A tope T is then an open cone
//! whose closure is pointed, so it has an extreme ray; an extreme ray of a cell is a line
//! ℓ = R·d where W − 1 independent hyperplanes meet (a *cocircuit*: d ⟂ ḡ_j for j ∈ S,
//! |S| = W − 1, rank S = W − 1). Off Z = {j : ḡ_j · d = 0} ⊇ S the points of T near d have
//! the signs of ḡ_j · d; on Z they have the signs of ḡ_j · v for the small offset v, i.e.
//! a tope of the arrangement of Z alone. Conversely every such sign vector is realised
//! near d. So the topes are exactly, over every cocircuit ±d, its signs off Z completed by
//! each tope of the Z-arrangement: all 2^(W−1) sign choices when Z = S (the Z normals are
//! then independent), else the topes of the Z columns by [`crate::incremental`] (a small
//! arrangement of rank W − 1, found once per distinct Z).
//!
//! # Cost
//! d is the generalised cross product of the W − 1 columns of S (its i-th entry the signed
//! minor without row i). The subsets are visited in lexicographic order with each prefix's
//! minors (its exterior power, C(W, l) entries at length l) computed once from its parent:
//! C(W, l)·l multiplications per prefix, then n dot products per cocircuit. For n
//! hyperplanes that is O(C(n, W − 1) · n · W) field operations and C(n, W − 1) · 2^W sign
//! vectors of length n into a set — against the incremental route's n · T LPs. When the
//! normals span less than R^W, [`topes`] returns the incremental route's answer.
//!
//! Each column is first scaled by a positive integer (the lcm of its denominators: the
//! same hyperplane, the same signs), so the minors are computed in big integers, or in
//! Z[√d] for a Q(√d) grasp, as the planar sweep does ([`crate::fast`]): no fraction is
//! reduced per operation.

use crate::fast::{big_integer_columns, surd_integer_columns};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use crate::sweep::{Exact, InField};
use polybound_exact::OrderedField;
use std::collections::HashSet;

/// The sorted tope sign vectors (0 on inactive coordinates and zero columns), as
/// [`crate::incremental::topes`] gives them.
pub fn topes<F: OrderedField, const W: usize>(g: &GraspMatrix<F, W>) -> Vec<SignVector> {
    let hyps = g.hyperplanes();
    if W < 2 || hyps.len() < W || g.rank() < W {
        return crate::incremental::topes(g);
    }
    let cols: Vec<[F; W]> = hyps.iter().map(|&j| g.columns[j].clone()).collect();
    // The Z-arrangement of a ray where more than W − 1 hyperplanes meet, by the incremental
    // LPs in the field (its columns by position among the hyperplanes).
    let local = |zero: &[usize]| -> Vec<Vec<i8>> {
        let sub = GraspMatrix::<F, W> {
            columns: zero.iter().map(|&t| cols[t].clone()).collect(),
            active: vec![true; zero.len()],
        };
        crate::incremental::topes(&sub)
            .into_iter()
            .map(|x| x.0)
            .collect()
    };
    let found = if let Some(big) = big_integer_columns(&cols) {
        rays(&big, &local)
    } else if let Some(surd) = surd_integer_columns(&cols) {
        rays(&surd, &local)
    } else {
        let field: Vec<[InField<F>; W]> = cols.iter().map(|c| c.clone().map(InField)).collect();
        rays(&field, &local)
    };
    let mut out: Vec<SignVector> = found
        .into_iter()
        .map(|t| {
            let mut full = vec![0i8; g.dim()];
            for (&j, &s) in hyps.iter().zip(&t) {
                full[j] = s;
            }
            SignVector(full)
        })
        .collect();
    out.sort();
    out
}

/// The topes over the columns `cols` (rank W, every column nonzero), each as its signs on
/// the columns: every cocircuit ±d completed by the topes of its Z-arrangement (module
/// doc), `local` giving those of a Z larger than W − 1.
fn rays<T: Exact, const W: usize>(
    cols: &[[T; W]],
    local: &dyn Fn(&[usize]) -> Vec<Vec<i8>>,
) -> HashSet<Vec<i8>> {
    let zero = cols[0][0].sub(&cols[0][0]);
    let powers = Powers::new(W, zero);
    let mut found: HashSet<Vec<i8>> = HashSet::new();
    let mut seen: HashSet<Vec<usize>> = HashSet::new();
    let mut signs = vec![0i8; cols.len()];
    let mut visit = |minors: &[T], chosen: &[usize]| {
        // ḡ · d = Σ_i (−1)^i ḡ_i m_i = det[ḡ | S], with m_i the minor without row i.
        for (s, c) in signs.iter_mut().zip(cols) {
            *s = powers.alternating_dot(c, minors).sign();
        }
        let zero: Vec<usize> = (0..cols.len()).filter(|&t| signs[t] == 0).collect();
        let fills: Vec<Vec<i8>> = if zero.len() == W - 1 {
            debug_assert_eq!(zero, chosen);
            (0u32..1 << (W - 1))
                .map(|mask| {
                    (0..W - 1)
                        .map(|b| if mask >> b & 1 == 1 { -1 } else { 1 })
                        .collect()
                })
                .collect()
        } else {
            // More than W − 1 hyperplanes through this ray: once per distinct Z.
            if !seen.insert(zero.clone()) {
                return;
            }
            local(&zero)
        };
        for s in [1i8, -1] {
            for fill in &fills {
                let mut t: Vec<i8> = signs.iter().map(|&x| s * x).collect();
                for (&z, &f) in zero.iter().zip(fill) {
                    t[z] = f;
                }
                found.insert(t);
            }
        }
    };
    let mut prefix: Vec<Vec<T>> = vec![vec![]];
    let mut chosen: Vec<usize> = Vec::with_capacity(W - 1);
    descend(cols, &powers, 0, &mut prefix, &mut chosen, &mut visit);
    found
}

/// Every (W − 1)-subset of the columns from position `from` on, extending `chosen`;
/// `prefix[l]` holds the exterior power (the l-minors) of the first l chosen columns
/// (`prefix[0]` is empty and stands for the scalar 1).
fn descend<T: Exact, const W: usize>(
    cols: &[[T; W]],
    powers: &Powers<T>,
    from: usize,
    prefix: &mut Vec<Vec<T>>,
    chosen: &mut Vec<usize>,
    visit: &mut impl FnMut(&[T], &[usize]),
) {
    let l = chosen.len();
    if l == W - 1 {
        // The minors without row i, i = 0..W, from the (W − 1)-minors (indexed by masks).
        let top = &prefix[l];
        let minors: Vec<T> = (0..W)
            .map(|i| top[powers.index[l][((1usize << W) - 1) ^ (1 << i)]].clone())
            .collect();
        visit(&minors, chosen);
        return;
    }
    let need = W - 1 - l;
    for t in from..=cols.len() - need {
        let next = powers.wedge(&prefix[l], l, &cols[t]);
        if next.iter().all(|x| x.sign() == 0) {
            continue; // the prefix with this column is dependent, and so is every extension
        }
        prefix.push(next);
        chosen.push(t);
        descend(cols, powers, t + 1, prefix, chosen, visit);
        chosen.pop();
        prefix.pop();
    }
}

/// The row subsets of each size (bit masks, increasing) and each mask's position among
/// those of its size: the coordinates of the exterior powers Λ^l R^W.
struct Powers<T> {
    w: usize,
    subsets: Vec<Vec<usize>>,
    index: Vec<Vec<usize>>,
    zero: T,
}

impl<T: Exact> Powers<T> {
    fn new(w: usize, zero: T) -> Self {
        let mut subsets = vec![Vec::new(); w + 1];
        let mut index = vec![vec![usize::MAX; 1 << w]; w + 1];
        for mask in 0usize..(1 << w) {
            let l = mask.count_ones() as usize;
            index[l][mask] = subsets[l].len();
            subsets[l].push(mask);
        }
        Powers {
            w,
            subsets,
            index,
            zero,
        }
    }

    /// Λ ∧ v: the (l + 1)-minors of the columns of Λ (its l-minors) and v, the new column
    /// last: det(rows T) = Σ_{t ∈ T} (−1)^(p(t) + l) v_t det(rows T ∖ t), p(t) the position
    /// of t in T counted from 0 (Laplace along the last column). At l = 0 the minors of
    /// one column are its entries.
    fn wedge<const W: usize>(&self, lam: &[T], l: usize, v: &[T; W]) -> Vec<T> {
        if l == 0 {
            return v.to_vec();
        }
        self.subsets[l + 1]
            .iter()
            .map(|&mask| {
                let mut acc: Option<T> = None;
                let mut p = 0;
                for t in 0..self.w {
                    if mask >> t & 1 == 0 {
                        continue;
                    }
                    let minor = &lam[self.index[l][mask ^ (1 << t)]];
                    if v[t].sign() != 0 && minor.sign() != 0 {
                        let term = v[t].mul(minor);
                        let minus = (p + l) % 2 == 1;
                        acc = Some(match (acc, minus) {
                            (None, false) => term,
                            (None, true) => self.zero.sub(&term),
                            (Some(a), false) => a.add(&term),
                            (Some(a), true) => a.sub(&term),
                        });
                    }
                    p += 1;
                }
                acc.unwrap_or_else(|| self.zero.clone())
            })
            .collect()
    }

    /// Σ_i (−1)^i c_i m_i.
    fn alternating_dot<const W: usize>(&self, c: &[T; W], m: &[T]) -> T {
        let mut acc = self.zero.clone();
        for (i, (x, y)) in c.iter().zip(m).enumerate() {
            if x.sign() == 0 || y.sign() == 0 {
                continue;
            }
            let term = x.mul(y);
            acc = if i % 2 == 1 {
                acc.sub(&term)
            } else {
                acc.add(&term)
            };
        }
        acc
    }
}
