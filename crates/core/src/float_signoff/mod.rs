//! `check --engine float` and `preload --engine float`: the sign-off of
//! `polybound_float::signoff` (the f64 mirror of `polybound-signoff`) as the same reports the
//! exact engine writes, with `engine: "float"` and `field: "f64"`.
//!
//! - The file's exact values are rounded to the nearest f64 here, at the float engine's door
//!   ([`crate::floats`]); a value outside f64's range is an error naming its field. Files that
//!   restrict stiffnesses (`stiffness`, `stiffness_ratio`) are refused: the float sign-off is
//!   over every stiffness, and silently ignoring a restriction would change the question.
//! - Verdict rules and tolerances are those of `polybound_float::signoff` (its module doc:
//!   a slack counts as a violation only below −ε(1 + μ_i)F/|n_i|, F the data's physical force
//!   scale, ε = 1e-9).
//! - [`float_check`] / [`float_preload`] give `CheckReport<f64>` / `PreloadReport<f64>`:
//!   the binary prints every value with `--json` as a string, the double's exact value as
//!   an integer or `p/q` ([`crate::floats::float_values_as_text`]), as exact reports print
//!   values (docs/format.md, "Numbers") and as `bound --engine float` does;
//!   `"engine": "float"` marks them as the mirror's. Every value is checked finite here
//!   ([`ensure_finite`]), so the JSON never holds `null` for a NaN.
//! - Through the engine-agnostic entry points (`check_report`, `preload_report`, whose
//!   reports are `String`-valued) each double is its shortest round-trip decimal
//!   ([`decimal`]): a value in the input grammar that reads back as the same double, bit
//!   for bit. The binary's text reports use these strings.
//! - [`float_check`] runs the streaming sign-off (`polybound_float::signoff::stream`) first,
//!   which gives the materialised route's report bit for bit or declines; only then the
//!   materialised route (`signoff::sign_off`), refused by [`float_check_within`] when its
//!   vertex list would exceed a byte limit. Report vertex indices come from the streaming
//!   path's `index` ([`report_indexed`]).
//! - There is no float certificate: `CheckOutput::certificate` of a float check is a
//!   placeholder whose `format` is [`NO_CERTIFICATE`] (and which `verify` rejects); the
//!   binary refuses `check --engine float --certificate`.
//!
//! Layout: `setup` (the conversion to a `FloatSetup`: [`decimal`], [`float_setup`], the
//! errors), `check` (the check and its report: [`float_check`] … [`report_indexed`],
//! [`check_output`]), `maps` (the report maps and finiteness checks: [`map_check_report`],
//! [`map_preload_report`], `ensure_finite*`, `*_strings`) and `preload` ([`float_preload`],
//! [`preload_output`]). Everything public is re-exported here.

mod check;
mod maps;
mod preload;
mod setup;

pub use check::{
    check_output, float_check, float_check_with, float_check_within, materialised_bytes, report,
    report_indexed, FloatCheck,
};
pub use maps::{
    check_report_strings, ensure_finite, ensure_finite_preload, map_check_report,
    map_preload_report, preload_report_strings,
};
pub use preload::{float_preload, preload_output, FloatPreload};
pub(crate) use setup::{convert, convert2, wrench_field};
pub use setup::{decimal, float_setup};
use setup::{signoff_error, tolerances};

/// The `format` of the placeholder certificate of a float check (never written).
pub const NO_CERTIFICATE: &str = "none: the float engine writes no certificate";

/// How small the float witness's ε may get (10^−this), for the text report.
pub use polybound_float::signoff::MAX_EPSILON_EXPONENT as FLOAT_MAX_EPSILON_EXPONENT;

// The unit tests (`tests.rs`) see this module's names through `use super::*`, as when it
// was one file.
#[cfg(test)]
use {
    crate::{floats, Objective},
    polybound_exact::Quadratic,
    polybound_float::signoff::{self as fs, FloatSetup},
    polybound_float::FloatGrasp,
    polybound_model::{report::CheckReport, Grasp},
};

#[cfg(test)]
mod tests;
