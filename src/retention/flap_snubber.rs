//! The flap snubber.

use serde::{Deserialize, Serialize};

use super::{check_snubber, d_point_row, point_row, Element, Load, RootRows, Wrt, Z};
use crate::error::Result;

/// A spring `k_sβ` (N/m) at `(x_h − lever, 0, −h)` along `z`
/// (docs/theory.md §6).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlapSnubber {
    /// Rate (N/m), may be infinite.
    pub k_sbeta: f64,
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

impl super::Declared for FlapSnubber {
    const DOC: &'static str = "A flap snubber: a spring along z at an arm and an offset below the hinge.";
    const PARAMS: &'static [super::Param] = {
        use super::Param;
        &[
            Param::number("k_sbeta", "N/m", "rate, may be infinite").design(&["k_sbeta"]),
            Param::number("lever", "m", "arm inboard of the hinge").design(&["lever"]),
            Param::number("h", "m", "offset below the plane of rotation").design(&["h"]),
            Param::number("hinge", "m", "hinge station from the attachment").or_number(0.0).design(&["hinge"]),
            Param::number("c", "N·s/m", "viscous rate along the snubber").or_number(0.0).design(&["c"]),
        ]
    };
    fn example(d: &mut super::Draw<'_>) -> Self {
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
    super::fields!(k_sbeta, lever, h, hinge, c);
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
