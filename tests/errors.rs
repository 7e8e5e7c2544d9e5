//! Every error polybound reports, end to end: the exit code and stderr of each, as insta
//! snapshots (`tests/snapshots/integration__errors__<ID>.snap`), and `docs/errors.md`, whose table has one
//! row per ID with the message the snapshot holds — `docs_table_is_the_snapshots` keeps the
//! two the same, so the page cannot drift from what polybound prints.
//!
//! Each case writes its file to a fresh directory as `grasp.json` (or `cert.json`) and runs
//! the binary on it; the directory is replaced by nothing in the snapshot, so messages read
//! `polybound: grasp.json: …`. A bad file must exit 2 with one line on stderr naming the
//! file and the field and print nothing on stdout; a command-line error is clap's message.
//!
//! Why one file: it is the catalogue of every error case (one table of IDs, inputs and
//! commands) that `docs_table_is_the_snapshots` compares with docs/errors.md as a whole;
//! split by command, the catalogue and its completeness check would live apart.

use crate::support;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use support::{root, BIN};

/// Two contacts on the x-axis pushing up; the smallest valid grasp.
const TWO: &str = r#"[{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["0", "1"]}]"#;
/// Three contacts, normals through the origin (rank 3).
const THREE: &str = r#"[{"position": ["0", "-1"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["-1", "0"]}, {"position": ["-1", "0"], "normal": ["1", "0"]}]"#;

fn case_dir(id: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("errors")
        .join(id);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Runs polybound in `dir` with `args`, where `FILE` stands for `file` (relative to `dir`);
/// the snapshot body is the exit code, then stderr (and stdout when there is any).
fn run_on(dir: &Path, args: &[&str], file: &Path) -> (Output, String) {
    // relative to the case directory, where polybound runs: messages name `grasp.json`
    let name = file.strip_prefix(dir).unwrap_or(file).display().to_string();
    let args: Vec<String> = args.iter().map(|a| a.replace("FILE", &name)).collect();
    let o = Command::new(BIN)
        .args(&args)
        .current_dir(dir)
        .output()
        .expect("polybound runs");
    let strip = |s: String| s.replace(&format!("{}/", dir.display()), "");
    let mut body = format!(
        "exit: {}\nstderr:\n{}",
        o.status.code().map_or("signal".into(), |c| c.to_string()),
        strip(text(&o.stderr))
    );
    if !o.stdout.is_empty() {
        body.push_str(&format!("stdout:\n{}", strip(text(&o.stdout))));
    }
    (o, body)
}

/// A bad file: exit 2, nothing on stdout, one line on stderr naming the file.
fn assert_file_error(o: &Output, name: &str) {
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(o.stdout.is_empty(), "a failed run prints no report");
    assert_eq!(err.lines().count(), 1, "one line: {err}");
    assert!(
        err.starts_with(&format!("polybound: {name}: ")),
        "names the file: {err}"
    );
}

/// `grasp.json` holding `contents`, run with `args`.
fn file_case(id: &str, args: &[&str], contents: &[u8]) -> String {
    let dir = case_dir(id);
    let file = dir.join("grasp.json");
    std::fs::write(&file, contents).unwrap();
    let (o, body) = run_on(&dir, args, &file);
    assert_file_error(&o, "grasp.json");
    body
}

/// A bad file for `polybound bound`.
macro_rules! bound_error {
    ($id:ident, $contents:expr) => {
        #[test]
        fn $id() {
            let c: String = $contents.into();
            let body = file_case(stringify!($id), &["bound", "FILE"], c.as_bytes());
            insta::assert_snapshot!(stringify!($id), body);
        }
    };
}

/// A bad file (or argument) for any command line, `FILE` standing for the file.
macro_rules! command_error {
    ($id:ident, [$($arg:expr),*], $contents:expr) => {
        #[test]
        fn $id() {
            let c: String = $contents.into();
            let body = file_case(stringify!($id), &[$($arg),*], c.as_bytes());
            insta::assert_snapshot!(stringify!($id), body);
        }
    };
}

/// A grasp with `contacts` and the extra top-level members `rest` (JSON text after a comma).
fn grasp(contacts: &str, rest: &str) -> String {
    format!(r#"{{"contacts": {contacts}, {rest}}}"#)
}

/// [`grasp`] with contact 0's position component 1 replaced by the JSON value `x`.
fn with_number(x: &str) -> String {
    format!(
        r#"{{"contacts": [{{"position": ["0", {x}], "normal": ["0", "1"]}}, {{"position": ["1", "0"], "normal": ["0", "1"]}}], "wrench": ["0", "1", "0"]}}"#
    )
}

fn contacts_json(k: usize) -> String {
    let one = r#"{"position": ["0", "0"], "normal": ["0", "1"]}"#;
    format!("[{}]", vec![one; k].join(", "))
}

// ---------------------------------------------------------------------------------------
// The file itself

#[test]
fn file_missing() {
    let dir = case_dir("file_missing");
    let (o, body) = run_on(&dir, &["bound", "FILE"], &dir.join("grasp.json"));
    assert_file_error(&o, "grasp.json");
    insta::assert_snapshot!("file_missing", body);
}

#[test]
fn file_is_a_directory() {
    let dir = case_dir("file_is_a_directory");
    let sub = dir.join("grasp.json");
    std::fs::create_dir_all(&sub).unwrap();
    let (o, body) = run_on(&dir, &["bound", "FILE"], &sub);
    assert_file_error(&o, "grasp.json");
    insta::assert_snapshot!("file_is_a_directory", body);
}

/// One byte over `MAX_FILE_BYTES` (a sparse file: refused from its size, never read).
#[test]
fn file_too_large() {
    let dir = case_dir("file_too_large");
    let file = dir.join("grasp.json");
    let f = std::fs::File::create(&file).unwrap();
    f.set_len(polybound_model::MAX_FILE_BYTES as u64 + 1)
        .unwrap();
    let (o, body) = run_on(&dir, &["bound", "FILE"], &file);
    assert_file_error(&o, "grasp.json");
    insta::assert_snapshot!("file_too_large", body);
}

/// A certificate beyond 1 GiB (`MAX_CERTIFICATE_BYTES`, 2³⁰) is refused from its size (a
/// sparse file: nothing is written to disk).
#[test]
fn verify_file_too_large() {
    let dir = case_dir("verify_file_too_large");
    let file = dir.join("cert.json");
    let f = std::fs::File::create(&file).unwrap();
    f.set_len((1u64 << 30) + 1).unwrap();
    let (o, body) = run_on(&dir, &["verify", "FILE"], &file);
    assert_file_error(&o, "cert.json");
    insta::assert_snapshot!("verify_file_too_large", body);
}

/// A JSON Lines batch beyond 1 GiB (`MAX_BATCH_FILE_BYTES`) is refused from its size.
#[test]
fn check_batch_file_too_large() {
    let dir = case_dir("check_batch_file_too_large");
    let file = dir.join("grasps.jsonl");
    let f = std::fs::File::create(&file).unwrap();
    f.set_len((1u64 << 30) + 1).unwrap();
    let (o, body) = run_on(&dir, &["check", "--batch", "FILE"], &file);
    assert_file_error(&o, "grasps.jsonl");
    insta::assert_snapshot!("check_batch_file_too_large", body);
}

/// Exactly `MAX_FILE_BYTES` is read (here: a valid grasp padded with spaces).
#[test]
fn file_at_the_size_limit_is_read() {
    let mut t = grasp(TWO, r#""wrench": ["0", "-1", "0"]"#).into_bytes();
    t.resize(polybound_model::MAX_FILE_BYTES, b' ');
    let g = polybound_model::parse_grasp(std::str::from_utf8(&t).unwrap());
    assert!(g.is_ok(), "{g:?}");
}

#[test]
fn file_not_utf8() {
    let body = file_case(
        "file_not_utf8",
        &["bound", "FILE"],
        b"{\"name\": \"caf\xe9\"}",
    );
    insta::assert_snapshot!("file_not_utf8", body);
}

// ---------------------------------------------------------------------------------------
// JSON

bound_error!(json_empty, "");
bound_error!(json_malformed, "{\"contacts\": [\n");
bound_error!(
    json_trailing_characters,
    grasp(TWO, r#""wrench": ["0", "1", "0"]"#) + " x"
);
bound_error!(
    json_duplicate_key,
    format!("{{\"contacts\": {TWO},\n \"wrench\": [\"0\", \"1\", \"0\"],\n \"wrench\": [\"0\", \"2\", \"0\"]}}")
);
bound_error!(json_too_deep, "[".repeat(65) + &"]".repeat(65));
bound_error!(json_not_an_object, "[1, 2]");

// ---------------------------------------------------------------------------------------
// Structure of the file

bound_error!(
    key_unknown,
    grasp(TWO, r#""wrench": ["0", "1", "0"], "fricton": "1/2""#)
);
bound_error!(
    key_unknown_in_contact,
    r#"{"contacts": [{"position": ["0", "0"], "normall": ["0", "1"]}, {"position": ["1", "0"], "normal": ["0", "1"]}], "wrench": ["0", "1", "0"]}"#
);
// found by the parse_grasp fuzzer: a key holding a newline once split the message in two
bound_error!(
    key_unknown_with_a_newline,
    grasp(TWO, r#""wrench": ["0", "1", "0"], "fric\ntion": "1""#)
);
bound_error!(
    key_unknown_in_wrench_box,
    grasp(
        TWO,
        r#""wrench_box": {"centre": ["0", "1", "0"], "half_width": ["0", "0", "0"]}"#
    )
);
bound_error!(
    name_not_a_string,
    grasp(TWO, r#""name": 7, "wrench": ["0", "1", "0"]"#)
);
bound_error!(contacts_missing, r#"{"wrench": ["0", "1", "0"]}"#);
bound_error!(
    contacts_not_an_array,
    r#"{"contacts": {"position": ["0", "0"]}, "wrench": ["0", "1", "0"]}"#
);
bound_error!(
    contacts_too_few,
    grasp(
        r#"[{"position": ["0", "0"], "normal": ["0", "1"]}]"#,
        r#""wrench": ["0", "1", "0"]"#
    )
);
bound_error!(
    contacts_too_many,
    grasp(
        &contacts_json(polybound_model::MAX_CONTACTS + 1),
        r#""wrench": ["0", "1", "0"]"#
    )
);
bound_error!(
    contact_not_an_object,
    grasp(
        r#"[{"position": ["0", "0"], "normal": ["0", "1"]}, ["1", "0"]]"#,
        r#""wrench": ["0", "1", "0"]"#
    )
);
bound_error!(
    contact_missing_normal,
    grasp(
        r#"[{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["1", "0"]}]"#,
        r#""wrench": ["0", "1", "0"]"#
    )
);
bound_error!(vector_wrong_length, grasp(TWO, r#""wrench": ["0", "1"]"#));
bound_error!(vector_not_an_array, grasp(TWO, r#""wrench": "0, 1, 0""#));
bound_error!(
    number_wrong_type,
    grasp(TWO, r#""wrench": ["0", "1", true]"#)
);
bound_error!(number_null, with_number("null"));
bound_error!(
    normal_zero,
    r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "0/5"]}, {"position": ["1", "0"], "normal": ["0", "1"]}], "wrench": ["0", "1", "0"]}"#
);
bound_error!(
    friction_negative,
    grasp(TWO, r#""wrench": ["0", "1", "0"], "friction": "-0.5""#)
);
bound_error!(
    friction_negative_in_contact,
    r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["0", "1"], "friction": "-1/3"}], "wrench": ["0", "1", "0"]}"#
);

// The external wrench

bound_error!(wrench_missing, format!(r#"{{"contacts": {TWO}}}"#));
bound_error!(
    wrench_given_twice,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "force": ["0", "1"], "at": ["0", "0"]"#
    )
);
bound_error!(
    wrench_at_without_force,
    grasp(TWO, r#""wrench": ["0", "1", "0"], "at": ["0", "0"]"#)
);
bound_error!(
    wrench_force_without_at,
    grasp(TWO, r#""force": ["0", "1"]"#)
);
bound_error!(wrenches_empty, grasp(TWO, r#""wrenches": []"#));
bound_error!(
    wrenches_too_many,
    grasp(
        TWO,
        &format!(
            r#""wrenches": [{}]"#,
            vec![r#"["0", "1", "0"]"#; polybound_model::MAX_WRENCH_VERTICES + 1].join(", ")
        )
    )
);
bound_error!(
    wrench_box_missing_half_width,
    grasp(TWO, r#""wrench_box": {"center": ["0", "1", "0"]}"#)
);
bound_error!(
    wrench_box_negative_half_width,
    grasp(
        TWO,
        r#""wrench_box": {"center": ["0", "1", "0"], "half_width": ["0", "-1/10", "0"]}"#
    )
);

// Preload

bound_error!(
    preload_count,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "preload": [{"tangential": "0", "normal": "1"}]"#
    )
);
bound_error!(
    preload_force_and_components,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "preload": [{"force": ["0", "1"], "normal": "1"}, {"tangential": "0", "normal": "1"}]"#
    )
);
bound_error!(
    preload_missing_normal,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "preload": [{"tangential": "0"}, {"tangential": "0", "normal": "1"}]"#
    )
);
bound_error!(
    preload_not_in_equilibrium,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "preload": [{"tangential": 0, "normal": 1}, {"tangential": 0, "normal": 2}]"#
    )
);

// Stiffness

bound_error!(
    stiffness_count,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness": [{"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);
bound_error!(
    stiffness_not_an_interval,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness": [{"tangential": ["1"], "normal": ["1", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);
bound_error!(
    stiffness_negative,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness": [{"tangential": ["-1", "2"], "normal": ["1", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);
bound_error!(
    stiffness_lo_above_hi,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness": [{"tangential": ["1", "2"], "normal": ["3", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);
bound_error!(
    stiffness_hi_zero,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness": [{"tangential": ["0", "0"], "normal": ["1", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);
bound_error!(
    stiffness_ratio_below_one,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness_ratio": "1/2""#
    )
);
bound_error!(
    stiffness_and_ratio,
    grasp(
        TWO,
        r#""wrench": ["0", "1", "0"], "stiffness_ratio": "2", "stiffness": [{"tangential": ["1", "2"], "normal": ["1", "2"]}, {"tangential": ["1", "2"], "normal": ["1", "2"]}]"#
    )
);

// ---------------------------------------------------------------------------------------
// Numbers

bound_error!(number_not_exact, with_number(r#""abc""#));
bound_error!(number_empty, with_number(r#""""#));
bound_error!(number_division_by_zero, with_number(r#""1/(2-2)""#));
bound_error!(number_two_points, with_number(r#""1.2.3""#));
bound_error!(number_ends_early, with_number(r#""1+""#));
bound_error!(number_unclosed_parenthesis, with_number(r#""(1+2""#));
bound_error!(number_sqrt_without_parenthesis, with_number(r#""sqrt 2""#));
bound_error!(number_inf, with_number(r#""inf""#));
bound_error!(number_control_character, with_number(r#""1\u0007""#));
bound_error!(
    number_too_long,
    with_number(&format!(
        "\"{}\"",
        "7".repeat(polybound_exact::MAX_NUMBER_CHARS + 1)
    ))
);
bound_error!(number_exponent_too_large, with_number(r#""1e401""#));
bound_error!(number_exponent_too_large_json, with_number("1e999"));
bound_error!(number_exponent_missing, with_number(r#""2e""#));
bound_error!(
    number_too_many_bits,
    with_number(r#""1e400*1e400*1e400*1e400""#)
);
bound_error!(
    number_nested_too_deeply,
    with_number(&format!("\"{}1{}\"", "(".repeat(40), ")".repeat(40)))
);
bound_error!(number_sqrt_negative, with_number(r#""sqrt(-2)""#));
bound_error!(number_sqrt_irrational, with_number(r#""sqrt(sqrt(2))""#));
bound_error!(
    number_radicand_too_large,
    with_number(r#""sqrt(1000000000001)""#)
);
bound_error!(number_mixed_radicands, with_number(r#""sqrt(2)+sqrt(3)""#));
bound_error!(
    file_mixed_radicands,
    r#"{"contacts": [{"position": ["0", "sqrt(2)"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["sqrt(3)", "1"]}], "wrench": ["0", "1", "0"]}"#
);

// ---------------------------------------------------------------------------------------
// What the engine finds

bound_error!(
    wrench_unbalanced,
    r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}], "wrench": ["0", "0", "1"]}"#
);
command_error!(
    bound_wrench_vertex_out_of_range,
    ["bound", "FILE", "--wrench-vertex", "3"],
    grasp(TWO, r#""wrenches": [["0", "1", "0"], ["0", "2", "0"]]"#)
);
command_error!(
    check_needs_friction,
    ["check", "FILE"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    preload_needs_friction,
    ["preload", "FILE"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    check_wrench_vertex_unbalanced,
    ["check", "FILE"],
    r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}], "wrenches": [["0", "-1", "0"], ["0", "-1", "1"]], "friction": "1"}"#
);
command_error!(
    check_box_corner_unbalanced,
    ["check", "FILE"],
    r#"{"contacts": [{"position": ["0", "0"], "normal": ["0", "1"]}, {"position": ["0", "0"], "normal": ["1", "1"]}], "wrench_box": {"center": ["0", "-1", "0"], "half_width": ["0", "0", "1/10"]}, "friction": "1"}"#
);
command_error!(
    check_certificate_engine_float,
    [
        "check",
        "FILE",
        "--engine",
        "float",
        "--certificate",
        "cert.json"
    ],
    grasp(THREE, r#""wrench": ["0", "-1", "0"], "friction": "1""#)
);
// found by the check fuzzer's oracle: the sharpened bound has no basic solutions to certify
command_error!(
    check_certificate_with_stiffness,
    ["check", "FILE", "--certificate", "cert.json"],
    grasp(
        THREE,
        r#""wrench": ["0", "-1", "0"], "friction": "1", "stiffness_ratio": "2""#
    )
);
command_error!(
    check_float_with_stiffness,
    ["check", "FILE", "--engine", "float"],
    grasp(
        THREE,
        r#""wrench": ["0", "-1", "0"], "friction": "1", "stiffness_ratio": "2""#
    )
);
command_error!(
    check_float_out_of_range,
    ["check", "FILE", "--engine", "float"],
    grasp(THREE, r#""wrench": ["0", "-1e400", "0"], "friction": "1""#)
);
command_error!(
    bound_float_out_of_range,
    ["bound", "FILE", "--engine", "float"],
    grasp(THREE, r#""wrench": ["0", "-1e400", "0"]"#)
);
command_error!(
    bound_float_over_a_set,
    ["bound", "FILE", "--engine", "float", "--whole-set"],
    grasp(TWO, r#""wrenches": [["0", "1", "0"], ["0", "2", "0"]]"#)
);
/// `check --batch` on a path that does not exist.
#[test]
fn check_batch_missing() {
    let dir = case_dir("check_batch_missing");
    let (o, body) = run_on(
        &dir,
        &["check", "--batch", "FILE"],
        &dir.join("grasps.jsonl"),
    );
    assert_file_error(&o, "grasps.jsonl");
    insta::assert_snapshot!("check_batch_missing", body);
}

/// stdout that cannot be written (here `/dev/full`: no space left): exit 2 and a message,
/// with nothing of the report half-claimed as complete.
#[test]
fn report_write_failed() {
    let dir = case_dir("report_write_failed");
    let file = dir.join("grasp.json");
    std::fs::write(&file, grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)).unwrap();
    let full = std::fs::File::create("/dev/full").expect("Linux has /dev/full");
    let o = Command::new(BIN)
        .args(["bound", "grasp.json"])
        .current_dir(&dir)
        .stdout(full)
        .output()
        .unwrap();
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    insta::assert_snapshot!("report_write_failed", format!("exit: 2\nstderr:\n{err}"));
    // The streamed JSON report (either engine) fails with the same message.
    for engine in ["exact", "float"] {
        let full = std::fs::File::create("/dev/full").expect("Linux has /dev/full");
        let o = Command::new(BIN)
            .args(["bound", "grasp.json", "--json", "--engine", engine])
            .current_dir(&dir)
            .stdout(full)
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{engine}");
        assert_eq!(text(&o.stderr), err, "{engine}");
    }
}

/// `--certificate` naming a directory: the certificate cannot be written.
#[test]
fn check_certificate_write_failed() {
    let dir = case_dir("check_certificate_write_failed");
    std::fs::create_dir_all(dir.join("out")).unwrap();
    let file = dir.join("grasp.json");
    std::fs::write(
        &file,
        grasp(THREE, r#""wrench": ["0", "-1", "0"], "friction": "1""#),
    )
    .unwrap();
    let (o, body) = run_on(&dir, &["check", "FILE", "--certificate", "out"], &file);
    assert_eq!(o.status.code(), Some(2), "{body}");
    assert_eq!(text(&o.stderr).lines().count(), 1, "{body}");
    assert!(o.stdout.is_empty(), "{body}");
    insta::assert_snapshot!("check_certificate_write_failed", body);
}

// ---------------------------------------------------------------------------------------
// response (a known stiffness: `--sigma` or single values in the file)

command_error!(
    response_sigma_count,
    ["response", "FILE", "--sigma", "1,1"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    response_sigma_not_exact,
    ["response", "FILE", "--sigma", "1,1,1,1,1,x"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
// a value with a newline is quoted on one line
command_error!(
    response_sigma_with_a_newline,
    ["response", "FILE", "--sigma", "1,1,1,1,1,1\n2"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    response_sigma_not_positive,
    ["response", "FILE", "--sigma", "1,1,0,1,1,1"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    response_no_stiffness,
    ["response", "FILE"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    response_ratio_is_a_range,
    ["response", "FILE"],
    grasp(
        THREE,
        r#""wrench": ["0", "-1", "0"], "stiffness_ratio": "2""#
    )
);
command_error!(
    response_stiffness_interval,
    ["response", "FILE"],
    grasp(
        TWO,
        r#""wrench": ["0", "-1", "0"], "stiffness": [{"tangential": ["1", "2"], "normal": ["1", "1"]}, {"tangential": ["1", "1"], "normal": ["1", "1"]}]"#
    )
);

// ---------------------------------------------------------------------------------------
// plot

command_error!(
    plot_missing_output,
    ["plot", "FILE"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    plot_unknown_view,
    ["plot", "FILE", "-o", "out.svg", "--view", "pie"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    plot_unknown_basis,
    ["plot", "FILE", "-o", "out.svg", "--basis", "polar"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    plot_unknown_format,
    ["plot", "FILE", "-o", "out.svg", "--format", "gif"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    plot_engine_float,
    ["plot", "FILE", "-o", "out.svg", "--engine", "float"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
command_error!(
    plot_dpi_out_of_range,
    ["plot", "FILE", "-o", "out.png", "--dpi", "5"],
    grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)
);
// four contacts: the kernel has dimension 2·4 − 3 = 5, beyond the ν view's 3
command_error!(
    plot_nu_view_kernel_too_large,
    ["plot", "FILE", "-o", "out.svg", "--view", "nu"],
    r#"{"contacts": [{"position": ["0", "-1"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["-1", "0"]}, {"position": ["-1", "0"], "normal": ["1", "0"]}, {"position": ["0", "1"], "normal": ["0", "-1"]}], "wrench": ["0", "-1", "0"]}"#
);
command_error!(
    plot_wrench_vertex_out_of_range,
    ["plot", "FILE", "-o", "out.svg", "--wrench-vertex", "3"],
    grasp(THREE, r#""wrenches": [["0", "-1", "0"], ["0", "-2", "0"]]"#)
);

/// `-o` naming a directory: the picture cannot be written; the message names the output.
#[test]
fn plot_write_failed() {
    let dir = case_dir("plot_write_failed");
    std::fs::create_dir_all(dir.join("out.svg")).unwrap();
    let file = dir.join("grasp.json");
    std::fs::write(&file, grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)).unwrap();
    let (o, body) = run_on(&dir, &["plot", "FILE", "-o", "out.svg"], &file);
    assert_file_error(&o, "out.svg");
    insta::assert_snapshot!("plot_write_failed", body);
}

// ---------------------------------------------------------------------------------------
// The command line (clap's messages: several lines, exit 2)

/// Runs a command line in a fresh directory holding a valid `grasp.json`.
fn cli_case(id: &str, args: &[&str]) -> (Output, String) {
    let dir = case_dir(id);
    let file = dir.join("grasp.json");
    std::fs::write(&file, grasp(THREE, r#""wrench": ["0", "-1", "0"]"#)).unwrap();
    run_on(&dir, args, &file)
}

macro_rules! cli_error {
    ($id:ident, [$($arg:expr),*]) => {
        #[test]
        fn $id() {
            let (o, body) = cli_case(stringify!($id), &[$($arg),*]);
            assert_eq!(o.status.code(), Some(2), "{body}");
            assert!(o.stdout.is_empty());
            insta::assert_snapshot!(stringify!($id), body);
        }
    };
}

/// No subcommand: clap's help on stderr, exit 2. Only its first line and its usage line are
/// snapshotted: the list of commands grows with the tool.
#[test]
fn cli_no_command() {
    let (o, _) = cli_case("cli_no_command", &[]);
    assert_eq!(o.status.code(), Some(2));
    assert!(o.stdout.is_empty());
    let err = text(&o.stderr);
    let kept: Vec<&str> = err
        .lines()
        .enumerate()
        .filter(|(i, l)| *i == 0 || l.starts_with("Usage:"))
        .map(|(_, l)| l)
        .collect();
    assert_eq!(kept.len(), 2, "{err}");
    insta::assert_snapshot!(
        "cli_no_command",
        format!("exit: 2\nstderr:\n{}\n", kept.join("\n"))
    );
}
cli_error!(cli_unknown_command, ["bounds", "FILE"]);
cli_error!(cli_missing_file_argument, ["bound"]);
cli_error!(cli_unknown_option, ["bound", "FILE", "--jsno"]);
cli_error!(cli_bad_engine, ["bound", "FILE", "--engine", "quantum"]);
cli_error!(cli_bad_algorithm, ["bound", "FILE", "--algorithm", "fast"]);
cli_error!(
    cli_wrench_vertex_not_a_number,
    ["bound", "FILE", "--wrench-vertex", "one"]
);
cli_error!(
    cli_whole_set_and_wrench_vertex,
    ["bound", "FILE", "--whole-set", "--wrench-vertex", "1"]
);
cli_error!(
    cli_timeout_not_a_number,
    ["bound", "FILE", "--timeout", "soon"]
);
cli_error!(
    cli_timeout_not_positive,
    ["bound", "FILE", "--timeout", "0"]
);

/// A run that takes far longer than the budget: 20 contacts on a circle by the paper's
/// route (`--algorithm simplex`: a linear program per orthant, which docs/scale.md reports
/// not finishing at k = 10 in the time available), so a budget of 1 s is exceeded,
/// cleanly. Its report would be small (C(40, 3) bases), so `bound`'s size guard stays out.
#[test]
fn cli_timeout_exceeded() {
    let k = 20;
    let contacts: Vec<String> = (0..k)
        .map(|i| {
            // rational points on the unit circle, t = 3(2i − k)/k
            let (n, d) = (3 * (2 * i as i64 - k as i64), k as i64);
            let (x, y, r) = (d * d - n * n, 2 * n * d, d * d + n * n);
            format!(
                r#"{{"position": ["{x}/{r}", "{y}/{r}"], "normal": ["{}/{r}", "{}/{r}"]}}"#,
                -x, -y
            )
        })
        .collect();
    let body = file_case(
        "cli_timeout_exceeded",
        &["bound", "FILE", "--algorithm", "simplex", "--timeout", "1"],
        grasp(
            &format!("[{}]", contacts.join(", ")),
            r#""wrench": ["0", "-1", "0"]"#,
        )
        .as_bytes(),
    );
    insta::assert_snapshot!("cli_timeout_exceeded", body);
}

// ---------------------------------------------------------------------------------------
// verify

/// A real certificate of a small passing grasp (via `check --certificate`), made once:
/// tests run in parallel, and each making it in the same directory (which `case_dir`
/// empties) raced — one test's `remove_dir_all` under another's read.
fn certificate() -> serde_json::Value {
    static CERTIFICATE: std::sync::OnceLock<serde_json::Value> = std::sync::OnceLock::new();
    CERTIFICATE.get_or_init(make_certificate).clone()
}

fn make_certificate() -> serde_json::Value {
    let dir = case_dir("certificate-source");
    let file = dir.join("grasp.json");
    std::fs::write(
        &file,
        grasp(THREE, r#""wrench": ["0", "-1", "0"], "friction": "1""#),
    )
    .unwrap();
    let cert = dir.join("cert.json");
    let o = Command::new(BIN)
        .args([
            "check".as_ref(),
            file.as_os_str(),
            "--certificate".as_ref(),
            cert.as_os_str(),
        ])
        .output()
        .unwrap();
    assert!(
        o.status.code().is_some_and(|c| c < 2),
        "{}",
        text(&o.stderr)
    );
    serde_json::from_str(&std::fs::read_to_string(cert).unwrap()).unwrap()
}

/// `cert.json` holding `contents`, run through `verify` with the extra `args`.
fn verify_case(id: &str, contents: &str, args: &[&str]) -> (Output, String) {
    let dir = case_dir(id);
    let file = dir.join("cert.json");
    std::fs::write(&file, contents).unwrap();
    let mut all = vec!["verify", "FILE"];
    all.extend_from_slice(args);
    run_on(&dir, &all, &file)
}

macro_rules! verify_error {
    ($id:ident, $contents:expr) => {
        verify_error!($id, $contents, []);
    };
    ($id:ident, $contents:expr, [$($arg:expr),*]) => {
        #[test]
        fn $id() {
            let c: String = $contents;
            let (o, body) = verify_case(stringify!($id), &c, &[$($arg),*]);
            assert_file_error(&o, "cert.json");
            insta::assert_snapshot!(stringify!($id), body);
        }
    };
}

fn tampered(f: impl FnOnce(&mut serde_json::Value)) -> String {
    let mut c = certificate();
    f(&mut c);
    serde_json::to_string_pretty(&c).unwrap()
}

verify_error!(verify_not_json, "polybound-certificate v1".to_string());
#[test]
fn verify_not_utf8() {
    let dir = case_dir("verify_not_utf8");
    let file = dir.join("cert.json");
    std::fs::write(&file, b"{\"format\": \"caf\xe9\"}").unwrap();
    let (o, body) = run_on(&dir, &["verify", "FILE"], &file);
    assert_file_error(&o, "cert.json");
    insta::assert_snapshot!("verify_not_utf8", body);
}
verify_error!(
    verify_values_count,
    tampered(|c| c["vertices"][0]["force_change"] = serde_json::json!(["0"]))
);
// a value with a newline is quoted on one line
verify_error!(
    verify_number_with_a_newline,
    tampered(|c| c["vertices"][0]["force_change"][0] = "1\n2".into())
);
verify_error!(
    verify_not_a_certificate,
    grasp(THREE, r#""wrench": ["0", "-1", "0"], "friction": "1""#)
);
verify_error!(
    verify_wrong_format,
    tampered(|c| c["format"] = "polybound-report".into())
);
verify_error!(verify_wrong_version, tampered(|c| c["version"] = 2.into()));
verify_error!(
    verify_number_not_exact,
    tampered(|c| c["vertices"][0]["force_change"][0] = "0.5.5".into())
);
verify_error!(verify_engine_float, tampered(|_| {}), ["--engine", "float"]);

/// A certificate whose embedded grasp is not a valid file is invalid (exit 1, on stdout).
#[test]
fn verify_embedded_input_invalid() {
    let c = tampered(|c| c["input"]["contacts"] = serde_json::json!([]));
    let (o, body) = verify_case("verify_embedded_input_invalid", &c, &[]);
    assert_eq!(o.status.code(), Some(1), "{body}");
    assert!(o.stderr.is_empty(), "{body}");
    insta::assert_snapshot!("verify_embedded_input_invalid", body);
}

/// A certificate that reads but does not re-derive: exit 1, the reason on stdout.
#[test]
fn verify_invalid_certificate() {
    let c = tampered(|c| c["vertices"][0]["force_change"][1] = "12345/7".into());
    let (o, body) = verify_case("verify_invalid_certificate", &c, &[]);
    assert_eq!(o.status.code(), Some(1), "{body}");
    assert!(o.stderr.is_empty(), "{body}");
    insta::assert_snapshot!("verify_invalid_certificate", body);
}

/// A certificate whose values are longer than any input number may be (a wrench of
/// 190-digit-scale values gives vertices of hundreds of digits) must still verify: computed
/// values read back with `polybound_exact::parse_value`, not with the input limits of
/// `parse_number` (crates/verify read them with `parse_number` and refused such files).
#[test]
fn verify_reads_values_longer_than_input_numbers() {
    let dir = case_dir("verify_long_values");
    let file = dir.join("grasp.json");
    std::fs::write(
        &file,
        grasp(
            THREE,
            r#""wrench": ["1e-190", "3/7e-190", "1/3"], "friction": "1/2""#,
        ),
    )
    .unwrap();
    let cert = dir.join("cert.json");
    let o = Command::new(BIN)
        .args([
            "check".as_ref(),
            file.as_os_str(),
            "--certificate".as_ref(),
            cert.as_os_str(),
        ])
        .output()
        .unwrap();
    assert!(
        o.status.code().is_some_and(|c| c < 2),
        "{}",
        text(&o.stderr)
    );
    // the case is real: some computed value is longer than an input number may be
    let c = std::fs::read_to_string(&cert).unwrap();
    let longest = c
        .split('"')
        .skip(1)
        .step_by(2)
        .map(str::len)
        .max()
        .unwrap_or(0);
    assert!(longest > polybound_exact::MAX_NUMBER_CHARS, "{longest}");
    let o = Command::new(BIN)
        .args(["verify".as_ref(), cert.as_os_str()])
        .output()
        .unwrap();
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}{}",
        text(&o.stdout),
        text(&o.stderr)
    );
}

// ---------------------------------------------------------------------------------------
// Limits at their edge: the limit itself is accepted

#[test]
fn limits_are_inclusive() {
    let parse = |t: &str| polybound_model::parse_grasp(t).map(|_| ());
    let n = format!("\"{}\"", "7".repeat(polybound_exact::MAX_NUMBER_CHARS));
    assert_eq!(parse(&with_number(&n)), Ok(()));
    assert_eq!(parse(&with_number(r#""1e400""#)), Ok(()));
    assert_eq!(parse(&with_number(r#""1e-400""#)), Ok(()));
    assert_eq!(parse(&with_number(r#""sqrt(1000000000000)""#)), Ok(()));
    assert_eq!(parse(&with_number(r#""1e400*1e400*1e400""#)), Ok(()));
    let k = polybound_model::MAX_CONTACTS;
    assert_eq!(
        parse(&grasp(&contacts_json(k), r#""wrench": ["0", "1", "0"]"#)),
        Ok(())
    );
    let r = polybound_model::MAX_WRENCH_VERTICES;
    let ws = vec![r#"["0", "1", "0"]"#; r].join(", ");
    assert_eq!(
        parse(&grasp(TWO, &format!(r#""wrenches": [{ws}]"#))),
        Ok(())
    );
    let depth = 64;
    let nested = "[".repeat(depth) + &"]".repeat(depth);
    assert!(polybound_model::json::parse_json(&nested).is_ok());
}

/// `check` over a wrench set of `MAX_WRENCH_VERTICES` distinct vertices runs (2 contacts:
/// C(4, 3) = 4 bases per vertex) and finishes quickly.
#[test]
fn check_at_the_wrench_vertex_limit_runs() {
    let r = polybound_model::MAX_WRENCH_VERTICES;
    let ws: Vec<String> = (0..r)
        .map(|i| format!(r#"["{}/{r}", "-1", "0"]"#, i))
        .collect();
    let dir = case_dir("check_at_the_wrench_vertex_limit");
    let file = dir.join("grasp.json");
    let contacts = r#"[{"position": ["-1", "0"], "normal": ["0", "1"]}, {"position": ["1", "0"], "normal": ["0", "1"]}]"#;
    std::fs::write(
        &file,
        grasp(
            contacts,
            &format!(r#""wrenches": [{}], "friction": "1""#, ws.join(", ")),
        ),
    )
    .unwrap();
    let t = std::time::Instant::now();
    let o = Command::new(BIN)
        .args(["check".as_ref(), file.as_os_str(), "--json".as_ref()])
        .output()
        .unwrap();
    assert!(
        o.status.code().is_some_and(|c| c < 2),
        "{}",
        text(&o.stderr)
    );
    assert!(t.elapsed().as_secs() < 60, "{:?}", t.elapsed());
}

// ---------------------------------------------------------------------------------------
// docs/errors.md

/// The stderr of a snapshot, as the docs show it (first line, without `polybound: `).
fn snapshot_message(id: &str) -> Option<(String, String)> {
    let path = root()
        .join("tests/snapshots")
        .join(format!("integration__errors__{id}.snap"));
    let s = std::fs::read_to_string(path).ok()?;
    // header between the first two `---` lines
    let body = s.splitn(3, "---\n").nth(2)?;
    let mut lines = body.lines();
    let exit = lines.next()?.trim_start_matches("exit: ").to_string();
    let _stderr = lines.next()?;
    let first = lines.next().unwrap_or("").to_string();
    let message = if first == "stdout:" {
        lines.next().unwrap_or("").to_string()
    } else {
        first
    };
    Some((exit, message))
}

/// Rows `| `id` | exit | `` message `` | cause |` of the section "Every error" of
/// docs/errors.md.
fn docs_rows() -> Vec<(String, String, String)> {
    let docs = std::fs::read_to_string(root().join("docs/errors.md")).expect("docs/errors.md");
    let section = docs
        .split("\n## ")
        .find(|s| s.starts_with("Every error"))
        .expect("docs/errors.md has a section `## Every error`");
    section
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| {
            let cells: Vec<&str> = l.split(" | ").collect();
            let id = cells[0]
                .trim_start_matches("| `")
                .trim_end_matches('`')
                .to_string();
            let exit = cells[1].trim().to_string();
            let m = cells[2].trim();
            let m = m
                .strip_prefix("`` ")
                .and_then(|m| m.strip_suffix(" ``"))
                .unwrap_or(m);
            (id, exit, m.to_string())
        })
        .collect()
}

#[test]
fn docs_table_is_the_snapshots() {
    let rows = docs_rows();
    let mut problems = Vec::new();
    for (id, exit, message) in &rows {
        match snapshot_message(id) {
            None => problems.push(format!(
                "{id}: in docs/errors.md, but no snapshot integration__errors__{id}.snap"
            )),
            Some((e, m)) => {
                if &e != exit {
                    problems.push(format!("{id}: docs say exit {exit}, the snapshot {e}"));
                }
                if &m != message {
                    problems.push(format!("{id}:\n  docs:     {message}\n  snapshot: {m}"));
                }
            }
        }
    }
    let dir = root().join("tests/snapshots");
    for entry in std::fs::read_dir(dir).unwrap() {
        let name = entry.unwrap().file_name().to_string_lossy().into_owned();
        if let Some(id) = name
            .strip_prefix("integration__errors__")
            .and_then(|n| n.strip_suffix(".snap"))
        {
            if !rows.iter().any(|(r, _, _)| r == id) {
                problems.push(format!("{id}: a tested error missing from docs/errors.md"));
            }
        }
    }
    assert!(problems.is_empty(), "\n{}", problems.join("\n"));
}
