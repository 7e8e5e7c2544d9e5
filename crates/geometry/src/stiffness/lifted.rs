//! The linear programs over the lifted pieces L_X(W), one per tope: extremes, membership and
//! minimisers over P̄_S(W) without vertices, for any number of contacts.

use super::{Intervals, StiffnessError};
use crate::grasp::GraspMatrix;
use crate::signs::SignVector;
use crate::topes::topes;
use polybound_exact::OrderedField;
use polybound_simplex::{Outcome, Problem, Relation, Sense};

/// An optimum of a linear function of y over P̄_S(W), or a point of it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LiftedPoint<F> {
    /// The tope X whose lifted piece holds the point.
    pub tope: SignVector,
    /// The force change.
    pub y: Vec<F>,
    /// p = −q̇: y_j = σ_j ḡ_j·p with σ_j ∈ I_j where ḡ_j·p ≠ 0.
    pub p: [F; 3],
    /// Weights of the wrench vertices: the point's wrench is Σ λ_r w_r = −Ḡy.
    pub lambda: Vec<F>,
}

impl<F: OrderedField> LiftedPoint<F> {
    /// The wrench vertex r when λ = e_r.
    pub fn wrench_vertex(&self) -> Option<usize> {
        let mut nonzero = self.lambda.iter().enumerate().filter(|(_, l)| !l.is_zero());
        match (nonzero.next(), nonzero.next()) {
            (Some((r, _)), None) => Some(r),
            _ => None,
        }
    }
}

/// The lifted polyhedra L_X(W) of every tope X whose piece is nonempty, as exact LPs.
///
/// Variables (a smaller LP than one in (y, p, λ)): p (free), e_j ≥ 0 for each coordinate
/// with a_j < b_j, and λ ≥ 0, with y_j = a_j ḡ_j·p + X_j e_j, so X_j y_j = a_j s_j + e_j for
/// s_j = X_j ḡ_j·p. The constraints of L_X(W) become
/// (Σ_j a_j ḡ_j ḡ_jᵀ) p + Σ_j X_j ḡ_j e_j + Σ_r λ_r w_r = 0, Σ_r λ_r = 1,
/// e_j ≤ (b_j − a_j) s_j (b_j finite; it implies s_j ≥ 0) and s_j ≥ 0 (b_j = ∞ or a_j = b_j).
#[derive(Clone, Debug)]
pub struct LiftedPieces<F> {
    n: usize,
    /// Coordinate → index of its e variable.
    e_of: Vec<Option<usize>>,
    lo: Vec<F>,
    columns: Vec<[F; 3]>,
    wrenches: Vec<[F; 3]>,
    /// (tope, its LP without objective), for the nonempty pieces only, in tope order.
    pieces: Vec<(SignVector, Problem<F>)>,
    /// Number of topes of the arrangement.
    pub topes: usize,
    /// LPs solved so far (feasibility included).
    lps: std::cell::Cell<usize>,
}

fn e_variables<F: OrderedField>(iv: &Intervals<F>) -> (Vec<Option<usize>>, usize) {
    let mut next = 3;
    let e_of = (0..iv.len())
        .map(|j| match &iv.hi[j] {
            Some(h) if *h == iv.lo[j] => None,
            _ => {
                next += 1;
                Some(next - 1)
            }
        })
        .collect();
    (e_of, next)
}

/// L_X(W) as a [`Problem`] in the variables of [`LiftedPieces`].
fn lifted_problem<F: OrderedField>(
    g: &GraspMatrix<F>,
    iv: &Intervals<F>,
    x: &SignVector,
    wrenches: &[[F; 3]],
) -> Problem<F> {
    let n = g.dim();
    let (e_of, first_lambda) = e_variables(iv);
    let nr = wrenches.len();
    let mut lp = Problem::new(first_lambda + nr);
    for v in 0..3 {
        lp.set_free(v);
    }
    let cols = &g.columns;
    for row in 0..3 {
        let mut c: Vec<(usize, F)> = Vec::new();
        for v in 0..3 {
            let m = (0..n).fold(F::zero(), |s, j| {
                if iv.lo[j].is_zero() || cols[j][row].is_zero() || cols[j][v].is_zero() {
                    s
                } else {
                    s + iv.lo[j].clone() * &cols[j][row] * &cols[j][v]
                }
            });
            if !m.is_zero() {
                c.push((v, m));
            }
        }
        for j in 0..n {
            if let Some(e) = e_of[j] {
                if !cols[j][row].is_zero() {
                    c.push((e, F::from_i64(x.0[j] as i64) * &cols[j][row]));
                }
            }
        }
        c.extend(
            wrenches
                .iter()
                .enumerate()
                .filter(|(_, w)| !w[row].is_zero())
                .map(|(r, w)| (first_lambda + r, w[row].clone())),
        );
        lp.add_constraint(c, Relation::Eq, F::zero());
    }
    lp.add_constraint(
        (0..nr).map(|r| (first_lambda + r, F::one())).collect(),
        Relation::Eq,
        F::one(),
    );
    for j in 0..n {
        let s = F::from_i64(x.0[j] as i64);
        // c · s_j = c X_j ḡ_j·p
        let sj = |c: F| -> Vec<(usize, F)> {
            (0..3)
                .filter(|&v| !cols[j][v].is_zero())
                .map(|v| (v, c.clone() * &s * &cols[j][v]))
                .collect()
        };
        match (&iv.hi[j], e_of[j]) {
            (Some(h), Some(e)) => {
                let mut row = sj(h.clone() - &iv.lo[j]);
                row.push((e, -F::one()));
                lp.add_constraint(row, Relation::Ge, F::zero());
            }
            _ => lp.add_constraint(sj(F::one()), Relation::Ge, F::zero()),
        }
    }
    lp
}

impl<F: OrderedField> LiftedPieces<F> {
    /// The nonempty lifted pieces over conv(`wrenches`) (one feasibility LP per tope).
    pub fn new(
        g: &GraspMatrix<F>,
        iv: &Intervals<F>,
        wrenches: &[[F; 3]],
    ) -> Result<Self, StiffnessError> {
        let n = g.dim();
        if iv.len() != n {
            return Err(StiffnessError::Intervals(format!(
                "{} intervals for {n} coordinates",
                iv.len()
            )));
        }
        assert!(!wrenches.is_empty(), "LiftedPieces: no wrench");
        if wrenches.iter().any(|w| !g.balances(w)) {
            return Err(StiffnessError::Unbalanced { rank: g.rank() });
        }
        let all = topes(g);
        let count = all.len();
        let mut pieces = Vec::new();
        for x in all {
            let lp = lifted_problem(g, iv, &x, wrenches);
            if matches!(lp.solve(), Outcome::Optimal(_)) {
                pieces.push((x, lp));
            }
        }
        Ok(LiftedPieces {
            n,
            e_of: e_variables(iv).0,
            lo: iv.lo.clone(),
            columns: g.columns.clone(),
            wrenches: wrenches.to_vec(),
            lps: std::cell::Cell::new(count),
            pieces,
            topes: count,
        })
    }

    /// The topes whose sharpened piece is nonempty.
    pub fn nonempty_topes(&self) -> impl Iterator<Item = &SignVector> {
        self.pieces.iter().map(|(x, _)| x)
    }

    pub fn wrenches(&self) -> &[[F; 3]] {
        &self.wrenches
    }

    /// LPs solved so far.
    pub fn lps(&self) -> usize {
        self.lps.get()
    }

    fn first_lambda(&self) -> usize {
        3 + self.e_of.iter().flatten().count()
    }

    /// y_j as a linear form in the LP's variables, for tope x.
    fn y_form(&self, x: &SignVector, j: usize) -> Vec<(usize, F)> {
        let mut v: Vec<(usize, F)> = Vec::new();
        if !self.lo[j].is_zero() {
            for a in 0..3 {
                if !self.columns[j][a].is_zero() {
                    v.push((a, self.lo[j].clone() * &self.columns[j][a]));
                }
            }
        }
        if let Some(e) = self.e_of[j] {
            v.push((e, F::from_i64(x.0[j] as i64)));
        }
        v
    }

    /// c·y as a linear form in the LP's variables.
    fn objective(&self, x: &SignVector, c: &[(usize, F)]) -> Vec<(usize, F)> {
        let mut out: Vec<(usize, F)> = Vec::new();
        for (j, cj) in c {
            for (v, a) in self.y_form(x, *j) {
                out.push((v, a * cj));
            }
        }
        out
    }

    fn point(&self, x: &SignVector, v: &[F]) -> LiftedPoint<F> {
        let p = [v[0].clone(), v[1].clone(), v[2].clone()];
        let y = (0..self.n)
            .map(|j| {
                self.y_form(x, j)
                    .iter()
                    .fold(F::zero(), |s, (i, a)| s + a.clone() * &v[*i])
            })
            .collect();
        LiftedPoint {
            tope: x.clone(),
            y,
            p,
            lambda: v[self.first_lambda()..].to_vec(),
        }
    }

    /// The minimum of c·y over each nonempty piece, in tope order: (value, minimiser).
    pub fn minimize_each(&self, c: &[(usize, F)]) -> Vec<(F, LiftedPoint<F>)> {
        let mut out = Vec::new();
        for (x, lp) in &self.pieces {
            let mut lp = lp.clone();
            lp.set_objective(Sense::Minimize, self.objective(x, c));
            self.lps.set(self.lps.get() + 1);
            match lp.solve() {
                Outcome::Optimal(s) => out.push((s.value.clone(), self.point(x, &s.x))),
                // Nonempty (checked) and bounded (Prop. 3.1): unreachable in exact arithmetic.
                other => panic!("polybound: a sharpened piece was found nonempty and bounded, yet its LP gave {other:?}"),
            }
        }
        out
    }

    /// The minimum of c·y over P̄_S(W) and a minimiser, preferring one whose wrench is a
    /// vertex of W (`None` only when P̄_S(W) is empty, which a balanced wrench rules out).
    pub fn minimize(&self, c: &[(usize, F)]) -> Option<(F, LiftedPoint<F>)> {
        let each = self.minimize_each(c);
        let best = each.iter().map(|(v, _)| v).min()?.clone();
        let at_best = || each.iter().filter(|(v, _)| *v == best);
        if let Some((v, pt)) = at_best().find(|(_, p)| p.wrench_vertex().is_some()) {
            return Some((v.clone(), pt.clone()));
        }
        // The minimiser's wrench is inside W: try the wrench vertices it combines.
        let (_, first) = at_best().next()?;
        for (r, l) in first.lambda.iter().enumerate() {
            if l.is_zero() {
                continue;
            }
            if let Some(pt) = self.attained_at_vertex(c, &best, r) {
                return Some((best, pt));
            }
        }
        Some((best, first.clone()))
    }

    /// A minimiser of c·y over P̄_S(w_r) if its minimum there is `value`.
    fn attained_at_vertex(&self, c: &[(usize, F)], value: &F, r: usize) -> Option<LiftedPoint<F>> {
        let l = self.first_lambda() + r;
        for (x, lp) in &self.pieces {
            let mut lp = lp.clone();
            lp.add_constraint(vec![(l, F::one())], Relation::Eq, F::one());
            lp.set_objective(Sense::Minimize, self.objective(x, c));
            self.lps.set(self.lps.get() + 1);
            if let Outcome::Optimal(s) = lp.solve() {
                if s.value == *value {
                    return Some(self.point(x, &s.x));
                }
            }
        }
        None
    }

    /// Whether y ∈ P̄_S(W), with a lifted point holding it.
    pub fn contains(&self, y: &[F]) -> Option<LiftedPoint<F>> {
        let signs = SignVector::of(y);
        for (x, lp) in &self.pieces {
            if !signs.conforms_to(x) {
                continue;
            }
            let mut lp = lp.clone();
            for (j, v) in y.iter().enumerate() {
                lp.add_constraint(self.y_form(x, j), Relation::Eq, v.clone());
            }
            self.lps.set(self.lps.get() + 1);
            if let Outcome::Optimal(s) = lp.solve() {
                return Some(self.point(x, &s.x));
            }
        }
        None
    }
}
