//! The flexbeam: a tension beam of varying section from the hub clamp to
//! the attachment (docs/theory.md §3, "Flexbeam").

use super::flexbeam_riccati::{axpy, inverse4, riccati};

pub use super::profile::Profile;
use super::{difference, root, Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, Error, Result};

fn positive(field: &str, x: f64) -> Result<()> {
    crate::error::positive(field, x)
}

fn non_negative(field: &str, x: f64) -> Result<()> {
    crate::error::non_negative(field, x)
}

fn finite_value(field: &str, x: f64) -> Result<()> {
    finite(field, x)
}

super::element! {
    /// A beam clamped at the hub (`s = r_h = span[0]`, the hub radius, 0 at
    /// the rotor axis) and ending at the blade attachment (`s = e_a`), with section properties along `span`, the principal axes of
    /// its sections pitched by `twist_deg(s) + θ₀ τ(s)` (the collective twists
    /// it elastically from the hub to the clevis, `τ(s) = ∫₀ˢdσ/GJ / ∫₀^{e_a}dσ/GJ`),
    /// carrying its share of the blade's centrifugal tension (by `ea`,
    /// [`super::Retention::tension_shares`]). Massless, it reduces to the exact
    /// condensed end stiffness on `(v₀, ξ, w₀, β)` (paper Eq. 14 with its
    /// lag-flap blocks) at the tension of each speed, and `1/∫ds/GJ` on `φ₀`
    /// (docs/theory.md §3, "Flexbeam"). The uniform, untwisted, massless
    /// flexbeam at zero collective is the [`super::Flexstrap`].
    pub struct Flexbeam:
        "A beam from the hub clamp to the attachment, properties along its span, with mass optional."
    {
        /// Radii from the rotor axis, strictly increasing; `span[0]` is 0 in
        /// the examples, the last must be the blade's attachment.
        span: Vec<f64> => "m", "stations (radii) from the hub clamp (the hub radius ≥ 0) to the attachment e_a";
        /// About the section's vertical principal axis.
        ei_lag: Profile => "N·m²", "lag bending rigidity", design ["ei_lag", "ei_lag_scale"];
        ei_flap: Profile => "N·m²", "flap bending rigidity", design ["ei_flap", "ei_flap_scale"];
        gj: Profile => "N·m²", "torsional rigidity", design ["gj", "gj_scale"];
        /// With mass or rotary inertia the beam adds its fixed-interface
        /// modes as coordinates (docs/theory.md §3).
        mass: Profile => "kg/m", "mass per length", default Number(0.0) skip, design ["mass", "mass_scale"];
        /// About the chordwise axis.
        i_yy: Profile => "kg·m", "flapwise rotary inertia per length",
            default Number(0.0) skip, design ["i_yy", "i_yy_scale"];
        /// About the vertical axis.
        i_zz: Profile => "kg·m", "lagwise rotary inertia per length",
            default Number(0.0) skip, design ["i_zz", "i_zz_scale"];
        /// Nose up.
        twist_deg: Profile => "deg", "built-in pitch of the principal axes",
            default Number(0.0) skip, design ["twist_deg", "twist_deg_scale"];
        modes: [usize; 3] => "", "fixed-interface modes (lag, flap, torsion) of a flexbeam with mass",
            default Counts(Flexbeam::DEFAULT_MODES) skip;
        ea: f64 => "N", "axial rigidity, by which parallel tension paths share the tension",
            default Number(super::DEFAULT_EA) skip, design;
    }
    extra {
        /// The scale on each table (`ei_lag_scale`, …, [`Flexbeam::SCALES`])
        /// and the tables as given: the design parameters that scale a whole
        /// table (docs/theory.md §8). The tables above are the scaled ones (what
        /// every computation and the input file see).
        pub(crate) scales: TableScales,
    }
    example(d) {
        let e = d.attachment;
        let mut beam = Flexbeam::new(vec![0.0, 0.4 * e, e], d.u(1e5, 1.5e5), d.u(3e3, 6e3), d.u(1e3, 1.5e3));
        beam.twist_deg = d.u(0.0, 5.0).into();
        beam.ea = d.u(1e8, 5e8);
        beam
    }
}

/// The scales a flexbeam's tables are multiplied by, and the tables they
/// multiply (set by [`Element::set`] of a `*_scale` name; none: every
/// scale 1).
#[derive(Debug, Clone, PartialEq, Default)]
pub(crate) struct TableScales(Option<Box<([f64; 7], [Profile; 7])>>);

impl TableScales {
    fn factor(&self, i: usize) -> f64 {
        self.0.as_ref().map_or(1.0, |b| b.0[i])
    }
}

impl Flexbeam {
    /// A massless, untwisted flexbeam over `span` (every property a number
    /// or one value per station).
    pub fn new(
        span: Vec<f64>,
        ei_lag: impl Into<Profile>,
        ei_flap: impl Into<Profile>,
        gj: impl Into<Profile>,
    ) -> Self {
        Flexbeam {
            span,
            ei_lag: ei_lag.into(),
            ei_flap: ei_flap.into(),
            gj: gj.into(),
            mass: Profile::default(),
            i_yy: Profile::default(),
            i_zz: Profile::default(),
            twist_deg: Profile::default(),
            modes: Self::DEFAULT_MODES,
            ea: super::DEFAULT_EA,
            scales: TableScales::default(),
        }
    }

    /// The design parameters that scale a whole table, in the order of
    /// its tables (`ei_lag`, `ei_flap`, `gj`, `mass`, `i_yy`, `i_zz`, `twist_deg`): `ei_lag_scale` multiplies `ei_lag` at every
    /// station, and so on (dimensionless, 1 as given).
    pub const SCALES: [&'static str; 7] = [
        "ei_lag_scale",
        "ei_flap_scale",
        "gj_scale",
        "mass_scale",
        "i_yy_scale",
        "i_zz_scale",
        "twist_deg_scale",
    ];

    /// The scale on table `i` of [`Flexbeam::SCALES`].
    pub fn scale(&self, i: usize) -> f64 {
        self.scales.factor(i)
    }

    /// Sets the scale named `name` ([`Flexbeam::SCALES`]) to `s`: the table
    /// becomes the table as given times `s`. False for another name.
    fn set_scale(&mut self, name: &str, s: f64) -> bool {
        let Some(i) = Self::SCALES.iter().position(|n| *n == name) else { return false };
        if self.scales.0.is_none() {
            let given = self.profiles().map(|(_, p)| p.clone());
            self.scales.0 = Some(Box::new(([1.0; 7], given)));
        }
        let Some(b) = self.scales.0.as_mut() else { return false };
        b.0[i] = s;
        let table = b.1[i].scaled(s);
        *self.profiles()[i].1 = table;
        true
    }

    /// The fixed-interface modes `(lag, flap, torsion)` of a flexbeam with
    /// mass when none are given.
    pub const DEFAULT_MODES: [usize; 3] = [4, 4, 2];

    /// The smallest bending rigidity over the span (N·m²).
    pub(super) fn ei_min(&self) -> f64 {
        self.ei_lag.min().min(self.ei_flap.min())
    }

    /// The largest `√(T₀/EI_min) e_a` a flexbeam is condensed at.
    pub const MAX_TENSION_NUMBER: f64 = 200.0;

    /// An error naming `part.ei_lag`/`ei_flap` (its `*_scale` when the
    /// table is scaled) when `√(t0/EI_min) (e_a − r_h)` exceeds [`Flexbeam::MAX_TENSION_NUMBER`] at a tension `t0` (N).
    pub fn check_tension(&self, part: &str, t0: f64) -> Result<()> {
        let a = (t0.max(0.0) / self.ei_min()).sqrt() * self.beam_length();
        if a > Self::MAX_TENSION_NUMBER || a.is_nan() {
            let (which, i) = if self.ei_lag.min() <= self.ei_flap.min() { ("ei_lag", 0) } else { ("ei_flap", 1) };
            // A scaled table names its scale, the parameter that was moved.
            if self.scale(i) != 1.0 {
                return Err(Error::invalid(
                    Field(part, Self::SCALES[i]),
                    self.scale(i),
                    format!(
                        "a scale for which √(T₀/EI)·ℓ ≤ {} (ℓ = e_a − r_h, the beam's length) at the root tension T₀ = {t0:e} N (it is {a:e}: the beam acts as a string)",
                        Self::MAX_TENSION_NUMBER
                    ),
                ));
            }
            return Err(Error::invalid(
                Field(part, which),
                self.ei_min(),
                format!(
                    "a rigidity for which √(T₀/EI)·ℓ ≤ {} (ℓ = e_a − r_h, the beam's length) at the root tension T₀ = {t0:e} N (it is {a:e}: the beam acts as a string)",
                    Self::MAX_TENSION_NUMBER
                ),
            ));
        }
        Ok(())
    }

    /// Its outer end `e_a` (m from the rotor axis, the last station).
    pub fn length(&self) -> f64 {
        self.span.last().copied().unwrap_or(0.0)
    }

    /// The radius of its hub clamp (m, the first station; 0 at the rotor axis).
    pub fn hub_radius(&self) -> f64 {
        self.span.first().copied().unwrap_or(0.0)
    }

    /// The beam's own length `e_a − r_h` (m), hub clamp to attachment.
    pub fn beam_length(&self) -> f64 {
        self.length() - self.hub_radius()
    }

    fn profiles(&mut self) -> [(&'static str, &mut Profile); 7] {
        [
            ("ei_lag", &mut self.ei_lag),
            ("ei_flap", &mut self.ei_flap),
            ("gj", &mut self.gj),
            ("mass", &mut self.mass),
            ("i_yy", &mut self.i_yy),
            ("i_zz", &mut self.i_zz),
            ("twist_deg", &mut self.twist_deg),
        ]
    }

    /// `∫₀ˢ dσ/GJ` at every station (GJ linear on each interval).
    pub(super) fn torsion_compliance(&self) -> Vec<f64> {
        let mut out = vec![0.0];
        for i in 0..self.span.len() - 1 {
            let h = self.span[i + 1] - self.span[i];
            out.push(out[i] + inv_linear(self.gj.at(i), self.gj.at(i + 1), h, h));
        }
        out
    }

    /// The condensed stiffness on `(v₀, ξ, w₀, β, φ₀)` at tension `t0` (N)
    /// and collective `theta0` (rad): the inverse of the end compliance of
    /// the hub-clamped beam (docs/theory.md §3, "Flexbeam").
    pub fn stiffness(&self, t0: f64, theta0: f64) -> [[f64; 5]; 5] {
        self.stiffness_with(t0, theta0, 1.0)
    }

    /// [`Flexbeam::stiffness`] with the integration step scaled by `refine`
    /// (`< 1` finer): the convergence study of the tests.
    pub fn stiffness_with(&self, t0: f64, theta0: f64, refine: f64) -> [[f64; 5]; 5] {
        let g = self.torsion_compliance();
        let gl = *g.last().unwrap_or(&0.0);
        // RK4 with one Richardson step: (16 F_{h/2} − F_h)/15.
        let f1 = self.compliance(t0, theta0, &g, refine);
        let f2 = self.compliance(t0, theta0, &g, 0.5 * refine);
        let mut f = [[0.0; 4]; 4];
        for i in 0..4 {
            for j in 0..4 {
                f[i][j] = (16.0 * f2[i][j] - f1[i][j]) / 15.0;
            }
        }
        let k4 = inverse4(&f);
        let mut k = [[0.0; 5]; 5];
        for i in 0..4 {
            for j in 0..4 {
                k[i][j] = 0.5 * (k4[i][j] + k4[j][i]);
            }
        }
        k[root::PHI][root::PHI] = 1.0 / gl;
        k
    }

    /// End compliance `F(e_a)` over `x = (v, v', w, w')`: RK4 on
    /// `F' = AF + FAᵀ + B(s) − F Q F`, `F(0) = 0`.
    fn compliance(&self, t0: f64, theta0: f64, g: &[f64], refine: f64) -> [[f64; 4]; 4] {
        let t = t0.max(0.0);
        let len = self.beam_length();
        let gl = *g.last().unwrap_or(&1.0);
        let mut f = [[0.0; 4]; 4];
        for i in 0..self.span.len() - 1 {
            let (sa, sb) = (self.span[i], self.span[i + 1]);
            let h = sb - sa;
            let (la, lb) = (self.ei_lag.at(i), self.ei_lag.at(i + 1));
            let (fa, fb) = (self.ei_flap.at(i), self.ei_flap.at(i + 1));
            let (ga, gb) = (self.gj.at(i), self.gj.at(i + 1));
            let (ta, tb) = (self.twist_deg.at(i).to_radians(), self.twist_deg.at(i + 1).to_radians());
            let ei_min = la.min(lb).min(fa).min(fb);
            // Steps: at most 1/128 of the span and 0.04/κ, κ = √(T/EI).
            let kappa = (t / ei_min).sqrt();
            let dmax = refine * (len / 128.0).min(if kappa > 0.0 { 0.04 / kappa } else { f64::INFINITY });
            // (Bounded: `Retention::check_tension` keeps κ e_a ≤ 200 before a solve.)
            let n = ((h / dmax).ceil().min(1e6) as usize).max(4);
            let ds = h / n as f64;
            let b_at = |x: f64| -> [f64; 3] {
                let r = x / h;
                let el = la + (lb - la) * r;
                let ef = fa + (fb - fa) * r;
                let tau = (g[i] + inv_linear(ga, gb, h, x)) / gl;
                let th = ta + (tb - ta) * r + theta0 * tau;
                let (s, c) = th.sin_cos();
                // E⁻¹ = R diag(1/EI_lag, 1/EI_flap) Rᵀ, R = [[c, −s], [s, c]].
                [c * c / el + s * s / ef, c * s * (1.0 / el - 1.0 / ef), s * s / el + c * c / ef]
            };
            for k in 0..n {
                let x0 = k as f64 * ds;
                let (b0, bm, b1) = (b_at(x0), b_at(x0 + 0.5 * ds), b_at(x0 + ds));
                let k1 = riccati(&f, &b0, t);
                let k2 = riccati(&axpy(&f, 0.5 * ds, &k1), &bm, t);
                let k3 = riccati(&axpy(&f, 0.5 * ds, &k2), &bm, t);
                let k4 = riccati(&axpy(&f, ds, &k3), &b1, t);
                for a in 0..4 {
                    for b in 0..4 {
                        f[a][b] += ds / 6.0 * (k1[a][b] + 2.0 * k2[a][b] + 2.0 * k3[a][b] + k4[a][b]);
                    }
                }
            }
        }
        f
    }
}

/// `∫₀ˣ dσ / (g_a + (g_b − g_a) σ/h)`.
pub(super) fn inv_linear(ga: f64, gb: f64, h: f64, x: f64) -> f64 {
    let slope = (gb - ga) / h;
    let r = slope * x / ga;
    if r.abs() < 1e-8 {
        x / ga * (1.0 - 0.5 * r + r * r / 3.0)
    } else {
        r.ln_1p() / slope
    }
}

impl Element for Flexbeam {
    fn has_own_coordinates(&self) -> bool {
        self.has_mass()
    }
    fn drop_own_coordinates(&mut self) {
        self.modes = [0; 3];
    }
    fn check_tension(&self, part: &str, t0: f64) -> Result<()> {
        Flexbeam::check_tension(self, part, t0)
    }
    /// A flexbeam's last station is the blade's attachment.
    fn check_attachment(&self, part: &str, attachment: f64) -> Result<()> {
        let e = self.length();
        if (e - attachment).abs() > 1e-9 * attachment.abs().max(e.abs()) {
            return Err(Error::invalid(
                Field(part, &format!("span[{}]", self.span.len() - 1)),
                e,
                format!("the blade's attachment e_a = {attachment}, where a flexbeam ends"),
            ));
        }
        Ok(())
    }
    /// `ea`, every property given as one number (a table has no single
    /// value) and the scale on each table (`ei_lag_scale`, …,
    /// [`Flexbeam::SCALES`]).
    fn params(&self) -> Vec<(&'static str, f64)> {
        let named = [
            ("ei_lag", &self.ei_lag),
            ("ei_flap", &self.ei_flap),
            ("gj", &self.gj),
            ("mass", &self.mass),
            ("i_yy", &self.i_yy),
            ("i_zz", &self.i_zz),
            ("twist_deg", &self.twist_deg),
        ];
        let mut out: Vec<(&'static str, f64)> = vec![];
        for (i, (n, p)) in named.into_iter().enumerate() {
            if let Profile::Uniform(x) = p {
                out.push((n, *x));
            }
            out.push((Self::SCALES[i], self.scale(i)));
        }
        out.push(("ea", self.ea));
        out
    }
    /// A property given as one number becomes that number with its scale
    /// 1; a `*_scale` multiplies the table as given.
    fn set(&mut self, name: &str, value: f64) {
        if name == "ea" {
            self.ea = value;
        }
        if self.set_scale(name, value) {
            return;
        }
        let mut hit = None;
        for (i, (n, p)) in self.profiles().into_iter().enumerate() {
            if n == name {
                *p = Profile::Uniform(value);
                hit = Some(i);
            }
        }
        if let (Some(i), Some(b)) = (hit, self.scales.0.as_mut()) {
            b.0[i] = 1.0;
            b.1[i] = Profile::Uniform(value);
        }
    }
    /// Part-qualified names only (`flexbeam.ei_lag`): the blade has the same names.
    fn shares(&self, _param: &str) -> bool {
        false
    }
    fn validate(&self, part: &str) -> Result<()> {
        for (i, name) in Self::SCALES.iter().enumerate() {
            let s = self.scale(i);
            finite(Field(part, name), s)?;
            if i < 3 {
                positive(&Field(part, name).to_string(), s)?;
            } else if i < 6 {
                non_negative(&Field(part, name).to_string(), s)?;
            }
        }
        let n = self.span.len();
        if n < 2 {
            return Err(Error::invalid(
                Field(part, "span"),
                format!("{n} stations"),
                "at least 2 stations (0 and e_a)",
            ));
        }
        for (i, &s) in self.span.iter().enumerate() {
            finite(format!("{part}.span[{i}]"), s)?;
        }
        if !(self.span[0] >= 0.0) {
            return Err(Error::invalid(
                format!("{part}.span[0]"),
                self.span[0],
                "the hub clamp's radius, ≥ 0 (0: at the rotor axis)",
            ));
        }
        for i in 1..n {
            if self.span[i] <= self.span[i - 1] {
                return Err(Error::invalid(format!("{part}.span[{i}]"), self.span[i], "strictly increasing stations"));
            }
        }
        self.ei_lag.check(part, "ei_lag", n, positive)?;
        self.ei_flap.check(part, "ei_flap", n, positive)?;
        self.gj.check(part, "gj", n, positive)?;
        self.twist_deg.check(part, "twist_deg", n, finite_value)?;
        for (name, p) in [("mass", &self.mass), ("i_yy", &self.i_yy), ("i_zz", &self.i_zz)] {
            p.check(part, name, n, non_negative)?;
        }
        if self.has_mass() {
            let [l, f, t] = self.modes;
            if l + f + t > 60 {
                return Err(Error::invalid(
                    Field(part, "modes"),
                    format!("({l}, {f}, {t})"),
                    "at most 60 fixed-interface modes in all",
                ));
            }
        }
        if !(self.ea > 0.0) {
            return Err(Error::invalid(Field(part, "ea"), self.ea, "an axial rigidity > 0 (inf by default)"));
        }
        Ok(())
    }
    fn rows(&self, part: &str, t0: f64, rows: &mut RootRows) {
        self.rows_at(part, &Load { t0, ..Load::default() }, rows);
    }
    fn rows_at(&self, part: &str, load: &Load, rows: &mut RootRows) {
        let k = if self.has_mass() {
            // docs/theory.md §3, "Flexbeam with mass".
            let r = self.reduce(part, load, 1);
            rows.attached.push(r.attached);
            r.static_stiffness
        } else {
            self.stiffness(load.t0, load.collective)
        };
        rows.add_block(part, &k);
    }
    fn speed_dependent(&self) -> bool {
        true
    }
    /// A central difference of the condensed stiffness (fourth order, step
    /// 3e-3 of the value), for the rigidities, the twist and the tension
    /// (one-sided below a tension of two steps, where it is clamped at 0);
    /// `ea` moves only the tension shares ([`super::Retention::d_rows`]).
    fn d_rows(&self, part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        if self.has_mass() {
            return Err(Error::NoDerivative {
                field: part.into(),
                reason: "the sensitivities of a flexbeam with mass are not implemented".into(),
            });
        }
        let d = match wrt {
            Wrt::Tension => {
                let scale = self.ei_min() / (self.beam_length() * self.beam_length());
                let h = 3e-3 * load.t0.abs().max(scale);
                difference(|t| self.stiffness(t, load.collective), load.t0, h, load.t0 < 2.0 * h)
            }
            Wrt::Param("ea") => return Ok(()),
            // Massless, its mass scales leave it massless.
            Wrt::Param("mass_scale" | "i_yy_scale" | "i_zz_scale") => return Ok(()),
            Wrt::Param(n @ ("mass" | "i_yy" | "i_zz")) => {
                return Err(Error::NoDerivative {
                    field: Field(part, n).to_string(),
                    reason: "the sensitivities of a flexbeam with mass are not implemented".into(),
                });
            }
            Wrt::Param(n) => {
                let Some(v) = self.params().iter().find(|(m, _)| *m == n).map(|x| x.1) else { return Ok(()) };
                let floor = if n == "twist_deg" || n == "twist_deg_scale" { 1.0 } else { 1e-300 };
                let h = 3e-3 * v.abs().max(floor);
                difference(
                    |x| {
                        let mut b = self.clone();
                        b.set(n, x);
                        b.stiffness(load.t0, load.collective)
                    },
                    v,
                    h,
                    false,
                )
            }
        };
        for i in 0..5 {
            for j in 0..5 {
                rows.stiffness[i][j] += d[i][j];
            }
        }
        Ok(())
    }
    fn axial_stiffness(&self) -> Option<f64> {
        Some(self.ea / self.beam_length())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inv_linear_matches_the_logarithm() {
        // ∫₀ʰ dσ/(a + bσ) = ln(1 + bh/a)/b (any table of integrals).
        let (ga, gb, h) = (3.0, 5.0, 0.7);
        let b = (gb - ga) / h;
        assert!((inv_linear(ga, gb, h, h) - (1.0 + b * h / ga).ln() / b).abs() < 1e-15);
        assert!((inv_linear(2.0, 2.0, h, 0.3) - 0.15).abs() < 1e-16);
    }
}
