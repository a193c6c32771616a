//! Solving a design parameter for a target: the value at which a mode
//! meets a damping ratio, frequency or per-rev target (Newton on the
//! analytic derivatives of docs/theory.md §8, bracketed).

use std::f64::consts::PI;

use super::sensitivity::{unknown, Validity};
use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::rotor::{Operating, Rotor};

/// What [`Rotor::solve_for`] aims a mode at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Target {
    /// Damping ratio `ζ = −Re λ/|λ|`.
    DampingRatio(f64),
    /// Natural frequency `|λ|` (rad/s).
    Frequency(f64),
    /// Natural frequency per rev `|λ|/Ω`.
    PerRev(f64),
}

impl Target {
    /// The quantity's name (`damping_ratio`, `frequency`, `per_rev`).
    pub fn name(&self) -> &'static str {
        match self {
            Target::DampingRatio(_) => "damping_ratio",
            Target::Frequency(_) => "frequency",
            Target::PerRev(_) => "per_rev",
        }
    }
    /// The target value.
    pub fn value(&self) -> f64 {
        match *self {
            Target::DampingRatio(x) | Target::Frequency(x) | Target::PerRev(x) => x,
        }
    }
}

/// The result of [`Rotor::solve_for`].
#[derive(Debug, Clone, PartialEq)]
pub struct Solved {
    /// The parameter solved for.
    pub parameter: String,
    /// Its value that meets the target.
    pub value: f64,
    /// The mode's quantity there.
    pub achieved: f64,
    /// Newton or bisection steps after the two solves at the bounds.
    pub iterations: usize,
    /// Solves (each with its derivative) in all.
    pub solves: usize,
    /// Steps that fell back to bisection.
    pub bisections: usize,
}

impl Rotor {
    /// The value of `param` in `bounds = (lo, hi)` at which the mode named
    /// `mode` (`"lag 1"`, as [`crate::Modes::kinds`] names it at each value)
    /// meets `target` at `op`: Newton's method on the analytic derivative
    /// ([`Rotor::sensitivities`]), safeguarded by the bracket the two bounds
    /// give (a step leaving it, or a masked derivative, bisects). Converged
    /// when the quantity is within `1e-10` (relative for frequencies) of the
    /// target. An error when the target lies outside the values at the
    /// bounds (out of reach, or not bracketed), naming both.
    pub fn solve_for(
        &self,
        op: &Operating,
        param: &str,
        mode: &str,
        target: Target,
        bounds: (f64, f64),
        method: Method,
    ) -> Result<Solved> {
        if op_value(self, op, param).is_none() {
            return Err(unknown(self, param));
        }
        let (lo, hi) = bounds;
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(Error::invalid("bounds", format!("({lo}, {hi})"), "finite (lo, hi) with lo < hi"));
        }
        crate::error::finite(target.name(), target.value())?;
        let want = target.value();
        let tol = match target {
            Target::DampingRatio(_) => 1e-10,
            _ => 1e-10 * want.abs().max(f64::MIN_POSITIVE),
        };
        // f(p) − target and its derivative.
        let eval = |p: f64| -> Result<(f64, Option<f64>)> {
            let (r, o) = super::with_param(self, op, param, p)?;
            let s = r.sensitivities(&o, &[param], method)?;
            let k = s.kinds.iter().position(|l| l == mode || l.starts_with(&format!("{mode} ("))).ok_or_else(|| {
                Error::invalid(
                    "mode",
                    mode,
                    format!("a mode name present at {param} = {p} (there: {})", s.kinds.join(", ")),
                )
            })?;
            let lam = s.eigenvalues[k];
            let ok = s.validity[k][0] == Validity::Valid;
            let (f, d) = match target {
                Target::DampingRatio(_) => (-lam.re / lam.norm(), s.d_damping_ratio[k][0]),
                Target::Frequency(_) => (lam.norm(), s.d_frequency[k][0]),
                Target::PerRev(_) => {
                    let om = o.omega();
                    if om <= 0.0 {
                        return Err(Error::invalid("rpm", o.rpm, "a rotor speed > 0 for a per-rev target"));
                    }
                    let dom = if param == "rpm" { PI / 30.0 } else { 0.0 };
                    (lam.norm() / om, s.d_frequency[k][0] / om - lam.norm() * dom / (om * om))
                }
            };
            Ok((f - want, if ok && d.is_finite() { Some(d) } else { None }))
        };
        let (flo, _) = eval(lo)?;
        let (fhi, _) = eval(hi)?;
        // An end of the bracket that already meets the target.
        let end = |value: f64, f: f64| Solved {
            parameter: param.into(),
            value,
            achieved: f + want,
            iterations: 0,
            solves: 2,
            bisections: 0,
        };
        if flo.abs() <= tol {
            return Ok(end(lo, flo));
        }
        if fhi.abs() <= tol {
            return Ok(end(hi, fhi));
        }
        if flo.signum() == fhi.signum() {
            return Err(Error::invalid(
                target.name(),
                want,
                format!(
                    "a target within reach of {param} in [{lo}, {hi}]: {mode}'s {} is {} and {} at the bounds",
                    target.name(),
                    flo + want,
                    fhi + want
                ),
            ));
        }
        // The bracket's ends where f < 0 and f > 0.
        let (neg, pos) = if flo < 0.0 { (lo, hi) } else { (hi, lo) };
        let start = match op_value(self, op, param) {
            Some(v) if v > lo && v < hi => v,
            _ => 0.5 * (lo + hi),
        };
        let n = crate::roots::newton(eval, neg, pos, start, tol, 100)?;
        if !n.converged {
            return Err(Error::Numerical(format!(
                "solve_for {param}: no convergence after {} steps (|f| = {:.3e} at {})",
                n.iterations,
                n.f.abs(),
                n.x
            )));
        }
        Ok(Solved {
            parameter: param.into(),
            value: n.x,
            achieved: n.f + want,
            iterations: n.iterations,
            solves: n.iterations + 2,
            bisections: n.bisections,
        })
    }
}

fn op_value(rotor: &Rotor, op: &Operating, param: &str) -> Option<f64> {
    match param {
        "rpm" => Some(op.rpm),
        "collective_deg" => Some(op.collective_deg),
        "coning_deg" => Some(op.coning_deg),
        _ => rotor.param(param).ok(),
    }
}
