//! `polybound plot FILE` for a three-dimensional file (docs/spatial.md, "Pictures").

use super::plot::{application_point_n, PlotArgs};
use crate::render::plot::{self as render, format_name, write_picture, Format};
use polybound_exact::Quadratic;
use polybound_model::spatial::Grasp3;
use polybound_plot::spatial::{figure3, PlotOptions3};
use polybound_plot::{BasisChoice, View};
use std::path::Path;

/// A three-dimensional file (docs/spatial.md "Pictures"): the isometric grasp view, the grasp
/// seen along the three axes, and the per-contact envelopes in the tangent planes.
pub fn run(
    a: &PlotArgs,
    g: &Grasp3<Quadratic>,
    views: Vec<View>,
    basis: BasisChoice,
    out: &Path,
    format: Format,
) -> Result<u8, String> {
    let file = &a.common.file;
    let err = |field: &str, msg: String| format!("{}: {field}: {msg}", file.display());
    if basis != BasisChoice::Kernel {
        return Err(err(
            "--basis",
            "the ν basis is for the planar ν view; a 3-D file has views grasp, axes and envelopes"
                .into(),
        ));
    }
    let opts = PlotOptions3 {
        views,
        source: file.display().to_string(),
        application_point: application_point_n::<3>(file),
        wrench_vertex: a.wrench_vertex,
        candidates: Vec::new(),
    };
    let fig = figure3(g, &opts).map_err(|e| match e.field.as_str() {
        "view" => err("--view", e.message),
        "wrench_vertex" => err("--wrench-vertex", e.message),
        _ => format!("{}: {e}", file.display()),
    })?;
    write_picture(file, out, &fig.svg, format, a.dpi)?;
    if a.common.json {
        crate::cmd::emitln(&render::summary3(
            &fig,
            out,
            format_name(format),
            g.contacts.len(),
        ));
    } else {
        crate::cmd::emit(&render::human3(&fig, out, format_name(format)));
    }
    Ok(0)
}
