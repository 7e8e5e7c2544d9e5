//! Sign-off when something is known about the stiffness (Corollary 3.2, docs/math.md fact 6):
//! the same extremes, verdict, least preload scale and preload synthesis, over the
//! sharpened bound P̄_S(W) instead of P̄(W).
//!
//! Everything a sign-off decides is the minimum of one of a few linear forms of the force
//! change y over the bound: per contact i, Δα_n (separation and m_i), μΔα_n ∓ Δα_t (the two
//! slip inequalities) and ±Δα_t (M_i = max |Δα_t|). Over P̄_S(W) each minimum is one exact
//! LP per tope ([`LiftedPieces::minimize`]). The minimisers of those 5k forms form a finite
//! point set A ⊆ P̄_S(W) on which every one of the forms attains its minimum over P̄_S(W), so
//! the vertex-list functions of [`crate::cones`] and [`crate::synthesis`], run on A, give the
//! exact answers for P̄_S(W): a minimum over A is ≤ the LP value (A holds the minimiser) and
//! ≥ it (A ⊆ P̄_S(W)). A is *not* the vertex set of P̄_S(W); it is what the decisions need.
//!
//! No vertex enumeration is needed, so there is no size limit beyond the unrestricted one:
//! 5k·(number of topes) LPs of 2k + 3 + r unknowns and 4 + 2k rows.

use crate::cones::{evaluate, extremes, lemma_5_1, preload_scale};
use crate::vertices::Vertex;
use crate::witness::{stiffness_witness_of, StiffnessWitness};
use crate::{Setup, Signoff};
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::linalg::dot3;
use polybound_geometry::stiffness::{Intervals, LiftedPieces, LiftedPoint, StiffnessError};

/// A point of P̄_S(W) where some decision form attains its minimum.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Attainer<F> {
    /// The point, as a [`Vertex`] of the cone functions (`basis` empty: it is an LP
    /// optimum, not a basic solution; `wrench_vertex` is the wrench vertex when the point's
    /// wrench is one, else the vertex of largest weight — see `weights`).
    pub vertex: Vertex<F>,
    /// The lifted point: tope, p = −q̇ and the wrench weights λ (Σλ_r w_r = −Ḡy).
    pub lifted: LiftedPoint<F>,
}

impl<F: OrderedField> Attainer<F> {
    /// True when the point's wrench is a vertex of the wrench set.
    pub fn at_wrench_vertex(&self) -> bool {
        self.lifted.wrench_vertex().is_some()
    }
}

/// The decision forms of contact i, as (coordinate, coefficient) lists: Δα_n, μΔα_n − Δα_t,
/// μΔα_n + Δα_t, Δα_t, −Δα_t.
fn forms<F: OrderedField>(i: usize, mu: &F) -> Vec<Vec<(usize, F)>> {
    let (t, n) = (2 * i, 2 * i + 1);
    vec![
        vec![(n, F::one())],
        vec![(n, mu.clone()), (t, -F::one())],
        vec![(n, mu.clone()), (t, F::one())],
        vec![(t, F::one())],
        vec![(t, -F::one())],
    ]
}

/// The attainer set A of the module doc, deduplicated by force change, in first-found order.
///
/// # Errors
/// [`StiffnessError::Unbalanced`] when some wrench vertex is outside the range of Ḡ, and
/// [`StiffnessError::Intervals`] when the intervals do not match the grasp.
pub fn attainers<F: OrderedField>(
    s: &Setup<F>,
    iv: &Intervals<F>,
) -> Result<Vec<Attainer<F>>, StiffnessError> {
    let lifted = LiftedPieces::new(&s.grasp, iv, &s.wrench_vertices)?;
    let mut out: Vec<Attainer<F>> = Vec::new();
    for (i, mu) in s.friction.iter().enumerate() {
        for c in forms(i, mu) {
            // P̄_S(W) ⊇ P̄_S(w_1) ≠ ∅ for a balanced wrench with positive-containing intervals.
            let Some((_, pt)) = lifted.minimize(&c) else {
                return Err(StiffnessError::Intervals(
                    "the sharpened bound is empty (no stiffness in the intervals balances the wrench)"
                        .into(),
                ));
            };
            if out.iter().any(|a| a.vertex.y == pt.y) {
                continue;
            }
            let wrench_vertex = pt.wrench_vertex().unwrap_or_else(|| {
                (0..pt.lambda.len())
                    .max_by(|&a, &b| pt.lambda[a].cmp(&pt.lambda[b]).then(b.cmp(&a)))
                    .unwrap_or(0)
            });
            out.push(Attainer {
                vertex: Vertex {
                    wrench_vertex,
                    basis: Vec::new(),
                    y: pt.y.clone(),
                },
                lifted: pt,
            });
        }
    }
    Ok(out)
}

/// A stiffness inside the intervals whose eq.-(25) response is exactly the lifted point's y:
/// σ_j = y_j/ḡ_j·p where ḡ_j·p ≠ 0 (inside I_j by the LP's constraints), and any value of
/// I_j where y_j = 0 = ḡ_j·p. `None` when some y_j ≠ 0 has ḡ_j·p = 0 (σ_j = ∞: a limit of
/// responses, not a response) or a σ_j is irrational (the witness reports rationals).
pub fn exact_witness<F: OrderedField>(
    s: &Setup<F>,
    iv: &Intervals<F>,
    a: &Attainer<F>,
) -> Option<StiffnessWitness<F>> {
    if !a.at_wrench_vertex() {
        return None;
    }
    let p = &a.lifted.p;
    let mut sigma = Vec::with_capacity(a.vertex.y.len());
    for (j, yj) in a.vertex.y.iter().enumerate() {
        let gp = dot3(&s.grasp.columns[j], p);
        let v = if gp.is_zero() {
            if !yj.is_zero() {
                return None;
            }
            // Any σ in I_j works; the lower end if it is positive, else a positive point.
            if iv.lo[j].is_positive() {
                iv.lo[j].clone()
            } else {
                match &iv.hi[j] {
                    Some(h) if *h < F::one() => h.clone(),
                    _ => F::one(),
                }
            }
        } else {
            yj.clone() / &gp
        };
        if !v.is_positive() {
            return None;
        }
        sigma.push(Rational::from_quadratic(&v.to_quadratic())?);
    }
    Some(StiffnessWitness {
        tope: Some(a.lifted.tope.clone()),
        stiffness: Some(sigma),
        epsilon_exponent: None,
        response: Some(a.vertex.y.clone()),
        distance: Some(F::zero()),
        tolerance: F::zero(),
    })
}

/// The sign-off of [`crate::sign_off`] over P̄_S(W), with the attainers as its vertex list.
/// The witness of a failure is exact ([`exact_witness`]) when it can be, else the
/// unrestricted 1 % witness of [`stiffness_witness`] (which may use stiffnesses outside the
/// intervals; `tolerance` > 0 tells the two apart).
pub fn sign_off_sharpened<F: OrderedField>(
    s: &Setup<F>,
    iv: &Intervals<F>,
) -> Result<(Signoff<F>, Vec<Attainer<F>>), StiffnessError> {
    let att = attainers(s, iv)?;
    let vs: Vec<Vertex<F>> = att.iter().map(|a| a.vertex.clone()).collect();
    let k = s.contacts();
    let ext = extremes(&vs, k);
    let f0 = s.preload_or_zero();
    let evaluation = evaluate(&vs, &s.friction, &f0);
    let scale = preload_scale(&vs, &s.friction, &f0);
    let lemma = lemma_5_1(&ext, &s.friction, s.preload.as_deref());
    let witness = evaluation.worst.as_ref().map(|v| {
        exact_witness(s, iv, &att[v.vertex]).unwrap_or_else(|| {
            let vx = &vs[v.vertex];
            stiffness_witness_of(
                &s.grasp,
                &vx.y,
                &s.wrench_vertices[vx.wrench_vertex],
                &vx.basis,
            )
        })
    });
    Ok((
        Signoff {
            vertices: vs,
            extremes: ext,
            evaluation,
            preload_scale: scale,
            lemma_5_1: lemma,
            stiffness_witness: witness,
        },
        att,
    ))
}
