//! One timed run each of the paper's Appendix C (`appendix_c::touching_lists`) and of
//! polybound's lean basis route (`lean::lean_bound`: topes, basic solutions, every piece
//! described) on the generated grasp of benches/appendix_c.rs, for k where criterion's ten
//! samples take too long (docs/performance.md records the output).
//!
//! Run: `cargo run --release -p polybound-geometry --example appendix_c_once -- 40`.

use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{appendix_c::touching_lists, lean::lean_bound, GraspMatrix, PointContact};
use std::time::Instant;

fn grasp(k: usize) -> GraspMatrix<Rational> {
    let r = |v: i64| Rational::from_i64(v);
    let contacts: Vec<PointContact<Rational>> = (0..k as i64)
        .map(|i| {
            let (x, y) = ((i * 7) % 11 - 5, (i * 3) % 13 - 6);
            let (nx, ny) = (
                -x.signum() * (1 + i % 3),
                -y.signum() * (1 + i % 2) + i64::from(x == 0 && y == 0),
            );
            let (nx, ny) = if nx == 0 && ny == 0 { (1, 1) } else { (nx, ny) };
            PointContact {
                position: [r(x), r(y)],
                normal: [r(nx), r(ny)],
            }
        })
        .collect();
    GraspMatrix::new(&contacts)
}

fn main() {
    let k: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(40);
    let g = grasp(k);
    let w = [
        Rational::from_i64(1),
        Rational::from_i64(-2),
        Rational::from_i64(3),
    ];
    let t = Instant::now();
    let lean = lean_bound(&g, &w).expect("balanced");
    // Milliseconds as integers: this crate holds no floating point, even in examples.
    let lean_ms = t.elapsed().as_millis().max(1);
    println!(
        "k = {k}: lean basis route {lean_ms} ms ({} topes, {} pieces, {} vertices)",
        lean.topes.len(),
        lean.pieces.len(),
        lean.vertices.len()
    );
    let t = Instant::now();
    let lists = touching_lists(&g, &w);
    let paper_ms = t.elapsed().as_millis();
    println!(
        "k = {k}: Appendix C {paper_ms} ms ({} occupied topes); ratio {}.{}",
        lists.len(),
        paper_ms / lean_ms,
        paper_ms * 10 / lean_ms % 10
    );
}
