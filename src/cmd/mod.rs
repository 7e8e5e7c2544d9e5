//! Subcommands. Each command's arguments and driver live in its own module; shared
//! argument groups and file loading live here.

pub mod batch;
pub mod bound;
mod bound3;
pub mod check;
mod check3;
pub mod design;
mod guard;
pub mod plot;
mod plot3;
pub mod preload;
pub mod response;
pub mod schema;
pub mod verify;

use clap::ValueEnum;
use polybound_core::{CoreError, Engine};
use polybound_model::{parse_grasp, Grasp};
use std::path::{Path, PathBuf};

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum EngineArg {
    /// Exact arithmetic in Q or Q(sqrt d): certified.
    #[default]
    Exact,
    /// f64 mirror on faer: fast, not certified.
    Float,
}

impl EngineArg {
    pub fn engine(self) -> Engine {
        match self {
            EngineArg::Exact => Engine::Exact,
            EngineArg::Float => Engine::Float,
        }
    }
}

#[derive(clap::Args, Debug)]
pub struct Common {
    /// The grasp file (JSON, see docs/format.md; three-dimensional files: docs/spatial.md).
    pub file: PathBuf,
    /// Print the machine report (JSON) on stdout instead of the readable one.
    #[arg(long)]
    pub json: bool,
    /// Which engine computes the report.
    #[arg(long, value_enum, default_value_t = EngineArg::Exact)]
    pub engine: EngineArg,
}

/// Largest certificate `verify` reads, in bytes. A certificate lists every vertex with its
/// basis, so it outgrows its input file: about 2k values per vertex and C(2k, 3) vertices per
/// wrench vertex (k = 50, one wrench: 161 700 vertices, some 150 MB). 1 GiB holds every
/// certificate `check` can write in a sensible time; past it, the file is refused from its
/// size before it is read.
pub const MAX_CERTIFICATE_BYTES: u64 = 1 << 30;
/// Largest JSON Lines file `check --batch` reads, in bytes (each of its lines is a grasp
/// and meets `MAX_FILE_BYTES` on its own): 1 GiB, some 10⁵ layouts of 10 kB.
pub const MAX_BATCH_FILE_BYTES: u64 = 1 << 30;

/// Available memory: `POLYBOUND_AVAILABLE_MEMORY` (bytes) when set — a cap for shared
/// machines and job arrays, and how the tests reach the guards — else `MemAvailable` of
/// /proc/meminfo, or 4 GiB where there is none. The size guards of `bound` and `check` refuse
/// (exit 2) a report that would need more than half of it, before building it.
pub fn available_memory() -> u64 {
    if let Some(b) = std::env::var("POLYBOUND_AVAILABLE_MEMORY")
        .ok()
        .and_then(|v| v.trim().parse::<u64>().ok())
    {
        return b;
    }
    std::fs::read_to_string("/proc/meminfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("MemAvailable:"))
                .and_then(|l| l.split_whitespace().nth(1)?.parse::<u64>().ok())
        })
        .map_or(4 << 30, |kb| kb * 1024)
}

/// Refuses, from its size alone and before reading it, a file beyond `limit` bytes.
pub fn refuse_beyond(path: &Path, limit: u64, what: &str) -> Result<(), String> {
    let len =
        crate::io::input_len(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    if len > limit {
        crate::io::note_limit();
        return Err(format!(
            "{}: file is {len} bytes; the limit for {what} is {limit}",
            path.display(),
        ));
    }
    Ok(())
}

/// Reads and validates a grasp file; the error names the file.
pub fn load(path: &Path) -> Result<Grasp<polybound_exact::Quadratic>, String> {
    let text = read_text(path)?;
    parse_grasp(&text).map_err(|e| format!("{}: {e}", path.display()))
}

#[allow(dead_code)] // used by the 3-D commands (in progress)
/// Reads and validates a grasp file of either dimension (docs/spatial.md); the error names
/// the file. A planar file reads exactly as with [`load`].
pub fn load_any(path: &Path) -> Result<polybound_model::spatial::AnyGrasp, String> {
    let text = read_text(path)?;
    polybound_model::spatial::parse_any(&text).map_err(|e| format!("{}: {e}", path.display()))
}

/// A grasp file's text, refused from its size beyond `MAX_FILE_BYTES`.
pub(crate) fn read_text(path: &Path) -> Result<String, String> {
    let len =
        crate::io::input_len(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    if len > polybound_model::MAX_FILE_BYTES as u64 {
        crate::io::note_limit();
        return Err(format!(
            "{}: file is {len} bytes; the limit is {}",
            path.display(),
            polybound_model::MAX_FILE_BYTES
        ));
    }
    match crate::io::read_to_string(path) {
        Ok(text) => Ok(text),
        Err(e) if e.kind() == std::io::ErrorKind::InvalidData => {
            let bytes =
                std::fs::read(path).map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
            let valid = std::str::from_utf8(&bytes)
                .err()
                .map_or(0, |u| u.valid_up_to());
            Err(format!("{}: not UTF-8 text (byte {valid})", path.display()))
        }
        Err(e) => Err(format!("{}: cannot read: {e}", path.display())),
    }
}

/// One grasp of a `check --batch`: its name in the output and where its text comes from.
pub enum BatchItem {
    File(PathBuf),
    Line { name: String, text: String },
}

/// The items of a directory (its `*.json` files, sorted by name) or of a JSON Lines file
/// (its nonblank lines, named `FILE:LINE`).
pub fn batch_items(path: &Path) -> Result<Vec<BatchItem>, String> {
    if path.is_dir() {
        let mut v: Vec<PathBuf> = std::fs::read_dir(path)
            .map_err(|e| format!("{}: cannot read the directory: {e}", path.display()))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "json") && p.is_file())
            .collect();
        v.sort();
        return Ok(v.into_iter().map(BatchItem::File).collect());
    }
    refuse_beyond(path, MAX_BATCH_FILE_BYTES, "a batch file")?;
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    Ok(text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| BatchItem::Line {
            name: format!("{}:{}", path.display(), i + 1),
            text: l.to_string(),
        })
        .collect())
}

pub fn core_err(path: &Path) -> impl Fn(CoreError) -> String + '_ {
    move |e| format!("{}: {e}", path.display())
}

// Output helpers live with rendering; commands use them through here.
pub use crate::render::{emit, emitln, report_json};
