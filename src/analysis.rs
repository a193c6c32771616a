//! Derived quantities of the paper: rigid-blade reference values (Eqs. 13
//! and 15) beside the flexible results.

/// Rigid blade, single lag DOF about a hinge at `e` (paper Eq. 13, read
/// with `C_ξ ε_ξ²`, physics.md §6): returns `(ω_ξ, ζ)` for rotor speed
/// `omega` (rad/s), blade mass per length `nu` (kg/m), radius `r` (m),
/// angular spring `k_xi` plus snubber rate `k_sxi` at lever `e`, damper
/// `c_xi` at offset `eps_xi`.
#[allow(clippy::too_many_arguments)]
pub fn rigid_lag_sdof(
    omega: f64,
    nu: f64,
    r: f64,
    e: f64,
    k_xi: f64,
    k_sxi: f64,
    c_xi: f64,
    eps_xi: f64,
) -> (f64, f64) {
    let l = r - e;
    let k = k_xi + k_sxi * e * e;
    let w = (omega * omega * 3.0 * e / (2.0 * l) + 3.0 * k / (nu * l.powi(3))).sqrt();
    let zeta = c_xi * eps_xi * eps_xi
        / (2.0 * omega * (nu * l.powi(3) / 3.0 * (e * nu * l * l / 2.0 + k / (omega * omega))).sqrt());
    (w, zeta)
}

/// Rigid blade on a lateral spring `k_y` and a lag spring `k_xi` at a hinge
/// at `e` (paper Eq. 15, Fig. 13): the divergence speed (rad/s), the positive
/// root in `X = Ω²` of
/// `m² r̄ (e + r̄) X² − m (k_y e r̄ − k_ξ) X − k_y k_ξ = 0`,
/// with `m = ν(R − e)`, `r̄ = (R − e)/2`. `None` when there is none
/// (`k_y = ∞`, or `k_ξ = 0` with `e = 0`).
pub fn rigid_divergence_2dof(nu: f64, r: f64, e: f64, k_y: f64, k_xi: f64) -> Option<f64> {
    if k_y.is_infinite() {
        return None;
    }
    let l = r - e;
    let m = nu * l;
    let rb = l / 2.0;
    let a = m * m * rb * (e + rb);
    let b = m * (k_y * e * rb - k_xi);
    let c = k_y * k_xi;
    // Stable positive root of a X² − b X − c = 0 (a > 0, c ≥ 0).
    let disc = (b * b + 4.0 * a * c).sqrt();
    let x = if b >= 0.0 { (b + disc) / (2.0 * a) } else { 2.0 * c / (disc - b) };
    (x > 0.0).then(|| x.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_numbers() {
        // public-references.md: Eq. 15, Case I at k_y/4: 40.818 rad/s =
        // 389.8 rpm (the paper: "390"); Eq. 13, Case II at 286 rpm: 8.415
        // rad/s without the snubber, 9.640 with it.
        let w = rigid_divergence_2dof(14.34, 6.096, 1.6383, 0.679e6 / 4.0, 0.502e6).unwrap();
        assert!((w - 40.818).abs() < 1e-3, "{w}");
        assert!((w * 30.0 / std::f64::consts::PI - 389.8).abs() < 0.05);
        let om = 286.0 * std::f64::consts::PI / 30.0;
        let (w0, _) = rigid_lag_sdof(om, 11.36, 6.096, 0.3048, 0.0, 0.0, 0.15e6, 0.127);
        let (w1, _) = rigid_lag_sdof(om, 11.36, 6.096, 0.3048, 0.0, 0.1751e6, 0.15e6, 0.127);
        assert!((w0 - 8.415).abs() < 1e-3, "{w0}");
        assert!((w1 - 9.640).abs() < 1e-3, "{w1}");
        assert!(rigid_divergence_2dof(14.34, 6.096, 1.6383, f64::INFINITY, 0.502e6).is_none());
    }
}

use std::f64::consts::PI;

use faer::{c64, Mat};

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::{Family, Modes};
use crate::retention::{root, PartKind};
use crate::rotor::{Operating, Rotor};

/// Mass-weighted modal assurance criterion of two complex vectors:
/// `|aᴴ A b|² / ((aᴴ A a)(bᴴ A b))`.
pub fn mac(a: &[c64], b: &[c64], mass: &Mat<f64>) -> f64 {
    let (ma, mb) = (weighted(a, mass), weighted(b, mass));
    mac_weighted(a, &ma, b, &mb)
}

/// `A x` for a real symmetric `A`.
fn weighted(x: &[c64], mass: &Mat<f64>) -> Vec<c64> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let mut r = c64::new(0.0, 0.0);
            for j in 0..n {
                r += x[j] * mass[(i, j)];
            }
            r
        })
        .collect()
}

fn dot(x: &[c64], y: &[c64]) -> c64 {
    x.iter().zip(y).fold(c64::new(0.0, 0.0), |s, (a, b)| s + a.conj() * b)
}

/// MAC from the vectors and their mass products (`ma = A a`, `mb = A b`).
fn mac_weighted(a: &[c64], ma: &[c64], b: &[c64], mb: &[c64]) -> f64 {
    let ab = dot(a, mb).norm_sqr();
    let (aa, bb) = (dot(a, ma).re, dot(b, mb).re);
    if aa <= 0.0 || bb <= 0.0 {
        0.0
    } else {
        ab / (aa * bb)
    }
}

/// Minimum-cost assignment of each row to a distinct column (rows ≤
/// columns), Hungarian algorithm (Kuhn-Munkres with potentials).
pub fn assign(cost: &[Vec<f64>]) -> Vec<usize> {
    let n = cost.len();
    if n == 0 {
        return vec![];
    }
    let m = cost[0].len();
    let inf = f64::INFINITY;
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; m + 1]);
    let (mut p, mut way) = (vec![0usize; m + 1], vec![0usize; m + 1]);
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![inf; m + 1];
        let mut used = vec![false; m + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = cost[i0 - 1][j - 1] - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![0usize; n];
    for j in 1..=m {
        if p[j] > 0 {
            out[p[j] - 1] = j - 1;
        }
    }
    out
}

/// Modes followed over a sequence of solves (a Campbell diagram or a
/// parameter sweep), tracked by mass-weighted MAC with a Hungarian
/// assignment so curves keep their identity through crossings.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracked {
    /// Natural frequency `|λ|` (rad/s), `[step][curve]`; 0 where the curve
    /// became a real root (overdamped or divergent).
    pub frequency: Vec<Vec<f64>>,
    /// Damping ratio `−Re λ/|λ|` (−1 on a divergent real root).
    pub damping_ratio: Vec<Vec<f64>>,
    /// Real part `Re λ` (1/s).
    pub real_part: Vec<Vec<f64>>,
    /// The mode's name at each step ("lag 1", …; "real" on a real root).
    pub kind: Vec<Vec<String>>,
    /// Each curve's name at the first step.
    pub names: Vec<String>,
    /// Rotor speed of each step (rad/s).
    pub omega: Vec<f64>,
}

struct Candidate {
    lambda: c64,
    vector: Vec<c64>,
    kind: String,
    real: bool,
}

fn candidates(m: &Modes) -> Vec<Candidate> {
    let n = m.vectors.nrows();
    let col = |mat: &Mat<c64>, k: usize| (0..n).map(|r| mat[(r, k)]).collect::<Vec<c64>>();
    let mut out: Vec<Candidate> = (0..m.len())
        .map(|k| Candidate {
            lambda: m.eigenvalues[k],
            vector: col(&m.vectors, k),
            kind: m.kinds[k].to_string(),
            real: false,
        })
        .collect();
    for k in 0..m.real_roots.len() {
        out.push(Candidate {
            lambda: c64::new(m.real_roots[k], 0.0),
            vector: col(&m.real_vectors, k),
            kind: "real".into(),
            real: true,
        });
    }
    out
}

/// Solves each `(rotor, operating point)` in turn and tracks the lowest
/// `n_modes` modes of the first through the rest.
pub fn track(steps: &[(Rotor, Operating)], n_modes: usize, method: Method) -> Result<Tracked> {
    let mut out = Tracked {
        frequency: vec![],
        damping_ratio: vec![],
        real_part: vec![],
        kind: vec![],
        names: vec![],
        omega: vec![],
    };
    use rayon::prelude::*;
    let mut reference: Vec<Vec<c64>> = vec![];
    if let Some((rotor, op)) = steps.first() {
        rotor.blade_matrices(op.collective(), op.coning())?;
    }
    let solved: Vec<Modes> = steps.par_iter().map(|(rotor, op)| rotor.modes(op, method)).collect::<Result<_>>()?;
    for (s, ((rotor, op), m)) in steps.iter().zip(solved).enumerate() {
        let cands = candidates(&m);
        let mass = rotor.blade_matrices(op.collective(), op.coning())?.a.clone();
        let picked: Vec<usize> = if s == 0 {
            let osc: Vec<usize> = (0..cands.len()).filter(|&i| !cands[i].real).take(n_modes).collect();
            if osc.len() < n_modes {
                return Err(Error::invalid(
                    "n_modes",
                    n_modes,
                    format!("at most {} oscillatory modes here", osc.len()),
                ));
            }
            out.names = osc.iter().map(|&i| cands[i].kind.clone()).collect();
            osc
        } else {
            if cands.len() < n_modes {
                return Err(Error::Numerical(format!("only {} roots to track {} modes", cands.len(), n_modes)));
            }
            // Mass products once per vector, then O(N) per pair.
            let mref: Vec<Vec<c64>> = reference.iter().map(|r| weighted(r, &mass)).collect();
            let mc: Vec<Vec<c64>> = cands.iter().map(|c| weighted(&c.vector, &mass)).collect();
            let cost: Vec<Vec<f64>> = reference
                .iter()
                .zip(&mref)
                .map(|(r, mr)| cands.iter().zip(&mc).map(|(c, m)| 1.0 - mac_weighted(r, mr, &c.vector, m)).collect())
                .collect();
            assign(&cost)
        };
        reference = picked.iter().map(|&i| cands[i].vector.clone()).collect();
        let lam: Vec<c64> = picked.iter().map(|&i| cands[i].lambda).collect();
        out.frequency.push(picked.iter().zip(&lam).map(|(&i, l)| if cands[i].real { 0.0 } else { l.norm() }).collect());
        out.damping_ratio.push(lam.iter().map(|l| if l.norm() > 0.0 { -l.re / l.norm() } else { 0.0 }).collect());
        out.real_part.push(lam.iter().map(|l| l.re).collect());
        out.kind.push(picked.iter().map(|&i| cands[i].kind.clone()).collect());
        out.omega.push(m.omega);
    }
    Ok(out)
}

/// Names of the operating parameters a sweep accepts besides the
/// retention's own.
pub const OPERATING_PARAMS: [&str; 3] = ["rpm", "collective_deg", "coning_deg"];

/// The rotor and operating point with one named parameter set: an
/// operating parameter (`rpm`, `collective_deg`, `coning_deg`) or any
/// retention parameter.
pub fn with_param(rotor: &Rotor, op: &Operating, name: &str, value: f64) -> Result<(Rotor, Operating)> {
    let mut op = *op;
    match name {
        "rpm" => op.rpm = value,
        "collective_deg" => op.collective_deg = value,
        "coning_deg" => op.coning_deg = value,
        _ => return Ok((rotor.with_retention(rotor.retention().with_params(&[(name, value)])?), op)),
    }
    Ok((rotor.clone(), op))
}

/// Campbell diagram: the lowest `n_modes` modes tracked over `rpms`.
pub fn campbell(rotor: &Rotor, rpms: &[f64], n_modes: usize, op: &Operating, method: Method) -> Result<Tracked> {
    let steps: Vec<(Rotor, Operating)> = rpms.iter().map(|&r| (rotor.clone(), Operating { rpm: r, ..*op })).collect();
    track(&steps, n_modes, method)
}

/// A sweep over one or two named parameters (grid: the first varies
/// fastest; tracking follows a serpentine path so neighbours stay adjacent).
/// Returns the tracked result in the grid's row-major order
/// (`[i2 * n1 + i1]`).
pub fn sweep(
    rotor: &Rotor,
    op: &Operating,
    params: &[(&str, &[f64])],
    n_modes: usize,
    method: Method,
) -> Result<Tracked> {
    let (p1, v1) = params.first().ok_or_else(|| Error::invalid("parameter", "none", "at least one parameter"))?;
    let inner: Vec<(usize, f64)> = v1.iter().copied().enumerate().collect();
    let outer: Vec<(usize, f64)> = match params.get(1) {
        Some((_, v2)) => v2.iter().copied().enumerate().collect(),
        None => vec![(0, f64::NAN)],
    };
    let n1 = inner.len();
    let mut steps = vec![];
    let mut index = vec![];
    for (k, &(i2, x2)) in outer.iter().enumerate() {
        let (r2, o2) = match params.get(1) {
            Some((p2, _)) => with_param(rotor, op, p2, x2)?,
            None => (rotor.clone(), *op),
        };
        let row: Vec<&(usize, f64)> = if k % 2 == 0 { inner.iter().collect() } else { inner.iter().rev().collect() };
        for &&(i1, x1) in &row {
            steps.push(with_param(&r2, &o2, p1, x1)?);
            index.push(i2 * n1 + i1);
        }
    }
    let t = track(&steps, n_modes, method)?;
    // Back to grid order.
    let mut order = vec![0usize; index.len()];
    for (pos, &g) in index.iter().enumerate() {
        order[g] = pos;
    }
    let pick = |v: &Vec<Vec<f64>>| order.iter().map(|&p| v[p].clone()).collect::<Vec<_>>();
    Ok(Tracked {
        frequency: pick(&t.frequency),
        damping_ratio: pick(&t.damping_ratio),
        real_part: pick(&t.real_part),
        kind: order.iter().map(|&p| t.kind[p].clone()).collect(),
        names: t.names,
        omega: order.iter().map(|&p| t.omega[p]).collect(),
    })
}

/// The first mode of a family, if any.
pub fn first_of(m: &Modes, f: Family) -> Option<usize> {
    m.kinds.iter().position(|k| k.family == f)
}

fn pitch_link(rotor: &Rotor) -> Option<(f64, f64)> {
    rotor.retention().parts().iter().find_map(|p| match p.kind {
        PartKind::PitchLink { delta3_deg, hinge, .. } => Some((delta3_deg, hinge)),
        _ => None,
    })
}

fn lag_snubber(rotor: &Rotor) -> Option<(f64, f64, f64)> {
    rotor.retention().parts().iter().find_map(|p| match p.kind {
        PartKind::LagSnubber { lever, h, hinge, .. } => Some((lever, h, hinge)),
        _ => None,
    })
}

/// Coupling effectiveness and its abscissa (paper Eqs. 12a, 12b, Figs. 7-8).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Coupling {
    /// Achieved over kinematic pitch at the tip: `|φ_tip| / (K |w_tip|/(R − e))`.
    pub ratio: f64,
    /// Restraint producing pitch moment per unit flap (lag) over restraint
    /// resisting pitch: `|K_φβ|/K_φφ` (`|K_φξ|/K_φφ`), from the finite root
    /// stiffness (m⁻¹·m = dimensionless rad/rad).
    pub abscissa: f64,
    /// The mode it was measured in.
    pub mode: usize,
}

/// Effective δ3 as a fraction of its kinematic value in the first flap mode
/// (Eq. 12a): `|φ_tip| / (tan δ3 · |w_tip| / (R − e_β))`, `R − e_β` from the
/// pitch link's hinge station. `None` without a pitch link or with δ3 = 0.
pub fn effective_delta3(rotor: &Rotor, op: &Operating, method: Method) -> Result<Option<Coupling>> {
    let Some((d3, hinge)) = pitch_link(rotor) else { return Ok(None) };
    if d3 == 0.0 {
        return Ok(None);
    }
    let m = rotor.modes(op, method)?;
    let Some(i) = first_of(&m, Family::Flap) else { return Ok(None) };
    let len = rotor.blade().length();
    let tip = m.shape(&[len]);
    let arm = len - hinge;
    let kin = d3.to_radians().tan().abs() * tip.w[i][0].norm() / arm;
    let k = root_stiffness(rotor, op)?;
    Ok(Some(Coupling {
        ratio: tip.phi[i][0].norm() / kin,
        abscissa: k[root::PHI][root::BETA].abs() / k[root::PHI][root::PHI],
        mode: i,
    }))
}

/// Effective α2 as a fraction of its kinematic value in the first lag mode
/// (Eq. 12b): `|φ_tip| / ((e_ξ/h) |v_tip| / (R − e_ξ))`, `e_ξ/h` the lag
/// snubber's lever over its offset, `R − e_ξ` from its hinge station.
pub fn effective_alpha2(rotor: &Rotor, op: &Operating, method: Method) -> Result<Option<Coupling>> {
    let Some((lever, h, hinge)) = lag_snubber(rotor) else { return Ok(None) };
    if lever == 0.0 || h == 0.0 {
        return Ok(None);
    }
    let m = rotor.modes(op, method)?;
    let Some(i) = first_of(&m, Family::Lag) else { return Ok(None) };
    let len = rotor.blade().length();
    let tip = m.shape(&[len]);
    let kin = (lever / h).abs() * tip.v[i][0].norm() / (len - hinge);
    let k = root_stiffness(rotor, op)?;
    Ok(Some(Coupling {
        ratio: tip.phi[i][0].norm() / kin,
        abscissa: k[root::PHI][root::XI].abs() / k[root::PHI][root::PHI],
        mode: i,
    }))
}

/// The retention's finite root stiffness at an operating point (5×5 on
/// `(v₀, ξ, w₀, β, φ₀)`; rigid elements are constraints, not in it).
pub fn root_stiffness(rotor: &Rotor, op: &Operating) -> Result<[[f64; 5]; 5]> {
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    let om = op.omega();
    Ok(rotor.retention().rows(om * om * bm.tension_root).stiffness)
}

/// The first lag mode's frequency and damping ratio over those of the rigid
/// blade as a single lag DOF about the attachment (paper Eq. 13, Fig. 9):
/// `I = A_ξξ`, `K = Ω² K_Ω,ξξ + K_ret,ξξ`, `c = C_ret,ξξ`, with the lag
/// snubber's contribution to `K` kept or left out. Returns
/// `(ω/ω_sdof, ζ/ζ_sdof)`.
pub fn lag_sdof_ratio(rotor: &Rotor, op: &Operating, include_snubber: bool, method: Method) -> Result<(f64, f64)> {
    let m = rotor.modes(op, method)?;
    let i = first_of(&m, Family::Lag).ok_or_else(|| Error::Numerical("no lag mode".into()))?;
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    let om = op.omega();
    let t0 = om * om * bm.tension_root;
    let ret = if include_snubber {
        rotor.retention().clone()
    } else {
        let mut r = crate::retention::Retention::free();
        for p in rotor.retention().parts().iter().filter(|p| !matches!(p.kind, PartKind::LagSnubber { .. })) {
            r.add(Some(&p.name), p.kind.clone())?;
        }
        r
    };
    let rows = ret.rows(t0);
    let xi = bm.layout.root()[root::XI];
    let inertia = bm.a[(xi, xi)];
    let k = om * om * bm.k_omega[(xi, xi)] + rows.stiffness[root::XI][root::XI];
    let c = rows.damping[root::XI][root::XI];
    let w = (k / inertia).sqrt();
    let zeta = c / (2.0 * (k * inertia).sqrt());
    Ok((m.frequency()[i] / w, m.damping_ratio()[i] / zeta))
}

/// rpm from rad/s.
pub fn rpm_of(omega: f64) -> f64 {
    omega * 30.0 / PI
}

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
/// `(K₀ + X K₂) x = 0` (physics.md §5), after removing the directions that
/// have no stiffness at any speed. A flexstrap's speed-dependent stiffness is
/// iterated to a fixed point.
pub fn divergence(rotor: &Rotor, collective: f64, coning: f64) -> Result<Divergence> {
    let bm = rotor.blade_matrices(collective, coning)?;
    let lay = bm.layout;
    let n = lay.n();
    let idx = lay.root();
    let tau = bm.tension_root;
    let ret = rotor.retention();
    let mut plain = crate::retention::Retention::free();
    let mut strap = crate::retention::Retention::free();
    for p in ret.parts() {
        let target = if matches!(p.kind, PartKind::Flexstrap { .. }) { &mut strap } else { &mut plain };
        target.add(Some(&p.name), p.kind.clone())?;
    }
    let r0 = plain.rows(0.0);
    let r1 = plain.rows(tau);
    let mut lin = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 {
            lin[i][j] = r1.stiffness[i][j] - r0.stiffness[i][j];
        }
    }
    let sys = crate::assembly::assemble(&bm, &ret.rows(0.0), 0.0, Method::Lagrange)?;
    let z = &sys.z;
    let zt = z.transpose();
    let k2 = zt * (&bm.k_omega + embed(&lin, idx, n)) * z;
    let has_strap = !strap.parts().is_empty();
    let mut x_old = 0.0f64;
    let mut iterations = 0;
    loop {
        let mut k5 = r0.stiffness;
        let s = strap.rows(x_old * tau).stiffness;
        for i in 0..5 {
            for j in 0..5 {
                k5[i][j] += s[i][j];
            }
        }
        let k0 = zt * (&bm.k_e + embed(&k5, idx, n)) * z;
        let (x, neutral) = smallest_divergence(&k0, &k2)?;
        if !has_strap || x.is_none() || iterations >= 200 {
            return Ok(Divergence { rpm: x.map(|x| rpm_of(x.sqrt())), neutral, iterations });
        }
        let x = x.unwrap_or(0.0);
        iterations += 1;
        if (x - x_old).abs() <= 1e-12 * x.max(1e-300) {
            return Ok(Divergence { rpm: Some(rpm_of(x.sqrt())), neutral, iterations });
        }
        x_old = x;
    }
}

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

/// Paper Eq. 15 for a rotor: the rigid-blade two-DOF divergence speed (rpm)
/// from its root springs' `k_y`, `k_ξ` (or a flexstrap's `k11`, `k22`,
/// iterated with speed), the attachment as hinge and the blade's mean mass
/// per length. `None` when Eq. 15 has no positive root or does not apply.
pub fn rigid_divergence_rpm(rotor: &Rotor) -> Result<Option<f64>> {
    let blade = rotor.blade();
    let bm = rotor.blade_matrices(0.0, 0.0)?;
    let nu = (blade.total_mass() - blade.point_masses().iter().map(|p| p.1).sum::<f64>()) / blade.length();
    for p in rotor.retention().parts() {
        match p.kind {
            PartKind::RootSprings { k_y, k_xi, .. } => {
                return Ok(rigid_divergence_2dof(nu, blade.radius(), blade.attachment(), k_y, k_xi).map(rpm_of));
            }
            PartKind::Flexstrap { length_f, ei_lag_f, .. } => {
                let mut x = 0.0f64;
                for _ in 0..200 {
                    let (k11, _, k22) = crate::retention::tension_beam(ei_lag_f, length_f, x * bm.tension_root);
                    let Some(w) = rigid_divergence_2dof(nu, blade.radius(), blade.attachment(), k11, k22) else {
                        return Ok(None);
                    };
                    if (w * w - x).abs() <= 1e-13 * w * w {
                        return Ok(Some(rpm_of(w)));
                    }
                    x = w * w;
                }
                return Ok(Some(rpm_of(x.sqrt())));
            }
            _ => {}
        }
    }
    Ok(None)
}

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
