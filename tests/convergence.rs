//! Each integrator, at fixed steps on a smooth non-linear, non-autonomous problem, converges
//! at its nominal order (within 0.3), and so does its dense output at its own order.

use std::sync::atomic::AtomicBool;
use tumble_core::solver::{
    DenseOutput, Dopri5, Method, Observer, OdeSystem, Options, Rosenbrock23, State, integrate,
};

/// y₁' = −2t y₁², y₂' = y₁: y₁ = 1/(1+t²), y₂ = atan t.
struct Rational;

impl OdeSystem<2> for Rational {
    fn rhs(&self, t: f64, y: &State<2>) -> State<2> {
        State::<2>::new(-2.0 * t * y[0] * y[0], y[0])
    }
}

fn exact(t: f64) -> State<2> {
    State::<2>::new(1.0 / (1.0 + t * t), t.atan())
}

/// Records the largest error of the dense output at the middle of every step.
#[derive(Default)]
struct MidpointError(f64);

impl Observer<2> for MidpointError {
    fn step<D: DenseOutput<2>>(&mut self, dense: &D, t_end: f64) {
        let t = 0.5 * (dense.t0() + t_end);
        self.0 = self.0.max((dense.eval(t) - exact(t)).amax());
    }
    fn event(&mut self, _: usize, _: f64, _: &State<2>) {}
}

/// Errors at the end point and of the dense output with `steps` fixed steps over [0, 2].
fn errors<M: Method<2>>(mut method: M, steps: u32) -> (f64, f64) {
    let t_end = 2.0;
    let mut observer = MidpointError::default();
    let out = integrate(
        &mut Rational,
        &mut method,
        (0.0, exact(0.0)),
        t_end,
        &Options::fixed(t_end / steps as f64),
        &AtomicBool::new(false),
        &mut observer,
    )
    .expect("fixed steps always succeed here");
    assert_eq!(out.stats.steps_accepted, steps as u64);
    ((out.y - exact(t_end)).amax(), observer.0)
}

fn observed_orders<M: Method<2> + Clone>(method: M, coarse: u32) -> (f64, f64) {
    let (e1, d1) = errors(method.clone(), coarse);
    let (e2, d2) = errors(method, 2 * coarse);
    ((e1 / e2).log2(), (d1 / d2).log2())
}

#[test]
fn dopri5_is_fifth_order_with_fourth_order_dense_output() {
    // 80 → 160 steps: coarser grids are not yet asymptotic (5.5 at 20 → 40), finer ones
    // reach rounding error.
    let (order, dense_order) = observed_orders(Dopri5::new(), 80);
    assert!((order - 5.0).abs() < 0.3, "observed order {order}");
    assert!(dense_order > 4.0 - 0.3, "dense order {dense_order}");
}

#[test]
fn rosenbrock23_is_second_order() {
    let (order, dense_order) = observed_orders(Rosenbrock23::new(), 40);
    assert!((order - 2.0).abs() < 0.3, "observed order {order}");
    assert!(dense_order > 2.0 - 0.3, "dense order {dense_order}");
}
