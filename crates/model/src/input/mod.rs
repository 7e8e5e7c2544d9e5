//! The grasp file of docs/format.md ("Input file"), read exactly and validated at the edge.
//!
//! [`parse_grasp`] turns file text into a [`Grasp`] over [`Quadratic`] (every number of the
//! file lives in Q or in one Q(√d)); [`Grasp::convert`] moves it into the field the engine
//! runs in. Every error is an [`InputError`] naming the field (`contacts[2].normal`) or, for
//! JSON syntax, the line and column.
//!
//! Layout: `grasp` (the grasp types, `WrenchSet` … `Grasp::convert`), `reader` (the reading
//! machinery the 3-D reader shares: `Reader`'s number methods, `check_keys`, `object`,
//! `array`, `kind`, `join`, `declared_dimension`) and the planar reader proper, one file per
//! part of the file: `planar` (the top level, `Reader::grasp`), `contacts`, `wrench`,
//! `preload` (with `check_equilibrium`) and `stiffness`. Everything public is re-exported
//! here, with the limits below.

mod contacts;
pub(crate) use contacts::contact_list;
mod grasp;
mod planar;
mod preload;
mod reader;
mod stiffness;
mod wrench;
pub(crate) use wrench::at_of;

pub use grasp::{Contact, Grasp, StiffnessInterval, Wrench, WrenchSet};
pub(crate) use reader::{array, check_keys, declared_dimension, join, kind, object, Reader};

use crate::json::{parse_json, SyntaxError};
use polybound_exact::Quadratic;
use serde_json::Value;
use std::fmt;

/// Most contacts a file may have. The limit bounds what a file can ask for, not the work:
/// grasps with hundreds of contacts are a use case (topes to k = 400, `check` at
/// k = 200), while the exact work of `check` and `bound` grows much faster than k. That work
/// is bounded by the global `--timeout` (exit 2 with a message), and the size of `bound`'s
/// report by its own guard (`guard::bound` in `src/cmd/guard.rs`: `--summary` past half the
/// available memory), not by refusing files here.
pub const MAX_CONTACTS: usize = 1000;
/// Most vertices a wrench set may have (a `wrench_box` has 8).
pub const MAX_WRENCH_VERTICES: usize = 4096;
/// Largest input file, in bytes.
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// What is wrong with an input, and where.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputError {
    /// The field path (`contacts[1].normal[0]`), empty for the whole file.
    pub field: String,
    /// Line and column, for JSON syntax errors.
    pub position: Option<(usize, usize)>,
    pub message: String,
}

impl InputError {
    pub fn at(field: impl Into<String>, message: impl Into<String>) -> Self {
        InputError {
            field: field.into(),
            position: None,
            message: message.into(),
        }
    }
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match (&self.position, self.field.is_empty()) {
            (Some((l, c)), _) => write!(f, "line {l}, column {c}: {}", self.message),
            (None, true) => write!(f, "{}", self.message),
            (None, false) => write!(f, "{}: {}", self.field, self.message),
        }
    }
}
impl std::error::Error for InputError {}

impl From<SyntaxError> for InputError {
    fn from(e: SyntaxError) -> Self {
        InputError {
            field: String::new(),
            position: Some((e.line, e.column)),
            message: format!("invalid JSON: {}", e.message),
        }
    }
}

/// Reads and validates a grasp file's text.
pub fn parse_grasp(text: &str) -> Result<Grasp<Quadratic>, InputError> {
    let v = parse_value(text)?;
    parse_grasp_value(&v)
}

/// The file's JSON, refused beyond [`MAX_FILE_BYTES`] (shared with the 3-D reader).
pub(crate) fn parse_value(text: &str) -> Result<Value, InputError> {
    if text.len() > MAX_FILE_BYTES {
        return Err(InputError::at(
            "",
            format!(
                "file is {} bytes; the limit is {MAX_FILE_BYTES}",
                text.len()
            ),
        ));
    }
    Ok(parse_json(text)?)
}

/// A planar grasp from the file's parsed JSON.
pub(crate) fn parse_grasp_value(v: &Value) -> Result<Grasp<Quadratic>, InputError> {
    let mut r = Reader::new();
    r.grasp(v)
}
