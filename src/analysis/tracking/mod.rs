//! Modes followed over a sequence of solves (Campbell diagrams, parameter
//! sweeps): mass-weighted MAC and a Hungarian assignment
//! (docs/theory.md, "Tracking").

mod link;
mod matching;
mod step;

use faer::Mat;

use crate::assembly::Method;
use crate::error::{Error, Result};
use crate::modes::ModeKind;
use crate::rotor::{Operating, Rotor};
pub(crate) use link::{follow, Station};
pub use matching::{assign, mac};
use step::{Candidate, Step};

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
    let (mut at, refinements) = follow(&steps, reference, &solve, &n_modes)?;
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
    // Damped or gyroscopic on a cached reduction: eigenvalues by the
    // Hessenberg QR, vectors only for the kept roots.
    if let Some(light) = rotor.solve_damped_light(op, method, kept(n_modes))? {
        return Ok(Step::from_damped(x, light));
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
/// design parameter of the retention or the blade ([`Rotor::with_params`]).
pub fn with_param(rotor: &Rotor, op: &Operating, name: &str, value: f64) -> Result<(Rotor, Operating)> {
    let mut op = *op;
    match name {
        "rpm" => op.rpm = value,
        "collective_deg" => op.collective_deg = value,
        "coning_deg" => op.coning_deg = value,
        _ => return Ok((rotor.with_params(&[(name, value)])?, op)),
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
    super::check_n_modes(n_modes)?;
    if rpms.is_empty() {
        return Err(Error::invalid("rpm", "[] (empty)", "at least one rotor speed"));
    }
    let max = crate::rotor::MAX_RPM;
    if let Some(i) = rpms.iter().position(|r| !(r.is_finite() && (0.0..=max).contains(r))) {
        return Err(Error::invalid(format!("rpm[{i}]"), rpms[i], format!("a rotor speed in [0, {max:e}] rpm")));
    }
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
    super::check_n_modes(n_modes)?;
    let (_, v1) = params.first().ok_or_else(|| Error::invalid("parameter", "none", "at least one parameter"))?;
    for (k, (name, v)) in params.iter().enumerate() {
        if v.is_empty() {
            let field = if k == 0 { "values" } else { "values2" };
            return Err(Error::invalid(field, "[] (empty)", format!("at least one value of `{name}`")));
        }
    }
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
