//! The exact optimal value of a linear program, found fast: an f64 solve proposes the rows
//! tight at the optimum and exact arithmetic certifies them (`polybound_simplex::Problem::
//! certify`: primal feasibility and dual multipliers of the right signs, exactly), else the
//! exact simplex solves it (docs/design.md, "Certified optimal values").
//!
//! f64 decides nothing here: a wrong or failed guess costs only the fallback, so the value
//! is exact whatever the rounding did. The guess is the f64 simplex's optimum x̃
//! (`polybound_float::simplex`, standard form with free variables split); the rows
//! offered, in increasing order of relative slack |a·x̃ − b| / (|a|∞|x̃|∞ + |b|), are those
//! with relative slack below [`TIGHT`].
//!
//! Used where only the optimal *value* matters (layout design ranks layouts by it): where
//! the optimum is not unique the certified point may differ from the one the simplex
//! reaches, the value never does.

use polybound_exact::OrderedField;
use polybound_float::simplex::{minimize, LpOutcome, StandardLp};
use polybound_float::Tolerances;
use polybound_kernel::prepare::field_interval;
use polybound_simplex::{Outcome, Problem, Relation, Sense};

/// Relative slack below which a row is offered as tight.
pub const TIGHT: f64 = 1e-7;

/// How the value was found.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Found {
    /// The f64 guess, certified exactly.
    Certified,
    /// The exact simplex (the guess failed or there was none).
    Simplex,
}

/// The exact optimal value (`None`: infeasible or unbounded) and how it was found.
///
/// Infeasibility is certified the same way: the elastic problem (min e ≥ 0 with every
/// inequality row relaxed by e) is feasible and bounded, and a certified optimum e* > 0
/// proves that no point meets the rows (e = 0 would be feasible otherwise).
pub fn optimal_value<F: OrderedField>(p: &Problem<F>) -> (Option<F>, Found) {
    match guess(p) {
        Some(Guess::Optimal(rows)) => {
            if let Some(c) = p.certify(&rows) {
                return (Some(c.value), Found::Certified);
            }
        }
        Some(Guess::Infeasible) => {
            let e = elastic(p);
            if let Some(Guess::Optimal(rows)) = guess(&e) {
                if e.certify(&rows).is_some_and(|c| c.value.is_positive()) {
                    return (None, Found::Certified);
                }
            }
        }
        None => {}
    }
    let v = match p.solve() {
        Outcome::Optimal(s) => Some(s.value),
        _ => None,
    };
    (v, Found::Simplex)
}

/// `p` with one more free variable e (the last): every ≥ row gains +e, every ≤ row −e,
/// and e ≥ 0; minimise e.
fn elastic<F: OrderedField>(p: &Problem<F>) -> Problem<F> {
    let n = p.num_vars();
    let mut e = Problem::new(n + 1);
    (0..=n).for_each(|i| e.set_free(i));
    for (coeffs, rel, rhs) in p.rows() {
        let mut c = coeffs.to_vec();
        match rel {
            Relation::Ge => c.push((n, F::one())),
            Relation::Le => c.push((n, -F::one())),
            Relation::Eq => {}
        }
        e.add_constraint(c, rel, rhs.clone());
    }
    e.add_constraint(vec![(n, F::one())], Relation::Ge, F::zero());
    e.set_objective(Sense::Minimize, vec![(n, F::one())]);
    e
}

/// What the f64 solve found.
enum Guess {
    /// The rows tight at its optimum, tightest first.
    Optimal(Vec<usize>),
    Infeasible,
}

fn approx<F: OrderedField>(x: &F) -> f64 {
    let i = field_interval(x);
    0.5 * i.lo + 0.5 * i.hi
}

/// A row in f64: coefficients, relation, right-hand side.
type Row = (Vec<(usize, f64)>, Relation, f64);

/// The rows the f64 optimum finds tight, tightest first, or that it finds none feasible;
/// `None` when the f64 solve fails otherwise (or a variable is not free).
fn guess<F: OrderedField>(p: &Problem<F>) -> Option<Guess> {
    let n = p.num_vars();
    if (0..n).any(|i| !p.is_free(i)) {
        return None;
    }
    let rows: Vec<Row> = p
        .rows()
        .map(|(c, r, b)| {
            (
                c.iter().map(|(i, v)| (*i, approx(v))).collect(),
                r,
                approx(b),
            )
        })
        .collect();
    let slacks = rows.iter().filter(|r| r.1 != Relation::Eq).count();
    // Columns: x⁺ (0..n), x⁻ (n..2n), one slack per inequality row.
    let width = 2 * n + slacks;
    let mut a = Vec::with_capacity(rows.len());
    let mut b = Vec::with_capacity(rows.len());
    let mut s = 2 * n;
    for (coeffs, rel, rhs) in &rows {
        let mut row = vec![0.0; width];
        for &(i, v) in coeffs {
            row[i] += v;
            row[n + i] -= v;
        }
        match rel {
            Relation::Ge => row[s] = -1.0,
            Relation::Le => row[s] = 1.0,
            Relation::Eq => {}
        }
        if *rel != Relation::Eq {
            s += 1;
        }
        a.push(row);
        b.push(*rhs);
    }
    let (sense, objective) = p.objective();
    let mut c = vec![0.0; width];
    for (i, v) in objective {
        let v = match sense {
            Sense::Minimize => approx(v),
            Sense::Maximize => -approx(v),
        };
        c[*i] += v;
        c[n + i] -= v;
    }
    let x = match minimize(&StandardLp { a, b, c }, &Tolerances::default()) {
        Ok(LpOutcome::Optimal { x, .. }) => x,
        Ok(LpOutcome::Infeasible) => return Some(Guess::Infeasible),
        // unbounded, a stall or bad data: no guess
        _ => return None,
    };
    let xs: Vec<f64> = (0..n).map(|i| x[i] - x[n + i]).collect();
    let scale = xs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut tight: Vec<(f64, usize)> = rows
        .iter()
        .enumerate()
        .filter(|(_, r)| r.1 != Relation::Eq)
        .filter_map(|(j, (coeffs, _, rhs))| {
            let lhs: f64 = coeffs.iter().map(|&(i, v)| v * xs[i]).sum();
            let norm = coeffs.iter().fold(0.0f64, |m, (_, v)| m.max(v.abs()));
            let rel = (lhs - rhs).abs() / (norm * scale + rhs.abs()).max(f64::MIN_POSITIVE);
            (rel <= TIGHT).then_some((rel, j))
        })
        .collect();
    tight.sort_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    Some(Guess::Optimal(tight.into_iter().map(|(_, j)| j).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn q(p: i64, d: i64) -> Rational {
        Rational::new(p.into(), d.into())
    }

    /// Random LPs with free variables and fractional data, bounded, unbounded and infeasible:
    /// the value found is the exact simplex's in every case (`None` for no optimum), and the
    /// f64 guess certifies most optima and most infeasibilities.
    #[test]
    fn values_equal_the_simplex_and_the_guess_usually_certifies() {
        let mut seed = 3u64;
        let mut next = |lo: i64, hi: i64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (seed % (hi - lo + 1) as u64) as i64
        };
        let (mut optimal, mut certified, mut infeasible, mut refuted) = (0, 0, 0, 0);
        for _ in 0..150 {
            let n = next(2, 6) as usize;
            let mut p = Problem::new(n);
            (0..n).for_each(|i| p.set_free(i));
            for _ in 0..next(n as i64 + 2, 14) {
                let coeffs = (0..n).map(|i| (i, q(next(-9, 9), next(1, 7)))).collect();
                p.add_constraint(coeffs, Relation::Ge, q(next(-20, 3), next(1, 5)));
            }
            p.set_objective(
                Sense::Minimize,
                (0..n).map(|i| (i, q(next(-3, 3), 1))).collect(),
            );
            let outcome = p.solve();
            let exact = outcome.solution().map(|s| s.value.clone());
            let (v, found) = optimal_value(&p);
            assert_eq!(v, exact);
            match outcome {
                Outcome::Optimal(_) => {
                    optimal += 1;
                    certified += (found == Found::Certified) as usize;
                }
                Outcome::Infeasible => {
                    infeasible += 1;
                    refuted += (found == Found::Certified) as usize;
                }
                Outcome::Unbounded => {}
            }
        }
        assert!(optimal >= 30, "only {optimal} bounded LPs");
        assert!(
            certified * 10 >= optimal * 8,
            "{certified} of {optimal} certified"
        );
        assert!(infeasible >= 10, "only {infeasible} infeasible LPs");
        assert!(
            refuted * 10 >= infeasible * 8,
            "{refuted} of {infeasible} refuted"
        );
    }
}
