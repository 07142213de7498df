//! Between Python values and the command line's text: JSON out through `json.loads` (so a
//! dict equals what `--format json` prints, key order and nulls included), and Python values
//! in as the text `--set` would be given.

use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyModule, PyString};

static JSON_LOADS: PyOnceLock<Py<PyAny>> = PyOnceLock::new();

/// `value` as `json.loads` reads the JSON `tumble` prints for it.
pub fn to_python<'py, T: serde::Serialize>(
    py: Python<'py>,
    value: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let text = serde_json::to_string(value)
        .map_err(|e| pyo3::exceptions::PyValueError::new_err(e.to_string()))?;
    let loads = JSON_LOADS.get_or_try_init(py, || {
        Ok::<_, PyErr>(py.import("json")?.getattr("loads")?.unbind())
    })?;
    loads.bind(py).call1((text,))
}

/// A Python value as the text of `--set KEY=VALUE`: `True`/`False` as `true`/`false`, a
/// float in its shortest exact form, `None` as `default` (an unset optional number).
pub fn value_text(value: &Bound<'_, PyAny>) -> PyResult<String> {
    if value.is_none() {
        Ok("default".into())
    } else if let Ok(b) = value.cast::<PyBool>() {
        Ok(if b.is_true() { "true" } else { "false" }.into())
    } else if let Ok(f) = value.cast::<PyFloat>() {
        // Rust prints the shortest text that parses back to the same f64, as Python's repr.
        Ok(format!("{}", f.value()))
    } else if value.is_instance_of::<PyInt>() || value.is_instance_of::<PyString>() {
        Ok(value.str()?.to_string())
    } else if let Ok(f) = value.extract::<f64>() {
        // NumPy scalars and anything else with __float__.
        Ok(format!("{f}"))
    } else {
        Err(PyTypeError::new_err(format!(
            "a value must be a number, a bool, a str or None, not {}",
            value.get_type().name()?
        )))
    }
}

/// `set=` as `KEY=VALUE` assignments: a mapping of keys to values, or a sequence of
/// `"KEY=VALUE"` strings as on the command line.
pub fn assignments(set: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    key_pairs(
        set,
        "set= takes a dict {key: value} or a list of \"KEY=VALUE\" strings",
        value_text,
    )
}

/// `disperse=` as `KEY=DIST` arguments of `--disperse`: a mapping of keys to distributions
/// (each a dict such as `{"dist": "normal", "sigma": 10}` or the TOML inline table as text),
/// or a sequence of `"KEY=DIST"` strings as on the command line.
pub fn distributions(disperse: Option<&Bound<'_, PyAny>>) -> PyResult<Vec<String>> {
    key_pairs(
        disperse,
        "disperse= takes a dict {key: distribution} or a list of \"KEY=DIST\" strings",
        dist_text,
    )
}

/// A mapping as `KEY=text` with `text(value)`, or a sequence of such strings passed through;
/// one string alone is refused with `takes`, which says what the argument accepts.
fn key_pairs(
    arg: Option<&Bound<'_, PyAny>>,
    takes: &str,
    text: fn(&Bound<'_, PyAny>) -> PyResult<String>,
) -> PyResult<Vec<String>> {
    let Some(arg) = arg.filter(|a| !a.is_none()) else {
        return Ok(Vec::new());
    };
    if let Ok(dict) = arg.cast::<PyDict>() {
        return dict
            .iter()
            .map(|(k, v)| Ok(format!("{}={}", k.extract::<String>()?, text(&v)?)))
            .collect();
    }
    if arg.is_instance_of::<PyString>() {
        return Err(PyTypeError::new_err(format!("{takes}, not one string")));
    }
    let mut out = Vec::new();
    for item in arg.try_iter()? {
        out.push(item?.extract::<String>()?);
    }
    Ok(out)
}

/// One distribution as the TOML inline table `--disperse` takes: text as given, a dict as
/// `{ dist = "normal", sigma = 10 }` (text values quoted, numbers in their shortest exact form).
fn dist_text(dist: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = dist.cast::<PyString>() {
        return Ok(s.to_string());
    }
    let Ok(dict) = dist.cast::<PyDict>() else {
        return Err(PyTypeError::new_err(format!(
            "a distribution must be a dict such as {{\"dist\": \"normal\", \"sigma\": 10}} \
             or its TOML text, not {}",
            dist.get_type().name()?
        )));
    };
    let mut parts = Vec::new();
    for (k, v) in dict.iter() {
        let key = k.extract::<String>()?;
        let value = if let Ok(s) = v.cast::<PyString>() {
            // A JSON string is a TOML basic string.
            serde_json::to_string(&s.to_string())
                .map_err(|e| PyTypeError::new_err(e.to_string()))?
        } else if v.is_none() {
            return Err(PyTypeError::new_err(format!(
                "distribution parameter {key}: a number or a str, not None"
            )));
        } else {
            value_text(&v)?
        };
        parts.push(format!("{key} = {value}"));
    }
    Ok(format!("{{ {} }}", parts.join(", ")))
}

/// A list of numbers given as a Python sequence or as the command line's text, kept as text
/// so the core parses it exactly as the flag would be parsed.
pub fn values_text(values: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = values.cast::<PyString>() {
        return Ok(s.to_string());
    }
    let mut parts = Vec::new();
    for item in values.try_iter()? {
        parts.push(value_text(&item?)?);
    }
    Ok(parts.join(","))
}

/// A range given as `"START:STOP:STEP"` or a `(start, stop, step)` tuple.
pub fn range_text(range: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = range.cast::<PyString>() {
        return Ok(s.to_string());
    }
    let mut parts = Vec::new();
    for item in range.try_iter()? {
        parts.push(value_text(&item?)?);
    }
    Ok(parts.join(":"))
}

/// A list of names given as a Python sequence of str or a comma-separated str.
pub fn names_text(names: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = names.cast::<PyString>() {
        return Ok(s.to_string());
    }
    let mut parts = Vec::new();
    for item in names.try_iter()? {
        parts.push(item?.extract::<String>()?);
    }
    Ok(parts.join(","))
}

/// The pandas module, or an ImportError that says what needs it and how to get it.
pub fn pandas(py: Python<'_>) -> PyResult<Bound<'_, PyModule>> {
    py.import("pandas").map_err(|e| {
        let err = pyo3::exceptions::PyImportError::new_err(
            "to_pandas() needs pandas, which is not installed: pip install pandas",
        );
        err.set_cause(py, Some(e));
        err
    })
}
