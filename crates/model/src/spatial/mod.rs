//! The three-dimensional grasp file (docs/spatial.md): the planar file of docs/format.md
//! with 3-vectors, `"dimension": 3` (or inferred from the vectors; mixing is an error), an
//! optional tangent frame per contact and a wrench (f, τ) ∈ R⁶.
//!
//! [`parse_any`] picks the reader (`"dimension"`, else the length of `contacts[0].position`);
//! [`parse_grasp3`] reads and validates a 3-D file's text exactly, with the planar reader's
//! number, key and error machinery (`input::Reader`), so shared checks give the planar
//! words; errors name their field (`contacts[2].tangents[1]: message`). Reading is linear
//! in the file's size; the preload's equilibrium check ([`preload_wrench`]) is O(k).
//!
//! Layout, following `crate::input` part for part: `grasp` (the 3-D types, `WrenchSet6` …
//! `Grasp3::convert`, and the vector algebra `default_tangents`, `cross`, `dot`), `reader`
//! (the 3-D reader's top level, `Reader::grasp3`, and `friction_pyramid`), `contacts` (with
//! their tangent frames), `wrench` and `preload` (with [`preload_wrench`]); here the choice
//! of reader (`AnyGrasp`, `parse_any`). Everything public is re-exported here.

mod contacts;
mod grasp;
mod preload;
mod reader;
mod wrench;

pub use grasp::{cross, default_tangents, dot, Contact3, Grasp3, Wrench6, WrenchSet6};
pub use preload::preload_wrench;
pub use reader::PYRAMID_SIDES;

use crate::input::{
    declared_dimension, object, parse_grasp_value, parse_value, InputError, Reader,
};
use polybound_exact::Quadratic;
use serde_json::{Map, Value};

/// Reads and validates a three-dimensional grasp file's text (docs/spatial.md "Input
/// file"). A file that says `"dimension": 2` is refused; without the key the file is read
/// as three-dimensional. Work is linear in the file's size plus O(k) for the equilibrium
/// check of a preload.
pub fn parse_grasp3(text: &str) -> Result<Grasp3<Quadratic>, InputError> {
    let v = parse_value(text)?;
    let top = object(&v, "")?;
    if declared_dimension(top)? == Some(2) {
        return Err(InputError::at(
            "dimension",
            "a planar file (docs/format.md); this reads three-dimensional files only",
        ));
    }
    Reader::new().grasp3(top, dimension_source(top))
}

/// Why a file is three-dimensional, for the error of a vector of the other dimension.
fn dimension_source(top: &Map<String, Value>) -> &'static str {
    if top.contains_key("dimension") {
        "`dimension` is 3"
    } else {
        "contacts[0].position has 3 numbers"
    }
}

/// 3 when the file says so, or says nothing and its first contact's position has three
/// numbers; else 2 (the planar reader then gives today's errors, unchanged).
fn dimension_of(v: &Value) -> Result<u8, InputError> {
    let Some(top) = v.as_object() else {
        return Ok(2);
    };
    if let Some(d) = declared_dimension(top)? {
        return Ok(d);
    }
    let first_position = top
        .get("contacts")
        .and_then(Value::as_array)
        .and_then(|cs| cs.first())
        .and_then(Value::as_object)
        .and_then(|c| c.get("position"))
        .and_then(Value::as_array);
    Ok(match first_position {
        Some(p) if p.len() == 3 => 3,
        _ => 2,
    })
}

/// A grasp file of either dimension.
#[derive(Debug, Clone, PartialEq, Eq)]
#[allow(clippy::large_enum_variant)] // one per file read; boxing would buy nothing
pub enum AnyGrasp {
    Planar(crate::input::Grasp<Quadratic>),
    Spatial(Grasp3<Quadratic>),
}

/// Reads a grasp file of either dimension: `"dimension": 2 | 3`, or inferred from the
/// length of the vectors. A planar file reads exactly as [`crate::parse_grasp`] reads it
/// (same values, same errors).
pub fn parse_any(text: &str) -> Result<AnyGrasp, InputError> {
    parse_any_value(&parse_value(text)?)
}

/// [`parse_any`] of a JSON document already read (`crate::json::parse_json`).
pub fn parse_any_value(v: &Value) -> Result<AnyGrasp, InputError> {
    if dimension_of(v)? == 3 {
        let top = object(v, "")?;
        Reader::new()
            .grasp3(top, dimension_source(top))
            .map(AnyGrasp::Spatial)
    } else {
        parse_grasp_value(v).map(AnyGrasp::Planar)
    }
}
