#![allow(clippy::needless_range_loop)]
//! Tabulated properties as design parameters (docs/theory.md §8, "Table
//! scales"): a scale on a whole table of a flexbeam (`flexbeam.ei_lag_scale`,
//! …) against
//! - the same table multiplied by hand in the input file (an independent
//!   construction: the scale is the table it stands for);
//! - the closed-form end stiffness of a uniform Euler-Bernoulli cantilever,
//!   `EI·[[12/L³, 6/L²], [6/L², 4/L]]` and `GJ/L` (Przemieniecki, *Theory of
//!   Matrix Structural Analysis*, 1968, §5.2), linear in the scale;
//! - central differences of the public solve (`O(h²)`, any numerical
//!   analysis text) for the analytic sensitivities.

use faer::c64;
use rotormodes::analysis::{with_param, Validity};
use rotormodes::retention::Flexbeam;
use rotormodes::{Method, Operating, Retention, Rotor};

const BEARINGLESS: &str = include_str!("../../python/rotormodes/examples/bearingless.toml");

/// Worst normalized error `|dλ − dλ_fd| · |p| / |λ|` over every valid
/// entry, `dλ_fd` the central difference of the solve at `p(1 ± 1e-5)`.
fn check(rotor: &Rotor, op: &Operating, names: &[&str], tol: f64) -> f64 {
    let s = rotor.sensitivities(op, names, Method::Lagrange).unwrap();
    let mut worst = 0.0f64;
    for (j, name) in names.iter().enumerate() {
        let p = s.values[j];
        let h = 1e-5 * p.abs();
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
            let near = |l: &[c64], sgn: f64| {
                let want = lam + d * (sgn * h);
                *l.iter().min_by(|a, b| (*a - want).norm().total_cmp(&(*b - want).norm())).unwrap()
            };
            let fd = (near(&lp, 1.0) - near(&lm, -1.0)) / (2.0 * h);
            let err = (fd - d).norm() * p.abs() / lam.norm();
            assert!(
                err <= tol,
                "{name}, mode {k} ({}): analytic {d}, central difference {fd}, error {err:.2e}",
                s.kinds[k]
            );
            worst = worst.max(err);
        }
    }
    worst
}

fn bearingless() -> (Rotor, Operating) {
    let rotor = Rotor::from_toml(BEARINGLESS).unwrap();
    let op = rotor.default_operating();
    (rotor, op)
}

/// The bearingless example with the line `key = [...]` of its flexbeam
/// replaced by `values`.
fn with_table(text: &str, key: &str, values: &[f64]) -> String {
    let start = text.find(&format!("\n{key} = [")).unwrap() + 1;
    let end = start + text[start..].find('\n').unwrap();
    let list: Vec<String> = values.iter().map(|x| format!("{x:e}")).collect();
    format!("{}{key} = [{}]{}", &text[..start], list.join(", "), &text[end..])
}

const TABLES: [(&str, [f64; 3]); 4] = [
    ("ei_lag", [1.6e5, 1.2e5, 1.0e5]),
    ("ei_flap", [4.0e3, 3.0e3, 2.5e3]),
    ("gj", [1000.0, 800.0, 700.0]),
    ("twist_deg", [4.0, 2.0, 0.0]),
];

#[test]
fn every_flexbeam_table_has_a_scale() {
    let (rotor, _) = bearingless();
    let names = rotor.retention().param_names();
    for n in Flexbeam::SCALES {
        let full = format!("flexbeam.{n}");
        assert!(names.contains(&full), "{full} in {names:?}");
        assert_eq!(rotor.retention().param(&full).unwrap(), 1.0);
        assert_eq!(rotor.retention().param_unit(&full).unwrap(), "1");
    }
    // A rigidity's scale must be positive, a mass's non-negative: typed
    // errors naming the field.
    let bad = rotor.retention().with_params(&[("flexbeam.ei_lag_scale", 0.0)]).unwrap_err().to_string();
    assert!(bad.contains("flexbeam.ei_lag_scale"), "{bad}");
    let bad = rotor.retention().with_params(&[("flexbeam.mass_scale", -1.0)]).unwrap_err().to_string();
    assert!(bad.contains("flexbeam.mass_scale"), "{bad}");
    // An unknown name lists what exists, nearest first.
    let bad = rotor.retention().with_params(&[("flexbeam.ei_lag_scal", 1.0)]).unwrap_err().to_string();
    assert!(bad.contains("did you mean `flexbeam.ei_lag_scale`"), "{bad}");
}

#[test]
fn a_scaled_table_is_the_table_multiplied_by_hand() {
    let (rotor, op) = bearingless();
    let s = 1.37;
    for (key, table) in TABLES {
        let scaled = rotor.retention().with_params(&[(&format!("flexbeam.{key}_scale"), s)]).unwrap();
        let by_hand = Rotor::from_toml(&with_table(BEARINGLESS, key, &table.map(|x| x * s))).unwrap();
        let a = rotor.with_retention(scaled).modes(&op, Method::Lagrange).unwrap();
        let b = by_hand.modes(&op, Method::Lagrange).unwrap();
        assert_eq!(a.len(), b.len());
        for k in 0..a.len() {
            let (x, y) = (a.eigenvalues[k], b.eigenvalues[k]);
            assert!((x - y).norm() <= 1e-12 * y.norm(), "{key}: mode {k}: {x} vs {y}");
        }
        // Scaling back gives the table as given.
        let back = rotor
            .retention()
            .with_params(&[(&format!("flexbeam.{key}_scale"), s), (&format!("flexbeam.{key}_scale"), 1.0)])
            .unwrap();
        assert_eq!(
            back.find::<Flexbeam>().unwrap().1.stiffness(1e4, 0.1),
            rotor.retention().find::<Flexbeam>().unwrap().1.stiffness(1e4, 0.1)
        );
    }
    // A flexbeam with mass: its mass table by its scale.
    let text =
        BEARINGLESS.replace("twist_deg = [4.0, 2.0, 0.0]", "twist_deg = [4.0, 2.0, 0.0]\nmass = [2.0, 1.5, 1.0]");
    let with_mass = Rotor::from_toml(&text).unwrap();
    let scaled = with_mass.retention().with_params(&[("flexbeam.mass_scale", s)]).unwrap();
    let by_hand = Rotor::from_toml(&with_table(&text, "mass", &[2.0 * s, 1.5 * s, 1.0 * s])).unwrap();
    let a = with_mass.with_retention(scaled).modes(&op, Method::Lagrange).unwrap();
    let b = by_hand.modes(&op, Method::Lagrange).unwrap();
    for k in 0..a.len() {
        let (x, y) = (a.eigenvalues[k], b.eigenvalues[k]);
        assert!((x - y).norm() <= 1e-12 * y.norm(), "mass: mode {k}: {x} vs {y}");
    }
}

#[test]
fn a_uniform_flexbeams_end_stiffness_scales_with_its_rigidity() {
    // Untwisted, massless, no tension: the Euler-Bernoulli cantilever's end
    // stiffness (Przemieniecki §5.2) times the scale.
    let (l, ei, gj) = (0.6, 2.0e4, 900.0);
    let mut r = Retention::free();
    r.add(Some("fb"), Flexbeam::new(vec![0.0, 0.3, l], ei, 3.0 * ei, gj)).unwrap();
    for s in [0.5, 1.0, 2.5] {
        let scaled = r.with_params(&[("fb.ei_lag_scale", s), ("fb.gj_scale", s * s)]).unwrap();
        let k = scaled.find::<Flexbeam>().unwrap().1.stiffness(0.0, 0.0);
        let want = [12.0 * s * ei / l.powi(3), 6.0 * s * ei / (l * l), 4.0 * s * ei / l];
        let got = [k[0][0], k[0][1].abs(), k[1][1]];
        for i in 0..3 {
            assert!((got[i] - want[i]).abs() <= 1e-9 * want[i], "s = {s}: {got:?} vs {want:?}");
        }
        let want_phi = s * s * gj / l;
        assert!((k[4][4] - want_phi).abs() <= 1e-12 * want_phi, "{} vs {want_phi}", k[4][4]);
        // The flap block is the unscaled table's.
        assert!((k[3][3] - 4.0 * 3.0 * ei / l).abs() <= 1e-9 * 12.0 * ei / l);
    }
}

#[test]
fn flexbeam_scales_match_central_differences() {
    let (rotor, op) = bearingless();
    let names: Vec<String> = Flexbeam::SCALES.iter().map(|n| format!("flexbeam.{n}")).collect();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let worst = check(&rotor, &op, &names, 1e-6);
    eprintln!("flexbeam scales: worst normalized error {worst:.2e}");
    // At rest (no tension) and in hover collective 0 too.
    let worst = check(&rotor, &Operating::rpm(0.0), &names, 1e-6);
    eprintln!("flexbeam scales at rest: worst normalized error {worst:.2e}");
}
