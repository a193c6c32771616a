//! Analyses: divergence, tracking, coupling ratios, rigid references, input files.

use approx::assert_relative_eq;
use rotormodes::analysis::{self, assign, campbell, divergence, rigid_divergence_2dof};
use rotormodes::retention::{LagDamper, LagSnubber, RootSprings};
use rotormodes::{paper, Blade, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

fn rigid_case(case_ii: bool, modes: ModeCounts) -> Blade {
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(case_ii);
    let e = if case_ii { paper::E_II } else { paper::E_I };
    Blade::from_frequencies(paper::RADIUS, e, nu, iyy, izz, wl * 1e3, wf * 1e3, wt * 1e3, vec![], modes).unwrap()
}

#[test]
fn divergence_pencil_matches_eq15_in_the_rigid_limit() {
    // Paper Eq. 15 with Table 1's Case I data at k_y/4: 389.8 rpm,
    // found directly as the singular point of K₀ + Ω²K₂.
    let (nu, ..) = paper::table2(false);
    let ky = paper::K_Y_I / 4.0;
    let mut r = Retention::free();
    r.add(
        None,
        PartKind::RootSprings(RootSprings { k_y: ky, k_z: INF, k_xi: paper::K_XI_I, k_beta: INF, k_theta: INF }),
    )
    .unwrap();
    let rotor = Rotor::new(rigid_case(false, ModeCounts::default()), r);
    let d = divergence(&rotor, 0.0, 0.0).unwrap();
    let eq15 = rigid_divergence_2dof(nu, paper::RADIUS, paper::E_I, ky, paper::K_XI_I).unwrap() * 30.0 / PI;
    assert!((eq15 - 389.8).abs() < 0.05);
    assert_relative_eq!(d.rpm.unwrap(), eq15, max_relative = 1e-5);
    assert_relative_eq!(analysis::rigid_divergence_rpm(&rotor).unwrap().unwrap(), eq15, max_relative = 1e-12);
    // k_y = ∞: no divergence (Case II).
    let ii = paper::case("II", ModeCounts::default(), &[]).unwrap();
    assert_eq!(divergence(&ii, 0.0, 0.0).unwrap().rpm, None);
    assert_eq!(analysis::rigid_divergence_rpm(&ii).unwrap(), None);
}

#[test]
fn flexible_divergence_is_the_frequency_zero_crossing() {
    // The direct pencil answer agrees with where the first lag frequency of
    // the full solve reaches zero (Case I at k_y/4, paper Fig. 11).
    let rotor = paper::case("I", ModeCounts::default(), &[("k_y", paper::K_Y_I / 4.0)]).unwrap();
    let rpm = divergence(&rotor, 0.0, 0.0).unwrap().rpm.unwrap();
    let below = rotor.modes(&Operating::rpm(rpm * 0.999), Method::Lagrange).unwrap();
    let above = rotor.modes(&Operating::rpm(rpm * 1.001), Method::Lagrange).unwrap();
    assert!(below.real_roots.iter().all(|&x| x <= 0.0), "{:?}", below.real_roots);
    assert!(above.real_roots.iter().any(|&x| x > 0.0), "{:?}", above.real_roots);
}

#[test]
fn centre_hinge_is_neutral_unconed_and_unstable_coned() {
    // docs/theory.md §5-6: Case I-special's lag hinge at the rotor centre leaves
    // a neutral rigid lag mode unconed; coned 5.73° it is weakly statically
    // unstable (a real root pair of about ±2.6 s⁻¹ at 286 rpm).
    let rotor = paper::case("I-special", ModeCounts::default(), &[]).unwrap();
    let d = divergence(&rotor, 0.0, 0.0).unwrap();
    assert_eq!((d.rpm, d.neutral), (None, 1));
    let m = rotor.modes(&Operating::rpm(286.0), Method::Lagrange).unwrap();
    assert_eq!(m.n_zero_roots, 2);
    let coned = divergence(&rotor, 0.0, 5.73f64.to_radians()).unwrap();
    assert_eq!(coned.rpm, Some(0.0));
    let m = rotor.modes(&Operating { rpm: 286.0, collective_deg: 0.0, coning_deg: 5.73 }, Method::Lagrange).unwrap();
    let pos = m.real_roots.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    assert!((pos - 2.6).abs() < 0.1, "{:?}", m.real_roots);
}

#[test]
fn hungarian_assignment_is_optimal() {
    // Brute force over all assignments of a 4 × 6 cost matrix.
    let cost: Vec<Vec<f64>> =
        (0..4).map(|i| (0..6).map(|j| (((i * 7 + j * 3) % 11) as f64).sin() + 1.0).collect()).collect();
    let got = assign(&cost);
    let total = |a: &[usize]| a.iter().enumerate().map(|(i, &j)| cost[i][j]).sum::<f64>();
    let mut best = f64::INFINITY;
    for a in 0..6 {
        for b in 0..6 {
            for c in 0..6 {
                for d in 0..6 {
                    let p = [a, b, c, d];
                    let mut s = p.to_vec();
                    s.sort();
                    s.dedup();
                    if s.len() == 4 {
                        best = best.min(total(&p));
                    }
                }
            }
        }
    }
    assert!((total(&got) - best).abs() < 1e-12);
}

#[test]
fn tracking_keeps_identity_through_a_crossing() {
    // Bir's blade with I_yy = I_zz: torsion 1 stays at 11.107 rad/s while
    // flap 1 rises through it (Wright et al.: 3.516 at rest, 13.170 at
    // λ = 12); sorting would swap them at the crossing, tracking must not.
    let blade = Blade::uniform(31.623, 0.0, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, vec![], ModeCounts::new(4, 10, 2)).unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    let rpms: Vec<f64> = (0..=24).map(|i| (i as f64 * 0.5) * 30.0 / PI).collect();
    let t = campbell(&rotor, &rpms, 3, &Operating::default(), Method::Lagrange).unwrap();
    assert_eq!(t.names, vec!["flap 1", "torsion 1", "lag 1"]);
    for step in &t.frequency {
        assert_relative_eq!(step[1], 11.107128879, max_relative = 1e-8);
    }
    assert!(t.frequency.windows(2).all(|w| w[1][0] > w[0][0]), "flap 1 rises monotonically");
    assert!((t.frequency[24][0] - 13.1702).abs() < 1e-3);
    // lag 1 rises through both as well (ω_lag² = ω_flap² − Ω² with 10× EI)
    assert!(t.kind.iter().all(|k| k[1] == "torsion 1"));
}

#[test]
fn coupling_ratios_reach_one_only_when_all_is_rigid() {
    // docs/theory.md §5 (paper Eqs. 12a, 12b): the effective δ3 and α2 fractions
    // reach 1 when the blade is rigid in bending and torsion and the control
    // (snubber) is rigid; a flexible blade or soft link gives less.
    let op = Operating::rpm(286.0);
    let rigid = Rotor::new(rigid_case(true, ModeCounts::default()), Retention::free());
    let r = paper::retention("II").unwrap().with_params(&[("k_c", INF), ("delta3_deg", 30.0)]).unwrap();
    let c = analysis::effective_delta3(&rigid.with_retention(r.clone()), &op, Method::Lagrange).unwrap().unwrap();
    assert_relative_eq!(c.ratio, 1.0, max_relative = 1e-5);
    let r = paper::retention("II").unwrap().with_params(&[("k_sxi", INF), ("h", 0.2032)]).unwrap();
    let c = analysis::effective_alpha2(&rigid.with_retention(r), &op, Method::Lagrange).unwrap().unwrap();
    assert_relative_eq!(c.ratio, 1.0, max_relative = 1e-5);
    let flexible = paper::case("II", ModeCounts::default(), &[("delta3_deg", 30.0)]).unwrap();
    let c = analysis::effective_delta3(&flexible, &op, Method::Lagrange).unwrap().unwrap();
    assert!(c.ratio < 1.0 && c.ratio > 0.0, "{c:?}");
    // abscissa |K_φβ|/K_φφ from the pitch link: k_c e_θ² tan δ3 / (k_θ + k_c e_θ² + k_sξ h²)
    let (kc, et, h) = (paper::K_C, paper::E_THETA, paper::H);
    let t = 30f64.to_radians().tan();
    let expect = kc * et * et * t / (paper::K_THETA + kc * et * et + paper::K_SXI * h * h);
    assert_relative_eq!(c.abscissa, expect, max_relative = 1e-12);
}

#[test]
fn lag_sdof_ratio_is_one_for_the_rigid_eq13_blade() {
    // The Eq. 13 rigid configuration (tests/suite/retention.rs) against its own SDOF.
    let mut r = Retention::free();
    r.add(None, PartKind::RootSprings(RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: 0.0, k_theta: INF }))
        .unwrap();
    r.add(
        None,
        PartKind::LagSnubber(LagSnubber { k_sxi: paper::K_SXI, lever: paper::E_II, h: paper::H, hinge: 0.0, c: 0.0 }),
    )
    .unwrap();
    r.add(None, PartKind::LagDamper(LagDamper { c_xi: paper::C_XI, eps_xi: paper::EPS_XI, k: 0.0, loss_factor: 0.0 }))
        .unwrap();
    let rotor = Rotor::new(rigid_case(true, ModeCounts::default()), r);
    let (fw, fz) = analysis::lag_sdof_ratio(&rotor, &Operating::rpm(286.0), true, Method::Lagrange).unwrap();
    assert!((fw - 1.0).abs() < 1e-4 && (fz - 1.0).abs() < 1e-4, "{fw} {fz}");
}

#[test]
fn toml_round_trip_and_errors() {
    for name in paper::CASES {
        let rotor = paper::case(name, ModeCounts::new(5, 5, 3), &[("delta3_deg", -20.0)]).unwrap();
        let text = rotor.to_toml().unwrap();
        let back = Rotor::from_toml(&text).unwrap();
        assert_eq!(back.to_toml().unwrap(), text, "{name}: second generation identical");
        let (a, b) = (
            rotor.modes(&Operating::rpm(286.0), Method::Lagrange).unwrap(),
            back.modes(&Operating::rpm(286.0), Method::Lagrange).unwrap(),
        );
        assert_eq!(a.eigenvalues, b.eigenvalues, "{name}: bit-identical");
    }
    let good = "[blade]\nradius = 6.0\nattachment = 1.0\n[blade.uniform]\nmass = 10.0\ni_yy = 0.01\ni_zz = 0.1\nei_flap = 1e5\nei_lag = 1e6\ngj = 1e4\n";
    Rotor::from_toml(good).unwrap();
    let err = |t: &str| Rotor::from_toml(t).unwrap_err().to_string();
    let e = err(&good.replace("mass = 10.0", "mass = -10.0"));
    assert!(e.contains("blade.mass") && e.contains("line 5"), "{e}");
    let e = err(&good.replace("gj = 1e4", "gj = \"stiff\""));
    assert!(e.contains("line 10") && e.contains("gj"), "{e}");
    let e = err(&format!("{good}[[retention]]\ntype = \"pitch_link\"\nk_c = 1e6\ne_theta = 0.1\ndelta3_deg = 95.0\n"));
    assert!(e.contains("retention[0].delta3_deg") && e.contains("line 15"), "{e}");
    let e = err(&format!("{good}[[retention]]\ntype = \"spring\"\n"));
    assert!(e.contains("spring") && e.contains("line 12"), "{e}");
    let e = err(&good.replace("radius = 6.0", "radius = 6.0\nradiuss = 3"));
    assert!(e.contains("radiuss"), "{e}");
}

#[test]
fn symmetric_fast_path_gives_the_state_form_answers() {
    // Undamped, unconed systems take K x = ω² M x (half the size); it must
    // agree with the general state form of the same matrices ,
    // including a diverged (real-root) system.
    use rotormodes::eigen::{quadratic, symmetric_quadratic};
    for (name, over, rpm) in [
        ("I-special", vec![], 286.0),
        ("II", vec![("c_xi", 0.0)], 286.0),
        ("I", vec![("c_xi", 0.0), ("k_y", paper::K_Y_I / 4.0)], 500.0),
    ] {
        let rotor = paper::case(name, ModeCounts::new(8, 8, 4), &over).unwrap();
        let (_, sys) = rotor.system(&Operating::rpm(rpm), Method::Lagrange).unwrap();
        assert!(sys.is_undamped());
        let (a, b, c) = sys.reduced();
        // Static zero roots (the neutral centre-hinge lag) are noise of size
        // √ε in the state form: compare the rest.
        let keep = |v: Vec<faer::c64>| v.into_iter().filter(|l| l.norm() > 1e-3).collect::<Vec<_>>();
        let mut g = keep(quadratic(&a, &b, &c, false).unwrap().lambda);
        let mut s = keep(symmetric_quadratic(&a, &c, false).unwrap().lambda);
        assert_eq!(g.len(), s.len(), "{name}");
        let order = |x: &faer::c64, y: &faer::c64| (x.im + 0.0).total_cmp(&(y.im + 0.0)).then(x.re.total_cmp(&y.re));
        g.sort_by(order);
        s.sort_by(order);
        for (x, y) in g.iter().zip(&s) {
            assert!((x - y).norm() <= 1e-9 * x.norm().max(1.0), "{name}: {x} vs {y}");
        }
    }
}

/// Sorted natural frequencies of the general state form of the fully
/// assembled system at one speed (`eigen::quadratic`, no cached reduction,
/// no symmetric path).
fn general_frequencies(rotor: &Rotor, op: &Operating) -> Vec<f64> {
    let (_, sys) = rotor.system(op, Method::Lagrange).unwrap();
    let (a, b, c) = sys.reduced();
    let lam = rotormodes::eigen::quadratic(&a, &b, &c, false).unwrap().lambda;
    let mut f: Vec<f64> = lam.iter().filter(|l| l.im > 1e-9 * l.norm()).map(|l| l.norm()).collect();
    f.sort_by(f64::total_cmp);
    f
}

#[test]
fn campbell_takes_the_symmetric_path_and_agrees_with_the_general_solver() {
    // Undamped, unconed systems: every speed of the diagram is solved as
    // K x = ω² M x on the blade's matrices projected once; the tracked
    // frequencies must equal the general state form (eigen::quadratic of the
    // assembled system, solved here speed by speed) to 1e-9.
    let rpms: Vec<f64> = (0..=20).map(|i| 20.0 * i as f64).collect();
    for (name, over) in [("I", vec![("c_xi", 0.0)]), ("II", vec![("c_xi", 0.0)])] {
        let case = paper::case(name, ModeCounts::new(5, 6, 2), &over).unwrap();
        let blade = case.blade().with_basis(rotormodes::blade::Basis::enriched()).unwrap();
        for rotor in [Rotor::new(blade.clone(), Retention::clamped()), Rotor::new(blade, case.retention().clone())] {
            let t = campbell(&rotor, &rpms, 6, &Operating::default(), Method::Lagrange).unwrap();
            // Every speed symmetric (plus refinements), one reduction, one build.
            assert!(rotor.symmetric_solves() >= rpms.len(), "{name}: {}", rotor.symmetric_solves());
            assert_eq!((rotor.reductions(), rotor.matrix_builds()), (1, 1), "{name}");
            for (k, &rpm) in rpms.iter().enumerate() {
                let g = general_frequencies(&rotor, &Operating::rpm(rpm));
                let mut f: Vec<f64> = t.frequency[k].iter().copied().filter(|&x| x > 0.0).collect();
                f.sort_by(f64::total_cmp);
                // Frequency 0: a rigid mode that is a static root at rest.
                for (x, y) in f.iter().zip(&g[..]) {
                    assert!((x / y - 1.0).abs() <= 1e-9, "{name} {rpm} rpm: {x} vs {y}");
                }
                assert!(t.damping_ratio[k].iter().all(|z| z.abs() <= 1e-12 || z.abs() == 1.0), "{name} {rpm}");
            }
        }
    }
}

#[test]
fn cached_reduction_gives_the_assembled_solve() {
    // Damped (Case I's lag damper), gyroscopic (coned) and pitched systems
    // on the cached reduction against the full assembly at each speed.
    for (name, coning) in [("I", 0.0), ("III", 3.0), ("II", 2.0)] {
        let rotor = paper::case(name, ModeCounts::new(4, 5, 2), &[]).unwrap();
        for rpm in [0.0, 150.0, 286.0, 400.0] {
            let op = Operating { rpm, collective_deg: 8.0, coning_deg: coning };
            let (fast, full) = (
                rotor.solve(&op, Method::Lagrange, true).unwrap(),
                rotor.solve_assembled(&op, Method::Lagrange, true).unwrap(),
            );
            assert_eq!(fast.len(), full.len(), "{name} {rpm}");
            assert_eq!(fast.kinds, full.kinds, "{name} {rpm}");
            for (x, y) in fast.eigenvalues.iter().zip(&full.eigenvalues) {
                assert!((x - y).norm() <= 1e-9 * y.norm(), "{name} {rpm}: {x} vs {y}");
            }
            for (x, y) in fast.real_roots.iter().zip(&full.real_roots) {
                assert!((x - y).abs() <= 1e-9 * y.abs().max(1.0), "{name} {rpm}: {x} vs {y}");
            }
            assert_eq!(fast.warnings, full.warnings);
        }
        assert_eq!(rotor.reductions(), 1, "{name}: one projection for every speed");
    }
}
