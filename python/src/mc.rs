//! Dispersion runs: `tumble.mc` with the options and messages of `tumble mc`, every sample on
//! rayon's pool off the GIL, and the `Dispersion` it returns: the summary `--format json`
//! prints and the records `--out FILE.parquet` writes, as Arrow.

use crate::records::Records;
use crate::{arrow_stream, convert, errors, inputs, wait};
use arrow_array::RecordBatch;
use pyo3::exceptions::{PyImportError, PyKeyboardInterrupt, PyRuntimeError, PyTypeError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::PyCapsule;
use std::time::Instant;
use tumble_core::dispersion::records::Meta;
use tumble_core::dispersion::{self, Accumulator, DispersionError, Job, Plan, Shard, Summary};
use tumble_core::preset;
use tumble_core::sweep::Control;

/// A dispersion problem as the exception `tumble mc`'s exit status calls for.
fn mc_error(e: DispersionError) -> PyErr {
    match e {
        DispersionError::Cancelled => PyKeyboardInterrupt::new_err(""),
        other => errors::input(other),
    }
}

/// Runs `range` of `plan`, collecting the summary's numbers and the records as they come.
fn execute(
    plan: &Plan,
    range: std::ops::Range<u64>,
    meta: &Meta,
    control: &Control,
) -> Result<(Accumulator, RecordBatch, f64), PyErr> {
    let started = Instant::now();
    let mut accumulator = Accumulator::default();
    let mut records = Records::new(meta);
    let mut sink = |batch: Vec<dispersion::Outcome>| -> Result<(), PyErrOf> {
        batch.iter().for_each(|o| accumulator.add(o));
        records
            .add(&batch)
            .map_err(|e| PyErrOf(PyRuntimeError::new_err(e.to_string())))
    };
    dispersion::run_block(plan, range, control, &mut sink).map_err(|e| e.0)?;
    let batch = records
        .finish()
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok((accumulator, batch, started.elapsed().as_secs_f64()))
}

/// A `PyErr` that `run_block` can raise its own errors as.
struct PyErrOf(PyErr);

impl From<DispersionError> for PyErrOf {
    fn from(e: DispersionError) -> Self {
        PyErrOf(mc_error(e))
    }
}

/// The result of a dispersion run: its summary and one record per sample.
#[pyclass(module = "tumble", frozen)]
pub struct Dispersion {
    summary: Summary,
    batch: RecordBatch,
    summary_py: PyOnceLock<Py<PyAny>>,
    records_py: PyOnceLock<Py<PyAny>>,
}

/// A dispersion (Monte Carlo) run of ``preset`` (an embedded preset name or a preset file's
/// path; default ``ariane5-frm``) with the options of ``tumble mc``: ``set=`` overrides (a dict
/// ``{key: value}`` or a list of ``"KEY=VALUE"``), ``disperse=`` distributions that add to or
/// replace the preset's ``[dispersion.inputs]`` (a dict ``{key: {"dist": "normal", "sigma":
/// 10}}``, ``{key: 'TOML inline table'}``, or a list of ``"KEY=DIST"``), ``samples`` and
/// ``seed`` (default the preset's ``[dispersion]`` values, else 1000 and 1), and ``shard``
/// (``"K/N"``: block K of N). Every sample runs on all cores off the GIL; Ctrl-C cancels.
///
/// Failed samples do not raise: they are counted in the summary and kept in the records with
/// their error. Raises InputError for bad options, with ``tumble mc``'s message.
#[pyfunction]
#[pyo3(signature = (preset=None, *, set=None, disperse=None, samples=None, seed=None, shard=None))]
pub fn mc(
    py: Python<'_>,
    preset: Option<&Bound<'_, PyAny>>,
    set: Option<&Bound<'_, PyAny>>,
    disperse: Option<&Bound<'_, PyAny>>,
    samples: Option<u64>,
    seed: Option<u64>,
    shard: Option<&str>,
) -> PyResult<Dispersion> {
    let preset = match preset.filter(|p| !p.is_none()) {
        Some(p) if p.cast::<inputs::Inputs>().is_ok() => {
            return Err(PyTypeError::new_err(
                "mc takes a preset's name or path, whose [dispersion] table it reads, not \
                 Inputs; give the changes as set= instead",
            ));
        }
        Some(p) => inputs::name_or_path(p)?,
        None => preset::DEFAULT_PRESET.to_string(),
    };
    // In the command's order: the shard is checked before the preset is read.
    let shard = match shard {
        Some(text) => Shard::parse(text).map_err(mc_error)?,
        None => Shard::WHOLE,
    };
    let set = convert::assignments(set)?;
    let disperse = convert::distributions(disperse)?;
    let setup = dispersion::setup(&preset, &set, &disperse, samples, seed).map_err(mc_error)?;
    let job = Job {
        preset,
        plan: setup.plan,
        samples: setup.samples,
        shard,
    };
    let header = job.header();
    // The package's version, kept the binary's: the records tests compare the two.
    let meta = job.meta(&header, env!("CARGO_PKG_VERSION"));
    let range = shard.block(job.samples);
    let plan = job.plan;
    let (accumulator, batch, wall) = wait::off_gil(py, move |cancel| {
        let control = Control {
            cancel,
            on_done: &|_| {},
        };
        execute(&plan, range, &meta, &control)
    })??;
    let stats = accumulator.run_stats(wall);
    Ok(Dispersion {
        summary: accumulator.summary(header, stats),
        batch,
        summary_py: PyOnceLock::new(),
        records_py: PyOnceLock::new(),
    })
}

/// pyarrow, or an ImportError that says what needs it and how to get it.
fn pyarrow(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("pyarrow").map_err(|e| {
        let err = PyImportError::new_err(
            "the records need pyarrow (15 or newer), which is not installed: pip install pyarrow",
        );
        err.set_cause(py, Some(e));
        err
    })
}

#[pymethods]
impl Dispersion {
    /// The summary as a dict, equal to what ``tumble mc --format json`` prints: the dispersed
    /// distributions, the share of each fall mode with its 95 % interval, and the impact
    /// statistics over all landed samples and by mode.
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let s = self.summary_py.get_or_try_init(py, || {
            Ok::<_, PyErr>(convert::to_python(py, &self.summary)?.unbind())
        })?;
        Ok(s.bind(py).clone())
    }

    /// The records as a ``pyarrow.Table``, one row per sample in sample order, equal to
    /// ``pyarrow.parquet.read_table`` of the file ``tumble mc --out FILE.parquet`` writes:
    /// the same columns (``sample``, one per dispersed key, ``mode``, …, ``error``), types,
    /// values and ``tumble.*`` metadata. Handed over through the Arrow C stream interface,
    /// without a copy. Raises ImportError without pyarrow.
    #[getter]
    fn records<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let table = slf.get().records_py.get_or_try_init(py, || {
            let table = pyarrow(py)?.getattr("table")?.call1((slf,))?;
            Ok::<_, PyErr>(table.unbind())
        })?;
        Ok(table.bind(py).clone())
    }

    /// The records as a pandas DataFrame (needs pyarrow and pandas).
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        convert::pandas(slf.py())?;
        Self::records(slf)?.call_method0("to_pandas")
    }

    /// The records as an Arrow C stream (the Arrow PyCapsule interface), for any library that
    /// reads one, e.g. ``pyarrow.table(d)``. The schema is always the records'; a
    /// ``requested_schema`` is not applied.
    #[pyo3(signature = (requested_schema=None))]
    fn __arrow_c_stream__<'py>(
        &self,
        py: Python<'py>,
        requested_schema: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyCapsule>> {
        let _ = requested_schema;
        arrow_stream::capsule(py, &self.batch)
    }

    /// How many samples ran (the block's, for a shard).
    fn __len__(&self) -> usize {
        self.batch.num_rows()
    }

    fn __repr__(&self) -> String {
        let s = &self.summary;
        format!(
            "<tumble.Dispersion {:?}: {} samples, seed {}, {} failed, {} not landed>",
            s.preset, s.samples, s.seed, s.failed, s.not_landed
        )
    }
}
