//! No input makes the library panic, and a run that succeeds has no NaN in its output.

use proptest::prelude::*;
use std::sync::atomic::AtomicBool;
use tumble_core::model::aero::AeroKind;
use tumble_core::model::atmosphere::AtmosphereKind;
use tumble_core::model::{Inputs, ModelKind, Root, SolverKind};
use tumble_core::preset::fields;

/// A small step budget keeps wild but valid inputs quick: they end with a typed error.
const BUDGET: u64 = 5_000;

type RocketValues = (f64, f64, f64, f64, f64, f64, f64, Option<f64>);
type InitialValues = (f64, f64, f64, f64, f64, f64);
type RunValues = (f64, f64, ModelKind, Root, SolverKind, f64, f64, bool);
type EnvValues = (AeroKind, AtmosphereKind, f64);

/// Inputs from drawn values, in the order of the preset's keys.
fn assemble((r, i, u, e): (RocketValues, InitialValues, RunValues, EnvValues)) -> Inputs {
    let mut inputs = Inputs::default();
    let k = &mut inputs.rocket;
    (k.mass_kg, k.radius_m, k.height_m, k.cp_cm_offset_m) = (r.0, r.1, r.2, r.3);
    (k.lift_slope_per_rad, k.friction_drag) = (r.4, r.5);
    (k.induced_drag_factor, k.inertia_kg_m2) = (r.6, r.7);
    let n = &mut inputs.initial;
    (n.alpha_deg, n.alpha_rate_deg_s, n.speed_m_s) = (i.0, i.1, i.2);
    (n.flight_path_deg, n.x_m, n.altitude_m) = (i.3, i.4, i.5);
    let s = &mut inputs.run;
    (s.duration_s, s.output_step_s, s.model, s.root) = (u.0, u.1, u.2, u.3);
    (s.solver, s.rtol, s.atol, s.stop_at_ground) = (u.4, u.5, u.6, u.7);
    let (aero, atmosphere, density) = e;
    (inputs.aero.model, inputs.atmosphere.model) = (aero, atmosphere);
    inputs.atmosphere.density_kg_m3 = density;
    inputs
}

fn choices() -> impl Strategy<Value = (ModelKind, Root, SolverKind, AeroKind, AtmosphereKind)> {
    (
        prop::sample::select(ModelKind::ALL.to_vec()),
        prop::sample::select(vec![Root::Plus, Root::Minus]),
        prop::sample::select(vec![SolverKind::Dopri5, SolverKind::Rosenbrock23]),
        prop::sample::select(vec![
            AeroKind::FullCircle,
            AeroKind::SmallAngle,
            AeroKind::Table,
        ]),
        prop::sample::select(vec![AtmosphereKind::Ussa76, AtmosphereKind::Constant]),
    )
}

/// Any f64 at all, with the awkward ones and values near the Ariane defaults made likely.
fn number(typical: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (-3.0..3.0f64).prop_map(move |k| typical * 10f64.powf(k)),
        2 => (-3.0..3.0f64).prop_map(move |k| -typical * 10f64.powf(k)),
        2 => any::<f64>(),
        1 => prop::sample::select(vec![
            0.0, -0.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, 1e300, -1e300, 1e-300,
            f64::MIN_POSITIVE,
        ]),
    ]
}

/// The whole input space: most draws break some rule.
fn inputs() -> impl Strategy<Value = Inputs> {
    let rocket = (
        number(780_000.0),
        number(2.7),
        number(50.5),
        number(-1.5),
        number(0.0955),
        number(0.05),
        number(1.24),
        prop::option::of(number(2.84e6)),
    );
    let initial = (
        number(85.0),
        number(1.0),
        number(150.0),
        number(80.0),
        number(1.0),
        number(2000.0),
    );
    let numbers = (
        number(200.0),
        number(1.0),
        number(1e-6),
        number(1e-10),
        any::<bool>(),
    );
    let wind = (
        number(10.0),
        prop::option::of(rows(number(1e4), number(10.0))),
        number(-5.0),
    );
    let base =
        (rocket, initial, numbers, choices(), number(1.225)).prop_map(|(r, i, u, c, rho)| {
            let run = (u.0, u.1, c.0, c.1, c.2, u.2, u.3, u.4);
            assemble((r, i, run, (c.3, c.4, rho)))
        });
    (base, wind).prop_map(|(mut inputs, (speed, profile, damping))| {
        inputs.wind.speed_m_s = speed;
        inputs.wind.profile = profile;
        inputs.rocket.pitch_damping = damping;
        inputs
    })
}

/// A wind profile of up to five rows.
fn rows(
    altitude: impl Strategy<Value = f64>,
    speed: impl Strategy<Value = f64>,
) -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec((altitude, speed).prop_map(|(z, w)| [z, w]), 0..5)
}

/// `typical` × 10^k for k in ±`decades`: positive, within every rule, but far from typical.
fn scaled(typical: f64, decades: f64) -> impl Strategy<Value = f64> {
    (-decades..decades).prop_map(move |k| typical * 10f64.powf(k))
}

/// Inputs that pass validation yet reach the corners of the space: tiny and huge bodies,
/// fast spins, thin air, loose and tight tolerances.
fn valid_inputs() -> impl Strategy<Value = Inputs> {
    let rocket = (
        scaled(780_000.0, 4.0),
        scaled(2.7, 2.0),
        scaled(50.5, 2.0),
        -20.0..20.0f64,
        scaled(0.0955, 2.0),
        prop_oneof![Just(0.0), scaled(0.05, 2.0)],
        prop_oneof![Just(0.0), scaled(1.24, 2.0)],
        prop::option::of(scaled(2.84e6, 4.0)),
    );
    let initial = (
        -1000.0..1000.0f64,
        -200.0..200.0f64,
        scaled(150.0, 1.5),
        -360.0..360.0f64,
        -1e4..1e4f64,
        0.0..1e6f64,
    );
    let numbers = (
        1.0..400.0f64,
        scaled(1.0, 1.0),
        scaled(1e-7, 4.0),
        scaled(1e-10, 3.0),
        any::<bool>(),
    );
    let base =
        (rocket, initial, numbers, choices(), scaled(0.1, 3.0)).prop_map(|(r, i, u, c, rho)| {
            let run = (u.0, u.1, c.0, c.1, c.2, u.2, u.3, u.4);
            assemble((r, i, run, (c.3, c.4, rho)))
        });
    // Wind only where the model has air that moves, damping only where it has a place.
    let wind = (
        -100.0..100.0f64,
        prop::option::of(rows(0.0..1e5f64, -100.0..100.0f64)),
        prop_oneof![Just(0.0), -1e3..0.0f64],
    );
    (base, wind).prop_map(|(mut inputs, (speed, profile, damping))| {
        let model = inputs.run.model;
        if model.has_wind() {
            inputs.wind.speed_m_s = speed;
            inputs.wind.profile = profile.map(rising);
        }
        if model.has_damping() {
            inputs.rocket.pitch_damping = damping;
        }
        if inputs.aero.model == AeroKind::Table {
            inputs.aero.table = "presets/tables/full-circle-1deg.csv".into();
            tumble_core::preset::attach_table(&mut inputs, std::path::Path::new("."))
                .expect("the shipped table loads");
        }
        inputs
    })
}

/// Rows with their altitudes sorted and made strictly rising.
fn rising(mut rows: Vec<[f64; 2]>) -> Vec<[f64; 2]> {
    rows.sort_by(|a, b| a[0].total_cmp(&b[0]));
    rows.dedup_by(|a, b| a[0] == b[0]);
    rows
}

fn assert_finite(run: &tumble_core::sim::Run) -> Result<(), TestCaseError> {
    for s in &run.samples {
        let values = [
            s.t,
            s.alpha,
            s.alpha_rate,
            s.alpha_acc,
            s.frame_speed,
            s.gamma,
            s.x,
            s.altitude,
        ];
        prop_assert!(values.iter().all(|v| v.is_finite()), "{s:?}");
    }
    // Every number of the summary, the optional ones where present (JSON would print a NaN
    // as null, so the struct is checked, not its text).
    let sm = &run.summary;
    let m = &sm.mode;
    let optional = [
        m.period_s,
        m.centre_deg,
        m.amplitude_deg,
        m.alpha_rate_min_rad_s,
        m.alpha_rate_max_rad_s,
        m.transition_time_s,
        sm.analytic.epsilon_bar,
    ];
    let impact = sm.impact.map_or([0.0; 4], |i| {
        [i.time_s, i.x_m, i.speed_m_s, i.flight_path_deg]
    });
    let e = &sm.end;
    let numbers = [
        sm.alpha_acc_max_rad_s2,
        sm.gamma_min_deg,
        sm.gamma_max_deg,
        sm.pitch_min_deg,
        sm.pitch_max_deg,
        e.time_s,
        e.x_m,
        e.altitude_m,
        e.alpha_deg,
        e.speed_m_s,
    ];
    let nu = [sm.analytic.nu_plus, sm.analytic.nu_minus]
        .into_iter()
        .flatten()
        .flatten();
    let all = numbers
        .into_iter()
        .chain(impact)
        .chain(optional.into_iter().flatten())
        .chain(nu);
    for v in all {
        prop_assert!(v.is_finite(), "{sm:?}");
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 128, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn valid_extremes_solve_or_fail_with_a_typed_error(inputs in valid_inputs()) {
        prop_assert!(tumble_core::preset::validate(&inputs).is_ok());
        match tumble_core::run_with_step_budget(&inputs, &AtomicBool::new(false), BUDGET) {
            Ok(run) => assert_finite(&run)?,
            Err(e) => prop_assert!(matches!(e, tumble_core::RunError::Solve(_)), "{e}"),
        }
    }

    #[test]
    fn no_input_panics_and_success_is_finite(inputs in inputs()) {
        if let Ok(run) = tumble_core::run_with_step_budget(&inputs, &AtomicBool::new(false), BUDGET) {
            assert_finite(&run)?;
        }
    }

    #[test]
    fn no_text_panics_the_preset_parser(text in "\\PC{0,200}") {
        let _ = tumble_core::preset::parse(&text, "fuzz");
    }

    #[test]
    fn no_text_panics_an_override(index in 0..fields::FIELDS.len(), text in "\\PC{0,30}") {
        let mut inputs = Inputs::default();
        let before = inputs.clone();
        if fields::set(&mut inputs, fields::FIELDS[index].key, &text).is_err() {
            prop_assert_eq!(inputs, before);
        }
    }
}
