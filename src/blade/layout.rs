//! Where each coordinate sits in `q` ([`Layout`]) and the basis functions' values at one station
//! ([`BasisValues`]).

use super::ModeCounts;

/// Position of each family and of the five root DOFs in `q`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// Entries of `q_v` (2 rigid + lag shapes).
    pub nv: usize,
    /// Entries of `q_w` (2 rigid + flap shapes).
    pub nw: usize,
    /// Entries of `q_φ` (1 rigid + torsion shapes).
    pub nphi: usize,
}

impl Layout {
    /// Layout for the given mode counts.
    pub fn new(m: ModeCounts) -> Self {
        Layout { nv: m.lag + 2, nw: m.flap + 2, nphi: m.torsion + 1 }
    }
    /// Total number of generalized coordinates `N`.
    pub fn n(&self) -> usize {
        self.nv + self.nw + self.nphi
    }
    /// Index in `q` of the root DOFs `(v₀, ξ, w₀, β, φ₀)`.
    pub fn root(&self) -> [usize; 5] {
        [0, 1, self.nv, self.nv + 1, self.nv + self.nw]
    }
    /// Start of the flap block.
    pub fn w0(&self) -> usize {
        self.nv
    }
    /// Start of the torsion block.
    pub fn phi0(&self) -> usize {
        self.nv + self.nw
    }
}

/// Basis function values at one span station, for every coordinate of `q`:
/// the rigid root modes followed by the shapes of each family.
#[derive(Debug, Clone, PartialEq)]
pub struct BasisValues {
    /// `FV_j, FV_j', FV_j''` (length `nv` each).
    pub v: [Vec<f64>; 3],
    /// `FW_k, FW_k', FW_k''` (length `nw` each).
    pub w: [Vec<f64>; 3],
    /// `Fφ_l, Fφ_l'` (length `nphi` each).
    pub phi: [Vec<f64>; 2],
    /// The flap content `w, w', w''` of the lag coordinates (length `nv`
    /// each): zero but for the coupled enriched shapes of a twisted blade
    /// (docs/theory.md §2, "The enriched basis").
    pub w_of_v: [Vec<f64>; 3],
    /// The lag content `v, v', v''` of the flap coordinates (length `nw`).
    pub v_of_w: [Vec<f64>; 3],
    /// `Fφ_l''` (length `nphi`): the shear-centre offset's bending term
    /// (docs/theory.md §2, "Section offsets and point masses").
    pub phi2: Vec<f64>,
}

impl BasisValues {
    /// No coordinates (a placeholder before the basis is built).
    pub(crate) fn empty() -> Self {
        BasisValues {
            v: Default::default(),
            w: Default::default(),
            phi: Default::default(),
            w_of_v: Default::default(),
            v_of_w: Default::default(),
            phi2: Vec::new(),
        }
    }
}
