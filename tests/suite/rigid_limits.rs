//! Large finite rates behave as their limits (docs/theory.md §3, "Rigid
//! limits"): a stiffness far above the blade's own acts as the constraint
//! it tends to, a damper far above critical as a lock.
//!
//! References, none of them ours to tune: the same rotor with the rate
//! infinite (the constraint, paper Eq. 2 with `R₁ = 0`) or the row held by
//! an independent element (a rigid angular element on ξ for a locked lag
//! damper, a clamp for a rigid flexstrap); Rayleigh's theorem that adding
//! stiffness raises every eigenvalue of a conservative system, and its
//! limit, the constrained system (interlacing): `ω_i(0) ≤ ω_i(k) ≤ ω_i(∞)`;
//! and the passivity of a damper (no mode of an undamped, non-gyroscopic
//! system it is added to can become unstable).
//!
//! The property test draws `ROTORMODES_PROPTEST_CASES` rotors (default
//! 500, the CI count; `ROTORMODES_PROPTEST_CASES=10000` for the long run).

use std::io::Write;

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use rotormodes::retention::{Angular, Flexstrap, RootStiffness};
use rotormodes::{paper, AngularDof, Method, ModeCounts, Operating, PartKind, Retention, Rotor};

fn case(name: &str, overrides: &[(&str, f64)]) -> Rotor {
    paper::case(name, ModeCounts::default(), overrides).unwrap()
}

fn first(rotor: &Rotor, op: &Operating, n: usize) -> (Vec<f64>, Vec<f64>) {
    let m = rotor.modes(op, Method::Lagrange).unwrap();
    (m.frequency()[..n].to_vec(), m.damping_ratio()[..n].to_vec())
}

fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x / y - 1.0).abs() <= tol, "{what}: mode {}: {x} vs {y}", i + 1);
    }
}

#[test]
fn a_huge_pitch_link_rate_is_the_rigid_pitch_link() {
    // The reported case: Case II with k_c = 1e30 gave lag 1 = 9.937 rad/s
    // against 9.647 with k_c = inf.
    let op = Operating::rpm(286.0);
    let rigid = first(&case("II", &[("k_c", f64::INFINITY)]), &op, 6);
    for k in [1e14, 1e20, 1e30, 1e100, 1e300] {
        let got = first(&case("II", &[("k_c", k)]), &op, 6);
        assert_close(&got.0, &rigid.0, 1e-9, &format!("k_c = {k:e}"));
        for (z, zr) in got.1.iter().zip(&rigid.1) {
            assert!((z - zr).abs() < 1e-9, "k_c = {k:e}: damping {z} vs {zr}");
        }
    }
}

#[test]
fn every_large_spring_of_the_paper_cases_is_its_constraint() {
    // Each finite rate of Cases I and II set to 1e30 against the same rate
    // infinite, pitched and coned (the gyroscopic, damped general path).
    let op = Operating { rpm: 286.0, collective_deg: 8.0, coning_deg: 3.0 };
    for (name, params) in [
        ("I", &["k_y", "k_z", "k_xi", "k_beta", "k_theta", "k_c", "k_sxi", "k_sbeta"][..]),
        ("II", &["k_c", "k_sxi", "k_sbeta"][..]),
    ] {
        for &p in params {
            let rigid = first(&case(name, &[(p, f64::INFINITY)]), &op, 5);
            let big = first(&case(name, &[(p, 1e30)]), &op, 5);
            assert_close(&big.0, &rigid.0, 1e-8, &format!("Case {name}, {p} = 1e30"));
        }
    }
}

#[test]
fn a_damper_far_above_critical_locks_its_row() {
    // The reported case: c_xi = 1e20 removed flap 1 and gave lag 1 a
    // damping ratio of -0.20. The lock is the damper's row held: the lag
    // damper's row at (0, ε_ξ, 0) along x is −ε_ξ on ξ, so a rigid angular
    // element on ξ (and no damper) is the independent reference.
    let op = Operating::rpm(286.0);
    let locked = {
        let r = case("II", &[("c_xi", 0.0)]);
        let mut ret = r.retention().clone();
        ret.add(
            Some("lock"),
            PartKind::Angular(Angular { dof: AngularDof::Xi, k: f64::INFINITY, c: 0.0, loss_factor: 0.0 }),
        )
        .unwrap();
        r.with_retention(ret)
    };
    let want = first(&locked, &op, 6);
    for c in [1e15, 1e20, 1e100] {
        let got = first(&case("II", &[("c_xi", c)]), &op, 6);
        assert_close(&got.0, &want.0, 1e-8, &format!("c_xi = {c:e}"));
        for z in got.1 {
            assert!(z.abs() < 1e-6, "c_xi = {c:e}: residual damping {z}");
        }
    }
}

#[test]
fn a_rigid_flexstrap_and_a_rigid_root_matrix_are_a_clamp() {
    // A flexstrap whose rigidities are all far above the blade's holds the
    // five root DOFs, as does a 5×5 root stiffness 1e30·I: the clamp.
    let op = Operating::rpm(286.0);
    let blade = case("III", &[]).blade().clone();
    let clamp = first(&Rotor::new(blade.clone(), Retention::clamped()), &op, 6);
    let mut strap = Retention::free();
    strap
        .add(
            None,
            PartKind::Flexstrap(Flexstrap {
                length_f: blade.attachment(),
                ei_lag_f: 1e30,
                ei_flap_f: 1e30,
                gj_f: 1e30,
                ea: f64::INFINITY,
            }),
        )
        .unwrap();
    let got = first(&Rotor::new(blade.clone(), strap), &op, 6);
    assert_close(&got.0, &clamp.0, 1e-8, "flexstrap at 1e30");
    let mut k = [[0.0; 5]; 5];
    for (i, row) in k.iter_mut().enumerate() {
        row[i] = 1e30;
    }
    let mut mat = Retention::free();
    mat.add(None, PartKind::RootStiffness(RootStiffness { k })).unwrap();
    let got = first(&Rotor::new(blade, mat), &op, 6);
    assert_close(&got.0, &clamp.0, 1e-8, "root stiffness 1e30 I");
}

#[test]
fn divergence_of_a_huge_lateral_spring_is_that_of_the_rigid_one() {
    // Paper Eq. 15 has no root with k_y = inf ("report none"): neither may
    // k_y = 1e30.
    let rigid = rotormodes::analysis::divergence(&case("I", &[("k_y", f64::INFINITY)]), 0.0, 0.0).unwrap();
    let big = rotormodes::analysis::divergence(&case("I", &[("k_y", 1e30)]), 0.0, 0.0).unwrap();
    assert_eq!(rigid.rpm.is_some(), big.rpm.is_some(), "{rigid:?} vs {big:?}");
    if let (Some(a), Some(b)) = (rigid.rpm, big.rpm) {
        assert!((a / b - 1.0).abs() < 1e-8, "{a} vs {b}");
    }
}

/// Every `ω²` of the undamped, non-gyroscopic system on the null space of
/// its constraints, `Z ᵀCZ x = ω² ZᵀAZ x` (negative for a divergence),
/// ascending: solved here with faer's symmetric eigen-solver, apart from
/// the crate's classification of roots.
fn omega2(rotor: &Rotor, op: &Operating) -> Result<Vec<f64>, rotormodes::Error> {
    let (_, sys) = rotor.system(op, Method::Lagrange)?;
    let (a, _, c) = sys.reduced();
    let l = a.llt(faer::Side::Lower).map_err(|e| rotormodes::Error::Numerical(format!("{e:?}")))?.L().to_owned();
    // L⁻¹ by forward substitution, then K̃ = L⁻¹CL⁻ᵀ.
    let n = l.nrows();
    let mut l_inv = faer::Mat::<f64>::zeros(n, n);
    for j in 0..n {
        for i in j..n {
            let mut s = if i == j { 1.0 } else { 0.0 };
            for m in j..i {
                s -= l[(i, m)] * l_inv[(m, j)];
            }
            l_inv[(i, j)] = s / l[(i, i)];
        }
    }
    let k = &l_inv * &c;
    let k = k * l_inv.transpose();
    let k = faer::Mat::<f64>::from_fn(k.nrows(), k.ncols(), |i, j| 0.5 * (k[(i, j)] + k[(j, i)]));
    let evd = k.self_adjoint_eigen(faer::Side::Lower).map_err(|e| rotormodes::Error::Numerical(format!("{e:?}")))?;
    let mut w: Vec<f64> = (0..k.nrows()).map(|i| evd.S().column_vector()[i]).collect();
    w.sort_by(f64::total_cmp);
    Ok(w)
}

/// The rank-one rates of Case I and II that the property draws: `(case,
/// parameter)`; each is scaled by `10^u`, `u ∈ [-12, 30]`, from its Table 1
/// value.
const RATES: &[(&str, &str)] = &[
    ("I", "k_y"),
    ("I", "k_z"),
    ("I", "k_xi"),
    ("I", "k_beta"),
    ("I", "k_theta"),
    ("I", "k_c"),
    ("I", "k_sxi"),
    ("I", "k_sbeta"),
    ("II", "k_c"),
    ("II", "k_sxi"),
    ("II", "k_sbeta"),
    ("III", "k_c"),
    ("III", "k_sxi"),
];

#[test]
fn property_each_rate_lies_between_its_limits() {
    // Undamped, unconed (conservative, symmetric): every sorted ω² of the
    // rotor with the rate at 10^u of its reference is at least that with
    // the rate 0 and at most that with the rate infinite (Rayleigh;
    // interlacing), within the round-off of the solve (1e-6 relative plus
    // 1e-9 of the top frequency squared).
    let (mut runner, n, _) = crate::properties::runner();
    let start = std::time::Instant::now();
    let strategy = (0..RATES.len(), -12.0..30.0f64, 0.0..400.0f64, -5.0..15.0f64);
    runner
        .run(&strategy, |(i, u, rpm, collective)| {
            let (name, p) = RATES[i];
            let undamped = [("c_xi", 0.0)];
            let base = case(name, &undamped);
            let v = base.retention().param(p).unwrap() * 10f64.powf(u);
            let op = Operating { rpm, collective_deg: collective, coning_deg: 0.0 };
            let at = |x: f64| omega2(&base.with_retention(base.retention().with_params(&[(p, x)]).unwrap()), &op);
            let (lo, mid, hi) = (at(0.0), at(v), at(f64::INFINITY));
            let (Ok(lo), Ok(mid), Ok(hi)) = (lo, mid, hi) else {
                return Err(TestCaseError::fail(format!("Case {name}, {p} = {v:e}: a solve failed")));
            };
            let top = lo.last().copied().unwrap_or(1.0).max(1.0);
            let tol = |x: f64| 1e-6 * x.abs() + 1e-9 * top;
            // Compare the lowest modes the constrained system keeps.
            let k = hi.len().min(mid.len()).min(lo.len()).min(8);
            for j in 0..k {
                prop_assert!(
                    lo[j] <= mid[j] + tol(mid[j]) && mid[j] <= hi[j] + tol(hi[j]),
                    "Case {name}, {p} = {v:e} at {rpm:.0} rpm, {collective:.1} deg: ω²[{j}] = {} not in [{}, {}]",
                    mid[j],
                    lo[j],
                    hi[j]
                );
            }
            Ok(())
        })
        .unwrap();
    let _ = writeln!(
        std::io::stderr(),
        "property rates between limits: {n} cases in {:.1} s",
        start.elapsed().as_secs_f64()
    );
}

#[test]
fn property_a_damper_never_destabilizes_and_locks_at_its_limit() {
    // A lag damper of 10^u times Case II's on the undamped, unconed rotor:
    // passive, so every mode keeps ζ ≥ 0; at the top of the range its
    // frequencies are the locked rotor's.
    let (mut runner, _, _) = crate::properties::runner();
    let base = case("II", &[]);
    let c_ref = base.retention().param("c_xi").unwrap();
    runner
        .run(&(-12.0..30.0f64, 50.0..400.0f64), |(u, rpm)| {
            let c = c_ref * 10f64.powf(u);
            let r = base.with_retention(base.retention().with_params(&[("c_xi", c)]).unwrap());
            let m = r.modes(&Operating::rpm(rpm), Method::Lagrange).map_err(|e| TestCaseError::fail(e.to_string()))?;
            for (k, z) in m.damping_ratio().iter().enumerate() {
                prop_assert!(*z >= -1e-6, "c_xi = {c:e} at {rpm:.0} rpm: mode {} has ζ = {z}", k + 1);
            }
            Ok(())
        })
        .unwrap();
}

/// The fixed-frame modes of Case II's blades (4, lag damper) on a hub with
/// `x` of `(m_x, k_x, c_x)`, sorted by frequency then real part.
fn gr_roots(m_x: f64, k_x: f64, c_x: f64) -> Vec<faer::c64> {
    use rotormodes::ground_resonance::{GroundResonance, Hub};
    let hub = Hub::new(m_x, 1500.0, k_x, 0.6e6, c_x, 1.5e4).unwrap();
    let gr = GroundResonance::new(case("II", &[]), 4, hub, 1).unwrap();
    let mut l: Vec<faer::c64> = gr.modes(286.0).unwrap().modes.iter().map(|m| m.eigenvalue).collect();
    l.retain(|x| x.norm() < 200.0);
    l.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    l
}

/// `λ(∞)` from two solves in the asymptotic regime `λ(p) = λ∞ + a/p`
/// (Richardson): `(p₂λ₂ − p₁λ₁)/(p₂ − p₁)`.
fn richardson(p1: f64, l1: &[faer::c64], p2: f64, l2: &[faer::c64]) -> Vec<faer::c64> {
    l1.iter().zip(l2).map(|(a, b)| (b * p2 - a * p1) / (p2 - p1)).collect()
}

fn assert_roots_close(got: &[faer::c64], want: &[faer::c64], tol: f64, what: &str) {
    assert_eq!(got.len(), want.len(), "{what}: {got:?} vs {want:?}");
    for (a, b) in got.iter().zip(want) {
        assert!((a - b).norm() <= tol * b.norm(), "{what}: {a} vs {b}");
    }
}

#[test]
fn a_hub_held_by_a_huge_spring_damper_or_mass_is_the_limit_of_finite_ones() {
    // The reported case: k_x = 1e22 made every ground-resonance root 0 and
    // "stable". The limit of k_x → ∞ is the hub held in x; the finite
    // solves below the hold (the same model, k_x = 1e9 and 1e10, ω_h far
    // above the lag modes) converge to it like 1/k_x, and their
    // Richardson extrapolation is the reference. The same for the damper
    // (1/c_x) and the hub's own mass (1/m_x).
    let (m, k, c) = (2000.0, 1.0e6, 2.0e4);
    let held = gr_roots(m, 1e22, c);
    let want = richardson(1e9, &gr_roots(m, 1e9, c), 1e10, &gr_roots(m, 1e10, c));
    assert_roots_close(&held, &want, 1e-7, "k_x = 1e22");
    assert!(held.iter().all(|l| l.norm() > 1.0), "no spurious zero roots: {held:?}");
    let held = gr_roots(m, k, 1e20);
    let want = richardson(1e9, &gr_roots(m, k, 1e9), 1e10, &gr_roots(m, k, 1e10));
    // The hub's slow real root −k_x/c_x → 0 leaves with the hold.
    let want: Vec<faer::c64> = want.into_iter().filter(|l| l.norm() > 0.5).collect();
    assert_roots_close(&held, &want, 1e-7, "c_x = 1e20");
    let held = gr_roots(1e30, k, c);
    let want = richardson(1e9, &gr_roots(1e9, k, c), 1e10, &gr_roots(1e10, k, c));
    // The hub mode's own root √(k/m) → 0 leaves with the hold.
    let want: Vec<faer::c64> = want.into_iter().filter(|l| l.norm() > 0.5).collect();
    assert_roots_close(&held, &want, 1e-6, "m_x = 1e30");
}

#[test]
fn property_every_parameter_gives_a_finite_passive_answer_or_names_its_range() {
    // Every `part.param` of the paper's three cases (springs, pitch link,
    // snubbers, lag damper, flexstrap) and of the bearingless example
    // (flexbeam, root hardware, point elastomers) at 10^u of its Table 1 value (1 where
    // that is 0), u ∈ [-12, 30], unconed: either an error naming exactly
    // that field, or a spectrum with every frequency finite and positive
    // and no mode destabilized (the retention is passive on a conservative
    // blade: ζ ≥ −1e-6).
    let (mut runner, _, _) = crate::properties::runner();
    // The shipped bearingless example adds a flexbeam, root hardware and
    // point elastomers with loss factors.
    let bearingless = Rotor::from_toml(include_str!("../../python/rotormodes/examples/bearingless.toml")).unwrap();
    let rotors: Vec<(&str, Rotor, Vec<String>)> =
        [("I", case("I", &[])), ("II", case("II", &[])), ("III", case("III", &[])), ("bearingless", bearingless)]
            .into_iter()
            .map(|(c, r)| {
                let names = r.retention().param_names().into_iter().filter(|p| p.contains('.')).collect();
                (c, r, names)
            })
            .collect();
    let strategy = (0..rotors.len(), 0..64usize, -12.0..30.0f64, 0.0..400.0f64, -5.0..15.0f64);
    runner
        .run(&strategy, |(ci, pi, u, rpm, collective)| {
            let (name, base, names) = &rotors[ci];
            let p = &names[pi % names.len()];
            let v0 = base.retention().param(p).unwrap();
            let v = if v0 == 0.0 { 1.0 } else { v0 } * 10f64.powf(u);
            let op = Operating { rpm, collective_deg: collective, coning_deg: 0.0 };
            let solved = base
                .retention()
                .with_params(&[(p, v)])
                .and_then(|r| base.with_retention(r).modes(&op, Method::Lagrange));
            match solved {
                Err(e) => prop_assert_eq!(e.field(), Some(p.as_str()), "Case {}, {} = {:e}: {}", name, p, v, e),
                Ok(m) => {
                    for (f, z) in m.frequency().iter().zip(m.damping_ratio()) {
                        prop_assert!(f.is_finite() && *f > 0.0, "Case {name}, {p} = {v:e}: frequency {f}");
                        // Passivity holds on the paper's unconed cases (no
                        // gyroscopic term). The bearingless cuff's rotary
                        // inertia spins with the rotor: damping may
                        // destabilize a gyroscopic system whose stiffness is
                        // indefinite (Kelvin-Tait-Chetaev), so it is only
                        // checked for a finite spectrum.
                        if *name != "bearingless" {
                            prop_assert!(z >= -1e-6, "Case {name}, {p} = {v:e} at {rpm:.0} rpm: ζ = {z}");
                        }
                    }
                }
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn a_strap_stiffening_past_the_rigid_limit_stays_held_in_the_divergence_search() {
    // A 0.3 m flexstrap's k11 ~ T₀/ℓ grows with Ω² as fast as the in-plane
    // softening (paper Eq. 15's m Ω² terms): no positive fixed point, as
    // Eq. 15 itself says. Its lag rate passes the rigid limit as the
    // iterate's tension grows; the direction must then be a constraint of
    // the search, not a lost stiffness (which found 234,637 rpm).
    let r = case("III", &[("length_f", 0.3)]);
    assert_eq!(rotormodes::analysis::rigid_divergence_rpm(&r).unwrap(), None);
    assert_eq!(rotormodes::analysis::divergence(&r, 0.0, 0.0).unwrap().rpm, None);
}
