//! The planar sign-off by the stream ([`crate::stream`]): a [`Setup`] as a stream setup
//! (the paper's linear cone per contact, coordinates t, n), and the streamed results as the
//! [`Signoff`] the materialised route gives — the same values, verdict and "first vertex"
//! choices — holding only the vertices the results name.

use crate::cones::{lemma_5_1, overall_worst, Extremes, Inequality, PreloadScale, Violation};
use crate::stream::{
    requirement, sign_off_beside, ConeModel, Declined, Named, StreamOptions, StreamSetup,
    StreamStats, StreamViolation,
};
use crate::vertices::{Unbalanced, Vertex};
use crate::{Evaluation, Setup, Signoff};
use polybound_exact::OrderedField;

/// A sign-off from the stream: `signoff.vertices` holds only the vertices the results refer
/// to (in list order, so indices compare as in the full list); `index[i]` is the 0-based
/// position of `signoff.vertices[i]` in the full list of `vertex_count` vertices.
#[derive(Clone, Debug)]
pub struct FastSignoff<F> {
    pub signoff: Signoff<F>,
    pub index: Vec<usize>,
    pub vertex_count: usize,
    pub stats: StreamStats,
    /// With [`FastOptions::requirements`]: per contact, what preload synthesis needs of
    /// the vertices — [`crate::synthesis::requirements`] of the full list, from the
    /// stream's least slacks.
    pub requirements: Option<Vec<[F; 3]>>,
}

/// What [`fast_sign_off_with`] computes besides the extremes, verdict and scale.
#[derive(Clone, Copy, Debug)]
pub struct FastOptions {
    /// A stiffness witness for a failure (as [`crate::sign_off`] gives).
    pub witness: bool,
    /// The positions of the named vertices in the full list (a second enumeration);
    /// without it `index` is all zeros.
    pub positions: bool,
    /// The preload synthesis' requirements ([`FastSignoff::requirements`]).
    pub requirements: bool,
}

impl Default for FastOptions {
    fn default() -> Self {
        FastOptions {
            witness: true,
            positions: true,
            requirements: false,
        }
    }
}

/// The stream setup of a planar sign-off.
pub fn stream_setup<F: OrderedField>(s: &Setup<F>) -> StreamSetup<F, 3> {
    StreamSetup {
        columns: s.grasp.columns.clone(),
        active: vec![true; s.grasp.dim()],
        per: 2,
        cones: s
            .friction
            .iter()
            .map(|mu| ConeModel::Linear { mu: mu.clone() })
            .collect(),
        preload: s
            .preload
            .as_ref()
            .map(|p| p.iter().flat_map(|[t, n]| [t.clone(), n.clone()]).collect()),
        wrenches: s.wrench_vertices.clone(),
    }
}

/// [`fast_sign_off_with`] with the witness and the positions, `None` where the stream
/// does not answer (an unbalanced wrench vertex, or no basis).
pub fn fast_sign_off<F: OrderedField>(s: &Setup<F>) -> Option<FastSignoff<F>> {
    fast_sign_off_with(s, FastOptions::default()).ok().flatten()
}

/// The sign-off of `s` by the stream; `Err` names an unbalanced wrench vertex, `Ok(None)`
/// means the stream does not apply (no basis at all) and [`crate::sign_off`] answers.
pub fn fast_sign_off_with<F: OrderedField>(
    s: &Setup<F>,
    opts: FastOptions,
) -> Result<Option<FastSignoff<F>>, Unbalanced> {
    let st = stream_setup(s);
    let stream_opts = StreamOptions {
        positions: opts.positions,
        least_slacks: opts.requirements,
    };
    // The witness's stiffness is found while the stream's second enumeration runs.
    let beside = |named: &[Named<F>], per_contact: &[Option<StreamViolation<F>>]| {
        let worst = overall_worst(&violations(per_contact)).filter(|_| opts.witness)?;
        let vx = &named[worst.vertex];
        Some(crate::witness::stiffness_witness_of(
            &s.grasp,
            &vx.y,
            &s.wrench_vertices[vx.wrench],
            &vx.basis,
        ))
    };
    let (r, stiffness_witness) = match sign_off_beside(&st, stream_opts, beside) {
        Ok(r) => r,
        Err(Declined::Unbalanced(w)) => {
            return Err(Unbalanced {
                wrench_vertex: w,
                rank: s.grasp.rank(),
            })
        }
        Err(Declined::NotApplicable) => return Ok(None),
    };
    let vertices: Vec<Vertex<F>> = r
        .named
        .iter()
        .map(|v| Vertex {
            wrench_vertex: v.wrench,
            basis: v.basis.clone(),
            y: v.y.clone(),
        })
        .collect();
    let extremes: Vec<Extremes<F>> = r
        .extremes
        .iter()
        .map(|e| Extremes {
            min_normal: e.min_normal.clone(),
            min_normal_at: e.min_normal_at,
            max_tangential: e.tangential.clone(),
            max_tangential_at: e.tangential_at,
        })
        .collect();
    let per_contact = violations(&r.per_contact);
    let evaluation = Evaluation {
        worst: overall_worst(&per_contact),
        per_contact,
        violations: r.violations,
    };
    let preload_scale = r.preload_scale.as_ref().map(|(lo, hi)| PreloadScale {
        least: lo.in_field(None).expect("a linear end is in the field"),
        greatest: hi
            .as_ref()
            .map(|h| h.in_field(None).expect("a linear end is in the field")),
    });
    let lemma = lemma_5_1(&extremes, &s.friction, s.preload.as_deref());
    // max(0, −least slack) per inequality; the normal's least slack is m_i (every vertex,
    // 0 included where it does not touch the contact).
    let requirements = opts.requirements.then(|| {
        extremes
            .iter()
            .zip(&r.least_slacks)
            .map(|(e, l)| {
                let at = |q: usize| l.get(q).and_then(|x| x.as_ref());
                [
                    requirement(Some(&e.min_normal)),
                    requirement(at(1)),
                    requirement(at(2)),
                ]
            })
            .collect()
    });
    Ok(Some(FastSignoff {
        signoff: Signoff {
            vertices,
            extremes,
            evaluation,
            preload_scale,
            lemma_5_1: lemma,
            stiffness_witness,
        },
        index: r.named.iter().map(|v| v.index).collect(),
        vertex_count: r.vertex_count,
        stats: r.stats,
        requirements,
    }))
}

/// The stream's per-contact worst violations as the planar sign-off's.
fn violations<F: OrderedField>(
    per_contact: &[Option<StreamViolation<F>>],
) -> Vec<Option<Violation<F>>> {
    (per_contact.iter())
        .map(|v| {
            v.as_ref().map(|v| Violation {
                vertex: v.vertex,
                contact: v.contact,
                inequality: Inequality::ALL[v.inequality],
                slack: v.slack.clone().expect("linear slacks are in the field"),
                force: [v.force[0].clone(), v.force[1].clone()],
            })
        })
        .collect()
}
