//! The element trait: what each kind of retention element provides (its
//! parameters, validation, rows and their derivatives), and the state
//! rows are formed at.

use super::{RootFrame, RootInertia, RootRows};
use crate::error::Result;

/// One kind of retention element: its named design parameters, its
/// validation and its rows over the five root DOFs. Adding an element is one
/// file implementing this, one line in [`PartKind`](super::PartKind)'s list, one builder.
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
