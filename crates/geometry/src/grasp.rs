//! The grasp matrix Ḡ (3 × 2k) in SPEC's conventions, its rank, kernel and −Ḡ†w.

use crate::linalg::{null_space, rank, solve_any, solve_square};
use polybound_exact::OrderedField;

/// Ḡ by columns: column 2i is ḡ for t_i, column 2i+1 for n_i, where the column of a
/// direction v at point p is (v_x, v_y, p × v) — the wrench of a unit α along v.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GraspMatrix<F> {
    pub columns: Vec<[F; 3]>,
}

/// A contact as the engine sees it: position and inward normal (any nonzero length).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PointContact<F> {
    pub position: [F; 2],
    pub normal: [F; 2],
}

impl<F: OrderedField> GraspMatrix<F> {
    pub fn new(contacts: &[PointContact<F>]) -> Self {
        let column = |p: &[F; 2], v: [F; 2]| -> [F; 3] {
            let tau = p[0].clone() * &v[1] - p[1].clone() * &v[0];
            let [vx, vy] = v;
            [vx, vy, tau]
        };
        let mut columns = Vec::with_capacity(2 * contacts.len());
        for c in contacts {
            let n = c.normal.clone();
            let t = [n[1].clone(), -n[0].clone()];
            columns.push(column(&c.position, t));
            columns.push(column(&c.position, n));
        }
        GraspMatrix { columns }
    }

    /// Number of coordinates, 2k.
    pub fn dim(&self) -> usize {
        self.columns.len()
    }

    /// The three rows of Ḡ.
    pub fn rows(&self) -> Vec<Vec<F>> {
        (0..3)
            .map(|r| self.columns.iter().map(|c| c[r].clone()).collect())
            .collect()
    }

    pub fn rank(&self) -> usize {
        rank(&self.rows())
    }

    /// Ḡ y.
    pub fn apply(&self, y: &[F]) -> [F; 3] {
        let mut out = [F::zero(), F::zero(), F::zero()];
        for (c, yj) in self.columns.iter().zip(y) {
            if !yj.is_zero() {
                for r in 0..3 {
                    out[r] = out[r].clone() + c[r].clone() * yj;
                }
            }
        }
        out
    }

    /// Columns of E: a basis of ker Ḡ (m = 2k − rank vectors).
    pub fn kernel_basis(&self) -> Vec<Vec<F>> {
        null_space(&self.rows(), self.dim())
    }

    /// Is w in the range of Ḡ (can the contacts balance it at all)?
    pub fn balances(&self, w: &[F; 3]) -> bool {
        let mut rows = self.rows();
        for (r, wr) in rows.iter_mut().zip(w) {
            r.push(wr.clone());
        }
        rank(&rows) == self.rank()
    }

    /// Ḡ diag(σ) Ḡᵀ (3×3).
    pub fn weighted_gram(&self, sigma: &[F]) -> Vec<Vec<F>> {
        let rows = self.rows();
        let entry = |a: usize, b: usize| {
            rows[a]
                .iter()
                .zip(&rows[b])
                .zip(sigma)
                .fold(F::zero(), |s, ((x, y), sg)| s + x.clone() * y * sg)
        };
        (0..3)
            .map(|a| (0..3).map(|b| entry(a, b)).collect())
            .collect()
    }

    /// −Ḡ†w: the least-norm y with Ḡ y = −w, i.e. y = Ḡᵀz with ḠḠᵀz = −w (z any solution
    /// when rank < 3; y is unique). `None` if w is not in the range of Ḡ.
    pub fn min_norm_solution(&self, w: &[F; 3]) -> Option<Vec<F>> {
        let gram = self.weighted_gram(&vec![F::one(); self.dim()]);
        let rhs: Vec<F> = w.iter().map(|x| -x.clone()).collect();
        let z = solve_square(&gram, &rhs).or_else(|| solve_any(&gram, &rhs, 3))?;
        let y: Vec<F> = self
            .columns
            .iter()
            .map(|c| c[0].clone() * &z[0] + c[1].clone() * &z[1] + c[2].clone() * &z[2])
            .collect();
        let back = self.apply(&y);
        (back.iter().zip(w).all(|(a, b)| (a.clone() + b).is_zero())).then_some(y)
    }
}
