//! `polybound plot`: SVG snapshots of the paper's fixtures (insta; reviewed), and the
//! properties every sheet must have: valid SVG (usvg parses it), A4 width, a legend, axis
//! labels with units, numbers rounded to 2 decimals, and byte-identical output on reruns.

use crate::support;

use std::path::PathBuf;
use support::{polybound, scratch_dir};

/// `name` in this test process's scratch directory.
fn tmp(name: &str) -> PathBuf {
    scratch_dir("plot-svg").join(name)
}

/// Runs `plot` and returns the SVG it wrote.
fn plot(fixture: &str, extra: &[&str], out: &str) -> String {
    let out = tmp(out);
    let mut args = vec!["plot", fixture, "-o", out.to_str().unwrap()];
    args.extend_from_slice(extra);
    let o = polybound(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    std::fs::read_to_string(&out).unwrap()
}

/// Every number in an attribute has at most 2 decimals.
fn assert_rounded(svg: &str) {
    let mut in_tag = false;
    let mut in_value = false;
    let mut digits_after_point: Option<usize> = None;
    for ch in svg.chars() {
        match ch {
            '<' => in_tag = true,
            '>' => in_tag = false,
            '"' if in_tag => in_value = !in_value,
            _ => {}
        }
        if in_tag && in_value {
            match (ch, digits_after_point) {
                ('.', _) => digits_after_point = Some(0),
                (c, Some(n)) if c.is_ascii_digit() => {
                    assert!(n < 2, "a number with more than 2 decimals in the SVG");
                    digits_after_point = Some(n + 1);
                }
                _ => digits_after_point = None,
            }
        } else {
            digits_after_point = None;
        }
    }
}

fn assert_sheet(svg: &str) {
    assert!(svg.starts_with("<svg "), "{}", &svg[..80]);
    assert!(svg.contains(r#"width="595pt""#), "A4 width");
    assert!(svg.contains("<title>polybound plot: "));
    assert!(
        svg.contains(">\nLegend\n<") || svg.contains(">\nPieces of P̄"),
        "a legend"
    );
    assert_rounded(svg);
    // Valid SVG: resvg's parser accepts it (and it renders).
    let png = polybound_plot::svg_to_png(svg, 20.0).expect("usvg parses the SVG");
    assert!(polybound_plot::decode_png(&png).is_some());
}

#[test]
fn example1_sheet() {
    let svg = plot("fixtures/paper/example1.json", &[], "ex1.svg");
    assert_sheet(&svg);
    insta::assert_snapshot!(svg);
}

#[test]
fn example2_horizontal_sheet() {
    let svg = plot("fixtures/paper/example2-horizontal.json", &[], "ex2h.svg");
    assert_sheet(&svg);
    insta::assert_snapshot!(svg);
}

#[test]
fn example2_vertical_sheet() {
    let svg = plot("fixtures/paper/example2-vertical.json", &[], "ex2v.svg");
    assert_sheet(&svg);
    insta::assert_snapshot!(svg);
}

#[test]
fn example3_sheet() {
    let svg = plot("fixtures/paper/example3.json", &[], "ex3.svg");
    assert_sheet(&svg);
    insta::assert_snapshot!(svg);
}

/// The triangle in the paper's basis of pairwise squeezes: comparable with Figs. 8 and 9.
#[test]
fn example3_nu_squeeze() {
    let svg = plot(
        "fixtures/paper/example3.json",
        &["--view", "nu", "--basis", "squeeze"],
        "ex3nu.svg",
    );
    assert_sheet(&svg);
    // The caption prints the paper's E, eq. (15), column by column.
    assert!(svg.contains("e₁ = (0, 0, 1, √3, −1, √3)"));
    assert!(svg.contains("e₂ = (−1, √3, 0, 0, 1, √3)"));
    assert!(svg.contains("e₃ = (1, √3, −1, √3, 0, 0)"));
    for signs in ["-+----", "---+--", "-----+", "---+-+", "-+---+", "-+-+--"] {
        assert!(
            svg.contains(&format!(">\n{signs}\n<")),
            "piece {signs} (K1..K6)"
        );
    }
    for view in [
        "view along ν₃ (top)",
        "view along ν₂",
        "view along ν₁",
        "oblique view",
    ] {
        assert!(svg.contains(view), "{view}");
    }
    insta::assert_snapshot!(svg);
}

#[test]
fn example4_sheet() {
    let svg = plot("fixtures/paper/example4.json", &[], "ex4.svg");
    assert_sheet(&svg);
    insta::assert_snapshot!(svg);
}

/// Example 4 in the paper's basis (1, 1, −1, 1): the intervals I₁, I₂, I₃ of P̄, with the
/// paper's endpoints ±(1/2)(ρ0/ρ1) = ±√2/4 and ±(1/√2 + (1/2)(ρ0/ρ1)) = ±3√2/4, and the
/// quadrants (−1, 1, 1, −1) for I₁ and (1, 1, −1, −1) for I₃.
#[test]
fn example4_nu_squeeze_has_the_papers_intervals() {
    let svg = plot(
        "fixtures/paper/example4.json",
        &["--view", "nu", "--basis", "squeeze"],
        "ex4nu.svg",
    );
    assert_sheet(&svg);
    assert!(svg.contains("e₁ = (1, 1, −1, 1)"));
    assert!(svg.contains("ν ∈ [−3√2/4, −√2/4]"), "I1");
    assert!(svg.contains("ν ∈ [−√2/4, √2/4]"), "I2");
    assert!(svg.contains("ν ∈ [√2/4, 3√2/4]"), "I3");
    let i1 = svg.find(">\nI₁\n<").expect("I1 in the table");
    let i3 = svg.find(">\nI₃\n<").expect("I3 in the table");
    let row = |at: usize| &svg[at..at + 400];
    assert!(row(i1).contains("-++-"), "I1 lies in (−1, 1, 1, −1)");
    assert!(row(i3).contains("++--"), "I3 lies in (1, 1, −1, −1)");
    insta::assert_snapshot!(svg);
}

#[test]
fn output_is_deterministic() {
    let a = plot("fixtures/paper/example3.json", &[], "det-a.svg");
    let b = plot("fixtures/paper/example3.json", &[], "det-b.svg");
    assert!(a == b, "two runs differ");
}

#[test]
fn views_have_axis_labels_with_units() {
    let svg = plot("fixtures/paper/example3.json", &[], "units.svg");
    for label in [
        "x [length]",
        "y [length]",
        "tangential fᵗ₁ [N]",
        "normal fⁿ₃ [N]",
        "ν₁ [N]",
        "ν₃ [N]",
    ] {
        assert!(svg.contains(&format!(">\n{label}\n<")), "{label}");
    }
}
