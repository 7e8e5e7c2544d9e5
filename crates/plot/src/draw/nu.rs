//! P̄ in the kernel coordinates ν (y = E ν − Ḡ†w), like the paper: an interval with its
//! pieces I₁, I₂, … for m = 1 (Example 4, Fig. 11), polygons for m = 2, and for m = 3 three
//! orthographic views and an oblique one of the pieces (Figs. 8 and 9). Each piece has its
//! colour and is named by its sign vector.
//!
//! Why one file: not yet split; candidates: one drawing per kernel dimension — the interval
//! for m = 1 (`interval`), the polygons for m = 2 (`polygons`) and the solids for m = 3
//! (`solids` with `Solid`, `order_face`, `number_labels` and the 3-vector helpers) — with
//! what m = 2 and 3 share (`piece_legend`, `centroid`, `zero_marker`) staying here.

use super::grasp::sub;
use super::*;
use crate::scene::{NuPiece, NuS, Scene};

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

type V3 = [f64; 3];

fn v3(v: &[f64]) -> V3 {
    [v[0], v[1], v[2]]
}
fn sub3(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot3(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross3(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The vertices of a planar convex face in cyclic order.
fn order_face(verts: &[Vec<f64>], idx: &[usize]) -> Vec<usize> {
    let pts: Vec<V3> = idx.iter().map(|&i| v3(&verts[i])).collect();
    let n = pts.len() as f64;
    let c = pts.iter().fold([0.0; 3], |s, p| {
        [s[0] + p[0] / n, s[1] + p[1] / n, s[2] + p[2] / n]
    });
    // The face normal from the pair of spokes with the largest cross product.
    let mut best = [0.0; 3];
    let mut best_n = 0.0;
    for a in 0..pts.len() {
        for b in a + 1..pts.len() {
            let x = cross3(sub3(pts[a], c), sub3(pts[b], c));
            let l = dot3(x, x);
            if l > best_n {
                best_n = l;
                best = x;
            }
        }
    }
    let u = sub3(pts[0], c);
    let w = cross3(best, u);
    let mut keyed: Vec<(f64, usize)> = idx
        .iter()
        .zip(&pts)
        .map(|(&i, p)| {
            let d = sub3(*p, c);
            (dot3(d, w).atan2(dot3(d, u)), i)
        })
        .collect();
    keyed.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    keyed.into_iter().map(|(_, i)| i).collect()
}

struct Solid {
    faces: Vec<Vec<usize>>,
    edges: Vec<(usize, usize)>,
}

fn solid(p: &NuPiece) -> Solid {
    let faces: Vec<Vec<usize>> = p.faces.iter().map(|f| order_face(&p.vertices, f)).collect();
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for f in &faces {
        for j in 0..f.len() {
            let (a, b) = (f[j], f[(j + 1) % f.len()]);
            let e = (a.min(b), a.max(b));
            if a != b && !edges.contains(&e) {
                edges.push(e);
            }
        }
    }
    if faces.is_empty() && p.vertices.len() == 2 {
        edges.push((0, 1));
    }
    edges.sort();
    Solid { faces, edges }
}

/// m = 3: three orthographic views (along ν₃, ν₂, ν₁) at one scale, and an oblique view.
fn solids(nu: &NuS, ctx: &mut Ctx, top: f64, unit: &str) -> (Group, f64) {
    let solids: Vec<Solid> = nu.pieces.iter().map(solid).collect();
    let gap = 12.0;
    let cw = (CONTENT_W - gap) / 2.0;
    let ch = cw;
    let cell = |r: usize, c: usize| {
        Rect::new(
            MARGIN + c as f64 * (cw + gap),
            top + r as f64 * (ch + gap),
            cw,
            ch,
        )
    };
    let plot_in = |c: Rect| Rect::new(c.x + 40.0, c.y + 14.0, c.w - 46.0, c.h - 46.0);
    // Common ranges and scale.
    let mut lo = [0.0f64; 3];
    let mut hi = [0.0f64; 3];
    for p in &nu.pieces {
        for v in &p.vertices {
            for a in 0..3 {
                lo[a] = lo[a].min(v[a]);
                hi[a] = hi[a].max(v[a]);
            }
        }
    }
    let span = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max).max(1e-9);
    for a in 0..3 {
        let pad = 0.08 * span + ((0.05 * span) - (hi[a] - lo[a]) / 2.0).max(0.0);
        lo[a] -= pad;
        hi[a] += pad;
    }
    let views: [(usize, usize, &str); 3] = [
        (0, 1, "view along ν₃ (top)"),
        (0, 2, "view along ν₂"),
        (1, 2, "view along ν₁"),
    ];
    let p0 = plot_in(cell(0, 0));
    let s = views
        .iter()
        .map(|&(a, b, _)| (p0.w / (hi[a] - lo[a])).min(p0.h / (hi[b] - lo[b])))
        .fold(f64::INFINITY, f64::min);
    let names = ["ν₁", "ν₂", "ν₃"];
    let mut g = Group::new();
    for (vi, &(a, b, title)) in views.iter().enumerate() {
        let c = cell(vi / 2, vi % 2);
        let plot = plot_in(c);
        let frame = Frame::with_scale(plot, [(lo[a] + hi[a]) / 2.0, (lo[b] + hi[b]) / 2.0], s);
        let (defs, clip) = clip_rect(ctx, plot);
        let mut inner = Group::new().set("clip-path", clip);
        let proj = |p: &NuPiece| -> Vec<[f64; 2]> {
            p.vertices.iter().map(|v| frame.map([v[a], v[b]])).collect()
        };
        for (i, p) in nu.pieces.iter().enumerate() {
            let pts = proj(p);
            let h = hull(&pts);
            if h.len() >= 3 {
                inner = inner.add(polygon(&h, piece_colour(i), 0.22));
            }
        }
        for (i, (p, so)) in nu.pieces.iter().zip(&solids).enumerate() {
            let pts = proj(p);
            let col = piece_colour(i);
            for &(e0, e1) in &so.edges {
                inner = inner.add(line(pts[e0], pts[e1], col, 0.9).set("stroke-linecap", "round"));
            }
            if p.vertices.len() == 1 {
                inner = inner.add(dot(pts[0], 2.5, col));
            }
        }
        inner = inner.add(number_labels(nu, &|p| centroid(&hull(&proj(p)))));
        inner = inner.add(zero_marker(frame.map([0.0, 0.0])));
        g = g
            .add(defs)
            .add(text(plot.x, c.y + 9.0, title, FS, Anchor::Start).set("font-weight", "bold"))
            .add(frame.axes(
                &format!("{} {unit}", names[a]),
                &format!("{} {unit}", names[b]),
            ))
            .add(inner);
    }
    // Oblique view.
    let c = cell(1, 1);
    let plot = plot_in(c);
    let (az, el) = (35f64.to_radians(), 25f64.to_radians());
    let vdir = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
    let right = [-az.sin(), az.cos(), 0.0];
    let up = [-el.sin() * az.cos(), -el.sin() * az.sin(), el.cos()];
    let scr = |v: V3| [dot3(v, right), dot3(v, up)];
    let mut b = Bounds::empty();
    b.include([0.0, 0.0]);
    for p in &nu.pieces {
        for v in &p.vertices {
            b.include(scr(v3(v)));
        }
    }
    let axis_len = 0.55 * span;
    for a in 0..3 {
        let mut e = [0.0; 3];
        e[a] = axis_len;
        b.include(scr(e));
    }
    let frame = Frame::new(plot, b.padded(0.08), true);
    let (defs, clip) = clip_rect(ctx, plot);
    let mut inner = Group::new().set("clip-path", clip);
    let o = frame.map([0.0, 0.0]);
    for a in 0..3 {
        let mut e = [0.0; 3];
        e[a] = axis_len;
        let tip = frame.map(scr(e));
        inner = inner
            .add(arrow(o, tip, GREY, 0.8, 5.0))
            .add(text(tip[0] + 3.0, tip[1] - 3.0, names[a], FS, Anchor::Start).set("fill", INK));
    }
    // Faces far to near (painter's order).
    let mut faces: Vec<(f64, usize, usize)> = Vec::new();
    for (i, (p, so)) in nu.pieces.iter().zip(&solids).enumerate() {
        for (fi, f) in so.faces.iter().enumerate() {
            let d = f
                .iter()
                .map(|&v| dot3(v3(&p.vertices[v]), vdir))
                .sum::<f64>()
                / f.len() as f64;
            faces.push((d, i, fi));
        }
    }
    faces.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
    for &(_, i, fi) in &faces {
        let p = &nu.pieces[i];
        let pts: Vec<[f64; 2]> = solids[i].faces[fi]
            .iter()
            .map(|&v| frame.map(scr(v3(&p.vertices[v]))))
            .collect();
        inner = inner.add(
            polygon(&pts, piece_colour(i), 0.5)
                .set("stroke", piece_colour(i))
                .set("stroke-width", 0.8)
                .set("stroke-linejoin", "round"),
        );
    }
    for (i, (p, so)) in nu.pieces.iter().zip(&solids).enumerate() {
        if so.faces.is_empty() {
            let pts: Vec<[f64; 2]> = p.vertices.iter().map(|v| frame.map(scr(v3(v)))).collect();
            for &(e0, e1) in &so.edges {
                inner = inner.add(line(pts[e0], pts[e1], piece_colour(i), 1.2));
            }
            if pts.len() == 1 {
                inner = inner.add(dot(pts[0], 2.5, piece_colour(i)));
            }
        }
    }
    inner = inner.add(number_labels(nu, &|p| {
        let pts: Vec<[f64; 2]> = p.vertices.iter().map(|v| frame.map(scr(v3(v)))).collect();
        centroid(&hull(&pts))
    }));
    inner = inner.add(zero_marker(o));
    g = g
        .add(defs)
        .add(
            text(
                plot.x,
                c.y + 9.0,
                "oblique view (azimuth 35°, elevation 25°)",
                FS,
                Anchor::Start,
            )
            .set("font-weight", "bold"),
        )
        .add(
            plot.element()
                .set("fill", "none")
                .set("stroke", INK)
                .set("stroke-width", 0.7),
        )
        .add(inner);
    // Legend under the grid, in two columns.
    let ly = top + 2.0 * (ch + gap) + 2.0;
    let n = nu.pieces.len();
    let half = n.div_ceil(2);
    let (l1, h1) = piece_legend(
        nu,
        0..half,
        MARGIN,
        ly,
        cw,
        "Pieces of P̄ (number, sign vector)",
    );
    g = g.add(l1);
    let mut h = h1;
    if n > half {
        // No title: start 12 pt lower so the rows line up with the first column's.
        let (l2, h2) = piece_legend(nu, half..n, MARGIN + cw + gap, ly + 12.0, cw, "");
        g = g.add(l2);
        h = h.max(h2 + 12.0);
    }
    let note = "Orthographic views share one scale; × marks ν = 0 (−Ḡ†w). Each piece U ∩ K̄ₓ is shaded by its quadrant.";
    g = g.add(text(MARGIN, ly + h + 12.0, note, 7.5, Anchor::Start).set("fill", GREY));
    (g, ly + h + 16.0 - top)
}

/// Piece numbers at their centroids, skipping any that would overlap one already placed.
fn number_labels(nu: &NuS, at: &dyn Fn(&NuPiece) -> [f64; 2]) -> Group {
    let mut g = Group::new();
    let mut placed: Vec<[f64; 2]> = Vec::new();
    for (i, p) in nu.pieces.iter().enumerate() {
        let c = at(p);
        if placed
            .iter()
            .any(|q| (q[0] - c[0]).abs() < 9.0 && (q[1] - c[1]).abs() < 9.0)
        {
            continue;
        }
        placed.push(c);
        g = g.add(
            text(c[0], c[1] + 3.0, &(i + 1).to_string(), 8.0, Anchor::Middle)
                .set("font-weight", "bold")
                .set("fill", INK)
                .set("stroke", "#ffffff")
                .set("stroke-width", 2.0)
                .set("paint-order", "stroke"),
        );
    }
    g
}
