//! `bound --summary` (counts and extremes by the streaming integer path, or from the basic
//! solutions in the field) against the full `bound --json` report: the same tope count, the
//! vertex count equal to the length of the vertex list, and per coordinate the least and
//! greatest value equal to the extremes over that list — on random grasps in general
//! position, degenerate grids and a Q(√2) file; and the size guard's exit code and message.

use crate::support;

use polybound_exact::{parse_number, Quadratic};
use std::process::Command;
use support::{scratch_dir, BIN};

fn run(args: &[&str]) -> (String, String, i32) {
    let o = Command::new(BIN).args(args).output().unwrap();
    (
        String::from_utf8(o.stdout).unwrap(),
        String::from_utf8(o.stderr).unwrap(),
        o.status.code().unwrap(),
    )
}

fn value(v: &serde_json::Value) -> Quadratic {
    parse_number(v.as_str().unwrap()).unwrap().value
}

struct Rng(u64);
impl Rng {
    fn range(&mut self, lo: i64, hi: i64) -> i64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        lo + ((self.0 >> 33) % (hi - lo + 1) as u64) as i64
    }
}

fn file(rng: &mut Rng, k: usize, family: u8) -> String {
    let contacts: Vec<String> = (0..k)
        .map(|_| {
            let (p, n) = match family {
                0 => (
                    [
                        format!("{}/{}", rng.range(-20, 20), rng.range(1, 4)),
                        format!("{}", rng.range(-9, 9)),
                    ],
                    loop {
                        let n = (rng.range(-5, 5), rng.range(-5, 5));
                        if n != (0, 0) {
                            break [n.0.to_string(), n.1.to_string()];
                        }
                    },
                ),
                1 => {
                    const D: [(i64, i64); 4] = [(1, 0), (1, 1), (0, 1), (-1, 1)];
                    let d = D[rng.range(0, 3) as usize];
                    (
                        [rng.range(-2, 2).to_string(), rng.range(-2, 2).to_string()],
                        [d.0.to_string(), d.1.to_string()],
                    )
                }
                _ => {
                    let s = ["sqrt(2)/2", "-sqrt(2)/2", "1", "0"];
                    let i = rng.range(0, 2) as usize;
                    (
                        [rng.range(-3, 3).to_string(), rng.range(-3, 3).to_string()],
                        [
                            s[i].to_string(),
                            s[(i + 1 + rng.range(0, 1) as usize) % 4].to_string(),
                        ],
                    )
                }
            };
            format!(
                r#"{{"position": ["{}", "{}"], "normal": ["{}", "{}"]}}"#,
                p[0], p[1], n[0], n[1]
            )
        })
        .collect();
    format!(
        r#"{{"contacts": [{}], "wrench": ["{}", "{}", "{}"]}}"#,
        contacts.join(", "),
        rng.range(-3, 3),
        rng.range(-3, 3),
        rng.range(-3, 3)
    )
}

#[test]
fn summary_equals_the_full_report() {
    let d = scratch_dir("scale-summary");
    let mut rng = Rng(5);
    let mut compared = 0;
    for k in 2..=5 {
        for family in 0u8..3 {
            for case in 0..3 {
                let path = d.join(format!("k{k}-{family}-{case}.json"));
                std::fs::write(&path, file(&mut rng, k, family)).unwrap();
                let p = path.to_str().unwrap();
                let (full, _, c1) = run(&["bound", p, "--json"]);
                let (sum, _, c2) = run(&["bound", p, "--json", "--summary"]);
                assert_eq!(c1, c2, "{p}");
                if c1 != 0 {
                    continue; // a file the model rejects, or an unbalanced wrench
                }
                let full: serde_json::Value = serde_json::from_str(&full).unwrap();
                let sum: serde_json::Value = serde_json::from_str(&sum).unwrap();
                for key in [
                    "topes",
                    "rank",
                    "kernel_dimension",
                    "min_norm_solution",
                    "field",
                ] {
                    assert_eq!(full[key], sum[key], "{p}: {key}");
                }
                let vs = full["vertices"].as_array().unwrap();
                assert_eq!(
                    sum["vertex_count"].as_u64().unwrap() as usize,
                    vs.len(),
                    "{p}"
                );
                for j in 0..2 * k {
                    let col: Vec<Quadratic> = vs.iter().map(|v| value(&v[j])).collect();
                    let lo = col.iter().min().unwrap();
                    let hi = col.iter().max().unwrap();
                    assert_eq!(&value(&sum["min"][j]), lo, "{p}: min of coordinate {j}");
                    assert_eq!(&value(&sum["max"][j]), hi, "{p}: max of coordinate {j}");
                }
                compared += 1;
            }
        }
    }
    assert!(compared >= 25, "only {compared} files compared");
}

/// k = 200 in general position: C(400, 3) = 10 586 800 vertices of 400 coordinates, far
/// more than any machine holds as a report; `bound` refuses with exit 2 and points to
/// `--summary`, which answers.
#[test]
fn size_guard_refuses_a_report_that_cannot_fit() {
    let d = scratch_dir("scale-guard");
    let mut rng = Rng(9);
    let contacts: Vec<String> = (0..200)
        .map(|_| {
            format!(
                r#"{{"position": ["{}/997", "{}/991"], "normal": ["{}/13", "1"]}}"#,
                rng.range(-1000, 1000),
                rng.range(-1000, 1000),
                rng.range(-13, 13)
            )
        })
        .collect();
    let path = d.join("k200.json");
    std::fs::write(
        &path,
        format!(
            r#"{{"contacts": [{}], "wrench": ["1", "2", "3"]}}"#,
            contacts.join(", ")
        ),
    )
    .unwrap();
    let p = path.to_str().unwrap();
    let (out, err, code) = run(&["bound", p]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("k200.json: contacts:") && err.contains("--summary"),
        "{err}"
    );
    assert!(err.contains("× 400 × "), "{err}");
    // The streamed JSON report holds the vertices once — still far beyond memory here.
    let (out, err, code) = run(&["bound", p, "--json"]);
    assert_eq!(code, 2);
    assert!(out.is_empty());
    assert!(
        err.contains("k200.json: contacts:")
            && err.contains("vertices of P̄ with 400 coordinates each")
            && err.contains(&format!(
                "× 400 × {} bytes",
                std::mem::size_of::<polybound_exact::Rational>()
            )),
        "{err}"
    );
    let (out, _, code) = run(&["bound", p, "--summary", "--json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["contacts"], 200);
    assert_eq!(v["min"].as_array().unwrap().len(), 400);
}

/// `--algorithm simplex` holds every piece's vertex list; with little memory available
/// (`POLYBOUND_AVAILABLE_MEMORY`) it is refused from the exact count of those entries,
/// while the basis route, written piece by piece (readable or `--json`), still answers —
/// with the very bytes the simplex route prints when memory allows (the two routes give the
/// same pieces; the streamed text is compared with the in-memory one in
/// tests/bound_text_stream.rs).
#[test]
fn in_memory_report_is_refused_from_its_entry_count_and_the_stream_answers() {
    let p = "fixtures/paper/example3.json";
    let run_with = |memory: &str, args: &[&str]| {
        Command::new(BIN)
            .args(["bound", p])
            .args(args)
            .env("POLYBOUND_AVAILABLE_MEMORY", memory)
            .output()
            .unwrap()
    };
    let out = run_with("40000", &["--algorithm", "simplex"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    // Example 3 (k = 3, in Q(√3)), half of 40 000 bytes = 20 000 allowed, 139 bytes per
    // held value in the in-memory report: the C(6, 3) = 20 bases × 6 values fit (16 680),
    // the bound #topes × #bases ≤ 32 × 20 entries does not, so the entries are counted: the
    // 6 pieces list 36 vertices in all (tests/snapshots' Example 3 report), 36 × 6 × 139 =
    // 30 024 bytes > 20 000.
    assert!(
        err.contains("example3.json: contacts: the in-memory report (--algorithm simplex) would hold 36 vertex entries"),
        "{err}"
    );
    assert!(err.contains("drop --algorithm simplex"), "{err}");
    // The streamed readable report holds at most 20 vertices × 6 values × 114 bytes =
    // 13 680 bytes < 20 000: it answers.
    let streamed = run_with("40000", &[]);
    assert_eq!(
        streamed.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&streamed.stderr)
    );
    let in_memory = run_with("2000000", &["--algorithm", "simplex"]);
    assert_eq!(in_memory.status.code(), Some(0));
    assert_eq!(
        String::from_utf8_lossy(&streamed.stdout),
        String::from_utf8_lossy(&in_memory.stdout)
    );
    let json = run_with("40000", &["--json"]);
    assert_eq!(
        json.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&json.stderr)
    );
}
