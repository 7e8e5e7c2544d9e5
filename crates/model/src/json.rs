//! JSON reading that loses nothing: numbers keep their text (serde_json's
//! `arbitrary_precision`), duplicate keys are an error with line and column, and syntax
//! errors carry line and column too.

use polybound_exact::{parse_number, Quadratic};
use serde::de::{self, Deserialize, Deserializer, MapAccess, SeqAccess, Visitor};
use serde_json::Value;
use std::collections::HashSet;
use std::fmt;

/// A JSON syntax (or duplicate-key) problem at a line and column.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SyntaxError {
    pub line: usize,
    pub column: usize,
    pub message: String,
}

/// Parses `text` into a [`Value`] whose numbers keep their source text.
pub fn parse_json(text: &str) -> Result<Value, SyntaxError> {
    let to_err = |e: serde_json::Error| {
        let msg = e.to_string();
        // serde_json appends " at line L column C"; we report those separately.
        let message = match msg.rfind(" at line ") {
            Some(i) => msg[..i].to_string(),
            None => msg,
        };
        SyntaxError {
            line: e.line(),
            column: e.column(),
            message,
        }
    };
    // First pass: reject duplicate keys (serde_json's Value would keep the last silently).
    let mut de = serde_json::Deserializer::from_str(text);
    if let Some((line, column)) = too_deep(text, MAX_DEPTH) {
        return Err(SyntaxError {
            line,
            column,
            message: format!("JSON nested deeper than {MAX_DEPTH} levels"),
        });
    }
    NoDuplicates::deserialize(&mut de).map_err(to_err)?;
    de.end().map_err(to_err)?;
    serde_json::from_str(text).map_err(to_err)
}

/// Deepest nesting of arrays and objects a file may have.
pub const MAX_DEPTH: usize = 64;

/// Line and column (1-based, like serde_json's) of the first bracket outside strings that
/// opens level `limit + 1`, if any: a cheap guard before recursive descent.
fn too_deep(text: &str, limit: usize) -> Option<(usize, usize)> {
    let (mut depth, mut in_str, mut esc) = (0usize, false, false);
    let (mut line, mut column) = (1usize, 0usize);
    for c in text.bytes() {
        if c == b'\n' {
            (line, column) = (line + 1, 0);
        } else if c & 0xC0 != 0x80 {
            column += 1; // count characters, not UTF-8 continuation bytes
        }
        if in_str {
            match (esc, c) {
                (true, _) => esc = false,
                (false, b'\\') => esc = true,
                (false, b'"') => in_str = false,
                _ => {}
            }
            continue;
        }
        match c {
            b'"' => in_str = true,
            b'[' | b'{' => {
                depth += 1;
                if depth > limit {
                    return Some((line, column));
                }
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    None
}

struct NoDuplicates;

impl<'de> Deserialize<'de> for NoDuplicates {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(NoDupVisitor)
    }
}

struct NoDupVisitor;

impl<'de> Visitor<'de> for NoDupVisitor {
    type Value = NoDuplicates;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any JSON value")
    }
    fn visit_bool<E>(self, _: bool) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_i64<E>(self, _: i64) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_u64<E>(self, _: u64) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_f64<E>(self, _: f64) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_str<E>(self, _: &str) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_unit<E>(self) -> Result<NoDuplicates, E> {
        Ok(NoDuplicates)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<NoDuplicates, A::Error> {
        while seq.next_element::<NoDuplicates>()?.is_some() {}
        Ok(NoDuplicates)
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<NoDuplicates, A::Error> {
        let mut seen = HashSet::new();
        while let Some(key) = map.next_key::<String>()? {
            if !seen.insert(key.clone()) {
                return Err(de::Error::custom(format!(
                    "duplicate key `{}`",
                    quoted(&key)
                )));
            }
            // serde_json presents an arbitrary-precision number as a one-entry map whose value
            // is the number's text; it has no duplicates to find.
            map.next_value::<NoDuplicates>()?;
        }
        Ok(NoDuplicates)
    }
}

/// Text from the file for quoting in a one-line message: control characters escaped
/// (`\n`, `\u{7}`), at most 40 characters (then `…`).
pub fn quoted(text: &str) -> String {
    let mut out = String::new();
    for (i, c) in text.chars().enumerate() {
        if i == 40 {
            out.push('…');
            break;
        }
        if c.is_control() {
            out.extend(c.escape_debug());
        } else {
            out.push(c);
        }
    }
    out
}

/// The text of a JSON number exactly as written in the file.
pub fn number_text(n: &serde_json::Number) -> String {
    n.to_string()
}

/// The `"at"` point of a grasp file's text (a force given at a point), N coordinates, exact;
/// `None` when the file gives none. The text has been validated as a grasp file before, so
/// anything unexpected here just means "no point".
pub fn application_point<const N: usize>(text: &str) -> Option<[Quadratic; N]> {
    let v: Value = serde_json::from_str(text).ok()?;
    let at = v.get("at")?.as_array()?;
    if at.len() != N {
        return None;
    }
    let num = |x: &Value| -> Option<Quadratic> {
        let t = match x {
            Value::String(s) => s.clone(),
            Value::Number(n) => n.to_string(),
            _ => return None,
        };
        parse_number(&t).ok().map(|p| p.value)
    };
    let xs: Option<Vec<Quadratic>> = at.iter().map(num).collect();
    xs?.try_into().ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_keep_their_text() {
        let v =
            parse_json(r#"{"a": 0.1, "b": 1e-3, "c": 123456789012345678901234567890}"#).unwrap();
        assert_eq!(number_text(v["a"].as_number().unwrap()), "0.1");
        assert_eq!(number_text(v["b"].as_number().unwrap()), "1e-3");
        assert_eq!(
            number_text(v["c"].as_number().unwrap()),
            "123456789012345678901234567890"
        );
    }

    #[test]
    fn duplicate_key_is_an_error_with_position() {
        let e = parse_json("{\n  \"a\": 1,\n  \"a\": 2\n}").unwrap_err();
        assert_eq!(e.message, "duplicate key `a`");
        assert_eq!(e.line, 3);
    }

    #[test]
    fn quoted_text_is_one_short_line() {
        assert_eq!(quoted("a\nb\u{7}"), "a\\nb\\u{7}");
        assert_eq!(quoted(&"x".repeat(41)), format!("{}…", "x".repeat(40)));
        let e = parse_json("{\"a\\nb\": 1, \"a\\nb\": 2}").unwrap_err();
        assert_eq!(e.message, "duplicate key `a\\nb`");
    }

    #[test]
    fn syntax_error_has_line_and_column() {
        let e = parse_json("{\n  \"a\": [1, 2,\n}").unwrap_err();
        assert_eq!((e.line, e.column), (3, 1));
    }

    #[test]
    fn deep_nesting_is_refused_not_overflowed() {
        let t = "[".repeat(100_000);
        assert!(parse_json(&t)
            .unwrap_err()
            .message
            .contains("deeper than 64"));
    }

    #[test]
    fn deep_nesting_is_reported_where_it_goes_too_deep() {
        let ok = "[".repeat(MAX_DEPTH) + &"]".repeat(MAX_DEPTH);
        assert!(parse_json(&ok).is_ok());
        let t = format!("{{\n  \"a\": \"[[[\",\n  \"b\": {}", "[".repeat(MAX_DEPTH));
        let e = parse_json(&t).unwrap_err();
        // `{` is level 1, so the 64th `[` of line 3 opens level 65 (column 8 + 63)
        assert_eq!((e.line, e.column), (3, 8 + 63));
        assert_eq!(e.message, "JSON nested deeper than 64 levels");
    }
}
