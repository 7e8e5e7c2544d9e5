//! Pieces by linear programming, as in the paper's Appendix C: the cross-check route.
//!
//! Per tope X, with x_j = X_j y_j ≥ 0 on the coordinates where X_j ≠ 0: U ∩ K̄_X ≠ ∅ iff the
//! W-row standard-form LP {Σ_j X_j ḡ_j x_j = −w, x ≥ 0} is feasible (docs/math.md fact 2;
//! ASK(U, X) of the paper). A coordinate vanishes on a face iff max x_j = 0 there (bounded:
//! U ∩ K̄_X is bounded, see [`crate::bound`]). Faces are visited by a descent: from a face
//! with zero set Z, add y_j = 0 for each j ∉ Z; the nonempty results of dimension one less
//! are its facets; 0-dimensional faces are the vertices, solved for on their support.
//! Nothing here uses basic solutions.
//!
//! Cost: per face O(n) LPs of W rows and ≤ n columns (n active coordinates), per tope one
//! visit of every face of its piece: exponential in the piece's dimension in the worst
//! case — a reference, not the default.

use crate::bound::{affine_hull_dimension, TopePiece};
use crate::grasp::GraspMatrix;
use crate::linalg::solve_any;
use crate::signs::SignVector;
use polybound_exact::OrderedField;
use polybound_simplex::{feasible_point, minimize_standard, Outcome};
use std::collections::{BTreeSet, HashSet};

pub(crate) fn tope_pieces<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
    topes: &[SignVector],
) -> Vec<(SignVector, TopePiece<F>)> {
    let mut out = Vec::new();
    for x in topes {
        let Some(relint) = face_signs(g, w, x, x) else {
            continue;
        };
        let dimension = affine_hull_dimension(g, &relint);
        let mut walk = FaceWalk {
            g,
            w,
            x,
            seen: HashSet::new(),
            vertices: BTreeSet::new(),
        };
        walk.visit(&relint, dimension);
        let facets = if dimension == 0 {
            Vec::new()
        } else {
            (0..g.dim())
                .filter(|&j| relint.0[j] != 0)
                .filter(|&j| {
                    let mut z = relint.clone();
                    z.0[j] = 0;
                    face_signs(g, w, x, &z)
                        .is_some_and(|s| affine_hull_dimension(g, &s) + 1 == dimension)
                })
                .collect()
        };
        out.push((
            x.clone(),
            TopePiece {
                signs: relint,
                dimension,
                facets,
                vertices: walk.vertices.into_iter().collect(),
            },
        ));
    }
    out
}

/// Within tope `x`, the face where y_j = 0 for every j with `allowed_j == 0`: its
/// relative-interior sign vector, or `None` if it is empty.
pub(crate) fn face_signs<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
    x: &SignVector,
    allowed: &SignVector,
) -> Option<SignVector> {
    let free: Vec<usize> = (0..g.dim()).filter(|&j| allowed.0[j] != 0).collect();
    let a: Vec<Vec<F>> = (0..W)
        .map(|r| {
            free.iter()
                .map(|&j| F::from_i64(x.0[j] as i64) * &g.columns[j][r])
                .collect()
        })
        .collect();
    let b: Vec<F> = w.iter().map(|v| -v.clone()).collect();
    let start = if free.is_empty() {
        // No columns: feasible iff w = 0.
        if b.iter().all(|v| v.is_zero()) {
            Vec::new()
        } else {
            return None;
        }
    } else {
        feasible_point(&a, &b)?
    };
    let mut positive: Vec<bool> = start.iter().map(|v| v.is_positive()).collect();
    for idx in 0..free.len() {
        if positive[idx] {
            continue;
        }
        let mut c = vec![F::zero(); free.len()];
        c[idx] = -F::one(); // maximise x_idx
        if let Outcome::Optimal(s) = minimize_standard(&a, &b, &c) {
            for (p, v) in positive.iter_mut().zip(&s.x) {
                *p |= v.is_positive();
            }
        }
    }
    let mut signs = vec![0i8; g.dim()];
    for (idx, &j) in free.iter().enumerate() {
        if positive[idx] {
            signs[j] = x.0[j];
        }
    }
    Some(SignVector(signs))
}

struct FaceWalk<'a, F, const W: usize> {
    g: &'a GraspMatrix<F, W>,
    w: &'a [F; W],
    x: &'a SignVector,
    seen: HashSet<SignVector>,
    vertices: BTreeSet<Vec<F>>,
}

impl<F: OrderedField, const W: usize> FaceWalk<'_, F, W> {
    fn visit(&mut self, face: &SignVector, dim: usize) {
        if !self.seen.insert(face.clone()) {
            return;
        }
        if dim == 0 {
            self.vertices.insert(self.point(face));
            return;
        }
        for j in 0..face.len() {
            if face.0[j] == 0 {
                continue;
            }
            let mut z = face.clone();
            z.0[j] = 0;
            if let Some(sub) = face_signs(self.g, self.w, self.x, &z) {
                let d = affine_hull_dimension(self.g, &sub);
                if d < dim {
                    self.visit(&sub, d);
                }
            }
        }
    }

    /// The single point of a 0-dimensional face (unique: its support columns are
    /// independent, by the dimension count).
    fn point(&self, face: &SignVector) -> Vec<F> {
        let free: Vec<usize> = (0..self.g.dim()).filter(|&j| face.0[j] != 0).collect();
        let a: Vec<Vec<F>> = (0..W)
            .map(|r| free.iter().map(|&j| self.g.columns[j][r].clone()).collect())
            .collect();
        let b: Vec<F> = self.w.iter().map(|v| -v.clone()).collect();
        let sol = solve_any(&a, &b, free.len()).unwrap_or_else(|| vec![F::zero(); free.len()]);
        let mut y = vec![F::zero(); self.g.dim()];
        for (idx, &j) in free.iter().enumerate() {
            y[j] = sol[idx].clone();
        }
        y
    }
}
