//! Independent reference: a cubic-Hermite finite-element model of a
//! rotating cantilever (flap or lag), written here from the textbook
//! element (Przemieniecki, Theory of Matrix Structural Analysis, ch. 11)
//! and checked in `tests/suite/blade.rs` against Wright et al. (1982).
#![allow(dead_code)]

pub mod coupled;

use faer::{Mat, Side};

/// A rotating beam for the FE reference.
pub struct FeBeam<'a> {
    pub length: f64,
    pub hub: f64,
    pub mass: &'a dyn Fn(f64) -> f64,
    pub ei: &'a dyn Fn(f64) -> f64,
    /// In-plane: adds the `−Ω² m v²` softening.
    pub lag: bool,
    /// Point mass at the tip (kg).
    pub tip_mass: f64,
    /// Root boundary: true = clamped, false = pinned (slope free).
    pub clamped: bool,
}

fn gauss6() -> ([f64; 6], [f64; 6]) {
    (
        [
            -0.932469514203152,
            -0.661209386466265,
            -0.238619186083197,
            0.238619186083197,
            0.661209386466265,
            0.932469514203152,
        ],
        [
            0.171324492379170,
            0.360761573048139,
            0.467913934572691,
            0.467913934572691,
            0.360761573048139,
            0.171324492379170,
        ],
    )
}

impl FeBeam<'_> {
    /// Centrifugal tension per Ω² at `x` (from the tip), by composite Gauss.
    fn tension(&self, x: f64) -> f64 {
        let (g, w) = gauss6();
        let n = 40;
        let h = (self.length - x) / n as f64;
        let mut t = 0.0;
        for k in 0..n {
            let a = x + k as f64 * h;
            for i in 0..6 {
                let s = a + 0.5 * h * (g[i] + 1.0);
                t += 0.5 * h * w[i] * (self.mass)(s) * (self.hub + s);
            }
        }
        t + self.tip_mass * (self.hub + self.length)
    }

    /// Natural frequencies (rad/s), ascending, with `n_el` elements at `omega`.
    pub fn frequencies(&self, n_el: usize, omega: f64) -> Vec<f64> {
        self.frequencies_shifted(n_el, omega, 0.0)
    }

    /// As [`Self::frequencies`], solving `(K + σM) x = (ω² + σ) M x` so a
    /// free (zero-frequency) mode does not make `K` singular.
    pub fn frequencies_shifted(&self, n_el: usize, omega: f64, sigma: f64) -> Vec<f64> {
        let ndof = 2 * (n_el + 1);
        let mut k = Mat::<f64>::zeros(ndof, ndof);
        let mut m = Mat::<f64>::zeros(ndof, ndof);
        let h = self.length / n_el as f64;
        let (g, w) = gauss6();
        for e in 0..n_el {
            let x0 = e as f64 * h;
            for i in 0..6 {
                let xi = 0.5 * (g[i] + 1.0);
                let x = x0 + xi * h;
                let wt = 0.5 * w[i] * h;
                // Slope DOFs scaled by h (θ̃ = hθ) so all DOFs are lengths.
                let n = [
                    1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3),
                    xi - 2.0 * xi * xi + xi.powi(3),
                    3.0 * xi * xi - 2.0 * xi.powi(3),
                    -xi * xi + xi.powi(3),
                ];
                let d1 = [
                    (-6.0 * xi + 6.0 * xi * xi) / h,
                    (1.0 - 4.0 * xi + 3.0 * xi * xi) / h,
                    (6.0 * xi - 6.0 * xi * xi) / h,
                    (-2.0 * xi + 3.0 * xi * xi) / h,
                ];
                let d2 = [
                    (-6.0 + 12.0 * xi) / (h * h),
                    (-4.0 + 6.0 * xi) / (h * h),
                    (6.0 - 12.0 * xi) / (h * h),
                    (-2.0 + 6.0 * xi) / (h * h),
                ];
                let (mx, eix, tx) = ((self.mass)(x), (self.ei)(x), omega * omega * self.tension(x));
                for a in 0..4 {
                    for b in 0..4 {
                        let (ia, ib) = (2 * e + a, 2 * e + b);
                        m[(ia, ib)] += wt * mx * n[a] * n[b];
                        let soft = if self.lag { omega * omega * mx * n[a] * n[b] } else { 0.0 };
                        k[(ia, ib)] += wt * (eix * d2[a] * d2[b] + tx * d1[a] * d1[b] - soft);
                    }
                }
            }
        }
        let tip = 2 * n_el;
        m[(tip, tip)] += self.tip_mass;
        if self.lag {
            k[(tip, tip)] -= omega * omega * self.tip_mass;
        }
        // Boundary conditions: w(0) = 0 always; w'(0) = 0 when clamped.
        let first = if self.clamped { 2 } else { 1 };
        let keep: Vec<usize> =
            if self.clamped { (first..ndof).collect() } else { std::iter::once(1).chain(2..ndof).collect() };
        let nk = keep.len();
        let kr = Mat::<f64>::from_fn(nk, nk, |i, j| k[(keep[i], keep[j])] + sigma * m[(keep[i], keep[j])]);
        let mr = Mat::<f64>::from_fn(nk, nk, |i, j| m[(keep[i], keep[j])]);
        // Flexibility form (K = LLᵀ, L⁻¹ M L⁻ᵀ y = y/ω²): the lowest modes
        // become the largest eigenvalues and keep full relative accuracy.
        let l = kr.llt(Side::Lower).expect("FE stiffness SPD").L().to_owned();
        let mut li = Mat::<f64>::identity(nk, nk);
        faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), li.as_mut(), faer::Par::Seq);
        let c = &li * &mr * li.transpose();
        let c = Mat::<f64>::from_fn(nk, nk, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
        let mut ev: Vec<f64> = c
            .self_adjoint_eigenvalues(Side::Lower)
            .expect("FE eigenvalues")
            .into_iter()
            .map(|mu| 1.0 / mu - sigma)
            .collect();
        ev.sort_by(f64::total_cmp);
        ev.into_iter().map(|x| x.max(0.0).sqrt()).collect()
    }
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Least-squares slope of log(err) against log(n).
pub fn log_slope(n: &[f64], err: &[f64]) -> f64 {
    let x: Vec<f64> = n.iter().map(|v| v.ln()).collect();
    let y: Vec<f64> = err.iter().map(|v| v.ln()).collect();
    let mx = x.iter().sum::<f64>() / x.len() as f64;
    let my = y.iter().sum::<f64>() / y.len() as f64;
    let sxy: f64 = x.iter().zip(&y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    sxy / sxx
}
