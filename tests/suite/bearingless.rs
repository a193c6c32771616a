#![allow(clippy::needless_range_loop)]
//! Bearingless-root features: stability flags, elastomeric (complex)
//! stiffness and snubber damping (docs/theory.md §3-5).

use faer::c64;
use rotormodes::retention::{Angular, AngularDof, FlapSnubber, LagDamper, LagSnubber, Point, RootSprings};
use rotormodes::{paper, Blade, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

/// The Case I Table 2 blade made rigid: rigidities × `stiff`.
fn rigid_blade(stiff: f64, modes: ModeCounts) -> Blade {
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(false);
    let s = stiff.sqrt();
    Blade::from_frequencies(paper::RADIUS, paper::E_I, nu, iyy, izz, wl * s, wf * s, wt * s, vec![], modes).unwrap()
}

fn rpm_to_omega(rpm: f64) -> f64 {
    rpm * PI / 30.0
}

// ---------------------------------------------------------------- stability

#[test]
fn rigid_blade_in_plane_divergence_is_flagged_at_the_closed_form_speed() {
    // A rigid uniform blade (mass per length ν, length L, attachment e) on a
    // lag translation spring k_y and an angular spring k_ξ, flap and pitch
    // held. With v = v₀ + ξs the energies of docs/theory.md §2 give the
    // static stiffness (M = νL, r = L/2, X = Ω²)
    //   [[k_y − XM, −XMr], [−XMr, k_ξ + XMer]],
    // singular where −M²r(e+r)X² + M(k_y e r − k_ξ)X + k_y k_ξ = 0
    // (the classical two-degree-of-freedom in-plane divergence).
    let (nu, ..) = paper::table2(false);
    let (l, e) = (paper::RADIUS - paper::E_I, paper::E_I);
    let (k_y, k_xi) = (paper::K_Y_I / 4.0, paper::K_XI_I);
    let (m, r) = (nu * l, l / 2.0);
    let (a, b, c) = (m * m * r * (e + r), m * (k_y * e * r - k_xi), k_y * k_xi);
    let x = (b + (b * b + 4.0 * a * c).sqrt()) / (2.0 * a);
    let rpm_div = x.sqrt() * 30.0 / PI;

    let mut ret = Retention::free();
    let springs = RootSprings { k_y, k_z: INF, k_xi, k_beta: INF, k_theta: INF };
    ret.add(None, PartKind::RootSprings(springs)).unwrap();
    let rotor = Rotor::new(rigid_blade(1e6, ModeCounts::new(2, 2, 1)), ret);
    let below = rotor.modes(&Operating::rpm(rpm_div * 0.99), Method::Lagrange).unwrap();
    let above = rotor.modes(&Operating::rpm(rpm_div * 1.01), Method::Lagrange).unwrap();
    assert!(below.is_stable(), "{}", below.table());
    assert!(below.divergent_roots().is_empty());
    assert!(!above.is_stable(), "{}", above.table());
    assert_eq!(above.divergent_roots().len(), 1);
    // The oscillatory modes stay neutrally stable: the divergence is static.
    assert!(above.stable().iter().all(|&s| s));
    let dir = &above.divergent_directions()[0];
    assert!(dir.starts_with("lag (root "), "{dir}");
    let t = above.table();
    assert!(t.contains("unstable: static divergence") && t.contains(dir.as_str()), "{t}");
}

#[test]
fn case_i_soft_in_plane_spring_diverges_in_lag_beyond_its_speed() {
    // Case I with k_y/4 diverges in plane near 412 rpm; a rigid blade on the
    // same k_y, k_ξ (closed form of the test above) diverges at a similar
    // speed. Below and above it, with a 10 % margin for the elastic blade
    // and the snubber/pitch-link coupling.
    let rotor = paper::case("I", ModeCounts::new(6, 6, 3), &[("k_y", paper::K_Y_I / 4.0)]).unwrap();
    let below = rotor.modes(&Operating::rpm(370.0), Method::Lagrange).unwrap();
    let above = rotor.modes(&Operating::rpm(455.0), Method::Lagrange).unwrap();
    assert!(below.divergent_roots().is_empty(), "{}", below.table());
    assert!(!above.is_stable());
    let dirs = above.divergent_directions();
    assert_eq!(dirs.len(), 1, "{}", above.table());
    assert!(dirs[0].starts_with("lag"), "{}", dirs[0]);
    // The descriptor (QZ) path flags the same root.
    let qz = rotor.modes(&Operating::rpm(455.0), Method::Descriptor).unwrap();
    let (r1, r2) = (above.divergent_roots()[0], qz.divergent_roots()[0]);
    assert!((r1 - r2).abs() < 1e-6 * r1, "{r1} vs {r2}");
}

#[test]
fn coned_special_case_has_a_symmetric_real_pair_in_lag() {
    // Case I-special (hinge on the axis, no lag spring) coned 5.73° at 286 rpm
    // is statically unstable in lag. Undamped (B = Ω G skew), its spectrum is
    // Hamiltonian: a positive real root comes with its negative.
    let rotor = paper::case("I-special", ModeCounts::new(6, 6, 3), &[]).unwrap();
    let o = Operating { rpm: 286.0, collective_deg: 0.0, coning_deg: 5.73 };
    let m = rotor.modes(&o, Method::Lagrange).unwrap();
    assert!(!m.is_stable(), "{}", m.table());
    let div = m.divergent_roots();
    assert_eq!(div.len(), 1, "{:?}", m.real_roots);
    let r = div[0];
    assert!(m.real_roots.iter().any(|&x| (x + r).abs() < 1e-6 * r), "{:?}", m.real_roots);
    assert!(m.divergent_directions()[0].starts_with("lag"), "{:?}", m.divergent_directions());
    // The rate is a small fraction of Ω (a slow static divergence).
    assert!(r > 0.0 && r < 0.2 * rpm_to_omega(286.0));
}

#[test]
fn a_stable_case_is_flagged_stable() {
    // Case II at its operating speed (the paper's Table 3 case: all modes
    // damped or neutral, no positive real root).
    let rotor = paper::case("II", ModeCounts::new(6, 6, 3), &[]).unwrap();
    let m = rotor.modes(&Operating::rpm(paper::RPM), Method::Lagrange).unwrap();
    assert!(m.is_stable(), "{}", m.table());
    assert!(m.stable().iter().all(|&s| s));
    assert!(!m.table().contains("unstable"));
}

// ---------------------------------------------------------------- elastomers

/// All root DOFs held except the lag angle `ξ`, which carries `extra`.
fn lag_only(extra: PartKind) -> Retention {
    let mut ret = Retention::free();
    let springs = RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: INF, k_theta: INF };
    ret.add(None, PartKind::RootSprings(springs)).unwrap();
    ret.add(None, extra).unwrap();
    ret
}

/// `I_ξ = ν L³ / 3`: the rigid uniform blade's moment of inertia about the
/// attachment (no rotation, so no centrifugal terms).
fn rigid_lag_inertia() -> f64 {
    let (nu, ..) = paper::table2(false);
    nu * (paper::RADIUS - paper::E_I).powi(3) / 3.0
}

#[test]
fn one_dof_elastomer_matches_the_complex_stiffness_closed_form() {
    // λ² I + k(1 + iη) = 0 (hysteretic damping): λ = i √(k/I) √(1 + iη),
    // ζ = −Re λ/|λ| = sin(½ atan η).
    let (k, eta) = (paper::K_XI_I, 0.2);
    let ang = Angular { dof: AngularDof::Xi, k, c: 0.0, loss_factor: eta };
    let rotor = Rotor::new(rigid_blade(1e8, ModeCounts::new(3, 3, 2)), lag_only(PartKind::Angular(ang)));
    let m = rotor.modes_checked(&Operating::rpm(0.0), Method::Lagrange).unwrap();
    let i = rigid_lag_inertia();
    let want = c64::new(0.0, 1.0) * (c64::new(k / i, 0.0) * c64::new(1.0, eta)).sqrt();
    let got = m.eigenvalues[0];
    assert!((got - want).norm() < 1e-6 * want.norm(), "{got} vs {want}");
    assert!((m.damping_ratio()[0] - (0.5 * eta.atan()).sin()).abs() < 1e-6);
    assert!(m.is_stable());
    // One root per mode: no mirror kept.
    assert_eq!(m.len(), rotor.modes(&Operating::rpm(0.0), Method::Lagrange).unwrap().len());
    // The QZ path does not take complex stiffness: a typed error.
    let e = rotor.modes(&Operating::rpm(0.0), Method::Descriptor).unwrap_err();
    assert!(e.to_string().contains("loss_factor"), "{e}");
}

#[test]
fn elastomeric_lag_damper_and_snubber_damping_match_the_one_dof_closed_form() {
    // A lag damper (0, ε, 0) along x with a parallel elastomer k(1 + iη) and
    // viscous c_ξ: λ² I + λ c_ξ ε² + k ε²(1 + iη) = 0 on ξ (rate ε² on ξ,
    // paper Eq. 13's lever). Roots by the quadratic formula.
    let (c, eps, k, eta) = (2.0e4, 0.127, 3.0e7, 0.15);
    let i = rigid_lag_inertia();
    let damper = LagDamper { c_xi: c, eps_xi: eps, k, loss_factor: eta };
    let rotor = Rotor::new(rigid_blade(1e8, ModeCounts::new(3, 3, 2)), lag_only(PartKind::LagDamper(damper)));
    let m = rotor.modes_checked(&Operating::rpm(0.0), Method::Lagrange).unwrap();
    let (bq, cq) = (c * eps * eps / i, c64::new(k * eps * eps / i, k * eps * eps * eta / i));
    let disc = (c64::new(bq * bq, 0.0) - cq * 4.0).sqrt();
    let roots = [(-disc - bq) * 0.5, (disc - bq) * 0.5];
    let want = roots.into_iter().find(|r| r.im > 0.0).unwrap();
    assert!((m.eigenvalues[0] - want).norm() < 1e-6 * want.norm(), "{} vs {want}", m.eigenvalues[0]);

    // A lag snubber at lever ℓ (h = 0) with viscous rate c along y: rate
    // c ℓ² on ξ; with an angular spring K: λ² I + λ c ℓ² + K = 0.
    let (kk, lever, cs) = (paper::K_XI_I, 0.3, 5.0e4);
    let mut ret = Retention::free();
    let springs = RootSprings { k_y: INF, k_z: INF, k_xi: kk, k_beta: INF, k_theta: INF };
    ret.add(None, PartKind::RootSprings(springs)).unwrap();
    ret.add(None, PartKind::LagSnubber(LagSnubber { k_sxi: 0.0, lever, h: 0.0, hinge: 0.0, c: cs })).unwrap();
    let m = Rotor::new(rigid_blade(1e8, ModeCounts::new(3, 3, 2)), ret)
        .modes_checked(&Operating::rpm(0.0), Method::Lagrange)
        .unwrap();
    let (wn, zeta) = ((kk / i).sqrt(), cs * lever * lever / (2.0 * (kk * i).sqrt()));
    assert!((m.frequency()[0] - wn).abs() < 1e-6 * wn);
    assert!((m.damping_ratio()[0] - zeta).abs() < 1e-6 * zeta);
}

#[test]
fn light_structural_damping_follows_the_strain_energy_balance() {
    // To first order in η, an undamped, non-gyroscopic mode q acquires
    // ζ = Σ η_e U_e / (2 U), U = ½ qᵀCq its strain energy (centrifugal
    // stiffening included), U_e = ½ k_e (g_e q)² the elastomer's (the modal
    // strain energy method of viscoelastic damping, e.g. Johnson & Kienholz,
    // AIAA J. 20 (1982) 1284). Elastic Case II blade at 286 rpm, no coning
    // (B = 0), two elastomers: a lag spring and a flap point spring.
    let (k_xi, k_z, zp, eta1, eta2) = (4.0e5, 2.0e6, [-0.2, 0.0, 0.0], 0.004, 0.01);
    let build = |e1: f64, e2: f64| {
        let mut ret = Retention::free();
        let springs = RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: 0.0, k_theta: INF };
        ret.add(None, PartKind::RootSprings(springs)).unwrap();
        ret.add(None, PartKind::Angular(Angular { dof: AngularDof::Xi, k: k_xi, c: 0.0, loss_factor: e1 })).unwrap();
        let p = Point { at: zp, direction: [0.0, 0.0, 1.0], k: k_z, c: 0.0, loss_factor: e2 };
        ret.add(None, PartKind::Point(p)).unwrap();
        ret
    };
    let blade = paper::blade(true, ModeCounts::new(6, 6, 3)).unwrap();
    let o = Operating::rpm(paper::RPM);
    let plain = Rotor::new(blade.clone(), build(0.0, 0.0));
    let (bm, sys) = plain.system(&o, Method::Lagrange).unwrap();
    let m0 = plain.modes(&o, Method::Lagrange).unwrap();
    let m1 = Rotor::new(blade, build(eta1, eta2)).modes_checked(&o, Method::Lagrange).unwrap();
    let root = bm.layout.root();
    let g_xi = [0.0, 1.0, 0.0, 0.0, 0.0];
    let g_z = rotormodes::retention::point_row(zp, [0.0, 0.0, 1.0]);
    let n = sys.c.nrows();
    for k in 0..4 {
        let q: Vec<c64> = (0..n).map(|i| m0.vectors[(i, k)]).collect();
        let u: f64 =
            0.5 * (0..n).map(|i| (0..n).map(|j| (q[i].conj() * q[j]).re * sys.c[(i, j)]).sum::<f64>()).sum::<f64>();
        let gq = |g: [f64; 5]| (0..5).map(|t| q[root[t]] * g[t]).sum::<c64>().norm_sqr();
        let (u1, u2) = (0.5 * k_xi * gq(g_xi), 0.5 * k_z * gq(g_z));
        let want = (eta1 * u1 + eta2 * u2) / (2.0 * u);
        let got = m1.damping_ratio()[k];
        assert!(want > 1e-5, "mode {k} barely strains the elastomers ({want:e})");
        assert!((got - want).abs() < 1e-3 * want, "mode {k} ({}): ζ {got:e} vs {want:e}", m0.kinds[k]);
        assert!((m1.frequency()[k] - m0.frequency()[k]).abs() < 1e-4 * m0.frequency()[k]);
    }
}

#[test]
fn loss_factor_input_is_checked_and_reads_back() {
    let bad = |kind: PartKind, field: &str| {
        let e = Retention::free().add(None, kind).map(|_| ()).unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    };
    bad(PartKind::Angular(Angular { dof: AngularDof::Xi, k: 1.0, c: 0.0, loss_factor: -0.1 }), "angular.loss_factor");
    bad(PartKind::Angular(Angular { dof: AngularDof::Xi, k: INF, c: 0.0, loss_factor: 0.1 }), "angular.loss_factor");
    let p = Point { at: [0.0; 3], direction: [0.0, 1.0, 0.0], k: 1.0, c: 0.0, loss_factor: f64::NAN };
    bad(PartKind::Point(p), "point.loss_factor");
    bad(PartKind::LagDamper(LagDamper { c_xi: 1.0, eps_xi: 0.1, k: -1.0, loss_factor: 0.0 }), "lag_damper.k");
    bad(PartKind::LagSnubber(LagSnubber { k_sxi: 1.0, lever: 0.1, h: 0.0, hinge: 0.0, c: -1.0 }), "lag_snubber.c");
    // Files without the new keys still read; with them, round-trip.
    let old = "[[retention]]\ntype = \"lag_damper\"\nc_xi = 150000.0\neps_xi = 0.127\n";
    let r = Retention::from_toml(old).unwrap();
    assert_eq!(r.param("lag_damper.loss_factor").unwrap(), 0.0);
    let mut r = Retention::free();
    r.add(None, PartKind::LagDamper(LagDamper { c_xi: 1.0, eps_xi: 0.1, k: 2.0, loss_factor: 0.3 })).unwrap();
    r.add(None, PartKind::FlapSnubber(FlapSnubber { k_sbeta: 1.0, lever: 0.1, h: 0.05, hinge: 0.0, c: 7.0 })).unwrap();
    let back = Retention::from_toml(&r.to_toml().unwrap()).unwrap();
    assert_eq!(back, r);
}

/// The shipped bearingless root stiffens with its tension faster than the
/// blade softens: no divergence. The fixed-point search stops where the
/// flexbeam would act as a string (docs/theory.md, "Divergence"); the
/// eigen-solve (a different path) finds no positive real root below it.
#[test]
fn bearingless_example_has_no_divergence_below_its_string_limit() {
    let rotor = Rotor::from_toml(include_str!("../../python/rotormodes/examples/bearingless.toml")).unwrap();
    let d = rotormodes::analysis::divergence(&rotor, 0.0, 0.0).unwrap();
    assert_eq!(d.rpm, None, "{d:?}");
    let top = d.searched_to_rpm.expect("the search stops at the string limit");
    assert!(top > 2000.0, "{d:?}");
    for frac in [0.25, 0.5, 0.75, 0.99] {
        let m = rotor.modes(&Operating::rpm(frac * top), Method::Lagrange).unwrap();
        assert!(m.divergent_roots().is_empty(), "{} rpm: {:?}", frac * top, m.real_roots);
    }
}
