//! The rows algebra: a retention reduced to stiffness, damping and
//! structural blocks and constraint rows over the five root DOFs, the root
//! hardware's inertia and the coordinates parts add.

use super::{Load, RigidLimit};
use crate::error::{Error, Result};

/// The reduction of a retention system at one rotor speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RootRows {
    /// Finite stiffness on the five root DOFs (symmetric).
    pub stiffness: [[f64; 5]; 5],
    /// Viscous damping on the five root DOFs (symmetric).
    pub damping: [[f64; 5]; 5],
    /// Structural (hysteretic) damping `D = Σ η k gᵀg` of the elastomers: the
    /// imaginary part of the complex stiffness `C + iD` (symmetric).
    pub structural: [[f64; 5]; 5],
    /// Constraint rows `g` (from infinite stiffnesses, hinges, clamps).
    pub constraints: Vec<[f64; 5]>,
    /// Name of the part each constraint row came from.
    pub constraint_sources: Vec<String>,
    /// Mass, Coriolis and centrifugal blocks of the root hardware (zero
    /// without `mass` parts; set by [`Retention::rows_at`](super::Retention::rows_at)).
    pub inertia: RootInertia,
    /// Generalized coordinates the parts add to the system (a flexbeam with
    /// mass: its fixed-interface modes), in part order.
    pub attached: Vec<Attached>,
    /// The rigid limit the rows were formed with ([`RootFrame::rigid`]).
    pub limit: Option<RigidLimit>,
    /// Parts whose block had a direction above the rigid limit (made
    /// constraint rows by `RootRows::add_block`).
    pub rigid_parts: Vec<String>,
}

/// Generalized coordinates a part adds to the system (docs/theory.md §3,
/// "Flexbeam with mass"): its blocks over the five root DOFs followed by
/// its own `m` coordinates (`(5 + m) × (5 + m)`), assembled as `A += mass`,
/// `B += damping`, `C += stiffness`. The part's static stiffness on the
/// root DOFs is in [`RootRows::stiffness`], not here: `stiffness` has only
/// its own-coordinate block (the fixed-interface modes are uncoupled from
/// the static shapes in stiffness).
#[derive(Debug, Clone, PartialEq)]
pub struct Attached {
    /// The part the coordinates belong to.
    pub source: String,
    /// Names of its own coordinates (`"flexbeam.flap 1"` …).
    pub names: Vec<String>,
    /// Mass (kg, kg·m, kg·m² by coordinate).
    pub mass: faer::Mat<f64>,
    /// Gyroscopic (Coriolis) matrix at this speed, `Ω G` (skew).
    pub damping: faer::Mat<f64>,
    /// Stiffness of its own coordinates (zero on the root rows and columns).
    pub stiffness: faer::Mat<f64>,
    /// First moments of its mass per coordinate, in-plane `∫ m v ds` and
    /// out-of-plane `∫ m w ds` (kg·m, or kg·m² per rad), for the
    /// ground-resonance hub coupling (docs/theory.md §7).
    pub first_moments: [Vec<f64>; 2],
    /// Its mass (kg).
    pub total_mass: f64,
    /// Why the part could not be reduced at this load (then the solve is an
    /// error naming it).
    pub error: Option<Error>,
}

impl Attached {
    /// Its own coordinates' count `m`.
    pub fn len(&self) -> usize {
        self.mass.nrows().saturating_sub(5)
    }
    /// True when it adds no coordinate.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Where the root body sits: what root hardware's rotating-frame terms
/// depend on besides its own parameters.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RootFrame {
    /// Attachment radius `e_a` (m) from the rotor axis.
    pub attachment: f64,
    /// Coning `β_c` (rad) of the root-body axes.
    pub coning: f64,
    /// The blade's scale above which a finite rate acts as its limit
    /// (docs/theory.md §3, "Rigid limits"); `None`: every rate as it is.
    pub rigid: Option<RigidLimit>,
}

/// Rigid-body inertia of the root hardware on the five root DOFs
/// (docs/theory.md §3, "Root hardware mass"): assembled as
/// `A += mass`, `B += Ω gyroscopic`, `C += Ω² centrifugal`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RootInertia {
    /// Mass block (kg, kg·m, kg·m²; symmetric).
    pub mass: [[f64; 5]; 5],
    /// Coriolis (gyroscopic) block per unit `Ω` (skew-symmetric).
    pub gyroscopic: [[f64; 5]; 5],
    /// Centrifugal stiffness per `Ω²` (symmetric).
    pub centrifugal: [[f64; 5]; 5],
    /// Centrifugal force along the blade axis per `Ω²` (kg·m), added to the
    /// root tension that a flexstrap or a hinge's cuff carries.
    pub tension: f64,
}

impl RootInertia {
    /// Adds another element's blocks.
    pub fn add(&mut self, o: &RootInertia) {
        self.add_scaled(o, 1.0);
    }
    /// Adds `s` times another's blocks.
    pub fn add_scaled(&mut self, o: &RootInertia, s: f64) {
        add_scaled5(&mut self.mass, &o.mass, s);
        add_scaled5(&mut self.gyroscopic, &o.gyroscopic, s);
        add_scaled5(&mut self.centrifugal, &o.centrifugal, s);
        self.tension += s * o.tension;
    }
}

/// `a += s b` of 5×5 blocks.
fn add_scaled5(a: &mut [[f64; 5]; 5], b: &[[f64; 5]; 5], s: f64) {
    for (ra, rb) in a.iter_mut().zip(b) {
        for (x, y) in ra.iter_mut().zip(rb) {
            *x += s * y;
        }
    }
}

impl RootRows {
    /// Adds `s` times another's blocks (and its constraint rows, entry by
    /// entry, where both have the same number of them).
    pub fn add_scaled(&mut self, o: &RootRows, s: f64) {
        add_scaled5(&mut self.stiffness, &o.stiffness, s);
        add_scaled5(&mut self.damping, &o.damping, s);
        add_scaled5(&mut self.structural, &o.structural, s);
        self.inertia.add_scaled(&o.inertia, s);
        if self.constraints.len() == o.constraints.len() {
            for (a, b) in self.constraints.iter_mut().zip(&o.constraints) {
                for i in 0..5 {
                    a[i] += s * b[i];
                }
            }
        }
    }
    pub(crate) fn new() -> Self {
        RootRows {
            stiffness: [[0.0; 5]; 5],
            damping: [[0.0; 5]; 5],
            structural: [[0.0; 5]; 5],
            constraints: vec![],
            constraint_sources: vec![],
            inertia: RootInertia::default(),
            attached: vec![],
            limit: None,
            rigid_parts: vec![],
        }
    }

    /// Empty rows for `load`, with its frame's rigid limit.
    pub(crate) fn at(load: &Load) -> Self {
        RootRows { limit: load.frame.rigid, ..RootRows::new() }
    }

    /// The error of the first part that could not be reduced at this load
    /// ([`Attached::error`]).
    pub fn check(&self) -> Result<()> {
        match self.attached.iter().find_map(|a| a.error.clone()) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Keeps the parts' own coordinates whose `ω² = K/M` is at most
    /// [`crate::assembly::OWN_COORDINATE_LIMIT`] times `top` (the blade's
    /// largest `C_jj/A_jj`, [`crate::assembly::blade_top`]) and drops the
    /// others; returns how many it dropped.
    pub fn keep_resolved(&mut self, top: f64) -> usize {
        let mut dropped = 0;
        for at in &mut self.attached {
            let m = at.len();
            let keep: Vec<usize> =
                (0..5)
                    .chain((5..5 + m).filter(|&i| {
                        at.stiffness[(i, i)] <= crate::assembly::OWN_COORDINATE_LIMIT * top * at.mass[(i, i)]
                    }))
                    .collect();
            if keep.len() == 5 + m {
                continue;
            }
            dropped += 5 + m - keep.len();
            let sub =
                |x: &faer::Mat<f64>| faer::Mat::<f64>::from_fn(keep.len(), keep.len(), |i, j| x[(keep[i], keep[j])]);
            at.mass = sub(&at.mass);
            at.damping = sub(&at.damping);
            at.stiffness = sub(&at.stiffness);
            at.names = keep[5..].iter().map(|&i| at.names[i - 5].clone()).collect();
            for f in &mut at.first_moments {
                *f = keep.iter().map(|&i| f[i]).collect();
            }
        }
        dropped
    }

    /// How many generalized coordinates the parts add (`Σ m`).
    pub fn attached_len(&self) -> usize {
        self.attached.iter().map(Attached::len).sum()
    }
    fn add_outer(m: &mut [[f64; 5]; 5], g: &[f64; 5], k: f64) {
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += k * g[i] * g[j];
            }
        }
    }
    /// Adds a point or angular element of rate `k` and damper `c` on row
    /// `g`: `k gᵀg` and `c gᵀg`, or, when `k` is infinite or either is above
    /// the rigid limit ([`RootRows::is_rigid`]), the constraint `g q = 0`.
    pub(crate) fn add_element(&mut self, name: impl std::fmt::Display, g: [f64; 5], k: f64, c: f64) {
        if self.is_rigid(&g, k, c) {
            self.constraints.push(g);
            self.constraint_sources.push(name.to_string());
            return;
        } else if k != 0.0 {
            Self::add_outer(&mut self.stiffness, &g, k);
        }
        if c != 0.0 {
            Self::add_outer(&mut self.damping, &g, c);
        }
    }
    /// Adds the structural damping `η k gᵀg` of an elastomer of finite rate
    /// `k` and loss factor `η` (its complex stiffness `k(1 + iη)`).
    pub(crate) fn add_loss(&mut self, g: [f64; 5], k: f64, eta: f64) {
        if eta != 0.0 && k != 0.0 && !self.is_rigid(&g, k, 0.0) {
            Self::add_outer(&mut self.structural, &g, eta * k);
        }
    }
    /// Adds the derivative of [`RootRows::add_element`]'s contribution
    /// `(g, k, c)` for the rates `(dg, dk, dc)`: `d(k gᵀg) = dk gᵀg + k(dgᵀg + gᵀdg)`
    /// (and the same for `c`); an infinite `k` adds the constraint row's
    /// derivative `dg`, and is an error when `dk ≠ 0` (undefined). A rate
    /// above the rigid limit is its constraint: `dg`, and no rate of `k` or
    /// `c` (the limit does not depend on them).
    pub(crate) fn add_d_element(
        &mut self,
        name: impl std::fmt::Display,
        g: [f64; 5],
        dg: [f64; 5],
        (k, dk): (f64, f64),
        (c, dc): (f64, f64),
    ) -> Result<()> {
        if k.is_infinite() {
            if dk != 0.0 {
                return Err(Error::NoDerivative {
                    field: name.to_string(),
                    reason: "the rate of an infinite (rigid) stiffness has no derivative".into(),
                });
            }
            self.constraints.push(dg);
            self.constraint_sources.push(name.to_string());
        } else if self.is_rigid(&g, k, c) {
            self.constraints.push(dg);
            self.constraint_sources.push(name.to_string());
            return Ok(());
        } else {
            Self::add_d_outer(&mut self.stiffness, &g, &dg, k, dk);
        }
        Self::add_d_outer(&mut self.damping, &g, &dg, c, dc);
        Ok(())
    }
    /// Derivative of [`RootRows::add_loss`]: `d(η k gᵀg)`.
    pub(crate) fn add_d_loss(&mut self, g: [f64; 5], dg: [f64; 5], (k, dk): (f64, f64), (eta, deta): (f64, f64)) {
        if !self.is_rigid(&g, k, 0.0) {
            Self::add_d_outer(&mut self.structural, &g, &dg, eta * k, deta * k + eta * dk);
        }
    }
    fn add_d_outer(m: &mut [[f64; 5]; 5], g: &[f64; 5], dg: &[f64; 5], k: f64, dk: f64) {
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += dk * g[i] * g[j] + k * (dg[i] * g[j] + g[i] * dg[j]);
            }
        }
    }
    /// True when some element has a non-zero loss factor (the complex
    /// eigen-problem of docs/theory.md §4).
    pub fn has_structural_damping(&self) -> bool {
        self.structural.iter().flatten().any(|&x| x != 0.0)
    }
    /// True when any row is damped.
    pub fn has_damping(&self) -> bool {
        self.damping.iter().flatten().any(|&x| x != 0.0)
    }
}

/// Derivative of [`point_row`] for rates `dp` of the position and `dd` of
/// the (unit) direction.
pub fn d_point_row(p: [f64; 3], d: [f64; 3], dp: [f64; 3], dd: [f64; 3]) -> [f64; 5] {
    let a = point_row(dp, d);
    let b = point_row([0.0; 3], d);
    let c = point_row(p, dd);
    std::array::from_fn(|i| a[i] - b[i] + c[i])
}

/// Row of a point element at `p` along the unit direction `d`:
/// `g = [d_y, x d_y − y d_x, d_z, x d_z − z d_x, y d_z − z d_y]`.
pub fn point_row(p: [f64; 3], d: [f64; 3]) -> [f64; 5] {
    let [x, y, z] = p;
    let [dx, dy, dz] = d;
    [dy, x * dy - y * dx, dz, x * dz - z * dx, y * dz - z * dy]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_row_is_the_stretch_of_a_rigid_motion() {
        // δ = d·(t + θ×P), θ = (φ, −β, ξ), t = (0, v₀, w₀) (docs/theory.md §1).
        let p = [0.3, -0.2, 0.7];
        let d: [f64; 3] = [0.2, 0.5, -0.4];
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let d = d.map(|x| x / n);
        let q = [0.01, -0.02, 0.03, 0.015, -0.025];
        let th = [q[4], -q[3], q[1]];
        let cr = [th[1] * p[2] - th[2] * p[1], th[2] * p[0] - th[0] * p[2], th[0] * p[1] - th[1] * p[0]];
        let dr = [cr[0], q[0] + cr[1], q[2] + cr[2]];
        let delta: f64 = (0..3).map(|i| d[i] * dr[i]).sum();
        let g = point_row(p, d);
        let got: f64 = (0..5).map(|i| g[i] * q[i]).sum();
        assert!((delta - got).abs() < 1e-16);
    }
}
