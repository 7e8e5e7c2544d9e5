//! The paper's Appendix C, step by step, for benchmarking against.
//!
//! Steps 2–5 (the cells of the great-circle arrangement and their sign vectors Z_i) are
//! [`crate::topes::topes`] (the sweep). Step 6 calls ASK(2k, U, Z_i) per tope: U ∩ K̄_{Z_i}
//! ≠ ∅ iff −w ∈ cone{Z_ij ḡ_j} (docs/math.md fact 2, a 3-row LP). Step 7 calls, for each
//! occupied tope and each coordinate j, ASK(2k−1, U_j, Z_ij): does U meet the boundary
//! (2k−1)-quadrant of K̄_{Z_i} on y_j = 0 — the same LP without column j. The output is the
//! paper's: per occupied tope the list L_i of coordinate hyperplanes the piece touches
//! (facets and merely touching hyperplanes alike, docs/math.md fact 5). Quadrants are taken
//! closed, as everywhere in polybound (P̄).
//!
//! Cost, as the paper counts it: O(k²) topes, 1 + 2k LPs of 3 rows and ≤ 2k columns each:
//! O(k³) LPs. It gives no vertices; [`crate::bound`] (basis route) gives pieces, true facets
//! and vertices. `benches/appendix_c.rs` times both.

use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use polybound_simplex::feasible_point;

/// One occupied 2k-quadrant and its list L_i (0-based coordinates, increasing).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TouchingList {
    pub tope: SignVector,
    pub touching: Vec<usize>,
}

/// ASK: is U ∩ K̄_X ∩ {y_j = 0 for j in `zero`} nonempty? The 3-row LP
/// {Σ_{j ∉ zero} X_j ḡ_j x_j = −w, x ≥ 0}.
fn ask<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    x: &SignVector,
    zero: Option<usize>,
) -> bool {
    let free: Vec<usize> = (0..g.dim()).filter(|&j| Some(j) != zero).collect();
    let a: Vec<Vec<F>> = (0..3)
        .map(|r| {
            free.iter()
                .map(|&j| F::from_i64(x.0[j] as i64) * &g.columns[j][r])
                .collect()
        })
        .collect();
    let b: Vec<F> = w.iter().map(|v| -v.clone()).collect();
    feasible_point(&a, &b).is_some()
}

/// Appendix C, steps 2–7: the occupied topes (the index set I, in the sweep's order) with
/// their lists L_i.
pub fn touching_lists<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 3]) -> Vec<TouchingList> {
    topes(g)
        .into_iter()
        .filter(|x| ask(g, w, x, None))
        .map(|x| {
            let touching = (0..g.dim()).filter(|&j| ask(g, w, &x, Some(j))).collect();
            TouchingList { tope: x, touching }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basic::basic_solutions;
    use crate::grasp::PointContact;
    use polybound_exact::Rational;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }

    /// A second route: the piece U ∩ K̄_X is the hull of the basic solutions conforming to X
    /// (docs/math.md fact 3), so it touches y_j = 0 iff one of them has y_j = 0.
    fn by_vertices(g: &GraspMatrix<Rational>, w: &[Rational; 3]) -> Vec<TouchingList> {
        let sols = basic_solutions(g, w);
        topes(g)
            .into_iter()
            .filter_map(|x| {
                let conforming: Vec<&Vec<Rational>> = sols
                    .iter()
                    .map(|s| &s.y)
                    .filter(|y| SignVector::of(y).conforms_to(&x))
                    .collect();
                if conforming.is_empty() {
                    return None;
                }
                let touching = (0..g.dim())
                    .filter(|&j| conforming.iter().any(|y| y[j].is_zero()))
                    .collect();
                Some(TouchingList { tope: x, touching })
            })
            .collect()
    }

    /// Small deterministic pseudo-random grasps (a linear congruential generator: the
    /// test must not depend on a crate's stream).
    fn grasp(seed: u64, k: usize) -> GraspMatrix<Rational> {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 33) % 7) as i64 - 3
        };
        let contacts: Vec<PointContact<Rational>> = (0..k)
            .map(|_| {
                let position = [r(next()), r(next())];
                let (mut nx, ny) = (next(), next());
                if nx == 0 && ny == 0 {
                    nx = 1;
                }
                PointContact {
                    position,
                    normal: [r(nx), r(ny)],
                }
            })
            .collect();
        GraspMatrix::new(&contacts)
    }

    #[test]
    fn appendix_c_lists_equal_the_zero_sets_of_conforming_vertices() {
        let mut compared = 0;
        for seed in 0..40u64 {
            let k = 2 + (seed % 3) as usize;
            let g = grasp(seed, k);
            let w = [r(1), r(-1), r(2)];
            if !g.balances(&w) {
                continue;
            }
            let lists = touching_lists(&g, &w);
            assert_eq!(lists, by_vertices(&g, &w), "seed {seed}");
            compared += usize::from(!lists.is_empty());
        }
        // the comparison must not be vacuous
        assert!(compared >= 20, "only {compared} grasps had occupied topes");
    }
}
