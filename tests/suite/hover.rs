//! Hover (docs/theory.md §9): the in-vacuo limit, and the design
//! sensitivities of the hover modes against central differences of the
//! whole hover solve.

use rotormodes::aero::{Aerodynamics, Chord};
use rotormodes::hover::HoverPoint;
use rotormodes::{Method, ModeCounts, Operating};

fn air() -> Aerodynamics {
    let mut a = Aerodynamics::new(4, Chord::Constant(0.45)).unwrap();
    a.root_cutout = Some(1.7);
    a
}

#[test]
fn vanishing_air_gives_the_in_vacuo_modes() {
    // With ρ → 0 and no precone the steady state is the undeflected blade
    // and the hover modes must be Rotor::modes (docs/theory.md §9: at
    // q = 0 the exact kinematics are §2's matrices). Paper Cases I and II:
    // springs or hinge, pitch link, snubbers, damper; no collective (the
    // propeller moment of a pitched blade would turn the flexible pitch link).
    // (With precone a hinged blade in vacuum falls into the plane of
    // rotation: the in-vacuo model's coning is held by lift.)
    for name in ["I", "II"] {
        let rotor = rotormodes::paper::case(name, ModeCounts::new(3, 3, 2), &[]).unwrap();
        let mut thin = air();
        thin.air_density = 1e-12;
        let p = HoverPoint { rpm: 286.0, collective_deg: 0.0, precone_deg: 0.0 };
        let h = rotor.hover(&p, &thin).unwrap();
        let m = rotor.modes(&Operating { rpm: 286.0, collective_deg: 0.0, coning_deg: 0.0 }, Method::Lagrange).unwrap();
        assert_eq!(h.modes.len(), m.len());
        for (a, b) in h.modes.eigenvalues.iter().zip(&m.eigenvalues) {
            assert!((a - b).norm() < 1e-8 * b.norm(), "case {name}: {a} vs {b}");
        }
        assert!(h.equilibrium.thrust.abs() < 1e-6);
    }
}

#[test]
fn sensitivities_match_differences_of_the_hover_solve() {
    // dλ/dp of every mode, analytic rows + differenced steady state,
    // against central differences of Rotor::hover itself (each mode
    // matched by nearest eigenvalue), on paper Case II in hover at 8°.
    let rotor = rotormodes::paper::case("II", ModeCounts::new(2, 2, 1), &[("delta3_deg", 20.0)]).unwrap();
    let a = air();
    let p = HoverPoint { rpm: 286.0, collective_deg: 8.0, precone_deg: 1.0 };
    let params = [
        "k_c",
        "delta3_deg",
        "k_sxi",
        "c_xi",
        "rpm",
        "collective_deg",
        "precone_deg",
        "chord",
        "lift_slope",
        "drag_coefficient",
        "air_density",
    ];
    let s = rotor.hover_sensitivities(&p, &a, &params).unwrap();
    let base = rotor.hover(&p, &a).unwrap();
    for (j, &name) in params.iter().enumerate() {
        let v = s.values[j];
        let h = 1e-4 * v.abs().max(1e-2);
        let at = |x: f64| {
            let (r, pt, ai) = match name {
                "rpm" => (rotor.clone(), HoverPoint { rpm: x, ..p }, a.clone()),
                "collective_deg" => (rotor.clone(), HoverPoint { collective_deg: x, ..p }, a.clone()),
                "precone_deg" => (rotor.clone(), HoverPoint { precone_deg: x, ..p }, a.clone()),
                "chord" | "lift_slope" | "drag_coefficient" | "air_density" => {
                    (rotor.clone(), p, a.with_param(name, x).unwrap())
                }
                _ => (rotor.with_retention(rotor.retention().with_params(&[(name, x)]).unwrap()), p, a.clone()),
            };
            r.hover(&pt, &ai).unwrap().modes.eigenvalues
        };
        let (up, dn) = (at(v + h), at(v - h));
        for (k, l0) in base.modes.eigenvalues.iter().enumerate().take(4) {
            let near =
                |e: &Vec<faer::c64>| *e.iter().min_by(|x, y| (*x - l0).norm().total_cmp(&(*y - l0).norm())).unwrap();
            let fd = (near(&up) - near(&dn)) / (2.0 * h);
            let an = s.d_eigenvalue[k][j];
            let scale = l0.norm() / v.abs().max(1e-2);
            assert!((an - fd).norm() < 1e-5 * scale, "{name}, mode {k}: {an} vs {fd}");
        }
    }
}
