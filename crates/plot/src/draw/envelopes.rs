//! Per contact, in its (t, n) plane: the friction cone, the preload point f₀, and the set
//! f₀ + Δf over P̄ (for every vertex of the wrench set), red where it leaves the cone; the
//! witness is ringed. "Will it hold?" is answered by whether any red shows.

use super::grasp::sub;
use super::*;
use crate::scene::{Scene, Violation};

pub fn draw(scene: &Scene, ctx: &mut Ctx, top: f64) -> (Group, f64) {
    let k = scene.k;
    let mut g = Group::new().add(heading(MARGIN, top + 12.0, "Force envelopes"));
    let verdict = match &scene.witness {
        None => (
            "every force f₀ + Δf over P̄ stays in its closed cone: the grasp holds".to_string(),
            "#2a7d2a",
        ),
        Some(w) => (
            format!(
                "leaves the cone: witness at contact {}, wrench vertex {}, {} fails",
                w.report.contact,
                w.report.wrench_vertex,
                match w.report.violated.as_str() {
                    "f_n >= 0" => "fⁿ ≥ 0".to_string(),
                    _ => "|fᵗ| ≤ μ fⁿ".to_string(),
                }
            ),
            OUTSIDE,
        ),
    };
    g = g.add(
        text(MARGIN + 120.0, top + 12.0, &verdict.0, FS, Anchor::Start)
            .set("fill", verdict.1)
            .set("font-weight", "bold"),
    );
    let cols = if k <= 5 { 2 } else { 3 };
    let cells = k + 1;
    let rows = cells.div_ceil(cols);
    let gap = 12.0;
    let cw = (CONTENT_W - gap * (cols as f64 - 1.0)) / cols as f64;
    let ch = cw * 0.92 + 18.0;
    let y0 = top + 22.0;
    for i in 0..k {
        let (r, c) = (i / cols, i % cols);
        let cell = Rect::new(
            MARGIN + c as f64 * (cw + gap),
            y0 + r as f64 * (ch + gap),
            cw,
            ch,
        );
        g = g.add(panel(scene, ctx, i, cell));
    }
    // The legend takes the next cell.
    let (r, c) = (k / cols, k % cols);
    let cell = Rect::new(
        MARGIN + c as f64 * (cw + gap),
        y0 + r as f64 * (ch + gap),
        cw,
        ch,
    );
    let (lg, lh) = legend_cell(scene, cell);
    g = g.add(lg);
    // When the legend is alone on the last row, that row is only as tall as the legend.
    // (`is_multiple_of` needs Rust 1.87; the workspace's rust-version is 1.80)
    #[allow(clippy::manual_is_multiple_of)]
    let last = if k % cols == 0 { lh } else { ch.max(lh) };
    (g, 22.0 + (rows - 1) as f64 * (ch + gap) + last)
}

fn legend_cell(scene: &Scene, cell: Rect) -> (Group, f64) {
    let any_mu = scene.contacts.iter().any(|c| c.mu.is_some());
    let mut items: Vec<(Swatch, String)> = Vec::new();
    if any_mu {
        items.push((
            Swatch::Fill(CONE_FILL, 1.0),
            "friction cone |fᵗ| ≤ μ fⁿ".into(),
        ));
    }
    if scene.contacts.iter().any(|c| c.mu.is_none()) {
        items.push((Swatch::Fill("#eef3ea", 1.0), "fⁿ ≥ 0 (no μ given)".into()));
    }
    items.push((Swatch::Dot(INK), "preload f₀ = fᵢ(q₀)".into()));
    items.push((Swatch::Fill(INSIDE, 0.35), "f₀ + Δf over P̄, inside".into()));
    items.push((
        Swatch::Fill(OUTSIDE, 0.55),
        "… where it leaves the cone".into(),
    ));
    items.push((Swatch::Dot("#1d3d66"), "vertices of f₀ + P̄".into()));
    items.push((Swatch::Dot(OUTSIDE), "vertex outside the cone".into()));
    if scene.witness.is_some() {
        items.push((Swatch::Ring(OUTSIDE), "the witness".into()));
    }
    if scene.wrench_is_set {
        items.push((
            Swatch::Line(GREY, 0.9, true),
            "hull over the wrench set".into(),
        ));
    }
    let (mut g, h) = legend(cell.x + 4.0, cell.y + 14.0, cell.w - 8.0, "Legend", &items);
    let mut notes = vec![
        "P̄: all force changes the bound allows,".to_string(),
        "whatever the contact stiffnesses.".to_string(),
    ];
    if scene.wrench_is_set {
        notes.push(format!(
            "Drawn for each of the {} wrench vertices;",
            scene.wrenches.len()
        ));
        notes.push("the cone test covers their hull.".into());
    }
    if !scene.preload_given {
        notes.push("No preload in the file: f₀ = 0.".into());
    }
    notes.push("Axes: components along t̂ᵢ, n̂ᵢ [N].".into());
    let mut y = cell.y + 14.0 + h + 13.0;
    for n in notes {
        g = g.add(text(cell.x + 6.0, y, &n, 7.5, Anchor::Start).set("fill", INK));
        y += 10.5;
    }
    (g, y - cell.y)
}

fn panel(scene: &Scene, ctx: &mut Ctx, i: usize, cell: Rect) -> Group {
    let c = &scene.contacts[i];
    let env = &scene.envelopes[i];
    let plot = Rect::new(cell.x + 40.0, cell.y + 24.0, cell.w - 46.0, cell.h - 54.0);
    let status = match env.worst {
        None if c.mu.is_some() => ("stays in its cone", "#2a7d2a"),
        None => ("keeps fⁿ ≥ 0 (slip not tested)", "#2a7d2a"),
        Some(Violation::Separates) => ("can separate (fⁿ < 0)", OUTSIDE),
        Some(Violation::Slips) => ("can slip (|fᵗ| > μ fⁿ)", OUTSIDE),
    };
    let mu = match &c.mu_label {
        Some(m) => format!("μ = {m}"),
        None => "μ not given".into(),
    };
    let g = Group::new()
        .add(
            text(
                plot.x,
                cell.y + 9.0,
                &format!("contact {} · {mu}", i + 1),
                FS,
                Anchor::Start,
            )
            .set("font-weight", "bold"),
        )
        .add(
            text(plot.x, cell.y + 19.0, status.0, FS, Anchor::Start)
                .set("fill", status.1)
                .set("font-weight", "bold"),
        );

    let mut b = Bounds::empty();
    b.include([0.0, 0.0]);
    b.include(env.f0);
    for s in &env.shapes {
        for p in s {
            b.include(*p);
        }
    }
    let frame = Frame::new(plot, b.padded(0.12), true);
    let big = 4.0 * ((frame.b.x1 - frame.b.x0).abs() + (frame.b.y1 - frame.b.y0).abs()).max(1.0);
    // The closed cone (or half-plane), in data coordinates.
    let cone: Vec<[f64; 2]> = match c.mu {
        Some(mu) => {
            let mu = mu.min(1e3);
            vec![[0.0, 0.0], [mu * big, big], [-mu * big, big]]
        }
        None => vec![[-big, 0.0], [big, 0.0], [big, big], [-big, big]],
    };
    let cone_page: Vec<[f64; 2]> = cone.iter().map(|p| frame.map(*p)).collect();
    let (defs, clip) = clip_rect(ctx, plot);
    let out_id = ctx.id("outside");
    // Outside the cone: the plot rectangle minus the cone, by the even-odd rule.
    let outside_pts = [
        [plot.x, plot.y],
        [plot.x + plot.w, plot.y],
        [plot.x + plot.w, plot.y + plot.h],
        [plot.x, plot.y + plot.h],
    ];
    let outside_path = Path::new()
        .set("d", {
            let mut d = path_data(&outside_pts, true);
            for (j, p) in cone_page.iter().enumerate() {
                let xy = (r2(p[0]), r2(p[1]));
                d = if j == 0 { d.move_to(xy) } else { d.line_to(xy) };
            }
            d.close()
        })
        .set("clip-rule", "evenodd");
    let defs = defs.add(ClipPath::new().set("id", out_id.clone()).add(outside_path));

    let mut inner = Group::new().set("clip-path", clip);
    let (fill, edge) = if c.mu.is_some() {
        (CONE_FILL, CONE_EDGE)
    } else {
        ("#eef3ea", "#6b8e5a")
    };
    inner = inner.add(polygon(&cone_page, fill, 1.0));
    let edge_pts: Vec<[f64; 2]> = match c.mu {
        Some(_) => vec![cone_page[1], cone_page[0], cone_page[2]],
        None => vec![cone_page[0], cone_page[1]],
    };
    inner = inner.add(polyline(&edge_pts, false, edge, 0.9));
    // Axes through the origin.
    let o = frame.map([0.0, 0.0]);
    inner = inner
        .add(line([plot.x, o[1]], [plot.x + plot.w, o[1]], GREY, 0.5))
        .add(line([o[0], plot.y], [o[0], plot.y + plot.h], GREY, 0.5));
    if scene.wrench_is_set {
        let all: Vec<[f64; 2]> = env.points.iter().map(|p| frame.map(p.at)).collect();
        let h = hull(&all);
        if h.len() >= 2 {
            inner = inner.add(polyline(&h, true, GREY, 0.9).set("stroke-dasharray", "3 2"));
        }
    }
    let shapes_in = env.shapes.iter().fold(Group::new(), |acc, s| {
        let pts: Vec<[f64; 2]> = s.iter().map(|p| frame.map(*p)).collect();
        acc.add(convex_shape(&pts, INSIDE, 0.35, 0.8))
    });
    let shapes_out = env.shapes.iter().fold(
        Group::new().set("clip-path", format!("url(#{out_id})")),
        |acc, s| {
            let pts: Vec<[f64; 2]> = s.iter().map(|p| frame.map(*p)).collect();
            acc.add(convex_shape(&pts, OUTSIDE, 0.55, 0.9))
        },
    );
    inner = inner.add(shapes_in).add(shapes_out);
    // Preload: a thin arrow from the origin.
    let f0 = frame.map(env.f0);
    if (env.f0[0].abs() + env.f0[1].abs()) > 0.0 {
        inner = inner.add(arrow(o, f0, INK, 0.7, 5.0));
    }
    for p in &env.points {
        let q = frame.map(p.at);
        inner = inner.add(match p.violation {
            None => dot(q, 1.7, "#1d3d66"),
            Some(_) => dot(q, 2.3, OUTSIDE)
                .set("stroke", "#ffffff")
                .set("stroke-width", 0.5),
        });
    }
    inner = inner.add(dot(f0, 2.6, INK));
    inner = inner.add(text(f0[0] + 5.0, f0[1] - 4.0, "f₀", FS, Anchor::Start).set("fill", INK));
    if let Some(w) = &scene.witness {
        if w.report.contact == i + 1 {
            let q = frame.map(w.at);
            let left = q[0] > plot.x + plot.w / 2.0;
            let (lx, anchor) = if left {
                (q[0] - 8.0, Anchor::End)
            } else {
                (q[0] + 8.0, Anchor::Start)
            };
            let ly = if q[1] > plot.y + plot.h / 2.0 {
                q[1] - 6.0
            } else {
                q[1] + 12.0
            };
            inner = inner.add(ring(q, 5.5, OUTSIDE, 1.5)).add(
                text(lx, ly, "witness", 7.5, anchor)
                    .set("fill", OUTSIDE)
                    .set("font-weight", "bold"),
            );
        }
    }
    let n = sub(i + 1);
    g.add(defs)
        .add(frame.axes(
            &format!("tangential fᵗ{n} [N]"),
            &format!("normal fⁿ{n} [N]"),
        ))
        .add(inner)
}
