//! Cross-check harness: the exact engine (`polybound-geometry`, in Q or Q(√d)) against the
//! f64 mirror (`polybound-float`), on the fixture files and on seeded generated grasps,
//! including near-degenerate families where the float engine is expected to fail.
//!
//! - [`cases`]: the cases — fixtures (one per wrench vertex), generic random grasps, integer
//!   "grid" grasps full of exact degeneracies, the paper's triangle exact and perturbed by
//!   ε, nearly concurrent and nearly parallel normals, scaled and translated data.
//! - [`conditioning`]: how close each case is to a degeneracy in the float engine's units
//!   (the margin), which decides whether a disagreement is a bug or expected.
//! - [`compare`]: runs both engines and compares topes, pieces (signs, dimensions,
//!   facets) and vertices (one-to-one [`matching`], worst relative error).
//! - `files`: the cases read from files (fixtures, the generated family files), re-exported
//!   by [`cases`].
//! - [`families`]: generated grasp files (integer, 4-decimal CAD, Q(√3), 2-D and 3-D) for
//!   the benchmarks.
//! - [`report`]: markdown table and JSON, with the parameter at which float stops agreeing.
//!
//! - [`spatial`]: the same for three-dimensional grasps: fixtures3d, generated
//!   and near-parallel 3-D grasps, the exact 3-D engine against `polybound_float::spatial`.
//!
//! The binary `polybound-crosscheck` runs a sweep and prints the report; see
//! `docs/crosscheck.md` for the results and where float goes wrong.

pub mod cases;
pub mod compare;
pub mod conditioning;
pub mod families;
mod files;
pub mod matching;
pub mod report;
pub mod rng;
pub mod spatial;

pub use cases::{Case, Family, Sweep};
pub use compare::{run_all, run_case, CaseReport, Options, Verdict};
pub use conditioning::{Conditioning, WELL_CONDITIONED};

/// The engines, re-exported for the benchmarks (which compare them on the same data).
pub use polybound_exact as exact;
pub use polybound_float as float;
pub use polybound_geometry as geometry;
