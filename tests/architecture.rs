//! docs/ARCHITECTURE.md's dependency rules hold: every dependency of a workspace crate on
//! another one (from `cargo metadata`) is on the crate's line of the ```` ```deps ```` block,
//! every workspace crate has a line, and the dependency graph (normal and dev edges) has no
//! cycle. And every repository path that a document or a comment cites exists.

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

/// The files whose text may cite repository paths: documents, sources, scripts, manifests.
fn citing_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let skip = [
        "target",
        ".git",
        "snapshots",
        "out",
        "node_modules",
        ".venv",
        "venv",
    ];
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if p.is_dir() {
            if !skip.contains(&name.as_str()) && !name.starts_with('.') || name == ".ci" {
                citing_files(&p, out);
            }
        } else if [".rs", ".md", ".py", ".toml", ".sh"]
            .iter()
            .any(|x| name.ends_with(x))
            || name == "run"
        {
            out.push(p);
        }
    }
}

/// The repository paths cited in `text`: a run of path characters that starts, after a
/// character that cannot be part of a path, with a top-level directory of the repository.
/// A path followed by `<`, `{` or `*` is a pattern (`tests/snapshots/errors__<id>.snap`) and
/// is skipped, as is one ending in a directory separator inside a pattern.
fn cited_paths(text: &str) -> Vec<String> {
    const ROOTS: [&str; 12] = [
        "crates/",
        "src/",
        "tests/",
        "docs/",
        "fixtures/",
        "fixtures3d/",
        "benches/",
        "python/",
        "designs/",
        "examples/",
        ".ci/",
        "fuzz/",
    ];
    let is_path = |c: char| c.is_ascii_alphanumeric() || "_./-".contains(c);
    let bytes: Vec<char> = text.chars().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let starts = i == 0 || !is_path(bytes[i - 1]);
        let rest: String = bytes[i..bytes.len().min(i + 12)].iter().collect();
        if starts && ROOTS.iter().any(|r| rest.starts_with(r)) {
            let mut j = i;
            while j < bytes.len() && is_path(bytes[j]) {
                j += 1;
            }
            let pattern = j < bytes.len() && "<{*".contains(bytes[j]);
            let path: String = bytes[i..j].iter().collect();
            let path = path.trim_end_matches('.').to_string();
            if !pattern && !path.ends_with('/') {
                found.push(path);
            }
            i = j;
        } else {
            i += 1;
        }
    }
    found
}

#[test]
fn every_cited_path_exists() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    citing_files(root, &mut files);
    files.sort();
    assert!(files.len() > 100, "{} files scanned", files.len());
    let mut missing = Vec::new();
    let mut cited = 0;
    for f in &files {
        let Ok(text) = std::fs::read_to_string(f) else {
            continue;
        };
        let rel = f.strip_prefix(root).unwrap();
        // A path resolves from the repository root, from the citing file's directory, or
        // (inside a crate or the Python package) from that package's root.
        let mut bases = vec![root.to_path_buf(), f.parent().unwrap().to_path_buf()];
        let parts: Vec<_> = rel.components().collect();
        if parts.len() > 2 && parts[0].as_os_str() == "crates" {
            bases.push(root.join("crates").join(parts[1]));
        }
        if parts.len() > 1 && parts[0].as_os_str() == "python" {
            bases.push(root.join("python"));
        }
        for (n, line) in text.lines().enumerate() {
            for p in cited_paths(line) {
                cited += 1;
                if !bases.iter().any(|b| b.join(&p).exists()) {
                    missing.push(format!("{}:{}: {p}", rel.display(), n + 1));
                }
            }
        }
    }
    assert!(
        cited > 200,
        "only {cited} citations found: the scanner is broken"
    );
    assert!(
        missing.is_empty(),
        "cited paths that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_path_scanner_finds_paths_and_skips_patterns() {
    assert_eq!(
        cited_paths("see `crates/kernel/src/ring.rs` and docs/math.md."),
        ["crates/kernel/src/ring.rs", "docs/math.md"]
    );
    assert!(
        cited_paths("tests/snapshots/errors__<id>.snap and tests/golden/out/{name}").is_empty()
    );
    assert!(cited_paths("mysrc/x.rs and a_tests/y.rs").is_empty());
}
