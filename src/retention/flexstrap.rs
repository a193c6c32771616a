//! The flexstrap: a massless tension beam from the hub to the attachment.

use serde::{Deserialize, Serialize};

use super::{root, Element, Field, RootRows};
use crate::error::{positive, Error, Result};

/// A massless beam-torsion member clamped at the hub (`x = 0`), of length
/// `ℓ_f`, carrying the blade's centrifugal tension `T₀`: its end stiffness
/// is the exact solution of `EI u'''' − T₀ u'' = 0` ([`tension_beam`]),
/// torsion `GJ_f/ℓ_f`; untwisted, so no lag-flap blocks (paper Eq. 14;
/// docs/theory.md §3). It stiffens with rotor speed. Beside other tension
/// paths it carries its share of `T₀` by `EA/ℓ_f`; the general case is the
/// [`super::Flexbeam`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Flexstrap {
    /// Length `ℓ_f` (m).
    #[serde(rename = "length")]
    pub length_f: f64,
    /// Lag bending rigidity (N·m²).
    #[serde(rename = "ei_lag")]
    pub ei_lag_f: f64,
    /// Flap bending rigidity (N·m²).
    #[serde(rename = "ei_flap")]
    pub ei_flap_f: f64,
    /// Torsional rigidity (N·m²).
    #[serde(rename = "gj")]
    pub gj_f: f64,
    /// Axial rigidity `EA` (N; `inf` by default): parallel tension paths
    /// share the tension by `EA/ℓ_f` (docs/theory.md §3, "Load paths").
    #[serde(default = "inf", skip_serializing_if = "is_inf")]
    pub ea: f64,
}

fn inf() -> f64 {
    f64::INFINITY
}

fn is_inf(x: &f64) -> bool {
    x.is_infinite()
}

impl Element for Flexstrap {
    super::fields!(length_f, ei_lag_f, ei_flap_f, gj_f, ea);
    /// `ea` needs the part's name (`flexstrap.ea`): it is not in Table 1.
    fn shares(&self, param: &str) -> bool {
        param != "ea"
    }
    fn validate(&self, part: &str) -> Result<()> {
        for (n, v) in self.params() {
            if n != "ea" {
                positive(Field(part, n), v)?;
            }
        }
        if !(self.ea > 0.0) {
            return Err(Error::invalid(Field(part, "ea"), self.ea, "an axial rigidity > 0 (inf by default)"));
        }
        Ok(())
    }
    fn rows(&self, _part: &str, t0: f64, rows: &mut RootRows) {
        let (l11, l12, l22) = tension_beam(self.ei_lag_f, self.length_f, t0);
        let (f11, f12, f22) = tension_beam(self.ei_flap_f, self.length_f, t0);
        let s = &mut rows.stiffness;
        for (a, b, k11, k12, k22) in [(root::V0, root::XI, l11, l12, l22), (root::W0, root::BETA, f11, f12, f22)] {
            s[a][a] += k11;
            s[a][b] += k12;
            s[b][a] += k12;
            s[b][b] += k22;
        }
        s[root::PHI][root::PHI] += self.gj_f / self.length_f;
    }
    fn speed_dependent(&self) -> bool {
        true
    }
    fn axial_stiffness(&self) -> Option<f64> {
        Some(self.ea / self.length_f)
    }
}

/// End stiffnesses `(k11, k12, k22)` of a massless beam of rigidity `ei`
/// and length `len`, clamped at its far end, under tension `t0`: the exact
/// solution of `EI u'''' − T₀ u'' = 0` (docs/theory.md §3), with a series in
/// `a² = T₀ℓ²/EI` below `a = 0.5` where the closed form cancels.
pub fn tension_beam(ei: f64, len: f64, t0: f64) -> (f64, f64, f64) {
    let a = (t0.max(0.0) / ei).sqrt() * len;
    if a < 0.5 {
        // Power series of a³ sinh a, a²(cosh a − 1), a(a cosh a − sinh a)
        // and D = a sinh a − 2(cosh a − 1), each divided by a⁴.
        let a2 = a * a;
        let (mut n11, mut n12, mut n22, mut d) = (0.0, 0.0, 0.0, 0.0);
        let mut pw = 1.0; // a^{2j}
        let mut fact = [1.0f64; 40];
        for i in 1..40 {
            fact[i] = fact[i - 1] * i as f64;
        }
        for j in 0..14 {
            n11 += pw / fact[2 * j + 1];
            n12 += pw / fact[2 * j + 2];
            n22 += pw * (2 * j + 2) as f64 / fact[2 * j + 3];
            d += pw * (2 * j + 2) as f64 / fact[2 * j + 4];
            pw *= a2;
        }
        (ei / len.powi(3) * n11 / d, -ei / (len * len) * n12 / d, ei / len * n22 / d)
    } else {
        // Multiply through by 2e^{−a}.
        let k = a / len;
        let e1 = (-a).exp();
        let e2 = e1 * e1;
        let sh = 1.0 - e2; // 2e^{−a} sinh a
        let chm1 = 1.0 + e2 - 2.0 * e1; // 2e^{−a}(cosh a − 1)
        let ch = 1.0 + e2; // 2e^{−a} cosh a
        let d = a * sh - 2.0 * chm1;
        (ei * k.powi(3) * sh / d, -ei * k * k * chm1 / d, ei * k * (a * ch - sh) / d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tension_beam_euler_limit_and_continuity() {
        // T → 0: the Euler cantilever end stiffness 12EI/ℓ³, −6EI/ℓ², 4EI/ℓ
        // (any structures text); the series and closed form meet at a = 0.5.
        let (ei, l) = (2.0e5, 1.5);
        let (a, b, c) = tension_beam(ei, l, 0.0);
        assert!((a / (12.0 * ei / l.powi(3)) - 1.0).abs() < 1e-14);
        assert!((b / (-6.0 * ei / (l * l)) - 1.0).abs() < 1e-14);
        assert!((c / (4.0 * ei / l) - 1.0).abs() < 1e-14);
        let t = (0.5 / l).powi(2) * ei;
        let lo = tension_beam(ei, l, t * (1.0 - 1e-12));
        let hi = tension_beam(ei, l, t * (1.0 + 1e-12));
        assert!((lo.0 / hi.0 - 1.0).abs() < 1e-10);
        assert!((lo.1 / hi.1 - 1.0).abs() < 1e-10);
        assert!((lo.2 / hi.2 - 1.0).abs() < 1e-10);
    }
}
