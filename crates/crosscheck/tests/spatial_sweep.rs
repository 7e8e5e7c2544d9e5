//! The CI cross-check in three dimensions: the reduced 3-D sweep (fixtures3d/ and
//! generated grasps, k ≤ 5), run once and shared by the tests below; the full sweep is
//! `polybound-crosscheck --spatial --sweep full` and the ignored test at the end.

use polybound_core::spatial_float::{float_bound3, float_check3};
use polybound_crosscheck::spatial::{
    default_fixtures3d_dir, markdown3, near_parallel3, run_all3, run_case3, sweep_cases3, tripod,
    unexpected_disagreements, CaseReport3, Options3,
};
use polybound_crosscheck::Verdict;
use std::sync::OnceLock;

fn reduced() -> &'static [CaseReport3] {
    static REPORTS: OnceLock<Vec<CaseReport3>> = OnceLock::new();
    REPORTS.get_or_init(|| {
        let cases = sweep_cases3(false, Some(&default_fixtures3d_dir())).expect("fixtures3d parse");
        run_all3(&cases, &Options3::default())
    })
}

/// Exact and float agree on every case expected to agree (everything but the
/// near-parallel family below δ = 10⁻⁶), and the sweep is not vacuous: every fixture
/// computes a bound on both sides and agrees, most cases carry a sign-off, and both
/// verdicts (pass and fail) occur.
#[test]
fn agree_on_every_case_expected_to_agree() {
    let reports = reduced();
    if std::env::var_os("PB_PRINT").is_some() {
        eprintln!("{}", markdown3(reports));
    }
    let bad = unexpected_disagreements(reports);
    assert!(bad.is_empty(), "{}\n{}", bad.join("\n"), markdown3(reports));
    let fixtures: Vec<&CaseReport3> = reports.iter().filter(|r| r.family == "fixture").collect();
    assert!(fixtures.len() >= 3, "only {} 3-D fixtures", fixtures.len());
    for f in &fixtures {
        assert_eq!(f.verdict, Verdict::Agree, "{f:?}");
    }
    for family in [
        "tripod",
        "generic",
        "frictionless",
        "grid",
        "near-parallel",
        "sphere-int",
        "sphere-cad",
    ] {
        let n = reports
            .iter()
            .filter(|r| r.family == family && r.verdict == Verdict::Agree && r.topes.is_some())
            .count();
        assert!(n >= 1, "no agreeing {family} case with a bound");
    }
    let checks: Vec<(bool, bool)> = reports.iter().filter_map(|r| r.check).collect();
    assert!(
        checks.len() * 2 >= reports.len(),
        "{} sign-offs",
        checks.len()
    );
    assert!(
        checks.iter().any(|c| c.0) && checks.iter().any(|c| !c.0),
        "{checks:?}"
    );
}

/// The benchmarks' spheres (integer and 4-decimal coordinates) agree to 1e-12 in the
/// vertices, topes and verdicts, and the sweep's markdown totals them per family.
#[test]
fn real_data_spheres_agree_and_are_totalled() {
    let reports = reduced();
    for family in ["sphere-int", "sphere-cad"] {
        let rs: Vec<&CaseReport3> = reports.iter().filter(|r| r.family == family).collect();
        assert!(!rs.is_empty(), "no {family} case");
        for r in rs {
            assert!(r.expected_to_agree, "{r:?}");
            assert_eq!(r.verdict, Verdict::Agree, "{r:?}");
            assert!(r.worst_error.is_some_and(|e| e < 1e-12), "{r:?}");
            assert!(r.check.is_some_and(|(a, b)| a == b), "{r:?}");
        }
    }
    let md = markdown3(reports);
    assert!(md.contains("| sphere-cad | 1 | 1 | 0 (0) |"), "{md}");
}

/// The tripod (built in code) has rank 6 (the normals carry f_z, τ_x, τ_y, the tangents
/// f_x, f_y, τ_z, for three non-collinear points), both engines find the same topes
/// and vertices, and every float vertex balances the weight: Σ α_n = 1 (only the normals
/// have an f_z component, each 1 per unit α).
#[test]
fn tripod_agrees_and_balances_the_weight() {
    let case = tripod();
    let r = run_case3(&case, &Options3::default());
    assert_eq!(r.verdict, Verdict::Agree, "{r:?}");
    assert_eq!(r.rank, Some((6, 6)));
    let f = float_bound3(&case.grasp).unwrap();
    for v in &f.bounds[0].vertices {
        let s: f64 = (0..3).map(|i| v[3 * i + 2]).sum();
        assert!((s - 1.0).abs() < 1e-12, "{v:?}");
    }
    // μ = 1/2 and no preload: a vertex with a tangential change has f = y outside the
    // cone or y_n < 0 somewhere unless every vertex is the pure-normal one; the engines
    // agree on the verdict either way (the comparison above), and the float one is stated.
    assert!(float_check3(&case.grasp).is_ok());
}

/// The near-parallel family agrees at δ = 10⁻², and its exact limit δ = 0 (exactly
/// antiparallel normal pairs: a structural rank drop) agrees too — f64 recognises an
/// exact degeneracy given exactly.
#[test]
fn near_parallel_agrees_at_large_delta_and_at_the_limit() {
    for case in [near_parallel3(Some(2)), near_parallel3(None)] {
        let r = run_case3(&case, &Options3::default());
        assert_eq!(r.verdict, Verdict::Agree, "{r:?}");
    }
}

/// The embedded planar triangle: the out-of-plane coordinates (v of the three planar
/// contacts, the normals of the frictionless ones) vanish at every float vertex (docs:
/// the out-of-plane block has full row rank, so the out-of-plane forces are 0).
#[test]
fn triangle_embedded_out_of_plane_coordinates_vanish() {
    let text = std::fs::read_to_string(default_fixtures3d_dir().join("triangle-embedded.json"))
        .expect("fixture");
    let g = polybound_model::spatial::parse_grasp3(&text).expect("parses");
    let f = float_bound3(&g).unwrap();
    let b = &f.bounds[0];
    assert!(!b.vertices.is_empty());
    for v in &b.vertices {
        for i in 0..3 {
            assert!(v[3 * i + 1].abs() < 1e-12, "{v:?}");
        }
        for i in 3..6 {
            assert!(v[3 * i + 2].abs() < 1e-12, "{v:?}");
        }
    }
}

/// The full 3-D sweep (k ≤ 5, more seeds, δ = 10⁻¹ … 10⁻¹⁶): slow in debug builds.
#[test]
#[ignore = "the full 3-D sweep takes minutes; run with --ignored"]
fn full_sweep_agrees() {
    let cases = sweep_cases3(true, Some(&default_fixtures3d_dir())).unwrap();
    let reports = run_all3(&cases, &Options3::default());
    let bad = unexpected_disagreements(&reports);
    assert!(bad.is_empty(), "{}", markdown3(&reports));
}

/// Timing of one generic case per k (PB_K, default 3,4): exact vs float basic solutions
/// and topes, one run each, printed; for docs/performance.md. PB_EXACT_TOPES_MAX_K (default
/// 5) skips the exact topes above it (hours at k = 8).
#[test]
#[ignore = "prints timings; run with --ignored --nocapture"]
fn timing_per_k() {
    use polybound_core::spatial_common::grasp_matrix3;
    use polybound_core::spatial_float::{float_grasp3, float_wrench_vertices};
    use polybound_crosscheck::exact::Rational;
    use polybound_crosscheck::float::spatial::{basic_solutions3, topes3};
    use polybound_crosscheck::float::Tolerances;
    use std::time::Instant;
    let ks: Vec<usize> = std::env::var("PB_K")
        .ok()
        .map(|s| s.split(',').filter_map(|x| x.parse().ok()).collect())
        .unwrap_or_else(|| vec![3, 4]);
    let max_exact_topes: usize = std::env::var("PB_EXACT_TOPES_MAX_K")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    for k in ks {
        let case = polybound_crosscheck::spatial::generic3(k, 2, false);
        let g = case.grasp.convert::<Rational>().unwrap();
        let gm = grasp_matrix3(&g);
        let w = g.wrench.vertices()[0].clone();
        let fg = float_grasp3(&case.grasp).unwrap();
        let fw = float_wrench_vertices(&case.grasp).unwrap()[0];
        let tol = Tolerances::default();
        let t = Instant::now();
        let eb = polybound_geometry::basic_solutions(&gm, &w).len();
        let exact_basic = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let fb = basic_solutions3(&fg, fw, &tol).unwrap().len();
        let float_basic = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let ft = topes3(&fg, &tol).unwrap().len();
        let float_topes = t.elapsed().as_secs_f64();
        let exact_topes = (k <= max_exact_topes).then(|| {
            let t = Instant::now();
            let n = polybound_geometry::topes::topes(&gm).len();
            (n, t.elapsed().as_secs_f64())
        });
        eprintln!(
            "k={k}: basic solutions exact {eb} in {exact_basic:.4}s, float {fb} in {float_basic:.4}s; \
             topes float {ft} in {float_topes:.4}s, exact {exact_topes:?}"
        );
        if let Some((n, _)) = exact_topes {
            assert_eq!(n, ft);
        }
    }
}
