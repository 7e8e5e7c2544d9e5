//! `polybound plot --format png`: the PNG that resvg renders decodes, has the size the DPI
//! gives (the sheet is 595 pt wide: 1190 px at the default 144 dpi), is not blank, and
//! shows text (fonts are embedded, so this holds on a machine without fonts too).

use crate::support;

use std::path::PathBuf;
use support::{polybound, scratch_dir};

/// `name` in this test process's scratch directory.
fn tmp(name: &str) -> PathBuf {
    scratch_dir("plot-png").join(name)
}

/// The sheet height in points, from the SVG's `viewBox`.
fn svg_height(svg: &str) -> f64 {
    let v = svg.split("viewBox=\"").nth(1).unwrap();
    let v = v.split('"').next().unwrap();
    v.split(' ').nth(3).unwrap().parse().unwrap()
}

fn is_dark(px: &[u8]) -> bool {
    px[3] > 0 && (px[0] as u32 + px[1] as u32 + px[2] as u32) < 3 * 90
}

#[test]
fn triangle_nu_view_png() {
    let svg_out = tmp("ex3nu.svg");
    let png_out = tmp("ex3nu.png");
    let base = [
        "plot",
        "fixtures/paper/example3.json",
        "--view",
        "nu",
        "--basis",
        "squeeze",
    ];
    let o = polybound(&[&base[..], &["-o", svg_out.to_str().unwrap()]].concat());
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // The extension chooses PNG.
    let o = polybound(&[&base[..], &["-o", png_out.to_str().unwrap()]].concat());
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let bytes = std::fs::read(&png_out).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let png = polybound_plot::decode_png(&bytes).expect("decodes");
    let h_pt = svg_height(&std::fs::read_to_string(&svg_out).unwrap());
    assert_eq!(png.width, 1190);
    assert_eq!(png.height, (h_pt * 2.0).round() as u32);

    let px = |x: u32, y: u32| {
        let i = 4 * (y * png.width + x) as usize;
        &png.rgba[i..i + 4]
    };
    let (w, h) = (png.width, png.height);
    let non_white = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .filter(|&(x, y)| px(x, y)[..3] != [255, 255, 255])
        .count();
    let frac = non_white as f64 / (w * h) as f64;
    assert!(frac > 0.05 && frac < 0.9, "non-white fraction {frac}");
    // Text: the title (bold, 13 pt at y ≈ 36..52 pt, from x = 36 pt) has dark pixels.
    let title_dark = (72..104)
        .flat_map(|y| (72..600).map(move |x| (x, y)))
        .filter(|&(x, y)| is_dark(px(x, y)))
        .count();
    assert!(
        title_dark > 500,
        "the title is not rendered ({title_dark} dark pixels)"
    );
    // The pieces are shaded in their colours: some pixel is blue-ish (#4e79a7 blended).
    let blueish = (0..h)
        .flat_map(|y| (0..w).map(move |x| (x, y)))
        .any(|(x, y)| {
            let p = px(x, y);
            p[2] as i32 > p[0] as i32 + 40 && p[2] > 120 && p[0] < 200
        });
    assert!(blueish, "no piece colour in the picture");
}

#[test]
fn sheet_png_at_72_dpi_and_format_flag() {
    let out = tmp("sheet.img");
    let o = polybound(&[
        "plot",
        "fixtures/paper/example4.json",
        "-o",
        out.to_str().unwrap(),
        "--format",
        "png",
        "--dpi",
        "72",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let png = polybound_plot::decode_png(&std::fs::read(&out).unwrap()).expect("decodes");
    assert_eq!(png.width, 595, "1 px per pt at 72 dpi");
    assert!(png.height > 842, "three views are taller than one A4 page");
}

#[test]
fn png_is_deterministic() {
    let (a, b) = (tmp("det-a.png"), tmp("det-b.png"));
    for out in [&a, &b] {
        let o = polybound(&[
            "plot",
            "fixtures/paper/example1.json",
            "--view",
            "envelopes",
            "-o",
            out.to_str().unwrap(),
            "--dpi",
            "50",
        ]);
        assert_eq!(o.status.code(), Some(0));
    }
    assert!(std::fs::read(&a).unwrap() == std::fs::read(&b).unwrap());
}
