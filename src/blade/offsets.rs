//! The modal matrices of a blade with section offsets, inertia axes
//! twisted from the structural ones, or point masses with geometry
//! (docs/theory.md §2, "Section offsets and point masses").
//!
//! Every energy is a quadratic form in rows over `q`: the value at one
//! station, for each coordinate, of a displacement of the section
//! kinematics. The reference (pitch) axis moves by `(v, w)`; the rigid root
//! pitch turns the section about it; the elastic torsion shapes twist it
//! about the shear centre (so they move the reference axis by
//! `(e_s sin θ, −e_s cos θ) φ`); the centre of mass, the tension centre and
//! a point mass's centre follow as points of the rigid section. Without
//! offsets the rows are the basis functions and the matrices those of
//! [`Blade::matrices`]' own path (tested to round-off).

use faer::Mat;

use super::extras::PointMass;
use super::matrices::{bending_rows, BladeMatrices};
use super::sections::{tail_moments, Sections};
use super::{BasisValues, Blade, SectionExtras};

/// The offsets and the inertia-axis pitch at the quadrature points.
#[derive(Debug, Clone)]
pub(super) struct QuadExtras {
    cg: Vec<f64>,
    tension: Vec<f64>,
    shear: Vec<f64>,
    /// Inertia-axis twist (rad).
    inertia_twist: Vec<f64>,
}

impl QuadExtras {
    pub(super) fn new(sections: &Sections, extras: &SectionExtras, s: &[f64]) -> QuadExtras {
        let col = |c: &[f64]| s.iter().map(|&x| sections.interp(c, x)).collect::<Vec<f64>>();
        QuadExtras {
            cg: col(&extras.cg_offset),
            tension: col(&extras.tension_offset),
            shear: col(&extras.shear_offset),
            inertia_twist: col(&extras.inertia_twist_deg).into_iter().map(f64::to_radians).collect(),
        }
    }
}

/// Rows over all `N` coordinates at one station: the reference axis's
/// `v, v', v''`, `w, w', w''`, the twist `φ, φ', φ''`, and the section's
/// rotation slopes (the shear centre's) `v_s'`, `w_s'`.
struct Rows {
    v: [Vec<f64>; 3],
    w: [Vec<f64>; 3],
    phi: [Vec<f64>; 3],
    vs1: Vec<f64>,
    ws1: Vec<f64>,
    /// The elastic twist `φ_el = φ − φ₀` (about the shear centre).
    elastic: Vec<f64>,
}

impl Rows {
    /// At a station of pitch `(sin θ, cos θ)` and shear-centre offset `es`.
    fn new(blade: &Blade, b: &BasisValues, (sn, c): (f64, f64), es: f64) -> Rows {
        let lay = blade.layout();
        let (n, o_p) = (lay.n(), lay.phi0());
        let (v, w) = bending_rows(b);
        let pad = |x: &Vec<f64>| {
            let mut r = x.clone();
            r.resize(n, 0.0);
            r
        };
        let tor = |x: &[f64]| {
            let mut r = vec![0.0; n];
            r[o_p..].copy_from_slice(x);
            r
        };
        let mut v = [pad(&v[0]), pad(&v[1]), pad(&v[2])];
        let mut w = [pad(&w[0]), pad(&w[1]), pad(&w[2])];
        let phi = [tor(&b.phi[0]), tor(&b.phi[1]), tor(&b.phi2)];
        // Elastic twist about the shear centre moves the reference axis
        // (the rigid pitch, coordinate `o_p`, turns about it).
        if es != 0.0 {
            for d in 0..3 {
                for k in o_p + 1..n {
                    v[d][k] += es * sn * phi[d][k];
                    w[d][k] -= es * c * phi[d][k];
                }
            }
        }
        let vs1 = comb(&[(1.0, &v[1]), (-es * sn, &phi[1])]);
        let ws1 = comb(&[(1.0, &w[1]), (es * c, &phi[1])]);
        let mut elastic = phi[0].clone();
        elastic[o_p] = 0.0;
        Rows { v, w, phi, vs1, ws1, elastic }
    }
}

/// `Σ_i c_i x_i` of rows.
fn comb(terms: &[(f64, &[f64])]) -> Vec<f64> {
    let mut out = vec![0.0; terms[0].1.len()];
    for &(c, x) in terms {
        if c != 0.0 {
            for (o, v) in out.iter_mut().zip(x) {
                *o += c * v;
            }
        }
    }
    out
}

/// `m += c (a bᵀ + b aᵀ)`.
fn sym2(m: &mut Mat<f64>, c: f64, a: &[f64], b: &[f64]) {
    if c == 0.0 {
        return;
    }
    for j in 0..a.len() {
        let (aj, bj) = (c * a[j], c * b[j]);
        if aj == 0.0 && bj == 0.0 {
            continue;
        }
        let col = m.col_as_slice_mut(j);
        for i in 0..a.len() {
            col[i] += a[i] * bj + b[i] * aj;
        }
    }
}

/// `m += c a aᵀ`.
fn outer(m: &mut Mat<f64>, c: f64, a: &[f64]) {
    if c == 0.0 {
        return;
    }
    for j in 0..a.len() {
        let aj = c * a[j];
        if aj == 0.0 {
            continue;
        }
        let col = m.col_as_slice_mut(j);
        for i in 0..a.len() {
            col[i] += a[i] * aj;
        }
    }
}

/// A gyroscopic term `Ω c (a·ḃ − b·ȧ)` of the kinetic energy:
/// `G_jk += 2c(b_j a_k − a_j b_k)`.
fn gyro(g: &mut Mat<f64>, c: f64, a: &[f64], b: &[f64]) {
    if c == 0.0 {
        return;
    }
    for k in 0..a.len() {
        let (ak, bk) = (2.0 * c * a[k], 2.0 * c * b[k]);
        let col = g.col_as_slice_mut(k);
        for j in 0..a.len() {
            col[j] += b[j] * ak - a[j] * bk;
        }
    }
}

/// The operating state the terms depend on.
#[derive(Clone, Copy)]
struct State {
    theta0: f64,
    /// `(sin β_c, cos β_c)`.
    sb: f64,
    cb: f64,
}

/// The matrices being built.
struct Parts {
    a: Mat<f64>,
    g: Mat<f64>,
    k_e: Mat<f64>,
    k_omega: Mat<f64>,
}

impl Blade {
    fn twist_at(&self, s: f64) -> f64 {
        self.sections.interp(&self.sections.twist_deg, s).to_radians()
    }

    fn column_at(&self, col: &[f64], s: f64) -> f64 {
        self.sections.interp(col, s)
    }

    /// The root row `b₀ = ξ cos θ(0) + β sin θ(0)`: the chordwise slope of
    /// the root section, which moves its tension centre axially.
    fn root_chord_slope(&self, st: State) -> Vec<f64> {
        let lay = self.layout();
        let mut b0 = vec![0.0; lay.n()];
        let (sn, c) = (st.theta0 + self.twist_at(0.0)).sin_cos();
        let [_, xi, _, beta, _] = lay.root();
        b0[xi] = c;
        b0[beta] = sn;
        b0
    }

    /// A point mass's radius in the plane of rotation
    /// `R₀ = e_a + (s + a) cos β_c − d_z sin β_c` and its centre's offset
    /// `(d_y, d_z)` in blade axes (chordwise and normal turned by the pitch).
    fn mass_radius(&self, p: &PointMass, st: State) -> (f64, f64, f64) {
        let (sn, c) = (st.theta0 + self.twist_at(p.s)).sin_cos();
        let dy = p.chordwise * c - p.normal * sn;
        let dz = p.chordwise * sn + p.normal * c;
        (self.attachment + (p.s + p.axial) * st.cb - dz * st.sb, dy, dz)
    }

    /// Every term of paper Eq. 1 on the section kinematics
    /// (docs/theory.md §2, "Section offsets and point masses").
    pub(super) fn general_matrices(&self, theta0: f64, beta_c: f64) -> BladeMatrices {
        let lay = self.layout();
        let n = lay.n();
        let (sb, cb) = beta_c.sin_cos();
        let st = State { theta0, sb, cb };
        let ea = self.attachment;
        let q = &self.quad;
        let x = q.extras.as_ref().expect("a blade with geometry has its offsets at the points");
        let mut out =
            Parts { a: Mat::zeros(n, n), g: Mat::zeros(n, n), k_e: Mat::zeros(n, n), k_omega: Mat::zeros(n, n) };
        // Tension per Ω² carried inboard of each point mass.
        let pull: Vec<(f64, f64)> =
            self.masses.iter().map(|p| (p.s, p.mass * cb * self.mass_radius(p, st).0)).collect();
        let point_tension = |s: f64| -> f64 { pull.iter().filter(|p| p.0 > s).map(|p| p.1).sum() };
        let b0 = self.root_chord_slope(st);
        let e_t0 = self.extras.tension_offset[0];
        for iq in 0..q.s.len() {
            let (wq, m) = (q.w[iq], q.mass[iq]);
            let (eg, et, es) = (x.cg[iq], x.tension[iq], x.shear[iq]);
            let (sn, c) = (theta0 + q.twist[iq]).sin_cos();
            let r = Rows::new(self, &q.basis[iq], (sn, c), es);
            let (v, v1, v2) = (&r.v[0], &r.v[1], &r.v[2]);
            let (w, w1, w2) = (&r.w[0], &r.w[1], &r.w[2]);
            let (p, p1, p2) = (&r.phi[0], &r.phi[1], &r.phi[2]);
            let tau = cb * (ea * q.tail_m0[iq] + cb * q.tail_m1[iq]) + point_tension(q.s[iq]);
            let rad = ea + q.s[iq] * cb;
            // The c.g. and the tension fibre.
            let yg = comb(&[(1.0, v), (-eg * sn, p)]);
            let zg = comb(&[(1.0, w), (eg * c, p)]);
            let vt1 = comb(&[(1.0, v1), (-et * sn, p1)]);
            let wt1 = comb(&[(1.0, w1), (et * c, p1)]);
            // Kinetic energy: the c.g.'s translation, the rotation about it.
            let ip = q.i_yy[iq] + q.i_zz[iq];
            outer(&mut out.a, wq * m, &yg);
            outer(&mut out.a, wq * m, &zg);
            outer(&mut out.a, wq * (ip - m * eg * eg), p);
            // Bending on the shear centre's curvature, torsion.
            let (eil, eif) = (q.ei_lag[iq], q.ei_flap[iq]);
            let kv = comb(&[(1.0, v2), (-es * sn, p2)]);
            let kw = comb(&[(1.0, w2), (es * c, p2)]);
            outer(&mut out.k_e, wq * (eil * c * c + eif * sn * sn), &kv);
            outer(&mut out.k_e, wq * (eil * sn * sn + eif * c * c), &kw);
            sym2(&mut out.k_e, wq * (eil - eif) * sn * c, &kv, &kw);
            outer(&mut out.k_e, wq * q.gj[iq], p1);
            // Tension on the tension fibre's slopes.
            outer(&mut out.k_omega, wq * tau, &vt1);
            outer(&mut out.k_omega, wq * tau, &wt1);
            // Centrifugal softening of the c.g. in the plane of rotation
            // (its e_g² φ² part belongs to the propeller moment below).
            outer(&mut out.k_omega, -wq * m, &yg);
            outer(&mut out.k_omega, -wq * m * sb * sb, &zg);
            outer(&mut out.k_omega, wq * m * eg * eg * (sn * sn + sb * sb * c * c), p);
            // The twist about the shear centre moves the reference axis by
            // ½φ_el² e_s (cos θ, sin θ) at second order.
            let t2 = eg * c * c - rad * sb * sn + eg * sb * sb * sn * sn;
            outer(&mut out.k_omega, -wq * m * es * t2, &r.elastic);
            // Propeller moment, on the inertia axes.
            let th_i = theta0 + x.inertia_twist[iq];
            outer(&mut out.k_omega, wq * (q.i_zz[iq] - q.i_yy[iq]) * (2.0 * th_i).cos() * cb * cb, p);
            if eg != 0.0 || et != 0.0 || e_t0 != 0.0 {
                // The section's rotation moves the c.g. radially by X₁
                // (first order) and φ (e_g − e_T) n_s (second order).
                let ns = comb(&[(c, &r.ws1), (-sn, &r.vs1)]);
                let b = comb(&[(c, &r.vs1), (sn, &r.ws1)]);
                let x1 = comb(&[(et - eg, &b), (-e_t0, &b0)]);
                sym2(&mut out.k_omega, wq * m * cb * rad * (eg - et), p, &ns);
                sym2(&mut out.k_omega, wq * m * sb * cb, &zg, &x1);
                outer(&mut out.k_omega, -wq * m * rad * sb * eg * sn, p);
                gyro(&mut out.g, wq * m * cb, &x1, &yg);
            }
            // Coriolis, Ω k·(r × ṙ) of the c.g.
            gyro(&mut out.g, wq * m * sb, &yg, &zg);
        }
        let tension_root = cb
            * (ea * tail_moments(&self.sections, &[0.0]).0[0] + cb * tail_moments(&self.sections, &[0.0]).1[0])
            + point_tension(-1.0);
        if e_t0 != 0.0 {
            // The root tension acts on the root section's tension centre.
            let (sn, c) = (theta0 + self.twist_at(0.0)).sin_cos();
            let r = Rows::new(self, &q.root_basis, (sn, c), self.extras.shear_offset[0]);
            let ns = comb(&[(c, &r.ws1), (-sn, &r.vs1)]);
            sym2(&mut out.k_omega, tension_root * e_t0, &r.phi[0], &ns);
        }
        for p in &self.masses {
            self.add_point_mass(p, st, &b0, &mut out);
        }
        BladeMatrices {
            layout: lay,
            a: out.a,
            g: out.g,
            k_e: out.k_e,
            k_omega: out.k_omega,
            tension_root,
            theta0,
            beta_c,
        }
    }

    /// One point mass as a rigid body carried by the section at its station.
    fn add_point_mass(&self, p: &PointMass, st: State, b0: &[f64], out: &mut Parts) {
        let State { theta0, sb, cb } = st;
        let (sn, c) = (theta0 + self.twist_at(p.s)).sin_cos();
        let es = self.column_at(&self.extras.shear_offset, p.s);
        let r = Rows::new(self, &self.basis_at(p.s), (sn, c), es);
        let (v, w, ph) = (&r.v[0], &r.w[0], &r.phi[0]);
        let (vs1, ws1) = (&r.vs1, &r.ws1);
        let (r0, dy, dz) = self.mass_radius(p, st);
        let (mk, a) = (p.mass, p.axial);
        let et = self.column_at(&self.extras.tension_offset, p.s);
        let e_t0 = self.extras.tension_offset[0];
        // First-order motion of its centre: the reference point's, and the
        // section's rotation θ = (φ, −w_s', v_s') about it.
        let y = comb(&[(1.0, v), (a, vs1), (-dz, ph)]);
        let z = comb(&[(1.0, w), (a, ws1), (dy, ph)]);
        let x1 = comb(&[(et * c - dy, vs1), (et * sn - dz, ws1), (-e_t0, b0)]);
        outer(&mut out.a, mk, &y);
        outer(&mut out.a, mk, &z);
        outer(&mut out.a, mk, &x1);
        gyro(&mut out.g, mk * sb, &y, &z);
        gyro(&mut out.g, mk * cb, &x1, &y);
        // Centrifugal: −½Ω²M|P R_c r₁|² and the second-order motion
        // X₂ = e_T φ n_s + φ(d_z v_s' − d_y w_s') − ½a(v_s'² + w_s'²),
        // Y₂ = −½ d_y φ², Z₂ = −½ d_z φ² (the tension's part is in T(s)).
        outer(&mut out.k_omega, -mk, &comb(&[(cb, &x1), (-sb, &z)]));
        outer(&mut out.k_omega, -mk, &y);
        let ns = comb(&[(c, ws1), (-sn, vs1)]);
        let lever = comb(&[(dz, vs1), (-dy, ws1)]);
        sym2(&mut out.k_omega, -mk * r0 * cb * et, ph, &ns);
        sym2(&mut out.k_omega, -mk * r0 * cb, ph, &lever);
        outer(&mut out.k_omega, mk * r0 * cb * a, vs1);
        outer(&mut out.k_omega, mk * r0 * cb * a, ws1);
        outer(&mut out.k_omega, mk * (dy * dy - r0 * sb * dz), ph);
        outer(&mut out.k_omega, -mk * es * (dy * c - r0 * sb * sn), &r.elastic);
        if p.inertia.iter().any(|&j| j != 0.0) {
            let th = [ph.clone(), ws1.iter().map(|x| -x).collect(), vs1.clone()];
            add_rotary(p.inertia, (sn, c), (sb, cb), &th, out);
        }
    }

    /// First-moment rows over all `N` coordinates at collective `theta0`
    /// and coning `beta_c` (rad): lead `∫ u_t dm` and radial `∫ u_r dm` of
    /// the blade's mass, `u_t` the lead displacement of each mass point
    /// and `u_r = cos β_c X₁ − sin β_c z` its radial one in the plane of
    /// rotation (docs/theory.md §7): with section offsets the c.g. moves
    /// with torsion and radially with the chordwise slope; point masses
    /// with their offsets. Without geometry the rows of
    /// [`Blade::first_moment_rows`] (zero over torsion), the second times
    /// `−sin β_c`.
    pub fn first_moment_rows_at(&self, theta0: f64, beta_c: f64) -> (Vec<f64>, Vec<f64>) {
        let n = self.layout().n();
        if !self.has_geometry() {
            let (mut fv, mut fw) = self.first_moment_rows();
            fv.resize(n, 0.0);
            fw.resize(n, 0.0);
            return (fv, fw.into_iter().map(|x| -beta_c.sin() * x).collect());
        }
        let (sb, cb) = beta_c.sin_cos();
        let st = State { theta0, sb, cb };
        let (mut lead, mut up, mut radial) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
        let q = &self.quad;
        let x = q.extras.as_ref().expect("a blade with geometry has its offsets at the points");
        let b0 = self.root_chord_slope(st);
        let e_t0 = self.extras.tension_offset[0];
        let add = |o: &mut [f64], k: f64, r: &[f64]| o.iter_mut().zip(r).for_each(|(a, b)| *a += k * b);
        for iq in 0..q.s.len() {
            let (eg, et, es) = (x.cg[iq], x.tension[iq], x.shear[iq]);
            let (sn, c) = (theta0 + q.twist[iq]).sin_cos();
            let r = Rows::new(self, &q.basis[iq], (sn, c), es);
            let dm = q.w[iq] * q.mass[iq];
            add(&mut lead, dm, &comb(&[(1.0, &r.v[0]), (-eg * sn, &r.phi[0])]));
            add(&mut up, dm, &comb(&[(1.0, &r.w[0]), (eg * c, &r.phi[0])]));
            let b = comb(&[(c, &r.vs1), (sn, &r.ws1)]);
            add(&mut radial, cb * dm, &comb(&[(et - eg, &b), (-e_t0, &b0)]));
        }
        for p in &self.masses {
            let (sn, c) = (theta0 + self.twist_at(p.s)).sin_cos();
            let es = self.column_at(&self.extras.shear_offset, p.s);
            let r = Rows::new(self, &self.basis_at(p.s), (sn, c), es);
            let (_, dy, dz) = self.mass_radius(p, st);
            let et = self.column_at(&self.extras.tension_offset, p.s);
            add(&mut lead, p.mass, &comb(&[(1.0, &r.v[0]), (p.axial, &r.vs1), (-dz, &r.phi[0])]));
            add(&mut up, p.mass, &comb(&[(1.0, &r.w[0]), (p.axial, &r.ws1), (dy, &r.phi[0])]));
            add(&mut radial, cb * p.mass, &comb(&[(et * c - dy, &r.vs1), (et * sn - dz, &r.ws1), (-e_t0, &b0)]));
        }
        add(&mut radial, -sb, &up);
        (lead, radial)
    }
}

type M3 = [[f64; 3]; 3];

fn mul3(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}

fn cross3(k: [f64; 3]) -> M3 {
    [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]]
}

/// A rigid body's rotary inertia `J` (principal in the section axes pitched
/// by `(sin θ, cos θ)`) under the rotation rows `th` (3 × N): kinetic
/// `½θ̇ᵀJθ̇`, gyroscopic `Θᵀ(J[k]× + [k]×J − [Jk]×)Θ` and centrifugal
/// `−Θᵀ([k]×ᵀJ[k]× + sym(k aᵀ) − (k·a)I)Θ` (`a = Jk`) terms, as for root
/// hardware (docs/theory.md §3, "Root hardware mass").
fn add_rotary(j: [f64; 3], (sn, c): (f64, f64), (sb, cb): (f64, f64), th: &[Vec<f64>; 3], out: &mut Parts) {
    let rot: M3 = [[1.0, 0.0, 0.0], [0.0, c, -sn], [0.0, sn, c]];
    let d: M3 = [[j[0], 0.0, 0.0], [0.0, j[1], 0.0], [0.0, 0.0, j[2]]];
    let rt: M3 = std::array::from_fn(|i| std::array::from_fn(|k| rot[k][i]));
    let jb = mul3(&rot, &mul3(&d, &rt));
    let k = [sb, 0.0, cb];
    let kx = cross3(k);
    let a: [f64; 3] = std::array::from_fn(|i| (0..3).map(|l| jb[i][l] * k[l]).sum());
    let (jk, kj, ax) = (mul3(&jb, &kx), mul3(&kx, &jb), cross3(a));
    let gy: M3 = std::array::from_fn(|r| std::array::from_fn(|s| jk[r][s] + kj[r][s] - ax[r][s]));
    let kxt: M3 = std::array::from_fn(|r| std::array::from_fn(|s| kx[s][r]));
    let kjk = mul3(&kxt, &mul3(&jb, &kx));
    let ka: f64 = (0..3).map(|i| k[i] * a[i]).sum();
    let cf: M3 = std::array::from_fn(|r| {
        std::array::from_fn(|s| kjk[r][s] + 0.5 * (k[r] * a[s] + a[r] * k[s]) - if r == s { ka } else { 0.0 })
    });
    let n = th[0].len();
    for r in 0..3 {
        for s in 0..3 {
            for col in 0..n {
                let ts = th[s][col];
                if ts == 0.0 {
                    continue;
                }
                for row in 0..n {
                    let tr = th[r][row];
                    out.a[(row, col)] += tr * jb[r][s] * ts;
                    out.g[(row, col)] += tr * gy[r][s] * ts;
                    out.k_omega[(row, col)] -= tr * cf[r][s] * ts;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Basis, ModeCounts, PointMass, SectionExtras, Sections};
    use super::*;

    fn tapered(twist: f64) -> (Sections, f64, f64) {
        let span: Vec<f64> = (0..6).map(|i| i as f64).collect();
        let f = |a: f64, b: f64| span.iter().map(|s| a + b * s).collect::<Vec<f64>>();
        let sec = Sections {
            mass: f(12.0, -1.0),
            i_yy: f(0.01, -0.001),
            i_zz: f(0.3, -0.02),
            ei_flap: f(3e5, -2e4),
            ei_lag: f(4e6, -3e5),
            gj: f(9e4, -6e3),
            twist_deg: f(twist, -twist / 5.0),
            span,
        };
        (sec, 6.0, 1.0)
    }

    #[test]
    fn general_path_without_offsets_is_the_plain_path() {
        // A zero-offset blade forced through the general path (an inertia
        // twist equal to the structural one still counts as none, so a
        // weightless-offset flag: a point mass with zero geometry and the
        // general path called directly) gives the plain path's matrices.
        for (twist, basis) in [(0.0, Basis::Cantilever), (-8.0, Basis::Cantilever), (-8.0, Basis::enriched())] {
            let (sec, r, e) = tapered(twist);
            let pm = vec![PointMass::at(2.5, 3.0), PointMass::at(5.0, 1.5)];
            let mut blade =
                Blade::from_parts(r, e, sec, SectionExtras::none(), pm, ModeCounts::new(4, 5, 3), basis).unwrap();
            blade.quad.extras = Some(QuadExtras::new(&blade.sections, &blade.extras, &blade.quad.s));
            for (th, bc) in [(0.0, 0.0), (0.15, 0.08)] {
                let plain = blade.matrices(th, bc).unwrap();
                let general = blade.general_matrices(th, bc);
                for (name, x, y) in [
                    ("A", &plain.a, &general.a),
                    ("G", &plain.g, &general.g),
                    ("K_e", &plain.k_e, &general.k_e),
                    ("K_omega", &plain.k_omega, &general.k_omega),
                ] {
                    let scale = (0..x.nrows())
                        .flat_map(|i| (0..x.ncols()).map(move |j| (i, j)))
                        .map(|(i, j)| x[(i, j)].abs())
                        .fold(1e-300, f64::max);
                    for i in 0..x.nrows() {
                        for j in 0..x.ncols() {
                            let d = (x[(i, j)] - y[(i, j)]).abs();
                            assert!(
                                d <= 1e-12 * scale,
                                "{name}[{i},{j}] twist {twist}: {} vs {}",
                                x[(i, j)],
                                y[(i, j)]
                            );
                        }
                    }
                }
                assert!((plain.tension_root - general.tension_root).abs() <= 1e-12 * plain.tension_root);
            }
        }
    }
}
