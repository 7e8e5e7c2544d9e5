//! `preload` on three-dimensional files through the binary. The report's numbers are
//! cross-checked with a second route, `check`: the optimal preload, written back into the
//! file, passes `check` (circular cones, although the LP used inscribed pyramids); the least
//! scale λ passes and 99/100·λ fails.

use crate::support;

use serde_json::{json, Value};
use std::path::Path;
use support::{polybound, root, scratch_dir};

fn preload_json(path: &str, extra: &[&str]) -> Value {
    let mut args = vec!["preload", path, "--json"];
    args.extend_from_slice(extra);
    let o = polybound(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{path}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_str(&String::from_utf8(o.stdout).unwrap()).unwrap()
}

/// The fixture with its preload replaced by `preload` (α per contact), written to `dir`;
/// `check`'s exit code on it.
fn check_with(dir: &Path, fixture: &str, preload: Value) -> i32 {
    let mut g: Value =
        serde_json::from_str(&std::fs::read_to_string(root().join(fixture)).unwrap()).unwrap();
    g["preload"] = preload;
    let path = dir.join("with-preload.json");
    std::fs::write(&path, serde_json::to_string(&g).unwrap()).unwrap();
    let o = polybound(&["check", path.to_str().unwrap()]);
    o.status.code().unwrap()
}

/// α_n = `n` at each of the four contacts of squeeze4, no tangential part.
fn uniform(n: &str) -> Value {
    Value::Array(vec![json!({"tangential": ["0", "0"], "normal": n}); 4])
}

fn alpha_preload(entries: &Value) -> Value {
    Value::Array(
        entries
            .as_array()
            .unwrap()
            .iter()
            .map(|e| json!({"tangential": e["tangential"], "normal": e["normal"]}))
            .collect(),
    )
}

const SIGNOFF: [&str; 4] = [
    "fixtures3d/signoff/squeeze4-preload-10-passes.json",
    "fixtures3d/signoff/squeeze4-preload-1-100-fails.json",
    "fixtures3d/signoff/squeeze4-pyramid8-preload-10-passes.json",
    "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json",
];

#[test]
fn optimal_preload_passes_check_for_both_objectives() {
    let dir = scratch_dir("spatial-preload-optimal");
    for f in SIGNOFF.iter().chain(&["fixtures3d/box4.json"]) {
        for objective in ["max", "sum"] {
            let r = preload_json(f, &["--objective", objective]);
            assert_eq!(r["dimension"], 3);
            assert_eq!(r["coordinates"][0], "u1");
            assert_eq!(r["objective"], objective);
            let o = &r["optimal"];
            assert_eq!(o["feasible"], true, "{f}");
            // Circular cones are replaced by the inscribed 8-pyramid (conservative); a
            // pyramid file keeps its own.
            let pyramid_file = f.contains("pyramid8");
            assert_eq!(r["conservative"], !pyramid_file, "{f}");
            assert_eq!(
                r["cones"][0],
                if pyramid_file {
                    "pyramid 8"
                } else {
                    "circular"
                }
            );
            assert_eq!(r["synthesis_cones"][0], "pyramid 8");
            // Second route: the file with the optimal preload passes `check` exactly.
            assert_eq!(
                check_with(&dir, f, alpha_preload(&o["preload"])),
                0,
                "{f} {objective}"
            );
        }
    }
}

#[test]
fn least_scale_is_checks_and_is_the_least() {
    let dir = scratch_dir("spatial-preload-scale");
    // squeeze4 with α_n = 10 everywhere: λ = 1/10 (check's value), i.e. α_n = 1 is the least
    // uniform squeeze; by `check`: 1 passes, 99/100 fails.
    for f in [SIGNOFF[0], SIGNOFF[2]] {
        let r = preload_json(f, &[]);
        assert_eq!(r["min_preload_scale"], "1/10", "{f}");
        assert_eq!(r["min_preload_scale_from"], "check");
        assert_eq!(r["scaled_preload"][0], json!(["0", "0", "1"]));
        assert_eq!(check_with(&dir, f, uniform("1")), 0, "{f}");
        assert_eq!(check_with(&dir, f, uniform("99/100")), 1, "{f}");
    }
    // The wrench box: λ = 3/100 + sqrt(26)/50 ≈ 0.13198, outside Q: no scaled preload; by
    // `check`: α_n = 13199/10000 passes, 13197/10000 fails (10λ ≈ 1.31980).
    let r = preload_json(SIGNOFF[3], &[]);
    assert_eq!(r["min_preload_scale"], "3/100+1/50*sqrt(26)");
    assert!(r["scaled_preload"].is_null());
    assert_eq!(check_with(&dir, SIGNOFF[3], uniform("13199/10000")), 0);
    assert_eq!(check_with(&dir, SIGNOFF[3], uniform("13197/10000")), 1);
    // Without a preload there is no scale.
    let r = preload_json("fixtures3d/tripod.json", &[]);
    assert!(r["given_preload"].is_null() && r["min_preload_scale"].is_null());
}

#[test]
fn text_report_float_engine_and_planar_files() {
    let o = polybound(&["preload", SIGNOFF[0]]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("inscribed 8-sided pyramids"), "{text}");
    assert!(text.contains("λ = 1/10"), "{text}");
    assert!(text.contains("optimal equilibrium preload"), "{text}");
    let o = polybound(&["preload", SIGNOFF[0], "--engine", "float"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("three-dimensional"));
    // A planar file still takes the planar report (no `dimension`, labels t/n).
    let r = preload_json(
        "fixtures/signoff/example6-drilling-torque-interval-paper-preload-fails.json",
        &[],
    );
    assert!(r.get("dimension").is_none());
    assert_eq!(r["coordinates"][0], "t1");
}
