//! The 3-D external wrench: exactly one of `"wrench"` (six numbers), `"force"` + `"at"`,
//! `"wrenches"` and `"wrench_box"`.

use super::{cross, WrenchSet6};
use crate::input::{array, check_keys, object, InputError, Reader, MAX_WRENCH_VERTICES};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

impl Reader {
    pub(super) fn wrench3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<WrenchSet6<Quadratic>, InputError> {
        let given: Vec<&str> = ["wrench", "force", "wrenches", "wrench_box"]
            .into_iter()
            .filter(|k| top.contains_key(*k))
            .collect();
        if given.len() > 1 {
            return Err(InputError::at(
                given[1],
                format!(
                    "give one external wrench: `{}` and `{}` both appear",
                    given[0], given[1]
                ),
            ));
        }
        if top.contains_key("at") && !top.contains_key("force") {
            return Err(InputError::at("at", "`at` goes with `force`"));
        }
        match given.first().copied() {
            None => Err(InputError::at(
                "wrench",
                "missing field: give `wrench`, `force` + `at`, `wrenches` or `wrench_box`",
            )),
            Some("wrench") => Ok(WrenchSet6::Single(self.vector3d::<6>(
                &top["wrench"],
                "wrench",
                source,
            )?)),
            Some("force") => {
                let f = self.vector3d::<3>(&top["force"], "force", source)?;
                let at = self.vector3d::<3>(
                    top.get("at").ok_or_else(|| {
                        InputError::at(
                            "at",
                            "missing field: `force` needs `at`, the point it acts at",
                        )
                    })?,
                    "at",
                    source,
                )?;
                let tau = cross(&at, &f);
                let [fx, fy, fz] = f;
                let [tx, ty, tz] = tau;
                Ok(WrenchSet6::Single([fx, fy, fz, tx, ty, tz]))
            }
            Some("wrenches") => {
                let list = array(&top["wrenches"], "wrenches")?;
                if list.is_empty() {
                    return Err(InputError::at(
                        "wrenches",
                        "the wrench set needs at least one vertex",
                    ));
                }
                if list.len() > MAX_WRENCH_VERTICES {
                    return Err(InputError::at(
                        "wrenches",
                        format!(
                            "{} vertices; the limit is {MAX_WRENCH_VERTICES}",
                            list.len()
                        ),
                    ));
                }
                let mut ws = Vec::with_capacity(list.len());
                for (i, w) in list.iter().enumerate() {
                    ws.push(self.vector3d::<6>(w, &format!("wrenches[{i}]"), source)?);
                }
                Ok(WrenchSet6::Hull(ws))
            }
            Some(_) => {
                // 2⁶ = 64 vertices at most: within MAX_WRENCH_VERTICES.
                let m = object(&top["wrench_box"], "wrench_box")?;
                check_keys(m, &["center", "half_width"], "wrench_box")?;
                let center = self.vector3d::<6>(
                    m.get("center")
                        .ok_or_else(|| InputError::at("wrench_box.center", "missing field"))?,
                    "wrench_box.center",
                    source,
                )?;
                let hw = m
                    .get("half_width")
                    .ok_or_else(|| InputError::at("wrench_box.half_width", "missing field"))?;
                let half_width = self.vector3d::<6>(hw, "wrench_box.half_width", source)?;
                for (i, h) in half_width.iter().enumerate() {
                    if h.is_negative() {
                        return Err(InputError::at(
                            format!("wrench_box.half_width[{i}]"),
                            format!("a half width must be ≥ 0, got {h}"),
                        ));
                    }
                }
                Ok(WrenchSet6::Box { center, half_width })
            }
        }
    }
}
