//! The curves of a tracked result (`Campbell`, `Sweep`): the core's data,
//! the numpy arrays made from it once, and its state for pickling.

use numpy::ndarray::{Array2, Array3};
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyList, PyString};

use crate::analysis::Tracked;

/// The curves of a tracked result: the core's data and its arrays (point ×
/// curve, or `n2 × n1 × curve` on a grid of two parameters).
pub(crate) struct Curves {
    pub(super) t: Tracked,
    pub(super) frequency: Py<PyAny>,
    pub(super) damping_ratio: Py<PyAny>,
    pub(super) real_part: Py<PyAny>,
    pub(super) energy_fractions: Py<PyAny>,
    pub(super) kind_at: Py<PyList>,
}

impl Curves {
    /// `grid`: `(n2, n1)` for a grid of two parameters (the first fastest).
    pub(crate) fn new(py: Python<'_>, t: Tracked, grid: Option<(usize, usize)>) -> PyResult<Curves> {
        let arr = |v: &Vec<Vec<f64>>| -> Py<PyAny> {
            let (r, c) = (v.len(), v.first().map_or(0, |x| x.len()));
            match grid {
                Some((n2, n1)) if n2 * n1 == r => Array3::from_shape_fn((n2, n1, c), |(a, b, j)| v[a * n1 + b][j])
                    .into_pyarray(py)
                    .into_any()
                    .unbind(),
                _ => Array2::from_shape_fn((r, c), |(i, j)| v[i][j]).into_pyarray(py).into_any().unbind(),
            }
        };
        let (r, c) = (t.energy.len(), t.energy.first().map_or(0, |x| x.len()));
        let energy = Array3::from_shape_fn((r, c, 3), |(i, j, k)| t.energy[i][j][k]).into_pyarray(py);
        // Each distinct name becomes one Python string, shared by the lists.
        let mut strings: Vec<(&str, Bound<'_, PyString>)> = vec![];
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
        let kind_at = PyList::new(py, rows)?.unbind();
        Ok(Curves {
            frequency: arr(&t.frequency),
            damping_ratio: arr(&t.damping_ratio),
            real_part: arr(&t.real_part),
            energy_fractions: energy.into_any().unbind(),
            kind_at,
            t,
        })
    }

    /// A CSV's header and rows (`name` then one value a row): the first
    /// `n` points' frequencies (rad/s), then their damping ratios.
    pub(super) fn rows(&self, name: &str, values: &[f64]) -> (Vec<String>, Vec<Vec<f64>>) {
        let kind = &self.t.names;
        let mut header = vec![name.to_string()];
        header.extend(kind.iter().map(|k| format!("{k} (rad/s)")));
        header.extend(kind.iter().map(|k| format!("{k} zeta")));
        let body = values
            .iter()
            .enumerate()
            .map(|(i, &v)| [vec![v], self.t.frequency[i].clone(), self.t.damping_ratio[i].clone()].concat())
            .collect();
        (header, body)
    }
}

/// `repr` of a Python object (for the results' `__repr__`).
pub(super) fn repr(obj: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(obj.repr()?.to_string())
}

/// A [`Tracked`] as plain Python data (pickling): frequency, damping ratio,
/// real part, names at every step, energy shares, names, labels, reference,
/// speeds (rad/s), warnings, refinements.
pub(crate) type TrackedState = (
    Vec<Vec<f64>>,
    Vec<Vec<f64>>,
    Vec<Vec<f64>>,
    Vec<Vec<String>>,
    Vec<Vec<[f64; 3]>>,
    Vec<String>,
    Vec<String>,
    usize,
    Vec<f64>,
    Vec<String>,
    usize,
);

pub(crate) fn tracked_state(t: &Tracked) -> TrackedState {
    let t = t.clone();
    (
        t.frequency,
        t.damping_ratio,
        t.real_part,
        t.kind,
        t.energy,
        t.names,
        t.labels,
        t.reference,
        t.omega,
        t.warnings,
        t.refinements,
    )
}

pub(crate) fn tracked_from_state(s: TrackedState) -> Tracked {
    let (frequency, damping_ratio, real_part, kind, energy, names, labels, reference, omega, warnings, refinements) = s;
    Tracked {
        frequency,
        damping_ratio,
        real_part,
        kind,
        energy,
        names,
        labels,
        reference,
        omega,
        warnings,
        refinements,
    }
}
