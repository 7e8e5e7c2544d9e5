//! The cases read from files, as the CLI reads them (`parse_grasp`): the fixture files
//! under a directory (one case per vertex of each file's wrench set), and the benchmarks'
//! generated real-data files ([`crate::families`]).

use crate::cases::{Case, Family};
use polybound_exact::Quadratic;
use polybound_geometry::PointContact;
use std::path::{Path, PathBuf};

/// A generated file of the benchmarks' families (`ring-int`, `ring-cad`, `ring-sqrt3`)
/// with k contacts, read exactly as the CLI reads it (`parse_grasp`).
pub fn ring(family: Family, k: usize) -> Case {
    let name = family.name();
    let file = crate::families::family(name, k, 0)
        .filter(|_| name.starts_with("ring-"))
        .unwrap_or_else(|| panic!("{name} is not a planar generated family"));
    let grasp = polybound_model::parse_grasp(&file.to_string())
        .unwrap_or_else(|e| panic!("{name} k = {k}: {e}"));
    let [w] = &grasp.wrench.vertices()[..] else {
        panic!("{name}: one wrench");
    };
    Case {
        id: format!("{name} k={k}"),
        family,
        param_exp: None,
        limit: false,
        contacts: polybound_core::point_contacts(&grasp),
        wrench: w.clone(),
        radicand: grasp.radicand,
    }
}

/// The fixture files under `dir` (recursively, sorted), one case per wrench vertex.
/// Read exactly as the CLI reads them (`parse_grasp`); the field is the file's.
pub fn fixtures(dir: &Path) -> Result<Vec<Case>, String> {
    let mut out = Vec::new();
    for (name, grasp) in read_fixtures(dir, polybound_model::parse_grasp)? {
        let contacts: Vec<PointContact<Quadratic>> = polybound_core::point_contacts(&grasp);
        let vertices = grasp.wrench.vertices();
        for (i, w) in vertices.iter().enumerate() {
            let id = if vertices.len() == 1 {
                format!("fixture {name}")
            } else {
                format!("fixture {name} w{}/{}", i + 1, vertices.len())
            };
            out.push(Case {
                id,
                family: Family::Fixture,
                param_exp: None,
                limit: false,
                contacts: contacts.clone(),
                wrench: w.clone(),
                radicand: grasp.radicand,
            });
        }
    }
    Ok(out)
}

/// Each `*.json` file under `dir` (recursively, sorted by path) read by `parse`: its name
/// (the path under `dir` without the extension) and what `parse` made of it. A file that
/// cannot be read or parsed is an error naming it.
pub(crate) fn read_fixtures<T, E: std::fmt::Display>(
    dir: &Path,
    parse: impl Fn(&str) -> Result<T, E>,
) -> Result<Vec<(String, T)>, String> {
    let mut files = Vec::new();
    collect_json(dir, &mut files)?;
    files.sort();
    files
        .into_iter()
        .map(|file| {
            let at = |e: &dyn std::fmt::Display| format!("{}: {e}", file.display());
            let text = std::fs::read_to_string(&file).map_err(|e| at(&e))?;
            let parsed = parse(&text).map_err(|e| at(&e))?;
            let name = file
                .strip_prefix(dir)
                .unwrap_or(&file)
                .with_extension("")
                .display()
                .to_string();
            Ok((name, parsed))
        })
        .collect()
}

/// The `*.json` files under `dir`, recursively (unsorted).
fn collect_json(dir: &Path, out: &mut Vec<PathBuf>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for entry in entries {
        let path = entry.map_err(|e| format!("{}: {e}", dir.display()))?.path();
        if path.is_dir() {
            collect_json(&path, out)?;
        } else if path.extension().is_some_and(|x| x == "json") {
            out.push(path);
        }
    }
    Ok(())
}

/// The fixtures directory of this repository (compile-time path).
pub fn default_fixtures_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}
