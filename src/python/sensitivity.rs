//! `Rotor.sensitivities` and `Rotor.solve_for`: the design sensitivities
//! of docs/theory.md §8 as arrays (in a `rotormodes.Sensitivities`) and the
//! design values meeting a target (a `rotormodes.Solved`).

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::convert::{num, operating_on, type_err, vec1};
use super::pycall::{call, warn};
use super::rotor::Rotor;
use crate::rotor::{Operating, Rotor as CoreRotor};
use crate::Method;

pub(crate) fn names(obj: &Bound<'_, PyAny>) -> PyResult<Vec<String>> {
    if let Ok(s) = obj.extract::<String>() {
        return Ok(vec![s]);
    }
    let err = || type_err("parameters", "a sequence of parameter names (str)", obj);
    let mut out = vec![];
    for item in obj.try_iter().map_err(|_| err())? {
        out.push(item?.extract::<String>().map_err(|_| err())?);
    }
    Ok(out)
}

/// What both design studies check first, in this order: the rotor, its
/// operating point at `rpm` (collective and coning in deg, default the
/// stored ones) and the solution method.
fn study_args<'a>(
    rotor: &'a Bound<'_, PyAny>,
    rpm: &Bound<'_, PyAny>,
    collective_deg: Option<&Bound<'_, PyAny>>,
    coning_deg: Option<&Bound<'_, PyAny>>,
    method: &str,
) -> PyResult<(&'a CoreRotor, Operating, Method)> {
    let rotor = rotor.cast::<Rotor>().map_err(|_| type_err("rotor", "a rotormodes.Rotor", rotor))?;
    let inner = &rotor.get().inner;
    let op = operating_on(inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
    Ok((inner, op, Method::parse(method)?))
}

/// `Rotor.sensitivities`: derivatives of every mode (the order of
/// `Rotor.modes`) with respect to `parameters`, with their validity.
pub(crate) fn sensitivities<'py>(
    py: Python<'py>,
    rotor: &Bound<'py, PyAny>,
    rpm: &Bound<'py, PyAny>,
    parameters: &Bound<'py, PyAny>,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let (inner, op, method) = study_args(rotor, rpm, collective_deg, coning_deg, method)?;
    let params = names(parameters)?;
    let s = py.detach(|| {
        let refs: Vec<&str> = params.iter().map(String::as_str).collect();
        inner.sensitivities(&op, &refs, method)
    })?;
    sensitivities_result(py, &s, op.rpm, op.collective_deg, op.coning_deg)
}

/// A [`crate::analysis::Sensitivities`] at an operating point as a
/// `rotormodes.Sensitivities`, its warnings (the masked entries) shown.
pub(crate) fn sensitivities_result<'py>(
    py: Python<'py>,
    s: &crate::analysis::Sensitivities,
    rpm: f64,
    collective_deg: f64,
    coning_deg: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let (m, p) = (s.eigenvalues.len(), s.params.len());
    let grid = |v: &Vec<Vec<f64>>| Array2::from_shape_fn((m, p), |(i, j)| v[i][j]).into_pyarray(py);
    let (nf, nz) = s.normalized();
    let d = PyDict::new(py);
    d.set_item("parameters", s.params.clone())?;
    d.set_item("values", vec1(py, s.values.clone()))?;
    d.set_item("kind", s.kinds.clone())?;
    d.set_item("eigenvalues", s.eigenvalues.clone().into_pyarray(py))?;
    d.set_item(
        "d_eigenvalue",
        Array2::from_shape_fn((m, p), |(i, j)| Complex64::new(s.d_eigenvalue[i][j].re, s.d_eigenvalue[i][j].im))
            .into_pyarray(py),
    )?;
    d.set_item("d_frequency", grid(&s.d_frequency))?;
    d.set_item("d_damping_ratio", grid(&s.d_damping_ratio))?;
    d.set_item("normalized_frequency", grid(&nf))?;
    d.set_item("normalized_damping_ratio", grid(&nz))?;
    let valid = s.valid();
    d.set_item("valid", Array2::from_shape_fn((m, p), |(i, j)| valid[i][j]).into_pyarray(py))?;
    let reasons: Vec<Vec<Option<String>>> = s.validity.iter().map(|r| r.iter().map(|v| v.reason()).collect()).collect();
    d.set_item("reasons", reasons)?;
    d.set_item("warnings", s.warnings.clone())?;
    d.set_item("residual", s.residual)?;
    d.set_item("converged", s.converged.clone().into_pyarray(py))?;
    d.set_item("_table", s.table())?;
    d.set_item("rpm", rpm)?;
    d.set_item("collective_deg", collective_deg)?;
    d.set_item("coning_deg", coning_deg)?;
    let out = call(py, "sensitivity", "Sensitivities", (), Some(&d))?;
    warn(py, &s.warnings)?;
    Ok(out)
}

/// `(lo, hi)` from a pair of numbers, or an `InputTypeError` naming `field`.
fn pair(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<(f64, f64)> {
    let err = || type_err(field, "a (lo, hi) pair of numbers", obj);
    if obj.is_instance_of::<pyo3::types::PyString>() {
        return Err(err());
    }
    let items: Vec<Bound<'_, PyAny>> =
        obj.try_iter().map_err(|_| err())?.collect::<PyResult<_>>().map_err(|_| err())?;
    match items.as_slice() {
        [lo, hi] => Ok((num(field, lo).map_err(|_| err())?, num(field, hi).map_err(|_| err())?)),
        _ => Err(err()),
    }
}

/// The targets of `Rotor.solve_for`: `(damping_ratio, frequency, per_rev)`.
pub(crate) type Targets = (Option<f64>, Option<f64>, Option<f64>);

/// `Rotor.solve_for`: the value of `parameter` in `bounds` at which `mode`
/// meets exactly one of `damping_ratio`, `frequency` (rad/s) or `per_rev`
/// (Newton on the analytic derivative, bracketed), as a `rotormodes.Solved`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn solve_for<'py>(
    py: Python<'py>,
    rotor: &Bound<'py, PyAny>,
    parameter: &Bound<'py, PyAny>,
    mode: &Bound<'py, PyAny>,
    rpm: &Bound<'py, PyAny>,
    bounds: &Bound<'py, PyAny>,
    (damping_ratio, frequency, per_rev): Targets,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    use crate::analysis::Target;
    let parameter: String =
        parameter.extract().map_err(|_| type_err("parameter", "a parameter name (str)", parameter))?;
    let mode: String = mode.extract().map_err(|_| type_err("mode", "a mode name such as 'lag 1' (str)", mode))?;
    let (parameter, mode) = (parameter.as_str(), mode.as_str());
    let (inner, op, method) = study_args(rotor, rpm, collective_deg, coning_deg, method)?;
    let bounds = pair("bounds", bounds)?;
    let targets: Vec<Target> =
        [damping_ratio.map(Target::DampingRatio), frequency.map(Target::Frequency), per_rev.map(Target::PerRev)]
            .into_iter()
            .flatten()
            .collect();
    if targets.len() != 1 {
        return Err(crate::error::Error::invalid(
            "target",
            format!("{} given", targets.len()),
            "exactly one of damping_ratio, frequency, per_rev",
        )
        .into());
    }
    let s = py.detach(|| inner.solve_for(&op, parameter, mode, targets[0], bounds, method))?;
    let solved = Solved {
        parameter: s.parameter,
        value: s.value,
        mode: mode.to_string(),
        quantity: targets[0].name().to_string(),
        target: targets[0].value(),
        achieved: s.achieved,
        iterations: s.iterations,
        solves: s.solves,
        bisections: s.bisections,
    };
    Ok(Bound::new(py, solved)?.into_any())
}

/// The result of ``Rotor.solve_for``: ``parameter`` at ``value`` puts
/// ``mode``'s ``quantity`` (``damping_ratio``, ``frequency`` in rad/s or
/// ``per_rev``) at ``achieved`` (within 1e-10 of ``target``, relative for
/// frequencies), after ``iterations`` Newton or bisection steps
/// (``bisections`` of them bisections) and ``solves`` solves in all.
#[pyclass(frozen, eq, skip_from_py_object, module = "rotormodes._core")]
#[derive(Clone, PartialEq)]
pub struct Solved {
    /// The parameter solved for.
    #[pyo3(get)]
    parameter: String,
    /// Its value (the parameter's unit).
    #[pyo3(get)]
    value: f64,
    /// The mode's name.
    #[pyo3(get)]
    mode: String,
    /// The quantity met: ``damping_ratio``, ``frequency`` (rad/s) or ``per_rev``.
    #[pyo3(get)]
    quantity: String,
    /// The target asked for.
    #[pyo3(get)]
    target: f64,
    /// The quantity at ``value``.
    #[pyo3(get)]
    achieved: f64,
    /// Newton or bisection steps.
    #[pyo3(get)]
    iterations: usize,
    /// Solves in all.
    #[pyo3(get)]
    solves: usize,
    /// The bisection steps among ``iterations``.
    #[pyo3(get)]
    bisections: usize,
}

#[pymethods]
impl Solved {
    #[new]
    #[allow(clippy::too_many_arguments)]
    fn new(
        parameter: String,
        value: f64,
        mode: String,
        quantity: String,
        target: f64,
        achieved: f64,
        iterations: usize,
        solves: usize,
        bisections: usize,
    ) -> Solved {
        Solved { parameter, value, mode, quantity, target, achieved, iterations, solves, bisections }
    }
    /// Pickling: the fields, in the constructor's order.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> (Bound<'py, pyo3::types::PyType>, (String, f64, String, String, f64, f64, usize, usize, usize)) {
        let s = slf.get().clone();
        let fields =
            (s.parameter, s.value, s.mode, s.quantity, s.target, s.achieved, s.iterations, s.solves, s.bisections);
        (slf.get_type(), fields)
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let fields = ["parameter", "value", "mode", "quantity", "target", "achieved", "iterations", "solves"];
        super::pycall::repr_of(slf.as_any(), "Solved", &[&fields[..], &["bisections"]].concat())
    }
}
