//! P̄ without per-piece vertex lists, for reports too large to hold.
//!
//! [`crate::bound`] gives every piece its own copy of its vertices: Σ over pieces of their
//! vertex counts × 2k values, which at k = 40 is some 3·10⁷ vertex entries — more than this
//! machine's memory. [`lean_bound`] keeps the distinct vertices once (≤ C(2k, 3) of them)
//! and per piece only its description and the tope it came from; [`LeanBound::piece_vertices`]
//! lists a piece's vertices when it is written out, one piece at a time. Same pieces, same
//! order, same values as the basis route (tested).
//!
//! Memory: O(C(2k, 3) · k) for the vertices and O(#pieces · k) for the descriptions, instead
//! of O(Σ_pieces |vertices| · k). Time: the conformance scan (O(#topes · #vertices · k/64))
//! runs twice, once to describe and once to write.

use crate::basic::{basic_solutions, distinct_points};
use crate::bound::{BoundError, Piece};
use crate::by_basis::{Description, VertexIndex};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use std::collections::BTreeMap;

/// A maximal piece, described; its vertices are those of P̄ in the closed orthant of
/// `tope`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LeanPiece {
    pub signs: SignVector,
    pub dimension: usize,
    pub facets: Vec<usize>,
    /// A tope whose closed orthant meets U in exactly this piece.
    pub tope: SignVector,
}

/// [`crate::Bound`] with the pieces' vertex lists left out.
#[derive(Clone, Debug)]
pub struct LeanBound<F> {
    pub rank: usize,
    pub kernel_dimension: usize,
    pub topes: Vec<SignVector>,
    pub interior_quadrants: usize,
    /// Sorted by the sign string, as [`crate::Bound::pieces`].
    pub pieces: Vec<LeanPiece>,
    /// All distinct vertices of P̄, sorted.
    pub vertices: Vec<Vec<F>>,
    pub min_norm_solution: Vec<F>,
    index: VertexIndex,
}

impl<F: OrderedField> LeanBound<F> {
    /// The indices into `vertices` of a piece's vertices, increasing.
    pub fn piece_members(&self, p: &LeanPiece) -> Vec<usize> {
        self.index.members(&p.tope)
    }

    /// The vertices of a piece, sorted (they are a subsequence of the sorted `vertices`).
    pub fn piece_vertices<'a>(&'a self, p: &LeanPiece) -> impl Iterator<Item = &'a Vec<F>> + 'a {
        self.piece_members(p)
            .into_iter()
            .map(move |i| &self.vertices[i])
    }

    /// Σ over the pieces of their vertex counts: the vertex entries an in-memory report
    /// holds. O(#pieces · #vertices · k/64).
    pub fn entry_count(&self) -> usize {
        self.pieces
            .iter()
            .map(|p| self.index.members(&p.tope).len())
            .sum()
    }

    /// The piece with its vertex list, as [`crate::bound`] gives it.
    pub fn piece(&self, p: &LeanPiece) -> Piece<F> {
        Piece {
            signs: p.signs.clone(),
            dimension: p.dimension,
            facets: p.facets.clone(),
            vertices: self.piece_vertices(p).cloned().collect(),
        }
    }
}

/// P̄ for the wrench `w` by basic solutions, pieces described but not listed.
pub fn lean_bound<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    w: &[F; W],
) -> Result<LeanBound<F>, BoundError> {
    let rank = g.rank();
    if !g.balances(w) {
        return Err(BoundError::Unbalanced { rank });
    }
    let min_norm_solution = g
        .min_norm_solution(w)
        .ok_or(BoundError::Unbalanced { rank })?;
    let topes = topes(g);
    let vertices = distinct_points(&basic_solutions(g, w));
    let index = VertexIndex::new(&vertices);
    // U meets the open orthant iff the piece is nonzero on every hyperplane coordinate (as
    // in `crate::bound`: a spatial frictionless contact's inactive coordinates are always 0).
    let hyperplanes = g.hyperplanes();
    let mut interior_quadrants = 0;
    // Keyed by the sign string, first tope wins: the order and choice of `maximal_pieces`.
    let mut by_signs: BTreeMap<String, LeanPiece> = BTreeMap::new();
    for x in &topes {
        let Some((
            _,
            Description {
                signs,
                dimension,
                facets,
            },
        )) = index.describe(g, rank, x)
        else {
            continue;
        };
        interior_quadrants += usize::from(hyperplanes.iter().all(|&j| signs.0[j] != 0));
        by_signs.entry(signs.to_string()).or_insert(LeanPiece {
            signs,
            dimension,
            facets,
            tope: x.clone(),
        });
    }
    let all: Vec<SignVector> = by_signs.values().map(|p| p.signs.clone()).collect();
    let pieces = by_signs
        .into_values()
        .filter(|p| !all.iter().any(|s| *s != p.signs && p.signs.conforms_to(s)))
        .collect();
    Ok(LeanBound {
        rank,
        kernel_dimension: g.active_dim() - rank,
        topes,
        interior_quadrants,
        pieces,
        vertices,
        min_norm_solution,
        index,
    })
}
