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
    check_modes(rotor, op, names, tol, false)
}

/// [`check`], over the converged modes only when `converged` ([`rotormodes::Modes::converged`]).
fn check_modes(rotor: &Rotor, op: &Operating, names: &[&str], tol: f64, converged: bool) -> f64 {
    let s = rotor.sensitivities(op, names, Method::Lagrange).unwrap();
    let ok = rotor.modes(op, Method::Lagrange).unwrap().converged();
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
            if s.validity[k][j] != Validity::Valid || (converged && !ok[k]) {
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

// ------------------------------------------------------------------ blade

use rotormodes::blade::{Basis, Sections, BLADE_SCALES};
use rotormodes::{Blade, ModeCounts};

/// A tapered, twisted blade with two point masses on the bearingless
/// example's root (its `i_yy`/`i_zz` in a constant ratio, so every scale
/// keeps the cantilever basis).
fn tapered(basis: Basis) -> (Rotor, Operating) {
    let (rotor, op) = bearingless();
    let l = rotor.blade().length();
    let sections = Sections {
        span: vec![0.0, 0.3 * l, l],
        mass: vec![9.0, 7.0, 5.0],
        i_yy: vec![0.003, 0.002, 0.0015],
        i_zz: vec![0.09, 0.06, 0.045],
        ei_flap: vec![6e4, 4e4, 2e4],
        ei_lag: vec![9e5, 6e5, 3e5],
        gj: vec![2e4, 1.5e4, 1e4],
        twist_deg: vec![0.0, -3.0, -8.0],
    };
    let blade = Blade::new_with_basis(
        rotor.blade().radius(),
        rotor.blade().attachment(),
        sections,
        vec![(0.5 * l, 1.5), (l, 0.8)],
        ModeCounts::new(4, 4, 2),
        basis,
    )
    .unwrap();
    (rotor.with_blade(blade), op)
}

fn blade_names(rotor: &Rotor) -> Vec<String> {
    rotor.blade().param_names()
}

#[test]
fn every_blade_column_and_point_mass_is_a_parameter() {
    let (rotor, _) = tapered(Basis::Cantilever);
    let names = rotor.param_names();
    for n in BLADE_SCALES {
        let full = format!("blade.{n}");
        assert!(names.contains(&full), "{full}");
        assert_eq!(rotor.param(&full).unwrap(), 1.0);
        assert_eq!(rotor.param_unit(&full).unwrap(), "1");
    }
    assert_eq!(rotor.param("blade.point_masses[1].mass").unwrap(), 0.8);
    assert_eq!(rotor.param_unit("blade.point_masses[0].mass").unwrap(), "kg");
    // Typed errors naming the field; unknown names list what exists, nearest first.
    let bad = rotor.with_params(&[("blade.mass_scale", 0.0)]).unwrap_err().to_string();
    assert!(bad.contains("blade.mass_scale"), "{bad}");
    let bad = rotor.with_params(&[("blade.point_masses[2].mass", 1.0)]).unwrap_err().to_string();
    assert!(
        bad.contains("did you mean `blade.point_masses[0].mass`")
            || bad.contains("did you mean `blade.point_masses[1].mass`"),
        "{bad}"
    );
    let bad = rotor.with_params(&[("blade.ei_lg_scale", 1.0)]).unwrap_err().to_string();
    assert!(bad.contains("did you mean `blade.ei_lag_scale`"), "{bad}");
    let bad =
        rotor.sensitivities(&Operating::rpm(100.0), &["blade.gj_scal"], Method::Lagrange).unwrap_err().to_string();
    assert!(bad.contains("did you mean `blade.gj_scale`"), "{bad}");
}

#[test]
fn a_scaled_blade_column_is_the_column_multiplied_by_hand() {
    let (rotor, op) = tapered(Basis::Cantilever);
    let b = rotor.blade();
    let s = 1.37;
    for (i, n) in BLADE_SCALES.iter().enumerate() {
        let mut sec = b.sections().clone();
        let col = match i {
            0 => &mut sec.mass,
            1 => &mut sec.i_yy,
            2 => &mut sec.i_zz,
            3 => &mut sec.ei_flap,
            4 => &mut sec.ei_lag,
            5 => &mut sec.gj,
            _ => &mut sec.twist_deg,
        };
        for x in col.iter_mut() {
            *x *= s;
        }
        let by_hand = Blade::new(b.radius(), b.attachment(), sec, b.point_masses().to_vec(), b.modes()).unwrap();
        let a = rotor.with_params(&[(&format!("blade.{n}"), s)]).unwrap().modes(&op, Method::Lagrange).unwrap();
        let h = rotor.with_blade(by_hand).modes(&op, Method::Lagrange).unwrap();
        assert_eq!(a.len(), h.len());
        for k in 0..a.len() {
            let (x, y) = (a.eigenvalues[k], h.eigenvalues[k]);
            assert!((x - y).norm() <= 1e-12 * y.norm(), "{n}: mode {k}: {x} vs {y}");
        }
    }
    let mut pm = b.point_masses().to_vec();
    pm[0].1 = 2.5;
    let by_hand = Blade::new(b.radius(), b.attachment(), b.sections().clone(), pm, b.modes()).unwrap();
    let a = rotor.with_params(&[("blade.point_masses[0].mass", 2.5)]).unwrap().modes(&op, Method::Lagrange).unwrap();
    let h = rotor.with_blade(by_hand).modes(&op, Method::Lagrange).unwrap();
    for k in 0..a.len() {
        assert!((a.eigenvalues[k] - h.eigenvalues[k]).norm() <= 1e-12 * h.eigenvalues[k].norm());
    }
}

#[test]
fn a_uniform_cantilevers_frequencies_scale_as_the_root_of_stiffness_over_mass() {
    // Euler-Bernoulli cantilever (Blevins, *Formulas for Natural Frequency
    // and Mode Shape*, 1979, Table 8-1): ω_k = (β_k L)² √(EI/(m L⁴)),
    // β₁L = 1.87510407; torsion ω_k = (2k−1)π/(2L) √(GJ/I_p). At rest all
    // frequencies scale as √(EI-scale/mass-scale).
    let (m, iyy, izz, ef, el, gj) = (7.0, 0.002, 0.06, 4e4, 6e5, 1.5e4);
    let (r, e) = (5.0, 0.8);
    let l = r - e;
    let blade = Blade::uniform(r, e, m, iyy, izz, ef, el, gj, vec![], ModeCounts::new(3, 3, 2)).unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    let op = Operating::rpm(0.0);
    let base = rotor.modes(&op, Method::Lagrange).unwrap();
    let (a, b) = (3.3, 1.7);
    let scaled = rotor
        .with_params(&[
            ("blade.ei_flap_scale", a),
            ("blade.ei_lag_scale", a),
            ("blade.gj_scale", a),
            ("blade.mass_scale", b),
            ("blade.i_yy_scale", b),
            ("blade.i_zz_scale", b),
        ])
        .unwrap()
        .modes(&op, Method::Lagrange)
        .unwrap();
    let ratio = (a / b).sqrt();
    assert_eq!(base.len(), scaled.len());
    for k in 0..base.len() {
        let (w0, w1) = (base.frequency()[k], scaled.frequency()[k]);
        assert!((w1 - ratio * w0).abs() <= 1e-10 * w1, "mode {k}: {w1} vs {}", ratio * w0);
    }
    let b1 = 1.875_104_07_f64;
    let flap1 = b1 * b1 * (a * ef / (b * m * l.powi(4))).sqrt();
    let tors1 = std::f64::consts::PI / (2.0 * l) * (a * gj / (b * (iyy + izz))).sqrt();
    let f = scaled.frequency();
    let nearest = |w: f64| f.iter().map(|x| (x - w).abs() / w).fold(f64::INFINITY, f64::min);
    assert!(nearest(flap1) < 1e-8, "flap 1 {flap1}: {f:?}");
    assert!(nearest(tors1) < 1e-8, "torsion 1 {tors1}: {f:?}");
}

#[test]
fn blade_parameters_match_central_differences() {
    let (rotor, op) = tapered(Basis::Cantilever);
    let names = blade_names(&rotor);
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    let s = rotor.sensitivities(&op, &names, Method::Lagrange).unwrap();
    assert!(s.warnings.iter().all(|w| !w.contains("basis fixed")), "{:?}", s.warnings);
    let worst = check(&rotor, &op, &names, 1e-6);
    eprintln!("blade parameters at {} rpm: worst normalized error {worst:.2e}", op.rpm);
    let worst = check(&rotor, &Operating { rpm: 250.0, collective_deg: 4.0, coning_deg: 2.0 }, &names, 1e-6);
    eprintln!("blade parameters coned: worst normalized error {worst:.2e}");
    // With the flexbeam's own scales and the operating point, in one call.
    let mixed = ["blade.ei_lag_scale", "flexbeam.ei_lag_scale", "rpm", "blade.point_masses[1].mass"];
    let worst = check(&rotor, &op, &mixed, 1e-6);
    eprintln!("mixed: worst normalized error {worst:.2e}");
}

#[test]
fn the_enriched_basis_warns_that_its_derivative_keeps_it_fixed() {
    let (rotor, op) = tapered(Basis::enriched());
    let s = rotor.sensitivities(&op, &["blade.ei_lag_scale"], Method::Lagrange).unwrap();
    assert!(
        s.warnings.iter().any(|w| w.contains("basis fixed") && w.contains("blade.ei_lag_scale")),
        "{:?}",
        s.warnings
    );
    // Against differences of the blade rebuilt at each value (its basis
    // follows the scale): apart by the basis's own error only.
    let names = ["blade.ei_lag_scale", "blade.mass_scale", "blade.ei_flap_scale"];
    let worst = check_modes(&rotor, &op, &names, 1.0, true);
    eprintln!("enriched basis, fixed-basis derivative against the rebuilt blade's differences: {worst:.2e}");
}

#[test]
fn solve_for_and_batch_take_blade_parameters() {
    let (rotor, op) = tapered(Basis::Cantilever);
    // The lag mode's frequency at ei_lag_scale 1.2, then solved back for.
    let at = rotor.with_params(&[("blade.ei_lag_scale", 1.2)]).unwrap().modes(&op, Method::Lagrange).unwrap();
    let k = at.labels().iter().position(|n| n == "lag 1" || n.starts_with("lag 1 (")).unwrap();
    let want = at.frequency()[k];
    let solved = rotor
        .solve_for(
            &op,
            "blade.ei_lag_scale",
            "lag 1",
            rotormodes::analysis::Target::Frequency(want),
            (0.8, 2.0),
            Method::Lagrange,
        )
        .unwrap();
    assert!((solved.value - 1.2).abs() < 1e-8, "{solved:?}");
    let designs =
        rotormodes::batch::Designs { names: vec!["blade.mass_scale".into()], values: vec![vec![0.9], vec![1.1]] };
    let out = rotormodes::batch::solve(&rotor, &op, &designs, 3, false, Method::Lagrange).unwrap();
    for (i, v) in [0.9, 1.1].into_iter().enumerate() {
        let m = rotor.with_params(&[("blade.mass_scale", v)]).unwrap().modes(&op, Method::Lagrange).unwrap();
        for j in 0..3 {
            assert!((out.frequency[i * 3 + j] - m.frequency()[j]).abs() <= 1e-12 * m.frequency()[j]);
        }
    }
}

#[test]
fn on_a_clamped_blade_at_its_reference_speed_the_enriched_derivative_is_the_rebuilt_blades() {
    // The enriched basis holds the first two rotating clamped-blade modes
    // of each bending family at its reference speed (docs/theory.md §2):
    // there those modes lie in the basis at every scale, the basis's change
    // drops out of their eigenvalues to first order (Rayleigh's principle),
    // and the fixed-basis derivative is the rebuilt blade's.
    let (r, _) = tapered(Basis::enriched_at(350.0));
    let b = r.blade();
    let mut sec = b.sections().clone();
    sec.twist_deg = vec![0.0; 3];
    let blade = Blade::new_with_basis(b.radius(), b.attachment(), sec, b.point_masses().to_vec(), b.modes(), b.basis())
        .unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    let op = Operating::rpm(350.0);
    let names = ["blade.ei_lag_scale", "blade.ei_flap_scale", "blade.mass_scale", "blade.point_masses[1].mass"];
    let s = rotor.sensitivities(&op, &names, Method::Lagrange).unwrap();
    let mut worst = 0.0f64;
    for (j, name) in names.iter().enumerate() {
        let p = s.values[j];
        let h = 1e-5 * p;
        let solve = |v: f64| rotor.with_params(&[(name, v)]).unwrap().modes(&op, Method::Lagrange).unwrap();
        let (mp, mm) = (solve(p + h), solve(p - h));
        for mode in ["lag 1", "lag 2", "flap 1", "flap 2"] {
            let is = |l: &String| l == mode || l.starts_with(&format!("{mode} ("));
            let Some(k) = s.kinds.iter().position(is) else { panic!("{mode} in {:?}", s.kinds) };
            let at = |m: &rotormodes::Modes| m.frequency()[m.labels().iter().position(is).unwrap()];
            let fd = (at(&mp) - at(&mm)) / (2.0 * h);
            let d = s.d_frequency[k][j];
            let err = (fd - d).abs() * p / at(&mp);
            assert!(err < 1e-6, "{name}, {mode}: analytic {d}, rebuilt {fd}, error {err:.2e}");
            worst = worst.max(err);
        }
    }
    eprintln!("enriched, clamped at the reference speed: worst normalized error {worst:.2e}");
}
