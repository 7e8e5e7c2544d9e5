//! The shared helper module of the integration tests: the binary, the repository root, a
//! run of the binary and its output as text, and scratch directories. `tests/main.rs`
//! declares it once; a test module writes `use crate::support;` and imports what it uses.
//! Items a build does not use stay allowed (`#[allow(dead_code)]`), so that a module can be
//! compiled on its own while it is written.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The path of the polybound binary under test.
#[allow(dead_code)]
pub const BIN: &str = env!("CARGO_BIN_EXE_polybound");

/// The repository root (`CARGO_MANIFEST_DIR`), where fixture paths are relative to.
#[allow(dead_code)]
pub fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the binary with `args` from the repository root (so paths in messages are relative
/// and stable) and returns its output.
#[allow(dead_code)]
pub fn polybound(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs")
}

/// A run's stdout as text (panics if it is not UTF-8).
#[allow(dead_code)]
pub fn stdout(o: &Output) -> String {
    String::from_utf8(o.stdout.clone()).unwrap()
}

/// A run's stderr as text (panics if it is not UTF-8).
#[allow(dead_code)]
pub fn stderr(o: &Output) -> String {
    String::from_utf8(o.stderr.clone()).unwrap()
}

/// The scratch directory `CARGO_TARGET_TMPDIR/polybound-{name}-{pid}` of this test process,
/// created if missing (kept, not emptied). Tests run in parallel: give each its own `name`
/// where they must not share files.
#[allow(dead_code)]
pub fn scratch_dir(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("polybound-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Every `*.json` file under `dir`, at any depth, sorted.
#[allow(dead_code)]
pub fn json_files(dir: &Path) -> Vec<PathBuf> {
    let mut files = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).expect("a readable directory") {
            let p = e.expect("a directory entry").path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|x| x == "json") {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}
