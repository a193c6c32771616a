//! Frequency placement on Campbell data (wrapped by
//! `rotormodes.Campbell.placement`): plain lists back.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::convert::{array, num, operating, operating_on, type_err};
use super::rotor::Rotor;
use super::InputError;
use crate::Method;

/// Crossings of tracked curves with per-rev lines inside `rpm_band`, and
/// the stretches within `margin` of them (docs/theory.md §5); `frequency`
/// is rpm × curve (rad/s). With `rotor`, each crossing is refined by solves
/// at `collective_deg`, `coning_deg` with `method`.
#[pyfunction]
#[pyo3(signature = (rpm, frequency, kind, per_rev, rpm_band=None, margin=None, rotor=None, collective_deg=None, coning_deg=None, method="lagrange"))]
#[allow(clippy::too_many_arguments)]
fn _placement<'py>(
    py: Python<'py>,
    rpm: &Bound<'py, PyAny>,
    frequency: &Bound<'py, PyAny>,
    kind: Vec<String>,
    per_rev: &Bound<'py, PyAny>,
    rpm_band: Option<&Bound<'py, PyAny>>,
    margin: Option<&Bound<'py, PyAny>>,
    rotor: Option<&Bound<'py, PyAny>>,
    collective_deg: Option<&Bound<'py, PyAny>>,
    coning_deg: Option<&Bound<'py, PyAny>>,
    method: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let rpms = array("rpm", rpm)?;
    let rows: Vec<Vec<f64>> = frequency
        .try_iter()
        .map_err(|_| type_err("frequency", "a 2-D array (rpm x curve)", frequency))?
        .enumerate()
        .map(|(i, r)| array(&format!("frequency[{i}]"), &r?))
        .collect::<PyResult<_>>()?;
    let lines = array("per_rev", per_rev)?;
    let band = match rpm_band {
        Some(b) if !b.is_none() => {
            let v = array("rpm_band", b)?;
            if v.len() != 2 {
                return Err(InputError::new_err(format!("`rpm_band`: expected (lo, hi), got {} entries", v.len())));
            }
            Some((v[0], v[1]))
        }
        _ => None,
    };
    let margin = match margin {
        Some(m) if !m.is_none() => num("margin", m)?,
        _ => crate::analysis::DEFAULT_MARGIN,
    };
    let method = Method::parse(method)?;
    let core = match rotor {
        Some(r) if !r.is_none() => {
            Some(r.cast::<Rotor>().map_err(|_| type_err("rotor", "a rotormodes.Rotor", r))?.get().inner.clone())
        }
        _ => None,
    };
    // The refining solves at the rotor's stored collective and coning
    // unless given.
    let op = match &core {
        Some(c) => operating_on(c, None, collective_deg, coning_deg)?,
        None => operating(0.0, collective_deg, coning_deg)?,
    };
    let p = py.detach(|| {
        let solve = |r: f64| -> crate::Result<Vec<f64>> {
            let rotor = core.as_ref().expect("refiner only with a rotor");
            Ok(rotor.solve(&crate::Operating { rpm: r, ..op }, method, false)?.frequency())
        };
        let refine: Option<&crate::analysis::Refiner<'_>> = if core.is_some() { Some(&solve) } else { None };
        crate::analysis::placement(&rpms, &rows, &kind, &lines, band, margin, refine)
    })?;
    let out = PyDict::new(py);
    let c = &p.crossings;
    out.set_item("crossing_curve", c.iter().map(|x| x.curve).collect::<Vec<_>>())?;
    out.set_item("crossing_kind", c.iter().map(|x| x.name.clone()).collect::<Vec<_>>())?;
    out.set_item("crossing_per_rev", c.iter().map(|x| x.per_rev).collect::<Vec<_>>())?;
    out.set_item("crossing_rpm", c.iter().map(|x| x.rpm).collect::<Vec<_>>())?;
    out.set_item("crossing_frequency", c.iter().map(|x| x.frequency).collect::<Vec<_>>())?;
    out.set_item("crossing_refined", c.iter().map(|x| x.refined).collect::<Vec<_>>())?;
    let n = &p.near;
    out.set_item("near_curve", n.iter().map(|x| x.curve).collect::<Vec<_>>())?;
    out.set_item("near_kind", n.iter().map(|x| x.name.clone()).collect::<Vec<_>>())?;
    out.set_item("near_per_rev", n.iter().map(|x| x.per_rev).collect::<Vec<_>>())?;
    out.set_item("near_rpm_lo", n.iter().map(|x| x.rpm_lo).collect::<Vec<_>>())?;
    out.set_item("near_rpm_hi", n.iter().map(|x| x.rpm_hi).collect::<Vec<_>>())?;
    out.set_item("near_closest", n.iter().map(|x| x.closest).collect::<Vec<_>>())?;
    out.set_item("per_rev", p.per_rev)?;
    out.set_item("rpm_band", p.rpm_band)?;
    out.set_item("margin", p.margin)?;
    out.set_item("warnings", p.warnings)?;
    Ok(out)
}

/// Registers `_placement`.
pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(_placement, m)?)
}
