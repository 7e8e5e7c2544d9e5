//! `bound` on three-dimensional files end to end (docs/spatial.md "bound"): JSON reports
//! of the fixtures (insta snapshots, reviewed line by line), equilibrium of every reported
//! vertex checked exactly, triangle-embedded against the planar report of the same grasp,
//! `--summary`, the float mirror's counts, the errors (unbalanced wrench) and the size guard.

use crate::support;

use polybound_core::spatial_common::grasp_matrix3;
use polybound_exact::{parse_number, OrderedField, Quadratic};
use polybound_model::spatial::parse_grasp3;
use serde_json::Value;
use support::{polybound, root, stderr, stdout};

fn q(v: &Value) -> Quadratic {
    parse_number(v.as_str().expect("values are strings"))
        .unwrap()
        .value
}

fn vector(v: &Value) -> Vec<Quadratic> {
    v.as_array().unwrap().iter().map(q).collect()
}

fn json_report(file: &str) -> Value {
    let o = polybound(&["bound", file, "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

/// Every vertex (of P̄ and of every piece) and −Ḡ†w satisfy Ḡ y = −w exactly, with Ḡ
/// built from the file independently of the report; the report's frames are the file's.
fn check_equilibrium(file: &str, report: &Value) {
    let text = std::fs::read_to_string(root().join(file)).unwrap();
    let g = parse_grasp3(&text).unwrap();
    let gm = grasp_matrix3(&g);
    let w = vector(&report["wrenches"][0]);
    let mut points: Vec<Vec<Quadratic>> = report["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(vector)
        .collect();
    for p in report["pieces"].as_array().unwrap() {
        points.extend(p["vertices"].as_array().unwrap().iter().map(vector));
    }
    points.push(vector(&report["min_norm_solution"]));
    assert!(points.len() > 1);
    for y in &points {
        assert_eq!(y.len(), 3 * g.contacts.len());
        let back = gm.apply(y);
        for (a, b) in back.iter().zip(&w) {
            assert!((a.clone() + b).is_zero(), "{file}: Ḡy ≠ −w at {y:?}");
        }
    }
    for (i, c) in g.contacts.iter().enumerate() {
        for (t, f) in c
            .tangents
            .iter()
            .zip(report["tangent_frames"][i].as_array().unwrap())
        {
            assert_eq!(&vector(f)[..], &t[..]);
        }
    }
    assert_eq!(report["dimension"], 3);
    assert!(!report["vertices"].as_array().unwrap().is_empty());
}

#[test]
fn tripod_json_report() {
    let r = json_report("fixtures3d/tripod.json");
    check_equilibrium("fixtures3d/tripod.json", &r);
    insta::assert_snapshot!(serde_json::to_string_pretty(&r).unwrap());
}

#[test]
fn triangle_embedded_json_report() {
    let r = json_report("fixtures3d/triangle-embedded.json");
    check_equilibrium("fixtures3d/triangle-embedded.json", &r);
    insta::assert_snapshot!(serde_json::to_string_pretty(&r).unwrap());
}

#[test]
fn box4_json_report_balances() {
    let r = json_report("fixtures3d/box4.json");
    check_equilibrium("fixtures3d/box4.json", &r);
    assert_eq!(r["rank"], 6);
    assert_eq!(r["coordinates"].as_array().unwrap().len(), 12);
}

fn dot(a: &[Quadratic], b: &[Quadratic]) -> Quadratic {
    a.iter()
        .zip(b)
        .fold(Quadratic::zero(), |s, (x, y)| s + x.clone() * y)
}

/// triangle-embedded is fixtures/paper/example3.json in z = 0 plus three frictionless
/// contacts: its 3-D vertices, written in the planar frame (t_i = (n_y, −n_x, 0)), are the
/// planar vertices, whatever tangent frame the 3-D file uses: the planar t coordinate of
/// contact i is (α_u u + α_v v)·t / |t|² and its n coordinate is α_n (same normal); the
/// out-of-plane component (α_u u + α_v v)·e_z and the frictionless contacts' forces vanish.
/// Pieces correspond 1-1 (same count, same dimensions).
#[test]
fn triangle_embedded_reproduces_the_planar_report() {
    let file = "fixtures3d/triangle-embedded.json";
    let r3 = json_report(file);
    let r2 = json_report("fixtures/paper/example3.json");
    let g = parse_grasp3(&std::fs::read_to_string(file).unwrap()).unwrap();
    let to_planar = |y: &Vec<Quadratic>| -> Vec<Quadratic> {
        let mut out = Vec::new();
        for (i, c) in g.contacts.iter().enumerate() {
            let force_t: Vec<Quadratic> = (0..3)
                .map(|a| {
                    y[3 * i].clone() * &c.tangents[0][a] + y[3 * i + 1].clone() * &c.tangents[1][a]
                })
                .collect();
            if c.frictionless {
                assert!(
                    y[3 * i + 2].is_zero(),
                    "frictionless contact {i} carries no force change"
                );
                continue;
            }
            assert!(c.normal[2].is_zero() && c.position[2].is_zero());
            assert!(force_t[2].is_zero(), "out-of-plane force at contact {i}");
            let t = [c.normal[1].clone(), -c.normal[0].clone(), Quadratic::zero()];
            out.push(dot(&force_t, &t) / &dot(&t, &t));
            out.push(y[3 * i + 2].clone());
        }
        out
    };
    let mut v3: Vec<Vec<Quadratic>> = r3["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(vector)
        .map(|y| to_planar(&y))
        .collect();
    v3.sort();
    let mut v2: Vec<Vec<Quadratic>> = r2["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(vector)
        .collect();
    v2.sort();
    assert_eq!(v3, v2);
    let dims = |r: &Value| {
        let mut d: Vec<u64> = r["pieces"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| p["dimension"].as_u64().unwrap())
            .collect();
        d.sort();
        d
    };
    assert_eq!(dims(&r3), dims(&r2));
    // The fixture's frames put u_i along the planar t_i (positive multiple: u_i × t_i = 0,
    // u_i·t_i > 0) for the planar contacts, so signs and facets map letter by letter:
    // (u_i, n_i) → (t_i, n_i), and the pieces come in the same order.
    let planar: Vec<usize> = (0..g.contacts.len())
        .filter(|&i| !g.contacts[i].frictionless)
        .collect();
    for &i in &planar {
        let c = &g.contacts[i];
        let t = [c.normal[1].clone(), -c.normal[0].clone(), Quadratic::zero()];
        let u = &c.tangents[0];
        assert!(polybound_model::spatial::cross(u, &t)
            .iter()
            .all(|x| x.is_zero()));
        assert!(dot(u, &t).is_positive());
    }
    let p3 = r3["pieces"].as_array().unwrap();
    let p2 = r2["pieces"].as_array().unwrap();
    assert_eq!(p3.len(), p2.len());
    for (a, b) in p3.iter().zip(p2) {
        let s3: Vec<char> = a["signs"].as_str().unwrap().chars().collect();
        let mapped: String = planar
            .iter()
            .flat_map(|&i| [s3[3 * i], s3[3 * i + 2]])
            .collect();
        assert_eq!(mapped, b["signs"].as_str().unwrap());
        let facets: Vec<String> = a["facets"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_str().unwrap().replace('u', "t"))
            .collect();
        let expect: Vec<String> = b["facets"]
            .as_array()
            .unwrap()
            .iter()
            .map(|f| f.as_str().unwrap().to_string())
            .collect();
        assert_eq!(facets, expect);
        assert_eq!(a["dimension"], b["dimension"]);
    }
    assert_eq!(
        r3["topes"].as_u64().unwrap() % r2["topes"].as_u64().unwrap(),
        0
    );
    // U is larger in 3-D: the six out-of-plane coordinates (v1..v3 and the frictionless
    // normals) add 6 dimensions and 3 equations (f_z, τ_x, τ_y), so m grows by 3; P̄ does not.
    assert_eq!(
        r3["kernel_dimension"].as_u64().unwrap(),
        r2["kernel_dimension"].as_u64().unwrap() + 3
    );
}

#[test]
fn text_report_states_frames_and_conjecture() {
    let o = polybound(&["bound", "fixtures3d/tripod.json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let t = stdout(&o);
    assert!(t.contains("tangent frames"));
    assert!(t.contains("contact 3: u = (-1, 0, 0), v = (0, -1, 0), n = (0, 0, 1)  (default frame)"));
    assert!(t.contains("1 vertices of P̄"));
    assert!(t.contains("diagonal-Sigma conjecture"));
    assert!(t.contains("different tangent frame"));
}

#[test]
fn summary_prints_counts_only() {
    let o = polybound(&["bound", "fixtures3d/tripod.json", "--summary", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let s: Value = serde_json::from_str(&stdout(&o)).unwrap();
    let full = json_report("fixtures3d/tripod.json");
    assert_eq!(s["summary"], true);
    assert_eq!(s["dimension"], 3);
    assert_eq!(s["topes"], full["topes"]);
    assert_eq!(
        s["vertex_count"].as_u64().unwrap() as usize,
        full["vertices"].as_array().unwrap().len()
    );
    assert!(s.get("pieces").is_none() && s.get("vertices").is_none());
    let o = polybound(&["bound", "fixtures3d/tripod.json", "--summary"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(stdout(&o).contains("vertices of P̄: 1"));
}

#[test]
fn unbalanced_wrench_exits_2_naming_the_field() {
    // Two contacts on the x-axis cannot resist a torque about it (every column's τ_x is 0).
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("spatial_bound");
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("unbalanced.json");
    std::fs::write(
        &path,
        r#"{"dimension": 3,
            "contacts": [{"position": ["1", "0", "0"], "normal": ["-1", "1", "0"]},
                         {"position": ["-1", "0", "0"], "normal": ["1", "0", "-1"]}],
            "wrench": ["0", "0", "0", "1", "0", "0"]}"#,
    )
    .unwrap();
    let o = polybound(&["bound", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("unbalanced.json: wrench: the contacts cannot balance this wrench"),
        "{e}"
    );
    assert!(e.contains("rank of the grasp matrix is 5"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(stdout(&o).is_empty());
}

/// The float mirror's 3-D bound has the exact report's counts (topes, interior
/// quadrants, pieces and their sign vectors, vertices) on the bundled grasps, with values
/// printed as exact p/q strings of doubles and `"engine": "float"`.
#[test]
fn float_engine_gives_the_exact_counts_for_3d_bound() {
    for f in ["fixtures3d/tripod.json", "fixtures3d/box4.json"] {
        let exact = polybound(&["bound", f, "--json"]);
        let float = polybound(&["bound", f, "--json", "--engine", "float"]);
        assert_eq!(float.status.code(), Some(0), "{f}: {}", stderr(&float));
        let e: serde_json::Value = serde_json::from_str(&stdout(&exact)).unwrap();
        let v: serde_json::Value = serde_json::from_str(&stdout(&float)).unwrap();
        assert_eq!(v["engine"], "float", "{f}");
        assert_eq!(v["field"], "f64", "{f}");
        for key in ["topes", "interior_quadrants", "rank", "kernel_dimension"] {
            assert_eq!(v[key], e[key], "{f}: {key}");
        }
        let signs = |r: &serde_json::Value| -> Vec<String> {
            r["pieces"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| p["signs"].as_str().unwrap().to_string())
                .collect()
        };
        assert_eq!(signs(&v), signs(&e), "{f}");
        assert_eq!(
            v["vertices"].as_array().unwrap().len(),
            e["vertices"].as_array().unwrap().len(),
            "{f}"
        );
        // values are strings in the input grammar (integers or p/q)
        let first = v["vertices"][0][0].as_str().unwrap();
        assert!(
            first
                .chars()
                .all(|c| c.is_ascii_digit() || c == '-' || c == '/'),
            "{first}"
        );
    }
    let o = polybound(&["bound", "fixtures3d/tripod.json", "--engine", "float"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(
        stdout(&o).contains("float mirror, f64: not certified"),
        "{}",
        stdout(&o)
    );
}

/// The size guard of planar `bound` holds for 3-D files too, with the same message: a
/// report whose distinct vertices (counted by the stream once the bases' bound C(12, 6) =
/// 924 does not fit) would not fit in half of the available memory exits 2 before any of it
/// is written. box4 has 20 vertices of 12 coordinates: 20 × 12 × 64 bytes = 15 360 bytes for
/// the streamed JSON (one `Rational` per value).
#[test]
fn size_guard_refuses_a_3d_report_beyond_memory() {
    let run = |memory: &str, args: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_polybound"))
            .args(["bound", "fixtures3d/box4.json"])
            .args(args)
            .env("POLYBOUND_AVAILABLE_MEMORY", memory)
            .current_dir(support::root())
            .output()
            .unwrap()
    };
    // Half of 30 000 bytes is below 15 360: refused, from the exact count.
    let o = run("30000", &["--json"]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(
        support::stderr(&o).trim_end(),
        "polybound: fixtures3d/box4.json: contacts: the full report would list 20 vertices of P̄ with 12 coordinates each, at least 0 MiB in memory (20 × 12 × 64 bytes), more than half of the 0 MiB available; pass --summary for counts and extremes"
    );
    assert!(o.stdout.is_empty(), "nothing written before the refusal");
    // Half of 40 000 bytes holds them: the bases' bound (924 × 12 × 64 bytes) did not fit,
    // the count does, and the report is the uncapped one.
    let (capped, free) = (run("40000", &["--json"]), run("1000000000000", &["--json"]));
    assert_eq!(capped.status.code(), Some(0));
    assert_eq!(capped.stdout, free.stdout);
    // The readable report also holds each vertex's two texts: refused at 40 000 bytes.
    assert_eq!(run("40000", &[]).status.code(), Some(2));
    // The float engine has no guard, as for planar files; --summary needs none.
    assert_eq!(
        run("1000", &["--engine", "float", "--json"]).status.code(),
        Some(0)
    );
    assert_eq!(run("1000", &["--summary"]).status.code(), Some(0));
}
