//! The bound sharpened by stiffness intervals (Corollary 3.2, docs/math.md fact 6), exactly.
//!
//! # The set
//!
//! With σ_j ∈ I_j = [a_j, b_j] (α coordinates, 0 ≤ a_j ≤ b_j ≤ ∞, b_j > 0) the force changes
//! a stiffness can produce are V_S = {Σ Ḡᵀp : σ_j ∈ I_j ∩ (0, ∞)} (p = −q̇), and, as
//! docs/format.md ("bound report") does for the unrestricted bound, the sharpened bound is
//! taken closed: P̄_S = U ∩ closure(V_S).
//! Per tope X let
//!
//! L_X = {(y, p) : Ḡy = −w, X_j ḡ_j·p ≥ 0, a_j X_j ḡ_j·p ≤ X_j y_j ≤ b_j X_j ḡ_j·p}
//!
//! (no upper inequality when b_j = ∞). Then **P̄_S = ∪_X proj_y L_X**: the lifted cone
//! M_X = {(y, p) : the inequalities of L_X} has a point with every X_j ḡ_j·p > 0 and every
//! σ_j = y_j/ḡ_j·p in I_j ∩ (0, ∞) (p inside the cell, any such σ), and every point of M_X
//! is a limit of such points along the segment towards it, so proj M_X = closure of the part
//! of V_S with p in the open cell of X; every point of V_S has its p in the closure of some
//! cell, hence lies in some proj M_X. Intersecting with U commutes with the projection.
//! Consequences, each a line:
//! - all I_j = [0, ∞]: L_X = (U ∩ K̄_X) × {p : X∘Ḡᵀp ≥ 0}, so P̄_S = P̄ exactly;
//! - I ⊆ I' coordinatewise gives L_X ⊆ L'_X, so P̄_S ⊆ P̄_S' (Corollary 3.2), and P̄_S ⊆ P̄;
//! - every eq.-(25) response y(Σ) with σ_j ∈ I_j lies in P̄_S (p = −q̇ is in some closed cell);
//! - proj L_X ⊆ U ∩ K̄_X is bounded (Prop. 3.1), but may be empty when U ∩ K̄_X is not.
//!
//! Over a convex wrench set W = conv{w_r} the same holds with Ḡy = −Σ_r λ_r w_r, Σλ = 1,
//! λ ≥ 0: still one polyhedron per tope ([`LiftedPieces`]). Linear extremes over P̄_S(W)
//! are therefore LPs, one per tope ([`LiftedPieces::minimize`]), exact and polynomial.
//!
//! # Vertices of a projection ([`sharpened_bound`])
//!
//! Q_X = proj L_X is a polytope; each of its vertices is the projection of a vertex of L_X
//! (the preimage of a vertex of Q_X is a face of L_X, and L_X is pointed: a line in L_X
//! would have Ḡᵀdp = 0, so dp = 0 when rank Ḡ = 3; for rank 2 we add u·p = 0 with Ḡᵀu = 0,
//! which L_X is invariant under). A vertex of L_X has 2k + 3 linearly independent active
//! constraints: the three rows of Ḡy = −w and, per coordinate j, zero, one or two of
//! L_j: X_j y_j ≥ a_j X_j ḡ_j·p, U_j: X_j y_j ≤ b_j X_j ḡ_j·p, S_j: X_j ḡ_j·p ≥ 0. Any two of
//! them say y_j = 0 = ḡ_j·p. So each coordinate is in one *state*:
//!
//! | state | equations | meaning |
//! |---|---|---|
//! | lo / hi | y_j = a_j ḡ_j·p / y_j = b_j ḡ_j·p | σ_j at an end of I_j |
//! | inf | ḡ_j·p = 0 | (σ_j = ∞ when y_j ≠ 0) |
//! | apex | y_j = 0 and ḡ_j·p = 0 | σ_j undetermined |
//! | free | none | σ_j inside I_j |
//!
//! Counting equations, #apex = #free. The normals (0, ḡ_j) of the apex and inf coordinates
//! must be independent, so there are at most 3 of them, and exactly 3 force p = 0; with
//! p = 0 every coordinate with b_j < ∞ has y_j = 0, so those vertices are basic solutions
//! on the columns with b_j = ∞. Otherwise #apex + #inf ≤ rank Ḡ − 1 and the state fixes a
//! square system in p and the ≤ 2 unknown y_j:
//! (Σ_{lo,hi} σ_j ḡ_j ḡ_jᵀ) p + Σ_{free,inf} ḡ_j y_j = −w, ḡ_j·p = 0 (apex, inf).
//! The enumeration solves every such system once for all topes (the states do not depend on
//! X; the signs of ḡ_j·p and y_j then say which topes the point is feasible for, exactly as
//! basic solutions conform to topes), keeps the feasible points, and per tope keeps the
//! members that are not convex combinations of the others (one exact LP each). With only lo
//! and hi states the point is the response to a corner of the box of stiffnesses.
//!
//! **Cost.** The number of systems ([`state_systems`]) is Σ over the states: about
//! (2k)⁴·2^(2k−4)/4 for finite intervals with a < b (k = 3: 3·10³, k = 4: 2.4·10⁴,
//! k = 5: 2·10⁵, k = 6: 1.7·10⁶), each a ≤ 6 × 5 exact solve; then per tope one LP per
//! member. Exponential in k: the enumeration refuses more than [`MAX_STATE_SYSTEMS`]
//! systems with [`StiffnessError::TooLarge`]. Extremes, verdicts and preload scales do not
//! need vertices and have no such limit ([`LiftedPieces`]).
//!
//! # Where the code lives
//!
//! - here: the intervals ([`Intervals`]) and the error ([`StiffnessError`]), which all the
//!   parts use;
//! - `lifted`: the LPs over the lifted pieces ([`LiftedPoint`], [`LiftedPieces`]);
//! - `states`: the state enumeration ([`state_systems`] and the systems it counts), with
//!   the rank-3 line states in `line_states`;
//! - `hull`: the vertices of a finite point set and the piece they span;
//! - `sharpened`: the vertices and pieces of P̄_S ([`SharpenedBound`], [`sharpened_bound`]);
//! - `known`: the response to a known stiffness ([`response_with_motion`], [`rank3`]).

mod hull;
mod known;
mod lifted;
mod line_states;
mod sharpened;
mod states;

pub use known::{rank3, response_with_motion};
pub use lifted::{LiftedPieces, LiftedPoint};
pub use sharpened::{sharpened_bound, sharpened_bound_limited, SharpenedBound};
pub use states::state_systems;

use crate::bound::BoundError;
use polybound_exact::OrderedField;
use std::fmt;

#[cfg(test)]
use crate::linalg::row_reduce;
#[cfg(test)]
use hull::{hull_flags, hull_lp};

/// Most linear systems [`sharpened_bound`] solves before it refuses (k ≤ 6 with two-sided
/// finite intervals, more when some are single values or unbounded).
pub const MAX_STATE_SYSTEMS: u128 = 2_000_000;

/// Stiffness intervals per coordinate (t1, n1, t2, n2, …), in α coordinates: σ_j ∈
/// [lo_j, hi_j], `hi = None` for +∞. Physical stiffness s (per unit displacement along the
/// unit tangent or normal) is s/|n_i|² here.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Intervals<F> {
    pub lo: Vec<F>,
    pub hi: Vec<Option<F>>,
}

impl<F: OrderedField> Intervals<F> {
    /// [0, ∞] for each of `n` coordinates: the unrestricted bound.
    pub fn unrestricted(n: usize) -> Self {
        Intervals {
            lo: vec![F::zero(); n],
            hi: vec![None; n],
        }
    }

    /// Checks 0 ≤ lo ≤ hi and hi > 0 (some positive stiffness in every interval).
    pub fn new(lo: Vec<F>, hi: Vec<Option<F>>) -> Result<Self, String> {
        if lo.len() != hi.len() {
            return Err(format!("{} lower and {} upper bounds", lo.len(), hi.len()));
        }
        for (j, (l, h)) in lo.iter().zip(&hi).enumerate() {
            if l.is_negative() {
                return Err(format!("coordinate {j}: lower bound {l} < 0"));
            }
            if let Some(h) = h {
                if h < l || !h.is_positive() {
                    return Err(format!(
                        "coordinate {j}: [{l}, {h}] holds no positive stiffness"
                    ));
                }
            }
        }
        Ok(Intervals { lo, hi })
    }

    /// σ_j ∈ [s_j, r·s_j]: a ratio bound r ≥ 1 on physical stiffnesses, with s_j = 1/|n_i|²
    /// the α scale of coordinate j. Every Σ whose entries are within a factor r of each other
    /// is a positive multiple of one in this box, and eq. (25) does not see the multiple.
    pub fn ratio(scale: &[F], r: &F) -> Self {
        Intervals {
            lo: scale.to_vec(),
            hi: scale.iter().map(|s| Some(s.clone() * r)).collect(),
        }
    }

    pub fn len(&self) -> usize {
        self.lo.len()
    }
    pub fn is_empty(&self) -> bool {
        self.lo.is_empty()
    }

    /// Every interval is [0, ∞].
    pub fn is_unrestricted(&self) -> bool {
        self.lo.iter().all(|l| l.is_zero()) && self.hi.iter().all(Option::is_none)
    }

    /// σ_j > 0 and σ_j ∈ [lo_j, hi_j] for every j.
    pub fn contains(&self, sigma: &[F]) -> bool {
        sigma.len() == self.len()
            && sigma.iter().enumerate().all(|(j, s)| {
                s.is_positive()
                    && *s >= self.lo[j]
                    && match &self.hi[j] {
                        Some(h) => s <= h,
                        None => true,
                    }
            })
    }

    /// Every interval of `self` lies in the one of `other`.
    pub fn is_subset_of(&self, other: &Intervals<F>) -> bool {
        self.len() == other.len()
            && (0..self.len()).all(|j| {
                self.lo[j] >= other.lo[j]
                    && match (&self.hi[j], &other.hi[j]) {
                        (_, None) => true,
                        (None, Some(_)) => false,
                        (Some(a), Some(b)) => a <= b,
                    }
            })
    }

    /// The stiffness when every interval is a single value.
    pub fn single(&self) -> Option<Vec<F>> {
        (0..self.len())
            .map(|j| match &self.hi[j] {
                Some(h) if *h == self.lo[j] => Some(h.clone()),
                _ => None,
            })
            .collect()
    }
}

/// Why the sharpened bound was not computed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum StiffnessError {
    /// A wrench is outside the range of Ḡ.
    Unbalanced { rank: usize },
    /// The vertex enumeration would solve more than [`MAX_STATE_SYSTEMS`] systems.
    TooLarge { systems: u128, limit: u128 },
    /// The intervals do not match the grasp.
    Intervals(String),
}

impl fmt::Display for StiffnessError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StiffnessError::Unbalanced { rank } => {
                write!(f, "{}", BoundError::Unbalanced { rank: *rank })
            }
            StiffnessError::TooLarge { systems, limit } => write!(
                f,
                "the vertices of the stiffness-sharpened bound need {systems} exact linear solves (exponential in the number of contacts); the limit is {limit}: the pieces and vertices are available for about 6 contacts or fewer, while `check` and `preload` (linear programs, any size) honour the stiffness for every grasp"
            ),
            StiffnessError::Intervals(m) => write!(f, "stiffness intervals: {m}"),
        }
    }
}
impl std::error::Error for StiffnessError {}

impl From<BoundError> for StiffnessError {
    fn from(e: BoundError) -> Self {
        match e {
            BoundError::Unbalanced { rank } => StiffnessError::Unbalanced { rank },
        }
    }
}

#[cfg(test)]
mod tests;
