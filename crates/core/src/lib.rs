//! polybound's pure core: functions from a validated [`Grasp`] to reports.
//!
//! Parsing happens before (in `polybound-model`), rendering after (in the binary). Here the
//! file's field is chosen — Q when no square root appears, Q(√d) otherwise — and the exact
//! engine (`polybound-geometry`) or the float mirror (`polybound-float`) is run.

pub mod bound;
pub mod bound_stream;
pub mod bound_summary;
pub mod check;
pub mod design;
pub mod design_heuristic;
pub mod design_report;
pub mod design_spatial;
pub mod error;
pub mod float_signoff;
pub mod floats;
pub mod lp;
pub mod preload;
pub mod response;
pub mod route;
pub mod schema;
pub mod spatial;
pub mod spatial_certificate;
pub mod spatial_check;
pub mod spatial_common;
pub mod spatial_float;
pub mod spatial_preload;
pub mod spatial_stream;
pub mod stiffness;

pub use bound::{bound_report, BoundOptions, BoundOutput, ExactBound};
pub use check::{check_report, CheckOptions, CheckOutput};
pub use error::CoreError;
pub use polybound_signoff::Objective;
pub use preload::{preload_report, PreloadOptions, PreloadOutput};

/// Which engine computes a report.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Engine {
    #[default]
    Exact,
    Float,
}

use polybound_exact::OrderedField;
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_model::Grasp;

/// The engine's view of the contacts.
pub fn point_contacts<F: OrderedField>(g: &Grasp<F>) -> Vec<PointContact<F>> {
    g.contacts
        .iter()
        .map(|c| PointContact {
            position: c.position.clone(),
            normal: c.normal.clone(),
        })
        .collect()
}

pub fn grasp_matrix<F: OrderedField>(g: &Grasp<F>) -> GraspMatrix<F> {
    GraspMatrix::new(&point_contacts(g))
}

/// Exact values as the reports write them: each in the input's number grammar
/// (docs/format.md, "Numbers").
pub(crate) fn strings<F: OrderedField>(v: &[F]) -> Vec<String> {
    v.iter().map(|x| x.exact_string()).collect()
}
