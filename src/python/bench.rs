//! Benchmark hooks, kept out of the production module: the private
//! submodule `rotormodes._core._bench`, used by `benches/compare.py` only.

use numpy::{Complex64, IntoPyArray, PyArray1};
use pyo3::prelude::*;

use super::SolverError;

/// faer's bare eigen-decomposition (values and right vectors) of a square
/// matrix, for `benches/compare.py` to time against LAPACK in the same
/// process. Returns the eigenvalues.
#[pyfunction]
fn faer_eig<'py>(py: Python<'py>, a: numpy::PyReadonlyArray2<'py, f64>) -> PyResult<Bound<'py, PyArray1<Complex64>>> {
    let a = a.as_array();
    let m = faer::Mat::<f64>::from_fn(a.nrows(), a.ncols(), |i, j| a[(i, j)]);
    let e = py.detach(|| m.eigen()).map_err(|e| SolverError::new_err(format!("{e:?}")))?;
    let s: Vec<Complex64> = (0..m.nrows()).map(|i| e.S().column_vector()[i]).collect();
    Ok(s.into_pyarray(py))
}

/// Adds the `_bench` submodule to the native module `m`.
pub(super) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let bench = PyModule::new(m.py(), "_bench")?;
    bench.add_function(wrap_pyfunction!(faer_eig, &bench)?)?;
    m.add_submodule(&bench)
}
