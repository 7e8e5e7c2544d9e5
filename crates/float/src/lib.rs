//! Floating-point (f64) mirror of the exact polybound engine.
//!
//! Same questions, same answers in meaning, computed in f64 for speed: given k planar
//! frictional contacts ([`FloatGrasp`]) and an external wrench w, [`bound`] computes the
//! polyhedral bound P̄ = U ∩ closure(V) of Rimon, Burdick and Omata (2005) on the contact
//! force changes: the topes of the arrangement {ḡ_j · q = 0}, the pieces U ∩ K̄_X, their
//! dimensions and facets, and the vertices of P̄. Plain data in, plain data out; nothing
//! here is exact, so certificates come from the exact engine.
//!
//! # Conventions (docs/format.md, "Conventions")
//! Contact i (0-based) has position p_i, normal n_i pointing into the object (any
//! nonzero length) and tangent t_i = (n_y, −n_x). Coordinates are interleaved: index 2i is
//! t_{i+1}, index 2i+1 is n_{i+1}. The column of Ḡ for direction v at p is
//! (v_x, v_y, p_x v_y − p_y v_x). U = {y ∈ R^{2k} : Ḡ y = −w}. Sign vectors are strings
//! over `+ - 0`, one character per coordinate.
//!
//! # Pipeline
//! 1. Topes by the lexicographic-sign enumeration over pairs of planes (`topes`), O(k³),
//!    no 2^(2k) search.
//! 2. Basic solutions over all bases of r = rank(Ḡ) columns (`basis`), O(k³); their
//!    distinct values are the vertices of P̄ (docs/math.md fact 3).
//! 3. For each tope X, the vertices conforming to X are those of Q_X = U ∩ K̄_X; their
//!    support gives the relative-interior signs, and the maximal ones are the pieces
//!    (`pieces`). [`quadrant_feasible`] answers the same emptiness question by a 3-row LP
//!    ([`simplex`]); [`feasibility_disagreements`] compares the two.
//!
//! # Tolerance policy (the one place)
//! There is a single knob, [`Tolerances::rel`] = ε (default 1e-9), and it is only ever
//! compared against quantities that are O(1) because the data are first brought to
//! *engine units* (exact changes of units that change no answer; see `prepare`):
//! torques about the contact centroid with lengths in units of the contact spread, every
//! column ĝ_j of Ḡ scaled to unit length, the wrench scaled to unit length. A coordinate
//! becomes ŷ_j = y_j |Tḡ_j| / |Tw| (a wrench magnitude relative to the wrench's). Then:
//! - a column is nonzero on a unit direction x iff |ĝ_j · x| > ε (topes);
//! - two columns are independent iff |ĝ_i × ĝ_j| > ε, three iff |det| > ε; the rank of
//!   any set of columns is the size of its largest independent subset by these tests;
//! - a rank-2 grasp is balanced iff ŵ is within ε of the column plane, else
//!   [`FloatError::Unbalanced`];
//! - a basic solution is kept iff |Ĝ_B ŷ_B + ŵ| ≤ ε · max(1, |ŷ_B|₁);
//! - each basic solution has its own zero threshold ζ(ŷ) = ε · max(1, |ŷ|∞) (its rounding
//!   errors scale with its own size; one ill-conditioned basis with a huge vertex must
//!   not blur the others): entries |ŷ_j| ≤ ζ(ŷ) are set to exactly 0, and two basic
//!   solutions a, b are the same vertex iff they differ by ≤ ε · max(1, |a|∞, |b|∞) in
//!   every coordinate. After this snap, every sign, conformity and support decision is
//!   exact on the snapped values;
//! - the simplex method uses ε for pivots and reduced costs, ε · max(1, |b|₁) for
//!   feasibility (see [`simplex`]);
//! - sign-off (friction-cone slacks, preload scales, rule (18)): ε relative to the
//!   sign-off's physical force scale, defined in [`signoff`]'s module doc ("Tolerances"),
//!   explained for users in docs/signoff.md ("Float engine").
//!
//! Output never holds NaN, infinities or −0: non-finite input, zero normals and
//! overflowing data are [`FloatError`]s, and no function panics.

mod basis;
mod pieces;
mod prepare;
pub mod signoff;
pub mod simplex;
pub mod spatial;
mod svd;
mod topes;
mod vec3;

use prepare::Prepared;
use serde::{Deserialize, Serialize};
use std::fmt;

/// k contacts; normals point into the object and need not be unit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FloatGrasp {
    pub positions: Vec<[f64; 2]>,
    pub normals: Vec<[f64; 2]>,
}

/// All tolerances of the crate, in one place (see the crate doc for where `rel` is used).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Tolerances {
    /// Relative tolerance ε, compared against O(1) quantities in engine units. Must be
    /// finite and in [0, 1).
    pub rel: f64,
}

impl Default for Tolerances {
    /// ε = 1e-9: about 10⁷ times f64's unit roundoff, which leaves room for the
    /// condition numbers of the 3 × 3 solves, yet far below any geometric feature a
    /// grasp given to a few significant digits can have.
    fn default() -> Self {
        Tolerances { rel: 1e-9 }
    }
}

/// One maximal piece U ∩ K̄_X of P̄.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloatPiece {
    /// Sign vector of the piece's relative interior (`0` where it lies in y_j = 0).
    pub signs: String,
    /// Affine dimension.
    pub dimension: usize,
    /// 0-based coordinates j whose face {y_j = 0} has dimension `dimension − 1`. An empty
    /// face is never a facet (so a point piece has none).
    pub facets: Vec<usize>,
    /// Vertices, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
}

/// The polyhedral bound P̄ for one wrench.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FloatBound {
    pub contacts: usize,
    pub rank: usize,
    /// 2k − rank.
    pub kernel_dimension: usize,
    /// Sign strings over `+-`, sorted.
    pub topes: Vec<String>,
    /// Number of topes whose open orthant U meets.
    pub interior_quadrants: usize,
    /// Maximal pieces, sorted by `signs` (byte order: `+` < `-` < `0`).
    pub pieces: Vec<FloatPiece>,
    /// The distinct vertices of P̄, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
}

/// Why a computation was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum FloatError {
    /// NaN or infinite input, or data whose products overflow f64; names the field.
    NonFinite(String),
    /// The normal of contact i (0-based) is (0, 0).
    ZeroNormal(usize),
    /// rank(Ḡ) < 3 and w is not in the range of Ḡ: U is empty.
    Unbalanced,
    /// Fewer than two contacts (the count is given).
    TooFewContacts(usize),
    /// `positions` and `normals` have different lengths.
    LengthMismatch { positions: usize, normals: usize },
    /// `Tolerances::rel` is not finite or not in [0, 1).
    InvalidTolerance(String),
    /// Malformed input to a helper (a sign string, an LP).
    InvalidInput(String),
    /// faer's SVD did not converge.
    NoConvergence,
}

impl fmt::Display for FloatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FloatError::NonFinite(what) => write!(f, "non-finite value: {what}"),
            FloatError::ZeroNormal(i) => write!(f, "contact {} has a zero normal", i + 1),
            FloatError::Unbalanced => write!(
                f,
                "the grasp matrix has rank 2 and the wrench is not in its range: no contact forces balance it"
            ),
            FloatError::TooFewContacts(k) => write!(f, "{k} contact(s) given, at least 2 are needed"),
            FloatError::LengthMismatch { positions, normals } => {
                write!(f, "{positions} positions but {normals} normals")
            }
            FloatError::InvalidTolerance(what) => write!(f, "invalid tolerance: {what}"),
            FloatError::InvalidInput(what) => write!(f, "invalid input: {what}"),
            FloatError::NoConvergence => write!(f, "the singular value decomposition did not converge"),
        }
    }
}

impl std::error::Error for FloatError {}

/// The 2k columns ḡ_j of Ḡ in the caller's frame, interleaved (t_1, n_1, …, t_k, n_k).
/// Invalid input (see [`try_grasp_matrix`]) gives an empty vector, never NaN.
pub fn grasp_matrix(g: &FloatGrasp) -> Vec<[f64; 3]> {
    try_grasp_matrix(g).unwrap_or_default()
}

/// [`grasp_matrix`] with the reason when the grasp is invalid or its columns overflow.
pub fn try_grasp_matrix(g: &FloatGrasp) -> Result<Vec<[f64; 3]>, FloatError> {
    prepare::check_grasp(g)?;
    let cols = prepare::user_columns(g);
    if cols.iter().flatten().all(|x| x.is_finite()) {
        Ok(cols)
    } else {
        Err(FloatError::NonFinite(
            "a column of the grasp matrix overflows f64".into(),
        ))
    }
}

/// Validated engine-unit data, the rank, and (for rank 2) the balance check.
fn prepare_balanced(
    g: &FloatGrasp,
    wrench: [f64; 3],
    eps: f64,
) -> Result<(Prepared, usize), FloatError> {
    let prep = prepare::prepare(g, Some(wrench))?;
    let rank = basis::rank(&prep, eps);
    basis::check_balanced(&prep, rank, eps)?;
    Ok((prep, rank))
}

/// A basis (column indices, ascending) and its basic solution y (length 2k).
pub type BasisSolution = (Vec<usize>, Vec<f64>);

/// Every basis B (r = rank(Ḡ) independent columns, indices ascending) whose solution of
/// Ḡ_B y_B = −w is accepted, with that solution y (zero off B), in lexicographic order of
/// B. Not deduplicated: a degenerate vertex appears once per basis that yields it.
/// Entries judged zero (see the crate doc) are exactly 0.
pub fn basic_solutions(
    g: &FloatGrasp,
    wrench: [f64; 3],
    tol: &Tolerances,
) -> Result<Vec<BasisSolution>, FloatError> {
    let eps = prepare::check_tolerances(tol)?;
    let (prep, rank) = prepare_balanced(g, wrench, eps)?;
    let solutions = basis::basic_solutions(&prep, rank, eps);
    let out: Vec<BasisSolution> = solutions
        .into_iter()
        .map(|s| {
            let y = prep.to_user_units(&s.y);
            (s.basis, y)
        })
        .collect();
    ensure_finite(out.iter().flat_map(|(_, y)| y.iter()))?;
    Ok(out)
}

/// The topes of the arrangement {q : ḡ_j · q = 0}: sign strings over `+-`, sorted.
/// They do not depend on the wrench.
pub fn topes(g: &FloatGrasp, tol: &Tolerances) -> Result<Vec<String>, FloatError> {
    let eps = prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, None)?;
    Ok(topes::enumerate_topes(&prep.cols, eps))
}

/// A maximal piece with its vertices given by index into [`FloatLeanBound::vertices`].
#[derive(Clone, Debug, PartialEq)]
pub struct FloatLeanPiece {
    pub signs: String,
    pub dimension: usize,
    pub facets: Vec<usize>,
    /// Indices into the sorted vertex list, ascending: the piece's vertices in
    /// [`FloatPiece::vertices`]' order.
    pub members: Vec<usize>,
}

/// [`FloatBound`] with each piece's vertices as indices, the distinct vertices held once:
/// what a report too large to hold is written from, one piece at a time.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatLeanBound {
    pub contacts: usize,
    pub rank: usize,
    pub kernel_dimension: usize,
    pub topes: Vec<String>,
    pub interior_quadrants: usize,
    pub pieces: Vec<FloatLeanPiece>,
    /// The distinct vertices of P̄, sorted lexicographically by value.
    pub vertices: Vec<Vec<f64>>,
}

impl FloatLeanBound {
    /// The vertices of a piece, in order.
    pub fn piece_vertices<'a>(
        &'a self,
        p: &'a FloatLeanPiece,
    ) -> impl Iterator<Item = &'a Vec<f64>> {
        p.members.iter().map(|&r| &self.vertices[r])
    }
}

/// The polyhedral bound P̄ for the wrench (see the crate doc for the method): [`lean_bound`]
/// with every piece's vertex list written out, O(Σ_X V_X · k) more (Σ_X V_X = 916 002 for
/// V = 9 880 at k = 20).
pub fn bound(g: &FloatGrasp, wrench: [f64; 3], tol: &Tolerances) -> Result<FloatBound, FloatError> {
    let lean = lean_bound(g, wrench, tol)?;
    let pieces = lean
        .pieces
        .iter()
        .map(|p| FloatPiece {
            signs: p.signs.clone(),
            dimension: p.dimension,
            facets: p.facets.clone(),
            vertices: lean.piece_vertices(p).cloned().collect(),
        })
        .collect();
    Ok(FloatBound {
        contacts: lean.contacts,
        rank: lean.rank,
        kernel_dimension: lean.kernel_dimension,
        topes: lean.topes,
        interior_quadrants: lean.interior_quadrants,
        pieces,
        vertices: lean.vertices,
    })
}

/// P̄ with the pieces' vertices by index. O(k³) for topes and bases, O(s · (log s + w · k))
/// to merge the s basic solutions into V vertices (`basis::distinct_points`),
/// O(topes × V × ⌈2k/64⌉) plus the facet tests for the pieces (`pieces::build`, which
/// refers to vertices by index), O(V log V · 2k) to sort the vertices.
pub fn lean_bound(
    g: &FloatGrasp,
    wrench: [f64; 3],
    tol: &Tolerances,
) -> Result<FloatLeanBound, FloatError> {
    let eps = prepare::check_tolerances(tol)?;
    let (prep, rank) = prepare_balanced(g, wrench, eps)?;
    let topes = topes::enumerate_topes(&prep.cols, eps);
    let solutions = basis::basic_solutions(&prep, rank, eps);
    let engine_vertices = basis::distinct_points(&solutions, eps);
    let piece_set = pieces::build(&prep.cols, &engine_vertices, &topes, eps);

    let user_vertices: Vec<Vec<f64>> = engine_vertices
        .iter()
        .map(|v| prep.to_user_units(v))
        .collect();
    ensure_finite(user_vertices.iter().flatten())?;
    // Pieces hold vertex indices: their ranks in the sorted vertex list.
    let (vertices, rank_of) = basis::sorted_with_ranks(user_vertices);
    let pieces = piece_set
        .pieces
        .into_iter()
        .map(|p| FloatLeanPiece {
            members: basis::ranked_members(&p.vertex_ids, &rank_of),
            signs: p.signs,
            dimension: p.dimension,
            facets: p.facets,
        })
        .collect();
    Ok(FloatLeanBound {
        contacts: prep.k,
        rank,
        kernel_dimension: 2 * prep.k - rank,
        topes,
        interior_quadrants: piece_set.interior_quadrants,
        pieces,
        vertices,
    })
}

/// −Ḡ†w, the minimum-norm point of U, via faer's SVD. `Unbalanced` if U is empty.
pub fn min_norm_solution(g: &FloatGrasp, wrench: [f64; 3]) -> Result<Vec<f64>, FloatError> {
    let eps = Tolerances::default().rel;
    let (prep, rank) = prepare_balanced(g, wrench, eps)?;
    svd::min_norm_solution(&prep, rank)
}

/// An orthonormal basis of ker Ḡ: the m = 2k − rank columns of E, each of length 2k,
/// via faer's SVD with the default tolerances. Invalid input gives an empty vector.
pub fn kernel_basis(g: &FloatGrasp) -> Vec<Vec<f64>> {
    try_kernel_basis(g).unwrap_or_default()
}

/// [`kernel_basis`] with the reason when the grasp is invalid.
pub fn try_kernel_basis(g: &FloatGrasp) -> Result<Vec<Vec<f64>>, FloatError> {
    let prep = prepare::prepare(g, None)?;
    let rank = basis::rank(&prep, Tolerances::default().rel);
    svd::kernel_basis(&prep, rank)
}

/// Is U ∩ K̄_X nonempty, for X given over `+ - 0` (`0`: y_j = 0)? Decided by the 3-row LP
/// {Ĝ diag(X) x = −ŵ, x ≥ 0} in engine units (Farkas, docs/math.md fact 2). Invalid
/// input (bad grasp, wrench, tolerance or sign string) and LP stalls answer `false`.
pub fn quadrant_feasible(g: &FloatGrasp, w: [f64; 3], signs: &str, tol: &Tolerances) -> bool {
    try_quadrant_feasible(g, w, signs, tol).unwrap_or(false)
}

/// [`quadrant_feasible`] with the reason when the input is invalid.
pub fn try_quadrant_feasible(
    g: &FloatGrasp,
    w: [f64; 3],
    signs: &str,
    tol: &Tolerances,
) -> Result<bool, FloatError> {
    prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, Some(w))?;
    let x = parse_signs(signs, prep.cols.len())?;
    Ok(quadrant_lp_feasible(&prep, &x, tol))
}

/// The 3-row LP of [`quadrant_feasible`] on prepared data. O(k) per pivot.
fn quadrant_lp_feasible(prep: &Prepared, signs: &[f64], tol: &Tolerances) -> bool {
    let columns: Vec<[f64; 3]> = prep
        .cols
        .iter()
        .zip(signs)
        .filter(|(_, &s)| s != 0.0)
        .map(|(g, &s)| vec3::scale(*g, s))
        .collect();
    let a: Vec<Vec<f64>> = (0..3)
        .map(|r| columns.iter().map(|c| c[r]).collect())
        .collect();
    let b: Vec<f64> = prep.wrench.iter().map(|w| -w).collect();
    simplex::is_feasible(&a, &b, tol).unwrap_or(false)
}

/// Topes X for which the vertex-based answer of [`bound`] (some vertex of P̄ conforms
/// to X) and the LP of [`quadrant_feasible`] disagree about U ∩ K̄_X ≠ ∅. Empty when
/// the two methods agree, which they should; a cross-check for tests and debugging.
pub fn feasibility_disagreements(
    g: &FloatGrasp,
    w: [f64; 3],
    tol: &Tolerances,
) -> Result<Vec<String>, FloatError> {
    let eps = prepare::check_tolerances(tol)?;
    let (prep, rank) = prepare_balanced(g, w, eps)?;
    let solutions = basis::basic_solutions(&prep, rank, eps);
    let vertices = basis::distinct_points(&solutions, eps);
    let mut disagreements = Vec::new();
    for tope in topes::enumerate_topes(&prep.cols, eps) {
        let by_vertices = vertices
            .iter()
            .any(|v| pieces::conforms(v, tope.as_bytes()));
        let x = parse_signs(&tope, prep.cols.len())?;
        if by_vertices != quadrant_lp_feasible(&prep, &x, tol) {
            disagreements.push(tope);
        }
    }
    Ok(disagreements)
}

/// A sign string of the right length over `+ - 0`, as ±1 / 0.
fn parse_signs(signs: &str, len: usize) -> Result<Vec<f64>, FloatError> {
    let parsed: Option<Vec<f64>> = signs
        .chars()
        .map(|c| match c {
            '+' => Some(1.0),
            '-' => Some(-1.0),
            '0' => Some(0.0),
            _ => None,
        })
        .collect();
    match parsed {
        Some(x) if x.len() == len => Ok(x),
        _ => Err(FloatError::InvalidInput(format!(
            "sign string {signs:?}: expected {len} characters from \"+-0\""
        ))),
    }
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
