//! `polybound preload FILE`: preload synthesis — the least scale of the file's preload and an
//! optimal equilibrium preload.

use super::check::RouteArg;
use super::{core_err, load_any, Common};
use clap::ValueEnum;
use polybound_core::float_signoff::{float_preload, preload_report_strings};
use polybound_core::{preload_report, Engine, Objective, PreloadOptions};
use polybound_model::report::PreloadReport;
use polybound_model::spatial::AnyGrasp;
use polybound_model::Grasp;

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum ObjectiveArg {
    /// Minimise the largest normal preload max_i f0_n.
    #[default]
    Max,
    /// Minimise the total normal preload Σ_i f0_n.
    Sum,
}

impl From<ObjectiveArg> for Objective {
    fn from(o: ObjectiveArg) -> Self {
        match o {
            ObjectiveArg::Max => Objective::Max,
            ObjectiveArg::Sum => Objective::Sum,
        }
    }
}

#[derive(clap::Args, Debug)]
pub struct PreloadArgs {
    #[command(flatten)]
    pub common: Common,
    /// What the optimal preload minimises.
    #[arg(long, value_enum, default_value_t = ObjectiveArg::Max)]
    pub objective: ObjectiveArg,
    /// The exact engine's route: `auto` (the stream where it applies) or `generic`
    ///
    /// `auto` takes what the synthesis needs of the vertices (per contact and cone
    /// inequality the least slack, and the least scale of the file's preload) from the
    /// filtered number kernel's stream, without a vertex list, and re-checks the optimum
    /// the same way; `generic` lists every vertex in exact field arithmetic, the reference
    /// route. Both give the same report. Files with stiffness knowledge and
    /// three-dimensional files take the listed route either way.
    #[arg(long, value_enum, default_value = "auto")]
    pub route: RouteArg,
}

pub fn run(a: PreloadArgs) -> Result<u8, String> {
    let file = &a.common.file;
    let request = polybound_core::route::Request {
        engine: a.common.engine.engine(),
        generic: a.route == RouteArg::Generic,
        certificate: false,
    };
    request.validate().map_err(core_err(file))?;
    let g = match load_any(file)? {
        AnyGrasp::Planar(g) => g,
        AnyGrasp::Spatial(g3) => return run3(&a, &g3),
    };
    let opts = PreloadOptions {
        engine: a.common.engine.engine(),
        objective: a.objective.into(),
        generic: a.route == RouteArg::Generic,
    };
    if opts.engine == Engine::Float {
        // JSON: each value a string, the double as p/q (cmd::report_json); text: short decimals.
        let p = float_preload(&g, opts.objective).map_err(core_err(file))?;
        let readable = preload_report_strings(&p.report);
        return finish(&a, &g, &p.report, &readable, p.optimal_passes);
    }
    let out = preload_report(&g, &opts).map_err(core_err(file))?;
    finish(&a, &g, &out.report, &out.report, out.optimal_passes)
}

/// Writes the report: `r` as JSON (exact strings or float numbers), or `readable` (every
/// value a string in the input grammar) as text.
fn finish<V: serde::Serialize>(
    a: &PreloadArgs,
    g: &Grasp<polybound_exact::Quadratic>,
    r: &PreloadReport<V>,
    readable: &PreloadReport<String>,
    optimal_passes: Option<bool>,
) -> Result<u8, String> {
    if optimal_passes == Some(false) {
        return Err(format!(
            "{}: internal: the synthesised preload fails the sign-off; please report this file",
            a.common.file.display()
        ));
    }
    if a.common.json {
        let s = crate::cmd::report_json(&polybound_core::stiffness::with_knowledge(r, g));
        crate::cmd::emit(&s);
    } else {
        crate::cmd::emit(&crate::render::preload::text(g, readable));
        if let Some(l) = polybound_core::stiffness::knowledge_line(g) {
            crate::cmd::emitln(&l);
        }
    }
    Ok(0)
}

/// A three-dimensional file: the optimal preload over the inscribed pyramids
/// (`polybound_core::spatial_preload`).
fn run3(
    a: &PreloadArgs,
    g: &polybound_model::spatial::Grasp3<polybound_exact::Quadratic>,
) -> Result<u8, String> {
    let file = &a.common.file;
    let out = polybound_core::spatial_preload::preload_report3(
        g,
        a.common.engine.engine(),
        a.objective.into(),
    )
    .map_err(core_err(file))?;
    if out.optimal_passes == Some(false) {
        return Err(format!(
            "{}: internal: the synthesised preload fails the sign-off; please report this file",
            file.display()
        ));
    }
    if a.common.json {
        crate::cmd::emit(&crate::cmd::report_json(&out.report));
    } else {
        crate::cmd::emit(&crate::render::preload::text3(g, &out.report));
    }
    Ok(0)
}
