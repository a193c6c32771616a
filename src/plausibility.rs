//! Values orders of magnitude outside what rotor blades have. They are not
//! errors (the model holds for them), but a radius of 5,500 m or a mass of
//! 10,000 kg/m is far more likely a unit or typing mistake than a design;
//! the caller shows each notice (the Python layer as a
//! `rotormodes.PlausibilityWarning`). The ranges are generous: they span the
//! smallest drone propellers to the largest wind-turbine blades with a
//! margin of about ten either way (docs/input-format.md, "Plausibility").

use std::fmt;

use crate::blade::Blade;
use crate::rotor::Rotor;

/// Radius `R` (m): drone propellers of 2.5 cm to wind-turbine blades of
/// about 140 m.
pub const RADIUS_M: (f64, f64) = (0.01, 1000.0);
/// Mean mass per length over the span, per radius squared (kg/m per m²):
/// the mass per length of similar blades grows as `R²` (0.04-0.07 R² for
/// wind-turbine blades, 0.4 R² for a helicopter's, up to about 10 R² for
/// small propellers); 100 R² is a solid steel section of chord R/5 and
/// thickness R/16.
pub const MASS_PER_LENGTH_PER_R2: (f64, f64) = (1e-3, 100.0);
/// Bending and torsion stiffnesses at any station (N·m²): about 1e-3
/// (a small plastic propeller) to 1e11 (the root of a 120 m blade), with
/// margin for geometrically similar blades up to 300 m radius (`EI ∝ R⁴`).
pub const STIFFNESS: (f64, f64) = (1e-5, 1e15);
/// Blade tip speed `Ω R` (m/s): rotor blades run below about 300 m/s
/// (transonic propeller tips); three times the speed of sound is not a
/// rotor blade's.
pub const TIP_SPEED: f64 = 1000.0;

/// One value far outside the usual range of rotor blades.
#[derive(Debug, Clone, PartialEq)]
pub struct Implausible {
    /// The field, as the input names it (`radius`, `mass`, `ei_flap[3]`, `rpm`).
    pub field: String,
    /// Its value, in `unit`.
    pub value: f64,
    /// The SI unit of `value` and of `usual`.
    pub unit: &'static str,
    /// The range outside which it is reported.
    pub usual: (f64, f64),
    /// What the value is, where that needs saying (e.g. "mean over the span").
    pub note: String,
}

impl fmt::Display for Implausible {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (lo, hi) = self.usual;
        write!(
            f,
            "`{}` = {} {}{} is far outside what rotor blades have ({} to {} {}): a unit mistake?",
            self.field,
            g(self.value),
            self.unit,
            if self.note.is_empty() { String::new() } else { format!(" ({})", self.note) },
            g(lo),
            g(hi),
            self.unit
        )
    }
}

/// A number in the shortest of plain or scientific notation.
fn g(x: f64) -> String {
    if x != 0.0 && (x.abs() >= 1e5 || x.abs() < 1e-3) {
        format!("{x:.3e}").replace(".000e", "e").replace("00e", "e").replace("0e", "e")
    } else {
        // Four significant digits, trailing zeros dropped.
        let decimals = if x == 0.0 { 0 } else { (3 - x.abs().log10().floor() as i32).max(0) as usize };
        let t = format!("{x:.decimals$}");
        if t.contains('.') {
            t.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            t
        }
    }
}

fn outside(x: f64, (lo, hi): (f64, f64)) -> bool {
    x < lo || x > hi
}

impl Blade {
    /// The blade's values far outside what rotor blades have: the radius,
    /// the mean mass per length (against [`MASS_PER_LENGTH_PER_R2`] times
    /// `R²`), and the bending and torsion stiffness at
    /// the station furthest outside [`STIFFNESS`] of each column.
    pub fn implausible(&self) -> Vec<Implausible> {
        let mut out = vec![];
        if outside(self.radius(), RADIUS_M) {
            out.push(Implausible {
                field: "radius".into(),
                value: self.radius(),
                unit: "m",
                usual: RADIUS_M,
                note: String::new(),
            });
        }
        let s = self.sections();
        let distributed: f64 =
            s.span.windows(2).zip(s.mass.windows(2)).map(|(x, m)| 0.5 * (x[1] - x[0]) * (m[0] + m[1])).sum();
        let mean = distributed / self.length();
        let r2 = self.radius() * self.radius();
        let usual = (MASS_PER_LENGTH_PER_R2.0 * r2, MASS_PER_LENGTH_PER_R2.1 * r2);
        if outside(mean, usual) {
            out.push(Implausible {
                field: "mass".into(),
                value: mean,
                unit: "kg/m",
                usual,
                note: format!(
                    "mean over the span; the usual range is for radius {} m and grows as R²",
                    g(self.radius())
                ),
            });
        }
        for (name, col) in [("ei_flap", &s.ei_flap), ("ei_lag", &s.ei_lag), ("gj", &s.gj)] {
            // The station furthest outside, in decades.
            let off = |x: f64| (x / STIFFNESS.0).log10().min(0.0).abs().max((x / STIFFNESS.1).log10().max(0.0));
            let worst = (0..col.len()).max_by(|&i, &j| off(col[i]).total_cmp(&off(col[j])));
            if let Some(i) = worst.filter(|&i| outside(col[i], STIFFNESS)) {
                let field = if col.len() == 2 && col[0] == col[1] { name.to_string() } else { format!("{name}[{i}]") };
                out.push(Implausible { field, value: col[i], unit: "N·m²", usual: STIFFNESS, note: String::new() });
            }
        }
        out
    }
}

impl Rotor {
    /// The rotor speed `rpm` when it moves the blade tip faster than
    /// [`TIP_SPEED`], with the usual range in rpm for this radius.
    pub fn implausible_speed(&self, rpm: f64) -> Option<Implausible> {
        let r = self.blade().radius();
        let tip = rpm * std::f64::consts::PI / 30.0 * r;
        (tip > TIP_SPEED).then(|| Implausible {
            field: "rpm".into(),
            value: rpm,
            unit: "rpm",
            usual: (0.0, crate::analysis::rpm_of(TIP_SPEED / r)),
            note: format!("a tip speed of {} m/s at radius {} m", g(tip), g(r)),
        })
    }

    /// [`Blade::implausible`] of the rotor's blade and
    /// [`Rotor::implausible_speed`] of its operating speed.
    pub fn implausible(&self) -> Vec<Implausible> {
        let mut out = self.blade().implausible();
        out.extend(self.operating().and_then(|o| self.implausible_speed(o.rpm)));
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_print_short() {
        assert_eq!(g(5500.0), "5500");
        assert_eq!(g(1e13), "1e13");
        assert_eq!(g(2.5e-5), "2.5e-5");
        assert_eq!(g(0.01), "0.01");
        assert_eq!(g(1566.4857), "1566");
        assert_eq!(g(0.0371612), "0.03716");
        assert_eq!(g(6.096), "6.096");
        assert_eq!(g(12767.43), "12767");
    }
}
