//! `response`: the unique force change y = −ΣḠᵀq̇ for a known diagonal stiffness Σ
//! (eq. 25), exact, and whether it lies in P̄ — decided by an exact LP over the lifted pieces,
//! not by eq. 25 itself (docs/stiffness.md).

use crate::bound::chosen_wrenches;
use crate::strings;
use crate::{grasp_matrix, CoreError};
use polybound_exact::{approx_decimal, OrderedField, Quadratic, Rational};
use polybound_geometry::stiffness::{response_with_motion, Intervals, LiftedPieces};
use polybound_geometry::SignVector;
use polybound_model::summary::ResponseReport;
use polybound_model::{coordinate_labels, Grasp};

/// The file's stiffness when it pins every value (up to the scale that cancels).
pub fn file_sigma(g: &Grasp<Quadratic>) -> Result<Vec<Quadratic>, CoreError> {
    if let Some(r) = &g.stiffness_ratio {
        if *r == Quadratic::one() {
            return Ok(vec![Quadratic::one(); 2 * g.contacts.len()]);
        }
        return Err(CoreError::at("stiffness_ratio", format!("a ratio of {r} leaves a range of stiffnesses, not one: give --sigma (or use `bound`/`check` for the whole range)")));
    }
    let Some(list) = &g.stiffness else {
        return Err(CoreError::at("stiffness", "no stiffness is known: give --sigma S1,…,S2k, or `stiffness` with single values [s, s] in the file"));
    };
    let mut out = Vec::new();
    for (i, s) in list.iter().enumerate() {
        for (key, (lo, hi)) in [("tangential", &s.tangential), ("normal", &s.normal)] {
            match hi {
                Some(h) if h == lo && lo.is_positive() => out.push(lo.clone()),
                _ => {
                    return Err(CoreError::at("stiffness", format!(
                        "stiffness[{i}].{key} is an interval, not one value: give --sigma (or single values [s, s])"
                    )));
                }
            }
        }
    }
    Ok(out)
}

/// The eq.-(25) response to the physical stiffness `sigma_phys` (2k values, coordinate
/// order) for the wrench `wrench_vertex` chooses, checked against P̄ (and against the
/// sharpened bound when the file gives stiffness knowledge) by exact LPs. `source` says where
/// Σ came from, for the report.
pub fn response_report(
    g: &Grasp<Quadratic>,
    sigma_phys: &[Quadratic],
    wrench_vertex: Option<usize>,
    source: &str,
) -> Result<ResponseReport, CoreError> {
    let (ws, choice) = chosen_wrenches(g, wrench_vertex, false)?;
    match g.radicand {
        None => compute::<Rational>(g, sigma_phys, &ws[0], choice, source),
        Some(_) => compute::<Quadratic>(g, sigma_phys, &ws[0], choice, source),
    }
}

fn compute<F: OrderedField>(
    g: &Grasp<Quadratic>,
    sigma_phys: &[Quadratic],
    w: &[Quadratic; 3],
    choice: String,
    source: &str,
) -> Result<ResponseReport, CoreError> {
    let internal = || CoreError::at("", "internal: value outside the file's field");
    let gf: Grasp<F> = g.convert().ok_or_else(internal)?;
    let to_f = |q: &Quadratic| F::from_quadratic(q).ok_or_else(internal);
    let wf: [F; 3] = [to_f(&w[0])?, to_f(&w[1])?, to_f(&w[2])?];
    let gm = grasp_matrix(&gf);
    let sigma: Vec<F> = sigma_phys
        .iter()
        .enumerate()
        .map(|(j, s)| Ok(to_f(s)? / &gf.contacts[j / 2].normal_norm2()))
        .collect::<Result<_, CoreError>>()?;
    let (y, q) = response_with_motion(&gm, &sigma, &wf).ok_or_else(|| {
        CoreError::at("wrench", format!("the contacts cannot balance the wrench: the grasp matrix has rank {} and the wrench is outside its range", gm.rank()))
    })?;
    let lp_error = |e: polybound_geometry::stiffness::StiffnessError| {
        CoreError::at("stiffness", e.to_string())
    };
    let unrestricted = LiftedPieces::new(
        &gm,
        &Intervals::unrestricted(gm.dim()),
        std::slice::from_ref(&wf),
    )
    .map_err(lp_error)?;
    let held = unrestricted.contains(&y);
    let (within, sharpened) = match crate::stiffness::intervals(&gf) {
        None => (None, None),
        Some(iv) => {
            let lp = LiftedPieces::new(&gm, &iv, std::slice::from_ref(&wf)).map_err(lp_error)?;
            // Σ inside the intervals up to the scale that cancels: for a ratio bound the
            // encoded box is [s_j, R·s_j]; test the ratio directly.
            let inside = match &gf.stiffness_ratio {
                Some(r) => {
                    let min = sigma_phys
                        .iter()
                        .min()
                        .cloned()
                        .unwrap_or_else(Quadratic::one);
                    let max = sigma_phys
                        .iter()
                        .max()
                        .cloned()
                        .unwrap_or_else(Quadratic::one);
                    max <= min * &r.to_quadratic()
                }
                None => iv.contains(&sigma),
            };
            (Some(inside), Some(lp.contains(&y).is_some()))
        }
    };
    let k = gf.contacts.len();
    let contact_forces = gf.preload.as_ref().map(|p| {
        (0..k)
            .flat_map(|i| [p[i][0].clone() + &y[2 * i], p[i][1].clone() + &y[2 * i + 1]])
            .collect::<Vec<F>>()
            .chunks(2)
            .map(strings)
            .collect()
    });
    Ok(ResponseReport {
        contacts: k,
        field: g.field_name(),
        coordinates: coordinate_labels(k),
        wrench: strings(&wf),
        wrench_choice: choice,
        sigma_source: source.to_string(),
        sigma: sigma_phys.iter().map(|s| s.exact_string()).collect(),
        sigma_alpha: strings(&sigma),
        motion: strings(&q),
        force_change_decimal: y.iter().map(|x| approx_decimal(x, 6)).collect(),
        signs: SignVector::of(&y).to_string(),
        in_bound: held.is_some(),
        tope: held.map(|p| p.tope.to_string()),
        force_change: strings(&y),
        sigma_within_stiffness: within,
        in_sharpened_bound: sharpened,
        contact_forces,
    })
}
