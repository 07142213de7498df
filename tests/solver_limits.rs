//! No input can hang or poison a run: cancellation, the step budget and blow-ups end it with
//! a typed error that says when.

mod common;

use common::preset_with;
use std::sync::atomic::AtomicBool;
use tumble_core::solver::{
    DenseOutput, Dopri5, Observer, OdeSystem, Options, Rosenbrock23, SolveError, State, integrate,
};
use tumble_core::{RunError, run_with_step_budget};

struct Ignore;

impl Observer<1> for Ignore {
    fn step<D: DenseOutput<1>>(&mut self, _: &D, _: f64) {}
    fn event(&mut self, _: usize, _: f64, _: &State<1>) {}
}

/// y' = y², y(0) = 1: y = 1/(1 − t) blows up at t = 1.
struct BlowUp;

impl OdeSystem<1> for BlowUp {
    fn rhs(&self, _: f64, y: &State<1>) -> State<1> {
        State::<1>::new(y[0] * y[0])
    }
}

#[test]
fn a_cancelled_run_stops_at_its_first_check() {
    let inputs = preset_with("ariane5-frm", &[]);
    let err = tumble_core::run(&inputs, &AtomicBool::new(true)).expect_err("cancelled");
    assert_eq!(err, RunError::Solve(SolveError::Cancelled { t: 0.0 }));
}

#[test]
fn the_step_budget_ends_a_run_that_needs_more_steps() {
    let inputs = preset_with("ariane5-frm", &[("run.rtol", "1e-13")]);
    match run_with_step_budget(&inputs, &AtomicBool::new(false), 50) {
        Err(RunError::Solve(SolveError::StepBudget { t, steps })) => {
            assert_eq!(steps, 50);
            assert!(t > 0.0 && t < 200.0);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn a_solution_that_blows_up_ends_with_an_error_near_the_singularity() {
    let cancel = AtomicBool::new(false);
    let opts = Options::adaptive(1e-8, 1e-10);
    let start = (0.0, State::<1>::new(1.0));
    let e5 = integrate(
        &mut BlowUp,
        &mut Dopri5::new(),
        start,
        2.0,
        &opts,
        &cancel,
        &mut Ignore,
    );
    let e23 = integrate(
        &mut BlowUp,
        &mut Rosenbrock23::new(),
        start,
        2.0,
        &opts,
        &cancel,
        &mut Ignore,
    );
    for err in [e5.expect_err("blows up"), e23.expect_err("blows up")] {
        assert!(
            matches!(
                err,
                SolveError::StepSizeUnderflow { .. } | SolveError::StepBudget { .. }
            ),
            "{err}"
        );
        assert!((err.time() - 1.0).abs() < 1e-3, "{err}");
    }
}

/// When and why a run that must diverge did.
fn divergence(inputs: &tumble_core::model::Inputs) -> (f64, String) {
    match tumble_core::run(inputs, &AtomicBool::new(false)) {
        Err(RunError::Solve(SolveError::Diverged { t, reason })) => (t, reason),
        other => panic!("expected a divergence, got {other:?}"),
    }
}

#[test]
fn a_root_whose_q_grows_without_bound_is_diverged_by_the_rule_of_model_4_1() {
    // Statically unstable (a > 0) with linear coefficients: C_M > 0 for good, so with root
    // `plus` q̇ ∝ q^{3/2} > 0 throughout and q blows up in finite time (≈ 23 s here).
    let inputs = preset_with(
        "ariane5-om",
        &[
            ("aero.model", "small-angle"),
            ("rocket.cp_cm_offset_m", "1.5"),
            ("rocket.friction_drag", "20"),
            ("atmosphere.model", "constant"),
        ],
    );
    let (t, reason) = divergence(&inputs);
    assert!(t > 10.0 && t < 25.0, "{t}");
    assert!(reason.contains("q grew past 1e6 times q(0)"), "{reason}");
}

#[test]
fn a_reduced_run_whose_speed_runs_away_in_thin_air_is_diverged() {
    // Straight up at 3 km/s: V = √(2Iq/(ρSl)) grows as ρ falls, which lifts the body faster.
    let inputs = preset_with(
        "ariane5-frm",
        &[
            ("initial.flight_path_deg", "90"),
            ("initial.speed_m_s", "3000"),
        ],
    );
    let (t, reason) = divergence(&inputs);
    assert!(t > 0.0 && t < 20.0, "{t}");
    assert!(reason.contains("1e3 times V0"), "{reason}");
}
