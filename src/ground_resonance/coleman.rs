//! Coleman diagrams: fixed-frame modes tracked over rotor speed, and the
//! unstable bands.

use super::multiblade::{GrMode, GrModes};
use super::{check_rpms, GrKind, GroundResonance};
use crate::analysis::tracking::{follow, Station};
use crate::error::Result;
use crate::roots::{bisect, brent_max};

/// A rotor speed band where some mode is unstable.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Lower edge (rpm); the first speed of the range when `open_lo`.
    pub lo: f64,
    /// Upper edge (rpm); the last speed of the range when `open_hi`.
    pub hi: f64,
    /// The band starts at or below the range's first speed.
    pub open_lo: bool,
    /// The band reaches the range's last speed.
    pub open_hi: bool,
    /// The speed of the largest growth rate found in the band (rpm).
    pub worst_rpm: f64,
    /// That growth rate `Re λ` (1/s).
    pub max_real_part: f64,
    /// Labels of the unstable modes at `worst_rpm`.
    pub modes: Vec<String>,
}

/// A Coleman diagram: fixed-frame modes tracked over rotor speed, with the
/// unstable bands.
#[derive(Debug, Clone)]
pub struct Coleman {
    /// Rotor speeds (rpm), increasing.
    pub rpm: Vec<f64>,
    /// Each curve's label (its mode's label at the reference speed).
    pub labels: Vec<String>,
    /// Each curve's kind at the reference speed.
    pub kinds: Vec<GrKind>,
    /// Each curve's blade mode (1-based; 0 for the hub).
    pub blade_mode: Vec<usize>,
    /// Multiblade harmonic of each curve.
    pub harmonic: Vec<usize>,
    /// `Im λ` (rad/s), `[rpm][curve]`; NaN where a curve has no root.
    pub frequency: Vec<Vec<f64>>,
    /// Damping ratio, `[rpm][curve]`.
    pub damping_ratio: Vec<Vec<f64>>,
    /// `Re λ` (1/s), `[rpm][curve]`.
    pub real_part: Vec<Vec<f64>>,
    /// The label of each curve's mode at each speed (by its energy there).
    pub label_at: Vec<Vec<String>>,
    /// The rotating-frame damped frequency `Im λ` of each blade mode
    /// (rad/s), `[rpm][blade mode]`.
    pub rotating: Vec<Vec<f64>>,
    /// The blade modes' names at the reference speed.
    pub blade_names: Vec<String>,
    /// Uncoupled hub frequencies `√(k/M)` in `x` and `y` with the blades'
    /// mass in `M` (rad/s).
    pub hub_frequencies: (f64, f64),
    /// Unstable speed bands, in order.
    pub bands: Vec<Band>,
    /// Index of the reference speed (curves chosen and named there).
    pub reference: usize,
    /// Number of blades.
    pub blades: usize,
    /// What each blade mode's real shape leaves out of its complex mode
    /// ([`crate::ground_resonance::BladeModel::imag_fraction`]),
    /// `[rpm][blade mode]`.
    pub left_out: Vec<Vec<f64>>,
    /// Of the in-plane first moment the blade's modes below 3/rev carry, the
    /// fraction the kept blade modes carry
    /// ([`crate::ground_resonance::BladeModel::represented`]), per speed.
    pub represented: Vec<f64>,
    /// Notes: blade modes whose real shape leaves out more than
    /// [`LEFT_OUT_LEVEL`] somewhere on the range (near a flap-lag veer), and
    /// speeds where the kept modes represent less than
    /// [`REPRESENTED_LEVEL`] of the blade's coupling.
    pub warnings: Vec<String>,
}

/// The fraction of the in-plane first moment of the blade's modes below
/// 3/rev the kept blade modes must carry before the Coleman diagram warns
/// (`blade_modes` should then be raised; docs/theory.md §7, "Blade modes").
pub const REPRESENTED_LEVEL: f64 = 0.9;

/// The fraction of a blade mode's complex shape its real shape may leave
/// out before the Coleman diagram warns: the multiblade model represents the
/// blade by real shapes (docs/theory.md §7, "Blade modes").
pub const LEFT_OUT_LEVEL: f64 = 0.01;

impl Coleman {
    /// The rotor speeds Ω (rad/s).
    pub fn omega(&self) -> Vec<f64> {
        self.rpm.iter().map(|r| r * std::f64::consts::PI / 30.0).collect()
    }

    /// The fixed-frame images of the rotating-frame lag frequencies ω
    /// ([`Coleman::rotating`]): `|ω − Ω|` (regressing) and `ω + Ω`
    /// (progressing), `[rpm][blade mode]` (rad/s; docs/theory.md §7,
    /// "Fixed-frame modes and their names").
    pub fn images(&self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let omega = self.omega();
        let image = |sign: f64| -> Vec<Vec<f64>> {
            self.rotating
                .iter()
                .zip(&omega)
                .map(|(row, om)| row.iter().map(|w| if sign < 0.0 { (w - om).abs() } else { w + om }).collect())
                .collect()
        };
        (image(-1.0), image(1.0))
    }
}

impl GroundResonance {
    /// A Coleman diagram over `rpms` (strictly increasing, ≥ 0): every
    /// fixed-frame mode tracked, named at the reference speed (the speed with
    /// the fewest real roots, the highest of those), and the unstable bands
    /// with their edges refined.
    pub fn coleman(&self, rpms: &[f64]) -> Result<Coleman> {
        check_rpms(rpms)?;
        // One set of blade modes over the range: the curves stay the same
        // curves (docs/theory.md §7, "Blade modes").
        if self.fixed_count().is_none() {
            return self.over(rpms)?.coleman(rpms);
        }
        use rayon::prelude::*;
        // The speeds are independent solves: in parallel.
        let steps: Vec<GrModes> = rpms.par_iter().map(|&r| self.modes(r)).collect::<Result<_>>()?;
        let n_real = |s: &GrModes| s.modes.iter().filter(|m| m.eigenvalue.im == 0.0).count();
        let reference = (0..steps.len()).rev().min_by_key(|&i| n_real(&steps[i])).unwrap_or(0);
        let curves: Vec<&GrMode> = steps[reference].modes.iter().collect();
        // Each curve's group and the position of its name there (at another
        // speed the group's names are the same).
        let ctx: Vec<(usize, Option<usize>)> = curves
            .iter()
            .map(|m| {
                (
                    m.group,
                    steps[reference].groups.get(m.group).and_then(|g| g.names.iter().position(|n| n.3 == m.label)),
                )
            })
            .collect();
        let (pick, _) = follow(&steps, reference, &|x: &[f64]| self.modes(x[0]), &ctx)?;
        let nb = steps[reference].blade.len();
        let mut c = Coleman {
            rpm: rpms.to_vec(),
            labels: curves.iter().map(|m| m.label.clone()).collect(),
            kinds: curves.iter().map(|m| m.kind).collect(),
            blade_mode: curves.iter().map(|m| m.blade_mode).collect(),
            harmonic: curves.iter().map(|m| m.harmonic).collect(),
            frequency: vec![],
            damping_ratio: vec![],
            real_part: vec![],
            label_at: vec![],
            rotating: vec![],
            blade_names: steps[reference].blade.names.clone(),
            hub_frequencies: self.hub_frequencies(),
            bands: vec![],
            reference,
            blades: self.blades,
            left_out: vec![],
            represented: steps.iter().map(|s| s.blade.represented).collect(),
            warnings: vec![],
        };
        for (s, p) in steps.iter().zip(&pick) {
            let get = |f: &dyn Fn(&GrMode) -> f64| -> Vec<f64> {
                p.iter().map(|k| k.map_or(f64::NAN, |k| f(&s.modes[k]))).collect()
            };
            c.frequency.push(get(&|m| m.frequency()));
            c.damping_ratio.push(get(&|m| m.damping_ratio()));
            c.real_part.push(get(&|m| m.real_part()));
            c.label_at.push(p.iter().map(|k| k.map_or_else(String::new, |k| s.modes[k].label.clone())).collect());
            c.rotating.push((0..nb).map(|j| s.blade.roots.get(j).map_or(f64::NAN, |r| r.0.im)).collect());
        }
        c.left_out = steps.iter().map(|s| s.blade.imag_fraction.clone()).collect();
        for j in 0..nb {
            let worst = (0..steps.len())
                .filter_map(|i| c.left_out[i].get(j).map(|&f| (f, rpms[i])))
                .max_by(|a, b| a.0.total_cmp(&b.0));
            if let Some((f, r)) = worst.filter(|w| w.0 > LEFT_OUT_LEVEL) {
                c.warnings.push(format!(
                    "blade mode {} ({}): its real shape leaves out {f:.3} of the complex mode at {r:.1} rpm \
                     (more than {LEFT_OUT_LEVEL}; a flap-lag veer): the coupled modes near there are approximate",
                    j + 1,
                    c.blade_names.get(j).map_or("", String::as_str),
                ));
            }
        }
        let least = (0..steps.len()).min_by(|&a, &b| c.represented[a].total_cmp(&c.represented[b]));
        if let Some(i) = least.filter(|&i| c.represented[i] < REPRESENTED_LEVEL) {
            c.warnings.push(format!(
                "the {} blade mode(s) kept carry {:.3} of the in-plane first moment of the blade's modes below \
                 3/rev at {:.1} rpm (less than {REPRESENTED_LEVEL}): raise blade_modes",
                nb, c.represented[i], rpms[i],
            ));
        }
        c.bands = self.bands(rpms, &steps)?;
        Ok(c)
    }

    /// Unstable bands from the solves on a grid, edges refined by bisection
    /// and narrow bands between grid points found by maximizing the growth
    /// rate around every local maximum.
    fn bands(&self, rpms: &[f64], steps: &[GrModes]) -> Result<Vec<Band>> {
        let g = |s: &GrModes| s.max_real_part() - s.tolerance;
        let eval = |r: f64| -> Result<f64> { self.modes(r).map(|s| g(&s)) };
        let gs: Vec<f64> = steps.iter().map(g).collect();
        let raw: Vec<f64> = steps.iter().map(|s| s.max_real_part()).collect();
        let n = rpms.len();
        // Candidate unstable points: grid points, or refined maxima.
        let mut peaks: Vec<(f64, f64)> = vec![]; // (rpm, g)
        for i in 0..n {
            let left = if i > 0 { raw[i - 1] } else { f64::NEG_INFINITY };
            let right = if i + 1 < n { raw[i + 1] } else { f64::NEG_INFINITY };
            // A genuine peak of the growth rate (not round-off on neutral
            // modes) is refined.
            let rise = raw[i] - left.max(right);
            if gs[i] > 0.0 {
                peaks.push((rpms[i], gs[i]));
            } else if n > 1 && rise > steps[i].tolerance {
                let lo = rpms[i.saturating_sub(1)];
                let hi = rpms[(i + 1).min(n - 1)];
                let (r, v) = brent_max(&eval, lo, hi, rpms[i], gs[i])?;
                if v > 0.0 {
                    peaks.push((r, v));
                }
            }
        }
        peaks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut bands: Vec<Band> = vec![];
        let (first, last) = (rpms[0], rpms[n - 1]);
        for (r, v) in peaks {
            if let Some(b) = bands.last_mut() {
                if r <= b.hi {
                    if v > b.max_real_part {
                        b.max_real_part = v;
                        b.worst_rpm = r;
                    }
                    continue;
                }
            }
            // Edges: the nearest stable grid points on each side, then bisection.
            let below = (0..n).rev().find(|&i| rpms[i] < r && gs[i] <= 0.0);
            let above = (0..n).find(|&i| rpms[i] > r && gs[i] <= 0.0);
            // Edge between a stable speed `s` and an unstable one `u`, by
            // bisection (the growth rate rises from 0 like a square root at
            // the edge of an undamped band: no interpolation helps).
            let edge = |s: usize, u: f64| -> Result<f64> {
                bisect(
                    |m| Ok(eval(m)? > 0.0),
                    rpms[s],
                    u,
                    |a, b| (b - a).abs() <= 1e-10 * a.abs().max(b.abs()).max(1.0),
                )
            };
            let (lo, open_lo) = match below {
                Some(i) => (edge(i, r)?, false),
                None => (first, true),
            };
            let (hi, open_hi) = match above {
                Some(i) => (edge(i, r)?, false),
                None => (last, true),
            };
            // The worst grid point inside, if larger.
            let (mut wr, mut wv) = (r, v);
            for i in 0..n {
                if rpms[i] >= lo && rpms[i] <= hi && gs[i] > wv {
                    (wr, wv) = (rpms[i], gs[i]);
                }
            }
            bands.push(Band { lo, hi, open_lo, open_hi, worst_rpm: wr, max_real_part: wv, modes: vec![] });
        }
        for b in &mut bands {
            let s = self.modes(b.worst_rpm)?;
            b.max_real_part = s.max_real_part();
            b.modes = s.modes.iter().filter(|m| m.real_part() > s.tolerance).map(|m| m.label.clone()).collect();
        }
        Ok(bands)
    }
}

/// A Coleman diagram's speed: a curve follows the modes' character and,
/// where two modes share it (a coalescence), their shapes. Costs
/// `(1 − MAC) + (1 − share of the curve's name)` plus 1e-3 of the relative eigenvalue
/// distance (5 to leave the curve's group, 10 to be lost); ambiguous (the
/// step halved, up to six times) where some followed curve's MAC with its
/// previous mode falls below 0.8. The context: each curve's group and its
/// name's position among the group's names.
impl Station for GrModes {
    type Context = Vec<(usize, Option<usize>)>;
    type Link = ();
    const MAX_DEPTH: usize = 6;
    const FOLLOWS_LOST: bool = true;

    fn at(&self) -> &[f64] {
        std::slice::from_ref(&self.rpm)
    }

    fn len(&self) -> usize {
        self.modes.len()
    }

    fn costs(&self, chains: &[(usize, Option<usize>)], to: &GrModes, ctx: &Self::Context) -> (Vec<f64>, usize, ()) {
        let nm = to.modes.len();
        let width = nm.max(chains.len());
        let mut cost = Vec::with_capacity(chains.len() * width);
        for &(c, pick) in chains {
            let (group, name_idx) = ctx[c];
            cost.extend((0..width).map(|j| {
                if j >= nm {
                    return 10.0;
                }
                let m = &to.modes[j];
                if m.group != group {
                    return 5.0;
                }
                let share = name_idx.map_or(0.0, |k| m.shares[k]);
                let (mac, dist) = match pick {
                    Some(p) => {
                        let prev = &self.modes[p];
                        let mac = crate::analysis::mac(&prev.vector, &m.vector, &to.groups[m.group].m);
                        let (a, b) = (prev.eigenvalue, m.eigenvalue);
                        (mac, (a - b).norm() / a.norm().max(b.norm()).max(1e-300))
                    }
                    None => (0.0, 0.0),
                };
                (1.0 - mac) + (1.0 - share) + 1e-3 * dist
            }));
        }
        (cost, width, ())
    }

    fn ambiguous(
        &self,
        chains: &[(usize, Option<usize>)],
        to: &GrModes,
        assigned: &[usize],
        _: &(),
        _: &Self::Context,
    ) -> bool {
        let worst = chains.iter().zip(assigned).fold(1.0f64, |worst, (&(_, pick), &j)| match (pick, to.modes.get(j)) {
            (Some(p), Some(m)) if self.modes[p].group == m.group => {
                worst.min(crate::analysis::mac(&self.modes[p].vector, &m.vector, &to.groups[m.group].m))
            }
            _ => worst,
        });
        worst < 0.8
    }
}
