//! What `plot` says about the picture it wrote: the `--json` report and the readable lines.

use polybound_model::summary::{PlotBasis, PlotReport, PlotReport3, PlotWitness, SkippedView};
use polybound_plot::spatial::Figure3;
use polybound_plot::Figure;
use std::path::Path;

pub fn summary3(fig: &Figure3, out: &Path, format: &str, k: usize) -> String {
    let v = PlotReport3 {
        output: out.display().to_string(),
        format: format.into(),
        dimension: 3,
        views: fig.views.iter().map(|v| v.name().to_string()).collect(),
        engine: "exact".into(),
        contacts: k,
        envelopes: fig.envelopes.clone(),
        frictionless: fig.frictionless.clone(),
        rank: fig.rank,
        wrench_vertices: fig.wrench_vertices,
        vertices: fig.vertices,
    };
    serde_json::to_string_pretty(&v).unwrap_or_default()
}

pub fn human3(fig: &Figure3, out: &Path, format: &str) -> String {
    let views: Vec<&str> = fig.views.iter().map(|v| v.name()).collect();
    let list = |xs: &[usize]| {
        xs.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let mut s = format!(
        "wrote {} ({}; 3-D; views: {})\n  P̄ has {} vertices over {} wrench vertices; envelopes of contacts {}\n",
        out.display(),
        format,
        views.join(", "),
        fig.vertices,
        fig.wrench_vertices,
        list(&fig.envelopes)
    );
    if !fig.frictionless.is_empty() {
        s.push_str(&format!(
            "  frictionless (normal force only, no envelope): contacts {}\n",
            list(&fig.frictionless)
        ));
    }
    s
}

pub fn summary(fig: &Figure, out: &Path, format: &str) -> String {
    let v = PlotReport {
        output: out.display().to_string(),
        format: format.into(),
        views: fig.views.iter().map(|v| v.name().to_string()).collect(),
        skipped: fig
            .skipped
            .iter()
            .map(|(v, why)| SkippedView {
                view: v.name().to_string(),
                reason: why.clone(),
            })
            .collect(),
        engine: "exact".into(),
        kernel_dimension: fig.kernel_dimension,
        basis: PlotBasis {
            name: fig.basis.name.clone(),
            description: fig.basis.description.clone(),
            columns: fig.basis.columns.clone(),
        },
        wrench_vertex: fig.wrench_vertex,
        wrench_vertices: fig.wrench_vertices,
        stays_in_cones: fig.stays_in_cones,
        witness: fig.witness.as_ref().map(|w| PlotWitness {
            contact: w.contact,
            wrench_vertex: w.wrench_vertex,
            force_change: w.force_change.clone(),
            force: w.force.clone(),
            violated: w.violated.clone(),
        }),
    };
    serde_json::to_string_pretty(&v).unwrap_or_default()
}

pub fn human(fig: &Figure, out: &Path, format: &str) -> String {
    let views: Vec<&str> = fig.views.iter().map(|v| v.name()).collect();
    let mut s = format!(
        "wrote {} ({}; views: {}; ν basis: {})\n",
        out.display(),
        format,
        views.join(", "),
        fig.basis.name
    );
    for (v, why) in &fig.skipped {
        s.push_str(&format!("  view {} not drawn: {why}\n", v.name()));
    }
    match &fig.witness {
        None => s.push_str("  every force f0 + Δf over P̄ stays in its closed cone\n"),
        Some(w) => s.push_str(&format!(
            "  leaves the cone at contact {} (wrench vertex {}): {} fails\n",
            w.contact, w.wrench_vertex, w.violated
        )),
    }
    s
}

/// The picture format (`--format`, else the output's extension).
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Svg,
    Png,
}

impl Format {
    /// From the output's extension: `.png` (any case) is PNG, anything else SVG.
    pub fn of_path(out: &std::path::Path) -> Format {
        match out.extension().and_then(|e| e.to_str()) {
            Some(e) if e.eq_ignore_ascii_case("png") => Format::Png,
            _ => Format::Svg,
        }
    }
}

/// Writes the picture as SVG or PNG (rendered at `dpi`).
pub fn write_picture(
    file: &Path,
    out: &Path,
    svg: &str,
    format: Format,
    dpi: f32,
) -> Result<(), String> {
    let bytes = match format {
        Format::Svg => svg.as_bytes().to_vec(),
        Format::Png => polybound_plot::svg_to_png(svg, dpi).map_err(|e| {
            if e.field == "dpi" {
                format!("{}: --dpi: {}", file.display(), e.message)
            } else {
                format!("{}: {e}", file.display())
            }
        })?,
    };
    crate::io::write_file(out, &bytes).map_err(|e| format!("{}: cannot write: {e}", out.display()))
}

pub fn format_name(f: Format) -> &'static str {
    match f {
        Format::Svg => "svg",
        Format::Png => "png",
    }
}
