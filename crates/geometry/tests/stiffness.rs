//! The stiffness-sharpened bound (Corollary 3.2, docs/math.md fact 6) on generated grasps,
//! against independent routes: the unrestricted bound, exact LPs over the lifted pieces, and
//! the eq.-(25) responses of stiffnesses drawn inside the intervals.

use crate::common;
use common::*;
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::response::response;
use polybound_geometry::stiffness::{
    sharpened_bound, sharpened_bound_limited, state_systems, Intervals, LiftedPieces,
    StiffnessError,
};
use polybound_geometry::topes::topes;
use polybound_geometry::{bound, Algorithm, GraspMatrix};
use proptest::prelude::*;

fn contact() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-4i64..=4, -4i64..=4, -3i64..=3, -3i64..=3)
        .prop_filter("nonzero normal", |c| c.2 != 0 || c.3 != 0)
}

fn grasp(kmin: usize, kmax: usize) -> impl Strategy<Value = GraspMatrix<Rational>> {
    prop::collection::vec(contact(), kmin..=kmax).prop_map(|cs| grasp_int(&cs))
}

fn wrench() -> impl Strategy<Value = [Rational; 3]> {
    (-3i64..=3, -3i64..=3, -3i64..=3).prop_map(|(a, b, c)| [r(a), r(b), r(c)])
}

fn frac(p: i64, q: i64) -> Rational {
    r(p) / r(q)
}

/// An interval from small codes: lo ∈ {0, 1/2, 1, 2}, hi ∈ {lo, 2lo + 1, 4lo + 3, ∞}.
fn interval(lo: u8, hi: u8) -> (Rational, Option<Rational>) {
    let l = [r(0), frac(1, 2), r(1), r(2)][lo as usize % 4].clone();
    let h = match hi % 4 {
        0 if l.is_positive() => Some(l.clone()),
        0 | 1 => Some(l.clone() * r(2) + r(1)),
        2 => Some(l.clone() * r(4) + r(3)),
        _ => None,
    };
    (l, h)
}

/// Per coordinate: an outer interval and an inner one inside it.
fn nested(n: usize, codes: &[(u8, u8, u8, u8)]) -> (Intervals<Rational>, Intervals<Rational>) {
    let mut outer = (Vec::new(), Vec::new());
    let mut inner = (Vec::new(), Vec::new());
    for j in 0..n {
        let (a, b, c, d) = codes[j % codes.len()];
        let (lo, hi) = interval(a, b);
        // inner: lo' = lo + (c mod 3)/2 (capped at hi), hi' between lo' and hi.
        let mut lo2 = lo.clone() + frac((c % 3) as i64, 2);
        if let Some(h) = &hi {
            if lo2 > *h {
                lo2 = h.clone();
            }
        }
        if lo2.is_zero() && d % 2 == 0 {
            lo2 = frac(1, 4);
        }
        let hi2 = match (&hi, d % 3) {
            (_, 0) if lo2.is_positive() => Some(lo2.clone()),
            (Some(h), _) => Some(if (lo2.clone() + r(1)) < *h {
                lo2.clone() + r(1)
            } else {
                h.clone()
            }),
            (None, 1) => Some(lo2.clone() + r(3)),
            (None, _) => None,
        };
        outer.0.push(lo);
        outer.1.push(hi);
        inner.0.push(lo2);
        inner.1.push(hi2);
    }
    (
        Intervals::new(outer.0, outer.1).unwrap(),
        Intervals::new(inner.0, inner.1).unwrap(),
    )
}

/// A positive stiffness inside each interval, from `t` in 0..=8: lo + (hi − lo)·t/8 (for
/// hi = ∞: lo + t), never 0.
fn inside(iv: &Intervals<Rational>, ts: &[u8]) -> Vec<Rational> {
    (0..iv.len())
        .map(|j| {
            let t = frac((ts[j % ts.len()] % 9) as i64, 8);
            let lo = iv.lo[j].clone();
            let s = match &iv.hi[j] {
                Some(h) => lo.clone() + (h.clone() - &lo) * &t,
                None => lo.clone() + t * r(8),
            };
            if s.is_zero() {
                match &iv.hi[j] {
                    Some(h) => h.clone() / r(16),
                    None => frac(1, 16),
                }
            } else {
                s
            }
        })
        .collect()
}

fn dot(c: &[Rational], y: &[Rational]) -> Rational {
    c.iter().zip(y).fold(r(0), |s, (a, b)| s + a.clone() * b)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, .. ProptestConfig::default() })]

    /// Every interval [0, ∞]: the sharpened bound is the unrestricted one, exactly — pieces,
    /// signs, dimensions, facets, vertices, topes and counts.
    #[test]
    fn unrestricted_intervals_give_the_bound(g in grasp(2, 4), w in wrench()) {
        let iv = Intervals::unrestricted(g.dim());
        let s = sharpened_bound(&g, &w, &iv);
        match bound(&g, &w, Algorithm::Basis) {
            Ok(b) => {
                let s = s.unwrap();
                prop_assert_eq!(&s.bound, &b);
                prop_assert!(s.emptied.is_empty() && s.merged.is_empty());
            }
            Err(_) => {
                let unbalanced = matches!(s, Err(StiffnessError::Unbalanced { .. }));
                prop_assert!(unbalanced, "expected Unbalanced");
            }
        }
    }

    /// Corollary 3.2: nested intervals give nested bounds. Every vertex of the inner bound
    /// lies in the outer one (by an LP over the outer lifted pieces, and in the hull of an
    /// outer piece's enumerated vertices) and in the unrestricted bound.
    #[test]
    fn nested_intervals_give_nested_bounds(
        g in grasp(2, 3),
        w in wrench(),
        codes in prop::collection::vec((0u8..4, 0u8..4, 0u8..3, 0u8..3), 1..=6),
    ) {
        let (outer, inner) = nested(g.dim(), &codes);
        prop_assert!(inner.is_subset_of(&outer));
        let Ok(b) = bound(&g, &w, Algorithm::Basis) else { return Ok(()) };
        let so = sharpened_bound(&g, &w, &outer).unwrap();
        let si = sharpened_bound(&g, &w, &inner).unwrap();
        let lifted = LiftedPieces::new(&g, &outer, std::slice::from_ref(&w)).unwrap();
        let xs = topes(&g);
        for v in &si.bound.vertices {
            prop_assert!(lifted.contains(v).is_some(), "inner vertex {:?} outside the outer bound", v);
            prop_assert!(so.bound.pieces.iter().any(|p| in_hull(v, &p.vertices)),
                "inner vertex {:?} outside every enumerated outer piece", v);
            prop_assert!(b.pieces.iter().any(|p| in_hull(v, &p.vertices)), "outside P̄");
        }
        prop_assert!(si.bound.vertices.len() + si.bound.pieces.len() > 0);
        prop_assert!(si.bound.pieces.len() <= xs.len());
    }

    /// Random stiffnesses inside the intervals: the eq.-(25) response lies in the sharpened
    /// bound — in the lifted pieces (LP) and in the hull of some enumerated piece.
    #[test]
    fn responses_land_in_the_sharpened_bound(
        g in grasp(2, 3),
        w in wrench(),
        codes in prop::collection::vec((0u8..4, 0u8..4, 0u8..3, 0u8..3), 1..=6),
        ts in prop::collection::vec(0u8..9, 1..=6),
    ) {
        let (iv, _) = nested(g.dim(), &codes);
        let Ok(s) = sharpened_bound(&g, &w, &iv) else { return Ok(()) };
        let lifted = LiftedPieces::new(&g, &iv, std::slice::from_ref(&w)).unwrap();
        let sigma = inside(&iv, &ts);
        prop_assert!(iv.contains(&sigma));
        let y = response(&g, &sigma, &w).expect("balanced");
        prop_assert!(lifted.contains(&y).is_some(), "response {:?} outside the lifted pieces", y);
        prop_assert!(s.bound.pieces.iter().any(|p| in_hull(&y, &p.vertices)),
            "response {:?} outside every enumerated piece", y);
    }

    /// The enumerated vertices are exactly extreme: for random objectives the minimum over
    /// the vertices equals the LP minimum over the lifted pieces, and every vertex is a point
    /// of the lifted pieces.
    #[test]
    fn vertex_extremes_equal_lp_extremes(
        g in grasp(2, 3),
        w in wrench(),
        codes in prop::collection::vec((0u8..4, 0u8..4, 0u8..3, 0u8..3), 1..=6),
        cs in prop::collection::vec(prop::collection::vec(-3i64..=3, 6), 1..=3),
    ) {
        let (iv, _) = nested(g.dim(), &codes);
        let Ok(s) = sharpened_bound(&g, &w, &iv) else { return Ok(()) };
        let lifted = LiftedPieces::new(&g, &iv, std::slice::from_ref(&w)).unwrap();
        for v in &s.bound.vertices {
            prop_assert!(lifted.contains(v).is_some(), "vertex {:?} not in the lifted pieces", v);
        }
        for c in cs {
            let c: Vec<Rational> = (0..g.dim()).map(|j| r(c[j % c.len()])).collect();
            let sparse: Vec<(usize, Rational)> = c.iter().cloned().enumerate().collect();
            let (lp, _) = lifted.minimize(&sparse).unwrap();
            let by_vertices = s.bound.vertices.iter().map(|v| dot(&c, v)).min().unwrap();
            prop_assert_eq!(lp, by_vertices);
        }
    }

    /// A ratio bound R is the box [1, R] up to scale: stiffnesses with any common factor and
    /// ratios ≤ R respond inside the bound of the box.
    #[test]
    fn ratio_is_a_box_up_to_scale(
        g in grasp(2, 3),
        w in wrench(),
        ts in prop::collection::vec(0u8..9, 6),
        scale in 1i64..50,
    ) {
        let n = g.dim();
        let big_r = r(5);
        let iv = Intervals::ratio(&vec![r(1); n], &big_r);
        let Ok(lifted) = LiftedPieces::new(&g, &iv, std::slice::from_ref(&w)) else { return Ok(()) };
        // σ_j = c·(1 + 4 t_j/8): min ≥ c, max ≤ 5c, any c.
        let c = frac(scale, 7);
        let sigma: Vec<Rational> = (0..n).map(|j| c.clone() * (r(1) + frac(ts[j] as i64 % 9, 2))).collect();
        let y = response(&g, &sigma, &w).unwrap();
        prop_assert!(lifted.contains(&y).is_some());
    }
}

/// The sharpened extremes are approached by sampling: responses of stiffnesses drawn in the
/// box (corners and a grid) never exceed the exact LP extreme and come within a small
/// fraction of it. Example 3's triangle with ratio 10 and a grasp with non-unit normals.
#[test]
fn sampling_approaches_the_extremes() {
    let cases: Vec<(GraspMatrix<Rational>, [Rational; 3])> = vec![
        (
            grasp_int(&[(0, -2, 0, 1), (2, 1, -1, -1), (-2, 1, 1, -1)]),
            [r(1), r(-2), r(1)],
        ),
        (
            grasp_int(&[(1, -1, -1, 1), (1, 1, -1, -1), (-2, 0, 2, 0)]),
            [r(0), r(-1), r(2)],
        ),
    ];
    for (g, w) in cases {
        let n = g.dim();
        let iv = Intervals::ratio(&vec![r(1); n], &r(10));
        let lifted = LiftedPieces::new(&g, &iv, std::slice::from_ref(&w)).unwrap();
        let levels = [r(1), r(2), r(4), r(7), r(10)];
        // Every corner of the box, and a deterministic sample of a 5-level grid.
        let mut samples = Vec::new();
        for bits in 0u32..1 << n {
            let sigma: Vec<Rational> = (0..n)
                .map(|j| if bits >> j & 1 == 1 { r(10) } else { r(1) })
                .collect();
            samples.push(response(&g, &sigma, &w).unwrap());
        }
        let mut state: u64 = 12345;
        for _ in 0..1000 {
            let sigma: Vec<Rational> = (0..n)
                .map(|_| {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    levels[((state >> 33) % 5) as usize].clone()
                })
                .collect();
            samples.push(response(&g, &sigma, &w).unwrap());
        }
        for j in 0..n {
            for sign in [1, -1] {
                let c: Vec<(usize, Rational)> = vec![(j, r(sign))];
                let (min, _) = lifted.minimize(&c).unwrap();
                let (max_neg, _) = lifted.minimize(&[(j, r(-sign))]).unwrap();
                let range = -max_neg.clone() - &min;
                let best = samples
                    .iter()
                    .map(|y| y[j].clone() * r(sign))
                    .min()
                    .unwrap();
                assert!(best >= min, "a sample beats the exact minimum");
                assert!(
                    (best.clone() - &min) * r(20) <= range,
                    "coordinate {j}, sign {sign}: sampled {best} vs exact {min} (range {range})"
                );
            }
        }
    }
}

/// Single values: the sharpened bound is the single eq.-(25) response.
#[test]
fn single_values_give_the_response() {
    let g = grasp_int(&[(0, -2, 0, 1), (2, 1, -1, -1), (-2, 1, 1, -1)]);
    let w = [r(1), r(-2), r(1)];
    let sigma: Vec<Rational> = vec![r(1), r(2), r(3), frac(1, 2), r(5), r(1)];
    let iv = Intervals::new(sigma.clone(), sigma.iter().cloned().map(Some).collect()).unwrap();
    let s = sharpened_bound(&g, &w, &iv).unwrap();
    let y = response(&g, &sigma, &w).unwrap();
    assert_eq!(s.bound.vertices, vec![y]);
    assert!(s.bound.pieces.iter().all(|p| p.dimension == 0));
}

/// Ratio 1 (all physical stiffnesses equal) with unit normals is Σ = I: the response is
/// −Ḡ†w, the paper's particular solution.
#[test]
fn ratio_one_is_the_least_norm_solution() {
    let g = triangle();
    let w = [q("1/2"), q("-1"), q("1/3")];
    let iv = Intervals::ratio(&vec![q("1"); 6], &q("1"));
    let s = sharpened_bound(&g, &w, &iv).unwrap();
    assert_eq!(s.bound.vertices, vec![g.min_norm_solution(&w).unwrap()]);
}

/// Past the limit the enumeration refuses with a clear error; the LPs still work.
#[test]
fn the_vertex_enumeration_is_capped() {
    let g = grasp_int(&[(0, -2, 0, 1), (2, 1, -1, -1), (-2, 1, 1, -1), (1, 1, 0, -1)]);
    let w = [r(1), r(-2), r(1)];
    let iv = Intervals::ratio(&vec![r(1); 8], &r(10));
    let planned = state_systems(&iv, 3);
    let e = sharpened_bound_limited(&g, &w, &iv, planned - 1).unwrap_err();
    assert_eq!(
        e,
        StiffnessError::TooLarge {
            systems: planned,
            limit: planned - 1
        }
    );
    assert!(e.to_string().contains("check"));
    assert!(
        LiftedPieces::new(&g, &iv, &[w])
            .unwrap()
            .nonempty_topes()
            .count()
            > 0
    );
}
