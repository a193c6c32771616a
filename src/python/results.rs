//! Tracked results (Campbell diagrams, sweeps) as plain data: arrays and
//! lists that `rotormodes.results.Campbell` and `Sweep` wrap.

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};

/// A tracked result as plain data (arrays, lists) for the Python result
/// classes to wrap.
pub(crate) fn tracked<'py>(py: Python<'py>, t: &crate::analysis::Tracked) -> PyResult<Bound<'py, PyDict>> {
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
