//! A full 5×5 root stiffness matrix.

use super::{Element, Field, Load, RootRows, Wrt};
use crate::error::{finite, Error, Result};

super::element! {
    /// A symmetric positive semi-definite stiffness on `(v₀, ξ, w₀, β, φ₀)`
    /// (paper Eq. 14 extended with torsion; docs/theory.md §3).
    pub struct RootStiffness: "A full symmetric positive semi-definite 5×5 stiffness on the root degrees of freedom." {
        k: [[f64; 5]; 5] => "N/m, N/rad, N·m/rad", "the matrix, row-major over (v₀, ξ, w₀, β, φ₀)";
    }
    example(d) {
        let mut k = [[0.0; 5]; 5];
        k[1][1] = d.u(1e4, 5e4);
        k[3][3] = d.u(1e4, 5e4);
        k[1][3] = 0.3 * (k[1][1] * k[3][3]).sqrt();
        k[3][1] = k[1][3];
        RootStiffness { k }
    }
}

impl Element for RootStiffness {
    super::fields!();
    fn validate(&self, part: &str) -> Result<()> {
        let m = &self.k;
        for i in 0..5 {
            for j in 0..5 {
                finite(format!("{part}.K[{i}][{j}]"), m[i][j])?;
                let tol = 1e-9 * (m[i][i].abs() + m[j][j].abs()).max(f64::MIN_POSITIVE);
                if (m[i][j] - m[j][i]).abs() > tol {
                    return Err(Error::invalid(
                        format!("{part}.K[{i}][{j}]"),
                        m[i][j],
                        format!("symmetric: K[{j}][{i}] = {}", m[j][i]),
                    ));
                }
            }
        }
        let mat = faer::Mat::<f64>::from_fn(5, 5, |i, j| m[i][j]);
        let ev =
            mat.self_adjoint_eigenvalues(faer::Side::Lower).map_err(|e| Error::Numerical(format!("{part}: {e:?}")))?;
        let top = ev.iter().fold(0.0f64, |a, b| a.max(b.abs()));
        if ev[0] < -1e-12 * top {
            return Err(Error::invalid(
                Field(part, "K"),
                format!("eigenvalue {:.6e}", ev[0]),
                "a positive semi-definite root stiffness",
            ));
        }
        Ok(())
    }
    fn rows(&self, part: &str, _t0: f64, rows: &mut RootRows) {
        let k = std::array::from_fn(|i| std::array::from_fn(|j| 0.5 * (self.k[i][j] + self.k[j][i])));
        rows.add_block(part, &k);
    }
    fn shares(&self, _param: &str) -> bool {
        false
    }
    /// No parameters, no tension: nothing moves.
    fn d_rows(&self, _part: &str, _load: &Load, _wrt: Wrt<'_>, _rows: &mut RootRows) -> Result<()> {
        Ok(())
    }
}
