//! The 3-D reader's top level: the file's keys (stiffness keys refused by name), its name,
//! the file-wide friction coefficient, `"friction_pyramid"` and the preload's equilibrium,
//! around the parts read by the sibling modules; and the mixed-dimension check of every
//! vector ([`Reader::vector3d`]).

use super::{preload_wrench, Grasp3};
use crate::input::{check_keys, kind, InputError, Reader};
use crate::json::{number_text, quoted};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

/// Keys of a 3-D file (stiffness keys are refused by name before these are checked).
const TOP_KEYS3: &[&str] = &[
    "name",
    "dimension",
    "contacts",
    "wrench",
    "force",
    "at",
    "wrenches",
    "wrench_box",
    "friction",
    "friction_pyramid",
    "preload",
];
/// The sides an inscribed friction pyramid may have.
pub const PYRAMID_SIDES: std::ops::RangeInclusive<u32> = 3..=64;

impl Reader {
    /// An N-vector of a 3-D file; a vector of the planar length is the mixed-dimension error.
    pub(crate) fn vector3d<const N: usize>(
        &mut self,
        v: &Value,
        path: &str,
        source: &str,
    ) -> Result<[Quadratic; N], InputError> {
        if let Some(a) = v.as_array() {
            let planar = if N == 6 { 3 } else { 2 };
            if a.len() == planar && a.len() != N {
                return Err(InputError::at(
                    path,
                    format!(
                        "expected {N} numbers, found {planar}: planar and spatial vectors mixed \
                         in one file (it is three-dimensional: {source})"
                    ),
                ));
            }
        }
        self.vector::<N>(v, path)
    }

    pub(super) fn grasp3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<Grasp3<Quadratic>, InputError> {
        for key in ["stiffness", "stiffness_ratio"] {
            if top.contains_key(key) {
                return Err(InputError::at(
                    key,
                    "stiffness knowledge is not supported for three-dimensional grasps: the \
                     3-D commands bound over all stiffnesses (docs/spatial.md, \"Input file\")",
                ));
            }
        }
        check_keys(top, TOP_KEYS3, "")?;
        let (name, friction) = self.name_and_friction(top)?;
        let contacts = self.contacts3(top, source)?;
        let wrench = self.wrench3(top, source)?;
        let preload = match top.get("preload") {
            None => None,
            Some(p) => Some(self.preload3(p, &contacts, source)?),
        };
        let friction_pyramid = match top.get("friction_pyramid") {
            None => None,
            Some(v) => Some(pyramid_sides(v)?),
        };
        if let Some(p) = &preload {
            let r = preload_wrench(&contacts, p);
            if !r.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    "preload",
                    format!(
                        "the preload is not in equilibrium: its net wrench is ({}, {}, {}, {}, {}, {}), not 0",
                        r[0], r[1], r[2], r[3], r[4], r[5]
                    ),
                ));
            }
        }
        Ok(Grasp3 {
            name,
            contacts,
            wrench,
            friction,
            preload,
            friction_pyramid,
            radicand: self.radicand.as_ref().map(|(d, _)| *d),
        })
    }
}

/// `"friction_pyramid"`: an integer N with 3 ≤ N ≤ 64 (a JSON number or its text).
fn pyramid_sides(v: &Value) -> Result<u32, InputError> {
    let text = match v {
        Value::Number(n) => number_text(n),
        Value::String(s) => s.trim().to_string(),
        other => {
            return Err(InputError::at(
                "friction_pyramid",
                format!("expected an integer from 3 to 64, found {}", kind(other)),
            ))
        }
    };
    match text.parse::<u32>() {
        Ok(n) if PYRAMID_SIDES.contains(&n) => Ok(n),
        _ => Err(InputError::at(
            "friction_pyramid",
            format!(
                "expected an integer from 3 to 64 (the pyramid's sides), found `{}`",
                quoted(&text)
            ),
        )),
    }
}
