//! `Modes.energy_by_part` (docs/theory.md §5, "Energy by part") as a typed
//! result holding numpy arrays made once, here; its text table and long
//! table are `rotormodes.energy`'s, its HTML table `rotormodes._html`'s.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::exceptions::{PyIndexError, PyValueError};
use pyo3::prelude::*;

use super::convert::vec1;
use super::pycall::{call, repr_of};
use crate::analysis::EnergyByPart as Core;

fn grid<'py>(py: Python<'py>, v: &[Vec<f64>], columns: usize) -> Py<PyArray2<f64>> {
    Array2::from_shape_fn((v.len(), columns), |(i, j)| v[i][j]).into_pyarray(py).unbind()
}

/// Strain-energy and dissipation shares of each mode (rows, the order of
/// ``Modes``) over ``parts`` (columns: the retention's parts in its order,
/// then ``"blade (elastic)"`` and ``"blade (centrifugal)"``).
///
/// ``strain``: share of the mode's time-averaged strain energy (each row
/// sums to 1; the centrifugal share is negative where in-plane softening
/// outweighs the stiffening). ``viscous`` and ``structural``: shares of the
/// energy dissipated per cycle by viscous rates and by loss factors
/// (together they sum to 1 over a row, or are all 0 where the mode
/// dissipates nothing). ``predicted_damping_ratio``: the energy method's
/// damping ratio; ``damping_ratio`` the solve's, beside it. Constraint rows
/// (infinite stiffnesses, hinges, clamps) store no energy. ``kind`` and
/// ``frequency`` (rad/s) name the rows as ``Modes`` does; ``has_dampers``
/// says whether any part dissipates.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct EnergyByPart {
    e: Core,
    kind: Vec<String>,
    frequency: Vec<f64>,
    damping: Vec<f64>,
    arrays: [Py<PyArray2<f64>>; 4],
    vectors: [Py<PyArray1<f64>>; 3],
}

impl EnergyByPart {
    pub(crate) fn new(py: Python<'_>, e: Core, kind: Vec<String>, frequency: Vec<f64>, damping: Vec<f64>) -> Self {
        let c = e.columns.len();
        let arrays = [
            grid(py, &e.strain, c),
            grid(py, &e.viscous, c),
            grid(py, &e.structural, c),
            grid(py, &e.dissipation(), c),
        ];
        let vectors = [
            vec1(py, frequency.clone()).unbind(),
            vec1(py, damping.clone()).unbind(),
            vec1(py, e.predicted_damping_ratio.clone()).unbind(),
        ];
        EnergyByPart { e, kind, frequency, damping, arrays, vectors }
    }
}

#[pymethods]
impl EnergyByPart {
    /// The columns: the retention's parts in its order, then the blade's two.
    #[getter]
    fn parts(&self) -> Vec<String> {
        self.e.columns.clone()
    }
    /// The modes' names (as ``Modes.kind``).
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.kind.clone()
    }
    /// The modes' natural frequencies (rad/s).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.vectors[0].bind(py).clone()
    }
    /// The solve's damping ratios.
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.vectors[1].bind(py).clone()
    }
    /// Strain-energy shares (mode x part; each row sums to 1).
    #[getter]
    fn strain<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.arrays[0].bind(py).clone()
    }
    /// Shares of the dissipation by viscous rates (mode x part).
    #[getter]
    fn viscous<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.arrays[1].bind(py).clone()
    }
    /// Shares of the dissipation by loss factors (mode x part).
    #[getter]
    fn structural<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.arrays[2].bind(py).clone()
    }
    /// Share of the dissipation per part (``viscous + structural``).
    #[getter]
    fn dissipation<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        self.arrays[3].bind(py).clone()
    }
    /// The energy method's damping ratio of each mode.
    #[getter]
    fn predicted_damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.vectors[2].bind(py).clone()
    }
    /// Whether any part dissipates.
    #[getter]
    fn has_dampers(&self) -> bool {
        self.e.has_dampers
    }
    /// The strain-energy share of ``part`` in ``mode`` (index or name).
    fn share(&self, py: Python<'_>, mode: &Bound<'_, PyAny>, part: &Bound<'_, PyAny>) -> PyResult<f64> {
        let n = self.kind.len() as i64;
        let i = match mode.extract::<String>() {
            Ok(name) => match self.kind.iter().position(|k| *k == name) {
                Some(i) => i as i64,
                None => return Err(PyValueError::new_err(format!("{} is not in list", mode.repr()?))),
            },
            Err(_) => py.import("builtins")?.getattr("int")?.call1((mode,))?.extract::<i64>()?,
        };
        let i = if i < 0 { i + n } else { i };
        if !(0..n).contains(&i) {
            return Err(PyIndexError::new_err(format!("mode {i} is out of range (0..{n})")));
        }
        let j = part.extract::<String>().ok().and_then(|p| self.e.columns.iter().position(|c| *c == p));
        let Some(j) = j else {
            let message = format!("invalid value for `part`: {} (one of {})", part.repr()?, self.e.columns.join(", "));
            return Err(super::InputError::new_err(message));
        };
        Ok(self.e.strain[i as usize][j])
    }
    /// Strain-energy shares (%) by part, one column per mode (the lowest
    /// ``n_modes``, all when None), then the dissipation shares and the
    /// energy method's damping ratio beside the solve's
    /// (``rotormodes.energy.table``).
    #[pyo3(signature = (n_modes=Some(6)), text_signature = "($self, n_modes=6)")]
    fn table<'py>(slf: &Bound<'py, Self>, n_modes: Option<i64>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "energy", "table", (slf, n_modes), None)
    }
    /// A long-format DataFrame: mode, kind, part, strain, viscous,
    /// structural, dissipation (shares, 0 to 1).
    fn to_pandas<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "energy", "to_pandas", (slf,), None)
    }
    /// The strain-energy shares as an HTML table (``rotormodes._html.energy``).
    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "_html", "energy", (slf,), None)
    }
    /// Pickling: the core's shares and the modes' names, frequencies and
    /// damping ratios; the arrays are made again.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, (((Vec<String>, Grids, Vec<f64>, bool), Vec<String>, Vec<f64>, Vec<f64>),))> {
        let s = slf.get();
        let e = s.e.clone();
        let core = (e.columns, (e.strain, e.viscous, e.structural), e.predicted_damping_ratio, e.has_dampers);
        Ok((slf.get_type().getattr("_from_state")?, ((core, s.kind.clone(), s.frequency.clone(), s.damping.clone()),)))
    }
    /// Rebuilds pickled shares.
    #[staticmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        py: Python<'_>,
        state: ((Vec<String>, Grids, Vec<f64>, bool), Vec<String>, Vec<f64>, Vec<f64>),
    ) -> EnergyByPart {
        let ((columns, (strain, viscous, structural), predicted_damping_ratio, has_dampers), kind, frequency, damping) =
            state;
        let e = Core { columns, strain, viscous, structural, predicted_damping_ratio, has_dampers };
        EnergyByPart::new(py, e, kind, frequency, damping)
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        repr_of(slf.as_any(), "EnergyByPart", &["parts", "kind", "frequency", "damping_ratio", "strain", "has_dampers"])
    }
}

/// Strain, viscous and structural shares (pickling).
type Grids = (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<Vec<f64>>);
