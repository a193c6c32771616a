#![allow(clippy::needless_range_loop)]
//! Blade model and solver against published values and closed forms.

use crate::common::{log_slope, rel, FeBeam};
use approx::assert_relative_eq;
use rotormodes::{paper, Blade, Family, Method, ModeCounts, Operating, Retention, Rotor, Sections};
use std::f64::consts::PI;

/// Bir's uniform blade (AIAA 2009-1035, Table 3a): L = 31.623 m, m = 100,
/// EI_flap = 1e8, EI_lag = 1e9, GJ = 1e5, so rad/s equal λ, ω̄.
fn bir(modes: ModeCounts) -> Blade {
    Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], modes).unwrap()
}

fn rpm(omega: f64) -> Operating {
    Operating::rpm(omega * 30.0 / PI)
}

fn family(m: &rotormodes::Modes, f: Family) -> Vec<f64> {
    m.frequency().into_iter().zip(&m.kinds).filter(|(_, k)| k.family == f).map(|(w, _)| w).collect()
}

// Wright, Smith, Thresher & Wang, J. Appl. Mech. 49 (1982), as tabulated by
// Bir (AIAA 2009-1035, Table 3a).
const WRIGHT_1: [f64; 13] =
    [3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 7.3604, 8.2996, 9.2568, 10.2257, 11.2023, 12.1843, 13.1702];
const WRIGHT_2: [f64; 13] = [
    22.0345, 22.1810, 22.6149, 23.3203, 24.2734, 25.4461, 26.8091, 28.3341, 29.9954, 31.7705, 33.6404, 35.5890, 37.6031,
];

#[test]
fn rotating_cantilever_flap_matches_wright_1982() {
    let rotor = Rotor::new(bir(ModeCounts::new(2, 12, 1)), Retention::clamped());
    for lam in 0..13 {
        let m = rotor.modes(&rpm(lam as f64), Method::Lagrange).unwrap();
        let f = family(&m, Family::Flap);
        assert!(rel(f[0], WRIGHT_1[lam]) < 1e-4, "λ={lam}: flap 1 {} vs {}", f[0], WRIGHT_1[lam]);
        assert!(rel(f[1], WRIGHT_2[lam]) < 1e-4, "λ={lam}: flap 2 {} vs {}", f[1], WRIGHT_2[lam]);
    }
}

#[test]
fn fe_reference_matches_wright_1982() {
    // The independent FE model used for convergence rates, checked first.
    let m = |_: f64| 100.0;
    let ei = |_: f64| 1e8;
    let fe = FeBeam { length: 31.623, hub: 0.0, mass: &m, ei: &ei, lag: false, tip_mass: 0.0, clamped: true };
    for lam in [0usize, 6, 12] {
        let f = fe.frequencies(64, lam as f64);
        assert!(rel(f[0], WRIGHT_1[lam]) < 1e-5, "{} vs {}", f[0], WRIGHT_1[lam]);
        assert!(rel(f[1], WRIGHT_2[lam]) < 2e-5, "{} vs {}", f[1], WRIGHT_2[lam]);
    }
}

#[test]
fn bending_error_falls_at_least_like_n_to_minus_4() {
    // Paper Fig. 4's convergence study, on Bir's blade at λ = 12 with a hub
    // offset (root shear is what the cantilever basis converges slowly on).
    let hub = 3.0;
    let m = |_: f64| 100.0;
    let ei = |_: f64| 1e8;
    let fe = FeBeam { length: 31.623, hub, mass: &m, ei: &ei, lag: false, tip_mass: 0.0, clamped: true };
    let reference = fe.frequencies(128, 12.0);
    let ns = [6usize, 8, 10, 12, 16];
    let mut err = vec![];
    for &n in &ns {
        let blade = Blade::uniform(31.623 + hub, hub, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], ModeCounts::new(1, n, 1))
            .unwrap();
        let modes = Rotor::new(blade, Retention::clamped()).modes(&rpm(12.0), Method::Lagrange).unwrap();
        let f = family(&modes, Family::Flap);
        err.push((0..2).map(|i| rel(f[i], reference[i])).fold(0.0, f64::max));
        eprintln!("n = {n:2}: worst error of flap 1-2 {:.3e}", err[err.len() - 1]);
    }
    let nf: Vec<f64> = ns.iter().map(|&n| n as f64).collect();
    let slope = log_slope(&nf, &err);
    assert!(slope < -4.0, "convergence slope {slope}, errors {err:?}");
    assert!(err[err.len() - 1] < 1e-5, "errors {err:?}");
}

#[test]
fn lag_is_flap_minus_omega_squared() {
    // Same stiffness in both directions, no offset: ω_lag² = ω_flap² − Ω²
    // exactly: the lag equation is the flap one with the −Ω²m v² term added
    // (docs/theory.md §2, "Energies").
    let blade = Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e8, 1e8, 1e5, vec![], ModeCounts::new(8, 8, 1)).unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    for omega in [2.0, 6.0, 10.0] {
        let m = rotor.modes(&rpm(omega), Method::Lagrange).unwrap();
        let (l, f) = (family(&m, Family::Lag), family(&m, Family::Flap));
        for i in 0..4 {
            assert_relative_eq!(l[i] * l[i], f[i] * f[i] - omega * omega, max_relative = 1e-10);
        }
    }
}

#[test]
fn lag_matches_pybmodes_sample_03() {
    // pybmodes sample case 03: Bir's blade at Ω = 6 rad/s, lag 1 = 11.4207,
    // lag 2 = 71.0796 rad/s.
    let m =
        Rotor::new(bir(ModeCounts::new(10, 2, 1)), Retention::clamped()).modes(&rpm(6.0), Method::Lagrange).unwrap();
    let l = family(&m, Family::Lag);
    assert!(rel(l[0], 11.4207) < 2e-5, "{}", l[0]);
    assert!(rel(l[1], 71.0796) < 2e-5, "{}", l[1]);
}

#[test]
fn torsion_with_propeller_moment() {
    // ω_t² = ω_t0² + Ω²(I_zz − I_yy)/(I_zz + I_yy) mode by mode; for the
    // paper's Case I sections (Table 2) the factor is 0.90907.
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(false);
    assert_relative_eq!((izz - iyy) / (izz + iyy), 0.90907, max_relative = 1e-5);
    let blade =
        Blade::from_frequencies(6.096, 1.6383, nu, iyy, izz, wl, wf, wt, vec![], ModeCounts::new(2, 2, 3)).unwrap();
    let (_, _, t0) = blade.cantilever_frequencies();
    let rotor = Rotor::new(blade, Retention::clamped());
    let omega = 40.0;
    let m = rotor.modes(&rpm(omega), Method::Lagrange).unwrap();
    let t = family(&m, Family::Torsion);
    for i in 0..3 {
        assert_relative_eq!(
            t[i] * t[i],
            t0[i] * t0[i] + omega * omega * (izz - iyy) / (izz + iyy),
            max_relative = 1e-10
        );
    }
}

#[test]
fn cantilever_frequencies_closed_form_and_table_2() {
    // Uniform closed form: (β_n L)² √(EI/mL⁴), β_n L the roots of
    // cos β cosh β = −1 (Blevins, Table 8-1) — to 1e-8 relative.
    let b = bir(ModeCounts::new(5, 5, 3));
    let (l, f, t) = b.cantilever_frequencies();
    let roots = [1.8751040687, 4.6940911330, 7.8547574382, 10.9955407349, 14.1371683910];
    let scale = |ei: f64| (ei / (100.0 * 31.623f64.powi(4))).sqrt();
    for i in 0..5 {
        assert_relative_eq!(f[i], roots[i] * roots[i] * scale(1e8), max_relative = 1e-8);
        assert_relative_eq!(l[i], roots[i] * roots[i] * scale(1e9), max_relative = 1e-8);
    }
    for i in 0..3 {
        assert_relative_eq!(
            t[i],
            (2 * i + 1) as f64 * PI / (2.0 * 31.623) * (1e5f64 / 2.0).sqrt(),
            max_relative = 1e-12
        );
    }
    // Paper Table 2: modes 2-5 of each family from the first, to 2e-3
    // (Table 2 rounds to 4 digits).
    for case_ii in [false, true] {
        let blade = paper::blade(case_ii, ModeCounts::new(5, 5, 5)).unwrap();
        let (l, f, t) = blade.cantilever_frequencies();
        let (tl, tf, tt) = paper::table2_frequencies(case_ii);
        for i in 1..5 {
            assert!(rel(l[i], tl[i]) < 2e-3, "case II={case_ii} lag {}: {} vs {}", i + 1, l[i], tl[i]);
            assert!(rel(f[i], tf[i]) < 2e-3, "flap {}: {} vs {}", i + 1, f[i], tf[i]);
            assert!(rel(t[i], tt[i]) < 2e-3, "torsion {}: {} vs {}", i + 1, t[i], tt[i]);
        }
        // and the first by construction
        assert!(rel(l[0], tl[0]) < 1e-12 && rel(f[0], tf[0]) < 1e-12 && rel(t[0], tt[0]) < 1e-12);
    }
}

#[test]
fn tapered_blade_cantilever_modes_converge_to_fe() {
    // Non-uniform blade: Galerkin cantilever frequencies against the
    // independent FE model (256 elements) at rest.
    let len = 10.0;
    let mass = |s: f64| 20.0 - 1.2 * s;
    let ei = |s: f64| 4e6 * (1.0 - 0.06 * s);
    let fe = FeBeam { length: len, hub: 0.0, mass: &mass, ei: &ei, lag: false, tip_mass: 0.0, clamped: true };
    let reference = fe.frequencies(256, 0.0);
    let span: Vec<f64> = (0..=10).map(|i| i as f64).collect();
    let col = |f: &dyn Fn(f64) -> f64| span.iter().map(|&s| f(s)).collect::<Vec<f64>>();
    let sections = Sections {
        mass: col(&mass),
        i_yy: vec![0.01; 11],
        i_zz: vec![0.2; 11],
        ei_flap: col(&ei),
        ei_lag: col(&|s| 10.0 * ei(s)),
        gj: vec![1e5; 11],
        twist_deg: vec![0.0; 11],
        span: span.clone(),
    };
    let blade = Blade::new(len, 0.0, sections, vec![], ModeCounts::new(4, 6, 2)).unwrap();
    let (_, f, _) = blade.cantilever_frequencies();
    for i in 0..6 {
        assert!(rel(f[i], reference[i]) < 1e-7, "mode {}: {} vs FE {}", i + 1, f[i], reference[i]);
    }
}

#[test]
fn tip_mass_matches_bir_2010_table_5() {
    // Bir, NREL/CP-500-47953 (2010), Table 5: tip mass = blade mass, flap 1
    // and 2 (rad/s), 3-4 printed digits.
    let table = [
        (0.0, 1.557, 16.25),
        (1.0, 1.902, 16.76),
        (2.0, 2.670, 18.19),
        (4.0, 4.543, 23.03),
        (6.0, 6.509, 29.29),
        (8.0, 8.495, 36.21),
        (10.0, 10.49, 43.45),
        (12.0, 12.48, 50.86),
    ];
    let l = 31.623;
    let blade = Blade::uniform(l, 0.0, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![(l, 100.0 * l)], ModeCounts::new(2, 10, 1))
        .unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    for (omega, f1, f2) in table {
        let f = family(&rotor.modes(&rpm(omega), Method::Lagrange).unwrap(), Family::Flap);
        assert!(rel(f[0], f1) < 5e-4, "Ω={omega}: {} vs {f1}", f[0]);
        assert!(rel(f[1], f2) < 5e-4, "Ω={omega}: {} vs {f2}", f[1]);
    }
}

#[test]
fn conservative_system_has_zero_damping_and_coning_makes_complex_shapes() {
    // A conservative, non-gyroscopic system has purely imaginary roots;
    // coning adds the Coriolis (gyroscopic) term, coupling v and w 90° out
    // of phase (paper Figs. 6a-c), while still conserving energy.
    let rotor = Rotor::new(bir(ModeCounts::new(6, 6, 3)), Retention::clamped());
    let m = rotor.modes(&rpm(8.0), Method::Lagrange).unwrap();
    assert!(m.damping_ratio().iter().all(|z| z.abs() < 1e-12), "{:?}", m.damping_ratio());
    let imag_max = |m: &rotormodes::Modes| {
        let s = m.shape(&[31.623]);
        (0..m.len()).map(|k| s.v[k][0].im.abs().max(s.w[k][0].im.abs())).fold(0.0, f64::max)
    };
    assert!(imag_max(&m) < 1e-12);
    let coned = rotor
        .modes(&Operating { rpm: 8.0 * 30.0 / PI, collective_deg: 0.0, coning_deg: 5.0 }, Method::Lagrange)
        .unwrap();
    assert!(coned.damping_ratio().iter().all(|z| z.abs() < 1e-10));
    assert!(imag_max(&coned) > 1e-3, "coned shapes should be complex");
}

#[test]
fn collective_turns_modes_but_not_the_spectrum_at_rest() {
    // At Ω = 0 a uniform blade's spectrum is independent of pitch (the
    // bending stiffness tensor only rotates); at 90° flap and lag swap.
    let rotor = Rotor::new(bir(ModeCounts::new(5, 5, 2)), Retention::clamped());
    let at = |deg: f64| Operating { rpm: 0.0, collective_deg: deg, coning_deg: 0.0 };
    let base = rotor.modes(&at(0.0), Method::Lagrange).unwrap();
    for deg in [17.0, 45.0, 90.0] {
        let m = rotor.modes(&at(deg), Method::Lagrange).unwrap();
        for (a, b) in m.frequency().iter().zip(base.frequency()) {
            assert_relative_eq!(*a, b, max_relative = 1e-10);
        }
    }
    let m90 = rotor.modes(&at(90.0), Method::Lagrange).unwrap();
    assert_eq!(base.kinds[0].family, Family::Flap);
    assert_eq!(m90.kinds[0].family, Family::Lag, "at 90° the soft direction is in-plane");
    // and the swapped blade at 0° is the same system
    let swapped =
        Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e9, 1e8, 1e5, vec![], ModeCounts::new(5, 5, 2)).unwrap();
    let s = Rotor::new(swapped, Retention::clamped()).modes(&rpm(4.0), Method::Lagrange).unwrap();
    let r90 = rotor
        .modes(&Operating { rpm: 4.0 * 30.0 / PI, collective_deg: 90.0, coning_deg: 0.0 }, Method::Lagrange)
        .unwrap();
    // Rotating, only the bending parts swap; compare the bending-dominated modes.
    let bend = |m: &rotormodes::Modes| {
        m.frequency()
            .into_iter()
            .zip(&m.kinds)
            .filter(|(_, k)| k.family != Family::Torsion)
            .map(|x| x.0)
            .collect::<Vec<_>>()
    };
    for (a, b) in bend(&s).iter().zip(bend(&r90)) {
        assert_relative_eq!(*a, b, max_relative = 1e-9);
    }
}

#[test]
fn free_root_rigid_body_modes_are_reported_as_zero_roots() {
    // A free blade at rest has five rigid-body DOFs: ten zero roots.
    let rotor = Rotor::new(bir(ModeCounts::new(4, 4, 2)), Retention::free());
    let m = rotor.modes(&Operating::rpm(0.0), Method::Lagrange).unwrap();
    assert_eq!(m.n_zero_roots, 10);
    assert!(m.frequency().iter().all(|&w| w > 1.0));
}

#[test]
fn bad_inputs_are_typed_errors() {
    use rotormodes::Error;
    let ok = |m: f64, ei: f64, modes: ModeCounts| Blade::uniform(6.0, 1.0, m, 0.01, 0.1, ei, ei, 1e4, vec![], modes);
    assert!(
        matches!(ok(-1.0, 1e5, ModeCounts::default()), Err(Error::InvalidValue { ref field, .. }) if field == "mass[0]")
    );
    assert!(matches!(ok(f64::NAN, 1e5, ModeCounts::default()), Err(Error::InvalidValue { .. })));
    assert!(
        matches!(ok(1.0, 0.0, ModeCounts::default()), Err(Error::InvalidValue { ref field, .. }) if field == "ei_flap[0]")
    );
    assert!(
        matches!(ok(1.0, 1e5, ModeCounts::new(0, 4, 2)), Err(Error::InvalidValue { ref field, .. }) if field == "modes.lag")
    );
    assert!(matches!(
        Blade::uniform(6.0, 7.0, 1.0, 0.01, 0.1, 1e5, 1e5, 1e4, vec![], ModeCounts::default()),
        Err(Error::InvalidValue { ref field, .. }) if field == "attachment"
    ));
    let mut s = Sections::uniform(5.0, 1.0, 0.01, 0.1, 1e5, 1e5, 1e4);
    s.span = vec![0.0, 3.0, 2.0, 5.0];
    for c in [&mut s.mass, &mut s.i_yy, &mut s.i_zz, &mut s.ei_flap, &mut s.ei_lag, &mut s.gj, &mut s.twist_deg] {
        let v = c[0];
        *c = vec![v; 4];
    }
    assert!(
        matches!(Blade::new(6.0, 1.0, s.clone(), vec![], ModeCounts::default()), Err(Error::InvalidValue { ref field, .. }) if field == "span[2]")
    );
    s.span = vec![0.0, 2.0, 3.0, 5.0];
    s.gj.pop();
    assert!(
        matches!(Blade::new(6.0, 1.0, s, vec![], ModeCounts::default()), Err(Error::LengthMismatch { ref field, .. }) if field == "gj")
    );
    let rotor = Rotor::new(bir(ModeCounts::default()), Retention::clamped());
    assert!(
        matches!(rotor.modes(&Operating::rpm(-1.0), Method::Lagrange), Err(Error::InvalidValue { ref field, .. }) if field == "rpm")
    );
    assert!(matches!(rotor.modes(&Operating::rpm(f64::INFINITY), Method::Lagrange), Err(Error::InvalidValue { .. })));
}
