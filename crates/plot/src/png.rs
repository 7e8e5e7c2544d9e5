//! SVG → PNG with resvg, with fonts embedded in the binary (DejaVu Sans and Sans Mono from
//! the `dejavu` crate): no system font is looked up, so a PNG is the same on every machine.

use crate::PlotError;
use resvg::tiny_skia;
use resvg::usvg;

/// Resolution of `--format png` unless told otherwise: 144 dpi, 2 pixels per point.
pub const DEFAULT_DPI: f32 = 144.0;

fn options() -> usvg::Options<'static> {
    let mut opt = usvg::Options {
        font_family: "DejaVu Sans".to_string(),
        ..Default::default()
    };
    let db = opt.fontdb_mut();
    for face in [
        dejavu::sans::regular(),
        dejavu::sans::bold(),
        dejavu::sans::oblique(),
        dejavu::sans_mono::regular(),
    ] {
        db.load_font_data(face.to_vec());
    }
    db.set_sans_serif_family("DejaVu Sans");
    db.set_monospace_family("DejaVu Sans Mono");
    opt
}

/// Renders an SVG to PNG bytes at `dpi` (white background).
pub fn svg_to_png(svg: &str, dpi: f32) -> Result<Vec<u8>, PlotError> {
    if !(dpi.is_finite() && (10.0..=1200.0).contains(&dpi)) {
        return Err(PlotError::at("dpi", format!("{dpi} is outside 10..=1200")));
    }
    let opt = options();
    let tree = usvg::Tree::from_str(svg, &opt)
        .map_err(|e| PlotError::at("", format!("internal: the SVG does not parse: {e}")))?;
    // usvg sizes the tree in CSS pixels (96 per inch).
    let scale = dpi / 96.0;
    let size = tree.size();
    let (w, h) = (
        (size.width() * scale).round().max(1.0) as u32,
        (size.height() * scale).round().max(1.0) as u32,
    );
    if (w as u64) * (h as u64) > 200_000_000 {
        return Err(PlotError::at(
            "dpi",
            format!("{w} × {h} pixels is too large; lower --dpi"),
        ));
    }
    let mut pixmap = tiny_skia::Pixmap::new(w, h)
        .ok_or_else(|| PlotError::at("dpi", format!("cannot allocate {w} × {h} pixels")))?;
    pixmap.fill(tiny_skia::Color::WHITE);
    resvg::render(
        &tree,
        tiny_skia::Transform::from_scale(scale, scale),
        &mut pixmap.as_mut(),
    );
    pixmap
        .encode_png()
        .map_err(|e| PlotError::at("", format!("internal: PNG encoding failed: {e}")))
}

/// A decoded PNG (for tests and tools): size and RGBA pixels (premultiplied).
pub struct DecodedPng {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

pub fn decode_png(bytes: &[u8]) -> Option<DecodedPng> {
    let p = tiny_skia::Pixmap::decode_png(bytes).ok()?;
    Some(DecodedPng {
        width: p.width(),
        height: p.height(),
        rgba: p.data().to_vec(),
    })
}
