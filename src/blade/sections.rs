//! Spanwise section tables (docs/theory.md §2): validation, interpolation
//! and the tail integrals that give the centrifugal tension.

use std::f64::consts::PI;

use super::shapes::clamped_free_roots;
use crate::error::{finite, non_negative, positive, Error, Result};

/// Spanwise section properties, tabulated at stations `span` (m from the
/// attachment point) and linearly interpolated between them. SI units:
/// kg/m, kg·m (mass moments per length), N·m², radians.
#[derive(Debug, Clone, PartialEq)]
pub struct Sections {
    /// Stations `s`, from 0 (attachment) to `L = R − e_a`, strictly increasing (m).
    pub span: Vec<f64>,
    /// Mass per length `m` (kg/m).
    pub mass: Vec<f64>,
    /// Mass moment per length about the chordwise axis `I_yy` (kg·m).
    pub i_yy: Vec<f64>,
    /// Mass moment per length about the vertical axis `I_zz` (kg·m).
    pub i_zz: Vec<f64>,
    /// Flap bending rigidity `EI_flap` (N·m²).
    pub ei_flap: Vec<f64>,
    /// Lag bending rigidity `EI_lag` (N·m²).
    pub ei_lag: Vec<f64>,
    /// Torsional rigidity `GJ` (N·m²).
    pub gj: Vec<f64>,
    /// Built-in twist `θ_tw` (degrees, nose up), added to the collective.
    pub twist_deg: Vec<f64>,
}

impl Sections {
    /// A uniform, untwisted section table over a length `length` (m).
    #[allow(clippy::too_many_arguments)]
    pub fn uniform(length: f64, mass: f64, i_yy: f64, i_zz: f64, ei_flap: f64, ei_lag: f64, gj: f64) -> Self {
        let two = |x: f64| vec![x, x];
        Sections {
            span: vec![0.0, length],
            mass: two(mass),
            i_yy: two(i_yy),
            i_zz: two(i_zz),
            ei_flap: two(ei_flap),
            ei_lag: two(ei_lag),
            gj: two(gj),
            twist_deg: two(0.0),
        }
    }

    /// A uniform table whose rigidities follow from the first nonrotating
    /// cantilever frequencies (rad/s), as paper Table 2 gives them:
    /// `EI = (ω₁/(β₁L)²)² m L⁴`, `GJ = (2ω₁/π)² I_p L²`. Only the
    /// frequencies are checked here; the rest is checked by [`super::Blade::new`].
    #[allow(clippy::too_many_arguments)]
    pub fn from_frequencies(
        length: f64,
        mass: f64,
        i_yy: f64,
        i_zz: f64,
        lag_rad_s: f64,
        flap_rad_s: f64,
        torsion_rad_s: f64,
    ) -> Result<Self> {
        positive("lag_rad_s", lag_rad_s)?;
        positive("flap_rad_s", flap_rad_s)?;
        positive("torsion_rad_s", torsion_rad_s)?;
        let b1 = clamped_free_roots(1)[0];
        let ei = |w: f64| (w / (b1 * b1)).powi(2) * mass * length.powi(4);
        let gj = (2.0 * torsion_rad_s / PI).powi(2) * (i_yy + i_zz) * length * length;
        Ok(Sections::uniform(length, mass, i_yy, i_zz, ei(flap_rad_s), ei(lag_rad_s), gj))
    }

    fn columns(&self) -> [(&'static str, &Vec<f64>); 7] {
        [
            ("mass", &self.mass),
            ("i_yy", &self.i_yy),
            ("i_zz", &self.i_zz),
            ("ei_flap", &self.ei_flap),
            ("ei_lag", &self.ei_lag),
            ("gj", &self.gj),
            ("twist_deg", &self.twist_deg),
        ]
    }

    pub(super) fn validate(&self, length: f64) -> Result<()> {
        let n = self.span.len();
        if n < 2 {
            return Err(Error::LengthMismatch { field: "span".into(), got: n, expected: 2 });
        }
        for (name, col) in self.columns() {
            if col.len() != n {
                return Err(Error::LengthMismatch { field: name.into(), got: col.len(), expected: n });
            }
        }
        for (i, s) in self.span.iter().enumerate() {
            finite(format!("span[{i}]"), *s)?;
        }
        for i in 1..n {
            if self.span[i] <= self.span[i - 1] {
                return Err(Error::invalid(format!("span[{i}]"), self.span[i], "strictly increasing stations"));
            }
        }
        if self.span[0].abs() > 1e-9 * length {
            return Err(Error::invalid("span[0]", self.span[0], "0 (the attachment point)"));
        }
        if (self.span[n - 1] - length).abs() > 1e-9 * length {
            return Err(Error::invalid(
                format!("span[{}]", n - 1),
                self.span[n - 1],
                format!("radius - attachment = {length}"),
            ));
        }
        for i in 0..n {
            positive(format!("mass[{i}]"), self.mass[i])?;
            non_negative(format!("i_yy[{i}]"), self.i_yy[i])?;
            non_negative(format!("i_zz[{i}]"), self.i_zz[i])?;
            positive(format!("i_yy[{i}] + i_zz[{i}]"), self.i_yy[i] + self.i_zz[i])?;
            positive(format!("ei_flap[{i}]"), self.ei_flap[i])?;
            positive(format!("ei_lag[{i}]"), self.ei_lag[i])?;
            positive(format!("gj[{i}]"), self.gj[i])?;
            finite(format!("twist_deg[{i}]"), self.twist_deg[i])?;
        }
        Ok(())
    }

    /// Linear interpolation of column `col` at `s` (clamped to the table).
    pub(super) fn interp(&self, col: &[f64], s: f64) -> f64 {
        let sp = &self.span;
        let n = sp.len();
        let i = match sp.partition_point(|&x| x <= s) {
            0 => 0,
            k if k >= n => n - 2,
            k => k - 1,
        };
        let t = (s - sp[i]) / (sp[i + 1] - sp[i]);
        col[i] + t * (col[i + 1] - col[i])
    }

    /// Polar inertia `I_p = I_yy + I_zz` at each station.
    pub(super) fn i_p(&self) -> Vec<f64> {
        self.i_yy.iter().zip(&self.i_zz).map(|(a, b)| a + b).collect()
    }
}

/// Whether a column is constant (to 1e-14 relative).
pub(super) fn is_constant(col: &[f64]) -> bool {
    let first = col[0];
    col.iter().all(|&x| (x - first).abs() <= 1e-14 * first.abs())
}

/// `∫_s^L m dσ` and `∫_s^L m σ dσ` for linear-interpolated `m` (exact), at
/// each point of `at`. Cost linear in the stations and the points: the
/// integrals over whole intervals are summed once from the tip (cumulative
/// tail sums), and each point adds the part of its own interval outboard of
/// it; for points in increasing order (quadrature points) the interval is
/// found by walking forward, else by bisection.
pub(super) fn tail_moments(sec: &Sections, at: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let (sp, m) = (&sec.span, &sec.mass);
    let n = sp.len();
    // Exact integrals of the linear `m` and of `m σ` over `[a, b]`, from the
    // end values `ma = m(a)`, `mb = m(b)` (the trapezoid rule is exact for a
    // line; Simpson's for the quadratic `m σ`).
    let piece = |a: f64, b: f64, ma: f64, mb: f64| -> (f64, f64) {
        let h = b - a;
        (0.5 * h * (ma + mb), h / 6.0 * (ma * (2.0 * a + b) + mb * (a + 2.0 * b)))
    };
    // tail[j] = the integrals over [span[j], L].
    let mut tail = vec![(0.0, 0.0); n];
    for j in (0..n - 1).rev() {
        let (p0, p1) = piece(sp[j], sp[j + 1], m[j], m[j + 1]);
        tail[j] = (tail[j + 1].0 + p0, tail[j + 1].1 + p1);
    }
    let mut cursor = 0usize; // interval of the previous point
    let mut last = f64::NEG_INFINITY;
    at.iter()
        .map(|&s| {
            if s <= sp[0] {
                return tail[0];
            }
            if s >= sp[n - 1] {
                return (0.0, 0.0);
            }
            // The interval [span[i], span[i+1]) holding s.
            if s >= last {
                while sp[cursor + 1] <= s {
                    cursor += 1;
                }
            } else {
                cursor = sp.partition_point(|&x| x <= s) - 1;
            }
            last = s;
            let i = cursor;
            let ms = m[i] + (s - sp[i]) / (sp[i + 1] - sp[i]) * (m[i + 1] - m[i]);
            let (p0, p1) = piece(s, sp[i + 1], ms, m[i + 1]);
            (tail[i + 1].0 + p0, tail[i + 1].1 + p1)
        })
        .unzip()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A table with `m` sampled at non-uniform stations of `[0, len]`.
    fn table(span: Vec<f64>, mass: impl Fn(f64) -> f64) -> Sections {
        let n = span.len();
        let mut s = Sections::uniform(*span.last().unwrap(), 1.0, 1.0, 1.0, 1.0, 1.0, 1.0);
        s.mass = span.iter().map(|&x| mass(x)).collect();
        for c in [&mut s.i_yy, &mut s.i_zz, &mut s.ei_flap, &mut s.ei_lag, &mut s.gj, &mut s.twist_deg] {
            *c = vec![1.0; n];
        }
        s.span = span;
        s
    }

    /// Stations crowded towards the root and the tip (`x = L (1 − cos)/2`
    /// spacing, the ratio of the longest to the shortest interval ~ n/3).
    fn crowded(n: usize, len: f64) -> Vec<f64> {
        (0..n).map(|i| 0.5 * len * (1.0 - (PI * i as f64 / (n - 1) as f64).cos())).collect()
    }

    #[test]
    fn tail_moments_of_a_linear_mass_are_the_closed_form() {
        // m(σ) = a + bσ is reproduced exactly by linear interpolation at any
        // stations, so the tails are the closed forms
        // ∫_s^L m = a(L−s) + b(L²−s²)/2, ∫_s^L mσ = a(L²−s²)/2 + b(L³−s³)/3.
        let (len, a, b) = (7.3, 40.0, -3.9);
        let sec = table(crowded(57, len), |x| a + b * x);
        let at: Vec<f64> = (0..=200).map(|k| len * (k as f64 / 200.0).powf(1.7)).chain([-1.0, 9.0, 2.0, 0.3]).collect();
        let (m0, m1) = tail_moments(&sec, &at);
        for (k, &s) in at.iter().enumerate() {
            let x = s.clamp(0.0, len);
            let e0 = a * (len - x) + b * (len * len - x * x) / 2.0;
            let e1 = a * (len * len - x * x) / 2.0 + b * (len.powi(3) - x.powi(3)) / 3.0;
            assert!((m0[k] - e0).abs() <= 1e-12 * (a * len), "s = {s}: {} vs {e0}", m0[k]);
            assert!((m1[k] - e1).abs() <= 1e-12 * (a * len * len), "s = {s}: {} vs {e1}", m1[k]);
        }
    }

    #[test]
    fn tail_moments_match_the_interval_by_interval_quadrature() {
        // The former O(n²) evaluation: for each point, 2-point Gauss (exact
        // for the quadratic m·σ) over every interval outboard of it, on a
        // non-uniform, non-smooth table.
        let len = 11.0;
        let sec = table(crowded(41, len), |x| 30.0 + 12.0 * (3.1 * x).sin() + if x > 4.0 { 25.0 } else { 0.0 });
        let old = |s: f64| {
            let (mut m0, mut m1) = (0.0, 0.0);
            for pair in sec.span.windows(2) {
                let (a, b) = (pair[0].max(s), pair[1]);
                if b > a {
                    let (h, c) = (0.5 * (b - a), 0.5 * (a + b));
                    let d = h / 3f64.sqrt();
                    let (x1, x2) = (c - d, c + d);
                    let (y1, y2) = (sec.interp(&sec.mass, x1), sec.interp(&sec.mass, x2));
                    m0 += h * (y1 + y2);
                    m1 += h * (y1 * x1 + y2 * x2);
                }
            }
            (m0, m1)
        };
        let at: Vec<f64> = (0..=500).map(|k| len * k as f64 / 500.0).rev().collect();
        let (m0, m1) = tail_moments(&sec, &at);
        for (k, &s) in at.iter().enumerate() {
            let (e0, e1) = old(s);
            assert!((m0[k] - e0).abs() <= 1e-12 * old(0.0).0, "s = {s}: {} vs {e0}", m0[k]);
            assert!((m1[k] - e1).abs() <= 1e-12 * old(0.0).1, "s = {s}: {} vs {e1}", m1[k]);
        }
    }
}
