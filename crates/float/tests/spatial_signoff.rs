//! The 3-D float sign-off against a second, simpler route: the least preload scale from the
//! closed-form quadratic roots of `sign_off3` must equal a bisection on the plain predicate
//! "every λ·f0 + y is in every cone", evaluated with world vectors and square roots
//! (|α_u u + α_v v| ≤ μ α_n |n|) instead of the engine's squared α form; and the verdict at
//! λ = 1 must be that predicate's.

use polybound_float::spatial::{sign_off3, FloatContact3, FloatGrasp3, FloatSetup3};
use polybound_float::Tolerances;

/// Four contacts squeezing a box along x and y: (±1, 0, 0) with normals ∓e_x, (0, ±1, 0)
/// with normals ∓e_y, frames from n × axis (any right-handed orthogonal frame will do).
fn box_grasp(scale_frame: f64) -> FloatGrasp3 {
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let spec = [
        ([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
        ([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, -1.0, 0.0]),
        ([0.0, -1.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    FloatGrasp3 {
        contacts: spec
            .iter()
            .map(|&(p, n)| {
                let u = cross(n, [0.0, 0.0, 1.0]).map(|x| x * scale_frame);
                let v = cross(n, u);
                FloatContact3 {
                    position: p,
                    normal: n,
                    tangents: [u, v],
                    frictionless: false,
                }
            })
            .collect(),
    }
}

/// Every λ f0 + y (y over the vertices) in every closed cone, by world vectors.
fn passes(s: &FloatSetup3, ys: &[Vec<f64>], lambda: f64) -> bool {
    let f0 = s.preload.as_ref().unwrap();
    ys.iter().all(|y| {
        s.grasp.contacts.iter().enumerate().all(|(i, c)| {
            let a: Vec<f64> = (0..3).map(|j| lambda * f0[i][j] + y[3 * i + j]).collect();
            let t: Vec<f64> = (0..3)
                .map(|x| a[0] * c.tangents[0][x] + a[1] * c.tangents[1][x])
                .collect();
            let tn = t.iter().map(|x| x * x).sum::<f64>().sqrt();
            let nn = c.normal.iter().map(|x| x * x).sum::<f64>().sqrt();
            a[2] >= 0.0 && tn <= s.friction[i] * a[2] * nn
        })
    })
}

#[test]
fn least_preload_scale_equals_bisection_on_the_plain_predicate() {
    let mut state: u64 = 99;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut nontrivial = 0;
    for trial in 0..40 {
        let g = box_grasp(if trial % 2 == 0 { 1.0 } else { 3.0 });
        let w: [f64; 6] = std::array::from_fn(|_| next());
        let mu = 0.2 + (next() + 0.5);
        let s = FloatSetup3 {
            grasp: g,
            friction: vec![mu; 4],
            // Squeezing pairs along x and y: equal and opposite on one line, in equilibrium.
            preload: Some(vec![[0.0, 0.0, 1.0]; 4]),
            wrench_vertices: vec![w],
        };
        let r = sign_off3(&s, &Tolerances::default()).unwrap();
        let ys: Vec<Vec<f64>> = r.vertices.iter().map(|v| v.y.clone()).collect();
        assert!(!ys.is_empty());
        assert_eq!(r.pass, passes(&s, &ys, 1.0), "trial {trial}");
        let scale = r.preload_scale.expect("f0 strictly inside every cone");
        assert!(scale.greatest.is_none());
        // Bisection on [0, hi]: the predicate is monotone in λ (f0 inside the cones).
        let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
        while !passes(&s, &ys, hi) {
            hi *= 2.0;
        }
        if passes(&s, &ys, 0.0) {
            assert_eq!(scale.least, 0.0, "trial {trial}");
            continue;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if passes(&s, &ys, mid) {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        nontrivial += 1;
        assert!(
            (scale.least - hi).abs() <= 1e-7 * hi,
            "trial {trial}: closed form {} vs bisection {hi}",
            scale.least
        );
    }
    assert!(nontrivial >= 20, "{nontrivial}");
}
