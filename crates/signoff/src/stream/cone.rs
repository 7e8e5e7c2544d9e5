//! One contact of the streaming sign-off: its closed cone as a list of inequalities, each
//! decided at a force f = a + y_i by an interval filter and, where the filter cannot
//! decide, exactly in the field (docs/signoff.md, "The streaming route"; docs/kernel.md,
//! "When the filter cannot decide").
//!
//! Coordinates of the contact, in order: planar (t, n); spatial (u, v, n). The normal
//! coordinate is the last. Inequality 0 is always f_n ≥ 0 (a separation); the others are
//! the friction inequalities of the cone (a slip):
//!
//! | cone | inequalities after f_n ≥ 0 | slack |
//! |---|---|---|
//! | linear (planar, the paper's) | f_t ≤ μf_n, −f_t ≤ μf_n | μf_n ∓ f_t |
//! | circular | ρ_u f_u² + ρ_v f_v² ≤ μ² f_n² | μ²f_n² − ρ_u f_u² − ρ_v f_v² |
//! | pyramid N | face k: h_k·(f_u√ρ_u, f_v√ρ_v, f_n) ≥ 0 | that value (when √ρ ∈ F) |
//! | frictionless | f_u = f_v = 0 | −max(\|f_u\|, \|f_v\|) |
//! | polyhedral (spatial) | form_k · (f_u, f_v, f_n) ≥ 0 | that value |
//!
//! with ρ_u = |u|²/|n|², ρ_v = |v|²/|n|². Every slack is ≥ 0 inside the closed cone.

use crate::span::{circular_span, linear_span, Span};
use crate::surd::{sign_two_surds, Root};
use polybound_exact::OrderedField;
use polybound_kernel::prepare::field_interval;
use polybound_kernel::Interval;
use std::cmp::Ordering;

/// A contact's closed cone.
#[derive(Clone, Debug)]
pub enum ConeModel<F> {
    /// f_n ≥ 0, f_t ≤ μ f_n, −f_t ≤ μ f_n (the planar cone).
    Linear { mu: F },
    /// f_n ≥ 0, ρ_u f_u² + ρ_v f_v² ≤ μ² f_n².
    Circular { mu: F, rho: [F; 2] },
    /// f_n ≥ 0 and the faces h_k (in coordinates (f_u√ρ_u, f_v√ρ_v, f_n)); `roots` = (√ρ_u,
    /// √ρ_v) when they lie in F (then slack values are in F).
    Pyramid {
        sides: u32,
        rho: [F; 2],
        faces: Vec<[F; 3]>,
        roots: Option<[F; 2]>,
    },
    /// f_n ≥ 0, f_u = f_v = 0.
    Frictionless,
    /// f_n ≥ 0 and form_k · (f_u, f_v, f_n) ≥ 0 for every form: a linear cone given by its
    /// inequalities (the linear cones of preload synthesis); `rho` as for the circle, for
    /// the tangential measure.
    Polyhedral { rho: [F; 2], forms: Vec<[F; 3]> },
}

impl<F: OrderedField> ConeModel<F> {
    /// Number of inequalities.
    pub fn inequalities(&self) -> usize {
        match self {
            ConeModel::Linear { .. } => 3,
            ConeModel::Circular { .. } | ConeModel::Frictionless => 2,
            ConeModel::Pyramid { faces, .. } => 1 + faces.len(),
            ConeModel::Polyhedral { forms, .. } => 1 + forms.len(),
        }
    }
}

/// The exact slack of inequality q at the contact force f (coordinates in order; the normal
/// last); `None` for a pyramid face when √ρ is not in F (its sign is still exact).
pub fn slack<F: OrderedField>(cone: &ConeModel<F>, q: usize, f: &[F]) -> Option<F> {
    let fnn = f[f.len() - 1].clone();
    if q == 0 {
        return Some(fnn);
    }
    match cone {
        ConeModel::Linear { mu } => {
            let m = mu.clone() * &fnn;
            Some(if q == 1 { m - &f[0] } else { m + &f[0] })
        }
        ConeModel::Circular { mu, rho } => Some(
            mu.clone() * mu * &fnn * &fnn
                - rho[0].clone() * &f[0] * &f[0]
                - rho[1].clone() * &f[1] * &f[1],
        ),
        ConeModel::Pyramid { faces, roots, .. } => roots.as_ref().map(|r| {
            let h = &faces[q - 1];
            h[0].clone() * &f[0] * &r[0] + h[1].clone() * &f[1] * &r[1] + h[2].clone() * &fnn
        }),
        ConeModel::Frictionless => {
            let (u, v) = (f[0].abs(), f[1].abs());
            Some(-(if u > v { u } else { v }))
        }
        ConeModel::Polyhedral { forms, .. } => {
            let h = &forms[q - 1];
            Some(h[0].clone() * &f[0] + h[1].clone() * &f[1] + h[2].clone() * &fnn)
        }
    }
}

/// The exact sign of inequality q's slack at f.
pub fn slack_sign<F: OrderedField>(cone: &ConeModel<F>, q: usize, f: &[F]) -> Ordering {
    match cone {
        ConeModel::Pyramid { faces, rho, .. } if q > 0 => {
            let h = &faces[q - 1];
            let fnn = &f[f.len() - 1];
            sign_two_surds(
                &(h[2].clone() * fnn),
                &(h[0].clone() * &f[0]),
                &rho[0],
                &(h[1].clone() * &f[1]),
                &rho[1],
            )
        }
        _ => slack(cone, q, f).expect("in the field").sign(),
    }
}

/// The set of λ with which λa + b satisfies inequality q — `None` when empty — for a
/// linear inequality (every inequality but the circle), or for the circle the set of λ with
/// which λa + b lies in the whole closed circular cone (both inequalities), whose result
/// the caller uses at q = 1 only. `Err(())` for a pyramid face without √ρ in F (its values
/// are outside the field).
#[allow(clippy::result_unit_err)] // `Err(())`: no value in F; the caller says why
pub fn span<F: OrderedField>(
    cone: &ConeModel<F>,
    q: usize,
    a: &[F],
    b: &[F],
) -> Result<Option<Span<F>>, ()> {
    let last = a.len() - 1;
    match cone {
        ConeModel::Circular { mu, rho } if q == 1 => Ok(circular_span(
            rho,
            mu,
            &[a[0].clone(), a[1].clone(), a[last].clone()],
            &[b[0].clone(), b[1].clone(), b[last].clone()],
        )),
        ConeModel::Frictionless if q == 1 => {
            // b_u = b_v = 0 always (a force change has no tangential part there): λa_u = 0.
            let zero = a[0].is_zero() && a[1].is_zero() && b[0].is_zero() && b[1].is_zero();
            if zero {
                return Ok(Some(Span::all()));
            }
            if b[0].is_zero() && b[1].is_zero() {
                return Ok(Some(Span {
                    lo: None,
                    hi: Some(Root::of(F::zero())),
                }));
            }
            Ok(None)
        }
        ConeModel::Pyramid { .. } if q > 0 => {
            let (Some(sa), Some(sb)) = (slack(cone, q, a), slack(cone, q, b)) else {
                return Err(());
            };
            Ok(linear_span(&sa, &sb))
        }
        _ => Ok(linear_span(
            &slack(cone, q, a).expect("linear"),
            &slack(cone, q, b).expect("linear"),
        )),
    }
}

/// The cone's constants enclosed, for the filter.
#[derive(Clone, Debug)]
pub struct ConeFilter {
    mu: Interval,
    mu2: Interval,
    rho: [Interval; 2],
    faces: Vec<[Interval; 3]>,
    roots: [Interval; 2],
}

impl ConeFilter {
    pub fn rho_u(&self) -> Interval {
        self.rho[0]
    }
    pub fn rho_v(&self) -> Interval {
        self.rho[1]
    }
    pub fn mu_squared(&self) -> Interval {
        self.mu2
    }

    pub fn new<F: OrderedField>(cone: &ConeModel<F>) -> Self {
        let z = Interval::ZERO;
        let fi = |x: &F| field_interval(x);
        match cone {
            ConeModel::Linear { mu } => ConeFilter {
                mu: fi(mu),
                mu2: fi(mu).sqr(),
                rho: [z; 2],
                faces: Vec::new(),
                roots: [z; 2],
            },
            ConeModel::Circular { mu, rho } => ConeFilter {
                mu: fi(mu),
                mu2: fi(mu).sqr(),
                rho: [fi(&rho[0]), fi(&rho[1])],
                faces: Vec::new(),
                roots: [z; 2],
            },
            ConeModel::Pyramid { rho, faces, .. } => {
                let r = [fi(&rho[0]), fi(&rho[1])];
                ConeFilter {
                    mu: z,
                    mu2: z,
                    rho: r,
                    faces: faces
                        .iter()
                        .map(|h| [fi(&h[0]), fi(&h[1]), fi(&h[2])])
                        .collect(),
                    roots: [r[0].sqrt(), r[1].sqrt()],
                }
            }
            ConeModel::Frictionless => ConeFilter {
                mu: z,
                mu2: z,
                rho: [z; 2],
                faces: Vec::new(),
                roots: [z; 2],
            },
            ConeModel::Polyhedral { rho, forms } => ConeFilter {
                mu: z,
                mu2: z,
                rho: [fi(&rho[0]), fi(&rho[1])],
                faces: forms
                    .iter()
                    .map(|h| [fi(&h[0]), fi(&h[1]), fi(&h[2])])
                    .collect(),
                roots: [Interval::point(1.0); 2],
            },
        }
    }

    /// An enclosure of inequality q's slack at f (`f` = the contact's coordinates, normal
    /// last). For a frictionless contact's tangential equality, the enclosure of
    /// −max(|f_u|, |f_v|).
    #[inline]
    pub fn slack<F>(&self, cone: &ConeModel<F>, q: usize, f: &[Interval]) -> Interval {
        let fnn = f[f.len() - 1];
        if q == 0 {
            return fnn;
        }
        match cone {
            ConeModel::Linear { .. } => {
                let m = self.mu * fnn;
                if q == 1 {
                    m - f[0]
                } else {
                    m + f[0]
                }
            }
            ConeModel::Circular { .. } => {
                self.mu2 * fnn.sqr() - self.rho[0] * f[0].sqr() - self.rho[1] * f[1].sqr()
            }
            ConeModel::Pyramid { .. } | ConeModel::Polyhedral { .. } => {
                let h = &self.faces[q - 1];
                h[0] * f[0] * self.roots[0] + h[1] * f[1] * self.roots[1] + h[2] * fnn
            }
            ConeModel::Frictionless => {
                let (u, v) = (f[0].abs(), f[1].abs());
                -Interval {
                    lo: u.lo.max(v.lo),
                    hi: u.hi.max(v.hi),
                }
            }
        }
    }
}

/// The exact tangential measure (as [`ConeFilter::tangential`]).
pub fn tangential<F: OrderedField>(cone: &ConeModel<F>, y: &[F]) -> F {
    match cone {
        ConeModel::Linear { .. } => y[0].abs(),
        ConeModel::Circular { rho, .. }
        | ConeModel::Pyramid { rho, .. }
        | ConeModel::Polyhedral { rho, .. } => {
            rho[0].clone() * &y[0] * &y[0] + rho[1].clone() * &y[1] * &y[1]
        }
        ConeModel::Frictionless => F::zero(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::Rational;

    fn r(p: i64, q: i64) -> Rational {
        Rational::new(p.into(), q.into())
    }

    /// The filter's enclosures hold the exact slacks, for every cone and inequality, at
    /// forces inside, outside and on the boundary.
    #[test]
    fn filter_encloses_exact_slacks() {
        let cones = vec![
            ConeModel::Linear { mu: r(3, 10) },
            ConeModel::Circular {
                mu: r(1, 2),
                rho: [r(1, 1), r(4, 9)],
            },
            ConeModel::Pyramid {
                sides: 4,
                rho: [r(1, 1), r(1, 1)],
                faces: vec![[r(-1, 1), r(-1, 1), r(1, 1)], [r(1, 1), r(-1, 1), r(1, 1)]],
                roots: Some([r(1, 1), r(1, 1)]),
            },
            ConeModel::Frictionless,
            ConeModel::Polyhedral {
                rho: [r(1, 1), r(4, 9)],
                forms: vec![[r(-1, 1), r(1, 3), r(1, 2)], [r(1, 7), r(-1, 1), r(3, 10)]],
            },
        ];
        let forces: Vec<Vec<Rational>> = vec![
            vec![r(1, 10), r(-3, 7), r(2, 1)],
            vec![r(3, 10), r(4, 10), r(1, 1)],
            vec![r(-5, 1), r(0, 1), r(-1, 3)],
            vec![r(0, 1), r(0, 1), r(0, 1)],
        ];
        for cone in &cones {
            let filt = ConeFilter::new(cone);
            for f in &forces {
                let f: Vec<Rational> = if matches!(cone, ConeModel::Linear { .. }) {
                    vec![f[0].clone(), f[2].clone()]
                } else {
                    f.clone()
                };
                let fi: Vec<Interval> = f.iter().map(field_interval).collect();
                for q in 0..cone.inequalities() {
                    let i = filt.slack(cone, q, &fi);
                    let s = slack(cone, q, &f).unwrap();
                    assert!(
                        field_interval(&s).lo >= i.lo - 1e-300
                            && field_interval(&s).hi <= i.hi + 1e-300,
                        "{cone:?} q={q} f={f:?}"
                    );
                    if let Some(o) = i.sign() {
                        assert_eq!(o, slack_sign(cone, q, &f));
                    }
                }
            }
        }
    }
}
