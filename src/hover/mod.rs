//! Hover aeroelastic stability (docs/theory.md §9): the steady hover
//! deflection under centrifugal and aerodynamic loads with uniform momentum
//! inflow, found by Newton's method in the generalized coordinates, and the
//! modes of the equations linearized about it.
//!
//! ```
//! use rotormodes::aero::{Aerodynamics, Chord};
//! use rotormodes::hover::HoverPoint;
//! use rotormodes::retention::{Hinge, PitchLink, RootSprings};
//! use rotormodes::{Blade, HingeKind, ModeCounts, Retention, Rotor};
//! // A stiff blade on a flap hinge at the rotor centre, lag held, no drag:
//! // at zero collective its flap roots are −γ/16 ± i√(1 − (γ/16)²) per rev
//! // (W. Johnson, Helicopter Theory, §9.2), γ the Lock number.
//! let blade = Blade::uniform(6.0, 0.0, 10.0, 1e-6, 1e-6, 1e11, 1e11, 1e9, vec![], ModeCounts::new(2, 2, 1))?;
//! let inf = f64::INFINITY;
//! let mut ret = Retention::free();
//! ret.add(None, Hinge { at: 0.0, kind: HingeKind::Both })?;
//! ret.add(None, RootSprings { k_y: 0.0, k_z: 0.0, k_xi: inf, k_beta: 0.0, k_theta: 0.0 })?;
//! ret.add(None, PitchLink { k_c: inf, e_theta: 0.2, delta3_deg: 0.0, hinge: 0.0 })?;
//! let mut air = Aerodynamics::new(4, Chord::Constant(0.4))?;
//! air.drag_coefficient = 0.0;
//! let h = Rotor::new(blade.clone(), ret).hover(&HoverPoint::new(300.0, 0.0), &air)?;
//! let flap = h.modes.kinds.iter().position(|k| k.to_string() == "flap 1").unwrap();
//! let gamma = air.lock_number(&blade);
//! assert!((h.modes.damping_ratio()[flap] - gamma / 16.0).abs() < 1e-4);
//! # Ok::<(), rotormodes::Error>(())
//! ```

mod kinematics;
mod loads;
pub mod sensitivity;
mod sweep;
#[cfg(test)]
mod tests;

use std::f64::consts::PI;
use std::sync::Arc;

use faer::linalg::solvers::Solve;
use faer::{c64, Mat};

use crate::aero::Aerodynamics;
use crate::assembly::{Method, System};
use crate::blade::BladeMatrices;
use crate::eigen;
use crate::error::{finite, Error, Result};
use crate::modes::Modes;
use crate::retention::{point_row, HardwareMass, Kind, Load, RootRows};
use crate::rotor::{Operating, Rotor};
use kinematics::Geometry;
use loads::State;
pub use sweep::{HoverSweep, Swept};

/// Where a hover solve is made.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HoverPoint {
    /// Rotor speed (rpm, > 0).
    pub rpm: f64,
    /// Collective `θ₀` (degrees): the root pitch at zero flap.
    pub collective_deg: f64,
    /// Precone `β_p` (degrees) of the root body.
    pub precone_deg: f64,
}

impl HoverPoint {
    /// At `rpm` and `collective_deg`, no precone.
    pub fn new(rpm: f64, collective_deg: f64) -> HoverPoint {
        HoverPoint { rpm, collective_deg, precone_deg: 0.0 }
    }
    /// Checks the point: a finite rotor speed > 0, finite angles, precone
    /// within ±90°.
    pub fn check(&self) -> Result<()> {
        if !(self.rpm.is_finite() && self.rpm > 0.0) {
            return Err(Error::invalid("rpm", self.rpm, "a finite rotor speed > 0 (hover needs rotation)"));
        }
        finite("collective_deg", self.collective_deg)?;
        finite("precone_deg", self.precone_deg)?;
        if !(self.precone_deg.abs() < 90.0) {
            return Err(Error::invalid("precone_deg", self.precone_deg, "an angle in (-90, 90) degrees"));
        }
        Ok(())
    }
    fn omega(&self) -> f64 {
        self.rpm * PI / 30.0
    }
}

/// The steady hover state (docs/theory.md §9, "Equilibrium").
#[derive(Debug, Clone, PartialEq)]
pub struct Equilibrium {
    /// Steady generalized coordinates `q₀` (the blade's, as [`Modes::vectors`]).
    pub q: Vec<f64>,
    /// Induced inflow ratio `λ = v_i/(ΩR)`.
    pub inflow: f64,
    /// Rotor thrust (N, all blades).
    pub thrust: f64,
    /// `C_T = T/(ρπR²(ΩR)²)`.
    pub thrust_coefficient: f64,
    /// Aerodynamic torque the shaft supplies (N·m, all blades).
    pub torque: f64,
    /// `C_Q = Q/(ρπR³(ΩR)²)`, equal to the power coefficient `C_P`.
    pub torque_coefficient: f64,
    /// Tip coning: the angle of the attachment-to-tip line above the plane
    /// of rotation (rad; precone included).
    pub coning: f64,
    /// Tip lag: the angle of that line ahead of the radial plane (rad;
    /// lead positive, negative in hover).
    pub lag: f64,
    /// Steady root pitch `θ₀ + φ₀` (rad): the collective less what `δ3`
    /// and the pitch link's flexibility take away.
    pub pitch: f64,
    /// Steady root flap `β₀` and lag `ξ₀` angles of the root body (rad).
    pub root_flap: f64,
    /// See [`Equilibrium::root_flap`].
    pub root_lag: f64,
    /// Newton steps taken (all passes).
    pub iterations: usize,
}

/// Hover modes about the steady state (docs/theory.md §9).
#[derive(Debug, Clone)]
pub struct Hover {
    /// The modes of the linearized equations (names, damping, vectors as
    /// [`Rotor::modes`] gives them).
    pub modes: Modes,
    /// The steady state they are linearized about.
    pub equilibrium: Equilibrium,
    /// Where.
    pub point: HoverPoint,
}

/// What every hover solve of a rotor with an [`Aerodynamics`] shares.
pub(crate) struct Context {
    geo: Geometry,
    aero: Aerodynamics,
}

impl Context {
    pub(crate) fn new(rotor: &Rotor, aero: &Aerodynamics) -> Result<Context> {
        aero.check_blade(rotor.blade())?;
        if rotor.retention().has_own_coordinates() {
            return Err(Error::Unsupported(
                "hover: a flexbeam with mass (its own coordinates) is not supported; give the flexbeam no mass".into(),
            ));
        }
        Ok(Context { geo: Geometry::new(rotor.blade(), aero), aero: aero.clone() })
    }
}

/// The structural system at the steady root pitch `θ_s` (rad) and the
/// parts the exact inertial terms replace: `(bm, sys, A − A_bend, B − ΩG,
/// C − Ω²K_Ω)`.
struct Structure {
    bm: Arc<BladeMatrices>,
    sys: System,
    a_lin: Mat<f64>,
    b_lin: Mat<f64>,
    k_lin: Mat<f64>,
    f_hw: Vec<f64>,
    /// The retention's rows and the load they are formed at.
    rows: RootRows,
    load: Load,
}

fn structure(rotor: &Rotor, point: &HoverPoint, theta_s: f64) -> Result<Structure> {
    let op = Operating { rpm: point.rpm, collective_deg: theta_s.to_degrees(), coning_deg: point.precone_deg };
    let (bm, sys) = rotor.system(&op, Method::Lagrange)?;
    let n = bm.layout.n();
    if sys.a.nrows() != n {
        return Err(Error::Unsupported("hover: the retention adds coordinates".into()));
    }
    let nb = bm.layout.nv + bm.layout.nw;
    let om = op.omega();
    let a_lin = Mat::from_fn(n, n, |i, j| sys.a[(i, j)] - if i < nb && j < nb { bm.a[(i, j)] } else { 0.0 });
    let b_lin = Mat::from_fn(n, n, |i, j| sys.b[(i, j)] - om * bm.g[(i, j)]);
    let k_lin = Mat::from_fn(n, n, |i, j| sys.c[(i, j)] - om * om * bm.k_omega[(i, j)]);
    let f_hw = hardware_force(rotor, &op, &bm);
    let frame = rotor.root_frame(&op);
    let ret = rotor.retention();
    let rows = ret.rows_on(bm.tension_root, om, op.collective(), &frame);
    let t0 = om * om * (bm.tension_root + ret.inertia(&frame).tension);
    let load = Load { t0, omega: om, collective: op.collective(), frame };
    Ok(Structure { bm, sys, a_lin, b_lin, k_lin, f_hw, rows, load })
}

/// The steady centrifugal force of the root hardware on the root DOFs at
/// the precone (`−∂V/∂q` at `q = 0`, docs/theory.md §9): the mass's
/// `mΩ²(R_p E)ᵀ(r_x, r_y, 0)` and the rotary inertia's `−Ω²Θᵀ(k × Jk)`.
fn hardware_force(rotor: &Rotor, op: &Operating, bm: &BladeMatrices) -> Vec<f64> {
    let mut f = vec![0.0; bm.layout.n()];
    let root = bm.layout.root();
    let w2 = op.omega() * op.omega();
    let (sb, cb) = op.coning().sin_cos();
    let ea = rotor.blade().attachment();
    for part in rotor.retention().parts() {
        let Some(hw) = HardwareMass::of(&part.kind) else { continue };
        let p = hw.at;
        // Hub position and the in-plane radius vector.
        let rx = ea + cb * p[0] - sb * p[2];
        let ry = p[1];
        for (d, dh) in
            [([1.0, 0.0, 0.0], [cb, 0.0, sb]), ([0.0, 1.0, 0.0], [0.0, 1.0, 0.0]), ([0.0, 0.0, 1.0], [-sb, 0.0, cb])]
        {
            let g = point_row(p, d);
            let load = hw.mass * w2 * (dh[0] * rx + dh[1] * ry);
            for (i, gi) in g.iter().enumerate() {
                f[root[i]] += load * gi;
            }
        }
        // Rotary inertia: V = −½Ω² k_bᵀJk_b, k_b = (sin β_p, 0, cos β_p).
        let kb = [sb, 0.0, cb];
        let jk = [hw.inertia[0] * kb[0], hw.inertia[1] * kb[1], hw.inertia[2] * kb[2]];
        let c = [kb[1] * jk[2] - kb[2] * jk[1], kb[2] * jk[0] - kb[0] * jk[2], kb[0] * jk[1] - kb[1] * jk[0]];
        f[root[4]] -= w2 * c[0];
        f[root[3]] += w2 * c[1];
        f[root[1]] -= w2 * c[2];
    }
    f
}

/// The equilibrium residual and Jacobian at `q`, `λ`, on the null space
/// `Z`: `(r, J)` over `(p, λ)`.
struct Newton<'a> {
    ctx: &'a Context,
    st: &'a Structure,
    point: &'a HoverPoint,
}

impl Newton<'_> {
    fn ct_scale(&self) -> f64 {
        let r = self.ctx.geo.radius;
        let tip = self.point.omega() * r;
        f64::from(self.ctx.aero.blades) / (self.ctx.aero.air_density * PI * r * r * tip * tip)
    }

    fn state(&self, lambda: f64) -> State {
        State {
            omega: self.point.omega(),
            precone: self.point.precone_deg.to_radians(),
            collective: self.point.collective_deg.to_radians(),
            inflow: lambda,
        }
    }

    fn eval(&self, q: &[f64], lambda: f64) -> (Vec<f64>, Mat<f64>, loads::Aero) {
        let geo = &self.ctx.geo;
        let state = self.state(lambda);
        let poses = loads::poses(geo, q, state.precone);
        let aero = loads::aero(geo, &poses, q, None, &state);
        let inert = loads::inertial(geo, &poses, q, &state);
        let n = q.len();
        let k = &self.st.k_lin;
        let z = &self.st.sys.z;
        let r: Vec<f64> = (0..n)
            .map(|i| aero.q[i] - (0..n).map(|j| k[(i, j)] * q[j]).sum::<f64>() - inert.grad[i] + self.st.f_hw[i])
            .collect();
        let jq = Mat::from_fn(n, n, |i, j| aero.dq[(i, j)] - k[(i, j)] - inert.hess[(i, j)]);
        let m = z.ncols();
        let zr = z.transpose() * &jq * z;
        let s = self.ct_scale();
        let mut res = vec![0.0; m + 1];
        let mut jac = Mat::<f64>::zeros(m + 1, m + 1);
        for a in 0..m {
            res[a] = (0..n).map(|i| z[(i, a)] * r[i]).sum();
            for b in 0..m {
                jac[(a, b)] = zr[(a, b)];
            }
            jac[(a, m)] = (0..n).map(|i| z[(i, a)] * aero.dlambda[i]).sum();
            jac[(m, a)] = -0.5 * s * (0..n).map(|i| aero.dthrust[i] * z[(i, a)]).sum::<f64>();
        }
        res[m] = lambda * lambda.abs() - 0.5 * s * aero.thrust;
        jac[(m, m)] = 2.0 * lambda.abs() - 0.5 * s * aero.dthrust_lambda;
        (res, jac, aero)
    }

    /// Newton from `q`, `λ` (projected on the null space): the converged
    /// `(q, λ)` and the steps taken.
    fn solve(&self, q: &[f64], lambda: f64) -> Result<(Vec<f64>, f64, usize)> {
        let z = &self.st.sys.z;
        let (n, m) = (z.nrows(), z.ncols());
        let mut y: Vec<f64> = (0..m).map(|a| (0..n).map(|i| z[(i, a)] * q[i]).sum()).collect();
        y.push(lambda);
        let q_of = |y: &[f64]| -> Vec<f64> { (0..n).map(|i| (0..m).map(|a| z[(i, a)] * y[a]).sum()).collect() };
        let (mut res, mut jac, _) = self.eval(&q_of(&y), y[m]);
        let scale: Vec<f64> = (0..=m).map(|i| 1.0 / jac[(i, i)].abs().max(f64::MIN_POSITIVE)).collect();
        let merit = |r: &[f64]| r.iter().zip(&scale).map(|(x, s)| (x * s).powi(2)).sum::<f64>().sqrt();
        let mut cur = merit(&res);
        for it in 1..=60 {
            let rhs = Mat::<f64>::from_fn(m + 1, 1, |i, _| -res[i]);
            let dy = jac.full_piv_lu().solve(&rhs);
            if (0..=m).any(|i| !dy[(i, 0)].is_finite()) {
                return Err(Error::Numerical(
                    "hover equilibrium: singular Jacobian (a root motion without stiffness?)".into(),
                ));
            }
            let mut t = 1.0;
            let mut next = None;
            for _ in 0..12 {
                let trial: Vec<f64> = (0..=m).map(|i| y[i] + t * dy[(i, 0)]).collect();
                let (r2, j2, _) = self.eval(&q_of(&trial), trial[m]);
                let mt = merit(&r2);
                if mt.is_finite() && (mt < cur || mt < 1e-13) {
                    next = Some((trial, r2, j2, mt));
                    break;
                }
                t *= 0.5;
            }
            let Some((trial, r2, j2, mt)) = next else {
                if cur < 1e-10 * (1.0 + y.iter().fold(0.0f64, |a, b| a.max(b.abs()))) {
                    return Ok((q_of(&y), y[m], it));
                }
                return Err(Error::Numerical(format!(
                    "hover equilibrium: Newton stalled at residual {cur:.3e} (collective {} deg, {} rpm)",
                    self.point.collective_deg, self.point.rpm
                )));
            };
            let step = (0..=m).map(|i| (trial[i] - y[i]).abs()).fold(0.0, f64::max);
            let size = trial.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            y = trial;
            res = r2;
            jac = j2;
            cur = mt;
            if step <= 1e-12 * (1.0 + size) || cur < 1e-14 * (1.0 + size) {
                return Ok((q_of(&y), y[m], it));
            }
        }
        Err(Error::Numerical(format!(
            "hover equilibrium: no convergence in 60 Newton steps (residual {cur:.3e}, collective {} deg)",
            self.point.collective_deg
        )))
    }
}

/// Uniform inflow of blade-element-momentum theory for an untwisted blade
/// without cutout, `λ = (σa/16)(√(1 + 64θ/(3σa)) − 1)` (signed): Newton's
/// starting point.
fn inflow_guess(ctx: &Context, rotor: &Rotor, theta: f64) -> f64 {
    let sa = ctx.aero.solidity(rotor.blade()) * ctx.aero.lift_slope;
    let l = sa / 16.0 * ((1.0 + 64.0 * theta.abs() / (3.0 * sa)).sqrt() - 1.0);
    l.copysign(theta)
}

impl Rotor {
    /// Hover modes at `point` with the aerodynamics `aero` (docs/theory.md
    /// §9): the steady deflection and inflow by Newton's method, then the
    /// modes of the equations linearized about them (inflow frozen).
    pub fn hover(&self, point: &HoverPoint, aero: &Aerodynamics) -> Result<Hover> {
        point.check()?;
        let ctx = Context::new(self, aero)?;
        self.hover_in(&ctx, point, None)
    }

    /// [`Rotor::hover`] in a built context, Newton started from `start`.
    pub(crate) fn hover_in(&self, ctx: &Context, point: &HoverPoint, start: Option<&Equilibrium>) -> Result<Hover> {
        point.check()?;
        let (eq, st) = self.equilibrium(ctx, point, start)?;
        let modes = self.hover_modes(ctx, point, &eq, &st, &Perturb::default())?;
        Ok(Hover { modes, equilibrium: eq, point: *point })
    }

    fn equilibrium(
        &self,
        ctx: &Context,
        point: &HoverPoint,
        start: Option<&Equilibrium>,
    ) -> Result<(Equilibrium, Structure)> {
        let theta0 = point.collective_deg.to_radians();
        let n = self.blade().layout().n();
        let phi0 = self.blade().layout().root()[4];
        let (mut q, mut lambda) = match start {
            Some(e) if e.q.len() == n => (e.q.clone(), e.inflow),
            _ => (vec![0.0; n], inflow_guess(ctx, self, theta0)),
        };
        let mut theta_s = theta0 + q[phi0];
        let mut iterations = 0;
        for pass in 0..30 {
            let st = structure(self, point, theta_s)?;
            let newton = Newton { ctx, st: &st, point };
            let (q2, l2, it) = newton.solve(&q, lambda)?;
            iterations += it;
            q = q2;
            lambda = l2;
            let next = theta0 + q[phi0];
            if (next - theta_s).abs() <= 1e-12 || pass == 29 {
                let (_, _, aero) = newton.eval(&q, lambda);
                let eq = self.summarize(ctx, point, &q, lambda, &aero, next, iterations, newton.ct_scale());
                return Ok((eq, st));
            }
            theta_s = next;
        }
        unreachable!("the pass loop returns on its last pass")
    }

    #[allow(clippy::too_many_arguments)]
    fn summarize(
        &self,
        ctx: &Context,
        point: &HoverPoint,
        q: &[f64],
        lambda: f64,
        aero: &loads::Aero,
        pitch: f64,
        iterations: usize,
        ct_scale: f64,
    ) -> Equilibrium {
        let geo = &ctx.geo;
        let tip = geo.pose(&geo.tip, q, point.precone_deg.to_radians());
        let d = [tip.r[0] - geo.attachment, tip.r[1], tip.r[2]];
        let nbl = f64::from(ctx.aero.blades);
        let r = geo.radius;
        let root = geo.lay.root();
        Equilibrium {
            q: q.to_vec(),
            inflow: lambda,
            thrust: nbl * aero.thrust,
            thrust_coefficient: ct_scale * aero.thrust,
            torque: -nbl * aero.torque,
            torque_coefficient: -ct_scale * aero.torque / r,
            coning: d[2].atan2(d[0]),
            lag: d[1].atan2(d[0].hypot(d[2])),
            pitch,
            root_flap: q[root[3]],
            root_lag: q[root[1]],
            iterations,
        }
    }
}

/// What a perturbation solve may leave out (to measure what a term is
/// worth, docs/theory.md §9): the steady lag of the blade (set to zero in
/// the linearization only).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Perturb {
    /// Linearize as if the steady lag deflection were zero.
    pub drop_lag: bool,
}

/// The matrices of the linearized hover equations about `eq` over the
/// blade's coordinates: `(A, B, C, D)`, with `D` the retention's structural
/// damping.
fn hover_matrices(
    ctx: &Context,
    point: &HoverPoint,
    eq: &Equilibrium,
    st: &Structure,
    perturb: &Perturb,
) -> [Mat<f64>; 4] {
    let geo = &ctx.geo;
    let mut q = eq.q.clone();
    if perturb.drop_lag {
        for a in 0..geo.lay.nv {
            q[a] = 0.0;
        }
    }
    let state = State {
        omega: point.omega(),
        precone: point.precone_deg.to_radians(),
        collective: point.collective_deg.to_radians(),
        inflow: eq.inflow,
    };
    let poses = loads::poses(geo, &q, state.precone);
    let aero = loads::aero(geo, &poses, &q, None, &state);
    let inert = loads::inertial(geo, &poses, &q, &state);
    let n = q.len();
    let a = Mat::from_fn(n, n, |i, j| st.a_lin[(i, j)] + inert.mass[(i, j)]);
    let b = Mat::from_fn(n, n, |i, j| st.b_lin[(i, j)] + inert.gyro[(i, j)] - aero.dqdot[(i, j)]);
    let c = Mat::from_fn(n, n, |i, j| st.k_lin[(i, j)] + inert.hess[(i, j)] - aero.dq[(i, j)]);
    [a, b, c, st.sys.d.clone()]
}

impl Rotor {
    fn hover_modes(
        &self,
        ctx: &Context,
        point: &HoverPoint,
        eq: &Equilibrium,
        st: &Structure,
        perturb: &Perturb,
    ) -> Result<Modes> {
        let [a, b, c, d] = hover_matrices(ctx, point, eq, st, perturb);
        let sys = &st.sys;
        let (ar, br, cr, dr) = (sys.project(&a), sys.project(&b), sys.project(&c), sys.project(&d));
        let structural = (0..dr.ncols()).any(|j| dr.col_as_slice(j).iter().any(|&x| x != 0.0));
        let mut spec = if structural {
            eigen::quadratic_complex(&ar, &br, &cr, &dr, true)?
        } else {
            eigen::quadratic(&ar, &br, &cr, true)?
        };
        spec.vectors = expand(&sys.z, &spec);
        let omega = point.omega();
        let omega_ref = self.blade().highest_retained_frequency().max(omega);
        Ok(Modes::from_spectrum(self.blade_arc(), &st.bm, omega, spec, omega_ref, sys.warnings.clone()))
    }

    /// Hover modes with the linearization changed by `perturb` (to measure
    /// what a term of docs/theory.md §9 is worth).
    pub fn hover_perturbed(&self, point: &HoverPoint, aero: &Aerodynamics, perturb: &Perturb) -> Result<Hover> {
        point.check()?;
        let ctx = Context::new(self, aero)?;
        let (eq, st) = self.equilibrium(&ctx, point, None)?;
        let modes = self.hover_modes(&ctx, point, &eq, &st, perturb)?;
        Ok(Hover { modes, equilibrium: eq, point: *point })
    }
}

/// `q = Z p` for the roots a result keeps (`Im λ ≥ 0`).
fn expand(z: &Mat<f64>, spec: &eigen::Spectrum) -> Mat<c64> {
    let (n, m) = (z.nrows(), z.ncols());
    Mat::<c64>::from_fn(n, spec.lambda.len(), |i, k| {
        if spec.lambda[k].im < 0.0 {
            return c64::new(0.0, 0.0);
        }
        (0..m).map(|j| spec.vectors[(j, k)] * z[(i, j)]).sum()
    })
}
