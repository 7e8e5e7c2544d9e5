//! The planar `"preload"`: one entry per contact, as (α_t, α_n) or as a world force, and
//! the check that it is in equilibrium.

use super::{array, check_keys, join, object, Contact, InputError, Reader};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::Value;

impl Reader {
    pub(super) fn preload(
        &mut self,
        v: &Value,
        contacts: &[Contact<Quadratic>],
    ) -> Result<Vec<[Quadratic; 2]>, InputError> {
        let list = array(v, "preload")?;
        if list.len() != contacts.len() {
            return Err(InputError::at(
                "preload",
                format!(
                    "one entry per contact: {} contacts, {} preload entries",
                    contacts.len(),
                    list.len()
                ),
            ));
        }
        let mut out = Vec::new();
        for (i, (p, c)) in list.iter().zip(contacts).enumerate() {
            let path = format!("preload[{i}]");
            let m = object(p, &path)?;
            check_keys(m, &["tangential", "normal", "force"], &path)?;
            if let Some(f) = m.get("force") {
                if m.contains_key("tangential") || m.contains_key("normal") {
                    return Err(InputError::at(
                        path,
                        "give either `force` or `tangential` + `normal`, not both",
                    ));
                }
                let f = self.vector::<2>(f, &join(&path, "force"))?;
                // f = α_t t + α_n n with t ⊥ n and |t| = |n|: α = (f·t, f·n)/|n|².
                let n2 = c.normal_norm2();
                let t = c.tangent();
                let at = (f[0].clone() * &t[0] + f[1].clone() * &t[1]) / &n2;
                let an = (f[0].clone() * &c.normal[0] + f[1].clone() * &c.normal[1]) / &n2;
                out.push([at, an]);
            } else {
                let get = |key: &str| {
                    m.get(key).ok_or_else(|| {
                        InputError::at(join(&path, key), "missing field (or give `force`)")
                    })
                };
                let at = self.number(get("tangential")?, &join(&path, "tangential"))?;
                let an = self.number(get("normal")?, &join(&path, "normal"))?;
                out.push([at, an]);
            }
        }
        Ok(out)
    }
}

/// Ḡ f0 = 0, or an error naming the residual wrench.
pub(super) fn check_equilibrium(
    contacts: &[Contact<Quadratic>],
    preload: &[[Quadratic; 2]],
) -> Result<(), InputError> {
    let mut r = [Quadratic::zero(), Quadratic::zero(), Quadratic::zero()];
    for (c, [at, an]) in contacts.iter().zip(preload) {
        let t = c.tangent();
        let fx = at.clone() * &t[0] + an.clone() * &c.normal[0];
        let fy = at.clone() * &t[1] + an.clone() * &c.normal[1];
        let tau = c.position[0].clone() * &fy - c.position[1].clone() * &fx;
        r = [r[0].clone() + fx, r[1].clone() + fy, r[2].clone() + tau];
    }
    if r.iter().all(|x| x.is_zero()) {
        Ok(())
    } else {
        Err(InputError::at(
            "preload",
            format!(
                "the preload is not in equilibrium: its net wrench is ({}, {}, {}), not 0",
                r[0], r[1], r[2]
            ),
        ))
    }
}
