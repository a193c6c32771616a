//! What the sensitivities return: the derivatives of every mode, and where
//! each is masked and why (docs/theory.md §8).

use faer::c64;

use crate::modes::Modes;

/// Relative separation `|λ − μ| / |λ|` below which two eigenvalues count as
/// repeated: their derivatives depend on the direction of the change.
pub const REPEATED_TOLERANCE: f64 = 1e-6;

/// Relative separation `2 Im λ / |λ|` of a pair from its conjugate below
/// which the mode counts as at an exceptional point (about to turn into two
/// real roots), where `dλ/dp` grows without bound.
pub const EXCEPTIONAL_TOLERANCE: f64 = 1e-3;

/// Eigenvalue condition number `‖x‖‖y‖‖2λA + B‖ / |yᵀ(2λA + B)x|` above
/// which a derivative is masked as nearly defective.
pub const CONDITION_LIMIT: f64 = 1e8;

/// Whether one derivative is defined, and why not.
#[derive(Debug, Clone, PartialEq)]
pub enum Validity {
    /// Defined (a simple eigenvalue, a differentiable parameter).
    Valid,
    /// The eigenvalue is repeated (within [`REPEATED_TOLERANCE`]).
    Repeated,
    /// The mode is at an exceptional point: a pair about to turn overdamped
    /// (within [`EXCEPTIONAL_TOLERANCE`]) or nearly defective
    /// ([`CONDITION_LIMIT`]).
    Exceptional,
    /// The parameter has no derivative here (the rate of a rigid element).
    Undefined(String),
}

impl Validity {
    /// `None` when valid, else a sentence saying why not.
    pub fn reason(&self) -> Option<String> {
        match self {
            Validity::Valid => None,
            Validity::Repeated => Some("repeated eigenvalue: the derivative depends on the direction of change".into()),
            Validity::Exceptional => Some(
                "exceptional point: the pair is (nearly) defective, about to turn into two real roots (overdamped)"
                    .into(),
            ),
            Validity::Undefined(why) => Some(why.clone()),
        }
    }
}

/// First derivatives of every oscillatory mode (the order of
/// [`Rotor::modes`](crate::Rotor::modes)) with respect to named parameters. Entries that are not
/// defined are `NaN` with their [`Validity`] saying why.
#[derive(Debug, Clone)]
pub struct Sensitivities {
    /// Parameter names, in the order asked.
    pub params: Vec<String>,
    /// Their values at the solve (SI; degrees and rpm where the name says so).
    pub values: Vec<f64>,
    /// The modes' names (as [`crate::Modes::labels`]).
    pub kinds: Vec<String>,
    /// The eigenvalues `λ` differentiated.
    pub eigenvalues: Vec<c64>,
    /// `dλ/dp` (rad/s per unit of the parameter), `[mode][param]`.
    pub d_eigenvalue: Vec<Vec<c64>>,
    /// `dω/dp` of the natural frequency `ω = |λ|`, `[mode][param]`.
    pub d_frequency: Vec<Vec<f64>>,
    /// `dζ/dp` of the damping ratio `ζ = −Re λ/|λ|`, `[mode][param]`.
    pub d_damping_ratio: Vec<Vec<f64>>,
    /// Whether each entry is defined, `[mode][param]`.
    pub validity: Vec<Vec<Validity>>,
    /// Notes (masked entries, redundant constraints, residuals).
    pub warnings: Vec<String>,
    /// Largest normwise backward error of the right and left eigenvectors
    /// used (on the null space of the constraints).
    pub residual: f64,
    /// Whether each mode is within the basis's reach (as
    /// [`crate::Modes::converged`]).
    pub converged: Vec<bool>,
}

impl Sensitivities {
    /// The [`Validity::Valid`] mask, `[mode][param]`.
    pub fn valid(&self) -> Vec<Vec<bool>> {
        self.validity.iter().map(|r| r.iter().map(|v| *v == Validity::Valid).collect()).collect()
    }

    /// Normalized sensitivities `[mode][param]`: `(p/ω) dω/dp` (percent of
    /// frequency per percent of the parameter) and `(p/100) dζ/dp` (change
    /// of the damping ratio per percent of the parameter). Zero for a
    /// parameter whose value is zero.
    pub fn normalized(&self) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
        let f: Vec<Vec<f64>> = self
            .d_frequency
            .iter()
            .zip(&self.eigenvalues)
            .map(|(r, l)| {
                r.iter().zip(&self.values).map(|(d, p)| if *p == 0.0 { 0.0 } else { p / l.norm() * d }).collect()
            })
            .collect();
        let z = self
            .d_damping_ratio
            .iter()
            .map(|r| r.iter().zip(&self.values).map(|(d, p)| if *p == 0.0 { 0.0 } else { p / 100.0 * d }).collect())
            .collect();
        (f, z)
    }

    /// A printable table: one row per mode and parameter, with the
    /// normalized sensitivities.
    pub fn table(&self) -> String {
        let (nf, nz) = self.normalized();
        let w = self.params.iter().map(|p| p.chars().count()).max().unwrap_or(9).max(9);
        let wk = self.kinds.iter().map(|k| k.chars().count()).max().unwrap_or(10).max(10);
        let mut s = format!(
            " #  {:<wk$} {:<w$} {:>14} {:>14} {:>12} {:>12}\n",
            "mode", "parameter", "dω/dp", "dζ/dp", "%ω per %p", "Δζ per %p"
        );
        for (m, k) in self.kinds.iter().enumerate() {
            for (j, p) in self.params.iter().enumerate() {
                let row = match self.validity[m][j].reason() {
                    None => format!(
                        "{:14.6e} {:14.6e} {:12.6} {:12.3e}",
                        self.d_frequency[m][j], self.d_damping_ratio[m][j], nf[m][j], nz[m][j]
                    ),
                    Some(r) => format!("  masked: {r}"),
                };
                s.push_str(&format!("{:2}  {:<wk$} {:<w$} {row}\n", m + 1, k, p));
            }
        }
        s
    }
}

/// A mode's own validity: repeated, at an exceptional point or nearly
/// defective (condition number `kappa`), or valid.
pub(crate) fn mode_validity(modes: &Modes, k: usize, kappa: f64) -> Validity {
    let lam = modes.eigenvalues[k];
    let repeated = modes
        .eigenvalues
        .iter()
        .enumerate()
        .any(|(j, m)| j != k && (m - lam).norm() <= REPEATED_TOLERANCE * lam.norm())
        || modes.real_roots.iter().any(|&r| (c64::new(r, 0.0) - lam).norm() <= REPEATED_TOLERANCE * lam.norm());
    let exceptional = 2.0 * lam.im <= EXCEPTIONAL_TOLERANCE * lam.norm() || !(kappa <= CONDITION_LIMIT);
    if exceptional {
        Validity::Exceptional
    } else if repeated {
        Validity::Repeated
    } else {
        Validity::Valid
    }
}

/// The frequency and damping-ratio rates from `dλ`, the warnings of the
/// masked entries, and the result.
pub(crate) fn finish(
    params: &[&str],
    values: Vec<f64>,
    modes: &Modes,
    d_eig: Vec<Vec<c64>>,
    validity: Vec<Vec<Validity>>,
    mut warnings: Vec<String>,
    residual: f64,
) -> Sensitivities {
    let n_modes = modes.len();
    let labels = modes.labels();
    {
        let mut d_freq = vec![vec![f64::NAN; params.len()]; n_modes];
        let mut d_zeta = vec![vec![f64::NAN; params.len()]; n_modes];
        for k in 0..n_modes {
            let lam = modes.eigenvalues[k];
            let w = lam.norm();
            for j in 0..params.len() {
                if validity[k][j] == Validity::Valid {
                    let dl = d_eig[k][j];
                    let dw = (lam.re * dl.re + lam.im * dl.im) / w;
                    d_freq[k][j] = dw;
                    d_zeta[k][j] = -dl.re / w + lam.re * dw / (w * w);
                }
            }
        }
        for (k, row) in validity.iter().enumerate() {
            if let Some(v) = row.iter().find(|v| matches!(v, Validity::Repeated | Validity::Exceptional)) {
                warnings.push(format!("mode {} ({}): masked, {}", k + 1, labels[k], v.reason().unwrap_or_default()));
            }
        }
        if let Some(row) = validity.first() {
            for (j, v) in row.iter().enumerate() {
                if let Validity::Undefined(why) = v {
                    warnings.push(format!("{}: masked, {why}", params[j]));
                }
            }
        }
        if residual > crate::rotor::RESIDUAL_TOLERANCE {
            warnings.push(format!("eigenvector residual {residual:.2e}: the derivatives may be inaccurate"));
        }
        Sensitivities {
            params: params.iter().map(|s| s.to_string()).collect(),
            values,
            kinds: labels,
            eigenvalues: modes.eigenvalues.clone(),
            d_eigenvalue: d_eig,
            d_frequency: d_freq,
            d_damping_ratio: d_zeta,
            validity,
            warnings,
            residual,
            converged: modes.converged(),
        }
    }
}
