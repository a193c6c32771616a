//! The light damped and gyroscopic solve on a cached reduction: what
//! tracking needs of a solve with a lag damper or coning (docs/theory.md,
//! "The light paths"). The eigenvalues of the scaled state matrix by the
//! Hessenberg QR of `src/hqr.rs` (no eigenvector matrix), a vector only for
//! each root tracking keeps, by inverse iteration on the quadratic pencil
//! in the mass-orthonormal coordinates `y = LᵀZᵀq` of [`super::Light`].

use std::sync::Arc;

use faer::{c64, Mat};

use super::{Operating, Reduced, Rotor};
use crate::assembly::Method;
use crate::blade::BladeMatrices;
use crate::eigen;
use crate::error::{Error, Result};
use crate::modes::Modes;

/// One damped or gyroscopic solve on a cached reduction, in the
/// mass-orthonormal coordinates `y` (`qᴴAq' = yᴴy'` on the same
/// reduction): the lowest `keep` oscillatory roots (ascending `|λ|`) and
/// every real and static root (ascending), each with its vector.
#[derive(Debug)]
pub(crate) struct DampedLight {
    /// Rotor speed (rad/s).
    pub(crate) omega: f64,
    /// The kept roots: `n_osc` oscillatory ones (`Im λ > 0`, ascending
    /// `|λ|`), then the real and static ones (ascending; a static root as 0).
    pub(crate) lambda: Vec<c64>,
    /// How many of [`DampedLight::lambda`] are oscillatory.
    pub(crate) n_osc: usize,
    /// Real and imaginary parts of each kept root's `y` (columns).
    pub(crate) y_re: Mat<f64>,
    pub(crate) y_im: Mat<f64>,
    /// Kinetic-energy fractions `(lag, flap, torsion)` of each kept root.
    pub(crate) energy: Vec<[f64; 3]>,
    /// The reduction the coordinates belong to.
    pub(crate) reduced: Arc<Reduced>,
    /// The blade's matrices of the solve.
    pub(crate) bm: Arc<BladeMatrices>,
}

/// `(λ, n_osc, y_re, y_im, fractions)` of [`Reduced::damped_light`].
type DampedParts = (Vec<c64>, usize, Mat<f64>, Mat<f64>, Vec<[f64; 3]>);

/// The backward error at which inverse iteration stops (a few units of
/// round-off of the pencil's norm; otherwise it tries the next shift).
const RESIDUAL: f64 = 1e-13;

impl Reduced {
    /// `L⁻¹ (N₅ᵀ M₅ N₅) L⁻ᵀ` of a 5 × 5 root block added to `out` (only
    /// the first `k` columns of `L⁻¹` meet it).
    fn add_root_tilde(&self, m5: &[[f64; 5]; 5], out: &mut Mat<f64>) {
        let (m, k) = (self.a.nrows(), self.null5.ncols());
        if k == 0 || m5.iter().flatten().all(|&x| x == 0.0) {
            return;
        }
        let li = &self.l_inv;
        let mut r = Mat::<f64>::zeros(k, k);
        self.add_root_block(m5, &mut r);
        let lr = Mat::<f64>::from_fn(m, k, |i, b| (0..k).map(|a| li[(i, a)] * r[(a, b)]).sum());
        for j in 0..m {
            for i in 0..m {
                out[(i, j)] += (0..k).map(|b| lr[(i, b)] * li[(j, b)]).sum::<f64>();
            }
        }
    }

    /// `K̃ = L⁻¹CL⁻ᵀ` and `B̃ = L⁻¹BL⁻ᵀ` at rotor speed `omega` with the
    /// retention's root stiffness `k5` and damping `d5`, from the cached
    /// `K̃_e`, `K̃_Ω` and `G̃`.
    pub(super) fn tilde_at(&self, omega: f64, k5: &[[f64; 5]; 5], d5: &[[f64; 5]; 5]) -> (Mat<f64>, Mat<f64>) {
        let m = self.a.nrows();
        let w2 = omega * omega;
        let mut kt = Mat::<f64>::from_fn(m, m, |i, j| self.kt_e[(i, j)] + w2 * self.kt_omega[(i, j)]);
        self.add_root_tilde(k5, &mut kt);
        let mut bt = Mat::<f64>::from_fn(m, m, |i, j| omega * self.gt[(i, j)]);
        self.add_root_tilde(d5, &mut bt);
        (kt, bt)
    }

    /// The roots of `y'' + B̃y' + K̃y = 0` tracking keeps and their vectors
    /// (see [`DampedLight`]): the eigenvalues of the state matrix
    /// `[[−B̃, −K̃W⁻¹], [W, 0]]` (`W = diag(√|K̃ᵢᵢ|)`, as
    /// [`eigen::state_form`] scales it) by [`eigen::eigenvalues`], then for
    /// each kept root `λ` a null vector of `P(λ) = λ²I + λB̃ + K̃` by
    /// [`eigen::inverse_iteration`] (equal roots get orthogonalized
    /// vectors), and its kinetic-energy fractions `yᴴE_b y / yᴴy`.
    /// Returns `(λ, n_osc, y_re, y_im, fractions)`.
    pub(super) fn damped_light(
        &self,
        kt: &Mat<f64>,
        bt: &Mat<f64>,
        omega_ref: f64,
        keep: usize,
    ) -> Result<DampedParts> {
        let m = kt.nrows();
        let (s, _) = eigen::scaled_state_matrix(kt, bt);
        let all = eigen::eigenvalues(&s)?;
        let (mut osc, real) = eigen::split_roots(&all, omega_ref);
        osc.truncate(keep);
        let n_osc = osc.len();
        // (as reported, as solved): a real root as its real part, a static one as 0.
        let picked: Vec<(c64, c64)> = osc
            .iter()
            .map(|&i| (all[i], all[i]))
            .chain(real.iter().map(|&(v, i)| (c64::new(v, 0.0), all[i])))
            .collect();
        let nk = picked.len();
        let fro = |x: &Mat<f64>| (0..m).flat_map(|j| x.col_as_slice(j).to_vec()).map(|v| v * v).sum::<f64>().sqrt();
        let (nk_t, nb_t) = (fro(kt), fro(bt));
        let pencil = |l: c64| {
            Mat::<c64>::from_fn(m, m, |i, j| {
                let d = if i == j { l * l } else { c64::new(0.0, 0.0) };
                d + l * bt[(i, j)] + c64::new(kt[(i, j)], 0.0)
            })
        };
        // A scale below which a root is taken as zero for the shift.
        let tiny = 1e-12 * omega_ref.max(f64::MIN_POSITIVE);
        let (mut y_re, mut y_im) = (Mat::<f64>::zeros(m, nk), Mat::<f64>::zeros(m, nk));
        let mut found: Vec<(c64, Vec<c64>)> = Vec::with_capacity(nk);
        for (c, &(_, l0)) in picked.iter().enumerate() {
            let l = if l0.norm() < tiny { c64::new(tiny, 0.0) } else { l0 };
            let lnorm = l.norm();
            let scale = lnorm * lnorm + lnorm * nb_t + nk_t;
            // Normwise backward error ‖P(λ)v‖ / ((|λ|² + |λ|‖B̃‖ + ‖K̃‖)‖v‖).
            let error = |v: &[c64]| {
                // P(λ)v = λ²v + λ(B̃v) + K̃v, column by column (axpy form).
                let mut r: Vec<c64> = v.iter().map(|x| l * l * x).collect();
                for (j, &vj) in v.iter().enumerate() {
                    let (lv, bc, kc) = (l * vj, bt.col_as_slice(j), kt.col_as_slice(j));
                    for (o, (b, k)) in r.iter_mut().zip(bc.iter().zip(kc)) {
                        *o += lv * b + vj * k;
                    }
                }
                let res = r.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
                let nv: f64 = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
                res / (scale * nv)
            };
            // Equal roots (a static pair at rest): other starts, and each
            // vector orthogonalized against the earlier ones of the cluster.
            let same: Vec<usize> =
                (0..found.len()).filter(|&p| (found[p].0 - l0).norm() <= 1e-8 * lnorm.max(tiny)).collect();
            let start: Vec<c64> = (0..m)
                .map(|i| c64::new(1.0 + 0.37 * ((i * (same.len() + 1) * 7919) % 101) as f64 / 101.0, 0.0))
                .collect();
            // Two steps on P(λ) by a small LU of its own (faer's costs more
            // than the factorization at this size); the shifted steps of
            // eigen::inverse_iteration where that leaves a residual.
            let mut v = two_steps(l, bt, kt, &start);
            if !v.as_ref().is_some_and(|v| error(v) <= RESIDUAL) {
                v = eigen::inverse_iteration(&pencil, l, &start, &error, RESIDUAL).map(|x| x.0);
            }
            let mut v = v.ok_or_else(|| Error::Numerical(format!("inverse iteration failed at λ = {l0}")))?;
            for &p in &same {
                let u = &found[p].1;
                let d: c64 = u.iter().zip(&v).map(|(a, b)| a.conj() * b).sum();
                for (x, a) in v.iter_mut().zip(u) {
                    *x -= d * a;
                }
                let nv = v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
                if nv > 0.0 {
                    v.iter_mut().for_each(|x| *x /= nv);
                }
            }
            for i in 0..m {
                y_re[(i, c)] = v[i].re;
                y_im[(i, c)] = v[i].im;
            }
            found.push((l0, v));
        }
        let (er, ei) = (super::product(&self.energy, &y_re), super::product(&self.energy, &y_im));
        let dot = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
        let energy = (0..nk)
            .map(|c| {
                let (r, i) = (y_re.col_as_slice(c), y_im.col_as_slice(c));
                let (a, b) = (er.col_as_slice(c), ei.col_as_slice(c));
                let e = [0, 1, 2].map(|f| dot(r, &a[f * m..(f + 1) * m]) + dot(i, &b[f * m..(f + 1) * m]));
                let tot: f64 = e.iter().sum();
                if tot > 0.0 {
                    e.map(|v| v / tot)
                } else {
                    e
                }
            })
            .collect();
        Ok((picked.into_iter().map(|p| p.0).collect(), n_osc, y_re, y_im, energy))
    }
}

/// Two steps of inverse iteration `v ← P⁻¹v / ‖P⁻¹v‖` from `start` with
/// `P = λ²I + λB̃ + K̃` (`m × m`), by Gaussian elimination with partial
/// pivoting, row-major so the row operations run over contiguous slices.
/// `None` on an exactly singular pivot or a non-finite vector.
fn two_steps(l: c64, bt: &Mat<f64>, kt: &Mat<f64>, start: &[c64]) -> Option<Vec<c64>> {
    let m = start.len();
    let l2 = l * l;
    let mut p = vec![c64::new(0.0, 0.0); m * m];
    for i in 0..m {
        let row = &mut p[i * m..(i + 1) * m];
        for (j, x) in row.iter_mut().enumerate() {
            *x = l * bt[(i, j)] + kt[(i, j)];
        }
        row[i] += l2;
    }
    let mut perm: Vec<usize> = (0..m).collect();
    for c in 0..m {
        let piv = (c..m).max_by(|&i, &j| p[i * m + c].norm_sqr().total_cmp(&p[j * m + c].norm_sqr()))?;
        if piv != c {
            perm.swap(c, piv);
            for j in 0..m {
                p.swap(c * m + j, piv * m + j);
            }
        }
        let d = p[c * m + c];
        if d.norm_sqr() == 0.0 {
            return None;
        }
        let (top, rest) = p.split_at_mut((c + 1) * m);
        let pivot_row = &top[c * m + c + 1..(c + 1) * m];
        for row in rest.chunks_exact_mut(m) {
            let f = row[c] / d;
            row[c] = f;
            for (x, u) in row[c + 1..].iter_mut().zip(pivot_row) {
                *x -= f * u;
            }
        }
    }
    let mut v: Vec<c64> = start.to_vec();
    for _ in 0..2 {
        let mut w: Vec<c64> = perm.iter().map(|&i| v[i]).collect();
        for i in 0..m {
            let row = &p[i * m..i * m + i];
            let acc: c64 = row.iter().zip(&w[..i]).map(|(a, b)| a * b).sum();
            w[i] -= acc;
        }
        for i in (0..m).rev() {
            let row = &p[i * m + i + 1..(i + 1) * m];
            let acc: c64 = row.iter().zip(&w[i + 1..]).map(|(a, b)| a * b).sum();
            w[i] = (w[i] - acc) / p[i * m + i];
        }
        let s = w.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        if !(s.is_finite() && s > 0.0) {
            return None;
        }
        v = w.into_iter().map(|x| x / s).collect();
    }
    Some(v)
}

impl Rotor {
    /// How many solves took the light damped path (`DampedLight`:
    /// tracking's solves of damped or gyroscopic systems on a cached
    /// reduction).
    pub fn damped_light_solves(&self) -> usize {
        self.cache.lock().map(|c| c.damped_light).unwrap_or(0)
    }

    /// The damped or gyroscopic solve on the cached reduction in its
    /// mass-orthonormal coordinates ([`DampedLight`]): the lowest `keep`
    /// oscillatory roots and every real root with their vectors, without
    /// forming, naming or normalizing the modes in `q`. `None` where
    /// [`Rotor::solve`] would not take the state form on the cached
    /// reduction (or takes the symmetric path: no damping, no gyroscopic
    /// coupling). Same eigenvalues and energy fractions as [`Rotor::solve`]
    /// (checked in debug builds).
    pub(crate) fn solve_damped_light(
        &self,
        op: &Operating,
        method: Method,
        keep: usize,
    ) -> Result<Option<DampedLight>> {
        let Some((bm, rows, red)) = self.on_reduction(op, method)? else { return Ok(None) };
        let omega = op.omega();
        let (kt, bt) = red.tilde_at(omega, &rows.stiffness, &rows.damping);
        if (0..bt.ncols()).all(|j| bt.col_as_slice(j).iter().all(|&x| x == 0.0)) {
            return Ok(None);
        }
        if let Ok(mut c) = self.cache.lock() {
            c.damped_light += 1;
        }
        let omega_ref = self.blade.highest_retained_frequency().max(omega);
        let (lambda, n_osc, y_re, y_im, energy) = red.damped_light(&kt, &bt, omega_ref, keep)?;
        let light = DampedLight { omega, lambda, n_osc, y_re, y_im, energy, reduced: red, bm };
        if cfg!(debug_assertions) {
            light.check_against(&self.solve(op, method, true)?, omega_ref)?;
        }
        Ok(Some(light))
    }
}

impl DampedLight {
    /// Debug builds: the same kept roots as the solve through [`Modes`]
    /// (each to 1e-9 of `|λ|`, the static ones to `10⁻⁶ω_ref`) and the
    /// same energy fractions to 1e-7 plus the round-off a neighbour at
    /// distance `g` mixes in, `10⁴ ε max|λ| / g`.
    fn check_against(&self, modes: &Modes, omega_ref: f64) -> Result<()> {
        let n = self.n_osc;
        let floor = 1e-6 * omega_ref;
        let theirs: Vec<(c64, [f64; 3])> = modes
            .eigenvalues
            .iter()
            .take(n)
            .copied()
            .zip(modes.energy_fractions.iter().copied())
            .chain(modes.real_roots.iter().zip(&modes.real_energy_fractions).map(|(&r, &e)| (c64::new(r, 0.0), e)))
            .collect();
        let top = self.lambda.iter().fold(0.0f64, |a, l| a.max(l.norm()));
        let tol = |k: usize| {
            let gap = (0..self.lambda.len())
                .filter(|&j| j != k)
                .map(|j| (self.lambda[j] - self.lambda[k]).norm())
                .fold(f64::INFINITY, f64::min);
            1e-7 + 1e4 * f64::EPSILON * top / gap
        };
        let ok = theirs.len() == self.lambda.len()
            && self.lambda.iter().zip(&theirs).enumerate().all(|(k, (l, (g, e)))| {
                let close = (l - g).norm() <= 1e-9 * g.norm() || (k >= n && (l - g).norm() <= floor);
                // A static or real root's fractions are round-off where roots coincide.
                close && (k >= n || (0..3).all(|b| (self.energy[k][b] - e[b]).abs() <= tol(k)))
            });
        if ok {
            Ok(())
        } else {
            Err(Error::Numerical(format!(
                "light damped solve differs from the full one at {} rad/s: {:?} {:?} vs {theirs:?}",
                self.omega, self.lambda, self.energy
            )))
        }
    }
}
