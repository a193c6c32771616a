//! The blade's generalized forces at a deflection `q` and their
//! linearization (docs/theory.md §9): the aerodynamic loads of strip theory
//! through the exact kinematics of [`super::kinematics`], and the inertial
//! energies of those kinematics (centrifugal potential, Coriolis, mass,
//! propeller moment).

use faer::Mat;

use super::kinematics::{Geometry, Pose};
use crate::aero::section::{loads, SectionData, SectionState};
use crate::aero::Dual;

/// Variables of a section's loads: `r` (0-2), `ṙ` (3-5), `t̂` (6-8), `n̂`
/// (9-11), pitch (12), inflow (13).
type D = Dual<14>;

/// The aerodynamic generalized forces `Q(q, q̇ = 0, λ)` and their
/// derivatives, per blade.
#[derive(Debug, Clone)]
pub(crate) struct Aero {
    /// `Q_a = ∫ F·∂r/∂q_a` (`N`).
    pub q: Vec<f64>,
    /// `∂Q/∂q` (`N × N`, the aerodynamic stiffness is its negative).
    pub dq: Mat<f64>,
    /// `∂Q/∂q̇` (`N × N`, the aerodynamic damping is its negative).
    pub dqdot: Mat<f64>,
    /// `∂Q/∂λ` (`N`).
    pub dlambda: Vec<f64>,
    /// Thrust (hub `z` force, N), its gradient in `q` and in `λ`.
    pub thrust: f64,
    pub dthrust: Vec<f64>,
    pub dthrust_lambda: f64,
    /// Aerodynamic moment about the shaft (N·m, positive leading).
    pub torque: f64,
}

/// The inertial energies at `q`: gradient and Hessian of the potential
/// (centrifugal, propeller moment), the mass matrix of the bending
/// coordinates and the Coriolis matrix (times `Ω`).
#[derive(Debug, Clone)]
pub(crate) struct Inertial {
    pub grad: Vec<f64>,
    pub hess: Mat<f64>,
    pub mass: Mat<f64>,
    pub gyro: Mat<f64>,
}

/// What the loads are evaluated at besides `q`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct State {
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Precone (rad).
    pub precone: f64,
    /// Collective `θ₀` (rad): the section pitch is `θ₀ + θ_tw + φ`.
    pub collective: f64,
    /// Inflow ratio `λ`.
    pub inflow: f64,
}

/// The poses of every station at `q`.
pub(crate) fn poses(geo: &Geometry, q: &[f64], precone: f64) -> Vec<Pose> {
    geo.stations.iter().map(|st| geo.pose(st, q, precone)).collect()
}

/// Aerodynamic forces and their derivatives at `q` with rates `qdot`
/// (`None`: zero; the derivatives are those at the rates given, without the
/// `∂ṙ/∂q` of non-zero rates).
pub(crate) fn aero(geo: &Geometry, poses: &[Pose], q: &[f64], qdot: Option<&[f64]>, state: &State) -> Aero {
    let n = q.len();
    let nb = geo.nb;
    let np = geo.lay.nphi;
    let mut out = Aero {
        q: vec![0.0; n],
        dq: Mat::zeros(n, n),
        dqdot: Mat::zeros(n, n),
        dlambda: vec![0.0; n],
        thrust: 0.0,
        dthrust: vec![0.0; n],
        dthrust_lambda: 0.0,
        torque: 0.0,
    };
    let mut hess = vec![0.0; nb * nb];
    for (st, p) in geo.stations.iter().zip(poses) {
        if st.lift == 0.0 && st.drag == 0.0 {
            continue;
        }
        let data = SectionData { omega: state.omega, radius: geo.radius, lift: st.lift, drag: st.drag };
        let var = |x: f64, i: usize| D::var(x, i);
        let s = SectionState {
            r: std::array::from_fn(|i| var(p.r[i], i)),
            rdot: std::array::from_fn(|i| var(qdot.map_or(0.0, |qd| (0..nb).map(|b| p.j[b][i] * qd[b]).sum()), 3 + i)),
            t: std::array::from_fn(|i| var(p.t[i], 6 + i)),
            n: std::array::from_fn(|i| var(p.n[i], 9 + i)),
            pitch: var(state.collective + p.pitch, 12),
            inflow: var(state.inflow, 13),
        };
        let l = loads(&s, &data);
        let f: [f64; 3] = std::array::from_fn(|i| l.force[i].x);
        out.thrust += f[2];
        out.dthrust_lambda += l.force[2].d[13];
        out.torque += p.r[0] * f[1] - p.r[1] * f[0];
        // ∂F/∂q_b (3-vectors) for every coordinate, and ∂F/∂q̇_b.
        let dfdq = |b: usize| -> [f64; 3] {
            std::array::from_fn(|i| {
                let d = &l.force[i].d;
                if b < nb {
                    (0..3).map(|c| d[c] * p.j[b][c] + d[6 + c] * p.dt[b][c] + d[9 + c] * p.dn[b][c]).sum()
                } else {
                    d[12] * st.phi[b - nb]
                }
            })
        };
        let dfdqd = |b: usize| -> [f64; 3] {
            std::array::from_fn(|i| if b < nb { (0..3).map(|c| l.force[i].d[3 + c] * p.j[b][c]).sum() } else { 0.0 })
        };
        let df: Vec<[f64; 3]> = (0..nb + np).map(dfdq).collect();
        let dfd: Vec<[f64; 3]> = (0..nb).map(dfdqd).collect();
        let dl: [f64; 3] = std::array::from_fn(|i| l.force[i].d[13]);
        for b in 0..n {
            out.dthrust[b] += df[b][2];
        }
        for a in 0..nb {
            let ja = &p.j[a];
            out.q[a] += ja[0] * f[0] + ja[1] * f[1] + ja[2] * f[2];
            out.dlambda[a] += (0..3).map(|c| ja[c] * dl[c]).sum::<f64>();
            for b in 0..n {
                out.dq[(a, b)] += (0..3).map(|c| ja[c] * df[b][c]).sum::<f64>();
            }
            for b in 0..nb {
                out.dqdot[(a, b)] += (0..3).map(|c| ja[c] * dfd[b][c]).sum::<f64>();
            }
        }
        p.add_hessian(geo, st, &f, 1.0, &mut hess);
    }
    for a in 0..nb {
        for b in 0..nb {
            out.dq[(a, b)] += hess[a * nb + b];
        }
    }
    out
}

/// The inertial energies at `q` (docs/theory.md §9, "Inertial loads"):
/// `V_c = −½Ω²∫m(r_x² + r_y²)`, `V_p = ½Ω² cos²β_p ∫(I_zz − I_yy) sin²ϑ`,
/// `T = ½∫m|ṙ|² + Ω∫m ẑ·(r × ṙ)`.
pub(crate) fn inertial(geo: &Geometry, poses: &[Pose], q: &[f64], state: &State) -> Inertial {
    let n = q.len();
    let nb = geo.nb;
    let np = geo.lay.nphi;
    let w2 = state.omega * state.omega;
    let mut grad = vec![0.0; n];
    let mut hess = vec![0.0; nb * nb];
    let mut h = Mat::<f64>::zeros(n, n);
    let mut mass = Mat::<f64>::zeros(n, n);
    let mut gyro = Mat::<f64>::zeros(n, n);
    let cp = state.precone.cos();
    for (st, p) in geo.stations.iter().zip(poses) {
        let m = st.mass;
        if m != 0.0 {
            let f = [p.r[0], p.r[1], 0.0];
            for a in 0..nb {
                let ja = &p.j[a];
                grad[a] -= w2 * m * (ja[0] * f[0] + ja[1] * f[1]);
                for b in 0..nb {
                    let jb = &p.j[b];
                    h[(a, b)] -= w2 * m * (ja[0] * jb[0] + ja[1] * jb[1]);
                    mass[(a, b)] += m * (ja[0] * jb[0] + ja[1] * jb[1] + ja[2] * jb[2]);
                    gyro[(a, b)] += 2.0 * state.omega * m * (jb[0] * ja[1] - jb[1] * ja[0]);
                }
            }
            p.add_hessian(geo, st, &f, -w2 * m, &mut hess);
        }
        if st.i_diff != 0.0 {
            let th = state.collective + p.pitch;
            let k = w2 * cp * cp * st.i_diff;
            for l in 0..np {
                grad[nb + l] += 0.5 * k * (2.0 * th).sin() * st.phi[l];
                for m2 in 0..np {
                    h[(nb + l, nb + m2)] += k * (2.0 * th).cos() * st.phi[l] * st.phi[m2];
                }
            }
        }
    }
    for a in 0..nb {
        for b in 0..nb {
            h[(a, b)] += hess[a * nb + b];
        }
    }
    Inertial { grad, hess: h, mass, gyro }
}
