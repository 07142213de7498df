//! The reference cases of docs/model.md, "Reference cases": Ariane 5, root `plus`, `reduced`, 200 s past the
//! ground. Mode kind exactly, period within 5 %, centre and amplitude within 1.5°, the α̇
//! range within 5 %.

mod common;

use common::{preset_with, relative_error, run};
use tumble_core::sim::mode::{ModeKind, wrap_deg};

struct Case {
    alpha_deg: &'static str,
    rate_deg_s: &'static str,
    kind: ModeKind,
    /// Period (s), centre (deg) and amplitude (deg) of a final oscillation.
    oscillation: Option<(f64, f64, f64)>,
    /// α̇ range (rad/s) of a final tumble.
    rates: Option<(f64, f64)>,
}

const fn om(
    alpha_deg: &'static str,
    rate_deg_s: &'static str,
    t: f64,
    centre: f64,
    amp: f64,
) -> Case {
    Case {
        alpha_deg,
        rate_deg_s,
        kind: ModeKind::Oscillatory,
        oscillation: Some((t, centre, amp)),
        rates: None,
    }
}

const fn frm(alpha_deg: &'static str, rate_deg_s: &'static str, rates: Option<(f64, f64)>) -> Case {
    Case {
        alpha_deg,
        rate_deg_s,
        kind: ModeKind::FullRevolution,
        oscillation: None,
        rates,
    }
}

/// The "this model" column of docs/model.md, "Reference cases".
const CASES: [Case; 11] = [
    frm("85", "1", Some((0.014, 0.119))),
    frm("82", "1", None),
    om("80", "1", 138.0, 0.0, 85.0),
    om("65", "1", 83.0, 0.0, 67.0),
    om("45", "1", 66.0, 0.0, 46.0),
    om("5", "1", 56.0, 0.0, 10.1),
    om("-115", "1", 83.0, -180.0, 67.0),
    om("85", "0", 129.0, 0.0, 85.0),
    frm("85", "-1", Some((-0.112, -0.014))),
    om("5", "4", 63.0, 0.0, 38.0),
    frm("5", "8", None),
];

fn check(solver: &str, rtol: &str) {
    check_with(solver, rtol, "1e-10");
}

fn check_with(solver: &str, rtol: &str, atol: &str) {
    for case in &CASES {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("initial.alpha_deg", case.alpha_deg),
                ("initial.alpha_rate_deg_s", case.rate_deg_s),
                ("run.solver", solver),
                ("run.rtol", rtol),
                ("run.atol", atol),
            ],
        );
        let m = run(&inputs).summary.mode;
        let label = format!(
            "{solver} rtol {rtol}, α₀ = {}°, α̇₀ = {}°/s: {m:?}",
            case.alpha_deg, case.rate_deg_s
        );
        assert_eq!(m.kind, case.kind, "{label}");
        if let Some((period, centre, amplitude)) = case.oscillation {
            assert!(
                relative_error(m.period_s.expect("period"), period) <= 0.05,
                "{label}"
            );
            assert!(
                wrap_deg(m.centre_deg.expect("centre") - centre).abs() <= 1.5,
                "{label}"
            );
            assert!(
                (m.amplitude_deg.expect("amplitude") - amplitude).abs() <= 1.5,
                "{label}"
            );
        }
        if let Some((lo, hi)) = case.rates {
            assert!(
                relative_error(m.alpha_rate_min_rad_s.expect("min"), lo) <= 0.05,
                "{label}"
            );
            assert!(
                relative_error(m.alpha_rate_max_rad_s.expect("max"), hi) <= 0.05,
                "{label}"
            );
        }
    }
}

#[test]
fn dopri5_reproduces_every_reference_case() {
    check("dopri5", "1e-8");
}

#[test]
fn rosenbrock23_reproduces_every_reference_case() {
    check("rosenbrock23", "1e-7");
}

#[test]
fn the_cases_hold_as_the_tolerance_is_tightened() {
    // 82° and 80° sit on either side of the tumbling threshold (docs/model.md, "Reference cases" note). atol is
    // tightened too: |α̇| ≤ 0.12 rad/s, so the default 1e-10 would govern α̇ alone.
    check_with("dopri5", "1e-11", "1e-14");
}

#[test]
fn a_loose_tolerance_still_finds_every_mode() {
    // Long steps must not hide turning points: the step never exceeds two output steps.
    for case in &CASES {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("initial.alpha_deg", case.alpha_deg),
                ("initial.alpha_rate_deg_s", case.rate_deg_s),
                ("run.rtol", "1e-2"),
            ],
        );
        assert_eq!(
            run(&inputs).summary.mode.kind,
            case.kind,
            "α₀ = {}, α̇₀ = {}",
            case.alpha_deg,
            case.rate_deg_s
        );
    }
}

#[test]
fn the_pendulum_picture_predicts_each_mode() {
    // ½α̇₀² + ¼q₀C_Mα cos 2α₀ against the barrier −¼q₀C_Mα (docs/model.md, "Reference cases" note).
    for case in &CASES {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("initial.alpha_deg", case.alpha_deg),
                ("initial.alpha_rate_deg_s", case.rate_deg_s),
            ],
        );
        let tumbles = tumble_core::sweep::map::predicts_tumbling(&inputs);
        assert_eq!(
            tumbles,
            case.kind == ModeKind::FullRevolution,
            "α₀ = {}, α̇₀ = {}",
            case.alpha_deg,
            case.rate_deg_s
        );
    }
}
