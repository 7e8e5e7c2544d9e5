//! `polybound bound FILE`: the polyhedral bound P̄ for the file's wrench (docs/format.md, "bound report").

use super::guard::{self, Held};
use super::{core_err, Common};
use crate::render;
use clap::ValueEnum;
use polybound_core::route::BoundRoute;
use polybound_core::BoundOptions;
use polybound_exact::Quadratic;
use polybound_geometry::Algorithm;
use polybound_model::Grasp;

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum AlgorithmArg {
    /// Vertices as basic solutions (docs/math.md fact 3): fast.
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
    /// Counts and extremes only (topes, vertices, least and greatest value of every
    /// coordinate over P̄): no pieces or vertex list, so it runs in O(k) memory. Without
    /// it, the report (readable or `--json`) is written piece by piece (the vertices held
    /// once), and a report that would not fit in half of the available memory exits 2
    /// before any work (POLYBOUND_AVAILABLE_MEMORY=BYTES overrides /proc/meminfo's
    /// MemAvailable).
    #[arg(long, conflicts_with = "whole_set")]
    pub summary: bool,
}

pub fn run(a: BoundArgs) -> Result<u8, String> {
    // Three-dimensional files go to their own module (docs/spatial.md); a planar file reads
    // exactly as `load` reads it and takes the path below unchanged.
    let g = match super::load_any(&a.common.file)? {
        polybound_model::spatial::AnyGrasp::Planar(g) => g,
        polybound_model::spatial::AnyGrasp::Spatial(g3) => return super::bound3::run(&a, &g3),
    };
    let opts = BoundOptions {
        engine: a.common.engine.engine(),
        algorithm: match a.algorithm {
            AlgorithmArg::Basis => Algorithm::Basis,
            AlgorithmArg::Simplex => Algorithm::Simplex,
        },
        wrench_vertex: a.wrench_vertex,
        whole_set: a.whole_set,
    };
    match BoundRoute::choose(&g, &opts, a.summary) {
        BoundRoute::Summary => return summary(&a, &g),
        BoundRoute::Stream => {
            // The float engine has never had this guard (its in-memory report had none).
            if opts.engine == polybound_core::Engine::Exact {
                let held = match a.common.json {
                    true => Held::VerticesOnce,
                    false => Held::VerticesWithDecimals,
                };
                guard::bound(&a.common.file, &g, a.wrench_vertex, held)?;
            }
            return stream(&a, &g, &opts);
        }
        BoundRoute::InMemory => {}
    }
    if a.common.engine.engine() == polybound_core::Engine::Exact && !a.whole_set {
        guard::bound(&a.common.file, &g, a.wrench_vertex, Held::EveryPiece)?;
    }
    let out = polybound_core::bound_report(&g, &opts).map_err(core_err(&a.common.file))?;
    let text = if a.common.json {
        render::bound_json(&out, &g)
    } else {
        let mut t = render::bound_text(&g, &out);
        if let Some(l) = polybound_core::stiffness::knowledge_line(&g) {
            t.push_str(&l);
            t.push('\n');
        }
        t
    };
    crate::cmd::emit(&text);
    Ok(0)
}

/// The report written piece by piece (`polybound_core::bound_stream`, JSON or readable):
/// memory holds P̄'s distinct vertices once, not every piece's list. Same bytes as the
/// in-memory report. A closed pipe ends the output quietly, as [`crate::cmd::emit`] does.
fn stream(a: &BoundArgs, g: &Grasp<Quadratic>, opts: &BoundOptions) -> Result<u8, String> {
    use polybound_core::bound_stream::{lean_report, write_json, StreamError};
    let mut out = std::io::BufWriter::with_capacity(1 << 16, crate::io::stdout());
    let written = if a.common.json {
        write_json(g, opts, &mut out)
    } else {
        // Input errors before the first byte, as write_json does.
        let lean = lean_report(g, opts, true).map_err(core_err(&a.common.file))?;
        render::write_bound_text(g, &lean, &mut out).map_err(StreamError::Io)
    };
    finish(&a.common.file, written, &mut out)
}

/// The end of a streamed report (planar or 3-D): flushed, an input error named by its file,
/// a closed pipe ending the output quietly (as [`crate::cmd::emit`] does), any other write
/// error reported.
pub(super) fn finish(
    file: &std::path::Path,
    written: Result<(), polybound_core::bound_stream::StreamError>,
    out: &mut dyn std::io::Write,
) -> Result<u8, String> {
    use polybound_core::bound_stream::StreamError;
    match written.and_then(|()| out.flush().map_err(StreamError::Io)) {
        Ok(()) => Ok(0),
        Err(StreamError::Core(e)) => Err(core_err(file)(e)),
        Err(StreamError::Io(e)) if e.kind() == std::io::ErrorKind::BrokenPipe => {
            std::process::exit(0)
        }
        Err(StreamError::Io(e)) => Err(format!("cannot write the report: {e}")),
    }
}

/// `bound --summary`: counts and extremes, O(k) memory (`polybound_core::bound_summary`).
fn summary(a: &BoundArgs, g: &Grasp<Quadratic>) -> Result<u8, String> {
    let s =
        polybound_core::bound_summary::bound_summary(g, a.common.engine.engine(), a.wrench_vertex)
            .map_err(core_err(&a.common.file))?;
    crate::cmd::emit(&if a.common.json {
        crate::cmd::report_json(&s)
    } else {
        render::bound_summary_text(g, &s)
    });
    Ok(0)
}
