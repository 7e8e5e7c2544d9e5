//! polybound's plain data, at the edges of the pure core.
//!
//! [`input`] reads a grasp file (docs/format.md, "Input file") into a validated [`Grasp`]:
//! every number is read exactly from its text, unknown or duplicate keys are errors, and
//! every error names the field it is about ([`InputError`]). [`report`] holds the serde
//! types of the JSON reports. Nothing here computes a bound.

pub mod design;
pub mod input;
pub mod json;
pub mod report;
pub mod spatial;
pub mod summary;

pub use input::{
    parse_grasp, Contact, Grasp, InputError, StiffnessInterval, Wrench, WrenchSet, MAX_CONTACTS,
    MAX_FILE_BYTES, MAX_WRENCH_VERTICES,
};

/// Coordinate labels in the order of docs/format.md ("Conventions"): `t1, n1, t2, n2, …`.
pub fn coordinate_labels(k: usize) -> Vec<String> {
    (1..=k)
        .flat_map(|i| [format!("t{i}"), format!("n{i}")])
        .collect()
}
