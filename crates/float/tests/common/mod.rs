//! Independent oracles for the tests: a brute-force tope test by LP, vertices of P̄ by
//! enumeration in ν-space (through the SVD outputs), numerical affine rank, and the
//! paper's grasps. They share no code with the engine beyond the public API.
#![allow(dead_code)]

use polybound_float::simplex::{minimize, LpOutcome, StandardLp};
use polybound_float::{grasp_matrix, kernel_basis, min_norm_solution, FloatGrasp, Tolerances};

/// Paper Example 3: contacts at the side midpoints of a triangle (p_i = −n_i), unit
/// normals pointing at the centre.
pub fn triangle() -> FloatGrasp {
    let h = 3f64.sqrt() / 2.0;
    let normals = vec![[0.0, 1.0], [-h, -0.5], [h, -0.5]];
    FloatGrasp {
        positions: normals.iter().map(|n| [-n[0], -n[1]]).collect(),
        normals,
    }
}

/// Paper Example 1: two fingers at (1, ∓1), normals at 45° to the segment joining them.
pub fn two_fingers() -> FloatGrasp {
    FloatGrasp {
        positions: vec![[1.0, -1.0], [1.0, 1.0]],
        normals: vec![[-1.0, 1.0], [-1.0, -1.0]],
    }
}

pub fn unit_columns(g: &FloatGrasp) -> Vec<[f64; 3]> {
    grasp_matrix(g)
        .into_iter()
        .map(|c| {
            let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            [c[0] / n, c[1] / n, c[2] / n]
        })
        .collect()
}

/// Brute force: X (over `+-`) is a tope iff max t s.t. X_j ĝ_j·p ≥ t, −1 ≤ p ≤ 1 has
/// t* > 0. Standard form with q = p + 1 ∈ [0, 2]³ (slacks r), t = τ − 2 (τ ≥ 0; t ≥ −√3
/// is always feasible for unit columns) and surplus s_j:
/// X_j ĝ_j·q − τ − s_j = X_j ĝ_j·(1,1,1) − 2,  q_i + r_i = 2.
pub fn tope_margin(cols: &[[f64; 3]], signs: &[f64]) -> f64 {
    let n = cols.len();
    let width = 3 + 3 + 1 + n; // q, r, τ, s
    let mut a = Vec::new();
    let mut b = Vec::new();
    for (j, (g, &x)) in cols.iter().zip(signs).enumerate() {
        let mut row = vec![0.0; width];
        for i in 0..3 {
            row[i] = x * g[i];
        }
        row[6] = -1.0;
        row[7 + j] = -1.0;
        a.push(row);
        b.push(x * (g[0] + g[1] + g[2]) - 2.0);
    }
    for i in 0..3 {
        let mut row = vec![0.0; width];
        row[i] = 1.0;
        row[3 + i] = 1.0;
        a.push(row);
        b.push(2.0);
    }
    let mut c = vec![0.0; width];
    c[6] = -1.0;
    match minimize(&StandardLp { a, b, c }, &Tolerances::default()) {
        Ok(LpOutcome::Optimal { value, .. }) => -value - 2.0,
        other => panic!("the tope LP is always feasible and bounded, got {other:?}"),
    }
}

/// All sign vectors over `+-` of length n that the LP declares topes (margin > 1e-7).
pub fn brute_force_topes(g: &FloatGrasp) -> Vec<String> {
    let cols = unit_columns(g);
    let n = cols.len();
    let mut out: Vec<String> = (0u32..1 << n)
        .filter_map(|mask| {
            let signs: Vec<f64> = (0..n)
                .map(|j| if mask >> j & 1 == 1 { -1.0 } else { 1.0 })
                .collect();
            (tope_margin(&cols, &signs) > 1e-7).then(|| {
                signs
                    .iter()
                    .map(|&s| if s > 0.0 { '+' } else { '-' })
                    .collect()
            })
        })
        .collect();
    out.sort();
    out
}

/// Solves the square system M x = r by Gaussian elimination with partial pivoting;
/// `None` if a pivot is below 1e-9 (relative to the largest entry).
pub fn solve(mut m: Vec<Vec<f64>>, mut r: Vec<f64>) -> Option<Vec<f64>> {
    let n = r.len();
    let scale = m
        .iter()
        .flatten()
        .fold(0.0_f64, |s, v| s.max(v.abs()))
        .max(f64::MIN_POSITIVE);
    for col in 0..n {
        let p = (col..n).max_by(|&a, &b| m[a][col].abs().total_cmp(&m[b][col].abs()))?;
        if m[p][col].abs() <= 1e-9 * scale {
            return None;
        }
        m.swap(col, p);
        r.swap(col, p);
        let (upper, lower) = m.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let f = row[col] / pivot_row[col];
            for (v, p) in row.iter_mut().zip(pivot_row).skip(col) {
                *v -= f * p;
            }
            r[col + 1 + offset] -= f * r[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let s: f64 = (row + 1..n).map(|k| m[row][k] * x[k]).sum();
        x[row] = (r[row] - s) / m[row][row];
    }
    Some(x)
}

/// All k-subsets of 0..n, in lexicographic order.
pub fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    fn go(start: usize, n: usize, k: usize, cur: &mut Vec<usize>, out: &mut Vec<Vec<usize>>) {
        if cur.len() == k {
            out.push(cur.clone());
            return;
        }
        for i in start..n {
            cur.push(i);
            go(i + 1, n, k, cur, out);
            cur.pop();
        }
    }
    let mut out = Vec::new();
    go(0, n, k, &mut Vec::new(), &mut out);
    out
}

/// Second derivation of the vertices of P̄, in the paper's parametrization
/// y = Eν − Ḡ†w: a vertex makes m = dim ker coordinates vanish with E_Z invertible.
/// Distinct up to `tol` (relative to the largest entry). Only for rank-3 grasps.
pub fn vertices_in_nu_space(g: &FloatGrasp, w: [f64; 3], tol: f64) -> Vec<Vec<f64>> {
    let e = kernel_basis(g); // m columns of length 2k
    let y0 = min_norm_solution(g, w).expect("balanced");
    let n = y0.len();
    let m = e.len();
    let mut points: Vec<Vec<f64>> = Vec::new();
    for zeros in subsets(n, m) {
        let matrix: Vec<Vec<f64>> = zeros
            .iter()
            .map(|&j| (0..m).map(|c| e[c][j]).collect())
            .collect();
        let rhs: Vec<f64> = zeros.iter().map(|&j| -y0[j]).collect();
        let Some(nu) = solve(matrix, rhs) else {
            continue;
        };
        let y: Vec<f64> = (0..n)
            .map(|j| y0[j] + (0..m).map(|c| e[c][j] * nu[c]).sum::<f64>())
            .collect();
        points.push(y);
    }
    let scale = points.iter().flatten().fold(1.0_f64, |s, v| s.max(v.abs()));
    let mut distinct: Vec<Vec<f64>> = Vec::new();
    for p in points {
        if !distinct.iter().any(|q| close(q, &p, tol * scale)) {
            distinct.push(p);
        }
    }
    distinct
}

pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// Numerical affine dimension of a point set: Gaussian elimination with full pivoting on
/// the differences to the first point, each scaled to unit max-norm (a piece can be tiny,
/// or hold one huge vertex from an ill-conditioned basis, next to O(1) ones); a pivot
/// counts when above `rel`.
pub fn affine_dimension(points: &[Vec<f64>], rel: f64) -> usize {
    let Some(first) = points.first() else {
        return 0;
    };
    let mut rows: Vec<Vec<f64>> = points[1..]
        .iter()
        .map(|p| {
            let d: Vec<f64> = p.iter().zip(first).map(|(a, b)| a - b).collect();
            let m = d.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
            d.into_iter()
                .map(|v| if m > 0.0 { v / m } else { 0.0 })
                .collect()
        })
        .collect();
    let tol = rel;
    let mut rank = 0;
    while !rows.is_empty() {
        let mut best = (0, 0, 0.0_f64);
        for (i, r) in rows.iter().enumerate() {
            for (j, v) in r.iter().enumerate() {
                if v.abs() > best.2 {
                    best = (i, j, v.abs());
                }
            }
        }
        if best.2 <= tol {
            break;
        }
        let pivot = rows.swap_remove(best.0);
        for r in rows.iter_mut() {
            let f = r[best.1] / pivot[best.1];
            for (v, p) in r.iter_mut().zip(&pivot) {
                *v -= f * p;
            }
        }
        rank += 1;
    }
    rank
}

/// |Ḡ y + w| relative to |w| + Σ |ḡ_j| |y_j|.
pub fn relative_residual(g: &FloatGrasp, w: [f64; 3], y: &[f64]) -> f64 {
    let cols = grasp_matrix(g);
    let mut r = w;
    let mut size = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
    for (c, &yj) in cols.iter().zip(y) {
        for i in 0..3 {
            r[i] += c[i] * yj;
        }
        size += (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt() * yj.abs();
    }
    (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt() / size.max(f64::MIN_POSITIVE)
}

/// Does y conform to the sign vector s within `tol` (`0` means |y_j| ≤ tol)?
pub fn conforms_within(y: &[f64], s: &str, tol: f64) -> bool {
    y.iter().zip(s.chars()).all(|(&v, c)| match c {
        '+' => v >= -tol,
        '-' => v <= tol,
        _ => v.abs() <= tol,
    })
}
