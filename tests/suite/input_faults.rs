//! Counts, speeds and values the core owns: refused by name before any
//! solve (never a panic, an allocation of a nonsense size or a numerical
//! failure), and the plausibility notices on values far outside what rotor
//! blades have. Blades of many stations cost linear time to build (the
//! tail integrals, checked here against closed forms on a tapered blade).

use rotormodes::analysis::{campbell, check_n_modes, sweep, MAX_N_MODES};
use rotormodes::batch::{self, Designs};
use rotormodes::plausibility::{MASS_PER_LENGTH_PER_R2, RADIUS_M, STIFFNESS, TIP_SPEED};
use rotormodes::{paper, Blade, Error, Method, ModeCounts, Operating, Retention, Rotor, Sections};

fn case_i() -> Rotor {
    paper::case("I", ModeCounts::default(), &[]).unwrap()
}

fn field(e: &Error) -> &str {
    e.field().unwrap_or("")
}

#[test]
fn n_modes_outside_1_to_max_is_refused_by_every_analysis() {
    let rotor = case_i();
    let op = Operating::rpm(286.0);
    for n in [0, MAX_N_MODES + 1, usize::MAX] {
        assert_eq!(field(&check_n_modes(n).unwrap_err()), "n_modes");
        let e = campbell(&rotor, &[0.0, 286.0], n, &op, Method::Lagrange).unwrap_err();
        assert_eq!((field(&e), e.value()), ("n_modes", Some(n.to_string())));
        let e = sweep(&rotor, &op, &[("k_c", &[1e6])], n, Method::Lagrange).unwrap_err();
        assert_eq!(field(&e), "n_modes");
        // The batch refuses before allocating variants × n_modes results.
        let d = Designs { names: vec!["k_c".into()], values: vec![vec![1e6]] };
        let e = batch::solve(&rotor, &op, &d, n, false, Method::Lagrange).unwrap_err();
        assert_eq!(field(&e), "n_modes");
    }
    assert!(check_n_modes(1).is_ok() && check_n_modes(MAX_N_MODES).is_ok());
}

#[test]
fn an_empty_sweep_names_its_values() {
    let rotor = case_i();
    let op = Operating::rpm(286.0);
    let e = sweep(&rotor, &op, &[("delta3_deg", &[])], 4, Method::Lagrange).unwrap_err();
    assert_eq!(field(&e), "values");
    assert!(e.to_string().contains("delta3_deg") && !e.to_string().contains("rpm"), "{e}");
    let e = sweep(&rotor, &op, &[("delta3_deg", &[0.0]), ("k_c", &[])], 4, Method::Lagrange).unwrap_err();
    assert_eq!(field(&e), "values2");
    let e = campbell(&rotor, &[], 4, &op, Method::Lagrange).unwrap_err();
    assert_eq!(field(&e), "rpm");
}

#[test]
fn an_absurd_speed_is_an_input_error_naming_rpm() {
    let rotor = case_i();
    for rpm in [1e154, 1.0001e7, f64::INFINITY, -1.0] {
        let e = rotor.modes(&Operating::rpm(rpm), Method::Lagrange).unwrap_err();
        assert!(matches!(e, Error::InvalidValue { .. }), "{e}");
        assert_eq!((field(&e), e.value()), ("rpm", Some(rpm.to_string())));
        let e = campbell(&rotor, &[0.0, 286.0, rpm], 3, &Operating::default(), Method::Lagrange).unwrap_err();
        assert_eq!(field(&e), "rpm[2]");
    }
    // The limit itself still solves, to finite frequencies.
    let m = rotor.modes(&Operating::rpm(rotormodes::rotor::MAX_RPM), Method::Lagrange).unwrap();
    assert!(m.frequency().iter().all(|f| f.is_finite()));
}

/// A tapered blade (mass per length 40 → 10 kg/m linearly) on `n` stations
/// crowded towards both ends.
fn tapered(n: usize) -> Blade {
    let len = 7.0;
    let span: Vec<f64> =
        (0..n).map(|i| 0.5 * len * (1.0 - (std::f64::consts::PI * i as f64 / (n - 1) as f64).cos())).collect();
    let mass: Vec<f64> = span.iter().map(|s| 40.0 - 30.0 * s / len).collect();
    let one = vec![1.0; n];
    let s = Sections {
        mass,
        i_yy: vec![0.01; n],
        i_zz: vec![0.1; n],
        ei_flap: vec![5e4; n],
        ei_lag: vec![5e5; n],
        gj: vec![3e4; n],
        twist_deg: one.iter().map(|_| 0.0).collect(),
        span,
    };
    Blade::new(7.5, 0.5, s, vec![], ModeCounts::new(3, 3, 2)).unwrap()
}

#[test]
fn many_stations_give_the_closed_form_mass_and_tension() {
    // m(s) = 40 − 30 s/L is exact under linear interpolation at any
    // stations: the mass is ∫m = 25 L = 175 kg, and the root tension per Ω²
    // is ∫ m (e + s) ds = e·175 + (20 L² − 10 L²) = 0.5·175 + 490 kg·m
    // (the blade's own centrifugal force, by hand).
    for n in [2, 37, 2000] {
        let b = tapered(n);
        assert!((b.total_mass() - 175.0).abs() <= 1e-10 * 175.0, "{n}: {}", b.total_mass());
        let bm = b.matrices(0.0, 0.0).unwrap();
        let t = 0.5 * 175.0 + 490.0;
        assert!((bm.tension_root - t).abs() <= 1e-10 * t, "{n}: {} vs {t}", bm.tension_root);
    }
}

#[test]
fn plausible_blades_give_no_notice_and_absurd_ones_name_the_field() {
    assert!(case_i().implausible().is_empty());
    assert!(tapered(5).implausible().is_empty());
    let uniform = |r: f64, m: f64, ei: f64| {
        let s = Sections::uniform(r - 0.1, m, 0.01, 0.1, ei, 10.0 * ei, ei);
        Blade::new(r, 0.1, s, vec![], ModeCounts::new(2, 2, 1)).unwrap()
    };
    let fields = |b: &Blade| b.implausible().iter().map(|n| n.field.clone()).collect::<Vec<_>>();
    assert_eq!(fields(&uniform(6.1, 1e4, 1e5)), ["mass"]);
    assert_eq!(fields(&uniform(5500.0, 5e4, 1e12)), ["radius"]);
    assert_eq!(fields(&uniform(6.1, 14.0, 1e16)), ["ei_flap", "ei_lag", "gj"]);
    let note = &uniform(6.1, 1e4, 1e5).implausible()[0];
    let r2 = 6.1 * 6.1;
    assert_eq!(note.usual, (MASS_PER_LENGTH_PER_R2.0 * r2, MASS_PER_LENGTH_PER_R2.1 * r2));
    let text = note.to_string();
    assert!(text.starts_with("`mass` = 10000 kg/m (mean over the span") && !text.contains('\n'), "{text}");
    assert!(RADIUS_M.1 >= 300.0 && STIFFNESS.0 < 1e-3);
    // The speed: tip speed Ω R against TIP_SPEED.
    let rotor = Rotor::new(uniform(10.0, 30.0, 1e6), Retention::clamped());
    let limit = TIP_SPEED / 10.0 * 30.0 / std::f64::consts::PI;
    assert!(rotor.implausible_speed(0.99 * limit).is_none());
    let n = rotor.implausible_speed(1.01 * limit).unwrap();
    assert_eq!(n.field, "rpm");
    assert!((n.usual.1 - limit).abs() < 1e-9 * limit);
}
