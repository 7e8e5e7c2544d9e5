//! `polybound plot` on three-dimensional files (docs/spatial.md "Pictures"): a valid SVG
//! (usvg parses it) with one envelope per frictional contact, PNG output, the `--json`
//! summary, and bad input — each exits 2 with one message naming the file and field.

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn polybound(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_polybound"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("polybound-spatial-plot-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs `plot FILE -o OUT --json` and returns the SVG and the summary.
fn plot_svg(file: &str, out_name: &str) -> (String, Value) {
    let out = tmp(out_name);
    let o = polybound(&["plot", file, "-o", out.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: Value = serde_json::from_slice(&o.stdout).expect("JSON summary");
    (std::fs::read_to_string(&out).unwrap(), summary)
}

fn count(svg: &str, needle: &str) -> usize {
    svg.matches(needle).count()
}

fn assert_valid_svg(svg: &str) {
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    let png = polybound_plot::svg_to_png(svg, 20.0).expect("usvg parses the SVG");
    assert!(polybound_plot::decode_png(&png).is_some());
}

#[test]
fn box4_has_one_envelope_per_contact() {
    let (svg, v) = plot_svg("fixtures3d/box4.json", "box4.svg");
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 4);
    for i in 1..=4 {
        assert!(
            svg.contains(&format!("id=\"envelope-{i}\"")),
            "envelope {i}"
        );
        assert!(svg.contains(&format!("id=\"contact-{i}\"")), "contact {i}");
    }
    // μ = 1/2 is given and the weight presses every contact somewhere on P̄, so each panel
    // either draws its circle or says why not
    assert_eq!(
        count(&svg, "class=\"friction-circle\"") + count(&svg, "≤ 0: no circle"),
        4
    );
    assert!(svg.contains("id=\"force\""), "the weight's arrow");
    assert!(svg.contains("id=\"view-grasp\"") && svg.contains("id=\"view-envelopes\""));
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["engine"], "exact");
    assert_eq!(v["contacts"], 4);
    assert_eq!(v["envelopes"], serde_json::json!([1, 2, 3, 4]));
    assert_eq!(v["rank"], 6);
    assert_eq!(v["wrench_vertices"], 1);
    assert!(v["vertices"].as_u64().unwrap() >= 1);
}

#[test]
fn frictionless_contacts_get_no_envelope() {
    let (svg, v) = plot_svg("fixtures3d/triangle-embedded.json", "tri.svg");
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 3);
    assert_eq!(v["envelopes"], serde_json::json!([1, 2, 3]));
    assert_eq!(v["frictionless"], serde_json::json!([4, 5, 6]));
    // no μ in this file: no circle, and the panels say so
    assert_eq!(count(&svg, "class=\"friction-circle\""), 0);
    assert_eq!(count(&svg, "no μ: no circle"), 3);
    assert!(svg.contains("frictionless contacts, normal force only"));
}

#[test]
fn a_wrench_box_and_a_preload_plot() {
    let (svg, v) = plot_svg(
        "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json",
        "wbox.svg",
    );
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 4);
    assert_eq!(v["wrench_vertices"], 8);
    // preload 10 along each normal: every normal force is positive on P̄, all four circles
    assert_eq!(count(&svg, "class=\"friction-circle\""), 4);
}

#[test]
fn png_output() {
    let out = tmp("box4.png");
    let o = polybound(&[
        "plot",
        "fixtures3d/tripod.json",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("3-D; views: grasp, envelopes"), "{text}");
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(polybound_plot::decode_png(&bytes).is_some());
}

#[test]
fn one_view_only() {
    let out = tmp("grasp-only.svg");
    let o = polybound(&[
        "plot",
        "fixtures3d/tripod.json",
        "-o",
        out.to_str().unwrap(),
        "--view",
        "grasp",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 0);
    assert!(svg.contains("id=\"view-grasp\""));
}

fn fails(args: &[&str]) -> String {
    let o = polybound(args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "one message: {e}");
    e
}

#[test]
fn float_engine_and_bad_input_exit_2() {
    let out = tmp("never.svg");
    let out = out.to_str().unwrap();
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--engine",
        "float",
    ]);
    assert!(e.contains("fixtures3d/box4.json: --engine:"), "{e}");
    let e = fails(&["plot", "fixtures3d/box4.json", "-o", out, "--view", "nu"]);
    assert!(
        e.contains("fixtures3d/box4.json: --view: the ν view is drawn for planar grasps only"),
        "{e}"
    );
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--basis",
        "squeeze",
    ]);
    assert!(e.contains("fixtures3d/box4.json: --basis:"), "{e}");
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--wrench-vertex",
        "2",
    ]);
    assert!(
        e.contains("--wrench-vertex: the wrench set has 1 vertices"),
        "{e}"
    );
    // a mixed-dimension file: the parser's error, naming file and field
    let bad = tmp("mixed.json");
    std::fs::write(
        &bad,
        r#"{"contacts": [{"position": ["0","0","0"], "normal": ["0","0","1"]},
                          {"position": ["1","0"], "normal": ["0","0","1"]}],
            "wrench": ["0","0","-1","0","0","0"]}"#,
    )
    .unwrap();
    let e = fails(&["plot", bad.to_str().unwrap(), "-o", out]);
    assert!(
        e.contains("mixed.json: contacts[1].position: expected 3 numbers, found 2"),
        "{e}"
    );
    // an unbalanced wrench: two contacts on one line cannot resist a torque about it
    let unbalanced = tmp("unbalanced.json");
    std::fs::write(
        &unbalanced,
        r#"{"contacts": [{"position": ["1","0","0"], "normal": ["-1","0","0"]},
                          {"position": ["-1","0","0"], "normal": ["1","0","0"]}],
            "wrench": ["0","0","0","1","0","0"], "friction": "1"}"#,
    )
    .unwrap();
    let e = fails(&["plot", unbalanced.to_str().unwrap(), "-o", out]);
    assert!(
        e.contains("unbalanced.json: wrench: the contacts cannot balance"),
        "{e}"
    );
    assert!(
        !std::path::Path::new(out).exists(),
        "nothing written on error"
    );
}
