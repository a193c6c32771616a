//! Section data beyond the eight columns of [`Sections`] and point masses
//! with geometry (docs/theory.md §2, "Section offsets and point masses"):
//! the chordwise offsets of the centre of mass, the tension centre and the
//! shear centre from the reference (pitch) axis, the axial stiffness (carried,
//! the blade stays inextensible), the twist of the inertia axes, and the
//! offsets and rotary inertias of concentrated masses.

use super::sections::Sections;
use crate::error::{finite, non_negative, positive, Error, Result};

/// Section columns beyond [`Sections`], tabulated at the same stations.
/// Each column is empty (its default), one value (the same at every
/// station) or one value per station. SI units: m, N, degrees.
///
/// The offsets are measured as BModes measures them (G. Bir, *User's Guide
/// to BModes*, NREL/TP-500-39133, 2007, section properties file): chordwise,
/// from the blade's reference (pitch) axis, along the chord turned by the
/// section pitch (twist + collective); in our frames positive toward the
/// leading edge (the lead direction `+y` at zero pitch). The section's mass
/// moments of inertia [`Sections::i_yy`], [`Sections::i_zz`] are about the
/// reference axis (as BModes' `flp_iner`, `edge_iner`): with a c.g. offset
/// they include its `m e_g²`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SectionExtras {
    /// Centre-of-mass offset `e_g` (m; default 0).
    pub cg_offset: Vec<f64>,
    /// Tension (area, modulus-weighted) centre offset `e_T` (m; default 0).
    pub tension_offset: Vec<f64>,
    /// Shear centre (elastic axis) offset `e_s` (m; default 0).
    pub shear_offset: Vec<f64>,
    /// Axial stiffness `EA` (N, `> 0`, may be infinite; default infinite).
    /// Carried and reported, never used: the blade is inextensible.
    pub ea: Vec<f64>,
    /// Pitch of the principal inertia axes relative to the structural
    /// twist's, as its own twist (deg; default the structural twist): the
    /// propeller moment follows the inertia axes.
    pub inertia_twist_deg: Vec<f64>,
}

impl SectionExtras {
    /// No offsets, infinite axial stiffness, inertia axes along the
    /// structural ones.
    pub fn none() -> Self {
        SectionExtras::default()
    }

    /// Every column expanded to one value per station of `sections`
    /// (defaults filled in), checked.
    pub(super) fn resolve(&self, sections: &Sections) -> Result<SectionExtras> {
        let n = sections.span.len();
        let col = |name: &str, v: &[f64], default: &dyn Fn(usize) -> f64| -> Result<Vec<f64>> {
            match v.len() {
                0 => Ok((0..n).map(default).collect()),
                1 => Ok(vec![v[0]; n]),
                k if k == n => Ok(v.to_vec()),
                k => Err(Error::LengthMismatch { field: name.into(), got: k, expected: n }),
            }
        };
        let out = SectionExtras {
            cg_offset: col("cg_offset", &self.cg_offset, &|_| 0.0)?,
            tension_offset: col("tension_offset", &self.tension_offset, &|_| 0.0)?,
            shear_offset: col("shear_offset", &self.shear_offset, &|_| 0.0)?,
            ea: col("ea", &self.ea, &|_| f64::INFINITY)?,
            inertia_twist_deg: col("inertia_twist_deg", &self.inertia_twist_deg, &|i| sections.twist_deg[i])?,
        };
        for i in 0..n {
            finite(format!("cg_offset[{i}]"), out.cg_offset[i])?;
            finite(format!("tension_offset[{i}]"), out.tension_offset[i])?;
            finite(format!("shear_offset[{i}]"), out.shear_offset[i])?;
            if out.ea[i].is_nan() || out.ea[i] <= 0.0 {
                return Err(Error::invalid(format!("ea[{i}]"), out.ea[i], "a positive axial stiffness (N), or inf"));
            }
            finite(format!("inertia_twist_deg[{i}]"), out.inertia_twist_deg[i])?;
            // The inertias are about the reference axis, so they hold the
            // c.g. offset's parallel-axis share: I_yy + I_zz >= m e_g²
            // (docs/theory.md §2); less is a section whose mass matrix is
            // not positive definite (e.g. inertias given about the c.g.).
            let (m, e) = (sections.mass[i], out.cg_offset[i]);
            let i_p = sections.i_yy[i] + sections.i_zz[i];
            if e != 0.0 && i_p < m * e * e * (1.0 - 1e-12) {
                return Err(Error::invalid(
                    format!("i_yy[{i}] + i_zz[{i}]"),
                    i_p,
                    format!(
                        "at least mass·cg_offset² = {:e} kg·m (inertias about the reference axis hold the c.g. offset's m·e²)",
                        m * e * e
                    ),
                ));
            }
        }
        Ok(out)
    }

    /// Whether any offset is nonzero (resolved columns).
    pub(super) fn has_offsets(&self) -> bool {
        [&self.cg_offset, &self.tension_offset, &self.shear_offset].iter().any(|c| c.iter().any(|&x| x != 0.0))
    }

    /// Whether the inertia axes differ from the structural ones anywhere.
    pub(super) fn inertia_twisted(&self, sections: &Sections) -> bool {
        self.inertia_twist_deg.iter().zip(&sections.twist_deg).any(|(a, b)| a != b)
    }
}

/// A concentrated mass on the blade (a tip weight, a balance mass) at
/// station `s`, with the geometry of BModes' tip mass (`cm_loc`,
/// `cm_axial`, `ixx_tip`, `iyy_tip`, `izz_tip`; NREL/TP-500-39133):
/// its centre offset from the reference axis at `s`, chordwise and normal to
/// the chord (both turned by the section pitch there) and axially along the
/// blade, and its principal rotary inertias about its own centre in the
/// section's axes. A rigid body moving with the section at `s`
/// (docs/theory.md §2, "Section offsets and point masses").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointMass {
    /// Station (m from the attachment, in `[0, L]`).
    pub s: f64,
    /// Mass (kg, `> 0`).
    pub mass: f64,
    /// Chordwise offset of its centre (m, positive toward the leading edge).
    pub chordwise: f64,
    /// Offset normal to the chord (m, positive up at zero pitch).
    pub normal: f64,
    /// Axial offset along the blade axis beyond `s` (m).
    pub axial: f64,
    /// Rotary inertias about its centre `(J_xx, J_yy, J_zz)` (kg·m², `≥ 0`):
    /// about the blade axis (torsion), the chord (flap rotation) and the
    /// chord's normal (lag rotation).
    pub inertia: [f64; 3],
}

impl PointMass {
    /// A mass `mass` (kg) on the reference axis at `s` (m), without rotary inertia.
    pub fn at(s: f64, mass: f64) -> Self {
        PointMass { s, mass, chordwise: 0.0, normal: 0.0, axial: 0.0, inertia: [0.0; 3] }
    }

    /// Whether it is more than a point mass on the reference axis.
    pub fn has_geometry(&self) -> bool {
        self.chordwise != 0.0 || self.normal != 0.0 || self.axial != 0.0 || self.inertia.iter().any(|&j| j != 0.0)
    }

    /// Checks it on a blade of elastic length `length` (field names
    /// `point_masses[i].…`); returns it with `s` clamped to `length`.
    pub(super) fn checked(&self, i: usize, length: f64) -> Result<PointMass> {
        let f = |k: &str| format!("point_masses[{i}].{k}");
        finite(f("s"), self.s)?;
        if !(0.0..=length * (1.0 + 1e-12)).contains(&self.s) {
            return Err(Error::invalid(f("s"), self.s, format!("a station in [0, {length}]")));
        }
        positive(f("mass"), self.mass)?;
        finite(f("chordwise"), self.chordwise)?;
        finite(f("normal"), self.normal)?;
        finite(f("axial"), self.axial)?;
        for (k, j) in ["j_xx", "j_yy", "j_zz"].iter().zip(self.inertia) {
            non_negative(f(k), j)?;
        }
        Ok(PointMass { s: self.s.min(length), ..*self })
    }
}
