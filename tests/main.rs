//! The integration tests of this package as one test crate: one link instead of one per
//! file (docs/performance.md, "CI time"). Each module is one file of `tests/` with its own
//! module doc. Run one file's tests with `cargo test --test integration <module>::`.

mod support;

mod architecture;
mod bound3_stream;
mod bound_text_stream;
mod cli_bound;
mod degenerate;
mod design;
mod errors;
mod float_signoff_cli;
mod fuzz_corpus;
mod golden;
mod plot_cli;
mod plot_png;
mod plot_svg;
mod routes;
mod scale_fast;
mod scale_summary;
mod scale_topes;
mod schema;
mod signoff_cli;
mod spatial_bound;
mod spatial_check;
mod spatial_plot;
mod spatial_preload;
mod spatial_verify;
mod stiffness_cli;
