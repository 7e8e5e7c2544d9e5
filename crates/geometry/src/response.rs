//! The unique response to a known stiffness (eq. 25): with Σ = diag(σ) > 0 the force change
//! is y = −ΣḠᵀq̇ where ḠΣḠᵀq̇ = w. It lies in U (Ḡy = −w) and in V by construction, so in P̄.

use crate::grasp::GraspMatrix;
use crate::linalg::{solve_any, solve_square};
use polybound_exact::OrderedField;

/// y(Σ) for σ_j > 0 (in α coordinates); `None` if w is not in the range of Ḡ.
pub fn response<F: OrderedField>(g: &GraspMatrix<F>, sigma: &[F], w: &[F; 3]) -> Option<Vec<F>> {
    let k = g.weighted_gram(sigma);
    let rhs = w.to_vec();
    let q = solve_square(&k, &rhs).or_else(|| solve_any(&k, &rhs, 3))?;
    let y: Vec<F> = g
        .columns
        .iter()
        .zip(sigma)
        .map(|(c, s)| {
            -(s.clone() * &(c[0].clone() * &q[0] + c[1].clone() * &q[1] + c[2].clone() * &q[2]))
        })
        .collect();
    let back = g.apply(&y);
    back.iter()
        .zip(w)
        .all(|(a, b)| (a.clone() + b).is_zero())
        .then_some(y)
}
