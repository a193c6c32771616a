//! The flap snubber.

use super::{check_snubber, d_point_row, point_row, Element, Load, RootRows, Wrt, Z};
use crate::error::Result;

super::element! {
    /// A spring `k_sβ` (N/m) at `(x_h − lever, 0, −h)` along `z`
    /// (docs/theory.md §6).
    pub struct FlapSnubber: "A flap snubber: a spring along z at an arm and an offset below the hinge." {
        k_sbeta: f64 => "N/m", "rate, may be infinite", design;
        lever: f64 => "m", "arm inboard of the hinge", design;
        h: f64 => "m", "offset below the plane of rotation", design;
        hinge: f64 => "m", "hinge station from the attachment", default Number(0.0), design;
        c: f64 => "N·s/m", "viscous rate along the snubber", default Number(0.0) skip, design;
    }
    example(d) {
        FlapSnubber {
            k_sbeta: d.u(1e5, 1e6),
            lever: d.u(0.1, 0.4),
            h: d.u(0.02, 0.08),
            hinge: d.u(-0.3, 0.0),
            c: d.u(0.0, 50.0),
        }
    }
}

impl Element for FlapSnubber {
    super::fields!();
    /// The generic names (`k`, `c`, `loss_factor`) need the part's name.
    fn shares(&self, param: &str) -> bool {
        !matches!(param, "c")
    }
    fn validate(&self, part: &str) -> Result<()> {
        check_snubber(part, "k_sbeta", self.k_sbeta, self.lever, self.h, self.hinge)?;
        super::damping(super::Field(part, "c"), self.c)
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        rows.add_element(part, point_row([self.hinge - self.lever, 0.0, -self.h], Z), self.k_sbeta, self.c);
    }
    /// At `(x_h − lever, 0, −h)`: the position enters the row linearly;
    /// linear in the rate and `c`.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let p = [self.hinge - self.lever, 0.0, -self.h];
        let (dp, dk, dc) = match name {
            "k_sbeta" => ([0.0; 3], 1.0, 0.0),
            "c" => ([0.0; 3], 0.0, 1.0),
            "lever" => ([-1.0, 0.0, 0.0], 0.0, 0.0),
            "hinge" => ([1.0, 0.0, 0.0], 0.0, 0.0),
            "h" => ([0.0, 0.0, -1.0], 0.0, 0.0),
            _ => return Ok(()),
        };
        let dg = d_point_row(p, Z, dp, [0.0; 3]);
        rows.add_d_element(super::Field(part, name), point_row(p, Z), dg, (self.k_sbeta, dk), (self.c, dc))
    }
}
