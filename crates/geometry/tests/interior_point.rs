//! `interior_point` (cutting planes over subsets, then the dual, then the primal LP) returns
//! exactly the primal LP's point (`interior_point_lp`) for every tope and for sign vectors
//! that are not topes, on grasps large enough (2k > 24) for the cutting-plane route.

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::signs::SignVector;
use polybound_geometry::topes::{interior_point, interior_point_lp, topes};
use polybound_geometry::{GraspMatrix, PointContact};

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

/// A deterministic pseudo-random grasp (LCG), positions and normals small integers.
fn grasp(seed: u64, k: usize) -> GraspMatrix<Rational> {
    let mut s = seed;
    let mut next = |m: u64| {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((s >> 33) % (2 * m + 1)) as i64 - m as i64
    };
    let contacts: Vec<PointContact<Rational>> = (0..k)
        .map(|_| {
            let position = [r(next(20)), r(next(20))];
            let (mut nx, ny) = (next(5), next(5));
            if nx == 0 && ny == 0 {
                nx = 1;
            }
            PointContact {
                position,
                normal: [r(nx), r(ny)],
            }
        })
        .collect();
    GraspMatrix::new(&contacts)
}

#[test]
fn cutting_planes_give_the_primal_lps_point() {
    let mut compared = 0;
    for seed in 0..4u64 {
        let g = grasp(seed, 13 + seed as usize);
        let ts = topes(&g);
        // every 7th tope, and its sign vector with one sign flipped (usually not a tope)
        for x in ts.iter().step_by(7) {
            assert_eq!(
                interior_point(&g, x),
                interior_point_lp(&g, x),
                "seed {seed} {x}"
            );
            assert!(interior_point(&g, x).is_some());
            let mut y = x.clone();
            y.0[3] = -y.0[3];
            let y = SignVector(y.0);
            assert_eq!(
                interior_point(&g, &y),
                interior_point_lp(&g, &y),
                "seed {seed} {y}"
            );
            compared += 1;
        }
    }
    assert!(compared >= 100, "only {compared} topes compared");
}
