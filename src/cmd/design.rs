//! `polybound design FILE`: the contact layout, chosen from the file's candidates, whose
//! optimal equilibrium preload is least (`polybound_core::design`; docs/design.md).

use super::preload::ObjectiveArg;
use super::read_text;
use crate::render::plot::{write_picture, Format};
use polybound_core::design::{check_inputs, search, DesignOptions};
use polybound_core::design_report::{certificate, report, winner};
use polybound_model::design::{parse_design, MAX_EXHAUSTIVE_LAYOUTS};
use std::path::PathBuf;

#[derive(clap::Args, Debug)]
pub struct DesignArgs {
    /// The design file: `candidates` (grasp-file contacts with an optional `label`),
    /// `choose` (n, or {"min": a, "max": b}), `fixed` (indices every layout uses) and the
    /// grasp file's other keys (docs/design.md).
    pub file: PathBuf,
    /// Print the machine report (JSON) on stdout instead of the readable one.
    #[arg(long)]
    pub json: bool,
    /// What the optimal preload minimises: `max` (the largest normal preload) or `sum`.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Max)]
    pub objective: ObjectiveArg,
    /// Write the best layout's sign-off certificate (its grasp file with the optimal
    /// preload, as `check --certificate` writes it; `polybound verify` re-checks it).
    #[arg(long, value_name = "OUT")]
    pub certificate: Option<PathBuf>,
    /// Write the best layout's grasp file, with its optimal preload (every other command
    /// runs on it).
    #[arg(long, value_name = "OUT")]
    pub layout: Option<PathBuf>,
    /// Draw the best layout (`.svg`, or `.png`): its grasp with the optimal preload, its
    /// force envelopes (3-D: also the three axis projections), and every other candidate
    /// site in grey with its label. Nothing is drawn when no layout passes (exit 1).
    #[arg(long, value_name = "OUT")]
    pub plot: Option<PathBuf>,
    /// Dots per inch of a PNG picture.
    #[arg(long, default_value_t = polybound_plot::DEFAULT_DPI, value_name = "DPI")]
    pub dpi: f32,
    /// How many of the best layouts to rank.
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub top: usize,
    /// Search a sample and improve it by local search instead of every layout (for layout
    /// spaces over the exhaustive limit); the report then says `"optimal": false`.
    #[arg(long)]
    pub heuristic: bool,
}

pub fn run(a: DesignArgs) -> Result<u8, String> {
    let file = &a.file;
    let at = |e: String| format!("{}: {e}", file.display());
    let d = parse_design(&read_text(file)?).map_err(|e| at(e.to_string()))?;
    if a.top == 0 {
        return Err(at("--top: must be at least 1".into()));
    }
    let opts = DesignOptions {
        objective: a.objective.into(),
        top: a.top,
        heuristic: a.heuristic,
    };
    let start = std::time::Instant::now();
    let total = d.layouts_total();
    if total > MAX_EXHAUSTIVE_LAYOUTS && !a.heuristic {
        // input errors (friction, …) first, then the limit
        check_inputs(&d).map_err(|e| at(e.to_string()))?;
        crate::io::note_limit();
        return Err(at(format!(
            "choose: the file asks for {total} layouts, more than the exhaustive limit of {MAX_EXHAUSTIVE_LAYOUTS}: pass --heuristic (best of a sample, improved by local search; not certified optimal), or fix more candidates"
        )));
    }
    let out = search(&d, &opts).map_err(|e| at(e.to_string()))?;
    let w = match out.top.first() {
        Some(best) => {
            Some(winner(&d, &best.layout, opts.objective).map_err(|e| at(e.to_string()))?)
        }
        None => None,
    };
    let r = report(&d, &opts, &out, w.as_ref(), start.elapsed().as_secs_f64());
    if let Some(w) = &w {
        if let Some(path) = &a.layout {
            crate::io::write_file(path, w.document.as_bytes())
                .map_err(|e| format!("{}: cannot write the layout: {e}", path.display()))?;
        }
        if let Some(path) = &a.plot {
            let best = &out.top[0].layout;
            let svg = crate::render::design_plot::svg(&d, best, w, &file.display().to_string())
                .map_err(at)?;
            write_picture(file, path, &svg, Format::of_path(path), a.dpi)?;
        }
        if let Some(path) = &a.certificate {
            let c = certificate(w).map_err(|e| at(e.to_string()))?;
            crate::io::write_file(path, c.as_bytes())
                .map_err(|e| format!("{}: cannot write the certificate: {e}", path.display()))?;
        }
    }
    if a.json {
        // serde as it is: `seconds` stays a JSON number, as in `check --batch` lines
        let mut s = serde_json::to_string_pretty(&r).expect("reports serialize");
        s.push('\n');
        crate::cmd::emit(&s);
    } else {
        crate::cmd::emit(&crate::render::design::text(&r));
    }
    Ok(if w.is_some() { 0 } else { 1 })
}
