//! Root hardware: a rigid mass (cuff, pitch horn, damper bracket) on the
//! root body.

use super::{difference, Element, Field, Load, RootFrame, RootInertia, RootRows, Wrt};
use crate::error::{finite, non_negative, Result};

super::element! {
    /// A rigid mass `m` (kg) with its centre at `at` (m, from the attachment,
    /// root-body axes, as `point(at=...)`) and rotary inertia
    /// `(i_xx, i_yy, i_zz)` (kg·m², principal, about its own centre, root-body
    /// axes), carried by the root body: its kinetic energy in the rotating
    /// frame gives mass, Coriolis and centrifugal blocks on the five root DOFs,
    /// and its centrifugal force adds to the root tension that a flexstrap or a
    /// hinge's cuff carries (docs/theory.md §3, "Root hardware mass").
    pub struct HardwareMass:
        "Root hardware: a rigid mass with rotary inertia on the root body, its centrifugal force added to the tension a flexstrap or hinge cuff carries."
    {
        at: [f64; 3] => "m", "position of its centre from the attachment, root-body axes", design ["x", "y", "z"];
        mass: f64 => "kg", "mass (≥ 0)", design;
        /// Principal: `(i_xx, i_yy, i_zz)` in root-body axes.
        inertia: [f64; 3] => "kg·m²", "principal rotary inertias about its centre (≥ 0)",
            default Vector3([0.0; 3]), design ["i_xx", "i_yy", "i_zz"];
    }
    example(d) {
        HardwareMass {
            at: [d.u(-0.3, -0.1), d.u(-0.05, 0.05), d.u(-0.05, 0.05)],
            mass: d.u(2.0, 8.0),
            inertia: [d.u(0.005, 0.02), d.u(0.02, 0.08), d.u(0.03, 0.09)],
        }
    }
}

type M3 = [[f64; 3]; 3];
type M35 = [[f64; 5]; 3];

/// `[k]×`: `[k]× u = k × u`.
fn cross(k: [f64; 3]) -> M3 {
    [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]]
}

fn mul3(a: &M3, b: &M3) -> M3 {
    let mut o = [[0.0; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            o[i][j] = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    o
}

/// `out += s · Lᵀ M R` with `L`, `R` 3×5.
fn add_congruence(out: &mut [[f64; 5]; 5], l: &M35, m: &M3, r: &M35, s: f64) {
    for i in 0..5 {
        for j in 0..5 {
            let mut acc = 0.0;
            for a in 0..3 {
                for b in 0..3 {
                    acc += l[a][i] * m[a][b] * r[b][j];
                }
            }
            out[i][j] += s * acc;
        }
    }
}

impl HardwareMass {
    /// The blocks of docs/theory.md §3 ("Root hardware mass") for a
    /// blade attached at radius `frame.attachment` with coning `frame.coning`.
    fn blocks(&self, frame: &RootFrame) -> RootInertia {
        let [x, y, z] = self.at;
        let m = self.mass;
        let (sb, cb) = frame.coning.sin_cos();
        // First-order displacement u₁ = t + θ × p = E q, rotation θ = Θ q.
        let e: M35 = [[0.0, -y, 0.0, -z, 0.0], [1.0, x, 0.0, 0.0, -z], [0.0, 0.0, 1.0, x, y]];
        let th: M35 = [[0.0, 0.0, 0.0, 0.0, 1.0], [0.0, 0.0, 0.0, -1.0, 0.0], [0.0, 1.0, 0.0, 0.0, 0.0]];
        // Shaft axis in root-body axes, in-plane radius vector of the centre.
        let k = [sb, 0.0, cb];
        let rho = frame.attachment + x * cb - z * sb;
        let f = [rho * cb, y, -rho * sb];
        let p = self.at;
        let j: M3 = [[self.inertia[0], 0.0, 0.0], [0.0, self.inertia[1], 0.0], [0.0, 0.0, self.inertia[2]]];
        let a = [j[0][0] * k[0], j[1][1] * k[1], j[2][2] * k[2]];
        let eye: M3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let kx = cross(k);
        let mut out = RootInertia::default();
        // Mass: m EᵀE + ΘᵀJΘ.
        add_congruence(&mut out.mass, &e, &eye, &e, m);
        add_congruence(&mut out.mass, &th, &j, &th, 1.0);
        // Gyroscopic per Ω: 2m Eᵀ[k]×E + Θᵀ(J[k]× + [k]×J − [Jk]×)Θ.
        add_congruence(&mut out.gyroscopic, &e, &kx, &e, 2.0 * m);
        let (jk, kj, ax) = (mul3(&j, &kx), mul3(&kx, &j), cross(a));
        let g: M3 = std::array::from_fn(|r| std::array::from_fn(|c| jk[r][c] + kj[r][c] - ax[r][c]));
        add_congruence(&mut out.gyroscopic, &th, &g, &th, 1.0);
        // Centrifugal per Ω² (added to C): −m Eᵀ(I − kkᵀ)E
        //   − m Θᵀ(sym(p fᵀ) − (p·f) I)Θ − Θᵀ([k]×ᵀJ[k]× + sym(k aᵀ) − (k·a) I)Θ.
        let plane: M3 = std::array::from_fn(|r| std::array::from_fn(|c| eye[r][c] - k[r] * k[c]));
        add_congruence(&mut out.centrifugal, &e, &plane, &e, -m);
        let pf: f64 = (0..3).map(|i| p[i] * f[i]).sum();
        let second: M3 =
            std::array::from_fn(|r| std::array::from_fn(|c| 0.5 * (p[r] * f[c] + f[r] * p[c]) - pf * eye[r][c]));
        add_congruence(&mut out.centrifugal, &th, &second, &th, -m);
        let ka: f64 = (0..3).map(|i| k[i] * a[i]).sum();
        let kxt: M3 = std::array::from_fn(|r| std::array::from_fn(|c| kx[c][r]));
        let kjk = mul3(&kxt, &mul3(&j, &kx));
        let rot: M3 = std::array::from_fn(|r| {
            std::array::from_fn(|c| kjk[r][c] + 0.5 * (k[r] * a[c] + a[r] * k[c]) - ka * eye[r][c])
        });
        add_congruence(&mut out.centrifugal, &th, &rot, &th, -1.0);
        // Its centrifugal force along the (coned) blade axis, per Ω².
        out.tension = m * f[0];
        out
    }
}

impl Element for HardwareMass {
    fn mass(&self) -> Option<(f64, [f64; 3])> {
        Some((self.mass, self.at))
    }
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        // The position (x, y, z) anywhere; the mass and the inertias >= 0.
        for (i, (n, v)) in self.params().into_iter().enumerate() {
            if i < 3 {
                finite(Field(part, n), v)?;
            } else {
                non_negative(Field(part, n), v)?;
            }
        }
        Ok(())
    }
    fn rows(&self, _part: &str, _t0: f64, _rows: &mut RootRows) {}
    /// The blocks' derivative in [`RootRows::inertia`]: a central
    /// difference, exact here (the blocks are linear in the mass and the
    /// inertias and quadratic in the position).
    fn d_rows(&self, _part: &str, load: &Load, wrt: Wrt<'_>, rows: &mut RootRows) -> Result<()> {
        let Wrt::Param(n) = wrt else { return Ok(()) };
        let Some(v) = self.params().iter().find(|(m, _)| *m == n).map(|x| x.1) else { return Ok(()) };
        let h = 1e-2 * v.abs().max(1e-2);
        let at = |x: f64| {
            let mut m = self.clone();
            m.set(n, x);
            m.blocks(&load.frame)
        };
        let out = &mut rows.inertia;
        let mass = difference(|x| at(x).mass, v, h, false);
        let gyro = difference(|x| at(x).gyroscopic, v, h, false);
        let cf = difference(|x| at(x).centrifugal, v, h, false);
        let t = difference(|x| [[at(x).tension; 5]; 5], v, h, false);
        for i in 0..5 {
            for j in 0..5 {
                out.mass[i][j] += mass[i][j];
                out.gyroscopic[i][j] += gyro[i][j];
                out.centrifugal[i][j] += cf[i][j];
            }
        }
        out.tension += t[0][0];
        Ok(())
    }
    fn inertia(&self, frame: &RootFrame, out: &mut RootInertia) {
        out.add(&self.blocks(frame));
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Kinetic energy in the inertial frame of the hardware at root
    /// displacement `q` and rate `qd`, by finite rotations (Rodrigues), for
    /// a check of the expanded blocks by numerical differentiation.
    fn lagrangian(hw: &HardwareMass, fr: &RootFrame, om: f64, q: &[f64; 5], qd: &[f64; 5]) -> f64 {
        let rot = |t: [f64; 3]| -> M3 {
            let a = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
            let kx = cross(t);
            let k2 = mul3(&kx, &kx);
            let (s, c) = if a < 1e-12 { (1.0, 0.5) } else { (a.sin() / a, (1.0 - a.cos()) / (a * a)) };
            std::array::from_fn(|r| {
                std::array::from_fn(|cc| if r == cc { 1.0 } else { 0.0 } + s * kx[r][cc] + c * k2[r][cc])
            })
        };
        let (sb, cb) = fr.coning.sin_cos();
        let rc: M3 = [[cb, 0.0, -sb], [0.0, 1.0, 0.0], [sb, 0.0, cb]];
        let pos = |q: &[f64; 5]| -> ([f64; 3], M3) {
            let r = rot([q[4], -q[3], q[1]]);
            let rp: [f64; 3] = std::array::from_fn(|i| (0..3).map(|j| r[i][j] * hw.at[j]).sum());
            let local = [rp[0], q[0] + rp[1], q[2] + rp[2]];
            let hub: [f64; 3] = std::array::from_fn(|i| {
                (0..3).map(|j| rc[i][j] * local[j]).sum::<f64>() + if i == 0 { fr.attachment } else { 0.0 }
            });
            (hub, mul3(&rc, &r))
        };
        let h = 1e-6;
        let qp: [f64; 5] = std::array::from_fn(|i| q[i] + h * qd[i]);
        let qm: [f64; 5] = std::array::from_fn(|i| q[i] - h * qd[i]);
        let ((r0, a0), (rp, ap), (rm, am)) = (pos(q), pos(&qp), pos(&qm));
        let v: [f64; 3] = std::array::from_fn(|i| (rp[i] - rm[i]) / (2.0 * h));
        // Velocity in the inertial frame, in hub axes: ṙ + Ω ẑ × r.
        let vi = [v[0] - om * r0[1], v[1] + om * r0[0], v[2]];
        // Angular velocity in hub axes: Ω ẑ + skew part of Ȧ Aᵀ.
        let ad: M3 = std::array::from_fn(|i| std::array::from_fn(|j| (ap[i][j] - am[i][j]) / (2.0 * h)));
        let at: M3 = std::array::from_fn(|i| std::array::from_fn(|j| a0[j][i]));
        let w = mul3(&ad, &at);
        let wv = [w[2][1], w[0][2] + 0.0, w[1][0] + om];
        // Inertia in hub axes: A J Aᵀ.
        let j: M3 = [[hw.inertia[0], 0.0, 0.0], [0.0, hw.inertia[1], 0.0], [0.0, 0.0, hw.inertia[2]]];
        let ja = mul3(&a0, &mul3(&j, &at));
        let rot_e: f64 = (0..3).map(|i| (0..3).map(|k| wv[i] * ja[i][k] * wv[k]).sum::<f64>()).sum();
        0.5 * hw.mass * vi.iter().map(|x| x * x).sum::<f64>() + 0.5 * rot_e
    }

    #[test]
    fn blocks_are_the_second_order_expansion_of_the_exact_kinetic_energy() {
        // The exact rotating-frame kinetic energy of a rigid body under finite
        // rotation, differentiated numerically: its Hessian in q̇ is the mass
        // block, in (q̇, q) the gyroscopic one, in q the centrifugal stiffness
        // (with the sign of a potential). Only the part relative to the
        // attachment: the attachment itself is held (its second-order motion
        // belongs to the tension-carrying element).
        let hw = HardwareMass { at: [-0.4, 0.15, -0.08], mass: 7.0, inertia: [0.3, 0.5, 0.7] };
        let fr = RootFrame { attachment: 1.2, coning: 0.09, rigid: None };
        let om = 30.0;
        let b = hw.blocks(&fr);
        let z = [0.0; 5];
        let unit = |i: usize| -> [f64; 5] { std::array::from_fn(|k| if k == i { 1.0 } else { 0.0 }) };
        let eps = 1e-3;
        for i in 0..5 {
            for jj in 0..5 {
                // Stiffness: −∂²T/∂q_i∂q_j at q̇ = 0; only rotations (the
                // translations carry no second-order motion of the point).
                let l = |a: f64, c: f64| {
                    let q: [f64; 5] = std::array::from_fn(|k| a * unit(i)[k] + c * unit(jj)[k]);
                    lagrangian(&hw, &fr, om, &q, &z)
                };
                let d2 = (l(eps, eps) - l(eps, -eps) - l(-eps, eps) + l(-eps, -eps)) / (4.0 * eps * eps);
                let want = -om * om * b.centrifugal[i][jj];
                assert!((d2 - want).abs() < 1e-4 * (1.0 + want.abs()), "K[{i}][{jj}]: {d2} vs {want}");
                // Mass: ∂²T/∂q̇_i∂q̇_j.
                let t = |a: f64, c: f64| {
                    let qd: [f64; 5] = std::array::from_fn(|k| a * unit(i)[k] + c * unit(jj)[k]);
                    lagrangian(&hw, &fr, om, &z, &qd)
                };
                let d2 = (t(1.0, 1.0) - t(1.0, -1.0) - t(-1.0, 1.0) + t(-1.0, -1.0)) / 4.0;
                assert!((d2 - b.mass[i][jj]).abs() < 1e-6, "A[{i}][{jj}]: {d2} vs {}", b.mass[i][jj]);
                // Gyroscopic: N_ij = ∂²T/∂q̇_i∂q_j, B = Ω(N − Nᵀ).
                let n = |i: usize, jj: usize| {
                    let c = |a: f64, s: f64| {
                        let q: [f64; 5] = std::array::from_fn(|k| s * unit(jj)[k]);
                        let qd: [f64; 5] = std::array::from_fn(|k| a * unit(i)[k]);
                        lagrangian(&hw, &fr, om, &q, &qd)
                    };
                    (c(1.0, eps) - c(1.0, -eps) - c(-1.0, eps) + c(-1.0, -eps)) / (4.0 * eps)
                };
                let g = n(i, jj) - n(jj, i);
                let want = om * b.gyroscopic[i][jj];
                assert!((g - want).abs() < 1e-4 * (1.0 + want.abs()), "G[{i}][{jj}]: {g} vs {want}");
            }
        }
    }
}
