//! The bodies of `Rotor`'s longer methods (solves, batches, studies): the
//! methods themselves, with their signatures and docstrings, are in
//! `rotor.rs`.

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::blade::Blade;
use super::convert::{array, count, mode_counts, num, operating, operating_on, type_err, vec1};
use super::modes::Modes;
use super::retention::Retention;
use super::rotor::Rotor;
use crate::blade::ModeCounts;
use crate::error::Error;
use crate::retention::Retention as CoreRetention;
use crate::rotor::{Operating, Rotor as CoreRotor};
use crate::Method;

type Arg<'a, 'py> = Option<&'a Bound<'py, PyAny>>;

/// The designs of `Rotor.batch` and `Rotor.batch_divergence`: `rpm` (a
/// number, or an array swept with the others) and the arrays of `params`.
fn designs_arg(
    rotor: &CoreRotor,
    rpm: &Bound<'_, PyAny>,
    params: Option<&Bound<'_, PyDict>>,
    collective_deg: Arg<'_, '_>,
    coning_deg: Arg<'_, '_>,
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

type CouplingFn = fn(&CoreRotor, &Operating, Method) -> crate::error::Result<Option<crate::analysis::Coupling>>;

impl Rotor {
    /// `Rotor(blade, retention)`.
    pub(super) fn new_of(blade: &Bound<'_, PyAny>, retention: Arg<'_, '_>) -> PyResult<Self> {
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

    /// `Rotor.with_operating`.
    pub(super) fn with_operating_of(
        &self,
        rpm: &Bound<'_, PyAny>,
        collective_deg: Arg<'_, '_>,
        coning_deg: Arg<'_, '_>,
    ) -> PyResult<Rotor> {
        let op = operating(num("rpm", rpm)?, collective_deg, coning_deg)?;
        op.check()?;
        super::warn_speed(rpm.py(), &self.inner, [op.rpm])?;
        Ok(Rotor { inner: self.inner.with_operating(op) })
    }

    /// `Rotor.operating`: `rpm`, `collective_deg`, `coning_deg` (zeros when
    /// none was set).
    pub(super) fn operating_of<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let o = self.inner.default_operating();
        let d = PyDict::new(py);
        d.set_item("rpm", o.rpm)?;
        d.set_item("collective_deg", o.collective_deg)?;
        d.set_item("coning_deg", o.coning_deg)?;
        Ok(d)
    }

    /// `Rotor.modes`.
    pub(super) fn modes_of(
        &self,
        py: Python<'_>,
        rpm: &Bound<'_, PyAny>,
        (collective_deg, coning_deg): (Arg<'_, '_>, Arg<'_, '_>),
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

    /// `Rotor.equivalent_hinges`.
    pub(super) fn equivalent_hinges_of<'py>(
        &self,
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        (collective_deg, coning_deg): (Arg<'_, 'py>, Arg<'_, 'py>),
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

    /// `Rotor.batch`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn batch_of<'py>(
        &self,
        py: Python<'py>,
        rpm: &Bound<'py, PyAny>,
        params: Option<&Bound<'py, PyDict>>,
        n_modes: Arg<'_, 'py>,
        vectors: bool,
        (collective_deg, coning_deg): (Arg<'_, 'py>, Arg<'_, 'py>),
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

    /// `Rotor.batch_divergence`.
    pub(super) fn batch_divergence_of<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyDict>,
        (collective_deg, coning_deg): (Arg<'_, 'py>, Arg<'_, 'py>),
        threads: Option<usize>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let zero = 0.0f64.into_pyobject(py)?.into_any();
        let (designs, op) = designs_arg(&self.inner, &zero, Some(params), collective_deg, coning_deg)?;
        let rotor = &self.inner;
        let r =
            py.detach(|| crate::batch::with_threads(threads, || crate::batch::divergence(rotor, &op, &designs)))??;
        Ok(vec1(py, r))
    }

    /// `Rotor.divergence`.
    pub(super) fn divergence_of<'py>(
        &self,
        py: Python<'py>,
        collective_deg: Arg<'_, 'py>,
        coning_deg: Arg<'_, 'py>,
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

    /// `Rotor.convergence`.
    pub(super) fn convergence_of<'py>(
        &self,
        py: Python<'py>,
        (modes, rpm, n_modes): (&Bound<'py, PyAny>, &Bound<'py, PyAny>, Arg<'_, 'py>),
        (collective_deg, coning_deg): (Arg<'_, 'py>, Arg<'_, 'py>),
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

    /// An effective-coupling ratio (paper Eq. 12a or 12b) at the given point.
    pub(super) fn coupling(
        &self,
        which: CouplingFn,
        rpm: &Bound<'_, PyAny>,
        (collective_deg, coning_deg): (Arg<'_, '_>, Arg<'_, '_>),
        method: &str,
    ) -> PyResult<Option<f64>> {
        let op = operating_on(&self.inner, Some(num("rpm", rpm)?), collective_deg, coning_deg)?;
        Ok(which(&self.inner, &op, Method::parse(method)?)?.map(|c| c.ratio))
    }

    /// `precone_deg`, or the stored coning when None (0 without one): the
    /// operating state is every entry point's default.
    pub(super) fn precone(&self, precone_deg: Option<f64>) -> f64 {
        precone_deg.unwrap_or(self.inner.default_operating().coning_deg)
    }
}
