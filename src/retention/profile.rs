//! A flexbeam's section property along its span: one value, or one value
//! per station.

use serde::{Deserialize, Serialize};

use super::Field;
use crate::error::{Error, Result};

/// A section property: one value along the whole span, or one value per
/// span station (linearly interpolated between stations).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Profile {
    /// The same value at every station.
    Uniform(f64),
    /// One value per station of [`Flexbeam::span`](super::Flexbeam::span).
    Stations(Vec<f64>),
}

impl Default for Profile {
    fn default() -> Self {
        Profile::Uniform(0.0)
    }
}

impl From<f64> for Profile {
    fn from(x: f64) -> Self {
        Profile::Uniform(x)
    }
}

impl From<Vec<f64>> for Profile {
    fn from(x: Vec<f64>) -> Self {
        Profile::Stations(x)
    }
}

impl Profile {
    /// The value at station `i`.
    pub fn at(&self, i: usize) -> f64 {
        match self {
            Profile::Uniform(x) => *x,
            Profile::Stations(v) => v[i],
        }
    }
    /// Every value times `s`.
    pub fn scaled(&self, s: f64) -> Profile {
        match self {
            Profile::Uniform(x) => Profile::Uniform(x * s),
            Profile::Stations(v) => Profile::Stations(v.iter().map(|x| x * s).collect()),
        }
    }
    /// The smallest value along the span.
    pub(super) fn min(&self) -> f64 {
        match self {
            Profile::Uniform(x) => *x,
            Profile::Stations(v) => v.iter().copied().fold(f64::INFINITY, f64::min),
        }
    }
    pub(super) fn values(&self) -> Vec<f64> {
        match self {
            Profile::Uniform(x) => vec![*x],
            Profile::Stations(v) => v.clone(),
        }
    }
    pub(super) fn is_zero(&self) -> bool {
        self.values().iter().all(|&x| x == 0.0)
    }
    /// Checks the length against `n` stations and each value with `check`.
    pub(super) fn check(&self, part: &str, name: &str, n: usize, check: fn(&str, f64) -> Result<()>) -> Result<()> {
        if let Profile::Stations(v) = self {
            if v.len() != n {
                return Err(Error::invalid(
                    Field(part, name),
                    format!("{} values", v.len()),
                    format!("a number or one value per span station ({n})"),
                ));
            }
            for (i, &x) in v.iter().enumerate() {
                check(&format!("{part}.{name}[{i}]"), x)?;
            }
            Ok(())
        } else {
            check(&format!("{part}.{name}"), self.at(0))
        }
    }
}
