//! A small dense two-phase simplex method in f64 with Bland's rule.
//!
//! Problem form: minimize c·x subject to A x = b, x ≥ 0 ([`StandardLp`]). The LPs of
//! this crate have three rows (docs/math.md fact 2), so a dense tableau is the right tool.
//!
//! Numerics, all from one [`Tolerances::rel`] = ε: rows are scaled to unit max-norm and
//! flipped to b ≥ 0; a pivot entry must exceed ε; a reduced cost is negative when below
//! −ε·max(1, |c|∞); phase 1 declares infeasibility when the artificial sum exceeds
//! ε·max(1, |b|₁) (after scaling). Bland's rule (smallest entering index; among ratio
//! ties, smallest basic index) prevents cycling; a generous iteration cap turns any
//! floating-point stall into [`LpOutcome::IterationLimit`] instead of a hang.

use crate::{FloatError, Tolerances};

/// minimize c·x subject to A x = b, x ≥ 0; `a` holds the rows of A.
#[derive(Clone, Debug, PartialEq)]
pub struct StandardLp {
    pub a: Vec<Vec<f64>>,
    pub b: Vec<f64>,
    pub c: Vec<f64>,
}

/// What the simplex method found.
#[derive(Clone, Debug, PartialEq)]
pub enum LpOutcome {
    /// An optimal basic solution and its objective value.
    Optimal {
        x: Vec<f64>,
        value: f64,
    },
    Infeasible,
    Unbounded,
    /// The iteration cap was reached (a floating-point stall); no answer.
    IterationLimit,
}

/// Tableau rows `[A | artificials | rhs]` with the basic variable of each row.
struct Tableau {
    rows: Vec<Vec<f64>>,
    basis: Vec<usize>,
}

/// How one simplex phase ended.
enum PhaseEnd {
    Optimal,
    Unbounded,
    IterationLimit,
}

/// The tolerances of one solve (see the module doc).
struct LpTols {
    pivot: f64,
    cost: f64,
    feasibility: f64,
    max_iterations: usize,
}

impl Tableau {
    fn rhs(&self, i: usize) -> f64 {
        self.rows[i].last().copied().unwrap_or(0.0)
    }

    /// Pivots on (r, col), updating every row and the cost row. O(rows × columns).
    fn pivot(&mut self, cost: &mut [f64], r: usize, col: usize) {
        let p = self.rows[r][col];
        for v in self.rows[r].iter_mut() {
            *v /= p;
        }
        self.rows[r][col] = 1.0;
        let pivot_row = self.rows[r].clone();
        let eliminate = |row: &mut [f64]| {
            let f = row[col];
            if f != 0.0 {
                for (v, pv) in row.iter_mut().zip(&pivot_row) {
                    *v -= f * pv;
                }
                row[col] = 0.0;
            }
        };
        for (i, row) in self.rows.iter_mut().enumerate() {
            if i != r {
                eliminate(row);
            }
        }
        eliminate(cost);
        self.basis[r] = col;
    }

    /// Bland's ratio test for entering column `col`: the row with the least ratio
    /// rhs/entry over entries > pivot tolerance; ties go to the smallest basic index.
    fn leaving_row(&self, col: usize, tols: &LpTols) -> Option<usize> {
        let mut best: Option<(usize, f64)> = None;
        for (i, row) in self.rows.iter().enumerate() {
            let entry = row[col];
            if entry <= tols.pivot {
                continue;
            }
            let ratio = self.rhs(i).max(0.0) / entry;
            best = match best {
                None => Some((i, ratio)),
                Some((b, br)) => {
                    let tie = (ratio - br).abs() <= tols.pivot * br.max(1.0);
                    if ratio < br && !tie || tie && self.basis[i] < self.basis[b] {
                        Some((i, ratio))
                    } else {
                        Some((b, br))
                    }
                }
            };
        }
        best.map(|(i, _)| i)
    }

    /// Runs the simplex method on `cost` (reduced costs, last entry −objective); only the
    /// first `enterable` columns may enter. O(iterations × rows × columns).
    fn run(&mut self, cost: &mut [f64], enterable: usize, tols: &LpTols) -> PhaseEnd {
        for _ in 0..tols.max_iterations {
            let Some(col) = (0..enterable).find(|&j| cost[j] < -tols.cost) else {
                return PhaseEnd::Optimal;
            };
            let Some(r) = self.leaving_row(col, tols) else {
                return PhaseEnd::Unbounded;
            };
            self.pivot(cost, r, col);
        }
        PhaseEnd::IterationLimit
    }
}

fn check_shape(lp: &StandardLp) -> Result<(), FloatError> {
    let n = lp.c.len();
    if lp.a.len() != lp.b.len() || lp.a.iter().any(|row| row.len() != n) {
        return Err(FloatError::InvalidInput(format!(
            "LP shape: {} rows, {} right-hand sides, {} costs",
            lp.a.len(),
            lp.b.len(),
            n
        )));
    }
    let finite =
        lp.a.iter()
            .flatten()
            .chain(&lp.b)
            .chain(&lp.c)
            .all(|v| v.is_finite());
    if !finite {
        return Err(FloatError::NonFinite("LP data".into()));
    }
    Ok(())
}

/// Rows scaled to unit max-norm and flipped so that b ≥ 0, with one artificial column
/// per row (the identity) as the starting basis. O(m × n).
fn phase_one_tableau(lp: &StandardLp) -> Tableau {
    let m = lp.a.len();
    let n = lp.c.len();
    let rows =
        lp.a.iter()
            .zip(&lp.b)
            .enumerate()
            .map(|(i, (a, &b))| {
                let largest = a.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
                let mut factor = if largest > 0.0 { 1.0 / largest } else { 1.0 };
                if b < 0.0 {
                    factor = -factor;
                }
                let mut row: Vec<f64> = a.iter().map(|v| v * factor).collect();
                row.extend((0..m).map(|k| if k == i { 1.0 } else { 0.0 }));
                row.push(b * factor);
                row
            })
            .collect();
    Tableau {
        rows,
        basis: (n..n + m).collect(),
    }
}

/// Phase 1: minimize the sum of artificials. Returns `Ok(false)` when infeasible; on
/// success every artificial has left the basis or its row was dropped as redundant.
fn phase_one(t: &mut Tableau, n: usize, tols: &LpTols) -> Result<bool, PhaseEnd> {
    let width = t.rows.first().map_or(n + 1, |r| r.len());
    // Reduced costs of "sum of artificials" with the artificials basic: −Σ rows.
    let mut cost = vec![0.0; width];
    for row in &t.rows {
        for (c, v) in cost.iter_mut().zip(row).take(n) {
            *c -= v;
        }
        if let Some(last) = cost.last_mut() {
            *last -= row.last().copied().unwrap_or(0.0);
        }
    }
    match t.run(&mut cost, n, tols) {
        PhaseEnd::Optimal => {}
        // Phase 1 is bounded below by 0, so "unbounded" can only be a numerical failure.
        other => return Err(other),
    }
    let infeasibility: f64 = (0..t.rows.len())
        .filter(|&i| t.basis[i] >= n)
        .map(|i| t.rhs(i).abs())
        .sum();
    if infeasibility > tols.feasibility {
        return Ok(false);
    }
    drive_out_artificials(t, n, &mut cost, tols);
    Ok(true)
}

/// Pivots each artificial still basic (at level ≈ 0) onto a structural column of its
/// row, or drops the row when it has none (it is a combination of the other rows).
fn drive_out_artificials(t: &mut Tableau, n: usize, cost: &mut [f64], tols: &LpTols) {
    let mut i = 0;
    while i < t.rows.len() {
        if t.basis[i] < n {
            i += 1;
            continue;
        }
        let best = (0..n).max_by(|&a, &b| t.rows[i][a].abs().total_cmp(&t.rows[i][b].abs()));
        match best {
            Some(col) if t.rows[i][col].abs() > tols.pivot => {
                t.pivot(cost, i, col);
                i += 1;
            }
            _ => {
                t.rows.remove(i);
                t.basis.remove(i);
            }
        }
    }
}

fn tolerances(lp: &StandardLp, tol: &Tolerances) -> LpTols {
    let eps = tol.rel.max(f64::EPSILON);
    let c_max = lp.c.iter().fold(1.0_f64, |s, v| s.max(v.abs()));
    let b_sum: f64 =
        lp.a.iter()
            .zip(&lp.b)
            .map(|(a, b)| {
                let largest = a.iter().fold(0.0_f64, |s, v| s.max(v.abs()));
                if largest > 0.0 {
                    b.abs() / largest
                } else {
                    b.abs()
                }
            })
            .sum();
    LpTols {
        pivot: eps,
        cost: eps * c_max,
        feasibility: eps * b_sum.max(1.0),
        max_iterations: 1000 + 50 * (lp.a.len() + lp.c.len()),
    }
}

/// Is {x ≥ 0 : A x = b} nonempty? (Phase 1 only.) A stall counts as infeasible.
pub fn is_feasible(a: &[Vec<f64>], b: &[f64], tol: &Tolerances) -> Result<bool, FloatError> {
    let n = a.first().map_or(0, |r| r.len());
    let lp = StandardLp {
        a: a.to_vec(),
        b: b.to_vec(),
        c: vec![0.0; n],
    };
    Ok(matches!(minimize(&lp, tol)?, LpOutcome::Optimal { .. }))
}

/// minimize c·x subject to A x = b, x ≥ 0.
pub fn minimize(lp: &StandardLp, tol: &Tolerances) -> Result<LpOutcome, FloatError> {
    check_shape(lp)?;
    let n = lp.c.len();
    let tols = tolerances(lp, tol);
    let mut t = phase_one_tableau(lp);
    match phase_one(&mut t, n, &tols) {
        Ok(true) => {}
        Ok(false) => return Ok(LpOutcome::Infeasible),
        Err(_) => return Ok(LpOutcome::IterationLimit),
    }
    // Phase 2 reduced costs: c_j − Σ_i c_{B(i)} T_ij; last entry −objective.
    let width = t.rows.first().map_or(n + 1, |r| r.len());
    let mut cost = vec![0.0; width];
    cost[..n].copy_from_slice(&lp.c);
    for (row, &bv) in t.rows.iter().zip(&t.basis) {
        let cb = lp.c.get(bv).copied().unwrap_or(0.0);
        for (c, v) in cost.iter_mut().zip(row) {
            *c -= cb * v;
        }
    }
    match t.run(&mut cost, n, &tols) {
        PhaseEnd::Optimal => {}
        PhaseEnd::Unbounded => return Ok(LpOutcome::Unbounded),
        PhaseEnd::IterationLimit => return Ok(LpOutcome::IterationLimit),
    }
    let mut x = vec![0.0; n];
    for (i, &bv) in t.basis.iter().enumerate() {
        if bv < n {
            x[bv] = t.rhs(i).max(0.0);
        }
    }
    let value = x.iter().zip(&lp.c).map(|(x, c)| x * c).sum();
    Ok(LpOutcome::Optimal { x, value })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tol() -> Tolerances {
        Tolerances::default()
    }

    #[test]
    fn solves_a_small_lp() {
        // min −x0 − x1 s.t. x0 + 2 x1 + s0 = 4, 3 x0 + x1 + s1 = 6: optimum at (1.6, 1.2).
        let lp = StandardLp {
            a: vec![vec![1.0, 2.0, 1.0, 0.0], vec![3.0, 1.0, 0.0, 1.0]],
            b: vec![4.0, 6.0],
            c: vec![-1.0, -1.0, 0.0, 0.0],
        };
        let LpOutcome::Optimal { x, value } = minimize(&lp, &tol()).unwrap() else {
            panic!("expected an optimum");
        };
        assert!((x[0] - 1.6).abs() < 1e-12 && (x[1] - 1.2).abs() < 1e-12);
        assert!((value + 2.8).abs() < 1e-12);
    }

    #[test]
    fn detects_infeasible_and_unbounded() {
        // x0 + x1 = −1 with x ≥ 0 is empty.
        let empty = StandardLp {
            a: vec![vec![1.0, 1.0]],
            b: vec![-1.0],
            c: vec![0.0, 0.0],
        };
        assert_eq!(minimize(&empty, &tol()).unwrap(), LpOutcome::Infeasible);
        // min −x0 s.t. x0 − x1 = 1 is unbounded.
        let open = StandardLp {
            a: vec![vec![1.0, -1.0]],
            b: vec![1.0],
            c: vec![-1.0, 0.0],
        };
        assert_eq!(minimize(&open, &tol()).unwrap(), LpOutcome::Unbounded);
    }

    #[test]
    fn redundant_rows_are_dropped() {
        // The second row is twice the first; the third is zero.
        let lp = StandardLp {
            a: vec![vec![1.0, 1.0], vec![2.0, 2.0], vec![0.0, 0.0]],
            b: vec![1.0, 2.0, 0.0],
            c: vec![1.0, 2.0],
        };
        let LpOutcome::Optimal { x, value } = minimize(&lp, &tol()).unwrap() else {
            panic!("expected an optimum");
        };
        assert_eq!(x, vec![1.0, 0.0]);
        assert_eq!(value, 1.0);
    }

    #[test]
    fn malformed_problems_are_errors_not_panics() {
        let lp = StandardLp {
            a: vec![vec![1.0]],
            b: vec![],
            c: vec![1.0],
        };
        assert!(minimize(&lp, &tol()).is_err());
        let lp = StandardLp {
            a: vec![vec![f64::NAN]],
            b: vec![1.0],
            c: vec![1.0],
        };
        assert!(minimize(&lp, &tol()).is_err());
    }
}
