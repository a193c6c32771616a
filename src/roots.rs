//! Scalar root finding and maximization, one of each for every caller:
//! bisection, the Illinois variant of regula falsi, Newton's method
//! safeguarded by a bracket, and Brent's parabolic maximization. The
//! functions they search are solves (a speed, a design value), so each
//! evaluation may fail: every method passes the error on.

use crate::error::Result;

/// The point of a sign change of `pass` between `fail` (where it is
/// false) and `pass_at` (where it is true) by bisection, until `narrow`
/// says the bracket is small enough: its midpoint. For a function with no
/// useful slope near its root (a growth rate rising like a square root at
/// the edge of an undamped instability band, where interpolation helps
/// nothing).
pub(crate) fn bisect(
    mut pass: impl FnMut(f64) -> Result<bool>,
    fail: f64,
    pass_at: f64,
    narrow: impl Fn(f64, f64) -> bool,
) -> Result<f64> {
    let (mut a, mut b) = (fail, pass_at);
    while !narrow(a, b) {
        let m = 0.5 * (a + b);
        if pass(m)? {
            b = m;
        } else {
            a = m;
        }
    }
    Ok(0.5 * (a + b))
}

/// Where [`illinois`] stopped: the bracket's ends (`f ≤ 0` at `neg`,
/// `f > 0` at `pos`, with what the last evaluation at `pos` returned) and
/// the last point evaluated, the root's estimate.
#[derive(Debug, Clone)]
pub(crate) struct Bracketed<T> {
    /// The end where `f ≤ 0`.
    pub(crate) neg: f64,
    /// The end where `f > 0`.
    pub(crate) pos: f64,
    /// What `f` returned beside its value at `pos` (`None` if `pos` is
    /// still the end it started from).
    pub(crate) pos_value: Option<T>,
    /// The last point evaluated (the starting `pos` when none was).
    pub(crate) last: f64,
}

/// A root of `f` bracketed by `neg = (x, f(x) ≤ 0)` and `pos = (x, f(x) >
/// 0)` by the Illinois variant of regula falsi (Dowell & Jarratt, BIT 11,
/// 1971): the secant point of the bracket, with the value kept at an end
/// that stays twice in a row halved. `f` returns its value and what else
/// the evaluation found, or `None` where the function is not defined (the
/// search then returns `None`). Stops before an evaluation when `narrow`
/// says the bracket is small enough, after one when `close` accepts the
/// value there, or after `max_iter` evaluations.
pub(crate) fn illinois<T>(
    mut f: impl FnMut(f64) -> Result<Option<(f64, T)>>,
    neg: (f64, f64),
    pos: (f64, f64),
    narrow: impl Fn(f64, f64) -> bool,
    close: impl Fn(f64, f64, &T) -> bool,
    max_iter: usize,
) -> Result<Option<Bracketed<T>>> {
    let ((mut xa, mut fa), (mut xb, mut fb)) = (neg, pos);
    let mut out = Bracketed { neg: xa, pos: xb, pos_value: None, last: xb };
    let mut side = 0i8;
    for _ in 0..max_iter {
        if narrow(xa, xb) {
            break;
        }
        let mut c = (xa * fb - xb * fa) / (fb - fa);
        if !c.is_finite() || c <= xa.min(xb) || c >= xa.max(xb) {
            c = 0.5 * (xa + xb);
        }
        let Some((fc, value)) = f(c)? else { return Ok(None) };
        out.last = c;
        let done = close(c, fc, &value);
        if fc > 0.0 {
            (xb, fb) = (c, fc);
            out.pos_value = Some(value);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            (xa, fa) = (c, fc);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
        (out.neg, out.pos) = (xa, xb);
        if done {
            break;
        }
    }
    Ok(Some(out))
}

/// Where [`newton`] stopped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Newton {
    /// The last point evaluated.
    pub(crate) x: f64,
    /// `f` there.
    pub(crate) f: f64,
    /// Evaluations made.
    pub(crate) iterations: usize,
    /// Steps that fell back to bisection.
    pub(crate) bisections: usize,
    /// `|f(x)| ≤ ftol`.
    pub(crate) converged: bool,
}

/// A root of `f` by Newton's method from `start`, safeguarded by the
/// bracket `neg` (`f < 0`), `pos` (`f > 0`): `f` returns its value and its
/// derivative where it has one; a step leaving the bracket, or a missing
/// or zero derivative, bisects it instead. Stops at `|f| ≤ ftol`, when the
/// bracket has shrunk to a few ulps, or after `max_iter` evaluations
/// ([`Newton::converged`] says which).
pub(crate) fn newton(
    mut f: impl FnMut(f64) -> Result<(f64, Option<f64>)>,
    neg: f64,
    pos: f64,
    start: f64,
    ftol: f64,
    max_iter: usize,
) -> Result<Newton> {
    let (mut a, mut b) = (neg, pos);
    let mut out = Newton { x: start, f: f64::NAN, iterations: 0, bisections: 0, converged: false };
    loop {
        let (fx, d) = f(out.x)?;
        out.f = fx;
        out.iterations += 1;
        if fx.abs() <= ftol {
            out.converged = true;
            return Ok(out);
        }
        if fx < 0.0 {
            a = out.x;
        } else {
            b = out.x;
        }
        if out.iterations >= max_iter || (a - b).abs() <= 4.0 * f64::EPSILON * out.x.abs().max(f64::MIN_POSITIVE) {
            return Ok(out);
        }
        let step = d.filter(|d| *d != 0.0).map(|d| out.x - fx / d);
        let (l, h) = (a.min(b), a.max(b));
        out.x = match step {
            Some(n) if n > l && n < h => n,
            _ => {
                out.bisections += 1;
                0.5 * (a + b)
            }
        };
    }
}

/// Maximizes `f` on `[a, b]` by Brent's method (parabolic steps with
/// golden-section fallback; Brent, *Algorithms for Minimization without
/// Derivatives*, 1973, ch. 5) from a known interior point `(x0, f0)`, to a
/// relative 1e-7 in `x`. Returns the best point found and its value.
pub(crate) fn brent_max(f: &dyn Fn(f64) -> Result<f64>, a: f64, b: f64, x0: f64, f0: f64) -> Result<(f64, f64)> {
    const CGOLD: f64 = 0.381_966_011_250_105;
    let (mut a, mut b) = (a.min(b), a.max(b));
    if !(b > a) {
        return Ok((x0, f0));
    }
    // Minimize h = −f.
    let (mut x, mut w, mut v) = (x0, x0, x0);
    let (mut fx, mut fw, mut fv) = (-f0, -f0, -f0);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..100 {
        let xm = 0.5 * (a + b);
        let tol1 = 1e-7 * x.abs().max(1e-3 * (b - a)) + 1e-12;
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            let etemp = e;
            e = d;
            if !(p.abs() >= (0.5 * q * etemp).abs() || p <= q * (a - x) || p >= q * (b - x)) {
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = tol1.copysign(xm - x);
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let fu = -f(u)?;
        if fu <= fx {
            if u >= x {
                a = x;
            } else {
                b = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    Ok((x, -fx))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_method_finds_a_closed_form_root_or_maximum() {
        // x³ − 2 = 0 at 2^(1/3); −(x − 1)² + 3 is largest at 1.
        let cube = 2f64.cbrt();
        let f = |x: f64| x * x * x - 2.0;
        let b = bisect(|x| Ok(f(x) > 0.0), 0.0, 2.0, |a, b| (b - a).abs() < 1e-14).unwrap();
        assert!((b - cube).abs() < 1e-13, "{b}");
        let i = illinois(
            |x| Ok(Some((f(x), ()))),
            (0.0, f(0.0)),
            (2.0, f(2.0)),
            |_, _| false,
            |_, fx, _| fx.abs() < 1e-15,
            100,
        )
        .unwrap()
        .unwrap();
        assert!((i.last - cube).abs() < 1e-14, "{}", i.last);
        assert!(i.neg <= cube && cube <= i.pos);
        let n = newton(|x| Ok((f(x), Some(3.0 * x * x))), 0.0, 2.0, 1.0, 1e-14, 50).unwrap();
        assert!(n.converged && (n.x - cube).abs() < 1e-14, "{n:?}");
        // A missing derivative bisects.
        let n = newton(|x| Ok((f(x), None)), 0.0, 2.0, 1.0, 1e-12, 200).unwrap();
        assert!(n.converged && n.bisections == n.iterations - 1);
        let (x, v) = brent_max(&|x: f64| Ok(-(x - 1.0) * (x - 1.0) + 3.0), 0.0, 4.0, 0.5, 2.75).unwrap();
        assert!((x - 1.0).abs() < 1e-6 && (v - 3.0).abs() < 1e-12, "{x} {v}");
        // Undefined somewhere: Illinois says so.
        let none = illinois(|_| Ok(None::<(f64, ())>), (0.0, -1.0), (1.0, 1.0), |_, _| false, |_, _, _| false, 10);
        assert!(none.unwrap().is_none());
    }
}
