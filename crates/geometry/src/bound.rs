//! The polyhedral bound P̄ = U ∩ closure(V) = ∪_X U ∩ K̄_X over the topes X, as pieces with
//! relative-interior sign vectors, dimensions, true facets and vertices (docs/format.md,
//! "bound report"), for planar (W = 3) and spatial (W = 6) grasps alike.
//!
//! K̄_X is the closed orthant of tope X: X_j y_j ≥ 0 where X_j ≠ 0, y_j = 0 where X_j = 0
//! (the inactive coordinates of a spatial grasp, whose force is identically 0).
//!
//! **Each piece U ∩ K̄_X is bounded** (so it is the convex hull of its vertices). Its
//! recession cone is {d : Ḡ d = 0, d ∈ K̄_X}. X is a tope, so some p has X_j ḡ_j·p > 0 for
//! every hyperplane j (active, nonzero column). For such d, 0 = pᵀ Ḡ d = Σ_j (ḡ_j·p) d_j
//! = Σ_j |ḡ_j·p| · X_j d_j, a sum of nonnegative terms, so every X_j d_j = 0 and d_j = 0 on
//! the hyperplanes; the other coordinates are 0 in K̄_X. Hence d = 0.
//!
//! Two independent routes compute the same [`Bound`]:
//! - [`Algorithm::Basis`] (default, docs/math.md facts 3 and 5): the vertices of U ∩ K̄_X are
//!   the basic solutions conforming to X; signs, dimension and facets follow from vertex sets.
//! - [`Algorithm::Simplex`] (the paper's Appendix C): per tope an exact LP decides whether U
//!   meets K̄_X (ASK, in the 3-row form of docs/math.md fact 2); LPs find which coordinates
//!   vanish on the piece, and a descent through faces {y_j = 0} finds facets and vertices.
//!
//! Tests assert that both give identical results.

use crate::basic::{basic_solutions, distinct_points};
use crate::grasp::GraspMatrix;
use crate::linalg::{affine_dimension, rank};
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

/// Which route computes the pieces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Algorithm {
    #[default]
    Basis,
    Simplex,
}

/// One maximal piece U ∩ K̄_X.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Piece<F> {
    /// Signs of the relative interior (0 where the piece lies in y_j = 0).
    pub signs: SignVector,
    pub dimension: usize,
    /// Coordinates j (0-based) whose face {y_j = 0} is nonempty and of dimension one less.
    pub facets: Vec<usize>,
    /// Sorted lexicographically.
    pub vertices: Vec<Vec<F>>,
}

/// The bound for one wrench.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Bound<F> {
    pub rank: usize,
    /// Active coordinates − rank: the dimension of U.
    pub kernel_dimension: usize,
    /// Sorted sign vectors over all coordinates (0 on inactive ones).
    pub topes: Vec<SignVector>,
    /// Topes whose open orthant (over the active coordinates) U meets.
    pub interior_quadrants: usize,
    /// Sorted by the sign string.
    pub pieces: Vec<Piece<F>>,
    /// All distinct vertices of P̄, sorted.
    pub vertices: Vec<Vec<F>>,
    /// −Ḡ†w.
    pub min_norm_solution: Vec<F>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BoundError {
    /// w is outside the range of Ḡ (rank < W): no contact forces balance it.
    Unbalanced { rank: usize },
}

impl fmt::Display for BoundError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BoundError::Unbalanced { rank } => write!(
                f,
                "the contacts cannot balance this wrench: the grasp matrix has rank {rank} and the wrench is outside its range"
            ),
        }
    }
}
impl std::error::Error for BoundError {}

/// Computes P̄ for the wrench `w` by the chosen route.
pub fn bound<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
    algorithm: Algorithm,
) -> Result<Bound<F>, BoundError> {
    let rank = g.rank();
    if !g.balances(w) {
        return Err(BoundError::Unbalanced { rank });
    }
    let min_norm_solution = g
        .min_norm_solution(w)
        .ok_or(BoundError::Unbalanced { rank })?;
    let topes = topes(g);
    let per_tope: Vec<(SignVector, TopePiece<F>)> = match algorithm {
        Algorithm::Basis => crate::by_basis::tope_pieces(g, w, &topes),
        Algorithm::Simplex => crate::by_simplex::tope_pieces(g, w, &topes),
    };
    // U meets the open orthant iff the piece's relative interior is nonzero on every
    // hyperplane coordinate (a coordinate is nonzero somewhere on a polytope iff at a vertex).
    let hyperplanes = g.hyperplanes();
    let interior_quadrants = per_tope
        .iter()
        .filter(|(_, p)| hyperplanes.iter().all(|&j| p.signs.0[j] != 0))
        .count();
    let pieces = maximal_pieces(per_tope.into_iter().map(|(_, p)| p).collect());
    let vertices: Vec<Vec<F>> = match algorithm {
        Algorithm::Basis => distinct_points(&basic_solutions(g, w)),
        Algorithm::Simplex => {
            let all: BTreeSet<Vec<F>> = pieces
                .iter()
                .flat_map(|p| p.vertices.iter().cloned())
                .collect();
            all.into_iter().collect()
        }
    };
    Ok(Bound {
        rank,
        kernel_dimension: g.active_dim() - rank,
        topes,
        interior_quadrants,
        pieces,
        vertices,
        min_norm_solution,
    })
}

/// A nonempty U ∩ K̄_X, described by either route (the planar and the 3-D engine alike).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TopePiece<F> {
    pub signs: SignVector,
    pub dimension: usize,
    pub facets: Vec<usize>,
    pub vertices: Vec<Vec<F>>,
}

/// Distinct relative-interior sign vectors name distinct sets; a set is contained in another
/// iff its sign vector conforms to the other's. Keep the maximal ones, sorted by sign string.
pub fn maximal_pieces<F: OrderedField>(candidates: Vec<TopePiece<F>>) -> Vec<Piece<F>> {
    let mut by_signs: BTreeMap<String, TopePiece<F>> = BTreeMap::new();
    for c in candidates {
        by_signs.entry(c.signs.to_string()).or_insert(c);
    }
    let all: Vec<SignVector> = by_signs.values().map(|p| p.signs.clone()).collect();
    by_signs
        .into_values()
        .filter(|p| !all.iter().any(|s| *s != p.signs && p.signs.conforms_to(s)))
        .map(|p| Piece {
            signs: p.signs,
            dimension: p.dimension,
            facets: p.facets,
            vertices: p.vertices,
        })
        .collect()
}

/// Dimension of {y : Ḡy = −w, y_j = 0 for j in `zero`} when it is nonempty:
/// (number of free coordinates) − rank of Ḡ on them.
pub(crate) fn affine_hull_dimension<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    zero: &SignVector,
) -> usize {
    let free: Vec<usize> = (0..g.dim()).filter(|&j| zero.0[j] != 0).collect();
    let rows: Vec<Vec<F>> = (0..W)
        .map(|r| free.iter().map(|&j| g.columns[j][r].clone()).collect())
        .collect();
    free.len() - if free.is_empty() { 0 } else { rank(&rows) }
}

/// Affine dimension of a nonempty vertex list.
pub(crate) fn dimension_of<F: OrderedField>(vs: &[&Vec<F>]) -> usize {
    affine_dimension(vs).unwrap_or(0)
}
