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
use crate::retention::Load;
use crate::rotor::{Operating, Rotor};

mod difference;
mod result;
mod vectors;

pub use super::solve_for::{Solved, Target};
use super::OPERATING_PARAMS;
pub use difference::{DIFFERENCE_STEP, MATCH_MAC};
pub(crate) use result::{finish, mode_validity};
pub use result::{Sensitivities, Validity, CONDITION_LIMIT, EXCEPTIONAL_TOLERANCE, REPEATED_TOLERANCE};
use vectors::{backward_error, left_vector, norm, zt};
pub(crate) use vectors::{mult, pinv_transpose};

/// Step (rad) of the central difference of the blade matrices in the
/// collective and coning (the eigen-part stays analytic).
pub const ANGLE_STEP: f64 = 2e-4;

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
    let mut names = rotor.param_names();
    names.extend(OPERATING_PARAMS.iter().map(|s| s.to_string()));
    Error::UnknownName { what: "sensitivity parameter".into(), name: name.into(), expected: names.join(", ") }
}

impl Rotor {
    /// First derivatives of every oscillatory mode at `op` with respect to
    /// `params`: any name of [`Rotor::param_names`] (the retention's and the
    /// blade's, docs/theory.md §8 "Table scales"), `"rpm"`,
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
                _ => self.param(p).map_err(|_| unknown(self, p))?,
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
        for &p in params {
            if self.blade().param(p).is_some() && !self.blade().basis_fixed_under(p) {
                warnings.push(format!(
                    "`{p}`: the derivative keeps the blade's basis fixed (exact for that model); the {} changes with it, so a blade rebuilt at another value differs from it by the basis's error (`Blade.accuracy`)",
                    if self.blade().basis() == crate::blade::Basis::Cantilever { "torsion basis (i_yy and i_zz not in a constant ratio)" } else { "enriched basis" }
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
                _ if self.blade().param(p).is_some() => {
                    // docs/theory.md §8, "Table scales": the blade's matrices
                    // on its basis, and the tension they put on the root.
                    let dm = self.blade().d_matrices(p, op.collective(), op.coning())?;
                    let mut pen = if dm.tension_root != 0.0 {
                        Pencil::root(ret.d_rows(&load, None)?, omega * omega * dm.tension_root, omega)
                    } else {
                        let mut d = crate::retention::RootRows::new();
                        d.constraints = vec![[0.0; 5]; rows.constraints.len()];
                        Pencil::root(crate::retention::DRows { rows: d, undefined: None }, 1.0, omega)
                    };
                    let n = lay.n();
                    pen.full = Some((
                        dm.a,
                        Mat::from_fn(n, n, |i, j| omega * dm.g[(i, j)]),
                        Mat::from_fn(n, n, |i, j| dm.k_e[(i, j)] + omega * omega * dm.k_omega[(i, j)]),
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
}
