//! The grasp matrix Ḡ (6 × 3k) of a three-dimensional grasp.
//!
//! Coordinates per contact i, in this order: t1_i, t2_i, n_i (indices 3i, 3i+1, 3i+2).
//! The column of a direction v at point p is (v, p × v) ∈ R⁶ — the wrench
//! (f_x, f_y, f_z, τ_x, τ_y, τ_z) of a unit α along v. A frictionless contact's tangential
//! columns are zero: its tangential force is identically 0 (tangential stiffness 0), its
//! tangential hyperplanes 0·q̇ = 0 give sign 0 in every tope, and no basis uses them.

use polybound_exact::OrderedField;
use polybound_geometry::linalg::rank;

/// A contact as the engine sees it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Contact<F> {
    pub position: [F; 3],
    /// Into the object, any nonzero length.
    pub normal: [F; 3],
    /// (t1, t2), orthogonal to the normal and to each other (not necessarily unit).
    pub tangents: [[F; 3]; 2],
    pub frictionless: bool,
}

/// Ḡ by columns, 3 per contact.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GraspMatrix<F> {
    pub columns: Vec<[F; 6]>,
    /// `false` for the tangential coordinates of frictionless contacts (zero columns).
    pub active: Vec<bool>,
}

fn cross<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> [F; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

/// The wrench of a unit α along v at p.
pub fn column<F: OrderedField>(p: &[F; 3], v: &[F; 3]) -> [F; 6] {
    let t = cross(p, v);
    let [a, b, c] = v.clone();
    let [d, e, f] = t;
    [a, b, c, d, e, f]
}

impl<F: OrderedField> GraspMatrix<F> {
    pub fn new(contacts: &[Contact<F>]) -> Self {
        let mut columns = Vec::with_capacity(3 * contacts.len());
        let mut active = Vec::with_capacity(3 * contacts.len());
        for c in contacts {
            for t in &c.tangents {
                if c.frictionless {
                    columns.push(std::array::from_fn(|_| F::zero()));
                } else {
                    columns.push(column(&c.position, t));
                }
                active.push(!c.frictionless);
            }
            columns.push(column(&c.position, &c.normal));
            active.push(true);
        }
        GraspMatrix { columns, active }
    }

    /// Number of coordinates, 3k.
    pub fn dim(&self) -> usize {
        self.columns.len()
    }

    /// Number of coordinates that can be nonzero (3k minus two per frictionless contact).
    pub fn active_dim(&self) -> usize {
        self.active.iter().filter(|a| **a).count()
    }

    /// The six rows of Ḡ.
    pub fn rows(&self) -> Vec<Vec<F>> {
        (0..6)
            .map(|r| self.columns.iter().map(|c| c[r].clone()).collect())
            .collect()
    }

    pub fn rank(&self) -> usize {
        rank(&self.rows())
    }

    /// Ḡ y.
    pub fn apply(&self, y: &[F]) -> [F; 6] {
        let mut out: [F; 6] = std::array::from_fn(|_| F::zero());
        for (c, yj) in self.columns.iter().zip(y) {
            if !yj.is_zero() {
                for r in 0..6 {
                    out[r] = out[r].clone() + c[r].clone() * yj;
                }
            }
        }
        out
    }

    /// Is w in the range of Ḡ (can the contacts balance it at all)?
    pub fn balances(&self, w: &[F; 6]) -> bool {
        let mut rows = self.rows();
        for (r, wr) in rows.iter_mut().zip(w) {
            r.push(wr.clone());
        }
        rank(&rows) == self.rank()
    }
}
