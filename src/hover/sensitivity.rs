//! Design sensitivities of the hover modes (docs/theory.md §9,
//! "Sensitivities"): the bordered-pencil formula of §8 on the hover pencil,
//! with the retention rows' derivatives analytic (each element's `d_rows`,
//! the moving constraint rows through the multipliers) and the derivative
//! of everything that depends on the steady state or on the air (the
//! aerodynamic and inertial matrices, the equilibrium's change) by a
//! central difference of their assembly with the equilibrium re-solved.

use faer::{c64, Mat};

use super::{hover_matrices, structure, Context, Equilibrium, HoverPoint, Perturb};
use crate::aero::{Aerodynamics, AERO_PARAMS};
use crate::analysis::sensitivity::{
    finish, mode_validity, mult, pinv_transpose, Sensitivities, Validity, DIFFERENCE_STEP,
};
use crate::error::{Error, Result};
use crate::rotor::Rotor;

/// The operating parameters of a hover solve.
pub const HOVER_OPERATING: [&str; 3] = ["rpm", "collective_deg", "precone_deg"];

/// One parameter's pencil derivative over the blade's coordinates and the
/// constraint rows' derivatives.
struct Pencil {
    m: [Mat<f64>; 4],
    dg: Vec<[f64; 5]>,
    undefined: Option<String>,
}

fn diff(p: &[Mat<f64>; 4], m: &[Mat<f64>; 4], h: f64) -> [Mat<f64>; 4] {
    std::array::from_fn(|k| {
        let n = p[k].nrows();
        Mat::from_fn(n, n, |i, j| (p[k][(i, j)] - m[k][(i, j)]) / (2.0 * h))
    })
}

impl Rotor {
    /// First derivatives of every hover mode (the order of
    /// [`Rotor::hover`]) at `point` with respect to `params`: any name of
    /// [`crate::Retention::param_names`], `rpm`, `collective_deg`,
    /// `precone_deg`, or an aerodynamic parameter ([`AERO_PARAMS`]; `chord`
    /// for a constant chord). Unknown names are an error.
    pub fn hover_sensitivities(
        &self,
        point: &HoverPoint,
        aero: &Aerodynamics,
        params: &[&str],
    ) -> Result<Sensitivities> {
        point.check()?;
        let ctx = Context::new(self, aero)?;
        let (eq, st) = self.equilibrium(&ctx, point, None)?;
        let none = Perturb::default();
        let modes = self.hover_modes(&ctx, point, &eq, &st, &none)?;
        let mats = hover_matrices(&ctx, point, &eq, &st, &none);
        let mut values = Vec::with_capacity(params.len());
        for &p in params {
            values.push(match p {
                "rpm" => point.rpm,
                "collective_deg" => point.collective_deg,
                "precone_deg" => point.precone_deg,
                _ if AERO_PARAMS.contains(&p) => aero.param(p).unwrap_or(f64::NAN),
                _ => self.retention().param(p).map_err(|_| unknown(self, p))?,
            });
        }
        let n = mats[0].nrows();
        let root = self.blade().layout().root();
        let n_rows = st.rows.constraints.len();
        let mut pencils = Vec::with_capacity(params.len());
        for (&p, &v) in params.iter().zip(&values) {
            let floor = match p {
                "rpm" => 1e-2,
                "collective_deg" | "precone_deg" => 1e-3,
                _ => 1e-6,
            };
            let h = DIFFERENCE_STEP * v.abs().max(floor / DIFFERENCE_STEP);
            let pencil = if !v.is_finite() {
                Pencil { m: zeros(n), dg: vec![], undefined: Some(format!("{p} = {v}: no derivative")) }
            } else if HOVER_OPERATING.contains(&p) {
                let at = |x: f64| -> Result<[Mat<f64>; 4]> {
                    let pt = match p {
                        "rpm" => HoverPoint { rpm: x, ..*point },
                        "collective_deg" => HoverPoint { collective_deg: x, ..*point },
                        _ => HoverPoint { precone_deg: x, ..*point },
                    };
                    let (e, s) = self.equilibrium(&ctx, &pt, Some(&eq))?;
                    Ok(hover_matrices(&ctx, &pt, &e, &s, &none))
                };
                Pencil { m: diff(&at(v + h)?, &at(v - h)?, h), dg: vec![[0.0; 5]; n_rows], undefined: None }
            } else if AERO_PARAMS.contains(&p) {
                let at = |x: f64| -> Result<[Mat<f64>; 4]> {
                    let c = Context::new(self, &aero.with_param(p, x)?)?;
                    let (e, s) = self.equilibrium(&c, point, Some(&eq))?;
                    Ok(hover_matrices(&c, point, &e, &s, &none))
                };
                Pencil { m: diff(&at(v + h)?, &at(v - h)?, h), dg: vec![[0.0; 5]; n_rows], undefined: None }
            } else {
                // The rows analytic; the steady state's change by differences
                // with the rows held at the design's.
                let d = self.retention().d_rows(&st.load, Some(p))?;
                let eq_at = |x: f64| -> Result<Equilibrium> {
                    let r = self.with_retention(self.retention().with_params(&[(p, x)])?);
                    Ok(r.equilibrium(&ctx, point, Some(&eq))?.0)
                };
                let at = |e: &Equilibrium| -> Result<[Mat<f64>; 4]> {
                    let s = structure(self, point, e.pitch)?;
                    Ok(hover_matrices(&ctx, point, e, &s, &none))
                };
                let mut m = diff(&at(&eq_at(v + h)?)?, &at(&eq_at(v - h)?)?, h);
                let inr = &d.rows.inertia;
                let w = point.rpm * std::f64::consts::PI / 30.0;
                for i in 0..5 {
                    for j in 0..5 {
                        let (a, b) = (root[i], root[j]);
                        m[0][(a, b)] += inr.mass[i][j];
                        m[1][(a, b)] += d.rows.damping[i][j] + w * inr.gyroscopic[i][j];
                        m[2][(a, b)] += d.rows.stiffness[i][j] + w * w * inr.centrifugal[i][j];
                        m[3][(a, b)] += d.rows.structural[i][j];
                    }
                }
                let dg = if d.rows.constraints.len() == n_rows {
                    d.rows.constraints.clone()
                } else {
                    vec![[0.0; 5]; n_rows]
                };
                Pencil { m, dg, undefined: d.undefined }
            };
            pencils.push(pencil);
        }
        let (pinv, rank) = pinv_transpose(&st.rows.constraints)?;
        let mut warnings = vec![
            "hover: the retention rows differentiated analytically, the steady state and the aerodynamic terms by central differences of their assembly"
                .to_string(),
        ];
        if n_rows > rank {
            warnings.push(format!("{n_rows} constraint rows but only {rank} independent: least-squares multipliers"));
        }
        let [a, b, c, d] = &mats;
        let z = &st.sys.z;
        let n_modes = modes.len();
        let mut d_eig = vec![vec![c64::new(f64::NAN, 0.0); params.len()]; n_modes];
        let mut validity = vec![vec![Validity::Valid; params.len()]; n_modes];
        let mut residual = 0.0f64;
        let pl =
            |lam: c64, i: usize, j: usize| lam * lam * a[(i, j)] + lam * b[(i, j)] + c64::new(c[(i, j)], d[(i, j)]);
        for k in 0..n_modes {
            let lam = modes.eigenvalues[k];
            let x: Vec<c64> = modes.vectors.col_as_slice(k).to_vec();
            let (y, res) = left_vector(z, &pl, lam, &x)?;
            residual = residual.max(res);
            let mut den = c64::new(0.0, 0.0);
            for i in 0..n {
                let r: c64 = (0..n).map(|j| (2.0 * lam * a[(i, j)] + b[(i, j)]) * x[j]).sum();
                den += y[i] * r;
            }
            let nx = x.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
            let ny = y.iter().map(|v| v.norm_sqr()).sum::<f64>().sqrt();
            let kappa = nx * ny * (2.0 * lam.norm() * a.norm_l2() + b.norm_l2()) / den.norm();
            let state = mode_validity(&modes, k, kappa);
            let pr = |v: &[c64], tr: bool| -> [c64; 5] {
                std::array::from_fn(|t| {
                    let i = root[t];
                    (0..n).map(|j| if tr { pl(lam, j, i) * v[j] } else { pl(lam, i, j) * v[j] }).sum()
                })
            };
            let mu = mult(&pinv, &pr(&x, false));
            let nu = mult(&pinv, &pr(&y, true));
            for (j, pen) in pencils.iter().enumerate() {
                if let Some(why) = &pen.undefined {
                    validity[k][j] = Validity::Undefined(why.clone());
                    continue;
                }
                if state != Validity::Valid {
                    validity[k][j] = state.clone();
                    continue;
                }
                let [da, db, dc, dd] = &pen.m;
                let mut num = c64::new(0.0, 0.0);
                for i in 0..n {
                    let r: c64 = (0..n)
                        .map(|jj| {
                            (lam * lam * da[(i, jj)] + lam * db[(i, jj)] + c64::new(dc[(i, jj)], dd[(i, jj)])) * x[jj]
                        })
                        .sum();
                    num += y[i] * r;
                }
                for (r, g) in pen.dg.iter().enumerate() {
                    let gy: c64 = (0..5).map(|t| y[root[t]] * g[t]).sum();
                    let gx: c64 = (0..5).map(|t| x[root[t]] * g[t]).sum();
                    num += mu[r] * gy + nu[r] * gx;
                }
                d_eig[k][j] = -num / den;
            }
        }
        Ok(finish(params, values, &modes, d_eig, validity, warnings, residual))
    }
}

fn zeros(n: usize) -> [Mat<f64>; 4] {
    std::array::from_fn(|_| Mat::zeros(n, n))
}

fn unknown(rotor: &Rotor, name: &str) -> Error {
    let mut names = rotor.retention().param_names();
    names.extend(HOVER_OPERATING.iter().map(|s| s.to_string()));
    names.extend(AERO_PARAMS.iter().map(|s| s.to_string()));
    Error::UnknownName { what: "hover sensitivity parameter".into(), name: name.into(), expected: names.join(", ") }
}

/// The left eigenvector `y = Z w`, `Zᵀ P(λ)ᵀ Z w = 0`, by two steps of
/// inverse iteration from `conj(Zᵀx)`, with its normwise backward error.
fn left_vector(z: &Mat<f64>, pl: &dyn Fn(c64, usize, usize) -> c64, lam: c64, x: &[c64]) -> Result<(Vec<c64>, f64)> {
    let (n, m) = (z.nrows(), z.ncols());
    let zt = |v: &[c64]| -> Vec<c64> { (0..m).map(|j| (0..n).map(|i| v[i] * z[(i, j)]).sum()).collect() };
    let reduced = |l: c64| -> Mat<c64> {
        let full = Mat::<c64>::from_fn(n, n, |i, j| pl(l, j, i));
        let zc = Mat::<c64>::from_fn(n, m, |i, j| c64::new(z[(i, j)], 0.0));
        zc.transpose() * &full * &zc
    };
    let exact = reduced(lam);
    let scale = (0..m).fold(0.0f64, |s, i| (0..m).fold(s, |s, j| s.max(exact[(i, j)].norm())));
    let start: Vec<c64> = zt(x).iter().map(|v| v.conj()).collect();
    let error = |wv: &[c64]| {
        let r = (0..m).map(|i| (0..m).map(|j| exact[(i, j)] * wv[j]).sum::<c64>().norm_sqr()).sum::<f64>().sqrt();
        r / scale.max(f64::MIN_POSITIVE)
    };
    let best = crate::eigen::inverse_iteration(&reduced, lam, &start, &error, 1e-13);
    let (w, e) = best.ok_or_else(|| Error::Numerical("hover left eigenvector: inverse iteration failed".into()))?;
    Ok(((0..n).map(|i| (0..m).map(|j| w[j] * z[(i, j)]).sum()).collect(), e))
}
