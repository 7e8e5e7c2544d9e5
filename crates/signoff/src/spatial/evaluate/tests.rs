//! Unit tests of the spatial evaluation (crates/signoff/src/spatial/evaluate.rs).

use super::*;
use polybound_exact::Rational;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}
fn unit() -> Frame<Rational> {
    Frame {
        u: [r(1), r(0), r(0)],
        v: [r(0), r(1), r(0)],
        n: [r(0), r(0), r(1)],
    }
}
fn circ(mu: i64) -> Prepared<Rational> {
    Prepared::new(&Cone::Circular { mu: r(mu) }, &unit())
}
fn vertex(y: [i64; 3]) -> SetVertex<Rational> {
    SetVertex {
        wrench: 0,
        basis: vec![],
        y: y.iter().map(|&v| r(v)).collect(),
    }
}
fn scale(
    p: &Prepared<Rational>,
    f0: [i64; 3],
    ys: &[[i64; 3]],
) -> Option<(String, Option<String>)> {
    let vs: Vec<_> = ys.iter().map(|&y| vertex(y)).collect();
    let f0 = [[r(f0[0]), r(f0[1]), r(f0[2])]];
    preload_scale(std::slice::from_ref(p), None, &vs, &f0)
        .unwrap()
        .map(|s| {
            (
                root_text(&s.least, None).unwrap(),
                s.greatest.map(|g| root_text(&g, None).unwrap()),
            )
        })
}

#[test]
fn circular_scales_by_hand() {
    let p = circ(1);
    // f = λ(0,0,1) + y, μ = 1: y = (2,0,0) needs λ ≥ 2; y = (3,4,−1) needs λ − 1 ≥ 5;
    // y = (1,1,0) needs λ ≥ √2; the largest of these is 6.
    assert_eq!(scale(&p, [0, 0, 1], &[[2, 0, 0]]), Some(("2".into(), None)));
    assert_eq!(
        scale(&p, [0, 0, 1], &[[3, 4, -1]]),
        Some(("6".into(), None))
    );
    assert_eq!(
        scale(&p, [0, 0, 1], &[[1, 1, 0]]),
        Some(("sqrt(2)".into(), None))
    );
    assert_eq!(
        scale(&p, [0, 0, 1], &[[1, 1, 0], [3, 4, -1], [2, 0, 0]]),
        Some(("6".into(), None))
    );
    // f = λ(1,0,2) + (0,3,0), μ = 1: λ² + 9 ≤ 4λ² ⇔ λ ≥ √3.
    assert_eq!(
        scale(&p, [1, 0, 2], &[[0, 3, 0]]),
        Some(("sqrt(3)".into(), None))
    );
    // f = λ(1,0,2) + (1,0,0): (λ+1)² ≤ 4λ² ⇔ λ ≥ 1 (the other root −1/3 is on the
    // mirrored nappe).
    assert_eq!(scale(&p, [1, 0, 2], &[[1, 0, 0]]), Some(("1".into(), None)));
    // A preload outside the cone, (2,0,1): f = (2λ, 0, λ+1) needs 2λ ≤ λ+1: [0, 1].
    assert_eq!(
        scale(&p, [2, 0, 1], &[[0, 0, 1]]),
        Some(("0".into(), Some("1".into())))
    );
    // … and with y = 0 only λ = 0 (λa is outside for every λ > 0).
    assert_eq!(
        scale(&p, [2, 0, 1], &[[0, 0, 0]]),
        Some(("0".into(), Some("0".into())))
    );
    // … and with y = (0,0,−1) nothing: λ = 0 separates, λ > 0 slips.
    assert_eq!(scale(&p, [2, 0, 1], &[[0, 0, -1]]), None);
    // On the boundary, a = (1,0,1): f = (λ, 1, λ): λ² + 1 ≤ λ²: never.
    assert_eq!(scale(&p, [1, 0, 1], &[[0, 1, 0]]), None);
    // … f = (λ, 0, λ + 1): λ² ≤ (λ+1)² ⇔ λ ≥ −1/2: every λ ≥ 0.
    assert_eq!(scale(&p, [1, 0, 1], &[[0, 0, 1]]), Some(("0".into(), None)));
    // No preload: 0 when y passes, nothing otherwise.
    assert_eq!(scale(&p, [0, 0, 0], &[[1, 0, 1]]), Some(("0".into(), None)));
    assert_eq!(scale(&p, [0, 0, 0], &[[2, 0, 1]]), None);
    // μ = 2, f = λ(0,0,1) + (1,1,1): 2 ≤ 4(λ+1)² ⇔ λ ≥ √2/2 − 1 < 0: 0.
    assert_eq!(
        scale(&circ(2), [0, 0, 1], &[[1, 1, 1]]),
        Some(("0".into(), None))
    );
    // μ = 2, f = λ(0,0,1) + (3,0,−1): 9 ≤ 4(λ−1)² ⇔ λ ≥ 5/2.
    assert_eq!(
        scale(&circ(2), [0, 0, 1], &[[3, 0, -1]]),
        Some(("5/2".into(), None))
    );
    // μ = 3, f = λ(1,0,1) + (0,1,0): λ² + 1 ≤ 9λ² ⇔ λ ≥ 1/√8 = (1/4)√2.
    assert_eq!(
        scale(&circ(3), [1, 0, 1], &[[0, 1, 0]]),
        Some(("1/4*sqrt(2)".into(), None))
    );
}

#[test]
fn frictionless_and_pyramid_scales_by_hand() {
    let fr = Prepared::new(&Cone::<Rational>::Frictionless, &unit());
    assert_eq!(
        scale(&fr, [0, 0, 2], &[[0, 0, -3]]),
        Some(("3/2".into(), None))
    );
    // A tangential preload on a frictionless contact passes only at λ = 0.
    assert_eq!(
        scale(&fr, [1, 0, 2], &[[0, 0, 3]]),
        Some(("0".into(), Some("0".into())))
    );
    // The square pyramid (N = 4): generators μ(±1, 0, ·), μ(0, ±1, ·) + n, so its faces
    // are ±α_u ± α_v ≤ μα_n (face 1: h = (s0 − s1, c1 − c0, μ(c0 s1 − s0 c1)) =
    // (−1, −1, μ)). μ = 1, f = λ(0,0,1) + (1,1,0) needs 2 ≤ λ (the circle needed √2).
    let py = Prepared::new(&Cone::Pyramid { mu: r(1), sides: 4 }, &unit());
    assert_eq!(
        scale(&py, [0, 0, 1], &[[1, 1, 0]]),
        Some(("2".into(), None))
    );
    assert_eq!(
        scale(&py, [0, 0, 1], &[[1, 0, 0]]),
        Some(("1".into(), None))
    );
}

#[test]
fn rule_18_squared_by_hand() {
    let p = [circ(2)];
    let e = [Extremes3 {
        min_normal: r(-1),
        min_normal_at: 0,
        max_tangential_squared: r(9),
        max_tangential_squared_at: 0,
    }];
    // μ = 2, M = 3, m = −1, no preload: printed 2·3/2 = 3 → 9; proved 2·max(1, 3/2) = 3
    // → 9.
    let l = &lemma_5_1_squared(&p, &e, None)[0];
    assert_eq!(l.s_squared, Some(r(0)));
    assert_eq!(
        root_text(l.printed_squared.as_ref().unwrap(), None).unwrap(),
        "9"
    );
    assert_eq!(
        root_text(l.as_proved_squared.as_ref().unwrap(), None).unwrap(),
        "9"
    );
    // Preload (1, 0, 1): s = 1/2 exactly (σ = 1/4): thresholds double → 36.
    let f0 = [[r(1), r(0), r(1)]];
    let l = &lemma_5_1_squared(&p, &e, Some(&f0))[0];
    assert_eq!(l.s_squared, Some(Rational::new(1.into(), 4.into())));
    assert_eq!(
        root_text(l.printed_squared.as_ref().unwrap(), None).unwrap(),
        "36"
    );
    // Preload (1, 1, 1): σ = 2/4 = 1/2, s = √2/2, θ² = 9/(1 − √2/2)² = 9·(6 + 4√2)
    // = 54 + 36√2.
    let f0 = [[r(1), r(1), r(1)]];
    let l = &lemma_5_1_squared(&p, &e, Some(&f0))[0];
    assert_eq!(
        root_text(l.printed_squared.as_ref().unwrap(), None).unwrap(),
        "54+36*sqrt(2)"
    );
    // m dominates: m = −4, M = 1, μ = 2: printed (2·4/2)² = 16, proved (2·4)² = 64.
    let e2 = [Extremes3 {
        min_normal: r(-4),
        min_normal_at: 0,
        max_tangential_squared: r(1),
        max_tangential_squared_at: 0,
    }];
    let l = &lemma_5_1_squared(&p, &e2, None)[0];
    assert_eq!(
        root_text(l.printed_squared.as_ref().unwrap(), None).unwrap(),
        "16"
    );
    assert_eq!(
        root_text(l.as_proved_squared.as_ref().unwrap(), None).unwrap(),
        "64"
    );
    // s ≥ 1 and f0_n ≤ 0: no threshold.
    let f0 = [[r(2), r(0), r(1)]];
    assert!(lemma_5_1_squared(&p, &e, Some(&f0))[0]
        .printed_squared
        .is_none());
    let f0 = [[r(0), r(0), r(0)]];
    assert!(lemma_5_1_squared(&p, &e, Some(&f0))[0].s_squared.is_none());
}

#[test]
fn separations_come_before_slips() {
    let p = [circ(1)];
    let vs = [vertex([10, 0, 1]), vertex([0, 0, -1])];
    let e = evaluate(&p, None, &vs, &[[r(0), r(0), r(0)]]);
    let w = e.worst.unwrap();
    assert_eq!((w.vertex, w.inequality), (1, Violated::Normal));
    assert_eq!(w.slack, Some(r(-1)));
    // vertex 0 slips (slack 1 − 100), vertex 1 separates; (0,0,−1) is in the mirrored
    // nappe, so its circle holds: 2 triples.
    assert_eq!(e.violations, 2);
}
