//! Quick timing of the engines on the benchmark grasps (one iteration each):
//! `cargo run --release -p polybound-crosscheck --example scaling -- [exact|float] 3 6 10 20`
//! (both engines when neither is named); `-- stages 40` times only the O(k³) stages
//! (topes, basic solutions) of both engines.
use polybound_crosscheck::cases::benchmark_grasp;
use polybound_crosscheck::exact::Rational;
use polybound_crosscheck::float::{bound as float_bound, Tolerances};
use polybound_crosscheck::geometry::{bound, Algorithm};
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.iter().any(|a| a == "stages") {
        for k in args.iter().filter_map(|a| a.parse::<usize>().ok()) {
            stages(k);
        }
        return;
    }
    let exact = !args.iter().any(|a| a == "float");
    let float = !args.iter().any(|a| a == "exact");
    for k in args.iter().filter_map(|a| a.parse::<usize>().ok()) {
        let case = benchmark_grasp(k);
        let (gm, w) = case.exact::<Rational>().expect("rational data");
        let (fg, fw) = case.float();
        if float {
            let t = Instant::now();
            let b = float_bound(&fg, fw, &Tolerances::default()).expect("float bound");
            let s = t.elapsed().as_secs_f64();
            let held: usize = b.pieces.iter().map(|p| p.vertices.len()).sum();
            println!(
                "k={k} float: {s:.4} s, {} topes, {} pieces, {} vertices ({held} held by pieces)",
                b.topes.len(),
                b.pieces.len(),
                b.vertices.len()
            );
        }
        if exact {
            let t = Instant::now();
            let b = bound(&gm, &w, Algorithm::Basis).expect("exact bound");
            let s = t.elapsed().as_secs_f64();
            let held: usize = b.pieces.iter().map(|p| p.vertices.len()).sum();
            println!(
                "k={k} exact: {s:.4} s, {} topes, {} pieces, {} vertices ({held} held by pieces)",
                b.topes.len(),
                b.pieces.len(),
                b.vertices.len()
            );
        }
    }
}

/// Topes and basic solutions alone (no pieces), both engines.
fn stages(k: usize) {
    let case = benchmark_grasp(k);
    let (gm, w) = case.exact::<Rational>().expect("rational data");
    let (fg, fw) = case.float();
    let tol = Tolerances::default();
    let t = Instant::now();
    let ft = polybound_crosscheck::float::topes(&fg, &tol)
        .expect("float topes")
        .len();
    let a = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let fb = polybound_crosscheck::float::basic_solutions(&fg, fw, &tol)
        .expect("float bases")
        .len();
    let b = t.elapsed().as_secs_f64();
    println!("k={k} float stages: topes {a:.4} s ({ft}), basic solutions {b:.4} s ({fb})");
    let t = Instant::now();
    let et = polybound_crosscheck::geometry::topes::topes(&gm).len();
    let c = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let eb = polybound_crosscheck::geometry::basic_solutions(&gm, &w).len();
    let d = t.elapsed().as_secs_f64();
    println!("k={k} exact stages: topes {c:.4} s ({et}), basic solutions {d:.4} s ({eb})");
    println!(
        "k={k} stage ratios: topes {:.0}x, basic solutions {:.0}x, both {:.0}x",
        c / a,
        d / b,
        (c + d) / (a + b)
    );
}
