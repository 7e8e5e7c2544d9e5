//! SVG drawing: shared primitives (rounded coordinates, text, arrows, axes with nice
//! ticks, legends) and the sheet that stacks the views.
//!
//! Page units are points (1/72 in): the sheet is 595 pt wide, the width of A4, and as tall
//! as its views need; text is 7–14 pt, readable when printed at A4 width.
//!
//! Layout: the panels (`Bounds`, `Frame`, axes and ticks) are in `draw/frame.rs`, re-exported
//! here; the other primitives the views import with `use super::*` (text and wrapping;
//! paths, markers and arrows; legends; `hull`) and the sheet (`sheet`) are in this file.

mod envelopes;
mod frame;
mod grasp;
mod nu;

pub use frame::{tick_label, ticks, Bounds, Frame};

use crate::scene::Scene;
use crate::View;
use svg::node::element::path::Data;
use svg::node::element::{
    Circle, ClipPath, Definitions, Description, Group, Line, Path, Rectangle, Text, Title,
};
use svg::Document;

pub const PAGE_W: f64 = 595.0;
pub const MARGIN: f64 = 36.0;
pub const CONTENT_W: f64 = PAGE_W - 2.0 * MARGIN;
pub const FONT: &str = "DejaVu Sans, Verdana, Arial, sans-serif";
/// Base font size (pt).
pub const FS: f64 = 8.5;

pub const INK: &str = "#222222";
pub const GREY: &str = "#8c8c8c";
pub const LIGHT: &str = "#e6e6e6";
pub const CONE_FILL: &str = "#dbe8f5";
pub const CONE_EDGE: &str = "#4a7fb5";
pub const NORMAL: &str = "#1f4e8c";
pub const TANGENT: &str = "#7f7f7f";
pub const PRELOAD: &str = "#d9730d";
pub const WRENCH: &str = "#7b3294";
pub const INSIDE: &str = "#3a78b8";
pub const OUTSIDE: &str = "#d62728";

/// Categorical colours for pieces (Tableau 10), in sign-vector order.
pub const PALETTE: [&str; 10] = [
    "#4e79a7", "#f28e2b", "#59a14f", "#e15759", "#76b7b2", "#edc948", "#b07aa1", "#ff9da7",
    "#9c755f", "#bab0ac",
];

pub fn piece_colour(i: usize) -> &'static str {
    PALETTE[i % PALETTE.len()]
}

/// Rounded to 2 decimals, without a negative zero: what every number in the SVG is.
pub fn r2(x: f64) -> f64 {
    if !x.is_finite() {
        return 0.0;
    }
    let v = (x * 100.0).round() / 100.0;
    if v == 0.0 {
        0.0
    } else {
        v
    }
}

/// Deterministic ids for clip paths.
#[derive(Default)]
pub struct Ctx {
    next: usize,
}

impl Ctx {
    pub fn id(&mut self, prefix: &str) -> String {
        self.next += 1;
        format!("{prefix}-{}", self.next)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    pub x: f64,
    pub y: f64,
    pub w: f64,
    pub h: f64,
}

impl Rect {
    pub fn new(x: f64, y: f64, w: f64, h: f64) -> Rect {
        Rect { x, y, w, h }
    }
    pub fn element(&self) -> Rectangle {
        Rectangle::new()
            .set("x", r2(self.x))
            .set("y", r2(self.y))
            .set("width", r2(self.w))
            .set("height", r2(self.h))
    }
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

pub fn text(x: f64, y: f64, s: &str, size: f64, anchor: Anchor) -> Text {
    let t = Text::new(s)
        .set("x", r2(x))
        .set("y", r2(y))
        .set("font-size", r2(size));
    match anchor {
        Anchor::Start => t,
        Anchor::Middle => t.set("text-anchor", "middle"),
        Anchor::End => t.set("text-anchor", "end"),
    }
}

/// Rough width of a text in DejaVu Sans (for layout only).
pub fn text_width(s: &str, size: f64) -> f64 {
    s.chars().count() as f64 * 0.56 * size
}

/// Greedy word wrap to lines at most `width` wide (by the rough width estimate).
pub fn wrap(s: &str, size: f64, width: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut cur = String::new();
    for word in s.split(' ') {
        let trial = if cur.is_empty() {
            word.to_string()
        } else {
            format!("{cur} {word}")
        };
        if text_width(&trial, size) > width && !cur.is_empty() {
            lines.push(std::mem::take(&mut cur));
            cur = word.to_string();
        } else {
            cur = trial;
        }
    }
    if !cur.is_empty() || lines.is_empty() {
        lines.push(cur);
    }
    lines
}

pub fn heading(x: f64, y: f64, s: &str) -> Text {
    text(x, y, s, 12.0, Anchor::Start).set("font-weight", "bold")
}

pub fn path_data(points: &[[f64; 2]], close: bool) -> Data {
    let mut d = Data::new();
    for (i, p) in points.iter().enumerate() {
        let xy = (r2(p[0]), r2(p[1]));
        d = if i == 0 { d.move_to(xy) } else { d.line_to(xy) };
    }
    if close {
        d = d.close();
    }
    d
}

pub fn polygon(points: &[[f64; 2]], fill: &str, opacity: f64) -> Path {
    Path::new()
        .set("d", path_data(points, true))
        .set("fill", fill)
        .set("fill-opacity", r2(opacity))
        .set("stroke", "none")
}

pub fn polyline(points: &[[f64; 2]], close: bool, stroke: &str, width: f64) -> Path {
    Path::new()
        .set("d", path_data(points, close))
        .set("fill", "none")
        .set("stroke", stroke)
        .set("stroke-width", r2(width))
        .set("stroke-linejoin", "round")
        .set("stroke-linecap", "round")
}

pub fn line(a: [f64; 2], b: [f64; 2], stroke: &str, width: f64) -> Line {
    Line::new()
        .set("x1", r2(a[0]))
        .set("y1", r2(a[1]))
        .set("x2", r2(b[0]))
        .set("y2", r2(b[1]))
        .set("stroke", stroke)
        .set("stroke-width", r2(width))
}

pub fn dot(c: [f64; 2], r: f64, fill: &str) -> Circle {
    Circle::new()
        .set("cx", r2(c[0]))
        .set("cy", r2(c[1]))
        .set("r", r2(r))
        .set("fill", fill)
}

pub fn ring(c: [f64; 2], r: f64, stroke: &str, width: f64) -> Circle {
    Circle::new()
        .set("cx", r2(c[0]))
        .set("cy", r2(c[1]))
        .set("r", r2(r))
        .set("fill", "none")
        .set("stroke", stroke)
        .set("stroke-width", r2(width))
}

/// A vector seen end-on, centred at `c`: ⊙ when it points toward the viewer, ⊗ away.
pub fn end_on(c: [f64; 2], r: f64, colour: &str, width: f64, toward: bool) -> Group {
    let g = Group::new().add(ring(c, r, colour, width));
    if toward {
        g.add(dot(c, (r * 0.3).max(0.8), colour))
    } else {
        let d = r * std::f64::consts::FRAC_1_SQRT_2;
        g.add(line(
            [c[0] - d, c[1] - d],
            [c[0] + d, c[1] + d],
            colour,
            width,
        ))
        .add(line(
            [c[0] - d, c[1] + d],
            [c[0] + d, c[1] - d],
            colour,
            width,
        ))
    }
}

/// An arrow from `a` to `b` (page coordinates) with a filled head of length `head`.
pub fn arrow(a: [f64; 2], b: [f64; 2], colour: &str, width: f64, head: f64) -> Group {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len = (dx * dx + dy * dy).sqrt();
    let g = Group::new();
    if len < 1e-9 {
        return g.add(dot(a, width.max(1.5), colour));
    }
    let (ux, uy) = (dx / len, dy / len);
    let head = head.min(len * 0.6);
    let base = [b[0] - ux * head, b[1] - uy * head];
    let half = head * 0.38;
    let left = [base[0] - uy * half, base[1] + ux * half];
    let right = [base[0] + uy * half, base[1] - ux * half];
    let shaft_end = [b[0] - ux * head * 0.8, b[1] - uy * head * 0.8];
    g.add(line(a, shaft_end, colour, width).set("stroke-linecap", "round"))
        .add(polygon(&[b, left, right], colour, 1.0))
}

pub fn clip_rect(ctx: &mut Ctx, r: Rect) -> (Definitions, String) {
    let id = ctx.id("clip");
    let defs = Definitions::new().add(ClipPath::new().set("id", id.clone()).add(r.element()));
    (defs, format!("url(#{id})"))
}

/// A number for a caption: up to 3 significant digits, true minus.
pub fn num(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return "0".into();
    }
    let d = (2 - v.abs().log10().floor() as i64).clamp(0, 6) as usize;
    let s = format!("{:.*}", d, v);
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".into()
    } else {
        s.replace('-', "−")
    }
}

#[derive(Clone, Copy)]
pub enum Swatch {
    Fill(&'static str, f64),
    Line(&'static str, f64, bool),
    Arrow(&'static str),
    Dot(&'static str),
    Ring(&'static str),
    /// A vector seen end-on: ⊙ (toward the viewer, `true`) or ⊗ (away).
    EndOn(&'static str, bool),
}

/// A legend box at (x, y), `w` wide; returns it and its height.
pub fn legend(x: f64, y: f64, w: f64, title: &str, items: &[(Swatch, String)]) -> (Group, f64) {
    let row = 12.5;
    let h = 18.0 + row * items.len() as f64;
    let mut g = Group::new().add(
        Rect::new(x, y, w, h)
            .element()
            .set("fill", "#ffffff")
            .set("stroke", GREY)
            .set("stroke-width", 0.6),
    );
    g = g.add(text(x + 6.0, y + 11.5, title, FS, Anchor::Start).set("font-weight", "bold"));
    for (i, (s, label)) in items.iter().enumerate() {
        let cy = y + 18.0 + row * i as f64 + row / 2.0;
        let (sx, sw) = (x + 7.0, 18.0);
        let sw_el: Group = match *s {
            Swatch::Fill(c, o) => Group::new().add(
                Rect::new(sx, cy - 4.5, sw, 9.0)
                    .element()
                    .set("fill", c)
                    .set("fill-opacity", r2(o))
                    .set("stroke", c)
                    .set("stroke-width", 0.6),
            ),
            Swatch::Line(c, wd, dashed) => {
                let l = line([sx, cy], [sx + sw, cy], c, wd);
                Group::new().add(if dashed {
                    l.set("stroke-dasharray", "3 2")
                } else {
                    l
                })
            }
            Swatch::Arrow(c) => arrow([sx, cy], [sx + sw, cy], c, 1.2, 5.0),
            Swatch::Dot(c) => Group::new().add(dot([sx + sw / 2.0, cy], 2.5, c)),
            Swatch::Ring(c) => Group::new().add(ring([sx + sw / 2.0, cy], 4.5, c, 1.4)),
            Swatch::EndOn(c, toward) => end_on([sx + sw / 2.0, cy], 4.0, c, 0.9, toward),
        };
        g = g.add(sw_el);
        g = g.add(text(sx + sw + 6.0, cy + 3.0, label, 7.5, Anchor::Start));
    }
    (g, h)
}

/// Convex hull (counter-clockwise, no repeated or collinear points) of points in the plane.
pub fn hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p: Vec<[f64; 2]> = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup_by(|a, b| (a[0] - b[0]).abs() < 1e-12 && (a[1] - b[1]).abs() < 1e-12);
    if p.len() < 3 {
        return p;
    }
    let span = p
        .iter()
        .fold(0.0f64, |s, q| s.max(q[0].abs()).max(q[1].abs()))
        .max(1e-300);
    let eps = 1e-12 * span * span;
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut lower: Vec<[f64; 2]> = Vec::new();
    for &q in &p {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], q) <= eps {
            lower.pop();
        }
        lower.push(q);
    }
    let mut upper: Vec<[f64; 2]> = Vec::new();
    for &q in p.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], q) <= eps {
            upper.pop();
        }
        upper.push(q);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// A convex set given by points, drawn as a filled polygon, a thick segment or a dot.
pub fn convex_shape(points: &[[f64; 2]], colour: &str, opacity: f64, stroke_w: f64) -> Group {
    let h = hull(points);
    let g = Group::new();
    match h.len() {
        0 => g,
        1 => g.add(dot(h[0], stroke_w.max(1.0) * 1.4, colour)),
        2 => g.add(polyline(&h, false, colour, stroke_w.max(1.0) * 2.2)),
        _ => g
            .add(polygon(&h, colour, opacity))
            .add(polyline(&h, true, colour, stroke_w)),
    }
}

/// The whole sheet: title block, then each view below the previous one.
pub fn sheet(scene: &Scene, views: &[View], skipped: &[(View, String)]) -> String {
    let mut ctx = Ctx::default();
    let mut body = Group::new();
    let mut y = MARGIN;
    // Bold glyphs are about 10 % wider.
    for line in wrap(&scene.title, 13.0 * 1.1, CONTENT_W) {
        body =
            body.add(text(MARGIN, y + 12.0, &line, 13.0, Anchor::Start).set("font-weight", "bold"));
        y += 16.0;
    }
    y += 12.0;
    let wrench = if scene.wrench_is_set {
        format!("wrench set with {} vertices", scene.wrenches.len())
    } else {
        format!("wrench w = {}", scene.wrenches[0].label)
    };
    let info = format!(
        "{} · k = {} contacts · field {} · kernel dimension m = {} · {}",
        scene.source,
        scene.k,
        scene.field.replace("sqrt(", "√").replace("))", ")"),
        scene.m,
        wrench
    );
    for line in wrap(&info, FS, CONTENT_W) {
        body = body.add(text(MARGIN, y, &line, FS, Anchor::Start).set("fill", INK));
        y += 12.0;
    }
    let units = if scene.unit_normals {
        "forces in N (unit normals: α components are Newtons); lengths in the file's unit"
    } else {
        "forces in N along the unit vectors t̂ᵢ, n̂ᵢ (α·|nᵢ|); lengths in the file's unit"
    };
    body = body.add(
        text(
            MARGIN,
            y,
            &format!("polybound plot · exact values, drawn rounded · {units}"),
            7.0,
            Anchor::Start,
        )
        .set("fill", GREY),
    );
    y += 16.0;
    for &v in views {
        let (g, h) = match v {
            View::Grasp => grasp::draw(scene, &mut ctx, y),
            View::Envelopes => envelopes::draw(scene, &mut ctx, y),
            View::Nu => nu::draw(scene, &mut ctx, y),
            // a 3-D view, refused for planar files by `figure`
            View::Axes => continue,
        };
        body = body.add(g.set("id", format!("view-{}", v.name())));
        y += h + 18.0;
    }
    for (v, why) in skipped {
        for line in wrap(
            &format!("view {} not drawn: {why}", v.name()),
            7.5,
            CONTENT_W,
        ) {
            body = body.add(text(MARGIN, y, &line, 7.5, Anchor::Start).set("fill", GREY));
            y += 11.0;
        }
    }
    let height = r2(y + MARGIN - 18.0);
    let names: Vec<&str> = views.iter().map(|v| v.name()).collect();
    let doc = Document::new()
        .set("width", format!("{}pt", PAGE_W))
        .set("height", format!("{}pt", height))
        .set("viewBox", (0, 0, PAGE_W, height))
        .set("font-family", FONT)
        .add(Title::new(format!("polybound plot: {}", scene.title)))
        .add(Description::new().add(svg::node::Text::new(format!(
            "{} — views: {}",
            scene.source,
            names.join(", ")
        ))))
        .add(
            Rect::new(0.0, 0.0, PAGE_W, height)
                .element()
                .set("fill", "#ffffff"),
        )
        .add(body);
    let mut s = doc.to_string();
    s.push('\n');
    s
}

#[cfg(test)]
mod tests;
