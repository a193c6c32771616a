//! Analyses on top of single solves: tracking (Campbell diagrams, sweeps),
//! direct divergence, the paper's derived quantities and rigid-blade
//! references (Eqs. 12, 13, 15), and convergence studies.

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
pub use placement::{placement, Crossing, NearMiss, Placement, Refiner};
pub use references::{
    effective_alpha2, effective_delta3, first_of, lag_sdof_ratio, restraint_ratios, rigid_divergence_2dof,
    rigid_divergence_rpm, rigid_lag_sdof, root_stiffness, Coupling,
};
pub use sensitivity::{Sensitivities, Validity};
pub use solve_for::{Solved, Target};
pub use tracking::{assign, campbell, mac, sweep, with_param, Tracked, OPERATING_PARAMS};

/// rpm from rad/s.
#[inline]
pub fn rpm_of(omega: f64) -> f64 {
    omega * 30.0 / std::f64::consts::PI
}
