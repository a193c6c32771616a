//! The blade's tabulated properties and point masses as design parameters
//! (docs/theory.md §8, "Table scales"): `blade.ei_lag_scale` multiplies the
//! `ei_lag` column at every station, `blade.point_masses[k].mass` is the
//! `k`-th point mass (kg). `blade.twist_deg_scale` turns the inertia axes'
//! twist (`inertia_twist_deg`) with the structural twist.

use super::{sections, Blade, Sections};
use crate::error::{finite, non_negative, positive, Error, Result};
use faer::Mat;

/// The scales on the blade's section columns, in the order of
/// [`Sections`]' columns (`blade.mass_scale`, …; dimensionless, 1 as given).
pub const BLADE_SCALES: [&str; 7] =
    ["mass_scale", "i_yy_scale", "i_zz_scale", "ei_flap_scale", "ei_lag_scale", "gj_scale", "twist_deg_scale"];

/// The scales on the columns, the columns as given and the inertia axes'
/// twist as given (none: every scale 1).
#[derive(Debug, Clone, Default)]
pub(super) struct Scales(Option<Box<Given>>);

/// The scales, the columns they multiply and the inertia-axis twist.
type Given = ([f64; 7], Sections, Vec<f64>);

/// A blade design parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Which {
    /// The scale on column `i` of [`BLADE_SCALES`].
    Scale(usize),
    /// The mass of point mass `k`.
    PointMass(usize),
}

/// The derivatives of a blade's matrices ([`super::BladeMatrices`]) with
/// respect to one of its design parameters, on its basis held fixed.
#[derive(Debug, Clone)]
pub struct DMatrices {
    /// `∂A`.
    pub a: Mat<f64>,
    /// `∂G` (per unit `Ω`).
    pub g: Mat<f64>,
    /// `∂K_e`.
    pub k_e: Mat<f64>,
    /// `∂K_Ω` (per `Ω²`).
    pub k_omega: Mat<f64>,
    /// `∂T(0)/Ω²` (kg·m).
    pub tension_root: f64,
}

impl Sections {
    fn column_mut(&mut self, i: usize) -> &mut Vec<f64> {
        match i {
            0 => &mut self.mass,
            1 => &mut self.i_yy,
            2 => &mut self.i_zz,
            3 => &mut self.ei_flap,
            4 => &mut self.ei_lag,
            5 => &mut self.gj,
            _ => &mut self.twist_deg,
        }
    }
}

impl Blade {
    /// The blade's design parameter names: `blade.<column>_scale` for each
    /// section column ([`BLADE_SCALES`]) and `blade.point_masses[k].mass`
    /// for each point mass.
    pub fn param_names(&self) -> Vec<String> {
        let mut out: Vec<String> = BLADE_SCALES.iter().map(|n| format!("blade.{n}")).collect();
        out.extend((0..self.masses.len()).map(|k| format!("blade.point_masses[{k}].mass")));
        out
    }

    fn which(&self, name: &str) -> Option<Which> {
        let rest = name.strip_prefix("blade.")?;
        if let Some(i) = BLADE_SCALES.iter().position(|n| *n == rest) {
            return Some(Which::Scale(i));
        }
        let k: usize = rest.strip_prefix("point_masses[")?.strip_suffix("].mass")?.parse().ok()?;
        (k < self.masses.len()).then_some(Which::PointMass(k))
    }

    /// The value of a design parameter of [`Blade::param_names`], if it is one.
    pub fn param(&self, name: &str) -> Option<f64> {
        Some(match self.which(name)? {
            Which::Scale(i) => self.scales.0.as_ref().map_or(1.0, |b| b.0[i]),
            Which::PointMass(k) => self.masses[k].mass,
        })
    }

    /// The SI unit of a design parameter (`"1"` for a scale, `"kg"` for a point mass).
    pub fn param_unit(&self, name: &str) -> Option<&'static str> {
        Some(match self.which(name)? {
            Which::Scale(_) => "1",
            Which::PointMass(_) => "kg",
        })
    }

    /// True when the blade's basis spans the same shapes at every value of
    /// the parameter: the cantilever basis under a scale on a whole `EI`,
    /// `GJ` or mass column (the cantilever problem `(EI w'')'' = ω² m w`
    /// keeps its modes under a constant factor on either), on `i_yy` or
    /// `i_zz` where the other is zero or in a constant ratio (the polar
    /// inertia then scales as a whole), on the twist (the cantilever shapes
    /// are untwisted), and under a point mass (not in the cantilever
    /// shapes). The enriched basis's rotating shapes change with each.
    pub fn basis_fixed_under(&self, name: &str) -> bool {
        let Some(w) = self.which(name) else { return false };
        if self.basis != super::Basis::Cantilever {
            return false;
        }
        match w {
            Which::Scale(1 | 2) => {
                let (a, b) = (&self.sections.i_yy, &self.sections.i_zz);
                let ratio_constant = a
                    .iter()
                    .zip(b)
                    .all(|(x, y)| (x * b[0] - y * a[0]).abs() <= 1e-12 * (x * b[0]).abs().max((y * a[0]).abs()));
                a.iter().all(|&x| x == 0.0) || b.iter().all(|&x| x == 0.0) || ratio_constant
            }
            _ => true,
        }
    }

    fn check_value(name: &str, w: Which, value: f64) -> Result<()> {
        finite(name, value)?;
        match w {
            Which::Scale(1 | 2) => non_negative(name, value),
            Which::Scale(6) => Ok(()),
            _ => positive(name, value),
        }
    }

    /// The columns and point masses at `value` of parameter `w`.
    fn set_value(&mut self, w: Which, value: f64) {
        match w {
            Which::Scale(i) => {
                if self.scales.0.is_none() {
                    let given = (self.sections.clone(), self.extras.inertia_twist_deg.clone());
                    self.scales.0 = Some(Box::new(([1.0; 7], given.0, given.1)));
                }
                if let Some(b) = self.scales.0.as_mut() {
                    b.0[i] = value;
                    *self.sections.column_mut(i) = b.1.column_mut(i).iter().map(|x| x * value).collect();
                    if i == 6 {
                        // The twist turns the section as a whole: its
                        // inertia axes with its structural ones.
                        self.extras.inertia_twist_deg = b.2.iter().map(|x| x * value).collect();
                    }
                }
            }
            Which::PointMass(k) => {
                self.masses[k].mass = value;
                self.point_masses[k].1 = value;
            }
        }
    }

    /// The same blade with a design parameter of [`Blade::param_names`] set
    /// to `value`, its basis rebuilt from the new tables (same basis kind,
    /// counts and reference point): the blade built with the column
    /// multiplied by hand. An unknown name or a value out of range is an
    /// error naming it.
    pub fn with_param(&self, name: &str, value: f64) -> Result<Blade> {
        let Some(w) = self.which(name) else {
            return Err(Error::UnknownName {
                what: "blade parameter".into(),
                name: name.into(),
                expected: self.param_names().join(", "),
            });
        };
        Self::check_value(name, w, value)?;
        let mut b = self.clone();
        b.set_value(w, value);
        b.rebuilt_at(b.modes, b.basis, b.shape_point)
    }

    /// The blade at `value` of `w` on this blade's basis (the quadrature's
    /// section values refilled, the shapes kept).
    fn on_this_basis(&self, w: Which, value: f64) -> Blade {
        let mut b = self.clone();
        b.set_value(w, value);
        let q = &mut b.quad;
        let col = |c: &[f64]| q.s.iter().map(|&s| b.sections.interp(c, s)).collect::<Vec<f64>>();
        let (mass, i_yy, i_zz) = (col(&b.sections.mass), col(&b.sections.i_yy), col(&b.sections.i_zz));
        let (ei_flap, ei_lag, gj) = (col(&b.sections.ei_flap), col(&b.sections.ei_lag), col(&b.sections.gj));
        let twist: Vec<f64> = col(&b.sections.twist_deg).into_iter().map(f64::to_radians).collect();
        let (t0, t1) = sections::tail_moments(&b.sections, &q.s);
        (q.mass, q.i_yy, q.i_zz, q.ei_flap, q.ei_lag, q.gj, q.twist, q.tail_m0, q.tail_m1) =
            (mass, i_yy, i_zz, ei_flap, ei_lag, gj, twist, t0, t1);
        if q.extras.is_some() {
            q.extras = Some(super::offsets::QuadExtras::new(&b.sections, &b.extras, &q.s));
        }
        b
    }

    /// The derivatives of the matrices at `(θ₀, β_c)` (rad) with respect to
    /// a design parameter, on this blade's basis held fixed (docs/theory.md
    /// §8, "Table scales"). The matrices are affine in every scale but the
    /// twist's and in a point mass, so the difference over `±value/2` is
    /// their exact derivative (rounding aside); the twist's is a central
    /// difference of step `2e-4·max(|s|, 1)`.
    pub fn d_matrices(&self, name: &str, theta0: f64, beta_c: f64) -> Result<DMatrices> {
        let Some(w) = self.which(name) else {
            return Err(Error::UnknownName {
                what: "blade parameter".into(),
                name: name.into(),
                expected: self.param_names().join(", "),
            });
        };
        let v = self.param(name).unwrap_or(1.0);
        let h = if w == Which::Scale(6) { 2e-4 * v.abs().max(1.0) } else { 0.5 * v.abs().max(f64::MIN_POSITIVE) };
        let p = self.on_this_basis(w, v + h).matrices(theta0, beta_c)?;
        let m = self.on_this_basis(w, v - h).matrices(theta0, beta_c)?;
        let d =
            |x: &Mat<f64>, y: &Mat<f64>| Mat::from_fn(x.nrows(), x.ncols(), |i, j| (x[(i, j)] - y[(i, j)]) / (2.0 * h));
        Ok(DMatrices {
            a: d(&p.a, &m.a),
            g: d(&p.g, &m.g),
            k_e: d(&p.k_e, &m.k_e),
            k_omega: d(&p.k_omega, &m.k_omega),
            tension_root: (p.tension_root - m.tension_root) / (2.0 * h),
        })
    }
}
