//! The readable `response` report.

use polybound_exact::Quadratic;
use polybound_model::summary::ResponseReport;
use polybound_model::Grasp;
use std::fmt::Write;

/// The readable `response` report.
pub fn text(g: &Grasp<Quadratic>, r: &ResponseReport) -> String {
    let mut s = String::new();
    if let Some(n) = &g.name {
        let _ = writeln!(s, "{n}");
    }
    let _ = writeln!(
        s,
        "response to a known stiffness (eq. 25, exact, in {}), wrench ({})",
        r.field,
        r.wrench.join(", ")
    );
    if r.wrench_choice != "the file's wrench" {
        let _ = writeln!(s, "  computed for {}", r.wrench_choice);
    }
    let _ = writeln!(
        s,
        "  stiffness ({}), physical: {}",
        r.sigma_source,
        r.sigma.join(" ")
    );
    let _ = writeln!(
        s,
        "  in α coordinates (σ/|n|²):  {}",
        r.sigma_alpha.join(" ")
    );
    let _ = writeln!(s, "  motion q̇ (Ḡ Σ Ḡᵀ q̇ = w): ({})", r.motion.join(", "));
    let _ = writeln!(s, "\nforce change y = −Σ Ḡᵀ q̇:");
    for (j, label) in r.coordinates.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {label:>4}  {}  (≈ {})",
            r.force_change[j], r.force_change_decimal[j]
        );
    }
    let _ = writeln!(s, "  signs {}", r.signs);
    let _ = writeln!(
        s,
        "\nin the bound P̄ (exact LP, independent of eq. 25): {}",
        match &r.tope {
            Some(t) => format!("yes, in the piece of tope {t}"),
            None => "NO — please report this file".to_string(),
        }
    );
    if let (Some(inside), Some(sharp)) = (r.sigma_within_stiffness, r.in_sharpened_bound) {
        let _ = writeln!(
            s,
            "the stiffness is {} the file's stiffness knowledge; y is {} the sharpened bound P̄_S",
            if inside { "inside" } else { "outside" },
            if sharp { "in" } else { "not in" }
        );
    }
    if let Some(f) = &r.contact_forces {
        let _ = writeln!(s, "\npreload + y per contact (α_t, α_n):");
        for (i, c) in f.iter().enumerate() {
            let _ = writeln!(s, "  contact {}: ({})", i + 1, c.join(", "));
        }
    }
    s
}
