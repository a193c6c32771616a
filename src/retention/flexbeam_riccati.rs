//! The 4×4 kernels of the flexbeam's compliance integration: the matrix
//! Riccati right-hand side, its RK4 stages and the closing inverse
//! (docs/theory.md §3, "Flexbeam").

/// `F + a K`.
pub(super) fn axpy(f: &[[f64; 4]; 4], a: f64, k: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut o = *f;
    for i in 0..4 {
        for j in 0..4 {
            o[i][j] += a * k[i][j];
        }
    }
    o
}

/// `F' = AF + FAᵀ + B − F Q F` with `A` the slope-to-displacement shift
/// (`v' → v`, `w' → w`), `B` the bending compliance `E⁻¹` on the slopes
/// (`b = [vv, vw, ww]`) and `Q = T` on the slopes.
pub(super) fn riccati(f: &[[f64; 4]; 4], b: &[f64; 3], t: f64) -> [[f64; 4]; 4] {
    let mut d = [[0.0; 4]; 4];
    // (A F)_{ij}: row 0 ← row 1, row 2 ← row 3.
    for i in 0..4 {
        for j in 0..4 {
            let af = match i {
                0 => f[1][j],
                2 => f[3][j],
                _ => 0.0,
            };
            let fa = match j {
                0 => f[i][1],
                2 => f[i][3],
                _ => 0.0,
            };
            // (F Q F)_{ij} = T (F_{i1} F_{1j} + F_{i3} F_{3j}).
            d[i][j] = af + fa - t * (f[i][1] * f[1][j] + f[i][3] * f[3][j]);
        }
    }
    d[1][1] += b[0];
    d[1][3] += b[1];
    d[3][1] += b[1];
    d[3][3] += b[2];
    d
}

/// Inverse of a symmetric positive definite 4×4 matrix (Gauss-Jordan with
/// partial pivoting).
pub(super) fn inverse4(m: &[[f64; 4]; 4]) -> [[f64; 4]; 4] {
    let mut a = *m;
    let mut inv = [[0.0; 4]; 4];
    for i in 0..4 {
        inv[i][i] = 1.0;
    }
    for c in 0..4 {
        let p = (c..4).max_by(|&x, &y| a[x][c].abs().total_cmp(&a[y][c].abs())).unwrap_or(c);
        a.swap(c, p);
        inv.swap(c, p);
        let d = a[c][c];
        for j in 0..4 {
            a[c][j] /= d;
            inv[c][j] /= d;
        }
        for r in 0..4 {
            if r != c {
                let x = a[r][c];
                for j in 0..4 {
                    a[r][j] -= x * a[c][j];
                    inv[r][j] -= x * inv[c][j];
                }
            }
        }
    }
    inv
}
