//! Ground resonance (docs/theory.md §7): `N ≥ 3` identical blades on a hub
//! that moves in `x` and `y`, each blade represented by its lowest rotating
//! lag modes from the blade-on-retention model at each speed, transformed to
//! multiblade coordinates (collective, cyclic, differential) so that the
//! coupled system is time-invariant, and solved in the fixed frame.
//!
//! ```
//! use rotormodes::ground_resonance::{GroundResonance, Hub};
//! use rotormodes::{paper, ModeCounts};
//! let rotor = paper::case("II", ModeCounts::default(), &[("c_xi", 0.0)])?;
//! let hub = Hub::new(2000.0, 2000.0, 1.0e6, 1.0e6, 2.0e4, 2.0e4)?;
//! let gr = GroundResonance::new(rotor, 4, hub, 1)?;
//! let modes = gr.modes(286.0)?;
//! assert_eq!(modes.modes.len(), 2 + 4);   // hub x, y; four lag modes
//! # Ok::<(), rotormodes::Error>(())
//! ```

use std::fmt;

use faer::{c64, Mat};

use crate::analysis::{assign, with_param};
use crate::assembly::Method;
use crate::eigen;
use crate::error::{finite, non_negative, Error, Result};
use crate::modes::{fixed, Family};
use crate::retention::point_row;
use crate::retention::root;
use crate::rotor::{Operating, Rotor};

/// The keys of a hub table, in order.
pub const HUB_KEYS: [&str; 6] = ["m_x", "m_y", "k_x", "k_y", "c_x", "c_y"];

/// The hub's own effective in-plane masses, springs and dampers (the
/// blades' mass is added by the model). SI: kg, N/m, N·s/m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hub {
    /// Effective mass in `x` without the blades (kg).
    pub m_x: f64,
    /// Effective mass in `y` without the blades (kg).
    pub m_y: f64,
    /// Spring in `x` (N/m).
    pub k_x: f64,
    /// Spring in `y` (N/m).
    pub k_y: f64,
    /// Damper in `x` (N·s/m).
    pub c_x: f64,
    /// Damper in `y` (N·s/m).
    pub c_y: f64,
}

impl Hub {
    /// A hub from its six values, checked (each finite and `≥ 0`).
    pub fn new(m_x: f64, m_y: f64, k_x: f64, k_y: f64, c_x: f64, c_y: f64) -> Result<Hub> {
        let h = Hub { m_x, m_y, k_x, k_y, c_x, c_y };
        h.check()?;
        Ok(h)
    }

    /// `(key, value)` pairs in [`HUB_KEYS`] order.
    pub fn fields(&self) -> [(&'static str, f64); 6] {
        [
            ("m_x", self.m_x),
            ("m_y", self.m_y),
            ("k_x", self.k_x),
            ("k_y", self.k_y),
            ("c_x", self.c_x),
            ("c_y", self.c_y),
        ]
    }

    /// Every value finite and `≥ 0`.
    pub fn check(&self) -> Result<()> {
        for (k, v) in self.fields() {
            non_negative(format!("hub.{k}"), v)?;
        }
        Ok(())
    }

    /// A hub from named values: `m_x`, `m_y`, `k_x`, `k_y` are required,
    /// `c_x`, `c_y` default to 0 (an undamped hub). An unknown or repeated
    /// key is an error.
    pub fn from_pairs(pairs: &[(&str, f64)]) -> Result<Hub> {
        let mut vals: [Option<f64>; 6] = [None; 6];
        for &(k, v) in pairs {
            let i = HUB_KEYS.iter().position(|&h| h == k).ok_or_else(|| Error::UnknownName {
                what: "hub key".into(),
                name: k.into(),
                expected: HUB_KEYS.join(", "),
            })?;
            if vals[i].is_some() {
                return Err(Error::invalid(format!("hub.{k}"), v, "given once"));
            }
            vals[i] = Some(v);
        }
        let need = |i: usize, what: &str| {
            vals[i].ok_or_else(|| Error::invalid(format!("hub.{}", HUB_KEYS[i]), "missing", what.to_string()))
        };
        Hub::new(
            need(0, "the hub's effective mass in x (kg)")?,
            need(1, "the hub's effective mass in y (kg)")?,
            need(2, "the hub's spring in x (N/m)")?,
            need(3, "the hub's spring in y (N/m)")?,
            vals[4].unwrap_or(0.0),
            vals[5].unwrap_or(0.0),
        )
    }

    /// Reads a `[hub]` table (docs/input-format.md, "Hub"); errors name the
    /// key and its line.
    pub fn from_toml(text: &str) -> Result<Hub> {
        #[derive(serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        struct File {
            hub: toml::Table,
        }
        let file: File = crate::input::parse(text)?;
        let at = crate::input::Located::new(text);
        let mut pairs = vec![];
        for (k, v) in &file.hub {
            let x = match v {
                toml::Value::Float(x) => *x,
                toml::Value::Integer(i) => *i as f64,
                other => {
                    let msg = format!("expected a number, got {}", other.type_str());
                    return Err(at.locate(Error::input(k.clone(), msg, None), "hub."));
                }
            };
            pairs.push((k.as_str(), x));
        }
        Hub::from_pairs(&pairs).map_err(|e| at.locate(e, ""))
    }

    /// The hub as a `[hub]` table.
    pub fn to_toml(&self) -> String {
        let mut s = String::from("[hub]\n");
        for (k, v) in self.fields() {
            s.push_str(&format!("{k} = {v:?}\n"));
        }
        s
    }
}

/// 1-based line of `key = …` in a TOML text (first match).
/// One blade in its rotating frame as the coupled model sees it:
/// `M η̈ + D η̇ + K η = −s_r a_r − s_t a_t`, with `a_r`, `a_t` the hub's
/// acceleration along the blade's radial and lead directions, and
/// `S = s_rᵀη` (radial), `s_tᵀη` (lead) the blade's in-plane first moments
/// (docs/theory.md §7).
#[derive(Debug, Clone)]
pub struct BladeModel {
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Mass matrix (identity for a modal model: mass-normalized shapes).
    pub mass: Mat<f64>,
    /// Damping (with the gyroscopic terms of a coned blade).
    pub damping: Mat<f64>,
    /// Stiffness (with the centrifugal terms).
    pub stiffness: Mat<f64>,
    /// Radial first moment per coordinate (kg·m per unit `η`; nonzero only when coned).
    pub s_r: Vec<f64>,
    /// In-plane (lead) first moment per coordinate, `∫ m v ds` (kg·m per unit `η`).
    pub s_t: Vec<f64>,
    /// Each blade mode's rotating-frame roots (the root with `Im λ ≥ 0`
    /// and its partner: the conjugate, or the other root of a real pair).
    /// Empty for the full model.
    pub roots: Vec<(c64, c64)>,
    /// The blade modes' names in the blade solve ("lag 1", …).
    pub names: Vec<String>,
    /// The part of each complex mode the real shape leaves out,
    /// `‖Im(e^{iα}u)‖²_A / ‖u‖²_A` at the best phase `α` (0 for a real mode).
    pub imag_fraction: Vec<f64>,
    /// One blade's mass (kg), added to the hub's.
    pub blade_mass: f64,
}

impl BladeModel {
    /// Number of blade coordinates.
    pub fn len(&self) -> usize {
        self.s_t.len()
    }
    /// True when there is no coordinate.
    pub fn is_empty(&self) -> bool {
        self.s_t.is_empty()
    }

    /// The blade's `n_modes` lowest rotating lag modes at `op` (docs/theory.md
    /// §7, "Blade modes"), each a modal oscillator with the mode's exact
    /// roots and its best real shape, mass-normalized.
    pub fn modal(rotor: &Rotor, op: &Operating, method: Method, n_modes: usize) -> Result<BladeModel> {
        if n_modes == 0 {
            return Err(Error::invalid("blade_modes", 0, "at least 1 blade mode"));
        }
        let m = rotor.modes(op, method)?;
        let (_, sys) = rotor.system(op, method)?;
        let (st_q, sr_q, moving_mass) = first_moment_rows(rotor, op)?;
        // Over every coordinate: the blade's and the retention's own (a
        // flexbeam with mass), the root hardware's mass included.
        let a = &sys.a;
        let n = a.nrows();
        let col = |v: &Mat<c64>, extra: &Mat<c64>, k: usize| -> Vec<c64> {
            let mut x = v.col_as_slice(k).to_vec();
            if extra.ncols() > k {
                x.extend_from_slice(extra.col_as_slice(k));
            }
            x
        };
        // Candidates: (natural frequency, roots, vector, name).
        let mut cand: Vec<Candidate> = vec![];
        for (k, kind) in m.kinds.iter().enumerate() {
            if kind.family == Family::Lag {
                let l = m.eigenvalues[k];
                cand.push((l.norm(), (l, l.conj()), col(&m.vectors, &m.attached_vectors, k), kind.to_string()));
            }
        }
        // Lag-dominated real roots with a vector (the second root of a zero
        // pair of an undamped solve has none).
        let lagish = |e: &[f64; 3]| e[0] > 0.0 && e[0] >= e[1] && e[0] >= e[2];
        let mut real: Vec<(f64, Vec<c64>)> = (0..m.real_roots.len())
            .filter(|&k| m.real_energy_fractions.get(k).is_some_and(lagish))
            .map(|k| (m.real_roots[k], col(&m.real_vectors, &m.attached_real_vectors, k)))
            .collect();
        real.sort_by(|x, y| x.0.abs().total_cmp(&y.0.abs()));
        let mut n_real = 0;
        while !real.is_empty() {
            let (l0, v0) = real.remove(0);
            let best = (0..real.len()).max_by(|&i, &j| {
                let mi = crate::analysis::mac(&v0, &real[i].1, a);
                let mj = crate::analysis::mac(&v0, &real[j].1, a);
                mi.total_cmp(&mj)
            });
            let Some(b) = best else {
                // No partner in the basis's reach (a free lag mode's second zero
                // root, or the fast root of a very strong damper): the partner
                // of the 1-DOF projection on this root's vector, whose roots
                // are the exact one and `−uᵀBu/uᵀAu − λ₀` (Vieta).
                let u: Vec<f64> = v0.iter().map(|x| x.re).collect();
                let (mu, c) = (quad_form(&u, &sys.a), quad_form(&u, &sys.b));
                let partner = if mu > 0.0 { -c / mu - l0 } else { 0.0 };
                n_real += 1;
                let (slow, fast) = if l0 >= partner { (l0, partner) } else { (partner, l0) };
                cand.push((
                    (slow * fast).abs().sqrt(),
                    (c64::new(slow, 0.0), c64::new(fast, 0.0)),
                    v0,
                    format!("lag (real pair {n_real})"),
                ));
                continue;
            };
            let (l1, _) = real.remove(b);
            n_real += 1;
            // The slower root (larger real part) first: its vector is the shape.
            let (slow, fast) = if l0 >= l1 { (l0, l1) } else { (l1, l0) };
            cand.push((
                (slow * fast).abs().sqrt(),
                (c64::new(slow, 0.0), c64::new(fast, 0.0)),
                v0,
                format!("lag (real pair {n_real})"),
            ));
        }
        cand.sort_by(|x, y| x.0.total_cmp(&y.0));
        if cand.len() < n_modes {
            return Err(Error::invalid(
                "blade_modes",
                n_modes,
                format!("at most {} (the blade's lag modes at {} rpm in this basis)", cand.len(), op.rpm),
            ));
        }
        cand.truncate(n_modes);
        let mut out = BladeModel {
            omega: op.omega(),
            mass: Mat::identity(n_modes, n_modes),
            damping: Mat::zeros(n_modes, n_modes),
            stiffness: Mat::zeros(n_modes, n_modes),
            s_r: vec![0.0; n_modes],
            s_t: vec![0.0; n_modes],
            roots: vec![],
            names: vec![],
            imag_fraction: vec![],
            blade_mass: moving_mass,
        };
        for (j, (_, (l1, l2), u, name)) in cand.into_iter().enumerate() {
            let (phi, lost) = real_shape(&u, a);
            let mu: f64 = quad_form(&phi, a);
            if !(mu > 0.0) {
                return Err(Error::Numerical(format!("blade mode {name} has no kinetic energy")));
            }
            let scale = 1.0 / mu.sqrt();
            let mut st: f64 = scale * (0..n).map(|i| st_q[i] * phi[i]).sum::<f64>();
            let mut sr: f64 = scale * (0..n).map(|i| sr_q[i] * phi[i]).sum::<f64>();
            // A fixed sign of the shape: positive lead first moment (else
            // positive radial).
            if st < 0.0 || (st == 0.0 && sr < 0.0) {
                st = -st;
                sr = -sr;
            }
            out.damping[(j, j)] = -(l1 + l2).re + 0.0;
            out.stiffness[(j, j)] = (l1 * l2).re + 0.0;
            out.s_t[j] = st;
            out.s_r[j] = sr;
            out.roots.push((l1, l2));
            out.names.push(name);
            out.imag_fraction.push(lost);
        }
        Ok(out)
    }

    /// The whole blade, every coordinate of the constrained blade model (no
    /// modal truncation): the reference the modal model converges to.
    pub fn full(rotor: &Rotor, op: &Operating, method: Method) -> Result<BladeModel> {
        let (_, sys) = rotor.system(op, method)?;
        let (a, b, c) = sys.reduced();
        let (st_q, sr_q, moving_mass) = first_moment_rows(rotor, op)?;
        let z = &sys.z;
        let proj = |f: &[f64]| -> Vec<f64> {
            (0..z.ncols()).map(|j| (0..z.nrows()).map(|i| z[(i, j)] * f[i]).sum()).collect()
        };
        Ok(BladeModel {
            omega: op.omega(),
            mass: a,
            damping: b,
            stiffness: c,
            s_r: proj(&sr_q),
            s_t: proj(&st_q),
            roots: vec![],
            names: vec![],
            imag_fraction: vec![],
            blade_mass: moving_mass,
        })
    }
}

/// A blade mode candidate: natural frequency, roots, vector, name.
type Candidate = (f64, (c64, c64), Vec<c64>, String);

/// First-moment rows over every coordinate of the assembled system (the
/// blade's, then the retention's own): lead `∫ m v ds` and radial
/// `−sin β_c ∫ m w ds` of the blade, the root hardware (its point's lead and
/// vertical displacement) and a flexbeam with mass (docs/theory.md §7);
/// with the mass they move, the blade's plus the hardware's and flexbeams'.
fn first_moment_rows(rotor: &Rotor, op: &Operating) -> Result<(Vec<f64>, Vec<f64>, f64)> {
    let lay = rotor.blade().layout();
    let (fv, fw) = rotor.blade().first_moment_rows();
    let sb = op.coning().sin();
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    let mut rows = rotor.retention().rows_on(bm.tension_root, op.omega(), op.collective(), &rotor.root_frame(op));
    rows.check()?;
    rows.keep_resolved(crate::assembly::blade_top(&bm, op.omega()));
    let n = lay.n() + rows.attached_len();
    let mut st = vec![0.0; n];
    let mut sw = vec![0.0; n];
    // Over the bending coordinates (lag and flap; a twisted blade's coupled
    // shapes move both).
    st[..fv.len()].copy_from_slice(&fv);
    sw[..fw.len()].copy_from_slice(&fw);
    let idx = lay.root();
    let mut mass = rotor.blade().total_mass();
    for p in rotor.retention().parts() {
        if let crate::PartKind::Mass(h) = &p.kind {
            let (gv, gw) = (point_row(h.at, [0.0, 1.0, 0.0]), point_row(h.at, [0.0, 0.0, 1.0]));
            for t in 0..5 {
                st[idx[t]] += h.mass * gv[t];
                sw[idx[t]] += h.mass * gw[t];
            }
            mass += h.mass;
        }
    }
    let mut offset = lay.n();
    for at in &rows.attached {
        for k in 0..5 + at.len() {
            let i = if k < 5 { idx[k] } else { offset + k - 5 };
            st[i] += at.first_moments[0][k];
            sw[i] += at.first_moments[1][k];
        }
        offset += at.len();
        mass += at.total_mass;
    }
    Ok((st, sw.into_iter().map(|x| -sb * x).collect(), mass))
}

fn quad_form(x: &[f64], a: &Mat<f64>) -> f64 {
    let n = x.len();
    (0..n).map(|i| x[i] * (0..n).map(|j| a[(i, j)] * x[j]).sum::<f64>()).sum()
}

/// The real vector `Re(e^{iα}u)` of largest `A`-norm, and the fraction of
/// `‖u‖²_A` it leaves in the imaginary part.
fn real_shape(u: &[c64], a: &Mat<f64>) -> (Vec<f64>, f64) {
    let re: Vec<f64> = u.iter().map(|x| x.re).collect();
    let im: Vec<f64> = u.iter().map(|x| x.im).collect();
    let (p, q) = (quad_form(&re, a), quad_form(&im, a));
    let n = u.len();
    let r: f64 = (0..n).map(|i| re[i] * (0..n).map(|j| a[(i, j)] * im[j]).sum::<f64>()).sum();
    // f(α) = ‖a cos α − b sin α‖² = (P+Q)/2 + (P−Q)/2 cos 2α − R sin 2α.
    let two_alpha = (-r).atan2(0.5 * (p - q));
    let (s, c) = (0.5 * two_alpha).sin_cos();
    let phi: Vec<f64> = (0..n).map(|i| re[i] * c - im[i] * s).collect();
    let total = p + q;
    let kept = quad_form(&phi, a);
    let lost = if total > 0.0 { ((total - kept) / total).max(0.0) } else { 0.0 };
    (phi, lost)
}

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

/// A multiblade group's candidate names: `(kind, blade mode (1-based, 0 for
/// the hub), harmonic, label)`.
type Name = (GrKind, usize, usize, String);

/// One multiblade group of the fixed-frame equations `M ẍ + D ẋ + K x = 0`.
#[derive(Debug, Clone)]
struct Group {
    /// Multiblade harmonic: 0 collective, 1 the hub-coupled cyclic group,
    /// `n ≥ 2` cyclic, `N/2` differential (`differential = true`).
    harmonic: usize,
    differential: bool,
    m: Mat<f64>,
    d: Mat<f64>,
    k: Mat<f64>,
    names: Vec<Name>,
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
    shares: Vec<f64>,
    /// Index of its group and the eigenvector in the group's coordinates.
    group: usize,
    vector: Vec<c64>,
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
    groups: Vec<Group>,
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
    /// The least damping ratio and the mode that has it.
    pub fn least_damped(&self) -> Option<(f64, &GrMode)> {
        self.modes.iter().map(|m| (m.damping_ratio(), m)).min_by(|a, b| a.0.total_cmp(&b.0))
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

/// A rotor speed band where some mode is unstable.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Lower edge (rpm); the first speed of the range when `open_lo`.
    pub lo: f64,
    /// Upper edge (rpm); the last speed of the range when `open_hi`.
    pub hi: f64,
    /// The band starts at or below the range's first speed.
    pub open_lo: bool,
    /// The band reaches the range's last speed.
    pub open_hi: bool,
    /// The speed of the largest growth rate found in the band (rpm).
    pub worst_rpm: f64,
    /// That growth rate `Re λ` (1/s).
    pub max_real_part: f64,
    /// Labels of the unstable modes at `worst_rpm`.
    pub modes: Vec<String>,
}

/// A Coleman diagram: fixed-frame modes tracked over rotor speed, with the
/// unstable bands.
#[derive(Debug, Clone)]
pub struct Coleman {
    /// Rotor speeds (rpm), increasing.
    pub rpm: Vec<f64>,
    /// Each curve's label (its mode's label at the reference speed).
    pub labels: Vec<String>,
    /// Each curve's kind at the reference speed.
    pub kinds: Vec<GrKind>,
    /// Each curve's blade mode (1-based; 0 for the hub).
    pub blade_mode: Vec<usize>,
    /// Multiblade harmonic of each curve.
    pub harmonic: Vec<usize>,
    /// `Im λ` (rad/s), `[rpm][curve]`; NaN where a curve has no root.
    pub frequency: Vec<Vec<f64>>,
    /// Damping ratio, `[rpm][curve]`.
    pub damping_ratio: Vec<Vec<f64>>,
    /// `Re λ` (1/s), `[rpm][curve]`.
    pub real_part: Vec<Vec<f64>>,
    /// The label of each curve's mode at each speed (by its energy there).
    pub label_at: Vec<Vec<String>>,
    /// The rotating-frame damped frequency `Im λ` of each blade mode
    /// (rad/s), `[rpm][blade mode]`.
    pub rotating: Vec<Vec<f64>>,
    /// The blade modes' names at the reference speed.
    pub blade_names: Vec<String>,
    /// Uncoupled hub frequencies `√(k/M)` in `x` and `y` with the blades'
    /// mass in `M` (rad/s).
    pub hub_frequencies: (f64, f64),
    /// Unstable speed bands, in order.
    pub bands: Vec<Band>,
    /// Index of the reference speed (curves chosen and named there).
    pub reference: usize,
    /// Number of blades.
    pub blades: usize,
}

/// The lag damper rate [`GroundResonance::required_lag_damping`] finds.
#[derive(Debug, Clone, PartialEq)]
pub struct LagDamping {
    /// The retention parameter varied (`c_xi`, `angular.c`, …).
    pub parameter: String,
    /// The smallest value (its own units) that keeps every mode stable with
    /// the margin over the speed range.
    pub value: f64,
    /// The equivalent rate on the lag angle `ξ` (N·m·s/rad): the change of
    /// the root damping matrix's `ξξ` entry from the parameter at 0.
    pub angular_rate: f64,
    /// The least damping ratio over the range at `value`.
    pub worst_damping_ratio: f64,
    /// Where it occurs (rpm).
    pub worst_rpm: f64,
    /// The mode that has it.
    pub worst_label: String,
    /// The required margin (damping ratio).
    pub margin: f64,
    /// The least damping ratio over the range with the parameter at 0.
    pub undamped_worst: f64,
    /// Speed evaluations spent.
    pub evaluations: usize,
}

/// N identical blades on a hub: the coupled rotor-hub (ground resonance)
/// model of docs/theory.md §7.
#[derive(Debug, Clone)]
pub struct GroundResonance {
    rotor: Rotor,
    blades: usize,
    hub: Hub,
    blade_modes: usize,
    collective_deg: f64,
    coning_deg: f64,
    method: Method,
}

/// Largest number of blades accepted.
pub const MAX_BLADES: usize = 64;

impl GroundResonance {
    /// `blades` (≥ 3) copies of `rotor`'s blade on `hub`, each represented by
    /// its `blade_modes` lowest rotating lag modes. Collective and coning
    /// default to the rotor's operating point.
    pub fn new(rotor: Rotor, blades: usize, hub: Hub, blade_modes: usize) -> Result<GroundResonance> {
        if !(3..=MAX_BLADES).contains(&blades) {
            return Err(Error::invalid(
                "blades",
                blades,
                format!("between 3 and {MAX_BLADES} (with fewer than 3 the multiblade equations stay periodic)"),
            ));
        }
        if blade_modes == 0 {
            return Err(Error::invalid("blade_modes", 0, "at least 1 blade mode"));
        }
        hub.check()?;
        let op = rotor.default_operating();
        Ok(GroundResonance {
            rotor,
            blades,
            hub,
            blade_modes,
            collective_deg: op.collective_deg,
            coning_deg: op.coning_deg,
            method: Method::Lagrange,
        })
    }

    /// The same model at another collective and coning (degrees).
    pub fn with_operating(mut self, collective_deg: f64, coning_deg: f64) -> Result<Self> {
        Operating { rpm: 0.0, collective_deg, coning_deg }.check()?;
        self.collective_deg = collective_deg;
        self.coning_deg = coning_deg;
        Ok(self)
    }

    /// The same model with another constraint formulation for the blade solves.
    pub fn with_method(mut self, method: Method) -> Self {
        self.method = method;
        self
    }

    /// The rotor (one blade on its retention).
    pub fn rotor(&self) -> &Rotor {
        &self.rotor
    }
    /// Number of blades.
    pub fn blades(&self) -> usize {
        self.blades
    }
    /// The hub.
    pub fn hub(&self) -> Hub {
        self.hub
    }
    /// Blade modes per blade.
    pub fn blade_modes(&self) -> usize {
        self.blade_modes
    }
    /// `(collective_deg, coning_deg)`.
    pub fn operating(&self) -> (f64, f64) {
        (self.collective_deg, self.coning_deg)
    }

    fn op(&self, rpm: f64) -> Operating {
        Operating { rpm, collective_deg: self.collective_deg, coning_deg: self.coning_deg }
    }

    /// Hub masses with the blades: `(m_x + N m_b, m_y + N m_b)` (kg).
    pub fn hub_masses(&self) -> (f64, f64) {
        let nb = self.blades as f64 * self.rotor.blade().total_mass();
        (self.hub.m_x + nb, self.hub.m_y + nb)
    }

    /// Uncoupled hub frequencies `√(k/M)` with the blades' mass (rad/s).
    pub fn hub_frequencies(&self) -> (f64, f64) {
        let (mx, my) = self.hub_masses();
        ((self.hub.k_x / mx).sqrt(), (self.hub.k_y / my).sqrt())
    }

    /// The blade model at `rpm`: the blade's modal oscillators.
    pub fn blade_model(&self, rpm: f64) -> Result<BladeModel> {
        let op = self.op(rpm);
        op.check()?;
        BladeModel::modal(&self.rotor, &op, self.method, self.blade_modes)
    }

    /// Fixed-frame modes at `rpm`.
    pub fn modes(&self, rpm: f64) -> Result<GrModes> {
        let model = self.blade_model(rpm)?;
        fixed_frame(&model, &self.hub, self.blades, rpm)
    }

    /// A Coleman diagram over `rpms` (strictly increasing, ≥ 0): every
    /// fixed-frame mode tracked, named at the reference speed (the speed with
    /// the fewest real roots, the highest of those), and the unstable bands
    /// with their edges refined.
    pub fn coleman(&self, rpms: &[f64]) -> Result<Coleman> {
        check_rpms(rpms)?;
        let steps: Vec<GrModes> = rpms.iter().map(|&r| self.modes(r)).collect::<Result<_>>()?;
        let n_real = |s: &GrModes| s.modes.iter().filter(|m| m.eigenvalue.im == 0.0).count();
        let reference = (0..steps.len()).rev().min_by_key(|&i| n_real(&steps[i])).unwrap_or(0);
        let curves: Vec<&GrMode> = steps[reference].modes.iter().collect();
        let nc = curves.len();
        let mut pick: Vec<Vec<Option<usize>>> = vec![vec![None; nc]; steps.len()];
        pick[reference] = (0..nc).map(Some).collect();
        let order: Vec<(usize, usize)> = ((reference + 1)..steps.len())
            .map(|i| (i - 1, i))
            .chain((0..reference).rev().map(|i| (i + 1, i)))
            .collect();
        for (from, to) in order {
            let linked = self.link_refined(&steps[from], &pick[from], &steps[to], &curves, 0)?;
            pick[to] = linked;
        }
        let nb = steps[reference].blade.len();
        let mut c = Coleman {
            rpm: rpms.to_vec(),
            labels: curves.iter().map(|m| m.label.clone()).collect(),
            kinds: curves.iter().map(|m| m.kind).collect(),
            blade_mode: curves.iter().map(|m| m.blade_mode).collect(),
            harmonic: curves.iter().map(|m| m.harmonic).collect(),
            frequency: vec![],
            damping_ratio: vec![],
            real_part: vec![],
            label_at: vec![],
            rotating: vec![],
            blade_names: steps[reference].blade.names.clone(),
            hub_frequencies: self.hub_frequencies(),
            bands: vec![],
            reference,
            blades: self.blades,
        };
        for (s, p) in steps.iter().zip(&pick) {
            let get = |f: &dyn Fn(&GrMode) -> f64| -> Vec<f64> {
                p.iter().map(|k| k.map_or(f64::NAN, |k| f(&s.modes[k]))).collect()
            };
            c.frequency.push(get(&|m| m.frequency()));
            c.damping_ratio.push(get(&|m| m.damping_ratio()));
            c.real_part.push(get(&|m| m.real_part()));
            c.label_at.push(p.iter().map(|k| k.map_or_else(String::new, |k| s.modes[k].label.clone())).collect());
            c.rotating.push((0..nb).map(|j| s.blade.roots.get(j).map_or(f64::NAN, |r| r.0.im)).collect());
        }
        c.bands = self.bands(rpms, &steps)?;
        Ok(c)
    }

    /// [`link`], with the step halved (up to six times) where some curve's
    /// shape correlation with its previous mode falls below 0.8.
    fn link_refined(
        &self,
        from: &GrModes,
        pick: &[Option<usize>],
        to: &GrModes,
        curves: &[&GrMode],
        depth: usize,
    ) -> Result<Vec<Option<usize>>> {
        let (next, worst) = link(from, pick, to, curves);
        if worst >= 0.8 || depth >= 6 {
            return Ok(next);
        }
        let mid = self.modes(0.5 * (from.rpm + to.rpm))?;
        let p_mid = self.link_refined(from, pick, &mid, curves, depth + 1)?;
        self.link_refined(&mid, &p_mid, to, curves, depth + 1)
    }

    /// Unstable bands from the solves on a grid, edges refined by bisection
    /// and narrow bands between grid points found by maximizing the growth
    /// rate around every local maximum.
    fn bands(&self, rpms: &[f64], steps: &[GrModes]) -> Result<Vec<Band>> {
        let g = |s: &GrModes| s.max_real_part() - s.tolerance;
        let eval = |r: f64| -> Result<f64> { self.modes(r).map(|s| g(&s)) };
        let gs: Vec<f64> = steps.iter().map(g).collect();
        let raw: Vec<f64> = steps.iter().map(|s| s.max_real_part()).collect();
        let n = rpms.len();
        // Candidate unstable points: grid points, or refined maxima.
        let mut peaks: Vec<(f64, f64)> = vec![]; // (rpm, g)
        for i in 0..n {
            let left = if i > 0 { raw[i - 1] } else { f64::NEG_INFINITY };
            let right = if i + 1 < n { raw[i + 1] } else { f64::NEG_INFINITY };
            // A genuine peak of the growth rate (not round-off on neutral
            // modes) is refined.
            let rise = raw[i] - left.max(right);
            if gs[i] > 0.0 {
                peaks.push((rpms[i], gs[i]));
            } else if n > 1 && rise > steps[i].tolerance {
                let lo = rpms[i.saturating_sub(1)];
                let hi = rpms[(i + 1).min(n - 1)];
                let (r, v) = brent_max(&eval, lo, hi, rpms[i], gs[i])?;
                if v > 0.0 {
                    peaks.push((r, v));
                }
            }
        }
        peaks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut bands: Vec<Band> = vec![];
        let (first, last) = (rpms[0], rpms[n - 1]);
        for (r, v) in peaks {
            if let Some(b) = bands.last_mut() {
                if r <= b.hi {
                    if v > b.max_real_part {
                        b.max_real_part = v;
                        b.worst_rpm = r;
                    }
                    continue;
                }
            }
            // Edges: the nearest stable grid points on each side, then bisection.
            let below = (0..n).rev().find(|&i| rpms[i] < r && gs[i] <= 0.0);
            let above = (0..n).find(|&i| rpms[i] > r && gs[i] <= 0.0);
            // Edge between a stable speed `s` and an unstable one `u`, by
            // bisection (the growth rate rises from 0 like a square root at
            // the edge of an undamped band: no interpolation helps).
            let edge = |s: usize, u: f64| -> Result<f64> {
                let (mut a, mut b) = (rpms[s], u);
                while (b - a).abs() > 1e-10 * a.abs().max(b.abs()).max(1.0) {
                    let m = 0.5 * (a + b);
                    if eval(m)? > 0.0 {
                        b = m;
                    } else {
                        a = m;
                    }
                }
                Ok(0.5 * (a + b))
            };
            let (lo, open_lo) = match below {
                Some(i) => (edge(i, r)?, false),
                None => (first, true),
            };
            let (hi, open_hi) = match above {
                Some(i) => (edge(i, r)?, false),
                None => (last, true),
            };
            // The worst grid point inside, if larger.
            let (mut wr, mut wv) = (r, v);
            for i in 0..n {
                if rpms[i] >= lo && rpms[i] <= hi && gs[i] > wv {
                    (wr, wv) = (rpms[i], gs[i]);
                }
            }
            bands.push(Band { lo, hi, open_lo, open_hi, worst_rpm: wr, max_real_part: wv, modes: vec![] });
        }
        for b in &mut bands {
            let s = self.modes(b.worst_rpm)?;
            b.max_real_part = s.max_real_part();
            b.modes = s.modes.iter().filter(|m| m.real_part() > s.tolerance).map(|m| m.label.clone()).collect();
        }
        Ok(bands)
    }

    /// The least damping ratio over `[lo, hi]` rpm: on `n_rpm` speeds, each
    /// local minimum refined by golden-section search. Returns `(ζ, rpm,
    /// label, evaluations)`.
    pub fn least_damping(&self, lo: f64, hi: f64, n_rpm: usize) -> Result<(f64, f64, String, usize)> {
        least_damping_of(&|r| self.modes(r), lo, hi, n_rpm)
    }

    /// The smallest value of the retention parameter `parameter` (a lag
    /// damper rate: `c_xi` by default, or any damping parameter by name,
    /// e.g. `angular.c`) for which every fixed-frame mode keeps a damping
    /// ratio of at least `margin` over `[lo, hi]` rpm (`n_rpm` speeds, local
    /// minima refined). Root finding on the least damping ratio: bracketed
    /// from the rotor's value by doubling or halving, then bisection to a
    /// relative 1e-6 (docs/theory.md §7, "Required lag damping").
    pub fn required_lag_damping(
        &self,
        lo: f64,
        hi: f64,
        margin: f64,
        parameter: &str,
        n_rpm: usize,
    ) -> Result<LagDamping> {
        finite("rpm.lo", lo)?;
        finite("rpm.hi", hi)?;
        if !(lo >= 0.0) {
            return Err(Error::invalid("rpm.lo", lo, "a rotor speed >= 0"));
        }
        if !(hi >= lo) {
            return Err(Error::invalid("rpm.hi", hi, format!("a rotor speed >= rpm.lo = {lo}")));
        }
        if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
            return Err(Error::invalid("margin", margin, "a damping ratio in [0, 1)"));
        }
        if n_rpm == 0 {
            return Err(Error::invalid("n_rpm", 0, "at least 1 speed"));
        }
        let ret = self.rotor.retention();
        let current = ret.param(parameter)?;
        let at = |c: f64| -> Result<GroundResonance> {
            let (r, _) = with_param(&self.rotor, &self.op(0.0), parameter, c)?;
            Ok(GroundResonance { rotor: r, ..self.clone() })
        };
        let mut evaluations = 0usize;
        let tol = 1e-9;
        let mut worst = |c: f64| -> Result<(f64, f64, String)> {
            let g = at(c)?;
            let (z, r, l, k) = g.least_damping(lo, hi, n_rpm)?;
            evaluations += k;
            Ok((z, r, l))
        };
        // h(c) = ζ_min(c) − margin (+ tolerance): the rate passes where h > 0.
        let h = |w: &(f64, f64, String)| w.0 - margin + tol;
        let zero = worst(0.0)?;
        let undamped_worst = zero.0;
        let (value, best) = if h(&zero) > 0.0 {
            (0.0, zero)
        } else {
            // Bracket: from the rotor's own value, doubling up or halving down.
            let mut probe = if current > 0.0 && current.is_finite() { current } else { 1.0 };
            let mut w = worst(probe)?;
            let (fail, pass);
            if h(&w) > 0.0 {
                let mut f = (0.0, h(&zero));
                let mut p = (probe, h(&w), w);
                for _ in 0..60 {
                    let x = 0.5 * p.0;
                    let wx = worst(x)?;
                    if h(&wx) > 0.0 {
                        p = (x, h(&wx), wx);
                    } else {
                        f = (x, h(&wx));
                        break;
                    }
                }
                (fail, pass) = (f, p);
            } else {
                let mut f = (probe, h(&w));
                let mut found = None;
                for _ in 0..80 {
                    probe *= 2.0;
                    w = worst(probe)?;
                    if h(&w) > 0.0 {
                        found = Some((probe, h(&w), w.clone()));
                        break;
                    }
                    f = (probe, h(&w));
                }
                pass = found.ok_or_else(|| {
                    Error::Unsupported(format!(
                        "no value of `{parameter}` up to {probe:.3e} gives every mode a damping ratio of at \
                         least {margin} over {lo}-{hi} rpm (least {:.4}: {} at {:.2} rpm); the hub's own \
                         damping may limit it",
                        w.0, w.2, w.1
                    ))
                })?;
                fail = f;
            }
            let mut g = |c: f64| -> Result<(f64, (f64, f64, String))> {
                let w = worst(c)?;
                Ok((h(&w), w))
            };
            let (_, xb, pb) = illinois(&mut g, fail, pass, 1e-6)?;
            (xb, pb)
        };
        let rate = |c: f64| -> Result<f64> {
            let (r, _) = with_param(&self.rotor, &self.op(0.0), parameter, c)?;
            Ok(r.retention().rows(0.0).damping[root::XI][root::XI])
        };
        let angular_rate = rate(value)? - rate(0.0)?;
        Ok(LagDamping {
            parameter: parameter.to_string(),
            value,
            angular_rate,
            worst_damping_ratio: best.0,
            worst_rpm: best.1,
            worst_label: best.2,
            margin,
            undamped_worst,
            evaluations,
        })
    }
}

/// Checks a speed grid: finite, `≥ 0`, strictly increasing, non-empty.
fn check_rpms(rpms: &[f64]) -> Result<()> {
    if rpms.is_empty() {
        return Err(Error::LengthMismatch { field: "rpm".into(), got: 0, expected: 1 });
    }
    for (i, &r) in rpms.iter().enumerate() {
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(format!("rpm[{i}]"), r, "a finite rotor speed >= 0"));
        }
        if i > 0 && !(r > rpms[i - 1]) {
            return Err(Error::invalid(
                format!("rpm[{i}]"),
                r,
                format!("greater than rpm[{}] = {}", i - 1, rpms[i - 1]),
            ));
        }
    }
    Ok(())
}

fn least_damping_of(
    solve: &dyn Fn(f64) -> Result<GrModes>,
    lo: f64,
    hi: f64,
    n_rpm: usize,
) -> Result<(f64, f64, String, usize)> {
    let n = if hi > lo { n_rpm.max(2) } else { 1 };
    let grid: Vec<f64> = (0..n).map(|i| if n == 1 { lo } else { lo + (hi - lo) * i as f64 / (n - 1) as f64 }).collect();
    let evals = std::cell::Cell::new(0usize);
    let at = |r: f64| -> Result<(f64, String)> {
        evals.set(evals.get() + 1);
        let s = solve(r)?;
        Ok(s.least_damped().map(|(z, m)| (z, m.label.clone())).unwrap_or((f64::INFINITY, String::new())))
    };
    let vals: Vec<(f64, String)> = grid.iter().map(|&r| at(r)).collect::<Result<_>>()?;
    let mut best = (f64::INFINITY, lo, String::new());
    for i in 0..n {
        if vals[i].0 < best.0 {
            best = (vals[i].0, grid[i], vals[i].1.clone());
        }
    }
    let neg = |r: f64| -> Result<f64> { at(r).map(|x| -x.0) };
    for i in 0..n {
        let left = if i > 0 { vals[i - 1].0 } else { f64::INFINITY };
        let right = if i + 1 < n { vals[i + 1].0 } else { f64::INFINITY };
        // A genuine dip (not round-off on neutral modes) is refined.
        if n > 1 && left.min(right) - vals[i].0 > 1e-12 {
            let (a, b) = (grid[i.saturating_sub(1)], grid[(i + 1).min(n - 1)]);
            let (r, v) = brent_max(&neg, a, b, grid[i], -vals[i].0)?;
            if -v < best.0 {
                let (z, l) = at(r)?;
                best = (z, r, l);
            }
        }
    }
    Ok((best.0, best.1, best.2, evals.get()))
}

/// Maximizes `f` on `[a, b]` by Brent's method (parabolic steps with
/// golden-section fallback) from a known interior point `(x0, f0)`, to a
/// relative 1e-7 in `x`. Returns the best point found.
fn brent_max(f: &dyn Fn(f64) -> Result<f64>, a: f64, b: f64, x0: f64, f0: f64) -> Result<(f64, f64)> {
    const CGOLD: f64 = 0.381_966_011_250_105;
    let (mut a, mut b) = (a.min(b), a.max(b));
    if !(b > a) {
        return Ok((x0, f0));
    }
    // Minimize h = −f.
    let (mut x, mut w, mut v) = (x0, x0, x0);
    let (mut fx, mut fw, mut fv) = (-f0, -f0, -f0);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let xm = 0.5 * (a + b);
        let tol1 = 1e-7 * x.abs().max(1e-3 * (b - a)) + 1e-12;
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let etemp = e;
            e = d;
            if !(p.abs() >= (0.5 * q * etemp).abs() || p <= q * (a - x) || p >= q * (b - x)) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let fu = -f(u)?;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok((x, -fx))
}

/// Root of `f` between `a` (where `f ≤ 0`) and `b` (where `f > 0`) by the
/// Illinois variant of regula falsi, to a relative `rtol`. Returns the
/// final bracket `(a, b, payload at b)`: `f(a) ≤ 0 < f(b)`.
fn illinois<T>(
    f: &mut dyn FnMut(f64) -> Result<(f64, T)>,
    a: (f64, f64),
    b: (f64, f64, T),
    rtol: f64,
) -> Result<(f64, f64, T)> {
    let (mut xa, mut fa) = a;
    let (mut xb, mut fb, mut pb) = b;
    let mut side = 0i8;
    for _ in 0..200 {
        if (xb - xa).abs() <= rtol * xa.abs().max(xb.abs()) || (xb - xa).abs() <= 1e-300 {
            break;
        }
        let mut c = (xa * fb - xb * fa) / (fb - fa);
        if !(c.is_finite()) || c <= xa.min(xb) || c >= xa.max(xb) {
            c = 0.5 * (xa + xb);
        }
        let (fc, pc) = f(c)?;
        if fc > 0.0 {
            (xb, fb, pb) = (c, fc, pc);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            (xa, fa) = (c, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    Ok((xa, xb, pb))
}

/// Links the tracked curves of one speed to the modes of the next: a
/// Hungarian assignment on `(1 − MAC) + (1 − share of the curve's name)`
/// (plus 1e-3 of the relative eigenvalue distance), so curves follow the
/// modes' character and, where two modes share it (a coalescence), their
/// shapes.
/// Returns the assignment and the lowest shape correlation (MAC) of a
/// followed curve with its previous mode.
fn link(from: &GrModes, pick: &[Option<usize>], to: &GrModes, curves: &[&GrMode]) -> (Vec<Option<usize>>, f64) {
    let nc = curves.len();
    let nm = to.modes.len();
    let width = nm.max(nc);
    let cost: Vec<Vec<f64>> = (0..nc)
        .map(|c| {
            let name_idx = curve_name_index(curves[c], &to.groups);
            (0..width)
                .map(|j| {
                    if j >= nm {
                        return 10.0;
                    }
                    let m = &to.modes[j];
                    if m.group != curves[c].group {
                        return 5.0;
                    }
                    let share = name_idx.map_or(0.0, |k| m.shares[k]);
                    let (mac, dist) = match pick[c] {
                        Some(p) => {
                            let prev = &from.modes[p];
                            let g = &to.groups[m.group];
                            let mac = crate::analysis::mac(&prev.vector, &m.vector, &g.m);
                            let (a, b) = (prev.eigenvalue, m.eigenvalue);
                            (mac, (a - b).norm() / a.norm().max(b.norm()).max(1e-300))
                        }
                        None => (0.0, 0.0),
                    };
                    (1.0 - mac) + (1.0 - share) + 1e-3 * dist
                })
                .collect()
        })
        .collect();
    let a = assign(&cost);
    let mut worst = 1.0f64;
    for (c, &j) in a.iter().enumerate() {
        if let (Some(p), true) = (pick[c], j < nm) {
            let (prev, m) = (&from.modes[p], &to.modes[j]);
            if prev.group == m.group {
                worst = worst.min(crate::analysis::mac(&prev.vector, &m.vector, &to.groups[m.group].m));
            }
        }
    }
    (a.into_iter().map(|j| (j < nm).then_some(j)).collect(), worst)
}

/// The position of a curve's name among its group's names (at another speed
/// the group's names are the same).
fn curve_name_index(curve: &GrMode, groups: &[Group]) -> Option<usize> {
    groups.get(curve.group)?.names.iter().position(|n| n.3 == curve.label)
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

/// Whether each hub direction `(x, y)` is held: its spring `k/M` above
/// [`crate::retention::RigidLimit::STIFFNESS_RATIO`] times `ω_ref²`, its
/// damper `c/M` above [`HUB_DAMPING_RATIO`] times `ω_ref`, or its own mass above [`HUB_MASS_RATIO`] times the blades'
/// (`M` the hub's mass with the blades', `ω_ref` the largest of the rotor
/// speed and the blade model's frequencies).
fn hub_locked(model: &BladeModel, hub: &Hub, nb: f64) -> [bool; 2] {
    use crate::retention::RigidLimit;
    let top = (0..model.len())
        .map(|j| (model.stiffness[(j, j)].abs() / model.mass[(j, j)]).sqrt())
        .fold(model.omega, f64::max);
    let held = |m: f64, k: f64, c: f64| {
        let total = m + nb;
        k / total > RigidLimit::STIFFNESS_RATIO * top * top
            || c / total > HUB_DAMPING_RATIO * top
            || m > HUB_MASS_RATIO * nb
    };
    [held(hub.m_x, hub.k_x, hub.c_x), held(hub.m_y, hub.k_y, hub.c_y)]
}

/// The hub's own mass over the blades' above which it does not move.
pub const HUB_MASS_RATIO: f64 = 1e8;

/// `c/(Mω_ref)` above which a hub damper holds its direction: the modes'
/// residual change `ω/(c/M)` is then below 1e-6 (the hub's few
/// coordinates keep the solve accurate far beyond the blade's
/// [`crate::retention::RigidLimit::DAMPING_RATIO`]).
pub const HUB_DAMPING_RATIO: f64 = 1e6;

/// The multiblade groups: the hub-coupled cyclic group first (DOFs `x, y,
/// q_1c, q_1s`; a held hub direction left out), then collective, the cyclic groups `n = 2 … (N−1)/2`, and
/// the differential group for even `N`.
fn assemble_groups(model: &BladeModel, hub: &Hub, n_blades: usize) -> Vec<Group> {
    let m = model.len();
    let om = model.omega;
    let h = 0.5 * n_blades as f64;
    let nb = n_blades as f64 * model.blade_mass;
    let (mb, db, kb) = (&model.mass, &model.damping, &model.stiffness);
    let suffix = |j: usize| if m > 1 { format!(" {}", j + 1) } else { String::new() };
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
    names.extend((0..m).map(|j| (GrKind::RegressingLag, j + 1, 1, format!("regressing lag{}", suffix(j)))));
    names.extend((0..m).map(|j| (GrKind::ProgressingLag, j + 1, 1, format!("progressing lag{}", suffix(j)))));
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
        names: (0..m).map(|j| (GrKind::CollectiveLag, j + 1, 0, format!("collective lag{}", suffix(j)))).collect(),
    });
    // Higher cyclic groups: reactionless.
    for n in 2..=((n_blades - 1) / 2) {
        let size = 2 * m;
        let (mut mm, mut dd, mut kk) = (Mat::zeros(size, size), Mat::zeros(size, size), Mat::zeros(size, size));
        cyclic(&mut mm, &mut dd, &mut kk, 0, n as f64);
        let mut names: Vec<Name> = (0..m)
            .map(|j| (GrKind::ReactionlessLag, j + 1, n, format!("reactionless lag{} (n={n} regressing)", suffix(j))))
            .collect();
        names.extend((0..m).map(|j| {
            (GrKind::ReactionlessLag, j + 1, n, format!("reactionless lag{} (n={n} progressing)", suffix(j)))
        }));
        groups.push(Group { harmonic: n, differential: false, m: mm, d: dd, k: kk, names });
    }
    if n_blades % 2 == 0 {
        let n = n_blades / 2;
        let label = |j: usize| {
            if n_blades > 4 {
                format!("reactionless lag{} (differential)", suffix(j))
            } else {
                format!("reactionless lag{}", suffix(j))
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
