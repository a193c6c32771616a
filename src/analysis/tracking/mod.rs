//! Modes followed over a sequence of solves (Campbell diagrams, parameter
//! sweeps): mass-weighted MAC and a Hungarian assignment
//! (docs/theory.md, "Tracking").

use std::borrow::Cow;
use std::sync::Arc;

use faer::{c64, Mat};

use crate::assembly::Method;
use crate::blade::BladeMatrices;
use crate::eigen::{classify, RootKind};
use crate::error::{Error, Result};
use crate::modes::{dominant, ModeKind, Modes};
use crate::rotor::{Light, Operating, Reduced, Rotor};

/// Mass-weighted modal assurance criterion of two complex vectors:
/// `|aᴴ A b|² / ((aᴴ A a)(bᴴ A b))`.
pub fn mac(a: &[c64], b: &[c64], mass: &Mat<f64>) -> f64 {
    let (ma, mb) = (weighted(a, mass), weighted(b, mass));
    mac_weighted(a, &ma, b, &mb)
}

/// `A x` for a real symmetric `A`.
fn weighted(x: &[c64], mass: &Mat<f64>) -> Vec<c64> {
    let n = x.len();
    (0..n)
        .map(|i| {
            let mut r = c64::new(0.0, 0.0);
            for j in 0..n {
                r += x[j] * mass[(i, j)];
            }
            r
        })
        .collect()
}

fn dot(x: &[c64], y: &[c64]) -> c64 {
    x.iter().zip(y).fold(c64::new(0.0, 0.0), |s, (a, b)| s + a.conj() * b)
}

/// MAC from the vectors and their mass products (`ma = A a`, `mb = A b`).
fn mac_weighted(a: &[c64], ma: &[c64], b: &[c64], mb: &[c64]) -> f64 {
    let ab = dot(a, mb).norm_sqr();
    let (aa, bb) = (dot(a, ma).re, dot(b, mb).re);
    if aa <= 0.0 || bb <= 0.0 {
        0.0
    } else {
        ab / (aa * bb)
    }
}

/// Minimum-cost assignment of each row to a distinct column (rows ≤
/// columns), Hungarian algorithm (Kuhn-Munkres with potentials).
pub fn assign(cost: &[Vec<f64>]) -> Vec<usize> {
    let m = cost.first().map_or(0, |r| r.len());
    let flat: Vec<f64> = cost.iter().flat_map(|r| r.iter().copied()).collect();
    assign_flat(&flat, cost.len(), m)
}

/// [`assign`] of an `n × m` cost matrix stored row by row.
fn assign_flat(cost: &[f64], n: usize, m: usize) -> Vec<usize> {
    if n == 0 {
        return vec![];
    }
    let inf = f64::INFINITY;
    // Potentials u (rows), v (columns) and the column minima in one buffer;
    // the matching and the path in another.
    let mut reals = vec![0.0; n + 1 + 2 * (m + 1)];
    let (u, rest) = reals.split_at_mut(n + 1);
    let (v, minv) = rest.split_at_mut(m + 1);
    let mut ints = vec![0usize; 2 * (m + 1)];
    let (p, way) = ints.split_at_mut(m + 1);
    let mut used = vec![false; m + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        minv.fill(inf);
        used.fill(false);
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let mut delta = inf;
            let mut j1 = 0;
            for j in 1..=m {
                if !used[j] {
                    let cur = cost[(i0 - 1) * m + j - 1] - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=m {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![0usize; n];
    for j in 1..=m {
        if p[j] > 0 {
            out[p[j] - 1] = j - 1;
        }
    }
    out
}

/// Modes followed over a path of solves (a Campbell diagram or a parameter
/// sweep), `[step][curve]`. Curves are the lowest modes at a reference step,
/// followed to every other step by mass-weighted MAC with a Hungarian
/// assignment (docs/theory.md, "Tracking"): a curve keeps its identity
/// through crossings, through stretches where it is a real root (zero roots
/// at rest, an overdamped mode, a divergence) and through veerings, where the
/// step is refined locally until the assignment is unambiguous.
#[derive(Debug, Clone, PartialEq)]
pub struct Tracked {
    /// Natural frequency `|λ|` (rad/s); 0 where the curve is a real root;
    /// NaN only where a curve could not be followed (named in `warnings`).
    pub frequency: Vec<Vec<f64>>,
    /// Damping ratio `−Re λ/|λ|` (±1 on a real root, 0 on a zero root).
    pub damping_ratio: Vec<Vec<f64>>,
    /// Real part `Re λ` (1/s), kept on real roots.
    pub real_part: Vec<Vec<f64>>,
    /// The mode's name at each step ("lag 1", …; "real" on a real root).
    pub kind: Vec<Vec<String>>,
    /// Kinetic-energy fractions `(lag, flap, torsion)` at each step.
    pub energy: Vec<Vec<[f64; 3]>>,
    /// Each curve's name at the reference step (at the nearest step where it
    /// oscillates, if it is a real root there).
    pub names: Vec<String>,
    /// The names with kinetic-energy shares beside them where no family holds
    /// 60 % ([`crate::modes::label`]).
    pub labels: Vec<String>,
    /// Index of the reference step.
    pub reference: usize,
    /// Rotor speed of each step (rad/s).
    pub omega: Vec<f64>,
    /// Curves whose name changes over the path, curves that could not be
    /// followed.
    pub warnings: Vec<String>,
    /// Extra solves made to refine the step where the assignment was
    /// ambiguous.
    pub refinements: usize,
}

struct Candidate {
    lambda: c64,
    /// `|λ|`.
    abs: f64,
    /// `vectorᴴ A vector`.
    norm: f64,
    /// The mode's name; `None` on a real root.
    kind: Option<ModeKind>,
    energy: [f64; 3],
    real: bool,
}

impl Candidate {
    /// The name tracking reports ("real" on a real root).
    fn name(&self) -> String {
        self.kind.map_or_else(|| "real".to_string(), |k| k.to_string())
    }
}

/// Candidates' vectors in the full coordinates `q` (columns): real and
/// imaginary parts and `A` times them.
#[derive(Clone)]
struct Full {
    re: Mat<f64>,
    im: Mat<f64>,
    are: Mat<f64>,
    aim: Mat<f64>,
}

/// The candidates' vectors of a step.
enum Vectors {
    /// In `q` ([`Full`]).
    Full(Full),
    /// Real, in the mass-orthonormal coordinates `y` of one cached
    /// reduction ([`Light`]): on the same reduction `qᴴAq' = yᵀy'`, so the
    /// MAC of two such steps is a plain dot product. `bm` and `reduced`
    /// map them to `q` against a step on another reduction.
    Light { y: Mat<f64>, yt: Mat<f64>, bm: Arc<BladeMatrices>, reduced: Arc<Reduced>, root: [usize; 5] },
}

/// One solved point of the path.
struct Step {
    x: Vec<f64>,
    omega: f64,
    cands: Vec<Candidate>,
    vectors: Vectors,
}

impl Step {
    /// The candidates of a solve: its lowest `keep` oscillatory modes (all
    /// with `keep = usize::MAX`) and every real root, with their mass
    /// products formed as two real matrix products.
    fn new(x: Vec<f64>, m: &Modes, mass: &Mat<f64>, keep: usize) -> Step {
        let n = m.vectors.nrows();
        let n_osc = m.len().min(keep);
        let cols: Vec<(&Mat<c64>, usize)> =
            (0..n_osc).map(|k| (&m.vectors, k)).chain((0..m.real_roots.len()).map(|k| (&m.real_vectors, k))).collect();
        let re = Mat::<f64>::from_fn(n, cols.len(), |r, k| cols[k].0[(r, cols[k].1)].re);
        let im = Mat::<f64>::from_fn(n, cols.len(), |r, k| cols[k].0[(r, cols[k].1)].im);
        let (are, aim) = (mass * &re, mass * &im);
        let cands = cols
            .iter()
            .enumerate()
            .map(|(k, &(_, c))| {
                let d = |x: &Mat<f64>, y: &Mat<f64>| -> f64 {
                    x.col_as_slice(k).iter().zip(y.col_as_slice(k)).map(|(a, b)| a * b).sum()
                };
                let norm = d(&re, &are) + d(&im, &aim);
                let real = k >= n_osc;
                let (lambda, kind, energy) = if real {
                    (c64::new(m.real_roots[c], 0.0), None, m.real_energy_fractions[c])
                } else {
                    (m.eigenvalues[c], Some(m.kinds[c]), m.energy_fractions[c])
                };
                Candidate { lambda, abs: lambda.norm(), norm, kind, energy, real }
            })
            .collect();
        Step { x, omega: m.omega, cands, vectors: Vectors::Full(Full { re, im, are, aim }) }
    }

    /// The candidates of a symmetric solve on a cached reduction, sorted,
    /// classified and named exactly as [`Modes`] sorts, classifies and
    /// names the spectrum [`crate::eigen::symmetric_quadratic`] gives
    /// (oscillatory modes by `|λ|`, named by their dominant kinetic-energy
    /// family and counted per family; real and static roots ascending),
    /// without forming the modes in `q`.
    fn from_light(x: Vec<f64>, light: Light, keep: usize) -> Step {
        let lambda: Vec<c64> = light.roots().map(|r| r.0).collect();
        // Root i belongs to mode i / 2; the conjugate of an oscillatory
        // root has no vector.
        let vector = |i: usize| (i % 2 == 0 || light.w2[i / 2] < 0.0).then_some(i / 2);
        let kinds = classify(&lambda, light.omega_ref);
        // |λ| once per root (the sort would take it per comparison).
        let abs: Vec<f64> = lambda.iter().map(|l| l.norm()).collect();
        let mut osc: Vec<usize> = (0..lambda.len()).filter(|&i| kinds[i] == RootKind::Oscillatory).collect();
        osc.sort_by(|&i, &j| abs[i].total_cmp(&abs[j]));
        let mut real: Vec<(f64, usize)> = Vec::new();
        for (i, k) in kinds.iter().enumerate() {
            match k {
                RootKind::Real => real.push((lambda[i].re, i)),
                RootKind::Zero => real.push((0.0, i)),
                _ => {}
            }
        }
        real.sort_by(|a, b| a.0.total_cmp(&b.0));
        let energy = |v: Option<usize>| v.map_or([0.0; 3], |k| light.energy[k]);
        let n_osc = osc.len().min(keep);
        let m = light.y.nrows();
        let mut y = Mat::<f64>::zeros(m, n_osc + real.len());
        let mut cands = Vec::with_capacity(n_osc + real.len());
        // Names counted per family in the order of |λ|, as Modes counts
        // them (the kept modes are the lowest, so the count over them is
        // the count over all).
        let mut count = [0usize; 3];
        let picked =
            osc[..n_osc].iter().map(|&i| (i, lambda[i])).chain(real.iter().map(|&(v, i)| (i, c64::new(v, 0.0))));
        for (c, (i, lam)) in picked.enumerate() {
            let v = vector(i);
            let mut norm = 0.0;
            if let Some(k) = v {
                let (src, dst) = (light.y.col_as_slice(k), y.col_as_slice_mut(c));
                dst.copy_from_slice(src);
                norm = src.iter().map(|a| a * a).sum();
            }
            let kind = (c < n_osc).then(|| {
                let family = dominant(energy(v));
                let n = &mut count[family as usize];
                *n += 1;
                ModeKind { family, index: *n }
            });
            cands.push(Candidate { lambda: lam, abs: lam.norm(), norm, kind, energy: energy(v), real: c >= n_osc });
        }
        let root = light.bm.layout.root();
        let yt = y.transpose().to_owned();
        Step {
            x,
            omega: light.omega,
            cands,
            vectors: Vectors::Light { y, yt, bm: light.bm, reduced: light.reduced, root },
        }
    }

    /// The candidates' vectors in `q`.
    fn full(&self) -> Cow<'_, Full> {
        match &self.vectors {
            Vectors::Full(f) => Cow::Borrowed(f),
            Vectors::Light { y, bm, reduced, root, .. } => {
                let mut re = Mat::<f64>::zeros(bm.a.nrows(), y.ncols());
                for c in 0..y.ncols() {
                    reduced.full(*root, y.col_as_slice(c), re.col_as_slice_mut(c));
                }
                let im = Mat::<f64>::zeros(re.nrows(), re.ncols());
                let are = &bm.a * &re;
                let aim = im.clone();
                Cow::Owned(Full { re, im, are, aim })
            }
        }
    }

    /// Every candidate's MAC with every candidate of `other`: `[i][j]`. On
    /// the same reduction one real product of the `y`; otherwise four real
    /// matrix products in `q`.
    fn macs(&self, other: &Step) -> Mat<f64> {
        let (na, nb) = (self.cands.len(), other.cands.len());
        let mac = |x: f64, a: f64, b: f64| if a <= 0.0 || b <= 0.0 { 0.0 } else { x / (a * b) };
        if let (Vectors::Light { yt: ya, reduced: ra, .. }, Vectors::Light { y: yb, reduced: rb, .. }) =
            (&self.vectors, &other.vectors)
        {
            if Arc::ptr_eq(ra, rb) {
                // Gᵢⱼ = yᵢ·yⱼ as Yₐᵀ Y_b.
                let mut g = crate::rotor::product(ya, yb);
                for j in 0..nb {
                    for (i, x) in g.col_as_slice_mut(j).iter_mut().enumerate() {
                        *x = mac(*x * *x, self.cands[i].norm, other.cands[j].norm);
                    }
                }
                return g;
            }
        }
        let (a, b) = (self.full(), other.full());
        let re = a.re.transpose() * &b.are + a.im.transpose() * &b.aim;
        let im = a.re.transpose() * &b.aim - a.im.transpose() * &b.are;
        Mat::from_fn(na, nb, |i, j| {
            mac(re[(i, j)].powi(2) + im[(i, j)].powi(2), self.cands[i].norm, other.cands[j].norm)
        })
    }

    /// The `n`-th lowest oscillatory natural frequency (or the highest):
    /// the oscillatory candidates come first, ascending in `|λ|`.
    fn nth_frequency(&self, n: usize) -> f64 {
        let n_osc = self.cands.iter().take_while(|c| !c.real).count();
        match n_osc {
            0 => 0.0,
            _ => self.cands[n.saturating_sub(1).min(n_osc - 1)].abs,
        }
    }
}

/// Cost of leaving a chain unassigned (it is lost): above any real match.
const LOST: f64 = 0.98;
/// Deepest local refinement: a step is halved at most this many times.
const MAX_DEPTH: usize = 7;

/// Solves a point of the path given its parameters.
type Solver<'a> = dyn Fn(&[f64]) -> Result<Step> + Sync + 'a;

/// Links the chains at `a` (candidate index per chain, `None` once lost) to
/// the candidates at `b`, refining the step where the assignment is
/// ambiguous for a chain near the tracked range.
fn link(
    solve: &Solver<'_>,
    a: &Step,
    at_a: &[Option<usize>],
    b: &Step,
    n_modes: usize,
    depth: usize,
    refinements: &mut usize,
) -> Result<Vec<Option<usize>>> {
    let rows: Vec<(usize, usize)> = at_a.iter().enumerate().filter_map(|(c, &i)| i.map(|i| (c, i))).collect();
    let m = b.cands.len();
    // Chains near the tracked range: below 1.25× the n-th lowest frequency.
    let cut = 1.25 * a.nth_frequency(n_modes).max(b.nth_frequency(n_modes));
    let all = a.macs(b);
    let mac = |r: usize, j: usize| all[(rows[r].1, j)];
    // |x − y| (no overflow at rotor frequencies: no need for hypot).
    let dist = |x: c64, y: c64| {
        let d = x - y;
        (d.re * d.re + d.im * d.im).sqrt()
    };
    let width = m + rows.len();
    let mut cost = vec![LOST; rows.len() * width];
    for (r, &(_, i)) in rows.iter().enumerate() {
        let (la, na) = (a.cands[i].lambda, a.cands[i].abs);
        for (j, cb) in b.cands.iter().enumerate() {
            // The eigenvalue's distance breaks ties between nearly
            // parallel shapes (repeated or zero roots).
            let gap = dist(la, cb.lambda) / (na + cb.abs + f64::MIN_POSITIVE);
            cost[r * width + j] = 1.0 - all[(i, j)] + 1e-3 * gap;
        }
    }
    let p = assign_flat(&cost, rows.len(), width);
    let relevant = |i: usize| a.cands[i].abs <= cut;
    let same = |k: usize, j: usize| {
        let (x, y) = (&b.cands[k], &b.cands[j]);
        dist(x.lambda, y.lambda) <= 1e-6 * x.abs.max(y.abs)
    };
    let mut ambiguous = false;
    for (r, &(_, i)) in rows.iter().enumerate() {
        if !relevant(i) {
            continue;
        }
        let Some(&j) = p.get(r).filter(|&&j| j < m) else {
            ambiguous = true;
            continue;
        };
        let best = mac(r, j);
        let second = (0..m).filter(|&k| k != j && !same(k, j)).map(|k| mac(r, k)).fold(0.0f64, f64::max);
        if best < 0.8 || second > 0.25 {
            ambiguous = true;
        }
    }
    // Two coupled oscillatory curves that change order between `a` and `b`:
    // a crossing or a veering; refine until it is clear which.
    for r1 in 0..rows.len() {
        for r2 in r1 + 1..rows.len() {
            let (i1, i2) = (rows[r1].1, rows[r2].1);
            let (Some(&j1), Some(&j2)) = (p.get(r1), p.get(r2)) else { continue };
            if j1 >= m || j2 >= m || !(relevant(i1) || relevant(i2)) {
                continue;
            }
            let (ca1, ca2, cb1, cb2) = (&a.cands[i1], &a.cands[i2], &b.cands[j1], &b.cands[j2]);
            if ca1.real || ca2.real || cb1.real || cb2.real {
                continue;
            }
            let before = ca1.abs - ca2.abs;
            let after = cb1.abs - cb2.abs;
            let coupled = mac(r1, j2).max(mac(r2, j1)) > 1e-8;
            if before * after < 0.0 && coupled {
                ambiguous = true;
            }
        }
    }
    let mut out = vec![None; at_a.len()];
    if ambiguous && depth < MAX_DEPTH {
        let x: Vec<f64> = a.x.iter().zip(&b.x).map(|(u, v)| 0.5 * (u + v)).collect();
        if x != a.x && x != b.x {
            let mid = solve(&x)?;
            *refinements += 1;
            let at_mid = link(solve, a, at_a, &mid, n_modes, depth + 1, refinements)?;
            return link(solve, &mid, &at_mid, b, n_modes, depth + 1, refinements);
        }
    }
    for (r, &(c, _)) in rows.iter().enumerate() {
        out[c] = p.get(r).copied().filter(|&j| j < m);
    }
    Ok(out)
}

/// Tracks modes along a path of parameter points: `points[k]` are the
/// parameters of step `k`, `solve` builds and solves a point (it is also
/// called between steps where the step is refined). The curves are the
/// lowest `n_modes` modes at step `reference`, counting a mode that is a
/// real root there but oscillates elsewhere on the path (a divergence, an
/// overdamped stretch) as lowest.
fn track_path<F>(points: &[Vec<f64>], reference: usize, n_modes: usize, solve: F) -> Result<Tracked>
where
    F: Fn(&[f64]) -> Result<Step> + Sync,
{
    use rayon::prelude::*;
    let steps: Vec<Step> = points.par_iter().map(|x| solve(x)).collect::<Result<_>>()?;
    let ns = steps.len();
    if ns == 0 {
        return Err(Error::invalid("rpm", "[]", "at least one point"));
    }
    let reference = reference.min(ns - 1);
    let r = &steps[reference];
    // Every candidate at the reference starts a chain; follow them outward.
    let n_chains = r.cands.len();
    let mut at: Vec<Vec<Option<usize>>> = vec![vec![None; n_chains]; ns];
    at[reference] = (0..n_chains).map(Some).collect();
    let mut refinements = 0;
    for k in reference + 1..ns {
        at[k] = link(&solve, &steps[k - 1], &at[k - 1], &steps[k], n_modes, 0, &mut refinements)?;
    }
    for k in (0..reference).rev() {
        at[k] = link(&solve, &steps[k + 1], &at[k + 1], &steps[k], n_modes, 0, &mut refinements)?;
    }
    let oscillates_at =
        |at: &Vec<Vec<Option<usize>>>, c: usize| (0..ns).any(|k| at[k][c].is_some_and(|i| !steps[k].cands[i].real));
    let oscillates = |c: usize| oscillates_at(&at, c);
    // The lowest n_modes at the reference (a real root there that oscillates
    // elsewhere counts as lowest).
    let mut chosen: Vec<(f64, usize)> = (0..n_chains)
        .filter(|&c| oscillates(c))
        .map(|c| (if r.cands[c].real { 0.0 } else { r.cands[c].lambda.norm() }, c))
        .collect();
    chosen.sort_by(|a, b| a.0.total_cmp(&b.0));
    let available = chosen.len();
    if available < n_modes {
        return Err(Error::invalid("n_modes", n_modes, format!("at most {available} oscillatory modes here")));
    }
    chosen.truncate(n_modes);
    // Curves in the order of their frequency at the first step (then at the
    // reference).
    let first = |c: usize| {
        at[0][c].map_or(f64::INFINITY, |i| {
            let x = &steps[0].cands[i];
            if x.real {
                0.0
            } else {
                x.lambda.norm()
            }
        })
    };
    chosen.sort_by(|a, b| first(a.1).total_cmp(&first(b.1)).then(a.0.total_cmp(&b.0)));
    let curves: Vec<usize> = chosen.iter().map(|c| c.1).collect();
    // On a real stretch a mode is a pair of real roots of nearly the same
    // shape (overdamped, or ±r past a divergence): show the one with the
    // largest real part, the root that dominates the response.
    for (k, step) in steps.iter().enumerate() {
        let mut own: Option<Mat<f64>> = None;
        for &c in &curves {
            let Some(i) = at[k][c].filter(|&i| step.cands[i].real) else { continue };
            let own = own.get_or_insert_with(|| step.macs(step));
            let used: Vec<usize> = curves.iter().filter_map(|&d| at[k][d]).collect();
            let lead = (0..step.cands.len())
                .filter(|&j| step.cands[j].real && !used.contains(&j))
                .filter(|&j| step.cands[j].lambda.re > step.cands[i].lambda.re && own[(i, j)] > 0.5)
                .max_by(|&x, &y| step.cands[x].lambda.re.total_cmp(&step.cands[y].lambda.re));
            if let Some(j) = lead {
                at[k][c] = Some(j);
            }
        }
    }

    let cand = |k: usize, c: usize| at[k][c].map(|i| &steps[k].cands[i]);
    let mut out = Tracked {
        frequency: vec![],
        damping_ratio: vec![],
        real_part: vec![],
        kind: vec![],
        energy: vec![],
        names: vec![],
        labels: vec![],
        reference,
        omega: steps.iter().map(|s| s.omega).collect(),
        warnings: vec![],
        refinements,
    };
    // Names formatted once each (a curve keeps its name over most steps).
    let mut names: Vec<(Option<ModeKind>, String)> = vec![];
    let mut name_of = |x: &Candidate| match names.iter().find(|(k, _)| *k == x.kind) {
        Some((_, n)) => n.clone(),
        None => {
            names.push((x.kind, x.name()));
            x.name()
        }
    };
    let nc = curves.len();
    for k in 0..ns {
        let (mut f, mut z, mut re) = (Vec::with_capacity(nc), Vec::with_capacity(nc), Vec::with_capacity(nc));
        let (mut kd, mut en) = (Vec::with_capacity(nc), Vec::with_capacity(nc));
        for &c in &curves {
            match cand(k, c) {
                Some(x) => {
                    let (l, a) = (x.lambda, x.abs);
                    f.push(if x.real { 0.0 } else { a });
                    z.push(if a > 0.0 { -l.re / a } else { 0.0 });
                    re.push(l.re);
                    kd.push(name_of(x));
                    en.push(x.energy);
                }
                None => {
                    f.push(f64::NAN);
                    z.push(f64::NAN);
                    re.push(f64::NAN);
                    kd.push("lost".into());
                    en.push([0.0; 3]);
                }
            }
        }
        out.frequency.push(f);
        out.damping_ratio.push(z);
        out.real_part.push(re);
        out.kind.push(kd);
        out.energy.push(en);
    }
    for (j, &c) in curves.iter().enumerate() {
        // Name at the reference, or at the nearest step where it oscillates.
        let named = (0..ns)
            .filter_map(|k| cand(k, c).filter(|x| !x.real).map(|x| (k.abs_diff(reference), x)))
            .min_by_key(|(d, _)| *d)
            .map(|(_, x)| x);
        let (name, energy) = named.map_or(("real".to_string(), [0.0; 3]), |x| (x.name(), x.energy));
        let mut label = crate::modes::label(&name, energy);
        if let Some(x) = cand(reference, c).filter(|x| x.real) {
            label.push_str(if x.lambda.re > 0.0 { " (divergent)" } else { " (real root)" });
        }
        out.labels.push(label);
        let mut seen: Vec<ModeKind> = vec![];
        for k in 0..ns {
            if let Some(kind) = cand(k, c).filter(|x| !x.real).and_then(|x| x.kind) {
                if !seen.contains(&kind) {
                    seen.push(kind);
                }
            }
        }
        if seen.len() > 1 {
            let path: Vec<String> = seen.iter().map(|k| k.to_string()).collect();
            out.warnings.push(format!("curve {} ('{name}') changes name along the path: {}", j + 1, path.join(" → ")));
        }
        if let Some(k) = (0..ns).find(|&k| cand(k, c).is_none()) {
            out.warnings.push(format!("curve {} ('{name}') could not be followed to step {k}", j + 1));
        }
        out.names.push(name);
    }
    Ok(out)
}

/// Oscillatory candidates kept per step for `n_modes` curves: the tracked
/// modes can be outranked at another step only by modes that cross them,
/// and a chain far above the tracked range is never one of the curves.
fn kept(n_modes: usize) -> usize {
    2 * n_modes + 4
}

fn solve_point(rotor: &Rotor, op: &Operating, method: Method, x: Vec<f64>, n_modes: usize) -> Result<Step> {
    // Undamped and non-gyroscopic on a cached reduction: the symmetric
    // solve in its mass-orthonormal coordinates, no modes formed in `q`.
    if let Some(light) = rotor.solve_light(op, method)? {
        return Ok(Step::from_light(x, light, kept(n_modes)));
    }
    let m = rotor.modes(op, method)?;
    let bm = rotor.blade_matrices(op.collective(), op.coning())?;
    Ok(Step::new(x, &m, &bm.a, kept(n_modes)))
}

/// Names of the operating parameters a sweep accepts besides the
/// retention's own.
pub const OPERATING_PARAMS: [&str; 3] = ["rpm", "collective_deg", "coning_deg"];

/// The rotor and operating point with one named parameter set: an
/// operating parameter (`rpm`, `collective_deg`, `coning_deg`) or any
/// retention parameter.
pub fn with_param(rotor: &Rotor, op: &Operating, name: &str, value: f64) -> Result<(Rotor, Operating)> {
    let mut op = *op;
    match name {
        "rpm" => op.rpm = value,
        "collective_deg" => op.collective_deg = value,
        "coning_deg" => op.coning_deg = value,
        _ => return Ok((rotor.with_retention(rotor.retention().with_params(&[(name, value)])?), op)),
    }
    Ok((rotor.clone(), op))
}

/// Campbell diagram: `n_modes` modes tracked over `rpms`. The curves are
/// the lowest modes at the reference speed, `op.rpm` when it is positive
/// (the operating speed; the nearest of `rpms`), else the highest of
/// `rpms`; a mode born at speed (a rigid flap or lag mode from a zero root
/// at rest, an overdamped lag mode) or lost to divergence is kept over the
/// whole range, with frequency 0 where it is a real root.
pub fn campbell(rotor: &Rotor, rpms: &[f64], n_modes: usize, op: &Operating, method: Method) -> Result<Tracked> {
    let reference = if op.rpm > 0.0 {
        (0..rpms.len()).min_by(|&i, &j| (rpms[i] - op.rpm).abs().total_cmp(&(rpms[j] - op.rpm).abs()))
    } else {
        (0..rpms.len()).max_by(|&i, &j| rpms[i].total_cmp(&rpms[j]))
    }
    .unwrap_or(0);
    let points: Vec<Vec<f64>> = rpms.iter().map(|&r| vec![r]).collect();
    rotor.prepare(&Operating { rpm: rpms.first().copied().unwrap_or(0.0), ..*op })?;
    track_path(&points, reference, n_modes, |x| {
        solve_point(rotor, &Operating { rpm: x[0], ..*op }, method, x.to_vec(), n_modes)
    })
}

/// A sweep over one or two named parameters (grid: the first varies
/// fastest; tracking follows a serpentine path so neighbours stay adjacent,
/// refined between neighbours where the assignment is ambiguous). The
/// curves are the lowest modes at the first point. Returns the tracked
/// result in the grid's row-major order (`[i2 * n1 + i1]`).
pub fn sweep(
    rotor: &Rotor,
    op: &Operating,
    params: &[(&str, &[f64])],
    n_modes: usize,
    method: Method,
) -> Result<Tracked> {
    let (_, v1) = params.first().ok_or_else(|| Error::invalid("parameter", "none", "at least one parameter"))?;
    let second = params.get(1);
    let outer: Vec<f64> = second.map_or(vec![f64::NAN], |(_, v2)| v2.to_vec());
    let n1 = v1.len();
    let mut points = vec![];
    let mut index = vec![];
    for (i2, &x2) in outer.iter().enumerate() {
        let row: Vec<usize> = if i2 % 2 == 0 { (0..n1).collect() } else { (0..n1).rev().collect() };
        for i1 in row {
            points.push(if second.is_some() { vec![v1[i1], x2] } else { vec![v1[i1]] });
            index.push(i2 * n1 + i1);
        }
    }
    // Check every name and value before solving.
    for x in &points {
        at_point(rotor, op, params, x)?;
    }
    if let Some(x) = points.first() {
        let (r, o) = at_point(rotor, op, params, x)?;
        r.prepare(&o)?;
    }
    let t = track_path(&points, 0, n_modes, |x| {
        let (r, o) = at_point(rotor, op, params, x)?;
        solve_point(&r, &o, method, x.to_vec(), n_modes)
    })?;
    // Back to grid order.
    let mut order = vec![0usize; index.len()];
    for (pos, &g) in index.iter().enumerate() {
        order[g] = pos;
    }
    let pick = |v: &Vec<Vec<f64>>| order.iter().map(|&p| v[p].clone()).collect::<Vec<_>>();
    Ok(Tracked {
        frequency: pick(&t.frequency),
        damping_ratio: pick(&t.damping_ratio),
        real_part: pick(&t.real_part),
        kind: order.iter().map(|&p| t.kind[p].clone()).collect(),
        energy: order.iter().map(|&p| t.energy[p].clone()).collect(),
        omega: order.iter().map(|&p| t.omega[p]).collect(),
        reference: index[t.reference],
        ..t
    })
}

/// The rotor and operating point at one point of a sweep.
fn at_point(rotor: &Rotor, op: &Operating, params: &[(&str, &[f64])], x: &[f64]) -> Result<(Rotor, Operating)> {
    let (mut r, mut o) = (rotor.clone(), *op);
    for ((name, _), &value) in params.iter().zip(x) {
        (r, o) = with_param(&r, &o, name, value)?;
    }
    Ok((r, o))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::blade::{Basis, ModeCounts};
    use crate::retention::Retention;

    #[test]
    fn light_steps_on_different_reductions_track_through_q() {
        // A collective sweep of an undamped, unconed cantilever: every point
        // takes the light symmetric path, each on its own reduction (the
        // blade's matrices change with θ₀), so consecutive steps are matched
        // through their shapes in q. The tracked frequencies must be the
        // general state form's (eigen::quadratic of the assembled system) at
        // every point to 1e-9.
        let blade =
            crate::paper::blade(false, ModeCounts::new(4, 6, 2)).unwrap().with_basis(Basis::enriched()).unwrap();
        let rotor = Rotor::new(blade, Retention::clamped());
        let op = Operating::rpm(286.0);
        let values: Vec<f64> = (0..=10).map(|i| 1.5 * i as f64).collect();
        let t = sweep(&rotor, &op, &[("collective_deg", &values)], 6, Method::Lagrange).unwrap();
        assert!(rotor.reductions() >= values.len());
        for (k, &deg) in values.iter().enumerate() {
            let at = Operating { collective_deg: deg, ..op };
            let (_, sys) = rotor.system(&at, Method::Lagrange).unwrap();
            let (a, b, c) = sys.reduced();
            let lam = crate::eigen::quadratic(&a, &b, &c, false).unwrap().lambda;
            let mut g: Vec<f64> = lam.iter().filter(|l| l.im > 1e-9 * l.norm()).map(|l| l.norm()).collect();
            g.sort_by(f64::total_cmp);
            let mut f = t.frequency[k].clone();
            f.sort_by(f64::total_cmp);
            for (x, y) in f.iter().zip(&g) {
                assert!((x / y - 1.0).abs() <= 1e-9, "{deg} deg: {x} vs {y}");
            }
        }
    }
}
