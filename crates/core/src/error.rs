//! Errors of the core: each names the field it is about, so the binary can print
//! `FILE: field: message` and exit 2.

use polybound_model::InputError;
use std::fmt;

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CoreError {
    pub field: String,
    pub message: String,
}

impl CoreError {
    pub fn at(field: impl Into<String>, message: impl Into<String>) -> Self {
        CoreError {
            field: field.into(),
            message: message.into(),
        }
    }
}

impl fmt::Display for CoreError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.field, self.message)
        }
    }
}
impl std::error::Error for CoreError {}

impl From<InputError> for CoreError {
    fn from(e: InputError) -> Self {
        CoreError {
            field: e.field.clone(),
            message: e
                .to_string()
                .trim_start_matches(&format!("{}: ", e.field))
                .to_string(),
        }
    }
}
