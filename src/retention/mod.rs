//! Root retention systems (docs/theory.md §3): elements on the rigid,
//! massless root body between the hub and the attachment point, each reduced
//! to rows over the five root degrees of freedom `(v₀, ξ, w₀, β, φ₀)`.
//!
//! Each element is one type in its own file, behind the [`Element`] trait
//! (its named parameters, its validation, its rows); the serde-tagged
//! [`PartKind`] lists them and is both the model and the input file's
//! `[[retention]]` schema (`type = "pitch_link"`, then the element's fields).
//!
//! Positions are metres relative to the attachment point in the coned
//! root-body axes (`x` outboard, `y` lead, `z` up). Any stiffness may be
//! infinite, which makes the element a constraint `g q = 0`.

use serde::{Deserialize, Serialize};

use crate::error::{finite, non_negative, stiffness, Error, Result};

mod angular;
mod clamp;
mod flap_snubber;
mod flexbeam;
mod flexbeam_modes;
mod flexstrap;
mod hinge;
mod lag_damper;
mod lag_snubber;
mod limits;
mod mass;
mod pitch_link;
mod point;
mod root_springs;
mod root_stiffness;

pub use angular::Angular;
pub use clamp::Clamp;
pub use flap_snubber::FlapSnubber;
pub use flexbeam::{Flexbeam, Profile};
pub use flexstrap::{d_tension_beam, tension_beam, Flexstrap};
pub use hinge::Hinge;
pub use lag_damper::LagDamper;
pub use lag_snubber::LagSnubber;
pub use limits::RigidLimit;
pub use mass::HardwareMass;
pub use pitch_link::PitchLink;
pub use point::Point;
pub use root_springs::RootSprings;
pub use root_stiffness::RootStiffness;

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

/// One kind of retention element: its named design parameters, its
/// validation and its rows over the five root DOFs. Adding an element is one
/// file implementing this, one line in [`PartKind`]'s list, one builder.
pub trait Element {
    /// The design parameters by name (SI; degrees where the name says so).
    fn params(&self) -> Vec<(&'static str, f64)>;
    /// Sets one of [`Element::params`] by name.
    fn set(&mut self, name: &str, value: f64);
    /// Checks the parameters; errors name `part.param` and the value.
    fn validate(&self, part: &str) -> Result<()>;
    /// Adds the element's stiffness, damping and constraint rows at a root
    /// tension `t0 = T(0)` (N).
    fn rows(&self, part: &str, t0: f64, rows: &mut RootRows);
    /// Whether the bare name of `param` (`k_c`, `h`, …, the paper's Table 1
    /// names) addresses this part without the part's name.
    fn shares(&self, _param: &str) -> bool {
        true
    }
    /// Whether its stiffness depends on the rotor speed other than through
    /// the root tension's `Ω²` in [`Element::rows`]' linear terms (a
    /// flexstrap's tension beam).
    fn speed_dependent(&self) -> bool {
        false
    }
    /// Adds the rows at a full [`Load`] (its `t0` already this element's
    /// share of the tension); by default [`Element::rows`] at `load.t0`.
    fn rows_at(&self, part: &str, load: &Load, rows: &mut RootRows) {
        self.rows(part, load.t0, rows)
    }
    /// The axial stiffness `EA/ℓ` (N/m, may be infinite) of an element
    /// that carries the blade's centrifugal tension to the hub (a tension
    /// path: flexstrap, flexbeam), or `None`.
    fn axial_stiffness(&self) -> Option<f64> {
        None
    }
    /// Adds the rigid-body inertia the element puts on the root body (root
    /// hardware, docs/theory.md §3 "Root hardware mass"); none by default.
    fn inertia(&self, _frame: &RootFrame, _out: &mut RootInertia) {}
    /// Adds the derivative of [`Element::rows`] with respect to `wrt` (one of
    /// [`Element::params`], or the root tension `t0`) to `rows`: the
    /// stiffness, damping and structural blocks, and the derivative of each
    /// constraint row, in the order [`Element::rows`] adds them (none when
    /// no constraint row moves). `Err(reason)` where the derivative is
    /// undefined (the rate of an infinite stiffness). Design sensitivities,
    /// docs/theory.md §8.
    fn d_rows(&self, part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> std::result::Result<(), String>;
}

/// The state a retention's rows are formed at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Load {
    /// Centrifugal tension at the attachment `T₀` (N). [`Retention::rows_at`]
    /// passes each tension path its share ([`Retention::tension_shares`]).
    pub t0: f64,
    /// Rotor speed `Ω` (rad/s).
    pub omega: f64,
    /// Collective pitch `θ₀` (rad), which twists a flexbeam.
    pub collective: f64,
    /// Where the root body sits (root hardware's terms depend on it).
    pub frame: RootFrame,
}

/// What a derivative of retention rows is taken with respect to
/// ([`Element::d_rows`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wrt<'a> {
    /// One of the element's named parameters.
    Param(&'a str),
    /// The root tension `t0 = T(0)` (N).
    Tension,
}

/// The fourth-order central difference
/// `(8(f(v + h) − f(v − h)) − (f(v + 2h) − f(v − 2h)))/12h` of a 5×5
/// block function (exact for polynomials up to degree four); with
/// `forward`, the second-order one-sided `(−3f(v) + 4f(v + h) − f(v + 2h))/2h`
/// (at a kink of `f` below `v`, e.g. a tension clamped at zero).
pub(crate) fn difference(f: impl Fn(f64) -> [[f64; 5]; 5], v: f64, h: f64, forward: bool) -> [[f64; 5]; 5] {
    let (p1, p2) = (f(v + h), f(v + 2.0 * h));
    let (m1, m2) = if forward { (f(v), [[0.0; 5]; 5]) } else { (f(v - h), f(v - 2.0 * h)) };
    std::array::from_fn(|i| {
        std::array::from_fn(|j| {
            if forward {
                (-3.0 * m1[i][j] + 4.0 * p1[i][j] - p2[i][j]) / (2.0 * h)
            } else {
                (8.0 * (p1[i][j] - m1[i][j]) - (p2[i][j] - m2[i][j])) / (12.0 * h)
            }
        })
    })
}

/// `params` and `set` of an element whose parameters are its `f64` fields.
macro_rules! fields {
    ($($name:ident),*) => {
        fn params(&self) -> Vec<(&'static str, f64)> {
            vec![$((stringify!($name), self.$name)),*]
        }
        fn set(&mut self, name: &str, value: f64) {
            match name {
                $(stringify!($name) => self.$name = value,)*
                _ => {}
            }
        }
    };
}
pub(crate) use fields;

/// The element kinds: each variant wraps its element type, tagged by the
/// input file's `type`.
macro_rules! elements {
    ($($variant:ident($ty:ident) = $tag:literal,)*) => {
        /// A retention part's element with its design parameters.
        #[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
        #[serde(tag = "type")]
        pub enum PartKind {
            $(
                #[doc = concat!("`type = \"", $tag, "\"`: [`", stringify!($ty), "`].")]
                #[serde(rename = $tag)]
                $variant($ty),
            )*
        }

        impl PartKind {
            /// Every `type` name, in order.
            pub const TYPES: &'static [&'static str] = &[$($tag),*];

            /// The element behind the kind.
            pub fn element(&self) -> &dyn Element {
                match self {
                    $(PartKind::$variant(e) => e,)*
                }
            }

            fn element_mut(&mut self) -> &mut dyn Element {
                match self {
                    $(PartKind::$variant(e) => e,)*
                }
            }

            /// The input file's `type` (also the default part name).
            pub fn type_name(&self) -> &'static str {
                match self {
                    $(PartKind::$variant(_) => $tag,)*
                }
            }

            /// Reads the element of `type = tag` from its table (without
            /// `type` and `name`), errors as `(key path, message)`.
            pub(crate) fn from_table(tag: &str, t: toml::Table) -> std::result::Result<PartKind, (String, String)> {
                fn de<T: serde::de::DeserializeOwned>(t: toml::Table) -> std::result::Result<T, (String, String)> {
                    serde_path_to_error::deserialize(toml::Value::Table(t))
                        .map_err(|e| (e.path().to_string(), e.inner().message().trim().to_string()))
                }
                match tag {
                    $($tag => Ok(PartKind::$variant(de(t)?)),)*
                    other => Err((
                        "type".into(),
                        format!("unknown part type `{other}`{}; expected one of: {}", crate::error::did_you_mean(other, Self::TYPES), Self::TYPES.join(", ")),
                    )),
                }
            }
        }

        $(
            impl From<$ty> for PartKind {
                fn from(e: $ty) -> Self {
                    PartKind::$variant(e)
                }
            }
        )*
    };
}

elements! {
    Point(Point) = "point",
    Angular(Angular) = "angular",
    RootStiffness(RootStiffness) = "root_stiffness",
    Clamp(Clamp) = "clamp",
    Hinge(Hinge) = "hinge",
    RootSprings(RootSprings) = "root_springs",
    PitchLink(PitchLink) = "pitch_link",
    LagSnubber(LagSnubber) = "lag_snubber",
    FlapSnubber(FlapSnubber) = "flap_snubber",
    LagDamper(LagDamper) = "lag_damper",
    Flexstrap(Flexstrap) = "flexstrap",
    Mass(HardwareMass) = "mass",
    Flexbeam(Flexbeam) = "flexbeam",
}

/// A named part of a retention system.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Unique name within its retention (e.g. `"pitch_link"`).
    pub name: String,
    /// What it is, with its design parameters.
    pub kind: PartKind,
}

/// The reduction of a retention system at one rotor speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RootRows {
    /// Finite stiffness on the five root DOFs (symmetric).
    pub stiffness: [[f64; 5]; 5],
    /// Viscous damping on the five root DOFs (symmetric).
    pub damping: [[f64; 5]; 5],
    /// Structural (hysteretic) damping `D = Σ η k gᵀg` of the elastomers: the
    /// imaginary part of the complex stiffness `C + iD` (symmetric).
    pub structural: [[f64; 5]; 5],
    /// Constraint rows `g` (from infinite stiffnesses, hinges, clamps).
    pub constraints: Vec<[f64; 5]>,
    /// Name of the part each constraint row came from.
    pub constraint_sources: Vec<String>,
    /// Mass, Coriolis and centrifugal blocks of the root hardware (zero
    /// without `mass` parts; set by [`Retention::rows_at`]).
    pub inertia: RootInertia,
    /// Generalized coordinates the parts add to the system (a flexbeam with
    /// mass: its fixed-interface modes), in part order.
    pub attached: Vec<Attached>,
    /// The rigid limit the rows were formed with ([`RootFrame::rigid`]).
    pub limit: Option<RigidLimit>,
    /// Parts whose block had a direction above the rigid limit (made
    /// constraint rows by [`RootRows::add_block`]).
    pub rigid_parts: Vec<String>,
}

/// Generalized coordinates a part adds to the system (docs/theory.md §3,
/// "Flexbeam with mass"): its blocks over the five root DOFs followed by
/// its own `m` coordinates (`(5 + m) × (5 + m)`), assembled as `A += mass`,
/// `B += damping`, `C += stiffness`. The part's static stiffness on the
/// root DOFs is in [`RootRows::stiffness`], not here: `stiffness` has only
/// its own-coordinate block (the fixed-interface modes are uncoupled from
/// the static shapes in stiffness).
#[derive(Debug, Clone, PartialEq)]
pub struct Attached {
    /// The part the coordinates belong to.
    pub source: String,
    /// Names of its own coordinates (`"flexbeam.flap 1"` …).
    pub names: Vec<String>,
    /// Mass (kg, kg·m, kg·m² by coordinate).
    pub mass: faer::Mat<f64>,
    /// Gyroscopic (Coriolis) matrix at this speed, `Ω G` (skew).
    pub damping: faer::Mat<f64>,
    /// Stiffness of its own coordinates (zero on the root rows and columns).
    pub stiffness: faer::Mat<f64>,
    /// First moments of its mass per coordinate, in-plane `∫ m v ds` and
    /// out-of-plane `∫ m w ds` (kg·m, or kg·m² per rad), for the
    /// ground-resonance hub coupling (docs/theory.md §7).
    pub first_moments: [Vec<f64>; 2],
    /// Its mass (kg).
    pub total_mass: f64,
    /// Why the part could not be reduced at this load (then the solve is an
    /// error naming it).
    pub error: Option<Error>,
}

impl Attached {
    /// Its own coordinates' count `m`.
    pub fn len(&self) -> usize {
        self.mass.nrows().saturating_sub(5)
    }
    /// True when it adds no coordinate.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// Where the root body sits: what root hardware's rotating-frame terms
/// depend on besides its own parameters.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct RootFrame {
    /// Attachment radius `e_a` (m) from the rotor axis.
    pub attachment: f64,
    /// Coning `β_c` (rad) of the root-body axes.
    pub coning: f64,
    /// The blade's scale above which a finite rate acts as its limit
    /// (docs/theory.md §3, "Rigid limits"); `None`: every rate as it is.
    pub rigid: Option<RigidLimit>,
}

/// Rigid-body inertia of the root hardware on the five root DOFs
/// (docs/theory.md §3, "Root hardware mass"): assembled as
/// `A += mass`, `B += Ω gyroscopic`, `C += Ω² centrifugal`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RootInertia {
    /// Mass block (kg, kg·m, kg·m²; symmetric).
    pub mass: [[f64; 5]; 5],
    /// Coriolis (gyroscopic) block per unit `Ω` (skew-symmetric).
    pub gyroscopic: [[f64; 5]; 5],
    /// Centrifugal stiffness per `Ω²` (symmetric).
    pub centrifugal: [[f64; 5]; 5],
    /// Centrifugal force along the blade axis per `Ω²` (kg·m), added to the
    /// root tension that a flexstrap or a hinge's cuff carries.
    pub tension: f64,
}

impl RootInertia {
    /// Adds another element's blocks.
    pub fn add(&mut self, o: &RootInertia) {
        for i in 0..5 {
            for j in 0..5 {
                self.mass[i][j] += o.mass[i][j];
                self.gyroscopic[i][j] += o.gyroscopic[i][j];
                self.centrifugal[i][j] += o.centrifugal[i][j];
            }
        }
        self.tension += o.tension;
    }
    /// Adds `s` times another's blocks.
    pub fn add_scaled(&mut self, o: &RootInertia, s: f64) {
        for i in 0..5 {
            for j in 0..5 {
                self.mass[i][j] += s * o.mass[i][j];
                self.gyroscopic[i][j] += s * o.gyroscopic[i][j];
                self.centrifugal[i][j] += s * o.centrifugal[i][j];
            }
        }
        self.tension += s * o.tension;
    }
}

impl RootRows {
    /// Adds `s` times another's blocks (and its constraint rows, entry by
    /// entry, where both have the same number of them).
    pub fn add_scaled(&mut self, o: &RootRows, s: f64) {
        for i in 0..5 {
            for j in 0..5 {
                self.stiffness[i][j] += s * o.stiffness[i][j];
                self.damping[i][j] += s * o.damping[i][j];
                self.structural[i][j] += s * o.structural[i][j];
            }
        }
        self.inertia.add_scaled(&o.inertia, s);
        if self.constraints.len() == o.constraints.len() {
            for (a, b) in self.constraints.iter_mut().zip(&o.constraints) {
                for i in 0..5 {
                    a[i] += s * b[i];
                }
            }
        }
    }
    pub(crate) fn new() -> Self {
        RootRows {
            stiffness: [[0.0; 5]; 5],
            damping: [[0.0; 5]; 5],
            structural: [[0.0; 5]; 5],
            constraints: vec![],
            constraint_sources: vec![],
            inertia: RootInertia::default(),
            attached: vec![],
            limit: None,
            rigid_parts: vec![],
        }
    }

    /// Empty rows for `load`, with its frame's rigid limit.
    pub(crate) fn at(load: &Load) -> Self {
        RootRows { limit: load.frame.rigid, ..RootRows::new() }
    }

    /// The error of the first part that could not be reduced at this load
    /// ([`Attached::error`]).
    pub fn check(&self) -> Result<()> {
        match self.attached.iter().find_map(|a| a.error.clone()) {
            Some(e) => Err(e),
            None => Ok(()),
        }
    }

    /// Keeps the parts' own coordinates whose `ω² = K/M` is at most
    /// [`crate::assembly::OWN_COORDINATE_LIMIT`] times `top` (the blade's
    /// largest `C_jj/A_jj`, [`crate::assembly::blade_top`]) and drops the
    /// others; returns how many it dropped.
    pub fn keep_resolved(&mut self, top: f64) -> usize {
        let mut dropped = 0;
        for at in &mut self.attached {
            let m = at.len();
            let keep: Vec<usize> =
                (0..5)
                    .chain((5..5 + m).filter(|&i| {
                        at.stiffness[(i, i)] <= crate::assembly::OWN_COORDINATE_LIMIT * top * at.mass[(i, i)]
                    }))
                    .collect();
            if keep.len() == 5 + m {
                continue;
            }
            dropped += 5 + m - keep.len();
            let sub =
                |x: &faer::Mat<f64>| faer::Mat::<f64>::from_fn(keep.len(), keep.len(), |i, j| x[(keep[i], keep[j])]);
            at.mass = sub(&at.mass);
            at.damping = sub(&at.damping);
            at.stiffness = sub(&at.stiffness);
            at.names = keep[5..].iter().map(|&i| at.names[i - 5].clone()).collect();
            for f in &mut at.first_moments {
                *f = keep.iter().map(|&i| f[i]).collect();
            }
        }
        dropped
    }

    /// How many generalized coordinates the parts add (`Σ m`).
    pub fn attached_len(&self) -> usize {
        self.attached.iter().map(Attached::len).sum()
    }
    fn add_outer(m: &mut [[f64; 5]; 5], g: &[f64; 5], k: f64) {
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += k * g[i] * g[j];
            }
        }
    }
    /// Adds a point or angular element of rate `k` and damper `c` on row
    /// `g`: `k gᵀg` and `c gᵀg`, or, when `k` is infinite or either is above
    /// the rigid limit ([`RootRows::is_rigid`]), the constraint `g q = 0`.
    pub(crate) fn add_element(&mut self, name: impl std::fmt::Display, g: [f64; 5], k: f64, c: f64) {
        if self.is_rigid(&g, k, c) {
            self.constraints.push(g);
            self.constraint_sources.push(name.to_string());
            return;
        } else if k != 0.0 {
            Self::add_outer(&mut self.stiffness, &g, k);
        }
        if c != 0.0 {
            Self::add_outer(&mut self.damping, &g, c);
        }
    }
    /// Adds the structural damping `η k gᵀg` of an elastomer of finite rate
    /// `k` and loss factor `η` (its complex stiffness `k(1 + iη)`).
    pub(crate) fn add_loss(&mut self, g: [f64; 5], k: f64, eta: f64) {
        if eta != 0.0 && k != 0.0 && !self.is_rigid(&g, k, 0.0) {
            Self::add_outer(&mut self.structural, &g, eta * k);
        }
    }
    /// Adds the derivative of [`RootRows::add_element`]'s contribution
    /// `(g, k, c)` for the rates `(dg, dk, dc)`: `d(k gᵀg) = dk gᵀg + k(dgᵀg + gᵀdg)`
    /// (and the same for `c`); an infinite `k` adds the constraint row's
    /// derivative `dg`, and is an error when `dk ≠ 0` (undefined). A rate
    /// above the rigid limit is its constraint: `dg`, and no rate of `k` or
    /// `c` (the limit does not depend on them).
    pub(crate) fn add_d_element(
        &mut self,
        name: impl std::fmt::Display,
        g: [f64; 5],
        dg: [f64; 5],
        (k, dk): (f64, f64),
        (c, dc): (f64, f64),
    ) -> std::result::Result<(), String> {
        if k.is_infinite() {
            if dk != 0.0 {
                return Err(format!("{name}: the rate of an infinite (rigid) stiffness has no derivative"));
            }
            self.constraints.push(dg);
            self.constraint_sources.push(name.to_string());
        } else if self.is_rigid(&g, k, c) {
            self.constraints.push(dg);
            self.constraint_sources.push(name.to_string());
            return Ok(());
        } else {
            Self::add_d_outer(&mut self.stiffness, &g, &dg, k, dk);
        }
        Self::add_d_outer(&mut self.damping, &g, &dg, c, dc);
        Ok(())
    }
    /// Derivative of [`RootRows::add_loss`]: `d(η k gᵀg)`.
    pub(crate) fn add_d_loss(&mut self, g: [f64; 5], dg: [f64; 5], (k, dk): (f64, f64), (eta, deta): (f64, f64)) {
        if !self.is_rigid(&g, k, 0.0) {
            Self::add_d_outer(&mut self.structural, &g, &dg, eta * k, deta * k + eta * dk);
        }
    }
    fn add_d_outer(m: &mut [[f64; 5]; 5], g: &[f64; 5], dg: &[f64; 5], k: f64, dk: f64) {
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += dk * g[i] * g[j] + k * (dg[i] * g[j] + g[i] * dg[j]);
            }
        }
    }
    /// True when some element has a non-zero loss factor (the complex
    /// eigen-problem of docs/theory.md §4).
    pub fn has_structural_damping(&self) -> bool {
        self.structural.iter().flatten().any(|&x| x != 0.0)
    }
    /// True when any row is damped.
    pub fn has_damping(&self) -> bool {
        self.damping.iter().flatten().any(|&x| x != 0.0)
    }
}

/// Derivative of [`point_row`] for rates `dp` of the position and `dd` of
/// the (unit) direction.
pub fn d_point_row(p: [f64; 3], d: [f64; 3], dp: [f64; 3], dd: [f64; 3]) -> [f64; 5] {
    let a = point_row(dp, d);
    let b = point_row([0.0; 3], d);
    let c = point_row(p, dd);
    std::array::from_fn(|i| a[i] - b[i] + c[i])
}

/// Row of a point element at `p` along the unit direction `d`:
/// `g = [d_y, x d_y − y d_x, d_z, x d_z − z d_x, y d_z − z d_y]`.
pub fn point_row(p: [f64; 3], d: [f64; 3]) -> [f64; 5] {
    let [x, y, z] = p;
    let [dx, dy, dz] = d;
    [dy, x * dy - y * dx, dz, x * dz - z * dx, y * dz - z * dy]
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

    /// Names of every design parameter: the bare Table-1 names of the named
    /// helpers (`k_c`, `delta3_deg`, `h`, `k_y`, …) and `part.param` for all.
    pub fn param_names(&self) -> Vec<String> {
        let mut out = Vec::new();
        for p in &self.parts {
            for (n, _) in p.kind.element().params() {
                if p.kind.element().shares(n) {
                    out.push(n.to_string());
                }
                out.push(format!("{}.{}", p.name, n));
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// The value of a named parameter (the first part that has it).
    pub fn param(&self, name: &str) -> Result<f64> {
        for p in &self.parts {
            for (n, v) in p.kind.element().params() {
                if matches_name(p, n, name) {
                    return Ok(v);
                }
            }
        }
        Err(self.unknown(name))
    }

    /// The values of a named parameter in every part it addresses (more
    /// than one for a bare name several parts share).
    pub fn param_values(&self, name: &str) -> Vec<f64> {
        let mut out = Vec::new();
        for p in &self.parts {
            for (n, v) in p.kind.element().params() {
                if matches_name(p, n, name) {
                    out.push(v);
                }
            }
        }
        out
    }

    fn unknown(&self, name: &str) -> Error {
        Error::UnknownName {
            what: "retention parameter".into(),
            name: name.into(),
            expected: self.param_names().join(", "),
        }
    }

    /// A copy with the named parameters changed in every part that has
    /// them; an unknown name is an error.
    pub fn with_params(&self, changes: &[(&str, f64)]) -> Result<Retention> {
        let mut out = self.clone();
        for &(name, value) in changes {
            let mut hit = false;
            for p in out.parts.iter_mut() {
                let names: Vec<&str> = p.kind.element().params().iter().map(|x| x.0).collect();
                for n in names {
                    if matches_name(p, n, name) {
                        p.kind.element_mut().set(n, value);
                        hit = true;
                    }
                }
            }
            if !hit {
                return Err(self.unknown(name));
            }
        }
        for p in &out.parts {
            p.kind.element().validate(&p.name)?;
        }
        Ok(out)
    }

    /// True when some part's stiffness depends on the rotor speed other
    /// than through `Ω²` (a flexstrap, a flexbeam).
    pub fn has_flexstrap(&self) -> bool {
        self.parts.iter().any(|p| p.kind.element().speed_dependent())
    }

    /// True when some part adds generalized coordinates (a flexbeam with
    /// mass, docs/theory.md §3).
    pub fn has_own_coordinates(&self) -> bool {
        self.parts.iter().any(|p| matches!(&p.kind, PartKind::Flexbeam(f) if f.has_mass()))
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

    /// The tension each part receives from a root tension `t0` (N): parallel
    /// tension paths (flexstraps, flexbeams; [`Element::axial_stiffness`]
    /// `k_i = EA_i/ℓ_i`) share it as `t0 k_i / Σk_j`; if some are rigid
    /// (`ea = inf`) those share it equally and the others carry none (the
    /// limit of the rule); every other part gets `t0` (docs/theory.md §3,
    /// "Load paths").
    pub fn tension_shares(&self, t0: f64) -> Vec<f64> {
        let k: Vec<Option<f64>> = self.parts.iter().map(|p| p.kind.element().axial_stiffness()).collect();
        let rigid = k.iter().flatten().filter(|x| x.is_infinite()).count();
        let total: f64 = k.iter().flatten().sum();
        k.iter()
            .map(|k| match *k {
                None => t0,
                Some(x) if rigid > 0 => {
                    if x.is_infinite() {
                        t0 / rigid as f64
                    } else {
                        0.0
                    }
                }
                Some(x) => t0 * x / total,
            })
            .collect()
    }

    /// Checks that every flexbeam can be condensed at a root tension `t0`
    /// (N): `√(T₀/EI_min) e_a` at most [`Flexbeam::MAX_TENSION_NUMBER`]
    /// (beyond it the beam is a string and its integration too long);
    /// an error naming the part's smallest rigidity otherwise.
    pub fn check_tension(&self, t0: f64) -> Result<()> {
        for p in &self.parts {
            if let PartKind::Flexbeam(f) = &p.kind {
                f.check_tension(&p.name, t0)?;
            }
        }
        Ok(())
    }

    /// Checks the parts that must end at the blade's attachment `e_a` (m):
    /// a flexbeam's last station.
    pub fn check_attachment(&self, attachment: f64) -> Result<()> {
        for p in &self.parts {
            if let PartKind::Flexbeam(f) = &p.kind {
                let e = f.length();
                if (e - attachment).abs() > 1e-9 * attachment.abs().max(e.abs()) {
                    return Err(Error::invalid(
                        format!("{}.span[{}]", p.name, f.span.len() - 1),
                        e,
                        format!("the blade's attachment e_a = {attachment}, where a flexbeam ends"),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The derivative of [`Retention::rows`] at a root tension `t0`: the 5×5
/// blocks and the derivative of every constraint row (aligned with
/// [`RootRows::constraints`], zero rows where a row does not move).
#[derive(Debug, Clone, PartialEq)]
pub struct DRows {
    /// `∂` of the stiffness, damping and structural blocks; its
    /// `constraints` are the constraint rows' derivatives.
    pub rows: RootRows,
    /// Why the derivative is undefined (the rate of a rigid element), if it is.
    pub undefined: Option<String>,
}

impl Retention {
    /// The derivative of [`Retention::rows_on`] at `load` (its `t0` the
    /// whole root tension, N, hardware included) with respect to a named
    /// parameter (every part it addresses, as [`Retention::with_params`]
    /// sets them all), or to `t0` itself (`name = None`): each part at its
    /// share of the tension ("Load paths", docs/theory.md §3), a hardware
    /// mass's centrifugal force through the tension it adds, and a tension
    /// path's `ea` through the shares it moves (a central difference of the
    /// shares, which are algebraic in `ea`). An unknown name is an error.
    pub fn d_rows(&self, load: &Load, name: Option<&str>) -> Result<DRows> {
        let out;
        let mut undefined = None;
        let mut hit = name.is_none();
        let frac = self.tension_shares(1.0);
        // ∂/∂t0 of every part at its share (the tension a hardware mass adds).
        let tension_rate = |out: &mut Option<RootRows>| -> Result<RootRows> {
            if let Some(r) = out {
                return Ok(r.clone());
            }
            let r = self.d_parts(load, &frac, None)?.0;
            *out = Some(r.clone());
            Ok(r)
        };
        let mut cached = None;
        match name {
            None => {
                out = tension_rate(&mut cached)?;
            }
            Some(name) => {
                let (d, why, found) =
                    self.d_parts(load, &frac, Some(name)).map(|(d, w)| (d, w, true)).or_else(|e| {
                        if matches!(e, Error::UnknownName { .. }) {
                            Ok((RootRows::new(), None, false))
                        } else {
                            Err(e)
                        }
                    })?;
                hit |= found;
                undefined = why;
                let mut d = d;
                // Hardware tension: its rate acts through every part's tension rate.
                let dt = d.inertia.tension;
                if dt != 0.0 {
                    let w2 = load.omega * load.omega;
                    let r = tension_rate(&mut cached)?;
                    d.add_scaled(&r, w2 * dt);
                }
                // The shares t0 k_i/Σk move with the paths' axial stiffness
                // k_i = EA_i/ℓ_i (its `ea`, a strap's length, a beam's span).
                let ks: Vec<Option<f64>> = self.parts.iter().map(|p| p.kind.element().axial_stiffness()).collect();
                let all_finite = ks.iter().flatten().all(|k| k.is_finite());
                let sum: f64 = ks.iter().flatten().sum();
                for (i, p) in self.parts.iter().enumerate() {
                    let Some(k) = ks[i] else { continue };
                    for (n, v) in p.kind.element().params() {
                        if !matches_name(p, n, name) {
                            continue;
                        }
                        if n == "ea" && !k.is_finite() {
                            undefined
                                .get_or_insert(format!("{}.ea = inf: the rate of an infinite axial rigidity", p.name));
                            continue;
                        }
                        // With a rigid path the finite ones carry nothing, whatever their k.
                        if !all_finite {
                            continue;
                        }
                        let h = 1e-6 * v.abs().max(1e-6);
                        let k_at = |x: f64| {
                            let mut e = p.kind.clone();
                            e.element_mut().set(n, x);
                            e.element().axial_stiffness().unwrap_or(k)
                        };
                        let dk = (k_at(v + h) - k_at(v - h)) / (2.0 * h);
                        if dk == 0.0 {
                            continue;
                        }
                        for (j, q) in self.parts.iter().enumerate() {
                            let Some(kj) = ks[j] else { continue };
                            let ds = load.t0 * (if i == j { sum } else { 0.0 } - kj) / (sum * sum) * dk;
                            let mut one = RootRows::new();
                            let own = Load { t0: load.t0 * frac[j], ..*load };
                            if let Err(why) = q.kind.element().d_rows(&q.name, &own, Wrt::Tension, &mut one) {
                                undefined.get_or_insert(why);
                            }
                            d.add_scaled(&one, ds);
                        }
                    }
                }
                out = d;
            }
        }
        if !hit {
            return Err(self.unknown(name.unwrap_or_default()));
        }
        Ok(DRows { rows: out, undefined })
    }

    /// Each part's own [`Element::d_rows`] at its share of `load.t0`
    /// (`frac`: the shares per unit tension); `None`: with respect to the
    /// whole `t0`. `UnknownName` when `name` addresses no part.
    fn d_parts(&self, load: &Load, frac: &[f64], name: Option<&str>) -> Result<(RootRows, Option<String>)> {
        let mut out = RootRows::new();
        let mut undefined = None;
        let mut hit = name.is_none();
        for (p, &f) in self.parts.iter().zip(frac) {
            let e = p.kind.element();
            let own_load = Load { t0: load.t0 * f, ..*load };
            let mut own = RootRows::at(&own_load);
            e.rows_at(&p.name, &own_load, &mut own);
            let n_rows = own.constraints.len();
            let (wrts, scale): (Vec<Wrt<'_>>, f64) = match name {
                None => (vec![Wrt::Tension], f),
                Some(name) => (
                    e.params().iter().filter(|(n, _)| matches_name(p, n, name)).map(|(n, _)| Wrt::Param(n)).collect(),
                    1.0,
                ),
            };
            hit |= !wrts.is_empty();
            let mut d = RootRows::new();
            d.constraints = vec![[0.0; 5]; n_rows];
            for wrt in wrts {
                let mut one = RootRows::at(&own_load);
                if !own.rigid_parts.is_empty() {
                    // A block above the rigid limit is a constraint there.
                    undefined.get_or_insert(limits::block_rate_undefined(&p.name, wrt));
                    continue;
                }
                if let Err(why) = e.d_rows(&p.name, &own_load, wrt, &mut one) {
                    undefined.get_or_insert(why);
                }
                let m = one.constraints.len();
                if m != 0 && m != n_rows {
                    return Err(Error::Numerical(format!(
                        "{}: {m} constraint-row derivatives for {n_rows} rows",
                        p.name
                    )));
                }
                d.add_scaled(&one, 1.0);
            }
            let dg = std::mem::take(&mut d.constraints);
            d.constraints = vec![];
            out.add_scaled(&d, scale);
            out.constraints.extend(dg.iter().map(|r| r.map(|x| x * scale)));
            out.constraint_sources.extend(own.constraint_sources);
        }
        if !hit {
            return Err(self.unknown(name.unwrap_or_default()));
        }
        Ok((out, undefined))
    }
}

fn matches_name(p: &Part, param: &str, name: &str) -> bool {
    (p.kind.element().shares(param) && name == param)
        || name.strip_prefix(p.name.as_str()).and_then(|r| r.strip_prefix('.')) == Some(param)
}

/// The design parameters of a part, by name.
pub fn params(kind: &PartKind) -> Vec<(&'static str, f64)> {
    kind.element().params()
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

/// Serde's `skip_serializing_if` for optional rates: files written before a
/// field existed and files written now read the same.
pub(crate) fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

/// A snubber's checks: rate `k`, lever, offset and hinge station.
pub(crate) fn check_snubber(part: &str, k_name: &str, k: f64, lever: f64, h: f64, hinge: f64) -> Result<()> {
    stiffness(Field(part, k_name), k)?;
    finite(Field(part, "lever"), lever)?;
    finite(Field(part, "h"), h)?;
    finite(Field(part, "hinge"), hinge)
}

/// `part.param`, formatted only when an error needs it.
#[derive(Clone, Copy)]
pub(crate) struct Field<'a>(pub(crate) &'a str, pub(crate) &'a str);

impl std::fmt::Display for Field<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn point_row_is_the_stretch_of_a_rigid_motion() {
        // δ = d·(t + θ×P), θ = (φ, −β, ξ), t = (0, v₀, w₀) (docs/theory.md §1).
        let p = [0.3, -0.2, 0.7];
        let d: [f64; 3] = [0.2, 0.5, -0.4];
        let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let d = d.map(|x| x / n);
        let q = [0.01, -0.02, 0.03, 0.015, -0.025];
        let th = [q[4], -q[3], q[1]];
        let cr = [th[1] * p[2] - th[2] * p[1], th[2] * p[0] - th[0] * p[2], th[0] * p[1] - th[1] * p[0]];
        let dr = [cr[0], q[0] + cr[1], q[2] + cr[2]];
        let delta: f64 = (0..3).map(|i| d[i] * dr[i]).sum();
        let g = point_row(p, d);
        let got: f64 = (0..5).map(|i| g[i] * q[i]).sum();
        assert!((delta - got).abs() < 1e-16);
    }
}
