//! A stiffness that realises a vertex of P̄: the proof that a failing vertex is physical.
//!
//! A vertex y of P̄(w) lies in the closed orthant K̄_X of some tope X. Take p strictly inside
//! the cell of −X, so sign(ḡ_j·p) = −X_j. With σ_j = −y_j/(ḡ_j·p) > 0 where y_j ≠ 0 we get
//! y_j = −σ_j ḡ_j·p on the support of y; off the support y_j = 0 needs σ_j = 0, which a
//! stiffness may not be, so σ_j = ε there. The eq.-(25) response y(Σ_ε) → y as ε → 0⁺ (the
//! support's columns are independent, so the limit system has y as its unique solution);
//! we shrink ε = 10⁻¹, 10⁻², … (relative to the smallest σ on the support, so the scale of
//! p does not matter) until the response is within 1 % of y in the max norm, relative to
//! max|y| (absolute when y = 0).
//!
//! σ is reported in α coordinates (V = −ΣḠᵀq̇ on α components). Values outside Q (in a
//! Q(√d) file) are rounded to 15 significant digits, which the 1 % test then covers.

use polybound_exact::{approx_decimal, parse_number, OrderedField, Rational};
use polybound_geometry::linalg::solve_square;
use polybound_geometry::response::response;
use polybound_geometry::topes::{first_conforming_tope, interior_point, interior_point_lp, topes};
use polybound_geometry::{GraspMatrix, SignVector};

/// How small ε may get (10^−MAX_EPSILON_EXPONENT). The response converges to y as ε → 0
/// (exactly: no rounding stops it), but how small ε must be grows with the conditioning of
/// the vertex's basis and of its cell: the benchmark grasps (`benchmark_grasp(k)`, μ = 1/2)
/// need 10⁻⁹ at k = 10, 10⁻¹¹ at k = 20, 10⁻¹⁴ at k = 30, 10⁻¹³ at k = 50, 10⁻¹⁸ at k = 100
/// and 10⁻²⁰ at k = 200 (12, the first cap, left k ≥ 30 without a witness). A rejected ε
/// costs one 3 × 3 solve and a few coordinates, so the cap is generous.
pub const MAX_EPSILON_EXPONENT: u32 = 60;

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StiffnessWitness<F> {
    /// The tope X whose closed orthant holds y (`None` if none was found: a logic error).
    pub tope: Option<SignVector>,
    /// The stiffness found, α coordinates, exact rationals; `None` when no ε worked.
    pub stiffness: Option<Vec<Rational>>,
    /// ε relative to the smallest support stiffness, as 10^−exponent.
    pub epsilon_exponent: Option<u32>,
    /// The eq.-(25) response of `stiffness`.
    pub response: Option<Vec<F>>,
    /// max_j |response_j − y_j|.
    pub distance: Option<F>,
    /// The 1 % tolerance the distance was held to.
    pub tolerance: F,
}

impl<F: OrderedField> StiffnessWitness<F> {
    pub fn found(&self) -> bool {
        self.stiffness.is_some()
    }
}

fn to_rational<F: OrderedField>(v: &F) -> Rational {
    if let Some(r) = v.to_quadratic().as_rational() {
        return r.clone();
    }
    let text = approx_decimal(v, 15);
    parse_number(&text)
        .ok()
        .and_then(|p| p.value.as_rational().cloned())
        .unwrap_or_else(|| Rational::from_i64(1))
}

fn max_abs<F: OrderedField>(v: impl Iterator<Item = F>) -> F {
    v.fold(F::zero(), |m, x| {
        let a = x.abs();
        if a > m {
            a
        } else {
            m
        }
    })
}

/// Finds Σ whose response to `w` is within 1 % of `y` (a point of P̄(w), e.g. a vertex).
///
/// Output-sensitive: the tope is found by the sweep without writing the topes out, the
/// interior point by the LP's 4-row dual when that certifies the answer (else the primal LP:
/// the same point either way), and eq. (25) per ε from Ḡ diag(σ) Ḡᵀ = Σ_supp σ_j ḡ_jḡ_jᵀ +
/// ε (ḠḠᵀ − Σ_supp ḡ_jḡ_jᵀ), O(1) per ε after one O(k) pass. The result equals
/// [`stiffness_witness_reference`]'s.
pub fn stiffness_witness<F: OrderedField>(
    g: &GraspMatrix<F>,
    y: &[F],
    w: &[F; 3],
) -> StiffnessWitness<F> {
    let size = max_abs(y.iter().cloned());
    let hundred = F::from_i64(100);
    let tolerance = if size.is_zero() {
        F::one() / &hundred
    } else {
        size.clone() / &hundred
    };
    let mut out = StiffnessWitness {
        tope: None,
        stiffness: None,
        epsilon_exponent: None,
        response: None,
        distance: None,
        tolerance,
    };
    let signs = SignVector::of(y);
    // The first conforming tope of the sorted list, found without writing the list out.
    let Some(x) = first_conforming_tope(g, &signs) else {
        return out;
    };
    out.tope = Some(x.clone());
    let Some(p) = interior_point(g, &x.negated()) else {
        return out;
    };
    let gp: Vec<F> = g
        .columns
        .iter()
        .map(|c| c[0].clone() * &p[0] + c[1].clone() * &p[1] + c[2].clone() * &p[2])
        .collect();
    // σ on the support of y (positive: sign y_j = X_j = −sign ḡ_j·p).
    let support: Vec<Option<Rational>> = y
        .iter()
        .zip(&gp)
        .map(|(yj, gj)| (!yj.is_zero()).then(|| to_rational(&(-yj.clone() / gj))))
        .collect();
    let smallest = support
        .iter()
        .flatten()
        .min()
        .cloned()
        .unwrap_or_else(|| Rational::from_i64(1));
    let ten = Rational::from_i64(10);
    let sigma_support: Vec<Option<F>> = support
        .iter()
        .map(|s| s.as_ref().map(F::from_rational))
        .collect();
    let gram = SplitGram::new(g, &sigma_support);
    let mut eps = smallest;
    for e in 1..=MAX_EPSILON_EXPONENT {
        eps /= &ten;
        let sigma: Vec<Rational> = support
            .iter()
            .map(|s| s.clone().unwrap_or_else(|| eps.clone()))
            .collect();
        let sigma_f: Vec<F> = sigma.iter().map(F::from_rational).collect();
        let eps_f = F::from_rational(&eps);
        // The response only when it is within the tolerance (first coordinate out of it
        // ends this ε early): the same answer as computing it whole and then testing.
        let Some(resp) = gram.response_within(g, &sigma_f, &eps_f, w, y, &out.tolerance) else {
            continue;
        };
        let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a.clone() - b));
        out.stiffness = Some(sigma);
        out.epsilon_exponent = Some(e);
        out.response = Some(resp);
        out.distance = Some(dist);
        return out;
    }
    out
}

/// [`stiffness_witness`] the direct way (all topes written out, the primal LP for the
/// interior point, eq. (25) from scratch per ε): the reference it is tested against.
pub fn stiffness_witness_reference<F: OrderedField>(
    g: &GraspMatrix<F>,
    y: &[F],
    w: &[F; 3],
) -> StiffnessWitness<F> {
    let size = max_abs(y.iter().cloned());
    let hundred = F::from_i64(100);
    let tolerance = if size.is_zero() {
        F::one() / &hundred
    } else {
        size.clone() / &hundred
    };
    let mut out = StiffnessWitness {
        tope: None,
        stiffness: None,
        epsilon_exponent: None,
        response: None,
        distance: None,
        tolerance,
    };
    let signs = SignVector::of(y);
    let Some(x) = topes(g).into_iter().find(|x| signs.conforms_to(x)) else {
        return out;
    };
    out.tope = Some(x.clone());
    let Some(p) = interior_point_lp(g, &x.negated()) else {
        return out;
    };
    let gp: Vec<F> = g
        .columns
        .iter()
        .map(|c| c[0].clone() * &p[0] + c[1].clone() * &p[1] + c[2].clone() * &p[2])
        .collect();
    // σ on the support of y (positive: sign y_j = X_j = −sign ḡ_j·p).
    let support: Vec<Option<Rational>> = y
        .iter()
        .zip(&gp)
        .map(|(yj, gj)| (!yj.is_zero()).then(|| to_rational(&(-yj.clone() / gj))))
        .collect();
    let smallest = support
        .iter()
        .flatten()
        .min()
        .cloned()
        .unwrap_or_else(|| Rational::from_i64(1));
    let ten = Rational::from_i64(10);
    let mut eps = smallest;
    for e in 1..=MAX_EPSILON_EXPONENT {
        eps /= &ten;
        let sigma: Vec<Rational> = support
            .iter()
            .map(|s| s.clone().unwrap_or_else(|| eps.clone()))
            .collect();
        let sigma_f: Vec<F> = sigma.iter().map(F::from_rational).collect();
        let Some(resp) = response(g, &sigma_f, w) else {
            continue;
        };
        let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a.clone() - b));
        if dist <= out.tolerance {
            out.stiffness = Some(sigma);
            out.epsilon_exponent = Some(e);
            out.response = Some(resp);
            out.distance = Some(dist);
            return out;
        }
    }
    out
}

/// Ḡ diag(σ) Ḡᵀ for σ_j fixed on a support and σ_j = ε elsewhere, split as
/// `support + ε · rest` so that each ε costs O(1) field operations.
struct SplitGram<F> {
    support: [[F; 3]; 3],
    rest: [[F; 3]; 3],
}

impl<F: OrderedField> SplitGram<F> {
    fn new(g: &GraspMatrix<F>, sigma: &[Option<F>]) -> Self {
        let z = || {
            [
                [F::zero(), F::zero(), F::zero()],
                [F::zero(), F::zero(), F::zero()],
                [F::zero(), F::zero(), F::zero()],
            ]
        };
        let (mut support, mut rest) = (z(), z());
        for (c, s) in g.columns.iter().zip(sigma) {
            for a in 0..3 {
                for b in 0..3 {
                    let p = c[a].clone() * &c[b];
                    match s {
                        Some(s) => support[a][b] = support[a][b].clone() + &(p * s),
                        None => rest[a][b] = rest[a][b].clone() + &p,
                    }
                }
            }
        }
        SplitGram { support, rest }
    }

    /// The eq.-(25) response if it exists and is within `tol` of `y` in the max norm.
    fn response_within(
        &self,
        g: &GraspMatrix<F>,
        sigma: &[F],
        eps: &F,
        w: &[F; 3],
        y: &[F],
        tol: &F,
    ) -> Option<Vec<F>> {
        let Some(q) = self.solve(eps, w) else {
            let resp = response(g, sigma, w)?;
            let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a.clone() - b));
            return (dist <= *tol).then_some(resp);
        };
        let r = |j: usize| {
            let c = &g.columns[j];
            -(sigma[j].clone()
                * &(c[0].clone() * &q[0] + c[1].clone() * &q[1] + c[2].clone() * &q[2]))
        };
        // The support first: while ε is too large, those are the coordinates out of the
        // tolerance (off the support the response is O(ε)), so a rejected ε costs O(1)
        // coordinates instead of a scan up to the first support index. Same answer: every
        // coordinate is tested before a response is returned.
        let mut resp: Vec<Option<F>> = vec![None; y.len()];
        let order = (0..y.len())
            .filter(|&j| !y[j].is_zero())
            .chain((0..y.len()).filter(|&j| y[j].is_zero()));
        for j in order {
            let rj = r(j);
            if (rj.clone() - &y[j]).abs() > *tol {
                return None;
            }
            resp[j] = Some(rj);
        }
        Some(
            resp.into_iter()
                .map(|x| x.expect("every coordinate"))
                .collect(),
        )
    }

    /// q with Ḡ diag(σ) Ḡᵀ q = w, if that matrix is nonsingular.
    fn solve(&self, eps: &F, w: &[F; 3]) -> Option<Vec<F>> {
        let k: Vec<Vec<F>> = (0..3)
            .map(|a| {
                (0..3)
                    .map(|b| self.support[a][b].clone() + &(self.rest[a][b].clone() * eps))
                    .collect()
            })
            .collect();
        solve_square(&k, w)
    }
}
