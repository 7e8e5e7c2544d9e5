//! Criterion benchmark of the exact `bound` (default basis route) on generated rational
//! grasps at k = 3, 6, 10, 20: contacts on a lattice around the origin with small integer
//! normals pointing inward, a fixed wrench. Results are recorded in docs/performance.md.
//!
//! Run: `cargo bench --bench bound`.

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use polybound_exact::{OrderedField, Rational};
use polybound_geometry::{bound, Algorithm, GraspMatrix, PointContact};
use std::hint::black_box;
use std::time::Duration;

/// k contacts at distinct lattice points, normals roughly toward the origin (never zero).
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

fn bench_bound(c: &mut Criterion) {
    let w = [
        Rational::from_i64(1),
        Rational::from_i64(-2),
        Rational::from_i64(3),
    ];
    let mut group = c.benchmark_group("exact_bound");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    for k in [3usize, 6, 10, 20] {
        let g = grasp(k);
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
