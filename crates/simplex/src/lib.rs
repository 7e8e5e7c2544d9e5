//! An exact two-phase simplex method for polybound.
//!
//! Solves linear programs over any exact ordered field ([`OrderedField`]: the rationals, or a
//! real quadratic field Q(√d)) with no rounding anywhere, so "optimal", "infeasible" and
//! "unbounded" are proofs rather than estimates.
//!
//! * [`minimize_standard`] — minimize c·x subject to A x = b, x ≥ 0.
//! * [`feasible_point`] — phase 1 only: some x ≥ 0 with A x = b.
//! * [`Problem`] — a small builder for the general form (free variables, ≤ / = / ≥ rows,
//!   minimize or maximize), converted to standard form internally.
//! * [`Problem::certify`] — no pivoting: decides exactly whether a guessed set of tight
//!   rows gives an optimal vertex (primal and dual feasibility), so a fast inexact solve can
//!   propose and exact arithmetic dispose (`certify.rs`).
//!
//! # Method
//!
//! A dense tableau, two phases. Phase 1 flips the rows with bᵢ < 0, gives every row an
//! artificial variable (except rows that already own a slack-like column, which starts out
//! basic instead) and minimizes the sum of the artificials; a positive optimum means
//! infeasible. Artificials still basic (necessarily at value 0) are then pivoted out on any
//! nonzero entry of a real column, and a row with no such entry is a linear combination of
//! the other rows and is dropped as redundant. Phase 2 minimizes c·x from that basis.
//!
//! Pivoting follows **Bland's rule**: the entering column is the smallest index with a
//! negative reduced cost, and ratio-test ties are broken by the smallest index of the
//! leaving basic variable. With exact arithmetic a degenerate pivot (step length 0) is a real
//! event, not a rounding artefact, and polybound's LPs are highly degenerate; Bland's rule
//! is the simplest rule that provably never cycles. It may take more pivots than a
//! "steepest" rule, which is acceptable at our sizes (3 rows × a few hundred columns, or
//! ~100 rows in the general form).
//!
//! # Cost
//!
//! One pivot costs O(rows × columns) field operations (one elimination over the dense
//! tableau; zero entries are skipped). The number of pivots is finite but, as for every
//! simplex rule, not polynomially bounded in the worst case. The field operations are not
//! O(1): tableau entries are ratios of subdeterminants of A, so their bit length grows with
//! the number of rows, and with many dense rows the big-integer gcds dominate. The
//! elimination step is one fused `x − f·p` ([`OrderedField::sub_mul`]), which the rationals
//! compute with gcds of the operands instead of the products (`polybound_exact::ratio`).
//!
//! # Preconditions
//!
//! Dimensions must be consistent (`a.len() == b.len()`, every row of `a` as long as `c`,
//! variable indices below `num_vars`); a violation panics with a message saying which. Every
//! other input — zero rows, zero columns, redundant or contradictory rows, negative
//! right-hand sides — is handled without panicking. Values must all lie in one field (for
//! [`polybound_exact::Quadratic`]: one radicand).

mod certify;
mod problem;

pub use certify::Certified;
pub use polybound_exact::OrderedField;
pub use problem::{Problem, Relation, Sense};

/// The result of a linear program.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome<F> {
    /// No x satisfies the constraints.
    Infeasible,
    /// Feasible, and the objective decreases without bound (increases, for a maximization).
    Unbounded,
    /// An optimal basic solution.
    Optimal(Solution<F>),
}

impl<F> Outcome<F> {
    /// The solution, if the outcome is [`Outcome::Optimal`].
    pub fn solution(&self) -> Option<&Solution<F>> {
        match self {
            Outcome::Optimal(s) => Some(s),
            _ => None,
        }
    }
}

/// An optimal basic feasible solution.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Solution<F> {
    /// The optimal point.
    pub x: Vec<F>,
    /// The objective value at `x`.
    pub value: F,
    /// The basic column of each remaining (non-redundant) row; every coordinate of `x`
    /// outside `basis` is zero.
    pub basis: Vec<usize>,
    /// The constraint rows kept (increasing); the others were found to be linear
    /// combinations of these and dropped. `rows.len() == basis.len()` is the rank of A, and
    /// the square submatrix `A[rows][basis]` is nonsingular.
    pub rows: Vec<usize>,
}

/// Minimize c·x subject to A x = b, x ≥ 0.
///
/// `a` is dense and row-major: `a.len()` rows of `c.len()` columns. Rows may be redundant
/// and `b` may have negative entries.
///
/// # Panics
/// If `a.len() != b.len()` or a row of `a` does not have `c.len()` entries.
pub fn minimize_standard<F: OrderedField>(a: &[Vec<F>], b: &[F], c: &[F]) -> Outcome<F> {
    let n = c.len();
    check_dims(a, b, n);
    minimize(a, b, c, Col::identity(n))
}

/// [`minimize_standard`] over the standard-form columns `cols`, of which `a` and `c` hold
/// only the stored ones (a column that is the negation of another is read, not stored).
pub(crate) fn minimize<F: OrderedField>(
    a: &[Vec<F>],
    b: &[F],
    c: &[F],
    cols: Vec<Col>,
) -> Outcome<F> {
    let n = cols.len();
    let Some(mut t) = phase_one(a, b, cols) else {
        return Outcome::Infeasible;
    };
    // Phase 2 reduced costs from scratch for the current basis: z_j = c_j − Σ_i c_{B(i)} T_ij,
    // and z_rhs = −Σ_i c_{B(i)} T_i,rhs = −(objective value).
    let mut z: Vec<F> = c
        .iter()
        .cloned()
        .chain(std::iter::once(F::zero()))
        .collect();
    for (row, &bv) in t.t.iter().zip(&t.basis) {
        let cb = t.value(c, bv);
        if cb.is_zero() {
            continue;
        }
        for (zj, tij) in z.iter_mut().zip(row) {
            if !tij.is_zero() {
                *zj = take(zj).sub_mul(&cb, tij);
            }
        }
    }
    t.z = z;
    if t.run().is_err() {
        return Outcome::Unbounded;
    }
    let x = t.point(n);
    let value = -t.z[t.width()].clone();
    Outcome::Optimal(Solution {
        x,
        value,
        basis: t.basis,
        rows: t.kept_rows,
    })
}

/// Phase 1 only: some x ≥ 0 with A x = b (a basic one), or `None` if there is none.
///
/// The number of columns is taken from the rows of `a`; with no rows at all it is unknown,
/// and the answer is `Some(vec![])`.
///
/// # Panics
/// If `a.len() != b.len()` or the rows of `a` have different lengths.
pub fn feasible_point<F: OrderedField>(a: &[Vec<F>], b: &[F]) -> Option<Vec<F>> {
    let n = a.first().map_or(0, Vec::len);
    check_dims(a, b, n);
    phase_one(a, b, Col::identity(n)).map(|t| t.point(n))
}

fn check_dims<F>(a: &[Vec<F>], b: &[F], n: usize) {
    assert_eq!(
        a.len(),
        b.len(),
        "polybound-simplex: A has {} rows but b has {} entries",
        a.len(),
        b.len()
    );
    for (i, row) in a.iter().enumerate() {
        assert_eq!(
            row.len(),
            n,
            "polybound-simplex: row {i} of A has {} entries, expected {n}",
            row.len()
        );
    }
}

/// Moves a value out of a slot, leaving zero (lets us use the by-value operators without
/// cloning the left operand).
fn take<F: OrderedField>(v: &mut F) -> F {
    std::mem::replace(v, F::zero())
}

/// Where a standard-form column is stored: column `at` of the tableau, or its negation.
///
/// A free variable's column x⁻ is −(its column x⁺) in A, hence in every tableau (each is
/// B⁻¹ times a column of A, and B⁻¹ is linear), and so is its entry of every reduced-cost
/// row (c of x⁻ is −c of x⁺). So it is not stored: its entries are read as negations of
/// x⁺'s. The values, and so every choice of Bland's rule, are those of the tableau that
/// stores both, with less work on every row the free variables fill (5 % of the
/// instructions of the planar preload synthesis at 50 contacts).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Col {
    pub(crate) at: usize,
    pub(crate) neg: bool,
}

impl Col {
    /// Every column stored as itself.
    fn identity(n: usize) -> Vec<Col> {
        (0..n).map(|at| Col { at, neg: false }).collect()
    }
}

/// A dense simplex tableau in canonical form for `basis`.
#[derive(Clone, Debug)]
struct Tableau<F> {
    /// rows × (stored columns + 1), row-major; the last entry of each row is the right-hand
    /// side. Column `basis[i]` is the i-th unit vector.
    t: Vec<Vec<F>>,
    /// Reduced costs (stored columns + 1); the last entry is −(current objective value).
    z: Vec<F>,
    /// The basic column of each row (a standard-form column).
    basis: Vec<usize>,
    /// Original constraint rows still represented (filled in by phase 1).
    kept_rows: Vec<usize>,
    /// Where each standard-form column is stored.
    cols: Vec<Col>,
}

impl<F: OrderedField> Tableau<F> {
    /// The stored columns (the index of the right-hand side).
    fn width(&self) -> usize {
        self.z.len() - 1
    }

    /// Entry j (a standard-form column) of a tableau or reduced-cost row.
    fn value(&self, row: &[F], j: usize) -> F {
        let c = self.cols[j];
        if c.neg {
            -row[c.at].clone()
        } else {
            row[c.at].clone()
        }
    }

    /// The sign of entry j (a standard-form column) of a row.
    fn sign(&self, row: &[F], j: usize) -> std::cmp::Ordering {
        let c = self.cols[j];
        let s = row[c.at].sign();
        if c.neg {
            s.reverse()
        } else {
            s
        }
    }

    fn positive(&self, row: &[F], j: usize) -> bool {
        self.sign(row, j).is_gt()
    }

    fn negative(&self, row: &[F], j: usize) -> bool {
        self.sign(row, j).is_lt()
    }

    /// Pivots column `s` into the basis in row `r` (T_rs must be nonzero).
    fn pivot(&mut self, r: usize, s: usize) {
        let p = self.value(&self.t[r], s);
        debug_assert!(!p.is_zero(), "pivot on a zero entry");
        if p != F::one() {
            for v in self.t[r].iter_mut().filter(|v| !v.is_zero()) {
                *v = take(v).div_by(&p);
            }
        }
        // Only the nonzero entries of the pivot row change the other rows.
        let support: Vec<(usize, F)> = self.t[r]
            .iter()
            .enumerate()
            .filter(|(_, v)| !v.is_zero())
            .map(|(j, v)| (j, v.clone()))
            .collect();
        let col = self.cols[s];
        let eliminate = |row: &mut Vec<F>| {
            let f = if col.neg {
                -row[col.at].clone()
            } else {
                row[col.at].clone()
            };
            if f.is_zero() {
                return;
            }
            for (j, pv) in &support {
                row[*j] = take(&mut row[*j]).sub_mul(&f, pv);
            }
        };
        for (i, row) in self.t.iter_mut().enumerate() {
            if i != r {
                eliminate(row);
            }
        }
        eliminate(&mut self.z);
        self.basis[r] = s;
    }

    /// Bland's rule from the current (feasible) basis until optimal. `Err(s)` if column `s`
    /// has a negative reduced cost and no positive entry: the objective is unbounded below
    /// along the ray that raises x_s.
    fn run(&mut self) -> Result<(), usize> {
        while let Some((r, s)) = self.choose()? {
            self.pivot(r, s);
        }
        Ok(())
    }

    /// Bland's choice of the next pivot `(row, column)`; `Ok(None)` at an optimum, `Err(s)`
    /// if entering column `s` has no positive entry (unbounded).
    fn choose(&self) -> Result<Option<(usize, usize)>, usize> {
        let rhs = self.width();
        // Smallest-index entering column with a negative reduced cost.
        let Some(s) = (0..self.cols.len()).find(|&j| self.negative(&self.z, j)) else {
            return Ok(None);
        };
        // Ratio test over rows with a positive entry in column s; ties go to the smallest
        // basic variable index — the half of Bland's rule that is easy to forget; the
        // no-cycling proof needs both halves to use the same order of the variables.
        let mut leave: Option<(usize, F)> = None;
        for (i, row) in self.t.iter().enumerate() {
            if !self.positive(row, s) {
                continue;
            }
            let ratio = row[rhs].clone().div_by(&self.value(row, s));
            let better = match &leave {
                None => true,
                Some((k, best)) => match ratio.cmp(best) {
                    std::cmp::Ordering::Less => true,
                    std::cmp::Ordering::Equal => self.basis[i] < self.basis[*k],
                    std::cmp::Ordering::Greater => false,
                },
            };
            if better {
                leave = Some((i, ratio));
            }
        }
        match leave {
            Some((r, _)) => Ok(Some((r, s))),
            None => Err(s),
        }
    }

    /// The basic solution, in the first `n` columns.
    fn point(&self, n: usize) -> Vec<F> {
        let rhs = self.width();
        let mut x = vec![F::zero(); n];
        for (row, &bv) in self.t.iter().zip(&self.basis) {
            if bv < n {
                x[bv] = row[rhs].clone();
            }
        }
        x
    }
}

/// Phase 1. Returns a feasible tableau over the real columns `cols` (redundant rows dropped,
/// `z` left for the caller to set), or `None` if infeasible. `a` holds the stored columns.
///
/// Artificial variables are not stored as columns: the artificial of original row k has
/// index n + k and appears only in `basis`. Once one leaves the basis it is not allowed back,
/// so its column is never needed. That is sound: fixing a nonbasic artificial at 0 keeps
/// the current basis feasible and keeps the phase-1 optimum 0 when the LP is feasible, and
/// Bland's rule cannot cycle between the finitely many such removals.
fn phase_one<F: OrderedField>(a: &[Vec<F>], b: &[F], cols: Vec<Col>) -> Option<Tableau<F>> {
    let m = a.len();
    let n = cols.len();
    let width = cols.iter().map(|c| c.at + 1).max().unwrap_or(0);
    // Rows with bᵢ < 0 are negated so that x = 0 with artificials |b| is feasible.
    let t: Vec<Vec<F>> = a
        .iter()
        .zip(b)
        .map(|(row, bi)| {
            let flip = bi.is_negative();
            row.iter()
                .chain([bi])
                .map(|v| if flip { -v.clone() } else { v.clone() })
                .collect()
        })
        .collect();
    // Crash basis: a column whose only nonzero is positive and in row i (a slack, typically)
    // can be basic in row i from the start, after scaling the row: its value bᵢ/a_ij ≥ 0.
    // Rows without one get an artificial. For the general form (≤ rows with b ≥ 0) this
    // skips phase 1 entirely instead of spending a pivot per row on it.
    let mut tab = Tableau {
        t,
        z: Vec::new(),
        basis: (n..n + m).collect(),
        kept_rows: (0..m).collect(),
        cols,
    };
    for j in 0..n {
        let at = tab.cols[j].at;
        let mut nz = (0..m).filter(|&i| !tab.t[i][at].is_zero());
        if let (Some(i), None) = (nz.next(), nz.next()) {
            if tab.basis[i] >= n && tab.positive(&tab.t[i], j) {
                let p = tab.value(&tab.t[i], j);
                for v in tab.t[i].iter_mut().filter(|v| !v.is_zero()) {
                    *v = take(v).div_by(&p);
                }
                tab.basis[i] = j;
            }
        }
    }
    // Phase 1 objective: minimize the sum of the artificials. Its reduced costs at this
    // basis: z_j = −Σ_{artificial rows} T_ij for a real column j, z_rhs = −Σ_{artificial rows} bᵢ.
    let mut z = vec![F::zero(); width + 1];
    for (row, &bv) in tab.t.iter().zip(&tab.basis) {
        if bv < n {
            continue;
        }
        for (zj, v) in z.iter_mut().zip(row) {
            if !v.is_zero() {
                *zj = take(zj) - v;
            }
        }
    }
    tab.z = z;
    // The phase-1 objective is bounded below by 0, so "unbounded" cannot happen here.
    if tab.run().is_err() {
        unreachable!("phase 1 of the simplex is bounded below by zero");
    }
    if tab.z[width].is_negative() {
        return None; // the minimum of Σ artificials is positive
    }
    // Drive the artificials (all at value 0 now) out of the basis. Pivoting on any nonzero
    // real entry is allowed — even a negative one — because the row's right-hand side is 0,
    // so the pivot moves no basic value. An artificial never re-enters, so one still basic
    // sits in its own row k. If row k's real part is all zero, it is y·[A | b] = 0 for the
    // row y of B⁻¹, which has y_k = 1 and y = 0 on every other basic artificial: original
    // row k is a combination of the kept rows. Drop it.
    let redundant: Vec<bool> = (0..m)
        .map(|r| {
            if tab.basis[r] < n {
                return false;
            }
            debug_assert_eq!(tab.basis[r], n + r);
            match (0..n).find(|&j| !tab.t[r][tab.cols[j].at].is_zero()) {
                Some(j) => {
                    tab.pivot(r, j);
                    false
                }
                None => true,
            }
        })
        .collect();
    let mut keep = redundant.iter().map(|d| !d);
    tab.t.retain(|_| keep.next().unwrap_or(true));
    let mut keep = redundant.iter().map(|d| !d);
    tab.basis.retain(|_| keep.next().unwrap_or(true));
    tab.kept_rows = (0..m).filter(|&k| !redundant[k]).collect();
    tab.z = vec![F::zero(); width + 1];
    Some(tab)
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn q(n: i64, d: i64) -> Rational {
        Rational::new(n.into(), d.into())
    }

    /// Parses exact fractions like "-1/25" (test data only).
    fn v(xs: &[&str]) -> Vec<Rational> {
        xs.iter().map(|x| x.parse().expect("fraction")).collect()
    }

    /// Beale's example in tableau form at the slack basis {x1, x2, x3} (columns 0, 1, 2).
    fn beale() -> (Vec<Vec<Rational>>, Vec<Rational>, Vec<Rational>) {
        let a = vec![
            v(&["1", "0", "0", "1/4", "-60", "-1/25", "9"]),
            v(&["0", "1", "0", "1/2", "-90", "-1/50", "3"]),
            v(&["0", "0", "1", "0", "0", "1", "0"]),
        ];
        let b = v(&["0", "0", "1"]);
        let c = v(&["0", "0", "0", "-3/4", "150", "-1/50", "6"]);
        (a, b, c)
    }

    /// Both halves of Bland's rule, on a tableau where the textbook choices differ:
    /// column 1 has the most negative reduced cost but column 0 is the smallest negative
    /// index; rows 0 and 1 tie in the ratio test (0/1 = 0/2) and row 1 holds the smaller
    /// basic variable (x2 < x3), so row 1 leaves although row 0 comes first.
    #[test]
    fn bland_choices() {
        let i = |v: i64| q(v, 1);
        let t = vec![
            vec![i(1), i(1), i(0), i(1), i(0)],
            vec![i(2), i(1), i(1), i(0), i(0)],
        ];
        let z = vec![i(-1), i(-5), i(0), i(0), i(0)];
        let tab = Tableau {
            t,
            z,
            basis: vec![3, 2],
            kept_rows: vec![0, 1],
            cols: Col::identity(4),
        };
        assert_eq!(tab.choose(), Ok(Some((1, 0))));
        // A negative reduced cost over a column with no positive entry: unbounded.
        let t = vec![vec![i(-1), i(1), i(0)]];
        let tab = Tableau {
            t,
            z: vec![i(-1), i(0), i(0)],
            basis: vec![1],
            kept_rows: vec![0],
            cols: Col::identity(2),
        };
        assert_eq!(tab.choose(), Err(0));
        let tab = Tableau {
            z: vec![i(0), i(0), i(0)],
            ..tab
        };
        assert_eq!(tab.choose(), Ok(None));
    }

    /// The premise of the Beale regression test: under the textbook rule (most negative
    /// reduced cost enters; ratio ties go to the topmost row) this LP really cycles — after
    /// six degenerate pivots the slack basis {x1, x2, x3} is back and the objective has not
    /// moved. If this failed, the Beale test below would prove nothing about cycling.
    #[test]
    fn beale_cycles_under_dantzig_rule() {
        let (a, b, c) = beale();
        let t = a
            .iter()
            .zip(&b)
            .map(|(r, bi)| r.iter().cloned().chain([bi.clone()]).collect())
            .collect();
        let z = c.iter().cloned().chain([q(0, 1)]).collect();
        let mut tab = Tableau {
            t,
            z,
            basis: vec![0, 1, 2],
            kept_rows: vec![0, 1, 2],
            cols: Col::identity(7),
        };
        let rhs = tab.width();
        let mut seen = vec![tab.basis.clone()];
        for _ in 0..6 {
            let s = (0..rhs)
                .filter(|&j| tab.z[j].is_negative())
                .min_by(|&i, &j| tab.z[i].cmp(&tab.z[j]).then(i.cmp(&j)));
            let s = s.expect("not optimal yet");
            let r = (0..tab.t.len())
                .filter(|&i| tab.t[i][s].is_positive())
                .min_by(|&i, &k| {
                    (tab.t[i][rhs].clone() / &tab.t[i][s])
                        .cmp(&(tab.t[k][rhs].clone() / &tab.t[k][s]))
                        .then(i.cmp(&k))
                })
                .expect("bounded");
            tab.pivot(r, s);
            assert_eq!(
                tab.z[rhs],
                q(0, 1),
                "every pivot of the cycle is degenerate"
            );
            seen.push(tab.basis.clone());
        }
        let sorted = |v: &Vec<usize>| {
            let mut v = v.clone();
            v.sort();
            v
        };
        assert_eq!(sorted(&seen[6]), vec![0, 1, 2], "bases visited: {seen:?}");
        assert!(seen[1..6].iter().all(|bs| sorted(bs) != vec![0, 1, 2]));
    }

    /// Bland's rule on the same LP terminates at the optimum −1/20.
    ///
    /// Derivation. Primal: x* = (3/100, 0, 0, 1/25, 0, 1, 0) satisfies the rows (row 1:
    /// 3/100 + 1/100 − 4/100 = 0; row 2: 1/50 − 1/50 = 0; row 3: 0 + 1 = 1) with value
    /// −3/4·1/25 − 1/50 = −1/20. Dual: y = (0, −3/2, −1/20) has Aᵀy ≤ c (column by column:
    /// 0 ≤ 0, −3/2 ≤ 0, −1/20 ≤ 0, −3/4 ≤ −3/4, 135 ≤ 150, 3/100 − 1/20 = −1/50 ≤ −1/50,
    /// −9/2 ≤ 6) and b·y = −1/20, so −1/20 is optimal by weak duality. The reduced costs
    /// c − Aᵀy are strictly positive off {x1, x4, x6}, so x* is the unique optimum.
    /// (x1, x2, x3 are unit columns with b ≥ 0, so the crash basis starts phase 2 exactly at
    /// the basis the textbook rule cycles from.)
    #[test]
    fn beale_terminates_with_bland() {
        let (a, b, c) = beale();
        let y = [q(0, 1), q(-3, 2), q(-1, 20)];
        for j in 0..7 {
            let aty = (0..3).fold(q(0, 1), |acc, i| acc + &a[i][j] * &y[i]);
            assert!(aty <= c[j], "dual certificate, column {j}");
        }
        let Outcome::Optimal(s) = minimize_standard(&a, &b, &c) else {
            panic!("Beale's LP is bounded and feasible")
        };
        assert_eq!(s.value, q(-1, 20));
        assert_eq!(s.x, v(&["3/100", "0", "0", "1/25", "0", "1", "0"]));
    }
}
