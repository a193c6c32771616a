//! A point spring and/or viscous damper on the root body.

use super::{d_point_row, damping, point_row, Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, stiffness, Error, Result};

super::element! {
    /// A spring (N/m) and/or viscous damper (N·s/m) at `at` along `direction`:
    /// its stretch is `δ = d·(t + θ × P)` (docs/theory.md §3), its row
    /// [`point_row`]. An infinite `k` makes it a constraint. A loss factor `η`
    /// makes the spring an elastomer of complex stiffness `k(1 + iη)`.
    pub struct Point:
        "A spring and/or viscous damper at a point along a direction (an infinite rate: a constraint)."
    {
        at: [f64; 3] => "m", "position from the attachment, root-body axes", design ["x", "y", "z"];
        direction: [f64; 3] => "1", "direction of the spring (normalized on use)", design ["dx", "dy", "dz"];
        k: f64 => "N/m", "stiffness, may be infinite (a constraint)", default Number(0.0), design;
        c: f64 => "N·s/m", "viscous rate", default Number(0.0), design;
        /// Its complex stiffness is `k(1 + iη)`.
        loss_factor: f64 => "1", "loss factor of an elastomer, on a finite k", default Number(0.0) skip, design;
    }
    example(d) {
        Point {
            at: [d.u(-0.2, 0.2), d.u(-0.2, 0.2), d.u(-0.2, 0.2)],
            direction: [d.u(-1.0, 1.0), d.u(-1.0, 1.0), d.u(0.5, 1.0)],
            k: d.u(1e5, 5e5),
            c: d.u(0.0, 200.0),
            loss_factor: d.u(0.0, 0.2),
        }
    }
}

impl Element for Point {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        // The position's and the direction's components (x, …, dz) come first.
        for (n, v) in self.params().into_iter().take(6) {
            finite(Field(part, n), v)?;
        }
        if self.direction.iter().all(|&x| x == 0.0) {
            return Err(Error::invalid(Field(part, "direction"), "(0, 0, 0)", "a non-zero direction vector"));
        }
        stiffness(Field(part, "k"), self.k)?;
        damping(Field(part, "c"), self.c)?;
        super::loss_factor(part, self.k, self.loss_factor)
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        let n = self.direction.iter().map(|x| x * x).sum::<f64>().sqrt();
        let d = self.direction.map(|x| x / n);
        let g = point_row(self.at, d);
        rows.add_element(part, g, self.k, self.c);
        rows.add_loss(g, self.k, self.loss_factor);
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// Linear in `k`, `c`, `η`; the position enters `g` linearly, the
    /// direction through its normalization `d = a/|a|`, `∂d/∂a_i = (e_i − d d_i)/|a|`.
    fn d_rows(&self, part: &str, _load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(name) = wrt else { return Ok(()) };
        let n = self.direction.iter().map(|x| x * x).sum::<f64>().sqrt();
        let d = self.direction.map(|x| x / n);
        let g = point_row(self.at, d);
        let (mut dp, mut dd) = ([0.0; 3], [0.0; 3]);
        let (mut dk, mut dc, mut deta) = (0.0, 0.0, 0.0);
        // The position's and the direction's components (x, …, dz) come first.
        match self.params().iter().position(|p| p.0 == name) {
            Some(i @ 0..=2) => dp[i] = 1.0,
            Some(i @ 3..=5) => dd = std::array::from_fn(|j| ((j == i - 3) as u8 as f64 - d[j] * d[i - 3]) / n),
            _ if name == "k" => dk = 1.0,
            _ if name == "c" => dc = 1.0,
            _ if name == "loss_factor" => deta = 1.0,
            _ => return Ok(()),
        }
        let dg = d_point_row(self.at, d, dp, dd);
        rows.add_d_element(super::Field(part, name), g, dg, (self.k, dk), (self.c, dc))?;
        rows.add_d_loss(g, dg, (self.k, dk), (self.loss_factor, deta));
        Ok(())
    }
}
