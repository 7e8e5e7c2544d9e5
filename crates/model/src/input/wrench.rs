//! The external wrench of either dimension: exactly one of `"wrench"`, `"force"` + `"at"`,
//! `"wrenches"` (at most [`MAX_WRENCH_VERTICES`]) and `"wrench_box"`. The planar reader is
//! here; the 3-D one (`crate::spatial`) calls [`Reader::wrench_set`] with its own vectors
//! and its own `force` + `at`.

use super::{array, check_keys, object, InputError, Reader, WrenchSet, MAX_WRENCH_VERTICES};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

impl Reader {
    pub(super) fn wrench(
        &mut self,
        top: &Map<String, Value>,
    ) -> Result<WrenchSet<Quadratic>, InputError> {
        self.wrench_set::<3>(top, None, |r, top| {
            let f = r.vector::<2>(&top["force"], "force")?;
            let at = r.vector::<2>(at_of(top)?, "at")?;
            // τ = at × f
            let tau = at[0].clone() * &f[1] - at[1].clone() * &f[0];
            let [fx, fy] = f;
            Ok([fx, fy, tau])
        })
    }

    /// The wrench set in R^W. Vectors are read by [`Reader::vector`] (planar, `source`
    /// `None`) or by the 3-D reader (`source` the file's text, for its messages); `force`
    /// reads `"force"` + `"at"` (the file has `"force"`).
    pub(crate) fn wrench_set<const W: usize>(
        &mut self,
        top: &Map<String, Value>,
        source: Option<&str>,
        force: impl FnOnce(&mut Self, &Map<String, Value>) -> Result<[Quadratic; W], InputError>,
    ) -> Result<WrenchSet<Quadratic, W>, InputError> {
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
        let read = |r: &mut Self, v: &Value, path: &str| match source {
            None => r.vector::<W>(v, path),
            Some(text) => r.vector3d::<W>(v, path, text),
        };
        match given.first().copied() {
            None => Err(InputError::at(
                "wrench",
                "missing field: give `wrench`, `force` + `at`, `wrenches` or `wrench_box`",
            )),
            Some("wrench") => Ok(WrenchSet::Single(read(self, &top["wrench"], "wrench")?)),
            Some("force") => Ok(WrenchSet::Single(force(self, top)?)),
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
                    ws.push(read(self, w, &format!("wrenches[{i}]"))?);
                }
                Ok(WrenchSet::Hull(ws))
            }
            Some(_) => {
                // 2^W vertices at most (64 in 3-D): within MAX_WRENCH_VERTICES.
                let m = object(&top["wrench_box"], "wrench_box")?;
                check_keys(m, &["center", "half_width"], "wrench_box")?;
                let center = read(
                    self,
                    m.get("center")
                        .ok_or_else(|| InputError::at("wrench_box.center", "missing field"))?,
                    "wrench_box.center",
                )?;
                let hw = m
                    .get("half_width")
                    .ok_or_else(|| InputError::at("wrench_box.half_width", "missing field"))?;
                let half_width = read(self, hw, "wrench_box.half_width")?;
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

/// The file's `"at"`, which `"force"` needs.
pub(crate) fn at_of(top: &Map<String, Value>) -> Result<&Value, InputError> {
    top.get("at").ok_or_else(|| {
        InputError::at(
            "at",
            "missing field: `force` needs `at`, the point it acts at",
        )
    })
}
