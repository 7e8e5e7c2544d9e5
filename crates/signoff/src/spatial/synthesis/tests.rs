//! Unit tests of the spatial synthesis (crates/signoff/src/spatial/synthesis.rs).

use super::*;
use crate::spatial::vertices::set_vertices;
use polybound_exact::Rational;
use polybound_geometry::SpatialContact;

fn r(v: i64) -> Rational {
    Rational::from_i64(v)
}
fn q(p: i64, d: i64) -> Rational {
    Rational::new(p.into(), d.into())
}
fn v3(a: i64, b: i64, c: i64) -> [Rational; 3] {
    [r(a), r(b), r(c)]
}
fn w6(v: [Rational; 6]) -> [Rational; 6] {
    v
}

/// The cube [-1, 1]³ squeezed by four frictional contacts at the centres of the faces
/// x = ±1, y = ±1 (frames right-handed: u × v = n, all unit).
fn box4() -> (Vec<SpatialContact<Rational>>, Vec<Frame<Rational>>) {
    let specs = [
        (v3(1, 0, 0), v3(-1, 0, 0), v3(0, 0, -1)),
        (v3(-1, 0, 0), v3(1, 0, 0), v3(0, 0, 1)),
        (v3(0, 1, 0), v3(0, -1, 0), v3(0, 0, 1)),
        (v3(0, -1, 0), v3(0, 1, 0), v3(0, 0, -1)),
    ];
    let mut cs = Vec::new();
    let mut fs = Vec::new();
    for (p, n, u) in specs {
        // v = n × u makes (u, v, n) right-handed for unit orthogonal n, u.
        let v = [
            n[1].clone() * &u[2] - n[2].clone() * &u[1],
            n[2].clone() * &u[0] - n[0].clone() * &u[2],
            n[0].clone() * &u[1] - n[1].clone() * &u[0],
        ];
        cs.push(SpatialContact {
            position: p,
            normal: n.clone(),
            tangents: [u.clone(), v.clone()],
            frictionless: false,
        });
        fs.push(Frame { u, v, n });
    }
    (cs, fs)
}

/// The tripod of the 3-D test grasps: contacts under the object at (2,0,0), (−1,1,0),
/// (−1,−1,0) (centroid at the origin), normals (0,0,1), the default frame u = (0,1,0),
/// v = (−1,0,0).
fn tripod() -> (Vec<SpatialContact<Rational>>, Vec<Frame<Rational>>) {
    let mut cs = Vec::new();
    let mut fs = Vec::new();
    for p in [v3(2, 0, 0), v3(-1, 1, 0), v3(-1, -1, 0)] {
        let (u, v, n) = (v3(0, 1, 0), v3(-1, 0, 0), v3(0, 0, 1));
        cs.push(SpatialContact {
            position: p,
            normal: n.clone(),
            tangents: [u.clone(), v.clone()],
            frictionless: false,
        });
        fs.push(Frame { u, v, n });
    }
    (cs, fs)
}

fn forms_hold(c: &LinearCone<Rational>, a: &[Rational; 3]) -> bool {
    c.forms.iter().all(|f| !dot3(f, a).is_negative())
}

fn alpha(f0: &[[Rational; 3]], y: &[Rational], i: usize) -> [Rational; 3] {
    std::array::from_fn(|c| f0[i][c].clone() + &y[3 * i + c])
}

#[test]
fn linear_cone_lies_inside_the_circle_and_is_the_checked_pyramid() {
    let (_, fs) = box4();
    let circle = Cone::Circular { mu: q(1, 2) };
    let lc = linear_cone(&circle, &fs[0], 8, None);
    assert_eq!(lc.kind, LinearKind::Pyramid { sides: 8 });
    assert_eq!(lc.forms.len(), 9);
    // Its forms agree with `cones::violation` on the pyramid, and imply the circle, on
    // a grid of forces (α_u, α_v) ∈ [−1/2, 1/2]² at α_n = 1, step 1/40.
    let pyramid = Cone::Pyramid {
        mu: q(1, 2),
        sides: 8,
    };
    let mut inside = 0;
    for a in -20..=20 {
        for b in -20..=20 {
            let x = [q(a, 40), q(b, 40), r(1)];
            let lin = forms_hold(&lc, &x);
            assert_eq!(lin, violation(&pyramid, &fs[0], &x).is_none(), "{a} {b}");
            if lin {
                inside += 1;
                assert!(violation(&circle, &fs[0], &x).is_none(), "{a} {b}");
            }
        }
    }
    assert!(
        inside > 100,
        "the pyramid is not degenerate ({inside} grid points)"
    );
}

#[test]
fn inner_pyramid_when_the_frame_ratios_are_irrational() {
    // n = (1, 1, 0), u = (0, 0, 1), v = n × u = (1, −1, 0): |u|/|n| = 1/√2 ∉ Q.
    let f = Frame {
        u: v3(0, 0, 1),
        v: v3(1, -1, 0),
        n: v3(1, 1, 0),
    };
    let pyramid = Cone::Pyramid { mu: r(1), sides: 6 };
    let lc = linear_cone(&pyramid, &f, 8, None);
    assert_eq!(lc.kind, LinearKind::InnerPyramid { sides: 6 });
    let mut inside = 0;
    for a in -30..=30 {
        for b in -30..=30 {
            let x = [q(a, 20), q(b, 20), r(1)];
            if forms_hold(&lc, &x) {
                inside += 1;
                assert!(violation(&pyramid, &f, &x).is_none(), "{a} {b}");
            }
        }
    }
    assert!(
        inside > 100,
        "the inner pyramid is not degenerate ({inside})"
    );
    // μ = 0: only the normal direction.
    let ray = linear_cone(&Cone::Circular { mu: r(0) }, &f, 8, None);
    assert_eq!(ray.kind, LinearKind::Ray);
    assert!(forms_hold(&ray, &[r(0), r(0), r(1)]));
    assert!(!forms_hold(&ray, &[q(1, 100), r(0), r(1)]));
}

#[test]
fn box4_optimal_preload_passes_the_circular_cones_exactly() {
    let (cs, fs) = box4();
    let g = GraspMatrix::spatial(&cs);
    assert_eq!(g.rank(), 6);
    // Gravity through the centre, and a sideways push with a twist.
    let ws = vec![
        w6([r(0), r(0), r(-1), r(0), r(0), r(0)]),
        w6([q(1, 4), r(0), r(-1), r(0), r(0), q(1, 10)]),
    ];
    let vs = set_vertices(&g, &ws).unwrap();
    let mu = q(1, 2);
    let circles: Vec<Cone<Rational>> = (0..4).map(|_| Cone::Circular { mu: mu.clone() }).collect();
    let cones: Vec<LinearCone<Rational>> = circles
        .iter()
        .zip(&fs)
        .map(|(c, f)| linear_cone(c, f, 8, None))
        .collect();
    let p = PreloadProblem {
        grasp: &g,
        cones: &cones,
    };
    for objective in [Objective::Max, Objective::Sum] {
        let s = synthesize(&p, &vs, objective).expect("a squeeze exists");
        let flat: Vec<Rational> = s.preload.concat();
        assert!(g.apply(&flat).iter().all(|x| x.is_zero()), "Ḡ f0 = 0");
        for v in &vs {
            for i in 0..4 {
                let a = alpha(&s.preload, &v.y, i);
                assert_eq!(violation(&circles[i], &fs[i], &a), None, "{objective:?}");
                assert!(forms_hold(&cones[i], &a));
            }
        }
        // The value is the objective of the preload; every normal meets its requirement.
        let normals: Vec<Rational> = s.preload.iter().map(|x| x[2].clone()).collect();
        let expect = match objective {
            Objective::Max => normals.iter().max().unwrap().clone(),
            Objective::Sum => normals.iter().fold(r(0), |a, b| a + b),
        };
        assert_eq!(s.value, expect);
        assert!(s.value.is_positive(), "the push needs a squeeze");
        // Upper bound from a second, hand-made preload: the uniform squeeze (every
        // α_n = 1, in equilibrium: opposite contacts cancel) scaled by its least λ.
        let squeeze = vec![[r(0), r(0), r(1)]; 4];
        let (lambda, _) = preload_scale(&p, &vs, &squeeze).expect("the squeeze scales");
        let bound = match objective {
            Objective::Max => lambda.clone(),
            Objective::Sum => lambda.clone() * r(4),
        };
        assert!(s.value <= bound, "{objective:?}: {} > {}", s.value, bound);
        // λ is the least: λ passes, λ − 1/1000 does not.
        let scaled = |l: &Rational| -> Vec<[Rational; 3]> {
            squeeze
                .iter()
                .map(|c| std::array::from_fn(|a| c[a].clone() * l))
                .collect()
        };
        let passes = |f0: &[[Rational; 3]]| {
            vs.iter()
                .all(|v| (0..4).all(|i| forms_hold(&cones[i], &alpha(f0, &v.y, i))))
        };
        assert!(passes(&scaled(&lambda)));
        assert!(!passes(&scaled(&(lambda.clone() - q(1, 1000)))));
    }
}

#[test]
fn preload_scale_agrees_with_the_sign_offs_on_pyramids_and_bounds_it_on_circles() {
    let (cs, fs) = box4();
    let g = GraspMatrix::spatial(&cs);
    let ws = vec![
        w6([r(0), r(0), r(-1), r(0), r(0), r(0)]),
        w6([q(1, 4), q(-1, 8), r(-1), q(1, 20), r(0), q(1, 10)]),
    ];
    let vs = set_vertices(&g, &ws).unwrap();
    let mu = q(1, 2);
    // An uneven squeeze (3 along x, 2 along y), in equilibrium (opposite pairs cancel).
    let f0 = vec![
        [r(0), r(0), r(3)],
        [r(0), r(0), r(3)],
        [r(0), r(0), r(2)],
        [r(0), r(0), r(2)],
    ];
    assert!(g.apply(&f0.concat()).iter().all(|x| x.is_zero()));
    for sides in [4, 8, 13] {
        let pyramids: Vec<Cone<Rational>> = (0..4)
            .map(|_| Cone::Pyramid {
                mu: mu.clone(),
                sides,
            })
            .collect();
        let lin: Vec<LinearCone<Rational>> = pyramids
            .iter()
            .zip(&fs)
            .map(|(c, f)| linear_cone(c, f, 8, None))
            .collect();
        let p = PreloadProblem {
            grasp: &g,
            cones: &lin,
        };
        let mine = preload_scale(&p, &vs, &f0).unwrap().0;
        let prepared: Vec<Prepared<Rational>> = pyramids
            .iter()
            .zip(&fs)
            .map(|(c, f)| Prepared::new(c, f))
            .collect();
        let theirs = crate::spatial::evaluate::preload_scale(&prepared, None, &vs, &f0)
            .unwrap()
            .unwrap()
            .least;
        assert_eq!(theirs.in_field(None), Some(mine.clone()), "N = {sides}");
        // The circle's least scale is no larger (the pyramid is inside it).
        let circles: Vec<Prepared<Rational>> = fs
            .iter()
            .map(|f| Prepared::new(&Cone::Circular { mu: mu.clone() }, f))
            .collect();
        let circle = crate::spatial::evaluate::preload_scale(&circles, None, &vs, &f0)
            .unwrap()
            .unwrap()
            .least;
        assert!(circle <= crate::surd::Root::of(mine.clone()), "N = {sides}");
    }
}

#[test]
fn tripod_cannot_be_preloaded_and_pure_gravity_needs_none() {
    let (cs, fs) = tripod();
    let g = GraspMatrix::spatial(&cs);
    assert_eq!(g.rank(), 6);
    let mu = q(1, 2);
    let cones: Vec<LinearCone<Rational>> = fs
        .iter()
        .map(|f| linear_cone(&Cone::Circular { mu: mu.clone() }, f, 8, None))
        .collect();
    let p = PreloadProblem {
        grasp: &g,
        cones: &cones,
    };
    // Gravity through the centroid: every basic solution is (0, 0, 1/3) per contact (the
    // normals are fixed by f_z, τ_x, τ_y; the tangential system is homogeneous), so
    // nothing is required and the optimal preload is 0.
    let gravity = vec![w6([r(0), r(0), r(-1), r(0), r(0), r(0)])];
    let vs = set_vertices(&g, &gravity).unwrap();
    assert_eq!(vs.len(), 1);
    let s = synthesize(&p, &vs, Objective::Max).unwrap();
    assert_eq!(s.value, r(0));
    assert!(s.preload.iter().flatten().all(|x| x.is_zero()));
    // With a sideways push the tangential load concentrates on some contacts beyond
    // μ/3; parallel normals admit no normal preload in equilibrium (Σ f0_n = 0 and both
    // moments vanish force f0_n = 0), so no preload helps: infeasible, margin ≤ 0.
    let push = vec![w6([q(1, 4), r(0), r(-1), r(0), r(0), r(0)])];
    let vs = set_vertices(&g, &push).unwrap();
    let e = synthesize(&p, &vs, Objective::Max).unwrap_err();
    assert!(!e.interior_margin.is_positive());
    assert!(!e.conflicting_contacts.is_empty());
    // Second opinion: some set vertex already violates a circular cone with f0 = 0.
    let zero = vec![[r(0), r(0), r(0)]; 3];
    assert!(vs.iter().any(|v| (0..3).any(|i| {
        violation(
            &Cone::Circular { mu: mu.clone() },
            &fs[i],
            &alpha(&zero, &v.y, i),
        )
        .is_some()
    })));
}
