//! The two exact routes of `check` and `preload` give the same answer: the stream (the
//! filtered number kernel, the default) and `--route generic` (every vertex listed in exact
//! field arithmetic, the reference), on every fixture (planar and 3-D) and on generated
//! files of each kind — small integers, 4-decimal CAD coordinates, Q(√3), integer and
//! 4-decimal spheres — in text, JSON and `--summary --json` (`check`), and text, JSON and
//! both objectives (`preload`, planar files, with and without a preload of their own). The
//! only difference allowed is the stream's `statistics` block, which the generic route
//! does not have. And input errors come before the routes' resource guards.

use crate::support;

use polybound_crosscheck::families::family;
use std::path::{Path, PathBuf};
use std::process::Command;
use support::BIN;

fn run(args: &[&str]) -> (Option<i32>, String, String) {
    let o = Command::new(BIN).args(args).output().expect("runs");
    (
        o.status.code(),
        String::from_utf8(o.stdout).expect("utf-8"),
        String::from_utf8(o.stderr).expect("utf-8"),
    )
}

/// Every fixture and the generated files (written under a directory named by `tag`, one
/// per test: the tests run in parallel).
fn files_all(tag: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = ["fixtures", "fixtures3d"]
        .iter()
        .flat_map(|d| support::json_files(Path::new(d)))
        .filter(|p| {
            let name = p.to_string_lossy().to_lowercase();
            !name.contains("certificate") && !name.contains("expected")
        })
        .collect();
    let dir = std::env::temp_dir().join(format!("polybound-routes-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for (name, k) in [
        ("bench", 6),
        ("ring-int", 7),
        ("ring-cad", 7),
        ("ring-sqrt3", 6),
        ("sphere-int", 4),
        ("sphere-cad", 4),
        ("sphere-int", 5),
    ] {
        let p = dir.join(format!("{name}-{k}.json"));
        let text = family(name, k, 0).expect("known family").to_string();
        std::fs::write(&p, text).expect("write");
        v.push(p);
    }
    v.sort();
    v
}

fn without_statistics(text: &str) -> (serde_json::Value, bool) {
    let mut v: serde_json::Value = serde_json::from_str(text).expect("JSON");
    let had = v
        .as_object_mut()
        .expect("an object")
        .remove("statistics")
        .is_some();
    (v, had)
}

fn compare(file: &Path, mode: &[&str]) {
    compare_command("check", file, mode);
}

fn compare_command(command: &str, file: &Path, mode: &[&str]) {
    let f = file.to_str().expect("utf-8 path");
    let mut a = vec![command, f];
    a.extend_from_slice(mode);
    let mut b = a.clone();
    b.extend_from_slice(&["--route", "generic"]);
    let (ca, sa, ea) = run(&a);
    let (cb, sb, eb) = run(&b);
    assert_eq!(ca, cb, "{a:?}: exit codes differ ({ea} / {eb})");
    assert_eq!(ea, eb, "{a:?}: stderr differs");
    if ca == Some(2) {
        return; // the same refusal by both routes
    }
    if mode.contains(&"--summary") {
        let (va, stream_stats) = without_statistics(&sa);
        let (vb, generic_stats) = without_statistics(&sb);
        assert_eq!(va, vb, "{a:?}: summaries differ");
        assert!(
            !generic_stats,
            "{b:?}: the generic route has no filter statistics"
        );
        let known = std::fs::read_to_string(file)
            .expect("read")
            .contains("stiffness");
        assert_eq!(
            stream_stats, !known,
            "{a:?}: statistics exactly when the stream answered"
        );
    } else {
        assert_eq!(sa, sb, "{a:?}: reports differ");
    }
}

#[test]
fn stream_and_generic_route_agree_on_every_fixture_and_generated_file() {
    let files = files_all("check");
    assert!(files.len() >= 30, "fixtures found: {}", files.len());
    for f in &files {
        for mode in [&["--json"][..], &["--summary", "--json"], &[]] {
            compare(f, mode);
        }
    }
}

/// Planar files, and for every one whose optimal preload exists a copy carrying that
/// preload as its own (so that the least scale of a given preload is compared too).
#[test]
fn preload_routes_agree_on_every_planar_fixture_and_generated_file() {
    let dir = std::env::temp_dir().join(format!("polybound-preload-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let mut files: Vec<PathBuf> = Vec::new();
    for f in files_all("preload") {
        let s = f.to_string_lossy().to_string();
        // 3-D preload and files with stiffness knowledge have one (listed) route.
        if s.contains("fixtures3d") || s.contains("sphere") || s.contains("stiffness") {
            continue;
        }
        files.push(f.clone());
        let (code, out, _) = run(&["preload", &s, "--json"]);
        if code != Some(0) {
            continue;
        }
        let r: serde_json::Value = serde_json::from_str(&out).expect("JSON");
        let Some(p) = r["optimal"]["preload"].as_array() else {
            continue;
        };
        let mut g: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&f).expect("read")).expect("JSON");
        let forces: Vec<serde_json::Value> = p
            .iter()
            .map(|e| serde_json::json!({"force": e["force"].clone()}))
            .collect();
        g["preload"] = serde_json::Value::Array(forces);
        let name = f.file_stem().expect("a name").to_string_lossy().to_string();
        let q = dir.join(format!("{name}-preloaded.json"));
        std::fs::write(&q, g.to_string()).expect("write");
        files.push(q);
    }
    assert!(files.len() >= 20, "files: {}", files.len());
    for f in &files {
        for mode in [&["--json"][..], &["--objective", "sum", "--json"], &[]] {
            compare_command("preload", f, mode);
        }
    }
}

#[test]
fn generic_route_is_refused_with_the_float_engine() {
    let (code, out, err) = run(&[
        "check",
        "fixtures/paper/example3.json",
        "--engine",
        "float",
        "--route",
        "generic",
    ]);
    assert_eq!(code, Some(2));
    assert!(out.is_empty());
    assert_eq!(
        err.trim_end(),
        "polybound: fixtures/paper/example3.json: --route generic is a route of the exact engine: drop --engine float"
    );
    let f = "fixtures/signoff/milling-fixture-clamp-1kN-fails.json";
    let (code, out, err) = run(&["preload", f, "--engine", "float", "--route", "generic"]);
    assert_eq!(code, Some(2));
    assert!(out.is_empty());
    assert_eq!(
        err.trim_end(),
        format!(
            "polybound: {f}: --route generic is a route of the exact engine: drop --engine float"
        )
    );
}

/// 200 frictionless contacts: both routes' memory guard would refuse the grasp (C(400, 3)
/// bases), but the missing friction coefficient is the error a user must see first.
#[test]
fn input_errors_come_before_the_size_guard() {
    let contacts: Vec<String> = (0..200)
        .map(|i| {
            let (x, y) = ((i % 20) as i64 - 10, (i / 20) as i64 - 5);
            format!(
                r#"{{"position": ["{x}", "{y}"], "normal": ["{}", "1"]}}"#,
                i % 3
            )
        })
        .collect();
    let text = format!(
        r#"{{"contacts": [{}], "wrench": ["0", "-1", "0"]}}"#,
        contacts.join(", ")
    );
    let dir = std::env::temp_dir().join(format!("polybound-order-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join("frictionless.json");
    std::fs::write(&p, text).expect("write");
    let f = p.to_str().expect("utf-8");
    let cert = dir.join("cert.json");
    let cert = cert.to_str().expect("utf-8");
    for extra in [&[][..], &["--route", "generic"], &["--certificate", cert]] {
        let mut args = vec!["check", f];
        args.extend_from_slice(extra);
        let (code, out, err) = run(&args);
        assert_eq!(code, Some(2), "{args:?}: {err}");
        assert!(out.is_empty());
        assert!(
            err.starts_with(&format!(
                "polybound: {f}: contacts[0].friction: `check` needs a friction coefficient"
            )),
            "{args:?}: {err}"
        );
    }
}

/// A normal written exactly (`sqrt(3)`) beside a 15-decimal cut of the same direction, at a
/// coincident position: some bases' determinants a + b√3 nearly cancel (a ≈ −b√3), whose
/// f64 sum held 0 and made the exact solver panic ("D > 0"). Both routes must answer, and
/// agree (docs/kernel.md, "Values of Q(√d) that nearly cancel").
#[test]
fn a_cut_of_sqrt3_beside_the_exact_ray_is_decided() {
    let dir = std::env::temp_dir().join(format!("polybound-cut-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let p = dir.join("cut.json");
    std::fs::write(
        &p,
        r#"{"contacts": [
            {"position": ["0", "0"], "normal": ["sqrt(3)", "1"]},
            {"position": ["0", "-1"], "normal": ["0", "1"]},
            {"position": ["0", "0"], "normal": ["-1", "1.732050807568877"]}],
           "friction": "1/2", "wrench": ["0", "-1", "1"]}"#,
    )
    .expect("write");
    for mode in [&["--summary", "--json"][..], &["--json"], &[]] {
        let (code, _, err) = run(&[&["check", p.to_str().expect("utf-8")][..], mode].concat());
        assert!(
            matches!(code, Some(0 | 1)),
            "check {mode:?}: {code:?} {err}"
        );
        compare(&p, mode);
    }
    let (code, _, err) = run(&["preload", p.to_str().expect("utf-8"), "--json"]);
    assert!(matches!(code, Some(0)), "preload: {code:?} {err}");
    compare_command("preload", &p, &["--json"]);
}
