//! A flexbeam with mass (docs/theory.md §3, "Flexbeam with mass"): a
//! finite-element model of the beam between the hub clamp and the
//! attachment, reduced at each load to its static shapes on the five root
//! DOFs plus its lowest fixed-interface modes per family (Craig & Bampton,
//! AIAA J. 6, 1968), which become generalized coordinates of the system.

use faer::linalg::solvers::Solve;
use faer::{Mat, Side};

use super::flexbeam::{inv_linear, Flexbeam};
use super::{Attached, Load};
use crate::error::Error;

/// Elements along the span (at least; more under high tension).
pub const ELEMENTS: usize = 24;

/// Elements along the span at most (the tension's boundary layer is
/// resolved to `0.5/√(T/EI_min)` up to this count).
pub const MAX_ELEMENTS: usize = 120;

/// Nodes and weights of the 6-point Gauss-Legendre rule on `[0, 1]`.
fn gauss01() -> ([f64; 6], [f64; 6]) {
    let (x, w) = crate::quadrature::gauss_legendre(6);
    (std::array::from_fn(|i| 0.5 * (x[i] + 1.0)), std::array::from_fn(|i| 0.5 * w[i]))
}

/// The beam's section at a point: linear interpolation on its table interval.
struct Section {
    mass: f64,
    ip: f64,
    prop: f64,
    e: [f64; 3],
    gj: f64,
}

/// The finite-element model at one load: `M`, `G` per `Ω` and `K` over the
/// DOFs `[interior …, root 5]` (`ni` interior), the first-moment vectors
/// `∫ m N_i ds` on the v and w DOFs, and the mass `∫ m ds`.
struct Fe {
    m: Mat<f64>,
    g: Mat<f64>,
    k: Mat<f64>,
    ni: usize,
    first_moments: [Vec<f64>; 2],
    mass: f64,
}

/// The reduction at one load: the static (constraint) stiffness on the root
/// DOFs and the attached coordinates.
pub(super) struct Reduction {
    pub(super) static_stiffness: [[f64; 5]; 5],
    pub(super) attached: Attached,
}

impl Flexbeam {
    /// True when the beam has mass or rotary inertia somewhere.
    pub fn has_mass(&self) -> bool {
        [&self.mass, &self.i_yy, &self.i_zz].iter().any(|p| !p.is_zero())
    }

    /// Own centrifugal tension per `Ω²` at station `s` (kg·m):
    /// `cos²β_c ∫_s^{e_a} m σ dσ` (the beam lies along the coned axis from
    /// the rotor axis; docs/theory.md §3).
    fn own_tension(&self, s: f64, cb: f64) -> f64 {
        let mut t = 0.0;
        for i in 0..self.span.len() - 1 {
            let (a, b) = (self.span[i].max(s), self.span[i + 1]);
            if b <= a {
                continue;
            }
            let (sa, h) = (self.span[i], self.span[i + 1] - self.span[i]);
            let (ma, mb) = (self.mass.at(i), self.mass.at(i + 1));
            // m(σ) = ma + k (σ − sa): ∫ m σ dσ in closed form.
            let k = (mb - ma) / h;
            let c0 = ma - k * sa;
            let f = |x: f64| c0 * x * x / 2.0 + k * x * x * x / 3.0;
            t += f(b) - f(a);
        }
        cb * cb * t
    }

    /// The element nodes: about `ELEMENTS · refine` elements over the span,
    /// more under the tension `t_max` (N) for steps of at most
    /// `0.5/√(T/EI_min)`, up to `MAX_ELEMENTS · refine`. With few table
    /// intervals every station is a node (at least two elements each);
    /// with more than half as many intervals as elements the mesh is
    /// uniform and the sections are interpolated inside the elements.
    fn nodes(&self, t_max: f64, refine: usize) -> Vec<f64> {
        let (hub, len) = (self.hub_radius(), self.beam_length());
        let kappa = (t_max.max(0.0) / self.ei_min()).sqrt();
        let total = (ELEMENTS as f64).max((2.0 * kappa * len).min(MAX_ELEMENTS as f64)) * refine as f64;
        let intervals = self.span.len() - 1;
        if (2 * intervals) as f64 <= total {
            let mut out = vec![hub];
            for i in 0..intervals {
                let (a, b) = (self.span[i], self.span[i + 1]);
                let ne = (((b - a) / len * total).ceil() as usize).max(2);
                out.extend((1..=ne).map(|k| a + (b - a) * k as f64 / ne as f64));
            }
            out
        } else {
            let ne = total.ceil() as usize;
            (0..=ne).map(|k| hub + len * k as f64 / ne as f64).collect()
        }
    }

    /// The table interval holding station `s`.
    fn interval(&self, s: f64) -> usize {
        self.span.partition_point(|&x| x <= s).clamp(1, self.span.len() - 1) - 1
    }

    fn section(&self, i: usize, x: f64, g: &[f64], theta0: f64, cb: f64) -> Section {
        let h = self.span[i + 1] - self.span[i];
        let r = x / h;
        let lerp = |p: &super::Profile| p.at(i) + (p.at(i + 1) - p.at(i)) * r;
        let (el, ef) = (lerp(&self.ei_lag), lerp(&self.ei_flap));
        let gl = *g.last().unwrap_or(&1.0);
        let tau = (g[i] + inv_linear(self.gj.at(i), self.gj.at(i + 1), h, x)) / gl;
        let th = lerp(&self.twist_deg).to_radians() + theta0 * tau;
        let (s, c) = th.sin_cos();
        let (iyy, izz) = (lerp(&self.i_yy), lerp(&self.i_zz));
        Section {
            mass: lerp(&self.mass),
            ip: iyy + izz,
            prop: (izz - iyy) * (2.0 * th).cos() * cb * cb,
            // E = R diag(EI_lag, EI_flap) Rᵀ on (v'', w''), as the blade's (§2).
            e: [el * c * c + ef * s * s, (el - ef) * s * c, el * s * s + ef * c * c],
            gj: lerp(&self.gj),
        }
    }

    /// The finite-element matrices `(M, G per Ω, K)` at `load` (its `t0`
    /// the tension share this beam carries from outboard), over the DOFs
    /// `[interior …, v₀, ξ, w₀, β, φ₀]`: cubic Hermite elements in lag and
    /// flap (`v, v', w, w'` at each node), quadratic ones in torsion (a
    /// mid-node `φ`), 6-point Gauss on each element; the hub node is clamped.
    fn fe_matrices(&self, load: &Load, refine: usize) -> Fe {
        let (sb, cb) = load.frame.coning.sin_cos();
        let w2 = load.omega * load.omega;
        let t_tip = load.t0.max(0.0);
        let nodes = self.nodes(t_tip + w2 * self.own_tension(0.0, cb), refine);
        let n_el = nodes.len() - 1;
        let ndof = 6 * n_el;
        let n_int = ndof - 5;
        // Global index of node j's DOF d (node 0 clamped: None).
        let node = |j: usize, d: usize| -> Option<usize> {
            if j == 0 {
                None
            } else if j == n_el {
                Some(n_int + d)
            } else {
                Some(5 * (j - 1) + d)
            }
        };
        let g = self.torsion_compliance();
        let (gx, gw) = gauss01();
        let mut m = Mat::<f64>::zeros(ndof, ndof);
        let mut gy = Mat::<f64>::zeros(ndof, ndof);
        let mut k = Mat::<f64>::zeros(ndof, ndof);
        // ∫ m N_i ds on the v and w DOFs (first moments), and ∫ m ds.
        let (mut fv, mut fw, mut total) = (vec![0.0; ndof], vec![0.0; ndof], 0.0);
        for e in 0..n_el {
            let (x0, h) = (nodes[e], nodes[e + 1] - nodes[e]);
            // Local DOFs: v_a, v'_a, v_b, v'_b | w_a, w'_a, w_b, w'_b | φ_a, φ_mid, φ_b.
            let mut dofs = [None; 11];
            for (l, (nd, d)) in [(e, 0), (e, 1), (e + 1, 0), (e + 1, 1), (e, 2), (e, 3), (e + 1, 2), (e + 1, 3), (e, 4)]
                .into_iter()
                .enumerate()
            {
                dofs[l] = node(nd, d);
            }
            dofs[9] = Some(5 * (n_el - 1) + e);
            dofs[10] = node(e + 1, 4);
            for q in 0..6 {
                let xi = gx[q];
                let s = x0 + xi * h;
                let i = self.interval(s);
                let wq = gw[q] * h;
                let sec = self.section(i, s - self.span[i], &g, load.collective, cb);
                let tens = t_tip + w2 * self.own_tension(s, cb);
                let hm = [
                    1.0 - 3.0 * xi * xi + 2.0 * xi.powi(3),
                    h * (xi - 2.0 * xi * xi + xi.powi(3)),
                    3.0 * xi * xi - 2.0 * xi.powi(3),
                    h * (-xi * xi + xi.powi(3)),
                ];
                let h1 = [
                    (-6.0 * xi + 6.0 * xi * xi) / h,
                    1.0 - 4.0 * xi + 3.0 * xi * xi,
                    (6.0 * xi - 6.0 * xi * xi) / h,
                    -2.0 * xi + 3.0 * xi * xi,
                ];
                let h2 = [
                    (-6.0 + 12.0 * xi) / (h * h),
                    (-4.0 + 6.0 * xi) / h,
                    (6.0 - 12.0 * xi) / (h * h),
                    (-2.0 + 6.0 * xi) / h,
                ];
                let lq = [2.0 * (xi - 0.5) * (xi - 1.0), -4.0 * xi * (xi - 1.0), 2.0 * xi * (xi - 0.5)];
                let l1 = [(4.0 * xi - 3.0) / h, (4.0 - 8.0 * xi) / h, (4.0 * xi - 1.0) / h];
                let add = |mat: &mut Mat<f64>, a: Option<usize>, b: Option<usize>, x: f64| {
                    if let (Some(a), Some(b)) = (a, b) {
                        mat[(a, b)] += x;
                    }
                };
                total += wq * sec.mass;
                for a in 0..4 {
                    if let (Some(va), Some(wa)) = (dofs[a], dofs[4 + a]) {
                        fv[va] += wq * sec.mass * hm[a];
                        fw[wa] += wq * sec.mass * hm[a];
                    }
                    for b in 0..4 {
                        let (va, vb, wa, wb) = (dofs[a], dofs[b], dofs[4 + a], dofs[4 + b]);
                        let nn = wq * hm[a] * hm[b];
                        let d1 = wq * h1[a] * h1[b];
                        let d2 = wq * h2[a] * h2[b];
                        add(&mut m, va, vb, sec.mass * nn);
                        add(&mut m, wa, wb, sec.mass * nn);
                        // Coriolis of a coned beam, as the blade's (§2).
                        add(&mut gy, va, wb, -2.0 * sb * sec.mass * nn);
                        add(&mut gy, wb, va, 2.0 * sb * sec.mass * nn);
                        add(&mut k, va, vb, sec.e[0] * d2 + tens * d1 - w2 * sec.mass * nn);
                        add(&mut k, wa, wb, sec.e[2] * d2 + tens * d1 - w2 * sb * sb * sec.mass * nn);
                        add(&mut k, va, wb, sec.e[1] * d2);
                        add(&mut k, wb, va, sec.e[1] * d2);
                    }
                }
                for a in 0..3 {
                    for b in 0..3 {
                        let (pa, pb) = (dofs[8 + a], dofs[8 + b]);
                        add(&mut m, pa, pb, wq * sec.ip * lq[a] * lq[b]);
                        add(&mut k, pa, pb, wq * (sec.gj * l1[a] * l1[b] + w2 * sec.prop * lq[a] * lq[b]));
                    }
                }
            }
        }
        Fe { m, g: gy, k, ni: n_int, first_moments: [fv, fw], mass: total }
    }

    /// The static condensation on `(v₀, ξ, w₀, β, φ₀)` of the beam with
    /// mass at `load` (`t0` its tension share), with `refine` times the
    /// elements: the convergence study of the tests. An error when its
    /// interior is not stable.
    pub fn condensed_with(&self, load: &Load, refine: usize) -> crate::error::Result<[[f64; 5]; 5]> {
        let r = self.reduce("flexbeam", load, refine.max(1));
        match r.attached.error {
            Some(e) => Err(e),
            None => Ok(r.static_stiffness),
        }
    }

    /// The reduction at `load` (`refine` multiplies the element count: the
    /// convergence study of the tests).
    pub(super) fn reduce(&self, part: &str, load: &Load, refine: usize) -> Reduction {
        let Fe { m, g, k, ni, first_moments: [fv, fw], mass: total_mass } = self.fe_matrices(load, refine);
        let fail = |why: String| Reduction {
            static_stiffness: [[0.0; 5]; 5],
            attached: Attached {
                source: part.into(),
                names: vec![],
                mass: Mat::zeros(5, 5),
                damping: Mat::zeros(5, 5),
                stiffness: Mat::zeros(5, 5),
                first_moments: [vec![0.0; 5], vec![0.0; 5]],
                total_mass: 0.0,
                error: Some(Error::Numerical(format!("{part}: {why}"))),
            },
        };
        // Family of a DOF: interior nodes (v, v', w, w', φ) then mid-nodes (φ).
        // ni = 6 n_el − 5: 5 (n_el − 1) node DOFs, then n_el mid-nodes.
        let node_dofs = 5 * (ni.div_ceil(6) - 1);
        let family = |r: usize| if r < node_dofs { [0, 0, 1, 1, 2][r % 5] } else { 2 };
        let n = ni + 5;
        // T = [[Ψ, Φ], [I, 0]], Φ mass-normalized; bending (v, w) and torsion
        // share no term, so each group is reduced on its own.
        let mut psi = Mat::<f64>::zeros(ni, 5);
        let mut modes: Vec<(usize, Vec<(usize, f64)>)> = vec![];
        for torsion in [false, true] {
            let idx: Vec<usize> = (0..ni).filter(|&r| (family(r) == 2) == torsion).collect();
            let ng = idx.len();
            let kg = Mat::<f64>::from_fn(ng, ng, |i, j| k[(idx[i], idx[j])]);
            let Ok(llt) = kg.llt(Side::Lower) else {
                // The propeller moment Ω²(i_zz − i_yy) cos 2θ softens the
                // beam's torsion where its flap inertia exceeds its lag
                // inertia: name that input (a flat beam has i_yy < i_zz).
                if torsion {
                    if let Some(i) = (0..self.span.len()).find(|&i| self.i_yy.at(i) > self.i_zz.at(i)) {
                        let mut r = fail(String::new());
                        r.attached.error = Some(Error::invalid(
                            format!("{part}.i_yy"),
                            self.i_yy.at(i),
                            format!(
                                "at most i_zz = {} at station {i}: with the flap inertia above the lag inertia the propeller moment makes the beam, clamped at both ends, unstable in torsion at this speed",
                                self.i_zz.at(i)
                            ),
                        ));
                        return r;
                    }
                }
                return fail("the flexbeam clamped at both ends is not stable at this speed (its interior stiffness is not positive definite)".into());
            };
            // Static shapes Ψ = −K_II⁻¹ K_IB.
            let kgb = Mat::<f64>::from_fn(ng, 5, |i, j| k[(idx[i], ni + j)]);
            let pg = llt.solve(&kgb);
            for (i, &r) in idx.iter().enumerate() {
                for c in 0..5 {
                    psi[(r, c)] = -pg[(i, c)];
                }
            }
            let want: usize = if torsion { self.modes[2] } else { self.modes[0] + self.modes[1] };
            let mg = Mat::<f64>::from_fn(ng, ng, |i, j| m[(idx[i], idx[j])]);
            if want == 0 || mg.norm_max() == 0.0 {
                continue;
            }
            // Fixed-interface modes: K φ = ω² M φ as L⁻¹ M L⁻ᵀ y = y/ω² (M may
            // be singular where a family has no inertia): two triangular solves.
            let l = llt.L();
            let mut x = mg.clone();
            faer::linalg::triangular_solve::solve_lower_triangular_in_place(l, x.as_mut(), faer::Par::Seq);
            let mut c = x.transpose().to_owned();
            faer::linalg::triangular_solve::solve_lower_triangular_in_place(l, c.as_mut(), faer::Par::Seq);
            let c = Mat::<f64>::from_fn(ng, ng, |i, j| 0.5 * (c[(i, j)] + c[(j, i)]));
            let Ok(evd) = c.self_adjoint_eigen(Side::Lower) else {
                return fail("its fixed-interface eigen-problem did not converge".into());
            };
            let (mu, y) = (evd.S().column_vector(), evd.U());
            let top = (0..ng).map(|i| mu[i]).fold(0.0f64, f64::max);
            // Largest μ first: the lowest frequencies.
            let mut order: Vec<usize> = (0..ng).filter(|&j| mu[j] > 1e-14 * top).collect();
            order.sort_by(|&a, &b| mu[b].total_cmp(&mu[a]));
            let mut counts = [0usize; 3];
            for j in order {
                // φ = L⁻ᵀ y has φᵀ K φ = 1: scaled to φᵀ M φ = 1.
                let mut phi = y.col(j).to_owned();
                faer::linalg::triangular_solve::solve_upper_triangular_in_place(
                    l.transpose(),
                    phi.as_mat_mut(),
                    faer::Par::Seq,
                );
                let mphi = &mg * &phi;
                let mut share = [0.0f64; 3];
                for i in 0..ng {
                    share[family(idx[i])] += phi[i] * mphi[i];
                }
                let f = (0..3).max_by(|&a, &b| share[a].total_cmp(&share[b])).unwrap_or(0);
                if counts[f] < self.modes[f] {
                    counts[f] += 1;
                    let scale = 1.0 / mu[j].sqrt();
                    modes.push((f, idx.iter().zip(phi.iter()).map(|(&r, &v)| (r, v * scale)).collect()));
                }
                if counts.iter().sum::<usize>() == want {
                    break;
                }
            }
        }
        let nm = modes.len();
        let mut t = Mat::<f64>::zeros(n, 5 + nm);
        for r in 0..ni {
            for c in 0..5 {
                t[(r, c)] = psi[(r, c)];
            }
        }
        for c in 0..5 {
            t[(ni + c, c)] = 1.0;
        }
        const FAMILY: [&str; 3] = ["lag", "flap", "torsion"];
        let mut names = vec![];
        let mut seen = [0usize; 3];
        modes.sort_by_key(|x| x.0);
        for (c, (f, phi)) in modes.iter().enumerate() {
            for &(r, v) in phi {
                t[(r, 5 + c)] = v;
            }
            seen[*f] += 1;
            names.push(format!("{part}.{} {}", FAMILY[*f], seen[*f]));
        }
        let tt = t.transpose();
        let sym = |x: Mat<f64>| Mat::<f64>::from_fn(x.nrows(), x.ncols(), |i, j| 0.5 * (x[(i, j)] + x[(j, i)]));
        let mr = sym(tt * &m * &t);
        let kr = sym(tt * &k * &t);
        let gr = tt * &g * &t;
        let mut static_stiffness = [[0.0; 5]; 5];
        for i in 0..5 {
            for j in 0..5 {
                static_stiffness[i][j] = kr[(i, j)];
            }
        }
        // Own-coordinate stiffness: Φᵀ K_II Φ (the coupling to the static
        // shapes vanishes: K_II Ψ + K_IB = 0).
        let stiffness = Mat::<f64>::from_fn(5 + nm, 5 + nm, |i, j| if i >= 5 && j >= 5 { kr[(i, j)] } else { 0.0 });
        let damping = Mat::<f64>::from_fn(5 + nm, 5 + nm, |i, j| load.omega * gr[(i, j)]);
        // First moments: Tᵀ f, f_i = ∫ m N_i ds on the v and w DOFs.
        let first = |f: &[f64]| -> Vec<f64> { (0..5 + nm).map(|c| (0..n).map(|r| t[(r, c)] * f[r]).sum()).collect() };
        let first_moments = [first(&fv), first(&fw)];
        Reduction {
            static_stiffness,
            attached: Attached {
                source: part.into(),
                names,
                mass: mr,
                damping,
                stiffness,
                first_moments,
                total_mass,
                error: None,
            },
        }
    }
}
