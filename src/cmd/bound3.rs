//! `polybound bound FILE` for a three-dimensional file (docs/spatial.md "bound"): the exact
//! report of `polybound_core::spatial`, as JSON or text, streamed piece by piece on the
//! basis route (`polybound_core::spatial_stream`); `--summary` prints counts only.

use super::bound::{AlgorithmArg, BoundArgs};
use super::core_err;
use super::guard::{self, Held};
use crate::render::bound3 as render;
use polybound_core::route::BoundRoute;
use polybound_core::spatial::{bound_report3_with, bound_summary3, BoundOptions3};
use polybound_core::Engine;
use polybound_exact::Quadratic;
use polybound_geometry::Algorithm;
use polybound_model::spatial::Grasp3;

pub fn run(a: &BoundArgs, g: &Grasp3<Quadratic>) -> Result<u8, String> {
    let file = a.common.file.display();
    if a.whole_set {
        return Err(format!(
            "{file}: wrench: --whole-set is not available for three-dimensional files yet: pass --wrench-vertex I, or drop it for the set's nominal wrench"
        ));
    }
    let engine = a.common.engine.engine();
    let algorithm = match a.algorithm {
        AlgorithmArg::Basis => Algorithm::Basis,
        AlgorithmArg::Simplex => Algorithm::Simplex,
    };
    match BoundRoute::choose3(engine, algorithm, a.summary).map_err(core_err(&a.common.file))? {
        BoundRoute::Summary => {
            let s = bound_summary3(g, a.wrench_vertex).map_err(core_err(&a.common.file))?;
            super::emit(&if a.common.json {
                super::report_json(&s)
            } else {
                render::summary_text3(g, &s)
            });
            Ok(0)
        }
        BoundRoute::Stream => {
            // As for planar files, the float engine has no guard.
            if engine == Engine::Exact {
                let held = match a.common.json {
                    true => Held::VerticesOnce,
                    false => Held::VerticesWithDecimals,
                };
                guard::bound3(&a.common.file, g, a.wrench_vertex, held)?;
            }
            stream(a, g, engine)
        }
        BoundRoute::InMemory => {
            guard::bound3(&a.common.file, g, a.wrench_vertex, Held::EveryPiece)?;
            let opts = BoundOptions3 {
                algorithm,
                wrench_vertex: a.wrench_vertex,
            };
            let r = bound_report3_with(g, &opts).map_err(core_err(&a.common.file))?;
            super::emit(&if a.common.json {
                super::report_json(&r)
            } else {
                render::text_report(g, &r)
            });
            Ok(0)
        }
    }
}

/// The basis route's report written piece by piece (`polybound_core::spatial_stream`, JSON
/// or readable, either engine): memory holds P̄'s distinct vertices once. Same bytes as the
/// in-memory report; a closed pipe ends the output quietly.
fn stream(a: &BoundArgs, g: &Grasp3<Quadratic>, engine: Engine) -> Result<u8, String> {
    use polybound_core::bound_stream::StreamError;
    use polybound_core::spatial_stream::{lean_report3, write_json3};
    let mut out = std::io::BufWriter::with_capacity(1 << 16, crate::io::stdout());
    let written = if a.common.json {
        write_json3(g, a.wrench_vertex, engine, &mut out)
    } else {
        // Input errors before the first byte, as write_json3 does.
        let lean =
            lean_report3(g, a.wrench_vertex, engine, true).map_err(core_err(&a.common.file))?;
        render::write_text3(g, &lean, &mut out).map_err(StreamError::Io)
    };
    super::bound::finish(&a.common.file, written, &mut out)
}
