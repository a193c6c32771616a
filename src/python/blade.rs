//! `Blade`: section tables, cantilever frequencies, modal matrices.

use numpy::ndarray::Array2;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::blade_geometry::{basis_arg, basis_arg_at, extras, masses, masses_out, scalar_extras};
use super::convert::{array, num, operating, opt_modes, type_err, vec1};
use super::pycall::{call, kwargs};
use super::retention::Retention;
use crate::blade::{Blade as CoreBlade, Sections};
use crate::retention::Retention as CoreRetention;
use crate::rotor::Rotor as CoreRotor;

/// A rotor blade outboard of its attachment point (SI units).
///
/// `Blade(...)` is a tabulated blade: section properties at stations
/// `span`, linearly interpolated (docs/theory.md §2); `Blade.uniform` and
/// `Blade.from_frequencies` build uniform blades.
///
/// Args:
///     radius: rotor (tip) radius R (m).
///     attachment: radius of the attachment point e_a, where the elastic blade starts (m).
///     span: stations, increasing from 0 to R − e_a (m from the attachment).
///     mass: mass per length at each station (kg/m).
///     i_yy: mass moment of inertia per length about the chordwise axis (kg·m).
///     i_zz: mass moment of inertia per length about the vertical axis (kg·m).
///     ei_flap: flapwise (out-of-plane) bending stiffness (N·m²).
///     ei_lag: lagwise (in-plane) bending stiffness (N·m²).
///     gj: torsional stiffness (N·m²).
///     twist_deg: built-in structural twist at each station (deg), default 0.
///     modes: cantilever shapes per family `(lag, flap, torsion)`, default `(4, 4, 2)`.
///     point_masses: `(s, mass)` pairs (station in m from the attachment, kg), or
///         dicts with `s`, `mass` and optionally `chordwise`, `normal`, `axial` (m,
///         the centre's offsets from the reference axis at `s`) and `inertia`
///         `(j_xx, j_yy, j_zz)` (kg·m², about its centre: blade axis, chord, chord
///         normal); BModes' tip mass (`cm_loc`, `cm_axial`, `izz_tip`, `iyy_tip`,
///         `ixx_tip`).
///     basis: "cantilever" (the paper's, default) or "enriched" (docs/theory.md §2).
///     reference_rpm: speed of the enriched basis's rotating shapes (rpm, default 350).
///     cg_offset: chordwise offset of the section's centre of mass from the
///         reference (pitch) axis (m, toward the leading edge; a number or one per
///         station), default 0. Measured as BModes' `cg_offst` (NREL/TP-500-39133),
///         along the chord turned by the section pitch; `i_yy`, `i_zz` are then
///         about the reference axis.
///     tension_offset: the tension (area) centre's offset (m, as `cg_offset`), default 0.
///     shear_offset: the shear centre's (elastic axis) offset (m), default 0: elastic
///         twist turns the section about it.
///     ea: axial stiffness (N, a number or one per station), default inf; carried
///         and reported, not used (the blade is inextensible).
///     inertia_twist_deg: pitch of the principal inertia axes (deg, per station),
///         default `twist_deg`; the propeller moment follows it.
#[pyclass(frozen, module = "rotormodes._core")]
pub struct Blade {
    pub(crate) inner: CoreBlade,
}

#[pymethods]
impl Blade {
    /// Tabulated blade (documented on the class: PyO3 shows the class's doc).
    #[new]
    #[pyo3(signature = (*, radius, attachment, span, mass, i_yy, i_zz, ei_flap, ei_lag, gj, twist_deg=None, modes=None, point_masses=None, basis=None, reference_rpm=None, cg_offset=None, tension_offset=None, shear_offset=None, ea=None, inertia_twist_deg=None))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        py: Python<'_>,
        radius: &Bound<'_, PyAny>,
        attachment: &Bound<'_, PyAny>,
        span: &Bound<'_, PyAny>,
        mass: &Bound<'_, PyAny>,
        i_yy: &Bound<'_, PyAny>,
        i_zz: &Bound<'_, PyAny>,
        ei_flap: &Bound<'_, PyAny>,
        ei_lag: &Bound<'_, PyAny>,
        gj: &Bound<'_, PyAny>,
        twist_deg: Option<&Bound<'_, PyAny>>,
        modes: Option<&Bound<'_, PyAny>>,
        point_masses: Option<&Bound<'_, PyAny>>,
        basis: Option<&Bound<'_, PyAny>>,
        reference_rpm: Option<&Bound<'_, PyAny>>,
        cg_offset: Option<&Bound<'_, PyAny>>,
        tension_offset: Option<&Bound<'_, PyAny>>,
        shear_offset: Option<&Bound<'_, PyAny>>,
        ea: Option<&Bound<'_, PyAny>>,
        inertia_twist_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let span = array("span", span)?;
        let twist = match twist_deg {
            Some(t) if !t.is_none() => array("twist_deg", t)?.into_iter().collect(),
            _ => vec![0.0; span.len()],
        };
        let sections = Sections {
            mass: array("mass", mass)?,
            i_yy: array("i_yy", i_yy)?,
            i_zz: array("i_zz", i_zz)?,
            ei_flap: array("ei_flap", ei_flap)?,
            ei_lag: array("ei_lag", ei_lag)?,
            gj: array("gj", gj)?,
            twist_deg: twist,
            span,
        };
        let modes = opt_modes(modes)?;
        let inner = CoreBlade::from_parts(
            num("radius", radius)?,
            num("attachment", attachment)?,
            sections,
            extras(cg_offset, tension_offset, shear_offset, ea, inertia_twist_deg)?,
            masses(point_masses)?,
            modes,
            basis_arg(basis, reference_rpm)?,
        )?;
        super::warn_implausible(py, inner.implausible())?;
        Ok(Blade { inner })
    }

    /// Uniform blade (closed-form cantilever modes).
    ///
    /// Args:
    ///     radius: rotor (tip) radius R (m).
    ///     attachment: radius of the attachment point e_a (m).
    ///     mass: mass per length (kg/m).
    ///     i_yy: mass moment of inertia per length about the chordwise axis (kg·m).
    ///     i_zz: mass moment of inertia per length about the vertical axis (kg·m).
    ///     ei_flap: flapwise bending stiffness (N·m²).
    ///     ei_lag: lagwise bending stiffness (N·m²).
    ///     gj: torsional stiffness (N·m²).
    ///     modes: cantilever shapes per family `(lag, flap, torsion)`, default `(4, 4, 2)`.
    ///     point_masses: `(s, mass)` pairs or dicts with geometry (as `Blade`).
    ///     basis: "cantilever" (the paper's, default) or "enriched" (docs/theory.md §2).
    ///     reference_rpm: speed of the enriched basis's rotating shapes (rpm, default 350).
    ///     cg_offset, tension_offset, shear_offset: chordwise offsets from the
    ///         reference axis (m, as `Blade`), default 0.
    ///     ea: axial stiffness (N), default inf (carried, not used).
    #[staticmethod]
    #[pyo3(signature = (*, radius, attachment, mass, i_yy, i_zz, ei_flap, ei_lag, gj, modes=None, point_masses=None, basis=None, reference_rpm=None, cg_offset=None, tension_offset=None, shear_offset=None, ea=None))]
    #[allow(clippy::too_many_arguments)]
    fn uniform(
        py: Python<'_>,
        radius: &Bound<'_, PyAny>,
        attachment: &Bound<'_, PyAny>,
        mass: &Bound<'_, PyAny>,
        i_yy: &Bound<'_, PyAny>,
        i_zz: &Bound<'_, PyAny>,
        ei_flap: &Bound<'_, PyAny>,
        ei_lag: &Bound<'_, PyAny>,
        gj: &Bound<'_, PyAny>,
        modes: Option<&Bound<'_, PyAny>>,
        point_masses: Option<&Bound<'_, PyAny>>,
        basis: Option<&Bound<'_, PyAny>>,
        reference_rpm: Option<&Bound<'_, PyAny>>,
        cg_offset: Option<&Bound<'_, PyAny>>,
        tension_offset: Option<&Bound<'_, PyAny>>,
        shear_offset: Option<&Bound<'_, PyAny>>,
        ea: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let modes = opt_modes(modes)?;
        let (r, a) = (num("radius", radius)?, num("attachment", attachment)?);
        let sections = Sections::uniform(
            r - a,
            num("mass", mass)?,
            num("i_yy", i_yy)?,
            num("i_zz", i_zz)?,
            num("ei_flap", ei_flap)?,
            num("ei_lag", ei_lag)?,
            num("gj", gj)?,
        );
        let x = scalar_extras(cg_offset, tension_offset, shear_offset, ea)?;
        let inner =
            CoreBlade::from_parts(r, a, sections, x, masses(point_masses)?, modes, basis_arg(basis, reference_rpm)?)?;
        super::warn_implausible(py, inner.implausible())?;
        Ok(Blade { inner })
    }

    /// Uniform blade from its first nonrotating cantilever frequencies
    /// (rad/s, of the blade without point masses), as paper Table 2.
    ///
    /// Args:
    ///     radius: rotor (tip) radius R (m).
    ///     attachment: radius of the attachment point e_a (m).
    ///     mass: mass per length (kg/m).
    ///     i_yy: mass moment of inertia per length about the chordwise axis (kg·m).
    ///     i_zz: mass moment of inertia per length about the vertical axis (kg·m).
    ///     lag_rad_s: first lag cantilever frequency (rad/s); sets `ei_lag`.
    ///     flap_rad_s: first flap cantilever frequency (rad/s); sets `ei_flap`.
    ///     torsion_rad_s: first torsion frequency (rad/s); sets `gj`.
    ///     modes: cantilever shapes per family `(lag, flap, torsion)`, default `(4, 4, 2)`.
    ///     point_masses: `(s, mass)` pairs or dicts with geometry (as `Blade`).
    ///     basis: "cantilever" (the paper's, default) or "enriched" (docs/theory.md §2).
    ///     reference_rpm: speed of the enriched basis's rotating shapes (rpm, default 350).
    ///     cg_offset, tension_offset, shear_offset: chordwise offsets from the
    ///         reference axis (m, as `Blade`), default 0: the frequencies set the
    ///         rigidities of the uncoupled blade, the offsets then couple it.
    ///     ea: axial stiffness (N), default inf (carried, not used).
    #[staticmethod]
    #[pyo3(signature = (*, radius, attachment, mass, i_yy, i_zz, lag_rad_s, flap_rad_s, torsion_rad_s, modes=None, point_masses=None, basis=None, reference_rpm=None, cg_offset=None, tension_offset=None, shear_offset=None, ea=None))]
    #[allow(clippy::too_many_arguments)]
    fn from_frequencies(
        py: Python<'_>,
        radius: &Bound<'_, PyAny>,
        attachment: &Bound<'_, PyAny>,
        mass: &Bound<'_, PyAny>,
        i_yy: &Bound<'_, PyAny>,
        i_zz: &Bound<'_, PyAny>,
        lag_rad_s: &Bound<'_, PyAny>,
        flap_rad_s: &Bound<'_, PyAny>,
        torsion_rad_s: &Bound<'_, PyAny>,
        modes: Option<&Bound<'_, PyAny>>,
        point_masses: Option<&Bound<'_, PyAny>>,
        basis: Option<&Bound<'_, PyAny>>,
        reference_rpm: Option<&Bound<'_, PyAny>>,
        cg_offset: Option<&Bound<'_, PyAny>>,
        tension_offset: Option<&Bound<'_, PyAny>>,
        shear_offset: Option<&Bound<'_, PyAny>>,
        ea: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let modes = opt_modes(modes)?;
        let (r, a) = (num("radius", radius)?, num("attachment", attachment)?);
        let sections = Sections::from_frequencies(
            r - a,
            num("mass", mass)?,
            num("i_yy", i_yy)?,
            num("i_zz", i_zz)?,
            num("lag_rad_s", lag_rad_s)?,
            num("flap_rad_s", flap_rad_s)?,
            num("torsion_rad_s", torsion_rad_s)?,
        )?;
        let x = scalar_extras(cg_offset, tension_offset, shear_offset, ea)?;
        let inner =
            CoreBlade::from_parts(r, a, sections, x, masses(point_masses)?, modes, basis_arg(basis, reference_rpm)?)?;
        super::warn_implausible(py, inner.implausible())?;
        Ok(Blade { inner })
    }

    /// A blade from a BModes deck (``path``: the main ``.bmi`` file; its
    /// section-properties file is found relative to it).
    ///
    /// Uses the tip radius ``radius`` (m), ``hub_rad`` as the attachment (m),
    /// every section column with its multiplier (span fraction, structural
    /// twist and inertia twist in deg, mass per length kg/m, flap and lag mass
    /// moments of inertia per length kg·m, flap and lag bending stiffnesses and
    /// the torsion stiffness N·m², axial stiffness N, c.g., shear-centre and
    /// tension-centre offsets m) and the tip mass (kg) at the tip with its
    /// chordwise (``cm_loc``) and axial (``cm_axial``) offsets (m) and its
    /// inertias ``izz_tip`` (torsion), ``iyy_tip`` (flap), ``ixx_tip`` (lag)
    /// (kg·m²), as BModes' user guide (NREL/TP-500-39133) defines them. The
    /// axial stiffness is carried (``Blade.sections["ea"]``): the blade stays
    /// inextensible. ``modes``: (lag, flap, torsion) mode counts; ``basis``:
    /// passed to the Blade constructor when given. Fields our model does not
    /// carry (the tip mass's products of inertia) raise one
    /// :class:`~rotormodes.InputError` listing each with its file and line,
    /// unless named in ``ignore`` (which drops any field knowingly). The
    /// rotor-level fields are read by :meth:`Rotor.from_bmodes`.
    #[staticmethod]
    #[pyo3(signature = (path, modes=None, basis=None, ignore=None))]
    #[pyo3(text_signature = "(path, modes=None, basis=None, ignore=())")]
    fn from_bmodes<'py>(
        path: &Bound<'py, PyAny>,
        modes: Option<&Bound<'py, PyAny>>,
        basis: Option<&Bound<'py, PyAny>>,
        ignore: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = path.py();
        call(py, "formats.bmodes", "blade_from_bmodes", (path,), Some(&kwargs!(py, modes, basis, ignore)))
    }

    /// A blade from an OpenFAST ElastoDyn blade file: span fraction
    /// ``BlFract``, structural twist ``StrcTwst`` (deg), mass per length
    /// ``BMassDen`` (kg/m) scaled by ``AdjBlMs``, flap and edge stiffness
    /// ``FlpStff``, ``EdgStff`` (N·m²) scaled by ``AdjFlSt``, ``AdjEdSt``.
    ///
    /// ElastoDyn has no torsion data: ``gj`` (N·m²) and the mass moments of
    /// inertia per length ``i_yy``, ``i_zz`` (kg·m) must be given, each a
    /// number or an array over the file's stations, unless the file has the
    /// FAST v7 columns ``GJStff``, ``FlpIner``, ``EdgIner``; those files' axial
    /// stiffness ``EAStff`` (N) is carried, the edgewise c.g. offset
    /// ``EdgcgOf`` and elastic-axis offset ``EdgEAOf`` (the shear and tension
    /// centre) are read as the section offsets (m); their flapwise offsets,
    /// ``Alpha``, ``PrecrvRef`` and ``PreswpRef`` are refused when nonzero, in
    /// one error with the structural damping. ``path`` may be the main
    /// ElastoDyn file, whose ``TipRad`` and ``HubRad`` (m) give the radius and
    /// the attachment and whose ``BldFile(1)`` names the blade file; for a
    /// blade file give ``radius`` and ``attachment`` (m). ElastoDyn's
    /// structural damping (``BldFlDmp``, ``BldEdDmp``, % of critical of its
    /// own assumed modes) is not in our model: nonzero values raise unless
    /// named in ``ignore``; the modal stiffness tuners must be 1. The
    /// ``PitchAxis`` column (aerodynamic layout) and ElastoDyn's mode-shape
    /// polynomials (its results, not properties) are not used. ``modes``:
    /// (lag, flap, torsion) mode counts; ``basis``: "cantilever" or
    /// "enriched", passed to the Blade constructor when given.
    #[staticmethod]
    #[pyo3(signature = (path, *, gj=None, i_yy=None, i_zz=None, radius=None, attachment=None, modes=None, basis=None, ignore=None))]
    #[pyo3(
        text_signature = "(path, *, gj=None, i_yy=None, i_zz=None, radius=None, attachment=None, modes=None, basis=None, ignore=())"
    )]
    #[allow(clippy::too_many_arguments)]
    fn from_elastodyn<'py>(
        path: &Bound<'py, PyAny>,
        gj: Option<&Bound<'py, PyAny>>,
        i_yy: Option<&Bound<'py, PyAny>>,
        i_zz: Option<&Bound<'py, PyAny>>,
        radius: Option<&Bound<'py, PyAny>>,
        attachment: Option<&Bound<'py, PyAny>>,
        modes: Option<&Bound<'py, PyAny>>,
        basis: Option<&Bound<'py, PyAny>>,
        ignore: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = path.py();
        let kw = kwargs!(py, gj, i_yy, i_zz, radius, attachment, modes, basis, ignore);
        call(py, "formats.elastodyn", "blade_from_elastodyn", (path,), Some(&kw))
    }

    /// Writes the blade as a BModes deck: ``path`` (the ``.bmi`` file) and
    /// ``<stem>_sec_props.dat`` beside it. ``rpm`` (rpm) and ``hub_conn`` (1
    /// cantilevered, 4 pinned) are written to the deck's general block;
    /// ``n_el`` is BModes' number of beam elements (its discretization, evenly
    /// spaced). The offsets, the inertia twist and the axial stiffness are
    /// written as the blade carries them (an infinite axial stiffness as 1e6
    /// times the largest bending stiffness over the length squared: effectively
    /// inextensible); a point mass at the tip as the tip mass, with its
    /// chordwise and axial offsets and inertias. Point masses elsewhere, or
    /// with an offset normal to the chord, cannot be written. Returns ``path``.
    #[pyo3(signature = (path, rpm=None, hub_conn=None, n_el=None))]
    #[pyo3(text_signature = "($self, path, rpm=0.0, hub_conn=1, n_el=40)")]
    fn to_bmodes<'py>(
        slf: &Bound<'py, Self>,
        path: &Bound<'py, PyAny>,
        rpm: Option<&Bound<'py, PyAny>>,
        hub_conn: Option<&Bound<'py, PyAny>>,
        n_el: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let py = slf.py();
        call(py, "formats.bmodes_writer", "blade_to_bmodes", (slf, path), Some(&kwargs!(py, rpm, hub_conn, n_el)))
    }

    /// Pickling: the blade travels as its exact TOML section table.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        let text = CoreRotor::new(self.inner.clone(), CoreRetention::clamped()).to_toml()?;
        Ok((py.import("rotormodes._core")?.getattr("Blade")?.getattr("_from_toml")?, (text,)))
    }

    /// Rebuilds a blade from a rotor input file's `[blade]` (pickling).
    #[staticmethod]
    fn _from_toml(text: &str) -> PyResult<Blade> {
        Ok(Blade { inner: CoreRotor::from_toml(text)?.blade().clone() })
    }

    /// Nonrotating cantilever frequencies (rad/s) per family, as a dict
    /// with keys `"lag"`, `"flap"`, `"torsion"`.
    fn cantilever_frequencies<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let (l, f, t) = self.inner.cantilever_frequencies();
        let d = PyDict::new(py);
        d.set_item("lag", vec1(py, l))?;
        d.set_item("flap", vec1(py, f))?;
        d.set_item("torsion", vec1(py, t))?;
        Ok(d)
    }

    /// The same blade with the shapes of another basis, same mode counts.
    ///
    /// Args:
    ///     basis: "cantilever" or "enriched".
    ///     reference_rpm: speed of the enriched basis's rotating shapes (rpm, default 350).
    ///     reference_collective_deg: collective pitch the enriched shapes are built at
    ///         (deg); None: the rotor's operating collective (`Rotor.with_operating`),
    ///         zero for a blade alone.
    ///     reference_coning_deg: coning the enriched shapes are built at (deg); None:
    ///         the rotor's operating coning, zero for a blade alone.
    #[pyo3(signature = (basis, reference_rpm=None, reference_collective_deg=None, reference_coning_deg=None))]
    fn with_basis(
        &self,
        basis: &Bound<'_, PyAny>,
        reference_rpm: Option<&Bound<'_, PyAny>>,
        reference_collective_deg: Option<&Bound<'_, PyAny>>,
        reference_coning_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Blade> {
        let b = basis_arg_at(Some(basis), reference_rpm, reference_collective_deg, reference_coning_deg)?;
        Ok(Blade { inner: self.inner.with_basis(b)? })
    }

    /// Error estimate of the lowest `n_modes` modes at this basis: the same
    /// blade on `retention` (clamped when None) at `rpm` (collective and
    /// coning in degrees) against a richer basis of the same kind (twice the
    /// shapes per family plus two). A dict: `modes`, `richer` (mode counts),
    /// `frequency`, `reference` (rad/s), `damping_ratio`,
    /// `reference_damping_ratio`, `frequency_error` (relative),
    /// `damping_error` (absolute), their worst values
    /// `worst_frequency_error`, `worst_damping_error`, and `warnings` (where
    /// the solve is far from the enriched basis's reference point, with the
    /// estimated error).
    ///
    /// Args:
    ///     rpm: rotor speed (rpm).
    ///     n_modes: number of modes compared (default 6).
    ///     retention: a `Retention`, clamped when None.
    ///     collective_deg: collective pitch (deg), default 0.
    ///     coning_deg: coning (deg), default 0.
    #[pyo3(signature = (rpm, n_modes=None, retention=None, collective_deg=None, coning_deg=None))]
    fn accuracy<'py>(
        &self,
        py: Python<'py>,
        rpm: &Bound<'_, PyAny>,
        n_modes: Option<&Bound<'_, PyAny>>,
        retention: Option<&Bound<'_, PyAny>>,
        collective_deg: Option<&Bound<'_, PyAny>>,
        coning_deg: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let op = operating(num("rpm", rpm)?, collective_deg, coning_deg)?;
        let n = match n_modes {
            Some(k) if !k.is_none() => {
                if k.is_instance_of::<pyo3::types::PyBool>() {
                    return Err(type_err("n_modes", "an integer", k));
                }
                let v: i64 = k.extract().map_err(|_| type_err("n_modes", "an integer", k))?;
                usize::try_from(v).unwrap_or(0)
            }
            _ => 6,
        };
        let ret = match retention {
            Some(r) if !r.is_none() => r
                .cast::<Retention>()
                .map_err(|_| type_err("retention", "a rotormodes.Retention", r))?
                .borrow()
                .inner
                .clone(),
            _ => CoreRetention::clamped(),
        };
        let blade = &self.inner;
        let acc = py.detach(|| blade.accuracy(&ret, &op, n))?;
        let d = PyDict::new(py);
        let counts = |m: crate::blade::ModeCounts| (m.lag, m.flap, m.torsion);
        d.set_item("modes", counts(acc.modes))?;
        d.set_item("richer", counts(acc.richer))?;
        d.set_item("frequency", vec1(py, acc.frequency.clone()))?;
        d.set_item("reference", vec1(py, acc.reference.clone()))?;
        d.set_item("damping_ratio", vec1(py, acc.damping_ratio.clone()))?;
        d.set_item("reference_damping_ratio", vec1(py, acc.reference_damping_ratio.clone()))?;
        d.set_item("frequency_error", vec1(py, acc.frequency_error()))?;
        d.set_item("damping_error", vec1(py, acc.damping_error()))?;
        d.set_item("worst_frequency_error", acc.worst_frequency_error())?;
        d.set_item("worst_damping_error", acc.worst_damping_error())?;
        d.set_item("warnings", acc.warnings.clone())?;
        Ok(d)
    }

    /// Modal matrices at collective pitch `collective_deg` and coning
    /// `coning_deg` (deg), split by powers of Ω: dict with `A`, `G`, `K_e`,
    /// `K_omega` (N×N) and `tension_root` (T(0)/Ω², kg·m).
    #[pyo3(signature = (collective_deg=0.0, coning_deg=0.0))]
    fn matrices<'py>(&self, py: Python<'py>, collective_deg: f64, coning_deg: f64) -> PyResult<Bound<'py, PyDict>> {
        let m = self.inner.matrices(collective_deg.to_radians(), coning_deg.to_radians())?;
        let d = PyDict::new(py);
        let conv =
            |x: &faer::Mat<f64>| Array2::from_shape_fn((x.nrows(), x.ncols()), |(i, j)| x[(i, j)]).into_pyarray(py);
        d.set_item("A", conv(&m.a))?;
        d.set_item("G", conv(&m.g))?;
        d.set_item("K_e", conv(&m.k_e))?;
        d.set_item("K_omega", conv(&m.k_omega))?;
        d.set_item("tension_root", m.tension_root)?;
        Ok(d)
    }

    /// The section table: dict of arrays `span` (m from the attachment),
    /// `mass`, `i_yy`, `i_zz`, `ei_flap`, `ei_lag`, `gj`, `twist_deg`, and
    /// `cg_offset`, `tension_offset`, `shear_offset` (m), `ea` (N, inf when
    /// not given) and `inertia_twist_deg`, one value per station.
    #[getter]
    fn sections<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.inner.sections();
        let x = self.inner.extras();
        let d = PyDict::new(py);
        for (k, v) in [
            ("span", &s.span),
            ("mass", &s.mass),
            ("i_yy", &s.i_yy),
            ("i_zz", &s.i_zz),
            ("ei_flap", &s.ei_flap),
            ("ei_lag", &s.ei_lag),
            ("gj", &s.gj),
            ("twist_deg", &s.twist_deg),
            ("cg_offset", &x.cg_offset),
            ("tension_offset", &x.tension_offset),
            ("shear_offset", &x.shear_offset),
            ("ea", &x.ea),
            ("inertia_twist_deg", &x.inertia_twist_deg),
        ] {
            d.set_item(k, vec1(py, v.clone()))?;
        }
        Ok(d)
    }

    /// The concentrated masses, as dicts with `s` (m), `mass` (kg),
    /// `chordwise`, `normal`, `axial` (m) and `inertia` (kg·m²).
    #[getter]
    fn point_masses<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyList>> {
        masses_out(py, self.inner.masses())
    }

    /// Rotor radius R (m).
    #[getter]
    fn radius(&self) -> f64 {
        self.inner.radius()
    }
    /// Attachment radius e_a (m).
    #[getter]
    fn attachment(&self) -> f64 {
        self.inner.attachment()
    }
    /// Elastic length L = R − e_a (m).
    #[getter]
    fn length(&self) -> f64 {
        self.inner.length()
    }
    /// Cantilever modes per family (lag, flap, torsion).
    #[getter]
    fn modes(&self) -> (usize, usize, usize) {
        let m = self.inner.modes();
        (m.lag, m.flap, m.torsion)
    }
    /// The basis the shapes come from: "cantilever" or "enriched".
    #[getter]
    fn basis(&self) -> &'static str {
        self.inner.basis().name()
    }
    /// Reference speed of the enriched basis (rpm), None for "cantilever".
    #[getter]
    fn reference_rpm(&self) -> Option<f64> {
        self.inner.basis().reference_rpm()
    }
    /// Collective pitch (deg) the enriched basis's shapes are built at,
    /// None for "cantilever".
    #[getter]
    fn reference_collective_deg(&self) -> Option<f64> {
        self.inner.reference_point().map(|p| p.collective_deg)
    }
    /// Coning (deg) the enriched basis's shapes are built at, None for
    /// "cantilever".
    #[getter]
    fn reference_coning_deg(&self) -> Option<f64> {
        self.inner.reference_point().map(|p| p.coning_deg)
    }
    /// Number of generalized coordinates N.
    #[getter]
    fn n_dof(&self) -> usize {
        self.inner.modes().n_dof()
    }
    /// Blade mass including point masses (kg).
    #[getter]
    fn total_mass(&self) -> f64 {
        self.inner.total_mass()
    }
    fn __repr__(&self) -> String {
        let m = self.inner.modes();
        format!(
            "Blade(radius={}, attachment={}, stations={}, modes=({}, {}, {}), basis={:?})",
            self.inner.radius(),
            self.inner.attachment(),
            self.inner.sections().span.len(),
            m.lag,
            m.flap,
            m.torsion,
            self.inner.basis().name()
        )
    }
}
