//! The paper's derived quantities and rigid-blade references: coupling
//! effectiveness (Eqs. 12a, 12b), the single-DOF lag mode (Eq. 13) and the
//! two-DOF divergence speed (Eq. 15); docs/theory.md, "Derived quantities".

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::{Family, Modes};
use crate::retention::{root, Kind};
use crate::rotor::{Operating, Rotor};

use super::rpm_of;
use crate::retention::{Flexstrap, LagSnubber, PitchLink, RootSprings};

/// Rigid blade, single lag DOF about a hinge at `e` (paper Eq. 13, read
/// with `C_ξ ε_ξ²`, docs/theory.md §6): returns `(ω_ξ, ζ)` for rotor speed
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

/// The first mode of a family, if any.
pub fn first_of(m: &Modes, f: Family) -> Option<usize> {
    m.kinds.iter().position(|k| k.family == f)
}

fn pitch_link(rotor: &Rotor) -> Option<(f64, f64)> {
    rotor.retention().find::<PitchLink>().map(|(_, p)| (p.delta3_deg, p.hinge))
}

fn lag_snubber(rotor: &Rotor) -> Option<(f64, f64, f64)> {
    rotor.retention().find::<LagSnubber>().map(|(_, s)| (s.lever, s.h, s.hinge))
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
    Ok(Some(Coupling { ratio: tip.phi[i][0].norm() / kin, abscissa: restraint_ratios(rotor, op)?.0, mode: i }))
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
    Ok(Some(Coupling { ratio: tip.phi[i][0].norm() / kin, abscissa: restraint_ratios(rotor, op)?.1, mode: i }))
}

/// The retention's finite root stiffness at an operating point (5×5 on
/// `(v₀, ξ, w₀, β, φ₀)`; rigid elements are constraints, not in it).
pub fn root_stiffness(rotor: &Rotor, op: &Operating) -> Result<[[f64; 5]; 5]> {
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    let om = op.omega();
    Ok(rotor.retention().rows_on(bm.tension_root, om, op.collective(), &rotor.root_frame(op)).stiffness)
}

/// The abscissa of paper Figs. 7-8 from the finite root stiffness at `op`:
/// `(|K_φβ|/K_φφ, |K_φξ|/K_φφ)`, restraint producing pitch per unit flap
/// (lag) over restraint resisting pitch (docs/theory.md §5).
pub fn restraint_ratios(rotor: &Rotor, op: &Operating) -> Result<(f64, f64)> {
    let k = root_stiffness(rotor, op)?;
    let phi = k[root::PHI][root::PHI];
    Ok((k[root::PHI][root::BETA].abs() / phi, k[root::PHI][root::XI].abs() / phi))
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
    let t0 = om * om * (bm.tension_root + rotor.retention().inertia(&rotor.root_frame(op)).tension);
    let ret = if include_snubber { rotor.retention().clone() } else { rotor.retention().without::<LagSnubber>() };
    let rows = ret.rows_at(&crate::retention::Load {
        t0,
        omega: om,
        collective: op.collective(),
        frame: rotor.root_frame(op),
    });
    let xi = bm.layout.root()[root::XI];
    let inertia = bm.a[(xi, xi)];
    let k = om * om * bm.k_omega[(xi, xi)] + rows.stiffness[root::XI][root::XI];
    let c = rows.damping[root::XI][root::XI];
    let w = (k / inertia).sqrt();
    let zeta = c / (2.0 * (k * inertia).sqrt());
    Ok((m.frequency()[i] / w, m.damping_ratio()[i] / zeta))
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
        if let Some(s) = RootSprings::of(&p.kind) {
            return Ok(rigid_divergence_2dof(nu, blade.radius(), blade.attachment(), s.k_y, s.k_xi).map(rpm_of));
        }
        if let Some(f) = Flexstrap::of(&p.kind) {
            let mut x = 0.0f64;
            for _ in 0..200 {
                let (k11, _, k22) = crate::retention::tension_beam(f.ei_lag_f, f.length_f, x * bm.tension_root);
                let Some(w) =
                    rigid_divergence_2dof(nu, blade.radius(), blade.attachment(), k11, k22).filter(|w| w.is_finite())
                else {
                    return Ok(None);
                };
                if (w * w - x).abs() <= 1e-13 * w * w {
                    return Ok(Some(rpm_of(w)));
                }
                x = w * w;
            }
            // No fixed point: the strap stiffens with Ω² at least as fast
            // as the centrifugal softening grows, so it never diverges.
            return Ok(None);
        }
    }
    Ok(None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_numbers() {
        // The paper's Eq. 15, Case I at k_y/4: 40.818 rad/s =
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
