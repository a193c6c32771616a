//! Forward-mode dual numbers: a value with its gradient over `N` local
//! variables, so one generic section-load function gives the loads and
//! their exact first derivatives (the aerodynamic matrices of
//! docs/theory.md §9).

use std::ops::{Add, Div, Mul, Neg, Sub};

/// What the section loads are computed in: `f64` for values, [`Dual`] for
/// values with derivatives.
pub trait Scalar:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Add<f64, Output = Self>
    + Mul<f64, Output = Self>
{
    /// A constant.
    fn cst(x: f64) -> Self;
    /// The value.
    fn value(&self) -> f64;
    /// Square root.
    fn sqrt(self) -> Self;
    /// `atan2(self, x)`.
    fn atan2(self, x: Self) -> Self;
}

impl Scalar for f64 {
    fn cst(x: f64) -> Self {
        x
    }
    fn value(&self) -> f64 {
        *self
    }
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    fn atan2(self, x: Self) -> Self {
        f64::atan2(self, x)
    }
}

/// `x + Σ dᵢ εᵢ` with `εᵢεⱼ = 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dual<const N: usize> {
    /// The value.
    pub x: f64,
    /// The gradient over the `N` variables.
    pub d: [f64; N],
}

impl<const N: usize> Dual<N> {
    /// Variable number `i` at value `x` (unit gradient along `i`).
    pub fn var(x: f64, i: usize) -> Self {
        let mut d = [0.0; N];
        d[i] = 1.0;
        Dual { x, d }
    }
    fn chain(self, f: f64, df: f64) -> Self {
        Dual { x: f, d: self.d.map(|v| v * df) }
    }
}

impl<const N: usize> Add for Dual<N> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Dual { x: self.x + o.x, d: std::array::from_fn(|i| self.d[i] + o.d[i]) }
    }
}
impl<const N: usize> Sub for Dual<N> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        Dual { x: self.x - o.x, d: std::array::from_fn(|i| self.d[i] - o.d[i]) }
    }
}
impl<const N: usize> Mul for Dual<N> {
    type Output = Self;
    // The product rule: d(xy) = dx y + x dy.
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn mul(self, o: Self) -> Self {
        Dual { x: self.x * o.x, d: std::array::from_fn(|i| self.d[i] * o.x + self.x * o.d[i]) }
    }
}
impl<const N: usize> Div for Dual<N> {
    type Output = Self;
    // The quotient rule: d(x/y) = (dx − (x/y) dy)/y.
    #[allow(clippy::suspicious_arithmetic_impl)]
    fn div(self, o: Self) -> Self {
        let inv = 1.0 / o.x;
        let q = self.x * inv;
        Dual { x: q, d: std::array::from_fn(|i| (self.d[i] - q * o.d[i]) * inv) }
    }
}
impl<const N: usize> Neg for Dual<N> {
    type Output = Self;
    fn neg(self) -> Self {
        Dual { x: -self.x, d: self.d.map(|v| -v) }
    }
}
impl<const N: usize> Add<f64> for Dual<N> {
    type Output = Self;
    fn add(self, o: f64) -> Self {
        Dual { x: self.x + o, d: self.d }
    }
}
impl<const N: usize> Mul<f64> for Dual<N> {
    type Output = Self;
    fn mul(self, o: f64) -> Self {
        Dual { x: self.x * o, d: self.d.map(|v| v * o) }
    }
}

impl<const N: usize> Scalar for Dual<N> {
    fn cst(x: f64) -> Self {
        Dual { x, d: [0.0; N] }
    }
    fn value(&self) -> f64 {
        self.x
    }
    fn sqrt(self) -> Self {
        let r = self.x.sqrt();
        self.chain(r, if r > 0.0 { 0.5 / r } else { 0.0 })
    }
    fn atan2(self, x: Self) -> Self {
        // d atan2(y, x) = (x dy − y dx)/(x² + y²).
        let (y0, x0) = (self.x, x.x);
        let r2 = x0 * x0 + y0 * y0;
        let s = if r2 > 0.0 { 1.0 / r2 } else { 0.0 };
        Dual { x: y0.atan2(x0), d: std::array::from_fn(|i| (x0 * self.d[i] - y0 * x.d[i]) * s) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_central_differences() {
        // f(a, b) = atan2(a b, √(a² + b)) / (a − b): its gradient from the
        // duals against central differences of the f64 version.
        fn f<T: Scalar>(a: T, b: T) -> T {
            (a * b).atan2((a * a + b).sqrt()) / (a - b) * 3.0 + 1.0
        }
        let (a, b) = (0.7, -0.3);
        let g = f(Dual::<2>::var(a, 0), Dual::<2>::var(b, 1));
        let h = 1e-6;
        let da = (f(a + h, b) - f(a - h, b)) / (2.0 * h);
        let db = (f(a, b + h) - f(a, b - h)) / (2.0 * h);
        assert!((g.x - f(a, b)).abs() < 1e-15);
        assert!((g.d[0] - da).abs() < 1e-8, "{} {da}", g.d[0]);
        assert!((g.d[1] - db).abs() < 1e-8, "{} {db}", g.d[1]);
    }
}
