//! Unit tests of the spatial verifier (crates/verify/src/spatial/).
//!
//! A certificate written by `polybound_core::spatial_certificate` verifies, and every
//! single tampering is caught (dev-dependency only: the library never calls the core).
use super::*;
use polybound_model::spatial::{default_tangents, Contact3, Grasp3, WrenchSet6};

fn q(p: i64, d: i64) -> Quadratic {
    Quadratic::from_rational(Rational::new(p.into(), d.into()))
}
fn v3(a: i64, b: i64, c: i64) -> [Quadratic; 3] {
    [q(a, 1), q(b, 1), q(c, 1)]
}
fn contact(p: [Quadratic; 3], n: [Quadratic; 3]) -> Contact3<Quadratic> {
    Contact3 {
        tangents: default_tangents(&n),
        position: p,
        normal: n,
        tangents_given: false,
        friction: None,
        frictionless: false,
    }
}
fn w6(v: [i64; 6]) -> [Quadratic; 6] {
    v.map(|x| q(x, 1))
}

/// squeeze4 (fixtures3d/signoff): the cube [-1,1]³ held at its four side faces, μ = 1/2,
/// gravity and a sideways push, preload α_n = `n` at every contact (opposite pairs
/// cancel: in equilibrium).
fn squeeze4(n: i64, pyramid: Option<u32>) -> Grasp3<Quadratic> {
    Grasp3 {
        name: Some("squeeze4".into()),
        contacts: vec![
            contact(v3(1, 0, 0), v3(-1, 0, 0)),
            contact(v3(-1, 0, 0), v3(1, 0, 0)),
            contact(v3(0, 1, 0), v3(0, -1, 0)),
            contact(v3(0, -1, 0), v3(0, 1, 0)),
        ],
        wrench: WrenchSet6::Hull(vec![w6([0, 0, -1, 0, 0, 0]), w6([1, 0, -2, 0, 0, 1])]),
        friction: Some(q(1, 2)),
        preload: Some(vec![[q(0, 1), q(0, 1), q(n, 1)]; 4]),
        friction_pyramid: pyramid,
        radicand: None,
    }
}

/// The tripod with a frictionless fourth contact pushing down from above at the
/// centroid: gravity plus a sideways push; no preload.
fn tripod_with_lid() -> Grasp3<Quadratic> {
    let mut lid = contact(v3(0, 0, 1), v3(0, 0, -1));
    lid.frictionless = true;
    Grasp3 {
        name: None,
        contacts: vec![
            contact(v3(2, 0, 0), v3(0, 0, 1)),
            contact(v3(-1, 1, 0), v3(0, 0, 1)),
            contact(v3(-1, -1, 0), v3(0, 0, 1)),
            lid,
        ],
        wrench: WrenchSet6::Single([q(1, 4), q(0, 1), q(-1, 1), q(0, 1), q(0, 1), q(0, 1)]),
        friction: Some(q(1, 2)),
        preload: None,
        friction_pyramid: None,
        radicand: None,
    }
}

fn cert(g: &Grasp3<Quadratic>) -> Value {
    polybound_core::spatial_certificate::certificate3_value(g).expect("certificate")
}

fn outcome(v: &Value) -> Result<Verdict, Unreadable> {
    verify3(&serde_json::to_string(v).unwrap())
}

fn valid(v: &Value) -> Summary {
    match outcome(v) {
        Ok(Verdict::Valid(s)) => s,
        other => panic!("expected a valid certificate, got {other:?}"),
    }
}

fn assert_invalid(v: &Value, what: &str) {
    match outcome(v) {
        Ok(Verdict::Invalid(_)) => {}
        other => panic!("{what}: expected invalid, got {other:?}"),
    }
}

/// Adds 1 to the exact value at `v[path…]`.
fn bump(v: &mut Value) {
    let s = v.as_str().unwrap();
    let x = parse_value(s).unwrap().value + Quadratic::from_rational(Rational::from_i64(1));
    *v = Value::String(x.to_string());
}

#[test]
fn valid_certificates_verify() {
    for (g, verdict) in [
        (squeeze4(10, None), "pass"),
        (squeeze4(10, Some(8)), "pass"),
        (squeeze4(0, None), "fail"),
        (tripod_with_lid(), "fail"),
    ] {
        let c = cert(&g);
        assert_eq!(c["verdict"], verdict);
        let s = valid(&c);
        assert_eq!(s.verdict, verdict);
        assert_eq!(s.vertices, c["vertices"].as_array().unwrap().len());
        assert!(s.bases >= s.vertices, "every vertex comes from some basis");
    }
}

#[test]
fn every_changed_vertex_value_is_caught() {
    let c = cert(&squeeze4(10, None));
    let nv = c["vertices"].as_array().unwrap().len();
    for i in 0..nv {
        for j in 0..12 {
            let mut t = c.clone();
            bump(&mut t["vertices"][i]["force_change"][j]);
            assert_invalid(&t, &format!("vertices[{i}].force_change[{j}]"));
        }
    }
}

#[test]
fn every_dropped_vertex_and_a_duplicate_are_caught() {
    for g in [squeeze4(10, None), tripod_with_lid()] {
        let c = cert(&g);
        let nv = c["vertices"].as_array().unwrap().len();
        assert!(nv >= 2);
        for i in 0..nv {
            let mut t = c.clone();
            t["vertices"].as_array_mut().unwrap().remove(i);
            // Indices into `vertices` (…_at, witness) may then point elsewhere; the
            // certificate must be invalid either way.
            assert_invalid(&t, &format!("dropped vertex {i}"));
        }
        let mut t = c.clone();
        let first = t["vertices"][0].clone();
        t["vertices"].as_array_mut().unwrap().push(first);
        assert_invalid(&t, "duplicated vertex");
    }
}

#[test]
fn changed_verdict_witness_and_mu_are_caught() {
    let pass = cert(&squeeze4(10, None));
    let fail = cert(&tripod_with_lid());
    let mut t = pass.clone();
    t["verdict"] = "fail".into();
    assert_invalid(&t, "pass → fail");
    let mut t = fail.clone();
    t["verdict"] = "pass".into();
    assert_invalid(&t, "fail → pass, witness kept");
    t["witness"] = Value::Null;
    assert_invalid(&t, "fail → pass, witness dropped");
    let mut t = pass.clone();
    t["witness"] = fail["witness"].clone();
    assert_invalid(&t, "a witness on a passing certificate");
    let mut t = fail.clone();
    bump(&mut t["witness"]["value"]);
    assert_invalid(&t, "witness value");
    let mut t = fail.clone();
    t["witness"]["inequality"] = "face 1".into();
    assert_invalid(&t, "witness inequality");
    // μ changed in the list only, then in the grasp too (the verdict follows the grasp:
    // μ = 0 makes the squeeze fail, the certificate still says pass).
    for i in 0..4 {
        let mut t = pass.clone();
        t["friction"][i] = "1/3".into();
        assert_invalid(&t, "friction list");
        t["grasp"]["contacts"][i]["friction"] = "1/3".into();
        valid(&t); // consistent, and still passing with μ = 1/3 at one contact
        t["friction"][i] = "0".into();
        t["grasp"]["contacts"][i]["friction"] = "0".into();
        assert_invalid(&t, "μ = 0 makes it fail");
    }
    let mut t = pass.clone();
    t["cones"][0] = "pyramid 8".into();
    assert_invalid(&t, "cone name");
    let mut t = pass.clone();
    bump(&mut t["preload"][1][2]);
    assert_invalid(&t, "preload");
    let mut t = pass.clone();
    t["rank"] = 5.into();
    assert_invalid(&t, "rank");
    let mut t = pass.clone();
    bump(&mut t["contacts"][2]["min_normal_change"]);
    assert_invalid(&t, "extreme");
    let mut t = pass.clone();
    bump(&mut t["wrench_vertices"][1][0]);
    assert_invalid(&t, "wrench vertex");
    let mut t = pass.clone();
    t["grasp"]["contacts"][0]["tangents"][0] = serde_json::json!(["0", "1", "1"]);
    assert_invalid(&t, "a frame not orthogonal to its normal");
    let mut t = pass.clone();
    bump(&mut t["grasp"]["contacts"][3]["position"][2]);
    assert_invalid(&t, "a moved contact");
}

#[test]
fn pyramid_directions_are_checked() {
    let c = cert(&squeeze4(10, Some(8)));
    assert_eq!(c["cones"][0], "pyramid 8");
    let mut t = c.clone();
    t["pyramid_directions"].as_array_mut().unwrap().swap(2, 3);
    assert_invalid(&t, "directions out of order");
    let mut t = c.clone();
    t["pyramid_directions"][1] = serde_json::json!(["1/2", "1/2"]);
    assert_invalid(&t, "a direction off the circle");
    let mut t = c.clone();
    t["pyramid_directions"].as_array_mut().unwrap().pop();
    assert_invalid(&t, "a direction missing");
    // Without preload the weight hangs on friction alone: the pyramid fails, the
    // witness a face (no value: the verifier tests its sign) or a separation.
    let f = cert(&squeeze4(0, Some(8)));
    assert_eq!(f["verdict"], "fail");
    valid(&f);
    let name = f["witness"]["inequality"].as_str().unwrap().to_string();
    if let Some(j) = name.strip_prefix("face ") {
        assert!(f["witness"]["value"].is_null());
        let other = j.parse::<usize>().unwrap() % 8 + 1;
        let mut t = f.clone();
        t["witness"]["value"] = "-1".into();
        assert_invalid(&t, "a value for a face");
        // Another face may be violated too; a face that holds is caught.
        let mut t = f.clone();
        t["witness"]["inequality"] = format!("face {other}").into();
        if outcome(&t) != outcome(&f) {
            assert_invalid(&t, "a face that holds");
        }
    }
}

#[test]
fn a_certificate_in_q_sqrt_2_verifies_and_its_field_is_checked() {
    let mut g = squeeze4(10, None);
    g.friction = Some(Quadratic::new(
        Rational::from_i64(0),
        Rational::new(1.into(), 2.into()),
        2,
    ));
    g.radicand = Some(2);
    let c = cert(&g);
    assert_eq!(c["field"], "Q(sqrt(2))");
    assert_eq!(c["friction"][0], "1/2*sqrt(2)");
    assert_eq!(valid(&c).verdict, "pass");
    let mut t = c.clone();
    t["field"] = "Q".into();
    assert_invalid(&t, "field Q with a sqrt(2) value");
    let mut t = c.clone();
    t["field"] = "Q(sqrt(3))".into();
    assert_invalid(&t, "the wrong radicand");
}

#[test]
fn own_solver_and_enumeration_by_hand() {
    // Bareiss on [[2,0,1],[1,1,0],[0,3,1]] x = (3,2,4) (+ 3 zero rows): x = (1,1,1).
    let r = |v: i64| Rational::from_i64(v);
    let cols: Vec<[Rational; 6]> = vec![
        [r(2), r(1), r(0), r(0), r(0), r(0)],
        [r(0), r(1), r(3), r(0), r(0), r(0)],
        [r(1), r(0), r(1), r(0), r(0), r(0)],
    ];
    let w = [r(-3), r(-2), r(-4), r(0), r(0), r(0)];
    assert_eq!(
        basic(&cols, &[0, 1, 2], &w),
        Some(Ok(vec![r(1), r(1), r(1)]))
    );
    assert_eq!(rank(&cols), 3);
    let w_out = [r(-3), r(-2), r(-4), r(1), r(0), r(0)];
    assert_eq!(basic(&cols, &[0, 1, 2], &w_out), Some(Err(())));
    assert_eq!(basic(&cols, &[0, 0, 2], &w), None, "dependent columns");
    let mut seen = Vec::new();
    each_subset(&[3, 5, 7, 9], 2, |b| {
        seen.push(b.to_vec());
        Ok::<(), ()>(())
    })
    .unwrap();
    assert_eq!(seen.len(), 6); // C(4, 2)
    assert_eq!(seen[0], vec![3, 5]);
    assert_eq!(seen[5], vec![7, 9]);
    // sign(1 − √2) < 0, sign(3 − √2 − √3) < 0 (3.146… > 3), sign(4 − √2 − √3) > 0.
    assert_eq!(sign_root(&r(1), &r(-1), &r(2)), Ordering::Less);
    assert_eq!(
        sign_two_roots(&r(3), &r(-1), &r(2), &r(-1), &r(3)),
        Ordering::Less
    );
    assert_eq!(
        sign_two_roots(&r(4), &r(-1), &r(2), &r(-1), &r(3)),
        Ordering::Greater
    );
}
