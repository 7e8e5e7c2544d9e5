//! The paper's examples and the error paths.

use crate::common;

use common::*;
use polybound_float::*;

const TOL: Tolerances = Tolerances { rel: 1e-9 };

fn approx(a: &[f64], b: &[f64]) -> bool {
    close(a, b, 1e-12)
}

/// Example 3. The paper prints 24 topes, 6 interior quadrants (K1..K6) and 18 vertices.
/// We get 24, 6 and **16**: of the C(6,3) = 20 triples of columns, four are dependent
/// because their lines of action meet in one point — n1, n2, n3 at the centre, and
/// {t_i, t_j, n_l} at the triangle corner where sides i and j meet, which the median n_l
/// passes through — and the 16 remaining bases give 16 distinct solutions. The ν-space
/// enumeration below derives the same 16 a second way.
#[test]
fn example_3_triangle_counts() {
    let b = bound(&triangle(), [0.0, 0.0, 1.0], &TOL).unwrap();
    assert_eq!((b.contacts, b.rank, b.kernel_dimension), (3, 3, 3));
    assert_eq!(b.topes.len(), 24);
    assert_eq!(b.interior_quadrants, 6);
    assert_eq!(b.vertices.len(), 16);
    let second = vertices_in_nu_space(&triangle(), [0.0, 0.0, 1.0], 1e-9);
    assert_eq!(second.len(), 16);
    for v in &second {
        assert!(
            b.vertices.iter().any(|u| close(u, v, 1e-9)),
            "ν-space vertex {v:?} missing"
        );
    }
}

#[test]
fn example_3_dependent_triples_are_the_concurrent_ones() {
    let bases: Vec<Vec<usize>> = basic_solutions(&triangle(), [0.0, 0.0, 1.0], &TOL)
        .unwrap()
        .into_iter()
        .map(|(b, _)| b)
        .collect();
    let missing: Vec<Vec<usize>> = subsets(6, 3)
        .into_iter()
        .filter(|s| !bases.contains(s))
        .collect();
    assert_eq!(
        missing,
        vec![vec![0, 2, 5], vec![0, 3, 4], vec![1, 2, 4], vec![1, 3, 5]]
    );
}

#[test]
fn example_3_pieces_are_the_papers_six_quadrants() {
    let b = bound(&triangle(), [0.0, 0.0, 1.0], &TOL).unwrap();
    let signs: Vec<&str> = b.pieces.iter().map(|p| p.signs.as_str()).collect();
    // K6, K5, K1, K4, K2, K3 of the paper, in byte order.
    assert_eq!(
        signs,
        ["-+-+--", "-+---+", "-+----", "---+-+", "---+--", "-----+"]
    );
    for p in &b.pieces {
        assert_eq!(p.dimension, 3);
        assert_eq!(p.vertices.len(), 6);
        assert_eq!(p.facets.len(), 5, "{}: {:?}", p.signs, p.facets);
    }
    // The sample piece of docs/format.md ("bound report"): K1 = -+----, facets
    // t1 n1 n2 t3 n3, and one of its vertices.
    let k1 = &b.pieces[2];
    assert_eq!(k1.facets, vec![0, 1, 3, 4, 5]);
    let r3 = 3f64.sqrt();
    let sample = [0.0, 0.0, -2.0 / 3.0, 0.0, -1.0 / 3.0, -r3 / 3.0];
    assert!(k1.vertices.iter().any(|v| approx(v, &sample)));
}

#[test]
fn example_3_min_norm_solution_is_three_equal_tangent_forces() {
    // −Ḡ†w: equal tangential forces opposing the torque, zero normal components.
    let y = min_norm_solution(&triangle(), [0.0, 0.0, 1.0]).unwrap();
    let third = -1.0 / 3.0;
    assert!(approx(&y, &[third, 0.0, third, 0.0, third, 0.0]), "{y:?}");
}

#[test]
fn example_3_is_symmetric_under_relabelling_contacts_cyclically() {
    let b = bound(&triangle(), [0.0, 0.0, 1.0], &TOL).unwrap();
    let mut rotated = triangle();
    rotated.positions.rotate_left(1);
    rotated.normals.rotate_left(1);
    let c = bound(&rotated, [0.0, 0.0, 1.0], &TOL).unwrap();
    // Relabelling contacts i → i−1 rotates sign strings by two characters.
    let mut relabelled: Vec<String> = b
        .topes
        .iter()
        .map(|s| format!("{}{}", &s[2..], &s[..2]))
        .collect();
    relabelled.sort();
    assert_eq!(relabelled, c.topes);
}

/// Example 1: two fingers, horizontal force towards them. ker Ḡ is spanned by
/// (1, 1, −1, 1) and P̄ is one segment, inside the quadrant of −Ḡ†w = (−1, 1, 1, 1)/4.
#[test]
fn example_1_segment() {
    let g = two_fingers();
    let w = [1.0, 0.0, 0.0];
    let b = bound(&g, w, &TOL).unwrap();
    assert_eq!(b.kernel_dimension, 1);
    assert_eq!(b.topes.len(), 14); // 2 + 2k(2k − 1): the arrangement is generic
    assert_eq!(b.vertices.len(), 2);
    assert!(approx(&b.vertices[0], &[-0.5, 0.0, 0.5, 0.0]));
    assert!(approx(&b.vertices[1], &[0.0, 0.5, 0.0, 0.5]));
    assert_eq!(b.pieces.len(), 1);
    let piece = &b.pieces[0];
    assert_eq!((piece.signs.as_str(), piece.dimension), ("-+++", 1));
    assert_eq!(piece.vertices, b.vertices);
    assert_eq!(piece.facets, vec![0, 1, 2, 3]);
    assert_eq!(b.interior_quadrants, 1);

    let y0 = min_norm_solution(&g, w).unwrap();
    assert!(approx(&y0, &[-0.25, 0.25, 0.25, 0.25]), "{y0:?}");
    let e = kernel_basis(&g);
    assert_eq!(e.len(), 1);
    let r = e[0][0];
    assert!(approx(&e[0], &[r, r, -r, r]), "{e:?}");
}

#[test]
fn results_do_not_depend_on_the_origin_or_the_length_of_normals() {
    // Move the grasp by d (the wrench's torque changes by −d × f) and scale normal 1 by 4.
    let g = triangle();
    let w = [0.3, -0.2, 1.0];
    let d = [1e3, -2e3];
    let mut h = g.clone();
    for p in &mut h.positions {
        p[0] += d[0];
        p[1] += d[1];
    }
    h.normals[0] = [4.0 * h.normals[0][0], 4.0 * h.normals[0][1]];
    let moved_w = [w[0], w[1], w[2] + d[0] * w[1] - d[1] * w[0]];
    let a = bound(&g, w, &TOL).unwrap();
    let b = bound(&h, moved_w, &TOL).unwrap();
    assert_eq!(a.topes, b.topes);
    let signs = |x: &FloatBound| x.pieces.iter().map(|p| p.signs.clone()).collect::<Vec<_>>();
    assert_eq!(signs(&a), signs(&b));
    assert_eq!(a.vertices.len(), b.vertices.len());
    for v in &a.vertices {
        // Contact 1's α's shrink by 4.
        let scaled: Vec<f64> = v
            .iter()
            .enumerate()
            .map(|(j, &x)| if j < 2 { x / 4.0 } else { x })
            .collect();
        assert!(
            b.vertices.iter().any(|u| close(u, &scaled, 1e-9)),
            "{scaled:?}"
        );
    }
}

#[test]
fn zero_wrench_gives_the_origin() {
    let b = bound(&triangle(), [0.0; 3], &TOL).unwrap();
    assert_eq!(b.vertices, vec![vec![0.0; 6]]);
    assert_eq!(b.pieces.len(), 1);
    assert_eq!(
        (b.pieces[0].signs.as_str(), b.pieces[0].dimension),
        ("000000", 0)
    );
    assert!(b.pieces[0].facets.is_empty());
    assert_eq!(b.interior_quadrants, 0);
}

#[test]
fn non_finite_input_is_an_error() {
    let mut g = triangle();
    g.positions[1][0] = f64::NAN;
    assert!(matches!(
        bound(&g, [0.0, 0.0, 1.0], &TOL),
        Err(FloatError::NonFinite(_))
    ));
    assert!(grasp_matrix(&g).is_empty());
    assert!(kernel_basis(&g).is_empty());
    let mut g = triangle();
    g.normals[2][1] = f64::INFINITY;
    assert!(matches!(
        basic_solutions(&g, [0.0, 0.0, 1.0], &TOL),
        Err(FloatError::NonFinite(_))
    ));
    assert!(matches!(
        bound(&triangle(), [0.0, f64::NAN, 1.0], &TOL),
        Err(FloatError::NonFinite(_))
    ));
    assert!(matches!(
        min_norm_solution(&triangle(), [f64::INFINITY, 0.0, 0.0]),
        Err(FloatError::NonFinite(_))
    ));
    // Finite but overflowing: the torque of a column is p × v ≈ 1e616, so Ḡ itself is not
    // representable; the engine works about the centroid in units of the spread and
    // still answers, with finite values.
    let huge = FloatGrasp {
        positions: vec![[1e308, 0.0], [-1e308, 0.0]],
        normals: vec![[0.0, 1e308], [0.0, 1.0]],
    };
    assert!(matches!(
        try_grasp_matrix(&huge),
        Err(FloatError::NonFinite(_))
    ));
    let b = bound(&huge, [0.0, 1.0, 0.0], &TOL).unwrap();
    assert!(b.vertices.iter().flatten().all(|v| v.is_finite()));
}

#[test]
fn zero_normal_and_bad_shapes_are_errors() {
    let mut g = triangle();
    g.normals[1] = [0.0, 0.0];
    assert_eq!(
        bound(&g, [0.0, 0.0, 1.0], &TOL),
        Err(FloatError::ZeroNormal(1))
    );
    assert_eq!(
        FloatError::ZeroNormal(1).to_string(),
        "contact 2 has a zero normal"
    );
    let one = FloatGrasp {
        positions: vec![[0.0, 0.0]],
        normals: vec![[1.0, 0.0]],
    };
    assert_eq!(
        bound(&one, [0.0; 3], &TOL),
        Err(FloatError::TooFewContacts(1))
    );
    let mut g = triangle();
    g.normals.pop();
    assert!(matches!(
        bound(&g, [0.0; 3], &TOL),
        Err(FloatError::LengthMismatch { .. })
    ));
    for rel in [f64::NAN, -1.0, 1.0] {
        assert!(matches!(
            bound(&triangle(), [0.0; 3], &Tolerances { rel }),
            Err(FloatError::InvalidTolerance(_))
        ));
    }
}

/// All contacts at one point: Ḡ has rank 2 and its range is the wrenches with
/// τ = p × f.
#[test]
fn rank_two_grasps() {
    let g = FloatGrasp {
        positions: vec![[1.0, 2.0]; 3],
        normals: vec![[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]],
    };
    assert_eq!(
        bound(&g, [0.0, 0.0, 1.0], &TOL),
        Err(FloatError::Unbalanced)
    );
    assert_eq!(
        min_norm_solution(&g, [0.0, 0.0, 1.0]),
        Err(FloatError::Unbalanced)
    );
    let f = [1.0, -2.0];
    let w = [f[0], f[1], 1.0 * f[1] - 2.0 * f[0]];
    let b = bound(&g, w, &TOL).unwrap();
    assert_eq!((b.rank, b.kernel_dimension), (2, 4));
    assert_eq!(kernel_basis(&g).len(), 4);
    assert!(!b.vertices.is_empty());
    for v in &b.vertices {
        assert!(relative_residual(&g, w, v) < 1e-12);
    }
    for (basis, _) in basic_solutions(&g, w, &TOL).unwrap() {
        assert_eq!(basis.len(), 2);
    }
    let y0 = min_norm_solution(&g, w).unwrap();
    assert!(relative_residual(&g, w, &y0) < 1e-12);
}

#[test]
fn quadrant_feasible_matches_the_pieces_and_rejects_bad_strings() {
    let g = triangle();
    let w = [0.0, 0.0, 1.0];
    assert_eq!(
        feasibility_disagreements(&g, w, &TOL).unwrap(),
        Vec::<String>::new()
    );
    assert!(quadrant_feasible(&g, w, "-+----", &TOL));
    assert!(quadrant_feasible(&g, w, "-0-0-0", &TOL)); // the min-norm point
    assert!(!quadrant_feasible(&g, w, "++++++", &TOL));
    assert!(!quadrant_feasible(&g, w, "-+---", &TOL));
    assert!(!quadrant_feasible(&g, w, "-+--x-", &TOL));
    assert!(try_quadrant_feasible(&g, w, "-+--x-", &TOL).is_err());
}
