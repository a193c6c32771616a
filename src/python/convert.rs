//! Python → Rust argument conversion with typed errors naming the field.

use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::{InputError, InputTypeError};
use crate::blade::ModeCounts;
use crate::rotor::{Operating, Rotor as CoreRotor};

pub(crate) fn type_err(field: &str, expected: &str, obj: &Bound<'_, PyAny>) -> PyErr {
    let tn = obj.get_type().name().map(|n| n.to_string()).unwrap_or_else(|_| "?".into());
    let err = InputTypeError::new_err(format!("`{field}`: expected {expected}, got {tn}"));
    let value = obj.repr().map(|r| r.to_string()).unwrap_or_else(|_| tn.clone());
    with_field(obj.py(), err, field, &value)
}

/// An `InputError` for `field` = `value` (its text) with `message`, the
/// attributes `.field` and `.value` set.
pub(crate) fn value_err(py: Python<'_>, field: &str, value: &str, message: String) -> PyErr {
    with_field(py, InputError::new_err(message), field, value)
}

fn with_field(py: Python<'_>, err: PyErr, field: &str, value: &str) -> PyErr {
    let v = err.value(py);
    // Attribute writes on a fresh exception instance cannot fail.
    let _ = v.setattr("field", field);
    let _ = v.setattr("value", value);
    err
}

pub(crate) fn num(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<f64> {
    if obj.is_instance_of::<pyo3::types::PyBool>() || obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(type_err(field, "a real number", obj));
    }
    obj.extract::<f64>().map_err(|_| type_err(field, "a real number", obj))
}

pub(crate) fn array(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(type_err(field, "a 1-D array of real numbers", obj));
    }
    let np = obj.py().import("numpy")?;
    // Booleans are not numbers here (numpy would read them as 0 and 1).
    if let Ok(raw) = np.call_method1("asarray", (obj,)) {
        if raw.getattr("dtype")?.getattr("kind")?.extract::<String>()? == "b" {
            return Err(type_err(field, "a 1-D array of real numbers", obj));
        }
    }
    let arr = np
        .call_method1("asarray", (obj, "float64"))
        .map_err(|_| type_err(field, "a 1-D array of real numbers", obj))?;
    let ndim: usize = arr.getattr("ndim")?.extract()?;
    if ndim != 1 {
        return Err(InputError::new_err(format!("`{field}`: expected a 1-D array, got {ndim} dimensions")));
    }
    arr.call_method0("tolist")?.extract::<Vec<f64>>().map_err(|_| type_err(field, "a 1-D array of real numbers", obj))
}

/// A count (`n_modes`; `default` when None): a Python integer >= 0 (what range it must lie in
/// is the core's to check, naming the field); a negative one is refused here,
/// where it cannot become a count.
pub(crate) fn count(field: &str, obj: Option<&Bound<'_, PyAny>>, default: usize) -> PyResult<usize> {
    let Some(obj) = obj.filter(|o| !o.is_none()) else { return Ok(default) };
    // Integers are what has `__index__` (int, numpy integers), not bool.
    let index = match obj.is_instance_of::<pyo3::types::PyBool>() {
        true => None,
        false => obj.call_method0("__index__").ok(),
    };
    let Some(v) = index else { return Err(type_err(field, "an integer", obj)) };
    let text = v.str()?.to_string();
    if text.starts_with('-') {
        let message = format!("invalid value for `{field}`: {text} (a count >= 1)");
        return Err(value_err(obj.py(), field, &text, message));
    }
    // Beyond usize: the largest count, for the core to refuse by name.
    Ok(v.extract::<usize>().unwrap_or(usize::MAX))
}

pub(crate) fn triple(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<[f64; 3]> {
    let v = array(field, obj)?;
    v.as_slice()
        .try_into()
        .map_err(|_| InputError::new_err(format!("`{field}`: expected 3 components, got {}", v.len())))
}

pub(crate) fn mode_counts(obj: &Bound<'_, PyAny>) -> PyResult<ModeCounts> {
    mode_counts_of("modes", "at least 1 cantilever mode", obj)
}

/// `(lag, flap, torsion)` counts of `field`; a negative count is an error
/// saying `least` (what the owner accepts).
pub(crate) fn mode_counts_of(field: &str, least: &str, obj: &Bound<'_, PyAny>) -> PyResult<ModeCounts> {
    let t: Vec<Bound<'_, PyAny>> = obj
        .try_iter()
        .map_err(|_| type_err(field, "a (lag, flap, torsion) tuple of integers", obj))?
        .collect::<PyResult<_>>()?;
    if t.len() != 3 {
        return Err(InputError::new_err(format!("`modes`: expected (lag, flap, torsion), got {} entries", t.len())));
    }
    let mut n = [0usize; 3];
    for (i, x) in t.iter().enumerate() {
        let field = format!("{field}.{}", ["lag", "flap", "torsion"][i]);
        let field = field.as_str();
        if x.is_instance_of::<pyo3::types::PyBool>() {
            return Err(type_err(field, "an integer", x));
        }
        let v: i64 = x.extract().map_err(|_| type_err(field, "an integer", x))?;
        // Counts below 1 are the blade's to refuse (naming the family).
        n[i] = usize::try_from(v)
            .map_err(|_| InputError::new_err(format!("invalid value for `{field}`: {v} ({least})")))?;
    }
    Ok(ModeCounts::new(n[0], n[1], n[2]))
}

pub(crate) fn vec1<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    v.into_pyarray(py)
}

/// `modes=`: a (lag, flap, torsion) tuple, or the paper's (4, 4, 2) when absent.
pub(crate) fn opt_modes(obj: Option<&Bound<'_, PyAny>>) -> PyResult<ModeCounts> {
    match obj {
        Some(m) if !m.is_none() => mode_counts(m),
        _ => Ok(ModeCounts::default()),
    }
}

pub(crate) fn operating(
    rpm: f64,
    collective_deg: Option<&Bound<'_, PyAny>>,
    coning_deg: Option<&Bound<'_, PyAny>>,
) -> PyResult<Operating> {
    Ok(Operating {
        rpm,
        collective_deg: opt_num("collective_deg", collective_deg)?,
        coning_deg: opt_num("coning_deg", coning_deg)?,
    })
}

/// A number, or `None` when absent or `None`.
pub(crate) fn maybe_num(field: &str, obj: Option<&Bound<'_, PyAny>>) -> PyResult<Option<f64>> {
    match obj {
        Some(o) if !o.is_none() => num(field, o).map(Some),
        _ => Ok(None),
    }
}

/// The operating point of a call on `rotor`: each argument given overrides
/// the rotor's stored operating point, each absent one takes it
/// ([`CoreRotor::operating_at`]).
pub(crate) fn operating_on(
    rotor: &CoreRotor,
    rpm: Option<f64>,
    collective_deg: Option<&Bound<'_, PyAny>>,
    coning_deg: Option<&Bound<'_, PyAny>>,
) -> PyResult<Operating> {
    Ok(rotor.operating_at(rpm, maybe_num("collective_deg", collective_deg)?, maybe_num("coning_deg", coning_deg)?))
}

pub(crate) fn opt_num(field: &str, obj: Option<&Bound<'_, PyAny>>) -> PyResult<f64> {
    match obj {
        None => Ok(0.0),
        Some(o) if o.is_none() => Ok(0.0),
        Some(o) => num(field, o),
    }
}

pub(crate) fn dict_params(params: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<(String, f64)>> {
    let mut out = vec![];
    if let Some(d) = params {
        for (k, v) in d.iter() {
            let k: String = k.extract()?;
            let v = num(&k, &v)?;
            out.push((k, v));
        }
    }
    Ok(out)
}

/// A dict of `value(name)` for every name in `names` (design parameters by
/// name: their values or units).
pub(crate) fn by_name<'py, T>(
    py: Python<'py>,
    names: Vec<String>,
    value: impl Fn(&str) -> crate::error::Result<T>,
) -> PyResult<Bound<'py, PyDict>>
where
    T: pyo3::IntoPyObject<'py>,
{
    let d = PyDict::new(py);
    for n in names {
        d.set_item(&n, value(&n)?)?;
    }
    Ok(d)
}
