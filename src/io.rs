//! Where the commands read their inputs and write their outputs: the files and stdout, or,
//! inside [`capture`], memory.
//!
//! The command line uses the files and stdout. The Python package (`python/`, docs/python.md)
//! runs the same command drivers in-process inside [`capture`]: the grasp's text is given as
//! an in-memory input under its name, and stdout and every written file (certificates,
//! pictures) are collected. So a report computed from Python is byte for byte the report the
//! command prints, and nothing in between is a copy of the command's logic.
//!
//! The capture is per thread: a captured command runs on one thread, and reads and writes
//! only from that thread (the engines' worker threads compute; they do not read or write).

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// What a captured command wrote.
#[derive(Debug, Default)]
pub struct Captured {
    /// Everything written to stdout, in order.
    pub stdout: Vec<u8>,
    /// Every file written (certificates, pictures), by the path the command was given.
    pub files: BTreeMap<PathBuf, Vec<u8>>,
    /// Set when a resource guard (not the input) refused the command.
    pub refused_by_limit: bool,
}

#[derive(Default)]
struct Session {
    inputs: BTreeMap<PathBuf, String>,
    out: Captured,
}

thread_local! {
    static SESSION: RefCell<Option<Session>> = const { RefCell::new(None) };
}

/// Runs `f` with `inputs` (path → text) readable as files and every output collected.
/// Paths not in `inputs` are refused (a captured command reads nothing from disk).
pub fn capture<T>(inputs: BTreeMap<PathBuf, String>, f: impl FnOnce() -> T) -> (T, Captured) {
    SESSION.with(|s| {
        *s.borrow_mut() = Some(Session {
            inputs,
            out: Captured::default(),
        })
    });
    let r = f();
    let session = SESSION.with(|s| s.borrow_mut().take()).expect("set above");
    (r, session.out)
}

fn captured() -> bool {
    SESSION.with(|s| s.borrow().is_some())
}

/// The text of an input file; inside [`capture`], only the given inputs exist.
pub fn read_to_string(path: &Path) -> std::io::Result<String> {
    if captured() {
        return SESSION.with(|s| {
            let s = s.borrow();
            let session = s.as_ref().expect("captured");
            session
                .inputs
                .get(path)
                .cloned()
                .ok_or_else(|| std::io::Error::new(std::io::ErrorKind::NotFound, "no such input"))
        });
    }
    std::fs::read_to_string(path)
}

/// The size of an input file in bytes (the size guards refuse before reading).
pub fn input_len(path: &Path) -> std::io::Result<u64> {
    if captured() {
        return read_to_string(path).map(|t| t.len() as u64);
    }
    std::fs::metadata(path).map(|m| m.len())
}

/// Writes an output file (a certificate, a picture).
pub fn write_file(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    if captured() {
        SESSION.with(|s| {
            let mut s = s.borrow_mut();
            let session = s.as_mut().expect("captured");
            session.out.files.insert(path.to_path_buf(), bytes.to_vec());
        });
        return Ok(());
    }
    std::fs::write(path, bytes)
}

/// Notes that a resource guard refused the command (the Python package raises
/// `LimitError` for it, not `InputError`).
pub fn note_limit() {
    SESSION.with(|s| {
        if let Some(session) = s.borrow_mut().as_mut() {
            session.out.refused_by_limit = true;
        }
    });
}

/// Stdout, or the capture buffer.
pub struct Stdout {
    inner: Option<std::io::StdoutLock<'static>>,
}

/// The command's standard output (buffer it for many small writes).
pub fn stdout() -> Stdout {
    Stdout {
        inner: (!captured()).then(|| std::io::stdout().lock()),
    }
}

impl Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        match &mut self.inner {
            Some(o) => o.write(buf),
            None => {
                SESSION.with(|s| {
                    let mut s = s.borrow_mut();
                    let session = s.as_mut().expect("captured");
                    session.out.stdout.extend_from_slice(buf);
                });
                Ok(buf.len())
            }
        }
    }

    fn flush(&mut self) -> std::io::Result<()> {
        match &mut self.inner {
            Some(o) => o.flush(),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capture_reads_given_inputs_only_and_collects_outputs() {
        let inputs = BTreeMap::from([(PathBuf::from("g.json"), "{}".to_string())]);
        let ((), out) = capture(inputs, || {
            assert_eq!(read_to_string(Path::new("g.json")).unwrap(), "{}");
            assert_eq!(input_len(Path::new("g.json")).unwrap(), 2);
            assert!(read_to_string(Path::new("Cargo.toml")).is_err());
            write!(stdout(), "hello").unwrap();
            write_file(Path::new("c.json"), b"cert").unwrap();
        });
        assert_eq!(out.stdout, b"hello");
        assert_eq!(out.files[Path::new("c.json")], b"cert");
        assert!(!out.refused_by_limit);
        // Outside the capture the real file system is back.
        assert!(read_to_string(Path::new("Cargo.toml")).is_ok());
    }
}
