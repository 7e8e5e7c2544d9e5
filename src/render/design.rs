//! The readable `design` report: the search, the best layout with its optimal preload, the
//! ranking, or why no layout passes.

use super::check::{approx, tuple};
use polybound_model::summary::DesignReport;
use std::fmt::Write;

fn layout(chosen: &[usize], labels: &[String]) -> String {
    let parts: Vec<String> = chosen
        .iter()
        .zip(labels)
        .map(|(i, l)| {
            if *l == format!("#{i}") {
                l.clone()
            } else {
                format!("{l} (#{i})")
            }
        })
        .collect();
    format!("{{{}}}", parts.join(", "))
}

pub fn text(r: &DesignReport) -> String {
    let mut s = String::new();
    if let Some(n) = &r.name {
        let _ = writeln!(s, "{n}");
    }
    let what = match r.minimises.as_str() {
        "max" => "the largest normal preload",
        _ => "the total normal preload",
    };
    let _ = writeln!(
        s,
        "layout design ({}, in {}), {} candidates, {} layouts, minimising {what}",
        r.engine, r.field, r.candidates, r.layouts_total
    );
    let st = &r.statistics;
    if r.optimal {
        let _ = writeln!(
            s,
            "  exhaustive: {} layouts bounded, {} evaluated exactly, {} pruned by the proven lower bound ({:.2} s on {} threads)",
            st.layouts_bounded, r.layouts_evaluated, st.pruned, st.seconds, st.threads
        );
    } else {
        let _ = writeln!(
            s,
            "  heuristic (not exhaustive): {} layouts evaluated exactly; the best found is a proven upper bound on the optimum ({:.2} s on {} threads)",
            r.layouts_evaluated, st.seconds, st.threads
        );
    }
    match (&r.chosen, &r.labels, &r.objective) {
        (Some(c), Some(l), Some(v)) => {
            let _ = writeln!(s);
            let _ = writeln!(
                s,
                "best layout{}: {}, objective {}",
                if r.optimal { " (optimal)" } else { "" },
                layout(c, l),
                approx(v)
            );
            for p in r.preload.iter().flatten() {
                let t = match p.tangential.as_slice() {
                    [one] => one.clone(),
                    many => tuple(many),
                };
                let _ = writeln!(
                    s,
                    "  contact {} = candidate {} ({}): α_t = {}, α_n = {}, force {}",
                    p.contact,
                    p.candidate,
                    p.label,
                    t,
                    approx(&p.normal),
                    tuple(&p.force)
                );
            }
            let _ = writeln!(s);
            let _ = writeln!(s, "ranking:");
            for (i, t) in r.top.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "  {:>3}. {}  {}",
                    i + 1,
                    layout(&t.chosen, &t.labels),
                    approx(&t.objective)
                );
            }
        }
        _ => {
            let _ = writeln!(s);
            let _ = writeln!(s, "no layout passes: no equilibrium preload keeps every contact in its cone for the whole wrench set");
            for f in &r.failures {
                let _ = writeln!(s, "  {}: {}", layout(&f.chosen, &f.labels), f.reason);
            }
        }
    }
    s
}
