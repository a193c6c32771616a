//! Where every point of the blade is (docs/theory.md §9, "Kinematics"):
//! the root body's rotations exact (flap `β` about the preconed `y`, then
//! lag `ξ` about the flapped normal), the root translations, and the
//! elastic deflection relative to the rotated root to second order
//! (foreshortening `u = −½∫(v'² + w'²)`). One [`Station`] per quadrature
//! point (or point mass), with the basis rows the loads need.

use crate::aero::Aerodynamics;
use crate::blade::{Blade, Layout};
use crate::quadrature::gauss_legendre;

/// 3×3 matrix, rows first.
pub(crate) type M3 = [[f64; 3]; 3];

pub(crate) fn mv(m: &M3, v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}
pub(crate) fn mtv(m: &M3, v: &[f64; 3]) -> [f64; 3] {
    std::array::from_fn(|i| m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2])
}
pub(crate) fn mm(a: &M3, b: &M3) -> M3 {
    std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
}
pub(crate) fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Flap rotation by `b` (up) about `y` and its first two derivatives.
pub(crate) fn ry(b: f64) -> [M3; 3] {
    let (s, c) = b.sin_cos();
    [
        [[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]],
        [[-s, 0.0, -c], [0.0, 0.0, 0.0], [c, 0.0, -s]],
        [[-c, 0.0, s], [0.0, 0.0, 0.0], [-s, 0.0, -c]],
    ]
}
/// Lag rotation by `z` (lead) about `z` and its first two derivatives.
pub(crate) fn rz(z: f64) -> [M3; 3] {
    let (s, c) = z.sin_cos();
    [
        [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
        [[-s, -c, 0.0], [c, -s, 0.0], [0.0, 0.0, 0.0]],
        [[-c, s, 0.0], [-s, -c, 0.0], [0.0, 0.0, 0.0]],
    ]
}

/// One integration point of the blade (a Gauss point, or a point mass).
#[derive(Debug, Clone)]
pub(crate) struct Station {
    /// Span station `s` (m from the attachment).
    pub s: f64,
    /// Mass of the point: `m(s)·w` (kg), or the point mass.
    pub mass: f64,
    /// `½ρ c a · w` and `½ρ c c_d0 · w` (zero off the lifting span and at
    /// point masses).
    pub lift: f64,
    pub drag: f64,
    /// `(I_zz − I_yy)·w` (kg·m²).
    pub i_diff: f64,
    /// Built-in twist (rad).
    pub twist: f64,
    /// `v` and `v'` of every bending coordinate (`nv + nw`, cross content
    /// included).
    pub v: [Vec<f64>; 2],
    /// `w` and `w'`.
    pub w: [Vec<f64>; 2],
    /// `φ` of the torsion coordinates.
    pub phi: Vec<f64>,
    /// `P(s) = ∫₀ˢ (V_e'V_e'ᵀ + W_e'W_e'ᵀ) dσ` over the bending coordinates,
    /// the root rotations' and translations' rows zero (`nb × nb`, rows
    /// first): `u_e = −½ qᵀPq`.
    pub p: Vec<f64>,
}

impl Station {
    /// A point of mass `mass` (kg) with no aerodynamics nor rotary inertia
    /// (a point mass, the tip) at `s` (m), twist `twist` (rad), its rows
    /// `(v, w, φ)` and `P(s)`.
    fn point(
        s: f64,
        mass: f64,
        twist: f64,
        (v, w, phi): ([Vec<f64>; 2], [Vec<f64>; 2], Vec<f64>),
        p: Vec<f64>,
    ) -> Self {
        Station { s, mass, lift: 0.0, drag: 0.0, i_diff: 0.0, twist, v, w, phi, p }
    }
}

/// The blade's integration points and what the loads need of the rotor.
#[derive(Debug, Clone)]
pub(crate) struct Geometry {
    pub lay: Layout,
    /// Bending coordinates `nv + nw` (the first entries of `q`).
    pub nb: usize,
    pub attachment: f64,
    pub radius: f64,
    pub stations: Vec<Station>,
    /// The tip (`s = L`), massless and unloaded: where the steady
    /// deflection is reported.
    pub tip: Station,
    /// Which bending coordinates are elastic (not a root DOF).
    pub elastic: Vec<bool>,
}

/// Lagrange-basis integration matrix of a Gauss rule: `S[k][j] =
/// ∫_{−1}^{x_k} ℓ_j(t) dt`, so `∫_{−1}^{x_k} f ≈ Σ_j S[k][j] f(x_j)`.
fn integration_matrix(x: &[f64]) -> Vec<Vec<f64>> {
    let n = x.len();
    let (gx, gw) = gauss_legendre(n);
    let ell = |j: usize, t: f64| (0..n).filter(|&m| m != j).map(|m| (t - x[m]) / (x[j] - x[m])).product::<f64>();
    (0..n)
        .map(|k| {
            let (a, b) = (-1.0, x[k]);
            (0..n)
                .map(|j| {
                    gx.iter().zip(&gw).map(|(t, w)| 0.5 * (b - a) * w * ell(j, a + 0.5 * (b - a) * (t + 1.0))).sum()
                })
                .collect()
        })
        .collect()
}

impl Geometry {
    /// The stations of `blade` for the loads of `aero`: 10-point Gauss
    /// panels breaking at every table station, point mass, chord station and
    /// the start of the lifting span, at least `4(n + 2)` panels over the
    /// span (`n` the largest family), plus one station per point mass.
    pub fn new(blade: &Blade, aero: &Aerodynamics) -> Geometry {
        let lay = blade.layout();
        let (nv, nw) = (lay.nv, lay.nw);
        let nb = nv + nw;
        let len = blade.length();
        let sec = blade.sections();
        let m = blade.modes();
        let panels = (4 * (m.lag.max(m.flap).max(m.torsion) + 2)).max(16);
        let start = aero.lifting_start(blade);
        let mut breaks = sec.span.clone();
        breaks.extend(blade.point_masses().iter().map(|p| p.0));
        breaks.extend(aero.chord.stations());
        breaks.push(start);
        breaks.retain(|&b| (0.0..=len).contains(&b));
        breaks.push(0.0);
        breaks.push(len);
        breaks.sort_by(f64::total_cmp);
        breaks.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * len);
        let (gx, gw) = gauss_legendre(10);
        let smat = integration_matrix(&gx);
        let interp = |col: &[f64], s: f64| {
            let i = sec.span.partition_point(|&x| x <= s).clamp(1, sec.span.len() - 1);
            let (a, b) = (sec.span[i - 1], sec.span[i]);
            col[i - 1] + ((s - a) / (b - a)).clamp(0.0, 1.0) * (col[i] - col[i - 1])
        };
        let root = lay.root();
        let elastic: Vec<bool> = (0..nb).map(|k| !root[..4].contains(&k)).collect();
        let rows = |s: f64| {
            let b = blade.basis_at(s);
            let join = |x: &Vec<f64>, y: &Vec<f64>| x.iter().chain(y).copied().collect::<Vec<f64>>();
            let v = [join(&b.v[0], &b.v_of_w[0]), join(&b.v[1], &b.v_of_w[1])];
            let w = [join(&b.w_of_v[0], &b.w[0]), join(&b.w_of_v[1], &b.w[1])];
            (v, w, b.phi[0].clone())
        };
        // Elastic slope products V_e'V_e'ᵀ + W_e'W_e'ᵀ.
        let slope_outer = |v1: &[f64], w1: &[f64]| -> Vec<f64> {
            let mut o = vec![0.0; nb * nb];
            for a in (0..nb).filter(|&a| elastic[a]) {
                for b in (0..nb).filter(|&b| elastic[b]) {
                    o[a * nb + b] = v1[a] * v1[b] + w1[a] * w1[b];
                }
            }
            o
        };
        let rho = aero.air_density;
        let mut stations = Vec::new();
        let mut p_start = vec![0.0; nb * nb];
        let mut point_done = vec![false; blade.point_masses().len()];
        for pair in breaks.windows(2) {
            let (a, b) = (pair[0], pair[1]);
            let np = ((b - a) * panels as f64 / len).ceil().max(1.0) as usize;
            let h = (b - a) / np as f64;
            for k in 0..np {
                let lo = a + k as f64 * h;
                let pts: Vec<f64> = gx.iter().map(|x| lo + 0.5 * h * (x + 1.0)).collect();
                let r: Vec<_> = pts.iter().map(|&s| rows(s)).collect();
                let outer: Vec<Vec<f64>> = r.iter().map(|(v, w, _)| slope_outer(&v[1], &w[1])).collect();
                for (i, &s) in pts.iter().enumerate() {
                    let (v, w, phi) = r[i].clone();
                    let mut p = p_start.clone();
                    for (j, o) in outer.iter().enumerate() {
                        let c = 0.5 * h * smat[i][j];
                        for (x, y) in p.iter_mut().zip(o) {
                            *x += c * y;
                        }
                    }
                    let wq = 0.5 * h * gw[i];
                    let chord = aero.chord.at(s);
                    let lifting = s >= start;
                    stations.push(Station {
                        s,
                        mass: wq * interp(&sec.mass, s),
                        lift: if lifting { wq * 0.5 * rho * chord * aero.lift_slope } else { 0.0 },
                        drag: if lifting { wq * 0.5 * rho * chord * aero.drag_coefficient } else { 0.0 },
                        i_diff: wq * (interp(&sec.i_zz, s) - interp(&sec.i_yy, s)),
                        twist: interp(&sec.twist_deg, s).to_radians(),
                        v,
                        w,
                        phi,
                        p,
                    });
                }
                for (j, o) in outer.iter().enumerate() {
                    let c = 0.5 * h * gw[j];
                    for (x, y) in p_start.iter_mut().zip(o) {
                        *x += c * y;
                    }
                }
            }
            // Point masses at the end of this interval.
            for (i, &(s, mk)) in blade.point_masses().iter().enumerate() {
                if !point_done[i] && (s - b).abs() <= 1e-12 * len {
                    point_done[i] = true;
                    let twist = interp(&sec.twist_deg, s).to_radians();
                    stations.push(Station::point(s, mk, twist, rows(s), p_start.clone()));
                }
            }
        }
        for (i, &(s, mk)) in blade.point_masses().iter().enumerate() {
            if !point_done[i] {
                // At the root (s = 0): no foreshortening yet.
                stations.push(Station::point(s, mk, 0.0, rows(s), vec![0.0; nb * nb]));
            }
        }
        let tip = Station::point(len, 0.0, interp(&sec.twist_deg, len).to_radians(), rows(len), p_start);
        Geometry { lay, nb, attachment: blade.attachment(), radius: blade.radius(), stations, tip, elastic }
    }
}

/// The pose of one station at a deflection `q`: position, its Jacobian,
/// the section triad and its derivatives.
#[derive(Debug, Clone)]
pub(crate) struct Pose {
    /// Position from the rotor centre (hub axes, m).
    pub r: [f64; 3],
    /// `∂r/∂q_a` for every bending coordinate (`nb` columns; torsion moves no point).
    pub j: Vec<[f64; 3]>,
    /// Unit lead `t̂` and normal `n̂` of the unpitched section.
    pub t: [f64; 3],
    pub n: [f64; 3],
    /// `∂t̂/∂q_a`, `∂n̂/∂q_a` (bending coordinates).
    pub dt: Vec<[f64; 3]>,
    pub dn: Vec<[f64; 3]>,
    /// Twist and torsion: the section pitch less the collective (rad).
    pub pitch: f64,
    // What the Hessian contraction needs.
    pre: M3,
    ry: [M3; 3],
    rz: [M3; 3],
    rho: [f64; 3],
    drho: Vec<[f64; 3]>,
}

impl Geometry {
    /// The pose of station `st` at `q` (full coordinates) with precone
    /// `precone` (rad).
    pub fn pose(&self, st: &Station, q: &[f64], precone: f64) -> Pose {
        let nb = self.nb;
        let root = self.lay.root();
        let (xi, beta) = (q[root[1]], q[root[3]]);
        let (mut ve, mut we, mut v1, mut w1) = (0.0, 0.0, 0.0, 0.0);
        let mut pq = vec![0.0; nb];
        for a in (0..nb).filter(|&a| self.elastic[a]) {
            ve += st.v[0][a] * q[a];
            we += st.w[0][a] * q[a];
            v1 += st.v[1][a] * q[a];
            w1 += st.w[1][a] * q[a];
            pq[a] = (0..nb).map(|b| st.p[a * nb + b] * q[b]).sum();
        }
        let u = -0.5 * (0..nb).map(|a| pq[a] * q[a]).sum::<f64>();
        let rho = [st.s + u, ve, we];
        let pre = ry(precone)[0];
        let (ryb, rzx) = (ry(beta), rz(xi));
        let rot = mm(&ryb[0], &rzx[0]);
        let t0 = [0.0, q[root[0]], q[root[2]]];
        let local: [f64; 3] = std::array::from_fn(|i| t0[i] + mv(&rot, &rho)[i]);
        let rh = mv(&pre, &local);
        let r = [self.attachment + rh[0], rh[1], rh[2]];
        let drho: Vec<[f64; 3]> =
            (0..nb).map(|a| if self.elastic[a] { [-pq[a], st.v[0][a], st.w[0][a]] } else { [0.0; 3] }).collect();
        let pr = mm(&pre, &rot);
        let mut j: Vec<[f64; 3]> = drho.iter().map(|d| mv(&pr, d)).collect();
        j[root[0]] = mv(&pre, &[0.0, 1.0, 0.0]);
        j[root[2]] = mv(&pre, &[0.0, 0.0, 1.0]);
        j[root[1]] = mv(&mm(&pre, &mm(&ryb[0], &rzx[1])), &rho);
        j[root[3]] = mv(&mm(&pre, &mm(&ryb[1], &rzx[0])), &rho);
        // Section triad: R_pre R_y(β) R_z(ξ) R_y(w_e') R_z(v_e').
        let (ew, ev) = (ry(w1), rz(v1));
        let e = mm(&ew[0], &ev[0]);
        let (ey, ez) = ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]);
        let frame = |m: &M3| (mv(m, &mv(&e, &ey)), mv(m, &mv(&e, &ez)));
        let (t, n) = frame(&pr);
        let mut dt = vec![[0.0; 3]; nb];
        let mut dn = vec![[0.0; 3]; nb];
        let (tb, nb_) = frame(&mm(&pre, &mm(&ryb[1], &rzx[0])));
        dt[root[3]] = tb;
        dn[root[3]] = nb_;
        let (tx, nx) = frame(&mm(&pre, &mm(&ryb[0], &rzx[1])));
        dt[root[1]] = tx;
        dn[root[1]] = nx;
        let ew1 = mm(&ew[1], &ev[0]);
        let ev1 = mm(&ew[0], &ev[1]);
        let (tw, nw_) = (mv(&pr, &mv(&ew1, &ey)), mv(&pr, &mv(&ew1, &ez)));
        let (tv, nv_) = (mv(&pr, &mv(&ev1, &ey)), mv(&pr, &mv(&ev1, &ez)));
        for a in (0..nb).filter(|&a| self.elastic[a]) {
            let (da, wa) = (st.v[1][a], st.w[1][a]);
            dt[a] = std::array::from_fn(|i| tw[i] * wa + tv[i] * da);
            dn[a] = std::array::from_fn(|i| nw_[i] * wa + nv_[i] * da);
        }
        let np = self.lay.nphi;
        let pitch = st.twist + (0..np).map(|l| st.phi[l] * q[nb + l]).sum::<f64>();
        Pose { r, j, t, n, dt, dn, pitch, pre, ry: ryb, rz: rzx, rho, drho }
    }
}

impl Pose {
    /// `Σ_c f_c ∂²r_c/∂q_a∂q_b` over the bending coordinates (`nb × nb`,
    /// rows first), added to `out` times `scale`; `f` in hub axes.
    pub fn add_hessian(&self, geo: &Geometry, st: &Station, f: &[f64; 3], scale: f64, out: &mut [f64]) {
        let nb = geo.nb;
        let root = geo.lay.root();
        let g = mtv(&self.pre, f);
        let (ry, rz) = (&self.ry, &self.rz);
        let quad = |a: &M3, b: &M3, v: &[f64; 3]| dot(&g, &mv(&mm(a, b), v));
        let (x, b) = (root[1], root[3]);
        let mut add = |i: usize, j: usize, v: f64| {
            out[i * nb + j] += scale * v;
            if i != j {
                out[j * nb + i] += scale * v;
            }
        };
        add(x, x, quad(&ry[0], &rz[2], &self.rho));
        add(b, b, quad(&ry[2], &rz[0], &self.rho));
        add(x, b, quad(&ry[1], &rz[1], &self.rho));
        let gr = mtv(&mm(&ry[0], &rz[0]), &g);
        for a in (0..nb).filter(|&a| geo.elastic[a]) {
            add(x, a, quad(&ry[0], &rz[1], &self.drho[a]));
            add(b, a, quad(&ry[1], &rz[0], &self.drho[a]));
            for c in (a..nb).filter(|&c| geo.elastic[c]) {
                add(a, c, -gr[0] * st.p[a * nb + c]);
            }
        }
    }
}
