//! One 3-D case through both engines: the exact side ([`super::exact`]) against
//! `polybound_core::spatial_float`, compared into a [`CaseReport3`].

use super::cases::Case3;
use super::exact::{check_scale, exact_side, PieceKey};
use super::NEAR_BOUNDARY;
use crate::matching::match_vertices;
use crate::Verdict;
use polybound_core::spatial_float::{float_bound3, float_check3};
use polybound_exact::Rational;
use serde::Serialize;
use std::time::Instant;

/// Everything the harness says about one 3-D case.
#[derive(Clone, Debug, Serialize)]
pub struct CaseReport3 {
    pub id: String,
    pub family: &'static str,
    pub contacts: usize,
    pub field: String,
    pub expected_to_agree: bool,
    pub verdict: Verdict,
    /// The sign-off verdicts differ (or could) but the exact margin is within
    /// [`NEAR_BOUNDARY`] of 0.
    pub near_boundary: bool,
    pub differences: Vec<String>,
    pub rank: Option<(usize, usize)>,
    /// (exact, float) tope counts.
    pub topes: Option<(usize, usize)>,
    /// (exact, float) maximal piece counts at the first wrench vertex.
    pub pieces: Option<(usize, usize)>,
    /// (exact, float) vertex counts, summed over the wrench vertices.
    pub vertices: Option<(usize, usize)>,
    /// (exact, float) basic-solution counts (informative: float rejects ill-conditioned
    /// bases the exact engine keeps).
    pub bases: Option<(usize, usize)>,
    /// (exact, float) verdicts, `true` = pass.
    pub check: Option<(bool, bool)>,
    pub exact_margin: Option<f64>,
    pub worst_error: Option<f64>,
    pub exact_seconds: f64,
    pub float_seconds: f64,
}

/// Options of the 3-D comparison.
#[derive(Clone, Copy, Debug)]
pub struct Options3 {
    /// Largest accepted relative vertex (and extreme) error.
    pub vertex_tolerance: f64,
}

impl Default for Options3 {
    fn default() -> Self {
        Options3 {
            vertex_tolerance: 1e-6,
        }
    }
}

fn rel_close(a: f64, b: f64, scale: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(scale).max(f64::MIN_POSITIVE)
}

/// Runs both engines on one case and compares (the `spatial` module doc).
pub fn run_case3(case: &Case3, opts: &Options3) -> CaseReport3 {
    let g = &case.grasp;
    let t = Instant::now();
    let exact = match g.radicand {
        None => g
            .convert::<Rational>()
            .map(|r| exact_side(&r, case.compare_topes)),
        Some(_) => Some(exact_side(g, case.compare_topes)),
    };
    let exact_seconds = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let fb = float_bound3(g);
    let has_mu = g.friction.is_some()
        || g.contacts
            .iter()
            .all(|c| c.frictionless || c.friction.is_some());
    let fc = if has_mu && g.friction_pyramid.is_none() {
        Some(float_check3(g))
    } else {
        None
    };
    let float_seconds = t.elapsed().as_secs_f64();
    let mut differences = Vec::new();
    let mut report = CaseReport3 {
        id: case.id.clone(),
        family: case.family.name(),
        contacts: g.contacts.len(),
        field: g.field_name(),
        expected_to_agree: case.expected_to_agree(),
        verdict: Verdict::Agree,
        near_boundary: false,
        differences: Vec::new(),
        rank: None,
        topes: None,
        pieces: None,
        vertices: None,
        bases: None,
        check: None,
        exact_margin: None,
        worst_error: None,
        exact_seconds,
        float_seconds,
    };
    let Some(e) = exact else {
        report
            .differences
            .push("the data are not in the file's field".into());
        report.verdict = Verdict::Disagree;
        return report;
    };
    let all_balanced = e.vertices.iter().all(|v| v.is_ok());
    match &fb {
        Err(err) => {
            if all_balanced {
                differences.push(format!("float refuses, exact computes: {err}"));
            }
        }
        Ok(f) => {
            if !all_balanced {
                differences.push("exact refuses (unbalanced), float computes a bound".into());
            }
            let frank = f.bounds.first().map_or(0, |b| b.rank);
            report.rank = Some((e.rank, frank));
            if e.rank != frank {
                differences.push(format!("rank: exact {}, float {frank}", e.rank));
            }
            let ft = f
                .bounds
                .first()
                .map(|b| b.topes.clone())
                .unwrap_or_default();
            let mut et = e.topes.clone();
            et.sort();
            if case.compare_topes {
                report.topes = Some((e.topes.len(), ft.len()));
            }
            if case.compare_topes && et != ft {
                let missing = et.iter().filter(|s| ft.binary_search(s).is_err()).count();
                let extra = ft.iter().filter(|s| et.binary_search(s).is_err()).count();
                differences.push(format!(
                    "topes: exact {}, float {} (float misses {missing}, adds {extra})",
                    et.len(),
                    ft.len()
                ));
            }
            if let (Some((eq, ep)), Some(b)) = (&e.pieces, f.bounds.first()) {
                let mut fp: Vec<PieceKey> = b
                    .pieces
                    .iter()
                    .map(|p| {
                        (
                            p.signs.clone(),
                            p.dimension,
                            p.facets.clone(),
                            p.vertices.len(),
                        )
                    })
                    .collect();
                fp.sort();
                report.pieces = Some((ep.len(), fp.len()));
                if *eq != b.interior_quadrants {
                    differences.push(format!(
                        "interior quadrants: exact {eq}, float {}",
                        b.interior_quadrants
                    ));
                }
                if *ep != fp {
                    let first = ep
                        .iter()
                        .zip(&fp)
                        .find(|(a, b)| a != b)
                        .map_or(String::new(), |(a, b)| {
                            format!(": first exact {a:?}, float {b:?}")
                        });
                    differences.push(format!(
                        "pieces: exact {}, float {}{first}",
                        ep.len(),
                        fp.len()
                    ));
                }
            }
            let (mut ne, mut nf, mut worst) = (0, 0, 0.0_f64);
            for (r, (ev, fbr)) in e.vertices.iter().zip(&f.bounds).enumerate() {
                let Ok(ev) = ev else { continue };
                ne += ev.len();
                nf += fbr.vertices.len();
                match match_vertices(ev, &fbr.vertices) {
                    Some(m) => {
                        worst = worst.max(m.worst);
                        if m.worst > opts.vertex_tolerance {
                            differences.push(format!(
                                "wrench vertex {}: worst relative vertex error {:.1e}",
                                r + 1,
                                m.worst
                            ));
                        }
                    }
                    None => differences.push(format!(
                        "wrench vertex {}: exact {} vertices, float {}",
                        r + 1,
                        ev.len(),
                        fbr.vertices.len()
                    )),
                }
            }
            report.vertices = Some((ne, nf));
            report.worst_error = Some(worst);
            report.bases = Some((
                e.bases.iter().sum(),
                f.bounds.iter().map(|b| b.basic_solutions.len()).sum(),
            ));
        }
    }
    if let (Some(ec), Some(Ok(fc))) = (&e.check, &fc) {
        let fpass = fc.signoff().pass;
        report.check = Some((ec.pass, fpass));
        report.exact_margin = Some(ec.margin);
        let near = ec.margin.abs() <= NEAR_BOUNDARY;
        report.near_boundary = near;
        if ec.pass != fpass && !near {
            differences.push(format!(
                "verdict: exact {}, float {} (exact margin {:.1e})",
                if ec.pass { "pass" } else { "fail" },
                if fpass { "pass" } else { "fail" },
                ec.margin
            ));
        }
        let scale_n = ec.min_normal.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        for (i, x) in fc.signoff().extremes.iter().enumerate() {
            if !rel_close(
                ec.min_normal[i],
                x.min_normal,
                scale_n,
                opts.vertex_tolerance,
            ) {
                differences.push(format!(
                    "contact {}: least normal change exact {:e}, float {:e}",
                    i + 1,
                    ec.min_normal[i],
                    x.min_normal
                ));
            }
            let c = &fc.setup.grasp.contacts[i];
            let nn: f64 = c.normal.iter().map(|v| v * v).sum();
            let ft = x.max_tangential_sq / nn;
            let scale_t = ec
                .max_tangential_sq_over_n2
                .iter()
                .fold(0.0_f64, |m, x| m.max(*x));
            if !rel_close(
                ec.max_tangential_sq_over_n2[i],
                ft,
                scale_t,
                2.0 * opts.vertex_tolerance,
            ) {
                differences.push(format!(
                    "contact {}: largest squared tangential change exact {:e}, float {:e}",
                    i + 1,
                    ec.max_tangential_sq_over_n2[i],
                    ft
                ));
            }
        }
        if let Some(s) = &fc.signoff().preload_scale {
            if let Some(d) = check_scale(g, s.least) {
                differences.push(d);
            }
        }
    } else if let (Some(_), Some(Err(err))) = (&e.check, &fc) {
        if all_balanced {
            differences.push(format!("float refuses the sign-off: {err}"));
        }
    }
    report.verdict = if differences.is_empty() {
        Verdict::Agree
    } else {
        Verdict::Disagree
    };
    report.differences = differences;
    report
}

/// Runs every case.
pub fn run_all3(cases: &[Case3], opts: &Options3) -> Vec<CaseReport3> {
    cases.iter().map(|c| run_case3(c, opts)).collect()
}
