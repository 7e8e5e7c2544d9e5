//! Exact predicates on basic solutions for the consumers of the stream: comparisons of
//! coordinates and of whole solutions in the list order, the sign of a support entry, and
//! exact values — the filter's enclosures first, the exact solver where they cannot decide
//! (docs/kernel.md).

use super::{Stats, Stream, Sv};
use crate::interval::Interval;
use num_traits::Zero;
use std::cmp::Ordering;

/// Exact predicates on basic solutions: the filter first, the exact solver where it cannot
/// decide (counted in [`Stats`]).
impl<const W: usize> Stream<W> {
    /// y_j(u) vs y_j(v) for support entries `tu` of u and `tv` of v of the same coordinate.
    #[inline]
    pub fn cmp_value(&self, u: &Sv<W>, tu: usize, v: &Sv<W>, tv: usize) -> Ordering {
        debug_assert_eq!(u.idx[tu], v.idx[tv]);
        if let Some(o) = u.y[tu].cmp(v.y[tv]) {
            return o;
        }
        self.exact_cmp(u, tu, v, tv, false)
    }

    /// |y_j(u)| vs |y_j(v)| (same coordinate).
    #[inline]
    pub fn cmp_abs_value(&self, u: &Sv<W>, tu: usize, v: &Sv<W>, tv: usize) -> Ordering {
        if let Some(o) = u.y[tu].abs().cmp(v.y[tv].abs()) {
            return o;
        }
        self.exact_cmp(u, tu, v, tv, true)
    }

    #[inline(never)]
    fn exact_cmp(&self, u: &Sv<W>, tu: usize, v: &Sv<W>, tv: usize, abs: bool) -> Ordering {
        if u.exact && v.exact {
            // Integers below 2⁵³: the cross products are exact in i128.
            let (mut a, mut b) = (u.num[tu] as i128, v.num[tv] as i128);
            if abs {
                (a, b) = (a.abs(), b.abs());
            }
            return (a * v.den as i128).cmp(&(b * u.den as i128));
        }
        Stats::bump(&self.stats.exact_comparisons);
        self.solver.cmp(
            (u.r as usize, u.basis(), u.pos[tu] as usize),
            (v.r as usize, v.basis(), v.pos[tv] as usize),
            abs,
        )
    }

    /// κ_j = m_j / d, enclosed: y_j = κ_j · N_j / D.
    #[inline]
    pub fn kappa(&self, j: u32) -> Interval {
        self.prep.kappa[j as usize]
    }

    /// u and v are one solution: the same wrench vertex and the same support. The support's
    /// columns are independent (a subset of a basis), so A_S·y_S = w has one solution
    /// (docs/kernel.md, "One support, one solution"): a vertex met again through another
    /// basis of a degenerate vertex costs no exact comparison.
    #[inline]
    pub fn same_solution(&self, u: &Sv<W>, v: &Sv<W>) -> bool {
        u.r == v.r && u.support() == v.support()
    }

    /// The list order: wrench vertex, then lexicographic on the dense y (0 off the support).
    pub fn cmp_list(&self, u: &Sv<W>, v: &Sv<W>) -> Ordering {
        if u.r != v.r {
            return u.r.cmp(&v.r);
        }
        let (mut p, mut q) = (0usize, 0usize);
        let (lu, lv) = (u.len as usize, v.len as usize);
        let mut asked = false;
        while p < lu || q < lv {
            let ju = if p < lu { u.idx[p] } else { u32::MAX };
            let jv = if q < lv { v.idx[q] } else { u32::MAX };
            let o = if ju == jv {
                let o = match u.y[p].cmp(v.y[q]) {
                    Some(o) => o,
                    None => {
                        // Before the first exact comparison (once: the supports do not
                        // change), one solution met twice is equal without any.
                        if !asked {
                            asked = true;
                            if self.same_solution(u, v) {
                                return Ordering::Equal;
                            }
                        }
                        self.exact_cmp(u, p, v, q, false)
                    }
                };
                p += 1;
                q += 1;
                o
            } else if ju < jv {
                p += 1;
                self.support_sign(u, p - 1)
            } else {
                q += 1;
                self.support_sign(v, q - 1).reverse()
            };
            if o != Ordering::Equal {
                return o;
            }
        }
        Ordering::Equal
    }

    /// The sign of support coordinate `t` of `v` (nonzero by definition): from its enclosure,
    /// or, when the enclosure is too wide to exclude 0 (a numerator barely above its error
    /// bound over a poorly conditioned denominator), from the exact solver. y_j = κ_j·N_j/D
    /// with κ_j > 0 and D normalised positive, so the sign is N_j's.
    pub fn support_sign(&self, v: &Sv<W>, t: usize) -> Ordering {
        if let Some(s) = v.y[t].sign() {
            return s;
        }
        Stats::bump(&self.stats.exact_values);
        let (signs, _) = self
            .solver
            .signs_and_quotients(v.r as usize, v.basis())
            .expect("a nonsingular basis");
        signs[v.pos[t] as usize]
    }

    /// The exact coordinates of a basic solution on its support, in the field F.
    pub fn exact_values<F: polybound_exact::OrderedField>(&self, v: &Sv<W>) -> Vec<(u32, F)> {
        Stats::bump(&self.stats.exact_values);
        let s = self.solver.solve(v.r as usize, v.basis()).expect("a basis");
        let d = self.prep.radicand;
        let den: F = crate::exact::surd_value(&s.den, d);
        (0..v.len as usize)
            .map(|t| {
                let j = v.idx[t];
                let (m, w) = self.prep.kappa_exact(j as usize);
                let n = &s.num[v.pos[t] as usize];
                if n.b.is_zero() && s.den.b.is_zero() {
                    // Rational: κ·N/D = (m·N)/(w·D), reduced once.
                    let q = polybound_exact::ratio::new(m * &n.a, w * &s.den.a);
                    return (j, F::from_rational(&q));
                }
                let kappa = F::from_rational(&polybound_exact::ratio::new(m, w));
                let num: F = crate::exact::surd_value(n, d);
                (j, kappa * &num / &den)
            })
            .collect()
    }

    /// The dense exact vector of a basic solution.
    pub fn dense<F: polybound_exact::OrderedField>(&self, v: &Sv<W>) -> Vec<F> {
        let mut y = vec![F::zero(); self.prep.n];
        for (j, x) in self.exact_values::<F>(v) {
            y[j as usize] = x;
        }
        y
    }
}
