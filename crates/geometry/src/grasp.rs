//! The grasp matrix Ḡ (W × n) of a planar (W = 3) or spatial (W = 6) grasp: its rank,
//! kernel, balance test and −Ḡ†w.
//!
//! The column of a direction v at point p is the wrench of a unit α along v: (v_x, v_y,
//! p × v) in the plane, (v, p × v) ∈ R⁶ in space. Coordinates are interleaved per contact:
//! (t_i, n_i) planar with t = (n_y, −n_x); (u_i, v_i, n_i) spatial in the contact's frame.
//! A frictionless spatial contact's tangential coordinates are *inactive*: their columns are
//! zero and their force is identically 0 (tangential stiffness 0), so they are no
//! hyperplanes of the arrangement and no basis uses them.

use crate::linalg::{null_space, rank, row_reduce, solve_square};
use polybound_exact::OrderedField;

/// Ḡ by columns, with the coordinates that may be nonzero (`active`; all of a planar grasp).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GraspMatrix<F, const W: usize = 3> {
    pub columns: Vec<[F; W]>,
    pub active: Vec<bool>,
}

/// A planar contact: position and inward normal (any nonzero length).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PointContact<F> {
    pub position: [F; 2],
    pub normal: [F; 2],
}

/// A spatial contact: position, inward normal (any nonzero length) and its tangent frame
/// (u, v), orthogonal to the normal and to each other, not necessarily unit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpatialContact<F> {
    pub position: [F; 3],
    pub normal: [F; 3],
    pub tangents: [[F; 3]; 2],
    pub frictionless: bool,
}

fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

/// The wrench (v, p × v) of a unit α along v at p, in R⁶.
pub fn spatial_column<F: OrderedField>(p: &[F; 3], v: &[F; 3]) -> [F; 6] {
    let t = cross(p, v);
    let [a, b, c] = v.clone();
    let [d, e, f] = t;
    [a, b, c, d, e, f]
}

impl<F: OrderedField> GraspMatrix<F, 3> {
    /// Ḡ of a planar grasp: columns 2i (t_i) and 2i + 1 (n_i).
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
        GraspMatrix::from_columns(columns)
    }
}

impl<F: OrderedField> GraspMatrix<F, 6> {
    /// Ḡ of a spatial grasp: columns 3i (u_i), 3i + 1 (v_i), 3i + 2 (n_i); a frictionless
    /// contact's tangential columns are zero and inactive.
    pub fn spatial(contacts: &[SpatialContact<F>]) -> Self {
        let mut columns = Vec::with_capacity(3 * contacts.len());
        let mut active = Vec::with_capacity(3 * contacts.len());
        for c in contacts {
            for t in &c.tangents {
                if c.frictionless {
                    columns.push(std::array::from_fn(|_| F::zero()));
                } else {
                    columns.push(spatial_column(&c.position, t));
                }
                active.push(!c.frictionless);
            }
            columns.push(spatial_column(&c.position, &c.normal));
            active.push(true);
        }
        GraspMatrix { columns, active }
    }
}

impl<F: OrderedField, const W: usize> GraspMatrix<F, W> {
    /// Every coordinate active.
    pub fn from_columns(columns: Vec<[F; W]>) -> Self {
        let active = vec![true; columns.len()];
        GraspMatrix { columns, active }
    }

    /// Number of coordinates (2k planar, 3k spatial).
    pub fn dim(&self) -> usize {
        self.columns.len()
    }

    /// Number of coordinates that can be nonzero.
    pub fn active_dim(&self) -> usize {
        self.active.iter().filter(|a| **a).count()
    }

    /// The coordinates that are hyperplanes of the arrangement: active, with a nonzero
    /// column.
    pub fn hyperplanes(&self) -> Vec<usize> {
        (0..self.dim())
            .filter(|&j| self.active[j] && self.columns[j].iter().any(|x| !x.is_zero()))
            .collect()
    }

    /// The W rows of Ḡ.
    pub fn rows(&self) -> Vec<Vec<F>> {
        (0..W)
            .map(|r| self.columns.iter().map(|c| c[r].clone()).collect())
            .collect()
    }

    pub fn rank(&self) -> usize {
        rank(&self.rows())
    }

    /// Indices of rank(Ḡ) linearly independent rows (the first ones in order).
    pub fn independent_rows(&self) -> Vec<usize> {
        // Row-reduce Ḡᵀ (columns as rows): its pivot columns are independent rows of Ḡ.
        let mut t: Vec<Vec<F>> = self.columns.iter().map(|c| c.to_vec()).collect();
        row_reduce(&mut t)
    }

    /// Ḡ y.
    pub fn apply(&self, y: &[F]) -> [F; W] {
        let mut out: [F; W] = std::array::from_fn(|_| F::zero());
        for (c, yj) in self.columns.iter().zip(y) {
            if !yj.is_zero() {
                for r in 0..W {
                    out[r] = out[r].clone() + c[r].clone() * yj;
                }
            }
        }
        out
    }

    /// Columns of E: a basis of ker Ḡ (dim − rank vectors; inactive coordinates of a
    /// spatial grasp included, as free directions of zero columns).
    pub fn kernel_basis(&self) -> Vec<Vec<F>> {
        null_space(&self.rows(), self.dim())
    }

    /// Is w in the range of Ḡ (can the contacts balance it at all)?
    pub fn balances(&self, w: &[F; W]) -> bool {
        let mut rows = self.rows();
        for (r, wr) in rows.iter_mut().zip(w) {
            r.push(wr.clone());
        }
        rank(&rows) == self.rank()
    }

    /// Ḡ diag(σ) Ḡᵀ (W × W).
    pub fn weighted_gram(&self, sigma: &[F]) -> Vec<Vec<F>> {
        let rows = self.rows();
        let entry = |a: usize, b: usize| {
            rows[a]
                .iter()
                .zip(&rows[b])
                .zip(sigma)
                .fold(F::zero(), |s, ((x, y), sg)| s + x.clone() * y * sg)
        };
        (0..W)
            .map(|a| (0..W).map(|b| entry(a, b)).collect())
            .collect()
    }

    /// The unique response to a known diagonal stiffness (eq. 25): y = −Σ Ḡᵀ q̇ with
    /// Ḡ Σ Ḡᵀ q̇ = w, computed on r = rank(Ḡ) independent rows R: (Ḡ_R Σ Ḡ_Rᵀ) q = w_R,
    /// y = −Σ Ḡ_Rᵀ q. Ḡ_R Σ Ḡ_Rᵀ is positive definite (Ḡ_R has full row rank, Σ > 0 on
    /// the active coordinates), so q is unique; Ḡ_R y = −w_R, and the other rows of Ḡ are
    /// combinations of the rows R with the same combination of w's entries (w in the range
    /// of Ḡ), so Ḡ y = −w; and y = −Σ Ḡᵀ q̇ with q̇ = q on R: y ∈ U ∩ V = P ⊂ P̄.
    ///
    /// One σ per coordinate (inactive ones are ignored). `None` when some active σ_j ≤ 0,
    /// `sigma` has the wrong length, or w is not in the range of Ḡ. O(k) field operations.
    pub fn response(&self, sigma: &[F], w: &[F; W]) -> Option<Vec<F>> {
        let n = self.dim();
        if sigma.len() != n || (0..n).any(|j| self.active[j] && !sigma[j].is_positive()) {
            return None;
        }
        let rows = self.independent_rows();
        let weight = |j: usize| {
            if self.active[j] {
                sigma[j].clone()
            } else {
                F::zero()
            }
        };
        let m: Vec<Vec<F>> = rows
            .iter()
            .map(|&a| {
                rows.iter()
                    .map(|&b| {
                        (0..n).fold(F::zero(), |s, j| {
                            let (x, y) = (&self.columns[j][a], &self.columns[j][b]);
                            if x.is_zero() || y.is_zero() {
                                s
                            } else {
                                s + weight(j) * x * y
                            }
                        })
                    })
                    .collect()
            })
            .collect();
        let rhs: Vec<F> = rows.iter().map(|&a| w[a].clone()).collect();
        let q = if rows.is_empty() {
            Vec::new()
        } else {
            solve_square(&m, &rhs)?
        };
        let y: Vec<F> = (0..n)
            .map(|j| {
                let d = rows
                    .iter()
                    .zip(&q)
                    .fold(F::zero(), |s, (&a, qa)| s + self.columns[j][a].clone() * qa);
                -(weight(j) * &d)
            })
            .collect();
        let back = self.apply(&y);
        back.iter()
            .zip(w)
            .all(|(a, b)| (a.clone() + b).is_zero())
            .then_some(y)
    }

    /// −Ḡ†w, the least-norm solution of Ḡ y = −w: the response with Σ = identity (it lies
    /// in P̄, Lemma 3.3). `None` if w is not in the range of Ḡ.
    pub fn min_norm_solution(&self, w: &[F; W]) -> Option<Vec<F>> {
        self.response(&vec![F::one(); self.dim()], w)
    }
}
