//! Presets and inputs: load, override like `--set`, read back as a dict or TOML.

use crate::convert;
use crate::errors;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString};
use tumble_core::preset::{self, fields};

/// The embedded presets: a dict of name → description, in the order `tumble presets` lists them.
#[pyfunction]
pub fn presets(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for (name, text) in preset::EMBEDDED {
        let description = preset::parse(text, name)
            .map(|p| p.description)
            .unwrap_or_default();
        out.set_item(*name, description)?;
    }
    Ok(out)
}

/// Every preset key `with_values` and `set=` accept, each with its unit and rule: a dict of
/// key → {"label", "unit", "rule"}, in the order of the core's key table.
#[pyfunction]
pub fn keys(py: Python<'_>) -> PyResult<Bound<'_, PyDict>> {
    let out = PyDict::new(py);
    for f in preset::FIELDS {
        let d = PyDict::new(py);
        d.set_item("label", f.label)?;
        d.set_item("unit", f.unit)?;
        let rule = match f.kind {
            fields::Kind::Number { rule, .. } => rule.describe(f.unit),
            fields::Kind::OptionalNumber { rule, .. } => {
                format!("{} (or None for the default)", rule.describe(f.unit))
            }
            fields::Kind::Choice(c) => format!("one of {}", c.join(", ")),
            fields::Kind::Flag => "true or false".into(),
            fields::Kind::Text => "any text".into(),
            fields::Kind::Rows => "rows of numbers, e.g. [[0, 5], [10000, 30]]".into(),
        };
        d.set_item("rule", rule)?;
        out.set_item(f.key, d)?;
    }
    Ok(out)
}

/// The inputs of one run: a preset with any overrides, always valid.
///
/// Make one with ``Inputs.load(name_or_path)``; ``with_values`` gives a copy with some keys
/// changed, checked like ``--set``. ``inputs["rocket.mass_kg"]`` reads a key.
#[pyclass(module = "tumble", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct Inputs {
    pub inner: tumble_core::Inputs,
}

/// A preset name or a path (str or os.PathLike) as text.
pub fn name_or_path(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    if let Ok(s) = obj.cast::<PyString>() {
        return Ok(s.to_string());
    }
    let path = obj.py().import("os")?.getattr("fspath")?.call1((obj,))?;
    path.extract()
}

/// `obj` as inputs: an `Inputs`, or a preset name or path to load.
pub fn resolve(obj: Option<&Bound<'_, PyAny>>) -> PyResult<tumble_core::Inputs> {
    match obj.filter(|o| !o.is_none()) {
        None => preset::load(preset::DEFAULT_PRESET).map_err(errors::input),
        Some(o) => match o.cast::<Inputs>() {
            Ok(i) => Ok(i.get().inner.clone()),
            Err(_) => preset::load(&name_or_path(o)?).map_err(errors::input),
        },
    }
}

/// `base` with `set=` applied, all or nothing, as `--set` applies its assignments.
pub fn with_set(
    mut base: tumble_core::Inputs,
    set: Option<&Bound<'_, PyAny>>,
) -> PyResult<tumble_core::Inputs> {
    let assignments = convert::assignments(set)?;
    preset::apply_overrides(&mut base, &assignments).map_err(errors::input)?;
    Ok(base)
}

#[pymethods]
impl Inputs {
    /// An embedded preset by name (see ``tumble.presets()``) or a preset file by path.
    ///
    /// Raises InputError if there is no such preset, or the file does not parse or breaks a rule.
    #[staticmethod]
    fn load(name_or_path: &Bound<'_, PyAny>) -> PyResult<Self> {
        let name = self::name_or_path(name_or_path)?;
        Ok(Self {
            inner: preset::load(&name).map_err(errors::input)?,
        })
    }

    /// A copy with the keys of ``values`` changed, e.g. ``{"rocket.mass_kg": 5000}``; checked
    /// like ``--set`` (all or nothing). ``None`` unsets an optional key (``rocket.inertia_kg_m2``).
    ///
    /// Raises InputError with the command line's message for an unknown key or a bad value.
    fn with_values(&self, values: &Bound<'_, PyAny>) -> PyResult<Self> {
        Ok(Self {
            inner: with_set(self.inner.clone(), Some(values))?,
        })
    }

    /// The inputs as a nested dict in the shape of a preset file.
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        convert::to_python(py, &self.inner)
    }

    /// The inputs as preset TOML, which ``Inputs.load`` reads back.
    fn to_toml(&self) -> String {
        preset::to_toml(&self.inner)
    }

    /// The preset's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name.clone()
    }

    /// The preset's description.
    #[getter]
    fn description(&self) -> String {
        self.inner.description.clone()
    }

    /// The value of a key: a float for numbers (None for an unset optional one), a bool for
    /// flags, a str for choices and text.
    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        let field =
            fields::find(key).map_err(|e| pyo3::exceptions::PyKeyError::new_err(e.to_string()))?;
        let text = fields::display(&self.inner, key).unwrap_or_default();
        Ok(match field.kind {
            fields::Kind::Number { .. } | fields::Kind::OptionalNumber { .. } => {
                fields::number(&self.inner, key)
                    .into_pyobject(py)?
                    .into_any()
            }
            fields::Kind::Flag => (text == "true").into_pyobject(py)?.to_owned().into_any(),
            _ => text.into_pyobject(py)?.into_any(),
        })
    }

    fn __repr__(&self) -> String {
        format!("<tumble.Inputs {:?}>", self.inner.name)
    }
}
