//! Fixture sign-off over a convex wrench set (docs/math.md fact 4), exactly, over any
//! [`OrderedField`].
//!
//! For a convex wrench set W with vertices w_r, every point of P̄(W) = ∪_{w∈W} P̄(w) is a
//! convex combination of the basic solutions y_B(w_r) (y_B is linear in w), and each
//! y_B(w_r) lies in P̄(w_r) ⊆ P̄(W). So conv P̄(W) = conv{y_B(w_r)}, and everything convex
//! or linear about P̄(W) is decided on that finite set:
//!
//! - [`vertices`]: the distinct basic solutions at every wrench vertex, each with the wrench
//!   vertex and the basis that produced it (O(r · C(2k, 3)) 3×3 solves);
//! - [`cones`]: per-contact extremes m_i = min Δα_n and M_i = max |Δα_t|, the closed
//!   friction-cone verdict with a preload f0, the least preload scale λ, and the paper's
//!   rule (18) (Lemma 5.1);
//! - [`witness`]: for a violating vertex, an explicit stiffness Σ whose eq.-(25) response is
//!   within 1 % of it, so a failure is a physical possibility and not an artefact of the hull;
//! - [`stiffness`]: the same decisions over the bound sharpened by stiffness intervals
//!   (Corollary 3.2), by exact LPs per tope;
//! - [`synthesis`]: an optimal equilibrium preload (f0 ∈ ker Ḡ) by the exact simplex, or why
//!   none exists.
//!
//! Friction tests are in α coordinates: a contact force is α_t t_i + α_n n_i with |t_i| =
//! |n_i|, so |f_t| ≤ μ f_n ⇔ |α_t| ≤ μ α_n whatever the length of the given normal.

pub mod cones;
pub mod planar;
pub mod span;
pub mod spatial;
pub mod stiffness;
pub mod stream;
pub mod surd;
pub mod synthesis;
pub mod vertices;
pub mod witness;

pub use cones::{
    evaluate, extremes, lemma_5_1, min_preload_scale, preload_scale, Evaluation, Extremes,
    Inequality, Lemma51, PreloadScale, Violation,
};
pub use synthesis::{synthesize, synthesize_for, Objective, Synthesis, SynthesisFailure};
pub use vertices::{vertices, Unbalanced, Vertex};
pub use witness::{stiffness_witness, stiffness_witness_of, StiffnessWitness};

use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;

/// Everything a sign-off needs, in the engine's field.
#[derive(Clone, Debug)]
pub struct Setup<F> {
    pub grasp: GraspMatrix<F>,
    /// μ_i per contact.
    pub friction: Vec<F>,
    /// (α_t, α_n) per contact, in equilibrium (Ḡ f0 = 0); `None` means f0 = 0.
    pub preload: Option<Vec<[F; 2]>>,
    /// The vertices of the wrench set (distinct).
    pub wrench_vertices: Vec<[F; 3]>,
}

impl<F: OrderedField> Setup<F> {
    pub fn contacts(&self) -> usize {
        self.grasp.dim() / 2
    }

    /// The preload, with f0 = 0 when none is given.
    pub fn preload_or_zero(&self) -> Vec<[F; 2]> {
        self.preload
            .clone()
            .unwrap_or_else(|| vec![[F::zero(), F::zero()]; self.contacts()])
    }
}

/// The complete sign-off of a [`Setup`].
#[derive(Clone, Debug)]
pub struct Signoff<F> {
    pub vertices: Vec<Vertex<F>>,
    pub extremes: Vec<Extremes<F>>,
    pub evaluation: Evaluation<F>,
    /// The scales λ with which λ·preload passes.
    pub preload_scale: Option<PreloadScale<F>>,
    pub lemma_5_1: Vec<Lemma51<F>>,
    /// For a failure: a stiffness realising (within 1 %) the witness vertex.
    pub stiffness_witness: Option<StiffnessWitness<F>>,
}

impl<F: OrderedField> Signoff<F> {
    pub fn passes(&self) -> bool {
        self.evaluation.worst.is_none()
    }
}

/// Runs the whole sign-off: vertices, extremes, verdict, least scale, rule (18), and for a
/// failure a stiffness witness.
pub fn sign_off<F: OrderedField>(s: &Setup<F>) -> Result<Signoff<F>, Unbalanced> {
    let vs = vertices(&s.grasp, &s.wrench_vertices)?;
    let k = s.contacts();
    let ext = extremes(&vs, k);
    let f0 = s.preload_or_zero();
    let evaluation = evaluate(&vs, &s.friction, &f0);
    let scale = preload_scale(&vs, &s.friction, &f0);
    let lemma = lemma_5_1(&ext, &s.friction, s.preload.as_deref());
    let stiffness_witness = evaluation.worst.as_ref().map(|v| {
        let vx = &vs[v.vertex];
        stiffness_witness_of(
            &s.grasp,
            &vx.y,
            &s.wrench_vertices[vx.wrench_vertex],
            &vx.basis,
        )
    });
    Ok(Signoff {
        vertices: vs,
        extremes: ext,
        evaluation,
        preload_scale: scale,
        lemma_5_1: lemma,
        stiffness_witness,
    })
}
