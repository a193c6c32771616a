#![allow(clippy::needless_range_loop)]
//! Design sensitivities (docs/theory.md §8) against references this project
//! did not write:
//! - central differences of the eigenvalues through the public API (each
//!   parameter set to `p ± h` and the rotor solved again; the error of a
//!   central difference is `O(h²)`, any numerical analysis text);
//! - for a conservative system, the Rayleigh-quotient form
//!   `dω² = xᵀ(∂K − ω²∂M)x` with `xᵀMx = 1` (Lord Rayleigh, *The Theory of
//!   Sound*, §88; Fox & Kapoor, AIAA J. 6(12), 1968), with `∂K` by central
//!   differences of the assembled stiffness;
//! - masks where the derivative does not exist: a double eigenvalue (equal
//!   flap and lag rigidity on a clamp, at rest, the Euler-Bernoulli double
//!   cantilever frequencies) and a mode at its exceptional point (critical
//!   damping, a 2×2 Jordan block; Wilkinson, *The Algebraic Eigenvalue
//!   Problem*, ch. 2).

use faer::c64;
use rotormodes::analysis::{with_param, Validity};
use rotormodes::retention::{Flexstrap, Hinge, HingeKind, LagDamper, LagSnubber, PitchLink, Point, RootSprings};
use rotormodes::{Blade, Error, Method, ModeCounts, Operating, PartKind, Retention, Rotor};

const INF: f64 = f64::INFINITY;

/// A small LCG: reproducible random designs.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

fn blade(rng: &mut Rng) -> Blade {
    Blade::uniform(
        6.0,
        rng.uniform(0.2, 0.6),
        rng.uniform(8.0, 12.0),
        0.01,
        0.05,
        rng.uniform(1.5e5, 2.5e5),
        rng.uniform(6e5, 9e5),
        rng.uniform(4e4, 6e4),
        vec![],
        ModeCounts::new(3, 3, 2),
    )
    .unwrap()
}

fn add(r: &mut Retention, kind: impl Into<PartKind>) {
    r.add(None, kind).unwrap();
}

/// Worst normalized error over every valid entry: `|dλ − dλ_fd| · s_p / |λ|`
/// with `s_p = |p|` (or `unit` where `p = 0`), `dλ_fd` the central difference
/// of the public solve at `p ± 1e-5 s_p`.
fn check(rotor: &Rotor, op: &Operating, params: &[(&str, f64)], tol: f64) -> f64 {
    let names: Vec<&str> = params.iter().map(|p| p.0).collect();
    let s = rotor.sensitivities(op, &names, Method::Lagrange).unwrap();
    let base = rotor.modes(op, Method::Lagrange).unwrap();
    assert_eq!(s.eigenvalues, base.eigenvalues, "same solve, same order");
    let mut worst = 0.0f64;
    for (j, &(name, unit)) in params.iter().enumerate() {
        let p = s.values[j];
        let sp = if p != 0.0 { p.abs() } else { unit };
        let h = 1e-5 * sp;
        let solve = |v: f64| {
            let (r, o) = with_param(rotor, op, name, v).unwrap();
            r.modes(&o, Method::Lagrange).unwrap().eigenvalues
        };
        let (lp, lm) = (solve(p + h), solve(p - h));
        for k in 0..s.eigenvalues.len() {
            if s.validity[k][j] != Validity::Valid {
                continue;
            }
            let lam = s.eigenvalues[k];
            let d = s.d_eigenvalue[k][j];
            // The perturbed eigenvalue nearest the first-order prediction.
            let near = |l: &[c64], sgn: f64| {
                let want = lam + d * (sgn * h);
                *l.iter().min_by(|a, b| (*a - want).norm().total_cmp(&(*b - want).norm())).unwrap()
            };
            let fd = (near(&lp, 1.0) - near(&lm, -1.0)) / (2.0 * h);
            let err = (fd - d).norm() * sp / lam.norm();
            assert!(
                err <= tol,
                "{name}, mode {k} ({}): analytic {d}, central difference {fd}, error {err:.2e}",
                s.kinds[k]
            );
            // Frequency and damping derivatives from the same dλ.
            let w = lam.norm();
            let dw = (lam.re * d.re + lam.im * d.im) / w;
            assert!((s.d_frequency[k][j] - dw).abs() <= 1e-12 * (dw.abs() + w / sp));
            worst = worst.max(err);
        }
    }
    worst
}

// Every element type's sensitivities at random designs (finite rates,
// coned and pitched at speed): tests/suite/every_element.rs, over the registry.

/// Constraints that move with the geometry: a rigid pitch link's δ3, e_θ
/// and station, a hinge's station, a rigid snubber's lever and offset.
#[test]
fn constrained_geometry_matches_central_differences() {
    let mut rng = Rng(7);
    let b = blade(&mut rng);
    let xh = -0.25;
    let mut r = Retention::free();
    add(&mut r, Hinge { at: xh, kind: HingeKind::Both });
    add(&mut r, PitchLink { k_c: INF, e_theta: 0.17, delta3_deg: 25.0, hinge: xh });
    add(&mut r, LagSnubber { k_sxi: 2e5, lever: 0.2, h: 0.05, hinge: xh, c: 0.0 });
    add(&mut r, LagDamper { c_xi: 3e4, eps_xi: 0.12, k: 0.0, loss_factor: 0.0 });
    let rotor = Rotor::new(b, r);
    let op = Operating { rpm: 286.0, collective_deg: 4.0, coning_deg: 2.5 };
    let params = [
        ("hinge.at", 0.1),
        ("delta3_deg", 1.0),
        ("e_theta", 0.1),
        ("pitch_link.hinge", 0.1),
        ("k_sxi", 1.0),
        ("lever", 0.1),
        ("h", 0.1),
        ("c_xi", 1.0),
        ("rpm", 1.0),
        ("coning_deg", 1.0),
    ];
    let worst = check(&rotor, &op, &params, 1e-6);
    eprintln!("constrained: worst normalized error {worst:.2e}");
    // A rigid lag snubber (a second moving constraint, Eq. 12b's coupling).
    let stiff = rotor.with_retention(rotor.retention().with_params(&[("k_sxi", INF)]).unwrap());
    check(&stiff, &op, &[("lever", 0.1), ("h", 0.1), ("delta3_deg", 1.0), ("hinge.at", 0.1)], 1e-6);
}

/// The flexstrap through its Eq. 14 tension-beam stiffness, and the rotor
/// speed through the strap's root tension.
#[test]
fn flexstrap_and_rpm_match_central_differences() {
    let mut rng = Rng(3);
    let b = blade(&mut rng);
    let mut r = Retention::free();
    add(&mut r, Flexstrap { length_f: 1.2, ei_lag_f: 1.8e5, ei_flap_f: 6e4, gj_f: 6e4, ea: f64::INFINITY });
    add(&mut r, PitchLink { k_c: 1.7e6, e_theta: 0.17, delta3_deg: 10.0, hinge: 0.0 });
    add(&mut r, LagDamper { c_xi: 5e4, eps_xi: 0.12, k: 0.0, loss_factor: 0.0 });
    let rotor = Rotor::new(b, r);
    for rpm in [30.0, 286.0] {
        let params = [
            ("length_f", 0.1),
            ("ei_lag_f", 1.0),
            ("ei_flap_f", 1.0),
            ("gj_f", 1.0),
            ("rpm", 1.0),
            ("collective_deg", 1.0),
        ];
        check(&rotor, &Operating { rpm, collective_deg: 6.0, coning_deg: 0.0 }, &params, 1e-6);
    }
}

/// Conservative (undamped, unconed): `dω²/dp = xᵀ ∂C x` with `xᵀAx = 1`,
/// `∂C` by central differences of the assembled stiffness (`∂A = 0`).
#[test]
fn conservative_system_matches_the_rayleigh_quotient() {
    let mut rng = Rng(5);
    let b = blade(&mut rng);
    let mut r = Retention::free();
    add(&mut r, RootSprings { k_y: 6e5, k_z: 5e5, k_xi: 3e5, k_beta: 2e5, k_theta: 4e4 });
    add(&mut r, PitchLink { k_c: 1.5e6, e_theta: 0.17, delta3_deg: 15.0, hinge: -0.1 });
    add(&mut r, Flexstrap { length_f: 1.0, ei_lag_f: 1.8e5, ei_flap_f: 6e4, gj_f: 6e4, ea: f64::INFINITY });
    let rotor = Rotor::new(b, r);
    let op = Operating { rpm: 250.0, collective_deg: 5.0, coning_deg: 0.0 };
    let names = ["k_xi", "delta3_deg", "e_theta", "length_f", "ei_lag_f", "rpm"];
    let s = rotor.sensitivities(&op, &names, Method::Lagrange).unwrap();
    let m = rotor.modes(&op, Method::Lagrange).unwrap();
    let (_, sys) = rotor.system(&op, Method::Lagrange).unwrap();
    let n = sys.a.nrows();
    for (j, name) in names.iter().enumerate() {
        let p = s.values[j];
        let h = 1e-5 * p.abs();
        let stiff = |v: f64| {
            let (r2, o2) = with_param(&rotor, &op, name, v).unwrap();
            r2.system(&o2, Method::Lagrange).unwrap().1.c
        };
        let (cp, cm) = (stiff(p + h), stiff(p - h));
        for k in 0..m.len() {
            // Real mode shape (undamped): mass-normalize.
            let x: Vec<f64> = (0..n).map(|i| m.vectors[(i, k)].re).collect();
            let quad = |mat: &dyn Fn(usize, usize) -> f64| -> f64 {
                (0..n).map(|a| (0..n).map(|b| x[a] * mat(a, b) * x[b]).sum::<f64>()).sum()
            };
            let xax = quad(&|a, b| sys.a[(a, b)]);
            let dw2 = quad(&|a, b| (cp[(a, b)] - cm[(a, b)]) / (2.0 * h)) / xax;
            let w = s.eigenvalues[k].norm();
            let got = 2.0 * w * s.d_frequency[k][j];
            assert!((got - dw2).abs() * p.abs() / (w * w) < 1e-6, "{name} mode {k}: {got} vs Rayleigh {dw2}");
        }
    }
}

/// Masks: a double eigenvalue, a mode at its exceptional point, the rate of
/// a rigid element; an unknown name is a typed error with a suggestion.
#[test]
fn masks_and_errors() {
    // Equal rigidities on a clamp at rest: double bending frequencies.
    let sym = Blade::uniform(6.0, 0.0, 10.0, 0.01, 0.05, 2e5, 2e5, 5e4, vec![], ModeCounts::new(3, 3, 2)).unwrap();
    let rotor = Rotor::new(sym.clone(), Retention::clamped());
    let s = rotor.sensitivities(&Operating::rpm(0.0), &["rpm"], Method::Lagrange).unwrap();
    let f1 = 1.8751040687f64.powi(2) * (2e5f64 / (10.0 * 6.0f64.powi(4))).sqrt();
    for k in 0..2 {
        assert!((s.eigenvalues[k].norm() / f1 - 1.0).abs() < 1e-9);
        assert_eq!(s.validity[k][0], Validity::Repeated);
        assert!(s.d_eigenvalue[k][0].re.is_nan());
    }
    assert!(s.warnings.iter().any(|w| w.contains("repeated eigenvalue")));

    // The lag damper bisected to the rate where the rigid lag pair turns
    // into two real roots (docs/theory.md, "Solver edge cases").
    let lagblade = Blade::uniform(6.0, 0.0, 10.0, 0.01, 0.05, 2e5, 8e5, 5e4, vec![], ModeCounts::new(3, 3, 2)).unwrap();
    let damped = |c: f64| {
        let mut r = Retention::free();
        add(&mut r, RootSprings { k_y: INF, k_z: INF, k_xi: 2e4, k_beta: 1e5, k_theta: 1e5 });
        add(&mut r, LagDamper { c_xi: c, eps_xi: 1.0, k: 0.0, loss_factor: 0.0 });
        Rotor::new(lagblade.clone(), r)
    };
    let slow = |c: f64| {
        damped(c)
            .modes(&Operating::rpm(0.0), Method::Lagrange)
            .unwrap()
            .real_roots
            .iter()
            .filter(|r| r.abs() < 20.0)
            .count()
    };
    let (mut lo, mut hi) = (1e3, 8e3);
    assert!(slow(lo) == 0 && slow(hi) == 2);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if slow(mid) > 0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    let s = damped(lo).sensitivities(&Operating::rpm(0.0), &["c_xi", "k_xi"], Method::Lagrange).unwrap();
    let lag = s.kinds.iter().position(|k| k.starts_with("lag 1")).unwrap();
    assert!(-s.eigenvalues[lag].re / s.eigenvalues[lag].norm() > 1.0 - 1e-6);
    assert_eq!(s.validity[lag], vec![Validity::Exceptional; 2]);
    assert!(s.d_frequency[lag][0].is_nan() && s.d_damping_ratio[lag][1].is_nan());
    // The other modes stay valid.
    assert!(s.validity.iter().enumerate().all(|(k, v)| k == lag || v.iter().all(|x| *x == Validity::Valid)));

    // The rate of a rigid element: undefined, masked for every mode.
    let s = damped(4e3).sensitivities(&Operating::rpm(0.0), &["k_y", "k_xi"], Method::Lagrange).unwrap();
    assert!(s.validity.iter().all(|v| matches!(&v[0], Validity::Undefined(w) if w.contains("root_springs.k_y"))));
    assert!(s.validity.iter().all(|v| v[1] == Validity::Valid));

    // An unknown name: the typed error, with a suggestion.
    let e = damped(4e3).sensitivities(&Operating::rpm(0.0), &["k_xii"], Method::Lagrange).unwrap_err();
    assert!(matches!(e, Error::UnknownName { .. }));
    assert!(e.to_string().contains("did you mean `k_xi`"), "{e}");
}

/// `solve_for` reaches a damping target from below and from above, checked
/// by an independent re-solve at the value found; out of reach is an error.
#[test]
fn solve_for_reaches_the_target_from_both_sides() {
    use rotormodes::analysis::Target;
    let op = Operating::rpm(286.0);
    for start in [2e4, 2.5e5] {
        let rotor = rotormodes::paper::case("II", ModeCounts::new(3, 3, 2), &[("c_xi", start)]).unwrap();
        let s =
            rotor.solve_for(&op, "c_xi", "lag 1", Target::DampingRatio(0.15), (1e3, 3e5), Method::Lagrange).unwrap();
        let m = rotor
            .with_retention(rotor.retention().with_params(&[("c_xi", s.value)]).unwrap())
            .modes(&op, Method::Lagrange)
            .unwrap();
        let k = m.kinds.iter().position(|k| k.to_string() == "lag 1").unwrap();
        assert!((m.damping_ratio()[k] - 0.15).abs() < 1e-9, "start {start}: ζ {}", m.damping_ratio()[k]);
        assert!(s.iterations <= 8, "Newton: {} steps", s.iterations);
        // A frequency target by rotor speed (per rev), through dΩ/drpm.
        let f = rotor.solve_for(&op, "rpm", "lag 1", Target::PerRev(0.33), (150.0, 400.0), Method::Lagrange).unwrap();
        let m = rotor.modes(&Operating::rpm(f.value), Method::Lagrange).unwrap();
        let k = m.kinds.iter().position(|k| k.to_string() == "lag 1").unwrap();
        assert!((m.per_rev().unwrap()[k] - 0.33).abs() < 1e-9);
    }
    let rotor = rotormodes::paper::case("II", ModeCounts::new(3, 3, 2), &[]).unwrap();
    let e = rotor.solve_for(&op, "c_xi", "lag 1", Target::DampingRatio(0.5), (1e3, 3e5), Method::Lagrange).unwrap_err();
    assert!(matches!(&e, Error::InvalidValue { field, .. } if field == "damping_ratio"), "{e}");
}

/// A bearingless root (docs/bearingless-example.md): a tapered, pre-twisted
/// flexbeam in parallel with a flexstrap of finite axial rigidity (the
/// tension shared by `EA/ℓ`), an offset hardware mass on the root body
/// (its inertia, Coriolis and centrifugal blocks and the tension it adds),
/// a pitch link and an elastomeric point spring; coned and pitched at
/// speed. Every kind of derivative against central differences of the
/// public solve.
#[test]
fn bearingless_root_with_hardware_matches_central_differences() {
    use rotormodes::retention::{Flexbeam, HardwareMass};
    let ea = 0.5;
    let b = Blade::uniform(6.0, ea, 10.0, 0.01, 0.05, 2.0e5, 8.0e5, 5.0e4, vec![], ModeCounts::new(3, 3, 2)).unwrap();
    let mut beam = Flexbeam::new(vec![0.0, 0.2, ea], 1.2e5, vec![6.0e3, 4.0e3, 3.0e3], vec![1.5e3, 1.2e3, 1.0e3]);
    beam.twist_deg = 3.0.into();
    beam.ea = 4.0e8;
    let mut r = Retention::free();
    r.add(Some("beam"), beam).unwrap();
    r.add(Some("strap"), Flexstrap { length_f: ea, ei_lag_f: 4e4, ei_flap_f: 2e3, gj_f: 500.0, ea: 1.0e8 }).unwrap();
    r.add(Some("cuff"), HardwareMass { at: [-0.25, 0.02, 0.01], mass: 5.0, inertia: [0.01, 0.05, 0.06] }).unwrap();
    add(&mut r, PitchLink { k_c: 1.5e6, e_theta: 0.12, hinge: -0.4, delta3_deg: -10.0 });
    add(&mut r, Point { at: [-0.45, 0.0, 0.0], direction: [0.0, 1.0, 0.0], k: 2e5, c: 800.0, loss_factor: 0.3 });
    let rotor = Rotor::new(b, r);
    let op = Operating { rpm: 300.0, collective_deg: 6.0, coning_deg: 2.0 };
    let worst = check(
        &rotor,
        &op,
        &[
            ("beam.ei_lag", 1.0),
            ("beam.twist_deg", 1.0),
            ("beam.ea", 1.0),
            ("strap.ea", 1.0),
            ("strap.ei_flap_f", 1.0),
            // The strap's length moves its EA/ℓ, so both paths' tension shares.
            ("strap.length_f", 0.1),
            ("cuff.mass", 1.0),
            ("cuff.x", 0.1),
            ("cuff.z", 0.1),
            ("cuff.i_xx", 0.01),
            ("rpm", 1.0),
            ("collective_deg", 1.0),
            ("coning_deg", 1.0),
        ],
        1e-6,
    );
    println!("bearingless root, worst normalized error {worst:.2e}");
    // A rigid tension path: the rate of its infinite `ea` is masked, not zero.
    let mut r2 = rotor.retention().clone();
    r2 = r2.with_params(&[("beam.ea", INF)]).unwrap();
    let s = rotor.with_retention(r2).sensitivities(&op, &["beam.ea"], Method::Lagrange).unwrap();
    assert!(s.validity.iter().all(|v| matches!(v[0], Validity::Undefined(_))));
}
