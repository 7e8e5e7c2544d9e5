//! Sign-off of three-dimensional grasps (issue 8): exact circular friction cones (or an
//! inscribed pyramid) on the vertices of P̄, extremes, least preload scale, witness.
//!
//! For a convex wrench set W with vertices w_r, conv P̄(W) = conv{y_B(w_r)} (MATH.md fact
//! 4; y_B is linear in w), and friction cones are convex, so everything is decided on that
//! finite set:
//!
//! - [`vertices`]: the distinct basic solutions at every wrench vertex, with provenance;
//! - [`cones`]: the closed cones (circular, inscribed pyramid, frictionless), exact;
//! - [`signoff`]: extremes, verdict, least preload scale λ, the squared rule (18);
//! - [`surd`]: exact signs of sums of square roots in the field, and the values a + b√d
//!   the least preload scale of a circular cone takes.

pub mod cones;
pub mod signoff;
pub mod stream3;
pub mod synthesis;
pub mod vertices;

pub use cones::{violation, Cone, Frame, Prepared, Violated};
/// Exact signs of sums of square roots and the values a + b√d (shared with the planar sign-off).
pub use polybound_signoff::surd;
pub use signoff::{sign_off3, Setup3, Signoff3};
pub use vertices::{set_vertices, SetVertex, Unbalanced};
