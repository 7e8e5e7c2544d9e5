//! Stiffness knowledge through the binary (Corollary 3.2, eq. 25): `[0, inf]` everywhere
//! changes nothing on every fixture; a ratio bound sharpens `check` and `preload` the way a
//! second, simpler route (eq.-(25) responses at the wrench vertices) says it must; bad
//! stiffness input and unsupported combinations exit 2 naming the field; `response` gives
//! the hand-derived force change.

use crate::support;

use polybound_exact::{parse_value, OrderedField, Quadratic, Rational};
use polybound_geometry::response::response;
use polybound_signoff::{preload_scale, Vertex};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;
use support::{polybound, root, scratch_dir, stderr, stdout};

fn json(o: &Output) -> Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("not JSON ({e}): {}", stdout(o)))
}

/// A scratch file with `text`, unique per test and name.
fn scratch(name: &str, text: &str) -> PathBuf {
    let p = scratch_dir("stiffness-cli").join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// `fixture` with extra top-level keys, as a scratch file.
fn with_keys(fixture: &str, tag: &str, keys: &[(&str, Value)]) -> PathBuf {
    let text = std::fs::read_to_string(root().join(fixture)).unwrap();
    let mut v: Value = serde_json::from_str(&text).unwrap();
    for (k, x) in keys {
        v[*k] = x.clone();
    }
    let name = format!("{}-{tag}.json", fixture.replace('/', "_"));
    scratch(&name, &serde_json::to_string_pretty(&v).unwrap())
}

fn all_fixtures() -> Vec<String> {
    let mut v = Vec::new();
    for dir in ["fixtures/paper", "fixtures/signoff"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let n = e.unwrap().file_name().into_string().unwrap();
            if n.ends_with(".json") {
                v.push(format!("{dir}/{n}"));
            }
        }
    }
    v.sort();
    assert!(v.len() >= 10, "fixtures missing: {v:?}");
    v
}

fn contacts_of(fixture: &str) -> usize {
    let v: Value =
        serde_json::from_str(&std::fs::read_to_string(root().join(fixture)).unwrap()).unwrap();
    v["contacts"].as_array().unwrap().len()
}

fn exact(s: &Value) -> Quadratic {
    parse_value(s.as_str().unwrap_or_else(|| panic!("not a string: {s}")))
        .unwrap()
        .value
}

fn without_knowledge(mut v: Value) -> Value {
    let had = v.as_object_mut().unwrap().remove("stiffness_knowledge");
    assert!(
        had.is_some(),
        "the report does not say which stiffness knowledge it used"
    );
    v
}

/// The values a sign-off decides (vertex numbering aside: with stiffness knowledge the
/// listed points are the LP optima that decide, not the basic solutions).
fn decided(v: &Value) -> Value {
    let contacts: Vec<Value> = v["contacts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            serde_json::json!([
                c["verdict"],
                c["min_normal_change"],
                c["max_tangential_change"],
                c["lemma_5_1_preload"],
                c["lemma_5_1_preload_as_proved"],
                c["lemma_5_1_s"]
            ])
        })
        .collect();
    serde_json::json!({
        "verdict": v["verdict"],
        "min_preload_scale": v["min_preload_scale"],
        "max_preload_scale": v["max_preload_scale"],
        "contacts": contacts,
        "worst": [v["witness"]["inequality"], v["witness"]["value"]],
    })
}

/// Every interval [0, inf] on every fixture: `bound` and `preload` give the same report
/// byte for byte (but for the added `stiffness_knowledge`), `check` the same decisions, and
/// every exit code is the same.
#[test]
fn unrestricted_intervals_change_nothing_on_every_fixture() {
    for f in all_fixtures() {
        let k = contacts_of(&f);
        let unrestricted = Value::Array(
            (0..k)
                .map(|_| serde_json::json!({"tangential": ["0", "inf"], "normal": [0, "inf"]}))
                .collect(),
        );
        let p = with_keys(&f, "unrestricted", &[("stiffness", unrestricted)]);
        let p = p.to_str().unwrap();
        for cmd in ["bound", "check", "preload"] {
            let plain = polybound(&[cmd, &f, "--json"]);
            let known = polybound(&[cmd, p, "--json"]);
            assert_eq!(
                plain.status.code(),
                known.status.code(),
                "{cmd} {f}: {}",
                stderr(&known)
            );
            if plain.status.code() == Some(2) {
                continue; // e.g. `check` on a paper fixture without friction: both refuse
            }
            let (a, b) = (json(&plain), without_knowledge(json(&known)));
            match cmd {
                "check" => assert_eq!(decided(&a), decided(&b), "{cmd} {f}"),
                _ => assert_eq!(a, b, "{cmd} {f}"),
            }
        }
    }
}

fn milling(ratio: &str) -> PathBuf {
    with_keys(
        "fixtures/signoff/milling-fixture-clamp-1kN-fails.json",
        &format!("ratio-{ratio}"),
        &[("stiffness_ratio", Value::String(ratio.into()))],
    )
}

fn least_scale(path: &Path) -> Quadratic {
    let o = polybound(&["preload", path.to_str().unwrap(), "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    exact(&json(&o)["min_preload_scale"])
}

/// The milling fixture as exact rationals: its grasp matrix, the 8 corners of its wrench
/// box, μ and preload, via the library (the second route below).
fn milling_setup() -> polybound_signoff::Setup<Rational> {
    let text = std::fs::read_to_string(
        root().join("fixtures/signoff/milling-fixture-clamp-1kN-fails.json"),
    )
    .unwrap();
    let g = polybound_model::parse_grasp(&text).unwrap();
    polybound_core::check::setup::<Rational>(&g, "preload").unwrap()
}

/// The least scale when Σ is known: the responses at the wrench vertices are the whole
/// (convex, by linearity in w) set of force changes, so the scale is the one of those points.
fn scale_for_sigma(s: &polybound_signoff::Setup<Rational>, sigma_phys: &[Rational]) -> Rational {
    let alpha: Vec<Rational> = sigma_phys
        .iter()
        .enumerate()
        .map(|(j, x)| {
            let c = &s.grasp.columns[j];
            // |n_i|² = |column|² of the first two rows (|t| = |n|).
            x.clone() / &(c[0].clone() * &c[0] + c[1].clone() * &c[1])
        })
        .collect();
    let pts: Vec<Vertex<Rational>> = s
        .wrench_vertices
        .iter()
        .enumerate()
        .map(|(r, w)| Vertex {
            wrench_vertex: r,
            basis: vec![],
            y: response(&s.grasp, &alpha, w).unwrap(),
        })
        .collect();
    preload_scale(&pts, &s.friction, s.preload.as_ref().unwrap())
        .unwrap()
        .least
}

/// R = 1 pins Σ (up to the scale that cancels): the least preload scale from the sharpened
/// LPs equals the one from the eq.-(25) responses at the 8 wrench vertices.
#[test]
fn ratio_one_is_the_known_stiffness() {
    let s = milling_setup();
    let by_responses = scale_for_sigma(&s, &vec![Rational::one(); 8]);
    let by_lp = least_scale(&milling("1"));
    assert_eq!(by_lp, by_responses.to_quadratic());
}

/// Corollary 3.2 on the realistic fixture: the least scale grows with R (nested boxes give
/// nested bounds), stays below the unrestricted 152/3, and is never beaten by a stiffness
/// sampled in the box — corners (2^8 of them) included — whose scale is a lower bound.
#[test]
fn ratio_bounds_nest_and_are_approached_by_sampling() {
    let ratios = ["1", "2", "5", "10", "100"];
    let scales: Vec<Quadratic> = ratios.iter().map(|r| least_scale(&milling(r))).collect();
    let unrestricted =
        least_scale(&root().join("fixtures/signoff/milling-fixture-clamp-1kN-fails.json"));
    for w in scales.windows(2) {
        assert!(w[0] <= w[1], "{scales:?}");
    }
    assert!(*scales.last().unwrap() <= unrestricted);
    assert!(
        scales[0] < unrestricted,
        "the knowledge should sharpen this fixture"
    );
    // Sampling in the box [1, 10]^8 (R = 10): every sample is a lower bound.
    let s = milling_setup();
    let ten = Rational::from_i64(10);
    let mut best = Rational::zero();
    for bits in 0u32..256 {
        let sigma: Vec<Rational> = (0..8)
            .map(|j| {
                if bits >> j & 1 == 1 {
                    ten.clone()
                } else {
                    Rational::one()
                }
            })
            .collect();
        let l = scale_for_sigma(&s, &sigma);
        assert!(
            l.to_quadratic() <= scales[3],
            "a stiffness in the box beats the bound"
        );
        if l > best {
            best = l;
        }
    }
    // The corners come close: within 10 % of the exact sharpened scale.
    let gap = scales[3].clone() - best.to_quadratic();
    assert!(
        gap.clone() * Quadratic::from_i64(10) <= scales[3],
        "sampled {best} vs exact {}",
        scales[3]
    );
}

/// The fixtures of fixtures/stiffness: 1 kN fails and 6 kN passes when the stiffnesses are
/// within a factor 10 (the unrestricted bound needs 51 kN); the report says what it used.
#[test]
fn the_milling_fixture_passes_with_a_smaller_clamp_when_ratios_are_known() {
    let fail = polybound(&[
        "check",
        "fixtures/stiffness/milling-ratio-10-clamp-1kN-fails.json",
        "--json",
    ]);
    assert_eq!(fail.status.code(), Some(1), "{}", stderr(&fail));
    let pass = polybound(&[
        "check",
        "fixtures/stiffness/milling-ratio-10-clamp-6kN-passes.json",
        "--json",
    ]);
    assert_eq!(pass.status.code(), Some(0), "{}", stderr(&pass));
    let v = json(&pass);
    assert_eq!(v["stiffness_knowledge"]["kind"], "ratio");
    assert_eq!(v["stiffness_knowledge"]["ratio"], "10");
    // contact 4's normal (−1, −1) has |n|² = 2: α intervals [1/2, 5].
    assert_eq!(
        v["stiffness_knowledge"]["alpha_intervals"][7],
        serde_json::json!(["1/2", "5"])
    );
    // `--summary --json` says which knowledge it used too, and decides the same.
    let summary = json(&polybound(&[
        "check",
        "fixtures/stiffness/milling-ratio-10-clamp-6kN-passes.json",
        "--json",
        "--summary",
    ]));
    assert_eq!(summary["stiffness_knowledge"], v["stiffness_knowledge"]);
    assert_eq!(summary["verdict"], "pass");
    assert_eq!(summary["min_preload_scale"], v["min_preload_scale"]);
    // 6 kN is the 1 kN preload times 6: the scales differ by exactly that factor.
    let l1 = exact(&json(&fail)["min_preload_scale"]);
    let l6 = exact(&v["min_preload_scale"]);
    assert_eq!(l1, l6 * &Quadratic::from_i64(6));
    // The failure's witness is an exact stiffness inside the box (distance 0).
    let w = &json(&fail)["witness"]["stiffness"];
    assert_eq!(w["distance"], "0");
    let sigma: Vec<Quadratic> = w["sigma"].as_array().unwrap().iter().map(exact).collect();
    let scale = |j: usize| {
        if j >= 6 {
            Quadratic::from_i64(2)
        } else {
            Quadratic::one()
        }
    };
    for (j, x) in sigma.iter().enumerate() {
        let phys = x.clone() * &scale(j);
        assert!(
            phys >= Quadratic::one() && phys <= Quadratic::from_i64(10),
            "σ_{j} = {x}"
        );
    }
}

fn bad(name: &str, text: &str, cmd: &str, field: &str, words: &str) {
    let p = scratch(name, text);
    let o = polybound(&[cmd, p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{name}: {}", stdout(&o));
    let e = stderr(&o);
    assert!(e.contains(p.to_str().unwrap()), "{name}: no file in {e}");
    assert!(e.contains(field), "{name}: no field `{field}` in {e}");
    assert!(e.contains(words), "{name}: no `{words}` in {e}");
    assert_eq!(e.lines().count(), 1, "{name}: one message: {e}");
}

const TWO: &str = r#"{"contacts": [{"position": ["1", "-1"], "normal": ["-1", "1"], "friction": "1/2"},
    {"position": ["1", "1"], "normal": ["-1", "-1"], "friction": "1/2"}],
  "wrench": ["1", "0", "0"]"#;

#[test]
fn bad_stiffness_input_exits_2_naming_the_field() {
    let iv = |t: &str, n: &str| format!(r#"{{"tangential": {t}, "normal": {n}}}"#);
    let file = |extra: &str| format!("{TWO}, {extra}}}");
    let ok = iv(r#"["1", "2"]"#, r#"["1", "inf"]"#);
    bad(
        "both.json",
        &file(&format!(
            r#""stiffness": [{ok}, {ok}], "stiffness_ratio": "2""#
        )),
        "bound",
        "stiffness_ratio",
        "not both",
    );
    bad(
        "ratio-below-one.json",
        &file(r#""stiffness_ratio": "1/2""#),
        "bound",
        "stiffness_ratio",
        "≥ 1",
    );
    bad(
        "ratio-inf.json",
        &file(r#""stiffness_ratio": "inf""#),
        "bound",
        "stiffness_ratio",
        "",
    );
    bad(
        "lo-above-hi.json",
        &file(&format!(
            r#""stiffness": [{}, {ok}]"#,
            iv(r#"["3", "2"]"#, r#"["1", "2"]"#)
        )),
        "check",
        "stiffness[0].tangential",
        "exceeds",
    );
    bad(
        "negative.json",
        &file(&format!(
            r#""stiffness": [{ok}, {}]"#,
            iv(r#"["1", "2"]"#, r#"["-1", "2"]"#)
        )),
        "preload",
        "stiffness[1].normal[0]",
        "",
    );
    bad(
        "lo-inf.json",
        &file(&format!(
            r#""stiffness": [{ok}, {}]"#,
            iv(r#"["inf", "inf"]"#, r#"["1", "2"]"#)
        )),
        "bound",
        "stiffness[1].tangential[0]",
        "",
    );
    bad(
        "count.json",
        &file(&format!(r#""stiffness": [{ok}]"#)),
        "bound",
        "stiffness",
        "one entry per contact",
    );
    bad(
        "zero.json",
        &file(&format!(
            r#""stiffness": [{ok}, {}]"#,
            iv(r#"["0", "0"]"#, r#"["1", "2"]"#)
        )),
        "bound",
        "stiffness[1].tangential",
        "no positive stiffness",
    );
    bad(
        "typo.json",
        &file(&format!(
            r#""stiffness": [{ok}, {{"tangential": ["1", "2"], "normall": ["1", "2"]}}]"#
        )),
        "bound",
        "stiffness[1]",
        "normall",
    );
}

/// What the engine cannot honour it refuses (exit 2, naming the field), never ignores.
#[test]
fn unsupported_combinations_are_refused() {
    let f = "fixtures/stiffness/milling-ratio-10-clamp-1kN-fails.json";
    for cmd in ["bound", "check", "preload"] {
        let o = polybound(&[cmd, f, "--engine", "float"]);
        assert_eq!(o.status.code(), Some(2), "{cmd}: {}", stdout(&o));
        assert!(
            stderr(&o).contains("stiffness_ratio"),
            "{cmd}: {}",
            stderr(&o)
        );
    }
    let o = polybound(&["bound", f, "--whole-set"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("stiffness_ratio"), "{}", stderr(&o));
    let cert = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("polybound-stiffness-cli-cert.json");
    let o = polybound(&["check", f, "--certificate", cert.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--certificate"), "{}", stderr(&o));
    assert!(!cert.exists(), "no certificate may be written");
    let svg = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("polybound-stiffness-cli-plot.svg");
    let o = polybound(&["plot", f, "-o", svg.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("stiffness_ratio"), "{}", stderr(&o));
    assert!(!svg.exists(), "no picture may be written");
}

/// Example 1 by hand. Σ = I: by the x-axis symmetry q̇ = (d, 0, 0), and y_j = −ḡ_j·q̇ =
/// −(v_j)_x d gives (t1, n1, t2, n2) = (−√2/2, √2/2, √2/2, √2/2)·d; Ḡy = −w in x reads
/// −2d = −1, so d = 1/2 and y = (−√2/4, √2/4, √2/4, √2/4). With normal stiffness 10 the x
/// row reads −11d = −1: d = 1/11, y_n = 10·(√2/2)/11 = 5√2/11, y_t = ∓√2/22.
#[test]
fn response_of_example_1_by_hand() {
    let o = polybound(&[
        "response",
        "fixtures/paper/example1.json",
        "--sigma",
        "1,1,1,1",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    let q = |s: &str| parse_value(s).unwrap().value;
    let y: Vec<Quadratic> = v["force_change"]
        .as_array()
        .unwrap()
        .iter()
        .map(exact)
        .collect();
    let a = q("sqrt(2)/4");
    assert_eq!(y, vec![-a.clone(), a.clone(), a.clone(), a]);
    assert_eq!(v["motion"], serde_json::json!(["1/2", "0", "0"]));
    assert_eq!(v["in_bound"], true);
    assert_eq!(v["in_sharpened_bound"], Value::Null);

    let o = polybound(&[
        "response",
        "fixtures/stiffness/example1-known-stiffness.json",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    let y: Vec<Quadratic> = v["force_change"]
        .as_array()
        .unwrap()
        .iter()
        .map(exact)
        .collect();
    let (t, n) = (q("sqrt(2)/22"), q("5*sqrt(2)/11"));
    assert_eq!(y, vec![-t.clone(), n.clone(), t, n]);
    assert_eq!(v["sigma_source"], "the file's stiffness");
    assert_eq!(
        (v["in_bound"].clone(), v["in_sharpened_bound"].clone()),
        (Value::Bool(true), Value::Bool(true))
    );
    // The same Σ given on the command line: the same answer.
    let o2 = polybound(&[
        "response",
        "fixtures/paper/example1.json",
        "--sigma",
        "1,10,1,10",
        "--json",
    ]);
    assert_eq!(json(&o2)["force_change"], v["force_change"]);
}

/// Σ inside the file's intervals lands in the sharpened bound; a Σ outside them is said to
/// be outside (its response is still in P̄).
#[test]
fn response_against_the_sharpened_bound() {
    let f = "fixtures/stiffness/example3-intervals.json";
    // tangential in [1/2, 2], normal in [1, 4]
    let o = polybound(&["response", f, "--sigma", "1/2,4,2,1,1,3", "--json"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["sigma_within_stiffness"], true);
    assert_eq!(v["in_sharpened_bound"], true);
    assert_eq!(v["in_bound"], true);
    let o = polybound(&["response", f, "--sigma", "100,1,1,1,1,1", "--json"]);
    let v = json(&o);
    assert_eq!(v["sigma_within_stiffness"], false);
    assert_eq!(v["in_bound"], true);
    // Without --sigma, intervals are not one value: exit 2 naming the field.
    let o = polybound(&["response", f]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("stiffness[0].tangential"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn response_refuses_bad_sigma() {
    let f = "fixtures/paper/example1.json";
    for (sigma, words) in [
        ("1,1,1", "expected 4 values"),
        ("1,0,1,1", "must be > 0"),
        ("1,-1,1,1", "must be > 0"),
        ("1,x,1,1", "not an exact number"),
        ("1,sqrt(3),1,1", "outside the file's field"),
    ] {
        let o = polybound(&["response", f, "--sigma", sigma]);
        assert_eq!(o.status.code(), Some(2), "{sigma}");
        let e = stderr(&o);
        assert!(
            e.contains("--sigma") && e.contains(words) && e.contains(f),
            "{sigma}: {e}"
        );
    }
    let o = polybound(&["response", f]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("--sigma"), "{}", stderr(&o));
}
