//! `planar` against what must hold exactly (docs/model.md, "planar"): the parabola and energy
//! without air, the terminal velocity of a broadside drop, a constant wind that only carries
//! the body along, the damped oscillation's decay rate, and the free-fall formulations as the
//! limit of a heavy body (or of g → 0).

mod common;

use common::{preset_with, relative_error, run};
use std::sync::atomic::AtomicBool;
use tumble_core::model::atmosphere::G0;
use tumble_core::model::body::Body;
use tumble_core::model::formulation::Sample;
use tumble_core::sim::{PointKind, Run};

/// Ariane 5 FRM in `planar` at tight tolerances, stopped at the ground, with overrides.
fn planar(sets: &[(&str, &str)]) -> tumble_core::model::Inputs {
    let mut all = vec![
        ("run.model", "planar"),
        ("run.stop_at_ground", "true"),
        ("run.rtol", "1e-10"),
        ("run.atol", "1e-10"),
    ];
    all.extend_from_slice(sets);
    preset_with("ariane5-frm", &all)
}

fn impact(run: &Run) -> &Sample {
    run.impact().expect("the body lands")
}

#[test]
fn without_air_the_path_is_the_parabola_and_energy_is_conserved() {
    let inputs = planar(&[
        ("atmosphere.model", "constant"),
        ("atmosphere.density_kg_m3", "1e-12"),
        ("initial.x_m", "300"),
    ]);
    let result = run(&inputs);
    let i = &inputs.initial;
    let (v0, gamma0) = (i.speed_m_s, i.flight_path_deg.to_radians());
    let (u0, w0, z0) = (v0 * gamma0.cos(), v0 * gamma0.sin(), i.altitude_m);
    let energy = |s: &Sample| 0.5 * s.world_speed().powi(2) + G0 * s.altitude;
    let e0 = energy(&result.samples[0]);
    for s in &result.samples {
        let t = s.t;
        let z = z0 + w0 * t - 0.5 * G0 * t * t;
        assert!(
            (s.x - (i.x_m + u0 * t)).abs() <= 1e-6 * (1.0 + u0 * t),
            "X at {t}"
        );
        assert!(
            (s.altitude - z).abs() <= 1e-6 * z0,
            "Z at {t}: {} vs {z}",
            s.altitude
        );
        assert!(relative_error(energy(s), e0) <= 1e-8, "energy at {t}");
    }
    let expected = (v0 * v0 + 2.0 * G0 * z0).sqrt();
    let landed = impact(&result);
    let err = relative_error(landed.world_speed(), expected);
    eprintln!("no air: impact speed error {err:e}");
    assert!(
        err <= 1e-6,
        "impact speed {} vs {expected}: {err:e}",
        landed.world_speed()
    );
}

#[test]
fn a_broadside_drop_reaches_the_terminal_velocity() {
    let inputs = planar(&[
        ("rocket.mass_kg", "1000"),
        ("rocket.radius_m", "1"),
        ("rocket.lift_slope_per_rad", "1e-9"),
        ("rocket.friction_drag", "0"),
        ("rocket.induced_drag_factor", "0"),
        ("initial.alpha_deg", "90"),
        ("initial.alpha_rate_deg_s", "0"),
        ("initial.flight_path_deg", "-90"),
        ("initial.speed_m_s", "10"),
        ("initial.altitude_m", "1000000"),
        ("atmosphere.model", "constant"),
        ("atmosphere.density_kg_m3", "1.225"),
        ("run.stop_at_ground", "false"),
        ("run.duration_s", "150"),
    ]);
    let result = run(&inputs);
    let body = Body::new(&inputs);
    let broadside_drag = 2.0 * std::f64::consts::PI / (4.0 + std::f64::consts::PI);
    let terminal = (2.0 * body.mass * G0 / (1.225 * body.area * broadside_drag)).sqrt();
    let last = result.samples.last().unwrap();
    let err = relative_error(last.frame_speed, terminal);
    eprintln!("terminal: V = {} vs {terminal}: {err:e}", last.frame_speed);
    // V approaches V_t as 1 − 2 exp(−2gt/V_t): below 1e-12 after 150 s here.
    assert!(
        err <= 1e-6,
        "V = {} vs V_t = {terminal}: {err:e}",
        last.frame_speed
    );
}

#[test]
fn a_constant_wind_carries_the_body_and_changes_nothing_else() {
    let calm = run(&planar(&[]));
    for wind in ["-15", "20"] {
        let w: f64 = wind.parse().unwrap();
        let windy = run(&planar(&[("wind.speed_m_s", wind)]));
        let (a, b) = (impact(&calm), impact(&windy));
        assert!((a.t - b.t).abs() <= 1e-6, "impact time {} vs {}", a.t, b.t);
        let shift = b.x - a.x;
        eprintln!(
            "wind {w}: Δt = {:e} s, ΔX − Wt = {:e} m",
            b.t - a.t,
            shift - w * a.t
        );
        assert!(
            (shift - w * a.t).abs() <= 1e-6 * a.x.abs(),
            "X moved {shift} vs {}",
            w * a.t
        );
        assert!((a.alpha - b.alpha).abs() <= 1e-6, "α at impact");
    }
}

#[test]
fn a_one_row_profile_is_that_constant_wind() {
    let constant = run(&planar(&[("wind.speed_m_s", "12")]));
    let profile = run(&planar(&[("wind.profile", "[[500, 12]]")]));
    assert_eq!(constant.summary, profile.summary);
}

/// Linear pitch with damping: α̈ = ω²-term + (ρVSl²C_mq/(4I)) α̇ at constant V, so
/// successive turning points decay as exp(−ρVSl²|C_mq| t/(8I)).
#[test]
fn damping_decays_the_oscillation_at_the_linear_rate() {
    let inputs = preset_with(
        "ariane5-om",
        &[
            ("run.model", "direct"),
            ("aero.model", "small-angle"),
            ("rocket.friction_drag", "0"),
            ("rocket.pitch_damping", "-0.02"),
            ("atmosphere.model", "constant"),
            ("atmosphere.density_kg_m3", "1.225"),
            ("initial.alpha_rate_deg_s", "0"),
            ("run.rtol", "1e-11"),
            ("run.atol", "1e-14"),
        ],
    );
    let result = run(&inputs);
    let body = Body::new(&inputs);
    let v = inputs.initial.speed_m_s;
    let rate = 1.225 * v * body.area * body.length.powi(2) * 0.02 / (8.0 * body.inertia);
    let turning: Vec<&Sample> = result
        .samples
        .iter()
        .zip(&result.kinds)
        .filter(|(_, k)| **k == PointKind::TurningPoint)
        .map(|(s, _)| s)
        .collect();
    assert!(turning.len() >= 5, "{} turning points", turning.len());
    for pair in turning.windows(2) {
        let observed = (pair[0].alpha.abs() / pair[1].alpha.abs()).ln() / (pair[1].t - pair[0].t);
        let err = relative_error(observed, rate);
        eprintln!("damping: decay rate {observed} vs {rate}: {err:e}");
        assert!(err <= 1e-6, "decay rate {observed} vs {rate}: {err:e}");
    }
}

/// The neglected term of the free-fall frame is the offset g t of the relative velocity. With
/// L = ρ S V_max (2 C_max + C′_max) / (2m) the Lipschitz constant of the aerodynamic
/// acceleration in the velocity, Grönwall bounds the difference of the two velocities by
/// L g t²/2 · e^{Lt} and of the positions by L g T³/6 · e^{LT}.
#[test]
fn a_heavy_body_over_a_short_fall_lands_where_direct_says_within_the_neglected_term() {
    let sets = [
        ("initial.altitude_m", "200"),
        ("initial.flight_path_deg", "0"),
        ("initial.alpha_deg", "5"),
    ];
    let p = run(&planar(&sets));
    let mut direct_sets = sets.to_vec();
    direct_sets.push(("run.model", "direct"));
    let d = run(&planar(&direct_sets));
    let (a, b) = (impact(&p), impact(&d));
    let inputs = planar(&sets);
    let body = Body::new(&inputs);
    let v_max = p.samples.iter().map(|s| s.frame_speed).fold(0.0, f64::max);
    // Full-circle bounds: |C| ≤ C_D0 + K C_Lα²/4 + 2π/(4+π) + C_Lα/2, |C′| ≤ C_Lα + K C_Lα² + 2π/4.
    let r = &inputs.rocket;
    let c_max = r.friction_drag
        + r.induced_drag_factor * r.lift_slope_per_rad.powi(2) / 4.0
        + 2.0 * std::f64::consts::PI / (4.0 + std::f64::consts::PI)
        + r.lift_slope_per_rad / 2.0;
    let c_slope_max = r.lift_slope_per_rad
        + r.induced_drag_factor * r.lift_slope_per_rad.powi(2)
        + std::f64::consts::PI / 2.0;
    let rho = body.initial_density();
    let l = rho * body.area * v_max * (2.0 * c_max + c_slope_max) / (2.0 * body.mass);
    let t = a.t.max(b.t);
    let bound = l * G0 * t.powi(3) / 6.0 * (l * t).exp();
    let dx = (a.x - b.x).abs();
    eprintln!(
        "heavy short fall: |ΔX| = {dx:.4} m, bound {bound:.4} m, X = {:.1} m",
        a.x
    );
    assert!(dx <= bound, "|ΔX| = {dx} m > bound {bound} m");
    // The bound is tight enough to mean something: a small part of the distance flown.
    assert!(
        bound < 0.01 * a.x,
        "bound {bound} m against {} m downrange",
        a.x
    );
}

/// With g → 0, `planar` differs from `direct` only by −γ̈ in the pitch balance: the linear
/// response to it, e(t) = ∫ sin(ω(t−s))/ω (−γ̈) ds, is at most ∫₀ᵗ (t−s)|γ̈(s)| ds.
#[test]
fn without_gravity_planar_follows_direct_on_alpha() {
    let sets = [
        ("initial.alpha_deg", "5"),
        ("atmosphere.model", "constant"),
        ("atmosphere.density_kg_m3", "1.225"),
        ("run.output_step_s", "0.05"),
        ("run.duration_s", "60"),
        ("run.stop_at_ground", "false"),
    ];
    let inputs = planar(&sets);
    let valid = tumble_core::preset::validate(&inputs).unwrap();
    let cancel = AtomicBool::new(false);
    let weightless = tumble_core::sim::run_planar_with_gravity(valid, 0.0, &cancel).unwrap();
    let weighing = tumble_core::sim::run_planar_with_gravity(valid, G0, &cancel).unwrap();
    let mut direct_sets = sets.to_vec();
    direct_sets.push(("run.model", "direct"));
    let d = run(&planar(&direct_sets));
    let grid = |r: &Run| -> Vec<Sample> {
        r.samples
            .iter()
            .zip(&r.kinds)
            .filter(|(_, k)| **k == PointKind::Grid)
            .map(|(s, _)| *s)
            .collect()
    };
    let (p, p_g, d) = (grid(&weightless), grid(&weighing), grid(&d));
    assert_eq!(p.len(), d.len());
    // γ̇ of direct from its samples, then γ̈ by central differences.
    let body = Body::new(&inputs);
    let gamma_rate: Vec<f64> = d
        .iter()
        .map(|s| {
            let lift = body.aero.at(s.alpha).lift;
            1.225 * body.area * s.frame_speed * lift / (2.0 * body.mass)
        })
        .collect();
    let h = d[1].t - d[0].t;
    let mut bound = 0.0f64;
    let mut worst_excess = f64::NEG_INFINITY;
    let mut worst_with_g = 0.0f64;
    for k in 1..d.len() - 1 {
        let t = d[k].t;
        let integral: f64 = (1..=k)
            .map(|j| {
                let acc = (gamma_rate[(j + 1).min(d.len() - 1)] - gamma_rate[j - 1]) / (2.0 * h);
                (t - d[j].t) * acc.abs() * h
            })
            .sum();
        bound = bound.max(integral);
        let e = (p[k].alpha - d[k].alpha).abs();
        worst_excess = worst_excess.max(e - integral);
        worst_with_g = worst_with_g.max((p_g[k].alpha - d[k].alpha).abs());
    }
    // The bound is that of the linear response. C_M = ½C_Mα sin 2α is not linear: over an
    // excursion e its slope changes by a factor 1 ± 2|tan 2α| e, and |α| ≤ 10.1° here, so
    // the second-order part is at most 0.73 e² ≤ bound².
    let allowance = bound * bound;
    eprintln!("g → 0: bound {bound:e}, excess {worst_excess:e}, with g {worst_with_g:e}");
    assert!(
        worst_excess <= allowance,
        "α differs by {worst_excess:e} rad beyond the γ̈ bound {bound:e} (allowed {allowance:e})"
    );
    assert!(bound < 1e-2, "bound {bound} rad");
    // With gravity the difference is of another size: the test can tell them apart.
    assert!(
        worst_with_g > 10.0 * bound,
        "with g: {worst_with_g} rad vs bound {bound}"
    );
}

/// `initial.alpha_rate_deg_s` is α̇ in every formulation: planar starts θ̇ at α̇₀ + γ̇(0),
/// and γ̇(0) = (L/m − g cos γ)/V is −0.65°/s for Ariane 5 at 2 km.
#[test]
fn the_initial_rate_is_that_of_alpha() {
    use tumble_core::model::formulation::Formulation;
    let inputs = planar(&[]);
    let i = &inputs.initial;
    let initial = [
        i.alpha_deg.to_radians(),
        i.alpha_rate_deg_s.to_radians(),
        i.speed_m_s,
        i.flight_path_deg.to_radians(),
    ];
    let body = Body::new(&inputs);
    let sys = tumble_core::model::planar::Planar::new(
        body.clone(),
        tumble_core::model::Wind::new(&inputs.wind),
        true,
        initial,
    );
    let theta_rate = sys.initial_state()[1].to_degrees();
    let c = body.aero.at(initial[0]);
    let lift_acc = body.force_per_mass() * body.initial_density() * 150.0 * 150.0 * c.lift;
    let gamma_rate = ((lift_acc - G0 * initial[3].cos()) / 150.0).to_degrees();
    assert!((gamma_rate + 0.65).abs() < 0.005, "γ̇(0) = {gamma_rate}°/s");
    assert!(
        (theta_rate - (1.0 + gamma_rate)).abs() < 1e-12,
        "θ̇₀ = {theta_rate}°/s"
    );
    let first = run(&inputs).samples[0];
    assert!((first.alpha_rate.to_degrees() - 1.0).abs() < 1e-12);
    assert!((first.alpha.to_degrees() - 85.0).abs() < 1e-12);
}

/// The planar presets show what their descriptions say.
#[test]
fn the_planar_presets_land_where_their_descriptions_say() {
    let frm = tumble_core::preset::load("ariane5-frm").unwrap();
    let mut planar = tumble_core::preset::load("ariane5-frm-planar").unwrap();
    (planar.name, planar.description) = (frm.name.clone(), frm.description.clone());
    planar.run.model = frm.run.model;
    planar.run.stop_at_ground = frm.run.stop_at_ground;
    assert_eq!(
        planar, frm,
        "only the model and the stop at the ground differ"
    );
    let landed = *impact(&run(
        &tumble_core::preset::load("ariane5-frm-planar").unwrap()
    ));
    assert_eq!(
        (
            landed.t.round(),
            landed.x.round(),
            landed.world_speed().round()
        ),
        (40.0, 1027.0, 242.0)
    );
    let debris = tumble_core::preset::load("light-debris-65km").unwrap();
    let result = run(&debris);
    // It tumbles between two turning points, ~200 s in, then oscillates (not an OM of 787°).
    let mode = result.summary.mode;
    assert_eq!(
        mode.kind,
        tumble_core::sim::mode::ModeKind::FrmToOm,
        "{mode:?}"
    );
    assert!(mode.amplitude_deg.unwrap() < 90.0, "{mode:?}");
    let landed = *impact(&result);
    assert_eq!(
        (landed.t.round(), landed.world_speed().round()),
        (350.0, 159.0)
    );
    assert!((landed.x / 1e3 - 415.5).abs() < 0.5, "X = {} m", landed.x);
}
