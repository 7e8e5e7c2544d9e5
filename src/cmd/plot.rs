//! `polybound plot FILE -o OUT.svg`: pictures of the grasp, the per-contact force envelopes
//! and P̄ in kernel coordinates ν (crate `polybound-plot`). Errors read `FILE: field: message`.

use super::{load_any, Common, EngineArg};
use crate::render::plot::{self as render, format_name, write_picture, Format};
use polybound_exact::Quadratic;
use polybound_model::spatial::AnyGrasp;
use polybound_plot::{BasisChoice, PlotOptions, View, DEFAULT_DPI};
use std::path::{Path, PathBuf};

#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    #[command(flatten)]
    pub common: Common,
    /// Where to write the picture (`.svg`, or `.png` for a PNG).
    #[arg(short = 'o', long = "output", value_name = "OUT")]
    pub output: Option<PathBuf>,
    /// Views to draw (repeat or comma-separate): planar files grasp, envelopes, nu; 3-D
    /// files grasp (isometric), axes (seen along the three axes), envelopes. Default: a
    /// sheet with every view that applies (nu needs kernel dimension m ≤ 3).
    #[arg(long, value_name = "VIEW", value_delimiter = ',')]
    pub view: Vec<String>,
    /// Basis of ker Ḡ for the ν view: `kernel` (the engine's reduced-echelon basis) or
    /// `squeeze` (pairwise squeeze forces, the paper's basis; compare Figs. 8, 9, 11).
    #[arg(long, value_name = "BASIS", default_value = "kernel")]
    pub basis: String,
    /// `svg` or `png` (default: from the extension of OUT; PNG is rendered with resvg).
    #[arg(long, value_name = "FORMAT")]
    pub format: Option<String>,
    /// Resolution of a PNG, in dots per inch (the sheet is A4 wide).
    #[arg(long, value_name = "DPI", default_value_t = DEFAULT_DPI)]
    pub dpi: f32,
    /// For a wrench set: the 1-based vertex whose P̄ the ν view draws (default 1).
    #[arg(long, value_name = "I")]
    pub wrench_vertex: Option<usize>,
}

pub fn run(a: PlotArgs) -> Result<u8, String> {
    let file = &a.common.file;
    let err = |field: &str, msg: String| format!("{}: {field}: {msg}", file.display());
    let out = a.output.clone().ok_or_else(|| {
        err(
            "-o",
            "missing: say where to write the picture, e.g. `polybound plot FILE -o OUT.svg`".into(),
        )
    })?;
    let mut views = Vec::new();
    for v in &a.view {
        let view = match v.trim() {
            "grasp" => View::Grasp,
            "envelopes" => View::Envelopes,
            "nu" => View::Nu,
            "axes" => View::Axes,
            other => return Err(err("--view", unknown_view(file, other))),
        };
        views.push(view);
    }
    let basis = match a.basis.as_str() {
        "kernel" => BasisChoice::Kernel,
        "squeeze" => BasisChoice::Squeeze,
        other => {
            return Err(err(
                "--basis",
                format!("unknown basis `{other}` (expected kernel or squeeze)"),
            ))
        }
    };
    let format = match a.format.as_deref() {
        Some("svg") => Format::Svg,
        Some("png") => Format::Png,
        Some(other) => {
            return Err(err(
                "--format",
                format!("unknown format `{other}` (expected svg or png)"),
            ))
        }
        None => Format::of_path(&out),
    };
    if let EngineArg::Float = a.common.engine {
        return Err(err(
            "--engine",
            "pictures are drawn from the exact engine only (every vertex, ν coordinate and cone test is exact); drop --engine float".into(),
        ));
    }
    let g = match load_any(file)? {
        AnyGrasp::Planar(g) => g,
        AnyGrasp::Spatial(g3) => return super::plot3::run(&a, &g3, views, basis, &out, format),
    };
    if polybound_core::stiffness::is_known(&g) {
        let field = if g.stiffness_ratio.is_some() {
            "stiffness_ratio"
        } else {
            "stiffness"
        };
        return Err(err(field, "`plot` draws the unrestricted bound only and cannot honour stiffness knowledge: remove it from a copy of the file to plot P̄, or use `bound`, `check`, `preload` for the sharpened bound".into()));
    }
    let opts = PlotOptions {
        views,
        basis,
        wrench_vertex: a.wrench_vertex,
        source: file.display().to_string(),
        application_point: application_point_n::<2>(file),
        candidates: Vec::new(),
    };
    let fig = polybound_plot::figure(&g, &opts).map_err(|e| {
        if e.field == "view" {
            err("--view", e.message)
        } else if e.field == "basis" {
            err("--basis", e.message)
        } else {
            format!("{}: {e}", file.display())
        }
    })?;
    write_picture(file, &out, &fig.svg, format, a.dpi)?;
    if a.common.json {
        crate::cmd::emitln(&render::summary(&fig, &out, format_name(format)));
    } else {
        crate::cmd::emit(&render::human(&fig, &out, format_name(format)));
    }
    Ok(0)
}

/// The message for an unknown `--view`: it lists the views of the file's dimension (a file
/// that does not load gets the planar list, as before 3-D views existed; its own error
/// comes once the view is fixed).
fn unknown_view(file: &Path, name: &str) -> String {
    match load_any(file) {
        Ok(AnyGrasp::Spatial(_)) => {
            let hint = if ["top", "front", "side"].contains(&name) {
                "; the top, front and side projections are the panels of `axes`"
            } else {
                ""
            };
            format!("unknown view `{name}` (expected grasp, axes or envelopes{hint})")
        }
        _ => format!("unknown view `{name}` (expected grasp, envelopes or nu)"),
    }
}

/// The file's `"at"` point, if the wrench was given as a force at a point (the file has
/// been validated by `load_any`; anything unexpected here just means "no point").
pub(super) fn application_point_n<const N: usize>(file: &Path) -> Option<[Quadratic; N]> {
    polybound_model::json::application_point(&crate::io::read_to_string(file).ok()?)
}
