//! What the lag and the flap snubber share: a spring of rate `k` at
//! `(x_h − lever, 0, −h)` along one axis, with a viscous rate `c` along it
//! (paper Eq. 12b; docs/theory.md §6), and the [`snubber!`] that declares
//! each.

use super::{d_point_row, damping, point_row, Field, RootRows};
use crate::error::{finite, stiffness, Result};

/// A snubber's parameters and the axis it acts along.
pub(super) struct Snubber {
    /// The rate's name (`k_sxi`, `k_sbeta`).
    pub k_name: &'static str,
    /// Rate (N/m), may be infinite.
    pub k: f64,
    /// Arm inboard of the hinge (m).
    pub lever: f64,
    /// Offset below the plane of rotation (m).
    pub h: f64,
    /// Hinge station `x_h` (m from the attachment).
    pub hinge: f64,
    /// Viscous rate along the snubber (N·s/m).
    pub c: f64,
    /// Its line of action (root-body axes).
    pub axis: [f64; 3],
}

impl Snubber {
    fn at(&self) -> [f64; 3] {
        [self.hinge - self.lever, 0.0, -self.h]
    }
    /// The rate, lever, offset, hinge station and viscous rate.
    pub fn validate(&self, part: &str) -> Result<()> {
        stiffness(Field(part, self.k_name), self.k)?;
        finite(Field(part, "lever"), self.lever)?;
        finite(Field(part, "h"), self.h)?;
        finite(Field(part, "hinge"), self.hinge)?;
        damping(Field(part, "c"), self.c)
    }
    /// Its point row with the rate and the viscous rate.
    pub fn rows(&self, part: &str, rows: &mut RootRows) {
        rows.add_element(part, point_row(self.at(), self.axis), self.k, self.c);
    }
    /// By parameter `name`: the position enters the row linearly; linear in
    /// the rate and `c`.
    pub fn d_rows(&self, part: &str, name: &str, rows: &mut RootRows) -> Result<()> {
        let (dp, dk, dc) = match name {
            "c" => ([0.0; 3], 0.0, 1.0),
            "lever" => ([-1.0, 0.0, 0.0], 0.0, 0.0),
            "hinge" => ([1.0, 0.0, 0.0], 0.0, 0.0),
            "h" => ([0.0, 0.0, -1.0], 0.0, 0.0),
            _ if name == self.k_name => ([0.0; 3], 1.0, 0.0),
            _ => return Ok(()),
        };
        let (p, axis) = (self.at(), self.axis);
        let dg = d_point_row(p, axis, dp, [0.0; 3]);
        rows.add_d_element(Field(part, name), point_row(p, axis), dg, (self.k, dk), (self.c, dc))
    }
}

/// A snubber element type: its struct docs, then `Name: "what it is",
/// rate_field, axis, (lo, hi)` (the example's range of the rate, N/m).
macro_rules! snubber {
    ($(#[$meta:meta])* $name:ident: $kind_doc:literal, $k:ident, $axis:ident, ($lo:expr, $hi:expr)) => {
        $crate::retention::element! {
            $(#[$meta])*
            pub struct $name: $kind_doc {
                $k: f64 => "N/m", "rate, may be infinite", design;
                lever: f64 => "m", "arm inboard of the hinge", design;
                h: f64 => "m", "offset below the plane of rotation", design;
                hinge: f64 => "m", "hinge station from the attachment", default Number(0.0), design;
                c: f64 => "N·s/m", "viscous rate along the snubber", default Number(0.0) skip, design;
            }
            example(d) {
                $name { $k: d.u($lo, $hi), lever: d.u(0.1, 0.4), h: d.u(0.02, 0.08), hinge: d.u(-0.3, 0.0), c: d.u(0.0, 50.0) }
            }
        }

        impl $name {
            fn snubber(&self) -> $crate::retention::snubber::Snubber {
                $crate::retention::snubber::Snubber {
                    k_name: stringify!($k),
                    k: self.$k,
                    lever: self.lever,
                    h: self.h,
                    hinge: self.hinge,
                    c: self.c,
                    axis: $crate::retention::$axis,
                }
            }
        }

        impl $crate::retention::Element for $name {
            $crate::retention::fields!();
            /// The generic names (`k`, `c`, `loss_factor`) need the part's name.
            fn shares(&self, param: &str) -> bool {
                !matches!(param, "c")
            }
            fn validate(&self, part: &str) -> $crate::error::Result<()> {
                self.snubber().validate(part)
            }
            fn rows(&self, part: &str, _t0: f64, rows: &mut $crate::retention::RootRows) {
                self.snubber().rows(part, rows)
            }
            /// At `(x_h − lever, 0, −h)`: the position enters the row
            /// linearly; linear in the rate and `c`.
            fn d_rows(
                &self,
                part: &str,
                _load: &$crate::retention::Load,
                wrt: $crate::retention::Wrt<'_>,
                rows: &mut $crate::retention::RootRows,
            ) -> $crate::error::Result<()> {
                let $crate::retention::Wrt::Param(name) = wrt else { return Ok(()) };
                self.snubber().d_rows(part, name, rows)
            }
        }
    };
}
pub(super) use snubber;
