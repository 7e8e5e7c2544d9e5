//! Topes of the arrangement in R⁶: the incremental construction against the brute force,
//! the rays route (`cocircuits`, the default) against the incremental one on generic and
//! degenerate arrangements, the general-position count, the product structure of
//! triangle-embedded, rank 5.

use crate::spatial_common as common;
use common::*;
use polybound_exact::OrderedField;
use polybound_geometry::cocircuits;
use polybound_geometry::incremental::{topes, topes_brute_force, topes_with_points};
use polybound_geometry::linalg::rank;
use polybound_geometry::signs::sign_of;
use polybound_geometry::GraspMatrix;
use polybound_geometry::SignVector;
use proptest::prelude::*;

/// Every point returned is strictly inside its tope.
fn points_are_interior(g: &GraspMatrix<polybound_exact::Rational, 6>) {
    let hyps = g.hyperplanes();
    for (x, p) in topes_with_points(g) {
        for j in 0..g.dim() {
            let d = g.columns[j]
                .iter()
                .zip(&p)
                .fold(r(0), |s, (a, b)| s + a.clone() * b);
            let expect = if hyps.contains(&j) { sign_of(&d) } else { 0 };
            assert_eq!(x.0[j], expect, "tope {x} point {p:?} coordinate {j}");
            if hyps.contains(&j) {
                assert_ne!(expect, 0);
            }
        }
    }
}

/// Is every r-subset of the columns independent (r = rank)?
fn general_position(g: &GraspMatrix<polybound_exact::Rational, 6>) -> bool {
    let n = g.dim();
    let r = g.rank();
    let mut pick: Vec<usize> = (0..r).collect();
    loop {
        let rows: Vec<Vec<_>> = pick.iter().map(|&j| g.columns[j].to_vec()).collect();
        if rank(&rows) < r {
            return false;
        }
        let mut i = r;
        while i > 0 && pick[i - 1] == n - r + i - 1 {
            i -= 1;
        }
        if i == 0 {
            return true;
        }
        pick[i - 1] += 1;
        for j in i..r {
            pick[j] = pick[j - 1] + 1;
        }
    }
}

/// Columns in R⁶ with many hyperplanes through one line: `ortho` of them orthogonal to
/// e₆ (so they meet in the e₆ axis when they span five dimensions), a repeated column and
/// a negated one, and the rest generic — the rays route's local (Z-arrangement) case.
fn degenerate_columns() -> impl Strategy<Value = GraspMatrix<polybound_exact::Rational, 6>> {
    (
        prop::collection::vec(prop::array::uniform5(-2i64..=2), 6..=7),
        prop::collection::vec(prop::array::uniform6(-2i64..=2), 1..=3),
        0usize..6,
    )
        .prop_map(|(flat, free, rep)| {
            let mut cols: Vec<[polybound_exact::Rational; 6]> = flat
                .iter()
                .map(|c| std::array::from_fn(|i| if i < 5 { r(c[i]) } else { r(0) }))
                .chain(free.iter().map(|c| std::array::from_fn(|i| r(c[i]))))
                .collect();
            let again = cols[rep % cols.len()].clone();
            cols.push(again.clone());
            cols.push(std::array::from_fn(|i| -again[i].clone()));
            GraspMatrix {
                active: vec![true; cols.len()],
                columns: cols,
            }
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, .. ProptestConfig::default() })]

    /// The default spatial route (the rays of the arrangement) lists exactly the
    /// incremental LPs' topes: grasps (frictionless contacts give inactive coordinates),
    /// arrangements of small integer columns (repeated and dependent ones are frequent), and
    /// arrangements with many hyperplanes through one line.
    #[test]
    fn rays_equal_the_incremental_route_on_grasps((g, _w) in random_grasp(1..=4)) {
        prop_assert_eq!(cocircuits::topes(&g), topes(&g));
    }

    #[test]
    fn rays_equal_the_incremental_route_on_arrangements(g in random_columns(1..=11)) {
        prop_assert_eq!(cocircuits::topes(&g), topes(&g));
    }

    #[test]
    fn rays_equal_the_incremental_route_through_one_line(g in degenerate_columns()) {
        prop_assert_eq!(cocircuits::topes(&g), topes(&g));
    }

    #[test]
    fn incremental_equals_brute_force_on_grasps((g, _w) in random_grasp(1..=3)) {
        let inc = topes(&g);
        prop_assert_eq!(&inc, &topes_brute_force(&g).unwrap());
        points_are_interior(&g);
        // a tope and its negation come in pairs (the arrangement is central)
        for x in &inc {
            prop_assert!(inc.binary_search(&x.negated()).is_ok());
        }
    }

    #[test]
    fn incremental_equals_brute_force_on_arrangements(g in random_columns(1..=9)) {
        prop_assert_eq!(topes(&g), topes_brute_force(&g).unwrap());
    }

    /// n hyperplanes in general position in R^r (r = rank): 2 Σ_{i<r} C(n−1, i) topes
    /// (Zaslavsky / Cover's count for central arrangements).
    #[test]
    fn general_position_count(g in random_columns(1..=11)) {
        prop_assume!(general_position(&g));
        let (n, r) = (g.dim(), g.rank());
        let expect: usize = 2 * (0..r).map(|i| binomial(n - 1, i)).sum::<usize>();
        prop_assert_eq!(topes(&g).len(), expect);
    }
}

/// Repeated and parallel (opposite) hyperplanes: columns a, 2a, −a, b in R⁶. The three
/// copies of a cut like one hyperplane (with the signs of −a flipped), so the count is that
/// of two independent hyperplanes: 4.
#[test]
fn repeated_and_opposite_hyperplanes() {
    let a: [_; 6] = std::array::from_fn(|i| r([1, 2, 0, 0, 1, 3][i]));
    let two_a = std::array::from_fn(|i| r(2) * &a[i]);
    let minus_a = std::array::from_fn(|i| -a[i].clone());
    let b = std::array::from_fn(|i| r([0, 1, 1, 0, 0, 0][i]));
    let g = GraspMatrix {
        columns: vec![a, two_a, minus_a, b],
        active: vec![true; 4],
    };
    let t = topes(&g);
    assert_eq!(t.len(), 4);
    assert_eq!(t, topes_brute_force(&g).unwrap());
    for x in &t {
        assert_eq!(x.0[0], x.0[1]);
        assert_eq!(x.0[0], -x.0[2]);
    }
}

/// Two frictional contacts: their six columns are lines through p1 or p2, which span only
/// 5 dimensions (the line p1p2 lies in both triples' spans).
#[test]
fn rank_five_two_contacts() {
    let g = GraspMatrix::spatial(&[
        contact([1, 0, 0], [-1, 1, 0], false),
        contact([-1, 1, 2], [1, 0, -1], false),
    ]);
    assert_eq!(g.rank(), 5);
    let t = topes(&g);
    assert_eq!(t, topes_brute_force(&g).unwrap());
    points_are_interior(&g);
    // Gordan: X is a tope iff no nonzero λ ≥ 0 has Σ λ_j X_j ḡ_j = 0, i.e. iff no linear
    // dependency d of the columns has X_j d_j ≥ 0 for all j. Rank 5 of 6 columns: the
    // dependencies are the multiples of one c, so X fails iff it agrees with sign(c) or
    // with −sign(c) on supp(c): 2⁶ − 2·2^(6−|supp c|) topes.
    let rows6: Vec<Vec<_>> = (0..6)
        .map(|i| g.columns.iter().map(|c| c[i].clone()).collect())
        .collect();
    let deps = polybound_geometry::linalg::null_space(&rows6, 6);
    assert_eq!(deps.len(), 1);
    let s = deps[0].iter().filter(|x| !x.is_zero()).count();
    assert_eq!(t.len(), 64 - 2 * (1 << (6 - s)));
}

/// triangle-embedded: R⁶ = (f_x, f_y, τ_z) ⊕ (f_z, τ_x, τ_y), and every column lies in one
/// of the two blocks (in-plane u and n; out-of-plane v = ∓|n|² e_z and the frictionless
/// ±z normals). So the topes are the products of the planar topes of the in-plane columns
/// (the planar engine's) and the topes of the out-of-plane columns (the planar engine again,
/// as three-row columns).
#[test]
fn triangle_embedded_topes_are_a_product() {
    let (g, _) = triangle_embedded();
    let (planar, _) = planar_of_triangle();
    let in_rows = [0usize, 1, 5];
    let out_rows = [2usize, 3, 4];
    let hyps = g.hyperplanes();
    let (mut in_cols, mut out_cols) = (Vec::new(), Vec::new());
    for &j in &hyps {
        let c = &g.columns[j];
        let in_zero = in_rows.iter().all(|&i| c[i].is_zero());
        let out_zero = out_rows.iter().all(|&i| c[i].is_zero());
        assert!(in_zero ^ out_zero, "column {j} lies in one block");
        if out_zero {
            in_cols.push(j);
        } else {
            out_cols.push(j);
        }
    }
    // the in-plane columns are exactly the planar Ḡ's, coordinate for coordinate
    assert_eq!(in_cols, vec![0, 2, 3, 5, 6, 8]);
    for (pj, &j) in in_cols.iter().enumerate() {
        let c: [_; 3] = std::array::from_fn(|i| g.columns[j][in_rows[i]].clone());
        assert_eq!(c, planar.columns[pj]);
    }
    let out_g = polybound_geometry::GraspMatrix::<_, 3>::from_columns(
        out_cols
            .iter()
            .map(|&j| std::array::from_fn(|i| g.columns[j][out_rows[i]].clone()))
            .collect(),
    );
    let pt = polybound_geometry::topes::topes(&planar);
    let ot = polybound_geometry::topes::topes(&out_g);
    let t = topes(&g);
    assert_eq!(t.len(), pt.len() * ot.len());
    let mut product: Vec<SignVector> = Vec::new();
    for a in &pt {
        for b in &ot {
            let mut s = vec![0i8; g.dim()];
            for (i, &j) in in_cols.iter().enumerate() {
                s[j] = a.0[i];
            }
            for (i, &j) in out_cols.iter().enumerate() {
                s[j] = b.0[i];
            }
            product.push(SignVector(s));
        }
    }
    product.sort();
    assert_eq!(t, product);
}

/// The fixed grasps against the brute force (n = 9 and n = 12 hyperplanes).
#[test]
fn box4_and_tripod_topes_equal_brute_force() {
    for (g, _) in [tripod(), box4()] {
        assert_eq!(topes(&g), topes_brute_force(&g).unwrap());
    }
}
