//! A sample's result depends on (seed, index) only: the same with one thread or all, with
//! the run split into any number of blocks, and different with another seed.

use std::sync::atomic::AtomicBool;
use tumble_core::dispersion::summary::RunStats;
use tumble_core::dispersion::{Accumulator, Header, Outcome, Shard, run_block, setup};
use tumble_core::sweep::Control;

const SAMPLES: u64 = 240;

fn plan(seed: u64) -> tumble_core::dispersion::Setup {
    setup(
        "ariane5-frm",
        &["run.stop_at_ground=true".into()],
        &[
            "initial.speed_m_s={ dist = \"normal\", sigma = 15 }".into(),
            "initial.alpha_deg={ dist = \"uniform\", min = 0, max = 120 }".into(),
            "rocket.friction_drag={ dist = \"lognormal\", sigma_ln = 0.3 }".into(),
        ],
        Some(SAMPLES),
        Some(seed),
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn run(setup: &tumble_core::dispersion::Setup, shard: Shard) -> Vec<Outcome> {
    let cancel = AtomicBool::new(false);
    let control = Control {
        cancel: &cancel,
        on_done: &|_| {},
    };
    let mut out = Vec::new();
    run_block::<tumble_core::dispersion::DispersionError>(
        &setup.plan,
        shard.block(setup.samples),
        &control,
        &mut |batch| {
            out.extend(batch);
            Ok(())
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    out
}

fn on_threads(threads: usize, f: impl FnOnce() -> Vec<Outcome> + Send) -> Vec<Outcome> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("pool")
        .install(f)
}

fn summary_json(setup: &tumble_core::dispersion::Setup, outcomes: &[Outcome]) -> String {
    let mut acc = Accumulator::default();
    outcomes.iter().for_each(|o| acc.add(o));
    let header = Header::new("ariane5-frm", setup.plan.seed, None, &setup.plan.spec);
    serde_json::to_string(&acc.summary(header, RunStats::default())).expect("json")
}

#[test]
fn one_thread_and_all_cores_give_identical_records() {
    let s = plan(11);
    let one = on_threads(1, || run(&s, Shard::WHOLE));
    let all = on_threads(4, || run(&s, Shard::WHOLE));
    assert_eq!(one.len() as u64, SAMPLES);
    assert_eq!(one, all);
    assert!(one.iter().map(|o| o.sample).eq(0..SAMPLES));
}

#[test]
fn merged_blocks_give_the_single_runs_records_and_summary() {
    let s = plan(11);
    let whole = run(&s, Shard::WHOLE);
    for count in [1, 3, 7] {
        let merged: Vec<Outcome> = (0..count)
            .flat_map(|index| run(&s, Shard { index, count }))
            .collect();
        assert_eq!(merged, whole, "{count} blocks");
        assert_eq!(summary_json(&s, &merged), summary_json(&s, &whole));
    }
}

#[test]
fn another_seed_gives_other_records() {
    let a = run(&plan(11), Shard { index: 0, count: 8 });
    let b = run(&plan(12), Shard { index: 0, count: 8 });
    assert_eq!(a.len(), b.len());
    assert!(a.iter().zip(&b).all(|(x, y)| x.drawn != y.drawn));
}

#[test]
fn blocks_cover_every_sample_once() {
    for (n, k) in [(10u64, 3u64), (7, 7), (3, 7), (1_000_003, 64)] {
        let mut next = 0;
        for index in 0..k {
            let r = Shard { index, count: k }.block(n);
            assert_eq!(r.start, next);
            assert_eq!(r.start, index * n / k);
            next = r.end;
        }
        assert_eq!(next, n);
    }
}
