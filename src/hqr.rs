//! Eigenvalues of a small dense real matrix: Householder reduction to upper
//! Hessenberg form, then the Francis double-shift QR iteration (EISPACK's
//! `orthes` and `hqr`, as in Press et al., *Numerical Recipes*, 3rd ed.,
//! §11.6-11.7). Eigenvalues only, no workspace beyond the matrix itself: the
//! fast path of sweeps that need frequencies and damping but no shapes,
//! where it takes about 0.4 of the time of faer's `evd_real` (values only,
//! reused workspace) at `n = 20-30` and 0.5 at `n = 60` (benches/solve.rs,
//! group `eigenvalues_only_qr`; docs/performance.md).
//! Tested against faer on random and state matrices (`tests` below).

use faer::{c64, Mat};

use crate::error::{Error, Result};

/// Eigenvalues of `m` (any order).
pub(crate) fn eigenvalues(m: &Mat<f64>) -> Result<Vec<c64>> {
    let n = m.nrows();
    let mut a = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            a[i * n + j] = m[(i, j)];
        }
    }
    // Compiled once more with AVX2/FMA enabled and picked at run time, so the
    // inner loops vectorize where the processor allows (pulp's dispatch).
    struct Run<'a>(&'a mut [f64], usize);
    impl pulp::WithSimd for Run<'_> {
        type Output = Result<Vec<c64>>;
        #[inline(always)]
        fn with_simd<S: pulp::Simd>(self, _simd: S) -> Self::Output {
            hessenberg(self.0, self.1);
            hqr(self.0, self.1)
        }
    }
    pulp::Arch::new().dispatch(Run(&mut a, n))
}

/// In-place Householder reduction of the row-major `a` to upper Hessenberg
/// form (similarity transform; entries below the subdiagonal are left as
/// garbage and ignored by [`hqr`]).
#[inline(always)]
pub(crate) fn hessenberg(a: &mut [f64], n: usize) {
    let mut u = vec![0.0; n];
    let mut fbuf = vec![0.0; n];
    for m in 1..n.saturating_sub(1) {
        let scale: f64 = (m..n).map(|i| a[i * n + m - 1].abs()).sum();
        if scale == 0.0 {
            continue;
        }
        let mut h = 0.0;
        for i in (m..n).rev() {
            u[i] = a[i * n + m - 1] / scale;
            h += u[i] * u[i];
        }
        let g = if u[m] > 0.0 { -h.sqrt() } else { h.sqrt() };
        h -= u[m] * g;
        u[m] -= g;
        // (I − u uᵀ/h) A, row-oriented: f = uᵀA (columns m−1..), then rank-1.
        let f = &mut fbuf[m - 1..n];
        f.iter_mut().for_each(|x| *x = 0.0);
        for i in m..n {
            let ui = u[i] / h;
            for (fj, aij) in f.iter_mut().zip(&a[i * n + m - 1..(i + 1) * n]) {
                *fj += ui * aij;
            }
        }
        for i in m..n {
            let ui = u[i];
            for (aij, fj) in a[i * n + m - 1..(i + 1) * n].iter_mut().zip(f.iter()) {
                *aij -= fj * ui;
            }
        }
        // A (I − u uᵀ/h)
        let um = &u[m..n];
        for i in 0..n {
            let row = &mut a[i * n + m..(i + 1) * n];
            let g: f64 = row.iter().zip(um).map(|(x, y)| x * y).sum::<f64>() / h;
            for (x, y) in row.iter_mut().zip(um) {
                *x -= g * y;
            }
        }
        a[m * n + m - 1] = scale * g;
    }
}

/// Francis double-shift QR on the upper Hessenberg row-major `a`.
#[inline(always)]
pub(crate) fn hqr(a: &mut [f64], n: usize) -> Result<Vec<c64>> {
    let at = |i: usize, j: usize| i * n + j;
    let mut wr = vec![0.0; n];
    let mut wi = vec![0.0; n];
    let mut anorm = 0.0;
    for i in 0..n {
        for j in i.saturating_sub(1)..n {
            anorm += a[at(i, j)].abs();
        }
    }
    let eps = f64::EPSILON;
    let mut nn = n as isize - 1;
    let mut t = 0.0;
    while nn >= 0 {
        let mut its = 0;
        loop {
            let nu = nn as usize;
            // Look for a single small subdiagonal element.
            let mut l = nu;
            while l >= 1 {
                let mut s = a[at(l - 1, l - 1)].abs() + a[at(l, l)].abs();
                if s == 0.0 {
                    s = anorm;
                }
                if a[at(l, l - 1)].abs() <= eps * s {
                    a[at(l, l - 1)] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = a[at(nu, nu)];
            if l == nu {
                // One root found.
                wr[nu] = x + t;
                wi[nu] = 0.0;
                nn -= 1;
                break;
            }
            let mut y = a[at(nu - 1, nu - 1)];
            let mut w = a[at(nu, nu - 1)] * a[at(nu - 1, nu)];
            if l == nu - 1 {
                // Two roots found.
                let p = 0.5 * (y - x);
                let q = p * p + w;
                let mut z = q.abs().sqrt();
                x += t;
                if q >= 0.0 {
                    z = p + z.copysign(p);
                    wr[nu - 1] = x + z;
                    wr[nu] = if z != 0.0 { x - w / z } else { x + z };
                    wi[nu - 1] = 0.0;
                    wi[nu] = 0.0;
                } else {
                    wr[nu - 1] = x + p;
                    wr[nu] = x + p;
                    wi[nu - 1] = -z;
                    wi[nu] = z;
                }
                nn -= 2;
                break;
            }
            if its == 60 {
                return Err(Error::Numerical("QR iteration did not converge".into()));
            }
            if its == 10 || its == 20 {
                // Exceptional shift.
                t += x;
                for i in 0..=nu {
                    a[at(i, i)] -= x;
                }
                let s = a[at(nu, nu - 1)].abs() + a[at(nu - 1, nu - 2)].abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            its += 1;
            // Form the shift and look for two consecutive small subdiagonals.
            let (mut p, mut q, mut r);
            let mut m = nu - 2;
            loop {
                let z = a[at(m, m)];
                let rr = x - z;
                let ss = y - z;
                p = (rr * ss - w) / a[at(m + 1, m)] + a[at(m, m + 1)];
                q = a[at(m + 1, m + 1)] - z - rr - ss;
                r = a[at(m + 2, m + 1)];
                let s = p.abs() + q.abs() + r.abs();
                p /= s;
                q /= s;
                r /= s;
                if m == l {
                    break;
                }
                let u = a[at(m, m - 1)].abs() * (q.abs() + r.abs());
                let v = p.abs() * (a[at(m - 1, m - 1)].abs() + z.abs() + a[at(m + 1, m + 1)].abs());
                if u <= eps * v {
                    break;
                }
                m -= 1;
            }
            for i in (m + 2)..=nu {
                a[at(i, i - 2)] = 0.0;
                if i != m + 2 {
                    a[at(i, i - 3)] = 0.0;
                }
            }
            // Double QR step on rows l..nn and columns m..nn.
            let mut xk = 0.0;
            for k in m..nu {
                if k != m {
                    p = a[at(k, k - 1)];
                    q = a[at(k + 1, k - 1)];
                    r = if k != nu - 1 { a[at(k + 2, k - 1)] } else { 0.0 };
                    xk = p.abs() + q.abs() + r.abs();
                    if xk != 0.0 {
                        p /= xk;
                        q /= xk;
                        r /= xk;
                    }
                }
                let s = (p * p + q * q + r * r).sqrt().copysign(p);
                if s != 0.0 {
                    if k == m {
                        if l != m {
                            a[at(k, k - 1)] = -a[at(k, k - 1)];
                        }
                    } else {
                        a[at(k, k - 1)] = -s * xk;
                    }
                    p += s;
                    let xx = p / s;
                    let yy = q / s;
                    let zz = r / s;
                    q /= p;
                    r /= p;
                    // Hot loops: indices are in range by construction
                    // (k + 2 ≤ nu < n when used, i ≤ mmin ≤ nu, j ≤ nu), so
                    // work on row slices and let the bounds checks hoist.
                    let (r0, rest) = a[k * n..].split_at_mut(n);
                    let (r1, rest) = rest.split_at_mut(n);
                    let r1 = &mut r1[k..=nu];
                    let r0 = &mut r0[k..=nu];
                    if k != nu - 1 {
                        let r2 = &mut rest[k..=nu];
                        for ((x0, x1), x2) in r0.iter_mut().zip(r1.iter_mut()).zip(r2.iter_mut()) {
                            let pp = *x0 + q * *x1 + r * *x2;
                            *x2 -= pp * zz;
                            *x1 -= pp * yy;
                            *x0 -= pp * xx;
                        }
                    } else {
                        for (x0, x1) in r0.iter_mut().zip(r1.iter_mut()) {
                            let pp = *x0 + q * *x1;
                            *x1 -= pp * yy;
                            *x0 -= pp * xx;
                        }
                    }
                    let mmin = if nu < k + 3 { nu } else { k + 3 };
                    if k != nu - 1 {
                        for i in l..=mmin {
                            let row = &mut a[i * n + k..i * n + k + 3];
                            let pp = xx * row[0] + yy * row[1] + zz * row[2];
                            row[2] -= pp * r;
                            row[1] -= pp * q;
                            row[0] -= pp;
                        }
                    } else {
                        for i in l..=mmin {
                            let row = &mut a[i * n + k..i * n + k + 2];
                            let pp = xx * row[0] + yy * row[1];
                            row[1] -= pp * q;
                            row[0] -= pp;
                        }
                    }
                }
            }
            if l + 1 >= nu {
                break;
            }
        }
    }
    Ok(wr.into_iter().zip(wi).map(|(r, i)| c64::new(r, i)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut v: Vec<c64>) -> Vec<c64> {
        v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        v
    }

    #[test]
    fn matches_faer_on_random_matrices() {
        // A linear congruential generator: reproducible, no dependency.
        let mut state = 12345u64;
        let mut rnd = || {
            state = state.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            ((state >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        for n in [1usize, 2, 3, 5, 8, 17, 30, 61] {
            for _ in 0..5 {
                let m = Mat::<f64>::from_fn(n, n, |_, _| rnd());
                let ours = sorted(eigenvalues(&m).unwrap());
                let theirs = sorted(m.eigenvalues().unwrap());
                let scale = m.norm_l2();
                for (a, b) in ours.iter().zip(&theirs) {
                    assert!((a - b).norm() < 1e-11 * scale, "n={n}: {a} vs {b}");
                }
            }
        }
    }

    #[test]
    fn matches_faer_on_state_matrices() {
        // Paper Case III at 286 rpm, state sizes 20, 30 and 60: the same
        // eigenvalues as faer's general solver, each to 1e-10 of |λ|.
        use crate::{paper, Method, ModeCounts, Operating};
        for (n, modes) in
            [(20, ModeCounts::new(2, 2, 1)), (30, ModeCounts::new(4, 4, 2)), (60, ModeCounts::new(10, 10, 5))]
        {
            let rotor = paper::case("III", modes, &[]).unwrap();
            let (_, sys) = rotor.system(&Operating::rpm(286.0), Method::Lagrange).unwrap();
            let (a, b, c) = sys.reduced();
            let s = crate::eigen::state_form(&a, &b, &c).unwrap().matrix;
            assert_eq!(s.nrows(), n);
            let by_freq = |mut v: Vec<c64>| {
                v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
                v
            };
            let ours = by_freq(eigenvalues(&s).unwrap());
            let theirs = by_freq(s.eigenvalues().unwrap());
            for (x, y) in ours.iter().zip(&theirs) {
                assert!((x - y).norm() < 1e-10 * y.norm(), "n={n}: {x} vs {y}");
            }
        }
    }

    #[test]
    fn known_spectra() {
        // Companion-like and triangular matrices with known eigenvalues.
        let tri = Mat::<f64>::from_fn(6, 6, |i, j| if j >= i { (i + 1) as f64 + 0.1 * j as f64 } else { 0.0 });
        let ev = sorted(eigenvalues(&tri).unwrap());
        for (k, e) in ev.iter().enumerate() {
            assert!((e.re - (k + 1) as f64 - 0.1 * k as f64).abs() < 1e-12 && e.im == 0.0);
        }
        // rotation generator [[0, -w], [w, 0]]: ±iw
        let r = Mat::<f64>::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => -3.0,
            (1, 0) => 3.0,
            _ => 0.0,
        });
        let ev = sorted(eigenvalues(&r).unwrap());
        assert!((ev[0] - c64::new(0.0, -3.0)).norm() < 1e-15 && (ev[1] - c64::new(0.0, 3.0)).norm() < 1e-15);
    }
}
