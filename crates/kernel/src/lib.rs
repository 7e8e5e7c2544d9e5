//! The number kernel of polybound (docs/kernel.md): how the exact engine computes fast.
//!
//! In the style of CGAL's filtered kernels and Shewchuk's adaptive predicates, every
//! decision is made exactly, but first tried in f64 with a proven error bound:
//!
//! - [`prepare`]: the grasp matrix and its wrench vertices scaled to integers once (per
//!   column, the lcm of the denominators; in Z[√d] for a Q(√d) grasp), independent rows,
//!   f64 approximations with magnitude bounds, and the exact integer width the grasp needs
//!   (a Hadamard bound on its minors: i128, 256 … 2048 bits, or big integers);
//! - [`stream`]: every basic solution of Ḡ y = −w in lexicographic order of its basis,
//!   the determinants shared through prefix forms ([`forms`]), each decided by the
//!   semi-static filter or, where it cannot decide, by the exact solver ([`exact`]); the
//!   coordinates enclosed in intervals ([`interval`]); exact comparisons of coordinates;
//! - [`ring`]: the exact integers (`i128`, the fixed-width [`ring::Wide`], `BigInt`) and
//!   Z[√d] over them.
//!
//! f64 appears here only inside filters, each with its bound proved in the module that
//! uses it and tested at its edge; every answer the kernel gives is exact.

pub mod exact;
pub mod forms;
pub mod interval;
pub mod prepare;
pub mod regions;
pub mod ring;
pub mod stream;

pub use interval::Interval;
pub use prepare::{NotPrepared, Prepared, Tier};
pub use stream::{Sink, Stats, Stream, Sv};
