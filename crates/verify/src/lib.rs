//! Independent re-check of a sign-off certificate (docs/certificate.md).
//!
//! This crate shares no enumeration, linear-algebra or simplex code with the engine
//! (`polybound-geometry`, `polybound-simplex`, `polybound-signoff`): it uses
//! `polybound-exact` for numbers and `polybound-model` for parsing the embedded grasp file,
//! and does everything else itself, in a deliberately plain way:
//!
//! 1. rebuilds Ḡ from the embedded input (columns (v_x, v_y, p × v) for v = t_i, n_i);
//! 2. recomputes the wrench set's vertices, μ and the preload, and compares them;
//! 3. re-solves every listed vertex from its basis by Cramer's rule and compares it digit for
//!    digit;
//! 4. enumerates every basis at every wrench vertex, proving that no vertex is missing;
//! 5. recomputes the extremes, the closed-cone verdict, the witness's slack and the least
//!    preload scale, and rejects any mismatch.
//!
//! Cost: O(r · C(2k, rank)) 3×3 determinants, plus O(#vertices · k) for the rest.

mod check;
mod linalg;
mod shared;
pub mod spatial;

pub use check::Summary;

use polybound_model::report::Certificate;

/// The outcome of a verification that could read the certificate.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Everything re-derives exactly.
    Valid(Summary),
    /// The first mismatch found.
    Invalid(String),
}

/// The certificate cannot be read (JSON syntax, structure, or a number outside the grammar).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Unreadable(pub String);

impl std::fmt::Display for Unreadable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

/// Verifies the text of a certificate.
pub fn verify(text: &str) -> Result<Verdict, Unreadable> {
    let value = polybound_model::json::parse_json(text).map_err(|e| {
        Unreadable(format!(
            "line {}, column {}: {}",
            e.line, e.column, e.message
        ))
    })?;
    let cert: Certificate = serde_json::from_value(value)
        .map_err(|e| Unreadable(format!("not a polybound certificate: {e}")))?;
    if cert.format != "polybound-certificate" {
        return Err(Unreadable(format!(
            "format: expected \"polybound-certificate\", found {:?}",
            cert.format
        )));
    }
    if cert.version != 1 {
        return Err(Unreadable(format!(
            "version: this polybound reads certificate version 1, found {}",
            cert.version
        )));
    }
    check::certificate(&cert)
}
