//! The cheap route (vertices y_B(w_r), docs/math.md fact 4) against a brute force by linear
//! programming: for every tope X, the convex piece {y ∈ K̄_X : −Ḡy ∈ W} (Proposition 3.2)
//! is an LP over (y, λ) with −Ḡy = Σ λ_r w_r, Σ λ_r = 1, λ ≥ 0, X_j y_j ≥ 0; the extremes,
//! the verdict and the least preload scale follow from its optima. Both are exact, so they
//! must agree exactly — on hand-made grasps and on random ones.

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::topes::topes;
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_signoff::{
    evaluate, extremes, min_preload_scale, preload_scale, sign_off, synthesize, vertices,
    Inequality, Objective, Setup,
};
use polybound_simplex::{Outcome, Problem, Relation, Sense};
use proptest::prelude::*;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}
fn frac(p: i64, q: i64) -> Rational {
    r(p) / r(q)
}

fn grasp(contacts: &[(i64, i64, i64, i64)]) -> GraspMatrix<Rational> {
    GraspMatrix::new(
        &contacts
            .iter()
            .map(|&(px, py, nx, ny)| PointContact {
                position: [r(px), r(py)],
                normal: [r(nx), r(ny)],
            })
            .collect::<Vec<_>>(),
    )
}

/// min (or max) of `objective`·y over the piece of tope `x` across the wrench set; `None`
/// when the piece is empty.
fn piece_opt(
    g: &GraspMatrix<Rational>,
    ws: &[[Rational; 3]],
    x: &[i8],
    objective: Vec<(usize, Rational)>,
    sense: Sense,
) -> Option<Rational> {
    let n = g.dim();
    let mut lp = Problem::new(n + ws.len());
    for j in 0..n {
        lp.set_free(j);
    }
    for row in 0..3 {
        let mut coeffs: Vec<(usize, Rational)> =
            (0..n).map(|j| (j, g.columns[j][row].clone())).collect();
        coeffs.extend(ws.iter().enumerate().map(|(i, w)| (n + i, w[row].clone())));
        lp.add_constraint(coeffs, Relation::Eq, r(0));
    }
    lp.add_constraint(
        (0..ws.len()).map(|i| (n + i, r(1))).collect(),
        Relation::Eq,
        r(1),
    );
    for (j, s) in x.iter().enumerate() {
        lp.add_constraint(vec![(j, r(*s as i64))], Relation::Ge, r(0));
    }
    lp.set_objective(sense, objective);
    match lp.solve() {
        Outcome::Optimal(s) => Some(s.value),
        Outcome::Infeasible => None,
        Outcome::Unbounded => panic!("pieces of P̄ are bounded (Proposition 3.1)"),
    }
}

/// Coefficients of slack_q(y_i) over y.
fn slack_coeffs(q: Inequality, i: usize, mu: &Rational) -> Vec<(usize, Rational)> {
    match q {
        Inequality::Normal => vec![(2 * i + 1, r(1))],
        Inequality::SlipPositive => vec![(2 * i + 1, mu.clone()), (2 * i, r(-1))],
        Inequality::SlipNegative => vec![(2 * i + 1, mu.clone()), (2 * i, r(1))],
    }
}

struct Brute {
    min_normal: Vec<Rational>,
    max_tangential: Vec<Rational>,
    /// min over P̄ of slack_q(y_i), per contact and inequality.
    min_slack: Vec<[Rational; 3]>,
}

fn brute(g: &GraspMatrix<Rational>, ws: &[[Rational; 3]], mu: &[Rational]) -> Brute {
    let k = g.dim() / 2;
    let mut out = Brute {
        min_normal: vec![],
        max_tangential: vec![],
        min_slack: vec![],
    };
    let ts = topes(g);
    let best = |obj: &dyn Fn() -> Vec<(usize, Rational)>, sense: Sense| -> Rational {
        let vals: Vec<Rational> = ts
            .iter()
            .filter_map(|x| piece_opt(g, ws, &x.0, obj(), sense))
            .collect();
        assert!(!vals.is_empty(), "P̄ is nonempty");
        match sense {
            Sense::Minimize => vals.into_iter().min().unwrap(),
            Sense::Maximize => vals.into_iter().max().unwrap(),
        }
    };
    for (i, m) in mu.iter().enumerate().take(k) {
        out.min_normal
            .push(best(&|| vec![(2 * i + 1, r(1))], Sense::Minimize));
        let hi = best(&|| vec![(2 * i, r(1))], Sense::Maximize);
        let lo = best(&|| vec![(2 * i, r(1))], Sense::Minimize);
        out.max_tangential.push(hi.max(-lo));
        out.min_slack
            .push(Inequality::ALL.map(|q| best(&|| slack_coeffs(q, i, m), Sense::Minimize)));
    }
    out
}

/// Everything the cheap route computes, asserted against the brute force.
fn agree(
    contacts: &[(i64, i64, i64, i64)],
    ws: &[[Rational; 3]],
    mu: &[Rational],
    f0: Option<Vec<[Rational; 2]>>,
) {
    let g = grasp(contacts);
    let k = contacts.len();
    let vs = vertices(&g, ws).expect("balanced");
    let ext = extremes(&vs, k);
    let b = brute(&g, ws, mu);
    for i in 0..k {
        assert_eq!(ext[i].min_normal, b.min_normal[i], "m_{i}");
        assert_eq!(ext[i].max_tangential, b.max_tangential[i], "M_{i}");
        // the recorded vertex attains it
        assert_eq!(vs[ext[i].min_normal_at].y[2 * i + 1], ext[i].min_normal);
        assert_eq!(
            vs[ext[i].max_tangential_at].y[2 * i].abs(),
            ext[i].max_tangential
        );
    }
    let zero = vec![[r(0), r(0)]; k];
    let f = f0.clone().unwrap_or(zero);
    // Verdict: fails iff some slack f0-slack + min y-slack < 0.
    let e = evaluate(&vs, mu, &f);
    let brute_fails = (0..k).any(|i| {
        Inequality::ALL.iter().enumerate().any(|(qi, q)| {
            (q.slack(&mu[i], &f[i][0], &f[i][1]) + &b.min_slack[i][qi]).is_negative()
        })
    });
    assert_eq!(e.worst.is_some(), brute_fails, "verdict");
    // Least scale from the same slack minima.
    let mut lower = r(0);
    let mut upper: Option<Rational> = None;
    let mut possible = true;
    for i in 0..k {
        for (qi, q) in Inequality::ALL.iter().enumerate() {
            let a = q.slack(&mu[i], &f[i][0], &f[i][1]);
            let bb = b.min_slack[i][qi].clone();
            if a.is_zero() {
                possible &= !bb.is_negative();
            } else if a.is_positive() {
                lower = lower.max(-bb / &a);
            } else {
                let u = -bb / &a;
                upper = Some(upper.map_or(u.clone(), |x: Rational| x.min(u)));
            }
        }
    }
    let brute_scale = if !possible || upper.as_ref().is_some_and(|u| *u < lower) {
        None
    } else {
        Some(lower)
    };
    assert_eq!(min_preload_scale(&vs, mu, &f), brute_scale, "least scale");
    assert_eq!(
        preload_scale(&vs, mu, &f).and_then(|s| s.greatest),
        if brute_scale.is_some() { upper } else { None },
        "greatest scale"
    );
    // A failure comes with a stiffness whose response is within 1 % of the witness vertex.
    let s = sign_off(&Setup {
        grasp: g.clone(),
        friction: mu.to_vec(),
        preload: f0,
        wrench_vertices: ws.to_vec(),
    })
    .unwrap();
    if let Some(w) = &s.stiffness_witness {
        assert!(w.found(), "a stiffness witness exists");
        let y = &vs[s.evaluation.worst.as_ref().unwrap().vertex].y;
        let resp = w.response.as_ref().unwrap();
        let d = resp
            .iter()
            .zip(y)
            .map(|(a, b)| (a.clone() - b).abs())
            .max()
            .unwrap();
        assert!(d <= w.tolerance);
        assert!(w
            .stiffness
            .as_ref()
            .unwrap()
            .iter()
            .all(|x| x.is_positive()));
    }
    // Synthesis: an optimal preload passes, is in equilibrium, and is least in its ray.
    for obj in [Objective::Max, Objective::Sum] {
        if let Ok(x) = synthesize(&g, &vs, mu, obj) {
            let flat: Vec<Rational> = x.preload.iter().flat_map(|p| p.iter().cloned()).collect();
            assert!(g.apply(&flat).iter().all(|v| v.is_zero()), "Ḡ f0 = 0");
            assert!(
                evaluate(&vs, mu, &x.preload).worst.is_none(),
                "the preload passes"
            );
            if x.value.is_positive() {
                assert_eq!(
                    min_preload_scale(&vs, mu, &x.preload),
                    Some(r(1)),
                    "optimal"
                );
            }
        }
    }
}

fn w(x: i64, y: i64, t: i64) -> [Rational; 3] {
    [r(x), r(y), r(t)]
}

#[test]
fn milling_fixture_by_both_routes() {
    // fixtures/signoff/milling-fixture-*.json, scaled by 1/50 to keep the LPs small.
    let contacts = [(2, 0, 0, 1), (6, 0, 0, 1), (0, 1, 1, 0), (7, 3, -1, -1)];
    let mut ws = Vec::new();
    for fx in [-4, 4] {
        for fy in [-6, 0] {
            for t in [-42, 18] {
                ws.push(w(fx, fy, t));
            }
        }
    }
    let mu = vec![frac(3, 10); 4];
    let f0 = vec![[r(0), r(5)], [r(0), r(15)], [r(0), r(20)], [r(0), r(20)]];
    agree(&contacts, &ws, &mu, Some(f0));
}

#[test]
fn rational_example_grasps_by_both_routes() {
    // Example 1's geometry with the normals (−1, ±1) (not unit: α scales, verdicts do not).
    let ex1 = [(1, -1, -1, 1), (1, 1, -1, -1)];
    agree(
        &ex1,
        &[w(-1, 0, 0)],
        &[r(3), r(3)],
        Some(vec![[r(1), r(1)], [r(-1), r(1)]]),
    );
    agree(&ex1, &[w(0, 0, 1), w(0, 0, 3)], &[r(2), r(2)], None);
    agree(&ex1, &[w(-1, 0, 0)], &[frac(1, 2), frac(1, 2)], None);
    // A preload on the cone's edge (μ = 1 and the kernel at 45°): no scale helps.
    let g = grasp(&ex1);
    let vs = vertices(&g, &[w(-1, 0, 0)]).unwrap();
    assert_eq!(
        min_preload_scale(&vs, &[r(1), r(1)], &[[r(1), r(1)], [r(-1), r(1)]]),
        None
    );
    // Three contacts: a triangle-like grasp with a set of three wrenches.
    agree(
        &[(0, -2, 0, 1), (2, 1, -2, -1), (-2, 1, 2, -1)],
        &[w(0, 0, 1), w(1, -1, 0), w(-1, 0, 2)],
        &[r(1), frac(1, 2), r(2)],
        None,
    );
}

/// A random kernel element as a preload (integer combination of a kernel basis).
fn kernel_preload(g: &GraspMatrix<Rational>, coefs: &[i64]) -> Vec<[Rational; 2]> {
    let e = g.kernel_basis();
    let mut f = vec![r(0); g.dim()];
    for (v, c) in e.iter().zip(coefs) {
        for (fj, vj) in f.iter_mut().zip(v) {
            *fj = fj.clone() + vj.clone() * r(*c);
        }
    }
    f.chunks(2).map(|c| [c[0].clone(), c[1].clone()]).collect()
}

fn contact_strategy() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-3i64..=3, -3i64..=3, -2i64..=2, -2i64..=2)
        .prop_filter("nonzero normal", |&(_, _, nx, ny)| nx != 0 || ny != 0)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 40, .. ProptestConfig::default() })]

    #[test]
    fn random_grasps_agree_with_the_lp_brute_force(
        contacts in prop::collection::vec(contact_strategy(), 2..=3),
        wrenches in prop::collection::vec((-3i64..=3, -3i64..=3, -3i64..=3), 1..=3),
        mus in prop::collection::vec(prop::sample::select(vec![(0i64, 1i64), (3, 10), (1, 2), (1, 1), (2, 1)]), 3),
        coefs in prop::collection::vec(-3i64..=3, 6),
        with_preload in any::<bool>(),
    ) {
        let g = grasp(&contacts);
        let mut ws: Vec<[Rational; 3]> = Vec::new();
        for (x, y, t) in wrenches {
            let v = w(x, y, t);
            if !ws.contains(&v) { ws.push(v); }
        }
        prop_assume!(ws.iter().all(|x| g.balances(x)));
        let k = contacts.len();
        let mu: Vec<Rational> = mus.iter().take(k).map(|&(p, q)| frac(p, q)).collect();
        let f0 = with_preload.then(|| kernel_preload(&g, &coefs));
        agree(&contacts, &ws, &mu, f0);
    }
}

/// On Example 3 (Q(√3)): each of the 16 vertices of P̄ is realised by a stiffness within 1 %, with p
/// from `interior_point` whatever its scale, and with σ rounded into Q where it is irrational.
#[test]
fn every_vertex_of_example_3_has_a_stiffness() {
    use polybound_exact::{parse_number, Quadratic};
    use polybound_signoff::{stiffness_witness, stiffness_witness_of};
    let q = |t: &str| parse_number(t).unwrap().value;
    let contacts: Vec<PointContact<Quadratic>> = [
        (["0", "-1"], ["0", "1"]),
        (["sqrt(3)/2", "1/2"], ["-sqrt(3)/2", "-1/2"]),
        (["-sqrt(3)/2", "1/2"], ["sqrt(3)/2", "-1/2"]),
    ]
    .iter()
    .map(|(p, n)| PointContact {
        position: [q(p[0]), q(p[1])],
        normal: [q(n[0]), q(n[1])],
    })
    .collect();
    let g = GraspMatrix::new(&contacts);
    let w = [q("0"), q("0"), q("1")];
    let vs = vertices(&g, std::slice::from_ref(&w)).unwrap();
    // The paper says 18; exactly there are 16 (crates/geometry/tests/paper.rs).
    assert_eq!(vs.len(), 16);
    let mut irrational = 0;
    for v in &vs {
        let s = stiffness_witness(&g, &v.y, &w);
        assert!(s.found(), "{:?}", v.y);
        // Knowing the basis (rank 3 when it has 3 columns) changes nothing.
        assert_eq!(stiffness_witness_of(&g, &v.y, &w, &v.basis), s);
        let d = s.distance.unwrap();
        assert!(d <= s.tolerance);
        // σ is exact and positive; the response lies in U.
        let sigma = s.stiffness.unwrap();
        assert!(sigma.iter().all(|x| x.is_positive()));
        let resp = s.response.unwrap();
        let back = g.apply(&resp);
        assert!(back.iter().zip(&w).all(|(a, b)| (a.clone() + b).is_zero()));
        irrational += usize::from(v.y.iter().any(|x| x.to_quadratic().as_rational().is_none()));
    }
    assert!(
        irrational > 0,
        "some vertices are irrational, so σ was rounded"
    );
}
