//! The f64 sign-off (`polybound_float::signoff`) against the exact one (`polybound-signoff`,
//! in Q) on generated grasps: small-integer contacts (degenerate arrangements are common),
//! wrench sets of 1–3 vertices, friction from {0, 3/10, 1/2, 1, 2, 3}, and preloads of three
//! kinds — a random integer combination of the exact kernel basis, and the exact optimal
//! preload times 1 (exactly on the cones' boundary where it binds), 2 (inside) and 1/2
//! (outside).
//!
//! What is asserted, with τ_i the float engine's slack tolerance (ε(1 + μ_i)F/|n_i|,
//! ε = 1e-9, F the data's force scale; module doc of `polybound_float::signoff`):
//! - both refuse an unbalanced wrench, at the same wrench vertex;
//! - the same vertex count (the same distinct basic solutions);
//! - extremes m_i, M_i within 1e-9·max(|exact|, F);
//! - the verdict equals the exact verdict whenever the exact worst slack is exactly 0 (on a
//!   cone boundary: both pass) or farther than 2τ from 0; in between (0 < |slack| ≤ 2τ)
//!   the engines may disagree — that is the float engine's documented blind spot
//!   (docs/signoff.md, "Float engine"), and only there is the verdict comparison skipped;
//! - with the same verdict, per-contact verdicts agree and the least preload scale agrees
//!   to 1e-9 relative;
//! - preload synthesis: the same feasibility and optimal value to 1e-9 relative.

use polybound_core::floats::to_f64;
use polybound_exact::{OrderedField, Rational};
use polybound_float::signoff::{self as fs, FloatSetup, SignoffError, SynthesisObjective};
use polybound_float::{FloatGrasp, Tolerances};
use polybound_geometry::{GraspMatrix, PointContact};
use polybound_signoff::{self as es, Inequality, Objective, Setup};
use proptest::prelude::*;

const TOL: Tolerances = Tolerances { rel: 1e-9 };

fn f(x: &Rational) -> f64 {
    to_f64(&x.to_quadratic())
}

/// One generated case: contacts (px, py, nx, ny), wrench vertices, μ per contact (text p/q).
#[derive(Clone, Debug)]
struct Case {
    contacts: Vec<(i64, i64, i64, i64)>,
    wrenches: Vec<(i64, i64, i64)>,
    mus: Vec<(i64, i64)>,
}

impl Case {
    fn exact(&self, preload: Option<Vec<[Rational; 2]>>) -> Setup<Rational> {
        let r = Rational::from_i64;
        let pcs: Vec<PointContact<Rational>> = self
            .contacts
            .iter()
            .map(|&(px, py, nx, ny)| PointContact {
                position: [r(px), r(py)],
                normal: [r(nx), r(ny)],
            })
            .collect();
        Setup {
            grasp: GraspMatrix::new(&pcs),
            friction: self.mus.iter().map(|&(p, q)| r(p) / r(q)).collect(),
            preload,
            wrench_vertices: self
                .wrenches
                .iter()
                .map(|&(x, y, t)| [r(x), r(y), r(t)])
                .collect(),
        }
    }

    /// The same setup rounded to f64 (every value is a small integer or p/q, the preload
    /// any rational).
    fn float(&self, s: &Setup<Rational>) -> FloatSetup {
        FloatSetup {
            grasp: FloatGrasp {
                positions: self
                    .contacts
                    .iter()
                    .map(|&(px, py, _, _)| [px as f64, py as f64])
                    .collect(),
                normals: self
                    .contacts
                    .iter()
                    .map(|&(_, _, nx, ny)| [nx as f64, ny as f64])
                    .collect(),
            },
            friction: s.friction.iter().map(f).collect(),
            preload: s
                .preload
                .as_ref()
                .map(|p| p.iter().map(|c| [f(&c[0]), f(&c[1])]).collect()),
            wrench_vertices: self
                .wrenches
                .iter()
                .map(|&(x, y, t)| [x as f64, y as f64, t as f64])
                .collect(),
        }
    }
}

/// |float − exact| ≤ 1e-9·max(|exact|, scale).
fn close(exact: &Rational, float: f64, scale: f64) -> bool {
    let e = f(exact);
    (e - float).abs() <= 1e-9 * e.abs().max(scale)
}

/// The exact worst slack over every vertex, contact and inequality, in units of the float
/// engine's τ_i; `None` when it is exactly 0 (a boundary case); ±∞ when τ_i = 0.
fn exact_worst_in_tau(
    s: &Setup<Rational>,
    vs: &[es::Vertex<Rational>],
    tau: &[f64],
) -> Option<f64> {
    let f0 = s.preload_or_zero();
    let mut worst: Option<Rational> = None;
    let mut worst_tau = f64::INFINITY;
    for v in vs {
        for (i, mu) in s.friction.iter().enumerate() {
            let ft = f0[i][0].clone() + &v.y[2 * i];
            let fnn = f0[i][1].clone() + &v.y[2 * i + 1];
            for q in Inequality::ALL {
                let slack = q.slack(mu, &ft, &fnn);
                let x = if tau[i] > 0.0 {
                    f(&slack) / tau[i]
                } else if slack.is_negative() {
                    f64::NEG_INFINITY
                } else if slack.is_zero() {
                    0.0
                } else {
                    f64::INFINITY
                };
                if worst.as_ref().is_none_or(|w| slack < *w) {
                    worst = Some(slack);
                }
                worst_tau = worst_tau.min(x);
            }
        }
    }
    match worst {
        Some(w) if w.is_zero() => None,
        _ => Some(worst_tau),
    }
}

/// Compares the two sign-offs of one setup; returns whether the verdicts were in the
/// float engine's blind spot (0 < |exact worst slack| ≤ 2τ).
fn compare(case: &Case, s: &Setup<Rational>) -> Result<bool, TestCaseError> {
    let fsetup = case.float(s);
    let exact = es::sign_off(s);
    let float = fs::sign_off(&fsetup, &TOL);
    let (e, r) = match (exact, float) {
        (Err(e), Err(SignoffError::Unbalanced { wrench_vertex, .. })) => {
            prop_assert_eq!(
                e.wrench_vertex,
                wrench_vertex,
                "both refuse the same vertex"
            );
            return Ok(false);
        }
        (Ok(e), Ok(r)) => (e, r),
        (e, r) => {
            return Err(TestCaseError::fail(format!(
                "one engine refused: exact {:?}, float {:?}",
                e.err(),
                r.err()
            )))
        }
    };
    let tol = &r.tolerances;
    let scale = tol.load_scale.max(tol.preload_scale);
    prop_assert_eq!(e.vertices.len(), r.vertices.len(), "vertex counts");
    for (a, b) in e.extremes.iter().zip(&r.extremes) {
        prop_assert!(
            close(&a.min_normal, b.min_normal, scale),
            "m: {} vs {}",
            a.min_normal,
            b.min_normal
        );
        prop_assert!(
            close(&a.max_tangential, b.max_tangential, scale),
            "M: {} vs {}",
            a.max_tangential,
            b.max_tangential
        );
    }
    let worst = exact_worst_in_tau(s, &e.vertices, &tol.slack);
    let blind = matches!(worst, Some(m) if m.abs() <= 2.0);
    if blind {
        return Ok(true);
    }
    prop_assert_eq!(
        e.passes(),
        r.passes(),
        "verdicts (exact worst slack {:?} τ)",
        worst
    );
    for (a, b) in e
        .evaluation
        .per_contact
        .iter()
        .zip(&r.evaluation.per_contact)
    {
        prop_assert_eq!(a.is_none(), b.is_none(), "per-contact verdicts");
    }
    if let (Some(a), Some(b)) = (&e.evaluation.worst, &r.evaluation.worst) {
        // a separation is reported before any slip, by both
        prop_assert_eq!(
            a.inequality == Inequality::Normal,
            b.inequality == fs::Inequality::Normal
        );
    }
    match (&e.preload_scale, &r.preload_scale) {
        (None, None) => {}
        (Some(a), Some(b)) => {
            prop_assert!(
                close(&a.least, b.least, 1.0),
                "least scale {} vs {}",
                a.least,
                b.least
            )
        }
        (a, b) => prop_assert!(false, "preload scale: exact {:?}, float {:?}", a, b),
    }
    Ok(false)
}

fn compare_synthesis(s: &Setup<Rational>, fsetup: &FloatSetup) -> Result<(), TestCaseError> {
    let Ok(evs) = es::vertices(&s.grasp, &s.wrench_vertices) else {
        return Ok(());
    };
    let fvs = fs::vertices(&fsetup.grasp, &fsetup.wrench_vertices, &TOL)
        .map_err(|e| TestCaseError::fail(format!("float vertices: {e}")))?;
    for (obj, fobj) in [
        (Objective::Max, SynthesisObjective::Max),
        (Objective::Sum, SynthesisObjective::Sum),
    ] {
        let a = es::synthesize(&s.grasp, &evs, &s.friction, obj);
        let b = fs::synthesize(&fsetup.grasp, &fvs, &fsetup.friction, fobj, &TOL)
            .map_err(|e| TestCaseError::fail(format!("float synthesis: {e}")))?;
        prop_assert_eq!(a.is_ok(), b.is_ok(), "feasibility");
        if let (Ok(a), Ok(b)) = (a, b) {
            prop_assert!(
                close(&a.value, b.value, 1e-12),
                "optimum {} vs {}",
                a.value,
                b.value
            );
        }
    }
    Ok(())
}

fn contact() -> impl Strategy<Value = (i64, i64, i64, i64)> {
    (-3i64..=3, -3i64..=3, -3i64..=3, -3i64..=3)
        .prop_filter("nonzero normal", |&(_, _, nx, ny)| nx != 0 || ny != 0)
}

fn case() -> impl Strategy<Value = Case> {
    (2usize..=5).prop_flat_map(|k| {
        (
            prop::collection::vec(contact(), k),
            prop::collection::vec((-3i64..=3, -3i64..=3, -3i64..=3), 1..=3),
            prop::collection::vec(
                prop::sample::select(vec![(0, 1), (3, 10), (1, 2), (1, 1), (2, 1), (3, 1)]),
                k,
            ),
        )
            .prop_map(|(contacts, wrenches, mus)| Case {
                contacts,
                wrenches,
                mus,
            })
    })
}

/// Σ c_b · (kernel basis vector b), as per-contact (α_t, α_n).
fn kernel_preload(s: &Setup<Rational>, coefs: &[i64]) -> Vec<[Rational; 2]> {
    let mut y = vec![Rational::zero(); s.grasp.dim()];
    for (v, c) in s.grasp.kernel_basis().iter().zip(coefs) {
        for (yj, vj) in y.iter_mut().zip(v) {
            *yj = yj.clone() + vj.clone() * Rational::from_i64(*c);
        }
    }
    y.chunks(2).map(|c| [c[0].clone(), c[1].clone()]).collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, .. ProptestConfig::default() })]

    #[test]
    fn float_sign_off_agrees_with_exact_sign_off(
        case in case(),
        coefs in prop::collection::vec(-3i64..=3, 10),
    ) {
        let bare = case.exact(None);
        compare(&case, &bare)?;
        compare_synthesis(&bare, &case.float(&bare))?;
        let with = case.exact(Some(kernel_preload(&bare, &coefs)));
        compare(&case, &with)?;
        // the exact optimum ×1 (boundary), ×2 (inside), ×1/2 (outside where it binds)
        if let Ok(vs) = es::vertices(&bare.grasp, &bare.wrench_vertices) {
            if let Ok(opt) = es::synthesize(&bare.grasp, &vs, &bare.friction, Objective::Max) {
                for factor in [Rational::from_i64(1), Rational::from_i64(2), Rational::from_i64(1) / Rational::from_i64(2)] {
                    let p = opt.preload.iter().map(|c| [c[0].clone() * &factor, c[1].clone() * &factor]).collect();
                    let blind = compare(&case, &case.exact(Some(p)))?;
                    prop_assert!(!blind || factor != Rational::from_i64(1), "the boundary case is exact 0, never blind");
                }
            }
        }
    }
}

/// The generator is not vacuous: over 200 deterministic cases it yields balanced and
/// unbalanced grasps, passing and failing sign-offs (optimal preloads pass, halved ones
/// mostly fail), so the property above compares both verdicts.
#[test]
fn generated_cases_cover_pass_fail_and_unbalanced() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let mut runner = TestRunner::new_with_rng(
        Config::default(),
        TestRng::deterministic_rng(RngAlgorithm::ChaCha),
    );
    let (mut unbalanced, mut pass, mut fail) = (0, 0, 0);
    for _ in 0..200 {
        let c = case().new_tree(&mut runner).unwrap().current();
        let bare = c.exact(None);
        let Ok(vs) = es::vertices(&bare.grasp, &bare.wrench_vertices) else {
            unbalanced += 1;
            continue;
        };
        let Ok(opt) = es::synthesize(&bare.grasp, &vs, &bare.friction, Objective::Max) else {
            continue;
        };
        for factor in [
            Rational::from_i64(1),
            Rational::from_i64(1) / Rational::from_i64(2),
        ] {
            let p = opt
                .preload
                .iter()
                .map(|x| [x[0].clone() * &factor, x[1].clone() * &factor])
                .collect();
            match fs::sign_off(&c.float(&c.exact(Some(p))), &TOL) {
                Ok(r) if r.passes() => pass += 1,
                Ok(_) => fail += 1,
                Err(_) => {}
            }
        }
    }
    assert!(
        unbalanced > 0 && pass > 10 && fail > 10,
        "unbalanced {unbalanced}, pass {pass}, fail {fail}"
    );
}
