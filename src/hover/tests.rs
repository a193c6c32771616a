//! Checks of the hover terms against the blade's own matrices (at rest the
//! exact kinematics must reduce to docs/theory.md §2's energies) and of
//! every analytic derivative against central differences.

use super::kinematics::Geometry;
use super::loads::{self, State};
use super::*;
use crate::aero::Chord;
use crate::blade::{Basis, Blade, ModeCounts, Sections};

fn tapered(basis: Basis) -> Blade {
    // Tapered, twisted, with a tip mass: every term of the matrices.
    let len = 5.0;
    let s = Sections {
        span: vec![0.0, 2.0, len],
        mass: vec![14.0, 11.0, 8.0],
        i_yy: vec![0.01, 0.008, 0.006],
        i_zz: vec![0.2, 0.15, 0.1],
        ei_flap: vec![3e5, 2e5, 1e5],
        ei_lag: vec![4e6, 3e6, 2e6],
        gj: vec![9e4, 7e4, 5e4],
        twist_deg: vec![0.0, -4.0, -10.0],
    };
    Blade::new_with_basis(len + 0.6, 0.6, s, vec![(len, 3.0)], ModeCounts::new(3, 4, 2), basis).unwrap()
}

fn blades() -> Vec<Blade> {
    vec![
        crate::paper::blade(false, ModeCounts::new(4, 4, 2)).unwrap(),
        tapered(Basis::Cantilever),
        tapered(Basis::enriched()),
    ]
}

fn air() -> Aerodynamics {
    let mut a = Aerodynamics::new(4, Chord::Table(vec![[0.0, 0.5], [3.0, 0.45], [6.0, 0.3]])).unwrap();
    a.root_cutout = Some(1.2);
    a
}

fn worst(a: &Mat<f64>, b: &Mat<f64>) -> f64 {
    let scale = (0..a.nrows())
        .flat_map(|i| (0..a.ncols()).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max(b[(i, j)].abs()));
    (0..a.nrows())
        .flat_map(|i| (0..a.ncols()).map(move |j| (i, j)))
        .fold(0.0f64, |m, (i, j)| m.max((a[(i, j)] - b[(i, j)]).abs()))
        / scale
}

#[test]
fn inertial_terms_at_rest_are_the_blade_matrices() {
    // At q = 0 the exact kinematics' mass, Coriolis and centrifugal
    // Hessian must be the blade's A (bending block), ΩG and Ω²K_Ω
    // (docs/theory.md §2), precone and collective included.
    let (omega, precone, theta) = (30.0, 4f64.to_radians(), 7f64.to_radians());
    for blade in blades() {
        let bm = blade.matrices(theta, precone).unwrap();
        let geo = Geometry::new(&blade, &air());
        let n = bm.layout.n();
        let nb = bm.layout.nv + bm.layout.nw;
        let q = vec![0.0; n];
        let st = State { omega, precone, collective: theta, inflow: 0.0 };
        let poses = loads::poses(&geo, &q, precone);
        let inert = loads::inertial(&geo, &poses, &q, &st);
        let a_bend = Mat::from_fn(n, n, |i, j| if i < nb && j < nb { bm.a[(i, j)] } else { 0.0 });
        let g = Mat::from_fn(n, n, |i, j| omega * bm.g[(i, j)]);
        let k = Mat::from_fn(n, n, |i, j| omega * omega * bm.k_omega[(i, j)]);
        assert!(worst(&inert.mass, &a_bend) < 1e-10, "mass {:e}", worst(&inert.mass, &a_bend));
        assert!(worst(&inert.gyro, &g) < 1e-10, "coriolis {:e}", worst(&inert.gyro, &g));
        assert!(worst(&inert.hess, &k) < 1e-9, "centrifugal {:e}", worst(&inert.hess, &k));
        // The steady force of a coned blade, −Ω² sin β_p ∫m(e_a + s cos β_p)FW
        // (the linear term the in-vacuo model drops), on the flap rotation.
        let (sb, cb) = precone.sin_cos();
        let want: f64 = geo.stations.iter().map(|s| s.mass * (geo.attachment + s.s * cb) * s.s).sum::<f64>();
        let got = inert.grad[bm.layout.root()[3]];
        assert!((got - omega * omega * sb * want).abs() < 1e-9 * got.abs(), "{got} {}", omega * omega * sb * want);
    }
}

/// `q` with finite root angles, small elastic deflections and torsion.
fn deflected(n: usize, root: [usize; 5]) -> Vec<f64> {
    let mut q: Vec<f64> = (0..n).map(|i| 0.01 * ((i as f64 * 1.7).sin())).collect();
    q[root[0]] = 0.002;
    q[root[1]] = -0.06;
    q[root[2]] = -0.003;
    q[root[3]] = 0.09;
    q[root[4]] = 0.03;
    q
}

fn potential(geo: &Geometry, q: &[f64], st: &State) -> f64 {
    let poses = loads::poses(geo, q, st.precone);
    let w2 = st.omega * st.omega;
    geo.stations
        .iter()
        .zip(&poses)
        .map(|(s, p)| {
            -0.5 * w2 * s.mass * (p.r[0] * p.r[0] + p.r[1] * p.r[1])
                + 0.5 * w2 * st.precone.cos().powi(2) * s.i_diff * (st.collective + p.pitch).sin().powi(2)
        })
        .sum()
}

#[test]
fn derivatives_match_central_differences() {
    // Every analytic derivative of the loads (aerodynamic stiffness with
    // its geometric part, damping, inflow and thrust rates; the inertial
    // gradient, Hessian and Coriolis matrix) against central differences
    // of the values, at a deflection with finite root angles.
    let st = State { omega: 31.0, precone: 3f64.to_radians(), collective: 9f64.to_radians(), inflow: 0.06 };
    for blade in blades() {
        let geo = Geometry::new(&blade, &air());
        let lay = blade.layout();
        let n = lay.n();
        let q = deflected(n, lay.root());
        let poses = loads::poses(&geo, &q, st.precone);
        let a = loads::aero(&geo, &poses, &q, None, &st);
        let inert = loads::inertial(&geo, &poses, &q, &st);
        let h = 1e-6;
        let at = |dq: &[f64], dqd: Option<&[f64]>, lam: f64| {
            let qq: Vec<f64> = q.iter().zip(dq).map(|(x, d)| x + d).collect();
            let p = loads::poses(&geo, &qq, st.precone);
            loads::aero(&geo, &p, &qq, dqd, &State { inflow: lam, ..st })
        };
        let scale = |v: &[f64]| v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let qs = scale(&a.q);
        for b in 0..n {
            let mut e = vec![0.0; n];
            e[b] = h;
            let (p, m) = (at(&e, None, st.inflow), at(&e.iter().map(|x| -x).collect::<Vec<_>>(), None, st.inflow));
            for i in 0..n {
                let fd = (p.q[i] - m.q[i]) / (2.0 * h);
                assert!((a.dq[(i, b)] - fd).abs() < 1e-6 * qs, "dQ{i}/dq{b}: {} vs {fd}", a.dq[(i, b)]);
            }
            let fd_t = (p.thrust - m.thrust) / (2.0 * h);
            assert!((a.dthrust[b] - fd_t).abs() < 1e-6 * a.thrust.abs(), "dT/dq{b}");
            let zero = vec![0.0; n];
            let (pd, md) =
                (at(&zero, Some(&e), st.inflow), at(&zero, Some(&e.iter().map(|x| -x).collect::<Vec<_>>()), st.inflow));
            for i in 0..n {
                let fd = (pd.q[i] - md.q[i]) / (2.0 * h);
                assert!((a.dqdot[(i, b)] - fd).abs() < 1e-6 * qs, "dQ{i}/dqdot{b}: {} vs {fd}", a.dqdot[(i, b)]);
            }
            // Inertial: gradient of the potential, Hessian of it.
            let vp = potential(&geo, &q.iter().zip(&e).map(|(x, d)| x + d).collect::<Vec<_>>(), &st);
            let vm = potential(&geo, &q.iter().zip(&e).map(|(x, d)| x - d).collect::<Vec<_>>(), &st);
            let gs = scale(&inert.grad);
            assert!((inert.grad[b] - (vp - vm) / (2.0 * h)).abs() < 1e-6 * gs, "dV/dq{b}");
        }
        let zero = vec![0.0; n];
        let (p, m) = (at(&zero, None, st.inflow + h), at(&zero, None, st.inflow - h));
        for i in 0..n {
            let fd = (p.q[i] - m.q[i]) / (2.0 * h);
            assert!((a.dlambda[i] - fd).abs() < 1e-6 * qs, "dQ{i}/dλ");
        }
        assert!((a.dthrust_lambda - (p.thrust - m.thrust) / (2.0 * h)).abs() < 1e-6 * a.thrust.abs());
        // Hessian of the potential: differences of the analytic gradient.
        let grad_at = |dq: &[f64]| {
            let qq: Vec<f64> = q.iter().zip(dq).map(|(x, d)| x + d).collect();
            loads::inertial(&geo, &loads::poses(&geo, &qq, st.precone), &qq, &st)
        };
        let hs = (0..n).fold(0.0f64, |mx, i| (0..n).fold(mx, |mx, j| mx.max(inert.hess[(i, j)].abs())));
        for b in 0..n {
            let mut e = vec![0.0; n];
            e[b] = h;
            let (p, m) = (grad_at(&e), grad_at(&e.iter().map(|x| -x).collect::<Vec<_>>()));
            for i in 0..n {
                let fd = (p.grad[i] - m.grad[i]) / (2.0 * h);
                assert!((inert.hess[(i, b)] - fd).abs() < 1e-6 * hs, "d²V/dq{i}dq{b}: {} vs {fd}", inert.hess[(i, b)]);
            }
        }
        // Coriolis: G_ab = ∂g_a/∂q_b − ∂g_b/∂q_a, g_a = Ω Σ m ẑ·(r × ∂r/∂q_a).
        let g_at = |dq: &[f64]| -> Vec<f64> {
            let qq: Vec<f64> = q.iter().zip(dq).map(|(x, d)| x + d).collect();
            let ps = loads::poses(&geo, &qq, st.precone);
            (0..n)
                .map(|a| {
                    if a >= geo.nb {
                        return 0.0;
                    }
                    geo.stations
                        .iter()
                        .zip(&ps)
                        .map(|(s, p)| st.omega * s.mass * (p.r[0] * p.j[a][1] - p.r[1] * p.j[a][0]))
                        .sum()
                })
                .collect()
        };
        let mut dg = Mat::<f64>::zeros(n, n);
        for b in 0..n {
            let mut e = vec![0.0; n];
            e[b] = h;
            let (p, m) = (g_at(&e), g_at(&e.iter().map(|x| -x).collect::<Vec<_>>()));
            for a2 in 0..n {
                dg[(a2, b)] = (p[a2] - m[a2]) / (2.0 * h);
            }
        }
        let gs = (0..n).fold(0.0f64, |mx, i| (0..n).fold(mx, |mx, j| mx.max(inert.gyro[(i, j)].abs())));
        for a2 in 0..n {
            for b in 0..n {
                let fd = dg[(a2, b)] - dg[(b, a2)];
                assert!((inert.gyro[(a2, b)] - fd).abs() < 1e-6 * gs, "G{a2}{b}: {} vs {fd}", inert.gyro[(a2, b)]);
            }
        }
    }
}
