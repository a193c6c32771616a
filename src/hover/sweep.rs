//! Hover modes over collective or rotor speed, followed from point to point
//! by the mass-weighted MAC (docs/theory.md §9, "Stability over collective").

use faer::c64;

use super::{Context, Equilibrium, HoverPoint};
use crate::aero::Aerodynamics;
use crate::analysis::{assign, mac};
use crate::error::{Error, Result};
use crate::rotor::Rotor;

/// What a sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Swept {
    /// Collective `θ₀` (degrees).
    Collective,
    /// Rotor speed (rpm).
    Rpm,
}

/// Hover modes over a path of points, each curve one mode followed by its
/// shape.
#[derive(Debug, Clone)]
pub struct HoverSweep {
    /// What varies.
    pub swept: Swept,
    /// Its values (degrees or rpm), in order.
    pub values: Vec<f64>,
    /// The points solved.
    pub points: Vec<HoverPoint>,
    /// `λ` of each curve at each point (`[point][curve]`; `None` where the
    /// curve is lost: overdamped, or no match).
    pub eigenvalues: Vec<Vec<Option<c64>>>,
    /// Each curve's name at the first point.
    pub kinds: Vec<String>,
    /// Each curve's name at each point (`[point][curve]`).
    pub kinds_at: Vec<Vec<String>>,
    /// The steady state at each point.
    pub equilibria: Vec<Equilibrium>,
    /// Whether every mode (not just the curves) is stable at each point.
    pub stable: Vec<bool>,
    /// Notes (curves lost, names changing).
    pub warnings: Vec<String>,
}

/// The MAC a curve's mode must keep with its next point's to be followed.
pub const FOLLOW_MAC: f64 = 0.3;

impl HoverSweep {
    /// Natural frequencies `|λ|` (rad/s), `[point][curve]` (NaN where lost).
    pub fn frequency(&self) -> Vec<Vec<f64>> {
        self.map(|l| l.norm())
    }
    /// Damping ratios `−Re λ/|λ|`, `[point][curve]` (NaN where lost).
    pub fn damping_ratio(&self) -> Vec<Vec<f64>> {
        self.map(|l| -l.re / l.norm())
    }
    fn map(&self, f: impl Fn(c64) -> f64) -> Vec<Vec<f64>> {
        self.eigenvalues.iter().map(|r| r.iter().map(|l| l.map_or(f64::NAN, &f)).collect()).collect()
    }

    /// The values where curve `k`'s damping ratio crosses zero, by linear
    /// interpolation between points (the stability boundary).
    pub fn crossings(&self, k: usize) -> Vec<f64> {
        let z = self.damping_ratio();
        let mut out = vec![];
        for i in 1..self.values.len() {
            let (a, b) = (z[i - 1][k], z[i][k]);
            if a.is_finite() && b.is_finite() && (a > 0.0) != (b > 0.0) {
                let (x0, x1) = (self.values[i - 1], self.values[i]);
                out.push(x0 + (x1 - x0) * a / (a - b));
            }
        }
        out
    }
}

impl Rotor {
    /// Hover modes over `values` of the collective (degrees, `Swept::Collective`,
    /// at `base.rpm`) or the rotor speed (rpm, `Swept::Rpm`, at
    /// `base.collective_deg`): each point's Newton starts from its
    /// neighbour's equilibrium, and the lowest `n_modes` modes of the first
    /// point are followed by MAC (Hungarian assignment on `1 − MAC`).
    pub fn hover_sweep(
        &self,
        swept: Swept,
        values: &[f64],
        base: &HoverPoint,
        aero: &Aerodynamics,
        n_modes: usize,
    ) -> Result<HoverSweep> {
        if values.is_empty() {
            return Err(Error::invalid("values", "[]", "at least one point"));
        }
        let ctx = Context::new(self, aero)?;
        let points: Vec<HoverPoint> = values
            .iter()
            .map(|&v| match swept {
                Swept::Collective => HoverPoint { collective_deg: v, ..*base },
                Swept::Rpm => HoverPoint { rpm: v, ..*base },
            })
            .collect();
        let mut solved = Vec::with_capacity(points.len());
        let mut prev: Option<Equilibrium> = None;
        for p in &points {
            let h = self.hover_in(&ctx, p, prev.as_ref())?;
            prev = Some(h.equilibrium.clone());
            solved.push(h);
        }
        let mass = self.blade_matrices(0.0, base.precone_deg.to_radians())?.a.clone();
        let first = &solved[0].modes;
        let n = n_modes.min(first.len());
        let kinds: Vec<String> = first.labels().into_iter().take(n).collect();
        let mut vecs: Vec<Option<Vec<c64>>> = (0..n).map(|k| Some(first.vectors.col_as_slice(k).to_vec())).collect();
        let mut eigenvalues = vec![(0..n).map(|k| Some(first.eigenvalues[k])).collect::<Vec<_>>()];
        let mut kinds_at = vec![kinds.clone()];
        let mut warnings = vec![];
        for (i, h) in solved.iter().enumerate().skip(1) {
            let m = &h.modes;
            let labels = m.labels();
            let live: Vec<usize> = (0..n).filter(|&k| vecs[k].is_some()).collect();
            let mut row = vec![None; n];
            let mut names = vec![String::new(); n];
            if !live.is_empty() && m.len() >= live.len() {
                let prev_l: Vec<c64> = live.iter().map(|&k| eigenvalues[i - 1][k].unwrap_or_default()).collect();
                let cost: Vec<Vec<f64>> = live
                    .iter()
                    .zip(&prev_l)
                    .map(|(&k, l0)| {
                        let v = vecs[k].as_deref().unwrap_or(&[]);
                        (0..m.len())
                            .map(|c| {
                                let d = (m.eigenvalues[c] - l0).norm() / l0.norm().max(f64::MIN_POSITIVE);
                                1.0 - mac(v, m.vectors.col_as_slice(c), &mass) + 1e-3 * d
                            })
                            .collect()
                    })
                    .collect();
                let pick = assign(&cost);
                for (r, &k) in live.iter().enumerate() {
                    let c = pick[r];
                    let v = vecs[k].as_deref().unwrap_or(&[]);
                    if mac(v, m.vectors.col_as_slice(c), &mass) >= FOLLOW_MAC {
                        row[k] = Some(m.eigenvalues[c]);
                        names[k] = labels[c].clone();
                        vecs[k] = Some(m.vectors.col_as_slice(c).to_vec());
                    } else {
                        warnings.push(format!("curve {} ({}) lost at {}", k + 1, kinds[k], values[i]));
                        vecs[k] = None;
                    }
                }
            } else {
                for &k in &live {
                    warnings.push(format!("curve {} ({}) lost at {}", k + 1, kinds[k], values[i]));
                    vecs[k] = None;
                }
            }
            eigenvalues.push(row);
            kinds_at.push(names);
        }
        let stable = solved.iter().map(|h| h.modes.is_stable()).collect();
        Ok(HoverSweep {
            swept,
            values: values.to_vec(),
            points,
            eigenvalues,
            kinds,
            kinds_at,
            equilibria: solved.into_iter().map(|h| h.equilibrium).collect(),
            stable,
            warnings,
        })
    }
}
