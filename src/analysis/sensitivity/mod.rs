//! Design sensitivities (docs/theory.md §8): the first derivatives of every
//! mode's eigenvalue, natural frequency and damping ratio with respect to
//! retention parameters and the operating point, from one solve.
//!
//! For a simple eigenvalue of the bordered (Lagrange) pencil
//! `T(λ) = [[P(λ), Gᵀ], [G, 0]]`, `P(λ) = λ²A + λB + C + iD`, with right
//! vector `(x, μ)` and left vector `(y, ν)` (`yᵀP + νᵀG = 0`, `Gy = 0`):
//!
//! ```text
//! dλ/dp = −(yᵀ ∂P x + yᵀ ∂Gᵀ μ + νᵀ ∂G x) / yᵀ(2λA + B)x
//! ```
//!
//! so a constraint row that moves with the geometry (a rigid pitch link's
//! δ3, a hinge station) enters through its derivative `∂G` and the
//! multipliers, with no derivative of the null-space basis.

use std::f64::consts::PI;

use faer::{c64, Mat};

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::Modes;
use crate::retention::Load;
use crate::rotor::{Operating, Rotor};

pub use super::solve_for::{Solved, Target};
use super::OPERATING_PARAMS;

/// Relative separation `|λ − μ| / |λ|` below which two eigenvalues count as
/// repeated: their derivatives depend on the direction of the change.
pub const REPEATED_TOLERANCE: f64 = 1e-6;

/// Relative separation `2 Im λ / |λ|` of a pair from its conjugate below
/// which the mode counts as at an exceptional point (about to turn into two
/// real roots), where `dλ/dp` grows without bound.
pub const EXCEPTIONAL_TOLERANCE: f64 = 1e-3;

/// Eigenvalue condition number `‖x‖‖y‖‖2λA + B‖ / |yᵀ(2λA + B)x|` above
/// which a derivative is masked as nearly defective.
pub const CONDITION_LIMIT: f64 = 1e8;

/// Step (rad) of the central difference of the blade matrices in the
/// collective and coning (the eigen-part stays analytic).
pub const ANGLE_STEP: f64 = 2e-4;

/// Whether one derivative is defined, and why not.
#[derive(Debug, Clone, PartialEq)]
pub enum Validity {
    /// Defined (a simple eigenvalue, a differentiable parameter).
    Valid,
    /// The eigenvalue is repeated (within [`REPEATED_TOLERANCE`]).
    Repeated,
    /// The mode is at an exceptional point: a pair about to turn overdamped
    /// (within [`EXCEPTIONAL_TOLERANCE`]) or nearly defective
    /// ([`CONDITION_LIMIT`]).
    Exceptional,
    /// The parameter has no derivative here (the rate of a rigid element).
    Undefined(String),
}

impl Validity {
    /// `None` when valid, else a sentence saying why not.
    pub fn reason(&self) -> Option<String> {
        match self {
            Validity::Valid => None,
            Validity::Repeated => Some("repeated eigenvalue: the derivative depends on the direction of change".into()),
            Validity::Exceptional => Some(
                "exceptional point: the pair is (nearly) defective, about to turn into two real roots (overdamped)"
                    .into(),
            ),
            Validity::Undefined(why) => Some(why.clone()),
        }
    }
}

/// First derivatives of every oscillatory mode (the order of
/// [`Rotor::modes`]) with respect to named parameters. Entries that are not
/// defined are `NaN` with their [`Validity`] saying why.
#[derive(Debug, Clone)]
pub struct Sensitivities {
    /// Parameter names, in the order asked.
    pub params: Vec<String>,
    /// Their values at the solve (SI; degrees and rpm where the name says so).
    pub values: Vec<f64>,
    /// The modes' names (as [`crate::Modes::labels`]).
    pub kinds: Vec<String>,
    /// The eigenvalues `λ` differentiated.
    pub eigenvalues: Vec<c64>,
    /// `dλ/dp` (rad/s per unit of the parameter), `[mode][param]`.
    pub d_eigenvalue: Vec<Vec<c64>>,
    /// `dω/dp` of the natural frequency `ω = |λ|`, `[mode][param]`.
    pub d_frequency: Vec<Vec<f64>>,
    /// `dζ/dp` of the damping ratio `ζ = −Re λ/|λ|`, `[mode][param]`.
    pub d_damping_ratio: Vec<Vec<f64>>,
    /// Whether each entry is defined, `[mode][param]`.
    pub validity: Vec<Vec<Validity>>,
    /// Notes (masked entries, redundant constraints, residuals).
    pub warnings: Vec<String>,
    /// Largest normwise backward error of the right and left eigenvectors
    /// used (on the null space of the constraints).
    pub residual: f64,
}

impl Sensitivities {
    /// The [`Validity::Valid`] mask, `[mode][param]`.
    pub fn valid(&self) -> Vec<Vec<bool>> {
        self.validity.iter().map(|r| r.iter().map(|v| *v == Validity::Valid).collect()).collect()
    }

    /// Normalized sensitivities `[mode][param]`: `(p/ω) dω/dp` (percent of
    /// frequency per percent of the parameter) and `(p/100) dζ/dp` (change
    /// of the damping ratio per percent of the parameter). Zero for a
    /// parameter whose value is zero.
    pub fn normalized(&self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let f: Vec<Vec<f64>> = self
            .d_frequency
            .iter()
            .zip(&self.eigenvalues)
            .map(|(r, l)| {
                r.iter().zip(&self.values).map(|(d, p)| if *p == 0.0 { 0.0 } else { p / l.norm() * d }).collect()
            })
            .collect();
        let z = self
            .d_damping_ratio
            .iter()
            .map(|r| r.iter().zip(&self.values).map(|(d, p)| if *p == 0.0 { 0.0 } else { p / 100.0 * d }).collect())
            .collect();
        (f, z)
    }

    /// A printable table: one row per mode and parameter, with the
    /// normalized sensitivities.
    pub fn table(&self) -> String {
        let (nf, nz) = self.normalized();
        let w = self.params.iter().map(|p| p.len()).max().unwrap_or(9).max(9);
        let mut s = format!(
            " #  {:<10} {:<w$} {:>14} {:>14} {:>12} {:>12}\n",
            "mode", "parameter", "dω/dp", "dζ/dp", "%ω per %p", "Δζ per %p"
        );
        for (m, k) in self.kinds.iter().enumerate() {
            for (j, p) in self.params.iter().enumerate() {
                let row = match self.validity[m][j].reason() {
                    None => format!(
                        "{:14.6e} {:14.6e} {:12.6} {:12.3e}",
                        self.d_frequency[m][j], self.d_damping_ratio[m][j], nf[m][j], nz[m][j]
                    ),
                    Some(r) => format!("  masked: {r}"),
                };
                s.push_str(&format!("{:2}  {:<10} {:<w$} {row}\n", m + 1, k, p));
            }
        }
        s
    }
}

/// The derivative of the pencil for one parameter: full `N × N` parts
/// (blade matrices, gyroscopic and centrifugal terms), the 5×5 root block
/// and the constraint rows' derivatives.
struct Pencil {
    full: Option<(Mat<f64>, Mat<f64>, Mat<f64>)>,
    a5: [[f64; 5]; 5],
    b5: [[f64; 5]; 5],
    c5: [[f64; 5]; 5],
    d5: [[f64; 5]; 5],
    dg: Vec<[f64; 5]>,
    undefined: Option<String>,
}

impl Pencil {
    /// The root block of `d` at rotor speed `omega` (rad/s), times `scale`:
    /// a hardware mass's blocks enter `A`, `ΩB` and `Ω²C`.
    fn root(d: crate::retention::DRows, scale: f64, omega: f64) -> Pencil {
        let s = |m: [[f64; 5]; 5]| m.map(|r| r.map(|x| x * scale));
        let inr = &d.rows.inertia;
        let plus = |a: &[[f64; 5]; 5], b: &[[f64; 5]; 5], w: f64| -> [[f64; 5]; 5] {
            std::array::from_fn(|i| std::array::from_fn(|j| a[i][j] + w * b[i][j]))
        };
        Pencil {
            full: None,
            a5: s(inr.mass),
            b5: s(plus(&d.rows.damping, &inr.gyroscopic, omega)),
            c5: s(plus(&d.rows.stiffness, &inr.centrifugal, omega * omega)),
            d5: s(d.rows.structural),
            dg: d.rows.constraints.iter().map(|r| r.map(|x| x * scale)).collect(),
            undefined: d.undefined,
        }
    }
}

pub(super) fn unknown(rotor: &Rotor, name: &str) -> Error {
    let mut names = rotor.retention().param_names();
    names.extend(OPERATING_PARAMS.iter().map(|s| s.to_string()));
    Error::UnknownName { what: "sensitivity parameter".into(), name: name.into(), expected: names.join(", ") }
}

impl Rotor {
    /// First derivatives of every oscillatory mode at `op` with respect to
    /// `params`: any name of [`crate::Retention::param_names`], `"rpm"`,
    /// `"collective_deg"` or `"coning_deg"` (docs/theory.md §8). Analytic
    /// from one solve (left and right eigenvectors, each element's
    /// [`crate::retention::Element::d_rows`]); for the collective and the
    /// coning the blade matrices are differentiated by a central difference
    /// of step [`ANGLE_STEP`]. An unknown name is an error naming the
    /// accepted ones. A retention that adds coordinates (a flexbeam with
    /// mass, whose reduction changes with every parameter) is differentiated
    /// by central differences of the whole solve instead
    /// ([`DIFFERENCE_STEP`], modes matched by MAC), with a warning saying so.
    pub fn sensitivities(&self, op: &Operating, params: &[&str], method: Method) -> Result<Sensitivities> {
        op.check()?;
        let mut values = Vec::with_capacity(params.len());
        for &p in params {
            values.push(match p {
                "rpm" => op.rpm,
                "collective_deg" => op.collective_deg,
                "coning_deg" => op.coning_deg,
                _ => self.retention().param(p).map_err(|_| unknown(self, p))?,
            });
        }
        let mut warnings = Vec::new();
        for &p in params {
            let v = self.retention().param_values(p);
            if v.iter().any(|x| x.to_bits() != v[0].to_bits()) {
                warnings.push(format!(
                    "`{p}` addresses {} parts with different values ({}): its derivative moves them all together; name a part (`part.{p}`) for one",
                    v.len(),
                    v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", ")
                ));
            }
        }
        if self.retention().has_own_coordinates() {
            return self.sensitivities_by_difference(op, params, values, warnings, method);
        }
        let modes = self.modes(op, method)?;
        let (bm, sys) = self.system(op, method)?;
        let omega = op.omega();
        let frame = self.root_frame(op);
        let ret = self.retention();
        let hw = ret.inertia(&frame);
        let rows = ret.rows_on(bm.tension_root, omega, op.collective(), &frame);
        let load =
            Load { t0: omega * omega * (bm.tension_root + hw.tension), omega, collective: op.collective(), frame };
        let lay = bm.layout;
        let idx = lay.root();

        // Each parameter's pencil derivative.
        let mut pencils = Vec::with_capacity(params.len());
        for &p in params {
            let pencil = match p {
                "rpm" => {
                    // d/dΩ of ΩG + Ω²K_Ω + rows(Ω² T_r), per rpm.
                    let s = PI / 30.0;
                    let mut pen =
                        Pencil::root(ret.d_rows(&load, None)?, 2.0 * omega * (bm.tension_root + hw.tension) * s, omega);
                    // The hardware's ΩB and Ω²C.
                    for i in 0..5 {
                        for j in 0..5 {
                            pen.b5[i][j] += s * hw.gyroscopic[i][j];
                            pen.c5[i][j] += s * 2.0 * omega * hw.centrifugal[i][j];
                        }
                    }
                    let n = lay.n();
                    pen.full = Some((
                        Mat::zeros(n, n),
                        Mat::from_fn(n, n, |i, j| s * bm.g[(i, j)]),
                        Mat::from_fn(n, n, |i, j| s * 2.0 * omega * bm.k_omega[(i, j)]),
                    ));
                    pen
                }
                "collective_deg" | "coning_deg" => {
                    let (th, be) = (op.collective(), op.coning());
                    let h = ANGLE_STEP;
                    let (p1, m1) = if p == "collective_deg" {
                        (self.blade_matrices(th + h, be)?, self.blade_matrices(th - h, be)?)
                    } else {
                        (self.blade_matrices(th, be + h)?, self.blade_matrices(th, be - h)?)
                    };
                    let s = PI / 180.0 / (2.0 * h);
                    let n = lay.n();
                    // The retention at ±h: its tension, a flexbeam's twist, the hardware's frame.
                    let at = |bmx: &crate::blade::BladeMatrices, sign: f64| {
                        let (th, be) = if p == "collective_deg" { (th + sign * h, be) } else { (th, be + sign * h) };
                        let fr = crate::retention::RootFrame { coning: be, ..frame };
                        ret.rows_on(bmx.tension_root, omega, th, &fr)
                    };
                    let (rp, rm) = (at(&p1, 1.0), at(&m1, -1.0));
                    let mut d = crate::retention::RootRows::new();
                    d.add_scaled(&rp, 1.0);
                    d.add_scaled(&rm, -1.0);
                    d.constraints = vec![[0.0; 5]; rows.constraints.len()];
                    let mut pen = Pencil::root(crate::retention::DRows { rows: d, undefined: None }, s, omega);
                    pen.full = Some((
                        Mat::from_fn(n, n, |i, j| s * (p1.a[(i, j)] - m1.a[(i, j)])),
                        Mat::from_fn(n, n, |i, j| s * omega * (p1.g[(i, j)] - m1.g[(i, j)])),
                        Mat::from_fn(n, n, |i, j| {
                            s * (p1.k_e[(i, j)] - m1.k_e[(i, j)]
                                + omega * omega * (p1.k_omega[(i, j)] - m1.k_omega[(i, j)]))
                        }),
                    ));
                    pen
                }
                _ => Pencil::root(ret.d_rows(&load, Some(p))?, 1.0, omega),
            };
            pencils.push(pencil);
        }

        // Least-squares multipliers: pinv(Gᵀ) over the raw constraint rows.
        let g = &rows.constraints;
        let pinv = pinv_transpose(g)?;
        if g.len() > pinv.1 {
            warnings.push(format!(
                "{} constraint rows but only {} independent: the derivatives through them use least-squares multipliers",
                g.len(),
                pinv.1
            ));
        }
        let pinv = pinv.0;

        let (a, b, c, d) = (&sys.a, &sys.b, &sys.c, &sys.d);
        let n = lay.n();
        let symmetric = (0..n).all(|i| (0..i).all(|j| b[(i, j)] == b[(j, i)]));
        let reduced = sys.reduced();
        let dr = sys.project(d);
        let norms = (reduced.0.norm_l2(), reduced.1.norm_l2(), reduced.2.norm_l2() + dr.norm_l2());
        let (na, nb) = (a.norm_l2(), b.norm_l2());

        let n_modes = modes.len();
        let mut d_eig = vec![vec![c64::new(f64::NAN, 0.0); params.len()]; n_modes];
        let mut validity = vec![vec![Validity::Valid; params.len()]; n_modes];
        let mut residual = 0.0f64;
        for k in 0..n_modes {
            let lam = modes.eigenvalues[k];
            let x: Vec<c64> = modes.vectors.col_as_slice(k).to_vec();
            let (y, res) = if symmetric {
                // P(λ) complex symmetric: the left vector is the right one.
                let w = zt(&sys.z, &x);
                (x.clone(), backward_error(&reduced, &dr, norms, lam, &w, false))
            } else {
                left_vector(&sys.z, &reduced, &dr, norms, lam, &x)?
            };
            let res_r = backward_error(&reduced, &dr, norms, lam, &zt(&sys.z, &x), false);
            residual = residual.max(res).max(res_r);
            // Denominator yᵀ(2λA + B)x.
            let mut den = c64::new(0.0, 0.0);
            for i in 0..n {
                let mut r = c64::new(0.0, 0.0);
                for j in 0..n {
                    r += (2.0 * lam * a[(i, j)] + b[(i, j)]) * x[j];
                }
                den += y[i] * r;
            }
            let (nx, ny) = (norm(&x), norm(&y));
            let kappa = nx * ny * (2.0 * lam.norm() * na + nb) / den.norm();
            // Multipliers from the root rows of P(λ)x and P(λ)ᵀy.
            let pr = |v: &[c64], transpose: bool| -> [c64; 5] {
                std::array::from_fn(|t| {
                    let i = idx[t];
                    (0..n)
                        .map(|j| {
                            let (r, s) = if transpose { (j, i) } else { (i, j) };
                            (lam * lam * a[(r, s)] + lam * b[(r, s)] + c64::new(c[(r, s)], d[(r, s)])) * v[j]
                        })
                        .sum()
                })
            };
            let mu = mult(&pinv, &pr(&x, false));
            let nu = mult(&pinv, &pr(&y, true));
            let (xr, yr): ([c64; 5], [c64; 5]) =
                (std::array::from_fn(|t| x[idx[t]]), std::array::from_fn(|t| y[idx[t]]));

            let mode_state = mode_validity(&modes, k, kappa);
            for (j, pen) in pencils.iter().enumerate() {
                if let Some(why) = &pen.undefined {
                    validity[k][j] = Validity::Undefined(why.clone());
                    continue;
                }
                if mode_state != Validity::Valid {
                    validity[k][j] = mode_state.clone();
                    continue;
                }
                let mut num = c64::new(0.0, 0.0);
                if let Some((da, db, dc)) = &pen.full {
                    for i in 0..n {
                        let mut r = c64::new(0.0, 0.0);
                        for jj in 0..n {
                            r += (lam * lam * da[(i, jj)] + lam * db[(i, jj)] + dc[(i, jj)]) * x[jj];
                        }
                        num += y[i] * r;
                    }
                }
                for s in 0..5 {
                    for t in 0..5 {
                        num += yr[s]
                            * (lam * lam * pen.a5[s][t] + lam * pen.b5[s][t] + c64::new(pen.c5[s][t], pen.d5[s][t]))
                            * xr[t];
                    }
                }
                for (r, dgr) in pen.dg.iter().enumerate() {
                    let (gy, gx): (c64, c64) =
                        ((0..5).map(|t| yr[t] * dgr[t]).sum(), (0..5).map(|t| xr[t] * dgr[t]).sum());
                    num += mu[r] * gy + nu[r] * gx;
                }
                d_eig[k][j] = -num / den;
            }
        }
        Ok(finish(params, values, &modes, d_eig, validity, warnings, residual))
    }

    /// [`Rotor::sensitivities`] by central differences of the solve (step
    /// [`DIFFERENCE_STEP`] of the value; a forward second-order difference
    /// where the value minus the step is not accepted), each mode matched in
    /// the perturbed solves by its MAC with the blade's mass.
    fn sensitivities_by_difference(
        &self,
        op: &Operating,
        params: &[&str],
        values: Vec<f64>,
        mut warnings: Vec<String>,
        method: Method,
    ) -> Result<Sensitivities> {
        let modes = self.modes(op, method)?;
        let bm = self.blade_matrices(op.collective(), op.coning())?;
        let n_modes = modes.len();
        warnings.push(
            "the retention adds coordinates (a flexbeam with mass): derivatives by central differences of the solve"
                .into(),
        );
        let mut d_eig = vec![vec![c64::new(f64::NAN, 0.0); params.len()]; n_modes];
        let mut validity: Vec<Vec<Validity>> =
            (0..n_modes).map(|k| vec![mode_validity(&modes, k, 0.0); params.len()]).collect();
        for (j, (&p, &v)) in params.iter().zip(&values).enumerate() {
            if !v.is_finite() {
                for row in validity.iter_mut() {
                    row[j] = Validity::Undefined(format!("{p} = {v}: the rate of an infinite value is not defined"));
                }
                continue;
            }
            let floor = match p {
                "rpm" => 1e-2,
                "collective_deg" | "coning_deg" => 1e-3,
                _ => 1e-6,
            };
            let h = DIFFERENCE_STEP * v.abs().max(floor / DIFFERENCE_STEP);
            let at = |x: f64| -> Result<Modes> {
                match p {
                    "rpm" => self.modes(&Operating { rpm: x, ..*op }, method),
                    "collective_deg" => self.modes(&Operating { collective_deg: x, ..*op }, method),
                    "coning_deg" => self.modes(&Operating { coning_deg: x, ..*op }, method),
                    _ => self.with_retention(self.retention().with_params(&[(p, x)])?).modes(op, method),
                }
            };
            // Central where v − h is accepted, else forward (second order):
            // (−3f(v) + 4f(v+h) − f(v+2h))/2h.
            let (solved, weights, own) = match at(v - h) {
                Ok(minus) => (vec![minus, at(v + h)?], [-0.5, 0.5], 0.0),
                Err(_) => (vec![at(v + h)?, at(v + 2.0 * h)?], [2.0, -0.5], -1.5),
            };
            for k in 0..n_modes {
                if validity[k][j] != Validity::Valid {
                    continue;
                }
                let x = modes.vectors.col_as_slice(k);
                let mut dl = modes.eigenvalues[k] * own;
                for (m, w) in solved.iter().zip(&weights) {
                    let best = (0..m.len())
                        .map(|i| (i, crate::analysis::mac(x, m.vectors.col_as_slice(i), &bm.a)))
                        .max_by(|a, b| a.1.total_cmp(&b.1));
                    match best {
                        Some((i, mac)) if mac > MATCH_MAC => dl += m.eigenvalues[i] * *w,
                        _ => {
                            validity[k][j] = Validity::Undefined(format!(
                                "{p}: mode {} not found in the perturbed solve (MAC below {MATCH_MAC})",
                                k + 1
                            ));
                            break;
                        }
                    }
                }
                if validity[k][j] == Validity::Valid {
                    d_eig[k][j] = dl / h;
                }
            }
        }
        let residual = modes.residual.unwrap_or(0.0);
        Ok(finish(params, values, &modes, d_eig, validity, warnings, residual))
    }
}

/// Relative step of [`Rotor::sensitivities`]' central differences.
pub const DIFFERENCE_STEP: f64 = 1e-4;

/// The MAC a mode must keep in a perturbed solve to be matched.
pub const MATCH_MAC: f64 = 0.9;

/// A mode's own validity: repeated, at an exceptional point or nearly
/// defective (condition number `kappa`), or valid.
fn mode_validity(modes: &Modes, k: usize, kappa: f64) -> Validity {
    let lam = modes.eigenvalues[k];
    let repeated = modes
        .eigenvalues
        .iter()
        .enumerate()
        .any(|(j, m)| j != k && (m - lam).norm() <= REPEATED_TOLERANCE * lam.norm())
        || modes.real_roots.iter().any(|&r| (c64::new(r, 0.0) - lam).norm() <= REPEATED_TOLERANCE * lam.norm());
    let exceptional = 2.0 * lam.im <= EXCEPTIONAL_TOLERANCE * lam.norm() || !(kappa <= CONDITION_LIMIT);
    if exceptional {
        Validity::Exceptional
    } else if repeated {
        Validity::Repeated
    } else {
        Validity::Valid
    }
}

/// The frequency and damping-ratio rates from `dλ`, the warnings of the
/// masked entries, and the result.
fn finish(
    params: &[&str],
    values: Vec<f64>,
    modes: &Modes,
    d_eig: Vec<Vec<c64>>,
    validity: Vec<Vec<Validity>>,
    mut warnings: Vec<String>,
    residual: f64,
) -> Sensitivities {
    let n_modes = modes.len();
    let labels = modes.labels();
    {
        let mut d_freq = vec![vec![f64::NAN; params.len()]; n_modes];
        let mut d_zeta = vec![vec![f64::NAN; params.len()]; n_modes];
        for k in 0..n_modes {
            let lam = modes.eigenvalues[k];
            let w = lam.norm();
            for j in 0..params.len() {
                if validity[k][j] == Validity::Valid {
                    let dl = d_eig[k][j];
                    let dw = (lam.re * dl.re + lam.im * dl.im) / w;
                    d_freq[k][j] = dw;
                    d_zeta[k][j] = -dl.re / w + lam.re * dw / (w * w);
                }
            }
        }
        for (k, row) in validity.iter().enumerate() {
            if let Some(v) = row.iter().find(|v| matches!(v, Validity::Repeated | Validity::Exceptional)) {
                warnings.push(format!("mode {} ({}): masked, {}", k + 1, labels[k], v.reason().unwrap_or_default()));
            }
        }
        if let Some(row) = validity.first() {
            for (j, v) in row.iter().enumerate() {
                if let Validity::Undefined(why) = v {
                    warnings.push(format!("{}: masked, {why}", params[j]));
                }
            }
        }
        if residual > crate::rotor::RESIDUAL_TOLERANCE {
            warnings.push(format!("eigenvector residual {residual:.2e}: the derivatives may be inaccurate"));
        }
        Sensitivities {
            params: params.iter().map(|s| s.to_string()).collect(),
            values,
            kinds: labels,
            eigenvalues: modes.eigenvalues.clone(),
            d_eigenvalue: d_eig,
            d_frequency: d_freq,
            d_damping_ratio: d_zeta,
            validity,
            warnings,
            residual,
        }
    }
}

fn norm(v: &[c64]) -> f64 {
    v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt()
}

/// `Zᵀ v`.
fn zt(z: &Mat<f64>, v: &[c64]) -> Vec<c64> {
    (0..z.ncols()).map(|j| (0..z.nrows()).map(|i| v[i] * z[(i, j)]).sum()).collect()
}

/// `P(λ) w` (or `P(λ)ᵀ w`) on the reduced system.
fn apply(red: &(Mat<f64>, Mat<f64>, Mat<f64>), dr: &Mat<f64>, lam: c64, w: &[c64], transpose: bool) -> Vec<c64> {
    let (a, b, c) = red;
    let m = a.nrows();
    (0..m)
        .map(|i| {
            (0..m)
                .map(|j| {
                    let (r, s) = if transpose { (j, i) } else { (i, j) };
                    (lam * lam * a[(r, s)] + lam * b[(r, s)] + c64::new(c[(r, s)], dr[(r, s)])) * w[j]
                })
                .sum()
        })
        .collect()
}

/// Normwise backward error of `w` as a (left, if `transpose`) eigenvector.
fn backward_error(
    red: &(Mat<f64>, Mat<f64>, Mat<f64>),
    dr: &Mat<f64>,
    (na, nb, nc): (f64, f64, f64),
    lam: c64,
    w: &[c64],
    transpose: bool,
) -> f64 {
    let r = apply(red, dr, lam, w, transpose);
    norm(&r) / ((lam.norm_sqr() * na + lam.norm() * nb + nc) * norm(w)).max(f64::MIN_POSITIVE)
}

/// The left eigenvector `y = Z w`, `P_r(λ)ᵀ w = 0`, by two steps of inverse
/// iteration from `conj(Zᵀx)` (whose component along `w` is `‖Zᵀx‖²`),
/// with its backward error.
fn left_vector(
    z: &Mat<f64>,
    red: &(Mat<f64>, Mat<f64>, Mat<f64>),
    dr: &Mat<f64>,
    norms: (f64, f64, f64),
    lam: c64,
    x: &[c64],
) -> Result<(Vec<c64>, f64)> {
    use faer::linalg::solvers::Solve;
    let (a, b, c) = red;
    let m = a.nrows();
    let mut best: Option<(Vec<c64>, f64)> = None;
    for shift in [0.0, 1e-12, 1e-9] {
        let l = lam * (1.0 + shift);
        let pt = Mat::<c64>::from_fn(m, m, |i, j| l * l * a[(j, i)] + l * b[(j, i)] + c64::new(c[(j, i)], dr[(j, i)]));
        let lu = pt.partial_piv_lu();
        let mut w = Mat::<c64>::from_fn(m, 1, |i, _| zt(z, x)[i].conj());
        for _ in 0..2 {
            w = lu.solve(&w);
            let s = (0..m).map(|i| w[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
            if !(s.is_finite() && s > 0.0) {
                break;
            }
            for i in 0..m {
                w[(i, 0)] /= s;
            }
        }
        let wv: Vec<c64> = (0..m).map(|i| w[(i, 0)]).collect();
        if wv.iter().all(|v| v.re.is_finite() && v.im.is_finite()) && norm(&wv) > 0.0 {
            let e = backward_error(red, dr, norms, lam, &wv, true);
            if best.as_ref().is_none_or(|b| e < b.1) {
                best = Some((wv, e));
            }
            if e < 1e-12 {
                break;
            }
        }
    }
    let (w, e) = best.ok_or_else(|| Error::Numerical("left eigenvector: inverse iteration failed".into()))?;
    let y = (0..z.nrows()).map(|i| (0..m).map(|j| w[j] * z[(i, j)]).sum()).collect();
    Ok((y, e))
}

/// `pinv(Gᵀ)` (`n_rows × 5`) of raw constraint rows `G`, and the rank.
fn pinv_transpose(g: &[[f64; 5]]) -> Result<(Vec<[f64; 5]>, usize)> {
    if g.is_empty() {
        return Ok((vec![], 0));
    }
    let gm = Mat::<f64>::from_fn(g.len(), 5, |i, j| g[i][j]);
    // Gᵀ = V S Uᵀ, pinv(Gᵀ) = U S⁻¹ Vᵀ.
    let svd = gm.svd().map_err(|e| Error::Numerical(format!("SVD of constraint rows: {e:?}")))?;
    let sv = svd.S().column_vector();
    let smax = if sv.nrows() > 0 { sv[0] } else { 0.0 };
    let tol = smax * 1e-10 * 5.0;
    let rank = (0..sv.nrows()).filter(|&i| sv[i] > tol).count();
    let (u, v) = (svd.U(), svd.V());
    let out =
        (0..g.len()).map(|r| std::array::from_fn(|t| (0..rank).map(|k| u[(r, k)] * v[(t, k)] / sv[k]).sum())).collect();
    Ok((out, rank))
}

/// `−pinv(Gᵀ) r`: the multipliers of `P x + Gᵀμ = 0`.
fn mult(pinv: &[[f64; 5]], r: &[c64; 5]) -> Vec<c64> {
    pinv.iter().map(|row| -(0..5).map(|t| r[t] * row[t]).sum::<c64>()).collect()
}
