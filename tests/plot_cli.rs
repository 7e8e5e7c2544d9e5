//! `polybound plot` on the command line: the `--json` summary, the witness it reports, and
//! bad input — each exits 2 with one message `polybound: FILE: field: message`.

use crate::support;

use serde_json::Value;
use std::path::PathBuf;
use support::{polybound, scratch_dir, stderr};

/// `name` in this test process's scratch directory.
fn tmp(name: &str) -> PathBuf {
    scratch_dir("plot-cli").join(name)
}

fn write(name: &str, text: &str) -> PathBuf {
    let p = tmp(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Four contacts: m = 2k − 3 = 5.
const FOUR_CONTACTS: &str = r#"{
  "contacts": [
    {"position": ["1", "0"], "normal": ["0", "1"]},
    {"position": ["3", "0"], "normal": ["0", "1"]},
    {"position": ["0", "1/2"], "normal": ["1", "0"]},
    {"position": ["7/2", "3/2"], "normal": ["-1", "-1"]}
  ],
  "friction": "3/10",
  "wrench": ["0", "-1", "0"]
}"#;

/// Example 2 (vertical force) with a normal preload 1 at both fingers: at contact 2 the
/// force f₀ + Δf reaches fⁿ = 0 exactly, which the closed cone allows.
fn example2_with_preload(normal: &str) -> String {
    format!(
        r#"{{
  "contacts": [
    {{"position": ["0", "-1"], "normal": ["0", "1"]}},
    {{"position": ["0", "1"], "normal": ["0", "-1"]}}
  ],
  "force": ["0", "-1"], "at": ["0", "0"], "friction": "1/2",
  "preload": [{{"tangential": "0", "normal": "{normal}"}}, {{"tangential": "0", "normal": "{normal}"}}]
}}"#
    )
}

fn summary(args: &[&str]) -> Value {
    let o = polybound(args);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_slice(&o.stdout).expect("JSON on stdout")
}

#[test]
fn json_summary_of_the_triangle_in_the_squeeze_basis() {
    let out = tmp("ex3.svg");
    let v = summary(&[
        "plot",
        "fixtures/paper/example3.json",
        "-o",
        out.to_str().unwrap(),
        "--basis",
        "squeeze",
        "--json",
    ]);
    assert_eq!(v["output"], out.to_str().unwrap());
    assert_eq!(v["format"], "svg");
    assert_eq!(v["views"], serde_json::json!(["grasp", "envelopes", "nu"]));
    assert_eq!(v["engine"], "exact");
    assert_eq!(v["kernel_dimension"], 3);
    assert_eq!(v["basis"]["name"], "squeeze");
    // The paper's E, eq. (15), in our contact order and the exact grammar of docs/format.md
    // ("Numbers").
    assert_eq!(
        v["basis"]["columns"],
        serde_json::json!([
            ["0", "0", "1", "sqrt(3)", "-1", "sqrt(3)"],
            ["-1", "sqrt(3)", "0", "0", "1", "sqrt(3)"],
            ["1", "sqrt(3)", "-1", "sqrt(3)", "0", "0"]
        ])
    );
    assert!(std::fs::read_to_string(&out).unwrap().starts_with("<svg "));
}

#[test]
fn json_summary_names_the_witness() {
    let out = tmp("ex4.svg");
    let v = summary(&[
        "plot",
        "fixtures/paper/example4.json",
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    // No preload: contact 2 loses 3√2/2 of normal force (Example 4) and separates.
    assert_eq!(v["stays_in_cones"], false);
    let w = &v["witness"];
    assert_eq!(w["contact"], 2);
    assert_eq!(w["wrench_vertex"], 1);
    assert_eq!(w["violated"], "f_n >= 0");
    assert_eq!(
        w["force"],
        serde_json::json!(["1/2*sqrt(2)", "-3/2*sqrt(2)"])
    );
}

#[test]
fn closed_cone_boundary_holds_and_just_below_fails() {
    let ok = write("ex2-preload-1.json", &example2_with_preload("1"));
    let out = tmp("b.svg");
    let v = summary(&[
        "plot",
        ok.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(
        v["stays_in_cones"], true,
        "fⁿ = 0 exactly is in the closed cone"
    );
    assert!(v["witness"].is_null());
    let bad = write("ex2-preload-099.json", &example2_with_preload("99/100"));
    let v = summary(&[
        "plot",
        bad.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["stays_in_cones"], false);
    assert_eq!(v["witness"]["contact"], 2);
    assert_eq!(v["witness"]["force"], serde_json::json!(["0", "-1/100"]));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.contains(">\nwitness\n<"), "the witness is marked");
}

#[test]
fn default_sheet_skips_nu_for_m_above_3_and_says_why() {
    let f = write("four.json", FOUR_CONTACTS);
    let out = tmp("four.svg");
    let v = summary(&[
        "plot",
        f.to_str().unwrap(),
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(v["views"], serde_json::json!(["grasp", "envelopes"]));
    assert_eq!(v["skipped"][0]["view"], "nu");
    assert!(v["skipped"][0]["reason"]
        .as_str()
        .unwrap()
        .contains("m = 5"));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert!(svg.contains("view nu not drawn"));
}

#[test]
fn human_report_says_what_was_written() {
    let out = tmp("h.svg");
    let o = polybound(&[
        "plot",
        "fixtures/paper/example1.json",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    let s = String::from_utf8(o.stdout).unwrap();
    assert!(
        s.starts_with(&format!(
            "wrote {} (svg; views: grasp, envelopes, nu; ν basis: kernel)",
            out.display()
        )),
        "{s}"
    );
}

fn bad(args: &[&str], want: &[&str]) {
    let o = polybound(args);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {}", stderr(&o));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "one message: {e}");
    for w in want {
        assert!(e.contains(w), "{args:?}: `{e}` lacks `{w}`");
    }
    assert!(o.stdout.is_empty());
}

#[test]
fn missing_output() {
    bad(
        &["plot", "fixtures/paper/example3.json"],
        &["polybound: fixtures/paper/example3.json: -o: missing"],
    );
}

#[test]
fn unknown_view() {
    let out = tmp("x.svg");
    bad(
        &["plot", "fixtures/paper/example3.json", "-o", out.to_str().unwrap(), "--view", "grasp,cones"],
        &["fixtures/paper/example3.json: --view: unknown view `cones` (expected grasp, envelopes or nu)"],
    );
    assert!(!out.exists(), "nothing is written on bad input");
}

#[test]
fn nu_view_with_m_above_3() {
    let f = write("four-nu.json", FOUR_CONTACTS);
    let out = tmp("y.svg");
    bad(
        &[
            "plot",
            f.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--view",
            "nu",
        ],
        &[
            &format!("{}: --view: ", f.display()),
            "dimension m = 5",
            "m = 1, 2 or 3",
        ],
    );
}

#[test]
fn unknown_basis_format_and_float_engine() {
    let out = tmp("z.svg");
    let o = out.to_str().unwrap();
    let f = "fixtures/paper/example3.json";
    bad(
        &["plot", f, "-o", o, "--basis", "paper"],
        &[&format!("{f}: --basis: unknown basis `paper`")],
    );
    bad(
        &["plot", f, "-o", o, "--format", "pdf"],
        &[&format!("{f}: --format: unknown format `pdf`")],
    );
    bad(
        &["plot", f, "-o", o, "--engine", "float"],
        &[&format!("{f}: --engine: "), "exact engine only"],
    );
    bad(
        &["plot", f, "-o", o, "--format", "png", "--dpi", "0"],
        &[&format!("{f}: --dpi: ")],
    );
    bad(
        &["plot", f, "-o", o, "--wrench-vertex", "2"],
        &[&format!("{f}: wrench: --wrench-vertex 2 is out of range")],
    );
}

#[test]
fn squeeze_basis_of_collinear_contacts() {
    let f = write(
        "collinear.json",
        r#"{"contacts": [
            {"position": [0, 0], "normal": [0, 1]},
            {"position": [1, 0], "normal": [0, 1]},
            {"position": [2, 0], "normal": [0, 1]}],
           "wrench": [0, -1, 0]}"#,
    );
    let out = tmp("c.svg");
    bad(
        &[
            "plot",
            f.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
            "--basis",
            "squeeze",
        ],
        &["--basis: the pairwise squeeze forces span only 2 of the 3 dimensions"],
    );
}

#[test]
fn bad_files_name_file_and_field() {
    let out = tmp("w.svg");
    let o = out.to_str().unwrap();
    let syntax = write("syntax.json", "{\"contacts\": [\n  }");
    bad(
        &["plot", syntax.to_str().unwrap(), "-o", o],
        &[&format!("{}: line 2, column", syntax.display())],
    );
    let field = write(
        "field.json",
        r#"{"contacts": [{"position": [0, 0], "normal": [0, 1]}], "wrench": [0, 0, 1]}"#,
    );
    bad(
        &["plot", field.to_str().unwrap(), "-o", o],
        &[&format!("{}: contacts", field.display())],
    );
    bad(
        &["plot", "no/such/file.json", "-o", o],
        &["no/such/file.json: cannot read"],
    );
    let unwritable = "no/such/dir/out.svg";
    bad(
        &["plot", "fixtures/paper/example1.json", "-o", unwritable],
        &["no/such/dir/out.svg: cannot write"],
    );
}
