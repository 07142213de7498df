//! Runs against closed forms: docs/model.md, "Small-angle analysis" (small angles, constant density, `direct`), the
//! harmonic limit of `reduced` without drag, the ballistic limit, and the cancellation of l.

mod common;

use common::{preset_with, relative_error, run};
use tumble_core::model::atmosphere::G0;
use tumble_core::model::body::Body;
use tumble_core::sim::analytic::{EulerSolution, Regime};

/// Small-angle coefficients, constant sea-level density, `direct`, tight tolerances.
fn small_angle_direct(mass: &str, offset: &str, duration: &str) -> tumble_core::model::Inputs {
    preset_with(
        "ariane5-om",
        &[
            ("rocket.mass_kg", mass),
            ("rocket.friction_drag", "1"),
            ("rocket.cp_cm_offset_m", offset),
            ("aero.model", "small-angle"),
            ("atmosphere.model", "constant"),
            ("atmosphere.density_kg_m3", "1.225"),
            ("run.model", "direct"),
            ("run.rtol", "1e-10"),
            ("run.atol", "1e-14"),
            ("run.duration_s", duration),
        ],
    )
}

/// max |α − α_exact| / max |α_exact| over the run.
fn error_against_euler(inputs: &tumble_core::model::Inputs) -> (f64, Regime) {
    let result = run(inputs);
    let body = Body::new(inputs);
    let rho = inputs.atmosphere.density_kg_m3;
    let exact = EulerSolution::new(
        body.q(rho, inputs.initial.speed_m_s),
        body.epsilon(rho),
        inputs.rocket.friction_drag,
        inputs.rocket.moment_slope(),
        inputs.initial.alpha_deg.to_radians(),
        inputs.initial.alpha_rate_deg_s.to_radians(),
    );
    let (mut worst, mut scale) = (0.0f64, 0.0f64);
    for s in &result.samples {
        let a = exact.alpha(s.t);
        worst = worst.max((s.alpha - a).abs());
        scale = scale.max(a.abs());
    }
    (worst / scale, result.summary.analytic.case)
}

#[test]
fn direct_small_angle_oscillation_matches_the_euler_solution() {
    // m = 5000 kg, C_D0 = 1: ε̄ ≈ 0.14 and τ₀ ≈ 2.4 s, so drag slows the body ~85-fold.
    let inputs = small_angle_direct("5000", "-1.5", "200");
    let (err, case) = error_against_euler(&inputs);
    assert_eq!(case, Regime::Oscillatory);
    assert!(err <= 100.0 * inputs.run.rtol, "relative error {err:e}");
}

#[test]
fn direct_small_angle_monotonic_and_divergent_regimes_match_too() {
    // m = 50 kg gives ε̄ ≈ 14 (≥ 8: no oscillation); a > 0 makes the body unstable.
    for (mass, offset, expected) in [
        ("50", "-1.5", Regime::Monotonic),
        ("5000", "1.5", Regime::Divergent),
    ] {
        let inputs = small_angle_direct(mass, offset, "50");
        let (err, case) = error_against_euler(&inputs);
        assert_eq!(case, expected);
        assert!(
            err <= 100.0 * inputs.run.rtol,
            "{expected:?}: relative error {err:e}"
        );
    }
}

#[test]
fn reduced_without_drag_is_harmonic_for_both_roots() {
    for root in ["plus", "minus"] {
        let inputs = preset_with(
            "ariane5-om",
            &[
                ("rocket.friction_drag", "0"),
                ("aero.model", "small-angle"),
                ("atmosphere.model", "constant"),
                ("run.root", root),
                ("run.rtol", "1e-10"),
                ("run.atol", "1e-14"),
            ],
        );
        let result = run(&inputs);
        let body = Body::new(&inputs);
        let q0 = body.q(inputs.atmosphere.density_kg_m3, inputs.initial.speed_m_s);
        let omega = (-q0 * inputs.rocket.moment_slope()).sqrt();
        let (a0, r0) = (
            inputs.initial.alpha_deg.to_radians(),
            inputs.initial.alpha_rate_deg_s.to_radians(),
        );
        let amplitude = (a0 * a0 + (r0 / omega).powi(2)).sqrt();
        for s in &result.samples {
            let exact = a0 * (omega * s.t).cos() + r0 / omega * (omega * s.t).sin();
            assert!(
                (s.alpha - exact).abs() <= 100.0 * inputs.run.rtol * amplitude,
                "{root} t={}",
                s.t
            );
            assert!(
                relative_error(s.frame_speed, inputs.initial.speed_m_s) < 1e-12,
                "q stays constant"
            );
        }
        let period = result.summary.mode.period_s.expect("oscillates");
        assert!(relative_error(period, 2.0 * std::f64::consts::PI / omega) < 1e-6);
    }
}

#[test]
fn vanishing_density_gives_the_ballistic_parabola_and_its_impact_time() {
    for model in ["reduced", "direct"] {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("atmosphere.model", "constant"),
                ("atmosphere.density_kg_m3", "1e-20"),
                ("run.model", model),
                ("run.stop_at_ground", "true"),
            ],
        );
        let result = run(&inputs);
        let i = &inputs.initial;
        let (vx, vz) = (
            i.speed_m_s * i.flight_path_deg.to_radians().cos(),
            i.speed_m_s * i.flight_path_deg.to_radians().sin(),
        );
        for s in &result.samples {
            let (x, z) = (
                i.x_m + vx * s.t,
                i.altitude_m + vz * s.t - 0.5 * G0 * s.t * s.t,
            );
            assert!(
                (s.x - x).abs() < 1e-6 && (s.altitude - z).abs() < 1e-6,
                "{model} t={}",
                s.t
            );
        }
        let t_hit = (vz + (vz * vz + 2.0 * G0 * i.altitude_m).sqrt()) / G0;
        let impact = result.summary.impact.expect("lands");
        assert!(
            (impact.time_s - t_hit).abs() < 1e-9,
            "{model}: {} vs {t_hit}",
            impact.time_s
        );
        assert!(
            relative_error(
                impact.speed_m_s,
                (vx * vx + (vz - G0 * t_hit).powi(2)).sqrt()
            ) < 1e-9
        );
        assert_eq!(
            result.summary.end.time_s, impact.time_s,
            "the run stops at the ground"
        );
    }
}

#[test]
fn the_height_has_no_effect_with_the_default_inertia() {
    for preset in ["ariane5-frm", "ariane5-om"] {
        let base = run(&preset_with(preset, &[])).summary;
        for height in ["5", "500"] {
            let other = run(&preset_with(preset, &[("rocket.height_m", height)])).summary;
            assert_eq!(base.mode.kind, other.mode.kind);
            let pairs = [
                (base.mode.period_s, other.mode.period_s),
                (base.mode.amplitude_deg, other.mode.amplitude_deg),
                (
                    base.mode.alpha_rate_max_rad_s,
                    other.mode.alpha_rate_max_rad_s,
                ),
                (
                    Some(base.alpha_acc_max_rad_s2),
                    Some(other.alpha_acc_max_rad_s2),
                ),
                (Some(base.end.x_m), Some(other.end.x_m)),
                (Some(base.end.alpha_deg), Some(other.end.alpha_deg)),
                (
                    base.impact.map(|i| i.time_s),
                    other.impact.map(|i| i.time_s),
                ),
                (base.analytic.epsilon_bar, other.analytic.epsilon_bar),
            ];
            for pair in pairs {
                match pair {
                    (Some(a), Some(b)) => {
                        assert!(
                            relative_error(b, a) < 1e-7,
                            "{preset}, l = {height}: {a} vs {b}"
                        )
                    }
                    (None, None) => {}
                    _ => panic!("{preset}, l = {height}: {pair:?}"),
                }
            }
        }
    }
}
