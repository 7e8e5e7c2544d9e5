//! The grasp of a 3-D file seen in a projection. The isometric view (`grasp`) and the three
//! orthographic views along the axes (`axes`) draw one scene, built by [`draw_scene`] with the
//! projection as its parameter: the box spanned by the contact points (dashed), the axes at
//! the origin, per contact its point (a ring when frictionless), unit normal n̂ and unit frame
//! û, v̂, and the external force, labelled 1..k.
//!
//! Every projection is right-handed and seen from the positive side: the isometric view from
//! (1, 1, 1), the orthographic ones from +z (top: x right, y up), +y (front: −x right, z up)
//! and +x (side: y right, z up), so a picture is never a mirror image. A vector seen end-on
//! (the view axis, a force along it) is drawn as ⊙ (toward the viewer) or ⊗ (away); contacts
//! that project to one point have their labels stacked below it, nearest first, and the
//! panel names them.

use super::{add, Scene3};
use crate::draw::{
    arrow, dot, end_on, heading, legend, line, r2, ring, text, text_width, wrap, Anchor, Bounds,
    Frame, Rect, Swatch, CONTENT_W, FS, GREY, INK, LIGHT, MARGIN, NORMAL, TANGENT, WRENCH,
};
use svg::node::element::Group;

/// How a view maps the object frame onto the drawing plane (right, up).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Projection {
    /// Seen from (1, 1, 1), z up: x goes down-left, y down-right.
    Isometric,
    /// The x-y plane seen along −z: x right, y up.
    Top,
    /// The x-z plane seen along −y: x left, z up.
    Front,
    /// The y-z plane seen along −x: y right, z up.
    Side,
}

/// A signed coordinate axis: (0, 1, 2 for x, y, z; +1 or −1).
type Axis = (usize, f64);

const AXIS_NAMES: [&str; 3] = ["x", "y", "z"];

impl Projection {
    /// The panels of the `axes` view, left to right.
    pub(super) const AXES: [Projection; 3] = [Projection::Top, Projection::Front, Projection::Side];

    /// For an orthographic projection: the axes pointing right and up on the page, and the
    /// axis pointing toward the viewer (right × up).
    pub(super) fn frame(self) -> Option<[Axis; 3]> {
        match self {
            Projection::Isometric => None,
            Projection::Top => Some([(0, 1.0), (1, 1.0), (2, 1.0)]),
            Projection::Front => Some([(0, -1.0), (2, 1.0), (1, 1.0)]),
            Projection::Side => Some([(1, 1.0), (2, 1.0), (0, 1.0)]),
        }
    }

    /// Drawing-plane coordinates (right, up) of a point of the object frame.
    pub(super) fn apply(self, p: [f64; 3]) -> [f64; 2] {
        match self.frame() {
            None => iso(p),
            Some([(r, sr), (u, su), _]) => [sr * p[r], su * p[u]],
        }
    }

    /// How far `p` lies toward the viewer (along the unit direction to the eye).
    pub(super) fn depth(self, p: [f64; 3]) -> f64 {
        match self.frame() {
            None => (p[0] + p[1] + p[2]) / 3f64.sqrt(),
            Some([_, _, (e, s)]) => s * p[e],
        }
    }

    pub(super) fn name(self) -> &'static str {
        match self {
            Projection::Isometric => "isometric",
            Projection::Top => "top",
            Projection::Front => "front",
            Projection::Side => "side",
        }
    }

    /// "x-y", "x-z", "y-z" (orthographic only).
    fn plane(self) -> String {
        match self.frame() {
            None => String::new(),
            Some([_, _, (e, _)]) => {
                let rest: Vec<&str> = (0..3).filter(|&a| a != e).map(|a| AXIS_NAMES[a]).collect();
                rest.join("-")
            }
        }
    }

    /// "seen along −z · x →, y ↑" (orthographic only).
    fn directions(self) -> String {
        match self.frame() {
            None => String::new(),
            Some([(r, sr), (u, _), (e, _)]) => format!(
                "seen along −{} · {} {}, {} ↑",
                AXIS_NAMES[e],
                AXIS_NAMES[r],
                if sr > 0.0 { "→" } else { "←" },
                AXIS_NAMES[u]
            ),
        }
    }
}

/// Isometric projection, z up: seen from (1, 1, 1); x goes down-left, y down-right.
pub(super) fn iso(p: [f64; 3]) -> [f64; 2] {
    let s2 = std::f64::consts::SQRT_2;
    let s6 = 6f64.sqrt();
    [(p[1] - p[0]) / s2, (2.0 * p[2] - p[0] - p[1]) / s6]
}

fn signed_axis(a: Axis) -> String {
    let sign = if a.1 < 0.0 { "-" } else { "" };
    format!("{sign}{}", AXIS_NAMES[a.0])
}

/// What every projection of the grasp shares, in the object frame.
struct Layout {
    /// The box spanned by the contact points.
    corners: Vec<[f64; 3]>,
    /// Length of a normal arrow (the frame's arrows are 0.7 of it, the axes 0.6).
    len: f64,
    /// The external force: its head, tail, and the force itself.
    at: [f64; 3],
    tail: [f64; 3],
    force: [f64; 3],
    fnorm: f64,
}

fn layout(scene: &Scene3) -> Layout {
    // size of the arrows: a quarter of the contacts' spread
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let sites = scene.contacts.iter().map(|c| c.position);
    for p in sites.chain(scene.ghosts.iter().map(|c| c.p)) {
        for a in 0..3 {
            lo[a] = lo[a].min(p[a]);
            hi[a] = hi[a].max(p[a]);
        }
    }
    let spread = (0..3).map(|a| hi[a] - lo[a]).fold(0.0, f64::max);
    let len = if spread > 1e-12 { spread * 0.3 } else { 1.0 };
    let w = scene.wrenches[scene.wrench_vertex];
    let f = [w[0], w[1], w[2]];
    let fnorm = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    // where the force acts: the file's point, else the point of its line of action nearest
    // the origin, (f × τ)/|f|² (exact when τ ⟂ f, i.e. for any force at a point)
    let at = scene.application.unwrap_or_else(|| {
        if fnorm > 0.0 {
            let t = [w[3], w[4], w[5]];
            let c = [
                f[1] * t[2] - f[2] * t[1],
                f[2] * t[0] - f[0] * t[2],
                f[0] * t[1] - f[1] * t[0],
            ];
            c.map(|x| x / (fnorm * fnorm))
        } else {
            [0.0; 3]
        }
    });
    let fhat = if fnorm > 0.0 { f.map(|x| x / fnorm) } else { f };
    Layout {
        corners: (0..8)
            .map(|i| std::array::from_fn(|a| if i >> a & 1 == 1 { hi[a] } else { lo[a] }))
            .collect(),
        len,
        at,
        tail: add(at, fhat, -1.3 * len),
        force: f,
        fnorm,
    }
}

/// The drawing-plane bounds of everything [`draw_scene`] draws.
fn extent(scene: &Scene3, lay: &Layout, proj: Projection) -> Bounds {
    let len = lay.len;
    let mut b = Bounds::empty();
    for p in &lay.corners {
        b.include(proj.apply(*p));
    }
    for c in &scene.contacts {
        b.include(proj.apply(add(c.position, c.normal, len)));
        b.include(proj.apply(add(c.position, c.normal, -0.2 * len)));
        b.include(proj.apply(add(c.position, c.u, 0.7 * len)));
        b.include(proj.apply(add(c.position, c.v, 0.7 * len)));
    }
    for c in &scene.ghosts {
        b.include(proj.apply(add(c.p, c.n_hat, 0.4 * len)));
    }
    b.include(proj.apply(lay.at));
    b.include(proj.apply(lay.tail));
    for e in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]] {
        b.include(proj.apply(add([0.0; 3], e, 0.6 * len)));
    }
    b
}

/// Page distance below which a projected vector counts as seen end-on, and below which two
/// contacts count as drawn at one point.
const END_ON: f64 = 0.5;
const SAME_PLACE: f64 = 3.0;

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

/// Text boxes already on a panel, so that a new label can move clear of them.
#[derive(Default)]
struct Labels {
    /// (x0, y0, x1, y1), page units.
    boxes: Vec<[f64; 4]>,
}

impl Labels {
    /// The box of `s` written at (x, y) (its baseline) with this anchor, with a point to
    /// spare on either side.
    fn extent(x: f64, y: f64, s: &str, size: f64, anchor: Anchor) -> [f64; 4] {
        let w = text_width(s, size);
        let x0 = match anchor {
            Anchor::Start => x,
            Anchor::Middle => x - w / 2.0,
            Anchor::End => x - w,
        };
        [x0 - 1.0, y - 0.8 * size, x0 + w + 1.0, y + 0.2 * size]
    }

    /// Records a label that stays where it is.
    fn fixed(&mut self, x: f64, y: f64, s: &str, size: f64, anchor: Anchor) {
        self.boxes.push(Labels::extent(x, y, s, size, anchor));
    }

    /// Where a left-anchored label wanted at (x, y) goes: moved down by `step` until it
    /// overlaps no label already placed (at most 8 steps).
    fn place(&mut self, x: f64, y: f64, s: &str, size: f64, step: f64) -> [f64; 2] {
        let overlaps =
            |b: &[f64; 4], q: &[f64; 4]| b[0] < q[2] && q[0] < b[2] && b[1] < q[3] && q[1] < b[3];
        let mut y = y;
        for _ in 0..8 {
            let b = Labels::extent(x, y, s, size, Anchor::Start);
            if !self.boxes.iter().any(|q| overlaps(&b, q)) {
                break;
            }
            y += step;
        }
        self.fixed(x, y, s, size, Anchor::Start);
        [x, y]
    }
}

/// The scene in one projection, drawn into `frame` (the panel's rectangle and data box) and
/// added to `g`: the panel outline, the box spanned by the contacts (dashed), the axes at
/// the origin, each contact (group `{prefix}contact-i`) and the force (`{prefix}force`).
/// Returns `g` and the sets (two or more, each nearest first) of contacts drawn at one point.
fn draw_scene(
    scene: &Scene3,
    lay: &Layout,
    proj: Projection,
    frame: &Frame,
    prefix: &str,
    mut g: Group,
) -> (Group, Vec<Vec<usize>>) {
    let len = lay.len;
    let map = |p: [f64; 3]| frame.map(proj.apply(p));
    g = g.add(
        frame
            .r
            .element()
            .set("fill", "none")
            .set("stroke", LIGHT)
            .set("stroke-width", 0.6),
    );
    // the box spanned by the contacts: its 12 edges (corners differing in one bit)
    let mut edges = Group::new();
    for i in 0..8usize {
        for a in 0..3 {
            let j = i | 1 << a;
            if j != i {
                edges = edges.add(
                    line(map(lay.corners[i]), map(lay.corners[j]), GREY, 0.6)
                        .set("stroke-dasharray", "3 2"),
                );
            }
        }
    }
    g = g.add(edges);
    // candidate sites not in the grasp (layout design): grey, with a short normal
    for c in &scene.ghosts {
        let p = map(c.p);
        let tip = map(add(c.p, c.n_hat, 0.4 * len));
        g = g
            .add(line(p, tip, GREY, 0.7))
            .add(ring(p, 2.4, GREY, 0.8))
            .add(text(p[0] + 3.0, p[1] + 8.0, &c.label, 6.0, Anchor::Start).set("fill", GREY));
    }
    // contacts drawn at one point: grouped, nearest first; their labels stack in that order
    let points: Vec<[f64; 2]> = scene.contacts.iter().map(|c| map(c.position)).collect();
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for (i, p) in points.iter().enumerate() {
        match groups
            .iter_mut()
            .find(|grp| distance(points[grp[0]], *p) < SAME_PLACE)
        {
            Some(grp) => grp.push(i),
            None => groups.push(vec![i]),
        }
    }
    let mut rank = vec![0usize; points.len()];
    for grp in &mut groups {
        let depth = |i: &usize| proj.depth(scene.contacts[*i].position);
        grp.sort_by(|a, b| depth(b).total_cmp(&depth(a)).then(a.cmp(b)));
        for (r, &i) in grp.iter().enumerate() {
            rank[i] = r;
        }
    }
    let number_at = |i: usize| -> [f64; 2] {
        [
            points[i][0] - 4.0,
            points[i][1] + 10.0 + 9.0 * rank[i] as f64,
        ]
    };
    // the contacts' numbers stay put; the axes' and frames' labels move clear of them
    let mut labels = Labels::default();
    for i in 0..points.len() {
        let [x, y] = number_at(i);
        labels.fixed(x, y, &format!("{}", i + 1), 8.0, Anchor::End);
    }
    let origin = map([0.0; 3]);
    let mut axes = Group::new();
    for (a, name) in AXIS_NAMES.iter().enumerate() {
        let mut e = [0.0; 3];
        e[a] = 1.0;
        let tip = map(add([0.0; 3], e, 0.6 * len));
        let (mark, want) = if distance(origin, tip) < END_ON {
            (
                end_on(origin, 2.2, GREY, 0.6, proj.depth(e) > 0.0),
                [origin[0] + 6.5, origin[1] - 5.0],
            )
        } else {
            (
                arrow(origin, tip, GREY, 0.7, 4.0),
                [tip[0] + 3.0, tip[1] - 2.0],
            )
        };
        let at = labels.place(want[0], want[1], name, 7.0, 7.0);
        axes = axes
            .add(mark)
            .add(text(at[0], at[1], name, 7.0, Anchor::Start).set("fill", GREY));
    }
    g = g.add(axes);
    // a force seen end-on goes under the contacts (it is often at one of them)
    let force_mark = (lay.fnorm > 0.0).then(|| {
        let (tail, head) = (map(lay.tail), map(lay.at));
        if distance(tail, head) < END_ON {
            (
                true,
                end_on(head, 5.0, WRENCH, 1.4, proj.depth(lay.force) > 0.0),
            )
        } else {
            (false, arrow(tail, head, WRENCH, 1.6, 7.0))
        }
    });
    let force_id = format!("{prefix}force");
    let mut force_last = None;
    match force_mark {
        Some((true, mark)) => g = g.add(mark.set("id", force_id)),
        Some((false, mark)) => force_last = Some(mark.set("id", force_id)),
        None => {}
    }
    for (i, c) in scene.contacts.iter().enumerate() {
        let p = points[i];
        let mut cg = Group::new().set("id", format!("{prefix}contact-{}", i + 1));
        if !c.frictionless {
            for (t, name) in [(c.u, "u"), (c.v, "v")] {
                let tip = map(add(c.position, t, 0.7 * len));
                if distance(p, tip) < END_ON {
                    continue;
                }
                let label = format!("{name}{}", i + 1);
                let at = labels.place(tip[0] + 2.0, tip[1] - 2.0, &label, 6.5, 7.5);
                cg = cg
                    .add(arrow(p, tip, TANGENT, 0.8, 4.5))
                    .add(text(at[0], at[1], &label, 6.5, Anchor::Start).set("fill", TANGENT));
            }
        }
        let tip = map(add(c.position, c.normal, len));
        if distance(p, tip) >= END_ON {
            cg = cg.add(arrow(p, tip, NORMAL, 1.3, 6.0));
        }
        cg = if c.frictionless {
            cg.add(ring(p, 3.2, INK, 1.2))
        } else {
            cg.add(dot(p, 2.6, INK))
        };
        let [x, y] = number_at(i);
        cg = cg.add(text(x, y, &format!("{}", i + 1), 8.0, Anchor::End).set("font-weight", "bold"));
        g = g.add(cg);
    }
    if let Some(force) = force_last {
        g = g.add(force);
    }
    groups.retain(|grp| grp.len() > 1);
    (g, groups)
}

/// The legend of both views; `with_end_on` adds the ⊙ / ⊗ symbols.
fn legend_items(scene: &Scene3, with_end_on: bool) -> Vec<(Swatch, String)> {
    let wlabel = if scene.wrench_is_set {
        format!("force of wrench vertex {}", scene.wrench_vertex + 1)
    } else {
        "external force f (of w)".to_string()
    };
    let mut items = vec![
        (Swatch::Dot(INK), "contact i (point)".to_string()),
        (Swatch::Ring(INK), "frictionless contact".to_string()),
        (
            Swatch::Arrow(NORMAL),
            "normal n̂ᵢ (into the object)".to_string(),
        ),
        (Swatch::Arrow(TANGENT), "tangent frame ûᵢ, v̂ᵢ".to_string()),
        (Swatch::Arrow(WRENCH), wlabel),
        (
            Swatch::Line(GREY, 0.6, true),
            "box spanned by the contacts".to_string(),
        ),
    ];
    if with_end_on {
        items.push((
            Swatch::EndOn(INK, true),
            "axis or force seen end-on, toward you".to_string(),
        ));
        items.push((
            Swatch::EndOn(INK, false),
            "axis or force seen end-on, away from you".to_string(),
        ));
    }
    items
}

/// "1, 2; 3, 4": sets of contacts drawn at one point, nearest first.
fn hidden_text(groups: &[Vec<usize>]) -> String {
    groups
        .iter()
        .map(|grp| {
            grp.iter()
                .map(|i| (i + 1).to_string())
                .collect::<Vec<_>>()
                .join(", ")
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// The isometric view: the scene seen from (1, 1, 1), z up, with its legend on the right.
pub(super) fn grasp_view(scene: &Scene3, y0: f64) -> (Group, f64) {
    let g = Group::new().add(heading(MARGIN, y0 + 12.0, "Grasp (isometric view, z up)"));
    let top = y0 + 22.0;
    let legend_w = 150.0;
    let panel = Rect::new(MARGIN, top, CONTENT_W - legend_w - 10.0, 300.0);
    let lay = layout(scene);
    let proj = Projection::Isometric;
    let frame = Frame::new(panel, extent(scene, &lay, proj).padded(0.08), true);
    let (mut g, hidden) = draw_scene(scene, &lay, proj, &frame, "", g);
    let (lg, lh) = legend(
        MARGIN + CONTENT_W - legend_w,
        top,
        legend_w,
        "Grasp",
        &legend_items(scene, false),
    );
    g = g.add(lg);
    let mut h = 22.0 + panel.h.max(lh);
    let mut notes = Vec::new();
    if lay.fnorm == 0.0 {
        notes.push("the wrench has no force part (a pure torque)".to_string());
    }
    if !hidden.is_empty() {
        notes.push(format!(
            "contacts drawn at one point (nearest first): {}",
            hidden_text(&hidden)
        ));
    }
    for (n, note) in notes.iter().enumerate() {
        let y = top + panel.h + 12.0 + 14.0 * n as f64;
        g = g.add(text(MARGIN, y, note, 7.5, Anchor::Start).set("fill", GREY));
        h += 14.0;
    }
    (g, h)
}

/// Three orthographic views side by side at one scale: the x-y plane seen along −z (top),
/// the x-z plane along −y (front) and the y-z plane along −x (side). Each panel is a group
/// `projection-NAME` whose `data-origin` (page point of the origin), `data-scale` (points
/// per unit length) and `data-right`, `data-up` (the axes pointing right and up) give its
/// transform.
pub(super) fn axes_view(scene: &Scene3, y0: f64) -> (Group, f64) {
    let mut g = Group::new().add(heading(
        MARGIN,
        y0 + 12.0,
        "Grasp along the axes (orthographic views, one scale)",
    ));
    let lay = layout(scene);
    let gap = 14.0;
    let w = (CONTENT_W - 2.0 * gap) / 3.0;
    let max_h = 220.0;
    let boxes: Vec<Bounds> = Projection::AXES
        .iter()
        .map(|&p| extent(scene, &lay, p).padded(0.08))
        .collect();
    let s = boxes
        .iter()
        .map(|b| (w / (b.x1 - b.x0)).min(max_h / (b.y1 - b.y0)))
        .fold(f64::INFINITY, f64::min);
    let h = boxes
        .iter()
        .map(|b| (b.y1 - b.y0) * s)
        .fold(0.0, f64::max)
        .max(60.0);
    let top = y0 + 22.0;
    let panel_top = top + 24.0;
    let mut below = 0.0f64;
    for (n, (&proj, b)) in Projection::AXES.iter().zip(&boxes).enumerate() {
        let x = MARGIN + n as f64 * (w + gap);
        let r = Rect::new(x, panel_top, w, h);
        let frame = Frame::with_scale(r, [(b.x0 + b.x1) / 2.0, (b.y0 + b.y1) / 2.0], s);
        let Some([right, up, _]) = proj.frame() else {
            continue;
        };
        let o = frame.map([0.0, 0.0]);
        let mut pg = Group::new()
            .set("id", format!("projection-{}", proj.name()))
            .set("class", "projection")
            .set("data-origin", format!("{} {}", r2(o[0]), r2(o[1])))
            .set("data-scale", r2(s))
            .set("data-right", signed_axis(right))
            .set("data-up", signed_axis(up));
        pg = pg
            .add(
                text(
                    x,
                    top + 8.0,
                    &format!("{}: the {} plane", proj.name(), proj.plane()),
                    FS,
                    Anchor::Start,
                )
                .set("font-weight", "bold"),
            )
            .add(text(x, top + 18.0, &proj.directions(), 7.0, Anchor::Start).set("fill", INK));
        let (mut pg, hidden) =
            draw_scene(scene, &lay, proj, &frame, &format!("{}-", proj.name()), pg);
        let mut yb = panel_top + h + 10.0;
        if !hidden.is_empty() {
            let note = format!(
                "drawn at one point (nearest first): {}",
                hidden_text(&hidden)
            );
            for l in wrap(&note, 7.0, w) {
                pg = pg.add(text(x, yb, &l, 7.0, Anchor::Start).set("fill", GREY));
                yb += 10.0;
            }
        }
        below = below.max(yb - (panel_top + h + 10.0));
        g = g.add(pg);
    }
    let ly = panel_top + h + 6.0 + below;
    let legend_w = 230.0;
    let (lg, lh) = legend(
        MARGIN,
        ly,
        legend_w,
        "Along the axes",
        &legend_items(scene, true),
    );
    g = g.add(lg);
    let about = "Each panel projects the grasp onto a coordinate plane, seen from the positive \
                 end of the third axis (so no panel is a mirror image), all three at one \
                 scale. Contacts in line along the view have their labels stacked under \
                 the point, the nearest first.";
    let mut ay = ly + 10.0;
    let ax = MARGIN + legend_w + 14.0;
    for l in wrap(about, 7.5, CONTENT_W - legend_w - 14.0) {
        g = g.add(text(ax, ay, &l, 7.5, Anchor::Start).set("fill", GREY));
        ay += 11.0;
    }
    (g, ly + lh.max(ay - ly) - y0)
}

#[cfg(test)]
mod tests;
