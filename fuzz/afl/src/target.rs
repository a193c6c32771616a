//! The fuzz target of the Rust input layer: one input is tried as an input
//! file (`Rotor::from_toml`, its validation, then a solve) and, read as
//! numbers, as arguments to the constructors behind the Python builders
//! (`Blade::new`, `Retention::add` with every registered element type, its
//! parameters drawn from their declaration). Whatever the bytes,
//! each call returns a value or a typed error: a panic is a bug.

use rotormodes::retention::{Fallback, Shape};
use rotormodes::{Blade, Method, ModeCounts, Operating, PartKind, Retention, Rotor, Sections};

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

/// A TOML number for any `f64` (TOML spells the non-finite ones `nan`, `inf`).
fn toml_f64(x: f64) -> String {
    if x.is_nan() {
        "nan".into()
    } else if x.is_infinite() {
        if x > 0.0 { "inf" } else { "-inf" }.into()
    } else {
        format!("{x:?}")
    }
}

/// A drawn value of a declared parameter's shape, as TOML (`n` stations).
fn value(d: &mut Draw, shape: Shape, n: usize) -> String {
    let list = |d: &mut Draw, k: usize| (0..k).map(|_| toml_f64(d.f64())).collect::<Vec<_>>().join(", ");
    match shape {
        Shape::Number => toml_f64(d.f64()),
        Shape::Vector3 => format!("[{}]", list(d, 3)),
        Shape::Profile if d.byte() & 1 == 0 => toml_f64(d.f64()),
        Shape::Profile => format!("[{}]", list(d, n)),
        Shape::Stations => format!("[0.0, {}]", list(d, n - 1)),
        Shape::Counts => format!("[{}, {}, {}]", d.small(6), d.small(6), d.small(4)),
        Shape::Matrix5 => format!("[{}]", (0..5).map(|_| format!("[{}]", list(d, 5))).collect::<Vec<_>>().join(", ")),
        Shape::Choice(names) => format!("{:?}", names[d.small(names.len() as u8)]),
    }
}

/// An element of any registered type ([`PartKind::REGISTRY`]), its
/// parameters drawn by their declared shapes (those with a default
/// sometimes left out), read as the input file reads it; `None` where the
/// file refuses it.
fn element(d: &mut Draw) -> Option<PartKind> {
    let entry = &PartKind::REGISTRY[d.small(PartKind::REGISTRY.len() as u8)];
    let n = 2 + d.small(3);
    let mut text = format!("[[retention]]\ntype = {:?}\n", entry.tag);
    for p in entry.params {
        if p.default != Fallback::Required && d.byte() & 3 == 0 {
            continue;
        }
        text += &format!("{} = {}\n", p.name, value(d, p.shape, n));
    }
    let r = Retention::from_toml(&text).ok()?;
    Some(r.parts().first()?.kind.clone())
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
        if let Some(kind) = element(&mut d) {
            let _ = ret.add(name, kind);
        }
    }
    let op = Operating { rpm: d.f64(), collective_deg: d.f64(), coning_deg: d.f64() };
    solve(&Rotor::new(blade, ret), &op);
    valid
}
