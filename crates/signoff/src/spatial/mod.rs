//! Sign-off of three-dimensional grasps: exact circular friction cones (or an inscribed
//! pyramid, or frictionless contacts) on the vertices of P̄, extremes, least preload scale,
//! the squared rule (18), optimal preload synthesis (docs/spatial.md, "`check`").
//!
//! For a convex wrench set W with vertices w_r, conv P̄(W) = conv{y_B(w_r)} (docs/math.md
//! fact 4; y_B is linear in w), and friction cones are convex, so everything is decided on that
//! finite set — streamed by the engine both dimensions share ([`stream`], on
//! [`crate::stream`]), or listed (the reference route):
//!
//! - [`vertices`]: the distinct basic solutions at every wrench vertex, with provenance;
//! - [`cones`]: the closed cones (circular, inscribed pyramid, frictionless), exact;
//! - [`evaluate`]: extremes, verdict, least preload scale λ, the squared rule (18);
//! - [`synthesis`]: an optimal equilibrium preload over the pyramid (conservative for
//!   circles);
//! - exact signs of sums of square roots and the values a + b√d: [`crate::surd`].

pub mod cones;
pub mod evaluate;
pub mod stream;
pub mod synthesis;
pub mod vertices;

pub use cones::{violation, Cone, Frame, Prepared, Violated};
pub use evaluate::{sign_off3, Setup3, Signoff3};
pub use vertices::{set_vertices, SetVertex, Unbalanced};
