//! `polybound plot` on three-dimensional files (docs/spatial.md "Pictures"): a valid SVG
//! (usvg parses it) with one envelope per frictional contact, the axes view (each contact
//! where the panel's projection puts it, rings for frictionless contacts, stacked labels for
//! contacts in line), PNG output, the `--json` summary, and bad input — each exits 2 with
//! one message naming the file and field.
//!
//! Why one file: the tests share the SVG parsing and geometry helpers that read positions
//! back out of the picture; a split would move those into tests/support for one user.

use crate::support;

use serde_json::Value;
use std::path::PathBuf;
use support::{polybound, scratch_dir, stderr};

/// `name` in this test process's scratch directory.
fn tmp(name: &str) -> PathBuf {
    scratch_dir("spatial-plot").join(name)
}

/// Runs `plot FILE -o OUT --json` and returns the SVG and the summary.
fn plot_svg(file: &str, out_name: &str) -> (String, Value) {
    let out = tmp(out_name);
    let o = polybound(&["plot", file, "-o", out.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: Value = serde_json::from_slice(&o.stdout).expect("JSON summary");
    (std::fs::read_to_string(&out).unwrap(), summary)
}

fn count(svg: &str, needle: &str) -> usize {
    svg.matches(needle).count()
}

fn assert_valid_svg(svg: &str) {
    assert!(svg.starts_with("<svg"), "{}", &svg[..svg.len().min(80)]);
    let png = polybound_plot::svg_to_png(svg, 20.0).expect("usvg parses the SVG");
    assert!(polybound_plot::decode_png(&png).is_some());
}

#[test]
fn box4_has_one_envelope_per_contact() {
    let (svg, v) = plot_svg("fixtures3d/box4.json", "box4.svg");
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 4);
    for i in 1..=4 {
        assert!(
            svg.contains(&format!("id=\"envelope-{i}\"")),
            "envelope {i}"
        );
        assert!(svg.contains(&format!("id=\"contact-{i}\"")), "contact {i}");
    }
    // μ = 1/2 is given and the weight presses every contact somewhere on P̄, so each panel
    // either draws its circle or says why not
    assert_eq!(
        count(&svg, "class=\"friction-circle\"") + count(&svg, "≤ 0: no circle"),
        4
    );
    assert!(svg.contains("id=\"force\""), "the weight's arrow");
    // the default sheet of a 3-D file: grasp, axes, envelopes, in that order
    let at = |id: &str| svg.find(&format!("id=\"view-{id}\"")).expect(id);
    assert!(at("grasp") < at("axes") && at("axes") < at("envelopes"));
    assert_eq!(
        v["views"],
        serde_json::json!(["grasp", "axes", "envelopes"])
    );
    assert_eq!(v["dimension"], 3);
    assert_eq!(v["engine"], "exact");
    assert_eq!(v["contacts"], 4);
    assert_eq!(v["envelopes"], serde_json::json!([1, 2, 3, 4]));
    assert_eq!(v["rank"], 6);
    assert_eq!(v["wrench_vertices"], 1);
    assert!(v["vertices"].as_u64().unwrap() >= 1);
}

#[test]
fn frictionless_contacts_get_no_envelope() {
    let (svg, v) = plot_svg("fixtures3d/triangle-embedded.json", "tri.svg");
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 3);
    assert_eq!(v["envelopes"], serde_json::json!([1, 2, 3]));
    assert_eq!(v["frictionless"], serde_json::json!([4, 5, 6]));
    // no μ in this file: no circle, and the panels say so
    assert_eq!(count(&svg, "class=\"friction-circle\""), 0);
    assert_eq!(count(&svg, "no μ: no circle"), 3);
    assert!(svg.contains("frictionless contacts, normal force only"));
}

#[test]
fn a_wrench_box_and_a_preload_plot() {
    let (svg, v) = plot_svg(
        "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json",
        "wbox.svg",
    );
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 4);
    assert_eq!(v["wrench_vertices"], 8);
    // preload 10 along each normal: every normal force is positive on P̄, all four circles
    assert_eq!(count(&svg, "class=\"friction-circle\""), 4);
}

#[test]
fn png_output() {
    let out = tmp("box4.png");
    let o = polybound(&[
        "plot",
        "fixtures3d/tripod.json",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(
        text.contains("3-D; views: grasp, axes, envelopes"),
        "{text}"
    );
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    assert!(polybound_plot::decode_png(&bytes).is_some());
}

#[test]
fn one_view_only() {
    let out = tmp("grasp-only.svg");
    let o = polybound(&[
        "plot",
        "fixtures3d/tripod.json",
        "-o",
        out.to_str().unwrap(),
        "--view",
        "grasp",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let svg = std::fs::read_to_string(&out).unwrap();
    assert_valid_svg(&svg);
    assert_eq!(count(&svg, "class=\"envelope\""), 0);
    assert!(svg.contains("id=\"view-grasp\""));
}

fn fails(args: &[&str]) -> String {
    let o = polybound(args);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert_eq!(e.lines().count(), 1, "one message: {e}");
    e
}

#[test]
fn float_engine_and_bad_input_exit_2() {
    let out = tmp("never.svg");
    let out = out.to_str().unwrap();
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--engine",
        "float",
    ]);
    assert!(e.contains("fixtures3d/box4.json: --engine:"), "{e}");
    let e = fails(&["plot", "fixtures3d/box4.json", "-o", out, "--view", "nu"]);
    assert!(
        e.contains("fixtures3d/box4.json: --view: the ν view is drawn for planar grasps only"),
        "{e}"
    );
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--basis",
        "squeeze",
    ]);
    assert!(e.contains("fixtures3d/box4.json: --basis:"), "{e}");
    let e = fails(&[
        "plot",
        "fixtures3d/box4.json",
        "-o",
        out,
        "--wrench-vertex",
        "2",
    ]);
    assert!(
        e.contains("--wrench-vertex: the wrench set has 1 vertices"),
        "{e}"
    );
    // a mixed-dimension file: the parser's error, naming file and field
    let bad = tmp("mixed.json");
    std::fs::write(
        &bad,
        r#"{"contacts": [{"position": ["0","0","0"], "normal": ["0","0","1"]},
                          {"position": ["1","0"], "normal": ["0","0","1"]}],
            "wrench": ["0","0","-1","0","0","0"]}"#,
    )
    .unwrap();
    let e = fails(&["plot", bad.to_str().unwrap(), "-o", out]);
    assert!(
        e.contains("mixed.json: contacts[1].position: expected 3 numbers, found 2"),
        "{e}"
    );
    // an unbalanced wrench: two contacts on one line cannot resist a torque about it
    let unbalanced = tmp("unbalanced.json");
    std::fs::write(
        &unbalanced,
        r#"{"contacts": [{"position": ["1","0","0"], "normal": ["-1","0","0"]},
                          {"position": ["-1","0","0"], "normal": ["1","0","0"]}],
            "wrench": ["0","0","0","1","0","0"], "friction": "1"}"#,
    )
    .unwrap();
    let e = fails(&["plot", unbalanced.to_str().unwrap(), "-o", out]);
    assert!(
        e.contains("unbalanced.json: wrench: the contacts cannot balance"),
        "{e}"
    );
    assert!(
        !std::path::Path::new(out).exists(),
        "nothing written on error"
    );
}

// ---- the axes view: three orthographic projections ----

/// One tag of an SVG (as polybound writes it: `key="value"` attributes, no `>` inside values).
#[derive(Debug)]
struct Tag {
    name: String,
    attrs: Vec<(String, String)>,
    /// `</name>`
    close: bool,
    /// `<name …/>`
    empty: bool,
    /// The text right after the tag, up to the next tag.
    text: String,
}

impl Tag {
    fn attr(&self, key: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
    fn num(&self, key: &str) -> f64 {
        self.attr(key)
            .unwrap_or_else(|| panic!("{key} missing in {self:?}"))
            .parse()
            .unwrap()
    }
}

fn tags(svg: &str) -> Vec<Tag> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find('<') {
        let end = start + rest[start..].find('>').expect("tag ends");
        let inner = &rest[start + 1..end];
        let after = &rest[end + 1..];
        let text = after[..after.find('<').unwrap_or(after.len())]
            .trim()
            .to_string();
        rest = after;
        if inner.starts_with('?') || inner.starts_with('!') {
            continue;
        }
        let close = inner.starts_with('/');
        let empty = inner.ends_with('/');
        let body = inner.trim_start_matches('/').trim_end_matches('/');
        let name = body.split_whitespace().next().unwrap_or("").to_string();
        let mut attrs = Vec::new();
        let mut a = &body[name.len()..];
        while let Some(eq) = a.find("=\"") {
            let key = a[..eq].trim().to_string();
            let v0 = eq + 2;
            let v1 = v0 + a[v0..].find('"').expect("value ends");
            attrs.push((key, a[v0..v1].to_string()));
            a = &a[v1 + 1..];
        }
        out.push(Tag {
            name,
            attrs,
            close,
            empty,
            text,
        });
    }
    out
}

/// The tags of the element with this id, from its opening tag to its closing tag.
fn element<'a>(all: &'a [Tag], id: &str) -> &'a [Tag] {
    let i = all
        .iter()
        .position(|t| !t.close && t.attr("id") == Some(id))
        .unwrap_or_else(|| panic!("no element with id {id}"));
    if all[i].empty {
        return &all[i..=i];
    }
    let mut depth = 0usize;
    for (j, t) in all.iter().enumerate().skip(i) {
        if t.name == all[i].name && !t.empty {
            if t.close {
                depth -= 1;
                if depth == 0 {
                    return &all[i..=j];
                }
            } else {
                depth += 1;
            }
        }
    }
    panic!("{id} is not closed")
}

/// The panel of the axes view: its transform as the SVG states it.
struct Panel {
    origin: [f64; 2],
    scale: f64,
    right: String,
    up: String,
}

impl Panel {
    fn read(all: &[Tag], name: &str) -> Panel {
        let g = &element(all, &format!("projection-{name}"))[0];
        assert_eq!(g.attr("class"), Some("projection"));
        let o: Vec<f64> = g
            .attr("data-origin")
            .unwrap()
            .split(' ')
            .map(|x| x.parse().unwrap())
            .collect();
        Panel {
            origin: [o[0], o[1]],
            scale: g.num("data-scale"),
            right: g.attr("data-right").unwrap().to_string(),
            up: g.attr("data-up").unwrap().to_string(),
        }
    }

    /// The page point of p: right and up are signed axes `x`, `-x`, …; page y grows down.
    fn expect(&self, p: [f64; 3]) -> [f64; 2] {
        let along = |axis: &str| -> f64 {
            let (sign, name) = match axis.strip_prefix('-') {
                Some(n) => (-1.0, n),
                None => (1.0, axis),
            };
            sign * p["xyz".find(name).expect("an axis name")]
        };
        [
            self.origin[0] + self.scale * along(&self.right),
            self.origin[1] - self.scale * along(&self.up),
        ]
    }
}

/// The marker of contact i in a panel: the one circle of its group.
fn marker<'a>(all: &'a [Tag], panel: &str, i: usize) -> &'a Tag {
    let panel_tags = element(all, &format!("projection-{panel}"));
    let group = element(panel_tags, &format!("{panel}-contact-{i}"));
    let circles: Vec<&Tag> = group.iter().filter(|t| t.name == "circle").collect();
    assert_eq!(circles.len(), 1, "{panel}: contact {i}: {circles:?}");
    circles[0]
}

/// The bold label of contact i in a panel: (x, y, text).
fn label(all: &[Tag], panel: &str, i: usize) -> (f64, f64, String) {
    let panel_tags = element(all, &format!("projection-{panel}"));
    let group = element(panel_tags, &format!("{panel}-contact-{i}"));
    let t = group
        .iter()
        .find(|t| t.name == "text" && !t.close && t.attr("font-weight") == Some("bold"))
        .expect("a label");
    (t.num("x"), t.num("y"), t.text.clone())
}

fn plot_view(file: &str, view: &str, out_name: &str) -> (String, Value) {
    let out = tmp(out_name);
    let o = polybound(&[
        "plot",
        file,
        "--view",
        view,
        "-o",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let summary: Value = serde_json::from_slice(&o.stdout).expect("JSON summary");
    (std::fs::read_to_string(&out).unwrap(), summary)
}

fn close(a: [f64; 2], b: [f64; 2]) -> bool {
    (a[0] - b[0]).abs() < 0.05 && (a[1] - b[1]).abs() < 0.05
}

#[test]
fn axes_view_puts_each_contact_where_its_projection_does() {
    let (svg, v) = plot_view("fixtures3d/box4.json", "axes", "box4-axes.svg");
    assert_valid_svg(&svg);
    assert_eq!(v["views"], serde_json::json!(["axes"]));
    assert!(svg.contains("id=\"view-axes\""));
    assert_eq!(count(&svg, "class=\"envelope\""), 0);
    let all = tags(&svg);
    // the three panels, each seen from the positive end of its axis, right-handed
    let top = Panel::read(&all, "top");
    let front = Panel::read(&all, "front");
    let side = Panel::read(&all, "side");
    assert_eq!((top.right.as_str(), top.up.as_str()), ("x", "y"));
    assert_eq!((front.right.as_str(), front.up.as_str()), ("-x", "z"));
    assert_eq!((side.right.as_str(), side.up.as_str()), ("y", "z"));
    assert!(svg.contains("top: the x-y plane") && svg.contains("seen along −z · x →, y ↑"));
    assert!(svg.contains("front: the x-z plane") && svg.contains("seen along −y · x ←, z ↑"));
    assert!(svg.contains("side: the y-z plane") && svg.contains("seen along −x · y →, z ↑"));
    // one scale in all three panels; side by side, left to right
    assert_eq!(top.scale, front.scale);
    assert_eq!(top.scale, side.scale);
    assert!(top.scale > 10.0);
    assert!(top.origin[0] < front.origin[0] && front.origin[0] < side.origin[0]);
    // box4's contacts, as in the file
    let positions = [
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, -1.0],
    ];
    for (name, panel) in [("top", &top), ("front", &front), ("side", &side)] {
        for (i, p) in positions.iter().enumerate() {
            let m = marker(&all, name, i + 1);
            let at = [m.num("cx"), m.num("cy")];
            let want = panel.expect(*p);
            assert!(
                close(at, want),
                "{name}: contact {}: {at:?} ≠ {want:?}",
                i + 1
            );
            // frictional contacts are dots
            assert_eq!(m.attr("fill"), Some("#222222"), "{name} {}", i + 1);
        }
    }
    let at = |panel: &str, i: usize| {
        let m = marker(&all, panel, i);
        [m.num("cx"), m.num("cy")]
    };
    let s = top.scale;
    // contact 1 on the +x face at (1, 0, 0): right of the origin seen from above, left of it
    // seen from +y (x points left there), on the origin seen along −x
    assert!(close(at("top", 1), [top.origin[0] + s, top.origin[1]]));
    assert!(close(
        at("front", 1),
        [front.origin[0] - s, front.origin[1]]
    ));
    assert!(close(at("side", 1), side.origin));
    // contact 3 at (0, 1, 0): above the origin from the top, on it from the front, right of
    // it from the side
    assert!(close(at("top", 3), [top.origin[0], top.origin[1] - s]));
    assert!(close(at("front", 3), front.origin));
    assert!(close(at("side", 3), [side.origin[0] + s, side.origin[1]]));
    // contact 4 at (0, 0, −1): on the origin from the top, below it from front and side
    assert!(close(at("top", 4), top.origin));
    assert!(close(
        at("front", 4),
        [front.origin[0], front.origin[1] + s]
    ));
    assert!(close(at("side", 4), [side.origin[0], side.origin[1] + s]));
    // seen along −x, contacts 1 and 2 are one point: both labels are drawn, stacked, the
    // nearer one (contact 1, at x = 1) first, and the panel names them
    let (x1, y1, t1) = label(&all, "side", 1);
    let (x2, y2, t2) = label(&all, "side", 2);
    assert_eq!((t1.as_str(), t2.as_str()), ("1", "2"));
    assert_eq!(x1, x2);
    assert!((y2 - y1 - 9.0).abs() < 0.05, "{y1} {y2}");
    assert!(svg.contains("drawn at one point (nearest first): 1, 2"));
    // where nothing coincides, the labels sit at the same offset from their points
    let (x, y, _) = label(&all, "top", 1);
    let p = at("top", 1);
    assert!(close([x, y], [p[0] - 4.0, p[1] + 10.0]));
    // the weight (0, 0, −1) at the centre: seen from above it points away (⊗: a ring and two
    // strokes), from the front and side it is an arrow down to the origin
    let f = element(&all, "top-force");
    assert_eq!(f.iter().filter(|t| t.name == "line").count(), 2, "{f:?}");
    assert_eq!(f.iter().filter(|t| t.name == "circle").count(), 1);
    for panel in ["front", "side"] {
        let f = element(&all, &format!("{panel}-force"));
        let head = f.iter().find(|t| t.name == "path").expect("an arrow head");
        let o = Panel::read(&all, panel).origin;
        assert!(
            head.attr("d")
                .unwrap()
                .starts_with(&format!("M{},{}", o[0], o[1])),
            "{panel}: the arrow ends at the origin: {head:?}"
        );
    }
}

#[test]
fn axes_view_draws_frictionless_contacts_as_rings() {
    let (svg, _) = plot_view("fixtures3d/triangle-embedded.json", "axes", "tri-axes.svg");
    assert_valid_svg(&svg);
    let all = tags(&svg);
    for panel in ["top", "front", "side"] {
        for i in 1..=6 {
            let m = marker(&all, panel, i);
            if i <= 3 {
                assert_eq!(m.attr("fill"), Some("#222222"), "{panel} {i}");
            } else {
                assert_eq!(m.attr("fill"), Some("none"), "{panel} {i}: a ring");
                assert_eq!(m.attr("stroke"), Some("#222222"));
            }
        }
    }
    // frictionless contacts have no frame: no û, v̂ labels for 4, 5, 6 anywhere
    for i in 4..=6 {
        assert!(!svg.contains(&format!(">u{i}<")) && !svg.contains(&format!(">v{i}<")));
    }
    // the isometric view draws them as rings too (the same scene code)
    let (svg, _) = plot_view(
        "fixtures3d/triangle-embedded.json",
        "grasp",
        "tri-grasp.svg",
    );
    let all = tags(&svg);
    let group = element(&all, "contact-5");
    let ring = group.iter().find(|t| t.name == "circle").unwrap();
    assert_eq!(ring.attr("fill"), Some("none"));
}

#[test]
fn axes_view_stacks_contacts_in_line_and_writes_png() {
    // tripod seen along −y: contacts 2 (y = 1, nearer) and 3 (y = −1) are one point
    let (svg, _) = plot_view("fixtures3d/tripod.json", "axes", "tripod-axes.svg");
    let all = tags(&svg);
    let m2 = marker(&all, "front", 2);
    let m3 = marker(&all, "front", 3);
    assert_eq!((m2.num("cx"), m2.num("cy")), (m3.num("cx"), m3.num("cy")));
    let (_, y2, _) = label(&all, "front", 2);
    let (_, y3, _) = label(&all, "front", 3);
    assert!((y3 - y2 - 9.0).abs() < 0.05, "{y2} {y3}");
    assert!(svg.contains("drawn at one point (nearest first): 2, 3"));
    // their frame labels do not cover each other either
    let texts: Vec<(f64, f64)> = element(&all, "projection-front")
        .iter()
        .filter(|t| t.name == "text" && !t.close && t.text.starts_with('u'))
        .map(|t| (t.num("x"), t.num("y")))
        .collect();
    for (a, p) in texts.iter().enumerate() {
        for q in &texts[a + 1..] {
            assert!(p != q, "two frame labels at {p:?}");
        }
    }
    // PNG works for the view as for the others
    let out = tmp("tripod-axes.png");
    let o = polybound(&[
        "plot",
        "fixtures3d/tripod.json",
        "--view",
        "axes",
        "--dpi",
        "50",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let text = String::from_utf8(o.stdout).unwrap();
    assert!(text.contains("(png; 3-D; views: axes)"), "{text}");
    let png = polybound_plot::decode_png(&std::fs::read(&out).unwrap()).expect("decodes");
    assert_eq!(png.width, (595.0f64 * 50.0 / 72.0).round() as u32);
}

#[test]
fn view_names_depend_on_the_dimension() {
    let out = tmp("never-axes.svg");
    let out = out.to_str().unwrap();
    // axes is a 3-D view
    let e = fails(&[
        "plot",
        "fixtures/paper/example3.json",
        "-o",
        out,
        "--view",
        "axes",
    ]);
    assert!(
        e.contains("fixtures/paper/example3.json: --view: the axes view (three orthographic projections) is drawn for 3-D grasps only; a planar file has views grasp, envelopes and nu"),
        "{e}"
    );
    // an unknown view: each dimension lists its own views
    let e = fails(&["plot", "fixtures3d/box4.json", "-o", out, "--view", "pie"]);
    assert!(
        e.contains(
            "fixtures3d/box4.json: --view: unknown view `pie` (expected grasp, axes or envelopes)"
        ),
        "{e}"
    );
    let e = fails(&["plot", "fixtures3d/box4.json", "-o", out, "--view", "side"]);
    assert!(
        e.contains("unknown view `side` (expected grasp, axes or envelopes; the top, front and side projections are the panels of `axes`)"),
        "{e}"
    );
    let e = fails(&[
        "plot",
        "fixtures/paper/example3.json",
        "-o",
        out,
        "--view",
        "pie",
    ]);
    assert!(
        e.contains("fixtures/paper/example3.json: --view: unknown view `pie` (expected grasp, envelopes or nu)"),
        "{e}"
    );
    let e = fails(&["plot", "fixtures3d/box4.json", "-o", out, "--view", "nu"]);
    assert!(
        e.contains("a 3-D file has views grasp, axes and envelopes"),
        "{e}"
    );
    assert!(
        !std::path::Path::new(out).exists(),
        "nothing written on error"
    );
}
