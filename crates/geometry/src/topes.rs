//! Topes of the central arrangement {p ∈ R³ : ḡ_j · p = 0} (docs/math.md fact 1).
//!
//! Every full-dimensional cell C of a central arrangement in R³ whose normals span R³ has a
//! vertex ray u (a line where two planes meet), an edge of C leaving u along some direction e
//! tangent to one of the planes through u, and lies on one side f of that edge. The sign of
//! ḡ_j at the point u + εe + ε²f (ε → 0⁺) is the first nonzero of (ḡ_j·u, ḡ_j·e, ḡ_j·f):
//! a *lexicographic sign*. So the topes are exactly the lexicographic signs over
//! u = ±ḡ_a × ḡ_b (a < b, not parallel), e = ±u × ḡ_l (l ∈ {a, b}: every plane through u
//! pairs with a or b to give the same u, so edges along all of them are reached), f = ±u × e.
//! When the normals span only a plane (rank 2: every plane contains one line) the same
//! construction works with u that line. No 2^(2k) search and no special cases for several
//! planes through one line, parallel planes or repeated columns.
//!
//! That construction ([`topes_generic`]) costs C(2k, 2) pairs × 16 candidates × 2k dot
//! products = O(k³) field operations and is kept as the reference; [`topes`] uses the
//! great-circle sweep of [`crate::sweep`] instead (O(k² log k) predicates). At most
//! 2 + 2k(2k − 1) distinct topes (Lemma 3.5).

use crate::grasp::GraspMatrix;
use crate::linalg::{cross, dot3, scale3};
use crate::signs::{sign_of, SignVector};
use polybound_exact::OrderedField;
use std::collections::BTreeSet;

/// A grasp matrix of wrench dimension W viewed as a planar one, when W = 3.
fn as_planar<F: OrderedField, const W: usize>(g: &GraspMatrix<F, W>) -> Option<GraspMatrix<F, 3>> {
    (W == 3).then(|| GraspMatrix {
        columns: g
            .columns
            .iter()
            .map(|c| [c[0].clone(), c[1].clone(), c[2].clone()])
            .collect(),
        active: g.active.clone(),
    })
}

/// The sorted tope sign vectors (0 on inactive coordinates; a planar grasp has none).
///
/// Planar: by the great-circle sweep ([`crate::sweep`]): O(k² log k) predicates, then Θ(k)
/// per tope written out. Otherwise from the arrangement's rays ([`crate::cocircuits`],
/// which falls back to the incremental LPs of [`crate::incremental`] when the normals do
/// not span R^W).
pub fn topes<F: OrderedField, const W: usize>(g: &GraspMatrix<F, W>) -> Vec<SignVector> {
    match as_planar(g) {
        Some(p) => crate::sweep::sweep_of(&p)
            .topes()
            .into_iter()
            .map(SignVector)
            .collect(),
        None => crate::cocircuits::topes(g),
    }
}

/// The number of topes, `topes(g).len()`, without writing any out: planar in O(k² log k)
/// by the sweep, otherwise as the number of NBC sets of the normals' matroid (the kernel's
/// [`polybound_kernel::Stream::tope_count`], docs/kernel.md).
pub fn tope_count<F: OrderedField, const W: usize>(g: &GraspMatrix<F, W>) -> usize {
    match as_planar(g) {
        Some(p) => crate::sweep::sweep_of(&p).tope_count(),
        None => match polybound_kernel::Prepared::<W>::new(&g.columns, &g.active, &[]) {
            Ok(p) => polybound_kernel::Stream::new(p).tope_count() as usize,
            Err(_) => 1, // no hyperplane: one cell
        },
    }
}

/// The first tope of `topes(g)` that `signs` conforms to, without writing the topes out.
pub fn first_conforming_tope<F: OrderedField>(
    g: &GraspMatrix<F>,
    signs: &SignVector,
) -> Option<SignVector> {
    crate::sweep::sweep_of(g)
        .first_conforming(&signs.0)
        .map(SignVector)
}

/// [`topes`] by lexicographic signs in the field (any entries).
pub fn topes_generic<F: OrderedField>(g: &GraspMatrix<F>) -> Vec<SignVector> {
    let cols = &g.columns;
    let n = cols.len();
    let mut found = BTreeSet::new();
    let neg = -F::one();
    for a in 0..n {
        for b in a + 1..n {
            let u0 = cross(&cols[a], &cols[b]);
            if u0.iter().all(|x| x.is_zero()) {
                continue; // parallel planes meet in no line
            }
            for u in [u0.clone(), scale3(&neg, &u0)] {
                for l in [a, b] {
                    let e0 = cross(&u, &cols[l]);
                    for e in [e0.clone(), scale3(&neg, &e0)] {
                        let f0 = cross(&u, &e);
                        for f in [f0.clone(), scale3(&neg, &f0)] {
                            found.insert(lexicographic_sign(cols, &u, &e, &f));
                        }
                    }
                }
            }
        }
    }
    found.into_iter().collect()
}

/// The sign vector of Ḡᵀ(u + εe + ε²f) for infinitesimal ε > 0.
pub fn lexicographic_sign<F: OrderedField>(
    cols: &[[F; 3]],
    u: &[F; 3],
    e: &[F; 3],
    f: &[F; 3],
) -> SignVector {
    SignVector(
        cols.iter()
            .map(|c| {
                let s = sign_of(&dot3(c, u));
                if s != 0 {
                    return s;
                }
                let s = sign_of(&dot3(c, e));
                if s != 0 {
                    return s;
                }
                sign_of(&dot3(c, f))
            })
            .collect(),
    )
}

/// A point p strictly inside the cell of tope `x` (sign(Ḡᵀp) = x), found by an LP:
/// maximise t subject to x_j ḡ_j·p ≥ t, −1 ≤ p_i ≤ 1. `None` if `x` is not a tope.
///
/// The answer is always [`interior_point_lp`]'s (the reports print σ computed from p, so p
/// must not depend on the route). First the LP's dual, which has 4 rows instead of 2k + 6,
/// is solved: minimise h·y subject to Mᵀy = (0, 0, 0, 1), y ≥ 0, where the primal reads
/// M(p, t) ≤ h. If its optimal basis B has every y_B > 0, complementary slackness forces the
/// four constraints of B to be tight at *every* primal optimum, and their rows are
/// independent, so the primal optimum is unique: the solution of M_B (p, t) = h_B, which is
/// therefore what the primal simplex returns too. Otherwise (a degenerate dual: the primal
/// optimum may be a face) the primal LP itself is solved.
pub fn interior_point<F: OrderedField>(g: &GraspMatrix<F>, x: &SignVector) -> Option<[F; 3]> {
    if let Some(unique) = interior_point_by_cuts(g, x) {
        return unique;
    }
    let all: Vec<usize> = (0..g.columns.len()).collect();
    match interior_point_by_dual(g, x, &all) {
        Some(unique) => unique.map(|(p, _)| p),
        None => interior_point_lp(g, x),
    }
}

/// The LP on a subset S of the tope's constraints, growing S by the constraints its
/// optimum violates (a cutting-plane loop). When the subset's dual certifies a unique
/// optimum (p*, t*) that satisfies every constraint, it is the unique optimum of the whole
/// LP too: the whole LP's optimal value is at most the subset's (fewer constraints), p*
/// attains it, and every optimum of the whole LP is an optimum of the subset's, which has
/// only p*. So the answer is [`interior_point_lp`]'s, from LPs of a few dozen columns
/// instead of 2k + 6. `None` (fall back to the whole LP) when the dual of a subset is
/// degenerate or the loop runs long; small grasps go straight to the whole LP.
fn interior_point_by_cuts<F: OrderedField>(
    g: &GraspMatrix<F>,
    x: &SignVector,
) -> Option<Option<[F; 3]>> {
    let n = g.columns.len();
    if n <= 24 {
        return None;
    }
    let slack = |j: usize, p: &[F; 3], t: &F| {
        let c = &g.columns[j];
        let d = c[0].clone() * &p[0] + c[1].clone() * &p[1] + c[2].clone() * &p[2];
        let d = if x.0[j] < 0 { -d } else { d };
        d - t
    };
    // Start from a spread of the constraints; add at most 8 violated ones per round.
    let mut active: Vec<usize> = (0..n).step_by(n.div_ceil(12)).collect();
    for _round in 0..12 {
        let (p, t) = match interior_point_by_dual(g, x, &active)? {
            // t* ≤ 0 already on a subset: the whole LP (more constraints) cannot do better.
            None => return Some(None),
            Some(sol) => sol,
        };
        let mut violated: Vec<(F, usize)> = (0..n)
            .filter(|j| !active.contains(j))
            .map(|j| (slack(j, &p, &t), j))
            .filter(|(s, _)| s.is_negative())
            .collect();
        if violated.is_empty() {
            return Some(Some(p));
        }
        violated.sort();
        active.extend(violated.iter().take(8).map(|(_, j)| *j));
    }
    None
}

/// On the constraints `cols` of the tope (and the box): `Some(answer)` when the dual
/// certifies a unique primal optimum (p*, t*) — `Some(None)` when t* ≤ 0 — and `None` to
/// fall back.
fn interior_point_by_dual<F: OrderedField>(
    g: &GraspMatrix<F>,
    x: &SignVector,
    cols: &[usize],
) -> Option<Option<([F; 3], F)>> {
    use polybound_simplex::{minimize_standard, Outcome};
    let n = cols.len();
    // Primal rows M(p, t) ≤ h: −x_j ḡ_j·p + t ≤ 0 (j in cols); p_i ≤ 1; −p_i ≤ 1.
    let mut rows: Vec<[F; 4]> = Vec::with_capacity(n + 6);
    for &j in cols {
        let c = &g.columns[j];
        let s = F::from_i64(-(x.0[j] as i64));
        rows.push([s.clone() * &c[0], s.clone() * &c[1], s * &c[2], F::one()]);
    }
    let mut h = vec![F::zero(); n];
    for i in 0..3 {
        for sign in [F::one(), -F::one()] {
            let mut r = [F::zero(), F::zero(), F::zero(), F::zero()];
            r[i] = sign;
            rows.push(r);
            h.push(F::one());
        }
    }
    let a: Vec<Vec<F>> = (0..4)
        .map(|i| rows.iter().map(|r| r[i].clone()).collect())
        .collect();
    let c = [F::zero(), F::zero(), F::zero(), F::one()];
    let Outcome::Optimal(sol) = minimize_standard(&a, &c, &h) else {
        return None; // cannot happen (the primal is feasible and bounded); fall back
    };
    if !sol.value.is_positive() {
        return Some(None); // the optimum t* = h·y* ≤ 0: not a tope, as the primal says
    }
    if sol.basis.len() != 4 || sol.basis.iter().any(|&j| !sol.x[j].is_positive()) {
        return None;
    }
    let m: Vec<Vec<F>> = sol.basis.iter().map(|&j| rows[j].to_vec()).collect();
    let rhs: Vec<F> = sol.basis.iter().map(|&j| h[j].clone()).collect();
    let z = crate::linalg::solve_square(&m, &rhs)?;
    Some(Some((
        [z[0].clone(), z[1].clone(), z[2].clone()],
        z[3].clone(),
    )))
}

/// [`interior_point`] by the primal LP in the general form (2k + 6 rows).
pub fn interior_point_lp<F: OrderedField>(g: &GraspMatrix<F>, x: &SignVector) -> Option<[F; 3]> {
    use polybound_simplex::{Outcome, Problem, Relation, Sense};
    // variables p0 p1 p2 (free), t (free); constraint x_j ḡ_j·p − t ≥ 0.
    let mut lp = Problem::new(4);
    for v in 0..4 {
        lp.set_free(v);
    }
    for (c, s) in g.columns.iter().zip(&x.0) {
        let s = F::from_i64(*s as i64);
        let mut row: Vec<(usize, F)> = (0..3).map(|i| (i, s.clone() * &c[i])).collect();
        row.push((3, -F::one()));
        lp.add_constraint(row, Relation::Ge, F::zero());
    }
    for i in 0..3 {
        lp.add_constraint(vec![(i, F::one())], Relation::Le, F::one());
        lp.add_constraint(vec![(i, F::one())], Relation::Ge, -F::one());
    }
    lp.set_objective(Sense::Maximize, vec![(3, F::one())]);
    match lp.solve() {
        Outcome::Optimal(s) if s.value.is_positive() => {
            Some([s.x[0].clone(), s.x[1].clone(), s.x[2].clone()])
        }
        _ => None,
    }
}
