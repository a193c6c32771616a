//! The lag damper.

use super::{d_point_row, damping, point_row, Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, non_negative, Result};

super::element! {
    /// A viscous damper `C_ξ` (N·s/m) at `(0, ε_ξ, 0)` along `x`: rate
    /// `C_ξ ε_ξ²` on `ξ` (the paper's Eq. 13 read with `ε_ξ`; docs/theory.md §6).
    /// An elastomeric damper adds, in parallel, a spring `k` (N/m) of loss
    /// factor `η`: complex stiffness `k(1 + iη)` along the same line
    /// (docs/theory.md §3).
    pub struct LagDamper: "A lag damper along x at an offset, with an optional parallel elastomer." {
        c_xi: f64 => "N·s/m", "viscous rate", design;
        eps_xi: f64 => "m", "offset from the radial axis", design;
        k: f64 => "N/m", "parallel elastomer rate (finite)", default Number(0.0) skip, design;
        /// Its complex stiffness is `k(1 + iη)`.
        loss_factor: f64 => "1", "loss factor of the parallel elastomer", default Number(0.0) skip, design;
    }
    example(d) {
        LagDamper { c_xi: d.u(1e4, 1e5), eps_xi: d.u(0.05, 0.2), k: d.u(1e5, 5e5), loss_factor: d.u(0.05, 0.3) }
    }
}

impl Element for LagDamper {
    super::fields!();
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
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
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
