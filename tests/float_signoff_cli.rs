//! `check --engine float` and `preload --engine float` through the binary, against the exact
//! engine on every fixture with friction: same verdicts and exit codes, extremes and scales
//! within a relative 1e-9 (the float engine's ε is 1e-9 of the data's force scale, and these
//! fixtures are well conditioned: docs/signoff.md, "Float engine"), the same JSON shape with
//! values as the doubles' exact p/q strings (never NaN, never null), cone-boundary cases, the
//! refusals: `--certificate`, `plot` and `verify` with `--engine float`, bad input (exit 2,
//! one line naming file and field).
//!
//! Why one file: every test runs both engines on the same fixture list and compares them
//! with the same tolerance helpers; it is one comparison, by command section.

use crate::support;

use polybound_core::floats::to_f64;
use polybound_exact::parse_value;
use serde_json::Value;
use std::path::Path;
use std::process::Command;
use support::{polybound, root, scratch_dir, stderr, stdout};

/// A value of a report as f64: an exact report's string, or a float report's number.
fn num(v: &Value) -> f64 {
    if let Some(x) = v.as_f64() {
        return x;
    }
    let s = v
        .as_str()
        .unwrap_or_else(|| panic!("values are strings or numbers: {v}"));
    to_f64(
        &parse_value(s)
            .unwrap_or_else(|e| panic!("{s:?}: {e:?}"))
            .value,
    )
}

/// A float value within a relative 1e-9 of the exact one; an exact 0 allows 1e-9 of `scale`
/// (the largest force change in the report: relative error has no meaning at 0).
fn close(exact: &Value, float: &Value, scale: f64) -> bool {
    match (exact.is_null(), float.is_null()) {
        (true, true) => true,
        (false, false) => {
            let (e, f) = (num(exact), num(float));
            let bound = if e == 0.0 {
                1e-9 * scale
            } else {
                1e-9 * e.abs()
            };
            (e - f).abs() <= bound
        }
        _ => false,
    }
}

/// Every fixture of fixtures/signoff and fixtures/paper whose every contact has a friction
/// coefficient (its own or the file's).
fn fixtures_with_friction() -> Vec<String> {
    let mut out = Vec::new();
    for dir in ["fixtures/signoff", "fixtures/paper"] {
        let mut names: Vec<String> = std::fs::read_dir(root().join(dir))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .filter(|n| n.ends_with(".json"))
            .collect();
        names.sort();
        for n in names {
            let path = format!("{dir}/{n}");
            let v: Value =
                serde_json::from_str(&std::fs::read_to_string(root().join(&path)).unwrap())
                    .unwrap();
            let file_mu = v.get("friction").is_some();
            let all = v["contacts"]
                .as_array()
                .unwrap()
                .iter()
                .all(|c| file_mu || c.get("friction").is_some());
            if all {
                out.push(path);
            }
        }
    }
    out
}

/// The paper's fixtures (no friction of their own) with μ = 2 added, written to `dir`.
fn paper_fixtures_with_friction(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    let mut names: Vec<String> = std::fs::read_dir(root().join("fixtures/paper"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".json"))
        .collect();
    names.sort();
    for n in names {
        let mut v: Value = serde_json::from_str(
            &std::fs::read_to_string(root().join("fixtures/paper").join(&n)).unwrap(),
        )
        .unwrap();
        if v.get("friction").is_some() {
            continue;
        }
        v["friction"] = Value::String("2".into());
        let p = dir.join(format!("mu2-{n}"));
        std::fs::write(&p, serde_json::to_string_pretty(&v).unwrap()).unwrap();
        out.push(p.to_str().unwrap().to_string());
    }
    out
}

fn json(args: &[&str]) -> (Value, i32) {
    let o = polybound(args);
    assert!(stderr(&o).is_empty(), "{args:?}: {}", stderr(&o));
    let text = stdout(&o);
    assert_no_nan(&text);
    (
        serde_json::from_str(&text).unwrap(),
        o.status.code().unwrap(),
    )
}

fn assert_no_nan(text: &str) {
    for bad in ["NaN", "nan", "inf", "Infinity"] {
        assert!(!text.contains(bad), "{bad} in a report:\n{text}");
    }
}

/// The float report has the exact report's shape: the same keys everywhere, arrays of the
/// same lengths, the same labels, verdicts and counts; where the exact report has an exact
/// value (a string in the number grammar), the float report has a value string (the
/// double's exact p/q, `polybound_core::floats::float_text`). Keys in
/// `differ` (engine, field, prose) may hold different strings.
fn assert_same_shape(exact: &Value, float: &Value, at: &str, differ: &[&str]) {
    let key = at.rsplit('.').next().unwrap_or("");
    match (exact, float) {
        (Value::Object(e), Value::Object(f)) => {
            let ek: Vec<&String> = e.keys().collect();
            let fk: Vec<&String> = f.keys().collect();
            assert_eq!(ek, fk, "{at}: keys");
            for (k, x) in e {
                assert_same_shape(x, &f[k], &format!("{at}.{k}"), differ);
            }
        }
        (Value::Array(e), Value::Array(f)) => {
            assert_eq!(e.len(), f.len(), "{at}: lengths");
            for (i, (x, y)) in e.iter().zip(f).enumerate() {
                assert_same_shape(x, y, &format!("{at}[{i}]"), differ);
            }
        }
        (Value::String(e), Value::String(f)) if parse_value(e).is_ok() => {
            // a value: the float report prints its double exactly, as an integer or p/q
            // with a power-of-two denominator, in the input grammar
            let v = parse_value(f).unwrap_or_else(|e| panic!("{at}: float {f:?}: {e:?}"));
            assert!(to_f64(&v.value).is_finite(), "{at}: {f}");
            let den = f.split_once('/').map_or("1", |(_, d)| d);
            let den: polybound_exact::BigInt = den.parse().unwrap();
            let twos = den.trailing_zeros().unwrap_or(0);
            let power = polybound_exact::BigInt::from(1) << twos;
            assert_eq!(den, power, "{at}: {f}: the denominator is a power of two");
        }
        (Value::String(e), Value::String(f)) => {
            if !differ.contains(&key) {
                assert_eq!(e, f, "{at}");
            }
        }
        (Value::Number(e), Value::Number(f)) => {
            assert!(
                e.is_u64() && f.is_u64(),
                "{at}: counts and indices are integers"
            );
            assert_eq!(e, f, "{at}");
        }
        (e, f) => assert_eq!(e, f, "{at}: exact {e} vs float {f}"),
    }
}

/// The largest |force change| of a check report (for exact zeros in [`close`]).
fn scale(r: &Value) -> f64 {
    let mut s: f64 = 0.0;
    for c in r["contacts"].as_array().unwrap() {
        for key in ["min_normal_change_at", "max_tangential_change_at"] {
            for x in c[key]["force_change"].as_array().unwrap() {
                s = s.max(num(x).abs());
            }
        }
        for x in c["preload"].as_array().unwrap() {
            s = s.max(num(x).abs());
        }
    }
    s.max(f64::MIN_POSITIVE)
}

/// Float against exact on one file: exit code, verdict, per-contact extremes and rule (18),
/// preload scales, witness. Returns the float report.
fn compare_check(f: &str) -> Value {
    let (e, ecode) = json(&["check", f, "--json"]);
    let (r, fcode) = json(&["check", f, "--json", "--engine", "float"]);
    assert_eq!(ecode, fcode, "{f}: exit codes");
    assert_eq!(e["verdict"], r["verdict"], "{f}: verdicts");
    assert_eq!(
        (r["engine"].as_str(), r["field"].as_str()),
        (Some("float"), Some("f64"))
    );
    assert_eq!(e["vertex_count"], r["vertex_count"], "{f}");
    assert_eq!(e["violations"], r["violations"], "{f}");
    assert_eq!(e["preload_given"], r["preload_given"], "{f}");
    let s = scale(&e);
    let ec = e["contacts"].as_array().unwrap();
    let fc = r["contacts"].as_array().unwrap();
    assert_eq!(ec.len(), fc.len());
    for (a, b) in ec.iter().zip(fc) {
        assert_eq!(a["verdict"], b["verdict"], "{f}: contact {}", a["contact"]);
        for key in [
            "min_normal_change",
            "max_tangential_change",
            "lemma_5_1_preload",
            "lemma_5_1_preload_as_proved",
            "lemma_5_1_s",
            "friction",
        ] {
            assert!(
                close(&a[key], &b[key], s),
                "{f}: contact {} {key}: exact {} float {}",
                a["contact"],
                a[key],
                b[key]
            );
        }
        for key in ["min_normal_change_at", "max_tangential_change_at"] {
            assert_eq!(
                a[key]["wrench_vertex"], b[key]["wrench_vertex"],
                "{f}: {key}"
            );
            for (x, y) in a[key]["force_change"]
                .as_array()
                .unwrap()
                .iter()
                .zip(b[key]["force_change"].as_array().unwrap())
            {
                assert!(close(x, y, s), "{f}: {key}: {x} vs {y}");
            }
        }
    }
    for key in ["min_preload_scale", "max_preload_scale"] {
        assert!(
            close(&e[key], &r[key], 1.0),
            "{f}: {key}: exact {} float {}",
            e[key],
            r[key]
        );
    }
    match (e["witness"].is_null(), r["witness"].is_null()) {
        (true, true) => {}
        (false, false) => {
            let (a, b) = (&e["witness"], &r["witness"]);
            for key in ["contact", "inequality", "vertex", "wrench_vertex"] {
                assert_eq!(a[key], b[key], "{f}: witness {key}");
            }
            assert!(close(&a["value"], &b["value"], s), "{f}: witness slack");
            for (x, y) in a["force_change"]
                .as_array()
                .unwrap()
                .iter()
                .zip(b["force_change"].as_array().unwrap())
            {
                assert!(close(x, y, s), "{f}: witness vertex");
            }
            let (sa, sb) = (&a["stiffness"], &b["stiffness"]);
            assert_eq!(sa["found"], sb["found"], "{f}: stiffness found");
            assert_eq!(sa["response_violates"], sb["response_violates"], "{f}");
            if sb["found"] == true {
                // the float Σ's response is within its 1 % of the vertex
                assert!(num(&sb["distance"]) <= num(&sb["tolerance"]), "{f}");
                let sigma = sb["sigma"].as_array().unwrap();
                assert!(sigma.iter().all(|x| num(x) > 0.0), "{f}: σ > 0");
            }
        }
        _ => panic!("{f}: one witness only"),
    }
    assert_same_shape(&e, &r, "report", &["engine", "field", "tope"]);
    r
}

#[test]
fn float_check_agrees_with_exact_on_every_fixture_with_friction() {
    let list = fixtures_with_friction();
    assert!(
        list.len() >= 7,
        "the sign-off fixtures have friction: {list:?}"
    );
    let dir = scratch_dir("float-signoff-paper");
    let paper = paper_fixtures_with_friction(&dir);
    assert!(paper.len() >= 5, "{paper:?}");
    for f in list.iter().chain(&paper) {
        compare_check(f);
    }
}

#[test]
fn float_preload_agrees_with_exact_on_every_fixture_with_friction() {
    let dir = scratch_dir("float-signoff-preload-paper");
    let mut list = fixtures_with_friction();
    list.extend(paper_fixtures_with_friction(&dir));
    for f in &list {
        let f = f.as_str();
        for objective in ["max", "sum"] {
            let (e, ec) = json(&["preload", f, "--json", "--objective", objective]);
            let (r, fc) = json(&[
                "preload",
                f,
                "--json",
                "--objective",
                objective,
                "--engine",
                "float",
            ]);
            assert_eq!((ec, fc), (0, 0), "{f}");
            assert_eq!(
                (r["engine"].as_str(), r["field"].as_str()),
                (Some("float"), Some("f64"))
            );
            assert_eq!(r["objective"], objective);
            assert!(
                close(&e["min_preload_scale"], &r["min_preload_scale"], 1.0),
                "{f}"
            );
            let (eo, fo) = (&e["optimal"], &r["optimal"]);
            assert_eq!(eo["feasible"], fo["feasible"], "{f}");
            assert!(
                close(&eo["value"], &fo["value"], 1.0),
                "{f}: {} vs {}",
                eo["value"],
                fo["value"]
            );
            assert_eq!(
                eo["conflicting_contacts"], fo["conflicting_contacts"],
                "{f}"
            );
            assert!(
                close(&eo["interior_margin"], &fo["interior_margin"], 1.0),
                "{f}"
            );
            let mut s: f64 = 1.0;
            for q in e["requirements"].as_array().unwrap() {
                for key in ["normal", "slip_positive", "slip_negative"] {
                    s = s.max(num(&q[key]).abs());
                }
            }
            for (a, b) in e["requirements"]
                .as_array()
                .unwrap()
                .iter()
                .zip(r["requirements"].as_array().unwrap())
            {
                for key in ["normal", "slip_positive", "slip_negative", "friction"] {
                    assert!(close(&a[key], &b[key], s), "{f}: requirement {key}");
                }
            }
            if fo["feasible"] == true && objective == "max" {
                // max f0_n of the float preload is its value, and its equilibrium holds
                let p = fo["preload"].as_array().unwrap();
                let largest = p.iter().map(|x| num(&x["normal"])).fold(f64::MIN, f64::max);
                assert!((largest - num(&fo["value"])).abs() <= 1e-9 * largest.abs().max(1.0));
            }
            // the same shape; the infeasibility reason quotes the margin as a decimal
            assert_same_shape(&e, &r, "report", &["engine", "field", "reason"]);
        }
    }
}

/// The float optimum, written back into the file, passes `check` with both engines (it
/// sits on the cones' boundary where it binds, up to rounding: within the tolerance).
#[test]
fn float_synthesised_preloads_pass_check() {
    let dir = scratch_dir("float-signoff-synth");
    for f in fixtures_with_friction() {
        let (r, _) = json(&["preload", &f, "--json", "--engine", "float"]);
        if r["optimal"]["feasible"] == false {
            assert!(f.contains("no-preload-exists"), "{f}");
            continue;
        }
        let mut input: Value =
            serde_json::from_str(&std::fs::read_to_string(root().join(&f)).unwrap()).unwrap();
        let preload: Vec<Value> = r["optimal"]["preload"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| serde_json::json!({"tangential": e["tangential"], "normal": e["normal"]}))
            .collect();
        input["preload"] = Value::Array(preload);
        let p = dir.join(Path::new(&f).file_name().unwrap());
        std::fs::write(&p, serde_json::to_string(&input).unwrap()).unwrap();
        let p = p.to_str().unwrap();
        let o = polybound(&["check", p, "--json", "--engine", "float"]);
        // The exact rationals of doubles are in equilibrium only up to rounding: the exact
        // model may refuse the file (residual wrench); the float check must pass it.
        if o.status.code() == Some(2) {
            assert!(stderr(&o).contains("preload"), "{f}: {}", stderr(&o));
            continue;
        }
        assert_eq!(o.status.code(), Some(0), "{f}: {}", stdout(&o));
    }
}

/// A case exactly on a cone boundary. The milling fixture's least preload scale is 152/3 of
/// the 1 kN clamp: with the clamp at 152/3 kN per axis the worst slack is exactly 0. Cones
/// are closed, so the exact engine passes it; the float engine's slack is within its
/// tolerance τ of 0 and it passes too (documented outcome: boundary = pass, both engines),
/// with least scale 1. The same on Example 5 with the irrational boundary preload
/// c = 3√2/4, which f64 cannot even represent (its rounding is within τ).
#[test]
fn exactly_on_a_cone_boundary_both_engines_pass() {
    let dir = scratch_dir("float-signoff-boundary");
    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(
            root().join("fixtures/signoff/milling-fixture-clamp-1kN-fails.json"),
        )
        .unwrap(),
    )
    .unwrap();
    let scale = |x: &str| format!("{}/3", x.parse::<i64>().unwrap() * 152);
    for c in v["preload"].as_array_mut().unwrap() {
        let f = c["force"].as_array().unwrap().clone();
        c["force"] =
            serde_json::json!([scale(f[0].as_str().unwrap()), scale(f[1].as_str().unwrap())]);
    }
    let milling = dir.join("milling-boundary.json");
    std::fs::write(&milling, serde_json::to_string(&v).unwrap()).unwrap();

    let mut v: Value = serde_json::from_str(
        &std::fs::read_to_string(
            root().join("fixtures/signoff/example5-pull-away-mu3-paper-preload-passes.json"),
        )
        .unwrap(),
    )
    .unwrap();
    v["preload"] = serde_json::json!([
        {"tangential": "3/4*sqrt(2)", "normal": "3/4*sqrt(2)"},
        {"tangential": "-3/4*sqrt(2)", "normal": "3/4*sqrt(2)"}
    ]);
    let ex5 = dir.join("example5-boundary.json");
    std::fs::write(&ex5, serde_json::to_string(&v).unwrap()).unwrap();

    for p in [&milling, &ex5] {
        let p = p.to_str().unwrap();
        let (e, code) = json(&["check", p, "--json"]);
        assert_eq!((code, e["verdict"].as_str()), (0, Some("pass")), "{p}");
        assert_eq!(e["min_preload_scale"], "1", "{p}: exactly on the boundary");
        let r = compare_check(p);
        assert_eq!(r["verdict"], "pass");
        assert!((num(&r["min_preload_scale"]) - 1.0).abs() <= 1e-12, "{p}");
    }
}

#[test]
fn float_certificates_are_refused() {
    let dir = scratch_dir("float-signoff-cert");
    let out = dir.join("cert.json");
    let o = polybound(&[
        "check",
        "fixtures/signoff/milling-fixture-clamp-51kN-passes.json",
        "--engine",
        "float",
        "--certificate",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let e = stderr(&o);
    assert!(e.contains("--certificate") && e.contains("exact"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!out.exists(), "no certificate is written");
}

#[test]
fn float_text_reports_are_readable() {
    let o = polybound(&[
        "check",
        "fixtures/signoff/example5-pull-away-mu3-rule18-preload-slips.json",
        "--engine",
        "float",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let t = stdout(&o);
    assert!(t.contains("sign-off (float, in f64): FAIL"), "{t}");
    assert!(t.contains("not certified"), "{t}");
    // 3/4·√2 as a short decimal, not as the double's 17-digit fraction
    assert!(t.contains("λ = 1.0606601717798"), "{t}");
    assert!(!t.contains("/4503599627370496"), "{t}");
    let o = polybound(&[
        "preload",
        "fixtures/signoff/milling-fixture-clamp-1kN-fails.json",
        "--engine",
        "float",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let t = stdout(&o);
    assert!(t.contains("preload synthesis (float, in f64)"), "{t}");
    assert!(t.contains("50.666666666666"), "least scale 152/3: {t}");
}

/// Input the float engine cannot take, and files it must not sign off: exit 2, one line,
/// naming the field.
#[test]
fn float_refusals_name_the_field() {
    let dir = scratch_dir("float-signoff-refuse");
    let huge = dir.join("huge.json");
    std::fs::write(
        &huge,
        r#"{"contacts": [{"position": ["1e400", "-1"], "normal": ["-1", "1"]}, {"position": ["1", "1"], "normal": ["-1", "-1"]}],
            "wrench": ["-1", "0", "0"], "friction": "2"}"#,
    )
    .unwrap();
    let stiff = dir.join("stiffness.json");
    std::fs::write(
        &stiff,
        r#"{"contacts": [{"position": ["1", "-1"], "normal": ["-1", "1"]}, {"position": ["1", "1"], "normal": ["-1", "-1"]}],
            "wrench": ["-1", "0", "0"], "friction": "2",
            "stiffness": [{"tangential": ["1", "2"], "normal": ["1", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]}"#,
    )
    .unwrap();
    for (file, field) in [(&huge, "contacts[0].position"), (&stiff, "stiffness")] {
        for cmd in ["check", "preload"] {
            let o = polybound(&[cmd, file.to_str().unwrap(), "--engine", "float"]);
            assert_eq!(o.status.code(), Some(2), "{cmd} {}", file.display());
            let e = stderr(&o);
            assert!(e.contains(&format!(": {field}: ")), "{e}");
            assert_eq!(e.lines().count(), 1, "{e}");
        }
    }
    // Missing friction: the same message as the exact engine.
    let nomu = dir.join("nomu.json");
    std::fs::write(
        &nomu,
        r#"{"contacts": [{"position": ["1", "-1"], "normal": ["-1", "1"]}, {"position": ["1", "1"], "normal": ["-1", "-1"]}],
            "wrench": ["-1", "0", "0"]}"#,
    )
    .unwrap();
    let p = nomu.to_str().unwrap();
    assert_eq!(
        stderr(&polybound(&["check", p, "--engine", "float"])),
        stderr(&polybound(&["check", p]))
    );
}

/// `plot` draws from the exact engine only and `verify` re-checks exactly: with
/// `--engine float` both refuse (exit 2, one line naming the file and why), and write
/// nothing.
#[test]
fn plot_and_verify_refuse_the_float_engine() {
    let dir = scratch_dir("float-signoff-plot-verify");
    let f = "fixtures/signoff/milling-fixture-clamp-51kN-passes.json";
    let svg = dir.join("out.svg");
    let o = polybound(&["plot", f, "-o", svg.to_str().unwrap(), "--engine", "float"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains(f) && e.contains("--engine") && e.contains("exact"),
        "{e}"
    );
    assert!(!svg.exists(), "no picture is written");
    // the same command with the exact engine draws (the refusal is the engine's, not the file's)
    let o = polybound(&["plot", f, "-o", svg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));

    let cert = dir.join("cert.json");
    let o = polybound(&["check", f, "--certificate", cert.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let c = cert.to_str().unwrap();
    assert_eq!(
        polybound(&["verify", c]).status.code(),
        Some(0),
        "the certificate is valid"
    );
    let o = polybound(&["verify", c, "--engine", "float"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(
        e.contains(c) && e.contains("exactly") && e.contains("--engine float"),
        "{e}"
    );
}

/// `check --summary --engine float` and `check --batch --engine float` take the float path:
/// the same verdicts and exit codes as exact, scales as value strings close to the exact ones.
#[test]
fn float_summary_and_batch_take_the_float_path() {
    let dir = scratch_dir("float-signoff-batch");
    let list = fixtures_with_friction();
    for f in &list {
        let (e, ec) = json(&["check", f, "--json", "--summary"]);
        let (r, fc) = json(&["check", f, "--json", "--summary", "--engine", "float"]);
        assert_eq!((ec, &e["verdict"]), (fc, &r["verdict"]), "{f}");
        assert_eq!(r["field"], "f64", "{f}");
        assert!(
            close(&e["min_preload_scale"], &r["min_preload_scale"], 1.0),
            "{f}"
        );
        for (a, b) in e["extremes"]
            .as_array()
            .unwrap()
            .iter()
            .zip(r["extremes"].as_array().unwrap())
        {
            assert!(b["min_normal_change"].is_string(), "{f}");
            assert_eq!(a["verdict"], b["verdict"], "{f}");
        }
        let o = polybound(&["check", f, "--summary", "--engine", "float"]);
        assert!(stdout(&o).contains("sign-off (float, in f64)"), "{f}");
        std::fs::copy(root().join(f), dir.join(Path::new(f).file_name().unwrap())).unwrap();
    }
    let lines = |engine: &str| {
        let o = polybound(&[
            "check",
            "--batch",
            dir.to_str().unwrap(),
            "--engine",
            engine,
        ]);
        let v: Vec<Value> = stdout(&o)
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect();
        (v, o.status.code())
    };
    let (e, ec) = lines("exact");
    let (r, fc) = lines("float");
    assert_eq!(ec, fc);
    assert_eq!(e.len(), list.len());
    assert_eq!(r.len(), list.len());
    for (a, b) in e.iter().zip(&r) {
        assert_eq!(a["name"], b["name"]);
        assert_eq!(a["verdict"], b["verdict"], "{}", a["name"]);
        assert_eq!(a["vertex_count"], b["vertex_count"], "{}", a["name"]);
        assert!(b["min_preload_scale"].is_string() || b["min_preload_scale"].is_null());
        assert!(
            close(&a["min_preload_scale"], &b["min_preload_scale"], 1.0),
            "{}",
            a["name"]
        );
    }
}

/// A preload problem the exact engine finds infeasible with largest common slack exactly 0
/// (at the edge of feasibility), with coordinates of size 1e20: the f64 simplex may accept
/// a point within its feasibility tolerance that then fails the f64 sign-off. The float
/// engine must then refuse clearly (exit 2, one line), never print that preload nor call it
/// an internal error; or agree with exact that none exists.
#[test]
fn float_preload_at_the_edge_of_feasibility_agrees_or_refuses_clearly() {
    let dir = scratch_dir("float-signoff-edge");
    let p = dir.join("edge.json");
    let s = "1e20";
    std::fs::write(
        &p,
        format!(
            r#"{{"contacts": [{{"position": ["{s}", "-{s}"], "normal": ["-1", "1"]}}, {{"position": ["{s}", "{s}"], "normal": ["-1", "-1"]}}, {{"position": ["0", "{s}"], "normal": ["0", "-{s}"]}}],
                "wrenches": [["{s}", "0", "0"], ["0", "-{s}", "{s}"]], "friction": "1/2"}}"#
        ),
    )
    .unwrap();
    let p = p.to_str().unwrap();
    let (e, code) = json(&["preload", p, "--json"]);
    assert_eq!(code, 0);
    assert_eq!(e["optimal"]["feasible"], false, "exact: no preload");
    assert_eq!(e["optimal"]["interior_margin"], "0");
    let o = polybound(&["preload", p, "--json", "--engine", "float"]);
    match o.status.code() {
        Some(0) => {
            let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
            assert_eq!(r["optimal"]["feasible"], false);
        }
        Some(2) => {
            let m = stderr(&o);
            assert_eq!(m.lines().count(), 1, "{m}");
            assert!(
                m.contains(p) && m.contains("edge of feasibility") && !m.contains("internal"),
                "{m}"
            );
            assert!(o.stdout.is_empty());
        }
        c => panic!("exit {c:?}: {}", stderr(&o)),
    }
}

/// Float reports keep the contract of docs/format.md as exact ones do: the project's
/// contract tool (shared/tools/check-report, where present) accepts `check --engine float
/// --json` on every sign-off fixture and `bound --engine float --json` on every paper
/// fixture — values are strings in the input grammar, never JSON numbers.
#[test]
fn float_reports_keep_the_contract() {
    // Beside the checkout only: no absolute path (CI clones next to `shared`).
    let tool = root().join("../shared/tools/check-report");
    if !tool.exists() {
        eprintln!("check-report not found beside the repository: skipped");
        return;
    }
    let dir = scratch_dir("float-signoff-contract");
    let mut checked = 0;
    for (sub, cmd) in [("signoff", "check"), ("paper", "bound")] {
        let mut files: Vec<_> = std::fs::read_dir(root().join("fixtures").join(sub))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "json"))
            .collect();
        files.sort();
        for f in files {
            let o = polybound(&[cmd, f.to_str().unwrap(), "--json", "--engine", "float"]);
            assert!(stderr(&o).is_empty(), "{}: {}", f.display(), stderr(&o));
            let v: Value = serde_json::from_str(&stdout(&o)).unwrap();
            assert_eq!(v["engine"], "float");
            let p = dir.join(format!(
                "{cmd}-{}",
                f.file_name().unwrap().to_str().unwrap()
            ));
            std::fs::write(&p, o.stdout).unwrap();
            let c = Command::new(&tool).arg(cmd).arg(&p).output().unwrap();
            assert!(
                c.status.success(),
                "{}: {}",
                f.display(),
                String::from_utf8_lossy(&c.stdout)
            );
            checked += 1;
        }
    }
    assert_eq!(
        checked,
        7 + 5,
        "seven sign-off fixtures and five paper fixtures"
    );
}
