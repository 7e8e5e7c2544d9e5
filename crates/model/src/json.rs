//! JSON reading that loses nothing: numbers keep their text (serde_json's
//! `arbitrary_precision`), duplicate keys are an error with line and column, and syntax
//! errors carry line and column too.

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
    let depth_ok = max_depth(text) <= 64;
    if !depth_ok {
        return Err(SyntaxError {
            line: 1,
            column: 1,
            message: "JSON nested deeper than 64 levels".into(),
        });
    }
    NoDuplicates::deserialize(&mut de).map_err(to_err)?;
    de.end().map_err(to_err)?;
    serde_json::from_str(text).map_err(to_err)
}

/// Nesting depth of brackets outside strings (a cheap guard before recursive descent).
fn max_depth(text: &str) -> usize {
    let (mut depth, mut max, mut in_str, mut esc) = (0usize, 0usize, false, false);
    for c in text.bytes() {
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
                max = max.max(depth);
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    max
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
                return Err(de::Error::custom(format!("duplicate key `{key}`")));
            }
            // serde_json presents an arbitrary-precision number as a one-entry map whose value
            // is the number's text; it has no duplicates to find.
            map.next_value::<NoDuplicates>()?;
        }
        Ok(NoDuplicates)
    }
}

/// The text of a JSON number exactly as written in the file.
pub fn number_text(n: &serde_json::Number) -> String {
    n.to_string()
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
}
