//! The reference cases of docs/model.md, "Reference cases" come out of sweeps over α₀ and α̇₀, and a sweep's
//! results do not depend on how many threads ran it.

mod common;

use common::reference_cases::{CASES, Case, Expect};
use tumble_core::model::{Inputs, Root};
use tumble_core::sim::Keep;
use tumble_core::sim::mode::{FallMode, ModeKind};
use tumble_core::sim::summary::Summary;
use tumble_core::sweep::{self, Control};

fn base() -> Inputs {
    tumble_core::preset::load("ariane5-frm").expect("embedded preset")
}

fn sweep(base: &Inputs, key: &str, values: &[f64], roots: &[Root]) -> Vec<Summary> {
    let cases = sweep::cases(base, key, values, &[], roots).expect("valid sweep");
    let jobs: Vec<Inputs> = cases.into_iter().map(|c| c.inputs).collect();
    sweep::run_all(&jobs, &Control::none(), Keep::Events, |run| run.summary)
        .expect("not cancelled")
        .into_iter()
        .map(|r| r.expect("the run succeeds"))
        .collect()
}

fn check(case: &Case, mode: &FallMode) {
    let label = case.label();
    match case.expect {
        Expect::Om {
            period_s: period,
            centre_deg: centre,
            amplitude_deg: amplitude,
        } => {
            assert_eq!(mode.kind, ModeKind::Oscillatory, "{label}: {mode:?}");
            // The table rounds T to the second and the angles to the degree; α₀ = 85°, α̇₀ = 0
            // gives 84.3° where it says 85°, so the amplitude gets a whole degree.
            let t = mode.period_s.unwrap();
            assert!((t - period).abs() <= 1.0, "{label}: T = {t}");
            let c = mode.centre_deg.unwrap();
            assert!((c - centre).abs() <= 0.5, "{label}: centre = {c}");
            let a = mode.amplitude_deg.unwrap();
            assert!((a - amplitude).abs() <= 1.0, "{label}: amplitude = {a}");
        }
        Expect::Frm { rates_rad_s } => {
            assert_eq!(mode.kind, ModeKind::FullRevolution, "{label}: {mode:?}");
            if let Some((lo, hi)) = rates_rad_s {
                let (l, h) = (
                    mode.alpha_rate_min_rad_s.unwrap(),
                    mode.alpha_rate_max_rad_s.unwrap(),
                );
                // Within 5 % of the table's rounded ends, as the reference tests ask.
                let close = |x: f64, want: f64| (x - want).abs() <= 0.05 * want.abs();
                assert!(close(l, lo) && close(h, hi), "{label}: α̇ {l} … {h}");
            }
        }
    }
}

/// The preset starts at α̇₀ = 1°/s, the rate of most rows.
const PRESET_RATE_DEG_S: f64 = 1.0;

#[test]
fn sweep_over_alpha0_gives_the_reference_rows() {
    assert_eq!(base().initial.alpha_rate_deg_s, PRESET_RATE_DEG_S);
    let rows: Vec<&Case> = CASES
        .iter()
        .filter(|c| c.rate_deg_s == PRESET_RATE_DEG_S)
        .collect();
    assert_eq!(rows.len(), 7);
    let values: Vec<f64> = rows.iter().map(|c| c.alpha_deg).collect();
    let got = sweep(&base(), "initial.alpha_deg", &values, &[]);
    for (case, s) in rows.iter().zip(&got) {
        check(case, &s.mode);
    }
}

#[test]
fn sweeps_over_alpha_rate0_give_the_reference_rows() {
    // The other rows, one sweep over α̇₀ per α₀ they start from.
    let others: Vec<&Case> = CASES
        .iter()
        .filter(|c| c.rate_deg_s != PRESET_RATE_DEG_S)
        .collect();
    let mut alphas: Vec<f64> = others.iter().map(|c| c.alpha_deg).collect();
    alphas.dedup();
    assert_eq!(alphas, [85.0, 5.0]);
    for alpha in alphas {
        let rows: Vec<&Case> = others
            .iter()
            .copied()
            .filter(|c| c.alpha_deg == alpha)
            .collect();
        let values: Vec<f64> = rows.iter().map(|c| c.rate_deg_s).collect();
        let mut at = base();
        at.initial.alpha_deg = alpha;
        let got = sweep(&at, "initial.alpha_rate_deg_s", &values, &[]);
        for (case, s) in rows.iter().zip(&got) {
            check(case, &s.mode);
        }
    }
}

#[test]
fn results_and_their_order_do_not_depend_on_the_thread_count() {
    // Tumbling, oscillating and failing runs of very different costs, so that the threads
    // finish them in a different order each time.
    let values: Vec<f64> = (0..40).map(|i| -12.0 + 0.6 * i as f64).collect();
    let cases = sweep::cases(
        &base(),
        "initial.alpha_rate_deg_s",
        &values,
        &[],
        &[Root::Plus, Root::Minus],
    )
    .unwrap();
    let mut jobs: Vec<Inputs> = cases.iter().map(|c| c.inputs.clone()).collect();
    let mut diverging = base();
    diverging.initial.altitude_m = 100_000.0;
    diverging.initial.speed_m_s = 20_000.0;
    for k in [3, 30, 60] {
        jobs.insert(k, diverging.clone());
    }
    let on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let calls = std::sync::atomic::AtomicUsize::new(0);
        let on_done = |_: usize| {
            calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        };
        let control = Control {
            cancel: &std::sync::atomic::AtomicBool::new(false),
            on_done: &on_done,
        };
        let out = pool
            .install(|| sweep::run_all(&jobs, &control, Keep::Events, |run| run.summary).unwrap());
        assert_eq!(calls.into_inner(), jobs.len(), "one progress call per run");
        out
    };
    let one = on(1);
    assert_eq!(one, on(2));
    assert_eq!(one, on(4));
    // The rows are those of the cases, in order: row k is the run of case k alone.
    assert!(one[30].is_err(), "the diverging runs are part of the mix");
    for k in [0, 17, 30, 82] {
        let alone = tumble_core::run(&jobs[k], &Default::default()).map(|r| r.summary);
        assert_eq!(one[k], alone, "case {k}");
    }
}

#[test]
fn a_cancelled_sweep_says_so() {
    let jobs = vec![base(); 8];
    let control = Control {
        cancel: &std::sync::atomic::AtomicBool::new(true),
        on_done: &|_| {},
    };
    assert_eq!(
        sweep::run_all(&jobs, &control, Keep::Events, |run| run.summary),
        Err(sweep::Cancelled)
    );
}
