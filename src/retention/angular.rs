//! An angular spring and/or damper on one root angle.

use super::{damping, unit_row, AngularDof, Element, Field, Load, RootRows, Wrt};
use crate::error::{stiffness, Result};

super::element! {
    /// A spring (N·m/rad) and/or damper (N·m·s/rad) on `ξ`, `β` or `φ₀`: a
    /// unit row (docs/theory.md §3). An infinite `k` holds the angle.
    pub struct Angular: "A spring and/or damper on one root angle (an infinite rate holds it)." {
        dof: AngularDof => "", "the root angle";
        k: f64 => "N·m/rad", "stiffness, may be infinite (holds the angle)", default Number(0.0), design;
        c: f64 => "N·m·s/rad", "viscous rate", default Number(0.0), design;
        /// Its complex stiffness is `k(1 + iη)`.
        loss_factor: f64 => "1", "loss factor of an elastomer, on a finite k", default Number(0.0) skip, design;
    }
    example(d) {
        Angular { dof: AngularDof::Phi, k: d.u(1e4, 5e4), c: d.u(0.0, 100.0), loss_factor: d.u(0.0, 0.2) }
    }
}

impl Element for Angular {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        stiffness(Field(part, "k"), self.k)?;
        damping(Field(part, "c"), self.c)?;
        super::loss_factor(part, self.k, self.loss_factor)
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        let g = unit_row(self.dof.index());
        rows.add_element(format_args!("{part}({})", self.dof.name()), g, self.k, self.c);
        rows.add_loss(g, self.k, self.loss_factor);
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// Linear in `k`, `c` and `η` on a fixed unit row.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let g = unit_row(self.dof.index());
        let d = |n: &str| if name == n { 1.0 } else { 0.0 };
        rows.add_d_element(Field(part, name), g, [0.0; 5], (self.k, d("k")), (self.c, d("c")))?;
        rows.add_d_loss(g, [0.0; 5], (self.k, d("k")), (self.loss_factor, d("loss_factor")));
        Ok(())
    }
}
