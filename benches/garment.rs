//! Criterion benchmarks of the garment model: one folded state (h_m) and the 60-state
//! physics path of the towel (0.59 m garment folded in half, L = 0.295 m, eta = 5.8e4).
//! Run: `cargo bench --bench garment`.

use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::garment::{hm, PhysicsPath, Strip};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let towel = Strip::new(0.59, 1.0, 1e-3).unwrap();
    // Warm the one-time universal seed (computed once per process).
    let _ = hm(5.8e4, &towel).unwrap();
    c.bench_function("garment/hm towel eta 5.8e4", |b| {
        b.iter(|| hm(black_box(5.8e4), &towel).unwrap())
    });
    let mut g = c.benchmark_group("garment/path");
    g.sample_size(30);
    g.bench_function("physics towel 60 states eta 5.8e4", |b| {
        b.iter(|| PhysicsPath::solve(&towel, black_box(5.8e4), 0.0, 60).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
