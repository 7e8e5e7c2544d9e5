//! The streaming integer fast path of `check` (rational files, no `--certificate`) against
//! the generic route (`--certificate` forces it): the same report, byte for byte, on random
//! grasps — general position, a degenerate grid (parallel and repeated columns, degenerate
//! basic solutions), wrench boxes (several wrench vertices) and equilibrium preloads, up to
//! k = 10, and grasps with large denominators (scaled entries above 2³¹ and determinants
//! above 2⁶³: the `i128` basis loop and the 256-bit fraction comparisons) — and the batch
//! mode's lines and exit codes.

use crate::support;

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{GraspMatrix, PointContact};
use std::path::{Path, PathBuf};
use std::process::Command;
use support::BIN;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        lo + (self.next() % (hi - lo + 1) as u64) as i64
    }
}

fn q(v: &Rational) -> String {
    v.exact_string()
}

/// Denominators near 2³³ for [`Family::Wide`] positions (one per contact, shared by x and y,
/// so a column's scale stays one such number and its entries below 2⁴⁰).
const WIDE_DENOMINATORS: [i64; 4] = [8_589_934_583, 8_589_934_609, 8_589_934_621, 6_442_450_967];

/// A random grasp file: `grid` uses integer positions in [−2, 2]² and 8 directions.
fn grasp(rng: &mut Rng, k: usize, grid: bool, boxed: bool, preload: bool) -> String {
    grasp_of(rng, k, grid, false, boxed, preload)
}

/// [`grasp`], or with `wide` positions p/q with q ≈ 2³³ and |p| < 2³⁴ (integer normals).
fn grasp_of(rng: &mut Rng, k: usize, grid: bool, wide: bool, boxed: bool, preload: bool) -> String {
    let mut contacts = Vec::new();
    let mut pcs = Vec::new();
    for _ in 0..k {
        let (p, n) = if wide {
            let q = WIDE_DENOMINATORS[rng.range(0, 3) as usize];
            let n = loop {
                let n = (rng.range(-5, 5), rng.range(-5, 5));
                if n != (0, 0) {
                    break n;
                }
            };
            (
                [rng.range(-2 * q, 2 * q), q, rng.range(-2 * q, 2 * q), q],
                n,
            )
        } else if grid {
            const D: [(i64, i64); 8] = [
                (1, 0),
                (1, 1),
                (0, 1),
                (-1, 1),
                (-1, 0),
                (-1, -1),
                (0, -1),
                (1, -1),
            ];
            let d = D[rng.range(0, 7) as usize];
            ([rng.range(-2, 2), 1, rng.range(-2, 2), 1], d)
        } else {
            let n = loop {
                let n = (rng.range(-5, 5), rng.range(-5, 5));
                if n != (0, 0) {
                    break n;
                }
            };
            (
                [
                    rng.range(-20, 20),
                    rng.range(1, 4),
                    rng.range(-20, 20),
                    rng.range(1, 3),
                ],
                n,
            )
        };
        let px = Rational::from_i64(p[0]) / Rational::from_i64(p[1]);
        let py = Rational::from_i64(p[2]) / Rational::from_i64(p[3]);
        contacts.push(format!(
            r#"{{"position": ["{}", "{}"], "normal": ["{}", "{}"]}}"#,
            q(&px),
            q(&py),
            n.0,
            n.1
        ));
        pcs.push(PointContact {
            position: [px, py],
            normal: [Rational::from_i64(n.0), Rational::from_i64(n.1)],
        });
    }
    let mut s = format!(
        r#"{{"name": "random k={k}", "contacts": [{}], "friction": "{}/{}""#,
        contacts.join(", "),
        rng.range(1, 5),
        rng.range(1, 5)
    );
    if boxed {
        s += &format!(
            r#", "wrench_box": {{"center": ["{}", "{}", "{}"], "half_width": ["1", "1/2", "{}"]}}"#,
            rng.range(-3, 3),
            rng.range(-3, 3),
            rng.range(-3, 3),
            rng.range(0, 2)
        );
    } else {
        s += &format!(
            r#", "wrench": ["{}", "{}", "{}"]"#,
            rng.range(-3, 3),
            rng.range(-3, 3),
            rng.range(-3, 3)
        );
    }
    if preload {
        // f0 in ker Ḡ: an integer combination of a kernel basis, scaled up.
        let g = GraspMatrix::new(&pcs);
        let mut f0 = vec![Rational::from_i64(0); 2 * k];
        for e in g.kernel_basis() {
            let c = Rational::from_i64(rng.range(-3, 6));
            for (f, x) in f0.iter_mut().zip(&e) {
                *f = f.clone() + c.clone() * x;
            }
        }
        let items: Vec<String> = (0..k)
            .map(|i| {
                format!(
                    r#"{{"tangential": "{}", "normal": "{}"}}"#,
                    q(&f0[2 * i]),
                    q(&f0[2 * i + 1])
                )
            })
            .collect();
        s += &format!(r#", "preload": [{}]"#, items.join(", "));
    }
    s + "}\n"
}

fn dir(name: &str) -> PathBuf {
    let d = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("polybound-scale-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(args: &[&str]) -> (String, i32) {
    let o = Command::new(BIN).args(args).output().unwrap();
    (
        String::from_utf8(o.stdout).unwrap(),
        o.status.code().unwrap(),
    )
}

fn same_report(path: &Path, cert: &Path) {
    let p = path.to_str().unwrap();
    for extra in [&["--json"][..], &[][..]] {
        let mut fast = vec!["check", p];
        fast.extend_from_slice(extra);
        let mut slow = fast.clone();
        slow.extend_from_slice(&["--certificate", cert.to_str().unwrap()]);
        let (a, ca) = run(&fast);
        let (b, cb) = run(&slow);
        assert_eq!(ca, cb, "{p}: exit codes differ");
        assert_eq!(
            a,
            b,
            "{p}: fast and generic reports differ\n{}",
            std::fs::read_to_string(p).unwrap()
        );
    }
}

#[test]
fn fast_path_reports_equal_the_generic_route() {
    let d = dir("equal");
    let cert = d.join("cert.json");
    let mut rng = Rng(7);
    let mut n = 0;
    for k in 2..=6 {
        for case in 0..8 {
            let (grid, boxed, preload) = (case % 2 == 1, case % 4 >= 2, case >= 4);
            let text = grasp(&mut rng, k, grid, boxed, preload);
            let path = d.join(format!("k{k}-{case}.json"));
            std::fs::write(&path, &text).unwrap();
            // Files the model rejects (an unbalanced wrench, …) are skipped.
            let (_, code) = run(&["check", path.to_str().unwrap(), "--json"]);
            if code == 2 {
                continue;
            }
            same_report(&path, &cert);
            n += 1;
        }
    }
    assert!(n >= 25, "only {n} usable random grasps");
}

/// The same comparison on larger random grasps (k = 7…10: hundreds of bases, so many more
/// ties, zero determinants and record updates of the running extremes) and on grasps with
/// large denominators (entries above 2³¹: the `i128` basis loop; determinants above 2⁶³: the
/// 256-bit comparisons), each with and without preload and with wrench boxes.
#[test]
fn fast_path_reports_equal_the_generic_route_larger_and_wide() {
    let d = dir("equal-wide");
    let cert = d.join("cert.json");
    let mut rng = Rng(41);
    let (mut n, mut wide_n) = (0, 0);
    for k in 3..=10 {
        for case in 0..6 {
            let wide = case >= 4 || (k <= 5 && case >= 2);
            let (grid, boxed, preload) = (case == 1 && !wide, case % 2 == 0, case % 3 != 2);
            let text = grasp_of(&mut rng, k, grid, wide, boxed, preload);
            let path = d.join(format!("k{k}-{case}.json"));
            std::fs::write(&path, &text).unwrap();
            let (_, code) = run(&["check", path.to_str().unwrap(), "--json"]);
            if code == 2 {
                continue;
            }
            same_report(&path, &cert);
            n += 1;
            wide_n += wide as usize;
        }
    }
    assert!(
        n >= 30 && wide_n >= 10,
        "only {n} usable grasps, {wide_n} wide"
    );
}

/// The wide family really takes the fast path (entries above 2³¹ yet within its 40 bits),
/// and the fast path's counts and extreme values equal the generic sign-off's there.
#[test]
fn wide_grasps_take_the_fast_path_and_agree() {
    use polybound_signoff::{planar::fast_sign_off, sign_off, Setup};
    let mut rng = Rng(5);
    let mut checked = 0;
    for k in 3..=7 {
        let pcs: Vec<PointContact<Rational>> = (0..k)
            .map(|_| {
                let q = WIDE_DENOMINATORS[rng.range(0, 3) as usize];
                let q = |p: i64| Rational::from_i64(p) / Rational::from_i64(q);
                let n = loop {
                    let n = (rng.range(-5, 5), rng.range(-5, 5));
                    if n != (0, 0) {
                        break n;
                    }
                };
                PointContact {
                    position: [
                        q(rng.range(-1 << 34, 1 << 34)),
                        q(rng.range(-1 << 34, 1 << 34)),
                    ],
                    normal: [Rational::from_i64(n.0), Rational::from_i64(n.1)],
                }
            })
            .collect();
        let g = GraspMatrix::new(&pcs);
        let w = [0, 1, 2].map(|_| Rational::from_i64(rng.range(-3, 3)));
        if !g.balances(&w) || g.rank() != 3 {
            continue;
        }
        let s = Setup {
            grasp: g,
            friction: vec![Rational::from_i64(1) / Rational::from_i64(2); k],
            preload: None,
            wrench_vertices: vec![w],
        };
        let fast = fast_sign_off(&s).expect("entries within 40 bits: the fast path applies");
        let slow = sign_off(&s).unwrap();
        assert_eq!(fast.vertex_count, slow.vertices.len(), "k = {k}");
        for (a, b) in fast.signoff.extremes.iter().zip(&slow.extremes) {
            assert_eq!(a.min_normal, b.min_normal, "k = {k}");
            assert_eq!(a.max_tangential, b.max_tangential, "k = {k}");
        }
        assert_eq!(
            fast.signoff.evaluation.violations,
            slow.evaluation.violations
        );
        checked += 1;
    }
    assert!(checked >= 4, "only {checked} wide grasps checked");
}

#[test]
fn summary_agrees_with_the_full_report() {
    let d = dir("summary");
    let mut rng = Rng(11);
    for k in [3, 5, 8] {
        let path = d.join(format!("k{k}.json"));
        std::fs::write(&path, grasp(&mut rng, k, false, true, true)).unwrap();
        let p = path.to_str().unwrap();
        let (full, c1) = run(&["check", p, "--json"]);
        let (sum, c2) = run(&["check", p, "--json", "--summary"]);
        if c1 == 2 {
            continue;
        }
        assert_eq!(c1, c2);
        let full: serde_json::Value = serde_json::from_str(&full).unwrap();
        let sum: serde_json::Value = serde_json::from_str(&sum).unwrap();
        for key in [
            "verdict",
            "vertex_count",
            "violations",
            "min_preload_scale",
            "max_preload_scale",
        ] {
            assert_eq!(full[key], sum[key], "{key}");
        }
        for (c, e) in full["contacts"]
            .as_array()
            .unwrap()
            .iter()
            .zip(sum["extremes"].as_array().unwrap())
        {
            assert_eq!(c["min_normal_change"], e["min_normal_change"]);
            assert_eq!(c["max_tangential_change"], e["max_tangential_change"]);
        }
    }
}

#[test]
fn batch_writes_one_line_per_grasp_and_exit_codes() {
    let d = dir("batch");
    let mut rng = Rng(3);
    let mut expected = Vec::new();
    for i in 0..6 {
        let path = d.join(format!("g{i}.json"));
        std::fs::write(&path, grasp(&mut rng, 4, false, false, i % 2 == 0)).unwrap();
        let (out, code) = run(&["check", path.to_str().unwrap(), "--json"]);
        let v: serde_json::Value = if code == 2 {
            serde_json::Value::Null
        } else {
            serde_json::from_str(&out).unwrap()
        };
        expected.push((path, code, v));
    }
    let (out, code) = run(&["check", "--batch", d.to_str().unwrap()]);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), expected.len());
    for (line, (path, c, v)) in lines.iter().zip(&expected) {
        assert_eq!(line["name"], path.display().to_string());
        assert!(line["seconds"].as_f64().is_some());
        match c {
            2 => assert_eq!(line["verdict"], "error"),
            _ => {
                assert_eq!(line["verdict"], v["verdict"]);
                assert_eq!(line["min_preload_scale"], v["min_preload_scale"]);
            }
        }
    }
    let worst = expected.iter().map(|e| e.1).max().unwrap();
    assert_eq!(code, worst);
    // JSON Lines input, with one unreadable line: exit 2 and an error line.
    let jsonl = d.join("sweep.jsonl");
    let mut text = String::new();
    for (p, _, _) in &expected {
        let g: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
        text += &serde_json::to_string(&g).unwrap();
        text.push('\n');
    }
    text += "{\"contacts\": []}\n";
    std::fs::write(&jsonl, text).unwrap();
    let (out, code) = run(&["check", "--batch", jsonl.to_str().unwrap()]);
    let lines: Vec<serde_json::Value> = out
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), expected.len() + 1);
    assert_eq!(lines.last().unwrap()["verdict"], "error");
    assert_eq!(lines[0]["name"], format!("{}:1", jsonl.display()));
    assert_eq!(code, 2);
}

/// The output-sensitive stiffness witness (sweep for the tope, the LP's dual for the
/// interior point, eq. (25) with the Gram matrix split by ε) against the direct one (all
/// topes written out, the primal LP, eq. (25) from scratch): equal on every vertex of P̄(w)
/// — each basic solution — of random and degenerate grasps, failing or not.
#[test]
fn witness_equals_the_reference_witness() {
    use polybound_geometry::basic_solutions;
    use polybound_signoff::witness::{stiffness_witness, stiffness_witness_reference};
    let mut rng = Rng(23);
    let mut compared = 0;
    for k in 2..=5 {
        for case in 0..6 {
            let grid = case % 2 == 1;
            let pcs: Vec<PointContact<Rational>> = (0..k)
                .map(|_| {
                    let (px, py, n) = if grid {
                        const D: [(i64, i64); 4] = [(1, 0), (1, 1), (0, 1), (-1, 1)];
                        let d = D[rng.range(0, 3) as usize];
                        (rng.range(-2, 2), rng.range(-2, 2), d)
                    } else {
                        let n = loop {
                            let n = (rng.range(-5, 5), rng.range(-5, 5));
                            if n != (0, 0) {
                                break n;
                            }
                        };
                        (rng.range(-20, 20), rng.range(-20, 20), n)
                    };
                    PointContact {
                        position: [
                            Rational::from_i64(px),
                            Rational::from_i64(py) / Rational::from_i64(3),
                        ],
                        normal: [Rational::from_i64(n.0), Rational::from_i64(n.1)],
                    }
                })
                .collect();
            let g = GraspMatrix::new(&pcs);
            let w = [0, 1, 2].map(|_| Rational::from_i64(rng.range(-3, 3)));
            if !g.balances(&w) {
                continue;
            }
            for b in basic_solutions(&g, &w).into_iter().take(40) {
                let y = b.y.clone();
                assert_eq!(
                    stiffness_witness(&g, &y, &w),
                    stiffness_witness_reference(&g, &y, &w),
                    "k = {k}, case {case}"
                );
                compared += 1;
            }
        }
    }
    assert!(compared > 200, "only {compared} vertices compared");
}

/// The stiffness witness at many contacts: on the benchmark grasps of k = 30 and 50 the
/// failing vertex sits in a thin cell (margins ~10⁻⁶ of the largest |ḡ_j·p|), so ε must go
/// below 10⁻¹² (the first cap, which reported "found": false there): 10⁻¹⁴ and 10⁻¹³. The
/// fast path's witness equals the reference search (every tope written out, the primal LP,
/// eq. (25) from scratch per ε), and its Σ's response, recomputed by `response`, is within
/// the tolerance of the vertex.
#[test]
fn stiffness_witness_is_found_at_many_contacts() {
    use polybound_crosscheck::cases::benchmark_grasp;
    use polybound_geometry::response::response;
    use polybound_signoff::witness::stiffness_witness_reference;
    for (k, exponent) in [(30usize, 14u32), (50, 13)] {
        let (g, w): (GraspMatrix<Rational>, [Rational; 3]) =
            benchmark_grasp(k).exact().expect("rational");
        let s = polybound_signoff::Setup {
            grasp: g.clone(),
            friction: vec![Rational::new(1.into(), 2.into()); k],
            preload: None,
            wrench_vertices: vec![w.clone()],
        };
        let f = polybound_signoff::planar::fast_sign_off(&s).expect("the fast path applies");
        let worst = f
            .signoff
            .evaluation
            .worst
            .as_ref()
            .expect("the grasp fails");
        let y = &f.signoff.vertices[worst.vertex].y;
        let found = f.signoff.stiffness_witness.as_ref().expect("a witness");
        assert!(found.found(), "k = {k}: no stiffness found");
        assert_eq!(found.epsilon_exponent, Some(exponent), "k = {k}");
        assert!(exponent > 12);
        assert_eq!(found, &stiffness_witness_reference(&g, y, &w), "k = {k}");
        let sigma: Vec<Rational> = found.stiffness.clone().unwrap();
        let r = response(&g, &sigma, &w).expect("nonsingular");
        let dist = r
            .iter()
            .zip(y)
            .map(|(a, b)| (a.clone() - b).abs())
            .max()
            .unwrap();
        assert!(dist <= found.tolerance, "k = {k}");
        assert_eq!(Some(&dist), found.distance.as_ref());
    }
}
