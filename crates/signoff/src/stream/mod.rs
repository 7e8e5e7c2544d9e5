//! The streaming sign-off, one engine for planar and spatial grasps (docs/signoff.md,
//! "The streaming route"; docs/kernel.md).
//!
//! The basic solutions y_B(w_r) of every wrench vertex come from the kernel's
//! [`Stream`] (the filtered, exact basis enumeration, generic over the wrench dimension W)
//! and are folded, as they are produced, into per-contact running results: the least
//! Δα_n, the greatest tangential change (|Δα_t| planar, ρ_u Δα_u² + ρ_v Δα_v² spatial), the
//! worst violation of each closed cone ([`ConeModel`]: the planar linear cone, circular,
//! pyramid, frictionless), the number of failing (vertex, contact, inequality) triples, and
//! the ends of the set of preload scales. No vertex list is held: only degenerate solutions
//! (fewer nonzeros than the rank — the only ones several bases produce) are kept, to be
//! counted once. The results are those of the materialised route on the list of distinct
//! vertices ordered by wrench vertex and then lexicographically, ties broken as it breaks
//! them ("the first vertex attaining"); a second enumeration gives the named vertices'
//! positions in that list.
//!
//! Every decision is exact: the kernel's filter first, exact values where it cannot decide
//! ([`StreamStats`] counts those). Work: one pass over the C(n, r) bases per wrench vertex
//! (two with positions), O(1) per touched contact and inequality; memory O(k) besides the
//! degenerate solutions.
//!
//! Layout: this file is the entry point — the public types and `sign_off` with the steps
//! that turn the merged `State` into the report (`finish`, `scale`); the parts with a job of
//! their own are submodules (`cone`, `circle`, `contact` for a contact's constants,
//! `excluding`, `state`, `positions`, `summary`).

mod circle;
mod cone;
mod contact;
mod enclose;
mod excluding;
mod positions;
mod state;
mod summary;

pub use cone::{slack, slack_sign, span, tangential, ConeModel};
pub use enclose::least_slack_bounds;
pub use summary::{summary, StreamSummary};

use crate::span::Span;
use crate::surd::Root;
use contact::{contact_ctx, linear_form};
use polybound_exact::OrderedField;
use polybound_kernel::{Interval, NotPrepared, Prepared, Stats, Stream, Sv};
use state::{ContactCtx, Ctx, State};
use std::cmp::Ordering;
use std::collections::HashMap;

/// A preload requirement from a least slack: max(0, −least), 0 where no vertex gave one.
pub fn requirement<F: OrderedField>(least: Option<&F>) -> F {
    match least {
        Some(x) if x.is_negative() => -x.clone(),
        _ => F::zero(),
    }
}

/// A grasp to sign off: Ḡ by columns (`per` coordinates per contact, normal last), which
/// coordinates may be nonzero, a cone per contact, the preload (α per coordinate, `None`
/// for none) and the wrench vertices.
#[derive(Clone, Debug)]
pub struct StreamSetup<F, const W: usize> {
    pub columns: Vec<[F; W]>,
    pub active: Vec<bool>,
    pub per: usize,
    pub cones: Vec<ConeModel<F>>,
    pub preload: Option<Vec<F>>,
    pub wrenches: Vec<[F; W]>,
}

/// What to compute besides the verdict and the values.
#[derive(Clone, Copy, Debug)]
pub struct StreamOptions {
    /// The named vertices' positions in the full list (a second enumeration).
    pub positions: bool,
    /// Per contact and linear inequality, the least slack(y) over all vertices
    /// ([`StreamSignoff::least_slacks`]): what preload synthesis needs of the vertices.
    pub least_slacks: bool,
}

/// A vertex a result names: wrench vertex, the first basis producing it, its exact
/// coordinates, its 0-based position in the full list (0 without positions).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Named<F> {
    pub wrench: usize,
    pub basis: Vec<usize>,
    pub y: Vec<F>,
    pub index: usize,
}

/// Per contact: the least Δα_n and the greatest tangential change, with the named vertex
/// (index into [`StreamSignoff::named`]) first attaining each.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StreamExtremes<F> {
    pub min_normal: F,
    pub min_normal_at: usize,
    pub tangential: F,
    pub tangential_at: usize,
}

/// A contact's worst violation: the named vertex, the inequality (0 = f_n ≥ 0, then the
/// cone's own, [`ConeModel`]), its slack (`None` outside F) and the contact's total force.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StreamViolation<F> {
    pub vertex: usize,
    pub contact: usize,
    pub inequality: usize,
    pub slack: Option<F>,
    pub force: Vec<F>,
}

/// How often the filter could not decide.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StreamStats {
    /// Bases the stream visited (each one tried by the f64 filter).
    pub bases: u64,
    /// Bases whose signs the filter could not decide, solved exactly.
    pub exact_solves: u64,
    /// Comparisons of coordinates the filter could not decide.
    pub exact_comparisons: u64,
    pub exact_values: u64,
}

/// The streamed sign-off.
#[derive(Clone, Debug)]
pub struct StreamSignoff<F> {
    /// The vertices the results name, in list order.
    pub named: Vec<Named<F>>,
    pub vertex_count: usize,
    pub extremes: Vec<StreamExtremes<F>>,
    pub per_contact: Vec<Option<StreamViolation<F>>>,
    pub violations: usize,
    /// The scales λ ≥ 0 with which λ·preload passes: [least, greatest]; `None` when none.
    pub preload_scale: Option<(Root<F>, Option<Root<F>>)>,
    /// With [`StreamOptions::least_slacks`]: per contact and inequality q, the least
    /// slack_q(y_i) over the vertices touching the contact (`None` where no touching
    /// vertex exists, or the inequality is not linear; every vertex not touching it has
    /// y_i = 0, slack 0). Empty without the option.
    pub least_slacks: Vec<Vec<Option<F>>>,
    pub stats: StreamStats,
}

/// Why the stream does not answer (the materialised route then does).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Declined {
    /// Wrench vertex (0-based) outside the range of Ḡ.
    Unbalanced(usize),
    /// No basis (every column zero), or a case the stream leaves to the materialised route:
    /// a preloaded pyramid whose √ρ is outside the field.
    NotApplicable,
}

type DegMap<const W: usize> = HashMap<(u8, [u32; W]), Vec<Sv<W>>>;

/// Adds a degenerate solution to the set: a point seen before keeps the first basis.
fn deg_insert<const W: usize>(s: &Stream<W>, m: &mut DegMap<W>, v: Sv<W>) {
    let list = m.entry((v.len, v.idx)).or_default();
    for e in list.iter_mut() {
        if s.cmp_list(e, &v) == Ordering::Equal {
            if v.basis() < e.basis() {
                *e = v;
            }
            return;
        }
    }
    list.push(v);
}

/// Signs `setup` off by the stream; [`Declined`] where it does not apply.
pub fn sign_off<F: OrderedField, const W: usize>(
    setup: &StreamSetup<F, W>,
    opts: StreamOptions,
) -> Result<StreamSignoff<F>, Declined> {
    sign_off_beside(setup, opts, |_, _| ()).map(|(r, ())| r)
}

/// [`sign_off`], running `beside` on the named vertices (their `index` not yet set) and the
/// per-contact worst violations while the second enumeration finds the positions: work
/// that needs those results (the stiffness witness) overlaps the enumeration instead of
/// following it.
pub fn sign_off_beside<F: OrderedField, const W: usize, T: Send>(
    setup: &StreamSetup<F, W>,
    opts: StreamOptions,
    beside: impl FnOnce(&[Named<F>], &[Option<StreamViolation<F>>]) -> T + Send,
) -> Result<(StreamSignoff<F>, T), Declined> {
    let per = setup.per;
    let k = setup.cones.len();
    let n = k * per;
    let zero = vec![F::zero(); n];
    let f0 = setup.preload.as_ref().unwrap_or(&zero);
    for (i, c) in setup.cones.iter().enumerate() {
        let loaded = f0[i * per..(i + 1) * per].iter().any(|x| !x.is_zero());
        if loaded && matches!(c, ConeModel::Pyramid { roots: None, .. }) {
            return Err(Declined::NotApplicable);
        }
    }
    let prep = match Prepared::<W>::new(&setup.columns, &setup.active, &setup.wrenches) {
        Ok(p) => p,
        Err(NotPrepared::Unbalanced(r)) => return Err(Declined::Unbalanced(r)),
        Err(NotPrepared::Empty) => return Err(Declined::NotApplicable),
    };
    let rank = prep.rank;
    let s = Stream::new(prep);
    let contacts: Vec<ContactCtx<F>> = (0..k)
        .map(|i| {
            let a = f0[i * per..(i + 1) * per].to_vec();
            let mut kappa = [Interval::ZERO; 3];
            for (c, x) in kappa.iter_mut().enumerate().take(per) {
                *x = s.kappa((i * per + c) as u32);
            }
            contact_ctx(&setup.cones[i], a, kappa)
        })
        .collect();
    assert_eq!(per, state::per_contact(W), "coordinates per contact");
    let ctx = Ctx {
        s: &s,
        contacts,
        track_least: opts.least_slacks,
    };
    let mut state: State<F, W> = State::new(k, per);
    let mut degenerate: Vec<Vec<Sv<W>>> = Vec::new();
    for ri in 0..setup.wrenches.len() {
        let (st, deg) = s.fold(
            ri,
            || (State::new(k, per), DegMap::<W>::new()),
            |acc, v| {
                if (v.len as usize) < rank {
                    deg_insert(&s, &mut acc.1, *v);
                } else {
                    acc.0.add(&ctx, v);
                }
            },
            |mut x, y| {
                x.0 = x.0.merge(&ctx, y.0);
                for (_, list) in y.1 {
                    for v in list {
                        deg_insert(&s, &mut x.1, v);
                    }
                }
                x
            },
        );
        state = state.merge(&ctx, st);
        let mut deg: Vec<Sv<W>> = deg.into_values().flatten().collect();
        deg.sort_by(|a, b| s.cmp_list(a, b));
        for v in &deg {
            state.add(&ctx, v);
        }
        degenerate.push(deg);
    }
    if state.count == 0 {
        return Err(Declined::NotApplicable);
    }
    finish(setup, &ctx, state, &degenerate, opts, beside)
}

fn finish<F: OrderedField, const W: usize, T: Send>(
    setup: &StreamSetup<F, W>,
    ctx: &Ctx<'_, F, W>,
    mut state: State<F, W>,
    degenerate: &[Vec<Sv<W>>],
    opts: StreamOptions,
    beside: impl FnOnce(&[Named<F>], &[Option<StreamViolation<F>>]) -> T + Send,
) -> Result<(StreamSignoff<F>, T), Declined> {
    let s = ctx.s;
    let per = Ctx::<F, W>::PER;
    let k = setup.cones.len();
    let least = state.coord.least().expect("a vertex");
    let value = |v: &Sv<W>, t: usize| -> F {
        let j = v.idx[t];
        s.exact_values::<F>(v)
            .into_iter()
            .find(|(x, _)| *x == j)
            .expect("on the support")
            .1
    };
    // Extremes, as (value, vertex).
    let mut targets: Vec<Sv<W>> = vec![least];
    let mut ext_raw: Vec<((F, Sv<W>), (F, Sv<W>))> = Vec::with_capacity(k);
    for i in 0..k {
        let jn = (i * per + per - 1) as u32;
        let zn = state.coord.missing(jn);
        let pc = &state.per[i];
        let mn = match (pc.min_n, zn) {
            // The sign exactly: the enclosure can straddle 0 for a value the filter decided.
            (Some(m), _) if s.support_sign(&m.sv, m.t as usize) == Ordering::Less => {
                (value(&m.sv, m.t as usize), m.sv)
            }
            (_, Some(z)) => (F::zero(), z),
            (Some(m), None) => (value(&m.sv, m.t as usize), m.sv),
            (None, None) => return Err(Declined::NotApplicable),
        };
        let mt = match &pc.max_t {
            Some(m) => {
                let y: Vec<F> = {
                    let d = s.dense::<F>(&m.sv);
                    d[i * per..(i + 1) * per].to_vec()
                };
                (tangential(&setup.cones[i], &y), m.sv)
            }
            None => (F::zero(), least),
        };
        targets.push(mn.1);
        targets.push(mt.1);
        ext_raw.push((mn, mt));
    }
    // Worst violation per contact: touching vertices against the preload alone at the first
    // vertex not touching the contact.
    // Per contact: (inequality, its slack, kind, the vertex) of the worst violation.
    #[allow(clippy::type_complexity)]
    let mut per_raw: Vec<Option<(u8, Option<F>, u8, Sv<W>)>> = Vec::with_capacity(k);
    for i in 0..k {
        let c = &ctx.contacts[i];
        let separation = if c.normal_unloaded {
            state.per[i]
                .min_n
                .filter(|m| s.support_sign(&m.sv, m.t as usize) == Ordering::Less)
                .map(|m| {
                    (
                        0u8,
                        Some(value(&m.sv, m.t as usize) + &c.a[per - 1]),
                        0u8,
                        m.sv,
                    )
                })
        } else {
            None
        };
        let tracked = state.per[i].worst.take().map(|w| {
            let f: Vec<F> = {
                let d = s.dense::<F>(&w.sv);
                d[i * per..(i + 1) * per]
                    .iter()
                    .zip(&c.a)
                    .map(|(y, a)| y.clone() + a)
                    .collect()
            };
            (w.class, slack(&c.cone, w.q as usize, &f), w.q, w.sv)
        });
        let touch = separation.or(tracked);
        let alone = state.contact.missing(i as u32).and_then(|z| {
            let mut best: Option<(u8, Option<F>, u8, Sv<W>)> = None;
            for q in 0..c.nq {
                if c.base_sign[q] == Ordering::Less {
                    let cand = ((q > 0) as u8, c.sa[q].clone(), q as u8, z);
                    let better = match &best {
                        None => true,
                        Some(b) => {
                            cand.0 < b.0
                                || (cand.0 == b.0
                                    && c.comparable
                                    && matches!((&cand.1, &b.1), (Some(x), Some(y)) if x < y))
                        }
                    };
                    if better {
                        best = Some(cand);
                    }
                }
            }
            best
        });
        let pick = match (touch, alone) {
            (Some(t), Some(a)) => {
                let slack_o = if c.comparable {
                    match (&t.1, &a.1) {
                        (Some(x), Some(y)) => x.cmp(y),
                        _ => Ordering::Equal,
                    }
                } else {
                    Ordering::Equal
                };
                let o =
                    t.0.cmp(&a.0)
                        .then(slack_o)
                        .then_with(|| s.cmp_list(&t.3, &a.3))
                        .then(t.2.cmp(&a.2));
                Some(if o == Ordering::Greater { a } else { t })
            }
            (t, a) => t.or(a),
        };
        if let Some(x) = &pick {
            targets.push(x.3);
        }
        per_raw.push(pick);
    }
    targets.sort_by(|a, b| s.cmp_list(a, b));
    targets.dedup_by(|a, b| s.cmp_list(a, b) == Ordering::Equal);
    let pos = |v: &Sv<W>| {
        targets
            .binary_search_by(|t| s.cmp_list(t, v))
            .expect("a target")
    };
    let mut named: Vec<Named<F>> = targets
        .iter()
        .map(|v| Named {
            wrench: v.r as usize,
            basis: v.basis().iter().map(|&j| j as usize).collect(),
            y: s.dense::<F>(v),
            index: 0,
        })
        .collect();
    let extremes = ext_raw
        .into_iter()
        .map(|((mn, vn), (mt, vt))| StreamExtremes {
            min_normal: mn,
            min_normal_at: pos(&vn),
            tangential: mt,
            tangential_at: pos(&vt),
        })
        .collect();
    let per_contact: Vec<Option<StreamViolation<F>>> = per_raw
        .into_iter()
        .enumerate()
        .map(|(i, x)| {
            x.map(|(_, sl, q, v)| {
                let vi = pos(&v);
                let y = &named[vi].y;
                let c = &ctx.contacts[i];
                StreamViolation {
                    vertex: vi,
                    contact: i,
                    inequality: q as usize,
                    slack: sl,
                    force: (0..per).map(|t| c.a[t].clone() + &y[i * per + t]).collect(),
                }
            })
        })
        .collect();
    let (index, aside) = rayon::join(
        || match opts.positions {
            true => positions::positions(s, &targets, degenerate),
            false => vec![0; targets.len()],
        },
        || beside(&named, &per_contact),
    );
    for (v, ix) in named.iter_mut().zip(index) {
        v.index = ix;
    }
    let least_slacks = if opts.least_slacks {
        (0..k)
            .map(|i| {
                (0..ctx.contacts[i].nq)
                    .map(|q| state.least_slack(ctx, i, q))
                    .collect()
            })
            .collect()
    } else {
        Vec::new()
    };
    let base: i64 = ctx.contacts.iter().map(|c| c.base_fails as i64).sum();
    let violations = (state.count as i64 * base + state.fail_delta) as usize;
    let preload_scale = scale(ctx, &mut state);
    let signoff = StreamSignoff {
        named,
        vertex_count: state.count,
        extremes,
        per_contact,
        violations,
        preload_scale,
        least_slacks,
        stats: StreamStats {
            bases: Stats::get(&s.stats.bases),
            exact_solves: Stats::get(&s.stats.exact_solves),
            exact_comparisons: Stats::get(&s.stats.exact_comparisons),
            exact_values: Stats::get(&s.stats.exact_values),
        },
    };
    Ok((signoff, aside))
}

/// The set of preload scales: λ ≥ 0 met with every vertex's set (the kept ends) and, where
/// a contact carries its preload alone at some vertex, with that set.
fn scale<F: OrderedField, const W: usize>(
    ctx: &Ctx<'_, F, W>,
    state: &mut State<F, W>,
) -> Option<(Root<F>, Option<Root<F>>)> {
    if state.infeasible {
        return None;
    }
    let mut set = Span {
        lo: Some(Root::of(F::zero())),
        hi: None,
    };
    let end = |e: &mut Option<state::End<F, W>>, lower: bool| -> Option<Root<F>> {
        let e = e.as_mut()?;
        Some(match e.exact.clone() {
            Some(x) => x,
            None => {
                let i = e.contact as usize;
                let c = &ctx.contacts[i];
                let y: Vec<F> = {
                    let d = ctx.s.dense::<F>(&e.sv);
                    d[i * Ctx::<F, W>::PER..(i + 1) * Ctx::<F, W>::PER].to_vec()
                };
                let sp = span_of(c, e.q as usize, &y).expect("nonempty");
                if lower { sp.lo } else { sp.hi }.expect("finite")
            }
        })
    };
    set = set.meet(&Span {
        lo: end(&mut state.lo, true),
        hi: end(&mut state.hi, false),
    });
    let zero: Vec<F> = vec![F::zero(); Ctx::<F, W>::PER];
    for (i, c) in ctx.contacts.iter().enumerate() {
        if !c.loaded {
            continue;
        }
        if matches!(c.cone, ConeModel::Frictionless) && (!c.a[0].is_zero() || !c.a[1].is_zero()) {
            set = set.meet(&Span {
                lo: None,
                hi: Some(Root::of(F::zero())),
            });
        }
        if state.contact.missing(i as u32).is_some() {
            for q in 0..c.nq {
                if matches!(c.cone, ConeModel::Circular { .. }) && q == 0 {
                    continue;
                }
                if matches!(c.cone, ConeModel::Frictionless) && q == 1 {
                    continue;
                }
                match span_of(c, q, &zero) {
                    None => return None,
                    Some(sp) => set = set.meet(&sp),
                }
            }
        }
    }
    if set.is_empty() {
        return None;
    }
    Some((set.lo.expect("bounded below by 0"), set.hi))
}

fn span_of<F: OrderedField>(c: &ContactCtx<F>, q: usize, y: &[F]) -> Option<Span<F>> {
    span(&c.cone, q, &c.a, y).expect("checked")
}
