//! Unit tests of the float sign-off route of the core (crates/core/src/float_signoff/).
//!
//! The float sign-off against the exact one: on random rational grasps (proptest) and on
//! the exact value grammar of printed doubles.
use super::*;
use crate::check::{check_report, setup, CheckOptions};
use crate::preload::{preload_report, PreloadOptions};
use crate::Engine;
use polybound_exact::{parse_number, OrderedField, Rational};
use polybound_model::parse_grasp;
use polybound_signoff::{vertices, Inequality};
use proptest::prelude::*;

fn to_f64(s: &str) -> f64 {
    floats::to_f64(&parse_number(s).unwrap().value)
}

/// The report of the materialised route, by `report` on `signoff::sign_off`.
fn materialised_report(g: &Grasp<Quadratic>) -> CheckReport<f64> {
    let s = float_setup(g, "check").unwrap();
    report(&s, &fs::sign_off(&s, &tolerances()).unwrap())
}

/// `float_check` answers through the streaming path on every planar fixture without
/// stiffness knowledge, and its report (1-based vertex indices from `vertex_index`,
/// the full vertex count) serialises exactly as the materialised route's; a memory
/// limit of 0 changes nothing when the streaming path answers.
#[test]
fn float_check_reports_equal_the_materialised_route_on_fixtures() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let mut seen = 0;
    for dir in ["paper", "signoff"] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        for f in files {
            let g = parse_grasp(&std::fs::read_to_string(&f).unwrap()).unwrap();
            let Ok(c) = float_check_within(&g, 0) else {
                // no friction in the file: refused by `float_setup`, as before
                assert!(float_setup(&g, "check").is_err(), "{}", f.display());
                continue;
            };
            assert!(c.streamed, "{}", f.display());
            let want = serde_json::to_string(&materialised_report(&g)).unwrap();
            assert_eq!(
                serde_json::to_string(&c.report).unwrap(),
                want,
                "{}",
                f.display()
            );
            seen += 1;
        }
    }
    assert!(seen >= 7, "{seen}");
}

/// All contacts at one point: rank 2, which the streaming path leaves to the
/// materialised route. Within the limit it answers as before; above it, an error naming
/// the MiB and the exact engine (C(6, 3) = 20 bases × 6 × 8 bytes = 960 bytes here).
#[test]
fn float_check_within_refuses_a_fallback_beyond_its_limit() {
    let text = r#"{"contacts": [
            {"position": ["0", "0"], "normal": ["1", "0"]},
            {"position": ["0", "0"], "normal": ["0", "1"]},
            {"position": ["0", "0"], "normal": ["-1", "-1"]}],
            "wrench": ["0", "1", "0"], "friction": "1/2"}"#;
    let g = parse_grasp(text).unwrap();
    let s = float_setup(&g, "check").unwrap();
    assert_eq!(materialised_bytes(&s), 960);
    let c = float_check_within(&g, 960).unwrap();
    assert!(!c.streamed);
    assert_eq!(
        serde_json::to_string(&c.report).unwrap(),
        serde_json::to_string(&materialised_report(&g)).unwrap()
    );
    let e = float_check_within(&g, 959).unwrap_err().to_string();
    assert!(
        e.contains("1 MiB for the vertex list") && e.contains("--engine exact"),
        "{e}"
    );
    assert!(float_check(&g).is_ok());
}

/// The bound saturates instead of overflowing (k = 10⁶ contacts, 3 wrench vertices).
#[test]
fn materialised_bytes_saturates() {
    let s = FloatSetup {
        grasp: FloatGrasp {
            positions: vec![[0.0, 0.0]; 1_000_000],
            normals: vec![[1.0, 0.0]; 1_000_000],
        },
        friction: vec![],
        preload: None,
        wrench_vertices: vec![[0.0; 3]; 3],
    };
    assert_eq!(materialised_bytes(&s), u64::MAX);
    // k = 50, one wrench: C(100, 3) = 161 700 bases × 100 × 8 bytes
    let s50 = FloatSetup {
        grasp: FloatGrasp {
            positions: vec![[0.0, 0.0]; 50],
            normals: vec![[1.0, 0.0]; 50],
        },
        wrench_vertices: vec![[0.0; 3]],
        ..s
    };
    assert_eq!(materialised_bytes(&s50), 161_700 * 800);
}

#[test]
fn decimals_are_in_the_input_grammar_and_read_back_bit_for_bit() {
    for x in [
        0.1,
        -0.0,
        1.0 / 3.0,
        2f64.sqrt() / 2.0,
        -1e-300,
        5e-324,
        1e300,
        f64::MAX,
        -123456.789,
        1e-5,
        9.999e15,
        1e16,
    ] {
        let s = decimal(x);
        let back = parse_number(&s).map(|p| floats::to_f64(&p.value));
        match back {
            Ok(b) => assert_eq!(b.to_bits(), (x + 0.0).to_bits(), "{s}"),
            // Beyond the input grammar's exponent limit only.
            Err(_) => assert!(
                x.abs() > 1e100 || x.abs() < 1e-100,
                "{x} does not read back"
            ),
        }
    }
    // by hand: Rust's shortest round-trip forms
    assert_eq!(decimal(0.1), "0.1");
    assert_eq!(decimal(-0.0), "0");
    assert_eq!(decimal(-2.5), "-2.5");
    assert_eq!(decimal(1e-7), "1e-7");
    assert_eq!(decimal(1.5e20), "1.5e20");
}

fn json_number(r: &Rational) -> String {
    format!("\"{}\"", r.exact_string())
}

/// A grasp file from integer data, with a random kernel preload if asked.
fn grasp_file(
    contacts: &[(i64, i64, i64, i64)],
    wrenches: &[(i64, i64, i64)],
    mus: &[&str],
    coefs: Option<&[i64]>,
) -> String {
    use polybound_geometry::{GraspMatrix, PointContact};
    let r = Rational::from_i64;
    let cs: Vec<String> = contacts
        .iter()
        .zip(mus)
        .map(|(&(px, py, nx, ny), mu)| {
            format!(
                r#"{{"position": ["{px}", "{py}"], "normal": ["{nx}", "{ny}"], "friction": "{mu}"}}"#
            )
        })
        .collect();
    let ws: Vec<String> = wrenches
        .iter()
        .map(|(x, y, t)| format!(r#"["{x}", "{y}", "{t}"]"#))
        .collect();
    let mut text = format!(
        r#"{{"contacts": [{}], "wrenches": [{}]"#,
        cs.join(", "),
        ws.join(", ")
    );
    if let Some(coefs) = coefs {
        let g = GraspMatrix::new(
            &contacts
                .iter()
                .map(|&(px, py, nx, ny)| PointContact {
                    position: [r(px), r(py)],
                    normal: [r(nx), r(ny)],
                })
                .collect::<Vec<_>>(),
        );
        let mut f = vec![r(0); g.dim()];
        for (v, c) in g.kernel_basis().iter().zip(coefs) {
            for (fj, vj) in f.iter_mut().zip(v) {
                *fj = fj.clone() + vj.clone() * r(*c);
            }
        }
        let p: Vec<String> = f
            .chunks(2)
            .map(|c| {
                format!(
                    r#"{{"tangential": {}, "normal": {}}}"#,
                    json_number(&c[0]),
                    json_number(&c[1])
                )
            })
            .collect();
        text.push_str(&format!(r#", "preload": [{}]"#, p.join(", ")));
    }
    text.push('}');
    text
}

/// min over (vertex, contact, inequality) of the exact slack divided by the float
/// engine's τ_i (+∞ when every τ is 0 and nothing fails).
fn exact_min_normalised_slack(g: &Grasp<Quadratic>, tau: &[f64]) -> f64 {
    let s = setup::<Rational>(g, "check").unwrap();
    let vs = vertices(&s.grasp, &s.wrench_vertices).unwrap();
    let f0 = s.preload_or_zero();
    let mut worst = f64::INFINITY;
    for v in &vs {
        for (i, mu) in s.friction.iter().enumerate() {
            let ft = f0[i][0].clone() + &v.y[2 * i];
            let fnn = f0[i][1].clone() + &v.y[2 * i + 1];
            for q in Inequality::ALL {
                let slack = q.slack(mu, &ft, &fnn);
                let x = floats::to_f64(&slack.to_quadratic());
                let n = if tau[i] > 0.0 {
                    x / tau[i]
                } else if slack.is_negative() {
                    f64::NEG_INFINITY
                } else if slack.is_zero() {
                    0.0
                } else {
                    f64::INFINITY
                };
                worst = worst.min(n);
            }
        }
    }
    worst
}

/// |float − exact| ≤ 1e-9 · max(|exact|, scale).
fn close(exact: &str, float: f64, scale: f64) -> bool {
    let e = to_f64(exact);
    (e - float).abs() <= 1e-9 * e.abs().max(scale)
}

fn compare(text: &str) -> Result<(), TestCaseError> {
    let g = parse_grasp(text).unwrap();
    let exact = check_report(
        &g,
        &CheckOptions {
            engine: Engine::Exact,
        },
    );
    let float = float_check(&g);
    let (exact, float) = match (exact, float) {
        (Ok(e), Ok(f)) => (e.report, f),
        (Err(e), Err(f)) => {
            prop_assert_eq!(e, f, "both refuse, with the same message");
            return Ok(());
        }
        (e, f) => {
            return Err(TestCaseError::fail(format!(
                "one engine refused: exact {:?}, float {:?}",
                e.err(),
                f.err()
            )))
        }
    };
    let r = &float.report;
    let tol = &float.signoff.tolerances;
    let scale = tol.load_scale.max(tol.preload_scale);
    let m = exact_min_normalised_slack(&g, &tol.slack);
    if exact.verdict != r.verdict {
        prop_assert!(
            m.abs() <= 2.0,
            "verdicts differ (exact {}, float {}) although the exact minimum slack is {m} τ",
            exact.verdict,
            r.verdict
        );
        return Ok(());
    }
    // Same verdict; it is the exact one's sign rule applied with the tolerance.
    prop_assert_eq!(exact.verdict == "pass", m >= -1.0);
    prop_assert_eq!(exact.vertex_count, r.vertex_count);
    for (e, f) in exact.contacts.iter().zip(&r.contacts) {
        prop_assert!(close(&e.min_normal_change, f.min_normal_change, scale));
        prop_assert!(close(
            &e.max_tangential_change,
            f.max_tangential_change,
            scale
        ));
        prop_assert_eq!(&e.verdict, &f.verdict);
        for (a, b) in [
            (&e.lemma_5_1_preload, f.lemma_5_1_preload),
            (
                &e.lemma_5_1_preload_as_proved,
                f.lemma_5_1_preload_as_proved,
            ),
            (&e.lemma_5_1_s, f.lemma_5_1_s),
        ] {
            match (a, b) {
                (None, None) => {}
                (Some(a), Some(b)) => prop_assert!(close(a, b, 1e-12), "{a} vs {b}"),
                _ => prop_assert!(false, "rule (18): {a:?} vs {b:?}"),
            }
        }
    }
    for (a, b) in [
        (&exact.min_preload_scale, r.min_preload_scale),
        (&exact.max_preload_scale, r.max_preload_scale),
    ] {
        match (a, b) {
            (None, None) => {}
            (Some(a), Some(b)) => prop_assert!(close(a, b, 1e-12), "scale {a} vs {b}"),
            _ => prop_assert!(false, "preload scale: {a:?} vs {b:?}"),
        }
    }
    if let (Some(e), Some(f)) = (&exact.witness, &r.witness) {
        prop_assert!(close(&e.value, f.value, scale));
        prop_assert_eq!(e.inequality == "f_n >= 0", f.inequality == "f_n >= 0");
        prop_assert_eq!(e.stiffness.found, f.stiffness.found);
    }
    // Every value finite; the JSON report holds numbers only where values are.
    prop_assert!(ensure_finite(r).is_ok());
    let json = serde_json::to_value(r).unwrap();
    for c in json["contacts"].as_array().unwrap() {
        prop_assert!(c["min_normal_change"].is_f64() && c["max_tangential_change"].is_f64());
    }
    Ok(())
}

fn compare_preload(text: &str) -> Result<(), TestCaseError> {
    let g = parse_grasp(text).unwrap();
    for obj in [Objective::Max, Objective::Sum] {
        let opts = PreloadOptions {
            engine: Engine::Exact,
            objective: obj,
            generic: false,
        };
        let (Ok(e), Ok(f)) = (preload_report(&g, &opts), float_preload(&g, obj)) else {
            continue;
        };
        let (e, f) = (e.report, f);
        prop_assert_eq!(e.optimal.feasible, f.report.optimal.feasible);
        if let (Some(a), Some(b)) = (&e.optimal.value, f.report.optimal.value) {
            prop_assert!(close(a, b, 1e-9 * to_f64(a).abs().max(1.0)), "{a} vs {b}");
            prop_assert_eq!(f.optimal_passes, Some(true));
        }
        for (a, b) in e.requirements.iter().zip(&f.report.requirements) {
            prop_assert!(close(&a.normal, b.normal, 1e-12));
            prop_assert!(close(&a.slip_positive, b.slip_positive, 1e-12));
        }
    }
    Ok(())
}

/// The file with the exact engine's optimal preload (max objective) times `factor`
/// (negative: divided by |factor|), or `None` when there is none.
fn with_exact_optimum(text: &str, factor: i64) -> Option<String> {
    let g = parse_grasp(text).ok()?;
    let out = preload_report(&g, &PreloadOptions::default()).ok()?;
    let p = out.report.optimal.preload?;
    let f = if factor > 0 {
        Rational::from_i64(factor)
    } else {
        Rational::from_i64(1) / Rational::from_i64(-factor)
    };
    let scaled = |v: &str| {
        let x = parse_number(v)
            .unwrap()
            .value
            .as_rational()
            .unwrap()
            .clone()
            * &f;
        json_number(&x)
    };
    let entries: Vec<String> = p
        .iter()
        .map(|e| {
            format!(
                r#"{{"tangential": {}, "normal": {}}}"#,
                scaled(&e.tangential),
                scaled(&e.normal)
            )
        })
        .collect();
    let body = text.trim_end().strip_suffix('}')?;
    Some(format!(r#"{body}, "preload": [{}]}}"#, entries.join(", ")))
}

fn contact() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-3i64..=3, -3i64..=3, -3i64..=3, -3i64..=3)
        .prop_filter("nonzero normal", |&(_, _, nx, ny)| nx != 0 || ny != 0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, .. ProptestConfig::default() })]

    #[test]
    fn float_and_exact_sign_offs_agree_on_random_rational_grasps(
        contacts in prop::collection::vec(contact(), 2..=5),
        wrenches in prop::collection::vec((-3i64..=3, -3i64..=3, -3i64..=3), 1..=3),
        mus in prop::collection::vec(prop::sample::select(vec!["0", "3/10", "1/2", "1", "2", "3"]), 5),
        coefs in prop::collection::vec(-3i64..=3, 10),
        with_preload in any::<bool>(),
    ) {
        let text = grasp_file(&contacts, &wrenches, &mus, with_preload.then_some(&coefs[..]));
        compare(&text)?;
        compare_preload(&text)?;
        // The exact optimal preload sits on the cones' boundary where it binds: the
        // closed cones pass it with minimum slack exactly 0, twice it passes, half of it
        // fails — boundary, pass and fail cases for the float engine.
        let bare = grasp_file(&contacts, &wrenches, &mus, None);
        for factor in [1, 2, -2] {
            if let Some(t) = with_exact_optimum(&bare, factor) {
                compare(&t)?;
            }
        }
    }
}
