//! One run: `tumble.run` and the `Run` it returns.

use crate::inputs::{self, Inputs};
use crate::{convert, errors, wait};
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyDict, PyList};
use tumble_core::model::formulation::Sample;
use tumble_core::sim::PointKind;

/// How a column is read off a sample.
pub type Column = fn(&Sample) -> f64;

/// The CSV's columns, in its order, each with how it is read off a sample (exactly as the
/// CSV writes it, so the arrays equal the CSV value for value).
pub const COLUMNS: [(&str, Column); 8] = [
    ("t_s", |s| s.t),
    ("alpha_deg", |s| s.alpha.to_degrees()),
    ("alpha_rate_deg_s", |s| s.alpha_rate.to_degrees()),
    ("alpha_acc_rad_s2", |s| s.alpha_acc),
    ("speed_m_s", |s| s.frame_speed),
    ("gamma_deg", |s| s.gamma.to_degrees()),
    ("x_m", |s| s.x),
    ("altitude_m", |s| s.altitude),
];

/// The result of one run: its summary, its time series and its events.
#[pyclass(module = "tumble", frozen)]
pub struct Run {
    inputs: tumble_core::Inputs,
    run: tumble_core::sim::Run,
    summary: PyOnceLock<Py<PyAny>>,
    series: PyOnceLock<Py<PyDict>>,
}

/// Runs `inputs_or_preset` (an ``Inputs``, a preset name or a path; default ``ariane5-frm``)
/// with the ``set=`` overrides (a dict ``{key: value}`` or a list of ``"KEY=VALUE"``), off the
/// GIL. Ctrl-C cancels it within one solver step.
///
/// Raises InputError for bad input and RunError when the run diverges, with the command
/// line's message.
#[pyfunction]
#[pyo3(signature = (inputs_or_preset=None, set=None))]
pub fn run(
    py: Python<'_>,
    inputs_or_preset: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<Run> {
    let inputs = inputs::with_set(inputs::resolve(inputs_or_preset)?, set)?;
    let (inputs, result) = wait::off_gil(py, move |cancel| {
        let result = tumble_core::run(&inputs, cancel);
        (inputs, result)
    })?;
    let run = result.map_err(errors::run)?;
    Ok(Run {
        inputs,
        run,
        summary: PyOnceLock::new(),
        series: PyOnceLock::new(),
    })
}

fn kind_name(kind: PointKind) -> Option<&'static str> {
    match kind {
        PointKind::MomentZero => Some("moment_zero"),
        PointKind::TurningPoint => Some("turning_point"),
        PointKind::Impact => Some("impact"),
        PointKind::Grid | PointKind::End => None,
    }
}

#[pymethods]
impl Run {
    /// The summary as a dict, equal to what ``tumble run --format json`` prints: the fall mode
    /// and its metrics, the small-angle regime, impact, end state and solver cost.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let s = self.summary.get_or_try_init(py, || {
            Ok::<_, PyErr>(convert::to_python(py, &self.run.summary)?.unbind())
        })?;
        Ok(s.bind(py).clone())
    }

    /// The time series as a dict of NumPy float64 arrays named like the CSV's columns
    /// (``t_s``, ``alpha_deg``, ``alpha_rate_deg_s``, ``alpha_acc_rad_s2``, ``speed_m_s``,
    /// ``gamma_deg``, ``x_m``, ``altitude_m``): the output grid plus every event, in time order,
    /// equal to ``tumble run --format csv`` value for value.
    #[getter]
    fn series<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = self.series.get_or_try_init(py, || {
            let d = PyDict::new(py);
            for (name, get) in COLUMNS {
                let column: Vec<f64> = self.run.samples.iter().map(get).collect();
                d.set_item(name, PyArray1::from_vec(py, column))?;
            }
            Ok::<_, PyErr>(d.unbind())
        })?;
        Ok(d.bind(py).clone())
    }

    /// The events of the run, in time order: a list of dicts with ``kind``
    /// (``"moment_zero"``: C_M = 0, ``"turning_point"``: α̇ = 0, ``"impact"``: ground contact)
    /// and the state there under the series' column names.
    #[getter]
    fn events<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyList>> {
        let out = PyList::empty(py);
        for (sample, &kind) in self.run.samples.iter().zip(&self.run.kinds) {
            let Some(name) = kind_name(kind) else {
                continue;
            };
            let d = PyDict::new(py);
            d.set_item("kind", name)?;
            for (column, get) in COLUMNS {
                d.set_item(column, get(sample))?;
            }
            out.append(d)?;
        }
        Ok(out)
    }

    /// The inputs this run ran with.
    #[getter]
    fn inputs(&self) -> Inputs {
        Inputs {
            inner: self.inputs.clone(),
        }
    }

    /// The time series as a pandas DataFrame, one column per series key (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let pandas = crate::convert::pandas(py)?;
        pandas.getattr("DataFrame")?.call1((self.series(py)?,))
    }

    fn __repr__(&self) -> String {
        let s = &self.run.summary;
        format!(
            "<tumble.Run {:?}: {}, {} points, end t = {} s>",
            self.inputs.name,
            s.mode.kind.label(),
            self.run.samples.len(),
            s.end.time_s
        )
    }
}

/// Seconds one solve of `inputs_or_preset` takes in Rust, averaged over `repeats` solves in
/// a row on the worker `run` would use: the yardstick for what `run` adds (`python/bench.py`).
#[pyfunction]
#[pyo3(signature = (inputs_or_preset=None, repeats=1000))]
pub fn _solve_seconds(
    py: Python<'_>,
    inputs_or_preset: Option<&Bound<'_, PyAny>>,
    repeats: u32,
) -> PyResult<f64> {
    let inputs = inputs::resolve(inputs_or_preset)?;
    let repeats = repeats.max(1);
    wait::off_gil(py, move |cancel| {
        let start = std::time::Instant::now();
        for _ in 0..repeats {
            std::hint::black_box(tumble_core::run(std::hint::black_box(&inputs), cancel))
                .map_err(errors::run)?;
        }
        Ok(start.elapsed().as_secs_f64() / f64::from(repeats))
    })?
}
