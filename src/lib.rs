//! # rotormodes
//!
//! In-vacuo dynamics of helicopter rotor blades on their root retention
//! systems, by generalized coordinates (rigid root modes plus cantilever
//! modes) with the retention added by Lagrange multipliers or as
//! pseudo-forcing, so the blade's structural matrices are never recomputed
//! when the root changes.
//!
//! ```
//! use rotormodes::{Blade, ModeCounts, Operating, Method, Retention, Rotor};
//! // Bir's uniform blade (AIAA 2009-1035), cantilevered, at rest.
//! let blade = Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], ModeCounts::default())?;
//! let rotor = Rotor::new(blade, Retention::clamped());
//! let modes = rotor.modes(&Operating::rpm(0.0), Method::Lagrange)?;
//! // First flap: 3.5160 rad/s (Wright et al. 1982, λ = 0).
//! assert!((modes.frequency()[0] - 3.5160).abs() < 1e-3);
//! # Ok::<(), rotormodes::Error>(())
//! ```

// Index loops read like the equations they implement; negated comparisons
// deliberately catch NaN.
#![allow(clippy::needless_range_loop, clippy::neg_cmp_op_on_partial_ord)]

pub mod aero;
pub mod analysis;
pub mod assembly;
pub mod batch;
pub mod blade;
pub mod eigen;
pub mod error;
pub mod ground_resonance;
pub mod hover;
mod hqr;
pub mod input;
pub mod modes;
pub mod paper;
pub mod plausibility;
pub mod quadrature;
pub mod retention;
mod roots;
pub mod rotor;

#[cfg(feature = "python")]
mod python;

pub use assembly::Method;
pub use blade::{Blade, BladeMatrices, Layout, ModeCounts, PointMass, SectionExtras, Sections};
pub use error::{Error, Result};
pub use modes::{Family, ModeKind, Modes, Shapes};
pub use retention::{AngularDof, HingeKind, PartKind, Retention};
pub use rotor::{Operating, Rotor};

/// The README's Rust example, compiled and run by `cargo test`.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
