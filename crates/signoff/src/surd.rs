//! Exact signs of sums of square roots over an ordered field F, without leaving F:
//! sign(p + q√d) and sign(a + b√U + c√V) for p, q, a, b, c ∈ F and d, U, V ≥ 0 in F, by
//! comparing squares. Also [`Root`], a value a + b√d (the least preload scale of a
//! circular cone is one) with an exact total order, and exact square roots in the field
//! when they exist ([`exact_sqrt`]).
//!
//! Each sign test is O(1) field operations (at most two squarings).

use num_bigint::BigInt;
use polybound_exact::{OrderedField, Quadratic, Rational};
use std::cmp::Ordering;

/// sign(p + q√d), d ≥ 0.
pub fn sign_surd<F: OrderedField>(p: &F, q: &F, d: &F) -> Ordering {
    let sq = if d.is_zero() {
        Ordering::Equal
    } else {
        q.sign()
    };
    let sp = p.sign();
    match (sp, sq) {
        (x, Ordering::Equal) => x,
        (Ordering::Equal, y) => y,
        (x, y) if x == y => x,
        // Opposite signs: the term of larger magnitude wins; compare p² with q²d.
        (x, _) => match (p.clone() * p - q.clone() * q * d).sign() {
            Ordering::Greater => x,
            Ordering::Less => x.reverse(),
            Ordering::Equal => Ordering::Equal,
        },
    }
}

/// sign(a + b√U + c√V), U, V ≥ 0.
pub fn sign_two_surds<F: OrderedField>(a: &F, b: &F, u: &F, c: &F, v: &F) -> Ordering {
    let s1 = sign_surd(a, b, u);
    let s2 = if v.is_zero() {
        Ordering::Equal
    } else {
        c.sign()
    };
    match (s1, s2) {
        (x, Ordering::Equal) => x,
        (Ordering::Equal, y) => y,
        (x, y) if x == y => x,
        // Opposite signs: compare (a + b√U)² = a² + b²U + 2ab√U with c²V.
        (x, _) => {
            let p = a.clone() * a + b.clone() * b * u - c.clone() * c * v;
            let q = F::from_i64(2) * a * b;
            match sign_surd(&p, &q, u) {
                Ordering::Greater => x,
                Ordering::Less => x.reverse(),
                Ordering::Equal => Ordering::Equal,
            }
        }
    }
}

/// The real number a + b√d (d ≥ 0) with a, b, d in F. Equality and order are the numbers'
/// (not the representation's).
#[derive(Clone, Debug)]
pub struct Root<F> {
    pub a: F,
    pub b: F,
    pub d: F,
}

impl<F: OrderedField> Root<F> {
    pub fn of(a: F) -> Self {
        Root {
            a,
            b: F::zero(),
            d: F::zero(),
        }
    }
    pub fn sign(&self) -> Ordering {
        sign_surd(&self.a, &self.b, &self.d)
    }
    /// The value when it lies in F (b = 0, or √d ∈ F; `field_radicand` as in
    /// [`exact_sqrt_in`]).
    pub fn in_field(&self, field_radicand: Option<u64>) -> Option<F> {
        if self.b.is_zero() || self.d.is_zero() {
            return Some(self.a.clone());
        }
        exact_sqrt_in(&self.d, field_radicand).map(|s| self.a.clone() + self.b.clone() * &s)
    }
    /// The value as a + b√D with a, b ∈ Q and D a square-free integer > 1 (b = 0: a
    /// rational), when a, b, d are rational; `None` otherwise (a value of Q(√d) whose root
    /// would be nested).
    pub fn over_q(&self) -> Option<RationalSurd> {
        let a = self.a.to_quadratic().as_rational()?.clone();
        let b = self.b.to_quadratic().as_rational()?.clone();
        let d = self.d.to_quadratic().as_rational()?.clone();
        Some(RationalSurd::new(a, b, d))
    }
}

impl<F: OrderedField> PartialEq for Root<F> {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl<F: OrderedField> Eq for Root<F> {}
impl<F: OrderedField> PartialOrd for Root<F> {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl<F: OrderedField> Ord for Root<F> {
    fn cmp(&self, o: &Self) -> Ordering {
        let a = self.a.clone() - &o.a;
        let c = -o.b.clone();
        sign_two_surds(&a, &self.b, &self.d, &c, &o.d)
    }
}

/// How far trial division goes when square factors are removed from a radicand: primes
/// below 10⁶. A radicand whose cofactor after that is below 10¹⁸ is then square-free or a
/// square (a cofactor without prime factors < 10⁶ and below 10¹⁸ is 1, p, pq or p²);
/// beyond, a square of a prime > 10⁶ may remain in D — the value is still exact (√D is
/// irrational as long as D is no square, which is tested), only not in lowest form.
pub const TRIAL_DIVISION_LIMIT: u64 = 1_000_000;

/// a + b√D over Q, D a positive integer with square factors removed (D = 1 never occurs:
/// then b = 0 and the value is rational).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RationalSurd {
    pub a: Rational,
    pub b: Rational,
    /// 1 when the value is rational (b = 0).
    pub d: BigInt,
}

impl RationalSurd {
    /// a + b√d with d ≥ 0 rational, brought to a + b'√D.
    pub fn new(a: Rational, b: Rational, d: Rational) -> Self {
        if b.is_zero() || d.is_zero() {
            return RationalSurd {
                a,
                b: Rational::zero(),
                d: BigInt::from(1),
            };
        }
        // √(p/q) = √(pq)/q.
        let (p, q) = (d.numer().clone(), d.denom().clone());
        let n = &p * &q;
        let (s, free) = square_part(&n);
        let b = b * Rational::new(s, q);
        if free == BigInt::from(1) {
            return RationalSurd {
                a: a + b,
                b: Rational::zero(),
                d: BigInt::from(1),
            };
        }
        RationalSurd { a, b, d: free }
    }

    pub fn is_rational(&self) -> bool {
        self.b.is_zero()
    }

    /// In the input grammar: `a`, `b*sqrt(D)`, `a+b*sqrt(D)` (as `polybound_exact` prints
    /// Q(√d) values).
    pub fn text(&self) -> String {
        if self.b.is_zero() {
            return self.a.exact_string();
        }
        let mag = self.b.abs();
        let root = if mag == Rational::one() {
            format!("sqrt({})", self.d)
        } else {
            format!("{}*sqrt({})", mag.exact_string(), self.d)
        };
        let neg = self.b.is_negative();
        if self.a.is_zero() {
            format!("{}{root}", if neg { "-" } else { "" })
        } else {
            format!(
                "{}{}{root}",
                self.a.exact_string(),
                if neg { "-" } else { "+" }
            )
        }
    }

    /// The value in `polybound_exact::Quadratic` when D fits its radicand (u64).
    pub fn to_quadratic(&self) -> Option<Quadratic> {
        if self.b.is_zero() {
            return Some(Quadratic::from_rational(self.a.clone()));
        }
        let d: u64 = self.d.clone().try_into().ok()?;
        Some(Quadratic::new(self.a.clone(), self.b.clone(), d))
    }
}

/// n = s² · free (n ≥ 1) with `free` having no square factor of a prime below
/// [`TRIAL_DIVISION_LIMIT`] and not a square > 1. O(TRIAL_DIVISION_LIMIT) divisions at most.
pub fn square_part(n: &BigInt) -> (BigInt, BigInt) {
    let mut m = n.clone();
    let mut s = BigInt::from(1);
    let mut p: u64 = 2;
    while p < TRIAL_DIVISION_LIMIT {
        let pb = BigInt::from(p);
        if &pb * &pb * &pb > m {
            // m has no prime factor < p, and m < p³: m is 1, prime, a product of two
            // primes or a prime squared.
            break;
        }
        let p2 = &pb * &pb;
        while (&m % &p2) == BigInt::from(0) {
            m /= &p2;
            s *= &pb;
        }
        if (&m % &pb) == BigInt::from(0) {
            m /= &pb;
            let (s2, f) = square_part(&m);
            return (s * s2, f * pb);
        }
        p += if p == 2 { 1 } else { 2 };
    }
    let r = m.sqrt();
    if &r * &r == m {
        return (s * r, BigInt::from(1));
    }
    (s, m)
}

fn rational_sqrt(x: &Rational) -> Option<Rational> {
    if x.is_negative() {
        return None;
    }
    let (p, q) = (x.numer(), x.denom());
    let (rp, rq) = (p.sqrt(), q.sqrt());
    (&rp * &rp == *p && &rq * &rq == *q).then(|| Rational::new(rp, rq))
}

/// √x in F when x ≥ 0 is the square of an element of F (the nonnegative root), else `None`.
/// The field is Q(√d) with d = x's own radicand, else `field_radicand` (a rational value
/// does not carry its field: 2 has a root in Q(√2), not in Q), else Q.
///
/// Over Q(√d), x = a + b√d = (p + q√d)² needs p² + dq² = a, 2pq = b, so the norm
/// a² − db² = (p² − dq²)² is a rational square s² and p² = (a ± s)/2; with b = 0 the root
/// is p (p² = a) or q√d (q² = a/d).
pub fn exact_sqrt_in<F: OrderedField>(x: &F, field_radicand: Option<u64>) -> Option<F> {
    if x.is_negative() {
        return None;
    }
    let q = x.to_quadratic();
    let a = q.rational_part().clone();
    let b = q.sqrt_coefficient().clone();
    if b.is_zero() {
        if let Some(r) = rational_sqrt(&a) {
            return F::from_quadratic(&Quadratic::from_rational(r));
        }
    }
    let d = q.radicand().or(field_radicand)?;
    let dq = Rational::from_integer(BigInt::from(d));
    if b.is_zero() {
        let r = rational_sqrt(&(a / &dq))?;
        return F::from_quadratic(&Quadratic::new(Rational::zero(), r, d));
    }
    let two = Rational::from_integer(BigInt::from(2));
    let s = rational_sqrt(&(a.clone() * &a - b.clone() * &b * &dq))?;
    for half in [(a.clone() + &s) / &two, (a.clone() - &s) / &two] {
        let Some(p) = rational_sqrt(&half) else {
            continue;
        };
        if p.is_zero() {
            continue;
        }
        let qq = b.clone() / (two.clone() * &p);
        let root = Quadratic::new(p, qq, d);
        if root.clone() * &root == q {
            let root = if root.is_negative() { -root } else { root };
            return F::from_quadratic(&root);
        }
    }
    None
}

/// [`exact_sqrt_in`] in x's own field (Q for a rational value).
pub fn exact_sqrt<F: OrderedField>(x: &F) -> Option<F> {
    exact_sqrt_in(x, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(a: i64, b: i64, d: u64) -> Quadratic {
        Quadratic::new(Rational::from_i64(a), Rational::from_i64(b), d)
    }
    fn r(v: i64) -> Rational {
        Rational::from_i64(v)
    }

    #[test]
    fn sign_of_surds_agrees_with_quadratic() {
        // Brute force over small p, q and the radicands 2, 3, 5: the sign computed by
        // squaring equals the sign Q(√d) computes.
        for d in [2u64, 3, 5] {
            for p in -6..=6 {
                for qq in -6..=6 {
                    let want = q(p, qq, d).sign();
                    assert_eq!(sign_surd(&r(p), &r(qq), &r(d as i64)), want, "{p}+{qq}√{d}");
                }
            }
        }
        // Perfect-square radicand: 3 − 2√4 = −1.
        assert_eq!(sign_surd(&r(3), &r(-2), &r(4)), Ordering::Less);
        assert_eq!(sign_surd(&r(4), &r(-2), &r(4)), Ordering::Equal);
    }

    #[test]
    fn sign_of_two_surds_by_hand() {
        // √2 + √3 − 3.146… : √2 + √3 ≈ 3.1463; a = −3 → +, a = −4 → −.
        assert_eq!(
            sign_two_surds(&r(-3), &r(1), &r(2), &r(1), &r(3)),
            Ordering::Greater
        );
        assert_eq!(
            sign_two_surds(&r(-4), &r(1), &r(2), &r(1), &r(3)),
            Ordering::Less
        );
        // 3√2 − 2√3 > 0 (18 > 12).
        assert_eq!(
            sign_two_surds(&r(0), &r(3), &r(2), &r(-2), &r(3)),
            Ordering::Greater
        );
        // √8 − 2√2 = 0.
        assert_eq!(
            sign_two_surds(&r(0), &r(1), &r(8), &r(-2), &r(2)),
            Ordering::Equal
        );
        // 5 − √2 − √3 > 0; 3 − √2 − √3 < 0 (√2 + √3 ≈ 3.146).
        assert_eq!(
            sign_two_surds(&r(5), &r(-1), &r(2), &r(-1), &r(3)),
            Ordering::Greater
        );
        assert_eq!(
            sign_two_surds(&r(3), &r(-1), &r(2), &r(-1), &r(3)),
            Ordering::Less
        );
    }

    #[test]
    fn roots_order_like_quadratics_of_one_field() {
        // Within Q(√2) the order of Root must be Quadratic's order.
        let mut vals = Vec::new();
        for a in -3..=3 {
            for b in -2..=2 {
                vals.push((
                    Root {
                        a: r(a),
                        b: r(b),
                        d: r(8),
                    },
                    q(a, 2 * b, 2),
                ));
            }
        }
        for (x, qx) in &vals {
            for (y, qy) in &vals {
                assert_eq!(x.cmp(y), qx.cmp(qy));
            }
        }
    }

    #[test]
    fn square_parts() {
        let sp = |n: i64| {
            let (s, f) = square_part(&BigInt::from(n));
            (i64::try_from(s).unwrap(), i64::try_from(f).unwrap())
        };
        assert_eq!(sp(1), (1, 1));
        assert_eq!(sp(12), (2, 3));
        assert_eq!(sp(72), (6, 2));
        assert_eq!(sp(49), (7, 1));
        assert_eq!(sp(2 * 3 * 5 * 7), (1, 210));
        // A prime squared beyond the p³ shortcut: 1000003² · 2.
        let big = BigInt::from(1_000_003u64) * BigInt::from(1_000_003u64) * BigInt::from(2);
        let (s, f) = square_part(&big);
        assert_eq!((s, f), (BigInt::from(1_000_003u64), BigInt::from(2)));
        // Brute force: s²·f = n and f has no square factor, for n < 2000.
        for n in 1..2000i64 {
            let (s, f) = sp(n);
            assert_eq!(s * s * f, n);
            assert!(
                (2..=f).take_while(|p| p * p <= f).all(|p| f % (p * p) != 0),
                "{n}"
            );
        }
    }

    #[test]
    fn rational_surd_normal_form() {
        // 1 + 2√(12/5) = 1 + 2√60/5 = 1 + (4/5)√15.
        let s = RationalSurd::new(r(1), r(2), Rational::new(12.into(), 5.into()));
        assert_eq!(s.text(), "1+4/5*sqrt(15)");
        // √(9/4) = 3/2: rational.
        let s = RationalSurd::new(r(1), r(-1), Rational::new(9.into(), 4.into()));
        assert_eq!(s.text(), "-1/2");
        assert_eq!(RationalSurd::new(r(0), r(-1), r(2)).text(), "-sqrt(2)");
    }

    #[test]
    fn exact_square_roots() {
        assert_eq!(
            exact_sqrt(&Rational::new(9.into(), 4.into())),
            Some(Rational::new(3.into(), 2.into()))
        );
        assert_eq!(exact_sqrt(&r(2)), None);
        assert_eq!(exact_sqrt(&r(-4)), None);
        // In Q(√2): 3 + 2√2 = (1 + √2)²; every square of a + b√2 (brute force below).
        assert_eq!(exact_sqrt(&q(3, 2, 2)), Some(q(1, 1, 2)));
        assert_eq!(
            exact_sqrt(&Quadratic::from_rational(r(2))),
            None,
            "no radicand: Q"
        );
        assert_eq!(
            exact_sqrt_in(&Quadratic::from_rational(r(8)), Some(2)),
            Some(q(0, 2, 2))
        );
        assert_eq!(
            exact_sqrt_in(&Quadratic::from_rational(r(3)), Some(2)),
            None
        );
        for a in -4..=4 {
            for b in -4..=4 {
                let x = q(a, b, 2);
                let sq = x.clone() * &x;
                let root = exact_sqrt_in(&sq, Some(2)).expect("a square has a root");
                assert_eq!(root.clone() * &root, sq);
                assert!(!root.is_negative());
            }
        }
        // 1 + √2 is no square in Q(√2) (its norm −1 is negative).
        assert_eq!(exact_sqrt(&q(1, 1, 2)), None);
    }
}
