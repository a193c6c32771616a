//! The loads of one blade section (docs/theory.md §9, "Section loads"):
//! quasi-steady strip theory in the section's plane, from its position,
//! velocity, orientation and pitch, with uniform induced inflow.

use super::Scalar;

/// What the section sees, in the rotating hub axes (`x` radial, `y` lead,
/// `z` up): all generic so a [`super::Dual`] carries the derivatives.
#[derive(Debug, Clone, Copy)]
pub struct SectionState<T> {
    /// Position from the rotor centre (m).
    pub r: [T; 3],
    /// Velocity relative to the rotating axes (m/s).
    pub rdot: [T; 3],
    /// Unit lead direction of the unpitched section `t̂` (in its plane,
    /// normal to the deflected blade axis).
    pub t: [T; 3],
    /// Unit normal of the unpitched section `n̂` (up).
    pub n: [T; 3],
    /// Section pitch `ϑ` (rad, nose up) from `t̂` about the blade axis.
    pub pitch: T,
    /// Induced inflow ratio `λ = v_i/(ΩR)` (down through the disc positive).
    pub inflow: T,
}

/// The constants of the section's loads.
#[derive(Debug, Clone, Copy)]
pub struct SectionData {
    /// Rotor speed `Ω` (rad/s).
    pub omega: f64,
    /// Rotor radius `R` (m), the scale of the inflow.
    pub radius: f64,
    /// `½ρ c a` (kg/m² · m / rad).
    pub lift: f64,
    /// `½ρ c c_d0`.
    pub drag: f64,
}

/// The force per unit span (N/m) on the section in hub axes, and the
/// velocities `(U_T, U_P)` it comes from.
#[derive(Debug, Clone, Copy)]
pub struct SectionLoads<T> {
    /// Force per length (N/m), hub axes.
    pub force: [T; 3],
    /// Tangential velocity `U_T` (m/s, from ahead).
    pub ut: T,
    /// Perpendicular velocity `U_P` (m/s, down through the section).
    pub up: T,
}

fn dot<T: Scalar>(a: &[T; 3], b: &[T; 3]) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The section's loads: air velocity relative to the section
/// `W = −λΩR ẑ − (Ω ẑ × r + ṙ)`, `U_T = −W·t̂`, `U_P = −W·n̂`,
/// `φ = atan2(U_P, U_T)`, lift `L = ½ρacU²(ϑ − φ)` normal to the relative
/// wind in the section's plane, drag `D = ½ρc c_d0 U²` along it:
/// `F = [(−L U_P − D U_T) t̂ + (L U_T − D U_P) n̂]/U`. The air's velocity
/// along the blade axis is ignored (strip theory).
pub fn loads<T: Scalar>(st: &SectionState<T>, data: &SectionData) -> SectionLoads<T> {
    let om = data.omega;
    let [rx, ry, _] = st.r;
    let vs = [st.rdot[0] - ry * om, st.rdot[1] + rx * om, st.rdot[2]];
    let vi = st.inflow * (om * data.radius);
    let w = [-vs[0], -vs[1], -vi - vs[2]];
    let ut = -dot(&w, &st.t);
    let up = -dot(&w, &st.n);
    let u2 = ut * ut + up * up;
    let u = u2.sqrt();
    let phi = up.atan2(ut);
    let lift = u2 * (st.pitch - phi) * data.lift;
    let drag = u2 * data.drag;
    let ft = (-(lift * up) - drag * ut) / u;
    let fn_ = (lift * ut - drag * up) / u;
    let force = std::array::from_fn(|i| ft * st.t[i] + fn_ * st.n[i]);
    SectionLoads { force, ut, up }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_angle_limit_is_the_classical_strip_theory() {
        // Unconed, undeflected section at radius r: U_T = Ωr, U_P = λΩR.
        // Classical linear theory (W. Johnson, Helicopter Theory, §5.1):
        // F_z ≈ ½ρac(θU_T² − U_P U_T), F_x ≈ −(½ρac(θU_T U_P − U_P²) + ½ρc c_d0 U_T²)
        // (in-plane, against the rotation), to second order in U_P/U_T.
        let data =
            SectionData { omega: 30.0, radius: 6.0, lift: 0.5 * 1.225 * 0.4 * 5.7, drag: 0.5 * 1.225 * 0.4 * 0.01 };
        let (r, theta, lam) = (4.0, 0.08, 0.05);
        let st = SectionState {
            r: [r, 0.0, 0.0],
            rdot: [0.0; 3],
            t: [0.0, 1.0, 0.0],
            n: [0.0, 0.0, 1.0],
            pitch: theta,
            inflow: lam,
        };
        let l = loads(&st, &data);
        let (ut, up) = (data.omega * r, lam * data.omega * data.radius);
        assert!((l.ut - ut).abs() < 1e-12 && (l.up - up).abs() < 1e-12);
        let fz = data.lift * (theta * ut * ut - up * ut);
        let fy = -(data.lift * (theta * ut * up - up * up) + data.drag * ut * ut);
        let eps = (up / ut).powi(2);
        assert!((l.force[2] - fz).abs() < 2.0 * eps * fz.abs(), "{} {fz}", l.force[2]);
        assert!((l.force[1] - fy).abs() < 2.0 * eps * fz.abs(), "{} {fy}", l.force[1]);
        assert_eq!(l.force[0], 0.0);
    }
}
