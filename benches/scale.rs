//! Scale benchmarks (docs/scale.md): the streaming integer `check` path for one wrench, the
//! integer tope enumeration with its fitted growth exponent, and the paper's algorithm
//! (`Algorithm::Simplex`) against the default (`Algorithm::Basis`).
//!
//! `cargo bench --bench scale` — criterion for k = 10 and 50 (check summary, with positions)
//! and k = 10, 50, 100, 200 (the full failing report with its stiffness witness: the scale
//! targets, whose status docs/scale.md records, are k = 50 under 50 ms and k = 200 under
//! 1 s; and the float mirror's streaming sign-off of the same report, `check/float/K`, for
//! the exact/float ratio); single timed iterations for k = 10…200 (check) and the tope
//! sweep over k = 10…400 (the count alone, O(k² log k), and every tope written out),
//! printed as markdown tables with t ∝ k^p fitted by least squares on log–log; the paper's
//! algorithm against the default for k = 2…4 (5 with `POLYBOUND_BENCH_PAPER5=1`: minutes per
//! run).
//!
//! A filter argument (`cargo bench --bench scale -- check`) selects criterion's benchmarks
//! as usual and also skips the tables whose name (`check`, `topes`, `paper`) it is not
//! part of.

mod support;

use criterion::Criterion;
use polybound_crosscheck::cases::benchmark_grasp;
use polybound_crosscheck::exact::Rational;
use polybound_crosscheck::float::signoff::stream::fast_sign_off as float_fast_sign_off;
use polybound_crosscheck::float::signoff::FloatSetup;
use polybound_crosscheck::float::Tolerances;
use polybound_crosscheck::geometry::topes::{tope_count, topes};
use polybound_crosscheck::geometry::{bound, Algorithm, GraspMatrix};
use polybound_signoff::planar::{fast_sign_off_with, FastOptions};
use polybound_signoff::Setup;
use std::hint::black_box;
use std::time::{Duration, Instant};
use support::{fit, wanted};

fn setup(k: usize) -> Setup<Rational> {
    let case = benchmark_grasp(k);
    let (g, w): (GraspMatrix<Rational>, [Rational; 3]) = case.exact().expect("rational");
    let half = Rational::new(1.into(), 2.into());
    Setup {
        grasp: g,
        friction: vec![half; k],
        preload: None,
        wrench_vertices: vec![w],
    }
}

fn float_setup(k: usize) -> FloatSetup {
    let (grasp, w) = benchmark_grasp(k).float();
    FloatSetup {
        grasp,
        friction: vec![0.5; k],
        preload: None,
        wrench_vertices: vec![w],
    }
}

const SUMMARY: FastOptions = FastOptions {
    witness: false,
    positions: false,
    requirements: false,
};
const POSITIONS: FastOptions = FastOptions {
    witness: false,
    positions: true,
    requirements: false,
};

fn once<T>(f: impl FnOnce() -> T) -> f64 {
    let t = Instant::now();
    black_box(f());
    t.elapsed().as_secs_f64()
}

fn main() {
    let mut c = Criterion::default()
        .configure_from_args()
        .sample_size(10)
        .measurement_time(Duration::from_secs(3));
    for k in [10usize, 50] {
        let s = setup(k);
        c.bench_function(&format!("check/summary/{k}"), |b| {
            b.iter(|| {
                fast_sign_off_with(black_box(&s), SUMMARY)
                    .unwrap()
                    .unwrap()
                    .vertex_count
            })
        });
        c.bench_function(&format!("check/positions/{k}"), |b| {
            b.iter(|| {
                fast_sign_off_with(black_box(&s), POSITIONS)
                    .unwrap()
                    .unwrap()
                    .vertex_count
            })
        });
    }
    let check_tables = wanted("check");
    println!("\n| k | check summary (s) | check with positions (s) |\n|---|---|---|");
    let mut pts = Vec::new();
    for k in [10usize, 25, 50, 100, 200]
        .into_iter()
        .filter(|_| check_tables)
    {
        let s = setup(k);
        let a = once(|| {
            fast_sign_off_with(&s, SUMMARY)
                .unwrap()
                .unwrap()
                .vertex_count
        });
        let b = once(|| {
            fast_sign_off_with(&s, POSITIONS)
                .unwrap()
                .unwrap()
                .vertex_count
        });
        println!("| {k} | {a:.4} | {b:.4} |");
        pts.push((k, a));
    }
    if check_tables {
        println!("check (summary) growth exponent: {:.2}", fit(&pts));
    }
    let full = FastOptions::default();
    for k in [10usize, 50, 100, 200] {
        let s = setup(k);
        c.bench_function(&format!("check/full/{k}"), |b| {
            b.iter(|| {
                fast_sign_off_with(black_box(&s), full)
                    .unwrap()
                    .unwrap()
                    .vertex_count
            })
        });
        // The float mirror's streaming sign-off on the same grasp (rounded to f64), the
        // same full report (witness and vertex positions): the target (docs/scale.md) is
        // exact within 5× of it at k = 50.
        let fs = float_setup(k);
        let tol = Tolerances::default();
        c.bench_function(&format!("check/float/{k}"), |b| {
            b.iter(|| {
                float_fast_sign_off(black_box(&fs), &tol)
                    .unwrap()
                    .expect("the streaming path answers on the benchmark grasps")
                    .vertex_count
            })
        });
    }
    println!("\n| k | check, full report with witness (s) |\n|---|---|");
    for k in [50usize, 100, 200].into_iter().filter(|_| check_tables) {
        let s = setup(k);
        let a = once(|| fast_sign_off_with(&s, full).unwrap().unwrap().vertex_count);
        println!("| {k} | {a:.4} |");
    }
    if !wanted("topes") {
        return paper_table(&mut c);
    }
    println!("\n| k | topes | count only (s) | all written out (s) |\n|---|---|---|---|");
    let (mut pc, mut pw) = (Vec::new(), Vec::new());
    for k in [10usize, 20, 40, 80, 160, 200, 400] {
        let s = setup(k);
        let mut count = 0;
        let mut listed = 0;
        // the best of three: the machine is shared
        let tc = (0..3)
            .map(|_| once(|| count = tope_count(&s.grasp)))
            .fold(f64::MAX, f64::min);
        let tw = once(|| listed = topes(&s.grasp).len());
        assert_eq!(count, listed);
        println!("| {k} | {count} | {tc:.5} | {tw:.4} |");
        pc.push((k, tc));
        pw.push((k, tw));
    }
    println!(
        "tope count growth exponent: {:.2}; all topes written out: {:.2}",
        fit(&pc),
        fit(&pw)
    );
    paper_table(&mut c);
}

/// The paper's algorithm against the default (if wanted), then criterion's summary.
fn paper_table(c: &mut Criterion) {
    if !wanted("paper") {
        return c.final_summary();
    }
    println!("\n| k | basis (s) | paper/simplex (s) | ratio |\n|---|---|---|---|");
    let mut ks = vec![2usize, 3, 4];
    if std::env::var_os("POLYBOUND_BENCH_PAPER5").is_some() {
        ks.push(5);
    }
    for k in ks {
        let s = setup(k);
        let w = &s.wrench_vertices[0];
        let a = once(|| bound(&s.grasp, w, Algorithm::Basis).unwrap().vertices.len());
        let b = once(|| {
            bound(&s.grasp, w, Algorithm::Simplex)
                .unwrap()
                .vertices
                .len()
        });
        println!("| {k} | {a:.4} | {b:.4} | {:.1} |", b / a);
    }
    c.final_summary();
}
