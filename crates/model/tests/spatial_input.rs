//! The three-dimensional grasp file (docs/spatial.md "Input file"): every error by its
//! message, every 3-D fixture parses (and says the truth about itself), the default frame's
//! properties, and planar files read through `parse_any` exactly as `parse_grasp` reads them.
//!
//! Why one file: one reader's tests (crates/model/src/spatial/), in the order of its
//! sections: errors, fixtures, the default frame, planar files.

use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_model::spatial::{
    default_tangents, parse_any, parse_grasp3, AnyGrasp, Grasp3, WrenchSet6,
};
use polybound_model::{parse_grasp, InputError, MAX_CONTACTS};
use proptest::prelude::*;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn json_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            json_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "json") {
            out.push(p);
        }
    }
}

fn q(s: &str) -> Quadratic {
    polybound_exact::parse_number(s).unwrap().value
}
fn qs<const N: usize>(xs: [&str; N]) -> [Quadratic; N] {
    xs.map(q)
}

/// A valid 3-D file: the tripod (three contacts under the object, weight above the centroid).
fn tripod() -> Value {
    json!({
        "contacts": [
            {"position": ["2", "0", "0"], "normal": ["0", "0", "1"]},
            {"position": ["-1", "1", "0"], "normal": ["0", "0", "1"]},
            {"position": ["-1", "-1", "0"], "normal": ["0", "0", "1"]}
        ],
        "force": ["0", "0", "-1"],
        "at": ["0", "0", "1"],
        "friction": "1/2"
    })
}

/// The tripod with `edit` applied to its JSON.
fn tripod_with(edit: impl FnOnce(&mut Value)) -> String {
    let mut v = tripod();
    edit(&mut v);
    v.to_string()
}

fn spatial(text: &str) -> Grasp3<Quadratic> {
    match parse_any(text) {
        Ok(AnyGrasp::Spatial(g)) => {
            assert_eq!(parse_grasp3(text).as_ref(), Ok(&g), "parse_grasp3 agrees");
            g
        }
        other => panic!("expected a 3-D grasp, got {other:?}"),
    }
}

/// The error of a 3-D text, as the CLI prints it (`field: message`).
fn err(text: &str) -> String {
    match parse_any(text) {
        Err(e) => e.to_string(),
        Ok(g) => panic!("expected an error, parsed {g:?}"),
    }
}

// ---------------------------------------------------------------- fixtures

#[test]
fn every_3d_fixture_parses_as_spatial_with_a_name() {
    let mut files = Vec::new();
    json_files(&root().join("fixtures3d"), &mut files);
    assert!(files.len() >= 7, "{files:?}");
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let g = spatial(&text);
        assert!(
            g.name.as_deref().is_some_and(|n| n.len() > 20),
            "{}: a name that says what it is",
            f.display()
        );
    }
}

fn load3(rel: &str) -> Grasp3<Quadratic> {
    spatial(&std::fs::read_to_string(root().join(rel)).unwrap())
}

#[test]
fn fixture_grasps_have_full_rank_and_balance_their_wrench() {
    for rel in ["fixtures3d/box4.json", "fixtures3d/tripod.json"] {
        let g = load3(rel).convert::<Rational>().expect("rational");
        let m = engine(&g);
        assert_eq!(m.rank(), 6, "{rel}");
        for w in g.wrench.vertices() {
            assert!(m.balances(&w), "{rel}");
        }
        assert!(g
            .contacts
            .iter()
            .all(|c| !c.frictionless && !c.tangents_given));
        assert_eq!(g.friction, Some(Rational::new(1.into(), 2.into())));
    }
    // box4: normals not all in one plane (the third and fourth are e_y and e_z, the first e_x).
    let b = load3("fixtures3d/box4.json");
    assert_eq!(b.contacts.len(), 4);
    // the weight (0,0,-1) at the centre: τ = 0 × f = 0.
    assert_eq!(
        b.wrench,
        WrenchSet6::Single(qs(["0", "0", "-1", "0", "0", "0"]))
    );
    // tripod: weight (0,0,-1) at (0,0,1): τ = (0,0,1) × (0,0,-1) = 0.
    let t = load3("fixtures3d/tripod.json");
    assert_eq!(
        t.wrench,
        WrenchSet6::Single(qs(["0", "0", "-1", "0", "0", "0"]))
    );
}

#[test]
fn triangle_embedded_is_example3_in_the_plane_plus_three_frictionless_contacts() {
    let g = load3("fixtures3d/triangle-embedded.json");
    let planar =
        parse_grasp(&std::fs::read_to_string(root().join("fixtures/paper/example3.json")).unwrap())
            .unwrap();
    assert_eq!(g.radicand, Some(3));
    assert_eq!(g.contacts.len(), 6);
    for (c3, c2) in g.contacts.iter().zip(&planar.contacts) {
        assert_eq!(c3.position[..2], c2.position[..]);
        assert_eq!(c3.normal[..2], c2.normal[..]);
        assert!(c3.position[2].is_zero() && c3.normal[2].is_zero());
        assert!(!c3.frictionless);
        // default frame: u is the planar tangent t = (n_y, −n_x), in the plane
        let t = c2.tangent();
        assert_eq!(
            c3.tangents[0],
            [t[0].clone(), t[1].clone(), Quadratic::zero()]
        );
    }
    for c in &g.contacts[3..] {
        assert!(c.frictionless);
        assert!(c.normal[0].is_zero() && c.normal[1].is_zero() && !c.normal[2].is_zero());
    }
    assert_eq!(
        g.wrench,
        WrenchSet6::Single(qs(["0", "0", "0", "0", "0", "1"]))
    );
    // the out-of-plane block (f_z, τ_x, τ_y) of the frictionless normals has rank 3: the
    // whole grasp has rank 6 (planar 3 + 3).
    let m = engine(&g);
    assert_eq!(m.rank(), 6);
}

fn engine<F: OrderedField>(g: &Grasp3<F>) -> polybound_geometry::GraspMatrix<F, 6> {
    let cs: Vec<_> = g
        .contacts
        .iter()
        .map(|c| polybound_geometry::SpatialContact {
            position: c.position.clone(),
            normal: c.normal.clone(),
            tangents: c.tangents.clone(),
            frictionless: c.frictionless,
        })
        .collect();
    polybound_geometry::GraspMatrix::spatial(&cs)
}

/// Does f0 + y lie in every friction cone for every vertex y of P̄ (the distinct basic
/// solutions at the wrench set's vertices, docs/math.md facts 3–4)? A cone here is
/// α_u²|u|² + α_v²|v|² ≤ shrink·μ²α_n²|n|², α_n ≥ 0 (shrink = 1: the circular cone).
fn preload_holds(g: &Grasp3<Rational>, shrink: &Rational) -> bool {
    let m = engine(g);
    let f0 = g
        .preload
        .as_ref()
        .expect("a sign-off fixture has a preload");
    for w in g.wrench.vertices() {
        assert!(m.balances(&w));
        let sols = polybound_geometry::basic_solutions(&m, &w);
        assert!(!sols.is_empty());
        for s in sols {
            for (i, c) in g.contacts.iter().enumerate() {
                let a: Vec<Rational> = (0..3).map(|j| f0[i][j].clone() + &s.y[3 * i + j]).collect();
                let n2 = dot(&c.normal, &c.normal);
                let tangential = a[0].clone() * &a[0] * dot(&c.tangents[0], &c.tangents[0])
                    + a[1].clone() * &a[1] * dot(&c.tangents[1], &c.tangents[1]);
                let mu = g.mu(i).expect("μ given").clone();
                let limit = shrink.clone() * &mu * &mu * &a[2] * &a[2] * &n2;
                if a[2].is_negative() || tangential > limit {
                    return false;
                }
            }
        }
    }
    true
}

fn dot<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    polybound_model::spatial::dot(a, b)
}

#[test]
fn signoff_fixtures_pass_or_fail_as_their_names_say() {
    let mut files = Vec::new();
    json_files(&root().join("fixtures3d/signoff"), &mut files);
    assert_eq!(files.len(), 4, "{files:?}");
    let (mut pyramid, mut wbox, mut passes, mut fails) = (0, 0, 0, 0);
    for f in files {
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        let g = spatial(&std::fs::read_to_string(&f).unwrap())
            .convert::<Rational>()
            .unwrap();
        let circle = preload_holds(&g, &Rational::from_i64(1));
        if let Some(n) = g.friction_pyramid {
            // An inscribed N-gon contains the circle of radius μ cos(π/N); for N = 8,
            // cos²(π/8) = (2 + √2)/4 > 0.8535 > 85/100: holding in that smaller circular cone
            // is enough to hold in the pyramid (its orientation does not matter).
            assert_eq!(n, 8);
            pyramid += 1;
            assert!(name.ends_with("passes.json"), "{name}");
            assert!(
                preload_holds(&g, &Rational::new(85.into(), 100.into())),
                "{name}"
            );
        }
        if matches!(g.wrench, WrenchSet6::Box { .. }) {
            wbox += 1;
            assert_eq!(g.wrench.vertices().len(), 8, "three nonzero half widths");
        }
        if name.ends_with("passes.json") {
            passes += 1;
            assert!(circle, "{name}");
        } else {
            assert!(name.ends_with("fails.json"), "{name}");
            fails += 1;
            assert!(!circle, "{name}");
        }
    }
    assert_eq!((pyramid, wbox, fails), (1, 1, 1));
    assert!(passes >= 1);
}

#[test]
fn preload_given_as_world_forces_equals_alpha_coordinates() {
    // squeeze4-preload-10-passes gives contacts 2 and 3 as forces (0,∓10,0) along their
    // normals (0,∓1,0): α = (0, 0, 10), like the α entries of the pyramid fixture.
    let a = load3("fixtures3d/signoff/squeeze4-preload-10-passes.json");
    let b = load3("fixtures3d/signoff/squeeze4-pyramid8-preload-10-passes.json");
    assert_eq!(a.preload, b.preload);
    assert_eq!(a.preload.unwrap()[2], qs(["0", "0", "10"]));
}

// ---------------------------------------------------------------- values read

#[test]
fn force_at_gives_the_torque_at_cross_force() {
    // at × f = (4,5,6) × (1,2,3) = (5·3 − 6·2, 6·1 − 4·3, 4·2 − 5·1) = (3, −6, 3)
    let g = spatial(&tripod_with(|v| {
        v["force"] = json!(["1", "2", "3"]);
        v["at"] = json!(["4", "5", "6"]);
    }));
    assert_eq!(
        g.wrench,
        WrenchSet6::Single(qs(["1", "2", "3", "3", "-6", "3"]))
    );
}

#[test]
fn wrench_forms_read() {
    let one = spatial(&tripod_with(|v| {
        v.as_object_mut().unwrap().remove("force");
        v.as_object_mut().unwrap().remove("at");
        v["wrench"] = json!(["0", "0", "-1", "1/2", "0", "sqrt(2)"]);
    }));
    assert_eq!(
        one.wrench,
        WrenchSet6::Single(qs(["0", "0", "-1", "1/2", "0", "sqrt(2)"]))
    );
    assert_eq!(one.radicand, Some(2));
    assert_eq!(one.field_name(), "Q(sqrt(2))");
    let hull = spatial(&tripod_with(|v| {
        v.as_object_mut().unwrap().remove("force");
        v.as_object_mut().unwrap().remove("at");
        v["wrenches"] = json!([
            ["0", "0", "-1", "0", "0", "0"],
            ["0", "0", "-2", "0", "0", "0"]
        ]);
    }));
    assert_eq!(hull.wrench.vertices().len(), 2);
    let full_box = spatial(&tripod_with(|v| {
        v.as_object_mut().unwrap().remove("force");
        v.as_object_mut().unwrap().remove("at");
        v["wrench_box"] = json!({"center": ["0", "0", "-1", "0", "0", "0"],
                                 "half_width": ["1", "1", "1", "1", "1", "1"]});
    }));
    // every half width nonzero: all 2⁶ corners are distinct
    assert_eq!(full_box.wrench.vertices().len(), 64);
}

#[test]
fn given_tangents_are_kept_and_default_frames_filled_in() {
    let g = spatial(&tripod_with(|v| {
        v["contacts"][1]["tangents"] = json!([["2", "0", "0"], ["0", "3", "0"]]);
    }));
    assert!(g.contacts[1].tangents_given && !g.contacts[0].tangents_given);
    assert_eq!(
        g.contacts[1].tangents,
        [qs(["2", "0", "0"]), qs(["0", "3", "0"])]
    );
    // normal (0,0,1): the smallest |n_i| are x and y (both 0); ties go to the last, y:
    // u = n × e_y = (−1, 0, 0), v = n × u = (0, −1, 0); (u × v)·n = 1 > 0.
    assert_eq!(
        g.contacts[0].tangents,
        [qs(["-1", "0", "0"]), qs(["0", "-1", "0"])]
    );
}

#[test]
fn frictionless_contacts_and_per_contact_mu_read() {
    let g = spatial(&tripod_with(|v| {
        v["contacts"][0]["frictionless"] = json!(true);
        v["contacts"][1]["frictionless"] = json!(false);
        v["contacts"][1]["friction"] = json!("3");
    }));
    assert!(g.contacts[0].frictionless && !g.contacts[1].frictionless);
    assert_eq!(g.contacts[0].friction, None);
    assert_eq!(g.mu(1), Some(&q("3")));
    assert_eq!(g.mu(2), Some(&q("1/2")));
    // μ is not required by the reader (the planar reader does not require it either:
    // the commands that need it say so)
    let no_mu = spatial(&tripod_with(|v| {
        v.as_object_mut().unwrap().remove("friction");
    }));
    assert_eq!(no_mu.mu(0), None);
}

#[test]
fn preload_force_is_converted_exactly_to_the_frame() {
    // n1 = (1,1,0): smallest |n_i| is z: u1 = n × e_z = (1,−1,0), v1 = n × u1 = (0,0,−2).
    // f1 = (3,1,4): α_u = f·u/|u|² = 2/2 = 1, α_v = f·v/|v|² = −8/4 = −2, α_n = f·n/|n|² = 4/2 = 2
    // (check: 1·(1,−1,0) − 2·(0,0,−2) + 2·(1,1,0) = (3,1,4)).
    // n2 = (−1,−1,0): u2 = (−1,1,0), v2 = (0,0,−2); f2 = −f1: α = (1, 2, 2).
    // Both at the origin, opposite forces: in equilibrium.
    let text = json!({
        "dimension": 3,
        "contacts": [
            {"position": ["0", "0", "0"], "normal": ["1", "1", "0"]},
            {"position": ["0", "0", "0"], "normal": ["-1", "-1", "0"]}
        ],
        "wrench": ["0", "0", "0", "0", "0", "0"],
        "preload": [{"force": ["3", "1", "4"]}, {"force": ["-3", "-1", "-4"]}]
    })
    .to_string();
    let g = spatial(&text);
    assert_eq!(
        g.preload,
        Some(vec![qs(["1", "-2", "2"]), qs(["1", "2", "2"])])
    );
}

#[test]
fn dimension_key_and_inference() {
    // declared 3 with an otherwise inferable file: same grasp
    let declared = spatial(&tripod_with(|v| v["dimension"] = json!(3)));
    let inferred = spatial(&tripod().to_string());
    assert_eq!(declared, inferred);
    assert_eq!(
        spatial(&tripod_with(|v| v["dimension"] = json!("3"))),
        inferred
    );
    // a planar file may say "dimension": 2 and reads as without it
    let ex3 = std::fs::read_to_string(root().join("fixtures/paper/example3.json")).unwrap();
    let mut v: Value = serde_json::from_str(&ex3).unwrap();
    v["dimension"] = json!(2);
    let planar = parse_grasp(&ex3).unwrap();
    assert_eq!(parse_grasp(&v.to_string()), Ok(planar.clone()));
    assert_eq!(parse_any(&v.to_string()), Ok(AnyGrasp::Planar(planar)));
}

// ---------------------------------------------------------------- errors

#[test]
fn dimension_errors() {
    assert_eq!(
        err(&tripod_with(|v| v["dimension"] = json!(4))),
        "dimension: expected 2 or 3, found `4`"
    );
    assert_eq!(
        err(&tripod_with(|v| v["dimension"] = json!(true))),
        "dimension: expected 2 or 3, found a boolean"
    );
    // a 3-D file read by the planar reader, and a planar one by the 3-D reader
    assert_eq!(
        parse_grasp(&tripod_with(|v| v["dimension"] = json!(3)))
            .unwrap_err()
            .to_string(),
        "dimension: a three-dimensional file (docs/spatial.md); this reads planar files only"
    );
    let ex3 = std::fs::read_to_string(root().join("fixtures/paper/example3.json")).unwrap();
    let mut v: Value = serde_json::from_str(&ex3).unwrap();
    v["dimension"] = json!(2);
    assert_eq!(
        parse_grasp3(&v.to_string()).unwrap_err().to_string(),
        "dimension: a planar file (docs/format.md); this reads three-dimensional files only"
    );
}

#[test]
fn mixed_dimensions_name_the_first_disagreeing_field() {
    assert_eq!(
        err(&tripod_with(
            |v| v["contacts"][1]["position"] = json!(["0", "1"])
        )),
        "contacts[1].position: expected 3 numbers, found 2: planar and spatial vectors mixed \
         in one file (it is three-dimensional: contacts[0].position has 3 numbers)"
    );
    // the first disagreeing field in reading order: contact 0's normal before the wrench
    assert_eq!(
        err(&tripod_with(|v| {
            v["contacts"][0]["normal"] = json!(["0", "1"]);
            v["force"] = json!(["0", "1"]);
        })),
        "contacts[0].normal: expected 3 numbers, found 2: planar and spatial vectors mixed \
         in one file (it is three-dimensional: contacts[0].position has 3 numbers)"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["dimension"] = json!(3);
            v.as_object_mut().unwrap().remove("force");
            v.as_object_mut().unwrap().remove("at");
            v["wrench"] = json!(["0", "0", "1"]);
        })),
        "wrench: expected 6 numbers, found 3: planar and spatial vectors mixed in one file \
         (it is three-dimensional: `dimension` is 3)"
    );
    assert_eq!(
        err(&tripod_with(|v| v["at"] = json!(["0", "0"]))),
        "at: expected 3 numbers, found 2: planar and spatial vectors mixed in one file \
         (it is three-dimensional: contacts[0].position has 3 numbers)"
    );
    assert_eq!(
        err(&tripod_with(
            |v| v["contacts"][2]["position"] = json!(["0", "1", "2", "3"])
        )),
        "contacts[2].position: expected 3 numbers, found 4"
    );
    // declared 3 while the first position is planar: that position is the disagreeing field
    let mut v = tripod();
    v["dimension"] = json!(3);
    v["contacts"][0]["position"] = json!(["2", "0"]);
    assert_eq!(
        err(&v.to_string()),
        "contacts[0].position: expected 3 numbers, found 2: planar and spatial vectors mixed \
         in one file (it is three-dimensional: `dimension` is 3)"
    );
    // a planar file whose second contact is spatial keeps the planar reader's error
    let planar = json!({
        "contacts": [
            {"position": ["0", "-1"], "normal": ["0", "1"]},
            {"position": ["0", "1", "0"], "normal": ["0", "-1"]}
        ],
        "wrench": ["0", "0", "1"]
    })
    .to_string();
    assert_eq!(
        err(&planar),
        "contacts[1].position: expected 2 numbers, found 3"
    );
}

#[test]
fn tangent_frame_errors_name_the_contact() {
    let with = |t: Value| err(&tripod_with(|v| v["contacts"][1]["tangents"] = t));
    assert_eq!(
        with(json!([["0", "0", "0"], ["0", "1", "0"]])),
        "contacts[1].tangents[0]: the tangent u is the zero vector"
    );
    assert_eq!(
        with(json!([["1", "0", "0"], ["0", "0", "0"]])),
        "contacts[1].tangents[1]: the tangent v is the zero vector"
    );
    assert_eq!(
        with(json!([["1", "0", "1"], ["0", "1", "0"]])),
        "contacts[1].tangents[0]: the tangent u is not orthogonal to the normal: u·n = 1"
    );
    assert_eq!(
        with(json!([["1", "0", "0"], ["0", "1", "2"]])),
        "contacts[1].tangents[1]: the tangent v is not orthogonal to the normal: v·n = 2"
    );
    assert_eq!(
        with(json!([["1", "0", "0"], ["1", "1", "0"]])),
        "contacts[1].tangents: the tangents are not orthogonal to each other: u·v = 1"
    );
    // (0,1,0) × (1,0,0) = (0,0,−1): (u × v)·n = −1 for n = (0,0,1)
    assert_eq!(
        with(json!([["0", "1", "0"], ["1", "0", "0"]])),
        "contacts[1].tangents: the frame is left-handed: (u × v)·n = -1 < 0; swap u and v \
         (or negate one)"
    );
    assert_eq!(
        with(json!([["1", "0", "0"]])),
        "contacts[1].tangents: expected two vectors [u, v], found 1"
    );
    assert_eq!(
        with(json!([["1", "0"], ["0", "1", "0"]])),
        "contacts[1].tangents[0]: expected 3 numbers, found 2: planar and spatial vectors \
         mixed in one file (it is three-dimensional: contacts[0].position has 3 numbers)"
    );
    assert_eq!(
        with(json!("x")),
        "contacts[1].tangents: expected an array, found a string"
    );
}

#[test]
fn frictionless_errors() {
    assert_eq!(
        err(&tripod_with(
            |v| v["contacts"][0]["frictionless"] = json!("yes")
        )),
        "contacts[0].frictionless: expected true or false, found a string"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["contacts"][0]["frictionless"] = json!(true);
            v["contacts"][0]["friction"] = json!("1");
        })),
        "contacts[0].friction: a frictionless contact has no friction coefficient: give \
         `friction` or `\"frictionless\": true`, not both"
    );
    // a frictionless contact's preload must be normal
    assert_eq!(
        err(&tripod_with(|v| {
            v["contacts"][0]["frictionless"] = json!(true);
            v["preload"] = json!([
                {"tangential": ["1", "0"], "normal": "1"},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        "preload[0]: contacts[0] is frictionless: its preload must be normal, but its \
         tangential part is (α_u, α_v) = (1, 0)"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["contacts"][0]["frictionless"] = json!(true);
            v["preload"] = json!([
                {"force": ["1", "0", "0"]},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        // contact 0's frame for n = (0,0,1) is u = (−1,0,0), v = (0,−1,0): α_u = −1
        "preload[0]: contacts[0] is frictionless: its preload must be normal, but its \
         tangential part is (α_u, α_v) = (-1, 0)"
    );
}

#[test]
fn preload_errors() {
    // α_n = 1 at contact 0 of the tripod alone: the wrench of (0,0,1) at (2,0,0) is
    // (0, 0, 1, (2,0,0) × (0,0,1)) = (0, 0, 1, 0, −2, 0).
    assert_eq!(
        err(&tripod_with(|v| {
            v["preload"] = json!([
                {"tangential": ["0", "0"], "normal": "1"},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        "preload: the preload is not in equilibrium: its net wrench is (0, 0, 1, 0, -2, 0), not 0"
    );
    assert_eq!(
        err(&tripod_with(
            |v| v["preload"] = json!([{"force": ["0", "0", "0"]}])
        )),
        "preload: one entry per contact: 3 contacts, 1 preload entries"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["preload"] = json!([
                {"tangential": ["0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        "preload[0].tangential: expected 2 numbers, found 1"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["preload"] = json!([
                {"tangential": ["0", "0"]},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        "preload[0].normal: missing field (or give `force`)"
    );
    assert_eq!(
        err(&tripod_with(|v| {
            v["preload"] = json!([
                {"force": ["0", "0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"},
                {"tangential": ["0", "0"], "normal": "0"}
            ]);
        })),
        "preload[0]: give either `force` or `tangential` + `normal`, not both"
    );
    // zero preload: in equilibrium
    let g = spatial(&tripod_with(|v| {
        v["preload"] = json!([{"force": ["0", "0", "0"]}, {"force": ["0", "0", "0"]},
                              {"tangential": ["0", "0"], "normal": "0"}]);
    }));
    assert!(g.preload.unwrap().iter().flatten().all(|x| x.is_zero()));
}

#[test]
fn friction_pyramid_is_an_integer_from_3_to_64() {
    for (ok, n) in [(json!(3), 3), (json!(64), 64), (json!("8"), 8)] {
        assert_eq!(
            spatial(&tripod_with(|v| v["friction_pyramid"] = ok)).friction_pyramid,
            Some(n)
        );
    }
    for (bad, shown) in [
        (json!(2), "2"),
        (json!(65), "65"),
        (json!(3.5), "3.5"),
        (json!("-4"), "-4"),
    ] {
        assert_eq!(
            err(&tripod_with(|v| v["friction_pyramid"] = bad)),
            format!(
                "friction_pyramid: expected an integer from 3 to 64 (the pyramid's sides), found `{shown}`"
            )
        );
    }
    assert_eq!(
        err(&tripod_with(|v| v["friction_pyramid"] = json!([8]))),
        "friction_pyramid: expected an integer from 3 to 64, found an array"
    );
}

#[test]
fn stiffness_keys_are_refused_pointing_to_the_docs() {
    for key in ["stiffness", "stiffness_ratio"] {
        let e = err(&tripod_with(|v| v[key] = json!("2")));
        assert_eq!(
            e,
            format!(
                "{key}: stiffness knowledge is not supported for three-dimensional grasps: the \
                 3-D commands bound over all stiffnesses (docs/spatial.md, \"Input file\")"
            )
        );
    }
}

#[test]
fn unknown_keys_suggest_the_closest() {
    assert_eq!(
        err(&tripod_with(|v| v["friction_pyramd"] = json!(8))),
        "friction_pyramd: unknown key `friction_pyramd` (did you mean `friction_pyramid`?); \
         allowed: name, dimension, contacts, wrench, force, at, wrenches, wrench_box, friction, \
         friction_pyramid, preload"
    );
    assert_eq!(
        err(&tripod_with(|v| v["contacts"][0]["tangent"] = json!([]))),
        "contacts[0].tangent: unknown key `tangent` (did you mean `tangents`?); allowed: \
         position, normal, tangents, friction, frictionless"
    );
    assert_eq!(
        err(&tripod_with(
            |v| v["contacts"][0]["frictionles"] = json!(true)
        )),
        "contacts[0].frictionles: unknown key `frictionles` (did you mean `frictionless`?); \
         allowed: position, normal, tangents, friction, frictionless"
    );
}

/// A planar file and its 3-D twin (z = 0 appended to every vector, wrenches (f, 0, 0, 0, τ)
/// — by position, so that a broken value stays broken) give the same error.
fn same_error_as_planar(planar: Value, spatial3: Value) {
    let e2: InputError = parse_grasp(&planar.to_string()).unwrap_err();
    let e3: InputError = parse_any(&spatial3.to_string()).unwrap_err();
    assert_eq!(e2, e3, "planar {planar}\nspatial {spatial3}");
}

fn planar_base() -> Value {
    json!({
        "contacts": [
            {"position": ["0", "-1"], "normal": ["0", "1"]},
            {"position": ["0", "1"], "normal": ["0", "-1"]}
        ],
        "wrench": ["1", "0", "0"]
    })
}
fn spatial_base() -> Value {
    json!({
        "dimension": 3,
        "contacts": [
            {"position": ["0", "-1", "0"], "normal": ["0", "1", "0"]},
            {"position": ["0", "1", "0"], "normal": ["0", "-1", "0"]}
        ],
        "wrench": ["1", "0", "0", "0", "0", "0"]
    })
}

#[test]
fn shared_checks_give_the_planar_errors() {
    let both = |edit2: &dyn Fn(&mut Value), edit3: &dyn Fn(&mut Value)| {
        let (mut a, mut b) = (planar_base(), spatial_base());
        edit2(&mut a);
        edit3(&mut b);
        same_error_as_planar(a, b);
    };
    let same = |edit: &dyn Fn(&mut Value)| both(edit, edit);
    same(&|v| v["friction"] = json!("-1/2"));
    same(&|v| v["contacts"][1]["friction"] = json!("-1"));
    same(&|v| v["friction"] = json!("1/0"));
    same(&|v| v["friction"] = json!("1e999999999"));
    same(&|v| v["friction"] = json!("x".repeat(5000)));
    same(&|v| v["friction"] = json!(null));
    same(&|v| v["name"] = json!(3));
    same(&|v| v["contacts"] = json!([]));
    same(&|v| v["contacts"] = json!("two"));
    same(&|v| {
        v.as_object_mut().unwrap().remove("contacts");
    });
    same(&|v| v["contacts"][0] = json!(1));
    same(&|v| {
        v["contacts"][0].as_object_mut().unwrap().remove("normal");
    });
    same(&|v| v["contacts"][0]["position"][0] = json!("sqrt(-1)"));
    same(&|v| v["contacts"][0]["position"][0] = json!(true));
    same(&|v| {
        v.as_object_mut().unwrap().remove("wrench");
    });
    same(&|v| v["wrenches"] = json!([]));
    same(&|v| {
        v.as_object_mut().unwrap().remove("wrench");
        v["wrenches"] = json!([]);
    });
    same(&|v| {
        v.as_object_mut().unwrap().remove("wrench");
        v["at"] = json!([]);
    });
    same(&|v| {
        v.as_object_mut().unwrap().remove("wrench");
        v["wrench_box"] = json!({"centre": []});
    });
    same(&|v| v["preload"] = json!("none"));
    same(&|v| v["preload"] = json!([{"force": [], "x": 1}, {}]));
    // zero normal
    both(&|v| v["contacts"][1]["normal"] = json!(["0", "0"]), &|v| {
        v["contacts"][1]["normal"] = json!(["0", "0", "0"])
    });
    // mixed radicands
    both(
        &|v| {
            v["contacts"][0]["position"][0] = json!("sqrt(2)");
            v["contacts"][1]["position"][0] = json!("sqrt(3)");
        },
        &|v| {
            v["contacts"][0]["position"][0] = json!("sqrt(2)");
            v["contacts"][1]["position"][0] = json!("sqrt(3)");
        },
    );
    // too many contacts
    both(
        &|v| {
            v["contacts"] = json!(vec![
                json!({"position": ["0", "0"], "normal": ["0", "1"]});
                MAX_CONTACTS + 1
            ])
        },
        &|v| {
            v["contacts"] = json!(vec![
                json!({"position": ["0", "0", "0"], "normal": ["0", "1", "0"]});
                MAX_CONTACTS + 1
            ])
        },
    );
    // a negative half width
    both(
        &|v| {
            v.as_object_mut().unwrap().remove("wrench");
            v["wrench_box"] = json!({"center": ["0", "0", "0"], "half_width": ["0", "-1", "0"]});
        },
        &|v| {
            v.as_object_mut().unwrap().remove("wrench");
            v["wrench_box"] = json!({"center": ["0", "0", "0", "0", "0", "0"],
                                     "half_width": ["0", "-1", "0", "0", "0", "0"]});
        },
    );
    // JSON syntax and the top level
    for text in ["{", "[1]", "{\"a\": 1, \"a\": 2}", ""] {
        assert_eq!(
            parse_any(text).map(|_| ()),
            parse_grasp(text).map(|_| ()),
            "{text:?}"
        );
    }
}

#[test]
fn exactly_one_contact_limit_each_side() {
    let at_limit = json!(vec![
        json!({"position": ["0", "0", "0"], "normal": ["0", "1", "0"]});
        MAX_CONTACTS
    ]);
    let mut v = spatial_base();
    v["contacts"] = at_limit;
    assert_eq!(spatial(&v.to_string()).contacts.len(), MAX_CONTACTS);
}

// ---------------------------------------------------------------- planar through parse_any

#[test]
fn planar_fixtures_parse_identically_through_parse_any() {
    let mut files = Vec::new();
    json_files(&root().join("fixtures"), &mut files);
    assert!(files.len() >= 17, "{files:?}");
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        let planar = parse_grasp(&text);
        assert!(planar.is_ok(), "{}: {planar:?}", f.display());
        assert_eq!(
            parse_any(&text),
            planar.map(AnyGrasp::Planar),
            "{}",
            f.display()
        );
    }
}

// ---------------------------------------------------------------- default frame

fn small() -> impl Strategy<Value = i64> {
    -30i64..=30
}

proptest! {
    #[test]
    fn default_frame_is_orthogonal_and_right_handed(x in small(), y in small(), z in small()) {
        prop_assume!((x, y, z) != (0, 0, 0));
        let n = [x, y, z].map(Rational::from_i64);
        let [u, v] = default_tangents(&n);
        let d = polybound_model::spatial::dot;
        prop_assert!(d(&u, &n).is_zero());
        prop_assert!(d(&v, &n).is_zero());
        prop_assert!(d(&u, &v).is_zero());
        prop_assert!(d(&u, &u).is_positive() && d(&v, &v).is_positive());
        // u × v = |u|² n (right-handed, and how long)
        let c = polybound_model::spatial::cross(&u, &v);
        prop_assert!(d(&c, &n).is_positive());
        let uu = d(&u, &u);
        prop_assert_eq!(c, n.clone().map(|ni| ni * &uu));
    }

    #[test]
    fn planar_normals_keep_the_planar_tangent(x in small(), y in small()) {
        prop_assume!((x, y) != (0, 0));
        let n = [x, y, 0].map(Rational::from_i64);
        let [u, _] = default_tangents(&n);
        prop_assert_eq!(u, [y, -x, 0].map(Rational::from_i64));
    }
}
