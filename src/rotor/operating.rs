//! The operating point of one solve: rotor speed, collective and coning.

use std::f64::consts::PI;

use crate::error::{finite, Error, Result};

/// Highest rotor speed accepted (rpm): ten times the fastest turbomachinery
/// and orders of magnitude above any rotor blade, where `Ω²` times a blade's
/// mass is still far from overflowing (an unphysical speed is refused,
/// never solved into a numerical failure).
pub const MAX_RPM: f64 = 1e7;

/// Rotor speed, collective and coning of one solve.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Operating {
    /// Rotor speed (rpm, ≥ 0).
    pub rpm: f64,
    /// Collective pitch `θ₀` (degrees), added to the built-in twist.
    pub collective_deg: f64,
    /// Precone or steady coning `β_c` (degrees).
    pub coning_deg: f64,
}

impl Operating {
    /// At `rpm` with zero collective and coning.
    pub fn rpm(rpm: f64) -> Self {
        Operating { rpm, ..Default::default() }
    }
    /// Collective pitch `θ₀` (rad).
    pub fn collective(&self) -> f64 {
        self.collective_deg.to_radians()
    }
    /// Coning `β_c` (rad).
    pub fn coning(&self) -> f64 {
        self.coning_deg.to_radians()
    }
    /// Rotor speed in rad/s.
    pub fn omega(&self) -> f64 {
        self.rpm * PI / 30.0
    }
    /// Checks the operating point (a speed in `[0, MAX_RPM]`, coning within ±90°).
    pub fn check(&self) -> Result<()> {
        if !(self.rpm.is_finite() && (0.0..=MAX_RPM).contains(&self.rpm)) {
            return Err(Error::invalid("rpm", self.rpm, format!("a rotor speed in [0, {MAX_RPM:e}] rpm")));
        }
        finite("collective_deg", self.collective_deg)?;
        finite("coning_deg", self.coning_deg)?;
        if self.coning_deg.abs() >= 90.0 {
            return Err(Error::invalid("coning_deg", self.coning_deg, "a coning angle in (-90, 90) degrees"));
        }
        Ok(())
    }
}
