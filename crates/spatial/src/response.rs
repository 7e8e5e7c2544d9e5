//! The unique response to a known diagonal stiffness (eq. (25) in three dimensions):
//! y = −Σ Ḡᵀ (Ḡ Σ Ḡᵀ)⁺ w, computed on r = rank(Ḡ) independent rows R of Ḡ:
//! (Ḡ_R Σ Ḡ_Rᵀ) q = w_R, y = −Σ Ḡ_Rᵀ q.
//!
//! Why this is eq. (25): Ḡ_R Σ Ḡ_Rᵀ is r × r positive definite (Ḡ_R has full row rank and
//! Σ > 0 on the active coordinates; inactive columns are zero), so q is unique; then
//! Ḡ_R y = −w_R, and the other rows of Ḡ are combinations of the rows R with the same
//! combination of w's entries (w in the range of Ḡ), so Ḡ y = −w. And y = −Σ Ḡᵀ q̇ with q̇
//! = q on R, 0 elsewhere: y ∈ V. So y ∈ U ∩ V = P ⊂ P̄.
//!
//! Cost: an r × 3k by 3k × r product and one r × r solve, O(k) field operations.

use crate::basic::independent_rows;
use crate::grasp::GraspMatrix;
use polybound_exact::OrderedField;
use polybound_geometry::linalg::solve_square;

/// y(Σ) for Σ = diag(`sigma`), one σ per coordinate (values of inactive coordinates are
/// ignored: their force is identically 0). `None` when some active σ_j ≤ 0, `sigma` has the
/// wrong length, or w is not in the range of Ḡ.
pub fn response<F: OrderedField>(g: &GraspMatrix<F>, sigma: &[F], w: &[F; 6]) -> Option<Vec<F>> {
    if sigma.len() != g.dim() || (0..g.dim()).any(|j| g.active[j] && !sigma[j].is_positive()) {
        return None;
    }
    let rows = independent_rows(g);
    let n = g.dim();
    let weight = |j: usize| {
        if g.active[j] {
            sigma[j].clone()
        } else {
            F::zero()
        }
    };
    let m: Vec<Vec<F>> = rows
        .iter()
        .map(|&a| {
            rows.iter()
                .map(|&b| {
                    (0..n).fold(F::zero(), |s, j| {
                        let (x, y) = (&g.columns[j][a], &g.columns[j][b]);
                        if x.is_zero() || y.is_zero() {
                            s
                        } else {
                            s + weight(j) * x * y
                        }
                    })
                })
                .collect()
        })
        .collect();
    let rhs: Vec<F> = rows.iter().map(|&a| w[a].clone()).collect();
    let q = if rows.is_empty() {
        Vec::new()
    } else {
        solve_square(&m, &rhs)?
    };
    let y: Vec<F> = (0..n)
        .map(|j| {
            let d = rows
                .iter()
                .zip(&q)
                .fold(F::zero(), |s, (&a, qa)| s + g.columns[j][a].clone() * qa);
            -(weight(j) * &d)
        })
        .collect();
    let back = g.apply(&y);
    back.iter()
        .zip(w)
        .all(|(a, b)| (a.clone() + b).is_zero())
        .then_some(y)
}

/// −Ḡ†w, the least-norm solution of Ḡ y = −w: the response with Σ = identity (it lies in
/// P̄, Lemma 3.3). `None` if w is not in the range of Ḡ.
pub fn min_norm_solution<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 6]) -> Option<Vec<F>> {
    response(g, &vec![F::one(); g.dim()], w)
}
