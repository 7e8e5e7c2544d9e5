//! The reading machinery the planar and the 3-D readers share, so that both give the same
//! errors for the same numbers and keys: [`Reader`]'s exact numbers and vectors, the
//! `"dimension"` key, objects, arrays, unknown keys with typo hints, field paths.

use super::InputError;
use crate::json::{number_text, quoted};
use polybound_exact::{parse_number, OrderedField, Quadratic};
use serde_json::{Map, Value};

/// Reads numbers and vectors exactly, remembering the file's one radicand (shared with the
/// 3-D reader, so that both give the same errors for the same numbers).
pub(crate) struct Reader {
    /// (d, field where it first appeared)
    pub(crate) radicand: Option<(u64, String)>,
}

/// `"dimension"` of a file: `None` when absent, else 2 or 3 (anything else is an error).
pub(crate) fn declared_dimension(top: &Map<String, Value>) -> Result<Option<u8>, InputError> {
    let Some(v) = top.get("dimension") else {
        return Ok(None);
    };
    let text = match v {
        Value::Number(n) => number_text(n),
        Value::String(s) => s.trim().to_string(),
        other => {
            return Err(InputError::at(
                "dimension",
                format!("expected 2 or 3, found {}", kind(other)),
            ))
        }
    };
    match text.as_str() {
        "2" => Ok(Some(2)),
        "3" => Ok(Some(3)),
        _ => Err(InputError::at(
            "dimension",
            format!("expected 2 or 3, found `{}`", quoted(&text)),
        )),
    }
}

pub(crate) fn object<'a>(v: &'a Value, path: &str) -> Result<&'a Map<String, Value>, InputError> {
    v.as_object()
        .ok_or_else(|| InputError::at(path, format!("expected an object, found {}", kind(v))))
}

pub(crate) fn array<'a>(v: &'a Value, path: &str) -> Result<&'a Vec<Value>, InputError> {
    v.as_array()
        .ok_or_else(|| InputError::at(path, format!("expected an array, found {}", kind(v))))
}

pub(crate) fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(crate) fn check_keys(
    m: &Map<String, Value>,
    allowed: &[&str],
    path: &str,
) -> Result<(), InputError> {
    for k in m.keys() {
        if !allowed.contains(&k.as_str()) {
            let hint = closest(k, allowed)
                .map(|s| format!(" (did you mean `{s}`?)"))
                .unwrap_or_default();
            // the key as the file spells it, but on one line and at most 40 characters
            let k = quoted(k);
            let field = if path.is_empty() {
                k.clone()
            } else {
                format!("{path}.{k}")
            };
            return Err(InputError::at(
                field,
                format!("unknown key `{k}`{hint}; allowed: {}", allowed.join(", ")),
            ));
        }
    }
    Ok(())
}

/// The allowed key within edit distance 2, for typo hints.
pub(crate) fn closest<'a>(k: &str, allowed: &[&'a str]) -> Option<&'a str> {
    allowed
        .iter()
        .map(|a| (edit_distance(k, a), *a))
        .filter(|(d, _)| *d <= 2)
        .min()
        .map(|(_, a)| a)
}

fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, cb) in b.iter().enumerate() {
            cur.push(
                (prev[j] + usize::from(ca != *cb))
                    .min(prev[j + 1] + 1)
                    .min(cur[j] + 1),
            );
        }
        prev = cur;
    }
    prev[b.len()]
}

pub(crate) fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl Reader {
    pub(crate) fn new() -> Self {
        Reader { radicand: None }
    }

    pub(crate) fn number(&mut self, v: &Value, path: &str) -> Result<Quadratic, InputError> {
        let text = match v {
            Value::String(s) => s.clone(),
            Value::Number(n) => number_text(n),
            other => {
                return Err(InputError::at(
                    path,
                    format!("expected a number, found {}", kind(other)),
                ))
            }
        };
        let p = parse_number(text.trim()).map_err(|e| {
            InputError::at(
                path,
                format!("`{}` is not an exact number: {e}", quoted(&text)),
            )
        })?;
        if let Some(d) = p.radicand {
            match &self.radicand {
                Some((d0, first)) if *d0 != d => {
                    return Err(InputError::at(
                        path,
                        format!("sqrt({d}) mixes square-root radicands: {first} uses sqrt({d0}); one file must use one radicand"),
                    ))
                }
                Some(_) => {}
                None => self.radicand = Some((d, path.to_string())),
            }
        }
        Ok(p.value)
    }

    pub(crate) fn vector<const N: usize>(
        &mut self,
        v: &Value,
        path: &str,
    ) -> Result<[Quadratic; N], InputError> {
        let a = array(v, path)?;
        if a.len() != N {
            return Err(InputError::at(
                path,
                format!("expected {N} numbers, found {}", a.len()),
            ));
        }
        let mut out = Vec::with_capacity(N);
        for (i, x) in a.iter().enumerate() {
            out.push(self.number(x, &format!("{path}[{i}]"))?);
        }
        Ok(out.try_into().expect("length checked"))
    }

    pub(crate) fn nonnegative(
        &mut self,
        v: &Value,
        path: &str,
        what: &str,
    ) -> Result<Quadratic, InputError> {
        let x = self.number(v, path)?;
        if x.is_negative() {
            return Err(InputError::at(path, format!("{what} must be ≥ 0, got {x}")));
        }
        Ok(x)
    }

    /// The file's `"name"` (a string) and `"friction"` (μ ≥ 0), both optional; the same
    /// keys in either dimension.
    pub(crate) fn name_and_friction(
        &mut self,
        top: &Map<String, Value>,
    ) -> Result<(Option<String>, Option<Quadratic>), InputError> {
        let name = match top.get("name") {
            None => None,
            Some(Value::String(s)) => Some(s.clone()),
            Some(other) => {
                return Err(InputError::at(
                    "name",
                    format!("expected a string, found {}", kind(other)),
                ))
            }
        };
        let friction = match top.get("friction") {
            None => None,
            Some(x) => Some(self.nonnegative(x, "friction", "the friction coefficient")?),
        };
        Ok((name, friction))
    }
}
