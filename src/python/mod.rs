//! PyO3 bindings (feature `python`): conversion, GIL release and
//! exceptions only; every number is computed by the Rust core.

mod bench;
mod blade;
mod blade_geometry;
mod convert;
mod curves;
mod energy;
mod gr_results;
mod ground_resonance;
mod hover;
mod modes;
mod paper_data;
mod placement;
mod pycall;
mod results;
mod retention;
mod rotor;
mod rotor_ops;
mod sensitivity;
mod tracked;

use pyo3::create_exception;
use pyo3::exceptions::{PyRuntimeError, PyTypeError, PyUserWarning, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::error::Error;

// The errors and the warning are named `rotormodes._core.X`, the module they
// are imported from, so that they pickle and a warning raised in another
// process (pytest-xdist, Dask workers) is found again by its module.

create_exception!(
    rotormodes._core,
    InputError,
    PyValueError,
    "Bad input value: names the field, the value and what was expected."
);
create_exception!(
    rotormodes._core,
    InputTypeError,
    PyTypeError,
    "Input of the wrong type: names the field and the type expected."
);
create_exception!(rotormodes._core, SolverError, PyRuntimeError, "A numerical failure of the solver.");
create_exception!(
    rotormodes._core,
    PlausibilityWarning,
    PyUserWarning,
    "A value orders of magnitude outside what rotor blades have (most likely a unit or typing \
     mistake); the model still runs. Attributes: `field`, `value`, `unit`, `usual` (low, high)."
);

/// Shows each notice as a `PlausibilityWarning` attributed to the caller's
/// line (an error if the warnings filter makes it one).
pub(crate) fn warn_implausible(
    py: Python<'_>,
    notes: impl IntoIterator<Item = crate::plausibility::Implausible>,
) -> PyResult<()> {
    let warn = py.import("warnings")?.getattr("warn")?;
    for n in notes {
        let w = py.get_type::<PlausibilityWarning>().call1((n.to_string(),))?;
        w.setattr("field", &n.field)?;
        w.setattr("value", n.value)?;
        w.setattr("unit", n.unit)?;
        w.setattr("usual", n.usual)?;
        // Attributed to the first frame outside the package (the caller's
        // line, past the keyword check's wrapper).
        let level = py
            .import("rotormodes._keywords")
            .and_then(|m| m.getattr("stacklevel")?.call0())
            .and_then(|x| x.extract::<i64>())
            .unwrap_or(1);
        let kw = PyDict::new(py);
        kw.set_item("stacklevel", level)?;
        warn.call((w,), Some(&kw))?;
    }
    Ok(())
}

/// [`warn_implausible`] for the highest finite speed of `rpms` on `rotor`.
pub(crate) fn warn_speed(
    py: Python<'_>,
    rotor: &crate::rotor::Rotor,
    rpms: impl IntoIterator<Item = f64>,
) -> PyResult<()> {
    let top = rpms.into_iter().filter(|r| r.is_finite()).fold(f64::NEG_INFINITY, f64::max);
    warn_implausible(py, rotor.implausible_speed(top))
}

impl From<Error> for PyErr {
    /// `SolverError` for numerical failures, else `InputError`; both with
    /// the error's `field`, `value` and `line` (None where there is none).
    fn from(e: Error) -> PyErr {
        let err = if matches!(e.root(), Error::Numerical(_)) {
            SolverError::new_err(e.to_string())
        } else {
            InputError::new_err(e.to_string())
        };
        Python::attach(|py| {
            let v = err.value(py);
            // Attribute writes on a fresh exception instance cannot fail.
            let _ = v.setattr("field", e.field());
            let _ = v.setattr("value", e.value());
            let _ = v.setattr("line", e.line());
        });
        err
    }
}

/// A paper case (Tables 1 and 2) as a Rotor, Table 1 parameters overridable by name.
#[pyfunction]
#[pyo3(signature = (name, modes=None, **overrides))]
fn paper_case(
    name: &str,
    modes: Option<&Bound<'_, PyAny>>,
    overrides: Option<&Bound<'_, PyDict>>,
) -> PyResult<rotor::Rotor> {
    let modes = convert::opt_modes(modes)?;
    let changes = convert::dict_params(overrides)?;
    let refs: Vec<(&str, f64)> = changes.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    Ok(rotor::Rotor { inner: crate::paper::case(name, modes, &refs)? })
}

/// The native module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<blade::Blade>()?;
    m.add_class::<retention::Retention>()?;
    m.add_class::<rotor::Rotor>()?;
    m.add_class::<modes::Modes>()?;
    m.add_class::<ground_resonance::GroundResonance>()?;
    m.add_function(wrap_pyfunction!(paper_case, m)?)?;
    paper_data::register(m)?;
    hover::register(m)?;
    placement::register(m)?;
    tracked::register(m)?;
    m.add_class::<sensitivity::Solved>()?;
    m.add_class::<sensitivity::Sensitivities>()?;
    m.add_class::<energy::EnergyByPart>()?;
    gr_results::register(m)?;
    m.add_class::<ground_resonance::LagDamping>()?;
    bench::register(m)?;
    let input_error = m.py().get_type::<InputError>();
    // Errors raised in argument conversion carry no file position.
    for attr in ["field", "value", "line"] {
        input_error.setattr(attr, m.py().None())?;
    }
    m.add("InputError", input_error)?;
    let type_error = m.py().get_type::<InputTypeError>();
    for attr in ["field", "value", "line"] {
        type_error.setattr(attr, m.py().None())?;
    }
    m.add("InputTypeError", type_error)?;
    let solver_error = m.py().get_type::<SolverError>();
    for attr in ["field", "value", "line"] {
        solver_error.setattr(attr, m.py().None())?;
    }
    m.add("SolverError", solver_error)?;
    m.add("PlausibilityWarning", m.py().get_type::<PlausibilityWarning>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
