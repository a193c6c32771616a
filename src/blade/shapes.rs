//! The shape functions of each family (docs/theory.md §2, "Generalized
//! coordinates" and "The enriched basis"): closed-form uniform cantilever
//! modes, Galerkin cantilever modes of a non-uniform blade, and the
//! enriched shapes projected from a large Galerkin basis.

use std::f64::consts::PI;

use faer::Mat;

use super::Basis;
use crate::error::{Error, Result};

/// Roots `β_n L` of `cos β cosh β = −1` (clamped-free beam), n = 1, 2, …
pub fn clamped_free_roots(n: usize) -> Vec<f64> {
    (1..=n)
        .map(|k| {
            // Newton on g(β) = cos β + sech β (same roots, well scaled).
            let mut b = if k == 1 { 1.875 } else { (2 * k - 1) as f64 * PI / 2.0 };
            for _ in 0..50 {
                let sech = 1.0 / b.cosh();
                let g = b.cos() + sech;
                let dg = -b.sin() - sech * b.tanh();
                let db = g / dg;
                b -= db;
                if db.abs() < 1e-15 * b {
                    break;
                }
            }
            b
        })
        .collect()
}

/// Closed-form clamped-free bending mode (root `bl = β_k L`) of a uniform
/// beam of length `len`, normalized so that `∫₀ᴸ φ² ds = L`, evaluated
/// without cancellation: returns `(φ, φ', φ'')` at `s`.
pub(super) fn bending_closed(bl: f64, len: f64, s: f64) -> (f64, f64, f64) {
    let beta = bl / len;
    let x = beta * s;
    let (sb, cb) = bl.sin_cos();
    let emb = (-bl).exp();
    // σ = (cosh βL + cos βL)/(sinh βL + sin βL), written with e^{−βL}.
    let den = 1.0 - emb * emb + 2.0 * emb * sb; // 2 e^{−βL}(sinh βL + sin βL)
    let sigma = (1.0 + emb * emb + 2.0 * emb * cb) / den;
    // cosh x − σ sinh x = a e^{−x} + b e^{x−βL}
    let a = 0.5 * (1.0 + sigma);
    let b = (sb - cb - emb) / den;
    let e1 = (-x).exp();
    let e2 = (x - bl).exp();
    let (sx, cx) = x.sin_cos();
    let f = a * e1 + b * e2 - cx + sigma * sx;
    let d1 = beta * (-a * e1 + b * e2 + sx + sigma * cx);
    let d2 = beta * beta * (a * e1 + b * e2 + cx - sigma * sx);
    (f, d1, d2)
}

/// Closed-form clamped-free torsion mode `k` (0-based) normalized so that
/// `∫₀ᴸ φ² ds = L`: `√2 sin((2k+1)π s / 2L)`; returns `(φ, φ')`.
pub(super) fn torsion_closed(k: usize, len: f64, s: f64) -> (f64, f64) {
    let g = (2 * k + 1) as f64 * PI / (2.0 * len);
    let (sn, cs) = (g * s).sin_cos();
    (2f64.sqrt() * sn, 2f64.sqrt() * g * cs)
}

/// Bending (shapes in `v` or `w`, energy in the curvature) or torsion
/// (shapes in `φ`, energy in the twist rate).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum ShapeKind {
    Bending,
    Torsion,
}

/// Expansion functions a family needs: the closed form alone for a uniform
/// cantilever family; three times the modes requested (at least 24 more)
/// for a non-uniform one; for the enriched basis three times (at least 40
/// more), from which its shapes are projected.
pub(super) fn n_functions(n: usize, uniform: bool, basis: Basis) -> usize {
    match basis {
        Basis::Cantilever if uniform => n,
        Basis::Cantilever => (3 * n).max(n + 24),
        Basis::Enriched { .. } => (3 * n).max(n + 40),
    }
}

/// What one family's shapes are built from, at the blade's quadrature points.
pub(super) struct FamilyInput<'a> {
    pub kind: ShapeKind,
    /// Shapes requested.
    pub n: usize,
    /// Expansion functions ([`n_functions`]).
    pub n_fun: usize,
    /// Elastic length `L` (m).
    pub len: f64,
    /// Roots `β_k L` (at least `n_fun` for bending).
    pub roots: &'a [f64],
    /// Quadrature points and weights.
    pub s: &'a [f64],
    pub w: &'a [f64],
    /// Inertia per length (`m` for bending, `I_p` for torsion).
    pub mu: &'a [f64],
    /// Rigidity (`EI` of the family, or `GJ`).
    pub rig: &'a [f64],
    /// Centrifugal tension per `Ω²` at the points, at the reference coning
    /// (bending, enriched).
    pub tension: &'a [f64],
    /// Point masses `(s, kg)` (bending, enriched).
    pub point_masses: &'a [(f64, f64)],
    /// Centrifugal softening of the reference problem per `Ω² m` (lag 1,
    /// flap `sin²β_c`, torsion unused).
    pub softening: f64,
}

/// The shapes of one family, as combinations of expansion functions.
#[derive(Debug, Clone)]
pub(super) struct ShapeFamily {
    kind: ShapeKind,
    /// Roots `β_k L` of the expansion functions (bending).
    roots: Vec<f64>,
    n_fun: usize,
    /// `None`: the closed-form functions themselves. `Some(c)`: shape j = Σ_k c[(k, j)] ψ_k.
    coeffs: Option<Mat<f64>>,
    /// Coupled shapes of a twisted blade (enriched basis): the shapes'
    /// content in the other bending family, shape j = Σ_k x[(k, j)] ψ_k there.
    cross: Option<Mat<f64>>,
    /// Nonrotating cantilever frequencies of the family's first `n` modes (rad/s).
    pub cantilever: Vec<f64>,
    /// Nonrotating frequencies of the retained shapes (Ritz values; rad/s):
    /// the cantilever frequencies for the cantilever basis.
    pub retained: Vec<f64>,
}

impl ShapeFamily {
    /// Values, first and second derivatives of the expansion functions at `s`.
    fn functions(&self, len: f64, s: f64, out: &mut [(f64, f64, f64)]) {
        for (k, o) in out.iter_mut().enumerate() {
            *o = match self.kind {
                ShapeKind::Bending => bending_closed(self.roots[k], len, s),
                ShapeKind::Torsion => {
                    let (f, d) = torsion_closed(k, len, s);
                    let g = (2 * k + 1) as f64 * PI / (2.0 * len);
                    (f, d, -g * g * f)
                }
            };
        }
    }

    /// Values `(φ, φ', φ'')` of the shapes at `s` (torsion too).
    pub fn eval(&self, len: f64, s: f64) -> Vec<(f64, f64, f64)> {
        let mut fun = vec![(0.0, 0.0, 0.0); self.n_fun];
        self.functions(len, s, &mut fun);
        match &self.coeffs {
            None => fun,
            Some(c) => combine(c, &fun),
        }
    }

    /// Values `(φ, φ', φ'')` at `s` of the shapes' content in the other
    /// bending family (zero unless the shapes are coupled).
    pub fn eval_cross(&self, len: f64, s: f64, n: usize) -> Vec<(f64, f64, f64)> {
        match &self.cross {
            None => vec![(0.0, 0.0, 0.0); n],
            Some(x) => {
                let mut fun = vec![(0.0, 0.0, 0.0); self.n_fun];
                self.functions(len, s, &mut fun);
                combine(x, &fun)
            }
        }
    }

    /// Whether the shapes have content in the other bending family.
    pub fn is_coupled(&self) -> bool {
        self.cross.is_some()
    }

    /// Builds a family's shapes for `basis` (docs/theory.md §2).
    pub fn build(inp: &FamilyInput, basis: Basis) -> Result<ShapeFamily> {
        let (n, nf, len) = (inp.n, inp.n_fun, inp.len);
        let roots = if inp.kind == ShapeKind::Bending { inp.roots[..nf].to_vec() } else { Vec::new() };
        let mut fam = ShapeFamily {
            kind: inp.kind,
            roots,
            n_fun: nf,
            coeffs: None,
            cross: None,
            cantilever: Vec::new(),
            retained: Vec::new(),
        };
        if nf == n {
            // Uniform cantilever family: closed form.
            let c = (inp.rig[0] / inp.mu[0]).sqrt();
            fam.cantilever = (0..n)
                .map(|k| match inp.kind {
                    ShapeKind::Bending => inp.roots[k] * inp.roots[k] / (len * len) * c,
                    ShapeKind::Torsion => (2 * k + 1) as f64 * PI / (2.0 * len) * c,
                })
                .collect();
            fam.retained = fam.cantilever.clone();
            return Ok(fam);
        }
        // Galerkin matrices over the expansion functions.
        let mut mm = Mat::<f64>::zeros(nf, nf);
        let mut kk = Mat::<f64>::zeros(nf, nf);
        let mut kt = Mat::<f64>::zeros(nf, nf);
        let mut load = vec![0.0; nf];
        let enriched = matches!(basis, Basis::Enriched { .. });
        let mut fun = vec![(0.0, 0.0, 0.0); nf];
        for iq in 0..inp.s.len() {
            fam.functions(len, inp.s[iq], &mut fun);
            let wq = inp.w[iq];
            for i in 0..nf {
                load[i] += wq * inp.mu[iq] * fun[i].0;
                for j in i..nf {
                    mm[(i, j)] += wq * inp.mu[iq] * fun[i].0 * fun[j].0;
                    let (di, dj) = match inp.kind {
                        ShapeKind::Bending => (fun[i].2, fun[j].2),
                        ShapeKind::Torsion => (fun[i].1, fun[j].1),
                    };
                    kk[(i, j)] += wq * inp.rig[iq] * di * dj;
                    if enriched && inp.kind == ShapeKind::Bending {
                        kt[(i, j)] += wq * inp.tension[iq] * fun[i].1 * fun[j].1;
                    }
                }
            }
        }
        for i in 0..nf {
            for j in 0..i {
                mm[(i, j)] = mm[(j, i)];
                kk[(i, j)] = kk[(j, i)];
                kt[(i, j)] = kt[(j, i)];
            }
        }
        let (vals, vecs) = crate::eigen::symmetric_definite(&kk, &mm)?;
        fam.cantilever = vals[..n].iter().map(|&l| l.max(0.0).sqrt()).collect();
        let total: f64 = inp.w.iter().zip(inp.mu).map(|(w, m)| w * m).sum();
        let (q, retained) = match basis {
            Basis::Cantilever => (Mat::from_fn(nf, n, |i, j| vecs[(i, j)]), fam.cantilever.clone()),
            Basis::Enriched { reference_rpm, .. } => {
                let mut cols: Vec<Vec<f64>> = Vec::new();
                // One torsion shape is the first cantilever mode: the static
                // twist alone misses the torsion mode (docs/theory.md §2).
                let n_new = match inp.kind {
                    ShapeKind::Bending => n.min(2),
                    ShapeKind::Torsion => usize::from(n >= 2),
                };
                for j in 0..n - n_new {
                    cols.push((0..nf).map(|i| vecs[(i, j)]).collect());
                }
                match inp.kind {
                    ShapeKind::Bending => {
                        // The first rotating clamped-blade modes at the
                        // reference speed, point masses included.
                        let mut mp = mm.clone();
                        for &(sk, mk) in inp.point_masses {
                            fam.functions(len, sk, &mut fun);
                            for i in 0..nf {
                                for j in 0..nf {
                                    mp[(i, j)] += mk * fun[i].0 * fun[j].0;
                                }
                            }
                        }
                        let om2 = (reference_rpm * PI / 30.0).powi(2);
                        let soft = inp.softening;
                        let kr =
                            Mat::<f64>::from_fn(nf, nf, |i, j| kk[(i, j)] + om2 * (kt[(i, j)] - soft * mp[(i, j)]));
                        let (_, rv) = crate::eigen::symmetric_definite(&kr, &mp)?;
                        for j in 0..n_new {
                            cols.push((0..nf).map(|i| rv[(i, j)]).collect());
                        }
                    }
                    ShapeKind::Torsion if n_new == 1 => {
                        // Static twist under the torque I_p(s) of a uniform
                        // unit root pitch: K⁻¹ b = V Λ⁻¹ Vᵀ b (VᵀMV = I).
                        let mut x = vec![0.0; nf];
                        for j in 0..nf {
                            let c: f64 = (0..nf).map(|i| vecs[(i, j)] * load[i]).sum::<f64>() / vals[j];
                            for i in 0..nf {
                                x[i] += c * vecs[(i, j)];
                            }
                        }
                        cols.push(x);
                    }
                    ShapeKind::Torsion => {}
                }
                ritz(&cols, &mm, &kk)?
            }
        };
        // Normalize to ∫ μ φ² = ∫ μ with a positive tip value.
        let mut tip = vec![(0.0, 0.0, 0.0); nf];
        fam.functions(len, len, &mut tip);
        let mut c = Mat::<f64>::zeros(nf, n);
        for j in 0..n {
            let t: f64 = (0..nf).map(|k| q[(k, j)] * tip[k].0).sum();
            let scale = if t < 0.0 { -total.sqrt() } else { total.sqrt() };
            for k in 0..nf {
                c[(k, j)] = scale * q[(k, j)];
            }
        }
        fam.retained = retained;
        fam.coeffs = Some(c);
        Ok(fam)
    }
}

/// `Σ_k c[(k, j)] f_k` for every column `j`.
fn combine(c: &Mat<f64>, fun: &[(f64, f64, f64)]) -> Vec<(f64, f64, f64)> {
    (0..c.ncols())
        .map(|j| {
            let mut acc = (0.0, 0.0, 0.0);
            for (k, f) in fun.iter().enumerate() {
                let ck = c[(k, j)];
                acc.0 += ck * f.0;
                acc.1 += ck * f.1;
                acc.2 += ck * f.2;
            }
            acc
        })
        .collect()
}

/// What the coupled bending shapes of a twisted blade are built from
/// (docs/theory.md §2, "The enriched basis"): both families on the same
/// expansion functions, at the blade's quadrature points.
pub(super) struct CoupledInput<'a> {
    /// Lag and flap shapes requested.
    pub n_lag: usize,
    pub n_flap: usize,
    /// Expansion functions per family (the same for both).
    pub n_fun: usize,
    pub len: f64,
    pub roots: &'a [f64],
    pub s: &'a [f64],
    pub w: &'a [f64],
    /// Mass per length.
    pub mass: &'a [f64],
    /// `EI_vv`, `EI_vw`, `EI_ww` at the reference pitch `θ₀ + θ_tw`.
    pub ei_vv: &'a [f64],
    pub ei_vw: &'a [f64],
    pub ei_ww: &'a [f64],
    /// Tension per `Ω²` at the reference coning.
    pub tension: &'a [f64],
    pub point_masses: &'a [(f64, f64)],
    /// Reference speed of the rotating modes (rpm).
    pub reference_rpm: f64,
    /// Flap softening per `Ω² m`, `sin²β_c` at the reference coning.
    pub flap_softening: f64,
}

/// Coupled enriched bending shapes of a twisted blade: per family the
/// first `n − 2` coupled clamped-blade modes at rest and the first two at
/// the reference speed that the family dominates (kinetic energy), each
/// set replaced by its Ritz vectors for the coupled nonrotating stiffness,
/// normalized `∫m(v² + w²) = ∫m` with a positive tip value of the family's
/// own component. Replaces the `coeffs` of `lag` and `flap` (built before
/// on the same functions) and sets their `cross` content.
pub(super) fn couple(inp: &CoupledInput, lag: &mut ShapeFamily, flap: &mut ShapeFamily) -> Result<()> {
    let nf = inp.n_fun;
    let n2 = 2 * nf;
    let mut mm = Mat::<f64>::zeros(n2, n2);
    let mut kk = Mat::<f64>::zeros(n2, n2);
    let mut kt = Mat::<f64>::zeros(n2, n2);
    let mut fun = vec![(0.0, 0.0, 0.0); nf];
    let funs = |s: f64, out: &mut [(f64, f64, f64)]| {
        for (k, o) in out.iter_mut().enumerate() {
            *o = bending_closed(inp.roots[k], inp.len, s);
        }
    };
    for iq in 0..inp.s.len() {
        funs(inp.s[iq], &mut fun);
        let wq = inp.w[iq];
        for i in 0..nf {
            for j in 0..nf {
                let m = wq * inp.mass[iq] * fun[i].0 * fun[j].0;
                let t = wq * inp.tension[iq] * fun[i].1 * fun[j].1;
                let c = fun[i].2 * fun[j].2 * wq;
                mm[(i, j)] += m;
                mm[(nf + i, nf + j)] += m;
                kt[(i, j)] += t;
                kt[(nf + i, nf + j)] += t;
                kk[(i, j)] += inp.ei_vv[iq] * c;
                kk[(nf + i, nf + j)] += inp.ei_ww[iq] * c;
                kk[(i, nf + j)] += inp.ei_vw[iq] * c;
                kk[(nf + j, i)] += inp.ei_vw[iq] * c;
            }
        }
    }
    // The modes with the point masses; the Ritz vectors and their
    // normalization on the distributed mass, as for one family.
    let mut mp = mm.clone();
    for &(sk, mk) in inp.point_masses {
        funs(sk, &mut fun);
        for i in 0..nf {
            for j in 0..nf {
                let m = mk * fun[i].0 * fun[j].0;
                mp[(i, j)] += m;
                mp[(nf + i, nf + j)] += m;
            }
        }
    }
    let om2 = (inp.reference_rpm * PI / 30.0).powi(2);
    // Lag: tension and the −Ω² m v² softening; flap: tension and the
    // −Ω² sin²β_c m w² softening.
    let kr = Mat::<f64>::from_fn(n2, n2, |i, j| {
        let soft = if i < nf && j < nf {
            mp[(i, j)]
        } else if i >= nf && j >= nf {
            inp.flap_softening * mp[(i, j)]
        } else {
            0.0
        };
        kk[(i, j)] + om2 * (kt[(i, j)] - soft)
    });
    let (_, v0) = crate::eigen::symmetric_definite(&kk, &mp)?;
    let (_, v1) = crate::eigen::symmetric_definite(&kr, &mp)?;
    // Kinetic energy of the lag part of a mass-normalized column.
    let lag_share = |v: &Mat<f64>, j: usize| -> f64 {
        let mut e = 0.0;
        for a in 0..nf {
            for b in 0..nf {
                e += v[(a, j)] * mp[(a, b)] * v[(b, j)];
            }
        }
        e
    };
    let pick = |v: &Mat<f64>, lag_family: bool, count: usize| -> Vec<Vec<f64>> {
        (0..n2)
            .filter(|&j| (lag_share(v, j) > 0.5) == lag_family)
            .take(count)
            .map(|j| (0..n2).map(|i| v[(i, j)]).collect())
            .collect()
    };
    let total: f64 = inp.w.iter().zip(inp.mass).map(|(w, m)| w * m).sum();
    let mut tip = vec![(0.0, 0.0, 0.0); nf];
    funs(inp.len, &mut tip);
    for (fam, n, is_lag) in [(lag, inp.n_lag, true), (flap, inp.n_flap, false)] {
        let n_new = n.min(2);
        let mut cols = pick(&v0, is_lag, n - n_new);
        cols.extend(pick(&v1, is_lag, n_new));
        if cols.len() < n {
            return Err(Error::Numerical(format!(
                "enriched basis: {} of {n} coupled shapes found for the {} family",
                cols.len(),
                if is_lag { "lag" } else { "flap" }
            )));
        }
        let (q, retained) = ritz(&cols, &mm, &kk)?;
        let (own, other) = if is_lag { (0, nf) } else { (nf, 0) };
        let mut c = Mat::<f64>::zeros(nf, n);
        let mut x = Mat::<f64>::zeros(nf, n);
        for j in 0..n {
            let t: f64 = (0..nf).map(|k| q[(own + k, j)] * tip[k].0).sum();
            let scale = if t < 0.0 { -total.sqrt() } else { total.sqrt() };
            for k in 0..nf {
                c[(k, j)] = scale * q[(own + k, j)];
                x[(k, j)] = scale * q[(other + k, j)];
            }
        }
        fam.coeffs = Some(c);
        fam.cross = Some(x);
        fam.retained = retained;
    }
    Ok(())
}

/// Mass-orthonormal Ritz vectors (nonrotating stiffness `kk`) of the span
/// of `cols`, by Gram-Schmidt (twice) in the `mm` inner product: the
/// columns (`nf × n`, `M`-orthonormal) and their frequencies (rad/s).
fn ritz(cols: &[Vec<f64>], mm: &Mat<f64>, kk: &Mat<f64>) -> Result<(Mat<f64>, Vec<f64>)> {
    let nf = mm.nrows();
    let n = cols.len();
    let dot = |a: &[f64], b: &[f64]| -> f64 {
        let mut s = 0.0;
        for i in 0..nf {
            let mb: f64 = (0..nf).map(|j| mm[(i, j)] * b[j]).sum();
            s += a[i] * mb;
        }
        s
    };
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(n);
    for (j, c) in cols.iter().enumerate() {
        let mut v = c.clone();
        let norm0 = dot(&v, &v).sqrt();
        for _ in 0..2 {
            for b in &basis {
                let p = dot(b, &v);
                for i in 0..nf {
                    v[i] -= p * b[i];
                }
            }
        }
        let norm = dot(&v, &v).sqrt();
        if !(norm > 1e-8 * norm0) {
            return Err(Error::Numerical(format!(
                "enriched basis: shape {} is (nearly) a combination of the others; raise reference_rpm",
                j + 1
            )));
        }
        v.iter_mut().for_each(|x| *x /= norm);
        basis.push(v);
    }
    let q = Mat::<f64>::from_fn(nf, n, |i, j| basis[j][i]);
    let kq = q.transpose() * kk * &q;
    let (vals, y) = crate::eigen::symmetric_definite(&kq, &Mat::<f64>::identity(n, n))?;
    Ok((&q * &y, vals.iter().map(|&l| l.max(0.0).sqrt()).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::quadrature;

    #[test]
    fn clamped_free_roots_match_tabulated() {
        // Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1.
        let r = clamped_free_roots(5);
        let tab = [1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349, 14.1371683910];
        for (a, b) in r.iter().zip(tab) {
            assert!((a - b).abs() < 1e-9, "{a} vs {b}");
        }
    }

    #[test]
    fn closed_form_modes_are_orthonormal_and_clamped() {
        // ∫₀ᴸ φ_i φ_j ds = L δ_ij for clamped-free modes; φ(0) = φ'(0) = 0,
        // φ''(L) = 0 (free end). Checked up to mode 40, where the textbook
        // form has lost all digits.
        let len = 2.0;
        let roots = clamped_free_roots(40);
        let (x, w) = quadrature::composite(&[0.0, len], len / 40.0, 12);
        for &i in &[0usize, 5, 20, 39] {
            for &j in &[0usize, 5, 20, 39] {
                let v: f64 = x
                    .iter()
                    .zip(&w)
                    .map(|(s, w)| w * bending_closed(roots[i], len, *s).0 * bending_closed(roots[j], len, *s).0)
                    .sum();
                let exp = if i == j { len } else { 0.0 };
                assert!((v - exp).abs() < 1e-9, "i={i} j={j} v={v}");
            }
            let (f0, d0, _) = bending_closed(roots[i], len, 0.0);
            assert!(f0.abs() < 1e-12 && d0.abs() < 1e-9);
            let (_, _, d2) = bending_closed(roots[i], len, len);
            let beta2 = (roots[i] / len).powi(2);
            assert!(d2.abs() < 1e-9 * beta2, "mode {i} φ''(L) = {d2}");
        }
    }
}
