//! The integration tests of this package as one test crate: one link instead of one per
//! file (docs/performance.md, "CI time"). Each module is one file of `tests/` with its own
//! module doc. Run one file's tests with `cargo test --test integration <module>::`.

mod common;

mod examples;
mod properties;
mod spatial_signoff;
