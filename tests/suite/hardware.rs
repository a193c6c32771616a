//! Root hardware mass (docs/theory.md §3, "Root hardware mass") against
//! closed-form rigid-blade results.

use crate::common::rel;
use rotormodes::retention::{Angular, Flexstrap, HardwareMass, Hinge};
use rotormodes::{AngularDof, Blade, Error, Family, HingeKind, Method, ModeCounts, Modes, Operating, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;
const R: f64 = 6.0;
const EA: f64 = 1.0;
const M: f64 = 10.0;
const RPM: f64 = 300.0;

/// A uniform blade made rigid (bending and torsion rigidities 1e11), with a
/// small section inertia `(i_yy, i_zz)`.
fn rigid_blade(i_yy: f64, i_zz: f64) -> Blade {
    Blade::uniform(R, EA, M, i_yy, i_zz, 1e11, 1e11, 1e11, vec![], ModeCounts::new(4, 4, 2)).unwrap()
}

fn omega() -> f64 {
    RPM * PI / 30.0
}

fn family(m: &Modes, f: Family) -> Vec<f64> {
    (0..m.kinds.len()).filter(|&i| m.kinds[i].family == f).map(|i| m.frequency()[i]).collect()
}

fn hinged(at: f64, hw: Option<HardwareMass>) -> Retention {
    let mut r = Retention::free();
    r.add(None, Hinge { at, kind: HingeKind::Both }).unwrap();
    r.add(None, Angular { dof: AngularDof::Phi, k: INF, c: 0.0, loss_factor: 0.0 }).unwrap();
    if let Some(hw) = hw {
        r.add(None, hw).unwrap();
    }
    r
}

/// First and second moments about radius `e` of the uniform blade from
/// `EA` to `R` (mass per length `M`).
fn blade_moments(e: f64) -> (f64, f64) {
    let (a, b) = (EA - e, R - e);
    (M * (b * b - a * a) / 2.0, M * (b.powi(3) - a.powi(3)) / 3.0)
}

#[test]
fn hinged_rigid_blade_with_cuff_mass_flap_and_lag_closed_form() {
    // A rigid blade on a flap-and-lag hinge at radius e, pitch held, with a
    // cuff mass m_h at radius r_h > e and rotary inertia J about its centre.
    // W. Johnson, Helicopter Theory (1980), ch. 9 (rigid flapping with hinge
    // offset, rigid lag): ν_β² = 1 + e S/I_β, ν_ζ² = e S/I_ζ, with S, I the
    // first and second mass moments about the hinge of everything outboard of
    // it. A rigid body of principal inertia J tilted out of the plane by β
    // about a horizontal axis adds J_zz − J_xx to the centrifugal flap moment
    // (its rotational energy ½Ω²(J_zz cos²β + J_xx sin²β)) and J_yy to I_β;
    // lag about a vertical axis adds J_zz to I_ζ and no centrifugal moment.
    let ell = 0.6;
    let e = EA - ell;
    let (xh, mh, j) = (-0.3, 15.0, [0.2, 0.5, 0.6]);
    let rh = EA + xh;
    let hw = HardwareMass { at: [xh, 0.0, 0.0], mass: mh, inertia: j };
    let rotor = Rotor::new(rigid_blade(1e-6, 1e-6), hinged(-ell, Some(hw)));
    let m = rotor.modes(&Operating::rpm(RPM), Method::Lagrange).unwrap();
    let (sb, ib) = blade_moments(e);
    let s = sb + mh * (rh - e);
    let i = ib + mh * (rh - e).powi(2);
    let om = omega();
    let flap = (om * om * (i + e * s + j[2] - j[0]) / (i + j[1])).sqrt();
    let lag = (om * om * e * s / (i + j[2])).sqrt();
    let (f, l) = (family(&m, Family::Flap)[0], family(&m, Family::Lag)[0]);
    assert!(rel(f, flap) < 1e-6, "flap {f} vs Johnson {flap}");
    assert!(rel(l, lag) < 1e-6, "lag {l} vs Johnson {lag}");
    // Without the tension increment on the cuff (the mass's m Ω² r_h acting
    // through the cuff's ℓ) the lag frequency would be off by far more.
    let wrong = (om * om * (e * s - mh * rh * ell) / (i + j[2])).sqrt();
    assert!(rel(wrong, lag) > 1e-2);
}

#[test]
fn a_point_mass_at_the_hinge_changes_nothing() {
    // At r_h = e a point mass has S = I = 0 about the hinge (Johnson, ch. 9):
    // every frequency is the bare blade's.
    let ell = 0.6;
    let bare = Rotor::new(rigid_blade(1e-3, 2e-3), hinged(-ell, None));
    let hw = HardwareMass { at: [-ell, 0.0, 0.0], mass: 40.0, inertia: [0.0; 3] };
    let with = bare.with_retention(hinged(-ell, Some(hw)));
    for rpm in [0.0, 150.0, RPM] {
        let (a, b) = (
            bare.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap(),
            with.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap(),
        );
        assert_eq!(a.frequency().len(), b.frequency().len());
        for (x, y) in a.frequency().iter().zip(b.frequency()) {
            assert!((x - y).abs() <= 1e-9 * x.max(1.0), "rpm {rpm}: {x} vs {y}");
        }
    }
}

#[test]
fn rotary_inertia_on_a_pitch_spring_feathering_frequency() {
    // Rigid feathering about the x axis on a pitch spring k_θ: the propeller
    // moment of a body of principal inertias (J_xx, J_yy, J_zz) is
    // Ω²(J_zz − J_yy)θ, so ω² = (k_θ + Ω² ΔJ)/I_θ with ΔJ, I_θ summed over the
    // hardware and the blade sections (∫(I_zz − I_yy), ∫I_p). For a flat
    // plate in the plane of rotation J_zz = J_xx + J_yy (perpendicular axes)
    // and ω² = k_θ/I_θ + Ω²: Johnson, Helicopter Theory (1980), ch. 9, rigid
    // pitch motion, ν_θ² = 1 + ω₀²/Ω².
    let (biy, biz) = (1e-5, 3e-5);
    let blade = rigid_blade(biy, biz);
    let k = 4.0e3;
    let om = omega();
    for j in [[0.8, 0.3, 1.1], [0.8, 0.5, 0.6]] {
        // Everything held but pitch.
        let mut r = Retention::free();
        r.add(None, Hinge { at: 0.0, kind: HingeKind::Both }).unwrap();
        for dof in [AngularDof::Xi, AngularDof::Beta] {
            r.add(None, Angular { dof, k: INF, c: 0.0, loss_factor: 0.0 }).unwrap();
        }
        r.add(None, Angular { dof: AngularDof::Phi, k, c: 0.0, loss_factor: 0.0 }).unwrap();
        r.add(None, HardwareMass { at: [0.0, 0.0, 0.0], mass: 3.0, inertia: j }).unwrap();
        let m = Rotor::new(blade.clone(), r).modes(&Operating::rpm(RPM), Method::Lagrange).unwrap();
        let l = R - EA;
        let i_t = j[0] + (biy + biz) * l;
        let dj = j[2] - j[1] + (biz - biy) * l;
        let want = ((k + om * om * dj) / i_t).sqrt();
        let got = family(&m, Family::Torsion)[0];
        assert!(rel(got, want) < 1e-6, "J = {j:?}: {got} vs {want}");
    }
}

/// End stiffnesses of a massless beam under tension `t` clamped at the far
/// end: `EI u'''' − T u'' = 0` (e.g. Bisplinghoff, Ashley & Halfman; the
/// classical tension-beam solution), `k = √(T/EI)`, `a = kℓ`.
fn strap(ei: f64, len: f64, t: f64) -> [[f64; 2]; 2] {
    let k = (t / ei).sqrt();
    let a = k * len;
    let d = a * a.sinh() - 2.0 * (a.cosh() - 1.0);
    let k11 = ei * k.powi(3) * a.sinh() / d;
    let k12 = -ei * k * k * (a.cosh() - 1.0) / d;
    let k22 = ei * k * (a * a.cosh() - a.sinh()) / d;
    [[k11, k12], [k12, k22]]
}

/// Roots `ω` of the 2-DOF `det(K − ω² M) = 0`, ascending.
fn two_dof(k: [[f64; 2]; 2], m: [[f64; 2]; 2]) -> [f64; 2] {
    let a = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let b = -(k[0][0] * m[1][1] + k[1][1] * m[0][0] - k[0][1] * m[1][0] - k[1][0] * m[0][1]);
    let c = k[0][0] * k[1][1] - k[0][1] * k[1][0];
    let disc = (b * b - 4.0 * a * c).sqrt();
    [((-b - disc) / (2.0 * a)).sqrt(), ((-b + disc) / (2.0 * a)).sqrt()]
}

#[test]
fn flexstrap_carries_the_hardware_mass_centrifugal_force() {
    // A rigid blade on a flexstrap (hub to attachment, ℓ = e_a) with a cuff
    // mass m_h at x_h on the root body. The strap carries
    // T₀ = Ω²(∫m r dr + m_h(e_a + x_h)); the blade and the mass move rigidly
    // with (w₀, β) in flap and (v₀, ξ) in lag: mass matrices from their
    // moments about the attachment, centrifugal stiffness from the blade's
    // tension ½∫T(s)β² ds and the mass's own m_h Ω² x_h (e_a + x_h) β², the
    // in-plane softening −½Ω²∫m v² for lag.
    let (ei_lag, ei_flap, gj) = (4.0e5, 1.2e5, 5.0e4);
    let (xh, mh) = (-0.4, 25.0);
    let fs = Flexstrap { length_f: EA, ei_lag_f: ei_lag, ei_flap_f: ei_flap, gj_f: gj, ea: f64::INFINITY };
    let mut r = Retention::free();
    r.add(None, fs).unwrap();
    r.add(None, HardwareMass { at: [xh, 0.0, 0.0], mass: mh, inertia: [0.0; 3] }).unwrap();
    let m = Rotor::new(rigid_blade(1e-6, 1e-6), r).modes(&Operating::rpm(RPM), Method::Lagrange).unwrap();
    let om = omega();
    let l = R - EA;
    let (mb, sa, ia) = (M * l, M * l * l / 2.0, M * l.powi(3) / 3.0);
    let mass = [[mb + mh, sa + mh * xh], [sa + mh * xh, ia + mh * xh * xh]];
    let t_int = om * om * M * (EA * l * l / 2.0 + l.powi(3) / 3.0);
    let own = om * om * mh * xh * (EA + xh);
    let check = |t0: f64| -> ([f64; 2], [f64; 2]) {
        let f = strap(ei_flap, EA, t0);
        let kf = [[f[0][0], f[0][1]], [f[1][0], f[1][1] + t_int + own]];
        let g = strap(ei_lag, EA, t0);
        let w2 = om * om;
        let kl = [
            [g[0][0] - w2 * mass[0][0], g[0][1] - w2 * mass[0][1]],
            [g[1][0] - w2 * mass[1][0], g[1][1] + t_int + own - w2 * mass[1][1]],
        ];
        (two_dof(kf, mass), two_dof(kl, mass))
    };
    let t0 = om * om * (M * (EA * l + l * l / 2.0) + mh * (EA + xh));
    let (flap, lag) = check(t0);
    let (gf, gl) = (family(&m, Family::Flap), family(&m, Family::Lag));
    // Tolerance: the blade's residual flexibility, (ω/ω_elastic)² ≈ 4e-6
    // here (a stiffer blade runs into round-off instead).
    for k in 0..2 {
        assert!(rel(gf[k], flap[k]) < 1e-5, "flap {k}: {} vs {}", gf[k], flap[k]);
        assert!(rel(gl[k], lag[k]) < 1e-5, "lag {k}: {} vs {}", gl[k], lag[k]);
    }
    // The strap's tension without the mass's m_h Ω²(e_a + x_h) gives other
    // frequencies, by far more than the tolerance.
    let (flap0, _) = check(om * om * M * (EA * l + l * l / 2.0));
    assert!(rel(flap0[0], flap[0]) > 1e-3, "{} vs {}", flap0[0], flap[0]);
}

#[test]
fn negative_mass_or_inertia_is_a_typed_error_naming_the_field() {
    let mut r = Retention::free();
    let e = r.add(Some("cuff"), HardwareMass { at: [0.0; 3], mass: -1.0, inertia: [0.0; 3] }).unwrap_err();
    assert!(matches!(e, Error::InvalidValue { .. }), "{e:?}");
    assert!(e.to_string().contains("cuff.mass") && e.to_string().contains("-1"), "{e}");
    let e = r.add(Some("cuff"), HardwareMass { at: [0.0; 3], mass: 1.0, inertia: [0.1, -0.2, 0.0] }).unwrap_err();
    assert!(e.to_string().contains("cuff.i_yy") && e.to_string().contains("-0.2"), "{e}");
    let e = r.add(Some("cuff"), HardwareMass { at: [f64::NAN, 0.0, 0.0], mass: 1.0, inertia: [0.0; 3] }).unwrap_err();
    assert!(e.to_string().contains("cuff.x"), "{e}");
}

#[test]
fn offset_hardware_coned_the_two_constraint_formulations_agree() {
    // The hardware's blocks enter A, B, C before the constraints are
    // applied: the null-space path and the descriptor pencil (paper Eq. 3,
    // QZ) must give the same roots with an offset, rotary mass on a coned,
    // pitched, hinged blade (gyroscopic terms present).
    let mut r = hinged(-0.5, Some(HardwareMass { at: [-0.2, 0.05, -0.04], mass: 12.0, inertia: [0.3, 0.4, 0.6] }));
    r.add(None, HardwareMass { at: [-0.45, -0.03, 0.02], mass: 3.0, inertia: [0.0, 0.1, 0.1] }).unwrap();
    let rotor =
        Rotor::new(Blade::uniform(R, EA, M, 0.01, 0.1, 2e5, 4e6, 5e4, vec![], ModeCounts::new(4, 4, 2)).unwrap(), r);
    let op = Operating { rpm: RPM, collective_deg: 6.0, coning_deg: 4.0 };
    let a = rotor.modes(&op, Method::Lagrange).unwrap();
    let b = rotor.modes(&op, Method::Descriptor).unwrap();
    let (fa, fb) = (a.frequency(), b.frequency());
    for k in 0..8 {
        assert!(rel(fa[k], fb[k]) < 1e-8, "mode {k}: {} vs {}", fa[k], fb[k]);
    }
}

#[test]
fn divergence_with_hardware_matches_the_rigid_lag_closed_form() {
    // A rigid blade on a lag spring k_ξ at the attachment (translations and
    // flap, pitch held) with a heavy mass m at x < 0 on the root body. The
    // rigid lag stiffness about the attachment is
    // k_ξ + Ω²(M e_a L²/2 + m x e_a): the blade's tension term less its
    // in-plane softening, ∫T ds − ∫m s² ds = M e_a L²/2 (uniform M), and for
    // the mass its own m x (e_a + x) less m x². It vanishes at
    // Ω_d² = k_ξ / (−M e_a L²/2 − m x e_a); `divergence` finds it directly
    // (K₀ + Ω²K₂ singular), and the solve has a positive real root above it
    // (near it the root is below the static-root threshold of docs/theory.md §5).
    let (k_xi, mh, xh) = (2.0e4, 300.0, -0.8);
    let mut r = Retention::free();
    r.add(None, rotormodes::retention::RootSprings { k_y: INF, k_z: INF, k_xi, k_beta: INF, k_theta: INF }).unwrap();
    r.add(None, HardwareMass { at: [xh, 0.0, 0.0], mass: mh, inertia: [0.0; 3] }).unwrap();
    let rotor = Rotor::new(rigid_blade(1e-6, 1e-6), r);
    let l = R - EA;
    let want = (k_xi / (-M * EA * l * l / 2.0 - mh * xh * EA)).sqrt() * 30.0 / PI;
    let d = rotormodes::analysis::divergence(&rotor, 0.0, 0.0).unwrap().rpm.expect("diverges");
    assert!(rel(d, want) < 1e-6, "{d} vs closed form {want}");
    let below = rotor.modes(&Operating::rpm(d * 0.9), Method::Lagrange).unwrap();
    let above = rotor.modes(&Operating::rpm(d * 1.2), Method::Lagrange).unwrap();
    assert!(below.is_stable(), "{:?}", below.real_roots);
    assert!(!above.is_stable() && above.real_roots.iter().any(|&x| x > 0.0), "{:?}", above.real_roots);
}
