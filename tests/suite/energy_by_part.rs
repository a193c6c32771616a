#![allow(clippy::needless_range_loop)]
//! Energy by part (docs/theory.md §5): strain-energy shares against the
//! closed forms of rigid blades on springs, dissipation shares, and the
//! energy method's damping ratio against the complex solve.

use rotormodes::analysis::{BLADE_CENTRIFUGAL, BLADE_ELASTIC};
use rotormodes::retention::{Angular, AngularDof, LagDamper, LagSnubber, Point, RootSprings};
use rotormodes::{paper, Blade, Method, ModeCounts, Operating, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

/// The Case I Table 2 blade made rigid: rigidities × `stiff`.
fn rigid_blade(stiff: f64) -> Blade {
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(false);
    let s = stiff.sqrt();
    let modes = ModeCounts::new(3, 3, 2);
    Blade::from_frequencies(paper::RADIUS, paper::E_I, nu, iyy, izz, wl * s, wf * s, wt * s, vec![], modes).unwrap()
}

/// Mass per length, length and attachment of that blade.
fn nu_l_e() -> (f64, f64, f64) {
    (paper::table2(false).0, paper::RADIUS - paper::E_I, paper::E_I)
}

fn col(e: &rotormodes::analysis::EnergyByPart, name: &str) -> usize {
    e.columns.iter().position(|c| c == name).unwrap_or_else(|| panic!("no column {name}: {:?}", e.columns))
}

#[test]
fn shares_sum_to_one_on_the_paper_cases() {
    // Case II (hinged, pitch link, snubbers, lag damper), Case III (flexstrap)
    // coned: strain shares sum to 1, dissipation shares to 1 where a mode
    // dissipates, every share but the centrifugal one is >= 0.
    for (case, coning) in [("II", 0.0), ("III", 3.0), ("I", 0.0)] {
        let rotor = paper::case(case, ModeCounts::default(), &[]).unwrap();
        let op = Operating { rpm: paper::RPM, collective_deg: 4.0, coning_deg: coning };
        let m = rotor.modes(&op, Method::Lagrange).unwrap();
        let e = m.energy_by_part().unwrap();
        assert_eq!(e.strain.len(), m.len());
        let names: Vec<&str> = rotor.retention().parts().iter().map(|p| p.name.as_str()).collect();
        assert_eq!(&e.columns[..names.len()], &names[..]);
        assert_eq!(&e.columns[names.len()..], &[BLADE_ELASTIC, BLADE_CENTRIFUGAL]);
        assert!(e.has_dampers);
        let cf = col(&e, BLADE_CENTRIFUGAL);
        let diss = e.dissipation();
        let mut moving = 0;
        for k in 0..m.len() {
            let s: f64 = e.strain[k].iter().sum();
            assert!((s - 1.0).abs() < 1e-12, "{case} mode {k}: {s}");
            for (j, &x) in e.strain[k].iter().enumerate() {
                assert!(j == cf || x > -1e-12, "{case} mode {k} column {}: {x}", e.columns[j]);
            }
            // Shares of the dissipation sum to 1, or are all 0 for a mode
            // the damper does not move (a flap mode of an unconed blade:
            // round-off dissipation only).
            let d: f64 = diss[k].iter().sum();
            let zeta_e = e.predicted_damping_ratio[k];
            if zeta_e > 1e-11 {
                assert!((d - 1.0).abs() < 1e-12, "{case} mode {k}: dissipation {d}");
                // Case I-III's only damper is the lag damper.
                assert!((diss[k][col(&e, "lag_damper")] - 1.0).abs() < 1e-12);
                moving += 1;
            } else {
                assert!(d == 0.0 || (d - 1.0).abs() < 1e-12, "{case} mode {k}: dissipation {d}");
            }
            assert_eq!(e.structural[k].iter().sum::<f64>(), 0.0);
        }
        assert!(moving >= 2, "{case}: {moving} modes move the lag damper");
    }
}

#[test]
fn rigid_lag_mode_on_parallel_springs_matches_the_closed_form() {
    // A rigid uniform blade on a lag hinge at the attachment (offset e),
    // held in flap and pitch, with an angular lag spring k_ξ and a lag
    // snubber at lever ℓ (h = 0: rate k_s ℓ² on ξ) in parallel. Its lag
    // stiffness is k_ξ + k_s ℓ² + Ω² e S (S = νL²/2; the centrifugal term
    // of docs/theory.md §2: ∫T ds − Ω²∫ν s² ds), so each spring's share of
    // the strain energy is its rate over the sum.
    let (nu, l, e) = nu_l_e();
    let (k_xi, k_s, lever) = (2.0e5, 1.0e6, 0.3);
    let mut ret = Retention::free();
    ret.add(None, RootSprings { k_y: INF, k_z: INF, k_xi, k_beta: INF, k_theta: INF }).unwrap();
    ret.add(None, LagSnubber { k_sxi: k_s, lever, h: 0.0, hinge: 0.0, c: 0.0 }).unwrap();
    let rotor = Rotor::new(rigid_blade(1e8), ret);
    for rpm in [0.0, 286.0] {
        let m = rotor.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap();
        let en = m.energy_by_part().unwrap();
        let w = rpm * PI / 30.0;
        let cf = w * w * e * nu * l * l / 2.0;
        let total = k_xi + k_s * lever * lever + cf;
        let s = &en.strain[0];
        assert_eq!(m.kinds[0].to_string(), "lag 1");
        let want = [k_xi / total, k_s * lever * lever / total, 0.0, cf / total];
        let got = [s[0], s[1], s[2], s[3]];
        for (g, w) in got.iter().zip(want) {
            assert!((g - w).abs() < 1e-6, "{rpm} rpm: {got:?} vs {want:?}");
        }
        // Undamped: nothing dissipates, the energy method predicts 0.
        assert!(!en.has_dampers);
        assert!(en.dissipation()[0].iter().all(|&x| x == 0.0));
        assert_eq!(en.predicted_damping_ratio[0], 0.0);
    }
}

#[test]
fn two_springs_at_two_stations_match_the_two_dof_closed_form() {
    // A rigid blade free in-plane (v₀, ξ), held in flap and pitch, on two
    // springs along y at x = a and x = b, at rest. With v = v₀ + ξ s:
    // M = νL [[1, L/2], [L/2, L²/3]], K = Σ k g gᵀ, g = (1, x). The two
    // modes solve det(K − ω²M) = 0; each spring stores ½k(v₀ + x ξ)².
    let (nu, l, _) = nu_l_e();
    let (a, ka, b, kb) = (-0.4, 3.0e5, 0.6, 1.0e5);
    let mut ret = Retention::free();
    ret.add(None, RootSprings { k_y: 0.0, k_z: INF, k_xi: 0.0, k_beta: INF, k_theta: INF }).unwrap();
    let spring = |x: f64, k: f64| Point { at: [x, 0.0, 0.0], direction: [0.0, 1.0, 0.0], k, c: 0.0, loss_factor: 0.0 };
    ret.add(Some("inboard"), spring(a, ka)).unwrap();
    ret.add(Some("outboard"), spring(b, kb)).unwrap();
    let m = Rotor::new(rigid_blade(1e8), ret).modes(&Operating::rpm(0.0), Method::Lagrange).unwrap();
    let en = m.energy_by_part().unwrap();
    let mm = [[nu * l, nu * l * l / 2.0], [nu * l * l / 2.0, nu * l.powi(3) / 3.0]];
    let kk = [[ka + kb, ka * a + kb * b], [ka * a + kb * b, ka * a * a + kb * b * b]];
    // det(K − μM) = 0: p μ² − q μ + r = 0.
    let p = mm[0][0] * mm[1][1] - mm[0][1] * mm[1][0];
    let q = kk[0][0] * mm[1][1] + kk[1][1] * mm[0][0] - 2.0 * kk[0][1] * mm[0][1];
    let r = kk[0][0] * kk[1][1] - kk[0][1] * kk[0][1];
    let disc = (q * q - 4.0 * p * r).sqrt();
    for (k, mu) in [(q - disc) / (2.0 * p), (q + disc) / (2.0 * p)].into_iter().enumerate() {
        assert!((m.frequency()[k] - mu.sqrt()).abs() < 1e-6 * mu.sqrt(), "mode {k}");
        // Mode (v₀, ξ) ∝ (−(K₁₂ − μM₁₂), K₁₁ − μM₁₁).
        let (v0, xi) = (-(kk[0][1] - mu * mm[0][1]), kk[0][0] - mu * mm[0][0]);
        let (ua, ub) = (ka * (v0 + a * xi).powi(2), kb * (v0 + b * xi).powi(2));
        let s = &en.strain[k];
        assert!((s[1] - ua / (ua + ub)).abs() < 1e-6, "mode {k}: {s:?}");
        assert!((s[2] - ub / (ua + ub)).abs() < 1e-6, "mode {k}: {s:?}");
        assert!(s[0].abs() < 1e-12, "constraint rows store nothing");
    }
}

#[test]
fn a_viscous_lag_damper_takes_all_the_dissipation_and_its_damping_is_exact() {
    // One damper: its share of the dissipation is 1. A rigid blade on a lag
    // spring K with a lag damper c ε² on ξ is λ²I + λcε² + K = 0:
    // ζ = cε²/(2√(KI)), which the energy method (with ω = |λ|) gives exactly.
    let (nu, l, _) = nu_l_e();
    let (k_xi, c, eps) = (paper::K_XI_I, 2.0e4, paper::EPS_XI);
    let mut ret = Retention::free();
    ret.add(None, RootSprings { k_y: INF, k_z: INF, k_xi, k_beta: INF, k_theta: INF }).unwrap();
    ret.add(None, LagDamper { c_xi: c, eps_xi: eps, k: 0.0, loss_factor: 0.0 }).unwrap();
    let m = Rotor::new(rigid_blade(1e8), ret).modes(&Operating::rpm(0.0), Method::Lagrange).unwrap();
    let en = m.energy_by_part().unwrap();
    let i = nu * l.powi(3) / 3.0;
    let zeta = c * eps * eps / (2.0 * (k_xi * i).sqrt());
    assert_eq!(en.viscous[0], vec![0.0, 1.0, 0.0, 0.0]);
    assert!((en.predicted_damping_ratio[0] - zeta).abs() < 1e-6 * zeta);
    assert!((m.damping_ratio()[0] - zeta).abs() < 1e-6 * zeta);
}

#[test]
fn elastomer_shares_times_loss_factors_give_the_damping_to_first_order() {
    // The modal strain-energy method (Johnson & Kienholz, AIAA J. 20 (1982)
    // 1284): ζ ≈ Σ η_e s_e / 2 with s_e the elastomer's share of the
    // undamped mode's strain energy. Elastic Case II blade at 286 rpm,
    // unconed (B = 0), a lag angular spring and a flap point spring with
    // loss factors. For hysteretic damping the error of the first-order
    // estimate is O(η³) (λ² is analytic in iη with real coefficients), so
    // the relative error falls about 4× when η halves.
    let build = |e1: f64, e2: f64| {
        let mut ret = Retention::free();
        ret.add(None, RootSprings { k_y: INF, k_z: INF, k_xi: 0.0, k_beta: 0.0, k_theta: INF }).unwrap();
        ret.add(Some("lag_pad"), Angular { dof: AngularDof::Xi, k: 4.0e5, c: 0.0, loss_factor: e1 }).unwrap();
        let p = Point { at: [-0.2, 0.0, 0.0], direction: [0.0, 0.0, 1.0], k: 2.0e6, c: 0.0, loss_factor: e2 };
        ret.add(Some("flap_pad"), p).unwrap();
        ret
    };
    let blade = paper::blade(true, ModeCounts::new(6, 6, 3)).unwrap();
    let o = Operating::rpm(paper::RPM);
    let plain = Rotor::new(blade.clone(), build(0.0, 0.0)).modes(&o, Method::Lagrange).unwrap();
    let shares = plain.energy_by_part().unwrap();
    let (eta1, eta2) = (0.08, 0.2);
    let mut errors = vec![];
    for scale in [1.0, 0.5, 0.25] {
        let (e1, e2) = (eta1 * scale, eta2 * scale);
        let damped = Rotor::new(blade.clone(), build(e1, e2)).modes(&o, Method::Lagrange).unwrap();
        let own = damped.energy_by_part().unwrap();
        let mut worst = 0.0f64;
        let mut worst_own = 0.0f64;
        for k in 0..4 {
            let s = &shares.strain[k];
            let want = damped.damping_ratio()[k];
            let first_order = (e1 * s[1] + e2 * s[2]) / 2.0;
            assert!(first_order > 1e-4, "mode {k} barely strains the elastomers");
            worst = worst.max((first_order / want - 1.0).abs());
            // From the damped mode's own shares: the same estimate.
            let own_estimate = own.predicted_damping_ratio[k];
            let so = &own.strain[k];
            assert!((own_estimate - (e1 * so[1] + e2 * so[2]) / 2.0).abs() < 1e-12 * own_estimate);
            worst_own = worst_own.max((own_estimate / want - 1.0).abs());
            // The elastomers' dissipation shares are their η_e s_e over the sum.
            let d = own.structural[k][1];
            assert!((d - e1 * so[1] / (e1 * so[1] + e2 * so[2])).abs() < 1e-12);
        }
        println!("scale {scale}: relative error {worst:.3e} (undamped shares), {worst_own:.3e} (own shares)");
        errors.push((worst, worst_own));
    }
    for w in errors.windows(2) {
        for (a, b) in [(w[0].0, w[1].0), (w[0].1, w[1].1)] {
            let ratio = a / b;
            assert!((3.0..5.5).contains(&ratio), "error ratio {ratio} for η halved: {errors:?}");
        }
    }
}

#[test]
fn energy_by_part_needs_vectors() {
    let rotor = paper::case("II", ModeCounts::default(), &[]).unwrap();
    let m = rotor.solve(&Operating::rpm(100.0), Method::Lagrange, false).unwrap();
    let e = m.energy_by_part().unwrap_err().to_string();
    assert!(e.contains("energy_by_part needs the eigenvectors"), "{e}");
}
