//! The readable `preload` report, planar and three-dimensional.

use super::check::{approx, tuple};
use polybound_core::spatial_preload::Preload3Report;
use polybound_exact::Quadratic;
use polybound_model::report::PreloadReport;
use polybound_model::spatial::Grasp3;
use polybound_model::Grasp;
use std::fmt::Write;

/// The readable report of a planar file.
pub fn text(g: &Grasp<polybound_exact::Quadratic>, r: &PreloadReport<String>) -> String {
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

/// The readable report of a three-dimensional file.
pub fn text3(g: &Grasp3<Quadratic>, r: &Preload3Report) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "preload synthesis (exact, in {}), three-dimensional grasp, closed friction cones, whole wrench set",
        r.field
    );
    if r.conservative {
        let sides = r
            .synthesis_cones
            .iter()
            .find_map(|c| c.strip_prefix("pyramid "))
            .unwrap_or("8");
        let _ = writeln!(
            s,
            "  circular cones replaced by their inscribed {sides}-sided pyramids (docs/spatial.md): \
             the results pass the circular cones but are conservative there"
        );
    }
    match (&r.given_preload, &r.min_preload_scale) {
        (None, _) => {
            let _ = writeln!(s, "  the file gives no preload");
        }
        (Some(_), Some(l)) => {
            let _ = writeln!(
                s,
                "  least scale of the file's preload{}: λ = {}",
                if r.min_preload_scale_from.as_deref() == Some("synthesis") {
                    " (over the synthesis pyramids: an upper bound)"
                } else {
                    " (as `check` computes it)"
                },
                approx(l)
            );
            if let Some(p) = &r.scaled_preload {
                for (i, c) in p.iter().enumerate() {
                    let _ = writeln!(s, "    contact {}: (α_u, α_v, α_n) = {}", i + 1, tuple(c));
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
        let mu = q
            .friction
            .as_ref()
            .map_or(String::new(), |m| format!(", mu = {m}"));
        let faces = if q.faces.is_empty() {
            String::new()
        } else {
            format!(
                ", faces 1..{} >= ({})",
                q.faces.len(),
                q.faces
                    .iter()
                    .map(|x| approx(x))
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        };
        let _ = writeln!(
            s,
            "  contact {} ({}{mu}): f0_n >= {}{faces}",
            q.contact,
            q.cone,
            approx(&q.normal)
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
            "\noptimal equilibrium preload (minimising {what} = {}{}):",
            approx(v),
            if r.conservative {
                ", over the pyramids"
            } else {
                ""
            }
        );
        for e in p {
            let _ = writeln!(
                s,
                "  contact {}: (α_u, α_v, α_n) = ({}, {}, {}), force {}",
                e.contact,
                approx(&e.tangential[0]),
                approx(&e.tangential[1]),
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
