//! A flap, lag or combined hinge inboard of the attachment.

use super::{point_row, root, Element, Field, HingeKind, Load, RootRows, Wrt, Y, Z};
use crate::error::{finite, Error, Result};

super::element! {
    /// A hinge at `x_h = at ≤ 0` (m from the attachment), rotations free: a
    /// flap hinge holds `z` at `(x_h, 0, 0)`, a lag hinge `y`, a combined hinge
    /// both; the rigid cuff outboard of it carries the root tension `T₀`,
    /// adding `½T₀(ℓ_ξ ξ² + ℓ_β β²)`, `ℓ = −x_h` (docs/theory.md §3).
    pub struct Hinge: "A flap, lag or combined hinge inboard of the attachment." {
        at: f64 => "m", "station from the attachment (≤ 0)", default Number(0.0), design;
        kind: HingeKind => "", "which translations it holds", default Name("both");
    }
    example(d) {
        Hinge { at: d.u(-0.3, 0.0), kind: HingeKind::Both }
    }
}

impl Element for Hinge {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        finite(Field(part, "at"), self.at)?;
        if self.at > 0.0 {
            return Err(Error::invalid(
                Field(part, "at"),
                self.at,
                "a hinge station <= 0 (at or inboard of the attachment)",
            ));
        }
        Ok(())
    }
    fn rows(&self, part: &str, t0: f64, rows: &mut RootRows) {
        let ell = -self.at;
        if matches!(self.kind, HingeKind::Lag | HingeKind::Both) {
            rows.add_element(part, point_row([self.at, 0.0, 0.0], Y), f64::INFINITY, 0.0);
            rows.stiffness[root::XI][root::XI] += t0 * ell;
        }
        if matches!(self.kind, HingeKind::Flap | HingeKind::Both) {
            rows.add_element(part, point_row([self.at, 0.0, 0.0], Z), f64::INFINITY, 0.0);
            rows.stiffness[root::BETA][root::BETA] += t0 * ell;
        }
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// Station `x_h`: each held row `[1, x_h, 0, 0, 0]` (lag) or
    /// `[0, 0, 1, x_h, 0]` (flap) moves by a unit entry, the cuff terms by
    /// `−T₀`; tension: the cuff terms `ℓ = −x_h`.
    fn d_rows(&self, part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let (dat, dt) = match wrt {
            Wrt::Param("at") => (1.0, 0.0),
            Wrt::Param(_) => return Ok(()),
            Wrt::Tension => (0.0, 1.0),
        };
        let dell = if dat != 0.0 { -load.t0 } else { -self.at * dt };
        for (on, y, dof) in [
            (matches!(self.kind, HingeKind::Lag | HingeKind::Both), Y, root::XI),
            (matches!(self.kind, HingeKind::Flap | HingeKind::Both), Z, root::BETA),
        ] {
            if on {
                let g = point_row([self.at, 0.0, 0.0], y);
                let dg = super::d_point_row([self.at, 0.0, 0.0], y, [dat, 0.0, 0.0], [0.0; 3]);
                rows.add_d_element(part, g, dg, (f64::INFINITY, 0.0), (0.0, 0.0))?;
                rows.stiffness[dof][dof] += dell;
            }
        }
        Ok(())
    }
}
