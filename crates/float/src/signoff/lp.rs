//! Linear programs in general form (free or nonnegative variables, =, ≥, ≤ rows), lowered
//! to the crate's standard-form simplex ([`crate::simplex`]) for the stiffness witness and
//! the synthesis (the role `polybound_simplex::Problem` plays for the exact code).

use super::SignoffError;
use crate::simplex::{minimize, LpOutcome, StandardLp};
use crate::Tolerances;

#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Rel {
    Eq,
    Ge,
    Le,
}

/// One constraint: Σ coefficient·x_v (rel) rhs.
pub(super) type Row = (Vec<(usize, f64)>, Rel, f64);

/// minimize cost·x subject to rows, x_v free or ≥ 0.
pub(super) struct GeneralLp {
    free: Vec<bool>,
    rows: Vec<Row>,
    pub(super) cost: Vec<(usize, f64)>,
}

pub(super) enum GeneralOutcome {
    Optimal { x: Vec<f64>, value: f64 },
    Infeasible,
}

impl GeneralLp {
    pub(super) fn new(vars: usize, all_free: bool) -> Self {
        GeneralLp {
            free: vec![all_free; vars],
            rows: Vec::new(),
            cost: Vec::new(),
        }
    }

    pub(super) fn add(&mut self, row: Vec<(usize, f64)>, rel: Rel, rhs: f64) {
        self.rows.push((row, rel, rhs));
    }

    /// Free variables become x⁺ − x⁻, inequalities get a slack column. O(rows × columns).
    pub(super) fn solve(&self, tol: &Tolerances) -> Result<GeneralOutcome, SignoffError> {
        let mut pos = Vec::new();
        let mut neg = Vec::new();
        let mut n = 0;
        for &f in &self.free {
            pos.push(n);
            n += 1;
            neg.push(f.then(|| {
                n += 1;
                n - 1
            }));
        }
        let slack_cols: Vec<Option<usize>> = self
            .rows
            .iter()
            .map(|(_, rel, _)| {
                (*rel != Rel::Eq).then(|| {
                    n += 1;
                    n - 1
                })
            })
            .collect();
        let mut a = vec![vec![0.0; n]; self.rows.len()];
        let mut b = Vec::with_capacity(self.rows.len());
        for (r, ((row, rel, rhs), sc)) in self.rows.iter().zip(&slack_cols).enumerate() {
            for &(v, c) in row {
                a[r][pos[v]] += c;
                if let Some(m) = neg[v] {
                    a[r][m] -= c;
                }
            }
            if let Some(s) = sc {
                a[r][*s] = if *rel == Rel::Ge { -1.0 } else { 1.0 };
            }
            b.push(*rhs);
        }
        let mut c = vec![0.0; n];
        for &(v, w) in &self.cost {
            c[pos[v]] += w;
            if let Some(m) = neg[v] {
                c[m] -= w;
            }
        }
        let lp = StandardLp { a, b, c };
        match minimize(&lp, tol)? {
            LpOutcome::Optimal { x, value } => Ok(GeneralOutcome::Optimal {
                x: (0..self.free.len())
                    .map(|v| x[pos[v]] - neg[v].map_or(0.0, |m| x[m]) + 0.0)
                    .collect(),
                value: value + 0.0,
            }),
            LpOutcome::Infeasible => Ok(GeneralOutcome::Infeasible),
            LpOutcome::Unbounded => Err(SignoffError::Lp(
                "an LP that is bounded below was reported unbounded".into(),
            )),
            LpOutcome::IterationLimit => Err(SignoffError::Lp(
                "the iteration limit was reached (a floating-point stall)".into(),
            )),
        }
    }
}
