//! A known stiffness: the unique eq.-(25) response with its motion (the point of P̄_S a
//! single stiffness gives).

use super::states::solve_unique;
use crate::grasp::GraspMatrix;
use crate::linalg::{dot3, null_space, rank};
use polybound_exact::OrderedField;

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
