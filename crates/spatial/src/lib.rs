//! The exact engine of polybound for three-dimensional grasps (issue 8, MATH.md fact 7),
//! over any exact ordered field. No floating point.
//!
//! The planar engine (`polybound-geometry`) with 3 components per contact: coordinates
//! (t1_i, t2_i, n_i) per contact in the contact's tangent frame, wrench space R⁶, the
//! arrangement of the 3k hyperplanes ḡ_j·q̇ = 0 in R⁶, bases of size rank(Ḡ) ≤ 6.
//!
//! - [`grasp`]: the grasp matrix Ḡ (6 × 3k), rank, balance test.
//! - [`basic`]: basic solutions — the vertices of P̄ (MATH.md fact 3 in R⁶).

pub mod basic;
pub mod grasp;

pub use basic::{basic_solutions, BasicSolution};
pub use grasp::{Contact, GraspMatrix};
