//! Pass 2 of the streaming sign-off: the running results per contact over the basic
//! solutions seen so far (`State`: extremes, worst violations as `Low` lists of `Cand`s,
//! counts, preload-scale ratios), and how two of them merge (cf. the exact stream's
//! `state.rs`).

use super::bases::{cmp_sv, Data, Sv};
use super::excluding::Excluding;
use crate::signoff::{Inequality, SlackTolerances};
use std::cmp::Ordering;

/// A violation candidate: slack, vertex, inequality (0, 1, 2) and the contact's force.
#[derive(Clone, Copy, Debug)]
pub(super) struct Cand {
    pub(super) slack: f64,
    pub(super) v: Sv,
    pub(super) q: u8,
    pub(super) force: [f64; 2],
}

/// Earlier in the route's scan: list order, then inequality order.
fn scanned_before(a: &Cand, b: &Cand) -> bool {
    let o = cmp_sv(&a.v, &b.v);
    o == Ordering::Less || (o == Ordering::Equal && a.q < b.q)
}

/// How many distinct least slacks [`Low`] keeps per contact and class.
const LOW: usize = 16;

/// Per (contact, class): the [`LOW`] least distinct violating slack values, each with its
/// first candidate in scan order, ascending; `truncated` when further values exist (all
/// greater than the last kept one: also after merges, since a truncated side contributes
/// `LOW` values below everything it dropped).
#[derive(Clone, Debug, Default)]
pub(super) struct Low {
    pub(super) list: Vec<Cand>,
    pub(super) truncated: bool,
}

impl Low {
    /// Whether a candidate with this slack can enter the list. When it cannot, records
    /// what [`Low::insert`] would (the truncation), so that the caller need not build it.
    #[inline]
    pub(super) fn admits(&mut self, slack: f64) -> bool {
        if self.list.len() == LOW && slack > self.list[LOW - 1].slack {
            self.truncated = true;
            return false;
        }
        true
    }

    pub(super) fn insert(&mut self, c: Cand) {
        if self.list.len() == LOW && c.slack > self.list[LOW - 1].slack {
            self.truncated = true;
            return;
        }
        let p = self.list.partition_point(|x| x.slack < c.slack);
        if p < self.list.len() && self.list[p].slack == c.slack {
            if scanned_before(&c, &self.list[p]) {
                self.list[p] = c;
            }
            return;
        }
        self.list.insert(p, c);
        if self.list.len() > LOW {
            self.list.pop();
            self.truncated = true;
        }
    }

    pub(super) fn merge(&mut self, o: &Low) {
        self.truncated |= o.truncated;
        for c in &o.list {
            self.insert(*c);
        }
    }

    /// The candidate the route's scan ends with, or `None` (decline) when that is not
    /// certain. The scan lets c displace the current worst w iff c.slack < w.slack − τ.
    /// Let L be the t least values v₁ < … < v_t. If v₁ ≥ v_t − τ (no member of L displaces
    /// another) and v_t < v_{t+1} − τ (the first member of L to arrive displaces any
    /// greater candidate; none displaces it), the scan ends with the first candidate of L
    /// in scan order. (Subtractions rounded as the route rounds them: rounding is monotone.)
    /// `Some(None)` when there is no violation.
    pub(super) fn decide(&self, tau: f64) -> Option<Option<Cand>> {
        let v = &self.list;
        if v.is_empty() {
            return Some(None);
        }
        let mut first = v[0];
        for t in 0..v.len() {
            if !(v[0].slack >= v[t].slack - tau) {
                return None;
            }
            if scanned_before(&v[t], &first) {
                first = v[t];
            }
            let gap = match v.get(t + 1) {
                Some(next) => v[t].slack < next.slack - tau,
                None => !self.truncated,
            };
            if gap {
                return Some(Some(first));
            }
        }
        None
    }
}

/// Pass 2: everything but the positions, per contact.
#[derive(Clone)]
pub(super) struct State {
    pub(super) count: usize,
    pub(super) coord: Excluding,
    pub(super) contact: Excluding,
    pub(super) min_n: Vec<Option<(f64, Sv)>>,
    pub(super) max_t: Vec<Option<(f64, Sv)>>,
    pub(super) touched: Vec<usize>,
    pub(super) fails: usize,
    /// [separations, slips] per contact.
    pub(super) worst: Vec<[Low; 2]>,
    /// Per (contact, inequality) with a nonzero slack at f0: the max ratio (a > 0) or the
    /// min ratio (a < 0) over touching vertices.
    pub(super) ratio: Vec<[Option<f64>; 3]>,
    pub(super) infeasible: bool,
    pub(super) decline: bool,
}

fn better_extreme(x: f64, v: &Sv, cur: &Option<(f64, Sv)>, less: bool) -> bool {
    match cur {
        None => true,
        Some((m, w)) => {
            (if less { x < *m } else { x > *m }) || (x == *m && cmp_sv(v, w) == Ordering::Less)
        }
    }
}

impl State {
    pub(super) fn new(k: usize) -> Self {
        State {
            count: 0,
            coord: Excluding::empty(false),
            contact: Excluding::empty(true),
            min_n: vec![None; k],
            max_t: vec![None; k],
            touched: vec![0; k],
            fails: 0,
            worst: vec![[Low::default(), Low::default()]; k],
            ratio: vec![[None; 3]; k],
            infeasible: false,
            decline: false,
        }
    }

    pub(super) fn add(&mut self, d: &Data, tol: &SlackTolerances, v: &Sv) {
        self.count += 1;
        self.coord.insert(v);
        self.contact.insert(v);
        let len = v.len as usize;
        let mut t = 0;
        while t < len {
            let i = v.idx[t] as usize / 2;
            let (mut yt, mut yn) = (0.0, 0.0);
            while t < len && v.idx[t] as usize / 2 == i {
                if v.idx[t].is_multiple_of(2) {
                    yt = v.user[t];
                } else {
                    yn = v.user[t];
                }
                t += 1;
            }
            self.touched[i] += 1;
            if yn != 0.0 && better_extreme(yn, v, &self.min_n[i], true) {
                self.min_n[i] = Some((yn, *v));
            }
            if yt != 0.0 && better_extreme(yt.abs(), v, &self.max_t[i], false) {
                self.max_t[i] = Some((yt.abs(), *v));
            }
            // evaluate
            let mu = d.s.friction[i];
            let ft = d.f0[i][0] + yt + 0.0;
            let fnn = d.f0[i][1] + yn + 0.0;
            let tau = tol.slack[i];
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let s = q.slack(mu, ft, fnn);
                if s >= -tau {
                    continue;
                }
                self.fails += 1;
                let low = &mut self.worst[i][(q != Inequality::Normal) as usize];
                if low.admits(s) {
                    low.insert(Cand {
                        slack: s,
                        v: *v,
                        q: qi as u8,
                        force: [ft, fnn],
                    });
                }
            }
            // preload scale
            for (qi, q) in Inequality::ALL.into_iter().enumerate() {
                let a = q.slack(mu, d.f0[i][0], d.f0[i][1]);
                let mut b = q.slack(mu, yt, yn);
                if b.abs() <= tol.load_slack[i] {
                    b = 0.0;
                }
                if a.abs() <= tol.preload_slack[i] {
                    self.infeasible |= b < 0.0;
                    continue;
                }
                let r = -b / a + 0.0;
                if !r.is_finite() {
                    self.decline = true;
                    continue;
                }
                let slot = &mut self.ratio[i][qi];
                let keep = match slot {
                    None => false,
                    Some(u) => (a > 0.0 && *u >= r) || (a < 0.0 && *u <= r),
                };
                if !keep {
                    *slot = Some(r);
                }
            }
        }
    }

    pub(super) fn merge(mut self, o: State, d: &Data) -> State {
        self.count += o.count;
        self.coord = self.coord.merge(o.coord);
        self.contact = self.contact.merge(o.contact);
        self.fails += o.fails;
        self.infeasible |= o.infeasible;
        self.decline |= o.decline;
        for i in 0..self.min_n.len() {
            if let Some((x, v)) = o.min_n[i] {
                if better_extreme(x, &v, &self.min_n[i], true) {
                    self.min_n[i] = Some((x, v));
                }
            }
            if let Some((x, v)) = o.max_t[i] {
                if better_extreme(x, &v, &self.max_t[i], false) {
                    self.max_t[i] = Some((x, v));
                }
            }
            self.touched[i] += o.touched[i];
            for c in 0..2 {
                self.worst[i][c].merge(&o.worst[i][c]);
            }
            let a: [f64; 3] =
                Inequality::ALL.map(|q| q.slack(d.s.friction[i], d.f0[i][0], d.f0[i][1]));
            for q in 0..3 {
                if let Some(r) = o.ratio[i][q] {
                    let keep = match self.ratio[i][q] {
                        None => false,
                        Some(u) => (a[q] > 0.0 && u >= r) || (a[q] < 0.0 && u <= r),
                    };
                    if !keep {
                        self.ratio[i][q] = Some(r);
                    }
                }
            }
        }
        self
    }
}
