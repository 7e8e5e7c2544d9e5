//! Topes of the central plane arrangement {q ∈ R³ : ĝ_j · q = 0} (docs/math.md fact 1),
//! enumerated without a 2^(2k) search.
//!
//! Every full-dimensional cell has a ray U on the line of two non-parallel planes i, j;
//! next to U it has a 2-face in some plane l through U, leaving U along e ⊥ U in that
//! plane; and it lies on one side f = ±U × e of plane l. The cell therefore contains
//! U + δe + δ²f for small δ > 0, whose sign vector is the lexicographic sign of
//! (ĝ_c·U, ĝ_c·e, ĝ_c·f). Running over all pairs {i, j}, l ∈ {i, j} and all signs of
//! U, e, f visits every (U, plane through U) combination, so every cell, and every
//! candidate is a real cell because U, e, f span R³ (no column is ⊥ to all three).
//! Repeated, parallel and concurrent planes need no special case.
//!
//! The loops are redundant by a factor of 4 in exact arithmetic (each wedge around U is
//! counter-clockwise of exactly one of its two boundary rays, so l = i alone, or one
//! sign of f alone, already visits every cell); they are kept as the contract states
//! them, because the extra candidates cost little and make the float version more
//! forgiving near tolerance ties.

use crate::vec3::{cross, dot, norm, scale, unit, V3};
use std::collections::BTreeSet;

/// Sign character of a value already judged nonzero.
fn sign_char(x: f64) -> char {
    if x > 0.0 {
        '+'
    } else {
        '-'
    }
}

/// Lexicographic sign vector at U + δe + δ²f for an orthonormal frame (U, e, f) and unit
/// columns: the sign of the first of ĝ_c·U, ĝ_c·e, ĝ_c·f with |·| > ε. For a unit
/// column at least one |component| ≥ 1/√3 > ε, so the fallback is never reached in
/// practice; it keeps the function total. O(columns).
fn lexicographic_signs(cols: &[V3], frame: [V3; 3], eps: f64) -> String {
    cols.iter()
        .map(|&g| sign_at(g, &frame, eps) as char)
        .collect()
}

/// The sign (`+` or `-`) of unit column g at U + δe + δ²f.
fn sign_at(g: V3, frame: &[V3; 3], eps: f64) -> u8 {
    let components = frame.map(|x| dot(g, x));
    let decided = components.iter().find(|d| d.abs() > eps);
    let fallback = components.iter().max_by(|a, b| a.abs().total_cmp(&b.abs()));
    sign_char(*decided.or(fallback).unwrap_or(&1.0)) as u8
}

/// The first tope of [`enumerate_topes`]'s sorted list that `y` conforms to (y_j > 0 needs
/// `+`, y_j < 0 needs `-`), without writing the list out: the same candidates, each
/// rejected on the support of y first (|support| signs) and then compared with the best so
/// far sign by sign, stopping at the first difference. O(k²) candidates, O(|support|)
/// each plus the length of the common prefix with the best: the whole list (O(k³) signs
/// and a set of O(k²) strings) is never built.
pub(crate) fn first_conforming_tope(cols: &[V3], eps: f64, y: &[f64]) -> Option<String> {
    let n = cols.len();
    let support: Vec<(usize, u8)> = y
        .iter()
        .enumerate()
        .filter(|(_, v)| **v != 0.0)
        .map(|(j, v)| (j, if *v > 0.0 { b'+' } else { b'-' }))
        .collect();
    let mut best: Option<Vec<u8>> = None;
    let mut consider = |frame: [V3; 3]| {
        if support
            .iter()
            .any(|&(j, want)| sign_at(cols[j], &frame, eps) != want)
        {
            return;
        }
        match &mut best {
            None => best = Some(cols.iter().map(|&g| sign_at(g, &frame, eps)).collect()),
            Some(b) => {
                for c in 0..n {
                    let s = sign_at(cols[c], &frame, eps);
                    if s != b[c] {
                        if s < b[c] {
                            b[c] = s;
                            for d in c + 1..n {
                                b[d] = sign_at(cols[d], &frame, eps);
                            }
                        }
                        return;
                    }
                }
            }
        }
    };
    candidate_frames(cols, eps, &mut consider);
    best.map(|b| String::from_utf8(b).expect("signs are ASCII"))
}

/// All topes over `+-`, sorted and distinct, for unit columns. O(n² pairs × 16
/// candidates × n columns) = O(k³).
pub(crate) fn enumerate_topes(cols: &[V3], eps: f64) -> Vec<String> {
    let mut topes = BTreeSet::new();
    candidate_frames(cols, eps, |frame| {
        topes.insert(lexicographic_signs(cols, frame, eps));
    });
    topes.into_iter().collect()
}

/// Every candidate frame (U, e, f) of the module doc: per pair {i, j} of non-parallel
/// planes, both signs of U, l ∈ {i, j}, both signs of e and of f. O(n²) frames.
fn candidate_frames(cols: &[V3], eps: f64, mut visit: impl FnMut([V3; 3])) {
    let n = cols.len();
    for i in 0..n {
        for j in i + 1..n {
            let u = cross(cols[i], cols[j]);
            // Parallel planes meet in no line: no ray from this pair.
            if norm(u) <= eps {
                continue;
            }
            let Some(u) = unit(u) else { continue };
            for su in [1.0, -1.0] {
                let ray = scale(u, su);
                for l in [i, j] {
                    let Some(edge) = unit(cross(ray, cols[l])) else {
                        continue;
                    };
                    for se in [1.0, -1.0] {
                        let e = scale(edge, se);
                        let side = cross(ray, e);
                        for sf in [1.0, -1.0] {
                            visit([ray, e, scale(side, sf)]);
                        }
                    }
                }
            }
        }
    }
}
