//! `Rotor.campbell` and `Rotor.sweep`: tracked results (Campbell diagrams,
//! sweeps) as arrays and lists that `rotormodes.results.Campbell` and
//! `Sweep` wrap.

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

use super::convert::{array, count, maybe_num, operating_on, vec1};
use super::pycall::{call, warn};
use super::rotor::Rotor;
use super::InputError;
use crate::Method;

/// One warning for all the name changes of a tracked diagram (`along` the
/// "diagram" or the "sweep"), none without a change.
fn warn_collected(py: Python<'_>, messages: &[String], along: &str) -> PyResult<()> {
    if messages.is_empty() {
        return Ok(());
    }
    let note: String = call(py, "results", "collected", (messages.to_vec(), along), None)?.extract()?;
    warn(py, &[note])
}

/// `Rotor.campbell`: the tracked diagram over `rpm` as a `Campbell`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn campbell<'py>(
    slf: &Bound<'py, Rotor>,
    rpm: &Bound<'py, PyAny>,
    n_modes: Option<&Bound<'py, PyAny>>,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method_name: &str,
    threads: Option<usize>,
    operating_rpm: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let py = slf.py();
    let rotor = &slf.get().inner;
    let rpms = array("rpm", rpm)?;
    let reference = maybe_num("operating_rpm", operating_rpm)?;
    let op = operating_on(rotor, reference, collective_deg, coning_deg)?;
    op.check()?;
    let method = Method::parse(method_name)?;
    let n_modes = count("n_modes", n_modes, 8)?;
    let t = py.detach(|| {
        crate::batch::with_threads(threads, || crate::analysis::campbell(rotor, &rpms, n_modes, &op, method))
    })??;
    super::warn_speed(py, rotor, rpms.iter().copied())?;
    let kw = tracked(py, &t)?;
    kw.set_item("rpm", vec1(py, rpms))?;
    // The speed the plot marks: the call's, else the stored one; none at rest.
    let marked = reference.unwrap_or(rotor.default_operating().rpm);
    kw.set_item("operating_rpm", (marked > 0.0).then_some(marked))?;
    // What `Campbell.placement` solves again to refine crossings.
    kw.set_item("_source", (slf, collective_deg, coning_deg, method_name))?;
    let c = call(py, "results", "Campbell", (), Some(&kw))?;
    warn_collected(py, &t.warnings, "diagram")?;
    Ok(c)
}

/// The swept parameters of `Rotor.sweep`: `(parameter, values, rpm,
/// n_modes, parameter2, values2)`.
pub(crate) type SweepArgs<'a, 'py> = (
    &'a str,
    &'a Bound<'py, PyAny>,
    Option<&'a Bound<'py, PyAny>>,
    Option<&'a Bound<'py, PyAny>>,
    Option<&'a str>,
    Option<&'a Bound<'py, PyAny>>,
);

/// `Rotor.sweep`: the tracked modes over one parameter or a grid of two as
/// a `Sweep`.
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    rotor: &crate::rotor::Rotor,
    (parameter, values, rpm, n_modes, parameter2, values2): SweepArgs<'_, 'py>,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<Bound<'py, PyAny>> {
    let v1 = array("values", values)?;
    let op = operating_on(rotor, maybe_num("rpm", rpm)?, collective_deg, coning_deg)?;
    let rpm = op.rpm;
    let method = Method::parse(method)?;
    let v2 = match (parameter2, values2) {
        (Some(_), Some(v)) => Some(array("values2", v)?),
        (None, None) => None,
        _ => return Err(InputError::new_err("`parameter2` and `values2` go together")),
    };
    let n_modes = count("n_modes", n_modes, 8)?;
    let t = py.detach(|| {
        let mut params: Vec<(&str, &[f64])> = vec![(parameter, v1.as_slice())];
        if let (Some(p2), Some(v2)) = (parameter2, v2.as_ref()) {
            params.push((p2, v2.as_slice()));
        }
        crate::analysis::sweep(rotor, &op, &params, n_modes, method)
    })?;
    let swept = |p: Option<&str>, v: Option<&Vec<f64>>| {
        if p == Some("rpm") {
            v.cloned().unwrap_or_default()
        } else {
            vec![]
        }
    };
    let speeds = [vec![rpm], swept(Some(parameter), Some(&v1)), swept(parameter2, v2.as_ref())].concat();
    super::warn_speed(py, rotor, speeds)?;
    let kw = tracked(py, &t)?;
    kw.set_item("parameter", parameter)?;
    kw.set_item("values", vec1(py, v1))?;
    kw.set_item("parameter2", parameter2)?;
    kw.set_item("values2", v2.map(|v| vec1(py, v)))?;
    kw.set_item("rpm_base", rpm)?;
    let s = call(py, "results", "Sweep", (), Some(&kw))?;
    warn_collected(py, &t.warnings, "sweep")?;
    Ok(s)
}

/// A tracked result as plain data (arrays, lists) for the Python result
/// classes to wrap.
fn tracked<'py>(py: Python<'py>, t: &crate::analysis::Tracked) -> PyResult<Bound<'py, PyDict>> {
    let kw = PyDict::new(py);
    let grid = |v: &Vec<Vec<f64>>| {
        let (r, c) = (v.len(), v.first().map_or(0, |x| x.len()));
        Array2::from_shape_fn((r, c), |(i, j)| v[i][j]).into_pyarray(py)
    };
    let (r, c) = (t.energy.len(), t.energy.first().map_or(0, |x| x.len()));
    let energy = numpy::ndarray::Array3::from_shape_fn((r, c, 3), |(i, j, k)| t.energy[i][j][k]).into_pyarray(py);
    kw.set_item("frequency", grid(&t.frequency))?;
    kw.set_item("damping_ratio", grid(&t.damping_ratio))?;
    kw.set_item("real_part", grid(&t.real_part))?;
    kw.set_item("energy_fractions", energy)?;
    // Each distinct name becomes one Python string, shared by the lists.
    let mut strings: Vec<(&str, Bound<'py, PyString>)> = vec![];
    let mut rows = Vec::with_capacity(t.kind.len());
    for row in &t.kind {
        let mut out = Vec::with_capacity(row.len());
        for name in row {
            let s = match strings.iter().find(|(k, _)| *k == name.as_str()) {
                Some((_, s)) => s.clone(),
                None => {
                    let s = PyString::new(py, name);
                    strings.push((name.as_str(), s.clone()));
                    s
                }
            };
            out.push(s);
        }
        rows.push(PyList::new(py, out)?);
    }
    kw.set_item("kind_at", PyList::new(py, rows)?)?;
    kw.set_item("kind", t.names.clone())?;
    kw.set_item("labels", t.labels.clone())?;
    kw.set_item("reference", t.reference)?;
    kw.set_item("warnings", t.warnings.clone())?;
    kw.set_item("refinements", t.refinements)?;
    Ok(kw)
}
