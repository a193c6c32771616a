//! Static (centrifugal) divergence found directly: the smallest positive
//! `Ω²` where the stiffness on the constraints' null space turns singular
//! (docs/theory.md, "Divergence").

use faer::Mat;

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::rotor::Rotor;

use super::rpm_of;

/// Static (centrifugal) divergence of a rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct Divergence {
    /// The lowest rotor speed (rpm) at which `K_e + K_ret + Ω²K_Ω` turns
    /// singular on the null space of the constraints; `Some(0.0)` when it is
    /// statically unstable at any speed, `None` when it never diverges.
    pub rpm: Option<f64>,
    /// Directions with no stiffness at any speed (reported as neutral, not
    /// as divergence), e.g. an unconed blade's rigid lag about a hinge at the
    /// rotor centre.
    pub neutral: usize,
    /// Flexstrap fixed-point iterations used (0 without a flexstrap).
    pub iterations: usize,
    /// Where the search stopped without finding a divergence, when a
    /// flexbeam would act as a string beyond it (tension number above
    /// [`crate::retention::Flexbeam::MAX_TENSION_NUMBER`]): no divergence
    /// below this speed (rpm), and none the model can resolve above it.
    pub searched_to_rpm: Option<f64>,
}

fn embed(k5: &[[f64; 5]; 5], idx: [usize; 5], n: usize) -> Mat<f64> {
    let mut m = Mat::<f64>::zeros(n, n);
    for i in 0..5 {
        for j in 0..5 {
            m[(idx[i], idx[j])] = k5[i][j];
        }
    }
    m
}

/// Finds the divergence speed directly: the smallest positive `X = Ω²` with
/// `(K₀ + X K₂) x = 0` (docs/theory.md, "Divergence"), after removing the directions that
/// have no stiffness at any speed. A flexstrap's speed-dependent stiffness is
/// iterated to a fixed point.
pub fn divergence(rotor: &Rotor, collective: f64, coning: f64) -> Result<Divergence> {
    let bm = rotor.blade_matrices(collective, coning)?;
    let lay = bm.layout;
    let n = lay.n();
    let idx = lay.root();
    let ret = rotor.retention();
    // Root hardware: its centrifugal force adds to the tension, its
    // centrifugal blocks to K₂ (docs/theory.md §3, "Root hardware mass").
    // The frame carries the rigid limit (docs/theory.md §3, "Rigid limits").
    let hw_frame = rotor.frame_at(collective, coning, 0.0);
    let hw = ret.inertia(&hw_frame);
    let tau = bm.tension_root + hw.tension;
    let mut plain = crate::retention::Retention::free();
    let mut strap = crate::retention::Retention::free();
    // Statics only: a flexbeam with mass by its condensation K_c, without
    // its fixed-interface modes.
    for p in ret.statics().parts() {
        let target = if p.kind.element().speed_dependent() { &mut strap } else { &mut plain };
        target.add(Some(&p.name), p.kind.clone())?;
    }
    let at = |t0: f64| crate::retention::Load { t0, omega: 0.0, collective, frame: hw_frame };
    let r0 = plain.rows_at(&at(0.0));
    let r1 = plain.rows_at(&at(tau));
    let mut lin = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 {
            lin[i][j] = r1.stiffness[i][j] - r0.stiffness[i][j] + hw.centrifugal[i][j];
        }
    }
    // The null space of the constraints over the blade's coordinates (a
    // flexbeam with mass enters statically, through its condensation K_c),
    // with the speed-dependent parts' rows at each iterate: a tension path
    // stiffening past the rigid limit becomes a constraint there
    // (docs/theory.md §3, "Rigid limits").
    let mut r_plain = plain.rows_at(&at(0.0));
    r_plain.attached.clear();
    let project = |extra: &crate::retention::RootRows| -> Result<(Mat<f64>, Mat<f64>)> {
        let mut rows = r_plain.clone();
        rows.constraints.extend(extra.constraints.iter().copied());
        rows.constraint_sources.extend(extra.constraint_sources.iter().cloned());
        let sys = crate::assembly::assemble(&bm, &rows, 0.0, Method::Lagrange)?;
        let k2 = sys.z.transpose() * (&bm.k_omega + embed(&lin, idx, n)) * &sys.z;
        Ok((sys.z, k2))
    };
    let has_strap = !strap.parts().is_empty();
    let mut x_old = 0.0f64;
    let mut iterations = 0;
    // The constraint rows of the last projection, its `Z` and `ZᵀK₂Z`.
    let mut projected: Option<Projection> = None;
    loop {
        let mut k5 = r0.stiffness;
        strap.check_tension(x_old * tau)?;
        let load = crate::retention::Load { t0: x_old * tau, omega: x_old.sqrt(), collective, frame: hw_frame };
        let srows = strap.rows_at(&load);
        srows.check()?;
        let s = srows.stiffness;
        for i in 0..5 {
            for j in 0..5 {
                k5[i][j] += s[i][j];
            }
        }
        let (cons, z, k2) = match projected.take() {
            Some(p) if p.0 == srows.constraints => p,
            _ => {
                let (z, k2) = project(&srows)?;
                (srows.constraints.clone(), z, k2)
            }
        };
        let zt = z.transpose();
        let k0 = zt * (&bm.k_e + embed(&k5, idx, n)) * &z;
        let (x, neutral) = smallest_divergence(&k0, &k2)?;
        if !has_strap || x.is_none() || iterations >= 200 {
            return Ok(Divergence { rpm: x.map(|x| rpm_of(x.sqrt())), neutral, iterations, searched_to_rpm: None });
        }
        let x = x.unwrap_or(0.0);
        iterations += 1;
        // A stiffening flexbeam pushes the fixed point up to where it acts as
        // a string (the neutral lag about the rotor centre): stop there.
        if strap.check_tension(x * tau).is_err() {
            return Ok(Divergence { rpm: None, neutral, iterations, searched_to_rpm: Some(rpm_of(x_old.sqrt())) });
        }
        if (x - x_old).abs() <= 1e-12 * x.max(1e-300) {
            return Ok(Divergence { rpm: Some(rpm_of(x.sqrt())), neutral, iterations, searched_to_rpm: None });
        }
        projected = Some((cons, z, k2));
        x_old = x;
    }
}

type Projection = (Vec<[f64; 5]>, Mat<f64>, Mat<f64>);

fn sym_eigen(m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let evd = m
        .self_adjoint_eigen(faer::Side::Lower)
        .map_err(|e| Error::Numerical(format!("symmetric eigen-solver: {e:?}")))?;
    Ok(((0..m.nrows()).map(|i| evd.S().column_vector()[i]).collect(), evd.U().to_owned()))
}

fn sym(m: &Mat<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
}

/// Smallest positive `X` with `K₀ + X K₂` singular, and the number of
/// neutral directions removed. `Some(0.0)`: unstable at any speed.
fn smallest_divergence(k0: &Mat<f64>, k2: &Mat<f64>) -> Result<(Option<f64>, usize)> {
    let n = k0.nrows();
    let (k0, k2) = (sym(k0), sym(k2));
    // Common null space: the null space of K̂₀² + K̂₂², each scaled to unit norm.
    let unit = |k: &Mat<f64>| {
        let nrm = k.norm_l2();
        if nrm > 0.0 {
            Mat::from_fn(n, n, |i, j| k[(i, j)] / nrm)
        } else {
            k.clone()
        }
    };
    let (u0, u2) = (unit(&k0), unit(&k2));
    let stacked = Mat::<f64>::from_fn(2 * n, n, |i, j| if i < n { u0[(i, j)] } else { u2[(i - n, j)] });
    let svd = stacked.svd().map_err(|e| Error::Numerical(format!("SVD: {e:?}")))?;
    let sv = svd.S().column_vector();
    let vecs = svd.V().to_owned();
    let keep: Vec<usize> = (0..n).filter(|&i| sv[i] > 1e-11 * sv[0]).collect();
    let neutral = n - keep.len();
    let y = Mat::<f64>::from_fn(n, keep.len(), |r, c| vecs[(r, keep[c])]);
    let a = sym(&(y.transpose() * &k0 * &y));
    let b = sym(&(y.transpose() * &k2 * &y));
    let m = keep.len();
    if m == 0 {
        return Ok((None, neutral));
    }
    // K₀ is positive semi-definite (springs and rigidities); split off its
    // null space N₀ and decide there by the sign of K₂.
    let (ea, va) = sym_eigen(&a)?;
    let atop = ea.iter().fold(0.0f64, |x, y| x.max(y.abs()));
    let zero: Vec<usize> = (0..m).filter(|&i| ea[i].abs() <= 1e-13 * atop).collect();
    if !zero.is_empty() {
        let n0 = Mat::<f64>::from_fn(m, zero.len(), |r, c| va[(r, zero[c])]);
        let (eb, _) = sym_eigen(&sym(&(n0.transpose() * &b * &n0)))?;
        let btop = b.norm_l2().max(f64::MIN_POSITIVE);
        if eb.iter().any(|&x| x < -1e-9 * btop) {
            return Ok((Some(0.0), neutral));
        }
    }
    // Positive eigen-directions of K₀: with K₀ = V Λ Vᵀ on them,
    // Λ^{−½}Vᵀ K₂ V Λ^{−½} u = μ u and X = −1/μ for μ < 0.
    let pos: Vec<usize> = (0..m).filter(|&i| ea[i] > 1e-13 * atop).collect();
    let w = Mat::<f64>::from_fn(m, pos.len(), |r, c| va[(r, pos[c])] / ea[pos[c]].sqrt());
    let c = sym(&(w.transpose() * &b * &w));
    let (mu, _) = sym_eigen(&c)?;
    let most_negative = mu.iter().copied().fold(0.0f64, f64::min);
    let ctop = mu.iter().fold(0.0f64, |x, y| x.max(y.abs()));
    if most_negative < -1e-12 * ctop {
        Ok((Some(-1.0 / most_negative), neutral))
    } else {
        Ok((None, neutral))
    }
}
