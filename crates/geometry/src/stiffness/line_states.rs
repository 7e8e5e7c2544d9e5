//! The rank-3 states with two plane constraints: p on a line, solved in closed form by
//! Cramer's rule, three scalars updated per Gray-code step.

use super::states::{record, Candidates, State};
use super::Intervals;
use crate::grasp::GraspMatrix;
use crate::linalg::{cross, dot3};
use polybound_exact::OrderedField;

/// The states with two plane constraints (apex or inf) when rank Ḡ = 3: p = t·d on the line
/// d = ḡ_a × ḡ_b, and the two unknowns y_u, y_v (u, v the free and inf coordinates). By
/// Cramer's rule with n = ḡ_u × ḡ_v and m(σ) = Σ σ_j (ḡ_j·d) ḡ_j:
/// Δ = m·n, t = −(w·n)/Δ, y_u = −m·(w × ḡ_v)/Δ, y_v = −m·(ḡ_u × w)/Δ — three scalars,
/// each linear in σ, so a Gray-code step costs O(1) and only feasible points cost O(k).
/// Returns false (nothing done) for other states.
#[allow(clippy::too_many_arguments)]
pub(super) fn line_states<F: OrderedField>(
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
