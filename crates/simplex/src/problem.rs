//! The general form: a builder that converts to the standard form of
//! [`minimize_standard`] (a free variable's x⁻ column read as a negation, not stored).

use crate::{minimize, Col, OrderedField, Outcome, Solution};

/// The relation of a constraint row to its right-hand side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Relation {
    /// coeffs·x ≤ rhs
    Le,
    /// coeffs·x = rhs
    Eq,
    /// coeffs·x ≥ rhs
    Ge,
}

/// Direction of optimization.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Sense {
    Minimize,
    Maximize,
}

/// One row: sparse coefficients, relation, right-hand side.
type Constraint<F> = (Vec<(usize, F)>, Relation, F);

/// A linear program in general form, built row by row.
///
/// Variables are `0..num_vars`, nonnegative unless [`Problem::set_free`]. Coefficients are
/// sparse `(variable, value)` lists; a variable listed twice in one list has its values
/// added. Without [`Problem::set_objective`] the objective is 0 (a feasibility problem).
///
/// # Standard form used by [`Problem::solve`]
/// Columns `0..num_vars` are the variables (xᵢ⁺ for a free xᵢ); then one column xᵢ⁻ per free
/// variable, in increasing order of i (xᵢ = xᵢ⁺ − xᵢ⁻); then one slack per ≤ or ≥ row, in
/// row order (+s for ≤, −s for ≥). Rows are the constraints in the order added.
/// [`Solution::basis`] and [`Solution::rows`] of the result refer to this layout.
///
/// # Panics
/// The builder methods panic on a variable index ≥ `num_vars`.
#[derive(Clone, Debug)]
pub struct Problem<F> {
    pub(crate) num_vars: usize,
    pub(crate) free: Vec<bool>,
    pub(crate) rows: Vec<Constraint<F>>,
    pub(crate) sense: Sense,
    pub(crate) objective: Vec<(usize, F)>,
}

impl<F: OrderedField> Problem<F> {
    /// A problem in `num_vars` variables, all ≥ 0, no constraints, objective 0.
    pub fn new(num_vars: usize) -> Self {
        Problem {
            num_vars,
            free: vec![false; num_vars],
            rows: Vec::new(),
            sense: Sense::Minimize,
            objective: Vec::new(),
        }
    }

    pub fn num_vars(&self) -> usize {
        self.num_vars
    }

    /// The rows in the order added: coefficients, relation, right-hand side.
    pub fn rows(&self) -> impl Iterator<Item = (&[(usize, F)], Relation, &F)> {
        self.rows.iter().map(|(c, r, b)| (c.as_slice(), *r, b))
    }

    /// The objective's sense and coefficients.
    pub fn objective(&self) -> (Sense, &[(usize, F)]) {
        (self.sense, &self.objective)
    }

    /// Whether `var` is unrestricted in sign.
    pub fn is_free(&self, var: usize) -> bool {
        self.free[var]
    }

    /// Makes `var` unrestricted in sign.
    pub fn set_free(&mut self, var: usize) {
        self.check(var);
        self.free[var] = true;
    }

    /// Adds the row coeffs·x `rel` rhs.
    pub fn add_constraint(&mut self, coeffs: Vec<(usize, F)>, rel: Relation, rhs: F) {
        coeffs.iter().for_each(|(v, _)| self.check(*v));
        self.rows.push((coeffs, rel, rhs));
    }

    /// Sets (replaces) the objective.
    pub fn set_objective(&mut self, sense: Sense, coeffs: Vec<(usize, F)>) {
        coeffs.iter().for_each(|(v, _)| self.check(*v));
        self.sense = sense;
        self.objective = coeffs;
    }

    fn check(&self, var: usize) {
        assert!(
            var < self.num_vars,
            "polybound-simplex: variable {var} out of range (problem has {} variables)",
            self.num_vars
        );
    }

    /// Solves the problem. `x` is in the original variables and `value` in the original
    /// sense (the maximum, for [`Sense::Maximize`]).
    pub fn solve(&self) -> Outcome<F> {
        let nv = self.num_vars;
        let slacks = self
            .rows
            .iter()
            .filter(|(_, rel, _)| *rel != Relation::Eq)
            .count();
        // The standard-form columns: the variables, then xᵢ⁻ = −xᵢ⁺'s column per free
        // variable (read as a negation, not stored), then the slacks.
        let mut cols: Vec<Col> = (0..nv).map(|at| Col { at, neg: false }).collect();
        let mut neg_col = vec![None; nv];
        for i in 0..nv {
            if self.free[i] {
                neg_col[i] = Some(cols.len());
                cols.push(Col { at: i, neg: true });
            }
        }
        cols.extend((nv..nv + slacks).map(|at| Col { at, neg: false }));
        let stored = nv + slacks;

        // Adds coefficient v of variable i to a dense stored row.
        let put = |row: &mut Vec<F>, i: usize, v: &F| {
            row[i] = std::mem::replace(&mut row[i], F::zero()) + v;
        };

        let mut a = Vec::with_capacity(self.rows.len());
        let mut b = Vec::with_capacity(self.rows.len());
        let mut slack = nv;
        for (coeffs, rel, rhs) in &self.rows {
            let mut row = vec![F::zero(); stored];
            for (i, v) in coeffs {
                put(&mut row, *i, v);
            }
            match rel {
                Relation::Le => row[slack] = F::one(),
                Relation::Ge => row[slack] = -F::one(),
                Relation::Eq => {}
            }
            if *rel != Relation::Eq {
                slack += 1;
            }
            a.push(row);
            b.push(rhs.clone());
        }
        // Maximize c·x = −minimize (−c)·x.
        let mut c = vec![F::zero(); stored];
        for (i, v) in &self.objective {
            let v = match self.sense {
                Sense::Minimize => v.clone(),
                Sense::Maximize => -v.clone(),
            };
            put(&mut c, *i, &v);
        }

        match minimize(&a, &b, &c, cols) {
            Outcome::Optimal(s) => {
                let x = (0..nv)
                    .map(|i| match neg_col[i] {
                        Some(k) => s.x[i].clone() - &s.x[k],
                        None => s.x[i].clone(),
                    })
                    .collect();
                let value = match self.sense {
                    Sense::Minimize => s.value,
                    Sense::Maximize => -s.value,
                };
                Outcome::Optimal(Solution {
                    x,
                    value,
                    basis: s.basis,
                    rows: s.rows,
                })
            }
            Outcome::Infeasible => Outcome::Infeasible,
            Outcome::Unbounded => Outcome::Unbounded,
        }
    }
}
