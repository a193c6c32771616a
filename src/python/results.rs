//! `Rotor.campbell` and `Rotor.sweep`: the modes tracked over rotor speed
//! or design parameters, as a `Campbell` or a `Sweep`
//! ([`super::tracked`]).

use pyo3::prelude::*;

use super::convert::{array, count, maybe_num, operating_on};
use super::pycall::{call, warn};
use super::rotor::Rotor;
use super::tracked::{Campbell, Sweep};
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

/// `Rotor.campbell`: the tracked diagram over `rpm`.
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
) -> PyResult<Bound<'py, Campbell>> {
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
    // The speed the plot marks: the call's, else the stored one; none at rest.
    let marked = reference.unwrap_or(rotor.default_operating().rpm);
    // What `Campbell.placement` solves again to refine crossings.
    let source = (slf, collective_deg, coning_deg, method_name).into_pyobject(py)?.into_any().unbind();
    let notes = t.warnings.clone();
    let c = Bound::new(py, Campbell::new(py, t, rpms, (marked > 0.0).then_some(marked), source)?)?;
    warn_collected(py, &notes, "diagram")?;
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

/// `Rotor.sweep`: the tracked modes over one parameter or a grid of two.
pub(crate) fn sweep<'py>(
    py: Python<'py>,
    rotor: &crate::rotor::Rotor,
    (parameter, values, rpm, n_modes, parameter2, values2): SweepArgs<'_, 'py>,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<Bound<'py, Sweep>> {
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
    let notes = t.warnings.clone();
    let second = parameter2.zip(v2);
    let s = Bound::new(py, Sweep::new(py, t, (parameter, v1), second, rpm)?)?;
    warn_collected(py, &notes, "sweep")?;
    Ok(s)
}
