//! The f64 mirror of the three-dimensional engine (`polybound_geometry` with W = 6,
//! `polybound_signoff::spatial`): the
//! grasp matrix Ḡ (6 × 3k), its rank, the basic solutions and distinct vertices of P̄, the
//! topes of the arrangement {q ∈ R⁶ : ḡ_j · q = 0}, the pieces of P̄ with their dimensions and
//! facets, −Ḡ†w, and the sign-off with circular
//! friction cones. Same questions and conventions as the exact engine (docs/spatial.md),
//! answered in f64; nothing here is certified.
//!
//! # Conventions (docs/spatial.md)
//! Contact i has position p_i, inward normal n_i and tangent frame (u_i, v_i) (orthogonal,
//! right-handed, any nonzero lengths). Coordinates are interleaved per contact
//! (u_i, v_i, n_i): index 3i, 3i + 1, 3i + 2. The column of a direction v at p is
//! (v, p × v). A frictionless contact's u and v columns are zero and *inactive*: its u, v
//! coordinates are identically 0, no basis uses them and their sign in every tope is `0`.
//!
//! # Engine units
//! As in the planar mirror (`prepare`), the data are first brought to O(1) size by exact
//! changes of units that change no answer: torques about the contact centroid c with
//! lengths in units of the spread L = max |p_i − c| (Ḡ ↦ TḠ, w ↦ Tw with T invertible);
//! every active column divided by its length c_j (ŷ_j = c_j y_j); the wrench divided by
//! its length s_w. On output y_j = ŷ_j · s_w / c_j.
//!
//! # Tolerances (the one place for the 3-D mirror), all from ε = [`Tolerances::rel`]
//! Every test compares an O(1) quantity in engine units with ε, as the planar mirror does
//! (and for the same reason: ε = 1e-9 is ~10⁷ unit roundoffs, room for the condition
//! numbers of the small solves, yet far below any feature of data given to a few digits):
//! - **rank**: the number of singular values of the unit-column matrix Ĝ (faer's SVD) that
//!   exceed ε. The planar mirror's rule "r columns are independent iff their r-volume
//!   (|a × b|, |det|) exceeds ε" cannot be checked over all subsets cheaply in R⁶; the
//!   singular values are its matrix form (σ_min of a set of unit columns is ≤ its volume,
//!   σ_r of Ĝ is below ε iff Ĝ is within ε of rank r − 1 in the spectral norm).
//! - **balance**: for r < 6, U is empty iff ŵ is farther than ε from the span of the r left
//!   singular vectors ([`FloatError::Unbalanced`]).
//! - **bases**: a set B of r active columns is a basis iff its r-volume |det R| (Householder
//!   QR of the 6 × r matrix Ĝ_B) exceeds ε — for r = 2, 3 in the plane this is exactly the
//!   planar |a × b| > ε, |det| > ε rule. Its solution (least squares, R y = −Qᵀŵ) is kept
//!   iff |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, |ŷ_B|₁), the planar residual rule.
//! - **zeros and vertices**: per solution ζ(ŷ) = ε · max(1, |ŷ|∞); entries |ŷ_j| ≤ ζ are set
//!   to 0; two solutions are one vertex iff they differ by ≤ ε · max(1, |a|∞, |b|∞) in every
//!   coordinate (the planar `distinct_points`, reused).
//! - **topes**: a sign vector X is a tope iff the cell has margin > ε: the ℓ1 margin
//!   t*(X) = max { min_j X_j ĝ_j · q : |q|₁ ≤ 1 } exceeds ε (the planar rule "ĝ_j is nonzero on
//!   a unit direction x iff |ĝ_j · x| > ε", with the ℓ1 ball so that the test is one LP).
//!   Found incrementally ([`topes3`]); two unit columns with |ĝ_a ∓ ĝ_b|∞ ≤ ε are the same
//!   hyperplane (its sign is copied, no LP).
//! - **pieces**: computed from the snapped vertices as the planar `pieces` module does
//!   (every sign decision exact on snapped values); dimensions and facets use the rank rule
//!   above on the support's unit columns; a tope is an interior quadrant when its
//!   conforming vertices' support covers every active coordinate.
//! - **sign-off** ([`sign_off3`] on the vertex list, [`stream_sign_off3`] folding the basic
//!   solutions as they come, with the same results): physical force scale
//!   F = max(F_y, F_0), the largest |n_i| |Δα_n|, |u_i| |Δα_u|, |v_i| |Δα_v| over the
//!   vertices (F_y) and the same over the preload (F_0). Contact i passes at force
//!   f = α_u u + α_v v + α_n n iff |n_i| α_n ≥ −τ_n and
//!   α_u²|u|² + α_v²|v|² ≤ μ²α_n²|n|² + τ_q, with τ_n = ε(1 + μ_i)F and τ_q = 2ε(1 + μ_i)²F² (a force computed to ≈ εF, squared, moves
//!   by ≈ 2εF²). Cones are closed, so a slack within its tolerance of 0 passes: the exact
//!   verdict of a boundary case is reproduced.
//! - **least preload scale**: per (vertex, contact) the λ ≥ 0 with λf0 + y in the cone are
//!   an interval, from the roots of Aλ² + Bλ + C (closed form, the cancellation-free
//!   variant); coefficients with |A| ≤ ε(1+μ)²F_0², |B| ≤ 2ε(1+μ)²F_0F_y, |C| ≤ ε(1+μ)²F_y²
//!   count as 0, the linear ones as in the planar mirror.
//!
//! # Cost
//! n = 3k columns (n_a active), r = rank ≤ 6. Rank: one SVD, O(n). Bases: C(n_a, r) QR
//! solves of O(36 r) each. Vertices: as the planar `distinct_points`. Topes: incremental,
//! one LP per (tope of the first m hyperplanes, m) whose witness point does not already
//! decide the new sign's other side, each LP m rows × (12 + m) columns: O(Σ_m T_m · LP)
//! with T_m ≤ 2 Σ_{i<6} C(m − 1, i) topes of m hyperplanes (18 804 at k = 6, 89 104 at k = 8).
//! Pieces: O(T · V · n) for the relative interiors, per maximal piece O(n) small SVDs.
//! Measured (test profile, one run, shared machine): k = 4 topes 0.03 s, bases 0.004 s;
//! k = 8 topes 9.7 s (87 392), bases 0.2 s (133 656).
//!
//! # Files
//! One stage a file, named as in the exact engine: `grasp` (validation, engine units,
//! rank and balance, −Ḡ†w), `basic` (the basic solutions), `topes` (the incremental topes
//! and their witnesses), `pieces` (the pieces of P̄), `vertices` (the distinct basic
//! solutions over a wrench set), `cones` (the circular cone conditions and the λ interval of
//! one cone) and `evaluate` (the sign-off and the least preload scale). Here: the shared
//! types, the tolerances above, and [`bound3`], which runs the first four stages.

mod basic;
mod cones;
mod evaluate;
mod grasp;
mod pieces;
mod stream;
mod topes;
mod vertices;

pub use basic::basic_solutions3;
pub use cones::Cone3Inequality;
pub use evaluate::{
    sign_off3, FloatExtremes3, FloatPreloadScale3, FloatSetup3, FloatSignoff3, FloatViolation3,
};
pub use grasp::{grasp_matrix3, rank3};
pub use stream::{stream_sign_off3, FloatStreamSignoff3};
pub use topes::topes3;
pub use vertices::{vertices3, FloatVertex3};

use crate::basis::{distinct_points, ranked_members, sorted_with_ranks};
use crate::{FloatError, FloatLeanBound, FloatLeanPiece, Tolerances};
use basic::basic_solutions_prepared;
use grasp::{check_tolerance, min_norm_prepared, prepare, rank_and_balance};
use pieces::pieces_prepared;
use topes::topes_prepared;

// The unit tests (`tests.rs`, `use super::*`) reach these private helpers through here.
#[cfg(test)]
use {
    basic::for_each_basic_solution, basic::for_each_basic_solution_plain, basic::solve_basis,
    cones::roots, grasp::cross, grasp::Prepared3, topes::cell_witness,
    vertices::vertices3_all_pairs,
};

/// A 6-vector: a wrench (f, τ) or a column of Ḡ.
pub type V6 = [f64; 6];

/// One contact in three dimensions (values as the exact engine has them, rounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatContact3 {
    pub position: [f64; 3],
    /// Into the object, any nonzero length.
    pub normal: [f64; 3],
    /// (u, v): orthogonal to the normal and to each other, right-handed.
    pub tangents: [[f64; 3]; 2],
    pub frictionless: bool,
}

/// k contacts in three dimensions.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatGrasp3 {
    pub contacts: Vec<FloatContact3>,
}

/// A basis (active column indices, ascending) and its basic solution y (length 3k).
pub type BasisSolution3 = (Vec<usize>, Vec<f64>);

/// The float bound for one wrench: rank, topes, vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatBound3 {
    pub contacts: usize,
    pub rank: usize,
    /// Active coordinates (3k minus two per frictionless contact) minus the rank.
    pub kernel_dimension: usize,
    /// Sign strings over `+-0` (`0` exactly at inactive coordinates), sorted.
    pub topes: Vec<String>,
    /// Every accepted basis and its solution, in lexicographic order of the basis.
    pub basic_solutions: Vec<BasisSolution3>,
    /// The distinct vertices of P̄, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
    /// Topes whose open orthant (over the active coordinates) U meets.
    pub interior_quadrants: usize,
    /// Maximal pieces U ∩ K̄_X, sorted by `signs` (byte order `+` < `-` < `0`).
    pub pieces: Vec<FloatPiece3>,
    /// −Ḡ†w, the minimum-norm point of U (faer's SVD of TḠ restricted to the rank).
    pub min_norm_solution: Vec<f64>,
}

/// One maximal piece of P̄ (as the planar `FloatPiece`).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPiece3 {
    /// Relative-interior signs over `+-0`.
    pub signs: String,
    /// Affine dimension: |support| − rank(Ĝ_support).
    pub dimension: usize,
    /// Coordinates j whose face {y_j = 0} is nonempty and of dimension one less.
    pub facets: Vec<usize>,
    /// Vertices, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
}

/// Rank, topes, basic solutions and distinct vertices of P̄ for one wrench: [`lean_bound3`]
/// with every piece's vertex list written out and the basic solutions kept.
pub fn bound3(g: &FloatGrasp3, wrench: V6, tol: &Tolerances) -> Result<FloatBound3, FloatError> {
    let mut basic_solutions = Vec::new();
    let (lean, min_norm_solution) = lean_parts3(g, wrench, tol, Some(&mut basic_solutions))?;
    let pieces = lean
        .pieces
        .iter()
        .map(|p| FloatPiece3 {
            signs: p.signs.clone(),
            dimension: p.dimension,
            facets: p.facets.clone(),
            vertices: lean.piece_vertices(p).cloned().collect(),
        })
        .collect();
    Ok(FloatBound3 {
        contacts: lean.contacts,
        rank: lean.rank,
        kernel_dimension: lean.kernel_dimension,
        topes: lean.topes,
        basic_solutions,
        vertices: lean.vertices,
        interior_quadrants: lean.interior_quadrants,
        pieces,
        min_norm_solution,
    })
}

/// P̄ with each piece's vertices as indices into the sorted distinct vertices, held once
/// (the planar [`crate::lean_bound`]'s shape), and −Ḡ†w: what a report too large to hold
/// is written from, one piece at a time. The topes, pieces and values of [`bound3`]
/// without the basic solutions and without a vertex list per piece.
pub fn lean_bound3(
    g: &FloatGrasp3,
    wrench: V6,
    tol: &Tolerances,
) -> Result<(FloatLeanBound, Vec<f64>), FloatError> {
    lean_parts3(g, wrench, tol, None)
}

/// [`lean_bound3`], and the basic solutions in user units into `keep` when given. Errors
/// in one order for both: −Ḡ†w, the vertices, then the basic solutions overflowing f64.
fn lean_parts3(
    g: &FloatGrasp3,
    wrench: V6,
    tol: &Tolerances,
    keep: Option<&mut Vec<BasisSolution3>>,
) -> Result<(FloatLeanBound, Vec<f64>), FloatError> {
    let eps = check_tolerance(tol)?;
    let prep = prepare(g, Some(wrench))?;
    let rank = rank_and_balance(&prep, eps, true)?;
    let topes = topes_prepared(&prep, eps);
    let solutions = basic_solutions_prepared(&prep, rank, eps);
    let engine_vertices = distinct_points(&solutions, eps);
    let user: Vec<Vec<f64>> = engine_vertices
        .iter()
        .map(|v| prep.to_user_units(v))
        .collect();
    let (interior_quadrants, raw_pieces) = pieces_prepared(&prep, &engine_vertices, &topes, eps);
    let (vertices, rank_of) = sorted_with_ranks(user);
    let pieces = raw_pieces
        .into_iter()
        .map(|(signs, dimension, facets, ids)| FloatLeanPiece {
            signs,
            dimension,
            facets,
            members: ranked_members(&ids, &rank_of),
        })
        .collect();
    let min_norm_solution = min_norm_prepared(&prep, rank)?;
    ensure_finite(min_norm_solution.iter())?;
    ensure_finite(vertices.iter().flatten())?;
    match keep {
        Some(keep) => {
            keep.extend(
                solutions
                    .into_iter()
                    .map(|s| (s.basis, prep.to_user_units(&s.y))),
            );
            ensure_finite(keep.iter().flat_map(|(_, y)| y.iter()))?;
        }
        None => {
            for s in &solutions {
                ensure_finite(prep.to_user_units(&s.y).iter())?;
            }
        }
    }
    let lean = FloatLeanBound {
        contacts: prep.k,
        rank,
        kernel_dimension: prep.active.iter().filter(|a| **a).count() - rank,
        topes,
        interior_quadrants,
        pieces,
        vertices,
    };
    Ok((lean, min_norm_solution))
}

fn ensure_finite<'a>(mut values: impl Iterator<Item = &'a f64>) -> Result<(), FloatError> {
    if values.all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(FloatError::NonFinite(
            "a vertex overflows f64 in the caller's units".into(),
        ))
    }
}

#[cfg(test)]
mod tests;
