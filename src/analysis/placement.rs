//! Frequency placement on a Campbell diagram (docs/theory.md §5,
//! "Frequency placement"): where each tracked curve crosses the per-rev
//! lines `n Ω` inside a band of rotor speeds, and where it stays within a
//! relative margin of one.

use crate::error::{Error, Result};

/// One crossing of a tracked curve with a per-rev line.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossing {
    /// Index of the curve (column of the Campbell data).
    pub curve: usize,
    /// The curve's name.
    pub name: String,
    /// The per-rev line `n`.
    pub per_rev: f64,
    /// Rotor speed of the crossing (rpm).
    pub rpm: f64,
    /// The curve's natural frequency there, `n Ω` (rad/s).
    pub frequency: f64,
    /// Whether the crossing was refined by solves at intermediate speeds
    /// (else it is the linear interpolation of the curve between grid speeds).
    pub refined: bool,
}

/// The relative margin `|ω/(nΩ) − 1|` of a near miss when none is given.
pub const DEFAULT_MARGIN: f64 = 0.1;

/// A stretch of rotor speed where a curve is closer than the margin to a
/// per-rev line: `|ω/(nΩ) − 1| < margin`.
#[derive(Debug, Clone, PartialEq)]
pub struct NearMiss {
    /// Index of the curve.
    pub curve: usize,
    /// The curve's name.
    pub name: String,
    /// The per-rev line `n`.
    pub per_rev: f64,
    /// Start of the stretch (rpm), inside the band.
    pub rpm_lo: f64,
    /// End of the stretch (rpm), inside the band.
    pub rpm_hi: f64,
    /// Smallest `|ω/(nΩ) − 1|` over the stretch: 0 where the curve crosses
    /// the line, else the least on the grid speeds and the stretch's ends.
    pub closest: f64,
}

/// The result of [`placement`].
#[derive(Debug, Clone, PartialEq)]
pub struct Placement {
    /// The per-rev lines examined.
    pub per_rev: Vec<f64>,
    /// The band of rotor speeds (rpm), clipped to the diagram's range.
    pub rpm_band: (f64, f64),
    /// The relative margin.
    pub margin: f64,
    /// Crossings inside the band, by curve, line, then rpm.
    pub crossings: Vec<Crossing>,
    /// Stretches closer than the margin, by curve, line, then rpm.
    pub near: Vec<NearMiss>,
    /// Notes: a band clipped to the diagram, a crossing left unrefined.
    pub warnings: Vec<String>,
}

/// The oscillatory natural frequencies (rad/s) of a solve at a rotor speed
/// (rpm), for [`placement`] to refine a crossing.
pub type Refiner<'a> = dyn Fn(f64) -> Result<Vec<f64>> + 'a;

/// Deepest refinement of one crossing (Illinois steps).
const MAX_ITER: usize = 60;

/// Where the tracked curves `frequency[step][curve]` (rad/s, over the rotor
/// speeds `rpm`, any order) cross the per-rev lines `n Ω` inside
/// `rpm_band`, and the stretches where `|ω/(nΩ) − 1| < margin`.
///
/// Crossings are found on each grid interval where `ω − nΩ` changes sign,
/// by linear interpolation of the curve; with `refine`, each is then
/// refined by the Illinois method on `ω(r) − nΩ(r)`, `ω(r)` the solve's
/// natural frequency nearest the interpolated curve, bracketed by the grid
/// speeds (to 1e-10 relative). A grid interval where the curve is lost or a
/// real root (frequency 0 or NaN) at either end is skipped.
pub fn placement(
    rpm: &[f64],
    frequency: &[Vec<f64>],
    names: &[String],
    per_rev: &[f64],
    rpm_band: Option<(f64, f64)>,
    margin: f64,
    refine: Option<&Refiner<'_>>,
) -> Result<Placement> {
    if rpm.is_empty() || frequency.len() != rpm.len() {
        return Err(Error::LengthMismatch { field: "frequency".into(), got: frequency.len(), expected: rpm.len() });
    }
    let n_curves = names.len();
    if let Some(k) = frequency.iter().position(|f| f.len() != n_curves) {
        return Err(Error::LengthMismatch {
            field: format!("frequency[{k}]"),
            got: frequency[k].len(),
            expected: n_curves,
        });
    }
    if per_rev.is_empty() {
        return Err(Error::invalid("per_rev", "[]", "at least one per-rev line"));
    }
    for (i, &n) in per_rev.iter().enumerate() {
        if !(n.is_finite() && n > 0.0) {
            return Err(Error::invalid(format!("per_rev[{i}]"), n, "a finite per-rev number > 0"));
        }
    }
    if !(margin.is_finite() && (0.0..1.0).contains(&margin)) {
        return Err(Error::invalid("margin", margin, "a relative margin in [0, 1)"));
    }
    for (i, &r) in rpm.iter().enumerate() {
        if !(r.is_finite() && r >= 0.0) {
            return Err(Error::invalid(format!("rpm[{i}]"), r, "a finite rotor speed >= 0"));
        }
    }
    let mut order: Vec<usize> = (0..rpm.len()).collect();
    order.sort_by(|&a, &b| rpm[a].total_cmp(&rpm[b]));
    order.dedup_by(|a, b| rpm[*a] == rpm[*b]);
    let grid: Vec<f64> = order.iter().map(|&k| rpm[k]).collect();
    let (glo, ghi) = (grid[0], grid[grid.len() - 1]);
    let mut warnings = vec![];
    let (lo, hi) = match rpm_band {
        None => (glo, ghi),
        Some((lo, hi)) => {
            if !(lo.is_finite() && hi.is_finite() && lo < hi) {
                return Err(Error::invalid("rpm_band", format!("({lo}, {hi})"), "two finite speeds lo < hi (rpm)"));
            }
            if hi < glo || lo > ghi {
                return Err(Error::invalid(
                    "rpm_band",
                    format!("({lo}, {hi})"),
                    format!("a band overlapping the diagram's speeds ({glo} to {ghi} rpm)"),
                ));
            }
            if lo < glo || hi > ghi {
                warnings.push(format!(
                    "rpm_band ({lo}, {hi}) clipped to the diagram's speeds ({}, {})",
                    lo.max(glo),
                    hi.min(ghi)
                ));
            }
            (lo.max(glo), hi.min(ghi))
        }
    };
    let omega = |r: f64| r * std::f64::consts::PI / 30.0;
    let ok = |w: f64| w.is_finite() && w > 0.0;
    let mut crossings = vec![];
    let mut near = vec![];
    for c in 0..n_curves {
        let f: Vec<f64> = order.iter().map(|&k| frequency[k][c]).collect();
        // The curve by linear interpolation through `nodes` (None where lost
        // or real).
        let interp = |nodes: &[(f64, f64)], r: f64| -> Option<f64> {
            let j = nodes.partition_point(|x| x.0 < r);
            if j < nodes.len() && nodes[j].0 == r {
                return ok(nodes[j].1).then_some(nodes[j].1);
            }
            if j == 0 || j == nodes.len() {
                return None;
            }
            let ((ra, fa), (rb, fb)) = (nodes[j - 1], nodes[j]);
            (ok(fa) && ok(fb)).then(|| fa + (fb - fa) * (r - ra) / (rb - ra))
        };
        let grid_nodes: Vec<(f64, f64)> = grid.iter().copied().zip(f.iter().copied()).collect();
        // Crossings of the curve with the line `factor · Ω` on the grid
        // intervals that overlap the band.
        let cross = |factor: f64, warnings: &mut Vec<String>| -> Vec<(f64, f64, bool)> {
            let mut out = vec![];
            for j in 0..grid.len().saturating_sub(1) {
                let (ra, rb) = (grid[j], grid[j + 1]);
                if rb < lo || ra > hi || !(ok(f[j]) && ok(f[j + 1])) {
                    continue;
                }
                let (ha, hb) = (f[j] - factor * omega(ra), f[j + 1] - factor * omega(rb));
                if (ha > 0.0) == (hb > 0.0) {
                    continue;
                }
                let mut r = ra + (rb - ra) * ha / (ha - hb);
                let mut refined = false;
                if let Some(solve) = refine {
                    match refine_crossing(solve, factor, (ra, ha, f[j]), (rb, hb, f[j + 1])) {
                        Ok(Some(x)) => {
                            r = x;
                            refined = true;
                        }
                        Ok(None) => warnings.push(format!(
                            "curve {} ('{}'): the crossing with {factor}/rev near {r:.2} rpm is interpolated (the curve was not identified in the refining solves)",
                            c + 1,
                            names[c]
                        )),
                        Err(e) => warnings.push(format!(
                            "curve {} ('{}'): the crossing with {factor}/rev near {r:.2} rpm is interpolated ({e})",
                            c + 1,
                            names[c]
                        )),
                    }
                }
                out.push((r, factor * omega(r), refined));
            }
            out
        };
        for &n in per_rev {
            let on: Vec<_> = cross(n, &mut warnings).into_iter().filter(|x| (lo..=hi).contains(&x.0)).collect();
            for &(r, w, refined) in &on {
                crossings.push(Crossing {
                    curve: c,
                    name: names[c].clone(),
                    per_rev: n,
                    rpm: r,
                    frequency: w,
                    refined,
                });
            }
            if margin == 0.0 {
                continue;
            }
            let mut cuts: Vec<f64> = vec![lo, hi];
            // The stretch ends, as nodes of the interpolated curve: a refined
            // end is then where the interpolant meets the margin line too.
            let mut nodes = grid_nodes.clone();
            for factor in [n * (1.0 - margin), n * (1.0 + margin)] {
                for (r, w, _) in cross(factor, &mut warnings) {
                    if (lo..=hi).contains(&r) {
                        cuts.push(r);
                    }
                    nodes.push((r, w));
                }
            }
            nodes.sort_by(|a, b| a.0.total_cmp(&b.0));
            nodes.dedup_by(|a, b| a.0 == b.0);
            cuts.extend(grid.iter().copied().filter(|&g| g > lo && g < hi));
            cuts.sort_by(f64::total_cmp);
            cuts.dedup();
            let at = |r: f64| interp(&nodes, r);
            let inside = |r: f64| at(r).is_some_and(|w| omega(r) > 0.0 && (w / (n * omega(r)) - 1.0).abs() < margin);
            let gap = |r: f64| at(r).filter(|_| omega(r) > 0.0).map(|w| (w / (n * omega(r)) - 1.0).abs());
            let mut open: Option<(f64, f64)> = None;
            let close = |span: (f64, f64), near: &mut Vec<NearMiss>| {
                let crosses = on.iter().any(|x| x.0 >= span.0 && x.0 <= span.1);
                let closest = if crosses {
                    0.0
                } else {
                    let pts = grid.iter().copied().filter(|&g| g >= span.0 && g <= span.1).chain([span.0, span.1]);
                    pts.filter_map(gap).fold(f64::INFINITY, f64::min).min(margin)
                };
                near.push(NearMiss {
                    curve: c,
                    name: names[c].clone(),
                    per_rev: n,
                    rpm_lo: span.0,
                    rpm_hi: span.1,
                    closest,
                });
            };
            for w in cuts.windows(2) {
                if inside(0.5 * (w[0] + w[1])) {
                    open = Some(open.map_or((w[0], w[1]), |o| (o.0, w[1])));
                } else if let Some(span) = open.take() {
                    close(span, &mut near);
                }
            }
            if let Some(span) = open {
                close(span, &mut near);
            }
        }
    }
    Ok(Placement { per_rev: per_rev.to_vec(), rpm_band: (lo, hi), margin, crossings, near, warnings })
}

/// Refines the root of `ω(r) − factor·Ω(r)` bracketed by two grid speeds
/// `(rpm, h, ω)` by the Illinois method ([`crate::roots::illinois`]);
/// `None` when a solve has no frequency near the interpolated curve.
fn refine_crossing(solve: &Refiner<'_>, factor: f64, a: (f64, f64, f64), b: (f64, f64, f64)) -> Result<Option<f64>> {
    let omega = |r: f64| r * std::f64::consts::PI / 30.0;
    // The curve near r: the solve's frequency nearest the straight line
    // between the grid values, accepted within the grid step's change (and
    // 1 % of the frequency) of it.
    let slope = (b.2 - a.2) / (b.0 - a.0);
    let tol = (b.2 - a.2).abs() + 1e-2 * a.2.max(b.2);
    let h = |r: f64| -> Result<Option<(f64, f64)>> {
        let guess = a.2 + slope * (r - a.0);
        let nearest = solve(r)?.into_iter().min_by(|x, y| (x - guess).abs().total_cmp(&(y - guess).abs()));
        Ok(nearest.filter(|w| (w - guess).abs() <= tol).map(|w| (w - factor * omega(r), w)))
    };
    let (neg, pos) = if a.1 > 0.0 { ((b.0, b.1), (a.0, a.1)) } else { ((a.0, a.1), (b.0, b.1)) };
    let found = crate::roots::illinois(
        h,
        neg,
        pos,
        |x, y| (y - x).abs() <= 1e-10 * x.abs().max(y.abs()).max(1.0),
        |_, h, w| h.abs() <= 1e-13 * w,
        MAX_ITER,
    )?;
    Ok(found.map(|r| r.last))
}
