//! Mode maps: the fall mode over a grid of two inputs, beside what the pendulum picture of
//! docs/model.md, "Reference cases" predicts from the initial state alone.

use super::{self as sweep, Cancelled, Control, MAX_RUNS, SweepError};
use crate::RunError;
use crate::model::Inputs;
use crate::model::body::Body;
use crate::sim::Keep;
use crate::sim::mode::{FallMode, ModeKind};

/// A map axis's values from a list or a range, sorted, with duplicates dropped.
pub fn axis_values(text: &str) -> Result<Vec<f64>, SweepError> {
    let mut values = sweep::parse_values(text)?;
    values.sort_by(f64::total_cmp);
    values.dedup();
    Ok(values)
}

/// Whether the pendulum picture says the body tumbles: α̈ = q C_M(α) is a pendulum in 2α with
/// potential U(α) = ¼ q C_Mα cos 2α, and the body goes over the top when its energy
/// ½α̇₀² + U(α₀) exceeds the barrier, max U = ¼ q₀ |C_Mα|. The usual statement writes the barrier as
/// U(90°) = −¼ q₀ C_Mα, its value for a < 0; |C_Mα| also covers a > 0, whose barrier is at 0°.
pub fn predicts_tumbling(inputs: &Inputs) -> bool {
    let body = Body::new(inputs);
    let q0 = body.q(body.initial_density(), inputs.initial.speed_m_s);
    let cm_alpha = inputs.rocket.moment_slope();
    let alpha0 = inputs.initial.alpha_deg.to_radians();
    let rate0 = inputs.initial.alpha_rate_deg_s.to_radians();
    let energy = 0.5 * rate0 * rate0 + 0.25 * q0 * cm_alpha * (2.0 * alpha0).cos();
    energy > 0.25 * q0 * cm_alpha.abs()
}

/// Whether a run started tumbling (FRM, FRM→OM) or oscillating (OM, OM→FRM); `None` when the
/// analysis could not tell.
pub fn starts_tumbling(kind: ModeKind) -> Option<bool> {
    match kind {
        ModeKind::FullRevolution | ModeKind::FrmToOm => Some(true),
        ModeKind::Oscillatory | ModeKind::OmToFrm => Some(false),
        ModeKind::Undetermined => None,
    }
}

/// One grid cell: the simulated mode (or why the run failed) and the prediction.
#[derive(Debug, Clone, PartialEq)]
pub struct Cell {
    pub x: f64,
    pub y: f64,
    pub mode: Result<FallMode, RunError>,
    pub predicted_tumbling: bool,
}

impl Cell {
    /// Whether the run started tumbling; `None` if it failed or its mode is undetermined.
    pub fn simulated_tumbling(&self) -> Option<bool> {
        self.mode
            .as_ref()
            .ok()
            .and_then(|m| starts_tumbling(m.kind))
    }

    /// Whether the simulation and the pendulum picture agree on how the body starts; `None`
    /// where the simulation gives no OM or FRM to compare.
    pub fn agrees(&self) -> Option<bool> {
        self.simulated_tumbling()
            .map(|tumbles| tumbles == self.predicted_tumbling)
    }
}

/// The fall mode over `xs` × `ys`; cell (i, j) is `cells[j * xs.len() + i]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    pub x_key: String,
    pub y_key: String,
    pub xs: Vec<f64>,
    pub ys: Vec<f64>,
    pub cells: Vec<Cell>,
}

impl Grid {
    pub fn cell(&self, i: usize, j: usize) -> &Cell {
        &self.cells[j * self.xs.len() + i]
    }

    /// Whether the predicted boundary passes within one cell of (i, j): some cell of its 3×3
    /// neighbourhood is predicted otherwise than (i, j).
    pub fn near_predicted_boundary(&self, i: usize, j: usize) -> bool {
        let here = self.cell(i, j).predicted_tumbling;
        let (nx, ny) = (self.xs.len(), self.ys.len());
        (j.saturating_sub(1)..(j + 2).min(ny)).any(|b| {
            (i.saturating_sub(1)..(i + 2).min(nx))
                .any(|a| self.cell(a, b).predicted_tumbling != here)
        })
    }

    /// Cells whose simulated OM or FRM disagrees with the prediction and that lie away from
    /// the predicted boundary: the picture's real failures, as (i, j).
    pub fn disagreements_off_boundary(&self) -> Vec<(usize, usize)> {
        let nx = self.xs.len();
        (0..self.cells.len())
            .map(|k| (k % nx, k / nx))
            .filter(|&(i, j)| {
                self.cell(i, j).agrees() == Some(false) && !self.near_predicted_boundary(i, j)
            })
            .collect()
    }
}

/// The inputs of every cell, row by row (y-major), each validated.
pub fn cell_inputs(
    base: &Inputs,
    (x_key, xs): (&str, &[f64]),
    (y_key, ys): (&str, &[f64]),
) -> Result<Vec<Inputs>, SweepError> {
    let columns = xs
        .iter()
        .map(|&x| sweep::with_value(base, x_key, x))
        .collect::<Result<Vec<_>, _>>()?;
    sweep::numeric_field(y_key)?;
    let mut jobs = Vec::with_capacity(xs.len() * ys.len());
    for &y in ys {
        for column in &columns {
            jobs.push(sweep::with_value(column, y_key, y)?);
        }
    }
    Ok(jobs)
}

/// Runs every cell of the grid in parallel (see [`sweep::run_all`]).
pub fn map(
    base: &Inputs,
    (x_key, xs): (&str, &[f64]),
    (y_key, ys): (&str, &[f64]),
    control: &Control,
) -> Result<Result<Grid, Cancelled>, SweepError> {
    let count = xs.len() * ys.len();
    if count > MAX_RUNS {
        return Err(SweepError::TooMany {
            what: format!("{} × {} cells", xs.len(), ys.len()),
            count,
        });
    }
    let jobs = cell_inputs(base, (x_key, xs), (y_key, ys))?;
    let modes = match sweep::run_all(&jobs, control, Keep::Events, |run| run.summary.mode) {
        Ok(modes) => modes,
        Err(c) => return Ok(Err(c)),
    };
    let cells = modes
        .into_iter()
        .zip(&jobs)
        .enumerate()
        .map(|(k, (mode, inputs))| Cell {
            x: xs[k % xs.len()],
            y: ys[k / xs.len()],
            mode,
            predicted_tumbling: predicts_tumbling(inputs),
        })
        .collect();
    Ok(Ok(Grid {
        x_key: x_key.into(),
        y_key: y_key.into(),
        xs: xs.to_vec(),
        ys: ys.to_vec(),
        cells,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn with(alpha_deg: f64, rate_deg_s: f64) -> Inputs {
        let mut i = Inputs::default();
        i.initial.alpha_deg = alpha_deg;
        i.initial.alpha_rate_deg_s = rate_deg_s;
        i
    }

    #[test]
    fn an_unstable_body_tumbles_from_rest_at_its_barrier_side() {
        let mut i = with(80.0, 0.0);
        i.rocket.cp_cm_offset_m = 1.5;
        assert!(
            !predicts_tumbling(&i),
            "starts at rest beside the stable 90° point"
        );
        i.initial.alpha_rate_deg_s = 20.0;
        assert!(predicts_tumbling(&i));
    }
}
