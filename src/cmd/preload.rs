//! `polybound preload FILE`: preload synthesis — the least scale of the file's preload and an
//! optimal equilibrium preload.

use super::check::{approx, tuple};
use super::{core_err, load, Common};
use clap::ValueEnum;
use polybound_core::{preload_report, Objective, PreloadOptions, PreloadOutput};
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
}

pub fn run(a: PreloadArgs) -> Result<u8, String> {
    let file = &a.common.file;
    let g = load(file)?;
    let opts = PreloadOptions {
        engine: a.common.engine.engine(),
        objective: match a.objective {
            ObjectiveArg::Max => Objective::Max,
            ObjectiveArg::Sum => Objective::Sum,
        },
    };
    let out = preload_report(&g, &opts).map_err(core_err(file))?;
    if out.optimal_passes == Some(false) {
        return Err(format!(
            "{}: internal: the synthesised preload fails the sign-off; please report this file",
            file.display()
        ));
    }
    if a.common.json {
        let mut s = serde_json::to_string_pretty(&out.report).expect("reports serialize");
        s.push('\n');
        crate::cmd::emit(&s);
    } else {
        crate::cmd::emit(&text(&g, &out));
    }
    Ok(0)
}

fn text(g: &Grasp<polybound_exact::Quadratic>, out: &PreloadOutput) -> String {
    let r = &out.report;
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "preload synthesis (exact, in {}), closed friction cones, whole wrench set",
        r.field
    );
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
            "  it passes `check` exactly, on the cones' boundary where it binds: add a margin in practice"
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
