//! `Modes`: the results of one solve.

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;

use super::convert::{array, vec1};
use super::pycall::{call, kwargs};
use crate::modes::Modes as CoreModes;

/// Modes at one operating point, sorted by natural frequency.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Modes {
    pub(crate) inner: CoreModes,
}

#[pymethods]
impl Modes {
    /// Natural frequencies `|λ|` (rad/s).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.frequency())
    }
    /// Damped frequencies Im λ (rad/s).
    #[getter]
    fn damped_frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.damped_frequency())
    }
    /// Natural frequencies (Hz).
    #[getter]
    fn frequency_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.frequency_hz())
    }
    /// Natural frequencies per rev (None at zero rotor speed).
    #[getter]
    fn per_rev<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.inner.per_rev().map(|v| vec1(py, v))
    }
    /// Damping ratios `−Re λ / |λ|`.
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.damping_ratio())
    }
    /// Mode names, e.g. "flap 1", "lag 1", "torsion 1".
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.inner.kinds.iter().map(|k| k.to_string()).collect()
    }
    /// Oscillatory eigenvalues σ + iω_d (1/s, one per conjugate pair).
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<Complex64>> {
        self.inner.eigenvalues.clone().into_pyarray(py)
    }
    /// Real roots (1/s), ascending: overdamped modes, static instabilities
    /// (positive), and static zero roots (exactly 0).
    #[getter]
    fn real_roots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.real_roots.clone())
    }
    /// How many real roots are static zero roots.
    #[getter]
    fn n_zero_roots(&self) -> usize {
        self.inner.n_zero_roots
    }
    /// Rotor speed Ω (rad/s).
    #[getter]
    fn omega(&self) -> f64 {
        self.inner.omega
    }
    /// Rotor speed (rpm).
    #[getter]
    fn rpm(&self) -> f64 {
        self.inner.rpm()
    }
    /// Collective pitch θ₀ of the solve (deg): the call's, else the
    /// rotor's stored operating point.
    #[getter]
    fn collective_deg(&self) -> f64 {
        self.inner.collective.to_degrees()
    }
    /// Coning β_c of the solve (deg): the call's, else the rotor's stored
    /// operating point.
    #[getter]
    fn coning_deg(&self) -> f64 {
        self.inner.coning.to_degrees()
    }
    /// Eigenvectors in generalized coordinates (N × n_modes, complex).
    #[getter]
    fn vectors<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<Complex64>> {
        let v = &self.inner.vectors;
        Array2::from_shape_fn((v.nrows(), v.ncols()), |(i, j)| v[(i, j)]).into_pyarray(py)
    }
    /// Kinetic-energy fractions (n_modes × 3: lag, flap, torsion).
    #[getter]
    fn energy_fractions<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let e = &self.inner.energy_fractions;
        Array2::from_shape_fn((e.len(), 3), |(i, j)| e[i][j]).into_pyarray(py)
    }
    /// Largest normwise backward error of the modes (None unless solved
    /// with `check=True`).
    #[getter]
    fn residual(&self) -> Option<f64> {
        self.inner.residual
    }
    /// Condition estimate: `max |λ| / min |λ|` over the non-zero roots; the
    /// lowest modes' relative errors are about 2.2e-16 times this.
    #[getter]
    fn condition(&self) -> f64 {
        self.inner.condition()
    }
    /// Notes from assembly (e.g. redundant constraints).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }
    /// Complex mode shapes at stations `s` (m from the attachment, paper
    /// Eq. 10): a tuple `(v, w, phi)` of arrays (n_modes × len(s)); v, w in m,
    /// phi in rad, normalized so the largest tip component is 1 + 0i.
    fn shape<'py>(&self, py: Python<'py>, s: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyTuple>> {
        let s = array("s", s)?;
        let sh = self.inner.shape_at(&s)?;
        let conv =
            |m: &Vec<Vec<Complex64>>| Array2::from_shape_fn((m.len(), s.len()), |(i, j)| m[i][j]).into_pyarray(py);
        PyTuple::new(py, [conv(&sh.v), conv(&sh.w), conv(&sh.phi)])
    }
    /// A printable table of the lowest `n_modes` modes; when None, the
    /// converged ones (a line says how many above the basis's reach are
    /// left out), every mode with `all_modes=True`. Names with
    /// kinetic-energy shares where no family holds 60 %, modes above the
    /// highest retained cantilever frequency marked `*` (not converged),
    /// real roots below; the name column as wide as the longest name.
    #[pyo3(signature = (n_modes=None, all_modes=false))]
    fn table(&self, n_modes: Option<usize>, all_modes: bool) -> String {
        if all_modes {
            self.inner.table_all()
        } else {
            self.inner.table_n(n_modes)
        }
    }
    /// Names with kinetic-energy shares beside them where no family holds
    /// 60 % of a mode's kinetic energy, e.g. "flap 2 (flap 52%, torsion 45%)".
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.inner.labels()
    }
    /// Whether each mode is within the basis's reach (natural frequency at
    /// most the highest retained cantilever frequency).
    #[getter]
    fn converged<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.inner.converged().into_pyarray(py)
    }
    /// Whether each oscillatory mode is stable (`Re λ ≤ 1e-8·|λ|`).
    #[getter]
    fn stable<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.inner.stable().into_pyarray(py)
    }
    /// True when every oscillatory mode is stable and no real root is
    /// positive (no static divergence).
    #[getter]
    fn is_stable(&self) -> bool {
        self.inner.is_stable()
    }
    /// The positive real roots (1/s, ascending): static divergences.
    #[getter]
    fn divergent_roots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.divergent_roots())
    }
    /// The direction of each divergent root: dominant family and root DOF,
    /// e.g. "lag (root xi)".
    #[getter]
    fn divergent_directions(&self) -> Vec<String> {
        self.inner.divergent_directions()
    }
    /// Elastic length of the blade L = R − e_a (m): the span of `shape`.
    #[getter]
    fn blade_length(&self) -> f64 {
        self.inner.blade().length()
    }
    /// Energy by part (docs/theory.md §5): for each mode, the share of its
    /// strain energy in each retention part and in the blade (elastic and
    /// centrifugal), each damper's share of the dissipation, and the damping
    /// ratio the energy method predicts. Returns an :class:`EnergyByPart`.
    fn energy_by_part(&self, py: Python<'_>) -> PyResult<super::energy::EnergyByPart> {
        let e = self.inner.energy_by_part()?;
        let (kind, frequency, damping) = (self.kind(), self.inner.frequency(), self.inner.damping_ratio());
        Ok(super::energy::EnergyByPart::new(py, e, kind, frequency, damping))
    }
    /// Complex mode shapes in the style of the paper's Fig. 6: ``v`` and
    /// ``w`` (m) and ``φ`` (deg) along the span from the attachment, real parts
    /// dashed and imaginary parts solid, one panel per component. ``modes``:
    /// indices or names ("lag 1"); default the first three; ``stations``: the
    /// number of points along the span; ``fig``: a matplotlib figure to draw
    /// in (a new one when None). Returns the figure
    /// (:func:`rotormodes.plot.shapes`).
    #[pyo3(signature = (modes=None, stations=None, fig=None), text_signature = "($self, modes=None, stations=60, fig=None)")]
    fn plot_shapes<'py>(
        slf: &Bound<'py, Self>,
        modes: Option<&Bound<'py, PyAny>>,
        stations: Option<&Bound<'py, PyAny>>,
        fig: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        call(py, "plot", "shapes", (slf,), Some(&kwargs!(py, modes, stations, fig)))
    }
    /// The mode table as HTML (Jupyter's rich display): name, natural
    /// frequency (rad/s, Hz), per rev, damping ratio, converged.
    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "_html", "modes", (slf,), None)
    }
    fn __len__(&self) -> usize {
        self.inner.len()
    }
    fn __repr__(&self) -> String {
        self.inner.table()
    }
}
