//! The planar `"stiffness"`: one interval [lo, hi] per contact and direction, hi possibly
//! `"inf"`.

use super::{array, check_keys, join, object, InputError, Reader, StiffnessInterval};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::Value;

impl Reader {
    pub(super) fn stiffness(
        &mut self,
        v: &Value,
        k: usize,
    ) -> Result<Vec<StiffnessInterval<Quadratic>>, InputError> {
        let list = array(v, "stiffness")?;
        if list.len() != k {
            return Err(InputError::at(
                "stiffness",
                format!(
                    "one entry per contact: {k} contacts, {} stiffness entries",
                    list.len()
                ),
            ));
        }
        let mut out = Vec::new();
        for (i, s) in list.iter().enumerate() {
            let path = format!("stiffness[{i}]");
            let m = object(s, &path)?;
            check_keys(m, &["tangential", "normal"], &path)?;
            let mut interval = |key: &str| -> Result<(Quadratic, Option<Quadratic>), InputError> {
                let p = join(&path, key);
                let a = array(
                    m.get(key)
                        .ok_or_else(|| InputError::at(&p, "missing field"))?,
                    &p,
                )?;
                if a.len() != 2 {
                    return Err(InputError::at(
                        &p,
                        format!("expected [lo, hi], found {} values", a.len()),
                    ));
                }
                let lo = self.nonnegative(&a[0], &format!("{p}[0]"), "a stiffness bound")?;
                let hi = match &a[1] {
                    Value::String(s) if s.trim() == "inf" => None,
                    x => Some(self.nonnegative(x, &format!("{p}[1]"), "a stiffness bound")?),
                };
                if let Some(h) = &hi {
                    if h < &lo {
                        return Err(InputError::at(&p, format!("lo = {lo} exceeds hi = {h}")));
                    }
                    if h.is_zero() {
                        return Err(InputError::at(&p, "hi = 0 leaves no positive stiffness"));
                    }
                }
                Ok((lo, hi))
            };
            let tangential = interval("tangential")?;
            let normal = interval("normal")?;
            out.push(StiffnessInterval { tangential, normal });
        }
        Ok(out)
    }
}
