//! The `bound` command end to end: the reports of docs/format.md ("bound report") for the
//! paper's fixtures (insta snapshots, reviewed line by line), and every kind of bad input
//! with its exit code and message.

use crate::support;

use std::path::PathBuf;
use std::process::Command;
use support::{polybound, stderr, stdout, BIN};

#[test]
fn example3_json_report() {
    let o = polybound(&["bound", "fixtures/paper/example3.json", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn example3_text_report() {
    let o = polybound(&["bound", "fixtures/paper/example3.json"]);
    assert_eq!(o.status.code(), Some(0));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn example1_json_report() {
    let o = polybound(&["bound", "fixtures/paper/example1.json", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn example2_json_reports() {
    for f in ["example2-vertical", "example2-horizontal"] {
        let o = polybound(&["bound", &format!("fixtures/paper/{f}.json"), "--json"]);
        assert_eq!(o.status.code(), Some(0));
        insta::assert_snapshot!(f, stdout(&o));
    }
}

#[test]
fn example4_json_report() {
    let o = polybound(&["bound", "fixtures/paper/example4.json", "--json"]);
    assert_eq!(o.status.code(), Some(0));
    insta::assert_snapshot!(stdout(&o));
}

/// `--algorithm simplex` (the paper's LP route) prints the same report as the default.
#[test]
fn simplex_route_prints_the_same_reports() {
    for f in [
        "example1",
        "example2-vertical",
        "example2-horizontal",
        "example3",
        "example4",
    ] {
        let path = format!("fixtures/paper/{f}.json");
        let a = polybound(&["bound", &path, "--json"]);
        let b = polybound(&["bound", &path, "--json", "--algorithm", "simplex"]);
        assert_eq!(stdout(&a), stdout(&b), "{f}");
    }
}

/// Writes `text` to a fresh file and runs `bound` on it.
fn bound_on(name: &str, text: &str) -> (Option<i32>, String) {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("bad-inputs");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    let o = Command::new(BIN).arg("bound").arg(&path).output().unwrap();
    assert!(stdout(&o).is_empty(), "a failed run prints no report");
    let err = stderr(&o);
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    (
        o.status.code(),
        err.replace(&format!("{}", path.display()), name)
            .trim_end()
            .to_string(),
    )
}

const TWO: &str =
    r#"[{"position": [0, 0], "normal": [0, 1]}, {"position": [1, 0], "normal": [0, 1]}]"#;

#[test]
fn bad_inputs_exit_2_with_one_message_naming_file_and_field() {
    let cases: Vec<(&str, String, &str)> = vec![
        ("malformed.json", "{\"contacts\": [\n".into(), "polybound: malformed.json: line 2, column 0: invalid JSON: EOF while parsing a list"),
        (
            "typo.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, 0], "fricton": "1/2"}}"#),
            "polybound: typo.json: fricton: unknown key `fricton` (did you mean `friction`?); allowed: name, dimension, contacts, wrench, force, at, wrenches, wrench_box, friction, preload, stiffness, stiffness_ratio",
        ),
        (
            "contact-typo.json",
            r#"{"contacts": [{"position": [0, 0], "normall": [0, 1]}, {"position": [1, 0], "normal": [0, 1]}], "wrench": [0, 1, 0]}"#.into(),
            "polybound: contact-typo.json: contacts[0].normall: unknown key `normall` (did you mean `normal`?); allowed: position, normal, friction",
        ),
        ("missing.json", r#"{"wrench": [0, 1, 0]}"#.into(), "polybound: missing.json: contacts: missing field: the file must list its contacts"),
        ("no-wrench.json", format!(r#"{{"contacts": {TWO}}}"#), "polybound: no-wrench.json: wrench: missing field: give `wrench`, `force` + `at`, `wrenches` or `wrench_box`"),
        (
            "one.json",
            r#"{"contacts": [{"position": [0, 0], "normal": [0, 1]}], "wrench": [0, 1, 0]}"#.into(),
            "polybound: one.json: contacts: a grasp needs at least 2 contacts, found 1",
        ),
        (
            "zero-normal.json",
            r#"{"contacts": [{"position": [0, 0], "normal": ["0", "0/5"]}, {"position": [1, 0], "normal": [0, 1]}], "wrench": [0, 1, 0]}"#.into(),
            "polybound: zero-normal.json: contacts[0].normal: the normal is the zero vector; it must point into the object",
        ),
        (
            "not-a-number.json",
            r#"{"contacts": [{"position": [0, "abc"], "normal": [0, 1]}, {"position": [1, 0], "normal": [0, 1]}], "wrench": [0, 1, 0]}"#.into(),
            "polybound: not-a-number.json: contacts[0].position[1]: `abc` is not an exact number: unexpected `a` (at character 1)",
        ),
        (
            "bool.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, true]}}"#),
            "polybound: bool.json: wrench[2]: expected a number, found a boolean",
        ),
        (
            "short.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1]}}"#),
            "polybound: short.json: wrench: expected 3 numbers, found 2",
        ),
        (
            "mixed-radicands.json",
            r#"{"contacts": [{"position": [0, "sqrt(2)"], "normal": [0, 1]}, {"position": [1, 0], "normal": ["sqrt(3)", 1]}], "wrench": [0, 1, 0]}"#.into(),
            "polybound: mixed-radicands.json: contacts[1].normal[0]: sqrt(3) mixes square-root radicands: contacts[0].position[1] uses sqrt(2); one file must use one radicand",
        ),
        (
            "long-number.json",
            format!(r#"{{"contacts": [{{"position": [0, "{}"], "normal": [0, 1]}}, {{"position": [1, 0], "normal": [0, 1]}}], "wrench": [0, 1, 0]}}"#, "7".repeat(201)),
            "polybound: long-number.json: contacts[0].position[1]: `7777777777777777777777777777777777777777…` is not an exact number: number is 201 characters long; the limit is 200 (at character 1)",
        ),
        (
            "huge-exponent.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, "1e401", 0]}}"#),
            "polybound: huge-exponent.json: wrench[1]: `1e401` is not an exact number: exponent beyond ±400 (at character 1)",
        ),
        (
            "unbalanced-wrench.json",
            r#"{"contacts": [{"position": [0, 0], "normal": [0, 1]}, {"position": [0, 0], "normal": [1, 1]}], "wrench": [0, 0, 1]}"#.into(),
            "polybound: unbalanced-wrench.json: wrench: the contacts cannot balance this wrench: the grasp matrix has rank 2 and the wrench is outside its range",
        ),
        (
            "negative-mu.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, 0], "friction": "-0.5"}}"#),
            "polybound: negative-mu.json: friction: the friction coefficient must be ≥ 0, got -1/2",
        ),
        (
            "unbalanced-preload.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, 0], "preload": [{{"tangential": 0, "normal": 1}}, {{"tangential": 0, "normal": 2}}]}}"#),
            "polybound: unbalanced-preload.json: preload: the preload is not in equilibrium: its net wrench is (0, 3, 2), not 0",
        ),
        (
            "duplicate-key.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, 0], "wrench": [0, 2, 0]}}"#),
            "polybound: duplicate-key.json: line 1, column 124: invalid JSON: duplicate key `wrench`",
        ),
        (
            "two-wrenches.json",
            format!(r#"{{"contacts": {TWO}, "wrench": [0, 1, 0], "force": [0, 1], "at": [0, 0]}}"#),
            "polybound: two-wrenches.json: force: give one external wrench: `wrench` and `force` both appear",
        ),
        ("not-an-object.json", "[1, 2]".into(), "polybound: not-an-object.json: expected an object, found an array"),
        ("empty.json", "".into(), "polybound: empty.json: line 1, column 0: invalid JSON: EOF while parsing a value"),
    ];
    let mut failures = Vec::new();
    for (name, text, want) in &cases {
        let (code, got) = bound_on(name, text);
        if code != Some(2) || got != *want {
            failures.push(format!(
                "{name}: exit {code:?}\n  got:  {got}\n  want: {want}"
            ));
        }
    }
    assert!(failures.is_empty(), "\n{}", failures.join("\n"));
}

#[test]
fn missing_file_and_bad_flags_exit_2() {
    let o = polybound(&["bound", "no/such/file.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).starts_with("polybound: no/such/file.json: cannot read:"),
        "{}",
        stderr(&o)
    );
    let o = polybound(&[
        "bound",
        "fixtures/paper/example3.json",
        "--engine",
        "quantum",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("invalid value 'quantum' for '--engine"),
        "{}",
        stderr(&o)
    );
    let o = polybound(&[
        "bound",
        "fixtures/paper/example3.json",
        "--wrench-vertex",
        "2",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--wrench-vertex 2 is out of range: the wrench set has 1 vertices"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn help_teaches() {
    let o = polybound(&["bound", "--help"]);
    assert_eq!(o.status.code(), Some(0));
    let h = stdout(&o);
    for needle in [
        "--json",
        "--engine",
        "--algorithm",
        "--wrench-vertex",
        "FILE",
        "POLYBOUND_AVAILABLE_MEMORY",
        "docs/spatial.md",
    ] {
        assert!(h.contains(needle), "bound --help lacks {needle}:\n{h}");
    }
}

/// `--timeout` ends work cleanly: exit 2 and a message naming the file and the budget.
#[test]
fn timeout_ends_work_with_exit_2() {
    // 150 contacts on a circle-ish polygon: C(300, 3) ≈ 4.5 million basic solutions, far more
    // than a 0.2 s budget allows.
    let contacts: Vec<String> = (0i64..150)
        .map(|i| {
            let (x, y) = (i % 13 - 6, i / 13 - 6);
            format!(
                r#"{{"position": [{x}, {y}], "normal": [{}, {}]}}"#,
                -x.signum().max(1) * (1 + i % 3),
                1 + i % 5
            )
        })
        .collect();
    let text = format!(
        r#"{{"contacts": [{}], "wrench": [1, 2, 3]}}"#,
        contacts.join(", ")
    );
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join("big-grasp.json");
    std::fs::write(&path, text).unwrap();
    let start = std::time::Instant::now();
    // A memory cap far above the report's size keeps the size guard (which counts the
    // vertices, fast at k = 150) from answering first: the work itself must hit the budget.
    let o = Command::new(BIN)
        .args(["bound", "--timeout", "0.2"])
        .arg(&path)
        .env("POLYBOUND_AVAILABLE_MEMORY", "1000000000000000000")
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim_end(),
        format!(
            "polybound: {}: time budget of 0.2 s exceeded",
            path.display()
        )
    );
    assert!(start.elapsed().as_secs_f64() < 10.0);
    let o = polybound(&["bound", "fixtures/paper/example1.json", "--timeout=0"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        stderr(&o).trim_end(),
        "polybound: --timeout must be a positive number of seconds, got 0"
    );
}

/// A wrench set: by default the nominal wrench (here the centroid (0, 3/2, 0) of the two
/// vertices), `--wrench-vertex I` one vertex, `--whole-set` the union P̄(W).
#[test]
fn wrench_sets_choose_what_to_bound() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let path = dir.join("wrench-set.json");
    std::fs::write(
        &path,
        format!(r#"{{"contacts": {TWO}, "wrenches": [[0, 1, 0], [0, 2, 0]]}}"#),
    )
    .unwrap();
    let run = |extra: &[&str]| {
        let o = Command::new(BIN)
            .arg("bound")
            .arg(&path)
            .arg("--json")
            .args(extra)
            .output()
            .unwrap();
        (
            o.status.code(),
            serde_json::from_slice::<serde_json::Value>(&o.stdout).ok(),
            stderr(&o),
        )
    };
    let (code, r, _) = run(&[]);
    assert_eq!(code, Some(0));
    let r = r.unwrap();
    assert_eq!(r["wrenches"], serde_json::json!([["0", "3/2", "0"]]));
    assert!(r["wrench_choice"]
        .as_str()
        .unwrap()
        .starts_with("the centroid of the wrench set's 2 vertices"));
    let (code, r, _) = run(&["--wrench-vertex", "2"]);
    assert_eq!(code, Some(0));
    assert_eq!(r.unwrap()["wrenches"], serde_json::json!([["0", "2", "0"]]));
    let (code, r, _) = run(&["--whole-set"]);
    assert_eq!(code, Some(0));
    let r = r.unwrap();
    assert_eq!(r["wrenches"].as_array().unwrap().len(), 2);
    // The union over a segment of wrenches is one dimension more than each P̄_w.
    let (_, single, _) = run(&["--wrench-vertex", "1"]);
    let dim = |v: &serde_json::Value| {
        v["pieces"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["dimension"].as_u64().unwrap())
            .max()
            .unwrap()
    };
    assert_eq!(dim(&r), dim(&single.unwrap()) + 1);
    let (code, _, err) = run(&["--whole-set", "--wrench-vertex", "1"]);
    assert_eq!(code, Some(2));
    assert!(err.contains("cannot be used with"), "{err}");
}
