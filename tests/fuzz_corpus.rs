//! Replays the committed fuzz corpus (`fuzz/corpus/TARGET/*`) through the fuzz targets'
//! own bodies (`fuzz/src/lib.rs`, included here as a module), on stable and without
//! cargo-fuzz: every input the fuzzer ever kept must still run without a panic and keep the
//! targets' oracles. `.ci/fuzz-replay` runs this test.

#[path = "../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod targets;

use std::path::Path;

fn replay(target: &str, body: fn(&[u8])) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fuzz/corpus")
        .join(target);
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    assert!(
        !files.is_empty(),
        "{}: an empty corpus replays nothing",
        dir.display()
    );
    let mut failed = Vec::new();
    for f in &files {
        let data = std::fs::read(f).unwrap();
        if std::panic::catch_unwind(|| body(&data)).is_err() {
            failed.push(f.display().to_string());
        }
    }
    assert!(
        failed.is_empty(),
        "{} of {} {target} corpus inputs panic (run one with `cargo fuzz run {target} FILE`):\n{}",
        failed.len(),
        files.len(),
        failed.join("\n")
    );
}

#[test]
fn parse_number_corpus() {
    replay("parse_number", targets::parse_number);
}

#[test]
fn parse_grasp_corpus() {
    replay("parse_grasp", targets::parse_grasp);
}

#[test]
fn bound_corpus() {
    replay("bound", targets::bound);
}

#[test]
fn check_corpus() {
    replay("check", targets::check);
}

#[test]
fn verify_corpus() {
    replay("verify", targets::verify);
}
