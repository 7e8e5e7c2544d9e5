//! Unit tests of the f64 mirror of the 3-D engine (crates/float/src/spatial/).

use super::*;

fn tripod() -> FloatGrasp3 {
    let pts = [[1.0, 0.0, 0.0], [-0.5, 0.8, 0.0], [-0.5, -0.8, 0.0]];
    FloatGrasp3 {
        contacts: pts
            .iter()
            .map(|&p| FloatContact3 {
                position: p,
                normal: [0.0, 0.0, 1.0],
                tangents: [[0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]],
                frictionless: false,
            })
            .collect(),
    }
}

#[test]
fn householder_solve_matches_a_hand_system() {
    // Columns e1, e2 + e3, scaled: A y = −w with w = −(2, 3, 3, 0, 0, 0) gives y = (2, 3).
    let a = [1.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let b = [0.0, 1.0, 1.0, 0.0, 0.0, 0.0];
    let w = [-2.0, -3.0, -3.0, 0.0, 0.0, 0.0];
    let y = solve_basis(&[&a, &b], &w, 1e-9).unwrap();
    assert!(
        (y[0] - 2.0).abs() < 1e-14 && (y[1] - 3.0).abs() < 1e-14,
        "{y:?}"
    );
    assert!(solve_basis(&[&a, &a], &w, 1e-9).is_none());
}

/// Three planar-normal contacts: Ḡ has rank 3 in R⁶ when tangential forces are allowed
/// (rank of {(u, p×u), (v, p×v), (n, p×n)} over three non-collinear points is 6).
#[test]
fn tripod_rank_and_general_position_tope_count() {
    let g = tripod();
    let tol = Tolerances::default();
    assert_eq!(rank3(&g, &tol).unwrap(), 6);
    // 9 hyperplanes in R⁶; the count 2 Σ_{i<6} C(8, i) = 2·(1+8+28+56+70+56) = 438
    // holds in general position; the tripod's columns are not in general position,
    // so only the upper bound is asserted here, the exact count in the cross-check.
    let t = topes3(&g, &tol).unwrap();
    assert!(t.len() <= 438 && t.len() >= 2, "{}", t.len());
    assert!(t.iter().all(|s| s.len() == 9 && !s.contains('0')));
}

/// The reference: every one of the 2ⁿ sign vectors, one margin LP each. O(2ⁿ LPs).
fn topes_brute_force(prep: &Prepared3, eps: f64) -> Vec<String> {
    let act = prep.active_indices();
    let planes: Vec<&V6> = act.iter().map(|&j| &prep.cols[j]).collect();
    let n = planes.len();
    let mut out = Vec::new();
    for mask in 0u32..(1u32 << n) {
        let signs: Vec<f64> = (0..n)
            .map(|i| if mask >> i & 1 == 1 { -1.0 } else { 1.0 })
            .collect();
        if cell_witness(&planes, &signs, eps).is_some() {
            let mut s = vec!['0'; prep.cols.len()];
            for (&j, &x) in act.iter().zip(&signs) {
                s[j] = if x > 0.0 { '+' } else { '-' };
            }
            out.push(s.into_iter().collect::<String>());
        }
    }
    out.sort();
    out
}

/// Random contacts (k = 3, 9 hyperplanes; one frictionless in the second run): the
/// incremental construction finds exactly the sign vectors whose margin LP succeeds.
/// (Point contacts are never in general position — the six columns of two contacts
/// have rank 5, the line through both points carries one internal force — so the
/// general-position count 2 Σ_{i<6} C(8, i) = 438 is not the answer; 432 here.)
#[test]
fn incremental_topes_equal_the_brute_force_ones() {
    let mut state: u64 = 12345;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for frictionless in [false, true] {
        let contacts = (0..3)
            .map(|i| {
                let n = [next(), next(), 1.0];
                let u = cross(n, [1.0, 0.0, 0.0]);
                let v = cross(n, u);
                FloatContact3 {
                    position: [next(), next(), next()],
                    normal: n,
                    tangents: [u, v],
                    frictionless: frictionless && i == 1,
                }
            })
            .collect();
        let g = FloatGrasp3 { contacts };
        let prep = prepare(&g, None).unwrap();
        let fast = topes_prepared(&prep, 1e-9);
        let brute = topes_brute_force(&prep, 1e-9);
        assert_eq!(fast, brute);
        assert!(fast.len() > 100, "{}", fast.len());
        // Central: X is a tope iff −X is.
        for t in &fast {
            let neg: String = t
                .chars()
                .map(|c| match c {
                    '+' => '-',
                    '-' => '+',
                    o => o,
                })
                .collect();
            assert!(fast.binary_search(&neg).is_ok());
        }
    }
}

#[test]
fn tripod_gravity_is_held_by_equal_normal_forces_at_the_centroid() {
    // Centroid (0, 0, 0); gravity (0, 0, −1) at it. The minimum-tangential vertex is not
    // asserted; every basic solution must balance: Σ α_n = 1 (only normals have f_z).
    let g = tripod();
    let w = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0];
    let sols = basic_solutions3(&g, w, &Tolerances::default()).unwrap();
    assert!(!sols.is_empty());
    for (_, y) in &sols {
        let sum: f64 = (0..3).map(|i| y[3 * i + 2]).sum();
        assert!((sum - 1.0).abs() < 1e-12, "{y:?}");
    }
}

#[test]
fn quadratic_roots_are_exact_on_simple_cases() {
    // (λ − 1)(λ − 3) = λ² − 4λ + 3.
    let (a, b) = roots(1.0, -4.0, 3.0).unwrap();
    assert!((a - 1.0).abs() < 1e-15 && (b - 3.0).abs() < 1e-15);
    assert!(roots(1.0, 0.0, 1.0).is_none());
}

#[test]
fn frictionless_contacts_have_zero_signs_and_no_tangential_bases() {
    let mut g = tripod();
    g.contacts[0].frictionless = true;
    let t = topes3(&g, &Tolerances::default()).unwrap();
    assert!(t.iter().all(|s| &s[0..2] == "00"));
    let w = [0.0, 0.0, -1.0, 0.0, 0.0, 0.0];
    for (b, y) in basic_solutions3(&g, w, &Tolerances::default()).unwrap() {
        assert!(!b.contains(&0) && !b.contains(&1));
        assert!(y[0] == 0.0 && y[1] == 0.0);
    }
}

/// A small LCG for the randomised tests: `next(m)` is uniform-ish in 0..m.
fn lcg(seed: u64) -> impl FnMut(u64) -> u64 {
    let mut state = seed;
    move |m: u64| {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 33) % m
    }
}

/// A contact with an axis normal (random axis and sign, u the next axis, v = n × u, so
/// (u, v, n) is right-handed), at a grid point (ties) or in general position, frictionless
/// one time in six.
fn axis_contact(next: &mut impl FnMut(u64) -> u64, grid: bool) -> FloatContact3 {
    let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    let a = next(3) as usize;
    let sign = if next(2) == 0 { 1.0 } else { -1.0 };
    let normal = axes[a].map(|x| sign * x);
    let u = axes[(a + 1) % 3];
    let mut coordinate = || match grid {
        true => next(5) as f64 - 2.0,
        false => next(1 << 20) as f64 / (1 << 18) as f64 - 2.0,
    };
    let position = std::array::from_fn(|_| coordinate());
    FloatContact3 {
        position,
        normal,
        tangents: [u, cross(normal, u)],
        frictionless: next(6) == 0,
    }
}

/// Axis-aligned contacts at grid points (many equal and degenerate basic solutions, ties
/// between bases and across wrench vertices) or in general position (separated solutions),
/// with one wrench vertex, or several with one repeated, and a large ε: [`vertices3`] keeps
/// exactly the solutions, bases and order of the plain scan that compares each solution
/// with every kept one, bit for bit, and fails alike.
#[test]
fn vertices3_keeps_what_the_all_pairs_scan_keeps() {
    let mut next = lcg(0x2545_f491_4f6c_dd1d);
    let (mut compared, mut kept_fewer) = (0, 0);
    for case in 0..60 {
        let k = 3 + (case % 3);
        // Grid points (ties) in even cases, general position in odd ones.
        let contacts = (0..k)
            .map(|_| axis_contact(&mut next, case % 2 == 0))
            .collect();
        let g = FloatGrasp3 { contacts };
        let w: V6 = std::array::from_fn(|_| next(3) as f64 - 1.0);
        let w2: V6 = std::array::from_fn(|i| w[i] + if i == 2 { 1.0 } else { 0.0 });
        let tol = Tolerances::default();
        // One wrench vertex; a large ε (> 1/4: no solution counts as separated).
        // ε = 0.2 (≤ 1/4) puts many coordinates between ζ and 2ζ: solutions merge across
        // supports, and the separation test must tell them apart.
        let sets = [
            (vec![w], tol.rel),
            (vec![w], 0.2),
            (vec![w2, w], 0.2),
            (vec![w2, w], 0.3),
            // A subnormal ε: no solution counts as separated either.
            (vec![w], 1e-310),
        ];
        for (set, rel) in sets {
            let t = Tolerances { rel };
            assert_eq!(vertices3(&g, &set, &t), vertices3_all_pairs(&g, &set, &t));
        }
        let fast = vertices3(&g, &[w, w2, w], &tol);
        let plain = vertices3_all_pairs(&g, &[w, w2, w], &tol);
        assert_eq!(fast, plain, "case {case}");
        if let Ok(v) = &fast {
            compared += 1;
            let all: usize = [w, w2]
                .iter()
                .map(|&x| basic_solutions3(&g, x, &tol).map_or(0, |s| s.len()))
                .sum::<usize>();
            kept_fewer += (v.len() < all) as usize;
        }
    }
    // Enough cases reach a vertex list, and the dedup removes something in most of them.
    assert!(
        compared >= 15 && kept_fewer >= 10,
        "{compared} {kept_fewer}"
    );
}

/// The prefix-sharing sweep gives every basis and solution of the QR from scratch per
/// basis, in the same order and bit for bit: on grid contacts with axis normals (exact
/// zero column norms prune whole prefixes; repeated columns), in general position with
/// tilted normals, with frictionless contacts (inactive columns), and at a huge ε (the
/// volume test rejects).
#[test]
fn the_basis_sweep_equals_one_qr_per_basis_bit_for_bit() {
    let mut next = lcg(0x9e37_79b9_7f4a_7c15);
    let (mut bases, mut pruned_cases) = (0usize, 0usize);
    for case in 0..40 {
        let k = 2 + (case % 4);
        let grid = case % 2 == 0;
        let contacts = (0..k)
            .map(|_| {
                let mut coordinate = |scale: u64| match grid {
                    true => next(5) as f64 - 2.0,
                    false => next(scale) as f64 / (scale / 4) as f64 - 2.0,
                };
                let p = std::array::from_fn(|_| coordinate(1 << 20));
                let mut n: [f64; 3] = std::array::from_fn(|_| coordinate(1 << 10));
                if n == [0.0; 3] {
                    n = [0.0, 0.0, 1.0];
                }
                let len = n.iter().map(|x| x * x).sum::<f64>().sqrt();
                let n = n.map(|x| x / len);
                let a = if n[0].abs() < 0.9 {
                    [1.0, 0.0, 0.0]
                } else {
                    [0.0, 1.0, 0.0]
                };
                let u = cross(n, a);
                let v = cross(n, u);
                FloatContact3 {
                    position: p,
                    normal: n,
                    tangents: [u, v],
                    frictionless: next(5) == 0,
                }
            })
            .collect();
        let g = FloatGrasp3 { contacts };
        let w: V6 = std::array::from_fn(|_| next(3) as f64 - 1.0);
        for rel in [1e-9, 1e-3, 0.5] {
            let Ok(prep) = prepare(&g, Some(w)) else {
                continue;
            };
            let Ok(rank) = rank_and_balance(&prep, rel, false) else {
                continue;
            };
            let collect = |sweep: bool| {
                let mut out: Vec<(Vec<usize>, Vec<u64>)> = Vec::new();
                let f = |b: &[usize], y: &[f64]| {
                    out.push((b.to_vec(), y.iter().map(|x| x.to_bits()).collect()));
                    std::ops::ControlFlow::Continue(())
                };
                match sweep {
                    true => for_each_basic_solution(&prep, rank, rel, f),
                    false => for_each_basic_solution_plain(&prep, rank, rel, f),
                }
                out
            };
            let (fast, plain) = (collect(true), collect(false));
            assert_eq!(fast, plain, "case {case}, ε {rel}");
            bases += fast.len();
            let all = (1..=rank).fold(1usize, |c, i| c * (prep.active_indices().len() + 1 - i) / i);
            pruned_cases += (fast.len() < all) as usize;
        }
    }
    assert!(bases > 1000 && pruned_cases > 10, "{bases} {pruned_cases}");
}

/// The stream gives the listed route's sign-off bit for bit — extremes, verdicts, the
/// worst violation, the preload scales, F, the vertex count — and holds exactly the
/// vertices the results name, each equal to the listed vertex at its position: on grid and
/// general-position contacts, with and without a preload, one or several wrench vertices
/// (one repeated), passing and failing.
#[test]
fn the_streamed_sign_off_equals_the_listed_one() {
    let mut next = lcg(0x1234_5678_9abc_def1);
    let tol = Tolerances::default();
    let (mut compared, mut passed, mut second_pass, mut several) = (0, 0, 0, 0);
    for case in 0..80 {
        let k = 3 + (case % 4);
        let contacts: Vec<FloatContact3> = (0..k)
            .map(|_| axis_contact(&mut next, case % 2 == 0))
            .collect();
        let w: V6 = std::array::from_fn(|_| next(5) as f64 - 2.0);
        let w2: V6 = std::array::from_fn(|i| w[i] + if i == 2 { 1.0 } else { 0.0 });
        let wrench_vertices = match case % 3 {
            0 => vec![w],
            1 => vec![w2, w],
            _ => vec![w, w2, w],
        };
        // No preload, a small one (most fail), or a large normal one (most pass).
        let strong = case % 4 == 3;
        let preload = (case % 4 != 0).then(|| {
            (0..k)
                .map(|_| match strong {
                    true => [0.0, 0.0, 1e7 + next(4) as f64],
                    false => [
                        next(3) as f64 - 1.0,
                        next(3) as f64 - 1.0,
                        next(40) as f64 / 4.0,
                    ],
                })
                .collect()
        });
        let s = FloatSetup3 {
            grasp: FloatGrasp3 { contacts },
            friction: (0..k)
                .map(|_| next(10) as f64 / 8.0 + if strong { 0.5 } else { 0.0 })
                .collect(),
            preload,
            wrench_vertices,
        };
        let (listed, streamed) = (sign_off3(&s, &tol), stream_sign_off3(&s, &tol));
        let Ok(listed) = listed else {
            assert_eq!(streamed.map(|_| ()), listed.map(|_| ()), "case {case}");
            continue;
        };
        let streamed = streamed.expect("the listed route succeeded");
        compared += 1;
        passed += listed.pass as usize;
        several += (s.wrench_vertices.len() > 1) as usize;
        let expected = FloatSignoff3 {
            vertices: Vec::new(),
            ..listed.clone()
        };
        let mut got = streamed.signoff.clone();
        got.vertices.clear();
        assert_eq!(got, expected, "case {case}");
        assert_eq!(streamed.vertex_count, listed.vertices.len(), "case {case}");
        let mut names: Vec<usize> = (listed.extremes.iter())
            .flat_map(|e| [e.min_normal_at, e.max_tangential_at])
            .chain(listed.worst.as_ref().map(|v| v.vertex))
            .collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(streamed.index, names, "case {case}");
        for (v, &at) in streamed.signoff.vertices.iter().zip(&streamed.index) {
            assert_eq!(v, &listed.vertices[at], "case {case}, vertex {at}");
        }
        // A second pass is needed when F_y last grew after the first vertex.
        let frames: Vec<_> = s.grasp.contacts.iter().map(cones::Frame::of).collect();
        let f_y = |v: &FloatVertex3| evaluate::vertex_scale(&frames, &v.y);
        let first = f_y(&listed.vertices[0]);
        second_pass += listed.vertices.iter().any(|v| f_y(v) > first) as usize;
    }
    assert!(
        compared >= 40
            && passed >= 5
            && compared - passed >= 5
            && second_pass >= 20
            && several >= 10,
        "{compared} {passed} {second_pass} {several}"
    );
}
