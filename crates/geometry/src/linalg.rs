//! Exact dense linear algebra on small matrices (rows of `F`), by Gaussian elimination.
//! Pivots are chosen as the first nonzero entry: in exact arithmetic any nonzero pivot is
//! as good as another. Costs are O(rows · cols · min(rows, cols)) field operations.

use polybound_exact::OrderedField;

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

/// Solves A x = b for square nonsingular A; `None` if A is singular.
pub fn solve_square<F: OrderedField>(a: &[Vec<F>], b: &[F]) -> Option<Vec<F>> {
    let n = a.len();
    let mut m = augmented(a, b);
    let pivots = row_reduce(&mut m);
    if pivots.len() < n || pivots.iter().any(|&p| p >= n) {
        return None;
    }
    Some(m.iter().map(|row| row[n].clone()).collect())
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
