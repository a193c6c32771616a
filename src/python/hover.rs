//! `Aerodynamics`, `Rotor.hover`, `Rotor.hover_stability`,
//! `Rotor.hover_campbell`: hover aeroelastic stability (docs/theory.md §9)
//! as typed results holding numpy arrays.

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::convert::{array, num, type_err, vec1};
use super::pycall::kwargs;
use super::rotor::Rotor;
use super::InputError;
use crate::aero::{self, Chord};
use crate::hover::{self, HoverPoint, Swept};

/// Quasi-steady strip-theory aerodynamics of a hovering rotor.
///
/// Args:
///     blades: number of blades (for the rotor's thrust and inflow; None: 4).
///     chord: chord (m): a number, or rows ``[s, chord]`` over the span
///         (``s`` in m from the attachment, increasing, covering the lifting span).
///     lift_slope: lift-curve slope ``a`` (1/rad; None: 5.73).
///     drag_coefficient: profile drag coefficient ``c_d0`` (None: 0.01).
///     air_density: ``ρ`` (kg/m³; None: 1.225).
///     root_cutout: radius (m, from the rotor axis) inboard of which the
///         blade carries no load; None: lift from the attachment to the tip.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Aerodynamics {
    pub(crate) inner: aero::Aerodynamics,
}

fn chord_of(obj: &Bound<'_, PyAny>) -> PyResult<Chord> {
    if let Ok(c) = num("chord", obj) {
        return Ok(Chord::Constant(c));
    }
    let np = obj.py().import("numpy")?;
    let arr = np
        .call_method1("asarray", (obj, "float64"))
        .map_err(|_| type_err("chord", "a number or rows [s, chord]", obj))?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    if shape.len() != 2 || shape[1] != 2 {
        return Err(InputError::new_err(format!("`chord`: expected a number or rows [s, chord], got shape {shape:?}")));
    }
    let rows: Vec<Vec<f64>> = arr.call_method0("tolist")?.extract()?;
    Ok(Chord::Table(rows.iter().map(|r| [r[0], r[1]]).collect()))
}

#[pymethods]
impl Aerodynamics {
    #[new]
    #[pyo3(signature = (blades=None, *, chord, lift_slope=None, drag_coefficient=None, air_density=None, root_cutout=None))]
    fn new(
        blades: Option<&Bound<'_, PyAny>>,
        chord: &Bound<'_, PyAny>,
        lift_slope: Option<&Bound<'_, PyAny>>,
        drag_coefficient: Option<&Bound<'_, PyAny>>,
        air_density: Option<&Bound<'_, PyAny>>,
        root_cutout: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let blades = match blades.filter(|b| !b.is_none()) {
            None => aero::DEFAULT_BLADES,
            Some(b) => {
                if b.is_instance_of::<pyo3::types::PyBool>() {
                    return Err(type_err("blades", "an integer number of blades", b));
                }
                let n: i64 = b.extract().map_err(|_| type_err("blades", "an integer number of blades", b))?;
                u32::try_from(n)
                    .map_err(|_| crate::error::Error::invalid("aerodynamics.blades", n, "at least one blade"))?
            }
        };
        // The core's defaults where an argument is None.
        let mut inner = aero::Aerodynamics::defaults(blades, chord_of(chord)?);
        if let Some(x) = lift_slope.filter(|x| !x.is_none()) {
            inner.lift_slope = num("lift_slope", x)?;
        }
        if let Some(x) = drag_coefficient.filter(|x| !x.is_none()) {
            inner.drag_coefficient = num("drag_coefficient", x)?;
        }
        if let Some(x) = air_density.filter(|x| !x.is_none()) {
            inner.air_density = num("air_density", x)?;
        }
        if let Some(x) = root_cutout.filter(|x| !x.is_none()) {
            inner.root_cutout = Some(num("root_cutout", x)?);
        }
        inner.validate()?;
        Ok(Aerodynamics { inner })
    }
    /// Number of blades.
    #[getter]
    fn blades(&self) -> u32 {
        self.inner.blades
    }
    /// Chord (m): a number, or an array of rows ``[s, chord]``.
    #[getter]
    fn chord<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(match &self.inner.chord {
            Chord::Constant(c) => c.into_pyobject(py)?.into_any(),
            Chord::Table(t) => Array2::from_shape_fn((t.len(), 2), |(i, j)| t[i][j]).into_pyarray(py).into_any(),
        })
    }
    /// Lift-curve slope ``a`` (1/rad).
    #[getter]
    fn lift_slope(&self) -> f64 {
        self.inner.lift_slope
    }
    /// Profile drag coefficient ``c_d0``.
    #[getter]
    fn drag_coefficient(&self) -> f64 {
        self.inner.drag_coefficient
    }
    /// Air density (kg/m³).
    #[getter]
    fn air_density(&self) -> f64 {
        self.inner.air_density
    }
    /// Root cutout radius (m), or None.
    #[getter]
    fn root_cutout(&self) -> Option<f64> {
        self.inner.root_cutout
    }
    /// Solidity ``σ = N_b c̄/(πR)`` on ``blade`` (``c̄`` the mean chord).
    fn solidity(&self, blade: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.inner.solidity(&blade_of(blade)?))
    }
    /// Lock number ``γ = ρac̄R⁴/I_β`` of ``blade`` (``I_β`` about the attachment).
    fn lock_number(&self, blade: &Bound<'_, PyAny>) -> PyResult<f64> {
        Ok(self.inner.lock_number(&blade_of(blade)?))
    }
    /// A copy with aerodynamic parameters changed by name: ``params`` of
    /// ``chord``, ``lift_slope``, ``drag_coefficient``, ``air_density``.
    #[pyo3(signature = (**params))]
    fn with_params(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Aerodynamics> {
        let mut out = self.inner.clone();
        for (k, v) in super::convert::dict_params(params)? {
            out = out.with_param(&k, v)?;
        }
        Ok(Aerodynamics { inner: out })
    }
    /// The ``[aerodynamics]`` table of an input file's ``text`` (TOML), or
    /// None when the file has none.
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Option<Aerodynamics>> {
        Ok(aero::Aerodynamics::from_toml(text)?.map(|inner| Aerodynamics { inner }))
    }
    /// The ``[aerodynamics]`` table as TOML.
    fn to_toml(&self) -> PyResult<String> {
        Ok(self.inner.to_toml()?)
    }
    fn __repr__(&self) -> String {
        let a = &self.inner;
        let chord = match &a.chord {
            Chord::Constant(c) => format!("{c}"),
            Chord::Table(t) => format!("<{} rows>", t.len()),
        };
        format!(
            "Aerodynamics(blades={}, chord={chord}, lift_slope={}, drag_coefficient={}, air_density={}, root_cutout={})",
            a.blades,
            a.lift_slope,
            a.drag_coefficient,
            a.air_density,
            a.root_cutout.map_or("None".into(), |r| r.to_string())
        )
    }
}

fn blade_of(obj: &Bound<'_, PyAny>) -> PyResult<crate::blade::Blade> {
    let b = obj.cast::<super::blade::Blade>().map_err(|_| type_err("blade", "a rotormodes.Blade", obj))?;
    Ok(b.get().inner.clone())
}

fn aero_of(obj: &Bound<'_, PyAny>) -> PyResult<aero::Aerodynamics> {
    let a = obj.cast::<Aerodynamics>().map_err(|_| type_err("aerodynamics", "a rotormodes.Aerodynamics", obj))?;
    Ok(a.get().inner.clone())
}

fn rotor_of<'py>(obj: &Bound<'py, PyAny>) -> PyResult<Bound<'py, Rotor>> {
    obj.cast::<Rotor>().cloned().map_err(|_| type_err("rotor", "a rotormodes.Rotor", obj))
}

fn equilibrium_dict<'py>(py: Python<'py>, e: &hover::Equilibrium) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("coning_deg", e.coning.to_degrees())?;
    d.set_item("lag_deg", e.lag.to_degrees())?;
    d.set_item("inflow", e.inflow)?;
    d.set_item("thrust_coefficient", e.thrust_coefficient)?;
    d.set_item("thrust", e.thrust)?;
    d.set_item("torque", e.torque)?;
    d.set_item("power_coefficient", e.torque_coefficient)?;
    d.set_item("pitch_deg", e.pitch.to_degrees())?;
    d.set_item("root_flap_deg", e.root_flap.to_degrees())?;
    d.set_item("root_lag_deg", e.root_lag.to_degrees())?;
    d.set_item("iterations", e.iterations)?;
    d.set_item("q", vec1(py, e.q.clone()))?;
    Ok(d)
}

/// Hover modes about the steady hover state (``Rotor.hover``).
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Hover {
    inner: hover::Hover,
}

#[pymethods]
impl Hover {
    /// Natural frequencies ``|λ|`` (rad/s), as ``Rotor.modes``.
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.modes.frequency())
    }
    /// Damping ratios ``−Re λ/|λ|``.
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.modes.damping_ratio())
    }
    /// Mode names ("flap 1", "lag 1", …).
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.inner.modes.kinds.iter().map(|k| k.to_string()).collect()
    }
    /// Oscillatory eigenvalues ``σ + iω_d`` (1/s).
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<Complex64>> {
        self.inner.modes.eigenvalues.clone().into_pyarray(py)
    }
    /// Real roots (1/s): overdamped modes, static divergence (positive).
    #[getter]
    fn real_roots<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.modes.real_roots.clone())
    }
    /// Whether each mode is stable (``Re λ ≤ 1e-8 |λ|``).
    #[getter]
    fn stable(&self) -> Vec<bool> {
        self.inner.modes.stable()
    }
    /// True when no mode grows and no real root is positive.
    #[getter]
    fn is_stable(&self) -> bool {
        self.inner.modes.is_stable()
    }
    /// The steady state: ``coning_deg``, ``lag_deg`` (lead positive),
    /// ``inflow`` (λ = v_i/ΩR), ``thrust_coefficient``, ``thrust`` (N),
    /// ``torque`` (N·m), ``power_coefficient``, ``pitch_deg`` (steady root
    /// pitch), ``root_flap_deg``, ``root_lag_deg``, ``iterations``, ``q``.
    #[getter]
    fn equilibrium<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        equilibrium_dict(py, &self.inner.equilibrium)
    }
    /// The modes as a ``Modes`` (vectors, shapes, tables).
    #[getter]
    fn modes(&self) -> super::modes::Modes {
        super::modes::Modes { inner: self.inner.modes.clone() }
    }
    /// Rotor speed (rpm).
    #[getter]
    fn rpm(&self) -> f64 {
        self.inner.point.rpm
    }
    /// Collective (deg).
    #[getter]
    fn collective_deg(&self) -> f64 {
        self.inner.point.collective_deg
    }
    /// A printable table of the steady state and the lowest ``n_modes``
    /// modes (the converged ones when None).
    #[pyo3(signature = (n_modes=None))]
    fn table(&self, n_modes: Option<usize>) -> String {
        let e = &self.inner.equilibrium;
        // The modes' own header would state the in-vacuo operating point
        // (the steady pitch as collective, the precone as coning): the hover
        // header above says it instead.
        let t = self.inner.modes.table_n(n_modes);
        let rows = t.split_once('\n').map_or(t.as_str(), |(_, r)| r);
        format!(
            "hover at {} rpm, collective {} deg: coning {:.4} deg, lag {:.4} deg, pitch {:.4} deg, inflow {:.6}, C_T {:.6e}\n{}",
            self.inner.point.rpm,
            self.inner.point.collective_deg,
            e.coning.to_degrees(),
            e.lag.to_degrees(),
            e.pitch.to_degrees(),
            e.inflow,
            e.thrust_coefficient,
            rows
        )
    }
    fn __len__(&self) -> usize {
        self.inner.modes.len()
    }
    fn __repr__(&self) -> String {
        format!(
            "Hover({} modes at {} rpm, collective {} deg, {})",
            self.inner.modes.len(),
            self.inner.point.rpm,
            self.inner.point.collective_deg,
            if self.inner.modes.is_stable() { "stable" } else { "unstable" }
        )
    }
}

/// Hover modes over collective (``Rotor.hover_stability``) or rotor speed
/// (``Rotor.hover_campbell``), each curve one mode followed by MAC.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct HoverSweep {
    inner: hover::HoverSweep,
}

fn grid<'py>(py: Python<'py>, v: Vec<Vec<f64>>) -> Bound<'py, PyArray2<f64>> {
    let (m, n) = (v.len(), v.first().map_or(0, |r| r.len()));
    Array2::from_shape_fn((m, n), |(i, j)| v[i][j]).into_pyarray(py)
}

#[pymethods]
impl HoverSweep {
    /// What varies: ``"collective_deg"`` or ``"rpm"``.
    #[getter]
    fn swept(&self) -> &'static str {
        match self.inner.swept {
            Swept::Collective => "collective_deg",
            Swept::Rpm => "rpm",
        }
    }
    /// Collective at each point (deg).
    #[getter]
    fn collective_deg<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.points.iter().map(|p| p.collective_deg).collect())
    }
    /// Rotor speed at each point (rpm).
    #[getter]
    fn rpm<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        vec1(py, self.inner.points.iter().map(|p| p.rpm).collect())
    }
    /// Natural frequencies (rad/s), n_points × n_modes (NaN where a curve is lost).
    #[getter]
    fn frequency<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        grid(py, self.inner.frequency())
    }
    /// Damping ratios, n_points × n_modes (NaN where a curve is lost).
    #[getter]
    fn damping_ratio<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        grid(py, self.inner.damping_ratio())
    }
    /// Eigenvalues (1/s), n_points × n_modes (NaN where lost).
    #[getter]
    fn eigenvalues<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<Complex64>> {
        let e = &self.inner.eigenvalues;
        let (m, n) = (e.len(), e.first().map_or(0, |r| r.len()));
        Array2::from_shape_fn((m, n), |(i, j)| e[i][j].unwrap_or(Complex64::new(f64::NAN, f64::NAN))).into_pyarray(py)
    }
    /// Each curve's name at the first point.
    #[getter]
    fn kind(&self) -> Vec<String> {
        self.inner.kinds.clone()
    }
    /// Each curve's name at each point.
    #[getter]
    fn kind_at(&self) -> Vec<Vec<String>> {
        self.inner.kinds_at.clone()
    }
    /// Whether every mode is stable at each point.
    #[getter]
    fn stable<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<bool>> {
        self.inner.stable.clone().into_pyarray(py)
    }
    /// The steady state at each point: the keys of ``Hover.equilibrium``
    /// (but ``q``), each an array over the points.
    #[getter]
    fn equilibrium<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let e = &self.inner.equilibria;
        let d = PyDict::new(py);
        let col = |f: &dyn Fn(&hover::Equilibrium) -> f64| vec1(py, e.iter().map(f).collect());
        d.set_item("coning_deg", col(&|x| x.coning.to_degrees()))?;
        d.set_item("lag_deg", col(&|x| x.lag.to_degrees()))?;
        d.set_item("inflow", col(&|x| x.inflow))?;
        d.set_item("thrust_coefficient", col(&|x| x.thrust_coefficient))?;
        d.set_item("thrust", col(&|x| x.thrust))?;
        d.set_item("torque", col(&|x| x.torque))?;
        d.set_item("power_coefficient", col(&|x| x.torque_coefficient))?;
        d.set_item("pitch_deg", col(&|x| x.pitch.to_degrees()))?;
        d.set_item("root_flap_deg", col(&|x| x.root_flap.to_degrees()))?;
        d.set_item("root_lag_deg", col(&|x| x.root_lag.to_degrees()))?;
        Ok(d)
    }
    /// Where curve ``k``'s damping ratio crosses zero (linear
    /// interpolation between points): the stability boundary.
    fn crossings(&self, k: usize) -> PyResult<Vec<f64>> {
        if k >= self.inner.kinds.len() {
            return Err(InputError::new_err(format!("`k`: {k} is not a curve (0..{})", self.inner.kinds.len())));
        }
        Ok(self.inner.crossings(k))
    }
    /// Notes (curves lost).
    #[getter]
    fn warnings(&self) -> Vec<String> {
        self.inner.warnings.clone()
    }
    /// The damping ratio of the lag curves (or of ``modes``: curve indices)
    /// against the swept value, the zero line and each crossing of it (the
    /// stability boundary) marked, on ``ax`` (a new figure when None) with
    /// ``title``. Returns the matplotlib Axes; ``path`` saves the figure (PNG)
    /// (:func:`rotormodes.plot.hover_sweep`).
    #[pyo3(signature = (modes=None, ax=None, path=None, title=None))]
    fn plot<'py>(
        slf: &Bound<'py, Self>,
        modes: Option<&Bound<'py, PyAny>>,
        ax: Option<&Bound<'py, PyAny>>,
        path: Option<&Bound<'py, PyAny>>,
        title: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        super::pycall::call(py, "plot", "hover_sweep", (slf,), Some(&kwargs!(py, modes, ax, path, title)))
    }
    fn __len__(&self) -> usize {
        self.inner.values.len()
    }
    fn __repr__(&self) -> String {
        format!(
            "HoverSweep({} points over {}, {} curves)",
            self.inner.values.len(),
            self.swept(),
            self.inner.kinds.len()
        )
    }
}

/// `Rotor.hover`.
pub(crate) fn hover_modes(
    py: Python<'_>,
    rotor: &Bound<'_, PyAny>,
    rpm: &Bound<'_, PyAny>,
    collective_deg: &Bound<'_, PyAny>,
    aerodynamics: &Bound<'_, PyAny>,
    precone_deg: f64,
    steady_lag: bool,
) -> PyResult<Hover> {
    let rotor = rotor_of(rotor)?;
    let point =
        HoverPoint { rpm: num("rpm", rpm)?, collective_deg: num("collective_deg", collective_deg)?, precone_deg };
    let air = aero_of(aerodynamics)?;
    let inner = &rotor.get().inner;
    let perturb = hover::Perturb { drop_lag: !steady_lag };
    let h = py.detach(|| inner.hover_perturbed(&point, &air, &perturb))?;
    Ok(Hover { inner: h })
}

/// `Rotor.hover_stability` (`swept="collective_deg"`, `fixed` the rpm) and
/// `Rotor.hover_campbell` (`swept="rpm"`, `fixed` the collective), the
/// sweep's notes shown as warnings.
#[allow(clippy::too_many_arguments)]
pub(crate) fn hover_sweep(
    py: Python<'_>,
    rotor: &Bound<'_, PyAny>,
    swept: &str,
    values: &Bound<'_, PyAny>,
    fixed: &Bound<'_, PyAny>,
    aerodynamics: &Bound<'_, PyAny>,
    n_modes: usize,
    precone_deg: f64,
) -> PyResult<HoverSweep> {
    let rotor = rotor_of(rotor)?;
    let air = aero_of(aerodynamics)?;
    let (kind, field) = match swept {
        "collective_deg" => (Swept::Collective, "collective_deg"),
        "rpm" => (Swept::Rpm, "rpm"),
        _ => return Err(InputError::new_err(format!("`swept`: {swept} (expected collective_deg or rpm)"))),
    };
    let vals = array(field, values)?;
    let f = num(if kind == Swept::Collective { "rpm" } else { "collective_deg" }, fixed)?;
    let base = match kind {
        Swept::Collective => HoverPoint { rpm: f, collective_deg: 0.0, precone_deg },
        Swept::Rpm => HoverPoint { rpm: 1.0, collective_deg: f, precone_deg },
    };
    let inner = &rotor.get().inner;
    let s = py.detach(|| inner.hover_sweep(kind, &vals, &base, &air, n_modes))?;
    super::pycall::warn(py, &s.warnings)?;
    Ok(HoverSweep { inner: s })
}

/// `Rotor.hover_sensitivities` (a `rotormodes.Sensitivities`).
pub(crate) fn hover_sensitivities<'py>(
    py: Python<'py>,
    rotor: &Bound<'py, PyAny>,
    rpm: &Bound<'py, PyAny>,
    collective_deg: &Bound<'py, PyAny>,
    aerodynamics: &Bound<'py, PyAny>,
    parameters: &Bound<'py, PyAny>,
    precone_deg: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let rotor = rotor_of(rotor)?;
    let point =
        HoverPoint { rpm: num("rpm", rpm)?, collective_deg: num("collective_deg", collective_deg)?, precone_deg };
    let air = aero_of(aerodynamics)?;
    let params = super::sensitivity::names(parameters)?;
    let inner = &rotor.get().inner;
    let s = py.detach(|| {
        let refs: Vec<&str> = params.iter().map(String::as_str).collect();
        inner.hover_sensitivities(&point, &air, &refs)
    })?;
    super::sensitivity::sensitivities_result(py, &s, point.rpm, point.collective_deg, precone_deg)
}

pub(crate) fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Aerodynamics>()?;
    m.add_class::<Hover>()?;
    m.add_class::<HoverSweep>()?;
    Ok(())
}
