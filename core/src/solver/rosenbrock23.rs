//! The modified Rosenbrock triple of MATLAB's `ode23s`: a second-order W-method with a
//! third-order error estimate and its own interpolant. Shampine & Reichelt, "The MATLAB ODE
//! Suite", SIAM J. Sci. Comput. 18 (1997), §3.
//!
//! The Jacobian and ∂f/∂t are formed by forward differences; nalgebra's fixed-size LU keeps
//! every step on the stack.

use super::{Attempt, DenseOutput, Method, OdeSystem, State, Tolerance};
use nalgebra::{Const, DimMin, SMatrix};

/// d = 1/(2 + √2).
const D: f64 = 0.292_893_218_813_452_5;
/// e32 = 6 + √2.
const E32: f64 = 7.414_213_562_373_095;

#[derive(Debug, Clone)]
pub struct Rosenbrock23<const N: usize> {
    f0: State<N>,
    f1: State<N>,
    /// Jacobian and time derivative at the current point; `None` until needed.
    jacobian: Option<(SMatrix<f64, N, N>, State<N>)>,
}

impl<const N: usize> Default for Rosenbrock23<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Rosenbrock23<N> {
    pub fn new() -> Self {
        Self {
            f0: State::zeros(),
            f1: State::zeros(),
            jacobian: None,
        }
    }

    fn differentiate<S: OdeSystem<N>>(
        &self,
        sys: &S,
        t: f64,
        y: &State<N>,
        evals: &mut u64,
    ) -> (SMatrix<f64, N, N>, State<N>) {
        let sqrt_eps = f64::EPSILON.sqrt();
        let mut j = SMatrix::<f64, N, N>::zeros();
        for c in 0..N {
            let delta = sqrt_eps * y[c].abs().max(1e-3);
            let mut yp = *y;
            yp[c] += delta;
            j.set_column(c, &((sys.rhs(t, &yp) - self.f0) / delta));
        }
        let dt = sqrt_eps * t.abs().max(1e-3);
        let df_dt = (sys.rhs(t + dt, y) - self.f0) / dt;
        *evals += N as u64 + 1;
        (j, df_dt)
    }
}

#[derive(Debug, Clone, Copy)]
pub struct Rosenbrock23Dense<const N: usize> {
    t0: f64,
    h: f64,
    y0: State<N>,
    k1: State<N>,
    k2: State<N>,
}

impl<const N: usize> DenseOutput<N> for Rosenbrock23Dense<N> {
    fn t0(&self) -> f64 {
        self.t0
    }

    fn eval(&self, t: f64) -> State<N> {
        let s = (t - self.t0) / self.h;
        let w = 1.0 - 2.0 * D;
        self.y0 + (self.k1 * (s * (1.0 - s) / w) + self.k2 * (s * (s - 2.0 * D) / w)) * self.h
    }
}

impl<const N: usize> Method<N> for Rosenbrock23<N>
where
    Const<N>: DimMin<Const<N>, Output = Const<N>>,
{
    type Dense = Rosenbrock23Dense<N>;
    const ORDER: u32 = 2;
    const ERROR_EXPONENT: u32 = 3;

    fn reset<S: OdeSystem<N>>(&mut self, sys: &S, t: f64, y: &State<N>, evals: &mut u64) {
        self.f0 = sys.rhs(t, y);
        self.jacobian = None;
        *evals += 1;
    }

    fn derivative(&self) -> &State<N> {
        &self.f0
    }

    fn attempt<S: OdeSystem<N>>(
        &mut self,
        sys: &S,
        t: f64,
        y: &State<N>,
        h: f64,
        tol: &Tolerance,
        evals: &mut u64,
    ) -> Attempt<N, Rosenbrock23Dense<N>> {
        let (j, df_dt) = match self.jacobian {
            Some(jt) => jt,
            None => {
                let jt = self.differentiate(sys, t, y, evals);
                self.jacobian = Some(jt);
                jt
            }
        };
        let w = SMatrix::<f64, N, N>::identity() - j * (h * D);
        let lu = w.lu();
        // A singular W (h far too large for this Jacobian) yields a non-finite attempt,
        // which the driver rejects and retries with a smaller step.
        let solve = |b: State<N>| {
            lu.solve(&b)
                .unwrap_or_else(|| State::from_element(f64::NAN))
        };
        let f0 = self.f0;
        let k1 = solve(f0 + df_dt * (h * D));
        let f1 = sys.rhs(t + 0.5 * h, &(y + k1 * (0.5 * h)));
        let k2 = solve(f1 - k1) + k1;
        let y1 = y + k2 * h;
        let f2 = sys.rhs(t + h, &y1);
        let k3 = solve(f2 - (k2 - f1) * E32 - (k1 - f0) * 2.0 + df_dt * (h * D));
        *evals += 2;
        self.f1 = f2;
        let err = (k1 - k2 * 2.0 + k3) * (h / 6.0);
        Attempt {
            y1,
            error: tol.norm(&err, y, &y1),
            dense: Rosenbrock23Dense {
                t0: t,
                h,
                y0: *y,
                k1,
                k2,
            },
        }
    }

    fn accept(&mut self) {
        self.f0 = self.f1;
        self.jacobian = None;
    }
}
