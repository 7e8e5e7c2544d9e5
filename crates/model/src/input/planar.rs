//! The planar reader's top level: the file's keys, its name, the file-wide friction
//! coefficient and `stiffness_ratio`, and the parts read by the sibling modules, assembled
//! into a [`Grasp`].

use super::preload::check_equilibrium;
use super::{check_keys, declared_dimension, object, Grasp, InputError, Reader};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::Value;

const TOP_KEYS: &[&str] = &[
    "name",
    "dimension",
    "contacts",
    "wrench",
    "force",
    "at",
    "wrenches",
    "wrench_box",
    "friction",
    "preload",
    "stiffness",
    "stiffness_ratio",
];

impl Reader {
    pub(super) fn grasp(&mut self, v: &Value) -> Result<Grasp<Quadratic>, InputError> {
        let top = object(v, "")?;
        check_keys(top, TOP_KEYS, "")?;
        // `"dimension": 2` may say what the shape of the vectors already says.
        if declared_dimension(top)? == Some(3) {
            return Err(InputError::at(
                "dimension",
                "a three-dimensional file (docs/spatial.md); this reads planar files only",
            ));
        }
        let (name, file_mu) = self.name_and_friction(top)?;
        let contacts = self.contacts(top, &file_mu)?;
        let wrench = self.wrench(top)?;
        let preload = match top.get("preload") {
            None => None,
            Some(p) => Some(self.preload(p, &contacts)?),
        };
        let stiffness = match top.get("stiffness") {
            None => None,
            Some(s) => Some(self.stiffness(s, contacts.len())?),
        };
        let stiffness_ratio = match top.get("stiffness_ratio") {
            None => None,
            Some(x) => {
                let r = self.number(x, "stiffness_ratio")?;
                if r < Quadratic::one() {
                    return Err(InputError::at(
                        "stiffness_ratio",
                        format!("a stiffness ratio must be ≥ 1, got {r}"),
                    ));
                }
                if stiffness.is_some() {
                    return Err(InputError::at(
                        "stiffness_ratio",
                        "give either `stiffness` or `stiffness_ratio`, not both",
                    ));
                }
                Some(r)
            }
        };
        let grasp = Grasp {
            name,
            contacts,
            wrench,
            preload,
            stiffness,
            stiffness_ratio,
            radicand: self.radicand.as_ref().map(|(d, _)| *d),
        };
        if let Some(p) = &grasp.preload {
            check_equilibrium(&grasp.contacts, p)?;
        }
        Ok(grasp)
    }
}
