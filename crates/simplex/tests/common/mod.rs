//! Test helpers: exact brute force over basic solutions, and a checker for returned solutions.
//! Independent of the crate's tableau code: plain Gaussian elimination on small matrices.
#![allow(dead_code)]

use polybound_exact::{OrderedField, Rational};
use polybound_simplex::{Outcome, Solution};

pub fn r(n: i64) -> Rational {
    Rational::from_integer(n.into())
}
pub fn q(n: i64, d: i64) -> Rational {
    Rational::new(n.into(), d.into())
}
pub fn ints<F: OrderedField>(v: &[i64]) -> Vec<F> {
    v.iter().map(|&x| F::from_i64(x)).collect()
}
pub fn mat<F: OrderedField>(rows: &[&[i64]]) -> Vec<Vec<F>> {
    rows.iter().map(|row| ints(row)).collect()
}

pub fn dot<F: OrderedField>(u: &[F], v: &[F]) -> F {
    u.iter()
        .zip(v)
        .fold(F::zero(), |acc, (a, b)| acc + a.clone() * b)
}

/// Row-reduces `m` (rows × cols) in place; returns the pivot columns.
fn row_reduce<F: OrderedField>(m: &mut [Vec<F>]) -> Vec<usize> {
    let rows = m.len();
    let cols = m.first().map_or(0, Vec::len);
    let mut pivots = Vec::new();
    let mut pr = 0;
    for col in 0..cols {
        if pr == rows {
            break;
        }
        let Some(p) = (pr..rows).find(|&i| !m[i][col].is_zero()) else {
            continue;
        };
        m.swap(pr, p);
        let pv = m[pr][col].clone();
        for v in m[pr].iter_mut() {
            *v = v.clone() / &pv;
        }
        let pivot_row = m[pr].clone();
        for (i, row) in m.iter_mut().enumerate() {
            if i != pr && !row[col].is_zero() {
                let f = row[col].clone();
                for (v, p) in row.iter_mut().zip(&pivot_row) {
                    *v = v.clone() - f.clone() * p;
                }
            }
        }
        pivots.push(col);
        pr += 1;
    }
    pivots
}

pub fn rank<F: OrderedField>(a: &[Vec<F>]) -> usize {
    let mut m = a.to_vec();
    row_reduce(&mut m).len()
}

/// The unique solution of A[:, cols] y = b if those columns are independent and b is in
/// their span; otherwise `None`.
pub fn solve_on<F: OrderedField>(a: &[Vec<F>], b: &[F], cols: &[usize]) -> Option<Vec<F>> {
    let k = cols.len();
    let mut m: Vec<Vec<F>> = a
        .iter()
        .zip(b)
        .map(|(row, bi)| {
            cols.iter()
                .map(|&j| row[j].clone())
                .chain([bi.clone()])
                .collect()
        })
        .collect();
    let pivots = row_reduce(&mut m);
    // Independent columns: the first k columns are all pivots. Consistent: rhs not a pivot.
    if pivots.len() != k || pivots.iter().enumerate().any(|(i, &p)| p != i) {
        return None;
    }
    Some((0..k).map(|i| m[i][k].clone()).collect())
}

/// Every basic feasible solution of {A x = b, x ≥ 0} (with repetitions): for every set S of
/// linearly independent columns such that A_S y = b has a solution y ≥ 0. These are exactly
/// the vertices; a nonempty {A x = b, x ≥ 0} contains no line, so it has one.
pub fn vertices<F: OrderedField>(a: &[Vec<F>], b: &[F], n: usize) -> Vec<Vec<F>> {
    let mut out = Vec::new();
    for mask in 0u32..(1 << n) {
        let cols: Vec<usize> = (0..n).filter(|j| mask >> j & 1 == 1).collect();
        if cols.len() > a.len() {
            continue;
        }
        if let Some(y) = solve_on(a, b, &cols) {
            if y.iter().all(|v| !v.is_negative()) {
                let mut x = vec![F::zero(); n];
                for (&j, v) in cols.iter().zip(y) {
                    x[j] = v;
                }
                out.push(x);
            }
        }
    }
    out
}

#[derive(Debug, PartialEq, Eq)]
pub enum Brute<F> {
    Infeasible,
    Unbounded,
    Optimal(F),
}

/// The LP min c·x, A x = b, x ≥ 0 by enumeration. Unboundedness (for a feasible LP) means
/// some d ≥ 0, A d = 0 has c·d < 0; scaled to Σd = 1 such d form a polytope, on which c·d is
/// minimized at a vertex — so it suffices to test the vertices of {A d = 0, 1·d = 1, d ≥ 0}.
pub fn brute<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F]) -> Brute<F> {
    let n = c.len();
    let vs = vertices(a, b, n);
    if vs.is_empty() {
        return Brute::Infeasible;
    }
    let mut ra: Vec<Vec<F>> = a.to_vec();
    ra.push(vec![F::one(); n]);
    let mut rb = vec![F::zero(); a.len()];
    rb.push(F::one());
    if vertices(&ra, &rb, n)
        .iter()
        .any(|d| dot(c, d).is_negative())
    {
        return Brute::Unbounded;
    }
    Brute::Optimal(vs.iter().map(|v| dot(c, v)).min().expect("nonempty"))
}

/// Asserts everything a returned standard-form solution promises.
pub fn check_solution<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F], s: &Solution<F>) {
    check_primal(a, b, c, s);
    check_basis(a, &s.x, &s.basis, &s.rows);
    check_dual(a, b, c, s);
}

/// x ≥ 0, A x = b, value = c·x, exactly.
pub fn check_primal<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F], s: &Solution<F>) {
    let n = c.len();
    assert_eq!(s.x.len(), n);
    assert!(s.x.iter().all(|v| !v.is_negative()), "x ≥ 0: {:?}", s.x);
    for (row, bi) in a.iter().zip(b) {
        assert_eq!(&dot(row, &s.x), bi, "A x = b");
    }
    assert_eq!(dot(c, &s.x), s.value, "value = c·x");
}

/// Optimality certificate from the returned basis, independent of any enumeration: the
/// duals y solving B^T y = c_B (B = A[rows][basis]) must satisfy A[rows]^T y ≤ c (dual
/// feasibility) and b[rows]·y = value; by weak duality no feasible x does better. Using only
/// the kept rows is sound because the dropped rows are combinations of them.
pub fn check_dual<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F], s: &Solution<F>) {
    let k = s.rows.len();
    let bt: Vec<Vec<F>> = s
        .basis
        .iter()
        .map(|&j| s.rows.iter().map(|&i| a[i][j].clone()).collect())
        .collect();
    let cb: Vec<F> = s.basis.iter().map(|&j| c[j].clone()).collect();
    let y = solve_on(&bt, &cb, &(0..k).collect::<Vec<_>>()).expect("B nonsingular");
    for (j, cj) in c.iter().enumerate() {
        let aty = s
            .rows
            .iter()
            .zip(&y)
            .fold(F::zero(), |acc, (&i, yi)| acc + a[i][j].clone() * yi);
        assert!(
            &aty <= cj,
            "reduced cost of column {j} is negative at the returned basis"
        );
    }
    let by = s
        .rows
        .iter()
        .zip(&y)
        .fold(F::zero(), |acc, (&i, yi)| acc + b[i].clone() * yi);
    assert_eq!(by, s.value, "dual value = primal value");
}

pub fn check_basis<F: OrderedField>(a: &[Vec<F>], x: &[F], basis: &[usize], rows: &[usize]) {
    assert_eq!(basis.len(), rows.len());
    assert_eq!(basis.len(), rank(a), "one basic column per independent row");
    assert!(rows.windows(2).all(|w| w[0] < w[1]) && rows.iter().all(|&i| i < a.len()));
    let mut sorted = basis.to_vec();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), basis.len(), "distinct basic columns");
    for (j, v) in x.iter().enumerate() {
        assert!(basis.contains(&j) || v.is_zero(), "nonbasic x_{j} = {v}");
    }
    let sub: Vec<Vec<F>> = rows
        .iter()
        .map(|&i| basis.iter().map(|&j| a[i][j].clone()).collect())
        .collect();
    assert_eq!(rank(&sub), basis.len(), "A[rows][basis] nonsingular");
}

/// The kind and value of an outcome, for comparison with [`brute`].
pub fn summary<F: OrderedField>(o: &Outcome<F>) -> Brute<F> {
    match o {
        Outcome::Infeasible => Brute::Infeasible,
        Outcome::Unbounded => Brute::Unbounded,
        Outcome::Optimal(s) => Brute::Optimal(s.value.clone()),
    }
}
