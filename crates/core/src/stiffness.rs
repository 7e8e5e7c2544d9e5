//! The file's stiffness knowledge (`stiffness` of docs/format.md, "Input file", or the
//! shorthand `stiffness_ratio`) in the engine's α coordinates, and how reports say which
//! knowledge they used.
//!
//! Physical stiffness s is force per unit displacement along the *unit* tangent or normal;
//! with the normal n_i as given, the α coordinates see s/|n_i|² (|t_i| = |n_i|), exact.
//!
//! `"stiffness_ratio": R` means: every one of the 2k physical stiffnesses (tangential and
//! normal, all contacts) is within a factor R of every other, max σ ≤ R·min σ. Since eq. (25)
//! does not see Σ's overall scale, that set of Σ gives exactly the responses of the box
//! s_j ∈ [1, R] (divide Σ by its least entry), which is how it is encoded: α intervals
//! [1/|n_i|², R/|n_i|²] per coordinate. R = 1 is a single Σ up to scale.

use crate::CoreError;
use polybound_exact::{OrderedField, Quadratic};
use polybound_geometry::stiffness::Intervals;
use polybound_model::summary::{StiffnessKnowledge, WithStiffness};
use polybound_model::Grasp;

/// True when the file says something about the stiffness.
pub fn is_known<F>(g: &Grasp<F>) -> bool {
    g.stiffness.is_some() || g.stiffness_ratio.is_some()
}

/// The file's knowledge as α intervals per coordinate (t1, n1, t2, n2, …); `None` when the
/// file says nothing (the unrestricted bound).
pub fn intervals<F: OrderedField>(g: &Grasp<F>) -> Option<Intervals<F>> {
    let scale: Vec<F> = g
        .contacts
        .iter()
        .flat_map(|c| {
            let s = F::one() / &c.normal_norm2();
            [s.clone(), s]
        })
        .collect();
    if let Some(r) = &g.stiffness_ratio {
        return Some(Intervals::ratio(&scale, r));
    }
    let list = g.stiffness.as_ref()?;
    let mut lo = Vec::with_capacity(scale.len());
    let mut hi = Vec::with_capacity(scale.len());
    for (i, s) in list.iter().enumerate() {
        for (j, (a, b)) in [(2 * i, &s.tangential), (2 * i + 1, &s.normal)] {
            lo.push(a.clone() * &scale[j]);
            hi.push(b.clone().map(|h| h * &scale[j]));
        }
    }
    Some(Intervals { lo, hi })
}

/// What a report says about the stiffness it used (`None`: the file says nothing and the
/// report is the unrestricted one, without this field).
pub fn knowledge(g: &Grasp<Quadratic>) -> Option<StiffnessKnowledge> {
    let iv = intervals(g)?;
    let alpha_intervals = (0..iv.len())
        .map(|j| {
            [
                iv.lo[j].exact_string(),
                iv.hi[j]
                    .as_ref()
                    .map_or("inf".to_string(), |h| h.exact_string()),
            ]
        })
        .collect();
    let (kind, meaning) = match &g.stiffness_ratio {
        Some(r) => (
            "ratio",
            format!(
                "every contact stiffness (tangential and normal) within a factor {} of every other; encoded as physical intervals [1, {}] (the scale of the stiffness cancels)",
                r.exact_string(),
                r.exact_string()
            ),
        ),
        None if iv.is_unrestricted() => (
            "intervals",
            "every interval is [0, inf]: the unrestricted bound".to_string(),
        ),
        None => ("intervals", "per-contact stiffness intervals".to_string()),
    };
    Some(StiffnessKnowledge {
        kind: kind.to_string(),
        meaning,
        alpha_intervals,
        ratio: g.stiffness_ratio.as_ref().map(|r| r.exact_string()),
    })
}

/// A report with the file's `stiffness_knowledge` (none when the file says nothing about the
/// stiffness: the report's JSON is then unchanged).
pub fn with_knowledge<R>(report: R, g: &Grasp<Quadratic>) -> WithStiffness<R> {
    WithStiffness {
        report,
        stiffness_knowledge: knowledge(g),
    }
}

/// One line for readable reports, or `None`.
pub fn knowledge_line(g: &Grasp<Quadratic>) -> Option<String> {
    match (&g.stiffness_ratio, &g.stiffness) {
        (Some(r), _) => Some(format!(
            "stiffness knowledge: every stiffness within a factor {r} of every other (Corollary 3.2: the sharpened bound)"
        )),
        (None, Some(_)) => Some(
            "stiffness knowledge: the file's per-contact intervals (Corollary 3.2: the sharpened bound)"
                .to_string(),
        ),
        _ => None,
    }
}

/// The float mirror has no sharpened bound: refuse rather than ignore the knowledge.
pub fn refuse_float(g: &Grasp<Quadratic>, command: &str) -> Result<(), CoreError> {
    if !is_known(g) {
        return Ok(());
    }
    let field = if g.stiffness_ratio.is_some() {
        "stiffness_ratio"
    } else {
        "stiffness"
    };
    Err(CoreError::at(
        field,
        format!("`{command} --engine float` cannot honour stiffness knowledge (the float mirror computes the unrestricted bound only, and ignoring the knowledge would be a wrong answer): use --engine exact"),
    ))
}

/// The core error of a [`polybound_geometry::stiffness::StiffnessError`].
pub fn error(g: &Grasp<Quadratic>, e: &polybound_geometry::stiffness::StiffnessError) -> CoreError {
    use polybound_geometry::stiffness::StiffnessError as E;
    let field = if g.stiffness_ratio.is_some() {
        "stiffness_ratio"
    } else {
        "stiffness"
    };
    match e {
        E::Unbalanced { .. } => CoreError::at("wrench", e.to_string()),
        _ => CoreError::at(field, e.to_string()),
    }
}
