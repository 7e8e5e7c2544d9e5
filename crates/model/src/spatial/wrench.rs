//! The 3-D external wrench: `"wrench"` (six numbers), `"force"` + `"at"` (three each, τ =
//! at × force), `"wrenches"` or `"wrench_box"`, read by the reader of both dimensions
//! ([`Reader::wrench_set`]) with the 3-D vectors.

use super::{cross, WrenchSet6};
use crate::input::{at_of, InputError, Reader};
use polybound_exact::Quadratic;
use serde_json::{Map, Value};

impl Reader {
    pub(super) fn wrench3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<WrenchSet6<Quadratic>, InputError> {
        self.wrench_set::<6>(top, Some(source), |r, top| {
            let f = r.vector3d::<3>(&top["force"], "force", source)?;
            let at = r.vector3d::<3>(at_of(top)?, "at", source)?;
            let tau = cross(&at, &f);
            let [fx, fy, fz] = f;
            let [tx, ty, tz] = tau;
            Ok([fx, fy, fz, tx, ty, tz])
        })
    }
}
