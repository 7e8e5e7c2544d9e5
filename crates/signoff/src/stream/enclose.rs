//! Proven upper bounds on the least slacks of linear inequalities over the vertices, from the
//! filter's enclosures alone: no exact arithmetic, no tie-breaking, no list order
//! (docs/design.md, "The enclosure pass").
//!
//! Every basic solution's coordinates come with enclosures (y_j ∈ κ_j·[N_j/D]), so each
//! linear slack form(a + y) has an interval that contains it; the least of the intervals'
//! upper ends, over the vertices touching a contact, is ≥ the exact least slack there (the
//! vertex attaining it has its exact slack below its own upper end). What a layout search
//! needs: lower bounds on preload requirements max(0, −least) that cost one filtered pass.
//! Work: the basis enumeration and O(Σ inequalities) interval operations per touched contact;
//! memory O(Σ inequalities).

use super::{linear_form, Declined, StreamSetup};
use polybound_exact::OrderedField;
use polybound_kernel::prepare::field_interval;
use polybound_kernel::{Interval, NotPrepared, Prepared, Stream};

/// A linear slack at a vertex: (slack of the preload alone, coefficient per coordinate on N/D).
type Form = (Interval, [Interval; 3]);

/// Per contact and inequality q of its cone (`ConeModel::inequalities`), an upper bound on
/// the least slack over the vertices touching the contact: `+inf` where no vertex touches
/// it or the inequality is not linear (the circle). [`Declined`] as [`super::sign_off`].
pub fn least_slack_bounds<F: OrderedField, const W: usize>(
    setup: &StreamSetup<F, W>,
) -> Result<Vec<Vec<f64>>, Declined> {
    let per = setup.per;
    let k = setup.cones.len();
    let prep = match Prepared::<W>::new(&setup.columns, &setup.active, &setup.wrenches) {
        Ok(p) => p,
        Err(NotPrepared::Unbalanced(r)) => return Err(Declined::Unbalanced(r)),
        Err(NotPrepared::Empty) => return Err(Declined::NotApplicable),
    };
    let s = Stream::new(prep);
    // Per contact and inequality: (slack of the preload alone, coefficient per coordinate
    // on N/D), as in the sign-off's contact context.
    let forms: Vec<Vec<Option<Form>>> = (0..k)
        .map(|i| {
            (0..setup.cones[i].inequalities())
                .map(|q| {
                    linear_form(&setup.cones[i], q, per).map(|l| {
                        let mut s0 = Interval::ZERO;
                        let mut co = [Interval::ZERO; 3];
                        for c in 0..per {
                            if let Some(p) = &setup.preload {
                                s0 = s0 + l[c] * field_interval(&p[i * per + c]);
                            }
                            co[c] = l[c] * s.kappa((i * per + c) as u32);
                        }
                        (s0, co)
                    })
                })
                .collect()
        })
        .collect();
    let init = || {
        (
            0usize,
            forms
                .iter()
                .map(|f| vec![f64::INFINITY; f.len()])
                .collect::<Vec<_>>(),
        )
    };
    let mut best = init();
    for ri in 0..setup.wrenches.len() {
        let part = s.fold(
            ri,
            init,
            |acc, v| {
                acc.0 += 1;
                let len = v.len as usize;
                let mut t = 0;
                while t < len {
                    let i = v.idx[t] as usize / per;
                    let mut qv = [Interval::ZERO; 3];
                    let mut on = [false; 3];
                    while t < len && v.idx[t] as usize / per == i {
                        let c = v.idx[t] as usize - i * per;
                        qv[c] = v.y[t];
                        on[c] = true;
                        t += 1;
                    }
                    for (q, f) in forms[i].iter().enumerate() {
                        if let Some((s0, co)) = f {
                            let mut x = *s0;
                            for c in 0..per {
                                if on[c] {
                                    x = x + co[c] * qv[c];
                                }
                            }
                            let b = &mut acc.1[i][q];
                            *b = b.min(x.hi);
                        }
                    }
                }
            },
            merge,
        );
        best = merge(best, part);
    }
    if best.0 == 0 {
        return Err(Declined::NotApplicable);
    }
    Ok(best.1)
}

fn merge(mut x: (usize, Vec<Vec<f64>>), y: (usize, Vec<Vec<f64>>)) -> (usize, Vec<Vec<f64>>) {
    x.0 += y.0;
    for (a, b) in x.1.iter_mut().zip(y.1) {
        for (p, q) in a.iter_mut().zip(b) {
            *p = p.min(q);
        }
    }
    x
}
