//! The reference cases of docs/model.md, "Reference cases": Ariane 5, root `plus`, `reduced`, 200 s past the
//! ground. Mode kind exactly, period within 5 %, centre and amplitude within 1.5°, the α̇
//! range within 5 %.

mod common;

use common::reference_cases::{CASES, Expect};
use common::{relative_error, run};
use tumble_core::sim::mode::wrap_deg;

fn check(solver: &str, rtol: &str) {
    check_with(solver, rtol, "1e-10");
}

fn check_with(solver: &str, rtol: &str, atol: &str) {
    for case in &CASES {
        let inputs = case.inputs(&[
            ("run.solver", solver),
            ("run.rtol", rtol),
            ("run.atol", atol),
        ]);
        let m = run(&inputs).summary.mode;
        let label = format!("{solver} rtol {rtol}, {}: {m:?}", case.label());
        assert_eq!(m.kind, case.kind(), "{label}");
        if let Expect::Om {
            period_s: period,
            centre_deg: centre,
            amplitude_deg: amplitude,
        } = case.expect
        {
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
        if let Expect::Frm {
            rates_rad_s: Some((lo, hi)),
        } = case.expect
        {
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
        let inputs = case.inputs(&[("run.rtol", "1e-2")]);
        assert_eq!(
            run(&inputs).summary.mode.kind,
            case.kind(),
            "{}",
            case.label()
        );
    }
}
