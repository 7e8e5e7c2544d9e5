//! Topes of the central arrangement {p ∈ R³ : ḡ_j · p = 0} (MATH.md fact 1).
//!
//! Every full-dimensional cell C of a central arrangement in R³ whose normals span R³ has a
//! vertex ray u (a line where two planes meet), an edge of C leaving u along some direction e
//! tangent to one of the planes through u, and lies on one side f of that edge. The sign of
//! ḡ_j at the point u + εe + ε²f (ε → 0⁺) is the first nonzero of (ḡ_j·u, ḡ_j·e, ḡ_j·f):
//! a *lexicographic sign*. So the topes are exactly the lexicographic signs over
//! u = ±ḡ_a × ḡ_b (a < b, not parallel), e = ±u × ḡ_l (l ∈ {a, b}: every plane through u
//! pairs with a or b to give the same u, so edges along all of them are reached), f = ±u × e.
//! When the normals span only a plane (rank 2: every plane contains one line) the same
//! construction works with u that line. No 2^(2k) search and no special cases for several
//! planes through one line, parallel planes or repeated columns.
//!
//! Cost: C(2k, 2) pairs × 16 candidates × 2k dot products = O(k³) field operations, plus
//! hashing; at most 2 + 2k(2k − 1) distinct topes (Lemma 3.5).

use crate::grasp::GraspMatrix;
use crate::linalg::{cross, dot3, scale3};
use crate::signs::{sign_of, SignVector};
use polybound_exact::OrderedField;
use std::collections::BTreeSet;

/// The sorted tope sign vectors (no zeros: every ḡ_j ≠ 0 since normals are nonzero).
pub fn topes<F: OrderedField>(g: &GraspMatrix<F>) -> Vec<SignVector> {
    let cols = &g.columns;
    let n = cols.len();
    let mut found = BTreeSet::new();
    let neg = -F::one();
    for a in 0..n {
        for b in a + 1..n {
            let u0 = cross(&cols[a], &cols[b]);
            if u0.iter().all(|x| x.is_zero()) {
                continue; // parallel planes meet in no line
            }
            for u in [u0.clone(), scale3(&neg, &u0)] {
                for l in [a, b] {
                    let e0 = cross(&u, &cols[l]);
                    for e in [e0.clone(), scale3(&neg, &e0)] {
                        let f0 = cross(&u, &e);
                        for f in [f0.clone(), scale3(&neg, &f0)] {
                            found.insert(lexicographic_sign(cols, &u, &e, &f));
                        }
                    }
                }
            }
        }
    }
    found.into_iter().collect()
}

/// The sign vector of Ḡᵀ(u + εe + ε²f) for infinitesimal ε > 0.
pub fn lexicographic_sign<F: OrderedField>(
    cols: &[[F; 3]],
    u: &[F; 3],
    e: &[F; 3],
    f: &[F; 3],
) -> SignVector {
    SignVector(
        cols.iter()
            .map(|c| {
                let s = sign_of(&dot3(c, u));
                if s != 0 {
                    return s;
                }
                let s = sign_of(&dot3(c, e));
                if s != 0 {
                    return s;
                }
                sign_of(&dot3(c, f))
            })
            .collect(),
    )
}

/// A point p strictly inside the cell of tope `x` (sign(Ḡᵀp) = x), found by an LP:
/// maximise t subject to x_j ḡ_j·p ≥ t, −1 ≤ p_i ≤ 1. `None` if `x` is not a tope.
pub fn interior_point<F: OrderedField>(g: &GraspMatrix<F>, x: &SignVector) -> Option<[F; 3]> {
    use polybound_simplex::{Outcome, Problem, Relation, Sense};
    // variables p0 p1 p2 (free), t (free); constraint x_j ḡ_j·p − t ≥ 0.
    let mut lp = Problem::new(4);
    for v in 0..4 {
        lp.set_free(v);
    }
    for (c, s) in g.columns.iter().zip(&x.0) {
        let s = F::from_i64(*s as i64);
        let mut row: Vec<(usize, F)> = (0..3).map(|i| (i, s.clone() * &c[i])).collect();
        row.push((3, -F::one()));
        lp.add_constraint(row, Relation::Ge, F::zero());
    }
    for i in 0..3 {
        lp.add_constraint(vec![(i, F::one())], Relation::Le, F::one());
        lp.add_constraint(vec![(i, F::one())], Relation::Ge, -F::one());
    }
    lp.set_objective(Sense::Maximize, vec![(3, F::one())]);
    match lp.solve() {
        Outcome::Optimal(s) if s.value.is_positive() => {
            Some([s.x[0].clone(), s.x[1].clone(), s.x[2].clone()])
        }
        _ => None,
    }
}
