//! Energy by part (docs/theory.md §5, "Energy by part"): for each mode, the
//! share of its strain energy in each retention element and in the blade
//! (elastic and centrifugal), and each damper's share of the energy it
//! dissipates per cycle, with the damping ratio the energy method predicts.

use std::sync::Arc;

use faer::{c64, Mat};

use crate::blade::BladeMatrices;
use crate::error::{Error, Result};
use crate::modes::Modes;
use crate::retention::{Retention, RootFrame, RootRows};

/// What a solve keeps so that [`Modes::energy_by_part`] can split the
/// energies afterwards: the retention, the root tension and the blade's
/// modal matrices (shared, not copied).
#[derive(Debug, Clone)]
pub(crate) struct EnergyContext {
    pub(crate) retention: std::sync::Arc<Retention>,
    /// The root tension per `Ω²` of the blade alone (kg·m).
    pub(crate) blade_tension: f64,
    pub(crate) omega: f64,
    pub(crate) collective: f64,
    pub(crate) frame: RootFrame,
    pub(crate) bm: Arc<BladeMatrices>,
}

/// The name of the blade's elastic column of [`EnergyByPart`].
pub const BLADE_ELASTIC: &str = "blade (elastic)";
/// The name of the blade's centrifugal column of [`EnergyByPart`].
pub const BLADE_CENTRIFUGAL: &str = "blade (centrifugal)";

/// Strain-energy and dissipation shares of each mode (rows: the
/// oscillatory modes of [`Modes`], in order) over the columns
/// [`EnergyByPart::columns`]: the retention's parts in its order, then
/// [`BLADE_ELASTIC`] (`K_e`: bending, torsion) and [`BLADE_CENTRIFUGAL`]
/// (`Ω² K_Ω`: tension stiffening, in-plane softening, propeller moment).
#[derive(Debug, Clone, PartialEq)]
pub struct EnergyByPart {
    /// Column names: part names in the retention's order, then the blade's two.
    pub columns: Vec<String>,
    /// Share of the mode's time-averaged strain energy in each column; each
    /// row sums to 1. Every share is `≥ 0` except the centrifugal one, which
    /// is negative where in-plane softening outweighs the stiffening.
    pub strain: Vec<Vec<f64>>,
    /// Share of the energy dissipated per cycle by viscous rates (`c`) in
    /// each column (the blade's are 0).
    pub viscous: Vec<Vec<f64>>,
    /// Share of the energy dissipated per cycle by loss factors (`η`).
    /// `viscous + structural` sums to 1 over a row, or is all 0 where the
    /// mode dissipates nothing (no damper, or none it moves: below
    /// [`DISSIPATION_FLOOR`]).
    pub structural: Vec<Vec<f64>>,
    /// The damping ratio the energy method predicts,
    /// `ζ_E = (|λ| Σ xᴴB_e x + Σ xᴴD_e x) / (2 xᴴCx)`.
    pub predicted_damping_ratio: Vec<f64>,
    /// Whether the retention has any damper (viscous rate or loss factor).
    pub has_dampers: bool,
}

impl EnergyByPart {
    /// Total dissipation share of each column (`viscous + structural`).
    pub fn dissipation(&self) -> Vec<Vec<f64>> {
        self.viscous.iter().zip(&self.structural).map(|(v, s)| v.iter().zip(s).map(|(a, b)| a + b).collect()).collect()
    }
}

/// Dissipation per cycle (over π) below this fraction of `xᴴCx` (an energy
/// method damping ratio below 5e-13) is round-off: no shares.
pub const DISSIPATION_FLOOR: f64 = 1e-12;

/// `Re(xᴴ M x)` for a real symmetric `M` over the coordinates `idx` of `x`.
fn form5(m: &[[f64; 5]; 5], x: &[c64; 5]) -> f64 {
    let mut s = 0.0;
    for i in 0..5 {
        for j in 0..5 {
            s += m[i][j] * (x[i].re * x[j].re + x[i].im * x[j].im);
        }
    }
    s
}

fn form(m: &Mat<f64>, x: &[c64]) -> f64 {
    let n = x.len();
    let mut s = 0.0;
    for i in 0..n {
        let mut r = c64::new(0.0, 0.0);
        for j in 0..n {
            r += x[j] * m[(i, j)];
        }
        s += x[i].re * r.re + x[i].im * r.im;
    }
    s
}

impl Modes {
    /// Energy by part (docs/theory.md §5): each oscillatory mode's strain
    /// energy split over the retention's parts and the blade, each damper's
    /// share of the dissipation, and the energy method's damping ratio.
    /// Constraint rows (infinite stiffnesses, hinges, clamps) store no
    /// energy: a mode satisfies `g q = 0` on them. The Coriolis coupling of
    /// a coned blade (`Ω G`, skew) neither stores nor dissipates energy.
    /// An error when the solve kept no eigenvectors.
    pub fn energy_by_part(&self) -> Result<EnergyByPart> {
        let ctx = self.energy_context.as_ref().filter(|_| self.vectors.ncols() == self.len()).ok_or_else(|| {
            Error::Unsupported("energy_by_part needs the eigenvectors: solve with vectors (Rotor::modes)".into())
        })?;
        let parts = ctx.retention.parts();
        let mut rows: Vec<RootRows> = ctx.retention.part_rows(ctx.blade_tension, ctx.omega, ctx.collective, &ctx.frame);
        // The own coordinates the solve kept (docs/theory.md §3).
        let top = crate::assembly::blade_top(&ctx.bm, ctx.omega);
        for r in &mut rows {
            r.keep_resolved(top);
        }
        let own: usize = rows.iter().map(RootRows::attached_len).sum();
        if self.attached_vectors.nrows() != own {
            return Err(Error::Unsupported(
                "energy_by_part needs the vectors of the retention's own coordinates (a flexbeam with mass)".into(),
            ));
        }
        let has_dampers = rows.iter().any(|r| r.has_damping() || r.has_structural_damping());
        let bm = &ctx.bm;
        let root = bm.layout.root();
        let n = bm.layout.n();
        let np = parts.len();
        let mut columns: Vec<String> = parts.iter().map(|p| p.name.clone()).collect();
        columns.push(BLADE_ELASTIC.into());
        columns.push(BLADE_CENTRIFUGAL.into());
        let mut out = EnergyByPart {
            columns,
            strain: vec![],
            viscous: vec![],
            structural: vec![],
            predicted_damping_ratio: vec![],
            has_dampers,
        };
        let w2 = self.omega * self.omega;
        for (k, lambda) in self.eigenvalues.iter().enumerate() {
            let x: Vec<c64> = (0..n).map(|i| self.vectors[(i, k)]).collect();
            let xr: [c64; 5] = std::array::from_fn(|t| x[root[t]]);
            // A flexbeam with mass also stores energy in its own coordinates
            // (after the blade's, in part order; docs/theory.md §3).
            let mut offset = 0;
            let mut u: Vec<f64> = rows
                .iter()
                .map(|r| {
                    let mut e = form5(&r.stiffness, &xr);
                    for at in &r.attached {
                        let m = at.len();
                        let own: Vec<c64> = (0..m).map(|i| self.attached_vectors[(offset + i, k)]).collect();
                        let kk = Mat::<f64>::from_fn(m, m, |i, j| at.stiffness[(5 + i, 5 + j)]);
                        e += form(&kk, &own);
                        offset += m;
                    }
                    e
                })
                .collect();
            u.push(form(&bm.k_e, &x));
            u.push(w2 * form(&bm.k_omega, &x));
            // Energy dissipated per cycle over π: |λ| xᴴBx (viscous), xᴴDx (loss).
            let wn = lambda.norm();
            let mut dv: Vec<f64> = rows.iter().map(|r| wn * form5(&r.damping, &xr)).collect();
            let mut ds: Vec<f64> = rows.iter().map(|r| form5(&r.structural, &xr)).collect();
            dv.extend([0.0, 0.0]);
            ds.extend([0.0, 0.0]);
            let total: f64 = u.iter().sum();
            let dissipated: f64 = dv.iter().chain(&ds).sum();
            out.predicted_damping_ratio.push(if total != 0.0 { dissipated / (2.0 * total) } else { 0.0 });
            let share =
                |v: Vec<f64>, t: f64| if t != 0.0 { v.iter().map(|x| x / t).collect() } else { vec![0.0; np + 2] };
            out.strain.push(share(u, total));
            // Round-off dissipation (a damper a mode does not move) has no shares.
            let d = if dissipated > DISSIPATION_FLOOR * total.abs() { dissipated } else { 0.0 };
            out.viscous.push(share(dv, d));
            out.structural.push(share(ds, d));
        }
        Ok(out)
    }
}
