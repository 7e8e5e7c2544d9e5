//! Criterion benchmark of the exact `bound` (default basis route) on generated rational
//! grasps at k = 3, 6, 10, 20: contacts on a lattice around the origin with small integer
//! normals pointing inward, a fixed wrench. Results are recorded in docs/performance.md.
//!
//! Run: `cargo bench --bench bound`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use polybound_geometry::{bound, Algorithm};
use std::hint::black_box;
use std::time::Duration;

#[path = "../crates/geometry/benches/lattice/mod.rs"]
mod lattice;

fn bench_bound(c: &mut Criterion) {
    let w = lattice::wrench();
    let mut group = c.benchmark_group("exact_bound");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    for k in [3usize, 6, 10, 20] {
        let g = lattice::grasp(k);
        group.bench_with_input(BenchmarkId::from_parameter(k), &g, |b, g| {
            b.iter(|| {
                black_box(
                    bound(g, &w, Algorithm::Basis)
                        .expect("balanced")
                        .vertices
                        .len(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, bench_bound);
criterion_main!(benches);
