//! P̄ over a convex wrench set (`bound_over_set`, the paper's Proposition 3.2), checked
//! against single-wrench bounds, sampling, an independent LP route and the paper's Example 6.

use crate::common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::basic::basic_solutions;
use polybound_geometry::linalg::rank;
use polybound_geometry::{
    bound, bound_over_set, Algorithm, Bound, BoundError, GraspMatrix, SignVector,
};
use polybound_simplex::{feasible_point, minimize_standard, Outcome};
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

fn frac(n: i64, d: i64) -> Rational {
    r(n) / r(d)
}

fn rv(v: &[(i64, i64)]) -> Vec<Rational> {
    v.iter().map(|&(n, d)| frac(n, d)).collect()
}

/// Is −Ḡy in conv(ws)? (exact LP: −Ḡy = Σ μ_r w_r, Σ μ = 1, μ ≥ 0)
fn wrench_in_set<F: OrderedField>(g: &GraspMatrix<F>, y: &[F], ws: &[[F; 3]]) -> bool {
    let gy = g.apply(y);
    let mut a: Vec<Vec<F>> = (0..3)
        .map(|i| ws.iter().map(|w| w[i].clone()).collect())
        .collect();
    a.push(vec![F::one(); ws.len()]);
    let b: Vec<F> = gy.iter().map(|x| -x.clone()).chain([F::one()]).collect();
    feasible_point(&a, &b).is_some()
}

/// (1 − t)·a + t·b.
fn lerp<F: OrderedField>(a: &[F; 3], b: &[F; 3], t: &F) -> [F; 3] {
    std::array::from_fn(|i| (F::one() - t) * &a[i] + t.clone() * &b[i])
}

/// The checks for W = conv(ws) (all balanced), with `samples` points of W:
/// - every basic solution (vertex of P̄_w) at every sample w lies in the hull of some piece;
/// - every piece vertex conforms to a tope and has −Ḡy ∈ W (so it is in P̄_w for some w ∈ W),
///   its support columns are independent (it is a basic solution at that w, hence a convex
///   combination of the basic solutions at the w_r: docs/math.md fact 4), and it is not in the
///   hull of the piece's other vertices.
fn check_set<F: OrderedField>(g: &GraspMatrix<F>, ws: &[[F; 3]], samples: &[[F; 3]]) -> Bound<F> {
    let b = bound_over_set(g, ws).expect("balanced wrenches");
    for w in samples {
        let y = g.min_norm_solution(w).expect("samples are balanced");
        assert!(wrench_in_set(g, &y, ws), "sample {w:?} outside W");
        for s in basic_solutions(g, w) {
            // A piece's points all conform to its relative-interior signs: test only those.
            let signs = SignVector::of(&s.y);
            assert!(
                b.pieces
                    .iter()
                    .any(|p| signs.conforms_to(&p.signs) && in_hull(&s.y, &p.vertices)),
                "basic solution {:?} at w = {w:?} outside every piece",
                s.y
            );
        }
    }
    for p in &b.pieces {
        for (i, v) in p.vertices.iter().enumerate() {
            let s = SignVector::of(v);
            assert!(
                b.topes.iter().any(|x| s.conforms_to(x)),
                "vertex {v:?} in no tope"
            );
            assert!(wrench_in_set(g, v, ws), "vertex {v:?}: −Ḡy outside W");
            // A basic solution at its own w = −Ḡv ∈ W: independent support columns B, so
            // v = y_B(w) = Σ μ_r y_B(w_r) lies in the hull of the basic solutions at the w_r.
            let support: Vec<usize> = (0..g.dim()).filter(|&j| !v[j].is_zero()).collect();
            let cols: Vec<Vec<F>> = support.iter().map(|&j| g.columns[j].to_vec()).collect();
            assert_eq!(
                rank(&cols),
                support.len(),
                "vertex {v:?}: dependent support"
            );
            // Extreme in its own piece.
            let others: Vec<Vec<F>> = p
                .vertices
                .iter()
                .enumerate()
                .filter(|&(o, _)| o != i)
                .map(|(_, u)| u.clone())
                .collect();
            assert!(
                others.is_empty() || !in_hull(v, &others),
                "vertex {v:?} is a convex combination of the piece's other vertices"
            );
        }
    }
    b
}

/// `check_set` for the segment W = conv{w1, w2}, sampled at t ∈ {0, 1/4, 1/2, 3/4, 1}.
fn check_segment<F: OrderedField>(g: &GraspMatrix<F>, w1: &[F; 3], w2: &[F; 3]) -> Bound<F> {
    let samples: Vec<[F; 3]> = (0..=4)
        .map(|t| lerp(w1, w2, &(F::from_i64(t) / &F::from_i64(4))))
        .collect();
    check_set(g, &[w1.clone(), w2.clone()], &samples)
}

/// The average of some wrenches.
fn mean<F: OrderedField>(ws: &[[F; 3]]) -> [F; 3] {
    let n = F::from_i64(ws.len() as i64);
    std::array::from_fn(|i| ws.iter().fold(F::zero(), |s, w| s + &w[i]) / &n)
}

/// The relative-interior sign vector of C_X = {y ∈ K̄_X : −Ḡy ∈ conv ws} by LPs alone (no
/// bases): with z = X∘y ≥ 0, λ ≥ 0, rows Σ_j X_j ḡ_j z_j + Σ_r λ_r w_r = 0, Σ λ = 1;
/// `None` if infeasible, else sign X_j where max z_j > 0 and 0 elsewhere.
fn relint_by_lp(
    g: &GraspMatrix<Rational>,
    ws: &[[Rational; 3]],
    x: &SignVector,
) -> Option<SignVector> {
    let n = g.dim();
    let mut a: Vec<Vec<Rational>> = (0..3)
        .map(|i| {
            (0..n)
                .map(|j| r(x.0[j] as i64) * &g.columns[j][i])
                .chain(ws.iter().map(|w| w[i].clone()))
                .collect()
        })
        .collect();
    a.push(
        (0..n)
            .map(|_| r(0))
            .chain(ws.iter().map(|_| r(1)))
            .collect(),
    );
    let b = vec![r(0), r(0), r(0), r(1)];
    feasible_point(&a, &b)?;
    Some(SignVector(
        (0..n)
            .map(|j| {
                let c: Vec<Rational> = (0..n + ws.len())
                    .map(|c| if c == j { r(-1) } else { r(0) })
                    .collect();
                match minimize_standard(&a, &b, &c) {
                    Outcome::Optimal(s) if s.value.is_negative() => x.0[j],
                    Outcome::Optimal(_) => 0,
                    other => panic!("C_X is a bounded polytope, got {other:?}"),
                }
            })
            .collect(),
    ))
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, .. ProptestConfig::default() })]

    /// R = 1 (and R = 2 with a repeated wrench): exactly the single-wrench bound, errors
    /// included.
    #[test]
    fn single_wrench_equals_bound(g in grasp(2, 4), w in wrench()) {
        let expected = bound(&g, &w, Algorithm::Basis);
        prop_assert_eq!(&bound_over_set(&g, std::slice::from_ref(&w)), &expected);
        prop_assert_eq!(&bound_over_set(&g, &[w.clone(), w.clone()]), &expected);
    }

    /// A segment of wrenches: samples covered, vertices realised (see `check_segment`).
    #[test]
    fn segment_covers_samples_and_vertices_are_realised(g in grasp(2, 4), w1 in wrench(), w2 in wrench()) {
        if !(g.balances(&w1) && g.balances(&w2)) {
            prop_assert_eq!(bound_over_set(&g, &[w1, w2]), Err(BoundError::Unbalanced { rank: g.rank() }));
            return Ok(());
        }
        check_segment(&g, &w1, &w2);
    }

    /// W = {c·w : 1 ≤ c ≤ 2}, w ≠ 0: since K̄_X is a cone, C_X = ∪_c c·(U_w ∩ K̄_X) is the
    /// frustum between P and 2P (0 ∉ U_w, so the dimension grows by one); relative-interior
    /// signs and facets are those of the single-wrench pieces and the vertices are V ∪ 2V.
    #[test]
    fn scaled_segment_is_a_frustum(g in grasp(2, 4), w in wrench()) {
        prop_assume!(w.iter().any(|x| !x.is_zero()) && g.balances(&w));
        check_frustum(&g, &w);
    }

    /// An independent route for the pieces' sign vectors: per tope, LPs on the lifted
    /// system decide which coordinates do not vanish on C_X; the maximal sign vectors must be
    /// the pieces', and those with no zero must number `interior_quadrants`.
    #[test]
    fn sign_vectors_match_lp_route(g in grasp(2, 4), ws in prop::collection::vec(wrench(), 2..=5)) {
        prop_assume!(ws.iter().all(|w| g.balances(w)));
        let b = bound_over_set(&g, &ws).unwrap();
        let per_tope: Vec<SignVector> = b.topes.iter().filter_map(|x| relint_by_lp(&g, &ws, x)).collect();
        prop_assert_eq!(per_tope.iter().filter(|s| !s.has_zero()).count(), b.interior_quadrants);
        let mut distinct = per_tope.clone();
        distinct.sort();
        distinct.dedup();
        let mut maximal: Vec<String> = distinct
            .iter()
            .filter(|s| !distinct.iter().any(|o| o != *s && s.conforms_to(o)))
            .map(|s| s.to_string())
            .collect();
        maximal.sort();
        let pieces: Vec<String> = b.pieces.iter().map(|p| p.signs.to_string()).collect();
        prop_assert_eq!(pieces, maximal);
    }

    /// Redundant points (the midpoint of a segment, the centroid of a triangle) leave W, the
    /// centroid of the given points and hence the whole result unchanged. Their basic
    /// solutions are candidates that are not vertices: this fails without the vertex LP.
    #[test]
    fn redundant_points_change_nothing(g in grasp(2, 4), w1 in wrench(), w2 in wrench(), w3 in wrench()) {
        prop_assume!([&w1, &w2, &w3].iter().all(|w| g.balances(w)));
        let seg = [w1.clone(), w2.clone()];
        let with_mid = [w1.clone(), w2.clone(), mean(&seg)];
        prop_assert_eq!(bound_over_set(&g, &with_mid), bound_over_set(&g, &seg));
        let tri = [w1.clone(), w2.clone(), w3.clone()];
        let with_centroid = [w1, w2, w3, mean(&tri)];
        prop_assert_eq!(bound_over_set(&g, &with_centroid), bound_over_set(&g, &tri));
    }

    /// A parallelogram of wrenches {a, b, c, a + c − b}: four coplanar points, so the lifted
    /// λ is not unique and not every candidate is a vertex. `check_set` with the corners,
    /// the edge midpoints and the centre as samples.
    #[test]
    fn parallelogram_of_wrenches(g in grasp(2, 3), a in wrench(), b in wrench(), c in wrench()) {
        prop_assume!([&a, &b, &c].iter().all(|w| g.balances(w)));
        let d: [Rational; 3] = std::array::from_fn(|i| a[i].clone() + &c[i] - &b[i]);
        let ws = [a, b, c, d];
        let mut samples = ws.to_vec();
        for i in 0..4 {
            samples.push(mean(&[ws[i].clone(), ws[(i + 1) % 4].clone()]));
        }
        samples.push(mean(&ws));
        check_set(&g, &ws, &samples);
    }
}

fn check_frustum<F: OrderedField>(g: &GraspMatrix<F>, w: &[F; 3]) {
    let two = F::from_i64(2);
    let w2: [F; 3] = std::array::from_fn(|i| two.clone() * &w[i]);
    let single = bound(g, w, Algorithm::Basis).unwrap();
    let set = check_segment(g, w, &w2);
    assert_eq!(set.pieces.len(), single.pieces.len());
    assert_eq!(set.interior_quadrants, single.interior_quadrants);
    for (p, q) in set.pieces.iter().zip(&single.pieces) {
        assert_eq!(p.signs, q.signs);
        assert_eq!(p.dimension, q.dimension + 1);
        assert_eq!(p.facets, q.facets);
        let mut expected: Vec<Vec<F>> = q
            .vertices
            .iter()
            .flat_map(|v| [v.clone(), v.iter().map(|x| two.clone() * x).collect()])
            .collect();
        expected.sort();
        assert_eq!(p.vertices, expected);
    }
    let three_halves = F::from_i64(3) / &two;
    assert_eq!(
        set.min_norm_solution,
        single
            .min_norm_solution
            .iter()
            .map(|x| three_halves.clone() * x)
            .collect::<Vec<_>>()
    );
}

/// The grasp of Examples 1 and 6 with rational (non-unit) normals: p1 = (1,−1), n1 = (−1,1);
/// p2 = (1,1), n2 = (−1,−1). Columns (t1, n1, t2, n2) = (1,1,2), (−1,1,0), (−1,1,2),
/// (−1,−1,0); ker Ḡ = span (1,1,−1,1).
fn example1_grasp() -> GraspMatrix<Rational> {
    grasp_int(&[(1, -1, -1, 1), (1, 1, -1, -1)])
}

/// Example 6: torque τ ∈ [1, 3] about the ellipse's centre (the origin), W = conv{(0,0,1),
/// (0,0,3)}. With |n_i| = √2, α = f·v/|v|² = f_unit/√2, and the lever arm of the horizontal
/// contact forces about the centre is ρ = 1, so the paper's −Ḡ†w = (τ/2√2ρ)(−1,1,−1,−1)
/// becomes (τ/4)(−1,1,−1,−1) (check: Ḡ·(−1,1,−1,−1) = (0,0,−4)), and ν = ±τ/4 in (20).
/// By (21) the union is the image of the trapezoid {1 ≤ τ ≤ 3, |ν| ≤ τ/4} under the injective
/// linear map (τ, ν) ↦ (τ/4)(−1,1,−1,−1) + ν(1,1,−1,1): a 2-D convex polygon (one piece) with
/// the four vertices
///   τ = 1, ν = +1/4: (0, 1/2, −1/2, 0);   τ = 1, ν = −1/4: (−1/2, 0, 0, −1/2);
///   τ = 3, ν = +3/4: (0, 3/2, −3/2, 0);   τ = 3, ν = −3/4: (−3/2, 0, 0, −3/2).
/// Its relative interior (e.g. ν = 0) has signs −+−−; the edges ν = τ/4 (y1 = y4 = 0) and
/// ν = −τ/4 (y2 = y3 = 0) lie on coordinate hyperplanes, so every coordinate is a facet; the
/// edges τ = 1 and τ = 3 come from W's ends. −Ḡ†w̄ at w̄ = (0,0,2) is (1/2)(−1,1,−1,−1).
#[test]
fn example6_torque_interval_is_a_convex_polygon() {
    let g = example1_grasp();
    let b = check_segment(&g, &[r(0), r(0), r(1)], &[r(0), r(0), r(3)]);
    assert_eq!((b.rank, b.kernel_dimension), (3, 1));
    assert_eq!(b.pieces.len(), 1);
    let p = &b.pieces[0];
    assert_eq!(p.signs.to_string(), "-+--");
    assert_eq!(p.dimension, 2);
    assert_eq!(p.facets, vec![0, 1, 2, 3]);
    let expected = vec![
        rv(&[(-3, 2), (0, 1), (0, 1), (-3, 2)]),
        rv(&[(-1, 2), (0, 1), (0, 1), (-1, 2)]),
        rv(&[(0, 1), (1, 2), (-1, 2), (0, 1)]),
        rv(&[(0, 1), (3, 2), (-3, 2), (0, 1)]),
    ];
    assert_eq!(p.vertices.len(), 4);
    assert_eq!(p.vertices, expected);
    assert_eq!(b.vertices, expected);
    assert_eq!(b.interior_quadrants, 1);
    assert_eq!(
        b.min_norm_solution,
        rv(&[(-1, 2), (1, 2), (-1, 2), (-1, 2)])
    );
}

/// Example 1's grasp with the horizontal force reversing, f ∈ [−1, 1]: W = conv{(1,0,0),
/// (−1,0,0)}. −Ḡ†w = (f/4)(−1,1,1,1) (Ḡ·(−1,1,1,1) = (−4,0,0)) and P̄_w is the segment
/// ν ∈ [−|f|/4, |f|/4] along (1,1,−1,1), with ends (0, f/2, 0, f/2) and (−f/2, 0, f/2, 0): in
/// K̄_{−+++} for f > 0 and K̄_{+−−−} for f < 0. So P̄(W) is two triangles meeting at 0, each
/// with vertices 0 and the two ends at f = ±1. The vertex 0 comes from a basis with both λ
/// columns (λ = (1/2, 1/2), w = 0): it is a basic solution at neither w_r, yet it is a
/// convex combination of theirs (docs/math.md fact 4; checked directly below).
#[test]
fn reversing_force_has_a_vertex_between_the_ends() {
    let g = example1_grasp();
    let (w1, w2) = ([r(1), r(0), r(0)], [r(-1), r(0), r(0)]);
    let b = check_segment(&g, &w1, &w2);
    let signs: Vec<String> = b.pieces.iter().map(|p| p.signs.to_string()).collect();
    assert_eq!(signs, vec!["+---", "-+++"]);
    assert!(b
        .pieces
        .iter()
        .all(|p| p.dimension == 2 && p.vertices.len() == 3));
    assert_eq!(
        b.vertices,
        vec![
            rv(&[(-1, 2), (0, 1), (1, 2), (0, 1)]),
            rv(&[(0, 1), (-1, 2), (0, 1), (-1, 2)]),
            rv(&[(0, 1); 4]),
            rv(&[(0, 1), (1, 2), (0, 1), (1, 2)]),
            rv(&[(1, 2), (0, 1), (-1, 2), (0, 1)]),
        ]
    );
    let zero = rv(&[(0, 1); 4]);
    for w in [&w1, &w2] {
        assert!(basic_solutions(&g, w).iter().all(|s| s.y != zero));
    }
    let ends: Vec<Vec<Rational>> = basic_solutions(&g, &w1)
        .into_iter()
        .chain(basic_solutions(&g, &w2))
        .map(|s| s.y)
        .collect();
    assert!(b.vertices.iter().all(|v| in_hull(v, &ends)));
    assert_eq!(b.interior_quadrants, 2);
    assert_eq!(b.min_norm_solution, zero);
}

/// Rank 2 (both contacts at the origin: no torque can be resisted). Columns (1,0,0),
/// (0,1,0), (0,−1,0), (1,0,0). Forces in the plane are balanced, a torque is not.
#[test]
fn rank_two_grasp() {
    let g = grasp_int(&[(0, 0, 0, 1), (0, 0, 1, 0)]);
    assert_eq!(g.rank(), 2);
    assert_eq!(
        bound_over_set(&g, &[[r(1), r(0), r(0)], [r(0), r(0), r(1)]]),
        Err(BoundError::Unbalanced { rank: 2 })
    );
    let (w1, w2) = ([r(1), r(0), r(0)], [r(0), r(-1), r(0)]);
    let b = check_segment(&g, &w1, &w2);
    assert_eq!(b.kernel_dimension, 2);
    assert_eq!(
        bound_over_set(&g, std::slice::from_ref(&w1)),
        bound(&g, &w1, Algorithm::Basis)
    );
    check_frustum(&g, &w2);
}

/// Q(√3): the paper's triangle grasp (Example 3) under a torque interval and under a
/// segment from a torque to a force.
#[test]
fn triangle_grasp_over_quadratic_field() {
    let g = triangle();
    let tau = [q("0"), q("0"), q("1")];
    check_frustum(&g, &tau);
    let b = check_segment(&g, &tau, &[q("1"), q("0"), q("0")]);
    assert!(!b.pieces.is_empty());
    let single = bound(&g, &tau, Algorithm::Basis).unwrap();
    assert_eq!(bound_over_set(&g, &[tau]).unwrap(), single);
}
