//! Shared helpers for the spatial engine's tests: the three fixed grasps built in
//! code, random integer grasps, and an exact convex-hull membership LP.
#![allow(dead_code)]

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{GraspMatrix, SpatialContact};
use polybound_simplex::feasible_point;
use proptest::prelude::*;

pub fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

pub fn v3(a: [i64; 3]) -> [Rational; 3] {
    [r(a[0]), r(a[1]), r(a[2])]
}

pub fn cross(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}

/// The default frame of docs/spatial.md: a = the axis of the smallest |n_i| (the last
/// such: ties go toward e_z), u = n × a, v = n × u.
pub fn default_frame(n: &[Rational; 3]) -> [[Rational; 3]; 2] {
    let mut axis = 0;
    for i in 1..3 {
        if n[i].abs() <= n[axis].abs() {
            axis = i;
        }
    }
    let mut a = v3([0, 0, 0]);
    a[axis] = r(1);
    let u = cross(n, &a);
    let v = cross(n, &u);
    [u, v]
}

pub fn contact(p: [i64; 3], n: [i64; 3], frictionless: bool) -> SpatialContact<Rational> {
    let n = v3(n);
    SpatialContact {
        position: v3(p),
        tangents: default_frame(&n),
        normal: n,
        frictionless,
    }
}

pub fn wrench(w: [i64; 6]) -> [Rational; 6] {
    std::array::from_fn(|i| r(w[i]))
}

/// box4: the cube [-1,1]³ held at the centres of four faces (±x, +y, −z), normals inward;
/// gravity (0,0,−1) at the origin. Rank 6 (checked in the tests).
pub fn box4() -> (GraspMatrix<Rational, 6>, [Rational; 6]) {
    let g = GraspMatrix::spatial(&[
        contact([1, 0, 0], [-1, 0, 0], false),
        contact([-1, 0, 0], [1, 0, 0], false),
        contact([0, 1, 0], [0, -1, 0], false),
        contact([0, 0, -1], [0, 0, 1], false),
    ]);
    (g, wrench([0, 0, -1, 0, 0, 0]))
}

/// tripod: three contacts under the object at (2,0,0), (−1,2,0), (−1,−2,0) (a triangle
/// in z = 0 with centroid 0), normals (0,0,1); gravity (0,0,−3) at the centroid: τ = 0.
pub fn tripod() -> (GraspMatrix<Rational, 6>, [Rational; 6]) {
    let g = GraspMatrix::spatial(&[
        contact([2, 0, 0], [0, 0, 1], false),
        contact([-1, 2, 0], [0, 0, 1], false),
        contact([-1, -2, 0], [0, 0, 1], false),
    ]);
    (g, wrench([0, 0, -3, 0, 0, 0]))
}

/// A contact in z = 0 with an in-plane normal and the planar frame u = (n_y, −n_x, 0)
/// (the t of docs/format.md, "Conventions"), v = n × u = −|n|² e_z — what the default
/// frame gives too (ties of the smallest |n_i| go to e_z), written out so that the planar
/// correspondence of the tests does not depend on the tie rule.
pub fn planar_contact(p: [i64; 2], n: [i64; 2]) -> SpatialContact<Rational> {
    let n3 = v3([n[0], n[1], 0]);
    let u = v3([n[1], -n[0], 0]);
    let v = cross(&n3, &u);
    SpatialContact {
        position: v3([p[0], p[1], 0]),
        normal: n3,
        tangents: [u, v],
        frictionless: false,
    }
}

/// The planar part of triangle-embedded: (position, normal) in the plane.
pub const PLANAR: [([i64; 2], [i64; 2]); 3] =
    [([0, -1], [0, 1]), ([1, 1], [-1, -1]), ([-1, 1], [1, -1])];
/// Its in-plane wrench (f_x, f_y, τ_z).
pub const PLANAR_WRENCH: [i64; 3] = [1, -2, 1];

/// triangle-embedded: the planar grasp [`PLANAR`] at z = 0 plus three frictionless contacts
/// with normals ±z at non-collinear points of z = 0 (fixing z, roll and pitch); wrench
/// (f_x, f_y, 0, 0, 0, τ).
pub fn triangle_embedded() -> (GraspMatrix<Rational, 6>, [Rational; 6]) {
    let mut cs: Vec<SpatialContact<Rational>> =
        PLANAR.iter().map(|&(p, n)| planar_contact(p, n)).collect();
    cs.push(contact([1, 2, 0], [0, 0, 1], true));
    cs.push(contact([-2, 1, 0], [0, 0, 1], true));
    cs.push(contact([0, -2, 0], [0, 0, -1], true));
    let [fx, fy, t] = PLANAR_WRENCH;
    (GraspMatrix::spatial(&cs), wrench([fx, fy, 0, 0, 0, t]))
}

/// The planar grasp of triangle-embedded in the planar engine.
pub fn planar_of_triangle() -> (polybound_geometry::GraspMatrix<Rational>, [Rational; 3]) {
    let g = polybound_geometry::GraspMatrix::new(
        &PLANAR
            .iter()
            .map(|&(p, n)| polybound_geometry::PointContact {
                position: [r(p[0]), r(p[1])],
                normal: [r(n[0]), r(n[1])],
            })
            .collect::<Vec<_>>(),
    );
    let [fx, fy, t] = PLANAR_WRENCH;
    (g, [r(fx), r(fy), r(t)])
}

/// Random integer contacts (k of them; each frictionless with probability ~1/4) and a
/// balanced wrench w = −Ḡ y0 for a random integer y0.
pub fn random_grasp(
    k: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = (GraspMatrix<Rational, 6>, [Rational; 6])> {
    let contact_s = (
        prop::array::uniform3(-3i64..=3),
        prop::array::uniform3(-2i64..=2)
            .prop_filter("nonzero normal", |n| n.iter().any(|x| *x != 0)),
        0u8..4,
    );
    prop::collection::vec(contact_s, k)
        .prop_flat_map(|cs| {
            let n = 3 * cs.len();
            (Just(cs), prop::collection::vec(-3i64..=3, n))
        })
        .prop_map(|(cs, y0)| {
            let g = GraspMatrix::spatial(
                &cs.iter()
                    .map(|&(p, n, f)| contact(p, n, f == 0))
                    .collect::<Vec<_>>(),
            );
            let y: Vec<Rational> = y0.iter().map(|&v| r(v)).collect();
            let gy = g.apply(&y);
            let w = std::array::from_fn(|i| -gy[i].clone());
            (g, w)
        })
}

/// A 6 × n matrix of random integer columns (all active): arrangements in general position
/// with high probability.
pub fn random_columns(
    n: std::ops::RangeInclusive<usize>,
) -> impl Strategy<Value = GraspMatrix<Rational, 6>> {
    prop::collection::vec(prop::array::uniform6(-4i64..=4), n).prop_map(|cols| GraspMatrix {
        active: vec![true; cols.len()],
        columns: cols
            .iter()
            .map(|c| std::array::from_fn(|i| r(c[i])))
            .collect(),
    })
}

/// Is `y` in the convex hull of `pts`? (exact LP: y = Σ λ_i p_i, Σ λ = 1, λ ≥ 0)
pub fn in_hull<F: OrderedField>(y: &[F], pts: &[Vec<F>]) -> bool {
    if pts.is_empty() {
        return false;
    }
    let mut a: Vec<Vec<F>> = (0..y.len())
        .map(|j| pts.iter().map(|p| p[j].clone()).collect())
        .collect();
    a.push(vec![F::one(); pts.len()]);
    let mut b: Vec<F> = y.to_vec();
    b.push(F::one());
    feasible_point(&a, &b).is_some()
}

pub fn binomial(n: usize, k: usize) -> usize {
    if k > n {
        return 0;
    }
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}
