//! Closed friction cones of a three-dimensional contact, decided exactly in the field of
//! the file: circular, an inscribed N-sided pyramid, or frictionless.
//!
//! # Coordinates
//! A contact force is f = α_u u + α_v v + α_n n with the frame (u, v, n) as given:
//! mutually orthogonal, nonzero, not necessarily unit (docs/spatial.md). Then
//! n·f = α_n |n|², u·f = α_u |u|², v·f = α_v |v|², and the force's components along the
//! unit vectors are X = (α_u |u|, α_v |v|, α_n |n|).
//!
//! # Circular cone (docs/math.md fact 7 in α coordinates)
//! The closed cone is f_n ≥ 0 and |f_t| ≤ μ f_n, f_n = n·f/|n| and |f_t|² =
//! (u·f)²/|u|² + (v·f)²/|v|² (u/|u|, v/|v|, n/|n| orthonormal). Substituting the dot
//! products above: f_n = α_n |n| ≥ 0 ⇔ **α_n ≥ 0**, and |f_t|² ≤ μ² f_n² ⇔
//! **α_u²|u|² + α_v²|v|² ≤ μ² α_n² |n|²**. Both sides are in the field (no square root);
//! we divide by |n|² > 0 and test the slack μ²α_n² − (α_u² |u|²/|n|² + α_v² |v|²/|n|²) ≥ 0,
//! so that the tangential term is comparable with μ²α_n².
//!
//! # Frictionless contact
//! α_u = α_v = 0 and α_n ≥ 0. A force change y has y_u = y_v = 0 by construction (the
//! tangential columns are inactive); the equality can fail only for a preload.
//!
//! # Pyramid with N sides (`"friction_pyramid": N`)
//! Inscribed in the circular cone, so that passing the pyramid implies passing the circle
//! (conservative). In the orthonormal frame (û, v̂, n̂) its generators are
//! g_k = μ c_k û + μ s_k v̂ + n̂, k = 0, …, N − 1, with (c_k, s_k) an exact rational point
//! of the unit circle at angle ≈ 2πk/N: for k < N/2, t_k = the nearest multiple of
//! 1/[`TAN_DENOMINATOR`] to tan(πk/N) (computed in integer fixed point, see [`tan_scaled`])
//! and (c_k, s_k) = ((1 − t_k²)/(1 + t_k²), 2t_k/(1 + t_k²)) (the half-angle substitution,
//! which puts every rational t on the circle); (−1, 0) for k = N/2; the mirror image
//! (c_{N−k}, −s_{N−k}) for k > N/2. So g_0 points along +u, and the pyramid is symmetric
//! under v ↦ −v. Every g_k lies on the circular cone's boundary (c_k² + s_k² = 1 exactly).
//!
//! Its faces are the planes through consecutive generators: h_k·X ≥ 0 with
//! h_k = g_k × g_{k+1} / μ = (s_k − s_{k+1}, c_{k+1} − c_k, μ (c_k s_{k+1} − s_k c_{k+1}))
//! (inward: h_k·n̂ = μ sin(θ_{k+1} − θ_k) > 0). Divided by |n| this reads, in α,
//! h_k0 α_u (|u|/|n|) + h_k1 α_v (|v|/|n|) + h_k2 α_n ≥ 0. The verdict is exact even when
//! |u|/|n| is not in the field (a sign of a + b√U + c√V by squaring,
//! [`crate::surd::sign_two_surds`]); values of these slacks — the least preload scale —
//! need |u|/|n| and |v|/|n| in the field ([`Prepared::face_ratios`]). With μ = 0 the faces
//! say (α_u, α_v) = 0 (their normals (h_k0, h_k1) span the plane positively).
//! α_n ≥ 0 is tested too (redundant for μ > 0), so a separation is named as such.
//!
//! Cost: a verdict is O(1) field operations per circular or frictionless contact, O(N) per
//! pyramid; the pyramid's directions are computed once per N (O(N) fixed-point series of
//! O(1) terms each) and cached.

use crate::surd::{exact_sqrt_in, sign_two_surds};
use num_bigint::BigInt;
use num_integer::Integer;
use polybound_exact::{OrderedField, Rational};
use std::cmp::Ordering;
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};

/// A contact's closed friction cone.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Cone<F> {
    /// α_n ≥ 0 and α_u²|u|² + α_v²|v|² ≤ μ²α_n²|n|².
    Circular { mu: F },
    /// The N-sided pyramid inscribed in the circular cone of μ (module doc).
    Pyramid { mu: F, sides: u32 },
    /// α_u = α_v = 0 and α_n ≥ 0.
    Frictionless,
}

impl<F: OrderedField> Cone<F> {
    pub fn mu(&self) -> Option<&F> {
        match self {
            Cone::Circular { mu } | Cone::Pyramid { mu, .. } => Some(mu),
            Cone::Frictionless => None,
        }
    }
}

/// A contact's frame as given: u, v tangents and the inward normal n, mutually orthogonal
/// and nonzero (not necessarily unit).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Frame<F> {
    pub u: [F; 3],
    pub v: [F; 3],
    pub n: [F; 3],
}

fn norm2<F: OrderedField>(a: &[F; 3]) -> F {
    a[0].clone() * &a[0] + a[1].clone() * &a[1] + a[2].clone() * &a[2]
}

impl<F: OrderedField> Frame<F> {
    /// (|u|²/|n|², |v|²/|n|²).
    pub fn ratios_squared(&self) -> [F; 2] {
        let n2 = norm2(&self.n);
        [norm2(&self.u) / &n2, norm2(&self.v) / &n2]
    }
}

/// The inequality of a closed cone that a force violates.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Violated {
    /// α_n ≥ 0 (the contact separates).
    Normal,
    /// α_u = α_v = 0 at a frictionless contact (only a preload can violate it).
    Frictionless,
    /// α_u²|u|² + α_v²|v|² ≤ μ²α_n²|n|² (the contact slips).
    Circular,
    /// Face `face` (0-based, between generators `face` and `face + 1` mod `sides`) of the
    /// inscribed pyramid (the contact leaves the pyramid: it may slip).
    Face { face: u32, sides: u32 },
}

impl Violated {
    /// The inequality as reports print it (the names the certificate uses): `f_n >= 0`,
    /// `|f_t| <= mu*f_n`, `face j` (1-based), `a_u = a_v = 0`.
    pub fn text(self) -> String {
        match self {
            Violated::Normal => "f_n >= 0".into(),
            Violated::Frictionless => "a_u = a_v = 0".into(),
            Violated::Circular => "|f_t| <= mu*f_n".into(),
            Violated::Face { face, .. } => format!("face {}", face + 1),
        }
    }

    /// What a violation means physically.
    pub fn meaning(self) -> String {
        match self {
            Violated::Normal => "the contact separates".into(),
            Violated::Frictionless => {
                "a frictionless contact cannot carry a tangential force".into()
            }
            Violated::Circular => "the contact slips".into(),
            Violated::Face { face, sides } => format!(
                "the force leaves the inscribed {sides}-sided friction pyramid through its face between generators {} and {} (the contact may slip)",
                face + 1,
                (face + 1) % sides + 1
            ),
        }
    }

    /// A separation (f_n < 0) rather than a slip.
    pub fn is_separation(self) -> bool {
        self == Violated::Normal
    }
}

/// `None` when α is inside the closed cone, else the violated inequality: α_n ≥ 0 first,
/// then (frictionless) the tangential equality, then the circle or the first failing
/// pyramid face. Exact in F.
pub fn violation<F: OrderedField>(
    cone: &Cone<F>,
    frame: &Frame<F>,
    alpha: &[F; 3],
) -> Option<Violated> {
    Prepared::new(cone, frame).violation(alpha)
}

/// A cone with its frame's constants computed once: for evaluating many forces.
#[derive(Clone, Debug)]
pub struct Prepared<F> {
    pub cone: Cone<F>,
    /// |u|²/|n|², |v|²/|n|².
    pub ratios_squared: [F; 2],
    /// Pyramid faces h_k (module doc), in X/|n| coordinates; empty otherwise.
    pub faces: Vec<[F; 3]>,
}

impl<F: OrderedField> Prepared<F> {
    pub fn new(cone: &Cone<F>, frame: &Frame<F>) -> Self {
        let faces = match cone {
            Cone::Pyramid { mu, sides } => pyramid_faces(mu, *sides),
            _ => Vec::new(),
        };
        Prepared {
            cone: cone.clone(),
            ratios_squared: frame.ratios_squared(),
            faces,
        }
    }

    /// (α_u²|u|² + α_v²|v|²)/|n|²: the squared tangential force in units of α_n.
    pub fn tangential_squared(&self, alpha: &[F; 3]) -> F {
        alpha[0].clone() * &alpha[0] * &self.ratios_squared[0]
            + alpha[1].clone() * &alpha[1] * &self.ratios_squared[1]
    }

    /// μ²α_n² − (α_u²|u|² + α_v²|v|²)/|n|² (circular cone; ≥ 0 with α_n ≥ 0 is inside).
    pub fn circular_slack(&self, mu: &F, alpha: &[F; 3]) -> F {
        mu.clone() * mu * &alpha[2] * &alpha[2] - self.tangential_squared(alpha)
    }

    /// (|u|/|n|, |v|/|n|) when both are in F (`field_radicand` as in
    /// [`exact_sqrt_in`]); needed for the values of pyramid slacks.
    pub fn face_ratios(&self, field_radicand: Option<u64>) -> Option<[F; 2]> {
        Some([
            exact_sqrt_in(&self.ratios_squared[0], field_radicand)?,
            exact_sqrt_in(&self.ratios_squared[1], field_radicand)?,
        ])
    }

    /// The sign of face `k`'s slack at α, exactly (whether or not |u|/|n| ∈ F).
    pub fn face_sign(&self, k: usize, alpha: &[F; 3]) -> Ordering {
        let h = &self.faces[k];
        sign_two_surds(
            &(h[2].clone() * &alpha[2]),
            &(h[0].clone() * &alpha[0]),
            &self.ratios_squared[0],
            &(h[1].clone() * &alpha[1]),
            &self.ratios_squared[1],
        )
    }

    /// Face `k`'s slack h_k0 α_u ρ_u + h_k1 α_v ρ_v + h_k2 α_n with ρ = `ratios`.
    pub fn face_slack(&self, k: usize, ratios: &[F; 2], alpha: &[F; 3]) -> F {
        let h = &self.faces[k];
        h[0].clone() * &alpha[0] * &ratios[0]
            + h[1].clone() * &alpha[1] * &ratios[1]
            + h[2].clone() * &alpha[2]
    }

    /// Does α fail inequality `q` (as [`Prepared::violation`] would name it)?
    pub fn fails(&self, q: Violated, alpha: &[F; 3]) -> bool {
        match (q, &self.cone) {
            (Violated::Normal, _) => alpha[2].is_negative(),
            (Violated::Frictionless, _) => !alpha[0].is_zero() || !alpha[1].is_zero(),
            (Violated::Circular, Cone::Circular { mu }) => {
                self.circular_slack(mu, alpha).is_negative()
            }
            (Violated::Face { face, .. }, Cone::Pyramid { .. }) => {
                self.face_sign(face as usize, alpha) == Ordering::Less
            }
            _ => false,
        }
    }

    pub fn violation(&self, alpha: &[F; 3]) -> Option<Violated> {
        if alpha[2].is_negative() {
            return Some(Violated::Normal);
        }
        match &self.cone {
            Cone::Frictionless => {
                (!alpha[0].is_zero() || !alpha[1].is_zero()).then_some(Violated::Frictionless)
            }
            Cone::Circular { mu } => self
                .circular_slack(mu, alpha)
                .is_negative()
                .then_some(Violated::Circular),
            Cone::Pyramid { sides, .. } => (0..self.faces.len())
                .find(|&k| self.face_sign(k, alpha) == Ordering::Less)
                .map(|k| Violated::Face {
                    face: k as u32,
                    sides: *sides,
                }),
        }
    }
}

/// The denominator of the rational tangents t_k (module doc).
pub const TAN_DENOMINATOR: i64 = 10_000;

/// π to 60 decimals (a fixed constant: the pyramid must not depend on anything but N).
const PI_DIGITS: &str = "3141592653589793238462643383279502884197169399375105820974944";
/// Fixed-point scale of the series: 10⁵⁰.
const FIXED_DIGITS: u32 = 50;

/// round(tan(πk/N) · TAN_DENOMINATOR) for 0 ≤ 2k < N, in integer fixed point: π from
/// [`PI_DIGITS`], x = πk/N, sin and cos by their Taylor series to 10⁻⁵⁰ (|x| < π/2: the
/// terms fall below that after ~40 terms), then the quotient rounded half up. The error
/// before rounding is far below 10⁻⁴⁰, so the result is the true rounding unless tan(πk/N)
/// lies within that of a half-multiple of 1/TAN_DENOMINATOR — and it is in any case a
/// fixed function of (k, N).
pub fn tan_scaled(k: u32, n: u32) -> BigInt {
    assert!(2 * k < n, "tan_scaled needs πk/N < π/2");
    let scale = BigInt::from(10).pow(FIXED_DIGITS);
    let pi_full: BigInt = PI_DIGITS.parse().expect("digits");
    let pi_scale = BigInt::from(10).pow(PI_DIGITS.len() as u32 - 1);
    // x·scale = π·k/N·scale.
    let x = (pi_full * &scale * BigInt::from(k)).div_floor(&(pi_scale * BigInt::from(n)));
    let (mut sin, mut cos) = (BigInt::from(0), BigInt::from(0));
    // term_j = x^j / j! · scale, alternating into cos (even j) and sin (odd j).
    let mut term = scale.clone();
    let mut j: u32 = 0;
    while term != BigInt::from(0) {
        match j % 4 {
            0 => cos += &term,
            1 => sin += &term,
            2 => cos -= &term,
            _ => sin -= &term,
        }
        j += 1;
        term = (term * &x).div_floor(&(&scale * BigInt::from(j)));
    }
    let d = BigInt::from(TAN_DENOMINATOR);
    // round(sin/cos · d) = ⌊(2·sin·d + cos) / (2·cos)⌋, cos > 0.
    (BigInt::from(2) * sin * d + &cos).div_floor(&(BigInt::from(2) * cos))
}

/// The pyramid's N directions (c_k, s_k), exact rational points of the unit circle in
/// counterclockwise order (module doc). Computed once per N.
pub fn pyramid_directions(sides: u32) -> Vec<[Rational; 2]> {
    static CACHE: OnceLock<Mutex<HashMap<u32, Vec<[Rational; 2]>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(|| Mutex::new(HashMap::new()));
    if let Some(v) = cache.lock().expect("cache").get(&sides) {
        return v.clone();
    }
    let n = sides;
    let point = |k: u32| -> [Rational; 2] {
        let t = Rational::new(tan_scaled(k, n), BigInt::from(TAN_DENOMINATOR));
        let t2 = t.clone() * &t;
        let one = Rational::one();
        let den = one.clone() + &t2;
        [
            (one - &t2) / &den,
            Rational::from_integer(BigInt::from(2)) * &t / &den,
        ]
    };
    let dirs: Vec<[Rational; 2]> = (0..n)
        .map(|k| {
            if 2 * k < n {
                point(k)
            } else if 2 * k == n {
                [-Rational::one(), Rational::zero()]
            } else {
                let [c, s] = point(n - k);
                [c, -s]
            }
        })
        .collect();
    cache.lock().expect("cache").insert(sides, dirs.clone());
    dirs
}

/// The pyramid's generators in the orthonormal frame (û, v̂, n̂): (μc_k, μs_k, 1).
pub fn pyramid_generators<F: OrderedField>(mu: &F, sides: u32) -> Vec<[F; 3]> {
    pyramid_directions(sides)
        .iter()
        .map(|[c, s]| {
            [
                mu.clone() * &F::from_rational(c),
                mu.clone() * &F::from_rational(s),
                F::one(),
            ]
        })
        .collect()
}

/// The faces h_k = g_k × g_{k+1} / μ (module doc), inward normals in the orthonormal frame.
pub fn pyramid_faces<F: OrderedField>(mu: &F, sides: u32) -> Vec<[F; 3]> {
    let d: Vec<[F; 2]> = pyramid_directions(sides)
        .iter()
        .map(|[c, s]| [F::from_rational(c), F::from_rational(s)])
        .collect();
    let n = d.len();
    (0..n)
        .map(|k| {
            let [c0, s0] = &d[k];
            let [c1, s1] = &d[(k + 1) % n];
            [
                s0.clone() - s1,
                c1.clone() - c0,
                mu.clone() * &(c0.clone() * s1 - s0.clone() * c1),
            ]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }
    fn frac(p: i64, q: i64) -> Rational {
        Rational::new(p.into(), q.into())
    }
    fn unit_frame() -> Frame<Rational> {
        Frame {
            u: [r(1), r(0), r(0)],
            v: [r(0), r(1), r(0)],
            n: [r(0), r(0), r(1)],
        }
    }

    #[test]
    fn circular_by_hand() {
        let c = Cone::Circular { mu: frac(1, 2) };
        let f = unit_frame();
        // (3/10, 4/10, 1): |f_t| = 1/2 = μ f_n: on the boundary, inside (closed).
        assert_eq!(violation(&c, &f, &[frac(3, 10), frac(4, 10), r(1)]), None);
        assert_eq!(
            violation(&c, &f, &[frac(3, 10), frac(41, 100), r(1)]),
            Some(Violated::Circular)
        );
        assert_eq!(
            violation(&c, &f, &[r(0), r(0), r(-1)]),
            Some(Violated::Normal)
        );
        assert_eq!(violation(&c, &f, &[r(0), r(0), r(0)]), None, "the apex");
        // Scaled frame: u = (2,0,0), v = (0,6,0), n = (0,0,3) (u × v = 12 e_z = 4n). α =
        // (1, 0, 1): f = (2, 0, 3): |f_t| = 2, μ f_n = 3/2 → slips; α = (3/4, 0, 1): f_t =
        // 3/2 → on the boundary.
        let g = Frame {
            u: [r(2), r(0), r(0)],
            v: [r(0), r(6), r(0)],
            n: [r(0), r(0), r(3)],
        };
        assert_eq!(
            violation(&c, &g, &[r(1), r(0), r(1)]),
            Some(Violated::Circular)
        );
        assert_eq!(violation(&c, &g, &[frac(3, 4), r(0), r(1)]), None);
        // α_v = 1/4: f = (0, 3/2, 3): boundary.
        assert_eq!(violation(&c, &g, &[r(0), frac(1, 4), r(1)]), None);
        assert_eq!(
            violation(&c, &g, &[r(0), frac(26, 100), r(1)]),
            Some(Violated::Circular)
        );
    }

    #[test]
    fn frictionless_by_hand() {
        let f = unit_frame();
        let c = Cone::<Rational>::Frictionless;
        assert_eq!(violation(&c, &f, &[r(0), r(0), r(2)]), None);
        assert_eq!(
            violation(&c, &f, &[r(0), frac(1, 9), r(2)]),
            Some(Violated::Frictionless)
        );
        assert_eq!(
            violation(&c, &f, &[r(1), r(0), r(-2)]),
            Some(Violated::Normal)
        );
    }

    #[test]
    fn tangents_of_known_angles() {
        // tan 0 = 0, tan(π/4) = 1, tan(π/6) = 0.57735…, tan(π/3) = 1.7320508…, tan(π/8) =
        // √2 − 1 = 0.41421356…
        assert_eq!(tan_scaled(0, 7), BigInt::from(0));
        assert_eq!(tan_scaled(1, 4), BigInt::from(10000));
        assert_eq!(tan_scaled(1, 6), BigInt::from(5774));
        assert_eq!(tan_scaled(1, 3), BigInt::from(17321));
        assert_eq!(tan_scaled(1, 8), BigInt::from(4142));
        // tan(31π/64) = cot(π/64) = 20.355467…
        assert_eq!(tan_scaled(31, 64), BigInt::from(203555));
    }

    #[test]
    fn directions_are_on_the_circle_in_counterclockwise_order() {
        for n in 3..=64u32 {
            let d = pyramid_directions(n);
            assert_eq!(d.len(), n as usize);
            assert_eq!(d[0], [r(1), r(0)]);
            for k in 0..n as usize {
                let [c0, s0] = &d[k];
                assert_eq!(c0.clone() * c0 + s0.clone() * s0, r(1), "N = {n}, k = {k}");
                let [c1, s1] = &d[(k + 1) % n as usize];
                // Strictly counterclockwise and less than a half turn: sin > 0.
                assert!(
                    (c0.clone() * s1 - s0.clone() * c1).is_positive(),
                    "N = {n}, k = {k}"
                );
            }
        }
        // N = 4: the axis-aligned square (tan(π/4) = 1 exactly).
        assert_eq!(
            pyramid_directions(4),
            vec![[r(1), r(0)], [r(0), r(1)], [r(-1), r(0)], [r(0), r(-1)]]
        );
    }
}
