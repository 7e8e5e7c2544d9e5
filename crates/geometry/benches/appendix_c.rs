//! The paper's Appendix C (`appendix_c::touching_lists`: topes, one LP per tope, 2k LPs
//! per occupied tope; lists of touching hyperplanes, no vertices) against polybound's
//! basis route (`bound(…, Algorithm::Basis)`: pieces, true facets and vertices), on the
//! generated grasps of benches/bound.rs, k = 5, 10, 20. k = 40 takes minutes per
//! run for Appendix C, too long for criterion's ten samples: `examples/appendix_c_once.rs`
//! times one run of each there. Results: docs/performance.md.
//!
//! Run: `cargo bench -p polybound-geometry --bench appendix_c`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use polybound_geometry::{appendix_c::touching_lists, bound, lean::lean_bound, Algorithm};
use std::hint::black_box;
use std::time::Duration;

mod lattice;

fn bench(c: &mut Criterion) {
    let w = lattice::wrench();
    let mut group = c.benchmark_group("appendix_c_vs_basis");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(200))
        .measurement_time(Duration::from_secs(2));
    for k in [5usize, 10, 20] {
        let g = lattice::grasp(k);
        group.bench_with_input(BenchmarkId::new("appendix_c", k), &g, |b, g| {
            b.iter(|| black_box(touching_lists(g, &w).len()))
        });
        group.bench_with_input(BenchmarkId::new("basis_bound", k), &g, |b, g| {
            b.iter(|| {
                black_box(
                    bound(g, &w, Algorithm::Basis)
                        .expect("balanced")
                        .vertices
                        .len(),
                )
            })
        });
        group.bench_with_input(BenchmarkId::new("basis_lean_bound", k), &g, |b, g| {
            b.iter(|| black_box(lean_bound(g, &w).expect("balanced").pieces.len()))
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
