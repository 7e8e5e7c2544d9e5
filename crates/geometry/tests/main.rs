//! The integration tests of this package as one test crate: one link instead of one per
//! file (docs/performance.md, "CI time"). Each module is one file of `tests/` with its own
//! module doc. Run one file's tests with `cargo test --test integration <module>::`.

mod common;
mod spatial_common;

mod interior_point;
mod lean;
mod paper;
mod properties;
mod spatial_bound;
mod spatial_grasps;
mod spatial_response;
mod spatial_topes;
mod stiffness;
mod sweep_rings;
mod wrench_set;
