//! The three-dimensional sign-off by the stream ([`crate::stream`], the engine
//! both dimensions share): a [`Setup3`] as a stream setup (coordinates u, v, n per contact;
//! circular cones, inscribed pyramids, frictionless contacts) and the streamed results as
//! the [`Signoff3`] the materialised route gives, holding only the vertices the results
//! name, with their positions in the full list.

use crate::spatial::cones::{Cone, Prepared, Violated};
use crate::spatial::evaluate::{
    lemma_5_1_squared, overall_worst3, Evaluation3, Extremes3, PreloadScale3, Setup3, Signoff3,
    Violation3,
};
use crate::spatial::synthesis::LinearCone;
use crate::spatial::vertices::{SetVertex, Unbalanced};
use crate::stream::{
    least_slack_bounds, requirement, sign_off, sign_off_beside, ConeModel, Declined, Named,
    StreamOptions, StreamSetup, StreamStats, StreamViolation,
};
use polybound_exact::OrderedField;
use polybound_geometry::GraspMatrix;

/// A 3-D sign-off from the stream: `signoff.vertices` holds the named vertices (in list
/// order), `index[i]` the 0-based position of `signoff.vertices[i]` in the full list of
/// `vertex_count` vertices.
#[derive(Clone, Debug)]
pub struct StreamSignoff3<F> {
    pub signoff: Signoff3<F>,
    pub index: Vec<usize>,
    pub vertex_count: usize,
    pub stats: StreamStats,
}

/// The stream's cone of a prepared 3-D contact.
pub fn cone_model<F: OrderedField>(p: &Prepared<F>, field_radicand: Option<u64>) -> ConeModel<F> {
    match &p.cone {
        Cone::Circular { mu } => ConeModel::Circular {
            mu: mu.clone(),
            rho: p.ratios_squared.clone(),
        },
        Cone::Pyramid { sides, .. } => ConeModel::Pyramid {
            sides: *sides,
            rho: p.ratios_squared.clone(),
            faces: p.faces.clone(),
            roots: p.face_ratios(field_radicand),
        },
        Cone::Frictionless => ConeModel::Frictionless,
    }
}

fn violated<F>(cone: &ConeModel<F>, q: usize) -> Violated {
    match (cone, q) {
        (_, 0) => Violated::Normal,
        (ConeModel::Pyramid { sides, .. }, q) => Violated::Face {
            face: q as u32 - 1,
            sides: *sides,
        },
        (ConeModel::Frictionless, _) => Violated::Frictionless,
        _ => Violated::Circular,
    }
}

/// The 3-D sign-off of `s` by the stream; `Ok(None)` where the stream leaves it to the
/// materialised route (a preloaded pyramid whose |u|/|n| is outside the field, or no basis).
pub fn stream_sign_off3<F: OrderedField>(
    s: &Setup3<F>,
    positions: bool,
) -> Result<Option<StreamSignoff3<F>>, Unbalanced> {
    Ok(stream_sign_off3_beside(s, positions, |_| ())?.map(|(r, _)| r))
}

/// A streamed 3-D sign-off with what its `at_worst` closure returned (`None`: no
/// violation).
pub type StreamedBeside3<F, T> = (StreamSignoff3<F>, Option<T>);

/// [`stream_sign_off3`], calling `at_worst` with the vertex of the worst violation (if any)
/// while the second enumeration finds the positions ([`sign_off_beside`]).
pub fn stream_sign_off3_beside<F: OrderedField, T: Send>(
    s: &Setup3<F>,
    positions: bool,
    at_worst: impl FnOnce(&SetVertex<F>) -> T + Send,
) -> Result<Option<StreamedBeside3<F, T>>, Unbalanced> {
    let prepared = s.prepared();
    let cones: Vec<ConeModel<F>> = prepared
        .iter()
        .map(|p| cone_model(p, s.field_radicand))
        .collect();
    let st = StreamSetup {
        columns: s.grasp.columns.clone(),
        active: s.grasp.active.clone(),
        per: 3,
        cones: cones.clone(),
        preload: s
            .preload
            .as_ref()
            .map(|p| p.iter().flat_map(|a| a.iter().cloned()).collect()),
        wrenches: s.wrenches.clone(),
    };
    let opts = StreamOptions {
        positions,
        least_slacks: false,
    };
    let beside = |named: &[Named<F>], per_contact: &[Option<StreamViolation<F>>]| {
        let worst = overall_worst3(&violations3(&cones, per_contact))?;
        let v = &named[worst.vertex];
        Some(at_worst(&SetVertex {
            wrench: v.wrench,
            basis: v.basis.clone(),
            y: v.y.clone(),
        }))
    };
    let (r, aside) = match sign_off_beside(&st, opts, beside) {
        Ok(r) => r,
        Err(Declined::Unbalanced(w)) => {
            return Err(Unbalanced {
                wrench: w,
                rank: s.grasp.rank(),
            })
        }
        Err(Declined::NotApplicable) => return Ok(None),
    };
    let vertices: Vec<SetVertex<F>> = r
        .named
        .iter()
        .map(|v| SetVertex {
            wrench: v.wrench,
            basis: v.basis.clone(),
            y: v.y.clone(),
        })
        .collect();
    let extremes: Vec<Extremes3<F>> = r
        .extremes
        .iter()
        .map(|e| Extremes3 {
            min_normal: e.min_normal.clone(),
            min_normal_at: e.min_normal_at,
            max_tangential_squared: e.tangential.clone(),
            max_tangential_squared_at: e.tangential_at,
        })
        .collect();
    let per_contact = violations3(&cones, &r.per_contact);
    let evaluation = Evaluation3 {
        worst: overall_worst3(&per_contact),
        per_contact,
        violations: r.violations,
    };
    let preload_scale = Ok(r
        .preload_scale
        .map(|(least, greatest)| PreloadScale3 { least, greatest }));
    let lemma_5_1 = lemma_5_1_squared(&prepared, &extremes, s.preload.as_deref());
    let signoff3 = StreamSignoff3 {
        signoff: Signoff3 {
            vertices,
            extremes,
            evaluation,
            preload_scale,
            lemma_5_1,
        },
        index: r.named.iter().map(|v| v.index).collect(),
        vertex_count: r.vertex_count,
        stats: r.stats,
    };
    Ok(Some((signoff3, aside)))
}

/// The stream's per-contact worst violations as the 3-D sign-off's.
fn violations3<F: OrderedField>(
    cones: &[ConeModel<F>],
    per_contact: &[Option<StreamViolation<F>>],
) -> Vec<Option<Violation3<F>>> {
    (per_contact.iter())
        .map(|v| {
            v.as_ref().map(|v| Violation3 {
                vertex: v.vertex,
                contact: v.contact,
                inequality: violated(&cones[v.contact], v.inequality),
                slack: v.slack.clone(),
                force: [v.force[0].clone(), v.force[1].clone(), v.force[2].clone()],
            })
        })
        .collect()
}

/// Lower bounds on preload synthesis's requirements ([`stream_requirements3`]), from the
/// filter's enclosures alone ([`least_slack_bounds`]): per contact and form, max(0, −U)
/// with U ≥ the least slack, so each is ≤ the exact requirement; f64 values, each exactly
/// the rational it is. `Ok(None)` where the stream does not apply (no basis).
pub fn requirement_bounds3<F: OrderedField>(
    grasp: &GraspMatrix<F, 6>,
    wrenches: &[[F; 6]],
    cones: &[LinearCone<F>],
    rho: &[[F; 2]],
) -> Result<Option<Vec<Vec<f64>>>, Unbalanced> {
    let st = synthesis_setup(grasp, wrenches, cones, rho, None);
    let Some(u) = declined(least_slack_bounds(&st), grasp)? else {
        return Ok(None);
    };
    Ok(Some(
        u.iter()
            .map(|c| c.iter().map(|&x| (-x).max(0.0)).collect())
            .collect(),
    ))
}

/// The stream setup of preload synthesis's linear cones: every form after the normal one
/// as a [`ConeModel::Polyhedral`] inequality, with the preload `preload` (α per coordinate)
/// or none.
pub fn synthesis_setup<F: OrderedField>(
    grasp: &GraspMatrix<F, 6>,
    wrenches: &[[F; 6]],
    cones: &[LinearCone<F>],
    rho: &[[F; 2]],
    preload: Option<Vec<F>>,
) -> StreamSetup<F, 6> {
    StreamSetup {
        columns: grasp.columns.clone(),
        active: grasp.active.clone(),
        per: 3,
        cones: cones
            .iter()
            .zip(rho)
            .map(|(c, r)| ConeModel::Polyhedral {
                rho: r.clone(),
                forms: c.forms[1..].to_vec(),
            })
            .collect(),
        preload,
        wrenches: wrenches.to_vec(),
    }
}

/// A stream's answer in this module's terms: `Ok(None)` where it does not apply, the
/// unbalanced wrench vertex with the grasp's rank.
fn declined<T, F: OrderedField>(
    r: Result<T, Declined>,
    grasp: &GraspMatrix<F, 6>,
) -> Result<Option<T>, Unbalanced> {
    match r {
        Ok(x) => Ok(Some(x)),
        Err(Declined::Unbalanced(w)) => Err(Unbalanced {
            wrench: w,
            rank: grasp.rank(),
        }),
        Err(Declined::NotApplicable) => Ok(None),
    }
}

/// Per contact and form, the requirement; and the stream's statistics.
pub type Requirements3<F> = (Vec<Vec<F>>, StreamStats);

/// Preload synthesis's requirements ([`crate::spatial::synthesis::requirements`]: per
/// contact and form of its linear cone, max(0, max_y −form·y_i) over the set vertices) by
/// the stream, without a vertex list: each linear cone is streamed as a
/// [`ConeModel::Polyhedral`] and its least slacks kept ([`StreamOptions::least_slacks`]).
/// `rho` per contact is |u|²/|n|², |v|²/|n|² (the stream's tangential measure, unused
/// here). `Ok(None)` where the stream does not apply (no basis): list the vertices instead.
/// Memory O(k) besides degenerate solutions; one pass over the bases per wrench vertex.
pub fn stream_requirements3<F: OrderedField>(
    grasp: &GraspMatrix<F, 6>,
    wrenches: &[[F; 6]],
    cones: &[LinearCone<F>],
    rho: &[[F; 2]],
) -> Result<Option<Requirements3<F>>, Unbalanced> {
    let st = synthesis_setup(grasp, wrenches, cones, rho, None);
    let opts = StreamOptions {
        positions: false,
        least_slacks: true,
    };
    let Some(r) = declined(sign_off(&st, opts), grasp)? else {
        return Ok(None);
    };
    // The normal's least slack is m_i over every vertex (0 included where a vertex does not
    // touch the contact), the faces' over the touching vertices (the others have slack 0).
    let req = cones
        .iter()
        .enumerate()
        .map(|(i, c)| {
            let least = &r.least_slacks[i];
            (0..c.forms.len())
                .map(|q| match q {
                    0 => requirement(Some(&r.extremes[i].min_normal)),
                    q => requirement(least.get(q).and_then(|x| x.as_ref())),
                })
                .collect()
        })
        .collect();
    Ok(Some((req, r.stats)))
}
