//! `Campbell` and `Sweep`: tracked results (`Rotor.campbell`, `Rotor.sweep`)
//! as typed results holding numpy arrays made once, here; their plots
//! (`rotormodes.plot`), HTML tables (`rotormodes._html`) and crossings
//! (`rotormodes.placement`) are called from their methods.

use std::f64::consts::PI;

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyType};

use super::convert::vec1;
use super::curves::{repr, tracked_from_state, tracked_state, Curves, TrackedState};
use super::pycall::{call, kwargs};
use crate::analysis::Tracked;

/// Frequencies and damping of tracked modes over rotor speed.
///
/// ``frequency``, ``damping_ratio`` and ``real_part`` are arrays
/// (rpm x curve): natural frequency ``|λ|`` in rad/s (0 where the curve is
/// a real root: a zero root at rest, an overdamped stretch, past a
/// divergence), ``-Re λ/|λ|`` and ``Re λ`` (1/s, kept on real roots).
/// The curves are the lowest modes at the reference speed ``reference_rpm``
/// (the operating speed where one is given, else the highest), including
/// modes that are real roots over part of the range. ``kind`` names each
/// curve by its name at the reference speed; ``kind_at`` gives the name at
/// every speed ("real" on a real root); ``labels`` adds the kinetic-energy
/// shares where no family holds 60 %; ``energy_fractions`` (rpm x curve x 3:
/// lag, flap, torsion) are those shares at every speed.
///
/// ``reference`` is the index of the reference speed in ``rpm``;
/// ``operating_rpm`` the operating speed the plot marks (rpm, None when
/// none); ``warnings`` the tracking's notes (a curve whose name changes);
/// ``refinements`` the extra solves made where the step was refined at a
/// veering. ``frequency_hz`` and ``per_rev`` are the frequencies in Hz and
/// per rev, ``omega`` the speeds in rad/s.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Campbell {
    curves: Curves,
    rpm: Vec<f64>,
    rpm_array: Py<PyArray1<f64>>,
    omega: Py<PyArray1<f64>>,
    frequency_hz: Py<PyAny>,
    per_rev: Py<PyAny>,
    operating_rpm: Option<f64>,
    /// (rotor, collective_deg, coning_deg, method) of `Rotor.campbell`: lets
    /// `placement` refine crossings by solving.
    source: Py<PyAny>,
}

impl Campbell {
    pub(crate) fn new(
        py: Python<'_>,
        t: Tracked,
        rpm: Vec<f64>,
        operating_rpm: Option<f64>,
        source: Py<PyAny>,
    ) -> PyResult<Campbell> {
        let omega: Vec<f64> = rpm.iter().map(|r| r * PI / 30.0).collect();
        let (n, c) = (t.frequency.len(), t.frequency.first().map_or(0, |x| x.len()));
        let hz = Array2::from_shape_fn((n, c), |(i, j)| t.frequency[i][j] / (2.0 * PI));
        // Per rev is undefined at rest: NaN there.
        let om = |i: usize| if omega[i] > 0.0 { omega[i] } else { f64::NAN };
        let per_rev = Array2::from_shape_fn((n, c), |(i, j)| t.frequency[i][j] / om(i));
        Ok(Campbell {
            curves: Curves::new(py, t, None)?,
            rpm_array: vec1(py, rpm.clone()).unbind(),
            omega: vec1(py, omega.clone()).unbind(),
            frequency_hz: hz.into_pyarray(py).into_any().unbind(),
            per_rev: per_rev.into_pyarray(py).into_any().unbind(),
            rpm,
            operating_rpm,
            source,
        })
    }
}

#[pymethods]
impl Campbell {
    /// Rotor speeds (rpm).
    #[getter]
    fn rpm<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.rpm_array.bind(py).clone()
    }
    /// Natural frequencies ``|λ|`` (rad/s; rpm x curve).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.frequency.bind(py).clone()
    }
    /// Damping ratios ``-Re λ/|λ|`` (rpm x curve).
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.damping_ratio.bind(py).clone()
    }
    /// Real parts ``Re λ`` (1/s; rpm x curve), kept on real roots.
    #[getter]
    fn real_part<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.real_part.bind(py).clone()
    }
    /// Each curve's name at the reference speed.
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.curves.t.names.clone()
    }
    /// Each curve's name at every speed ("real" on a real root).
    #[getter]
    fn kind_at<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.curves.kind_at.bind(py).clone()
    }
    /// Kinetic-energy shares (rpm x curve x 3: lag, flap, torsion).
    #[getter]
    fn energy_fractions<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.energy_fractions.bind(py).clone()
    }
    /// The names with the kinetic-energy shares where no family holds 60 %.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.curves.t.labels.clone()
    }
    /// The index of the reference speed in ``rpm``.
    #[getter]
    fn reference(&self) -> usize {
        self.curves.t.reference
    }
    /// The operating speed the plot marks (rpm; None when none).
    #[getter]
    fn operating_rpm(&self) -> Option<f64> {
        self.operating_rpm
    }
    /// The tracking's notes (a curve whose name changes).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.curves.t.warnings.clone()
    }
    /// The extra solves made where the step was refined at a veering.
    #[getter]
    fn refinements(&self) -> usize {
        self.curves.t.refinements
    }
    /// ``(rotor, collective_deg, coning_deg, method)`` of the call that made
    /// the diagram (what ``placement`` solves again).
    #[getter]
    fn _source<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.source.bind(py).clone()
    }
    /// Rotor speeds (rad/s).
    #[getter]
    fn omega<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.omega.bind(py).clone()
    }
    /// The speed (rpm) at which the curves were chosen and named.
    #[getter]
    fn reference_rpm(&self) -> f64 {
        self.rpm[self.curves.t.reference]
    }
    /// Natural frequencies (Hz).
    #[getter]
    fn frequency_hz<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.frequency_hz.bind(py).clone()
    }
    /// Natural frequencies per rev (NaN at 0 rpm, where per rev is undefined).
    #[getter]
    fn per_rev<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.per_rev.bind(py).clone()
    }

    /// Frequency placement (docs/theory.md §5): the crossings of each
    /// curve with the per-rev lines ``n Ω`` (``per_rev``) inside
    /// ``rpm_band`` (``(lo, hi)`` rpm; default the whole diagram), and the
    /// stretches where a curve is within ``margin`` of a line,
    /// ``|ω/(nΩ) − 1| < margin``. Crossings are interpolated between the
    /// diagram's speeds, then (``refine``, for a diagram made by
    /// ``Rotor.campbell``) refined by solves to 1e-10. Returns a
    /// :class:`rotormodes.placement.Placement`; ``plot(placement=...)``
    /// marks it.
    #[pyo3(signature = (per_rev=None, rpm_band=None, margin=None, refine=None))]
    #[pyo3(text_signature = "($self, per_rev=(1, 2, 3, 4, 5, 6), rpm_band=None, margin=0.1, refine=True)")]
    fn placement<'py>(
        slf: &Bound<'py, Self>,
        per_rev: Option<&Bound<'py, PyAny>>,
        rpm_band: Option<&Bound<'py, PyAny>>,
        margin: Option<&Bound<'py, PyAny>>,
        refine: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        call(py, "placement", "placement", (slf,), Some(&kwargs!(py, per_rev, rpm_band, margin, refine)))
    }

    /// A long-format DataFrame: rpm, mode, kind, frequency, damping_ratio,
    /// real_part, kind_at (the name at that speed).
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let t = &self.curves.t;
        let n = t.names.len();
        let points = (0..self.rpm.len()).flat_map(|i| (0..n).map(move |j| (i, j)));
        let col = |f: &dyn Fn(usize, usize) -> f64| vec1(py, points.clone().map(|(i, j)| f(i, j)).collect());
        let d = PyDict::new(py);
        d.set_item("rpm", col(&|i, _| self.rpm[i]))?;
        d.set_item("mode", points.clone().map(|(_, j)| j).collect::<Vec<_>>())?;
        d.set_item("kind", points.clone().map(|(_, j)| t.names[j].clone()).collect::<Vec<_>>())?;
        d.set_item("frequency_rad_s", col(&|i, j| t.frequency[i][j]))?;
        d.set_item("damping_ratio", col(&|i, j| t.damping_ratio[i][j]))?;
        d.set_item("real_part", col(&|i, j| t.real_part[i][j]))?;
        d.set_item("kind_at", points.map(|(i, j)| t.kind[i][j].clone()).collect::<Vec<_>>())?;
        py.import("pandas")?.getattr("DataFrame")?.call1((d,))
    }

    /// Header and rows for a CSV: one row per rpm.
    fn rows(&self) -> (Vec<String>, Vec<Vec<f64>>) {
        self.curves.rows("rpm", &self.rpm)
    }

    /// A Campbell diagram in the style of the paper's Fig. 10
    /// (:func:`rotormodes.plot.campbell`).
    ///
    /// ``units``: "rad/s", "Hz" or "per_rev" (per-rev lines become
    /// horizontal); the default (None) is "per_rev" for a diagram with an
    /// operating speed, where it separates the low modes, else "rad/s".
    /// ``per_rev``: the multiples of the rotor speed drawn as lines, each
    /// labelled inside the axes where no curve covers the label;
    /// ``blades``: the blade count, whose line is emphasized; ``title``: the
    /// axes title (default none). The legend (curve labels) stands outside
    /// the axes, and the operating speed (``operating_rpm``, default the
    /// rotor's operating speed) is marked. ``mark_veerings``: diamonds
    /// where two curves exchange names (a veering). ``damping=True`` adds
    /// a second panel below with the damping ratios and its own legend;
    /// ``damping="real_part"`` shows the real parts ``Re λ`` (1/s) there
    /// instead, continuous through real-root stretches. With ``damping``,
    /// ``ax`` may be a pair of axes. ``placement``: a result of
    /// :meth:`placement` (or ``True`` for ``self.placement()``) marks its
    /// crossings (circles), its stretches within the margin (a wide pale
    /// band along the curve) and its rpm band (shaded). Returns the
    /// frequency axes (the damping panel is ``ax.figure.axes[1]``).
    #[pyo3(signature = (ax=None, per_rev=None, title=None, units=None, operating_rpm=None, damping=None, placement=None, blades=None, mark_veerings=None))]
    #[pyo3(
        text_signature = "($self, ax=None, per_rev=(1, 2, 3, 4, 5, 6), title=None, units=None, operating_rpm=None, damping=False, placement=None, blades=None, mark_veerings=True)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        per_rev: Option<&Bound<'py, PyAny>>,
        title: Option<&Bound<'py, PyAny>>,
        units: Option<&Bound<'py, PyAny>>,
        operating_rpm: Option<&Bound<'py, PyAny>>,
        damping: Option<&Bound<'py, PyAny>>,
        placement: Option<&Bound<'py, PyAny>>,
        blades: Option<&Bound<'py, PyAny>>,
        mark_veerings: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let kw = kwargs!(py, ax, per_rev, title, units, operating_rpm, damping, placement, blades, mark_veerings);
        call(py, "plot", "campbell", (slf,), Some(&kw))
    }

    /// Markers of a placement result on the frequency axes.
    fn _mark_placement<'py>(
        slf: &Bound<'py, Self>,
        ax: &Bound<'py, PyAny>,
        placement: &Bound<'py, PyAny>,
        units: &Bound<'py, PyAny>,
        lines: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "plot", "_mark_placement", (slf, ax, placement, units, lines), None)
    }

    /// Pickling: the core's data and the call's; the arrays are made again.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, ((TrackedState, Vec<f64>, Option<f64>, Py<PyAny>),))> {
        let c = slf.get();
        let state = (tracked_state(&c.curves.t), c.rpm.clone(), c.operating_rpm, c.source.clone_ref(slf.py()));
        Ok((slf.get_type().getattr("_from_state")?, (state,)))
    }

    /// Rebuilds a pickled diagram.
    #[classmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        cls: &Bound<'_, PyType>,
        state: (TrackedState, Vec<f64>, Option<f64>, Py<PyAny>),
    ) -> PyResult<Campbell> {
        let (t, rpm, operating_rpm, source) = state;
        Campbell::new(cls.py(), tracked_from_state(t), rpm, operating_rpm, source)
    }

    /// The Campbell data as an HTML table (:func:`rotormodes._html.campbell`).
    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "_html", "campbell", (slf,), None)
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let a = |name: &str| slf.getattr(name).and_then(|v| repr(&v));
        Ok(format!(
            "Campbell(rpm={}, frequency={}, damping_ratio={}, real_part={}, kind={}, reference={}, \
             operating_rpm={}, refinements={})",
            a("rpm")?,
            a("frequency")?,
            a("damping_ratio")?,
            a("real_part")?,
            a("kind")?,
            a("reference")?,
            a("operating_rpm")?,
            a("refinements")?
        ))
    }
}

/// Tracked modes over one parameter (arrays value x mode) or a grid of
/// two (``values2`` x ``values`` x mode, the first parameter fastest).
/// The curves are the lowest modes at the first value, named there
/// (``kind``); ``kind_at`` gives every point's names.
///
/// ``parameter`` / ``values`` and ``parameter2`` / ``values2`` (None for
/// one parameter) are the swept names and values (in the parameter's SI
/// unit, deg for ``_deg``, rpm for ``rpm``); ``frequency`` (rad/s),
/// ``damping_ratio`` and ``real_part`` (``Re λ``, 1/s) the tracked curves;
/// ``rpm_base`` the rotor speed (rpm) where ``rpm`` is not swept;
/// ``energy_fractions`` (point x curve x 3: lag, flap, torsion) and
/// ``labels`` as in :class:`Campbell`; ``reference`` the index of the value
/// the curves are chosen at; ``warnings`` the tracking's notes;
/// ``refinements`` the extra solves made at veerings.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Sweep {
    curves: Curves,
    parameter: String,
    values: Vec<f64>,
    values_array: Py<PyArray1<f64>>,
    parameter2: Option<String>,
    values2: Option<Vec<f64>>,
    values2_array: Option<Py<PyArray1<f64>>>,
    rpm_base: f64,
}

impl Sweep {
    pub(crate) fn new(
        py: Python<'_>,
        t: Tracked,
        (parameter, values): (&str, Vec<f64>),
        second: Option<(&str, Vec<f64>)>,
        rpm_base: f64,
    ) -> PyResult<Sweep> {
        let grid = second.as_ref().map(|(_, v2)| (v2.len(), values.len()));
        Ok(Sweep {
            curves: Curves::new(py, t, grid)?,
            parameter: parameter.to_string(),
            values_array: vec1(py, values.clone()).unbind(),
            values,
            parameter2: second.as_ref().map(|(p, _)| p.to_string()),
            values2_array: second.as_ref().map(|(_, v)| vec1(py, v.clone()).unbind()),
            values2: second.map(|(_, v)| v),
            rpm_base,
        })
    }
}

#[pymethods]
impl Sweep {
    /// The (first) swept parameter's name.
    #[getter]
    fn parameter(&self) -> &str {
        &self.parameter
    }
    /// The (first) parameter's values (its SI unit, deg for ``_deg``, rpm for ``rpm``).
    #[getter]
    fn values<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        self.values_array.bind(py).clone()
    }
    /// Natural frequencies ``|λ|`` (rad/s; value x curve, or values2 x values x curve).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.frequency.bind(py).clone()
    }
    /// Damping ratios ``-Re λ/|λ|`` (shaped as ``frequency``).
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.damping_ratio.bind(py).clone()
    }
    /// Real parts ``Re λ`` (1/s; shaped as ``frequency``).
    #[getter]
    fn real_part<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.real_part.bind(py).clone()
    }
    /// Each curve's name at the first value.
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.curves.t.names.clone()
    }
    /// Each curve's name at every point ("real" on a real root).
    #[getter]
    fn kind_at<'py>(&self, py: Python<'py>) -> Bound<'py, PyList> {
        self.curves.kind_at.bind(py).clone()
    }
    /// The second swept parameter's name (None for one parameter).
    #[getter]
    fn parameter2(&self) -> Option<&str> {
        self.parameter2.as_deref()
    }
    /// The second parameter's values (None for one parameter).
    #[getter]
    fn values2<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray1<f64>>> {
        self.values2_array.as_ref().map(|v| v.bind(py).clone())
    }
    /// The rotor speed (rpm) where ``rpm`` is not swept.
    #[getter]
    fn rpm_base(&self) -> f64 {
        self.rpm_base
    }
    /// Kinetic-energy shares (point x curve x 3: lag, flap, torsion).
    #[getter]
    fn energy_fractions<'py>(&self, py: Python<'py>) -> Bound<'py, PyAny> {
        self.curves.energy_fractions.bind(py).clone()
    }
    /// The names with the kinetic-energy shares where no family holds 60 %.
    #[getter]
    fn labels(&self) -> Vec<String> {
        self.curves.t.labels.clone()
    }
    /// The index of the value the curves are chosen at.
    #[getter]
    fn reference(&self) -> usize {
        self.curves.t.reference
    }
    /// The tracking's notes (a curve whose name changes).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.curves.t.warnings.clone()
    }
    /// The extra solves made at veerings.
    #[getter]
    fn refinements(&self) -> usize {
        self.curves.t.refinements
    }

    /// A long-format DataFrame: parameter value(s), mode, kind, frequency, damping.
    fn to_pandas<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let t = &self.curves.t;
        let (n, n1) = (t.names.len(), self.values.len());
        let points = (0..t.frequency.len()).flat_map(|p| (0..n).map(move |j| (p, j)));
        let col = |f: &dyn Fn(usize, usize) -> f64| vec1(py, points.clone().map(|(p, j)| f(p, j)).collect());
        let d = PyDict::new(py);
        d.set_item(&self.parameter, col(&|p, _| self.values[p % n1]))?;
        if let (Some(p2), Some(v2)) = (&self.parameter2, &self.values2) {
            d.set_item(p2, col(&|p, _| v2[p / n1]))?;
        }
        d.set_item("mode", points.clone().map(|(_, j)| j).collect::<Vec<_>>())?;
        d.set_item("kind", points.clone().map(|(_, j)| t.names[j].clone()).collect::<Vec<_>>())?;
        d.set_item("frequency_rad_s", col(&|p, j| t.frequency[p][j]))?;
        d.set_item("damping_ratio", col(&|p, j| t.damping_ratio[p][j]))?;
        py.import("pandas")?.getattr("DataFrame")?.call1((d,))
    }

    /// Header and rows for a CSV (one-parameter sweeps): one row per value,
    /// frequencies then damping ratios.
    fn rows(&self) -> (Vec<String>, Vec<Vec<f64>>) {
        self.curves.rows(&self.parameter, &self.values)
    }

    /// Each tracked mode's frequency (rad/s; or ``quantity="damping_ratio"``)
    /// against the (first) parameter (:func:`rotormodes.plot.sweep`), on
    /// ``ax`` (a new figure when None). ``damping`` adds a damping-ratio
    /// panel below with its own legend (default: with a new figure of
    /// frequencies; ``ax`` is then a pair of axes if given); ``log``: a log
    /// axis for the parameter (default: when the values are log-spaced over
    /// more than a decade). Returns the (upper) axes.
    #[pyo3(signature = (ax=None, quantity=None, damping=None, log=None))]
    #[pyo3(text_signature = "($self, ax=None, quantity='frequency', damping=None, log=None)")]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        ax: Option<&Bound<'py, PyAny>>,
        quantity: Option<&Bound<'py, PyAny>>,
        damping: Option<&Bound<'py, PyAny>>,
        log: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        call(py, "plot", "sweep", (slf,), Some(&kwargs!(py, ax, quantity, damping, log)))
    }

    /// Pickling: the core's data and the swept values; the arrays are made
    /// again.
    #[allow(clippy::type_complexity)]
    fn __reduce__<'py>(
        slf: &Bound<'py, Self>,
    ) -> PyResult<(Bound<'py, PyAny>, ((TrackedState, String, Vec<f64>, Option<(String, Vec<f64>)>, f64),))> {
        let s = slf.get();
        let second = s.parameter2.clone().zip(s.values2.clone());
        let state = (tracked_state(&s.curves.t), s.parameter.clone(), s.values.clone(), second, s.rpm_base);
        Ok((slf.get_type().getattr("_from_state")?, (state,)))
    }

    /// Rebuilds a pickled sweep.
    #[classmethod]
    #[allow(clippy::type_complexity)]
    fn _from_state(
        cls: &Bound<'_, PyType>,
        state: (TrackedState, String, Vec<f64>, Option<(String, Vec<f64>)>, f64),
    ) -> PyResult<Sweep> {
        let (t, parameter, values, second, rpm_base) = state;
        let second = second.as_ref().map(|(p, v)| (p.as_str(), v.clone()));
        Sweep::new(cls.py(), tracked_from_state(t), (&parameter, values), second, rpm_base)
    }

    /// The sweep as an HTML table (:func:`rotormodes._html.sweep`).
    fn _repr_html_<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "_html", "sweep", (slf,), None)
    }

    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let a = |name: &str| slf.getattr(name).and_then(|v| repr(&v));
        Ok(format!(
            "Sweep(parameter={}, values={}, frequency={}, damping_ratio={}, real_part={}, kind={}, \
             parameter2={}, values2={}, rpm_base={}, reference={}, refinements={})",
            a("parameter")?,
            a("values")?,
            a("frequency")?,
            a("damping_ratio")?,
            a("real_part")?,
            a("kind")?,
            a("parameter2")?,
            a("values2")?,
            a("rpm_base")?,
            a("reference")?,
            a("refinements")?
        ))
    }
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Campbell>()?;
    m.add_class::<Sweep>()?;
    Ok(())
}
