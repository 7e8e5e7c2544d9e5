//! Unit tests of the stiffness-sharpened bound (crates/geometry/src/stiffness/).

use super::*;
use polybound_exact::Rational;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

#[test]
fn interval_predicates() {
    let iv = Intervals::new(vec![r(1), r(0)], vec![Some(r(2)), None]).unwrap();
    assert!(iv.contains(&[r(1), r(5)]));
    assert!(!iv.contains(&[r(3), r(5)]));
    assert!(!iv.contains(&[r(1), r(0)]), "σ must be positive");
    assert!(iv.is_subset_of(&Intervals::unrestricted(2)));
    assert!(!Intervals::unrestricted(2).is_subset_of(&iv));
    assert!(Intervals::<Rational>::new(vec![r(2)], vec![Some(r(1))]).is_err());
    assert!(Intervals::<Rational>::new(vec![r(0)], vec![Some(r(0))]).is_err());
    assert_eq!(
        Intervals::new(vec![r(2)], vec![Some(r(2))])
            .unwrap()
            .single(),
        Some(vec![r(2)])
    );
}

/// The double-description hull against one LP per point, on small integer point sets
/// full of degeneracies (points on facets and edges, coplanar and collinear subsets).
#[test]
fn hull_flags_match_lps() {
    let mut seed: u64 = 7;
    let mut next = |m: i64| {
        seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((seed >> 33) % (2 * m as u64 + 1)) as i64 - m
    };
    for case in 0..300 {
        let d = 1 + case % 4;
        let n = d + 1 + (case % 13);
        let mut pts: Vec<Vec<Rational>> = Vec::new();
        while pts.len() < n {
            let p: Vec<Rational> = (0..d).map(|_| r(next(2))).collect();
            if !pts.contains(&p) {
                pts.push(p);
            }
            if pts.len() == 5usize.pow(d as u32) {
                break;
            }
        }
        let mut diffs: Vec<Vec<Rational>> = pts[1..]
            .iter()
            .map(|p| p.iter().zip(&pts[0]).map(|(a, b)| a.clone() - b).collect())
            .collect();
        if row_reduce(&mut diffs).len() < d {
            continue;
        }
        let flags = hull_flags(&pts);
        for i in 0..pts.len() {
            let others: Vec<&Vec<Rational>> = (0..pts.len())
                .filter(|&o| o != i)
                .map(|o| &pts[o])
                .collect();
            assert_eq!(
                flags[i],
                !hull_lp(&pts[i], &others),
                "case {case}: point {:?} of {pts:?}",
                pts[i]
            );
        }
    }
}

#[test]
fn system_counts() {
    // Two-sided finite intervals on 2k = 6 coordinates, rank 3: Σ over states.
    let iv = Intervals::ratio(&vec![r(1); 6], &r(10));
    // 2^6 + 6·2^5 (inf) + C(6,2)·2^4 (inf, inf) + 6·5·2^4 (apex, free)
    // + 6·5·4·2^3 (apex, free, inf) + C(6,2)·C(4,2)·2^2 (2 apex, 2 free)
    assert_eq!(state_systems(&iv, 3), 64 + 192 + 240 + 480 + 960 + 360);
    // [0, ∞]: one option per coordinate.
    let u = Intervals::<Rational>::unrestricted(6);
    assert_eq!(state_systems(&u, 3), 1 + 6 + 15 + 30 + 120 + 90);
}
