//! Convergence with the basis size (paper Fig. 4).

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::rotor::{Operating, Rotor};

/// Convergence study (paper Fig. 4): the lowest `n_modes` natural
/// frequencies (rad/s) with each basis size, `[basis][mode]`, the same blade
/// and retention rebuilt with each number of cantilever modes.
pub fn convergence(
    rotor: &Rotor,
    bases: &[crate::blade::ModeCounts],
    op: &Operating,
    n_modes: usize,
    method: Method,
) -> Result<Vec<Vec<f64>>> {
    super::check_n_modes(n_modes)?;
    bases
        .iter()
        .map(|&m| {
            let f = rotor.with_modes(m)?.modes(op, method)?.frequency();
            if f.len() < n_modes {
                return Err(Error::invalid("n_modes", n_modes, format!("at most {} modes with {m:?}", f.len())));
            }
            Ok(f[..n_modes].to_vec())
        })
        .collect()
}
