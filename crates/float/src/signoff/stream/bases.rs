//! The basic solutions of the streaming sign-off: the sparse solution `Sv`, the list order
//! on it (`cmp_sv`, coarsened by `bucket`), and the enumeration of the bases of one wrench
//! vertex with the arithmetic of `basis::basic_solutions` (`fold_bases`; cf.
//! `polybound_kernel::stream`).

use crate::prepare::Prepared;
use crate::signoff::{FloatSetup, FloatVertex};
use crate::vec3::{cross, dot, norm, scale, V3};
use rayon::prelude::*;
use std::cmp::Ordering;

/// A basic solution: wrench vertex, support (ascending, nonzero entries only) with engine
/// values `val` and user values `user`; `basis` the (least) basis producing it; `ord` =
/// r·2³² + [`bucket`], a coarsening of [`cmp_sv`].
#[derive(Clone, Copy, Debug)]
pub(super) struct Sv {
    pub(super) r: u32,
    pub(super) len: u8,
    pub(super) idx: [u32; 3],
    pub(super) val: [f64; 3],
    pub(super) user: [f64; 3],
    pub(super) basis: [u32; 3],
    pub(super) ord: u64,
}

/// The list order: wrench vertex, then lexicographic on the dense engine values (absent =
/// +0; no −0 or NaN reaches here).
pub(super) fn cmp_sv(u: &Sv, v: &Sv) -> Ordering {
    if u.r != v.r {
        return u.r.cmp(&v.r);
    }
    let (mut p, mut q) = (0usize, 0usize);
    let (lu, lv) = (u.len as usize, v.len as usize);
    while p < lu || q < lv {
        let ju = if p < lu { u.idx[p] } else { u32::MAX };
        let jv = if q < lv { v.idx[q] } else { u32::MAX };
        let o = if ju == jv {
            p += 1;
            q += 1;
            u.val[p - 1].total_cmp(&v.val[q - 1])
        } else if ju < jv {
            p += 1;
            u.val[p - 1].total_cmp(&0.0)
        } else {
            q += 1;
            0.0f64.total_cmp(&v.val[q - 1])
        };
        if o != Ordering::Equal {
            return o;
        }
    }
    Ordering::Equal
}

/// The bucket of a vertex among the n coordinates: with a the first index of its support,
/// `a` if ŷ_a < 0, `2n − a` if ŷ_a > 0, `n` for y = 0. Vertices in a smaller bucket come
/// first in the list order.
pub(super) fn bucket(len: u8, idx0: u32, val0: f64, n: usize) -> usize {
    match len {
        0 => n,
        _ if val0 < 0.0 => idx0 as usize,
        _ => 2 * n - idx0 as usize,
    }
}

/// One wrench vertex in engine units, with the shared cross products of the basis loop.
pub(super) struct Wrench {
    prep: Prepared,
    /// −ŵ, as `scale(w, −1)` in `basis::solve_triple`.
    rhs: V3,
    /// −ŵ × ĝ_l per column (`det3(a, rhs, c)` = a · (rhs × c)).
    rhs_x: Vec<V3>,
    /// ĝ_j × (−ŵ) per column (`det3(a, b, rhs)` = a · (b × rhs)).
    x_rhs: Vec<V3>,
    /// s_w / c_j per coordinate (`to_user_units`).
    factor: Vec<f64>,
}

/// The setup's data the passes read.
pub(super) struct Data<'a> {
    pub(super) s: &'a FloatSetup,
    pub(super) eps: f64,
    pub(super) n: usize,
    pub(super) ws: Vec<Wrench>,
    /// |n_i| as `SlackTolerances::new` computes it.
    pub(super) len: Vec<f64>,
    pub(super) f0: Vec<[f64; 2]>,
}

/// Every accepted basic solution of wrench vertex r, folded with rayon over the middle
/// index of the basis. Identical arithmetic to `basis::basic_solutions` (module doc).
/// O(C(2k, 3)) solves.
pub(super) fn fold_bases<A: Send>(
    d: &Data,
    r: usize,
    init: impl Fn() -> A + Sync + Send,
    step: impl Fn(&mut A, &Sv) + Sync + Send,
    merge: impl Fn(A, A) -> A + Sync + Send,
) -> A {
    let w = &d.ws[r];
    let g = &w.prep.cols;
    let n = g.len();
    let eps = d.eps;
    let wrench = w.prep.wrench;
    (1..n.saturating_sub(1))
        .into_par_iter()
        .fold(&init, |mut acc, j| {
            for l in j + 1..n {
                let cbc = cross(g[j], g[l]);
                let na = dot(w.rhs, cbc);
                let (xl, xj) = (w.rhs_x[l], w.x_rhs[j]);
                for (i, gi) in g[..j].iter().enumerate() {
                    let det = dot(*gi, cbc);
                    if det.abs() <= eps {
                        continue;
                    }
                    let yb = [na / det, dot(*gi, xl) / det, dot(*gi, xj) / det];
                    // residual_ok
                    let mut res = wrench;
                    for (&c, &y) in [i, j, l].iter().zip(&yb) {
                        for (ri, gc) in res.iter_mut().zip(g[c]) {
                            *ri += y * gc;
                        }
                    }
                    let size: f64 = yb.iter().map(|y| y.abs()).sum();
                    if !(norm(res) <= eps * size.max(1.0) && yb.iter().all(|y| y.is_finite())) {
                        continue;
                    }
                    // the snap, ζ over the embedded vector (its zeros change no maximum)
                    let zeta = eps * yb.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
                    let mut v = Sv {
                        r: r as u32,
                        len: 0,
                        idx: [0; 3],
                        val: [0.0; 3],
                        user: [0.0; 3],
                        basis: [i as u32, j as u32, l as u32],
                        ord: 0,
                    };
                    for (c, y) in [i, j, l].into_iter().zip(yb) {
                        if y.abs() > zeta {
                            let t = v.len as usize;
                            v.idx[t] = c as u32;
                            v.val[t] = y;
                            v.user[t] = y * w.factor[c] + 0.0;
                            v.len += 1;
                        }
                    }
                    v.ord = ((r as u64) << 32) | bucket(v.len, v.idx[0], v.val[0], n) as u64;
                    step(&mut acc, &v);
                }
            }
            acc
        })
        .reduce(&init, &merge)
}

/// The dense user-unit vertex (`FloatVertex`) of a sparse one.
pub(super) fn dense(d: &Data, v: &Sv) -> FloatVertex {
    let mut y = vec![0.0; d.n];
    for t in 0..v.len as usize {
        y[v.idx[t] as usize] = v.user[t];
    }
    FloatVertex {
        wrench_vertex: v.r as usize,
        basis: v.basis.iter().map(|&b| b as usize).collect(),
        y,
    }
}

pub(super) fn prepare_wrench(prep: Prepared) -> Wrench {
    let rhs = scale(prep.wrench, -1.0);
    let rhs_x = prep.cols.iter().map(|&c| cross(rhs, c)).collect();
    let x_rhs = prep.cols.iter().map(|&c| cross(c, rhs)).collect();
    let factor = prep
        .col_norm
        .iter()
        .map(|&c| prep.wrench_norm / c)
        .collect();
    Wrench {
        prep,
        rhs,
        rhs_x,
        x_rhs,
        factor,
    }
}
