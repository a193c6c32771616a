//! `Rotor`: solves, analyses and batches; results cross as data.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::blade::Blade;
use super::convert::{array, count, dict_params, maybe_num, mode_counts, num, operating, operating_on, type_err, vec1};
use super::modes::Modes;
use super::retention::Retention;
use super::InputError;
use crate::blade::ModeCounts;
use crate::error::Error;
use crate::retention::Retention as CoreRetention;
use crate::rotor::{Operating, Rotor as CoreRotor};
use crate::Method;

pub(crate) fn designs_arg(
    rotor: &CoreRotor,
    rpm: &Bound<'_, PyAny>,
    params: Option<&Bound<'_, PyDict>>,
    collective_deg: Option<&Bound<'_, PyAny>>,
    coning_deg: Option<&Bound<'_, PyAny>>,
) -> PyResult<(crate::batch::Designs, Operating)> {
    let mut names = vec![];
    let mut cols: Vec<Vec<f64>> = vec![];
    let mut op = operating_on(rotor, None, collective_deg, coning_deg)?;
    // A number (a 0-d array included), not a 1-element array.
    let ndim = rpm.getattr("ndim").ok().and_then(|d| d.extract::<usize>().ok()).unwrap_or(0);
    if ndim == 0 && rpm.extract::<f64>().is_ok() && !rpm.is_instance_of::<pyo3::types::PyBool>() {
        op.rpm = num("rpm", rpm)?;
    } else {
        names.push("rpm".to_string());
        cols.push(array("rpm", rpm)?);
    }
    if let Some(d) = params {
        for (k, v) in d.iter() {
            let k: String = k.extract()?;
            cols.push(array(&k, &v)?);
            names.push(k);
        }
    }
    let n = cols.iter().map(|c| c.len()).max().unwrap_or(1);
    for (name, c) in names.iter().zip(&cols) {
        if c.len() != n {
            return Err(Error::LengthMismatch { field: name.clone(), got: c.len(), expected: n }.into());
        }
    }
    let values = (0..n).map(|i| cols.iter().map(|c| c[i]).collect()).collect();
    Ok((crate::batch::Designs { names, values }, op))
}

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
        let blade = blade.cast::<Blade>().map_err(|_| type_err("blade", "a rotormodes.Blade", blade))?;
        let ret = match retention {
            None => CoreRetention::clamped(),
            Some(r) if r.is_none() => CoreRetention::clamped(),
            Some(r) => r
                .cast::<Retention>()
                .map_err(|_| type_err("retention", "a rotormodes.Retention", r))?
                .borrow()
                .inner
                .clone(),
        };
        ret.check_blade(&blade.get().inner)?;
        Ok(Rotor { inner: CoreRotor::new(blade.get().inner.clone(), ret) })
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
        py: Python<'_>,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
        check: bool,
    ) -> PyResult<Modes> {
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
        let method = Method::parse(method)?;
        let rotor = &self.inner;
        op.check()?;
        super::warn_speed(py, rotor, [op.rpm])?;
        if check {
            return Ok(Modes { inner: py.detach(|| rotor.modes_checked(&op, method))? });
        }
        let modes = py.detach(|| rotor.modes(&op, method))?;
        Ok(Modes { inner: modes })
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
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
        let method = Method::parse(method)?;
        let rotor = &self.inner;
        op.check()?;
        super::warn_speed(py, rotor, [op.rpm])?;
        let h = py.detach(|| rotor.equivalent_hinges(&op, method))?;
        let d = PyDict::new(py);
        d.set_item("rpm", h.rpm)?;
        d.set_item("flap_per_rev", h.flap_per_rev)?;
        d.set_item("lag_per_rev", h.lag_per_rev)?;
        d.set_item("flap_offset", h.flap_offset)?;
        d.set_item("lag_offset", h.lag_offset)?;
        d.set_item("flap_spring", h.flap_spring)?;
        d.set_item("lag_spring", h.lag_spring)?;
        d.set_item("inertia", h.inertia)?;
        Ok(d)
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

    /// Campbell diagram data (wrapped by `rotormodes.Campbell` in
    /// `Rotor.campbell`): `n_modes` modes tracked over `rpm`, the curves and
    /// their names taken at `operating_rpm` (the rotor's operating speed
    /// when None and positive, else the highest speed).
    #[pyo3(signature = (rpm, n_modes=None, collective_deg=None, coning_deg=None, method="lagrange", threads=None, operating_rpm=None))]
    #[allow(clippy::too_many_arguments)]
    fn _campbell<'py>(
        &self,
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        n_modes: Option<&Bound<'py, PyAny>>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
        threads: Option<usize>,
        operating_rpm: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let rpms = array("rpm", rpm)?;
        let reference = maybe_num("operating_rpm", operating_rpm)?;
        let op = operating_on(&self.inner, reference, collective_deg, coning_deg)?;
        op.check()?;
        let method = Method::parse(method)?;
        let n_modes = count("n_modes", n_modes, 8)?;
        let rotor = &self.inner;
        let t = py.detach(|| {
            crate::batch::with_threads(threads, || crate::analysis::campbell(rotor, &rpms, n_modes, &op, method))
        })??;
        super::warn_speed(py, rotor, rpms.iter().copied())?;
        let kw = super::results::tracked(py, &t)?;
        kw.set_item("rpm", vec1(py, rpms))?;
        Ok(kw)
    }

    /// Sweep data (wrapped by `rotormodes.Sweep` in `Rotor.sweep`): modes
    /// tracked over a named parameter (any retention or blade design
    /// parameter, e.g. `flexbeam.ei_lag_scale`, `blade.mass_scale`, `rpm`,
    /// `collective_deg`, `coning_deg`), optionally on a grid with a second.
    #[pyo3(signature = (parameter, values, rpm=None, n_modes=None, parameter2=None, values2=None, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[allow(clippy::too_many_arguments)]
    fn _sweep<'py>(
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
    ) -> PyResult<Bound<'py, PyDict>> {
        let v1 = array("values", values)?;
        let op = operating_on(&self.inner, maybe_num("rpm", rpm)?, collective_deg, coning_deg)?;
        let rpm = op.rpm;
        let method = Method::parse(method)?;
        let v2 = match (parameter2, values2) {
            (Some(_), Some(v)) => Some(array("values2", v)?),
            (None, None) => None,
            _ => return Err(InputError::new_err("`parameter2` and `values2` go together")),
        };
        let n_modes = count("n_modes", n_modes, 8)?;
        let rotor = &self.inner;
        let t = py.detach(|| {
            let mut params: Vec<(&str, &[f64])> = vec![(parameter, v1.as_slice())];
            if let (Some(p2), Some(v2)) = (parameter2, v2.as_ref()) {
                params.push((p2, v2.as_slice()));
            }
            crate::analysis::sweep(rotor, &op, &params, n_modes, method)
        })?;
        let swept = |p: Option<&str>, v: Option<&Vec<f64>>| {
            if p == Some("rpm") {
                v.cloned().unwrap_or_default()
            } else {
                vec![]
            }
        };
        let speeds = [vec![rpm], swept(Some(parameter), Some(&v1)), swept(parameter2, v2.as_ref())].concat();
        super::warn_speed(py, rotor, speeds)?;
        let kw = super::results::tracked(py, &t)?;
        kw.set_item("parameter", parameter)?;
        kw.set_item("values", vec1(py, v1))?;
        kw.set_item("parameter2", parameter2)?;
        kw.set_item("values2", v2.map(|v| vec1(py, v)))?;
        kw.set_item("rpm_base", rpm)?;
        Ok(kw)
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
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        params: Option<&Bound<'py, PyDict>>,
        n_modes: Option<&Bound<'py, PyAny>>,
        vectors: bool,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (designs, op) = designs_arg(&self.inner, rpm, params, collective_deg, coning_deg)?;
        let method = Method::parse(method)?;
        let n_modes = count("n_modes", n_modes, 8)?;
        let rotor = &self.inner;
        let speeds = match designs.names.iter().position(|n| n == "rpm") {
            Some(k) => designs.values.iter().map(|v| v[k]).collect(),
            None => vec![op.rpm],
        };
        let r = py.detach(|| {
            crate::batch::with_threads(threads, || crate::batch::solve(rotor, &op, &designs, n_modes, vectors, method))
        })??;
        super::warn_speed(py, rotor, speeds)?;
        let n = designs.len();
        let out = PyDict::new(py);
        let grid = |v: &Vec<f64>| Array2::from_shape_fn((n, n_modes), |(i, j)| v[i * n_modes + j]).into_pyarray(py);
        out.set_item("frequency", grid(&r.frequency))?;
        out.set_item("damping_ratio", grid(&r.damping_ratio))?;
        if let Some(all) = r.modes {
            let list: Vec<Modes> = all.into_iter().map(|m| Modes { inner: m }).collect();
            out.set_item("modes", list)?;
        }
        Ok(out)
    }

    /// Divergence speed (rpm) of many variants in parallel (NaN where none,
    /// 0 where statically unstable at any speed); `params` as for `batch`.
    /// `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point); `threads=None`
    /// uses all cores.
    #[pyo3(signature = (params, collective_deg=None, coning_deg=None, threads=None))]
    fn batch_divergence<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyDict>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let zero = 0.0f64.into_pyobject(py)?.into_any();
        let (designs, op) = designs_arg(&self.inner, &zero, Some(params), collective_deg, coning_deg)?;
        let rotor = &self.inner;
        let r =
            py.detach(|| crate::batch::with_threads(threads, || crate::batch::divergence(rotor, &op, &designs)))??;
        Ok(vec1(py, r))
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
        self.coupling(crate::analysis::effective_delta3, rpm, collective_deg, coning_deg, method)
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
        self.coupling(crate::analysis::effective_alpha2, rpm, collective_deg, coning_deg, method)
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
        let op = operating_on(&self.inner, None, collective_deg, coning_deg)?;
        let d = crate::analysis::divergence(&self.inner, op.collective(), op.coning())?;
        let out = PyDict::new(py);
        out.set_item("rpm", d.rpm)?;
        out.set_item("neutral", d.neutral)?;
        out.set_item("searched_to_rpm", d.searched_to_rpm)?;
        out.set_item("rigid_rpm", crate::analysis::rigid_divergence_rpm(&self.inner)?)?;
        Ok(out)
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
        py: Python<'_>,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Rotor> {
        let op = operating(num("rpm", rpm)?, collective_deg, coning_deg)?;
        op.check()?;
        super::warn_speed(py, &self.inner, [op.rpm])?;
        Ok(Rotor { inner: self.inner.with_operating(op) })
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
        let o = self.inner.default_operating();
        let d = PyDict::new(py);
        d.set_item("rpm", o.rpm)?;
        d.set_item("collective_deg", o.collective_deg)?;
        d.set_item("coning_deg", o.coning_deg)?;
        Ok(d)
    }

    /// Convergence study (paper Fig. 4): the lowest `n_modes` frequencies
    /// (rad/s) with each basis in `modes` (a list of (lag, flap, torsion)),
    /// as an array (basis × mode), at `rpm`; `collective_deg`, `coning_deg`: collective pitch and coning (deg; default the stored operating point);
    /// `method` as in `modes`.
    #[pyo3(signature = (modes, rpm, n_modes=None, collective_deg=None, coning_deg=None, method="lagrange"))]
    #[allow(clippy::too_many_arguments)]
    fn convergence<'py>(
        &self,
        py: Python<'py>,
        modes: &Bound<'py, PyAny>,
        rpm: &Bound<'py, PyAny>,
        n_modes: Option<&Bound<'py, PyAny>>,
        collective_deg: Option<&Bound<'py, PyAny>>,
        coning_deg: Option<&Bound<'py, PyAny>>,
        method: &str,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let bases: Vec<ModeCounts> = modes
            .try_iter()
            .map_err(|_| type_err("modes", "a list of (lag, flap, torsion) tuples", modes))?
            .map(|m| mode_counts(&m?))
            .collect::<PyResult<_>>()?;
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
        let method = Method::parse(method)?;
        let rotor = &self.inner;
        let n_modes = count("n_modes", n_modes, 6)?;
        let f = py.detach(|| crate::analysis::convergence(rotor, &bases, &op, n_modes, method))?;
        Ok(Array2::from_shape_fn((f.len(), n_modes), |(i, j)| f[i][j]).into_pyarray(py))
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

type CouplingFn = fn(&CoreRotor, &Operating, Method) -> crate::error::Result<Option<crate::analysis::Coupling>>;

impl Rotor {
    /// An effective-coupling ratio (paper Eq. 12a or 12b) at the given point.
    fn coupling(
        &self,
        which: CouplingFn,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
        method: &str,
    ) -> PyResult<Option<f64>> {
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
        Ok(which(&self.inner, &op, Method::parse(method)?)?.map(|c| c.ratio))
    }
}
