//! Tope enumeration at scale: the great-circle sweep (`geometry::sweep`, what `topes` uses)
//! against the generic lexicographic enumeration in the field (`topes_generic`) and the
//! integer-predicate enumeration (`geometry::fast::topes_integer`): the same sorted set, the
//! count from Euler's formula equal to the set's size, the same first conforming tope, and
//! the dual-certified interior point equal to the primal LP's — on random grasps in general
//! position and on degenerate ones (parallel planes, repeated columns, many planes through
//! one line, rank 2).

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::fast::{integer_columns, topes_integer, TOPE_ENTRY_BITS};
use polybound_geometry::sweep::{InField, Sweep};
use polybound_geometry::topes::{
    first_conforming_tope, interior_point, interior_point_lp, tope_count, topes, topes_generic,
};
use polybound_geometry::{GraspMatrix, PointContact, SignVector};
use proptest::prelude::*;

fn contact(p: (i64, i64, i64), n: (i64, i64)) -> PointContact<Rational> {
    PointContact {
        position: [
            Rational::from_i64(p.0) / Rational::from_i64(p.2),
            Rational::from_i64(p.1),
        ],
        normal: [Rational::from_i64(n.0), Rational::from_i64(n.1)],
    }
}

const D: [(i64, i64); 8] = [
    (1, 0),
    (1, 1),
    (0, 1),
    (-1, 1),
    (-1, 0),
    (-1, -1),
    (0, -1),
    (1, -1),
];

/// A contact of one of three families: general (rational x, integer normal), grid (integer
/// positions in [−2, 2]², 8 directions), or on the line x = y through the origin with 8
/// directions (many planes share lines; with one position repeated, rank 2).
fn contact_strategy() -> impl Strategy<Value = (u8, (i64, i64, i64), (i64, i64), usize)> {
    (
        0u8..3,
        (-9i64..=9, -9i64..=9, 1i64..=4),
        (-4i64..=4, -4i64..=4),
        0usize..8,
    )
}

#[allow(clippy::type_complexity)] // (kind, position, normal, multiplicity), as generated
fn build(raw: &[(u8, (i64, i64, i64), (i64, i64), usize)], family: u8) -> GraspMatrix<Rational> {
    let cs: Vec<_> = raw
        .iter()
        .map(|&(f, p, n, d)| match (family, f) {
            (0, _) if n != (0, 0) => contact(p, n),
            (0, _) => contact(p, D[d]),
            (1, _) => contact((p.0 % 3, p.1 % 3, 1), D[d]),
            (2, _) => contact((p.0 % 4, p.0 % 4, 1), D[d]),
            // rank 2: every contact at one point
            _ => contact((1, 2, 1), D[d]),
        })
        .collect();
    GraspMatrix::new(&cs)
}

fn assert_same(g: &GraspMatrix<Rational>) -> Result<(), TestCaseError> {
    let reference = topes_generic(g);
    let swept = topes(g);
    prop_assert_eq!(&swept, &reference);
    prop_assert_eq!(tope_count(g), reference.len());
    // the integer-predicate route
    let ints = integer_columns(&g.columns, TOPE_ENTRY_BITS).expect("small entries");
    let by_integers: Vec<SignVector> = topes_integer(&ints).into_iter().map(SignVector).collect();
    prop_assert_eq!(&by_integers, &reference);
    // the same sweep with the predicates evaluated in the field
    let in_field: Vec<[InField<Rational>; 3]> =
        g.columns.iter().map(|c| c.clone().map(InField)).collect();
    let sw = Sweep::new(&in_field);
    prop_assert_eq!(sw.tope_count(), reference.len());
    let by_field: Vec<SignVector> = sw.topes().into_iter().map(SignVector).collect();
    prop_assert_eq!(&by_field, &reference);
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn sweep_topes_equal_generic_topes(
        raw in prop::collection::vec(contact_strategy(), 1..=6),
        family in 0u8..4,
    ) {
        assert_same(&build(&raw, family))?;
    }

    /// The witness's tope: the first of the sorted list that a sparse sign vector conforms
    /// to, and the interior point of a tope by the dual shortcut equal to the primal LP's
    /// (and of a non-tope: none by both).
    #[test]
    fn first_conforming_and_interior_point(
        raw in prop::collection::vec(contact_strategy(), 1..=5),
        family in 0u8..4,
        picks in prop::collection::vec((0usize..64, prop::bool::ANY), 1..=3),
    ) {
        let g = build(&raw, family);
        let n = g.columns.len();
        let all = topes_generic(&g);
        let mut s = vec![0i8; n];
        for (j, plus) in &picks {
            s[j % n] = if *plus { 1 } else { -1 };
        }
        let s = SignVector(s);
        prop_assert_eq!(
            first_conforming_tope(&g, &s),
            all.iter().find(|x| s.conforms_to(x)).cloned()
        );
        for x in all.iter().take(12) {
            let p = interior_point(&g, x);
            prop_assert!(p.is_some());
            prop_assert_eq!(&p, &interior_point_lp(&g, x));
        }
        // a sign vector that is not a tope when it flips one coordinate of a tope whose
        // flip is not a tope
        let mut y = all[0].clone();
        y.0[0] = -y.0[0];
        prop_assert_eq!(interior_point(&g, &y), interior_point_lp(&g, &y));
        prop_assert_eq!(interior_point(&g, &y).is_some(), all.contains(&y));
    }
}

/// Larger grasps than proptest reaches quickly: k up to 12 in the three families.
#[test]
fn sweep_topes_equal_generic_topes_larger() {
    let mut s = 12345u64;
    let mut next = |lo: i64, hi: i64| {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + ((s >> 33) % (hi - lo + 1) as u64) as i64
    };
    for k in [8usize, 12] {
        for family in 0u8..4 {
            let raw: Vec<_> = (0..k)
                .map(|_| {
                    (
                        0u8,
                        (next(-9, 9), next(-9, 9), next(1, 4)),
                        (next(-4, 4), next(-4, 4)),
                        next(0, 7) as usize,
                    )
                })
                .collect();
            assert_same(&build(&raw, family)).unwrap();
        }
    }
}

/// Hand-derived counts. Rank 2 (all contacts at one point, normals among 8 directions):
/// every plane ḡ_j·p = 0 contains the line through (0, 0, 1)… and the planes of t and n at
/// one contact are distinct, so with the 4 distinct directions up to sign, d planes give 2d
/// topes. One contact at the origin with normal (0, 1): columns (1, 0, 0)·… t = (1, 0),
/// n = (0, 1): ḡ_t = (1, 0, 0), ḡ_n = (0, 1, 0): two planes through the z-axis: 4 topes.
#[test]
fn tope_counts_by_hand() {
    let one = GraspMatrix::new(&[contact((0, 0, 1), (0, 1))]);
    assert_eq!(tope_count(&one), 4);
    assert_eq!(topes(&one).len(), 4);
    // Four contacts at one point with normals (1,0), (1,1), (0,1), (-1,1): the directions
    // t and n are the 4 directions (1,0),(1,1),(0,1),(-1,1) up to sign, each twice: d = 4
    // distinct planes through one line → 2·4 = 8 topes.
    let four = GraspMatrix::new(&[
        contact((1, 2, 1), (1, 0)),
        contact((1, 2, 1), (1, 1)),
        contact((1, 2, 1), (0, 1)),
        contact((1, 2, 1), (-1, 1)),
    ]);
    assert_eq!(tope_count(&four), 8);
    assert_eq!(topes(&four).len(), 8);
}
