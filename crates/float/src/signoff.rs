//! Fixture sign-off in f64: the mirror of `polybound-signoff` (docs/math.md fact 4).
//!
//! Same method, same rules, same outputs as the exact sign-off, computed in f64 with the
//! tolerances below; nothing here is certified (a float certificate makes no sense, so
//! there is none).
//!
//! For a convex wrench set W = conv{w_r}, conv P̄(W) = conv{y_B(w_r)}: the distinct basic
//! solutions at every wrench vertex ([`vertices`], with the wrench vertex and the first
//! basis in enumeration order that produced each, deduplicated exactly as [`crate::bound`]
//! does). On that finite set:
//!
//! - [`extremes`]: m_i = min Δα_n and M_i = max |Δα_t| per contact, and the first vertex
//!   (in vertex order) attaining each;
//! - [`evaluate`]: the closed friction cones at f = f0_i + y_i, three slacks ≥ 0 per contact
//!   ([`Inequality`]): f_n, μf_n − f_t, μf_n + f_t. The worst violation (a separation
//!   before any slip, then the most negative slack; earlier vertex, contact, inequality on
//!   ties) is the witness;
//! - [`preload_scale`]: the interval of λ ≥ 0 with which λ·f0 passes (each slack at
//!   λf0 + y is aλ + b);
//! - [`lemma_5_1`]: the paper's rule (18) as printed, 2·max(−m, M)/((1 − s)μ), and as its
//!   proof derives it, (2/(1 − s))·max(−m, M/μ), with s = |f0_t|/(μ f0_n);
//! - [`stiffness_witness`]: a diagonal stiffness whose eq.-(25) response is within 1 % of the
//!   witness vertex, found as the exact code finds it (tope X ∋ y, p inside the cell of −X by
//!   an LP, σ_j = −y_j/(ḡ_j·p) on the support and ε·min σ elsewhere, ε = 10⁻¹ … 10⁻¹²);
//! - [`synthesize`]: an optimal equilibrium preload by the f64 simplex ([`crate::simplex`]):
//!   the same LP (3k aggregated cone rows, 3 equilibrium rows, objective max or sum of the
//!   normal preloads), the same largest-common-slack LP and deletion filter when infeasible.
//!
//! # Tolerances (the one place for the sign-off)
//!
//! Everything derives from the crate's single knob ε = [`Tolerances::rel`] (default 1e-9)
//! and the data's own scale, in **physical** units so that non-unit normals (α = force /
//! |n_i|) change nothing ([`SlackTolerances`]):
//!
//! - the load scale F_y = max over vertices y and contacts i of |n_i|·max(|y_{t_i}|, |y_{n_i}|)
//!   (the largest physical force change), the preload scale F_0 = the same over f0, and
//!   F = max(F_y, F_0);
//! - contact i's slack tolerance τ_i = ε·(1 + μ_i)·F/|n_i| (in α units: a slack is
//!   μ_i f_n ∓ f_t with forces of size ≤ F/|n_i|, computed from vertices accurate to about ε
//!   relative to their size, see the crate doc). **A slack s counts as a violation iff
//!   s < −τ_i**: a slack within τ_i of 0 is on the cone, and cones are closed, so it passes —
//!   the exact verdict on a boundary case (slack exactly 0) is reproduced;
//! - one violation displaces another as the worst only if its slack is smaller by more than
//!   the larger of their τ's; across contacts, slacks within that of each other with the
//!   same inequality are a tie won by the earlier vertex (the exact engine's rule for equal
//!   slacks), so exact ties keep the exact engine's choice when the vertex order agrees;
//! - preload scale: a = slack at f0 counts as 0 iff |a| ≤ ε(1 + μ_i)F_0/|n_i|, b = slack at y
//!   is set to 0 iff |b| ≤ ε(1 + μ_i)F_y/|n_i|; the interval [least, greatest] is empty iff
//!   greatest < least − ε·max(least, greatest), and otherwise greatest is clamped to ≥ least;
//! - requirements of the synthesis LP (max(0, max_y −slack)) are set to 0 when ≤ the load
//!   tolerance; the LP itself works on forces in units of F_y (O(1) data) with the simplex's
//!   own ε-rules; the largest common slack is snapped to 0 when |s| ≤ ε;
//! - rule (18): μ_i = 0 or f0_n ≤ 0 (both read off the input, no tolerance) make it
//!   undefined; s ≥ 1 − ε counts as s ≥ 1 (the preload on the cone's edge): `printed` and
//!   `as_proved` are then `None`;
//! - stiffness witness: the interior point must have margin t > ε on unit columns; the
//!   response is accepted when max_j |y(Σ)_j − y_j| ≤ max|y|/100 (1/100 when y = 0), as in
//!   the exact code.
//!
//! Inputs must be finite (NaN and ±inf are [`SignoffError::Invalid`]), μ_i ≥ 0, and every
//! output is finite: no NaN, no infinities, no −0.
//!
//! Why one file: not yet split; candidates: the stages, each the mirror of one file of the
//! exact crate — the vertex set (`distinct_with_bases`, `merge_with_bases`, `vertices`; cf.
//! `polybound_signoff::vertices`), the cone stages (`extremes` … `lemma_5_1`; cf. `cones`),
//! the general-form LP (`GeneralLp`, used by the witness and the synthesis), the stiffness
//! witness (`interior_point` … `stiffness_witness`; cf. `witness`) and the synthesis
//! (`requirements` … `synthesize`; cf. `synthesis`). The tolerances above would stay here.

use crate::basis::{self, lexicographic};
use crate::prepare::{self, Prepared};
use crate::simplex::{minimize, LpOutcome, StandardLp};
use crate::vec3::{dot, V3};
use crate::{prepare_balanced, topes, FloatError, FloatGrasp, Tolerances};
use std::fmt;

/// How small the stiffness witness's ε may get (10^−MAX_EPSILON_EXPONENT), as in the exact
/// code.
pub const MAX_EPSILON_EXPONENT: u32 = 60;

/// Everything a sign-off needs, in f64.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSetup {
    pub grasp: FloatGrasp,
    /// μ_i per contact (finite, ≥ 0).
    pub friction: Vec<f64>,
    /// (α_t, α_n) per contact, assumed in equilibrium (the caller checks it, exactly);
    /// `None` means f0 = 0.
    pub preload: Option<Vec<[f64; 2]>>,
    /// The vertices of the wrench set.
    pub wrench_vertices: Vec<[f64; 3]>,
}

impl FloatSetup {
    pub fn contacts(&self) -> usize {
        self.grasp.positions.len()
    }

    /// The preload, with f0 = 0 when none is given.
    pub fn preload_or_zero(&self) -> Vec<[f64; 2]> {
        self.preload
            .clone()
            .unwrap_or_else(|| vec![[0.0, 0.0]; self.contacts()])
    }
}

/// Why a sign-off was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum SignoffError {
    /// Invalid data: non-finite values, negative μ, wrong lengths, a bad grasp.
    Invalid(FloatError),
    /// The contacts cannot balance wrench vertex `wrench_vertex` (0-based): Ḡ has rank
    /// `rank` < 3 and the wrench is outside its range.
    Unbalanced { wrench_vertex: usize, rank: usize },
    /// The f64 simplex stalled (iteration limit) or answered what cannot be (unbounded).
    Lp(String),
}

impl fmt::Display for SignoffError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SignoffError::Invalid(e) => write!(f, "{e}"),
            SignoffError::Unbalanced {
                wrench_vertex,
                rank,
            } => write!(
                f,
                "the contacts cannot balance wrench vertex {}: the grasp matrix has rank {rank} and the wrench is outside its range",
                wrench_vertex + 1
            ),
            SignoffError::Lp(what) => write!(f, "the f64 simplex method failed: {what}"),
        }
    }
}

impl std::error::Error for SignoffError {}

impl From<FloatError> for SignoffError {
    fn from(e: FloatError) -> Self {
        SignoffError::Invalid(e)
    }
}

/// A basic solution y_B(w_r) ∈ P̄(w_r), in the caller's α coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatVertex {
    /// 0-based index into the wrench vertices.
    pub wrench_vertex: usize,
    /// The first basis (sorted column indices, in enumeration order) that produced `y`.
    pub basis: Vec<usize>,
    /// The force change, interleaved (t1, n1, …).
    pub y: Vec<f64>,
}

/// Per contact: m_i, M_i and where they are attained (indices into the vertex list).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatExtremes {
    pub min_normal: f64,
    pub min_normal_at: usize,
    pub max_tangential: f64,
    pub max_tangential_at: usize,
}

/// One of the three inequalities of a closed friction cone, as a slack ≥ 0.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Inequality {
    /// f_n ≥ 0 (the contact does not separate).
    Normal,
    /// f_t ≤ μ f_n, slack μ f_n − f_t.
    SlipPositive,
    /// −f_t ≤ μ f_n, slack μ f_n + f_t.
    SlipNegative,
}

impl Inequality {
    pub const ALL: [Inequality; 3] = [
        Inequality::Normal,
        Inequality::SlipPositive,
        Inequality::SlipNegative,
    ];

    /// The inequality as reports print it (the exact engine's text).
    pub fn text(self) -> &'static str {
        match self {
            Inequality::Normal => "f_n >= 0",
            Inequality::SlipPositive => "f_t <= mu*f_n",
            Inequality::SlipNegative => "-f_t <= mu*f_n",
        }
    }

    /// What a violation means physically.
    pub fn meaning(self) -> &'static str {
        match self {
            Inequality::Normal => "the contact separates",
            Inequality::SlipPositive => "the contact slips along +t",
            Inequality::SlipNegative => "the contact slips along -t",
        }
    }

    /// The slack for the force (f_t, f_n) and friction μ.
    pub fn slack(self, mu: f64, ft: f64, fn_: f64) -> f64 {
        match self {
            Inequality::Normal => fn_,
            Inequality::SlipPositive => mu * fn_ - ft,
            Inequality::SlipNegative => mu * fn_ + ft,
        }
    }
}

/// An inequality that fails at a vertex (slack < −τ_i).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatViolation {
    pub vertex: usize,
    /// 0-based contact.
    pub contact: usize,
    pub inequality: Inequality,
    /// The slack, < −τ_i.
    pub slack: f64,
    /// The contact's total force f0_i + y_i, (f_t, f_n).
    pub force: [f64; 2],
}

/// The verdict on every vertex and contact.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatEvaluation {
    /// The worst violation; `None` when everything holds (within the tolerances).
    pub worst: Option<FloatViolation>,
    /// The worst violation per contact.
    pub per_contact: Vec<Option<FloatViolation>>,
    /// How many (vertex, contact, inequality) triples fail.
    pub violations: usize,
}

/// The scales λ ≥ 0 with which λ·f0 passes: [least, greatest] (`None`: unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatPreloadScale {
    pub least: f64,
    pub greatest: Option<f64>,
}

/// Rule (18) for one contact (see the exact `Lemma51`).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatLemma51 {
    pub s: Option<f64>,
    pub printed: Option<f64>,
    pub as_proved: Option<f64>,
}

/// A stiffness realising (within 1 %) a vertex, in f64.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatStiffnessWitness {
    /// The tope X (over `+-`) whose closed orthant holds y.
    pub tope: Option<String>,
    /// σ_j in α coordinates (physical σ_j·|n_i|²); `None` when no ε worked.
    pub stiffness: Option<Vec<f64>>,
    /// ε relative to the smallest support stiffness, as 10^−exponent.
    pub epsilon_exponent: Option<u32>,
    /// The eq.-(25) response of `stiffness`, computed in f64.
    pub response: Option<Vec<f64>>,
    /// max_j |response_j − y_j|.
    pub distance: Option<f64>,
    /// max|y|/100 (1/100 when y = 0).
    pub tolerance: f64,
}

impl FloatStiffnessWitness {
    pub fn found(&self) -> bool {
        self.stiffness.is_some()
    }
}

/// The tolerances of one sign-off (module doc, "Tolerances").
#[derive(Clone, Debug, PartialEq)]
pub struct SlackTolerances {
    /// ε.
    pub rel: f64,
    /// F_y: the largest physical force change over the vertex set.
    pub load_scale: f64,
    /// F_0: the largest physical preload component.
    pub preload_scale: f64,
    /// τ_i = ε(1 + μ_i)·max(F_y, F_0)/|n_i|: slacks below −τ_i are violations.
    pub slack: Vec<f64>,
    /// ε(1 + μ_i)·F_y/|n_i|: the zero threshold of a slack at a vertex y alone.
    pub load_slack: Vec<f64>,
    /// ε(1 + μ_i)·F_0/|n_i|: the zero threshold of a slack at f0 alone.
    pub preload_slack: Vec<f64>,
}

fn normal_lengths(g: &FloatGrasp) -> Vec<f64> {
    g.normals.iter().map(|n| n[0].hypot(n[1])).collect()
}

impl SlackTolerances {
    /// The tolerances for these vertices and this preload (zeros for none).
    pub fn new(
        rel: f64,
        g: &FloatGrasp,
        friction: &[f64],
        vertices: &[FloatVertex],
        f0: &[[f64; 2]],
    ) -> Self {
        let len = normal_lengths(g);
        let physical = |i: usize, t: f64, n: f64| len[i] * t.abs().max(n.abs());
        let load_scale = vertices
            .iter()
            .flat_map(|v| (0..len.len()).map(move |i| (v, i)))
            .map(|(v, i)| physical(i, v.y[2 * i], v.y[2 * i + 1]))
            .fold(0.0, f64::max);
        let preload_scale = f0
            .iter()
            .enumerate()
            .map(|(i, p)| physical(i, p[0], p[1]))
            .fold(0.0, f64::max);
        let per = |scale: f64| -> Vec<f64> {
            friction
                .iter()
                .zip(&len)
                .map(|(mu, l)| rel * (1.0 + mu) * scale / l)
                .collect()
        };
        SlackTolerances {
            rel,
            load_scale,
            preload_scale,
            slack: per(load_scale.max(preload_scale)),
            load_slack: per(load_scale),
            preload_slack: per(preload_scale),
        }
    }
}

/// The complete f64 sign-off of a [`FloatSetup`].
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSignoff {
    pub vertices: Vec<FloatVertex>,
    pub extremes: Vec<FloatExtremes>,
    pub evaluation: FloatEvaluation,
    pub preload_scale: Option<FloatPreloadScale>,
    pub lemma_5_1: Vec<FloatLemma51>,
    pub stiffness_witness: Option<FloatStiffnessWitness>,
    /// The tolerances the verdict was decided with.
    pub tolerances: SlackTolerances,
}

impl FloatSignoff {
    pub fn passes(&self) -> bool {
        self.evaluation.worst.is_none()
    }
}

/// Validates a setup: lengths, finite values, μ ≥ 0, a valid grasp, a nonempty wrench set.
pub fn validate(s: &FloatSetup, tol: &Tolerances) -> Result<f64, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    prepare::check_grasp(&s.grasp)?;
    let k = s.contacts();
    let invalid = |what: String| SignoffError::Invalid(FloatError::InvalidInput(what));
    let non_finite = |what: String| SignoffError::Invalid(FloatError::NonFinite(what));
    if s.friction.len() != k {
        return Err(invalid(format!(
            "{} friction coefficients for {k} contacts",
            s.friction.len()
        )));
    }
    for (i, mu) in s.friction.iter().enumerate() {
        if !mu.is_finite() {
            return Err(non_finite(format!("friction of contact {}", i + 1)));
        }
        if *mu < 0.0 {
            return Err(invalid(format!(
                "friction of contact {} is negative",
                i + 1
            )));
        }
    }
    if let Some(p) = &s.preload {
        if p.len() != k {
            return Err(invalid(format!(
                "{} preload entries for {k} contacts",
                p.len()
            )));
        }
        if let Some(i) = p.iter().position(|c| !c.iter().all(|x| x.is_finite())) {
            return Err(non_finite(format!("preload of contact {}", i + 1)));
        }
    }
    if s.wrench_vertices.is_empty() {
        return Err(invalid("the wrench set has no vertex".into()));
    }
    if let Some(r) = s
        .wrench_vertices
        .iter()
        .position(|w| !w.iter().all(|x| x.is_finite()))
    {
        return Err(non_finite(format!("wrench vertex {}", r + 1)));
    }
    Ok(eps)
}

/// The zero threshold of one engine-unit solution, as in `basis`: ε · max(1, |ŷ|∞).
fn zero_threshold(y: &[f64], eps: f64) -> f64 {
    eps * y.iter().fold(1.0_f64, |m, v| m.max(v.abs()))
}

/// The distinct basic solutions at one prepared wrench, with the first basis producing
/// each: the same rule and order as `basis::distinct_points` (sorted lexicographically,
/// the first of a cluster is its value), plus provenance. O(C(2k, r)) solves, then
/// [`merge_with_bases`].
fn distinct_with_bases(prep: &Prepared, rank: usize, eps: f64) -> Vec<(Vec<usize>, Vec<f64>)> {
    merge_with_bases(&basis::basic_solutions(prep, rank, eps), eps)
}

/// The merge of [`distinct_with_bases`]: solutions are taken in lexicographic order of
/// value (ties in enumeration order); p joins the latest kept point q with
/// q₁ ≥ p₁ − ω (ω the largest threshold ζ of all solutions) and |q_j − p_j| ≤
/// max(ζ(p), ζ(q)) for every j, which then takes the smaller enumeration index of the
/// two; otherwise p is kept. Each kept point returns with the basis of the smallest
/// enumeration index that joined it.
///
/// The candidates q are found as in `basis::distinct_points`: a key κ(y) = Σ c_j y_j
/// (weights c_j ∈ [1, 2)) moves by at most C·ζ between two points within ζ of each other
/// (C = Σ c_j), plus the rounding of the two sums, so only kept points q whose keys lie
/// within radius(p) + radius(q) of κ(p) can match. Points are grouped by the binary
/// exponent of their radius and each group is searched with its own largest radius.
/// (Pruning by the first coordinate alone, as before, fails: most basic solutions are 0
/// there, so nearly every kept point was compared, O(s²·2k): over 220 s of
/// `check --engine float` at k = 50. One window for all, with the largest radius of all,
/// still took 78 s there: a few huge, ill-conditioned solutions widened every search.)
/// The windows only prune; the tests above decide, so the result is that of the plain
/// scan. O(s log s) for the sorts, O(s · (g log s + w · 2k)) for the scan, for s
/// solutions, g groups (≤ the exponent range, about 60 for real data) and w points whose
/// keys fall in the windows (O(1) for generic data).
fn merge_with_bases(solutions: &[basis::BasicSolution], eps: f64) -> Vec<(Vec<usize>, Vec<f64>)> {
    let mut order: Vec<usize> = (0..solutions.len()).collect();
    order.sort_by(|&a, &b| lexicographic(&solutions[a].y, &solutions[b].y));
    let window = solutions
        .iter()
        .map(|s| zero_threshold(&s.y, eps))
        .fold(0.0, f64::max);
    let n = solutions.first().map_or(0, |s| s.y.len());
    // Weights 1 + frac(j · golden ratio): distinct, so generic distinct points rarely
    // share a key, and all in [1, 2), so C ≤ 2n. O(n).
    let weights: Vec<f64> = (0..n)
        .map(|j| 1.0 + (j as f64 * 0.618_033_988_749_895).fract())
        .collect();
    let weight_sum: f64 = weights.iter().sum();
    // Rounding bound of an n-term sum: γ_n = n·u/(1 − n·u) ≤ 2n·u, doubled for margin.
    let gamma = 4.0 * n as f64 * f64::EPSILON;
    // Per position in `order`, O(s · n): the key and the radius C·ζ(p) + γ·Σ|c_j p_j|;
    // p, q within max(ζp, ζq) of each other have |κ(p) − κ(q)| ≤ radius(p) + radius(q).
    let keyed: Vec<(f64, f64)> = order
        .iter()
        .map(|&idx| {
            let p = &solutions[idx].y;
            let key: f64 = p.iter().zip(&weights).map(|(y, c)| y * c).sum();
            let size: f64 = p.iter().zip(&weights).map(|(y, c)| (y * c).abs()).sum();
            (key, weight_sum * zero_threshold(p, eps) + gamma * size)
        })
        .collect();
    // Positions grouped by the binary exponent of their radius (one group for non-finite
    // keys or radii, always scanned whole), each group sorted by key with its largest
    // radius: a few huge, ill-conditioned solutions then widen only their own group's
    // window, not every search. O(s log s).
    let group_of = |(key, radius): (f64, f64)| -> i64 {
        if !(key.is_finite() && radius.is_finite()) {
            i64::MAX
        } else if radius > 0.0 {
            radius.log2().floor() as i64
        } else {
            i64::MIN
        }
    };
    let mut grouped: std::collections::BTreeMap<i64, Vec<usize>> = Default::default();
    for (pos, &kr) in keyed.iter().enumerate() {
        grouped.entry(group_of(kr)).or_default().push(pos);
    }
    // (largest radius, positions by key, their keys)
    let groups: Vec<(f64, Vec<usize>, Vec<f64>)> = grouped
        .into_iter()
        .map(|(g, mut members)| {
            members.sort_by(|&a, &b| keyed[a].0.total_cmp(&keyed[b].0));
            let largest = if g == i64::MAX {
                f64::INFINITY
            } else {
                members.iter().map(|&i| keyed[i].1).fold(0.0, f64::max)
            };
            let keys = members.iter().map(|&i| keyed[i].0).collect();
            (largest, members, keys)
        })
        .collect();
    // Per position: its slot in `kept` if it was kept. Slots grow with the position, so
    // the latest kept match is the one at the largest position.
    let mut slot_of: Vec<Option<usize>> = vec![None; order.len()];
    // (value, smallest enumeration index of the cluster)
    let mut kept: Vec<(&[f64], usize)> = Vec::new();
    for (pos, &idx) in order.iter().enumerate() {
        let p = &solutions[idx].y;
        let first = p.first().copied().unwrap_or(0.0);
        let zeta_p = zero_threshold(p, eps);
        let (key, radius) = keyed[pos];
        let candidates = groups.iter().flat_map(|(largest, members, keys)| {
            let reach = radius + largest;
            // An overflowing key (|y| near f64::MAX) prunes nothing: compare with all.
            let (lo, hi) = if key.is_finite() && reach.is_finite() {
                (
                    keys.partition_point(|&x| x < key - reach),
                    keys.partition_point(|&x| x <= key + reach),
                )
            } else {
                (0, members.len())
            };
            &members[lo..hi]
        });
        let hit = candidates
            .filter_map(|&q_pos| slot_of[q_pos].map(|slot| (q_pos, slot)))
            .filter(|&(_, slot)| {
                let q = kept[slot].0;
                // Lexicographic order makes q₁ non-decreasing along `kept` (no −0 or NaN
                // reaches here), so this is the old reverse scan's stopping rule.
                q.first().copied().unwrap_or(0.0) >= first - window && {
                    let zeta = zeta_p.max(zero_threshold(q, eps));
                    q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
                }
            })
            .max_by_key(|&(q_pos, _)| q_pos)
            .map(|(_, slot)| slot);
        match hit {
            Some(slot) => kept[slot].1 = kept[slot].1.min(idx),
            None => {
                slot_of[pos] = Some(kept.len());
                kept.push((p, idx));
            }
        }
    }
    kept.into_iter()
        .map(|(y, idx)| (solutions[idx].basis.clone(), y.to_vec()))
        .collect()
}

/// The distinct basic solutions at every wrench vertex, ordered by wrench vertex and then
/// lexicographically by value. O(r · C(2k, 3)).
pub fn vertices(
    g: &FloatGrasp,
    wrench_vertices: &[[f64; 3]],
    tol: &Tolerances,
) -> Result<Vec<FloatVertex>, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let mut out = Vec::new();
    for (r, &w) in wrench_vertices.iter().enumerate() {
        let (prep, rank) = match prepare_balanced(g, w, eps) {
            Ok(x) => x,
            Err(FloatError::Unbalanced) => {
                return Err(SignoffError::Unbalanced {
                    wrench_vertex: r,
                    rank: 2,
                })
            }
            Err(e) => return Err(e.into()),
        };
        for (basis, y_hat) in distinct_with_bases(&prep, rank, eps) {
            let y = prep.to_user_units(&y_hat);
            if !y.iter().all(|v| v.is_finite()) {
                return Err(FloatError::NonFinite(format!(
                    "a vertex at wrench vertex {} overflows f64",
                    r + 1
                ))
                .into());
            }
            out.push(FloatVertex {
                wrench_vertex: r,
                basis,
                y,
            });
        }
    }
    if out.is_empty() {
        // A balanced wrench always has a basic solution; an empty list means every basis
        // failed the residual test (hopeless conditioning).
        return Err(FloatError::InvalidInput(
            "no basic solution passed the residual test: the grasp is too ill-conditioned for f64"
                .into(),
        )
        .into());
    }
    Ok(out)
}

/// m_i, M_i per contact (first vertex attaining each, strict comparisons as in the exact
/// code). `vertices` must be nonempty.
pub fn extremes(vertices: &[FloatVertex], k: usize) -> Vec<FloatExtremes> {
    (0..k)
        .map(|i| {
            let mut e = FloatExtremes {
                min_normal: vertices[0].y[2 * i + 1],
                min_normal_at: 0,
                max_tangential: vertices[0].y[2 * i].abs(),
                max_tangential_at: 0,
            };
            for (idx, v) in vertices.iter().enumerate().skip(1) {
                if v.y[2 * i + 1] < e.min_normal {
                    e.min_normal = v.y[2 * i + 1];
                    e.min_normal_at = idx;
                }
                let t = v.y[2 * i].abs();
                if t > e.max_tangential {
                    e.max_tangential = t;
                    e.max_tangential_at = idx;
                }
            }
            e.min_normal += 0.0;
            e
        })
        .collect()
}

/// Is a violation (q, slack, tolerance τ) worse than `w` (tolerance τ_w)? Separations come
/// first, then a slack smaller by more than max(τ, τ_w).
pub(crate) fn precedes(
    q: Inequality,
    slack: f64,
    tau: f64,
    w: &FloatViolation,
    tau_w: f64,
) -> bool {
    let sep = |x: Inequality| x == Inequality::Normal;
    match (sep(q), sep(w.inequality)) {
        (true, false) => true,
        (false, true) => false,
        _ => slack < w.slack - tau.max(tau_w),
    }
}

/// The closed cones at every vertex with preload `f0`, violations being slacks < −τ_i.
pub fn evaluate(
    vertices: &[FloatVertex],
    friction: &[f64],
    f0: &[[f64; 2]],
    tol: &SlackTolerances,
) -> FloatEvaluation {
    let k = friction.len();
    let mut per_contact: Vec<Option<FloatViolation>> = vec![None; k];
    let mut violations = 0;
    for (idx, v) in vertices.iter().enumerate() {
        for i in 0..k {
            let ft = f0[i][0] + v.y[2 * i] + 0.0;
            let fnn = f0[i][1] + v.y[2 * i + 1] + 0.0;
            let tau = tol.slack[i];
            for q in Inequality::ALL {
                let s = q.slack(friction[i], ft, fnn);
                if s >= -tau {
                    continue;
                }
                violations += 1;
                let worse = match &per_contact[i] {
                    None => true,
                    Some(w) => precedes(q, s, tau, w, tau),
                };
                if worse {
                    per_contact[i] = Some(FloatViolation {
                        vertex: idx,
                        contact: i,
                        inequality: q,
                        slack: s,
                        force: [ft, fnn],
                    });
                }
            }
        }
    }
    FloatEvaluation {
        worst: overall_worst(&per_contact, tol),
        per_contact,
        violations,
    }
}

/// The worst of the per-contact worst violations: separations first, then a slack smaller
/// by more than the larger τ; within that of each other, with the same inequality, the
/// earlier vertex.
pub(crate) fn overall_worst(
    per_contact: &[Option<FloatViolation>],
    tol: &SlackTolerances,
) -> Option<FloatViolation> {
    let mut worst: Option<FloatViolation> = None;
    for v in per_contact.iter().flatten() {
        let better = match &worst {
            None => true,
            Some(w) => {
                let tie = tol.slack[v.contact].max(tol.slack[w.contact]);
                precedes(
                    v.inequality,
                    v.slack,
                    tol.slack[v.contact],
                    w,
                    tol.slack[w.contact],
                ) || (v.inequality == w.inequality
                    && (v.slack - w.slack).abs() <= tie
                    && v.vertex < w.vertex)
            }
        };
        if better {
            worst = Some(v.clone());
        }
    }
    worst
}

/// The scales λ ≥ 0 with which λ·f0 + y passes for every vertex y, or `None`
/// (module doc for the tolerances). Errors only if a ratio overflows f64.
pub fn preload_scale(
    vertices: &[FloatVertex],
    friction: &[f64],
    f0: &[[f64; 2]],
    tol: &SlackTolerances,
) -> Result<Option<FloatPreloadScale>, SignoffError> {
    let mut lower = 0.0_f64;
    let mut upper: Option<f64> = None;
    for v in vertices {
        for (i, &mu) in friction.iter().enumerate() {
            for q in Inequality::ALL {
                let a = q.slack(mu, f0[i][0], f0[i][1]);
                let mut b = q.slack(mu, v.y[2 * i], v.y[2 * i + 1]);
                if b.abs() <= tol.load_slack[i] {
                    b = 0.0;
                }
                if a.abs() <= tol.preload_slack[i] {
                    if b < 0.0 {
                        return Ok(None);
                    }
                    continue;
                }
                let r = -b / a + 0.0;
                if !r.is_finite() {
                    return Err(FloatError::NonFinite(
                        "a preload scale overflows f64 (the preload is negligible against the load)"
                            .into(),
                    )
                    .into());
                }
                if a > 0.0 {
                    lower = lower.max(r);
                } else if !matches!(upper, Some(u) if u <= r) {
                    upper = Some(r);
                }
            }
        }
    }
    Ok(match upper {
        Some(u) if u < lower - tol.rel * lower.max(u.abs()) => None,
        greatest => Some(FloatPreloadScale {
            least: lower,
            greatest: greatest.map(|u| u.max(lower)),
        }),
    })
}

/// Rule (18) per contact (`None` preload: s = 0).
pub fn lemma_5_1(
    extremes: &[FloatExtremes],
    friction: &[f64],
    preload: Option<&[[f64; 2]]>,
    rel: f64,
) -> Vec<FloatLemma51> {
    extremes
        .iter()
        .zip(friction)
        .enumerate()
        .map(|(i, (e, &mu))| {
            let none = FloatLemma51 {
                s: None,
                printed: None,
                as_proved: None,
            };
            if mu <= 0.0 {
                return none;
            }
            let s = match preload {
                None => 0.0,
                Some(p) => {
                    let [ft, fnn] = p[i];
                    if fnn <= 0.0 {
                        return none;
                    }
                    ft.abs() / (mu * fnn)
                }
            };
            if !s.is_finite() || s >= 1.0 - rel {
                return FloatLemma51 {
                    s: s.is_finite().then_some(s),
                    printed: None,
                    as_proved: None,
                };
            }
            let neg_m = -e.min_normal + 0.0;
            let one_minus_s = 1.0 - s;
            let printed = 2.0 * neg_m.max(e.max_tangential) / (one_minus_s * mu);
            let as_proved = 2.0 * neg_m.max(e.max_tangential / mu) / one_minus_s;
            let finite = |x: f64| x.is_finite().then_some(x + 0.0);
            FloatLemma51 {
                s: Some(s),
                printed: finite(printed),
                as_proved: finite(as_proved),
            }
        })
        .collect()
}

// ---------------------------------------------------------------------------------------
// Linear programs in general form, lowered to the crate's standard-form simplex.

#[derive(Clone, Copy, Debug, PartialEq)]
enum Rel {
    Eq,
    Ge,
    Le,
}

/// One constraint: Σ coefficient·x_v (rel) rhs.
type Row = (Vec<(usize, f64)>, Rel, f64);

/// minimize cost·x subject to rows, x_v free or ≥ 0.
struct GeneralLp {
    free: Vec<bool>,
    rows: Vec<Row>,
    cost: Vec<(usize, f64)>,
}

enum GeneralOutcome {
    Optimal { x: Vec<f64>, value: f64 },
    Infeasible,
}

impl GeneralLp {
    fn new(vars: usize, all_free: bool) -> Self {
        GeneralLp {
            free: vec![all_free; vars],
            rows: Vec::new(),
            cost: Vec::new(),
        }
    }

    fn add(&mut self, row: Vec<(usize, f64)>, rel: Rel, rhs: f64) {
        self.rows.push((row, rel, rhs));
    }

    /// Free variables become x⁺ − x⁻, inequalities get a slack column. O(rows × columns).
    fn solve(&self, tol: &Tolerances) -> Result<GeneralOutcome, SignoffError> {
        let mut pos = Vec::new();
        let mut neg = Vec::new();
        let mut n = 0;
        for &f in &self.free {
            pos.push(n);
            n += 1;
            neg.push(f.then(|| {
                n += 1;
                n - 1
            }));
        }
        let slack_cols: Vec<Option<usize>> = self
            .rows
            .iter()
            .map(|(_, rel, _)| {
                (*rel != Rel::Eq).then(|| {
                    n += 1;
                    n - 1
                })
            })
            .collect();
        let mut a = vec![vec![0.0; n]; self.rows.len()];
        let mut b = Vec::with_capacity(self.rows.len());
        for (r, ((row, rel, rhs), sc)) in self.rows.iter().zip(&slack_cols).enumerate() {
            for &(v, c) in row {
                a[r][pos[v]] += c;
                if let Some(m) = neg[v] {
                    a[r][m] -= c;
                }
            }
            if let Some(s) = sc {
                a[r][*s] = if *rel == Rel::Ge { -1.0 } else { 1.0 };
            }
            b.push(*rhs);
        }
        let mut c = vec![0.0; n];
        for &(v, w) in &self.cost {
            c[pos[v]] += w;
            if let Some(m) = neg[v] {
                c[m] -= w;
            }
        }
        let lp = StandardLp { a, b, c };
        match minimize(&lp, tol)? {
            LpOutcome::Optimal { x, value } => Ok(GeneralOutcome::Optimal {
                x: (0..self.free.len())
                    .map(|v| x[pos[v]] - neg[v].map_or(0.0, |m| x[m]) + 0.0)
                    .collect(),
                value: value + 0.0,
            }),
            LpOutcome::Infeasible => Ok(GeneralOutcome::Infeasible),
            LpOutcome::Unbounded => Err(SignoffError::Lp(
                "an LP that is bounded below was reported unbounded".into(),
            )),
            LpOutcome::IterationLimit => Err(SignoffError::Lp(
                "the iteration limit was reached (a floating-point stall)".into(),
            )),
        }
    }
}

// ---------------------------------------------------------------------------------------
// The stiffness witness.

/// A point p̂ (engine frame, |p̂_i| ≤ 1) with X_j ĝ_j·p̂ ≥ t for every column, t as large
/// as possible (≤ 1); `None` unless t > ε. The exact `interior_point` LP, on unit columns.
fn interior_point(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<V3>, SignoffError> {
    if let Some(answer) = interior_point_by_dual(prep, x, tol)? {
        return Ok(answer);
    }
    interior_point_primal(prep, x, tol)
}

/// [`interior_point`] by its dual, as the exact code does: min h·y s.t. Mᵀy = (0, 0, 0, 1),
/// y ≥ 0 has 4 rows where the primal has 2k + 7, so the tableau is 4 × (2k + 7) instead
/// of (2k + 7) × (2k + 11) (k = 200: the primal stalled at its iteration cap). The optimal
/// value is t*. When exactly four y's are clearly positive, complementary slackness makes
/// their primal rows tight: (p, t) solves that 4 × 4 system, which is accepted only if it
/// satisfies every primal row to within ε (relative). `Ok(None)` when the dual is
/// degenerate or the check fails: the caller solves the primal.
fn interior_point_by_dual(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<Option<V3>>, SignoffError> {
    // Primal rows M·(p, t) ≤ h.
    let mut rows: Vec<[f64; 4]> = prep
        .cols
        .iter()
        .zip(x)
        .map(|(g, s)| [-s * g[0], -s * g[1], -s * g[2], 1.0])
        .collect();
    let mut h = vec![0.0; rows.len()];
    for i in 0..3 {
        for sign in [1.0, -1.0] {
            let mut r = [0.0; 4];
            r[i] = sign;
            rows.push(r);
            h.push(1.0);
        }
    }
    rows.push([0.0, 0.0, 0.0, 1.0]);
    h.push(1.0);
    let lp = StandardLp {
        a: (0..4)
            .map(|i| rows.iter().map(|r| r[i]).collect())
            .collect(),
        b: vec![0.0, 0.0, 0.0, 1.0],
        c: h.clone(),
    };
    let LpOutcome::Optimal { x: dual, value } = minimize(&lp, tol)? else {
        return Ok(None);
    };
    if value <= tol.rel {
        // t* ≤ ε: the primal gives up too (it needs t > ε); confirm there.
        return Ok(None);
    }
    let basis: Vec<usize> = (0..dual.len()).filter(|&j| dual[j] > tol.rel).collect();
    if basis.len() != 4 {
        return Ok(None);
    }
    let m: Vec<[f64; 4]> = basis.iter().map(|&j| rows[j]).collect();
    let rhs: Vec<f64> = basis.iter().map(|&j| h[j]).collect();
    let Some(z) = solve4(m, rhs) else {
        return Ok(None);
    };
    let feasible = rows.iter().zip(&h).all(|(r, hj)| {
        let lhs = r[0] * z[0] + r[1] * z[1] + r[2] * z[2] + r[3] * z[3];
        lhs <= hj + tol.rel * (1.0 + hj.abs())
    });
    if !feasible || !(z[3] > tol.rel) {
        return Ok(None);
    }
    Ok(Some(Some([z[0], z[1], z[2]])))
}

/// A 4 × 4 system by Gaussian elimination with partial pivoting; `None` when a pivot is
/// below 1e-12 of the largest entry (numerically singular) or a value is not finite.
fn solve4(mut m: Vec<[f64; 4]>, mut r: Vec<f64>) -> Option<[f64; 4]> {
    let scale = m.iter().flatten().fold(0.0f64, |a, v| a.max(v.abs()));
    if !(scale > 0.0) {
        return None;
    }
    for c in 0..4 {
        let p = (c..4).max_by(|&a, &b| m[a][c].abs().total_cmp(&m[b][c].abs()))?;
        if !(m[p][c].abs() > 1e-12 * scale) {
            return None;
        }
        m.swap(c, p);
        r.swap(c, p);
        for i in c + 1..4 {
            let f = m[i][c] / m[c][c];
            for d in c..4 {
                m[i][d] -= f * m[c][d];
            }
            r[i] -= f * r[c];
        }
    }
    let mut z = [0.0; 4];
    for c in (0..4).rev() {
        let mut v = r[c];
        for d in c + 1..4 {
            v -= m[c][d] * z[d];
        }
        z[c] = v / m[c][c];
    }
    z.iter().all(|v| v.is_finite()).then_some(z)
}

/// [`interior_point`] by the primal LP (2k + 7 rows).
fn interior_point_primal(
    prep: &Prepared,
    x: &[f64],
    tol: &Tolerances,
) -> Result<Option<V3>, SignoffError> {
    // variables p0 p1 p2 (free), t (free)
    let mut lp = GeneralLp::new(4, true);
    for (g, s) in prep.cols.iter().zip(x) {
        let mut row: Vec<(usize, f64)> = (0..3).map(|i| (i, s * g[i])).collect();
        row.push((3, -1.0));
        lp.add(row, Rel::Ge, 0.0);
    }
    for i in 0..3 {
        lp.add(vec![(i, 1.0)], Rel::Le, 1.0);
        lp.add(vec![(i, 1.0)], Rel::Ge, -1.0);
    }
    lp.add(vec![(3, 1.0)], Rel::Le, 1.0);
    lp.cost = vec![(3, -1.0)];
    Ok(match lp.solve(tol)? {
        GeneralOutcome::Optimal { x, .. } if x[3] > tol.rel => Some([x[0], x[1], x[2]]),
        _ => None,
    })
}

/// K q = b for a symmetric positive semidefinite 3 × 3 K by Gaussian elimination with full
/// pivoting; pivots ≤ 1e-14·max|K| end the elimination (the remaining unknowns are 0: any
/// solution gives the same response when b is in the range). `None` on non-finite data.
fn solve3(k: [[f64; 3]; 3], b: V3) -> Option<V3> {
    let mut m = k;
    let mut r = b;
    let mut col_of = [0usize, 1, 2];
    let scale = m.iter().flatten().fold(0.0_f64, |s, v| s.max(v.abs()));
    if !(scale.is_finite() && r.iter().all(|v| v.is_finite())) {
        return None;
    }
    let mut rank = 0;
    for step in 0..3 {
        let mut best = (step, step, 0.0);
        for (i, row) in m.iter().enumerate().skip(step) {
            for (j, v) in row.iter().enumerate().skip(step) {
                if v.abs() > best.2 {
                    best = (i, j, v.abs());
                }
            }
        }
        if best.2 <= 1e-14 * scale || best.2 == 0.0 {
            break;
        }
        m.swap(step, best.0);
        r.swap(step, best.0);
        for row in m.iter_mut() {
            row.swap(step, best.1);
        }
        col_of.swap(step, best.1);
        let pivot_row = m[step];
        for i in step + 1..3 {
            let f = m[i][step] / pivot_row[step];
            for (v, p) in m[i].iter_mut().zip(&pivot_row).skip(step) {
                *v -= f * p;
            }
            r[i] -= f * r[step];
        }
        rank += 1;
    }
    let mut z = [0.0; 3];
    for i in (0..rank).rev() {
        let s: f64 = (i + 1..rank).map(|j| m[i][j] * z[j]).sum();
        z[i] = (r[i] - s) / m[i][i];
    }
    let mut q = [0.0; 3];
    for (i, &c) in col_of.iter().enumerate() {
        q[c] = z[i];
    }
    q.iter().all(|v| v.is_finite()).then_some(q)
}

/// The eq.-(25) response y_j = −σ_j ḡ_j·q̇ with ḠΣḠᵀq̇ = w, in the engine frame (TḠ, Tw:
/// the same y). `None` if the solve fails or its residual is not small.
fn response(prep: &Prepared, sigma: &[f64]) -> Option<Vec<f64>> {
    let mut k = [[0.0; 3]; 3];
    for (g, s) in prep.raw.iter().zip(sigma) {
        for (a, row) in k.iter_mut().enumerate() {
            for (b, v) in row.iter_mut().enumerate() {
                *v += s * g[a] * g[b];
            }
        }
    }
    let q = solve3(k, prep.raw_wrench)?;
    let y: Vec<f64> = prep
        .raw
        .iter()
        .zip(sigma)
        .map(|(g, s)| -s * dot(*g, q) + 0.0)
        .collect();
    // Ḡy = −w, up to rounding relative to the terms' size.
    let mut res = prep.raw_wrench;
    let mut size = prep.raw_wrench.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    for (g, v) in prep.raw.iter().zip(&y) {
        for (ri, gi) in res.iter_mut().zip(g) {
            *ri += v * gi;
            size = size.max((v * gi).abs());
        }
    }
    let ok = res
        .iter()
        .all(|r| r.abs() <= 1e-8 * size.max(f64::MIN_POSITIVE));
    (ok && y.iter().all(|v| v.is_finite())).then_some(y)
}

fn max_abs(v: impl Iterator<Item = f64>) -> f64 {
    v.fold(0.0, |m, x| m.max(x.abs()))
}

/// Finds Σ whose response to `w` is within 1 % of `y` (a point of P̄(w), e.g. a vertex), as
/// the exact `stiffness_witness` does, in f64.
pub fn stiffness_witness(
    g: &FloatGrasp,
    y: &[f64],
    w: [f64; 3],
    tol: &Tolerances,
) -> Result<FloatStiffnessWitness, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, Some(w))?;
    let size = max_abs(y.iter().copied());
    let mut out = FloatStiffnessWitness {
        tope: None,
        stiffness: None,
        epsilon_exponent: None,
        response: None,
        distance: None,
        tolerance: if size == 0.0 { 0.01 } else { size / 100.0 },
    };
    if y.len() != prep.cols.len() || !y.iter().all(|v| v.is_finite()) {
        return Err(FloatError::InvalidInput("the witness vertex".into()).into());
    }
    // The first conforming tope of the sorted list, without writing the list out.
    let Some(x) = topes::first_conforming_tope(&prep.cols, eps, y) else {
        return Ok(out);
    };
    let signs: Vec<f64> = x
        .bytes()
        .map(|s| if s == b'+' { -1.0 } else { 1.0 })
        .collect();
    out.tope = Some(x);
    // p inside the cell of −X: sign(ḡ_j·p) = −X_j.
    let Some(p) = interior_point(&prep, &signs, tol)? else {
        return Ok(out);
    };
    let gp: Vec<f64> = prep.raw.iter().map(|c| dot(*c, p)).collect();
    let support: Vec<Option<f64>> = y
        .iter()
        .zip(&gp)
        .map(|(&yj, &gj)| (yj != 0.0).then(|| -yj / gj))
        .collect();
    if support
        .iter()
        .flatten()
        .any(|s| !(s.is_finite() && *s > 0.0))
    {
        return Ok(out);
    }
    let smallest = support
        .iter()
        .flatten()
        .copied()
        .fold(f64::INFINITY, f64::min);
    let mut small = if smallest.is_finite() { smallest } else { 1.0 };
    for e in 1..=MAX_EPSILON_EXPONENT {
        small /= 10.0;
        let sigma: Vec<f64> = support.iter().map(|s| s.unwrap_or(small)).collect();
        let Some(resp) = response(&prep, &sigma) else {
            continue;
        };
        let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a - b));
        if dist <= out.tolerance {
            out.stiffness = Some(sigma);
            out.epsilon_exponent = Some(e);
            out.response = Some(resp);
            out.distance = Some(dist + 0.0);
            return Ok(out);
        }
    }
    Ok(out)
}

/// Runs the whole sign-off: vertices, extremes, verdict, preload scale, rule (18), and for
/// a failure a stiffness witness.
pub fn sign_off(s: &FloatSetup, tol: &Tolerances) -> Result<FloatSignoff, SignoffError> {
    let eps = validate(s, tol)?;
    let vs = vertices(&s.grasp, &s.wrench_vertices, tol)?;
    let k = s.contacts();
    let ext = extremes(&vs, k);
    let f0 = s.preload_or_zero();
    let tolerances = SlackTolerances::new(eps, &s.grasp, &s.friction, &vs, &f0);
    let evaluation = evaluate(&vs, &s.friction, &f0, &tolerances);
    let scale = preload_scale(&vs, &s.friction, &f0, &tolerances)?;
    let lemma = lemma_5_1(&ext, &s.friction, s.preload.as_deref(), eps);
    let stiffness_witness = match &evaluation.worst {
        None => None,
        Some(v) => {
            let vx = &vs[v.vertex];
            Some(stiffness_witness(
                &s.grasp,
                &vx.y,
                s.wrench_vertices[vx.wrench_vertex],
                tol,
            )?)
        }
    };
    Ok(FloatSignoff {
        vertices: vs,
        extremes: ext,
        evaluation,
        preload_scale: scale,
        lemma_5_1: lemma,
        stiffness_witness,
        tolerances,
    })
}

// ---------------------------------------------------------------------------------------
// Preload synthesis.

/// What the synthesis minimises (the exact `Objective`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum SynthesisObjective {
    /// max_i f0_{n_i}.
    #[default]
    Max,
    /// Σ_i f0_{n_i}.
    Sum,
}

/// An optimal preload.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSynthesis {
    /// (α_t, α_n) per contact; Ḡ f0 = 0 up to rounding.
    pub preload: Vec<[f64; 2]>,
    pub value: f64,
    /// Per contact, the right-hand sides [f_n, μf_n − f_t, μf_n + f_t] ≥ ….
    pub requirements: Vec<[f64; 3]>,
}

/// Why no preload exists.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatSynthesisFailure {
    /// The largest s ≤ 1 such that some equilibrium preload has every cone slack ≥ s.
    pub interior_margin: f64,
    /// A minimal set of contacts (0-based) whose cone constraints cannot all hold.
    pub conflicting_contacts: Vec<usize>,
    pub requirements: Vec<[f64; 3]>,
}

/// Per contact and inequality: max(0, max_y −slack(y)), zero when within the load
/// tolerance.
pub fn requirements(
    vertices: &[FloatVertex],
    friction: &[f64],
    tol: &SlackTolerances,
) -> Vec<[f64; 3]> {
    friction
        .iter()
        .enumerate()
        .map(|(i, &mu)| {
            Inequality::ALL.map(|q| {
                let need = vertices
                    .iter()
                    .map(|v| -q.slack(mu, v.y[2 * i], v.y[2 * i + 1]))
                    .fold(0.0, f64::max);
                if need <= tol.load_slack[i] {
                    0.0
                } else {
                    need
                }
            })
        })
        .collect()
}

fn slack_row(q: Inequality, i: usize, mu: f64) -> Vec<(usize, f64)> {
    match q {
        Inequality::Normal => vec![(2 * i + 1, 1.0)],
        Inequality::SlipPositive => vec![(2 * i + 1, mu), (2 * i, -1.0)],
        Inequality::SlipNegative => vec![(2 * i + 1, mu), (2 * i, 1.0)],
    }
}

/// Ḡ f0 = 0 as three rows, in the engine frame (TḠ f0 = 0 is the same equation).
fn equilibrium(lp: &mut GeneralLp, prep: &Prepared) {
    for r in 0..3 {
        let row = prep
            .raw
            .iter()
            .enumerate()
            .filter(|(_, c)| c[r] != 0.0)
            .map(|(j, c)| (j, c[r]))
            .collect();
        lp.add(row, Rel::Eq, 0.0);
    }
}

/// The preload LP over f̂0 = f0/scale (and t̂), cone rows for the contacts in `active`.
fn preload_lp(
    prep: &Prepared,
    friction: &[f64],
    req: &[[f64; 3]],
    scale: f64,
    active: &[usize],
    objective: Option<SynthesisObjective>,
) -> GeneralLp {
    let n = 2 * friction.len();
    let mut lp = GeneralLp::new(n + 1, true);
    equilibrium(&mut lp, prep);
    for &i in active {
        for (q, rhs) in Inequality::ALL.iter().zip(&req[i]) {
            lp.add(slack_row(*q, i, friction[i]), Rel::Ge, rhs / scale);
        }
    }
    match objective {
        None => {}
        Some(SynthesisObjective::Max) => {
            for i in 0..friction.len() {
                lp.add(vec![(n, 1.0), (2 * i + 1, -1.0)], Rel::Ge, 0.0);
            }
            lp.cost = vec![(n, 1.0)];
        }
        Some(SynthesisObjective::Sum) => {
            lp.add(vec![(n, 1.0)], Rel::Eq, 0.0);
            lp.cost = (0..friction.len()).map(|i| (2 * i + 1, 1.0)).collect();
        }
    }
    lp
}

/// The largest s ≤ 1 with some f0 ∈ ker Ḡ whose every cone slack is ≥ s (0 or 1 in exact
/// arithmetic: the LP is homogeneous but for s ≤ 1); snapped to 0 when |s| ≤ ε.
fn interior_margin(
    prep: &Prepared,
    friction: &[f64],
    tol: &Tolerances,
) -> Result<f64, SignoffError> {
    let n = 2 * friction.len();
    let mut lp = GeneralLp::new(n + 1, true);
    equilibrium(&mut lp, prep);
    for (i, &mu) in friction.iter().enumerate() {
        for q in Inequality::ALL {
            let mut row = slack_row(q, i, mu);
            row.push((n, -1.0));
            lp.add(row, Rel::Ge, 0.0);
        }
    }
    lp.add(vec![(n, 1.0)], Rel::Le, 1.0);
    lp.cost = vec![(n, -1.0)];
    Ok(match lp.solve(tol)? {
        GeneralOutcome::Optimal { x, .. } if x[n].abs() > tol.rel => x[n],
        _ => 0.0,
    })
}

/// An optimal equilibrium preload for the vertex set, or why there is none (the outer
/// `Err` only for invalid data or a simplex failure).
pub fn synthesize(
    g: &FloatGrasp,
    vertices: &[FloatVertex],
    friction: &[f64],
    objective: SynthesisObjective,
    tol: &Tolerances,
) -> Result<Result<FloatSynthesis, FloatSynthesisFailure>, SignoffError> {
    let eps = prepare::check_tolerances(tol)?;
    let prep = prepare::prepare(g, None)?;
    let k = friction.len();
    if k != prep.k {
        return Err(FloatError::InvalidInput(format!(
            "{} friction coefficients for {} contacts",
            k, prep.k
        ))
        .into());
    }
    let zeros = vec![[0.0, 0.0]; k];
    let st = SlackTolerances::new(eps, g, friction, vertices, &zeros);
    let req = requirements(vertices, friction, &st);
    // Forces in units of the largest requirement: O(1) data for the simplex.
    let scale = req.iter().flatten().fold(0.0_f64, |m, v| m.max(*v));
    let scale = if scale > 0.0 { scale } else { 1.0 };
    let all: Vec<usize> = (0..k).collect();
    match preload_lp(&prep, friction, &req, scale, &all, Some(objective)).solve(tol)? {
        GeneralOutcome::Optimal { x, value } => {
            let preload: Vec<[f64; 2]> = (0..k)
                .map(|i| [x[2 * i] * scale + 0.0, x[2 * i + 1] * scale + 0.0])
                .collect();
            let value = value * scale + 0.0;
            if !(value.is_finite() && preload.iter().flatten().all(|v| v.is_finite())) {
                return Err(
                    FloatError::NonFinite("the optimal preload overflows f64".into()).into(),
                );
            }
            Ok(Ok(FloatSynthesis {
                preload,
                value,
                requirements: req,
            }))
        }
        GeneralOutcome::Infeasible => {
            let mut keep = all;
            let mut i = 0;
            while i < keep.len() {
                let mut trial = keep.clone();
                trial.remove(i);
                let feasible = matches!(
                    preload_lp(&prep, friction, &req, scale, &trial, None).solve(tol)?,
                    GeneralOutcome::Optimal { .. }
                );
                if feasible {
                    i += 1;
                } else {
                    keep = trial;
                }
            }
            Ok(Err(FloatSynthesisFailure {
                interior_margin: interior_margin(&prep, friction, tol)?,
                conflicting_contacts: keep,
                requirements: req,
            }))
        }
    }
}

#[cfg(test)]
mod tests;
