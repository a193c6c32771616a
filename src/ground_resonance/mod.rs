//! Ground resonance (docs/theory.md §7): `N ≥ 3` identical blades on a hub
//! that moves in `x` and `y`, each blade represented by its lowest rotating
//! lag modes (and the flap or torsion modes that couple with them) from the
//! blade-on-retention model at each speed, transformed to
//! multiblade coordinates (collective, cyclic, differential) so that the
//! coupled system is time-invariant, and solved in the fixed frame.
//!
//! ```
//! use rotormodes::ground_resonance::{GroundResonance, Hub};
//! use rotormodes::{paper, ModeCounts};
//! let rotor = paper::case("II", ModeCounts::default(), &[("c_xi", 0.0)])?;
//! let hub = Hub::new(2000.0, 2000.0, 1.0e6, 1.0e6, 2.0e4, 2.0e4)?;
//! let gr = GroundResonance::new(rotor, 4, hub, 1)?;
//! let modes = gr.modes(286.0)?;
//! assert_eq!(modes.modes.len(), 2 + 4);   // hub x, y; four lag modes
//! # Ok::<(), rotormodes::Error>(())
//! ```

mod blade_model;
mod coleman;
mod hub;
mod multiblade;

pub use blade_model::{BladeModel, COUPLED};
pub use coleman::{Band, Coleman, LEFT_OUT_LEVEL, REPRESENTED_LEVEL};
pub use hub::{Hub, HUB_DAMPING_RATIO, HUB_KEYS, HUB_MASS_RATIO};
pub use multiblade::{fixed_frame, GrKind, GrMode, GrModes, LAG_LIKE};

use crate::analysis::with_param;
use crate::assembly::Method;
use crate::error::{finite, Error, Result};
use crate::retention::root;
use crate::rotor::{Operating, Rotor};
/// The lag damper rate [`GroundResonance::required_lag_damping`] finds.
#[derive(Debug, Clone, PartialEq)]
pub struct LagDamping {
    /// The retention parameter varied (`c_xi`, `angular.c`, …).
    pub parameter: String,
    /// The smallest value (its own units) that keeps every mode stable with
    /// the margin over the speed range.
    pub value: f64,
    /// The equivalent rate on the lag angle `ξ` (N·m·s/rad): the change of
    /// the root damping matrix's `ξξ` entry from the parameter at 0.
    pub angular_rate: f64,
    /// The least damping ratio over the range at `value`.
    pub worst_damping_ratio: f64,
    /// Where it occurs (rpm).
    pub worst_rpm: f64,
    /// The mode that has it.
    pub worst_label: String,
    /// The required margin (damping ratio).
    pub margin: f64,
    /// The least damping ratio over the range with the parameter at 0.
    pub undamped_worst: f64,
    /// Speed evaluations spent.
    pub evaluations: usize,
}

/// N identical blades on a hub: the coupled rotor-hub (ground resonance)
/// model of docs/theory.md §7.
#[derive(Debug, Clone)]
pub struct GroundResonance {
    rotor: Rotor,
    blades: usize,
    hub: Hub,
    blade_modes: usize,
    /// The number of blade modes kept at every speed of a range (set by
    /// [`GroundResonance::over`]); `None`: as many as each speed needs.
    count: Option<usize>,
    collective_deg: f64,
    coning_deg: f64,
    method: Method,
}

/// Largest number of blades accepted.
pub const MAX_BLADES: usize = 64;

impl GroundResonance {
    /// The rotating lag modes per blade when none are given.
    pub const DEFAULT_BLADE_MODES: usize = 1;
    /// The rotor speeds of a damping search's grid when none are given.
    pub const DEFAULT_N_RPM: usize = 41;

    /// `blades` (≥ 3) copies of `rotor`'s blade on `hub`, each represented by
    /// its `blade_modes` lowest rotating lag modes and the flap or torsion
    /// modes that couple with them ([`BladeModel::modal`]). Collective and coning
    /// default to the rotor's operating point.
    pub fn new(rotor: Rotor, blades: usize, hub: Hub, blade_modes: usize) -> Result<GroundResonance> {
        if !(3..=MAX_BLADES).contains(&blades) {
            return Err(Error::invalid(
                "blades",
                blades,
                format!("between 3 and {MAX_BLADES} (with fewer than 3 the multiblade equations stay periodic)"),
            ));
        }
        if blade_modes == 0 {
            return Err(Error::invalid("blade_modes", 0, "at least 1 blade mode"));
        }
        hub.check()?;
        let op = rotor.default_operating();
        Ok(GroundResonance {
            rotor,
            blades,
            hub,
            blade_modes,
            count: None,
            collective_deg: op.collective_deg,
            coning_deg: op.coning_deg,
            method: Method::Lagrange,
        })
    }

    /// The same model at another collective and coning (degrees).
    pub fn with_operating(mut self, collective_deg: f64, coning_deg: f64) -> Result<Self> {
        Operating { rpm: 0.0, collective_deg, coning_deg }.check()?;
        self.collective_deg = collective_deg;
        self.coning_deg = coning_deg;
        Ok(self)
    }

    /// The same model with another constraint formulation for the blade solves.
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// The rotor (one blade on its retention).
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }
    /// Number of blades.
    pub fn blades(&self) -> usize {
        self.blades
    }
    /// The hub.
    pub fn hub(&self) -> Hub {
        self.hub
    }
    /// Blade modes per blade.
    pub fn blade_modes(&self) -> usize {
        self.blade_modes
    }
    /// `(collective_deg, coning_deg)`.
    pub fn operating(&self) -> (f64, f64) {
        (self.collective_deg, self.coning_deg)
    }

    fn op(&self, rpm: f64) -> Operating {
        Operating { rpm, collective_deg: self.collective_deg, coning_deg: self.coning_deg }
    }

    /// The mass one blade moves with the hub (kg): the blade's, plus the
    /// root hardware's point masses (a cuff) and any flexbeam's, as the
    /// coupled solve adds it (docs/theory.md §7).
    pub fn blade_mass(&self) -> Result<f64> {
        blade_model::moving_mass(&self.rotor, &self.op(0.0))
    }

    /// Hub masses with the blades: `(m_x + N m_b, m_y + N m_b)` (kg), `m_b`
    /// the mass each blade moves ([`GroundResonance::blade_mass`]: blade,
    /// root hardware and flexbeam), as the solve uses it.
    pub fn hub_masses(&self) -> (f64, f64) {
        let mb = self.blade_mass().unwrap_or_else(|_| self.rotor.blade().total_mass());
        let nb = self.blades as f64 * mb;
        (self.hub.m_x + nb, self.hub.m_y + nb)
    }

    /// Uncoupled hub frequencies `√(k/M)` with the blades' mass (rad/s).
    pub fn hub_frequencies(&self) -> (f64, f64) {
        let (mx, my) = self.hub_masses();
        ((self.hub.k_x / mx).sqrt(), (self.hub.k_y / my).sqrt())
    }

    /// The blade model at `rpm`: the blade's modal oscillators, its
    /// `blade_modes` lowest lag modes and the flap or torsion modes that
    /// couple with them ([`BladeModel::modal`]), as many as
    /// [`GroundResonance::over`] fixed.
    pub fn blade_model(&self, rpm: f64) -> Result<BladeModel> {
        let op = self.op(rpm);
        op.check()?;
        BladeModel::modal_with(&self.rotor, &op, self.method, self.blade_modes, self.count.unwrap_or(0))
    }

    /// The blade model at `rpm` with `count` blade modes (never fewer than
    /// its lag modes), as a Coleman diagram over a range keeps them.
    pub fn blade_model_with(&self, rpm: f64, count: usize) -> Result<BladeModel> {
        GroundResonance { count: Some(count), ..self.clone() }.blade_model(rpm)
    }

    /// The same model keeping one number of blade modes at every speed of
    /// `rpms` and between them: the most any of them keeps.
    /// A flap-lag veer exchanges the character of the two lowest modes;
    /// both are kept on both sides, so the Coleman diagram follows the
    /// branches without a kink (docs/theory.md §7, "Blade modes").
    pub fn over(&self, rpms: &[f64]) -> Result<GroundResonance> {
        use rayon::prelude::*;
        let counts: Vec<usize> = rpms
            .par_iter()
            .map(|&r| {
                let op = self.op(r);
                op.check()?;
                Ok(BladeModel::count_for(&self.rotor, &op, self.method, self.blade_modes)?.0)
            })
            .collect::<Result<_>>()?;
        let most = counts.into_iter().max().unwrap_or(0).max(self.count.unwrap_or(0));
        Ok(GroundResonance { count: Some(most), ..self.clone() })
    }

    /// The number of blade modes [`GroundResonance::over`] fixed, if any.
    pub fn fixed_count(&self) -> Option<usize> {
        self.count
    }

    /// Fixed-frame modes at `rpm`.
    pub fn modes(&self, rpm: f64) -> Result<GrModes> {
        let model = self.blade_model(rpm)?;
        fixed_frame(&model, &self.hub, self.blades, rpm)
    }

    /// The least damping ratio over `[lo, hi]` rpm: on `n_rpm` speeds, each
    /// local minimum refined by golden-section search. Returns `(ζ, rpm,
    /// label, evaluations)`.
    pub fn least_damping(&self, lo: f64, hi: f64, n_rpm: usize) -> Result<(f64, f64, String, usize)> {
        let gr = if self.count.is_some() { self.clone() } else { self.over(&grid(lo, hi, n_rpm))? };
        least_damping_of(&|r| gr.modes(r), lo, hi, n_rpm)
    }

    /// The smallest value of the retention parameter `parameter` (a lag
    /// damper rate: `c_xi` by default, or any damping parameter by name,
    /// e.g. `angular.c`) for which every fixed-frame mode keeps a damping
    /// ratio of at least `margin` over `[lo, hi]` rpm (`n_rpm` speeds, local
    /// minima refined). Root finding on the least damping ratio: bracketed
    /// from the rotor's value by halving or by secant steps upwards (at
    /// least doubling), then the Illinois method to a relative 1e-6
    /// (docs/theory.md §7, "Required lag damping").
    pub fn required_lag_damping(
        &self,
        lo: f64,
        hi: f64,
        margin: f64,
        parameter: &str,
        n_rpm: usize,
    ) -> Result<LagDamping> {
        finite("rpm.lo", lo)?;
        finite("rpm.hi", hi)?;
        if !(lo >= 0.0) {
            return Err(Error::invalid("rpm.lo", lo, "a rotor speed >= 0"));
        }
        if !(hi >= lo) {
            return Err(Error::invalid("rpm.hi", hi, format!("a rotor speed >= rpm.lo = {lo}")));
        }
        if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
            return Err(Error::invalid("margin", margin, "a damping ratio in [0, 1)"));
        }
        if n_rpm == 0 {
            return Err(Error::invalid("n_rpm", 0, "at least 1 speed"));
        }
        let ret = self.rotor.retention();
        let current = ret.param(parameter)?;
        // One set of blade modes for every damper rate: the rotor's own.
        let fixed = if self.count.is_some() { self.clone() } else { self.over(&grid(lo, hi, n_rpm))? };
        let at = |c: f64| -> Result<GroundResonance> {
            let (r, _) = with_param(&self.rotor, &self.op(0.0), parameter, c)?;
            Ok(GroundResonance { rotor: r, ..fixed.clone() })
        };
        let mut evaluations = 0usize;
        let tol = 1e-9;
        let mut worst = |c: f64| -> Result<(f64, f64, String)> {
            let g = at(c)?;
            let (z, r, l, k) = g.least_damping(lo, hi, n_rpm)?;
            evaluations += k;
            Ok((z, r, l))
        };
        // h(c) = ζ_min(c) − margin (+ tolerance): the rate passes where h > 0.
        let h = |w: &(f64, f64, String)| w.0 - margin + tol;
        let zero = worst(0.0)?;
        let undamped_worst = zero.0;
        let (value, best) = if h(&zero) > 0.0 {
            (0.0, zero)
        } else {
            // Bracket: from the rotor's own value, doubling up or halving down.
            let mut probe = if current > 0.0 && current.is_finite() { current } else { 1.0 };
            let mut w = worst(probe)?;
            let (fail, pass);
            if h(&w) > 0.0 {
                let mut f = (0.0, h(&zero));
                let mut p = (probe, h(&w), w);
                for _ in 0..60 {
                    let x = 0.5 * p.0;
                    let wx = worst(x)?;
                    if h(&wx) > 0.0 {
                        p = (x, h(&wx), wx);
                    } else {
                        f = (x, h(&wx));
                        break;
                    }
                }
                (fail, pass) = (f, p);
            } else {
                let mut f = (probe, h(&w));
                let mut last = (0.0, h(&zero));
                let mut found = None;
                for _ in 0..80 {
                    // The secant through the last two failing values, half
                    // as far again beyond its root (the damping ratio grows
                    // about linearly with a small rate), between doubling
                    // and a thousandfold step: few solves to a bracket.
                    let slope = (f.1 - last.1) / (f.0 - last.0);
                    let guess = if slope > 0.0 { f.0 - 1.5 * f.1 / slope } else { 2.0 * probe };
                    last = f;
                    probe = guess.clamp(2.0 * probe, 1000.0 * probe);
                    w = worst(probe)?;
                    if h(&w) > 0.0 {
                        found = Some((probe, h(&w), w.clone()));
                        break;
                    }
                    f = (probe, h(&w));
                }
                pass = found.ok_or_else(|| {
                    Error::Unsupported(format!(
                        "no value of `{parameter}` up to {probe:.3e} gives every mode a damping ratio of at \
                         least {margin} over {lo}-{hi} rpm (least {:.4}: {} at {:.2} rpm); the hub's own \
                         damping may limit it",
                        w.0, w.2, w.1
                    ))
                })?;
                fail = f;
            }
            let (xp, fp, wp) = pass;
            let found = crate::roots::illinois(
                |c| {
                    let w = worst(c)?;
                    Ok(Some((h(&w), w)))
                },
                fail,
                (xp, fp),
                |a, b| (b - a).abs() <= 1e-6 * a.abs().max(b.abs()) || (b - a).abs() <= 1e-300,
                |_, _, _| false,
                200,
            )?;
            match found {
                Some(r) => (r.pos, r.pos_value.unwrap_or(wp)),
                None => (xp, wp),
            }
        };
        let rate = |c: f64| -> Result<f64> {
            let (r, _) = with_param(&self.rotor, &self.op(0.0), parameter, c)?;
            Ok(r.retention().rows(0.0).damping[root::XI][root::XI])
        };
        let angular_rate = rate(value)? - rate(0.0)?;
        Ok(LagDamping {
            parameter: parameter.to_string(),
            value,
            angular_rate,
            worst_damping_ratio: best.0,
            worst_rpm: best.1,
            worst_label: best.2,
            margin,
            undamped_worst,
            evaluations,
        })
    }
}

/// Checks a speed grid: finite, `≥ 0`, strictly increasing, non-empty.
fn check_rpms(rpms: &[f64]) -> Result<()> {
    if rpms.is_empty() {
        return Err(Error::LengthMismatch { field: "rpm".into(), got: 0, expected: 1 });
    }
    for (i, &r) in rpms.iter().enumerate() {
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(format!("rpm[{i}]"), r, "a finite rotor speed >= 0"));
        }
        if i > 0 && !(r > rpms[i - 1]) {
            return Err(Error::invalid(
                format!("rpm[{i}]"),
                r,
                format!("greater than rpm[{}] = {}", i - 1, rpms[i - 1]),
            ));
        }
    }
    Ok(())
}

/// The `n_rpm` speeds of a search over `[lo, hi]` (one where `hi = lo`).
fn grid(lo: f64, hi: f64, n_rpm: usize) -> Vec<f64> {
    let n = if hi > lo { n_rpm.max(2) } else { 1 };
    (0..n).map(|i| if n == 1 { lo } else { lo + (hi - lo) * i as f64 / (n - 1) as f64 }).collect()
}

fn least_damping_of(
    solve: &(dyn Fn(f64) -> Result<GrModes> + Sync),
    lo: f64,
    hi: f64,
    n_rpm: usize,
) -> Result<(f64, f64, String, usize)> {
    use rayon::prelude::*;
    use std::sync::atomic::{AtomicUsize, Ordering};
    let grid = grid(lo, hi, n_rpm);
    let n = grid.len();
    let evals = AtomicUsize::new(0);
    let at = |r: f64| -> Result<(f64, String)> {
        evals.fetch_add(1, Ordering::Relaxed);
        let s = solve(r)?;
        Ok(s.least_damped().map(|(z, m)| (z, m.label.clone())).unwrap_or((f64::INFINITY, String::new())))
    };
    // The grid's speeds are independent solves: in parallel.
    let vals: Vec<(f64, String)> = grid.par_iter().map(|&r| at(r)).collect::<Result<_>>()?;
    let mut best = (f64::INFINITY, lo, String::new());
    for i in 0..n {
        if vals[i].0 < best.0 {
            best = (vals[i].0, grid[i], vals[i].1.clone());
        }
    }
    let neg = |r: f64| -> Result<f64> { at(r).map(|x| -x.0) };
    for i in 0..n {
        let left = if i > 0 { vals[i - 1].0 } else { f64::INFINITY };
        let right = if i + 1 < n { vals[i + 1].0 } else { f64::INFINITY };
        // A genuine dip (not round-off on neutral modes) is refined.
        if n > 1 && left.min(right) - vals[i].0 > 1e-12 {
            let (a, b) = (grid[i.saturating_sub(1)], grid[(i + 1).min(n - 1)]);
            let (r, v) = crate::roots::brent_max(&neg, a, b, grid[i], -vals[i].0)?;
            if -v < best.0 {
                let (z, l) = at(r)?;
                best = (z, r, l);
            }
        }
    }
    Ok((best.0, best.1, best.2, evals.load(Ordering::Relaxed)))
}
