//! The running results of the streaming sign-off over the basic solutions seen so far, and
//! how two of them merge (each thread folds its share, the shares merge in order).
//!
//! Every update is a decision about exact values: the filter first (intervals from the
//! kernel's enclosures), exact values in the field where it cannot decide (counted). Ties
//! are broken as the materialised route breaks them — by the list order of the vertices
//! (wrench vertex, then lexicographic), then by the inequality — so the result does not
//! depend on the order in which solutions arrive.
//!
//! Per touched contact a solution costs O(1) interval operations per inequality (O(N) for
//! an N-sided pyramid); contacts a solution does not touch carry the preload alone, which
//! [`super::Excluding`] and per-contact constants account for once.
//!
//! Layout: this file holds the type, `State`, with its fold (`add`) and the per-contact
//! results; the ends of the preload-scale set are in `state/ends.rs`, the least slacks in
//! `state/least.rs`, and the merge in `state/merge.rs`, which goes through the fold's own
//! comparisons (`worst_precedes`, `offer_end`, `keep_least`) — what breaks ties alike
//! whatever the order in which solutions arrive.

use super::cone::{slack, slack_sign, tangential, ConeFilter, ConeModel};
use super::excluding::Excluding;
use polybound_exact::OrderedField;
use polybound_kernel::{Interval, Stream, Sv};
use std::cmp::Ordering;

mod ends;
mod least;
mod merge;
pub use ends::End;
pub use least::Least;

/// A contact's constants.
#[derive(Clone, Debug)]
pub struct ContactCtx<F> {
    pub cone: ConeModel<F>,
    pub filter: ConeFilter,
    /// The preload α (the contact's coordinates, normal last) and its enclosures.
    pub a: Vec<F>,
    pub ai: [Interval; 3],
    /// κ of the contact's coordinates (y_j = κ_j · N_j/D).
    pub kappa: [Interval; 3],
    /// Per inequality that is linear in the force: slack(a + y) = s_a + Σ_c coef_c · N_c/D
    /// (κ folded into coef), as (s_a, coef); `None` for the circle and the frictionless
    /// contact's tangential equality (constant: y has no tangential part there).
    pub lin: Vec<Option<(Interval, [Interval; 3])>>,
    /// The tangential measure ρ_u y_u² + ρ_v y_v² as t_u (N_u/D)² + t_v (N_v/D)².
    pub tcoef: [Interval; 2],
    /// μ²κ_n² (the circle's normal term in N_n/D).
    pub ncoef: Interval,
    /// The preload is not 0 here (else λ does not act and only the verdict matters).
    pub loaded: bool,
    pub nq: usize,
    /// Per inequality: the slack's sign at the preload alone, its value (linear ones) and
    /// enclosures of the value and of its reciprocal.
    pub base_sign: Vec<Ordering>,
    pub base_fails: u32,
    pub sa: Vec<Option<F>>,
    pub inv_sa: Vec<Interval>,
    /// Slack values may be compared (false for a pyramid whose √ρ is outside F).
    pub comparable: bool,
    /// The circle's constants (circular cones with a preload).
    pub circle: Option<super::circle::CircleConst>,
    /// No normal preload: f_n ≥ 0 fails exactly where y_n < 0, and its worst violation is
    /// the least y_n — `min_n`, which then needs no separate tracking (and a contact whose
    /// least y_n is negative needs no slip comparisons: a separation outranks them).
    pub normal_unloaded: bool,
}

/// Everything the fold reads.
pub struct Ctx<'a, F, const W: usize> {
    pub s: &'a Stream<W>,
    pub contacts: Vec<ContactCtx<F>>,
    /// Track the least slack of every linear inequality (the preload synthesis'
    /// requirements, [`super::StreamOptions::least_slacks`]).
    pub track_least: bool,
}

/// Coordinates per contact for wrench dimension W: 2 (t, n) in the plane (W = 3), 3
/// (u, v, n) in space (W = 6) — a constant, so that the contact of a coordinate is a shift
/// or a multiplication, not a division.
pub const fn per_contact(w: usize) -> usize {
    w / 3 + 1
}

impl<F: OrderedField, const W: usize> Ctx<'_, F, W> {
    pub const PER: usize = per_contact(W);

    /// The exact force change at contact i (its coordinates), from the solution's exact
    /// values (computed once per solution and kept in `cache`).
    fn exact_y(&self, v: &Sv<W>, i: usize, cache: &mut Option<Vec<(u32, F)>>) -> Vec<F> {
        let vals = cache.get_or_insert_with(|| self.s.exact_values::<F>(v));
        let first = (i * Self::PER) as u32;
        let mut y = vec![F::zero(); Self::PER];
        for (j, x) in vals.iter() {
            if *j >= first && *j < first + Self::PER as u32 {
                y[(*j - first) as usize] = x.clone();
            }
        }
        y
    }

    /// Whether u and v give contact i the same force: one solution
    /// (`Stream::same_solution`, from the supports alone), or the same support there and
    /// equal coordinates (`Stream::cmp_value`, filter first, exact where it cannot decide).
    /// Every value the fold derives at contact i (slacks, the tangential measure, the ends
    /// of the preload-scale sets) is a function of that force, so such a pair is a tie
    /// decided without exact field values; degenerate vertices and structured layouts
    /// give many.
    pub(super) fn same_force(&self, i: usize, u: &Sv<W>, v: &Sv<W>) -> bool {
        if self.s.same_solution(u, v) {
            return true;
        }
        let per = Self::PER as u32;
        let first = i as u32 * per;
        let at = |s: &Sv<W>, j: u32| s.idx[..s.len as usize].iter().position(|&x| x == j);
        (first..first + per).all(|j| match (at(u, j), at(v, j)) {
            (None, None) => true,
            (Some(a), Some(b)) => self.s.cmp_value(u, a, v, b) == Ordering::Equal,
            _ => false,
        })
    }

    fn exact_f(&self, v: &Sv<W>, i: usize, cache: &mut Option<Vec<(u32, F)>>) -> Vec<F> {
        let c = &self.contacts[i];
        self.exact_y(v, i, cache)
            .into_iter()
            .zip(&c.a)
            .map(|(y, a)| y + a)
            .collect()
    }
}

/// A kept vertex and the support position of the coordinate it is kept for.
#[derive(Clone, Copy, Debug)]
pub struct Slot<const W: usize> {
    pub sv: Sv<W>,
    pub t: u8,
}

/// A kept vertex with a derived value: its enclosure and, once computed, its exact value.
#[derive(Clone, Debug)]
pub struct Derived<F, const W: usize> {
    pub sv: Sv<W>,
    pub t: u8,
    pub approx: Interval,
    pub exact: Option<F>,
}

/// The worst violation by a touching vertex: class (0 separation, 1 slip), inequality,
/// vertex, the slack's enclosure and (once computed) exact value (`Some(None)`: outside F).
#[derive(Clone, Debug)]
pub struct Worst<F, const W: usize> {
    pub class: u8,
    pub q: u8,
    pub sv: Sv<W>,
    pub approx: Interval,
    pub exact: Option<Option<F>>,
}

#[derive(Clone, Debug)]
pub struct PerContact<F, const W: usize> {
    /// The least nonzero y_n among the vertices touching it.
    pub min_n: Option<Slot<W>>,
    /// The greatest nonzero tangential measure.
    pub max_t: Option<Derived<F, W>>,
    pub worst: Option<Worst<F, W>>,
    /// Per inequality (index q; empty unless tracked): the least slack among the touching
    /// vertices.
    pub least: Vec<Option<Least<F, W>>>,
}

#[derive(Clone, Debug)]
pub struct State<F, const W: usize> {
    pub count: usize,
    /// Σ over vertices of (failing triples − failing triples of the preload alone) on the
    /// contacts they touch.
    pub fail_delta: i64,
    pub coord: Excluding<W>,
    pub contact: Excluding<W>,
    pub per: Vec<PerContact<F, W>>,
    pub lo: Option<End<F, W>>,
    pub hi: Option<End<F, W>>,
    /// Some inequality holds for no λ at some vertex.
    pub infeasible: bool,
}

impl<F: OrderedField, const W: usize> State<F, W> {
    pub fn new(k: usize, per: usize) -> Self {
        State {
            count: 0,
            fail_delta: 0,
            coord: Excluding::empty(1),
            contact: Excluding::empty(per as u32),
            per: vec![
                PerContact {
                    min_n: None,
                    max_t: None,
                    worst: None,
                    least: Vec::new(),
                };
                k
            ],
            lo: None,
            hi: None,
            infeasible: false,
        }
    }

    pub fn add(&mut self, ctx: &Ctx<'_, F, W>, v: &Sv<W>) {
        let s = ctx.s;
        let per = Ctx::<F, W>::PER;
        self.count += 1;
        self.coord.insert(s, v);
        self.contact.insert(s, v);
        let mut cache: Option<Vec<(u32, F)>> = None;
        let len = v.len as usize;
        let mut t = 0;
        while t < len {
            let i = v.idx[t] as usize / per;
            let first = i * per;
            // The contact's coordinates on the support: positions and N/D enclosures.
            let mut pos: [Option<u8>; 3] = [None; 3];
            let mut qv = [Interval::ZERO; 3];
            while t < len && v.idx[t] as usize / per == i {
                let k = v.idx[t] as usize - first;
                pos[k] = Some(t as u8);
                qv[k] = v.y[t];
                t += 1;
            }
            self.contact_update(ctx, v, i, &pos, &qv, &mut cache);
        }
    }

    /// The running results of contact i for a solution touching it.
    fn contact_update(
        &mut self,
        ctx: &Ctx<'_, F, W>,
        v: &Sv<W>,
        i: usize,
        pos: &[Option<u8>; 3],
        qv: &[Interval; 3],
        cache: &mut Option<Vec<(u32, F)>>,
    ) {
        let per = Ctx::<F, W>::PER;
        let c = &ctx.contacts[i];
        // The tangential measure's enclosure (3-D cones), shared by the extreme and the
        // circle's slack.
        let touches_t = pos[0].is_some() || (per == 3 && pos[1].is_some());
        let tang = if per == 3 && touches_t {
            c.tcoef[0].mul_nonneg(qv[0].sqr()) + c.tcoef[1].mul_nonneg(qv[1].sqr())
        } else {
            Interval::ZERO
        };
        self.extremes(ctx, v, i, pos, tang, cache);
        let mut fails = 0u32;
        let separates = c.normal_unloaded
            && self.per[i]
                .min_n
                .as_ref()
                .is_some_and(|m| ctx.s.support_sign(&m.sv, m.t as usize) == Ordering::Less);
        let mut exact_f: Option<Vec<F>> = None;
        let mut f: Option<[Interval; 3]> = None;
        for q in 0..c.nq {
            if q == 0 && c.normal_unloaded {
                // slack κ_n·N_n/D: its sign is the support's.
                // (the enclosure can straddle 0 when the filter only just decided the sign)
                if pos[per - 1].is_some_and(|t| ctx.s.support_sign(v, t as usize) == Ordering::Less)
                {
                    fails += 1;
                }
                continue;
            }
            let si = match &c.lin[q] {
                Some((s0, co)) => {
                    let mut x = *s0;
                    for k in 0..per {
                        if pos[k].is_some() {
                            x = x + co[k] * qv[k];
                        }
                    }
                    x
                }
                None if q == 1 && matches!(c.cone, ConeModel::Frictionless) => {
                    if c.base_sign[1] == Ordering::Less {
                        fails += 1; // never: the reader refuses a tangential preload there
                    }
                    continue;
                }
                // The circle at a = 0: μ²κ_n² (N_n/D)² − the tangential measure.
                None if !c.loaded => c.ncoef.mul_nonneg(qv[2].sqr()) - tang,
                None => {
                    let fi = f.get_or_insert_with(|| {
                        let mut out = [Interval::ZERO; 3];
                        for k in 0..per {
                            out[k] = c.ai[k] + c.kappa[k] * qv[k];
                        }
                        out
                    });
                    c.filter.slack(&c.cone, q, &fi[..per])
                }
            };
            if ctx.track_least && c.lin[q].is_some() {
                self.offer_least(ctx, i, q, v, si, cache);
            }
            let sign = match si.sign() {
                Some(o) => o,
                None => {
                    let ef = exact_f.get_or_insert_with(|| ctx.exact_f(v, i, cache));
                    slack_sign(&c.cone, q, ef)
                }
            };
            if sign == Ordering::Less {
                fails += 1;
                if !separates {
                    self.offer_worst(ctx, i, (q > 0) as u8, q as u8, v, si, cache);
                }
            }
        }
        if c.loaded {
            self.spans(ctx, v, i, &pos[..per], qv, cache);
        } else if fails > 0 {
            // λ does not act here: a failure is one for every λ.
            self.infeasible = true;
        }
        self.fail_delta += fails as i64 - c.base_fails as i64;
    }

    fn extremes(
        &mut self,
        ctx: &Ctx<'_, F, W>,
        v: &Sv<W>,
        i: usize,
        pos: &[Option<u8>; 3],
        tang: Interval,
        cache: &mut Option<Vec<(u32, F)>>,
    ) {
        let s = ctx.s;
        let per = Ctx::<F, W>::PER;
        let c = &ctx.contacts[i];
        let pc = &mut self.per[i];
        if let Some(tn) = pos[per - 1] {
            let better = match &pc.min_n {
                None => true,
                Some(m) => match s.cmp_value(v, tn as usize, &m.sv, m.t as usize) {
                    Ordering::Less => true,
                    Ordering::Equal => s.cmp_list(v, &m.sv) == Ordering::Less,
                    Ordering::Greater => false,
                },
            };
            if better {
                pc.min_n = Some(Slot { sv: *v, t: tn });
            }
        }
        let touches_t = pos[..per - 1].iter().any(|p| p.is_some());
        if !touches_t || matches!(c.cone, ConeModel::Frictionless) {
            return;
        }
        let linear = per == 2;
        // Planar: compared by the kernel on N_t/D; spatial: the measure's enclosure.
        let approx = tang;
        let t0 = pos[0].unwrap_or(0);
        let better = match &mut pc.max_t {
            None => true,
            Some(m) => {
                let o = if linear {
                    s.cmp_abs_value(v, t0 as usize, &m.sv, m.t as usize)
                } else {
                    match approx.cmp(m.approx) {
                        Some(o) => o,
                        None if ctx.same_force(i, v, &m.sv) => Ordering::Equal,
                        None => {
                            let e = tangential(&c.cone, &ctx.exact_y(v, i, cache));
                            let me = m
                                .exact
                                .get_or_insert_with(|| {
                                    tangential(&c.cone, &ctx.exact_y(&m.sv, i, &mut None))
                                })
                                .clone();
                            e.cmp(&me)
                        }
                    }
                };
                match o {
                    Ordering::Greater => true,
                    Ordering::Equal => s.cmp_list(v, &m.sv) == Ordering::Less,
                    Ordering::Less => false,
                }
            }
        };
        if better {
            pc.max_t = Some(Derived {
                sv: *v,
                t: t0,
                approx,
                exact: None,
            });
        }
    }

    /// The exact slack of a worst candidate (cached).
    fn worst_exact(
        ctx: &Ctx<'_, F, W>,
        i: usize,
        w: &mut Worst<F, W>,
        cache: Option<&mut Option<Vec<(u32, F)>>>,
    ) -> Option<F> {
        if w.exact.is_none() {
            let mut own = None;
            let cache = cache.unwrap_or(&mut own);
            let f = ctx.exact_f(&w.sv, i, cache);
            w.exact = Some(slack(&ctx.contacts[i].cone, w.q as usize, &f));
        }
        w.exact.clone().expect("computed")
    }

    /// Does `cand` come before `cur` (class, slack, list order, inequality)?
    fn worst_precedes(
        ctx: &Ctx<'_, F, W>,
        i: usize,
        cand: &mut Worst<F, W>,
        cand_cache: Option<&mut Option<Vec<(u32, F)>>>,
        cur: &mut Worst<F, W>,
    ) -> bool {
        if cand.class != cur.class {
            return cand.class < cur.class;
        }
        let o = if ctx.contacts[i].comparable {
            match cand.approx.cmp(cur.approx) {
                Some(o) => o,
                None if cand.q == cur.q && ctx.same_force(i, &cand.sv, &cur.sv) => Ordering::Equal,
                None => {
                    let a = Self::worst_exact(ctx, i, cand, cand_cache);
                    let b = Self::worst_exact(ctx, i, cur, None);
                    match (a, b) {
                        (Some(a), Some(b)) => a.cmp(&b),
                        _ => Ordering::Equal,
                    }
                }
            }
        } else {
            Ordering::Equal
        };
        match o {
            Ordering::Less => true,
            Ordering::Greater => false,
            Ordering::Equal => match ctx.s.cmp_list(&cand.sv, &cur.sv) {
                Ordering::Less => true,
                Ordering::Greater => false,
                Ordering::Equal => cand.q < cur.q,
            },
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn offer_worst(
        &mut self,
        ctx: &Ctx<'_, F, W>,
        i: usize,
        class: u8,
        q: u8,
        v: &Sv<W>,
        approx: Interval,
        cache: &mut Option<Vec<(u32, F)>>,
    ) {
        if let Some(cur) = self.per[i].worst.as_ref() {
            // The common outcomes without building a candidate: another class, or slacks
            // the filter orders.
            if class != cur.class {
                if class > cur.class {
                    return;
                }
            } else if ctx.contacts[i].comparable {
                if let Some(o) = approx.cmp(cur.approx) {
                    if o == Ordering::Greater {
                        return;
                    }
                    if o == Ordering::Less {
                        self.per[i].worst = Some(Worst {
                            class,
                            q,
                            sv: *v,
                            approx,
                            exact: None,
                        });
                        return;
                    }
                }
            }
        }
        let mut cand = Worst {
            class,
            q,
            sv: *v,
            approx,
            exact: None,
        };
        let better = match self.per[i].worst.as_mut() {
            None => true,
            Some(cur) => Self::worst_precedes(ctx, i, &mut cand, Some(cache), cur),
        };
        if better {
            self.per[i].worst = Some(cand);
        }
    }
}
