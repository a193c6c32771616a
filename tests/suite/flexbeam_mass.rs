#![allow(clippy::needless_range_loop)]
//! A flexbeam with mass (docs/theory.md §3, "Flexbeam with mass") against
//! independent references: the cubic-Hermite finite-element model of a
//! rotating beam in `tests/suite/common` (checked against Wright et al. 1982 in
//! `tests/suite/blade.rs`), here over the whole beam from the hub clamp to the
//! blade tip; the closed-form two-segment torsion shaft; and the massless
//! flexbeam's Riccati condensation.

use crate::common::{rel, FeBeam};
use rotormodes::blade::Basis;
use rotormodes::ground_resonance::{GroundResonance, Hub};
use rotormodes::retention::{Flexbeam, Load, Profile, RootFrame};
use rotormodes::{paper, Blade, Family, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

const EA: f64 = 0.5;
const R: f64 = 5.0;
const BLADE_M: f64 = 10.0;
const BLADE_EI_FLAP: f64 = 2.0e5;
const BLADE_EI_LAG: f64 = 1.5e6;
const BLADE_GJ: f64 = 3.0e4;
const BEAM_EI_FLAP: f64 = 6.0e4;
const BEAM_EI_LAG: f64 = 4.0e5;
const BEAM_GJ: f64 = 1.5e4;

/// Tapered 14 → 10 kg/m: continuous with the blade at the attachment (so
/// the reference's tension quadrature sees no jump).
fn beam_mass(s: f64) -> f64 {
    14.0 - 8.0 * s
}

/// A uniform blade from the attachment to R; rotary inertias (0.02, 0.1) kg·m.
fn blade(modes: ModeCounts) -> Blade {
    Blade::uniform(R, EA, BLADE_M, 0.02, 0.1, BLADE_EI_FLAP, BLADE_EI_LAG, BLADE_GJ, vec![], modes)
        .unwrap()
        .with_basis(Basis::enriched_at(400.0))
        .unwrap()
}

fn flexbeam(mass: bool) -> Flexbeam {
    let mut b = Flexbeam::new(vec![0.0, EA], BEAM_EI_LAG, BEAM_EI_FLAP, BEAM_GJ);
    if mass {
        b.mass = vec![beam_mass(0.0), beam_mass(EA)].into();
    }
    b
}

fn rotor_on(beam: Flexbeam, modes: ModeCounts) -> Rotor {
    let mut r = Retention::free();
    r.add(Some("flexbeam"), PartKind::Flexbeam(beam)).unwrap();
    Rotor::new(blade(modes), r)
}

fn family(m: &rotormodes::Modes, f: Family) -> Vec<f64> {
    m.frequency().into_iter().zip(&m.kinds).filter(|(_, k)| k.family == f).map(|(w, _)| w).collect()
}

/// The whole beam, hub clamp to tip, in one family.
fn fe(lag: bool, n_el: usize, omega: f64) -> Vec<f64> {
    let mass = |x: f64| if x < EA { beam_mass(x) } else { BLADE_M };
    let ei = |x: f64| match (x < EA, lag) {
        (true, true) => BEAM_EI_LAG,
        (true, false) => BEAM_EI_FLAP,
        (false, true) => BLADE_EI_LAG,
        (false, false) => BLADE_EI_FLAP,
    };
    FeBeam { length: R, hub: 0.0, mass: &mass, ei: &ei, lag, tip_mass: 0.0, clamped: true }.frequencies(n_el, omega)
}

#[test]
fn flexbeam_with_mass_matches_fe_of_flexbeam_and_blade() {
    let modes = ModeCounts::new(8, 8, 3);
    let (with, without) = (rotor_on(flexbeam(true), modes), rotor_on(flexbeam(false), modes));
    let mut massless_miss = 0.0f64;
    for rpm in [0.0, 400.0] {
        let om = rpm * PI / 30.0;
        let m = with.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap();
        let m0 = without.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap();
        // 8 lag + flap fixed-interface modes: no torsional inertia, so none in torsion.
        assert_eq!(m.attached_vectors.nrows(), 8);
        for (lag, n) in [(false, 3), (true, 2)] {
            let f = if lag { Family::Lag } else { Family::Flap };
            let (ours, massless) = (family(&m, f), family(&m0, f));
            // Elements aligned with the attachment (h = R/240, e_a = 24 h);
            // the reference is converged where it agrees with half as many.
            let (coarse, fine) = (fe(lag, 120, om), fe(lag, 240, om));
            for k in 0..n {
                assert!(rel(coarse[k], fine[k]) < 2e-5, "reference not converged: {f:?} {k} at {rpm} rpm");
                let e = rel(ours[k], fine[k]);
                assert!(e < 1e-4, "{f:?} {} at {rpm} rpm: {} vs FE {} ({e:.2e})", k + 1, ours[k], fine[k]);
                massless_miss = massless_miss.max(rel(massless[k], fine[k]));
            }
        }
    }
    // The beam's mass matters here: a massless flexbeam misses by far more.
    assert!(massless_miss > 2e-3, "massless flexbeam misses by only {massless_miss:.2e}");
}

/// Natural frequencies (rad/s) of a shaft clamped at 0 and free at
/// `l1 + l2`, two uniform segments (GJ, I_p, ℓ): with `k_i = ω √(I_i/GJ_i)`,
/// `φ₁ = sin k₁x`, `φ₂ ∝ cos k₂(L − x)`, continuity of `φ` and of the torque
/// at `l1` give `GJ₁k₁ cos k₁l₁ cos k₂l₂ − GJ₂k₂ sin k₁l₁ sin k₂l₂ = 0`
/// (e.g. Meirovitch, Fundamentals of Vibrations, §8); roots by bisection.
fn two_segment_shaft(seg: [(f64, f64, f64); 2], count: usize) -> Vec<f64> {
    let f = |w: f64| {
        let [(g1, i1, l1), (g2, i2, l2)] = seg;
        let (k1, k2) = (w * (i1 / g1).sqrt(), w * (i2 / g2).sqrt());
        g1 * k1 * (k1 * l1).cos() * (k2 * l2).cos() - g2 * k2 * (k1 * l1).sin() * (k2 * l2).sin()
    };
    let mut out = vec![];
    let (mut w, dw) = (1e-3, 0.05);
    while out.len() < count {
        let (a, b) = (w, w + dw);
        if f(a) * f(b) < 0.0 {
            let (mut lo, mut hi) = (a, b);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if f(lo) * f(mid) <= 0.0 {
                    hi = mid
                } else {
                    lo = mid
                }
            }
            out.push(0.5 * (lo + hi));
        }
        w = b;
    }
    out
}

#[test]
fn flexbeam_torsion_with_inertia_matches_the_two_segment_shaft() {
    // Same (i_zz − i_yy)/(i_yy + i_zz) = 2/3 in beam and blade, no pitch: the
    // propeller moment is (2/3)Ω² times the torsional inertia everywhere, so
    // ω² = ω₀² + (2/3)Ω² exactly, ω₀ the shaft's.
    let mut beam = flexbeam(true);
    beam.i_yy = Profile::Uniform(0.01);
    beam.i_zz = Profile::Uniform(0.05);
    let rotor = rotor_on(beam, ModeCounts::new(4, 4, 8));
    let w0 = two_segment_shaft([(BEAM_GJ, 0.06, EA), (BLADE_GJ, 0.12, R - EA)], 2);
    for rpm in [0.0, 300.0] {
        let om: f64 = rpm * PI / 30.0;
        let m = rotor.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap();
        let t = family(&m, Family::Torsion);
        for k in 0..2 {
            let exact = (w0[k] * w0[k] + 2.0 / 3.0 * om * om).sqrt();
            let e = rel(t[k], exact);
            assert!(e < 1e-5, "torsion {} at {rpm} rpm: {} vs {exact} ({e:.2e})", k + 1, t[k]);
        }
    }
}

fn tapered_twisted() -> Flexbeam {
    let e = paper::E_I;
    let mut b = Flexbeam::new(
        vec![0.0, 0.3 * e, 0.7 * e, e],
        vec![3.0e5, 2.2e5, 1.4e5, 1.0e5],
        vec![4.0e4, 2.5e4, 1.5e4, 1.2e4],
        vec![9.0e4, 7.0e4, 5.0e4, 4.0e4],
    );
    b.twist_deg = Profile::Stations(vec![12.0, 8.0, 5.0, 4.0]);
    b
}

#[test]
fn negligible_mass_is_the_massless_flexbeam() {
    // The elements' static condensation against the Riccati one (tapered,
    // twisted, under tension and collective): their difference is the
    // elements' discretization error.
    let load = |omega: f64| Load {
        t0: 2.0e5,
        omega,
        collective: 10f64.to_radians(),
        frame: RootFrame { attachment: paper::E_I, coning: 0.0, rigid: None },
    };
    let massless = tapered_twisted();
    let mut light = tapered_twisted();
    light.mass = Profile::Uniform(1e-9);
    let rows = |b: &Flexbeam| {
        let mut r = Retention::free();
        r.add(Some("fb"), PartKind::Flexbeam(b.clone())).unwrap();
        r.rows_at(&load(30.0))
    };
    let (k0, k1) = (rows(&massless), rows(&light));
    assert!(k0.attached.is_empty() && k1.attached.len() == 1);
    let scale = |i: usize, j: usize| (k0.stiffness[i][i] * k0.stiffness[j][j]).sqrt();
    let mut worst = 0.0f64;
    for i in 0..5 {
        for j in 0..5 {
            worst = worst.max((k1.stiffness[i][j] - k0.stiffness[i][j]).abs() / scale(i, j));
        }
    }
    assert!(worst < 1e-5, "static condensation differs by {worst:.2e}");
    // ... and it falls like h⁴ (cubic Hermite), to 1e-6 and below.
    let err = |refine: usize| {
        let k = light.condensed_with(&load(30.0), refine).unwrap();
        let mut w = 0.0f64;
        for i in 0..5 {
            for j in 0..5 {
                w = w.max((k[i][j] - k0.stiffness[i][j]).abs() / scale(i, j));
            }
        }
        w
    };
    let (e1, e2) = (err(1), err(2));
    assert!((e1 - worst).abs() < 1e-12, "refine 1 is the default");
    assert!(e2 < 1e-6 && e1 / e2 > 10.0, "refine 1: {e1:.2e}, 2: {e2:.2e}");
}

#[test]
fn ground_resonance_and_energy_take_a_flexbeam_with_mass() {
    let rotor = rotor_on(flexbeam(true), ModeCounts::new(4, 4, 2));
    let op = Operating::rpm(300.0);
    // Ground resonance: the flexbeam's mass moves with the hub and its first
    // moments couple; with a negligible mass it is the massless flexbeam's.
    let hub = Hub::new(100.0, 100.0, 1e6, 1e6, 1e3, 1e3).unwrap();
    let gr = |beam: Flexbeam| {
        GroundResonance::new(rotor_on(beam, ModeCounts::new(4, 4, 2)).with_operating(op), 4, hub, 2)
            .unwrap()
            .blade_model(op.rpm)
            .unwrap()
    };
    let mut light = flexbeam(false);
    light.mass = Profile::Uniform(1e-9);
    let (a, b, heavy) = (gr(light), gr(flexbeam(false)), gr(flexbeam(true)));
    for j in 0..2 {
        assert!(rel(a.s_t[j].abs(), b.s_t[j].abs()) < 1e-6 && rel(a.stiffness[(j, j)], b.stiffness[(j, j)]) < 1e-6);
    }
    assert!(rel(heavy.blade_mass, b.blade_mass + 6.0) < 1e-9, "{} vs {}", heavy.blade_mass, b.blade_mass);
    assert!(rel(heavy.s_t[0], b.s_t[0]) > 1e-4);
    // Energy by part counts the beam's modal strain energy with its part.
    let m = rotor.modes(&op, Method::Lagrange).unwrap();
    let e = m.energy_by_part().unwrap();
    for row in &e.strain {
        assert!((row.iter().sum::<f64>() - 1.0).abs() < 1e-9);
    }
    // Too many fixed-interface modes: a typed error naming the field.
    let mut beam = flexbeam(true);
    beam.modes = [30, 30, 10];
    let mut r = Retention::free();
    let e = r.add(Some("fb"), PartKind::Flexbeam(beam)).unwrap_err();
    assert!(e.to_string().contains("fb.modes"), "{e}");
}

#[test]
fn flexbeam_with_mass_reads_and_writes_toml_and_agrees_across_methods() {
    let mut beam = tapered_twisted();
    beam.mass = Profile::Stations(vec![8.0, 7.0, 6.0, 5.0]);
    beam.i_zz = Profile::Uniform(0.02);
    beam.modes = [3, 3, 1];
    let mut r = Retention::free();
    r.add(Some("fb"), PartKind::Flexbeam(beam)).unwrap();
    let text = r.to_toml().unwrap();
    assert_eq!(Retention::from_toml(&text).unwrap(), r, "{text}");
    let rotor = Rotor::new(paper::blade(false, ModeCounts::new(4, 4, 2)).unwrap(), r);
    let op = Operating { rpm: 286.0, collective_deg: 8.0, coning_deg: 3.0 };
    // Coned: Coriolis coupling; Lagrange on the null space against the
    // descriptor pencil (QZ) of the same assembly.
    let a = rotor.modes(&op, Method::Lagrange).unwrap();
    let b = rotor.modes(&op, Method::Descriptor).unwrap();
    assert_eq!(a.attached_vectors.nrows(), 7);
    for k in 0..6 {
        assert!((a.eigenvalues[k] - b.eigenvalues[k]).norm() < 1e-8 * a.eigenvalues[k].norm());
    }
}

/// The sensitivities of a rotor with a flexbeam with mass come from central
/// differences of the whole solve (docs/theory.md §8). Checked against the
/// analytic ones (bordered pencil) of the same rotor with a massless
/// flexbeam, to which a negligible mass is equal up to the elements'
/// discretization (above): every parameter kind, damped and pitched.
#[test]
fn flexbeam_with_mass_sensitivities_by_difference_match_the_analytic_ones() {
    let build = |mass: f64| {
        let mut b = tapered_twisted();
        (b.ei_lag, b.gj) = (Profile::Uniform(2.0e5), Profile::Uniform(6.0e4));
        if mass > 0.0 {
            b.mass = Profile::Uniform(mass);
        }
        let mut r = Retention::free();
        r.add(Some("fb"), PartKind::Flexbeam(b)).unwrap();
        r.add(
            None,
            PartKind::PitchLink(rotormodes::retention::PitchLink {
                k_c: 2e6,
                e_theta: 0.15,
                delta3_deg: 20.0,
                hinge: 0.0,
            }),
        )
        .unwrap();
        r.add(
            None,
            PartKind::LagDamper(rotormodes::retention::LagDamper { c_xi: 2e3, eps_xi: 0.2, k: 0.0, loss_factor: 0.0 }),
        )
        .unwrap();
        Rotor::new(paper::blade(false, ModeCounts::new(4, 4, 2)).unwrap(), r)
    };
    let (fd, an) = (build(1e-9), build(0.0));
    let op = Operating { rpm: 286.0, collective_deg: 6.0, coning_deg: 0.0 };
    let params =
        ["rpm", "collective_deg", "fb.ei_lag", "fb.gj", "pitch_link.k_c", "pitch_link.delta3_deg", "lag_damper.c_xi"];
    let (a, b) = (
        fd.sensitivities(&op, &params, Method::Lagrange).unwrap(),
        an.sensitivities(&op, &params, Method::Lagrange).unwrap(),
    );
    assert!(a.warnings.iter().any(|w| w.contains("central differences")), "{:?}", a.warnings);
    assert!(!b.warnings.iter().any(|w| w.contains("central differences")));
    let mut worst = 0.0f64;
    for k in 0..6 {
        assert!((a.eigenvalues[k] - b.eigenvalues[k]).norm() < 1e-5 * b.eigenvalues[k].norm());
        for j in 0..params.len() {
            let p = b.values[j].abs().max(1.0);
            let e = (a.d_eigenvalue[k][j] - b.d_eigenvalue[k][j]).norm() * p / b.eigenvalues[k].norm();
            assert!(e.is_finite(), "{} / {}", a.kinds[k], params[j]);
            worst = worst.max(e);
        }
    }
    assert!(worst < 1e-5, "worst normalized difference {worst:.2e}");
    // At rest (rpm 0 − h is not a speed): the forward difference.
    let rest = Operating { rpm: 0.0, ..op };
    let (a, b) = (
        fd.sensitivities(&rest, &["rpm"], Method::Lagrange).unwrap(),
        an.sensitivities(&rest, &["rpm"], Method::Lagrange).unwrap(),
    );
    for k in 0..6 {
        let e = (a.d_eigenvalue[k][0] - b.d_eigenvalue[k][0]).norm() / b.eigenvalues[k].norm();
        assert!(e < 1e-6, "{}: {e:.2e}", a.kinds[k]);
    }
}

#[test]
fn flexbeam_first_moments_match_the_cubic_static_shapes() {
    // Uniform, no tension, at rest: a unit end displacement with no slope is
    // 3σ² − 2σ³ (σ = s/L), a unit end slope L(σ³ − σ²) (the cantilever
    // statics of any strength-of-materials text), so ∫ m ψ ds is m L/2 and
    // −m L²/12; the beam's mass is m L.
    let (m, l) = (7.0, EA);
    let mut beam = Flexbeam::new(vec![0.0, l], BEAM_EI_LAG, BEAM_EI_FLAP, BEAM_GJ);
    beam.mass = Profile::Uniform(m);
    let mut r = Retention::free();
    r.add(Some("fb"), PartKind::Flexbeam(beam)).unwrap();
    let rows = r.rows_at(&Load {
        t0: 0.0,
        omega: 0.0,
        collective: 0.0,
        frame: RootFrame { attachment: l, coning: 0.0, rigid: None },
    });
    let at = &rows.attached[0];
    let [lead, vertical] = &at.first_moments;
    for (row, (d, s)) in [(lead, (0, 1)), (vertical, (2, 3))] {
        assert!(rel(row[d], m * l / 2.0) < 1e-10, "{}", row[d]);
        assert!(rel(row[s], -m * l * l / 12.0) < 1e-10, "{}", row[s]);
    }
    assert_eq!((lead[2], lead[3], lead[4], vertical[0], vertical[1]), (0.0, 0.0, 0.0, 0.0, 0.0));
    assert!(rel(at.total_mass, m * l) < 1e-12);
}

/// A vanishing inertia leaves fixed-interface modes far above every blade
/// frequency: they are dropped (with a warning) rather than let their
/// `ω² ≈ 1e20` cost the lowest modes their accuracy, so the result tends
/// to the massless flexbeam's on every path (undamped, coned, descriptor).
#[test]
fn vanishing_flexbeam_inertia_tends_to_the_massless_flexbeam() {
    let beam = |mass: f64, i_zz: f64| {
        let mut b = Flexbeam::new(vec![0.0, 0.6], 4e5, 5e4, 2e4);
        (b.mass, b.i_zz) = (Profile::Uniform(mass), Profile::Uniform(i_zz));
        let mut r = Retention::free();
        r.add(Some("fb"), PartKind::Flexbeam(b)).unwrap();
        Rotor::new(
            Blade::uniform(6.0, 0.6, 9.0, 0.01, 0.1, 1.8e5, 2e6, 4e4, vec![], ModeCounts::new(4, 4, 2)).unwrap(),
            r,
        )
    };
    for op in [Operating::rpm(300.0), Operating { rpm: 300.0, collective_deg: 0.0, coning_deg: 2.0 }] {
        let reference = beam(0.0, 0.0).modes(&op, Method::Lagrange).unwrap().frequency();
        for (mass, i_zz) in [(1e-9, 0.0), (1e-12, 0.0), (1e-30, 0.0), (0.0, 1e-15)] {
            for method in [Method::Lagrange, Method::Descriptor] {
                let m = beam(mass, i_zz).modes(&op, method).unwrap();
                for k in 0..6 {
                    let e = rel(m.frequency()[k], reference[k]);
                    assert!(e < 1e-6, "mass {mass:e}, i_zz {i_zz:e}, {method:?}, {op:?}: mode {k} off by {e:.1e}");
                }
                assert!(m.warnings.iter().any(|w| w.contains("dropped")), "{:?}", m.warnings);
            }
        }
    }
}

/// The divergence search takes a flexbeam with mass through its static
/// condensation: a negligible mass gives the massless result, a real one
/// the same kind of answer, confirmed by the eigen-solve.
#[test]
fn divergence_takes_a_flexbeam_with_mass() {
    let text = include_str!("../../python/rotormodes/examples/bearingless.toml");
    let base = Rotor::from_toml(text).unwrap();
    let with = |mass: f64| {
        base.with_retention(
            base.retention().with_params(&[("flexbeam.mass", mass), ("flexbeam.i_zz", mass * 1e-3)]).unwrap(),
        )
    };
    let d0 = rotormodes::analysis::divergence(&base, 0.0, 0.0).unwrap();
    let d1 = rotormodes::analysis::divergence(&with(1e-9), 0.0, 0.0).unwrap();
    assert_eq!(d0.rpm, d1.rpm);
    assert!(rel(d0.searched_to_rpm.unwrap(), d1.searched_to_rpm.unwrap()) < 1e-6, "{d0:?} {d1:?}");
    let heavy = with(3.0);
    let d = rotormodes::analysis::divergence(&heavy, 0.0, 0.0).unwrap();
    assert_eq!(d.rpm, None, "{d:?}");
    let m = heavy.modes(&Operating::rpm(0.9 * d.searched_to_rpm.unwrap()), Method::Lagrange).unwrap();
    assert!(m.divergent_roots().is_empty(), "{:?}", m.real_roots);
}

/// A table of many stations is meshed uniformly (at most the element cap),
/// not two elements per interval: a uniform beam given at 301 stations
/// gives the 2-station beam's frequencies.
#[test]
fn a_finely_tabulated_flexbeam_is_meshed_within_the_cap() {
    let stations = |n: usize| {
        let span: Vec<f64> = (0..n).map(|i| EA * i as f64 / (n - 1) as f64).collect();
        let mut b = Flexbeam::new(span, vec![BEAM_EI_LAG; n], vec![BEAM_EI_FLAP; n], vec![BEAM_GJ; n]);
        b.mass = Profile::Stations(vec![12.0; n]);
        b
    };
    let op = Operating::rpm(300.0);
    let a = rotor_on(stations(2), ModeCounts::new(4, 4, 2)).modes(&op, Method::Lagrange).unwrap();
    let b = rotor_on(stations(301), ModeCounts::new(4, 4, 2)).modes(&op, Method::Lagrange).unwrap();
    for k in 0..8 {
        assert!(rel(a.frequency()[k], b.frequency()[k]) < 1e-7, "mode {k}");
    }
}
