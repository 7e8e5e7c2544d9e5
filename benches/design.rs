//! `polybound design` on the bundled design files (docs/design.md, docs/performance.md):
//! planar, 20 candidates choose 5 (15 504 layouts, 4-decimal CAD coordinates), and
//! three-dimensional, the block fixture's 16 sites choose 6 (8 008 layouts, decimal
//! coordinates) and the cube's 6 face sites choose 4 (15 layouts), exhaustive and certified.
//! `cargo bench --bench design` (the 3-D block alone: `-- block`).

use criterion::{criterion_group, criterion_main, Criterion};
use polybound_core::design::{search, DesignOptions};
use polybound_core::Objective;
use polybound_model::design::parse_design;
use std::time::Duration;

fn load(name: &str) -> polybound_model::design::Design {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("designs")
        .join(name);
    parse_design(&std::fs::read_to_string(path).unwrap()).unwrap()
}

fn bench(c: &mut Criterion) {
    let opts = DesignOptions {
        objective: Objective::Max,
        top: 5,
        heuristic: false,
    };
    let mut g = c.benchmark_group("design");
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    for name in [
        "plate-20-choose-5.json",
        "plate-10-choose-4.json",
        "block-16-choose-6.json",
        "cube-6-choose-4.json",
    ] {
        let d = load(name);
        g.bench_function(name.trim_end_matches(".json"), |b| {
            b.iter(|| search(&d, &opts).unwrap())
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
