//! Exterior forms of the prefix of a basis: how determinants are computed without division
//! (docs/kernel.md, "Determinants").
//!
//! For columns a_1, …, a_l ∈ R^r (r ≤ 6) the level-l form Λ_l has one component per
//! l-subset I of the rows: Λ_l[I] = det(rows I; columns a_1 … a_l). Appending a column v
//! as the last one expands along it:
//!   (Λ ∧ v)[I] = Σ_{t ∈ I} (−1)^{pos_I(t) + l − 1} · v[t] · Λ[I ∖ t],
//! a dot product of length l. Level 0 is the scalar 1, level r the determinant. A basis
//! B = (b_1 < … < b_r) shares its prefix forms with every basis that starts the same way, so
//! an enumeration in lexicographic order pays O(C(r, l)·l) per prefix of length l and only
//! r² multiplications per basis at the last level ([`Leaf`]).
//!
//! Components of level l are numbered by the rank of their row mask among the masks of
//! popcount l in increasing order ([`Tables`]).

/// The largest rank handled (wrench dimension 6).
pub const MAX_RANK: usize = 6;
/// The most components of one level: C(6, 3).
pub const MAX_COMPONENTS: usize = 20;

/// One term of an expansion: component `sub` of the previous level times row `row` of the
/// appended column, with sign `neg`.
#[derive(Clone, Copy, Debug)]
pub struct Term {
    pub row: u8,
    pub sub: u8,
    pub neg: bool,
}

/// The expansion tables for rank r.
#[derive(Clone, Debug)]
pub struct Tables {
    pub r: usize,
    /// Per level l (0..=r), the row masks of popcount l in increasing order.
    pub masks: Vec<Vec<u8>>,
    /// Per level l (1..=r) and component, its l terms.
    pub terms: Vec<Vec<Vec<Term>>>,
    /// Per level l, the terms of every component in order, l per component, with the sign
    /// as a factor ±1 (exact in floating point): the hot loop's form of `terms`.
    pub flat: Vec<Vec<(u8, u8, f64)>>,
}

fn index_in(masks: &[u8], m: u8) -> usize {
    masks
        .iter()
        .position(|&x| x == m)
        .expect("a mask of the level")
}

impl Tables {
    pub fn new(r: usize) -> Tables {
        assert!((1..=MAX_RANK).contains(&r));
        let masks: Vec<Vec<u8>> = (0..=r)
            .map(|l| {
                (0u8..(1u8 << r))
                    .filter(|m| m.count_ones() as usize == l)
                    .collect()
            })
            .collect();
        let mut terms = vec![Vec::new()];
        for l in 1..=r {
            let level: Vec<Vec<Term>> = masks[l]
                .iter()
                .map(|&m| {
                    let rows: Vec<u8> = (0..r as u8).filter(|t| m >> t & 1 == 1).collect();
                    rows.iter()
                        .enumerate()
                        .map(|(pos, &t)| Term {
                            row: t,
                            sub: index_in(&masks[l - 1], m & !(1 << t)) as u8,
                            neg: (pos + l - 1) % 2 == 1,
                        })
                        .collect()
                })
                .collect();
            terms.push(level);
        }
        let flat = terms
            .iter()
            .map(|level| {
                level
                    .iter()
                    .flatten()
                    .map(|t| (t.row, t.sub, if t.neg { -1.0 } else { 1.0 }))
                    .collect()
            })
            .collect();
        Tables {
            r,
            masks,
            terms,
            flat,
        }
    }

    /// Number of components of level l.
    pub fn width(&self, l: usize) -> usize {
        self.masks[l].len()
    }

    /// The leaf vector of a level-(r−1) form Λ: X with X·v = det(a_1 … a_{r−1}, v), i.e.
    /// X[t] = (−1)^{t + r − 1} Λ[all ∖ t] — as (sign, component) per row.
    pub fn leaf(&self) -> Vec<(bool, u8)> {
        let r = self.r;
        let all: u8 = ((1u16 << r) - 1) as u8;
        (0..r)
            .map(|t| {
                (
                    (t + r - 1) % 2 == 1,
                    index_in(&self.masks[r - 1], all & !(1 << t)) as u8,
                )
            })
            .collect()
    }
}

/// A ring the forms can be computed in.
pub trait Ops {
    type E: Clone;
    fn zero(&self) -> Self::E;
    fn one(&self) -> Self::E;
    fn mul(&self, a: &Self::E, b: &Self::E) -> Self::E;
    fn add(&self, a: &Self::E, b: &Self::E) -> Self::E;
    fn sub(&self, a: &Self::E, b: &Self::E) -> Self::E;
}

/// Λ ∧ v for Λ of level l − 1 (`prev`), v's first r entries; the result has
/// C(r, l) components.
pub fn append<O: Ops>(o: &O, t: &Tables, l: usize, prev: &[O::E], v: &[O::E]) -> Vec<O::E> {
    t.terms[l]
        .iter()
        .map(|terms| {
            let mut acc = o.zero();
            for term in terms {
                let p = o.mul(&v[term.row as usize], &prev[term.sub as usize]);
                acc = if term.neg {
                    o.sub(&acc, &p)
                } else {
                    o.add(&acc, &p)
                };
            }
            acc
        })
        .collect()
}

/// det(a_1 … a_r) by the chain of forms: Σ_l C(r, l)·l multiplications.
pub fn det<O: Ops>(o: &O, t: &Tables, cols: &[&[O::E]]) -> O::E {
    let mut base = vec![o.one()];
    for (l, v) in cols.iter().enumerate() {
        base = append(o, t, l + 1, &base, v);
    }
    base[0].clone()
}

/// det(a_1 … a_r) and the Cramer numerators N_i = det(a_1 … a_{i−1}, m, a_{i+1} … a_r)
/// (the column i replaced by m = −w), for r columns, by shared prefix forms: Λ_l and, for
/// i ≤ l, Λ_l^{(i)} with a_i replaced by m. Σ_l (l + 1)·C(r, l)·l multiplications.
pub fn cramer<O: Ops>(o: &O, t: &Tables, cols: &[&[O::E]], m: &[O::E]) -> (O::E, Vec<O::E>) {
    let r = t.r;
    debug_assert_eq!(cols.len(), r);
    let mut base = vec![o.one()];
    let mut repl: Vec<Vec<O::E>> = Vec::new();
    for l in 1..=r {
        let v = cols[l - 1];
        let mut next: Vec<Vec<O::E>> = repl.iter().map(|f| append(o, t, l, f, v)).collect();
        next.push(append(o, t, l, &base, m));
        base = append(o, t, l, &base, v);
        repl = next;
    }
    (
        base[0].clone(),
        repl.into_iter().map(|f| f[0].clone()).collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use polybound_exact::{OrderedField, Rational};

    struct Q;
    impl Ops for Q {
        type E = Rational;
        fn zero(&self) -> Rational {
            Rational::zero()
        }
        fn one(&self) -> Rational {
            Rational::one()
        }
        fn mul(&self, a: &Rational, b: &Rational) -> Rational {
            a.clone() * b
        }
        fn add(&self, a: &Rational, b: &Rational) -> Rational {
            a.clone() + b
        }
        fn sub(&self, a: &Rational, b: &Rational) -> Rational {
            a.clone() - b
        }
    }

    /// det by Gaussian elimination in Q: the reference.
    fn det(m: &[Vec<Rational>]) -> Rational {
        let n = m.len();
        let mut a: Vec<Vec<Rational>> = m.to_vec();
        let mut d = Rational::one();
        for c in 0..n {
            let Some(p) = (c..n).find(|&r| !a[r][c].is_zero()) else {
                return Rational::zero();
            };
            if p != c {
                a.swap(p, c);
                d = -d;
            }
            d *= &a[c][c];
            for r in c + 1..n {
                let f = a[r][c].clone() / &a[c][c];
                for k in c..n {
                    let x = a[r][k].clone() - f.clone() * &a[c][k];
                    a[r][k] = x;
                }
            }
        }
        d
    }

    /// `cramer` equals elimination for every rank 1…6 on pseudo-random integer matrices
    /// (including singular ones with a repeated column).
    #[test]
    fn cramer_equals_elimination() {
        let mut z: u64 = 12345;
        let mut rnd = || {
            z ^= z << 13;
            z ^= z >> 7;
            z ^= z << 17;
            Rational::from_i64((z % 11) as i64 - 5)
        };
        for r in 1..=MAX_RANK {
            let t = Tables::new(r);
            for trial in 0..20 {
                let mut cols: Vec<Vec<Rational>> =
                    (0..r).map(|_| (0..r).map(|_| rnd()).collect()).collect();
                if trial == 0 && r > 1 {
                    cols[1] = cols[0].clone();
                }
                let m: Vec<Rational> = (0..r).map(|_| rnd()).collect();
                let refs: Vec<&[Rational]> = cols.iter().map(|c| c.as_slice()).collect();
                let (d, ns) = cramer(&Q, &t, &refs, &m);
                // rows of the matrix whose columns are `cols`
                let rows = |cs: &[Vec<Rational>]| -> Vec<Vec<Rational>> {
                    (0..r)
                        .map(|i| cs.iter().map(|c| c[i].clone()).collect())
                        .collect()
                };
                assert_eq!(d, det(&rows(&cols)), "r = {r}");
                for i in 0..r {
                    let mut ci = cols.clone();
                    ci[i] = m.clone();
                    assert_eq!(ns[i], det(&rows(&ci)), "r = {r}, i = {i}");
                }
                // The leaf vector reproduces the last level.
                let mut base = vec![Rational::one()];
                for l in 1..r {
                    base = append(&Q, &t, l, &base, &cols[l - 1]);
                }
                let x: Rational = t
                    .leaf()
                    .iter()
                    .enumerate()
                    .map(|(row, &(neg, c))| {
                        let p = base[c as usize].clone() * &cols[r - 1][row];
                        if neg {
                            -p
                        } else {
                            p
                        }
                    })
                    .fold(Rational::zero(), |a, b| a + b);
                assert_eq!(x, d);
            }
        }
    }
}
