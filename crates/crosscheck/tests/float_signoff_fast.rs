//! The streaming float sign-off (`polybound_float::signoff::stream`) against the materialised
//! one (`signoff::sign_off`): wherever the fast path answers, the same report bit for bit —
//! every value the results name, their positions in the full list, the counts, verdicts,
//! scales, rule (18), the stiffness witness and the tolerances; where it errs, the same
//! error. Generic random grasps (it must answer), grids with exact degeneracies (it may
//! decline; the answers must still agree), every planar fixture, and a constructed near-tie
//! (it must decline).

use polybound_float::signoff::stream::{fast_sign_off, FastFloatSignoff};
use polybound_float::signoff::{self as fs, FloatSetup, FloatSignoff, SignoffError};
use polybound_float::{FloatGrasp, Tolerances};

const TOL: Tolerances = Tolerances { rel: 1e-9 };

/// A small LCG, uniform in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() * n as f64) as usize % n
    }
}

/// Debug text distinguishes every double (shortest round trip, −0 included): equal text is
/// equal bits.
fn text<T: std::fmt::Debug>(x: &T) -> String {
    format!("{x:?}")
}

/// Asserts that the fast sign-off is the full one: named vertices are the full list's at
/// their indices, indices ascending, and every result equal once the fast path's vertex
/// references are mapped through `index`.
fn assert_same(full: &FloatSignoff, fast: &FastFloatSignoff, what: &str) {
    let f = &fast.signoff;
    assert_eq!(
        fast.vertex_count,
        full.vertices.len(),
        "{what}: vertex count"
    );
    assert_eq!(fast.index.len(), f.vertices.len(), "{what}");
    assert!(
        fast.index.windows(2).all(|w| w[0] < w[1]),
        "{what}: list order"
    );
    for (v, &i) in f.vertices.iter().zip(&fast.index) {
        assert_eq!(text(v), text(&full.vertices[i]), "{what}: vertex {i}");
    }
    let map = |i: usize| fast.index[i];
    let mut ext = f.extremes.clone();
    for e in &mut ext {
        e.min_normal_at = map(e.min_normal_at);
        e.max_tangential_at = map(e.max_tangential_at);
    }
    assert_eq!(text(&ext), text(&full.extremes), "{what}: extremes");
    let mut ev = f.evaluation.clone();
    for v in ev
        .per_contact
        .iter_mut()
        .flatten()
        .chain(ev.worst.iter_mut())
    {
        v.vertex = map(v.vertex);
    }
    assert_eq!(text(&ev), text(&full.evaluation), "{what}: evaluation");
    assert_eq!(
        text(&f.preload_scale),
        text(&full.preload_scale),
        "{what}: scale"
    );
    assert_eq!(
        text(&f.lemma_5_1),
        text(&full.lemma_5_1),
        "{what}: rule (18)"
    );
    assert_eq!(
        text(&f.stiffness_witness),
        text(&full.stiffness_witness),
        "{what}: witness"
    );
    assert_eq!(
        text(&f.tolerances),
        text(&full.tolerances),
        "{what}: tolerances"
    );
}

#[derive(Debug, PartialEq)]
enum Outcome {
    Answered { passes: bool },
    Declined,
    Error,
}

/// Runs both routes; asserts agreement where the fast path answers or errs.
fn compare(s: &FloatSetup, what: &str) -> Outcome {
    let full = fs::sign_off(s, &TOL);
    match fast_sign_off(s, &TOL) {
        Err(e) => {
            eprintln!("{what}: both routes err: {e}");
            assert_eq!(Err::<(), SignoffError>(e), full.map(|_| ()), "{what}");
            Outcome::Error
        }
        Ok(None) => Outcome::Declined,
        Ok(Some(fast)) => {
            let full = full.unwrap_or_else(|e| panic!("{what}: the full route errs: {e}"));
            assert_same(&full, &fast, what);
            Outcome::Answered {
                passes: full.passes(),
            }
        }
    }
}

const DIRS: [[f64; 2]; 8] = [
    [1.0, 0.0],
    [1.0, 1.0],
    [0.0, 1.0],
    [-1.0, 1.0],
    [-1.0, 0.0],
    [-1.0, -1.0],
    [0.0, -1.0],
    [1.0, -1.0],
];

/// A random setup: k contacts, 1–3 wrench vertices, μ from {0, 0.3, 0.5, 1, 2} per contact
/// (or one μ for all), no preload or an arbitrary one (the sign-off takes it as given);
/// `grid`: integer positions in [−2, 2]², axis and diagonal normals, integer wrenches.
fn setup(rng: &mut Rng, k: usize, grid: bool) -> FloatSetup {
    let coord = |rng: &mut Rng| {
        if grid {
            rng.below(5) as f64 - 2.0
        } else {
            rng.next() * 2.0 - 1.0
        }
    };
    let positions = (0..k).map(|_| [coord(rng), coord(rng)]).collect();
    let normals = (0..k)
        .map(|_| {
            if grid {
                DIRS[rng.below(8)]
            } else {
                let a = rng.next() * std::f64::consts::TAU;
                let l = 0.5 + rng.next();
                [l * a.cos(), l * a.sin()]
            }
        })
        .collect();
    let mus = [0.0, 0.3, 0.5, 1.0, 2.0];
    let one = rng.next() < 0.3;
    let first = mus[rng.below(5)];
    let friction: Vec<f64> = (0..k)
        .map(|_| if one { first } else { mus[rng.below(5)] })
        .collect();
    let strong = !grid && rng.next() < 0.3;
    // a large normal preload (not in equilibrium: the sign-off takes it as given) and
    // μ > 0: most of these pass
    let friction: Vec<f64> = if strong {
        friction.into_iter().map(|m| m.max(0.3)).collect()
    } else {
        friction
    };
    let preload = if strong {
        Some(vec![[0.0, 1e3]; k])
    } else {
        (rng.next() < 0.5).then(|| {
            let big = 1.0 + 10.0 * rng.next();
            (0..k)
                .map(|_| {
                    [
                        (rng.next() - 0.5) * big,
                        if grid {
                            rng.below(4) as f64
                        } else {
                            (rng.next() - 0.2) * big
                        },
                    ]
                })
                .collect()
        })
    };
    let wrench_vertices = (0..1 + rng.below(3))
        .map(|_| [coord(rng), coord(rng), coord(rng)])
        .collect();
    FloatSetup {
        grasp: FloatGrasp { positions, normals },
        friction,
        preload,
        wrench_vertices,
    }
}

/// Generic grasps, k = 3 … 25: the fast path answers on every one (no exact degeneracy, no
/// near-tie at this density) and equals the full route; both verdicts occur.
#[test]
fn equals_the_materialised_route_on_generic_grasps() {
    let mut rng = Rng(0x5eed_0001);
    let (mut answered, mut pass, mut fail, mut errors) = (0, 0, 0, 0);
    for case in 0..60 {
        let k = 3 + case % 23;
        let s = setup(&mut rng, k, false);
        match compare(&s, &format!("generic case {case} (k = {k})")) {
            Outcome::Answered { passes } => {
                answered += 1;
                if passes {
                    pass += 1
                } else {
                    fail += 1
                }
            }
            Outcome::Error => errors += 1,
            Outcome::Declined => panic!("generic case {case} (k = {k}) declined"),
        }
    }
    // (an error is the same error from both routes, e.g. a preload scale beyond f64)
    assert!(
        answered >= 55 && answered + errors == 60,
        "{answered} answered"
    );
    assert!(pass > 0 && fail > 0, "pass {pass}, fail {fail}");
}

/// Grids: exact degeneracies (many bases per vertex, snapped zeros, equal slacks). Where
/// the fast path answers it equals the full route; it must answer on most of them (the
/// degenerate clusters are merged by the route's own rule, not declined).
#[test]
fn equals_the_materialised_route_on_grids() {
    let mut rng = Rng(0x5eed_0002);
    let (mut answered, mut declined, mut errors, mut merged) = (0, 0, 0, 0);
    for case in 0..80 {
        let k = 3 + case % 10;
        let s = setup(&mut rng, k, true);
        match compare(&s, &format!("grid case {case} (k = {k})")) {
            Outcome::Answered { .. } => {
                answered += 1;
                // degenerate vertices (several bases each) were merged
                let solutions: usize = s
                    .wrench_vertices
                    .iter()
                    .map(|&w| {
                        polybound_float::basic_solutions(&s.grasp, w, &TOL)
                            .unwrap()
                            .len()
                    })
                    .sum();
                let vertices = fs::vertices(&s.grasp, &s.wrench_vertices, &TOL)
                    .unwrap()
                    .len();
                merged += (solutions > vertices) as usize;
            }
            Outcome::Declined => declined += 1,
            Outcome::Error => errors += 1,
        }
    }
    eprintln!(
        "grids: {answered} answered ({merged} with merged vertices), {declined} declined, {errors} errors"
    );
    assert!(
        answered >= 70,
        "{answered} answered, {declined} declined, {errors} errors"
    );
    assert!(merged >= 35, "only {merged} grids with degenerate vertices");
}

/// Every planar fixture the float engine accepts (files with stiffness knowledge are refused
/// by `float_setup`): the fast path answers or declines, and answers agree.
#[test]
fn equals_the_materialised_route_on_every_fixture() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let mut files = Vec::new();
    let mut dirs = vec![root];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "json") {
                files.push(p);
            }
        }
    }
    files.sort();
    let (mut compared, mut answered) = (0, 0);
    for f in &files {
        let text = std::fs::read_to_string(f).unwrap();
        let Ok(g) = polybound_model::parse_grasp(&text) else {
            continue;
        };
        let Ok(s) = polybound_core::float_signoff::float_setup(&g, "check") else {
            continue;
        };
        compared += 1;
        if matches!(
            compare(&s, &f.display().to_string()),
            Outcome::Answered { .. }
        ) {
            answered += 1;
        }
    }
    eprintln!("fixtures: {answered} of {compared} answered");
    // 12 planar fixtures, 5 of them with stiffness knowledge (refused by the float engine)
    assert!(compared >= 7, "{compared} fixtures compared");
    assert!(
        answered >= compared / 2,
        "{answered} of {compared} answered"
    );
}

/// A chain of near-ties the route breaks by its scan order. Without a preload every slack
/// is linear in w, so the wrench set {w, (1 + η)w, (1 + 2η)w} repeats each vertex's slack
/// s as s, (1 + η)s, (1 + 2η)s at three list positions. With |s|η = 0.6τ at contact 1's
/// worst violation no cluster of these three is both within τ and farther than τ from the
/// rest: the scan order decides, and the fast path must decline. With |s|η = 10τ it must
/// answer (each a cluster of its own), and equal the full route.
#[test]
fn declines_on_a_constructed_near_tie() {
    let mut rng = Rng(0x5eed_0003);
    let mut constructed = 0;
    for _ in 0..50 {
        let k = 4 + rng.below(3);
        let mut s = setup(&mut rng, k, false);
        s.preload = None;
        s.friction = vec![0.5; k];
        let w = s.wrench_vertices[0];
        s.wrench_vertices = vec![w];
        let Ok(base) = fs::sign_off(&s, &TOL) else {
            continue;
        };
        let Some(worst) = base.evaluation.per_contact[0].clone() else {
            continue;
        };
        let tau = base.tolerances.slack[0];
        let make = |step: f64| {
            let eta = step / worst.slack.abs();
            FloatSetup {
                wrench_vertices: vec![
                    w,
                    w.map(|x| x * (1.0 + eta)),
                    w.map(|x| x * (1.0 + 2.0 * eta)),
                ],
                ..s.clone()
            }
        };
        if compare(&s, "one wrench") == Outcome::Declined {
            // this grasp has a near-tie of its own
            continue;
        }
        let inside = make(0.6 * tau);
        let full = fs::sign_off(&inside, &TOL).unwrap();
        let v = full.evaluation.per_contact[0].as_ref().unwrap();
        assert_eq!(v.inequality, worst.inequality);
        assert!((v.slack - worst.slack).abs() <= 2.0 * tau);
        assert_eq!(fast_sign_off(&inside, &TOL).unwrap(), None, "τ = {tau}");
        let outside = make(10.0 * tau);
        assert!(
            matches!(
                compare(&outside, "steps of 10τ"),
                Outcome::Answered { passes: false }
            ),
            "outside the window the fast path answers"
        );
        constructed += 1;
        if constructed == 3 {
            break;
        }
    }
    assert_eq!(constructed, 3, "no near-tie constructed");
}

/// An unbalanced wrench vertex, invalid friction: the same errors as the full route.
#[test]
fn errs_as_the_materialised_route() {
    // all contacts at one point: rank 2, and a torque the contacts cannot balance
    let g = FloatGrasp {
        positions: vec![[0.0, 0.0]; 3],
        normals: vec![[1.0, 0.0], [0.0, 1.0], [-1.0, -1.0]],
    };
    let s = FloatSetup {
        grasp: g.clone(),
        friction: vec![0.5; 3],
        preload: None,
        wrench_vertices: vec![[0.0, 0.0, 1.0]],
    };
    assert!(matches!(
        fast_sign_off(&s, &TOL),
        Err(SignoffError::Unbalanced {
            wrench_vertex: 0,
            ..
        })
    ));
    assert_eq!(compare(&s, "unbalanced"), Outcome::Error);
    let bad = FloatSetup {
        friction: vec![-1.0, 0.5, 0.5],
        ..s.clone()
    };
    assert_eq!(compare(&bad, "negative friction"), Outcome::Error);
    // rank 2 but balanced: declined (the full route handles rank 2)
    let balanced = FloatSetup {
        wrench_vertices: vec![[1.0, 0.0, 0.0]],
        ..s
    };
    assert_eq!(fast_sign_off(&balanced, &TOL).unwrap(), None);
}

/// More of the same, larger and denser: 600 generic and grid setups with k up to 30 and
/// 1–3 wrench vertices, plus near-degenerate grids (every coordinate moved by ~1e-12, so
/// exact degeneracies become near-ties of every kind). Agreement wherever the fast path
/// answers; how often it declines is printed.
#[test]
#[ignore = "slow (about a minute in release): run with --ignored when changing crates/float/src/signoff/stream/"]
fn stress_equals_the_materialised_route() {
    let mut rng = Rng(0x5eed_0004);
    let (mut answered, mut declined, mut errors) = (0, [0; 3], 0);
    for case in 0..600 {
        let k = 3 + case % 28;
        let kind = case % 3;
        let mut s = setup(&mut rng, k, kind != 0);
        if kind == 2 {
            for p in s
                .grasp
                .positions
                .iter_mut()
                .chain(s.grasp.normals.iter_mut())
            {
                for x in p.iter_mut() {
                    *x += (rng.next() - 0.5) * 1e-12;
                }
            }
        }
        match compare(&s, &format!("stress case {case} (k = {k}, kind {kind})")) {
            Outcome::Answered { .. } => answered += 1,
            Outcome::Declined => declined[kind] += 1,
            Outcome::Error => errors += 1,
        }
    }
    eprintln!(
        "stress: {answered} answered, declined (generic, grid, near-grid) {declined:?}, {errors} errors"
    );
    assert!(answered >= 300, "{answered} answered");
}

/// Without the witness and the positions (`check --summary`, `--batch`) the streaming path
/// gives the full run's verdict, extremes, evaluation, counts, scales and rule (18) — only
/// the witness is `None` and the indices 0 — on generic grasps and grids, passing and
/// failing.
#[test]
fn summary_options_change_only_the_witness_and_the_positions() {
    use polybound_float::signoff::stream::{fast_sign_off_with, FloatFastOptions};
    let tol = Tolerances::default();
    let lean = FloatFastOptions {
        witness: false,
        positions: false,
    };
    let mut rng = Rng(0x5eed_0007);
    let (mut compared, mut failing) = (0, 0);
    for case in 0..30 {
        let s = setup(&mut rng, 3 + case % 12, case % 3 == 2);
        let (Ok(Some(full)), Ok(Some(summary))) =
            (fast_sign_off(&s, &tol), fast_sign_off_with(&s, &tol, lean))
        else {
            continue;
        };
        compared += 1;
        let (f, m) = (&full.signoff, &summary.signoff);
        assert_eq!(text(&f.extremes), text(&m.extremes), "case {case}");
        assert_eq!(text(&f.evaluation), text(&m.evaluation), "case {case}");
        assert_eq!(
            text(&f.preload_scale),
            text(&m.preload_scale),
            "case {case}"
        );
        assert_eq!(text(&f.lemma_5_1), text(&m.lemma_5_1), "case {case}");
        assert_eq!(text(&f.vertices), text(&m.vertices), "case {case}");
        assert_eq!(full.vertex_count, summary.vertex_count);
        assert!(m.stiffness_witness.is_none());
        assert!(summary.index.iter().all(|&i| i == 0));
        if f.evaluation.worst.is_some() {
            failing += 1;
            assert!(f.stiffness_witness.is_some(), "case {case}");
        }
    }
    assert!(
        compared >= 25 && failing > 0,
        "{compared} compared, {failing} failing"
    );
}
