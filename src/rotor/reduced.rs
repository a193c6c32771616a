//! The reduction kernel: the blade's matrices at one `(θ₀, β_c)` projected
//! once on the null space of the retention's constraint rows, and the light
//! undamped solves on it that tracking uses (docs/performance.md).

use std::sync::Arc;

use faer::Mat;

use crate::assembly::{assemble, Method};
use crate::blade::BladeMatrices;
use crate::eigen;
use crate::error::{Error, Result};
use crate::modes::Modes;
use crate::retention::{RootInertia, RootRows};

/// The speed-independent part of a solve: the blade's matrices at one
/// `(θ₀, β_c)` projected once on the null space `Z` of the retention's
/// constraint rows (`ZᵀAZ`, `ZᵀGZ`, `ZᵀK_eZ`, `ZᵀK_ΩZ`), with the mass factor
/// `L⁻¹`. A speed or a finite element's value then costs the combination
/// `K_e + Ω²K_Ω`, the `k × k` root block of the finite elements and the
/// eigen-solve (docs/performance.md).
#[derive(Debug)]
pub(crate) struct Reduced {
    pub(super) z: Mat<f64>,
    pub(super) null5: Mat<f64>,
    pub(super) a: Mat<f64>,
    pub(super) g: Mat<f64>,
    pub(super) k_e: Mat<f64>,
    pub(super) k_omega: Mat<f64>,
    pub(super) l_inv: Mat<f64>,
    /// `L⁻¹ZᵀK_eZL⁻ᵀ` and `L⁻¹ZᵀK_ΩZL⁻ᵀ`: the stiffness in the
    /// mass-orthonormal coordinates `y = LᵀZᵀq` of [`Light`].
    pub(super) kt_e: Mat<f64>,
    pub(super) kt_omega: Mat<f64>,
    /// `L⁻¹ZᵀGZL⁻ᵀ`: the gyroscopic matrix in the coordinates `y` (per
    /// unit rotor speed).
    pub(super) gt: Mat<f64>,
    /// `L⁻ᵀ` (upper triangular).
    pub(super) l_inv_t: Mat<f64>,
    /// The coordinates of `y` split into sets that `K̃` never couples at
    /// any speed (no entry of `K̃_e`, `K̃_Ω` or of the root block's image
    /// between two sets: families an untwisted, unpitched blade on a
    /// retention without cross-family terms keeps apart). Each is solved
    /// on its own; one set when everything couples.
    pub(super) blocks: Vec<Vec<usize>>,
    /// Per family (lag, flap, torsion) the kinetic energy `Σ_{i∈family}
    /// qᵢ(Aq)ᵢ` as a quadratic form in `y`: `L⁻¹Zᵀ ½(P A + A P) ZL⁻ᵀ` with
    /// `P` the family's coordinates (as [`Modes`] counts them).
    /// The three stacked (`3m × m`), so one product gives all three.
    pub(super) energy: Mat<f64>,
    /// `ZᵀGZ ≠ 0` (a coned blade).
    pub(super) gyroscopic: bool,
    /// Notes from the constraint reduction (redundant rows).
    pub(super) warnings: Vec<String>,
    pub(super) root_mass: [f64; 5],
}

impl Reduced {
    pub(super) fn new(bm: &BladeMatrices, rows: &RootRows) -> Result<Reduced> {
        let only = RootRows {
            stiffness: [[0.0; 5]; 5],
            damping: [[0.0; 5]; 5],
            structural: [[0.0; 5]; 5],
            constraints: rows.constraints.clone(),
            constraint_sources: rows.constraint_sources.clone(),
            inertia: RootInertia::default(),
            attached: vec![],
            limit: rows.limit,
            rigid_parts: vec![],
        };
        let sys = assemble(bm, &only, 0.0, Method::Lagrange)?;
        let a = sys.project(&sys.a);
        let l_inv = eigen::mass_factor(&a)?;
        let idx = bm.layout.root();
        let g = sys.project(&bm.g);
        let (k_e, k_omega) = (sys.project(&bm.k_e), sys.project(&bm.k_omega));
        let tilde = |m: &Mat<f64>| {
            let mut t = &l_inv * m * l_inv.transpose();
            eigen::symmetrize(&mut t);
            t
        };
        let lay = bm.layout;
        let n = lay.n();
        let family = |lo: usize, hi: usize| {
            // ½(P A + A P): rows (and columns) of the family's coordinates.
            let s = Mat::<f64>::from_fn(n, n, |i, j| {
                0.5 * (f64::from(u8::from((lo..hi).contains(&i))) + f64::from(u8::from((lo..hi).contains(&j))))
                    * bm.a[(i, j)]
            });
            tilde(&sys.project(&s))
        };
        let parts = [family(0, lay.nv), family(lay.nv, lay.nv + lay.nw), family(lay.nv + lay.nw, n)];
        let m = a.nrows();
        let energy = Mat::<f64>::from_fn(3 * m, m, |i, j| parts[i / m][(i % m, j)]);
        let (kt_e, kt_omega) = (tilde(&k_e), tilde(&k_omega));
        let gt = &l_inv * &g * l_inv.transpose();
        Ok(Reduced {
            gt,
            null5: sys.root_null_space().clone(),
            gyroscopic: (0..g.ncols()).any(|j| g.col_as_slice(j).iter().any(|&x| x != 0.0)),
            g,
            l_inv_t: l_inv.transpose().to_owned(),
            blocks: uncoupled(&kt_e, &kt_omega, &l_inv, sys.root_null_space().ncols()),
            kt_e,
            kt_omega,
            energy,
            k_e,
            k_omega,
            root_mass: idx.map(|i| bm.a[(i, i)]),
            warnings: sys.warnings.clone(),
            z: sys.z,
            a,
            l_inv,
        })
    }

    /// `q = Z p` for the roots a result keeps (`Im λ ≥ 0`; the conjugates'
    /// columns stay zero), from `Z`'s structure: `N₅` in the root rows
    /// (`root`), the identity on the other coordinates.
    pub(super) fn expand(&self, root: [usize; 5], spec: &eigen::Spectrum) -> Mat<faer::c64> {
        let (n, k) = (self.z.nrows(), self.null5.ncols());
        let mut q = Mat::<faer::c64>::zeros(n, spec.lambda.len());
        let others: Vec<usize> = (0..n).filter(|i| !root.contains(i)).collect();
        for c in (0..spec.lambda.len()).filter(|&c| spec.lambda[c].im >= 0.0) {
            let p = spec.vectors.col_as_slice(c);
            let out = q.col_as_slice_mut(c);
            for (s, &r) in root.iter().enumerate() {
                out[r] = (0..k).map(|j| p[j] * self.null5[(s, j)]).sum();
            }
            for (j, &r) in others.iter().enumerate() {
                out[r] = p[k + j];
            }
        }
        q
    }

    /// `N₅ᵀ M N₅` of a 5 × 5 root block, added to the first `k` rows and
    /// columns of `out`.
    pub(super) fn add_root_block(&self, m5: &[[f64; 5]; 5], out: &mut Mat<f64>) {
        let n5 = &self.null5;
        for i in 0..n5.ncols() {
            for j in 0..n5.ncols() {
                let mut acc = 0.0;
                for s in 0..5 {
                    for t in 0..5 {
                        acc += n5[(s, i)] * m5[s][t] * n5[(t, j)];
                    }
                }
                out[(i, j)] += acc;
            }
        }
    }
}

impl Reduced {
    /// The symmetric-definite solve `C x = ω²A x` at rotor speed `omega`
    /// with the retention's root stiffness `k5`: `K̃ = L⁻¹CL⁻ᵀ` from the
    /// cached `K̃_e + Ω²K̃_Ω` and the `k × k` root block, its
    /// eigen-decomposition `K̃ y = μ y`, and for each mode (ascending `μ`)
    /// `ω²` by the Rayleigh quotient `xᵀCx / yᵀy` with `x = L⁻ᵀy`
    /// (`xᵀAx = yᵀy`), as [`eigen::symmetric_quadratic_factored`] refines
    /// it, and the kinetic-energy fractions `yᵀE_b y / yᵀy`. Returns
    /// `(ω², y, fractions)`.
    pub(super) fn symmetric_light(&self, omega: f64, k5: &[[f64; 5]; 5]) -> Result<LightParts> {
        LIGHT_SCRATCH.with(|ws| self.symmetric_light_in(omega, k5, &mut ws.borrow_mut()))
    }

    fn symmetric_light_in(&self, omega: f64, k5: &[[f64; 5]; 5], ws: &mut LightScratch) -> Result<LightParts> {
        let m = self.a.nrows();
        let k = self.null5.ncols();
        let w2 = omega * omega;
        let li = &self.l_inv;
        ws.size(m, &self.blocks);
        let LightScratch { c, kt, x, cx, ey, mu, blocks, pairs } = ws;
        for j in 0..m {
            let (ce, co) = (self.k_e.col_as_slice(j), self.k_omega.col_as_slice(j));
            for (o, (x, y)) in c.col_as_slice_mut(j).iter_mut().zip(ce.iter().zip(co)) {
                *o = x + w2 * y;
            }
            let (te, to) = (self.kt_e.col_as_slice(j), self.kt_omega.col_as_slice(j));
            for (o, (x, y)) in kt.col_as_slice_mut(j).iter_mut().zip(te.iter().zip(to)) {
                *o = x + w2 * y;
            }
        }
        if k > 0 {
            // C's root block N₅ᵀK₅N₅ (k × k, top left), and L⁻¹ of it: only
            // the first k columns of L⁻¹ meet it.
            let mut r = Mat::<f64>::zeros(k, k);
            self.add_root_block(k5, &mut r);
            let lr = Mat::<f64>::from_fn(m, k, |i, b| (0..k).map(|a| li[(i, a)] * r[(a, b)]).sum());
            for j in 0..m {
                for i in j..m {
                    kt[(i, j)] += (0..k).map(|b| lr[(i, b)] * li[(j, b)]).sum::<f64>();
                }
            }
            for j in 0..k {
                for i in 0..k {
                    c[(i, j)] += r[(i, j)];
                }
            }
        }
        let mut y = Mat::<f64>::zeros(m, m);
        if self.blocks.len() == 1 {
            eigen::self_adjoint_evd_into(kt.as_ref(), mu, y.as_mut())?;
        } else {
            // Block by block, then all pairs in ascending order (as one
            // solve of the whole would order them).
            pairs.clear();
            for (b, (idx, (sub, s, u))) in self.blocks.iter().zip(blocks.iter_mut()).enumerate() {
                for (j, &cj) in idx.iter().enumerate() {
                    for (i, &ri) in idx.iter().enumerate().skip(j) {
                        sub[(i, j)] = kt[(ri, cj)];
                    }
                }
                eigen::self_adjoint_evd_into(sub.as_ref(), s, u.as_mut())?;
                pairs.extend(s.iter().enumerate().map(|(c, &v)| (v, b, c)));
            }
            pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
            for (col, &(v, b, c)) in pairs.iter().enumerate() {
                mu[col] = v;
                let out = y.col_as_slice_mut(col);
                for (r, &i) in self.blocks[b].iter().enumerate() {
                    out[i] = blocks[b].2[(r, c)];
                }
            }
        }
        // X = L⁻ᵀY, (CX), (E Y): products in column (axpy) form, which
        // vectorizes at this size.
        product_into(&self.l_inv_t, &y, x, true);
        product_into(c, x, cx, false);
        product_into(&self.energy, &y, ey, false);
        let dot = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
        let mut w2s = Vec::with_capacity(m);
        let mut energy = Vec::with_capacity(m);
        for col in 0..m {
            let yk = y.col_as_slice(col);
            w2s.push(dot(x.col_as_slice(col), cx.col_as_slice(col)) / dot(yk, yk));
            let eyk = ey.col_as_slice(col);
            let e = [0, 1, 2].map(|b| dot(yk, &eyk[b * m..(b + 1) * m]));
            let tot: f64 = e.iter().sum();
            energy.push(if tot > 0.0 { e.map(|v| v / tot) } else { e });
        }
        Ok((w2s, y, energy))
    }

    /// `q = Z L⁻ᵀ y` of a vector in the mass-orthonormal coordinates of
    /// [`Light`] (`root`: the root DOFs' rows in `q`).
    pub(crate) fn full(&self, root: [usize; 5], y: &[f64], q: &mut [f64]) {
        let (m, k) = (self.a.nrows(), self.null5.ncols());
        let li = &self.l_inv;
        let p: Vec<f64> = (0..m).map(|i| (i..m).map(|j| li[(j, i)] * y[j]).sum()).collect();
        let mut j = k;
        for (r, o) in q.iter_mut().enumerate() {
            if let Some(s) = root.iter().position(|&x| x == r) {
                *o = (0..k).map(|c| p[c] * self.null5[(s, c)]).sum();
            } else {
                *o = p[j];
                j += 1;
            }
        }
    }
}

/// One undamped, non-gyroscopic solve on a cached reduction, in its
/// mass-orthonormal coordinates `y = LᵀZᵀq` (`ZᵀAZ = LLᵀ`, so `qᵀAq =
/// yᵀy` and the mass-weighted MAC of two solves on the same reduction is a
/// plain dot product of their `y`): what tracking needs of a solve
/// ([`Rotor::solve_light`]).
#[derive(Debug)]
pub(crate) struct Light {
    /// Rotor speed (rad/s).
    pub(crate) omega: f64,
    /// The reference frequency of [`eigen::classify`] (rad/s), as
    /// [`Rotor::solve`] takes it.
    pub(crate) omega_ref: f64,
    /// `ω²` of each mode (Rayleigh quotients; negative for a divergence),
    /// in the eigen-solver's order.
    pub(crate) w2: Vec<f64>,
    /// Each mode's `y` (orthonormal columns, same order).
    pub(crate) y: Mat<f64>,
    /// Kinetic-energy fractions `(lag, flap, torsion)` of each mode.
    pub(crate) energy: Vec<[f64; 3]>,
    /// The reduction the coordinates belong to.
    pub(crate) reduced: Arc<Reduced>,
    /// The blade's matrices of the solve.
    pub(crate) bm: Arc<BladeMatrices>,
}

impl Light {
    /// The spectrum as [`eigen::symmetric_quadratic`] gives it (`±iω` for
    /// `ω² ≥ 0`, `±√(−ω²)` otherwise), each root with the mode it belongs
    /// to, or `None` where that function leaves the vector zero (the
    /// conjugate of an oscillatory root).
    pub(crate) fn roots(&self) -> impl Iterator<Item = (faer::c64, Option<usize>)> + '_ {
        self.w2.iter().enumerate().flat_map(|(k, &w2)| {
            if w2 >= 0.0 {
                let w = w2.sqrt();
                [(faer::c64::new(0.0, w), Some(k)), (faer::c64::new(0.0, -w), None)]
            } else {
                let r = (-w2).sqrt();
                [(faer::c64::new(r, 0.0), Some(k)), (faer::c64::new(-r, 0.0), Some(k))]
            }
        })
    }

    /// Debug builds: the same oscillatory eigenvalues and energy fractions
    /// as the solve through [`Modes`]: frequencies to 1e-9 (apart from the
    /// near-zero roots, whose classification is round-off), fractions to
    /// 1e-8 plus the round-off a neighbour at `ω²`-distance `g` mixes in,
    /// `10 ε max|ω²| / g`.
    pub(super) fn check_against(&self, modes: &Modes) -> Result<()> {
        let lambda: Vec<faer::c64> = self.roots().map(|r| r.0).collect();
        let kinds = eigen::classify(&lambda, self.omega_ref);
        let floor = 1e-6 * self.omega_ref;
        let mut osc: Vec<(f64, usize)> = (0..lambda.len())
            .filter(|&i| kinds[i] == eigen::RootKind::Oscillatory && lambda[i].norm() > floor)
            .map(|i| (lambda[i].norm(), i / 2))
            .collect();
        osc.sort_by(|a, b| a.0.total_cmp(&b.0));
        let theirs: Vec<(f64, [f64; 3])> = modes
            .eigenvalues
            .iter()
            .zip(&modes.energy_fractions)
            .filter(|(l, _)| l.norm() > floor)
            .map(|(l, e)| (l.norm(), *e))
            .collect();
        let top = self.w2.iter().fold(0.0f64, |a, w| a.max(w.abs()));
        let tol = |k: usize| {
            let gap = (0..self.w2.len())
                .filter(|&j| j != k)
                .map(|j| (self.w2[j] - self.w2[k]).abs())
                .fold(f64::INFINITY, f64::min);
            1e-8 + 10.0 * f64::EPSILON * top / gap
        };
        let ok = osc.len() == theirs.len()
            && osc.iter().zip(&theirs).all(|(&(f, k), (g, e))| {
                (f - g).abs() <= 1e-9 * g && (0..3).all(|b| (self.energy[k][b] - e[b]).abs() <= tol(k))
            });
        if ok {
            Ok(())
        } else {
            Err(Error::Numerical(format!(
                "light symmetric solve differs from the full one at {} rad/s: {osc:?} {:?} vs {theirs:?}",
                self.omega, self.energy
            )))
        }
    }
}

/// `a b` of small dense matrices, column by column as sums of `a`'s
/// columns (independent lanes, so the inner loop vectorizes).
pub(crate) fn product(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    let mut out = Mat::<f64>::zeros(a.nrows(), b.ncols());
    product_into(a, b, &mut out, false);
    out
}

/// [`product`] into `out` (of the right size); `upper`: `a` is upper
/// triangular (its column `j` is read down to row `j` only).
fn product_into(a: &Mat<f64>, b: &Mat<f64>, out: &mut Mat<f64>, upper: bool) {
    for k in 0..b.ncols() {
        let o = out.col_as_slice_mut(k);
        o.fill(0.0);
        for (j, &s) in b.col_as_slice(k).iter().enumerate() {
            if s == 0.0 {
                continue;
            }
            let col = a.col_as_slice(j);
            let col = if upper { &col[..=j] } else { col };
            for (x, y) in o.iter_mut().zip(col) {
                *x += y * s;
            }
        }
    }
}

/// The sets of coordinates `0..m` that no entry of `kt_e`, `kt_omega`
/// (symmetric, `m × m`) or of the root block's image `L⁻¹[:, :k] R
/// L⁻¹[:, :k]ᵀ` joins ([`Reduced`]'s `blocks`), each ascending, ordered by
/// their first coordinate.
fn uncoupled(kt_e: &Mat<f64>, kt_omega: &Mat<f64>, l_inv: &Mat<f64>, k: usize) -> Vec<Vec<usize>> {
    let m = kt_e.nrows();
    let mut set: Vec<usize> = (0..m).collect();
    pub(super) fn root(set: &mut [usize], mut i: usize) -> usize {
        while set[i] != i {
            set[i] = set[set[i]];
            i = set[i];
        }
        i
    }
    let join = |set: &mut Vec<usize>, i: usize, j: usize| {
        let (a, b) = (root(set, i), root(set, j));
        set[a.max(b)] = a.min(b);
    };
    for j in 0..m {
        for i in j + 1..m {
            if kt_e[(i, j)] != 0.0 || kt_omega[(i, j)] != 0.0 {
                join(&mut set, i, j);
            }
        }
    }
    // The root block reaches every row where one of L⁻¹'s first k columns
    // is non-zero.
    for i in 0..m {
        if (0..k).any(|b| l_inv[(i, b)] != 0.0) {
            join(&mut set, i, 0);
        }
    }
    let mut blocks: Vec<(usize, Vec<usize>)> = vec![];
    for i in 0..m {
        let r = root(&mut set, i);
        match blocks.iter_mut().find(|(b, _)| *b == r) {
            Some((_, v)) => v.push(i),
            None => blocks.push((r, vec![i])),
        }
    }
    blocks.into_iter().map(|(_, v)| v).collect()
}

/// Per-thread scratch of [`Reduced::symmetric_light`], reused across the
/// speeds of a diagram: `C`, `K̃`, `X = L⁻ᵀY`, `CX`, `EY` and the
/// eigenvalues of `K̃`.
struct LightScratch {
    c: Mat<f64>,
    kt: Mat<f64>,
    x: Mat<f64>,
    cx: Mat<f64>,
    ey: Mat<f64>,
    mu: Vec<f64>,
    /// Per uncoupled set: its block of `K̃`, eigenvalues and eigenvectors.
    blocks: Vec<(Mat<f64>, Vec<f64>, Mat<f64>)>,
    /// `(μ, set, column)` of every eigenpair of the sets.
    pairs: Vec<(f64, usize, usize)>,
}

impl LightScratch {
    /// Sized for `m` coordinates split into `sets`.
    fn size(&mut self, m: usize, sets: &[Vec<usize>]) {
        if self.c.nrows() != m {
            let sq = || Mat::<f64>::zeros(m, m);
            self.c = sq();
            self.kt = sq();
            self.x = sq();
            self.cx = sq();
            self.ey = Mat::zeros(3 * m, m);
            self.mu = vec![0.0; m];
        }
        let same = self.blocks.len() == sets.len() && self.blocks.iter().zip(sets).all(|(b, s)| b.1.len() == s.len());
        if !same && sets.len() > 1 {
            self.blocks = sets
                .iter()
                .map(|s| (Mat::zeros(s.len(), s.len()), vec![0.0; s.len()], Mat::zeros(s.len(), s.len())))
                .collect();
        }
    }
}

thread_local! {
    static LIGHT_SCRATCH: std::cell::RefCell<LightScratch> = std::cell::RefCell::new(LightScratch {
        c: Mat::zeros(0, 0),
        kt: Mat::zeros(0, 0),
        x: Mat::zeros(0, 0),
        cx: Mat::zeros(0, 0),
        ey: Mat::zeros(0, 0),
        mu: vec![],
        blocks: vec![],
        pairs: vec![],
    });
}

/// `(ω², y, kinetic-energy fractions)` of [`Reduced::symmetric_light`].
type LightParts = (Vec<f64>, Mat<f64>, Vec<[f64; 3]>);
