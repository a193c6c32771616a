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
        / (2.0
            * omega
            * (nu * l.powi(3) / 3.0 * (e * nu * l * l / 2.0 + k / (omega * omega))).sqrt());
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
    let x = if b >= 0.0 {
        (b + disc) / (2.0 * a)
    } else {
        2.0 * c / (disc - b)
    };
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
