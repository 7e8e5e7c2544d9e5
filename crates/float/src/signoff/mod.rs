//! Fixture sign-off in f64: the mirror of `polybound-signoff` (docs/math.md fact 4).
//!
//! Same method, same rules, same outputs as the exact sign-off, computed in f64 with the
//! tolerances below; nothing here is certified (a float certificate makes no sense, so
//! there is none).
//!
//! For a convex wrench set W = conv{w_r}, conv P̄(W) = conv{y_B(w_r)}: the distinct basic
//! solutions at every wrench vertex ([`vertices()`], with the wrench vertex and the first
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
//! # Layout
//!
//! This file holds the setup ([`FloatSetup`]), the errors ([`SignoffError`]), the tolerances
//! above ([`SlackTolerances`]), [`validate`] and [`sign_off`]. Each stage is a submodule named
//! after the file of `polybound_signoff` it mirrors: `vertices` (the vertex set), `cones`
//! (extremes, verdict, preload scale, rule (18)), `witness` (the stiffness witness),
//! `synthesis` (the optimal preload) and `stream` (the streaming route, also reachable as
//! `polybound_float::signoff::stream`; cf. `polybound_signoff::stream`); `lp` is the
//! general-form LP the witness and the synthesis lower to [`crate::simplex`] (cf.
//! `polybound_simplex::Problem`).

mod cones;
mod lp;
pub mod stream;
mod synthesis;
mod vertices;
mod witness;

pub(crate) use cones::overall_worst;
pub use cones::{
    evaluate, extremes, lemma_5_1, preload_scale, FloatEvaluation, FloatExtremes, FloatLemma51,
    FloatPreloadScale, FloatViolation, Inequality,
};
pub use synthesis::{
    requirements, synthesize, FloatSynthesis, FloatSynthesisFailure, SynthesisObjective,
};
pub use vertices::{vertices, FloatVertex};
pub use witness::{stiffness_witness, FloatStiffnessWitness, MAX_EPSILON_EXPONENT};

use crate::prepare;
use crate::{FloatError, FloatGrasp, Tolerances};
use std::fmt;

// The private items the unit tests (`tests.rs`, `use super::*`) reach.
#[cfg(test)]
use crate::basis::{self, lexicographic};
#[cfg(test)]
use crate::vec3::dot;
#[cfg(test)]
use crate::{prepare_balanced, topes};
#[cfg(test)]
use lp::{GeneralLp, GeneralOutcome, Rel};
#[cfg(test)]
use vertices::{merge_with_bases, zero_threshold};
#[cfg(test)]
use witness::{interior_point_by_dual, interior_point_primal, solve3};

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

#[cfg(test)]
mod tests;
