//! The exact engine of polybound for three-dimensional grasps (issue 8, MATH.md fact 7),
//! over any exact ordered field. No floating point.
//!
//! The planar engine (`polybound-geometry`) with 3 components per contact: coordinates
//! (t1_i, t2_i, n_i) per contact in the contact's tangent frame, wrench space R⁶, the
//! arrangement of the 3k hyperplanes ḡ_j·q̇ = 0 in R⁶, bases of size rank(Ḡ) ≤ 6.
//!
//! - [`grasp`]: the grasp matrix Ḡ (6 × 3k), rank, balance test.
//! - [`basic`]: basic solutions — the vertices of P̄ (MATH.md fact 3 in R⁶).
//! - [`topes`]: the topes of the arrangement in R⁶ (incremental, one LP per new cell).
//! - [`bound`]: pieces, facets and vertices of P̄ by two routes (basic solutions; LPs).
//! - [`response`]: the unique force change for a known diagonal stiffness (eq. 25), −Ḡ†w.

pub mod basic;
pub mod bound;
mod by_simplex;
pub mod grasp;
pub mod response;
pub mod topes;

pub use basic::{basic_solutions, BasicSolution};
pub use bound::{bound3, Algorithm, Bound3, BoundError3, Piece};
pub use grasp::{Contact, GraspMatrix};
