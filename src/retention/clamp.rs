//! The cantilever root.

use serde::{Deserialize, Serialize};

use super::{unit_row, Element, Load, RootRows, Wrt};
use crate::error::Result;

/// All five root DOFs held: the cantilevered blade.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Clamp {}

impl super::Declared for Clamp {
    const DOC: &'static str = "All five root degrees of freedom held (the cantilevered blade).";
    const PARAMS: &'static [super::Param] = &[];
    fn example(_: &mut super::Draw<'_>) -> Self {
        Clamp {}
    }
}

impl Element for Clamp {
    fn params(&self) -> Vec<(&'static str, f64)> {
        vec![]
    }
    fn set(&mut self, _name: &str, _v: f64) {}
    fn validate(&self, _part: &str) -> Result<()> {
        Ok(())
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        for i in 0..5 {
            rows.add_element(part, unit_row(i), f64::INFINITY, 0.0);
        }
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// No parameters, no tension: nothing moves.
    fn d_rows(&self, _part: &str, _load: &Load, _wrt: Wrt<'_>, _rows: &mut RootRows) -> Result<()> {
        Ok(())
    }
}
