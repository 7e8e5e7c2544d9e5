//! Independent re-check of a three-dimensional sign-off certificate (docs/spatial.md,
//! "Certificates"). Like the planar verifier it shares no code with the engine
//! (`polybound-geometry`, `polybound-signoff`,
//! `polybound-simplex`): it reads the certificate's embedded grasp with its own small reader
//! (numbers through `polybound-exact`'s grammar), and does everything else itself:
//!
//! 1. checks every contact frame (nonzero, pairwise orthogonal, right-handed) and builds Ḡ
//!    (6 × 3k; columns (v, p × v) for v = u_i, v_i, n_i; a frictionless contact's tangential
//!    columns are zero and no basis may use them);
//! 2. its rank, by its own fraction-free (Bareiss) elimination;
//! 3. μ, the preload (and Ḡ f0 = 0) and the wrench set's vertices;
//! 4. re-solves every listed vertex from its basis by Bareiss elimination of the 6 × r
//!    system Ḡ_B y_B = −w (the rows left over must vanish) and compares it value for value;
//! 5. completeness: every r-subset of the active columns at every wrench vertex is solved
//!    and its solution must be listed;
//! 6. its own cone test on f0 + y at every listed vertex: circular cones
//!    |u|²α_u² + |v|²α_v² ≤ μ²|n|²α_n², α_n ≥ 0 (exact: the frame is orthogonal), inscribed
//!    pyramids face by face, frictionless contacts α_n ≥ 0; the extremes, the verdict and the
//!    witness are recomputed and compared.
//!
//! Cost: O(r · C(a, rank)) eliminations of 6 × 7 matrices (a active columns, r wrench
//! vertices), plus O(#vertices · k · N) for the cone tests (N pyramid sides).
//!
//! Files: `parse` (the certificate reader: header, embedded grasp, pyramid directions),
//! `linalg` (the exact linear algebra: columns, Bareiss elimination, rank, basic solutions),
//! `cones` (the cone signs and slacks) and `check` (the re-check itself, steps 1–6 above);
//! here: the entry points. The enumeration of bases, the wrench-vertex and completeness
//! checks and the two kinds of problem are the planar verifier's (`crate::shared`).

mod check;
mod cones;
mod linalg;
mod parse;

use crate::{Unreadable, Verdict};
use check::in_field;
use parse::header;
use polybound_exact::{Quadratic, Rational};
use serde_json::Value;

// The unit tests (`tests.rs`, `use super::*`) reach these through here.
#[cfg(test)]
use {
    crate::check::Summary,
    crate::shared::each_subset,
    cones::{sign_root, sign_two_roots},
    linalg::{basic, rank},
    polybound_exact::{parse_value, OrderedField},
    std::cmp::Ordering,
};

/// `true` when the certificate's text is a three-dimensional certificate (its top-level
/// `dimension` is 3). Unreadable text is not: the planar reader then reports why.
pub fn is_spatial(text: &str) -> bool {
    #[derive(serde::Deserialize)]
    struct Probe {
        dimension: Option<Value>,
    }
    matches!(
        serde_json::from_str::<Probe>(text),
        Ok(Probe { dimension: Some(d) }) if d.as_u64() == Some(3)
    )
}

/// Verifies the text of a three-dimensional certificate.
pub fn verify3(text: &str) -> Result<Verdict, Unreadable> {
    let value = polybound_model::json::parse_json(text).map_err(|e| {
        Unreadable(format!(
            "line {}, column {}: {}",
            e.line, e.column, e.message
        ))
    })?;
    verify3_value(&value)
}

/// Verifies a parsed three-dimensional certificate.
pub fn verify3_value(c: &Value) -> Result<Verdict, Unreadable> {
    let result = header(c).and_then(|field| match field {
        None => in_field::<Rational>(c, None),
        Some(d) => in_field::<Quadratic>(c, Some(d)),
    });
    crate::shared::verdict(result)
}

#[cfg(test)]
mod tests;
