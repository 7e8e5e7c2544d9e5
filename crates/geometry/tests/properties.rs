//! Property tests on generated rational grasps: every algorithm against a second, simpler
//! one. Data are small integers, so degenerate arrangements (parallel normals, repeated
//! columns, concurrent lines) come up often.

use crate::common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::linalg::{affine_dimension, dot3, rank};
use polybound_geometry::response::response;
use polybound_geometry::topes::{interior_point, topes};
use polybound_geometry::{bound, Algorithm, GraspMatrix, SignVector};
use proptest::prelude::*;

fn contact() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-4i64..=4, -4i64..=4, -3i64..=3, -3i64..=3)
        .prop_filter("nonzero normal", |c| c.2 != 0 || c.3 != 0)
}

fn grasp(kmin: usize, kmax: usize) -> impl Strategy<Value = GraspMatrix<Rational>> {
    prop::collection::vec(contact(), kmin..=kmax).prop_map(|cs| grasp_int(&cs))
}

fn wrench() -> impl Strategy<Value = [Rational; 3]> {
    (-3i64..=3, -3i64..=3, -3i64..=3).prop_map(|(a, b, c)| [r(a), r(b), r(c)])
}

/// Brute force: X is a tope iff the cell {p : X_j ḡ_j·p > 0} is nonempty (an LP).
fn brute_force_topes(g: &GraspMatrix<Rational>) -> Vec<SignVector> {
    let n = g.dim();
    let mut out: Vec<SignVector> = (0u32..1 << n)
        .map(|bits| {
            SignVector(
                (0..n)
                    .map(|j| if bits >> j & 1 == 1 { 1 } else { -1 })
                    .collect(),
            )
        })
        .filter(|x| interior_point(g, x).is_some())
        .collect();
    out.sort();
    out
}

fn binomial(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// docs/math.md fact 1: the lexicographic enumeration finds exactly the 2^(2k) brute force's
    /// topes, and respects Lemma 3.5's bound 2 + 2k(2k−1).
    #[test]
    fn topes_match_brute_force(g in grasp(2, 4)) {
        let t = topes(&g);
        let k = g.dim() / 2;
        prop_assert!(t.len() <= 2 + 2 * k * (2 * k - 1));
        prop_assert_eq!(t, brute_force_topes(&g));
    }

    /// The two routes (basic solutions; LPs and face descent) give identical bounds. The LP
    /// route visits every face of every piece, so k stays ≤ 4 here (m ≤ 5); the `--ignored`
    /// sweep `routes_agree_k5_k6` goes further.
    #[test]
    fn basis_and_simplex_routes_agree(g in grasp(2, 4), w in wrench()) {
        routes_agree(&g, &w)?;
    }
}

fn routes_agree(g: &GraspMatrix<Rational>, w: &[Rational; 3]) -> Result<(), TestCaseError> {
    let (g, w) = (g.clone(), w.clone());
    {
        let a = bound(&g, &w, Algorithm::Basis);
        let b = bound(&g, &w, Algorithm::Simplex);
        prop_assert_eq!(&a, &b);
        if let Ok(b) = a {
            let k = g.dim() / 2;
            prop_assert!(b.vertices.len() <= binomial(2 * k, 3).max(1));
            prop_assert!(b.pieces.len() <= b.topes.len());
            for v in &b.vertices {
                let back = g.apply(v);
                prop_assert!(
                    back.iter().zip(&w).all(|(x, y)| (x.clone() + y).is_zero()),
                    "vertex not in U"
                );
            }
            // Dimensions and facets against plain affine ranks of the vertex sets
            // (docs/math.md fact 5).
            for p in &b.pieces {
                let vs: Vec<&Vec<Rational>> = p.vertices.iter().collect();
                prop_assert_eq!(affine_dimension(&vs), Some(p.dimension));
                for j in 0..g.dim() {
                    let face: Vec<&Vec<Rational>> =
                        vs.iter().copied().filter(|v| v[j].is_zero()).collect();
                    let is_facet = p.signs.0[j] != 0
                        && p.dimension > 0
                        && affine_dimension(&face).map(|d| d + 1) == Some(p.dimension);
                    prop_assert_eq!(
                        is_facet,
                        p.facets.contains(&j),
                        "facet {} of {}",
                        j,
                        p.signs
                    );
                }
            }
            // Lemma 3.3
            prop_assert!(b
                .pieces
                .iter()
                .any(|p| in_hull(&b.min_norm_solution, &p.vertices)));
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, .. ProptestConfig::default() })]

    #[test]
    #[ignore = "heavy sweep (minutes): the LP route on k = 5..6; CI runs the k ≤ 4 version"]
    fn routes_agree_k5_k6(g in grasp(5, 6), w in wrench()) {
        routes_agree(&g, &w)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, .. ProptestConfig::default() })]

    /// eq. (25): for any Σ > 0 — entries spread over twelve decades — the unique response is
    /// in U and inside the convex hull of one of the pieces of P̄.
    #[test]
    fn random_stiffness_lands_in_bound(
        g in grasp(2, 6),
        w in wrench(),
        exps in prop::collection::vec((-6i32..=6, 1i64..=9), 12),
    ) {
        let Ok(b) = bound(&g, &w, Algorithm::Basis) else { return Ok(()) };
        let ten = r(10);
        let sigma: Vec<Rational> = (0..g.dim()).map(|j| {
            let (e, m) = exps[j];
            let p = (0..e.unsigned_abs()).fold(r(1), |acc, _| acc * &ten);
            if e >= 0 { r(m) * p } else { r(m) / p }
        }).collect();
        let y = response(&g, &sigma, &w).expect("balanced wrench has a response");
        let back = g.apply(&y);
        prop_assert!(back.iter().zip(&w).all(|(x, z)| (x.clone() + z).is_zero()));
        let s = SignVector::of(&y);
        prop_assert!(b.topes.iter().any(|x| s.conforms_to(x)), "response {} outside every tope", s);
        prop_assert!(b.pieces.iter().any(|p| in_hull(&y, &p.vertices)), "response outside every piece");
    }

    /// Sampling approaches the vertices: for a nondegenerate vertex v (its support has full
    /// rank) in tope X, σ_j = −v_j/(ḡ_j·p) on the support (p inside tope −X) and σ_j = ε
    /// elsewhere gives responses that converge to v as ε → 0; within 1 % by ε = 10⁻⁶.
    #[test]
    fn stiffness_sampling_reaches_vertices(g in grasp(2, 4), w in wrench()) {
        let Ok(b) = bound(&g, &w, Algorithm::Basis) else { return Ok(()) };
        for v in &b.vertices {
            let support: Vec<usize> = (0..g.dim()).filter(|&j| !v[j].is_zero()).collect();
            let cols: Vec<Vec<Rational>> = (0..3).map(|r_| support.iter().map(|&j| g.columns[j][r_].clone()).collect()).collect();
            if support.is_empty() || rank(&cols) < g.rank() {
                continue; // degenerate vertex: the limit depends on how the ε's compare
            }
            let s = SignVector::of(v);
            let x = b.topes.iter().find(|x| s.conforms_to(x)).expect("vertex lies in some tope");
            let p = interior_point(&g, &x.negated()).expect("−X is a tope");
            let mut eps = r(1);
            let mut close = false;
            for _ in 0..6 {
                eps /= r(10);
                let sigma: Vec<Rational> = (0..g.dim()).map(|j| {
                    if v[j].is_zero() { eps.clone() } else { -(v[j].clone() / dot3(&g.columns[j], &p)) }
                }).collect();
                prop_assert!(sigma.iter().all(|s| s.is_positive()));
                let y = response(&g, &sigma, &w).unwrap();
                let err = y.iter().zip(v).map(|(a, c)| (a.clone() - c).abs()).max().unwrap();
                let scale = v.iter().map(|c| c.abs()).max().unwrap();
                if err * r(100) <= scale {
                    close = true;
                    break;
                }
            }
            prop_assert!(close, "responses do not approach vertex {:?}", v);
        }
    }
}
