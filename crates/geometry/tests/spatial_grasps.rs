//! The three fixed grasps at the engine level: triangle-embedded reproduces the
//! planar bound on its planar coordinates; the tripod's bound is derived by hand; box4
//! against the brute-force routes.

use crate::spatial_common as common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::incremental::topes_brute_force;
use polybound_geometry::SignVector;
use polybound_geometry::{bound, Algorithm};

/// The planar contacts' coordinates in the 3-D vector: (u_i, n_i) ↔ planar (t_i, n_i).
fn planar_index(pj: usize) -> usize {
    3 * (pj / 2) + if pj.is_multiple_of(2) { 0 } else { 2 }
}

#[test]
fn triangle_embedded_reproduces_the_planar_bound() {
    let (g, w) = triangle_embedded();
    let (pg, pw) = planar_of_triangle();
    assert_eq!(g.rank(), 6);
    let b = bound(&g, &w, Algorithm::Basis).unwrap();
    let p = polybound_geometry::bound(&pg, &pw, polybound_geometry::Algorithm::Basis).unwrap();
    assert!(!p.pieces.is_empty());
    let planar_coords: Vec<usize> = (0..6).map(planar_index).collect();
    let out_of_plane: Vec<usize> = (0..g.dim())
        .filter(|j| !planar_coords.contains(j))
        .collect();
    let project = |v: &Vec<Rational>| -> Vec<Rational> {
        for &j in &out_of_plane {
            assert!(v[j].is_zero(), "out-of-plane coordinate {j} vanishes");
        }
        planar_coords.iter().map(|&j| v[j].clone()).collect()
    };
    let mut projected: Vec<Vec<Rational>> = b.vertices.iter().map(project).collect();
    projected.sort();
    assert_eq!(
        projected.len(),
        b.vertices.len(),
        "projection is injective on vertices"
    );
    assert_eq!(projected, p.vertices);
    // pieces 1-1: same signs on the planar coordinates (0 elsewhere), dimension, facets,
    // vertices
    assert_eq!(b.pieces.len(), p.pieces.len());
    let mut matched = vec![false; p.pieces.len()];
    for piece in &b.pieces {
        for &j in &out_of_plane {
            assert_eq!(piece.signs.0[j], 0);
        }
        let signs = SignVector(planar_coords.iter().map(|&j| piece.signs.0[j]).collect());
        let i = p
            .pieces
            .iter()
            .position(|q| q.signs == signs)
            .expect("a planar piece");
        assert!(!matched[i]);
        matched[i] = true;
        let q = &p.pieces[i];
        assert_eq!(piece.dimension, q.dimension);
        let facets: Vec<usize> = q.facets.iter().map(|&pj| planar_index(pj)).collect();
        assert_eq!(piece.facets, facets);
        let vs: Vec<Vec<Rational>> = piece.vertices.iter().map(project).collect();
        assert_eq!(vs, q.vertices);
    }
    // the product structure: topes = planar × out-of-plane (spatial_topes.rs), and U meets
    // an open orthant only where the out-of-plane coordinates could be nonzero: never
    assert_eq!(b.interior_quadrants, 0);
    assert_eq!(b.kernel_dimension, 12 - 6);
    assert_eq!(b, bound(&g, &w, Algorithm::Simplex).unwrap());
}

/// The tripod by hand. Ḡ splits into the in-plane block (f_x, f_y, τ_z), holding the six
/// tangential columns (default frame u = (−1,0,0), v = (0,−1,0), at points of z = 0), and the out-of-plane
/// block (f_z, τ_x, τ_y), holding the three normal columns (0,0,1, p_y, −p_x, 0). The
/// normal block is 3 × 3 and invertible (non-collinear points), so the normals are
/// determined: with gravity (0,0,−3) at the centroid 0, n_i = 1 for each i (equal shares:
/// Σ n_i = 3, Σ n_i p_i = 0). The tangential part solves the in-plane block with zero
/// wrench inside a closed orthant of a tope, a bounded cone: only 0. So P̄ is the single
/// point (0,0,1, 0,0,1, 0,0,1): one vertex, one piece of dimension 0 with signs 00+00+00+,
/// no open orthant met (tangential coordinates are never nonzero), kernel dimension
/// 9 − 6 = 3. Topes: the product of the in-plane arrangement (six lines in a plane's
/// worth of R³: counted by the planar engine) and the out-of-plane one (three independent
/// hyperplanes in R³: 8).
#[test]
fn tripod_by_hand() {
    let (g, w) = tripod();
    assert_eq!(g.rank(), 6);
    let b = bound(&g, &w, Algorithm::Basis).unwrap();
    let point: Vec<Rational> = [0, 0, 1, 0, 0, 1, 0, 0, 1].iter().map(|&v| r(v)).collect();
    assert_eq!(b.vertices, vec![point.clone()]);
    assert_eq!(b.pieces.len(), 1);
    assert_eq!(b.pieces[0].signs.to_string(), "00+00+00+");
    assert_eq!(b.pieces[0].dimension, 0);
    assert!(b.pieces[0].facets.is_empty());
    assert_eq!(b.pieces[0].vertices, vec![point]);
    assert_eq!(b.interior_quadrants, 0);
    assert_eq!(b.kernel_dimension, 3);
    let in_plane = polybound_geometry::GraspMatrix::from_columns(
        [0usize, 1, 3, 4, 6, 7]
            .iter()
            .map(|&j| {
                [
                    g.columns[j][0].clone(),
                    g.columns[j][1].clone(),
                    g.columns[j][5].clone(),
                ]
            })
            .collect(),
    );
    let planar_topes = polybound_geometry::topes::topes(&in_plane).len();
    assert_eq!(b.topes.len(), planar_topes * 8);
    assert_eq!(b.topes, topes_brute_force(&g).unwrap());
    assert_eq!(b, bound(&g, &w, Algorithm::Simplex).unwrap());
}

/// box4 against the LP route and the brute-force topes; equilibrium at every vertex.
#[test]
fn box4_against_brute_force() {
    let (g, w) = box4();
    let b = bound(&g, &w, Algorithm::Basis).unwrap();
    assert_eq!(b.topes, topes_brute_force(&g).unwrap());
    for v in &b.vertices {
        let back = g.apply(v);
        assert!(back.iter().zip(&w).all(|(a, c)| (a.clone() + c).is_zero()));
    }
    assert_eq!(b, bound(&g, &w, Algorithm::Simplex).unwrap());
    eprintln!(
        "box4: topes {}, interior {}, pieces {}, vertices {}",
        b.topes.len(),
        b.interior_quadrants,
        b.pieces.len(),
        b.vertices.len()
    );
}

/// The tangent frame matters (docs/spatial.md, the diagonal-Σ conjecture): turning the
/// frame of one contact of box4 in its tangent plane (u' = (3u + 4v)/5, v' = (−4u + 3v)/5,
/// a rational rotation) changes P̄ as a set of world contact forces, not just its
/// coordinates. Σ diagonal in (u', v') is not diagonal in (u, v).
#[test]
fn a_different_tangent_frame_gives_a_different_bound() {
    let (g, w) = box4();
    let base = [
        contact([1, 0, 0], [-1, 0, 0], false),
        contact([-1, 0, 0], [1, 0, 0], false),
        contact([0, 1, 0], [0, -1, 0], false),
        contact([0, 0, -1], [0, 0, 1], false),
    ];
    let mut turned = base.clone();
    let [u, v] = turned[2].tangents.clone();
    let five = r(5);
    turned[2].tangents = [
        std::array::from_fn(|a| (r(3) * &u[a] + r(4) * &v[a]) / &five),
        std::array::from_fn(|a| (r(-4) * &u[a] + r(3) * &v[a]) / &five),
    ];
    let g2 = polybound_geometry::GraspMatrix::spatial(&turned);
    let world =
        |cs: &[polybound_geometry::SpatialContact<Rational>], y: &Vec<Rational>| -> Vec<Rational> {
            cs.iter()
                .enumerate()
                .flat_map(|(i, c)| {
                    (0..3).map(move |a| {
                        y[3 * i].clone() * &c.tangents[0][a]
                            + y[3 * i + 1].clone() * &c.tangents[1][a]
                            + y[3 * i + 2].clone() * &c.normal[a]
                    })
                })
                .collect()
        };
    let b1 = bound(&g, &w, Algorithm::Basis).unwrap();
    let b2 = bound(&g2, &w, Algorithm::Basis).unwrap();
    let mut f1: Vec<Vec<Rational>> = b1.vertices.iter().map(|y| world(&base, y)).collect();
    let mut f2: Vec<Vec<Rational>> = b2.vertices.iter().map(|y| world(&turned, y)).collect();
    f1.sort();
    f2.sort();
    assert_ne!(f1, f2);
    // the same equilibrium, though: −Ḡ†w is frame-independent as a world force
    assert_eq!(
        world(&base, &b1.min_norm_solution),
        world(&turned, &b2.min_norm_solution)
    );
}
