#![allow(clippy::needless_range_loop)]
//! The flexbeam (docs/theory.md §3, "Flexbeam") and the tension shared by
//! parallel tension paths ("Load paths").

use crate::common::rel;
use faer::prelude::Solve;
use rotormodes::retention::{tension_beam, Flexbeam, Flexstrap, PitchLink, Profile, RootStiffness};
use rotormodes::{paper, Method, ModeCounts, Operating, PartKind, Retention, Rotor};
use std::f64::consts::PI;

/// Case III's strap (the paper's Table 1): ℓ_f = e_a, EI_lag, EI_flap, GJ.
fn strap() -> Flexstrap {
    Flexstrap {
        length_f: paper::E_I,
        ei_lag_f: paper::EI_LAG_F,
        ei_flap_f: paper::EI_FLAP_F,
        gj_f: paper::GJ_F,
        ea: f64::INFINITY,
    }
}

fn uniform_beam(stations: usize) -> Flexbeam {
    let e = paper::E_I;
    let span = (0..stations).map(|i| e * i as f64 / (stations - 1) as f64).collect();
    Flexbeam::new(span, paper::EI_LAG_F, paper::EI_FLAP_F, paper::GJ_F)
}

/// The largest entry difference over the largest entry of each 2×2 block's
/// scale (`|a_ij − b_ij| / √(|b_ii b_jj|)`).
fn err5(a: &[[f64; 5]; 5], b: &[[f64; 5]; 5]) -> f64 {
    let mut e = 0.0f64;
    for i in 0..5 {
        for j in 0..5 {
            e = e.max((a[i][j] - b[i][j]).abs() / (b[i][i] * b[j][j]).abs().sqrt());
        }
    }
    e
}

fn strap_rows(s: &Flexstrap, t0: f64) -> [[f64; 5]; 5] {
    let mut r = Retention::free();
    r.add(None, PartKind::Flexstrap(s.clone())).unwrap();
    r.rows(t0).stiffness
}

#[test]
fn uniform_massless_flexbeam_is_the_flexstrap() {
    // The exact end stiffness of EI u'''' − T u'' = 0, clamped at the hub
    // (the closed form of docs/theory.md §3, `tension_beam`): from the
    // Euler limit (a = 0) through the series (a < 0.5) to the string
    // (a ≈ 36), to 1e-10 of each entry's scale.
    let b = uniform_beam(5);
    for t0 in [0.0, 1e3, 6.0e4, 2.5e5, 1.0e6, 1.0e8] {
        let a = strap_rows(&strap(), t0);
        let k = b.stiffness(t0, 0.0);
        let e = err5(&k, &a);
        assert!(e < 1e-10, "t0 = {t0}: {e:e}");
    }
}

#[test]
fn flexbeam_stiffness_converges_with_the_step() {
    // The integration (RK4 + one Richardson step, docs/theory.md §3) is
    // converged at the default step: halving it again changes no entry by
    // more than 1e-11 of its scale, on a tapered, twisted beam under
    // collective, and the differences fall as h⁵ (RK4's h⁴ removed).
    let mut b = tapered();
    b.twist_deg = Profile::Stations(vec![0.0, 6.0, -4.0, 10.0]);
    let t0 = 2.5e5;
    let k: Vec<_> = [2.0, 1.0, 0.5, 0.25].iter().map(|&r| b.stiffness_with(t0, 0.15, r)).collect();
    let d: Vec<f64> = (0..3).map(|i| err5(&k[i], &k[3])).collect();
    eprintln!("step × 2, 1, 1/2 against 1/4: {d:?}");
    assert!(d[1] < 1e-11, "{d:?}");
    assert!(d[0] / d[1] > 2f64.powf(4.5), "{d:?}");
}

/// A tapered flexbeam over four stations to e_a (rigidities falling
/// outboard, as a real flexbeam's do).
fn tapered() -> Flexbeam {
    let e = paper::E_I;
    Flexbeam::new(
        vec![0.0, 0.3 * e, 0.7 * e, e],
        vec![3.0e5, 2.2e5, 1.4e5, 1.0e5],
        vec![4.0e4, 2.5e4, 1.5e4, 1.2e4],
        vec![9.0e4, 7.0e4, 5.0e4, 4.0e4],
    )
}

/// Linear interpolation of station values at `x`.
fn lerp(span: &[f64], v: &[f64], x: f64) -> f64 {
    let i = span.windows(2).position(|w| x <= w[1]).unwrap_or(span.len() - 2);
    let r = (x - span[i]) / (span[i + 1] - span[i]);
    v[i] + (v[i + 1] - v[i]) * r
}

fn values(p: &Profile, n: usize) -> Vec<f64> {
    (0..n).map(|i| p.at(i)).collect()
}

/// Condensed end stiffness of a hub-clamped tension beam by an independent
/// cubic-Hermite finite-element model (Przemieniecki, Theory of Matrix
/// Structural Analysis, ch. 5 and 11: bending `∫N''ᵀ E N''`, geometric
/// `T∫N'ᵀN'`), DOFs `(v, v', w, w')` per node, `E = R diag(EI_lag, EI_flap) Rᵀ`
/// at pitch `θ(s)` (4-point Gauss per element), the hub node clamped and the
/// interior nodes eliminated one by one.
fn fe_stiffness(b: &Flexbeam, t0: f64, theta0: f64, n_el: usize) -> [[f64; 4]; 4] {
    let span = b.span.clone();
    let n = span.len();
    let (el, ef, gj, tw) = (values(&b.ei_lag, n), values(&b.ei_flap, n), values(&b.gj, n), values(&b.twist_deg, n));
    let len = *span.last().unwrap();
    // τ(s) by a fine composite Simpson rule on 1/GJ.
    let g_of = |x: f64| {
        let m = 2000;
        let h = x / m as f64;
        let f = |s: f64| 1.0 / lerp(&span, &gj, s);
        (0..m).map(|k| h / 6.0 * (f(k as f64 * h) + 4.0 * f((k as f64 + 0.5) * h) + f((k + 1) as f64 * h))).sum::<f64>()
    };
    let gl = g_of(len);
    let gp = [-0.861_136_311_594_052_6, -0.339_981_043_584_856_3, 0.339_981_043_584_856_3, 0.861_136_311_594_052_6];
    let gw = [0.347_854_845_137_453_9, 0.652_145_154_862_546_1, 0.652_145_154_862_546_1, 0.347_854_845_137_453_9];
    let h = len / n_el as f64;
    let mut cond = [[0.0f64; 4]; 4]; // condensed stiffness at the current node
    let mut first = true;
    for e in 0..n_el {
        let x0 = e as f64 * h;
        let mut ke = [[0.0f64; 8]; 8];
        for q in 0..4 {
            let xi = 0.5 * (gp[q] + 1.0);
            let x = x0 + xi * h;
            let w = gw[q] * 0.5 * h;
            let th = lerp(&span, &tw, x).to_radians() + theta0 * g_of(x) / gl;
            let (s, c) = th.sin_cos();
            let (a, bb) = (lerp(&span, &el, x), lerp(&span, &ef, x));
            let em = [[a * c * c + bb * s * s, (a - bb) * s * c], [(a - bb) * s * c, a * s * s + bb * c * c]];
            // Hermite shape functions' first and second derivatives in x.
            let d1 = [
                (6.0 * xi * xi - 6.0 * xi) / h,
                3.0 * xi * xi - 4.0 * xi + 1.0,
                (-6.0 * xi * xi + 6.0 * xi) / h,
                3.0 * xi * xi - 2.0 * xi,
            ];
            let d2 =
                [(12.0 * xi - 6.0) / (h * h), (6.0 * xi - 4.0) / h, (-12.0 * xi + 6.0) / (h * h), (6.0 * xi - 2.0) / h];
            // Element DOFs: node a (v, v', w, w'), node b (v, v', w, w').
            let map = |fam: usize, k: usize| (k / 2) * 4 + fam * 2 + (k % 2);
            for fa in 0..2 {
                for fb in 0..2 {
                    for i in 0..4 {
                        for j in 0..4 {
                            let mut v = em[fa][fb] * d2[i] * d2[j];
                            if fa == fb {
                                v += t0 * d1[i] * d1[j];
                            }
                            ke[map(fa, i)][map(fb, j)] += w * v;
                        }
                    }
                }
            }
        }
        // Node a is the current node: add its condensed stiffness, then
        // eliminate it (the hub node is clamped: simply dropped).
        let mut out = [[0.0; 4]; 4];
        if first {
            for i in 0..4 {
                for j in 0..4 {
                    out[i][j] = ke[4 + i][4 + j];
                }
            }
            first = false;
        } else {
            let mut kaa = faer::Mat::<f64>::from_fn(4, 4, |i, j| ke[i][j] + cond[i][j]);
            let kab = faer::Mat::<f64>::from_fn(4, 4, |i, j| ke[i][4 + j]);
            kaa = faer::Mat::from_fn(4, 4, |i, j| 0.5 * (kaa[(i, j)] + kaa[(j, i)]));
            let x = kaa.llt(faer::Side::Lower).expect("positive definite").solve(&kab);
            for i in 0..4 {
                for j in 0..4 {
                    out[i][j] = ke[4 + i][4 + j] - (0..4).map(|k| kab[(k, i)] * x[(k, j)]).sum::<f64>();
                }
            }
        }
        cond = out;
    }
    cond
}

#[test]
fn tapered_twisted_flexbeam_matches_an_independent_fe_tension_beam() {
    // Taper, a built-in twist varying along the span and collective
    // twisting it elastically (θ = twist + θ₀τ): the condensed lag-flap
    // stiffness against the FE beam above, Richardson-extrapolated from 40
    // and 80 elements (80 and 160 at the highest tension, whose boundary
    // layer √(EI/T) is 0.09 m; cubic Hermite energy error ~ h⁴; finer, its
    // node-by-node condensation loses ~N³ to round-off); and the torsion
    // 1/∫ds/GJ against Simpson's rule.
    let mut b = tapered();
    b.twist_deg = Profile::Stations(vec![0.0, 6.0, -4.0, 10.0]);
    for (t0, theta0) in [(0.0, 0.0), (2.5e5, 0.0), (2.5e5, 0.2), (1.5e6, -0.3)] {
        let n = if t0 > 1e6 { 80 } else { 40 };
        let f1 = fe_stiffness(&b, t0, theta0, n);
        let f2 = fe_stiffness(&b, t0, theta0, 2 * n);
        let mut fe = [[0.0; 5]; 5];
        for i in 0..4 {
            for j in 0..4 {
                fe[i][j] = (16.0 * f2[i][j] - f1[i][j]) / 15.0;
            }
        }
        let k = b.stiffness(t0, theta0);
        fe[4][4] = k[4][4];
        let e = err5(&k, &fe);
        eprintln!("t0 = {t0}, θ0 = {theta0}: {e:e}");
        assert!(e < 1e-8, "t0 = {t0}, θ0 = {theta0}: {e:e}");
        // the twist couples lag and flap
        assert!(k[0][2].abs() > 1e-3 * (k[0][0] * k[2][2]).sqrt());
    }
    let gj = values(&b.gj, 4);
    let m = 4000;
    let h = paper::E_I / m as f64;
    let f = |s: f64| 1.0 / lerp(&b.span, &gj, s);
    let simpson: f64 =
        (0..m).map(|k| h / 6.0 * (f(k as f64 * h) + 4.0 * f((k as f64 + 0.5) * h) + f((k + 1) as f64 * h))).sum();
    assert!(rel(b.stiffness(0.0, 0.0)[4][4], 1.0 / simpson) < 1e-12);
}

#[test]
fn constant_pitch_rotates_the_eq14_blocks() {
    // Principal axes at a constant pitch θ: the tension is isotropic, so the
    // beam is the two principal beams side by side and its Eq. 14 matrix is
    // theirs rotated, K = R diag(K_lag, K_flap) Rᵀ blockwise (R = [[c, −s],
    // [s, c]] on (v, w)): K_vv = c²K_lag + s²K_flap, K_ww = s²K_lag +
    // c²K_flap, K_vw = cs(K_lag − K_flap), each block the closed-form end
    // stiffness of EI u'''' − T u'' = 0.
    for th_deg in [10.0f64, 35.0, -60.0] {
        let mut b = uniform_beam(3);
        b.twist_deg = Profile::Uniform(th_deg);
        let t0 = 2.5e5;
        let k = b.stiffness(t0, 0.0);
        let (s, c) = th_deg.to_radians().sin_cos();
        let l = tension_beam(paper::EI_LAG_F, paper::E_I, t0);
        let f = tension_beam(paper::EI_FLAP_F, paper::E_I, t0);
        let blk = |x: (f64, f64, f64)| [[x.0, x.1], [x.1, x.2]];
        let (kl, kf) = (blk(l), blk(f));
        let mut want = [[0.0; 5]; 5];
        for i in 0..2 {
            for j in 0..2 {
                want[i][j] = c * c * kl[i][j] + s * s * kf[i][j];
                want[2 + i][2 + j] = s * s * kl[i][j] + c * c * kf[i][j];
                want[i][2 + j] = c * s * (kl[i][j] - kf[i][j]);
                want[2 + i][j] = want[i][2 + j];
            }
        }
        want[4][4] = paper::GJ_F / paper::E_I;
        let e = err5(&k, &want);
        assert!(e < 1e-10, "θ = {th_deg}: {e:e}");
    }
}

fn t0_at(rotor: &Rotor, rpm: f64) -> f64 {
    let om = rpm * PI / 30.0;
    om * om * rotor.blade_matrices(0.0, 0.0).unwrap().tension_root
}

/// Case III's blade and its pitch link and snubbers, the strap replaced by `straps`.
fn case_iii_with(straps: Vec<PartKind>) -> Rotor {
    let base = paper::case("III", ModeCounts::default(), &[]).unwrap();
    let mut r = Retention::free();
    for p in straps {
        r.add(None, p).unwrap();
    }
    for p in base.retention().parts() {
        if !matches!(p.kind, PartKind::Flexstrap(_)) {
            r.add(Some(&p.name), p.kind.clone()).unwrap();
        }
    }
    base.with_retention(r)
}

/// The frequencies of `rotor` and of the same rotor with its tension paths
/// replaced by the closed-form strap stiffness at the tensions `shares`.
fn compare_with_closed_form(rotor: &Rotor, eis: &[(f64, f64)], shares: &[f64], rpm: f64) -> f64 {
    let t0 = t0_at(rotor, rpm);
    let mut k = [[0.0; 5]; 5];
    for (&(ei_l, ei_f), &share) in eis.iter().zip(shares) {
        let l = tension_beam(ei_l, paper::E_I, share * t0);
        let f = tension_beam(ei_f, paper::E_I, share * t0);
        for (a, b, x) in [(0, 1, l), (2, 3, f)] {
            k[a][a] += x.0;
            k[a][b] += x.1;
            k[b][a] += x.1;
            k[b][b] += x.2;
        }
        k[4][4] += paper::GJ_F / paper::E_I;
    }
    let mut r = Retention::free();
    r.add(None, PartKind::RootStiffness(RootStiffness { k })).unwrap();
    for p in rotor.retention().parts() {
        if p.kind.element().axial_stiffness().is_none() {
            r.add(Some(&p.name), p.kind.clone()).unwrap();
        }
    }
    let op = Operating::rpm(rpm);
    let a = rotor.modes(&op, Method::Lagrange).unwrap().frequency();
    let b = rotor.with_retention(r).modes(&op, Method::Lagrange).unwrap().frequency();
    (0..8).map(|i| rel(a[i], b[i])).fold(0.0, f64::max)
}

#[test]
fn parallel_flexbeams_share_the_tension_by_axial_stiffness() {
    // Two tension paths in parallel from the hub to the same attachment
    // stretch alike, so they carry T₀ in proportion to EA/ℓ (statics of
    // springs in parallel): with EA ratio r = 3 the stiffer carries 3/4.
    // Checked through the frequencies against the closed-form strap
    // stiffness at those tensions, and against the wrong shares.
    let (ea, r) = (2.0e8, 3.0);
    let mut b1 = uniform_beam(3);
    b1.ea = r * ea;
    let mut b2 = uniform_beam(3);
    b2.ei_lag = Profile::Uniform(0.5 * paper::EI_LAG_F);
    b2.ei_flap = Profile::Uniform(2.0 * paper::EI_FLAP_F);
    b2.ea = ea;
    let rotor = case_iii_with(vec![b1.into(), b2.into()]);
    let eis = [(paper::EI_LAG_F, paper::EI_FLAP_F), (0.5 * paper::EI_LAG_F, 2.0 * paper::EI_FLAP_F)];
    for rpm in [150.0, 286.0, 400.0] {
        let e = compare_with_closed_form(&rotor, &eis, &[0.75, 0.25], rpm);
        assert!(e < 1e-9, "{rpm} rpm: {e:e}");
        let wrong = compare_with_closed_form(&rotor, &eis, &[1.0, 1.0], rpm);
        assert!(wrong > 1e-4, "{rpm} rpm: {wrong:e}");
    }
    // Two rigid paths (ea = inf) split it equally; a single one carries all.
    let mut b3 = uniform_beam(3);
    b3.ei_lag = Profile::Uniform(0.5 * paper::EI_LAG_F);
    b3.ei_flap = Profile::Uniform(2.0 * paper::EI_FLAP_F);
    let rotor = case_iii_with(vec![uniform_beam(3).into(), b3.into()]);
    assert!(compare_with_closed_form(&rotor, &eis, &[0.5, 0.5], 286.0) < 1e-9);
    let rotor = case_iii_with(vec![uniform_beam(3).into()]);
    assert!(compare_with_closed_form(&rotor, &eis[..1], &[1.0], 286.0) < 1e-9);
}

#[test]
fn a_second_flexstrap_no_longer_carries_the_full_tension_again() {
    // Two identical straps in parallel: each carries T₀/2 (equal EA), so the
    // pair is the closed-form strap at T₀/2, twice; a finite `ea` beside a
    // rigid one carries nothing (the limit of the EA/ℓ rule).
    let eis = [(paper::EI_LAG_F, paper::EI_FLAP_F); 2];
    let rotor = case_iii_with(vec![strap().into(), strap().into()]);
    assert!(compare_with_closed_form(&rotor, &eis, &[0.5, 0.5], 286.0) < 1e-9);
    let mut soft = strap();
    soft.ea = 1e8;
    let rotor = case_iii_with(vec![strap().into(), soft.into()]);
    assert!(compare_with_closed_form(&rotor, &eis, &[1.0, 0.0], 286.0) < 1e-9);
    let r = rotor.retention();
    assert_eq!(r.tension_shares(10.0).iter().take(2).copied().collect::<Vec<_>>(), vec![10.0, 0.0]);
}

#[test]
fn flexbeam_under_collective_twists_elastically() {
    // τ(e_a) = 1: a uniform flexbeam with twist_deg = −θ₀·(1 − τ)… is not
    // expressible, but a uniform one under collective θ₀ has pitch θ₀ s/e_a;
    // at EI_lag = EI_flap the pitch has no effect (isotropic section), so
    // the collective leaves it the flexstrap.
    let mut b = uniform_beam(3);
    b.ei_flap = Profile::Uniform(paper::EI_LAG_F);
    let mut s = strap();
    s.ei_flap_f = paper::EI_LAG_F;
    let e = err5(&b.stiffness(2.5e5, 0.4), &strap_rows(&s, 2.5e5));
    assert!(e < 1e-10, "{e:e}");
    // and with EI_lag ≠ EI_flap the collective couples lag and flap, the
    // coupling changing sign with θ₀.
    let b = uniform_beam(3);
    let (kp, km) = (b.stiffness(2.5e5, 0.2), b.stiffness(2.5e5, -0.2));
    assert!(kp[0][2].abs() > 0.0 && rel(kp[0][2], -km[0][2]) < 1e-12);
}

#[test]
fn flexbeam_input_errors_name_the_field() {
    let mut r = Retention::free();
    // A hub clamp at a negative radius.
    let mut b = uniform_beam(3);
    b.span[0] = -0.1;
    let e = r.add(None, PartKind::Flexbeam(b)).unwrap_err();
    assert_eq!(e.field(), Some("flexbeam.span[0]"), "{e}");
    let mut b = uniform_beam(3);
    b.gj = Profile::Stations(vec![1.0, 2.0]);
    let e = r.add(None, PartKind::Flexbeam(b)).unwrap_err();
    assert_eq!(e.field(), Some("flexbeam.gj"), "{e}");
    let mut b = uniform_beam(3);
    b.ei_lag = Profile::Stations(vec![1.0, -2.0, 3.0]);
    let e = r.add(None, PartKind::Flexbeam(b)).unwrap_err();
    assert_eq!(e.field(), Some("flexbeam.ei_lag[1]"), "{e}");
    let mut b = uniform_beam(3);
    b.mass = Profile::Stations(vec![2.0, -1.0, 2.0]);
    let e = r.add(None, PartKind::Flexbeam(b)).unwrap_err();
    assert_eq!(e.field(), Some("flexbeam.mass[1]"), "{e}");
    // The span must end at the blade's attachment e_a.
    let mut b = uniform_beam(3);
    b.span[2] = 1.5;
    let rotor = case_iii_with(vec![b.into()]);
    let e = rotor.modes(&Operating::rpm(286.0), Method::Lagrange).unwrap_err();
    assert_eq!(e.field(), Some("flexbeam.span[2]"), "{e}");
}

#[test]
fn flexbeam_reads_and_writes_toml() {
    let mut r = Retention::free();
    let mut b = tapered();
    b.twist_deg = Profile::Uniform(5.0);
    b.ea = 3e8;
    r.add(None, PartKind::Flexbeam(b)).unwrap();
    r.add(None, PartKind::PitchLink(PitchLink { k_c: 1e6, e_theta: 0.17, delta3_deg: 0.0, hinge: 0.0 })).unwrap();
    let text = r.to_toml().unwrap();
    assert_eq!(Retention::from_toml(&text).unwrap(), r, "{text}");
    assert!(r.param_names().contains(&"flexbeam.ea".to_string()));
    let r2 = r.with_params(&[("flexbeam.twist_deg", 7.0)]).unwrap();
    assert_eq!(r2.param("flexbeam.twist_deg").unwrap(), 7.0);
}

/// A flexbeam so soft under its tension that it acts as a string
/// (`√(T₀/EI) e_a` above [`Flexbeam::MAX_TENSION_NUMBER`]) is a typed error
/// naming its softest rigidity, not a long integration.
#[test]
fn a_string_like_flexbeam_is_an_error_naming_its_rigidity() {
    let beam = Flexbeam::new(vec![0.0, 1.0], 1e-3, 2e-3, 1.0);
    let mut r = Retention::free();
    r.add(Some("beam"), beam).unwrap();
    let err = r.check_tension(1e6).unwrap_err();
    assert!(err.to_string().contains("beam.ei_lag"), "{err}");
    assert!(r.check_tension(0.0).is_ok());
}

// ------------------------------------------------------- hub clamp radius

/// The bearingless example with its flexbeam (tables at `[0, 0.4, 0.8]`)
/// clamped at `hub`: the same tables at `[hub, 0.4, 0.8]`, or (`rigid`)
/// clamped at the axis with a segment from 0 to `hub` of `rigid` times the
/// beam's first rigidities, then the beam's tables from `hub + 1e-7` on.
fn bearingless_flexbeam(hub: f64, rigid: Option<f64>) -> String {
    let text = include_str!("../../python/rotormodes/examples/bearingless.toml");
    let tables: [(&str, [f64; 3]); 4] = [
        ("ei_lag", [1.6e5, 1.2e5, 1.0e5]),
        ("ei_flap", [4.0e3, 3.0e3, 2.5e3]),
        ("gj", [1000.0, 800.0, 700.0]),
        ("twist_deg", [4.0, 2.0, 0.0]),
    ];
    let list = |v: &[f64]| v.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(", ");
    let mut lines = vec![];
    match rigid {
        None => {
            lines.push(format!("span = [{}]", list(&[hub, 0.4, 0.8])));
            for (k, v) in tables {
                lines.push(format!("{k} = [{}]", list(&v)));
            }
        }
        Some(r) => {
            lines.push(format!("span = [{}]", list(&[0.0, hub, hub + 1e-7, 0.4, 0.8])));
            for (k, v) in tables {
                let f = if k == "twist_deg" { 1.0 } else { r };
                lines.push(format!("{k} = [{}]", list(&[v[0] * f, v[0] * f, v[0], v[1], v[2]])));
            }
        }
    }
    let start = text.find("span = [0.0, 0.4, 0.8]").unwrap();
    let end = start + text[start..].find("\n\n").unwrap();
    format!("{}{}{}", &text[..start], lines.join("\n"), &text[end..])
}

#[test]
fn a_hub_radius_clamp_is_a_rigid_inboard_segment() {
    // Clamped at r_h = 0.15 m against the same beam clamped at the axis
    // with a segment 0 … r_h of 1e8 times the rigidity (an independent
    // construction: nothing there is special to a hub radius). Their
    // difference is the stiff segment's compliance, r_h/(1e8 (e_a − r_h))
    // of the beam's, and the 1e-7 m transition's, ~1e-7/(e_a − r_h): 2e-7
    // in all (tolerance 1e-6).
    let hub = 0.15;
    let a = Rotor::from_toml(&bearingless_flexbeam(hub, None)).unwrap();
    let b = Rotor::from_toml(&bearingless_flexbeam(hub, Some(1e8))).unwrap();
    let fa = a.retention().find::<Flexbeam>().unwrap().1;
    assert_eq!((fa.hub_radius(), fa.beam_length()), (hub, 0.8 - hub));
    let mut worst = 0.0f64;
    for rpm in [0.0, 266.0, 400.0] {
        let op = Operating { rpm, collective_deg: 6.0, coning_deg: 0.0 };
        let ma = a.modes(&op, Method::Lagrange).unwrap();
        let mb = b.modes(&op, Method::Lagrange).unwrap();
        let n = ma.n_converged().min(mb.n_converged());
        assert!(n >= 4, "{}", ma.table());
        for k in 0..n {
            let (x, y) = (ma.eigenvalues[k], mb.eigenvalues[k]);
            worst = worst.max((x - y).norm() / y.norm());
            assert!((x - y).norm() <= 1e-6 * y.norm(), "{rpm} rpm, mode {k}: {x} vs {y}");
        }
    }
    eprintln!("hub clamp vs stiff inboard segment: worst relative difference {worst:.2e}");
    // Clamped further out, the beam is shorter and stiffer: the lag mode rises.
    let at = |hub: f64| {
        let r = Rotor::from_toml(&bearingless_flexbeam(hub, None)).unwrap();
        r.modes(&Operating::rpm(400.0), Method::Lagrange).unwrap().frequency()[0]
    };
    assert!(at(0.2) > at(0.0));
}

#[test]
fn a_flexbeam_with_mass_from_a_hub_radius_is_the_same_beam_moved_at_rest() {
    // Without rotation (no centrifugal tension of its own, the blade's
    // tension given) the beam's equations do not know where it sits along
    // the radius: clamped at r_h it is the same beam clamped at 0 with its
    // stations moved in by r_h, to rounding.
    let hub = 0.15;
    let mut a = Flexbeam::new(vec![hub, 0.4, 0.8], Profile::Stations(vec![1.6e5, 1.2e5, 1.0e5]), 4e3, 1e3);
    a.mass = Profile::Stations(vec![2.0, 1.5, 1.0]);
    a.i_zz = 0.002.into();
    a.i_yy = 0.0005.into();
    a.twist_deg = Profile::Stations(vec![4.0, 2.0, 0.0]);
    let mut b = a.clone();
    b.span = a.span.iter().map(|s| s - hub).collect();
    let load = rotormodes::retention::Load { t0: 2e4, omega: 0.0, collective: 0.1, ..Default::default() };
    let (ka, kb) = (a.condensed_with(&load, 1).unwrap(), b.condensed_with(&load, 1).unwrap());
    let e = err5(&ka, &kb);
    assert!(e < 1e-10, "{e:e}");
    // With a rotor speed the beam's own tension depends on the radius: not the same.
    let spun = rotormodes::retention::Load { omega: 40.0, ..load };
    let e = err5(&a.condensed_with(&spun, 1).unwrap(), &b.condensed_with(&spun, 1).unwrap());
    assert!(e > 1e-6, "{e:e}");
}

#[test]
fn a_uniform_beam_from_a_hub_radius_has_the_cantilevers_end_stiffness() {
    // Untwisted, massless, no tension: EI·[[12/ℓ³, 6/ℓ²], [6/ℓ², 4/ℓ]] and
    // GJ/ℓ with ℓ = e_a − r_h (Przemieniecki, *Theory of Matrix Structural
    // Analysis*, 1968, §5.2).
    let (hub, e, ei, gj) = (0.25, 0.8, 3.0e4, 900.0);
    let l = e - hub;
    let mut b = Flexbeam::new(vec![hub, 0.5, e], ei, 2.0 * ei, gj);
    b.ea = 1e8;
    let mut r = Retention::free();
    r.add(None, PartKind::Flexbeam(b.clone())).unwrap();
    let k = b.stiffness(0.0, 0.0);
    let want = [12.0 * ei / l.powi(3), 6.0 * ei / (l * l), 4.0 * ei / l];
    let got = [k[0][0], k[0][1].abs(), k[1][1]];
    for i in 0..3 {
        assert!(rel(got[i], want[i]) < 1e-9, "{got:?} vs {want:?}");
    }
    assert!(rel(k[4][4], gj / l) < 1e-12);
    // Its axial rate EA/ℓ, by which parallel paths share the tension.
    let ka = rotormodes::retention::Element::axial_stiffness(&b).unwrap();
    assert!(rel(ka, 1e8 / l) < 1e-15);
}
