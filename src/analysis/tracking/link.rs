//! Linking the chains of one step to the candidates of the next, with the
//! step refined where the assignment is ambiguous.

use faer::c64;

use super::matching::assign_flat;
use super::step::Step;
use crate::error::Result;

/// Cost of leaving a chain unassigned (it is lost): above any real match.
pub(super) const LOST: f64 = 0.98;
/// Deepest local refinement: a step is halved at most this many times.
pub(super) const MAX_DEPTH: usize = 7;

/// Solves a point of the path given its parameters.
pub(super) type Solver<'a> = dyn Fn(&[f64]) -> Result<Step> + Sync + 'a;

/// Links the chains at `a` (candidate index per chain, `None` once lost) to
/// the candidates at `b`, refining the step where the assignment is
/// ambiguous for a chain near the tracked range.
pub(super) fn link(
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
