//! P̄ in the kernel coordinates ν (y = E ν − Ḡ†w), like the paper: an interval with its
//! pieces I₁, I₂, … for m = 1 (Example 4, Fig. 11), polygons for m = 2, and for m = 3 three
//! orthographic views and an oblique one of the pieces (Figs. 8 and 9). Each piece has its
//! colour and is named by its sign vector.
//!
//! Layout: the interval for m = 1 (`interval`), the polygons for m = 2 (`polygons`) and what
//! m = 2 and 3 share (`piece_legend`, `centroid`, `zero_marker`) are in this file; the
//! solids for m = 3 are in `nu/solids.rs`.

mod solids;

use super::grasp::sub;
use super::*;
use crate::scene::{NuPiece, NuS, Scene};
use solids::solids;

const MONO: &str = "DejaVu Sans Mono, Menlo, Consolas, monospace";

pub fn draw(scene: &Scene, ctx: &mut Ctx, top: f64) -> (Group, f64) {
    let nu = scene
        .nu
        .as_ref()
        .expect("the ν view is drawn only when it applies");
    let mut g = Group::new().add(heading(MARGIN, top + 12.0, "P̄ in kernel coordinates ν"));
    g = g.add(
        text(
            MARGIN + 190.0,
            top + 12.0,
            "y = E ν − Ḡ†w: ν = 0 is the least-norm solution −Ḡ†w",
            FS,
            Anchor::Start,
        )
        .set("fill", INK),
    );
    let mut y = top + 27.0;
    let caption = |s: String, mut g: Group, y: &mut f64| -> Group {
        for line in wrap(&s, 7.5, CONTENT_W) {
            g = g.add(text(MARGIN, *y, &line, 7.5, Anchor::Start).set("fill", INK));
            *y += 10.5;
        }
        g
    };
    let coords: Vec<String> = (1..=scene.k)
        .map(|i| format!("t{}, n{}", sub(i), sub(i)))
        .collect();
    g = caption(
        format!(
            "basis E — {}; columns in coordinates ({}):",
            scene.basis.description,
            coords.join(", ")
        ),
        g,
        &mut y,
    );
    for (j, c) in scene.basis_labels.iter().enumerate() {
        g = caption(format!("    e{} = {c}", sub(j + 1)), g, &mut y);
    }
    let which = if scene.wrench_is_set {
        format!(
            "P̄ for wrench vertex {} of {} (choose with --wrench-vertex): w = {}",
            scene.nu_vertex + 1,
            scene.wrenches.len(),
            nu.wrench_label
        )
    } else {
        format!("P̄ for w = {}", nu.wrench_label)
    };
    g = caption(format!("{which};  −Ḡ†w = {}", nu.y0_label), g, &mut y);
    let unit = if scene.unit_normals {
        "[N]"
    } else {
        "[α units]"
    };
    let (body, h) = match scene.m {
        1 => interval(nu, y + 4.0, unit),
        2 => polygons(nu, ctx, y + 4.0, unit),
        _ => solids(nu, ctx, y + 4.0, unit),
    };
    g = g.add(body);
    (g, y + 4.0 + h - top)
}

/// m = 1: the pieces as intervals I₁, I₂, … of the ν axis, left to right.
fn interval(nu: &NuS, top: f64, unit: &str) -> (Group, f64) {
    let mut order: Vec<usize> = (0..nu.pieces.len()).collect();
    let lo_of = |p: &NuPiece| {
        p.vertices
            .iter()
            .map(|v| v[0])
            .fold(f64::INFINITY, f64::min)
    };
    order.sort_by(|&a, &b| lo_of(&nu.pieces[a]).total_cmp(&lo_of(&nu.pieces[b])));
    let mut b = Bounds::empty();
    b.include([0.0, 0.0]);
    for p in &nu.pieces {
        for v in &p.vertices {
            b.include([v[0], 0.0]);
        }
    }
    let span = b.x1 - b.x0;
    // A single point (Example 2, horizontal force): a unit-wide axis around it.
    let span = if span > 1e-9 { span } else { 1.0 };
    let (x0, x1) = (b.x0 - 0.08 * span, b.x1 + 0.08 * span);
    let r = Rect::new(MARGIN + 20.0, top, CONTENT_W - 40.0, 1.0);
    let xm = |v: f64| r.x + (v - x0) / (x1 - x0) * r.w;
    let ya = top + 52.0;
    let mut g = Group::new();
    // Axis with ticks.
    g = g.add(arrow([r.x, ya], [r.x + r.w + 8.0, ya], INK, 0.8, 6.0));
    let t = ticks(x0, x1, 8);
    for &v in &t.values {
        let x = xm(v);
        g = g.add(line([x, ya], [x, ya + 3.0], INK, 0.6)).add(
            text(
                x,
                ya + 22.0,
                &tick_label(v, t.decimals),
                7.0,
                Anchor::Middle,
            )
            .set("fill", INK),
        );
    }
    g = g.add(text(
        r.x + r.w + 12.0,
        ya + 3.0,
        &format!("ν {unit}"),
        FS,
        Anchor::Start,
    ));
    // ν = 0: −Ḡ†w.
    let z = xm(0.0);
    g = g
        .add(line([z, ya - 40.0], [z, ya + 8.0], GREY, 0.6).set("stroke-dasharray", "2 2"))
        .add(text(z, ya - 43.0, "ν = 0: −Ḡ†w", 7.0, Anchor::Middle).set("fill", GREY));
    // Pieces.
    let mut ends: Vec<(f64, String)> = Vec::new();
    for (rank, &pi) in order.iter().enumerate() {
        let p = &nu.pieces[pi];
        let col = piece_colour(pi);
        let vals: Vec<f64> = p.vertices.iter().map(|v| v[0]).collect();
        let (a, bb) = (
            vals.iter().copied().fold(f64::INFINITY, f64::min),
            vals.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        );
        let (xa, xb) = (xm(a), xm(bb));
        if p.vertices.len() >= 2 {
            g = g.add(
                Rect::new(xa, ya - 5.0, (xb - xa).max(0.5), 10.0)
                    .element()
                    .set("fill", col)
                    .set("fill-opacity", 0.8)
                    .set("stroke", col)
                    .set("stroke-width", 0.6),
            );
        } else {
            g = g.add(dot([xa, ya], 4.0, col));
        }
        let mid = (xa + xb) / 2.0;
        g = g
            .add(
                text(
                    mid,
                    ya - 10.0,
                    &format!("I{}", sub(rank + 1)),
                    9.0,
                    Anchor::Middle,
                )
                .set("font-weight", "bold")
                .set("fill", col),
            )
            .add(
                text(mid, ya - 22.0, &p.signs, 8.0, Anchor::Middle)
                    .set("font-family", MONO)
                    .set("fill", INK),
            );
        for (v, l) in vals.iter().zip(&p.labels) {
            if !ends.iter().any(|(e, _)| (e - v).abs() < 1e-12) {
                ends.push((*v, l[0].clone()));
            }
        }
    }
    ends.sort_by(|a, b| a.0.total_cmp(&b.0));
    // Endpoint values, exact, on two alternating rows where they crowd.
    let mut last_x = [f64::NEG_INFINITY; 2];
    for (v, l) in &ends {
        let x = xm(*v);
        let w = text_width(l, 7.0);
        let row = if x - w / 2.0 > last_x[0] + 4.0 { 0 } else { 1 };
        last_x[row] = x + w / 2.0;
        let ly = ya + 34.0 + 10.0 * row as f64;
        g = g
            .add(line([x, ya + 5.0], [x, ly - 8.0], GREY, 0.4))
            .add(text(x, ly, l, 7.0, Anchor::Middle).set("fill", INK));
    }
    // A table of the pieces: the legend of this view.
    g = g.add(
        text(
            MARGIN + 20.0,
            ya + 64.0,
            "Pieces of P̄ (left to right)",
            FS,
            Anchor::Start,
        )
        .set("font-weight", "bold"),
    );
    let mut ty = ya + 78.0;
    for (rank, &pi) in order.iter().enumerate() {
        let p = &nu.pieces[pi];
        let mut labels: Vec<(f64, &str)> = p
            .vertices
            .iter()
            .zip(&p.labels)
            .map(|(v, l)| (v[0], l[0].as_str()))
            .collect();
        labels.sort_by(|a, b| a.0.total_cmp(&b.0));
        let range = match labels.as_slice() {
            [one] => format!("ν = {}", one.1),
            [a, .., b] => format!("ν ∈ [{}, {}]", a.1, b.1),
            [] => String::new(),
        };
        g = g
            .add(
                Rect::new(MARGIN + 20.0, ty - 7.0, 10.0, 8.0)
                    .element()
                    .set("fill", piece_colour(pi)),
            )
            .add(text(
                MARGIN + 36.0,
                ty,
                &format!("I{}", sub(rank + 1)),
                FS,
                Anchor::Start,
            ))
            .add(text(MARGIN + 56.0, ty, &p.signs, FS, Anchor::Start).set("font-family", MONO))
            .add(text(
                MARGIN + 60.0 + text_width(&p.signs, FS) + 10.0,
                ty,
                &format!("{range}   (dimension {})", p.dimension),
                FS,
                Anchor::Start,
            ));
        ty += 12.0;
    }
    let note = "Each interval is one piece U ∩ K̄ₓ of P̄, named by the sign vector of the quadrant K it lies in.";
    g = g.add(text(MARGIN + 20.0, ty + 4.0, note, 7.5, Anchor::Start).set("fill", GREY));
    (g, ty + 8.0 - top)
}

fn centroid(points: &[[f64; 2]]) -> [f64; 2] {
    let n = points.len().max(1) as f64;
    let s = points
        .iter()
        .fold([0.0, 0.0], |s, p| [s[0] + p[0], s[1] + p[1]]);
    [s[0] / n, s[1] / n]
}

fn zero_marker(p: [f64; 2]) -> Group {
    Group::new()
        .add(line(
            [p[0] - 4.0, p[1] - 4.0],
            [p[0] + 4.0, p[1] + 4.0],
            INK,
            1.0,
        ))
        .add(line(
            [p[0] - 4.0, p[1] + 4.0],
            [p[0] + 4.0, p[1] - 4.0],
            INK,
            1.0,
        ))
}

/// m = 2: one polygon per piece in the (ν₁, ν₂) plane.
fn polygons(nu: &NuS, ctx: &mut Ctx, top: f64, unit: &str) -> (Group, f64) {
    let plot = Rect::new(MARGIN + 40.0, top + 4.0, 300.0, 280.0);
    let mut b = Bounds::empty();
    b.include([0.0, 0.0]);
    for p in &nu.pieces {
        for v in &p.vertices {
            b.include([v[0], v[1]]);
        }
    }
    let frame = Frame::new(plot, b.padded(0.08), true);
    let (defs, clip) = clip_rect(ctx, plot);
    let mut inner = Group::new().set("clip-path", clip);
    for (i, p) in nu.pieces.iter().enumerate() {
        let pts: Vec<[f64; 2]> = p.vertices.iter().map(|v| frame.map([v[0], v[1]])).collect();
        inner = inner.add(convex_shape(&pts, piece_colour(i), 0.45, 1.0));
    }
    let mut placed: Vec<[f64; 2]> = Vec::new();
    for (i, p) in nu.pieces.iter().enumerate() {
        let pts: Vec<[f64; 2]> = p.vertices.iter().map(|v| frame.map([v[0], v[1]])).collect();
        let c = centroid(&hull(&pts));
        let w = text_width(&p.signs, 7.5);
        if placed
            .iter()
            .any(|q| (q[0] - c[0]).abs() < w && (q[1] - c[1]).abs() < 10.0)
        {
            continue;
        }
        placed.push(c);
        inner = inner.add(
            text(c[0], c[1] + 3.0, &p.signs, 7.5, Anchor::Middle)
                .set("font-family", MONO)
                .set("fill", INK),
        );
        let _ = i;
    }
    inner = inner.add(zero_marker(frame.map([0.0, 0.0])));
    let mut g = Group::new()
        .add(defs)
        .add(frame.axes(&format!("ν₁ {unit}"), &format!("ν₂ {unit}")))
        .add(inner);
    let lx = plot.x + plot.w + 16.0;
    let (lg, _) = piece_legend(
        nu,
        0..nu.pieces.len(),
        lx,
        plot.y,
        PAGE_W - MARGIN - lx,
        "Pieces of P̄",
    );
    g = g.add(lg);
    (g, plot.h + 34.0)
}

/// A legend of pieces `range` of P̄: swatch, number, sign vector (monospace), dimension.
fn piece_legend(
    nu: &NuS,
    range: std::ops::Range<usize>,
    x: f64,
    y: f64,
    w: f64,
    title: &str,
) -> (Group, f64) {
    let row = 12.5;
    let head = if title.is_empty() { 6.0 } else { 18.0 };
    let h = head + row * range.len() as f64;
    let mut g = Group::new().add(
        Rect::new(x, y, w, h)
            .element()
            .set("fill", "#ffffff")
            .set("stroke", GREY)
            .set("stroke-width", 0.6),
    );
    if !title.is_empty() {
        g = g.add(text(x + 6.0, y + 11.5, title, FS, Anchor::Start).set("font-weight", "bold"));
    }
    for (r, i) in range.enumerate() {
        let p = &nu.pieces[i];
        let cy = y + head + row * r as f64 + row / 2.0;
        g = g
            .add(
                Rect::new(x + 7.0, cy - 4.5, 18.0, 9.0)
                    .element()
                    .set("fill", piece_colour(i))
                    .set("fill-opacity", 0.6)
                    .set("stroke", piece_colour(i))
                    .set("stroke-width", 0.6),
            )
            .add(
                text(x + 31.0, cy + 3.0, &(i + 1).to_string(), 7.5, Anchor::Start)
                    .set("font-weight", "bold"),
            )
            .add(text(x + 45.0, cy + 3.0, &p.signs, 7.5, Anchor::Start).set("font-family", MONO))
            .add(text(
                x + 50.0 + text_width(&p.signs, 7.5),
                cy + 3.0,
                &format!("dimension {}, {} vertices", p.dimension, p.vertices.len()),
                7.5,
                Anchor::Start,
            ));
    }
    (g, h)
}
