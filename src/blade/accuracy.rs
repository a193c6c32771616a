//! An error estimate of the lowest modes at a given basis, from a richer
//! one (docs/theory.md §2, "Accuracy of the basis").

use super::{Basis, Blade, ModeCounts, MAX_MODES_PER_FAMILY};
use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::retention::Retention;
use crate::rotor::{Operating, Rotor};

/// Estimated error of the lowest modes of a blade's basis: the difference
/// to the same blade, retention and operating point with a richer basis.
#[derive(Debug, Clone, PartialEq)]
pub struct Accuracy {
    /// The basis checked.
    pub modes: ModeCounts,
    /// The richer basis compared with.
    pub richer: ModeCounts,
    /// Natural frequencies at `modes` (rad/s).
    pub frequency: Vec<f64>,
    /// Natural frequencies at `richer` (rad/s).
    pub reference: Vec<f64>,
    /// Damping ratios at `modes`.
    pub damping_ratio: Vec<f64>,
    /// Damping ratios at `richer`.
    pub reference_damping_ratio: Vec<f64>,
    /// Where the solve is far from the point the basis's shapes were built
    /// at ([`Blade::reference_point`]): one line each, with the estimated
    /// error (docs/theory.md §2, "The enriched basis at the operating
    /// point"). Empty for the cantilever basis.
    pub warnings: Vec<String>,
}

/// Collective or coning (degrees) farther than this from the enriched
/// basis's reference point is "far" for [`Blade::accuracy`]'s warning.
pub const FAR_ANGLE_DEG: f64 = 1.0;

/// Rotor speed above this multiple of the enriched basis's reference speed
/// is "far" for [`Blade::accuracy`]'s warning.
pub const FAR_SPEED_RATIO: f64 = 1.25;

impl Accuracy {
    /// Relative frequency error estimate of each mode, `|ω − ω_ref| / ω_ref`.
    pub fn frequency_error(&self) -> Vec<f64> {
        self.frequency.iter().zip(&self.reference).map(|(f, r)| (f - r).abs() / r).collect()
    }
    /// Absolute damping-ratio error estimate of each mode.
    pub fn damping_error(&self) -> Vec<f64> {
        self.damping_ratio.iter().zip(&self.reference_damping_ratio).map(|(z, r)| (z - r).abs()).collect()
    }
    /// The largest relative frequency error estimate.
    pub fn worst_frequency_error(&self) -> f64 {
        self.frequency_error().into_iter().fold(0.0, f64::max)
    }
    /// The largest absolute damping-ratio error estimate.
    pub fn worst_damping_error(&self) -> f64 {
        self.damping_error().into_iter().fold(0.0, f64::max)
    }
}

impl Blade {
    /// The richer basis [`Blade::accuracy`] compares with: twice the shapes
    /// per family plus two (at most [`MAX_MODES_PER_FAMILY`]).
    pub fn richer_modes(&self) -> ModeCounts {
        let up = |n: usize| (2 * n + 2).min(MAX_MODES_PER_FAMILY);
        ModeCounts::new(up(self.modes.lag), up(self.modes.flap), up(self.modes.torsion))
    }

    /// Error estimate of the lowest `n_modes` natural frequencies and
    /// damping ratios of this blade on `retention` at `op`: this basis
    /// against [`Blade::richer_modes`] of the same kind, modes compared in
    /// order of frequency.
    pub fn accuracy(&self, retention: &Retention, op: &Operating, n_modes: usize) -> Result<Accuracy> {
        if n_modes == 0 {
            return Err(Error::invalid("n_modes", n_modes, "at least 1"));
        }
        let richer = self.richer_modes();
        let solve = |blade: Blade| -> Result<(Vec<f64>, Vec<f64>)> {
            let m = Rotor::new(blade, retention.clone()).solve(op, Method::Lagrange, false)?;
            let (f, z) = (m.frequency(), m.damping_ratio());
            if f.len() < n_modes {
                return Err(Error::invalid("n_modes", n_modes, format!("at most {} modes", f.len())));
            }
            Ok((f[..n_modes].to_vec(), z[..n_modes].to_vec()))
        };
        let (frequency, damping_ratio) = solve(self.clone())?;
        let (reference, reference_damping_ratio) = solve(self.with_modes(richer)?)?;
        let mut acc = Accuracy {
            modes: self.modes,
            richer,
            frequency,
            reference,
            damping_ratio,
            reference_damping_ratio,
            warnings: Vec::new(),
        };
        if let Some(at) = self.reference_point() {
            let mut far = Vec::new();
            if (op.collective_deg - at.collective_deg).abs() > FAR_ANGLE_DEG {
                far.push(format!("collective {}° (shapes at {}°)", op.collective_deg, at.collective_deg));
            }
            if (op.coning_deg - at.coning_deg).abs() > FAR_ANGLE_DEG {
                far.push(format!("coning {}° (shapes at {}°)", op.coning_deg, at.coning_deg));
            }
            if op.rpm > FAR_SPEED_RATIO * at.rpm {
                far.push(format!("{} rpm (shapes at {} rpm)", op.rpm, at.rpm));
            }
            if !far.is_empty() {
                acc.warnings.push(format!(
                    "the solve is far from the enriched basis's reference point: {}; estimated error {:.1e} \
                     (frequency, relative), {:.1e} (damping ratio); build the shapes there \
                     (the rotor's operating point, or reference_collective_deg / reference_coning_deg)",
                    far.join(", "),
                    acc.worst_frequency_error(),
                    acc.worst_damping_error()
                ));
            }
        }
        Ok(acc)
    }

    /// The operating point the enriched shapes were built at (reference
    /// speed, collective and coning; docs/theory.md §2); `None` for the
    /// cantilever basis.
    pub fn reference_point(&self) -> Option<Operating> {
        match self.reference_basis() {
            Basis::Cantilever => None,
            Basis::Enriched { reference_rpm, reference_collective_deg, reference_coning_deg } => Some(Operating {
                rpm: reference_rpm,
                collective_deg: reference_collective_deg.unwrap_or(0.0),
                coning_deg: reference_coning_deg.unwrap_or(0.0),
            }),
        }
    }
}
