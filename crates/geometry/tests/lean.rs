//! `lean_bound` (pieces described, vertices listed on demand) gives exactly the pieces,
//! order and values of `bound(…, Algorithm::Basis)`, on random and degenerate grasps, planar
//! and spatial (frictionless contacts included).

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::lean::lean_bound;
use polybound_geometry::{bound, Algorithm, GraspMatrix, PointContact};
use proptest::prelude::*;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

fn contacts() -> impl Strategy<Value = Vec<PointContact<Rational>>> {
    // Small integer data on purpose: repeated positions, parallel normals and zero
    // determinants are frequent, so degenerate pieces (signs with 0) occur.
    prop::collection::vec(((-2i64..=2, -2i64..=2), (-2i64..=2, -2i64..=2)), 2..=4).prop_map(|cs| {
        cs.into_iter()
            .map(|((x, y), (nx, ny))| {
                let (nx, ny) = if nx == 0 && ny == 0 { (1, 0) } else { (nx, ny) };
                PointContact {
                    position: [r(x), r(y)],
                    normal: [r(nx), r(ny)],
                }
            })
            .collect()
    })
}

/// The two routes give the same answer: the same error, or the same bound.
fn same<const W: usize>(
    g: &GraspMatrix<Rational, W>,
    w: &[Rational; W],
) -> Result<(), TestCaseError> {
    let full = bound(g, w, Algorithm::Basis);
    let lean = lean_bound(g, w);
    {
        match (full, lean) {
            (Err(a), Err(b)) => prop_assert_eq!(a, b),
            (Ok(full), Ok(lean)) => {
                prop_assert_eq!(full.rank, lean.rank);
                prop_assert_eq!(full.kernel_dimension, lean.kernel_dimension);
                prop_assert_eq!(&full.topes, &lean.topes);
                prop_assert_eq!(full.interior_quadrants, lean.interior_quadrants);
                prop_assert_eq!(&full.vertices, &lean.vertices);
                prop_assert_eq!(&full.min_norm_solution, &lean.min_norm_solution);
                let entries: usize = full.pieces.iter().map(|p| p.vertices.len()).sum();
                prop_assert_eq!(lean.entry_count(), entries);
                let pieces: Vec<_> = lean.pieces.iter().map(|p| lean.piece(p)).collect();
                prop_assert_eq!(full.pieces, pieces);
            }
            (a, b) => prop_assert!(
                false,
                "one route failed: {:?} vs {:?}",
                a.is_ok(),
                b.is_ok()
            ),
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]
    #[test]
    fn lean_bound_equals_the_basis_route(
        cs in contacts(),
        w in (-2i64..=2, -2i64..=2, -2i64..=2),
    ) {
        same(&GraspMatrix::new(&cs), &[r(w.0), r(w.1), r(w.2)])?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn spatial_lean_bound_equals_the_basis_route((g, w) in crate::spatial_common::random_grasp(2..=3)) {
        same(&g, &w)?;
    }
}
