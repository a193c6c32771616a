//! `_GroundResonance`: the coupled rotor-hub model (docs/theory.md §7),
//! wrapped by `rotormodes.GroundResonance`; its modes and Coleman diagrams
//! are typed results ([`super::gr_results`]).

use numpy::ndarray::Array2;
use numpy::{Complex64, IntoPyArray, PyArray2};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use super::convert::{array, num, operating_on, opt_num, type_err, vec1};
use super::gr_results::{Coleman, GroundResonanceModes};
use super::pycall::repr_of;
use super::rotor::Rotor;
use super::InputError;
use crate::ground_resonance::{BladeModel, GroundResonance as Core, Hub};
use crate::rotor::Operating;
use crate::Method;

/// `hub=`: a dict of `m_x`, `m_y`, `k_x`, `k_y` (required), `c_x`, `c_y`.
fn hub_arg(obj: &Bound<'_, PyAny>) -> PyResult<Hub> {
    let d = obj.cast::<PyDict>().map_err(|_| type_err("hub", "a dict with keys m_x, m_y, k_x, k_y, c_x, c_y", obj))?;
    let mut pairs: Vec<(String, f64)> = vec![];
    for (k, v) in d.iter() {
        let k: String = k.extract().map_err(|_| type_err("hub key", "a string", &k))?;
        let v = num(&format!("hub.{k}"), &v)?;
        pairs.push((k, v));
    }
    let refs: Vec<(&str, f64)> = pairs.iter().map(|(k, v)| (k.as_str(), *v)).collect();
    Ok(Hub::from_pairs(&refs)?)
}

fn hub_dict<'py>(py: Python<'py>, h: &Hub) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    for (k, v) in h.fields() {
        d.set_item(k, v)?;
    }
    Ok(d)
}

fn count(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<usize> {
    if obj.is_instance_of::<pyo3::types::PyBool>() {
        return Err(type_err(field, "an integer", obj));
    }
    let v: i64 = obj.extract().map_err(|_| type_err(field, "an integer", obj))?;
    if v < 0 {
        return Err(InputError::new_err(format!("invalid value for `{field}`: {v} (a count >= 0)")));
    }
    Ok(v as usize)
}

fn mat<'py>(py: Python<'py>, m: &faer::Mat<f64>) -> Bound<'py, PyArray2<f64>> {
    Array2::from_shape_fn((m.nrows(), m.ncols()), |(i, j)| m[(i, j)]).into_pyarray(py)
}

fn blade_dict<'py>(py: Python<'py>, b: &BladeModel) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("omega", b.omega)?;
    d.set_item("mass", mat(py, &b.mass))?;
    d.set_item("damping", mat(py, &b.damping))?;
    d.set_item("stiffness", mat(py, &b.stiffness))?;
    d.set_item("s_r", vec1(py, b.s_r.clone()))?;
    d.set_item("s_t", vec1(py, b.s_t.clone()))?;
    let roots: Vec<Complex64> = b.roots.iter().map(|r| Complex64::new(r.0.re, r.0.im)).collect();
    let partners: Vec<Complex64> = b.roots.iter().map(|r| Complex64::new(r.1.re, r.1.im)).collect();
    d.set_item("eigenvalues", roots.into_pyarray(py))?;
    d.set_item("partners", partners.into_pyarray(py))?;
    d.set_item("kind", b.names.clone())?;
    d.set_item("imag_fraction", vec1(py, b.imag_fraction.clone()))?;
    d.set_item("represented", b.represented)?;
    d.set_item("blade_mass", b.blade_mass)?;
    Ok(d)
}

/// N identical blades on a hub moving in x and y (docs/theory.md §7). The
/// thin wrapper `rotormodes.GroundResonance` is the public face.
#[pyclass(frozen, module = "rotormodes._core", name = "_GroundResonance")]
pub struct GroundResonance {
    inner: Core,
}

#[pymethods]
impl GroundResonance {
    #[new]
    #[pyo3(signature = (rotor, blades, hub, blade_modes=None, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        rotor: &Bound<'_, PyAny>,
        blades: &Bound<'_, PyAny>,
        hub: &Bound<'_, PyAny>,
        blade_modes: Option<&Bound<'_, PyAny>>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
    ) -> PyResult<Self> {
        let r = rotor.cast::<Rotor>().map_err(|_| type_err("rotor", "a rotormodes.Rotor", rotor))?;
        let core_rotor = r.get().inner.clone();
        let blades = count("blades", blades)?;
        let hub = hub_arg(hub)?;
        let bm = match blade_modes {
            Some(b) if !b.is_none() => count("blade_modes", b)?,
            _ => Core::DEFAULT_BLADE_MODES,
        };
        let op = operating_on(&core_rotor, None, collective_deg, coning_deg)?;
        let (col, con) = (op.collective_deg, op.coning_deg);
        let method = Method::parse(method)?;
        let inner = Core::new(core_rotor, blades, hub, bm)?.with_operating(col, con)?.with_method(method);
        Ok(GroundResonance { inner })
    }

    /// Fixed-frame modes at `rpm` (a `GroundResonanceModes`).
    fn modes(&self, py: Python<'_>, rpm: &Bound<'_, PyAny>) -> PyResult<GroundResonanceModes> {
        let rpm = num("rpm", rpm)?;
        let g = &self.inner;
        let m = py.detach(|| g.modes(rpm))?;
        Ok(GroundResonanceModes::new(py, &m, blade_dict(py, &m.blade)?))
    }

    /// The blade model at `rpm` (rotating frame): `mass`, `damping`,
    /// `stiffness` (m×m), first moments `s_r`, `s_t` (kg·m per unit
    /// coordinate), the blade modes' `eigenvalues` and `partners`, `kind`,
    /// `imag_fraction`, `represented`, `blade_mass` (kg). `full=True`: every
    /// coordinate of the constrained blade model (no modal truncation);
    /// `count`: at least that many blade modes, as a Coleman diagram keeps.
    #[pyo3(signature = (rpm, full=false, count=None))]
    fn blade_model<'py>(
        &self,
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        full: bool,
        count: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let rpm = num("rpm", rpm)?;
        let count = match count {
            Some(c) if !c.is_none() => Some(self::count("count", c)?),
            _ => None,
        };
        let g = &self.inner;
        let b = py.detach(|| {
            if full {
                let (c, k) = g.operating();
                let op = Operating { rpm, collective_deg: c, coning_deg: k };
                op.check()?;
                BladeModel::full(g.rotor(), &op, Method::Lagrange)
            } else if let Some(k) = count {
                g.blade_model_with(rpm, k)
            } else {
                g.blade_model(rpm)
            }
        })?;
        blade_dict(py, &b)
    }

    /// A Coleman diagram over `rpm` (strictly increasing), its notes (blade
    /// modes whose real shape leaves out much of the complex mode) shown as
    /// warnings.
    fn coleman(&self, py: Python<'_>, rpm: &Bound<'_, PyAny>) -> PyResult<Coleman> {
        let rpms = array("rpm", rpm)?;
        let g = &self.inner;
        let c = py.detach(|| g.coleman(&rpms))?;
        let notes = c.warnings.clone();
        let out = Coleman::new(py, c)?;
        super::pycall::warn(py, &notes)?;
        Ok(out)
    }

    /// The smallest value of `parameter` keeping every mode's damping ratio
    /// at least `margin` over `[lo, hi]` rpm, a `LagDamping` whose `unit`
    /// and `element` are `unit_element` (the parameter's unit and its
    /// damper in words).
    #[pyo3(signature = (lo, hi, margin=None, parameter="c_xi", n_rpm=None, unit_element=(String::new(), String::new())))]
    #[pyo3(text_signature = "($self, lo, hi, margin=None, parameter='c_xi', n_rpm=None, unit_element=('', ''))")]
    #[allow(clippy::too_many_arguments)]
    fn required_lag_damping(
        &self,
        py: Python<'_>,
        lo: &Bound<'_, PyAny>,
        hi: &Bound<'_, PyAny>,
        margin: Option<&Bound<'_, PyAny>>,
        parameter: &str,
        n_rpm: Option<&Bound<'_, PyAny>>,
        unit_element: (String, String),
    ) -> PyResult<LagDamping> {
        let (lo, hi, margin) = (num("rpm.lo", lo)?, num("rpm.hi", hi)?, opt_num("margin", margin)?);
        let n_rpm = match n_rpm {
            Some(n) if !n.is_none() => count("n_rpm", n)?,
            _ => Core::DEFAULT_N_RPM,
        };
        let g = &self.inner;
        let r = py.detach(|| g.required_lag_damping(lo, hi, margin, parameter, n_rpm))?;
        let (unit, element) = unit_element;
        Ok(LagDamping::of(r, unit, element))
    }

    /// The hub as a dict (kg, N/m, N·s/m; the hub's own masses).
    #[getter]
    fn hub<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        hub_dict(py, &self.inner.hub())
    }
    /// Number of blades.
    #[getter]
    fn blades(&self) -> usize {
        self.inner.blades()
    }
    /// Blade modes per blade.
    #[getter]
    fn blade_modes(&self) -> usize {
        self.inner.blade_modes()
    }
    /// Hub masses with the blades' mass added (kg).
    #[getter]
    fn hub_masses(&self) -> (f64, f64) {
        self.inner.hub_masses()
    }
    /// Uncoupled hub frequencies √(k/M) with the blades' mass (rad/s).
    #[getter]
    fn hub_frequencies(&self) -> (f64, f64) {
        self.inner.hub_frequencies()
    }
    /// `(collective_deg, coning_deg)` of every solve.
    #[getter]
    fn operating(&self) -> (f64, f64) {
        self.inner.operating()
    }
    /// The rotor (one blade on its retention).
    #[getter]
    fn rotor(&self) -> Rotor {
        Rotor { inner: self.inner.rotor().clone() }
    }

    /// A `[hub]` TOML table read into a dict (errors name the key and line).
    #[staticmethod]
    fn hub_from_toml<'py>(py: Python<'py>, text: &str) -> PyResult<Bound<'py, PyDict>> {
        hub_dict(py, &Hub::from_toml(text)?)
    }
}

/// The lag damper rate :meth:`GroundResonance.required_lag_damping`
/// finds: ``value`` in the parameter's own units (``unit``; ``c_xi``: N·s/m), its
/// equivalent rate on the lag angle ``angular_rate`` (N·m·s/rad), and the
/// least damping ratio over the speed range at that value (``worst_*``)
/// and with the parameter at 0 (``undamped_worst``). ``float(x)`` is
/// ``x.value``.
///
/// ``parameter`` is the damper parameter's name; ``worst_damping_ratio``,
/// ``worst_rpm`` (rpm) and ``worst_label`` the least damped mode at
/// ``value``; ``margin`` the damping ratio asked for; ``evaluations`` the
/// number of speed solves spent; ``element`` the damper the parameter
/// belongs to, in words, and ``unit`` the unit of ``value``.
#[pyclass(frozen, eq, skip_from_py_object, module = "rotormodes._core")]
#[derive(Clone, PartialEq)]
pub struct LagDamping {
    /// The damper parameter's name.
    #[pyo3(get)]
    parameter: String,
    /// The parameter's value found (its own unit, ``unit``).
    #[pyo3(get)]
    value: f64,
    /// The equivalent rate on the lag angle (N·m·s/rad).
    #[pyo3(get)]
    angular_rate: f64,
    /// The least damping ratio over the speed range at ``value``.
    #[pyo3(get)]
    worst_damping_ratio: f64,
    /// Where it is least (rpm).
    #[pyo3(get)]
    worst_rpm: f64,
    /// The least damped mode's label.
    #[pyo3(get)]
    worst_label: String,
    /// The damping ratio asked for.
    #[pyo3(get)]
    margin: f64,
    /// The least damping ratio with the parameter at 0.
    #[pyo3(get)]
    undamped_worst: f64,
    /// The speed solves spent.
    #[pyo3(get)]
    evaluations: usize,
    /// The unit of ``value``.
    #[pyo3(get)]
    unit: String,
    /// The damper the parameter belongs to, in words.
    #[pyo3(get)]
    element: String,
}

impl LagDamping {
    pub(crate) fn of(r: crate::ground_resonance::LagDamping, unit: String, element: String) -> LagDamping {
        LagDamping {
            parameter: r.parameter,
            value: r.value,
            angular_rate: r.angular_rate,
            worst_damping_ratio: r.worst_damping_ratio,
            worst_rpm: r.worst_rpm,
            worst_label: r.worst_label,
            margin: r.margin,
            undamped_worst: r.undamped_worst,
            evaluations: r.evaluations,
            unit,
            element,
        }
    }
}

/// The fields of a `LagDamping` after `parameter`, in the constructor's order.
type LagFields = (f64, f64, f64, f64, String, f64, f64, usize, String, String);

#[pymethods]
impl LagDamping {
    #[new]
    #[pyo3(signature = (parameter, value, angular_rate, worst_damping_ratio, worst_rpm, worst_label, margin, undamped_worst, evaluations, unit=String::new(), element=String::new()))]
    #[pyo3(
        text_signature = "(parameter, value, angular_rate, worst_damping_ratio, worst_rpm, worst_label, margin, undamped_worst, evaluations, unit='', element='')"
    )]
    #[allow(clippy::too_many_arguments)]
    fn new(
        parameter: String,
        value: f64,
        angular_rate: f64,
        worst_damping_ratio: f64,
        worst_rpm: f64,
        worst_label: String,
        margin: f64,
        undamped_worst: f64,
        evaluations: usize,
        unit: String,
        element: String,
    ) -> LagDamping {
        #[rustfmt::skip]
        let d = LagDamping { parameter, value, angular_rate, worst_damping_ratio, worst_rpm, worst_label, margin, undamped_worst, evaluations, unit, element };
        d
    }
    fn __float__(&self) -> f64 {
        self.value
    }
    /// Pickling: the fields, in the constructor's order.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let d = slf.get().clone();
        let rest: LagFields = (
            d.value,
            d.angular_rate,
            d.worst_damping_ratio,
            d.worst_rpm,
            d.worst_label,
            d.margin,
            d.undamped_worst,
            d.evaluations,
            d.unit,
            d.element,
        );
        let args = PyTuple::new(slf.py(), [d.parameter.into_pyobject(slf.py())?.into_any()])?;
        let args = args.add(rest.into_pyobject(slf.py())?)?.cast_into::<PyTuple>()?;
        Ok((slf.get_type().into_any(), args))
    }
    fn __repr__(slf: &Bound<'_, Self>) -> PyResult<String> {
        let fields = ["parameter", "value", "angular_rate", "worst_damping_ratio", "worst_rpm", "worst_label"];
        let more = ["margin", "undamped_worst", "evaluations", "unit", "element"];
        repr_of(slf.as_any(), "LagDamping", &[&fields[..], &more[..]].concat())
    }
}
