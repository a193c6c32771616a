//! The elastic blade: section tables, shape functions (paper Eqs. 8-9) and
//! the modal matrices of paper Eq. 1 split by powers of the rotor speed.
//!
//! Coordinates (paper Eq. 11): `q = (q_v, q_w, q_φ)` with
//! `q_v = (v₀, ξ, lag shapes…)`, `q_w = (w₀, β, flap shapes…)`,
//! `q_φ = (φ₀, torsion shapes…)`. The five root degrees of freedom are five
//! entries of `q` (see [`Layout`]). The shapes per family are the paper's
//! cantilever modes or the enriched shapes of docs/theory.md §2 ([`Basis`]).

mod accuracy;
mod basis;
mod extras;
mod layout;
mod matrices;
mod offsets;
mod scales;
mod sections;
mod shapes;

pub use accuracy::Accuracy;
pub use basis::{Basis, ModeCounts, DEFAULT_REFERENCE_RPM, MAX_MODES_PER_FAMILY};
pub use extras::{PointMass, SectionExtras};
pub use layout::{BasisValues, Layout};
pub use matrices::BladeMatrices;
pub use scales::{DMatrices, BLADE_SCALES};
pub use sections::Sections;
pub use shapes::clamped_free_roots;

use std::f64::consts::PI;

use crate::error::{non_negative, positive, Error, Result};
use matrices::Quadrature;
use sections::is_constant;
use shapes::{FamilyInput, ShapeFamily, ShapeKind};

/// A blade outboard of its attachment point, with its generalized
/// coordinates: five rigid root modes plus shapes per family (paper Eqs. 8-9).
#[derive(Debug, Clone)]
pub struct Blade {
    radius: f64,
    attachment: f64,
    sections: Sections,
    point_masses: Vec<(f64, f64)>,
    extras: SectionExtras,
    masses: Vec<PointMass>,
    modes: ModeCounts,
    basis: Basis,
    /// Collective and coning (degrees) the enriched shapes were built at.
    shape_point: (f64, f64),
    lag: ShapeFamily,
    flap: ShapeFamily,
    torsion: ShapeFamily,
    quad: Quadrature,
    tip: BasisValues,
    /// The scales on the section columns (design parameters, `scales.rs`).
    scales: scales::Scales,
}

impl Blade {
    /// Builds a blade from its section table with the default [`Basis`].
    /// `radius` is the rotor radius `R` (m), `attachment` the attachment
    /// radius `e_a` (m, `0 ≤ e_a < R`), `point_masses` pairs `(s, kg)` of
    /// concentrated masses on the span.
    pub fn new(
        radius: f64,
        attachment: f64,
        sections: Sections,
        point_masses: Vec<(f64, f64)>,
        modes: ModeCounts,
    ) -> Result<Blade> {
        Blade::new_with_basis(radius, attachment, sections, point_masses, modes, Basis::default())
    }

    /// As [`Blade::new`] with the shapes of `basis`.
    pub fn new_with_basis(
        radius: f64,
        attachment: f64,
        sections: Sections,
        point_masses: Vec<(f64, f64)>,
        modes: ModeCounts,
        basis: Basis,
    ) -> Result<Blade> {
        let masses = point_masses.into_iter().map(|(s, m)| PointMass::at(s, m)).collect();
        Blade::from_parts(radius, attachment, sections, SectionExtras::none(), masses, modes, basis)
    }

    /// A blade with every section column ([`Sections`] and
    /// [`SectionExtras`]) and point masses with geometry ([`PointMass`]):
    /// every constructor comes here, and every input is checked here.
    pub fn from_parts(
        radius: f64,
        attachment: f64,
        sections: Sections,
        extras: SectionExtras,
        masses: Vec<PointMass>,
        modes: ModeCounts,
        basis: Basis,
    ) -> Result<Blade> {
        Blade::from_parts_at(radius, attachment, sections, extras, masses, modes, basis, (0.0, 0.0))
    }

    /// As [`Blade::from_parts`], an enriched basis's unset reference
    /// collective and coning taken as `operating` (degrees).
    #[allow(clippy::too_many_arguments)]
    fn from_parts_at(
        radius: f64,
        attachment: f64,
        sections: Sections,
        extras: SectionExtras,
        masses: Vec<PointMass>,
        modes: ModeCounts,
        basis: Basis,
        operating: (f64, f64),
    ) -> Result<Blade> {
        positive("radius", radius)?;
        crate::error::finite("collective_deg", operating.0)?;
        crate::error::finite("coning_deg", operating.1)?;
        non_negative("attachment", attachment)?;
        if attachment >= radius {
            return Err(Error::invalid("attachment", attachment, format!("less than radius = {radius}")));
        }
        let length = radius - attachment;
        modes.validate()?;
        basis.validate()?;
        let mut sections = sections;
        sections.validate(length)?;
        let last = sections.span.len() - 1;
        sections.span[0] = 0.0;
        sections.span[last] = length;
        let extras = extras.resolve(&sections)?;
        let masses = masses.iter().enumerate().map(|(i, p)| p.checked(i, length)).collect::<Result<Vec<_>>>()?;
        let point_masses: Vec<(f64, f64)> = masses.iter().map(|p| (p.s, p.mass)).collect();

        let uni_lag = is_constant(&sections.mass) && is_constant(&sections.ei_lag);
        let uni_flap = is_constant(&sections.mass) && is_constant(&sections.ei_flap);
        let uni_tor = is_constant(&sections.i_p()) && is_constant(&sections.gj);
        let mut nf_lag = shapes::n_functions(modes.lag, uni_lag, basis);
        let mut nf_flap = shapes::n_functions(modes.flap, uni_flap, basis);
        // A twisted blade's enriched bending shapes are coupled modes, on
        // the same functions in both families.
        // The reference pitch and coning of the enriched shapes (rad).
        let shape_point = match basis {
            Basis::Enriched { reference_collective_deg, reference_coning_deg, .. } => {
                (reference_collective_deg.unwrap_or(operating.0), reference_coning_deg.unwrap_or(operating.1))
            }
            Basis::Cantilever => (0.0, 0.0),
        };
        let (ref_theta, ref_beta) = (shape_point.0.to_radians(), shape_point.1.to_radians());
        let coupled = matches!(basis, Basis::Enriched { .. })
            && (ref_theta != 0.0 || sections.twist_deg.iter().any(|&t| t != 0.0));
        if coupled {
            nf_lag = nf_lag.max(nf_flap);
            nf_flap = nf_lag;
        }
        let nf_tor = shapes::n_functions(modes.torsion, uni_tor, basis);
        let nb = nf_lag.max(nf_flap);
        let roots = clamped_free_roots(nb);
        let kmax = roots[nb - 1].max((2 * nf_tor - 1) as f64 * PI / 2.0);
        let quad = Quadrature::new(&sections, &point_masses, length, kmax);

        let ip: Vec<f64> = quad.i_yy.iter().zip(&quad.i_zz).map(|(a, b)| a + b).collect();
        // Tension per Ω² at the reference coning (the enriched basis's
        // reference problem; as in the matrices, docs/theory.md §2).
        let (sb, cb) = ref_beta.sin_cos();
        let tension: Vec<f64> = (0..quad.s.len())
            .map(|i| {
                let pm: f64 =
                    point_masses.iter().filter(|p| p.0 > quad.s[i]).map(|p| p.1 * cb * (attachment + p.0 * cb)).sum();
                cb * (attachment * quad.tail_m0[i] + cb * quad.tail_m1[i]) + pm
            })
            .collect();
        let family = |kind, n, n_fun, rig: &[f64], softening| {
            let mu = if kind == ShapeKind::Torsion { &ip } else { &quad.mass };
            let inp = FamilyInput {
                kind,
                n,
                n_fun,
                len: length,
                roots: &roots,
                s: &quad.s,
                w: &quad.w,
                mu,
                rig,
                tension: &tension,
                point_masses: &point_masses,
                softening,
            };
            ShapeFamily::build(&inp, basis)
        };
        // Centrifugal softening per Ω² m: lag 1, flap sin²β_c.
        let mut lag = family(ShapeKind::Bending, modes.lag, nf_lag, &quad.ei_lag, 1.0)?;
        let mut flap = family(ShapeKind::Bending, modes.flap, nf_flap, &quad.ei_flap, sb * sb)?;
        if let (true, Basis::Enriched { reference_rpm, .. }) = (coupled, basis) {
            let nq = quad.s.len();
            let (mut ei_vv, mut ei_vw, mut ei_ww) = (vec![0.0; nq], vec![0.0; nq], vec![0.0; nq]);
            for i in 0..nq {
                let (st, ct) = (ref_theta + quad.twist[i]).sin_cos();
                let (l, f) = (quad.ei_lag[i], quad.ei_flap[i]);
                ei_vv[i] = l * ct * ct + f * st * st;
                ei_ww[i] = l * st * st + f * ct * ct;
                ei_vw[i] = (l - f) * st * ct;
            }
            let inp = shapes::CoupledInput {
                n_lag: modes.lag,
                n_flap: modes.flap,
                n_fun: nf_lag,
                len: length,
                roots: &roots,
                s: &quad.s,
                w: &quad.w,
                mass: &quad.mass,
                ei_vv: &ei_vv,
                ei_vw: &ei_vw,
                ei_ww: &ei_ww,
                tension: &tension,
                point_masses: &point_masses,
                reference_rpm,
                flap_softening: sb * sb,
            };
            shapes::couple(&inp, &mut lag, &mut flap)?;
        }
        let torsion = family(ShapeKind::Torsion, modes.torsion, nf_tor, &quad.gj, 0.0)?;

        let empty = BasisValues::empty();
        let mut blade = Blade {
            radius,
            attachment,
            sections,
            point_masses,
            extras,
            masses,
            modes,
            basis,
            shape_point,
            lag,
            flap,
            torsion,
            quad,
            tip: empty,
            scales: scales::Scales::default(),
        };
        blade.tip = blade.eval_basis(length);
        blade.quad.basis = blade.quad.s.iter().map(|&s| blade.eval_basis(s)).collect();
        blade.quad.root_basis = blade.eval_basis(0.0);
        if blade.has_geometry() {
            blade.quad.extras = Some(offsets::QuadExtras::new(&blade.sections, &blade.extras, &blade.quad.s));
        }
        Ok(blade)
    }

    /// A uniform blade (default basis).
    #[allow(clippy::too_many_arguments)]
    pub fn uniform(
        radius: f64,
        attachment: f64,
        mass: f64,
        i_yy: f64,
        i_zz: f64,
        ei_flap: f64,
        ei_lag: f64,
        gj: f64,
        point_masses: Vec<(f64, f64)>,
        modes: ModeCounts,
    ) -> Result<Blade> {
        let sections = Sections::uniform(radius - attachment, mass, i_yy, i_zz, ei_flap, ei_lag, gj);
        Blade::new(radius, attachment, sections, point_masses, modes)
    }

    /// A uniform blade whose rigidities follow from its first nonrotating
    /// cantilever frequencies (rad/s), as paper Table 2 gives them
    /// ([`Sections::from_frequencies`]; default basis).
    #[allow(clippy::too_many_arguments)]
    pub fn from_frequencies(
        radius: f64,
        attachment: f64,
        mass: f64,
        i_yy: f64,
        i_zz: f64,
        lag_rad_s: f64,
        flap_rad_s: f64,
        torsion_rad_s: f64,
        point_masses: Vec<(f64, f64)>,
        modes: ModeCounts,
    ) -> Result<Blade> {
        let sections =
            Sections::from_frequencies(radius - attachment, mass, i_yy, i_zz, lag_rad_s, flap_rad_s, torsion_rad_s)?;
        Blade::new(radius, attachment, sections, point_masses, modes)
    }

    /// The same blade with another number of shapes per family (same basis).
    pub fn with_modes(&self, modes: ModeCounts) -> Result<Blade> {
        self.rebuilt(modes, self.basis)
    }

    /// The same blade with the shapes of another basis (same counts).
    pub fn with_basis(&self, basis: Basis) -> Result<Blade> {
        self.rebuilt(self.modes, basis)
    }

    /// The same blade with an enriched basis's unset reference collective
    /// and coning taken as `collective_deg`, `coning_deg` (the rotor's
    /// operating point, docs/theory.md §2): itself when nothing changes.
    pub fn at_operating(&self, collective_deg: f64, coning_deg: f64) -> Result<Blade> {
        let point = (collective_deg, coning_deg);
        if !self.basis.follows_operating() || self.basis.at_operating(point.0, point.1) == self.reference_basis() {
            return Ok(self.clone());
        }
        self.rebuilt_at(self.modes, self.basis, point)
    }

    /// The basis with the reference point the shapes were built at filled
    /// in (for an enriched basis; the cantilever basis as it is).
    pub fn reference_basis(&self) -> Basis {
        self.basis.at_operating(self.shape_point.0, self.shape_point.1)
    }

    fn rebuilt(&self, modes: ModeCounts, basis: Basis) -> Result<Blade> {
        self.rebuilt_at(modes, basis, self.shape_point)
    }

    fn rebuilt_at(&self, modes: ModeCounts, basis: Basis, point: (f64, f64)) -> Result<Blade> {
        let mut b = self.rebuilt_from_tables(modes, basis, point)?;
        b.scales = self.scales.clone();
        Ok(b)
    }

    fn rebuilt_from_tables(&self, modes: ModeCounts, basis: Basis, point: (f64, f64)) -> Result<Blade> {
        Blade::from_parts_at(
            self.radius,
            self.attachment,
            self.sections.clone(),
            self.extras.clone(),
            self.masses.clone(),
            modes,
            basis,
            point,
        )
    }

    /// Rotor radius `R` (m).
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// Attachment radius `e_a` (m).
    pub fn attachment(&self) -> f64 {
        self.attachment
    }
    /// Elastic length `L = R − e_a` (m).
    pub fn length(&self) -> f64 {
        self.radius - self.attachment
    }
    /// The section table (stations relative to the attachment).
    pub fn sections(&self) -> &Sections {
        &self.sections
    }
    /// Concentrated masses `(s, kg)`.
    pub fn point_masses(&self) -> &[(f64, f64)] {
        &self.point_masses
    }
    /// Concentrated masses with their geometry (offsets, rotary inertias).
    pub fn masses(&self) -> &[PointMass] {
        &self.masses
    }
    /// The section columns beyond [`Sections`], one value per station
    /// (defaults filled in).
    pub fn extras(&self) -> &SectionExtras {
        &self.extras
    }
    /// Whether any section offset, inertia-axis twist or point-mass
    /// geometry is present (else the matrices are the model without them,
    /// docs/theory.md §2).
    pub fn has_geometry(&self) -> bool {
        self.extras.has_offsets()
            || self.extras.inertia_twisted(&self.sections)
            || self.masses.iter().any(PointMass::has_geometry)
    }
    /// Shapes per family.
    pub fn modes(&self) -> ModeCounts {
        self.modes
    }
    /// The basis the shapes are drawn from.
    pub fn basis(&self) -> Basis {
        self.basis
    }
    /// Coordinate layout.
    pub fn layout(&self) -> Layout {
        Layout::new(self.modes)
    }
    /// Total blade mass including point masses (kg).
    pub fn total_mass(&self) -> f64 {
        self.root_m0() + self.point_masses.iter().map(|p| p.1).sum::<f64>()
    }

    /// Uncoupled nonrotating cantilever frequencies (rad/s) of the blade
    /// without point masses, per family `(lag, flap, torsion)`, as many as
    /// the mode counts (whatever the basis).
    pub fn cantilever_frequencies(&self) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        (self.lag.cantilever.clone(), self.flap.cantilever.clone(), self.torsion.cantilever.clone())
    }

    /// Whether the bending shapes are coupled (each lag or flap coordinate
    /// moves both `v` and `w`): the enriched basis of a twisted blade.
    pub fn coupled_shapes(&self) -> bool {
        self.lag.is_coupled() || self.flap.is_coupled()
    }

    /// Highest nonrotating frequency the retained shapes resolve (rad/s):
    /// the highest retained cantilever frequency for the cantilever basis,
    /// the highest Ritz value of each family's shapes for the enriched one.
    pub fn highest_retained_frequency(&self) -> f64 {
        [&self.lag, &self.flap, &self.torsion].iter().flat_map(|f| f.retained.iter().copied()).fold(0.0, f64::max)
    }

    /// All basis functions (rigid root modes first) at span station `s` (m).
    pub fn basis_at(&self, s: f64) -> BasisValues {
        if s == self.length() {
            return self.tip.clone();
        }
        self.eval_basis(s)
    }

    fn eval_basis(&self, s: f64) -> BasisValues {
        let len = self.length();
        let bend = |modes: Vec<(f64, f64, f64)>| {
            let mut out = [vec![1.0, s], vec![0.0, 1.0], vec![0.0, 0.0]];
            for m in modes {
                out[0].push(m.0);
                out[1].push(m.1);
                out[2].push(m.2);
            }
            out
        };
        let mut phi = [vec![1.0], vec![0.0]];
        let mut phi2 = vec![0.0];
        for m in self.torsion.eval(len, s) {
            phi[0].push(m.0);
            phi[1].push(m.1);
            phi2.push(m.2);
        }
        // Cross content: zero for the rigid root modes and uncoupled shapes.
        let cross = |fam: &ShapeFamily, n: usize| {
            let mut out = [vec![0.0, 0.0], vec![0.0, 0.0], vec![0.0, 0.0]];
            for m in fam.eval_cross(len, s, n) {
                out[0].push(m.0);
                out[1].push(m.1);
                out[2].push(m.2);
            }
            out
        };
        BasisValues {
            v: bend(self.lag.eval(len, s)),
            w: bend(self.flap.eval(len, s)),
            phi,
            w_of_v: cross(&self.lag, self.modes.lag),
            v_of_w: cross(&self.flap, self.modes.flap),
            phi2,
        }
    }

    fn root_m0(&self) -> f64 {
        sections::tail_moments(&self.sections, &[0.0]).0[0]
    }
    fn root_m1(&self) -> f64 {
        sections::tail_moments(&self.sections, &[0.0]).1[0]
    }
}
