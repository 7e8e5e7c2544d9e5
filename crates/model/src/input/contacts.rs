//! The planar `"contacts"`: at least 2 and at most [`MAX_CONTACTS`], each with its position,
//! a nonzero normal and its friction coefficient (its own or the file's).

use super::{array, check_keys, join, object, Contact, InputError, Reader, MAX_CONTACTS};
use polybound_exact::{OrderedField, Quadratic};
use serde_json::{Map, Value};

const CONTACT_KEYS: &[&str] = &["position", "normal", "friction"];

impl Reader {
    pub(super) fn contacts(
        &mut self,
        top: &Map<String, Value>,
        file_mu: &Option<Quadratic>,
    ) -> Result<Vec<Contact<Quadratic>>, InputError> {
        let list = contact_list(top)?;
        let mut out = Vec::with_capacity(list.len());
        for (i, c) in list.iter().enumerate() {
            let path = format!("contacts[{i}]");
            let m = object(c, &path)?;
            check_keys(m, CONTACT_KEYS, &path)?;
            let get = |key: &str| {
                m.get(key)
                    .ok_or_else(|| InputError::at(join(&path, key), "missing field"))
            };
            let position = self.vector::<2>(get("position")?, &join(&path, "position"))?;
            let normal = self.vector::<2>(get("normal")?, &join(&path, "normal"))?;
            if normal.iter().all(|x| x.is_zero()) {
                return Err(InputError::at(
                    join(&path, "normal"),
                    "the normal is the zero vector; it must point into the object",
                ));
            }
            let friction = match m.get("friction") {
                Some(x) => Some(self.nonnegative(
                    x,
                    &join(&path, "friction"),
                    "the friction coefficient",
                )?),
                None => file_mu.clone(),
            };
            out.push(Contact {
                position,
                normal,
                friction,
            });
        }
        Ok(out)
    }
}

/// The file's `"contacts"` (either dimension): an array of 2 to [`MAX_CONTACTS`] entries.
pub(crate) fn contact_list(top: &Map<String, Value>) -> Result<&Vec<Value>, InputError> {
    let list = array(
        top.get("contacts").ok_or_else(|| {
            InputError::at("contacts", "missing field: the file must list its contacts")
        })?,
        "contacts",
    )?;
    if list.len() < 2 {
        return Err(InputError::at(
            "contacts",
            format!("a grasp needs at least 2 contacts, found {}", list.len()),
        ));
    }
    if list.len() > MAX_CONTACTS {
        return Err(InputError::at(
            "contacts",
            format!("{} contacts; the limit is {MAX_CONTACTS}", list.len()),
        ));
    }
    Ok(list)
}
