//! The pitch link with virtual δ3.

use super::{d_point_row, point_row, Element, Field, Load, RootRows, Wrt, Z};
use crate::error::{finite, stiffness, Error, Result};

super::element! {
    /// The control spring `k_c` (N/m) at `(x_h + e_θ tan δ3, e_θ, 0)` along `z`:
    /// with a rigid link `φ₀ = −tan δ3 · β` (δ3 > 0: flap up, nose down;
    /// docs/theory.md §1, §6).
    pub struct PitchLink: "The pitch link's control spring with virtual δ3." {
        k_c: f64 => "N/m", "control spring, may be infinite", design;
        e_theta: f64 => "m", "pitch horn arm (non-zero)", design;
        delta3_deg: f64 => "deg", "virtual δ3, in (−90, 90)", default Number(0.0), design;
        hinge: f64 => "m", "hinge station from the attachment", default Number(0.0), design;
    }
    example(d) {
        PitchLink { k_c: d.u(5e5, 2e6), e_theta: d.u(0.1, 0.2), delta3_deg: d.u(-30.0, 30.0), hinge: d.u(-0.3, 0.0) }
    }
}

impl Element for PitchLink {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        stiffness(Field(part, "k_c"), self.k_c)?;
        finite(Field(part, "e_theta"), self.e_theta)?;
        if self.e_theta == 0.0 {
            return Err(Error::invalid(Field(part, "e_theta"), self.e_theta, "a non-zero pitch horn arm"));
        }
        finite(Field(part, "hinge"), self.hinge)?;
        if !(self.delta3_deg.abs() < 90.0) {
            return Err(Error::invalid(Field(part, "delta3_deg"), self.delta3_deg, "an angle in (-90, 90) degrees"));
        }
        Ok(())
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        let x = self.hinge + self.e_theta * self.delta3_deg.to_radians().tan();
        rows.add_element(part, point_row([x, self.e_theta, 0.0], Z), self.k_c, 0.0);
    }
    /// `x = x_h + e_θ tan δ3`: `∂x/∂δ3 = e_θ sec²δ3 · π/180` (per degree),
    /// `∂x/∂e_θ = tan δ3`, `∂x/∂x_h = 1`; linear in `k_c`.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let t = self.delta3_deg.to_radians().tan();
        let p = [self.hinge + self.e_theta * t, self.e_theta, 0.0];
        let (dp, dk) = match name {
            "k_c" => ([0.0; 3], 1.0),
            "e_theta" => ([t, 1.0, 0.0], 0.0),
            "delta3_deg" => ([self.e_theta * (1.0 + t * t) * std::f64::consts::PI / 180.0, 0.0, 0.0], 0.0),
            "hinge" => ([1.0, 0.0, 0.0], 0.0),
            _ => return Ok(()),
        };
        let dg = d_point_row(p, Z, dp, [0.0; 3]);
        rows.add_d_element(Field(part, name), point_row(p, Z), dg, (self.k_c, dk), (0.0, 0.0))
    }
}
