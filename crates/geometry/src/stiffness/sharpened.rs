//! The sharpened bound P̄_S for one wrench: its pieces and vertices from the state
//! enumeration, the per-tope extreme points, and the maximal pieces.

use super::hull::{extreme_points, in_hull, piece_of};
use super::states::{enumerate, state_systems, Candidates};
use super::{Intervals, StiffnessError, MAX_STATE_SYSTEMS};
use crate::basic::basic_solutions;
use crate::bound::{Bound, Piece};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use std::collections::{BTreeMap, BTreeSet};

/// The sharpened bound P̄_S for one wrench, with what it took.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SharpenedBound<F> {
    /// Pieces (distinct maximal proj L_X), vertices and the rest, in the form of
    /// [`crate::bound::bound`]. `interior_quadrants` counts the topes whose sharpened piece
    /// meets the open orthant; `facets` are coordinate facets only (a sharpened piece also
    /// has facets on which a σ_j sits at an end of its interval).
    pub bound: Bound<F>,
    /// Topes X with U ∩ K̄_X nonempty whose sharpened piece is empty.
    pub emptied: Vec<SignVector>,
    /// Sign vectors under which several distinct maximal convex pieces were found and are
    /// reported as the convex hull of their union (never seen with positive lower bounds, for
    /// which it cannot happen; see docs/stiffness.md).
    pub merged: Vec<SignVector>,
    /// Linear systems solved.
    pub systems: u128,
    /// Distinct feasible points found (before the per-tope extreme-point filter).
    pub candidates: usize,
}

/// The sharpened bound P̄_S for the wrench `w`: its pieces (the distinct maximal
/// proj L_X, sorted by sign string), their vertices and coordinate facets, and all vertices.
///
/// # Errors
/// [`StiffnessError::Unbalanced`] if w is outside the range of Ḡ;
/// [`StiffnessError::TooLarge`] past [`MAX_STATE_SYSTEMS`].
pub fn sharpened_bound<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    iv: &Intervals<F>,
) -> Result<SharpenedBound<F>, StiffnessError> {
    sharpened_bound_limited(g, w, iv, MAX_STATE_SYSTEMS)
}

/// [`sharpened_bound`] with another limit on the number of systems.
pub fn sharpened_bound_limited<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    iv: &Intervals<F>,
    limit: u128,
) -> Result<SharpenedBound<F>, StiffnessError> {
    let n = g.dim();
    if iv.len() != n {
        return Err(StiffnessError::Intervals(format!(
            "{} intervals for {n} coordinates",
            iv.len()
        )));
    }
    let rank = g.rank();
    if !g.balances(w) {
        return Err(StiffnessError::Unbalanced { rank });
    }
    let planned = state_systems(iv, rank);
    if planned > limit {
        return Err(StiffnessError::TooLarge {
            systems: planned,
            limit,
        });
    }
    let min_norm_solution = g
        .min_norm_solution(w)
        .ok_or(StiffnessError::Unbalanced { rank })?;
    let all_topes = topes(g);
    let mut cands: Candidates<F> = BTreeMap::new();
    let systems = enumerate(g, iv, w, rank, &mut cands);
    let ys: Vec<&Vec<F>> = cands.keys().collect();
    let signs: Vec<&BTreeSet<SignVector>> = cands.values().collect();
    // Unrestricted pieces, to report the topes the stiffness empties.
    let basic: Vec<SignVector> = basic_solutions(g, w)
        .iter()
        .map(|b| SignVector::of(&b.y))
        .collect();

    let mut per_tope: Vec<(SignVector, Piece<F>)> = Vec::new();
    let mut emptied = Vec::new();
    for x in &all_topes {
        let members: Vec<&Vec<F>> = (0..ys.len())
            .filter(|&i| signs[i].iter().any(|s| s.conforms_to(x)))
            .map(|i| ys[i])
            .collect();
        if members.is_empty() {
            if basic.iter().any(|s| s.conforms_to(x)) {
                emptied.push(x.clone());
            }
            continue;
        }
        let vertices = extreme_points(&members);
        per_tope.push((x.clone(), piece_of(x, vertices)));
    }
    let interior_quadrants = per_tope.iter().filter(|(_, p)| !p.signs.has_zero()).count();

    // Distinct sets (a polytope is its vertex set), then the maximal ones.
    let mut distinct: BTreeMap<Vec<Vec<F>>, (SignVector, Piece<F>)> = BTreeMap::new();
    for (x, p) in per_tope {
        distinct.entry(p.vertices.clone()).or_insert((x, p));
    }
    let list: Vec<(SignVector, Piece<F>)> = distinct.into_values().collect();
    let contained = |a: &Piece<F>, b: &Piece<F>| {
        a.signs.conforms_to(&b.signs) && a.vertices.iter().all(|v| in_hull(v, &b.vertices))
    };
    let maximal: Vec<(SignVector, Piece<F>)> = (0..list.len())
        .filter(|&i| !(0..list.len()).any(|o| o != i && contained(&list[i].1, &list[o].1)))
        .map(|i| list[i].clone())
        .collect();

    // One piece per relative-interior sign vector.
    let mut by_signs: BTreeMap<String, Vec<(SignVector, Piece<F>)>> = BTreeMap::new();
    for (x, p) in maximal {
        by_signs
            .entry(p.signs.to_string())
            .or_default()
            .push((x, p));
    }
    let mut merged = Vec::new();
    let mut pieces = Vec::new();
    for (_, group) in by_signs {
        if group.len() == 1 {
            pieces.push(group.into_iter().next().expect("one").1);
            continue;
        }
        let all: BTreeSet<Vec<F>> = group
            .iter()
            .flat_map(|(_, p)| p.vertices.iter().cloned())
            .collect();
        let refs: Vec<&Vec<F>> = all.iter().collect();
        let vertices = extreme_points(&refs);
        let p = piece_of(&group[0].0, vertices);
        merged.push(p.signs.clone());
        pieces.push(p);
    }
    let vertices: Vec<Vec<F>> = pieces
        .iter()
        .flat_map(|p| p.vertices.iter().cloned())
        .collect::<BTreeSet<_>>()
        .into_iter()
        .collect();
    Ok(SharpenedBound {
        bound: Bound {
            rank,
            kernel_dimension: n - rank,
            topes: all_topes,
            interior_quadrants,
            pieces,
            vertices,
            min_norm_solution,
        },
        emptied,
        merged,
        systems,
        candidates: ys.len(),
    })
}
