//! Exact dense linear algebra on small matrices (rows of `F`), by Gaussian elimination.
//! Pivots are chosen as the first nonzero entry: in exact arithmetic any nonzero pivot is
//! as good as another. Costs are O(rows · cols · min(rows, cols)) field operations.

use num_integer::Integer;

use polybound_exact::{BigInt, BigRational, OrderedField};

/// Row echelon form in place; returns the pivot columns, one per nonzero row.
pub fn row_reduce<F: OrderedField>(m: &mut [Vec<F>]) -> Vec<usize> {
    let rows = m.len();
    let cols = m.first().map_or(0, |r| r.len());
    let mut pivots = Vec::new();
    let mut r = 0;
    for c in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        let inv = F::one() / &m[r][c];
        for x in m[r].iter_mut() {
            *x = x.clone() * &inv;
        }
        for i in 0..rows {
            if i != r && !m[i][c].is_zero() {
                let f = m[i][c].clone();
                for j in c..cols {
                    let d = f.clone() * &m[r][j];
                    m[i][j] = m[i][j].clone() - d;
                }
            }
        }
        pivots.push(c);
        r += 1;
    }
    pivots
}

/// The rank of a matrix given by rows.
pub fn rank<F: OrderedField>(rows: &[Vec<F>]) -> usize {
    let mut m = rows.to_vec();
    row_reduce(&mut m).len()
}

/// A basis of {x : A x = 0}, as vectors of length `cols` (reduced-row-echelon basis:
/// one vector per free column, with a 1 there).
pub fn null_space<F: OrderedField>(rows: &[Vec<F>], cols: usize) -> Vec<Vec<F>> {
    let mut m = rows.to_vec();
    let pivots = row_reduce(&mut m);
    let free: Vec<usize> = (0..cols).filter(|c| !pivots.contains(c)).collect();
    free.iter()
        .map(|&f| {
            let mut v = vec![F::zero(); cols];
            v[f] = F::one();
            for (r, &p) in pivots.iter().enumerate() {
                v[p] = -m[r][f].clone();
            }
            v
        })
        .collect()
}

/// Solves A x = b for square nonsingular A; `None` if A is singular. When every entry is
/// rational the solve runs on integers ([`solve_square_rational`]); the solution of a
/// nonsingular system is unique, so the answer is the same either way.
pub fn solve_square<F: OrderedField>(a: &[Vec<F>], b: &[F]) -> Option<Vec<F>> {
    if let Some((qa, qb)) = rational_entries(a, b) {
        return solve_square_rational(&qa, &qb).map(|x| x.iter().map(F::from_rational).collect());
    }
    solve_square_by_rows(a, b)
}

/// [`solve_square`] by Gauss–Jordan elimination in the field (the route for values with
/// √d, and the reference the integer route is tested against).
fn solve_square_by_rows<F: OrderedField>(a: &[Vec<F>], b: &[F]) -> Option<Vec<F>> {
    let n = a.len();
    let mut m = augmented(a, b);
    let pivots = row_reduce(&mut m);
    if pivots.len() < n || pivots.iter().any(|&p| p >= n) {
        return None;
    }
    Some(m.iter().map(|row| row[n].clone()).collect())
}

/// The entries of [A | b] as rationals, `None` if one of them is not rational.
fn rational_entries<F: OrderedField>(
    a: &[Vec<F>],
    b: &[F],
) -> Option<(Vec<Vec<BigRational>>, Vec<BigRational>)> {
    let q = |x: &F| x.to_quadratic().as_rational().cloned();
    let qa = a
        .iter()
        .map(|row| row.iter().map(q).collect::<Option<Vec<_>>>())
        .collect::<Option<Vec<_>>>()?;
    let qb = b.iter().map(q).collect::<Option<Vec<_>>>()?;
    Some((qa, qb))
}

/// Solves A x = b over Q for square A on integers: each row of [A | b] is scaled by the lcm
/// of its denominators (the same solutions), then [`solve_integer`]. `None` if A is
/// singular.
pub fn solve_square_rational(
    a: &[Vec<BigRational>],
    b: &[BigRational],
) -> Option<Vec<BigRational>> {
    solve_integer(
        a.iter()
            .zip(b)
            .map(|(row, bi)| integer_row(row.iter().chain(std::iter::once(bi))).0)
            .collect(),
    )
}

/// The row times the lcm L of its denominators — integers in the same ratios — and L.
pub fn integer_row<'a>(
    row: impl Iterator<Item = &'a BigRational> + Clone,
) -> (Vec<BigInt>, BigInt) {
    let l = row.clone().fold(BigInt::from(1), |l, x| l.lcm(x.denom()));
    (row.map(|x| x.numer() * (&l / x.denom())).collect(), l)
}

/// Solves the integer system [A | b] (n rows of n + 1 entries) by fraction-free
/// Gauss–Jordan elimination (docs/math.md fact 11): step k replaces every row i ≠ k by
/// (m_kk · row_i − m_ik · row_k) / p, p the previous pivot (1 at first). Every entry stays
/// a minor of [A | b], so the division is exact and no gcd is taken until the end, where
/// every diagonal entry is the last pivot d and x_i = m_in / d. `None` if A is singular (no
/// nonzero pivot in some column). O(n³) integer operations on entries of at most n times
/// the given entries' size, no allocation past the matrix.
pub fn solve_integer(m: Vec<Vec<BigInt>>) -> Option<Vec<BigRational>> {
    let (x, d) = solve_integer_unreduced(m)?;
    Some(
        x.into_iter()
            .map(|xi| polybound_exact::ratio::new(xi, d.clone()))
            .collect(),
    )
}

/// [`solve_integer`] before its last step: (x', d) with x = x' / d, d ≠ 0 the last pivot
/// (every x_i over the same integer, not reduced).
pub fn solve_integer_unreduced(mut m: Vec<Vec<BigInt>>) -> Option<(Vec<BigInt>, BigInt)> {
    let n = m.len();
    let mut previous = BigInt::from(1);
    for k in 0..n {
        let p = (k..n).find(|&i| !num_traits::Zero::is_zero(&m[i][k]))?;
        m.swap(k, p);
        let (before, rest) = m.split_at_mut(k);
        let (pivot_row, after) = rest.split_first_mut().expect("row k");
        for row in before.iter_mut().chain(after.iter_mut()) {
            let f = std::mem::take(&mut row[k]);
            for (j, x) in row.iter_mut().enumerate() {
                if j != k {
                    let t = &pivot_row[k] * &*x - &f * &pivot_row[j];
                    debug_assert!(
                        num_traits::Zero::is_zero(&(&t % &previous)),
                        "the division is exact"
                    );
                    *x = t / &previous;
                }
            }
        }
        previous = pivot_row[k].clone();
    }
    // Every diagonal entry is the last pivot.
    let x = m
        .into_iter()
        .map(|mut row| row.pop().expect("the b column"))
        .collect();
    Some((x, previous))
}

/// Some solution of A x = b (A any shape), or `None` if the system is inconsistent.
pub fn solve_any<F: OrderedField>(a: &[Vec<F>], b: &[F], cols: usize) -> Option<Vec<F>> {
    let mut m = augmented(a, b);
    let pivots = row_reduce(&mut m);
    if pivots.last() == Some(&cols) {
        return None;
    }
    let mut x = vec![F::zero(); cols];
    for (r, &p) in pivots.iter().enumerate() {
        x[p] = m[r][cols].clone();
    }
    Some(x)
}

/// [A | b] by rows.
fn augmented<F: OrderedField>(a: &[Vec<F>], b: &[F]) -> Vec<Vec<F>> {
    a.iter()
        .zip(b)
        .map(|(row, bi)| row.iter().cloned().chain([bi.clone()]).collect())
        .collect()
}

/// The affine dimension of a finite point set (−1 for none is reported as `None`).
pub fn affine_dimension<F: OrderedField>(points: &[&Vec<F>]) -> Option<usize> {
    let (first, rest) = points.split_first()?;
    let diffs: Vec<Vec<F>> = rest
        .iter()
        .map(|p| {
            p.iter()
                .zip(first.iter())
                .map(|(a, b)| a.clone() - b)
                .collect()
        })
        .collect();
    Some(if diffs.is_empty() { 0 } else { rank(&diffs) })
}

/// 3×3 determinant.
pub fn det3<F: OrderedField>(a: &[F; 3], b: &[F; 3], c: &[F; 3]) -> F {
    dot3(a, &cross(b, c))
}

pub fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

pub fn dot3<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}

pub fn scale3<F: OrderedField>(s: &F, a: &[F; 3]) -> [F; 3] {
    [s.clone() * &a[0], s.clone() * &a[1], s.clone() * &a[2]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }

    #[test]
    fn null_space_is_orthogonal_and_complete() {
        let a = vec![
            vec![r(1), r(2), r(3), r(4)],
            vec![r(2), r(4), r(6), r(8)],
            vec![r(0), r(1), r(1), r(0)],
        ];
        assert_eq!(rank(&a), 2);
        let e = null_space(&a, 4);
        assert_eq!(e.len(), 2);
        for v in &e {
            for row in &a {
                let s = row.iter().zip(v).fold(r(0), |s, (x, y)| s + x.clone() * y);
                assert!(s.is_zero());
            }
        }
        assert_eq!(rank(&e), 2);
    }

    /// A square system from a seed: entries n/d with small n, d (d ≠ 0), about a third of
    /// them zero, and with `singular` the last row a combination of the first two.
    fn system(seed: u64, n: usize, singular: bool) -> (Vec<Vec<Rational>>, Vec<Rational>) {
        let mut state = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let mut next = |m: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 33) % m
        };
        let mut entry = || {
            if next(3) == 0 {
                return r(0);
            }
            let num = next(41) as i64 - 20;
            let den = next(12) as i64 + 1;
            Rational::new(num.into(), den.into())
        };
        let mut a: Vec<Vec<Rational>> = (0..n).map(|_| (0..n).map(|_| entry()).collect()).collect();
        let b: Vec<Rational> = (0..n).map(|_| entry()).collect();
        if singular && n >= 3 {
            let (s, t) = (entry(), entry());
            a[n - 1] = (0..n)
                .map(|j| s.clone() * &a[0][j] + t.clone() * &a[1][j])
                .collect();
        }
        (a, b)
    }

    #[test]
    fn integer_solve_agrees_with_elimination_in_the_field() {
        let (mut solved, mut singular) = (0, 0);
        for seed in 0..600u64 {
            let n = 1 + (seed % 7) as usize;
            let (a, b) = system(seed, n, seed % 5 == 0);
            let fast = solve_square_rational(&a, &b);
            assert_eq!(fast, solve_square_by_rows(&a, &b), "seed {seed}");
            match fast {
                Some(x) => {
                    solved += 1;
                    for (row, bi) in a.iter().zip(&b) {
                        let s = row.iter().zip(&x).fold(r(0), |s, (p, q)| s + p.clone() * q);
                        assert_eq!(&s, bi, "seed {seed}: A x = b");
                    }
                }
                None => singular += 1,
            }
        }
        // Both kinds occur, so both branches were compared.
        assert!(
            solved > 300 && singular > 100,
            "{solved} solved, {singular} singular"
        );
    }

    #[test]
    fn integer_solve_needs_row_swaps_and_big_entries() {
        // A zero leading entry (a swap at k = 0) and entries of 60+ digits.
        let big = Rational::new(BigInt::from(10).pow(70) + 1, BigInt::from(10).pow(63) + 7);
        let a = vec![
            vec![r(0), big.clone(), r(1)],
            vec![r(3), r(0), big.clone()],
            vec![big.clone(), r(2), r(0)],
        ];
        let b = vec![r(1), big.clone(), r(-5)];
        assert_eq!(solve_square_rational(&a, &b), solve_square_by_rows(&a, &b));
        assert!(solve_square_rational(&a, &b).is_some());
    }

    #[test]
    fn solve_square_inverts_and_detects_singular() {
        let a = vec![vec![r(2), r(1)], vec![r(1), r(3)]];
        assert_eq!(
            solve_square(&a, &[r(3), r(5)]).unwrap(),
            vec![
                Rational::new(4.into(), 5.into()),
                Rational::new(7.into(), 5.into())
            ]
        );
        let s = vec![vec![r(1), r(2)], vec![r(2), r(4)]];
        assert!(solve_square(&s, &[r(1), r(1)]).is_none());
        assert!(solve_any(&s, &[r(1), r(1)], 2).is_none());
        assert!(solve_any(&s, &[r(1), r(2)], 2).is_some());
    }
}
