//! The work estimate of a sweep (what `--yes` is about) against the solver steps its runs
//! really take: within a factor 2 for every embedded preset, whole and swept.

use std::sync::atomic::AtomicBool;
use tumble_core::Inputs;
use tumble_core::preset;
use tumble_core::sweep::work::{PROBES_PER_MODEL, Work};

const PRESETS: [&str; 4] = [
    "ariane5-frm",
    "ariane5-om",
    "ariane5-frm-planar",
    "light-debris-65km",
];

fn steps_taken(inputs: &Inputs) -> f64 {
    let run = tumble_core::run(inputs, &AtomicBool::new(false)).expect("the run succeeds");
    let s = run.summary.stats;
    (s.steps_accepted + s.steps_rejected) as f64
}

fn assert_within_two(what: &str, estimate: f64, taken: f64) {
    let ratio = estimate / taken;
    assert!(
        (0.5..=2.0).contains(&ratio),
        "{what}: estimated {estimate:.0} steps, took {taken:.0} (ratio {ratio:.2})"
    );
}

#[test]
fn one_run_of_each_preset_is_estimated_within_a_factor_two() {
    for name in PRESETS {
        let inputs = preset::load(name).unwrap();
        let estimate = Work::of(std::slice::from_ref(&inputs)).steps;
        assert_within_two(name, estimate, steps_taken(&inputs));
    }
}

/// Most runs are not probed: the probed ones must stand for the rest of the sweep.
#[test]
fn a_sweep_of_each_preset_is_estimated_within_a_factor_two() {
    let values: Vec<f64> = (0..24).map(|k| 2.5 + 3.5 * k as f64).collect();
    for name in PRESETS {
        let base = preset::load(name).unwrap();
        let jobs: Vec<Inputs> = values
            .iter()
            .map(|&v| tumble_core::sweep::with_value(&base, "initial.alpha_deg", v).unwrap())
            .collect();
        assert!(jobs.len() > 4 * PROBES_PER_MODEL);
        let taken: f64 = jobs.iter().map(steps_taken).sum();
        let work = Work::of(&jobs);
        assert_eq!(work.runs, jobs.len());
        assert_within_two(&format!("{name}, swept α₀"), work.steps, taken);
    }
}

#[test]
fn two_formulations_in_one_sweep_are_each_probed() {
    let heavy = preset::load("ariane5-frm").unwrap();
    let light = preset::load("light-debris-65km").unwrap();
    let mut jobs = vec![heavy.clone(); 10];
    jobs.extend(vec![light.clone(); 10]);
    let taken = 10.0 * steps_taken(&heavy) + 10.0 * steps_taken(&light);
    assert_within_two("reduced and planar", Work::of(&jobs).steps, taken);
}

fn with(name: &str, key: &str, value: f64) -> Inputs {
    tumble_core::sweep::with_value(&preset::load(name).unwrap(), key, value).unwrap()
}

/// Runs longer than a probe: the probe's rate is carried to the end of the run.
#[test]
fn runs_longer_than_their_probe_are_estimated_within_a_factor_two() {
    let spinning = with("ariane5-frm", "initial.alpha_rate_deg_s", 5000.0);
    let feather = with("light-debris-65km", "rocket.mass_kg", 0.5);
    for (what, inputs) in [("α̇₀ = 5000 deg/s", spinning), ("0.5 kg debris", feather)] {
        let taken = steps_taken(&inputs);
        assert!(
            taken > tumble_core::sweep::work::PROBE_STEPS as f64,
            "{what}: {taken}"
        );
        let estimate = Work::of(std::slice::from_ref(&inputs)).steps;
        assert_within_two(what, estimate, taken);
    }
}

/// The mass changes the cost of a light body's fall eightfold over this sweep.
#[test]
fn a_mass_sweep_of_the_light_debris_is_estimated_within_a_factor_two() {
    let jobs: Vec<Inputs> = (0..12)
        .map(|k| with("light-debris-65km", "rocket.mass_kg", 0.5 * 1.5f64.powi(k)))
        .collect();
    let taken: f64 = jobs.iter().map(steps_taken).sum();
    assert_within_two("mass 0.5 to 43 kg", Work::of(&jobs).steps, taken);
}
