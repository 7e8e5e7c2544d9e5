//! The cases of a sweep: the fixture files and seeded, generated grasps, among them the
//! near-degenerate families the float engine is expected to get wrong at some point.
//!
//! Every case is exact data (rationals, or Q(√d) for the paper's triangle); the float
//! engine gets the same values rounded to the nearest f64 at its door, by the same
//! conversion the CLI uses ([`polybound_core::floats::to_f64`]). Perturbations such as
//! 10⁻¹⁴ are exact rationals on the exact side.

pub use crate::files::{default_fixtures_dir, fixtures, ring};
use crate::rng::{seed_of, SplitMix64};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Pow;
use polybound_core::floats::to_f64;
use polybound_exact::{parse_number, OrderedField, Quadratic};
use polybound_float::FloatGrasp;
use polybound_geometry::{GraspMatrix, PointContact};
use serde::Serialize;
use std::path::Path;

/// Which population a case belongs to; the report groups and summarises by family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Family {
    /// A file under `fixtures/` (one case per vertex of its wrench set).
    Fixture,
    /// Random rational data in general position (denominators 1000).
    Generic,
    /// Small integers and axis/diagonal normals: many *exact* degeneracies (parallel and
    /// repeated columns, concurrent lines), which f64 must recognise through rounding.
    Grid,
    /// The paper's Example 3 (exactly degenerate arrangement), built with √3.
    Triangle,
    /// Example 3 with n₁ = (ε, 1): every exact degeneracy broken by ε.
    TrianglePerturbed,
    /// Four contacts whose normal lines nearly meet in one point (offset δ).
    Concurrent,
    /// Four contacts with nearly parallel normals (tilt δ).
    Parallel,
    /// A generic grasp with coordinates scaled or translated by 10^±m.
    Scaled,
    /// The benchmarks' ring of small-integer contacts ([`crate::families`], `ring-int`).
    RingInt,
    /// The ring as CAD exports it: millimetres with 4 decimals, unit normals with 6
    /// ([`crate::families`], `ring-cad`).
    RingCad,
    /// The ring in Q(√3), normals at 30° and 60° ([`crate::families`], `ring-sqrt3`).
    RingSqrt3,
}

impl Family {
    pub fn name(self) -> &'static str {
        match self {
            Family::Fixture => "fixture",
            Family::Generic => "generic",
            Family::Grid => "grid",
            Family::Triangle => "triangle",
            Family::TrianglePerturbed => "triangle-perturbed",
            Family::Concurrent => "concurrent",
            Family::Parallel => "parallel",
            Family::Scaled => "scaled",
            Family::RingInt => "ring-int",
            Family::RingCad => "ring-cad",
            Family::RingSqrt3 => "ring-sqrt3",
        }
    }

    /// Families swept over a small parameter (ε or δ), largest first.
    pub fn is_parametrised(self) -> bool {
        matches!(
            self,
            Family::TrianglePerturbed | Family::Concurrent | Family::Parallel
        )
    }
}

/// One grasp and wrench, exactly.
#[derive(Clone, Debug)]
pub struct Case {
    /// Unique, readable: `fixture paper/example3`, `triangle-perturbed eps=1e-8`, ….
    pub id: String,
    pub family: Family,
    /// The family's small parameter as a power of ten exponent (ε = 10⁻ᵐ), if any. The
    /// exact limit of a family (δ = 0) has `param_exp = None` and `limit = true`.
    pub param_exp: Option<u32>,
    /// The unperturbed (exactly degenerate) member of a parametrised family.
    pub limit: bool,
    pub contacts: Vec<PointContact<Quadratic>>,
    pub wrench: [Quadratic; 3],
    /// d when the data live in Q(√d).
    pub radicand: Option<u64>,
}

impl Case {
    pub fn k(&self) -> usize {
        self.contacts.len()
    }

    /// The parameter as printed: `1e-8`, `0` for the limit, empty otherwise.
    pub fn parameter(&self) -> String {
        match (self.param_exp, self.limit) {
            (Some(m), _) => format!("1e-{m}"),
            (None, true) => "0".into(),
            _ => String::new(),
        }
    }

    /// The field's name: `Q` or `Q(sqrt(d))`.
    pub fn field(&self) -> String {
        match self.radicand {
            None => "Q".into(),
            Some(d) => format!("Q(sqrt({d}))"),
        }
    }

    /// The exact data in the field `F` (`None` if a value is not in `F`: pick `F` by
    /// [`Case::radicand`]).
    pub fn exact<F: OrderedField>(&self) -> Option<(GraspMatrix<F>, [F; 3])> {
        let f = |q: &Quadratic| F::from_quadratic(q);
        let contacts: Option<Vec<PointContact<F>>> = self
            .contacts
            .iter()
            .map(|c| {
                Some(PointContact {
                    position: [f(&c.position[0])?, f(&c.position[1])?],
                    normal: [f(&c.normal[0])?, f(&c.normal[1])?],
                })
            })
            .collect();
        let w = [
            f(&self.wrench[0])?,
            f(&self.wrench[1])?,
            f(&self.wrench[2])?,
        ];
        Some((GraspMatrix::new(&contacts?), w))
    }

    /// The unperturbed member of this case's family (ε, δ = 0), for a perturbed case.
    pub fn exact_limit(&self) -> Option<Case> {
        match (self.family, self.param_exp) {
            (Family::TrianglePerturbed, Some(_)) => Some(triangle(None)),
            (Family::Concurrent, Some(_)) => Some(concurrent(None)),
            (Family::Parallel, Some(_)) => Some(parallel(None)),
            _ => None,
        }
    }

    /// The same data rounded to f64, as the CLI's float engine receives them.
    pub fn float(&self) -> (FloatGrasp, [f64; 3]) {
        let v2 = |v: &[Quadratic; 2]| [to_f64(&v[0]), to_f64(&v[1])];
        let g = FloatGrasp {
            positions: self.contacts.iter().map(|c| v2(&c.position)).collect(),
            normals: self.contacts.iter().map(|c| v2(&c.normal)).collect(),
        };
        let w = [
            to_f64(&self.wrench[0]),
            to_f64(&self.wrench[1]),
            to_f64(&self.wrench[2]),
        ];
        (g, w)
    }
}

/// How many cases a sweep runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sweep {
    /// For CI: ε = 10⁻², 10⁻⁴, …, 10⁻¹⁴, k ≤ 8, a few seeds (well under a minute).
    Reduced,
    /// Every power ε = 10⁻¹ … 10⁻¹⁶, k ≤ 12, more seeds and scales.
    Full,
}

/// p/q exactly.
pub fn ratio(p: i64, q: i64) -> Quadratic {
    Quadratic::from_rational(BigRational::new(BigInt::from(p), BigInt::from(q)))
}

/// 10^e exactly (e may be negative).
pub fn pow10(e: i32) -> Quadratic {
    let ten = BigInt::from(10);
    let p: BigInt = Pow::pow(&ten, e.unsigned_abs());
    let one = BigInt::from(1);
    Quadratic::from_rational(if e >= 0 {
        BigRational::new(p, one)
    } else {
        BigRational::new(one, p)
    })
}

fn int(v: i64) -> Quadratic {
    ratio(v, 1)
}

fn contact(p: [Quadratic; 2], n: [Quadratic; 2]) -> PointContact<Quadratic> {
    PointContact {
        position: p,
        normal: n,
    }
}

fn rational_case(
    id: String,
    family: Family,
    param_exp: Option<u32>,
    contacts: Vec<PointContact<Quadratic>>,
    wrench: [Quadratic; 3],
) -> Case {
    Case {
        id,
        family,
        param_exp,
        limit: false,
        contacts,
        wrench,
        radicand: None,
    }
}

/// k contacts with rational data in general position: positions in [−1, 1]², normals
/// with components in [−1, 1] (at least 1/10 in size), the wrench in [−1, 1]³, all with
/// denominator 1000. Exact degeneracies are possible but rare; the report's margin
/// column says how close each case comes to one.
pub fn generic(k: usize, seed: u64) -> Case {
    let mut rng = SplitMix64::new(seed);
    let mut r = || ratio(rng.range(-1000, 1000), 1000);
    let mut contacts = Vec::with_capacity(k);
    for _ in 0..k {
        let p = [r(), r()];
        let n = loop {
            let n = [r(), r()];
            let big = |x: &Quadratic| x.clone().abs() >= ratio(1, 10);
            if big(&n[0]) || big(&n[1]) {
                break n;
            }
        };
        contacts.push(contact(p, n));
    }
    let wrench = loop {
        let w = [r(), r(), r()];
        if w.iter().any(|x| !x.is_zero()) {
            break w;
        }
    };
    rational_case(
        format!("generic k={k} seed={seed:#x}"),
        Family::Generic,
        None,
        contacts,
        wrench,
    )
}

/// The generated grasp the benchmarks use at size k (a fixed seed per k).
pub fn benchmark_grasp(k: usize) -> Case {
    generic(k, seed_of("bench", k as u64, 0))
}

/// Integer positions in [−3, 3]², normals among the 8 axis and diagonal directions,
/// an integer wrench in [−3, 3]³: exact degeneracies everywhere.
pub fn grid(k: usize, index: u64) -> Case {
    let seed = seed_of("grid", k as u64, index);
    let mut rng = SplitMix64::new(seed);
    const DIRS: [(i64, i64); 8] = [
        (1, 0),
        (1, 1),
        (0, 1),
        (-1, 1),
        (-1, 0),
        (-1, -1),
        (0, -1),
        (1, -1),
    ];
    let contacts = (0..k)
        .map(|_| {
            let p = [int(rng.range(-3, 3)), int(rng.range(-3, 3))];
            let (dx, dy) = DIRS[rng.range(0, 7) as usize];
            contact(p, [int(dx), int(dy)])
        })
        .collect();
    let wrench = loop {
        let w = [rng.range(-3, 3), rng.range(-3, 3), rng.range(-3, 3)];
        if w != [0, 0, 0] {
            break w.map(int);
        }
    };
    rational_case(
        format!("grid k={k} #{index}"),
        Family::Grid,
        None,
        contacts,
        wrench,
    )
}

fn sqrt3_half() -> Quadratic {
    parse_number("sqrt(3)/2")
        .expect("the grammar reads sqrt(3)/2")
        .value
}

/// The paper's Example 3: the equilateral triangle held at its side midpoints, normals
/// at the centre, unit torque. With n₁ tilted to (ε, 1) when `eps_exp = Some(m)`
/// (ε = 10⁻ᵐ), which breaks all four exact dependencies of the columns: the normals'
/// concurrency at the centre and the three {t_i, t_j, n_l} at the corners.
pub fn triangle(eps_exp: Option<u32>) -> Case {
    let h = sqrt3_half();
    let half = ratio(1, 2);
    let n1x = match eps_exp {
        None => int(0),
        Some(m) => pow10(-(m as i32)),
    };
    let contacts = vec![
        contact([int(0), int(-1)], [n1x, int(1)]),
        contact([h.clone(), half.clone()], [-h.clone(), -half.clone()]),
        contact([-h.clone(), half.clone()], [h, -half]),
    ];
    let (id, family) = match eps_exp {
        None => ("triangle (Example 3, exact)".to_string(), Family::Triangle),
        Some(m) => (
            format!("triangle-perturbed eps=1e-{m}"),
            Family::TrianglePerturbed,
        ),
    };
    Case {
        id,
        family,
        param_exp: eps_exp,
        limit: false,
        contacts,
        wrench: [int(0), int(0), int(1)],
        radicand: Some(3),
    }
}

/// Four contacts at p_i = d_i with normals −d_i (all four normal lines through the
/// origin), then each contact slid along its tangent by s_i·δ (δ = 10⁻ᵐ, or 0 for the
/// exactly concurrent limit).
pub fn concurrent(delta_exp: Option<u32>) -> Case {
    let dirs = [(5, 1), (-1, 4), (-4, -3), (2, -5)];
    let slide = [1, -2, 3, -1];
    let delta = delta_exp.map_or(int(0), |m| pow10(-(m as i32)));
    let contacts = dirs
        .iter()
        .zip(slide)
        .map(|(&(x, y), s)| {
            let n = [int(-x), int(-y)];
            // t = (n_y, −n_x) = (−y, x)
            let t = [int(-y), int(x)];
            let off = delta.clone() * int(s);
            let p = [
                int(x) + off.clone() * t[0].clone(),
                int(y) + off * t[1].clone(),
            ];
            contact(p, n)
        })
        .collect();
    let wrench = [ratio(1, 3), ratio(-2, 7), ratio(5, 11)];
    let mut c = rational_case(
        format!("concurrent delta={}", delta_label(delta_exp)),
        Family::Concurrent,
        delta_exp,
        contacts,
        wrench,
    );
    c.limit = delta_exp.is_none();
    c
}

/// Two contacts below (y = −1) pushing up and two above (y = 1) pushing down, normals
/// (s_i δ, ±1): nearly parallel (exactly parallel for δ = 0, where the two lower
/// tangents also share one line of action).
pub fn parallel(delta_exp: Option<u32>) -> Case {
    let pos = [(-2, -1), (1, -1), (-1, 1), (2, 1)];
    let up = [1, 1, -1, -1];
    let tilt = [1, -1, 2, -3];
    let delta = delta_exp.map_or(int(0), |m| pow10(-(m as i32)));
    let contacts = (0..4)
        .map(|i| {
            contact(
                [int(pos[i].0), int(pos[i].1)],
                [delta.clone() * int(tilt[i]), int(up[i])],
            )
        })
        .collect();
    let wrench = [ratio(1, 2), int(-1), ratio(1, 3)];
    let mut c = rational_case(
        format!("parallel delta={}", delta_label(delta_exp)),
        Family::Parallel,
        delta_exp,
        contacts,
        wrench,
    );
    c.limit = delta_exp.is_none();
    c
}

fn delta_label(exp: Option<u32>) -> String {
    exp.map_or("0".into(), |m| format!("1e-{m}"))
}

/// How a [`scaled`] case changes the base grasp.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scaling {
    /// Positions × 10^e, torque × 10^e: the same forces on a larger object.
    Positions(i32),
    /// Normals × 10^e: the α's scale by 10^−e.
    Normals(i32),
    /// The wrench × 10^e.
    Wrench(i32),
    /// The whole object moved by (10^e, −10^e), the torque taken about the old origin
    /// moved with it: the same bound, far from the origin.
    Translated(i32),
}

/// A generic 5-contact grasp (a fixed seed) with one scaling applied.
pub fn scaled(s: Scaling) -> Case {
    let base = generic(5, seed_of("scaled", 5, 0));
    let mut contacts = base.contacts.clone();
    let mut w = base.wrench.clone();
    let label = match s {
        Scaling::Positions(e) => {
            let f = pow10(e);
            for c in &mut contacts {
                c.position = c.position.clone().map(|x| x * &f);
            }
            w[2] = w[2].clone() * &f;
            format!("positions x1e{e}")
        }
        Scaling::Normals(e) => {
            let f = pow10(e);
            for c in &mut contacts {
                c.normal = c.normal.clone().map(|x| x * &f);
            }
            format!("normals x1e{e}")
        }
        Scaling::Wrench(e) => {
            let f = pow10(e);
            w = w.map(|x| x * &f);
            format!("wrench x1e{e}")
        }
        Scaling::Translated(e) => {
            let d = [pow10(e), -pow10(e)];
            for c in &mut contacts {
                c.position = [c.position[0].clone() + &d[0], c.position[1].clone() + &d[1]];
            }
            // τ' = τ + d × f
            w[2] = w[2].clone() + d[0].clone() * &w[1] - d[1].clone() * &w[0];
            format!("translated by 1e{e}")
        }
    };
    rational_case(format!("scaled {label}"), Family::Scaled, None, contacts, w)
}

/// Every generated case of a sweep (fixtures are added by the caller).
pub fn generated(sweep: Sweep) -> Vec<Case> {
    let mut out = vec![triangle(None)];
    let exps: Vec<u32> = match sweep {
        Sweep::Reduced => (1..=7).map(|i| 2 * i).collect(),
        Sweep::Full => (1..=16).collect(),
    };
    out.extend(exps.iter().map(|&m| triangle(Some(m))));
    out.push(concurrent(None));
    out.extend(exps.iter().map(|&m| concurrent(Some(m))));
    out.push(parallel(None));
    out.extend(exps.iter().map(|&m| parallel(Some(m))));
    let scale_exps: &[i32] = match sweep {
        Sweep::Reduced => &[6],
        Sweep::Full => &[3, 6, 9, 12],
    };
    for &e in scale_exps {
        for s in [
            Scaling::Positions(e),
            Scaling::Positions(-e),
            Scaling::Normals(e),
            Scaling::Normals(-e),
            Scaling::Wrench(e),
            Scaling::Wrench(-e),
            Scaling::Translated(e),
        ] {
            out.push(scaled(s));
        }
    }
    let (ks, seeds, grids): (Vec<usize>, u64, u64) = match sweep {
        Sweep::Reduced => ((2..=8).collect(), 3, 2),
        Sweep::Full => ((2..=12).collect(), 10, 6),
    };
    for &k in &ks {
        for s in 0..seeds {
            out.push(generic(k, seed_of("generic", k as u64, s)));
        }
    }
    for &k in ks.iter().filter(|&&k| k >= 3) {
        for i in 0..grids {
            out.push(grid(k, i));
        }
    }
    // The data a designer has (the benchmarks' families), up to where the exact report
    // still takes well under a second.
    let ring_ks: &[usize] = match sweep {
        Sweep::Reduced => &[4, 6, 8],
        Sweep::Full => &[4, 6, 8, 10, 12, 16],
    };
    for family in [Family::RingInt, Family::RingCad, Family::RingSqrt3] {
        out.extend(ring_ks.iter().map(|&k| ring(family, k)));
    }
    out
}

/// Fixtures (if a directory is given) followed by the generated cases.
pub fn sweep_cases(sweep: Sweep, fixtures_dir: Option<&Path>) -> Result<Vec<Case>, String> {
    let mut out = match fixtures_dir {
        Some(d) => fixtures(d)?,
        None => Vec::new(),
    };
    out.extend(generated(sweep));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturbation_is_exact() {
        let c = triangle(Some(14));
        let n1x = &c.contacts[0].normal[0];
        assert_eq!(n1x.to_string(), "1/100000000000000");
        assert!(c.exact::<polybound_exact::Rational>().is_none());
        assert!(c.exact::<Quadratic>().is_some());
    }

    #[test]
    fn generation_is_deterministic() {
        let a = generic(6, 42);
        let b = generic(6, 42);
        assert_eq!(a.contacts, b.contacts);
        assert_eq!(a.float().0, b.float().0);
    }

    #[test]
    fn concurrent_limit_has_concurrent_normals() {
        // Normal lines through the origin: p × n = 0 for every contact.
        let c = concurrent(None);
        for pc in &c.contacts {
            let tau =
                pc.position[0].clone() * &pc.normal[1] - pc.position[1].clone() * &pc.normal[0];
            assert!(tau.is_zero());
        }
    }
}
