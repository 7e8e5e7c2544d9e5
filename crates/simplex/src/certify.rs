//! Certifying a guessed optimal vertex exactly, without pivoting.
//!
//! For a [`Problem`] whose variables are all free, an optimal vertex is fixed by the rows
//! tight there. Given a guess of those rows (from anywhere, typically an f64 solve),
//! [`Problem::certify`] decides exactly whether the guess yields an optimum:
//!
//! 1. choose n linearly independent rows: every equality row, then the guessed rows in the
//!    order given (exact elimination; dependent rows are skipped); fewer than n: no vertex;
//! 2. solve those rows as equalities for x (exact Gaussian elimination); x must satisfy every
//!    row of the problem (primal feasibility, exact);
//! 3. find multipliers y ≥ 0 (≤ 0 for ≤ rows, free for = rows) on the rows tight at x with
//!    Σ y_j a_j = c (c negated for a maximisation): first the square system of step 1's rows,
//!    and where its signs are wrong (a degenerate vertex: more tight rows than n), the exact
//!    phase 1 of [`crate::feasible_point`] over all tight rows.
//!
//! If all three succeed, x is optimal: y is feasible for the dual (max bᵀy s.t. Aᵀy = c,
//! signs as above), and c·x = Σ y_j a_j·x = Σ y_j b_j = bᵀy because y is zero off the tight
//! rows — weak duality then says no feasible point is better (docs/design.md, "Certified
//! optimal values"). Otherwise `None`: the guess was wrong, nothing is claimed, and the
//! caller solves the problem by the simplex. The value is exact either way; the guess only
//! decides how fast it is found.
//!
//! Cost: O(m·n²) field operations for step 1 (m = rows offered), O(n³) for each solve, O(m·n)
//! for the feasibility check; the phase-1 fallback is a simplex over n rows and the tight
//! columns only.

use crate::{feasible_point, OrderedField, Problem, Relation, Sense};

/// A certified optimal vertex.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certified<F> {
    pub x: Vec<F>,
    /// The objective at x, in the problem's own sense.
    pub value: F,
}

/// Rows reduced against each other: `rows[k]` has a nonzero at `pivots[k]` and zeros at the
/// earlier rows' pivots.
struct Echelon<F> {
    rows: Vec<Vec<F>>,
    pivots: Vec<usize>,
}

impl<F: OrderedField> Echelon<F> {
    /// Adds `row` if it is independent of the rows so far.
    fn offer(&mut self, mut row: Vec<F>) -> bool {
        for (r, &p) in self.rows.iter().zip(&self.pivots) {
            if !row[p].is_zero() {
                let f = row[p].clone() / &r[p];
                for (x, y) in row.iter_mut().zip(r) {
                    if !y.is_zero() {
                        *x = std::mem::replace(x, F::zero()).sub_mul(&f, y);
                    }
                }
            }
        }
        match row.iter().position(|x| !x.is_zero()) {
            Some(p) => {
                self.rows.push(row);
                self.pivots.push(p);
                true
            }
            None => false,
        }
    }
}

/// Solves the square system `m` x = `rhs` exactly (`None` if singular).
fn solve<F: OrderedField>(mut m: Vec<Vec<F>>, mut rhs: Vec<F>) -> Option<Vec<F>> {
    let n = rhs.len();
    for col in 0..n {
        let p = (col..n).find(|&r| !m[r][col].is_zero())?;
        m.swap(col, p);
        rhs.swap(col, p);
        for r in 0..n {
            if r == col || m[r][col].is_zero() {
                continue;
            }
            let f = m[r][col].clone() / &m[col][col];
            let (pivot_row, pivot_rhs) = (m[col].clone(), rhs[col].clone());
            for (x, y) in m[r].iter_mut().zip(&pivot_row) {
                if !y.is_zero() {
                    *x = std::mem::replace(x, F::zero()).sub_mul(&f, y);
                }
            }
            rhs[r] = std::mem::replace(&mut rhs[r], F::zero()).sub_mul(&f, &pivot_rhs);
        }
    }
    Some((0..n).map(|i| rhs[i].clone() / &m[i][i]).collect())
}

impl<F: OrderedField> Problem<F> {
    /// Row `j` as a dense coefficient vector.
    fn dense(&self, j: usize) -> Vec<F> {
        let mut a = vec![F::zero(); self.num_vars];
        for (i, v) in &self.rows[j].0 {
            a[*i] = std::mem::replace(&mut a[*i], F::zero()) + v;
        }
        a
    }

    /// Certifies the vertex where the rows `guess` (and every equality row) are tight as
    /// optimal, exactly (module docs); `None` when the guess does not give an optimum, or
    /// when some variable is not free.
    pub fn certify(&self, guess: &[usize]) -> Option<Certified<F>> {
        let n = self.num_vars;
        if self.free.iter().any(|f| !f) {
            return None;
        }
        let eq = (0..self.rows.len()).filter(|&j| self.rows[j].1 == Relation::Eq);
        let mut echelon = Echelon {
            rows: Vec::new(),
            pivots: Vec::new(),
        };
        let mut chosen = Vec::with_capacity(n);
        let mut m: Vec<Vec<F>> = Vec::with_capacity(n);
        for j in eq.chain(guess.iter().copied()) {
            if chosen.len() == n {
                break;
            }
            if chosen.contains(&j) || j >= self.rows.len() {
                continue;
            }
            let a = self.dense(j);
            if echelon.offer(a.clone()) {
                chosen.push(j);
                m.push(a);
            }
        }
        if chosen.len() < n {
            return None;
        }
        let x = solve(
            m.clone(),
            chosen.iter().map(|&j| self.rows[j].2.clone()).collect(),
        )?;
        // Primal feasibility, and the rows tight at x.
        let mut tight = Vec::new();
        for (j, (coeffs, rel, rhs)) in self.rows.iter().enumerate() {
            let lhs = coeffs
                .iter()
                .fold(F::zero(), |acc, (i, v)| acc + &(v.clone() * &x[*i]));
            let s = (lhs - rhs).sign();
            let ok = match rel {
                Relation::Eq => s.is_eq(),
                Relation::Ge => s.is_ge(),
                Relation::Le => s.is_le(),
            };
            if !ok {
                return None;
            }
            if s.is_eq() {
                tight.push(j);
            }
        }
        let mut c = vec![F::zero(); n];
        for (i, v) in &self.objective {
            let v = match self.sense {
                Sense::Minimize => v.clone(),
                Sense::Maximize => -v.clone(),
            };
            c[*i] = std::mem::replace(&mut c[*i], F::zero()) + &v;
        }
        // Multipliers on the chosen rows: mᵀ y = c.
        let mt: Vec<Vec<F>> = (0..n)
            .map(|i| m.iter().map(|row| row[i].clone()).collect())
            .collect();
        let signs_ok = |j: usize, y: &F| match self.rows[j].1 {
            Relation::Eq => true,
            Relation::Ge => !y.is_negative(),
            Relation::Le => !y.is_positive(),
        };
        let square = solve(mt, c.clone())?;
        let dual = chosen.iter().zip(&square).all(|(&j, y)| signs_ok(j, y))
            || (tight.len() > n && self.tight_multipliers(&tight, &c));
        let value = self
            .objective
            .iter()
            .fold(F::zero(), |acc, (i, v)| acc + &(v.clone() * &x[*i]));
        dual.then_some(Certified { x, value })
    }

    /// Whether some y (≥ 0 on ≥ rows, ≤ 0 on ≤ rows, free on = rows) over the rows `tight`
    /// has Σ y_j a_j = c: the exact phase 1 over n rows, one column per tight row (two for
    /// an equality row).
    fn tight_multipliers(&self, tight: &[usize], c: &[F]) -> bool {
        let mut cols: Vec<Vec<F>> = Vec::new();
        for &j in tight {
            let a = self.dense(j);
            match self.rows[j].1 {
                Relation::Ge => cols.push(a),
                Relation::Le => cols.push(a.into_iter().map(|x| -x).collect()),
                Relation::Eq => {
                    cols.push(a.iter().map(|x| -x.clone()).collect());
                    cols.push(a);
                }
            }
        }
        let rows: Vec<Vec<F>> = (0..self.num_vars)
            .map(|i| cols.iter().map(|col| col[i].clone()).collect())
            .collect();
        feasible_point(&rows, c).is_some()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Outcome;
    use polybound_exact::Rational;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }

    /// min t s.t. t ≥ x, t ≥ −x, x ≥ 1 (all free): optimum t = 1 at x = 1. The right guess
    /// certifies it; a wrong one (x ≥ 1 and t ≥ −x tight: x = 1, t = −1 infeasible) does not;
    /// too few rows do not.
    #[test]
    fn certifies_the_optimum_and_refuses_wrong_guesses() {
        let mut p = Problem::new(2);
        p.set_free(0);
        p.set_free(1);
        p.add_constraint(vec![(1, r(1)), (0, r(-1))], Relation::Ge, r(0));
        p.add_constraint(vec![(1, r(1)), (0, r(1))], Relation::Ge, r(0));
        p.add_constraint(vec![(0, r(1))], Relation::Ge, r(1));
        p.set_objective(Sense::Minimize, vec![(1, r(1))]);
        let c = p.certify(&[0, 2]).expect("the optimum");
        assert_eq!((c.x.clone(), c.value.clone()), (vec![r(1), r(1)], r(1)));
        assert_eq!(p.solve().solution().unwrap().value, c.value);
        assert!(p.certify(&[1, 2]).is_none());
        assert!(p.certify(&[2]).is_none());
    }

    /// A feasible vertex that is not optimal is refused: min t s.t. t ≥ x, t ≥ −x, x ≥ −5,
    /// x ≤ 5; the vertex x = 5, t = 5 is feasible, the optimum is t = 0.
    #[test]
    fn refuses_a_feasible_vertex_that_is_not_optimal() {
        let mut p = Problem::new(2);
        p.set_free(0);
        p.set_free(1);
        p.add_constraint(vec![(1, r(1)), (0, r(-1))], Relation::Ge, r(0));
        p.add_constraint(vec![(1, r(1)), (0, r(1))], Relation::Ge, r(0));
        p.add_constraint(vec![(0, r(1))], Relation::Le, r(5));
        p.set_objective(Sense::Minimize, vec![(1, r(1))]);
        assert!(p.certify(&[0, 2]).is_none());
        assert_eq!(p.certify(&[0, 1]).unwrap().value, r(0));
    }

    /// A degenerate optimum (three rows tight at a 2-D vertex) where the first two rows
    /// chosen give multipliers of the wrong sign: the phase-1 fallback over the tight rows
    /// still certifies it. min y s.t. y ≥ x, y ≥ −x, y ≥ 2x (tight at 0): choosing rows 0
    /// and 2 gives c = (0, 1) = y0·(−1, 1) + y2·(−2, 1), y0 = 2, y2 = −1 < 0.
    #[test]
    fn degenerate_vertex_certified_through_the_tight_rows() {
        let mut p = Problem::new(2);
        p.set_free(0);
        p.set_free(1);
        p.add_constraint(vec![(1, r(1)), (0, r(-1))], Relation::Ge, r(0));
        p.add_constraint(vec![(1, r(1)), (0, r(-2))], Relation::Ge, r(0));
        p.add_constraint(vec![(1, r(1)), (0, r(1))], Relation::Ge, r(0));
        p.set_objective(Sense::Minimize, vec![(1, r(1))]);
        let c = p
            .certify(&[0, 1])
            .expect("certified through the tight rows");
        assert_eq!(c.value, r(0));
        assert!(matches!(p.solve(), Outcome::Optimal(s) if s.value == r(0)));
    }

    /// Random small LPs (all variables free, ≥ rows, an equality): whenever a guess of
    /// tight rows certifies, its value is the simplex's optimum; and the simplex's own
    /// optimal tight rows always certify.
    #[test]
    fn certified_values_are_the_simplex_optimum() {
        let mut seed = 7u64;
        let mut next = |lo: i64, hi: i64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            lo + (seed % (hi - lo + 1) as u64) as i64
        };
        let mut certified = 0;
        for _ in 0..200 {
            let n = next(2, 4) as usize;
            let mut p = Problem::new(n);
            (0..n).for_each(|i| p.set_free(i));
            let m = next(n as i64 + 1, 8) as usize;
            for _ in 0..m {
                let coeffs = (0..n).map(|i| (i, r(next(-3, 3)))).collect();
                p.add_constraint(coeffs, Relation::Ge, r(next(-4, 1)));
            }
            p.add_constraint(
                (0..n).map(|i| (i, r(next(-1, 1)))).collect(),
                Relation::Eq,
                r(0),
            );
            p.set_objective(
                Sense::Minimize,
                (0..n).map(|i| (i, r(next(-2, 2)))).collect(),
            );
            let Outcome::Optimal(s) = p.solve() else {
                continue;
            };
            // The rows tight at the simplex's optimum, as a guess.
            let tight: Vec<usize> = (0..m)
                .filter(|&j| {
                    let (coeffs, _, rhs) = &p.rows[j];
                    let lhs = coeffs
                        .iter()
                        .fold(r(0), |a, (i, v)| a + &(v.clone() * &s.x[*i]));
                    lhs == *rhs
                })
                .collect();
            // With free variables split, the simplex's point need not be a vertex (a face of
            // optima): then the tight rows have rank < n and there is nothing to certify.
            let mut e = Echelon {
                rows: Vec::new(),
                pivots: Vec::new(),
            };
            let rank = tight
                .iter()
                .chain([&m])
                .filter(|&&j| e.offer(p.dense(j)))
                .count();
            if rank < n {
                assert!(p.certify(&tight).is_none());
                continue;
            }
            let c = p
                .certify(&tight)
                .expect("the tight rows of a vertex optimum certify");
            assert_eq!(c.value, s.value);
            certified += 1;
            for g in 0..m {
                if let Some(c) = p.certify(&[g, (g + 1) % m, (g + 2) % m, (g + 3) % m]) {
                    assert_eq!(c.value, s.value);
                }
            }
        }
        assert!(certified >= 60, "only {certified} bounded LPs");
    }
}
