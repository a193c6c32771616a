//! One solved point of a tracked path: its candidate modes and their
//! vectors (in `q`, or mass-orthonormal on a cached reduction).

use std::borrow::Cow;
use std::sync::Arc;

use faer::{c64, Mat};

use crate::blade::BladeMatrices;
use crate::eigen::split_roots;
use crate::modes::{dominant, ModeKind, Modes};
use crate::rotor::{DampedLight, Light, Reduced};

pub(super) struct Candidate {
    pub(super) lambda: c64,
    /// `|λ|`.
    pub(super) abs: f64,
    /// `vectorᴴ A vector`.
    pub(super) norm: f64,
    /// The mode's name; `None` on a real root.
    pub(super) kind: Option<ModeKind>,
    pub(super) energy: [f64; 3],
    pub(super) real: bool,
}

impl Candidate {
    /// The name tracking reports ("real" on a real root).
    pub(super) fn name(&self) -> String {
        self.kind.map_or_else(|| "real".to_string(), |k| k.to_string())
    }
}

/// Candidates' vectors in the full coordinates `q` (columns): real and
/// imaginary parts and `A` times them.
#[derive(Clone)]
pub(super) struct Full {
    pub(super) re: Mat<f64>,
    pub(super) im: Mat<f64>,
    pub(super) are: Mat<f64>,
    pub(super) aim: Mat<f64>,
}

/// The candidates' vectors of a step.
pub(super) enum Vectors {
    /// In `q` ([`Full`]).
    Full(Full),
    /// In the mass-orthonormal coordinates `y` of one cached reduction
    /// ([`Light`], [`DampedLight`]): on the same reduction `qᴴAq' = yᴴy'`,
    /// so the MAC of two such steps is a dot product. `y` (and `yt`, its
    /// transpose) is the real part, `im` the imaginary part and its
    /// transpose (`None` on a symmetric solve: real vectors). `bm` and
    /// `reduced` map them to `q` against a step on another reduction.
    Light {
        y: Mat<f64>,
        yt: Mat<f64>,
        im: Option<(Mat<f64>, Mat<f64>)>,
        bm: Arc<BladeMatrices>,
        reduced: Arc<Reduced>,
        root: [usize; 5],
    },
}

/// One solved point of the path.
pub(super) struct Step {
    pub(super) x: Vec<f64>,
    pub(super) omega: f64,
    pub(super) cands: Vec<Candidate>,
    pub(super) vectors: Vectors,
}

impl Step {
    /// The candidates of a solve: its lowest `keep` oscillatory modes (all
    /// with `keep = usize::MAX`) and every real root, with their mass
    /// products formed as two real matrix products.
    pub(super) fn new(x: Vec<f64>, m: &Modes, mass: &Mat<f64>, keep: usize) -> Step {
        let n = m.vectors.nrows();
        let n_osc = m.len().min(keep);
        let cols: Vec<(&Mat<c64>, usize)> =
            (0..n_osc).map(|k| (&m.vectors, k)).chain((0..m.real_roots.len()).map(|k| (&m.real_vectors, k))).collect();
        let re = Mat::<f64>::from_fn(n, cols.len(), |r, k| cols[k].0[(r, cols[k].1)].re);
        let im = Mat::<f64>::from_fn(n, cols.len(), |r, k| cols[k].0[(r, cols[k].1)].im);
        let (are, aim) = (mass * &re, mass * &im);
        let cands = cols
            .iter()
            .enumerate()
            .map(|(k, &(_, c))| {
                let d = |x: &Mat<f64>, y: &Mat<f64>| -> f64 {
                    x.col_as_slice(k).iter().zip(y.col_as_slice(k)).map(|(a, b)| a * b).sum()
                };
                let norm = d(&re, &are) + d(&im, &aim);
                let real = k >= n_osc;
                let (lambda, kind, energy) = if real {
                    (c64::new(m.real_roots[c], 0.0), None, m.real_energy_fractions[c])
                } else {
                    (m.eigenvalues[c], Some(m.kinds[c]), m.energy_fractions[c])
                };
                Candidate { lambda, abs: lambda.norm(), norm, kind, energy, real }
            })
            .collect();
        Step { x, omega: m.omega, cands, vectors: Vectors::Full(Full { re, im, are, aim }) }
    }

    /// The candidates of a symmetric solve on a cached reduction, sorted,
    /// classified and named exactly as [`Modes`] sorts, classifies and
    /// names the spectrum [`crate::eigen::symmetric_quadratic`] gives
    /// (oscillatory modes by `|λ|`, named by their dominant kinetic-energy
    /// family and counted per family; real and static roots ascending),
    /// without forming the modes in `q`.
    pub(super) fn from_light(x: Vec<f64>, light: Light, keep: usize) -> Step {
        let lambda: Vec<c64> = light.roots().map(|r| r.0).collect();
        // Root i belongs to mode i / 2; the conjugate of an oscillatory
        // root has no vector.
        let vector = |i: usize| (i % 2 == 0 || light.w2[i / 2] < 0.0).then_some(i / 2);
        let (osc, real) = split_roots(&lambda, light.omega_ref);
        let energy = |v: Option<usize>| v.map_or([0.0; 3], |k| light.energy[k]);
        let n_osc = osc.len().min(keep);
        let m = light.y.nrows();
        let mut y = Mat::<f64>::zeros(m, n_osc + real.len());
        let mut cands = Vec::with_capacity(n_osc + real.len());
        // Names counted per family in the order of |λ|, as Modes counts
        // them (the kept modes are the lowest, so the count over them is
        // the count over all).
        let mut count = [0usize; 3];
        let picked =
            osc[..n_osc].iter().map(|&i| (i, lambda[i])).chain(real.iter().map(|&(v, i)| (i, c64::new(v, 0.0))));
        for (c, (i, lam)) in picked.enumerate() {
            let v = vector(i);
            let mut norm = 0.0;
            if let Some(k) = v {
                let (src, dst) = (light.y.col_as_slice(k), y.col_as_slice_mut(c));
                dst.copy_from_slice(src);
                norm = src.iter().map(|a| a * a).sum();
            }
            let kind = (c < n_osc).then(|| {
                let family = dominant(energy(v));
                let n = &mut count[family as usize];
                *n += 1;
                ModeKind { family, index: *n }
            });
            cands.push(Candidate { lambda: lam, abs: lam.norm(), norm, kind, energy: energy(v), real: c >= n_osc });
        }
        let root = light.bm.layout.root();
        let yt = y.transpose().to_owned();
        Step {
            x,
            omega: light.omega,
            cands,
            vectors: Vectors::Light { y, yt, im: None, bm: light.bm, reduced: light.reduced, root },
        }
    }

    /// The candidates of a damped or gyroscopic solve on a cached reduction
    /// ([`DampedLight`]: already the kept roots, sorted as [`Modes`] sorts
    /// them), named as [`Modes`] names them (by the dominant kinetic-energy
    /// family, counted per family in the order of `|λ|`).
    pub(super) fn from_damped(x: Vec<f64>, light: DampedLight) -> Step {
        let mut count = [0usize; 3];
        let cands = (0..light.lambda.len())
            .map(|c| {
                let lam = light.lambda[c];
                let sq = |m: &Mat<f64>| m.col_as_slice(c).iter().map(|a| a * a).sum::<f64>();
                let norm = sq(&light.y_re) + sq(&light.y_im);
                let kind = (c < light.n_osc).then(|| {
                    let family = dominant(light.energy[c]);
                    let n = &mut count[family as usize];
                    *n += 1;
                    ModeKind { family, index: *n }
                });
                Candidate { lambda: lam, abs: lam.norm(), norm, kind, energy: light.energy[c], real: c >= light.n_osc }
            })
            .collect();
        let root = light.bm.layout.root();
        let (yt, it) = (light.y_re.transpose().to_owned(), light.y_im.transpose().to_owned());
        Step {
            x,
            omega: light.omega,
            cands,
            vectors: Vectors::Light {
                y: light.y_re,
                yt,
                im: Some((light.y_im, it)),
                bm: light.bm,
                reduced: light.reduced,
                root,
            },
        }
    }

    /// The candidates' vectors in `q`.
    pub(super) fn full(&self) -> Cow<'_, Full> {
        match &self.vectors {
            Vectors::Full(f) => Cow::Borrowed(f),
            Vectors::Light { y, im, bm, reduced, root, .. } => {
                let to_q = |y: &Mat<f64>| {
                    let mut q = Mat::<f64>::zeros(bm.a.nrows(), y.ncols());
                    for c in 0..y.ncols() {
                        reduced.full(*root, y.col_as_slice(c), q.col_as_slice_mut(c));
                    }
                    q
                };
                let re = to_q(y);
                let are = &bm.a * &re;
                let (im, aim) = match im {
                    Some((yi, _)) => {
                        let im = to_q(yi);
                        let aim = &bm.a * &im;
                        (im, aim)
                    }
                    None => (Mat::<f64>::zeros(re.nrows(), re.ncols()), Mat::<f64>::zeros(re.nrows(), re.ncols())),
                };
                Cow::Owned(Full { re, im, are, aim })
            }
        }
    }

    /// Every candidate's MAC with every candidate of `other`: `[i][j]`. On
    /// the same reduction one real product of the `y`; otherwise four real
    /// matrix products in `q`.
    pub(super) fn macs(&self, other: &Step) -> Mat<f64> {
        let (na, nb) = (self.cands.len(), other.cands.len());
        let mac = |x: f64, a: f64, b: f64| if a <= 0.0 || b <= 0.0 { 0.0 } else { x / (a * b) };
        if let (Vectors::Light { yt: ya, im: ia, reduced: ra, .. }, Vectors::Light { y: yb, im: ib, reduced: rb, .. }) =
            (&self.vectors, &other.vectors)
        {
            if Arc::ptr_eq(ra, rb) {
                use crate::rotor::product;
                // Gᵢⱼ = yᵢᴴyⱼ as Yₐᴴ Y_b: real part in `g`, imaginary in `h`.
                let mut g = product(ya, yb);
                let mut h: Option<Mat<f64>> = None;
                if let Some((_, iat)) = ia {
                    let mut x = product(iat, yb);
                    for j in 0..x.ncols() {
                        x.col_as_slice_mut(j).iter_mut().for_each(|v| *v = -*v);
                    }
                    h = Some(x);
                }
                if let Some((ibm, _)) = ib {
                    let x = product(ya, ibm);
                    h = Some(match h {
                        Some(mut hh) => {
                            hh += &x;
                            hh
                        }
                        None => x,
                    });
                    if let Some((_, iat)) = ia {
                        g += &product(iat, ibm);
                    }
                }
                for j in 0..nb {
                    for i in 0..na {
                        let (x, y) = (g[(i, j)], h.as_ref().map_or(0.0, |h| h[(i, j)]));
                        g[(i, j)] = mac(x * x + y * y, self.cands[i].norm, other.cands[j].norm);
                    }
                }
                return g;
            }
        }
        let (a, b) = (self.full(), other.full());
        let re = a.re.transpose() * &b.are + a.im.transpose() * &b.aim;
        let im = a.re.transpose() * &b.aim - a.im.transpose() * &b.are;
        Mat::from_fn(na, nb, |i, j| {
            mac(re[(i, j)].powi(2) + im[(i, j)].powi(2), self.cands[i].norm, other.cands[j].norm)
        })
    }

    /// The `n`-th lowest oscillatory natural frequency (or the highest):
    /// the oscillatory candidates come first, ascending in `|λ|`.
    pub(super) fn nth_frequency(&self, n: usize) -> f64 {
        let n_osc = self.cands.iter().take_while(|c| !c.real).count();
        match n_osc {
            0 => 0.0,
            _ => self.cands[n.saturating_sub(1).min(n_osc - 1)].abs,
        }
    }
}
