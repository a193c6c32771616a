//! Criterion benchmarks. Each group times our code beside faer's
//! bare eigen-decomposition of the same state matrix, so the overhead of
//! assembly and bookkeeping shows as a ratio; `benches/ratios.py` prints the
//! ratios from criterion's estimates.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::evd::{self, ComputeEigenvectors};
use faer::{c64, Mat, Par};
use rotormodes::batch::{self, Designs};
use rotormodes::blade::Basis;
use rotormodes::eigen::{quadratic, state_form, symmetric_quadratic};
use rotormodes::{paper, Method, ModeCounts, Operating, Retention, Rotor};

fn op() -> Operating {
    Operating::rpm(286.0)
}

/// The state matrix of a rotor's reduced system at 286 rpm.
fn state(rotor: &Rotor) -> Mat<f64> {
    let (_, sys) = rotor.system(&op(), Method::Lagrange).unwrap();
    let (a, b, c) = sys.reduced();
    state_form(&a, &b, &c).unwrap().matrix
}

fn bare(m: &Mat<f64>) {
    black_box(m.eigen().unwrap());
}

fn bare_values(m: &Mat<f64>) {
    black_box(m.eigenvalues().unwrap());
}

fn assembly(c: &mut Criterion) {
    let mut g = c.benchmark_group("blade_matrices");
    for (label, modes) in [("N15", ModeCounts::new(4, 4, 2)), ("N60", ModeCounts::new(18, 18, 19))] {
        let blade = paper::blade(false, modes).unwrap();
        g.bench_function(label, |b| b.iter(|| black_box(blade.matrices(0.05, 0.02).unwrap())));
    }
    g.finish();
}

fn retention(c: &mut Criterion) {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    rotor.modes(&op(), Method::Lagrange).unwrap();
    let s = state(&rotor);
    let mut g = c.benchmark_group("retention_reassembly");
    g.bench_function("ours", |b| {
        b.iter(|| {
            let r = rotor.retention().with_params(&[("k_c", 1.2e6)]).unwrap();
            black_box(rotor.with_retention(r).system(&op(), Method::Lagrange).unwrap())
        })
    });
    g.bench_function("faer_bare_eigen", |b| b.iter(|| bare(&s)));
    g.finish();
}

fn eigen_solve(c: &mut Criterion) {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    let (_, sys) = rotor.system(&op(), Method::Lagrange).unwrap();
    let (a, bm, cm) = sys.reduced();
    let s = state_form(&a, &bm, &cm).unwrap().matrix;
    let mut g = c.benchmark_group("complex_eigen_N15");
    g.bench_function("ours_quadratic", |b| b.iter(|| black_box(quadratic(&a, &bm, &cm, true).unwrap())));
    g.bench_function("faer_bare_eigen", |b| b.iter(|| bare(&s)));
    g.finish();
    // The symmetric fast path against the bare state-form solve of the same system.
    let und = paper::case("I", ModeCounts::default(), &[("c_xi", 0.0)]).unwrap();
    let (_, sys) = und.system(&op(), Method::Lagrange).unwrap();
    let (a, bm, cm) = sys.reduced();
    let s = state_form(&a, &bm, &cm).unwrap().matrix;
    let mut g = c.benchmark_group("undamped_N15");
    g.bench_function("ours_symmetric", |b| b.iter(|| black_box(symmetric_quadratic(&a, &cm, true).unwrap())));
    g.bench_function("faer_bare_eigen", |b| b.iter(|| bare(&s)));
    g.finish();
}

fn rotor_solve(c: &mut Criterion) {
    let mut g = c.benchmark_group("rotor_solve_N15");
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    rotor.modes(&op(), Method::Lagrange).unwrap();
    let s = state(&rotor);
    g.bench_function("ours_modes_with_shapes", |b| b.iter(|| black_box(rotor.modes(&op(), Method::Lagrange).unwrap())));
    g.bench_function("ours_eigenvalues_only", |b| {
        b.iter(|| black_box(rotor.solve(&op(), Method::Lagrange, false).unwrap()))
    });
    g.bench_function("faer_bare_eigen", |b| b.iter(|| bare(&s)));
    g.bench_function("faer_bare_eigenvalues", |b| b.iter(|| bare_values(&s)));
    g.bench_function("hqr_eigenvalues", |b| b.iter(|| black_box(rotormodes::eigen::eigenvalues(&s).unwrap())));
    g.finish();
}

/// Paper Case III (flexstrap, lag damper) at 286 rpm with `modes`: its state
/// matrix, whose size is asserted to be `n`.
fn case_iii_state(modes: ModeCounts, n: usize) -> Mat<f64> {
    let s = state(&paper::case("III", modes, &[]).unwrap());
    assert_eq!(s.nrows(), n, "state size for {modes:?}");
    s
}

/// faer's low-level real eigen-decomposition, eigenvalues only, into
/// caller-owned outputs and a caller-owned (reused) workspace.
fn faer_values(m: &Mat<f64>, re: &mut faer::diag::Diag<f64>, im: &mut faer::diag::Diag<f64>, ws: &mut MemBuffer) {
    evd::evd_real(m.as_ref(), re.as_mut(), im.as_mut(), None, None, Par::Seq, MemStack::new(ws), Default::default())
        .unwrap();
}

fn faer_scratch(n: usize) -> MemBuffer {
    MemBuffer::new(evd::evd_scratch::<f64>(
        n,
        ComputeEigenvectors::No,
        ComputeEigenvectors::No,
        Par::Seq,
        Default::default(),
    ))
}

fn sorted(mut v: Vec<c64>) -> Vec<c64> {
    v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    v
}

/// The eigenvalues-only QR: the hand-written Hessenberg QR against faer's
/// `evd_real` (values only, reused workspace) on Case III state matrices of
/// size 20, 30 (the paper's basis) and 60, after checking that both give the
/// same sorted eigenvalues to 1e-10 of `|λ|` (or of `‖S‖₂` for roots near 0).
fn eigenvalues_only_qr(c: &mut Criterion) {
    let mut g = c.benchmark_group("eigenvalues_only_qr");
    for (n, modes) in [(20, ModeCounts::new(2, 2, 1)), (30, ModeCounts::new(4, 4, 2)), (60, ModeCounts::new(10, 10, 5))]
    {
        let s = case_iii_state(modes, n);
        let mut ws = faer_scratch(n);
        let (mut re, mut im) = (faer::diag::Diag::<f64>::zeros(n), faer::diag::Diag::<f64>::zeros(n));
        faer_values(&s, &mut re, &mut im, &mut ws);
        let theirs = sorted((0..n).map(|i| c64::new(re.column_vector()[i], im.column_vector()[i])).collect::<Vec<_>>());
        let ours = sorted(rotormodes::eigen::eigenvalues(&s).unwrap());
        let scale = s.norm_l2();
        let worst =
            ours.iter().zip(&theirs).map(|(a, b)| (a - b).norm() / b.norm().max(1e-6 * scale)).fold(0.0, f64::max);
        eprintln!("eigenvalues_only_qr n={n}: max relative difference hqr vs faer {worst:.2e}");
        assert!(worst < 1e-10, "n={n}: hqr and faer differ by {worst:.2e}");
        g.bench_function(format!("hqr_n{n}"), |b| {
            b.iter(|| black_box(rotormodes::eigen::eigenvalues(black_box(&s)).unwrap()))
        });
        g.bench_function(format!("faer_evd_real_n{n}"), |b| {
            b.iter(|| {
                faer_values(black_box(&s), &mut re, &mut im, &mut ws);
                black_box((&re, &im));
            })
        });
    }
    g.finish();
}

fn campbell(c: &mut Criterion) {
    let rotor = paper::case("III", ModeCounts::default(), &[]).unwrap();
    let rpms: Vec<f64> = (0..100).map(|i| 4.0 * i as f64).collect();
    let states: Vec<Mat<f64>> = rpms
        .iter()
        .map(|&r| {
            let (_, sys) = rotor.system(&Operating::rpm(r), Method::Lagrange).unwrap();
            let (a, b, cc) = sys.reduced();
            state_form(&a, &b, &cc).unwrap().matrix
        })
        .collect();
    let mut g = c.benchmark_group("campbell_100_speeds");
    g.sample_size(20);
    g.bench_function("ours_tracked", |b| {
        b.iter(|| {
            black_box(
                rotormodes::analysis::campbell(&rotor, &rpms, 8, &Operating::default(), Method::Lagrange).unwrap(),
            )
        })
    });
    g.bench_function("faer_bare_eigen_x100_serial", |b| b.iter(|| states.iter().for_each(bare)));
    g.finish();
}

/// The Campbell diagram of benches/compare.py, part 4: the paper's Case I
/// blade cantilevered, enriched basis (4, 6, 2) (N = 17, 12 coordinates on
/// the null space of the clamped root), 100 speeds 0-400 rpm, six tracked
/// modes, one thread; beside 100 bare faer `eigen()` of its state matrices
/// and 100 bare symmetric eigen-decompositions of its mass-reduced stiffness.
fn campbell_cantilever(c: &mut Criterion) {
    let blade = paper::blade(false, ModeCounts::new(4, 6, 2)).unwrap().with_basis(Basis::enriched()).unwrap();
    let rotor = Rotor::new(blade, Retention::clamped());
    let rpms: Vec<f64> = (0..100).map(|i| 400.0 * i as f64 / 99.0).collect();
    let reduced: Vec<(Mat<f64>, Mat<f64>)> = rpms
        .iter()
        .map(|&r| {
            let (_, sys) = rotor.system(&Operating::rpm(r), Method::Lagrange).unwrap();
            let (a, _, cc) = sys.reduced();
            (a, cc)
        })
        .collect();
    let states: Vec<Mat<f64>> =
        reduced.iter().map(|(a, cc)| state_form(a, &Mat::zeros(a.nrows(), a.nrows()), cc).unwrap().matrix).collect();
    let kts: Vec<Mat<f64>> = reduced
        .iter()
        .map(|(a, cc)| {
            let li = rotormodes::eigen::mass_factor(a).unwrap();
            &li * cc * li.transpose()
        })
        .collect();
    let mut g = c.benchmark_group("campbell_cantilever_enriched_100_speeds");
    g.sample_size(30);
    g.bench_function("ours_tracked_1_thread", |b| {
        b.iter(|| {
            batch::with_threads(Some(1), || {
                black_box(
                    rotormodes::analysis::campbell(&rotor, &rpms, 6, &Operating::default(), Method::Lagrange).unwrap(),
                )
            })
            .unwrap()
        })
    });
    g.bench_function("faer_bare_eigen_x100_serial", |b| b.iter(|| states.iter().for_each(bare)));
    g.bench_function("faer_bare_self_adjoint_eigen_x100_serial", |b| {
        b.iter(|| kts.iter().for_each(|k| drop(black_box(k.self_adjoint_eigen(faer::Side::Lower).unwrap()))))
    });
    g.finish();
}

fn sweep(c: &mut Criterion) {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    let n = 10_000;
    let designs = Designs {
        names: vec!["k_c".into(), "delta3_deg".into()],
        values: (0..n)
            .map(|i| vec![1e4 * 1e4f64.powf(i as f64 / n as f64), -40.0 + 80.0 * i as f64 / n as f64])
            .collect(),
    };
    let s = state(&rotor);
    let mut g = c.benchmark_group("sweep_10000_variants");
    g.sample_size(10);
    for threads in [1usize, 2] {
        g.bench_function(format!("ours_eigenvalues_{threads}_threads"), |b| {
            b.iter(|| {
                batch::with_threads(Some(threads), || {
                    black_box(batch::solve(&rotor, &op(), &designs, 8, false, Method::Lagrange).unwrap())
                })
                .unwrap()
            })
        });
    }
    g.bench_function("faer_bare_eigenvalues_x10000_serial", |b| b.iter(|| (0..n).for_each(|_| bare_values(&s))));
    g.finish();
}

/// The 20 parameters of [`sensitivities`]: paper Case I's retention
/// (every rate and placement), the rotor speed and the collective.
pub const SENSITIVITY_PARAMS: [&str; 20] = [
    "k_y",
    "k_z",
    "k_xi",
    "k_beta",
    "k_theta",
    "k_c",
    "e_theta",
    "delta3_deg",
    "pitch_link.hinge",
    "k_sxi",
    "lag_snubber.lever",
    "h",
    "lag_snubber.hinge",
    "k_sbeta",
    "flap_snubber.lever",
    "flap_snubber.hinge",
    "c_xi",
    "eps_xi",
    "rpm",
    "collective_deg",
];

/// All derivatives of one solve for 20 parameters against one solve, paper
/// Case I coned 2° (gyroscopic and damped: the general left vectors), N = 15.
fn sensitivities(c: &mut Criterion) {
    let rotor = paper::case("I", ModeCounts::default(), &[]).unwrap();
    let op = Operating { rpm: 286.0, collective_deg: 5.0, coning_deg: 2.0 };
    rotor.modes(&op, Method::Lagrange).unwrap();
    let mut g = c.benchmark_group("sensitivities_N15");
    g.bench_function("ours_sensitivities_20_params", |b| {
        b.iter(|| black_box(rotor.sensitivities(&op, &SENSITIVITY_PARAMS, Method::Lagrange).unwrap()))
    });
    g.bench_function("ours_modes_with_shapes", |b| b.iter(|| black_box(rotor.modes(&op, Method::Lagrange).unwrap())));
    g.finish();
}

/// A tapered, twisted blade of `n` stations (the paper's Case I blade's
/// radius, mass and stiffnesses falling linearly by 4× root to tip).
fn stations(n: usize) -> (f64, f64, rotormodes::Sections) {
    let (r, e) = (6.096, 0.3);
    let len = r - e;
    let span: Vec<f64> = (0..n).map(|i| len * i as f64 / (n - 1) as f64).collect();
    let taper = |root: f64| span.iter().map(|s| root * (1.0 - 0.75 * s / len)).collect::<Vec<f64>>();
    let s = rotormodes::Sections {
        mass: taper(14.34),
        i_yy: taper(0.0084),
        i_zz: taper(0.18),
        ei_flap: taper(1.5e5),
        ei_lag: taper(3.0e6),
        gj: taper(1.0e5),
        twist_deg: taper(-8.0),
        span,
    };
    (r, e, s)
}

/// Building a blade (section checks, quadrature, shapes, modal matrices)
/// against the number of stations: linear in the stations, so the 10,000-
/// station build over the 1,000-station one is about 10.
fn blade_build(c: &mut Criterion) {
    let mut g = c.benchmark_group("blade_build_stations");
    g.sample_size(10);
    for n in [1_000, 10_000] {
        let (r, e, s) = stations(n);
        g.bench_function(format!("n{n}"), |b| {
            b.iter(|| {
                let blade = rotormodes::Blade::new(r, e, s.clone(), vec![], ModeCounts::default()).unwrap();
                black_box(blade.matrices(0.0, 0.0).unwrap())
            })
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    blade_build,
    assembly,
    retention,
    eigen_solve,
    rotor_solve,
    eigenvalues_only_qr,
    campbell,
    campbell_cantilever,
    sweep,
    sensitivities
);
criterion_main!(benches);
