//! The fuzz target of the Rust input layer: one input is tried as an input
//! file (`Rotor::from_toml`, its validation, then a solve) and, read as
//! numbers, as arguments to the constructors behind the Python builders
//! (`Blade::new`, `Retention::add` with every element). Whatever the bytes,
//! each call returns a value or a typed error: a panic is a bug.

use rotormodes::retention::{
    Angular, Clamp, FlapSnubber, Flexstrap, Hinge, LagDamper, LagSnubber, PitchLink, Point, RootSprings, RootStiffness,
};
use rotormodes::{AngularDof, Blade, HingeKind, Method, ModeCounts, Operating, PartKind, Retention, Rotor, Sections};

/// Numbers drawn from the input: each 8 bytes an `f64` (any bit pattern:
/// NaN, inf, subnormal, negative zero), cycling; small counts from bytes.
struct Draw<'a> {
    data: &'a [u8],
    at: usize,
}

impl Draw<'_> {
    fn byte(&mut self) -> u8 {
        if self.data.is_empty() {
            return 0;
        }
        let b = self.data[self.at % self.data.len()];
        self.at += 1;
        b
    }
    fn f64(&mut self) -> f64 {
        let mut b = [0u8; 8];
        for x in &mut b {
            *x = self.byte();
        }
        // Half the draws are "plausible" (a finite magnitude 1e-3..1e7,
        // either sign), so that validation passes often enough to reach
        // the assembly and the solvers; the rest are raw bit patterns.
        if b[0] & 1 == 0 {
            let u = u64::from_le_bytes(b) >> 12;
            let x = 10f64.powf(-3.0 + 10.0 * (u as f64 / (1u64 << 52) as f64));
            if b[1] & 1 == 0 {
                x
            } else {
                -x
            }
        } else {
            f64::from_le_bytes(b)
        }
    }
    fn small(&mut self, n: u8) -> usize {
        (self.byte() % n) as usize
    }
}

fn element(d: &mut Draw) -> PartKind {
    match d.small(11) {
        0 => PartKind::Point(Point {
            at: [d.f64(), d.f64(), d.f64()],
            direction: [d.f64(), d.f64(), d.f64()],
            k: d.f64(),
            c: d.f64(),
            loss_factor: d.f64(),
        }),
        1 => PartKind::Angular(Angular {
            dof: [AngularDof::Xi, AngularDof::Beta, AngularDof::Phi][d.small(3)],
            k: d.f64(),
            c: d.f64(),
            loss_factor: d.f64(),
        }),
        2 => {
            PartKind::Hinge(Hinge { at: d.f64(), kind: [HingeKind::Flap, HingeKind::Lag, HingeKind::Both][d.small(3)] })
        }
        3 => PartKind::RootSprings(RootSprings {
            k_y: d.f64(),
            k_z: d.f64(),
            k_xi: d.f64(),
            k_beta: d.f64(),
            k_theta: d.f64(),
        }),
        4 => PartKind::PitchLink(PitchLink { k_c: d.f64(), e_theta: d.f64(), delta3_deg: d.f64(), hinge: d.f64() }),
        5 => {
            PartKind::LagSnubber(LagSnubber { k_sxi: d.f64(), lever: d.f64(), h: d.f64(), hinge: d.f64(), c: d.f64() })
        }
        6 => PartKind::FlapSnubber(FlapSnubber {
            k_sbeta: d.f64(),
            lever: d.f64(),
            h: d.f64(),
            hinge: d.f64(),
            c: d.f64(),
        }),
        7 => PartKind::LagDamper(LagDamper { c_xi: d.f64(), eps_xi: d.f64(), k: d.f64(), loss_factor: d.f64() }),
        8 => PartKind::Flexstrap(Flexstrap {
            length_f: d.f64(),
            ei_lag_f: d.f64(),
            ei_flap_f: d.f64(),
            gj_f: d.f64(),
            ea: f64::INFINITY,
        }),
        9 => {
            let mut k = [[0.0; 5]; 5];
            for row in &mut k {
                for x in row.iter_mut() {
                    *x = d.f64();
                }
            }
            PartKind::RootStiffness(RootStiffness { k })
        }
        _ => PartKind::Clamp(Clamp {}),
    }
}

fn solve(rotor: &Rotor, op: &Operating) {
    for method in [Method::Lagrange, Method::Pseudo, Method::Descriptor] {
        if let Ok(m) = rotor.modes(op, method) {
            // What a result holds is finite (docs/theory.md, "Solver edge cases").
            assert!(m.frequency().iter().all(|f| f.is_finite()), "non-finite frequency from {method:?}");
            let _ = m.condition();
        }
    }
    let _ = rotor.modes_checked(op, Method::Lagrange);
    let _ = rotormodes::analysis::divergence(rotor, 0.0, 0.0);
}

/// Runs one input; panics only on a bug. Returns whether the input was a
/// valid input file.
pub fn run(data: &[u8]) -> bool {
    let mut valid = false;
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(rotor) = Rotor::from_toml(text) {
            valid = true;
            solve(&rotor, &rotor.default_operating());
            let _ = rotor.to_toml().map(|t| Rotor::from_toml(&t).expect("a written file reads back"));
        }
    }
    let mut d = Draw { data, at: 0 };
    let n = 2 + d.small(3);
    let col = |d: &mut Draw| (0..n).map(|_| d.f64()).collect::<Vec<f64>>();
    let span: Vec<f64> = {
        let mut s = col(&mut d);
        s[0] = 0.0;
        s
    };
    let sections = Sections {
        span,
        mass: col(&mut d),
        i_yy: col(&mut d),
        i_zz: col(&mut d),
        ei_flap: col(&mut d),
        ei_lag: col(&mut d),
        gj: col(&mut d),
        twist_deg: col(&mut d),
    };
    let masses = (0..d.small(2)).map(|_| (d.f64(), d.f64())).collect();
    let modes = ModeCounts::new(d.small(4), d.small(4), d.small(3));
    let (radius, attachment) = (d.f64(), d.f64());
    let Ok(blade) = Blade::new(radius, attachment, sections, masses, modes) else { return valid };
    let mut ret = Retention::free();
    for _ in 0..d.small(4) {
        let name = if d.byte() & 1 == 0 { None } else { Some("part") };
        let _ = ret.add(name, element(&mut d));
    }
    let op = Operating { rpm: d.f64(), collective_deg: d.f64(), coning_deg: d.f64() };
    solve(&Rotor::new(blade, ret), &op);
    valid
}
