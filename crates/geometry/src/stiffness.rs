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
//! Why one file: not yet split; candidates: its three sections — the LPs over the lifted
//! pieces (`LiftedPoint`, `LiftedPieces`), the vertices by the state enumeration
//! (`state_systems`, `enumerate`, `line_states`, the hull helpers, `sharpened_bound`) and the
//! known stiffness (`response_with_motion`, `rank3`) — with `Intervals` and `StiffnessError`,
//! which all three use, and the derivation above staying here.

use crate::basic::basic_solutions;
use crate::bound::{Bound, BoundError, Piece};
use crate::grasp::GraspMatrix;
use crate::linalg::{affine_dimension, cross, det3, dot3, null_space, rank, row_reduce};
use crate::signs::{sign_of, SignVector};
use crate::topes::topes;
use polybound_exact::OrderedField;
use polybound_simplex::{feasible_point, Outcome, Problem, Relation, Sense};
use std::collections::{BTreeMap, BTreeSet};
use std::fmt;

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

// ---------------------------------------------------------------------------------------
// Linear programs over the lifted pieces.

/// An optimum of a linear function of y over P̄_S(W), or a point of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LiftedPoint<F> {
    /// The tope X whose lifted piece holds the point.
    pub tope: SignVector,
    /// The force change.
    pub y: Vec<F>,
    /// p = −q̇: y_j = σ_j ḡ_j·p with σ_j ∈ I_j where ḡ_j·p ≠ 0.
    pub p: [F; 3],
    /// Weights of the wrench vertices: the point's wrench is Σ λ_r w_r = −Ḡy.
    pub lambda: Vec<F>,
}

impl<F: OrderedField> LiftedPoint<F> {
    /// The wrench vertex r when λ = e_r.
    pub fn wrench_vertex(&self) -> Option<usize> {
        let mut nonzero = self.lambda.iter().enumerate().filter(|(_, l)| !l.is_zero());
        match (nonzero.next(), nonzero.next()) {
            (Some((r, _)), None) => Some(r),
            _ => None,
        }
    }
}

/// The lifted polyhedra L_X(W) of every tope X whose piece is nonempty, as exact LPs.
///
/// Variables (a smaller LP than one in (y, p, λ)): p (free), e_j ≥ 0 for each coordinate
/// with a_j < b_j, and λ ≥ 0, with y_j = a_j ḡ_j·p + X_j e_j, so X_j y_j = a_j s_j + e_j for
/// s_j = X_j ḡ_j·p. The constraints of L_X(W) become
/// (Σ_j a_j ḡ_j ḡ_jᵀ) p + Σ_j X_j ḡ_j e_j + Σ_r λ_r w_r = 0, Σ_r λ_r = 1,
/// e_j ≤ (b_j − a_j) s_j (b_j finite; it implies s_j ≥ 0) and s_j ≥ 0 (b_j = ∞ or a_j = b_j).
#[derive(Clone, Debug)]
pub struct LiftedPieces<F> {
    n: usize,
    /// Coordinate → index of its e variable.
    e_of: Vec<Option<usize>>,
    lo: Vec<F>,
    columns: Vec<[F; 3]>,
    wrenches: Vec<[F; 3]>,
    /// (tope, its LP without objective), for the nonempty pieces only, in tope order.
    pieces: Vec<(SignVector, Problem<F>)>,
    /// Number of topes of the arrangement.
    pub topes: usize,
    /// LPs solved so far (feasibility included).
    lps: std::cell::Cell<usize>,
}

fn e_variables<F: OrderedField>(iv: &Intervals<F>) -> (Vec<Option<usize>>, usize) {
    let mut next = 3;
    let e_of = (0..iv.len())
        .map(|j| match &iv.hi[j] {
            Some(h) if *h == iv.lo[j] => None,
            _ => {
                next += 1;
                Some(next - 1)
            }
        })
        .collect();
    (e_of, next)
}

/// L_X(W) as a [`Problem`] in the variables of [`LiftedPieces`].
fn lifted_problem<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    x: &SignVector,
    wrenches: &[[F; 3]],
) -> Problem<F> {
    let n = g.dim();
    let (e_of, first_lambda) = e_variables(iv);
    let nr = wrenches.len();
    let mut lp = Problem::new(first_lambda + nr);
    for v in 0..3 {
        lp.set_free(v);
    }
    let cols = &g.columns;
    for row in 0..3 {
        let mut c: Vec<(usize, F)> = Vec::new();
        for v in 0..3 {
            let m = (0..n).fold(F::zero(), |s, j| {
                if iv.lo[j].is_zero() || cols[j][row].is_zero() || cols[j][v].is_zero() {
                    s
                } else {
                    s + iv.lo[j].clone() * &cols[j][row] * &cols[j][v]
                }
            });
            if !m.is_zero() {
                c.push((v, m));
            }
        }
        for j in 0..n {
            if let Some(e) = e_of[j] {
                if !cols[j][row].is_zero() {
                    c.push((e, F::from_i64(x.0[j] as i64) * &cols[j][row]));
                }
            }
        }
        c.extend(
            wrenches
                .iter()
                .enumerate()
                .filter(|(_, w)| !w[row].is_zero())
                .map(|(r, w)| (first_lambda + r, w[row].clone())),
        );
        lp.add_constraint(c, Relation::Eq, F::zero());
    }
    lp.add_constraint(
        (0..nr).map(|r| (first_lambda + r, F::one())).collect(),
        Relation::Eq,
        F::one(),
    );
    for j in 0..n {
        let s = F::from_i64(x.0[j] as i64);
        // c · s_j = c X_j ḡ_j·p
        let sj = |c: F| -> Vec<(usize, F)> {
            (0..3)
                .filter(|&v| !cols[j][v].is_zero())
                .map(|v| (v, c.clone() * &s * &cols[j][v]))
                .collect()
        };
        match (&iv.hi[j], e_of[j]) {
            (Some(h), Some(e)) => {
                let mut row = sj(h.clone() - &iv.lo[j]);
                row.push((e, -F::one()));
                lp.add_constraint(row, Relation::Ge, F::zero());
            }
            _ => lp.add_constraint(sj(F::one()), Relation::Ge, F::zero()),
        }
    }
    lp
}

impl<F: OrderedField> LiftedPieces<F> {
    /// The nonempty lifted pieces over conv(`wrenches`) (one feasibility LP per tope).
    pub fn new(
        g: &GraspMatrix<F>,
        iv: &Intervals<F>,
        wrenches: &[[F; 3]],
    ) -> Result<Self, StiffnessError> {
        let n = g.dim();
        if iv.len() != n {
            return Err(StiffnessError::Intervals(format!(
                "{} intervals for {n} coordinates",
                iv.len()
            )));
        }
        assert!(!wrenches.is_empty(), "LiftedPieces: no wrench");
        if wrenches.iter().any(|w| !g.balances(w)) {
            return Err(StiffnessError::Unbalanced { rank: g.rank() });
        }
        let all = topes(g);
        let count = all.len();
        let mut pieces = Vec::new();
        for x in all {
            let lp = lifted_problem(g, iv, &x, wrenches);
            if matches!(lp.solve(), Outcome::Optimal(_)) {
                pieces.push((x, lp));
            }
        }
        Ok(LiftedPieces {
            n,
            e_of: e_variables(iv).0,
            lo: iv.lo.clone(),
            columns: g.columns.clone(),
            wrenches: wrenches.to_vec(),
            lps: std::cell::Cell::new(count),
            pieces,
            topes: count,
        })
    }

    /// The topes whose sharpened piece is nonempty.
    pub fn nonempty_topes(&self) -> impl Iterator<Item = &SignVector> {
        self.pieces.iter().map(|(x, _)| x)
    }

    pub fn wrenches(&self) -> &[[F; 3]] {
        &self.wrenches
    }

    /// LPs solved so far.
    pub fn lps(&self) -> usize {
        self.lps.get()
    }

    fn first_lambda(&self) -> usize {
        3 + self.e_of.iter().flatten().count()
    }

    /// y_j as a linear form in the LP's variables, for tope x.
    fn y_form(&self, x: &SignVector, j: usize) -> Vec<(usize, F)> {
        let mut v: Vec<(usize, F)> = Vec::new();
        if !self.lo[j].is_zero() {
            for a in 0..3 {
                if !self.columns[j][a].is_zero() {
                    v.push((a, self.lo[j].clone() * &self.columns[j][a]));
                }
            }
        }
        if let Some(e) = self.e_of[j] {
            v.push((e, F::from_i64(x.0[j] as i64)));
        }
        v
    }

    /// c·y as a linear form in the LP's variables.
    fn objective(&self, x: &SignVector, c: &[(usize, F)]) -> Vec<(usize, F)> {
        let mut out: Vec<(usize, F)> = Vec::new();
        for (j, cj) in c {
            for (v, a) in self.y_form(x, *j) {
                out.push((v, a * cj));
            }
        }
        out
    }

    fn point(&self, x: &SignVector, v: &[F]) -> LiftedPoint<F> {
        let p = [v[0].clone(), v[1].clone(), v[2].clone()];
        let y = (0..self.n)
            .map(|j| {
                self.y_form(x, j)
                    .iter()
                    .fold(F::zero(), |s, (i, a)| s + a.clone() * &v[*i])
            })
            .collect();
        LiftedPoint {
            tope: x.clone(),
            y,
            p,
            lambda: v[self.first_lambda()..].to_vec(),
        }
    }

    /// The minimum of c·y over each nonempty piece, in tope order: (value, minimiser).
    pub fn minimize_each(&self, c: &[(usize, F)]) -> Vec<(F, LiftedPoint<F>)> {
        let mut out = Vec::new();
        for (x, lp) in &self.pieces {
            let mut lp = lp.clone();
            lp.set_objective(Sense::Minimize, self.objective(x, c));
            self.lps.set(self.lps.get() + 1);
            match lp.solve() {
                Outcome::Optimal(s) => out.push((s.value.clone(), self.point(x, &s.x))),
                // Nonempty (checked) and bounded (Prop. 3.1): unreachable in exact arithmetic.
                other => panic!("polybound: a sharpened piece was found nonempty and bounded, yet its LP gave {other:?}"),
            }
        }
        out
    }

    /// The minimum of c·y over P̄_S(W) and a minimiser, preferring one whose wrench is a
    /// vertex of W (`None` only when P̄_S(W) is empty, which a balanced wrench rules out).
    pub fn minimize(&self, c: &[(usize, F)]) -> Option<(F, LiftedPoint<F>)> {
        let each = self.minimize_each(c);
        let best = each.iter().map(|(v, _)| v).min()?.clone();
        let at_best = || each.iter().filter(|(v, _)| *v == best);
        if let Some((v, pt)) = at_best().find(|(_, p)| p.wrench_vertex().is_some()) {
            return Some((v.clone(), pt.clone()));
        }
        // The minimiser's wrench is inside W: try the wrench vertices it combines.
        let (_, first) = at_best().next()?;
        for (r, l) in first.lambda.iter().enumerate() {
            if l.is_zero() {
                continue;
            }
            if let Some(pt) = self.attained_at_vertex(c, &best, r) {
                return Some((best, pt));
            }
        }
        Some((best, first.clone()))
    }

    /// A minimiser of c·y over P̄_S(w_r) if its minimum there is `value`.
    fn attained_at_vertex(&self, c: &[(usize, F)], value: &F, r: usize) -> Option<LiftedPoint<F>> {
        let l = self.first_lambda() + r;
        for (x, lp) in &self.pieces {
            let mut lp = lp.clone();
            lp.add_constraint(vec![(l, F::one())], Relation::Eq, F::one());
            lp.set_objective(Sense::Minimize, self.objective(x, c));
            self.lps.set(self.lps.get() + 1);
            if let Outcome::Optimal(s) = lp.solve() {
                if s.value == *value {
                    return Some(self.point(x, &s.x));
                }
            }
        }
        None
    }

    /// Whether y ∈ P̄_S(W), with a lifted point holding it.
    pub fn contains(&self, y: &[F]) -> Option<LiftedPoint<F>> {
        let signs = SignVector::of(y);
        for (x, lp) in &self.pieces {
            if !signs.conforms_to(x) {
                continue;
            }
            let mut lp = lp.clone();
            for (j, v) in y.iter().enumerate() {
                lp.add_constraint(self.y_form(x, j), Relation::Eq, v.clone());
            }
            self.lps.set(self.lps.get() + 1);
            if let Outcome::Optimal(s) = lp.solve() {
                return Some(self.point(x, &s.x));
            }
        }
        None
    }
}

// ---------------------------------------------------------------------------------------
// Vertices: the state enumeration.

/// How many linear systems [`sharpened_bound`] solves for these intervals and rank.
pub fn state_systems<F: OrderedField>(iv: &Intervals<F>, rank: usize) -> u128 {
    let max_p = rank.saturating_sub(1).min(2);
    // dp[a][f][i]: ways over the coordinates so far, weighted by the lo/hi options.
    let mut dp = [[[0u128; 3]; 3]; 3];
    dp[0][0][0] = 1;
    for j in 0..iv.len() {
        let opts = options(iv, j).len() as u128;
        let mut next = [[[0u128; 3]; 3]; 3];
        for a in 0..3 {
            for f in 0..3 {
                for i in 0..3 {
                    let v = dp[a][f][i];
                    if v == 0 {
                        continue;
                    }
                    next[a][f][i] = next[a][f][i].saturating_add(v.saturating_mul(opts));
                    if a + 1 + i <= max_p {
                        next[a + 1][f][i] = next[a + 1][f][i].saturating_add(v);
                    }
                    if f < 2 {
                        next[a][f + 1][i] = next[a][f + 1][i].saturating_add(v);
                    }
                    if a + i < max_p {
                        next[a][f][i + 1] = next[a][f][i + 1].saturating_add(v);
                    }
                }
            }
        }
        dp = next;
    }
    let mut total = 0u128;
    for a in 0..3 {
        for i in 0..3 {
            if a + i <= max_p {
                total = total.saturating_add(dp[a][a][i]);
            }
        }
    }
    total
}

/// The values σ_j a lo/hi coordinate can take (one when a = b or b = ∞).
fn options<F: OrderedField>(iv: &Intervals<F>, j: usize) -> Vec<F> {
    match &iv.hi[j] {
        Some(h) if *h != iv.lo[j] => vec![iv.lo[j].clone(), h.clone()],
        _ => vec![iv.lo[j].clone()],
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum State {
    /// lo or hi: y_j = σ_j ḡ_j·p.
    Ends,
    Apex,
    Free,
    Inf,
}

/// The sharpened bound P̄_S for one wrench, with what it took.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SharpenedBound<F> {
    /// Pieces (distinct maximal proj L_X), vertices and the rest, in the form of
    /// [`crate::bound::bound`]. `interior_quadrants` counts the topes whose sharpened piece
    /// meets the open orthant; `facets` are coordinate facets only (a sharpened piece also
    /// has facets on which a σ_j sits at an end of its interval).
    pub bound: Bound<F>,
    /// Topes X with U ∩ K̄_X nonempty whose sharpened piece is empty.
    pub emptied: Vec<SignVector>,
    /// Sign vectors under which several distinct maximal convex pieces were found and are
    /// reported as the convex hull of their union (never seen with positive lower bounds, for
    /// which it cannot happen; see docs/stiffness.md).
    pub merged: Vec<SignVector>,
    /// Linear systems solved.
    pub systems: u128,
    /// Distinct feasible points found (before the per-tope extreme-point filter).
    pub candidates: usize,
}

/// A feasible lifted point's y with the signs that say which topes it belongs to.
type Candidates<F> = BTreeMap<Vec<F>, BTreeSet<SignVector>>;

/// Records (y, p) if it lies in some L_X: returns false if not.
fn record<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    y: Vec<F>,
    p: &[F; 3],
    out: &mut Candidates<F>,
) -> bool {
    let mut s = Vec::with_capacity(y.len());
    for (j, yj) in y.iter().enumerate() {
        let gp = dot3(&g.columns[j], p);
        if gp.is_zero() {
            if yj.is_zero() {
                s.push(0);
            } else if iv.hi[j].is_none() {
                s.push(sign_of(yj));
            } else {
                return false;
            }
        } else {
            // σ = y_j/ḡ_j·p ∈ [lo, hi], without dividing: with t = sign(gp),
            // lo·|gp| ≤ t·y_j ≤ hi·|gp|.
            let t = sign_of(&gp);
            let (ty, agp) = if t > 0 {
                (yj.clone(), gp)
            } else {
                (-yj.clone(), -gp)
            };
            if ty < iv.lo[j].clone() * &agp {
                return false;
            }
            if let Some(h) = &iv.hi[j] {
                if ty > h.clone() * &agp {
                    return false;
                }
            }
            s.push(t);
        }
    }
    let s = SignVector(s);
    let set = out.entry(y).or_default();
    // Keep only the sign vectors no other conforms to (they reach the fewest topes).
    if set.iter().any(|o| o.conforms_to(&s)) {
        return true;
    }
    set.retain(|o| !s.conforms_to(o));
    set.insert(s);
    true
}

/// The unique solution of the system with these rows and right-hand side, or `None`.
fn solve_unique<F: OrderedField>(rows: Vec<Vec<F>>, cols: usize) -> Option<Vec<F>> {
    let mut m = rows;
    let pivots = row_reduce(&mut m);
    if pivots.len() != cols || pivots.last() == Some(&cols) {
        return None;
    }
    Some((0..cols).map(|r| m[r][cols].clone()).collect())
}

/// Solves every state system and records the feasible points.
///
/// Per state, p ranges over the subspace {ḡ_j·p = 0 (apex, inf), u·p = 0 (rank 2)} with a
/// basis b_1..b_m, and the unknowns are its coordinates z and the y_j of the free and inf
/// coordinates: Σ_{lo,hi} σ_j ḡ_j (ḡ_j·Bz) + Σ_{free,inf} ḡ_j y_j = −w. With independent
/// constraints that is a 3 × 3 system, solved by Cramer's rule; the corners of the lo/hi
/// choices are walked in Gray-code order, one rank-one update per step.
fn enumerate<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    w: &[F; 3],
    rank: usize,
    out: &mut Candidates<F>,
) -> u128 {
    let n = g.dim();
    let cols = &g.columns;
    let u: Option<Vec<F>> = (rank < 3).then(|| {
        let rows: Vec<Vec<F>> = cols.iter().map(|c| c.to_vec()).collect();
        null_space(&rows, 3).swap_remove(0)
    });
    let opts: Vec<Vec<F>> = (0..n).map(|j| options(iv, j)).collect();
    let max_p = rank.saturating_sub(1).min(2);
    let mw = [-w[0].clone(), -w[1].clone(), -w[2].clone()];
    let mut states = vec![State::Ends; n];
    let mut solved: u128 = 0;

    // Depth-first over the coordinates; at a leaf with #apex = #free, run the lo/hi corners.
    fn walk(
        j: usize,
        counts: (usize, usize, usize),
        max_p: usize,
        states: &mut Vec<State>,
        leaf: &mut dyn FnMut(&[State]),
    ) {
        let (a, f, i) = counts;
        if j == states.len() {
            if a == f {
                leaf(states);
            }
            return;
        }
        states[j] = State::Ends;
        walk(j + 1, counts, max_p, states, leaf);
        if a + i < max_p {
            states[j] = State::Apex;
            walk(j + 1, (a + 1, f, i), max_p, states, leaf);
            states[j] = State::Inf;
            walk(j + 1, (a, f, i + 1), max_p, states, leaf);
        }
        if f + i < max_p {
            states[j] = State::Free;
            walk(j + 1, (a, f + 1, i), max_p, states, leaf);
        }
        states[j] = State::Ends;
    }

    let mut leaf = |st: &[State]| {
        let ends: Vec<usize> = (0..n).filter(|&j| st[j] == State::Ends).collect();
        let unknown: Vec<usize> = (0..n)
            .filter(|&j| matches!(st[j], State::Free | State::Inf))
            .collect();
        let two: Vec<usize> = ends
            .iter()
            .copied()
            .filter(|&j| opts[j].len() == 2)
            .collect();
        solved += 1u128 << two.len();
        if rank == 3 && line_states(g, iv, w, st, &ends, &unknown, &two, &opts, out) {
            return;
        }
        // The subspace p lives in.
        let mut cons: Vec<Vec<F>> = (0..n)
            .filter(|&j| matches!(st[j], State::Apex | State::Inf))
            .map(|j| cols[j].to_vec())
            .collect();
        if let Some(u) = &u {
            cons.push(u.clone());
        }
        let basis: Vec<[F; 3]> = if cons.is_empty() {
            (0..3)
                .map(|i| std::array::from_fn(|a| if a == i { F::one() } else { F::zero() }))
                .collect()
        } else {
            null_space(&cons, 3)
                .into_iter()
                .map(|v| [v[0].clone(), v[1].clone(), v[2].clone()])
                .collect()
        };
        let m = basis.len();
        let width = m + unknown.len();
        if rank == 3 && width != 3 {
            return; // dependent constraints: not a vertex state
        }
        // v_j[l] = ḡ_j (ḡ_j·b_l): the column l of the system for σ_j = 1.
        let v: Vec<Vec<[F; 3]>> = (0..n)
            .map(|j| {
                if st[j] != State::Ends {
                    return Vec::new();
                }
                basis
                    .iter()
                    .map(|b| {
                        let t = dot3(&cols[j], b);
                        std::array::from_fn(|a| cols[j][a].clone() * &t)
                    })
                    .collect()
            })
            .collect();
        // K = [Σ σ_j v_j | ḡ_U], by columns.
        let mut k: Vec<[F; 3]> = vec![[F::zero(), F::zero(), F::zero()]; m];
        for &j in &ends {
            if opts[j][0].is_zero() {
                continue;
            }
            for (l, col) in k.iter_mut().enumerate() {
                for a in 0..3 {
                    if !v[j][l][a].is_zero() {
                        col[a] = col[a].clone() + opts[j][0].clone() * &v[j][l][a];
                    }
                }
            }
        }
        let mut high = vec![false; n];
        for step in 0u64..(1u64 << two.len()) {
            if step > 0 {
                let j = two[step.trailing_zeros() as usize];
                let delta = opts[j][1].clone() - &opts[j][0];
                high[j] = !high[j];
                let add = high[j];
                for (l, col) in k.iter_mut().enumerate() {
                    for a in 0..3 {
                        if v[j][l][a].is_zero() {
                            continue;
                        }
                        let d = delta.clone() * &v[j][l][a];
                        col[a] = if add {
                            col[a].clone() + d
                        } else {
                            col[a].clone() - d
                        };
                    }
                }
            }
            let mut full: Vec<[F; 3]> = k.clone();
            full.extend(unknown.iter().map(|&j| cols[j].clone()));
            let x = if width == 3 {
                let d = det3(&full[0], &full[1], &full[2]);
                if d.is_zero() {
                    continue;
                }
                vec![
                    det3(&mw, &full[1], &full[2]) / &d,
                    det3(&full[0], &mw, &full[2]) / &d,
                    det3(&full[0], &full[1], &mw) / &d,
                ]
            } else {
                let rows: Vec<Vec<F>> = (0..3)
                    .map(|a| {
                        full.iter()
                            .map(|c| c[a].clone())
                            .chain([mw[a].clone()])
                            .collect()
                    })
                    .collect();
                match solve_unique(rows, width) {
                    Some(x) => x,
                    None => continue,
                }
            };
            let mut p = [F::zero(), F::zero(), F::zero()];
            for (l, b) in basis.iter().enumerate() {
                if x[l].is_zero() {
                    continue;
                }
                for a in 0..3 {
                    p[a] = p[a].clone() + x[l].clone() * &b[a];
                }
            }
            let mut y = vec![F::zero(); n];
            for &j in &ends {
                let sigma = &opts[j][usize::from(high[j])];
                if !sigma.is_zero() {
                    y[j] = sigma.clone() * &dot3(&cols[j], &p);
                }
            }
            for (idx, &j) in unknown.iter().enumerate() {
                y[j] = x[m + idx].clone();
            }
            record(g, iv, y, &p, out);
        }
    };
    walk(0, (0, 0, 0), max_p, &mut states, &mut leaf);

    // p = 0: basic solutions on the columns with b_j = ∞.
    let inf: Vec<usize> = (0..n).filter(|&j| iv.hi[j].is_none()).collect();
    let zero = [F::zero(), F::zero(), F::zero()];
    if inf.is_empty() {
        if w.iter().all(|x| x.is_zero()) {
            record(g, iv, vec![F::zero(); n], &zero, out);
        }
    } else {
        let sub = GraspMatrix::from_columns(inf.iter().map(|&j| cols[j].clone()).collect());
        if sub.balances(w) {
            for b in basic_on(&sub, w) {
                solved += 1;
                let mut y = vec![F::zero(); n];
                for (idx, &j) in inf.iter().enumerate() {
                    y[j] = b[idx].clone();
                }
                record(g, iv, y, &zero, out);
            }
        }
    }
    solved
}

/// The states with two plane constraints (apex or inf) when rank Ḡ = 3: p = t·d on the line
/// d = ḡ_a × ḡ_b, and the two unknowns y_u, y_v (u, v the free and inf coordinates). By
/// Cramer's rule with n = ḡ_u × ḡ_v and m(σ) = Σ σ_j (ḡ_j·d) ḡ_j:
/// Δ = m·n, t = −(w·n)/Δ, y_u = −m·(w × ḡ_v)/Δ, y_v = −m·(ḡ_u × w)/Δ — three scalars,
/// each linear in σ, so a Gray-code step costs O(1) and only feasible points cost O(k).
/// Returns false (nothing done) for other states.
#[allow(clippy::too_many_arguments)]
fn line_states<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    w: &[F; 3],
    st: &[State],
    ends: &[usize],
    unknown: &[usize],
    two: &[usize],
    opts: &[Vec<F>],
    out: &mut Candidates<F>,
) -> bool {
    let cols = &g.columns;
    let planes: Vec<usize> = (0..st.len())
        .filter(|&j| matches!(st[j], State::Apex | State::Inf))
        .collect();
    if planes.len() != 2 || unknown.len() != 2 {
        return false;
    }
    let d = cross(&cols[planes[0]], &cols[planes[1]]);
    if d.iter().all(|x| x.is_zero()) {
        return true; // parallel planes: p = 0, not a state with p ≠ 0
    }
    let (u, v) = (unknown[0], unknown[1]);
    let nv = cross(&cols[u], &cols[v]);
    if nv.iter().all(|x| x.is_zero()) {
        return true; // dependent unknown columns: no unique solution
    }
    let wn = dot3(w, &nv);
    let bu = cross(w, &cols[v]);
    let bv = cross(&cols[u], w);
    // Per coordinate j in ends: (ḡ_j·d)·(ḡ_j·n, ḡ_j·(w×ḡ_v), ḡ_j·(ḡ_u×w)).
    let coef: Vec<[F; 3]> = (0..st.len())
        .map(|j| {
            if st[j] != State::Ends {
                return [F::zero(), F::zero(), F::zero()];
            }
            let gd = dot3(&cols[j], &d);
            [
                gd.clone() * &dot3(&cols[j], &nv),
                gd.clone() * &dot3(&cols[j], &bu),
                gd * &dot3(&cols[j], &bv),
            ]
        })
        .collect();
    let mut acc = [F::zero(), F::zero(), F::zero()];
    for &j in ends {
        if !opts[j][0].is_zero() {
            for a in 0..3 {
                acc[a] = acc[a].clone() + opts[j][0].clone() * &coef[j][a];
            }
        }
    }
    let mut high = vec![false; st.len()];
    for step in 0u64..(1u64 << two.len()) {
        if step > 0 {
            let j = two[step.trailing_zeros() as usize];
            let delta = opts[j][1].clone() - &opts[j][0];
            high[j] = !high[j];
            for a in 0..3 {
                if coef[j][a].is_zero() {
                    continue;
                }
                let x = delta.clone() * &coef[j][a];
                acc[a] = if high[j] {
                    acc[a].clone() + x
                } else {
                    acc[a].clone() - x
                };
            }
        }
        if acc[0].is_zero() {
            continue;
        }
        let t = -wn.clone() / &acc[0];
        let yu = -acc[1].clone() / &acc[0];
        let yv = -acc[2].clone() / &acc[0];
        let p = [d[0].clone() * &t, d[1].clone() * &t, d[2].clone() * &t];
        // Cheap feasibility of the two unknown coordinates first.
        let fits = |j: usize, y: &F| -> bool {
            let gp = dot3(&cols[j], &p);
            if gp.is_zero() {
                return y.is_zero() || iv.hi[j].is_none();
            }
            let (ty, agp) = if gp.is_positive() {
                (y.clone(), gp)
            } else {
                (-y.clone(), -gp)
            };
            ty >= iv.lo[j].clone() * &agp && iv.hi[j].as_ref().is_none_or_le(&ty, &agp)
        };
        if !fits(u, &yu) || !fits(v, &yv) {
            continue;
        }
        let mut y = vec![F::zero(); st.len()];
        for &j in ends {
            let sigma = &opts[j][usize::from(high[j])];
            if !sigma.is_zero() {
                y[j] = sigma.clone() * &dot3(&cols[j], &p);
            }
        }
        y[u] = yu;
        y[v] = yv;
        record(g, iv, y, &p, out);
    }
    true
}

/// `hi` is ∞ or t·y ≤ hi·|ḡ·p| (helper for the feasibility tests).
trait UpperBound<F> {
    fn is_none_or_le(&self, ty: &F, agp: &F) -> bool;
}
impl<F: OrderedField> UpperBound<F> for Option<&F> {
    fn is_none_or_le(&self, ty: &F, agp: &F) -> bool {
        match self {
            None => true,
            Some(h) => *ty <= (*h).clone() * agp,
        }
    }
}

/// Basic solutions of `sub` y = −w for any rank of `sub` (w in its range).
fn basic_on<F: OrderedField>(sub: &GraspMatrix<F>, w: &[F; 3]) -> Vec<Vec<F>> {
    let r = sub.rank();
    if r >= 2 {
        return basic_solutions(sub, w).into_iter().map(|s| s.y).collect();
    }
    // rank 0 (no columns) or 1: single columns that solve it.
    let n = sub.dim();
    let mut out = Vec::new();
    if r == 0 {
        out.push(vec![F::zero(); n]);
        return out;
    }
    for j in 0..n {
        let c = &sub.columns[j];
        let Some(i) = (0..3).find(|&i| !c[i].is_zero()) else {
            continue;
        };
        let t = -w[i].clone() / &c[i];
        if (0..3).all(|a| (c[a].clone() * &t + &w[a]).is_zero()) {
            let mut y = vec![F::zero(); n];
            y[j] = t;
            out.push(y);
        }
    }
    out
}

/// The points of `pts` that are not convex combinations of the others (distinct, sorted
/// input; sorted output).
///
/// Works in the affine hull (coordinates: the pivot columns of the differences, an injective
/// affine chart onto R^d) and computes the facets of the hull by the double-description
/// method ([`hull_flags`]); a point is a vertex iff the facets through it have normals of
/// rank d. Exact, no LP.
fn extreme_points<F: OrderedField>(pts: &[&Vec<F>]) -> Vec<Vec<F>> {
    let count = pts.len();
    if count <= 2 {
        return pts.iter().map(|p| (*p).clone()).collect();
    }
    let base = pts[0];
    let mut diffs: Vec<Vec<F>> = pts[1..]
        .iter()
        .map(|p| p.iter().zip(base).map(|(a, b)| a.clone() - b).collect())
        .collect();
    let chart = row_reduce(&mut diffs);
    let proj: Vec<Vec<F>> = pts
        .iter()
        .map(|p| chart.iter().map(|&j| p[j].clone() - &base[j]).collect())
        .collect();
    let flags = hull_flags(&proj);
    (0..count)
        .filter(|&i| flags[i])
        .map(|i| pts[i].clone())
        .collect()
}

/// Which of the distinct points `x` (in R^d, affinely spanning it, d ≥ 1) are vertices of
/// their convex hull, by the double-description method.
///
/// The valid inequalities a₀ + a·x ≥ 0 form the cone C = {â : â·(1, x_i) ≥ 0 ∀i} in R^(d+1),
/// pointed because the (1, x_i) span R^(d+1); its extreme rays are the facets. Start from
/// the simplicial cone of d + 1 affinely independent points (rays: the columns of the
/// inverse), add the other points one at a time: rays with â·ĥ < 0 are dropped, and each
/// adjacent pair (â⁺, â⁻) across the new hyperplane gives the ray (â⁺·ĥ)â⁻ − (â⁻·ĥ)â⁺.
/// Adjacency is combinatorial: the two rays' common zero set is contained in no other ray's
/// zero set, and holds at least d − 1 constraints. Finally x_i is a vertex iff the facets it
/// lies on have rank d (as vectors â, orthogonal to (1, x_i)).
///
/// Cost: per added point, O(#rays⁺ · #rays⁻ · #rays) word operations for adjacency and
/// O(d) field operations per new ray; exact.
pub(crate) fn hull_flags<F: OrderedField>(x: &[Vec<F>]) -> Vec<bool> {
    let count = x.len();
    let d = x[0].len();
    let hom: Vec<Vec<F>> = x
        .iter()
        .map(|p| std::iter::once(F::one()).chain(p.iter().cloned()).collect())
        .collect();
    let dot = |a: &[F], b: &[F]| {
        a.iter()
            .zip(b)
            .fold(F::zero(), |s, (u, v)| s + u.clone() * v)
    };
    // d + 1 independent homogenised points, greedily.
    let mut start: Vec<usize> = Vec::new();
    let mut echelon: Vec<Vec<F>> = Vec::new();
    for i in 0..count {
        let mut trial = echelon.clone();
        trial.push(hom[i].clone());
        if rank(&trial) > echelon.len() {
            echelon = trial;
            start.push(i);
            if start.len() == d + 1 {
                break;
            }
        }
    }
    assert_eq!(
        start.len(),
        d + 1,
        "hull_flags: the points must affinely span R^d"
    );
    // Rays: â_k with â_k·ĥ_{start_l} = δ_kl, i.e. the columns of the inverse of H (rows ĥ).
    let mut rays: Vec<Vec<F>> = (0..=d)
        .map(|k| {
            let mut m: Vec<Vec<F>> = start
                .iter()
                .enumerate()
                .map(|(l, &i)| {
                    let mut row = hom[i].clone();
                    row.push(if l == k { F::one() } else { F::zero() });
                    row
                })
                .collect();
            row_reduce(&mut m);
            m.iter().map(|r| r[d + 1].clone()).collect()
        })
        .collect();
    let words = count.div_ceil(64);
    let set = |z: &mut Vec<u64>, i: usize| z[i / 64] |= 1 << (i % 64);
    // Zero sets over the processed points.
    let mut zeros: Vec<Vec<u64>> = (0..=d)
        .map(|k| {
            let mut z = vec![0u64; words];
            for (l, &i) in start.iter().enumerate() {
                if l != k {
                    set(&mut z, i);
                }
            }
            z
        })
        .collect();
    let in_start: Vec<bool> = (0..count).map(|i| start.contains(&i)).collect();
    for i in (0..count).filter(|&i| !in_start[i]) {
        let vals: Vec<F> = rays.iter().map(|r| dot(r, &hom[i])).collect();
        let pos: Vec<usize> = (0..rays.len()).filter(|&r| vals[r].is_positive()).collect();
        let neg: Vec<usize> = (0..rays.len()).filter(|&r| vals[r].is_negative()).collect();
        if neg.is_empty() {
            for (r, v) in vals.iter().enumerate() {
                if v.is_zero() {
                    set(&mut zeros[r], i);
                }
            }
            continue;
        }
        let mut new_rays = Vec::new();
        let mut new_zeros = Vec::new();
        for &a in &pos {
            for &b in &neg {
                let common: Vec<u64> = zeros[a].iter().zip(&zeros[b]).map(|(u, v)| u & v).collect();
                if common
                    .iter()
                    .map(|w| w.count_ones() as usize)
                    .sum::<usize>()
                    + 1
                    < d
                {
                    continue;
                }
                let blocked = (0..rays.len()).any(|c| {
                    c != a && c != b && zeros[c].iter().zip(&common).all(|(z, m)| z & m == *m)
                });
                if blocked {
                    continue;
                }
                // (â⁺·ĥ) â⁻ − (â⁻·ĥ) â⁺, scaled so its first nonzero entry has magnitude 1.
                let mut ray: Vec<F> = rays[b]
                    .iter()
                    .zip(&rays[a])
                    .map(|(u, v)| vals[a].clone() * u - vals[b].clone() * v)
                    .collect();
                if let Some(f) = ray.iter().find(|v| !v.is_zero()).map(|v| v.abs()) {
                    for v in ray.iter_mut() {
                        *v = v.clone() / &f;
                    }
                }
                let mut z = common;
                set(&mut z, i);
                new_rays.push(ray);
                new_zeros.push(z);
            }
        }
        let keep: Vec<usize> = (0..rays.len())
            .filter(|&r| !vals[r].is_negative())
            .collect();
        let mut next_rays: Vec<Vec<F>> = Vec::with_capacity(keep.len() + new_rays.len());
        let mut next_zeros: Vec<Vec<u64>> = Vec::with_capacity(keep.len() + new_rays.len());
        for r in keep {
            let mut z = std::mem::take(&mut zeros[r]);
            if vals[r].is_zero() {
                set(&mut z, i);
            }
            next_rays.push(std::mem::take(&mut rays[r]));
            next_zeros.push(z);
        }
        next_rays.extend(new_rays);
        next_zeros.extend(new_zeros);
        rays = next_rays;
        zeros = next_zeros;
    }
    (0..count)
        .map(|i| {
            let tight: Vec<Vec<F>> = (0..rays.len())
                .filter(|&r| zeros[r][i / 64] >> (i % 64) & 1 == 1)
                .map(|r| rays[r].clone())
                .collect();
            tight.len() >= d && rank(&tight) == d
        })
        .collect()
}

/// Is y a convex combination of `pts`? (one exact phase-1 LP)
#[cfg(test)]
fn hull_lp<F: OrderedField>(y: &[F], pts: &[&Vec<F>]) -> bool {
    if pts.is_empty() {
        return false;
    }
    let mut a: Vec<Vec<F>> = (0..y.len())
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b = y.to_vec();
    b.push(F::one());
    feasible_point(&a, &b).is_some()
}

/// Is y in conv(pts)?
fn in_hull<F: OrderedField>(y: &[F], pts: &[Vec<F>]) -> bool {
    if pts.contains(&y.to_vec()) {
        return true;
    }
    let mut a: Vec<Vec<F>> = (0..y.len())
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b = y.to_vec();
    b.push(F::one());
    feasible_point(&a, &b).is_some()
}

/// Signs, dimension and coordinate facets of the polytope with these vertices inside tope x.
fn piece_of<F: OrderedField>(x: &SignVector, vertices: Vec<Vec<F>>) -> Piece<F> {
    let n = x.len();
    let relint = SignVector(
        (0..n)
            .map(|j| {
                if vertices.iter().any(|v| !v[j].is_zero()) {
                    x.0[j]
                } else {
                    0
                }
            })
            .collect(),
    );
    let refs: Vec<&Vec<F>> = vertices.iter().collect();
    let dimension = affine_dimension(&refs).unwrap_or(0);
    let facets = (0..n)
        .filter(|&j| relint.0[j] != 0 && dimension > 0)
        .filter(|&j| {
            let face: Vec<&Vec<F>> = refs.iter().copied().filter(|v| v[j].is_zero()).collect();
            !face.is_empty() && affine_dimension(&face).unwrap_or(0) + 1 == dimension
        })
        .collect();
    Piece {
        signs: relint,
        dimension,
        facets,
        vertices,
    }
}

/// The sharpened bound P̄_S for the wrench `w`: its pieces (the distinct maximal
/// proj L_X, sorted by sign string), their vertices and coordinate facets, and all vertices.
///
/// # Errors
/// [`StiffnessError::Unbalanced`] if w is outside the range of Ḡ;
/// [`StiffnessError::TooLarge`] past [`MAX_STATE_SYSTEMS`].
pub fn sharpened_bound<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    iv: &Intervals<F>,
) -> Result<SharpenedBound<F>, StiffnessError> {
    sharpened_bound_limited(g, w, iv, MAX_STATE_SYSTEMS)
}

/// [`sharpened_bound`] with another limit on the number of systems.
pub fn sharpened_bound_limited<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    iv: &Intervals<F>,
    limit: u128,
) -> Result<SharpenedBound<F>, StiffnessError> {
    let n = g.dim();
    if iv.len() != n {
        return Err(StiffnessError::Intervals(format!(
            "{} intervals for {n} coordinates",
            iv.len()
        )));
    }
    let rank = g.rank();
    if !g.balances(w) {
        return Err(StiffnessError::Unbalanced { rank });
    }
    let planned = state_systems(iv, rank);
    if planned > limit {
        return Err(StiffnessError::TooLarge {
            systems: planned,
            limit,
        });
    }
    let min_norm_solution = g
        .min_norm_solution(w)
        .ok_or(StiffnessError::Unbalanced { rank })?;
    let all_topes = topes(g);
    let mut cands: Candidates<F> = BTreeMap::new();
    let systems = enumerate(g, iv, w, rank, &mut cands);
    let ys: Vec<&Vec<F>> = cands.keys().collect();
    let signs: Vec<&BTreeSet<SignVector>> = cands.values().collect();
    // Unrestricted pieces, to report the topes the stiffness empties.
    let basic: Vec<SignVector> = basic_solutions(g, w)
        .iter()
        .map(|b| SignVector::of(&b.y))
        .collect();

    let mut per_tope: Vec<(SignVector, Piece<F>)> = Vec::new();
    let mut emptied = Vec::new();
    for x in &all_topes {
        let members: Vec<&Vec<F>> = (0..ys.len())
            .filter(|&i| signs[i].iter().any(|s| s.conforms_to(x)))
            .map(|i| ys[i])
            .collect();
        if members.is_empty() {
            if basic.iter().any(|s| s.conforms_to(x)) {
                emptied.push(x.clone());
            }
            continue;
        }
        let vertices = extreme_points(&members);
        per_tope.push((x.clone(), piece_of(x, vertices)));
    }
    let interior_quadrants = per_tope.iter().filter(|(_, p)| !p.signs.has_zero()).count();

    // Distinct sets (a polytope is its vertex set), then the maximal ones.
    let mut distinct: BTreeMap<Vec<Vec<F>>, (SignVector, Piece<F>)> = BTreeMap::new();
    for (x, p) in per_tope {
        distinct.entry(p.vertices.clone()).or_insert((x, p));
    }
    let list: Vec<(SignVector, Piece<F>)> = distinct.into_values().collect();
    let contained = |a: &Piece<F>, b: &Piece<F>| {
        a.signs.conforms_to(&b.signs) && a.vertices.iter().all(|v| in_hull(v, &b.vertices))
    };
    let maximal: Vec<(SignVector, Piece<F>)> = (0..list.len())
        .filter(|&i| !(0..list.len()).any(|o| o != i && contained(&list[i].1, &list[o].1)))
        .map(|i| list[i].clone())
        .collect();

    // One piece per relative-interior sign vector.
    let mut by_signs: BTreeMap<String, Vec<(SignVector, Piece<F>)>> = BTreeMap::new();
    for (x, p) in maximal {
        by_signs
            .entry(p.signs.to_string())
            .or_default()
            .push((x, p));
    }
    let mut merged = Vec::new();
    let mut pieces = Vec::new();
    for (_, group) in by_signs {
        if group.len() == 1 {
            pieces.push(group.into_iter().next().expect("one").1);
            continue;
        }
        let all: BTreeSet<Vec<F>> = group
            .iter()
            .flat_map(|(_, p)| p.vertices.iter().cloned())
            .collect();
        let refs: Vec<&Vec<F>> = all.iter().collect();
        let vertices = extreme_points(&refs);
        let p = piece_of(&group[0].0, vertices);
        merged.push(p.signs.clone());
        pieces.push(p);
    }
    let vertices: Vec<Vec<F>> = pieces
        .iter()
        .flat_map(|p| p.vertices.iter().cloned())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    Ok(SharpenedBound {
        bound: Bound {
            rank,
            kernel_dimension: n - rank,
            topes: all_topes,
            interior_quadrants,
            pieces,
            vertices,
            min_norm_solution,
        },
        emptied,
        merged,
        systems,
        candidates: ys.len(),
    })
}

// ---------------------------------------------------------------------------------------
// Known stiffness.

/// The eq.-(25) response with its motion: ḠΣḠᵀq̇ = w, y = −ΣḠᵀq̇ (σ_j > 0, α coordinates).
/// q̇ is the least-norm solution when rank Ḡ < 3 (y does not depend on the choice).
/// `None` if w is outside the range of Ḡ.
pub fn response_with_motion<F: OrderedField>(
    g: &GraspMatrix<F>,
    sigma: &[F],
    w: &[F; 3],
) -> Option<(Vec<F>, [F; 3])> {
    let k = g.weighted_gram(sigma);
    let q: Vec<F> = match crate::linalg::solve_square(&k, w) {
        Some(q) => q,
        None => {
            // rank 2: q̇ ⟂ ker Ḡᵀ; solve K q = w together with u·q = 0.
            let rows: Vec<Vec<F>> = g.columns.iter().map(|c| c.to_vec()).collect();
            let u = null_space(&rows, 3);
            let mut m: Vec<Vec<F>> = k
                .iter()
                .zip(w)
                .map(|(r, wi)| r.iter().cloned().chain([wi.clone()]).collect())
                .collect();
            for v in &u {
                m.push(v.iter().cloned().chain([F::zero()]).collect());
            }
            solve_unique(m, 3)?
        }
    };
    let q = [q[0].clone(), q[1].clone(), q[2].clone()];
    let y: Vec<F> = g
        .columns
        .iter()
        .zip(sigma)
        .map(|(c, s)| -(s.clone() * &dot3(c, &q)))
        .collect();
    let back = g.apply(&y);
    back.iter()
        .zip(w)
        .all(|(a, b)| (a.clone() + b).is_zero())
        .then_some((y, q))
}

/// Rank of a set of 3-vectors (for tests and callers that need it).
pub fn rank3<F: OrderedField>(v: &[[F; 3]]) -> usize {
    rank(&v.iter().map(|c| c.to_vec()).collect::<Vec<_>>())
}

#[cfg(test)]
mod tests;
