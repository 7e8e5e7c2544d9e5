//! The float mirror for three-dimensional files: a `Grasp3<Quadratic>` rounded to
//! f64 at the float engine's door, and the plain results of `polybound_float::spatial`
//! ([`float_bound3`], [`float_check3`]) that the cross-check compares with the exact
//! engine and that `--engine float` reports are built from.
//!
//! - Values are rounded by [`crate::floats::to_f64`], the planar float path's conversion; a
//!   value outside f64's range is an error naming its field (`contacts[2].tangents[1]`,
//!   `wrenches[3]`, …), as `bound --engine float` does for planar files.
//! - Tolerances: `polybound_float::spatial`'s module doc (ε = 1e-9 in engine units; cone
//!   slacks within ε(1 + μ)F, resp. 2ε(1 + μ)²F², of 0 pass).
//! - [`bound_report3_float`] / [`check_report3_float`] fill the exact engine's 3-D report
//!   types (`crate::spatial::BoundReport3`, `crate::spatial_check::CheckReport3`) from the
//!   mirror, `engine: "float"`: the bound report holds f64 values (the binary prints them
//!   as exact p/q strings, `crate::floats::float_values_as_text`), the check report's
//!   strings are already those p/q texts (`crate::floats::float_text`). Not mirrored: rule
//!   (18) (`lemma_5_1_*` are `null`) and pyramids (refused).
//! - Cost: O(k + R) for the conversion (R wrench vertices), then the engine's.

use crate::float_signoff::convert;
use crate::CoreError;
use polybound_exact::{OrderedField, Quadratic};
use polybound_float::spatial::{
    self as fsp, FloatContact3, FloatGrasp3, FloatSetup3, FloatSignoff3, FloatStreamSignoff3, V6,
};
use polybound_float::{FloatError, Tolerances};
use polybound_model::spatial::{Grasp3, WrenchSet6};

/// The float bound of a 3-D file: one `polybound_float::spatial::FloatBound3` per wrench
/// vertex (a single wrench has one).
#[derive(Clone, Debug, PartialEq)]
pub struct FloatBound3 {
    /// `u1, v1, n1, …`.
    pub labels: Vec<String>,
    pub wrench_vertices: Vec<V6>,
    pub bounds: Vec<fsp::FloatBound3>,
}

/// The float sign-off of a 3-D file (by the stream: `signoff.vertices` holds the vertices
/// the results name, `stream.index` their list positions) and what it was computed from.
#[derive(Clone, Debug, PartialEq)]
pub struct FloatCheck3 {
    pub labels: Vec<String>,
    pub setup: FloatSetup3,
    pub stream: FloatStreamSignoff3,
}

impl FloatCheck3 {
    /// The sign-off's results.
    pub fn signoff(&self) -> &FloatSignoff3 {
        &self.stream.signoff
    }
}

fn convert3(v: &[Quadratic; 3], field: &dyn Fn() -> String) -> Result<[f64; 3], CoreError> {
    Ok([
        convert(&v[0], field)?,
        convert(&v[1], field)?,
        convert(&v[2], field)?,
    ])
}

/// The field a wrench vertex comes from.
fn wrench_field(g: &Grasp3<Quadratic>, r: usize, w: &[Quadratic; 6]) -> String {
    match &g.wrench {
        WrenchSet6::Single(_) => "wrench".into(),
        WrenchSet6::Hull(list) => format!(
            "wrenches[{}]",
            list.iter().position(|x| x == w).unwrap_or(r)
        ),
        WrenchSet6::Box { .. } => "wrench_box".into(),
    }
}

/// The contacts rounded to f64, each value's field named on overflow. O(k).
pub fn float_grasp3(g: &Grasp3<Quadratic>) -> Result<FloatGrasp3, CoreError> {
    let contacts = g
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| {
            Ok(FloatContact3 {
                position: convert3(&c.position, &|| format!("contacts[{i}].position"))?,
                normal: convert3(&c.normal, &|| format!("contacts[{i}].normal"))?,
                tangents: [
                    convert3(&c.tangents[0], &|| format!("contacts[{i}].tangents[0]"))?,
                    convert3(&c.tangents[1], &|| format!("contacts[{i}].tangents[1]"))?,
                ],
                frictionless: c.frictionless,
            })
        })
        .collect::<Result<Vec<_>, CoreError>>()?;
    Ok(FloatGrasp3 { contacts })
}

/// The wrench vertices rounded to f64. O(R).
pub fn float_wrench_vertices(g: &Grasp3<Quadratic>) -> Result<Vec<V6>, CoreError> {
    g.wrench
        .vertices()
        .iter()
        .enumerate()
        .map(|(r, w)| {
            let field = || wrench_field(g, r, w);
            let mut out = [0.0; 6];
            for (o, x) in out.iter_mut().zip(w) {
                *o = convert(x, field)?;
            }
            Ok(out)
        })
        .collect()
}

/// A float engine error as a core error; `field` names the wrench for `Unbalanced`.
fn engine_error(g: &Grasp3<Quadratic>, e: FloatError, field: &str) -> CoreError {
    match e {
        FloatError::Unbalanced => CoreError::at(
            field,
            "the contacts cannot balance this wrench in f64 (the grasp matrix is within the \
             float tolerance of a lower rank, and the wrench is not in its range): use --engine exact",
        ),
        FloatError::ZeroNormal(i) => CoreError::at(
            format!("contacts[{i}].normal"),
            "the normal rounds to 0 in f64: use --engine exact",
        ),
        other => {
            let _ = g;
            CoreError::at(
                "",
                format!("the float engine cannot compute this file: {other} (use --engine exact)"),
            )
        }
    }
}

/// Rank, topes, basic solutions and vertices per wrench vertex, in f64.
pub fn float_bound3(g: &Grasp3<Quadratic>) -> Result<FloatBound3, CoreError> {
    let grasp = float_grasp3(g)?;
    let wrench_vertices = float_wrench_vertices(g)?;
    let exact_vertices = g.wrench.vertices();
    let tol = Tolerances::default();
    let bounds = wrench_vertices
        .iter()
        .enumerate()
        .map(|(r, &w)| {
            fsp::bound3(&grasp, w, &tol)
                .map_err(|e| engine_error(g, e, &wrench_field(g, r, &exact_vertices[r])))
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(FloatBound3 {
        labels: crate::spatial_common::labels3(g.contacts.len()),
        wrench_vertices,
        bounds,
    })
}

/// The f64 sign-off setup: μ per frictional contact (required, as `check` requires it),
/// the preload, the wrench vertices.
pub fn float_setup3(g: &Grasp3<Quadratic>) -> Result<FloatSetup3, CoreError> {
    let grasp = float_grasp3(g)?;
    let friction = (0..g.contacts.len())
        .map(|i| {
            if g.contacts[i].frictionless {
                return Ok(0.0);
            }
            let mu = g.mu(i).ok_or_else(|| {
                CoreError::at(
                    format!("contacts[{i}].friction"),
                    "`check` needs a friction coefficient for every frictional contact: give \
                     `friction` for this contact or for the whole file",
                )
            })?;
            convert(mu, || format!("contacts[{i}].friction"))
        })
        .collect::<Result<Vec<_>, CoreError>>()?;
    let preload = match &g.preload {
        None => None,
        Some(p) => Some(
            p.iter()
                .enumerate()
                .map(|(i, a)| convert3(a, &|| format!("preload[{i}]")))
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    Ok(FloatSetup3 {
        grasp,
        friction,
        preload,
        wrench_vertices: float_wrench_vertices(g)?,
    })
}

/// The float sign-off with circular cones. A file asking for a friction pyramid is refused
/// (the mirror has circular cones only; silently using the circle would change the
/// question).
pub fn float_check3(g: &Grasp3<Quadratic>) -> Result<FloatCheck3, CoreError> {
    if g.friction_pyramid.is_some() {
        return Err(CoreError::at(
            "friction_pyramid",
            "the float engine checks circular cones only: use --engine exact",
        ));
    }
    let setup = float_setup3(g)?;
    let stream = fsp::stream_sign_off3(&setup, &Tolerances::default()).map_err(|e| {
        let exact = g.wrench.vertices();
        // The first wrench vertex the float engine cannot balance names the field.
        let field = setup
            .wrench_vertices
            .iter()
            .position(|&w| fsp::basic_solutions3(&setup.grasp, w, &Tolerances::default()).is_err())
            .map_or_else(|| "wrench".to_string(), |r| wrench_field(g, r, &exact[r]));
        engine_error(g, e, &field)
    })?;
    Ok(FloatCheck3 {
        labels: crate::spatial_common::labels3(g.contacts.len()),
        setup,
        stream,
    })
}

/// `bound --engine float` for a 3-D file: the exact report's shape with f64 values, for the
/// wrench `bound` chooses (`crate::spatial::chosen_wrench3`).
pub fn bound_report3_float(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
) -> Result<crate::spatial::BoundReport3<f64>, CoreError> {
    let (mut report, lean) = lean_bound3_float(g, wrench_vertex)?;
    let labels = crate::spatial_common::labels3(g.contacts.len());
    report.pieces = lean
        .pieces
        .iter()
        .map(|p| polybound_model::report::PieceReport {
            signs: p.signs.clone(),
            dimension: p.dimension,
            facets: p.facets.iter().map(|&j| labels[j].clone()).collect(),
            vertices: lean.piece_vertices(p).cloned().collect(),
        })
        .collect();
    report.vertex_decimals = lean
        .vertices
        .iter()
        .map(|v| {
            v.iter()
                .map(|&x| crate::float_signoff::decimal(x))
                .collect()
        })
        .collect();
    report.vertices = lean.vertices;
    Ok(report)
}

/// The float mirror's P̄ of a 3-D file with its pieces by vertex index
/// (`polybound_float::spatial::lean_bound3`), and the report without pieces, vertices and
/// their decimals: what [`bound_report3_float`] and the streamed report are made of.
pub fn lean_bound3_float(
    g: &Grasp3<Quadratic>,
    wrench_vertex: Option<usize>,
) -> Result<
    (
        crate::spatial::BoundReport3<f64>,
        polybound_float::FloatLeanBound,
    ),
    CoreError,
> {
    let (w, field, choice) = crate::spatial::chosen_wrench3(g, wrench_vertex)?;
    let grasp = float_grasp3(g)?;
    let mut fw = [0.0; 6];
    for (o, x) in fw.iter_mut().zip(&w) {
        *o = convert(x, || field.clone())?;
    }
    let (lean, min_norm_solution) = fsp::lean_bound3(&grasp, fw, &Tolerances::default())
        .map_err(|e| engine_error(g, e, &field))?;
    let k = g.contacts.len();
    let s3 = |v: &[Quadratic; 3]| -> [String; 3] { std::array::from_fn(|i| v[i].exact_string()) };
    let report = crate::spatial::BoundReport3 {
        dimension: 3,
        contacts: k,
        field: "f64".into(),
        coordinates: crate::spatial_common::labels3(k),
        kernel_dimension: lean.kernel_dimension,
        topes: lean.topes.len(),
        interior_quadrants: lean.interior_quadrants,
        pieces: Vec::new(),
        vertices: Vec::new(),
        engine: "float".into(),
        rank: lean.rank,
        min_norm_solution,
        wrenches: vec![fw.to_vec()],
        wrench_choice: choice,
        tangent_frames: grasp.contacts.iter().map(|c| c.tangents).collect(),
        vertex_decimals: Vec::new(),
        tangents_given: g.contacts.iter().map(|c| c.tangents_given).collect(),
        normals: g.contacts.iter().map(|c| s3(&c.normal)).collect(),
    };
    Ok((report, lean))
}

/// `check --engine float` for a 3-D file, as the exact engine's `CheckReport3` with every
/// value the double's exact p/q text and `engine: "float"`, `field: "f64"`.
pub fn check_report3_float(
    g: &Grasp3<Quadratic>,
) -> Result<crate::spatial_check::CheckReport3, CoreError> {
    use crate::floats::float_text;
    use crate::spatial_check::{CheckReport3, CheckWitness3, ContactCheck3, FrameReport};
    use polybound_model::report::AttainedAt;
    use polybound_signoff::spatial::Violated;
    let c = float_check3(g)?;
    let (s, r) = (&c.setup, c.signoff());
    // Every vertex the results name is held by the stream.
    let named = |at: usize| c.stream.vertex(at).expect("a named vertex");
    let k = s.grasp.contacts.len();
    let texts = |v: &[f64]| v.iter().map(|&x| float_text(x)).collect::<Vec<String>>();
    let f0 = s.preload.clone().unwrap_or_else(|| vec![[0.0; 3]; k]);
    let attained = |idx: usize| {
        let v = named(idx);
        AttainedAt {
            vertex: idx + 1,
            wrench_vertex: v.wrench_vertex + 1,
            force_change: texts(&v.y),
        }
    };
    let verdict = |p: bool| if p { "pass" } else { "fail" }.to_string();
    let contacts = (0..k)
        .map(|i| {
            let e = &r.extremes[i];
            let ct = &s.grasp.contacts[i];
            let nn: f64 = ct.normal.iter().map(|x| x * x).sum();
            ContactCheck3 {
                contact: i + 1,
                min_normal_change: float_text(e.min_normal),
                // The exact report's unit: |Δf_t|²/|n|².
                max_tangential_change_squared: float_text(e.max_tangential_sq / nn),
                lemma_5_1_preload_squared: None,
                verdict: verdict(r.per_contact_pass[i]),
                cone: if ct.frictionless {
                    "frictionless"
                } else {
                    "circular"
                }
                .into(),
                friction: (!ct.frictionless).then(|| float_text(s.friction[i])),
                preload: texts(&f0[i]),
                frame: FrameReport {
                    u: texts(&ct.tangents[0]),
                    v: texts(&ct.tangents[1]),
                    n: texts(&ct.normal),
                },
                min_normal_change_at: attained(e.min_normal_at),
                max_tangential_change_squared_at: attained(e.max_tangential_at),
                lemma_5_1_s_squared: None,
                lemma_5_1_preload_as_proved_squared: None,
            }
        })
        .collect();
    let witness = r.worst.as_ref().map(|v| {
        let vx = named(v.vertex);
        let ct = &s.grasp.contacts[v.contact];
        let a: [f64; 3] = std::array::from_fn(|j| f0[v.contact][j] + vx.y[3 * v.contact + j]);
        let world: Vec<f64> = (0..3)
            .map(|x| a[0] * ct.tangents[0][x] + a[1] * ct.tangents[1][x] + a[2] * ct.normal[x])
            .collect();
        let nn: f64 = ct.normal.iter().map(|x| x * x).sum();
        let (which, value) = match v.inequality {
            // Slacks in the exact report's units: α_n, and the circle's over |n|².
            fsp::Cone3Inequality::Normal => (Violated::Normal, v.slack / nn.sqrt()),
            fsp::Cone3Inequality::Friction => (Violated::Circular, v.slack / nn),
        };
        CheckWitness3 {
            wrench_vertex: vx.wrench_vertex + 1,
            wrench: texts(&s.wrench_vertices[vx.wrench_vertex]),
            force_change: texts(&vx.y),
            vertex: v.vertex + 1,
            contact: v.contact + 1,
            inequality: which.text(),
            meaning: which.meaning(),
            value: Some(float_text(value)),
            force: texts(&a),
            world_force: texts(&world),
            friction: (!ct.frictionless).then(|| float_text(s.friction[v.contact])),
            // The float mirror computes no stiffness witness in 3-D.
            stiffness: None,
        }
    });
    Ok(CheckReport3 {
        dimension: 3,
        verdict: verdict(r.pass),
        contacts,
        min_preload_scale: r.preload_scale.as_ref().map(|p| float_text(p.least)),
        witness,
        engine: "float".into(),
        field: "f64".into(),
        cone: "circular".into(),
        coordinates: c.labels.clone(),
        preload_given: s.preload.is_some(),
        max_preload_scale: r
            .preload_scale
            .as_ref()
            .and_then(|p| p.greatest.map(float_text)),
        wrench_vertices: s.wrench_vertices.iter().map(|w| texts(w)).collect(),
        vertex_count: c.stream.vertex_count,
        violations: r.violations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_model::spatial::parse_grasp3;

    fn fixture(name: &str) -> Grasp3<Quadratic> {
        let path = format!("{}/../../fixtures3d/{name}", env!("CARGO_MANIFEST_DIR"));
        parse_grasp3(&std::fs::read_to_string(path).unwrap()).unwrap()
    }

    /// The float reports have the exact reports' counts and verdicts on the tripod and the
    /// sign-off fixtures (the exact reports are the reference; values differ by rounding
    /// only, which the cross-check measures).
    #[test]
    fn float_reports_match_the_exact_reports_in_counts_and_verdicts() {
        let g = fixture("tripod.json");
        let e = crate::spatial::bound_report3(&g).unwrap();
        let f = bound_report3_float(&g, None).unwrap();
        assert_eq!(
            (
                f.topes,
                f.interior_quadrants,
                f.pieces.len(),
                f.vertices.len(),
                f.rank
            ),
            (
                e.topes,
                e.interior_quadrants,
                e.pieces.len(),
                e.vertices.len(),
                e.rank
            )
        );
        assert_eq!(f.engine, "float");
        for name in [
            "tripod.json",
            "signoff/squeeze4-preload-10-passes.json",
            "signoff/squeeze4-preload-1-100-fails.json",
        ] {
            let g = fixture(name);
            let e = crate::spatial_check::check_report3(&g).unwrap();
            let f = check_report3_float(&g).unwrap();
            assert_eq!(f.verdict, e.verdict, "{name}");
            assert_eq!(f.vertex_count, e.vertex_count, "{name}");
            assert_eq!(
                f.min_preload_scale.is_some(),
                e.min_preload_scale.is_some(),
                "{name}"
            );
            for (a, b) in f.contacts.iter().zip(&e.contacts) {
                assert_eq!(a.verdict, b.verdict, "{name}");
            }
        }
    }

    /// A value beyond f64 is refused with its field named.
    #[test]
    fn values_beyond_f64_name_their_field() {
        let mut g = fixture("tripod.json");
        let huge = polybound_exact::parse_number("1e400").unwrap().value;
        g.contacts[1].position[2] = huge;
        let e = float_bound3(&g).unwrap_err();
        assert_eq!(e.field, "contacts[1].position");
    }
}
