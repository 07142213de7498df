//! Prints the measured numbers of docs/validation.md: what each test computes before it
//! compares it with a bound. Run with
//!
//! ```text
//! cargo run --release --example validation
//! ```
//!
//! The output is markdown; every section names the test it repeats.

mod validation_data;

use std::f64::consts::PI;
use std::sync::atomic::AtomicBool;
use tumble_core::model::atmosphere::{G0, ussa76_density, ussa76_temperature_pressure};
use tumble_core::model::body::Body;
use tumble_core::sim::mode::FallMode;
use tumble_core::solver::{
    DenseOutput, Dopri5, Observer, OdeSystem, Options, Rosenbrock23, State, integrate,
};
use tumble_core::sweep::map::predicts_tumbling;
use validation_data::*;

fn main() {
    derived_quantities();
    closed_forms();
    reference_cases();
    formulations();
    atmosphere();
    convergence();
    mode_map();
    solver_limits();
}

fn derived_quantities() {
    println!("## Ariane 5 derived quantities (ariane5-frm)\n");
    let inputs = preset_with("ariane5-frm", &[]);
    let r = &inputs.rocket;
    let body = Body::new(&inputs);
    let rho = body.initial_density();
    let q0 = body.q(rho, inputs.initial.speed_m_s);
    let cylinder = r.mass_kg * (r.radius_m.powi(2) / 4.0 + r.height_m.powi(2) / 12.0);
    let a = run(&inputs).summary.analytic;
    let w0 = pendulum_rate(&inputs);
    println!("- S = πR² = {:.2} m²", r.area_m2());
    println!("- C_Mα = a C_Lα / l = {:.4e} 1/rad", r.moment_slope());
    println!("- I = m R²/2 = {:.3e} kg·m²", r.inertia());
    println!(
        "- solid-cylinder pitch inertia m(R²/4 + l²/12) = {cylinder:.3e} kg·m², {:.1} × I, periods × {:.2}",
        cylinder / r.inertia(),
        (cylinder / r.inertia()).sqrt()
    );
    println!(
        "- ρ(2 km) = {rho:.5} kg/m³, q₀ = {q0:.4} 1/s², ε = {:.3e}",
        body.epsilon(rho)
    );
    println!(
        "- ε̄ = {:.4e}, ν± = {:?} ± {:?}, case {:?}",
        a.epsilon_bar.unwrap(),
        a.nu_plus.unwrap(),
        a.nu_minus.unwrap(),
        a.case
    );
    println!(
        "- ω₀ = √(q₀|C_Mα|) = {w0:.4} rad/s = {:.3} deg/s; separatrix at α₀ = 80°: {:.3} deg/s, 82°: {:.3}, 85°: {:.3}",
        w0.to_degrees(),
        w0.to_degrees() * 80f64.to_radians().cos(),
        w0.to_degrees() * 82f64.to_radians().cos(),
        w0.to_degrees() * 85f64.to_radians().cos()
    );
    // Light debris: what the free-fall frame gives against the terminal speed it cannot have.
    let light = preset_with(
        "ariane5-frm",
        &[
            ("rocket.mass_kg", "2000"),
            ("initial.altitude_m", "65000"),
            ("initial.speed_m_s", "2000"),
            ("initial.flight_path_deg", "30"),
            ("run.model", "direct"),
            ("run.duration_s", "1000"),
            ("run.stop_at_ground", "true"),
        ],
    );
    let impact = run(&light).summary.impact.expect("lands");
    let cd90 = r.friction_drag + 2.0 * PI / (4.0 + PI);
    let terminal = (2.0 * 2000.0 * G0 / (1.225 * r.area_m2() * cd90)).sqrt();
    let ariane = (2.0 * r.mass_kg * G0 / (1.225 * r.area_m2() * cd90)).sqrt();
    println!("- Ariane 5 broadside sea-level terminal speed: {ariane:.0} m/s");
    println!(
        "- 2-t body, 65 km, 2000 m/s, γ₀ = 30°, direct: impact at t = {:.1} s, {:.0} m/s; \
         broadside sea-level terminal speed √(2mg/(ρSC_D(90°))) = {terminal:.1} m/s\n",
        impact.time_s, impact.speed_m_s
    );
}

fn closed_forms() {
    println!("## Closed forms (tests/analytic.rs)\n");
    println!("| case | ε̄ regime | max|α − α_exact| / max|α_exact| | bound 100·rtol |");
    println!("| --- | --- | --- | --- |");
    for (label, mass, offset, duration) in [
        ("m = 5000 kg, a = −1.5 m", "5000", "-1.5", "200"),
        ("m = 50 kg, a = −1.5 m", "50", "-1.5", "50"),
        ("m = 5000 kg, a = +1.5 m", "5000", "1.5", "50"),
    ] {
        let inputs = small_angle_direct(mass, offset, duration, "1");
        let case = run(&inputs).summary.analytic;
        let err = relative_max_error(&against_euler(&inputs));
        println!(
            "| {label} | {:?} (ε̄ = {:.3}) | {err:.2e} | 1e-8 |",
            case.case,
            case.epsilon_bar.unwrap()
        );
    }
    println!();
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
        let (mut da, mut dv) = (0.0f64, 0.0f64);
        for s in &result.samples {
            let exact = a0 * (omega * s.t).cos() + r0 / omega * (omega * s.t).sin();
            da = da.max((s.alpha - exact).abs() / amplitude);
            dv = dv.max((s.frame_speed / inputs.initial.speed_m_s - 1.0).abs());
        }
        let period = result.summary.mode.period_s.unwrap();
        println!(
            "- reduced, no drag, root {root}: max|α − α_exact|/amplitude = {da:.2e} (bound 1e-8), \
             max|V/V₀ − 1| = {dv:.1e}, period {period:.4} s vs 2π/ω = {:.4} s (relative {:.1e})",
            2.0 * PI / omega,
            (period * omega / (2.0 * PI) - 1.0).abs()
        );
    }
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
        let worst = result
            .samples
            .iter()
            .map(|s| {
                let z = i.altitude_m + vz * s.t - 0.5 * G0 * s.t * s.t;
                (s.x - i.x_m - vx * s.t).abs().max((s.altitude - z).abs())
            })
            .fold(0.0, f64::max);
        let t_hit = (vz + (vz * vz + 2.0 * G0 * i.altitude_m).sqrt()) / G0;
        let impact = result.summary.impact.unwrap();
        let v_hit = (vx * vx + (vz - G0 * t_hit).powi(2)).sqrt();
        println!(
            "- ρ = 1e-20, {model}: max position error {worst:.1e} m (bound 1e-6), impact at {:.6} s \
             vs {t_hit:.6} s (error {:.1e} s, bound 1e-9), speed error {:.1e} (relative, bound 1e-9)",
            impact.time_s,
            (impact.time_s - t_hit).abs(),
            (impact.speed_m_s / v_hit - 1.0).abs()
        );
    }
    let mut worst = 0.0f64;
    for preset in ["ariane5-frm", "ariane5-om"] {
        let base = run(&preset_with(preset, &[])).summary;
        for height in ["5", "500"] {
            let other = run(&preset_with(preset, &[("rocket.height_m", height)])).summary;
            for (a, b) in [
                (base.mode.period_s, other.mode.period_s),
                (base.mode.amplitude_deg, other.mode.amplitude_deg),
                (
                    Some(base.alpha_acc_max_rad_s2),
                    Some(other.alpha_acc_max_rad_s2),
                ),
                (Some(base.end.x_m), Some(other.end.x_m)),
                (
                    base.impact.map(|i| i.time_s),
                    other.impact.map(|i| i.time_s),
                ),
            ] {
                if let (Some(a), Some(b)) = (a, b) {
                    worst = worst.max((b - a).abs() / a.abs());
                }
            }
        }
    }
    println!(
        "- l = 5 m and 500 m against 50.5 m: largest relative change {worst:.1e} (bound 1e-7)\n"
    );
}

fn mode_cells(m: &FallMode) -> String {
    let f = |v: Option<f64>, d: usize| v.map_or("–".into(), |v| format!("{v:.d$}"));
    format!(
        "{} | {} | {} ± {} | {} … {}",
        m.kind.label(),
        f(m.period_s, 1),
        f(m.centre_deg, 1),
        f(m.amplitude_deg, 1),
        f(m.alpha_rate_min_rad_s, 3),
        f(m.alpha_rate_max_rad_s, 3)
    )
}

fn reference_cases() {
    println!("## Reference cases (tests/reference.rs, tests/sweep_reference.rs)\n");
    let cases = [
        ("85", "1"),
        ("82", "1"),
        ("80", "1"),
        ("65", "1"),
        ("45", "1"),
        ("5", "1"),
        ("-115", "1"),
        ("85", "0"),
        ("85", "-1"),
        ("5", "4"),
        ("5", "8"),
    ];
    for (solver, rtol, atol) in [
        ("dopri5", "1e-8", "1e-10"),
        ("rosenbrock23", "1e-7", "1e-10"),
        ("dopri5", "1e-11", "1e-14"),
    ] {
        println!("{solver}, rtol {rtol}, atol {atol}:\n");
        println!(
            "| α₀ (°) | α̇₀ (°/s) | mode | T (s) | centre ± amp (°) | α̇ range (rad/s) | steps | pendulum |"
        );
        println!("| --- | --- | --- | --- | --- | --- | --- | --- |");
        for (a, r) in cases {
            let inputs = preset_with(
                "ariane5-frm",
                &[
                    ("initial.alpha_deg", a),
                    ("initial.alpha_rate_deg_s", r),
                    ("run.solver", solver),
                    ("run.rtol", rtol),
                    ("run.atol", atol),
                ],
            );
            let s = run(&inputs).summary;
            let pendulum = if predicts_tumbling(&inputs) {
                "FRM"
            } else {
                "OM"
            };
            println!(
                "| {a} | {r} | {} | {} | {pendulum} |",
                mode_cells(&s.mode),
                s.stats.steps_accepted + s.stats.steps_rejected
            );
        }
        println!();
    }
    let loose: Vec<String> = cases
        .iter()
        .map(|(a, r)| {
            let inputs = preset_with(
                "ariane5-frm",
                &[
                    ("initial.alpha_deg", a),
                    ("initial.alpha_rate_deg_s", r),
                    ("run.rtol", "1e-2"),
                ],
            );
            format!("{a}/{r}: {}", run(&inputs).summary.mode.kind.label())
        })
        .collect();
    println!("rtol 1e-2 (α₀/α̇₀: mode): {}\n", loose.join(", "));
}

fn formulations() {
    println!("## Formulations (tests/formulations.rs)\n");
    let sets = [
        ("atmosphere.model", "constant"),
        ("initial.alpha_deg", "40"),
        ("initial.alpha_rate_deg_s", "0"),
        ("run.duration_s", "10"),
        ("run.rtol", "1e-11"),
    ];
    let reduced = run(&preset_with("ariane5-frm", &sets));
    let mut direct_sets = sets.to_vec();
    direct_sets.push(("run.model", "direct"));
    let direct = run(&preset_with("ariane5-frm", &direct_sets));
    let (r, d) = (
        reduced.samples.last().unwrap(),
        direct.samples.last().unwrap(),
    );
    let worst = [
        (r.alpha, d.alpha),
        (r.alpha_rate, d.alpha_rate),
        (r.frame_speed, d.frame_speed),
        (r.x, d.x),
        (r.altitude, d.altitude),
    ]
    .iter()
    .map(|(a, b)| (a - b).abs() / b.abs())
    .fold(0.0, f64::max);
    println!(
        "- reduced/plus against direct, α₀ = 40° at rest, constant air, t = 10 s: largest relative difference {worst:.1e} (bound 1e-8)"
    );
    for root in ["plus", "minus"] {
        let inputs = preset_with(
            "ariane5-frm",
            &[
                ("atmosphere.model", "constant"),
                ("run.root", root),
                ("run.output_step_s", "0.1"),
            ],
        );
        let s = run(&inputs).samples;
        let sign = if root == "plus" { 1.0 } else { -1.0 };
        let (mut checked, mut wrong) = (0, 0);
        for w in s.windows(2) {
            let (m0, m1) = (-(2.0 * w[0].alpha).sin(), -(2.0 * w[1].alpha).sin());
            if m0 * m1 > 0.0
                && (w[1].frame_speed - w[0].frame_speed).abs() > 1e-9 * w[0].frame_speed
            {
                checked += 1;
                if (w[1].frame_speed - w[0].frame_speed).signum() != sign * m0.signum() {
                    wrong += 1;
                }
            }
        }
        println!(
            "- reduced/{root}, constant air: V moves with s·sign(C_M) on {} of {checked} output intervals",
            checked - wrong
        );
    }
    println!();
}

fn atmosphere() {
    println!("## USSA76 (tests/atmosphere.rs)\n");
    println!("| altitude (m) | tumble (kg/m³) | standard (kg/m³) | relative error |");
    println!("| --- | --- | --- | --- |");
    for (z, rho) in USSA76_REFERENCE {
        let got = ussa76_density(z);
        println!(
            "| {z} | {got:.6e} | {rho:e} | {:.1e} |",
            (got - rho).abs() / rho
        );
    }
    let (mut min_ratio, mut decreasing) = (1.0f64, true);
    let mut previous = ussa76_density(0.0);
    for k in 1..=100_000 {
        let rho = ussa76_density(k as f64 * 10.0);
        decreasing &= rho < previous && rho > 0.0;
        min_ratio = min_ratio.min(rho / previous);
        previous = rho;
    }
    let (t0, p0) = ussa76_temperature_pressure(0.0).unwrap();
    let (t11, _) = ussa76_temperature_pressure(11_000.0).unwrap();
    println!(
        "\n- 0 to 1000 km every 10 m: strictly decreasing = {decreasing}, smallest ρ(z+10 m)/ρ(z) = {min_ratio:.5} (bound 0.997)"
    );
    println!(
        "- T, p at 0 m: {t0} K, {p0} Pa; T at 11 km: {t11:.3} K; ρ(−5 km) = ρ(0) = {}; ρ(3000 km) = {:.2e}\n",
        ussa76_density(-5000.0),
        ussa76_density(3.0e6)
    );
}

fn convergence() {
    println!("## Convergence (tests/convergence.rs)\n");
    println!("| steps | h | DOPRI5 end | DOPRI5 dense | Rosenbrock end | Rosenbrock dense |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for steps in [10, 20, 40, 80, 160, 320] {
        let (e5, d5) = fixed_step_errors(Dopri5::new(), steps);
        let (e2, d2) = fixed_step_errors(Rosenbrock23::new(), steps);
        println!(
            "| {steps} | {:.4} | {e5:.2e} | {d5:.2e} | {e2:.2e} | {d2:.2e} |",
            2.0 / steps as f64
        );
    }
    let order = |(e1, d1): (f64, f64), (e2, d2): (f64, f64)| ((e1 / e2).log2(), (d1 / d2).log2());
    let (o5, od5) = order(
        fixed_step_errors(Dopri5::new(), 80),
        fixed_step_errors(Dopri5::new(), 160),
    );
    let (o2, od2) = order(
        fixed_step_errors(Rosenbrock23::new(), 40),
        fixed_step_errors(Rosenbrock23::new(), 80),
    );
    println!("\n- DOPRI5, 80 → 160 steps: order {o5:.2} (end point), {od5:.2} (dense output)");
    println!(
        "- Rosenbrock 2(3), 40 → 80 steps: order {o2:.2} (end point), {od2:.2} (dense output)\n"
    );
}

fn mode_map() {
    println!("## Mode map (tests/map_boundary.rs)\n");
    let g = ariane_map("-180:180:10", "-10:10:1");
    let count = |f: &dyn Fn(&tumble_core::sweep::map::Cell) -> bool| {
        g.cells.iter().filter(|c| f(c)).count()
    };
    println!(
        "- {} cells: {} simulated tumbling, {} oscillating, {} undetermined, {} failed",
        g.cells.len(),
        count(&|c| c.simulated_tumbling() == Some(true)),
        count(&|c| c.simulated_tumbling() == Some(false)),
        count(&|c| c.mode.is_ok() && c.simulated_tumbling().is_none()),
        count(&|c| c.mode.is_err())
    );
    let misses: Vec<String> = g
        .cells
        .iter()
        .filter(|c| c.agrees() == Some(false))
        .map(|c| format!("({}, {})", c.x, c.y))
        .collect();
    println!(
        "- the pendulum picture disagrees in {} cells (bound < 20), {} of them more than one cell from its boundary; at (α₀, α̇₀) = {}\n",
        misses.len(),
        g.disagreements_off_boundary().len(),
        misses.join(", ")
    );
}

fn solver_limits() {
    println!("## Solver limits (tests/solver_limits.rs, tests/cli.rs)\n");
    let frm = preset_with("ariane5-frm", &[]);
    let show = |r: Result<tumble_core::sim::Run, tumble_core::RunError>| match r {
        Ok(_) => "succeeded".to_string(),
        Err(e) => e.to_string(),
    };
    println!(
        "- cancelled before the start: {}",
        show(tumble_core::run(&frm, &AtomicBool::new(true)))
    );
    let tight = preset_with("ariane5-frm", &[("run.rtol", "1e-13")]);
    println!(
        "- rtol 1e-13 with a budget of 50 steps: {}",
        show(tumble_core::run_with_step_budget(
            &tight,
            &AtomicBool::new(false),
            50
        ))
    );
    let unstable = preset_with(
        "ariane5-om",
        &[
            ("aero.model", "small-angle"),
            ("rocket.cp_cm_offset_m", "1.5"),
            ("rocket.friction_drag", "20"),
            ("atmosphere.model", "constant"),
        ],
    );
    println!(
        "- a > 0, small-angle, C_D0 = 20, root plus: {}",
        show(tumble_core::run(&unstable, &AtomicBool::new(false)))
    );
    let up = preset_with(
        "ariane5-frm",
        &[
            ("initial.flight_path_deg", "90"),
            ("initial.speed_m_s", "3000"),
        ],
    );
    println!(
        "- straight up at 3000 m/s, reduced: {}",
        show(tumble_core::run(&up, &AtomicBool::new(false)))
    );
    let start = (0.0, State::<1>::new(1.0));
    let opts = Options::adaptive(1e-8, 1e-10);
    let never = AtomicBool::new(false);
    let e5 = integrate(
        &mut BlowUp,
        &mut Dopri5::new(),
        start,
        2.0,
        &opts,
        &never,
        &mut Ignore,
    );
    let e23 = integrate(
        &mut BlowUp,
        &mut Rosenbrock23::new(),
        start,
        2.0,
        &opts,
        &never,
        &mut Ignore,
    );
    for (name, r) in [("DOPRI5", e5), ("Rosenbrock 2(3)", e23)] {
        let text = r.map_or_else(|e| e.to_string(), |_| "succeeded".into());
        println!("- y' = y², y(0) = 1 (blows up at t = 1), {name}: {text}");
    }
    println!();
}

/// y' = y², y(0) = 1: y = 1/(1 − t).
struct BlowUp;

impl OdeSystem<1> for BlowUp {
    fn rhs(&self, _: f64, y: &State<1>) -> State<1> {
        State::<1>::new(y[0] * y[0])
    }
}

struct Ignore;

impl Observer<1> for Ignore {
    fn step<D: DenseOutput<1>>(&mut self, _: &D, _: f64) {}
    fn event(&mut self, _: usize, _: f64, _: &State<1>) {}
}
