//! Sign-off over the stiffness-sharpened bound (`polybound_signoff::stiffness`) on generated
//! grasps with k = 2..5 contacts (2..4 for the three-sign-off nesting test) and two-vertex
//! wrench sets, against simpler routes:
//! - intervals [0, ∞]: exactly the unrestricted sign-off (basic solutions, no LP);
//! - nested intervals: nested decisions (Corollary 3.2) — m_i up, M_i and λ down;
//! - stiffnesses drawn inside the intervals over many decades (exact rationals 10^−6…10^6):
//!   their eq.-(25) responses at every wrench vertex respect the sharpened extremes and lie
//!   in the lifted pieces (an LP that does not use eq. 25);
//! - finite intervals (k = 2..4): the eq.-(25) responses at the 2^(2k) corners of the box
//!   attain m_i and M_i exactly, and no corner or interior sample beats them.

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
        x *= &ten;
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

/// Finite intervals [a_j, b_j] with 0 < a_j = n/d (n ∈ 1..=8, d ∈ 1..=4) and b_j = a_j·m
/// (m ∈ 1..=8; m = 1 pins σ_j), one code per coordinate (cycled).
fn finite_intervals(n: usize, codes: &[(i64, i64, i64)]) -> Intervals<Rational> {
    let (mut lo, mut hi) = (Vec::new(), Vec::new());
    for j in 0..n {
        let (num, den, m) = codes[j % codes.len()];
        let a = r(num) / r(den);
        hi.push(Some(a.clone() * &r(m)));
        lo.push(a);
    }
    Intervals::new(lo, hi).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    /// The sharpened extremes are *attained* by sampling stiffnesses at the corners of a
    /// finite box — exactly, gap 0 — and no sample (corner or interior) beats them.
    ///
    /// Why the corners suffice when every 0 < a_j ≤ b_j < ∞ (and W = conv of the vertices):
    /// - P̄_S(W) is then exactly the set of eq.-(25) responses {y(Σ, w) : Σ ∈ box, w ∈ W}: the
    ///   map is continuous on the compact box × W (ḠΣḠᵀ is positive definite on range Ḡ
    ///   with eigenvalues bounded below by min a_j), so its image is already closed and the
    ///   closure in P̄_S adds nothing. So m_i and M_i are a min / max of y(Σ, w) over box × W.
    /// - For fixed Σ, y is linear in w: the extreme over W is at a wrench vertex.
    /// - For fixed w and all σ but σ_j = s fixed, (p, y_j) solves the square system
    ///   Σ_{i≠j} σ_i ḡ_i ḡ_iᵀ p + ḡ_j y_j = −w, y_j − s ḡ_j·p = 0 (plus u·p = 0, Ḡᵀu = 0,
    ///   when rank Ḡ = 2), where s occurs in one row only: by Cramer every unknown, hence
    ///   every linear form ℓ(y), is (α + βs)/(γ + δs) with γ + δs ≠ 0 on s > 0 (the solution
    ///   is unique) — monotone in s on [a_j, b_j]. Starting from a maximiser of ℓ(y) over
    ///   the box (continuity, compactness), moving each σ_j in turn to its better end never
    ///   decreases ℓ: some corner attains the max.
    /// So min over corners × wrench vertices of Δα_n = m_i and max of |Δα_t| = M_i, exactly.
    /// Interior points (t ∈ [0, 1] along each interval) can only be as good, never better.
    #[test]
    fn box_corners_attain_the_sharpened_extremes(
        cs in prop::collection::vec(contact(), 2..=4),
        w in wrenches(),
        mu in 1i64..=6,
        codes in prop::collection::vec((1i64..=8, 1i64..=4, 1i64..=8), 1..=8),
        interior in prop::collection::vec(prop::collection::vec(0i64..=1000, 8), 16),
    ) {
        let s = setup(&cs, w, mu, false);
        if sign_off(&s).is_err() { return Ok(()) }
        let n = s.grasp.dim();
        let k = cs.len();
        let iv = finite_intervals(n, &codes);
        let (sh, _) = sign_off_sharpened(&s, &iv).unwrap();

        // Stiffness samples: all 2^n corners (n = 2k ≤ 8), then points lo + t(hi − lo).
        let hi = |j: usize| iv.hi[j].clone().unwrap();
        let mut samples: Vec<Vec<Rational>> = (0u32..1 << n)
            .map(|bits| (0..n).map(|j| if bits >> j & 1 == 1 { hi(j) } else { iv.lo[j].clone() }).collect())
            .collect();
        let corners = samples.len();
        for ts in &interior {
            samples.push((0..n).map(|j| {
                let t = r(ts[j]) / r(1000);
                iv.lo[j].clone() + (hi(j) - &iv.lo[j]) * &t
            }).collect());
        }

        // Best min Δα_n and max |Δα_t| per contact over the corners, and over everything.
        let mut corner_min: Vec<Option<Rational>> = vec![None; k];
        let mut corner_max: Vec<Option<Rational>> = vec![None; k];
        for (idx, sigma) in samples.iter().enumerate() {
            prop_assert!(iv.contains(sigma));
            for wv in &s.wrench_vertices {
                let y = response(&s.grasp, sigma, wv).unwrap();
                for c in 0..k {
                    let (t, nn) = (y[2 * c].abs(), y[2 * c + 1].clone());
                    // (1) no sample beats the exact extremes
                    prop_assert!(nn >= sh.extremes[c].min_normal,
                        "contact {}: Δα_n = {} < m_i = {} at σ = {:?}", c, nn, sh.extremes[c].min_normal, sigma);
                    prop_assert!(t <= sh.extremes[c].max_tangential,
                        "contact {}: |Δα_t| = {} > M_i = {} at σ = {:?}", c, t, sh.extremes[c].max_tangential, sigma);
                    if idx < corners {
                        if corner_min[c].as_ref().is_none_or(|m| nn < *m) { corner_min[c] = Some(nn); }
                        if corner_max[c].as_ref().is_none_or(|m| t > *m) { corner_max[c] = Some(t); }
                    }
                }
            }
        }
        // (2) the corners attain them: relative gap 0 (see the doc comment for why).
        for c in 0..k {
            prop_assert_eq!(corner_min[c].as_ref(), Some(&sh.extremes[c].min_normal), "m_{} not attained at a corner", c);
            prop_assert_eq!(corner_max[c].as_ref(), Some(&sh.extremes[c].max_tangential), "M_{} not attained at a corner", c);
        }
    }
}
