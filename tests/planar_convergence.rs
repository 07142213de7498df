//! `planar` converges at each integrator's nominal order: fixed steps over 8 s of the Ariane
//! case at α₀ = 30° with a wind shear and damping (no event on the way), order log₂ of the
//! ratio of successive differences as the step halves (Richardson), since the problem has no
//! closed form. Dopri5 at 32 → 64 → 128 steps: coarser grids are not yet asymptotic (4.5 at
//! 16), finer ones reach rounding.

mod common;

use common::preset_with;
use std::sync::atomic::AtomicBool;
use tumble_core::model::Wind;
use tumble_core::model::body::Body;
use tumble_core::model::planar::Planar;
use tumble_core::solver::{
    DenseOutput, Dopri5, Method, Observer, Options, Rosenbrock23, State, integrate,
};

struct Nothing;

impl Observer<6> for Nothing {
    fn step<D: DenseOutput<6>>(&mut self, _: &D, _: f64) {}
    fn event(&mut self, _: usize, _: f64, _: &State<6>) {}
}

const T_END: f64 = 8.0;

fn end_state<M: Method<6>>(mut method: M, steps: u32) -> State<6> {
    let inputs = preset_with(
        "ariane5-frm",
        &[
            ("run.model", "planar"),
            ("initial.alpha_deg", "30"),
            ("wind.profile", "[[0, 5], [10000, 30]]"),
            ("rocket.pitch_damping", "-0.5"),
        ],
    );
    let i = &inputs.initial;
    let initial = [
        i.alpha_deg.to_radians(),
        i.alpha_rate_deg_s.to_radians(),
        i.speed_m_s,
        i.flight_path_deg.to_radians(),
    ];
    let mut sys = Planar::new(Body::new(&inputs), Wind::new(&inputs.wind), false, initial);
    let y0 = tumble_core::model::formulation::Formulation::initial_state(&sys);
    let out = integrate(
        &mut sys,
        &mut method,
        (0.0, y0),
        T_END,
        &Options::fixed(T_END / steps as f64),
        &AtomicBool::new(false),
        &mut Nothing,
    )
    .expect("fixed steps succeed here");
    assert_eq!(
        out.stats.steps_accepted, steps as u64,
        "no event cut a step"
    );
    out.y
}

fn observed_order<M: Method<6> + Clone>(method: M, coarse: u32) -> f64 {
    let y1 = end_state(method.clone(), coarse);
    let y2 = end_state(method.clone(), 2 * coarse);
    let y4 = end_state(method, 4 * coarse);
    // Each component relative to its size (at least 1): X and Z are thousands of metres,
    // and their rounding would otherwise hide the truncation error of the attitude.
    let scaled = |d: State<6>| {
        (0..6)
            .map(|i| d[i].abs() / y4[i].abs().max(1.0))
            .fold(0.0, f64::max)
    };
    let order = (scaled(y1 - y2) / scaled(y2 - y4)).log2();
    eprintln!("steps {coarse}: observed order {order:.3}");
    order
}

#[test]
fn planar_converges_at_fifth_order_with_dopri5() {
    let order = observed_order(Dopri5::new(), 32);
    assert!((order - 5.0).abs() < 0.3, "observed order {order}");
}

#[test]
fn planar_converges_at_second_order_with_rosenbrock23() {
    let order = observed_order(Rosenbrock23::new(), 32);
    assert!((order - 2.0).abs() < 0.3, "observed order {order}");
}
