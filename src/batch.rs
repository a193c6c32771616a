//! Batched solves: many retention variants and/or rotor speeds of one blade
//! in one call, run in parallel with rayon. The blade's modal matrices are
//! built once (the rotor's cache) and each thread reuses its eigen-solver
//! workspace; a variant costs one retention reduction, one `N×N` assembly
//! and one eigen-solve.

use rayon::prelude::*;

use crate::analysis::with_param;
use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::Modes;
use crate::rotor::{Operating, Rotor};

/// Designs of a batch: for each variant, values of the named parameters
/// (retention parameters, or `rpm`, `collective_deg`, `coning_deg`).
#[derive(Debug, Clone, PartialEq)]
pub struct Designs {
    /// Parameter names.
    pub names: Vec<String>,
    /// `values[variant][parameter]`.
    pub values: Vec<Vec<f64>>,
}

impl Designs {
    /// Number of variants.
    pub fn len(&self) -> usize {
        self.values.len()
    }
    /// True when there is no variant.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }
}

/// Frequencies and damping ratios of the lowest `n_modes` oscillatory modes
/// of each variant (NaN where a variant has fewer), and optionally the modes.
#[derive(Debug, Clone)]
pub struct BatchResult {
    /// Number of modes per variant.
    pub n_modes: usize,
    /// Natural frequencies (rad/s), row-major `[variant * n_modes + mode]`.
    pub frequency: Vec<f64>,
    /// Damping ratios, same layout.
    pub damping_ratio: Vec<f64>,
    /// The full results, when asked for.
    pub modes: Option<Vec<Modes>>,
}

/// Runs `f` on a pool of `threads` threads (`None`: rayon's global pool,
/// all cores). Pools are built once per thread count and kept (a pool's
/// start-up costs more than a short Campbell diagram).
pub fn with_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    use std::sync::{Arc, Mutex, OnceLock};
    type Pools = Mutex<Vec<(usize, Arc<rayon::ThreadPool>)>>;
    static POOLS: OnceLock<Pools> = OnceLock::new();
    match threads {
        None => Ok(f()),
        Some(0) => Err(Error::invalid("threads", 0, "at least 1 thread")),
        Some(n) => {
            let pools = POOLS.get_or_init(Mutex::default);
            let mut pools = pools.lock().map_err(|_| Error::Numerical("thread pool cache poisoned".into()))?;
            let pool = match pools.iter().find(|(k, _)| *k == n) {
                Some((_, p)) => p.clone(),
                None => {
                    let p = Arc::new(
                        rayon::ThreadPoolBuilder::new()
                            .num_threads(n)
                            .build()
                            .map_err(|e| Error::Numerical(format!("thread pool: {e}")))?,
                    );
                    pools.push((n, p.clone()));
                    p
                }
            };
            drop(pools);
            Ok(pool.install(f))
        }
    }
}

fn variant(rotor: &Rotor, op: &Operating, designs: &Designs, i: usize) -> Result<(Rotor, Operating)> {
    let mut r = rotor.clone();
    let mut o = *op;
    let mut retention_changes = vec![];
    for (name, &v) in designs.names.iter().zip(&designs.values[i]) {
        if crate::analysis::OPERATING_PARAMS.contains(&name.as_str()) {
            (r, o) = with_param(&r, &o, name, v)?;
        } else {
            retention_changes.push((name.as_str(), v));
        }
    }
    if !retention_changes.is_empty() {
        r = r.with_params(&retention_changes)?;
    }
    Ok((r, o))
}

/// Solves every variant of `designs` on `rotor` at `op` (whose fields the
/// designs may override), in parallel; `vectors = false` skips eigenvectors
/// (frequencies and damping only). The first failing variant's error is
/// returned, naming its index.
pub fn solve(
    rotor: &Rotor,
    op: &Operating,
    designs: &Designs,
    n_modes: usize,
    vectors: bool,
    method: Method,
) -> Result<BatchResult> {
    crate::analysis::check_n_modes(n_modes)?;
    for (k, v) in designs.values.iter().enumerate() {
        if v.len() != designs.names.len() {
            return Err(Error::LengthMismatch {
                field: format!("designs[{k}]"),
                got: v.len(),
                expected: designs.names.len(),
            });
        }
    }
    // Build the blade matrices and their reduction once, before the threads
    // need them.
    match designs.len() {
        0 => rotor.blade_matrices(op.collective(), op.coning()).map(drop)?,
        _ => {
            let (r, o) =
                variant(rotor, op, designs, 0).map_err(|e| Error::Variant { index: 0, source: Box::new(e) })?;
            r.prepare(&o).map_err(|e| Error::Variant { index: 0, source: Box::new(e) })?;
        }
    }
    let mut frequency = vec![f64::NAN; designs.len() * n_modes];
    let mut damping_ratio = vec![f64::NAN; designs.len() * n_modes];
    let name = |i: usize, e: Error| Error::Variant { index: i, source: Box::new(e) };
    let solve_one = |i: usize, f: &mut [f64], z: &mut [f64]| -> Result<Modes> {
        let (r, o) = variant(rotor, op, designs, i).map_err(|e| name(i, e))?;
        let m = r.solve(&o, method, vectors).map_err(|e| name(i, e))?;
        for (j, (w, d)) in m.frequency().into_iter().zip(m.damping_ratio()).take(n_modes).enumerate() {
            f[j] = w;
            z[j] = d;
        }
        Ok(m)
    };
    let rows = frequency.par_chunks_mut(n_modes.max(1)).zip(damping_ratio.par_chunks_mut(n_modes.max(1))).enumerate();
    let modes = if vectors {
        Some(rows.map(|(i, (f, z))| solve_one(i, f, z)).collect::<Result<Vec<Modes>>>()?)
    } else {
        // Eigenvalues only: results go straight into the output arrays; no
        // per-variant result outlives its solve.
        rows.try_for_each(|(i, (f, z))| solve_one(i, f, z).map(drop))?;
        None
    };
    Ok(BatchResult { n_modes, frequency, damping_ratio, modes })
}

/// Divergence speed (rpm) of every variant, in parallel (NaN: none; 0:
/// unstable at any speed).
pub fn divergence(rotor: &Rotor, op: &Operating, designs: &Designs) -> Result<Vec<f64>> {
    (0..designs.len())
        .into_par_iter()
        .map(|i| {
            let one = || -> Result<f64> {
                let (r, o) = variant(rotor, op, designs, i)?;
                Ok(crate::analysis::divergence(&r, o.collective(), o.coning())?.rpm.unwrap_or(f64::NAN))
            };
            one().map_err(|e| Error::Variant { index: i, source: Box::new(e) })
        })
        .collect()
}
