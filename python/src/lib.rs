//! The Python module `tumble` (built by maturin as `tumble._tumble`, re-exported by
//! `tumble/__init__.py`): presets, inputs, runs, sweeps, maps and dispersions of `tumble-core`,
//! with the command line's validation and messages. Solves run with the GIL released on rayon's pool
//! while the calling thread watches for Ctrl-C.

mod arrow_stream;
mod convert;
mod errors;
mod inputs;
mod mc;
mod records;
mod run;
mod sweep;
mod wait;

use pyo3::prelude::*;

/// How a rocket, a spent stage or debris falls once its engines stop: trajectory, fall mode
/// (oscillation or tumbling) and impact.
#[pymodule]
fn _tumble(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<errors::InputError>())?;
    m.add("RunError", py.get_type::<errors::RunError>())?;
    m.add("DEFAULT_PRESET", tumble_core::preset::DEFAULT_PRESET)?;
    m.add("MAX_RUNS", tumble_core::sweep::MAX_RUNS)?;
    m.add_class::<inputs::Inputs>()?;
    m.add_class::<run::Run>()?;
    m.add_class::<sweep::Sweep>()?;
    m.add_class::<sweep::Map>()?;
    m.add_class::<mc::Dispersion>()?;
    m.add_function(wrap_pyfunction!(inputs::presets, m)?)?;
    m.add_function(wrap_pyfunction!(inputs::keys, m)?)?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::_solve_seconds, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::sweep, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::map, m)?)?;
    m.add_function(wrap_pyfunction!(mc::mc, m)?)?;
    Ok(())
}
