//! Independent references for blades with section offsets.
//!
//! * [`CoupledBeam`]: a finite-element model of a rotating, clamped,
//!   pitched, coned blade in flap, lag and torsion with chordwise offsets,
//!   written on the elastic axis (shear centre) — not on the reference axis
//!   the library uses — with cubic Hermite elements for `v`, `w` and `φ`
//!   (Przemieniecki, *Theory of Matrix Structural Analysis*, ch. 11). Its
//!   energies are those of docs/theory.md §2 ("Section offsets and point
//!   masses") in elastic-axis coordinates: the c.g. and the tension centre
//!   at `e_g − e_s`, `e_T − e_s` from the elastic axis, the elastic axis at
//!   `e_s` from the rotor's radial line.
//! * [`dokumaci_frequencies`]: the exact natural frequencies of a uniform,
//!   nonrotating cantilever in coupled bending and torsion with its mass
//!   axis off its elastic axis (E. Dokumaci, "An exact solution for coupled
//!   bending and torsion vibrations of uniform beams having single
//!   cross-sectional symmetry", J. Sound Vib. 119 (1987) 443-449).
#![allow(dead_code)]

use faer::{Mat, Side};

/// A clamped rotating blade with offsets (SI; functions of the station
/// `s` from the root; angles in radians).
pub struct CoupledBeam<'a> {
    pub length: f64,
    /// Radius of the root (the hub offset, m).
    pub hub: f64,
    pub mass: &'a dyn Fn(f64) -> f64,
    /// Mass moments per length about the reference axis: about the chord
    /// and about its normal (kg·m).
    pub i_cc: &'a dyn Fn(f64) -> f64,
    pub i_nn: &'a dyn Fn(f64) -> f64,
    pub ei_flap: &'a dyn Fn(f64) -> f64,
    pub ei_lag: &'a dyn Fn(f64) -> f64,
    pub gj: &'a dyn Fn(f64) -> f64,
    /// Built-in twist plus collective (rad).
    pub pitch: &'a dyn Fn(f64) -> f64,
    /// Offsets from the reference axis (m): c.g., tension centre, shear centre.
    pub cg: &'a dyn Fn(f64) -> f64,
    pub tc: &'a dyn Fn(f64) -> f64,
    pub sc: &'a dyn Fn(f64) -> f64,
    /// Rotor speed (rad/s) and coning (rad).
    pub omega: f64,
    pub coning: f64,
    /// Stations where the properties' slopes change (the tension is
    /// integrated between them).
    pub breaks: &'a [f64],
}

const G6: [f64; 6] = [
    -0.932469514203152,
    -0.661209386466265,
    -0.238619186083197,
    0.238619186083197,
    0.661209386466265,
    0.932469514203152,
];
const W6: [f64; 6] =
    [0.171324492379170, 0.360761573048139, 0.467913934572691, 0.467913934572691, 0.360761573048139, 0.171324492379170];

/// The assembled FE matrices (clamped root removed).
pub struct FeMatrices {
    pub m: Mat<f64>,
    /// Gyroscopic, per unit `Ω` (skew).
    pub g: Mat<f64>,
    pub k: Mat<f64>,
}

impl CoupledBeam<'_> {
    /// Tension per Ω² at `s`: `cos β_c ∫_s^L m (e_a + σ cos β_c) dσ`.
    fn tension(&self, s: f64) -> f64 {
        let cb = self.coning.cos();
        let mut pts: Vec<f64> = std::iter::once(s)
            .chain(self.breaks.iter().copied().filter(|&b| b > s && b < self.length))
            .chain(std::iter::once(self.length))
            .collect();
        pts.dedup();
        let mut t = 0.0;
        for pair in pts.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            for i in 0..6 {
                let x = a + 0.5 * (G6[i] + 1.0) * (b - a);
                t += 0.5 * (b - a) * W6[i] * (self.mass)(x) * cb * (self.hub + x * cb);
            }
        }
        t
    }

    /// Mass, gyroscopic and stiffness matrices with `n_el` elements, the
    /// clamped root's DOFs removed.
    pub fn matrices(&self, n_el: usize) -> FeMatrices {
        let nd = 6 * (n_el + 1);
        let (mut mm, mut gg, mut kk) =
            (Mat::<f64>::zeros(nd, nd), Mat::<f64>::zeros(nd, nd), Mat::<f64>::zeros(nd, nd));
        let h = self.length / n_el as f64;
        let (sb, cb) = self.coning.sin_cos();
        let om2 = self.omega * self.omega;
        for e in 0..n_el {
            for gp in 0..6 {
                let xi = 0.5 * (G6[gp] + 1.0);
                let s = (e as f64 + xi) * h;
                let wt = 0.5 * h * W6[gp];
                let n = [
                    1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3),
                    h * (xi - 2.0 * xi * xi + xi.powi(3)),
                    3.0 * xi * xi - 2.0 * xi.powi(3),
                    h * (-xi * xi + xi.powi(3)),
                ];
                let d1 = [
                    (-6.0 * xi + 6.0 * xi * xi) / h,
                    1.0 - 4.0 * xi + 3.0 * xi * xi,
                    (6.0 * xi - 6.0 * xi * xi) / h,
                    -2.0 * xi + 3.0 * xi * xi,
                ];
                let d2 = [
                    (-6.0 + 12.0 * xi) / (h * h),
                    (-4.0 + 6.0 * xi) / h,
                    (6.0 - 12.0 * xi) / (h * h),
                    (-2.0 + 6.0 * xi) / h,
                ];
                // Element DOFs: node a (v, v', w, w', φ, φ'), node b (same).
                let row = |field: usize, d: &[f64; 4]| -> [f64; 12] {
                    let mut r = [0.0; 12];
                    r[field] = d[0];
                    r[field + 1] = d[1];
                    r[6 + field] = d[2];
                    r[6 + field + 1] = d[3];
                    r
                };
                let (v, v1, v2) = (row(0, &n), row(0, &d1), row(0, &d2));
                let (w, w1, w2) = (row(2, &n), row(2, &d1), row(2, &d2));
                let (p, p1) = (row(4, &n), row(4, &d1));
                let lin = |terms: &[(f64, &[f64; 12])]| -> [f64; 12] {
                    let mut r = [0.0; 12];
                    for (c, x) in terms {
                        for i in 0..12 {
                            r[i] += c * x[i];
                        }
                    }
                    r
                };
                let m = (self.mass)(s);
                let th = (self.pitch)(s);
                let (sn, c) = th.sin_cos();
                let (eg, et, es) = ((self.cg)(s), (self.tc)(s), (self.sc)(s));
                let (xg, xt) = (eg - es, et - es);
                let tau = self.tension(s);
                let rad = self.hub + s * cb;
                // The c.g. (rotation about the elastic axis), the tension
                // fibre's slopes, the section's chordwise slope.
                let y = lin(&[(1.0, &v), (-xg * sn, &p)]);
                let z = lin(&[(1.0, &w), (xg * c, &p)]);
                let vt1 = lin(&[(1.0, &v1), (-xt * sn, &p1)]);
                let wt1 = lin(&[(1.0, &w1), (xt * c, &p1)]);
                let x1 = lin(&[((xt - xg) * c, &v1), ((xt - xg) * sn, &w1)]);
                let nrm = lin(&[(c, &w1), (-sn, &v1)]);
                let (icc, inn) = ((self.i_cc)(s), (self.i_nn)(s));
                let i_cg = icc + inn - m * eg * eg;
                let (eil, eif) = ((self.ei_lag)(s), (self.ei_flap)(s));
                let mut me = [[0.0; 12]; 12];
                let mut ge = [[0.0; 12]; 12];
                let mut ke = [[0.0; 12]; 12];
                for a in 0..12 {
                    for b in 0..12 {
                        me[a][b] = m * (y[a] * y[b] + z[a] * z[b]) + i_cg * p[a] * p[b];
                        let bend = (eil * c * c + eif * sn * sn) * v2[a] * v2[b]
                            + (eil * sn * sn + eif * c * c) * w2[a] * w2[b]
                            + (eil - eif) * sn * c * (v2[a] * w2[b] + w2[a] * v2[b])
                            + (self.gj)(s) * p1[a] * p1[b];
                        let cf = tau * (vt1[a] * vt1[b] + wt1[a] * wt1[b]) - m * (y[a] * y[b] + sb * sb * z[a] * z[b])
                            + m * sb * cb * (z[a] * x1[b] + x1[a] * z[b])
                            + m * rad * cb * (xg - xt) * (p[a] * nrm[b] + nrm[a] * p[b])
                            - m * (rad - eg * sn * sb) * sb * xg * sn * p[a] * p[b]
                            + m * eg * xg * c * c * p[a] * p[b]
                            + (inn - m * eg * eg - icc) * (2.0 * th).cos() * cb * cb * p[a] * p[b];
                        ke[a][b] = bend + om2 * cf;
                        // Ω k·(r₁ × ṙ₁) of the c.g.: G_ab = 2(P_ba − P_ab) per pair (a_k, b_k).
                        ge[a][b] =
                            2.0 * m * sb * (z[a] * y[b] - y[a] * z[b]) + 2.0 * m * cb * (y[a] * x1[b] - x1[a] * y[b]);
                    }
                }
                let base = 6 * e;
                for a in 0..12 {
                    for b in 0..12 {
                        mm[(base + a, base + b)] += wt * me[a][b];
                        gg[(base + a, base + b)] += wt * ge[a][b];
                        kk[(base + a, base + b)] += wt * ke[a][b];
                    }
                }
            }
        }
        // Clamped root: v, v', w, w', φ held; the twist rate φ' stays free
        // (torsion is a second-order problem).
        let keep: Vec<usize> = (5..nd).collect();
        let nk = keep.len();
        let sub = |x: &Mat<f64>| Mat::<f64>::from_fn(nk, nk, |i, j| x[(keep[i], keep[j])]);
        FeMatrices { m: sub(&mm), g: sub(&gg), k: sub(&kk) }
    }

    /// Natural frequencies (rad/s, ascending) without the gyroscopic terms.
    pub fn frequencies(&self, n_el: usize) -> Vec<f64> {
        let f = self.matrices(n_el);
        symmetric_frequencies(&f.k, &f.m)
    }
}

/// `√λ` of `K x = λ M x` (ascending), by the flexibility form
/// (`K = LLᵀ`, eigenvalues `1/λ` of `L⁻¹ M L⁻ᵀ`) for relative accuracy of
/// the lowest modes.
pub fn symmetric_frequencies(k: &Mat<f64>, m: &Mat<f64>) -> Vec<f64> {
    let n = k.nrows();
    let ks = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let l = ks.llt(Side::Lower).expect("FE stiffness SPD").L().to_owned();
    let mut li = Mat::<f64>::identity(n, n);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), li.as_mut(), faer::Par::Seq);
    let c = &li * m * li.transpose();
    let c = Mat::<f64>::from_fn(n, n, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
    let mut ev: Vec<f64> = c
        .self_adjoint_eigenvalues(Side::Lower)
        .expect("FE eigenvalues")
        .into_iter()
        .map(|mu| (1.0 / mu).sqrt())
        .collect();
    ev.sort_by(f64::total_cmp);
    ev
}

/// `|λ|` of `(λ²M + λΩG + K) x = 0` with `Im λ > 0` (ascending): the
/// gyroscopic problem in state form.
pub fn gyroscopic_frequencies(f: &FeMatrices, omega: f64) -> Vec<f64> {
    let n = f.m.nrows();
    // M = LLᵀ; y = (Lᵀq̇, Lᵀq): ẏ = [[−L⁻¹ΩGL⁻ᵀ, −L⁻¹KL⁻ᵀ], [I, 0]] y.
    let l = f.m.llt(Side::Lower).expect("FE mass SPD").L().to_owned();
    let mut li = Mat::<f64>::identity(n, n);
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), li.as_mut(), faer::Par::Seq);
    let gt = &li * &f.g * li.transpose();
    let kt = &li * &f.k * li.transpose();
    let a = Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => -omega * gt[(i, j)],
        (true, false) => -kt[(i, j - n)],
        (false, true) => f64::from(u8::from(i - n == j)),
        (false, false) => 0.0,
    });
    let ev = a.eigenvalues().expect("state eigenvalues");
    let mut out: Vec<f64> = ev.iter().filter(|z| z.im > 0.0).map(|z| z.norm()).collect();
    out.sort_by(f64::total_cmp);
    out
}

/// Dokumaci's uniform cantilever: flap rigidity `ei`, torsional rigidity
/// `gj`, mass per length `m`, polar mass moment about the elastic axis
/// `i_a`, mass axis `x_a` ahead of it (the c.g. moves by `w + x_a φ`).
pub struct Dokumaci {
    pub length: f64,
    pub ei: f64,
    pub gj: f64,
    pub m: f64,
    pub i_a: f64,
    pub x_a: f64,
}

impl Dokumaci {
    /// The 6 × 6 boundary determinant (columns scaled to unit norm) at `ω`:
    /// `W = Σ A_k e^{…}` with `(EI K² − mω²)(GJ K + I_a ω²) + m²x_a²ω⁴ = 0`
    /// for `K = k²`, `Φ = (EI K² − mω²) W / (m x_a ω²)`; clamped root
    /// (`W = W' = Φ = 0`), free tip (`W'' = W''' = Φ' = 0`).
    fn determinant(&self, w: f64) -> f64 {
        let Dokumaci { length: l, ei, gj, m, i_a, x_a } = *self;
        let w2 = w * w;
        // Cubic in K: ei gj K³ + ei i_a ω² K² − m gj ω² K − m (i_a − m x_a²) ω⁴ = 0.
        let roots = cubic_roots(ei * gj, ei * i_a * w2, -m * gj * w2, -m * (i_a - m * x_a * x_a) * w2 * w2);
        let mut cols: Vec<[f64; 6]> = Vec::new();
        for kk in roots {
            let ratio = (ei * kk * kk - m * w2) / (m * x_a * w2);
            let a = kk.abs().sqrt();
            // Two functions per root, with derivatives 0..3 at 0 and L.
            let fns: [Box<dyn Fn(f64, usize) -> f64>; 2] = if kk > 0.0 {
                [
                    Box::new(move |s: f64, d: usize| {
                        a.powi(d as i32) * if d % 2 == 0 { (a * s).cosh() } else { (a * s).sinh() }
                    }),
                    Box::new(move |s: f64, d: usize| {
                        a.powi(d as i32) * if d % 2 == 0 { (a * s).sinh() } else { (a * s).cosh() }
                    }),
                ]
            } else {
                [
                    Box::new(move |s: f64, d: usize| {
                        a.powi(d as i32) * [(a * s).cos(), -(a * s).sin(), -(a * s).cos(), (a * s).sin()][d]
                    }),
                    Box::new(move |s: f64, d: usize| {
                        a.powi(d as i32) * [(a * s).sin(), (a * s).cos(), -(a * s).sin(), -(a * s).cos()][d]
                    }),
                ]
            };
            for f in &fns {
                let col = [f(0.0, 0), f(0.0, 1), ratio * f(0.0, 0), f(l, 2), f(l, 3), ratio * f(l, 1)];
                let nrm = col.iter().map(|x| x * x).sum::<f64>().sqrt();
                cols.push(col.map(|x| x / nrm));
            }
        }
        let a = Mat::<f64>::from_fn(6, 6, |i, j| cols[j][i]);
        a.determinant()
    }

    /// The lowest `n` natural frequencies (rad/s): sign changes of the
    /// determinant on a fine grid below `w_max`, refined by bisection.
    pub fn frequencies(&self, n: usize, w_max: f64) -> Vec<f64> {
        let steps = 20000;
        let mut out = Vec::new();
        let mut prev = (1e-6 * w_max, self.determinant(1e-6 * w_max));
        for k in 1..=steps {
            let w = w_max * k as f64 / steps as f64;
            let d = self.determinant(w);
            if d.signum() != prev.1.signum() {
                let (mut lo, mut hi, mut dlo) = (prev.0, w, prev.1);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    let dm = self.determinant(mid);
                    if dm.signum() == dlo.signum() {
                        lo = mid;
                        dlo = dm;
                    } else {
                        hi = mid;
                    }
                    if hi - lo < 1e-14 * hi {
                        break;
                    }
                }
                out.push(0.5 * (lo + hi));
                if out.len() == n {
                    break;
                }
            }
            prev = (w, d);
        }
        out
    }
}

/// Real roots of `a x³ + b x² + c x + d` (three real roots expected).
fn cubic_roots(a: f64, b: f64, c: f64, d: f64) -> Vec<f64> {
    let (p, q, r) = (b / a, c / a, d / a);
    // Depressed: x = t − p/3, t³ + P t + Q = 0.
    let pp = q - p * p / 3.0;
    let qq = 2.0 * p.powi(3) / 27.0 - p * q / 3.0 + r;
    assert!(pp < 0.0, "three real roots expected");
    let m = 2.0 * (-pp / 3.0).sqrt();
    let arg = (3.0 * qq / (pp * m)).clamp(-1.0, 1.0);
    let th = arg.acos() / 3.0;
    let mut roots: Vec<f64> =
        (0..3).map(|k| m * (th - 2.0 * std::f64::consts::PI * k as f64 / 3.0).cos() - p / 3.0).collect();
    // One Newton step each against round-off.
    for x in &mut roots {
        let f = ((a * *x + b) * *x + c) * *x + d;
        let df = (3.0 * a * *x + 2.0 * b) * *x + c;
        if df != 0.0 {
            *x -= f / df;
        }
    }
    roots
}
