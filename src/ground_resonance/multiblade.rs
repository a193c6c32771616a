//! Multiblade coordinates: the fixed-frame groups of `N` identical blades on
//! the hub, assembled and solved at one rotor speed.

use std::fmt;

use faer::{c64, Mat};

use super::hub::hub_locked;
use super::{BladeModel, Hub};
use crate::analysis::assign;
use crate::eigen;
use crate::error::{Error, Result};
use crate::modes::fixed;

/// The name of a fixed-frame mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GrKind {
    /// Cyclic lag mode at `|ω − Ω|` in the fixed frame (couples with the hub).
    RegressingLag,
    /// Cyclic lag mode at `ω + Ω` in the fixed frame (couples with the hub).
    ProgressingLag,
    /// Hub mode in `x`.
    HubX,
    /// Hub mode in `y`.
    HubY,
    /// All blades lagging in phase (no hub force).
    CollectiveLag,
    /// A multiblade group that exerts no in-plane hub force (differential,
    /// and the cyclic groups of harmonic 2 and above).
    ReactionlessLag,
}

impl GrKind {
    /// The name: "regressing lag", "progressing lag", "hub x", "hub y",
    /// "collective lag", "reactionless lag".
    pub fn name(self) -> &'static str {
        match self {
            GrKind::RegressingLag => "regressing lag",
            GrKind::ProgressingLag => "progressing lag",
            GrKind::HubX => "hub x",
            GrKind::HubY => "hub y",
            GrKind::CollectiveLag => "collective lag",
            GrKind::ReactionlessLag => "reactionless lag",
        }
    }
}

impl fmt::Display for GrKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// The share of the largest in-plane first moment above which a flap or
/// torsion blade mode counts as lag motion in [`GrModes::least_damped`]:
/// at a veer the partner carries about half (56 % on the bearingless
/// example at 240 rpm), away from it a few per cent.
pub const LAG_LIKE: f64 = 0.25;

/// A multiblade group's candidate names: `(kind, blade mode (1-based, 0 for
/// the hub), harmonic, label)`.
pub(super) type Name = (GrKind, usize, usize, String);

/// One multiblade group of the fixed-frame equations `M ẍ + D ẋ + K x = 0`.
#[derive(Debug, Clone)]
pub(super) struct Group {
    /// Multiblade harmonic: 0 collective, 1 the hub-coupled cyclic group,
    /// `n ≥ 2` cyclic, `N/2` differential (`differential = true`).
    pub(super) harmonic: usize,
    pub(super) differential: bool,
    pub(super) m: Mat<f64>,
    pub(super) d: Mat<f64>,
    pub(super) k: Mat<f64>,
    pub(super) names: Vec<Name>,
}

/// A fixed-frame mode.
#[derive(Debug, Clone)]
pub struct GrMode {
    /// Eigenvalue `λ = σ + iω` (`ω ≥ 0`; 0 for a real root).
    pub eigenvalue: c64,
    /// Its name.
    pub kind: GrKind,
    /// The blade mode it belongs to (1-based), 0 for a hub mode.
    pub blade_mode: usize,
    /// Multiblade harmonic of its group (0 collective, 1 cyclic coupled to
    /// the hub, 2… cyclic, `N/2` differential).
    pub harmonic: usize,
    /// Unique name within the result where the kind alone repeats (several
    /// blade modes, higher harmonics).
    pub label: String,
    /// Kinetic-energy shares over its group's names (for tracking).
    pub(super) shares: Vec<f64>,
    /// Index of its group and the eigenvector in the group's coordinates.
    pub(super) group: usize,
    pub(super) vector: Vec<c64>,
}

impl GrMode {
    /// Frequency `Im λ` (rad/s): the damped frequency in the fixed frame.
    pub fn frequency(&self) -> f64 {
        self.eigenvalue.im
    }
    /// Damping ratio `−Re λ / |λ|` (±1 on a real root, 0 on a zero root).
    pub fn damping_ratio(&self) -> f64 {
        let r = self.eigenvalue.norm();
        if r > 0.0 {
            -self.eigenvalue.re / r
        } else {
            0.0
        }
    }
    /// Real part `Re λ` (1/s): the growth rate (> 0 unstable).
    pub fn real_part(&self) -> f64 {
        self.eigenvalue.re
    }
}

/// Fixed-frame modes at one speed.
#[derive(Debug, Clone)]
pub struct GrModes {
    /// Rotor speed (rpm).
    pub rpm: f64,
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Modes, by frequency (real roots first).
    pub modes: Vec<GrMode>,
    /// Stability tolerance on `Re λ` (1/s): `1e-9` of the largest `|λ|` (or
    /// of `Ω`), so the neutral modes of an undamped system count as stable.
    pub tolerance: f64,
    /// The blade model the modes were built from.
    pub blade: BladeModel,
    pub(super) groups: Vec<Group>,
}

impl GrModes {
    /// `Im λ` of each mode (rad/s).
    pub fn frequency(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency()).collect()
    }
    /// Damping ratio of each mode.
    pub fn damping_ratio(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.damping_ratio()).collect()
    }
    /// `Re λ` of each mode (1/s).
    pub fn real_part(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.real_part()).collect()
    }
    /// Whether each mode is stable: `Re λ ≤` [`GrModes::tolerance`].
    pub fn stable(&self) -> Vec<bool> {
        self.modes.iter().map(|m| m.real_part() <= self.tolerance).collect()
    }
    /// The largest `Re λ` (1/s).
    pub fn max_real_part(&self) -> f64 {
        self.modes.iter().map(|m| m.real_part()).fold(f64::NEG_INFINITY, f64::max)
    }
    /// The least damping ratio and the mode that has it, of the modes
    /// ground resonance is about and of any unstable one: the hub's, and
    /// those of blade modes with lag motion (a lag mode, or one carrying at
    /// least [`LAG_LIKE`] of the largest in-plane first moment, as a veer's
    /// partner does). A flap or torsion blade mode kept for a small coupling
    /// (docs/theory.md §7, "Blade modes") keeps its own structural damping,
    /// which no lag damper sets.
    pub fn least_damped(&self) -> Option<(f64, &GrMode)> {
        let b = &self.blade;
        let p = |j: usize| b.s_t[j] * b.s_t[j] + b.s_r[j] * b.s_r[j];
        let top = (0..b.len()).map(p).fold(0.0, f64::max);
        let lag = |m: &GrMode| {
            let j = m.blade_mode.wrapping_sub(1);
            m.blade_mode == 0 || b.names.get(j).is_none_or(|n| n.starts_with("lag")) || p(j) >= LAG_LIKE * top
        };
        self.modes
            .iter()
            .map(|m| (m.damping_ratio(), m))
            .filter(|(_, m)| lag(m) || m.real_part() > self.tolerance)
            .min_by(|a, b| a.0.total_cmp(&b.0))
    }
    /// A printable table.
    pub fn table(&self) -> String {
        let mut s = format!("rotor speed {:.2} rad/s ({:.1} rpm), fixed frame\n", self.omega, self.rpm);
        s.push_str(" #  mode                        freq (rad/s)  damping ratio   Re λ (1/s)  stable\n");
        for (i, m) in self.modes.iter().enumerate() {
            s.push_str(&format!(
                "{:2}  {:<27} {:12.4} {:>14} {:>12}  {}\n",
                i + 1,
                m.label,
                m.frequency(),
                fixed(m.damping_ratio(), 6),
                fixed(m.real_part(), 5),
                if m.real_part() <= self.tolerance { "yes" } else { "NO" }
            ));
        }
        s
    }
}

/// The fixed-frame modes of `n_blades` copies of `model` on `hub` (docs/theory.md
/// §7): the multiblade groups assembled and each solved as a quadratic
/// eigenproblem. `rpm` is recorded; the rotor speed is `model.omega`.
pub fn fixed_frame(model: &BladeModel, hub: &Hub, n_blades: usize, rpm: f64) -> Result<GrModes> {
    if n_blades < 3 {
        return Err(Error::invalid("blades", n_blades, "at least 3"));
    }
    hub.check()?;
    let groups = assemble_groups(model, hub, n_blades);
    let omega = model.omega;
    let mut modes = vec![];
    let mut scale = omega;
    for (gi, g) in groups.iter().enumerate() {
        let spec = eigen::quadratic(&g.m, &g.d, &g.k, true)?;
        let mut kept = vec![];
        for (k, &l) in spec.lambda.iter().enumerate() {
            scale = scale.max(l.norm());
            if l.im >= 0.0 {
                let v: Vec<c64> = spec.vectors.col_as_slice(k).to_vec();
                kept.push((l, v));
            }
        }
        // Energy shares over the group's names, then a one-to-one naming
        // (real roots may share a name: a real pair is one mode).
        let shares: Vec<Vec<f64>> = kept.iter().map(|(l, v)| group_shares(g, model, n_blades, omega, *l, v)).collect();
        let nn = g.names.len();
        let cost: Vec<Vec<f64>> = kept
            .iter()
            .zip(&shares)
            .map(|((l, _), s)| {
                // Where two modes share their character equally (the two
                // roots of an undamped coalescence), the less stable one is
                // named after the blade: a 1e-6 bias by damping ratio.
                let zeta = if l.norm() > 0.0 { -l.re / l.norm() } else { 0.0 };
                (0..2 * nn)
                    .map(|c| {
                        let repeat = if c >= nn && l.im != 0.0 { 1.0 } else { 0.0 };
                        let blade = if g.names[c % nn].1 > 0 { 1e-6 * zeta } else { 0.0 };
                        -s[c % nn] + repeat + blade
                    })
                    .collect()
            })
            .collect();
        let names = assign(&cost);
        for ((l, v), (s, c)) in kept.into_iter().zip(shares.into_iter().zip(names)) {
            let (kind, bm, h, label) = g.names[c % nn].clone();
            modes.push(GrMode {
                eigenvalue: l,
                kind,
                blade_mode: bm,
                harmonic: h,
                label,
                shares: s,
                group: gi,
                vector: v,
            });
        }
    }
    // Static (zero) roots, as in §5: |λ| below √ε of the largest root (a
    // free mode's double zero root splits by about that in floating point).
    let zero = f64::EPSILON.sqrt() * scale;
    for m in &mut modes {
        if m.eigenvalue.norm() < zero {
            m.eigenvalue = c64::new(0.0, 0.0);
        }
    }
    modes.sort_by(|a, b| a.eigenvalue.im.total_cmp(&b.eigenvalue.im).then(a.eigenvalue.re.total_cmp(&b.eigenvalue.re)));
    Ok(GrModes { rpm, omega, modes, tolerance: 1e-9 * scale, blade: model.clone(), groups })
}

/// Kinetic-energy shares of a group's eigenvector over the group's names.
/// A cyclic blade coordinate's motion `(a, b)` (cosine, sine amplitudes)
/// splits into rotating-frame components at `ω − nΩ` (weight `|a + ib|²`)
/// and `ω + nΩ` (weight `|a − ib|²`); it is progressing when the first
/// dominates and `ω > nΩ`, regressing otherwise.
fn group_shares(g: &Group, model: &BladeModel, n_blades: usize, omega: f64, l: c64, v: &[c64]) -> Vec<f64> {
    let m = model.len();
    let w = l.im;
    let mut s = vec![0.0; g.names.len()];
    let diag = |j: usize| model.mass[(j, j)];
    if g.harmonic == 0 || g.differential {
        for j in 0..m {
            s[j] = diag(j) * v[j].norm_sqr();
        }
    } else {
        // The hub's DOFs lead the hub-coupled group (none held: x, y).
        let off = g.names.iter().take_while(|n| matches!(n.0, GrKind::HubX | GrKind::HubY)).count();
        for i in 0..off {
            s[i] = g.m[(i, i)] * v[i].norm_sqr();
        }
        let h = 0.5 * n_blades as f64;
        let nomega = g.harmonic as f64 * omega;
        for j in 0..m {
            let (a, b) = (v[off + j], v[off + m + j]);
            let i = c64::new(0.0, 1.0);
            let fwd = (a + i * b).norm_sqr();
            let bwd = (a - i * b).norm_sqr();
            let e = h * diag(j) * (a.norm_sqr() + b.norm_sqr());
            let wf = if fwd + bwd > 0.0 { fwd / (fwd + bwd) } else { 0.5 };
            let (reg, prog) = if w > nomega { (e * (1.0 - wf), e * wf) } else { (e, 0.0) };
            s[off + j] = reg;
            s[off + m + j] = prog;
        }
    }
    let tot: f64 = s.iter().sum();
    if tot > 0.0 {
        s.iter_mut().for_each(|x| *x /= tot);
    }
    s
}

/// The multiblade groups: the hub-coupled cyclic group first (DOFs `x, y,
/// q_1c, q_1s`; a held hub direction left out), then collective, the cyclic groups `n = 2 … (N−1)/2`, and
/// the differential group for even `N`.
fn assemble_groups(model: &BladeModel, hub: &Hub, n_blades: usize) -> Vec<Group> {
    let m = model.len();
    let om = model.omega;
    let h = 0.5 * n_blades as f64;
    let nb = n_blades as f64 * model.blade_mass;
    let (mb, db, kb) = (&model.mass, &model.damping, &model.stiffness);
    // What blade mode `j` is in the names: "lag" (numbered when there are
    // several), or the blade solve's name of a flap or torsion mode kept
    // below a lag mode ("flap 1").
    let is_lag = |j: usize| model.names.get(j).is_none_or(|n| n.starts_with("lag"));
    let n_lag = (0..m).filter(|&j| is_lag(j)).count();
    let what = |j: usize| -> String {
        if !is_lag(j) {
            model.names[j].clone()
        } else if n_lag > 1 {
            format!("lag {}", (0..=j).filter(|&i| is_lag(i)).count())
        } else {
            "lag".into()
        }
    };
    let mut groups = vec![];
    // Cyclic block of harmonic n (scaled by h), offset `off` in a size×size matrix.
    let cyclic = |mm: &mut Mat<f64>, dd: &mut Mat<f64>, kk: &mut Mat<f64>, off: usize, n: f64| {
        let w = n * om;
        for i in 0..m {
            for j in 0..m {
                let (c, s) = (off + i, off + m + i);
                let (cj, sj) = (off + j, off + m + j);
                mm[(c, cj)] = h * mb[(i, j)];
                mm[(s, sj)] = h * mb[(i, j)];
                dd[(c, cj)] = h * db[(i, j)];
                dd[(s, sj)] = h * db[(i, j)];
                dd[(c, sj)] = 2.0 * w * h * mb[(i, j)];
                dd[(s, cj)] = -2.0 * w * h * mb[(i, j)];
                let kc = h * (kb[(i, j)] - w * w * mb[(i, j)]);
                kk[(c, cj)] = kc;
                kk[(s, sj)] = kc;
                kk[(c, sj)] = w * h * db[(i, j)];
                kk[(s, cj)] = -w * h * db[(i, j)];
            }
        }
    };
    // Hub-coupled group.
    let size = 2 + 2 * m;
    let (mut mm, mut dd, mut kk) = (Mat::zeros(size, size), Mat::zeros(size, size), Mat::zeros(size, size));
    cyclic(&mut mm, &mut dd, &mut kk, 2, 1.0);
    mm[(0, 0)] = hub.m_x + nb;
    mm[(1, 1)] = hub.m_y + nb;
    dd[(0, 0)] = hub.c_x;
    dd[(1, 1)] = hub.c_y;
    kk[(0, 0)] = hub.k_x;
    kk[(1, 1)] = hub.k_y;
    for j in 0..m {
        let (c, s) = (2 + j, 2 + m + j);
        let (sr, st) = (h * model.s_r[j], h * model.s_t[j]);
        mm[(0, c)] = sr;
        mm[(c, 0)] = sr;
        mm[(0, s)] = -st;
        mm[(s, 0)] = -st;
        mm[(1, c)] = st;
        mm[(c, 1)] = st;
        mm[(1, s)] = sr;
        mm[(s, 1)] = sr;
    }
    let mut names: Vec<Name> = vec![(GrKind::HubX, 0, 1, "hub x".into()), (GrKind::HubY, 0, 1, "hub y".into())];
    names.extend((0..m).map(|j| (GrKind::RegressingLag, j + 1, 1, format!("regressing {}", what(j)))));
    names.extend((0..m).map(|j| (GrKind::ProgressingLag, j + 1, 1, format!("progressing {}", what(j)))));
    // A hub direction whose spring, damper or mass is far above the rotor's
    // scale is held (docs/theory.md §7, "Rigid limits"): its row removed.
    let locked = hub_locked(model, hub, nb);
    if locked.iter().any(|&l| l) {
        let keep: Vec<usize> = (0..size).filter(|&i| i >= 2 || !locked[i]).collect();
        let sub = |x: &Mat<f64>| Mat::<f64>::from_fn(keep.len(), keep.len(), |i, j| x[(keep[i], keep[j])]);
        (mm, dd, kk) = (sub(&mm), sub(&dd), sub(&kk));
        names = keep.iter().map(|&i| names[i].clone()).collect();
    }
    groups.push(Group { harmonic: 1, differential: false, m: mm, d: dd, k: kk, names });
    // Collective.
    groups.push(Group {
        harmonic: 0,
        differential: false,
        m: mb.clone(),
        d: db.clone(),
        k: kb.clone(),
        names: (0..m).map(|j| (GrKind::CollectiveLag, j + 1, 0, format!("collective {}", what(j)))).collect(),
    });
    // Higher cyclic groups: reactionless.
    for n in 2..=((n_blades - 1) / 2) {
        let size = 2 * m;
        let (mut mm, mut dd, mut kk) = (Mat::zeros(size, size), Mat::zeros(size, size), Mat::zeros(size, size));
        cyclic(&mut mm, &mut dd, &mut kk, 0, n as f64);
        let mut names: Vec<Name> = (0..m)
            .map(|j| (GrKind::ReactionlessLag, j + 1, n, format!("reactionless {} (n={n} regressing)", what(j))))
            .collect();
        names.extend(
            (0..m)
                .map(|j| (GrKind::ReactionlessLag, j + 1, n, format!("reactionless {} (n={n} progressing)", what(j)))),
        );
        groups.push(Group { harmonic: n, differential: false, m: mm, d: dd, k: kk, names });
    }
    if n_blades % 2 == 0 {
        let n = n_blades / 2;
        let label = |j: usize| {
            if n_blades > 4 {
                format!("reactionless {} (differential)", what(j))
            } else {
                format!("reactionless {}", what(j))
            }
        };
        groups.push(Group {
            harmonic: n,
            differential: true,
            m: mb.clone(),
            d: db.clone(),
            k: kb.clone(),
            names: (0..m).map(|j| (GrKind::ReactionlessLag, j + 1, n, label(j))).collect(),
        });
    }
    groups
}
