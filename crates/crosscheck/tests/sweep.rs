//! The CI cross-check: the reduced sweep (fixtures and generated families, well under a
//! minute), run once and shared by the tests below. The full sweep is the binary
//! (`polybound-crosscheck --sweep full`) and the ignored test at the end.

use polybound_crosscheck::cases::{self, default_fixtures_dir, sweep_cases, Family};
use polybound_crosscheck::compare::Summary;
use polybound_crosscheck::exact::Quadratic;
use polybound_crosscheck::float::{bound as float_bound, Tolerances};
use polybound_crosscheck::geometry::{bound, Algorithm};
use polybound_crosscheck::report::{json, markdown, summarise};
use polybound_crosscheck::{run_all, run_case, CaseReport, Options, Sweep, Verdict};
use std::sync::OnceLock;

fn reduced() -> &'static [CaseReport] {
    static REPORTS: OnceLock<Vec<CaseReport>> = OnceLock::new();
    REPORTS.get_or_init(|| {
        let cases =
            sweep_cases(Sweep::Reduced, Some(&default_fixtures_dir())).expect("the fixtures parse");
        run_all(&cases, &Options::default())
    })
}

fn describe(r: &CaseReport) -> String {
    format!(
        "{}: margin {:?} ({}), {:?}",
        r.id, r.conditioning.margin, r.conditioning.attained_by, r.differences
    )
}

/// Exact and float agree on every well-conditioned case of the reduced sweep, and the
/// well-conditioned cases are most of the sweep: every fixture (per wrench vertex), the
/// exact triangle, the exact limits of the concurrent and parallel families, the scaled
/// and grid grasps and the generic grasps.
#[test]
fn agree_on_every_well_conditioned_case() {
    let reports = reduced();
    let bad: Vec<String> = reports
        .iter()
        .filter(|r| r.well_conditioned && r.verdict == Verdict::Disagree)
        .map(describe)
        .collect();
    assert!(
        bad.is_empty(),
        "well-conditioned disagreements:\n{}",
        bad.join("\n")
    );

    let fixtures: Vec<&CaseReport> = reports.iter().filter(|r| r.family == "fixture").collect();
    assert!(
        fixtures.len() >= 12,
        "only {} fixture cases",
        fixtures.len()
    );
    for f in &fixtures {
        assert!(
            f.well_conditioned,
            "fixture not well-conditioned: {}",
            describe(f)
        );
        assert_eq!(f.verdict, Verdict::Agree, "{}", describe(f));
        assert!(f.worst_error.is_some_and(|e| e < 1e-12), "{}", describe(f));
    }
    for family in ["generic", "grid", "scaled", "triangle"] {
        let n = reports
            .iter()
            .filter(|r| r.family == family && r.well_conditioned)
            .count();
        assert!(n >= 1, "no well-conditioned {family} case");
    }
    let well = reports.iter().filter(|r| r.well_conditioned).count();
    assert!(
        well * 4 >= reports.len() * 3,
        "{well} of {} well-conditioned",
        reports.len()
    );
    // Exact degeneracies (structural zeros) are in the well-conditioned set and agree.
    let degenerate_agreeing = reports
        .iter()
        .filter(|r| r.well_conditioned && r.conditioning.exact_zeros() > 0)
        .count();
    assert!(degenerate_agreeing >= 20, "{degenerate_agreeing}");
}

/// Example 3's arrangement is degenerate (four dependent column triples: the normals meet
/// at the centre, and each median passes through the opposite corner). Rounded to f64
/// the data are no longer exactly degenerate; the float engine's tolerance must recognise
/// the degeneracy and report the exact engine's topes and pieces: the same 24 sign
/// vectors, the same 6 pieces with the same dimensions and facets, and the 16 vertices.
#[test]
fn exact_triangle_float_tolerance_recognises_the_degeneracy() {
    let case = cases::triangle(None);
    let (gm, w) = case.exact::<Quadratic>().unwrap();
    let (fg, fw) = case.float();
    let e = bound(&gm, &w, Algorithm::Basis).unwrap();
    let f = float_bound(&fg, fw, &Tolerances::default()).unwrap();

    // Same set (the engines sort differently: by sign value, by character).
    let mut exact_topes: Vec<String> = e.topes.iter().map(|t| t.to_string()).collect();
    exact_topes.sort();
    assert_eq!(exact_topes.len(), 24);
    assert_eq!(f.topes, exact_topes);
    assert_eq!(f.interior_quadrants, e.interior_quadrants);
    let exact_pieces: Vec<(String, usize, Vec<usize>, usize)> = e
        .pieces
        .iter()
        .map(|p| {
            (
                p.signs.to_string(),
                p.dimension,
                p.facets.clone(),
                p.vertices.len(),
            )
        })
        .collect();
    let float_pieces: Vec<(String, usize, Vec<usize>, usize)> = f
        .pieces
        .iter()
        .map(|p| {
            (
                p.signs.clone(),
                p.dimension,
                p.facets.clone(),
                p.vertices.len(),
            )
        })
        .collect();
    assert_eq!(exact_pieces.len(), 6);
    assert_eq!(float_pieces, exact_pieces);

    let r = run_case(&case, &Options::default());
    assert_eq!(r.conditioning.dependent_triples, 4);
    assert_eq!(r.verdict, Verdict::Agree, "{}", describe(&r));
    assert!(r.worst_error.unwrap() < 1e-12);
    let sixteen = Summary {
        rank: 3,
        kernel_dimension: 3,
        topes: 24,
        interior_quadrants: 6,
        pieces: 6,
        vertices: 16,
    };
    assert_eq!(r.exact.as_ref().unwrap(), &sixteen);
    assert_eq!(r.float.as_ref().unwrap(), &sixteen);

    // The same through the fixture file, read as the CLI reads it.
    let fixture = reduced()
        .iter()
        .find(|r| r.id == "fixture paper/example3")
        .expect("fixtures/paper/example3.json is in the sweep");
    assert_eq!(fixture.verdict, Verdict::Agree, "{}", describe(fixture));
    assert_eq!(fixture.exact.as_ref().unwrap(), &sixteen);

    // It is the tolerance that does it: with ε = 0 the rounded data are generic.
    let untolerant = float_bound(&fg, fw, &Tolerances { rel: 0.0 }).unwrap();
    assert_ne!(
        (untolerant.topes.len(), untolerant.vertices.len()),
        (24, 16),
        "with ε = 0 the rounding of sqrt(3)/2 should break the degeneracy"
    );
}

/// The perturbed triangle: float agrees while ε is well above its tolerance and stops
/// agreeing when ε falls below it. The breakdown is reported as a disagreement (flagged,
/// with what differs), never hidden, and only on cases the harness itself classes as
/// near-degenerate.
#[test]
fn perturbed_triangle_breakdown_is_flagged() {
    let reports = reduced();
    let family: Vec<&CaseReport> = reports
        .iter()
        .filter(|r| r.family == Family::TrianglePerturbed.name())
        .collect();
    let params: Vec<&str> = family.iter().map(|r| r.parameter.as_str()).collect();
    assert_eq!(
        params,
        ["1e-2", "1e-4", "1e-6", "1e-8", "1e-10", "1e-12", "1e-14"]
    );
    let at = |p: &str| family.iter().find(|r| r.parameter == p).unwrap();
    // Margins 4.3e-3 and 4.3e-5 (the conditioning's, ≈ 0.43 ε): more than 10⁴ times the
    // float engine's tolerance 1e-9, so no sign decision is in doubt.
    for p in ["1e-2", "1e-4"] {
        assert_eq!(at(p).verdict, Verdict::Agree, "{}", describe(at(p)));
    }
    // For ε > 0 the six columns are in general position (the conditioning counts no exact
    // zero), so the exact answer is the generic one: a central arrangement of n = 6 planes
    // in general position in R³ has n(n − 1) + 2 = 32 cells, and each of the C(6,3) = 20
    // bases gives its own basic solution, each a vertex (docs/math.md fact 3).
    for r in &family {
        assert_eq!(r.conditioning.exact_zeros(), 0, "{}", describe(r));
        let e = r.exact.as_ref().unwrap();
        assert_eq!((e.topes, e.vertices), (32, 20), "{}", describe(r));
    }
    let smallest = at("1e-14");
    assert_eq!(
        smallest.verdict,
        Verdict::Disagree,
        "{}",
        describe(smallest)
    );
    assert!(!smallest.well_conditioned);
    assert!(
        smallest
            .differences
            .iter()
            .any(|d| d == "vertices: float found 16 vertices, exact 20"),
        "{:?}",
        smallest.differences
    );
    assert!(smallest
        .differences
        .iter()
        .any(|d| d.starts_with("topes: exact 32, float 24")));
    // Every disagreement of the family is on a near-degenerate case, and is flagged.
    for r in &family {
        if r.verdict == Verdict::Disagree {
            assert!(
                !r.well_conditioned && !r.differences.is_empty(),
                "{}",
                describe(r)
            );
        }
    }

    let summary = summarise(reports);
    let t = summary
        .thresholds
        .iter()
        .find(|t| t.family == "triangle-perturbed")
        .unwrap();
    let first = t
        .first_disagreement
        .as_deref()
        .expect("float must stop agreeing");
    let m: u32 = first.strip_prefix("1e-").unwrap().parse().unwrap();
    assert!((6..=14).contains(&m), "first disagreement at {first}");
    assert!(!t.recovers_below, "{t:?}");
    assert_eq!(t.limit, Some(Verdict::Agree), "the exact triangle agrees");
    // Where ε's effect is far below the float engine's tolerance, the float engine
    // computes Example 3 itself: the exact answer of the unperturbed triangle (24 topes,
    // 6 pieces, 16 vertices: crates/geometry/tests/paper.rs), not the perturbed one, and
    // the harness says so per case and per family. "Far below": the margin (the smallest
    // perturbed decision quantity, ≈ 0.43 ε) under 1/100 of the tolerance, so that the
    // other perturbed quantities, O(ε) as well (all four dependencies are broken by the
    // same ε), stay below the tolerance too unless they are 100 times larger.
    let tol = Tolerances::default().rel;
    let below: Vec<&&CaseReport> = family
        .iter()
        .filter(|r| r.conditioning.margin.unwrap() < tol / 100.0)
        .collect();
    assert!(!below.is_empty(), "ε = 1e-14 is below the tolerance");
    for r in &below {
        assert_eq!(r.verdict, Verdict::Disagree, "{}", describe(r));
        assert_eq!(r.float_vs_exact_limit, Some(vec![]), "{}", describe(r));
        assert_eq!(r.float.as_ref().unwrap().vertices, 16, "{}", describe(r));
    }
    let from = t
        .float_is_exact_limit_from
        .as_deref()
        .expect("the family reports where float computes the limit");
    let from_m: u32 = from.strip_prefix("1e-").unwrap().parse().unwrap();
    assert!(
        from_m >= m,
        "float computes the limit ({from}) only past the breakdown ({first})"
    );

    let md = markdown(reports);
    assert!(
        md.contains(&format!("**{first}**")),
        "the threshold is flagged in the table"
    );
    assert!(md.contains("**DISAGREE**"));
}

/// The other near-degenerate families also stop agreeing somewhere below their margin,
/// and their exact limits (δ = 0, exactly concurrent / parallel) agree.
#[test]
fn concurrent_and_parallel_families() {
    let summary = summarise(reduced());
    for family in ["concurrent", "parallel"] {
        let t = summary
            .thresholds
            .iter()
            .find(|t| t.family == family)
            .unwrap();
        assert_eq!(t.limit, Some(Verdict::Agree), "{t:?}");
        assert!(t.agrees_down_to.is_some(), "{t:?}");
        assert!(t.first_disagreement.is_some(), "{t:?}");
        assert!(t.float_is_exact_limit_from.is_some(), "{t:?}");
    }
}

/// The benchmarks' real-data families (small integers, 4-decimal CAD, Q(√3)) are in the
/// sweep, well-conditioned, and agree to 1e-12; the per-family totals add up to the sweep
/// and carry each family's largest error and both engines' times.
#[test]
fn real_data_families_agree_and_are_totalled() {
    let reports = reduced();
    let summary = summarise(reports);
    for family in ["ring-int", "ring-cad", "ring-sqrt3"] {
        let rs: Vec<&CaseReport> = reports.iter().filter(|r| r.family == family).collect();
        assert!(rs.len() >= 3, "{family}: {} cases", rs.len());
        for r in &rs {
            assert!(r.well_conditioned, "{}", describe(r));
            assert_eq!(r.verdict, Verdict::Agree, "{}", describe(r));
            assert!(r.worst_error.is_some_and(|e| e < 1e-12), "{}", describe(r));
        }
        let t = summary
            .families
            .iter()
            .find(|t| t.family == family)
            .unwrap();
        assert_eq!((t.cases, t.agree, t.disagree), (rs.len(), rs.len(), 0));
        let largest = rs.iter().filter_map(|r| r.worst_error).fold(0.0, f64::max);
        assert_eq!(t.largest_error, Some(largest));
        let exact: f64 = rs.iter().map(|r| r.exact_seconds).sum();
        assert!((t.exact_seconds - exact).abs() <= 1e-12 * exact.max(1.0));
    }
    let total: usize = summary.families.iter().map(|t| t.cases).sum();
    assert_eq!(total, reports.len());
    let disagree: usize = summary.families.iter().map(|t| t.disagree).sum();
    assert_eq!(disagree, summary.disagree);
    assert!(markdown(reports).contains("| ring-cad | 3 | 3 | 0 (0) |"));
}

/// The JSON report has the summary and one entry per case with the compared fields.
#[test]
fn json_report_shape() {
    let reports = reduced();
    let v = json(reports);
    let cases = v["cases"].as_array().unwrap();
    assert_eq!(cases.len(), reports.len());
    let c = &cases[0];
    for key in [
        "id",
        "family",
        "verdict",
        "differences",
        "worst_error",
        "conditioning",
        "exact",
        "float",
    ] {
        assert!(c.get(key).is_some(), "missing {key}");
    }
    assert!(v["summary"]["thresholds"].as_array().unwrap().len() >= 3);
    assert!(v["summary"]["families"].as_array().unwrap().len() >= 11);
}

/// The full sweep (every power of ten from 10⁻¹ to 10⁻¹⁶, k ≤ 12, more seeds). Minutes
/// in a release build; the binary `polybound-crosscheck --sweep full` prints its table.
#[test]
#[ignore = "full sweep: several minutes; run `cargo test -p polybound-crosscheck --release -- --ignored`"]
fn full_sweep_agrees_on_every_well_conditioned_case() {
    let cases = sweep_cases(Sweep::Full, Some(&default_fixtures_dir())).unwrap();
    let reports = run_all(&cases, &Options::default());
    let s = summarise(&reports);
    assert!(
        s.well_conditioned_disagreements.is_empty(),
        "{:?}",
        s.well_conditioned_disagreements
    );
}
