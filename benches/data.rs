//! Benchmarks on the data a designer has (docs/performance.md, "Real data"): the generated
//! families of `polybound_crosscheck::families` — small integers, 4-decimal CAD
//! coordinates and Q(√3) in 2-D, integer and 4-decimal spheres in 3-D — each through the
//! library call the CLI command makes, from the parsed file on:
//!
//! - `check2/summary/FAMILY/K`: `check --summary` (`polybound_core::check::stream_report`);
//! - `check2/float/FAMILY/K`: `check --summary --engine float` (the mirror's stream);
//! - `check3/FAMILY/K`: `check` in 3-D, the full report with its witness (positions and
//!   stiffness) (`check_report3_with(g, true)`);
//! - `check3/float/FAMILY/K`: `check --engine float` in 3-D (`check_report3_float`: the
//!   mirror's stream, holding only the vertices its results name);
//! - `bound3/summary/FAMILY/K`: `bound --summary` in 3-D;
//! - `preload2/FAMILY/K`: `preload --json` in 2-D (`polybound_core::preload_report`: the
//!   streamed requirements, the exact LP, the streamed re-check);
//! - `bound2/json/ENGINE/FAMILY/20`: `bound --json` on either engine, streamed
//!   (`polybound_core::bound_stream::write_json`) into a writer that counts the bytes.
//!
//! After criterion, single timed runs over a range of K per family, printed as markdown
//! tables with the growth exponent p of t ∝ k^p (least squares on log–log), the bases per
//! second and the filter's failure rate (bases whose signs the f64 filter could not decide,
//! over the bases the stream visited). 3-D at k = 20 runs only with
//! `POLYBOUND_BENCH_3D20=1` (tens of seconds).
//!
//! `cargo bench --bench data` (all); a filter argument selects criterion's benchmarks as
//! usual and the tables whose name (`check2`, `check3`) it is part of.

mod support;

use criterion::Criterion;
use polybound_core::Engine;
use polybound_crosscheck::families::family;
use polybound_model::spatial::{parse_any, AnyGrasp};
use std::hint::black_box;
use std::time::{Duration, Instant};
use support::{fit, wanted};

fn file(name: &str, k: usize) -> AnyGrasp {
    let v = family(name, k, 0).expect("a known family");
    parse_any(&v.to_string()).expect("generated files parse")
}

fn planar(name: &str, k: usize) -> polybound_model::Grasp<polybound_exact::Quadratic> {
    match file(name, k) {
        AnyGrasp::Planar(g) => g,
        AnyGrasp::Spatial(_) => panic!("{name} is planar"),
    }
}

fn spatial(name: &str, k: usize) -> polybound_model::spatial::Grasp3<polybound_exact::Quadratic> {
    match file(name, k) {
        AnyGrasp::Spatial(g) => g,
        AnyGrasp::Planar(_) => panic!("{name} is spatial"),
    }
}

/// `check --summary`: the vertex count and the filter's statistics (bases, undecided).
fn summary2(g: &polybound_model::Grasp<polybound_exact::Quadratic>) -> (usize, u64, u64) {
    let (r, st) = polybound_core::check::stream_report(g, false)
        .expect("generated files are valid")
        .expect("the stream answers on generated files");
    (r.vertex_count, st.bases, st.filter_failures)
}

fn float2(g: &polybound_model::Grasp<polybound_exact::Quadratic>) -> usize {
    polybound_core::float_signoff::float_check_with(g, u64::MAX, false)
        .expect("float check")
        .report
        .vertex_count
}

fn check3(g: &polybound_model::spatial::Grasp3<polybound_exact::Quadratic>) -> usize {
    polybound_core::spatial_check::check_report3_with(g, true)
        .expect("3-D check")
        .vertex_count
}

/// 3-D `check --summary`, as [`summary2`].
fn summary3(g: &polybound_model::spatial::Grasp3<polybound_exact::Quadratic>) -> (usize, u64, u64) {
    let (r, st) =
        polybound_core::spatial_check::check_report3_streamed(g, false).expect("3-D check");
    let st = st.expect("the stream answers on generated files");
    (r.vertex_count, st.bases, st.filter_failures)
}

fn float3(g: &polybound_model::spatial::Grasp3<polybound_exact::Quadratic>) -> usize {
    polybound_core::spatial_float::check_report3_float(g)
        .expect("3-D float check")
        .vertex_count
}

/// `preload` (objective max) by the stream (`generic` false) or the vertex list.
fn preload2(g: &polybound_model::Grasp<polybound_exact::Quadratic>, generic: bool) -> bool {
    let opts = polybound_core::PreloadOptions {
        engine: polybound_core::Engine::Exact,
        objective: polybound_core::Objective::Max,
        generic,
    };
    polybound_core::preload_report(g, &opts)
        .expect("generated files are valid")
        .report
        .optimal
        .feasible
}

/// The largest 3-D grasp the float mirror is timed on in the table (it streams, memory is
/// flat; the limit is time: one pass over the C(3k, 6) bases on one core, ~1 s at k = 12).
const FLOAT3_MAX_K: usize = 12;

/// Counts what is written to it (the report's bytes), keeps nothing.
struct Count(u64);

impl std::io::Write for Count {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0 += b.len() as u64;
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// `bound --json` streamed on `engine`: the report's length in bytes.
fn bound_json(g: &polybound_model::Grasp<polybound_exact::Quadratic>, engine: Engine) -> u64 {
    let opts = polybound_core::BoundOptions {
        engine,
        ..Default::default()
    };
    let mut out = Count(0);
    polybound_core::bound_stream::write_json(g, &opts, &mut out)
        .unwrap_or_else(|_| panic!("generated files stream their bound"));
    out.0
}

fn once<T>(f: impl FnOnce() -> T) -> (f64, T) {
    let t = Instant::now();
    let out = black_box(f());
    (t.elapsed().as_secs_f64(), out)
}

fn main() {
    let mut c = Criterion::default()
        .configure_from_args()
        .sample_size(10)
        .measurement_time(Duration::from_secs(3));
    for name in ["ring-int", "ring-cad", "ring-sqrt3"] {
        for k in [50usize, 200] {
            let g = planar(name, k);
            c.bench_function(&format!("check2/summary/{name}/{k}"), |b| {
                b.iter(|| summary2(black_box(&g)))
            });
            if name != "ring-sqrt3" {
                c.bench_function(&format!("check2/float/{name}/{k}"), |b| {
                    b.iter(|| float2(black_box(&g)))
                });
            }
        }
    }
    for name in ["sphere-int", "sphere-cad"] {
        for k in [8usize, 12] {
            let g = spatial(name, k);
            c.bench_function(&format!("check3/{name}/{k}"), |b| {
                b.iter(|| check3(black_box(&g)))
            });
            c.bench_function(&format!("check3/float/{name}/{k}"), |b| {
                b.iter(|| float3(black_box(&g)))
            });
        }
        let g = spatial(name, 6);
        c.bench_function(&format!("bound3/summary/{name}/6"), |b| {
            b.iter(|| {
                polybound_core::spatial::bound_summary3(black_box(&g), None)
                    .expect("3-D bound summary")
            })
        });
    }
    for name in ["ring-int", "ring-cad", "ring-sqrt3"] {
        let g = planar(name, 20);
        c.bench_function(&format!("preload2/{name}/20"), |b| {
            b.iter(|| preload2(black_box(&g), false))
        });
    }
    for name in ["ring-int", "ring-cad", "ring-sqrt3"] {
        let g = planar(name, 20);
        for (engine, label) in [(Engine::Exact, "exact"), (Engine::Float, "float")] {
            c.bench_function(&format!("bound2/json/{label}/{name}/20"), |b| {
                b.iter(|| bound_json(black_box(&g), engine))
            });
        }
    }
    if wanted("bound2") {
        println!(
            "\n| family | k | exact (s) | float (s) | exact/float | report (bytes) |\n|---|---|---|---|---|---|"
        );
        for name in ["ring-int", "ring-cad", "ring-sqrt3"] {
            let (mut pe, mut pf) = (Vec::new(), Vec::new());
            for k in [8usize, 12, 16, 20] {
                let g = planar(name, k);
                let (te, bytes) = once(|| bound_json(&g, Engine::Exact));
                let (tf, _) = once(|| bound_json(&g, Engine::Float));
                println!(
                    "| {name} | {k} | {te:.3} | {tf:.3} | {:.1} | {bytes} |",
                    te / tf
                );
                pe.push((k, te));
                pf.push((k, tf));
            }
            println!(
                "| {name} | growth exponent | {:.2} | {:.2} | | |",
                fit(&pe),
                fit(&pf)
            );
        }
    }
    if wanted("preload2") {
        println!(
            "\n| family | k | preload (s) | listed route (s) | listed/stream |\n|---|---|---|---|---|"
        );
        for name in ["ring-int", "ring-cad", "ring-sqrt3"] {
            let mut pts = Vec::new();
            for k in [10usize, 20, 30, 40] {
                let g = planar(name, k);
                let (t, _) = once(|| preload2(&g, false));
                // The listed route holds every vertex and evaluates the optimum on each:
                // minutes past k = 20 on decimal data.
                let listed = if k <= 20 {
                    let (tg, _) = once(|| preload2(&g, true));
                    format!("{tg:.3} | {:.1}", tg / t)
                } else {
                    "— | —".to_string()
                };
                println!("| {name} | {k} | {t:.3} | {listed} |");
                pts.push((k, t));
            }
            println!("| {name} | growth exponent | {:.2} | | |", fit(&pts));
        }
    }
    if wanted("check2") {
        println!(
            "\n| family | k | check --summary (s) | bases | bases/s | filter failures |\n|---|---|---|---|---|---|"
        );
        for name in ["bench", "ring-int", "ring-cad", "ring-sqrt3"] {
            let mut pts = Vec::new();
            for k in [10usize, 25, 50, 100, 200] {
                let g = planar(name, k);
                let (t, (_, bases, failed)) = once(|| summary2(&g));
                println!(
                    "| {name} | {k} | {t:.4} | {bases} | {:.3e} | {:.2e} |",
                    bases as f64 / t,
                    failed as f64 / bases.max(1) as f64
                );
                pts.push((k, t));
            }
            println!("| {name} | growth exponent | {:.2} | | | |", fit(&pts));
        }
    }
    if wanted("check3") {
        println!(
            "\n| family | k | check (s) | float (s) | exact/float | check --summary (s) | bases | bases/s | filter failures |\n|---|---|---|---|---|---|---|---|---|"
        );
        let big = std::env::var_os("POLYBOUND_BENCH_3D20").is_some();
        for name in ["sphere-int", "sphere-cad"] {
            let mut pts = Vec::new();
            let ks: &[usize] = if big {
                &[6, 8, 10, 12, 16, 20]
            } else {
                &[6, 8, 10, 12]
            };
            for &k in ks {
                let g = spatial(name, k);
                let (t, _) = once(|| check3(&g));
                let float = if k <= FLOAT3_MAX_K {
                    let (tf, _) = once(|| float3(&g));
                    format!("{tf:.4} | {:.3}", t / tf)
                } else {
                    "— | —".to_string()
                };
                let (ts, (_, bases, failed)) = once(|| summary3(&g));
                println!(
                    "| {name} | {k} | {t:.4} | {float} | {ts:.4} | {bases} | {:.3e} | {:.2e} |",
                    bases as f64 / ts,
                    failed as f64 / bases.max(1) as f64
                );
                pts.push((k, t));
            }
            println!(
                "| {name} | growth exponent | {:.2} | | | | | | |",
                fit(&pts)
            );
        }
    }
    c.final_summary();
}
