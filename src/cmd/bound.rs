//! `polybound bound FILE`: the polyhedral bound P̄ for the file's wrench (SPEC "bound").

use super::{core_err, load, Common};
use crate::render;
use clap::ValueEnum;
use polybound_core::BoundOptions;
use polybound_geometry::Algorithm;

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum AlgorithmArg {
    /// Vertices as basic solutions (MATH.md fact 3): fast.
    #[default]
    Basis,
    /// The paper's Appendix C: an exact LP per orthant and per face (alias: `paper`).
    #[value(alias = "paper")]
    Simplex,
}

/// The polyhedral bound P on the contact-force changes for the file's wrench.
#[derive(clap::Args, Debug)]
pub struct BoundArgs {
    #[command(flatten)]
    pub common: Common,
    /// Route for the pieces (both give identical results).
    #[arg(long, value_enum, default_value_t = AlgorithmArg::Basis)]
    pub algorithm: AlgorithmArg,
    /// For a file with a wrench set: the 1-based vertex to compute P for.
    #[arg(long, value_name = "I")]
    pub wrench_vertex: Option<usize>,
    /// For a file with a wrench set: P̄(W) over the whole set (its pieces may have
    /// dimension up to m + dim W). Without it, a set's nominal wrench (box centre,
    /// centroid of the vertices) is used.
    #[arg(long, conflicts_with = "wrench_vertex")]
    pub whole_set: bool,
}

pub fn run(a: BoundArgs) -> Result<u8, String> {
    let g = load(&a.common.file)?;
    let opts = BoundOptions {
        engine: a.common.engine.engine(),
        algorithm: match a.algorithm {
            AlgorithmArg::Basis => Algorithm::Basis,
            AlgorithmArg::Simplex => Algorithm::Simplex,
        },
        wrench_vertex: a.wrench_vertex,
        whole_set: a.whole_set,
    };
    let out = polybound_core::bound_report(&g, &opts).map_err(core_err(&a.common.file))?;
    let text = if a.common.json {
        render::bound_json(&out)
    } else {
        render::bound_text(&g, &out)
    };
    crate::cmd::emit(&text);
    Ok(0)
}
