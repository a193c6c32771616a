//! The cantilever root.

use super::{unit_row, Element, Load, RootRows, Wrt};
use crate::error::Result;

super::element! {
    /// All five root DOFs held: the cantilevered blade.
    #[derive(Default)]
    pub struct Clamp: "All five root degrees of freedom held (the cantilevered blade)." {}
    example(_d) {
        Clamp {}
    }
}

impl Element for Clamp {
    super::fields!();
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
