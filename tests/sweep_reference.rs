//! The reference cases of docs/model.md, "Reference cases" come out of sweeps over α₀ and α̇₀, and a sweep's
//! results do not depend on how many threads ran it.

use tumble_core::model::{Inputs, Root};
use tumble_core::sim::mode::{FallMode, ModeKind};
use tumble_core::sim::summary::Summary;
use tumble_core::sweep::{self, Control};

fn base() -> Inputs {
    tumble_core::preset::load("ariane5-frm").expect("embedded preset")
}

fn sweep(base: &Inputs, key: &str, values: &[f64], roots: &[Root]) -> Vec<Summary> {
    let cases = sweep::cases(base, key, values, &[], roots).expect("valid sweep");
    let jobs: Vec<Inputs> = cases.into_iter().map(|c| c.inputs).collect();
    sweep::run_all(&jobs, &Control::none(), |run| run.summary)
        .expect("not cancelled")
        .into_iter()
        .map(|r| r.expect("the run succeeds"))
        .collect()
}

/// What docs/model.md, "Reference cases"'s "this model" column says of one case.
enum Expect {
    Om {
        period: f64,
        centre: f64,
        amplitude: f64,
    },
    Frm {
        rate: Option<(f64, f64)>,
    },
}

fn check(label: &str, mode: &FallMode, expect: &Expect) {
    match *expect {
        Expect::Om {
            period,
            centre,
            amplitude,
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
        Expect::Frm { rate } => {
            assert_eq!(mode.kind, ModeKind::FullRevolution, "{label}: {mode:?}");
            if let Some((lo, hi)) = rate {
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

fn om(period: f64, centre: f64, amplitude: f64) -> Expect {
    Expect::Om {
        period,
        centre,
        amplitude,
    }
}

#[test]
fn sweep_over_alpha0_gives_the_reference_rows() {
    let rows = [
        (
            85.0,
            Expect::Frm {
                rate: Some((0.014, 0.119)),
            },
        ),
        (82.0, Expect::Frm { rate: None }),
        (80.0, om(138.0, 0.0, 85.0)),
        (65.0, om(83.0, 0.0, 67.0)),
        (45.0, om(66.0, 0.0, 46.0)),
        (5.0, om(56.0, 0.0, 10.1)),
        (-115.0, om(83.0, -180.0, 67.0)),
    ];
    let values: Vec<f64> = rows.iter().map(|r| r.0).collect();
    let got = sweep(&base(), "initial.alpha_deg", &values, &[]);
    for ((alpha, expect), s) in rows.iter().zip(&got) {
        check(&format!("α₀ = {alpha}, α̇₀ = 1"), &s.mode, expect);
    }
}

#[test]
fn sweeps_over_alpha_rate0_give_the_reference_rows() {
    let at_85 = [
        (0.0, om(129.0, 0.0, 85.0)),
        (
            -1.0,
            Expect::Frm {
                rate: Some((-0.112, -0.014)),
            },
        ),
    ];
    let values: Vec<f64> = at_85.iter().map(|r| r.0).collect();
    let got = sweep(&base(), "initial.alpha_rate_deg_s", &values, &[]);
    for ((rate, expect), s) in at_85.iter().zip(&got) {
        check(&format!("α₀ = 85, α̇₀ = {rate}"), &s.mode, expect);
    }

    let at_5 = [
        (4.0, om(63.0, 0.0, 38.0)),
        (8.0, Expect::Frm { rate: None }),
    ];
    let values: Vec<f64> = at_5.iter().map(|r| r.0).collect();
    let om_base = tumble_core::preset::load("ariane5-om").unwrap();
    let got = sweep(&om_base, "initial.alpha_rate_deg_s", &values, &[]);
    for ((rate, expect), s) in at_5.iter().zip(&got) {
        check(&format!("α₀ = 5, α̇₀ = {rate}"), &s.mode, expect);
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
        let out = pool.install(|| sweep::run_all(&jobs, &control, |run| run.summary).unwrap());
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
        sweep::run_all(&jobs, &control, |run| run.summary),
        Err(sweep::Cancelled)
    );
}
