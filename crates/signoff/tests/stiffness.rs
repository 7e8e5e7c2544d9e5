//! Sign-off over the stiffness-sharpened bound (`polybound_signoff::stiffness`) on generated
//! grasps with k = 2..5 contacts (2..4 for the three-sign-off nesting test) and two-vertex
//! wrench sets, against simpler routes:
//! - intervals [0, ∞]: exactly the unrestricted sign-off (basic solutions, no LP);
//! - nested intervals: nested decisions (Corollary 3.2) — m_i up, M_i and λ down;
//! - stiffnesses drawn inside the intervals over many decades (exact rationals 10^−6…10^6):
//!   their eq.-(25) responses at every wrench vertex respect the sharpened extremes and lie
//!   in the lifted pieces (an LP that does not use eq. 25).

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::response::response;
use polybound_geometry::stiffness::{Intervals, LiftedPieces};
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_signoff::stiffness::sign_off_sharpened;
use polybound_signoff::{sign_off, Setup};
use proptest::prelude::*;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

fn setup(
    cs: &[(i64, i64, i64, i64)],
    w: [[i64; 3]; 2],
    mu: i64,
    with_preload: bool,
) -> Setup<Rational> {
    let g = GraspMatrix::new(
        &cs.iter()
            .map(|&(px, py, nx, ny)| PointContact {
                position: [r(px), r(py)],
                normal: [r(nx), r(ny)],
            })
            .collect::<Vec<_>>(),
    );
    let k = cs.len();
    // A preload in equilibrium: the kernel of Ḡ, if any (its first basis vector), else none.
    let preload = with_preload
        .then(|| {
            let rows: Vec<Vec<Rational>> = (0..3)
                .map(|a| g.columns.iter().map(|c| c[a].clone()).collect())
                .collect();
            polybound_geometry::linalg::null_space(&rows, 2 * k)
                .into_iter()
                .next()
                .map(|v| {
                    (0..k)
                        .map(|i| [v[2 * i].clone(), v[2 * i + 1].clone()])
                        .collect()
                })
        })
        .flatten();
    let mut ws: Vec<[Rational; 3]> = w.iter().map(|x| [r(x[0]), r(x[1]), r(x[2])]).collect();
    ws.dedup();
    Setup {
        grasp: g,
        friction: vec![Rational::from_i64(mu) / r(4); k],
        preload,
        wrench_vertices: ws,
    }
}

fn contact() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-4i64..=4, -4i64..=4, -3i64..=3, -3i64..=3)
        .prop_filter("nonzero normal", |c| c.2 != 0 || c.3 != 0)
}

fn wrenches() -> impl Strategy<Value = [[i64; 3]; 2]> {
    (
        [-3i64..=3, -3i64..=3, -3i64..=3],
        [-3i64..=3, -3i64..=3, -3i64..=3],
    )
        .prop_map(|(a, b)| [a, b])
}

/// 10^e as an exact rational.
fn decade(e: i32) -> Rational {
    let ten = r(10);
    let mut x = r(1);
    for _ in 0..e.unsigned_abs() {
        x = x * &ten;
    }
    if e < 0 {
        r(1) / &x
    } else {
        x
    }
}

/// Intervals [10^a, 10^a·m] (m = 1 single value, m = 0 for ∞) per coordinate, and lo = 0
/// where a = −7.
fn intervals(n: usize, codes: &[(i32, u8)]) -> Intervals<Rational> {
    let (mut lo, mut hi) = (Vec::new(), Vec::new());
    for j in 0..n {
        let (a, m) = codes[j % codes.len()];
        let l = if a == -7 { r(0) } else { decade(a) };
        let h = match m {
            0 => None,
            m => Some(if l.is_zero() {
                decade(a + 7)
            } else {
                l.clone() * &r(m as i64)
            }),
        };
        lo.push(l);
        hi.push(h);
    }
    Intervals::new(lo, hi).unwrap()
}

/// The same intervals widened: lo divided by `f`, hi multiplied by `f` (∞ stays ∞; some
/// become ∞ where `open` says so).
fn widened(iv: &Intervals<Rational>, f: &Rational, open: &[bool]) -> Intervals<Rational> {
    Intervals::new(
        iv.lo.iter().map(|l| l.clone() / f).collect(),
        iv.hi
            .iter()
            .enumerate()
            .map(|(j, h)| {
                if open[j % open.len()] {
                    None
                } else {
                    h.clone().map(|h| h * f)
                }
            })
            .collect(),
    )
    .unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 8, .. ProptestConfig::default() })]

    /// [0, ∞] everywhere: the LP route decides exactly what the basic solutions decide.
    #[test]
    fn unrestricted_intervals_decide_as_the_unrestricted_sign_off(
        cs in prop::collection::vec(contact(), 2..=5),
        w in wrenches(),
        mu in 0i64..=6,
        pre in any::<bool>(),
    ) {
        let s = setup(&cs, w, mu, pre);
        let Ok(plain) = sign_off(&s) else { return Ok(()) };
        let (sharp, _) = sign_off_sharpened(&s, &Intervals::unrestricted(s.grasp.dim())).unwrap();
        for (a, b) in plain.extremes.iter().zip(&sharp.extremes) {
            prop_assert_eq!(&a.min_normal, &b.min_normal);
            prop_assert_eq!(&a.max_tangential, &b.max_tangential);
        }
        prop_assert_eq!(plain.passes(), sharp.passes());
        prop_assert_eq!(&plain.preload_scale, &sharp.preload_scale);
        let slack = |x: &polybound_signoff::Signoff<Rational>| x.evaluation.worst.as_ref().map(|v| (v.inequality, v.slack.clone()));
        prop_assert_eq!(slack(&plain), slack(&sharp));
        for (a, b) in plain.evaluation.per_contact.iter().zip(&sharp.evaluation.per_contact) {
            prop_assert_eq!(a.is_none(), b.is_none());
        }
    }

    /// Corollary 3.2 for the decisions: inside nested intervals m_i can only rise, M_i and
    /// the least preload scale only fall, a pass stays a pass.
    #[test]
    fn nested_intervals_give_nested_decisions(
        cs in prop::collection::vec(contact(), 2..=4),
        w in wrenches(),
        mu in 1i64..=6,
        codes in prop::collection::vec((-7i32..=6, 0u8..=10), 1..=10),
        open in prop::collection::vec(any::<bool>(), 1..=10),
        f in 1i64..=100,
    ) {
        let s = setup(&cs, w, mu, true);
        if sign_off(&s).is_err() { return Ok(()) }
        let inner = intervals(s.grasp.dim(), &codes);
        let outer = widened(&inner, &r(f), &open);
        prop_assert!(inner.is_subset_of(&outer));
        let (i, _) = sign_off_sharpened(&s, &inner).unwrap();
        let (o, _) = sign_off_sharpened(&s, &outer).unwrap();
        let (u, _) = sign_off_sharpened(&s, &Intervals::unrestricted(s.grasp.dim())).unwrap();
        for c in 0..cs.len() {
            prop_assert!(i.extremes[c].min_normal >= o.extremes[c].min_normal);
            prop_assert!(o.extremes[c].min_normal >= u.extremes[c].min_normal);
            prop_assert!(i.extremes[c].max_tangential <= o.extremes[c].max_tangential);
            prop_assert!(o.extremes[c].max_tangential <= u.extremes[c].max_tangential);
        }
        if o.passes() { prop_assert!(i.passes()); }
        if let (Some(a), Some(b)) = (&i.preload_scale, &o.preload_scale) {
            prop_assert!(a.least <= b.least);
        }
        if o.preload_scale.is_some() { prop_assert!(i.preload_scale.is_some()); }
    }

    /// Stiffnesses inside the intervals, spread over twelve decades: at every wrench vertex
    /// the eq.-(25) response lies in the lifted pieces and within the sharpened extremes.
    #[test]
    fn random_stiffness_lands_inside_the_sharpened_bound(
        cs in prop::collection::vec(contact(), 2..=5),
        w in wrenches(),
        mu in 1i64..=6,
        codes in prop::collection::vec((-7i32..=6, 0u8..=10), 1..=10),
        picks in prop::collection::vec((0u32..=1000, -6i32..=6), 10),
    ) {
        let s = setup(&cs, w, mu, false);
        if sign_off(&s).is_err() { return Ok(()) }
        let iv = intervals(s.grasp.dim(), &codes);
        let sigma: Vec<Rational> = (0..iv.len())
            .map(|j| {
                let (t, e) = picks[j % picks.len()];
                let t = r(t as i64) / r(1000);
                match &iv.hi[j] {
                    // lo + t (hi − lo), or a positive point when that is 0
                    Some(h) => {
                        let x = iv.lo[j].clone() + (h.clone() - &iv.lo[j]) * &t;
                        if x.is_zero() { h.clone() * &decade(-3) } else { x }
                    }
                    // ∞: lo times up to 10^6, or 10^e from lo = 0
                    None if iv.lo[j].is_zero() => decade(e),
                    None => iv.lo[j].clone() * &decade(e.abs()),
                }
            })
            .collect();
        prop_assert!(iv.contains(&sigma), "{:?} not in {:?}", sigma, iv);
        let (sh, _) = sign_off_sharpened(&s, &iv).unwrap();
        let lifted = LiftedPieces::new(&s.grasp, &iv, &s.wrench_vertices).unwrap();
        for wv in &s.wrench_vertices {
            let y = response(&s.grasp, &sigma, wv).unwrap();
            prop_assert!(lifted.contains(&y).is_some(), "response {:?} outside P̄_S", y);
            for c in 0..cs.len() {
                prop_assert!(y[2 * c + 1] >= sh.extremes[c].min_normal);
                prop_assert!(y[2 * c].abs() <= sh.extremes[c].max_tangential);
            }
        }
    }
}
