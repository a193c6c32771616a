//! Results of one solve (docs/theory.md §5): oscillatory modes sorted by
//! natural frequency, named by kinetic-energy fraction, normalized so the
//! largest tip component is `1 + 0i`; real and static roots kept apart.

use std::f64::consts::PI;
use std::fmt;
use std::sync::Arc;

use faer::{c64, Mat};

use crate::blade::{Blade, BladeMatrices};
use crate::eigen::{classify, RootKind, Spectrum};

/// The family a mode belongs to by its largest kinetic-energy fraction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Family {
    /// In-plane bending (`v`).
    Lag,
    /// Out-of-plane bending (`w`).
    Flap,
    /// Torsion (`φ`).
    Torsion,
}

impl Family {
    /// `"lag"`, `"flap"` or `"torsion"`.
    pub fn name(self) -> &'static str {
        match self {
            Family::Lag => "lag",
            Family::Flap => "flap",
            Family::Torsion => "torsion",
        }
    }
}

/// A mode's name: family and index within the family (1-based).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct ModeKind {
    /// Dominant family.
    pub family: Family,
    /// 1 for the lowest mode of that family, and so on.
    pub index: usize,
}

impl fmt::Display for ModeKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} {}", self.family.name(), self.index)
    }
}

/// Complex mode shapes at span stations: `[mode][station]`.
#[derive(Debug, Clone, PartialEq)]
pub struct Shapes {
    /// In-plane deflection `v` (m).
    pub v: Vec<Vec<c64>>,
    /// Out-of-plane deflection `w` (m).
    pub w: Vec<Vec<c64>>,
    /// Torsion `φ` (rad).
    pub phi: Vec<Vec<c64>>,
}

/// Modes of a rotor at one operating point.
#[derive(Debug, Clone)]
pub struct Modes {
    /// Rotor speed `Ω` (rad/s).
    pub omega: f64,
    /// Collective pitch `θ₀` (rad) of the solve.
    pub collective: f64,
    /// Coning `β_c` (rad) of the solve.
    pub coning: f64,
    /// Oscillatory eigenvalues `λ = σ + iω_d` (`ω_d > 0`), sorted by `|λ|`.
    pub eigenvalues: Vec<c64>,
    /// Eigenvectors in the blade's generalized coordinates (`N × n_modes`),
    /// normalized so the largest of the tip `v`, `w`, `φ` is `1 + 0i`.
    /// Empty when vectors were not requested.
    pub vectors: Mat<c64>,
    /// The same eigenvectors in the coordinates the retention adds after
    /// the blade's (a flexbeam with mass: its fixed-interface modes,
    /// docs/theory.md §3; `Σm × n_modes`, empty without them).
    pub attached_vectors: Mat<c64>,
    /// [`Modes::attached_vectors`] of the real roots.
    pub attached_real_vectors: Mat<c64>,
    /// Each mode's name.
    pub kinds: Vec<ModeKind>,
    /// Kinetic-energy fractions `(lag, flap, torsion)` of each mode.
    pub energy_fractions: Vec<[f64; 3]>,
    /// Kinetic-energy fractions `(lag, flap, torsion)` of each real root's
    /// vector (empty when vectors were not requested).
    pub real_energy_fractions: Vec<[f64; 3]>,
    /// Real roots (1/s), ascending: overdamped modes, static instabilities
    /// (a positive root) and static zero roots (exactly 0).
    pub real_roots: Vec<f64>,
    /// Eigenvectors of the real roots (`N × n_real`, same order), normalized
    /// like [`Modes::vectors`]; empty when vectors were not requested.
    pub real_vectors: Mat<c64>,
    /// How many of the real roots are static zero roots.
    pub n_zero_roots: usize,
    /// For each real root, the root DOF (index into `(v₀, ξ, w₀, β, φ₀)`)
    /// with the largest kinetic energy `A_ii |q_i|²` in its vector (empty
    /// when vectors were not requested).
    pub real_root_dofs: Vec<usize>,
    /// Notes from assembly (redundant constraints …).
    pub warnings: Vec<String>,
    /// Largest normwise backward error of the modes, when checked
    /// ([`crate::Rotor::modes_checked`]).
    pub residual: Option<f64>,
    blade: Arc<Blade>,
    /// The retention and blade matrices of the solve, for
    /// [`Modes::energy_by_part`] (set when vectors were computed).
    pub(crate) energy_context: Option<Arc<crate::analysis::energy::EnergyContext>>,
}

impl Modes {
    /// Builds the result from a spectrum; `omega_ref` separates resolved
    /// real roots from the basis's non-physical fast ones.
    pub(crate) fn from_spectrum(
        blade: Arc<Blade>,
        bm: &BladeMatrices,
        omega: f64,
        spec: Spectrum,
        omega_ref: f64,
        warnings: Vec<String>,
    ) -> Modes {
        let kinds = classify(&spec.lambda, omega_ref);
        let mut osc: Vec<usize> = (0..spec.lambda.len()).filter(|&i| kinds[i] == RootKind::Oscillatory).collect();
        osc.sort_by(|&i, &j| spec.lambda[i].norm().total_cmp(&spec.lambda[j].norm()));
        let mut real: Vec<(f64, usize)> = Vec::new();
        let mut n_zero = 0;
        for (i, k) in kinds.iter().enumerate() {
            match k {
                RootKind::Real => real.push((spec.lambda[i].re, i)),
                RootKind::Zero => {
                    n_zero += 1;
                    real.push((0.0, i))
                }
                _ => {}
            }
        }
        real.sort_by(|a, b| a.0.total_cmp(&b.0));
        let real_roots: Vec<f64> = real.iter().map(|r| r.0).collect();
        let eigenvalues: Vec<c64> = osc.iter().map(|&i| spec.lambda[i]).collect();

        let lay = bm.layout;
        let n = lay.n();
        let has_vec = spec.vectors.ncols() > 0;
        let tip = if has_vec { Some(blade.basis_at(blade.length())) } else { None };
        // Each kept column normalized once (largest tip value 1 + 0i) and
        // split: the blade's coordinates, then the retention's own (rows past
        // the blade's: a flexbeam with mass).
        let extra = if has_vec { spec.vectors.nrows().saturating_sub(n) } else { 0 };
        let normalized = |cols: &[usize]| -> (Mat<c64>, Mat<c64>) {
            let Some(tip) = &tip else { return (Mat::zeros(0, 0), Mat::zeros(0, 0)) };
            let mut blade_part = Mat::<c64>::zeros(n, cols.len());
            let mut own = Mat::<c64>::zeros(extra, if extra > 0 { cols.len() } else { 0 });
            for (k, &i) in cols.iter().enumerate() {
                let v = spec.vectors.col_as_slice(i);
                let scale = normalizer(v, tip, lay.nv, lay.nw);
                for (o, x) in blade_part.col_as_slice_mut(k).iter_mut().zip(v) {
                    *o = x / scale;
                }
                if extra > 0 {
                    for (o, x) in own.col_as_slice_mut(k).iter_mut().zip(&v[n..]) {
                        *o = x / scale;
                    }
                }
            }
            (blade_part, own)
        };
        let (vectors, attached_vectors) = normalized(&osc);
        let (real_vectors, attached_real_vectors) = normalized(&real.iter().map(|r| r.1).collect::<Vec<usize>>());
        let (energy, real_energy) = if has_vec {
            (kinetic_fractions(&vectors, &bm.a, lay), kinetic_fractions(&real_vectors, &bm.a, lay))
        } else {
            (Vec::new(), Vec::new())
        };
        let root_idx = lay.root();
        let real_root_dofs = (0..real_vectors.ncols())
            .map(|k| {
                let ke = |i: usize| bm.a[(root_idx[i], root_idx[i])] * real_vectors[(root_idx[i], k)].norm_sqr();
                (0..5).max_by(|&i, &j| ke(i).total_cmp(&ke(j))).unwrap_or(0)
            })
            .collect();
        let families: Vec<Family> = energy.iter().map(|e| dominant(*e)).collect();
        let mut count = [0usize; 3];
        let kinds = families
            .into_iter()
            .map(|f| {
                let c = &mut count[f as usize];
                *c += 1;
                ModeKind { family: f, index: *c }
            })
            .collect();
        Modes {
            omega,
            collective: bm.theta0,
            coning: bm.beta_c,
            eigenvalues,
            vectors,
            attached_vectors,
            attached_real_vectors,
            kinds,
            energy_fractions: energy,
            real_energy_fractions: real_energy,
            real_roots,
            real_vectors,
            n_zero_roots: n_zero,
            real_root_dofs,
            warnings,
            residual: None,
            blade,
            energy_context: None,
        }
    }

    /// Number of oscillatory modes.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }
    /// True when there is no oscillatory mode.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }
    /// Natural frequencies `ω_n = |λ|` (rad/s).
    pub fn frequency(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|l| l.norm()).collect()
    }
    /// Damped frequencies `Im λ` (rad/s).
    pub fn damped_frequency(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|l| l.im).collect()
    }
    /// Rotor speed (rpm).
    pub fn rpm(&self) -> f64 {
        self.omega * 30.0 / PI
    }
    /// Natural frequencies (Hz).
    pub fn frequency_hz(&self) -> Vec<f64> {
        self.frequency().iter().map(|w| w / (2.0 * PI)).collect()
    }
    /// Natural frequencies per rev, `None` at zero rotor speed.
    pub fn per_rev(&self) -> Option<Vec<f64>> {
        (self.omega > 0.0).then(|| self.frequency().iter().map(|w| w / self.omega).collect())
    }
    /// A condition estimate: the spread `max |λ| / min |λ|` of the
    /// non-zero roots. Relative errors of the lowest modes are about
    /// `ε` times this (ε = 2.2e-16).
    pub fn condition(&self) -> f64 {
        let all = self.eigenvalues.iter().map(|l| l.norm()).chain(self.real_roots.iter().map(|r| r.abs()));
        let (lo, hi) = all.filter(|&x| x > 0.0).fold((f64::INFINITY, 0.0f64), |(lo, hi), x| (lo.min(x), hi.max(x)));
        if hi > 0.0 {
            hi / lo
        } else {
            1.0
        }
    }

    /// Damping ratios `ζ = −Re λ / |λ|`.
    pub fn damping_ratio(&self) -> Vec<f64> {
        self.eigenvalues.iter().map(|l| -l.re / l.norm()).collect()
    }

    /// [`Modes::shape`] with the stations checked: each finite and in
    /// `[0, L]` (an error names the station otherwise).
    pub fn shape_at(&self, s: &[f64]) -> crate::error::Result<Shapes> {
        let len = self.blade.length();
        for (i, &x) in s.iter().enumerate() {
            if !(x.is_finite() && (-1e-12..=len * (1.0 + 1e-12)).contains(&x)) {
                return Err(crate::error::Error::invalid(format!("s[{i}]"), x, format!("a station in [0, {len}]")));
            }
        }
        Ok(self.shape(s))
    }

    /// Complex `v`, `w`, `φ` of every mode at span stations `s` (m from
    /// the attachment), paper Eq. 10.
    pub fn shape(&self, s: &[f64]) -> Shapes {
        let lay = self.blade.layout();
        let basis: Vec<_> = s.iter().map(|&x| self.blade.basis_at(x)).collect();
        let mut out = Shapes { v: vec![], w: vec![], phi: vec![] };
        for k in 0..self.vectors.ncols() {
            let q: Vec<c64> = (0..lay.n()).map(|r| self.vectors[(r, k)]).collect();
            let (mut v, mut w, mut p) = (vec![], vec![], vec![]);
            for b in &basis {
                let t = tip_values(&q, b, lay.nv, lay.nw);
                v.push(t.0);
                w.push(t.1);
                p.push(t.2);
            }
            out.v.push(v);
            out.w.push(w);
            out.phi.push(p);
        }
        out
    }

    /// The blade the modes belong to.
    pub fn blade(&self) -> &Blade {
        &self.blade
    }

    /// Each mode's name with its kinetic-energy shares beside it where no
    /// family holds 60 % ([`label`]).
    pub fn labels(&self) -> Vec<String> {
        self.kinds.iter().zip(&self.energy_fractions).map(|(k, e)| label(&k.to_string(), *e)).collect()
    }

    /// Whether each mode lies within the basis's reach: natural frequency at
    /// most the highest retained cantilever frequency (above it the basis
    /// cannot resolve a mode; docs/theory.md §5).
    pub fn converged(&self) -> Vec<bool> {
        let top = self.blade.highest_retained_frequency();
        self.frequency().iter().map(|&w| w <= top).collect()
    }

    /// Whether each oscillatory mode is stable: `Re λ ≤` [`STABILITY_TOLERANCE`]` · |λ|`
    /// (docs/theory.md §5). A mode with `Re λ > 0` grows (flutter, or a
    /// negative damper).
    pub fn stable(&self) -> Vec<bool> {
        self.eigenvalues.iter().map(|l| l.re <= STABILITY_TOLERANCE * l.norm()).collect()
    }

    /// The positive real roots (1/s, ascending): static divergences.
    pub fn divergent_roots(&self) -> Vec<f64> {
        self.real_roots.iter().copied().filter(|&r| r > 0.0).collect()
    }

    /// True when every oscillatory mode is [`Modes::stable`] and no real
    /// root is positive.
    pub fn is_stable(&self) -> bool {
        self.stable().iter().all(|&s| s) && self.divergent_roots().is_empty()
    }

    /// The direction of each positive real root ([`Modes::divergent_roots`],
    /// same order): its dominant family by kinetic energy and its root DOF
    /// with the largest kinetic energy, e.g. `"lag (root xi)"`; `"unknown"`
    /// when vectors were not requested.
    pub fn divergent_directions(&self) -> Vec<String> {
        const DOF: [&str; 5] = ["v0", "xi", "w0", "beta", "phi0"];
        (0..self.real_roots.len())
            .filter(|&k| self.real_roots[k] > 0.0)
            .map(|k| match (self.real_energy_fractions.get(k), self.real_root_dofs.get(k)) {
                (Some(e), Some(&d)) => format!("{} (root {})", dominant(*e).name(), DOF[d]),
                _ => "unknown".to_string(),
            })
            .collect()
    }

    /// A printable table of the lowest `n` modes; when `None`, the
    /// converged ones (natural frequency within the basis's highest retained
    /// cantilever frequency), with a line saying how many above it are left
    /// out ([`Modes::table_all`] prints every mode). Modes above that
    /// frequency are marked `*`, unstable modes (`Re λ > 0`) `unstable`, and
    /// a line below names each static divergence (positive real root) and
    /// its direction. The name column is as wide as the longest name.
    pub fn table_n(&self, n: Option<usize>) -> String {
        self.table_rows(n, false)
    }

    /// A printable table of every mode, converged or not (as
    /// [`Modes::table_n`] otherwise).
    pub fn table_all(&self) -> String {
        self.table_rows(None, true)
    }

    /// How many of the lowest modes are converged (all of them up to the
    /// first above the basis's highest retained frequency).
    pub fn n_converged(&self) -> usize {
        self.converged().iter().take_while(|&&c| c).count()
    }

    fn table_rows(&self, n: Option<usize>, all: bool) -> String {
        let shown = if all { self.len() } else { n.unwrap_or_else(|| self.n_converged()) };
        let count = shown.min(self.len());
        let left_out = if n.is_none() && !all { self.len() - count } else { 0 };
        let mut s = String::new();
        s.push_str(&format!(
            "rotor speed {:.2} rad/s ({:.1} rpm), collective {:.2} deg, coning {:.2} deg\n",
            self.omega,
            self.omega * 30.0 / PI,
            self.collective.to_degrees(),
            self.coning.to_degrees()
        ));
        let f = self.frequency();
        let z = self.damping_ratio();
        let labels = self.labels();
        let ok = self.converged();
        let stable = self.stable();
        let w = labels[..count].iter().map(|l| l.chars().count()).max().unwrap_or(0).max(10);
        s.push_str(&format!(
            " #  {:<w$} {:>14} {:>13} {:>9} {:>15}\n",
            "mode", "freq (rad/s)", "freq (Hz)", "per rev", "damping ratio"
        ));
        for i in 0..count {
            let kind = labels.get(i).cloned().unwrap_or_default();
            let pr = if self.omega > 0.0 { format!("{:9.4}", f[i] / self.omega) } else { "        -".into() };
            let mark = match (ok[i], stable[i]) {
                (true, true) => "",
                (false, true) => "  *",
                (true, false) => "  unstable",
                (false, false) => "  * unstable",
            };
            s.push_str(&format!(
                "{:2}  {:<w$} {:14.4} {:13.4} {} {:>15}{mark}\n",
                i + 1,
                kind,
                f[i],
                f[i] / (2.0 * PI),
                pr,
                fixed(z[i], 6)
            ));
        }
        if ok[..count].iter().any(|x| !x) {
            s.push_str(&format!(
                "* above the basis's highest retained frequency ({:.1} rad/s): not converged; add modes\n",
                self.blade.highest_retained_frequency()
            ));
        }
        if left_out > 0 {
            s.push_str(&format!(
                "{left_out} mode(s) above the basis's highest retained frequency ({:.1} rad/s, not converged) not shown\n",
                self.blade.highest_retained_frequency()
            ));
        }
        if !self.real_roots.is_empty() {
            let r: Vec<String> = self.real_roots.iter().map(|&x| fixed(x, 6)).collect();
            s.push_str(&format!("real roots (1/s): [{}]\n", r.join(", ")));
        }
        for (r, d) in self.divergent_roots().iter().zip(self.divergent_directions()) {
            s.push_str(&format!("unstable: static divergence, real root {} 1/s, direction {d}\n", fixed(*r, 6)));
        }
        let flutter = stable.iter().filter(|&&x| !x).count();
        if flutter > 0 {
            s.push_str(&format!("unstable: {flutter} oscillatory mode(s) with Re λ > 0\n"));
        }
        s
    }

    /// A printable table of the converged modes ([`Modes::table_n`] with `None`).
    pub fn table(&self) -> String {
        self.table_n(None)
    }
}

/// The tip component (`v`, `w` or `φ`) largest in magnitude, by which a
/// mode is divided so that it becomes `1 + 0i`.
fn normalizer(q: &[c64], tip: &crate::blade::BasisValues, nv: usize, nw: usize) -> c64 {
    let (v, w, p) = tip_values(q, tip, nv, nw);
    let big = [v, w, p].into_iter().max_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap_or(c64::new(1.0, 0.0));
    if big.norm() > 0.0 {
        big
    } else {
        c64::new(1.0, 0.0)
    }
}

fn tip_values(q: &[c64], b: &crate::blade::BasisValues, nv: usize, nw: usize) -> (c64, c64, c64) {
    let mut v = c64::new(0.0, 0.0);
    let mut w = c64::new(0.0, 0.0);
    let mut p = c64::new(0.0, 0.0);
    for j in 0..nv {
        v += q[j] * b.v[0][j];
        w += q[j] * b.w_of_v[0][j];
    }
    for j in 0..nw {
        w += q[nv + j] * b.w[0][j];
        v += q[nv + j] * b.v_of_w[0][j];
    }
    for j in 0..b.phi[0].len() {
        p += q[nv + nw + j] * b.phi[0][j];
    }
    (v, w, p)
}

/// Kinetic-energy fractions `(lag, flap, torsion)` of each column of `q`:
/// `A` is block diagonal (v, w, φ), so Σ over a block of
/// `(Re q ∘ A Re q + Im q ∘ A Im q)` is that block's share of `qᴴ A q` (the
/// coupled enriched shapes of a twisted blade couple the v and w blocks:
/// each block then also takes half of their cross term).
fn kinetic_fractions(q: &Mat<c64>, a: &Mat<f64>, lay: crate::blade::Layout) -> Vec<[f64; 3]> {
    let (n, m) = (q.nrows(), q.ncols());
    let re = Mat::<f64>::from_fn(n, m, |r, k| q[(r, k)].re);
    let im = Mat::<f64>::from_fn(n, m, |r, k| q[(r, k)].im);
    let (are, aim) = (a * &re, a * &im);
    let blocks = [(0, lay.nv), (lay.nv, lay.nv + lay.nw), (lay.nv + lay.nw, n)];
    (0..m)
        .map(|k| {
            let (r, i) = (re.col_as_slice(k), im.col_as_slice(k));
            let (ar, ai) = (are.col_as_slice(k), aim.col_as_slice(k));
            let mut e = [0.0; 3];
            for (b, &(lo, hi)) in blocks.iter().enumerate() {
                e[b] = (lo..hi).map(|j| r[j] * ar[j] + i[j] * ai[j]).sum();
            }
            let tot: f64 = e.iter().sum();
            if tot > 0.0 {
                e.map(|x| x / tot)
            } else {
                e
            }
        })
        .collect()
}

/// The family with the largest kinetic-energy fraction.
pub(crate) fn dominant(e: [f64; 3]) -> Family {
    if e[0] >= e[1] && e[0] >= e[2] {
        Family::Lag
    } else if e[1] >= e[2] {
        Family::Flap
    } else {
        Family::Torsion
    }
}

/// Relative growth rate `Re λ / |λ|` above which an oscillatory mode is
/// reported unstable: the round-off of the state-form eigen-solver on an
/// undamped gyroscopic system is far below it.
pub const STABILITY_TOLERANCE: f64 = 1e-8;

/// Share of kinetic energy a family needs for a mode's name to stand alone;
/// below it, [`label`] shows the shares beside the name.
pub const NAME_SHARE: f64 = 0.6;

/// A mode's name, with the families' kinetic-energy shares beside it when
/// no family holds [`NAME_SHARE`] of the mode's kinetic energy:
/// `"flap 2 (flap 52%, torsion 45%)"` (shares of 5 % and more, largest first).
pub fn label(name: &str, e: [f64; 3]) -> String {
    if e.iter().any(|&x| x >= NAME_SHARE) || e.iter().all(|&x| x == 0.0) {
        return name.to_string();
    }
    let mut parts: Vec<(f64, &str)> =
        e.iter().zip(["lag", "flap", "torsion"]).filter(|(x, _)| **x >= 0.05).map(|(x, n)| (*x, n)).collect();
    parts.sort_by(|a, b| b.0.total_cmp(&a.0));
    let shares: Vec<String> = parts.iter().map(|(x, n)| format!("{n} {:.0}%", 100.0 * x)).collect();
    format!("{name} ({})", shares.join(", "))
}

/// `x` with `digits` decimals, never printed as a negative zero.
pub fn fixed(x: f64, digits: usize) -> String {
    let t = format!("{x:.digits$}");
    if t.starts_with('-') && t[1..].chars().all(|c| c == '0' || c == '.') {
        t[1..].to_string()
    } else {
        t
    }
}
