//! The computations behind docs/validation.md, shared by the `validation` example (numbers)
//! and the `validation_figures` example (figures). Each one repeats what a test checks, so
//! that the numbers the tests only compare against a bound can be printed and drawn.

#![allow(dead_code)]

use std::sync::atomic::AtomicBool;
use tumble_core::model::Inputs;
use tumble_core::model::body::Body;
use tumble_core::preset::fields;
use tumble_core::sim::Run;
use tumble_core::sim::analytic::EulerSolution;
use tumble_core::solver::{DenseOutput, Method, Observer, OdeSystem, Options, State, integrate};
use tumble_core::sweep::map::{self, Grid};
use tumble_core::sweep::{Control, parse_range};

/// A shipped preset with `KEY=VALUE` overrides, each checked like `--set`.
pub fn preset_with(name: &str, sets: &[(&str, &str)]) -> Inputs {
    let mut inputs = tumble_core::preset::load(name).expect("shipped preset");
    for (key, value) in sets {
        fields::set(&mut inputs, key, value).unwrap_or_else(|e| panic!("{e}"));
    }
    inputs
}

pub fn run(inputs: &Inputs) -> Run {
    tumble_core::run(inputs, &AtomicBool::new(false)).unwrap_or_else(|e| panic!("{e}"))
}

/// Small-angle coefficients, C_D0 = 1, constant sea-level density, `direct`, rtol 1e-10:
/// the settings of the closed-form test (tests/analytic.rs).
pub fn small_angle_direct(mass: &str, offset: &str, duration: &str, step: &str) -> Inputs {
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
            ("run.output_step_s", step),
        ],
    )
}

/// The closed-form α(t) for a small-angle, constant-density, `direct` input.
pub fn euler_solution(inputs: &Inputs) -> EulerSolution {
    let body = Body::new(inputs);
    let rho = inputs.atmosphere.density_kg_m3;
    EulerSolution::new(
        body.q(rho, inputs.initial.speed_m_s),
        body.epsilon(rho),
        inputs.rocket.friction_drag,
        inputs.rocket.moment_slope(),
        inputs.initial.alpha_deg.to_radians(),
        inputs.initial.alpha_rate_deg_s.to_radians(),
    )
}

/// (t, α numeric, α exact) at every output point, in radians.
pub fn against_euler(inputs: &Inputs) -> Vec<(f64, f64, f64)> {
    let exact = euler_solution(inputs);
    run(inputs)
        .samples
        .iter()
        .map(|s| (s.t, s.alpha, exact.alpha(s.t)))
        .collect()
}

/// max |α − α_exact| / max |α_exact|.
pub fn relative_max_error(points: &[(f64, f64, f64)]) -> f64 {
    let worst = points.iter().map(|p| (p.1 - p.2).abs()).fold(0.0, f64::max);
    let scale = points.iter().map(|p| p.2.abs()).fold(0.0, f64::max);
    worst / scale
}

/// y₁' = −2t y₁², y₂' = y₁, with y₁ = 1/(1+t²), y₂ = atan t: the convergence test's problem.
pub struct Rational;

impl OdeSystem<2> for Rational {
    fn rhs(&self, t: f64, y: &State<2>) -> State<2> {
        State::<2>::new(-2.0 * t * y[0] * y[0], y[0])
    }
}

pub fn rational_exact(t: f64) -> State<2> {
    State::<2>::new(1.0 / (1.0 + t * t), t.atan())
}

/// The largest error of the dense output at the middle of every step.
#[derive(Default)]
struct MidpointError(f64);

impl Observer<2> for MidpointError {
    fn step<D: DenseOutput<2>>(&mut self, dense: &D, t_end: f64) {
        let t = 0.5 * (dense.t0() + t_end);
        self.0 = self.0.max((dense.eval(t) - rational_exact(t)).amax());
    }
    fn event(&mut self, _: usize, _: f64, _: &State<2>) {}
}

/// (end-point error, dense-output error) with `steps` fixed steps over [0, 2].
pub fn fixed_step_errors<M: Method<2>>(mut method: M, steps: u32) -> (f64, f64) {
    let mut observer = MidpointError::default();
    let out = integrate(
        &mut Rational,
        &mut method,
        (0.0, rational_exact(0.0)),
        2.0,
        &Options::fixed(2.0 / steps as f64),
        &AtomicBool::new(false),
        &mut observer,
    )
    .expect("fixed steps succeed");
    ((out.y - rational_exact(2.0)).amax(), observer.0)
}

/// The fall mode of `ariane5-frm` over α₀ × α̇₀ (deg, deg/s), with the pendulum prediction.
pub fn ariane_map(xs: &str, ys: &str) -> Grid {
    let base = tumble_core::preset::load("ariane5-frm").expect("shipped preset");
    let (xs, ys) = (parse_range(xs).unwrap(), parse_range(ys).unwrap());
    map::map(
        &base,
        ("initial.alpha_deg", &xs),
        ("initial.alpha_rate_deg_s", &ys),
        &Control::none(),
    )
    .expect("valid grid")
    .expect("not cancelled")
}

/// ω₀ = √(q₀|C_Mα|), rad/s: the pendulum picture's separatrix is |α̇₀| = ω₀|cos α₀| for a < 0.
pub fn pendulum_rate(inputs: &Inputs) -> f64 {
    let body = Body::new(inputs);
    let q0 = body.q(body.initial_density(), inputs.initial.speed_m_s);
    (q0 * inputs.rocket.moment_slope().abs()).sqrt()
}

/// USSA76 reference densities (altitude m, kg/m³) from the 1976 standard's tables.
pub const USSA76_REFERENCE: [(f64, f64); 16] = [
    (0.0, 1.2250),
    (1_000.0, 1.11166),
    (2_000.0, 1.00655),
    (3_000.0, 0.909254),
    (5_000.0, 0.736429),
    (11_000.0, 0.364801),
    (20_000.0, 0.0889097),
    (32_000.0, 0.0135551),
    (51_000.0, 9.0690e-4),
    (71_000.0, 7.1965e-5),
    (86_000.0, 6.958e-6),
    (100_000.0, 5.604e-7),
    (150_000.0, 2.076e-9),
    (200_000.0, 2.541e-10),
    (500_000.0, 5.215e-13),
    (1_000_000.0, 3.561e-15),
];
