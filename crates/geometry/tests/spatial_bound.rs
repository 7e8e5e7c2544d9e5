//! The 3-D bound: the basis route against the LP route, LP-vertices, interior quadrants by
//! vertex supports, equilibrium of every vertex, the unbalanced-wrench error.

use crate::spatial_common as common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::SignVector;
use polybound_geometry::{bound, Algorithm, Bound, BoundError, GraspMatrix};
use polybound_simplex::{Outcome, Problem, Relation, Sense};
use proptest::prelude::*;

/// max c·y over U ∩ K̄_X by the simplex (free y on X's nonzero coordinates, 0 elsewhere):
/// (value, optimal point) or `None` if empty.
fn lp_max(
    g: &GraspMatrix<Rational, 6>,
    w: &[Rational; 6],
    x: &SignVector,
    c: &[Rational],
    fixed_zero: &[usize],
) -> Option<(Rational, Vec<Rational>)> {
    let n = g.dim();
    let mut lp = Problem::new(n);
    for j in 0..n {
        lp.set_free(j);
        if x.0[j] == 0 || fixed_zero.contains(&j) {
            lp.add_constraint(vec![(j, r(1))], Relation::Eq, r(0));
        } else {
            lp.add_constraint(vec![(j, r(x.0[j] as i64))], Relation::Ge, r(0));
        }
    }
    for row in 0..6 {
        let coeffs = (0..n).map(|j| (j, g.columns[j][row].clone())).collect();
        lp.add_constraint(coeffs, Relation::Eq, -w[row].clone());
    }
    lp.set_objective(Sense::Maximize, c.iter().cloned().enumerate().collect());
    match lp.solve() {
        Outcome::Optimal(s) => Some((s.value, s.x)),
        Outcome::Infeasible => None,
        Outcome::Unbounded => panic!("U ∩ K̄_X is bounded (crate::bound's proof)"),
    }
}

fn dot(a: &[Rational], b: &[Rational]) -> Rational {
    a.iter().zip(b).fold(r(0), |s, (x, y)| s + x.clone() * y)
}

/// Checks the structural facts of a bound that do not depend on the route.
fn check_structure(g: &GraspMatrix<Rational, 6>, w: &[Rational; 6], b: &Bound<Rational>) {
    let hyps = g.hyperplanes();
    for v in &b.vertices {
        let back = g.apply(v);
        assert!(
            back.iter().zip(w).all(|(a, c)| (a.clone() + c).is_zero()),
            "Ḡy = −w at {v:?}"
        );
        for j in 0..g.dim() {
            if !g.active[j] {
                assert!(v[j].is_zero());
            }
        }
    }
    let mut seen: Vec<&Vec<Rational>> = b.pieces.iter().flat_map(|p| &p.vertices).collect();
    seen.sort();
    seen.dedup();
    assert_eq!(
        seen.len(),
        b.vertices.len(),
        "every vertex lies in a maximal piece"
    );
    for p in &b.pieces {
        for v in &p.vertices {
            assert!(SignVector::of(v).conforms_to(&p.signs));
        }
        for j in 0..g.dim() {
            assert_eq!(
                p.signs.0[j] != 0,
                p.vertices.iter().any(|v| !v[j].is_zero())
            );
        }
        assert!(b.topes.iter().any(|x| p.signs.conforms_to(x)));
    }
    // interior quadrants (an LP each in the engine) from vertex supports: U meets the open
    // orthant of X iff the relative interior of U ∩ K̄_X is nonzero on every hyperplane,
    // i.e. iff the conforming vertices together cover every hyperplane coordinate.
    let by_support = b
        .topes
        .iter()
        .filter(|x| {
            let members: Vec<&Vec<Rational>> = b
                .vertices
                .iter()
                .filter(|v| SignVector::of(v).conforms_to(x))
                .collect();
            hyps.iter()
                .all(|&j| members.iter().any(|v| !v[j].is_zero()))
        })
        .count();
    assert_eq!(b.interior_quadrants, by_support);
    assert_eq!(b.kernel_dimension, g.active_dim() - g.rank());
    let back = g.apply(&b.min_norm_solution);
    assert!(back.iter().zip(w).all(|(a, c)| (a.clone() + c).is_zero()));
}

/// Every vertex the basis route finds is an LP vertex of its tope's U ∩ K̄_X, and the LP
/// optimum of random objectives is one of them, with the same value as the best vertex.
fn check_lp_vertices(
    g: &GraspMatrix<Rational, 6>,
    w: &[Rational; 6],
    b: &Bound<Rational>,
    objectives: &[Vec<i64>],
) {
    for x in &b.topes {
        let members: Vec<&Vec<Rational>> = b
            .vertices
            .iter()
            .filter(|v| SignVector::of(v).conforms_to(x))
            .collect();
        let zero = vec![r(0); g.dim()];
        let feasible = lp_max(g, w, x, &zero, &[]).is_some();
        assert_eq!(
            feasible,
            !members.is_empty(),
            "nonempty iff the LP is feasible, tope {x}"
        );
        if members.is_empty() {
            continue;
        }
        for c in objectives {
            let c: Vec<Rational> = c.iter().map(|&v| r(v)).collect();
            let (value, point) = lp_max(g, w, x, &c, &[]).unwrap();
            let best = members.iter().map(|v| dot(&c, v)).max().unwrap();
            assert_eq!(value, best);
            assert!(
                members.contains(&&point),
                "the simplex optimum is a listed vertex"
            );
        }
        // v is the unique optimum of maximising −Σ_{j ∉ supp v} X_j y_j (value 0 on the
        // face {y_j = 0, j ∉ supp v}); unique: every coordinate is pinned on that face.
        for v in &members {
            let off: Vec<usize> = (0..g.dim()).filter(|&j| v[j].is_zero()).collect();
            let c: Vec<Rational> = (0..g.dim())
                .map(|j| {
                    if off.contains(&j) {
                        r(-(x.0[j] as i64))
                    } else {
                        r(0)
                    }
                })
                .collect();
            let (value, _) = lp_max(g, w, x, &c, &[]).unwrap();
            assert!(value.is_zero());
            for j in (0..g.dim()).filter(|j| !off.contains(j)) {
                let mut e = vec![r(0); g.dim()];
                e[j] = r(1);
                let (hi, _) = lp_max(g, w, x, &e, &off).unwrap();
                e[j] = r(-1);
                let (lo, _) = lp_max(g, w, x, &e, &off).unwrap();
                assert_eq!(hi, v[j]);
                assert_eq!(-lo, v[j]);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 10, .. ProptestConfig::default() })]

    #[test]
    fn basis_route_equals_lp_route((g, w) in random_grasp(2..=3)) {
        let a = bound(&g, &w, Algorithm::Basis).unwrap();
        let s = bound(&g, &w, Algorithm::Simplex).unwrap();
        check_structure(&g, &w, &a);
        prop_assert_eq!(a, s);
    }

    #[test]
    fn basis_vertices_are_lp_vertices(
        (g, w) in random_grasp(2..=3),
        objectives in prop::collection::vec(prop::collection::vec(-5i64..=5, 9), 3),
    ) {
        let b = bound(&g, &w, Algorithm::Basis).unwrap();
        let objectives: Vec<Vec<i64>> =
            objectives.into_iter().map(|mut c| { c.resize(g.dim(), 1); c }).collect();
        check_lp_vertices(&g, &w, &b, &objectives);
    }
}

#[test]
fn unbalanced_wrench_is_an_error() {
    // Two contacts on the x-axis: every column is a line through p1 or p2, so its moment
    // about the x-axis vanishes: τ_x = (p × v)_x = 0 for p = (p_x, 0, 0). The τ_x row of Ḡ is
    // zero (rank 5) and the pure torque (0,0,0,1,0,0) is outside the range.
    let g = GraspMatrix::spatial(&[
        contact([1, 0, 0], [-1, 1, 0], false),
        contact([-1, 0, 0], [1, 0, -1], false),
    ]);
    assert_eq!(g.rank(), 5);
    // axis p1p2 is the x-axis through the origin: the moment about it is τ_x
    let w = wrench([0, 0, 0, 1, 0, 0]);
    assert_eq!(
        bound(&g, &w, Algorithm::Basis),
        Err(BoundError::Unbalanced { rank: 5 })
    );
    assert_eq!(
        bound(&g, &w, Algorithm::Simplex),
        Err(BoundError::Unbalanced { rank: 5 })
    );
    // a force along the axis is balanced
    let w = wrench([1, 0, 0, 0, 0, 0]);
    let b = bound(&g, &w, Algorithm::Basis).unwrap();
    check_structure(&g, &w, &b);
    assert_eq!(b, bound(&g, &w, Algorithm::Simplex).unwrap());
}

#[test]
fn box4_routes_agree_and_vertices_balance() {
    let (g, w) = box4();
    assert_eq!(g.rank(), 6);
    let b = bound(&g, &w, Algorithm::Basis).unwrap();
    check_structure(&g, &w, &b);
    assert_eq!(b, bound(&g, &w, Algorithm::Simplex).unwrap());
    check_lp_vertices(&g, &w, &b, &[vec![1, -2, 3, 0, 1, -1, 2, 0, -3, 1, 1, -1]]);
}
