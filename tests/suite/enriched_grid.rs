//! The enriched basis on the speed grid of docs/theory.md §2 ("Accuracy of
//! the basis"): paper Cases I-III, Case I's blade clamped, and a tapered,
//! twisted blade on those roots, at 0, 100, 200, 286 and 400 rpm, first six
//! frequencies (relative) and damping ratios (absolute), against the
//! converged cantilever basis (30, 30, 20) — an independent discretization.

/// A blade of the grid as a function of its mode counts.
type BladeOf = Box<dyn Fn(ModeCounts) -> Blade>;

use crate::common::rel;
use rotormodes::blade::Basis;
use rotormodes::{paper, Blade, Method, ModeCounts, Operating, Retention, Rotor, Sections};

/// docs/theory.md §2: Case I's blade with mass and inertias falling
/// linearly from 1.25 to 0.75 times Table 2's, rigidities from 1.5 to 0.5
/// times (GJ 1.4 to 0.6), and −12° of linear twist.
fn tapered(modes: ModeCounts, twist_deg: f64) -> Blade {
    let b = paper::blade(false, modes).unwrap();
    let s0 = b.sections().clone();
    let l = b.length();
    let span: Vec<f64> = (0..=10).map(|i| l * i as f64 / 10.0).collect();
    let f = |v: f64, a: f64, c: f64| span.iter().map(|&s| v * (a + c * s / l)).collect::<Vec<f64>>();
    let sec = Sections {
        mass: f(s0.mass[0], 1.25, -0.5),
        i_yy: f(s0.i_yy[0], 1.25, -0.5),
        i_zz: f(s0.i_zz[0], 1.25, -0.5),
        ei_flap: f(s0.ei_flap[0], 1.5, -1.0),
        ei_lag: f(s0.ei_lag[0], 1.5, -1.0),
        gj: f(s0.gj[0], 1.4, -0.8),
        twist_deg: span.iter().map(|&s| twist_deg * s / l).collect(),
        span: span.clone(),
    };
    Blade::new(b.radius(), b.attachment(), sec, vec![], modes).unwrap()
}

/// The basis the targets are met with: the enriched one at its default
/// reference speed, 350 rpm (docs/theory.md §2; 400 rpm gives 1.02e-4 at
/// (4, 7, 2) on the tapered blade on Case II's root at rest).
fn target_basis() -> Basis {
    assert_eq!(Basis::enriched(), Basis::enriched_at(350.0));
    Basis::enriched()
}

/// Worst relative frequency and absolute damping-ratio error of the first
/// six modes of `blade(m)` in `basis`, for every `m` of `splits`, on `ret`
/// over `rpms`, against `blade(reference)` in the cantilever basis.
fn worst(
    blade: &dyn Fn(ModeCounts) -> Blade,
    ret: &Retention,
    reference: ModeCounts,
    splits: &[ModeCounts],
    basis: Basis,
    rpms: &[f64],
) -> Vec<(f64, f64)> {
    let conv = Rotor::new(blade(reference), ret.clone());
    let refs: Vec<_> = rpms.iter().map(|&r| conv.solve(&Operating::rpm(r), Method::Lagrange, false).unwrap()).collect();
    splits
        .iter()
        .map(|&m| {
            let rotor = Rotor::new(blade(m).with_basis(basis).unwrap(), ret.clone());
            let (mut wf, mut wz) = (0.0f64, 0.0f64);
            for (&rpm, r) in rpms.iter().zip(&refs) {
                let m = rotor.solve(&Operating::rpm(rpm), Method::Lagrange, false).unwrap();
                for i in 0..6 {
                    wf = wf.max(rel(m.frequency()[i], r.frequency()[i]));
                    wz = wz.max((m.damping_ratio()[i] - r.damping_ratio()[i]).abs());
                }
            }
            (wf, wz)
        })
        .collect()
}

#[test]
fn twisted_blade_shapes_are_coupled_and_untwisted_ones_are_not() {
    let m = ModeCounts::new(4, 7, 2);
    assert!(tapered(m, -12.0).with_basis(Basis::enriched()).unwrap().coupled_shapes());
    assert!(!tapered(m, 0.0).with_basis(Basis::enriched()).unwrap().coupled_shapes());
    assert!(!tapered(m, -12.0).coupled_shapes());
    // The coupled shapes vanish with their slope at the attachment (root
    // DOFs keep their meaning) in both components.
    let b = tapered(m, -12.0).with_basis(Basis::enriched()).unwrap();
    let root = b.basis_at(0.0);
    for x in root.w_of_v[0].iter().chain(&root.v_of_w[0]).chain(&root.w_of_v[1]).chain(&root.v_of_w[1]) {
        assert!(x.abs() < 1e-9, "{x}");
    }
    // A twisted blade's flap shapes carry lag content.
    assert!(b.basis_at(b.length()).v_of_w[0][2..].iter().any(|x| x.abs() > 1e-3));
}

#[test]
fn coupled_shapes_at_rest_on_the_hinged_root() {
    // The worst rotor of the grid at its worst speed: the tapered, twisted
    // blade on Case II's hinged root at rest, where the cantilever basis
    // converges fast enough for a (16, 16, 8) reference (its own error there
    // about 1e-6). Measured: (4, 7, 2) 8.7e-5 with coupled shapes (2.5e-2
    // with per-family enriched shapes at 400 rpm); (3, 6, 1) 4.9e-4.
    let blade = |m: ModeCounts| tapered(m, -12.0);
    let ret = paper::retention("II").unwrap();
    let splits = [ModeCounts::new(4, 7, 2), ModeCounts::new(3, 6, 1)];
    let e = worst(&blade, &ret, ModeCounts::new(16, 16, 8), &splits, target_basis(), &[0.0]);
    eprintln!("(4, 7, 2) {:.2e} / {:.1e}, (3, 6, 1) {:.2e} / {:.1e}", e[0].0, e[0].1, e[1].0, e[1].1);
    assert!(e[0].0 < 1e-4 && e[0].1 < 1e-4, "(4, 7, 2): {:?}", e[0]);
    assert!(e[1].0 < 1e-3 && e[1].1 < 1e-3, "(3, 6, 1): {:?}", e[1]);
}

#[test]
#[ignore = "the whole grid: several minutes in debug; CI runs it in release as tests/test_enriched_grid.py"]
fn enriched_meets_both_targets_on_the_grid() {
    // Targets (docs/theory.md §2): 1e-4 at (4, 7, 2), N = 18; 1e-3 at
    // (3, 6, 1), N = 15; every rotor, every speed.
    let rpms = [0.0, 100.0, 200.0, 286.0, 400.0];
    let uniform = |ii: bool| move |m: ModeCounts| paper::blade(ii, m).unwrap();
    let tap = |m: ModeCounts| tapered(m, -12.0);
    let rotors: Vec<(&str, BladeOf, Retention)> = vec![
        ("I", Box::new(uniform(false)), paper::retention("I").unwrap()),
        ("II", Box::new(uniform(true)), paper::retention("II").unwrap()),
        ("III", Box::new(uniform(false)), paper::retention("III").unwrap()),
        ("I, clamped", Box::new(uniform(false)), Retention::clamped()),
        ("tapered, I", Box::new(tap), paper::retention("I").unwrap()),
        ("tapered, II", Box::new(tap), paper::retention("II").unwrap()),
        ("tapered, III", Box::new(tap), paper::retention("III").unwrap()),
        ("tapered, clamped", Box::new(tap), Retention::clamped()),
    ];
    let splits = [ModeCounts::new(4, 7, 2), ModeCounts::new(3, 6, 1)];
    for (name, blade, ret) in &rotors {
        let e = worst(blade.as_ref(), ret, ModeCounts::new(30, 30, 20), &splits, target_basis(), &rpms);
        eprintln!("{name}: (4, 7, 2) {:.2e} / {:.1e}, (3, 6, 1) {:.2e} / {:.1e}", e[0].0, e[0].1, e[1].0, e[1].1);
        assert!(e[0].0 < 1e-4 && e[0].1 < 1e-4, "{name}: (4, 7, 2) {:?}", e[0]);
        assert!(e[1].0 < 1e-3 && e[1].1 < 1e-3, "{name}: (3, 6, 1) {:?}", e[1]);
    }
}

#[test]
fn coupled_mode_shapes_carry_both_components() {
    // Mode shapes along the span (the cross content of the coordinates
    // included) of the tapered, twisted blade, clamped, at 286 rpm: the
    // coupled enriched (4, 7, 2) against the cantilever (16, 16, 8), first
    // three modes, v and w at five stations, each mode scaled to its
    // largest tip component. Without the cross content a flap mode's lag
    // deflection comes out wrong.
    let op = Operating::rpm(286.0);
    let e =
        Rotor::new(tapered(ModeCounts::new(4, 7, 2), -12.0).with_basis(target_basis()).unwrap(), Retention::clamped());
    let c = Rotor::new(tapered(ModeCounts::new(16, 16, 8), -12.0), Retention::clamped());
    let (me, mc) = (e.modes(&op, Method::Lagrange).unwrap(), c.modes(&op, Method::Lagrange).unwrap());
    let l = e.blade().length();
    let s: Vec<f64> = (1..=5).map(|i| l * i as f64 / 5.0).collect();
    let (se, sc) = (me.shape(&s), mc.shape(&s));
    for k in 0..3 {
        let scale = sc.v[k][4].norm().max(sc.w[k][4].norm());
        let mut lag_share = 0.0f64;
        for (i, si) in s.iter().enumerate() {
            for (a, b) in [(se.v[k][i], sc.v[k][i]), (se.w[k][i], sc.w[k][i])] {
                assert!((a - b).norm() < 1e-3 * scale, "mode {}, s = {si}: {a} vs {b}", k + 1);
            }
            lag_share = lag_share.max(sc.v[k][i].norm().min(sc.w[k][i].norm()) / scale);
        }
        // Each of these modes moves both v and w by more than the tolerance.
        assert!(lag_share > 1e-2, "mode {}: {lag_share}", k + 1);
    }
}

#[test]
fn equal_rigidities_with_twist_keep_both_families() {
    // EI_lag = EI_flap: twist couples nothing (EI_vw = 0, EI_vv = EI_ww), so
    // the twisted blade is the untwisted one, and its coupled shapes (every
    // lag mode with a flap mode of the same frequency) must span what the
    // untwisted blade's per-family shapes span, at a split that takes more
    // flap than lag modes. First six modes to 1e-7: the coupled shapes are expanded in the
    // flap family's 47 functions, the per-family lag shapes in 44 (measured
    // 3.3e-9).
    let sec = |twist: f64| {
        let mut s = Sections::uniform(5.0, 10.0, 0.01, 0.1, 1e5, 1e5, 1e5);
        s.twist_deg = vec![0.0, twist];
        Blade::new(6.0, 1.0, s, vec![], ModeCounts::new(4, 7, 2)).unwrap().with_basis(target_basis()).unwrap()
    };
    let (twisted, straight) = (sec(10.0), sec(0.0));
    assert!(twisted.coupled_shapes() && !straight.coupled_shapes());
    let (rt, rs) = (Rotor::new(twisted, Retention::clamped()), Rotor::new(straight, Retention::clamped()));
    for rpm in [0.0, 300.0] {
        let op = Operating::rpm(rpm);
        let (ft, fs) = (
            rt.solve(&op, Method::Lagrange, false).unwrap().frequency(),
            rs.solve(&op, Method::Lagrange, false).unwrap().frequency(),
        );
        for i in 0..6 {
            assert!(rel(ft[i], fs[i]) < 1e-7, "{rpm} rpm, mode {}: {} vs {}", i + 1, ft[i], fs[i]);
        }
    }
}

#[test]
fn ground_resonance_with_coupled_shapes() {
    // Fixed-frame roots (docs/theory.md §7) of four tapered, twisted blades
    // on Case I's root with a soft hub at 250 rpm: the coupled enriched
    // (4, 7, 2) against the cantilever (20, 20, 10), two blade modes each;
    // the first moments take the lag content of the flap coordinates.
    use rotormodes::ground_resonance::{GroundResonance, Hub};
    let hub = Hub::new(500.0, 500.0, 2e5, 2e5, 1e3, 1e3).unwrap();
    let ret = paper::retention("I").unwrap();
    let roots = |b: Blade| {
        let gr = GroundResonance::new(Rotor::new(b, ret.clone()), 4, hub, 2).unwrap();
        let mut l: Vec<_> = gr.modes(250.0).unwrap().modes.iter().map(|m| m.eigenvalue).collect();
        l.sort_by(|a, b| a.norm().total_cmp(&b.norm()));
        l
    };
    let e = roots(tapered(ModeCounts::new(4, 7, 2), -12.0).with_basis(target_basis()).unwrap());
    let c = roots(tapered(ModeCounts::new(20, 20, 10), -12.0));
    assert_eq!(e.len(), c.len());
    for (a, b) in e.iter().zip(&c) {
        assert!((a - b).norm() < 1e-4 * b.norm(), "{a} vs {b}");
    }
}

/// Draws of the operating grid per run: `ROTORMODES_GRID_CASES`, else 6
/// (the CI count; `ROTORMODES_GRID_CASES=200` for the long run).
fn grid_cases() -> usize {
    std::env::var("ROTORMODES_GRID_CASES").ok().and_then(|s| s.parse().ok()).unwrap_or(6)
}

/// A flexbeam retention from the hub to the attachment of `blade`, with
/// rigidities half the blade's root ones and no mass.
fn flexbeam_root(blade: &Blade) -> Retention {
    use rotormodes::retention::Flexbeam;
    use rotormodes::PartKind;
    let s = blade.sections();
    let beam = Flexbeam::new(vec![0.0, blade.attachment()], 0.5 * s.ei_lag[0], 0.5 * s.ei_flap[0], 0.5 * s.gj[0]);
    let mut r = Retention::free();
    r.add(Some("flexbeam"), PartKind::Flexbeam(beam)).unwrap();
    r
}

/// One rotor of the operating grid: its blade (as a function of the mode
/// counts), its retention, and where it flies.
struct GridPoint {
    name: String,
    blade: BladeOf,
    retention: Retention,
    op: Operating,
}

/// The `k`-th draw of the operating grid of docs/theory.md §2 ("The
/// enriched basis at the operating point"): paper Cases I-III, Case I's
/// blade clamped or on a flexbeam, and the tapered blade with −5° to −16°
/// of twist on those roots; collective 0-15°, coning 0-6°, 0-400 rpm. A
/// fixed low-discrepancy sequence, so every run draws the same points.
fn grid_point(k: usize) -> GridPoint {
    // Additive recurrences on the fractional parts of √2, √3, √5, √7, √11.
    let frac = |a: f64| ((k as f64 + 1.0) * a).fract();
    let (u0, u1, u2, u3, u4) =
        (frac(2f64.sqrt()), frac(3f64.sqrt()), frac(5f64.sqrt()), frac(7f64.sqrt()), frac(11f64.sqrt()));
    let root = (u0 * 5.0) as usize; // I, II, III, clamped, flexbeam
    let tapered_blade = k % 2 == 1;
    let twist = -5.0 - 11.0 * u4;
    let case_ii = root == 1 && !tapered_blade;
    let blade: BladeOf = if tapered_blade {
        Box::new(move |m| tapered(m, twist))
    } else {
        Box::new(move |m| paper::blade(case_ii, m).unwrap())
    };
    let b0 = blade(ModeCounts::new(4, 4, 2));
    let (root_name, retention) = match root {
        0 => ("I", paper::retention("I").unwrap()),
        1 => ("II", paper::retention("II").unwrap()),
        2 => ("III", paper::retention("III").unwrap()),
        3 => ("clamped", Retention::clamped()),
        _ => ("flexbeam", flexbeam_root(&b0)),
    };
    let op = Operating { rpm: 400.0 * u1, collective_deg: 15.0 * u2, coning_deg: 6.0 * u3 };
    let name = if tapered_blade {
        format!("tapered {twist:.1}°, {root_name}")
    } else {
        format!("Case {} blade, {root_name}", if case_ii { "II" } else { "I" })
    };
    GridPoint { name, blade, retention, op }
}

/// Worst relative frequency and absolute damping-ratio error of the first
/// six modes of each split in the enriched basis built at the rotor's
/// operating point, against the cantilever `reference` at that point.
fn worst_at_operating(p: &GridPoint, reference: ModeCounts, splits: &[ModeCounts]) -> Vec<(f64, f64)> {
    let r = Rotor::new((p.blade)(reference), p.retention.clone()).solve(&p.op, Method::Lagrange, false).unwrap();
    splits
        .iter()
        .map(|&m| {
            let rotor =
                Rotor::new((p.blade)(m).with_basis(target_basis()).unwrap(), p.retention.clone()).with_operating(p.op);
            assert_eq!(
                rotor.blade().reference_basis(),
                Basis::Enriched {
                    reference_rpm: 350.0,
                    reference_collective_deg: Some(p.op.collective_deg),
                    reference_coning_deg: Some(p.op.coning_deg)
                }
            );
            let s = rotor.solve(&p.op, Method::Lagrange, false).unwrap();
            let (mut wf, mut wz) = (0.0f64, 0.0f64);
            for i in 0..6 {
                wf = wf.max(rel(s.frequency()[i], r.frequency()[i]));
                wz = wz.max((s.damping_ratio()[i] - r.damping_ratio()[i]).abs());
            }
            (wf, wz)
        })
        .collect()
}

#[test]
fn enriched_at_the_operating_point_meets_both_targets_on_pitched_coned_rotors() {
    // Targets (docs/theory.md §2): 1e-4 at (4, 7, 2), N = 18; 1e-3 at
    // N = 15 with (3, 6, 1), but for a flexbeam root, whose torsion mode
    // needs a second torsion shape: (3, 5, 2) there (measured 1.7e-3 with
    // (3, 6, 1) on the flexbeam; (3, 5, 2) misses on Case II's hinged root
    // at rest, 2.1e-2). Against the cantilever (30, 30, 20), whose own
    // error on a pitched, coned, tapered blade is checked against the
    // finite-element model of `tests/common` in `tests/offsets.rs`.
    let splits = [ModeCounts::new(4, 7, 2), ModeCounts::new(3, 6, 1), ModeCounts::new(3, 5, 2)];
    for k in 0..grid_cases() {
        let p = grid_point(k);
        let e = worst_at_operating(&p, ModeCounts::new(30, 30, 20), &splits);
        let op = p.op;
        eprintln!(
            "{} at {:.0} rpm, {:.1}°, {:.1}°: (4, 7, 2) {:.2e} / {:.1e}, (3, 6, 1) {:.2e} / {:.1e}, (3, 5, 2) {:.2e} / {:.1e}",
            p.name, op.rpm, op.collective_deg, op.coning_deg, e[0].0, e[0].1, e[1].0, e[1].1, e[2].0, e[2].1
        );
        assert!(e[0].0 < 1e-4 && e[0].1 < 1e-4, "{}: (4, 7, 2) {:?}", p.name, e[0]);
        let (n15, at15) = if p.name.ends_with("flexbeam") { ("(3, 5, 2)", e[2]) } else { ("(3, 6, 1)", e[1]) };
        assert!(at15.0 < 1e-3 && at15.1 < 1e-3, "{}: {n15} {:?}", p.name, at15);
    }
}
