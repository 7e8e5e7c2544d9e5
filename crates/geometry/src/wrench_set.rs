//! P̄ over a convex wrench set, exactly (the paper's Proposition 3.2).
//!
//! For W = conv{w_1, …, w_R} (R ≥ 1) the force changes the contacts can produce against some
//! w ∈ W are
//!
//! P̄(W) = ∪_{w∈W} P̄_w = ∪_{w∈W} ∪_X U_w ∩ K̄_X = ∪_X C_X,  C_X = {y ∈ K̄_X : −Ḡy ∈ W},
//!
//! the union over the topes X (docs/math.md fact 1), with U_w = {y : Ḡy = −w}.
//! [`bound_over_set`] returns the pieces of this union in the same [`Bound`] form as
//! [`crate::bound::bound`].
//!
//! # Method
//!
//! **C_X is a bounded polytope, the projection of a lifted one.** C_X is the projection onto y
//! of L_X = {(y, λ) : Ḡy + Σ_r λ_r w_r = 0, Σ_r λ_r = 1, λ ≥ 0, X∘y ≥ 0}. L_X is bounded: λ
//! lies in a simplex, and the recession cone {y ∈ K̄_X : Ḡy = 0} is {0} — take p with
//! sign(ḡ_j·p) = X_j (X is a tope, so no entry is 0); then 0 = pᵀḠy = Σ_j |ḡ_j·p| X_j y_j is a
//! sum of nonnegative terms, so every y_j = 0. Hence C_X = conv(projected vertices of L_X).
//!
//! **The vertices of L_X, for every X at once.** With z = X∘y ≥ 0, L_X is the standard-form
//! polytope {(z, λ) ≥ 0 : A_X (z, λ) = (0, 0, 0, 1)} whose columns are (X_j ḡ_j, 0) for z_j
//! and (w_r, 1) for λ_r; its vertices are its basic feasible solutions. Flipping column signs
//! changes neither which column sets are bases nor the basic solution (up to y = X∘z), so:
//! solve once, for every basis B of A = [Ḡ W; 0 1ᵀ], A_B x_B = (0, 0, 0, 1); keep the
//! solutions with λ ≥ 0 (the *candidates*); the vertices of L_X are the candidates whose y
//! conforms to X.
//!
//! **Rank.** If every w_r is in the range of Ḡ (checked: otherwise `Unbalanced`), rank A =
//! r + 1 with r = rank Ḡ: the rows of [Ḡ W] have rank r (w_r = Ḡu_r), and the last row is not
//! a combination of them (cᵀḠ = 0 forces cᵀw_r = cᵀḠu_r = 0 ≠ 1). When r < 3 we keep r
//! independent rows of Ḡ (as `basic.rs` does for rank 2): every w_r obeys the same row
//! dependency, so those rows and the last row describe the whole system, with bases of size
//! r + 1.
//!
//! **Every candidate lies in P̄(W).** The last row of A_B must be nonzero, so a basis holds at
//! least one λ column and at most r columns of Ḡ, which are independent; as in docs/math.md
//! fact 3, independent columns can be given any signs by some p, so y conforms to some tope.
//!
//! **Vertices of C_X.** C_X = conv{candidates conforming to X}; its vertices are those not in
//! the hull of the other conforming candidates. This does not depend on X: for a candidate y
//! with signs s conforming to X, F = C_X ∩ K̄_s (the points whose signs conform to s) is a face
//! of C_X (cut out by the valid inequalities X_j y_j ≥ 0 with s_j = 0), and F =
//! conv{candidates conforming to s} (F holds the vertices of C_X in it and those candidates,
//! and is convex). A point of a face is a vertex of the polytope iff it is a vertex of the
//! face, so y is a vertex of every C_X containing it iff it is not a convex combination of
//! the other candidates conforming to s — one exact LP per candidate ([`feasible_point`]),
//! instead of one per (tope, candidate) pair. The LP only ever rejects anything when the
//! given points are affinely dependent (R ≥ 5, four coplanar wrenches, a point inside the
//! hull of the others): otherwise λ is determined by w = −Ḡy, the projection L_X → C_X is an
//! affine bijection and every candidate is a vertex.
//!
//! **Pieces.** Given the vertex set, signs, dimension and facets of each C_X follow exactly as
//! in the basic-solution route (`by_basis.rs`, docs/math.md facts 3 and 5), and the maximal
//! C_X are kept as `bound.rs` does. `vertices` is the union of the pieces' vertex sets (which is
//! every vertex of every C_X: a non-maximal C_X is a face of a maximal one).
//!
//! **R = 1.** The single λ column is in every basis, λ_1 = 1 and y = −Ḡ_B⁻¹w_1: the candidates
//! are exactly the basic solutions, all of which are vertices, so the result equals
//! `bound(g, &w_1, Algorithm::Basis)`.
//!
//! **Vertices that are not basic solutions at any w_r.** A basis with two or more λ columns
//! gives a vertex of P̄(W) at a w in the relative interior of an edge (or face) of W, where −w
//! leaves the cone {X_j ḡ_j} of some tope. Such points are still convex combinations of the
//! basic solutions at the w_r (y_B(w) is linear in w), which is why the sign-off on the w_r
//! alone (docs/math.md fact 4) is exact for convex friction cones; but they are vertices of
//! the set P̄(W) and appear here.
//!
//! # Cost
//!
//! C(2k + R, r + 1) square solves of size r + 1 ≤ 4 (those without a λ column are skipped),
//! then one phase-1 LP per distinct candidate (≤ 2k + 1 rows, one column per other candidate
//! of conforming signs), then O(#topes · #vertices · k) sign comparisons plus one rank per
//! piece and facet, as for a single wrench.

use crate::bound::{dimension_of, maximal_pieces, Bound, BoundError, TopePiece};
use crate::grasp::GraspMatrix;
use crate::linalg::{rank, solve_square};
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use polybound_simplex::feasible_point;
use std::collections::BTreeSet;

/// P̄(W) = ∪_{w∈W} P̄_w for the convex wrench set W = conv(`wrenches`), in the same form as
/// [`crate::bound::bound`]: maximal pieces C_X = {y ∈ K̄_X : −Ḡy ∈ W} with relative-interior
/// sign vectors, dimensions, facets and vertices; `vertices` = all distinct vertices of the
/// pieces; `interior_quadrants` = topes whose open orthant meets some P̄_w.
///
/// `min_norm_solution` is −Ḡ†w̄ at the centroid w̄ = (1/R) Σ_r w_r of the *given* points (not
/// the centroid of the polytope W when points are repeated or not in convex position); it
/// equals the average of −Ḡ†w_r, and for R = 1 it is −Ḡ†w_1 as in `bound`.
///
/// # Errors
/// [`BoundError::Unbalanced`] if some w_r is outside the range of Ḡ.
///
/// # Panics
/// If `wrenches` is empty (W = ∅ has no centroid).
pub fn bound_over_set<F: OrderedField>(
    g: &GraspMatrix<F>,
    wrenches: &[[F; 3]],
) -> Result<Bound<F>, BoundError> {
    assert!(
        !wrenches.is_empty(),
        "bound_over_set: the wrench set needs at least one vertex"
    );
    let rank = g.rank();
    if wrenches.iter().any(|w| !g.balances(w)) {
        return Err(BoundError::Unbalanced { rank });
    }
    let count = F::from_i64(wrenches.len() as i64);
    let centroid: [F; 3] =
        std::array::from_fn(|i| wrenches.iter().fold(F::zero(), |s, w| s + &w[i]) / &count);
    let min_norm_solution = g
        .min_norm_solution(&centroid)
        .ok_or(BoundError::Unbalanced { rank })?;
    let topes = topes(g);
    let candidates = lifted_candidates(g, rank, wrenches);
    let vertices = extreme_candidates(&candidates);
    let per_tope = tope_pieces(g, &vertices, &topes);
    let interior_quadrants = per_tope.iter().filter(|p| !p.signs.has_zero()).count();
    let pieces = maximal_pieces(per_tope);
    let vertices: Vec<Vec<F>> = pieces
        .iter()
        .flat_map(|p| p.vertices.iter().cloned())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    Ok(Bound {
        rank,
        kernel_dimension: g.dim() - rank,
        topes,
        interior_quadrants,
        pieces,
        vertices,
        min_norm_solution,
    })
}

/// The distinct projections y of the basic feasible solutions of the lifted system
/// Ḡy + Σ λ_r w_r = 0, Σ λ_r = 1, λ ≥ 0 (y unrestricted in sign), sorted.
fn lifted_candidates<F: OrderedField>(
    g: &GraspMatrix<F>,
    r: usize,
    wrenches: &[[F; 3]],
) -> Vec<Vec<F>> {
    let n = g.dim();
    let rows = g.rows();
    // r independent rows of Ḡ (all three when r = 3).
    let mut chosen = None;
    for_each_subset(3, r, |s| {
        if chosen.is_none() {
            let sub: Vec<Vec<F>> = s.iter().map(|&i| rows[i].clone()).collect();
            if rank(&sub) == r {
                chosen = Some(s.to_vec());
            }
        }
    });
    let Some(chosen) = chosen else {
        return Vec::new();
    };
    let mut lifted: Vec<Vec<F>> = chosen
        .iter()
        .map(|&i| {
            rows[i]
                .iter()
                .cloned()
                .chain(wrenches.iter().map(|w| w[i].clone()))
                .collect()
        })
        .collect();
    let mut last = vec![F::zero(); n];
    last.extend(vec![F::one(); wrenches.len()]);
    lifted.push(last);
    let mut rhs = vec![F::zero(); r];
    rhs.push(F::one());
    let mut out = BTreeSet::new();
    for_each_subset(n + wrenches.len(), r + 1, |basis| {
        if basis.iter().all(|&c| c < n) {
            return; // no λ column: the last row of A_B is zero
        }
        let sub: Vec<Vec<F>> = lifted
            .iter()
            .map(|row| basis.iter().map(|&c| row[c].clone()).collect())
            .collect();
        let Some(x) = solve_square(&sub, &rhs) else {
            return;
        };
        if basis
            .iter()
            .zip(&x)
            .any(|(&c, v)| c >= n && v.is_negative())
        {
            return; // some λ_r < 0: not in W
        }
        let mut y = vec![F::zero(); n];
        for (&c, v) in basis.iter().zip(x) {
            if c < n {
                y[c] = v;
            }
        }
        out.insert(y);
    });
    out.into_iter().collect()
}

/// The candidates that are vertices of the C_X containing them: those not a convex
/// combination of the other candidates whose signs conform to theirs (see the module doc).
/// Input and output sorted.
fn extreme_candidates<F: OrderedField>(candidates: &[Vec<F>]) -> Vec<Vec<F>> {
    let signs: Vec<SignVector> = candidates.iter().map(|y| SignVector::of(y)).collect();
    (0..candidates.len())
        .filter(|&i| {
            let s = &signs[i];
            let others: Vec<&Vec<F>> = (0..candidates.len())
                .filter(|&o| o != i && signs[o].conforms_to(s))
                .map(|o| &candidates[o])
                .collect();
            if others.is_empty() {
                return true;
            }
            // Off the support of s every conforming point is 0, like y: compare on the support.
            let support: Vec<usize> = (0..s.len()).filter(|&j| s.0[j] != 0).collect();
            let mut a: Vec<Vec<F>> = support
                .iter()
                .map(|&j| others.iter().map(|o| o[j].clone()).collect())
                .collect();
            a.push(vec![F::one(); others.len()]);
            let mut b: Vec<F> = support.iter().map(|&j| candidates[i][j].clone()).collect();
            b.push(F::one());
            feasible_point(&a, &b).is_none()
        })
        .map(|i| candidates[i].clone())
        .collect()
}

/// The nonempty C_X from the vertex set, exactly as `by_basis::tope_pieces` derives them from
/// the basic solutions: members = vertices conforming to X; the relative interior has sign X_j
/// where some member has y_j ≠ 0; the face on y_j = 0 is the hull of the members with y_j = 0.
fn tope_pieces<F: OrderedField>(
    g: &GraspMatrix<F>,
    vertices: &[Vec<F>],
    topes: &[SignVector],
) -> Vec<TopePiece<F>> {
    let signs: Vec<SignVector> = vertices.iter().map(|v| SignVector::of(v)).collect();
    let mut out = Vec::new();
    for x in topes {
        let members: Vec<usize> = (0..vertices.len())
            .filter(|&i| signs[i].conforms_to(x))
            .collect();
        if members.is_empty() {
            continue; // C_X is empty: a nonempty bounded polytope has a vertex
        }
        let relint = SignVector(
            (0..g.dim())
                .map(|j| {
                    if members.iter().any(|&i| signs[i].0[j] != 0) {
                        x.0[j]
                    } else {
                        0
                    }
                })
                .collect(),
        );
        let pts: Vec<&Vec<F>> = members.iter().map(|&i| &vertices[i]).collect();
        let dimension = dimension_of(&pts);
        let facets = (0..g.dim())
            .filter(|&j| relint.0[j] != 0 && dimension > 0)
            .filter(|&j| {
                let face: Vec<&Vec<F>> = pts.iter().copied().filter(|v| v[j].is_zero()).collect();
                !face.is_empty() && dimension_of(&face) + 1 == dimension
            })
            .collect();
        out.push(TopePiece {
            signs: relint,
            dimension,
            facets,
            vertices: pts.into_iter().cloned().collect(),
        });
    }
    out
}

/// Calls `f` on every increasing `size`-subset of 0..n (lexicographic order).
fn for_each_subset(n: usize, size: usize, mut f: impl FnMut(&[usize])) {
    if size > n {
        return;
    }
    let mut idx: Vec<usize> = (0..size).collect();
    loop {
        f(&idx);
        // Advance the rightmost index that can still move.
        let Some(i) = (0..size).rev().find(|&i| idx[i] < n - size + i) else {
            return;
        };
        idx[i] += 1;
        for j in i + 1..size {
            idx[j] = idx[j - 1] + 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::for_each_subset;

    #[test]
    fn subsets_are_all_combinations() {
        let mut seen = Vec::new();
        for_each_subset(5, 3, |s| seen.push(s.to_vec()));
        assert_eq!(seen.len(), 10);
        assert_eq!(seen.first().unwrap(), &vec![0, 1, 2]);
        assert_eq!(seen.last().unwrap(), &vec![2, 3, 4]);
        let mut empty = 0;
        for_each_subset(3, 0, |s| {
            assert!(s.is_empty());
            empty += 1
        });
        assert_eq!(empty, 1);
        let mut none = 0;
        for_each_subset(2, 3, |_| none += 1);
        assert_eq!(none, 0);
    }
}
