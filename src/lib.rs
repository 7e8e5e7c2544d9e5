//! The command layer of polybound as a library: each command's driver (`cmd`), the readable
//! and JSON rendering of reports (`render`), and where commands read and write (`io`).
//!
//! The `polybound` binary parses the command line and calls `cmd`; the Python package
//! (`python/`, docs/python.md) calls the same drivers in-process through [`io::capture`], so
//! both give the same bytes. The mathematics lives in `crates/`.

pub mod cmd;
pub mod io;
pub mod render;
