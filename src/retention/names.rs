//! Design parameters by name: bare Table-1 names and `part.param`.

use super::{Part, PartKind, Retention};
use crate::error::{Error, Result};

impl Retention {
    /// Names of every design parameter: the bare Table-1 names of the named
    /// helpers (`k_c`, `delta3_deg`, `h`, `k_y`, `length_f`, …) and
    /// `part.key` for all, spelt as the builder and the input file spell
    /// the key (`flexstrap.length`; `flexstrap.length_f`, the Table-1
    /// spelling, is accepted too).
    pub fn param_names(&self) -> Vec<String> {
        let mut out = Vec::new();
        for p in &self.parts {
            for (n, _) in p.kind.element().params() {
                if p.kind.element().shares(n) {
                    out.push(n.to_string());
                }
                out.push(format!("{}.{}", p.name, input_key(p, n)));
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// The SI unit of a named design parameter, from its element's
    /// declaration (`"1"`: dimensionless, as every `*_scale` is; `"deg"`
    /// where the name says so).
    pub fn param_unit(&self, name: &str) -> Result<&'static str> {
        for p in &self.parts {
            for (n, _) in p.kind.element().params() {
                if matches_name(p, n, name) {
                    let declared = PartKind::entry(p.kind.type_name())
                        .and_then(|e| e.params.iter().find(|q| q.design.contains(&n)));
                    // A table's scale (`ei_lag_scale`) is dimensionless.
                    if n.ends_with("_scale") {
                        return Ok("1");
                    }
                    return Ok(declared.map_or("1", |q| q.unit));
                }
            }
        }
        Err(self.unknown(name))
    }

    /// The value of a named parameter (the first part that has it).
    pub fn param(&self, name: &str) -> Result<f64> {
        for p in &self.parts {
            for (n, v) in p.kind.element().params() {
                if matches_name(p, n, name) {
                    return Ok(v);
                }
            }
        }
        Err(self.unknown(name))
    }

    /// The values of a named parameter in every part it addresses (more
    /// than one for a bare name several parts share).
    pub fn param_values(&self, name: &str) -> Vec<f64> {
        let mut out = Vec::new();
        for p in &self.parts {
            for (n, v) in p.kind.element().params() {
                if matches_name(p, n, name) {
                    out.push(v);
                }
            }
        }
        out
    }

    pub(super) fn unknown(&self, name: &str) -> Error {
        Error::UnknownName {
            what: "retention parameter".into(),
            name: name.into(),
            expected: self.param_names().join(", "),
        }
    }

    /// A copy with the named parameters changed in every part that has
    /// them; an unknown name is an error.
    pub fn with_params(&self, changes: &[(&str, f64)]) -> Result<Retention> {
        let mut out = self.clone();
        for &(name, value) in changes {
            let mut hit = false;
            for p in out.parts.iter_mut() {
                let names: Vec<&str> = p.kind.element().params().iter().map(|x| x.0).collect();
                for n in names {
                    if matches_name(p, n, name) {
                        p.kind.element_mut().set(n, value);
                        hit = true;
                    }
                }
            }
            if !hit {
                return Err(self.unknown(name));
            }
        }
        for p in &out.parts {
            p.kind.element().validate(&p.name)?;
        }
        Ok(out)
    }
}

pub(super) fn matches_name(p: &Part, param: &str, name: &str) -> bool {
    if p.kind.element().shares(param) && name == param {
        return true;
    }
    let own = name.strip_prefix(p.name.as_str()).and_then(|r| r.strip_prefix('.'));
    own == Some(param) || own == Some(input_key(p, param))
}

/// The builder's argument and the input file's key that gives the design
/// parameter `param` of `p` (`length` for a flexstrap's `length_f`); a key
/// with several components (a point's `k_x`, …) or none declared is the
/// parameter's own name.
pub(crate) fn input_key<'a>(p: &Part, param: &'a str) -> &'a str {
    declared_key(p.kind.declared(), param)
}

/// [`input_key`] from an element's declaration.
pub(crate) fn declared_key<'a>(declared: &[super::Param], param: &'a str) -> &'a str {
    declared.iter().find(|q| q.design == [param]).map_or(param, |q| q.name)
}

/// The design parameters of a part, by name.
pub fn params(kind: &PartKind) -> Vec<(&'static str, f64)> {
    kind.element().params()
}
