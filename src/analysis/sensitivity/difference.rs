//! Sensitivities by central differences of the whole solve, for a retention
//! whose reduction changes with every parameter (a flexbeam with mass).

use faer::c64;

use super::result::{finish, mode_validity};
use super::{Sensitivities, Validity};
use crate::assembly::Method;
use crate::error::Result;
use crate::modes::Modes;
use crate::rotor::{Operating, Rotor};

impl Rotor {
    /// [`Rotor::sensitivities`] by central differences of the solve (step
    /// [`DIFFERENCE_STEP`] of the value; a forward second-order difference
    /// where the value minus the step is not accepted), each mode matched in
    /// the perturbed solves by its MAC with the blade's mass.
    pub(super) fn sensitivities_by_difference(
        &self,
        op: &Operating,
        params: &[&str],
        values: Vec<f64>,
        mut warnings: Vec<String>,
        method: Method,
    ) -> Result<Sensitivities> {
        let modes = self.modes(op, method)?;
        let bm = self.blade_matrices(op.collective(), op.coning())?;
        let n_modes = modes.len();
        warnings.push(
            "the retention adds coordinates (a flexbeam with mass): derivatives by central differences of the solve"
                .into(),
        );
        let mut d_eig = vec![vec![c64::new(f64::NAN, 0.0); params.len()]; n_modes];
        let mut validity: Vec<Vec<Validity>> =
            (0..n_modes).map(|k| vec![mode_validity(&modes, k, 0.0); params.len()]).collect();
        for (j, (&p, &v)) in params.iter().zip(&values).enumerate() {
            if !v.is_finite() {
                for row in validity.iter_mut() {
                    row[j] = Validity::Undefined(format!("{p} = {v}: the rate of an infinite value is not defined"));
                }
                continue;
            }
            let floor = match p {
                "rpm" => 1e-2,
                "collective_deg" | "coning_deg" => 1e-3,
                _ => 1e-6,
            };
            let h = DIFFERENCE_STEP * v.abs().max(floor / DIFFERENCE_STEP);
            let at = |x: f64| -> Result<Modes> {
                match p {
                    "rpm" => self.modes(&Operating { rpm: x, ..*op }, method),
                    "collective_deg" => self.modes(&Operating { collective_deg: x, ..*op }, method),
                    "coning_deg" => self.modes(&Operating { coning_deg: x, ..*op }, method),
                    _ => self.with_params(&[(p, x)])?.modes(op, method),
                }
            };
            // Central where v − h is accepted, else forward (second order):
            // (−3f(v) + 4f(v+h) − f(v+2h))/2h.
            let (solved, weights, own) = match at(v - h) {
                Ok(minus) => (vec![minus, at(v + h)?], [-0.5, 0.5], 0.0),
                Err(_) => (vec![at(v + h)?, at(v + 2.0 * h)?], [2.0, -0.5], -1.5),
            };
            for k in 0..n_modes {
                if validity[k][j] != Validity::Valid {
                    continue;
                }
                let x = modes.vectors.col_as_slice(k);
                let mut dl = modes.eigenvalues[k] * own;
                for (m, w) in solved.iter().zip(&weights) {
                    let best = (0..m.len())
                        .map(|i| (i, crate::analysis::mac(x, m.vectors.col_as_slice(i), &bm.a)))
                        .max_by(|a, b| a.1.total_cmp(&b.1));
                    match best {
                        Some((i, mac)) if mac > MATCH_MAC => dl += m.eigenvalues[i] * *w,
                        _ => {
                            validity[k][j] = Validity::Undefined(format!(
                                "{p}: mode {} not found in the perturbed solve (MAC below {MATCH_MAC})",
                                k + 1
                            ));
                            break;
                        }
                    }
                }
                if validity[k][j] == Validity::Valid {
                    d_eig[k][j] = dl / h;
                }
            }
        }
        let residual = modes.residual.unwrap_or(0.0);
        Ok(finish(params, values, &modes, d_eig, validity, warnings, residual))
    }
}

/// Relative step of [`Rotor::sensitivities`]' central differences.
pub const DIFFERENCE_STEP: f64 = 1e-4;

/// The MAC a mode must keep in a perturbed solve to be matched.
pub const MATCH_MAC: f64 = 0.9;
