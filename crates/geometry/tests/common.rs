//! Shared helpers for the geometry tests: building grasps from text and random data.
#![allow(dead_code)]

use polybound_exact::{parse_number, OrderedField, Quadratic, Rational};
use polybound_geometry::{GraspMatrix, PointContact};

pub fn q(t: &str) -> Quadratic {
    parse_number(t).unwrap().value
}

pub fn grasp_q(contacts: &[([&str; 2], [&str; 2])]) -> GraspMatrix<Quadratic> {
    GraspMatrix::new(
        &contacts
            .iter()
            .map(|(p, n)| PointContact {
                position: [q(p[0]), q(p[1])],
                normal: [q(n[0]), q(n[1])],
            })
            .collect::<Vec<_>>(),
    )
}

pub fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

/// A rational grasp from integer data (normals must be nonzero).
pub fn grasp_int(contacts: &[(i64, i64, i64, i64)]) -> GraspMatrix<Rational> {
    GraspMatrix::new(
        &contacts
            .iter()
            .map(|&(px, py, nx, ny)| PointContact {
                position: [r(px), r(py)],
                normal: [r(nx), r(ny)],
            })
            .collect::<Vec<_>>(),
    )
}

pub fn vq(v: &[&str]) -> Vec<Quadratic> {
    v.iter().map(|t| q(t)).collect()
}

/// The paper's triangle (Example 3): side midpoints at distance ρ = 1 from the centre,
/// unit normals pointing at the centre.
pub fn triangle() -> GraspMatrix<Quadratic> {
    grasp_q(&[
        (["0", "-1"], ["0", "1"]),
        (["sqrt(3)/2", "1/2"], ["-sqrt(3)/2", "-1/2"]),
        (["-sqrt(3)/2", "1/2"], ["sqrt(3)/2", "-1/2"]),
    ])
}

/// Is `y` in the convex hull of `pts`? (exact LP: y = Σ λ_i p_i, Σ λ = 1, λ ≥ 0)
pub fn in_hull<F: OrderedField>(y: &[F], pts: &[Vec<F>]) -> bool {
    let n = y.len();
    let mut a: Vec<Vec<F>> = (0..n)
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b: Vec<F> = y.to_vec();
    b.push(F::one());
    polybound_simplex::feasible_point(&a, &b).is_some()
}
