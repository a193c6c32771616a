//! `Rotor`: solves, analyses and batches; results cross as data.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::blade::Blade;
use super::convert::{dict_params, maybe_num, mode_counts, num, operating_on, type_err};
use super::modes::Modes;
use super::pycall::{call, kwargs};
use super::retention::Retention;
use crate::rotor::Rotor as CoreRotor;
use crate::Method;

/// A blade on its root retention system (clamped when `retention` is None).
///
/// Args:
///     blade: the `Blade`.
///     retention: the root `Retention`; None clamps the root.
///
/// Rotor speeds are in rpm, angles in degrees (`collective_deg`,
/// `coning_deg`). Every solve and analysis takes the rotor's stored
/// operating point (`with_operating`, an input file's `[operating]`, a
/// BModes deck's pitch and precone) for each of `rpm` (where optional),
/// `collective_deg` and `coning_deg` not given, else 0; `method` is "lagrange" (default),
/// "descriptor" or "pseudo" (docs/theory.md §4); `threads=None` uses all
/// cores.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Rotor {
    pub(crate) inner: CoreRotor,
}

#[pymethods]
impl Rotor {
    #[new]
    #[pyo3(signature = (blade, retention=None))]
    fn new(blade: &Bound<'_, PyAny>, retention: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        Rotor::new_of(blade, retention)
    }

    /// Modes at `rpm` (≥ 0), collective and coning in degrees. `method` is
    /// "lagrange" (null-space, default), "descriptor" (paper Eq. 3 pencil,
    /// QZ) or "pseudo" (paper Eqs. 4-7; no infinite stiffness).
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point). `check=True` also
    /// computes the backward error (`Modes.residual`) and raises
    /// `SolverError` above the tolerance.
    #[pyo3(signature = (rpm, collective_deg=None, coning_deg=None, method="lagrange", check=false))]
    fn modes(
        &self,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
        check: bool,
    ) -> PyResult<Modes> {
        self.modes_of(rpm.py(), rpm, (collective_deg, coning_deg), method, check)
    }

    /// Equivalent hinge offsets and root spring rates at `rpm` (> 0) from
    /// the rotating first flap and lag frequencies, the uniform-blade
    /// relations the industry quotes them with (docs/theory.md, "Equivalent
    /// hinges"): a dict of `rpm`, `flap_per_rev`, `lag_per_rev`,
    /// `flap_offset`, `lag_offset` (m from the rotor axis), `flap_spring`,
    /// `lag_spring` (N·m/rad, a hinge on the rotor axis) and `inertia` (the
    /// blade's `∫ m r² dr`, kg·m²). `collective_deg`, `coning_deg` default to
    /// the stored operating point; `method` is the solve's, as in `modes`.
    #[pyo3(signature = (rpm, collective_deg=None, coning_deg=None, method="lagrange"))]
    fn equivalent_hinges<'py>(
        &self,
        rpm: &Bound<'py, PyAny>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.equivalent_hinges_of(rpm.py(), rpm, (collective_deg, coning_deg), method)
    }

    /// The same blade (sharing its modal matrices) on another retention.
    fn with_retention(&self, retention: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        let r =
            retention.cast::<Retention>().map_err(|_| type_err("retention", "a rotormodes.Retention", retention))?;
        let r = r.borrow().inner.clone();
        r.check_blade(self.inner.blade())?;
        Ok(Rotor { inner: self.inner.with_retention(r) })
    }

    /// Every design parameter by name with its value, as a dict: the
    /// retention's (`Retention.params`) and the blade's
    /// (`blade.ei_lag_scale`, …, `blade.point_masses[k].mass`;
    /// docs/theory.md §8, "Table scales"), the names `sweep`, `batch`,
    /// `sensitivities` and `solve_for` take.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        super::convert::by_name(py, self.inner.param_names(), |n| self.inner.param(n))
    }

    /// The SI unit of each design parameter, by name (as `params`): `"1"`
    /// for a table's scale, `"kg"` for a point mass.
    #[getter]
    fn param_units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        super::convert::by_name(py, self.inner.param_names(), |n| self.inner.param_unit(n))
    }

    /// A copy with design parameters changed by name, `**params`: the
    /// retention's as in `Retention.with_params` (SI units, deg for `_deg`) and the
    /// blade's (`blade.ei_lag_scale`, …, `blade.point_masses[k].mass`, its
    /// basis rebuilt from the scaled tables; docs/theory.md §8, "Table
    /// scales"), e.g. `rotor.with_params(**{"blade.mass_scale": 1.1})`.
    #[pyo3(signature = (**params))]
    fn with_params(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Rotor> {
        let changes = dict_params(params)?;
        let refs: Vec<(&str, f64)> = changes.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        Ok(Rotor { inner: self.inner.with_params(&refs)? })
    }

    /// Campbell diagram: ``n_modes`` modes tracked over ``rpm`` (array) by
    /// mass-weighted MAC, the step refined locally at veerings. The curves are
    /// the lowest modes at ``operating_rpm`` (default: the rotor's operating
    /// speed when it has one, else the highest speed), kept over the whole
    /// range even where they are real roots (frequency 0: a rigid mode at rest,
    /// an overdamped mode, a divergence). Warns once for the curves whose name changes.
    ///
    /// ``rpm`` in rpm; ``collective_deg``, ``coning_deg`` collective pitch and
    /// coning (deg; default the rotor's stored operating point, else 0);
    /// ``method`` as in :meth:`Rotor.modes`;
    /// ``threads=None`` uses all cores. Returns a :class:`Campbell`.
    #[pyo3(signature = (rpm, n_modes=None, collective_deg=None, coning_deg=None, method="lagrange", threads=None, operating_rpm=None))]
    #[pyo3(
        text_signature = "($self, rpm, n_modes=8, collective_deg=None, coning_deg=None, method='lagrange', threads=None, operating_rpm=None)"
    )]
    #[allow(clippy::too_many_arguments)]
    fn campbell<'py>(
        slf: &Bound<'py, Self>,
        rpm: &Bound<'py, PyAny>,
        n_modes: Option<&Bound<'py, PyAny>>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
        threads: Option<usize>,
        operating_rpm: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, super::tracked::Campbell>> {
        super::results::campbell(slf, rpm, n_modes, collective_deg, coning_deg, method, threads, operating_rpm)
    }

    /// Sweep over a named parameter (any retention parameter; a table's
    /// scale such as ``flexbeam.ei_lag_scale`` or ``blade.mass_scale``;
    /// ``blade.point_masses[k].mass``; ``rpm``, ``collective_deg``,
    /// ``coning_deg``), optionally on a grid with a second
    /// one; modes tracked like the Campbell diagram (the curves are the lowest
    /// modes at the first value). Returns a :class:`Sweep`.
    ///
    /// ``values`` (and ``values2`` of ``parameter2``) in the parameter's SI unit
    /// (deg for ``_deg``, rpm for ``rpm``); ``rpm``: the rotor speed where
    /// ``rpm`` is not swept (default the rotor's operating speed, else 0);
    /// ``n_modes`` curves; ``collective_deg``, ``coning_deg`` (deg; default the
    /// rotor's stored operating point, else 0);
    /// ``method`` as in :meth:`Rotor.modes`.
    #[pyo3(signature = (parameter, values, rpm=None, n_modes=None, parameter2=None, values2=None, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[pyo3(
        text_signature = "($self, parameter, values, rpm=None, n_modes=8, parameter2=None, values2=None, collective_deg=None, coning_deg=None, method='lagrange')"
    )]
    #[allow(clippy::too_many_arguments)]
    fn sweep<'py>(
        &self,
        py: Python<'py>,
        parameter: &str,
        values: &Bound<'py, PyAny>,
        rpm: Option<&Bound<'py, PyAny>>,
        n_modes: Option<&Bound<'py, PyAny>>,
        parameter2: Option<&str>,
        values2: Option<&Bound<'py, PyAny>>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, super::tracked::Sweep>> {
        let args = (parameter, values, rpm, n_modes, parameter2, values2);
        super::results::sweep(py, &self.inner, args, collective_deg, coning_deg, method)
    }

    /// Design sensitivities of every mode at ``rpm`` with respect to
    /// ``parameters``: any name of ``Retention.params`` (``k_xi``,
    /// ``pitch_link.delta3_deg``, ``hinge.at``, …), ``"rpm"``,
    /// ``"collective_deg"`` or ``"coning_deg"``. Analytic from one solve
    /// (docs/theory.md §8; by central differences of the solve, with a
    /// warning, when a flexbeam has mass), at ``collective_deg`` and ``coning_deg`` (deg;
    /// None: the rotor's stored operating point, else 0),
    /// with constraints by ``method`` (``"lagrange"``, ``"pseudo"``; as
    /// ``Rotor.modes``). An unknown name raises ``InputError``. Warns for
    /// masked entries. Returns a :class:`Sensitivities`.
    #[pyo3(signature = (rpm, parameters, collective_deg=None, coning_deg=None, method="lagrange"))]
    fn sensitivities<'py>(
        slf: &Bound<'py, Self>,
        rpm: &Bound<'py, PyAny>,
        parameters: &Bound<'py, PyAny>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        super::sensitivity::sensitivities(slf.py(), slf.as_any(), rpm, parameters, collective_deg, coning_deg, method)
    }

    /// The value of ``parameter`` (a retention parameter name, ``rpm``,
    /// ``collective_deg`` or ``coning_deg``) in ``bounds = (lo, hi)`` at which
    /// the mode named ``mode`` meets exactly one target: ``damping_ratio``,
    /// ``frequency`` (rad/s) or ``per_rev``. Newton's method on the analytic
    /// derivative (``Rotor.sensitivities``), bracketed by the bounds (a step
    /// leaving the bracket bisects). Raises ``InputError`` when the target is
    /// not between the values at the bounds. Returns a :class:`Solved`.
    #[pyo3(signature = (parameter, mode=None, damping_ratio=None, frequency=None, per_rev=None, *, rpm, bounds, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[pyo3(
        text_signature = "($self, parameter, mode='lag 1', damping_ratio=None, frequency=None, per_rev=None, *, rpm, bounds, collective_deg=None, coning_deg=None, method='lagrange')"
    )]
    #[allow(clippy::too_many_arguments)]
    fn solve_for<'py>(
        slf: &Bound<'py, Self>,
        parameter: &Bound<'py, PyAny>,
        mode: Option<&Bound<'py, PyAny>>,
        damping_ratio: Option<f64>,
        frequency: Option<f64>,
        per_rev: Option<f64>,
        rpm: &Bound<'py, PyAny>,
        bounds: &Bound<'py, PyAny>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        let lag1 = pyo3::types::PyString::new(py, "lag 1").into_any();
        let targets = (damping_ratio, frequency, per_rev);
        let (rotor, mode) = (slf.as_any(), mode.unwrap_or(&lag1));
        super::sensitivity::solve_for(
            py,
            rotor,
            parameter,
            mode,
            rpm,
            bounds,
            targets,
            collective_deg,
            coning_deg,
            method,
        )
    }

    /// Hover modes at ``rpm`` (> 0) and collective ``collective_deg`` (the
    /// root pitch at zero flap, degrees) with ``aerodynamics`` (an
    /// :class:`Aerodynamics`); ``precone_deg`` cones the root body (default:
    /// the rotor's stored coning, else 0). The steady
    /// state is in ``.equilibrium``; the modes (``.frequency`` ``|λ|``,
    /// ``.damping_ratio``, ``.kind``, ``.eigenvalues``, ``.stable``) are those
    /// of the equations linearized about it, inflow frozen (docs/theory.md §9).
    /// ``steady_lag=False`` linearizes as if the steady lag deflection were
    /// zero (the same equilibrium), to measure what the lag lean is worth.
    #[pyo3(signature = (rpm, collective_deg, aerodynamics, precone_deg=None, steady_lag=true))]
    fn hover(
        slf: &Bound<'_, Self>,
        rpm: &Bound<'_, PyAny>,
        collective_deg: &Bound<'_, PyAny>,
        aerodynamics: &Bound<'_, PyAny>,
        precone_deg: Option<f64>,
        steady_lag: bool,
    ) -> PyResult<super::hover::Hover> {
        let precone = slf.get().precone(precone_deg);
        super::hover::hover_modes(slf.py(), slf.as_any(), rpm, collective_deg, aerodynamics, precone, steady_lag)
    }

    /// Hover modes over the collectives ``collective_deg`` (degrees) at
    /// ``rpm`` with ``aerodynamics`` (and ``precone_deg``, as :meth:`hover`):
    /// ``.collective_deg``, ``.frequency`` and ``.damping_ratio``
    /// (n_collective x n_modes, the lowest ``n_modes`` modes of the first
    /// point followed by shape), ``.kind``; ``.plot()`` draws the lag damping
    /// with the stability boundary.
    #[pyo3(signature = (rpm, collective_deg, aerodynamics, n_modes=6, precone_deg=None))]
    fn hover_stability(
        slf: &Bound<'_, Self>,
        rpm: &Bound<'_, PyAny>,
        collective_deg: &Bound<'_, PyAny>,
        aerodynamics: &Bound<'_, PyAny>,
        n_modes: usize,
        precone_deg: Option<f64>,
    ) -> PyResult<super::hover::HoverSweep> {
        let (py, precone) = (slf.py(), slf.get().precone(precone_deg));
        let swept = "collective_deg";
        super::hover::hover_sweep(py, slf.as_any(), swept, collective_deg, rpm, aerodynamics, n_modes, precone)
    }

    /// Hover modes over the rotor speeds ``rpm`` at ``collective_deg`` with
    /// ``aerodynamics``: as :meth:`hover_stability` (``n_modes`` curves,
    /// ``precone_deg``) with ``.rpm`` the swept values.
    #[pyo3(signature = (rpm, collective_deg, aerodynamics, n_modes=6, precone_deg=None))]
    fn hover_campbell(
        slf: &Bound<'_, Self>,
        rpm: &Bound<'_, PyAny>,
        collective_deg: &Bound<'_, PyAny>,
        aerodynamics: &Bound<'_, PyAny>,
        n_modes: usize,
        precone_deg: Option<f64>,
    ) -> PyResult<super::hover::HoverSweep> {
        let (py, precone) = (slf.py(), slf.get().precone(precone_deg));
        super::hover::hover_sweep(py, slf.as_any(), "rpm", rpm, collective_deg, aerodynamics, n_modes, precone)
    }

    /// First derivatives of every hover mode (the order of :meth:`hover` at
    /// ``rpm``, ``collective_deg``, ``precone_deg`` with ``aerodynamics``)
    /// with respect to ``parameters``: retention parameter
    /// names, ``rpm``, ``collective_deg``, ``precone_deg``, ``chord`` (a
    /// constant chord), ``lift_slope``, ``drag_coefficient``,
    /// ``air_density``. The retention rows are differentiated analytically,
    /// the steady state and the aerodynamic terms by central differences of
    /// their assembly (docs/theory.md §9). Returns a :class:`Sensitivities`.
    #[pyo3(signature = (rpm, collective_deg, aerodynamics, parameters, precone_deg=None))]
    fn hover_sensitivities<'py>(
        slf: &Bound<'py, Self>,
        rpm: &Bound<'py, PyAny>,
        collective_deg: &Bound<'py, PyAny>,
        aerodynamics: &Bound<'py, PyAny>,
        parameters: &Bound<'py, PyAny>,
        precone_deg: Option<f64>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let (py, precone) = (slf.py(), slf.get().precone(precone_deg));
        let (rotor, air) = (slf.as_any(), aerodynamics);
        super::hover::hover_sensitivities(py, rotor, rpm, collective_deg, air, parameters, precone)
    }

    /// The design explorer in a notebook: sliders for every design parameter
    /// and the Campbell diagram, damping, mode table, achieved δ3/α2,
    /// divergence speed and (with ``hub``: a hub dict or a TOML file's path)
    /// the ground-resonance margin of ``blades`` blades, updated on every
    /// change (docs/explore.md). ``kw``: the other keywords of
    /// :class:`rotormodes.explore.Explorer` (``rpm_max``, ``n_speeds``,
    /// ``n_modes``). Returns the Panel layout (shown by Jupyter).
    #[pyo3(signature = (hub=None, blades=None, **kw))]
    fn explore<'py>(
        slf: &Bound<'py, Self>,
        hub: Option<&Bound<'py, PyAny>>,
        blades: Option<&Bound<'py, PyAny>>,
        kw: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        call(slf.py(), "explore_page", "notebook", (slf, hub, blades), kw)
    }

    /// A rotor from a BModes deck: the blade (:meth:`Blade.from_bmodes`), the
    /// root connection (``hub_conn`` 1: clamped; 4: pinned, i.e. flap and lag
    /// hinges at the attachment with the pitch held) and the operating point:
    /// ``rot_rpm × rpm_mult`` (rpm), ``precone`` as the coning angle and
    /// ``bl_thp`` as the collective pitch (deg). ``path``, ``modes``,
    /// ``basis`` and ``ignore`` as for :meth:`Blade.from_bmodes`.
    #[staticmethod]
    #[pyo3(signature = (path, modes=None, basis=None, ignore=None), text_signature = "(path, modes=None, basis=None, ignore=())")]
    fn from_bmodes<'py>(
        path: &Bound<'py, PyAny>,
        modes: Option<&Bound<'py, PyAny>>,
        basis: Option<&Bound<'py, PyAny>>,
        ignore: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = path.py();
        call(py, "formats.bmodes", "rotor_from_bmodes", (path,), Some(&kwargs!(py, modes, basis, ignore)))
    }

    /// Batched solve of many variants in one call, in parallel with the GIL
    /// released: `params` maps parameter names (retention parameters, or
    /// `collective_deg`, `coning_deg`) to arrays of equal length; `rpm` is a
    /// number or an array of that length. Returns a dict with `frequency`
    /// and `damping_ratio` (variants × `n_modes`, NaN-padded), plus `modes`
    /// (a list of `Modes`) when `vectors=True`. `threads=None` uses all cores.
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point);
    /// `method` as in `modes`.
    #[pyo3(signature = (rpm, params=None, n_modes=None, vectors=false, collective_deg=None, coning_deg=None, method="lagrange", threads=None))]
    #[allow(clippy::too_many_arguments)]
    fn batch<'py>(
        &self,
        rpm: &Bound<'py, PyAny>,
        params: Option<&Bound<'py, PyDict>>,
        n_modes: Option<&Bound<'py, PyAny>>,
        vectors: bool,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.batch_of(rpm.py(), rpm, params, n_modes, vectors, (collective_deg, coning_deg), method, threads)
    }

    /// Divergence speed (rpm) of many variants in parallel (NaN where none,
    /// 0 where statically unstable at any speed); `params` as for `batch`.
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point); `threads=None`
    /// uses all cores.
    #[pyo3(signature = (params, collective_deg=None, coning_deg=None, threads=None))]
    fn batch_divergence<'py>(
        &self,
        params: &Bound<'py, PyDict>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        self.batch_divergence_of(params.py(), params, (collective_deg, coning_deg), threads)
    }

    /// Effective δ3 as a fraction of its kinematic value in the first flap
    /// mode (paper Eq. 12a); None without a pitch link or with δ3 = 0. At
    /// `rpm`; `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point); `method` as
    /// in `modes`.
    #[pyo3(signature = (rpm, collective_deg=None, coning_deg=None, method="lagrange"))]
    fn effective_delta3_ratio(
        &self,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
    ) -> PyResult<Option<f64>> {
        self.coupling(crate::analysis::effective_delta3, rpm, (collective_deg, coning_deg), method)
    }

    /// Effective α2 as a fraction of its kinematic value in the first lag
    /// mode (paper Eq. 12b); None without a lag snubber. At `rpm`;
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point); `method` as in `modes`.
    #[pyo3(signature = (rpm, collective_deg=None, coning_deg=None, method="lagrange"))]
    fn effective_alpha2_ratio(
        &self,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
    ) -> PyResult<Option<f64>> {
        self.coupling(crate::analysis::effective_alpha2, rpm, (collective_deg, coning_deg), method)
    }

    /// The abscissa of paper Figs. 7-8 from the finite root stiffness:
    /// `{"delta3": |K_φβ|/K_φφ, "alpha2": |K_φξ|/K_φφ}` at `rpm`.
    #[pyo3(signature = (rpm=None))]
    fn restraint_ratios<'py>(&self, py: Python<'py>, rpm: Option<&Bound<'py, PyAny>>) -> PyResult<Bound<'py, PyDict>> {
        let op = operating_on(&self.inner, maybe_num("rpm", rpm)?, None, None)?;
        let (delta3, alpha2) = crate::analysis::restraint_ratios(&self.inner, &op)?;
        let d = PyDict::new(py);
        d.set_item("delta3", delta3)?;
        d.set_item("alpha2", alpha2)?;
        Ok(d)
    }

    /// The retention's finite root stiffness at `rpm` (5×5 over v0, ξ, w0, β, φ0).
    #[pyo3(signature = (rpm=None))]
    fn root_stiffness<'py>(
        &self,
        py: Python<'py>,
        rpm: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let op = operating_on(&self.inner, maybe_num("rpm", rpm)?, None, None)?;
        let k = crate::analysis::root_stiffness(&self.inner, &op)?;
        Ok(Array2::from_shape_fn((5, 5), |(i, j)| k[i][j]).into_pyarray(py))
    }

    /// First lag mode's frequency and damping ratio over the rigid-blade
    /// single-DOF values (paper Eq. 13, Fig. 9): `(ω/ω_sdof, ζ/ζ_sdof)`,
    /// the SDOF with or without the lag snubber's stiffness
    /// (`include_snubber`), at `rpm`; `method` as in `modes`.
    #[pyo3(signature = (rpm, include_snubber=true, method="lagrange"))]
    fn lag_sdof_ratio(&self, rpm: &Bound<'_, PyAny>, include_snubber: bool, method: &str) -> PyResult<(f64, f64)> {
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), None, None)?;
        Ok(crate::analysis::lag_sdof_ratio(&self.inner, &op, include_snubber, Method::parse(method)?)?)
    }

    /// Centrifugal divergence speed (rpm), found directly as the smallest
    /// positive Ω² where the stiffness turns singular; 0.0 if statically
    /// unstable at any speed, None if it never diverges.
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point).
    #[pyo3(signature = (collective_deg=None, coning_deg=None))]
    fn divergence_rpm(
        &self,
        py: Python<'_>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Option<f64>> {
        let op = operating_on(&self.inner, None, collective_deg, coning_deg)?;
        let rotor = &self.inner;
        Ok(py.detach(|| crate::analysis::divergence(rotor, op.collective(), op.coning()))?.rpm)
    }

    /// Divergence details: dict with `rpm`, `neutral` (directions with no
    /// stiffness at any speed), `searched_to_rpm` (rpm; where the search
    /// stopped without a divergence because a flexbeam would act as a
    /// string beyond it, else None) and `rigid_rpm` (paper Eq. 15 for this root).
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point).
    #[pyo3(signature = (collective_deg=None, coning_deg=None))]
    fn divergence<'py>(
        &self,
        py: Python<'py>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.divergence_of(py, collective_deg, coning_deg)
    }

    /// Paper Eq. 15: the rigid-blade two-DOF divergence speed (rpm) of this
    /// root's k_y and k_ξ (a flexstrap's k11, k22, iterated); None if none.
    fn rigid_divergence_rpm(&self) -> PyResult<Option<f64>> {
        Ok(crate::analysis::rigid_divergence_rpm(&self.inner)?)
    }

    /// Reads a rotor from TOML text (see docs/input-format.md); errors name
    /// the key path and line.
    #[staticmethod]
    fn from_toml(py: Python<'_>, text: &str) -> PyResult<Rotor> {
        let inner = CoreRotor::from_toml(text)?;
        super::warn_implausible(py, inner.implausible())?;
        Ok(Rotor { inner })
    }

    /// `from_toml` without plausibility warnings (unpickling: the rotor was
    /// checked where it was made).
    #[staticmethod]
    fn _from_toml(text: &str) -> PyResult<Rotor> {
        Ok(Rotor { inner: CoreRotor::from_toml(text)? })
    }

    /// The rotor as TOML text (section table, every retention part, the
    /// default operating point); `Rotor.from_toml(r.to_toml())` rebuilds it.
    fn to_toml(&self) -> PyResult<String> {
        Ok(self.inner.to_toml()?)
    }

    /// Pickling: the rotor travels as its exact TOML; the blade's modal
    /// matrices are rebuilt at the first solve on the other side (so scatter
    /// a rotor once per worker, not per task).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((py.import("rotormodes._core")?.getattr("Rotor")?.getattr("_from_toml")?, (self.inner.to_toml()?,)))
    }

    /// The same rotor with an operating point: `rpm` ≥ 0 (rpm),
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg, default 0); it is what
    /// `rotormodes.save` writes as the input file's `[operating]` and the
    /// CLI uses where no `--rpm` is given.
    #[pyo3(signature = (rpm, collective_deg=None, coning_deg=None))]
    fn with_operating(
        &self,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Rotor> {
        self.with_operating_of(rpm, collective_deg, coning_deg)
    }

    /// Whether the rotor has an operating point (from an input file's
    /// `[operating]` or `with_operating`).
    #[getter]
    fn has_operating(&self) -> bool {
        self.inner.operating().is_some()
    }

    /// The default operating point (from an input file): dict with `rpm`,
    /// `collective_deg`, `coning_deg` (zeros when none was set).
    #[getter]
    fn operating<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.operating_of(py)
    }

    /// Convergence study (paper Fig. 4): the lowest `n_modes` frequencies
    /// (rad/s) with each basis in `modes` (a list of (lag, flap, torsion)),
    /// as an array (basis × mode), at `rpm`; `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point);
    /// `method` as in `modes`.
    #[pyo3(signature = (modes, rpm, n_modes=None, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[allow(clippy::too_many_arguments)]
    fn convergence<'py>(
        &self,
        modes: &Bound<'py, PyAny>,
        rpm: &Bound<'py, PyAny>,
        n_modes: Option<&Bound<'py, PyAny>>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.convergence_of(rpm.py(), (modes, rpm, n_modes), (collective_deg, coning_deg), method)
    }

    /// The same rotor with another number of cantilever modes per family.
    fn with_modes(&self, modes: &Bound<'_, PyAny>) -> PyResult<Rotor> {
        Ok(Rotor { inner: self.inner.with_modes(mode_counts(modes)?)? })
    }

    /// The blade.
    #[getter]
    fn blade(&self) -> Blade {
        Blade { inner: self.inner.blade().clone() }
    }
    /// The retention (a copy).
    #[getter]
    fn retention(&self) -> Retention {
        Retention { inner: self.inner.retention().clone() }
    }
    /// How many times this blade's modal matrices were computed.
    #[getter]
    fn matrix_builds(&self) -> usize {
        self.inner.matrix_builds()
    }
    fn __repr__(&self) -> String {
        let names: Vec<String> = self.inner.retention().parts().iter().map(|p| p.name.clone()).collect();
        format!("Rotor(radius={}, retention=[{}])", self.inner.blade().radius(), names.join(", "))
    }
}
