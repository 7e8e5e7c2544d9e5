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
//!
//! Planar and spatial alike. The tope and p: in the plane the first tope of the sorted
//! list that y conforms to (the great-circle sweep) and its interior point by the LP's dual;
//! in any dimension ([`cell_of`]) p from exact LPs: strictly on the side −sign(y_j) of
//! every support hyperplane (s ḡ_j·p ≥ 1), then, in order, strictly on one side of every
//! other hyperplane that p lies on (the positive side when the LP allows it) — every
//! hyperplane through p meets the open cell, so one side always remains — and X is
//! −sign(ḡ·p). An inactive coordinate (a frictionless contact's tangential one) gets σ = 0:
//! it transmits no force.

use polybound_exact::BigInt;
use polybound_exact::{approx_decimal, parse_number, OrderedField, Rational};
use polybound_geometry::incremental::strict_point;
use polybound_geometry::linalg::{integer_row, solve_integer_unreduced, solve_square};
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

    /// Nothing found yet for the point y, with its tolerance: 1 % of max|y| (of 1 when
    /// y = 0).
    fn unfound(y: &[F]) -> Self {
        let size = max_abs(y.iter().cloned());
        let hundred = F::from_i64(100);
        let tolerance = if size.is_zero() {
            F::one() / &hundred
        } else {
            size / &hundred
        };
        StiffnessWitness {
            tope: None,
            stiffness: None,
            epsilon_exponent: None,
            response: None,
            distance: None,
            tolerance,
        }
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
pub fn stiffness_witness<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    y: &[F],
    w: &[F; W],
) -> StiffnessWitness<F> {
    stiffness_witness_of(g, y, w, &[])
}

/// [`stiffness_witness`] for a vertex `y` produced by `basis`: W columns in a basis are W
/// independent columns, so rank(Ḡ) = W and every row of Ḡ is independent — the rows are
/// then not searched for (the same rows [`GraspMatrix::independent_rows`] finds, without
/// its row reduction). Any other basis (or none) changes nothing.
pub fn stiffness_witness_of<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    y: &[F],
    w: &[F; W],
    basis: &[usize],
) -> StiffnessWitness<F> {
    let mut out = StiffnessWitness::unfound(y);
    let Some((x, p)) = cell_of(g, y) else {
        return out;
    };
    out.tope = Some(x);
    let Some(p) = p else {
        return out;
    };
    let gp: Vec<F> = g.columns.iter().map(|c| dot(c, &p)).collect();
    let (support, smallest) = support_stiffness(y, &gp);
    let ten = Rational::from_i64(10);
    let sigma_support: Vec<Option<F>> = support
        .iter()
        .map(|s| s.as_ref().map(F::from_rational))
        .collect();
    let mut gram = SplitGram::new(g, &sigma_support, basis.len() == W);
    gram.integer = IntegerGram::new(g, &gram, &smallest, w);
    let mut eps = smallest;
    for e in 1..=MAX_EPSILON_EXPONENT {
        eps /= &ten;
        let sigma: Vec<Rational> = support
            .iter()
            .zip(&g.active)
            .map(|(s, &active)| match s {
                Some(s) => s.clone(),
                None if active => eps.clone(),
                None => Rational::from_i64(0),
            })
            .collect();
        let sigma_f: Vec<F> = sigma.iter().map(F::from_rational).collect();
        let eps_f = F::from_rational(&eps);
        // The response only when it is within the tolerance (first coordinate out of it
        // ends this ε early): the same answer as computing it whole and then testing.
        let sigma_both = (&sigma[..], &sigma_f[..]);
        let Some(resp) = gram.response_within(g, sigma_both, (e, &eps_f), w, y, &out.tolerance)
        else {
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

fn dot<F: OrderedField, const W: usize>(c: &[F; W], p: &[F; W]) -> F {
    c.iter().zip(p).fold(
        F::zero(),
        |s, (a, b)| if a.is_zero() { s } else { s.add_mul(a, b) },
    )
}

/// A tope X that y conforms to and a point strictly inside the cell of −X (module doc);
/// the point is `None` when the interior-point LP fails (a logic error), the whole `None`
/// when no tope is found.
fn cell_of<F: OrderedField, const W: usize>(
    g: &GraspMatrix<F, W>,
    y: &[F],
) -> Option<(SignVector, Option<[F; W]>)> {
    let signs = SignVector::of(y);
    if W == 3 {
        // The planar route: the first conforming tope of the sorted list, found without
        // writing the list out, and the interior point by the 4-row dual.
        let planar = GraspMatrix::<F, 3>::from_columns(
            g.columns
                .iter()
                .map(|c| [c[0].clone(), c[1].clone(), c[2].clone()])
                .collect(),
        );
        let x = first_conforming_tope(&planar, &signs)?;
        let p = interior_point(&planar, &x.negated())
            .map(|p| std::array::from_fn(|i| if i < 3 { p[i].clone() } else { F::zero() }));
        return Some((x, p));
    }
    let hyps = g.hyperplanes();
    let mut sides: Vec<(usize, i8)> = hyps
        .iter()
        .filter(|&&j| !y[j].is_zero())
        .map(|&j| (j, if y[j].is_positive() { -1 } else { 1 }))
        .collect();
    let mut p = strict_point(g, &sides)?;
    for &j in &hyps {
        if !y[j].is_zero() || !dot(&g.columns[j], &p).is_zero() {
            continue;
        }
        let mut with = sides.clone();
        with.push((j, 1));
        let q = match strict_point(g, &with) {
            Some(q) => {
                sides = with;
                q
            }
            None => {
                sides.push((j, -1));
                strict_point(g, &sides)?
            }
        };
        p = q;
    }
    let mut x = vec![0i8; g.dim()];
    for &j in &hyps {
        x[j] = -polybound_geometry::signs::sign_of(&dot(&g.columns[j], &p));
    }
    Some((SignVector(x), Some(p)))
}

/// σ on the support of y (positive: sign y_j = X_j = −sign ḡ_j·p, so σ_j = −y_j / ḡ_j·p),
/// `None` off it, and the least of them (1 when y = 0): the ε search starts below it.
fn support_stiffness<F: OrderedField>(y: &[F], gp: &[F]) -> (Vec<Option<Rational>>, Rational) {
    let support: Vec<Option<Rational>> = y
        .iter()
        .zip(gp)
        .map(|(yj, gj)| (!yj.is_zero()).then(|| to_rational(&(-yj.clone() / gj))))
        .collect();
    let smallest = support
        .iter()
        .flatten()
        .min()
        .cloned()
        .unwrap_or_else(|| Rational::from_i64(1));
    (support, smallest)
}

/// [`stiffness_witness`] the direct way (all topes written out, the primal LP for the
/// interior point, eq. (25) from scratch per ε): the reference it is tested against.
pub fn stiffness_witness_reference<F: OrderedField>(
    g: &GraspMatrix<F>,
    y: &[F],
    w: &[F; 3],
) -> StiffnessWitness<F> {
    let mut out = StiffnessWitness::unfound(y);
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
    let (support, smallest) = support_stiffness(y, &gp);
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

/// Ḡ diag(σ) Ḡᵀ for σ_j fixed on a support and σ_j = ε elsewhere (0 on inactive
/// coordinates), split as `support + ε · rest` so that each ε costs O(W²) field operations,
/// solved on rank(Ḡ) independent rows.
struct SplitGram<F> {
    rows: Vec<usize>,
    support: Vec<Vec<F>>,
    rest: Vec<Vec<F>>,
    /// The same system on integers, when every entry is rational.
    integer: Option<IntegerGram>,
}

/// [`SplitGram`]'s system on integers: with ε = base · 10^−e, row a of
/// 10^e · (support + ε · rest | w) is 10^e · s_a + r_a | 10^e · w_a, where s_a, r_a, w_a are
/// support_a, base · rest_a and w_a times the lcm of their denominators (the same
/// solutions). Each ε then costs O(r²) integer products and one fraction-free solve
/// (docs/math.md fact 11) instead of O(r²) rational operations with their gcds.
struct IntegerGram {
    support: Vec<Vec<BigInt>>,
    rest: Vec<Vec<BigInt>>,
    rhs: Vec<BigInt>,
    /// Per column j of Ḡ, on the rows: (C_j, L_j) with ḡ_j = C_j / L_j, C_j integer.
    columns: Vec<(Vec<BigInt>, BigInt)>,
}

impl IntegerGram {
    fn new<F: OrderedField, const W: usize>(
        g: &GraspMatrix<F, W>,
        gram: &SplitGram<F>,
        base: &Rational,
        w: &[F; W],
    ) -> Option<Self> {
        let q = |x: &F| x.to_quadratic().as_rational().cloned();
        let columns = (g.columns.iter())
            .map(|c| {
                let on_rows: Vec<Rational> =
                    gram.rows.iter().map(|&a| q(&c[a])).collect::<Option<_>>()?;
                Some(integer_row(on_rows.iter()))
            })
            .collect::<Option<_>>()?;
        let r = gram.rows.len();
        let (mut support, mut rest, mut rhs) = (Vec::new(), Vec::new(), Vec::new());
        for a in 0..r {
            let row: Vec<Rational> = (gram.support[a].iter().map(q))
                .chain(gram.rest[a].iter().map(|x| q(x).map(|x| x * base)))
                .chain(std::iter::once(q(&w[gram.rows[a]])))
                .collect::<Option<_>>()?;
            let (mut ints, _) = integer_row(row.iter());
            rhs.push(ints.pop().expect("the w entry"));
            rest.push(ints.split_off(r));
            support.push(ints);
        }
        Some(IntegerGram {
            support,
            rest,
            rhs,
            columns,
        })
    }

    /// q = x / d with (support + base · 10^−e · rest) q = w, if the matrix is nonsingular.
    fn solve(&self, e: u32) -> Option<(Vec<BigInt>, BigInt)> {
        let t = BigInt::from(10).pow(e);
        let m = (self.support.iter().zip(&self.rest).zip(&self.rhs))
            .map(|((s, r), w)| {
                (s.iter().zip(r).map(|(s, r)| &t * s + r))
                    .chain(std::iter::once(&t * w))
                    .collect()
            })
            .collect();
        solve_integer_unreduced(m)
    }

    /// The response's coordinate j, −σ_j ḡ_j·q = −σ_j (C_j·x) / (L_j d): one reduction.
    fn response(&self, j: usize, (x, d): &(Vec<BigInt>, BigInt), sigma: &Rational) -> Rational {
        let (c, l) = &self.columns[j];
        let dot = c.iter().zip(x).fold(BigInt::from(0), |s, (a, b)| s + a * b);
        polybound_exact::ratio::new(-(sigma.numer() * dot), sigma.denom() * l * d)
    }
}

impl<F: OrderedField> SplitGram<F> {
    /// `full_rank`: rank(Ḡ) = W is known (every row independent).
    fn new<const W: usize>(g: &GraspMatrix<F, W>, sigma: &[Option<F>], full_rank: bool) -> Self {
        let rows = if full_rank || W == 3 && g.rank() == 3 {
            (0..W).collect()
        } else {
            g.independent_rows()
        };
        let r = rows.len();
        let (mut support, mut rest) = (vec![vec![F::zero(); r]; r], vec![vec![F::zero(); r]; r]);
        for ((c, s), &active) in g.columns.iter().zip(sigma).zip(&g.active) {
            if !active {
                continue;
            }
            // The upper triangle (the matrix is symmetric), σ_j·c_a once per row.
            let m = if s.is_some() { &mut support } else { &mut rest };
            for (a, &ra) in rows.iter().enumerate() {
                if c[ra].is_zero() {
                    continue;
                }
                let sa = match s {
                    Some(s) => c[ra].clone() * s,
                    None => c[ra].clone(),
                };
                for (b, &rb) in rows.iter().enumerate().skip(a) {
                    if !c[rb].is_zero() {
                        m[a][b] = std::mem::replace(&mut m[a][b], F::zero()).add_mul(&sa, &c[rb]);
                    }
                }
            }
        }
        for m in [&mut support, &mut rest] {
            for a in 0..r {
                for b in 0..a {
                    m[a][b] = m[b][a].clone();
                }
            }
        }
        SplitGram {
            rows,
            support,
            rest,
            integer: None,
        }
    }

    /// The eq.-(25) response if it exists and is within `tol` of `y` in the max norm.
    fn response_within<const W: usize>(
        &self,
        g: &GraspMatrix<F, W>,
        (sigma_q, sigma): (&[Rational], &[F]),
        (e, eps): (u32, &F),
        w: &[F; W],
        y: &[F],
        tol: &F,
    ) -> Option<Vec<F>> {
        // Coordinate j of the response, on integers when the system is rational.
        let r: Box<dyn Fn(usize) -> F + '_> = match &self.integer {
            Some(integer) => match integer.solve(e) {
                Some(xd) => {
                    Box::new(move |j| F::from_rational(&integer.response(j, &xd, &sigma_q[j])))
                }
                None => return self.response_whole(g, sigma, w, y, tol),
            },
            None => match self.solve(eps, w) {
                Some(q) => Box::new(move |j| {
                    let c = &g.columns[j];
                    let d = (self.rows.iter().zip(&q))
                        .fold(F::zero(), |s, (&a, qa)| s + c[a].clone() * qa);
                    -(sigma[j].clone() * &d)
                }),
                None => return self.response_whole(g, sigma, w, y, tol),
            },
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

    /// The response from scratch (the split Gram matrix is singular on its rows), if it
    /// exists and is within `tol` of `y`.
    fn response_whole<const W: usize>(
        &self,
        g: &GraspMatrix<F, W>,
        sigma: &[F],
        w: &[F; W],
        y: &[F],
        tol: &F,
    ) -> Option<Vec<F>> {
        let resp = response(g, sigma, w)?;
        let dist = max_abs(resp.iter().zip(y).map(|(a, b)| a.clone() - b));
        (dist <= *tol).then_some(resp)
    }

    /// q with the split Gram matrix times q = w (on the rows), if it is nonsingular.
    fn solve<const W: usize>(&self, eps: &F, w: &[F; W]) -> Option<Vec<F>> {
        let r = self.rows.len();
        let k: Vec<Vec<F>> = (0..r)
            .map(|a| {
                (0..r)
                    .map(|b| self.support[a][b].clone() + &(self.rest[a][b].clone() * eps))
                    .collect()
            })
            .collect();
        let rhs: Vec<F> = self.rows.iter().map(|&a| w[a].clone()).collect();
        solve_square(&k, &rhs)
    }
}
