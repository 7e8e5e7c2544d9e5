//! `polybound bound FILE` for a three-dimensional file (docs/spatial.md "bound"): the exact
//! report of `polybound_core::spatial`, as JSON or text; `--summary` prints counts only.

use super::bound::{AlgorithmArg, BoundArgs};
use super::core_err;
use crate::render::bound3 as render;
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
    if a.common.engine.engine() == Engine::Float {
        // The float mirror (polybound_float::spatial): the same report with f64 values,
        // printed as the doubles' exact p/q in JSON and shortest round-trip decimals in text.
        if a.summary || matches!(a.algorithm, AlgorithmArg::Simplex) {
            return Err(format!(
                "{file}: --engine float: the float mirror gives the full report by basic solutions only: drop --summary / --algorithm simplex, or use --engine exact"
            ));
        }
        let r = polybound_core::spatial_float::bound_report3_float(g, a.wrench_vertex)
            .map_err(core_err(&a.common.file))?;
        let text = if a.common.json {
            super::report_json(&r)
        } else {
            render::text_report(g, &render::as_text(r))
        };
        super::emit(&text);
        return Ok(0);
    }
    if a.summary {
        let s = bound_summary3(g, a.wrench_vertex).map_err(core_err(&a.common.file))?;
        let text = if a.common.json {
            super::report_json(&s)
        } else {
            render::summary_text3(g, &s)
        };
        super::emit(&text);
        return Ok(0);
    }
    let opts = BoundOptions3 {
        algorithm: match a.algorithm {
            AlgorithmArg::Basis => Algorithm::Basis,
            AlgorithmArg::Simplex => Algorithm::Simplex,
        },
        wrench_vertex: a.wrench_vertex,
    };
    let r = bound_report3_with(g, &opts).map_err(core_err(&a.common.file))?;
    let text = if a.common.json {
        super::report_json(&r)
    } else {
        render::text_report(g, &r)
    };
    super::emit(&text);
    Ok(0)
}
