//! `polybound check` for a three-dimensional file: the exact sign-off of
//! `polybound_signoff::spatial` (set vertices, extremes, closed-cone verdict, least preload
//! scale, squared rule (18), witness) as a report with the planar keys where they mean
//! the same (docs/spatial.md, "`check`"). Here the field is chosen — Q, or Q(√d) when the
//! file has a square root — and values are written out as exact strings.
//!
//! Cost: that of the sign-off (C(a, r) r × r solves per wrench vertex, a ≤ 3k active
//! columns, r = rank Ḡ ≤ 6; O(V·k) cone tests over the V set vertices).

use crate::spatial_certificate::{cone_name, cones_and_frames, unbalanced_error3};
use crate::spatial_common::{grasp_matrix3, labels3};
use crate::strings;
use crate::CoreError;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_model::report::{AttainedAt, Statistics, StiffnessReport};
use polybound_model::spatial::Grasp3;
use polybound_signoff::spatial::cones::{Frame, Prepared};
use polybound_signoff::spatial::evaluate::{
    alpha_of, root_text, sign_off3, ScaleError, Setup3, Signoff3,
};
use polybound_signoff::spatial::stream::stream_sign_off3_beside;
use polybound_signoff::spatial::vertices::SetVertex;
use polybound_signoff::witness::{stiffness_witness_of, StiffnessWitness};
use serde::Serialize;

/// `polybound check --json` for a three-dimensional file. The planar keys first (same
/// meaning), then additions; the 3-D names (`max_tangential_change_squared`,
/// `lemma_5_1_preload_squared`) say what differs.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CheckReport3 {
    /// 3.
    pub dimension: u32,
    /// `pass`: every contact stays in its closed cone at every set vertex (hence on all of
    /// conv P̄(W)), with the file's preload (0 when none is given).
    pub verdict: String,
    pub contacts: Vec<ContactCheck3>,
    /// The least λ ≥ 0 with which λ·preload passes, exact: in the file's field, or over Q
    /// as `a+b*sqrt(D)` (circular cones); `null` where no scaling passes.
    pub min_preload_scale: Option<String>,
    /// For `fail`: the worst violation; `null` for `pass`.
    pub witness: Option<CheckWitness3>,
    pub engine: String,
    pub field: String,
    /// `circular` or `pyramid N` (the file's `friction_pyramid`); frictionless contacts say
    /// so per contact.
    pub cone: String,
    /// `u1, v1, n1, …`.
    pub coordinates: Vec<String>,
    pub preload_given: bool,
    /// The greatest λ with which λ·preload passes; `null` when every larger λ passes too.
    pub max_preload_scale: Option<String>,
    pub wrench_vertices: Vec<Vec<String>>,
    /// How many distinct set vertices y_B(w_r) were checked (their hull is conv P̄(W)).
    pub vertex_count: usize,
    /// How many (vertex, contact, inequality) triples fail (each pyramid face counts).
    pub violations: usize,
}

/// One contact of a 3-D check report.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct ContactCheck3 {
    /// 1-based.
    pub contact: usize,
    /// m_i = min Δα_n over P̄(W).
    pub min_normal_change: String,
    /// max (Δα_u²|u|² + Δα_v²|v|²)/|n|² over P̄(W): the squared tangential change in units
    /// of α_n (|Δf_t|²/|n|²), comparable with μ²α_n²; its square root is M_i.
    pub max_tangential_change_squared: String,
    /// Rule (18) as printed, squared: (2·max(−m_i, M_i)/((1 − s_i) μ_i))², a strict
    /// threshold on f0_n²; `null` when μ_i = 0, the cone is not circular, s_i ≥ 1, f0_n ≤ 0, or
    /// (Q(√d) files) when the value needs a second radical.
    pub lemma_5_1_preload_squared: Option<String>,
    pub verdict: String,
    /// `circular`, `pyramid N` or `frictionless`.
    pub cone: String,
    /// μ_i; `null` for a frictionless contact.
    pub friction: Option<String>,
    /// The preload (α_u, α_v, α_n) used.
    pub preload: Vec<String>,
    /// The frame (u, v, n) the α's refer to.
    pub frame: FrameReport,
    pub min_normal_change_at: AttainedAt<String>,
    pub max_tangential_change_squared_at: AttainedAt<String>,
    /// s_i² = (α_u²|u|² + α_v²|v|²)/(μ_i² α_n² |n|²) of the preload (0 without one).
    pub lemma_5_1_s_squared: Option<String>,
    /// The threshold as the proof of Lemma 5.1 derives it, squared:
    /// ((2/(1 − s_i))·max(−m_i, M_i/μ_i))².
    pub lemma_5_1_preload_as_proved_squared: Option<String>,
}

#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct FrameReport {
    pub u: Vec<String>,
    pub v: Vec<String>,
    pub n: Vec<String>,
}

/// The worst violation of a failing 3-D sign-off.
#[derive(Serialize, schemars::JsonSchema, Debug, Clone, PartialEq)]
#[schemars(deny_unknown_fields)]
pub struct CheckWitness3 {
    /// 1-based index into `wrench_vertices`.
    pub wrench_vertex: usize,
    pub wrench: Vec<String>,
    /// The force change y (a set vertex of P̄), all coordinates.
    pub force_change: Vec<String>,
    /// 1-based index of the set vertex (as in a certificate's `vertices`).
    pub vertex: usize,
    /// 1-based.
    pub contact: usize,
    /// `f_n >= 0`, `|f_t| <= mu*f_n`, `face j` (pyramid) or `a_u = a_v = 0`.
    pub inequality: String,
    pub meaning: String,
    /// The inequality's slack (< 0) when it is in the field: α_n; μ²α_n² −
    /// (α_u²|u|² + α_v²|v|²)/|n|² for the circle; the face's h·(α_u|u|, α_v|v|, α_n|n|)/|n|
    /// (docs/spatial.md) for a pyramid; −max(|α_u|, |α_v|) for the frictionless equality.
    pub value: Option<String>,
    /// The contact's total force f0_i + y_i, (α_u, α_v, α_n).
    pub force: Vec<String>,
    /// The same force as a world vector α_u u + α_v v + α_n n.
    pub world_force: Vec<String>,
    pub friction: Option<String>,
    /// A stiffness that produces (within 1 %) this force change, as in the planar report
    /// (α coordinates; σ = 0 on a frictionless contact's tangential coordinates). Not in
    /// `--summary`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stiffness: Option<StiffnessReport<String>>,
}

/// Signs the 3-D file's grasp off over its wrench set (exact engine): by the stream
/// (`polybound_signoff::stream`, no vertex list) where it applies, else by the list of
/// every set vertex. `positions`: the named vertices' indices in the full list (a second
/// enumeration; without it the report's `vertex` fields are 0).
pub fn check_report3_with(
    g: &Grasp3<Quadratic>,
    positions: bool,
) -> Result<CheckReport3, CoreError> {
    check_report3_streamed(g, positions).map(|(r, _)| r)
}

/// [`check_report3_with`] with the stream's filter statistics (`None` when the listing
/// route answered).
pub fn check_report3_streamed(
    g: &Grasp3<Quadratic>,
    positions: bool,
) -> Result<(CheckReport3, Option<Statistics>), CoreError> {
    match g.radicand {
        None => {
            let gq = g.convert::<Rational>().ok_or_else(|| {
                CoreError::at("", "internal: a value outside Q in a rational file")
            })?;
            check_in(&gq, g, Some(positions))
        }
        Some(_) => check_in(g, g, Some(positions)),
    }
}

/// [`check_report3_with`] with positions.
pub fn check_report3(g: &Grasp3<Quadratic>) -> Result<CheckReport3, CoreError> {
    check_report3_with(g, true)
}

/// The materialised route alone (every set vertex in a list): the reference the stream is
/// tested against.
pub fn check_report3_listed(g: &Grasp3<Quadratic>) -> Result<CheckReport3, CoreError> {
    match g.radicand {
        None => {
            let gq = g.convert::<Rational>().ok_or_else(|| {
                CoreError::at("", "internal: a value outside Q in a rational file")
            })?;
            check_in(&gq, g, None).map(|(r, _)| r)
        }
        Some(_) => check_in(g, g, None).map(|(r, _)| r),
    }
}

/// The sign-off setup in field F: Ḡ, cones (μ required for every frictional contact),
/// frames, preload, wrench vertices.
pub fn setup3<F: OrderedField>(g: &Grasp3<F>) -> Result<Setup3<F>, CoreError> {
    let (cones, frames) = cones_and_frames(g, "check")?;
    Ok(Setup3 {
        grasp: grasp_matrix3(g),
        cones,
        frames,
        preload: g.preload.clone(),
        wrenches: g.wrench.vertices(),
        field_radicand: g.radicand,
    })
}

fn verdict(pass: bool) -> String {
    if pass { "pass" } else { "fail" }.to_string()
}

fn check_in<F: OrderedField>(
    g: &Grasp3<F>,
    file: &Grasp3<Quadratic>,
    stream: Option<bool>,
) -> Result<(CheckReport3, Option<Statistics>), CoreError> {
    let s = setup3(g)?;
    if let Some(positions) = stream {
        // With positions (the full report) the witness's stiffness is found while the
        // stream's second enumeration runs.
        let witness = |vx: &SetVertex<F>| {
            positions
                .then(|| stiffness_witness_of(&s.grasp, &vx.y, &s.wrenches[vx.wrench], &vx.basis))
        };
        let streamed = stream_sign_off3_beside(&s, positions, witness)
            .map_err(|e| unbalanced_error3(file, &e))?;
        if let Some((st, witness)) = streamed {
            let r = report3_at(
                g,
                &s,
                &st.signoff,
                &st.index,
                st.vertex_count,
                witness.flatten(),
            )?;
            return Ok((r, Some(crate::check::statistics(&st.stats))));
        }
    }
    let r = sign_off3(&s).map_err(|e| unbalanced_error3(file, &e))?;
    let index: Vec<usize> = (0..r.vertices.len()).collect();
    let witness = stiffness_witness3(&s, &r);
    Ok((
        report3_at(g, &s, &r, &index, r.vertices.len(), witness)?,
        None,
    ))
}

/// The stiffness realising the worst violation's vertex (docs/signoff.md, "witness").
fn stiffness_witness3<F: OrderedField>(
    s: &Setup3<F>,
    r: &Signoff3<F>,
) -> Option<StiffnessWitness<F>> {
    let v = r.evaluation.worst.as_ref()?;
    let vx = &r.vertices[v.vertex];
    Some(stiffness_witness_of(
        &s.grasp,
        &vx.y,
        &s.wrenches[vx.wrench],
        &vx.basis,
    ))
}

/// Why a λ cannot be printed in a Q(√d) file.
fn nested_scale_error(which: &str) -> CoreError {
    CoreError::at(
        "preload",
        format!("the {which} preload scale of the circular cones is a root of a quadratic whose square root lies outside the file's field Q(sqrt(d)) (a nested or second radical, which the report grammar cannot write): give `friction_pyramid` (linear cones, λ in the field) or rational data"),
    )
}

/// The report of a 3-D sign-off; errors for values the report grammar cannot write
/// (docs/spatial.md: a pyramid needs |u|/|n|, |v|/|n| in the field; a circular λ of a
/// Q(√d) file must lie in Q(√d)).
pub fn report3<F: OrderedField>(
    g: &Grasp3<F>,
    s: &Setup3<F>,
    r: &Signoff3<F>,
) -> Result<CheckReport3, CoreError> {
    let index: Vec<usize> = (0..r.vertices.len()).collect();
    report3_at(g, s, r, &index, r.vertices.len(), stiffness_witness3(s, r))
}

/// [`report3`] of a sign-off whose `vertices` are the named ones: `index[i]` is the
/// 0-based position of `r.vertices[i]` in the full list of `vertex_count`.
pub fn report3_at<F: OrderedField>(
    g: &Grasp3<F>,
    s: &Setup3<F>,
    r: &Signoff3<F>,
    index: &[usize],
    vertex_count: usize,
    stiffness: Option<StiffnessWitness<F>>,
) -> Result<CheckReport3, CoreError> {
    let k = s.contacts();
    let f0 = s.preload_or_zero();
    let d = s.field_radicand;
    let attained = |idx: usize| {
        let v = &r.vertices[idx];
        AttainedAt {
            vertex: index[idx] + 1,
            wrench_vertex: v.wrench + 1,
            force_change: strings(&v.y),
        }
    };
    let scale = match &r.preload_scale {
        Ok(x) => x.clone(),
        Err(ScaleError::PyramidRatio { contact }) => {
            return Err(CoreError::at(
                format!("contacts[{contact}].tangents"),
                "`friction_pyramid` needs |u|/|n| and |v|/|n| in the file's field (the pyramid's faces, and so the least preload scale, are linear in α_u|u|, α_v|v|, α_n|n|); |u|²/|n|² or |v|²/|n|² is not a square here: give `tangents` of the normal's length (e.g. for the normal (0,0,2): (2,0,0) and (0,2,0)), or drop `friction_pyramid`",
            ))
        }
    };
    let min_preload_scale = match &scale {
        None => None,
        Some(sc) => Some(root_text(&sc.least, d).ok_or_else(|| nested_scale_error("least"))?),
    };
    let max_preload_scale = match scale.as_ref().and_then(|sc| sc.greatest.as_ref()) {
        None => None,
        Some(gr) => Some(root_text(gr, d).ok_or_else(|| nested_scale_error("greatest"))?),
    };
    let contacts = (0..k)
        .map(|i| {
            let e = &r.extremes[i];
            let l = &r.lemma_5_1[i];
            let fr = &s.frames[i];
            ContactCheck3 {
                contact: i + 1,
                min_normal_change: e.min_normal.exact_string(),
                max_tangential_change_squared: e.max_tangential_squared.exact_string(),
                lemma_5_1_preload_squared: l.printed_squared.as_ref().and_then(|x| root_text(x, d)),
                verdict: verdict(r.evaluation.per_contact[i].is_none()),
                cone: cone_name(&s.cones[i]),
                friction: s.cones[i].mu().map(|m| m.exact_string()),
                preload: strings(&f0[i]),
                frame: FrameReport {
                    u: strings(&fr.u),
                    v: strings(&fr.v),
                    n: strings(&fr.n),
                },
                min_normal_change_at: attained(e.min_normal_at),
                max_tangential_change_squared_at: attained(e.max_tangential_squared_at),
                lemma_5_1_s_squared: l.s_squared.as_ref().map(|x| x.exact_string()),
                lemma_5_1_preload_as_proved_squared: l
                    .as_proved_squared
                    .as_ref()
                    .and_then(|x| root_text(x, d)),
            }
        })
        .collect();
    let witness = r.evaluation.worst.as_ref().map(|v| {
        let vx = &r.vertices[v.vertex];
        let fr: &Frame<F> = &s.frames[v.contact];
        let a = &v.force;
        let world: Vec<F> = (0..3)
            .map(|x| a[0].clone() * &fr.u[x] + a[1].clone() * &fr.v[x] + a[2].clone() * &fr.n[x])
            .collect();
        debug_assert_eq!(a, &{
            let y = alpha_of(&vx.y, v.contact);
            [
                f0[v.contact][0].clone() + &y[0],
                f0[v.contact][1].clone() + &y[1],
                f0[v.contact][2].clone() + &y[2],
            ]
        });
        CheckWitness3 {
            wrench_vertex: vx.wrench + 1,
            wrench: strings(&s.wrenches[vx.wrench]),
            force_change: strings(&vx.y),
            vertex: index[v.vertex] + 1,
            contact: v.contact + 1,
            inequality: v.inequality.text(),
            meaning: v.inequality.meaning(),
            value: v.slack.as_ref().map(|x| x.exact_string()),
            force: strings(a),
            world_force: strings(&world),
            friction: s.cones[v.contact].mu().map(|m| m.exact_string()),
            stiffness: stiffness.as_ref().map(|sw| {
                let prepared = Prepared::new(&s.cones[v.contact], &s.frames[v.contact]);
                let response_violates = sw.response.as_ref().map(|y| {
                    let i = v.contact;
                    let a: [F; 3] = std::array::from_fn(|t| f0[i][t].clone() + &y[3 * i + t]);
                    prepared.fails(v.inequality, &a)
                });
                StiffnessReport {
                    found: sw.found(),
                    tope: sw.tope.as_ref().map(|t| t.to_string()),
                    sigma: sw.stiffness.as_ref().map(|v| strings(v)),
                    epsilon: sw.epsilon_exponent.map(|e| format!("1e-{e}")),
                    response: sw.response.as_ref().map(|v| strings(v)),
                    distance: sw.distance.as_ref().map(|x| x.exact_string()),
                    tolerance: sw.tolerance.exact_string(),
                    response_violates,
                }
            }),
        }
    });
    Ok(CheckReport3 {
        dimension: 3,
        verdict: verdict(r.passes()),
        contacts,
        min_preload_scale,
        witness,
        engine: "exact".into(),
        field: g.field_name(),
        cone: match g.friction_pyramid {
            Some(n) => format!("pyramid {n}"),
            None => "circular".into(),
        },
        coordinates: labels3(k),
        preload_given: s.preload.is_some(),
        max_preload_scale,
        wrench_vertices: s.wrenches.iter().map(|w| strings(w)).collect(),
        vertex_count,
        violations: r.evaluation.violations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_model::spatial::parse_any;
    use polybound_model::spatial::AnyGrasp;

    fn grasp(text: &str) -> Grasp3<Quadratic> {
        match parse_any(text).expect("valid") {
            AnyGrasp::Spatial(g) => g,
            AnyGrasp::Planar(_) => panic!("planar"),
        }
    }

    /// Three legs under a table, frictionless, weight 3 at (1/3, 1/3): each carries 1 (by
    /// symmetry of the triangle (0,0), (1,0), (0,1) about its centroid).
    #[test]
    fn frictionless_tripod_by_hand() {
        let g = grasp(
            r#"{"dimension": 3, "contacts": [
              {"position": ["0","0","0"], "normal": ["0","0","1"], "frictionless": true},
              {"position": ["1","0","0"], "normal": ["0","0","1"], "frictionless": true},
              {"position": ["0","1","0"], "normal": ["0","0","1"], "frictionless": true}],
              "force": ["0","0","-3"], "at": ["1/3","1/3","0"]}"#,
        );
        let r = check_report3(&g).unwrap();
        assert_eq!(r.verdict, "pass");
        assert_eq!(r.vertex_count, 1);
        for c in &r.contacts {
            assert_eq!(c.min_normal_change, "1");
            assert_eq!(c.max_tangential_change_squared, "0");
            assert_eq!(c.cone, "frictionless");
            assert_eq!(c.friction, None);
        }
        assert_eq!(r.min_preload_scale.as_deref(), Some("0"));
        // Lifting (force up): every leg separates, α_n = −1.
        let g = grasp(
            r#"{"dimension": 3, "contacts": [
              {"position": ["0","0","0"], "normal": ["0","0","1"], "frictionless": true},
              {"position": ["1","0","0"], "normal": ["0","0","1"], "frictionless": true},
              {"position": ["0","1","0"], "normal": ["0","0","1"], "frictionless": true}],
              "force": ["0","0","3"], "at": ["1/3","1/3","0"]}"#,
        );
        let r = check_report3(&g).unwrap();
        assert_eq!(r.verdict, "fail");
        let w = r.witness.unwrap();
        assert_eq!(
            (w.contact, w.inequality.as_str(), w.value.as_deref()),
            (1, "f_n >= 0", Some("-1"))
        );
        assert_eq!(r.min_preload_scale, None);
    }
}
