//! The lag snubber (equivalent α2).

use serde::{Deserialize, Serialize};

use super::{check_snubber, d_point_row, point_row, Element, Load, RootRows, Wrt, Y};
use crate::error::Result;

/// A spring `k_sξ` (N/m) at `(x_h − lever, 0, −h)` along `y`: effective lag
/// rate `k_sξ lever²`, and with a rigid snubber `φ₀ = (lever/h) ξ` (paper
/// Eq. 12b; docs/theory.md §6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LagSnubber {
    /// Rate (N/m), may be infinite.
    pub k_sxi: f64,
    /// Arm inboard of the hinge (m).
    pub lever: f64,
    /// Offset below the plane of rotation (m).
    pub h: f64,
    /// Hinge station `x_h` (m from the attachment).
    #[serde(default)]
    pub hinge: f64,
    /// Viscous rate along the snubber (N·s/m).
    #[serde(default, skip_serializing_if = "super::is_zero")]
    pub c: f64,
}

impl super::Declared for LagSnubber {
    const DOC: &'static str = "A lag snubber: a spring along y at an arm and an offset below the hinge.";
    const PARAMS: &'static [super::Param] = {
        use super::Param;
        &[
            Param::number("k_sxi", "N/m", "rate, may be infinite").design(&["k_sxi"]),
            Param::number("lever", "m", "arm inboard of the hinge").design(&["lever"]),
            Param::number("h", "m", "offset below the plane of rotation").design(&["h"]),
            Param::number("hinge", "m", "hinge station from the attachment").or_number(0.0).design(&["hinge"]),
            Param::number("c", "N·s/m", "viscous rate along the snubber").or_number(0.0).design(&["c"]),
        ]
    };
    fn example(d: &mut super::Draw<'_>) -> Self {
        LagSnubber {
            k_sxi: d.u(1e5, 3e5),
            lever: d.u(0.1, 0.4),
            h: d.u(0.02, 0.08),
            hinge: d.u(-0.3, 0.0),
            c: d.u(0.0, 50.0),
        }
    }
}

impl Element for LagSnubber {
    super::fields!(k_sxi, lever, h, hinge, c);
    /// The generic names (`k`, `c`, `loss_factor`) need the part's name.
    fn shares(&self, param: &str) -> bool {
        !matches!(param, "c")
    }
    fn validate(&self, part: &str) -> Result<()> {
        check_snubber(part, "k_sxi", self.k_sxi, self.lever, self.h, self.hinge)?;
        super::damping(super::Field(part, "c"), self.c)
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        rows.add_element(part, point_row([self.hinge - self.lever, 0.0, -self.h], Y), self.k_sxi, self.c);
    }
    /// At `(x_h − lever, 0, −h)`: the position enters the row linearly;
    /// linear in the rate and `c`.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let p = [self.hinge - self.lever, 0.0, -self.h];
        let (dp, dk, dc) = match name {
            "k_sxi" => ([0.0; 3], 1.0, 0.0),
            "c" => ([0.0; 3], 0.0, 1.0),
            "lever" => ([-1.0, 0.0, 0.0], 0.0, 0.0),
            "hinge" => ([1.0, 0.0, 0.0], 0.0, 0.0),
            "h" => ([0.0, 0.0, -1.0], 0.0, 0.0),
            _ => return Ok(()),
        };
        let dg = d_point_row(p, Y, dp, [0.0; 3]);
        rows.add_d_element(super::Field(part, name), point_row(p, Y), dg, (self.k_sxi, dk), (self.c, dc))
    }
}
