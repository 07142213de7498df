//! Where a dispersion run's time goes: `tumble mc ariane5-om` with the ground stop, split
//! into the samples (draws and runs, on all cores), the Parquet records of those samples,
//! and the summary's statistics. Target: ≥ 60 000 samples/s on two cores; the samples
//! should dominate.

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use std::hint::black_box;
use std::sync::atomic::AtomicBool;
use tumble_core::dispersion::records::{self, Meta};
use tumble_core::dispersion::summary::RunStats;
use tumble_core::dispersion::{
    Accumulator, DispersionError, Header, Outcome, Setup, Shard, run_block, setup,
};
use tumble_core::sweep::Control;

const SAMPLES: u64 = 4096;

fn samples(s: &Setup) -> Vec<Outcome> {
    let cancel = AtomicBool::new(false);
    let control = Control {
        cancel: &cancel,
        on_done: &|_| {},
    };
    let mut out = Vec::with_capacity(SAMPLES as usize);
    run_block::<DispersionError>(&s.plan, 0..SAMPLES, &control, &mut |b| {
        out.extend(b);
        Ok(())
    })
    .expect("runs");
    out
}

fn mc(c: &mut Criterion) {
    let s = setup(
        "ariane5-om",
        &["run.stop_at_ground=true".into()],
        &[],
        Some(SAMPLES),
        None,
    )
    .expect("the shipped preset has a dispersion table");
    let mut group = c.benchmark_group("mc");
    group.throughput(Throughput::Elements(SAMPLES));
    group.sample_size(10);
    group.bench_function("samples (draw + run, all cores)", |b| {
        b.iter(|| samples(black_box(&s)))
    });
    let outcomes = samples(&s);
    let header = Header::new("ariane5-om", s.plan.seed, None, &s.plan.spec);
    let meta = Meta {
        preset: "ariane5-om".into(),
        inputs: tumble_core::preset::to_toml(&s.plan.base),
        dispersed: header.dispersed.to_string(),
        seed: s.plan.seed,
        samples: SAMPLES,
        shard: Shard::WHOLE,
        version: "bench".into(),
        keys: s.plan.spec.names(),
    };
    let path = std::env::temp_dir().join(format!("tumble-bench-{}.parquet", std::process::id()));
    group.bench_function("parquet records", |b| {
        b.iter(|| {
            let mut w = records::create(&path, records::Format::Parquet, &meta).expect("file");
            w.write(black_box(&outcomes)).expect("write");
            w.finish().expect("finish")
        })
    });
    let _ = std::fs::remove_file(&path);
    group.bench_function("statistics", |b| {
        b.iter(|| {
            let mut acc = Accumulator::default();
            outcomes.iter().for_each(|o| acc.add(o));
            acc.summary(header.clone(), RunStats::default())
        })
    });
    group.finish();
}

criterion_group!(benches, mc);
criterion_main!(benches);
