//! Sweeps and maps: `tumble.sweep` and `tumble.map` with the options and messages of
//! `tumble sweep` and `tumble map`, every run on rayon's pool.

use crate::inputs;
use crate::{convert, errors, wait};
use numpy::PyArray1;
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyDict;
use serde::Serialize;
use tumble_core::RunError;
use tumble_core::model::{Inputs, ModelKind, Root};
use tumble_core::preset::Field;
use tumble_core::report::map::{JsonGrid, predicted};
use tumble_core::report::name;
use tumble_core::sim::mode::FallMode;
use tumble_core::sim::summary::Summary;
use tumble_core::sweep::map::{self as core_map, Grid};
use tumble_core::sweep::{self as core_sweep, Case, Control, SweepError};

/// A sweep's problem as one line naming the option, as `tumble sweep` words it.
fn sweep_error(flag: &str, e: SweepError) -> PyErr {
    match e {
        SweepError::Input(e) => errors::input(e),
        other => errors::input(format!("{flag} {other}")),
    }
}

/// A comma-separated list of serde names (`plus,minus`, `reduced,direct`).
fn names<T: serde::de::DeserializeOwned>(
    flag: &str,
    given: Option<&Bound<'_, PyAny>>,
    allowed: &str,
) -> PyResult<Vec<T>> {
    let Some(given) = given.filter(|g| !g.is_none()) else {
        return Ok(Vec::new());
    };
    let text = convert::names_text(given)?;
    text.split(',')
        .map(|s| {
            serde_json::from_value(serde_json::Value::String(s.trim().into())).map_err(|_| {
                errors::input(format!(
                    "{flag} {text}: `{}` must be one of {allowed}",
                    s.trim()
                ))
            })
        })
        .collect()
}

/// Runs `jobs` on all cores off the GIL, keeping `keep(run)` of each; Ctrl-C cancels.
fn run_jobs<T, F>(py: Python<'_>, jobs: Vec<Inputs>, keep: F) -> PyResult<Vec<Result<T, RunError>>>
where
    T: Send + 'static,
    F: Fn(tumble_core::sim::Run) -> T + Send + Sync + 'static,
{
    let outcome = wait::off_gil(py, move |cancel| {
        let control = Control {
            cancel,
            on_done: &|_| {},
        };
        core_sweep::run_all(&jobs, &control, tumble_core::sim::Keep::Events, keep)
    })?;
    outcome.map_err(|_| PyKeyboardInterrupt::new_err(""))
}

/// The rows of a sweep, one per run in the order of the values (then model, then root).
#[pyclass(module = "tumble", frozen)]
pub struct Sweep {
    field: &'static Field,
    cases: Vec<Case>,
    results: Vec<Result<Summary, RunError>>,
    rows: PyOnceLock<Py<PyAny>>,
}

#[derive(Serialize)]
struct JsonRow<'a> {
    param: &'a str,
    value: f64,
    model: ModelKind,
    /// `None` for a model without a root, as the binary's rows have it.
    root: Option<Root>,
    summary: Option<&'a Summary>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

/// Sweeps ``param`` (a numeric key) of ``inputs_or_preset`` over ``values`` (a list of numbers
/// or ``"V1,V2,..."``) or ``range`` (``"START:STOP:STEP"`` or a tuple, STOP included), for
/// each of ``roots`` (``["plus", "minus"]``) and ``models`` (``["reduced", "direct", "planar"]``),
/// default the preset's, after the ``set=`` overrides. Every run goes on all cores off the
/// GIL; Ctrl-C cancels the sweep.
///
/// A run that fails does not raise: its row has ``"summary": None`` and an ``"error"``.
/// Raises InputError for bad options, with ``tumble sweep``'s message.
#[pyfunction]
#[pyo3(signature = (inputs_or_preset=None, *, param, values=None, range=None, roots=None, models=None, set=None))]
#[allow(clippy::too_many_arguments)]
pub fn sweep(
    py: Python<'_>,
    inputs_or_preset: Option<&Bound<'_, PyAny>>,
    param: &str,
    values: Option<&Bound<'_, PyAny>>,
    range: Option<&Bound<'_, PyAny>>,
    roots: Option<&Bound<'_, PyAny>>,
    models: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<Sweep> {
    let base = inputs::with_set(inputs::resolve(inputs_or_preset)?, set)?;
    let field = core_sweep::numeric_field(param).map_err(|e| sweep_error("--param", e))?;
    let values = match (
        values.filter(|v| !v.is_none()),
        range.filter(|r| !r.is_none()),
    ) {
        (Some(_), Some(_)) => {
            return Err(errors::input("give values or range, not both"));
        }
        (Some(v), None) => core_sweep::parse_list(&convert::values_text(v)?)
            .map_err(|e| sweep_error("--values", e))?,
        (None, Some(r)) => core_sweep::parse_range(&convert::range_text(r)?)
            .map_err(|e| sweep_error("--range", e))?,
        (None, None) => return Err(errors::input("a sweep needs values or range")),
    };
    let roots: Vec<Root> = names("--roots", roots, "plus, minus")?;
    let models: Vec<ModelKind> = names("--models", models, &ModelKind::NAMES.join(", "))?;
    let cases = core_sweep::cases(&base, field.key, &values, &models, &roots)
        .map_err(|e| sweep_error("--param", e))?;
    let jobs: Vec<Inputs> = cases.iter().map(|c| c.inputs.clone()).collect();
    let results = run_jobs(py, jobs, |run| run.summary)?;
    Ok(Sweep {
        field,
        cases,
        results,
        rows: PyOnceLock::new(),
    })
}

/// The numeric columns of `tumble sweep --format csv`, between `mode` and `error`.
const SWEEP_COLUMNS: [&str; 16] = [
    "period_s",
    "centre_deg",
    "amplitude_deg",
    "alpha_rate_min_rad_s",
    "alpha_rate_max_rad_s",
    "transition_time_s",
    "alpha_acc_max_rad_s2",
    "gamma_min_deg",
    "gamma_max_deg",
    "impact_time_s",
    "impact_x_m",
    "impact_speed_m_s",
    "impact_flight_path_deg",
    "end_time_s",
    "end_x_m",
    "end_altitude_m",
];

/// The numbers of one summary in the order of [`SWEEP_COLUMNS`] (NaN where one does not apply).
fn numbers(s: &Summary) -> [f64; 16] {
    let m = &s.mode;
    let i = s.impact.as_ref();
    let o = |v: Option<f64>| v.unwrap_or(f64::NAN);
    [
        o(m.period_s),
        o(m.centre_deg),
        o(m.amplitude_deg),
        o(m.alpha_rate_min_rad_s),
        o(m.alpha_rate_max_rad_s),
        o(m.transition_time_s),
        s.alpha_acc_max_rad_s2,
        s.gamma_min_deg,
        s.gamma_max_deg,
        o(i.map(|i| i.time_s)),
        o(i.map(|i| i.x_m)),
        o(i.map(|i| i.speed_m_s)),
        o(i.map(|i| i.flight_path_deg)),
        s.end.time_s,
        s.end.x_m,
        s.end.altitude_m,
    ]
}

#[pymethods]
impl Sweep {
    /// The rows as dicts, equal to what ``tumble sweep --format json`` prints: ``param``,
    /// ``value``, ``model``, ``root``, ``summary`` (as ``Run.summary``, or None if the run
    /// failed) and, for a failed run, ``error``.
    #[getter]
    fn rows<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let rows = self.rows.get_or_try_init(py, || {
            let rows: Vec<JsonRow> = self
                .cases
                .iter()
                .zip(&self.results)
                .map(|(case, result)| JsonRow {
                    param: self.field.key,
                    value: case.value,
                    model: case.model,
                    root: case.reported_root(),
                    summary: result.as_ref().ok(),
                    error: result.as_ref().err().map(ToString::to_string),
                })
                .collect();
            Ok::<_, PyErr>(convert::to_python(py, &rows)?.unbind())
        })?;
        Ok(rows.bind(py).clone())
    }

    /// The swept key.
    #[getter]
    fn param(&self) -> &'static str {
        self.field.key
    }

    /// How many runs failed.
    #[getter]
    fn failed(&self) -> usize {
        self.results.iter().filter(|r| r.is_err()).count()
    }

    /// The rows as a pandas DataFrame with the columns of ``tumble sweep --format csv``
    /// (``param, value, model, root, mode, period_s, …, end_altitude_m, error``); NaN where a
    /// metric does not apply or the run failed (needs pandas).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let n = self.cases.len();
        let columns = PyDict::new(py);
        let text = |f: &dyn Fn(&Case) -> String| self.cases.iter().map(f).collect::<Vec<_>>();
        columns.set_item("param", vec![self.field.key; n])?;
        columns.set_item(
            "value",
            PyArray1::from_vec(py, self.cases.iter().map(|c| c.value).collect()),
        )?;
        columns.set_item("model", text(&|c| name(&c.model)))?;
        // Empty for a model without a root, as in the binary's CSV.
        let root = |c: &Case| c.reported_root().map(|r| name(&r)).unwrap_or_default();
        columns.set_item("root", text(&root))?;
        let modes: Vec<Option<&str>> = self
            .results
            .iter()
            .map(|r| r.as_ref().ok().map(|s| s.mode.kind.label()))
            .collect();
        columns.set_item("mode", modes)?;
        let rows: Vec<[f64; 16]> = self
            .results
            .iter()
            .map(|r| r.as_ref().map_or([f64::NAN; 16], numbers))
            .collect();
        for (k, column) in SWEEP_COLUMNS.iter().enumerate() {
            columns.set_item(
                *column,
                PyArray1::from_vec(py, rows.iter().map(|r| r[k]).collect()),
            )?;
        }
        let errors: Vec<Option<String>> = self
            .results
            .iter()
            .map(|r| r.as_ref().err().map(ToString::to_string))
            .collect();
        columns.set_item("error", errors)?;
        crate::convert::pandas(py)?
            .getattr("DataFrame")?
            .call1((columns,))
    }

    fn __len__(&self) -> usize {
        self.cases.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "<tumble.Sweep {}: {} runs, {} failed>",
            self.field.key,
            self.cases.len(),
            self.failed()
        )
    }
}

/// The fall mode over a grid of two inputs.
#[pyclass(module = "tumble", frozen)]
pub struct Map {
    grid: Grid,
    cells: PyOnceLock<Py<PyAny>>,
}

fn axis(
    flag: &str,
    key: &str,
    values_flag: &str,
    given: &Bound<'_, PyAny>,
) -> PyResult<(&'static Field, Vec<f64>)> {
    let field = core_sweep::numeric_field(key).map_err(|e| sweep_error(flag, e))?;
    let text = convert::values_text(given)?;
    let values = core_map::axis_values(&text).map_err(|e| sweep_error(values_flag, e))?;
    Ok((field, values))
}

/// Maps the fall mode over ``x`` × ``y`` (two numeric keys) of ``inputs_or_preset``, with
/// ``xs`` and ``ys`` each a list of numbers, ``"V1,V2,..."`` or ``"START:STOP:STEP"`` (sorted,
/// duplicates dropped), after the ``set=`` overrides; each cell beside what the pendulum
/// picture predicts from the initial state. All cores, off the GIL; Ctrl-C cancels.
///
/// Raises InputError for bad options, with ``tumble map``'s message.
#[pyfunction]
#[pyo3(signature = (inputs_or_preset=None, *, x, xs, y, ys, set=None))]
pub fn map(
    py: Python<'_>,
    inputs_or_preset: Option<&Bound<'_, PyAny>>,
    x: &str,
    xs: &Bound<'_, PyAny>,
    y: &str,
    ys: &Bound<'_, PyAny>,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<Map> {
    let base = inputs::with_set(inputs::resolve(inputs_or_preset)?, set)?;
    let (xf, xs) = axis("--x", x, "--xs", xs)?;
    let (yf, ys) = axis("--y", y, "--ys", ys)?;
    if xf.key == yf.key {
        return Err(errors::input(format!(
            "--y {}: the same key as --x; a map needs two different inputs",
            yf.key
        )));
    }
    let (xk, yk) = (xf.key, yf.key);
    let outcome = wait::off_gil(py, move |cancel| {
        let control = Control {
            cancel,
            on_done: &|_| {},
        };
        core_map::map(&base, (xk, &xs), (yk, &ys), &control)
    })?;
    let grid = outcome
        .map_err(|e| sweep_error("--xs/--ys", e))?
        .map_err(|_| PyKeyboardInterrupt::new_err(""))?;
    Ok(Map {
        grid,
        cells: PyOnceLock::new(),
    })
}

#[pymethods]
impl Map {
    /// The cells as dicts, x fastest then y, equal to the ``cells`` of ``tumble map --format
    /// json``: ``x``, ``y``, ``mode`` (the fall mode and its metrics, None if the run failed),
    /// ``predicted`` (``"OM"`` or ``"FRM"``), ``agrees`` (None where there is nothing to
    /// compare) and, for a failed run, ``error``.
    #[getter]
    fn cells<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let cells = self.cells.get_or_try_init(py, || {
            let cells = JsonGrid::new(&self.grid).cells;
            Ok::<_, PyErr>(convert::to_python(py, &cells)?.unbind())
        })?;
        Ok(cells.bind(py).clone())
    }

    /// The horizontal axis: ``{"param": key, "values": [...]}``.
    #[getter]
    fn x<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("param", &self.grid.x_key)?;
        d.set_item("values", self.grid.xs.clone())?;
        Ok(d)
    }

    /// The vertical axis: ``{"param": key, "values": [...]}``.
    #[getter]
    fn y<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        d.set_item("param", &self.grid.y_key)?;
        d.set_item("values", self.grid.ys.clone())?;
        Ok(d)
    }

    /// The cells as a pandas DataFrame with the columns of ``tumble map --format csv`` (the
    /// two keys, ``mode``, ``predicted``, ``agrees``, ``period_s``, ``centre_deg``,
    /// ``amplitude_deg``, ``transition_time_s``, ``error``); NaN where a metric does not apply.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let cells = &self.grid.cells;
        let columns = PyDict::new(py);
        let num = |f: &dyn Fn(&core_map::Cell) -> Option<f64>| {
            PyArray1::from_vec(py, cells.iter().map(|c| f(c).unwrap_or(f64::NAN)).collect())
        };
        let mode = |f: fn(&FallMode) -> Option<f64>| {
            num(&|c: &core_map::Cell| c.mode.as_ref().ok().and_then(f))
        };
        columns.set_item(&self.grid.x_key, num(&|c| Some(c.x)))?;
        columns.set_item(&self.grid.y_key, num(&|c| Some(c.y)))?;
        let kinds: Vec<Option<&str>> = cells
            .iter()
            .map(|c| c.mode.as_ref().ok().map(|m| m.kind.label()))
            .collect();
        columns.set_item("mode", kinds)?;
        columns.set_item("predicted", cells.iter().map(predicted).collect::<Vec<_>>())?;
        columns.set_item(
            "agrees",
            cells.iter().map(|c| c.agrees()).collect::<Vec<_>>(),
        )?;
        columns.set_item("period_s", mode(|m| m.period_s))?;
        columns.set_item("centre_deg", mode(|m| m.centre_deg))?;
        columns.set_item("amplitude_deg", mode(|m| m.amplitude_deg))?;
        columns.set_item("transition_time_s", mode(|m| m.transition_time_s))?;
        let errors: Vec<Option<String>> = cells
            .iter()
            .map(|c| c.mode.as_ref().err().map(ToString::to_string))
            .collect();
        columns.set_item("error", errors)?;
        crate::convert::pandas(py)?
            .getattr("DataFrame")?
            .call1((columns,))
    }

    fn __len__(&self) -> usize {
        self.grid.cells.len()
    }

    fn __repr__(&self) -> String {
        format!(
            "<tumble.Map {} × {}: {} × {} cells>",
            self.grid.x_key,
            self.grid.y_key,
            self.grid.xs.len(),
            self.grid.ys.len()
        )
    }
}
