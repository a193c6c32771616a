//! Assembly at one rotor speed (paper Eqs. 1-7): the blade's Ω-split modal
//! matrices plus the retention's rows. Finite elements enter `B` and `C`
//! (the pseudo-forcing terms of Eqs. 5-7 moved to the left); infinite ones
//! become constraint rows `R q = 0` (Eq. 2 with `R₁ = 0`).

use faer::Mat;

use crate::blade::{BladeMatrices, Layout};
use crate::eigen;
use crate::error::{Error, Result};
use crate::retention::RootRows;

/// How the retention's constraints are treated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Lagrange multipliers, solved on the null space of the constraint
    /// rows (the fast path, equivalent to paper Eq. 3).
    #[default]
    Lagrange,
    /// Lagrange multipliers as the descriptor pencil of paper Eq. 3 over
    /// `(q̇, q, λ)`, solved by QZ.
    Descriptor,
    /// Pseudo-forcing (paper Eqs. 4-7): every element as a finite spring or
    /// damper; an infinite stiffness is an error.
    Pseudo,
}

impl Method {
    /// Parses `"lagrange"`, `"descriptor"` or `"pseudo"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "lagrange" => Ok(Method::Lagrange),
            "descriptor" => Ok(Method::Descriptor),
            "pseudo" => Ok(Method::Pseudo),
            _ => Err(Error::UnknownName {
                what: "method".into(),
                name: s.into(),
                expected: "lagrange, descriptor, pseudo".into(),
            }),
        }
    }
}

/// `A q̈ + B q̇ + C q = 0` with independent, orthonormal constraint rows.
#[derive(Debug, Clone)]
pub struct System {
    /// Mass matrix.
    pub a: Mat<f64>,
    /// Damping plus gyroscopic matrix.
    pub b: Mat<f64>,
    /// Stiffness matrix.
    pub c: Mat<f64>,
    /// Structural damping of the elastomers: the stiffness is `C + iD`
    /// (zero without loss factors).
    pub d: Mat<f64>,
    /// Independent constraint rows (`n_c × N`, orthonormal).
    pub r: Mat<f64>,
    /// Null space of `r` (`N × (N − n_c)`, orthonormal columns): the root
    /// DOFs' null space `null5` in the first columns, the identity on the
    /// other coordinates after it.
    pub z: Mat<f64>,
    /// Notes for the user (redundant constraints …).
    pub warnings: Vec<String>,
    null5: Mat<f64>,
    root: [usize; 5],
    others: Vec<usize>,
}

impl System {
    /// True when `B = 0` (no damping, no gyroscopic coupling).
    pub fn is_undamped(&self) -> bool {
        (0..self.b.nrows()).all(|i| (0..self.b.ncols()).all(|j| self.b[(i, j)] == 0.0))
    }

    /// True when some elastomer has a loss factor (`D ≠ 0`): the problem
    /// is complex (docs/theory.md §4).
    pub fn has_structural_damping(&self) -> bool {
        (0..self.d.nrows()).any(|i| (0..self.d.ncols()).any(|j| self.d[(i, j)] != 0.0))
    }

    /// The system reduced to the null space: `ZᵀAZ`, `ZᵀBZ`, `ZᵀCZ`, formed
    /// from `Z`'s structure (a 5-row block and an identity) in `O(N²)`.
    pub fn reduced(&self) -> (Mat<f64>, Mat<f64>, Mat<f64>) {
        (self.project(&self.a), self.project(&self.b), self.project(&self.c))
    }

    /// Orthonormal null space of the constraint rows on the five root DOFs
    /// (`5 × k`): the first `k` columns of [`System::z`] in the root rows.
    pub fn root_null_space(&self) -> &Mat<f64> {
        &self.null5
    }

    /// `Zᵀ M Z`.
    pub fn project(&self, m: &Mat<f64>) -> Mat<f64> {
        let k = self.null5.ncols();
        let no = self.others.len();
        let n5 = &self.null5;
        let (root, others) = (&self.root, &self.others);
        // M Z restricted to the root block columns: (M_{·R} N5).
        let mut mz = Mat::<f64>::zeros(m.nrows(), k);
        for c in 0..k {
            for r in 0..m.nrows() {
                mz[(r, c)] = (0..5).map(|i| m[(r, root[i])] * n5[(i, c)]).sum();
            }
        }
        Mat::from_fn(k + no, k + no, |i, j| match (i < k, j < k) {
            (true, true) => (0..5).map(|t| n5[(t, i)] * mz[(root[t], j)]).sum(),
            (true, false) => (0..5).map(|t| n5[(t, i)] * m[(root[t], others[j - k])]).sum(),
            (false, true) => mz[(others[i - k], j)],
            (false, false) => m[(others[i - k], others[j - k])],
        })
    }
}

/// Largest accepted ratio of a root DOF's uncoupled `C_ii/A_ii` (from the
/// retention's finite stiffness) to the blade's largest: frequencies 1e4
/// times the highest in the basis. Past it the lowest modes lose accuracy
/// that neither the residual (a backward error) nor [`crate::Modes::condition`]
/// shows (docs/theory.md, "Solver edge cases").
pub const STIFFNESS_SPREAD_LIMIT: f64 = 1e8;

/// Largest ratio of a retention coordinate's `ω² = K/M` (a flexbeam with
/// mass's fixed-interface modes) to the blade's largest `C_jj/A_jj` that a
/// solve keeps: frequencies 100 times the highest in the basis. Above it a
/// coordinate adds nothing the solve resolves (its statics are in the static
/// shapes; its dynamics move the lowest frequencies by `(ω/ω_η)²`, below 1e-8
/// of the paper's) and would cost the lowest modes their accuracy (round-off
/// `ε ω_η²` on the stiffness), so it is dropped with a warning
/// ([`RootRows::keep_resolved`]; docs/theory.md §3, "Flexbeam with mass").
pub const OWN_COORDINATE_LIMIT: f64 = 1e4;

/// The blade's largest `C_jj/A_jj` at `omega` over its own coordinates (the
/// root DOFs excluded): the scale of [`STIFFNESS_SPREAD_LIMIT`] and
/// [`OWN_COORDINATE_LIMIT`].
pub fn blade_top(bm: &BladeMatrices, omega: f64) -> f64 {
    let idx = bm.layout.root();
    (0..bm.a.nrows())
        .filter(|j| !idx.contains(j) && bm.a[(*j, *j)] > 0.0)
        .map(|j| (bm.k_e[(j, j)] + omega * omega * bm.k_omega[(j, j)]) / bm.a[(j, j)])
        .fold(0.0f64, f64::max)
}

/// [`stiffness_spread_warnings`] from the blade's largest `C_jj/A_jj`
/// (`top`) and the root DOFs' diagonal masses.
pub(crate) fn spread_warnings(top: f64, root_mass: [f64; 5], rows: &RootRows) -> Vec<String> {
    const DOF: [&str; 5] = ["v0", "xi", "w0", "beta", "phi0"];
    let mut out = Vec::new();
    for (i, name) in DOF.iter().enumerate() {
        let (k, m) = (rows.stiffness[i][i], root_mass[i]);
        if top > 0.0 && m > 0.0 && k / m > STIFFNESS_SPREAD_LIMIT * top {
            out.push(format!(
                "root stiffness on {name} is {:.1e} times the blade's stiffest mode (per unit inertia): the lowest modes lose accuracy; model the element as rigid (inf)",
                k / m / top
            ));
        }
    }
    out
}

/// Combines blade matrices and retention rows at rotor speed `omega` (rad/s).
pub fn assemble(bm: &BladeMatrices, rows: &RootRows, omega: f64, method: Method) -> Result<System> {
    rows.check()?;
    let top = blade_top(bm, omega);
    let mut kept;
    let mut dropped = 0;
    let rows = if rows.attached.is_empty() {
        rows
    } else {
        kept = rows.clone();
        dropped = kept.keep_resolved(top);
        &kept
    };
    let lay: Layout = bm.layout;
    let nb = lay.n();
    // A flexbeam with mass adds its own coordinates after the blade's
    // (docs/theory.md §3, "Flexbeam with mass").
    let n = nb + rows.attached_len();
    let idx = lay.root();
    let mut a = Mat::<f64>::from_fn(n, n, |i, j| if i < nb && j < nb { bm.a[(i, j)] } else { 0.0 });
    let mut b = Mat::<f64>::from_fn(n, n, |i, j| if i < nb && j < nb { omega * bm.g[(i, j)] } else { 0.0 });
    let mut c = Mat::<f64>::from_fn(n, n, |i, j| {
        if i < nb && j < nb {
            bm.k_e[(i, j)] + omega * omega * bm.k_omega[(i, j)]
        } else {
            0.0
        }
    });
    let mut d = Mat::<f64>::zeros(n, n);
    let hw = &rows.inertia;
    for i in 0..5 {
        for j in 0..5 {
            // Root hardware (docs/theory.md §3, "Root hardware mass").
            a[(idx[i], idx[j])] += hw.mass[i][j];
            b[(idx[i], idx[j])] += rows.damping[i][j] + omega * hw.gyroscopic[i][j];
            c[(idx[i], idx[j])] += rows.stiffness[i][j] + omega * omega * hw.centrifugal[i][j];
            d[(idx[i], idx[j])] += rows.structural[i][j];
        }
    }
    let mut offset = nb;
    for at in &rows.attached {
        let m = at.len();
        let map = |k: usize| if k < 5 { idx[k] } else { offset + k - 5 };
        for i in 0..5 + m {
            for j in 0..5 + m {
                a[(map(i), map(j))] += at.mass[(i, j)];
                b[(map(i), map(j))] += at.damping[(i, j)];
                c[(map(i), map(j))] += at.stiffness[(i, j)];
            }
        }
        offset += m;
    }
    let mut warnings = spread_warnings(top, idx.map(|i| a[(i, i)]), rows);
    if dropped > 0 {
        warnings.push(format!(
            "{dropped} fixed-interface modes of a flexbeam with mass dropped: more than {} times the blade's highest frequency",
            OWN_COORDINATE_LIMIT.sqrt()
        ));
    }
    if method == Method::Pseudo && !rows.constraints.is_empty() {
        let mut src = rows.constraint_sources.clone();
        src.dedup();
        return Err(Error::Unsupported(format!(
            "method=\"pseudo\" cannot represent infinite stiffness (in: {}); use method=\"lagrange\"",
            src.join(", ")
        )));
    }
    let g: Vec<Vec<f64>> = rows.constraints.iter().map(|r| r.to_vec()).collect();
    let (rank, rs, null5) = eigen::row_and_null_space(&g, 5)?;
    if rank < g.len() {
        warnings.push(format!(
            "{} constraint rows but only {} independent (redundant rows from: {}); reduced",
            g.len(),
            rank,
            rows.constraint_sources.join(", ")
        ));
    }
    let mut r = Mat::<f64>::zeros(rank, n);
    for k in 0..rank {
        for i in 0..5 {
            r[(k, idx[i])] = rs[(k, i)];
        }
    }
    // Null space: the root's null space in the root columns, identity elsewhere.
    let others: Vec<usize> = (0..n).filter(|i| !idx.contains(i)).collect();
    let m = null5.ncols() + others.len();
    let mut z = Mat::<f64>::zeros(n, m);
    for k in 0..null5.ncols() {
        for i in 0..5 {
            z[(idx[i], k)] = null5[(i, k)];
        }
    }
    for (k, &i) in others.iter().enumerate() {
        z[(i, null5.ncols() + k)] = 1.0;
    }
    Ok(System { a, b, c, d, r, z, warnings, null5, root: idx, others })
}
