//! The sweep behind the throughput target: 1000 values of `ariane5-om` (200-s runs, rtol
//! 1e-8) on all cores, summaries kept as `tumble sweep` keeps them. Target: ≥ 15 000 runs/s.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use tumble_core::sim::Keep;
use tumble_core::sweep::{self, Control};

const VALUES: usize = 1000;

fn sweep_1000(c: &mut Criterion) {
    let base = tumble_core::preset::load("ariane5-om").expect("embedded preset");
    // α₀ from 0° to 9.99°: all oscillating runs like the preset's own.
    let values: Vec<f64> = (0..VALUES).map(|i| i as f64 * 0.01).collect();
    let jobs: Vec<_> = sweep::cases(&base, "initial.alpha_deg", &values, &[], &[])
        .expect("valid sweep")
        .into_iter()
        .map(|c| c.inputs)
        .collect();
    let mut group = c.benchmark_group("sweep");
    group.throughput(Throughput::Elements(VALUES as u64));
    group.sample_size(10);
    group.bench_function("ariane5-om alpha x1000", |b| {
        b.iter(|| {
            let rows = sweep::run_all(black_box(&jobs), &Control::none(), Keep::Events, |run| {
                run.summary
            })
            .expect("not cancelled");
            assert!(rows.iter().all(Result::is_ok));
            rows
        })
    });
    group.finish();
    // One run on one thread, for comparison: the sweep should be close to cores / this.
    let mut group = c.benchmark_group("run");
    group.throughput(Throughput::Elements(1));
    group.bench_function("ariane5-om alpha 5", |b| {
        b.iter(|| tumble_core::run(black_box(&jobs[500]), &Default::default()).expect("runs"))
    });
    group.finish();
}

criterion_group!(benches, sweep_1000);
criterion_main!(benches);
