//! The 3-D `"contacts"`: positions, nonzero normals, `"frictionless"` or a friction
//! coefficient, and the tangent frame, given (checked exactly) or the default one.

use super::{cross, default_tangents, dot, Contact3};
use crate::input::{array, check_keys, contact_list, join, kind, object, InputError, Reader};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

const CONTACT_KEYS3: &[&str] = &["position", "normal", "tangents", "friction", "frictionless"];

impl Reader {
    pub(super) fn contacts3(
        &mut self,
        top: &Map<String, Value>,
        source: &str,
    ) -> Result<Vec<Contact3<Quadratic>>, InputError> {
        let list = contact_list(top)?;
        let mut out = Vec::with_capacity(list.len());
        for (i, c) in list.iter().enumerate() {
            let path = format!("contacts[{i}]");
            let m = object(c, &path)?;
            check_keys(m, CONTACT_KEYS3, &path)?;
            let get = |key: &str| {
                m.get(key)
                    .ok_or_else(|| InputError::at(join(&path, key), "missing field"))
            };
            let position =
                self.vector3d::<3>(get("position")?, &join(&path, "position"), source)?;
            let normal = self.vector3d::<3>(get("normal")?, &join(&path, "normal"), source)?;
            if normal.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    join(&path, "normal"),
                    "the normal is the zero vector; it must point into the object",
                ));
            }
            let frictionless = match m.get("frictionless") {
                None => false,
                Some(Value::Bool(b)) => *b,
                Some(other) => {
                    return Err(InputError::at(
                        join(&path, "frictionless"),
                        format!("expected true or false, found {}", kind(other)),
                    ))
                }
            };
            let friction = match m.get("friction") {
                Some(_) if frictionless => {
                    return Err(InputError::at(
                        join(&path, "friction"),
                        "a frictionless contact has no friction coefficient: give `friction` \
                         or `\"frictionless\": true`, not both",
                    ))
                }
                Some(x) => Some(self.nonnegative(
                    x,
                    &join(&path, "friction"),
                    "the friction coefficient",
                )?),
                None => None,
            };
            let (tangents, tangents_given) = match m.get("tangents") {
                None => (default_tangents(&normal), false),
                Some(t) => (
                    self.tangents(t, &normal, &join(&path, "tangents"), source)?,
                    true,
                ),
            };
            out.push(Contact3 {
                position,
                normal,
                tangents,
                tangents_given,
                friction,
                frictionless,
            });
        }
        Ok(out)
    }

    /// A given frame `[u, v]`, checked exactly: nonzero, u ⟂ n, v ⟂ n, u ⟂ v, (u × v)·n > 0.
    fn tangents(
        &mut self,
        t: &Value,
        normal: &[Quadratic; 3],
        path: &str,
        source: &str,
    ) -> Result<[[Quadratic; 3]; 2], InputError> {
        let list = array(t, path)?;
        if list.len() != 2 {
            return Err(InputError::at(
                path,
                format!("expected two vectors [u, v], found {}", list.len()),
            ));
        }
        let u = self.vector3d::<3>(&list[0], &format!("{path}[0]"), source)?;
        let v = self.vector3d::<3>(&list[1], &format!("{path}[1]"), source)?;
        for (j, (w, name)) in [(&u, "u"), (&v, "v")].into_iter().enumerate() {
            if w.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    format!("{path}[{j}]"),
                    format!("the tangent {name} is the zero vector"),
                ));
            }
            let d = dot(w, normal);
            if !d.is_zero() {
                return Err(InputError::at(
                    format!("{path}[{j}]"),
                    format!("the tangent {name} is not orthogonal to the normal: {name}·n = {d}"),
                ));
            }
        }
        let uv = dot(&u, &v);
        if !uv.is_zero() {
            return Err(InputError::at(
                path,
                format!("the tangents are not orthogonal to each other: u·v = {uv}"),
            ));
        }
        // u, v nonzero, orthogonal and both ⟂ n: u × v is a nonzero multiple of n.
        let handed = dot(&cross(&u, &v), normal);
        if !handed.is_positive() {
            return Err(InputError::at(
                path,
                format!(
                    "the frame is left-handed: (u × v)·n = {handed} < 0; swap u and v \
                     (or negate one)"
                ),
            ));
        }
        Ok([u, v])
    }
}
