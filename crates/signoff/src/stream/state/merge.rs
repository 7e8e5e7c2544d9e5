//! How two running results merge: each thread folds its share of the bases, the shares
//! merge in order, through the fold's own comparisons (`worst_precedes`, `offer_end`,
//! `keep_least`), so ties break alike whatever the order in which solutions arrive.

use super::{Ctx, State};
use crate::stream::cone::{tangential, ConeModel};
use polybound_exact::OrderedField;
use std::cmp::Ordering;

impl<F: OrderedField, const W: usize> State<F, W> {
    pub fn merge(mut self, ctx: &Ctx<'_, F, W>, o: State<F, W>) -> State<F, W> {
        let s = ctx.s;
        self.count += o.count;
        self.fail_delta += o.fail_delta;
        self.coord = self.coord.merge(s, o.coord);
        self.contact = self.contact.merge(s, o.contact);
        self.infeasible |= o.infeasible;
        for (i, (mine, theirs)) in self.per.iter_mut().zip(o.per).enumerate() {
            if let Some(m) = theirs.min_n {
                let better = match &mine.min_n {
                    None => true,
                    Some(c) => match s.cmp_value(&m.sv, m.t as usize, &c.sv, c.t as usize) {
                        Ordering::Less => true,
                        Ordering::Equal => s.cmp_list(&m.sv, &c.sv) == Ordering::Less,
                        Ordering::Greater => false,
                    },
                };
                if better {
                    mine.min_n = Some(m);
                }
            }
            if let Some(mut m) = theirs.max_t {
                let better = match mine.max_t.as_mut() {
                    None => true,
                    Some(c) => {
                        let cone = &ctx.contacts[i].cone;
                        let o = if matches!(cone, ConeModel::Linear { .. }) {
                            s.cmp_abs_value(&m.sv, m.t as usize, &c.sv, c.t as usize)
                        } else {
                            match m.approx.cmp(c.approx) {
                                Some(o) => o,
                                None if ctx.same_force(i, &m.sv, &c.sv) => Ordering::Equal,
                                None => {
                                    let a = m
                                        .exact
                                        .get_or_insert_with(|| {
                                            tangential(cone, &ctx.exact_y(&m.sv, i, &mut None))
                                        })
                                        .clone();
                                    let b = c
                                        .exact
                                        .get_or_insert_with(|| {
                                            tangential(cone, &ctx.exact_y(&c.sv, i, &mut None))
                                        })
                                        .clone();
                                    a.cmp(&b)
                                }
                            }
                        };
                        match o {
                            Ordering::Greater => true,
                            Ordering::Equal => s.cmp_list(&m.sv, &c.sv) == Ordering::Less,
                            Ordering::Less => false,
                        }
                    }
                };
                if better {
                    mine.max_t = Some(m);
                }
            }
            if let Some(mut w) = theirs.worst {
                let better = match mine.worst.as_mut() {
                    None => true,
                    Some(cur) => Self::worst_precedes(ctx, i, &mut w, None, cur),
                };
                if better {
                    mine.worst = Some(w);
                }
            }
            if mine.least.len() < theirs.least.len() {
                mine.least.resize(theirs.least.len(), None);
            }
            for (q, l) in theirs.least.into_iter().enumerate() {
                if let Some(l) = l {
                    Self::keep_least(ctx, i, q, &mut mine.least[q], l, None);
                }
            }
        }
        if let Some(l) = o.lo {
            Self::offer_end(ctx, &mut self.lo, l, true);
        }
        if let Some(h) = o.hi {
            Self::offer_end(ctx, &mut self.hi, h, false);
        }
        self
    }
}
