//! The figure of docs/stiffness.md: the least preload scale λ of the milling fixture
//! (`fixtures/signoff/milling-fixture-clamp-1kN-fails.json`) against the stiffness ratio R,
//! each point computed exactly by `polybound preload` with `"stiffness_ratio": R` added.
//!
//! Run from the repository root:
//! `cargo run --release -p polybound-plot --example stiffness_ratio -- docs/img/stiffness-ratio.svg`
//! (writes the SVG and, beside it, a PNG).
//!
//! The exact values are printed as a table on stdout (the same as docs/stiffness.md's table);
//! only the drawing uses f64.

use polybound_core::floats::to_f64;
use polybound_core::preload::{preload_report, PreloadOptions};
use polybound_exact::parse_value;
use svg::node::element::path::Data;
use svg::node::element::{Circle, Line, Path, Rectangle, Text};
use svg::Document;

const FIXTURE: &str = "fixtures/signoff/milling-fixture-clamp-1kN-fails.json";
const RATIOS: [&str; 6] = ["1", "2", "5", "10", "100", "1e4"];

/// λ for the file's text with `"stiffness_ratio": ratio` added (`None`: no knowledge), as
/// its exact text.
fn least_scale(text: &str, ratio: Option<&str>) -> String {
    let text = match ratio {
        Some(r) => text.replacen('{', &format!("{{\"stiffness_ratio\": \"{r}\", "), 1),
        None => text.to_string(),
    };
    let g = polybound_model::parse_grasp(&text).expect("the fixture is valid");
    let out = preload_report(&g, &PreloadOptions::default()).expect("preload runs");
    out.report.min_preload_scale.expect("a scale exists")
}

fn main() {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/img/stiffness-ratio.svg".into());
    let text = std::fs::read_to_string(FIXTURE).expect("run from the repository root");
    let value = |s: &str| to_f64(&parse_value(s).expect("reports print values").value);

    println!("| R | least preload scale λ (exact) | ≈ |");
    println!("|---|---|---|");
    let mut points = Vec::new();
    for r in RATIOS {
        let s = least_scale(&text, Some(r));
        println!("| {r} | {s} | {:.4} |", value(&s));
        points.push((value(r).log10(), value(&s)));
    }
    let unrestricted = least_scale(&text, None);
    println!("| ∞ | {unrestricted} | {:.4} |", value(&unrestricted));
    let top = value(&unrestricted);

    // Plot area: x = log10 R over [0, 4], then a gap and the R = ∞ column; y = λ over [0, 60].
    let (w, h, left, right, top_m, bottom) = (720.0, 440.0, 70.0, 40.0, 50.0, 60.0);
    let inf_x = 4.6;
    let x = |lx: f64| left + lx / inf_x * (w - left - right);
    let y = |l: f64| h - bottom - l / 60.0 * (h - top_m - bottom);
    let mut doc = Document::new()
        .set("viewBox", (0, 0, w, h))
        .set("width", w)
        .set("height", h)
        .set("font-family", "DejaVu Sans")
        .add(
            Rectangle::new()
                .set("width", w)
                .set("height", h)
                .set("fill", "white"),
        );
    doc = doc.add(
        Text::new("Milling fixture: least preload scale λ against the stiffness ratio R")
            .set("x", w / 2.0)
            .set("y", 26)
            .set("text-anchor", "middle")
            .set("font-size", 16),
    );
    // axes and grid
    for l in (0..=60).step_by(10) {
        let l = f64::from(l);
        doc = doc
            .add(
                Line::new()
                    .set("x1", x(0.0))
                    .set("x2", x(inf_x))
                    .set("y1", y(l))
                    .set("y2", y(l))
                    .set("stroke", "#ddd"),
            )
            .add(
                Text::new(format!("{l}"))
                    .set("x", left - 8.0)
                    .set("y", y(l) + 4.0)
                    .set("text-anchor", "end")
                    .set("font-size", 12),
            );
    }
    for (lx, label) in [
        (0.0, "1"),
        (1.0, "10"),
        (2.0, "100"),
        (3.0, "10³"),
        (4.0, "10⁴"),
        (inf_x, "∞"),
    ] {
        doc = doc
            .add(
                Line::new()
                    .set("x1", x(lx))
                    .set("x2", x(lx))
                    .set("y1", y(0.0))
                    .set("y2", y(60.0))
                    .set("stroke", "#ddd"),
            )
            .add(
                Text::new(label)
                    .set("x", x(lx))
                    .set("y", y(0.0) + 18.0)
                    .set("text-anchor", "middle")
                    .set("font-size", 12),
            );
    }
    doc = doc
        .add(
            Text::new("stiffness ratio R (every σ within a factor R of every other; log scale)")
                .set("x", (x(0.0) + x(inf_x)) / 2.0)
                .set("y", h - 16.0)
                .set("text-anchor", "middle")
                .set("font-size", 13),
        )
        .add(
            Text::new("λ (clamp needed, in units of the given 1 kN)")
                .set(
                    "transform",
                    format!("translate(18 {}) rotate(-90)", (y(0.0) + y(60.0)) / 2.0),
                )
                .set("text-anchor", "middle")
                .set("font-size", 13),
        );
    // the unrestricted bound (no stiffness knowledge) as a dashed level
    doc = doc
        .add(
            Line::new()
                .set("x1", x(0.0))
                .set("x2", x(inf_x))
                .set("y1", y(top))
                .set("y2", y(top))
                .set("stroke", "#c33")
                .set("stroke-dasharray", "6 4"),
        )
        .add(
            Text::new(format!(
                "no stiffness knowledge: λ = {unrestricted} ≈ {top:.2}"
            ))
            .set("x", x(0.1))
            .set("y", y(top) - 6.0)
            .set("font-size", 12)
            .set("fill", "#c33"),
        );
    let mut data = Data::new().move_to((x(points[0].0), y(points[0].1)));
    for &(lx, l) in &points[1..] {
        data = data.line_to((x(lx), y(l)));
    }
    doc = doc.add(
        Path::new()
            .set("d", data)
            .set("fill", "none")
            .set("stroke", "#1f5fa8")
            .set("stroke-width", 2),
    );
    for &(lx, l) in points.iter().chain([(inf_x, top)].iter()) {
        doc = doc
            .add(
                Circle::new()
                    .set("cx", x(lx))
                    .set("cy", y(l))
                    .set("r", 4)
                    .set("fill", "#1f5fa8"),
            )
            .add(
                Text::new(format!("{l:.2}"))
                    .set("x", x(lx) + 7.0)
                    .set("y", y(l) + 16.0)
                    .set("font-size", 11),
            );
    }
    svg::save(&out, &doc).expect("the figure is written");
    eprintln!("wrote {out}");
    // and a PNG beside it, through the plot crate's renderer (embedded font: deterministic)
    if let Some(stem) = out.strip_suffix(".svg") {
        let png = polybound_plot::svg_to_png(&doc.to_string(), 96.0).expect("the SVG renders");
        std::fs::write(format!("{stem}.png"), png).expect("the PNG is written");
        eprintln!("wrote {stem}.png");
    }
}
