//! The light path of damped and gyroscopic speeds in tracking
//! (docs/theory.md, "The light paths"): eigenvalues by the Hessenberg QR,
//! vectors by inverse iteration for the tracked roots only, matched on the
//! reduced coordinates. The reference is the full eigen-solve of the
//! assembled system at each speed (`Rotor::solve_assembled`, itself checked
//! against the paper's tables in `analysis` and `retention`), and the
//! diagram tracked through the descriptor pencil (paper Eq. 3, solved by QZ
//! on the full assembly with full eigenvectors: no light path).

use rotormodes::analysis::campbell;
use rotormodes::blade::Basis;
use rotormodes::{paper, Method, ModeCounts, Operating, PartKind, Retention, Rotor};

/// The rotors: the paper's Cases I-III with their lag damper, the same
/// coned, Case III with a flexbeam for its strap, and a coned cantilever
/// (gyroscopic, undamped).
fn rotors() -> Vec<(String, Rotor, Operating)> {
    let mut out = vec![];
    for name in ["I", "II", "III"] {
        let case = paper::case(name, ModeCounts::new(5, 6, 2), &[]).unwrap();
        let blade = case.blade().with_basis(Basis::enriched()).unwrap();
        let r = Rotor::new(blade, case.retention().clone());
        out.push((format!("{name} damped"), r.clone(), Operating::default()));
        out.push((format!("{name} damped, coned 4 deg"), r, Operating { coning_deg: 4.0, ..Operating::default() }));
    }
    let case = paper::case("III", ModeCounts::new(5, 6, 2), &[]).unwrap();
    let mut r = Retention::free();
    let e = paper::E_I;
    let span: Vec<f64> = (0..6).map(|i| e * i as f64 / 5.0).collect();
    let beam = rotormodes::retention::Flexbeam::new(span, paper::EI_LAG_F, paper::EI_FLAP_F, paper::GJ_F);
    r.add(None, PartKind::Flexbeam(beam)).unwrap();
    for p in case.retention().parts() {
        if !matches!(p.kind, PartKind::Flexstrap(_)) {
            r.add(Some(&p.name), p.kind.clone()).unwrap();
        }
    }
    out.push(("III flexbeam, damped".into(), case.with_retention(r), Operating::default()));
    let blade = paper::blade(false, ModeCounts::new(5, 6, 2)).unwrap();
    out.push((
        "cantilever coned 5 deg".into(),
        Rotor::new(blade, Retention::clamped()),
        Operating { coning_deg: 5.0, collective_deg: 8.0, ..Operating::default() },
    ));
    out
}

#[test]
fn damped_campbell_takes_the_light_path_and_equals_the_full_solve() {
    // At every speed the tracked roots are oscillatory roots of the full
    // solve: frequency and damping ratio to 1e-9 (relative, absolute), and
    // the kinetic-energy fractions to 1e-7. Debug builds also check every
    // light solve against the full one inside the library.
    let rpms: Vec<f64> = (0..=12).map(|i| 35.0 * i as f64).collect();
    for (name, rotor, op) in rotors() {
        let t = campbell(&rotor, &rpms, 6, &op, Method::Lagrange).unwrap();
        assert!(rotor.damped_light_solves() >= rpms.len() - 1, "{name}: {}", rotor.damped_light_solves());
        for (k, &rpm) in rpms.iter().enumerate() {
            let m = rotor.solve_assembled(&Operating { rpm, ..op }, Method::Lagrange, true).unwrap();
            for c in 0..6 {
                let (f, z) = (t.frequency[k][c], t.damping_ratio[k][c]);
                if f == 0.0 {
                    // A real root here: one of the full solve's.
                    let re = t.real_part[k][c];
                    let hit = m
                        .real_roots
                        .iter()
                        .any(|r| (r - re).abs() <= 1e-9 * rotor.blade().highest_retained_frequency());
                    assert!(hit, "{name} {rpm} rpm curve {c}: real root {re} not in {:?}", m.real_roots);
                    continue;
                }
                let zs = m.damping_ratio();
                let j = (0..m.eigenvalues.len())
                    .min_by(|&a, &b| {
                        let d = |i: usize| (m.eigenvalues[i].norm() - f).abs() + (zs[i] - z).abs() * f;
                        d(a).total_cmp(&d(b))
                    })
                    .unwrap();
                let (g, zg) = (m.eigenvalues[j].norm(), zs[j]);
                assert!((f / g - 1.0).abs() <= 1e-9, "{name} {rpm} rpm curve {c}: {f} vs {g}");
                assert!((z - zg).abs() <= 1e-9, "{name} {rpm} rpm curve {c}: zeta {z} vs {zg}");
                for b in 0..3 {
                    let (x, y) = (t.energy[k][c][b], m.energy_fractions[j][b]);
                    assert!(
                        (x - y).abs() <= 1e-7,
                        "{name} {rpm} rpm curve {c}: energy {:?} vs {:?}",
                        t.energy[k][c],
                        m.energy_fractions[j]
                    );
                }
            }
        }
    }
}

#[test]
fn damped_light_tracking_follows_the_same_curves_as_the_full_vectors() {
    // Tracking on the reduced coordinates (MAC as yᴴy') against tracking on
    // the full eigenvectors in q (the descriptor pencil's, mass-weighted
    // MAC qᴴAq'): the same curves, names and values at every speed.
    let rpms: Vec<f64> = (0..=16).map(|i| 25.0 * i as f64).collect();
    for (name, rotor, op) in rotors() {
        let light = campbell(&rotor, &rpms, 6, &op, Method::Lagrange).unwrap();
        let full = campbell(&rotor, &rpms, 6, &op, Method::Descriptor).unwrap();
        assert_eq!(light.names, full.names, "{name}");
        for k in 0..rpms.len() {
            assert_eq!(light.kind[k], full.kind[k], "{name} step {k}");
            for c in 0..6 {
                let (f, g) = (light.frequency[k][c], full.frequency[k][c]);
                assert!((f - g).abs() <= 1e-7 * g.max(1.0), "{name} step {k} curve {c}: {f} vs {g}");
                let (z, zg) = (light.damping_ratio[k][c], full.damping_ratio[k][c]);
                assert!((z - zg).abs() <= 1e-7, "{name} step {k} curve {c}: zeta {z} vs {zg}");
            }
        }
    }
}

#[test]
fn coned_damped_diagram_tracks_as_at_four_times_the_speeds() {
    // Damped, gyroscopic modes are not mass-orthogonal (coned Case III's
    // first lag mode has a MAC near 0.37 with a neighbour): a MAC they
    // share at every step is no ambiguity. The diagram at 26 speeds must
    // follow the same curves as at 101 speeds (every fourth shared), with
    // far fewer refinements than steps.
    let case = paper::case("III", ModeCounts::new(5, 6, 2), &[]).unwrap();
    let blade = case.blade().with_basis(Basis::enriched()).unwrap();
    let rotor = Rotor::new(blade, case.retention().clone());
    let op = Operating { coning_deg: 4.0, ..Operating::default() };
    let fine: Vec<f64> = (0..=100).map(|i| 4.0 * i as f64).collect();
    let coarse: Vec<f64> = fine.iter().step_by(4).copied().collect();
    let (tf, tc) = (
        campbell(&rotor, &fine, 6, &op, Method::Lagrange).unwrap(),
        campbell(&rotor, &coarse, 6, &op, Method::Lagrange).unwrap(),
    );
    assert_eq!(tf.names, tc.names);
    for (k, _) in coarse.iter().enumerate() {
        for c in 0..6 {
            let (f, g) = (tc.frequency[k][c], tf.frequency[4 * k][c]);
            assert!((f - g).abs() <= 1e-9 * g.max(1.0), "step {k} curve {c}: {f} vs {g}");
        }
    }
    assert!(tc.refinements < coarse.len(), "{} refinements", tc.refinements);
}
