//! One blade as the ground-resonance model sees it: its lowest rotating lag
//! modes as modal oscillators with their in-plane first moments.

use faer::{c64, Mat};

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::Family;
use crate::retention::point_row;
use crate::rotor::{Operating, Rotor};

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
    /// Of the in-plane first moment the blade's modes below 3/rev carry
    /// (`Σ s_t² + s_r²`, mass-normalized shapes), the fraction the kept
    /// modes carry (1 for the full model).
    pub represented: f64,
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

    /// The blade's rotating lag modes at `op` up to its `n_modes`-th, and
    /// every flap or torsion mode below that one or below 3/rev that
    /// carries in-plane first moment (it shares the lag motion near a veer,
    /// or moves radially when coned; docs/theory.md §7, "Blade modes"). Each is a modal oscillator with the mode's exact roots
    /// and its best real shape, mass-normalized.
    pub fn modal(rotor: &Rotor, op: &Operating, method: Method, n_modes: usize) -> Result<BladeModel> {
        Candidates::at(rotor, op, method)?.model(n_modes, 0, op.rpm)
    }

    /// [`BladeModel::modal`] with `count` modes (0: as many as it keeps):
    /// the lowest others added, or the least coupled flap or torsion modes
    /// left out (the same number at every speed of a Coleman diagram).
    pub fn modal_with(
        rotor: &Rotor,
        op: &Operating,
        method: Method,
        n_modes: usize,
        count: usize,
    ) -> Result<BladeModel> {
        Candidates::at(rotor, op, method)?.model(n_modes, count, op.rpm)
    }

    /// The blade's `count` lowest rotating modes at `op`, of any family
    /// (the converged reference keeps every mode below a frequency).
    pub fn lowest(rotor: &Rotor, op: &Operating, method: Method, count: usize) -> Result<BladeModel> {
        let c = Candidates::at(rotor, op, method)?;
        if count == 0 || count > c.items.len() {
            return Err(Error::invalid(
                "blade_modes",
                count,
                format!("between 1 and {} (the blade's modes in this basis)", c.items.len()),
            ));
        }
        Ok(c.build(&(0..count).collect::<Vec<_>>()))
    }

    /// How many modes [`BladeModel::modal`] keeps at `op`, and the natural
    /// frequencies (rad/s) of all the blade's modes in the basis, lowest
    /// first.
    pub fn count_for(rotor: &Rotor, op: &Operating, method: Method, n_modes: usize) -> Result<(usize, Vec<f64>)> {
        let c = Candidates::at(rotor, op, method)?;
        Ok((c.select(n_modes, 0, op.rpm)?.len(), c.items.iter().map(|x| x.freq).collect()))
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
            represented: 1.0,
            blade_mass: moving_mass,
        })
    }
}

/// A blade mode the model may keep: its natural frequency (rad/s), its two
/// roots, what its best real shape leaves out, that shape's first moments
/// (mass-normalized, sign fixed), its name and whether it is lag-dominated.
#[derive(Debug, Clone)]
struct Item {
    freq: f64,
    roots: (c64, c64),
    lost: f64,
    s_t: f64,
    s_r: f64,
    name: String,
    lag: bool,
}

/// Every blade mode of the solve at one speed, lowest natural frequency
/// first, with what the model needs of each.
struct Candidates {
    omega: f64,
    items: Vec<Item>,
    moving_mass: f64,
}

impl Candidates {
    fn at(rotor: &Rotor, op: &Operating, method: Method) -> Result<Candidates> {
        let m = rotor.modes(op, method)?;
        // The retention's rows once per speed (a flexbeam's reduction is
        // the costly part): for the system and for the first moments.
        let bm = rotor.blade_matrices(op.collective(), op.coning())?;
        let rows = rotor.retention().rows_on(bm.tension_root, op.omega(), op.collective(), &rotor.root_frame(op));
        let sys = crate::assembly::assemble(&bm, &rows, op.omega(), method)?;
        let (st_q, sr_q, moving_mass) = first_moment_rows_from(rotor, op, &bm, rows)?;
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
        // Candidates: (natural frequency, roots, vector, name, lag).
        let mut cand: Vec<Candidate> = vec![];
        for (k, kind) in m.kinds.iter().enumerate() {
            let l = m.eigenvalues[k];
            let lag = kind.family == Family::Lag;
            cand.push((l.norm(), (l, l.conj()), col(&m.vectors, &m.attached_vectors, k), kind.to_string(), lag));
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
            let l1 = match best {
                Some(b) => real.remove(b).0,
                None => {
                    // No partner in the basis's reach (a free lag mode's
                    // second zero root, or the fast root of a very strong
                    // damper): the partner of the 1-DOF projection on this
                    // root's vector, whose roots are the exact one and
                    // `−uᵀBu/uᵀAu − λ₀` (Vieta).
                    let u: Vec<f64> = v0.iter().map(|x| x.re).collect();
                    let (mu, c) = (quad_form(&u, &sys.a), quad_form(&u, &sys.b));
                    if mu > 0.0 {
                        -c / mu - l0
                    } else {
                        0.0
                    }
                }
            };
            n_real += 1;
            // The slower root (larger real part) first: its vector is the shape.
            let (slow, fast) = if l0 >= l1 { (l0, l1) } else { (l1, l0) };
            cand.push((
                (slow * fast).abs().sqrt(),
                (c64::new(slow, 0.0), c64::new(fast, 0.0)),
                v0,
                format!("lag (real pair {n_real})"),
                true,
            ));
        }
        cand.sort_by(|x, y| x.0.total_cmp(&y.0));
        let mut items = Vec::with_capacity(cand.len());
        for (freq, roots, u, name, lag) in cand {
            let (phi, lost) = real_shape(&u, a);
            let mu: f64 = quad_form(&phi, a);
            if !(mu > 0.0) {
                return Err(Error::Numerical(format!("blade mode {name} has no kinetic energy")));
            }
            let scale = 1.0 / mu.sqrt();
            let mut s_t: f64 = scale * (0..n).map(|i| st_q[i] * phi[i]).sum::<f64>();
            let mut s_r: f64 = scale * (0..n).map(|i| sr_q[i] * phi[i]).sum::<f64>();
            // A fixed sign of the shape: positive lead first moment (else
            // positive radial).
            if s_t < 0.0 || (s_t == 0.0 && s_r < 0.0) {
                (s_t, s_r) = (-s_t, -s_r);
            }
            items.push(Item { freq, roots, lost, s_t, s_r, name, lag });
        }
        Ok(Candidates { omega: op.omega(), items, moving_mass })
    }

    /// The modes kept: every lag mode up to the `n_modes`-th, every flap or
    /// torsion mode below it or below 3/rev carrying more than [`COUPLED`]
    /// of the largest in-plane first moment (`s_t² + s_r²`); with a
    /// `count`, exactly that many (the lowest of the rest added, or the
    /// least coupled flap or torsion modes left out); lowest first.
    fn select(&self, n_modes: usize, count: usize, rpm: f64) -> Result<Vec<usize>> {
        if n_modes == 0 {
            return Err(Error::invalid("blade_modes", 0, "at least 1 blade mode"));
        }
        let lags: Vec<usize> = (0..self.items.len()).filter(|&i| self.items[i].lag).collect();
        let Some(&last) = lags.get(n_modes - 1) else {
            return Err(Error::invalid(
                "blade_modes",
                n_modes,
                format!("at most {} (the blade's lag modes at {rpm} rpm in this basis)", lags.len()),
            ));
        };
        let p = |x: &Item| x.s_t * x.s_t + x.s_r * x.s_r;
        let top = self.items.iter().map(p).fold(0.0, f64::max);
        let reach = self.items[last].freq.max(3.0 * self.omega);
        let mut keep: Vec<usize> = (0..self.items.len())
            .filter(|&i| {
                let x = &self.items[i];
                if x.lag {
                    i <= last
                } else {
                    x.freq <= reach && p(x) > COUPLED * top
                }
            })
            .collect();
        for i in 0..self.items.len() {
            if keep.len() >= count {
                break;
            }
            if !keep.contains(&i) {
                keep.push(i);
            }
        }
        // A fixed count is kept exactly (the multiblade model has the same
        // size at every speed of a range): the least coupled flap or
        // torsion modes give way.
        while count > 0 && keep.len() > count {
            let drop = keep
                .iter()
                .enumerate()
                .filter(|(_, &i)| !self.items[i].lag)
                .min_by(|a, b| p(&self.items[*a.1]).total_cmp(&p(&self.items[*b.1])));
            match drop {
                Some((k, _)) => {
                    keep.remove(k);
                }
                None => break,
            }
        }
        keep.sort_unstable();
        Ok(keep)
    }

    /// The model of the modes [`Candidates::select`] keeps.
    fn model(&self, n_modes: usize, count: usize, rpm: f64) -> Result<BladeModel> {
        Ok(self.build(&self.select(n_modes, count, rpm)?))
    }

    /// The model of the modes `keep`.
    fn build(&self, keep: &[usize]) -> BladeModel {
        let kept: Vec<&Item> = keep.iter().map(|&i| &self.items[i]).collect();
        let count = kept.len();
        let participation = |x: &Item| x.s_t * x.s_t + x.s_r * x.s_r;
        let below = 3.0 * self.omega;
        let total: f64 = self.items.iter().filter(|x| x.freq <= below).map(participation).sum();
        let held: f64 = kept.iter().filter(|x| x.freq <= below).map(|x| participation(x)).sum();
        let diag = |f: &dyn Fn(&Item) -> f64| Mat::from_fn(count, count, |i, j| if i == j { f(kept[i]) } else { 0.0 });
        BladeModel {
            omega: self.omega,
            mass: Mat::identity(count, count),
            damping: diag(&|x| -(x.roots.0 + x.roots.1).re + 0.0),
            stiffness: diag(&|x| (x.roots.0 * x.roots.1).re + 0.0),
            s_r: kept.iter().map(|x| x.s_r).collect(),
            s_t: kept.iter().map(|x| x.s_t).collect(),
            roots: kept.iter().map(|x| x.roots).collect(),
            names: kept.iter().map(|x| x.name.clone()).collect(),
            imag_fraction: kept.iter().map(|x| x.lost).collect(),
            represented: if total > 0.0 { (held / total).min(1.0) } else { 1.0 },
            blade_mass: self.moving_mass,
        }
    }
}

/// The share of the largest in-plane first moment (`s_t² + s_r²`) above
/// which a flap or torsion mode joins the kept lag modes: a veer's partner
/// carries 5-60 % (the bearingless example at 200-300 rpm), and 0.9 % still
/// matters there at 330 rpm, where its fixed-frame images lie close to the
/// lag mode's (without it the least damping ratio is off by 6.8e-3); the
/// paper's Case II torsion mode, 1.2e-3 at rest beside the second lag mode
/// and 1e-4 in flight, is left out.
pub const COUPLED: f64 = 2e-3;

/// The mass one blade moves with the hub (kg): the blade's, its root
/// hardware's point masses and its flexbeams'.
pub(crate) fn moving_mass(rotor: &Rotor, op: &Operating) -> Result<f64> {
    Ok(first_moment_rows(rotor, op)?.2)
}

/// A blade mode candidate: natural frequency, roots, vector, name, lag-dominated.
type Candidate = (f64, (c64, c64), Vec<c64>, String, bool);

/// First-moment rows over every coordinate of the assembled system (the
/// blade's, then the retention's own): lead `∫ m v ds` and radial
/// `−sin β_c ∫ m w ds` of the blade, the root hardware (its point's lead and
/// vertical displacement) and a flexbeam with mass (docs/theory.md §7);
/// with the mass they move, the blade's plus the hardware's and flexbeams'.
fn first_moment_rows(rotor: &Rotor, op: &Operating) -> Result<(Vec<f64>, Vec<f64>, f64)> {
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    let rows = rotor.retention().rows_on(bm.tension_root, op.omega(), op.collective(), &rotor.root_frame(op));
    first_moment_rows_from(rotor, op, &bm, rows)
}

/// [`first_moment_rows`] from the retention's rows at `op`.
fn first_moment_rows_from(
    rotor: &Rotor,
    op: &Operating,
    bm: &crate::blade::BladeMatrices,
    mut rows: crate::retention::RootRows,
) -> Result<(Vec<f64>, Vec<f64>, f64)> {
    let lay = rotor.blade().layout();
    let (fv, fw) = rotor.blade().first_moment_rows();
    let sb = op.coning().sin();
    rows.check()?;
    rows.keep_resolved(crate::assembly::blade_top(bm, op.omega()));
    let n = lay.n() + rows.attached_len();
    let mut st = vec![0.0; n];
    let mut sw = vec![0.0; n];
    // Over the bending coordinates (lag and flap; a twisted blade's coupled
    // shapes move both); with section offsets or point-mass geometry over
    // torsion too, and radially (docs/theory.md §7).
    let mut blade_radial = None;
    if rotor.blade().has_geometry() {
        let (lead, radial) = rotor.blade().first_moment_rows_at(op.collective(), op.coning());
        st[..lead.len()].copy_from_slice(&lead);
        blade_radial = Some(radial);
    } else {
        st[..fv.len()].copy_from_slice(&fv);
        sw[..fw.len()].copy_from_slice(&fw);
    }
    let idx = lay.root();
    let mut mass = rotor.blade().total_mass();
    for p in rotor.retention().parts() {
        if let Some((m, at)) = p.kind.element().mass() {
            let (gv, gw) = (point_row(at, [0.0, 1.0, 0.0]), point_row(at, [0.0, 0.0, 1.0]));
            for t in 0..5 {
                st[idx[t]] += m * gv[t];
                sw[idx[t]] += m * gw[t];
            }
            mass += m;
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
    let mut sr: Vec<f64> = sw.into_iter().map(|x| -sb * x).collect();
    if let Some(radial) = blade_radial {
        // The blade's own row is radial already (the hardware's and
        // flexbeams' are vertical, turned above).
        for (o, r) in sr.iter_mut().zip(radial) {
            *o += r;
        }
    }
    Ok((st, sr, mass))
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
