//! The exact fallback: a basis' determinants recomputed in the grasp's exact integer type
//! ([`crate::prepare::Tier`]), and the exact comparisons of basic-solution coordinates
//! (docs/kernel.md, "When the filter cannot decide"). Used only where the filter cannot decide.

use crate::forms::{cramer, det, Ops, Tables};
use crate::interval::Interval;
use crate::prepare::{surd_interval, Prepared, Tier};
use crate::ring::{Int, Surd, SurdRing, Wide};
use num_bigint::BigInt;
use polybound_exact::{OrderedField, Quadratic, Rational};
use std::cmp::Ordering;
use std::fmt::Debug;

/// A basis' exact solution: D > 0 and the numerators N_i per basis position (y on basis
/// position i is κ·N_i/D).
#[derive(Clone, Debug)]
pub struct ExactSolution {
    pub den: Surd<BigInt>,
    pub num: Vec<Surd<BigInt>>,
}

/// The exact operations of one integer width.
pub trait Solver<const W: usize>: Send + Sync + Debug {
    /// Signs of D (after normalising D > 0: always `Greater`, or `Equal` for a singular
    /// basis) and of each N_i, and enclosures of N_i/D (not yet times κ).
    fn signs_and_quotients(
        &self,
        r: usize,
        basis: &[u32],
    ) -> Option<([Ordering; W], [Interval; W])>;
    /// The exact solution (`None`: singular).
    fn solve(&self, r: usize, basis: &[u32]) -> Option<ExactSolution>;
    /// Is column f in the span of the columns `set`? (Every component of their wedge is 0.)
    fn in_span(&self, set: &[u32], f: u32) -> bool;
    /// sign(N_p(u)/D(u) − N_q(v)/D(v)) (`abs`: of |N_p(u)|/D(u) − |N_q(v)|/D(v)).
    fn cmp(&self, u: (usize, &[u32], usize), v: (usize, &[u32], usize), abs: bool) -> Ordering;
}

struct Ring<I: Int>(SurdRing<I>);

impl<I: Int> Ops for Ring<I> {
    type E = Surd<I>;
    fn zero(&self) -> Surd<I> {
        self.0.zero()
    }
    fn one(&self) -> Surd<I> {
        Surd {
            a: I::from_big(&BigInt::from(1)),
            b: I::zero(),
        }
    }
    fn mul(&self, a: &Surd<I>, b: &Surd<I>) -> Surd<I> {
        self.0.mul(a, b)
    }
    fn add(&self, a: &Surd<I>, b: &Surd<I>) -> Surd<I> {
        self.0.add(a, b)
    }
    fn sub(&self, a: &Surd<I>, b: &Surd<I>) -> Surd<I> {
        self.0.sub(a, b)
    }
}

/// The grasp's entries in I.
pub struct TierSolver<I: Int, const W: usize> {
    ring: Ring<I>,
    tables: Tables,
    cols: Vec<Vec<Surd<I>>>,
    mw: Vec<Vec<Surd<I>>>,
    radicand: Option<u64>,
}

impl<I: Int, const W: usize> Debug for TierSolver<I, W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "TierSolver(rank {})", self.tables.r)
    }
}

fn conv<I: Int>(x: &Surd<BigInt>) -> Surd<I> {
    Surd {
        a: I::from_big(&x.a),
        b: I::from_big(&x.b),
    }
}

impl<I: Int, const W: usize> TierSolver<I, W> {
    fn new(p: &Prepared<W>) -> Self {
        let r = p.rank;
        let d = I::from_big(&BigInt::from(p.radicand.unwrap_or(0)));
        TierSolver {
            ring: Ring(SurdRing { d }),
            tables: Tables::new(r),
            cols: p
                .col_int
                .iter()
                .map(|c| c[..r].iter().map(conv).collect())
                .collect(),
            mw: p
                .mw_int
                .iter()
                .map(|c| c[..r].iter().map(conv).collect())
                .collect(),
            radicand: p.radicand,
        }
    }

    /// (D, N) with D > 0, or `None` for a singular basis.
    fn solve_in(&self, r: usize, basis: &[u32]) -> Option<(Surd<I>, Vec<Surd<I>>)> {
        let cols: Vec<&[Surd<I>]> = basis
            .iter()
            .map(|&j| self.cols[j as usize].as_slice())
            .collect();
        let (d, mut n) = cramer(&self.ring, &self.tables, &cols, &self.mw[r]);
        match self.ring.0.sign(&d) {
            Ordering::Equal => None,
            Ordering::Greater => Some((d, n)),
            Ordering::Less => {
                for x in n.iter_mut() {
                    *x = self.ring.0.neg(x);
                }
                Some((self.ring.0.neg(&d), n))
            }
        }
    }

    /// (D, N_p) with D > 0 for basis position p: two determinants, not all r + 1.
    fn solve_one(&self, r: usize, basis: &[u32], p: usize) -> (Surd<I>, Surd<I>) {
        let mut cols: Vec<&[Surd<I>]> = basis
            .iter()
            .map(|&j| self.cols[j as usize].as_slice())
            .collect();
        let d = det(&self.ring, &self.tables, &cols);
        cols[p] = &self.mw[r];
        let n = det(&self.ring, &self.tables, &cols);
        match self.ring.0.sign(&d) {
            Ordering::Less => (self.ring.0.neg(&d), self.ring.0.neg(&n)),
            _ => (d, n),
        }
    }

    fn big(x: &Surd<I>) -> Surd<BigInt> {
        Surd {
            a: x.a.to_big(),
            b: x.b.to_big(),
        }
    }
}

impl<I: Int, const W: usize> Solver<W> for TierSolver<I, W> {
    fn signs_and_quotients(
        &self,
        r: usize,
        basis: &[u32],
    ) -> Option<([Ordering; W], [Interval; W])> {
        let (d, n) = self.solve_in(r, basis)?;
        let di = surd_interval(&Self::big(&d), self.radicand)
            .recip()
            .expect("D > 0");
        let mut signs = [Ordering::Equal; W];
        let mut q = [Interval::ZERO; W];
        for (i, x) in n.iter().enumerate() {
            signs[i] = self.ring.0.sign(x);
            if signs[i] != Ordering::Equal {
                q[i] = surd_interval(&Self::big(x), self.radicand) * di;
            }
        }
        Some((signs, q))
    }

    fn in_span(&self, set: &[u32], f: u32) -> bool {
        let mut form = vec![self.ring.one()];
        for (l, &j) in set.iter().chain(std::iter::once(&f)).enumerate() {
            form = crate::forms::append(
                &self.ring,
                &self.tables,
                l + 1,
                &form,
                &self.cols[j as usize],
            );
        }
        form.iter().all(|x| self.ring.0.sign(x) == Ordering::Equal)
    }

    fn solve(&self, r: usize, basis: &[u32]) -> Option<ExactSolution> {
        let (d, n) = self.solve_in(r, basis)?;
        Some(ExactSolution {
            den: Self::big(&d),
            num: n.iter().map(Self::big).collect(),
        })
    }

    fn cmp(&self, u: (usize, &[u32], usize), v: (usize, &[u32], usize), abs: bool) -> Ordering {
        let (du, mut a) = self.solve_one(u.0, u.1, u.2);
        let (dv, mut b) = self.solve_one(v.0, v.1, v.2);
        let ring = &self.ring.0;
        if abs {
            if ring.sign(&a) == Ordering::Less {
                a = ring.neg(&a);
            }
            if ring.sign(&b) == Ordering::Less {
                b = ring.neg(&b);
            }
        }
        // a/du − b/dv has the sign of a·dv − b·du (du, dv > 0).
        ring.sign(&ring.sub(&ring.mul(&a, &dv), &ring.mul(&b, &du)))
    }
}

/// The solver of the prepared grasp's tier.
pub fn solver<const W: usize>(p: &Prepared<W>) -> Box<dyn Solver<W>> {
    match p.tier {
        Tier::I128 => Box::new(TierSolver::<i128, W>::new(p)),
        Tier::W256 => Box::new(TierSolver::<Wide<4>, W>::new(p)),
        Tier::W384 => Box::new(TierSolver::<Wide<6>, W>::new(p)),
        Tier::W512 => Box::new(TierSolver::<Wide<8>, W>::new(p)),
        Tier::W640 => Box::new(TierSolver::<Wide<10>, W>::new(p)),
        Tier::W768 => Box::new(TierSolver::<Wide<12>, W>::new(p)),
        Tier::W1024 => Box::new(TierSolver::<Wide<16>, W>::new(p)),
        Tier::W2048 => Box::new(TierSolver::<Wide<32>, W>::new(p)),
        Tier::Big => Box::new(TierSolver::<BigInt, W>::new(p)),
    }
}

/// a + b√d as a field value.
pub fn surd_value<F: OrderedField>(x: &Surd<BigInt>, d: Option<u64>) -> F {
    let a = Rational::from_integer(x.a.clone());
    let q = match d {
        Some(d) if x.b != BigInt::from(0) => {
            Quadratic::new(a, Rational::from_integer(x.b.clone()), d)
        }
        _ => Quadratic::from_rational(a),
    };
    F::from_quadratic(&q).expect("the grasp's own field")
}
