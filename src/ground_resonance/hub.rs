//! The hub of the ground-resonance model: its own in-plane masses, springs and dampers.

use super::BladeModel;
use crate::error::{non_negative, Error, Result};

/// The keys of a hub table, in order.
pub const HUB_KEYS: [&str; 6] = ["m_x", "m_y", "k_x", "k_y", "c_x", "c_y"];

/// The hub's own effective in-plane masses, springs and dampers (the
/// blades' mass is added by the model). SI: kg, N/m, N·s/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hub {
    /// Effective mass in `x` without the blades (kg).
    pub m_x: f64,
    /// Effective mass in `y` without the blades (kg).
    pub m_y: f64,
    /// Spring in `x` (N/m).
    pub k_x: f64,
    /// Spring in `y` (N/m).
    pub k_y: f64,
    /// Damper in `x` (N·s/m).
    pub c_x: f64,
    /// Damper in `y` (N·s/m).
    pub c_y: f64,
}

impl Hub {
    /// A hub from its six values, checked (each finite and `≥ 0`).
    pub fn new(m_x: f64, m_y: f64, k_x: f64, k_y: f64, c_x: f64, c_y: f64) -> Result<Hub> {
        let h = Hub { m_x, m_y, k_x, k_y, c_x, c_y };
        h.check()?;
        Ok(h)
    }

    /// `(key, value)` pairs in [`HUB_KEYS`] order.
    pub fn fields(&self) -> [(&'static str, f64); 6] {
        [
            ("m_x", self.m_x),
            ("m_y", self.m_y),
            ("k_x", self.k_x),
            ("k_y", self.k_y),
            ("c_x", self.c_x),
            ("c_y", self.c_y),
        ]
    }

    /// Every value finite and `≥ 0`.
    pub fn check(&self) -> Result<()> {
        for (k, v) in self.fields() {
            non_negative(format!("hub.{k}"), v)?;
        }
        Ok(())
    }

    /// A hub from named values: `m_x`, `m_y`, `k_x`, `k_y` are required,
    /// `c_x`, `c_y` default to 0 (an undamped hub). An unknown or repeated
    /// key is an error.
    pub fn from_pairs(pairs: &[(&str, f64)]) -> Result<Hub> {
        let mut vals: [Option<f64>; 6] = [None; 6];
        for &(k, v) in pairs {
            let i = HUB_KEYS.iter().position(|&h| h == k).ok_or_else(|| Error::UnknownName {
                what: "hub key".into(),
                name: k.into(),
                expected: HUB_KEYS.join(", "),
            })?;
            if vals[i].is_some() {
                return Err(Error::invalid(format!("hub.{k}"), v, "given once"));
            }
            vals[i] = Some(v);
        }
        let need = |i: usize, what: &str| {
            vals[i].ok_or_else(|| Error::invalid(format!("hub.{}", HUB_KEYS[i]), "missing", what.to_string()))
        };
        Hub::new(
            need(0, "the hub's effective mass in x (kg)")?,
            need(1, "the hub's effective mass in y (kg)")?,
            need(2, "the hub's spring in x (N/m)")?,
            need(3, "the hub's spring in y (N/m)")?,
            vals[4].unwrap_or(0.0),
            vals[5].unwrap_or(0.0),
        )
    }

    /// Reads a `[hub]` table (docs/input-format.md, "Hub"); errors name the
    /// key and its line.
    pub fn from_toml(text: &str) -> Result<Hub> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            hub: toml::Table,
        }
        let file: File = crate::input::parse(text)?;
        let at = crate::input::Located::new(text);
        let mut pairs = vec![];
        for (k, v) in &file.hub {
            let x = match v {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                other => {
                    let msg = format!("expected a number, got {}", other.type_str());
                    return Err(at.locate(Error::input(k.clone(), msg, None), "hub."));
                }
            };
            pairs.push((k.as_str(), x));
        }
        Hub::from_pairs(&pairs).map_err(|e| at.locate(e, ""))
    }

    /// The hub as a `[hub]` table.
    pub fn to_toml(&self) -> String {
        let mut s = String::from("[hub]\n");
        for (k, v) in self.fields() {
            s.push_str(&format!("{k} = {v:?}\n"));
        }
        s
    }
}

/// Whether each hub direction `(x, y)` is held: its spring `k/M` above
/// [`crate::retention::RigidLimit::STIFFNESS_RATIO`] times `ω_ref²`, its
/// damper `c/M` above [`HUB_DAMPING_RATIO`] times `ω_ref`, or its own mass above [`HUB_MASS_RATIO`] times the blades'
/// (`M` the hub's mass with the blades', `ω_ref` the largest of the rotor
/// speed and the blade model's frequencies).
pub(super) fn hub_locked(model: &BladeModel, hub: &Hub, nb: f64) -> [bool; 2] {
    use crate::retention::RigidLimit;
    let top = (0..model.len())
        .map(|j| (model.stiffness[(j, j)].abs() / model.mass[(j, j)]).sqrt())
        .fold(model.omega, f64::max);
    let held = |m: f64, k: f64, c: f64| {
        let total = m + nb;
        k / total > RigidLimit::STIFFNESS_RATIO * top * top
            || c / total > HUB_DAMPING_RATIO * top
            || m > HUB_MASS_RATIO * nb
    };
    [held(hub.m_x, hub.k_x, hub.c_x), held(hub.m_y, hub.k_y, hub.c_y)]
}

/// The hub's own mass over the blades' above which it does not move.
pub const HUB_MASS_RATIO: f64 = 1e8;

/// `c/(Mω_ref)` above which a hub damper holds its direction: the modes'
/// residual change `ω/(c/M)` is then below 1e-6 (the hub's few
/// coordinates keep the solve accurate far beyond the blade's
/// [`crate::retention::RigidLimit::DAMPING_RATIO`]).
pub const HUB_DAMPING_RATIO: f64 = 1e6;
