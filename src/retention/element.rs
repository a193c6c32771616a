//! The element trait: what each kind of retention element provides (its
//! parameters, validation, rows and their derivatives), and the state
//! rows are formed at.

use super::{RootFrame, RootInertia, RootRows};
use crate::error::Result;

/// One kind of retention element: its named design parameters, its
/// validation and its rows over the five root DOFs. Adding an element is one
/// file declaring it with `element!` (`retention/declare.rs`: the struct,
/// its input form and its [`Declared`]) and implementing this, and one line
/// in the `elements!` list of `retention/mod.rs` (which makes
/// [`PartKind`](super::PartKind)).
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
    /// The rigid mass (kg) the element puts on the root body and its
    /// centre (m, from the attachment, root-body axes): what a lumped model
    /// of the blade on its hub (ground resonance) adds; none by default.
    fn mass(&self) -> Option<(f64, [f64; 3])> {
        None
    }
    /// Whether the element adds generalized coordinates of its own (a
    /// flexbeam with mass, docs/theory.md §3); none by default.
    fn has_own_coordinates(&self) -> bool {
        false
    }
    /// Drops the element's own coordinates, leaving its static condensation
    /// (what a statics-only analysis such as the divergence search uses).
    fn drop_own_coordinates(&mut self) {}
    /// Checks that the element can be formed at a root tension `t0` (N);
    /// errors name `part.param`. Every tension by default.
    fn check_tension(&self, _part: &str, _t0: f64) -> Result<()> {
        Ok(())
    }
    /// Checks an element that must end at the blade's attachment `e_a` (m);
    /// errors name `part.param`. Anywhere by default.
    fn check_attachment(&self, _part: &str, _attachment: f64) -> Result<()> {
        Ok(())
    }
    /// Adds the derivative of [`Element::rows`] with respect to `wrt` (one of
    /// [`Element::params`], or the root tension `t0`) to `rows`: the
    /// stiffness, damping and structural blocks, and the derivative of each
    /// constraint row, in the order [`Element::rows`] adds them (none when
    /// no constraint row moves). `Err(reason)` where the derivative is
    /// undefined (the rate of an infinite stiffness). Design sensitivities,
    /// docs/theory.md §8.
    fn d_rows(&self, part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()>;
}

/// The state a retention's rows are formed at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Load {
    /// Centrifugal tension at the attachment `T₀` (N). [`Retention::rows_at`](super::Retention::rows_at)
    /// passes each tension path its share ([`Retention::tension_shares`](super::Retention::tension_shares)).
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

/// What a declared parameter holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Shape {
    /// One number.
    Number,
    /// Three numbers (a position, a direction, principal inertias).
    Vector3,
    /// A number or one value per station of `span` (a flexbeam property).
    Profile,
    /// Strictly increasing stations (m).
    Stations,
    /// Three counts `(lag, flap, torsion)`.
    Counts,
    /// A 5×5 matrix, row-major.
    Matrix5,
    /// One of the names.
    Choice(&'static [&'static str]),
}

/// A declared parameter's value where the input leaves it out.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Fallback {
    /// It must be given.
    Required,
    /// This number (a profile: uniform).
    Number(f64),
    /// These three numbers.
    Vector3([f64; 3]),
    /// These three counts.
    Counts([usize; 3]),
    /// This name.
    Name(&'static str),
}

/// One parameter of an element type as its input (builder argument, TOML
/// key) reads it, declared once in the element's file
/// ([`Declared::PARAMS`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Param {
    /// The builder's argument and the input file's key.
    pub name: &'static str,
    /// What it holds.
    pub shape: Shape,
    /// SI unit (`"1"`: dimensionless; `"deg"` where the name says so).
    pub unit: &'static str,
    /// Its value where the input leaves it out.
    pub default: Fallback,
    /// One line for the docs tables and the builder's help.
    pub doc: &'static str,
    /// The design parameters (sweeps, sensitivities, `solve_for`,
    /// [`Element::params`]) it gives: none, or their names (its own name,
    /// or one per component).
    pub design: &'static [&'static str],
}

impl Param {
    /// A required parameter, not a design parameter.
    pub const fn new(name: &'static str, shape: Shape, unit: &'static str, doc: &'static str) -> Param {
        Param { name, shape, unit, default: Fallback::Required, doc, design: &[] }
    }
    /// A required number.
    pub const fn number(name: &'static str, unit: &'static str, doc: &'static str) -> Param {
        Param::new(name, Shape::Number, unit, doc)
    }
    /// With a default.
    pub const fn or(self, default: Fallback) -> Param {
        Param { default, ..self }
    }
    /// With a default number.
    pub const fn or_number(self, x: f64) -> Param {
        self.or(Fallback::Number(x))
    }
    /// Giving the design parameters `names`.
    pub const fn design(self, names: &'static [&'static str]) -> Param {
        Param { design: names, ..self }
    }
}

/// An element type's declaration: a line on what it is and its
/// parameters, from which the registry's listings, the docs tables and the
/// tests over every element are derived.
pub trait Declared {
    /// One line on what the element is.
    const DOC: &'static str;
    /// Its parameters, in the builder's order.
    const PARAMS: &'static [Param];
    /// A typical design (finite rates, positions near the root) drawn
    /// from `draw`: what the tests over every element and the fuzz target
    /// start from.
    fn example(draw: &mut Draw<'_>) -> Self
    where
        Self: Sized;
}

/// Uniform draws for [`Declared::example`], with the blade's attachment.
pub struct Draw<'a> {
    /// The blade's attachment `e_a` (m), where a flexbeam ends.
    pub attachment: f64,
    uniform: &'a mut dyn FnMut() -> f64,
}

impl<'a> Draw<'a> {
    /// Draws from `uniform` (values in `[0, 1)`) for a blade attached at
    /// `attachment` (m).
    pub fn new(attachment: f64, uniform: &'a mut dyn FnMut() -> f64) -> Self {
        Draw { attachment, uniform }
    }
    /// A value in `[lo, hi)`.
    pub fn u(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.uniform)()
    }
}
