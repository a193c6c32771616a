#![allow(clippy::needless_range_loop)]
//! Every element type of the registry ([`PartKind::REGISTRY`]), each at a
//! typical design of its own ([`rotormodes::retention::Declared::example`]),
//! coned and pitched at speed on a root stiffness (gyroscopic, damped,
//! elastomeric: the general left vectors), against references this project
//! did not write:
//! - design sensitivities (docs/theory.md §8) against central differences
//!   of the eigenvalues through the public API (each parameter set to
//!   `p ± h` and the rotor solved again; the error of a central difference is
//!   `O(h²)`, any numerical analysis text), for every design parameter the
//!   element declares and the operating point;
//! - the input file: the retention written to TOML and read back is the same;
//! - energy balance (docs/theory.md §5): every mode's strain-energy shares
//!   over the parts and the blade sum to one, every share but the
//!   centrifugal ones (the blade's, a root mass's) non-negative, and dissipation shares sum to one where
//!   a mode dissipates (the balance of a mode's energies, Rayleigh,
//!   *The Theory of Sound*, §88);
//! - the declaration itself: its design names are what the element's
//!   parameters are, its defaults what the input file leaves out.

use faer::c64;
use rotormodes::analysis::Validity;
use rotormodes::analysis::{with_param, BLADE_CENTRIFUGAL};
use rotormodes::retention::{Draw, Fallback, RootStiffness};
use rotormodes::{Blade, Method, ModeCounts, Operating, PartKind, Retention, Rotor};

/// A small LCG: reproducible random designs.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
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

/// The root stiffness every element sits on (no design parameters of its
/// own): finite rates on all five root DOFs.
fn base() -> RootStiffness {
    let mut k = [[0.0; 5]; 5];
    for (i, v) in [5e5, 3e5, 5e5, 3e5, 4e4].into_iter().enumerate() {
        k[i][i] = v;
    }
    RootStiffness { k }
}

/// The scale of a parameter at zero: a tenth for lengths, angles in
/// degrees and dimensionless ones, one otherwise.
fn unit_of(unit: &str) -> f64 {
    if matches!(unit, "m" | "1" | "deg") {
        0.1
    } else {
        1.0
    }
}

/// Worst normalized error over every valid entry: `|dλ − dλ_fd| · s_p / |λ|`
/// with `s_p = |p|` (or `unit` where `p = 0`), `dλ_fd` the central difference
/// of the public solve at `p ± 1e-5 s_p`.
fn check(rotor: &Rotor, op: &Operating, params: &[(String, f64)], tol: f64) -> f64 {
    let names: Vec<&str> = params.iter().map(|p| p.0.as_str()).collect();
    let s = rotor.sensitivities(op, &names, Method::Lagrange).unwrap();
    let base = rotor.modes(op, Method::Lagrange).unwrap();
    assert_eq!(s.eigenvalues, base.eigenvalues, "same solve, same order");
    let mut worst = 0.0f64;
    for (j, (name, unit)) in params.iter().enumerate() {
        let p = s.values[j];
        let sp = if p != 0.0 { p.abs() } else { *unit };
        let h = 1e-5 * sp;
        // A parameter at the edge of its range (a flexbeam's mass per
        // length at 0, below which the input is refused and above which
        // the beam gains coordinates) has no central difference.
        if with_param(rotor, op, name, p - h).is_err() || with_param(rotor, op, name, p + h).is_err() {
            eprintln!("{name} = {p}: at the edge of its range, no central difference");
            continue;
        }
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

/// The rotor of one registry entry: a random blade, the base and the
/// entry's example (named after its type), and a coned, pitched speed.
fn rotor_of(rng: &mut Rng, entry: &rotormodes::retention::Entry) -> (Rotor, Operating) {
    let b = blade(rng);
    let mut uniform = || rng.next();
    let kind = (entry.example)(&mut Draw::new(b.attachment(), &mut uniform));
    assert_eq!(kind.type_name(), entry.tag);
    let mut r = Retention::free();
    r.add(Some("base"), base()).unwrap();
    r.add(None, kind).unwrap();
    let op = Operating {
        rpm: rng.uniform(200.0, 350.0),
        collective_deg: rng.uniform(2.0, 10.0),
        coning_deg: rng.uniform(1.0, 5.0),
    };
    (Rotor::new(b, r), op)
}

#[test]
fn every_element_matches_central_differences_on_random_designs() {
    let mut rng = Rng(12);
    for entry in PartKind::REGISTRY {
        for _ in 0..2 {
            let (rotor, op) = rotor_of(&mut rng, entry);
            let part = &rotor.retention().parts()[1];
            let element = part.kind.element();
            // Each declared design parameter by its bare name where the
            // element shares it, else as `part.param`, and the operating point.
            let mut params: Vec<(String, f64)> = vec![];
            for d in entry.params {
                for &n in d.design {
                    let name = if element.shares(n) { n.to_string() } else { format!("{}.{n}", part.name) };
                    params.push((name, unit_of(d.unit)));
                }
            }
            for n in ["rpm", "collective_deg", "coning_deg"] {
                params.push((n.into(), 1.0));
            }
            let worst = check(&rotor, &op, &params, 1e-6);
            eprintln!("{}: worst normalized error {worst:.2e}", entry.tag);
        }
    }
}

#[test]
fn every_element_survives_the_input_file() {
    let mut rng = Rng(7);
    for entry in PartKind::REGISTRY {
        let (rotor, _) = rotor_of(&mut rng, entry);
        let text = rotor.retention().to_toml().unwrap();
        let back = Retention::from_toml(&text).unwrap();
        assert_eq!(&back, rotor.retention(), "{}: {text}", entry.tag);
    }
}

#[test]
fn every_element_balances_its_energy() {
    let mut rng = Rng(21);
    for entry in PartKind::REGISTRY {
        let (rotor, op) = rotor_of(&mut rng, entry);
        let m = rotor.modes(&op, Method::Lagrange).unwrap();
        let e = m.energy_by_part().unwrap();
        assert_eq!(e.strain.len(), m.len());
        // The blade's centrifugal share and a root mass's (its centrifugal
        // block Ω²K, docs/theory.md §3 "Root hardware mass") take either sign.
        let cf = e.columns.iter().position(|c| c == BLADE_CENTRIFUGAL).unwrap();
        let signed =
            |j: usize| j == cf || rotor.retention().parts().get(j).is_some_and(|p| p.kind.element().mass().is_some());
        let diss = e.dissipation();
        for k in 0..m.len() {
            let s: f64 = e.strain[k].iter().sum();
            assert!((s - 1.0).abs() < 1e-10, "{} mode {k}: strain shares sum to {s}", entry.tag);
            for (j, &x) in e.strain[k].iter().enumerate() {
                assert!(signed(j) || x > -1e-10, "{} mode {k} column {}: {x}", entry.tag, e.columns[j]);
            }
            let d: f64 = diss[k].iter().sum();
            assert!(d == 0.0 || (d - 1.0).abs() < 1e-10, "{} mode {k}: dissipation shares sum to {d}", entry.tag);
        }
    }
}

#[test]
fn declarations_match_the_elements() {
    let mut rng = Rng(3);
    for entry in PartKind::REGISTRY {
        let (rotor, _) = rotor_of(&mut rng, entry);
        let part = &rotor.retention().parts()[1];
        // The declared design names are the element's parameters, in order.
        let declared: Vec<&str> = entry.params.iter().flat_map(|d| d.design.iter().copied()).collect();
        let actual: Vec<&str> = part.kind.element().params().into_iter().map(|p| p.0).collect();
        assert_eq!(declared, actual, "{}", entry.tag);
        assert_eq!(part.kind.declared().len(), entry.params.len());
        assert!(!entry.doc.is_empty());
        // Leaving out every parameter with a default reads the default.
        let text = rotor.retention().to_toml().unwrap();
        let table: toml::Table = text.parse().unwrap();
        let mut t = table["retention"].as_array().unwrap()[1].as_table().unwrap().clone();
        for d in entry.params {
            if d.default != Fallback::Required {
                t.remove(d.name);
            }
        }
        let mut doc = toml::Table::new();
        doc.insert("retention".into(), toml::Value::Array(vec![toml::Value::Table(t)]));
        let back = Retention::from_toml(&toml::to_string(&doc).unwrap()).unwrap();
        let kind = &back.parts()[0].kind;
        let values = kind.element().params();
        for d in entry.params {
            match d.default {
                Fallback::Number(x) => {
                    for &n in d.design {
                        let v = values.iter().find(|p| p.0 == n).unwrap().1;
                        // A table's scale is 1 whatever the table's default.
                        let x = if n.ends_with("_scale") { 1.0 } else { x };
                        assert!(v == x, "{}.{n}: default {x}, read {v}", entry.tag);
                    }
                }
                Fallback::Vector3(x) => {
                    for (i, &n) in d.design.iter().enumerate() {
                        let v = values.iter().find(|p| p.0 == n).unwrap().1;
                        assert!(v == x[i], "{}.{n}: default {}, read {v}", entry.tag, x[i]);
                    }
                }
                Fallback::Required | Fallback::Counts(_) | Fallback::Name(_) => {}
            }
        }
    }
}
