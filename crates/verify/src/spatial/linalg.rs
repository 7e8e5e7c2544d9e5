//! The verifier's own exact linear algebra on Ḡ (6 × 3k): its columns, fraction-free (Bareiss)
//! elimination, the rank, the basic solution of one basis, and Ḡ y.

use super::parse::{Cone, Grasp};
use polybound_exact::OrderedField;

pub(super) fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

pub(super) fn dot<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}

/// Ḡ by columns (u_i, v_i, n_i per contact) and which columns a basis may use.
pub(super) fn columns<F: OrderedField>(g: &Grasp<F>) -> (Vec<[F; 6]>, Vec<bool>) {
    let mut cols = Vec::with_capacity(3 * g.contacts.len());
    let mut active = Vec::with_capacity(3 * g.contacts.len());
    for c in &g.contacts {
        let frictionless = matches!(c.cone, Cone::Frictionless);
        for (j, v) in c.frame.iter().enumerate() {
            let on = j == 2 || !frictionless;
            let m = cross(&c.position, v);
            cols.push(if on {
                [
                    v[0].clone(),
                    v[1].clone(),
                    v[2].clone(),
                    m[0].clone(),
                    m[1].clone(),
                    m[2].clone(),
                ]
            } else {
                std::array::from_fn(|_| F::zero())
            });
            active.push(on);
        }
    }
    (cols, active)
}

/// Fraction-free (Bareiss) elimination of `m` (rows × cols) with row pivoting, over the
/// first `pivots` columns; returns the number of pivots found. After it, `m` is upper
/// triangular on its pivot columns and each entry is a minor of the input.
fn bareiss<F: OrderedField>(m: &mut [Vec<F>], pivots: usize) -> Vec<usize> {
    let rows = m.len();
    let width = m.first().map_or(0, |r| r.len());
    let mut prev = F::one();
    let mut r = 0;
    let mut pivot_cols = Vec::new();
    for c in 0..pivots {
        let Some(p) = (r..rows).find(|&i| !m[i][c].is_zero()) else {
            continue;
        };
        m.swap(r, p);
        for i in r + 1..rows {
            for j in c + 1..width {
                let v = (m[r][c].clone() * &m[i][j] - m[i][c].clone() * &m[r][j]) / &prev;
                m[i][j] = v;
            }
            m[i][c] = F::zero();
        }
        // Entries of rows below r in columns before c are zero already; so are the ones
        // of the skipped columns (no pivot there), so the update above stays exact.
        prev = m[r][c].clone();
        pivot_cols.push(c);
        r += 1;
        if r == rows {
            break;
        }
    }
    pivot_cols
}

pub(super) fn rank<F: OrderedField>(cols: &[[F; 6]]) -> usize {
    let mut m: Vec<Vec<F>> = (0..6)
        .map(|r| cols.iter().map(|c| c[r].clone()).collect())
        .collect();
    let n = cols.len();
    bareiss(&mut m, n).len()
}

/// The solution of Ḡ_B y_B = −w (0 off B), `None` if B's columns are dependent,
/// `Some(Err(()))` if w is outside their span.
pub(super) fn basic<F: OrderedField>(
    cols: &[[F; 6]],
    b: &[usize],
    w: &[F; 6],
) -> Option<Result<Vec<F>, ()>> {
    let r = b.len();
    let mut m: Vec<Vec<F>> = (0..6)
        .map(|row| {
            let mut line: Vec<F> = b.iter().map(|&j| cols[j][row].clone()).collect();
            line.push(-w[row].clone());
            line
        })
        .collect();
    if bareiss(&mut m, r).len() < r {
        return None;
    }
    if (r..6).any(|i| !m[i][r].is_zero()) {
        return Some(Err(()));
    }
    let mut x = vec![F::zero(); r];
    for i in (0..r).rev() {
        let mut s = m[i][r].clone();
        for j in i + 1..r {
            s = s - m[i][j].clone() * &x[j];
        }
        x[i] = s / &m[i][i];
    }
    let mut y = vec![F::zero(); cols.len()];
    for (&j, v) in b.iter().zip(x) {
        y[j] = v;
    }
    // The back-substituted values must reproduce −w on all six rows.
    let back = apply(cols, &y);
    Some(if back.iter().zip(w).all(|(a, c)| *a == -c.clone()) {
        Ok(y)
    } else {
        Err(())
    })
}

pub(super) fn apply<F: OrderedField>(cols: &[[F; 6]], y: &[F]) -> [F; 6] {
    let mut out: [F; 6] = std::array::from_fn(|_| F::zero());
    for (c, v) in cols.iter().zip(y) {
        if v.is_zero() {
            continue;
        }
        for r in 0..6 {
            out[r] = out[r].clone() + c[r].clone() * v;
        }
    }
    out
}
