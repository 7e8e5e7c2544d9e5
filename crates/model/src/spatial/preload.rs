//! The 3-D `"preload"`: one entry per contact in the contact's frame (α_u, α_v, α_n) or as a
//! world force, normal at frictionless contacts; and its net wrench [`preload_wrench`].

use super::{cross, dot, Contact3, Wrench6};
use crate::input::{array, check_keys, join, object, InputError, Reader};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::Value;

/// The wrench of α along v at p: α (v, p × v).
fn wrench_of(p: &[Quadratic; 3], v: &[Quadratic; 3], alpha: &Quadratic) -> Wrench6<Quadratic> {
    let t = cross(p, v);
    [
        v[0].clone() * alpha,
        v[1].clone() * alpha,
        v[2].clone() * alpha,
        t[0].clone() * alpha,
        t[1].clone() * alpha,
        t[2].clone() * alpha,
    ]
}

/// Ḡ f0 — the net wrench of a preload in α coordinates (u, v, n per contact); O(k).
pub fn preload_wrench(
    contacts: &[Contact3<Quadratic>],
    preload: &[[Quadratic; 3]],
) -> Wrench6<Quadratic> {
    let mut r: Wrench6<Quadratic> = std::array::from_fn(|_| Quadratic::zero());
    for (c, alpha) in contacts.iter().zip(preload) {
        let dirs = [&c.tangents[0], &c.tangents[1], &c.normal];
        for (d, a) in dirs.into_iter().zip(alpha) {
            if !a.is_zero() {
                let w = wrench_of(&c.position, d, a);
                for (ri, wi) in r.iter_mut().zip(w) {
                    *ri = ri.clone() + wi;
                }
            }
        }
    }
    r
}

impl Reader {
    pub(super) fn preload3(
        &mut self,
        v: &Value,
        contacts: &[Contact3<Quadratic>],
        source: &str,
    ) -> Result<Vec<[Quadratic; 3]>, InputError> {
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
        let mut out = Vec::with_capacity(list.len());
        for (i, (p, c)) in list.iter().zip(contacts).enumerate() {
            let path = format!("preload[{i}]");
            let m = object(p, &path)?;
            check_keys(m, &["tangential", "normal", "force"], &path)?;
            let alpha = if let Some(f) = m.get("force") {
                if m.contains_key("tangential") || m.contains_key("normal") {
                    return Err(InputError::at(
                        path,
                        "give either `force` or `tangential` + `normal`, not both",
                    ));
                }
                let f = self.vector3d::<3>(f, &join(&path, "force"), source)?;
                // u, v, n are pairwise orthogonal: f = Σ (f·e/|e|²) e over e ∈ {u, v, n}.
                let coord = |e: &[Quadratic; 3]| dot(&f, e) / &dot(e, e);
                [
                    coord(&c.tangents[0]),
                    coord(&c.tangents[1]),
                    coord(&c.normal),
                ]
            } else {
                let get = |key: &str| {
                    m.get(key).ok_or_else(|| {
                        InputError::at(join(&path, key), "missing field (or give `force`)")
                    })
                };
                let [au, av] =
                    self.vector3d::<2>(get("tangential")?, &join(&path, "tangential"), source)?;
                let an = self.number(get("normal")?, &join(&path, "normal"))?;
                [au, av, an]
            };
            if c.frictionless && !(alpha[0].is_zero() && alpha[1].is_zero()) {
                return Err(InputError::at(
                    path,
                    format!(
                        "contacts[{i}] is frictionless: its preload must be normal, but its \
                         tangential part is (α_u, α_v) = ({}, {})",
                        alpha[0], alpha[1]
                    ),
                ));
            }
            out.push(alpha);
        }
        Ok(out)
    }
}
