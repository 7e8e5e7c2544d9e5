//! A basis's solution from its determinants: the support, the enclosures of the quotients
//! N_i/D and the list-order bucket, from the filter's floats with the proven bound below
//! or from the exact solver's signs and quotients (docs/kernel.md, "The filter's bound").

use super::{Stream, Sv};
use crate::interval::{down, up, Interval};
use crate::prepare::U;
use std::cmp::Ordering;

impl<const W: usize> Stream<W> {
    /// Fills `sv` (whose wrench vertex and basis are set) from exact signs and quotients.
    pub(super) fn finish(&self, sv: &mut Sv<W>, signs: &[Ordering; W], q: &[Interval; W]) {
        let r = self.prep.rank;
        sv.clear();
        sv.exact = false;
        for i in 0..r {
            if signs[i] != Ordering::Equal {
                let t = sv.len as usize;
                sv.idx[t] = sv.basis[i];
                sv.pos[t] = i as u8;
                sv.y[t] = q[i];
                sv.len += 1;
            }
        }
        let first_negative = sv.len > 0 && signs[sv.pos[0] as usize] == Ordering::Less;
        sv.ord = self.ord(sv.r as usize, sv, first_negative);
    }

    /// A basis the filter decided: D ≠ 0 and each N_i zero or of certain sign. The
    /// quotients N_i/D are enclosed with the signs known, so each needs two products.
    #[inline(always)]
    ///
    /// With N ∈ [x − e, x + e], D ∈ [|d| − ed, |d| + ed] (ed < |d|) and q = fl(x·fl(1/|d|)):
    /// |N/D − x/|d|| ≤ (e + |x/|d||·ed)/(|d| − ed) and |x/|d| − q| ≤ 2.01u|x/|d||, so
    ///   |N/D − q| ≤ 3u|q| + 1.02·(e + |q|·ed)·G,   G ≥ 1/(|d| − ed),
    /// where the factor 1.02 also covers the rounding of the bound's own few operations. For
    /// ρ = ed/|d| ≤ 1/2, G = (1/|d|)(1 + 2ρ) (inflated by 4u for its rounding); a larger ρ
    /// takes the slower enclosure by interval division.
    #[allow(clippy::wrong_self_convention)] // `self` holds the per-thread scratch
    pub(super) fn from_floats<const R: usize>(
        &self,
        sv: &mut Sv<W>,
        d: f64,
        ed: f64,
        num: &[f64; W],
        en: &[f64; W],
    ) {
        let r = R;
        let flip = d < 0.0;
        let da = d.abs();
        let inv = 1.0 / da;
        let rho = ed * inv * (1.0 + 4.0 * U);
        if rho > 0.5 {
            return self.from_floats_wide(sv, d, ed, num, en);
        }
        let g = inv * (1.0 + 2.0 * rho) * (1.0 + 4.0 * U) * 1.02;
        let c1 = 3.0 * U + ed * g;
        sv.clear();
        let mut exact = ed == 0.0;
        sv.den = da;
        let sign = if flip { -1.0 } else { 1.0 };
        let mut len = 0usize;
        for i in 0..r {
            let x = sign * num[i];
            if x == 0.0 {
                continue;
            }
            let e = en[i];
            exact &= e == 0.0;
            let q = x * inv;
            let rad = q.abs() * c1 + e * g;
            sv.idx[len] = sv.basis[i];
            sv.pos[len] = i as u8;
            sv.y[len] = Interval {
                lo: down(q - rad),
                hi: up(q + rad),
            };
            sv.num[len] = x;
            len += 1;
        }
        sv.len = len as u8;
        sv.exact = exact;
        let first_negative = len > 0 && sv.num[0] < 0.0;
        sv.ord = self.ord(sv.r as usize, sv, first_negative);
    }

    /// [`Stream::from_floats`] by interval division, for |d| within a factor 2 of its bound.
    #[inline(never)]
    #[allow(clippy::wrong_self_convention)] // as from_floats
    fn from_floats_wide(&self, sv: &mut Sv<W>, d: f64, ed: f64, num: &[f64; W], en: &[f64; W]) {
        let r = self.prep.rank;
        let flip = d < 0.0;
        let da = d.abs();
        let di = Interval::around(da, ed).recip().expect("|D| > bound");
        let mut signs = [Ordering::Equal; W];
        let mut q = [Interval::ZERO; W];
        for i in 0..r {
            let x = if flip { -num[i] } else { num[i] };
            if x != 0.0 {
                signs[i] = if x > 0.0 {
                    Ordering::Greater
                } else {
                    Ordering::Less
                };
                q[i] = Interval::around(x, en[i]) * di;
            }
        }
        self.finish(sv, &signs, &q);
    }

    /// [`Sv::ord`].
    #[inline(always)]
    fn ord(&self, ri: usize, sv: &Sv<W>, first_negative: bool) -> u64 {
        let n = self.prep.n as u64;
        let bucket = match sv.len {
            0 => n,
            _ if first_negative => sv.idx[0] as u64,
            _ => 2 * n - sv.idx[0] as u64,
        };
        ((ri as u64) << 32) | bucket
    }
}
