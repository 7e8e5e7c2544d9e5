//! Hand-derived LPs, each with its derivation.

use crate::common;

use common::*;
use polybound_exact::{parse_number, OrderedField, Quadratic, Rational};
use polybound_simplex::{
    feasible_point, minimize_standard, Outcome, Problem, Relation, Sense, Solution,
};

fn optimal<F: OrderedField>(o: Outcome<F>) -> Solution<F> {
    match o {
        Outcome::Optimal(s) => s,
        other => panic!("expected an optimum, got {other:?}"),
    }
}

fn num(text: &str) -> Quadratic {
    parse_number(text).unwrap().value
}

/// Wyndor (Hillier–Lieberman): max 3x + 5y s.t. x ≤ 4, 2y ≤ 12, 3x + 2y ≤ 18, x, y ≥ 0.
/// The feasible polygon has vertices (0,0), (4,0), (4,3), (2,6), (0,6) with values
/// 0, 12, 27, 36, 30, so the optimum is 36 at (2,6). In standard form with slacks s1..s3:
/// min −3x − 5y, x + s1 = 4, 2y + s2 = 12, 3x + 2y + s3 = 18; at (2,6): s = (2, 0, 0).
#[test]
fn two_variable_lp() {
    let a: Vec<Vec<Rational>> = mat(&[&[1, 0, 1, 0, 0], &[0, 2, 0, 1, 0], &[3, 2, 0, 0, 1]]);
    let b: Vec<Rational> = ints(&[4, 12, 18]);
    let c: Vec<Rational> = ints(&[-3, -5, 0, 0, 0]);
    let s = optimal(minimize_standard(&a, &b, &c));
    assert_eq!(s.value, r(-36));
    assert_eq!(s.x, ints::<Rational>(&[2, 6, 2, 0, 0]));
    check_solution(&a, &b, &c, &s);

    let mut p = Problem::new(2);
    p.add_constraint(vec![(0, r(1))], Relation::Le, r(4));
    p.add_constraint(vec![(1, r(2))], Relation::Le, r(12));
    p.add_constraint(vec![(0, r(3)), (1, r(2))], Relation::Le, r(18));
    p.set_objective(Sense::Maximize, vec![(0, r(3)), (1, r(5))]);
    let s = optimal(p.solve());
    assert_eq!(s.value, r(36), "value in the original (maximize) sense");
    assert_eq!(s.x, vec![r(2), r(6)], "x in the original variables");
}

/// x1 + x2 = −1 has no solution with x ≥ 0 (the left side is ≥ 0). x1 + x2 = 1 together with
/// x1 + x2 = 2 has no solution at all.
#[test]
fn infeasible() {
    let a: Vec<Vec<Rational>> = mat(&[&[1, 1]]);
    let b: Vec<Rational> = ints(&[-1]);
    assert_eq!(
        minimize_standard(&a, &b, &ints(&[1, 1])),
        Outcome::Infeasible
    );
    assert_eq!(feasible_point(&a, &b), None);

    let a: Vec<Vec<Rational>> = mat(&[&[1, 1], &[1, 1]]);
    let b: Vec<Rational> = ints(&[1, 2]);
    assert_eq!(
        minimize_standard(&a, &b, &ints(&[0, 0])),
        Outcome::Infeasible
    );
    assert_eq!(feasible_point(&a, &b), None);
}

/// min −x1 s.t. x1 − x2 = 1: (1, 0) is feasible and d = (1, 1) has A d = 0, d ≥ 0, c·d = −1,
/// so the objective goes to −∞ along (1,0) + t d. Maximizing instead (min +x1) is bounded:
/// x1 = 1 + x2 ≥ 1, optimum 1 at (1, 0).
#[test]
fn unbounded() {
    let a: Vec<Vec<Rational>> = mat(&[&[1, -1]]);
    let b: Vec<Rational> = ints(&[1]);
    assert_eq!(
        minimize_standard(&a, &b, &ints(&[-1, 0])),
        Outcome::Unbounded
    );
    let s = optimal(minimize_standard(&a, &b, &ints(&[1, 0])));
    assert_eq!(s.value, r(1));
    assert_eq!(s.x, vec![r(1), r(0)]);
}

/// min −x1 s.t. x1 + x2 + x3 = 2, 2x1 + 2x2 + 2x3 = 4 (twice row 1), x1 − x2 = 0, 0·x = 0.
/// So x2 = x1, x3 = 2 − 2x1 ≥ 0, x1 ≤ 1: optimum −1 at (1, 1, 0). A has rank 2, so two rows
/// must be dropped and the basis has two columns.
#[test]
fn redundant_rows() {
    let a: Vec<Vec<Rational>> = mat(&[&[1, 1, 1], &[2, 2, 2], &[1, -1, 0], &[0, 0, 0]]);
    let b: Vec<Rational> = ints(&[2, 4, 0, 0]);
    let c: Vec<Rational> = ints(&[-1, 0, 0]);
    let s = optimal(minimize_standard(&a, &b, &c));
    assert_eq!(s.value, r(-1));
    assert_eq!(s.x, ints::<Rational>(&[1, 1, 0]));
    assert_eq!(s.basis.len(), 2);
    assert_eq!(s.rows.len(), 2);
    check_solution(&a, &b, &c, &s);

    // A zero row with a nonzero right-hand side is a contradiction, not a redundancy.
    let a: Vec<Vec<Rational>> = mat(&[&[1, 1, 1], &[0, 0, 0]]);
    let b: Vec<Rational> = ints(&[2, 1]);
    assert_eq!(minimize_standard(&a, &b, &c), Outcome::Infeasible);
}

/// min x1 + 2x2 s.t. −x1 − x2 = −2, i.e. x1 + x2 = 2: the cheaper variable takes it all,
/// optimum 2 at (2, 0).
#[test]
fn negative_rhs() {
    let a: Vec<Vec<Rational>> = mat(&[&[-1, -1]]);
    let b: Vec<Rational> = ints(&[-2]);
    let c: Vec<Rational> = ints(&[1, 2]);
    let s = optimal(minimize_standard(&a, &b, &c));
    assert_eq!(s.value, r(2));
    assert_eq!(s.x, vec![r(2), r(0)]);
    check_solution(&a, &b, &c, &s);
    let x = feasible_point(&a, &b).expect("feasible");
    assert_eq!(dot(&a[0], &x), r(-2));
    assert!(x.iter().all(|v| !v.is_negative()));
}

/// Degenerate dimensions: no rows (x = 0 is optimal iff c ≥ 0, else unbounded); no columns
/// (feasible iff b = 0).
#[test]
fn empty_dimensions() {
    let none: Vec<Vec<Rational>> = vec![];
    let s = optimal(minimize_standard(&none, &[], &ints(&[1, 0])));
    assert_eq!((s.x, s.value, s.basis.len()), (vec![r(0), r(0)], r(0), 0));
    assert_eq!(
        minimize_standard(&none, &[], &ints::<Rational>(&[0, -1])),
        Outcome::Unbounded
    );
    assert_eq!(feasible_point::<Rational>(&none, &[]), Some(vec![]));

    let zero_cols: Vec<Vec<Rational>> = vec![vec![], vec![]];
    let s = optimal(minimize_standard(&zero_cols, &[r(0), r(0)], &[]));
    assert_eq!(
        (s.x.len(), s.value, s.basis.len(), s.rows.len()),
        (0, r(0), 0, 0)
    );
    assert_eq!(
        minimize_standard(&zero_cols, &[r(0), r(1)], &[]),
        Outcome::Infeasible
    );
}

#[test]
#[should_panic(expected = "row 1 of A has 3 entries")]
fn mismatched_dimensions_panic() {
    let a: Vec<Vec<Rational>> = mat(&[&[1, 1], &[1, 1, 1]]);
    minimize_standard(&a, &ints(&[1, 1]), &ints(&[0, 0]));
}

/// Over Q(√3): max x + y s.t. x + √3 y ≤ 2, √3 x + y ≤ 2, x, y ≥ 0. The axis vertices are
/// (2/√3, 0) and (0, 2/√3) (the second, resp. first, row binds first since 2/√3 < 2), with
/// value 2√3/3 ≈ 1.155. By symmetry the rows cross at x = y, x(1 + √3) = 2, x = √3 − 1,
/// value 2√3 − 2 ≈ 1.464 > 1.155: the optimum.
#[test]
fn quadratic_sqrt3_polygon() {
    let s3 = num("sqrt(3)");
    let one = Quadratic::one();
    let two = Quadratic::from_i64(2);
    let mut p = Problem::new(2);
    p.add_constraint(
        vec![(0, one.clone()), (1, s3.clone())],
        Relation::Le,
        two.clone(),
    );
    p.add_constraint(
        vec![(0, s3.clone()), (1, one.clone())],
        Relation::Le,
        two.clone(),
    );
    p.set_objective(Sense::Maximize, vec![(0, one.clone()), (1, one.clone())]);
    let s = optimal(p.solve());
    assert_eq!(s.value, num("2*sqrt(3)-2"));
    assert_eq!(s.x, vec![num("sqrt(3)-1"), num("sqrt(3)-1")]);
}

/// min c1 x1 + 2 x2 s.t. x1 + x2 = 1: the optimum puts everything on the cheaper variable.
/// 1/2 + √3 ≈ 2.23 > 2, so x = (0, 1) with value 2; −1/2 + √3 ≈ 1.23 < 2, so x = (1, 0) with
/// value −1/2 + √3. Only the exact sign of a + b√3 decides.
#[test]
fn quadratic_cost_comparison() {
    let a = vec![vec![Quadratic::one(), Quadratic::one()]];
    let b = vec![Quadratic::one()];
    let s = optimal(minimize_standard(
        &a,
        &b,
        &[num("1/2+sqrt(3)"), Quadratic::from_i64(2)],
    ));
    assert_eq!(
        (s.x, s.value),
        (
            vec![Quadratic::zero(), Quadratic::one()],
            Quadratic::from_i64(2)
        )
    );
    let s = optimal(minimize_standard(
        &a,
        &b,
        &[num("-1/2+sqrt(3)"), Quadratic::from_i64(2)],
    ));
    assert_eq!(
        (s.x, s.value),
        (
            vec![Quadratic::one(), Quadratic::zero()],
            num("-1/2+sqrt(3)")
        )
    );
}

/// Over Q(√2): x1 + x2 = √2, x2 = 0, x1 + x3 = t forces x1 = √2, x3 = t − √2, feasible iff
/// t ≥ √2 ≈ 1.4142. t = 7/5 = 1.4 is (just) infeasible; t = 3/2 is feasible with
/// x = (√2, 0, 3/2 − √2).
#[test]
fn quadratic_sqrt2_feasibility() {
    let z = Quadratic::zero;
    let o = Quadratic::one;
    let a = vec![
        vec![o(), o(), z()],
        vec![z(), o(), z()],
        vec![o(), z(), o()],
    ];
    let b = |t: &str| vec![num("sqrt(2)"), z(), num(t)];
    assert_eq!(feasible_point(&a, &b("7/5")), None);
    assert_eq!(
        minimize_standard(&a, &b("7/5"), &[z(), z(), z()]),
        Outcome::Infeasible
    );
    assert_eq!(
        feasible_point(&a, &b("3/2")),
        Some(vec![num("sqrt(2)"), z(), num("3/2-sqrt(2)")])
    );
    // And the brute force agrees on the minimum of x3 − x1 (the only feasible point: 3/2 − 2√2).
    let c = [-o(), z(), o()];
    let s = optimal(minimize_standard(&a, &b("3/2"), &c));
    assert_eq!(s.value, num("3/2-2*sqrt(2)"));
    assert_eq!(
        brute(&a, &b("3/2"), &c),
        Brute::Optimal(num("3/2-2*sqrt(2)"))
    );
    check_solution(&a, &b("3/2"), &c, &s);
}

/// Free variables. min x s.t. x ≥ −5: with x ≥ 0 (the default) the optimum is 0; with x free
/// it is −5 at x = −5.
#[test]
fn problem_free_variable() {
    let mut p = Problem::new(1);
    p.add_constraint(vec![(0, r(1))], Relation::Ge, r(-5));
    p.set_objective(Sense::Minimize, vec![(0, r(1))]);
    assert_eq!(optimal(p.solve()).x, vec![r(0)]);
    p.set_free(0);
    let s = optimal(p.solve());
    assert_eq!((s.x, s.value), (vec![r(-5)], r(-5)));
}

/// x1, x2 free: min x1 + x2 s.t. x1 − x2 = 3, x1 + x2 ≥ −1. The objective is the second row's
/// left side, so the minimum is −1, where x1 − x2 = 3 and x1 + x2 = −1: x = (1, −2).
/// Maximizing is unbounded (x1 + x2 → +∞ along (1, 1)·t keeps x1 − x2 = 3).
#[test]
fn problem_free_pair() {
    let mut p = Problem::new(2);
    p.set_free(0);
    p.set_free(1);
    p.add_constraint(vec![(0, r(1)), (1, r(-1))], Relation::Eq, r(3));
    p.add_constraint(vec![(0, r(1)), (1, r(1))], Relation::Ge, r(-1));
    p.set_objective(Sense::Minimize, vec![(0, r(1)), (1, r(1))]);
    let s = optimal(p.solve());
    assert_eq!((s.x, s.value), (vec![r(1), r(-2)], r(-1)));
    p.set_objective(Sense::Maximize, vec![(0, r(1)), (1, r(1))]);
    assert_eq!(p.solve(), Outcome::Unbounded);
}

/// x + y ≤ 1 and x + y ≥ 2 contradict each other; dropping the second, max x + y = 1.
/// Duplicate entries add: [(0, 1), (0, 1)] is 2x, so max x s.t. 2x ≤ 1 is 1/2. No objective
/// means value 0 at a feasible point.
#[test]
fn problem_rows_and_senses() {
    let mut p = Problem::new(2);
    p.add_constraint(vec![(0, r(1)), (1, r(1))], Relation::Le, r(1));
    p.set_objective(Sense::Maximize, vec![(0, r(1)), (1, r(1))]);
    assert_eq!(optimal(p.solve()).value, r(1));
    let mut infeasible = p.clone();
    infeasible.add_constraint(vec![(0, r(1)), (1, r(1))], Relation::Ge, r(2));
    assert_eq!(infeasible.solve(), Outcome::Infeasible);

    let mut d = Problem::new(1);
    d.add_constraint(vec![(0, r(1)), (0, r(1))], Relation::Le, r(1));
    d.set_objective(Sense::Maximize, vec![(0, r(1))]);
    assert_eq!(optimal(d.solve()).x, vec![q(1, 2)]);

    let mut f = Problem::new(2);
    f.add_constraint(vec![(0, r(1)), (1, r(-1))], Relation::Ge, r(3));
    let s = optimal(f.solve());
    assert_eq!(s.value, r(0));
    assert!(&s.x[0] - &s.x[1] >= r(3) && s.x.iter().all(|v| !v.is_negative()));
}

#[test]
#[should_panic(expected = "variable 2 out of range")]
fn problem_bad_index_panics() {
    let mut p = Problem::<Rational>::new(2);
    p.add_constraint(vec![(2, r(1))], Relation::Le, r(1));
}

/// Deterministic pseudo-random integers in [lo, hi] (a 64-bit LCG; no floating point).
fn lcg(state: &mut u64, lo: i64, hi: i64) -> i64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    lo + ((*state >> 33) % ((hi - lo + 1) as u64)) as i64
}

/// The size polybound meets: 3 equality rows, a few hundred columns, very degenerate
/// (entries in −2..2, b = A x0 with a sparse integer x0 ≥ 0). Too big to enumerate, so the
/// optimum is certified by the dual solution of the returned basis (common::check_dual);
/// costs ≥ 1 make the LP bounded.
#[test]
fn three_rows_many_columns_certified() {
    let mut st = 7u64;
    for n in [60usize, 240, 400] {
        let a: Vec<Vec<Rational>> = (0..3)
            .map(|_| (0..n).map(|_| r(lcg(&mut st, -2, 2))).collect())
            .collect();
        let x0: Vec<Rational> = (0..n)
            .map(|j| r(if j % 37 == 5 { lcg(&mut st, 0, 3) } else { 0 }))
            .collect();
        let b: Vec<Rational> = a.iter().map(|row| dot(row, &x0)).collect();
        let c: Vec<Rational> = (0..n).map(|_| r(lcg(&mut st, 1, 9))).collect();
        let s = optimal(minimize_standard(&a, &b, &c));
        check_solution(&a, &b, &c, &s);
        assert!(s.value <= dot(&c, &x0), "no worse than the planted point");
    }
}

/// The general-form size: 100 rows in 25 variables (75 random ≤ rows with nonnegative
/// coefficients and b > 0, plus a cap x_i ≤ 10 per variable, so the region is a polytope
/// containing 0), maximize a positive objective. Checked for feasibility, and against the same
/// LP stated by hand in standard form, whose optimum is certified by its duals.
#[test]
fn hundred_rows_general_form() {
    let (nv, rows) = (25usize, 75usize);
    let mut st = 11u64;
    let mut p = Problem::new(nv);
    let mut data = Vec::new();
    for _ in 0..rows {
        let coeffs: Vec<i64> = (0..nv)
            .map(|_| {
                if lcg(&mut st, 0, 3) == 0 {
                    lcg(&mut st, 1, 5)
                } else {
                    0
                }
            })
            .collect();
        let rhs = lcg(&mut st, 5, 30);
        p.add_constraint(
            coeffs.iter().enumerate().map(|(i, &v)| (i, r(v))).collect(),
            Relation::Le,
            r(rhs),
        );
        data.push((coeffs, rhs));
    }
    for i in 0..nv {
        p.add_constraint(vec![(i, r(1))], Relation::Le, r(10));
        data.push(((0..nv).map(|k| i64::from(k == i)).collect(), 10));
    }
    let obj: Vec<i64> = (0..nv).map(|_| lcg(&mut st, 1, 4)).collect();
    p.set_objective(
        Sense::Maximize,
        obj.iter().enumerate().map(|(i, &v)| (i, r(v))).collect(),
    );
    let s = optimal(p.solve());
    for (coeffs, rhs) in &data {
        assert!(dot(&ints::<Rational>(coeffs), &s.x) <= r(*rhs));
    }
    assert!(s.x.iter().all(|v| !v.is_negative()));
    assert_eq!(dot(&ints::<Rational>(&obj), &s.x), s.value);
    // Standard form by hand: [A | I] (x, s) = b, min −obj·x.
    let m = data.len();
    let a: Vec<Vec<Rational>> = data
        .iter()
        .enumerate()
        .map(|(i, (coeffs, _))| {
            coeffs
                .iter()
                .map(|&v| r(v))
                .chain((0..m).map(|k| r(i64::from(k == i))))
                .collect()
        })
        .collect();
    let b: Vec<Rational> = data.iter().map(|(_, rhs)| r(*rhs)).collect();
    let c: Vec<Rational> = obj
        .iter()
        .map(|&v| r(-v))
        .chain((0..m).map(|_| r(0)))
        .collect();
    let sd = optimal(minimize_standard(&a, &b, &c));
    check_primal(&a, &b, &c, &sd);
    check_dual(&a, &b, &c, &sd);
    assert_eq!(sd.value, -s.value.clone());
}
