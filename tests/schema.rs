//! The JSON Schemas of `polybound schema NAME` (docs/format.md, "Schemas") against the
//! reports themselves: every JSON report stored by the golden suite (tests/golden: every
//! fixture, generated grasps, both engines, both dimensions) must validate against the
//! schema of its command, and every fixture must have its `bound` and `check` reports among
//! them. tests/golden.rs proves that those stored reports are what the binary prints, so
//! together the two say: the binary's reports follow their schemas.

use crate::support;

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::process::Command;
use support::BIN;

fn schema(name: &str) -> serde_json::Value {
    let out = Command::new(BIN).args(["schema", name]).output().unwrap();
    assert!(out.status.success(), "schema {name}: {out:?}");
    serde_json::from_slice(&out.stdout).unwrap()
}

fn validator(name: &str) -> jsonschema::Validator {
    jsonschema::validator_for(&schema(name))
        .unwrap_or_else(|e| panic!("schema {name} is not a valid JSON Schema: {e}"))
}

/// The schema a golden case's stdout follows, from its arguments; `None` for text reports.
fn report_name(args: &[&str]) -> Option<&'static str> {
    let has = |f: &str| args.contains(&f);
    if !has("--json") && !has("--batch") {
        return None;
    }
    Some(match args[0] {
        "bound" if has("--summary") => "bound-summary",
        "bound" => "bound",
        "check" if has("--batch") => "check-batch",
        "check" if has("--summary") => "check-summary",
        "check" => "check",
        "preload" => "preload",
        "response" => "response",
        "verify" => "verify",
        "plot" => "plot",
        _ => return None,
    })
}

struct Case {
    name: String,
    input: String,
    args: Vec<String>,
}

fn cases() -> Vec<Case> {
    let mut v = Vec::new();
    for manifest in ["tests/golden/cases.txt", "tests/golden/cases-slow.txt"] {
        let text = std::fs::read_to_string(manifest).unwrap();
        for line in text.lines() {
            if line.trim().is_empty() || line.starts_with('#') {
                continue;
            }
            let mut f = line.split('\t');
            let (name, input, args) = (f.next().unwrap(), f.next().unwrap(), f.next().unwrap());
            v.push(Case {
                name: name.into(),
                input: input.into(),
                args: args.split(' ').map(String::from).collect(),
            });
        }
    }
    v
}

fn exit_code(case: &str) -> String {
    let meta = std::fs::read_to_string(format!("tests/golden/out/{case}.meta")).unwrap();
    meta.lines().next().unwrap().to_string()
}

fn errors(v: &jsonschema::Validator, doc: &serde_json::Value) -> Vec<String> {
    v.iter_errors(doc)
        .map(|e| format!("at {}: {e}", e.instance_path()))
        .take(3)
        .collect()
}

#[test]
fn every_stored_report_follows_its_schema() {
    let names = [
        "bound",
        "bound-summary",
        "check",
        "check-summary",
        "check-batch",
        "preload",
        "response",
        "verify",
        "plot",
        "certificate",
    ];
    let validators: BTreeMap<&str, jsonschema::Validator> =
        names.iter().map(|n| (*n, validator(n))).collect();
    let mut failures = Vec::new();
    let mut checked: BTreeMap<&str, usize> = BTreeMap::new();
    let mut covered: BTreeSet<(String, &str)> = BTreeSet::new();
    for case in cases() {
        let args: Vec<&str> = case.args.iter().map(String::as_str).collect();
        let code = exit_code(&case.name);
        if code != "exit=0" && code != "exit=1" {
            continue; // an error: stderr only
        }
        if let Some(name) = report_name(&args) {
            let out =
                std::fs::read_to_string(format!("tests/golden/out/{}.stdout", case.name)).unwrap();
            let docs: Vec<&str> = if name == "check-batch" {
                out.lines().collect()
            } else {
                vec![&out]
            };
            for text in docs {
                let mut doc: serde_json::Value = serde_json::from_str(text)
                    .unwrap_or_else(|e| panic!("{}: stdout is not JSON: {e}", case.name));
                if doc["seconds"] == "<t>" {
                    doc["seconds"] = 0.into(); // the golden suite masks the timing
                }
                for e in errors(&validators[name], &doc) {
                    failures.push(format!("{} ({name}): {e}", case.name));
                }
                *checked.entry(name).or_default() += 1;
            }
            covered.insert((case.input.clone(), name));
        }
        // The certificate `check --certificate {out}…` wrote (either dimension).
        let file = format!("tests/golden/out/{}.file", case.name);
        if args[0] == "check" && args.contains(&"--certificate") && Path::new(&file).exists() {
            let doc: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
            for e in errors(&validators["certificate"], &doc) {
                failures.push(format!("{} (certificate): {e}", case.name));
            }
            *checked.entry("certificate").or_default() += 1;
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Each schema met real reports, and enough of them to mean something.
    for n in names {
        assert!(
            checked.get(n).copied().unwrap_or(0) >= 2,
            "schema {n}: {checked:?}"
        );
    }
    assert!(checked.values().sum::<usize>() >= 300, "{checked:?}");
    // Every fixture's bound and check reports are among those validated.
    let mut missing = Vec::new();
    for dir in ["fixtures", "fixtures3d"] {
        for f in fixture_files(Path::new(dir)) {
            for report in ["bound", "check"] {
                if !covered.contains(&(f.clone(), report)) && !refused_for_friction(&f, report) {
                    missing.push(format!("{f}: {report} --json"));
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "no golden JSON case for:\n{}",
        missing.join("\n")
    );
}

/// Whether `polybound REPORT FILE --json` refuses the file as an input error because a
/// contact has no friction coefficient (the paper's frictionless examples have no check
/// report).
fn refused_for_friction(file: &str, report: &str) -> bool {
    let out = Command::new(BIN)
        .args([report, file, "--json"])
        .output()
        .unwrap();
    out.status.code() == Some(2)
        && String::from_utf8_lossy(&out.stderr).contains("needs a friction coefficient")
}

/// The grasp files under `dir` (certificates and expected-output files excluded), as
/// repository-relative paths.
fn fixture_files(dir: &Path) -> Vec<String> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            out.extend(fixture_files(&p));
        } else {
            let s = p.to_string_lossy().to_string();
            let lower = s.to_lowercase();
            if s.ends_with(".json") && !lower.contains("certificate") && !lower.contains("expected")
            {
                out.push(s);
            }
        }
    }
    out.sort();
    out
}

/// The schemas are strict: an undocumented field, a value that is not text, or a missing
/// field is refused — so the test above would see a report drift from its type.
#[test]
fn schemas_refuse_drifted_reports() {
    let v = validator("check-summary");
    let out = Command::new(BIN)
        .args([
            "check",
            "fixtures/signoff/milling-fixture-clamp-51kN-passes.json",
            "--summary",
            "--json",
        ])
        .output()
        .unwrap();
    let good: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.is_valid(&good), "{:?}", errors(&v, &good));
    let mut extra = good.clone();
    extra["undocumented"] = true.into();
    assert!(!v.is_valid(&extra));
    let mut number = good.clone();
    number["extremes"][0]["min_normal_change"] = serde_json::json!(-1.5);
    assert!(!v.is_valid(&number));
    let mut missing = good.clone();
    missing.as_object_mut().unwrap().remove("verdict");
    assert!(!v.is_valid(&missing));
    // Either dimension: a planar bound report is not a 3-D one and vice versa, and a
    // planar report with a 3-D key is refused.
    let b = validator("bound");
    let out = Command::new(BIN)
        .args(["bound", "fixtures/paper/example3.json", "--json"])
        .output()
        .unwrap();
    let mut planar: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(b.is_valid(&planar));
    planar["tangent_frames"] = serde_json::json!([]);
    assert!(!b.is_valid(&planar));
}

#[test]
fn schema_without_a_name_lists_the_reports_and_an_unknown_name_is_exit_2() {
    let out = Command::new(BIN).arg("schema").output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for n in ["bound", "check-summary", "certificate"] {
        assert!(text.contains(&format!("  {n} ")), "{text}");
    }
    let out = Command::new(BIN)
        .args(["schema", "bounds"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("invalid value 'bounds'"), "{err}");
}
