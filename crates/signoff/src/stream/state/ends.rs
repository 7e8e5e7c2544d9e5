//! The ends of the set of preload scales λ: each vertex's set per loaded contact and
//! inequality (the filter's, or the exact set where it cannot decide), folded into the
//! greatest lower end and the least upper end so far (docs/signoff.md, "The streaming
//! route").

use super::{ContactCtx, Ctx, State};
use crate::stream::cone::{span, ConeModel};
use crate::surd::Root;
use polybound_exact::OrderedField;
use polybound_kernel::{Interval, Sv};
use std::cmp::Ordering;

/// A candidate end of the set of preload scales: λ ≥ value (`lower`) or λ ≤ value.
#[derive(Clone, Debug)]
pub struct End<F, const W: usize> {
    pub approx: Interval,
    pub exact: Option<Root<F>>,
    /// The vertex, contact and inequality it comes from.
    pub sv: Sv<W>,
    pub contact: u32,
    pub q: u8,
}

impl<F: OrderedField, const W: usize> State<F, W> {
    /// The exact value of an end (cached).
    fn end_exact(ctx: &Ctx<'_, F, W>, e: &mut End<F, W>, lower: bool) -> Root<F> {
        if e.exact.is_none() {
            let i = e.contact as usize;
            let c = &ctx.contacts[i];
            let y = ctx.exact_y(&e.sv, i, &mut None);
            let sp = span(&c.cone, e.q as usize, &c.a, &y)
                .expect("pyramid ratios are checked before")
                .expect("a nonempty span offered this end");
            e.exact = Some(if lower { sp.lo } else { sp.hi }.expect("a finite end"));
        }
        e.exact.clone().expect("computed")
    }

    /// Keeps the greater lower end (`lower`) or the smaller upper end.
    pub(super) fn offer_end(
        ctx: &Ctx<'_, F, W>,
        slot: &mut Option<End<F, W>>,
        mut cand: End<F, W>,
        lower: bool,
    ) {
        let better = match slot.as_mut() {
            None => true,
            Some(cur) => {
                let o = match cand.approx.cmp(cur.approx) {
                    Some(o) => o,
                    None if cand.contact == cur.contact
                        && cand.q == cur.q
                        && ctx.same_force(cand.contact as usize, &cand.sv, &cur.sv) =>
                    {
                        Ordering::Equal
                    }
                    None => {
                        let a = Self::end_exact(ctx, &mut cand, lower);
                        let b = Self::end_exact(ctx, cur, lower);
                        a.cmp(&b)
                    }
                };
                if lower {
                    o == Ordering::Greater
                } else {
                    o == Ordering::Less
                }
            }
        };
        if better {
            *slot = Some(cand);
        }
    }

    /// Folds the preload-scale sets of vertex v at loaded contact i.
    pub(super) fn spans(
        &mut self,
        ctx: &Ctx<'_, F, W>,
        v: &Sv<W>,
        i: usize,
        pos: &[Option<u8>],
        qv: &[Interval; 3],
        cache: &mut Option<Vec<(u32, F)>>,
    ) {
        let c = &ctx.contacts[i];
        let per = Ctx::<F, W>::PER;
        let circular = matches!(c.cone, ConeModel::Circular { .. });
        for q in 0..c.nq {
            if circular && q == 0 {
                continue; // the circle's set includes f_n ≥ 0
            }
            if matches!(c.cone, ConeModel::Frictionless) && q == 1 {
                continue; // a constant, folded in once (`crate::stream::scale`)
            }
            let decided = if circular {
                let mut y = [Interval::ZERO; 3];
                for k in 0..per {
                    y[k] = c.kappa[k] * qv[k];
                }
                crate::stream::circle::span_filter(c, &y[..per])
            } else {
                linear_end(c, q, pos, qv)
            };
            let (lo, hi) = match decided {
                Some(Some(x)) => x,
                Some(None) => {
                    self.infeasible = true;
                    continue;
                }
                None => {
                    // The filter cannot decide: the exact set.
                    let ey = ctx.exact_y(v, i, cache);
                    match span(&c.cone, q, &c.a, &ey).expect("checked") {
                        None => {
                            self.infeasible = true;
                            continue;
                        }
                        Some(sp) => {
                            let mk = |r: Option<Root<F>>| {
                                r.map(|r| {
                                    let ai = root_interval(&r);
                                    (ai, Some(r))
                                })
                            };
                            (mk(sp.lo), mk(sp.hi))
                        }
                    }
                }
            };
            let mk = |x: (Interval, Option<Root<F>>)| End {
                approx: x.0,
                exact: x.1,
                sv: *v,
                contact: i as u32,
                q: q as u8,
            };
            if let Some(l) = lo {
                Self::offer_end(ctx, &mut self.lo, mk(l), true);
            }
            if let Some(h) = hi {
                Self::offer_end(ctx, &mut self.hi, mk(h), false);
            }
        }
    }
}

/// An enclosure of a + b√d.
pub fn root_interval<F: OrderedField>(r: &Root<F>) -> Interval {
    use polybound_kernel::prepare::field_interval;
    let a = field_interval(&r.a);
    if r.b.is_zero() || r.d.is_zero() {
        return a;
    }
    a + field_interval(&r.b) * field_interval(&r.d).sqrt()
}

type EndPair<F> = (
    Option<(Interval, Option<Root<F>>)>,
    Option<(Interval, Option<Root<F>>)>,
);

/// The filter's set of λ for a linear inequality q at force change y: `Some(Some(ends))`
/// decided, `Some(None)` certainly empty, `None` undecided.
fn linear_end<F: OrderedField>(
    c: &ContactCtx<F>,
    q: usize,
    pos: &[Option<u8>],
    qv: &[Interval; 3],
) -> Option<Option<EndPair<F>>> {
    let (_, co) = c.lin[q].as_ref().expect("a linear inequality");
    if !c.inv_sa[q].is_finite() {
        return None; // 1/slack(a) not enclosed (docs/kernel.md): the exact set
    }
    let mut sb = Interval::ZERO;
    for k in 0..pos.len() {
        if pos[k].is_some() {
            sb = sb + co[k] * qv[k];
        }
    }
    match c.base_sign[q] {
        Ordering::Equal => match sb.sign()? {
            Ordering::Less => Some(None),
            _ => Some(Some((None, None))),
        },
        // a·λ + b ≥ 0 with a > 0: λ ≥ −b/a; with a < 0: λ ≤ −b/a.
        Ordering::Greater => Some(Some((Some((-(sb * c.inv_sa[q]), None)), None))),
        Ordering::Less => Some(Some((None, Some((-(sb * c.inv_sa[q]), None))))),
    }
}
