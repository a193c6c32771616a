//! Left eigenvectors of the constrained pencil, backward errors and the
//! constraint multipliers the sensitivities use.

use faer::{c64, Mat};

use crate::error::{Error, Result};

pub(super) fn norm(v: &[c64]) -> f64 {
    v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt()
}

/// `Zᵀ v`.
pub(super) fn zt(z: &Mat<f64>, v: &[c64]) -> Vec<c64> {
    (0..z.ncols()).map(|j| (0..z.nrows()).map(|i| v[i] * z[(i, j)]).sum()).collect()
}

/// `P(λ) w` (or `P(λ)ᵀ w`) on the reduced system.
pub(super) fn apply(
    red: &(Mat<f64>, Mat<f64>, Mat<f64>),
    dr: &Mat<f64>,
    lam: c64,
    w: &[c64],
    transpose: bool,
) -> Vec<c64> {
    let (a, b, c) = red;
    let m = a.nrows();
    (0..m)
        .map(|i| {
            (0..m)
                .map(|j| {
                    let (r, s) = if transpose { (j, i) } else { (i, j) };
                    (lam * lam * a[(r, s)] + lam * b[(r, s)] + c64::new(c[(r, s)], dr[(r, s)])) * w[j]
                })
                .sum()
        })
        .collect()
}

/// Normwise backward error of `w` as a (left, if `transpose`) eigenvector.
pub(super) fn backward_error(
    red: &(Mat<f64>, Mat<f64>, Mat<f64>),
    dr: &Mat<f64>,
    (na, nb, nc): (f64, f64, f64),
    lam: c64,
    w: &[c64],
    transpose: bool,
) -> f64 {
    let r = apply(red, dr, lam, w, transpose);
    norm(&r) / ((lam.norm_sqr() * na + lam.norm() * nb + nc) * norm(w)).max(f64::MIN_POSITIVE)
}

/// The left eigenvector `y = Z w`, `P_r(λ)ᵀ w = 0`, by two steps of inverse
/// iteration from `conj(Zᵀx)` (whose component along `w` is `‖Zᵀx‖²`),
/// with its backward error.
pub(super) fn left_vector(
    z: &Mat<f64>,
    red: &(Mat<f64>, Mat<f64>, Mat<f64>),
    dr: &Mat<f64>,
    norms: (f64, f64, f64),
    lam: c64,
    x: &[c64],
) -> Result<(Vec<c64>, f64)> {
    let (a, b, c) = red;
    let m = a.nrows();
    let pt =
        |l: c64| Mat::<c64>::from_fn(m, m, |i, j| l * l * a[(j, i)] + l * b[(j, i)] + c64::new(c[(j, i)], dr[(j, i)]));
    let start: Vec<c64> = zt(z, x).iter().map(|v| v.conj()).collect();
    let error = |w: &[c64]| backward_error(red, dr, norms, lam, w, true);
    let best = crate::eigen::inverse_iteration(&pt, lam, &start, &error, 1e-12);
    let (w, e) = best.ok_or_else(|| Error::Numerical("left eigenvector: inverse iteration failed".into()))?;
    let y = (0..z.nrows()).map(|i| (0..m).map(|j| w[j] * z[(i, j)]).sum()).collect();
    Ok((y, e))
}

/// `pinv(Gᵀ)` (`n_rows × 5`) of raw constraint rows `G`, and the rank.
pub(crate) fn pinv_transpose(g: &[[f64; 5]]) -> Result<(Vec<[f64; 5]>, usize)> {
    if g.is_empty() {
        return Ok((vec![], 0));
    }
    let gm = Mat::<f64>::from_fn(g.len(), 5, |i, j| g[i][j]);
    // Gᵀ = V S Uᵀ, pinv(Gᵀ) = U S⁻¹ Vᵀ.
    let svd = gm.svd().map_err(|e| Error::Numerical(format!("SVD of constraint rows: {e:?}")))?;
    let sv = svd.S().column_vector();
    let smax = if sv.nrows() > 0 { sv[0] } else { 0.0 };
    let tol = smax * 1e-10 * 5.0;
    let rank = (0..sv.nrows()).filter(|&i| sv[i] > tol).count();
    let (u, v) = (svd.U(), svd.V());
    let out =
        (0..g.len()).map(|r| std::array::from_fn(|t| (0..rank).map(|k| u[(r, k)] * v[(t, k)] / sv[k]).sum())).collect();
    Ok((out, rank))
}

/// `−pinv(Gᵀ) r`: the multipliers of `P x + Gᵀμ = 0`.
pub(crate) fn mult(pinv: &[[f64; 5]], r: &[c64; 5]) -> Vec<c64> {
    pinv.iter().map(|row| -(0..5).map(|t| r[t] * row[t]).sum::<c64>()).collect()
}
