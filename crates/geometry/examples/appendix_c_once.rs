//! One timed run each of the paper's Appendix C (`appendix_c::touching_lists`) and of
//! polybound's lean basis route (`lean::lean_bound`: topes, basic solutions, every piece
//! described) on the generated grasp of benches/appendix_c.rs, for k where criterion's ten
//! samples take too long (docs/performance.md records the output).
//!
//! Run: `cargo run --release -p polybound-geometry --example appendix_c_once -- 40`.

use polybound_geometry::{appendix_c::touching_lists, lean::lean_bound};
use std::time::Instant;

#[path = "../benches/lattice/mod.rs"]
mod lattice;

fn main() {
    let k: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(40);
    let g = lattice::grasp(k);
    let w = lattice::wrench();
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
