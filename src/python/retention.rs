//! `Retention`: the builder of root retention parts.

use pyo3::prelude::*;
use pyo3::types::PyDict;

use super::convert::{array, dict_params, mode_counts_of, num, triple, type_err};
use super::InputError;
use crate::retention::{AngularDof, HingeKind, Param, PartKind, Profile, Retention as CoreRetention, Shape};

/// A flexbeam property: a number, or one value per station (`None`: 0).
fn profile(field: &str, o: &Bound<'_, PyAny>) -> PyResult<Profile> {
    if o.is_none() {
        Ok(Profile::Uniform(0.0))
    } else if o.is_instance_of::<pyo3::types::PyBool>() {
        Err(type_err(field, "a number or one value per station", o))
    } else if o.extract::<f64>().is_ok() {
        Ok(Profile::Uniform(num(field, o)?))
    } else {
        Ok(Profile::Stations(array(field, o)?))
    }
}

/// A keyword argument of the generic builder as a value of an input file's
/// table: a number, a string, a boolean or a sequence (or array) of them.
fn toml_value(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<Option<toml::Value>> {
    use pyo3::types::{PyBool, PyFloat, PyInt, PyString};
    if obj.is_none() {
        return Ok(None);
    }
    let v = if obj.is_instance_of::<PyBool>() {
        toml::Value::Boolean(obj.extract()?)
    } else if obj.is_instance_of::<PyInt>() {
        match obj.extract::<i64>() {
            Ok(i) => toml::Value::Integer(i),
            Err(_) => toml::Value::Float(num(field, obj)?),
        }
    } else if obj.is_instance_of::<PyFloat>() {
        toml::Value::Float(num(field, obj)?)
    } else if obj.is_instance_of::<PyString>() {
        toml::Value::String(obj.extract()?)
    } else if let Ok(x) = obj.extract::<f64>() {
        // numpy scalars
        toml::Value::Float(x)
    } else {
        let items = if obj.hasattr("tolist")? { obj.call_method0("tolist")? } else { obj.clone() };
        let Ok(iter) = items.try_iter() else {
            return Err(type_err(field, "a number, a string, a boolean or a sequence of them", obj));
        };
        let mut out = Vec::new();
        for item in iter {
            match toml_value(field, &item?)? {
                Some(v) => out.push(v),
                None => return Err(type_err(field, "a sequence without None", obj)),
            }
        }
        toml::Value::Array(out)
    };
    Ok(Some(v))
}

/// Adds the part of `type = ty` read from `table` (an input file's
/// `[[retention]]` table without `type` and `name`) and returns the
/// retention (the builders chain).
fn push<'py>(
    slf: Bound<'py, Retention>,
    ty: &str,
    name: Option<&str>,
    table: toml::Table,
) -> PyResult<Bound<'py, Retention>> {
    let kind = crate::input::part_of_type(ty, table)?;
    slf.borrow_mut().inner.add(name, kind)?;
    Ok(slf)
}

/// A named builder's argument for the declared parameter `p` of part
/// `part` as a value of its table, converted as its shape says (a Python
/// type error names the argument).
fn declared_value(p: &Param, part: &str, obj: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    use toml::Value as V;
    let floats = |v: Vec<f64>| V::Array(v.into_iter().map(V::Float).collect());
    Ok(match p.shape {
        Shape::Number => V::Float(num(p.name, obj)?),
        Shape::Vector3 => floats(triple(p.name, obj)?.to_vec()),
        Shape::Profile => match profile(p.name, obj)? {
            Profile::Uniform(x) => V::Float(x),
            Profile::Stations(v) => floats(v),
        },
        Shape::Stations => floats(array(p.name, obj)?),
        Shape::Counts => {
            let c = mode_counts_of(&format!("{part}.{}", p.name), "a count of 0 or more", obj)?;
            V::Array([c.lag, c.flap, c.torsion].map(|n| V::Integer(n as i64)).to_vec())
        }
        // The matrix is `K` in the errors of its checks too.
        Shape::Matrix5 => V::Array(matrix5("K", obj)?.into_iter().map(|row| floats(row.to_vec())).collect()),
        Shape::Choice(_) => V::String(obj.extract()?),
    })
}

/// A 5×5 matrix of reals.
fn matrix5(field: &str, obj: &Bound<'_, PyAny>) -> PyResult<[[f64; 5]; 5]> {
    let np = obj.py().import("numpy")?;
    let arr = np.call_method1("asarray", (obj, "float64")).map_err(|_| type_err(field, "a 5x5 array", obj))?;
    let shape: Vec<usize> = arr.getattr("shape")?.extract()?;
    if shape != [5, 5] {
        return Err(InputError::new_err(format!("`{field}`: expected a 5x5 matrix, got shape {shape:?}")));
    }
    let rows: Vec<Vec<f64>> = arr.call_method0("tolist")?.extract()?;
    Ok(std::array::from_fn(|i| std::array::from_fn(|j| rows[i][j])))
}

/// A named builder: the part of `type = ty` from its arguments (`None`:
/// left out, the declared default), each converted by its declaration
/// ([`declared_value`]), then read as [`Retention::add`] reads its table.
fn build<'py>(
    slf: Bound<'py, Retention>,
    ty: &str,
    name: Option<&str>,
    args: &[(&str, Option<&Bound<'py, PyAny>>)],
) -> PyResult<Bound<'py, Retention>> {
    let params = PartKind::entry(ty).map_or(&[][..], |e| e.params);
    let mut table = toml::Table::new();
    for &(key, obj) in args {
        let (Some(obj), Some(p)) = (obj, params.iter().find(|p| p.name == key)) else { continue };
        table.insert(key.to_string(), declared_value(p, name.unwrap_or(ty), obj)?);
    }
    push(slf, ty, name, table)
}

/// A named builder's arguments by name: the required ones, then (after
/// `;`) the optional ones.
macro_rules! args {
    ($($req:ident),* $(; $($opt:ident),*)?) => {
        &[$((stringify!($req), Some($req)),)* $($((stringify!($opt), $opt),)*)?]
    };
}

/// A root retention system: named parts on the rigid root body (massless
/// unless it carries root hardware, `mass(...)`).
/// Positions are metres relative to the attachment point; any stiffness may
/// be `inf` (a constraint). Builder methods return the retention itself.
/// Each builder's `name` names its part (default its type, e.g.
/// "pitch_link", numbered when repeated: "point_2"); parameters are then
/// addressable as `name.param` (docs/theory.md §3).
#[pyclass(module = "rotormodes._core", skip_from_py_object)]
#[derive(Clone)]
pub struct Retention {
    pub(crate) inner: CoreRetention,
}

#[pymethods]
impl Retention {
    /// Adds a part of any element type, named by its input file `type`,
    /// with its parameters as keywords: the same names, units and defaults
    /// as in a `[[retention]]` table of an input file (docs/input-format.md
    /// lists every type with its parameters), so every element type has a
    /// builder, whether or not it also has a method of its own.
    ///
    /// Args:
    ///     element_type: the input file's `type`, e.g. "elastomeric_bearing".
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    ///     **params: the element's parameters (numbers, strings, sequences or arrays).
    ///
    /// >>> import rotormodes as rm
    /// >>> r = rm.Retention().add("elastomeric_bearing", k_radial=5e6, k_cocking=3e4, k_torsion=2e3)
    /// >>> r.params["elastomeric_bearing.k_torsion"]
    /// 2000.0
    #[pyo3(signature = (element_type, /, *, name=None, **params))]
    fn add<'py>(
        slf: Bound<'py, Self>,
        element_type: &str,
        name: Option<&str>,
        params: Option<&Bound<'py, PyDict>>,
    ) -> PyResult<Bound<'py, Self>> {
        let mut table = toml::Table::new();
        if let Some(params) = params {
            for (k, v) in params.iter() {
                let key: String = k.extract()?;
                if let Some(value) = toml_value(&key, &v)? {
                    table.insert(key, value);
                }
            }
        }
        push(slf, element_type, name, table)
    }

    /// An empty retention: a free root.
    #[new]
    fn new() -> Self {
        Retention { inner: CoreRetention::free() }
    }

    /// All five root DOFs held (a cantilevered blade): the TOML's
    /// `type = "clamp"`.
    #[staticmethod]
    fn clamp() -> Self {
        Retention { inner: CoreRetention::clamped() }
    }

    /// The same as `Retention.clamp()` (the earlier name, kept).
    #[staticmethod]
    fn clamped() -> Self {
        Self::clamp()
    }

    /// Point spring (N/m) and/or viscous damper (N·s/m) at `at` along `direction`;
    /// `loss_factor` η makes the spring an elastomer of complex stiffness k(1 + iη).
    ///
    /// Args:
    ///     at: position `(x, y, z)` on the root body (m from the attachment).
    ///     direction: line of action `(d_x, d_y, d_z)` (normalized).
    ///     k: spring rate (N/m; `inf` for a constraint).
    ///     c: viscous rate (N·s/m).
    ///     loss_factor: η ≥ 0 of the spring (dimensionless).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, at, direction, k=None, c=None, loss_factor=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn point<'py>(
        slf: Bound<'py, Self>,
        at: &Bound<'py, PyAny>,
        direction: &Bound<'py, PyAny>,
        k: Option<&Bound<'py, PyAny>>,
        c: Option<&Bound<'py, PyAny>>,
        loss_factor: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "point", name, args!(at, direction; k, c, loss_factor))
    }

    /// Angular spring (N·m/rad) and/or damper (N·m·s/rad) on `"xi"`, `"beta"` or `"phi"`;
    /// `loss_factor` η makes the spring an elastomer of complex stiffness k(1 + iη).
    ///
    /// Args:
    ///     dof: the root angle, `"xi"` (lag), `"beta"` (flap) or `"phi"` (pitch).
    ///     k: spring rate (N·m/rad; `inf` for a constraint).
    ///     c: viscous rate (N·m·s/rad).
    ///     loss_factor: η ≥ 0 of the spring (dimensionless).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (dof, *, k=None, c=None, loss_factor=None, name=None))]
    fn angular<'py>(
        slf: Bound<'py, Self>,
        dof: &str,
        k: Option<&Bound<'py, PyAny>>,
        c: Option<&Bound<'py, PyAny>>,
        loss_factor: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        AngularDof::parse(dof)?;
        let dof = pyo3::types::PyString::new(slf.py(), dof).into_any();
        let dof = &dof;
        build(slf, "angular", name, args!(dof; k, c, loss_factor))
    }

    /// Linear springs at the attachment (N/m) and angular springs (N·m/rad);
    /// None leaves a direction free, `inf` holds it.
    ///
    /// Args:
    ///     k_y: in-plane spring on v0 (N/m).
    ///     k_z: out-of-plane spring on w0 (N/m).
    ///     k_xi: lag spring on ξ (N·m/rad).
    ///     k_beta: flap spring on β (N·m/rad).
    ///     k_theta: pitch spring on φ0 (N·m/rad).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, k_y=None, k_z=None, k_xi=None, k_beta=None, k_theta=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn root_springs<'py>(
        slf: Bound<'py, Self>,
        k_y: Option<&Bound<'py, PyAny>>,
        k_z: Option<&Bound<'py, PyAny>>,
        k_xi: Option<&Bound<'py, PyAny>>,
        k_beta: Option<&Bound<'py, PyAny>>,
        k_theta: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "root_springs", name, args!(; k_y, k_z, k_xi, k_beta, k_theta))
    }

    /// A symmetric positive semi-definite 5×5 stiffness on (v0, ξ, w0, β, φ0).
    ///
    /// Args:
    ///     k: the 5×5 matrix `K_root` (N/m, N/rad, N·m/rad by row and column).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (k, *, name=None))]
    fn root_stiffness<'py>(
        slf: Bound<'py, Self>,
        k: &Bound<'py, PyAny>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "root_stiffness", name, args!(k))
    }

    /// A flexstrap from the hub to the attachment (length m, rigidities N·m²),
    /// stiffened by its share of the blade's centrifugal tension (by axial
    /// rigidity `ea`, N; `inf` by default).
    ///
    /// Args:
    ///     length: strap length ℓ_f from the hub (x = 0) to the attachment (m).
    ///     ei_lag: lagwise bending stiffness (N·m²).
    ///     ei_flap: flapwise bending stiffness (N·m²).
    ///     gj: torsional stiffness (N·m²).
    ///     ea: axial rigidity EA (N; `inf` by default), by which parallel tension paths share the tension.
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, length, ei_lag, ei_flap, gj, ea=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn flexstrap<'py>(
        slf: Bound<'py, Self>,
        length: &Bound<'py, PyAny>,
        ei_lag: &Bound<'py, PyAny>,
        ei_flap: &Bound<'py, PyAny>,
        gj: &Bound<'py, PyAny>,
        ea: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "flexstrap", name, args!(length, ei_lag, ei_flap, gj; ea))
    }

    /// A flexbeam from the hub clamp (`span[0]`, the hub radius ≥ 0) to the attachment
    /// (`span[-1] = e_a`, m): rigidities `ei_lag`, `ei_flap`, `gj` (N·m²),
    /// each a number or one value per station; `twist_deg` the built-in pitch
    /// of its principal axes; `ea` (N, `inf` by default) shares the tension
    /// with other tension paths. With `mass`, `i_yy` or `i_zz` (per length)
    /// the beam carries its own centrifugal tension and inertia, and its
    /// lowest `modes = (lag, flap, torsion)` fixed-interface modes become
    /// coordinates of the system (docs/theory.md §3, "Flexbeam with mass").
    ///
    /// Args:
    ///     span: stations (radii) from the hub clamp (the hub radius, ≥ 0) to the attachment e_a (m), increasing.
    ///     ei_lag: lagwise bending stiffness (N·m²), a number or one per station.
    ///     ei_flap: flapwise bending stiffness (N·m²), a number or one per station.
    ///     gj: torsional stiffness (N·m²), a number or one per station.
    ///     mass: mass per length (kg/m), a number or one per station (default 0).
    ///     i_yy: flapwise section inertia per length (kg·m), a number or one per station (default 0).
    ///     i_zz: lagwise section inertia per length (kg·m), a number or one per station (default 0).
    ///     twist_deg: built-in pitch of the principal axes (deg), a number or one per station.
    ///     modes: fixed-interface modes `(lag, flap, torsion)` of a flexbeam with mass (default (4, 4, 2)).
    ///     ea: axial rigidity EA (N; `inf` by default), by which parallel tension paths share the tension.
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, span, ei_lag, ei_flap, gj, mass=None, i_yy=None, i_zz=None, twist_deg=None, modes=None, ea=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn flexbeam<'py>(
        slf: Bound<'py, Self>,
        span: &Bound<'py, PyAny>,
        ei_lag: &Bound<'py, PyAny>,
        ei_flap: &Bound<'py, PyAny>,
        gj: &Bound<'py, PyAny>,
        mass: Option<&Bound<'py, PyAny>>,
        i_yy: Option<&Bound<'py, PyAny>>,
        i_zz: Option<&Bound<'py, PyAny>>,
        twist_deg: Option<&Bound<'py, PyAny>>,
        modes: Option<&Bound<'py, PyAny>>,
        ea: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "flexbeam", name, args!(span, ei_lag, ei_flap, gj; mass, i_yy, i_zz, twist_deg, modes, ea))
    }

    /// A hinge at `at` ≤ 0 (m from the attachment, default 0): `kind` "flap",
    /// "lag" or "both" (default). `name`: the part's name.
    #[pyo3(signature = (*, at=None, kind="both", name=None))]
    fn hinge<'py>(
        slf: Bound<'py, Self>,
        at: Option<&Bound<'py, PyAny>>,
        kind: &str,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        HingeKind::parse(kind)?;
        let kind = pyo3::types::PyString::new(slf.py(), kind).into_any();
        let kind = Some(&kind);
        build(slf, "hinge", name, args!(; at, kind))
    }

    /// Pitch link (control spring `k_c`, N/m) at (hinge + e_theta·tan δ3, e_theta, 0) along z.
    ///
    /// Args:
    ///     k_c: control system (pitch link) stiffness (N/m; `inf` for rigid).
    ///     e_theta: pitch horn arm, chordwise offset of the link (m).
    ///     delta3_deg: pitch-flap coupling angle δ3 (deg), default 0.
    ///     hinge: station x_h ≤ 0 the link is placed from (m from the attachment), default 0.
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, k_c, e_theta, delta3_deg=None, hinge=None, name=None))]
    fn pitch_link<'py>(
        slf: Bound<'py, Self>,
        k_c: &Bound<'py, PyAny>,
        e_theta: &Bound<'py, PyAny>,
        delta3_deg: Option<&Bound<'py, PyAny>>,
        hinge: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "pitch_link", name, args!(k_c, e_theta; delta3_deg, hinge))
    }

    /// Lag snubber (N/m) at (hinge − lever, 0, −h) along y, viscous rate `c` (N·s/m) along it.
    ///
    /// Args:
    ///     k_sxi: snubber rate along y (N/m; `inf` for rigid).
    ///     lever: distance inboard of the hinge station (m).
    ///     h: distance below the blade axis (m).
    ///     hinge: station x_h ≤ 0 (m from the attachment), default 0.
    ///     c: viscous rate along the snubber's line (N·s/m).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, k_sxi, lever, h, hinge=None, c=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn lag_snubber<'py>(
        slf: Bound<'py, Self>,
        k_sxi: &Bound<'py, PyAny>,
        lever: &Bound<'py, PyAny>,
        h: &Bound<'py, PyAny>,
        hinge: Option<&Bound<'py, PyAny>>,
        c: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "lag_snubber", name, args!(k_sxi, lever, h; hinge, c))
    }

    /// Flap snubber (N/m) at (hinge − lever, 0, −h) along z, viscous rate `c` (N·s/m) along it.
    ///
    /// Args:
    ///     k_sbeta: snubber rate along z (N/m; `inf` for rigid).
    ///     lever: distance inboard of the hinge station (m).
    ///     h: distance below the blade axis (m).
    ///     hinge: station x_h ≤ 0 (m from the attachment), default 0.
    ///     c: viscous rate along the snubber's line (N·s/m).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, k_sbeta, lever, h, hinge=None, c=None, name=None))]
    #[allow(clippy::too_many_arguments)]
    fn flap_snubber<'py>(
        slf: Bound<'py, Self>,
        k_sbeta: &Bound<'py, PyAny>,
        lever: &Bound<'py, PyAny>,
        h: &Bound<'py, PyAny>,
        hinge: Option<&Bound<'py, PyAny>>,
        c: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "flap_snubber", name, args!(k_sbeta, lever, h; hinge, c))
    }

    /// Lag damper (N·s/m) at (0, eps_xi, 0) along x: rate c_xi·eps_xi² on ξ; an
    /// elastomeric damper adds a parallel spring `k` (N/m) of loss factor η.
    ///
    /// Args:
    ///     c_xi: damper rate C_ξ (N·s/m).
    ///     eps_xi: damper arm ε_ξ, chordwise offset of its line (m).
    ///     k: parallel spring rate (N/m).
    ///     loss_factor: η ≥ 0 of the parallel spring (dimensionless).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, c_xi, eps_xi, k=None, loss_factor=None, name=None))]
    fn lag_damper<'py>(
        slf: Bound<'py, Self>,
        c_xi: &Bound<'py, PyAny>,
        eps_xi: &Bound<'py, PyAny>,
        k: Option<&Bound<'py, PyAny>>,
        loss_factor: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "lag_damper", name, args!(c_xi, eps_xi; k, loss_factor))
    }

    /// Root hardware (cuff, pitch horn, damper bracket): a rigid mass (kg) on the
    /// root body with its centre at `at` (m, from the attachment, as `point(at=...)`)
    /// and principal rotary inertia `(i_xx, i_yy, i_zz)` (kg·m²) about its centre;
    /// its centrifugal force adds to the tension a flexstrap or hinge cuff carries.
    ///
    /// Args:
    ///     at: centre `(x, y, z)` on the root body (m from the attachment).
    ///     mass: the rigid mass (kg, ≥ 0).
    ///     inertia: principal rotary inertia `(i_xx, i_yy, i_zz)` about its centre (kg·m²; default zero).
    ///     name: the part's name (default its type, numbered if repeated), for `part.param` names.
    #[pyo3(signature = (*, at, mass, inertia=None, name=None))]
    fn mass<'py>(
        slf: Bound<'py, Self>,
        at: &Bound<'py, PyAny>,
        mass: &Bound<'py, PyAny>,
        inertia: Option<&Bound<'py, PyAny>>,
        name: Option<&str>,
    ) -> PyResult<Bound<'py, Self>> {
        build(slf, "mass", name, args!(at, mass; inertia))
    }

    /// A copy with design parameters changed by name (Table 1 names such as
    /// `k_c`, `delta3_deg`, `h`, or `part.param`); unknown names raise.
    /// `**params`: name = value, in the parameter's SI unit (deg for `_deg`).
    #[pyo3(signature = (**params))]
    fn with_params(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Retention> {
        let changes = dict_params(params)?;
        let refs: Vec<(&str, f64)> = changes.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        Ok(Retention { inner: self.inner.with_params(&refs)? })
    }

    /// Every design parameter by name, as a dict.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        super::convert::by_name(py, self.inner.param_names(), |n| self.inner.param(n))
    }

    /// The SI unit of each design parameter, by name (as `params`), from
    /// its element's declaration: `"1"` dimensionless, `"deg"` where the
    /// name says so.
    #[getter]
    fn param_units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        super::convert::by_name(py, self.inner.param_names(), |n| self.inner.param_unit(n))
    }

    /// The retention as `[[retention]]` TOML tables.
    fn to_toml(&self) -> PyResult<String> {
        Ok(self.inner.to_toml()?)
    }

    /// Reads `[[retention]]` TOML tables from `text` (docs/input-format.md).
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<Retention> {
        Ok(Retention { inner: CoreRetention::from_toml(text)? })
    }

    /// Pickling: the parts travel as TOML.
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<(Bound<'py, PyAny>, (String,))> {
        Ok((py.import("rotormodes._core")?.getattr("Retention")?.getattr("from_toml")?, (self.inner.to_toml()?,)))
    }

    /// Names of the parts, in order.
    #[getter]
    fn part_names(&self) -> Vec<String> {
        self.inner.parts().iter().map(|p| p.name.clone()).collect()
    }

    fn __len__(&self) -> usize {
        self.inner.parts().len()
    }

    fn __repr__(&self) -> String {
        format!("Retention([{}])", self.part_names().join(", "))
    }
}
