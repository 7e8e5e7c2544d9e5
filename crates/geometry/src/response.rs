//! The unique force change for a known stiffness (eq. 25): with Σ = diag(σ) > 0 the force
//! change is y = −ΣḠᵀq̇ where ḠΣḠᵀq̇ = w. It lies in U (Ḡy = −w) and in V by construction,
//! so in P̄. Planar and spatial alike ([`GraspMatrix::response`] has the derivation).

use crate::grasp::GraspMatrix;
use polybound_exact::OrderedField;

/// y(Σ) for σ_j > 0 on the active coordinates (in α coordinates); `None` if w is not in
/// the range of Ḡ or some active σ_j ≤ 0.
pub fn response<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    sigma: &[F],
    w: &[F; W],
) -> Option<Vec<F>> {
    g.response(sigma, w)
}
