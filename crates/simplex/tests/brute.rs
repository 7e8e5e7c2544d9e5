//! Property tests against an exact brute force over all basic solutions (tests/common).

use crate::common;

use common::*;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_simplex::{feasible_point, minimize_standard, Outcome, Problem, Relation, Sense};
use proptest::collection::vec;
use proptest::prelude::*;

/// Small integers with extra zeros, so that degenerate and sparse LPs are common.
fn small() -> impl Strategy<Value = i64> {
    prop_oneof![2 => Just(0i64), 5 => -3i64..=3]
}

/// A random standard-form LP (rows ≤ 3, n ≤ 6). `mode` 0: b random (often infeasible);
/// 1: b = A x0 for an integer x0 ≥ 0 (feasible); 2: as 1, with the last row replaced by
/// the sum of the others (redundant, when there are ≥ 2 rows).
fn lp() -> impl Strategy<Value = (Vec<Vec<i64>>, Vec<i64>, Vec<i64>)> {
    (0usize..=3, 0usize..=6).prop_flat_map(|(m, n)| {
        (
            vec(vec(small(), n), m),
            vec(-4i64..=4, m),
            vec(small(), n),
            vec(0i64..=2, n),
            0u8..3,
        )
            .prop_map(move |(mut a, b, c, x0, mode)| {
                if mode == 0 {
                    return (a, b, c);
                }
                if mode == 2 && m >= 2 {
                    a[m - 1] = (0..n).map(|j| (0..m - 1).map(|i| a[i][j]).sum()).collect();
                }
                let b = a
                    .iter()
                    .map(|row| row.iter().zip(&x0).map(|(p, q)| p * q).sum())
                    .collect();
                (a, b, c)
            })
    })
}

fn to_field<F: OrderedField>(
    a: &[Vec<i64>],
    b: &[i64],
    c: &[i64],
) -> (Vec<Vec<F>>, Vec<F>, Vec<F>) {
    (a.iter().map(|row| ints(row)).collect(), ints(b), ints(c))
}

/// Compares the simplex with the brute force on one LP, and checks every returned point.
fn compare<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F]) -> Result<(), TestCaseError> {
    let expected = brute(a, b, c);
    let got = minimize_standard(a, b, c);
    prop_assert_eq!(summary(&got), expected);
    if let Outcome::Optimal(s) = &got {
        check_solution(a, b, c, s);
    }
    let n = c.len();
    let fp = if a.is_empty() {
        Some(vec![F::zero(); n])
    } else {
        feasible_point(a, b)
    };
    prop_assert_eq!(
        fp.is_some(),
        !vertices(a, b, n).is_empty(),
        "feasible ⇔ a basic feasible solution exists"
    );
    if let Some(x) = fp {
        prop_assert!(x.iter().all(|v| !v.is_negative()));
        for (row, bi) in a.iter().zip(b) {
            prop_assert_eq!(&dot(row, &x), bi);
        }
        // A basic point: its support columns are linearly independent.
        let support: Vec<usize> = (0..n).filter(|&j| !x[j].is_zero()).collect();
        let cols: Vec<Vec<F>> = a
            .iter()
            .map(|row| support.iter().map(|&j| row[j].clone()).collect())
            .collect();
        prop_assert_eq!(rank(&cols), support.len());
    }
    Ok(())
}

/// a + b√2 from small integers (b = 0 gives a rational).
fn sqrt2(a: i64, b: i64) -> Quadratic {
    Quadratic::new(
        Rational::from_integer(a.into()),
        Rational::from_integer(b.into()),
        2,
    )
}

fn quad_entry() -> impl Strategy<Value = Quadratic> {
    (small(), prop_oneof![Just(0i64), Just(1), Just(-1)]).prop_map(|(a, b)| sqrt2(a, b))
}

fn quad_lp() -> impl Strategy<Value = (Vec<Vec<Quadratic>>, Vec<Quadratic>, Vec<Quadratic>)> {
    (1usize..=3, 1usize..=5).prop_flat_map(|(m, n)| {
        (
            vec(vec(quad_entry(), n), m),
            vec(quad_entry(), m),
            vec(quad_entry(), n),
            vec(0i64..=2, n),
            any::<bool>(),
        )
            .prop_map(|(a, b, c, x0, feasible)| {
                if !feasible {
                    return (a, b, c);
                }
                let x0: Vec<Quadratic> = ints(&x0);
                let b = a.iter().map(|row| dot(row, &x0)).collect();
                (a, b, c)
            })
    })
}

/// A random general-form problem: (free flags, rows (coeffs, relation 0/1/2 = ≤/=/≥, rhs),
/// objective, maximize).
type General = (Vec<bool>, Vec<(Vec<i64>, u8, i64)>, Vec<i64>, bool);

fn general() -> impl Strategy<Value = General> {
    (1usize..=3, 0usize..=4).prop_flat_map(|(nv, k)| {
        (
            vec(any::<bool>(), nv),
            vec((vec(small(), nv), 0u8..3, -4i64..=4), k),
            vec(small(), nv),
            any::<bool>(),
        )
    })
}

fn relation(r: u8) -> Relation {
    [Relation::Le, Relation::Eq, Relation::Ge][r as usize]
}

/// The general problem as a [`Problem`].
fn problem(g: &General) -> Problem<Rational> {
    let (free, rows, obj, maximize) = g;
    let mut p = Problem::new(free.len());
    for (i, &f) in free.iter().enumerate() {
        if f {
            p.set_free(i);
        }
    }
    for (coeffs, rel, rhs) in rows {
        let row = coeffs.iter().enumerate().map(|(i, &v)| (i, r(v))).collect();
        p.add_constraint(row, relation(*rel), r(*rhs));
    }
    let sense = if *maximize {
        Sense::Maximize
    } else {
        Sense::Minimize
    };
    p.set_objective(
        sense,
        obj.iter().enumerate().map(|(i, &v)| (i, r(v))).collect(),
    );
    p
}

/// The rows, right-hand sides and minimisation costs of the general problem in n columns:
/// xᵢ⁺ at `cols[i].0`, xᵢ⁻ (if free) at `cols[i].1`, the slacks from `first_slack` on.
#[allow(clippy::type_complexity)]
fn fill(
    g: &General,
    cols: &[(usize, Option<usize>)],
    first_slack: usize,
    n: usize,
) -> (Vec<Vec<Rational>>, Vec<Rational>, Vec<Rational>) {
    let (_, rows, obj, maximize) = g;
    let put = |row: &mut Vec<Rational>, i: usize, v: i64| {
        row[cols[i].0] = r(v);
        if let Some(k) = cols[i].1 {
            row[k] = r(-v);
        }
    };
    let (mut a, mut b) = (Vec::new(), Vec::new());
    let mut s = first_slack;
    for (coeffs, rel, rhs) in rows {
        let mut row = vec![r(0); n];
        for (i, &v) in coeffs.iter().enumerate() {
            put(&mut row, i, v);
        }
        if *rel != 1 {
            row[s] = r(if *rel == 0 { 1 } else { -1 });
            s += 1;
        }
        a.push(row);
        b.push(r(*rhs));
    }
    let mut c = vec![r(0); n];
    for (i, &v) in obj.iter().enumerate() {
        put(&mut c, i, if *maximize { -v } else { v });
    }
    (a, b, c)
}

/// The general problem converted to standard form by hand, in a layout different from the
/// crate's: slacks first, then each variable followed directly by its negative part when
/// free. Returns (A, b, c of the minimization, column of xᵢ⁺ and of xᵢ⁻).
#[allow(clippy::type_complexity)]
fn convert(
    g: &General,
) -> (
    Vec<Vec<Rational>>,
    Vec<Rational>,
    Vec<Rational>,
    Vec<(usize, Option<usize>)>,
) {
    let (free, rows, _, _) = g;
    let slacks = rows.iter().filter(|(_, rel, _)| *rel != 1).count();
    let mut cols = Vec::new();
    let mut next = slacks;
    for &f in free {
        cols.push((next, if f { Some(next + 1) } else { None }));
        next += if f { 2 } else { 1 };
    }
    let n = next;
    let (a, b, c) = fill(g, &cols, 0, n);
    (a, b, c, cols)
}

/// The general problem in the crate's own standard-form layout (the variables, one xᵢ⁻
/// per free variable, the slacks), every column stored: the tableau before free variables'
/// negative columns were read as negations instead of stored.
#[allow(clippy::type_complexity)]
fn crate_layout(
    g: &General,
) -> (
    Vec<Vec<Rational>>,
    Vec<Rational>,
    Vec<Rational>,
    Vec<Option<usize>>,
) {
    let (free, rows, _, _) = g;
    let nv = free.len();
    let mut neg = vec![None; nv];
    let mut n = nv;
    for (i, &f) in free.iter().enumerate() {
        if f {
            neg[i] = Some(n);
            n += 1;
        }
    }
    let first_slack = n;
    n += rows.iter().filter(|(_, rel, _)| *rel != 1).count();
    let cols: Vec<(usize, Option<usize>)> = neg.iter().enumerate().map(|(i, k)| (i, *k)).collect();
    let (a, b, c) = fill(g, &cols, first_slack, n);
    (a, b, c, neg)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn rational_lp_matches_brute_force((a, b, c) in lp()) {
        let (a, b, c) = to_field::<Rational>(&a, &b, &c);
        compare(&a, &b, &c)?;
    }

    #[test]
    fn problem_matches_hand_conversion(g in general()) {
        let (free, rows, obj, maximize) = &g;
        let nv = free.len();
        let got = problem(&g).solve();

        let (a, b, c, _) = convert(&g);
        let standard = minimize_standard(&a, &b, &c);
        // The brute force on the hand conversion, with the value back in the original sense.
        let expected = match brute(&a, &b, &c) {
            Brute::Optimal(v) if *maximize => Brute::Optimal(-v),
            other => other,
        };
        prop_assert_eq!(summary(&got), expected);
        let standard_value = match summary(&standard) {
            Brute::Optimal(v) if *maximize => Brute::Optimal(-v),
            other => other,
        };
        prop_assert_eq!(summary(&got), standard_value);

        if let Outcome::Optimal(s) = &got {
            prop_assert_eq!(s.x.len(), nv);
            for (i, v) in s.x.iter().enumerate() {
                prop_assert!(free[i] || !v.is_negative(), "x{} = {} must be ≥ 0", i, v);
            }
            for (coeffs, rel, rhs) in rows {
                let lhs = dot(&ints::<Rational>(coeffs), &s.x);
                let ok = match rel { 0 => lhs <= r(*rhs), 1 => lhs == r(*rhs), _ => lhs >= r(*rhs) };
                prop_assert!(ok, "row {:?} {} {} violated by {:?}", coeffs, rel, rhs, s.x);
            }
            prop_assert_eq!(dot(&ints::<Rational>(obj), &s.x), s.value.clone());
        }
    }

    /// Reading a free variable's x⁻ column as the negation of x⁺'s changes no choice of
    /// Bland's rule: the same basis, rows, point and value as the tableau that stores
    /// every column (the same pivots on the same values).
    #[test]
    fn negated_columns_pivot_as_stored_ones(g in general()) {
        let maximize = g.3;
        let (a, b, c, neg) = crate_layout(&g);
        match (problem(&g).solve(), minimize_standard(&a, &b, &c)) {
            (Outcome::Optimal(got), Outcome::Optimal(all)) => {
                prop_assert_eq!(&got.basis, &all.basis);
                prop_assert_eq!(&got.rows, &all.rows);
                let value = if maximize { -all.value.clone() } else { all.value.clone() };
                prop_assert_eq!(&got.value, &value);
                for (i, x) in got.x.iter().enumerate() {
                    let want = match neg[i] {
                        Some(k) => all.x[i].clone() - &all.x[k],
                        None => all.x[i].clone(),
                    };
                    prop_assert_eq!(x, &want);
                }
            }
            (got, all) => prop_assert_eq!(summary(&got), summary(&all)),
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn sqrt2_lp_matches_brute_force((a, b, c) in quad_lp()) {
        compare(&a, &b, &c)?;
    }
}
