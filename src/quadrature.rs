//! Gauss-Legendre quadrature (Newton iteration on the Legendre recurrence).

/// Nodes and weights of the `n`-point Gauss-Legendre rule on `[-1, 1]`.
pub fn gauss_legendre(n: usize) -> (Vec<f64>, Vec<f64>) {
    let mut x = vec![0.0; n];
    let mut w = vec![0.0; n];
    let nf = n as f64;
    for i in 0..n.div_ceil(2) {
        let mut z = (std::f64::consts::PI * (i as f64 + 0.75) / (nf + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, z);
            for k in 2..=n {
                let kf = k as f64;
                let p2 = ((2.0 * kf - 1.0) * z * p1 - (kf - 1.0) * p0) / kf;
                p0 = p1;
                p1 = p2;
            }
            let pn = if n == 1 { z } else { p1 };
            let pnm1 = if n == 1 { 1.0 } else { p0 };
            dp = nf * (z * pn - pnm1) / (z * z - 1.0);
            let dz = pn / dp;
            z -= dz;
            if dz.abs() < 1e-16 {
                break;
            }
        }
        x[i] = -z;
        x[n - 1 - i] = z;
        let wi = 2.0 / ((1.0 - z * z) * dp * dp);
        w[i] = wi;
        w[n - 1 - i] = wi;
    }
    (x, w)
}

/// Composite rule: `points_per_panel`-point Gauss-Legendre on each panel of
/// `breaks` (sorted), with each interval split into panels no longer than
/// `max_panel`.
pub fn composite(breaks: &[f64], max_panel: f64, points_per_panel: usize) -> (Vec<f64>, Vec<f64>) {
    let rule = gauss_legendre(points_per_panel);
    panels(breaks, max_panel, |_| &rule)
}

/// The points and weights of `rule(h)` (a Gauss-Legendre rule on
/// `[-1, 1]`) on each panel of `breaks`, each interval split into equal
/// panels of length `h` no longer than `max_panel`.
fn panels<'r>(breaks: &[f64], max_panel: f64, rule: impl Fn(f64) -> &'r (Vec<f64>, Vec<f64>)) -> (Vec<f64>, Vec<f64>) {
    let mut xs = Vec::new();
    let mut ws = Vec::new();
    for pair in breaks.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        if b <= a {
            continue;
        }
        let np = ((b - a) / max_panel).ceil().max(1.0) as usize;
        let h = (b - a) / np as f64;
        let (gx, gw) = rule(h);
        for p in 0..np {
            let lo = a + p as f64 * h;
            for (x, w) in gx.iter().zip(gw) {
                xs.push(lo + 0.5 * h * (x + 1.0));
                ws.push(0.5 * h * w);
            }
        }
    }
    (xs, ws)
}

/// As [`composite`], with fewer points on panels much shorter than
/// `max_panel` (dense station tables): each panel of length `h` gets the
/// fewest points `p` (from 3 up to `points_per_panel`) whose Gauss error
/// bound for an integrand of wavenumber `k = 4 / max_panel` (a product of
/// two functions resolved at 2 rad a panel), `(h k / 2)^{2p} / (2p)!`
/// relative, is below 1e-15 (the bound is some 40 times the Gauss error term
/// for such a wave); full-length panels keep `points_per_panel`.
/// The cost of a table of `n` stations then grows as `n` with a small
/// constant (3-4 points an interval) instead of `points_per_panel` a
/// station.
pub fn composite_graded(breaks: &[f64], max_panel: f64, points_per_panel: usize) -> (Vec<f64>, Vec<f64>) {
    let lo = 3.min(points_per_panel);
    let rules: Vec<(Vec<f64>, Vec<f64>)> =
        (0..=points_per_panel).map(|p| if p >= lo { gauss_legendre(p) } else { (vec![], vec![]) }).collect();
    let k = 4.0 / max_panel;
    let points = |h: f64| -> usize {
        let x = 0.5 * h * k;
        let mut bound = 1.0; // x^{2p} / (2p)!, built up from p = 0
        for p in 1..=points_per_panel {
            bound *= x * x / ((2 * p - 1) * (2 * p)) as f64;
            if p >= lo && bound <= 1e-15 {
                return p;
            }
        }
        points_per_panel
    };
    panels(breaks, max_panel, |h| &rules[points(h)])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_polynomials_exactly() {
        // An n-point rule is exact for degree 2n-1 (Abramowitz & Stegun 25.4.29).
        for n in [1, 2, 5, 10, 17] {
            let (x, w) = gauss_legendre(n);
            for d in 0..(2 * n) {
                let got: f64 = x.iter().zip(&w).map(|(x, w)| w * x.powi(d as i32)).sum();
                let exact = if d % 2 == 1 { 0.0 } else { 2.0 / (d as f64 + 1.0) };
                assert!((got - exact).abs() < 1e-14, "n={n} d={d} got={got}");
            }
        }
    }

    #[test]
    fn composite_integrates_sine() {
        // ∫_0^π sin x dx = 2
        let (x, w) = composite(&[0.0, 1.0, std::f64::consts::PI], 0.3, 6);
        let got: f64 = x.iter().zip(&w).map(|(x, w)| w * x.sin()).sum();
        assert!((got - 2.0).abs() < 1e-14);
    }

    #[test]
    fn graded_rule_integrates_a_product_of_resolved_waves_on_dense_breaks() {
        // ∫_0^1 sin²(a x) dx = 1/2 − sin(2a)/(4a), with a the wavenumber a
        // panel of max_panel resolves at 2 rad (a·max_panel = 2), on 5,000
        // uneven breaks: the few points per short panel keep the full rule's
        // accuracy.
        let max_panel = 1.0 / 40.0;
        let a = 2.0 / max_panel;
        let breaks: Vec<f64> = (0..=5000).map(|i| (i as f64 / 5000.0).powf(1.3)).collect();
        let (x, w) = composite_graded(&breaks, max_panel, 10);
        assert!(x.len() <= 4 * 5000, "{} points", x.len());
        let got: f64 = x.iter().zip(&w).map(|(x, w)| w * (a * x).sin().powi(2)).sum();
        let exact = 0.5 - (2.0 * a).sin() / (4.0 * a);
        assert!((got - exact).abs() < 1e-14, "{got} vs {exact}");
        // Full-length panels keep every point of the full rule.
        let (x, _) = composite_graded(&[0.0, 1.0], max_panel, 10);
        assert_eq!(x.len(), 400);
    }
}
