//! `polybound check` on three-dimensional files end to end: exit 0 pass / 1 fail, the
//! reports (insta snapshots, reviewed line by line), the witness of a failure, `--summary`,
//! `--batch`, `--certificate`, and the exit-2 cases of docs/spatial.md ("`check`").
//!
//! The squeeze4 fixtures (fixtures3d/signoff/README.md): the cube [-1,1]³ held at the
//! centres of its four side faces, μ = 1/2, unit weight at the centre, normal preload N at
//! every contact. By hand: the weight is carried by friction alone (the normals are
//! horizontal), and the set vertices are the two ways of splitting it over one opposite pair
//! — y with α_u or α_v = ±1/2 at two contacts, everything else 0 (m = 0, M² = 1/4). A
//! contact passes iff 1/2 ≤ μ·N = N/2, so the least scale of N·(preload) is 1/N: 1/10 for
//! N = 10, 100 for N = 1/100; rule (18): f0_n > 2·max(0, 1/2)/μ = 2, squared 4.

use crate::support;

use std::path::Path;
use std::process::Output;
use support::{polybound, scratch_dir, stderr, stdout};

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).expect("JSON report")
}

fn write(dir: &Path, file: &str, text: &str) -> String {
    let p = dir.join(file);
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

const SQUEEZE_PASS: &str = "fixtures3d/signoff/squeeze4-preload-10-passes.json";
const SQUEEZE_FAIL: &str = "fixtures3d/signoff/squeeze4-preload-1-100-fails.json";
const SQUEEZE_PYRAMID: &str = "fixtures3d/signoff/squeeze4-pyramid8-preload-10-passes.json";
const SQUEEZE_BOX: &str = "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json";

#[test]
fn squeeze4_passes_json() {
    let o = polybound(&["check", SQUEEZE_PASS, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["cone"], "circular");
    assert_eq!(v["min_preload_scale"], "1/10");
    assert_eq!(v["witness"], serde_json::Value::Null);
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn squeeze4_fails_json_with_witness() {
    let o = polybound(&["check", SQUEEZE_FAIL, "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["verdict"], "fail");
    assert_eq!(v["min_preload_scale"], "100");
    let w = &v["witness"];
    // Contact 1 carries α_v = −1/2 of the weight with f0_n = 1/100: slack
    // μ²α_n² − α_v² = 1/4·1/10⁴ − 1/4 = −9999/40000.
    assert_eq!(w["contact"], 1);
    assert_eq!(w["inequality"], "|f_t| <= mu*f_n");
    assert_eq!(w["value"], "-9999/40000");
    assert_eq!(w["wrench_vertex"], 1);
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn squeeze4_fails_text() {
    let o = polybound(&["check", SQUEEZE_FAIL]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn squeeze4_pyramid_passes() {
    // The 8-pyramid's faces at g_0 = +u … are inside the circle; the vertices carry the
    // weight along ±u or ±v — directions of generators 0, 2, 4, 6 (t = 0, ∞ and tan(π/4)
    // = 1 exactly), on the pyramid's edges: the same least scale 1/10 as the circle.
    let o = polybound(&["check", SQUEEZE_PYRAMID, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["cone"], "pyramid 8");
    assert_eq!(v["contacts"][0]["cone"], "pyramid 8");
    assert_eq!(v["min_preload_scale"], "1/10");
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn squeeze4_wrench_box_summary() {
    let o = polybound(&["check", SQUEEZE_BOX, "--summary"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
    let o = polybound(&["check", SQUEEZE_BOX, "--summary", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["wrench_vertices"], 8);
    // A circular λ over Q, a root of a quadratic: printed exactly (brute-forced in
    // crates/signoff/tests/spatial_signoff3.rs on random grasps).
    assert_eq!(v["min_preload_scale"], "3/100+1/50*sqrt(26)");
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn tripod_text() {
    // Weight 1 above the centroid of three legs: 1/3 on each normal, the only set vertex.
    let o = polybound(&["check", "fixtures3d/tripod.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    insta::assert_snapshot!(stdout(&o));
}

#[test]
fn box4_fails_without_preload() {
    let o = polybound(&["check", "fixtures3d/box4.json", "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["verdict"], "fail");
    assert!(v["witness"].is_object());
    assert_eq!(v["min_preload_scale"], serde_json::Value::Null);
    assert_eq!(v["preload_given"], false);
}

#[test]
fn batch_lines_for_3d_files() {
    let d = scratch_dir("spatial-check-batch");
    for f in [SQUEEZE_PASS, SQUEEZE_FAIL] {
        let name = Path::new(f)
            .file_name()
            .unwrap()
            .to_str()
            .unwrap()
            .to_string();
        std::fs::copy(f, d.join(name)).unwrap();
    }
    let o = polybound(&["check", "--batch", d.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 2);
    // Sorted by file name: "…-1-100-fails" before "…-10-passes".
    assert_eq!(lines[0]["verdict"], "fail");
    assert_eq!(lines[0]["min_preload_scale"], "100");
    assert_eq!(lines[1]["verdict"], "pass");
    assert_eq!(lines[1]["min_preload_scale"], "1/10");
    assert_eq!(lines[1]["vertex_count"], 2);
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn certificate_for_3d_is_written_and_verifies() {
    let d = scratch_dir("spatial-check-cert");
    let cert = d.join("c.json");
    let o = polybound(&[
        "check",
        SQUEEZE_PASS,
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = std::fs::read_to_string(&cert).unwrap();
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(v.is_object());
    let o = polybound(&["verify", cert.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}{}", stdout(&o), stderr(&o));
    std::fs::remove_dir_all(d).ok();
}

/// The float mirror gives the exact verdicts on the circular-cone fixtures (exit codes
/// and `verdict`), marks its report `"engine": "float"`, and refuses what it cannot do: a
/// pyramid, and a certificate (an exact proof).
#[test]
fn float_engine_agrees_on_verdicts_and_refuses_pyramids_and_certificates() {
    for f in [SQUEEZE_PASS, SQUEEZE_FAIL, SQUEEZE_BOX] {
        let exact = polybound(&["check", f, "--json"]);
        let float = polybound(&["check", f, "--json", "--engine", "float"]);
        assert_eq!(
            float.status.code(),
            exact.status.code(),
            "{f}: {}",
            stderr(&float)
        );
        let e: serde_json::Value = serde_json::from_str(&stdout(&exact)).unwrap();
        let v: serde_json::Value = serde_json::from_str(&stdout(&float)).unwrap();
        assert_eq!(v["verdict"], e["verdict"], "{f}");
        assert_eq!(v["engine"], "float", "{f}");
        assert_eq!(v["vertex_count"], e["vertex_count"], "{f}");
    }
    let o = polybound(&["check", SQUEEZE_PYRAMID, "--engine", "float"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains(SQUEEZE_PYRAMID) && e.contains("friction_pyramid"),
        "{e}"
    );
    let o = polybound(&[
        "check",
        SQUEEZE_PASS,
        "--engine",
        "float",
        "--certificate",
        "/dev/null",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--certificate needs --engine exact"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn missing_friction_is_named() {
    let o = polybound(&["check", "fixtures3d/triangle-embedded.json"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("contacts[0].friction"),
        "{}",
        stderr(&o)
    );
}

/// squeeze4 with other normals/μ/keys, as a file in `dir`.
fn squeeze_variant(dir: &Path, file: &str, normal_x: &str, extra: &str, friction: &str) -> String {
    let text = format!(
        r#"{{"dimension": 3,
  "contacts": [
    {{"position": ["1", "0", "0"], "normal": ["{normal_x}", "0", "0"]}},
    {{"position": ["-1", "0", "0"], "normal": ["1", "0", "0"]}},
    {{"position": ["0", "1", "0"], "normal": ["0", "-1", "0"]}},
    {{"position": ["0", "-1", "0"], "normal": ["0", "1", "0"]}}
  ],
  "friction": "{friction}",
  "wrench_box": {{"center": ["0", "0", "-1", "0", "0", "0"], "half_width": ["1/10", "1/10", "0", "0", "0", "1/10"]}},
  "preload": [
    {{"tangential": ["0", "0"], "normal": "10"}},
    {{"tangential": ["0", "0"], "normal": "10"}},
    {{"tangential": ["0", "0"], "normal": "10"}},
    {{"tangential": ["0", "0"], "normal": "10"}}
  ]{extra}
}}"#
    );
    write(dir, file, &text)
}

#[test]
fn pyramid_needs_tangents_of_the_normals_length() {
    let d = scratch_dir("spatial-check-ratio");
    // Contact 1 with tangents u = (0,−1,1), v = (0,1,1) (u × v = (−2,0,0), a positive
    // multiple of n = (−1,0,0)): |u|²/|n|² = 2 is no square in Q, so the pyramid's face
    // slacks (linear in α_u|u|) — and the least preload scale — leave the field.
    let f = write(
        &d,
        "irrational.json",
        r#"{"dimension": 3,
  "contacts": [
    {"position": ["1", "0", "0"], "normal": ["-1", "0", "0"], "tangents": [["0", "-1", "1"], ["0", "1", "1"]]},
    {"position": ["-1", "0", "0"], "normal": ["1", "0", "0"]},
    {"position": ["0", "1", "0"], "normal": ["0", "-1", "0"]},
    {"position": ["0", "-1", "0"], "normal": ["0", "1", "0"]}
  ],
  "friction": "1/2",
  "friction_pyramid": 8,
  "force": ["0", "0", "-1"], "at": ["0", "0", "0"],
  "preload": [
    {"tangential": ["0", "0"], "normal": "10"},
    {"tangential": ["0", "0"], "normal": "10"},
    {"tangential": ["0", "0"], "normal": "10"},
    {"tangential": ["0", "0"], "normal": "10"}
  ]
}"#,
    );
    let o = polybound(&["check", &f]);
    assert_eq!(o.status.code(), Some(2), "{}{}", stdout(&o), stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("contacts[0].tangents") && e.contains("normal's length"),
        "{e}"
    );
    // The same frame without a preload: the verdict needs no |u|/|n| (exact sign tests);
    // it fails (no squeeze), and the scale is null.
    let g = std::fs::read_to_string(&f).unwrap();
    let start = g.find(",\n  \"preload\"").unwrap();
    let f2 = write(&d, "no-preload.json", &format!("{}\n}}", &g[..start]));
    let o = polybound(&["check", &f2, "--json"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert_eq!(json(&o)["min_preload_scale"], serde_json::Value::Null);
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn nested_radical_scale_is_refused_in_q_sqrt_d() {
    let d = scratch_dir("spatial-check-nested");
    // μ = √2/2 under the wrench box: λ* solves √T = μ(10λ + b_n) with T = 26/100 (as for
    // μ = 1/2 above), λ* = (√26/(5√2) + 3/10)/10 = (√13/5 + 3/10)/10 ∉ Q(√2).
    let f = squeeze_variant(&d, "sqrt2.json", "-1", "", "sqrt(2)/2");
    let o = polybound(&["check", &f]);
    assert_eq!(o.status.code(), Some(2), "{}{}", stdout(&o), stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("preload") && e.contains("friction_pyramid"),
        "{e}"
    );
    // With the pyramid the scale is linear, hence in the field.
    let f = squeeze_variant(
        &d,
        "sqrt2-pyramid.json",
        "-1",
        r#", "friction_pyramid": 8"#,
        "sqrt(2)/2",
    );
    let o = polybound(&["check", &f, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert_eq!(json(&o)["field"], "Q(sqrt(2))");
    std::fs::remove_dir_all(d).ok();
}

#[test]
fn unbalanced_wrench_is_named() {
    let d = scratch_dir("spatial-check-unbalanced");
    // Three frictionless legs cannot resist a horizontal force.
    let f = write(
        &d,
        "legs.json",
        r#"{"dimension": 3, "contacts": [
  {"position": ["0","0","0"], "normal": ["0","0","1"], "frictionless": true},
  {"position": ["1","0","0"], "normal": ["0","0","1"], "frictionless": true},
  {"position": ["0","1","0"], "normal": ["0","0","1"], "frictionless": true}],
  "wrench": ["1","0","-3","0","0","0"]}"#,
    );
    let o = polybound(&["check", &f]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(e.contains("legs.json") && e.contains("wrench"), "{e}");
    std::fs::remove_dir_all(d).ok();
}
