//! Degenerate geometry, end to end: coincident contacts, parallel normals, normals through
//! one point, collinear contacts, a zero wrench, a wrench that makes U touch a cone of V only
//! on its boundary, a contact force exactly on its friction cone's boundary, μ = 0, and a
//! preload on a cone edge. Each case asserts its outcome — derived by hand in the comment
//! above it — and snapshots the JSON report (`tests/snapshots/integration__degenerate__*.snap`). Every
//! `bound` here also runs by the simplex route, which must print the same report.

use crate::support;

use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;
use support::BIN;

struct Run {
    code: Option<i32>,
    stdout: String,
    stderr: String,
}

impl Run {
    fn json(&self) -> Value {
        serde_json::from_str(&self.stdout)
            .unwrap_or_else(|e| panic!("{e}: {}{}", self.stdout, self.stderr))
    }
}

fn file(name: &str, text: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("degenerate");
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(format!("{name}.json"));
    std::fs::write(&p, text).unwrap();
    p
}

fn polybound(args: &[&str], path: &PathBuf) -> Run {
    let o = Command::new(BIN)
        .arg(args[0])
        .arg(path)
        .args(&args[1..])
        .output()
        .expect("polybound runs");
    Run {
        code: o.status.code(),
        stdout: String::from_utf8(o.stdout).unwrap(),
        stderr: String::from_utf8(o.stderr).unwrap(),
    }
}

/// `bound --json` by both routes: exit 0, the same report; returns it.
fn bound(name: &str, text: &str) -> Value {
    let p = file(name, text);
    let a = polybound(&["bound", "--json"], &p);
    assert_eq!(a.code, Some(0), "{name}: {}", a.stderr);
    let b = polybound(&["bound", "--json", "--algorithm", "simplex"], &p);
    assert_eq!(a.stdout, b.stdout, "{name}: the routes disagree");
    insta::assert_snapshot!(format!("{name}_bound"), a.stdout);
    a.json()
}

/// `check --json`: the exit code (0 pass, 1 fail) and the report.
fn check(name: &str, text: &str) -> (Option<i32>, Value) {
    let p = file(name, text);
    let r = polybound(&["check", "--json"], &p);
    assert!(matches!(r.code, Some(0 | 1)), "{name}: {}", r.stderr);
    let v = r.json();
    assert_eq!(
        v["verdict"],
        if r.code == Some(0) { "pass" } else { "fail" },
        "{name}: exit code and verdict agree"
    );
    insta::assert_snapshot!(format!("{name}_check"), r.stdout);
    (r.code, v)
}

fn strings(v: &Value) -> Vec<Vec<String>> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|r| {
            r.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_str().unwrap().to_string())
                .collect()
        })
        .collect()
}

/// Three contacts at (0,−1), (1,0), (−1,0) with normals through the origin.
const THREE: &str = r#"[{"position": ["0", "-1"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["-1", "0"]}, {"position": ["-1", "0"], "normal": ["1", "0"]}]"#;

/// Contacts 1 and 2 coincide (same point, same normal): Ḡ has two equal column pairs, and
/// P̄ is symmetric under swapping the two contacts' coordinates.
#[test]
fn coincident_contacts() {
    let g = r#"{"contacts": [
        {"position": ["0", "-1"], "normal": ["0", "1"]},
        {"position": ["0", "-1"], "normal": ["0", "1"]},
        {"position": ["1", "0"], "normal": ["-1", "0"]},
        {"position": ["-1", "0"], "normal": ["1", "0"]}],
      "wrench": ["0", "-1", "0"], "friction": "1"}"#;
    let r = bound("coincident_contacts", g);
    assert_eq!(r["rank"], 3);
    let vs = strings(&r["vertices"]);
    for v in &vs {
        let mut s = v.clone();
        s.swap(0, 2);
        s.swap(1, 3);
        assert!(vs.contains(&s), "the swap of {v:?} is a vertex too");
    }
    let (_, c) = check("coincident_contacts", g);
    let (c1, c2) = (&c["contacts"][0], &c["contacts"][1]);
    for key in ["min_normal_change", "max_tangential_change"] {
        assert_eq!(c1[key], c2[key], "{key} of the two coincident contacts");
    }
}

/// Three contacts at x = −1, 0, 1 on the x-axis, all normals (0, 1). The tangent columns
/// are all (1, 0, 0), so in V every y_t has the sign of −q̇_x and their sum is −w_x = 0:
/// y_t = 0. The normals: n1 + n2 + n3 = 1, n3 − n1 = 0, and the signs of V admit exactly
/// n1 = n3 = s, n2 = 1 − 2s for s ∈ [0, 1/2]: P̄ is the segment between (0,0,0,1,0,0) and
/// (0,1/2,0,0,0,1/2).
#[test]
fn parallel_normals() {
    let g = r#"{"contacts": [
        {"position": ["-1", "0"], "normal": ["0", "1"]},
        {"position": ["0", "0"], "normal": ["0", "1"]},
        {"position": ["1", "0"], "normal": ["0", "1"]}],
      "wrench": ["0", "-1", "0"]}"#;
    let r = bound("parallel_normals", g);
    assert_eq!(
        strings(&r["vertices"]),
        vec![
            vec!["0", "0", "0", "1", "0", "0"],
            vec!["0", "1/2", "0", "0", "0", "1/2"]
        ]
    );
}

/// Normals through one point (the origin) and a pure torque about it: the normals carry no
/// torque, so every vertex of P̄ has tangential components; with μ = 0 and no preload the
/// sign-off fails, and rule (18) does not apply (μ = 0: no preload is inside a cone).
/// The witness is a separation: y = (−1, 0, 0, −1, 0, 0) solves Ḡy = (0, 0, −1) (columns
/// t1 = (1, 0, 1), n2 = (−1, 0, 0)) and gives contact 2 Δα_n = −1 < 0; the report puts
/// separations before slips (`signoff::cones::Evaluation::worst`).
#[test]
fn normals_through_one_point() {
    let g = format!(r#"{{"contacts": {THREE}, "wrench": ["0", "0", "1"], "friction": "0"}}"#);
    let r = bound("normals_through_one_point", &g);
    for v in strings(&r["vertices"]) {
        assert!(
            [0, 2, 4].iter().any(|&j| v[j] != "0"),
            "{v:?}: some tangential component carries the torque"
        );
    }
    let (code, c) = check("normals_through_one_point", &g);
    assert_eq!(code, Some(1));
    assert_eq!(c["witness"]["inequality"], "f_n >= 0");
    for contact in c["contacts"].as_array().unwrap() {
        assert!(contact["lemma_5_1_preload"].is_null());
    }
}

/// Three contacts on one line (the x-axis) with normals (1,1), (0,1), (−1,1): still rank 3
/// (frictional contacts on a line resist any wrench), k = 3, kernel of dimension 6 − 3 = 3.
/// Columns (v_x, v_y, p × v), t = (n_y, −n_x): t1 = (1,−1,1), n1 = (1,1,−1), t2 = (1,0,0),
/// n2 = (0,1,0), t3 = (1,1,1), n3 = (−1,1,1); t2, n2, t3 span R³.
/// The sign-off fails (μ = 1/2, no preload): y = (−1/2, 0, 1, 0, 0, 1/2) solves Ḡy = −w =
/// (0, 1, 0) (−1/2·t1 + t2 + 1/2·n3 = (0, 1, 0)), and lies in the closed orthant of the tope
/// of q̇ = (−1, −2, 0), whose signs −sign(ḡ_j·q̇) are `-+++++`; there contact 2 has
/// (α_t, α_n) = (1, 0): a tangential force with no normal force slips for any μ.
#[test]
fn collinear_contacts() {
    let g = r#"{"contacts": [
        {"position": ["-1", "0"], "normal": ["1", "1"]},
        {"position": ["0", "0"], "normal": ["0", "1"]},
        {"position": ["1", "0"], "normal": ["-1", "1"]}],
      "wrench": ["0", "-1", "0"], "friction": "1/2"}"#;
    let r = bound("collinear_contacts", g);
    assert_eq!(
        (r["rank"].as_u64(), r["kernel_dimension"].as_u64()),
        (Some(3), Some(3))
    );
    let slipping = ["-1/2", "0", "1", "0", "0", "1/2"]
        .map(String::from)
        .to_vec();
    assert!(strings(&r["vertices"]).contains(&slipping));
    let (code, _) = check("collinear_contacts", g);
    assert_eq!(code, Some(1));
}

/// Two contacts at one point with different normals (a corner): Ḡ has rank 2, every
/// contact wrench passes through that point. A force through it is balanced (P̄ exists, in
/// a 2-dimensional U); a torque is not, which is an error of the `wrench` field.
#[test]
fn coincident_points_rank_two() {
    let contacts = r#"[{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}]"#;
    let r = bound(
        "coincident_points_rank_two",
        &format!(r#"{{"contacts": {contacts}, "wrench": ["1", "-1", "0"]}}"#),
    );
    assert_eq!(
        (r["rank"].as_u64(), r["kernel_dimension"].as_u64()),
        (Some(2), Some(2))
    );
    let p = file(
        "coincident_points_torque",
        &format!(r#"{{"contacts": {contacts}, "wrench": ["0", "0", "1"]}}"#),
    );
    let e = polybound(&["bound"], &p);
    assert_eq!(e.code, Some(2));
    assert!(
        e.stderr.contains("wrench: the contacts cannot balance"),
        "{}",
        e.stderr
    );
}

/// w = 0: U = ker Ḡ, and ker Ḡ ∩ K̄_X = {0} for every tope X (a p with X_j ḡ_j·p > 0 makes
/// pᵀḠy > 0 for any nonzero y ∈ K̄_X). So P̄ = {0}: one vertex, one piece `000000` of
/// dimension 0 without facets. With no preload the force is 0, on every closed cone: pass,
/// and the least preload scale is 0 (λ·0 = 0 passes for λ = 0 already).
#[test]
fn zero_wrench() {
    let g = format!(r#"{{"contacts": {THREE}, "wrench": ["0", "0", "0"], "friction": "1/2"}}"#);
    let r = bound("zero_wrench", &g);
    assert_eq!(strings(&r["vertices"]), vec![vec!["0"; 6]]);
    let pieces = r["pieces"].as_array().unwrap();
    assert_eq!(pieces.len(), 1);
    assert_eq!(pieces[0]["signs"], "000000");
    assert_eq!(pieces[0]["dimension"], 0);
    assert_eq!(pieces[0]["facets"].as_array().unwrap().len(), 0);
    let (code, c) = check("zero_wrench", &g);
    assert_eq!(code, Some(0));
    assert_eq!(c["min_preload_scale"], "0");
}

/// −w equal to one column of Ḡ (w = −ḡ_{n1} = (0, −1, 0)): y = e_{n1} is a basic solution of
/// many bases (primal degeneracy), U meets some closed orthants only in a face. Both routes
/// must still agree, and (0, 1, 0, 0, 0, 0) is a vertex.
#[test]
fn wrench_on_a_column() {
    let g = format!(r#"{{"contacts": {THREE}, "wrench": ["0", "-1", "0"]}}"#);
    let r = bound("wrench_on_a_column", &g);
    assert!(strings(&r["vertices"])
        .contains(&["0", "1", "0", "0", "0", "0"].map(String::from).to_vec()));
}

/// Two antipodal contacts at (∓1, 0) squeezed by a preload of 1 each, a unit downward
/// force at the origin. The kernel is {n1 = n2}, and V forces n1 = n2 = 0: P̄ is the single
/// point (t1, n1, t2, n2) = (−1/2, 0, 1/2, 0). The total forces are (∓1/2, 1): exactly on
/// the boundary |f_t| = μ f_n for μ = 1/2, which passes (closed cones) with least preload
/// scale 1; a μ below 1/2 by 10⁻²⁵ fails.
#[test]
fn force_on_the_friction_cone_boundary() {
    let g = |mu: &str| {
        format!(
            r#"{{"contacts": [{{"position": ["-1", "0"], "normal": ["1", "0"]}}, {{"position": ["1", "0"], "normal": ["-1", "0"]}}],
              "force": ["0", "-1"], "at": ["0", "0"], "friction": "{mu}",
              "preload": [{{"tangential": "0", "normal": "1"}}, {{"tangential": "0", "normal": "1"}}]}}"#
        )
    };
    let r = bound("cone_boundary", &g("1/2"));
    assert_eq!(strings(&r["vertices"]), vec![vec!["-1/2", "0", "1/2", "0"]]);
    let (code, c) = check("cone_boundary", &g("1/2"));
    assert_eq!(code, Some(0));
    assert_eq!(c["min_preload_scale"], "1");
    let (code, c) = check(
        "cone_boundary_just_inside",
        &g("0.4999999999999999999999999"),
    );
    assert_eq!(code, Some(1));
    assert!(c["witness"]["inequality"].as_str().unwrap().contains("mu"));
}

/// The Example-5 grasp with non-unit normals (−1, ±1) and the kernel preload α = (1, 1),
/// (−1, 1): |α_t| = α_n, on the cone edge exactly when μ = 1. With w = 0 the force is the
/// preload itself: μ = 1 passes (closed cones), μ = 99/100 fails at contact 1 or 2.
#[test]
fn preload_on_a_cone_edge() {
    let g = |mu: &str| {
        format!(
            r#"{{"contacts": [{{"position": ["1", "-1"], "normal": ["-1", "1"]}}, {{"position": ["1", "1"], "normal": ["-1", "-1"]}}],
              "wrench": ["0", "0", "0"], "friction": "{mu}",
              "preload": [{{"tangential": "1", "normal": "1"}}, {{"tangential": "-1", "normal": "1"}}]}}"#
        )
    };
    let (code, _) = check("preload_on_a_cone_edge", &g("1"));
    assert_eq!(code, Some(0));
    let (code, c) = check("preload_inside_the_cone_edge", &g("99/100"));
    assert_eq!(code, Some(1));
    assert_eq!(
        c["witness"]["force_change"],
        serde_json::json!(["0", "0", "0", "0"])
    );
}

/// μ = 0: the cones are rays, every vertex of P̄ with a tangential component fails, rule
/// (18) never applies, and no preload can help: `preload` reports the synthesis infeasible
/// (exit 0, with the reason). P̄ has such a vertex: y = (0, 0, 1/2, 0, −1/2, 0) solves
/// Ḡy = (0, 1, 0) (columns t2 = (0, 1, 1), t3 = (0, −1, 1)) and lies in the closed orthant of
/// the tope of q̇ = (0, −1, 0), so P̄ is not inside {t = 0}, and neither is some vertex. A
/// preload in the cones has f0_t = 0, so f0 + Δf slips at that vertex whatever f0 is.
#[test]
fn mu_zero() {
    let g = format!(r#"{{"contacts": {THREE}, "wrench": ["0", "-1", "0"], "friction": "0"}}"#);
    let (code, c) = check("mu_zero", &g);
    assert_eq!(code, Some(1));
    assert!(c["min_preload_scale"].is_null());
    let p = file("mu_zero", &g);
    let r = polybound(&["preload", "--json"], &p);
    assert_eq!(r.code, Some(0), "{}", r.stderr);
    let v = r.json();
    assert_eq!(v["optimal"]["feasible"], false);
    insta::assert_snapshot!("mu_zero_preload", r.stdout);
}
