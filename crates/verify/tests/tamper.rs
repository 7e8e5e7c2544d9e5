//! Certificates made by the engine verify; every kind of tampering is rejected with a
//! reason naming the field. (polybound-core is a dev-dependency only, to make certificates.)

use polybound_model::parse_grasp;
use polybound_verify::{verify, Verdict};
use serde_json::Value;

fn certificate(fixture: &str) -> Value {
    let path = format!(
        "{}/../../fixtures/signoff/{fixture}",
        env!("CARGO_MANIFEST_DIR")
    );
    let text = std::fs::read_to_string(path).unwrap();
    let g = parse_grasp(&text).unwrap();
    let out = polybound_core::check_report(&g, &Default::default()).unwrap();
    let mut c = serde_json::to_value(&out.certificate).unwrap();
    c["input"] = serde_json::from_str(&text).unwrap();
    c
}

fn outcome(c: &Value) -> Result<Verdict, String> {
    verify(&serde_json::to_string(c).unwrap()).map_err(|e| e.0)
}

fn invalid(c: &Value) -> String {
    match outcome(c) {
        Ok(Verdict::Invalid(r)) => r,
        other => panic!("expected invalid, got {other:?}"),
    }
}

const FIXTURES: &[&str] = &[
    "example4-downward-force-paper-preload-separates.json",
    "example5-pull-away-mu3-paper-preload-passes.json",
    "example6-drilling-torque-interval-paper-preload-fails.json",
    "milling-fixture-clamp-51kN-passes.json",
];

#[test]
fn engine_certificates_are_valid() {
    for f in FIXTURES {
        let c = certificate(f);
        match outcome(&c) {
            Ok(Verdict::Valid(s)) => {
                assert_eq!(s.vertices, c["vertices"].as_array().unwrap().len());
                assert_eq!(Value::from(s.verdict), c["verdict"]);
            }
            other => panic!("{f}: {other:?}"),
        }
    }
}

/// Every single value of every vertex, changed, is caught; so is every vertex removed.
#[test]
fn every_changed_value_and_every_missing_vertex_is_caught() {
    let c = certificate("example6-drilling-torque-interval-paper-preload-fails.json");
    let n = c["vertices"].as_array().unwrap().len();
    for v in 0..n {
        for j in 0..4 {
            let mut t = c.clone();
            let old = t["vertices"][v]["force_change"][j]
                .as_str()
                .unwrap()
                .to_string();
            t["vertices"][v]["force_change"][j] = Value::String(format!("{old}+1"));
            let r = invalid(&t);
            assert!(
                r.starts_with(&format!("vertices[{v}].force_change[{j}]")),
                "{r}"
            );
        }
        let mut t = c.clone();
        t["vertices"].as_array_mut().unwrap().remove(v);
        let r = invalid(&t);
        assert!(r.starts_with("vertices: missing the vertex"), "{r}");
    }
}

#[test]
fn structural_tampering_is_caught() {
    let c = certificate("example4-downward-force-paper-preload-separates.json");
    type Tamper = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Tamper)> = vec![
        (
            "vertices[1]: the same vertex is listed twice",
            Box::new(|t| {
                let v = t["vertices"][0].clone();
                t["vertices"].as_array_mut().unwrap().insert(1, v);
            }),
        ),
        (
            "vertices[0].basis: a basis has 3 columns",
            Box::new(|t| {
                t["vertices"][0]["basis"].as_array_mut().unwrap().pop();
            }),
        ),
        (
            "vertices[0].basis: `x9` is not a coordinate label",
            Box::new(|t| {
                t["vertices"][0]["basis"][0] = "x9".into();
            }),
        ),
        (
            "rank: the grasp matrix has rank 3",
            Box::new(|t| t["rank"] = 2.into()),
        ),
        (
            "field: the input computes in Q(sqrt(2))",
            Box::new(|t| t["field"] = "Q".into()),
        ),
        (
            "friction[1]: the input gives 2",
            Box::new(|t| t["friction"][1] = "3".into()),
        ),
        (
            "preload[0]: the input gives",
            Box::new(|t| t["preload"][0][1] = "1".into()),
        ),
        (
            "vertices[0].wrench_vertex: 2 is not in 1..1",
            Box::new(|t| t["vertices"][0]["wrench_vertex"] = 2.into()),
        ),
        (
            "witness: a failing certificate needs a witness",
            Box::new(|t| t["witness"] = Value::Null),
        ),
        (
            "witness.inequality",
            Box::new(|t| t["witness"]["inequality"] = "f_n > 0".into()),
        ),
        (
            "contacts[1].max_tangential_change: the certificate says 1",
            Box::new(|t| {
                t["contacts"][1]["max_tangential_change"] = "1".into();
            }),
        ),
        (
            "min_preload_scale: the certificate says null, the listed vertices give 10/3",
            Box::new(|t| {
                t["min_preload_scale"] = Value::Null;
            }),
        ),
        (
            "input: the embedded grasp file is not valid: friction",
            Box::new(|t| {
                t["input"]["friction"] = "-2".into();
            }),
        ),
        (
            "min_preload_scale",
            Box::new(|t| {
                // a different friction in the input changes μ, so the listed μ no longer matches
                t["input"]["friction"] = "3".into();
                t["friction"] = serde_json::json!(["3", "3"]);
            }),
        ),
    ];
    for (want, f) in cases {
        let mut t = c.clone();
        f(&mut t);
        let r = invalid(&t);
        assert!(r.contains(want), "wanted {want:?}, got {r:?}");
    }
}

#[test]
fn a_passing_certificate_with_a_witness_or_a_fail_verdict_is_caught() {
    let c = certificate("example5-pull-away-mu3-paper-preload-passes.json");
    let mut t = c.clone();
    t["verdict"] = "fail".into();
    assert!(invalid(&t).starts_with("verdict: the certificate says \"fail\""));
    let mut t = c.clone();
    t["witness"] =
        serde_json::json!({"vertex": 1, "contact": 1, "inequality": "f_n >= 0", "value": "-1"});
    assert_eq!(invalid(&t), "witness: a passing certificate has no witness");
}

#[test]
fn unreadable_certificates() {
    assert_eq!(
        verify("not json").unwrap_err().0,
        "line 1, column 2: expected ident"
    );
    assert!(verify("{}")
        .unwrap_err()
        .0
        .starts_with("not a polybound certificate"));
    let mut c = certificate("example4-downward-force-paper-preload-separates.json");
    c["version"] = 2.into();
    assert!(outcome(&c)
        .unwrap_err()
        .starts_with("version: this polybound reads certificate version 1"));
    let mut c = certificate("example4-downward-force-paper-preload-separates.json");
    c["vertices"][0]["force_change"][0] = "sqrt(".into();
    assert!(outcome(&c)
        .unwrap_err()
        .starts_with("vertices[0].force_change[0]: `sqrt(` is not an exact number"));
}
