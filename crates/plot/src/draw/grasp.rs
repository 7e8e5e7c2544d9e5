//! The grasp in the object frame: contacts xᵢ, inward normals nᵢ, tangents tᵢ, friction
//! cones, preload forces fᵢ(q₀) pushing on the object, and the external wrench (a force
//! arrow at its point of application or on its line of action, or a torque arc).

use super::*;
use crate::scene::Scene;

const PANEL_W: f64 = 300.0;
const PANEL_H: f64 = 290.0;

struct Arrow {
    from: [f64; 2],
    to: [f64; 2],
}

enum Load {
    Force { at: [f64; 2], f: [f64; 2] },
    Torque { tau: f64 },
}

fn norm(v: [f64; 2]) -> f64 {
    (v[0] * v[0] + v[1] * v[1]).sqrt()
}

fn add(a: [f64; 2], b: [f64; 2], s: f64) -> [f64; 2] {
    [a[0] + b[0] * s, a[1] + b[1] * s]
}

/// A round number ≥ x (1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10^e).
fn nice_ceil(x: f64) -> f64 {
    if x <= 0.0 || !x.is_finite() {
        return 1.0;
    }
    let e = x.log10().floor();
    let b = 10f64.powf(e);
    [1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0]
        .iter()
        .map(|m| m * b)
        .find(|v| *v >= x * (1.0 - 1e-9))
        .unwrap_or(10.0 * b)
}

pub fn draw(scene: &Scene, ctx: &mut Ctx, top: f64) -> (Group, f64) {
    let mut g = Group::new().add(heading(MARGIN, top + 12.0, "Grasp"));
    g = g.add(
        text(
            MARGIN + 50.0,
            top + 12.0,
            "contacts xᵢ with inward normals nᵢ and tangents tᵢ = (n_y, −n_x), object frame",
            FS,
            Anchor::Start,
        )
        .set("fill", INK),
    );
    let plot = Rect::new(MARGIN + 38.0, top + 24.0, PANEL_W, PANEL_H);

    // Lengths in data units.
    let mut ext = Bounds::empty();
    ext.include([0.0, 0.0]);
    for c in &scene.contacts {
        ext.include(c.p);
    }
    if let Some(a) = scene.application {
        ext.include(a);
    }
    let span = (ext.x1 - ext.x0).max(ext.y1 - ext.y0);
    let span = if span > 1e-9 { span } else { 1.0 };
    let l = 0.22 * span;

    // Force scales: length per newton, one for the preloads and one for the external
    // forces (they can differ by orders of magnitude), each a round number of N per length.
    let scale_for = |fmax: f64| -> f64 {
        if fmax > 0.0 {
            1.0 / nice_ceil(fmax / (0.9 * l))
        } else {
            1.0
        }
    };
    let pmax = scene
        .contacts
        .iter()
        .filter_map(|c| c.preload_world.map(norm))
        .fold(0.0, f64::max);
    let wmax = scene
        .wrenches
        .iter()
        .map(|w| norm(w.force))
        .fold(0.0, f64::max);
    let pscale = scale_for(pmax);
    let wscale = scale_for(wmax);

    // External loads: a single wrench at its point or on its line of action; for a set,
    // the distinct forces of its vertices at the contacts' centroid (torques in the notes).
    let centroid = {
        let k = scene.contacts.len().max(1) as f64;
        let s = scene
            .contacts
            .iter()
            .fold([0.0, 0.0], |s, c| [s[0] + c.p[0], s[1] + c.p[1]]);
        [s[0] / k, s[1] / k]
    };
    let mut loads: Vec<Load> = Vec::new();
    for w in &scene.wrenches {
        let fl = norm(w.force);
        let ld = if fl < 1e-12 {
            Load::Torque { tau: w.torque }
        } else if scene.wrench_is_set {
            Load::Force {
                at: centroid,
                f: w.force,
            }
        } else if let Some(a) = scene.application {
            Load::Force { at: a, f: w.force }
        } else {
            // On the line of action p × f = τ, nearest the contacts' centroid.
            let c = centroid;
            let cxf = c[0] * w.force[1] - c[1] * w.force[0];
            let perp = [-w.force[1] / fl, w.force[0] / fl];
            let pxf = perp[0] * w.force[1] - perp[1] * w.force[0];
            let lam = (w.torque - cxf) / pxf;
            Load::Force {
                at: add(c, perp, lam),
                f: w.force,
            }
        };
        let dup = loads.iter().any(|x| match (x, &ld) {
            (Load::Force { at: a, f }, Load::Force { at: b, f: g }) => a == b && f == g,
            (Load::Torque { tau: a }, Load::Torque { tau: b }) => a == b,
            _ => false,
        });
        if !dup {
            loads.push(ld);
        }
    }
    let torques: Vec<f64> = scene.wrenches.iter().map(|w| w.torque).collect();
    let (tmin, tmax) = (
        torques.iter().copied().fold(f64::INFINITY, f64::min),
        torques.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );

    let mut b = ext;
    for c in &scene.ghosts {
        b.include(c.p);
        b.include(add(c.p, c.n_hat, 0.4 * l));
    }
    for c in &scene.contacts {
        b.include(add(c.p, c.n_hat, l));
        b.include(add(c.p, c.t_hat, 0.7 * l));
        b.include(add(c.p, c.t_hat, -0.3 * l));
        if let Some(f) = c.preload_world {
            b.include(add(c.p, f, -pscale));
        }
    }
    let arc_r = 0.45 * l;
    for ld in &loads {
        match ld {
            Load::Force { at, f } => {
                b.include(*at);
                b.include(add(*at, *f, wscale));
            }
            Load::Torque { .. } => {
                b.include([arc_r * 1.3, arc_r * 1.3]);
                b.include([-arc_r * 1.3, -arc_r * 1.3]);
            }
        }
    }
    let frame = Frame::new(plot, b.padded(0.1), true);
    let s = frame.scale();
    let (defs, clip) = clip_rect(ctx, plot);
    let mut inner = Group::new().set("clip-path", clip);

    // Convex hull of the contacts: where the object is, roughly (its outline is not in the file).
    let pts: Vec<[f64; 2]> = scene.contacts.iter().map(|c| frame.map(c.p)).collect();
    let h = hull(&pts);
    if h.len() >= 3 {
        inner = inner.add(
            polygon(&h, "#f2f2f2", 1.0)
                .set("stroke", "#bdbdbd")
                .set("stroke-width", 0.7)
                .set("stroke-dasharray", "4 3"),
        );
    } else if h.len() == 2 {
        inner = inner.add(line(h[0], h[1], "#bdbdbd", 0.7).set("stroke-dasharray", "4 3"));
    }
    // Candidate sites not in the grasp (layout design): grey, with a short normal.
    for c in &scene.ghosts {
        let p = frame.map(c.p);
        let tip = frame.map(add(c.p, c.n_hat, 0.4 * l));
        inner = inner
            .add(line(p, tip, GREY, 0.8))
            .add(ring(p, 2.6, GREY, 0.9))
            .add(text(p[0] + 4.0, p[1] + 9.0, &c.label, 6.5, Anchor::Start).set("fill", GREY));
    }
    // Object frame origin.
    let o = frame.map([0.0, 0.0]);
    inner = inner
        .add(line([o[0] - 4.0, o[1]], [o[0] + 4.0, o[1]], GREY, 0.8))
        .add(line([o[0], o[1] - 4.0], [o[0], o[1] + 4.0], GREY, 0.8))
        .add(text(o[0] + 4.0, o[1] + 10.0, "O", 7.0, Anchor::Start).set("fill", GREY));

    // Friction cones.
    for c in &scene.contacts {
        if let Some(mu) = c.mu {
            let mu = mu.min(1e3);
            // A circular sector of half-angle atan μ about nᵢ (a triangle would look thin
            // for large μ).
            let half = mu.atan();
            let base = c.n_hat[1].atan2(c.n_hat[0]);
            let r = 0.85 * l;
            let mut wedge = vec![frame.map(c.p)];
            for j in 0..=24 {
                let a = base - half + 2.0 * half * j as f64 / 24.0;
                wedge.push(frame.map(add(c.p, [a.cos(), a.sin()], r)));
            }
            inner = inner.add(
                polygon(&wedge, CONE_FILL, 0.85)
                    .set("stroke", CONE_EDGE)
                    .set("stroke-width", 0.6)
                    .set("stroke-dasharray", "2 2"),
            );
        }
    }
    // Preload forces, drawn pushing on the object: they end at the contact.
    for (i, c) in scene.contacts.iter().enumerate() {
        if let Some(f) = c.preload_world {
            if norm(f) > 0.0 {
                let ar = Arrow {
                    from: frame.map(add(c.p, f, -pscale)),
                    to: frame.map(c.p),
                };
                inner = inner.add(arrow(ar.from, ar.to, PRELOAD, 1.6, 7.0));
                let lp = [ar.from[0], ar.from[1] - 4.0];
                inner = inner.add(
                    text(
                        lp[0],
                        lp[1],
                        &format!("f{}(q₀)", sub(i + 1)),
                        7.5,
                        Anchor::Middle,
                    )
                    .set("fill", PRELOAD),
                );
            }
        }
    }
    // Normals and tangents.
    for (i, c) in scene.contacts.iter().enumerate() {
        let p = frame.map(c.p);
        let nt = frame.map(add(c.p, c.n_hat, l));
        let tt = frame.map(add(c.p, c.t_hat, 0.7 * l));
        inner = inner.add(arrow(p, tt, TANGENT, 1.0, 5.5));
        inner = inner.add(arrow(p, nt, NORMAL, 1.3, 6.5));
        let lab = |q: [f64; 2], dir: [f64; 2]| [q[0] + dir[0] * 7.0, q[1] - dir[1] * 7.0 + 3.0];
        let ln = lab(nt, c.n_hat);
        let lt = lab(tt, c.t_hat);
        inner = inner
            .add(
                text(
                    ln[0],
                    ln[1],
                    &format!("n{}", sub(i + 1)),
                    FS,
                    Anchor::Middle,
                )
                .set("fill", NORMAL),
            )
            .add(
                text(
                    lt[0],
                    lt[1],
                    &format!("t{}", sub(i + 1)),
                    FS,
                    Anchor::Middle,
                )
                .set("fill", TANGENT),
            );
    }
    // External loads.
    for (wi, ld) in loads.iter().enumerate() {
        let faint = loads.len() > 1;
        let width = if faint { 1.0 } else { 1.8 };
        match ld {
            Load::Force { at, f } => {
                let a = frame.map(*at);
                let bpt = frame.map(add(*at, *f, wscale));
                inner = inner.add(arrow(a, bpt, WRENCH, width, 8.0));
                inner = inner.add(dot(a, 2.0, WRENCH));
                if wi == 0 {
                    let label = if faint { "W" } else { "fₑₓₜ" };
                    let d = [bpt[0] - a[0], bpt[1] - a[1]];
                    let dl = norm(d).max(1e-9);
                    let lp = [bpt[0] + d[0] / dl * 9.0, bpt[1] + d[1] / dl * 9.0 + 3.0];
                    inner = inner
                        .add(text(lp[0], lp[1], label, FS, Anchor::Middle).set("fill", WRENCH));
                }
            }
            Load::Torque { tau } => {
                let r = arc_r * s * (1.0 + 0.08 * wi as f64);
                let ccw = *tau >= 0.0;
                // From −60° to 210°, counter-clockwise for τ > 0 (page y is down).
                let n = 40;
                let (a0, a1) = (-60f64.to_radians(), 210f64.to_radians());
                let pts: Vec<[f64; 2]> = (0..=n)
                    .map(|j| {
                        let t = a0 + (a1 - a0) * j as f64 / n as f64;
                        [o[0] + r * t.cos(), o[1] - r * t.sin()]
                    })
                    .collect();
                inner = inner.add(polyline(&pts, false, WRENCH, width));
                let (tip, prev) = if ccw {
                    (pts[n], pts[n - 1])
                } else {
                    (pts[0], pts[1])
                };
                let d = [tip[0] - prev[0], tip[1] - prev[1]];
                let dl = norm(d).max(1e-9);
                let from = [tip[0] - d[0] / dl * 12.0, tip[1] - d[1] / dl * 12.0];
                inner = inner.add(arrow(from, tip, WRENCH, width, 8.0));
                if wi == 0 {
                    let label = if tmin < tmax {
                        format!("τₑₓₜ ∈ [{}, {}]", num(tmin), num(tmax))
                    } else {
                        format!("τₑₓₜ = {}", num(*tau))
                    };
                    inner = inner.add(
                        text(o[0], o[1] - r - 5.0, &label, FS, Anchor::Middle).set("fill", WRENCH),
                    );
                }
            }
        }
    }
    // Contacts on top.
    for (i, c) in scene.contacts.iter().enumerate() {
        let p = frame.map(c.p);
        inner = inner.add(dot(p, 3.0, INK));
        let lp = [p[0] - c.n_hat[0] * 11.0, p[1] + c.n_hat[1] * 11.0 + 3.0];
        inner = inner.add(
            text(
                lp[0],
                lp[1],
                &format!("x{}", sub(i + 1)),
                9.0,
                Anchor::Middle,
            )
            .set("font-weight", "bold")
            .set("fill", INK),
        );
    }
    g = g
        .add(defs)
        .add(frame.axes("x [length]", "y [length]"))
        .add(inner);

    // Legend.
    let mut items: Vec<(Swatch, String)> = vec![
        (Swatch::Dot(INK), "contact point xᵢ".into()),
        (Swatch::Arrow(NORMAL), "inward normal nᵢ (direction)".into()),
        (Swatch::Arrow(TANGENT), "tangent tᵢ".into()),
    ];
    if scene.contacts.iter().any(|c| c.mu.is_some()) {
        items.push((
            Swatch::Fill(CONE_FILL, 1.0),
            "friction cone |fᵗ| ≤ μ fⁿ".into(),
        ));
    }
    if scene.preload_given {
        items.push((
            Swatch::Arrow(PRELOAD),
            "preload fᵢ(q₀), acting at xᵢ".into(),
        ));
    }
    if scene.wrenches.iter().any(|w| norm(w.force) > 1e-12) {
        items.push((
            Swatch::Arrow(WRENCH),
            if scene.wrench_is_set {
                "external forces (vertices of W)".into()
            } else if scene.application.is_some() {
                "external force fₑₓₜ at its point".into()
            } else {
                "external force on its line of action".into()
            },
        ));
    }
    if scene.wrenches.iter().any(|w| norm(w.force) <= 1e-12) {
        items.push((
            Swatch::Line(WRENCH, 1.5, false),
            "external torque τₑₓₜ".into(),
        ));
    }
    items.push((
        Swatch::Line("#bdbdbd", 0.9, true),
        "hull of the contacts".into(),
    ));
    let lx = plot.x + plot.w + 14.0;
    let lw = PAGE_W - MARGIN - lx;
    let (lg, lh) = legend(lx, plot.y, lw, "Legend", &items);
    g = g.add(lg);
    let mut ny = plot.y + lh + 14.0;
    let mut notes: Vec<String> = Vec::new();
    if pmax > 0.0 {
        notes.push(format!(
            "preload arrows: 1 length = {} N",
            num(1.0 / pscale)
        ));
    }
    if wmax > 0.0 {
        notes.push(format!(
            "external force arrows: 1 length = {} N",
            num(1.0 / wscale)
        ));
    }
    let mus: Vec<Option<String>> = scene.contacts.iter().map(|c| c.mu_label.clone()).collect();
    if mus.iter().all(|m| *m == mus[0]) {
        notes.push(match &mus[0] {
            Some(m) => format!("μ = {m} at every contact"),
            None => "no friction coefficient μ given".into(),
        });
    } else {
        for (i, m) in mus.iter().enumerate().take(8) {
            let m = m.clone().unwrap_or_else(|| "not given".into());
            notes.push(format!("μ{} = {m}", sub(i + 1)));
        }
        if mus.len() > 8 {
            notes.push("…".into());
        }
    }
    if !scene.preload_given {
        notes.push("no preload in the file".into());
    }
    if scene.wrench_is_set {
        notes.push(format!("W: {} vertices", scene.wrenches.len()));
        if wmax > 0.0 {
            notes.push("forces of W drawn at the contacts' centroid".into());
            notes.push(format!("τ about O ∈ [{}, {}]", num(tmin), num(tmax)));
        }
    } else {
        notes.push(format!("w = {}", scene.wrenches[0].label));
    }
    for n in notes {
        g = g.add(text(lx + 2.0, ny, &n, 7.5, Anchor::Start).set("fill", INK));
        ny += 11.0;
    }
    (g, PANEL_H + 24.0 + 26.0)
}

/// Subscript digits: 12 → ₁₂.
pub fn sub(i: usize) -> String {
    i.to_string()
        .chars()
        .map(|c| char::from_u32(0x2080 + c.to_digit(10).unwrap_or(0)).unwrap_or(c))
        .collect()
}
