//! The flexstrap: a massless tension beam from the hub to the attachment.

use super::{root, Element, Field, Load, RootRows, Wrt};
use crate::error::{positive, Error, Result};

super::element! {
    /// A massless beam-torsion member clamped at the hub (`x = 0`), of length
    /// `ℓ_f`, carrying the blade's centrifugal tension `T₀`: its end stiffness
    /// is the exact solution of `EI u'''' − T₀ u'' = 0` ([`tension_beam`]),
    /// torsion `GJ_f/ℓ_f`; untwisted, so no lag-flap blocks (paper Eq. 14;
    /// docs/theory.md §3). It stiffens with rotor speed. Beside other tension
    /// paths it carries its share of `T₀` by `EA/ℓ_f`; the general case is the
    /// [`super::Flexbeam`].
    pub struct Flexstrap: "A massless, uniform beam-torsion member from the hub carrying the tension." {
        length_f as "length": f64 => "m", "length ℓ_f from the hub to the attachment", design;
        ei_lag_f as "ei_lag": f64 => "N·m²", "lag bending rigidity", design;
        ei_flap_f as "ei_flap": f64 => "N·m²", "flap bending rigidity", design;
        gj_f as "gj": f64 => "N·m²", "torsional rigidity", design;
        /// Parallel tension paths share the tension by `EA/ℓ_f`
        /// (docs/theory.md §3, "Load paths").
        ea: f64 => "N", "axial rigidity, by which parallel tension paths share the tension",
            default Number(super::DEFAULT_EA) skip, design;
    }
    example(d) {
        Flexstrap {
            length_f: d.u(0.8, 1.5),
            ei_lag_f: d.u(1.5e5, 2e5),
            ei_flap_f: d.u(5e4, 7e4),
            gj_f: d.u(5e4, 7e4),
            ea: d.u(1e8, 5e8),
        }
    }
}

impl Element for Flexstrap {
    super::fields!();
    /// `ea` needs the part's name (`flexstrap.ea`): it is not in Table 1.
    fn shares(&self, param: &str) -> bool {
        param != "ea"
    }
    fn validate(&self, part: &str) -> Result<()> {
        for (n, v) in self.params() {
            if n != "ea" {
                let key = super::names::declared_key(<Self as super::Declared>::PARAMS, n);
                positive(Field(part, key), v)?;
            }
        }
        if !(self.ea > 0.0) {
            return Err(Error::invalid(Field(part, "ea"), self.ea, "an axial rigidity > 0 (inf by default)"));
        }
        Ok(())
    }
    fn rows(&self, part: &str, t0: f64, rows: &mut RootRows) {
        let (l11, l12, l22) = tension_beam(self.ei_lag_f, self.length_f, t0);
        let (f11, f12, f22) = tension_beam(self.ei_flap_f, self.length_f, t0);
        let mut s = [[0.0; 5]; 5];
        for (a, b, k11, k12, k22) in [(root::V0, root::XI, l11, l12, l22), (root::W0, root::BETA, f11, f12, f22)] {
            s[a][a] += k11;
            s[a][b] += k12;
            s[b][a] += k12;
            s[b][b] += k22;
        }
        s[root::PHI][root::PHI] += self.gj_f / self.length_f;
        rows.add_block(part, &s);
    }
    fn speed_dependent(&self) -> bool {
        true
    }
    fn axial_stiffness(&self) -> Option<f64> {
        Some(self.ea / self.length_f)
    }
    /// Through [`d_tension_beam`]: the length and rigidities, and the root
    /// tension (the strap's speed dependence).
    fn d_rows(&self, _part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        // Rates of (ei_lag, ei_flap, length, t0, gj).
        let r = match wrt {
            Wrt::Param("ei_lag_f") => [1.0, 0.0, 0.0, 0.0, 0.0],
            Wrt::Param("ei_flap_f") => [0.0, 1.0, 0.0, 0.0, 0.0],
            Wrt::Param("length_f") => [0.0, 0.0, 1.0, 0.0, 0.0],
            Wrt::Param("gj_f") => [0.0, 0.0, 0.0, 0.0, 1.0],
            Wrt::Tension => [0.0, 0.0, 0.0, 1.0, 0.0],
            Wrt::Param(_) => return Ok(()),
        };
        let dl = d_tension_beam(self.ei_lag_f, self.length_f, load.t0);
        let df = d_tension_beam(self.ei_flap_f, self.length_f, load.t0);
        let s = &mut rows.stiffness;
        for (a, b, d, dei) in [(root::V0, root::XI, dl, r[0]), (root::W0, root::BETA, df, r[1])] {
            let k: [f64; 3] = std::array::from_fn(|i| d[i][0] * dei + d[i][1] * r[2] + d[i][2] * r[3]);
            s[a][a] += k[0];
            s[a][b] += k[1];
            s[b][a] += k[1];
            s[b][b] += k[2];
        }
        s[root::PHI][root::PHI] += r[4] / self.length_f - r[2] * self.gj_f / (self.length_f * self.length_f);
        Ok(())
    }
}

/// Derivatives of [`tension_beam`]'s `(k11, k12, k22)` (rows) with respect
/// to `(ei, len, t0)` (columns). With `u = a² = T₀ℓ²/EI`,
/// `k11 = (EI/ℓ³) F₁₁(u)`, `k12 = −(EI/ℓ²) F₁₂(u)`, `k22 = (EI/ℓ) F₂₂(u)`;
/// `F'(u)` from the same series below `a = 0.5` and from the closed form
/// above it (`dF/du = (dF/da)/(2a)`), so `∂/∂T₀` is regular at `T₀ = 0`.
pub fn d_tension_beam(ei: f64, len: f64, t0: f64) -> [[f64; 3]; 3] {
    let u = t0.max(0.0) / ei * len * len;
    let a = u.sqrt();
    // (F11, F12, F22) and their u-derivatives.
    let (f, fp): ([f64; 3], [f64; 3]) = if a < 0.5 {
        let mut fact = [1.0f64; 40];
        for i in 1..40 {
            fact[i] = fact[i - 1] * i as f64;
        }
        let (mut n, mut np) = ([0.0; 3], [0.0; 3]);
        let (mut d, mut dp) = (0.0, 0.0);
        let mut pw = 1.0; // u^j
        let mut pwm = 0.0; // j u^{j-1}
        for j in 0..14 {
            let c = [1.0 / fact[2 * j + 1], 1.0 / fact[2 * j + 2], (2 * j + 2) as f64 / fact[2 * j + 3]];
            let cd = (2 * j + 2) as f64 / fact[2 * j + 4];
            for i in 0..3 {
                n[i] += c[i] * pw;
                np[i] += c[i] * pwm;
            }
            d += cd * pw;
            dp += cd * pwm;
            pwm = (j + 1) as f64 * pw;
            pw *= u;
        }
        (n.map(|x| x / d), std::array::from_fn(|i| (np[i] * d - n[i] * dp) / (d * d)))
    } else {
        let e1 = (-a).exp();
        let e2 = e1 * e1;
        let (s, c, cm1) = (1.0 - e2, 1.0 + e2, 1.0 + e2 - 2.0 * e1);
        let n = [a * a * a * s, a * a * cm1, a * a * c - a * s];
        let np = [3.0 * a * a * s + a * a * a * c, 2.0 * a * cm1 + a * a * s, a * c + a * a * s - s];
        let d = a * s - 2.0 * cm1;
        let dp = a * c - s;
        (n.map(|x| x / d), std::array::from_fn(|i| (np[i] * d - n[i] * dp) / (d * d) / (2.0 * a)))
    };
    let (l2, l3, l4) = (len * len, len * len * len, len * len * len * len);
    [
        [(f[0] - u * fp[0]) / l3, ei / l4 * (-3.0 * f[0] + 2.0 * u * fp[0]), fp[0] / len],
        [-(f[1] - u * fp[1]) / l2, -ei / l3 * (-2.0 * f[1] + 2.0 * u * fp[1]), -fp[1]],
        [(f[2] - u * fp[2]) / len, ei / l2 * (-f[2] + 2.0 * u * fp[2]), len * fp[2]],
    ]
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
    fn d_tension_beam_matches_central_differences() {
        // Central differences of the closed form / series (O(h²)), on both
        // sides of the a = 0.5 switch.
        let (ei, l) = (2.0e5, 1.5);
        for t0 in [0.0, 1.0e4, 2.0e4, 3.0e5, 4.0e6] {
            let d = d_tension_beam(ei, l, t0);
            let x = [ei, l, t0];
            for c in 0..3 {
                let h = 1e-5 * x[c].abs().max(if c == 2 { 1e3 } else { 1.0 });
                let (mut p, mut m) = (x, x);
                p[c] += h;
                m[c] -= h;
                if c == 2 && t0 == 0.0 {
                    m[c] = 0.0; // one-sided at T = 0
                }
                let kp = tension_beam(p[0], p[1], p[2]);
                let km = tension_beam(m[0], m[1], m[2]);
                let fd = [kp.0 - km.0, kp.1 - km.1, kp.2 - km.2].map(|v| v / (p[c] - m[c]));
                for i in 0..3 {
                    let tol = if c == 2 && t0 == 0.0 { 1e-4 } else { 1e-7 };
                    assert!(
                        (d[i][c] - fd[i]).abs() <= tol * fd[i].abs().max(1e-300),
                        "t0 {t0} k{i} d{c}: {} vs {}",
                        d[i][c],
                        fd[i]
                    );
                }
            }
        }
    }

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
