#![allow(clippy::needless_range_loop)]
//! Root retention systems: elements, both formulations, the paper's cases.

use crate::common::{rel, FeBeam};
use approx::assert_relative_eq;
use rotormodes::analysis::{rigid_divergence_2dof, rigid_lag_sdof};
use rotormodes::retention::{tension_beam, HingeKind};
use rotormodes::retention::{Angular, Hinge, LagDamper, LagSnubber, PitchLink, Point, RootSprings, RootStiffness};
use rotormodes::{paper, Blade, Error, Family, Method, ModeCounts, Modes, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

fn op(rpm: f64) -> Operating {
    Operating::rpm(rpm)
}

fn first(m: &Modes, f: Family) -> usize {
    m.kinds.iter().position(|k| k.family == f).expect("mode of that family")
}

/// The Table 2 blade of a case made rigid: rigidities × `stiff`.
fn rigid_blade(case_ii: bool, stiff: f64, modes: ModeCounts) -> Blade {
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(case_ii);
    let e = if case_ii { paper::E_II } else { paper::E_I };
    let s = stiff.sqrt();
    Blade::from_frequencies(paper::RADIUS, e, nu, iyy, izz, wl * s, wf * s, wt * s, vec![], modes).unwrap()
}

fn add(r: &mut Retention, kind: PartKind) {
    r.add(None, kind).unwrap();
}

#[test]
fn eq13_rigid_blade_lag_frequency_and_damping() {
    // Paper Eq. 13 (with C_ξ ε_ξ², docs/theory.md §6), Case II numbers: a rigid
    // blade hinged at e_ξ, pitch held, lag snubber at lever e_ξ, damper.
    let om = 286.0 * PI / 30.0;
    let (nu, ..) = paper::table2(true);
    for k_sxi in [0.0, paper::K_SXI] {
        let mut r = Retention::free();
        add(&mut r, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: 0.0, k_theta: INF }));
        add(&mut r, PartKind::LagSnubber(LagSnubber { k_sxi, lever: paper::E_II, h: paper::H, hinge: 0.0, c: 0.0 }));
        add(
            &mut r,
            PartKind::LagDamper(LagDamper { c_xi: paper::C_XI, eps_xi: paper::EPS_XI, k: 0.0, loss_factor: 0.0 }),
        );
        let rotor = Rotor::new(rigid_blade(true, 1e6, ModeCounts::new(4, 4, 2)), r);
        let m = rotor.modes(&op(286.0), Method::Lagrange).unwrap();
        let i = first(&m, Family::Lag);
        let (w, z) = rigid_lag_sdof(om, nu, paper::RADIUS, paper::E_II, 0.0, k_sxi, paper::C_XI, paper::EPS_XI);
        assert!(rel(m.frequency()[i], w) < 1e-4, "k_sxi={k_sxi}: {} vs Eq. 13 {w}", m.frequency()[i]);
        assert!(rel(m.damping_ratio()[i], z) < 1e-4, "ζ {} vs Eq. 13 {z}", m.damping_ratio()[i]);
    }
}

#[test]
fn eq15_rigid_blade_divergence_at_389_8_rpm() {
    // Paper Eq. 15: Case I with flap and pitch held, lag restrained by k_y/4
    // and k_ξ only: 40.818 rad/s = 389.8 rpm (Table 1's data; the
    // paper: "390").
    let (nu, ..) = paper::table2(false);
    let ky = paper::K_Y_I / 4.0;
    let wdiv = rigid_divergence_2dof(nu, paper::RADIUS, paper::E_I, ky, paper::K_XI_I).unwrap();
    assert!((wdiv * 30.0 / PI - 389.8).abs() < 0.05);
    let mut r = Retention::free();
    add(
        &mut r,
        PartKind::RootSprings(RootSprings { k_y: ky, k_z: INF, k_xi: paper::K_XI_I, k_beta: INF, k_theta: INF }),
    );
    let rotor = Rotor::new(rigid_blade(false, 1e6, ModeCounts::new(4, 4, 2)), r);
    let rpm_div = wdiv * 30.0 / PI;
    // Just below: a slow, undamped lag mode; just above: a positive real root.
    let below = rotor.modes(&op(rpm_div * 0.999), Method::Lagrange).unwrap();
    assert!(below.real_roots.iter().all(|&x| x <= 0.0));
    let lag = below.frequency()[first(&below, Family::Lag)];
    assert!(lag < 0.1 * wdiv, "lag frequency {lag} should be near zero");
    let above = rotor.modes(&op(rpm_div * 1.001), Method::Lagrange).unwrap();
    assert!(above.real_roots.iter().any(|&x| x > 0.0), "{:?}", above.real_roots);
    // The zero crossing itself: ω² is linear in Ω² near it; extrapolate.
    let w1 = rotor.modes(&op(rpm_div * 0.99), Method::Lagrange).unwrap();
    let w2 = rotor.modes(&op(rpm_div * 0.995), Method::Lagrange).unwrap();
    let (f1, f2) = (w1.frequency()[first(&w1, Family::Lag)], w2.frequency()[first(&w2, Family::Lag)]);
    let (x1, x2) = ((0.99 * wdiv).powi(2), (0.995 * wdiv).powi(2));
    let x0 = x1 - f1 * f1 * (x2 - x1) / (f2 * f2 - f1 * f1);
    assert!(rel(x0.sqrt(), wdiv) < 1e-4, "crossing at {} vs Eq. 15 {wdiv}", x0.sqrt());
}

#[test]
fn eq15_free_lag_hinge_on_a_lateral_spring_still_diverges() {
    // With k_ξ = 0 the 2-DOF determinant (k_y − Ω²m)(Ω² m e r̄) − Ω⁴m²r̄² has
    // the non-trivial root Ω² = k_y e/(m(e + r̄)): our rigid limit finds it.
    let (nu, ..) = paper::table2(false);
    let ky = paper::K_Y_I / 4.0;
    let l = paper::RADIUS - paper::E_I;
    let closed = (ky * paper::E_I / (nu * l * (paper::E_I + l / 2.0))).sqrt();
    let wdiv = rigid_divergence_2dof(nu, paper::RADIUS, paper::E_I, ky, 0.0).unwrap();
    assert_relative_eq!(wdiv, closed, max_relative = 1e-12);
    let mut r = Retention::free();
    add(&mut r, PartKind::RootSprings(RootSprings { k_y: ky, k_z: INF, k_xi: 0.0, k_beta: INF, k_theta: INF }));
    let rotor = Rotor::new(rigid_blade(false, 1e6, ModeCounts::new(4, 4, 2)), r);
    let above = rotor.modes(&op(wdiv * 30.0 / PI * 1.001), Method::Lagrange).unwrap();
    assert!(above.real_roots.iter().any(|&x| x > 0.0));
    let below = rotor.modes(&op(wdiv * 30.0 / PI * 0.999), Method::Lagrange).unwrap();
    assert!(below.real_roots.iter().all(|&x| x <= 0.0));
}

#[test]
fn eq12_kinematic_couplings_with_rigid_links() {
    // Paper Eqs. 12a, 12b: with k_c = ∞ and a torsionally rigid blade the
    // first flap mode's tip pitch over root flap angle is −tan δ3; with the
    // lag snubber rigid, tip pitch over root lag angle is e/h.
    let blade = {
        let (nu, izz, iyy, wl, wf, wt) = paper::table2(true);
        Blade::from_frequencies(
            paper::RADIUS,
            paper::E_II,
            nu,
            iyy,
            izz,
            wl,
            wf,
            wt * 1e4,
            vec![],
            ModeCounts::default(),
        )
        .unwrap()
    };
    let lay = blade.layout();
    let rotor = Rotor::new(blade, Retention::free());
    for d3 in [-30.0f64, 20.0, 45.0] {
        let r =
            paper::retention("II").unwrap().with_params(&[("k_c", INF), ("delta3_deg", d3), ("k_sxi", 0.0)]).unwrap();
        let m = rotor.with_retention(r).modes(&op(286.0), Method::Lagrange).unwrap();
        let i = first(&m, Family::Flap);
        let tip = m.shape(&[m.blade().length()]);
        let beta = m.vectors[(lay.root()[3], i)];
        let ratio = tip.phi[i][0] / beta;
        assert!((ratio.re + d3.to_radians().tan()).abs() < 1e-6 && ratio.im.abs() < 1e-6, "δ3={d3}: {ratio}");
    }
    for h in [0.0508, 0.2032] {
        let r = paper::retention("II").unwrap().with_params(&[("k_sxi", INF), ("h", h)]).unwrap();
        let m = rotor.with_retention(r).modes(&op(286.0), Method::Lagrange).unwrap();
        let i = first(&m, Family::Lag);
        let tip = m.shape(&[m.blade().length()]);
        let xi = m.vectors[(lay.root()[1], i)];
        let ratio = tip.phi[i][0] / xi;
        assert!(rel(ratio.re, paper::E_II / h) < 1e-6 && ratio.im.abs() < 1e-6 * ratio.re, "h={h}: {ratio}");
    }
}

#[test]
fn pseudo_forcing_converges_to_lagrange_like_one_over_k() {
    // docs/theory.md §4: as a stiffness grows, the pseudo-forcing result
    // converges to the constrained (Lagrange) one like 1/k.
    let base = paper::case("II", ModeCounts::default(), &[]).unwrap();
    let exact = base.modes(&op(286.0), Method::Lagrange).unwrap().frequency();
    let mut last = f64::NAN;
    let mut errs = vec![];
    for k in [1e8, 1e9, 1e10, 1e11, 1e12] {
        let r = base.retention().with_params(&[("k_y", k), ("k_z", k)]).unwrap();
        let m = base.with_retention(r).modes(&op(286.0), Method::Pseudo).unwrap();
        let err = m.frequency().iter().zip(&exact).take(8).map(|(a, b)| rel(*a, *b)).fold(0.0, f64::max);
        if last.is_finite() {
            let ratio = err / last;
            assert!((0.07..0.13).contains(&ratio), "k={k:e}: error ratio {ratio} (errors {errs:?})");
        }
        errs.push(err);
        last = err;
    }
    assert!(errs[errs.len() - 1] < 1e-6, "{errs:?}");
    // An infinite stiffness is an error in pseudo-forcing, naming the way out.
    match base.modes(&op(286.0), Method::Pseudo) {
        Err(Error::Unsupported(msg)) => {
            assert!(msg.contains("lagrange") && msg.contains("root_springs"))
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn descriptor_pencil_agrees_with_null_space() {
    // docs/theory.md §4: the Eq. 3 pencil (QZ) and the null-space reduction agree
    // on the lowest twelve modes to 1e-8 up to 20 modes per family.
    for name in paper::CASES {
        for n in [4usize, 10, 20] {
            let rotor = paper::case(name, ModeCounts::new(n, n, n / 2 + 1), &[]).unwrap();
            let o = Operating { rpm: 286.0, collective_deg: 5.73, coning_deg: 2.86 };
            let a = rotor.modes(&o, Method::Lagrange).unwrap();
            let b = rotor.modes(&o, Method::Descriptor).unwrap();
            assert_eq!(a.len(), b.len(), "{name} n={n}");
            for i in 0..12 {
                let (la, lb) = (a.eigenvalues[i], b.eigenvalues[i]);
                assert!((la - lb).norm() / la.norm() < 1e-8, "{name} n={n} mode {i}: {la} vs {lb}");
            }
            assert_eq!(a.real_roots.len(), b.real_roots.len());
        }
    }
}

#[test]
fn flexstrap_matches_case_i_springs() {
    // Table 1: GJ_f/ℓ_f equals Case I's k_θ (0.3804e5, to Table 1's four
    // digits); at 286 rpm the strap's lag end stiffnesses are within 2 % of
    // Case I's k_y and k_ξ (docs/theory.md §6).
    assert!(rel(paper::GJ_F / paper::E_I, paper::K_THETA) < 2e-5);
    let blade = paper::blade(false, ModeCounts::default()).unwrap();
    let om = 286.0 * PI / 30.0;
    let t0 = om * om * blade.matrices(0.0, 0.0).unwrap().tension_root;
    let (k11, _, k22) = tension_beam(paper::EI_LAG_F, paper::E_I, t0);
    assert!(rel(k11, paper::K_Y_I) < 0.02, "k11 = {k11}");
    assert!(rel(k22, paper::K_XI_I) < 0.02, "k22 = {k22}");
    // and the strap stiffens with speed: Case III's first lag frequency rises.
    let rotor = paper::case("III", ModeCounts::default(), &[]).unwrap();
    let f = |rpm: f64| {
        let m = rotor.modes(&op(rpm), Method::Lagrange).unwrap();
        m.frequency()[first(&m, Family::Lag)]
    };
    assert!(f(200.0) < f(286.0) && f(286.0) < f(350.0));
}

#[test]
fn hinged_blade_without_offset_flaps_at_once_per_rev() {
    // w = x is an eigenfunction of a rotating hinged beam without offset:
    // the first flap frequency is exactly Ω (substitute w = x).
    let blade = Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], ModeCounts::new(4, 6, 2)).unwrap();
    let mut r = Retention::free();
    add(&mut r, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: INF, k_beta: 0.0, k_theta: INF }));
    let rotor = Rotor::new(blade, r);
    for omega in [2.0, 6.0, 12.0] {
        let m = rotor.modes(&op(omega * 30.0 / PI), Method::Lagrange).unwrap();
        assert_relative_eq!(m.frequency()[first(&m, Family::Flap)], omega, max_relative = 1e-10);
    }
}

#[test]
fn rigid_hinged_blade_classical_frequencies() {
    // Rigid blade, root rotations free about the attachment at e:
    // ω_β² = Ω²(1 + 3e/(2(R−e))), ω_ξ² = Ω² 3e/(2(R−e)) (classical rigid hinged blade, W. Johnson, Helicopter Theory, ch. 9).
    let mut r = Retention::free();
    add(&mut r, PartKind::Hinge(Hinge { at: 0.0, kind: HingeKind::Both }));
    add(&mut r, PartKind::Angular(Angular { dof: rotormodes::AngularDof::Phi, k: INF, c: 0.0, loss_factor: 0.0 }));
    let rotor = Rotor::new(rigid_blade(false, 1e8, ModeCounts::new(3, 3, 1)), r);
    let (e, l) = (paper::E_I, paper::RADIUS - paper::E_I);
    let m = rotor.modes(&op(286.0), Method::Lagrange).unwrap();
    let om = 286.0 * PI / 30.0;
    assert!(rel(m.frequency()[first(&m, Family::Flap)], om * (1.0 + 1.5 * e / l).sqrt()) < 1e-6);
    assert!(rel(m.frequency()[first(&m, Family::Lag)], om * (1.5 * e / l).sqrt()) < 1e-6);
}

#[test]
fn elastic_hinged_blade_against_fe() {
    // An independent pinned-free FE model (tests/suite/common), itself checked
    // against the exact nonrotating pinned-free values (tan βL = tanh βL:
    // ω̄ = 15.418206, 49.964862) and the rotating ω = Ω mode.
    let m = |_: f64| 100.0;
    let ei = |_: f64| 1e8;
    let l = 31.623;
    let fe0 = FeBeam { length: l, hub: 0.0, mass: &m, ei: &ei, lag: false, tip_mass: 0.0, clamped: false };
    let f = fe0.frequencies(128, 8.0);
    assert!(rel(f[0], 8.0) < 1e-7, "{}", f[0]);
    // At rest, shifted: the free rigid mode makes K singular.
    let f = fe0.frequencies_shifted(128, 0.0, 100.0);
    let scale = (1e8f64 / (100.0 * l.powi(4))).sqrt(); // ω = ω̄ √(EI/mL⁴)
    assert!(rel(f[1], 15.418206 * scale) < 1e-6 && rel(f[2], 49.964862 * scale) < 1e-6, "{:?}", &f[..3]);
    // Now the elastic flap-hinged blade with an offset, rotating.
    let hub = 3.0;
    let fe = FeBeam { length: l, hub, mass: &m, ei: &ei, lag: false, tip_mass: 0.0, clamped: false };
    let reference = fe.frequencies(128, 8.0);
    let blade =
        Blade::uniform(l + hub, hub, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], ModeCounts::new(2, 12, 1)).unwrap();
    let mut r = Retention::free();
    add(&mut r, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: INF, k_beta: 0.0, k_theta: INF }));
    let modes = Rotor::new(blade, r).modes(&op(8.0 * 30.0 / PI), Method::Lagrange).unwrap();
    let flap: Vec<f64> = modes
        .frequency()
        .into_iter()
        .zip(&modes.kinds)
        .filter(|(_, k)| k.family == Family::Flap)
        .map(|x| x.0)
        .collect();
    for i in 0..3 {
        assert!(rel(flap[i], reference[i]) < 1e-4, "flap {}: {} vs FE {}", i + 1, flap[i], reference[i]);
    }
}

#[test]
fn changing_the_retention_never_recomputes_the_blade() {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    rotor.modes(&op(286.0), Method::Lagrange).unwrap();
    assert_eq!(rotor.matrix_builds(), 1);
    for k_c in [1e4, 1e5, 1e6, 1e7] {
        let r = rotor.retention().with_params(&[("k_c", k_c)]).unwrap();
        for rpm in [100.0, 286.0, 350.0] {
            rotor.with_retention(r.clone()).modes(&op(rpm), Method::Lagrange).unwrap();
        }
    }
    assert_eq!(rotor.matrix_builds(), 1, "12 retention × speed variants, one blade build");
    rotor.modes(&Operating { rpm: 286.0, collective_deg: 5.73, coning_deg: 0.0 }, Method::Lagrange).unwrap();
    assert_eq!(rotor.matrix_builds(), 2, "a new collective is a new blade state");
}

#[test]
fn dampers_report_resolved_real_roots_only() {
    // A heavily damped lag hinge on a rigid blade has the two real roots of
    // the overdamped SDOF I λ² + c λ + K = 0 (K and c as in Eq. 13); the
    // flexible blade's real roots are converged in the basis and none lies
    // above the highest retained cantilever frequency.
    let om = 286.0 * PI / 30.0;
    let c_xi = 100.0 * paper::C_XI;
    let mut r = Retention::free();
    add(&mut r, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: 0.0, k_theta: INF }));
    add(
        &mut r,
        PartKind::LagSnubber(LagSnubber { k_sxi: paper::K_SXI, lever: paper::E_II, h: paper::H, hinge: 0.0, c: 0.0 }),
    );
    add(&mut r, PartKind::LagDamper(LagDamper { c_xi, eps_xi: paper::EPS_XI, k: 0.0, loss_factor: 0.0 }));
    let rigid = Rotor::new(rigid_blade(true, 1e8, ModeCounts::new(4, 4, 2)), r.clone());
    let m = rigid.modes(&op(286.0), Method::Lagrange).unwrap();
    let (nu, ..) = paper::table2(true);
    let (e, l) = (paper::E_II, paper::RADIUS - paper::E_II);
    let inertia = nu * l.powi(3) / 3.0;
    let k = om * om * nu * e * l * l / 2.0 + paper::K_SXI * e * e;
    let c = c_xi * paper::EPS_XI.powi(2);
    let disc = (c * c - 4.0 * k * inertia).sqrt();
    let (slow, fast) = (-2.0 * k / (c + disc), -(c + disc) / (2.0 * inertia));
    assert_eq!(m.real_roots.len(), 2, "{:?}", m.real_roots);
    assert!(
        rel(m.real_roots[1], slow) < 1e-5 && rel(m.real_roots[0], fast) < 1e-5,
        "{:?} vs {slow}, {fast}",
        m.real_roots
    );
    for name in ["I", "II", "III"] {
        let small =
            paper::case(name, ModeCounts::new(6, 6, 3), &[]).unwrap().modes(&op(286.0), Method::Lagrange).unwrap();
        let big_rotor = paper::case(name, ModeCounts::new(12, 12, 6), &[]).unwrap();
        let big = big_rotor.modes(&op(286.0), Method::Lagrange).unwrap();
        let top = big_rotor.blade().highest_retained_frequency();
        assert!(big.real_roots.iter().all(|x| x.abs() <= top));
        for x in &small.real_roots {
            assert!(
                big.real_roots.iter().any(|y| rel(*y, *x) < 0.05),
                "{name}: root {x} not converged: {:?}",
                big.real_roots
            );
        }
    }
}

#[test]
fn redundant_constraints_are_reduced_with_a_warning() {
    let mut r = Retention::clamped();
    add(&mut r, PartKind::Hinge(Hinge { at: -0.5, kind: HingeKind::Both }));
    let blade = paper::blade(false, ModeCounts::default()).unwrap();
    let m = Rotor::new(blade.clone(), r).modes(&op(286.0), Method::Lagrange).unwrap();
    let c = Rotor::new(blade, Retention::clamped()).modes(&op(286.0), Method::Lagrange).unwrap();
    assert!(m.warnings.iter().any(|w| w.contains("redundant")), "{:?}", m.warnings);
    for (a, b) in m.frequency().iter().zip(c.frequency()) {
        // The cuff term acts on the held ξ, β: no effect on the cantilever.
        assert_relative_eq!(*a, b, max_relative = 1e-10);
    }
}

#[test]
fn element_order_does_not_matter() {
    let r = paper::retention("I").unwrap();
    let mut rev = Retention::free();
    for p in r.parts().iter().rev() {
        rev.add(Some(&p.name), p.kind.clone()).unwrap();
    }
    let blade = paper::blade(false, ModeCounts::default()).unwrap();
    let a = Rotor::new(blade.clone(), r).modes(&op(286.0), Method::Lagrange).unwrap();
    let b = Rotor::new(blade, rev).modes(&op(286.0), Method::Lagrange).unwrap();
    for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
        assert!((x - y).norm() < 1e-10 * x.norm());
    }
}

#[test]
fn with_params_changes_every_part_that_shares_a_name() {
    let r = paper::retention("I").unwrap().with_params(&[("h", 0.2), ("lag_snubber.k_sxi", 1.0)]).unwrap();
    assert_eq!(r.param("lag_snubber.h").unwrap(), 0.2);
    assert_eq!(r.param("flap_snubber.h").unwrap(), 0.2);
    assert_eq!(r.param("k_sxi").unwrap(), 1.0);
    assert!(matches!(r.with_params(&[("k_nope", 1.0)]), Err(Error::UnknownName { .. })));
}

#[test]
fn bad_elements_name_the_element_and_field() {
    let bad = |kind: PartKind, field: &str| match Retention::free().add(None, kind) {
        Err(Error::InvalidValue { field: f, .. }) => {
            assert!(f.contains(field), "{f} should name {field}")
        }
        other => panic!("{other:?}"),
    };
    bad(
        PartKind::Point(Point {
            at: [f64::NAN, 0.0, 0.0],
            direction: [0.0, 1.0, 0.0],
            k: 1.0,
            c: 0.0,
            loss_factor: 0.0,
        }),
        "point.x",
    );
    bad(
        PartKind::Point(Point { at: [0.0; 3], direction: [0.0; 3], k: 1.0, c: 0.0, loss_factor: 0.0 }),
        "point.direction",
    );
    bad(
        PartKind::Point(Point { at: [0.0; 3], direction: [0.0, 1.0, 0.0], k: -1.0, c: 0.0, loss_factor: 0.0 }),
        "point.k",
    );
    bad(
        PartKind::Point(Point { at: [0.0; 3], direction: [0.0, 1.0, 0.0], k: 1.0, c: INF, loss_factor: 0.0 }),
        "point.c",
    );
    bad(PartKind::Angular(Angular { dof: rotormodes::AngularDof::Xi, k: 0.0, c: -2.0, loss_factor: 0.0 }), "angular.c");
    bad(PartKind::Hinge(Hinge { at: 0.3, kind: HingeKind::Both }), "hinge.at");
    bad(PartKind::LagDamper(LagDamper { c_xi: INF, eps_xi: 0.1, k: 0.0, loss_factor: 0.0 }), "lag_damper.c_xi");
    bad(
        PartKind::PitchLink(PitchLink { k_c: 1.0, e_theta: 0.1, delta3_deg: 90.0, hinge: 0.0 }),
        "pitch_link.delta3_deg",
    );
    let mut k = [[0.0; 5]; 5];
    k[0][1] = 1.0;
    bad(PartKind::RootStiffness(RootStiffness { k }), "root_stiffness.K");
    k[1][0] = 1.0;
    bad(PartKind::RootStiffness(RootStiffness { k }), "root_stiffness.K");
}

#[test]
fn a_flexstrap_parameter_has_the_input_files_spelling() {
    // One spelling across the builder, the input file and `with_params`:
    // Case III's flexstrap is written `length = …` and addressed
    // `flexstrap.length`; the Table-1 names (`length_f`, and
    // `flexstrap.length_f`) reach the same field.
    let r = paper::case("III", ModeCounts::default(), &[]).unwrap();
    let ret = r.retention();
    let names = ret.param_names();
    for key in ["length", "ei_lag", "ei_flap", "gj"] {
        assert!(names.contains(&format!("flexstrap.{key}")), "{names:?}");
        assert!(!names.contains(&format!("flexstrap.{key}_f")), "{names:?}");
        assert!(names.contains(&format!("{key}_f")), "{names:?}");
        assert!(r.to_toml().unwrap().contains(&format!("\n{key} = ")));
    }
    assert_eq!(ret.param_unit("flexstrap.length").unwrap(), "m");
    assert_eq!(ret.param("flexstrap.length").unwrap(), ret.param("length_f").unwrap());
    let by = |name: &str| ret.with_params(&[(name, 1.2)]).unwrap();
    assert_eq!(by("flexstrap.length"), by("length_f"));
    assert_eq!(by("flexstrap.length"), by("flexstrap.length_f"));
    assert_eq!(by("flexstrap.length").param("length_f").unwrap(), 1.2);
    assert!(matches!(ret.with_params(&[("flexstrap.lengthx", 1.0)]), Err(Error::UnknownName { .. })));
}
