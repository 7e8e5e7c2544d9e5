//! The 3-D sign-off against brute force (exact throughout, no floating point):
//! - the α-coordinate cone test equals the world-vector form of docs/math.md fact 7;
//! - verdict by set vertices vs. many points of conv P̄(W) (convex combinations of one
//!   wrench vertex's set vertices with conformal signs) and eq.-(25) responses
//!   y = −ΣḠᵀ(ḠΣḠᵀ)⁻¹w for random diagonal Σ > 0 (points of P, computed here);
//! - the least preload scale λ*: at λ* every vertex is in every closed cone (exactly, in
//!   Q(√D)), at λ* − 10⁻⁶ some vertex is not; likewise above the greatest scale;
//! - the inscribed pyramid lies inside the circular cone, its generators on the boundary.

use polybound_exact::{OrderedField, Quadratic, Rational};
use polybound_geometry::linalg::{null_space, solve_square};
use polybound_geometry::{GraspMatrix, SpatialContact};
use polybound_signoff::spatial::cones::{pyramid_generators, Prepared};
use polybound_signoff::spatial::evaluate::{alpha_of, evaluate, preload_scale, sign_off3, Setup3};
use polybound_signoff::spatial::{violation, Cone, Frame, SetVertex};
use polybound_signoff::surd::Root;
use proptest::prelude::*;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}
fn frac(p: i64, q: i64) -> Rational {
    Rational::new(p.into(), q.into())
}
fn cross(a: &[Rational; 3], b: &[Rational; 3]) -> [Rational; 3] {
    [
        a[1].clone() * &b[2] - a[2].clone() * &b[1],
        a[2].clone() * &b[0] - a[0].clone() * &b[2],
        a[0].clone() * &b[1] - a[1].clone() * &b[0],
    ]
}
fn dot<F: OrderedField>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + a[1].clone() * &b[1] + a[2].clone() * &b[2]
}

/// An integer right-handed frame with |u| = |v| = |n| = a²+b²+c²+d², the rows of the
/// rotation matrix of the quaternion (a, b, c, d) times its norm; `scale` multiplies u.
fn quaternion_frame(q: [i64; 4], scale: i64) -> Frame<Rational> {
    let [a, b, c, d] = q;
    let m = [
        [
            a * a + b * b - c * c - d * d,
            2 * (b * c - a * d),
            2 * (b * d + a * c),
        ],
        [
            2 * (b * c + a * d),
            a * a - b * b + c * c - d * d,
            2 * (c * d - a * b),
        ],
        [
            2 * (b * d - a * c),
            2 * (c * d + a * b),
            a * a - b * b - c * c + d * d,
        ],
    ];
    let row = |i: usize, s: i64| [r(m[i][0] * s), r(m[i][1] * s), r(m[i][2] * s)];
    Frame {
        u: row(0, scale),
        v: row(1, 1),
        n: row(2, 1),
    }
}

/// The default frame of docs/spatial.md: a = the axis of |n|'s smallest component, u = n ×
/// a, v = n × u.
fn default_frame(n: [i64; 3]) -> Frame<Rational> {
    let nn = [r(n[0]), r(n[1]), r(n[2])];
    let mut axis = 0;
    for i in 1..3 {
        if n[i].abs() < n[axis].abs() {
            axis = i;
        }
    }
    let mut a = [r(0), r(0), r(0)];
    a[axis] = r(1);
    let u = cross(&nn, &a);
    let v = cross(&nn, &u);
    Frame { u, v, n: nn }
}

/// docs/math.md fact 7 on the world vector f = α_u u + α_v v + α_n n: n·f ≥ 0 and
/// ((u·f)²/|u|² + (v·f)²/|v|²)·|n|² ≤ μ²(n·f)². Frictionless: f ∥ n.
fn world_inside(cone: &Cone<Rational>, fr: &Frame<Rational>, a: &[Rational; 3]) -> bool {
    let f: [Rational; 3] = std::array::from_fn(|x| {
        a[0].clone() * &fr.u[x] + a[1].clone() * &fr.v[x] + a[2].clone() * &fr.n[x]
    });
    let nf = dot(&fr.n, &f);
    if nf.is_negative() {
        return false;
    }
    let (uf, vf) = (dot(&fr.u, &f), dot(&fr.v, &f));
    match cone {
        Cone::Frictionless => uf.is_zero() && vf.is_zero(),
        Cone::Circular { mu } => {
            let t = uf.clone() * &uf / dot(&fr.u, &fr.u) + vf.clone() * &vf / dot(&fr.v, &fr.v);
            t * dot(&fr.n, &fr.n) <= mu.clone() * mu * &nf * &nf
        }
        Cone::Pyramid { .. } => unreachable!("not a world test"),
    }
}

#[derive(Debug)]
struct Case {
    g: GraspMatrix<Rational, 6>,
    setup: Setup3<Rational>,
}

/// A random grasp. `pairs`: two antipodal pairs — a contact at p with frame (u, v, n)
/// and one at p + t·n with frame (u, −v, −n) (right-handed) — which a normal preload N on
/// both squeezes in equilibrium (the forces Nn at p and −Nn at p + tn lie on one line:
/// their moments cancel). Otherwise k = 3 or 4 contacts at random. Frames from quaternions
/// (|u|/|n| = 1 or 2: pyramids can be evaluated) or default frames. The preload is
/// `squeeze`·(the pairs' squeeze) + a random combination of the kernel of Ḡ on the active
/// columns, divided by 10.
#[allow(clippy::too_many_arguments)]
fn case(
    pairs: bool,
    pos: &[[i64; 3]],
    quats: &[[i64; 4]],
    default: bool,
    frictionless: &[bool],
    cone_kind: u8,
    mu: Rational,
    wrenches: &[[i64; 6]],
    preload_mix: &[i64],
    squeeze: Rational,
) -> Option<Case> {
    let k = pos.len();
    let mut frames: Vec<Frame<Rational>> = (0..k)
        .map(|i| {
            let fr = quaternion_frame(quats[i], 1 + (i as i64 % 2));
            if default && cone_kind != 1 {
                let n = [
                    fr.n[0].to_integer().try_into().unwrap_or(1i64),
                    fr.n[1].to_integer().try_into().unwrap_or(1i64),
                    fr.n[2].to_integer().try_into().unwrap_or(1i64),
                ];
                default_frame(n)
            } else {
                fr
            }
        })
        .collect();
    if frames.iter().any(|f| dot(&f.n, &f.n).is_zero()) {
        return None;
    }
    let mut positions: Vec<[Rational; 3]> = pos.iter().map(|p| p.map(r)).collect();
    if pairs {
        // contacts 1 and 3 mirror 0 and 2.
        for i in [1usize, 3] {
            let base = frames[i - 1].clone();
            let t = r(1 + (pos[i][0].abs() % 2));
            positions[i] =
                std::array::from_fn(|x| positions[i - 1][x].clone() + t.clone() * &base.n[x]);
            frames[i] = Frame {
                u: base.u.clone(),
                v: base.v.map(|x| -x),
                n: base.n.map(|x| -x),
            };
        }
    }
    let contacts: Vec<SpatialContact<Rational>> = (0..k)
        .map(|i| SpatialContact {
            position: positions[i].clone(),
            normal: frames[i].n.clone(),
            tangents: [frames[i].u.clone(), frames[i].v.clone()],
            frictionless: frictionless[i],
        })
        .collect();
    let g = GraspMatrix::spatial(&contacts);
    if g.rank() != 6 {
        return None;
    }
    let cones: Vec<Cone<Rational>> = (0..k)
        .map(|i| {
            if frictionless[i] {
                Cone::Frictionless
            } else if cone_kind == 1 {
                Cone::Pyramid {
                    mu: mu.clone(),
                    sides: 3 + (i as u32 * 5) % 6,
                }
            } else {
                Cone::Circular { mu: mu.clone() }
            }
        })
        .collect();
    // Kernel of Ḡ on the active columns, embedded.
    let active: Vec<usize> = (0..3 * k).filter(|&j| g.active[j]).collect();
    let rows: Vec<Vec<Rational>> = (0..6)
        .map(|row| active.iter().map(|&j| g.columns[j][row].clone()).collect())
        .collect();
    let ker = null_space(&rows, active.len());
    let mut f0 = vec![r(0); 3 * k];
    for (b, c) in ker.iter().zip(preload_mix) {
        for (idx, &j) in active.iter().enumerate() {
            f0[j] = f0[j].clone() + b[idx].clone() * &frac(*c, 10);
        }
    }
    if pairs {
        for i in 0..4 {
            f0[3 * i + 2] = f0[3 * i + 2].clone() + &squeeze;
        }
    }
    debug_assert!(g.apply(&f0).iter().all(|x| x.is_zero()));
    let preload: Vec<[Rational; 3]> = (0..k).map(|i| alpha_of(&f0, i)).collect();
    let ws: Vec<[Rational; 6]> = wrenches.iter().map(|w| w.map(r)).collect();
    Some(Case {
        g: g.clone(),
        setup: Setup3 {
            grasp: g,
            cones,
            frames,
            preload: Some(preload),
            wrenches: ws,
            field_radicand: None,
        },
    })
}

/// y = −ΣḠᵀ(ḠΣḠᵀ)⁻¹w (eq. 25).
fn response(g: &GraspMatrix<Rational, 6>, sigma: &[Rational], w: &[Rational; 6]) -> Vec<Rational> {
    let kmat: Vec<Vec<Rational>> = (0..6)
        .map(|a| {
            (0..6)
                .map(|b| {
                    g.columns
                        .iter()
                        .zip(sigma)
                        .fold(r(0), |acc, (c, s)| acc + c[a].clone() * &c[b] * s)
                })
                .collect()
        })
        .collect();
    let q = solve_square(&kmat, w).expect("rank 6");
    g.columns
        .iter()
        .zip(sigma)
        .map(|(c, s)| -(s.clone() * &(0..6).fold(r(0), |acc, x| acc + c[x].clone() * &q[x])))
        .collect()
}

fn all_inside(s: &Setup3<Rational>, prepared: &[Prepared<Rational>], y: &[Rational]) -> bool {
    let f0 = s.preload_or_zero();
    (0..s.contacts()).all(|i| {
        let a = alpha_of(y, i);
        let f = [
            f0[i][0].clone() + &a[0],
            f0[i][1].clone() + &a[1],
            f0[i][2].clone() + &a[2],
        ];
        prepared[i].violation(&f).is_none()
    })
}

/// Are all set vertices in every cone at preload λ·f0, evaluated exactly in Q(√D)?
fn passes_at(s: &Setup3<Rational>, vs: &[SetVertex<Rational>], lambda: &Quadratic) -> bool {
    let q = |x: &Rational| Quadratic::from_rational(x.clone());
    let q3 = |v: &[Rational; 3]| [q(&v[0]), q(&v[1]), q(&v[2])];
    let f0 = s.preload_or_zero();
    (0..s.contacts()).all(|i| {
        let cone: Cone<Quadratic> = match &s.cones[i] {
            Cone::Circular { mu } => Cone::Circular { mu: q(mu) },
            Cone::Pyramid { mu, sides } => Cone::Pyramid {
                mu: q(mu),
                sides: *sides,
            },
            Cone::Frictionless => Cone::Frictionless,
        };
        let fr = &s.frames[i];
        let frame = Frame {
            u: q3(&fr.u),
            v: q3(&fr.v),
            n: q3(&fr.n),
        };
        let p = Prepared::new(&cone, &frame);
        vs.iter().all(|v| {
            let a = alpha_of(&v.y, i);
            let f: [Quadratic; 3] =
                std::array::from_fn(|x| lambda.clone() * &q(&f0[i][x]) + &q(&a[x]));
            p.violation(&f).is_none()
        })
    })
}

/// The root as a Quadratic, when its square-free radicand fits u64 (a random case's
/// discriminant may not: such cases are skipped).
fn root_quadratic_opt(x: &Root<Rational>) -> Option<Quadratic> {
    x.over_q().expect("rational data").to_quadratic()
}

fn root_quadratic(x: &Root<Rational>) -> Quadratic {
    root_quadratic_opt(x).expect("radicand fits u64 in this test")
}

fn arb_case() -> impl Strategy<Value = Option<Case>> {
    (
        prop::bool::weighted(0.75),
        3usize..=4,
        prop::collection::vec(prop::array::uniform3(-3i64..=3), 4),
        prop::collection::vec(prop::array::uniform4(-2i64..=2), 4),
        any::<bool>(),
        prop::collection::vec(prop::bool::weighted(0.15), 4),
        0u8..3,
        prop::sample::select(vec![(1i64, 2i64), (1, 1), (2, 1), (1, 3)]),
        prop::collection::vec(prop::array::uniform6(-2i64..=2), 1..=2),
        prop::collection::vec(-3i64..=3, 6),
        prop::sample::select(vec![(1i64, 10i64), (1, 1), (3, 1), (10, 1), (100, 1)]),
    )
        .prop_map(
            |(pairs, k, pos, quats, default, fl, kind, (mp, mq), ws, mix, (sp, sq))| {
                let mut ws = ws;
                ws.dedup();
                let k = if pairs { 4 } else { k };
                case(
                    pairs,
                    &pos[..k],
                    &quats[..k],
                    default,
                    &fl[..k],
                    kind,
                    frac(mp, mq),
                    &ws,
                    &mix,
                    frac(sp, sq),
                )
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Verdict by set vertices vs. brute force over points of conv P̄(W) and eq.-(25)
    /// responses; the witness fails where it says; the α cone test is the world test.
    #[test]
    fn verdict_agrees_with_brute_force(
        c in arb_case(),
        picks in prop::collection::vec((0usize..1000, 1i64..=5), 1..=4),
        sigmas in prop::collection::vec(prop::collection::vec(1i64..=9, 12), 4),
    ) {
        let Some(c) = c else { return Ok(()); };
        let s = &c.setup;
        let out = sign_off3(s).expect("rank 6 balances everything");
        let prepared = s.prepared();
        let f0 = s.preload_or_zero();
        // α form = world form, at every vertex and contact (circular and frictionless).
        for v in &out.vertices {
            for i in 0..s.contacts() {
                if matches!(s.cones[i], Cone::Pyramid { .. }) { continue; }
                let a = alpha_of(&v.y, i);
                let f = [f0[i][0].clone() + &a[0], f0[i][1].clone() + &a[1], f0[i][2].clone() + &a[2]];
                prop_assert_eq!(violation(&s.cones[i], &s.frames[i], &f).is_none(),
                    world_inside(&s.cones[i], &s.frames[i], &f));
            }
        }
        let vertex_pass = out.vertices.iter().all(|v| all_inside(s, &prepared, &v.y));
        prop_assert_eq!(out.passes(), vertex_pass);
        if let Some(w) = &out.evaluation.worst {
            let y = &out.vertices[w.vertex].y;
            let a = alpha_of(y, w.contact);
            let f = [f0[w.contact][0].clone() + &a[0], f0[w.contact][1].clone() + &a[1], f0[w.contact][2].clone() + &a[2]];
            prop_assert_eq!(&f, &w.force);
            prop_assert!(prepared[w.contact].violation(&f).is_some());
            if w.inequality.is_separation() {
                prop_assert!(f[2].is_negative());
            }
        }
        // Points of conv P̄(W): convex combinations of one wrench vertex's set vertices
        // with conformal signs (one closed orthant, like a piece's points).
        let n = out.vertices.len();
        let first = &out.vertices[picks[0].0 % n];
        let mut chosen: Vec<(&SetVertex<Rational>, i64)> = vec![(first, picks[0].1)];
        for &(p, wgt) in &picks[1..] {
            let v = &out.vertices[p % n];
            let conformal = chosen.iter().all(|(u, _)| u.wrench == v.wrench
                && u.y.iter().zip(&v.y).all(|(a, b)| !(a.is_positive() && b.is_negative() || a.is_negative() && b.is_positive())));
            if conformal { chosen.push((v, wgt)); }
        }
        let total: i64 = chosen.iter().map(|(_, w)| w).sum();
        let point: Vec<Rational> = (0..first.y.len()).map(|j| {
            chosen.iter().fold(r(0), |acc, (v, w)| acc + v.y[j].clone() * &frac(*w, total))
        }).collect();
        prop_assert_eq!(c.g.apply(&point), std::array::from_fn(|x| -s.wrenches[first.wrench][x].clone()));
        if out.passes() {
            prop_assert!(all_inside(s, &prepared, &point), "a point of conv P̄ fails though the verdict is pass");
        }
        // eq. (25) responses at every wrench vertex.
        for sg in &sigmas {
            let sigma: Vec<Rational> = (0..c.g.dim()).map(|j| r(sg[j % sg.len()])).collect();
            for w in &s.wrenches {
                let y = response(&c.g, &sigma, w);
                prop_assert_eq!(c.g.apply(&y), std::array::from_fn(|x| -w[x].clone()));
                if out.passes() {
                    prop_assert!(all_inside(s, &prepared, &y), "an eq.-(25) response fails though the verdict is pass");
                }
            }
        }
    }

    /// λ*: at λ* all set vertices pass (exactly, in Q(√D)), just below some vertex fails;
    /// just above the greatest scale some fails; no scale: sample scales all fail.
    #[test]
    fn least_preload_scale_by_brute_force(c in arb_case()) {
        let Some(c) = c else { return Ok(()); };
        let s = &c.setup;
        let out = sign_off3(s).expect("rank 6");
        let scale = out.preload_scale.clone().expect("rational ratios");
        let eps = Quadratic::from_rational(frac(1, 1_000_000));
        match scale {
            Some(sc) => {
                let Some(l) = root_quadratic_opt(&sc.least) else { return Ok(()); };
                prop_assert!(!l.is_negative());
                prop_assert!(passes_at(s, &out.vertices, &l), "λ* = {} fails", l);
                if l > eps {
                    // A rational just below λ*: ⌊λ*·10⁹⌋/10⁹ − 10⁻⁶.
                    let below = Rational::new(l.floor_scaled(&1_000_000_000.into()), 1_000_000_000.into()) - frac(1, 1_000_000);
                    prop_assert!(!passes_at(s, &out.vertices, &Quadratic::from_rational(below)), "below λ* = {} passes", l);
                }
                match &sc.greatest {
                    Some(g) => {
                        let Some(g) = root_quadratic_opt(g) else { return Ok(()); };
                        prop_assert!(g >= l);
                        prop_assert!(passes_at(s, &out.vertices, &g));
                        let above = Rational::new(g.floor_scaled(&1_000_000_000.into()) + 1, 1_000_000_000.into()) + frac(1, 1_000_000);
                        prop_assert!(!passes_at(s, &out.vertices, &Quadratic::from_rational(above)));
                    }
                    None => {
                        let big = l.clone() + &Quadratic::from_rational(r(1000));
                        prop_assert!(passes_at(s, &out.vertices, &big));
                    }
                }
            }
            None => {
                for lam in [r(0), frac(1, 2), r(1), r(3), r(10), r(100), r(10_000)] {
                    prop_assert!(!passes_at(s, &out.vertices, &Quadratic::from_rational(lam.clone())), "λ = {} passes", lam);
                }
            }
        }
        // The verdict with the file's preload is the scale's verdict at λ = 1.
        let at1 = passes_at(s, &out.vertices, &Quadratic::from_rational(r(1)));
        prop_assert_eq!(out.passes(), at1);
    }

    /// The pyramid lies inside the circular cone (on many rational points), its generators
    /// on the circle's boundary and on two of its faces.
    #[test]
    fn pyramid_is_inscribed(
        sides in 3u32..=64,
        (mp, mq) in prop::sample::select(vec![(1i64, 2i64), (1, 1), (3, 1), (0, 1)]),
        q in prop::array::uniform4(-3i64..=3),
        scale in 1i64..=3,
        pts in prop::collection::vec(prop::array::uniform3(-40i64..=40), 60),
    ) {
        let fr = quaternion_frame(q, scale);
        prop_assume!(!dot(&fr.n, &fr.n).is_zero());
        let mu = frac(mp, mq);
        let pyr = Cone::Pyramid { mu: mu.clone(), sides };
        let circ = Cone::Circular { mu: mu.clone() };
        let pp = Prepared::new(&pyr, &fr);
        for p in &pts {
            let a = [frac(p[0], 10), frac(p[1], 10), frac(p[2], 10)];
            if violation(&pyr, &fr, &a).is_none() {
                prop_assert_eq!(violation(&circ, &fr, &a), None);
            }
        }
        // Generators in α: (μc_k/ρ_u, μs_k/ρ_v, 1), ρ_u = |u|/|n| = scale, ρ_v = 1.
        let ratios = pp.face_ratios(None).expect("rational ratios");
        prop_assert_eq!(&ratios, &[r(scale), r(1)]);
        let gens = pyramid_generators(&mu, sides);
        for (k, g) in gens.iter().enumerate() {
            let a = [g[0].clone() / &ratios[0], g[1].clone() / &ratios[1], g[2].clone()];
            prop_assert!(pp.circular_slack(&mu, &a).is_zero(), "generator {} off the circle", k);
            prop_assert_eq!(violation(&pyr, &fr, &a), None);
            if mu.is_positive() {
                let tight: Vec<usize> = (0..sides as usize).filter(|&f| pp.face_slack(f, &ratios, &a).is_zero()).collect();
                let prev = (k + sides as usize - 1) % sides as usize;
                let mut want = vec![prev, k];
                want.sort();
                prop_assert_eq!(tight, want);
            }
        }
    }
}

/// squeeze4 (fixtures3d/signoff): the cube [-1,1]³ squeezed on its four side faces, μ =
/// 1/2, unit weight, preload normal N at every contact. The weight is carried by friction
/// alone, so with N = 1/100 some vertex slips, with N = 10 none does (the fixtures' claims,
/// derived there).
fn squeeze4(n: Rational, cone: Cone<Rational>) -> Setup3<Rational> {
    let c = |p: [i64; 3], nn: [i64; 3]| {
        let fr = default_frame(nn);
        (
            SpatialContact {
                position: p.map(r),
                normal: fr.n.clone(),
                tangents: [fr.u.clone(), fr.v.clone()],
                frictionless: false,
            },
            fr,
        )
    };
    let cs = [
        c([1, 0, 0], [-1, 0, 0]),
        c([-1, 0, 0], [1, 0, 0]),
        c([0, 1, 0], [0, -1, 0]),
        c([0, -1, 0], [0, 1, 0]),
    ];
    let contacts: Vec<_> = cs.iter().map(|(c, _)| c.clone()).collect();
    Setup3 {
        grasp: GraspMatrix::spatial(&contacts),
        cones: vec![cone; 4],
        frames: cs.iter().map(|(_, f)| f.clone()).collect(),
        preload: Some(vec![[r(0), r(0), n]; 4]),
        wrenches: vec![[r(0), r(0), r(-1), r(0), r(0), r(0)]],
        field_radicand: None,
    }
}

#[test]
fn squeeze4_passes_with_10_and_fails_with_a_hundredth() {
    let circ = Cone::Circular { mu: frac(1, 2) };
    let pass = sign_off3(&squeeze4(r(10), circ.clone())).unwrap();
    assert!(pass.passes());
    let fail = sign_off3(&squeeze4(frac(1, 100), circ.clone())).unwrap();
    assert!(!fail.passes());
    // The least scale is the same for both preloads up to the factor 1000 between them.
    let l10 = pass.preload_scale.clone().unwrap().unwrap().least;
    let l100 = fail.preload_scale.clone().unwrap().unwrap().least;
    let q10 = root_quadratic(&l10);
    let q100 = root_quadratic(&l100);
    assert_eq!(q10 * &Quadratic::from_rational(r(1000)), q100);
    // The pyramid is stricter than the circle: its least scale is ≥ the circle's.
    let pyr = sign_off3(&squeeze4(
        r(10),
        Cone::Pyramid {
            mu: frac(1, 2),
            sides: 8,
        },
    ))
    .unwrap();
    assert!(pyr.passes());
    let lp = pyr.preload_scale.clone().unwrap().unwrap().least;
    assert!(lp >= l10);
    // evaluate with f0 = 0 fails (no friction without a squeeze).
    let s = squeeze4(r(0), circ);
    let e = evaluate(&s.prepared(), None, &pass.vertices, &s.preload_or_zero());
    assert!(e.worst.is_some());
    let sc = preload_scale(&s.prepared(), None, &pass.vertices, &s.preload_or_zero()).unwrap();
    assert!(sc.is_none(), "no multiple of a zero preload passes");
}
