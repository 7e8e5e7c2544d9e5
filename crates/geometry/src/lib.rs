//! The exact engine of polybound: everything between a validated grasp and a bound, over any
//! exact ordered field ([`polybound_exact::OrderedField`]: Q or Q(√d)), for planar (wrench
//! dimension W = 3) and spatial (W = 6) grasps alike. No floating point (the kernel's
//! filters are in `polybound-kernel`).
//!
//! - [`grasp`]: the grasp matrix Ḡ, its rank and kernel, −Ḡ†w, eq. (25) responses.
//! - [`topes`]: the topes of the arrangement ḡ_j·p = 0 (the orthants V occupies): the
//!   planar sweep ([`sweep`]), the rays of the arrangement in any dimension ([`cocircuits`];
//!   the incremental LPs of [`incremental`] are its reference and fallback).
//! - [`basic`]: basic solutions, the vertices of P̄ (docs/math.md fact 3).
//! - [`bound`]: pieces, facets and vertices of P̄ by two independent routes.
//! - [`response`]: the unique force change for a known stiffness Σ (eq. 25).
//! - [`stiffness`]: the bound sharpened by stiffness intervals (Corollary 3.2).

pub mod appendix_c;
pub mod basic;
pub mod bound;
mod by_basis;
mod by_simplex;
pub mod cocircuits;
pub mod fast;
pub mod grasp;
pub mod incremental;
pub mod lean;
pub mod linalg;
pub mod response;
pub mod signs;
pub mod stiffness;
pub mod sweep;
pub mod topes;
pub mod wrench_set;

pub use basic::{basic_solutions, BasicSolution};
pub use bound::{bound, Algorithm, Bound, BoundError, Piece};
pub use grasp::{spatial_column, GraspMatrix, PointContact, SpatialContact};
pub use signs::SignVector;
pub use wrench_set::bound_over_set;
