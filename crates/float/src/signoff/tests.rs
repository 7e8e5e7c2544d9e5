//! Unit tests of the float sign-off (crates/float/src/signoff/).

use super::*;

/// The merge of [`merge_with_bases`] as it was written first, by the plain route:
/// lexicographic order, each point compared with the kept points in reverse order
/// while their first coordinate is within ω of its own. O(s² · n) on sparse points.
fn merge_with_bases_reverse_scan(
    solutions: &[basis::BasicSolution],
    eps: f64,
) -> Vec<(Vec<usize>, Vec<f64>)> {
    let mut order: Vec<usize> = (0..solutions.len()).collect();
    order.sort_by(|&a, &b| lexicographic(&solutions[a].y, &solutions[b].y));
    let window = solutions
        .iter()
        .map(|s| zero_threshold(&s.y, eps))
        .fold(0.0, f64::max);
    let mut kept: Vec<(Vec<f64>, usize)> = Vec::new();
    for idx in order {
        let p = &solutions[idx].y;
        let first = p.first().copied().unwrap_or(0.0);
        let zeta_p = zero_threshold(p, eps);
        let hit = kept
            .iter_mut()
            .rev()
            .take_while(|(q, _)| q.first().copied().unwrap_or(0.0) >= first - window)
            .find(|(q, _)| {
                let zeta = zeta_p.max(zero_threshold(q, eps));
                q.iter().zip(p).all(|(a, b)| (a - b).abs() <= zeta)
            });
        match hit {
            Some((_, at)) => *at = (*at).min(idx),
            None => kept.push((p.clone(), idx)),
        }
    }
    kept.into_iter()
        .map(|(y, idx)| (solutions[idx].basis.clone(), y))
        .collect()
}

/// Random grasps of k contacts (positions and normals in [−1, 1]², seeded).
fn random_grasp(k: usize, seed: u64) -> FloatGrasp {
    let mut state = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut r = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut g = FloatGrasp {
        positions: Vec::new(),
        normals: Vec::new(),
    };
    for _ in 0..k {
        g.positions.push([r(), r()]);
        let n = loop {
            let n = [r(), r()];
            if n[0].abs().max(n[1].abs()) > 0.1 {
                break n;
            }
        };
        g.normals.push(n);
    }
    g
}

/// The first conforming tope without the list equals the first of the sorted list
/// that conforms (the old route): on random grasps, for sign patterns of 0–3 nonzeros
/// (basic solutions have ≤ 3) and for every tope itself as a pattern.
#[test]
fn first_conforming_tope_equals_the_sorted_list_search() {
    let tol = Tolerances::default();
    let mut checked = 0;
    for seed in 0..12u64 {
        let k = 3 + (seed as usize % 6);
        let prep = prepare::prepare(&random_grasp(k, seed), None).unwrap();
        let eps = prepare::check_tolerances(&tol).unwrap();
        let all = topes::enumerate_topes(&prep.cols, eps);
        let n = prep.cols.len();
        let conforms = |x: &str, y: &[f64]| {
            y.iter().zip(x.bytes()).all(|(&v, s)| match s {
                b'+' => v >= 0.0,
                _ => v <= 0.0,
            })
        };
        let mut patterns: Vec<Vec<f64>> = vec![vec![0.0; n]];
        for a in 0..n {
            for b in (a + 1..n).step_by(2) {
                let mut y = vec![0.0; n];
                y[a] = if (a + seed as usize).is_multiple_of(2) {
                    1.5
                } else {
                    -0.5
                };
                y[b] = if b % 3 == 0 { -2.0 } else { 0.25 };
                if let Some(c) = (b + 1..n).nth(seed as usize % 3) {
                    y[c] = -1.0;
                }
                patterns.push(y);
            }
        }
        for x in &all {
            patterns.push(
                x.bytes()
                    .map(|s| if s == b'+' { 1.0 } else { -1.0 })
                    .collect(),
            );
        }
        for y in &patterns {
            let expected = all.iter().find(|x| conforms(x, y)).cloned();
            assert_eq!(topes::first_conforming_tope(&prep.cols, eps, y), expected);
            checked += 1;
        }
    }
    assert!(checked > 500, "{checked}");
}

/// The interior point by the 4-row dual is the primal LP's optimum (unique where the
/// dual is nondegenerate) to within 1e-9, on every tope of random grasps, and it answers
/// on most of them (where it does not, the primal decides).
#[test]
fn interior_point_by_dual_equals_the_primal() {
    let tol = Tolerances::default();
    let (mut answered, mut total) = (0, 0);
    for seed in 0..10u64 {
        let k = 3 + (seed as usize % 8);
        let prep = prepare::prepare(&random_grasp(k, 100 + seed), None).unwrap();
        let eps = prepare::check_tolerances(&tol).unwrap();
        for x in topes::enumerate_topes(&prep.cols, eps) {
            let signs: Vec<f64> = x
                .bytes()
                .map(|s| if s == b'+' { -1.0 } else { 1.0 })
                .collect();
            let primal = interior_point_primal(&prep, &signs, &tol).unwrap();
            total += 1;
            if let Some(dual) = interior_point_by_dual(&prep, &signs, &tol).unwrap() {
                answered += 1;
                let (p, d) = (
                    primal.expect("a tope has an interior"),
                    dual.expect("a tope"),
                );
                for i in 0..3 {
                    assert!((p[i] - d[i]).abs() <= 1e-9, "{p:?} vs {d:?}");
                }
            }
        }
    }
    assert!(answered * 10 >= total * 8, "{answered} of {total}");
}

fn bits(v: &[(Vec<usize>, Vec<f64>)]) -> Vec<(Vec<usize>, Vec<u64>)> {
    v.iter()
        .map(|(b, y)| (b.clone(), y.iter().map(|x| x.to_bits()).collect()))
        .collect()
}

/// Sparse points (three nonzeros of n, as basic solutions are), most with a zero first
/// coordinate, with exact copies and near-copies inside and just outside the
/// tolerance (so chains where one point is near two kept ones occur), some huge and
/// some tiny, each with its own basis label: the key-window merge must keep the same
/// points, in the same order, with the same provenance, bit for bit, as the reverse
/// scan.
#[test]
fn key_window_merge_equals_the_reverse_scan() {
    let mut state: u64 = 0x2545_f491_4f6c_dd1d;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for &eps in &[0.0, 1e-9, 1e-3] {
        let n = 12;
        let mut ys = Vec::new();
        for _ in 0..400 {
            let mut y = vec![0.0; n];
            for _ in 0..3 {
                let j = (next() * n as f64) as usize % n;
                let scale = [1e-6, 1.0, 1e6][(next() * 3.0) as usize % 3];
                y[j] = (next() - 0.5) * scale;
            }
            // Copies: each from y or from the previous copy (a walk, so chains of
            // points each near the next, and points near two kept ones, arise),
            // one or two coordinates moved.
            let copies = (next() * 5.0) as usize;
            let mut last = y.clone();
            for _ in 0..copies {
                let mut z = if next() < 0.5 {
                    y.clone()
                } else {
                    last.clone()
                };
                for _ in 0..1 + (next() * 2.0) as usize {
                    // An exact copy, or a move uniform in [−2, 2]·ζ(y).
                    let jitter = if next() < 0.2 {
                        0.0
                    } else {
                        next() * 4.0 - 2.0
                    };
                    let j = (next() * n as f64) as usize % n;
                    if z[j] != 0.0 {
                        z[j] += jitter * zero_threshold(&y, eps);
                    }
                }
                last = z.clone();
                ys.push(z);
            }
            ys.push(y);
        }
        // Shuffle so the enumeration order differs from the construction order.
        for i in (1..ys.len()).rev() {
            let j = (next() * (i + 1) as f64) as usize % (i + 1);
            ys.swap(i, j);
        }
        let solutions: Vec<basis::BasicSolution> = ys
            .into_iter()
            .enumerate()
            .map(|(i, y)| basis::BasicSolution { basis: vec![i], y })
            .collect();
        let fast = merge_with_bases(&solutions, eps);
        let plain = merge_with_bases_reverse_scan(&solutions, eps);
        // Tests that could fail: copies exist, so some points must merge, and (for
        // ε > 0, where near-copies merge) some cluster's basis must come from a
        // solution other than its lexicographic first. (For ε = 0 only exact copies
        // merge, and the stable sort puts the smallest index first among them.)
        assert!(plain.len() < solutions.len(), "eps = {eps}");
        assert_eq!(
            eps > 0.0,
            plain.iter().any(|(b, y)| solutions[b[0]].y != *y),
            "eps = {eps}"
        );
        assert_eq!(bits(&fast), bits(&plain), "eps = {eps}");
    }
}

/// On real basic solutions: random grasps, and grid grasps (integer positions, axis
/// and diagonal normals) where many bases give one degenerate vertex.
#[test]
fn key_window_merge_equals_the_reverse_scan_on_grasps() {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        state = state
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    const DIRS: [[f64; 2]; 8] = [
        [1.0, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
        [-1.0, 1.0],
        [-1.0, 0.0],
        [-1.0, -1.0],
        [0.0, -1.0],
        [1.0, -1.0],
    ];
    let mut merged_somewhere = false;
    for case in 0..40 {
        let grid = case % 2 == 1;
        let k = 3 + case % 6;
        let mut coord = |scale: f64| {
            if grid {
                ((next() * 7.0).floor() - 3.0) * scale
            } else {
                (next() * 2.0 - 1.0) * scale
            }
        };
        let positions: Vec<[f64; 2]> = (0..k).map(|_| [coord(1.0), coord(1.0)]).collect();
        let wrench = [coord(1.0), coord(1.0), coord(1.0)];
        let normals: Vec<[f64; 2]> = (0..k)
            .map(|i| {
                if grid {
                    DIRS[(i * 5 + case) % 8]
                } else {
                    [next() + 0.1, next() - 0.5]
                }
            })
            .collect();
        let g = FloatGrasp { positions, normals };
        let eps = Tolerances::default().rel;
        let Ok((prep, rank)) = prepare_balanced(&g, wrench, eps) else {
            continue;
        };
        let solutions = basis::basic_solutions(&prep, rank, eps);
        let fast = merge_with_bases(&solutions, eps);
        let plain = merge_with_bases_reverse_scan(&solutions, eps);
        merged_somewhere |= plain.len() < solutions.len();
        assert_eq!(bits(&fast), bits(&plain), "case {case}");
    }
    assert!(merged_somewhere, "no degenerate vertex was exercised");
}

#[test]
fn solve3_handles_full_and_deficient_rank() {
    let k = [[2.0, 1.0, 0.0], [1.0, 3.0, 1.0], [0.0, 1.0, 4.0]];
    let q = solve3(k, [1.0, 2.0, 3.0]).unwrap();
    for (row, b) in k.iter().zip([1.0, 2.0, 3.0]) {
        assert!((dot(*row, q) - b).abs() < 1e-12);
    }
    // rank 2: the third row and column are zero.
    let k = [[2.0, 1.0, 0.0], [1.0, 3.0, 0.0], [0.0, 0.0, 0.0]];
    let q = solve3(k, [1.0, 2.0, 0.0]).unwrap();
    assert_eq!(q[2], 0.0);
    assert!((2.0 * q[0] + q[1] - 1.0).abs() < 1e-12);
    assert!(solve3(k, [f64::NAN, 0.0, 0.0]).is_none());
}

#[test]
fn general_lp_lowers_free_variables_and_inequalities() {
    // min x0 + x1 with x0 free ≥ −2 (as a row), x1 free, x0 + x1 ≥ −1, x1 ≤ 3.
    let mut lp = GeneralLp::new(2, true);
    lp.add(vec![(0, 1.0)], Rel::Ge, -2.0);
    lp.add(vec![(0, 1.0), (1, 1.0)], Rel::Ge, -1.0);
    lp.add(vec![(1, 1.0)], Rel::Le, 3.0);
    lp.cost = vec![(0, 1.0), (1, 1.0)];
    let GeneralOutcome::Optimal { x, value } = lp.solve(&Tolerances::default()).unwrap() else {
        panic!("feasible");
    };
    assert!((value + 1.0).abs() < 1e-12, "{value}");
    assert!((x[0] + x[1] + 1.0).abs() < 1e-12);
}
