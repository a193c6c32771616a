//! The registry of element kinds: [`PartKind`], one variant per element
//! type, tagged by the input file's `type`.

use serde::{Deserialize, Serialize};

use super::*;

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
