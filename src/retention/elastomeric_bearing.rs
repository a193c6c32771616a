//! The elastomeric bearing: radial, cocking and torsional rates of one
//! laminated elastomer, with its loss factor.

use super::{d_point_row, point_row, root, unit_row, Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, stiffness, Result};

super::element! {
    /// An elastomeric bearing on the blade axis at `x = at` from the attachment
    /// (m; negative inboard): a radial rate `k_radial` (N/m) on the in-plane
    /// and the out-of-plane translation of that point, a cocking rate
    /// `k_cocking` (N·m/rad) on the lag and the flap angle, a torsional rate
    /// `k_torsion` (N·m/rad) on the root pitch, and one loss factor `η` of the
    /// elastomer on all three: complex stiffness `k(1 + iη)` (docs/theory.md
    /// §3). Each rate is a point or an angular spring of the same rows; an
    /// infinite rate holds its motions. The bearing carries the blade's
    /// centrifugal tension `T₀` from the attachment to its point, as a hinge
    /// pin does: the cuff terms `T₀ℓ`, `ℓ = −at`, on the lag and flap angles
    /// (so with an infinite radial rate it is the [`super::Hinge`] there).
    pub struct ElastomericBearing:
        "A laminated elastomeric bearing: radial, cocking and torsional rates and a loss factor."
    {
        at: f64 => "m", "position along the blade axis from the attachment (negative inboard)", default Number(0.0), design;
        k_radial: f64 => "N/m", "radial rate, in-plane and out-of-plane", default Number(0.0), design;
        k_cocking: f64 => "N·m/rad", "cocking rate, on lag and flap", default Number(0.0), design;
        k_torsion: f64 => "N·m/rad", "torsional rate, on the root pitch", default Number(0.0), design;
        loss_factor: f64 => "1", "loss factor of the elastomer, on every finite rate", default Number(0.0) skip, design;
    }
    example(d) {
        ElastomericBearing {
            at: d.u(-0.15, 0.0),
            k_radial: d.u(1e6, 1e7),
            k_cocking: d.u(1e4, 1e5),
            k_torsion: d.u(1e3, 1e4),
            loss_factor: d.u(0.0, 0.3),
        }
    }
}

impl ElastomericBearing {
    /// Each spring: its name, its row and rate, and the row's derivative by
    /// `at` (docs/theory.md §1: a point row at `(at, 0, 0)`).
    fn springs(&self) -> [(&'static str, [f64; 5], f64, [f64; 5]); 5] {
        let (at, dx) = ([self.at, 0.0, 0.0], [1.0, 0.0, 0.0]);
        let (y, z) = ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        [
            ("radial y", point_row(at, y), self.k_radial, d_point_row(at, y, dx, [0.0; 3])),
            ("radial z", point_row(at, z), self.k_radial, d_point_row(at, z, dx, [0.0; 3])),
            ("cocking xi", unit_row(root::XI), self.k_cocking, [0.0; 5]),
            ("cocking beta", unit_row(root::BETA), self.k_cocking, [0.0; 5]),
            ("torsion", unit_row(root::PHI), self.k_torsion, [0.0; 5]),
        ]
    }
}

/// Which rate each spring of [`ElastomericBearing::springs`] has.
const RATE_OF: [&str; 5] = ["k_radial", "k_radial", "k_cocking", "k_cocking", "k_torsion"];

impl Element for ElastomericBearing {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        finite(Field(part, "at"), self.at)?;
        for (name, k) in [("k_radial", self.k_radial), ("k_cocking", self.k_cocking), ("k_torsion", self.k_torsion)] {
            stiffness(Field(part, name), k)?;
            super::loss_factor(part, k, self.loss_factor)?;
        }
        Ok(())
    }
    fn rows(&self, part: &str, t0: f64, rows: &mut RootRows) {
        for (name, g, k, _) in self.springs() {
            rows.add_element(format_args!("{part}({name})"), g, k, 0.0);
            rows.add_loss(g, k, self.loss_factor);
        }
        for dof in [root::XI, root::BETA] {
            rows.stiffness[dof][dof] -= t0 * self.at;
        }
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// Linear in each rate and in `η`; the radial rows and the cuff terms
    /// `−T₀ at` move with `at`; the cuff terms are linear in `T₀`.
    fn d_rows(&self, part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let name = match wrt {
            Wrt::Param(name) => name,
            Wrt::Tension => {
                for dof in [root::XI, root::BETA] {
                    rows.stiffness[dof][dof] -= self.at;
                }
                return Ok(());
            }
        };
        if name == "at" {
            for dof in [root::XI, root::BETA] {
                rows.stiffness[dof][dof] -= load.t0;
            }
        }
        let deta = if name == "loss_factor" { 1.0 } else { 0.0 };
        for ((_, g, k, dg_at), rate) in self.springs().into_iter().zip(RATE_OF) {
            let dk = if name == rate { 1.0 } else { 0.0 };
            let dg = if name == "at" { dg_at } else { [0.0; 5] };
            if dk == 0.0 && deta == 0.0 && name != "at" {
                continue;
            }
            rows.add_d_element(Field(part, name), g, dg, (k, dk), (0.0, 0.0))?;
            rows.add_d_loss(g, dg, (k, dk), (self.loss_factor, deta));
        }
        Ok(())
    }
}
