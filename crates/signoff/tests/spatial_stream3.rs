//! The streaming 3-D sign-off against the materialised route (`sign_off3`: every distinct
//! set vertex in a list), on random grasps: circular cones, inscribed pyramids (integer
//! frames with |u| = |v| = |n|, so slack values are rational), frictionless contacts,
//! rank 6 and rank-deficient, wrench sets, with and without equilibrium preloads, integer
//! and 4-decimal data. Same vertex count, extremes and the vertices first attaining them
//! (by position in the full list), per-contact and overall worst violations, violation
//! count, preload scales and the squared rule (18).

use polybound_exact::{parse_number, OrderedField, Rational};
use polybound_geometry::linalg::null_space;
use polybound_geometry::{GraspMatrix, SpatialContact};
use polybound_signoff::spatial::evaluate::{sign_off3, Setup3, Violation3};
use polybound_signoff::spatial::stream::stream_sign_off3;
use polybound_signoff::spatial::{Cone, Frame};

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

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}

fn num(s: &str) -> Rational {
    parse_number(s)
        .unwrap()
        .value
        .as_rational()
        .unwrap()
        .clone()
}

/// An integer right-handed frame with |u| = |v| = |n| (a quaternion's rotation matrix).
fn quaternion_frame(q: [i64; 4]) -> Frame<Rational> {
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
    let row = |i: usize| [r(m[i][0]), r(m[i][1]), r(m[i][2])];
    Frame {
        u: row(0),
        v: row(1),
        n: row(2),
    }
}

#[derive(Clone, Copy, Debug)]
enum Kind {
    Circular,
    Pyramid,
    Mixed,
}

fn setup(g: &mut Rng, kind: Kind, k: usize, decimal: bool) -> Option<Setup3<Rational>> {
    let mut contacts = Vec::new();
    let mut cones = Vec::new();
    let mut frames = Vec::new();
    for _ in 0..k {
        let p: [Rational; 3] = std::array::from_fn(|_| {
            if decimal {
                num(&format!("{}.{:04}", g.int(-5, 5), g.int(0, 9999)))
            } else {
                r(g.int(-3, 3))
            }
        });
        let frame = loop {
            let q = [g.int(-2, 2), g.int(-2, 2), g.int(-2, 2), g.int(-2, 2)];
            if q.iter().any(|&x| x != 0) {
                break quaternion_frame(q);
            }
        };
        const MU: [&str; 4] = ["0", "1/2", "1", "2"];
        let mu = num(MU[g.int(0, 3) as usize]);
        let cone = match kind {
            Kind::Circular => Cone::Circular { mu },
            Kind::Pyramid => Cone::Pyramid {
                mu,
                sides: [4, 5, 8][g.int(0, 2) as usize],
            },
            Kind::Mixed => match g.int(0, 2) {
                0 => Cone::Frictionless,
                _ => Cone::Circular { mu },
            },
        };
        contacts.push(SpatialContact {
            position: p,
            normal: frame.n.clone(),
            tangents: [frame.u.clone(), frame.v.clone()],
            frictionless: matches!(cone, Cone::Frictionless),
        });
        cones.push(cone);
        frames.push(frame);
    }
    let grasp = GraspMatrix::spatial(&contacts);
    let nw = g.int(1, 2) as usize;
    let mut wrenches: Vec<[Rational; 6]> = Vec::new();
    for _ in 0..nw {
        let w: [Rational; 6] = std::array::from_fn(|_| r(g.int(-2, 2)));
        if !grasp.balances(&w) {
            return None;
        }
        if !wrenches.contains(&w) {
            wrenches.push(w);
        }
    }
    // An equilibrium preload from the kernel of the active columns, half the time.
    let preload = if g.int(0, 1) == 0 {
        None
    } else {
        let rows: Vec<Vec<Rational>> = (0..6)
            .map(|row| {
                grasp
                    .columns
                    .iter()
                    .zip(&grasp.active)
                    .map(|(c, &a)| if a { c[row].clone() } else { r(0) })
                    .collect()
            })
            .collect();
        let kernel = null_space(&rows, 3 * k);
        let mut f0 = vec![r(0); 3 * k];
        for b in &kernel {
            let c = r(g.int(-2, 2));
            for (j, (x, y)) in f0.iter_mut().zip(b).enumerate() {
                if grasp.active[j] {
                    *x = x.clone() + c.clone() * y;
                }
            }
        }
        Some(
            (0..k)
                .map(|i| {
                    [
                        f0[3 * i].clone(),
                        f0[3 * i + 1].clone(),
                        f0[3 * i + 2].clone(),
                    ]
                })
                .collect(),
        )
    };
    Some(Setup3 {
        grasp,
        cones,
        frames,
        preload,
        wrenches,
        field_radicand: None,
    })
}

fn compare(s: &Setup3<Rational>, what: &str) -> bool {
    let full = sign_off3(s).expect("balanced");
    let Some(fast) = stream_sign_off3(s, true).expect("balanced") else {
        return false;
    };
    let f = &fast.signoff;
    assert_eq!(
        fast.vertex_count,
        full.vertices.len(),
        "{what}: vertex count"
    );
    for (v, &ix) in f.vertices.iter().zip(&fast.index) {
        assert_eq!(v.y, full.vertices[ix].y, "{what}: named vertex at {ix}");
        assert_eq!(
            v.basis, full.vertices[ix].basis,
            "{what}: first basis of vertex {ix}"
        );
    }
    let at = |i: usize| fast.index[i];
    for (c, (a, b)) in f.extremes.iter().zip(&full.extremes).enumerate() {
        assert_eq!(a.min_normal, b.min_normal, "{what}: contact {c} m");
        assert_eq!(
            at(a.min_normal_at),
            b.min_normal_at,
            "{what}: contact {c} m at"
        );
        assert_eq!(
            a.max_tangential_squared, b.max_tangential_squared,
            "{what}: contact {c} M²"
        );
        assert_eq!(
            at(a.max_tangential_squared_at),
            b.max_tangential_squared_at,
            "{what}: contact {c} M² at"
        );
    }
    let same = |a: &Option<Violation3<Rational>>, b: &Option<Violation3<Rational>>| match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => {
            at(a.vertex) == b.vertex
                && a.contact == b.contact
                && a.inequality == b.inequality
                && a.slack == b.slack
                && a.force == b.force
        }
        _ => false,
    };
    for (c, (a, b)) in f
        .evaluation
        .per_contact
        .iter()
        .zip(&full.evaluation.per_contact)
        .enumerate()
    {
        assert!(same(a, b), "{what}: contact {c} worst {a:?} vs {b:?}");
    }
    assert!(
        same(&f.evaluation.worst, &full.evaluation.worst),
        "{what}: worst"
    );
    assert_eq!(
        f.evaluation.violations, full.evaluation.violations,
        "{what}: violations"
    );
    let scale = |x: &polybound_signoff::spatial::evaluate::Signoff3<Rational>| {
        x.preload_scale
            .as_ref()
            .unwrap()
            .as_ref()
            .map(|p| (p.least.clone(), p.greatest.clone()))
    };
    assert_eq!(scale(f), scale(&full), "{what}: preload scale");
    for (a, b) in f.lemma_5_1.iter().zip(&full.lemma_5_1) {
        assert_eq!(a.s_squared, b.s_squared, "{what}: s²");
        assert_eq!(a.printed_squared, b.printed_squared, "{what}: (18)²");
        assert_eq!(
            a.as_proved_squared, b.as_proved_squared,
            "{what}: (18) as proved²"
        );
    }
    true
}

fn sweep(kind: Kind, decimal: bool, seed: u64, cases: usize) {
    let cases = std::env::var("POLYBOUND_STREAM_CASES")
        .ok()
        .and_then(|x| x.parse().ok())
        .unwrap_or(cases);
    let mut g = Rng(seed);
    let (mut done, mut tries, mut streamed) = (0, 0, 0);
    while done < cases && tries < 30 * cases {
        tries += 1;
        let k = g.int(2, 4) as usize;
        if let Some(s) = setup(&mut g, kind, k, decimal) {
            streamed +=
                compare(&s, &format!("{kind:?} decimal={decimal} k={k} try {tries}")) as usize;
            done += 1;
        }
    }
    assert_eq!(done, cases, "{kind:?}: only {done} balanced grasps");
    assert!(
        streamed * 2 >= cases,
        "{kind:?}: the stream answered only {streamed} of {cases}"
    );
}

#[test]
fn circular_cones() {
    sweep(Kind::Circular, false, 1, 40);
}

#[test]
fn circular_cones_decimal_positions() {
    sweep(Kind::Circular, true, 2, 20);
}

#[test]
fn inscribed_pyramids() {
    sweep(Kind::Pyramid, false, 3, 30);
}

#[test]
fn frictionless_and_circular_mixed() {
    sweep(Kind::Mixed, false, 4, 40);
}

/// The 3-D stiffness witness: for failing grasps, the reported σ is positive on every active
/// coordinate and 0 on inactive ones, its eq.-(25) response — recomputed here from Ḡ, σ and
/// w by `GraspMatrix::response` — is the reported one and lies within 1 % of the vertex,
/// and the tope is one the vertex conforms to.
#[test]
fn stiffness_witness_reproduces_the_failing_vertex() {
    use polybound_signoff::witness::{stiffness_witness, stiffness_witness_of};
    let mut g = Rng(77);
    let (mut checked, mut found) = (0, 0);
    for _ in 0..300 {
        if checked >= 25 {
            break;
        }
        let k = g.int(2, 4) as usize;
        let kind = [Kind::Circular, Kind::Mixed][g.int(0, 1) as usize];
        let Some(s) = setup(&mut g, kind, k, false) else {
            continue;
        };
        let Some(st) = stream_sign_off3(&s, false).expect("balanced") else {
            continue;
        };
        let Some(v) = st.signoff.evaluation.worst.as_ref() else {
            continue;
        };
        let vx = &st.signoff.vertices[v.vertex];
        let w = &s.wrenches[vx.wrench];
        let sw = stiffness_witness(&s.grasp, &vx.y, w);
        // Knowing the basis (rank 6 when it has 6 columns) changes nothing.
        assert_eq!(stiffness_witness_of(&s.grasp, &vx.y, w, &vx.basis), sw);
        checked += 1;
        let x = sw.tope.as_ref().expect("a tope");
        assert!(
            polybound_geometry::SignVector::of(&vx.y).conforms_to(x),
            "tope {x} vs {:?}",
            vx.y
        );
        let Some(sigma) = &sw.stiffness else { continue };
        found += 1;
        for (j, sj) in sigma.iter().enumerate() {
            if s.grasp.active[j] {
                assert!(sj.is_positive(), "σ_{j} = {sj}");
            } else {
                assert!(sj.is_zero(), "inactive σ_{j} = {sj}");
            }
        }
        let resp = s.grasp.response(sigma, w).expect("a response");
        assert_eq!(Some(&resp), sw.response.as_ref());
        let dist = resp
            .iter()
            .zip(&vx.y)
            .map(|(a, b)| (a.clone() - b).abs())
            .fold(Rational::from_i64(0), |m, d| if d > m { d } else { m });
        assert!(dist <= sw.tolerance, "{dist} > {}", sw.tolerance);
    }
    assert!(
        checked >= 20 && found * 10 >= checked * 9,
        "{found} of {checked} found"
    );
}

/// Preload synthesis's requirements by the stream (`stream_requirements3`, no vertex list)
/// equal those of the listed vertices (`synthesis::requirements`), for every contact and
/// every form of its linear cone: inscribed pyramids of circles (exact faces, or inner
/// pyramids of rational generators), pyramids, frictionless contacts, μ = 0 (rays); integer
/// and 4-decimal positions, one or two wrench vertices. Each requirement is a max over
/// every set vertex, so one wrong least slack, or one vertex the stream missed, changes it.
#[test]
fn streamed_requirements_equal_the_listed_ones() {
    use num_traits::ToPrimitive;
    use polybound_signoff::spatial::stream::{requirement_bounds3, stream_requirements3};
    use polybound_signoff::spatial::synthesis::{linear_cone, requirements, PreloadProblem};
    use polybound_signoff::spatial::vertices::set_vertices;
    let mut g = Rng(11);
    let (mut done, mut tries, mut nonzero) = (0, 0, 0);
    while done < 45 && tries < 2000 {
        tries += 1;
        let kind = [Kind::Circular, Kind::Pyramid, Kind::Mixed][done % 3];
        let decimal = done % 2 == 1;
        let k = g.int(2, 4) as usize;
        let Some(s) = setup(&mut g, kind, k, decimal) else {
            continue;
        };
        let linear: Vec<_> = s
            .cones
            .iter()
            .zip(&s.frames)
            .map(|(c, f)| linear_cone(c, f, 6, None))
            .collect();
        let rho: Vec<[Rational; 2]> = s
            .prepared()
            .iter()
            .map(|p| p.ratios_squared.clone())
            .collect();
        let vs = set_vertices(&s.grasp, &s.wrenches).expect("balanced");
        let problem = PreloadProblem {
            grasp: &s.grasp,
            cones: &linear,
        };
        let listed = requirements(&problem, &vs);
        let Some((streamed, _)) =
            stream_requirements3(&s.grasp, &s.wrenches, &linear, &rho).expect("balanced")
        else {
            continue;
        };
        assert_eq!(
            streamed, listed,
            "{kind:?} decimal={decimal} k={k} try {tries}"
        );
        // The enclosure pass's lower bounds: never above the exact requirement, and within
        // the filter's error of it (the least slack's vertex has a tight enclosure; its
        // width grows with the basis's condition, here up to a few 1e-9 relative).
        let bounds = requirement_bounds3(&s.grasp, &s.wrenches, &linear, &rho)
            .expect("balanced")
            .expect("a basis");
        for (b, r) in bounds.iter().flatten().zip(listed.iter().flatten()) {
            let exact = r.to_f64().unwrap();
            assert!(
                Rational::from_float(*b).unwrap() <= *r,
                "{kind:?} k={k}: bound {b} above requirement {r}"
            );
            assert!(
                exact - b <= 1e-6 * exact.abs().max(1.0),
                "{kind:?} k={k}: bound {b} far below requirement {exact}"
            );
        }
        nonzero += listed.iter().flatten().any(|x| !x.is_zero()) as usize;
        done += 1;
    }
    assert_eq!(done, 45, "only {done} grasps the stream answered");
    assert!(
        nonzero >= 30,
        "only {nonzero} grasps with a nonzero requirement"
    );
}
