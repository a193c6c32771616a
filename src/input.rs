//! The TOML input format: blade, retention and operating state in one file
//! a user can keep in version control. `docs/input-format.md` documents it;
//! `examples/*.toml` holds the paper's cases.
//!
//! ```toml
//! [blade]
//! radius = 6.096        # m
//! attachment = 1.6383   # m
//! modes = [4, 4, 2]     # shapes per family: lag, flap, torsion
//! basis = "cantilever"  # or "enriched" (with reference_rpm = 400.0 and, to fix
//!                       # them, reference_collective_deg, reference_coning_deg)
//! [blade.frequencies]   # or [blade.uniform] or [blade.sections]
//! mass = 14.34
//! i_yy = 0.008421
//! i_zz = 0.1768
//! lag_rad_s = 33.1
//! flap_rad_s = 7.2
//! torsion_rad_s = 160.4
//!
//! [operating]
//! rpm = 286.0
//!
//! [[retention]]
//! type = "root_springs"
//! k_y = inf
//! k_z = inf
//! k_theta = 38040.0
//! ```

use serde::{Deserialize, Serialize};

use crate::blade::{Basis, Blade, ModeCounts, PointMass, SectionExtras, Sections};
use crate::error::{Error, Result};
use crate::retention::{PartKind, Retention};
use crate::rotor::{Operating, Rotor};

#[derive(Debug, Clone, Serialize)]
struct FileSpec<'a> {
    blade: BladeSpec,
    #[serde(skip_serializing_if = "Option::is_none")]
    operating: Option<OperatingSpec>,
    retention: Vec<PartOut<'a>>,
}

/// As read: retention entries stay raw until their `type` picks a struct,
/// so every error can name its key path.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct FileIn {
    blade: BladeSpec,
    #[serde(default)]
    operating: Option<OperatingSpec>,
    #[serde(default)]
    retention: Vec<toml::Value>,
    /// Read by [`crate::aero::Aerodynamics::from_toml`].
    #[serde(default)]
    aerodynamics: Option<toml::Value>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct BladeSpec {
    radius: f64,
    attachment: f64,
    #[serde(default = "default_modes")]
    modes: [usize; 3],
    #[serde(default, skip_serializing_if = "Option::is_none")]
    basis: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    reference_rpm: Option<f64>,
    /// The enriched basis's fixed reference collective and coning (deg);
    /// absent: the shapes are built at `[operating]` (docs/theory.md §2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    reference_collective_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    reference_coning_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    uniform: Option<UniformSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    frequencies: Option<FrequencySpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    sections: Option<SectionSpec>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    point_masses: Vec<PointMassSpec>,
}

fn default_modes() -> [usize; 3] {
    [4, 4, 2]
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct UniformSpec {
    mass: f64,
    i_yy: f64,
    i_zz: f64,
    ei_flap: f64,
    ei_lag: f64,
    gj: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cg_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    tension_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shear_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ea: Option<f64>,
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct FrequencySpec {
    mass: f64,
    i_yy: f64,
    i_zz: f64,
    lag_rad_s: f64,
    flap_rad_s: f64,
    torsion_rad_s: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cg_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    tension_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shear_offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ea: Option<f64>,
}

/// The section offsets and axial stiffness of a uniform blade (one value each).
fn scalar_extras(cg: Option<f64>, tension: Option<f64>, shear: Option<f64>, ea: Option<f64>) -> SectionExtras {
    let one = |x: Option<f64>| x.map_or_else(Vec::new, |v| vec![v]);
    SectionExtras {
        cg_offset: one(cg),
        tension_offset: one(tension),
        shear_offset: one(shear),
        ea: one(ea),
        inertia_twist_deg: vec![],
    }
}

/// A section column: one number (every station) or one per station.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(untagged)]
enum Column {
    One(f64),
    Table(Vec<f64>),
}

impl Column {
    fn values(c: &Option<Column>) -> Vec<f64> {
        match c {
            None => vec![],
            Some(Column::One(x)) => vec![*x],
            Some(Column::Table(v)) => v.clone(),
        }
    }
    /// `None` where the column is its default everywhere.
    fn written(v: &[f64], default: impl Fn(usize) -> f64) -> Option<Column> {
        if v.iter().enumerate().all(|(i, &x)| x == default(i) || (x.is_infinite() && default(i).is_infinite())) {
            None
        } else {
            Some(Column::Table(v.to_vec()))
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct SectionSpec {
    span: Vec<f64>,
    mass: Vec<f64>,
    i_yy: Vec<f64>,
    i_zz: Vec<f64>,
    ei_flap: Vec<f64>,
    ei_lag: Vec<f64>,
    gj: Vec<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    twist_deg: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    cg_offset: Option<Column>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    tension_offset: Option<Column>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    shear_offset: Option<Column>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    ea: Option<Column>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    inertia_twist_deg: Option<Column>,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}
fn is_zero3(x: &[f64; 3]) -> bool {
    x.iter().all(|&v| v == 0.0)
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct PointMassSpec {
    s: f64,
    mass: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    chordwise: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    normal: f64,
    #[serde(default, skip_serializing_if = "is_zero")]
    axial: f64,
    #[serde(default, skip_serializing_if = "is_zero3")]
    inertia: [f64; 3],
}

#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct OperatingSpec {
    #[serde(default)]
    rpm: f64,
    #[serde(default)]
    collective_deg: f64,
    #[serde(default)]
    coning_deg: f64,
}

/// One `[[retention]]` table as written: its name, then the element with its
/// `type` tag (the element types are the schema; docs/input-format.md).
#[derive(Debug, Clone, Serialize)]
struct PartOut<'a> {
    name: &'a str,
    #[serde(flatten)]
    kind: &'a PartKind,
}

/// Reads one `[[retention]]` table: `name` (optional), then the element its
/// `type` names; a bad key is reported with its path within the table.
fn part_from_value(v: toml::Value) -> std::result::Result<(Option<String>, PartKind), (String, String)> {
    let toml::Value::Table(mut t) = v else { return Err((String::new(), "expected a table".into())) };
    let name = match t.remove("name") {
        Some(toml::Value::String(s)) => Some(s),
        Some(other) => return Err(("name".into(), format!("expected a string, got {}", other.type_str()))),
        None => None,
    };
    let ty = match t.remove("type") {
        Some(toml::Value::String(s)) => s,
        Some(other) => return Err(("type".into(), format!("expected a string, got {}", other.type_str()))),
        None => return Err(("type".into(), format!("missing `type` (one of: {})", PartKind::TYPES.join(", ")))),
    };
    let kind = part_of_type(&ty, t).map_err(|e| match e {
        Error::Input { field, message, .. } => (field, message),
        other => (String::new(), other.to_string()),
    })?;
    Ok((name, kind))
}

/// The element of input file `type` `ty` from its parameters by name (a
/// `[[retention]]` table without `type` and `name`): the one reader of an
/// element's parameters, for the input file and the generic builder.
pub(crate) fn part_of_type(ty: &str, t: toml::Table) -> Result<PartKind> {
    PartKind::from_table(ty, t).map_err(|(path, msg)| Error::input(path, with_hint(&msg), None))
}

/// A serde message with a "did you mean" for an unknown field or variant:
/// serde writes "unknown field `x`, expected one of `a`, `b`".
fn with_hint(msg: &str) -> String {
    let quoted: Vec<&str> = msg.split('`').skip(1).step_by(2).collect();
    if (msg.starts_with("unknown field") || msg.starts_with("unknown variant")) && quoted.len() > 1 {
        format!("{msg}{}", crate::error::did_you_mean(quoted[0], &quoted[1..]))
    } else {
        msg.to_string()
    }
}

/// The parsed document with its spans, for the line of any key path.
pub(crate) struct Located<'t> {
    text: &'t str,
    doc: Option<toml::Spanned<toml::de::DeTable<'t>>>,
}

impl<'t> Located<'t> {
    pub(crate) fn new(text: &'t str) -> Self {
        Located { text, doc: toml::de::DeTable::parse(text).ok() }
    }

    /// The 1-based line of a key path (`blade.mass[3]`, `retention[2].k_c`):
    /// of its value, or of the nearest enclosing key or table that exists
    /// (a missing key is reported at its table).
    pub(crate) fn line(&self, path: &str) -> Option<usize> {
        use toml::de::DeValue;
        let doc = self.doc.as_ref()?;
        let mut span = doc.span();
        let mut here: Option<&DeValue<'_>>;
        let mut table = Some(doc.get_ref());
        for seg in path.split('.').filter(|s| !s.is_empty()) {
            let (key, rest) = seg.split_once('[').map_or((seg, ""), |(k, r)| (k, r));
            let Some(t) = table else { break };
            // A key of a sub-table answers for its table (`blade.mass` is in
            // `[blade.uniform]` or `[blade.sections]`).
            let sub = || {
                t.values().find_map(|v| match v.get_ref() {
                    DeValue::Table(st) => st.get(key),
                    _ => None,
                })
            };
            let Some(v) = t.get(key).or_else(sub) else { break };
            span = v.span();
            here = Some(v.get_ref());
            for idx in rest.split('[').map(|i| i.trim_end_matches(']')).filter(|i| !i.is_empty()) {
                let Ok(i) = idx.parse::<usize>() else { break };
                match here {
                    Some(DeValue::Array(a)) if i < a.len() => {
                        span = a[i].span();
                        here = Some(a[i].get_ref());
                    }
                    _ => break,
                }
            }
            table = match here {
                Some(DeValue::Table(t)) => Some(t),
                _ => None,
            };
        }
        Some(1 + self.text[..span.start.min(self.text.len())].matches('\n').count())
    }

    /// `e` with its field prefixed by `prefix` and its line found.
    pub(crate) fn locate(&self, e: Error, prefix: &str) -> Error {
        match e {
            Error::InvalidValue { field, value, expected, .. } => {
                let field = format!("{prefix}{field}");
                let line = self.line(&field);
                Error::InvalidValue { field, value, expected, line }
            }
            Error::Input { field, message, line } => {
                let field = format!("{prefix}{field}");
                let line = line.or_else(|| self.line(&field));
                Error::Input { field, message, line }
            }
            other => other,
        }
    }
}

/// Deserializes a whole file, errors with their key path and line.
pub(crate) fn parse<T: serde::de::DeserializeOwned>(text: &str) -> Result<T> {
    let de = toml::Deserializer::parse(text).map_err(|e| {
        let line = e.span().map(|s| 1 + text[..s.start.min(text.len())].matches('\n').count());
        Error::input("", format!("TOML syntax: {}", e.message().trim()), line)
    })?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        let inner = e.into_inner();
        let line = inner.span().map(|s| 1 + text[..s.start.min(text.len())].matches('\n').count());
        let line = line.or_else(|| Located::new(text).line(&path));
        Error::input(path, with_hint(inner.message().trim()), line)
    })
}

/// Reads the `[[retention]]` tables of a file into a retention, each error
/// with its `retention[i].key` path and line.
fn read_parts(parts: Vec<toml::Value>, at: &Located<'_>) -> Result<Retention> {
    let mut retention = Retention::free();
    for (i, v) in parts.into_iter().enumerate() {
        let prefix = format!("retention[{i}].");
        let (name, kind) =
            part_from_value(v).map_err(|(path, msg)| at.locate(Error::input(path, msg, None), &prefix))?;
        retention.add(name.as_deref(), kind).map_err(|e| match e {
            // Validation names `part.param`: keep the param.
            Error::InvalidValue { field, value, expected, line } => {
                let param = field.rsplit('.').next().unwrap_or(&field).to_string();
                at.locate(Error::InvalidValue { field: param, value, expected, line }, &prefix)
            }
            other => at.locate(other, &prefix),
        })?;
    }
    Ok(retention)
}

impl Rotor {
    /// Reads a rotor (blade, retention, default operating point) from TOML.
    /// Errors carry the key path and line.
    pub fn from_toml(text: &str) -> Result<Rotor> {
        let spec: FileIn = parse(text)?;
        let at = Located::new(text);
        if spec.aerodynamics.is_some() {
            crate::aero::Aerodynamics::from_toml(text)?;
        }
        let b = spec.blade;
        let modes = ModeCounts::new(b.modes[0], b.modes[1], b.modes[2]);
        let masses: Vec<PointMass> = b
            .point_masses
            .iter()
            .map(|p| PointMass {
                s: p.s,
                mass: p.mass,
                chordwise: p.chordwise,
                normal: p.normal,
                axial: p.axial,
                inertia: p.inertia,
            })
            .collect();
        let given = [b.uniform.is_some(), b.frequencies.is_some(), b.sections.is_some()].iter().filter(|x| **x).count();
        if given != 1 {
            return Err(Error::input(
                "blade",
                format!("needs exactly one of [blade.uniform], [blade.frequencies], [blade.sections] (found {given})"),
                at.line("blade"),
            ));
        }
        let name = b.basis.as_deref().unwrap_or(Basis::default().name());
        let basis = Basis::parse_at(name, b.reference_rpm, b.reference_collective_deg, b.reference_coning_deg)
            .map_err(|e| at.locate(e, "blade."))?;
        let length = b.radius - b.attachment;
        let (sections, extras) = if let Some(u) = b.uniform {
            (
                Sections::uniform(length, u.mass, u.i_yy, u.i_zz, u.ei_flap, u.ei_lag, u.gj),
                scalar_extras(u.cg_offset, u.tension_offset, u.shear_offset, u.ea),
            )
        } else if let Some(f) = b.frequencies {
            let sec =
                Sections::from_frequencies(length, f.mass, f.i_yy, f.i_zz, f.lag_rad_s, f.flap_rad_s, f.torsion_rad_s)
                    .map_err(|e| at.locate(e, "blade."))?;
            (sec, scalar_extras(f.cg_offset, f.tension_offset, f.shear_offset, f.ea))
        } else {
            let s = b.sections.ok_or_else(|| Error::input("blade.sections", "missing", at.line("blade")))?;
            let n = s.span.len();
            let extras = SectionExtras {
                cg_offset: Column::values(&s.cg_offset),
                tension_offset: Column::values(&s.tension_offset),
                shear_offset: Column::values(&s.shear_offset),
                ea: Column::values(&s.ea),
                inertia_twist_deg: Column::values(&s.inertia_twist_deg),
            };
            let sec = Sections {
                span: s.span,
                mass: s.mass,
                i_yy: s.i_yy,
                i_zz: s.i_zz,
                ei_flap: s.ei_flap,
                ei_lag: s.ei_lag,
                gj: s.gj,
                twist_deg: s.twist_deg.unwrap_or_else(|| vec![0.0; n]),
            };
            (sec, extras)
        };
        let blade = Blade::from_parts(b.radius, b.attachment, sections, extras, masses, modes, basis)
            .map_err(|e| at.locate(e, "blade."))?;
        let retention = read_parts(spec.retention, &at)?;
        retention.check_blade(&blade)?;
        let mut rotor = Rotor::new(blade, retention);
        if let Some(o) = spec.operating {
            let op = Operating { rpm: o.rpm, collective_deg: o.collective_deg, coning_deg: o.coning_deg };
            op.check().map_err(|e| at.locate(e, "operating."))?;
            rotor = rotor.with_operating(op);
        }
        Ok(rotor)
    }

    /// Writes the rotor as TOML (the blade as its section table, every
    /// retention part with all its parameters, the default operating point):
    /// `Rotor::from_toml(&r.to_toml())` rebuilds the same rotor.
    pub fn to_toml(&self) -> Result<String> {
        let b = self.blade();
        let m = b.modes();
        let s = b.sections();
        let x = b.extras();
        let spec = FileSpec {
            blade: BladeSpec {
                radius: b.radius(),
                attachment: b.attachment(),
                modes: [m.lag, m.flap, m.torsion],
                basis: Some(b.basis().name().into()),
                reference_rpm: b.basis().reference_rpm(),
                reference_collective_deg: b.basis().reference_collective_deg(),
                reference_coning_deg: b.basis().reference_coning_deg(),
                uniform: None,
                frequencies: None,
                sections: Some(SectionSpec {
                    span: s.span.clone(),
                    mass: s.mass.clone(),
                    i_yy: s.i_yy.clone(),
                    i_zz: s.i_zz.clone(),
                    ei_flap: s.ei_flap.clone(),
                    ei_lag: s.ei_lag.clone(),
                    gj: s.gj.clone(),
                    twist_deg: Some(s.twist_deg.clone()),
                    cg_offset: Column::written(&x.cg_offset, |_| 0.0),
                    tension_offset: Column::written(&x.tension_offset, |_| 0.0),
                    shear_offset: Column::written(&x.shear_offset, |_| 0.0),
                    ea: Column::written(&x.ea, |_| f64::INFINITY),
                    inertia_twist_deg: Column::written(&x.inertia_twist_deg, |i| s.twist_deg[i]),
                }),
                point_masses: b
                    .masses()
                    .iter()
                    .map(|p| PointMassSpec {
                        s: p.s,
                        mass: p.mass,
                        chordwise: p.chordwise,
                        normal: p.normal,
                        axial: p.axial,
                        inertia: p.inertia,
                    })
                    .collect(),
            },
            operating: self.operating().map(|o| OperatingSpec {
                rpm: o.rpm,
                collective_deg: o.collective_deg,
                coning_deg: o.coning_deg,
            }),
            retention: self.retention().parts().iter().map(|p| PartOut { name: &p.name, kind: &p.kind }).collect(),
        };
        toml::to_string(&spec).map_err(|e| Error::input("", format!("TOML: {e}"), None))
    }
}

#[derive(Debug, Clone, Serialize)]
struct PartsOut<'a> {
    retention: Vec<PartOut<'a>>,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
struct PartsIn {
    #[serde(default)]
    retention: Vec<toml::Value>,
}

impl Retention {
    /// The retention alone as TOML (`[[retention]]` tables, as in an input
    /// file); [`Retention::from_toml`] reads it back to the same parts.
    pub fn to_toml(&self) -> Result<String> {
        let out =
            PartsOut { retention: self.parts().iter().map(|p| PartOut { name: &p.name, kind: &p.kind }).collect() };
        toml::to_string(&out).map_err(|e| Error::input("", format!("TOML: {e}"), None))
    }

    /// Reads `[[retention]]` tables (see [`Retention::to_toml`]).
    pub fn from_toml(text: &str) -> Result<Retention> {
        let spec: PartsIn = parse(text)?;
        read_parts(spec.retention, &Located::new(text))
    }
}
