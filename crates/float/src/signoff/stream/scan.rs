//! Pass 1 of the streaming sign-off (`Scan`): the load scale and a vertex attaining it, the
//! declines, the count of nondegenerate solutions and the degenerate solutions, and the
//! materialised merge on each group of degenerate solutions (`merge_group`).

use super::bases::{cmp_sv, Data, Sv};
use std::collections::HashMap;

/// ζ of a snapped solution, as `merge_with_bases` computes it: ε·max(1, |ŷ|∞).
fn zeta(v: &Sv, eps: f64) -> f64 {
    eps * v.val[..v.len as usize]
        .iter()
        .fold(1.0_f64, |m, x| m.max(x.abs()))
}

/// Does this solution fall in a window where the routes could differ (module doc)?
fn declines(v: &Sv, eps: f64) -> bool {
    let z = zeta(v, eps);
    (0..v.len as usize).any(|t| {
        let u = v.user[t];
        v.val[t].abs() <= 2.0 * z || !u.is_finite() || u == 0.0
    })
}

/// Hash key of a solution's value: wrench vertex, support and value bits.
type DegKey = (u32, u8, [u32; 3], [u64; 3]);

fn deg_key(v: &Sv) -> DegKey {
    (v.r, v.len, v.idx, v.val.map(f64::to_bits))
}

/// Pass 1: the load scale (and one vertex attaining it), the declines, the count of
/// nondegenerate solutions, and the degenerate solutions (one per value, least basis).
#[derive(Default)]
pub(super) struct Scan {
    pub(super) decline: bool,
    pub(super) nondegenerate: usize,
    /// ω: the largest ζ of all solutions (the route's merge window).
    pub(super) omega: f64,
    pub(super) load: Option<(f64, Sv)>,
    pub(super) degenerate: HashMap<DegKey, Sv>,
}

impl Scan {
    pub(super) fn physical(d: &Data, v: &Sv) -> f64 {
        (0..v.len as usize)
            .map(|t| d.len[v.idx[t] as usize / 2] * v.user[t].abs())
            .fold(0.0, f64::max)
    }
    pub(super) fn fold_load(&mut self, x: f64, v: &Sv) {
        if self.load.is_none_or(|(m, _)| x > m) {
            self.load = Some((x, *v));
        }
    }
    pub(super) fn add(&mut self, d: &Data, v: &Sv) {
        self.omega = self.omega.max(zeta(v, d.eps));
        if declines(v, d.eps) {
            self.decline = true;
            return;
        }
        if v.len < 3 {
            let e = self.degenerate.entry(deg_key(v)).or_insert(*v);
            if v.basis < e.basis {
                e.basis = v.basis;
            }
        } else {
            self.nondegenerate += 1;
            self.fold_load(Self::physical(d, v), v);
        }
    }
    pub(super) fn merge(mut self, o: Scan) -> Scan {
        self.decline |= o.decline;
        self.nondegenerate += o.nondegenerate;
        self.omega = self.omega.max(o.omega);
        if let Some((x, v)) = o.load {
            self.fold_load(x, &v);
        }
        for (key, v) in o.degenerate {
            let e = self.degenerate.entry(key).or_insert(v);
            if v.basis < e.basis {
                e.basis = v.basis;
            }
        }
        self
    }
}

/// The materialised merge on one group of degenerate solutions (same wrench vertex and
/// support): lexicographic order, ties by basis (the enumeration order); p joins the latest
/// kept q with q₁ ≥ p₁ − ω (ω the largest ζ of all solutions, as the route computes it; it
/// never binds but at the last ulp) within max(ζp, ζq) in every coordinate; a cluster
/// keeps its first value and its least basis. O(g²) for a group of g distinct values (a
/// handful in practice).
pub(super) fn merge_group(mut group: Vec<Sv>, eps: f64, omega: f64) -> Vec<Sv> {
    group.sort_by(|a, b| cmp_sv(a, b).then(a.basis.cmp(&b.basis)));
    let first = |v: &Sv| {
        if v.len > 0 && v.idx[0] == 0 {
            v.val[0]
        } else {
            0.0
        }
    };
    let mut kept: Vec<Sv> = Vec::new();
    for p in group {
        let zp = zeta(&p, eps);
        let hit = kept.iter_mut().rev().find(|q| {
            let z = zp.max(zeta(q, eps));
            first(q) >= first(&p) - omega
                && (0..p.len as usize).all(|t| (q.val[t] - p.val[t]).abs() <= z)
        });
        match hit {
            Some(q) => q.basis = q.basis.min(p.basis),
            None => kept.push(p),
        }
    }
    kept
}
