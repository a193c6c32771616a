//! `Rotor.sensitivities` and `Rotor.solve_for`: the design sensitivities
//! of docs/theory.md §8 as arrays (in a `rotormodes.Sensitivities`) and the
//! design values meeting a target (a `rotormodes.Solved`).

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray};
use pyo3::prelude::*;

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
    let grid = |v: &Vec<Vec<f64>>| Array2::from_shape_fn((m, p), |(i, j)| v[i][j]).into_pyarray(py).into_any().unbind();
    let (nf, nz) = s.normalized();
    let any = |x: Bound<'py, PyAny>| x.unbind();
    let d_eigenvalue =
        Array2::from_shape_fn((m, p), |(i, j)| Complex64::new(s.d_eigenvalue[i][j].re, s.d_eigenvalue[i][j].im));
    let valid = s.valid();
    let reasons: Vec<Vec<Option<String>>> = s.validity.iter().map(|r| r.iter().map(|v| v.reason()).collect()).collect();
    let out = Sensitivities {
        parameters: s.params.clone(),
        kind: s.kinds.clone(),
        warnings: s.warnings.clone(),
        scalars: (s.residual, rpm, collective_deg, coning_deg),
        table: s.table(),
        arrays: [
            any(vec1(py, s.values.clone()).into_any()),
            any(s.eigenvalues.clone().into_pyarray(py).into_any()),
            any(d_eigenvalue.into_pyarray(py).into_any()),
            grid(&s.d_frequency),
            grid(&s.d_damping_ratio),
            any(Array2::from_shape_fn((m, p), |(i, j)| valid[i][j]).into_pyarray(py).into_any()),
            any(reasons.into_pyobject(py)?.into_any()),
            grid(&nf),
            grid(&nz),
            any(s.converged.clone().into_pyarray(py).into_any()),
        ],
    };
    let out = Bound::new(py, out)?.into_any();
    warn(py, &s.warnings)?;
    Ok(out)
}

/// First derivatives of every mode at one operating point with respect
/// to named parameters, from one solve (analytic, docs/theory.md §8).
///
/// Arrays are modes x parameters, the modes in the order of
/// ``Rotor.modes`` at the same operating point. ``d_eigenvalue`` is
/// ``dλ/dp`` (complex, rad/s per unit of the parameter), ``d_frequency``
/// ``dω/dp`` of the natural frequency ``ω = |λ|`` (rad/s per unit),
/// ``d_damping_ratio`` ``dζ/dp`` of ``ζ = -Re λ/|λ|`` (per unit). Units of
/// a parameter are SI, rpm for ``rpm`` and degrees where the name says
/// ``_deg``. Entries where the derivative is not defined (a repeated
/// eigenvalue, a mode at its exceptional point, the rate of a rigid
/// element) are NaN with ``valid`` False and ``reasons`` saying why.
///
/// Also: ``parameters`` (the names), ``values`` (each parameter's value, in
/// its unit), ``kind`` (the modes' names), ``eigenvalues`` (``λ``, rad/s),
/// ``warnings`` (the masked entries and other notes), ``residual`` (the
/// largest normwise backward error of the right and left eigenvectors), the
/// operating point ``rpm``, ``collective_deg``, ``coning_deg``,
/// ``normalized_frequency``, ``normalized_damping_ratio`` (as
/// :meth:`normalized` returns them), and ``converged`` (each mode within
/// the basis's reach, as ``Modes.converged``; :meth:`table` shows those by
/// default).
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Sensitivities {
    parameters: Vec<String>,
    kind: Vec<String>,
    warnings: Vec<String>,
    /// `residual`, `rpm`, `collective_deg`, `coning_deg`.
    scalars: (f64, f64, f64, f64),
    table: String,
    /// `values`, `eigenvalues`, `d_eigenvalue`, `d_frequency`,
    /// `d_damping_ratio`, `valid`, `reasons`, `normalized_frequency`,
    /// `normalized_damping_ratio`, `converged`.
    arrays: [Py<PyAny>; 10],
}

/// The state of a pickled `Sensitivities`.
type SensitivitiesState = ((Vec<String>, Vec<String>, Vec<String>), (f64, f64, f64, f64), String, Vec<Py<PyAny>>);

#[pymethods]
impl Sensitivities {
    /// The parameters' names (the columns).
    #[getter]
    fn parameters(&self) -> Vec<String> {
        self.parameters.clone()
    }
    /// Each parameter's value (its unit).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[0].bind(py).clone()
    }
    /// The modes' names (the rows).
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.kind.clone()
    }
    /// The eigenvalues ``λ`` (rad/s).
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[1].bind(py).clone()
    }
    /// ``dλ/dp`` (complex; rad/s per unit of the parameter).
    #[getter]
    fn d_eigenvalue<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[2].bind(py).clone()
    }
    /// ``dω/dp`` of the natural frequency (rad/s per unit).
    #[getter]
    fn d_frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[3].bind(py).clone()
    }
    /// ``dζ/dp`` of the damping ratio (per unit).
    #[getter]
    fn d_damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[4].bind(py).clone()
    }
    /// Whether each derivative is defined.
    #[getter]
    fn valid<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[5].bind(py).clone()
    }
    /// Why each masked derivative is not defined (None where it is).
    #[getter]
    fn reasons<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[6].bind(py).clone()
    }
    /// The masked entries and other notes.
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.warnings.clone()
    }
    /// The largest normwise backward error of the right and left eigenvectors.
    #[getter]
    fn residual(&self) -> f64 {
        self.scalars.0
    }
    /// The operating speed (rpm).
    #[getter]
    fn rpm(&self) -> f64 {
        self.scalars.1
    }
    /// The operating collective (deg).
    #[getter]
    fn collective_deg(&self) -> f64 {
        self.scalars.2
    }
    /// The operating coning (deg).
    #[getter]
    fn coning_deg(&self) -> f64 {
        self.scalars.3
    }
    /// ``(p/ω) dω/dp`` (percent of frequency per percent of the parameter).
    #[getter]
    fn normalized_frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[7].bind(py).clone()
    }
    /// ``(p/100) dζ/dp`` (change of the damping ratio per percent of the parameter).
    #[getter]
    fn normalized_damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[8].bind(py).clone()
    }
    /// Whether each mode is within the basis's reach (as ``Modes.converged``).
    #[getter]
    fn converged<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.arrays[9].bind(py).clone()
    }
    /// The core's table of every mode.
    #[getter]
    fn _table(&self) -> String {
        self.table.clone()
    }
    /// ``(p/ω) dω/dp`` (percent of frequency per percent of the
    /// parameter) and ``(p/100) dζ/dp`` (change of the damping ratio per
    /// percent of the parameter); 0 for a parameter whose value is 0.
    fn normalized<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        call(py, "sensitivity", "Normalized", (self.arrays[7].bind(py), self.arrays[8].bind(py)), None)
    }
    /// A printable table, one row per mode and parameter: ``dω/dp``,
    /// ``dζ/dp`` and the normalized ``%ω per %p``, ``Δζ per %p``. The lowest
    /// ``n_modes`` modes; when None, the converged ones (``converged``: within
    /// the basis's reach, a line says how many are left out), every mode with
    /// ``all_modes=True``. Columns are as wide as the longest name
    /// (``rotormodes.sensitivity.table``).
    #[pyo3(signature = (n_modes=None, all_modes=false))]
    fn table<'py>(
        slf: &Bound<'py, Self>,
        n_modes: Option<&Bound<'py, PyAny>>,
        all_modes: bool,
    ) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "sensitivity", "table", (slf, n_modes, all_modes), None)
    }
    /// A long-format DataFrame: one row per mode and parameter.
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "sensitivity", "to_pandas", (slf,), None)
    }
    /// Normalized sensitivities as HTML: per mode, ``%ω per %p`` and
    /// ``Δζ per %p`` of each parameter ("—" where masked).
    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "_html", "sensitivities", (slf,), None)
    }
    /// Pickling: the names, scalars and arrays as they are.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, (SensitivitiesState,))> {
        let (py, s) = (slf.py(), slf.get());
        let names = (s.parameters.clone(), s.kind.clone(), s.warnings.clone());
        let arrays = s.arrays.iter().map(|a| a.clone_ref(py)).collect();
        Ok((slf.get_type().getattr("_from_state")?, ((names, s.scalars, s.table.clone(), arrays),)))
    }
    /// Rebuilds pickled sensitivities.
    #[staticmethod]
    fn _from_state(state: SensitivitiesState) -> PyResult<Sensitivities> {
        let ((parameters, kind, warnings), scalars, table, arrays) = state;
        let arrays: [Py<PyAny>; 10] =
            arrays.try_into().map_err(|_| super::InputError::new_err("`state`: expected 10 arrays"))?;
        Ok(Sensitivities { parameters, kind, warnings, scalars, table, arrays })
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let fields = ["parameters", "values", "kind", "eigenvalues", "d_eigenvalue", "d_frequency"];
        let more = ["d_damping_ratio", "valid", "residual", "rpm", "collective_deg", "coning_deg"];
        super::pycall::repr_of(slf.as_any(), "Sensitivities", &[&fields[..], &more[..]].concat())
    }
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
