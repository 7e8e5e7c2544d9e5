//! A contact's constants for the fold ([`ContactCtx`]): from its cone and its preload, the
//! enclosures of the preload and of its slacks, each linear inequality's form in the force
//! change, and the circle's constants.

use super::circle::CircleConst;
use super::cone::{slack, slack_sign, ConeFilter, ConeModel};
use super::state::ContactCtx;
use polybound_exact::OrderedField;
use polybound_kernel::prepare::field_interval;
use polybound_kernel::Interval;
use std::cmp::Ordering;

/// The linear form of inequality q in the force (coefficients per coordinate), when it is
/// linear.
pub(super) fn linear_form<F: OrderedField>(
    cone: &ConeModel<F>,
    q: usize,
    per: usize,
) -> Option<[Interval; 3]> {
    let one = Interval::point(1.0);
    let mut l = [Interval::ZERO; 3];
    if q == 0 {
        l[per - 1] = one;
        return Some(l);
    }
    match cone {
        ConeModel::Linear { mu } => {
            l[0] = if q == 1 { -one } else { one };
            l[1] = field_interval(mu);
        }
        ConeModel::Pyramid { faces, rho, .. } => {
            let h = &faces[q - 1];
            l[0] = field_interval(&h[0]) * field_interval(&rho[0]).sqrt();
            l[1] = field_interval(&h[1]) * field_interval(&rho[1]).sqrt();
            l[2] = field_interval(&h[2]);
        }
        ConeModel::Polyhedral { forms, .. } => {
            let h = &forms[q - 1];
            l = [
                field_interval(&h[0]),
                field_interval(&h[1]),
                field_interval(&h[2]),
            ];
        }
        ConeModel::Circular { .. } | ConeModel::Frictionless => return None,
    }
    Some(l)
}

pub(super) fn contact_ctx<F: OrderedField>(
    cone: &ConeModel<F>,
    a: Vec<F>,
    kappa: [Interval; 3],
) -> ContactCtx<F> {
    let nq = cone.inequalities();
    let per = a.len();
    let mut ai = [Interval::ZERO; 3];
    for (x, y) in ai.iter_mut().zip(&a) {
        *x = field_interval(y);
    }
    let lin: Vec<Option<(Interval, [Interval; 3])>> = (0..nq)
        .map(|q| {
            linear_form(cone, q, per).map(|l| {
                let mut s0 = Interval::ZERO;
                let mut co = [Interval::ZERO; 3];
                for c in 0..per {
                    s0 = s0 + l[c] * ai[c];
                    co[c] = l[c] * kappa[c];
                }
                (s0, co)
            })
        })
        .collect();
    let tcoef = match cone {
        ConeModel::Circular { rho, .. }
        | ConeModel::Pyramid { rho, .. }
        | ConeModel::Polyhedral { rho, .. } => [
            field_interval(&rho[0]) * kappa[0].sqr(),
            field_interval(&rho[1]) * kappa[1].sqr(),
        ],
        _ => [Interval::ZERO; 2],
    };
    let ncoef = match cone {
        ConeModel::Circular { mu, .. } => field_interval(mu).sqr() * kappa[per - 1].sqr(),
        _ => Interval::ZERO,
    };
    let base: Vec<Option<F>> = (0..nq).map(|q| slack(cone, q, &a)).collect();
    let base_sign: Vec<Ordering> = (0..nq).map(|q| slack_sign(cone, q, &a)).collect();
    let base_fails = base_sign.iter().filter(|o| **o == Ordering::Less).count() as u32;
    let inv_sa = base
        .iter()
        .map(|x| match x {
            // Unbounded where the enclosure of a nonzero value still holds 0 (|x| below
            // f64's range): every λ end from it is then decided exactly.
            Some(x) if !x.is_zero() => field_interval(x).recip().unwrap_or(Interval::ENTIRE),
            _ => Interval::ZERO,
        })
        .collect();
    let loaded = a.iter().any(|x| !x.is_zero());
    let comparable = !matches!(cone, ConeModel::Pyramid { roots: None, .. });
    let circle = match cone {
        ConeModel::Circular { mu, rho } if loaded => {
            let an = a[2].clone();
            let qa = mu.clone() * mu * &an * &an
                - rho[0].clone() * &a[0] * &a[0]
                - rho[1].clone() * &a[1] * &a[1];
            let inv = |x: &F| {
                if x.is_zero() {
                    Interval::ZERO
                } else {
                    field_interval(x).recip().unwrap_or(Interval::ENTIRE)
                }
            };
            Some(CircleConst {
                an_sign: an.sign(),
                inv_an: inv(&an),
                qa_sign: qa.sign(),
                inv_qa: inv(&qa),
                qa: field_interval(&qa),
            })
        }
        _ => None,
    };
    let normal_unloaded = a[per - 1].is_zero();
    ContactCtx {
        normal_unloaded,
        filter: ConeFilter::new(cone),
        ai,
        lin,
        tcoef,
        ncoef,
        cone: cone.clone(),
        a,
        kappa,
        loaded,
        nq,
        base_sign,
        base_fails,
        sa: base,
        inv_sa,
        comparable,
        circle,
    }
}
