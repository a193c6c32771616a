//! Equivalent hinge offsets and root spring rates (docs/theory.md,
//! "Equivalent hinges"): the articulated blade, or the hinged blade on a
//! root spring, that has the rotor's rotating first flap and lag
//! frequencies, by the uniform rigid blade's relations the industry quotes
//! them with (`ν_β² = 1 + e S_b/I_b`, `ν_ζ² = e S_b/I_b`; Coleman &
//! Feingold, NACA Report 1351, 1958; W. Johnson, Helicopter Theory, 1980).

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::Family;

use super::{Operating, Rotor};

/// The rotor's first flap and lag frequencies at a speed as equivalent
/// hinge offsets and root spring rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EquivalentHinges {
    /// Rotor speed (rpm).
    pub rpm: f64,
    /// First flap frequency per rev `ν_β = ω_β/Ω` (natural frequency `|λ|`).
    pub flap_per_rev: f64,
    /// First lag frequency per rev `ν_ζ`.
    pub lag_per_rev: f64,
    /// Flap hinge offset `e_β` (m from the rotor axis) of the uniform
    /// articulated blade of radius `R` with `ν_β`:
    /// `ν_β² = 1 + 3e/(2(R − e))`, so `e = 2R(ν_β² − 1)/(2ν_β² + 1)`.
    pub flap_offset: f64,
    /// Lag hinge offset `e_ζ` (m): `ν_ζ² = 3e/(2(R − e))`, so
    /// `e = 2Rν_ζ²/(2ν_ζ² + 3)`.
    pub lag_offset: f64,
    /// Flap spring `K_β` (N·m/rad) of a hinge on the rotor axis with `ν_β`:
    /// `ν_β² = 1 + K_β/(I_b Ω²)`.
    pub flap_spring: f64,
    /// Lag spring `K_ζ` (N·m/rad) of a hinge on the rotor axis with `ν_ζ`:
    /// `ν_ζ² = K_ζ/(I_b Ω²)`.
    pub lag_spring: f64,
    /// The blade's flap inertia about the rotor axis `I_b = ∫ m r² dr`
    /// (kg·m², its point masses included).
    pub inertia: f64,
}

impl Rotor {
    /// The blade's flap inertia about the rotor axis, `∫ m r² dr` over the
    /// section table (linear in each interval, so Simpson's rule is exact)
    /// plus the point masses' `m r²` (kg·m²).
    pub fn flap_inertia_about_axis(&self) -> f64 {
        let b = self.blade();
        let ea = b.attachment();
        let s = &b.sections().span;
        let m = &b.sections().mass;
        let mut total = 0.0;
        for i in 0..s.len().saturating_sub(1) {
            let (a, c) = (s[i], s[i + 1]);
            let mid = 0.5 * (a + c);
            let f = |x: f64, mx: f64| mx * (ea + x) * (ea + x);
            total += (c - a) / 6.0 * (f(a, m[i]) + 4.0 * f(mid, 0.5 * (m[i] + m[i + 1])) + f(c, m[i + 1]));
        }
        total + b.point_masses().iter().map(|&(x, mass)| mass * (ea + x) * (ea + x)).sum::<f64>()
    }

    /// Equivalent hinge offsets and root spring rates at `op` (a speed
    /// above 0) from the rotating first flap and lag modes (the lowest of
    /// each family by name), solved with `method`.
    pub fn equivalent_hinges(&self, op: &Operating, method: Method) -> Result<EquivalentHinges> {
        op.check()?;
        if !(op.rpm > 0.0) {
            return Err(Error::invalid(
                "rpm",
                op.rpm,
                "a rotor speed > 0 (the offsets follow from per-rev frequencies)",
            ));
        }
        let m = self.modes(op, method)?;
        let f = m.frequency();
        let first = |family: Family| {
            m.kinds.iter().position(|k| k.family == family && k.index == 1).map(|i| f[i]).ok_or_else(|| {
                Error::Unsupported(format!("no {} 1 mode at {} rpm in this basis", family.name(), op.rpm))
            })
        };
        let omega = op.omega();
        let (nb, nz) = (first(Family::Flap)? / omega, first(Family::Lag)? / omega);
        let r = self.blade().radius();
        let inertia = self.flap_inertia_about_axis();
        let (b2, z2) = (nb * nb, nz * nz);
        Ok(EquivalentHinges {
            rpm: op.rpm,
            flap_per_rev: nb,
            lag_per_rev: nz,
            flap_offset: 2.0 * r * (b2 - 1.0) / (2.0 * b2 + 1.0),
            lag_offset: 2.0 * r * z2 / (2.0 * z2 + 3.0),
            flap_spring: (b2 - 1.0) * inertia * omega * omega,
            lag_spring: z2 * inertia * omega * omega,
            inertia,
        })
    }
}
