//! Exact engine vs float mirror on the same generated grasps
//! (`polybound_crosscheck::cases::benchmark_grasp(k)`: generic rational data, one fixed
//! seed per k), as ratios measured in one run. Recorded in `docs/performance.md`.
//!
//! `cargo bench --bench engines` (about a quarter of an hour on a 2-core machine):
//! - `bound/{exact,float}/K` for K = 3, 6, 10, 20: the whole `bound` (topes, basic
//!   solutions, pieces, facets, vertices). From k = 6 on one exact iteration takes from
//!   0.4 s to ~36 s (k = 20), so those use flat sampling, criterion's minimum
//!   `sample_size(10)` and a short measurement time (criterion then runs the 10 samples
//!   of one iteration each, however long that takes);
//! - k = 40: the whole `bound` does not fit in this machine's 23 GB for either engine
//!   (the pieces hold ~k⁵ vertex copies: 28 416 at k = 10, 916 002 at k = 20, so ~3·10⁷
//!   at k = 40, ~20 GB as f64 alone), so at k = 20 and 40 the benchmark also times the
//!   O(k³) stages alone, topes and basic solutions (`stages/{exact,float}/K`), same
//!   sampling.
//!
//! Before measuring, each k checks that the engines find the same number of vertices.
//! At the end the bench prints the machine, the date, a markdown table (k, exact, float,
//! ratio) of criterion's median estimates from this run, and the fitted growth exponents
//! t ∝ k^p.

use criterion::{BenchmarkId, Criterion, SamplingMode};
use polybound_crosscheck::cases::benchmark_grasp;
use polybound_crosscheck::exact::Rational;
use polybound_crosscheck::float::{bound as float_bound, FloatGrasp, Tolerances};
use polybound_crosscheck::geometry::{bound, Algorithm, GraspMatrix};
use std::hint::black_box;
use std::path::PathBuf;
use std::time::Duration;

const BOUND_KS: [usize; 4] = [3, 6, 10, 20];
const STAGE_KS: [usize; 2] = [20, 40];

struct Data {
    exact: GraspMatrix<Rational>,
    w: [Rational; 3],
    float: FloatGrasp,
    fw: [f64; 3],
}

fn data(k: usize) -> Data {
    let case = benchmark_grasp(k);
    let (exact, w) = case
        .exact::<Rational>()
        .expect("benchmark grasps are rational");
    let (float, fw) = case.float();
    Data {
        exact,
        w,
        float,
        fw,
    }
}

fn run_exact(d: &Data) -> usize {
    bound(&d.exact, &d.w, Algorithm::Basis)
        .expect("benchmark grasps balance every wrench")
        .vertices
        .len()
}

fn run_float(d: &Data) -> usize {
    float_bound(&d.float, d.fw, &Tolerances::default())
        .expect("benchmark grasps are valid")
        .vertices
        .len()
}

fn criterion_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("target"))
        .join("criterion")
}

/// Topes and basic solutions of the exact engine (counts, so nothing is optimised away).
fn stages_exact(d: &Data) -> usize {
    polybound_crosscheck::geometry::topes::topes(&d.exact).len()
        + polybound_crosscheck::geometry::basic_solutions(&d.exact, &d.w).len()
}

fn stages_float(d: &Data) -> usize {
    let tol = Tolerances::default();
    polybound_crosscheck::float::topes(&d.float, &tol)
        .expect("benchmark grasps are valid")
        .len()
        + polybound_crosscheck::float::basic_solutions(&d.float, d.fw, &tol)
            .expect("benchmark grasps are valid")
            .len()
}

/// Sampling for a benchmark whose one iteration takes about `seconds`: criterion's
/// defaults below 50 ms, else flat sampling with its minimum of 10 samples and a
/// measurement time that the 10 iterations exceed anyway (criterion warns and runs them).
fn configure(
    group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    seconds: f64,
) {
    group.warm_up_time(Duration::from_millis(500));
    if seconds < 0.05 {
        group.sampling_mode(SamplingMode::Auto);
        group.sample_size(20);
        group.measurement_time(Duration::from_secs(3));
    } else {
        group.sampling_mode(SamplingMode::Flat);
        group.sample_size(10);
        group.measurement_time(Duration::from_secs(5));
    }
}

fn engines(c: &mut Criterion) {
    let mut group = c.benchmark_group("bound");
    for k in BOUND_KS {
        let d = data(k);
        // Seconds per exact iteration seen in trial runs (release, this machine).
        let exact_seconds = match k {
            3 => 0.04,
            6 => 0.4,
            10 => 2.2,
            _ => 36.0,
        };
        let float_seconds = match k {
            3 | 6 => 0.002,
            10 => 0.06,
            _ => 3.1,
        };
        assert_eq!(
            run_exact(&d),
            run_float(&d),
            "k = {k}: the engines disagree"
        );
        configure(&mut group, exact_seconds);
        group.bench_with_input(BenchmarkId::new("exact", k), &d, |b, d| {
            b.iter(|| black_box(run_exact(black_box(d))))
        });
        configure(&mut group, float_seconds);
        group.bench_with_input(BenchmarkId::new("float", k), &d, |b, d| {
            b.iter(|| black_box(run_float(black_box(d))))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("stages");
    for k in STAGE_KS {
        let d = data(k);
        assert_eq!(
            stages_exact(&d),
            stages_float(&d),
            "k = {k}: the engines find different tope + basis counts"
        );
        configure(&mut group, if k >= 40 { 8.0 } else { 1.0 });
        group.bench_with_input(BenchmarkId::new("exact", k), &d, |b, d| {
            b.iter(|| black_box(stages_exact(black_box(d))))
        });
        configure(&mut group, 0.1);
        group.bench_with_input(BenchmarkId::new("float", k), &d, |b, d| {
            b.iter(|| black_box(stages_float(black_box(d))))
        });
    }
    group.finish();
}

/// Criterion's median estimate (seconds) of `<group>/<engine>/<k>` from this run.
fn criterion_median(group: &str, engine: &str, k: usize) -> Option<f64> {
    let path = criterion_dir()
        .join(group)
        .join(engine)
        .join(k.to_string())
        .join("new")
        .join("estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let v: serde_json::Value = serde_json::from_str(&text).ok()?;
    Some(v["median"]["point_estimate"].as_f64()? * 1e-9)
}

fn human(t: f64) -> String {
    if t >= 1.0 {
        format!("{t:.2} s")
    } else if t >= 1e-3 {
        format!("{:.2} ms", t * 1e3)
    } else {
        format!("{:.1} µs", t * 1e6)
    }
}

/// Least-squares slope of log t against log k.
fn exponent(points: &[(usize, f64)]) -> f64 {
    let n = points.len() as f64;
    let xs: Vec<f64> = points.iter().map(|(k, _)| (*k as f64).ln()).collect();
    let ys: Vec<f64> = points.iter().map(|(_, t)| t.ln()).collect();
    let (mx, my) = (xs.iter().sum::<f64>() / n, ys.iter().sum::<f64>() / n);
    let sxy: f64 = xs.iter().zip(&ys).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = xs.iter().map(|x| (x - mx) * (x - mx)).sum();
    sxy / sxx
}

/// YYYY-MM-DD HH:MM UTC from the system clock (civil-from-days, Howard Hinnant).
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs()) as i64;
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02} {:02}:{:02} UTC",
        rem / 3600,
        rem % 3600 / 60
    )
}

fn proc_field(file: &str, key: &str) -> String {
    std::fs::read_to_string(file)
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with(key))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "unknown".into())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let bench_mode = args.iter().any(|a| a == "--bench");
    start_time();
    let started = utc_now();
    let load_before = load();

    let mut c = Criterion::default()
        .output_directory(&criterion_dir())
        .configure_from_args();
    engines(&mut c);
    c.final_summary();
    if !bench_mode {
        return; // `cargo test --benches`: criterion ran each benchmark once; no timings.
    }

    // Estimates of this run only: a filtered run leaves older estimates on disk, so keep
    // those written after the run started.
    let fresh = |group: &str, engine: &str, k: usize| -> Option<f64> {
        let path = criterion_dir()
            .join(group)
            .join(engine)
            .join(k.to_string())
            .join("new")
            .join("estimates.json");
        let modified = std::fs::metadata(&path).ok()?.modified().ok()?;
        (modified >= start_time()).then(|| criterion_median(group, engine, k))?
    };
    let table = |group: &str, ks: &[usize]| -> Vec<(usize, f64, f64)> {
        ks.iter()
            .filter_map(|&k| Some((k, fresh(group, "exact", k)?, fresh(group, "float", k)?)))
            .collect()
    };
    let rows = table("bound", &BOUND_KS);
    let stage_rows = table("stages", &STAGE_KS);

    println!();
    println!(
        "machine: {} CPU(s) available, {}, MemTotal {}",
        nproc(),
        proc_field("/proc/cpuinfo", "model name"),
        proc_field("/proc/meminfo", "MemTotal")
    );
    println!(
        "run: started {started}, finished {}; load average before {load_before}, after {}",
        utc_now(),
        load()
    );
    println!();
    println!("whole `bound` (criterion medians):");
    println!();
    println!("| k | exact | float | exact / float |");
    println!("|---|---|---|---|");
    for (k, e, f) in &rows {
        println!("| {k} | {} | {} | {:.1}× |", human(*e), human(*f), e / f);
    }
    if !stage_rows.is_empty() {
        println!();
        println!("topes + basic solutions only (no pieces; criterion medians):");
        println!();
        println!("| k | exact | float | exact / float |");
        println!("|---|---|---|---|");
        for (k, e, f) in &stage_rows {
            println!("| {k} | {} | {} | {:.1}× |", human(*e), human(*f), e / f);
        }
    }
    if rows.len() >= 2 {
        let pe: Vec<(usize, f64)> = rows.iter().map(|r| (r.0, r.1)).collect();
        let pf: Vec<(usize, f64)> = rows.iter().map(|r| (r.0, r.2)).collect();
        println!();
        println!(
            "fitted growth t ∝ k^p over k = {:?}: exact p = {:.2}, float p = {:.2}",
            rows.iter().map(|r| r.0).collect::<Vec<_>>(),
            exponent(&pe),
            exponent(&pf)
        );
    }
}

/// When this process started (estimates older than this are from an earlier run).
fn start_time() -> std::time::SystemTime {
    static START: std::sync::OnceLock<std::time::SystemTime> = std::sync::OnceLock::new();
    *START.get_or_init(std::time::SystemTime::now)
}

fn nproc() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}
