//! Frequency placement (docs/theory.md §5): crossings of a rigid hinged
//! blade's flap curve with the per-rev lines against the closed form,
//! stretches within the margin, band limits and bad input.

use rotormodes::analysis::{campbell, placement, Placement};
use rotormodes::retention::RootSprings;
use rotormodes::{paper, Blade, Method, ModeCounts, Operating, Retention, Rotor};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;
const K_BETA: f64 = 4.55e5;

/// A rigid uniform blade (Case I's Table 2 blade, rigidities × 1e8) on a
/// flap hinge at the attachment with a flap spring `K_BETA`, everything
/// else held.
fn rigid_flap_rotor() -> Rotor {
    let (nu, izz, iyy, wl, wf, wt) = paper::table2(false);
    let s = 1e4;
    let modes = ModeCounts::new(3, 3, 2);
    let blade = Blade::from_frequencies(paper::RADIUS, paper::E_I, nu, iyy, izz, wl * s, wf * s, wt * s, vec![], modes)
        .unwrap();
    let mut ret = Retention::free();
    ret.add(None, RootSprings { k_y: INF, k_z: INF, k_xi: INF, k_beta: K_BETA, k_theta: INF }).unwrap();
    Rotor::new(blade, ret)
}

/// The rigid flap frequency of a uniform blade hinged at offset `e` with a
/// flap spring (Johnson, *Helicopter Theory*, §9.2; Bramwell, *Helicopter
/// Dynamics*, ch. 9): `ω² = K/I + Ω²(1 + 3e/(2L))`, `I = νL³/3`, `L = R − e`
/// (docs/theory.md §2). It meets `c Ω` where
/// `Ω² = (K/I)/(c² − 1 − 3e/(2L))`: the speed (rpm) returned.
fn closed_form_rpm(c: f64) -> f64 {
    let (nu, ..) = paper::table2(false);
    let (e, l) = (paper::E_I, paper::RADIUS - paper::E_I);
    let i = nu * l.powi(3) / 3.0;
    let d = c * c - 1.0 - 1.5 * e / l;
    (K_BETA / i / d).sqrt() * 30.0 / PI
}

fn solve_placement(rotor: &Rotor, rpms: &[f64], band: Option<(f64, f64)>, margin: f64, refine: bool) -> Placement {
    let t = campbell(rotor, rpms, 2, &Operating::rpm(0.0), Method::Lagrange).unwrap();
    let rpm: Vec<f64> = t.omega.iter().map(|w| w * 30.0 / PI).collect();
    let solve = |r: f64| Ok(rotor.solve(&Operating::rpm(r), Method::Lagrange, false)?.frequency());
    let per_rev: Vec<f64> = (1..=6).map(f64::from).collect();
    let refiner: Option<&rotormodes::analysis::Refiner<'_>> = if refine { Some(&solve) } else { None };
    placement(&rpm, &t.frequency, &t.names, &per_rev, band, margin, refiner).unwrap()
}

#[test]
fn rigid_flap_crossings_match_the_closed_form() {
    let rotor = rigid_flap_rotor();
    let rpms: Vec<f64> = (0..=40).map(|k| 10.0 * k as f64).collect();
    let p = solve_placement(&rotor, &rpms, Some((40.0, 400.0)), 0.1, true);
    let flap: Vec<_> = p.crossings.iter().filter(|c| c.curve == 0).collect();
    // 1/rev is never crossed (ω² − Ω² = K/I + 3eΩ²/(2L) > 0); 2..6/rev are,
    // at speeds falling with n; 6/rev (53 rpm) is inside the band.
    let want: Vec<(f64, f64)> = (2..=6).map(|n| (n as f64, closed_form_rpm(n as f64))).collect();
    assert_eq!(flap.len(), want.len(), "{flap:?}");
    for (c, (n, r)) in flap.iter().zip(&want) {
        assert_eq!(c.per_rev, *n);
        assert!(c.refined);
        assert!((c.rpm - r).abs() < 1e-6 * r, "{n}/rev: {} vs {r}", c.rpm);
        assert!((c.frequency - n * c.rpm * PI / 30.0).abs() < 1e-12 * c.frequency);
    }
    // Interpolated only: the grid's linear error, far above the refined one.
    let q = solve_placement(&rotor, &rpms, Some((40.0, 400.0)), 0.1, false);
    // (3/rev: 1.6e-4 here; the refined crossings are within 1.1e-7, the
    // residual flexibility of the rigidized blade, (ω_flap/ω_elastic)².)
    let c3 = q.crossings.iter().find(|c| c.curve == 0 && c.per_rev == 3.0).unwrap();
    let err = (c3.rpm / closed_form_rpm(3.0) - 1.0).abs();
    assert!(!c3.refined && err > 1e-5 && err < 1e-2, "{err}");
}

#[test]
fn stretches_within_the_margin_end_where_the_closed_form_says() {
    // |ω/(nΩ) − 1| < m between the speeds where ω meets n(1 ± m)Ω.
    let rotor = rigid_flap_rotor();
    let rpms: Vec<f64> = (0..=40).map(|k| 10.0 * k as f64).collect();
    let m = 0.1;
    let p = solve_placement(&rotor, &rpms, Some((66.0, 400.0)), m, true);
    for n in [2.0, 3.0, 4.0] {
        let s: Vec<_> = p.near.iter().filter(|x| x.curve == 0 && x.per_rev == n).collect();
        assert_eq!(s.len(), 1, "{n}/rev: {s:?}");
        let (lo, hi) = (closed_form_rpm(n * (1.0 + m)), closed_form_rpm(n * (1.0 - m)));
        assert!((s[0].rpm_lo - lo).abs() < 1e-6 * lo, "{n}/rev: {} vs {lo}", s[0].rpm_lo);
        assert!((s[0].rpm_hi - hi).abs() < 1e-6 * hi, "{n}/rev: {} vs {hi}", s[0].rpm_hi);
        assert_eq!(s[0].closest, 0.0);
    }
    // 5/rev: its stretch (58.4 to 72.4 rpm) is cut by the band at 66 rpm,
    // and its crossing (64.6 rpm) is outside the band: not listed, and the
    // closest approach is at the band's edge.
    assert!(closed_form_rpm(5.0) < 66.0 && closed_form_rpm(5.5) < 66.0);
    assert!(!p.crossings.iter().any(|c| c.curve == 0 && c.per_rev == 5.0));
    let s5: Vec<_> = p.near.iter().filter(|x| x.curve == 0 && x.per_rev == 5.0).collect();
    assert_eq!(s5.len(), 1);
    assert_eq!(s5[0].rpm_lo, 66.0);
    assert!((s5[0].rpm_hi - closed_form_rpm(4.5)).abs() < 1e-6 * closed_form_rpm(4.5));
    let (nu, ..) = paper::table2(false);
    let (e, l) = (paper::E_I, paper::RADIUS - paper::E_I);
    let w66 = 66.0 * PI / 30.0;
    let omega = (K_BETA / (nu * l.powi(3) / 3.0) + w66 * w66 * (1.0 + 1.5 * e / l)).sqrt();
    let gap = 1.0 - omega / (5.0 * w66);
    // The closest approach is read off the linearly interpolated curve.
    assert!((s5[0].closest - gap).abs() < 1e-3, "{} vs {gap}", s5[0].closest);
    // 6/rev's whole stretch (48 to 60 rpm) lies below the band.
    assert!(!p.near.iter().any(|x| x.curve == 0 && x.per_rev == 6.0));
}

#[test]
fn band_limits_and_bad_input() {
    let rotor = rigid_flap_rotor();
    let rpms: Vec<f64> = (0..=20).map(|k| 20.0 * k as f64).collect();
    // A band past the diagram is clipped, with a note.
    let p = solve_placement(&rotor, &rpms, Some((100.0, 500.0)), 0.05, false);
    assert_eq!(p.rpm_band, (100.0, 400.0));
    assert!(p.warnings.iter().any(|w| w.contains("clipped")), "{:?}", p.warnings);
    assert!(p.crossings.iter().all(|c| (100.0..=400.0).contains(&c.rpm)));
    assert!(p.near.iter().all(|s| s.rpm_lo >= 100.0 && s.rpm_hi <= 400.0));
    let f = vec![vec![10.0]; 3];
    let names = vec!["flap 1".to_string()];
    let r = [0.0, 100.0, 200.0];
    let err =
        |band, margin, per_rev: &[f64]| placement(&r, &f, &names, per_rev, band, margin, None).unwrap_err().to_string();
    assert!(err(Some((300.0, 400.0)), 0.1, &[1.0]).contains("rpm_band"));
    assert!(err(Some((50.0, 10.0)), 0.1, &[1.0]).contains("rpm_band"));
    assert!(err(None, 1.5, &[1.0]).contains("margin"));
    assert!(err(None, 0.1, &[0.0]).contains("per_rev[0]"));
    assert!(err(None, 0.1, &[]).contains("per_rev"));
    // A constant 10 rad/s curve meets n Ω at 10/n rad/s (linear data: exact).
    let p = placement(&r, &f, &names, &[1.0], None, 0.0, None).unwrap();
    assert_eq!(p.crossings.len(), 1);
    assert!((p.crossings[0].rpm - 10.0 * 30.0 / PI).abs() < 1e-9);
    assert!(p.near.is_empty());
}
