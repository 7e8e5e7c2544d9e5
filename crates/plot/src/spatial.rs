//! Pictures of a three-dimensional grasp (docs/spatial.md "Pictures"): an isometric view of
//! the grasp, the grasp seen along the three axes (both drawn by [`views`], one scene with
//! the projection as parameter), and per frictional contact its force envelope in the
//! tangent plane.
//!
//! The exact part: the vertices of P̄ — the distinct basic solutions of Ḡ y = −w
//! (`polybound_geometry::basic_solutions`) at every vertex w of the wrench set — plus the
//! preload f₀ when the file gives one, all in the file's field. Only then are values turned
//! into `f64` for drawing: the envelope of contact i is the convex hull of the tangential
//! parts (α_u|u|, α_v|v|) of f₀ + y over those vertices (in Newtons along the unit vectors
//! û, v̂), drawn with the reference circle of radius μ·min fₙ (fₙ = α_n|n| at the same
//! vertices): a hull inside that circle is inside the friction cone at every point of P̄,
//! because fₙ ≥ min fₙ everywhere on the convex P̄. The picture decides nothing; the
//! sign-off (`check`) does.
//!
//! Cost: per wrench vertex C(a, r) small solves (a active columns, r = rank Ḡ ≤ 6), then
//! sorting the V distinct points (O(V log V · 3k) exact comparisons); drawing is O(k·V).

use crate::draw::{
    clip_rect, convex_shape, dot, heading, hull, legend, line, num, r2, text, wrap, Anchor, Bounds,
    Ctx, Frame, Rect, Swatch, CONE_EDGE, CONE_FILL, CONTENT_W, FONT, FS, GREY, INK, INSIDE, MARGIN,
    PAGE_W, PRELOAD,
};
use crate::scene::to_f64;
use crate::{PlotError, View};
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::{basic_solutions, GraspMatrix, SpatialContact};
use polybound_model::spatial::{Grasp3, WrenchSet6};
use svg::node::element::{Circle, Description, Group, Title};
use svg::Document;

mod views;

/// What to draw for a 3-D file.
#[derive(Clone, Debug, Default)]
pub struct PlotOptions3 {
    /// `Grasp`, `Axes` and/or `Envelopes`, in sheet order; empty: all three
    /// ([`View::SPATIAL`]). (`Nu` is planar only.)
    pub views: Vec<View>,
    /// Shown in the title: usually the file name.
    pub source: String,
    /// The file's `"at"`, when the wrench was given as `"force"` + `"at"`: the force arrow
    /// starts there (otherwise at the point of its line of action nearest the origin).
    pub application_point: Option<[Quadratic; 3]>,
    /// 1-based vertex of the wrench set whose force the grasp view draws (default 1).
    pub wrench_vertex: Option<usize>,
    /// Candidate sites not in the grasp, drawn in the grasp and axes views (layout design).
    pub candidates: Vec<crate::Candidate>,
}

/// A drawn 3-D figure and what it shows.
#[derive(Clone, Debug)]
pub struct Figure3 {
    pub svg: String,
    pub views: Vec<View>,
    /// 1-based contacts that got an envelope (every frictional contact), in order.
    pub envelopes: Vec<usize>,
    /// 1-based frictionless contacts (normal force only: no envelope).
    pub frictionless: Vec<usize>,
    pub rank: usize,
    pub wrench_vertices: usize,
    /// Distinct vertices of P̄ over the whole wrench set.
    pub vertices: usize,
}

/// One contact, for drawing.
struct Contact3S {
    position: [f64; 3],
    /// Unit vectors n̂, û, v̂.
    normal: [f64; 3],
    u: [f64; 3],
    v: [f64; 3],
    frictionless: bool,
    mu: Option<(f64, String)>,
    /// Per vertex of P̄: (force along û, along v̂, along n̂) of f₀ + y.
    forces: Vec<[f64; 3]>,
    /// (along û, v̂, n̂) of f₀, when the file gives a preload.
    preload: Option<[f64; 3]>,
}

struct Scene3 {
    title: String,
    source: String,
    field: String,
    rank: usize,
    contacts: Vec<Contact3S>,
    /// Every distinct wrench vertex, as f64.
    wrenches: Vec<[f64; 6]>,
    wrench_is_set: bool,
    application: Option<[f64; 3]>,
    wrench_vertex: usize,
    vertices: usize,
    ghosts: Vec<crate::Ghost<3>>,
}

/// Computes (exactly) and draws a 3-D grasp.
pub fn figure3(g: &Grasp3<Quadratic>, opts: &PlotOptions3) -> Result<Figure3, PlotError> {
    let scene = match g.radicand {
        None => {
            let q = g
                .convert::<Rational>()
                .ok_or_else(|| PlotError::at("", "a value outside Q in a file without sqrt"))?;
            build::<Rational>(&q, g, opts)?
        }
        Some(_) => build::<Quadratic>(g, g, opts)?,
    };
    let mut views = Vec::new();
    for &v in &opts.views {
        if v == View::Nu {
            return Err(PlotError::at(
                "view",
                "the ν view is drawn for planar grasps only; a 3-D file has views grasp, axes and envelopes",
            ));
        }
        if !views.contains(&v) {
            views.push(v);
        }
    }
    if views.is_empty() {
        views = View::SPATIAL.to_vec();
    }
    let svg = sheet(&scene, &views);
    let pick = |f: bool| {
        scene
            .contacts
            .iter()
            .enumerate()
            .filter(|(_, c)| c.frictionless == f)
            .map(|(i, _)| i + 1)
            .collect::<Vec<_>>()
    };
    Ok(Figure3 {
        svg,
        views,
        envelopes: pick(false),
        frictionless: pick(true),
        rank: scene.rank,
        wrench_vertices: scene.wrenches.len(),
        vertices: scene.vertices,
    })
}

/// The file field a wrench vertex comes from, for the balance error.
fn wrench_field(g: &Grasp3<Quadratic>, i: usize) -> String {
    match &g.wrench {
        WrenchSet6::Single(_) => "wrench".into(),
        WrenchSet6::Hull(list) => {
            let vs = g.wrench.vertices();
            let j = list.iter().position(|x| *x == vs[i]).unwrap_or(i);
            format!("wrenches[{j}]")
        }
        WrenchSet6::Box { .. } => "wrench_box".into(),
    }
}

fn unit(v: [f64; 3]) -> [f64; 3] {
    let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    if n > 0.0 {
        v.map(|x| x / n)
    } else {
        v
    }
}

fn norm<F: OrderedField>(v: &[F; 3]) -> f64 {
    v.iter().map(|x| to_f64(x).powi(2)).sum::<f64>().sqrt()
}

/// The exact part: P̄'s vertices (and f₀) per contact; then f64.
fn build<F: OrderedField>(
    g: &Grasp3<F>,
    original: &Grasp3<Quadratic>,
    opts: &PlotOptions3,
) -> Result<Scene3, PlotError> {
    let engine: Vec<SpatialContact<F>> = g
        .contacts
        .iter()
        .map(|c| SpatialContact {
            position: c.position.clone(),
            normal: c.normal.clone(),
            tangents: c.tangents.clone(),
            frictionless: c.frictionless,
        })
        .collect();
    let m = GraspMatrix::spatial(&engine);
    let rank = m.rank();
    let wrenches = g.wrench.vertices();
    let mut points: Vec<Vec<F>> = Vec::new();
    for (i, w) in wrenches.iter().enumerate() {
        if !m.balances(w) {
            return Err(PlotError::at(
                wrench_field(original, i),
                format!(
                    "the contacts cannot balance this wrench (rank of the grasp matrix is {rank}, and the wrench is not in its range)"
                ),
            ));
        }
        points.extend(basic_solutions(&m, w).into_iter().map(|s| s.y));
    }
    points.sort();
    points.dedup();
    let wrench_vertex = opts.wrench_vertex.unwrap_or(1);
    if wrench_vertex == 0 || wrench_vertex > wrenches.len() {
        return Err(PlotError::at(
            "wrench_vertex",
            format!(
                "the wrench set has {} vertices; --wrench-vertex {wrench_vertex} is not one of them",
                wrenches.len()
            ),
        ));
    }
    let contacts = g
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let lengths = [norm(&c.tangents[0]), norm(&c.tangents[1]), norm(&c.normal)];
            let f0 = g.preload.as_ref().map(|p| &p[i]);
            let force = |y: Option<&[F]>| -> [f64; 3] {
                std::array::from_fn(|j| {
                    let mut a = f0.map(|p| p[j].clone()).unwrap_or_else(F::zero);
                    if let Some(y) = y {
                        a = a + &y[3 * i + j];
                    }
                    to_f64(&a) * lengths[j]
                })
            };
            Contact3S {
                position: c.position.clone().map(|x| to_f64(&x)),
                normal: unit(c.normal.clone().map(|x| to_f64(&x))),
                u: unit(c.tangents[0].clone().map(|x| to_f64(&x))),
                v: unit(c.tangents[1].clone().map(|x| to_f64(&x))),
                frictionless: c.frictionless,
                mu: g.mu(i).map(|m| (to_f64(m), m.exact_string())),
                forces: points.iter().map(|y| force(Some(y))).collect(),
                preload: f0.map(|_| force(None)),
            }
        })
        .collect();
    Ok(Scene3 {
        title: g
            .name
            .clone()
            .unwrap_or_else(|| format!("3-D grasp {}", opts.source)),
        source: opts.source.clone(),
        field: g.field_name(),
        rank,
        contacts,
        wrenches: wrenches
            .iter()
            .map(|w| w.clone().map(|x| to_f64(&x)))
            .collect(),
        wrench_is_set: !matches!(g.wrench, WrenchSet6::Single(_)),
        application: opts
            .application_point
            .as_ref()
            .map(|p| p.clone().map(|x| to_f64(&x))),
        wrench_vertex: wrench_vertex - 1,
        vertices: points.len(),
        ghosts: crate::ghosts(&opts.candidates),
    })
}

/// a + s·b.
fn add(a: [f64; 3], b: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]
}

fn sheet(scene: &Scene3, views: &[View]) -> String {
    let mut ctx = Ctx::default();
    let mut body = Group::new();
    let mut y = MARGIN;
    for l in wrap(&scene.title, 13.0 * 1.1, CONTENT_W) {
        body = body.add(text(MARGIN, y + 12.0, &l, 13.0, Anchor::Start).set("font-weight", "bold"));
        y += 16.0;
    }
    y += 12.0;
    let k = scene.contacts.len();
    let fl = scene.contacts.iter().filter(|c| c.frictionless).count();
    let wrench = if scene.wrench_is_set {
        format!("wrench set with {} vertices", scene.wrenches.len())
    } else {
        let w = scene.wrenches[0];
        format!(
            "wrench w = ({})",
            w.iter().map(|x| num(*x)).collect::<Vec<_>>().join(", ")
        )
    };
    let info = format!(
        "{} · 3-D · k = {k} contacts ({} frictional, {fl} frictionless) · field {} · rank Ḡ = {} · {} · P̄ has {} vertices",
        scene.source,
        k - fl,
        scene.field.replace("sqrt(", "√").replace("))", ")"),
        scene.rank,
        wrench,
        scene.vertices
    );
    for l in wrap(&info, FS, CONTENT_W) {
        body = body.add(text(MARGIN, y, &l, FS, Anchor::Start).set("fill", INK));
        y += 12.0;
    }
    body = body.add(
        text(
            MARGIN,
            y,
            "polybound plot · exact P̄ vertices, drawn rounded · forces in N along the unit vectors ûᵢ, v̂ᵢ, n̂ᵢ (α·|uᵢ|, α·|vᵢ|, α·|nᵢ|)",
            7.0,
            Anchor::Start,
        )
        .set("fill", GREY),
    );
    y += 16.0;
    for &v in views {
        let (g, h) = match v {
            View::Grasp => views::grasp_view(scene, y),
            View::Axes => views::axes_view(scene, y),
            View::Envelopes => envelopes_view(scene, &mut ctx, y),
            // refused by `figure3`
            View::Nu => continue,
        };
        body = body.add(g.set("id", format!("view-{}", v.name())));
        y += h + 18.0;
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
            "{} — 3-D views: {}",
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

/// One panel per frictional contact: the hull of the tangential forces of f₀ + y over P̄'s
/// vertices, those vertices, f₀, and the reference circle μ·min fₙ.
fn envelopes_view(scene: &Scene3, ctx: &mut Ctx, y0: f64) -> (Group, f64) {
    let mut g = Group::new().add(heading(
        MARGIN,
        y0 + 12.0,
        "Envelopes in the tangent planes (f₀ + y over the vertices of P̄)",
    ));
    let mut y = y0 + 22.0;
    let cols = 2usize;
    let gap = 22.0;
    let left_pad = 34.0;
    let side = (CONTENT_W - left_pad - (cols as f64 - 1.0) * gap) / cols as f64 - 4.0;
    let cell_h = side + 58.0;
    let frictional: Vec<usize> = (0..scene.contacts.len())
        .filter(|&i| !scene.contacts[i].frictionless)
        .collect();
    for (n, &i) in frictional.iter().enumerate() {
        let (row, col) = (n / cols, n % cols);
        let x = MARGIN + left_pad + col as f64 * (side + gap + 4.0);
        let top = y + row as f64 * cell_h;
        g = g.add(envelope_panel(
            scene,
            i,
            ctx,
            Rect::new(x, top + 24.0, side, side),
        ));
    }
    let rows = frictional.len().div_ceil(cols);
    y += rows as f64 * cell_h;
    // legend below the grid
    let items = vec![
        (
            Swatch::Fill(INSIDE, 0.25),
            "hull of (f·ûᵢ, f·v̂ᵢ) over P̄".to_string(),
        ),
        (Swatch::Dot(INSIDE), "a vertex of P̄ (f₀ + y)".to_string()),
        (
            Swatch::Line(CONE_EDGE, 1.0, true),
            "circle μ·min fₙ: inside it, inside the cone".to_string(),
        ),
    ];
    let mut items = items;
    if scene.contacts.iter().any(|c| c.preload.is_some()) {
        items.insert(2, (Swatch::Dot(PRELOAD), "preload f₀".to_string()));
    }
    let (lg, lh) = legend(MARGIN, y, 230.0, "Envelopes", &items);
    g = g.add(lg);
    y += lh + 6.0;
    let fl: Vec<String> = scene
        .contacts
        .iter()
        .enumerate()
        .filter(|(_, c)| c.frictionless)
        .map(|(i, c)| {
            let (lo, hi) = normal_range(c);
            format!("{} (fₙ ∈ [{}, {}])", i + 1, num(lo), num(hi))
        })
        .collect();
    if !fl.is_empty() {
        for l in wrap(
            &format!(
                "frictionless contacts, normal force only (no envelope): {}",
                fl.join(", ")
            ),
            7.5,
            CONTENT_W,
        ) {
            g = g.add(text(MARGIN, y + 8.0, &l, 7.5, Anchor::Start).set("fill", GREY));
            y += 11.0;
        }
    }
    (g, y - y0)
}

fn normal_range(c: &Contact3S) -> (f64, f64) {
    c.forces
        .iter()
        .map(|f| f[2])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| {
            (lo.min(x), hi.max(x))
        })
}

fn envelope_panel(scene: &Scene3, i: usize, ctx: &mut Ctx, r: Rect) -> Group {
    let c = &scene.contacts[i];
    let (fmin, fmax) = normal_range(c);
    let radius = match &c.mu {
        Some((mu, _)) if fmin > 0.0 => Some(mu * fmin),
        _ => None,
    };
    let pts: Vec<[f64; 2]> = c.forces.iter().map(|f| [f[0], f[1]]).collect();
    let mut b = Bounds::empty();
    b.include([0.0, 0.0]);
    for p in &pts {
        b.include(*p);
    }
    if let Some(rad) = radius {
        b.include([-rad, -rad]);
        b.include([rad, rad]);
    }
    if let Some(p) = c.preload {
        b.include([p[0], p[1]]);
    }
    let frame = Frame::new(r, b.padded(0.1), true);
    let k = i + 1;
    let mut g = Group::new()
        .set("id", format!("envelope-{k}"))
        .set("class", "envelope");
    let mu_text = match &c.mu {
        Some((_, s)) => format!("μ = {s}"),
        None => "no μ given".to_string(),
    };
    g = g.add(
        text(r.x, r.y - 16.0, &format!("contact {k}"), FS, Anchor::Start)
            .set("font-weight", "bold"),
    );
    g = g.add(
        text(
            r.x,
            r.y - 6.0,
            &format!("{mu_text} · fₙ ∈ [{}, {}]", num(fmin), num(fmax)),
            7.0,
            Anchor::Start,
        )
        .set("fill", INK),
    );
    g = g.add(frame.axes(&format!("force along û{k} (N)"), &format!("along v̂{k}")));
    let (defs, clip) = clip_rect(ctx, r);
    let mut inner = Group::new().set("clip-path", clip);
    let o = frame.map([0.0, 0.0]);
    inner = inner
        .add(line([r.x, o[1]], [r.x + r.w, o[1]], GREY, 0.5))
        .add(line([o[0], r.y], [o[0], r.y + r.h], GREY, 0.5));
    if let Some(rad) = radius {
        inner = inner.add(
            Circle::new()
                .set("cx", r2(o[0]))
                .set("cy", r2(o[1]))
                .set("r", r2(rad * frame.scale()))
                .set("fill", CONE_FILL)
                .set("fill-opacity", 0.5)
                .set("stroke", CONE_EDGE)
                .set("stroke-width", 1.0)
                .set("stroke-dasharray", "4 2")
                .set("class", "friction-circle"),
        );
    }
    let page: Vec<[f64; 2]> = pts.iter().map(|p| frame.map(*p)).collect();
    inner = inner.add(convex_shape(&page, INSIDE, 0.25, 1.2).set("class", "hull"));
    for p in hull(&page) {
        inner = inner.add(dot(p, 1.8, INSIDE));
    }
    if let Some(p) = c.preload {
        inner = inner.add(dot(frame.map([p[0], p[1]]), 2.4, PRELOAD));
    }
    g = g.add(defs).add(inner);
    let circle_label = match (radius, &c.mu) {
        (Some(rad), _) => format!("circle μ·min fₙ = {}", num(rad)),
        (None, Some(_)) => format!("min fₙ = {} ≤ 0: no circle", num(fmin)),
        (None, None) => "no μ: no circle".to_string(),
    };
    g.add(text(r.x + r.w - 3.0, r.y + 10.0, &circle_label, 6.5, Anchor::End).set("fill", CONE_EDGE))
}
