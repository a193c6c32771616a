//! Property tests over random valid blades and retentions:
//! physics that must hold whatever the inputs.
//!
//! Each invariant runs over `ROTORMODES_PROPTEST_CASES` random rotors
//! (default 500, the CI size; a long run sets e.g. 10000) drawn from
//! `ROTORMODES_PROPTEST_SEED` (fixed unless set; `random` for a fresh
//! search) and prints the count it checked and the seed. The
//! retentions are springs, hinged (articulated) and flexstrap roots, each
//! with a pitch link; operating points are coned and pitched where the
//! invariant allows it.

use std::io::Write;

use proptest::prelude::*;
use proptest::test_runner::{RngSeed, TestCaseError, TestRunner};
use rotormodes::eigen::quadratic;
use rotormodes::retention::{Flexstrap, Hinge, HingeKind, LagDamper, PitchLink, RootSprings};
use rotormodes::{Blade, Method, ModeCounts, Operating, PartKind, Retention, Rotor};

/// Cases per invariant: `ROTORMODES_PROPTEST_CASES`, else 500.
pub(crate) fn cases() -> u32 {
    std::env::var("ROTORMODES_PROPTEST_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(500)
}

/// The random draws' seed: `ROTORMODES_PROPTEST_SEED` (a number, or
/// `random` for a fresh one), else a fixed seed, so that CI's run is
/// reproducible and a failure can be rerun from the seed printed with it.
fn seed() -> u64 {
    const CI_SEED: u64 = 0x726f_746f_726d;
    match std::env::var("ROTORMODES_PROPTEST_SEED").as_deref() {
        Err(_) => CI_SEED,
        Ok("random") => std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).unwrap().as_nanos() as u64,
        Ok(v) => v.parse().unwrap_or_else(|_| panic!("ROTORMODES_PROPTEST_SEED={v:?}: a u64 or `random`")),
    }
}

/// A runner of `cases()` random cases from `seed()`; the seed goes to the
/// test's captured output, which the harness shows when the test fails.
pub(crate) fn runner() -> (TestRunner, u32, u64) {
    let (n, seed) = (cases(), seed());
    let config = ProptestConfig {
        cases: n,
        max_global_rejects: 20 * n,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..ProptestConfig::default()
    };
    eprintln!("random cases from ROTORMODES_PROPTEST_SEED={seed}");
    (TestRunner::new(config), n, seed)
}

/// Runs `test` over `cases()` values of `strategy`, then prints how many
/// passed (to stderr directly, so it shows through the test harness's
/// output capture) and the seed.
fn check<S: Strategy>(name: &str, strategy: S, test: impl Fn(S::Value) -> Result<(), TestCaseError>) {
    let (mut runner, n, seed) = runner();
    let start = std::time::Instant::now();
    if let Err(e) = runner.run(&strategy, test) {
        panic!("{name} (ROTORMODES_PROPTEST_SEED={seed}): {e}");
    }
    let _ = writeln!(
        std::io::stderr(),
        "property {name}: {n} random cases passed in {:.1} s (seed {seed})",
        start.elapsed().as_secs_f64()
    );
}

fn blade_strategy() -> impl Strategy<Value = Blade> {
    (2.0..10.0f64, 0.0..0.3f64, 5.0..30.0f64, 1e4..1e7f64, 1.0..30.0f64, 1e3..1e5f64, 2usize..4, 2usize..4, 1usize..3)
        .prop_map(|(r, ef, m, ei, ratio, gj, nl, nf, nt)| {
            Blade::uniform(r, ef * r, m, 0.01, 0.2, ei, ei * ratio, gj, vec![], ModeCounts::new(nl, nf, nt)).unwrap()
        })
}

fn pitch_link(kc: f64, et: f64, d3: f64, hinge: f64) -> PartKind {
    PartKind::PitchLink(PitchLink { k_c: kc, e_theta: et, delta3_deg: d3, hinge })
}

/// Root springs on every root DOF and a pitch link: no constraint rows.
fn springs_strategy() -> impl Strategy<Value = Retention> {
    (1e5..1e8f64, 1e5..1e8f64, 1e3..1e6f64, 1e3..1e6f64, 1e3..1e6f64, 0.05..0.3f64, -40.0..40.0f64, 1e4..1e7f64)
        .prop_map(|(ky, kz, kxi, kb, kt, et, d3, kc)| {
            let mut r = Retention::free();
            r.add(None, PartKind::RootSprings(RootSprings { k_y: ky, k_z: kz, k_xi: kxi, k_beta: kb, k_theta: kt }))
                .unwrap();
            r.add(None, pitch_link(kc, et, d3, 0.0)).unwrap();
            r
        })
}

/// An articulated root: a flap-and-lag hinge inboard of the attachment
/// (constraint rows), weak angular springs, the pitch link at the hinge.
fn hinged_strategy() -> impl Strategy<Value = Retention> {
    (0.0..0.4f64, 1e2..1e5f64, 1e2..1e5f64, 0.05..0.3f64, -40.0..40.0f64, 1e4..1e7f64).prop_map(
        |(xh, kxi, kb, et, d3, kc)| {
            let mut r = Retention::free();
            r.add(None, PartKind::Hinge(Hinge { at: -xh, kind: HingeKind::Both })).unwrap();
            r.add(None, PartKind::RootSprings(RootSprings { k_y: 0.0, k_z: 0.0, k_xi: kxi, k_beta: kb, k_theta: 0.0 }))
                .unwrap();
            r.add(None, pitch_link(kc, et, d3, -xh)).unwrap();
            r
        },
    )
}

/// A bearingless root: a flexstrap from the hub to the attachment (it
/// stiffens with speed), a pitch link.
fn flexstrap_strategy() -> impl Strategy<Value = Retention> {
    (0.1..0.6f64, 1e3..1e6f64, 1e3..1e6f64, 1e2..1e5f64, 0.05..0.3f64, -40.0..40.0f64, 1e4..1e7f64).prop_map(
        |(lf, el, ef, gj, et, d3, kc)| {
            let mut r = Retention::free();
            r.add(
                None,
                PartKind::Flexstrap(Flexstrap {
                    length_f: lf,
                    ei_lag_f: el,
                    ei_flap_f: ef,
                    gj_f: gj,
                    ea: f64::INFINITY,
                }),
            )
            .unwrap();
            r.add(None, pitch_link(kc, et, d3, 0.0)).unwrap();
            r
        },
    )
}

/// Any of the three root types.
fn retention_strategy() -> impl Strategy<Value = Retention> {
    prop_oneof![springs_strategy(), hinged_strategy(), flexstrap_strategy()]
}

/// Root types without constraint rows (pseudo-forcing takes no infinite
/// stiffness).
fn finite_retention_strategy() -> impl Strategy<Value = Retention> {
    prop_oneof![springs_strategy(), flexstrap_strategy()]
}

#[test]
fn eigenvalues_come_in_conjugate_pairs() {
    let s = (blade_strategy(), retention_strategy(), 0.0..400.0f64, -10.0..10.0f64, 0.0..8.0f64, 0.0..1e4f64);
    check("conjugate pairs", s, |(blade, mut ret, rpm, pitch, cone, c)| {
        ret.add(None, PartKind::LagDamper(LagDamper { c_xi: c, eps_xi: 0.1, k: 0.0, loss_factor: 0.0 })).unwrap();
        let rotor = Rotor::new(blade, ret);
        let (_, sys) =
            rotor.system(&Operating { rpm, collective_deg: pitch, coning_deg: cone }, Method::Lagrange).unwrap();
        let (a, b, cc) = sys.reduced();
        let lam = quadratic(&a, &b, &cc, false).unwrap().lambda;
        let scale = lam.iter().map(|l| l.norm()).fold(0.0, f64::max);
        for l in &lam {
            // its conjugate is in the spectrum too
            let best = lam.iter().map(|m| (m - l.conj()).norm()).fold(f64::INFINITY, f64::min);
            prop_assert!(best <= 1e-9 * scale, "{l} has no conjugate (closest {best:e})");
        }
        Ok(())
    });
}

#[test]
fn undamped_non_gyroscopic_systems_have_zero_damping() {
    let s = (blade_strategy(), retention_strategy(), 0.0..400.0f64, -20.0..20.0f64);
    check("zero damping when conservative", s, |(blade, ret, rpm, pitch)| {
        let m = Rotor::new(blade, ret)
            .modes(&Operating { rpm, collective_deg: pitch, coning_deg: 0.0 }, Method::Lagrange)
            .unwrap();
        prop_assert!(m.damping_ratio().iter().all(|z| z.abs() < 1e-12));
        Ok(())
    });
}

/// Rayleigh's monotonicity: K' ≥ K gives ω'₁ ≥ ω₁ (conservative,
/// non-gyroscopic; below divergence so all roots are oscillatory). The
/// stiffening multiplies the pitch link's `k_c` by `extra`.
fn stiffening_holds(blade: Blade, ret: Retention, rpm: f64, pitch: f64, extra: f64) -> Result<(), TestCaseError> {
    let rotor = Rotor::new(blade, ret);
    let op = Operating { rpm, collective_deg: pitch, coning_deg: 0.0 };
    let base = rotor.modes(&op, Method::Lagrange).unwrap();
    prop_assume!(base.real_roots.is_empty() && base.n_zero_roots == 0);
    let k = rotor.retention().param("k_c").unwrap();
    let stiffer = rotor.with_retention(rotor.retention().with_params(&[("k_c", k * extra)]).unwrap());
    let m = stiffer.modes(&op, Method::Lagrange).unwrap();
    // In λ = ω², a backward-stable symmetric eigen-solve moves each
    // eigenvalue by at most about n·ε·λ_max (Weyl's inequality; Golub &
    // Van Loan, Matrix Computations, 4th ed., §8.1.2), so equal lowest
    // roots (a root the added stiffness does not touch) may differ by that
    // much and no more.
    let (f0, f1) = (base.frequency()[0], m.frequency()[0]);
    let f_max = m.frequency().iter().chain(base.frequency().iter()).fold(0.0, |a: f64, &b| a.max(b));
    let tol = 100.0 * m.frequency().len() as f64 * f64::EPSILON * f_max * f_max;
    prop_assert!(f1 * f1 >= f0 * f0 - tol, "lowest root fell from {f0} to {f1} (allowed {tol:e} in ω²)");
    Ok(())
}

#[test]
fn stiffening_never_lowers_the_lowest_frequency() {
    let s = (blade_strategy(), retention_strategy(), 0.0..300.0f64, -10.0..10.0f64, 1.0..100.0f64);
    check("stiffening monotonicity", s, |(blade, ret, rpm, pitch, extra)| {
        stiffening_holds(blade, ret, rpm, pitch, extra)
    });
}

/// A case random search found: an articulated root on 100 N·m/rad springs
/// at rest, a pitch link of 7.8e6 N/m stiffened 75 times. The lowest root
/// (rigid flap, which the link with δ3 = 0 does not touch) moves by
/// 6e-12 relative in the eigen-solve's rounding, more than a fixed 1e-12
/// and far inside the Weyl bound.
#[test]
fn stiffening_holds_on_a_stiff_link_over_a_soft_hinge() {
    let blade = Blade::uniform(
        2.0,
        0.2277576980993097,
        16.01803144357107,
        0.01,
        0.2,
        1e4,
        1e4,
        1e3,
        vec![],
        ModeCounts::new(2, 2, 1),
    )
    .unwrap();
    let xh = 0.32115218426388636;
    let mut ret = Retention::free();
    ret.add(None, PartKind::Hinge(Hinge { at: -xh, kind: HingeKind::Both })).unwrap();
    ret.add(None, PartKind::RootSprings(RootSprings { k_y: 0.0, k_z: 0.0, k_xi: 100.0, k_beta: 100.0, k_theta: 0.0 }))
        .unwrap();
    ret.add(None, pitch_link(7796560.036710296, 0.13825329319032068, 0.0, -xh)).unwrap();
    stiffening_holds(blade, ret, 0.0, 0.0, 74.76045808290415).unwrap();
}

#[test]
fn damping_never_destabilizes_a_positive_definite_system() {
    let s = (blade_strategy(), retention_strategy(), 0.0..300.0f64, -10.0..10.0f64, 0.0..8.0f64, 1.0..1e5f64);
    check("damping never destabilizing", s, |(blade, mut ret, rpm, pitch, cone, c)| {
        // Energy argument: with K positive definite, dissipation (and any
        // gyroscopic coupling) leaves every root in the closed left half-plane.
        ret.add(None, PartKind::LagDamper(LagDamper { c_xi: c, eps_xi: 0.1, k: 0.0, loss_factor: 0.0 })).unwrap();
        let rotor = Rotor::new(blade, ret);
        let op = Operating { rpm, collective_deg: pitch, coning_deg: cone };
        let d = rotormodes::analysis::divergence(&rotor, pitch.to_radians(), cone.to_radians()).unwrap();
        prop_assume!(d.rpm.is_none_or(|x| x > rpm * 1.05));
        let m = rotor.modes(&op, Method::Lagrange).unwrap();
        let scale = m.frequency().iter().copied().fold(1.0, f64::max);
        prop_assert!(m.eigenvalues.iter().all(|l| l.re <= 1e-9 * scale));
        prop_assert!(m.real_roots.iter().all(|&r| r <= 1e-9 * scale));
        Ok(())
    });
}

#[test]
fn results_are_deterministic_and_thread_independent() {
    check("thread determinism", (blade_strategy(), retention_strategy()), |(blade, ret)| {
        let rotor = Rotor::new(blade, ret);
        let designs = rotormodes::batch::Designs {
            names: vec!["rpm".into()],
            values: (0..6).map(|i| vec![50.0 * i as f64]).collect(),
        };
        let run = |t| {
            rotormodes::batch::with_threads(Some(t), || {
                rotormodes::batch::solve(&rotor, &Operating::default(), &designs, 4, false, Method::Lagrange).unwrap()
            })
            .unwrap()
        };
        let (a, b, c) = (run(1), run(2), run(1));
        prop_assert_eq!(&a.frequency, &b.frequency);
        prop_assert_eq!(&a.frequency, &c.frequency);
        Ok(())
    });
}

#[test]
fn pseudo_forcing_converges_to_lagrange_as_the_link_stiffens() {
    // docs/theory.md §4: a pitch link of stiffness k solved by pseudo-forcing
    // tends to the rigid link (k = ∞, a Lagrange constraint) like 1/k; ten
    // times the stiffness, about a tenth of the difference.
    let s = (blade_strategy(), finite_retention_strategy(), 0.0..300.0f64, -10.0..10.0f64);
    check("Lagrange vs pseudo-forcing limit", s, |(blade, ret, rpm, pitch)| {
        let rotor = Rotor::new(blade, ret);
        let op = Operating { rpm, collective_deg: pitch, coning_deg: 0.0 };
        let at = |k: f64, method| {
            let r = rotor.with_retention(rotor.retention().with_params(&[("k_c", k)]).unwrap());
            r.modes(&op, method)
        };
        let rigid = at(f64::INFINITY, Method::Lagrange).unwrap();
        prop_assume!(rigid.real_roots.is_empty() && rigid.n_zero_roots == 0);
        // A link past its rigid limit (docs/theory.md §3, "Rigid limits") is
        // its constraint, which pseudo-forcing does not represent: those
        // draws are tests/suite/rigid_limits.rs's (the limit equals k = ∞ there).
        let (soft, stiff) = match (at(1e9, Method::Pseudo), at(1e10, Method::Pseudo)) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(rotormodes::Error::Unsupported(_)), _) | (_, Err(rotormodes::Error::Unsupported(_))) => {
                return Err(TestCaseError::reject("link past its rigid limit"));
            }
            (Err(e), _) | (_, Err(e)) => panic!("{e}"),
        };
        prop_assume!(soft.real_roots.is_empty() && stiff.real_roots.is_empty());
        prop_assert!(link_converges(&rigid.frequency(), &soft.frequency(), &stiff.frequency()));
        Ok(())
    });
}

/// Whether the lowest roots at k = 1e9 (`soft`) and 1e10 (`stiff`) close
/// on the rigid link's (`rigid`) like 1/k. Stiffening raises every sorted
/// root towards its constrained value (Rayleigh's interlacing), but a root
/// that moves with k may cross one that does not, so the sorted roots are
/// compared as a group: the lowest three and any within 5 % above them
/// (a cluster is not cut), the summed distance falling tenfold.
fn link_converges(rigid: &[f64], soft: &[f64], stiff: &[f64]) -> bool {
    let mut m = 3.min(rigid.len());
    while m < rigid.len() && rigid[m] < 1.05 * rigid[m - 1] {
        m += 1;
    }
    let gap = |f: &[f64]| -> f64 { (0..m).map(|i| (f[i] - rigid[i]).abs()).sum() };
    let (e1, e2) = (gap(soft), gap(stiff));
    let scale: f64 = rigid[..m].iter().sum();
    let ok = e2 <= 0.2 * e1 + 1e-9 * scale;
    if !ok {
        eprintln!("lowest {m} roots: summed |Δ| {e1:e} at k = 1e9, {e2:e} at 1e10 (rigid {:?})", &rigid[..m]);
    }
    ok
}

/// The case that showed why the roots are compared as a group: a root
/// that moves with the link (16.035 rad/s at k = 1e9, 16.1186 at 1e10,
/// 16.1281 rigid) crosses one that does not (16.1196), so root by root
/// the second shows no convergence at all, while the pair closes tenfold.
#[test]
fn pseudo_forcing_converges_across_a_crossing() {
    let blade = Blade::uniform(
        8.72958200958595,
        2.0978707476280793,
        25.861268478946503,
        0.01,
        0.2,
        3758330.6765128,
        56565799.62746134,
        1e3,
        vec![],
        ModeCounts::new(2, 2, 1),
    )
    .unwrap();
    let mut ret = Retention::free();
    let springs = RootSprings {
        k_y: 33544042.850502934,
        k_z: 97301440.41290644,
        k_xi: 604665.7524299133,
        k_beta: 127279.58638787719,
        k_theta: 942336.3239859735,
    };
    ret.add(None, PartKind::RootSprings(springs)).unwrap();
    ret.add(None, pitch_link(f64::INFINITY, 0.16039929468936284, -39.65246313924373, 0.0)).unwrap();
    let rotor = Rotor::new(blade, ret);
    let op = Operating { rpm: 67.5224937609546, collective_deg: 0.0, coning_deg: 0.0 };
    let at = |k: f64, method| {
        let r = rotor.with_retention(rotor.retention().with_params(&[("k_c", k)]).unwrap());
        r.modes(&op, method).unwrap().frequency()
    };
    let (rigid, soft, stiff) = (at(f64::INFINITY, Method::Lagrange), at(1e9, Method::Pseudo), at(1e10, Method::Pseudo));
    // root by root, the second lowest root does not converge here
    assert!((stiff[1] - rigid[1]).abs() > 0.5 * (soft[1] - rigid[1]).abs());
    assert!(link_converges(&rigid, &soft, &stiff));
}

#[test]
fn damping_can_destabilize_a_gyroscopically_stabilized_system() {
    // Kelvin-Tait-Chetaev: M q̈ + (G + D) q̇ + K q = 0 with K negative
    // definite is stable for strong enough gyroscopic G and D = 0, and any
    // small damping destabilizes it (Meirovitch, Methods of Analytical
    // Dynamics, §7). 2 DOF: K = −I, G = [[0, g], [−g, 0]], g = 3.
    use faer::Mat;
    let m = Mat::<f64>::identity(2, 2);
    let k = Mat::<f64>::from_fn(2, 2, |i, j| if i == j { -1.0 } else { 0.0 });
    let g = Mat::<f64>::from_fn(2, 2, |i, j| match (i, j) {
        (0, 1) => 3.0,
        (1, 0) => -3.0,
        _ => 0.0,
    });
    let undamped = quadratic(&m, &g, &k, false).unwrap().lambda;
    assert!(undamped.iter().all(|l| l.re.abs() < 1e-12), "{undamped:?}");
    let d = Mat::<f64>::from_fn(2, 2, |i, j| g[(i, j)] + if i == j { 0.05 } else { 0.0 });
    let damped = quadratic(&m, &d, &k, false).unwrap().lambda;
    assert!(damped.iter().any(|l| l.re > 1e-4), "{damped:?}");
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

    /// The input parser on mutated example files (the fuzz target's seeds, on
    /// the Rust side where atheris sees no coverage): it returns a rotor or an
    /// error, never panics, and a rotor it returns solves or errs cleanly.
    #[test]
    fn mutated_input_files_never_panic(
        which in 0usize..4,
        edits in proptest::collection::vec((0.0..1.0f64, 0u8..4, proptest::char::range(' ', '~')), 1..6),
    ) {
        let files = [
            include_str!("../../python/rotormodes/examples/case_I.toml"),
            include_str!("../../python/rotormodes/examples/case_II.toml"),
            include_str!("../../python/rotormodes/examples/case_III.toml"),
            include_str!("../../python/rotormodes/examples/case_I-special.toml"),
        ];
        let mut text: Vec<char> = files[which].chars().collect();
        for (at, op, ch) in edits {
            let i = ((at * text.len() as f64) as usize).min(text.len().saturating_sub(1));
            match op {
                0 => text[i] = ch,
                1 => text.insert(i, ch),
                2 => { text.remove(i); }
                _ => { let digits: Vec<char> = "-1e309".chars().collect(); for (k, d) in digits.into_iter().enumerate() { text.insert(i + k, d); } }
            }
        }
        let text: String = text.into_iter().collect();
        if let Ok(rotor) = Rotor::from_toml(&text) {
            let op = rotor.default_operating();
            let _ = rotor.modes(&op, Method::Lagrange);
            let _ = rotormodes::analysis::divergence(&rotor, 0.0, 0.0);
        }
    }
}
