//! Ground resonance (docs/theory.md §7): the blade's first moments, the
//! rigid-blade limit of the modal model, the decoupled multiblade groups,
//! the modal truncation against the untruncated blade, and bad input.
//! The Coleman band, Deutsch's criterion and the Floquet check run in
//! tests/test_ground_resonance.py (release build, many solves).

use approx::assert_relative_eq;
use rotormodes::blade::clamped_free_roots;
use rotormodes::ground_resonance::{fixed_frame, BladeModel, GrKind, GroundResonance, Hub};
use rotormodes::retention::{Angular, RootSprings};
use rotormodes::{paper, AngularDof, Blade, Error, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

/// A uniform blade (R = 6 m, hinge at the attachment e = 0.3 m, 10 kg/m)
/// with a lag hinge only: flap and pitch held, an angular lag damper `c`.
fn hinged(ei_lag: f64, modes: ModeCounts, c: f64) -> Rotor {
    let blade = Blade::uniform(6.0, 0.3, 10.0, 0.01, 0.1, 1e9, ei_lag, 1e9, vec![], modes).unwrap();
    let mut r = Retention::free();
    r.add(None, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: INF, k_theta: INF }))
        .unwrap();
    r.add(None, PartKind::Angular(Angular { dof: AngularDof::Xi, k: 0.0, c, loss_factor: 0.0 })).unwrap();
    Rotor::new(blade, r)
}

#[test]
fn first_moments_match_closed_forms() {
    // ∫₀ᴸ m φ_n ds = 2 m σ_n / β_n for the clamped-free modes normalized to
    // ∫ φ² = L, with σ_n = (cosh β_nL + cos β_nL)/(sinh β_nL + sin β_nL)
    // (Blevins, Formulas for Natural Frequency and Mode Shape, Table 8-1:
    // the first mode's 0.7830 L); FV_1 = 1 and FV_2 = s give m L and m L²/2;
    // a point mass M at s₀ adds M·FV_j(s₀).
    let (r, e, m, mp, s0) = (6.0, 0.5, 12.0, 3.0, 4.0);
    let len = r - e;
    let modes = ModeCounts::new(4, 3, 2);
    let bare = Blade::uniform(r, e, m, 0.01, 0.1, 1e6, 2e6, 1e5, vec![], modes).unwrap();
    let (fv, fw) = bare.first_moments();
    assert_eq!((fv.len(), fw.len()), (6, 5));
    assert_relative_eq!(fv[0], m * len, max_relative = 1e-12);
    assert_relative_eq!(fv[1], m * len * len / 2.0, max_relative = 1e-12);
    assert_relative_eq!(fw[1], m * len * len / 2.0, max_relative = 1e-12);
    let roots = clamped_free_roots(4);
    for (n, &bl) in roots.iter().enumerate() {
        let sigma = (bl.cosh() + bl.cos()) / (bl.sinh() + bl.sin());
        let exact = 2.0 * m * sigma * len / bl;
        assert_relative_eq!(fv[2 + n], exact, max_relative = 1e-9);
        if n < 3 {
            assert_relative_eq!(fw[2 + n], exact, max_relative = 1e-9);
        }
    }
    assert_relative_eq!(fv[2] / (m * len), 0.7830, epsilon = 5e-5);
    let tipped = Blade::uniform(r, e, m, 0.01, 0.1, 1e6, 2e6, 1e5, vec![(s0, mp)], modes).unwrap();
    let (fv2, _) = tipped.first_moments();
    let b = tipped.basis_at(s0);
    for j in 0..fv.len() {
        assert_relative_eq!(fv2[j], fv[j] + mp * b.v[0][j], max_relative = 1e-12, epsilon = 1e-12);
    }
}

#[test]
fn stiff_blade_modal_model_is_the_rigid_lagging_blade() {
    // Coleman & Feingold (NACA Report 1351): a rigid blade on a lag hinge at
    // e has ν² = e S_b / I_b, here with S_b = m L²/2 and I_b = m L³/3 about
    // the hinge; its hub coupling is S_b, its damping C_ζ / I_b. The modal
    // model is mass-normalized, so s_t² = S_b²/I_b and k = ν²Ω².
    let (e, m, len) = (0.3, 10.0, 5.7f64);
    let (sb, ib) = (m * len * len / 2.0, m * len.powi(3) / 3.0);
    let c = 900.0;
    let rotor = hinged(1e12, ModeCounts::new(3, 1, 1), c);
    let gr = GroundResonance::new(rotor, 4, Hub::new(500.0, 400.0, 2e5, 1e5, 0.0, 0.0).unwrap(), 1).unwrap();
    let rpm = 300.0;
    let om = rpm * PI / 30.0;
    let b = gr.blade_model(rpm).unwrap();
    assert_eq!(b.names, vec!["lag 1".to_string()]);
    assert_relative_eq!(b.mass[(0, 0)], 1.0, max_relative = 1e-12);
    assert_relative_eq!(b.stiffness[(0, 0)] / (om * om), e * sb / ib, max_relative = 1e-6);
    assert_relative_eq!(b.s_t[0] * b.s_t[0], sb * sb / ib, max_relative = 1e-6);
    assert_relative_eq!(b.damping[(0, 0)], c / ib, max_relative = 1e-6);
    assert_eq!(b.s_r[0], 0.0);
    assert!(b.imag_fraction[0] < 1e-9, "{:?}", b.imag_fraction);
    assert_relative_eq!(b.blade_mass, m * len, max_relative = 1e-12);
    assert_eq!(gr.hub_masses(), (500.0 + 4.0 * m * len, 400.0 + 4.0 * m * len));
}

#[test]
fn root_hardware_joins_the_rigid_lagging_blade_and_the_hub() {
    // Coleman & Feingold (NACA Report 1351) with a point mass M on the root
    // body at x from the lag hinge (at the attachment e): it lags with the
    // blade, so S = S_b + M x, I = I_b + M x² + I_zz (its own inertia), the
    // centrifugal hinge moment Ω² e S gives ν² = e S / I, the hub coupling
    // is S (s_t² = S²/I, mass-normalized) and the mass moves with the hub.
    let (e, m, len) = (0.3, 10.0, 5.7f64);
    let (mh, x, izz) = (6.0, 0.25, 0.04);
    let (sb, ib) = (m * len * len / 2.0 + mh * x, m * len.powi(3) / 3.0 + mh * x * x + izz);
    let c = 900.0;
    let mut rotor = hinged(1e12, ModeCounts::new(3, 1, 1), c);
    let mut r = rotor.retention().clone();
    r.add(
        Some("bracket"),
        PartKind::Mass(rotormodes::retention::HardwareMass { at: [x, 0.0, 0.0], mass: mh, inertia: [0.0, 0.0, izz] }),
    )
    .unwrap();
    rotor = rotor.with_retention(r);
    let gr = GroundResonance::new(rotor, 4, Hub::new(500.0, 400.0, 2e5, 1e5, 0.0, 0.0).unwrap(), 1).unwrap();
    let rpm = 300.0;
    let om = rpm * PI / 30.0;
    let b = gr.blade_model(rpm).unwrap();
    assert_relative_eq!(b.stiffness[(0, 0)] / (om * om), e * sb / ib, max_relative = 1e-6);
    assert_relative_eq!(b.s_t[0] * b.s_t[0], sb * sb / ib, max_relative = 1e-6);
    assert_relative_eq!(b.damping[(0, 0)], c / ib, max_relative = 1e-6);
    assert_relative_eq!(b.blade_mass, m * len + mh, max_relative = 1e-12);
}

#[test]
fn decoupled_groups_keep_the_isolated_blades_roots() {
    // Multiblade coordinates (Coleman & Feingold; Johnson, Helicopter
    // Theory, "Mechanical instability"): the collective and differential
    // groups exert no in-plane hub force, so their roots are the isolated
    // blade's own, λ; a cyclic group of harmonic n ≥ 2 exerts none either and
    // appears in the fixed frame at λ ± i nΩ. The reference is the blade
    // solve itself (`Rotor::modes`), Case II with its lag damper, on an
    // anisotropic damped hub.
    let rotor = paper::case("II", ModeCounts::default(), &[]).unwrap();
    let rpm = 286.0;
    let om = rpm * PI / 30.0;
    let m = rotor.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap();
    let lag = m.kinds.iter().position(|k| k.to_string() == "lag 1").unwrap();
    let lam = m.eigenvalues[lag];
    assert!(lam.re < -1.0, "Case II's damper damps the lag mode: {lam}");
    let hub = Hub::new(2000.0, 1500.0, 1.0e6, 0.6e6, 2.0e4, 1.5e4).unwrap();
    for n_blades in [4, 5] {
        let gr = GroundResonance::new(rotor.clone(), n_blades, hub, 1).unwrap();
        let modes = gr.modes(rpm).unwrap();
        assert_eq!(modes.modes.len(), 2 + n_blades);
        let of = |k: GrKind| modes.modes.iter().filter(move |x| x.kind == k);
        let coll: Vec<_> = of(GrKind::CollectiveLag).collect();
        assert_eq!(coll.len(), 1);
        assert_relative_eq!(coll[0].eigenvalue.re, lam.re, max_relative = 1e-9);
        assert_relative_eq!(coll[0].eigenvalue.im, lam.im, max_relative = 1e-9);
        let react: Vec<_> = of(GrKind::ReactionlessLag).collect();
        assert_eq!(react.len(), n_blades - 3);
        for r in &react {
            assert_relative_eq!(r.real_part(), lam.re, max_relative = 1e-9);
            let expect = match (n_blades, r.harmonic) {
                (4, 2) => lam.im,
                (5, 2) if r.label.contains("progressing") => lam.im + 2.0 * om,
                (5, 2) => (lam.im - 2.0 * om).abs(),
                _ => panic!("unexpected {}", r.label),
            };
            assert_relative_eq!(r.frequency(), expect, max_relative = 1e-9);
        }
        // The hub-coupled group: hub x, hub y, regressing and progressing lag.
        for k in [GrKind::HubX, GrKind::HubY, GrKind::RegressingLag, GrKind::ProgressingLag] {
            assert_eq!(of(k).count(), 1, "{k} in {:?}", modes.modes.iter().map(|m| &m.label).collect::<Vec<_>>());
        }
    }
}

#[test]
fn all_lag_modes_reproduce_the_untruncated_blade() {
    // An undamped, unconed blade at zero pitch with only lag elements: its
    // in-plane coordinates are an invariant subspace, so its real lag modes
    // span exactly the blade's in-plane motion and the modal model with all
    // of them gives the fixed-frame roots of the untruncated blade (every
    // coordinate, docs/theory.md §7) to round-off; the flap and torsion
    // coordinates of the untruncated model carry no first moment and only
    // add decoupled roots.
    let rotor = hinged(2e5, ModeCounts::new(3, 1, 1), 0.0);
    let rpm = 250.0;
    let hub = Hub::new(500.0, 300.0, 2.0e5, 1.0e5, 3.0e3, 1.0e3).unwrap();
    let gr = GroundResonance::new(rotor.clone(), 4, hub, 4).unwrap();
    let modal = gr.modes(rpm).unwrap();
    let full = BladeModel::full(&rotor, &Operating::rpm(rpm), Method::Lagrange).unwrap();
    let reference = fixed_frame(&full, &hub, 4, rpm).unwrap();
    assert_eq!(modal.modes.len(), 2 + 4 * 4);
    for m in &modal.modes {
        let best = reference.modes.iter().map(|r| (r.eigenvalue - m.eigenvalue).norm()).fold(INF, f64::min);
        assert!(best <= 1e-8 * m.eigenvalue.norm(), "{}: {} off by {best:.3e}", m.label, m.eigenvalue);
    }
    // Fewer modes converge to it: the regressing lag root of 1, 2, 3 modes
    // approaches the all-modes (untruncated) one monotonically.
    let reg = |s: &rotormodes::ground_resonance::GrModes| {
        s.modes.iter().find(|m| m.kind == GrKind::RegressingLag && m.blade_mode == 1).unwrap().eigenvalue
    };
    let exact = reg(&modal);
    let err: Vec<f64> = (1..=3usize)
        .map(|k| {
            let s = GroundResonance::new(rotor.clone(), 4, hub, k).unwrap().modes(rpm).unwrap();
            (reg(&s) - exact).norm() / exact.norm()
        })
        .collect();
    assert!(err[0] > 1e-5 && err[1] < err[0] && err[2] < err[1], "{err:?}");
}

#[test]
fn bad_input_names_the_field_and_value() {
    let rotor = paper::case("II", ModeCounts::default(), &[]).unwrap();
    let hub = Hub::new(2000.0, 1500.0, 1.0e6, 0.6e6, 2.0e4, 1.5e4).unwrap();
    let msg = |e: Error| e.to_string();
    let e = msg(GroundResonance::new(rotor.clone(), 2, hub, 1).unwrap_err());
    assert!(e.contains("`blades`") && e.contains(": 2 "), "{e}");
    let e = msg(GroundResonance::new(rotor.clone(), 4, hub, 0).unwrap_err());
    assert!(e.contains("`blade_modes`") && e.contains(": 0 "), "{e}");
    let e = msg(Hub::new(-1.0, 1.0, 1.0, 1.0, 0.0, 0.0).unwrap_err());
    assert!(e.contains("`hub.m_x`") && e.contains("-1"), "{e}");
    let e = msg(Hub::new(1.0, 1.0, 1.0, f64::NAN, 0.0, 0.0).unwrap_err());
    assert!(e.contains("`hub.k_y`") && e.contains("NaN"), "{e}");
    let e = msg(Hub::from_pairs(&[("m_x", 1.0), ("m_y", 1.0), ("k_x", 1.0)]).unwrap_err());
    assert!(e.contains("`hub.k_y`") && e.contains("missing"), "{e}");
    let e = msg(Hub::from_pairs(&[("m_x", 1.0), ("mass", 1.0)]).unwrap_err());
    assert!(e.contains("hub key `mass`") && e.contains("m_x, m_y"), "{e}");
    // Dampers default to 0.
    let h = Hub::from_pairs(&[("m_x", 1.0), ("m_y", 2.0), ("k_x", 3.0), ("k_y", 4.0)]).unwrap();
    assert_eq!((h.c_x, h.c_y), (0.0, 0.0));
    // TOML: the key and its line.
    let e = msg(Hub::from_toml("[hub]\nm_x = 2000.0\nm_y = -5.0\nk_x = 1e6\nk_y = 1e6\n").unwrap_err());
    assert!(e.contains("hub.m_y") && e.contains("line 3") && e.contains("-5"), "{e}");
    let e = msg(Hub::from_toml("[hub]\nm_x = \"heavy\"\n").unwrap_err());
    assert!(e.contains("hub.m_x") && e.contains("line 2") && e.contains("string"), "{e}");
    let e = msg(Hub::from_toml("[hubb]\nm_x = 1.0\n").unwrap_err());
    assert!(e.contains("`hubb`"), "{e}");
    let t = Hub::from_toml(&hub.to_toml()).unwrap();
    assert_eq!(t, hub);
    // Speeds, blade modes, margin, parameter.
    let gr = GroundResonance::new(rotor.clone(), 4, hub, 1).unwrap();
    let e = msg(gr.coleman(&[0.0, 100.0, 50.0]).unwrap_err());
    assert!(e.contains("`rpm[2]`") && e.contains("50"), "{e}");
    let e = msg(gr.modes(-3.0).unwrap_err());
    assert!(e.contains("`rpm`") && e.contains("-3"), "{e}");
    let e = msg(GroundResonance::new(rotor.clone(), 4, hub, 50).unwrap().modes(286.0).unwrap_err());
    assert!(e.contains("`blade_modes`") && e.contains("50"), "{e}");
    let e = msg(gr.required_lag_damping(0.0, 400.0, 1.5, "c_xi", 11).unwrap_err());
    assert!(e.contains("`margin`") && e.contains("1.5"), "{e}");
    let e = msg(gr.required_lag_damping(300.0, 200.0, 0.0, "c_xi", 11).unwrap_err());
    assert!(e.contains("`rpm.hi`") && e.contains("200"), "{e}");
    let e = msg(gr.required_lag_damping(0.0, 400.0, 0.0, "c_zeta", 11).unwrap_err());
    assert!(e.contains("`c_zeta`") && e.contains("c_xi"), "{e}");
}

/// The shipped bearingless example on a soft hub: its flap and lag modes
/// veer near 245 rpm, where the lowest two blade modes exchange character.
fn bearingless_on_a_soft_hub() -> GroundResonance {
    let rotor = Rotor::from_toml(include_str!("../../python/rotormodes/examples/bearingless.toml")).unwrap();
    let hub = Hub::new(300.0, 300.0, 5.0e4, 5.0e4, 500.0, 500.0).unwrap();
    GroundResonance::new(rotor, 4, hub, 1).unwrap()
}

/// The modal model of the blade modes `keep` of `m` only.
fn only(m: &BladeModel, keep: &[usize]) -> BladeModel {
    let n = keep.len();
    let pick = |x: &faer::Mat<f64>| faer::Mat::<f64>::from_fn(n, n, |i, j| x[(keep[i], keep[j])]);
    BladeModel {
        mass: pick(&m.mass),
        damping: pick(&m.damping),
        stiffness: pick(&m.stiffness),
        s_r: keep.iter().map(|&i| m.s_r[i]).collect(),
        s_t: keep.iter().map(|&i| m.s_t[i]).collect(),
        roots: keep.iter().map(|&i| m.roots[i]).collect(),
        names: keep.iter().map(|&i| m.names[i].clone()).collect(),
        imag_fraction: keep.iter().map(|&i| m.imag_fraction[i]).collect(),
        ..m.clone()
    }
}

#[test]
fn the_blade_modes_follow_a_flap_lag_veer() {
    // The converged multiblade model keeps every blade mode below 3/rev
    // (docs/theory.md §7, "Blade modes"). Through the veer (the unstable
    // band at 355-395 rpm included), over a range that starts below the
    // veer (200-450 rpm) and one that starts past it (250-450 rpm), the
    // model with one set of blade modes over the range (lag 1, and flap 1
    // that couples with it) gives the least damping ratio of the hub and
    // lag modes of the converged model to 5e-5, where the lag-dominated
    // mode alone is off by more than 5e-3 (measured 6.8e-3, at 330 rpm).
    let gr = bearingless_on_a_soft_hub();
    let (collective_deg, coning_deg) = gr.operating();
    // The least damping ratio of the modes that are not the blades' own
    // flap modes (the hub's and the lag modes, where ground resonance is).
    let least = |m: &BladeModel, rpm: f64| -> f64 {
        let s = fixed_frame(m, &gr.hub(), 4, rpm).unwrap();
        s.modes
            .iter()
            .filter(|x| x.label.contains("hub") || x.label.contains("lag"))
            .map(|x| x.damping_ratio())
            .fold(INF, f64::min)
    };
    for start in [200.0, 250.0] {
        let rpms: Vec<f64> = (0..=25).map(|i| 200.0 + 10.0 * i as f64).filter(|&r| r >= start).collect();
        let fixed = gr.over(&rpms).unwrap();
        let (mut worst, mut worst_one) = (0.0f64, 0.0f64);
        for &rpm in &rpms {
            let op = Operating { rpm, collective_deg, coning_deg };
            let model = fixed.blade_model(rpm).unwrap();
            assert!(model.names.iter().any(|n| n == "flap 1"), "{rpm}: {:?}", model.names);
            let (_, freqs) = BladeModel::count_for(gr.rotor(), &op, Method::Lagrange, 1).unwrap();
            let below = freqs.iter().filter(|&&f| f < 3.0 * op.omega()).count();
            let conv = BladeModel::lowest(gr.rotor(), &op, Method::Lagrange, below).unwrap();
            let z_conv = least(&conv, rpm);
            worst = worst.max((least(&model, rpm) - z_conv).abs());
            // The lag-dominated mode alone (the choice by family).
            let lag = (0..model.len()).find(|&j| model.names[j].starts_with("lag")).unwrap();
            worst_one = worst_one.max((least(&only(&model, &[lag]), rpm) - z_conv).abs());
        }
        eprintln!("from {start} rpm: least damping ratio |Δ| {worst:.2e} to the converged model, {worst_one:.2e} with the lag mode alone");
        assert!(worst < 5e-5, "{start}: {worst:e}");
        assert!(worst_one > 5e-3, "{start}: {worst_one:e}");
    }
}
