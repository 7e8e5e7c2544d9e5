//! The polyhedral bound P̄ = U ∩ closure(V) = ∪_X U ∩ K̄_X of a three-dimensional grasp,
//! as pieces with relative-interior sign vectors, dimensions, true facets and vertices
//! (docs/spatial.md "bound"; the planar `polybound_geometry::bound` in R⁶).
//!
//! K̄_X is the closed orthant of tope X: X_j y_j ≥ 0 where X_j ≠ 0, y_j = 0 where X_j = 0
//! (the inactive coordinates, whose force is identically 0).
//!
//! **Each piece U ∩ K̄_X is bounded** (so it is the convex hull of its vertices). Its
//! recession cone is {d : Ḡ d = 0, d ∈ K̄_X}. X is a tope, so some p has X_j ḡ_j·p > 0 for
//! every hyperplane j (active, nonzero column). For such d, 0 = pᵀ Ḡ d = Σ_j (ḡ_j·p) d_j
//! = Σ_j |ḡ_j·p| · X_j d_j, a sum of nonnegative terms, so every X_j d_j = 0 and d_j = 0 on
//! the hyperplanes; the other coordinates are 0 in K̄_X (an active coordinate always has a
//! nonzero column: (v, p × v) with v ≠ 0). Hence d = 0.
//!
//! Two independent routes compute the same [`Bound3`]:
//! - [`Algorithm::Basis`] (default, MATH.md facts 3 and 5): the vertices of U ∩ K̄_X are
//!   the basic solutions conforming to X (a vertex of {Ḡy = −w, y ∈ K̄_X} has linearly
//!   independent support columns, completed to a basis; conversely a basic solution
//!   conforming to X is a vertex there); a bounded nonempty piece has a vertex, so the
//!   piece is empty iff none conforms. The relative interior has sign X_j where some vertex
//!   has y_j ≠ 0, 0 elsewhere; the dimension is the affine dimension of the vertices; the
//!   face on y_j = 0 is the hull of the vertices with y_j = 0 (fact 5), and its affine hull
//!   is U ∩ {y_Z = 0} for its zero set Z, so its dimension is a 6-row rank.
//! - [`Algorithm::Simplex`] ([`crate::by_simplex`]): LPs per tope and per face.
//!
//! `interior_quadrants` is one LP per tope in both routes: max s subject to Ḡ y = −w,
//! X_j y_j ≥ s, s ≤ 1; U meets the open orthant iff the optimum is positive.
//!
//! Cost (basis route): the topes ([`crate::topes`]), C(n, r) basic solutions (n active
//! columns, r = rank), then per tope one pass over the vertices (O(T·V·n)); per distinct
//! maximal piece an affine dimension (V_p × 3k elimination) and per coordinate a 6 × 3k rank.

use crate::basic::{basic_solutions, distinct_points};
use crate::grasp::GraspMatrix;
use crate::response::min_norm_solution;
use crate::topes::topes;
use polybound_exact::OrderedField;
use polybound_geometry::linalg::{affine_dimension, rank};
pub use polybound_geometry::Algorithm;
use polybound_geometry::SignVector;
use polybound_simplex::{minimize_standard, Outcome};
use std::collections::BTreeMap;

/// One maximal piece U ∩ K̄_X: the planar engine's type (signs over all 3k coordinates).
pub use polybound_geometry::Piece;

/// The bound for one wrench.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bound3<F> {
    pub rank: usize,
    /// Active coordinates − rank: the dimension of U.
    pub kernel_dimension: usize,
    /// Sorted sign vectors over all 3k coordinates (0 on inactive ones).
    pub topes: Vec<SignVector>,
    /// Topes whose open orthant (over the active coordinates) U meets.
    pub interior_quadrants: usize,
    /// Sorted by the sign string (`+` < `-` < `0`, as in the planar report).
    pub pieces: Vec<Piece<F>>,
    /// All distinct vertices of P̄, sorted.
    pub vertices: Vec<Vec<F>>,
    /// −Ḡ†w.
    pub min_norm_solution: Vec<F>,
}

/// w is outside the range of Ḡ: the planar engine's error, same message.
pub use polybound_geometry::BoundError as BoundError3;

/// A nonempty U ∩ K̄_X described by either route, and the maximal ones among them: the
/// planar engine's (pieces keyed by their relative-interior signs, sorted by sign string).
pub(crate) use polybound_geometry::bound::{maximal_pieces, TopePiece};

/// Computes P̄ for the wrench `w` by the chosen route.
pub fn bound3<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 6],
    algorithm: Algorithm,
) -> Result<Bound3<F>, BoundError3> {
    let rank = g.rank();
    if !g.balances(w) {
        return Err(BoundError3::Unbalanced { rank });
    }
    let min_norm_solution = min_norm_solution(g, w).ok_or(BoundError3::Unbalanced { rank })?;
    let topes = topes(g);
    let interior_quadrants = topes.iter().filter(|x| meets_open_orthant(g, w, x)).count();
    let (mut pieces, vertices) = match algorithm {
        Algorithm::Basis => {
            let vertices = distinct_points(&basic_solutions(g, w));
            (pieces_by_basis(g, &vertices, &topes), vertices)
        }
        Algorithm::Simplex => {
            let pieces = maximal_pieces(crate::by_simplex::tope_pieces(g, w, &topes));
            let mut all: Vec<Vec<F>> = pieces
                .iter()
                .flat_map(|p| p.vertices.iter().cloned())
                .collect();
            all.sort();
            all.dedup();
            (pieces, all)
        }
    };
    // SPEC orders pieces by the sign *string* ('+' < '-' < '0'), as the planar report does.
    pieces.sort_by_cached_key(|p| p.signs.to_string());
    Ok(Bound3 {
        rank,
        kernel_dimension: g.active_dim() - rank,
        topes,
        interior_quadrants,
        pieces,
        vertices,
        min_norm_solution,
    })
}

/// The maximal pieces from the vertex list (the basis route, see the module doc). The
/// relative-interior signs are found for every tope first; dimension and facets only for
/// the distinct maximal ones.
fn pieces_by_basis<F: OrderedField>(
    g: &GraspMatrix<F>,
    vertices: &[Vec<F>],
    topes: &[SignVector],
) -> Vec<Piece<F>> {
    let signs: Vec<SignVector> = vertices.iter().map(|v| SignVector::of(v)).collect();
    let n = g.dim();
    // relative-interior signs → member vertex indices
    let mut by_signs: BTreeMap<SignVector, Vec<usize>> = BTreeMap::new();
    for x in topes {
        let members: Vec<usize> = (0..vertices.len())
            .filter(|&i| signs[i].conforms_to(x))
            .collect();
        if members.is_empty() {
            continue; // U misses K̄_X: a nonempty bounded polytope has a vertex
        }
        let relint = SignVector(
            (0..n)
                .map(|j| {
                    if members.iter().any(|&i| signs[i].0[j] != 0) {
                        x.0[j]
                    } else {
                        0
                    }
                })
                .collect(),
        );
        by_signs.entry(relint).or_insert(members);
    }
    let candidates: Vec<SignVector> = by_signs.keys().cloned().collect();
    by_signs
        .into_iter()
        .filter(|(s, _)| !candidates.iter().any(|t| t != s && s.conforms_to(t)))
        .map(|(relint, members)| {
            let vs: Vec<&Vec<F>> = members.iter().map(|&i| &vertices[i]).collect();
            let dimension = affine_dimension(&vs).unwrap_or(0);
            let facets = if dimension == 0 {
                Vec::new()
            } else {
                (0..n)
                    .filter(|&j| relint.0[j] != 0)
                    .filter(|&j| {
                        let face: Vec<usize> = members
                            .iter()
                            .copied()
                            .filter(|&i| signs[i].0[j] == 0)
                            .collect();
                        !face.is_empty() && {
                            let support = SignVector(
                                (0..n)
                                    .map(|c| i8::from(face.iter().any(|&i| signs[i].0[c] != 0)))
                                    .collect(),
                            );
                            affine_hull_dimension(g, &support) + 1 == dimension
                        }
                    })
                    .collect()
            };
            Piece {
                signs: relint,
                dimension,
                facets,
                vertices: vs.into_iter().cloned().collect(),
            }
        })
        .collect()
}

/// Dimension of {y : Ḡy = −w, y_j = 0 where `support_j == 0`} when it is nonempty:
/// (number of free coordinates) − rank of Ḡ on them.
pub(crate) fn affine_hull_dimension<F: OrderedField>(
    g: &GraspMatrix<F>,
    support: &SignVector,
) -> usize {
    let free: Vec<usize> = (0..g.dim()).filter(|&j| support.0[j] != 0).collect();
    if free.is_empty() {
        return 0;
    }
    let rows: Vec<Vec<F>> = (0..6)
        .map(|r| free.iter().map(|&j| g.columns[j][r].clone()).collect())
        .collect();
    free.len() - rank(&rows)
}

/// Does U meet the open orthant of tope `x` (over its nonzero coordinates)? One LP:
/// max s subject to Ḡ y = −w, X_j y_j ≥ s (X_j ≠ 0), s ≤ 1; the answer is yes iff the
/// optimum is positive. (Feasible since w is balanced; bounded by s ≤ 1.)
///
/// Written in standard form with x_j = X_j y_j − s ≥ 0, s = s⁺ − s⁻ and a slack t for
/// s ≤ 1: Σ_j X_j ḡ_j x_j + c (s⁺ − s⁻) = −w with c = Σ_j X_j ḡ_j, s⁺ − s⁻ + t = 1;
/// 7 rows and n + 3 columns instead of the n + 7 rows of the general form.
pub fn meets_open_orthant<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 6], x: &SignVector) -> bool {
    let coords: Vec<usize> = (0..g.dim()).filter(|&j| x.0[j] != 0).collect();
    let n = coords.len();
    let signed = |j: usize, r: usize| -> F {
        if x.0[j] > 0 {
            g.columns[j][r].clone()
        } else {
            -g.columns[j][r].clone()
        }
    };
    let mut a: Vec<Vec<F>> = Vec::with_capacity(7);
    let mut b: Vec<F> = Vec::with_capacity(7);
    for r in 0..6 {
        let mut row: Vec<F> = coords.iter().map(|&j| signed(j, r)).collect();
        let c = row.iter().fold(F::zero(), |s, v| s + v);
        row.push(c.clone());
        row.push(-c);
        row.push(F::zero());
        a.push(row);
        b.push(-w[r].clone());
    }
    let mut last = vec![F::zero(); n];
    last.extend([F::one(), -F::one(), F::one()]);
    a.push(last);
    b.push(F::one());
    let mut cost = vec![F::zero(); n];
    cost.extend([-F::one(), F::one(), F::zero()]);
    matches!(minimize_standard(&a, &b, &cost), Outcome::Optimal(sol) if sol.value.is_negative())
}
