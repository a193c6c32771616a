//! `element!`: an element type declared once. One line per parameter (its
//! field and type, its input key when that differs, unit, doc line,
//! default, design names) makes the struct with its field docs, its serde
//! form (keys, defaults, what is left out of the output, unknown keys
//! refused), its [`Declared::PARAMS`](super::Declared::PARAMS) and the
//! [`Element::params`](super::Element::params) / `set` of its design
//! parameters ([`fields!`](super::fields)).

use super::{AngularDof, Fallback, HingeKind, Profile, Shape};

/// A type a declared parameter holds: its [`Shape`], its value from a
/// declared [`Fallback`], and its design components (the numbers that
/// [`Element::params`](super::Element::params) names, one per design name).
pub(crate) trait Value: Clone + PartialEq {
    /// What the docs tables and the builders say it holds.
    const SHAPE: Shape;
    /// The value of a declared default (the declaration's variant is the
    /// type's own: a mismatch is a declaration error, caught by the tests
    /// over every element).
    fn from_fallback(f: Fallback) -> Self;
    /// Whether the value is written as the default `d` would be, so that the
    /// output leaves it out.
    fn same(&self, d: &Self) -> bool {
        self == d
    }
    /// Pushes `(names[i], component i)` for each design name.
    fn design(&self, _names: &'static [&'static str], _out: &mut Vec<(&'static str, f64)>) {}
    /// Sets design component `i`.
    fn set(&mut self, _i: usize, _v: f64) {}
}

impl Value for f64 {
    const SHAPE: Shape = Shape::Number;
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Number(x) = f else { unreachable!("a number's default is a number") };
        x
    }
    fn design(&self, names: &'static [&'static str], out: &mut Vec<(&'static str, f64)>) {
        out.extend(names.iter().map(|&n| (n, *self)));
    }
    fn set(&mut self, _i: usize, v: f64) {
        *self = v;
    }
}

impl Value for [f64; 3] {
    const SHAPE: Shape = Shape::Vector3;
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Vector3(x) = f else { unreachable!("a vector's default is a vector") };
        x
    }
    fn design(&self, names: &'static [&'static str], out: &mut Vec<(&'static str, f64)>) {
        out.extend(names.iter().copied().zip(*self));
    }
    fn set(&mut self, i: usize, v: f64) {
        self[i] = v;
    }
}

/// A flexbeam's table: its design names (the value and the table's scale)
/// are the flexbeam's own [`Element::params`](super::Element::params).
impl Value for Profile {
    const SHAPE: Shape = Shape::Profile;
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Number(x) = f else { unreachable!("a profile's default is a number") };
        Profile::Uniform(x)
    }
    /// A uniform default: every value that value (one per station or one).
    fn same(&self, d: &Self) -> bool {
        match d {
            Profile::Uniform(x) => self.values().iter().all(|v| v == x),
            Profile::Stations(_) => self == d,
        }
    }
}

impl Value for Vec<f64> {
    const SHAPE: Shape = Shape::Stations;
    fn from_fallback(_: Fallback) -> Self {
        unreachable!("stations have no default")
    }
}

impl Value for [usize; 3] {
    const SHAPE: Shape = Shape::Counts;
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Counts(c) = f else { unreachable!("counts' default are counts") };
        c
    }
}

impl Value for [[f64; 5]; 5] {
    const SHAPE: Shape = Shape::Matrix5;
    fn from_fallback(_: Fallback) -> Self {
        unreachable!("a matrix has no default")
    }
}

impl Value for AngularDof {
    const SHAPE: Shape = Shape::Choice(&["xi", "beta", "phi"]);
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Name(n) = f else { unreachable!("a choice's default is a name") };
        AngularDof::parse(n).expect("a declared default is one of the names")
    }
}

impl Value for HingeKind {
    const SHAPE: Shape = Shape::Choice(&["flap", "lag", "both"]);
    fn from_fallback(f: Fallback) -> Self {
        let Fallback::Name(n) = f else { unreachable!("a choice's default is a name") };
        HingeKind::parse(n).expect("a declared default is one of the names")
    }
}

/// The design parameters of a declared element: each parameter's design
/// names with its components, in declaration order (what
/// [`fields!`](super::fields) makes [`Element::params`](super::Element::params)
/// and `set` of).
pub(crate) trait Fields {
    /// Every design parameter by name.
    fn design(&self) -> Vec<(&'static str, f64)>;
    /// Sets the design parameter `name` (another name: nothing).
    fn set_design(&mut self, name: &str, v: f64);
}

/// `params` and `set` of an [`Element`](super::Element): its declared
/// design parameters ([`Fields`]).
macro_rules! fields {
    () => {
        fn params(&self) -> Vec<(&'static str, f64)> {
            $crate::retention::declare::Fields::design(self)
        }
        fn set(&mut self, name: &str, value: f64) {
            $crate::retention::declare::Fields::set_design(self, name, value)
        }
    };
}
pub(crate) use fields;

/// An element type declared once: the struct's docs and attributes, then
/// `pub struct Name: "what it is (Declared::DOC)" { ... }` with one line
/// per parameter,
///
/// ```text
/// /// Further lines of the field's docs (optional).
/// field [as "key"]: Type => "unit", "doc line" [, default Variant(value) [skip]] [, design [["a", "b"]]];
/// ```
///
/// (`as`: the input key when not the field's name; `default`: the
/// [`Fallback`] variant and value where the input leaves it out, `skip`
/// leaving it out of the output at that value; `design`: the design names,
/// the field's own name when no list is given), then optionally
/// `extra { field: Type, }` (fields that are not parameters: not read nor
/// written, `Default` when read), then `example(d) { ... }`
/// ([`Declared::example`](super::Declared::example)).
macro_rules! element {
    (
        $(#[$meta:meta])*
        pub struct $name:ident : $kind_doc:literal {
            $(
                $(#[doc = $fdoc:literal])*
                $field:ident $(as $key:literal)? : $ty:ty => $unit:literal, $doc:literal
                $(, default $fk:ident ($($fv:tt)*) $($skip:ident)?)?
                $(, design $([$($dn:literal),* $(,)?])?)?
                ;
            )*
        }
        $(extra { $($(#[doc = $xdoc:literal])* $xvis:vis $xfield:ident : $xty:ty,)* })?
        example($d:ident) $example:block
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
        #[serde(from = "Raw", into = "Raw")]
        pub struct $name {
            $(
                #[doc = concat!($doc, $crate::retention::declare::unit_note!($unit), ".")]
                $(#[doc = $fdoc])*
                pub $field: $ty,
            )*
            $($($(#[doc = $xdoc])* $xvis $xfield: $xty,)*)?
        }

        /// The input file's form of the element: what serde reads and writes.
        #[derive(serde::Serialize, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Raw {
            $(
                $(#[serde(rename = $key)])?
                $(#[serde(default, skip_serializing_if = "Option::is_none")] #[doc = stringify!($fk)])?
                $field: $crate::retention::declare::raw_type!($ty $(, $fk)?),
            )*
        }

        impl From<Raw> for $name {
            #[allow(unused_variables)]
            fn from(raw: Raw) -> Self {
                $name {
                    $($field: $crate::retention::declare::read_value!(raw.$field, $ty $(, $fk($($fv)*))?),)*
                    $($($xfield: Default::default(),)*)?
                }
            }
        }

        impl From<$name> for Raw {
            #[allow(unused_variables)]
            fn from(e: $name) -> Self {
                Raw { $($field: $crate::retention::declare::write_value!(e.$field, $ty $(, $fk($($fv)*) $($skip)?)?),)* }
            }
        }

        impl $crate::retention::Declared for $name {
            const DOC: &'static str = $kind_doc;
            const PARAMS: &'static [$crate::retention::Param] = &[$(
                $crate::retention::Param {
                    name: $crate::retention::declare::key!($field $(, $key)?),
                    shape: <$ty as $crate::retention::declare::Value>::SHAPE,
                    unit: $unit,
                    default: $crate::retention::declare::fallback!($($fk($($fv)*))?),
                    doc: $doc,
                    design: $crate::retention::declare::design!($field $(design $([$($dn),*])?)?),
                },
            )*];
            fn example($d: &mut $crate::retention::Draw<'_>) -> Self $example
        }

        impl $crate::retention::declare::Fields for $name {
            fn design(&self) -> Vec<(&'static str, f64)> {
                #[allow(unused_mut)]
                let mut out = Vec::new();
                $($crate::retention::declare::Value::design(
                    &self.$field,
                    $crate::retention::declare::design!($field $(design $([$($dn),*])?)?),
                    &mut out,
                );)*
                out
            }
            fn set_design(&mut self, _name: &str, _v: f64) {
                $(
                    let names: &[&str] = $crate::retention::declare::design!($field $(design $([$($dn),*])?)?);
                    if let Some(i) = names.iter().position(|n| *n == _name) {
                        $crate::retention::declare::Value::set(&mut self.$field, i, _v);
                        return;
                    }
                )*
            }
        }
    };
}
pub(crate) use element;

/// A field doc's unit: none for a name, "dimensionless" for `"1"`.
macro_rules! unit_note {
    ("") => {
        ""
    };
    ("1") => {
        " (dimensionless)"
    };
    ($u:literal) => {
        concat!(" (", $u, ")")
    };
}
pub(crate) use unit_note;

/// The input key: the field's name unless given.
macro_rules! key {
    ($f:ident) => {
        stringify!($f)
    };
    ($f:ident, $k:literal) => {
        $k
    };
}
pub(crate) use key;

/// The design names: none, the field's own name, or the list.
macro_rules! design {
    ($f:ident) => {
        &[]
    };
    ($f:ident design) => {
        &[stringify!($f)]
    };
    ($f:ident design [$($n:literal),*]) => {
        &[$($n),*]
    };
}
pub(crate) use design;

/// The declared default, or [`Fallback::Required`].
macro_rules! fallback {
    () => {
        $crate::retention::Fallback::Required
    };
    ($k:ident($($v:tt)*)) => {
        $crate::retention::Fallback::$k($($v)*)
    };
}
pub(crate) use fallback;

/// The input form's type: optional where there is a default.
macro_rules! raw_type {
    ($t:ty) => {
        $t
    };
    ($t:ty, $k:ident) => {
        Option<$t>
    };
}
pub(crate) use raw_type;

/// A read value, or the declared default where the input leaves it out.
macro_rules! read_value {
    ($e:expr, $t:ty) => {
        $e
    };
    ($e:expr, $t:ty, $k:ident($($v:tt)*)) => {
        $e.unwrap_or_else(|| <$t as $crate::retention::declare::Value>::from_fallback($crate::retention::Fallback::$k($($v)*)))
    };
}
pub(crate) use read_value;

/// A value to write; with `skip`, none at the declared default.
macro_rules! write_value {
    ($e:expr, $t:ty) => {
        $e
    };
    ($e:expr, $t:ty, $k:ident($($v:tt)*)) => {
        Some($e)
    };
    ($e:expr, $t:ty, $k:ident($($v:tt)*) skip) => {{
        let d = <$t as $crate::retention::declare::Value>::from_fallback($crate::retention::Fallback::$k($($v)*));
        Some($e).filter(|v| !$crate::retention::declare::Value::same(v, &d))
    }};
}
pub(crate) use write_value;

#[cfg(test)]
mod tests {
    use crate::retention::{Flexbeam, LagSnubber, Profile, Retention};

    /// The written part's keys.
    fn keys(r: &Retention) -> Vec<String> {
        let doc: toml::Table = r.to_toml().unwrap().parse().unwrap();
        doc["retention"].as_array().unwrap()[0].as_table().unwrap().keys().cloned().collect()
    }

    #[test]
    fn a_default_is_left_out_of_the_file_only_where_declared_skip() {
        // The snubber's hinge station (default 0) is written, its viscous
        // rate (default 0, `skip`) is not; both read back.
        let mut r = Retention::free();
        r.add(None, LagSnubber { k_sxi: 1e5, lever: 0.3, h: 0.05, hinge: 0.0, c: 0.0 }).unwrap();
        let k = keys(&r);
        assert!(k.contains(&"hinge".to_string()) && !k.contains(&"c".to_string()), "{k:?}");
        assert_eq!(Retention::from_toml(&r.to_toml().unwrap()).unwrap(), r);
        // A flexbeam's table of zeros at every station is its default (left
        // out), as is the axial rigidity `inf`; a non-zero table is written.
        let mut beam = Flexbeam::new(vec![0.0, 0.2, 0.4], 1e5, 3e4, 2e3);
        beam.mass = Profile::Stations(vec![0.0; 3]);
        beam.i_yy = Profile::Stations(vec![0.0, 1e-3, 0.0]);
        let mut r = Retention::free();
        r.add(None, beam).unwrap();
        let k = keys(&r);
        assert!(!k.contains(&"mass".to_string()) && !k.contains(&"ea".to_string()), "{k:?}");
        assert!(k.contains(&"i_yy".to_string()) && !k.contains(&"modes".to_string()), "{k:?}");
    }
}
