//! `check`, `preload` and `verify` through the binary, on the sign-off fixtures: reports are
//! snapshotted (reviewed line by line), the paper's numbers are asserted exactly, exit codes
//! and error messages are pinned.

use crate::support;

use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output};
use support::{polybound, root, scratch_dir, stderr, stdout, BIN};

/// The sign-off fixtures, relative to the root, sorted.
fn fixtures() -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(root().join("fixtures/signoff"))
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .filter(|n| n.ends_with(".json"))
        .map(|n| format!("fixtures/signoff/{n}"))
        .collect();
    v.sort();
    assert!(
        v.len() >= 7,
        "fixtures/signoff has the paper's examples and the fixture"
    );
    v
}

fn stem(path: &str) -> String {
    Path::new(path)
        .file_stem()
        .unwrap()
        .to_string_lossy()
        .into_owned()
}

fn check_json(path: &str) -> (Value, i32) {
    let o = polybound(&["check", path, "--json"]);
    assert!(stderr(&o).is_empty(), "{path}: {}", stderr(&o));
    (
        serde_json::from_str(&stdout(&o)).unwrap(),
        o.status.code().unwrap(),
    )
}

/// Where the sign-off fixture says what it expects: `…-passes` passes, everything else fails.
fn expected_pass(path: &str) -> bool {
    stem(path).ends_with("-passes")
}

#[test]
fn check_reports_of_every_fixture() {
    for f in fixtures() {
        let o = polybound(&["check", &f, "--json"]);
        let code = o.status.code().unwrap();
        assert_eq!(
            code,
            if expected_pass(&f) { 0 } else { 1 },
            "{f}: {}",
            stderr(&o)
        );
        let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
        assert_eq!(r["verdict"], if code == 0 { "pass" } else { "fail" });
        insta::assert_snapshot!(format!("check_json__{}", stem(&f)), stdout(&o));
        let t = polybound(&["check", &f]);
        assert_eq!(t.status.code().unwrap(), code);
        insta::assert_snapshot!(format!("check_text__{}", stem(&f)), stdout(&t));
    }
}

#[test]
fn preload_reports_of_every_fixture() {
    for f in fixtures() {
        let o = polybound(&["preload", &f]);
        assert_eq!(o.status.code(), Some(0), "{f}: {}", stderr(&o));
        insta::assert_snapshot!(format!("preload_text__{}", stem(&f)), stdout(&o));
    }
    for f in [
        "fixtures/signoff/example1-grasp-mu-half-no-preload-exists.json",
        "fixtures/signoff/milling-fixture-clamp-1kN-fails.json",
    ] {
        let o = polybound(&["preload", f, "--json"]);
        assert_eq!(o.status.code(), Some(0));
        insta::assert_snapshot!(format!("preload_json__{}", stem(f)), stdout(&o));
    }
    let o = polybound(&[
        "preload",
        "fixtures/signoff/milling-fixture-clamp-1kN-fails.json",
        "--json",
        "--objective",
        "sum",
    ]);
    insta::assert_snapshot!(
        "preload_json_sum__milling-fixture-clamp-1kN-fails",
        stdout(&o)
    );
}

/// The synthesised preload, written back into the file, passes `check`.
#[test]
fn synthesised_preloads_pass_check() {
    let dir = scratch_dir("signoff-synth");
    for f in fixtures() {
        for objective in ["max", "sum"] {
            let o = polybound(&["preload", &f, "--json", "--objective", objective]);
            let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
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
            let p = dir.join(format!("{}-{objective}.json", stem(&f)));
            std::fs::write(&p, serde_json::to_string(&input).unwrap()).unwrap();
            let (c, code) = check_json(p.to_str().unwrap());
            assert_eq!(code, 0, "{f} ({objective}): {c}");
            // Optimal: scaled down by any factor below 1 it fails (a constraint binds) —
            // unless the optimum is 0 (no preload needed).
            assert!(
                c["min_preload_scale"] == "1" || r["optimal"]["value"] == "0",
                "{f}: {c}"
            );
        }
    }
}

fn contact(r: &Value, i: usize, key: &str) -> String {
    r["contacts"][i][key].as_str().unwrap().to_string()
}

/// The paper's m_i and M_i (docs/signoff.md compares them one by one).
#[test]
fn paper_extremes_exactly() {
    // Example 4: (17) gives Δf_2^n = ν − (1/√2 + ρ0/(2ρ1)) on ν ∈ ±(1/√2 + ρ0/(2ρ1)):
    // m_2 = −2·(3/4·√2) = −3/2·√2 (the paper's text asks only for 3/4·√2 of preload).
    let (r, _) =
        check_json("fixtures/signoff/example4-downward-force-paper-preload-separates.json");
    assert_eq!(contact(&r, 0, "min_normal_change"), "0");
    assert_eq!(contact(&r, 1, "min_normal_change"), "-3/2*sqrt(2)");
    assert_eq!(contact(&r, 0, "max_tangential_change"), "sqrt(2)");
    assert_eq!(contact(&r, 1, "max_tangential_change"), "sqrt(2)");
    assert_eq!(r["witness"]["inequality"], "f_n >= 0");
    assert_eq!(r["witness"]["contact"], 2);

    // Example 5: m_i = −f/√2, M_i = f/√2, f = 1.
    for f in [
        "fixtures/signoff/example5-pull-away-mu3-rule18-preload-slips.json",
        "fixtures/signoff/example5-pull-away-mu3-paper-preload-passes.json",
    ] {
        let (r, _) = check_json(f);
        for i in 0..2 {
            assert_eq!(contact(&r, i, "min_normal_change"), "-1/2*sqrt(2)");
            assert_eq!(contact(&r, i, "max_tangential_change"), "1/2*sqrt(2)");
            assert_eq!(contact(&r, i, "lemma_5_1_s"), "1/3");
        }
    }
    // Exact threshold f0_n ≥ μ/(μ − 1)·f/√2 = 3/4·√2 for μ = 3: with f0_n = 1 the scale is
    // 3/4·√2, with f0_n = √2 it is 3/4.
    let (r, _) = check_json("fixtures/signoff/example5-pull-away-mu3-rule18-preload-slips.json");
    assert_eq!(r["min_preload_scale"], "3/4*sqrt(2)");
    // Printed (18): 2·max(−m, M)/((1 − s)μ) = √2/(μ − 1) = 1/2·√2 < 1: it accepts f0_n = 1.
    assert_eq!(contact(&r, 0, "lemma_5_1_preload"), "1/2*sqrt(2)");
    assert_eq!(contact(&r, 0, "lemma_5_1_preload_as_proved"), "3/2*sqrt(2)");
    let (r, _) = check_json("fixtures/signoff/example5-pull-away-mu3-paper-preload-passes.json");
    assert_eq!(r["min_preload_scale"], "3/4");

    // Example 6, τ ∈ [1, 3], ρ = 1: m_1 = 0, m_2 = −(τ0 + Δτ)/(√2ρ), M_i = (τ0 + Δτ)/(√2ρ).
    let (r, _) =
        check_json("fixtures/signoff/example6-drilling-torque-interval-paper-preload-fails.json");
    assert_eq!(contact(&r, 0, "min_normal_change"), "0");
    assert_eq!(contact(&r, 1, "min_normal_change"), "-3/2*sqrt(2)");
    assert_eq!(contact(&r, 0, "max_tangential_change"), "3/2*sqrt(2)");
    assert_eq!(contact(&r, 1, "max_tangential_change"), "3/2*sqrt(2)");
    assert_eq!(r["min_preload_scale"], "4");
    assert_eq!(r["wrench_vertices"].as_array().unwrap().len(), 2);
}

/// Every fixture also runs with `bound` (a set fixture per wrench vertex).
#[test]
fn every_fixture_runs_with_bound() {
    let mut sets = 0;
    for f in fixtures() {
        let (r, _) = check_json(&f);
        let n = r["wrench_vertices"].as_array().unwrap().len();
        if n == 1 {
            let o = polybound(&["bound", &f, "--json"]);
            assert_eq!(o.status.code(), Some(0), "{f}: {}", stderr(&o));
        } else {
            sets += 1;
            // Today `bound` asks for one vertex of a set (exit 2 naming --wrench-vertex); a
            // `bound` over the whole set would exit 0.
            let o = polybound(&["bound", &f, "--json"]);
            match o.status.code() {
                Some(0) => {}
                Some(2) => assert!(stderr(&o).contains("--wrench-vertex"), "{}", stderr(&o)),
                other => panic!("{f}: bound exits {other:?}: {}", stderr(&o)),
            }
            for i in 1..=n {
                let o = polybound(&["bound", &f, "--json", "--wrench-vertex", &i.to_string()]);
                assert_eq!(o.status.code(), Some(0), "{f} vertex {i}: {}", stderr(&o));
            }
        }
    }
    assert_eq!(
        sets, 3,
        "example 6 and the two milling fixtures are wrench sets"
    );
}

/// The report contract tool of the project (shared/tools/check-report), where it is present.
#[test]
fn reports_keep_the_contract() {
    // Beside the checkout only: no absolute path (CI clones next to `shared`).
    let tool = root().join("../shared/tools/check-report");
    if !tool.exists() {
        eprintln!("check-report not found beside the repository: skipped");
        return;
    }
    let dir = scratch_dir("signoff-contract");
    for f in fixtures() {
        let o = polybound(&["check", &f, "--json"]);
        let p = dir.join(format!("{}.json", stem(&f)));
        std::fs::write(&p, o.stdout).unwrap();
        let c = Command::new(&tool).arg("check").arg(&p).output().unwrap();
        assert!(
            c.status.success(),
            "{f}: {}",
            String::from_utf8_lossy(&c.stdout)
        );
    }
}

#[test]
fn certificates_of_every_fixture_verify() {
    let dir = scratch_dir("signoff-certs");
    for f in fixtures() {
        let cert = dir.join(format!("{}.cert.json", stem(&f)));
        let o = polybound(&["check", &f, "--certificate", cert.to_str().unwrap()]);
        assert!(stderr(&o).is_empty());
        let c: Value = serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
        let input: Value =
            serde_json::from_str(&std::fs::read_to_string(root().join(&f)).unwrap()).unwrap();
        assert_eq!(c["input"], input, "the input is embedded verbatim");
        let v = polybound(&["verify", cert.to_str().unwrap()]);
        assert_eq!(
            v.status.code(),
            Some(0),
            "{f}: {}{}",
            stdout(&v),
            stderr(&v)
        );
        let j = polybound(&["verify", cert.to_str().unwrap(), "--json"]);
        let j: Value = serde_json::from_str(&stdout(&j)).unwrap();
        assert_eq!(j["valid"], true);
        assert_eq!(j["verdict"], c["verdict"]);
    }
}

/// Writes a tampered copy of a certificate and verifies it: (exit code, output).
fn verify_tampered(name: &str, fixture: &str, tamper: impl Fn(&mut Value)) -> (i32, String) {
    let dir = scratch_dir("signoff-tamper");
    let cert = dir.join(format!("{name}.json"));
    polybound(&["check", fixture, "--certificate", cert.to_str().unwrap()]);
    let mut c: Value = serde_json::from_str(&std::fs::read_to_string(&cert).unwrap()).unwrap();
    tamper(&mut c);
    std::fs::write(&cert, serde_json::to_string_pretty(&c).unwrap()).unwrap();
    let o = polybound(&["verify", cert.to_str().unwrap()]);
    (o.status.code().unwrap(), stdout(&o) + &stderr(&o))
}

const MILLING: &str = "fixtures/signoff/milling-fixture-clamp-1kN-fails.json";
const EX6: &str = "fixtures/signoff/example6-drilling-torque-interval-paper-preload-fails.json";

#[test]
fn verify_rejects_a_changed_digit() {
    let (code, out) = verify_tampered("digit", MILLING, |c| {
        let s = c["vertices"][7]["force_change"][3]
            .as_str()
            .unwrap()
            .to_string();
        let changed = if s.contains('1') {
            s.replacen('1', "2", 1)
        } else {
            format!("{s}1")
        };
        c["vertices"][7]["force_change"][3] = Value::String(changed);
    });
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("vertices[7].force_change[3]: the certificate says"),
        "{out}"
    );
    // A changed digit in the embedded input changes what everything re-derives from.
    let (code, out) = verify_tampered("input-digit", EX6, |c| {
        c["input"]["wrenches"][1][2] = Value::String("4".into());
    });
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("wrench_vertices[1]: (0, 0, 3) is not a vertex of the input's wrench set"),
        "{out}"
    );
}

#[test]
fn verify_rejects_a_missing_vertex() {
    let (code, out) = verify_tampered("missing", MILLING, |c| {
        c["vertices"].as_array_mut().unwrap().remove(100);
    });
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("vertices: missing the vertex ("), "{out}");
}

#[test]
fn verify_rejects_a_wrong_verdict() {
    let (code, out) = verify_tampered("verdict", MILLING, |c| {
        c["verdict"] = Value::String("pass".into());
        c["witness"] = Value::Null;
    });
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("verdict: the certificate says \"pass\", the listed vertices give \"fail\""),
        "{out}"
    );
    let (code, out) = verify_tampered("witness", EX6, |c| {
        c["witness"]["value"] = Value::String("-1".into());
    });
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("witness.value"), "{out}");
}

#[test]
fn verify_rejects_a_wrong_extreme() {
    let (code, out) = verify_tampered("extreme", EX6, |c| {
        c["contacts"][1]["min_normal_change"] = Value::String("-sqrt(2)".into());
    });
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("contacts[1].min_normal_change: the certificate says -sqrt(2), the listed vertices give -3/2*sqrt(2)"), "{out}");
    let (code, out) = verify_tampered("extreme-at", EX6, |c| {
        c["contacts"][0]["max_tangential_change_at"] = Value::from(1);
    });
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("contacts[0].max_tangential_change_at: vertex 1 does not attain"),
        "{out}"
    );
    let (code, out) = verify_tampered("scale", EX6, |c| {
        c["min_preload_scale"] = Value::String("7/2".into());
    });
    assert_eq!(code, 1, "{out}");
    assert!(
        out.contains("min_preload_scale: the certificate says 7/2, the listed vertices give 4"),
        "{out}"
    );
}

#[test]
fn verify_reports_unreadable_certificates() {
    let dir = scratch_dir("signoff-unreadable");
    let p = dir.join("junk.json");
    std::fs::write(&p, "{\"format\": ").unwrap();
    let o = polybound(&["verify", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("line 1, column"), "{}", stderr(&o));
    std::fs::write(&p, "{\"format\": \"something else\"}").unwrap();
    let o = polybound(&["verify", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("not a polybound certificate"),
        "{}",
        stderr(&o)
    );
    let (code, out) = verify_tampered("bad-number", EX6, |c| {
        c["vertices"][0]["force_change"][0] = Value::String("1/0".into());
    });
    assert_eq!(code, 2, "{out}");
    assert!(
        out.contains("vertices[0].force_change[0]: `1/0` is not an exact number"),
        "{out}"
    );
}

fn write_input(name: &str, text: &str) -> String {
    let dir = scratch_dir("signoff-inputs");
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

/// One message on stderr, exit 2, naming the file and the field.
fn bad(args: &[&str]) -> String {
    let o = polybound(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stdout(&o));
    assert!(stdout(&o).is_empty());
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "{e}");
    e
}

const TWO: &str = r#"{"position": ["1", "-1"], "normal": ["-1", "1"]}, {"position": ["1", "1"], "normal": ["-1", "-1"]}"#;

#[test]
fn errors_name_the_file_and_field() {
    let f = write_input(
        "nofriction.json",
        &format!(r#"{{"contacts": [{TWO}], "wrench": ["1", "0", "0"]}}"#),
    );
    for cmd in ["check", "preload"] {
        let e = bad(&[cmd, &f]);
        assert_eq!(
            e,
            format!("polybound: {f}: contacts[0].friction: `{cmd}` needs a friction coefficient for every contact: give `friction` for this contact or for the whole file\n")
        );
    }
    let f = write_input(
        "somefriction.json",
        r#"{"contacts": [{"position": ["1", "-1"], "normal": ["-1", "1"], "friction": "1"}, {"position": ["1", "1"], "normal": ["-1", "-1"]}], "wrench": ["1", "0", "0"]}"#,
    );
    assert!(bad(&["check", &f]).starts_with(&format!("polybound: {f}: contacts[1].friction: ")));

    let f = write_input(
        "negmu.json",
        &format!(r#"{{"contacts": [{TWO}], "wrench": ["1", "0", "0"], "friction": "-1/2"}}"#),
    );
    assert_eq!(
        bad(&["check", &f]),
        format!("polybound: {f}: friction: the friction coefficient must be ≥ 0, got -1/2\n")
    );

    let f = write_input(
        "unbalanced-preload.json",
        &format!(
            r#"{{"contacts": [{TWO}], "wrench": ["1", "0", "0"], "friction": "2",
                "preload": [{{"tangential": "1", "normal": "1"}}, {{"tangential": "1", "normal": "1"}}]}}"#
        ),
    );
    let e = bad(&["check", &f]);
    assert!(
        e.starts_with(&format!(
            "polybound: {f}: preload: the preload is not in equilibrium: its net wrench is ("
        )),
        "{e}"
    );

    // Two contacts at one point: Ḡ has rank 2 and cannot resist a torque about that point.
    let f = write_input(
        "unbalanced-set.json",
        r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}],
            "wrenches": [["0", "-1", "0"], ["0", "-1", "1"]], "friction": "1"}"#,
    );
    for cmd in ["check", "preload"] {
        assert_eq!(
            bad(&[cmd, &f]),
            format!("polybound: {f}: wrenches[1]: the contacts cannot balance the wrench (0, -1, 1): the grasp matrix has rank 2 and the wrench is outside its range\n")
        );
    }
    let f = write_input(
        "unbalanced-box.json",
        r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}],
            "wrench_box": {"center": ["0", "-1", "0"], "half_width": ["0", "0", "1"]}, "friction": "1"}"#,
    );
    assert!(bad(&["check", &f]).starts_with(&format!("polybound: {f}: wrench_box: corner 1 of the box: the contacts cannot balance the wrench (0, -1, -1)")));

    // `--engine float` signs off (tests/float_signoff_cli.rs) but writes no certificate.
    let cert = scratch_dir("signoff-inputs").join("float-cert.json");
    let e = bad(&[
        "check",
        EX6,
        "--engine",
        "float",
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert!(
        e.contains(&format!("{EX6}: --certificate needs --engine exact")),
        "{e}"
    );
    assert!(!cert.exists());
}

/// Runs the binary with a memory cap (`POLYBOUND_AVAILABLE_MEMORY`, bytes).
fn run_capped(args: &[&str], bytes: u64) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(root())
        .env("POLYBOUND_AVAILABLE_MEMORY", bytes.to_string())
        .output()
        .expect("the binary runs")
}

/// A vertex list beyond memory is refused (exit 2, one message) before it is built: with
/// `--certificate` (which lists every vertex). A rational file's vertices are counted
/// exactly (the report's own vertex_count); others are bounded by C(2k, 3) bases per wrench
/// vertex. Without `--certificate` the stream holds no list, in Q and in Q(√d) alike, so
/// the same cap does not stop it.
#[test]
fn vertex_lists_beyond_memory_exit_2() {
    let out = scratch_dir("signoff-memory-guard").join("cert.json");
    let out = out.to_str().unwrap();
    // Rational: the milling fixture, counted exactly.
    let milling = "fixtures/signoff/milling-fixture-clamp-1kN-fails.json";
    let (report, _) = check_json(milling);
    let v = report["vertex_count"].as_u64().unwrap();
    let o = run_capped(&["check", milling, "--certificate", out], 100);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.starts_with(&format!(
            "polybound: {milling}: contacts: the certificate lists every vertex: {v} vertices of P̄ with 8 coordinates each, at least "
        )),
        "{e}"
    );
    assert!(e.contains("more than half of the 100 bytes available; drop --certificate"));
    assert_eq!(e.lines().count(), 1);
    assert!(!Path::new(out).exists(), "nothing written");
    // Q(√2), two contacts: not counted, bounded by C(4, 3) = 4 bases and one wrench vertex.
    let qsqrt2 = "fixtures/signoff/example1-grasp-mu-half-no-preload-exists.json";
    let o = run_capped(&["check", qsqrt2, "--certificate", out], 100);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.starts_with(&format!(
            "polybound: {qsqrt2}: contacts: the certificate lists every vertex: up to 4 vertices of P̄ with 4 coordinates each, at least "
        )),
        "{e}"
    );
    // … while the streamed report of the same file needs no room for a list.
    let o = run_capped(&["check", qsqrt2], 100);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    // With room, both run as before.
    let o = run_capped(&["check", milling, "--certificate", out], 1 << 40);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(Path::new(out).exists());
    let o = run_capped(&["check", qsqrt2], 1 << 40);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}
