//! Random stiffness sampling: every eq. (25) response with a random positive
//! diagonal Σ lies in P̄, and responses with Σ concentrated on a basis approach the
//! vertices.

use crate::spatial_common as common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::response::response;
use polybound_geometry::SignVector;
use polybound_geometry::{basic_solutions, bound, Algorithm, Bound, GraspMatrix};
use proptest::prelude::*;

fn frac(p: i64, q: i64) -> Rational {
    Rational::new(p.into(), q.into())
}

fn dot(a: &[Rational], b: &[Rational]) -> Rational {
    a.iter().zip(b).fold(r(0), |s, (x, y)| s + x.clone() * y)
}

/// y ∈ P̄: in U, conforming to some tope, and in the hull of the vertices of U ∩ K̄_X for
/// every tope X it conforms to (that piece is the hull of its vertices: it is bounded).
fn assert_in_bound(
    g: &GraspMatrix<Rational, 6>,
    w: &[Rational; 6],
    b: &Bound<Rational>,
    y: &[Rational],
) {
    let back = g.apply(y);
    assert!(
        back.iter().zip(w).all(|(a, c)| (a.clone() + c).is_zero()),
        "in U"
    );
    let s = SignVector::of(y);
    let xs: Vec<&SignVector> = b.topes.iter().filter(|x| s.conforms_to(x)).collect();
    assert!(!xs.is_empty(), "{s} conforms to a tope");
    for x in xs {
        let members: Vec<Vec<Rational>> = b
            .vertices
            .iter()
            .filter(|v| SignVector::of(v).conforms_to(x))
            .cloned()
            .collect();
        assert!(
            in_hull(y, &members),
            "y in the hull of the piece of tope {x}"
        );
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, .. ProptestConfig::default() })]

    #[test]
    fn random_stiffness_lands_in_the_bound(
        (g, w) in random_grasp(2..=3),
        sigmas in prop::collection::vec(prop::collection::vec((1i64..=40, 1i64..=40), 9), 6),
    ) {
        let b = bound(&g, &w, Algorithm::Basis).unwrap();
        for s in &sigmas {
            let sigma: Vec<Rational> = s.iter().take(g.dim()).map(|&(p, q)| frac(p, q)).collect();
            let y = response(&g, &sigma, &w).unwrap();
            assert_in_bound(&g, &w, &b, &y);
        }
        assert_in_bound(&g, &w, &b, &g.min_norm_solution(&w).unwrap());
    }

    /// σ_j ∈ [1, 2] on a basis B and ε·[1, 2] elsewhere (ε = 10⁻¹⁸): y → y_B as ε → 0 (on
    /// independent rows R, Ḡ_R Σ Ḡ_Rᵀ → Ḡ_{R,B} Σ_B Ḡ_{R,B}ᵀ, invertible, so q stays bounded,
    /// y off B is O(ε) and Ḡ_B y_B = −w forces y_B to the basic solution). Hence for a random
    /// functional c the best sample is never above the best vertex (samples lie in P̄) and
    /// is within 1/1000 of the vertex range below it.
    #[test]
    fn concentrated_stiffness_approaches_the_vertices(
        (g, w) in random_grasp(2..=3),
        c in prop::collection::vec(-5i64..=5, 9),
        jitter in prop::collection::vec(1i64..=8, 9),
    ) {
        let b = bound(&g, &w, Algorithm::Basis).unwrap();
        prop_assume!(!b.vertices.is_empty());
        let c: Vec<Rational> = (0..g.dim()).map(|j| r(c[j % c.len()])).collect();
        let eps = frac(1, 1_000_000_000_000_000_000);
        let mut best_sample: Option<Rational> = None;
        for basis in basic_solutions(&g, &w).iter().map(|s| &s.basis) {
            let sigma: Vec<Rational> = (0..g.dim())
                .map(|j| {
                    let base = frac(8 + jitter[j % jitter.len()], 8);
                    if basis.contains(&j) { base } else { base * &eps }
                })
                .collect();
            let y = response(&g, &sigma, &w).unwrap();
            assert_in_bound(&g, &w, &b, &y);
            let v = dot(&c, &y);
            if best_sample.as_ref().is_none_or(|m| v > *m) {
                best_sample = Some(v);
            }
        }
        let values: Vec<Rational> = b.vertices.iter().map(|v| dot(&c, v)).collect();
        let hi = values.iter().max().unwrap().clone();
        let lo = values.iter().min().unwrap().clone();
        let best = best_sample.unwrap();
        prop_assert!(best <= hi);
        prop_assert!((hi.clone() - &best) * r(1000) <= hi - lo);
    }
}

#[test]
fn response_refuses_nonpositive_stiffness() {
    let (g, w) = tripod();
    let mut sigma = vec![r(1); g.dim()];
    assert!(response(&g, &sigma, &w).is_some());
    sigma[4] = r(0);
    assert!(response(&g, &sigma, &w).is_none());
    assert!(response(&g, &sigma[..3], &w).is_none());
}
