//! The stream against a brute force in the field (every r-subset of the columns solved by
//! Gaussian elimination on all W rows), on integer, decimal, Q(√3), rank-deficient and
//! near-singular grasps in R³ and R⁶.

use super::*;
use polybound_exact::{parse_number, OrderedField, Quadratic};

type Q = Quadratic;

fn num(s: &str) -> Q {
    parse_number(s).unwrap().value
}

/// Solves Ḡ_B y = −w on all W rows (consistent systems only): `None` when the columns are
/// dependent.
fn solve_all_rows<const W: usize>(cols: &[[Q; W]], basis: &[usize], w: &[Q; W]) -> Option<Vec<Q>> {
    let r = basis.len();
    let mut m: Vec<Vec<Q>> = (0..W)
        .map(|i| {
            let mut row: Vec<Q> = basis.iter().map(|&j| cols[j][i].clone()).collect();
            row.push(-w[i].clone());
            row
        })
        .collect();
    let mut piv = Vec::new();
    for c in 0..r {
        let row = c; // every column before c found its pivot (else `?` returned)
        let p = (row..W).find(|&i| !m[i][c].is_zero())?;
        m.swap(p, row);
        for i in 0..W {
            if i != row && !m[i][c].is_zero() {
                let f = m[i][c].clone() / &m[row][c];
                for k in c..=r {
                    let x = m[i][k].clone() - f.clone() * &m[row][k];
                    m[i][k] = x;
                }
            }
        }
        piv.push(row);
    }
    Some(
        (0..r)
            .map(|c| m[piv[c]][r].clone() / &m[piv[c]][c])
            .collect(),
    )
}

/// Every r-subset in lexicographic order.
fn subsets(n: usize, r: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut s: Vec<usize> = (0..r).collect();
    if r > n {
        return out;
    }
    loop {
        out.push(s.clone());
        let mut i = r;
        while i > 0 && s[i - 1] == n - r + i - 1 {
            i -= 1;
        }
        if i == 0 {
            return out;
        }
        s[i - 1] += 1;
        for t in i..r {
            s[t] = s[t - 1] + 1;
        }
    }
}

fn contains(i: Interval, x: &Q) -> bool {
    let lo =
        <Q as OrderedField>::from_rational(&num_rational::BigRational::from_float(i.lo).unwrap());
    let hi =
        <Q as OrderedField>::from_rational(&num_rational::BigRational::from_float(i.hi).unwrap());
    lo <= *x && *x <= hi
}

/// The stream's solutions equal the brute force's: same bases in the same order, the same
/// supports, exact values equal, enclosures holding them; returns how many bases the exact
/// solver decided.
fn check<const W: usize>(cols: &[[Q; W]], wrenches: &[[Q; W]]) -> u64 {
    let active = vec![true; cols.len()];
    let prep = Prepared::<W>::new(cols, &active, wrenches).expect("balanced");
    let rank = prep.rank;
    let cand: Vec<usize> = prep.candidates.iter().map(|&j| j as usize).collect();
    let s = Stream::new(prep);
    for (ri, w) in wrenches.iter().enumerate() {
        let mut got: Vec<Sv<W>> = Vec::new();
        s.for_each(ri, |v| got.push(*v));
        let mut want: Vec<(Vec<usize>, Vec<Q>)> = Vec::new();
        for b in subsets(cand.len(), rank) {
            let basis: Vec<usize> = b.iter().map(|&t| cand[t]).collect();
            if let Some(y) = solve_all_rows(cols, &basis, w) {
                want.push((basis, y));
            }
        }
        assert_eq!(got.len(), want.len(), "number of bases");
        for (g, (basis, y)) in got.iter().zip(&want) {
            let gb: Vec<usize> = g.basis().iter().map(|&j| j as usize).collect();
            assert_eq!(&gb, basis);
            let support: Vec<usize> = basis
                .iter()
                .zip(y)
                .filter(|(_, v)| !v.is_zero())
                .map(|(&j, _)| j)
                .collect();
            let gs: Vec<usize> = g.support().iter().map(|&j| j as usize).collect();
            assert_eq!(gs, support, "support of basis {basis:?}");
            let exact: Vec<(u32, Q)> = s.exact_values(g);
            for (t, (j, x)) in exact.iter().enumerate() {
                let want_x = &y[basis.iter().position(|&b| b == *j as usize).unwrap()];
                assert_eq!(x, want_x, "y_{j} of basis {basis:?}");
                assert!(
                    contains(s.kappa(*j) * g.y[t], x),
                    "enclosure of y_{j}: {:?} ∌ {x}",
                    g.y[t]
                );
            }
        }
        // The list order and coordinate comparisons against the exact values.
        let dense: Vec<Vec<Q>> = got.iter().map(|v| s.dense(v)).collect();
        for a in 0..got.len().min(40) {
            for b in 0..got.len().min(40) {
                assert_eq!(
                    s.cmp_list(&got[a], &got[b]),
                    dense[a].cmp(&dense[b]),
                    "list order {a} vs {b}"
                );
                // One support, one solution (and equal solutions have equal supports).
                assert_eq!(
                    s.same_solution(&got[a], &got[b]),
                    dense[a] == dense[b],
                    "same_solution {a} vs {b}"
                );
                for (ta, &j) in got[a].support().iter().enumerate() {
                    if let Some(tb) = got[b].support().iter().position(|&x| x == j) {
                        let (x, y) = (&dense[a][j as usize], &dense[b][j as usize]);
                        assert_eq!(s.cmp_value(&got[a], ta, &got[b], tb), x.cmp(y));
                        assert_eq!(
                            s.cmp_abs_value(&got[a], ta, &got[b], tb),
                            x.abs().cmp(&y.abs())
                        );
                    }
                }
            }
        }
    }
    Stats::get(&s.stats.exact_solves)
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn int(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

fn planar_column(p: [Q; 2], v: [Q; 2]) -> [Q; 3] {
    let t = p[0].clone() * &v[1] - p[1].clone() * &v[0];
    [v[0].clone(), v[1].clone(), t]
}

fn spatial_column(p: &[Q; 3], v: &[Q; 3]) -> [Q; 6] {
    let c = [
        p[1].clone() * &v[2] - p[2].clone() * &v[1],
        p[2].clone() * &v[0] - p[0].clone() * &v[2],
        p[0].clone() * &v[1] - p[1].clone() * &v[0],
    ];
    [
        v[0].clone(),
        v[1].clone(),
        v[2].clone(),
        c[0].clone(),
        c[1].clone(),
        c[2].clone(),
    ]
}

#[test]
fn planar_integer_grasps() {
    let mut g = Rng(7);
    for k in 2..7 {
        let mut cols = Vec::new();
        for _ in 0..k {
            let p = [Q::from_i64(g.int(-3, 3)), Q::from_i64(g.int(-3, 3))];
            let n = [Q::from_i64(g.int(-2, 2)), Q::from_i64(g.int(1, 2))];
            cols.push(planar_column(p.clone(), [n[1].clone(), -n[0].clone()]));
            cols.push(planar_column(p, n));
        }
        let w = [
            Q::from_i64(g.int(-2, 2)),
            Q::from_i64(g.int(-2, 2)),
            Q::from_i64(g.int(-2, 2)),
        ];
        // Small integers: every determinant is exact in f64, nothing falls back.
        assert_eq!(
            check::<3>(&cols, &[w.clone(), [Q::zero(), Q::zero(), Q::zero()]]),
            0
        );
    }
}

#[test]
fn planar_decimal_and_surd_grasps() {
    let mut g = Rng(99);
    for (k, surd) in [(3, false), (5, false), (4, true), (6, true)] {
        let mut cols = Vec::new();
        for i in 0..k {
            let d = |g: &mut Rng| num(&format!("{}.{:04}", g.int(-60, 60), g.int(0, 9999)));
            let p = [d(&mut g), d(&mut g)];
            let n = if surd {
                let dirs = [
                    ("sqrt(3)/2", "1/2"),
                    ("1/2", "-sqrt(3)/2"),
                    ("-1", "0"),
                    ("0", "1"),
                ];
                let (a, b) = dirs[i % 4];
                [num(a), num(b)]
            } else {
                [
                    num(&format!("0.{:06}", g.int(1, 999999))),
                    num(&format!("-0.{:06}", g.int(1, 999999))),
                ]
            };
            cols.push(planar_column(p.clone(), [n[1].clone(), -n[0].clone()]));
            cols.push(planar_column(p, n));
        }
        let w = [num("12.5"), num("-40.25"), num("310.75")];
        check::<3>(&cols, &[w]);
    }
}

#[test]
fn spatial_grasps_rank_six_and_three() {
    let mut g = Rng(3);
    for k in [3usize, 4] {
        let mut cols = Vec::new();
        for _ in 0..k {
            let p: [Q; 3] = std::array::from_fn(|_| Q::from_i64(g.int(-3, 3)));
            for _ in 0..3 {
                let v: [Q; 3] = std::array::from_fn(|_| Q::from_i64(g.int(-2, 2)));
                cols.push(spatial_column(&p, &v));
            }
        }
        let w: [Q; 6] = std::array::from_fn(|_| Q::from_i64(g.int(-2, 2)));
        check::<6>(&cols, &[w]);
    }
    // Frictionless legs under a table: rank 3 (rows f_z, τ_x, τ_y), with decimals.
    let leg = |x: &str, y: &str| {
        spatial_column(
            &[num(x), num(y), Q::zero()],
            &[Q::zero(), Q::zero(), Q::one()],
        )
    };
    let cols = vec![
        leg("0", "0"),
        leg("1.5", "0"),
        leg("0", "1.25"),
        leg("0.5", "0.5"),
    ];
    let w = [
        Q::zero(),
        Q::zero(),
        num("-9.81"),
        num("0.1"),
        num("-0.2"),
        Q::zero(),
    ];
    check::<6>(&cols, &[w]);
}

/// Columns that are nearly dependent with large decimal entries: the filter must hand
/// such bases to the exact solver (and exactly dependent ones must be dropped).
#[test]
fn near_singular_bases_go_to_the_exact_solver() {
    let cols = vec![
        [num("123456.7891"), num("-98765.4321"), num("1")],
        [num("123456.7892"), num("-98765.4321"), num("1")],
        [num("246913.5783"), num("-197530.8642"), num("2")], // col0 + col1
        [num("0.0001"), num("0"), num("0")],
        [num("-3.5"), num("2.25"), num("7")],
    ];
    let w = [num("1"), num("2"), num("3")];
    let exact = check::<3>(&cols, &[w]);
    assert!(
        exact > 0,
        "the dependent triples fall back to the exact solver"
    );
}

/// Repeated columns and a wrench on a column: degenerate solutions (support smaller than
/// the basis) come out of several bases, each with the same exact point.
#[test]
fn degenerate_solutions() {
    let cols = vec![
        [num("1"), num("0"), num("0")],
        [num("0"), num("1"), num("0")],
        [num("1"), num("0"), num("0")],
        [num("0"), num("0"), num("1")],
        [num("1"), num("1"), num("1")],
    ];
    let w = [num("-2"), num("0"), num("0")];
    check::<3>(&cols, &[w]);
}

/// A grasp at 1e7 with perturbations of 1e−8 (entries past 2⁵³ after scaling): found by
/// the sign-off's filter-edge property test, where the stream's least Δα_n differed from
/// the exact route's.
#[test]
fn large_entries_with_tiny_perturbations() {
    let num = |s: &str| parse_number(s).unwrap().value;
    let contacts = [
        (("20000000.1", "-1e7"), ("-1", "2.00000001")),
        (("2e7", "0"), ("-1", "1")),
        (("-2e7", "-1e7"), ("1", "2")),
    ];
    let mut cols: Vec<[Q; 3]> = Vec::new();
    for ((px, py), (nx, ny)) in contacts {
        let (px, py, nx, ny) = (num(px), num(py), num(nx), num(ny));
        let t = [ny.clone(), -nx.clone()];
        for v in [t, [nx.clone(), ny.clone()]] {
            let m = px.clone() * &v[1] - py.clone() * &v[0];
            cols.push([v[0].clone(), v[1].clone(), m]);
        }
    }
    let w = [num("0"), num("0"), num("-1e7")];
    check::<3>(&cols, &[w]);
}
