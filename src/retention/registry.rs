//! The registry of element kinds: [`PartKind`], one variant per element
//! type, tagged by the input file's `type`, made by the one `elements!`
//! list in `retention/mod.rs` (each line: the variant, the element's file
//! and type, its `type`).

use super::*;

/// One element type of the registry ([`PartKind::REGISTRY`]).
#[derive(Debug, Clone, Copy)]
pub struct Entry {
    /// The input file's `type` (also the builder's name).
    pub tag: &'static str,
    /// One line on what it is ([`Declared::DOC`]).
    pub doc: &'static str,
    /// Its parameters ([`Declared::PARAMS`]).
    pub params: &'static [Param],
    /// A typical design of it ([`Declared::example`]).
    pub example: fn(&mut Draw<'_>) -> PartKind,
}

pub(super) fn example_of<T: Declared + Into<PartKind>>(draw: &mut Draw<'_>) -> PartKind {
    T::example(draw).into()
}

/// An element type of the registry: its input file `type` and its part
/// of a [`PartKind`] (the one place a kind is matched to its type).
pub trait Kind: Element + Declared + Sized + Into<PartKind> {
    /// The input file's `type`.
    const TYPE: &'static str;
    /// The element when `kind` is of this type.
    fn of(kind: &PartKind) -> Option<&Self>;
}

/// The element kinds: each variant wraps its element type, tagged by the
/// input file's `type`.
macro_rules! elements {
    ($($variant:ident($m:ident::$ty:ident) = $tag:literal,)*) => {
        $(
            mod $m;
            pub use $m::$ty;
        )*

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

            /// Every element type with its declaration, in order.
            pub const REGISTRY: &'static [Entry] = &[$(Entry {
                tag: $tag,
                doc: <$ty as Declared>::DOC,
                params: <$ty as Declared>::PARAMS,
                example: $crate::retention::registry::example_of::<$ty>,
            }),*];

            /// The declared parameters of the kind's element type.
            pub fn declared(&self) -> &'static [Param] {
                match self {
                    $(PartKind::$variant(_) => <$ty as Declared>::PARAMS,)*
                }
            }

            /// The declaration of `type = tag`, if any.
            pub fn entry(tag: &str) -> Option<&'static Entry> {
                Self::REGISTRY.iter().find(|e| e.tag == tag)
            }

            /// The element behind the kind.
            pub fn element(&self) -> &dyn Element {
                match self {
                    $(PartKind::$variant(e) => e,)*
                }
            }

            pub(super) fn element_mut(&mut self) -> &mut dyn Element {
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

            impl Kind for $ty {
                const TYPE: &'static str = $tag;
                fn of(kind: &PartKind) -> Option<&Self> {
                    match kind {
                        PartKind::$variant(e) => Some(e),
                        #[allow(unreachable_patterns)]
                        _ => None,
                    }
                }
            }
        )*
    };
}
pub(super) use elements;

/// A named part of a retention system.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Unique name within its retention (e.g. `"pitch_link"`).
    pub name: String,
    /// What it is, with its design parameters.
    pub kind: PartKind,
}

/// A declared parameter as the docs tables write it: `` `name` (unit,
/// default x): doc``.
fn key_doc(p: &Param) -> String {
    let mut notes: Vec<String> = vec![];
    match p.shape {
        Shape::Profile => notes.push("a number or one per `span` station".into()),
        Shape::Matrix5 => notes.push("5×5, row-major".into()),
        _ => {}
    }
    if let Shape::Choice(names) = p.shape {
        let names: Vec<String> = names.iter().map(|n| format!("`\"{n}\"`")).collect();
        notes.push(format!("one of {}", names.join(", ")));
    }
    if !p.unit.is_empty() && p.unit != "1" {
        notes.push(p.unit.to_string());
    }
    let num = |x: f64| if x.is_infinite() { "inf".to_string() } else { format!("{x}") };
    match p.default {
        Fallback::Required => {}
        Fallback::Number(x) => notes.push(format!("default {}", num(x))),
        Fallback::Vector3(v) => notes.push(format!("default [{}]", v.map(num).join(", "))),
        Fallback::Counts(c) => notes.push(format!("default [{}, {}, {}]", c[0], c[1], c[2])),
        Fallback::Name(n) => notes.push(format!("default `\"{n}\"`")),
    }
    let shape = if p.shape == Shape::Vector3 { " = [·, ·, ·]" } else { "" };
    let notes = if notes.is_empty() { String::new() } else { format!(" ({})", notes.join(", ")) };
    format!("`{}`{shape}{notes}: {}", p.name, p.doc)
}

impl PartKind {
    /// The docs' table of element types (Markdown): each `type`, what it
    /// is and its keys with units and defaults, from the declarations
    /// ([`PartKind::REGISTRY`]); docs/input-format.md holds it, checked by
    /// the tests.
    pub fn markdown_table() -> String {
        let mut out = String::from("| `type` | what it is | keys |\n|---|---|---|\n");
        for e in Self::REGISTRY {
            let keys: Vec<String> = e.params.iter().map(key_doc).collect();
            let keys = if keys.is_empty() { "—".to_string() } else { keys.join("; ") };
            out += &format!("| `{}` | {} | {keys} |\n", e.tag, e.doc);
        }
        out
    }
}
