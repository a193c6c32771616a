//! Eigen-solvers: the state form of `A q̈ + B q̇ + C q = 0`, the
//! descriptor (Lagrange-multiplier) pencil solved by QZ, null-space
//! reduction of constraint rows, and sorting into oscillatory pairs, real
//! roots and static (zero) roots. No physics here.

use faer::{c64, Mat, Side};

use crate::error::{Error, Result};

/// Lower Cholesky factor of a symmetric positive definite matrix.
fn cholesky(a: &Mat<f64>, what: &str) -> Result<Mat<f64>> {
    let llt = a.llt(Side::Lower).map_err(|_| Error::Numerical(format!("{what} is not positive definite")))?;
    Ok(llt.L().to_owned())
}

/// Inverse of a lower-triangular matrix.
fn lower_inverse(l: &Mat<f64>) -> Mat<f64> {
    let mut inv = Mat::<f64>::identity(l.nrows(), l.nrows());
    faer::linalg::triangular_solve::solve_lower_triangular_in_place(l.as_ref(), inv.as_mut(), faer::Par::Seq);
    inv
}

/// `X Y Xᵀ`.
fn congruence(x: &Mat<f64>, y: &Mat<f64>) -> Mat<f64> {
    x * y * x.transpose()
}

/// Symmetric-definite eigenproblem `K x = λ M x` with `K` and `M` both
/// positive definite: eigenvalues ascending and `M`-orthonormal
/// eigenvectors (columns). Solved in flexibility form (`K = LLᵀ`,
/// `L⁻¹ M L⁻ᵀ y = y/λ`) so the lowest modes keep full relative accuracy
/// however wide the spectrum.
pub fn symmetric_definite(k: &Mat<f64>, m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let l = cholesky(k, "stiffness matrix")?;
    let li = lower_inverse(&l);
    let mut c = congruence(&li, m);
    symmetrize(&mut c);
    let evd =
        c.self_adjoint_eigen(Side::Lower).map_err(|e| Error::Numerical(format!("symmetric eigen-solver: {e:?}")))?;
    let n = c.nrows();
    let mut order: Vec<usize> = (0..n).collect();
    let mu = |i: usize| evd.S().column_vector()[i];
    order.sort_by(|&i, &j| mu(j).total_cmp(&mu(i)));
    if order.iter().any(|&i| !(mu(i) > 0.0)) {
        return Err(Error::Numerical("mass matrix is not positive definite".into()));
    }
    let y = evd.U();
    let lit = li.transpose();
    let vals: Vec<f64> = order.iter().map(|&i| 1.0 / mu(i)).collect();
    let vecs = Mat::<f64>::from_fn(n, n, |r, k| {
        let i = order[k];
        let s: f64 = (r..n).map(|j| lit[(r, j)] * y[(j, i)]).sum();
        s / mu(i).sqrt()
    });
    Ok((vals, vecs))
}

pub(crate) fn symmetrize(c: &mut Mat<f64>) {
    let n = c.nrows();
    for i in 0..n {
        for j in (i + 1)..n {
            let v = 0.5 * (c[(i, j)] + c[(j, i)]);
            c[(i, j)] = v;
            c[(j, i)] = v;
        }
    }
}

/// Eigenvalues and right eigenvectors (in `q`) of a quadratic problem.
#[derive(Debug, Clone)]
pub struct Spectrum {
    /// Eigenvalues `λ` (rad/s), all `2n` of them (finite ones only).
    pub lambda: Vec<c64>,
    /// Matching eigenvectors `q` (columns), or an empty matrix when not asked.
    pub vectors: Mat<c64>,
}

/// The scaled state matrix of `A q̈ + B q̇ + C q = 0` and what maps its
/// eigenvectors back to `q` (see [`quadratic`]).
pub struct StateForm {
    /// `[[−B̃, −K̃W⁻¹], [W, 0]]` (`2n × 2n`).
    pub matrix: Mat<f64>,
    /// `L⁻¹` with `A = LLᵀ`.
    l_inv: Mat<f64>,
    /// `W = diag(√|K̃ᵢᵢ|)`.
    w: Vec<f64>,
}

/// Builds the state form: `A = LLᵀ`, `p = Lᵀq`, `B̃ = L⁻¹BL⁻ᵀ`,
/// `K̃ = L⁻¹CL⁻ᵀ`, state `y = (ṗ, W p)` with `W = diag(√|K̃ᵢᵢ|)`, so an
/// undamped system gives a nearly normal matrix and low frequencies keep
/// their relative accuracy.
pub fn state_form(a: &Mat<f64>, b: &Mat<f64>, c: &Mat<f64>) -> Result<StateForm> {
    state_form_factored(mass_factor(a)?, b, c)
}

/// `L⁻¹` with `A = LLᵀ` (`A` symmetric positive definite): the factor
/// [`quadratic_factored`] and [`symmetric_quadratic_factored`] reuse when
/// `A` is the same for many solves (a Campbell diagram's speeds).
pub fn mass_factor(a: &Mat<f64>) -> Result<Mat<f64>> {
    Ok(lower_inverse(&cholesky(a, "mass matrix A")?))
}

fn state_form_factored(l_inv: Mat<f64>, b: &Mat<f64>, c: &Mat<f64>) -> Result<StateForm> {
    let bt = congruence(&l_inv, b);
    let kt = congruence(&l_inv, c);
    let (matrix, w) = scaled_state_matrix(&kt, &bt);
    Ok(StateForm { matrix, l_inv, w })
}

/// The state matrix `[[−B̃, −K̃W⁻¹], [W, 0]]` of `y'' + B̃y' + K̃y = 0`
/// with `W = diag(√|K̃ᵢᵢ|)` (floored at `1e-16` of the largest), and `W`.
pub(crate) fn scaled_state_matrix(kt: &Mat<f64>, bt: &Mat<f64>) -> (Mat<f64>, Vec<f64>) {
    let n = kt.nrows();
    let kmax = (0..n).map(|i| kt[(i, i)].abs()).fold(0.0, f64::max);
    let floor = if kmax > 0.0 { 1e-16 * kmax } else { 1.0 };
    let w: Vec<f64> = (0..n).map(|i| kt[(i, i)].abs().max(floor).sqrt()).collect();
    let mut s = Mat::<f64>::zeros(2 * n, 2 * n);
    for j in 0..n {
        for i in 0..n {
            s[(i, j)] = -bt[(i, j)];
            s[(i, n + j)] = -kt[(i, j)] / w[j];
        }
        s[(n + j, j)] = w[j];
    }
    (s, w)
}

thread_local! {
    /// One eigen-solver workspace per thread, grown as needed and reused
    /// across the solves of a sweep.
    static WORKSPACE: std::cell::RefCell<(usize, faer::dyn_stack::MemBuffer)> =
        std::cell::RefCell::new((0, faer::dyn_stack::MemBuffer::new(faer::dyn_stack::StackReq::EMPTY)));
}

/// Runs `f` on the thread's workspace, grown first to what `req` needs.
fn with_workspace<T>(req: faer::dyn_stack::StackReq, f: impl FnOnce(&mut faer::dyn_stack::MemStack) -> T) -> T {
    WORKSPACE.with(|ws| {
        let mut ws = ws.borrow_mut();
        if ws.0 < req.unaligned_bytes_required() {
            *ws = (req.unaligned_bytes_required(), faer::dyn_stack::MemBuffer::new(req));
        }
        f(faer::dyn_stack::MemStack::new(&mut ws.1))
    })
}

/// Real eigen-decomposition of `m` with a per-thread workspace: `(Re λ,
/// Im λ, right eigenvectors packed as faer packs them)`.
fn evd_real(m: &Mat<f64>, vectors: bool) -> Result<(Vec<f64>, Vec<f64>, Mat<f64>)> {
    use faer::linalg::evd::{self, ComputeEigenvectors};
    let n = m.nrows();
    let want = if vectors { ComputeEigenvectors::Yes } else { ComputeEigenvectors::No };
    let req = evd::evd_scratch::<f64>(n, ComputeEigenvectors::No, want, faer::Par::Seq, Default::default());
    let mut s_re = faer::diag::Diag::<f64>::zeros(n);
    let mut s_im = faer::diag::Diag::<f64>::zeros(n);
    let mut u = if vectors { Mat::<f64>::zeros(n, n) } else { Mat::<f64>::zeros(0, 0) };
    with_workspace(req, |stack| {
        evd::evd_real(
            m.as_ref(),
            s_re.as_mut(),
            s_im.as_mut(),
            None,
            if vectors { Some(u.as_mut()) } else { None },
            faer::Par::Seq,
            stack,
            Default::default(),
        )
    })
    .map_err(|e| Error::Numerical(format!("eigen-solver: {e:?}")))?;
    let re = (0..n).map(|i| s_re.column_vector()[i]).collect();
    let im = (0..n).map(|i| s_im.column_vector()[i]).collect();
    Ok((re, im, u))
}

/// Symmetric eigen-decomposition of `m` (lower triangle read) with the
/// per-thread workspace, sequential: eigenvalues (faer's order, ascending)
/// and orthonormal eigenvectors.
fn self_adjoint_evd(m: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>)> {
    let n = m.nrows();
    let mut s = vec![0.0; n];
    let mut u = Mat::<f64>::zeros(n, n);
    self_adjoint_evd_into(m.as_ref(), &mut s, u.as_mut())?;
    Ok((s, u))
}

/// [`self_adjoint_evd`] into caller-owned outputs: the eigenvalues
/// (ascending) into `s` (length `n`), orthonormal eigenvectors into `u`
/// (`n × n`). No allocation once the thread's workspace has grown.
pub(crate) fn self_adjoint_evd_into(m: faer::MatRef<'_, f64>, s: &mut [f64], u: faer::MatMut<'_, f64>) -> Result<()> {
    use faer::linalg::evd::{self, ComputeEigenvectors};
    let n = m.nrows();
    let req = evd::self_adjoint_evd_scratch::<f64>(n, ComputeEigenvectors::Yes, faer::Par::Seq, Default::default());
    with_workspace(req, |stack| {
        evd::self_adjoint_evd(
            m,
            faer::diag::DiagMut::from_slice_mut(s),
            Some(u),
            faer::Par::Seq,
            stack,
            Default::default(),
        )
    })
    .map_err(|e| Error::Numerical(format!("symmetric eigen-solver: {e:?}")))
}

/// The eigenvalues of a small dense real matrix, without vectors: the
/// Householder-Hessenberg reduction and Francis double-shift QR of
/// `src/hqr.rs` (EISPACK's `orthes` and `hqr`; Press et al., *Numerical
/// Recipes*, 3rd ed., §11.6-11.7), the fast path of eigenvalue-only solves.
pub fn eigenvalues(m: &Mat<f64>) -> Result<Vec<c64>> {
    crate::hqr::eigenvalues(m)
}

/// Solves `A q̈ + B q̇ + C q = 0` through its [`state_form`]. `A` must be
/// symmetric positive definite. Eigenvectors (in `q`) are formed only for
/// roots with `Im λ ≥ 0`; the columns of their conjugates are left zero.
pub fn quadratic(a: &Mat<f64>, b: &Mat<f64>, c: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    quadratic_factored(&mass_factor(a)?, b, c, vectors)
}

/// [`quadratic`] with the mass factor `L⁻¹` ([`mass_factor`]) given.
pub fn quadratic_factored(l_inv: &Mat<f64>, b: &Mat<f64>, c: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    let n = l_inv.nrows();
    let sf = state_form_factored(l_inv.clone(), b, c)?;
    if !vectors {
        // Eigenvalues only: the small-matrix Hessenberg QR (src/hqr.rs).
        return Ok(Spectrum { lambda: crate::hqr::eigenvalues(&sf.matrix)?, vectors: Mat::zeros(0, 0) });
    }
    let (re, im, u) = evd_real(&sf.matrix, vectors)?;
    let lambda: Vec<c64> = re.iter().zip(&im).map(|(&r, &i)| c64::new(r, i)).collect();
    // q = L⁻ᵀ W⁻¹ u₂; faer packs a complex pair (j, j+1) as (Re, Im) columns.
    let mut q = Mat::<c64>::zeros(n, 2 * n);
    let map = |col: usize, out: &mut [f64]| {
        for (i, o) in out.iter_mut().enumerate() {
            let mut acc = 0.0;
            for j in i..n {
                acc += u[(n + j, col)] * (sf.l_inv[(j, i)] / sf.w[j]);
            }
            *o = acc;
        }
    };
    let (mut xr, mut xi) = (vec![0.0; n], vec![0.0; n]);
    let mut k = 0;
    while k < 2 * n {
        if im[k] == 0.0 {
            map(k, &mut xr);
            for i in 0..n {
                q[(i, k)] = c64::new(xr[i], 0.0);
            }
            k += 1;
        } else {
            map(k, &mut xr);
            map(k + 1, &mut xi);
            let (pos, sign) = if im[k] > 0.0 { (k, 1.0) } else { (k + 1, -1.0) };
            for i in 0..n {
                q[(i, pos)] = c64::new(xr[i], sign * xi[i]);
            }
            k += 2;
        }
    }
    Ok(Spectrum { lambda, vectors: q })
}

/// Solves `A q̈ + B q̇ + (C + iD) q = 0`, the complex-stiffness problem of
/// elastomers (structural damping `D`, docs/theory.md §4), as it stands: the
/// [`state_form`] with `K̃ = L⁻¹(C + iD)L⁻ᵀ` is complex, and faer's complex
/// eigen-solver returns all `2n` roots. They are not conjugate pairs; the
/// physical ones are those with `Im λ > 0` (for `D = 0` the other half are
/// their mirrors). Eigenvectors (in `q`) are returned for every root.
pub fn quadratic_complex(a: &Mat<f64>, b: &Mat<f64>, c: &Mat<f64>, d: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    let n = a.nrows();
    let l = cholesky(a, "mass matrix A")?;
    let l_inv = lower_inverse(&l);
    let bt = congruence(&l_inv, b);
    let (ct, dt) = (congruence(&l_inv, c), congruence(&l_inv, d));
    let kt = |i: usize, j: usize| c64::new(ct[(i, j)], dt[(i, j)]);
    let kmax = (0..n).map(|i| kt(i, i).norm()).fold(0.0, f64::max);
    let floor = if kmax > 0.0 { 1e-16 * kmax } else { 1.0 };
    let w: Vec<f64> = (0..n).map(|i| kt(i, i).norm().max(floor).sqrt()).collect();
    let mut s = Mat::<c64>::zeros(2 * n, 2 * n);
    for j in 0..n {
        for i in 0..n {
            s[(i, j)] = c64::new(-bt[(i, j)], 0.0);
            s[(i, n + j)] = -kt(i, j) / w[j];
        }
        s[(n + j, j)] = c64::new(w[j], 0.0);
    }
    if !vectors {
        let lambda = s.eigenvalues().map_err(|e| Error::Numerical(format!("complex eigen-solver: {e:?}")))?;
        return Ok(Spectrum { lambda, vectors: Mat::zeros(0, 0) });
    }
    let evd = s.eigen().map_err(|e| Error::Numerical(format!("complex eigen-solver: {e:?}")))?;
    let lambda: Vec<c64> = (0..2 * n).map(|k| evd.S().column_vector()[k]).collect();
    let u = evd.U();
    // q = L⁻ᵀ W⁻¹ u₂.
    let q = Mat::<c64>::from_fn(n, 2 * n, |i, k| (i..n).map(|j| u[(n + j, k)] * (l_inv[(j, i)] / w[j])).sum());
    Ok(Spectrum { lambda, vectors: q })
}

/// The undamped, non-gyroscopic special case `A q̈ + C q = 0` as the
/// symmetric-definite problem `C x = ω² A x` (half the size of the state
/// form), each eigenvalue refined by its Rayleigh quotient so low modes keep
/// full relative accuracy. Returns the same [`Spectrum`] the state form gives:
/// `±iω` for `ω² > 0`, `±√(−ω²)` for `ω² < 0`.
pub fn symmetric_quadratic(a: &Mat<f64>, c: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    symmetric_quadratic_factored(&mass_factor(a)?, a, c, vectors)
}

/// [`symmetric_quadratic`] with the mass factor `L⁻¹` ([`mass_factor`] of
/// `a`) given.
pub fn symmetric_quadratic_factored(li: &Mat<f64>, a: &Mat<f64>, c: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    let n = a.nrows();
    let mut kt = congruence(li, c);
    symmetrize(&mut kt);
    let (_, u) = self_adjoint_evd(&kt)?;
    // x_k = L⁻ᵀ y_k (A-orthonormal); ω² by the Rayleigh quotient xᵀCx / xᵀAx.
    let x = li.transpose() * &u;
    let (cx, ax) = (c * &x, a * &x);
    let mut lambda = Vec::with_capacity(2 * n);
    let mut q = Mat::<c64>::zeros(if vectors { n } else { 0 }, if vectors { 2 * n } else { 0 });
    for k in 0..n {
        let xk = x.col_as_slice(k);
        let num: f64 = xk.iter().zip(cx.col_as_slice(k)).map(|(a, b)| a * b).sum();
        let den: f64 = xk.iter().zip(ax.col_as_slice(k)).map(|(a, b)| a * b).sum();
        let w2 = num / den;
        let (l1, l2) = if w2 >= 0.0 {
            (c64::new(0.0, w2.sqrt()), c64::new(0.0, -w2.sqrt()))
        } else {
            (c64::new((-w2).sqrt(), 0.0), c64::new(-(-w2).sqrt(), 0.0))
        };
        if vectors {
            // Only the root with Im λ ≥ 0 (or the positive real one) is kept.
            let col = q.col_as_slice_mut(2 * k);
            for (o, v) in col.iter_mut().zip(xk) {
                *o = c64::new(*v, 0.0);
            }
            if w2 < 0.0 {
                let col = q.col_as_slice_mut(2 * k + 1);
                for (o, v) in col.iter_mut().zip(xk) {
                    *o = c64::new(*v, 0.0);
                }
            }
        }
        lambda.push(l1);
        lambda.push(l2);
    }
    Ok(Spectrum { lambda, vectors: q })
}

/// Orthonormal basis of the row space and of the null space of `rows`
/// (each row of length `m`), by SVD with a relative rank tolerance.
/// Returns `(rank, row_space (rank × m), null_space (m × (m − rank)))`.
pub fn row_and_null_space(rows: &[Vec<f64>], m: usize) -> Result<(usize, Mat<f64>, Mat<f64>)> {
    if rows.is_empty() {
        return Ok((0, Mat::zeros(0, m), Mat::identity(m, m)));
    }
    let r = Mat::<f64>::from_fn(rows.len(), m, |i, j| rows[i][j]);
    let svd = r.svd().map_err(|e| Error::Numerical(format!("SVD of constraint rows: {e:?}")))?;
    let sv = svd.S().column_vector();
    let smax = if sv.nrows() > 0 { sv[0] } else { 0.0 };
    let tol = smax * 1e-10 * (m as f64);
    let rank = (0..sv.nrows()).filter(|&i| sv[i] > tol).count();
    let v = svd.V();
    let row_space = Mat::<f64>::from_fn(rank, m, |i, j| v[(j, i)]);
    let null = Mat::<f64>::from_fn(m, m - rank, |i, j| v[(i, rank + j)]);
    Ok((rank, row_space, null))
}

/// Solves the descriptor pencil of paper Eq. 3 over `X = (q̇, q, λ)`:
/// `E Ẋ + F X = 0`, `E = [[A,0,0],[0,I,0],[0,0,0]]`,
/// `F = [[B, C, Rᵀ],[−I,0,0],[0,R,0]]`, with position-level constraints
/// `R q = 0` (rows independent and of unit norm). Scaled by `diag(A)^−½`
/// first; the `3·n_c` infinite eigenvalues (largest `|α|/|β|`) are dropped.
pub fn descriptor(a: &Mat<f64>, b: &Mat<f64>, c: &Mat<f64>, r: &Mat<f64>, vectors: bool) -> Result<Spectrum> {
    let n = a.nrows();
    let nc = r.nrows();
    let d: Vec<f64> = (0..n).map(|i| 1.0 / a[(i, i)].sqrt()).collect();
    let sz = 2 * n + nc;
    let mut e = Mat::<f64>::zeros(sz, sz);
    let mut f = Mat::<f64>::zeros(sz, sz);
    // Row-normalized scaled constraints R̂ = R D.
    let mut rs = Mat::<f64>::from_fn(nc, n, |i, j| r[(i, j)] * d[j]);
    for i in 0..nc {
        let nrm = (0..n).map(|j| rs[(i, j)].powi(2)).sum::<f64>().sqrt();
        for j in 0..n {
            rs[(i, j)] /= nrm;
        }
    }
    for i in 0..n {
        for j in 0..n {
            e[(i, j)] = d[i] * a[(i, j)] * d[j];
            f[(i, j)] = -(d[i] * b[(i, j)] * d[j]);
            f[(i, n + j)] = -(d[i] * c[(i, j)] * d[j]);
        }
        e[(n + i, n + i)] = 1.0;
        f[(n + i, i)] = 1.0;
        for k in 0..nc {
            f[(i, 2 * n + k)] = -rs[(k, i)];
            f[(2 * n + k, n + i)] = -rs[(k, i)];
        }
    }
    // −F X = μ E X
    let gevd = f.generalized_eigen(&e).map_err(|e| Error::Numerical(format!("QZ: {e:?}")))?;
    let (sa, sb) = (gevd.S_a().column_vector(), gevd.S_b().column_vector());
    let ratio = |i: usize| {
        let (na, nb) = (sa[i].norm(), sb[i].norm());
        if nb == 0.0 {
            f64::INFINITY
        } else {
            na / nb
        }
    };
    let mut order: Vec<usize> = (0..sz).collect();
    order.sort_by(|&i, &j| ratio(i).total_cmp(&ratio(j)));
    let keep = &order[..sz - 3 * nc];
    if nc > 0 {
        let kept_max = ratio(keep[keep.len() - 1]);
        let dropped_min = ratio(order[sz - 3 * nc]);
        if !(dropped_min > 1e3 * kept_max) {
            return Err(Error::Numerical(format!(
                "descriptor pencil: no clear gap between finite ({kept_max:.3e}) and infinite ({dropped_min:.3e}) eigenvalues"
            )));
        }
    }
    let lambda: Vec<c64> = keep.iter().map(|&i| sa[i] / sb[i]).collect();
    let vectors = if vectors {
        let u = gevd.U();
        Mat::<c64>::from_fn(n, keep.len(), |i, k| u[(n + i, keep[k])] * d[i])
    } else {
        Mat::zeros(0, 0)
    };
    Ok(Spectrum { lambda, vectors })
}

/// A root sorted by [`classify`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RootKind {
    /// One of a complex-conjugate pair (the one with `Im λ > 0`).
    Oscillatory,
    /// A real root (overdamped or statically unstable).
    Real,
    /// A static (zero) root: `|λ| < √ε · ω_ref`.
    Zero,
    /// The conjugate partner of an oscillatory root, or a real root faster
    /// than `ω_ref` (not resolved by the basis).
    Discarded,
}

/// The roots by [`classify`]: the oscillatory ones' indices by ascending
/// `|λ|`, and the real and static ones as `(Re λ, index)` ascending (a
/// static root as 0).
pub(crate) fn split_roots(lambda: &[c64], omega_ref: f64) -> (Vec<usize>, Vec<(f64, usize)>) {
    let kinds = classify(lambda, omega_ref);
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
    (osc, real)
}

/// Sorts each eigenvalue: static if `|λ| < √ε·ω_ref`; real if
/// `|Im λ| ≤ 1e-9|λ|` (kept only below `ω_ref`, above which the basis
/// resolves no real root); otherwise oscillatory when `Im λ > 0`.
pub fn classify(lambda: &[c64], omega_ref: f64) -> Vec<RootKind> {
    let zero_tol = f64::EPSILON.sqrt() * omega_ref;
    lambda
        .iter()
        .map(|l| {
            let r = l.norm();
            if r < zero_tol {
                RootKind::Zero
            } else if l.im.abs() <= 1e-9 * r {
                if r <= omega_ref {
                    RootKind::Real
                } else {
                    RootKind::Discarded
                }
            } else if l.im > 0.0 {
                RootKind::Oscillatory
            } else {
                RootKind::Discarded
            }
        })
        .collect()
}

/// A null vector of `P(λ)` by inverse iteration (docs/theory.md §8, "The
/// bordered pencil"): two steps from `start` on `matrix_at(λ(1 + δ))` for
/// `δ = 0, 10⁻¹², 10⁻⁹` (the exact `λ` may leave a singular factor), each
/// unit-normed, keeping the vector of least `error` and stopping once it
/// is below `tol`. For a left vector pass the transposed pencil. `None`
/// when every shift failed (a non-finite vector).
pub(crate) fn inverse_iteration(
    matrix_at: &dyn Fn(c64) -> Mat<c64>,
    lam: c64,
    start: &[c64],
    error: &dyn Fn(&[c64]) -> f64,
    tol: f64,
) -> Option<(Vec<c64>, f64)> {
    use faer::linalg::solvers::Solve;
    let m = start.len();
    let mut best: Option<(Vec<c64>, f64)> = None;
    for shift in [0.0, 1e-12, 1e-9] {
        let lu = matrix_at(lam * (1.0 + shift)).partial_piv_lu();
        let mut w = Mat::<c64>::from_fn(m, 1, |i, _| start[i]);
        for _ in 0..2 {
            w = lu.solve(&w);
            let s = (0..m).map(|i| w[(i, 0)].norm_sqr()).sum::<f64>().sqrt();
            if !(s.is_finite() && s > 0.0) {
                break;
            }
            for i in 0..m {
                w[(i, 0)] /= s;
            }
        }
        let wv: Vec<c64> = (0..m).map(|i| w[(i, 0)]).collect();
        let finite = wv.iter().all(|v| v.re.is_finite() && v.im.is_finite());
        if finite && wv.iter().any(|v| v.norm_sqr() > 0.0) {
            let e = error(&wv);
            if best.as_ref().is_none_or(|b| e < b.1) {
                best = Some((wv, e));
            }
            if e < tol {
                break;
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spring_mass_damper_closed_form() {
        // m ẍ + c ẋ + k x = 0: λ = −ζω ± iω√(1−ζ²) (any vibration text).
        let (m, c, k) = (2.0, 0.6, 50.0);
        let s = quadratic(
            &Mat::from_fn(1, 1, |_, _| m),
            &Mat::from_fn(1, 1, |_, _| c),
            &Mat::from_fn(1, 1, |_, _| k),
            true,
        )
        .unwrap();
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let l = s.lambda.iter().find(|l| l.im > 0.0).unwrap();
        assert!((l.re + zeta * wn).abs() < 1e-12);
        assert!((l.im - wn * (1.0 - zeta * zeta).sqrt()).abs() < 1e-12);
    }

    #[test]
    fn complex_stiffness_one_dof_closed_form() {
        // λ² m + k(1 + iη) = 0 (hysteretic damping, any vibration text):
        // λ = i √(k/m) √(1 + iη), the root with Im λ > 0 decays.
        let (m, k, eta) = (3.0, 120.0, 0.3);
        let one = |x: f64| Mat::from_fn(1, 1, |_, _| x);
        let s = quadratic_complex(&one(m), &one(0.0), &one(k), &one(eta * k), true).unwrap();
        let want = c64::new(0.0, 1.0)
            * c64::new(k / m * (1.0 + eta * eta).sqrt(), 0.0).sqrt()
            * c64::new(0.0, 0.5 * eta.atan()).exp();
        let l = s.lambda.iter().find(|l| l.im > 0.0).unwrap();
        assert!((l - want).norm() < 1e-12 * want.norm(), "{l} vs {want}");
        assert!(l.re < 0.0);
        // The other root is the non-physical growing one, not a conjugate.
        let o = s.lambda.iter().find(|l| l.im < 0.0).unwrap();
        assert!((o + want).norm() < 1e-12 * want.norm());
    }

    #[test]
    fn null_space_of_redundant_rows() {
        let rows = vec![vec![1.0, 0.0, 0.0], vec![2.0, 0.0, 0.0], vec![0.0, 1.0, 1.0]];
        let (rank, rs, z) = row_and_null_space(&rows, 3).unwrap();
        assert_eq!(rank, 2);
        assert_eq!(rs.nrows(), 2);
        assert_eq!(z.ncols(), 1);
        // z ⟂ rows
        for r in &rows {
            let dot: f64 = (0..3).map(|j| r[j] * z[(j, 0)]).sum();
            assert!(dot.abs() < 1e-14);
        }
    }
}
