//! Rigid limits of finite rates (docs/theory.md §3, "Rigid limits"): a
//! stiffness far above what the blade's own modes can resolve acts as the
//! constraint it tends to, and a damper far above critical as a lock, so a
//! large finite value gives the answer its limit gives instead of a
//! spectrum drowned in round-off.
//!
//! The scale is the blade's: a rate on row `g` acting on the rigid root
//! mass `A_rr` (the 5×5 root block of the blade's mass matrix) has the
//! frequency `ω_k² = k gᵀA_rr⁻¹g` (a damper the rate `c gᵀA_rr⁻¹g`). Above
//! [`RigidLimit::STIFFNESS_RATIO`] times `ω_ref²` (the blade's highest
//! retained frequency, or the rotor speed if higher) the spring's
//! flexibility changes the resolved modes by less than about
//! `(ω/ω_ref)²/ratio` (1e-9 for the low modes), while keeping it as a
//! penalty would cost `ε ω_k²/ω²` in round-off: the constraint is the more
//! accurate answer.

use super::{RootRows, Wrt};

/// The blade's scale for rigid limits at one operating point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidLimit {
    /// `A_rr⁻¹`: the inverse of the blade's rigid root-mode mass block over
    /// `(v₀, ξ, w₀, β, φ₀)` (1/kg, 1/(kg·m), 1/(kg·m²)).
    pub mobility: [[f64; 5]; 5],
    /// The reference frequency `ω_ref` (rad/s).
    pub omega_ref: f64,
}

/// A block's rigid directions (constraint rows) and its remaining stiffness.
pub type Split = (Vec<[f64; 5]>, [[f64; 5]; 5]);

impl RigidLimit {
    /// `ω_k²/ω_ref²` above which a finite stiffness is its constraint.
    pub const STIFFNESS_RATIO: f64 = 1e5;
    /// `c gᵀA_rr⁻¹g / ω_ref` above which a damper locks its row.
    pub const DAMPING_RATIO: f64 = 1e3;

    /// From the root block `a_rr` of the blade's mass matrix and `ω_ref`;
    /// `None` when the block is not positive definite or `ω_ref` is not
    /// positive (no scale: every rate is kept as it is).
    pub fn new(a_rr: [[f64; 5]; 5], omega_ref: f64) -> Option<RigidLimit> {
        if !(omega_ref > 0.0 && omega_ref.is_finite()) {
            return None;
        }
        let mobility = invert_spd(a_rr)?;
        Some(RigidLimit { mobility, omega_ref })
    }

    /// `gᵀA_rr⁻¹g`.
    pub fn mobility_of(&self, g: &[f64; 5]) -> f64 {
        let mut s = 0.0;
        for i in 0..5 {
            for j in 0..5 {
                s += g[i] * self.mobility[i][j] * g[j];
            }
        }
        s
    }

    /// Whether a stiffness `k` on row `g` is above the rigid limit.
    pub fn is_rigid(&self, g: &[f64; 5], k: f64) -> bool {
        k.is_infinite() || k * self.mobility_of(g) > Self::STIFFNESS_RATIO * self.omega_ref * self.omega_ref
    }

    /// Whether a damper `c` on row `g` locks it.
    pub fn locks(&self, g: &[f64; 5], c: f64) -> bool {
        c * self.mobility_of(g) > Self::DAMPING_RATIO * self.omega_ref
    }

    /// The rigid directions of a symmetric 5×5 stiffness block and what
    /// remains of it: the eigen-decomposition of `A_rr^{-½}`-scaled `K`
    /// (`M^{½} K M^{½} y = ω² y`, `M = A_rr⁻¹`), each direction with
    /// `ω² > STIFFNESS_RATIO ω_ref²` a constraint row `r = M^{-½} y`, the
    /// others `Σ ω² r rᵀ` (those above the decomposition's round-off,
    /// `1e-13` of the largest: a rigid part's other directions are only as
    /// accurate as that, which is why rank-one parts keep their rows
    /// exactly, `RootRows::add_element`). `None` when no direction is
    /// rigid.
    pub fn split(&self, k: &[[f64; 5]; 5]) -> Option<Split> {
        let half = sqrt_spd(self.mobility)?;
        let inv_half = invert_spd(half)?;
        let scaled = mul3(&half, k, &half);
        let (w2, y) = jacobi(scaled);
        let limit = Self::STIFFNESS_RATIO * self.omega_ref * self.omega_ref;
        if w2.iter().all(|&x| !(x > limit)) {
            return None;
        }
        // The decomposition's absolute round-off is ε times the largest
        // eigenvalue: below that a direction carries no stiffness.
        let noise = 1e-13 * w2.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
        let mut rows = vec![];
        let mut rest = [[0.0; 5]; 5];
        for c in 0..5 {
            let r: [f64; 5] = std::array::from_fn(|i| (0..5).map(|j| inv_half[i][j] * y[j][c]).sum());
            if w2[c] > limit {
                rows.push(r);
            } else if w2[c] > noise {
                for i in 0..5 {
                    for j in 0..5 {
                        rest[i][j] += w2[c] * r[i] * r[j];
                    }
                }
            }
        }
        Some((rows, rest))
    }
}

/// Positions beyond this many blade radii from the attachment are refused.
pub const POSITION_RANGE: f64 = 100.0;
/// Root hardware heavier than this many blades is refused (kg per kg).
pub const MASS_RANGE: f64 = 1e3;

impl super::Retention {
    /// Checks the retention against the blade it holds: a flexbeam ends at
    /// the attachment ([`super::Retention::check_attachment`]); every
    /// position (a design parameter in m) lies within [`POSITION_RANGE`]
    /// blade radii; a root mass is
    /// at most [`MASS_RANGE`] times the blade's mass and its inertias that
    /// times the blade's `m R²` (docs/theory.md §3, "Rigid limits": beyond
    /// these no limit is meant, so they are errors naming the usable range).
    pub fn check_blade(&self, blade: &crate::Blade) -> crate::Result<()> {
        self.check_attachment(blade.attachment())?;
        let (r, m) = (blade.radius(), blade.total_mass());
        for p in self.parts() {
            // Each design parameter's unit, as its element declares it.
            let unit = |n: &str| p.kind.declared().iter().find(|d| d.design.contains(&n)).map_or("", |d| d.unit);
            for (n, v) in p.kind.element().params() {
                let limit = if unit(n) == "m" {
                    Some((
                        POSITION_RANGE * r,
                        format!("a position within {POSITION_RANGE} blade radii ({:.6e} m)", POSITION_RANGE * r),
                    ))
                } else if n == "mass" {
                    Some((
                        MASS_RANGE * m,
                        format!("a root mass up to {MASS_RANGE} blade masses ({:.6e} kg)", MASS_RANGE * m),
                    ))
                } else if unit(n) == "kg·m²" {
                    let i = MASS_RANGE * m * r * r;
                    Some((i, format!("a root inertia up to {MASS_RANGE} times the blade's m R² ({i:.6e} kg·m²)")))
                } else {
                    None
                };
                if let Some((lim, what)) = limit {
                    if !(v.abs() <= lim) {
                        let key = super::names::input_key(p, n);
                        return Err(crate::Error::invalid(super::Field(&p.name, key), v, what));
                    }
                }
            }
        }
        Ok(())
    }
}

impl RootRows {
    /// Adds a part's symmetric 5×5 stiffness block: as it is, or, where
    /// some direction is above the rigid limit ([`RigidLimit::split`]),
    /// those directions as constraint rows and the rest as stiffness.
    pub(crate) fn add_block(&mut self, name: impl std::fmt::Display, k: &[[f64; 5]; 5]) {
        if let Some((rigid, rest)) = self.limit.as_ref().and_then(|l| l.split(k)) {
            for r in rigid {
                self.constraints.push(r);
                self.constraint_sources.push(name.to_string());
            }
            self.rigid_parts.push(name.to_string());
            for i in 0..5 {
                for j in 0..5 {
                    self.stiffness[i][j] += rest[i][j];
                }
            }
            return;
        }
        for i in 0..5 {
            for j in 0..5 {
                self.stiffness[i][j] += k[i][j];
            }
        }
    }

    /// Whether a rate `k` or a damper `c` on row `g` is above the rigid
    /// limit (an infinite `k` always is).
    pub(crate) fn is_rigid(&self, g: &[f64; 5], k: f64, c: f64) -> bool {
        k.is_infinite() || self.limit.as_ref().is_some_and(|l| l.is_rigid(g, k) || (c != 0.0 && l.locks(g, c)))
    }
}

/// The reason a block part's rates have no derivative once a direction of
/// it acts as a constraint.
pub(crate) fn block_rate_undefined(part: &str, wrt: Wrt<'_>) -> String {
    match wrt {
        Wrt::Param(p) => format!(
            "{part}.{p}: the part is above the rigid limit (docs/theory.md §3, \"Rigid limits\"), so it acts as a constraint and its rates have no derivative"
        ),
        Wrt::Tension => format!(
            "{part}: above the rigid limit (docs/theory.md §3, \"Rigid limits\"): its tension rate has no derivative"
        ),
    }
}

fn mul3(a: &[[f64; 5]; 5], b: &[[f64; 5]; 5], c: &[[f64; 5]; 5]) -> [[f64; 5]; 5] {
    let ab: [[f64; 5]; 5] = std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| a[i][k] * b[k][j]).sum()));
    let mut out: [[f64; 5]; 5] =
        std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| ab[i][k] * c[k][j]).sum()));
    for i in 0..5 {
        for j in 0..i {
            let s = 0.5 * (out[i][j] + out[j][i]);
            out[i][j] = s;
            out[j][i] = s;
        }
    }
    out
}

/// Cyclic Jacobi eigen-decomposition of a symmetric 5×5 matrix:
/// eigenvalues and eigenvectors (columns). Jacobi rotations never mix
/// uncoupled blocks, so a block-diagonal matrix keeps each block's relative
/// accuracy whatever the scale of the others.
pub(crate) fn jacobi(mut a: [[f64; 5]; 5]) -> ([f64; 5], [[f64; 5]; 5]) {
    let mut v = [[0.0; 5]; 5];
    for (i, row) in v.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for _sweep in 0..60 {
        let mut off = 0.0;
        for i in 0..5 {
            for j in i + 1..5 {
                off += a[i][j] * a[i][j];
            }
        }
        if off == 0.0 {
            break;
        }
        for p in 0..5 {
            for q in p + 1..5 {
                let apq = a[p][q];
                if apq == 0.0 || apq.abs() <= 1e-300 {
                    continue;
                }
                // Negligible against both diagonals: set to zero.
                if apq.abs() <= f64::EPSILON * 1e-3 * (a[p][p].abs().min(a[q][q].abs())) {
                    a[p][q] = 0.0;
                    a[q][p] = 0.0;
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * apq);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for k in 0..5 {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..5 {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vkp, vkq) = (row[p], row[q]);
                    row[p] = c * vkp - s * vkq;
                    row[q] = s * vkp + c * vkq;
                }
            }
        }
    }
    (std::array::from_fn(|i| a[i][i]), v)
}

/// `M^{½}` of a symmetric positive-definite 5×5 matrix.
fn sqrt_spd(m: [[f64; 5]; 5]) -> Option<[[f64; 5]; 5]> {
    let (w, v) = jacobi(m);
    if w.iter().any(|&x| !(x > 0.0)) {
        return None;
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| v[i][k] * w[k].sqrt() * v[j][k]).sum())))
}

/// The inverse of a symmetric positive-definite 5×5 matrix (by its
/// eigen-decomposition), `None` when it is not.
fn invert_spd(m: [[f64; 5]; 5]) -> Option<[[f64; 5]; 5]> {
    let (w, v) = jacobi(m);
    let top = w.iter().fold(0.0f64, |a, &b| a.max(b));
    if w.iter().any(|&x| !(x > 1e-14 * top)) {
        return None;
    }
    Some(std::array::from_fn(|i| std::array::from_fn(|j| (0..5).map(|k| v[i][k] * v[j][k] / w[k]).sum())))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn jacobi_reconstructs_and_keeps_uncoupled_blocks_exact() {
        // A block-diagonal matrix with blocks 1e30 and 1 apart: the small
        // block's eigenvalues keep full relative accuracy (closed form of a
        // 2×2: (a + d)/2 ± √(((a − d)/2)² + b²)).
        let mut m = [[0.0; 5]; 5];
        m[0][0] = 1e30;
        m[0][1] = 3e29;
        m[1][0] = 3e29;
        m[1][1] = 2e30;
        m[2][2] = 2.0;
        m[2][3] = 0.5;
        m[3][2] = 0.5;
        m[3][3] = 1.0;
        m[4][4] = 7.0;
        let (w, v) = jacobi(m);
        let mut small: Vec<f64> = w.iter().copied().filter(|x| x.abs() < 1e3).collect();
        small.sort_by(f64::total_cmp);
        let r = (0.25f64 + 0.25).sqrt();
        let want = [1.5 - r, 1.5 + r, 7.0];
        for (a, b) in small.iter().zip(want) {
            assert!((a / b - 1.0).abs() < 1e-14, "{a} vs {b}");
        }
        // V diag(w) Vᵀ = M, relative to each entry's block.
        for i in 2..5 {
            for j in 2..5 {
                let got: f64 = (0..5).map(|k| v[i][k] * w[k] * v[j][k]).sum();
                assert!((got - m[i][j]).abs() < 1e-14 * 7.0, "{i},{j}: {got} vs {}", m[i][j]);
            }
        }
    }

    #[test]
    fn split_of_a_rank_one_spring_is_its_row() {
        // k g gᵀ with k far above the limit: one constraint row parallel to
        // g and no remaining stiffness (the limit k → ∞ of a point spring).
        let a_rr = [
            [10.0, 20.0, 0.0, 0.0, 0.0],
            [20.0, 60.0, 0.0, 0.0, 0.0],
            [0.0, 0.0, 10.0, 20.0, 0.0],
            [0.0, 0.0, 20.0, 60.0, 0.0],
            [0.0, 0.0, 0.0, 0.0, 0.5],
        ];
        let l = RigidLimit::new(a_rr, 100.0).unwrap();
        let g = [0.0, 0.0, 1.0, 0.3, 0.17];
        let k = 1e20;
        let block: [[f64; 5]; 5] = std::array::from_fn(|i| std::array::from_fn(|j| k * g[i] * g[j]));
        let (rows, rest) = l.split(&block).unwrap();
        assert_eq!(rows.len(), 1);
        let r = rows[0];
        let (rn, gn) = (r.iter().map(|x| x * x).sum::<f64>().sqrt(), g.iter().map(|x| x * x).sum::<f64>().sqrt());
        let cos = r.iter().zip(&g).map(|(a, b)| a * b).sum::<f64>() / (rn * gn);
        assert!((cos.abs() - 1.0).abs() < 1e-12, "{cos}");
        assert!(rest.iter().flatten().all(|&x| x == 0.0), "{rest:?}");
        // Below the limit: kept as it is.
        let soft: [[f64; 5]; 5] = std::array::from_fn(|i| std::array::from_fn(|j| 1e3 * g[i] * g[j]));
        assert!(l.split(&soft).is_none());
    }
}
