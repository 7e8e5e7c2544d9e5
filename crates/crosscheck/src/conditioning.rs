//! How close a case comes to a degeneracy, in the float engine's own units.
//!
//! The float engine (crate doc of `polybound-float`, "Tolerance policy") decides
//! everything by comparing O(1) quantities with ε = `Tolerances::rel`, after bringing the
//! data to *engine units*: torques about the contact centroid in units of the contact
//! spread, unit columns ĝ_j, a unit wrench ŵ. Its decisions are the signs of
//! - |ĝ_a × ĝ_b| (parallel columns),
//! - det(ĝ_a, ĝ_b, ĝ_c) (dependent triples: bases, ranks, and the signs ĝ_c · U in the
//!   tope enumeration, U ∝ ĝ_a × ĝ_b),
//! - det(ŵ, ĝ_b, ĝ_c) (a vanishing coordinate of a basic solution: by Cramer's rule
//!   ŷ_a = −det(ŵ, ĝ_b, ĝ_c) / det(ĝ_a, ĝ_b, ĝ_c)).
//!
//! For each quantity the exact engine's data say, exactly, whether it is zero. The
//! **margin** is the smallest |value| in engine units over the quantities that are
//! exactly nonzero; the exact zeros are counted separately ("structural" degeneracies,
//! which the float engine must recognise through rounding).
//!
//! The **resolution** ρ is how finely f64 can state the data in engine units:
//! u · max(1, max‖p_i‖∞ / L, ‖f‖∞ / ‖Tw‖, |τ| / (L ‖Tw‖)) with u = 2⁻⁵³, L the contact
//! spread and Tw the wrench about the centroid. It is u for data near the origin
//! however large or small they are (scaling is exact in engine units), and grows when
//! the contacts sit far from the origin compared with their spread (a translated grasp:
//! positions 10⁹ + x lose x's last nine digits to rounding before any engine runs).
//!
//! A case is **well-conditioned** when margin ≥ [`WELL_CONDITIONED`] = 10⁻⁴ and
//! ρ ≤ [`RESOLUTION_LIMIT`] = 10⁻¹⁰. Then, with the float engine's ε = 10⁻⁹:
//! every nonzero quantity is at least 10⁵ ε; a basic-solution coordinate, at least
//! margin in size while its zero threshold ε·max(1, |ŷ|∞) is at most ε / margin, is at
//! least margin² / ε = 10 times its threshold; the rounding of the data moves an exact
//! zero by a few ρ < ε, so structural degeneracies stay recognised; and vertices move
//! by about ρ / margin ≤ 10⁻⁶. Every decision of the float engine is the exact one.

use polybound_exact::OrderedField;
use polybound_float::FloatGrasp;
use polybound_geometry::linalg::{cross, det3};
use serde::Serialize;

/// The margin above which a case counts as well-conditioned (see the module doc).
pub const WELL_CONDITIONED: f64 = 1e-4;

/// The largest resolution ρ of a well-conditioned case (see the module doc).
pub const RESOLUTION_LIMIT: f64 = 1e-10;

/// The conditioning of one case.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Conditioning {
    /// Smallest exactly-nonzero decision quantity, in engine units; `None` when there is
    /// none (a zero wrench and no independent pair).
    pub margin: Option<f64>,
    /// Which quantity attains it, e.g. `det(n1,n2,n3)`.
    pub attained_by: String,
    /// Exactly parallel column pairs.
    pub parallel_pairs: usize,
    /// Exactly dependent column triples (with no parallel pair among them).
    pub dependent_triples: usize,
    /// Exactly vanishing det(w, ĝ_b, ĝ_c) over independent pairs (b, c).
    pub wrench_coplanar_pairs: usize,
    /// f64's resolution of the data in engine units (see the module doc).
    pub resolution: f64,
}

/// The limits (least margin, largest resolution) of a well-conditioned case for a float
/// tolerance ε: margin ≥ max(10⁻⁴, 10⁵ ε) and ρ ≤ min(10⁻¹⁰, ε / 10), the module doc's
/// argument at any ε (every nonzero quantity at least 10⁵ ε, rounding well below ε). At
/// the default ε = 10⁻⁹ these are [`WELL_CONDITIONED`] and [`RESOLUTION_LIMIT`]; at an ε
/// near or below f64's rounding (`--tolerance 1e-16`) no case qualifies, since exact
/// degeneracies can then no longer be recognised.
pub fn limits(tolerance: f64) -> (f64, f64) {
    (
        WELL_CONDITIONED.max(1e5 * tolerance),
        RESOLUTION_LIMIT.min(tolerance / 10.0),
    )
}

impl Conditioning {
    /// Well-conditioned for the float engine's default tolerance ε = 10⁻⁹.
    pub fn well_conditioned(&self) -> bool {
        self.well_conditioned_at(1e-9)
    }

    /// Well-conditioned for the float tolerance ε (see [`limits`]).
    pub fn well_conditioned_at(&self, tolerance: f64) -> bool {
        let (least_margin, largest_resolution) = limits(tolerance);
        !matches!(self.margin, Some(m) if m < least_margin) && self.resolution <= largest_resolution
    }

    /// Total number of exact degeneracies.
    pub fn exact_zeros(&self) -> usize {
        self.parallel_pairs + self.dependent_triples + self.wrench_coplanar_pairs
    }
}

/// Column label in the coordinates of docs/format.md ("Conventions"): `t1`, `n1`, ….
pub fn label(j: usize) -> String {
    format!("{}{}", if j & 1 == 0 { 't' } else { 'n' }, j / 2 + 1)
}

/// The float engine's unit columns and unit wrench, recomputed from the f64 data as its
/// `prepare` step documents (centroid, spread, column and wrench normalisation).
pub fn engine_units(g: &FloatGrasp, w: [f64; 3]) -> (Vec<[f64; 3]>, [f64; 3]) {
    let k = g.positions.len() as f64;
    let c = g
        .positions
        .iter()
        .fold([0.0, 0.0], |a, p| [a[0] + p[0] / k, a[1] + p[1] / k]);
    let spread = g
        .positions
        .iter()
        .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
        .fold(0.0, f64::max);
    let spread = if spread > 0.0 { spread } else { 1.0 };
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        if n > 0.0 {
            [v[0] / n, v[1] / n, v[2] / n]
        } else {
            v
        }
    };
    let mut cols = Vec::with_capacity(2 * g.positions.len());
    for (p, n) in g.positions.iter().zip(&g.normals) {
        let q = [(p[0] - c[0]) / spread, (p[1] - c[1]) / spread];
        let t = [n[1], -n[0]];
        for v in [t, *n] {
            cols.push(unit([v[0], v[1], q[0] * v[1] - q[1] * v[0]]));
        }
    }
    let shift = c[0] * w[1] - c[1] * w[0];
    let wr = unit([w[0], w[1], (w[2] - shift) / spread]);
    (cols, wr)
}

/// f64's resolution ρ of the data in engine units (see the module doc).
pub fn resolution(g: &FloatGrasp, w: [f64; 3]) -> f64 {
    let k = g.positions.len() as f64;
    let c = g
        .positions
        .iter()
        .fold([0.0, 0.0], |a, p| [a[0] + p[0] / k, a[1] + p[1] / k]);
    let spread = g
        .positions
        .iter()
        .map(|p| (p[0] - c[0]).hypot(p[1] - c[1]))
        .fold(0.0, f64::max);
    let spread = if spread > 0.0 { spread } else { 1.0 };
    let far = g
        .positions
        .iter()
        .map(|p| p[0].abs().max(p[1].abs()))
        .fold(0.0, f64::max)
        / spread;
    let shift = c[0] * w[1] - c[1] * w[0];
    let tw = [w[0], w[1], (w[2] - shift) / spread];
    let tw_norm = (tw[0] * tw[0] + tw[1] * tw[1] + tw[2] * tw[2]).sqrt();
    let wrench = if tw_norm > 0.0 {
        (w[0].abs().max(w[1].abs()) / tw_norm).max(w[2].abs() / (spread * tw_norm))
    } else {
        0.0
    };
    f64::EPSILON / 2.0 * far.max(wrench).max(1.0)
}

fn fcross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn fdet(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    let x = fcross(b, c);
    a[0] * x[0] + a[1] * x[1] + a[2] * x[2]
}

fn fnorm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

/// The conditioning of a case from its exact columns and wrench (zero tests) and its
/// f64 data (magnitudes in engine units). O(k³) exact determinants.
pub fn conditioning<F: OrderedField>(
    exact_cols: &[[F; 3]],
    exact_w: &[F; 3],
    g: &FloatGrasp,
    w: [f64; 3],
) -> Conditioning {
    let (cols, wr) = engine_units(g, w);
    let n = exact_cols.len();
    let mut out = Conditioning {
        margin: None,
        attained_by: String::new(),
        parallel_pairs: 0,
        dependent_triples: 0,
        wrench_coplanar_pairs: 0,
        resolution: resolution(g, w),
    };
    let consider = |value: f64, what: &dyn Fn() -> String, out: &mut Conditioning| {
        if !matches!(out.margin, Some(m) if value >= m) {
            out.margin = Some(value);
            out.attained_by = what();
        }
    };
    let wrench_zero = exact_w.iter().all(|x| x.is_zero());
    let mut independent = vec![vec![false; n]; n];
    for a in 0..n {
        for b in a + 1..n {
            let zero = cross(&exact_cols[a], &exact_cols[b])
                .iter()
                .all(|x| x.is_zero());
            independent[a][b] = !zero;
            if zero {
                out.parallel_pairs += 1;
                continue;
            }
            let v = fnorm(fcross(cols[a], cols[b]));
            consider(v, &|| format!("|{} x {}|", label(a), label(b)), &mut out);
            if !wrench_zero {
                if det3(exact_w, &exact_cols[a], &exact_cols[b]).is_zero() {
                    out.wrench_coplanar_pairs += 1;
                } else {
                    let v = fdet(wr, cols[a], cols[b]).abs();
                    consider(v, &|| format!("det(w,{},{})", label(a), label(b)), &mut out);
                }
            }
        }
    }
    for a in 0..n {
        for b in a + 1..n {
            if !independent[a][b] {
                continue;
            }
            for c in b + 1..n {
                if !independent[a][c] || !independent[b][c] {
                    continue;
                }
                if det3(&exact_cols[a], &exact_cols[b], &exact_cols[c]).is_zero() {
                    out.dependent_triples += 1;
                } else {
                    let v = fdet(cols[a], cols[b], cols[c]).abs();
                    consider(
                        v,
                        &|| format!("det({},{},{})", label(a), label(b), label(c)),
                        &mut out,
                    );
                }
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cases;
    use polybound_exact::Quadratic;

    #[test]
    fn exact_triangle_has_four_dependent_triples_and_a_large_margin() {
        let c = cases::triangle(None);
        let (gm, w) = c.exact::<Quadratic>().unwrap();
        let (fg, fw) = c.float();
        let cond = conditioning(&gm.columns, &w, &fg, fw);
        assert_eq!(cond.dependent_triples, 4);
        assert_eq!(cond.parallel_pairs, 0);
        assert!(cond.well_conditioned(), "{cond:?}");
    }

    #[test]
    fn limits_follow_the_tolerance() {
        // At the default ε the module doc's constants; 1e5 · 1e-9 = 1e-4 and 1e-9 / 10.
        assert_eq!(limits(1e-9), (WELL_CONDITIONED, RESOLUTION_LIMIT));
        let (m, r) = limits(1e-6);
        assert!((m - 1e-1).abs() < 1e-15 && r == RESOLUTION_LIMIT);
        // ε below f64's rounding u = 1.1e-16: no data are resolved finely enough.
        let c = cases::triangle(None);
        let (gm, w) = c.exact::<Quadratic>().unwrap();
        let (fg, fw) = c.float();
        let cond = conditioning(&gm.columns, &w, &fg, fw);
        assert!(cond.well_conditioned_at(1e-9));
        assert!(!cond.well_conditioned_at(1e-16));
    }

    #[test]
    fn perturbed_triangle_margin_shrinks_with_eps() {
        let margin = |m| {
            let c = cases::triangle(Some(m));
            let (gm, w) = c.exact::<Quadratic>().unwrap();
            let (fg, fw) = c.float();
            let cond = conditioning(&gm.columns, &w, &fg, fw);
            assert_eq!(cond.dependent_triples, 0);
            cond.margin.unwrap()
        };
        let (a, b) = (margin(4), margin(8));
        assert!(a < 1e-3 && b < 1e-7 && b < a, "{a} {b}");
    }

    #[test]
    fn resolution_sees_translation_but_not_scaling() {
        use crate::cases::{scaled, Scaling};
        let rho = |s| {
            let (g, w) = scaled(s).float();
            resolution(&g, w)
        };
        assert!(rho(Scaling::Positions(12)) < 1e-15);
        assert!(rho(Scaling::Positions(-12)) < 1e-15);
        assert!(rho(Scaling::Normals(9)) < 1e-15);
        assert!(rho(Scaling::Translated(6)) < RESOLUTION_LIMIT);
        assert!(rho(Scaling::Translated(9)) > 1e-8);
    }
}
