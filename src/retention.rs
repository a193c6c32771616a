//! Root retention systems (physics.md §3): elements on the rigid, massless
//! root body between the hub and the attachment point, each reduced to rows
//! over the five root degrees of freedom `(v₀, ξ, w₀, β, φ₀)`.
//!
//! Positions are metres relative to the attachment point in the coned
//! root-body axes (`x` outboard, `y` lead, `z` up). Any stiffness may be
//! infinite, which makes the element a constraint `g q = 0`.

use crate::error::{finite, non_negative, stiffness, Error, Result};

/// Index of each root DOF in the five-vector `(v₀, ξ, w₀, β, φ₀)`.
pub mod root {
    /// In-plane translation `v₀` (m).
    pub const V0: usize = 0;
    /// Lag angle `ξ` (rad).
    pub const XI: usize = 1;
    /// Out-of-plane translation `w₀` (m).
    pub const W0: usize = 2;
    /// Flap angle `β` (rad).
    pub const BETA: usize = 3;
    /// Root pitch `φ₀` (rad).
    pub const PHI: usize = 4;
}

/// An angular degree of freedom of the root body.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngularDof {
    /// Lag `ξ`.
    Xi,
    /// Flap `β`.
    Beta,
    /// Pitch `φ₀`.
    Phi,
}

impl AngularDof {
    /// Parses `"xi"`, `"beta"` or `"phi"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "xi" => Ok(AngularDof::Xi),
            "beta" => Ok(AngularDof::Beta),
            "phi" => Ok(AngularDof::Phi),
            _ => Err(Error::UnknownName { what: "dof".into(), name: s.into(), expected: "xi, beta, phi".into() }),
        }
    }
    fn index(self) -> usize {
        match self {
            AngularDof::Xi => root::XI,
            AngularDof::Beta => root::BETA,
            AngularDof::Phi => root::PHI,
        }
    }
    fn name(self) -> &'static str {
        match self {
            AngularDof::Xi => "xi",
            AngularDof::Beta => "beta",
            AngularDof::Phi => "phi",
        }
    }
}

/// Which translations a hinge holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HingeKind {
    /// Holds `z` at the hinge (flap hinge).
    Flap,
    /// Holds `y` at the hinge (lag hinge).
    Lag,
    /// Holds both.
    Both,
}

impl HingeKind {
    /// Parses `"flap"`, `"lag"` or `"both"`.
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "flap" => Ok(HingeKind::Flap),
            "lag" => Ok(HingeKind::Lag),
            "both" => Ok(HingeKind::Both),
            _ => Err(Error::UnknownName {
                what: "hinge kind".into(),
                name: s.into(),
                expected: "flap, lag, both".into(),
            }),
        }
    }
    /// The name [`HingeKind::parse`] reads.
    pub fn name(self) -> &'static str {
        match self {
            HingeKind::Flap => "flap",
            HingeKind::Lag => "lag",
            HingeKind::Both => "both",
        }
    }
}

/// The builder a part came from, with its design parameters.
#[derive(Debug, Clone, PartialEq)]
pub enum PartKind {
    /// A point spring/damper at `at` along `direction` (N/m, N·s/m).
    Point {
        /// Position (m).
        at: [f64; 3],
        /// Direction (normalized on use).
        direction: [f64; 3],
        /// Stiffness (N/m), may be infinite.
        k: f64,
        /// Viscous rate (N·s/m).
        c: f64,
    },
    /// An angular spring/damper (N·m/rad, N·m·s/rad).
    Angular {
        /// Which angle.
        dof: AngularDof,
        /// Stiffness, may be infinite.
        k: f64,
        /// Viscous rate.
        c: f64,
    },
    /// A symmetric 5×5 stiffness on `(v₀, ξ, w₀, β, φ₀)` (paper Eq. 14 with torsion).
    RootStiffness(
        /// Row-major matrix.
        [[f64; 5]; 5],
    ),
    /// All five root DOFs held.
    Clamp,
    /// A hinge at `x_h ≤ 0`.
    Hinge {
        /// Station (m from the attachment, `≤ 0`).
        at: f64,
        /// Which translations it holds.
        kind: HingeKind,
    },
    /// Linear springs at the attachment and the three angular springs.
    RootSprings {
        /// In-plane spring (N/m).
        k_y: f64,
        /// Vertical spring (N/m).
        k_z: f64,
        /// Lag spring (N·m/rad).
        k_xi: f64,
        /// Flap spring (N·m/rad).
        k_beta: f64,
        /// Pitch spring (N·m/rad).
        k_theta: f64,
    },
    /// Pitch link at `(hinge + e_θ tan δ3, e_θ, 0)` along `z`.
    PitchLink {
        /// Control spring (N/m).
        k_c: f64,
        /// Pitch horn arm (m).
        e_theta: f64,
        /// Virtual δ3 (degrees).
        delta3_deg: f64,
        /// Hinge station (m).
        hinge: f64,
    },
    /// Lag snubber at `(hinge − lever, 0, −h)` along `y`.
    LagSnubber {
        /// Rate (N/m).
        k_sxi: f64,
        /// Arm inboard of the hinge (m).
        lever: f64,
        /// Offset below the plane (m).
        h: f64,
        /// Hinge station (m).
        hinge: f64,
    },
    /// Flap snubber at `(hinge − lever, 0, −h)` along `z`.
    FlapSnubber {
        /// Rate (N/m).
        k_sbeta: f64,
        /// Arm inboard of the hinge (m).
        lever: f64,
        /// Offset below the plane (m).
        h: f64,
        /// Hinge station (m).
        hinge: f64,
    },
    /// Lag damper at `(0, ε_ξ, 0)` along `x`: rate `C_ξ ε_ξ²` on `ξ`.
    LagDamper {
        /// Viscous rate (N·s/m).
        c_xi: f64,
        /// Offset from the radial axis (m).
        eps_xi: f64,
    },
    /// Flexstrap from the hub (`x = 0`) to the attachment, carrying `T₀`.
    Flexstrap {
        /// Length `ℓ_f` (m).
        length_f: f64,
        /// Lag bending rigidity (N·m²).
        ei_lag_f: f64,
        /// Flap bending rigidity (N·m²).
        ei_flap_f: f64,
        /// Torsional rigidity (N·m²).
        gj_f: f64,
    },
}

/// A named part of a retention system.
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// Unique name within its retention (e.g. `"pitch_link"`).
    pub name: String,
    /// What it is, with its design parameters.
    pub kind: PartKind,
}

/// The reduction of a retention system at one rotor speed.
#[derive(Debug, Clone, PartialEq)]
pub struct RootRows {
    /// Finite stiffness on the five root DOFs (symmetric).
    pub stiffness: [[f64; 5]; 5],
    /// Viscous damping on the five root DOFs (symmetric).
    pub damping: [[f64; 5]; 5],
    /// Constraint rows `g` (from infinite stiffnesses, hinges, clamps).
    pub constraints: Vec<[f64; 5]>,
    /// Name of the part each constraint row came from.
    pub constraint_sources: Vec<String>,
}

impl RootRows {
    fn new() -> Self {
        RootRows { stiffness: [[0.0; 5]; 5], damping: [[0.0; 5]; 5], constraints: vec![], constraint_sources: vec![] }
    }
    fn add_outer(m: &mut [[f64; 5]; 5], g: &[f64; 5], k: f64) {
        for i in 0..5 {
            for j in 0..5 {
                m[i][j] += k * g[i] * g[j];
            }
        }
    }
    fn add_element(&mut self, name: impl std::fmt::Display, g: [f64; 5], k: f64, c: f64) {
        if k.is_infinite() {
            self.constraints.push(g);
            self.constraint_sources.push(name.to_string());
        } else if k != 0.0 {
            Self::add_outer(&mut self.stiffness, &g, k);
        }
        if c != 0.0 {
            Self::add_outer(&mut self.damping, &g, c);
        }
    }
    /// True when any row is damped.
    pub fn has_damping(&self) -> bool {
        self.damping.iter().flatten().any(|&x| x != 0.0)
    }
}

/// Row of a point element at `p` along the unit direction `d`:
/// `g = [d_y, x d_y − y d_x, d_z, x d_z − z d_x, y d_z − z d_y]`.
pub fn point_row(p: [f64; 3], d: [f64; 3]) -> [f64; 5] {
    let [x, y, z] = p;
    let [dx, dy, dz] = d;
    [dy, x * dy - y * dx, dz, x * dz - z * dx, y * dz - z * dy]
}

/// End stiffnesses `(k11, k12, k22)` of a massless beam of rigidity `ei`
/// and length `len`, clamped at its far end, under tension `t0`: the exact
/// solution of `EI u'''' − T₀ u'' = 0` (physics.md §3), with a series in
/// `a² = T₀ℓ²/EI` below `a = 0.5` where the closed form cancels.
pub fn tension_beam(ei: f64, len: f64, t0: f64) -> (f64, f64, f64) {
    let a = (t0.max(0.0) / ei).sqrt() * len;
    if a < 0.5 {
        // Power series of a³ sinh a, a²(cosh a − 1), a(a cosh a − sinh a)
        // and D = a sinh a − 2(cosh a − 1), each divided by a⁴.
        let a2 = a * a;
        let (mut n11, mut n12, mut n22, mut d) = (0.0, 0.0, 0.0, 0.0);
        let mut pw = 1.0; // a^{2j}
        let mut fact = [1.0f64; 40];
        for i in 1..40 {
            fact[i] = fact[i - 1] * i as f64;
        }
        for j in 0..14 {
            n11 += pw / fact[2 * j + 1];
            n12 += pw / fact[2 * j + 2];
            n22 += pw * (2 * j + 2) as f64 / fact[2 * j + 3];
            d += pw * (2 * j + 2) as f64 / fact[2 * j + 4];
            pw *= a2;
        }
        (ei / len.powi(3) * n11 / d, -ei / (len * len) * n12 / d, ei / len * n22 / d)
    } else {
        // Multiply through by 2e^{−a}.
        let k = a / len;
        let e1 = (-a).exp();
        let e2 = e1 * e1;
        let sh = 1.0 - e2; // 2e^{−a} sinh a
        let chm1 = 1.0 + e2 - 2.0 * e1; // 2e^{−a}(cosh a − 1)
        let ch = 1.0 + e2; // 2e^{−a} cosh a
        let d = a * sh - 2.0 * chm1;
        (ei * k.powi(3) * sh / d, -ei * k * k * chm1 / d, ei * k * (a * ch - sh) / d)
    }
}

/// A root retention system: an ordered list of named parts.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Retention {
    parts: Vec<Part>,
}

impl Retention {
    /// A free root (no elements).
    pub fn free() -> Self {
        Retention::default()
    }

    /// All five root DOFs held: the cantilevered blade.
    pub fn clamped() -> Self {
        let mut r = Retention::default();
        r.parts.push(Part { name: "clamp".into(), kind: PartKind::Clamp });
        r
    }

    /// The parts, in the order they were added.
    pub fn parts(&self) -> &[Part] {
        &self.parts
    }

    /// Adds a part after validating it; `name` defaults to the builder's
    /// name, suffixed `_2`, `_3`, … when taken.
    pub fn add(&mut self, name: Option<&str>, kind: PartKind) -> Result<&mut Self> {
        let base = name.map(str::to_string).unwrap_or_else(|| default_name(&kind).to_string());
        let name = if name.is_some() {
            if self.parts.iter().any(|p| p.name == base) {
                return Err(Error::invalid("name", &base, "a name not already used in this retention"));
            }
            base
        } else {
            let mut cand = base.clone();
            let mut i = 2;
            while self.parts.iter().any(|p| p.name == cand) {
                cand = format!("{base}_{i}");
                i += 1;
            }
            cand
        };
        validate(&name, &kind)?;
        self.parts.push(Part { name, kind });
        Ok(self)
    }

    /// Names of every design parameter: the bare Table-1 names of the named
    /// helpers (`k_c`, `delta3_deg`, `h`, `k_y`, …) and `part.param` for all.
    pub fn param_names(&self) -> Vec<String> {
        let mut out = Vec::new();
        for p in &self.parts {
            for (n, _) in params(&p.kind) {
                if shared_name(&p.kind) {
                    out.push(n.to_string());
                }
                out.push(format!("{}.{}", p.name, n));
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// The value of a named parameter (the first part that has it).
    pub fn param(&self, name: &str) -> Result<f64> {
        for p in &self.parts {
            for (n, v) in params(&p.kind) {
                if matches_name(p, n, name) {
                    return Ok(v);
                }
            }
        }
        Err(self.unknown(name))
    }

    fn unknown(&self, name: &str) -> Error {
        Error::UnknownName {
            what: "retention parameter".into(),
            name: name.into(),
            expected: self.param_names().join(", "),
        }
    }

    /// A copy with the named parameters changed in every part that has
    /// them; an unknown name is an error.
    pub fn with_params(&self, changes: &[(&str, f64)]) -> Result<Retention> {
        let mut out = self.clone();
        for &(name, value) in changes {
            let mut hit = false;
            for p in out.parts.iter_mut() {
                let names: Vec<&str> = params(&p.kind).iter().map(|x| x.0).collect();
                for n in names {
                    if matches_name(p, n, name) {
                        set_param(&mut p.kind, n, value);
                        hit = true;
                    }
                }
            }
            if !hit {
                return Err(self.unknown(name));
            }
        }
        for p in &out.parts {
            validate(&p.name, &p.kind)?;
        }
        Ok(out)
    }

    /// True when some part's stiffness depends on the rotor speed other
    /// than through `Ω²` (a flexstrap).
    pub fn has_flexstrap(&self) -> bool {
        self.parts.iter().any(|p| matches!(p.kind, PartKind::Flexstrap { .. }))
    }

    /// The rows of every part, at a root tension `t0 = T(0)` (N).
    /// Hinge cuff terms `½T₀(ℓ_ξ ξ² + ℓ_β β²)` are included in the stiffness.
    pub fn rows(&self, t0: f64) -> RootRows {
        let mut rows = RootRows::new();
        for p in &self.parts {
            part_rows(&p.name, &p.kind, t0, &mut rows);
        }
        rows
    }
}

fn default_name(kind: &PartKind) -> &'static str {
    match kind {
        PartKind::Point { .. } => "point",
        PartKind::Angular { .. } => "angular",
        PartKind::RootStiffness(_) => "root_stiffness",
        PartKind::Clamp => "clamp",
        PartKind::Hinge { .. } => "hinge",
        PartKind::RootSprings { .. } => "root_springs",
        PartKind::PitchLink { .. } => "pitch_link",
        PartKind::LagSnubber { .. } => "lag_snubber",
        PartKind::FlapSnubber { .. } => "flap_snubber",
        PartKind::LagDamper { .. } => "lag_damper",
        PartKind::Flexstrap { .. } => "flexstrap",
    }
}

/// Named helpers answer to their bare Table-1 parameter names.
fn shared_name(kind: &PartKind) -> bool {
    matches!(
        kind,
        PartKind::RootSprings { .. }
            | PartKind::PitchLink { .. }
            | PartKind::LagSnubber { .. }
            | PartKind::FlapSnubber { .. }
            | PartKind::LagDamper { .. }
            | PartKind::Flexstrap { .. }
    )
}

fn matches_name(p: &Part, param: &str, name: &str) -> bool {
    (shared_name(&p.kind) && name == param)
        || name.strip_prefix(p.name.as_str()).and_then(|r| r.strip_prefix('.')) == Some(param)
}

/// The design parameters of a part, by name.
pub fn params(kind: &PartKind) -> Vec<(&'static str, f64)> {
    match *kind {
        PartKind::Point { at, direction, k, c } => vec![
            ("x", at[0]),
            ("y", at[1]),
            ("z", at[2]),
            ("dx", direction[0]),
            ("dy", direction[1]),
            ("dz", direction[2]),
            ("k", k),
            ("c", c),
        ],
        PartKind::Angular { k, c, .. } => vec![("k", k), ("c", c)],
        PartKind::RootStiffness(_) | PartKind::Clamp => vec![],
        PartKind::Hinge { at, .. } => vec![("at", at)],
        PartKind::RootSprings { k_y, k_z, k_xi, k_beta, k_theta } => {
            vec![("k_y", k_y), ("k_z", k_z), ("k_xi", k_xi), ("k_beta", k_beta), ("k_theta", k_theta)]
        }
        PartKind::PitchLink { k_c, e_theta, delta3_deg, hinge } => {
            vec![("k_c", k_c), ("e_theta", e_theta), ("delta3_deg", delta3_deg), ("hinge", hinge)]
        }
        PartKind::LagSnubber { k_sxi, lever, h, hinge } => {
            vec![("k_sxi", k_sxi), ("lever", lever), ("h", h), ("hinge", hinge)]
        }
        PartKind::FlapSnubber { k_sbeta, lever, h, hinge } => {
            vec![("k_sbeta", k_sbeta), ("lever", lever), ("h", h), ("hinge", hinge)]
        }
        PartKind::LagDamper { c_xi, eps_xi } => vec![("c_xi", c_xi), ("eps_xi", eps_xi)],
        PartKind::Flexstrap { length_f, ei_lag_f, ei_flap_f, gj_f } => {
            vec![("length_f", length_f), ("ei_lag_f", ei_lag_f), ("ei_flap_f", ei_flap_f), ("gj_f", gj_f)]
        }
    }
}

fn set_param(kind: &mut PartKind, name: &str, v: f64) {
    match kind {
        PartKind::Point { at, direction, k, c } => match name {
            "x" => at[0] = v,
            "y" => at[1] = v,
            "z" => at[2] = v,
            "dx" => direction[0] = v,
            "dy" => direction[1] = v,
            "dz" => direction[2] = v,
            "k" => *k = v,
            _ => *c = v,
        },
        PartKind::Angular { k, c, .. } => {
            if name == "k" {
                *k = v
            } else {
                *c = v
            }
        }
        PartKind::RootStiffness(_) | PartKind::Clamp => {}
        PartKind::Hinge { at, .. } => *at = v,
        PartKind::RootSprings { k_y, k_z, k_xi, k_beta, k_theta } => match name {
            "k_y" => *k_y = v,
            "k_z" => *k_z = v,
            "k_xi" => *k_xi = v,
            "k_beta" => *k_beta = v,
            _ => *k_theta = v,
        },
        PartKind::PitchLink { k_c, e_theta, delta3_deg, hinge } => match name {
            "k_c" => *k_c = v,
            "e_theta" => *e_theta = v,
            "delta3_deg" => *delta3_deg = v,
            _ => *hinge = v,
        },
        PartKind::LagSnubber { k_sxi: k, lever, h, hinge } | PartKind::FlapSnubber { k_sbeta: k, lever, h, hinge } => {
            match name {
                "lever" => *lever = v,
                "h" => *h = v,
                "hinge" => *hinge = v,
                _ => *k = v,
            }
        }
        PartKind::LagDamper { c_xi, eps_xi } => {
            if name == "c_xi" {
                *c_xi = v
            } else {
                *eps_xi = v
            }
        }
        PartKind::Flexstrap { length_f, ei_lag_f, ei_flap_f, gj_f } => match name {
            "length_f" => *length_f = v,
            "ei_lag_f" => *ei_lag_f = v,
            "ei_flap_f" => *ei_flap_f = v,
            _ => *gj_f = v,
        },
    }
}

fn damping(field: impl std::fmt::Display + Copy, c: f64) -> Result<()> {
    if c.is_infinite() {
        return Err(Error::invalid(field, c, "a finite damping rate >= 0 (infinite damping is not allowed)"));
    }
    non_negative(field, c)
}

/// `part.param`, formatted only when an error needs it.
struct Field<'a>(&'a str, &'a str);

impl std::fmt::Display for Field<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.0, self.1)
    }
}

fn validate(name: &str, kind: &PartKind) -> Result<()> {
    let f = |p: &'static str| Field(name, p);
    match *kind {
        PartKind::Point { at, direction, k, c } => {
            for (i, x) in at.iter().enumerate() {
                finite(f(["x", "y", "z"][i]), *x)?;
            }
            for (i, x) in direction.iter().enumerate() {
                finite(f(["dx", "dy", "dz"][i]), *x)?;
            }
            let n = direction.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n == 0.0 {
                return Err(Error::invalid(f("direction"), "(0, 0, 0)", "a non-zero direction vector"));
            }
            stiffness(f("k"), k)?;
            damping(&f("c"), c)?;
        }
        PartKind::Angular { k, c, .. } => {
            stiffness(f("k"), k)?;
            damping(&f("c"), c)?;
        }
        PartKind::RootStiffness(m) => {
            for i in 0..5 {
                for j in 0..5 {
                    finite(format!("{name}.K[{i}][{j}]"), m[i][j])?;
                    let tol = 1e-9 * (m[i][i].abs() + m[j][j].abs()).max(f64::MIN_POSITIVE);
                    if (m[i][j] - m[j][i]).abs() > tol {
                        return Err(Error::invalid(
                            format!("{name}.K[{i}][{j}]"),
                            m[i][j],
                            format!("symmetric: K[{j}][{i}] = {}", m[j][i]),
                        ));
                    }
                }
            }
            let mat = faer::Mat::<f64>::from_fn(5, 5, |i, j| m[i][j]);
            let ev = mat
                .self_adjoint_eigenvalues(faer::Side::Lower)
                .map_err(|e| Error::Numerical(format!("{name}: {e:?}")))?;
            let top = ev.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            if ev[0] < -1e-12 * top {
                return Err(Error::invalid(
                    f("K"),
                    format!("eigenvalue {:.6e}", ev[0]),
                    "a positive semi-definite root stiffness",
                ));
            }
        }
        PartKind::Clamp => {}
        PartKind::Hinge { at, .. } => {
            finite(f("at"), at)?;
            if at > 0.0 {
                return Err(Error::invalid(f("at"), at, "a hinge station <= 0 (at or inboard of the attachment)"));
            }
        }
        PartKind::RootSprings { k_y, k_z, k_xi, k_beta, k_theta } => {
            for (n, v) in [("k_y", k_y), ("k_z", k_z), ("k_xi", k_xi), ("k_beta", k_beta), ("k_theta", k_theta)] {
                stiffness(f(n), v)?;
            }
        }
        PartKind::PitchLink { k_c, e_theta, delta3_deg, hinge } => {
            stiffness(f("k_c"), k_c)?;
            finite(f("e_theta"), e_theta)?;
            if e_theta == 0.0 {
                return Err(Error::invalid(f("e_theta"), e_theta, "a non-zero pitch horn arm"));
            }
            finite(f("hinge"), hinge)?;
            if !(delta3_deg.abs() < 90.0) {
                return Err(Error::invalid(f("delta3_deg"), delta3_deg, "an angle in (-90, 90) degrees"));
            }
        }
        PartKind::LagSnubber { k_sxi: k, lever, h, hinge } | PartKind::FlapSnubber { k_sbeta: k, lever, h, hinge } => {
            stiffness(f(if matches!(kind, PartKind::LagSnubber { .. }) { "k_sxi" } else { "k_sbeta" }), k)?;
            finite(f("lever"), lever)?;
            finite(f("h"), h)?;
            finite(f("hinge"), hinge)?;
        }
        PartKind::LagDamper { c_xi, eps_xi } => {
            damping(&f("c_xi"), c_xi)?;
            finite(f("eps_xi"), eps_xi)?;
        }
        PartKind::Flexstrap { length_f, ei_lag_f, ei_flap_f, gj_f } => {
            crate::error::positive(f("length_f"), length_f)?;
            crate::error::positive(f("ei_lag_f"), ei_lag_f)?;
            crate::error::positive(f("ei_flap_f"), ei_flap_f)?;
            crate::error::positive(f("gj_f"), gj_f)?;
        }
    }
    Ok(())
}

fn unit(d: [f64; 3]) -> [f64; 3] {
    let n = d.iter().map(|x| x * x).sum::<f64>().sqrt();
    [d[0] / n, d[1] / n, d[2] / n]
}

fn part_rows(name: &str, kind: &PartKind, t0: f64, rows: &mut RootRows) {
    const Y: [f64; 3] = [0.0, 1.0, 0.0];
    const Z: [f64; 3] = [0.0, 0.0, 1.0];
    let unit_row = |i: usize| {
        let mut g = [0.0; 5];
        g[i] = 1.0;
        g
    };
    match *kind {
        PartKind::Point { at, direction, k, c } => rows.add_element(name, point_row(at, unit(direction)), k, c),
        PartKind::Angular { dof, k, c } => {
            rows.add_element(format_args!("{name}({})", dof.name()), unit_row(dof.index()), k, c)
        }
        PartKind::RootStiffness(m) => {
            for i in 0..5 {
                for j in 0..5 {
                    rows.stiffness[i][j] += 0.5 * (m[i][j] + m[j][i]);
                }
            }
        }
        PartKind::Clamp => {
            for i in 0..5 {
                rows.add_element(name, unit_row(i), f64::INFINITY, 0.0);
            }
        }
        PartKind::Hinge { at, kind } => {
            let ell = -at;
            if matches!(kind, HingeKind::Lag | HingeKind::Both) {
                rows.add_element(name, point_row([at, 0.0, 0.0], Y), f64::INFINITY, 0.0);
                rows.stiffness[root::XI][root::XI] += t0 * ell;
            }
            if matches!(kind, HingeKind::Flap | HingeKind::Both) {
                rows.add_element(name, point_row([at, 0.0, 0.0], Z), f64::INFINITY, 0.0);
                rows.stiffness[root::BETA][root::BETA] += t0 * ell;
            }
        }
        PartKind::RootSprings { k_y, k_z, k_xi, k_beta, k_theta } => {
            rows.add_element(Field(name, "k_y"), unit_row(root::V0), k_y, 0.0);
            rows.add_element(Field(name, "k_z"), unit_row(root::W0), k_z, 0.0);
            rows.add_element(Field(name, "k_xi"), unit_row(root::XI), k_xi, 0.0);
            rows.add_element(Field(name, "k_beta"), unit_row(root::BETA), k_beta, 0.0);
            rows.add_element(Field(name, "k_theta"), unit_row(root::PHI), k_theta, 0.0);
        }
        PartKind::PitchLink { k_c, e_theta, delta3_deg, hinge } => {
            let x = hinge + e_theta * delta3_deg.to_radians().tan();
            rows.add_element(name, point_row([x, e_theta, 0.0], Z), k_c, 0.0);
        }
        PartKind::LagSnubber { k_sxi, lever, h, hinge } => {
            rows.add_element(name, point_row([hinge - lever, 0.0, -h], Y), k_sxi, 0.0)
        }
        PartKind::FlapSnubber { k_sbeta, lever, h, hinge } => {
            rows.add_element(name, point_row([hinge - lever, 0.0, -h], Z), k_sbeta, 0.0)
        }
        PartKind::LagDamper { c_xi, eps_xi } => {
            rows.add_element(name, point_row([0.0, eps_xi, 0.0], [1.0, 0.0, 0.0]), 0.0, c_xi)
        }
        PartKind::Flexstrap { length_f, ei_lag_f, ei_flap_f, gj_f } => {
            let (l11, l12, l22) = tension_beam(ei_lag_f, length_f, t0);
            let (f11, f12, f22) = tension_beam(ei_flap_f, length_f, t0);
            let s = &mut rows.stiffness;
            s[root::V0][root::V0] += l11;
            s[root::V0][root::XI] += l12;
            s[root::XI][root::V0] += l12;
            s[root::XI][root::XI] += l22;
            s[root::W0][root::W0] += f11;
            s[root::W0][root::BETA] += f12;
            s[root::BETA][root::W0] += f12;
            s[root::BETA][root::BETA] += f22;
            s[root::PHI][root::PHI] += gj_f / length_f;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tension_beam_euler_limit_and_continuity() {
        // T → 0: the Euler cantilever end stiffness 12EI/ℓ³, −6EI/ℓ², 4EI/ℓ
        // (any structures text); the series and closed form meet at a = 0.5.
        let (ei, l) = (2.0e5, 1.5);
        let (a, b, c) = tension_beam(ei, l, 0.0);
        assert!((a / (12.0 * ei / l.powi(3)) - 1.0).abs() < 1e-14);
        assert!((b / (-6.0 * ei / (l * l)) - 1.0).abs() < 1e-14);
        assert!((c / (4.0 * ei / l) - 1.0).abs() < 1e-14);
        let t = (0.5 / l).powi(2) * ei;
        let lo = tension_beam(ei, l, t * (1.0 - 1e-12));
        let hi = tension_beam(ei, l, t * (1.0 + 1e-12));
        assert!((lo.0 / hi.0 - 1.0).abs() < 1e-10);
        assert!((lo.1 / hi.1 - 1.0).abs() < 1e-10);
        assert!((lo.2 / hi.2 - 1.0).abs() < 1e-10);
    }

    #[test]
    fn point_row_is_the_stretch_of_a_rigid_motion() {
        // δ = d·(t + θ×P), θ = (φ, −β, ξ), t = (0, v₀, w₀) (physics.md §1).
        let p = [0.3, -0.2, 0.7];
        let d = unit([0.2, 0.5, -0.4]);
        let q = [0.01, -0.02, 0.03, 0.015, -0.025];
        let th = [q[4], -q[3], q[1]];
        let cr = [th[1] * p[2] - th[2] * p[1], th[2] * p[0] - th[0] * p[2], th[0] * p[1] - th[1] * p[0]];
        let dr = [cr[0], q[0] + cr[1], q[2] + cr[2]];
        let delta: f64 = (0..3).map(|i| d[i] * dr[i]).sum();
        let g = point_row(p, d);
        let got: f64 = (0..5).map(|i| g[i] * q[i]).sum();
        assert!((delta - got).abs() < 1e-16);
    }
}
