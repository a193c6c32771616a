//! Root retention systems (docs/theory.md §3): elements on the rigid,
//! massless root body between the hub and the attachment point, each reduced
//! to rows over the five root degrees of freedom `(v₀, ξ, w₀, β, φ₀)`.
//!
//! Each element is one type in its own file, behind the [`Element`] trait
//! (its named parameters, its validation, its rows) and its [`Declared`]
//! parameters (name, unit, default, doc line, design names: declared once,
//! by `element!`, which makes the struct and its input form from them);
//! the one `elements!` list below makes the serde-tagged [`PartKind`], both
//! the model and the input file's `[[retention]]` schema
//! (`type = "pitch_link"`, then the element's fields), and its
//! [`PartKind::REGISTRY`] of declarations.
//!
//! Positions are metres relative to the attachment point in the coned
//! root-body axes (`x` outboard, `y` lead, `z` up). Any stiffness may be
//! infinite, which makes the element a constraint `g q = 0`.

use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, Error, Result};

mod declare;
mod element;
mod flexbeam_modes;
mod flexbeam_riccati;
mod limits;
mod names;
mod profile;
mod registry;
mod rows;
mod shares;
mod snubber;

pub(crate) use declare::{element, fields};
pub(crate) use element::difference;
pub use element::{Declared, Draw, Element, Fallback, Load, Param, Shape, Wrt};
pub use flexbeam::Profile;
pub use flexstrap::{d_tension_beam, tension_beam};
pub use limits::{RigidLimit, MASS_RANGE, POSITION_RANGE};
pub use names::params;
pub use registry::{Entry, Kind, Part};
pub use rows::{d_point_row, point_row, Attached, RootFrame, RootInertia, RootRows};
pub use shares::DRows;

// The element types: one line each (variant, file::type, the input
// file's `type`); adding an element is its file and a line here.
registry::elements! {
    Point(point::Point) = "point",
    Angular(angular::Angular) = "angular",
    RootStiffness(root_stiffness::RootStiffness) = "root_stiffness",
    Clamp(clamp::Clamp) = "clamp",
    Hinge(hinge::Hinge) = "hinge",
    RootSprings(root_springs::RootSprings) = "root_springs",
    PitchLink(pitch_link::PitchLink) = "pitch_link",
    LagSnubber(lag_snubber::LagSnubber) = "lag_snubber",
    FlapSnubber(flap_snubber::FlapSnubber) = "flap_snubber",
    LagDamper(lag_damper::LagDamper) = "lag_damper",
    Flexstrap(flexstrap::Flexstrap) = "flexstrap",
    Mass(mass::HardwareMass) = "mass",
    Flexbeam(flexbeam::Flexbeam) = "flexbeam",
    ElastomericBearing(elastomeric_bearing::ElastomericBearing) = "elastomeric_bearing",
}

/// Index of each root DOF in the five-vector `(v₀, ξ, w₀, β, φ₀)`.
pub mod root {
    /// In-plane translation `v₀` (m).
    pub const V0: usize = 0;
    /// Lag angle `ξ` (rad).
    pub const XI: usize = 1;
    /// Out-of-plane translation `w₀` (m).
    pub const W0: usize = 2;
    /// Flap angle `β` (rad).
    pub const BETA: usize = 3;
    /// Root pitch `φ₀` (rad).
    pub const PHI: usize = 4;
}

/// An angular degree of freedom of the root body (`"xi"`, `"beta"`, `"phi"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AngularDof {
    /// Lag `ξ`.
    Xi,
    /// Flap `β`.
    Beta,
    /// Pitch `φ₀`.
    Phi,
}

impl AngularDof {
    /// Parses `"xi"`, `"beta"` or `"phi"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "xi" => Ok(AngularDof::Xi),
            "beta" => Ok(AngularDof::Beta),
            "phi" => Ok(AngularDof::Phi),
            _ => Err(Error::UnknownName { what: "dof".into(), name: s.into(), expected: "xi, beta, phi".into() }),
        }
    }
    pub(crate) fn index(self) -> usize {
        match self {
            AngularDof::Xi => root::XI,
            AngularDof::Beta => root::BETA,
            AngularDof::Phi => root::PHI,
        }
    }
    /// The name [`AngularDof::parse`] reads.
    pub fn name(self) -> &'static str {
        match self {
            AngularDof::Xi => "xi",
            AngularDof::Beta => "beta",
            AngularDof::Phi => "phi",
        }
    }
}

/// Which translations a hinge holds (`"flap"`, `"lag"`, `"both"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HingeKind {
    /// Holds `z` at the hinge (flap hinge).
    Flap,
    /// Holds `y` at the hinge (lag hinge).
    Lag,
    /// Holds both.
    #[default]
    Both,
}

impl HingeKind {
    /// Parses `"flap"`, `"lag"` or `"both"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "flap" => Ok(HingeKind::Flap),
            "lag" => Ok(HingeKind::Lag),
            "both" => Ok(HingeKind::Both),
            _ => Err(Error::UnknownName {
                what: "hinge kind".into(),
                name: s.into(),
                expected: "flap, lag, both".into(),
            }),
        }
    }
    /// The name [`HingeKind::parse`] reads.
    pub fn name(self) -> &'static str {
        match self {
            HingeKind::Flap => "flap",
            HingeKind::Lag => "lag",
            HingeKind::Both => "both",
        }
    }
}
/// A root retention system: an ordered list of named parts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Retention {
    parts: Vec<Part>,
}

impl Retention {
    /// A free root (no elements).
    pub fn free() -> Self {
        Retention::default()
    }

    /// All five root DOFs held: the cantilevered blade.
    pub fn clamped() -> Self {
        let mut r = Retention::default();
        r.parts.push(Part { name: "clamp".into(), kind: PartKind::Clamp(Clamp {}) });
        r
    }

    /// The parts, in the order they were added.
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// Adds a part after validating it; `name` defaults to the builder's
    /// name, suffixed `_2`, `_3`, … when taken.
    pub fn add(&mut self, name: Option<&str>, kind: impl Into<PartKind>) -> Result<&mut Self> {
        let kind = kind.into();
        let base = name.map(str::to_string).unwrap_or_else(|| kind.type_name().to_string());
        let name = if name.is_some() {
            if self.parts.iter().any(|p| p.name == base) {
                return Err(Error::invalid("name", &base, "a name not already used in this retention"));
            }
            base
        } else {
            let mut cand = base.clone();
            let mut i = 2;
            while self.parts.iter().any(|p| p.name == cand) {
                cand = format!("{base}_{i}");
                i += 1;
            }
            cand
        };
        kind.element().validate(&name)?;
        self.parts.push(Part { name, kind });
        Ok(self)
    }

    /// True when some part's stiffness depends on the rotor speed other
    /// than through `Ω²` (a flexstrap, a flexbeam).
    pub fn has_speed_dependent_stiffness(&self) -> bool {
        self.parts.iter().any(|p| p.kind.element().speed_dependent())
    }

    /// The former name of [`Retention::has_speed_dependent_stiffness`]: it
    /// is true for flexbeams too, not only flexstraps.
    #[deprecated(note = "use `has_speed_dependent_stiffness` (true for flexbeams too)")]
    pub fn has_flexstrap(&self) -> bool {
        self.has_speed_dependent_stiffness()
    }

    /// True when some part adds generalized coordinates (a flexbeam with
    /// mass, docs/theory.md §3).
    pub fn has_own_coordinates(&self) -> bool {
        self.parts.iter().any(|p| p.kind.element().has_own_coordinates())
    }

    /// The same parts by their static condensation alone (no own
    /// coordinates, [`Element::drop_own_coordinates`]): what a statics-only
    /// analysis (the divergence search) forms.
    pub fn statics(&self) -> Retention {
        let mut r = self.clone();
        for p in &mut r.parts {
            p.kind.element_mut().drop_own_coordinates();
        }
        r
    }

    /// The parts not of element type `T`, in order (a reference formula's
    /// retention without some element).
    pub fn without<T: Kind>(&self) -> Retention {
        Retention { parts: self.parts.iter().filter(|p| T::of(&p.kind).is_none()).cloned().collect() }
    }

    /// The first part of element type `T` and its name.
    pub fn find<T: Kind>(&self) -> Option<(&str, &T)> {
        self.parts.iter().find_map(|p| T::of(&p.kind).map(|e| (p.name.as_str(), e)))
    }

    /// The root hardware's blocks (every `mass` part) for a blade attached
    /// at `frame` (docs/theory.md §3, "Root hardware mass").
    pub fn inertia(&self, frame: &RootFrame) -> RootInertia {
        let mut out = RootInertia::default();
        for p in &self.parts {
            p.kind.element().inertia(frame, &mut out);
        }
        out
    }

    /// The rows at rotor speed `omega` (rad/s) and collective `collective`
    /// (rad) of a blade of root tension `blade_tension` per `Ω²` (kg·m)
    /// attached at `frame`: the root hardware's centrifugal force adds to
    /// the tension the parts carry (`T₀ = Ω²(blade_tension + Σ m f_x)`,
    /// shared among the tension paths by [`Retention::rows_at`]), and its
    /// blocks are in [`RootRows::inertia`].
    pub fn rows_on(&self, blade_tension: f64, omega: f64, collective: f64, frame: &RootFrame) -> RootRows {
        let inertia = self.inertia(frame);
        let t0 = omega * omega * (blade_tension + inertia.tension);
        let mut rows = self.rows_at(&Load { t0, omega, collective, frame: *frame });
        rows.inertia = inertia;
        rows
    }

    /// Each part's own rows, as [`Retention::rows_on`] forms them (its share
    /// of the tension; a hardware mass's centrifugal block `Ω²K` added to its
    /// stiffness and its blocks in [`RootRows::inertia`]): the split that
    /// the energy shares of docs/theory.md §5 use.
    pub fn part_rows(&self, blade_tension: f64, omega: f64, collective: f64, frame: &RootFrame) -> Vec<RootRows> {
        let t0 = omega * omega * (blade_tension + self.inertia(frame).tension);
        let load = Load { t0, omega, collective, frame: *frame };
        self.parts
            .iter()
            .zip(self.tension_shares(t0))
            .map(|(p, share)| {
                let mut rows = RootRows::at(&load);
                p.kind.element().rows_at(&p.name, &Load { t0: share, ..load }, &mut rows);
                p.kind.element().inertia(frame, &mut rows.inertia);
                for i in 0..5 {
                    for j in 0..5 {
                        rows.stiffness[i][j] += omega * omega * rows.inertia.centrifugal[i][j];
                    }
                }
                rows
            })
            .collect()
    }

    /// The rows of every part, at a root tension `t0 = T(0)` (N), zero
    /// collective. Hinge cuff terms `½T₀(ℓ_ξ ξ² + ℓ_β β²)` are included in
    /// the stiffness.
    pub fn rows(&self, t0: f64) -> RootRows {
        self.rows_at(&Load { t0, ..Load::default() })
    }

    /// The rows of every part at `load`; each tension path gets its share
    /// of `load.t0` ([`Retention::tension_shares`]), every other part all of it.
    pub fn rows_at(&self, load: &Load) -> RootRows {
        let mut rows = RootRows::at(load);
        for (p, t0) in self.parts.iter().zip(self.tension_shares(load.t0)) {
            p.kind.element().rows_at(&p.name, &Load { t0, ..*load }, &mut rows);
        }
        rows
    }

    /// Checks that every flexbeam can be condensed at a root tension `t0`
    /// (N): `√(T₀/EI_min) e_a` at most [`Flexbeam::MAX_TENSION_NUMBER`]
    /// (beyond it the beam is a string and its integration too long);
    /// an error naming the part's smallest rigidity otherwise.
    pub fn check_tension(&self, t0: f64) -> Result<()> {
        self.parts.iter().try_for_each(|p| p.kind.element().check_tension(&p.name, t0))
    }

    /// Checks the parts that must end at the blade's attachment `e_a` (m):
    /// a flexbeam's last station.
    pub fn check_attachment(&self, attachment: f64) -> Result<()> {
        self.parts.iter().try_for_each(|p| p.kind.element().check_attachment(&p.name, attachment))
    }
}

pub(crate) const Y: [f64; 3] = [0.0, 1.0, 0.0];
pub(crate) const Z: [f64; 3] = [0.0, 0.0, 1.0];

/// The unit row of root DOF `i`.
pub(crate) fn unit_row(i: usize) -> [f64; 5] {
    let mut g = [0.0; 5];
    g[i] = 1.0;
    g
}

pub(crate) fn damping(field: impl std::fmt::Display + Copy, c: f64) -> Result<()> {
    if c.is_infinite() {
        return Err(Error::invalid(field, c, "a finite damping rate >= 0 (infinite damping is not allowed)"));
    }
    non_negative(field, c)
}

/// A loss factor's checks: finite, in `[0, 10]` (elastomers have 0.05-1;
/// beyond 10 the complex stiffness means nothing physical), and only on a
/// finite rate `k`.
pub(crate) fn loss_factor(part: &str, k: f64, eta: f64) -> Result<()> {
    finite(Field(part, "loss_factor"), eta)?;
    non_negative(Field(part, "loss_factor"), eta)?;
    if eta > 10.0 {
        return Err(Error::invalid(Field(part, "loss_factor"), eta, "a loss factor in [0, 10]"));
    }
    if eta > 0.0 && k.is_infinite() {
        return Err(Error::invalid(
            Field(part, "loss_factor"),
            eta,
            "0 on an infinite stiffness (a constraint has no elastomer to dissipate in)",
        ));
    }
    Ok(())
}

/// A tension path's axial rigidity `EA` (N) when none is given: infinite
/// (parallel paths share the tension by their bending alone,
/// docs/theory.md §3, "Load paths").
pub const DEFAULT_EA: f64 = f64::INFINITY;

/// `part.param`, formatted only when an error needs it.
#[derive(Clone, Copy)]
pub(crate) struct Field<'a>(pub(crate) &'a str, pub(crate) &'a str);

impl std::fmt::Display for Field<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}
