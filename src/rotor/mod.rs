//! A blade on its retention: caches the blade's Ω-split modal matrices per
//! `(θ₀, β_c)` and solves for modes at any rotor speed and retention.

use std::sync::{Arc, Mutex};

use faer::Mat;

use crate::assembly::{assemble, spread_warnings, Method, System};
use crate::blade::{Blade, BladeMatrices};
use crate::eigen;
use crate::error::{Error, Result};
use crate::modes::Modes;
use crate::retention::{Retention, RootInertia, RootRows};

mod damped;
mod hinges;
mod operating;
mod params;
mod reduced;

pub(crate) use damped::DampedLight;
pub use hinges::EquivalentHinges;
pub use operating::{Operating, MAX_RPM};
pub(crate) use reduced::{product, Light, Reduced};

#[derive(Debug, Default)]
struct Cache {
    entries: Vec<((u64, u64), Arc<BladeMatrices>)>,
    builds: usize,
    reduced: Vec<(Vec<u64>, Arc<Reduced>)>,
    reductions: usize,
    symmetric: usize,
    damped_light: usize,
}

/// The value a cache holds for `key`, if any.
fn cached<K: PartialEq, V: Clone>(entries: &[(K, V)], key: &K) -> Option<V> {
    entries.iter().find(|(k, _)| k == key).map(|(_, v)| v.clone())
}

/// Adds `(key, value)` to a cache of at most 64 entries, the oldest dropped.
fn cache<K, V>(entries: &mut Vec<(K, V)>, key: K, value: V) {
    if entries.len() >= 64 {
        entries.remove(0);
    }
    entries.push((key, value));
}

/// The blade's matrices, the retention's rows and their cached reduction.
type OnReduction = (Arc<BladeMatrices>, RootRows, Arc<Reduced>);

fn constraint_key(collective: f64, coning: f64, rows: &RootRows) -> Vec<u64> {
    let mut key = Vec::with_capacity(2 + 5 * rows.constraints.len());
    key.extend([collective.to_bits(), coning.to_bits()]);
    key.extend(rows.constraints.iter().flatten().map(|x| x.to_bits()));
    key
}

/// A blade with its root retention system.
#[derive(Debug, Clone)]
pub struct Rotor {
    blade: Arc<Blade>,
    /// Shared, not copied, by the rotors made from this one and by the
    /// energy context of each solve's [`Modes`].
    retention: Arc<Retention>,
    cache: Arc<Mutex<Cache>>,
    operating: Option<Operating>,
}

impl Rotor {
    /// A rotor of `blade` on `retention` ([`Retention::clamped`] for a cantilever).
    pub fn new(blade: Blade, retention: Retention) -> Self {
        Rotor { blade: Arc::new(blade), retention: Arc::new(retention), cache: Arc::default(), operating: None }
    }

    /// The same blade (and its cached modal matrices) on another retention.
    pub fn with_retention(&self, retention: Retention) -> Rotor {
        Rotor {
            blade: self.blade.clone(),
            retention: Arc::new(retention),
            cache: self.cache.clone(),
            operating: self.operating,
        }
    }

    /// The same retention and operating point on another blade (a new
    /// matrix cache).
    pub fn with_blade(&self, blade: Blade) -> Rotor {
        self.on_blade(blade).with_operating_opt(self.operating)
    }

    /// The same blade and retention with another basis size (a new blade,
    /// so a new matrix cache).
    pub fn with_modes(&self, modes: crate::blade::ModeCounts) -> Result<Rotor> {
        Ok(self.on_blade(self.blade.with_modes(modes)?).with_operating_opt(self.operating))
    }

    /// The same rotor with a default operating point (the one an input file
    /// names; used where a speed is not given).
    ///
    /// An enriched basis that follows the operating point
    /// ([`crate::blade::Basis::follows_operating`]) is rebuilt at its
    /// collective and coning (a new blade, so a new matrix cache;
    /// docs/theory.md §2). Should that fail, the blade is kept as it is
    /// ([`Blade::accuracy`] tells how far its shapes are then).
    pub fn with_operating(&self, operating: Operating) -> Rotor {
        let b = &self.blade;
        if b.basis().follows_operating() {
            if let Ok(nb) = b.at_operating(operating.collective_deg, operating.coning_deg) {
                if nb.reference_basis() != b.reference_basis() {
                    return self.on_blade(nb).with_operating_opt(Some(operating));
                }
            }
        }
        self.with_operating_opt(Some(operating))
    }

    /// Another blade (so a new matrix cache) on this rotor's retention.
    fn on_blade(&self, blade: Blade) -> Rotor {
        Rotor { blade: Arc::new(blade), retention: self.retention.clone(), cache: Arc::default(), operating: None }
    }

    fn with_operating_opt(&self, operating: Option<Operating>) -> Rotor {
        Rotor { operating, ..self.clone() }
    }

    /// The default operating point (rpm 0, no pitch, no coning unless set).
    pub fn default_operating(&self) -> Operating {
        self.operating.unwrap_or_default()
    }

    /// The operating point, if one was set ([`Rotor::with_operating`], an
    /// input file's `[operating]`).
    pub fn operating(&self) -> Option<Operating> {
        self.operating
    }

    /// The operating point of a call: each value given overrides the
    /// rotor's stored one ([`Rotor::default_operating`]), each `None`
    /// takes it. Every entry point of the bindings and the CLI resolves
    /// its `rpm`, `collective_deg` and `coning_deg` here, so a rotor read
    /// from a deck with a pitch and a precone is solved at them.
    ///
    /// ```
    /// use rotormodes::{Operating, Rotor};
    /// let rotor = rotormodes::paper::case("II", Default::default(), &[])?
    ///     .with_operating(Operating { rpm: 286.0, collective_deg: 10.0, coning_deg: 3.0 });
    /// let op = rotor.operating_at(Some(200.0), None, Some(0.0));
    /// assert_eq!(op, Operating { rpm: 200.0, collective_deg: 10.0, coning_deg: 0.0 });
    /// # Ok::<(), rotormodes::Error>(())
    /// ```
    pub fn operating_at(&self, rpm: Option<f64>, collective_deg: Option<f64>, coning_deg: Option<f64>) -> Operating {
        let d = self.default_operating();
        Operating {
            rpm: rpm.unwrap_or(d.rpm),
            collective_deg: collective_deg.unwrap_or(d.collective_deg),
            coning_deg: coning_deg.unwrap_or(d.coning_deg),
        }
    }

    /// The blade.
    pub fn blade(&self) -> &Blade {
        &self.blade
    }
    /// The blade, shared.
    pub fn blade_arc(&self) -> Arc<Blade> {
        self.blade.clone()
    }
    /// The retention system.
    pub fn retention(&self) -> &Retention {
        &self.retention
    }

    /// How many times modal matrices were computed for this blade (by any
    /// rotor sharing it).
    pub fn matrix_builds(&self) -> usize {
        self.cache.lock().map(|c| c.builds).unwrap_or(0)
    }

    /// How many times the blade's matrices were projected on the null space
    /// of a set of constraint rows (once per `(θ₀, β_c)` and set of rows,
    /// by any rotor sharing the blade; rotor speed and finite elements do
    /// not count).
    pub fn reductions(&self) -> usize {
        self.cache.lock().map(|c| c.reductions).unwrap_or(0)
    }

    /// How many solves took the symmetric half-size path (undamped and
    /// non-gyroscopic on the null space of the constraints), by any rotor
    /// sharing the blade.
    pub fn symmetric_solves(&self) -> usize {
        self.cache.lock().map(|c| c.symmetric).unwrap_or(0)
    }

    /// The blade's modal matrices at `(θ₀, β_c)` (rad), computed once.
    pub fn blade_matrices(&self, collective: f64, coning: f64) -> Result<Arc<BladeMatrices>> {
        let key = (collective.to_bits(), coning.to_bits());
        if let Ok(c) = self.cache.lock() {
            if let Some(m) = cached(&c.entries, &key) {
                return Ok(m);
            }
        }
        let m = Arc::new(self.blade.matrices(collective, coning)?);
        if let Ok(mut c) = self.cache.lock() {
            c.builds += 1;
            cache(&mut c.entries, key, m.clone());
        }
        Ok(m)
    }

    /// Where the root body sits at an operating point (attachment radius,
    /// coning), for the root hardware's terms, with the blade's scale of
    /// the rigid limits.
    pub fn root_frame(&self, op: &Operating) -> crate::retention::RootFrame {
        self.frame_at(op.collective(), op.coning(), op.omega())
    }

    /// [`Rotor::root_frame`] at a collective and coning (rad) and a rotor
    /// speed (rad/s).
    pub fn frame_at(&self, collective: f64, coning: f64, omega: f64) -> crate::retention::RootFrame {
        // The rigid limit's scale (docs/theory.md §3, "Rigid limits"): the
        // blade's rigid root-mode mass and its highest retained frequency.
        let rigid = self.blade_matrices(collective, coning).ok().and_then(|bm| {
            let idx = bm.layout.root();
            let a_rr = idx.map(|i| idx.map(|j| bm.a[(i, j)]));
            crate::retention::RigidLimit::new(a_rr, self.blade.highest_retained_frequency().max(omega))
        });
        crate::retention::RootFrame { attachment: self.blade.attachment(), coning, rigid }
    }

    /// The reduced speed-independent matrices for these constraint rows,
    /// computed once per blade, `(θ₀, β_c)` and set of rows.
    fn reduced(&self, bm: &BladeMatrices, rows: &RootRows) -> Result<Arc<Reduced>> {
        let key = constraint_key(bm.theta0, bm.beta_c, rows);
        if let Ok(c) = self.cache.lock() {
            if let Some(r) = cached(&c.reduced, &key) {
                return Ok(r);
            }
        }
        // Computed outside the lock: parallel variants with different
        // constraint rows do not wait for each other.
        let r = Arc::new(Reduced::new(bm, rows)?);
        if let Ok(mut c) = self.cache.lock() {
            c.reductions += 1;
            cache(&mut c.reduced, key, r.clone());
        }
        Ok(r)
    }

    /// The solve on the cached reduction ([`Reduced`]): everything but the
    /// descriptor method and complex stiffness. `None` where it does not
    /// apply. Undamped, non-gyroscopic systems (`ZᵀBZ = 0`) take the
    /// symmetric half-size path.
    fn solve_reduced(&self, op: &Operating, method: Method, vectors: bool) -> Result<Option<Modes>> {
        let Some((bm, rows, red)) = self.on_reduction(op, method)? else { return Ok(None) };
        let omega = op.omega();
        let w2 = omega * omega;
        let m = red.a.nrows();
        let mut c = Mat::<f64>::from_fn(m, m, |i, j| red.k_e[(i, j)] + w2 * red.k_omega[(i, j)]);
        red.add_root_block(&rows.stiffness, &mut c);
        let damped = red.gyroscopic || rows.damping.iter().flatten().any(|&x| x != 0.0);
        let mut b = if damped { Mat::<f64>::from_fn(m, m, |i, j| omega * red.g[(i, j)]) } else { Mat::zeros(0, 0) };
        if damped {
            red.add_root_block(&rows.damping, &mut b);
        }
        let k = red.null5.ncols();
        let top = (k..m).filter(|&j| red.a[(j, j)] > 0.0).map(|j| c[(j, j)] / red.a[(j, j)]).fold(0.0f64, f64::max);
        let mut warnings = spread_warnings(top, red.root_mass, &rows);
        warnings.extend(red.warnings.iter().cloned());
        let undamped = (0..b.ncols()).all(|j| b.col_as_slice(j).iter().all(|&x| x == 0.0));
        let mut spec = if undamped {
            if let Ok(mut c) = self.cache.lock() {
                c.symmetric += 1;
            }
            eigen::symmetric_quadratic_factored(&red.l_inv, &red.a, &c, vectors)?
        } else {
            eigen::quadratic_factored(&red.l_inv, &b, &c, vectors)?
        };
        if vectors {
            spec.vectors = red.expand(bm.layout.root(), &spec);
        }
        let omega_ref = self.blade.highest_retained_frequency().max(omega);
        let mut modes = Modes::from_spectrum(self.blade.clone(), &bm, omega, spec, omega_ref, warnings);
        if vectors {
            modes.energy_context = Some(self.energy_context(op, &bm));
        }
        Ok(Some(modes))
    }

    /// What a solve on the cached reduction starts from (the operating
    /// point and the retention checked): the blade's matrices, the
    /// retention's rows and their reduction. `None` for the descriptor
    /// method, complex stiffness, root hardware (mass, Coriolis and
    /// centrifugal blocks on the root DOFs: the reduction caches `A`
    /// without them) and the pseudo-forcing method with constraints.
    fn on_reduction(&self, op: &Operating, method: Method) -> Result<Option<OnReduction>> {
        // A flexbeam with mass brings its own coordinates: the full assembly.
        if method == Method::Descriptor || self.retention.has_own_coordinates() {
            return Ok(None);
        }
        op.check()?;
        let bm = self.blade_matrices(op.collective(), op.coning())?;
        let omega = op.omega();
        self.retention.check_blade(&self.blade)?;
        let frame = self.root_frame(op);
        self.retention.check_tension(omega * omega * (bm.tension_root + self.retention.inertia(&frame).tension))?;
        let rows = self.retention.rows_on(bm.tension_root, omega, op.collective(), &frame);
        let structural = rows.structural.iter().flatten().any(|&x| x != 0.0);
        // Root hardware puts mass, Coriolis and centrifugal blocks on the
        // root DOFs: the full assembly (the reduction caches A without them).
        if structural
            || rows.inertia != RootInertia::default()
            || !rows.attached.is_empty()
            || (method == Method::Pseudo && !rows.constraints.is_empty())
        {
            return Ok(None);
        }
        let red = self.reduced(&bm, &rows)?;
        Ok(Some((bm, rows, red)))
    }

    /// The undamped, non-gyroscopic solve on the cached reduction in its
    /// mass-orthonormal coordinates ([`Light`]): what tracking needs of a
    /// solve, without forming, naming or normalizing the modes in `q`.
    /// `None` where [`Rotor::solve`] would not take the symmetric path on
    /// the cached reduction. Same eigenvalues and energy fractions as
    /// [`Rotor::solve`] (checked in debug builds).
    pub(crate) fn solve_light(&self, op: &Operating, method: Method) -> Result<Option<Light>> {
        let Some((bm, rows, red)) = self.on_reduction(op, method)? else { return Ok(None) };
        let omega = op.omega();
        // As in `solve_reduced`: the symmetric path when `ZᵀBZ` is zero.
        let damped = red.gyroscopic || rows.damping.iter().flatten().any(|&x| x != 0.0);
        if damped {
            let m = red.a.nrows();
            let mut b = Mat::<f64>::from_fn(m, m, |i, j| omega * red.g[(i, j)]);
            red.add_root_block(&rows.damping, &mut b);
            if (0..m).any(|j| b.col_as_slice(j).iter().any(|&x| x != 0.0)) {
                return Ok(None);
            }
        }
        if let Ok(mut c) = self.cache.lock() {
            c.symmetric += 1;
        }
        let (w2, y, energy) = red.symmetric_light(omega, &rows.stiffness)?;
        let light = Light {
            omega,
            omega_ref: self.blade.highest_retained_frequency().max(omega),
            w2,
            y,
            energy,
            reduced: red,
            bm,
        };
        if cfg!(debug_assertions) {
            light.check_against(&self.solve(op, method, true)?)?;
        }
        Ok(Some(light))
    }

    /// Builds what every solve at `op`'s `(θ₀, β_c)` on this retention
    /// shares (the blade's matrices and their reduction) before parallel
    /// solves need it, so it is built once.
    pub fn prepare(&self, op: &Operating) -> Result<()> {
        op.check()?;
        let bm = self.blade_matrices(op.collective(), op.coning())?;
        let omega = op.omega();
        let rows = self.retention.rows_on(bm.tension_root, omega, op.collective(), &self.root_frame(op));
        self.reduced(&bm, &rows).map(drop)
    }

    /// What [`Modes::energy_by_part`] needs of this solve.
    fn energy_context(&self, op: &Operating, bm: &Arc<BladeMatrices>) -> Arc<crate::analysis::energy::EnergyContext> {
        Arc::new(crate::analysis::energy::EnergyContext {
            retention: self.retention.clone(),
            blade_tension: bm.tension_root,
            omega: op.omega(),
            collective: op.collective(),
            frame: self.root_frame(op),
            bm: bm.clone(),
        })
    }

    /// Assembled system at an operating point.
    pub fn system(&self, op: &Operating, method: Method) -> Result<(Arc<BladeMatrices>, System)> {
        op.check()?;
        let bm = self.blade_matrices(op.collective(), op.coning())?;
        let omega = op.omega();
        self.retention.check_blade(&self.blade)?;
        self.retention
            .check_tension(omega * omega * (bm.tension_root + self.retention.inertia(&self.root_frame(op)).tension))?;
        let rows = self.retention.rows_on(bm.tension_root, omega, op.collective(), &self.root_frame(op));
        let sys = assemble(&bm, &rows, omega, method)?;
        Ok((bm, sys))
    }

    /// Modes at an operating point (eigenvectors included).
    pub fn modes(&self, op: &Operating, method: Method) -> Result<Modes> {
        self.solve(op, method, true)
    }

    /// Modes at an operating point; `vectors = false` skips eigenvectors
    /// (frequencies and damping only, no names).
    pub fn solve(&self, op: &Operating, method: Method, vectors: bool) -> Result<Modes> {
        if let Some(modes) = self.solve_reduced(op, method, vectors)? {
            // Debug builds (the test suite) check every solve's residual.
            if cfg!(debug_assertions) && vectors {
                let (_, sys) = self.system(op, method)?;
                check_residual(residual(&sys, &modes), &modes)?;
            }
            return Ok(modes);
        }
        self.solve_assembled(op, method, vectors)
    }

    /// [`Rotor::solve`] through the full assembly at this operating point
    /// (the path of complex stiffness and of the descriptor method; for
    /// the others, the reference the cached reduction is tested against).
    pub fn solve_assembled(&self, op: &Operating, method: Method, vectors: bool) -> Result<Modes> {
        let (bm, sys) = self.system(op, method)?;
        let structural = sys.has_structural_damping();
        let spec = match method {
            Method::Lagrange | Method::Pseudo => {
                let (a, b, c) = sys.reduced();
                // Loss factors: the complex-stiffness problem as it stands.
                // No damping, no gyroscopic coupling: the symmetric-definite
                // fast path (half the size, same answers).
                let mut spec = if structural {
                    eigen::quadratic_complex(&a, &b, &c, &sys.project(&sys.d), vectors)?
                } else if sys.is_undamped() {
                    eigen::symmetric_quadratic(&a, &c, vectors)?
                } else {
                    eigen::quadratic(&a, &b, &c, vectors)?
                };
                if vectors {
                    spec.vectors = expand(&sys.z, &spec);
                }
                spec
            }
            Method::Descriptor if structural => return Err(Error::Unsupported(
                "method=\"descriptor\" does not solve complex stiffness (a loss_factor > 0); use method=\"lagrange\""
                    .into(),
            )),
            Method::Descriptor => eigen::descriptor(&sys.a, &sys.b, &sys.c, &sys.r, vectors)?,
        };
        let omega = op.omega();
        let omega_ref = self.blade.highest_retained_frequency().max(omega);
        let mut modes = Modes::from_spectrum(self.blade.clone(), &bm, omega, spec, omega_ref, sys.warnings.clone());
        if vectors {
            modes.energy_context = Some(self.energy_context(op, &bm));
        }
        // Debug builds (the test suite) check every solve's residual.
        if cfg!(debug_assertions) && vectors {
            let r = residual(&sys, &modes);
            check_residual(r, &modes)?;
        }
        Ok(modes)
    }

    /// Modes with their accuracy checked: the largest normwise backward
    /// error `‖Zᵀ(λ²A + λB + C)q‖ / ((|λ|²‖A‖ + |λ|‖B‖ + ‖C‖)‖q‖)` over the
    /// oscillatory modes and real roots (with `C + iD` when elastomers have
    /// loss factors), on the null space of the
    /// constraints, in [`Modes::residual`]; an error above
    /// [`RESIDUAL_TOLERANCE`].
    pub fn modes_checked(&self, op: &Operating, method: Method) -> Result<Modes> {
        let (_, sys) = self.system(op, method)?;
        let mut m = self.modes(op, method)?;
        let r = residual(&sys, &m);
        check_residual(r, &m)?;
        m.residual = Some(r);
        Ok(m)
    }
}

/// The largest normwise backward error a checked solve accepts.
pub const RESIDUAL_TOLERANCE: f64 = 1e-7;

fn check_residual(r: f64, m: &Modes) -> Result<()> {
    if r <= RESIDUAL_TOLERANCE {
        Ok(())
    } else {
        Err(Error::Numerical(format!(
            "eigen-residual {r:.3e} exceeds {RESIDUAL_TOLERANCE:e} (condition estimate {:.3e}); try a smaller basis or method=\"descriptor\"",
            m.condition()
        )))
    }
}

/// Normwise backward error of the modes on the reduced system.
pub fn residual(sys: &crate::assembly::System, m: &Modes) -> f64 {
    let (a, b, c) = sys.reduced();
    let d = sys.project(&sys.d);
    let (na, nb, nc) = (a.norm_l2(), b.norm_l2(), c.norm_l2() + d.norm_l2());
    let z = &sys.z;
    let n = z.ncols();
    let mut worst = 0.0f64;
    let cols = (0..m.vectors.ncols()).map(|k| (m.eigenvalues[k], &m.vectors, &m.attached_vectors, k));
    // Static zero roots (`|λ|` below √ε of the reference frequency, reported
    // as 0 and only counted) are left out: a slow real root of a damper near
    // its lock (`−k/c`) is one, and its vector is not a null vector of `C`.
    let reals = (0..m.real_vectors.ncols())
        .filter(|&k| m.real_roots[k] != 0.0)
        .map(|k| (faer::c64::new(m.real_roots[k], 0.0), &m.real_vectors, &m.attached_real_vectors, k));
    for (lam, v, extra, k) in cols.chain(reals) {
        // p = Zᵀ q (Z has orthonormal columns and q = Z p); q includes the
        // retention's own coordinates after the blade's.
        let mut q = v.col_as_slice(k).to_vec();
        if extra.ncols() > k {
            q.extend_from_slice(extra.col_as_slice(k));
        }
        if q.len() != z.nrows() {
            return f64::INFINITY;
        }
        let p: Vec<faer::c64> = (0..n).map(|j| (0..z.nrows()).map(|i| q[i] * z[(i, j)]).sum()).collect();
        let pn = p.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
        if pn == 0.0 {
            continue;
        }
        let l2 = lam * lam;
        let mut rn = 0.0;
        for i in 0..n {
            let mut r = faer::c64::new(0.0, 0.0);
            for j in 0..n {
                r += (l2 * a[(i, j)] + lam * b[(i, j)] + faer::c64::new(c[(i, j)], d[(i, j)])) * p[j];
            }
            rn += r.norm_sqr();
        }
        let scale = (lam.norm_sqr() * na + lam.norm() * nb + nc) * pn;
        worst = worst.max(rn.sqrt() / scale);
    }
    worst
}

/// `q = Z p` for the roots a result keeps (`Im λ ≥ 0`); the conjugates'
/// columns stay zero. Real `Z` times complex `p` as two real products.
fn expand(z: &faer::Mat<f64>, spec: &eigen::Spectrum) -> faer::Mat<faer::c64> {
    let (n, m) = (z.nrows(), z.ncols());
    let k = spec.lambda.len();
    let keep: Vec<usize> = (0..k).filter(|&c| spec.lambda[c].im >= 0.0).collect();
    let re = faer::Mat::<f64>::from_fn(m, keep.len(), |i, j| spec.vectors[(i, keep[j])].re);
    let im = faer::Mat::<f64>::from_fn(m, keep.len(), |i, j| spec.vectors[(i, keep[j])].im);
    let (zr, zi) = (z * &re, z * &im);
    let mut q = faer::Mat::<faer::c64>::zeros(n, k);
    for (j, &c) in keep.iter().enumerate() {
        let (a, b) = (zr.col_as_slice(j), zi.col_as_slice(j));
        for (o, (x, y)) in q.col_as_slice_mut(c).iter_mut().zip(a.iter().zip(b)) {
            *o = faer::c64::new(*x, *y);
        }
    }
    q
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blade::{Basis, ModeCounts};

    /// Sorted natural frequencies of the general state form of the fully
    /// assembled system (`eigen::quadratic`: no reduction cache, no
    /// symmetric path).
    fn general(rotor: &Rotor, op: &Operating) -> Vec<f64> {
        let (_, sys) = rotor.system(op, Method::Lagrange).unwrap();
        let (a, b, c) = sys.reduced();
        let lam = eigen::quadratic(&a, &b, &c, false).unwrap().lambda;
        let mut f: Vec<f64> = lam.iter().filter(|l| l.im > 1e-9 * l.norm()).map(|l| l.norm()).collect();
        f.sort_by(f64::total_cmp);
        f
    }

    #[test]
    fn uncoupled_families_are_solved_apart_with_the_general_answers() {
        // An untwisted, unpitched blade cantilevered: its lag, flap and
        // torsion shapes never couple (docs/theory.md §2), so K̃ splits into
        // the three families (4, 6 and 2 shapes) and each is solved on its
        // own; on paper Case I's retention the root couples them (one set).
        // Both must give the general state form's frequencies to 1e-9.
        let blade =
            crate::paper::blade(false, ModeCounts::new(4, 6, 2)).unwrap().with_basis(Basis::enriched()).unwrap();
        let case = crate::paper::case("I", ModeCounts::new(4, 6, 2), &[("c_xi", 0.0)]).unwrap();
        for (rotor, sizes) in [
            (Rotor::new(blade.clone(), Retention::clamped()), vec![4, 6, 2]),
            (Rotor::new(blade, case.retention().clone()), vec![17]),
        ] {
            for rpm in [0.0, 150.0, 286.0, 400.0] {
                let op = Operating::rpm(rpm);
                let (_, _, red) = rotor.on_reduction(&op, Method::Lagrange).unwrap().unwrap();
                assert_eq!(red.blocks.iter().map(Vec::len).collect::<Vec<_>>(), sizes);
                let light = rotor.solve_light(&op, Method::Lagrange).unwrap().unwrap();
                let mut f: Vec<f64> = light.w2.iter().filter(|&&w| w > 0.0).map(|w| w.sqrt()).collect();
                f.sort_by(f64::total_cmp);
                let g = general(&rotor, &op);
                assert_eq!(f.len(), g.len(), "{rpm} rpm");
                for (x, y) in f.iter().zip(&g) {
                    assert!((x / y - 1.0).abs() <= 1e-9, "{rpm} rpm: {x} vs {y}");
                }
            }
        }
    }
}
