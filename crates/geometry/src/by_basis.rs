//! Pieces from basic solutions (MATH.md facts 3 and 5), the default route.
//!
//! For tope X the vertices of U ∩ K̄_X are the distinct basic solutions whose signs conform
//! to X; the relative interior has sign X_j where some vertex has y_j ≠ 0 and 0 elsewhere; the
//! face on y_j = 0 is the hull of the vertices with y_j = 0.
//! Cost: O(#topes · #vertices · k) sign comparisons plus one rank per piece and facet.

use crate::basic::{basic_solutions, distinct_points};
use crate::bound::{dimension_of, TopePiece};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use polybound_exact::OrderedField;

pub(crate) fn tope_pieces<F: OrderedField>(
    g: &GraspMatrix<F>,
    w: &[F; 3],
    topes: &[SignVector],
) -> Vec<(SignVector, TopePiece<F>)> {
    let vertices = distinct_points(&basic_solutions(g, w));
    let signs: Vec<SignVector> = vertices.iter().map(|v| SignVector::of(v)).collect();
    let mut out = Vec::new();
    for x in topes {
        let members: Vec<usize> = (0..vertices.len())
            .filter(|&i| signs[i].conforms_to(x))
            .collect();
        if members.is_empty() {
            continue; // U misses K̄_X: a nonempty bounded polytope has a vertex
        }
        let relint = SignVector(
            (0..g.dim())
                .map(|j| {
                    if members.iter().any(|&i| signs[i].0[j] != 0) {
                        x.0[j]
                    } else {
                        0
                    }
                })
                .collect(),
        );
        let pts: Vec<&Vec<F>> = members.iter().map(|&i| &vertices[i]).collect();
        let dimension = dimension_of(&pts);
        let facets = (0..g.dim())
            .filter(|&j| relint.0[j] != 0 && dimension > 0)
            .filter(|&j| {
                let face: Vec<&Vec<F>> = pts.iter().copied().filter(|v| v[j].is_zero()).collect();
                !face.is_empty() && dimension_of(&face) + 1 == dimension
            })
            .collect();
        let piece = TopePiece {
            signs: relint,
            dimension,
            facets,
            vertices: pts.into_iter().cloned().collect(),
        };
        out.push((x.clone(), piece));
    }
    out
}
