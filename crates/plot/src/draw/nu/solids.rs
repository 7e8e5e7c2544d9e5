//! P̄ in the kernel coordinates ν for m = 3: each piece as a solid (its faces in cyclic
//! order and its edges), drawn in three orthographic views at one scale and an oblique one
//! (painter's order), with the piece numbers and the legend of pieces.

use super::{centroid, piece_legend, zero_marker};
use crate::draw::*;
use crate::scene::{NuPiece, NuS};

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
pub(super) fn solids(nu: &NuS, ctx: &mut Ctx, top: f64, unit: &str) -> (Group, f64) {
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
