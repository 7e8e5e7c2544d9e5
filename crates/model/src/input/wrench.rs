//! The planar external wrench: exactly one of `"wrench"`, `"force"` + `"at"`, `"wrenches"`
//! (at most [`MAX_WRENCH_VERTICES`]) and `"wrench_box"`.

use super::{array, check_keys, object, InputError, Reader, WrenchSet, MAX_WRENCH_VERTICES};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

impl Reader {
    pub(super) fn wrench(
        &mut self,
        top: &Map<String, Value>,
    ) -> Result<WrenchSet<Quadratic>, InputError> {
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
            Some("wrench") => Ok(WrenchSet::Single(
                self.vector::<3>(&top["wrench"], "wrench")?,
            )),
            Some("force") => {
                let f = self.vector::<2>(&top["force"], "force")?;
                let at = self.vector::<2>(
                    top.get("at").ok_or_else(|| {
                        InputError::at(
                            "at",
                            "missing field: `force` needs `at`, the point it acts at",
                        )
                    })?,
                    "at",
                )?;
                // τ = at × f
                let tau = at[0].clone() * &f[1] - at[1].clone() * &f[0];
                let [fx, fy] = f;
                Ok(WrenchSet::Single([fx, fy, tau]))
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
                let mut ws = Vec::new();
                for (i, w) in list.iter().enumerate() {
                    ws.push(self.vector::<3>(w, &format!("wrenches[{i}]"))?);
                }
                Ok(WrenchSet::Hull(ws))
            }
            Some(_) => {
                let m = object(&top["wrench_box"], "wrench_box")?;
                check_keys(m, &["center", "half_width"], "wrench_box")?;
                let center = self.vector::<3>(
                    m.get("center")
                        .ok_or_else(|| InputError::at("wrench_box.center", "missing field"))?,
                    "wrench_box.center",
                )?;
                let hw = m
                    .get("half_width")
                    .ok_or_else(|| InputError::at("wrench_box.half_width", "missing field"))?;
                let half_width = self.vector::<3>(hw, "wrench_box.half_width")?;
                for (i, h) in half_width.iter().enumerate() {
                    if h.is_negative() {
                        return Err(InputError::at(
                            format!("wrench_box.half_width[{i}]"),
                            format!("a half width must be ≥ 0, got {h}"),
                        ));
                    }
                }
                Ok(WrenchSet::Box { center, half_width })
            }
        }
    }
}
