//! Analyses on top of single solves: tracking (Campbell diagrams, sweeps),
//! direct divergence, the paper's derived quantities and rigid-blade
//! references (Eqs. 12, 13, 15), and convergence studies.

use crate::error::Result;

mod convergence;
mod divergence;
pub(crate) mod energy;
mod placement;
mod references;
pub mod sensitivity;
mod solve_for;
pub(crate) mod tracking;

pub use convergence::convergence;
pub use divergence::{divergence, Divergence};
pub use energy::{EnergyByPart, BLADE_CENTRIFUGAL, BLADE_ELASTIC, DISSIPATION_FLOOR};
pub use placement::{placement, Crossing, NearMiss, Placement, Refiner, DEFAULT_MARGIN};
pub use references::{
    effective_alpha2, effective_delta3, first_of, lag_sdof_ratio, restraint_ratios, rigid_divergence_2dof,
    rigid_divergence_rpm, rigid_lag_sdof, root_stiffness, Coupling,
};
pub use sensitivity::{Sensitivities, Validity};
pub use solve_for::{Solved, Target};
pub use tracking::{assign, campbell, mac, sweep, with_param, Tracked, OPERATING_PARAMS};

/// Largest `n_modes` the analyses accept: more than any rotor has (a blade
/// has at most `3 × MAX_MODES_PER_FAMILY + 5` coordinates).
pub const MAX_N_MODES: usize = 1000;

/// Checks a requested number of modes (`1..=MAX_N_MODES`).
pub fn check_n_modes(n_modes: usize) -> Result<()> {
    if (1..=MAX_N_MODES).contains(&n_modes) {
        Ok(())
    } else {
        Err(crate::error::Error::invalid("n_modes", n_modes, format!("between 1 and {MAX_N_MODES} modes")))
    }
}

/// rpm from rad/s.
#[inline]
pub fn rpm_of(omega: f64) -> f64 {
    omega * 30.0 / std::f64::consts::PI
}
