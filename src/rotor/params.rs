//! A rotor's design parameters by name: the retention's and the blade's
//! (docs/theory.md §8, "Table scales").

use std::sync::Arc;

use super::Rotor;
use crate::blade::Blade;
use crate::error::{Error, Result};

impl Rotor {
    /// Every design parameter's name: the retention's
    /// ([`Retention::param_names`](crate::retention::Retention::param_names)) and the blade's ([`Blade::param_names`]:
    /// `blade.ei_lag_scale`, …, `blade.point_masses[k].mass`).
    pub fn param_names(&self) -> Vec<String> {
        let mut out = self.retention.param_names();
        out.extend(self.blade.param_names());
        out
    }

    /// The value of a named design parameter (retention or blade).
    pub fn param(&self, name: &str) -> Result<f64> {
        match self.blade.param(name) {
            Some(v) => Ok(v),
            None => self.retention.param(name).map_err(|_| self.unknown_param(name)),
        }
    }

    /// The SI unit of a named design parameter (retention or blade).
    pub fn param_unit(&self, name: &str) -> Result<&'static str> {
        match self.blade.param_unit(name) {
            Some(u) => Ok(u),
            None => self.retention.param_unit(name).map_err(|_| self.unknown_param(name)),
        }
    }

    /// An unknown name's error, listing every name (nearest first when shown).
    fn unknown_param(&self, name: &str) -> Error {
        let what = if name.starts_with("blade.") { "blade parameter" } else { "retention parameter" };
        Error::UnknownName { what: what.into(), name: name.into(), expected: self.param_names().join(", ") }
    }

    /// A copy with the named design parameters changed, in order: a
    /// blade's (`blade.…`, its basis rebuilt from the new tables,
    /// [`Blade::with_param`]) or the retention's (every part that has it,
    /// [`Retention::with_params`](crate::retention::Retention::with_params)). An unknown name is an error listing
    /// every name, nearest first.
    pub fn with_params(&self, changes: &[(&str, f64)]) -> Result<Rotor> {
        let mut blade: Option<Blade> = None;
        let mut retention_changes = vec![];
        for &(name, value) in changes {
            if name.starts_with("blade.") {
                let b = blade.as_ref().unwrap_or(&self.blade);
                if b.param(name).is_none() {
                    return Err(self.unknown_param(name));
                }
                blade = Some(b.with_param(name, value)?);
            } else {
                retention_changes.push((name, value));
            }
        }
        let retention = if retention_changes.is_empty() {
            self.retention.clone()
        } else {
            Arc::new(self.retention.with_params(&retention_changes).map_err(|e| match e {
                Error::UnknownName { name, .. } => self.unknown_param(&name),
                e => e,
            })?)
        };
        let cache = if blade.is_some() { Arc::default() } else { self.cache.clone() };
        let blade = blade.map(Arc::new).unwrap_or_else(|| self.blade.clone());
        Ok(Rotor { blade, retention, cache, operating: self.operating })
    }
}
