//! The lag damper.

use serde::{Deserialize, Serialize};

use super::{d_point_row, damping, point_row, Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, non_negative, Result};

/// A viscous damper `C_ξ` (N·s/m) at `(0, ε_ξ, 0)` along `x`: rate
/// `C_ξ ε_ξ²` on `ξ` (the paper's Eq. 13 read with `ε_ξ`; docs/theory.md §6).
/// An elastomeric damper adds, in parallel, a spring `k` (N/m) of loss
/// factor `η`: complex stiffness `k(1 + iη)` along the same line
/// (docs/theory.md §3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LagDamper {
    /// Viscous rate (N·s/m).
    pub c_xi: f64,
    /// Offset from the radial axis (m).
    pub eps_xi: f64,
    /// Parallel elastomer rate (N/m, finite).
    #[serde(default, skip_serializing_if = "super::is_zero")]
    pub k: f64,
    /// Loss factor `η` of the parallel elastomer (dimensionless, `≥ 0`).
    #[serde(default, skip_serializing_if = "super::is_zero")]
    pub loss_factor: f64,
}

impl Element for LagDamper {
    super::fields!(c_xi, eps_xi, k, loss_factor);
    /// The generic names (`k`, `c`, `loss_factor`) need the part's name.
    fn shares(&self, param: &str) -> bool {
        !matches!(param, "k" | "loss_factor")
    }
    fn validate(&self, part: &str) -> Result<()> {
        damping(Field(part, "c_xi"), self.c_xi)?;
        finite(Field(part, "eps_xi"), self.eps_xi)?;
        finite(Field(part, "k"), self.k)?;
        non_negative(Field(part, "k"), self.k)?;
        super::loss_factor(part, self.k, self.loss_factor)
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        let g = point_row([0.0, self.eps_xi, 0.0], [1.0, 0.0, 0.0]);
        rows.add_element(part, g, self.k, self.c_xi);
        rows.add_loss(g, self.k, self.loss_factor);
    }
    /// At `(0, ε_ξ, 0)` along `x`: the offset enters the row linearly;
    /// linear in `C_ξ`, `k` and `η`.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> std::result::Result<(), String> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let (p, d) = ([0.0, self.eps_xi, 0.0], [1.0, 0.0, 0.0]);
        let g = point_row(p, d);
        let one = |n: &str| if name == n { 1.0 } else { 0.0 };
        let dg = d_point_row(p, d, [0.0, one("eps_xi"), 0.0], [0.0; 3]);
        rows.add_d_element(Field(part, name), g, dg, (self.k, one("k")), (self.c_xi, one("c_xi")))?;
        rows.add_d_loss(g, dg, (self.k, one("k")), (self.loss_factor, one("loss_factor")));
        Ok(())
    }
}
