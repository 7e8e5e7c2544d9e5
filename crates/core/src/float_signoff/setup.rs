//! The file's exact values as the float sign-off's `FloatSetup`, rounded to the nearest f64
//! at the float engine's door (an out-of-range value is an error naming its field), and the
//! float sign-off's errors as core errors naming theirs.

use crate::check::unbalanced_error;
use crate::{floats, CoreError};
use polybound_exact::Quadratic;
use polybound_float::signoff::{FloatSetup, SignoffError};
use polybound_float::{FloatError, FloatGrasp, Tolerances};
use polybound_model::{Grasp, WrenchSet};

/// A double as the shortest decimal that reads back as the same double (Rust's round-trip
/// form), in scientific notation outside [1e-5, 1e16): a value in the input grammar, and
/// short enough for people. −0 prints as `0`.
pub fn decimal(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 {
        "0".into()
    } else if (1e-5..1e16).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

pub(crate) fn convert(v: &Quadratic, field: impl Fn() -> String) -> Result<f64, CoreError> {
    let x = floats::to_f64(v);
    if x.is_finite() {
        Ok(x + 0.0)
    } else {
        Err(CoreError::at(
            field(),
            // a short decimal: the exact value may have hundreds of digits
            format!(
                "{} is outside the range of f64: the float engine cannot take it (use --engine exact)",
                polybound_exact::approx_decimal(v, 6)
            ),
        ))
    }
}

pub(crate) fn convert2(
    v: &[Quadratic; 2],
    field: impl Fn() -> String,
) -> Result<[f64; 2], CoreError> {
    Ok([convert(&v[0], &field)?, convert(&v[1], &field)?])
}

/// The field a wrench vertex comes from (as `check::unbalanced_error` names it).
pub(crate) fn wrench_field(g: &Grasp<Quadratic>, r: usize, w: &[Quadratic; 3]) -> String {
    match &g.wrench {
        WrenchSet::Single(_) => "wrench".into(),
        WrenchSet::Hull(list) => format!(
            "wrenches[{}]",
            list.iter().position(|x| x == w).unwrap_or(r)
        ),
        WrenchSet::Box { .. } => "wrench_box".into(),
    }
}

/// The f64 sign-off setup: μ per contact (required, as in the exact `setup`), the preload,
/// the wrench vertices, every value rounded to the nearest double.
pub fn float_setup(g: &Grasp<Quadratic>, command: &str) -> Result<FloatSetup, CoreError> {
    // one refusal, worded as for `bound` and the engine-agnostic entry points
    crate::stiffness::refuse_float(g, command)?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut friction = Vec::new();
    for (i, c) in g.contacts.iter().enumerate() {
        positions.push(convert2(&c.position, || format!("contacts[{i}].position"))?);
        normals.push(convert2(&c.normal, || format!("contacts[{i}].normal"))?);
        let mu = c.friction.as_ref().ok_or_else(|| {
            CoreError::at(
                format!("contacts[{i}].friction"),
                format!("`{command}` needs a friction coefficient for every contact: give `friction` for this contact or for the whole file"),
            )
        })?;
        friction.push(convert(mu, || format!("contacts[{i}].friction"))?);
    }
    let preload = match &g.preload {
        None => None,
        Some(p) => Some(
            p.iter()
                .enumerate()
                .map(|(i, c)| convert2(c, || format!("preload[{i}]")))
                .collect::<Result<Vec<_>, _>>()?,
        ),
    };
    let wrench_vertices = g
        .wrench
        .vertices()
        .iter()
        .enumerate()
        .map(|(r, w)| {
            let field = || wrench_field(g, r, w);
            Ok([
                convert(&w[0], field)?,
                convert(&w[1], field)?,
                convert(&w[2], field)?,
            ])
        })
        .collect::<Result<Vec<_>, CoreError>>()?;
    Ok(FloatSetup {
        grasp: FloatGrasp { positions, normals },
        friction,
        preload,
        wrench_vertices,
    })
}

/// A float sign-off error as a core error naming its field.
pub(super) fn signoff_error(g: &Grasp<Quadratic>, e: SignoffError) -> CoreError {
    match e {
        SignoffError::Unbalanced {
            wrench_vertex,
            rank,
        } => unbalanced_error(
            g,
            &polybound_signoff::Unbalanced {
                wrench_vertex,
                rank,
            },
        ),
        SignoffError::Invalid(FloatError::ZeroNormal(i)) => CoreError::at(
            format!("contacts[{i}].normal"),
            "the normal rounds to (0, 0) in f64: use --engine exact",
        ),
        other => CoreError::at(
            "",
            format!("the float engine cannot sign this file off: {other} (use --engine exact)"),
        ),
    }
}

pub(super) fn tolerances() -> Tolerances {
    Tolerances::default()
}
