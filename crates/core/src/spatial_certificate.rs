//! The sign-off certificate of a three-dimensional grasp (docs/spatial.md,
//! "Certificates"): the grasp in canonical form, the wrench vertices, every set vertex of
//! P̄(W) with a basis that produces it, the per-contact extremes, the verdict and a witness,
//! as JSON that `polybound verify` re-checks with its own code (`polybound-verify::spatial`).
//!
//! Cost: the set vertices (C(a, rank) solves per wrench vertex, a active columns), then
//! O(#vertices · k) cone tests.

use crate::spatial_common::{grasp_matrix3, labels3};
use crate::CoreError;
use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_model::report::{
    Certificate3, CertificateContact3, CertificateVertex, CertificateWitness3,
};
use polybound_model::spatial::{Grasp3, WrenchSet6};
use polybound_signoff::spatial::cones::{pyramid_directions, violation, Cone, Frame, Violated};
use polybound_signoff::spatial::vertices::{set_vertices, Unbalanced};
use serde::Serialize;
use serde_json::Value;

use crate::strings;

/// Per contact: the cone and the frame (u, v, n).
pub(crate) type ConesAndFrames<F> = (Vec<Cone<F>>, Vec<Frame<F>>);

/// Per contact the cone `check` uses (frictionless; the file's inscribed pyramid; else the
/// circular cone) and the frame; the error names a contact without μ.
pub(crate) fn cones_and_frames<F: OrderedField>(
    g: &Grasp3<F>,
    command: &str,
) -> Result<ConesAndFrames<F>, CoreError> {
    let mut cones = Vec::with_capacity(g.contacts.len());
    let mut frames = Vec::with_capacity(g.contacts.len());
    for (i, c) in g.contacts.iter().enumerate() {
        let cone = if c.frictionless {
            Cone::Frictionless
        } else {
            let mu = g.mu(i).cloned().ok_or_else(|| {
                CoreError::at(
                    format!("contacts[{i}].friction"),
                    format!("`{command}` needs a friction coefficient for every contact with friction: give `friction` for this contact or for the whole file, or mark it `frictionless`"),
                )
            })?;
            match g.friction_pyramid {
                Some(sides) => Cone::Pyramid { mu, sides },
                None => Cone::Circular { mu },
            }
        };
        cones.push(cone);
        frames.push(Frame {
            u: c.tangents[0].clone(),
            v: c.tangents[1].clone(),
            n: c.normal.clone(),
        });
    }
    Ok((cones, frames))
}

/// The file field a wrench vertex (0-based, of `vertices()`) comes from, with why it
/// cannot be balanced.
pub(crate) fn unbalanced_error3<F: OrderedField>(g: &Grasp3<F>, e: &Unbalanced) -> CoreError {
    let vs = g.wrench.vertices();
    let why = format!(
        "the contacts cannot balance the wrench ({}): the grasp matrix has rank {} and the wrench is outside its range",
        vs[e.wrench].iter().map(|x| x.exact_string()).collect::<Vec<_>>().join(", "),
        e.rank
    );
    match &g.wrench {
        WrenchSet6::Single(_) => CoreError::at("wrench", why),
        WrenchSet6::Hull(list) => {
            let i = list
                .iter()
                .position(|x| *x == vs[e.wrench])
                .unwrap_or(e.wrench);
            CoreError::at(format!("wrenches[{i}]"), why)
        }
        WrenchSet6::Box { .. } => CoreError::at(
            "wrench_box",
            format!("corner {} of the box: {why}", e.wrench + 1),
        ),
    }
}

/// The name of a cone in a certificate (`cones`).
pub(crate) fn cone_name<F: OrderedField>(c: &Cone<F>) -> String {
    match c {
        Cone::Frictionless => "frictionless".into(),
        Cone::Circular { .. } => "circular".into(),
        Cone::Pyramid { sides, .. } => format!("pyramid {sides}"),
    }
}

/// The certificate's name and value of a violated inequality: `f_n >= 0` (value α_n);
/// `|f_t| <= mu*f_n` with value μ²|n|²α_n² − |u|²α_u² − |v|²α_v² (the frame is
/// orthogonal, so that is μ²f_n² − |f_t|²); `face j` (1-based) of a pyramid and the
/// frictionless equality without a value (a face's slack needs |u|/|n|, which may lie
/// outside the field; the verifier tests its sign exactly).
pub(crate) fn witness_inequality<F: OrderedField>(
    v: Violated,
    cone: &Cone<F>,
    frame: &Frame<F>,
    a: &[F; 3],
) -> (String, Option<F>) {
    let d3 =
        |x: &[F; 3], y: &[F; 3]| x[0].clone() * &y[0] + x[1].clone() * &y[1] + x[2].clone() * &y[2];
    match (v, cone) {
        (Violated::Normal, _) => ("f_n >= 0".into(), Some(a[2].clone())),
        (Violated::Circular, Cone::Circular { mu }) => {
            let ft2 =
                d3(&frame.u, &frame.u) * &a[0] * &a[0] + d3(&frame.v, &frame.v) * &a[1] * &a[1];
            let fn2 = mu.clone() * mu * &d3(&frame.n, &frame.n) * &a[2] * &a[2];
            ("|f_t| <= mu*f_n".into(), Some(fn2 - ft2))
        }
        (Violated::Face { face, .. }, _) => (format!("face {}", face + 1), None),
        _ => ("a_u = a_v = 0".into(), None),
    }
}

/// The grasp as a canonical three-dimensional grasp file: every frame, μ and the wrench key
/// explicit, the preload in α components — a file `polybound check` reads to the same
/// answer, and all the verifier needs. The keys in the order of docs/spatial.md's examples.
#[derive(Serialize)]
struct CanonicalGrasp3 {
    dimension: u32,
    #[serde(skip_serializing_if = "Option::is_none")]
    name: Option<String>,
    contacts: Vec<CanonicalContact3>,
    #[serde(flatten)]
    wrench: CanonicalWrench6,
    #[serde(skip_serializing_if = "Option::is_none")]
    preload: Option<Vec<CanonicalPreload3>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    friction_pyramid: Option<u32>,
}

#[derive(Serialize)]
struct CanonicalContact3 {
    position: Vec<String>,
    normal: Vec<String>,
    tangents: [Vec<String>; 2],
    /// `true` or absent.
    #[serde(skip_serializing_if = "std::ops::Not::not")]
    frictionless: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    friction: Option<String>,
}

/// One of the three wrench keys of a grasp file, by name.
#[derive(Serialize)]
enum CanonicalWrench6 {
    #[serde(rename = "wrench")]
    Single(Vec<String>),
    #[serde(rename = "wrenches")]
    Hull(Vec<Vec<String>>),
    #[serde(rename = "wrench_box")]
    Box {
        center: Vec<String>,
        half_width: Vec<String>,
    },
}

#[derive(Serialize)]
struct CanonicalPreload3 {
    tangential: [String; 2],
    normal: String,
}

fn canonical_grasp(g: &Grasp3<Quadratic>) -> Value {
    let contacts = g
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| CanonicalContact3 {
            position: strings(&c.position),
            normal: strings(&c.normal),
            tangents: [strings(&c.tangents[0]), strings(&c.tangents[1])],
            frictionless: c.frictionless,
            friction: if c.frictionless {
                None
            } else {
                g.mu(i).map(|m| m.exact_string())
            },
        })
        .collect();
    let wrench = match &g.wrench {
        WrenchSet6::Single(w) => CanonicalWrench6::Single(strings(w)),
        WrenchSet6::Hull(ws) => CanonicalWrench6::Hull(ws.iter().map(|w| strings(w)).collect()),
        WrenchSet6::Box { center, half_width } => CanonicalWrench6::Box {
            center: strings(center),
            half_width: strings(half_width),
        },
    };
    let preload = g.preload.as_ref().map(|p| {
        p.iter()
            .map(|a| CanonicalPreload3 {
                tangential: [a[0].exact_string(), a[1].exact_string()],
                normal: a[2].exact_string(),
            })
            .collect()
    });
    let file = CanonicalGrasp3 {
        dimension: 3,
        name: g.name.clone(),
        contacts,
        wrench,
        preload,
        friction_pyramid: g.friction_pyramid,
    };
    serde_json::to_value(file).expect("strings, numbers and arrays serialise")
}

/// The certificate of a three-dimensional grasp's sign-off, as pretty JSON with a final
/// newline. The verdict is the sign-off's (`cones::violation` at every set vertex, with the
/// file's preload); `verify` re-derives everything from the embedded grasp.
pub fn write_certificate3(g: &Grasp3<Quadratic>) -> Result<String, CoreError> {
    let v = match g.radicand {
        None => certificate_in::<Rational>(g)?,
        Some(_) => certificate_in::<Quadratic>(g)?,
    };
    let mut text = serde_json::to_string_pretty(&v).expect("certificates serialize");
    text.push('\n');
    Ok(text)
}

/// [`write_certificate3`] as a JSON value.
pub fn certificate3_value(g: &Grasp3<Quadratic>) -> Result<Value, CoreError> {
    let c = match g.radicand {
        None => certificate_in::<Rational>(g)?,
        Some(_) => certificate_in::<Quadratic>(g)?,
    };
    Ok(serde_json::to_value(c).expect("certificates serialize"))
}

fn certificate_in<F: OrderedField>(g3: &Grasp3<Quadratic>) -> Result<Certificate3, CoreError> {
    let g: Grasp3<F> = g3
        .convert()
        .ok_or_else(|| CoreError::at("", "internal: value outside the file's field"))?;
    let k = g.contacts.len();
    let labels = labels3(k);
    let (cones, frames) = cones_and_frames(&g, "check")?;
    let gm = grasp_matrix3(&g);
    let ws = g.wrench.vertices();
    let vs = set_vertices(&gm, &ws).map_err(|e| unbalanced_error3(&g, &e))?;
    let f0: Vec<[F; 3]> = g
        .preload
        .clone()
        .unwrap_or_else(|| vec![std::array::from_fn(|_| F::zero()); k]);

    // Extremes over the listed vertices: min Δα_n, max |Δf_t|² = |u|²Δα_u² + |v|²Δα_v².
    let d3 =
        |x: &[F; 3], y: &[F; 3]| x[0].clone() * &y[0] + x[1].clone() * &y[1] + x[2].clone() * &y[2];
    let contacts: Vec<CertificateContact3> = (0..k)
        .map(|i| {
            let (uu, vv) = (
                d3(&frames[i].u, &frames[i].u),
                d3(&frames[i].v, &frames[i].v),
            );
            let tang = |y: &[F]| {
                uu.clone() * &y[3 * i] * &y[3 * i] + vv.clone() * &y[3 * i + 1] * &y[3 * i + 1]
            };
            let (mut m, mut m_at) = (vs[0].y[3 * i + 2].clone(), 0);
            let (mut big, mut big_at) = (tang(&vs[0].y), 0);
            for (j, v) in vs.iter().enumerate().skip(1) {
                if v.y[3 * i + 2] < m {
                    (m, m_at) = (v.y[3 * i + 2].clone(), j);
                }
                let t = tang(&v.y);
                if t > big {
                    (big, big_at) = (t, j);
                }
            }
            CertificateContact3 {
                contact: i + 1,
                min_normal_change: m.exact_string(),
                min_normal_change_at: m_at + 1,
                max_tangential_change_squared: big.exact_string(),
                max_tangential_change_squared_at: big_at + 1,
            }
        })
        .collect();

    // Verdict: the sign-off's cone test; the witness: the first violation.
    let mut witness = None;
    'search: for (vi, v) in vs.iter().enumerate() {
        for i in 0..k {
            let a: [F; 3] = std::array::from_fn(|c| f0[i][c].clone() + &v.y[3 * i + c]);
            if let Some(bad) = violation(&cones[i], &frames[i], &a) {
                let (name, value) = witness_inequality(bad, &cones[i], &frames[i], &a);
                witness = Some(CertificateWitness3 {
                    vertex: vi + 1,
                    contact: i + 1,
                    inequality: name,
                    value: value.as_ref().map(|x| x.exact_string()),
                });
                break 'search;
            }
        }
    }
    Ok(Certificate3 {
        format: "polybound-certificate".into(),
        version: 1,
        dimension: 3,
        grasp: canonical_grasp(g3),
        field: g.field_name(),
        coordinates: labels.clone(),
        rank: gm.rank(),
        wrench_vertices: ws.iter().map(|w| strings(w)).collect(),
        friction: cones
            .iter()
            .map(|c| match c {
                Cone::Frictionless => None,
                Cone::Circular { mu } | Cone::Pyramid { mu, .. } => Some(mu.exact_string()),
            })
            .collect(),
        cones: cones.iter().map(cone_name).collect(),
        // The pyramid's directions (c_j, s_j) on the unit circle, so the verifier needs no
        // construction of its own: it checks they are an inscribed convex polygon.
        pyramid_directions: g
            .friction_pyramid
            .map(|n| pyramid_directions(n).iter().map(|d| strings(d)).collect()),
        preload: f0.iter().map(|p| strings(p)).collect(),
        vertices: vs
            .iter()
            .map(|v| CertificateVertex {
                wrench_vertex: v.wrench + 1,
                basis: v.basis.iter().map(|&j| labels[j].clone()).collect(),
                force_change: strings(&v.y),
            })
            .collect(),
        contacts,
        verdict: if witness.is_none() { "pass" } else { "fail" }.into(),
        witness,
    })
}
