#![allow(clippy::needless_range_loop)]
//! The enriched basis (docs/theory.md §2, "The enriched basis") against the
//! finite-element model written in `tests/suite/common`, the published tables of
//! Wright et al. (1982) and Bir (2010), and the converged cantilever basis.

use crate::common::{log_slope, rel, FeBeam};
use rotormodes::blade::Basis;
use rotormodes::retention::RootSprings;
use rotormodes::{paper, Blade, Error, Family, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

fn rpm(omega: f64) -> Operating {
    Operating::rpm(omega * 30.0 / PI)
}

fn family(m: &rotormodes::Modes, f: Family) -> Vec<f64> {
    m.frequency().into_iter().zip(&m.kinds).filter(|(_, k)| k.family == f).map(|(w, _)| w).collect()
}

fn enriched(reference_rpm: f64) -> Basis {
    Basis::enriched_at(reference_rpm)
}

/// Bir's uniform blade (AIAA 2009-1035, Table 3a): rad/s equal λ, ω̄.
fn bir(hub: f64, tip_mass: f64, modes: ModeCounts, basis: Basis) -> Blade {
    let l = 31.623;
    let pm = if tip_mass > 0.0 { vec![(l, tip_mass)] } else { vec![] };
    Blade::uniform(l + hub, hub, 100.0, 1.0, 1.0, 1e8, 1e9, 1e5, pm, modes).unwrap().with_basis(basis).unwrap()
}

// Wright, Smith, Thresher & Wang, J. Appl. Mech. 49 (1982), flap modes 1
// and 2 of the uniform rotating cantilever at λ = 0 … 12, as tabulated by
// Bir (AIAA 2009-1035, Table 3a).
const WRIGHT_1: [f64; 13] =
    [3.5160, 3.6816, 4.1373, 4.7973, 5.5850, 6.4495, 7.3604, 8.2996, 9.2568, 10.2257, 11.2023, 12.1843, 13.1702];
const WRIGHT_2: [f64; 13] = [
    22.0345, 22.1810, 22.6149, 23.3203, 24.2734, 25.4461, 26.8091, 28.3341, 29.9954, 31.7705, 33.6404, 35.5890, 37.6031,
];

#[test]
fn enriched_matches_wright_1982_with_few_shapes() {
    // Four flap shapes (cantilever modes 1-2 and the rotating modes 1-2 at
    // λ = 12), N = 11: the table to its printed digits at every λ (the
    // cantilever basis needs 12 flap modes for 1e-4).
    let top = 12.0 * 30.0 / PI;
    let rotor = Rotor::new(bir(0.0, 0.0, ModeCounts::new(1, 4, 1), enriched(top)), Retention::clamped());
    for lam in 0..13 {
        let m = rotor.modes(&rpm(lam as f64), Method::Lagrange).unwrap();
        let f = family(&m, Family::Flap);
        assert!(rel(f[0], WRIGHT_1[lam]) < 2e-5, "λ={lam}: flap 1 {} vs {}", f[0], WRIGHT_1[lam]);
        assert!(rel(f[1], WRIGHT_2[lam]) < 2e-5, "λ={lam}: flap 2 {} vs {}", f[1], WRIGHT_2[lam]);
    }
}

#[test]
fn enriched_tip_mass_matches_bir_2010_table_5() {
    // Bir, NREL/CP-500-47953 (2010), Table 5: tip mass = blade mass, flap 1
    // and 2 (rad/s), 3-4 printed digits; four flap shapes (N = 11).
    let table =
        [(0.0, 1.557, 16.25), (2.0, 2.670, 18.19), (4.0, 4.543, 23.03), (8.0, 8.495, 36.21), (12.0, 12.48, 50.86)];
    let top = 12.0 * 30.0 / PI;
    let blade = bir(0.0, 100.0 * 31.623, ModeCounts::new(1, 4, 1), enriched(top));
    let rotor = Rotor::new(blade, Retention::clamped());
    for (omega, f1, f2) in table {
        let f = family(&rotor.modes(&rpm(omega), Method::Lagrange).unwrap(), Family::Flap);
        assert!(rel(f[0], f1) < 5e-4, "Ω={omega}: {} vs {f1}", f[0]);
        assert!(rel(f[1], f2) < 5e-4, "Ω={omega}: {} vs {f2}", f[1]);
    }
}

/// Worst relative error of the first `k` flap frequencies against the FE
/// model (256 elements) for a family of `n` flap shapes.
fn flap_errors(
    hub: f64,
    omega: f64,
    ns: &[usize],
    k: usize,
    basis: Basis,
    retention: &Retention,
    clamped: bool,
) -> Vec<f64> {
    let m = |_: f64| 100.0;
    let ei = |_: f64| 1e8;
    let fe = FeBeam { length: 31.623, hub, mass: &m, ei: &ei, lag: false, tip_mass: 0.0, clamped };
    let reference: Vec<f64> = fe.frequencies_shifted(256, omega, 1.0).into_iter().filter(|&w| w > 0.1).collect();
    ns.iter()
        .map(|&n| {
            let blade = bir(hub, 0.0, ModeCounts::new(1, n, 1), basis);
            let modes = Rotor::new(blade, retention.clone()).modes(&rpm(omega), Method::Lagrange).unwrap();
            let f = family(&modes, Family::Flap);
            (0..k).map(|i| rel(f[i], reference[i])).fold(0.0, f64::max)
        })
        .collect()
}

#[test]
fn enriched_converges_faster_than_cantilever_on_a_rotating_blade() {
    // Bir's blade with a 3 m hub offset at λ = 12 (the root shear the
    // cantilever modes cannot carry), first three flap modes against FE.
    let ns = [4usize, 5, 6, 7, 8];
    let top = 12.0 * 30.0 / PI;
    let c = flap_errors(3.0, 12.0, &ns, 3, Basis::Cantilever, &Retention::clamped(), true);
    let e = flap_errors(3.0, 12.0, &ns, 3, enriched(top), &Retention::clamped(), true);
    let nf: Vec<f64> = ns.iter().map(|&n| n as f64).collect();
    let (sc, se) = (log_slope(&nf, &c), log_slope(&nf, &e));
    eprintln!("cantilever {c:?} slope {sc:.2}\nenriched   {e:?} slope {se:.2}");
    assert!(se < -8.0, "enriched slope {se}, errors {e:?}");
    assert!(sc > -6.0, "cantilever slope {sc}, errors {c:?}");
    for i in 0..ns.len() {
        assert!(e[i] < c[i] / 5.0, "n = {}: enriched {} vs cantilever {}", ns[i], e[i], c[i]);
    }
    // At a speed below the reference, still better by an order of magnitude.
    let c6 = flap_errors(3.0, 6.0, &[6], 3, Basis::Cantilever, &Retention::clamped(), true)[0];
    let e6 = flap_errors(3.0, 6.0, &[6], 3, enriched(top), &Retention::clamped(), true)[0];
    eprintln!("λ = 6, n = 6: cantilever {c6:.2e}, enriched {e6:.2e}");
    assert!(e6 < c6 / 10.0 && e6 < 1e-6, "λ = 6: enriched {e6} vs cantilever {c6}");
}

#[test]
fn enriched_on_a_pinned_root_against_fe() {
    // Flap hinge at the attachment (root slope free), everything else held:
    // the FE model's pinned root. Rigid flap plus two elastic flap modes.
    let inf = f64::INFINITY;
    let mut hinged = Retention::free();
    hinged
        .add(None, PartKind::RootSprings(RootSprings { k_y: inf, k_z: inf, k_xi: inf, k_beta: 0.0, k_theta: inf }))
        .unwrap();
    let top = 12.0 * 30.0 / PI;
    // Measured: enriched 2.1e-4 / 6.8e-6 / 3.4e-7 at λ = 0 / 6 / 12 with six
    // flap shapes (the cantilever basis 2.4e-4 / 1.5e-5 / 1.0e-5), 7.0e-6 /
    // 3.0e-7 / 1.2e-8 with eight (3.2e-5 / 1.9e-6 / 7.0e-7).
    for omega in [0.0, 6.0, 12.0] {
        let e = flap_errors(3.0, omega, &[6, 8], 3, enriched(top), &hinged, false);
        let c = flap_errors(3.0, omega, &[6, 8], 3, Basis::Cantilever, &hinged, false);
        eprintln!("λ = {omega}: enriched {e:?}, cantilever {c:?}");
        assert!(e[0] < c[0] && e[1] < c[1] / 4.0, "λ = {omega}: enriched {e:?} vs cantilever {c:?}");
        assert!(e[1] < 1e-5, "λ = {omega}: enriched {e:?}");
    }
}

#[test]
fn enriched_and_cantilever_agree_when_converged() {
    // Two complete bases give the same modes: Case III at 286 rpm, the
    // lowest ten frequencies and damping ratios, to the (30, 30, 20)
    // cantilever basis's own error (about 3e-6 on the tenth mode).
    let op = Operating::rpm(286.0);
    let c = paper::case("III", ModeCounts::new(30, 30, 20), &[]).unwrap();
    let m_c = c.modes(&op, Method::Lagrange).unwrap();
    let blade = paper::blade(false, ModeCounts::new(20, 20, 10)).unwrap().with_basis(Basis::enriched()).unwrap();
    let m_e = Rotor::new(blade, c.retention().clone()).modes(&op, Method::Lagrange).unwrap();
    let (fc, fe) = (m_c.frequency(), m_e.frequency());
    let (zc, ze) = (m_c.damping_ratio(), m_e.damping_ratio());
    for i in 0..10 {
        assert!(rel(fe[i], fc[i]) < 3e-6, "mode {}: {} vs {}", i + 1, fe[i], fc[i]);
        assert!((ze[i] - zc[i]).abs() < 1e-8, "mode {}: ζ {} vs {}", i + 1, ze[i], zc[i]);
        assert_eq!(m_e.kinds[i], m_c.kinds[i]);
    }
}

#[test]
fn enriched_shapes_keep_the_root_dofs_and_are_mass_orthonormal() {
    // The added shapes vanish with slope at the attachment, so the five root
    // DOFs keep their meaning; per family ∫ m φ_i φ_j = δ_ij ∫ m (the
    // cantilever normalization), tip values positive.
    let blade = paper::blade(false, ModeCounts::new(5, 6, 3)).unwrap().with_basis(Basis::enriched()).unwrap();
    let root = blade.basis_at(0.0);
    let lay = blade.layout();
    assert_eq!((root.v[0][0], root.v[0][1], root.v[1][1]), (1.0, 0.0, 1.0));
    for j in 2..lay.nv {
        assert!(root.v[0][j].abs() < 1e-12 && root.v[1][j].abs() < 1e-9, "lag shape {j} at the root");
    }
    for k in 2..lay.nw {
        assert!(root.w[0][k].abs() < 1e-12 && root.w[1][k].abs() < 1e-9, "flap shape {k} at the root");
    }
    for l in 1..lay.nphi {
        assert!(root.phi[0][l].abs() < 1e-12, "torsion shape {l} at the root");
    }
    let tip = blade.basis_at(blade.length());
    assert!(tip.v[0][2..].iter().chain(&tip.w[0][2..]).chain(&tip.phi[0][1..]).all(|&x| x > 0.0));
    let a = blade.matrices(0.0, 0.0).unwrap().a;
    let total = blade.total_mass();
    for (lo, hi) in [(2, lay.nv), (lay.w0() + 2, lay.w0() + lay.nw)] {
        for i in lo..hi {
            for j in lo..hi {
                let want = if i == j { total } else { 0.0 };
                assert!((a[(i, j)] - want).abs() < 1e-9 * total, "A[{i},{j}] = {}", a[(i, j)]);
            }
        }
    }
}

#[test]
fn enriched_cantilever_frequencies_are_the_cantilever_ones() {
    // The shapes change, the blade's cantilever frequencies do not; the
    // highest retained frequency is the top Ritz value of the shapes, above
    // the (n − 2)-th cantilever frequency.
    let c = paper::blade(false, ModeCounts::new(5, 6, 3)).unwrap();
    let e = c.with_basis(Basis::enriched()).unwrap();
    let (a, b) = (c.cantilever_frequencies(), e.cantilever_frequencies());
    for (x, y) in a.0.iter().chain(&a.1).chain(&a.2).zip(b.0.iter().chain(&b.1).chain(&b.2)) {
        assert!(rel(*y, *x) < 1e-10, "{y} vs {x}");
    }
    assert!(e.highest_retained_frequency() > a.1[3]);
}

#[test]
fn accuracy_estimate_tracks_the_true_error() {
    // The estimate (against twice the shapes plus two) is within a factor 2
    // of the true error (against (30, 30, 20) cantilever modes).
    let op = Operating::rpm(286.0);
    let truth = paper::case("I", ModeCounts::new(30, 30, 20), &[]).unwrap().modes(&op, Method::Lagrange).unwrap();
    for basis in [Basis::Cantilever, Basis::enriched()] {
        for m in [ModeCounts::new(4, 4, 2), ModeCounts::new(5, 6, 2)] {
            let rotor = paper::case("I", m, &[]).unwrap();
            let blade = rotor.blade().with_basis(basis).unwrap();
            let acc = blade.accuracy(rotor.retention(), &op, 6).unwrap();
            let true_err = (0..6).map(|i| rel(acc.frequency[i], truth.frequency()[i])).fold(0.0, f64::max);
            let est = acc.worst_frequency_error();
            eprintln!("{} {m:?}: estimate {est:.2e}, true {true_err:.2e}", basis.name());
            assert!(est > true_err / 2.0 && est < true_err * 2.0, "{basis:?} {m:?}: {est} vs {true_err}");
        }
    }
    let blade = paper::blade(false, ModeCounts::default()).unwrap();
    assert!(matches!(blade.accuracy(&Retention::clamped(), &op, 0), Err(Error::InvalidValue { .. })));
}

#[test]
fn bad_basis_inputs_are_typed_errors() {
    for r in [0.0, -5.0, f64::NAN, f64::INFINITY] {
        assert!(
            matches!(Basis::parse("enriched", Some(r)), Err(Error::InvalidValue { ref field, .. }) if field == "reference_rpm")
        );
        let b = paper::blade(false, ModeCounts::default()).unwrap();
        assert!(
            matches!(b.with_basis(enriched(r)), Err(Error::InvalidValue { ref field, .. }) if field == "reference_rpm")
        );
    }
    assert!(matches!(Basis::parse("galerkin", None), Err(Error::UnknownName { .. })));
    assert!(matches!(Basis::parse("cantilever", Some(300.0)), Err(Error::InvalidValue { .. })));
    assert_eq!(Basis::parse("enriched", None).unwrap(), Basis::enriched());
}

#[test]
fn one_torsion_shape_is_the_first_cantilever_mode() {
    // With one torsion shape the enriched basis keeps the first cantilever
    // torsion mode (the static twist alone misses torsion 1 among the first
    // six modes: 2.4e-3 at rest, damping off by 1e-1 on the tapered blade).
    // Case I, enriched (5, 7, 1), against the converged (30, 30, 20)
    // cantilever solve; measured 3.8e-4 over 0-400 rpm.
    let conv = paper::case("I", ModeCounts::new(30, 30, 20), &[]).unwrap();
    let rotor = paper::case("I", ModeCounts::new(5, 7, 1), &[]).unwrap();
    let blade = rotor.blade().with_basis(Basis::enriched()).unwrap();
    let rotor = Rotor::new(blade, rotor.retention().clone());
    for rpm in [0.0, 286.0] {
        let op = Operating::rpm(rpm);
        let (m, r) = (rotor.modes(&op, Method::Lagrange).unwrap(), conv.modes(&op, Method::Lagrange).unwrap());
        for i in 0..6 {
            let (f, fr) = (m.frequency()[i], r.frequency()[i]);
            assert!(rel(f, fr) < 1e-3, "{rpm} rpm, mode {}: {f} vs {fr}", i + 1);
            assert!((m.damping_ratio()[i] - r.damping_ratio()[i]).abs() < 1e-4, "{rpm} rpm, mode {}", i + 1);
        }
    }
}

#[test]
fn shapes_at_the_operating_point_and_the_accuracy_warning() {
    // Case I at 300 rpm, 10° collective, 4° coning, enriched (4, 7, 2)
    // (docs/theory.md §2, "The enriched basis at the operating point"):
    // shapes built at zero pitch err by about 1e-3 there; built at the
    // operating point (the rotor's, or the explicit reference), within
    // 1e-5 of the converged cantilever (30, 30, 20).
    let op = Operating { rpm: 300.0, collective_deg: 10.0, coning_deg: 4.0 };
    let ret = paper::retention("I").unwrap();
    let blade = paper::blade(false, ModeCounts::new(4, 7, 2)).unwrap().with_basis(Basis::enriched()).unwrap();
    assert_eq!(blade.reference_point(), Some(Operating { rpm: 350.0, collective_deg: 0.0, coning_deg: 0.0 }));
    let rotor = Rotor::new(blade.clone(), ret.clone()).with_operating(op);
    assert_eq!(rotor.blade().reference_point(), Some(Operating { rpm: 350.0, ..op }));
    let explicit = blade
        .with_basis(Basis::Enriched {
            reference_rpm: 350.0,
            reference_collective_deg: Some(10.0),
            reference_coning_deg: Some(4.0),
        })
        .unwrap();
    let conv = Rotor::new(paper::blade(false, ModeCounts::new(30, 30, 20)).unwrap(), ret.clone());
    let r = conv.solve(&op, Method::Lagrange, false).unwrap().frequency();
    let err = |b: &Blade| {
        let f = Rotor::new(b.clone(), ret.clone()).solve(&op, Method::Lagrange, false).unwrap().frequency();
        (0..6).map(|i| rel(f[i], r[i])).fold(0.0, f64::max)
    };
    let (e0, e_rotor, e_explicit) = (err(&blade), err(rotor.blade()), err(&explicit));
    eprintln!("at zero pitch {e0:.2e}, at the operating point {e_rotor:.2e} (explicit {e_explicit:.2e})");
    assert!(e0 > 3e-4, "{e0}");
    assert!(e_rotor < 1e-5 && e_explicit == e_rotor, "{e_rotor} {e_explicit}");
    // A fixed reference is kept whatever the rotor's operating point.
    assert_eq!(
        Rotor::new(explicit.clone(), ret.clone()).with_operating(Operating::rpm(100.0)).blade().reference_basis(),
        explicit.basis()
    );
    // The warning: far from the shapes' point, with the estimate (within
    // a factor 2 of the true error); none at the point.
    let far = blade.accuracy(&ret, &op, 6).unwrap();
    eprintln!("{:?}, estimate {:.2e}", far.warnings, far.worst_frequency_error());
    assert_eq!(far.warnings.len(), 1);
    assert!(far.warnings[0].contains("collective 10° (shapes at 0°)") && far.warnings[0].contains("coning 4°"));
    let est = far.worst_frequency_error();
    assert!(est > 0.5 * e0 && est < 2.0 * e0, "estimate {est} vs {e0}");
    assert!(rotor.blade().accuracy(&ret, &op, 6).unwrap().warnings.is_empty());
    // Above 1.25 times the reference speed.
    let fast = rotor.blade().accuracy(&ret, &Operating { rpm: 500.0, ..op }, 6).unwrap();
    assert!(
        fast.warnings.len() == 1 && fast.warnings[0].contains("500 rpm (shapes at 350 rpm)"),
        "{:?}",
        fast.warnings
    );
    // The cantilever basis has no reference point.
    assert!(paper::blade(false, ModeCounts::new(4, 7, 2)).unwrap().accuracy(&ret, &op, 6).unwrap().warnings.is_empty());
}

#[test]
fn bad_reference_point_inputs_are_typed_errors() {
    for (c, k, field) in
        [(Some(f64::NAN), None, "reference_collective_deg"), (None, Some(95.0), "reference_coning_deg")]
    {
        let e = Basis::parse_at("enriched", None, c, k);
        assert!(matches!(e, Err(Error::InvalidValue { ref field, .. }) if field == field), "{e:?}");
        let _ = field;
    }
    assert!(matches!(
        Basis::parse_at("cantilever", None, Some(5.0), None),
        Err(Error::InvalidValue { ref field, .. }) if field == "reference_collective_deg"
    ));
}
