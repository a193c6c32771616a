//! Matching modes between two solves: the mass-weighted modal assurance
//! criterion and a minimum-cost assignment (Hungarian algorithm).

use faer::{c64, Mat};

/// Mass-weighted modal assurance criterion of two complex vectors:
/// `|aᴴ A b|² / ((aᴴ A a)(bᴴ A b))`.
pub fn mac(a: &[c64], b: &[c64], mass: &Mat<f64>) -> f64 {
    let (ma, mb) = (weighted(a, mass), weighted(b, mass));
    mac_weighted(a, &ma, b, &mb)
}

/// `A x` for a real symmetric `A`.
pub(super) fn weighted(x: &[c64], mass: &Mat<f64>) -> Vec<c64> {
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

pub(super) fn dot(x: &[c64], y: &[c64]) -> c64 {
    x.iter().zip(y).fold(c64::new(0.0, 0.0), |s, (a, b)| s + a.conj() * b)
}

/// MAC from the vectors and their mass products (`ma = A a`, `mb = A b`).
pub(super) fn mac_weighted(a: &[c64], ma: &[c64], b: &[c64], mb: &[c64]) -> f64 {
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
pub(super) fn assign_flat(cost: &[f64], n: usize, m: usize) -> Vec<usize> {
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
