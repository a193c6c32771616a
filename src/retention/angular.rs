//! An angular spring and/or damper on one root angle.

use serde::{Deserialize, Serialize};

use super::{damping, unit_row, AngularDof, Element, Field, Load, RootRows, Wrt};
use crate::error::{stiffness, Result};

/// A spring (N·m/rad) and/or damper (N·m·s/rad) on `ξ`, `β` or `φ₀`: a
/// unit row (docs/theory.md §3). An infinite `k` holds the angle.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Angular {
    /// Which angle.
    pub dof: AngularDof,
    /// Stiffness (N·m/rad), may be infinite.
    #[serde(default)]
    pub k: f64,
    /// Viscous rate (N·m·s/rad).
    #[serde(default)]
    pub c: f64,
    /// Loss factor `η` of an elastomer (dimensionless, `≥ 0`): complex
    /// stiffness `k(1 + iη)`; only on a finite `k`.
    #[serde(default, skip_serializing_if = "super::is_zero")]
    pub loss_factor: f64,
}

impl super::Declared for Angular {
    const DOC: &'static str = "A spring and/or damper on one root angle (an infinite rate holds it).";
    const PARAMS: &'static [super::Param] = {
        use super::{Param, Shape};
        &[
            Param::new("dof", Shape::Choice(&["xi", "beta", "phi"]), "", "the root angle"),
            Param::number("k", "N·m/rad", "stiffness, may be infinite (holds the angle)").or_number(0.0).design(&["k"]),
            Param::number("c", "N·m·s/rad", "viscous rate").or_number(0.0).design(&["c"]),
            Param::number("loss_factor", "1", "loss factor of an elastomer, on a finite k")
                .or_number(0.0)
                .design(&["loss_factor"]),
        ]
    };
    fn example(d: &mut super::Draw<'_>) -> Self {
        Angular { dof: super::AngularDof::Phi, k: d.u(1e4, 5e4), c: d.u(0.0, 100.0), loss_factor: d.u(0.0, 0.2) }
    }
}

impl Element for Angular {
    super::fields!(k, c, loss_factor);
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
