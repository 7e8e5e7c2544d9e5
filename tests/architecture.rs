//! docs/ARCHITECTURE.md's dependency rules hold: every dependency of a workspace crate on
//! another one (from `cargo metadata`) is on the crate's line of the ```` ```deps ```` block,
//! every workspace crate has a line, and the dependency graph (normal and dev edges) has no
//! cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::process::Command;

type Rules = BTreeMap<String, (BTreeSet<String>, BTreeSet<String>)>;

fn rules() -> Rules {
    let doc = std::fs::read_to_string("docs/ARCHITECTURE.md").expect("docs/ARCHITECTURE.md");
    let start = doc.find("```deps\n").expect("a ```deps block") + "```deps\n".len();
    let end = start + doc[start..].find("```").expect("the block's end");
    let list = |s: &str| -> BTreeSet<String> {
        s.split(',')
            .map(str::trim)
            .filter(|x| !x.is_empty())
            .map(String::from)
            .collect()
    };
    doc[start..end]
        .lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let (name, rest) = l.split_once(':').expect("`crate: deps`");
            let (normal, dev) = rest.split_once("| dev:").unwrap_or((rest, ""));
            (name.trim().to_string(), (list(normal), list(dev)))
        })
        .collect()
}

/// Each workspace crate's (normal, dev) dependencies on workspace crates.
fn actual() -> Rules {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args([
            "metadata",
            "--format-version",
            "1",
            "--no-deps",
            "--offline",
        ])
        .output()
        .expect("cargo metadata runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).expect("metadata JSON");
    let members: BTreeSet<String> = m["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .map(|p| p["name"].as_str().expect("name").to_string())
        .collect();
    m["packages"]
        .as_array()
        .expect("packages")
        .iter()
        .map(|p| {
            let (mut normal, mut dev) = (BTreeSet::new(), BTreeSet::new());
            for d in p["dependencies"].as_array().expect("dependencies") {
                let name = d["name"].as_str().expect("name").to_string();
                if !members.contains(&name) {
                    continue;
                }
                match d["kind"].as_str() {
                    None => normal.insert(name),
                    Some("dev") => dev.insert(name),
                    Some(_) => normal.insert(name), // build dependencies count as normal
                };
            }
            (p["name"].as_str().expect("name").to_string(), (normal, dev))
        })
        .collect()
}

#[test]
fn every_dependency_is_allowed_by_the_architecture_document() {
    let rules = rules();
    let actual = actual();
    let mut problems = Vec::new();
    for (name, (normal, dev)) in &actual {
        let Some((allowed, allowed_dev)) = rules.get(name) else {
            problems.push(format!(
                "{name}: no line in docs/ARCHITECTURE.md's deps block"
            ));
            continue;
        };
        for d in normal.difference(allowed) {
            problems.push(format!(
                "{name} depends on {d}, which the document does not allow"
            ));
        }
        for d in dev.difference(allowed_dev) {
            problems.push(format!(
                "{name} has the dev-dependency {d}, which the document does not allow"
            ));
        }
    }
    for name in rules.keys().filter(|n| !actual.contains_key(*n)) {
        problems.push(format!("{name}: in the document but not a workspace crate"));
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_dependency_graph_has_no_cycle() {
    let actual = actual();
    // Depth-first search over normal and dev edges together.
    fn visit(
        n: &str,
        g: &Rules,
        state: &mut BTreeMap<String, u8>,
        path: &mut Vec<String>,
    ) -> Option<Vec<String>> {
        match state.get(n) {
            Some(2) => return None,
            Some(1) => {
                let i = path.iter().position(|p| p == n).expect("on the path");
                let mut cycle = path[i..].to_vec();
                cycle.push(n.to_string());
                return Some(cycle);
            }
            _ => {}
        }
        state.insert(n.to_string(), 1);
        path.push(n.to_string());
        if let Some((normal, dev)) = g.get(n) {
            for d in normal.iter().chain(dev) {
                if let Some(c) = visit(d, g, state, path) {
                    return Some(c);
                }
            }
        }
        path.pop();
        state.insert(n.to_string(), 2);
        None
    }
    let mut state = BTreeMap::new();
    for n in actual.keys() {
        if let Some(c) = visit(n, &actual, &mut state, &mut Vec::new()) {
            panic!("dependency cycle: {}", c.join(" → "));
        }
    }
}

#[test]
fn the_rules_parse_and_are_not_empty() {
    let r = rules();
    assert!(r.len() >= 10, "{} crates in the deps block", r.len());
    assert!(
        r["polybound-float"].0.is_empty(),
        "the float mirror depends on no exact crate"
    );
    assert!(
        !r["polybound-verify"].0.contains("polybound-geometry"),
        "the verifier shares no code with the engine"
    );
}
