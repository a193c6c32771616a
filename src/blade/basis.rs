//! The blade's discretization: the mode counts per family and the shape
//! functions' basis (docs/theory.md §2).

use crate::error::{positive, Error, Result};

/// Number of shapes per family, in the paper's order (lag, flap, torsion).
/// The paper uses `(4, 4, 2)`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ModeCounts {
    /// Lag (in-plane) bending shapes.
    pub lag: usize,
    /// Flap (out-of-plane) bending shapes.
    pub flap: usize,
    /// Torsion shapes.
    pub torsion: usize,
}

impl Default for ModeCounts {
    fn default() -> Self {
        ModeCounts { lag: 4, flap: 4, torsion: 2 }
    }
}

/// Largest number of shapes accepted per family.
pub const MAX_MODES_PER_FAMILY: usize = 100;

impl ModeCounts {
    /// `(lag, flap, torsion)`.
    pub fn new(lag: usize, flap: usize, torsion: usize) -> Self {
        ModeCounts { lag, flap, torsion }
    }

    pub(super) fn validate(&self) -> Result<()> {
        for (name, n) in [("modes.lag", self.lag), ("modes.flap", self.flap), ("modes.torsion", self.torsion)] {
            if n == 0 || n > MAX_MODES_PER_FAMILY {
                return Err(Error::invalid(name, n, format!("between 1 and {MAX_MODES_PER_FAMILY} shapes")));
            }
        }
        Ok(())
    }

    /// Size of the coordinate vector, `N = lag + flap + torsion + 5`.
    pub fn n_dof(&self) -> usize {
        self.lag + self.flap + self.torsion + 5
    }
}

/// Default reference speed of the enriched basis (rpm): measured best over
/// the 0-400 rpm range the paper's cases are studied over (docs/theory.md
/// §2, "The enriched basis").
pub const DEFAULT_REFERENCE_RPM: f64 = 350.0;

/// The shape functions of each family (docs/theory.md §2). They depend on
/// the blade and, for the enriched basis, on a reference operating point
/// (speed, collective, coning); never on the retention.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Basis {
    /// The paper's: the first `n` nonrotating cantilever modes per family
    /// (the default).
    #[default]
    Cantilever,
    /// Per bending family the cantilever modes `1 … n−2` and the first two
    /// rotating clamped-blade modes at `reference_rpm`; for torsion the
    /// cantilever modes `1 … n−1` and the static twist under the torque
    /// `I_p(s)` of a unit root pitch (one torsion shape: the first
    /// cantilever mode); mass-orthonormal Ritz vectors. The bending shapes
    /// are built at the section pitch `θ₀ + θ_tw` and the coning of the
    /// reference point (coupled lag-flap shapes wherever that pitch is not
    /// zero).
    Enriched {
        /// Rotor speed of the rotating clamped-blade modes (rpm, > 0).
        reference_rpm: f64,
        /// Collective pitch the shapes are built at (degrees); `None`: the
        /// rotor's operating collective (zero for a blade alone), see
        /// [`crate::Rotor::with_operating`].
        reference_collective_deg: Option<f64>,
        /// Coning the shapes are built at (degrees); `None`: the rotor's
        /// operating coning (zero for a blade alone).
        reference_coning_deg: Option<f64>,
    },
}

impl Basis {
    /// The enriched basis at [`DEFAULT_REFERENCE_RPM`], built at the
    /// rotor's operating collective and coning.
    pub fn enriched() -> Basis {
        Basis::enriched_at(DEFAULT_REFERENCE_RPM)
    }

    /// The enriched basis at `reference_rpm`, built at the rotor's
    /// operating collective and coning.
    pub fn enriched_at(reference_rpm: f64) -> Basis {
        Basis::Enriched { reference_rpm, reference_collective_deg: None, reference_coning_deg: None }
    }

    /// From a name (`"cantilever"` or `"enriched"`) and an optional
    /// reference speed (rpm; enriched only, default [`DEFAULT_REFERENCE_RPM`]).
    pub fn parse(name: &str, reference_rpm: Option<f64>) -> Result<Basis> {
        Basis::parse_at(name, reference_rpm, None, None)
    }

    /// As [`Basis::parse`] with the reference collective and coning
    /// (degrees; enriched only, default the rotor's operating point).
    pub fn parse_at(
        name: &str,
        reference_rpm: Option<f64>,
        reference_collective_deg: Option<f64>,
        reference_coning_deg: Option<f64>,
    ) -> Result<Basis> {
        let basis = match name {
            "cantilever" => {
                for (field, v) in [
                    ("reference_rpm", reference_rpm),
                    ("reference_collective_deg", reference_collective_deg),
                    ("reference_coning_deg", reference_coning_deg),
                ] {
                    if let Some(v) = v {
                        return Err(Error::invalid(field, v, "only with basis = \"enriched\""));
                    }
                }
                Basis::Cantilever
            }
            "enriched" => Basis::Enriched {
                reference_rpm: reference_rpm.unwrap_or(DEFAULT_REFERENCE_RPM),
                reference_collective_deg,
                reference_coning_deg,
            },
            _ => {
                return Err(Error::UnknownName {
                    what: "basis".into(),
                    name: name.into(),
                    expected: "cantilever, enriched".into(),
                })
            }
        };
        basis.validate()?;
        Ok(basis)
    }

    /// `"cantilever"` or `"enriched"`.
    pub fn name(&self) -> &'static str {
        match self {
            Basis::Cantilever => "cantilever",
            Basis::Enriched { .. } => "enriched",
        }
    }

    /// The reference speed (rpm) of the enriched basis.
    pub fn reference_rpm(&self) -> Option<f64> {
        match self {
            Basis::Cantilever => None,
            Basis::Enriched { reference_rpm, .. } => Some(*reference_rpm),
        }
    }

    /// The reference collective (degrees) of the enriched basis, if fixed.
    pub fn reference_collective_deg(&self) -> Option<f64> {
        match self {
            Basis::Cantilever => None,
            Basis::Enriched { reference_collective_deg, .. } => *reference_collective_deg,
        }
    }

    /// The reference coning (degrees) of the enriched basis, if fixed.
    pub fn reference_coning_deg(&self) -> Option<f64> {
        match self {
            Basis::Cantilever => None,
            Basis::Enriched { reference_coning_deg, .. } => *reference_coning_deg,
        }
    }

    /// Whether the basis follows the rotor's operating collective or
    /// coning (an enriched basis with either left unset).
    pub fn follows_operating(&self) -> bool {
        matches!(self, Basis::Enriched { reference_collective_deg, reference_coning_deg, .. }
            if reference_collective_deg.is_none() || reference_coning_deg.is_none())
    }

    /// The same basis with its unset reference collective and coning fixed
    /// at `collective_deg`, `coning_deg` (the cantilever basis unchanged).
    pub fn at_operating(&self, collective_deg: f64, coning_deg: f64) -> Basis {
        match *self {
            Basis::Cantilever => Basis::Cantilever,
            Basis::Enriched { reference_rpm, reference_collective_deg, reference_coning_deg } => Basis::Enriched {
                reference_rpm,
                reference_collective_deg: Some(reference_collective_deg.unwrap_or(collective_deg)),
                reference_coning_deg: Some(reference_coning_deg.unwrap_or(coning_deg)),
            },
        }
    }

    pub(super) fn validate(&self) -> Result<()> {
        match self {
            Basis::Cantilever => Ok(()),
            Basis::Enriched { reference_rpm, reference_collective_deg, reference_coning_deg } => {
                positive("reference_rpm", *reference_rpm)?;
                if let Some(c) = reference_collective_deg {
                    crate::error::finite("reference_collective_deg", *c)?;
                }
                if let Some(c) = reference_coning_deg {
                    crate::error::finite("reference_coning_deg", *c)?;
                    if c.abs() >= 90.0 {
                        return Err(Error::invalid("reference_coning_deg", *c, "within ±90°"));
                    }
                }
                Ok(())
            }
        }
    }
}
