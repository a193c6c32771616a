//! The tracker every diagram shares (Campbell diagrams, parameter sweeps,
//! Coleman diagrams): chains started at a reference point of the path and
//! followed outward, each link a minimum-cost assignment of the chains'
//! modes to the next point's, with the step halved where the assignment is
//! ambiguous (docs/theory.md, "Tracking"). What a link costs and when it
//! is ambiguous is the point type's ([`Station`]).

use faer::c64;

use super::matching::assign_flat;
use super::step::Step;
use crate::error::Result;

/// A solved point of a path as the tracker links it to the next.
pub(crate) trait Station: Sized {
    /// What a path fixes for all its links (the tracked range; the chains'
    /// names at the reference).
    type Context: Sync;
    /// What a link's costs leave for its ambiguity test (the MACs).
    type Link;
    /// Halvings of one step at most.
    const MAX_DEPTH: usize;
    /// Whether a chain with no mode at this point is still offered the
    /// next point's modes (by its character alone), or stays lost.
    const FOLLOWS_LOST: bool;
    /// The path parameters of the point (two points' midpoint is solved
    /// where a link is ambiguous).
    fn at(&self) -> &[f64];
    /// Number of modes (candidates) at the point.
    fn len(&self) -> usize;
    /// The costs of following each chain (its index and its mode here) to
    /// each mode of `next`, row by row over `width ≥ next.len()` columns
    /// (a column past `next.len()`: the chain is lost).
    fn costs(
        &self,
        chains: &[(usize, Option<usize>)],
        next: &Self,
        ctx: &Self::Context,
    ) -> (Vec<f64>, usize, Self::Link);
    /// Whether the assignment (`assigned[r]`: the column of row `r`) is
    /// ambiguous enough to halve the step.
    fn ambiguous(
        &self,
        chains: &[(usize, Option<usize>)],
        next: &Self,
        assigned: &[usize],
        link: &Self::Link,
        ctx: &Self::Context,
    ) -> bool;
}

/// Solves a point of the path given its parameters.
pub(crate) type Solver<'a, S> = dyn Fn(&[f64]) -> Result<S> + Sync + 'a;

/// Links the chains at `a` (mode index per chain, `None` once lost) to the
/// modes at `b`, halving the step (a solve at the midpoint) where the
/// assignment is ambiguous, at most [`Station::MAX_DEPTH`] times.
pub(crate) fn link<S: Station>(
    solve: &Solver<'_, S>,
    a: &S,
    at_a: &[Option<usize>],
    b: &S,
    ctx: &S::Context,
    depth: usize,
    refinements: &mut usize,
) -> Result<Vec<Option<usize>>> {
    let chains: Vec<(usize, Option<usize>)> =
        at_a.iter().enumerate().filter(|(_, i)| S::FOLLOWS_LOST || i.is_some()).map(|(c, &i)| (c, i)).collect();
    let (cost, width, info) = a.costs(&chains, b, ctx);
    let p = assign_flat(&cost, chains.len(), width);
    if depth < S::MAX_DEPTH && a.ambiguous(&chains, b, &p, &info, ctx) {
        let x: Vec<f64> = a.at().iter().zip(b.at()).map(|(u, v)| 0.5 * (u + v)).collect();
        if x != a.at() && x != b.at() {
            let mid = solve(&x)?;
            *refinements += 1;
            let at_mid = link(solve, a, at_a, &mid, ctx, depth + 1, refinements)?;
            return link(solve, &mid, &at_mid, b, ctx, depth + 1, refinements);
        }
    }
    let mut out = vec![None; at_a.len()];
    for (r, &(c, _)) in chains.iter().enumerate() {
        out[c] = p.get(r).copied().filter(|&j| j < b.len());
    }
    Ok(out)
}

/// Every mode at `steps[reference]` starts a chain, followed to the last
/// point and back to the first: `[point][chain]` (the mode of each chain
/// there, `None` where it was lost), and the refining solves made.
pub(crate) fn follow<S: Station>(
    steps: &[S],
    reference: usize,
    solve: &Solver<'_, S>,
    ctx: &S::Context,
) -> Result<(Vec<Vec<Option<usize>>>, usize)> {
    let ns = steps.len();
    let n = steps.get(reference).map_or(0, |s| s.len());
    let mut at: Vec<Vec<Option<usize>>> = vec![vec![None; n]; ns];
    if ns == 0 {
        return Ok((at, 0));
    }
    at[reference] = (0..n).map(Some).collect();
    let mut refinements = 0;
    for k in reference + 1..ns {
        at[k] = link(solve, &steps[k - 1], &at[k - 1], &steps[k], ctx, 0, &mut refinements)?;
    }
    for k in (0..reference).rev() {
        at[k] = link(solve, &steps[k + 1], &at[k + 1], &steps[k], ctx, 0, &mut refinements)?;
    }
    Ok((at, refinements))
}

/// Cost of leaving a chain unassigned (it is lost): above any real match.
const LOST: f64 = 0.98;

/// `|x − y|` (no overflow at rotor frequencies: no need for hypot).
fn dist(x: c64, y: c64) -> f64 {
    let d = x - y;
    (d.re * d.re + d.im * d.im).sqrt()
}

/// A Campbell diagram's or a sweep's point: costs `1 − MAC` (plus 1e-3 of
/// the relative eigenvalue distance, which breaks ties between nearly
/// parallel shapes: repeated or zero roots); ambiguous where a chain near
/// the tracked range (below 1.25× the `n`-th lowest frequency, the
/// context) matches below 0.8 or a second mode above 0.25 and nearer than
/// the assigned one allows (docs/theory.md, "Tracking"), or where two
/// coupled oscillatory curves change order (a crossing or a veering).
impl Station for Step {
    type Context = usize;
    type Link = faer::Mat<f64>;
    const MAX_DEPTH: usize = 7;
    const FOLLOWS_LOST: bool = false;

    fn at(&self) -> &[f64] {
        &self.x
    }

    fn len(&self) -> usize {
        self.cands.len()
    }

    fn costs(&self, chains: &[(usize, Option<usize>)], b: &Step, _: &usize) -> (Vec<f64>, usize, faer::Mat<f64>) {
        let all = self.macs(b);
        let width = b.cands.len() + chains.len();
        let mut cost = vec![LOST; chains.len() * width];
        for (r, &(_, i)) in chains.iter().enumerate() {
            let Some(i) = i else { continue };
            let (la, na) = (self.cands[i].lambda, self.cands[i].abs);
            for (j, cb) in b.cands.iter().enumerate() {
                let gap = dist(la, cb.lambda) / (na + cb.abs + f64::MIN_POSITIVE);
                cost[r * width + j] = 1.0 - all[(i, j)] + 1e-3 * gap;
            }
        }
        (cost, width, all)
    }

    fn ambiguous(
        &self,
        chains: &[(usize, Option<usize>)],
        b: &Step,
        p: &[usize],
        all: &faer::Mat<f64>,
        n_modes: &usize,
    ) -> bool {
        let a = self;
        let m = b.cands.len();
        let rows: Vec<usize> = chains.iter().map(|c| c.1.unwrap_or(0)).collect();
        let cut = 1.25 * a.nth_frequency(*n_modes).max(b.nth_frequency(*n_modes));
        let mac = |r: usize, j: usize| all[(rows[r], j)];
        let relevant = |i: usize| a.cands[i].abs <= cut;
        let same = |k: usize, j: usize| {
            let (x, y) = (&b.cands[k], &b.cands[j]);
            dist(x.lambda, y.lambda) <= 1e-6 * x.abs.max(y.abs)
        };
        let mut own_b: Option<faer::Mat<f64>> = None;
        for (r, &i) in rows.iter().enumerate() {
            if !relevant(i) {
                continue;
            }
            let Some(&j) = p.get(r).filter(|&&j| j < m) else { return true };
            let best = mac(r, j);
            if best < 0.8 {
                return true;
            }
            // A second candidate k is ambiguous when the chain's shape is
            // nearer to it than b's own mode j is (0.25 of the way from
            // MAC(j, k) to 1): modes of a damped gyroscopic rotor are not
            // mass-orthogonal, and a MAC they share is no ambiguity.
            for k in (0..m).filter(|&k| k != j && !same(k, j)) {
                let x = mac(r, k);
                if x > 0.25 {
                    let own = own_b.get_or_insert_with(|| b.macs(b))[(j, k)];
                    if x - own > 0.25 * (1.0 - own) {
                        return true;
                    }
                }
            }
        }
        for r1 in 0..rows.len() {
            for r2 in r1 + 1..rows.len() {
                let (i1, i2) = (rows[r1], rows[r2]);
                let (Some(&j1), Some(&j2)) = (p.get(r1), p.get(r2)) else { continue };
                if j1 >= m || j2 >= m || !(relevant(i1) || relevant(i2)) {
                    continue;
                }
                let (ca1, ca2, cb1, cb2) = (&a.cands[i1], &a.cands[i2], &b.cands[j1], &b.cands[j2]);
                if ca1.real || ca2.real || cb1.real || cb2.real {
                    continue;
                }
                let coupled = mac(r1, j2).max(mac(r2, j1)) > 1e-8;
                if (ca1.abs - ca2.abs) * (cb1.abs - cb2.abs) < 0.0 && coupled {
                    return true;
                }
            }
        }
        false
    }
}
