//! Load paths: how parallel tension paths share the root tension, and the
//! derivative of the rows through the shares (docs/theory.md §3, "Load
//! paths"; §8).

use super::names::matches_name;
use super::{limits, Load, Retention, RootRows, Wrt};
use crate::error::{Error, Result};

impl Retention {
    /// The tension each part receives from a root tension `t0` (N): parallel
    /// tension paths (flexstraps, flexbeams; [`Element::axial_stiffness`](super::Element::axial_stiffness)
    /// `k_i = EA_i/ℓ_i`) share it as `t0 k_i / Σk_j`; if some are rigid
    /// (`ea = inf`) those share it equally and the others carry none (the
    /// limit of the rule); every other part gets `t0` (docs/theory.md §3,
    /// "Load paths").
    pub fn tension_shares(&self, t0: f64) -> Vec<f64> {
        let k: Vec<Option<f64>> = self.parts.iter().map(|p| p.kind.element().axial_stiffness()).collect();
        let rigid = k.iter().flatten().filter(|x| x.is_infinite()).count();
        let total: f64 = k.iter().flatten().sum();
        k.iter()
            .map(|k| match *k {
                None => t0,
                Some(x) if rigid > 0 => {
                    if x.is_infinite() {
                        t0 / rigid as f64
                    } else {
                        0.0
                    }
                }
                Some(x) => t0 * x / total,
            })
            .collect()
    }
}

/// The derivative of [`Retention::rows`] at a root tension `t0`: the 5×5
/// blocks and the derivative of every constraint row (aligned with
/// [`RootRows::constraints`], zero rows where a row does not move).
#[derive(Debug, Clone, PartialEq)]
pub struct DRows {
    /// `∂` of the stiffness, damping and structural blocks; its
    /// `constraints` are the constraint rows' derivatives.
    pub rows: RootRows,
    /// Why the derivative is undefined (the rate of a rigid element), if it is.
    pub undefined: Option<String>,
}

impl Retention {
    /// The derivative of [`Retention::rows_on`] at `load` (its `t0` the
    /// whole root tension, N, hardware included) with respect to a named
    /// parameter (every part it addresses, as [`Retention::with_params`]
    /// sets them all), or to `t0` itself (`name = None`): each part at its
    /// share of the tension ("Load paths", docs/theory.md §3), a hardware
    /// mass's centrifugal force through the tension it adds, and a tension
    /// path's `ea` through the shares it moves (a central difference of the
    /// shares, which are algebraic in `ea`). An unknown name is an error.
    pub fn d_rows(&self, load: &Load, name: Option<&str>) -> Result<DRows> {
        let out;
        let mut undefined = None;
        let mut hit = name.is_none();
        let frac = self.tension_shares(1.0);
        // ∂/∂t0 of every part at its share (the tension a hardware mass adds).
        let tension_rate = |out: &mut Option<RootRows>| -> Result<RootRows> {
            if let Some(r) = out {
                return Ok(r.clone());
            }
            let r = self.d_parts(load, &frac, None)?.0;
            *out = Some(r.clone());
            Ok(r)
        };
        let mut cached = None;
        match name {
            None => {
                out = tension_rate(&mut cached)?;
            }
            Some(name) => {
                let (d, why, found) =
                    self.d_parts(load, &frac, Some(name)).map(|(d, w)| (d, w, true)).or_else(|e| {
                        if matches!(e, Error::UnknownName { .. }) {
                            Ok((RootRows::new(), None, false))
                        } else {
                            Err(e)
                        }
                    })?;
                hit |= found;
                undefined = why;
                let mut d = d;
                // Hardware tension: its rate acts through every part's tension rate.
                let dt = d.inertia.tension;
                if dt != 0.0 {
                    let w2 = load.omega * load.omega;
                    let r = tension_rate(&mut cached)?;
                    d.add_scaled(&r, w2 * dt);
                }
                // The shares t0 k_i/Σk move with the paths' axial stiffness
                // k_i = EA_i/ℓ_i (its `ea`, a strap's length, a beam's span).
                let ks: Vec<Option<f64>> = self.parts.iter().map(|p| p.kind.element().axial_stiffness()).collect();
                let all_finite = ks.iter().flatten().all(|k| k.is_finite());
                let sum: f64 = ks.iter().flatten().sum();
                for (i, p) in self.parts.iter().enumerate() {
                    let Some(k) = ks[i] else { continue };
                    for (n, v) in p.kind.element().params() {
                        if !matches_name(p, n, name) {
                            continue;
                        }
                        if n == "ea" && !k.is_finite() {
                            undefined
                                .get_or_insert(format!("{}.ea = inf: the rate of an infinite axial rigidity", p.name));
                            continue;
                        }
                        // With a rigid path the finite ones carry nothing, whatever their k.
                        if !all_finite {
                            continue;
                        }
                        let h = 1e-6 * v.abs().max(1e-6);
                        let k_at = |x: f64| {
                            let mut e = p.kind.clone();
                            e.element_mut().set(n, x);
                            e.element().axial_stiffness().unwrap_or(k)
                        };
                        let dk = (k_at(v + h) - k_at(v - h)) / (2.0 * h);
                        if dk == 0.0 {
                            continue;
                        }
                        for (j, q) in self.parts.iter().enumerate() {
                            let Some(kj) = ks[j] else { continue };
                            let ds = load.t0 * (if i == j { sum } else { 0.0 } - kj) / (sum * sum) * dk;
                            let mut one = RootRows::new();
                            let own = Load { t0: load.t0 * frac[j], ..*load };
                            if let Err(why) = q.kind.element().d_rows(&q.name, &own, Wrt::Tension, &mut one) {
                                undefined.get_or_insert(why.to_string());
                            }
                            d.add_scaled(&one, ds);
                        }
                    }
                }
                out = d;
            }
        }
        if !hit {
            return Err(self.unknown(name.unwrap_or_default()));
        }
        Ok(DRows { rows: out, undefined })
    }

    /// Each part's own [`Element::d_rows`] at its share of `load.t0`
    /// (`frac`: the shares per unit tension); `None`: with respect to the
    /// whole `t0`. `UnknownName` when `name` addresses no part.
    fn d_parts(&self, load: &Load, frac: &[f64], name: Option<&str>) -> Result<(RootRows, Option<String>)> {
        let mut out = RootRows::new();
        let mut undefined = None;
        let mut hit = name.is_none();
        for (p, &f) in self.parts.iter().zip(frac) {
            let e = p.kind.element();
            let own_load = Load { t0: load.t0 * f, ..*load };
            let mut own = RootRows::at(&own_load);
            e.rows_at(&p.name, &own_load, &mut own);
            let n_rows = own.constraints.len();
            let (wrts, scale): (Vec<Wrt<'_>>, f64) = match name {
                None => (vec![Wrt::Tension], f),
                Some(name) => (
                    e.params().iter().filter(|(n, _)| matches_name(p, n, name)).map(|(n, _)| Wrt::Param(n)).collect(),
                    1.0,
                ),
            };
            hit |= !wrts.is_empty();
            let mut d = RootRows::new();
            d.constraints = vec![[0.0; 5]; n_rows];
            for wrt in wrts {
                let mut one = RootRows::at(&own_load);
                if !own.rigid_parts.is_empty() {
                    // A block above the rigid limit is a constraint there.
                    undefined.get_or_insert(limits::block_rate_undefined(&p.name, wrt));
                    continue;
                }
                if let Err(why) = e.d_rows(&p.name, &own_load, wrt, &mut one) {
                    undefined.get_or_insert(why.to_string());
                }
                let m = one.constraints.len();
                if m != 0 && m != n_rows {
                    return Err(Error::Numerical(format!(
                        "{}: {m} constraint-row derivatives for {n_rows} rows",
                        p.name
                    )));
                }
                d.add_scaled(&one, 1.0);
            }
            let dg = std::mem::take(&mut d.constraints);
            d.constraints = vec![];
            out.add_scaled(&d, scale);
            out.constraints.extend(dg.iter().map(|r| r.map(|x| x * scale)));
            out.constraint_sources.extend(own.constraint_sources);
        }
        if !hit {
            return Err(self.unknown(name.unwrap_or_default()));
        }
        Ok((out, undefined))
    }
}
