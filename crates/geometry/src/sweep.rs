//! Topes of the central arrangement {p ∈ R³ : ḡ_j · p = 0} by sweeping each great circle:
//! O(k² log k) exact predicates for the arrangement, its tope count and an implicit form of
//! every tope; writing the topes out is Θ(k) per tope on top of that.
//!
//! On the unit sphere the planes are great circles. Columns that are parallel give one
//! plane (`plane_of`); the sign of ḡ_c on a side of its plane is that side's sign times
//! sign(ḡ_c · ḡ_rep). For each distinct plane a, the other distinct planes b cut it in the
//! lines u_b = ḡ_a × ḡ_b. They are sorted by angle in [0, π) around ḡ_a with two exact
//! predicates (no constructions, no square roots):
//!
//! - orient(b, c) = sign det(ḡ_a, ḡ_b, ḡ_c), because (ḡ_a × ḡ_b) × (ḡ_a × ḡ_c) =
//!   det(ḡ_a, ḡ_b, ḡ_c) ḡ_a: u_c is counter-clockwise of u_b (seen from ḡ_a) within (0, π);
//! - dot(b, c) = sign(|ḡ_a|² ḡ_b·ḡ_c − (ḡ_a·ḡ_b)(ḡ_a·ḡ_c)) = sign(u_b · u_c) (Binet–Cauchy),
//!
//! each u_b first turned (by its sign s_b) into the half-open half-plane starting at the
//! first line u_0. Equal angles are one line: the *class* of planes through it. Walking the
//! circle, crossing a line flips exactly the planes of its class (a plane b ≠ a through the
//! line crosses the circle there transversally); after half a turn every other plane has
//! flipped, so the second half is the first negated. The arc after line i, on side σ of
//! plane a, is the cell with sign vector ±V_i(σ), and every cell is reached: each cell has
//! a facet on some plane, and a facet on plane a is exactly one arc (another plane through
//! an interior point of the facet would cut the cell).
//!
//! Count: by Euler's formula on the sphere (V − E + F = 2, the circles meet pairwise so the
//! graph is connected), with d(ℓ) the number of distinct planes through a line ℓ: V = 2L,
//! E = 2 Σ_ℓ d(ℓ), so F = 2 + 2 Σ_ℓ (d(ℓ) − 1) — counted at each line's smallest plane. In
//! general position this is 2 + 2k(2k − 1) (Lemma 3.5); all planes through one line (rank
//! 2): 2d; one plane: 2.
//!
//! The predicates are evaluated in any [`Exact`] ring: `i128` for rational grasps scaled to
//! integer entries of at most [`crate::fast::TOPE_ENTRY_BITS`] bits (|det| < 2⁹³, the
//! Binet–Cauchy difference < 2¹²⁵: no overflow), or the grasp's own field.

use polybound_exact::OrderedField;
use std::cmp::Ordering;
use std::collections::HashSet;

/// The ring operations the sweep's predicates need (exact: no rounding).
pub trait Exact: Clone {
    fn mul(&self, o: &Self) -> Self;
    fn sub(&self, o: &Self) -> Self;
    fn add(&self, o: &Self) -> Self;
    fn sign(&self) -> i8;
}

impl Exact for i128 {
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sign(&self) -> i8 {
        self.signum() as i8
    }
}

impl Exact for polybound_exact::BigInt {
    fn mul(&self, o: &Self) -> Self {
        self * o
    }
    fn sub(&self, o: &Self) -> Self {
        self - o
    }
    fn add(&self, o: &Self) -> Self {
        self + o
    }
    fn sign(&self) -> i8 {
        match self.cmp(&polybound_exact::BigInt::default()) {
            std::cmp::Ordering::Less => -1,
            std::cmp::Ordering::Equal => 0,
            std::cmp::Ordering::Greater => 1,
        }
    }
}

/// An element a + b√d of Z[√d] (d > 0 not a square) as an [`Exact`] ring element; its
/// sign by the squaring rule: when a and b differ in sign, a + b√d has a's sign iff
/// a² > d·b².
#[derive(Clone, Debug)]
pub struct InZSqrt {
    pub a: polybound_exact::BigInt,
    pub b: polybound_exact::BigInt,
    pub d: i64,
}

impl Exact for InZSqrt {
    fn mul(&self, o: &Self) -> Self {
        InZSqrt {
            a: &self.a * &o.a + &self.b * &o.b * self.d,
            b: &self.a * &o.b + &self.b * &o.a,
            d: self.d,
        }
    }
    fn sub(&self, o: &Self) -> Self {
        InZSqrt {
            a: &self.a - &o.a,
            b: &self.b - &o.b,
            d: self.d,
        }
    }
    fn add(&self, o: &Self) -> Self {
        InZSqrt {
            a: &self.a + &o.a,
            b: &self.b + &o.b,
            d: self.d,
        }
    }
    fn sign(&self) -> i8 {
        let (sa, sb) = (Exact::sign(&self.a), Exact::sign(&self.b));
        if sb == 0 || sa == sb {
            return sa;
        }
        if sa == 0 {
            return sb;
        }
        let (a2, db2) = (&self.a * &self.a, &self.b * &self.b * self.d);
        if a2 > db2 {
            sa
        } else {
            sb
        }
    }
}

/// A field element as an [`Exact`] ring element.
#[derive(Clone, Debug)]
pub struct InField<F>(pub F);

impl<F: OrderedField> Exact for InField<F> {
    fn mul(&self, o: &Self) -> Self {
        InField(self.0.clone() * &o.0)
    }
    fn sub(&self, o: &Self) -> Self {
        InField(self.0.clone() - &o.0)
    }
    fn add(&self, o: &Self) -> Self {
        InField(self.0.clone() + &o.0)
    }
    fn sign(&self) -> i8 {
        crate::signs::sign_of(&self.0)
    }
}

fn dot<T: Exact>(u: &[T; 3], v: &[T; 3]) -> T {
    u[0].mul(&v[0]).add(&u[1].mul(&v[1])).add(&u[2].mul(&v[2]))
}

fn cross<T: Exact>(u: &[T; 3], v: &[T; 3]) -> [T; 3] {
    [
        u[1].mul(&v[2]).sub(&u[2].mul(&v[1])),
        u[2].mul(&v[0]).sub(&u[0].mul(&v[2])),
        u[0].mul(&v[1]).sub(&u[1].mul(&v[0])),
    ]
}

fn det<T: Exact>(a: &[T; 3], b: &[T; 3], c: &[T; 3]) -> T {
    dot(a, &cross(b, c))
}

fn is_zero3<T: Exact>(u: &[T; 3]) -> bool {
    u.iter().all(|x| x.sign() == 0)
}

/// One great circle (a distinct plane) of the sweep.
#[derive(Clone, Debug)]
pub struct Circle {
    /// The plane's representative column (smallest index among its parallel columns).
    pub plane: usize,
    /// The sign vector of the first arc (just past the first line) on the side σ = +
    /// (ḡ_plane · p > 0), over every column.
    pub start: Vec<i8>,
    /// The classes of planes through each line, in angular order (class 0 is the first
    /// line, where the walk starts); crossing line i flips `classes[i]`'s columns.
    pub classes: Vec<Vec<usize>>,
}

/// The arrangement in implicit form: per distinct plane, one sign vector and the sorted
/// classes of its lines. O(k²) space; every tope is ±(start with the flips of classes
/// 1..=i applied), with the side σ on the circle's own columns.
#[derive(Clone, Debug)]
pub struct Sweep {
    /// Number of columns.
    pub columns: usize,
    /// The representative column of each column's plane.
    pub plane_of: Vec<usize>,
    /// sign(ḡ_c · ḡ_{plane_of[c]}) per column c.
    pub orientation: Vec<i8>,
    /// The columns of each plane, indexed by representative (empty for non-representatives).
    pub members: Vec<Vec<usize>>,
    pub circles: Vec<Circle>,
}

impl Sweep {
    /// Builds the sweep: O(n²) parallel tests, then per plane O(n log n) predicates.
    pub fn new<T: Exact>(g: &[[T; 3]]) -> Sweep {
        let n = g.len();
        let mut plane_of: Vec<usize> = (0..n).collect();
        let mut orientation = vec![1i8; n];
        let mut reps: Vec<usize> = Vec::new();
        for c in 0..n {
            if let Some(&r) = reps.iter().find(|&&r| is_zero3(&cross(&g[r], &g[c]))) {
                plane_of[c] = r;
                orientation[c] = dot(&g[r], &g[c]).sign();
            } else {
                reps.push(c);
            }
        }
        let mut members = vec![Vec::new(); n];
        for c in 0..n {
            members[plane_of[c]].push(c);
        }
        let circles = reps
            .iter()
            .map(|&a| circle(g, a, &reps, &plane_of, &orientation, &members))
            .collect();
        Sweep {
            columns: n,
            plane_of,
            orientation,
            members,
            circles,
        }
    }

    /// The number of topes, 2 + 2 Σ_ℓ (d(ℓ) − 1), from the classes alone: O(k²).
    pub fn tope_count(&self) -> usize {
        if self.circles.is_empty() {
            return 0;
        }
        let mut s = 0;
        for c in &self.circles {
            for class in &c.classes {
                // Count line ℓ once, at its smallest plane.
                let planes: Vec<usize> = class
                    .iter()
                    .filter(|&&j| self.plane_of[j] == j)
                    .copied()
                    .collect();
                if planes.iter().all(|&b| b > c.plane) {
                    s += planes.len();
                }
            }
        }
        2 + 2 * s
    }

    /// Calls `visit` with every tope at least once (each arc's four sign vectors ±V(σ)):
    /// Θ(k) per call, O(k²) calls.
    pub fn for_each_tope(&self, mut visit: impl FnMut(&[i8])) {
        let mut neg = vec![0i8; self.columns];
        for c in &self.circles {
            let own = &self.members[c.plane];
            let mut plus = c.start.clone();
            let mut minus = c.start.clone();
            for &j in own {
                minus[j] = -minus[j];
            }
            let arcs = c.classes.len().max(1);
            for i in 0..arcs {
                if i > 0 {
                    for &j in &c.classes[i] {
                        plus[j] = -plus[j];
                        minus[j] = -minus[j];
                    }
                }
                for v in [&plus, &minus] {
                    visit(v);
                    for (x, y) in neg.iter_mut().zip(v.iter()) {
                        *x = -*y;
                    }
                    visit(&neg);
                }
            }
        }
    }

    /// Every tope, sorted and distinct.
    pub fn topes(&self) -> Vec<Vec<i8>> {
        let mut found: HashSet<Vec<i8>> = HashSet::new();
        self.for_each_tope(|v| {
            if !found.contains(v) {
                found.insert(v.to_vec());
            }
        });
        let mut v: Vec<Vec<i8>> = found.into_iter().collect();
        v.sort_unstable();
        v
    }

    /// The least tope (in the sorted order of [`Sweep::topes`]) that `signs` conforms to
    /// (equal on the nonzeros of `signs`), without writing the topes out: O(support) per
    /// candidate, and a comparison with the best so far only for conforming ones.
    pub fn first_conforming(&self, signs: &[i8]) -> Option<Vec<i8>> {
        let support: Vec<usize> = (0..signs.len()).filter(|&j| signs[j] != 0).collect();
        let mut best: Option<Vec<i8>> = None;
        let mut consider = |v: &[i8], s: i8| {
            if support.iter().all(|&j| s * v[j] == signs[j]) {
                let smaller = match &best {
                    None => true,
                    Some(b) => {
                        let mut ord = Ordering::Equal;
                        for (x, y) in v.iter().zip(b) {
                            ord = (s * x).cmp(y);
                            if ord != Ordering::Equal {
                                break;
                            }
                        }
                        ord == Ordering::Less
                    }
                };
                if smaller {
                    best = Some(v.iter().map(|x| s * x).collect());
                }
            }
        };
        for c in &self.circles {
            let own = &self.members[c.plane];
            let mut plus = c.start.clone();
            let mut minus = c.start.clone();
            for &j in own {
                minus[j] = -minus[j];
            }
            for i in 0..c.classes.len().max(1) {
                if i > 0 {
                    for &j in &c.classes[i] {
                        plus[j] = -plus[j];
                        minus[j] = -minus[j];
                    }
                }
                for s in [1i8, -1] {
                    consider(&plus, s);
                    consider(&minus, s);
                }
            }
        }
        best
    }
}

/// The circle of plane `a`: its lines sorted by angle, grouped into classes, and the sign
/// vector of the first arc.
fn circle<T: Exact>(
    g: &[[T; 3]],
    a: usize,
    reps: &[usize],
    plane_of: &[usize],
    orientation: &[i8],
    members: &[Vec<usize>],
) -> Circle {
    let ga = &g[a];
    let others: Vec<usize> = reps.iter().copied().filter(|&b| b != a).collect();
    let mut start = vec![0i8; g.len()];
    let Some(&b0) = others.first() else {
        // A single plane: two topes, the sides.
        for (c, s) in start.iter_mut().enumerate() {
            *s = orientation[c];
        }
        return Circle {
            plane: a,
            start,
            classes: Vec::new(),
        };
    };
    let aa = dot(ga, ga);
    let ab: Vec<T> = g.iter().map(|gb| dot(ga, gb)).collect();
    let orient = |b: usize, c: usize| det(ga, &g[b], &g[c]).sign();
    let dotsign = |b: usize, c: usize| aa.mul(&dot(&g[b], &g[c])).sub(&ab[b].mul(&ab[c])).sign();
    // s_b turns u_b into the half-open half-plane [0, π) measured from u_{b0}.
    let half_sign = |b: usize| {
        let o = orient(b0, b);
        if o > 0 || (o == 0 && dotsign(b0, b) > 0) {
            1i8
        } else {
            -1
        }
    };
    let s: Vec<(usize, i8)> = others.iter().map(|&b| (b, half_sign(b))).collect();
    let mut sorted = s.clone();
    sorted.sort_by(|&(b, sb), &(c, sc)| match sb * sc * orient(b, c) {
        1 => Ordering::Less,
        -1 => Ordering::Greater,
        _ => Ordering::Equal,
    });
    let mut classes: Vec<Vec<usize>> = Vec::new();
    let mut prev: Option<(usize, i8)> = None;
    for &(b, sb) in &sorted {
        let same = prev.is_some_and(|(p, sp)| sp * sb * orient(p, b) == 0);
        if !same {
            classes.push(Vec::new());
        }
        classes
            .last_mut()
            .expect("pushed above")
            .extend(members[b].iter().copied());
        prev = Some((b, sb));
    }
    // The first arc: p = u_0 + εe with u_0 = ḡ_a × ḡ_{b0} (the first line: angle 0) and
    // e = ḡ_a × u_0 (the direction of increasing angle). ḡ_c·u_0 = det(ḡ_c, ḡ_a, ḡ_{b0});
    // ḡ_c·e = (ḡ_a·ḡ_{b0})(ḡ_a·ḡ_c) − |ḡ_a|² ḡ_{b0}·ḡ_c; both vanish only on plane a.
    for (c, sc) in start.iter_mut().enumerate() {
        *sc = if plane_of[c] == a {
            orientation[c]
        } else {
            let d1 = det(&g[c], ga, &g[b0]).sign();
            if d1 != 0 {
                d1
            } else {
                ab[b0].mul(&ab[c]).sub(&aa.mul(&dot(&g[b0], &g[c]))).sign()
            }
        };
    }
    Circle {
        plane: a,
        start,
        classes,
    }
}

/// The sweep of a grasp matrix's columns: by `i128` predicates when the columns scale to
/// small integers, by `BigInt` ones when they scale to larger integers, in Z[√d] for a
/// Q(√d) grasp, in the field otherwise (never, for the fields polybound reads).
pub fn sweep_of<F: OrderedField>(g: &crate::GraspMatrix<F>) -> Sweep {
    if let Some(big) = crate::fast::big_integer_columns(&g.columns) {
        if let Some(ints) = crate::fast::narrow(&big, crate::fast::TOPE_ENTRY_BITS) {
            return Sweep::new(&ints);
        }
        // Rational entries too large for i128 (decimal CAD data): scaled to integers all
        // the same (a positive factor per column changes no sign), so no operation reduces
        // a fraction.
        return Sweep::new(&big);
    }
    if let Some(surd) = crate::fast::surd_integer_columns(&g.columns) {
        return Sweep::new(&surd);
    }
    let cols: Vec<[InField<F>; 3]> = g.columns.iter().map(|c| c.clone().map(InField)).collect();
    Sweep::new(&cols)
}
