//! Linear and angular springs at the attachment (paper Table 1).

use super::{root, unit_row, Element, Field, Load, RootRows, Wrt};
use crate::error::{stiffness, Error, Result};

super::element! {
    /// Linear springs `k_y`, `k_z` (N/m) at the attachment and angular springs
    /// `k_ξ`, `k_β`, `k_θ` (N·m/rad); any may be infinite (a hinge at the
    /// attachment is `k_y = k_z = ∞`).
    pub struct RootSprings: "Uncoupled springs on the root's translations and angles (paper Table 1)." {
        k_y: f64 => "N/m", "in-plane spring", default Number(0.0), design;
        k_z: f64 => "N/m", "vertical spring", default Number(0.0), design;
        k_xi: f64 => "N·m/rad", "lag spring", default Number(0.0), design;
        k_beta: f64 => "N·m/rad", "flap spring", default Number(0.0), design;
        k_theta: f64 => "N·m/rad", "pitch spring", default Number(0.0), design;
    }
    example(d) {
        RootSprings {
            k_y: d.u(3e5, 9e5),
            k_z: d.u(3e5, 9e5),
            k_xi: d.u(1e5, 5e5),
            k_beta: d.u(1e5, 5e5),
            k_theta: d.u(2e4, 6e4),
        }
    }
}

impl Element for RootSprings {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        for (n, v) in self.params() {
            stiffness(Field(part, n), v)?;
        }
        Ok(())
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        for ((n, k), dof) in self.params().into_iter().zip([root::V0, root::W0, root::XI, root::BETA, root::PHI]) {
            rows.add_element(Field(part, n), unit_row(dof), k, 0.0);
        }
    }
    /// Linear in each rate on its unit row; no constraint row moves.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        for ((n, k), dof) in self.params().into_iter().zip([root::V0, root::W0, root::XI, root::BETA, root::PHI]) {
            if n == name {
                if k.is_infinite() {
                    return Err(Error::NoDerivative {
                        field: Field(part, n).to_string(),
                        reason: "the rate of an infinite (rigid) stiffness has no derivative".into(),
                    });
                }
                rows.stiffness[dof][dof] += 1.0;
            }
        }
        Ok(())
    }
}
