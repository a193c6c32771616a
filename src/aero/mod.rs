//! Quasi-steady strip-theory aerodynamics of a hovering rotor
//! (docs/theory.md §9): the rotor's aerodynamic data ([`Aerodynamics`]) and
//! the loads of one blade section ([`section`]), generic over [`Scalar`] so
//! the same code gives the loads and their linearization.

pub mod dual;
pub mod section;

use serde::{Deserialize, Serialize};

use crate::blade::Blade;
use crate::error::{finite, positive, Error, Result};
pub use dual::{Dual, Scalar};

/// The blade chord: one value, or a table `(s, c)` over the span (`s` in m
/// from the attachment, increasing), linearly interpolated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Chord {
    /// The same chord along the span (m).
    Constant(f64),
    /// Rows `[s, chord]` (m, m).
    Table(Vec<[f64; 2]>),
}

impl Chord {
    /// The chord at station `s` (m from the attachment).
    pub fn at(&self, s: f64) -> f64 {
        match self {
            Chord::Constant(c) => *c,
            Chord::Table(t) => {
                let i = t.partition_point(|r| r[0] <= s).clamp(1, t.len() - 1);
                let (a, b) = (t[i - 1], t[i]);
                let f = ((s - a[0]) / (b[0] - a[0])).clamp(0.0, 1.0);
                a[1] + f * (b[1] - a[1])
            }
        }
    }
    /// The table's stations (none for a constant chord).
    pub fn stations(&self) -> Vec<f64> {
        match self {
            Chord::Constant(_) => vec![],
            Chord::Table(t) => t.iter().map(|r| r[0]).collect(),
        }
    }
}

/// The rotor's aerodynamic data: quasi-steady strip theory with lift
/// `½ρacU²(θ − φ)` normal to the relative wind and profile drag `½ρc c_d0 U²`
/// along it, uniform momentum inflow (docs/theory.md §9). SI units.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Aerodynamics {
    /// Number of blades `N_b` (≥ 1): the rotor's thrust for the inflow.
    pub blades: u32,
    /// Chord (m).
    pub chord: Chord,
    /// Lift-curve slope `a` (1/rad).
    #[serde(default = "default_lift_slope")]
    pub lift_slope: f64,
    /// Profile drag coefficient `c_d0`.
    #[serde(default = "default_drag")]
    pub drag_coefficient: f64,
    /// Air density `ρ` (kg/m³).
    #[serde(default = "default_density")]
    pub air_density: f64,
    /// Radius (m, from the rotor axis) inboard of which the blade carries
    /// no load; `None`: lift from the attachment to the tip.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub root_cutout: Option<f64>,
}

fn default_lift_slope() -> f64 {
    5.73
}
fn default_drag() -> f64 {
    0.01
}
fn default_density() -> f64 {
    1.225
}

/// Blades of [`Aerodynamics::defaults`] where a caller gives none.
pub const DEFAULT_BLADES: u32 = 4;

/// The names of the aerodynamic parameters [`Aerodynamics::param`] answers to.
pub const AERO_PARAMS: [&str; 4] = ["chord", "lift_slope", "drag_coefficient", "air_density"];

impl Aerodynamics {
    /// `blades` blades of `chord` with the defaults: `a = 5.73`,
    /// `c_d0 = 0.01`, `ρ = 1.225` (sea level), lift from the attachment;
    /// checked.
    pub fn new(blades: u32, chord: Chord) -> Result<Aerodynamics> {
        let a = Aerodynamics::defaults(blades, chord);
        a.validate()?;
        Ok(a)
    }

    /// As [`Aerodynamics::new`], unchecked (to change fields before
    /// [`Aerodynamics::validate`]).
    pub fn defaults(blades: u32, chord: Chord) -> Aerodynamics {
        Aerodynamics {
            blades,
            chord,
            lift_slope: default_lift_slope(),
            drag_coefficient: default_drag(),
            air_density: default_density(),
            root_cutout: None,
        }
    }

    /// The `[aerodynamics]` table of an input file, or `None` when it has
    /// none; errors name `aerodynamics.<field>` and the line.
    pub fn from_toml(text: &str) -> Result<Option<Aerodynamics>> {
        #[derive(Deserialize)]
        struct File {
            #[serde(default)]
            aerodynamics: Option<toml::Value>,
        }
        let file: File = crate::input::parse(text)?;
        let Some(table) = file.aerodynamics else { return Ok(None) };
        let at = crate::input::Located::new(text);
        let a: Aerodynamics = serde_path_to_error::deserialize(table).map_err(|e| {
            let path = format!("aerodynamics.{}", e.path());
            let line = at.line(&path);
            Error::input(path, e.inner().message().trim().to_string(), line)
        })?;
        a.validate().map_err(|e| at.locate(e, ""))?;
        Ok(Some(a))
    }

    /// The `[aerodynamics]` table (TOML).
    pub fn to_toml(&self) -> Result<String> {
        #[derive(Serialize)]
        struct File<'a> {
            aerodynamics: &'a Aerodynamics,
        }
        toml::to_string(&File { aerodynamics: self }).map_err(|e| Error::Unsupported(format!("TOML output: {e}")))
    }

    /// Checks every field; errors name `aerodynamics.<field>`.
    pub fn validate(&self) -> Result<()> {
        if self.blades == 0 {
            return Err(Error::invalid("aerodynamics.blades", self.blades, "at least one blade"));
        }
        match &self.chord {
            Chord::Constant(c) => positive("aerodynamics.chord", *c)?,
            Chord::Table(t) => {
                if t.len() < 2 {
                    return Err(Error::invalid(
                        "aerodynamics.chord",
                        format!("{} rows", t.len()),
                        "a number or at least two rows [s, chord]",
                    ));
                }
                for (i, r) in t.iter().enumerate() {
                    finite(format!("aerodynamics.chord[{i}][0]"), r[0])?;
                    positive(format!("aerodynamics.chord[{i}][1]"), r[1])?;
                    if i > 0 && !(r[0] > t[i - 1][0]) {
                        return Err(Error::invalid(
                            format!("aerodynamics.chord[{i}][0]"),
                            r[0],
                            "stations increasing along the span",
                        ));
                    }
                }
            }
        }
        positive("aerodynamics.lift_slope", self.lift_slope)?;
        finite("aerodynamics.drag_coefficient", self.drag_coefficient)?;
        crate::error::non_negative("aerodynamics.drag_coefficient", self.drag_coefficient)?;
        positive("aerodynamics.air_density", self.air_density)?;
        if let Some(r) = self.root_cutout {
            finite("aerodynamics.root_cutout", r)?;
            crate::error::non_negative("aerodynamics.root_cutout", r)?;
        }
        Ok(())
    }

    /// Checks the data against a blade: the root cutout inside
    /// `[e_a, R)`, a chord table covering the lifting span.
    pub fn check_blade(&self, blade: &Blade) -> Result<()> {
        self.validate()?;
        let (ea, r) = (blade.attachment(), blade.radius());
        if let Some(rc) = self.root_cutout {
            if !(rc >= ea && rc < r) {
                return Err(Error::invalid(
                    "aerodynamics.root_cutout",
                    rc,
                    format!("a radius in [attachment, radius) = [{ea}, {r}) m"),
                ));
            }
        }
        if let Chord::Table(t) = &self.chord {
            let (lo, hi) = (self.lifting_start(blade), blade.length());
            let tol = 1e-9 * blade.length();
            if t[0][0] > lo + tol || t[t.len() - 1][0] < hi - tol {
                return Err(Error::invalid(
                    "aerodynamics.chord",
                    format!("stations {} to {} m", t[0][0], t[t.len() - 1][0]),
                    format!("a table covering the lifting span s = {lo} to {hi} m from the attachment"),
                ));
            }
        }
        Ok(())
    }

    /// Where the lift starts, `s` (m from the attachment).
    pub fn lifting_start(&self, blade: &Blade) -> f64 {
        self.root_cutout.map_or(0.0, |r| r - blade.attachment()).max(0.0)
    }

    /// Solidity `σ = N_b c̄ / (πR)`, `c̄` the chord averaged over the blade
    /// length (a constant chord: itself).
    pub fn solidity(&self, blade: &Blade) -> f64 {
        let l = blade.length();
        let n = 200;
        let mean = (0..n).map(|i| self.chord.at((i as f64 + 0.5) * l / n as f64)).sum::<f64>() / n as f64;
        f64::from(self.blades) * mean / (std::f64::consts::PI * blade.radius())
    }

    /// Lock number `γ = ρ a c̄ R⁴ / I_β`, `I_β` the blade's flap inertia
    /// about the attachment (`∫ m s² ds` plus point masses), `c̄` as in
    /// [`Aerodynamics::solidity`].
    pub fn lock_number(&self, blade: &Blade) -> f64 {
        let sec = blade.sections();
        let mut inertia = 0.0;
        for k in 1..sec.span.len() {
            let (a, b) = (sec.span[k - 1], sec.span[k]);
            // ∫ m(s) s² over a linear interval (Simpson is exact for degree 3).
            let mid = 0.5 * (a + b);
            let m = |s: f64| sec.mass[k - 1] + (s - a) / (b - a) * (sec.mass[k] - sec.mass[k - 1]);
            inertia += (b - a) / 6.0 * (m(a) * a * a + 4.0 * m(mid) * mid * mid + m(b) * b * b);
        }
        inertia += blade.point_masses().iter().map(|(s, m)| m * s * s).sum::<f64>();
        let cbar = self.solidity(blade) * std::f64::consts::PI * blade.radius() / f64::from(self.blades);
        self.air_density * self.lift_slope * cbar * blade.radius().powi(4) / inertia
    }

    /// The value of an aerodynamic parameter ([`AERO_PARAMS`]; `chord` only
    /// for a constant chord).
    pub fn param(&self, name: &str) -> Option<f64> {
        match name {
            "chord" => match self.chord {
                Chord::Constant(c) => Some(c),
                Chord::Table(_) => None,
            },
            "lift_slope" => Some(self.lift_slope),
            "drag_coefficient" => Some(self.drag_coefficient),
            "air_density" => Some(self.air_density),
            _ => None,
        }
    }

    /// A copy with one parameter of [`AERO_PARAMS`] changed.
    pub fn with_param(&self, name: &str, value: f64) -> Result<Aerodynamics> {
        let mut out = self.clone();
        match name {
            "chord" => out.chord = Chord::Constant(value),
            "lift_slope" => out.lift_slope = value,
            "drag_coefficient" => out.drag_coefficient = value,
            "air_density" => out.air_density = value,
            _ => {
                return Err(Error::UnknownName {
                    what: "aerodynamic parameter".into(),
                    name: name.into(),
                    expected: AERO_PARAMS.join(", "),
                })
            }
        }
        out.validate()?;
        Ok(out)
    }
}
