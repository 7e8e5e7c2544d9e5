//! `polybound preload FILE`: preload synthesis — the least scale of the file's preload and an
//! optimal equilibrium preload.

use super::check::{approx, tuple, RouteArg};
use super::{core_err, load_any, Common};
use clap::ValueEnum;
use polybound_core::float_signoff::{float_preload, preload_report_strings};
use polybound_core::{preload_report, Engine, Objective, PreloadOptions};
use polybound_model::report::PreloadReport;
use polybound_model::spatial::AnyGrasp;
use polybound_model::Grasp;
use std::fmt::Write;

#[derive(Clone, Copy, Debug, ValueEnum, Default)]
pub enum ObjectiveArg {
    /// Minimise the largest normal preload max_i f0_n.
    #[default]
    Max,
    /// Minimise the total normal preload Σ_i f0_n.
    Sum,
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
    if a.common.engine.engine() == Engine::Float && a.route == RouteArg::Generic {
        return Err(format!(
            "{}: --route generic is a route of the exact engine: drop --engine float",
            file.display()
        ));
    }
    let g = match load_any(file)? {
        AnyGrasp::Planar(g) => g,
        AnyGrasp::Spatial(g3) => return super::preload3::run(&a, &g3),
    };
    let opts = PreloadOptions {
        engine: a.common.engine.engine(),
        objective: match a.objective {
            ObjectiveArg::Max => Objective::Max,
            ObjectiveArg::Sum => Objective::Sum,
        },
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
        let s = crate::cmd::report_json(r);
        let s = polybound_core::stiffness::annotate_json(s, g);
        crate::cmd::emit(&s);
    } else {
        crate::cmd::emit(&text(g, readable));
        if let Some(l) = polybound_core::stiffness::knowledge_line(g) {
            crate::cmd::emitln(&l);
        }
    }
    Ok(0)
}

fn text(g: &Grasp<polybound_exact::Quadratic>, r: &PreloadReport<String>) -> String {
    let float = r.engine == "float";
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "preload synthesis ({}, in {}), closed friction cones, whole wrench set",
        r.engine, r.field
    );
    if float {
        let _ = writeln!(
            s,
            "  not certified: f64 arithmetic and the f64 simplex; tolerances in docs/signoff.md, \"Float engine\" (use --engine exact for exact values)"
        );
    }
    match (&r.given_preload, &r.min_preload_scale) {
        (None, _) => {
            let _ = writeln!(s, "  the file gives no preload");
        }
        (Some(_), Some(l)) => {
            let _ = writeln!(s, "  least scale of the file's preload: λ = {}", approx(l));
            if let Some(p) = &r.scaled_preload {
                for (i, c) in p.iter().enumerate() {
                    let _ = writeln!(s, "    contact {}: (α_t, α_n) = {}", i + 1, tuple(c));
                }
            }
        }
        (Some(_), None) => {
            let _ = writeln!(
                s,
                "  no multiple λ ≥ 0 of the file's preload keeps every contact in its cone"
            );
        }
    }
    let _ = writeln!(
        s,
        "\nrequirements on an equilibrium preload f0 (from every vertex of P̄, and f0 itself in the cones):"
    );
    for q in &r.requirements {
        let _ = writeln!(
            s,
            "  contact {} (mu = {}): f0_n >= {}, mu*f0_n - f0_t >= {}, mu*f0_n + f0_t >= {}",
            q.contact,
            q.friction,
            approx(&q.normal),
            approx(&q.slip_positive),
            approx(&q.slip_negative)
        );
    }
    let o = &r.optimal;
    let what = if r.objective == "max" {
        "max_i f0_n"
    } else {
        "sum_i f0_n"
    };
    if let (true, Some(p), Some(v)) = (o.feasible, &o.preload, &o.value) {
        let _ = writeln!(
            s,
            "\noptimal equilibrium preload (minimising {what} = {}):",
            approx(v)
        );
        for e in p {
            let _ = writeln!(
                s,
                "  contact {}: (α_t, α_n) = ({}, {}), force {}",
                e.contact,
                approx(&e.tangential),
                approx(&e.normal),
                tuple(&e.force)
            );
        }
        let _ = writeln!(
            s,
            "  it passes `check` {}, on the cones' boundary where it binds: add a margin in practice",
            if float { "--engine float (within its tolerance)" } else { "exactly" }
        );
    } else {
        let _ = writeln!(
            s,
            "\nno optimal preload: {}",
            o.reason.as_deref().unwrap_or("infeasible")
        );
    }
    s
}
