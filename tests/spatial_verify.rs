//! `verify` on three-dimensional certificates through the binary: a certificate of every
//! 3-D sign-off fixture verifies (exit 0), every single tampering — a changed vertex value,
//! a dropped vertex, a changed verdict, a changed μ — exits 1 naming the field, and an
//! unreadable certificate exits 2. Certificates come from
//! `polybound_core::spatial_certificate::write_certificate3` (and once from
//! `check --certificate`, end to end).

use crate::support;

use serde_json::Value;
use std::path::Path;
use support::{polybound, root, scratch_dir, stdout};

/// The certificate of a fixture, as JSON.
fn certificate(fixture: &str) -> Value {
    let text = std::fs::read_to_string(root().join(fixture)).unwrap();
    let g = polybound_model::spatial::parse_grasp3(&text).expect("a 3-D fixture");
    let c = polybound_core::spatial_certificate::write_certificate3(&g).expect("certificate");
    serde_json::from_str(&c).unwrap()
}

/// `verify` on `cert` written to `dir/name.json`: (exit code, JSON report).
fn verify(dir: &Path, name: &str, cert: &Value) -> (i32, Value) {
    let path = dir.join(format!("{name}.json"));
    std::fs::write(&path, serde_json::to_string_pretty(cert).unwrap()).unwrap();
    let o = polybound(&["verify", path.to_str().unwrap(), "--json"]);
    let code = o.status.code().unwrap();
    let report = serde_json::from_str(&stdout(&o)).unwrap_or(Value::Null);
    (code, report)
}

/// Adds 1 to an exact value.
fn bump(v: &mut Value) {
    let x = polybound_exact::parse_value(v.as_str().unwrap())
        .unwrap()
        .value;
    let one = polybound_exact::Quadratic::from_rational(polybound_exact::Rational::from_integer(
        1.into(),
    ));
    *v = Value::String((x + one).to_string());
}

const FIXTURES: [&str; 5] = [
    "fixtures3d/signoff/squeeze4-preload-10-passes.json",
    "fixtures3d/signoff/squeeze4-preload-1-100-fails.json",
    "fixtures3d/signoff/squeeze4-pyramid8-preload-10-passes.json",
    "fixtures3d/signoff/squeeze4-wrench-box-preload-10-passes.json",
    "fixtures3d/tripod.json",
];

#[test]
fn every_fixture_certificate_verifies() {
    let dir = scratch_dir("spatial-verify-valid");
    for (i, f) in FIXTURES.iter().enumerate() {
        let c = certificate(f);
        let (code, r) = verify(&dir, &format!("c{i}"), &c);
        assert_eq!(code, 0, "{f}: {r}");
        assert_eq!(r["valid"], true);
        assert_eq!(r["verdict"], c["verdict"]);
        assert_eq!(r["vertices"], c["vertices"].as_array().unwrap().len());
        // The fixture names say pass or fail (fixtures3d/signoff/README.md).
        let expect = if f.contains("fails") { "fail" } else { "pass" };
        if f.contains("signoff/") {
            assert_eq!(c["verdict"], expect, "{f}");
        }
        // The readable line says what was re-derived, and no least preload scale (a 3-D
        // certificate carries none).
        let path = dir.join(format!("c{i}.json"));
        let o = polybound(&["verify", path.to_str().unwrap()]);
        let text = String::from_utf8_lossy(&o.stdout);
        assert!(
            text.contains("extremes and verdict re-derived (three-dimensional)"),
            "{text}"
        );
        assert!(!text.contains("min_preload_scale"), "{text}");
    }
}

#[test]
fn every_changed_vertex_value_and_every_dropped_vertex_exit_1() {
    let dir = scratch_dir("spatial-verify-vertices");
    let c = certificate("fixtures3d/signoff/squeeze4-preload-10-passes.json");
    let n = c["vertices"].as_array().unwrap().len();
    assert!(n >= 2);
    for i in 0..n {
        // One coordinate per vertex keeps the run short; the unit tests of crates/verify
        // change every coordinate of every vertex.
        let j = i % 12;
        let mut t = c.clone();
        bump(&mut t["vertices"][i]["force_change"][j]);
        let (code, r) = verify(&dir, "changed", &t);
        assert_eq!(code, 1, "vertices[{i}].force_change[{j}]: {r}");
        assert_eq!(r["valid"], false);
        let reason = r["reason"].as_str().unwrap();
        assert!(reason.contains("vertices"), "{reason}");

        let mut t = c.clone();
        t["vertices"].as_array_mut().unwrap().remove(i);
        let (code, r) = verify(&dir, "dropped", &t);
        assert_eq!(code, 1, "dropped vertex {i}: {r}");
    }
}

#[test]
fn changed_verdict_and_mu_exit_1_and_unreadable_exits_2() {
    let dir = scratch_dir("spatial-verify-verdict");
    let pass = certificate("fixtures3d/signoff/squeeze4-preload-10-passes.json");
    let fail = certificate("fixtures3d/signoff/squeeze4-preload-1-100-fails.json");
    assert_eq!(fail["verdict"], "fail");

    let mut t = pass.clone();
    t["verdict"] = "fail".into();
    let (code, r) = verify(&dir, "t", &t);
    assert_eq!(code, 1);
    assert!(r["reason"].as_str().unwrap().starts_with("verdict"), "{r}");

    let mut t = fail.clone();
    t["verdict"] = "pass".into();
    t["witness"] = Value::Null;
    assert_eq!(
        verify(&dir, "t", &t).0,
        1,
        "a failing grasp certified as passing"
    );

    for i in 0..4 {
        let mut t = pass.clone();
        t["friction"][i] = "1/3".into();
        let (code, r) = verify(&dir, "t", &t);
        assert_eq!(code, 1);
        assert!(
            r["reason"]
                .as_str()
                .unwrap()
                .starts_with(&format!("friction[{i}]")),
            "{r}"
        );
        // μ = 0 consistently in the grasp and the list: the squeeze now fails at contact i.
        t["friction"][i] = "0".into();
        t["grasp"]["contacts"][i]["friction"] = "0".into();
        assert_eq!(verify(&dir, "t", &t).0, 1);
    }

    let path = dir.join("broken.json");
    std::fs::write(
        &path,
        "{\"format\": \"polybound-certificate\", \"dimension\": 3,",
    )
    .unwrap();
    assert_eq!(
        polybound(&["verify", path.to_str().unwrap()]).status.code(),
        Some(2)
    );
    let mut t = pass.clone();
    t["version"] = 7.into();
    assert_eq!(verify(&dir, "t", &t).0, 2, "unknown version");
    let mut t = pass.clone();
    t["vertices"][0]["force_change"][0] = "1/0".into();
    assert_eq!(verify(&dir, "t", &t).0, 2, "a value outside the grammar");
}

#[test]
fn check_certificate_end_to_end() {
    let dir = scratch_dir("spatial-verify-e2e");
    let cert = dir.join("cert.json");
    let o = polybound(&[
        "check",
        "fixtures3d/signoff/squeeze4-pyramid8-preload-10-passes.json",
        "--certificate",
        cert.to_str().unwrap(),
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = polybound(&["verify", cert.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", stdout(&o));
    assert!(
        stdout(&o).contains("valid certificate: verdict pass"),
        "{}",
        stdout(&o)
    );
}
