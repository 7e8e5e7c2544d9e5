//! Golden outputs: every user-visible output of polybound, frozen byte for byte.
//!
//! Each case of `tests/golden/cases.txt` (and, with `GOLDEN_SLOW=1`, of
//! `tests/golden/cases-slow.txt`) is a line `NAME<TAB>INPUT<TAB>ARGS`: the binary runs as
//! `polybound ARGS... INPUT` from the repository root (INPUT `-`: no input argument; ARGS
//! split at spaces), and its stdout, exit code, stderr and written file must equal
//! `tests/golden/out/<NAME>.{stdout,meta,file}` exactly. `{out}` in an argument stands for a
//! scratch path (`CARGO_TARGET_TMPDIR/golden/NAME`); the file the argument names is the
//! case's written file. Before comparing, stdout and stderr are normalised: the scratch path
//! reads `{out}`, and `"seconds":NUMBER` (the timing of `check --batch` lines) reads
//! `"seconds":"<t>"`. `tests/golden/regen.sh BINARY` writes the stored files with the same
//! rules (keep the two in step); `tests/golden/README.md` says when a stored output may
//! change.
//!
//! Cases run on `available_parallelism()` threads (`GOLDEN_THREADS=N` overrides);
//! `GOLDEN_FILTER=TEXT` runs only the cases whose name contains TEXT; a case running longer
//! than `GOLDEN_CASE_TIMEOUT` seconds (default 300) is killed and reported;
//! `GOLDEN_TIMES=FILE` writes every case's wall time there, slowest first. Every mismatch is
//! reported, then the test fails.

use crate::support;

use std::collections::HashSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};
use support::{root, BIN};

fn golden_dir() -> PathBuf {
    root().join("tests/golden")
}

/// One manifest line.
#[derive(Debug, Clone)]
struct Case {
    /// `cases.txt:LINE`, for messages.
    origin: String,
    name: String,
    input: Option<String>,
    args: Vec<String>,
}

impl Case {
    /// The scratch prefix `{out}` stands for.
    fn out_prefix(&self, scratch: &Path) -> String {
        format!("{}/{}", scratch.display(), self.name)
    }

    /// argv after `polybound`, and the file an `{out}` argument names (if any).
    fn argv(&self, scratch: &Path) -> (Vec<String>, Option<PathBuf>) {
        let prefix = self.out_prefix(scratch);
        let mut written = None;
        let mut argv: Vec<String> = self
            .args
            .iter()
            .map(|a| {
                if a.contains("{out}") {
                    let s = a.replace("{out}", &prefix);
                    written = Some(PathBuf::from(&s));
                    s
                } else {
                    a.clone()
                }
            })
            .collect();
        if let Some(input) = &self.input {
            argv.push(input.clone());
        }
        (argv, written)
    }

    /// The command as a shell line (relative to the repository root), for messages.
    fn display(&self) -> String {
        let mut s = String::from("polybound");
        for a in &self.args {
            s.push(' ');
            s.push_str(a);
        }
        if let Some(i) = &self.input {
            s.push(' ');
            s.push_str(i);
        }
        s
    }
}

fn valid_name(name: &str) -> bool {
    !name.is_empty()
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'.' || b == b'_' || b == b'-')
}

/// Parses a manifest exactly as `regen.sh` does (see the module doc).
fn parse_manifest(path: &Path) -> Vec<Case> {
    let text = std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
    let file = path.file_name().unwrap().to_string_lossy().into_owned();
    let mut cases = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let origin = format!("{file}:{}", i + 1);
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line.split('\t').filter(|f| !f.is_empty()).collect();
        assert!(
            fields.len() == 3,
            "{origin}: want NAME<TAB>INPUT<TAB>ARGS, got {line:?}"
        );
        let name = fields[0].to_string();
        assert!(valid_name(&name), "{origin}: bad case name {name:?}");
        let input = (fields[1] != "-").then(|| fields[1].to_string());
        let args: Vec<String> = fields[2].split_whitespace().map(String::from).collect();
        assert!(!args.is_empty(), "{origin}: no arguments");
        cases.push(Case {
            origin,
            name,
            input,
            args,
        });
    }
    cases
}

/// Replaces every occurrence of `from` by `to` (bytes).
fn replace_bytes(hay: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
    if from.is_empty() {
        return hay.to_vec();
    }
    let mut out = Vec::with_capacity(hay.len());
    let mut i = 0;
    while i < hay.len() {
        if hay[i..].starts_with(from) {
            out.extend_from_slice(to);
            i += from.len();
        } else {
            out.push(hay[i]);
            i += 1;
        }
    }
    out
}

/// `"seconds":NUMBER` → `"seconds":"<t>"` (NUMBER: one or more of `-+0-9.eE`), as
/// regen.sh's `s/"seconds":[-+0-9.eE]+/"seconds":"<t>"/g`.
fn normalise_seconds(text: &[u8]) -> Vec<u8> {
    const KEY: &[u8] = b"\"seconds\":";
    let number = |b: u8| b.is_ascii_digit() || matches!(b, b'-' | b'+' | b'.' | b'e' | b'E');
    let mut out = Vec::with_capacity(text.len());
    let mut i = 0;
    while i < text.len() {
        if text[i..].starts_with(KEY) {
            let start = i + KEY.len();
            let mut end = start;
            while end < text.len() && number(text[end]) {
                end += 1;
            }
            if end > start {
                out.extend_from_slice(b"\"seconds\":\"<t>\"");
                i = end;
                continue;
            }
        }
        out.push(text[i]);
        i += 1;
    }
    out
}

fn normalise(text: &[u8], out_prefix: &str) -> Vec<u8> {
    normalise_seconds(&replace_bytes(text, out_prefix.as_bytes(), b"{out}"))
}

/// `exit=N` / `exit=signal N` / `exit=none`, as regen.sh writes it (bash reports a signal
/// as 128 + N).
fn exit_line(status: &ExitStatus) -> String {
    if let Some(c) = status.code() {
        return format!("exit={c}");
    }
    #[cfg(unix)]
    {
        use std::os::unix::process::ExitStatusExt;
        if let Some(s) = status.signal() {
            return format!("exit=signal {s}");
        }
    }
    "exit=none".to_string()
}

struct Ran {
    stdout: Vec<u8>,
    meta: Vec<u8>,
    file: Option<Vec<u8>>,
    seconds: f64,
}

/// Runs one case; Err on a timeout or a failure to start.
fn run(case: &Case, scratch: &Path, timeout: Duration) -> Result<Ran, String> {
    let (argv, written) = case.argv(scratch);
    if let Some(w) = &written {
        let _ = std::fs::remove_file(w);
    }
    let started = Instant::now();
    let mut child = Command::new(BIN)
        .args(&argv)
        .current_dir(root())
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| format!("cannot start {BIN}: {e}"))?;
    let mut so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let out_reader = std::thread::spawn(move || {
        let mut b = Vec::new();
        so.read_to_end(&mut b).map(|_| b)
    });
    let err_reader = std::thread::spawn(move || {
        let mut b = Vec::new();
        se.read_to_end(&mut b).map(|_| b)
    });
    let mut nap = Duration::from_millis(1);
    let status = loop {
        match child.try_wait() {
            Ok(Some(s)) => break s,
            Ok(None) if started.elapsed() > timeout => {
                let _ = child.kill();
                let _ = child.wait();
                return Err(format!("timed out after {} s", timeout.as_secs()));
            }
            Ok(None) => {
                std::thread::sleep(nap);
                nap = (nap * 2).min(Duration::from_millis(20));
            }
            Err(e) => return Err(format!("wait failed: {e}")),
        }
    };
    let stdout = out_reader.join().unwrap().map_err(|e| e.to_string())?;
    let stderr = err_reader.join().unwrap().map_err(|e| e.to_string())?;
    let seconds = started.elapsed().as_secs_f64();
    let prefix = case.out_prefix(scratch);
    let mut meta = exit_line(&status).into_bytes();
    meta.push(b'\n');
    meta.extend(normalise(&stderr, &prefix));
    let file = match &written {
        Some(w) if w.is_file() => Some(std::fs::read(w).map_err(|e| e.to_string())?),
        _ => None,
    };
    Ok(Ran {
        stdout: normalise(&stdout, &prefix),
        meta,
        file,
        seconds,
    })
}

fn clip(s: &str) -> String {
    const MAX: usize = 300;
    if s.chars().count() <= MAX {
        format!("{s:?}")
    } else {
        let head: String = s.chars().take(MAX).collect();
        format!("{head:?}… ({} chars)", s.chars().count())
    }
}

/// Where `actual` first differs from `expected`, by line.
fn first_difference(expected: &[u8], actual: &[u8]) -> String {
    let e = String::from_utf8_lossy(expected);
    let a = String::from_utf8_lossy(actual);
    let el: Vec<&str> = e.split_inclusive('\n').collect();
    let al: Vec<&str> = a.split_inclusive('\n').collect();
    for i in 0..el.len().max(al.len()) {
        match (el.get(i), al.get(i)) {
            (Some(x), Some(y)) if x == y => continue,
            (Some(x), Some(y)) => {
                return format!(
                    "first difference at line {}:\n      expected: {}\n      actual:   {}",
                    i + 1,
                    clip(x),
                    clip(y)
                )
            }
            (Some(x), None) => {
                return format!(
                    "actual ends after line {} ({} lines expected); expected line {}: {}",
                    al.len(),
                    el.len(),
                    i + 1,
                    clip(x)
                )
            }
            (None, Some(y)) => {
                return format!(
                    "actual has more lines than the expected {}; line {}: {}",
                    el.len(),
                    i + 1,
                    clip(y)
                )
            }
            (None, None) => unreachable!(),
        }
    }
    format!(
        "the bytes differ but not the lossy UTF-8 lines ({} vs {} bytes)",
        expected.len(),
        actual.len()
    )
}

/// Compares a run with the stored files; the mismatches, one paragraph each.
fn compare(case: &Case, ran: &Ran, out: &Path) -> Vec<String> {
    let mut problems = Vec::new();
    let mut check = |what: &str, ext: &str, actual: Option<&[u8]>| {
        let stored = std::fs::read(out.join(format!("{}.{ext}", case.name))).ok();
        match (stored, actual) {
            (Some(e), Some(a)) if e == a => {}
            (Some(e), Some(a)) => problems.push(format!("  {what}: {}", first_difference(&e, a))),
            (None, Some(_)) => problems.push(format!(
                "  {what}: no stored out/{}.{ext} (run tests/golden/regen.sh)",
                case.name
            )),
            (Some(_), None) => problems.push(format!(
                "  {what}: out/{}.{ext} is stored, but the run wrote no file",
                case.name
            )),
            (None, None) => {}
        }
    };
    check("stdout", "stdout", Some(&ran.stdout));
    check("exit code and stderr", "meta", Some(&ran.meta));
    check("written file", "file", ran.file.as_deref());
    problems
}

#[test]
fn golden_outputs() {
    let dir = golden_dir();
    let out = dir.join("out");
    let slow = std::env::var("GOLDEN_SLOW").is_ok_and(|v| !v.is_empty() && v != "0");
    let all: Vec<Case> = ["cases.txt", "cases-slow.txt"]
        .iter()
        .map(|m| dir.join(m))
        .filter(|p| p.is_file())
        .flat_map(|p| parse_manifest(&p))
        .collect();

    // Names are unique, and out/ holds the files of manifest cases only.
    let mut names = HashSet::new();
    for c in &all {
        assert!(
            names.insert(c.name.clone()),
            "{}: duplicate case {}",
            c.origin,
            c.name
        );
    }
    let mut orphans: Vec<String> = std::fs::read_dir(&out)
        .expect("tests/golden/out exists (tests/golden/regen.sh writes it)")
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|f| {
            let stem = f
                .strip_suffix(".stdout")
                .or_else(|| f.strip_suffix(".meta"))
                .or_else(|| f.strip_suffix(".file"));
            !matches!(stem, Some(s) if names.contains(s))
        })
        .collect();
    orphans.sort();

    let filter = std::env::var("GOLDEN_FILTER").unwrap_or_default();
    let cases: Vec<Case> = all
        .into_iter()
        .filter(|c| slow || c.origin.starts_with("cases.txt:"))
        .filter(|c| c.name.contains(&filter))
        .collect();
    assert!(!cases.is_empty(), "no golden case selected");

    let scratch = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden");
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).unwrap();
    let timeout = Duration::from_secs(
        std::env::var("GOLDEN_CASE_TIMEOUT")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(300),
    );
    let threads = std::env::var("GOLDEN_THREADS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(2, |n| n.get()))
        .clamp(1, cases.len());

    let started = Instant::now();
    let next = AtomicUsize::new(0);
    let failures: Mutex<Vec<(usize, String)>> = Mutex::new(Vec::new());
    let timings: Mutex<Vec<(f64, String)>> = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..threads {
            s.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = cases.get(i) else { break };
                let problems = match run(case, &scratch, timeout) {
                    Ok(ran) => {
                        timings
                            .lock()
                            .unwrap()
                            .push((ran.seconds, case.name.clone()));
                        compare(case, &ran, &out)
                    }
                    Err(e) => vec![format!("  {e}")],
                };
                if !problems.is_empty() {
                    let report = format!(
                        "{} ({}): {}\n{}",
                        case.name,
                        case.origin,
                        case.display(),
                        problems.join("\n")
                    );
                    failures.lock().unwrap().push((i, report));
                }
            });
        }
    });

    let mut timings = timings.into_inner().unwrap();
    timings.sort_by(|a, b| b.0.total_cmp(&a.0));
    eprintln!(
        "golden: {} cases on {threads} threads in {:.1} s; slowest: {}",
        cases.len(),
        started.elapsed().as_secs_f64(),
        timings
            .iter()
            .take(5)
            .map(|(t, n)| format!("{n} {t:.2} s"))
            .collect::<Vec<_>>()
            .join(", ")
    );

    if let Ok(path) = std::env::var("GOLDEN_TIMES") {
        let lines: String = timings
            .iter()
            .map(|(t, n)| format!("{t:.3}\t{n}\n"))
            .collect();
        std::fs::write(&path, lines).unwrap_or_else(|e| panic!("cannot write {path}: {e}"));
    }

    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    let mut report: Vec<String> = failures.into_iter().map(|(_, r)| r).collect();
    if !orphans.is_empty() {
        report.push(format!(
            "tests/golden/out holds files of no case (run tests/golden/regen.sh): {}",
            orphans.join(", ")
        ));
    }
    if !report.is_empty() {
        panic!(
            "{} golden mismatch(es) out of {} cases (a deliberate change: \
             tests/golden/regen.sh BINARY, review git diff, see tests/golden/README.md):\n\n{}",
            report.len(),
            cases.len(),
            report.join("\n\n")
        );
    }
}
