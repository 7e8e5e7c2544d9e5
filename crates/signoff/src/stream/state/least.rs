//! The least slack of each linear cone inequality per contact, over the vertices touching
//! it: what preload synthesis needs of the vertices (`StreamOptions::least_slacks`;
//! docs/signoff.md, "Preload synthesis"). Kept like the other running
//! results: the filter orders the enclosures, exact slacks decide where they overlap; ties
//! keep either vertex, since only the value is reported.

use super::{Ctx, State};
use crate::stream::cone::slack;
use polybound_exact::OrderedField;
use polybound_kernel::{Interval, Sv};
use std::cmp::Ordering;

/// The vertex with the least slack of one linear inequality so far: the enclosure of
/// slack(a + y) and, once computed, the exact slack(y) (which orders the same way: the
/// two differ by the constant slack(a)).
#[derive(Clone, Debug)]
pub struct Least<F, const W: usize> {
    pub sv: Sv<W>,
    pub approx: Interval,
    pub exact: Option<F>,
}

impl<F: OrderedField, const W: usize> State<F, W> {
    /// Contact i's least slack(y) of inequality q over the touching vertices, exactly.
    pub fn least_slack(&mut self, ctx: &Ctx<'_, F, W>, i: usize, q: usize) -> Option<F> {
        let l = self.per[i].least.get_mut(q)?.as_mut()?;
        Some(Self::least_exact(ctx, i, q, l, None))
    }

    /// The exact slack(y) of a least candidate at contact i (cached).
    fn least_exact(
        ctx: &Ctx<'_, F, W>,
        i: usize,
        q: usize,
        l: &mut Least<F, W>,
        cache: Option<&mut Option<Vec<(u32, F)>>>,
    ) -> F {
        if l.exact.is_none() {
            let mut own = None;
            let y = ctx.exact_y(&l.sv, i, cache.unwrap_or(&mut own));
            l.exact = slack(&ctx.contacts[i].cone, q, &y);
        }
        l.exact.clone().expect("a linear slack is in the field")
    }

    /// Keeps `cand` as contact i's least slack of inequality q if it is smaller (the
    /// filter first, exact slacks where the enclosures overlap; ties keep either: only
    /// the value is used).
    pub(super) fn keep_least(
        ctx: &Ctx<'_, F, W>,
        i: usize,
        q: usize,
        slot: &mut Option<Least<F, W>>,
        mut cand: Least<F, W>,
        cache: Option<&mut Option<Vec<(u32, F)>>>,
    ) {
        let better = match slot.as_mut() {
            None => true,
            Some(cur) => match cand.approx.cmp(cur.approx) {
                Some(o) => o == Ordering::Less,
                // The same force at contact i (compared coordinate by coordinate, the
                // kernel's exact comparisons) is the same slack: a tie, decided without
                // exact values. Structured layouts give many such repeats.
                None if ctx.same_force(i, &cand.sv, &cur.sv) => false,
                None => {
                    let a = Self::least_exact(ctx, i, q, &mut cand, cache);
                    a < Self::least_exact(ctx, i, q, cur, None)
                }
            },
        };
        if better {
            *slot = Some(cand);
        }
    }

    pub(super) fn offer_least(
        &mut self,
        ctx: &Ctx<'_, F, W>,
        i: usize,
        q: usize,
        v: &Sv<W>,
        approx: Interval,
        cache: &mut Option<Vec<(u32, F)>>,
    ) {
        let least = &mut self.per[i].least;
        if least.len() <= q {
            least.resize(q + 1, None);
        }
        let cand = Least {
            sv: *v,
            approx,
            exact: None,
        };
        Self::keep_least(ctx, i, q, &mut least[q], cand, Some(cache));
    }
}
