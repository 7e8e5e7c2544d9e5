//! Properties on random grasps, k = 2..6: small-integer grasps (degenerate arrangements
//! are common: parallel, repeated and concurrent planes, coinciding contacts) and
//! generic real grasps.

use crate::common;

use common::*;
use polybound_float::*;
use proptest::prelude::*;

const TOL: Tolerances = Tolerances { rel: 1e-9 };

fn integer_grasp(k: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = FloatGrasp> {
    let contact = (
        (-3i32..=3, -3i32..=3),
        (-2i32..=2, -2i32..=2).prop_filter("nonzero normal", |n| *n != (0, 0)),
    );
    prop::collection::vec(contact, k).prop_map(|cs| FloatGrasp {
        positions: cs
            .iter()
            .map(|((x, y), _)| [*x as f64, *y as f64])
            .collect(),
        normals: cs
            .iter()
            .map(|(_, (x, y))| [*x as f64, *y as f64])
            .collect(),
    })
}

fn real_grasp(k: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = FloatGrasp> {
    let contact = (
        (-2.0..2.0f64, -2.0..2.0f64),
        (0.0..std::f64::consts::TAU, 0.5..2.0f64),
    );
    prop::collection::vec(contact, k).prop_map(|cs| FloatGrasp {
        positions: cs.iter().map(|((x, y), _)| [*x, *y]).collect(),
        normals: cs
            .iter()
            .map(|(_, (a, r))| [r * a.cos(), r * a.sin()])
            .collect(),
    })
}

fn grasp(k: std::ops::RangeInclusive<usize>) -> impl Strategy<Value = FloatGrasp> {
    prop_oneof![integer_grasp(k.clone()), real_grasp(k)]
}

fn wrench() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        (-3i32..=3, -3i32..=3, -3i32..=3).prop_map(|(a, b, c)| [a as f64, b as f64, c as f64]),
        (-2.0..2.0f64, -2.0..2.0f64, -2.0..2.0f64).prop_map(|(a, b, c)| [a, b, c]),
    ]
}

fn all_contacts_coincide(g: &FloatGrasp) -> bool {
    g.positions.iter().all(|p| p == &g.positions[0])
}

/// The bound, or `None` for a legitimately unbalanced rank-2 grasp (asserted to be one).
fn bound_or_unbalanced(g: &FloatGrasp, w: [f64; 3]) -> Option<FloatBound> {
    match bound(g, w, &TOL) {
        Ok(b) => Some(b),
        Err(FloatError::Unbalanced) => {
            assert!(
                all_contacts_coincide(g),
                "Unbalanced for a grasp of rank 3: {g:?}"
            );
            None
        }
        Err(e) => panic!("unexpected error {e} for {g:?}"),
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    /// Every vertex (and every basic solution) solves Ḡ y = −w.
    #[test]
    fn vertices_solve_the_equilibrium(g in grasp(2..=6), w in wrench()) {
        let Some(b) = bound_or_unbalanced(&g, w) else { return Ok(()) };
        prop_assert!(!b.vertices.is_empty());
        for v in &b.vertices {
            // ε = 1e-9 allows each snapped entry to move by ε · |ŷ|∞.
            prop_assert!(relative_residual(&g, w, v) < 1e-8, "{:?}", v);
        }
        for (basis, y) in basic_solutions(&g, w, &TOL).unwrap() {
            prop_assert_eq!(basis.len(), b.rank);
            prop_assert!(y.iter().enumerate().all(|(j, &v)| basis.contains(&j) || v == 0.0));
        }
    }

    /// −Ḡ†w is in P̄ (Σ = I in the paper's V): it lies in some piece.
    #[test]
    fn min_norm_solution_lies_in_a_piece(g in grasp(2..=6), w in wrench()) {
        let Some(b) = bound_or_unbalanced(&g, w) else { return Ok(()) };
        let y0 = min_norm_solution(&g, w).unwrap();
        prop_assert!(relative_residual(&g, w, &y0) < 1e-10);
        let tol = 1e-8 * y0.iter().fold(1.0_f64, |s, v| s.max(v.abs()));
        prop_assert!(b.pieces.iter().any(|p| conforms_within(&y0, &p.signs, tol)), "{:?} in no piece", y0);
    }

    /// Lemma 3.5: at most 2 + 2k(2k − 1) topes; each is a full `+-` string.
    #[test]
    fn tope_count_is_bounded(g in grasp(2..=6)) {
        let k = g.positions.len();
        let t = topes(&g, &TOL).unwrap();
        prop_assert!(t.len() <= 2 + 2 * k * (2 * k - 1), "{} topes for k = {}", t.len(), k);
        prop_assert!(t.len() >= 4); // rank ≥ 2: at least four cells
        prop_assert!(t.iter().all(|s| s.len() == 2 * k && s.chars().all(|c| c == '+' || c == '-')));
        // Topes come in antipodal pairs (q ↦ −q).
        for s in &t {
            let flipped: String = s.chars().map(|c| if c == '+' { '-' } else { '+' }).collect();
            prop_assert!(t.contains(&flipped));
        }
    }

    /// The enumeration equals a brute force over all 2^(2k) sign vectors by LP.
    #[test]
    fn topes_equal_the_brute_force(g in grasp(2..=4)) {
        prop_assert_eq!(topes(&g, &TOL).unwrap(), brute_force_topes(&g));
    }

    /// The 3-row LP and the vertices agree on which closed orthants U meets.
    #[test]
    fn quadrant_lp_agrees_with_vertices(g in grasp(2..=6), w in wrench()) {
        if bound_or_unbalanced(&g, w).is_none() { return Ok(()) };
        prop_assert_eq!(feasibility_disagreements(&g, w, &TOL).unwrap(), Vec::<String>::new());
    }

    /// Piece structure: sorted, maximal, vertices conform, dimension is the numerical
    /// affine rank of the vertices, every vertex of P̄ is in a piece, interior quadrants
    /// are the pieces without a zero, facets have one dimension less.
    #[test]
    fn pieces_are_consistent(g in grasp(2..=6), w in wrench()) {
        let Some(b) = bound_or_unbalanced(&g, w) else { return Ok(()) };
        let signs: Vec<&String> = b.pieces.iter().map(|p| &p.signs).collect();
        let mut sorted = signs.clone();
        sorted.sort();
        prop_assert_eq!(&signs, &sorted);
        for p in &b.pieces {
            prop_assert!(b.topes.iter().any(|t| p.signs.chars().zip(t.chars()).all(|(s, c)| s == '0' || s == c)));
            for q in &b.pieces {
                let face = p.signs.chars().zip(q.signs.chars()).all(|(s, c)| s == '0' || s == c);
                prop_assert!(p.signs == q.signs || !face, "{} is a face of {}", p.signs, q.signs);
            }
            prop_assert!(!p.vertices.is_empty());
            for v in &p.vertices {
                prop_assert!(conforms_within(v, &p.signs, 0.0));
                prop_assert!(b.vertices.contains(v));
            }
            prop_assert_eq!(p.dimension, affine_dimension(&p.vertices, 1e-6));
            prop_assert!(p.dimension <= b.kernel_dimension);
            for &j in &p.facets {
                prop_assert!(p.signs.as_bytes()[j] != b'0');
                let face: Vec<Vec<f64>> = p.vertices.iter().filter(|v| v[j] == 0.0).cloned().collect();
                prop_assert_eq!(affine_dimension(&face, 1e-6) + 1, p.dimension);
            }
        }
        for v in &b.vertices {
            prop_assert!(b.pieces.iter().any(|p| p.vertices.contains(v)));
        }
        let full = b.pieces.iter().filter(|p| !p.signs.contains('0')).count();
        prop_assert_eq!(b.interior_quadrants, full);
    }

    /// Vertices by basic solutions equal vertices by ν-space enumeration through the
    /// SVD outputs (kernel_basis, min_norm_solution): docs/math.md fact 3 derived twice.
    #[test]
    fn vertices_equal_the_nu_space_enumeration(g in real_grasp(2..=4), w in wrench()) {
        let b = bound(&g, w, &TOL).unwrap();
        let second = vertices_in_nu_space(&g, w, 1e-9);
        let tol = 1e-7 * b.vertices.iter().flatten().fold(1.0_f64, |s, v| s.max(v.abs()));
        prop_assert_eq!(second.len(), b.vertices.len());
        for v in &second {
            prop_assert!(b.vertices.iter().any(|u| close(u, v, tol)), "{:?}", v);
        }
    }

    /// Nothing panics or yields NaN on arbitrary finite or non-finite input.
    #[test]
    fn never_panics(
        ps in prop::collection::vec((any::<f64>(), any::<f64>()), 0..5),
        ns in prop::collection::vec((any::<f64>(), any::<f64>()), 0..5),
        w in (any::<f64>(), any::<f64>(), any::<f64>()),
    ) {
        let g = FloatGrasp {
            positions: ps.iter().map(|&(x, y)| [x, y]).collect(),
            normals: ns.iter().map(|&(x, y)| [x, y]).collect(),
        };
        let w = [w.0, w.1, w.2];
        if let Ok(b) = bound(&g, w, &TOL) {
            prop_assert!(b.vertices.iter().flatten().all(|v| v.is_finite()));
        }
        if let Ok(y) = min_norm_solution(&g, w) {
            prop_assert!(y.iter().all(|v| v.is_finite()));
        }
        prop_assert!(kernel_basis(&g).iter().flatten().all(|v| v.is_finite()));
        prop_assert!(grasp_matrix(&g).iter().flatten().all(|v| v.is_finite()));
        let _ = quadrant_feasible(&g, w, "+-+-", &TOL);
    }
}
