//! `polybound design` (docs/design.md): the winner equals a brute force that runs `preload`
//! on every layout; the pruning never loses the optimum or the ranking; the certificate
//! verifies; symmetric candidates give symmetric winners; more candidates never make the
//! optimum worse; the heuristic finds a real layout no better than the optimum; bad
//! designs exit 2 naming the field, and a design no layout passes exits 1 with reasons.

use crate::support;

use polybound_exact::{parse_number, OrderedField, Quadratic};
use serde_json::Value;
use support::{polybound, scratch_dir, stderr, stdout};

fn q(s: &str) -> Quadratic {
    parse_number(s).unwrap().value
}

fn design(args: &[&str]) -> (i32, Value) {
    let mut all = vec!["design"];
    all.extend_from_slice(args);
    all.push("--json");
    let o = polybound(&all);
    let code = o.status.code().unwrap();
    assert!(code == 0 || code == 1, "{}", stderr(&o));
    (code, serde_json::from_str(&stdout(&o)).unwrap())
}

/// The grasp file of a layout: the design's keys, the chosen candidates (labels removed)
/// as `contacts`.
fn layout_doc(doc: &Value, l: &[usize]) -> Value {
    let mut g = doc.as_object().unwrap().clone();
    g.remove("candidates");
    g.remove("choose");
    let cands = doc["candidates"].as_array().unwrap();
    let contacts: Vec<Value> = l
        .iter()
        .map(|&i| {
            let mut c = cands[i].as_object().unwrap().clone();
            c.remove("label");
            Value::Object(c)
        })
        .collect();
    g.insert("contacts".into(), Value::Array(contacts));
    Value::Object(g)
}

/// The layouts of a design file by brute force: each layout's grasp file (the design's keys,
/// the chosen candidates as contacts) through `preload --json`; (layout, optimal value).
fn brute_force(path: &str, choose: usize) -> Vec<(Vec<usize>, Option<Quadratic>)> {
    let text = std::fs::read_to_string(support::root().join(path)).unwrap();
    let doc: Value = serde_json::from_str(&text).unwrap();
    let n = doc["candidates"].as_array().unwrap().len();
    let dir = scratch_dir(&format!("design-brute-{}", path.replace('/', "-")));
    let mut out = Vec::new();
    let mut idx: Vec<usize> = (0..choose).collect();
    loop {
        let f = dir.join("layout.json");
        std::fs::write(&f, layout_doc(&doc, &idx).to_string()).unwrap();
        let o = polybound(&["preload", f.to_str().unwrap(), "--json"]);
        let r: Value = serde_json::from_str(&stdout(&o)).unwrap();
        let v = r["optimal"]["value"].as_str().map(q);
        out.push((idx.clone(), v));
        // next combination
        let mut i = choose;
        loop {
            if i == 0 {
                return out;
            }
            i -= 1;
            if idx[i] < n - choose + i {
                idx[i] += 1;
                for j in i + 1..choose {
                    idx[j] = idx[j - 1] + 1;
                }
                break;
            }
        }
    }
}

fn ranked(b: &[(Vec<usize>, Option<Quadratic>)]) -> Vec<(Quadratic, Vec<usize>)> {
    let mut v: Vec<(Quadratic, Vec<usize>)> = b
        .iter()
        .filter_map(|(l, v)| v.clone().map(|v| (v, l.clone())))
        .collect();
    v.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap().then(a.1.cmp(&b.1)));
    v
}

fn layout(v: &Value) -> Vec<usize> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect()
}

/// The report's `top`: (objective, layout), best first.
fn ranking(r: &Value) -> Vec<(Quadratic, Vec<usize>)> {
    r["top"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| (q(t["objective"].as_str().unwrap()), layout(&t["chosen"])))
        .collect()
}

#[test]
fn the_winner_and_the_ranking_equal_a_brute_force_over_every_layout() {
    // 10 candidates choose 4: 210 layouts, decimal CAD coordinates
    let path = "designs/plate-10-choose-4.json";
    let brute = ranked(&brute_force(path, 4));
    let (code, r) = design(&[path, "--top", "8"]);
    assert_eq!(code, 0);
    assert_eq!(r["optimal"], true);
    assert_eq!(r["layouts_total"], 210);
    let top = ranking(&r);
    assert_eq!(top, brute[..8].to_vec());
    assert_eq!(layout(&r["chosen"]), brute[0].1);
    assert_eq!(q(r["objective"].as_str().unwrap()), brute[0].0);
    // the bound pruned most layouts without changing the answer
    let evaluated = r["layouts_evaluated"].as_u64().unwrap();
    assert!(evaluated < 210, "{evaluated}");
    let (_, one) = design(&[path, "--top", "1"]);
    assert!(one["layouts_evaluated"].as_u64().unwrap() < 50, "{one}");
}

#[test]
fn the_sum_objective_equals_its_brute_force_too() {
    let path = "designs/symmetric-8-choose-4.json";
    let (_, r) = design(&[path, "--objective", "sum", "--top", "3"]);
    let text = std::fs::read_to_string(support::root().join(path)).unwrap();
    let dir = scratch_dir("design-sum");
    let mut doc: Value = serde_json::from_str(&text).unwrap();
    doc["choose"] = 4.into();
    let f = dir.join("d.json");
    std::fs::write(&f, doc.to_string()).unwrap();
    // brute force with --objective sum
    let brute: Vec<(Vec<usize>, Option<Quadratic>)> = brute_force(path, 4)
        .into_iter()
        .map(|(l, _)| {
            let lf = dir.join("l.json");
            std::fs::write(&lf, layout_doc(&doc, &l).to_string()).unwrap();
            let o = polybound(&[
                "preload",
                lf.to_str().unwrap(),
                "--json",
                "--objective",
                "sum",
            ]);
            let p: Value = serde_json::from_str(&stdout(&o)).unwrap();
            (l, p["optimal"]["value"].as_str().map(q))
        })
        .collect();
    let best = &ranked(&brute)[0];
    assert_eq!(r["minimises"], "sum");
    assert_eq!(q(r["objective"].as_str().unwrap()), best.0);
    assert_eq!(layout(&r["chosen"]), best.1);
}

#[test]
fn the_winners_certificate_verifies_and_its_layout_file_passes() {
    let dir = scratch_dir("design-cert");
    for (path, name) in [
        ("designs/plate-10-choose-4.json", "plate"),
        ("designs/cube-6-choose-4.json", "cube"),
    ] {
        let cert = dir.join(format!("{name}-cert.json"));
        let lay = dir.join(format!("{name}-layout.json"));
        let o = polybound(&[
            "design",
            path,
            "--certificate",
            cert.to_str().unwrap(),
            "--layout",
            lay.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        let v = polybound(&["verify", cert.to_str().unwrap()]);
        assert_eq!(v.status.code(), Some(0), "{}", stdout(&v));
        let c = polybound(&["check", lay.to_str().unwrap()]);
        assert_eq!(c.status.code(), Some(0), "{}", stdout(&c));
    }
}

#[test]
fn symmetric_candidates_give_symmetric_winners() {
    // mirror x -> -x maps candidate i to m[i]; the load is on the axis
    let m = [3usize, 2, 1, 0, 5, 4, 7, 6];
    let (_, r) = design(&["designs/symmetric-8-choose-4.json", "--top", "70"]);
    let top: Vec<(Vec<usize>, Quadratic)> = r["top"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| (layout(&t["chosen"]), q(t["objective"].as_str().unwrap())))
        .collect();
    assert!(top.len() > 10);
    for (l, v) in &top {
        let mut mirrored: Vec<usize> = l.iter().map(|&i| m[i]).collect();
        mirrored.sort_unstable();
        let w = top
            .iter()
            .find(|(x, _)| *x == mirrored)
            .unwrap_or_else(|| panic!("the mirror of {l:?} is ranked too"));
        assert_eq!(&w.1, v, "{l:?} and its mirror {mirrored:?}");
    }
    // and the winner is its own mirror image or ties with it
    let best = &top[0];
    let mut mb: Vec<usize> = best.0.iter().map(|&i| m[i]).collect();
    mb.sort_unstable();
    assert!(top.iter().any(|(l, v)| *l == mb && *v == best.1));
}

#[test]
fn more_candidates_never_make_the_optimum_worse() {
    let text =
        std::fs::read_to_string(support::root().join("designs/plate-10-choose-4.json")).unwrap();
    let doc: Value = serde_json::from_str(&text).unwrap();
    let dir = scratch_dir("design-monotone");
    let mut last: Option<Quadratic> = None;
    for n in 6..=10 {
        let mut d = doc.clone();
        let cs: Vec<Value> = doc["candidates"].as_array().unwrap()[..n].to_vec();
        d["candidates"] = Value::Array(cs);
        let f = dir.join(format!("d{n}.json"));
        std::fs::write(&f, d.to_string()).unwrap();
        let (_, r) = design(&[f.to_str().unwrap()]);
        if let Some(v) = r["objective"].as_str().map(q) {
            if let Some(prev) = &last {
                assert!(v <= *prev, "{n} candidates: {v} > {prev}");
            }
            last = Some(v);
        } else {
            assert!(last.is_none(), "{n} candidates lost every passing layout");
        }
    }
    assert!(last.is_some());
}

#[test]
fn the_heuristic_finds_a_real_layout_no_better_than_the_optimum() {
    let path = "designs/plate-20-choose-5.json";
    let (_, h) = design(&[path, "--heuristic", "--top", "1"]);
    assert_eq!(h["optimal"], false);
    let chosen = layout(&h["chosen"]);
    assert_eq!(chosen.len(), 5);
    // its objective is that layout's exact optimum (an upper bound on the design optimum)
    let v = q(h["objective"].as_str().unwrap());
    // the exhaustive optimum of this file (docs/design.md): 1424179/7584
    assert!(v >= q("1424179/7584"));
}

#[test]
fn three_dimensional_designs_equal_their_brute_force() {
    let path = "designs/cube-6-choose-4.json";
    let brute = ranked(&brute_force(path, 4));
    let (_, r) = design(&[path, "--top", "15"]);
    let top = ranking(&r);
    assert_eq!(top, brute);
    assert_eq!(r["dimension"], 3);
}

#[test]
fn no_passing_layout_exits_1_with_the_reasons() {
    let (code, r) = design(&["designs/frictionless-no-layout-passes.json"]);
    assert_eq!(code, 1);
    assert_eq!(r["chosen"], Value::Null);
    let f = r["failures"].as_array().unwrap();
    assert_eq!(f.len(), 4);
    assert!(f[0]["reason"]
        .as_str()
        .unwrap()
        .contains("no equilibrium preload keeps every contact in its friction cone"));
}

#[test]
fn bad_designs_exit_2_naming_the_field() {
    let dir = scratch_dir("design-bad");
    let base: Value = serde_json::from_str(
        &std::fs::read_to_string(support::root().join("designs/symmetric-8-choose-4.json"))
            .unwrap(),
    )
    .unwrap();
    type Edit = Box<dyn Fn(&mut Value)>;
    let cases: Vec<(&str, Edit, &str)> = vec![
        (
            "choose",
            Box::new(|d| d["choose"] = 9.into()),
            "choose: 9 is more than the 8 candidates",
        ),
        (
            "fixed",
            Box::new(|d| d["fixed"] = serde_json::json!([8])),
            "fixed[0]: candidate 8 is out of range",
        ),
        (
            "dup",
            Box::new(|d| {
                let c = d["candidates"][0].clone();
                d["candidates"].as_array_mut().unwrap().push(c);
            }),
            "candidates[8]: the same site as candidates[0]",
        ),
        (
            "friction",
            Box::new(|d| {
                d.as_object_mut().unwrap().remove("friction");
            }),
            "candidates[0].friction",
        ),
        (
            "normal",
            Box::new(|d| d["candidates"][2]["normal"] = serde_json::json!(["0", "0"])),
            "candidates[2].normal",
        ),
        (
            "preload",
            Box::new(|d| d["preload"] = serde_json::json!([])),
            "preload: a design file has no preload",
        ),
    ];
    for (name, edit, expected) in cases {
        let mut d = base.clone();
        edit(&mut d);
        let f = dir.join(format!("{name}.json"));
        std::fs::write(&f, d.to_string()).unwrap();
        let o = polybound(&["design", f.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2), "{name}: {}", stdout(&o));
        let e = stderr(&o);
        assert!(e.contains(expected), "{name}: {e}");
        assert_eq!(e.lines().count(), 1, "{name}: one message: {e}");
    }
}

#[test]
fn a_layout_space_over_the_limit_needs_the_heuristic() {
    // 60 candidates choose 6: 50 063 860 layouts
    let mut cands = Vec::new();
    for i in 0..30 {
        let x = format!("{}", 1 + 4 * i);
        cands.push(serde_json::json!({"position": [x, "0"], "normal": ["0", "1"]}));
        cands.push(serde_json::json!({"position": [x, "60"], "normal": ["0", "-1"]}));
    }
    let d = serde_json::json!({"candidates": cands, "choose": 6, "friction": "1/2", "wrench": ["0", "-1", "0"]});
    let f = scratch_dir("design-limit").join("big.json");
    std::fs::write(&f, d.to_string()).unwrap();
    let o = polybound(&["design", f.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("choose: the file asks for 50063860 layouts"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn the_lower_bound_never_exceeds_a_layouts_objective_and_is_often_tight_enough_to_prune() {
    use polybound_core::design::layout_bound_and_objective;
    use polybound_core::Objective;
    let text =
        std::fs::read_to_string(support::root().join("designs/plate-10-choose-4.json")).unwrap();
    let d = polybound_model::design::parse_design(&text).unwrap();
    let polybound_model::spatial::AnyGrasp::Planar(g) = &d.grasp else {
        panic!()
    };
    for objective in [Objective::Max, Objective::Sum] {
        let mut feasible = 0;
        for l in d.layouts() {
            let (lb, value) = layout_bound_and_objective(g, &l, objective).unwrap();
            if let (Some(lb), Some(v)) = (lb, value) {
                assert!(lb <= v, "{l:?}: bound {lb} > objective {v}");
                assert!(lb.sign() != std::cmp::Ordering::Less);
                feasible += 1;
            }
        }
        assert!(feasible > 20, "{feasible}");
    }
}

#[test]
fn every_design_report_meets_its_schema() {
    let schema: Value = serde_json::from_str(&stdout(&polybound(&["schema", "design"]))).unwrap();
    let v = jsonschema::validator_for(&schema).unwrap();
    for f in std::fs::read_dir(support::root().join("designs")).unwrap() {
        let p = f.unwrap().path();
        if p.ends_with("block-16-choose-6.json") {
            continue; // the 3-D benchmark (a minute); its report is the cube's type
        }
        let (_, r) = design(&[p.to_str().unwrap(), "--top", "2"]);
        let errors: Vec<String> = v.iter_errors(&r).map(|e| e.to_string()).collect();
        assert!(errors.is_empty(), "{}: {errors:?}", p.display());
        assert!(r["statistics"]["seconds"].is_number());
    }
    // and the schema refuses a drifted report
    let (_, mut r) = design(&["designs/symmetric-8-choose-4.json"]);
    r["chosen"] = serde_json::json!("0,1");
    assert!(!v.is_valid(&r));
}

/// A 3-D design with 4-decimal CAD coordinates (seven of the block fixture's sites, choose
/// 6): the ranking of every layout equals `preload --json` on each layout's grasp file —
/// the search's enclosure bound, streamed requirements and certified LP values against the
/// command's own synthesis (exact simplex).
#[test]
fn three_dimensional_cad_design_equals_its_brute_force() {
    let text =
        std::fs::read_to_string(support::root().join("designs/block-16-choose-6.json")).unwrap();
    let mut doc: Value = serde_json::from_str(&text).unwrap();
    let keep = [4usize, 5, 7, 12, 13, 14, 15];
    let cands: Vec<Value> = keep.iter().map(|&i| doc["candidates"][i].clone()).collect();
    doc["candidates"] = Value::Array(cands);
    let dir = scratch_dir("design-block-7");
    let f = dir.join("block-7-choose-6.json");
    std::fs::write(&f, doc.to_string()).unwrap();
    let path = f.to_str().unwrap();
    let brute = ranked(&brute_force(path, 6));
    assert!(brute.len() >= 3, "only {} layouts pass", brute.len());
    let (_, r) = design(&[path, "--top", "7"]);
    assert_eq!(ranking(&r), brute);
    assert_eq!(r["optimal"], true);
}

/// `--plot` draws the winner with every other candidate in grey, labelled: each unchosen
/// label is in the SVG, and the picture's contacts are the winner's (planar and 3-D).
#[test]
fn the_picture_shows_the_candidates_and_the_chosen_layout() {
    let dir = scratch_dir("design-plot");
    for (file, k) in [
        ("designs/plate-10-choose-4.json", 4),
        ("designs/cube-6-choose-4.json", 4),
    ] {
        let out = dir.join(format!("{k}-{}.svg", file.len()));
        let (code, r) = design(&[file, "--plot", out.to_str().unwrap()]);
        assert_eq!(code, 0);
        let svg = std::fs::read_to_string(&out).unwrap();
        assert!(svg.starts_with("<svg"), "{file}");
        let chosen = layout(&r["chosen"]);
        let doc: Value =
            serde_json::from_str(&std::fs::read_to_string(support::root().join(file)).unwrap())
                .unwrap();
        for (i, c) in doc["candidates"].as_array().unwrap().iter().enumerate() {
            // the svg crate writes a text element's content on a line of its own
            let label = format!("\n{}\n", c["label"].as_str().unwrap());
            assert_eq!(
                svg.contains(&label),
                !chosen.contains(&i),
                "{file}: candidate {i} {label}"
            );
        }
        assert!(svg.contains(&format!("k = {k} contacts")), "{file}");
    }
    // a PNG by the extension
    let png = dir.join("plate.png");
    let (code, _) = design(&[
        "designs/plate-10-choose-4.json",
        "--plot",
        png.to_str().unwrap(),
    ]);
    assert_eq!(code, 0);
    assert_eq!(&std::fs::read(&png).unwrap()[1..4], b"PNG");
}
