//! The modal matrices of paper Eq. 1 (docs/theory.md §2, "Energies"),
//! integrated on the blade's quadrature points and split by powers of `Ω`.

use faer::Mat;

use super::sections::{tail_moments, Sections};
use super::{BasisValues, Blade, Layout};
use crate::error::{finite, Result};
use crate::quadrature;

/// Quadrature points with the section properties and basis values there.
#[derive(Debug, Clone)]
pub(super) struct Quadrature {
    pub(super) s: Vec<f64>,
    pub(super) w: Vec<f64>,
    pub(super) mass: Vec<f64>,
    pub(super) i_yy: Vec<f64>,
    pub(super) i_zz: Vec<f64>,
    pub(super) ei_flap: Vec<f64>,
    pub(super) ei_lag: Vec<f64>,
    pub(super) gj: Vec<f64>,
    pub(super) twist: Vec<f64>,
    /// `∫_s^L m dσ` and `∫_s^L m σ dσ` at each point (distributed mass only).
    pub(super) tail_m0: Vec<f64>,
    pub(super) tail_m1: Vec<f64>,
    pub(super) basis: Vec<BasisValues>,
}

impl Quadrature {
    /// Composite 10-point Gauss-Legendre panels of at most 2 rad of the
    /// wavenumber `kmax / L`, breaking at every table station and point mass
    /// (fewer points on panels much shorter than that: dense tables,
    /// [`quadrature::composite_graded`]).
    pub(super) fn new(sections: &Sections, point_masses: &[(f64, f64)], length: f64, kmax: f64) -> Quadrature {
        let max_panel = length / (kmax / 2.0).ceil().max(4.0);
        let mut breaks = sections.span.clone();
        breaks.extend(point_masses.iter().map(|p| p.0).filter(|&s| s > 0.0 && s < length));
        breaks.sort_by(f64::total_cmp);
        breaks.dedup();
        let (qs, qw) = quadrature::composite_graded(&breaks, max_panel, 10);
        let col = |c: &[f64]| qs.iter().map(|&s| sections.interp(c, s)).collect::<Vec<f64>>();
        let (tail_m0, tail_m1) = tail_moments(sections, &qs);
        Quadrature {
            mass: col(&sections.mass),
            i_yy: col(&sections.i_yy),
            i_zz: col(&sections.i_zz),
            ei_flap: col(&sections.ei_flap),
            ei_lag: col(&sections.ei_lag),
            gj: col(&sections.gj),
            twist: col(&sections.twist_deg).into_iter().map(f64::to_radians).collect(),
            s: qs,
            w: qw,
            tail_m0,
            tail_m1,
            basis: Vec::new(),
        }
    }
}

impl Blade {
    /// First moments of the basis functions with the mass, point masses
    /// included: `(∫ m FV_j ds + Σ M_k FV_j(s_k), ∫ m FW_k ds + Σ M_k FW_k(s_k))`
    /// (kg·m per unit coordinate; lengths `nv` and `nw`). `q_vᵀ` times the
    /// first is the in-plane first moment `∫ m v ds` of a deflection
    /// (docs/theory.md, "Ground resonance").
    pub fn first_moments(&self) -> (Vec<f64>, Vec<f64>) {
        let lay = self.layout();
        let (mut fv, mut fw) = (vec![0.0; lay.nv], vec![0.0; lay.nw]);
        let q = &self.quad;
        let mut add = |m: f64, b: &BasisValues| {
            for (o, x) in fv.iter_mut().zip(&b.v[0]) {
                *o += m * x;
            }
            for (o, x) in fw.iter_mut().zip(&b.w[0]) {
                *o += m * x;
            }
        };
        for iq in 0..q.s.len() {
            add(q.w[iq] * q.mass[iq], &q.basis[iq]);
        }
        for &(s, mk) in &self.point_masses {
            add(mk, &self.basis_at(s));
        }
        (fv, fw)
    }

    /// [`Blade::first_moments`] as rows over all bending coordinates
    /// `(q_v, q_w)` (length `nv + nw` each): `∫ m v ds` and `∫ m w ds` of a
    /// deflection are the rows times `(q_v, q_w)`, also when the enriched
    /// shapes of a twisted blade move both `v` and `w`.
    pub fn first_moment_rows(&self) -> (Vec<f64>, Vec<f64>) {
        let lay = self.layout();
        let nb = lay.nv + lay.nw;
        let (mut fv, mut fw) = (vec![0.0; nb], vec![0.0; nb]);
        let q = &self.quad;
        let mut add = |m: f64, b: &BasisValues| {
            let (v, w) = bending_rows(b);
            for k in 0..nb {
                fv[k] += m * v[0][k];
                fw[k] += m * w[0][k];
            }
        };
        for iq in 0..q.s.len() {
            add(q.w[iq] * q.mass[iq], &q.basis[iq]);
        }
        for &(s, mk) in &self.point_masses {
            add(mk, &self.basis_at(s));
        }
        (fv, fw)
    }

    /// Modal matrices of paper Eq. 1 for a collective `theta0` (rad) and a
    /// coning angle `beta_c` (rad), split by powers of the rotor speed.
    pub fn matrices(&self, theta0: f64, beta_c: f64) -> Result<BladeMatrices> {
        finite("collective", theta0)?;
        finite("coning", beta_c)?;
        let lay = self.layout();
        let n = lay.n();
        let (nv, nw, np) = (lay.nv, lay.nw, lay.nphi);
        let (o_w, o_p) = (lay.w0(), lay.phi0());
        let coupled = self.coupled_shapes();
        let nb = nv + nw;
        let (sb, cb) = beta_c.sin_cos();
        let ea = self.attachment;
        let q = &self.quad;

        let mut a = Mat::<f64>::zeros(n, n);
        let mut g = Mat::<f64>::zeros(n, n);
        let mut ke = Mat::<f64>::zeros(n, n);
        let mut ko = Mat::<f64>::zeros(n, n);
        // Point masses: tension carried inboard of each.
        let point_tension =
            |s: f64| -> f64 { self.point_masses.iter().filter(|p| p.0 > s).map(|p| p.1 * cb * (ea + p.0 * cb)).sum() };
        for iq in 0..q.s.len() {
            let wq = q.w[iq];
            let m = q.mass[iq];
            let th = theta0 + q.twist[iq];
            let (st, ct) = th.sin_cos();
            let (eil, eif) = (q.ei_lag[iq], q.ei_flap[iq]);
            let ei_vv = eil * ct * ct + eif * st * st;
            let ei_ww = eil * st * st + eif * ct * ct;
            let ei_vw = (eil - eif) * st * ct;
            let tau = cb * (ea * q.tail_m0[iq] + cb * q.tail_m1[iq]) + point_tension(q.s[iq]);
            let ip = q.i_yy[iq] + q.i_zz[iq];
            let prop = (q.i_zz[iq] - q.i_yy[iq]) * (2.0 * th).cos() * cb * cb;
            let bv = &q.basis[iq];
            if coupled {
                // Every bending coordinate moves both v and w.
                let (v, w) = bending_rows(bv);
                for k in 0..nb {
                    for l in 0..nb {
                        a[(k, l)] += wq * m * (v[0][k] * v[0][l] + w[0][k] * w[0][l]);
                        ke[(k, l)] += wq
                            * (ei_vv * v[2][k] * v[2][l]
                                + ei_vw * (v[2][k] * w[2][l] + w[2][k] * v[2][l])
                                + ei_ww * w[2][k] * w[2][l]);
                        ko[(k, l)] += wq
                            * (tau * (v[1][k] * v[1][l] + w[1][k] * w[1][l])
                                - m * v[0][k] * v[0][l]
                                - sb * sb * m * w[0][k] * w[0][l]);
                        // Coriolis: G_kl = 2 sin β_c (P_lk − P_kl), P_kl = ∫ m V_k W_l.
                        g[(k, l)] += 2.0 * sb * wq * m * (v[0][l] * w[0][k] - v[0][k] * w[0][l]);
                    }
                }
                let (p, p1) = (&bv.phi[0], &bv.phi[1]);
                for i in 0..np {
                    for j in 0..np {
                        a[(o_p + i, o_p + j)] += wq * ip * p[i] * p[j];
                        ke[(o_p + i, o_p + j)] += wq * q.gj[iq] * p1[i] * p1[j];
                        ko[(o_p + i, o_p + j)] += wq * prop * p[i] * p[j];
                    }
                }
                continue;
            }
            let (v, v1, v2) = (&bv.v[0], &bv.v[1], &bv.v[2]);
            let (w, w1, w2) = (&bv.w[0], &bv.w[1], &bv.w[2]);
            let (p, p1) = (&bv.phi[0], &bv.phi[1]);
            for i in 0..nv {
                for j in 0..nv {
                    a[(i, j)] += wq * m * v[i] * v[j];
                    ke[(i, j)] += wq * ei_vv * v2[i] * v2[j];
                    ko[(i, j)] += wq * (tau * v1[i] * v1[j] - m * v[i] * v[j]);
                }
                for j in 0..nw {
                    let pij = wq * m * v[i] * w[j];
                    g[(i, o_w + j)] -= 2.0 * sb * pij;
                    g[(o_w + j, i)] += 2.0 * sb * pij;
                    let kvw = wq * ei_vw * v2[i] * w2[j];
                    ke[(i, o_w + j)] += kvw;
                    ke[(o_w + j, i)] += kvw;
                }
            }
            for i in 0..nw {
                for j in 0..nw {
                    a[(o_w + i, o_w + j)] += wq * m * w[i] * w[j];
                    ke[(o_w + i, o_w + j)] += wq * ei_ww * w2[i] * w2[j];
                    ko[(o_w + i, o_w + j)] += wq * (tau * w1[i] * w1[j] - sb * sb * m * w[i] * w[j]);
                }
            }
            for i in 0..np {
                for j in 0..np {
                    a[(o_p + i, o_p + j)] += wq * ip * p[i] * p[j];
                    ke[(o_p + i, o_p + j)] += wq * q.gj[iq] * p1[i] * p1[j];
                    ko[(o_p + i, o_p + j)] += wq * prop * p[i] * p[j];
                }
            }
        }
        for &(s, mk) in &self.point_masses {
            let bv = self.basis_at(s);
            if coupled {
                let (v, w) = bending_rows(&bv);
                for k in 0..nb {
                    for l in 0..nb {
                        a[(k, l)] += mk * (v[0][k] * v[0][l] + w[0][k] * w[0][l]);
                        ko[(k, l)] -= mk * (v[0][k] * v[0][l] + sb * sb * w[0][k] * w[0][l]);
                        g[(k, l)] += 2.0 * sb * mk * (v[0][l] * w[0][k] - v[0][k] * w[0][l]);
                    }
                }
                continue;
            }
            let (v, w) = (&bv.v[0], &bv.w[0]);
            for i in 0..nv {
                for j in 0..nv {
                    a[(i, j)] += mk * v[i] * v[j];
                    ko[(i, j)] -= mk * v[i] * v[j];
                }
                for j in 0..nw {
                    g[(i, o_w + j)] -= 2.0 * sb * mk * v[i] * w[j];
                    g[(o_w + j, i)] += 2.0 * sb * mk * v[i] * w[j];
                }
            }
            for i in 0..nw {
                for j in 0..nw {
                    a[(o_w + i, o_w + j)] += mk * w[i] * w[j];
                    ko[(o_w + i, o_w + j)] -= sb * sb * mk * w[i] * w[j];
                }
            }
        }
        // Root tension per Ω²: T(0)/Ω².
        let tension_root = cb * (ea * self.root_m0() + cb * self.root_m1()) + point_tension(-1.0);
        Ok(BladeMatrices { layout: lay, a, g, k_e: ke, k_omega: ko, tension_root, theta0, beta_c })
    }
}

/// `v`, `v'`, `v''` and `w`, `w'`, `w''` of every bending coordinate
/// `(q_v, q_w)` at one station, cross content included.
fn bending_rows(b: &BasisValues) -> ([Vec<f64>; 3], [Vec<f64>; 3]) {
    let join = |x: &Vec<f64>, y: &Vec<f64>| x.iter().chain(y).copied().collect::<Vec<f64>>();
    (
        [join(&b.v[0], &b.v_of_w[0]), join(&b.v[1], &b.v_of_w[1]), join(&b.v[2], &b.v_of_w[2])],
        [join(&b.w_of_v[0], &b.w[0]), join(&b.w_of_v[1], &b.w[1]), join(&b.w_of_v[2], &b.w[2])],
    )
}

/// Modal matrices of one blade at one `(θ₀, β_c)`, split by powers of `Ω`:
/// `A q̈ + Ω G q̇ + (K_e + Ω² K_Ω) q = 0`.
#[derive(Debug, Clone)]
pub struct BladeMatrices {
    /// Coordinate layout.
    pub layout: Layout,
    /// Mass matrix `A` (symmetric positive definite).
    pub a: Mat<f64>,
    /// Gyroscopic matrix per unit `Ω` (skew-symmetric; zero when unconed).
    pub g: Mat<f64>,
    /// Elastic stiffness `K_e` (bending, torsion; pitch couples flap and lag).
    pub k_e: Mat<f64>,
    /// Stiffness per `Ω²`: centrifugal stiffening, in-plane softening, propeller moment.
    pub k_omega: Mat<f64>,
    /// Root centrifugal tension per `Ω²`, `T(0)/Ω²` (kg·m).
    pub tension_root: f64,
    /// Collective pitch (rad) these matrices were built for.
    pub theta0: f64,
    /// Coning angle (rad) these matrices were built for.
    pub beta_c: f64,
}
