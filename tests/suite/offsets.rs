#![allow(clippy::needless_range_loop)]
//! Section offsets and point masses with geometry (docs/theory.md §2,
//! "Section offsets and point masses") against closed forms and against an
//! independent finite-element model written on the elastic axis
//! (`tests/suite/common/coupled.rs`), itself checked against Dokumaci's exact
//! solution.

use crate::common::coupled::{gyroscopic_frequencies, symmetric_frequencies, CoupledBeam, Dokumaci};
use crate::common::rel;
use faer::Mat;
use rotormodes::blade::Basis;
use rotormodes::retention::RootSprings;
use rotormodes::{Blade, Method, ModeCounts, Operating, PointMass, Retention, Rotor, SectionExtras, Sections};
use std::f64::consts::PI;

const INF: f64 = f64::INFINITY;

fn extras(cg: &[f64], tc: &[f64], sc: &[f64]) -> SectionExtras {
    SectionExtras {
        cg_offset: cg.to_vec(),
        tension_offset: tc.to_vec(),
        shear_offset: sc.to_vec(),
        ..SectionExtras::none()
    }
}

/// Frequencies (rad/s) of the clamped blade without the gyroscopic terms,
/// from its modal matrices: `(K_e + Ω² K_Ω) x = ω² A x` on the coordinates
/// other than the five root DOFs.
fn clamped_undamped(blade: &Blade, rpm: f64, collective_deg: f64, coning_deg: f64) -> Vec<f64> {
    let bm = blade.matrices(collective_deg.to_radians(), coning_deg.to_radians()).unwrap();
    let om2 = (rpm * PI / 30.0).powi(2);
    let root = bm.layout.root();
    let keep: Vec<usize> = (0..bm.layout.n()).filter(|i| !root.contains(i)).collect();
    let n = keep.len();
    let k = Mat::<f64>::from_fn(n, n, |i, j| bm.k_e[(keep[i], keep[j])] + om2 * bm.k_omega[(keep[i], keep[j])]);
    let a = Mat::<f64>::from_fn(n, n, |i, j| bm.a[(keep[i], keep[j])]);
    symmetric_frequencies(&k, &a)
}

fn op(rpm: f64, collective_deg: f64, coning_deg: f64) -> Operating {
    Operating { rpm, collective_deg, coning_deg }
}

// Dokumaci's beam: L = 6 m, m = 10 kg/m, EI = 2e5 N·m², GJ = 5e4 N·m²,
// I_a = 0.5 kg·m about the elastic axis, mass axis 0.1 m ahead of it. Its
// second bending mode (86.6 rad/s uncoupled) and first torsion mode
// (82.8 rad/s) are close, so the coupling is strong.
const L: f64 = 6.0;
const MASS: f64 = 10.0;
const EI: f64 = 2e5;
const GJ: f64 = 5e4;
const I_A: f64 = 0.5;
const X_A: f64 = 0.1;
const I_CC: f64 = 0.05;

fn dokumaci() -> Vec<f64> {
    Dokumaci { length: L, ei: EI, gj: GJ, m: MASS, i_a: I_A, x_a: X_A }.frequencies(5, 300.0)
}

/// The same beam described from a reference axis `sc` behind its elastic
/// axis: c.g. at `sc + X_A`, inertias about the reference axis with the
/// same inertia about the c.g. `I_A − m X_A²`.
fn dokumaci_inertia_about_reference(sc: f64) -> f64 {
    I_A - MASS * X_A * X_A + MASS * (sc + X_A).powi(2)
}

#[test]
fn fe_reference_matches_dokumaci_exact_solution() {
    let exact = dokumaci();
    eprintln!("Dokumaci exact: {exact:?}");
    assert_eq!(exact.len(), 5);
    // Uncoupled: bending (β_nL)² √(EI/mL⁴), torsion (2n−1)π/2L √(GJ/I_a).
    // Uncoupled: bending 13.82, 86.6, 242 rad/s, torsion 82.8, 248 rad/s;
    // the coupling moves the second bending mode to 96.2 rad/s.
    assert!(rel(exact[2], 86.6) > 0.05, "coupled: {exact:?}");
    for sc in [0.0, 0.3] {
        let i_ref = dokumaci_inertia_about_reference(sc);
        let (m, icc, inn) = (|_: f64| MASS, |_: f64| I_CC, move |_: f64| i_ref - I_CC);
        let (ef, el, gj) = (|_: f64| EI, |_: f64| 1e10, |_: f64| GJ);
        let zero = |_: f64| 0.0;
        let (cg, scf) = (move |_: f64| sc + X_A, move |_: f64| sc);
        let fe = CoupledBeam {
            length: L,
            hub: 0.0,
            mass: &m,
            i_cc: &icc,
            i_nn: &inn,
            ei_flap: &ef,
            ei_lag: &el,
            gj: &gj,
            pitch: &zero,
            cg: &cg,
            tc: &zero,
            sc: &scf,
            omega: 0.0,
            coning: 0.0,
            breaks: &[],
        };
        let f = fe.frequencies(80);
        for i in 0..5 {
            assert!(rel(f[i], exact[i]) < 1e-7, "sc = {sc}, mode {i}: FE {} vs exact {}", f[i], exact[i]);
        }
    }
}

#[test]
fn blade_with_cg_and_shear_offsets_matches_dokumaci_exact_solution() {
    let exact = dokumaci();
    for sc in [0.0, 0.3, -0.2] {
        let i_ref = dokumaci_inertia_about_reference(sc);
        let sec = Sections::uniform(L, MASS, I_CC, i_ref - I_CC, EI, 1e10, GJ);
        let x = extras(&[sc + X_A], &[], &[sc]);
        let f = |modes: ModeCounts| {
            let blade = Blade::from_parts(L, 0.0, sec.clone(), x.clone(), vec![], modes, Basis::Cantilever).unwrap();
            Rotor::new(blade, Retention::clamped()).modes(&op(0.0, 0.0, 0.0), Method::Lagrange).unwrap().frequency()
        };
        let ours = f(ModeCounts::new(2, 16, 16));
        let worst = (0..5).map(|i| rel(ours[i], exact[i])).fold(0.0, f64::max);
        eprintln!("sc = {sc}: worst of 5 modes {worst:.2e}");
        assert!(worst < 2e-5, "sc = {sc}: {ours:?} vs {exact:?}");
        // Without the offsets the torsion-dominated modes are off by percent.
        let bare =
            Blade::uniform(L, 0.0, MASS, I_CC, I_A - I_CC, EI, 1e10, GJ, vec![], ModeCounts::new(2, 16, 16)).unwrap();
        let b = Rotor::new(bare, Retention::clamped()).modes(&op(0.0, 0.0, 0.0), Method::Lagrange).unwrap().frequency();
        assert!((0..5).map(|i| rel(b[i], exact[i])).fold(0.0, f64::max) > 1e-2);
    }
}

/// A tapered, twisted blade with every offset varying along the span.
struct Tapered {
    span: Vec<f64>,
}

impl Tapered {
    const R: f64 = 8.0;
    const E: f64 = 0.8;
    fn new() -> Self {
        Tapered { span: (0..7).map(|i| i as f64 * (Self::R - Self::E) / 6.0).collect() }
    }
    fn lin(&self, a: f64, b: f64) -> Vec<f64> {
        let l = Self::R - Self::E;
        self.span.iter().map(|s| a + (b - a) * s / l).collect()
    }
    fn sections(&self) -> Sections {
        Sections {
            span: self.span.clone(),
            mass: self.lin(12.0, 6.0),
            i_yy: self.lin(0.004, 0.002),
            i_zz: self.lin(0.3, 0.15),
            ei_flap: self.lin(2e5, 6e4),
            ei_lag: self.lin(3e6, 1.2e6),
            gj: self.lin(6e4, 3e4),
            twist_deg: self.lin(10.0, 0.0),
        }
    }
    fn extras(&self) -> SectionExtras {
        extras(&self.lin(0.06, 0.12), &self.lin(0.02, 0.04), &self.lin(-0.02, 0.03))
    }
    fn blade(&self, modes: ModeCounts) -> Blade {
        Blade::from_parts(Self::R, Self::E, self.sections(), self.extras(), vec![], modes, Basis::Cantilever).unwrap()
    }
}

fn interp(x: &[f64], y: &[f64], s: f64) -> f64 {
    let i = x.partition_point(|&v| v <= s).clamp(1, x.len() - 1) - 1;
    y[i] + (y[i + 1] - y[i]) * (s - x[i]) / (x[i + 1] - x[i])
}

#[test]
fn rotating_pitched_coned_blade_with_offsets_matches_the_elastic_axis_fe_model() {
    let t = Tapered::new();
    let (sec, x) = (t.sections(), t.extras());
    let (rpm, coll, cone): (f64, f64, f64) = (300.0, 8.0, 4.0);
    let col = |c: Vec<f64>| {
        let span = t.span.clone();
        move |s: f64| interp(&span, &c, s)
    };
    let (m, icc, inn, ef, el, gj) = (
        col(sec.mass.clone()),
        col(sec.i_yy.clone()),
        col(sec.i_zz.clone()),
        col(sec.ei_flap.clone()),
        col(sec.ei_lag.clone()),
        col(sec.gj.clone()),
    );
    let tw = col(sec.twist_deg.clone());
    let pitch = move |s: f64| (coll + tw(s)).to_radians();
    let (cg, tc, sc) = (col(x.cg_offset.clone()), col(x.tension_offset.clone()), col(x.shear_offset.clone()));
    let fe = CoupledBeam {
        length: Tapered::R - Tapered::E,
        hub: Tapered::E,
        mass: &m,
        i_cc: &icc,
        i_nn: &inn,
        ei_flap: &ef,
        ei_lag: &el,
        gj: &gj,
        pitch: &pitch,
        cg: &cg,
        tc: &tc,
        sc: &sc,
        omega: rpm * PI / 30.0,
        coning: cone.to_radians(),
        breaks: &t.span,
    };
    let (f80, f160) = (fe.frequencies(60), fe.frequencies(120));
    // The reference converged: 80 and 160 elements agree.
    for i in 0..8 {
        assert!(rel(f80[i], f160[i]) < 1e-6, "FE mode {i}: {} vs {}", f80[i], f160[i]);
    }
    // Ours converging onto it: the cantilever basis at speed converges like
    // n^-3 to n^-4 here (docs/theory.md §2), so two sizes.
    let worst = |f: &[f64]| (0..8).map(|i| rel(f[i], f160[i])).fold(0.0, f64::max);
    let coarse = worst(&clamped_undamped(&t.blade(ModeCounts::new(14, 14, 12)), rpm, coll, cone));
    let blade = t.blade(ModeCounts::new(28, 28, 24));
    let ours = clamped_undamped(&blade, rpm, coll, cone);
    let fine = worst(&ours);
    eprintln!("undamped, first 8: worst {coarse:.2e} with (14, 14, 12), {fine:.2e} with (28, 28, 24)");
    assert!(fine < 1e-5 && fine < coarse / 4.0, "{:?} vs {:?}", &ours[..8], &f160[..8]);
    // With the Coriolis terms (the offsets' radial motion, coning): the
    // full solve against the FE model's gyroscopic eigenvalues.
    let full = Rotor::new(blade.clone(), Retention::clamped()).modes(&op(rpm, coll, cone), Method::Lagrange).unwrap();
    let fg = gyroscopic_frequencies(&fe.matrices(60), fe.omega);
    let f = full.frequency();
    let worst = (0..6).map(|i| rel(f[i], fg[i])).fold(0.0, f64::max);
    eprintln!("gyroscopic, first 6: worst {worst:.2e}");
    assert!(worst < 1e-5, "{:?} vs {:?}", &f[..6], &fg[..6]);
    // The Coriolis terms matter at this tolerance.
    let g0 = (0..6).map(|i| rel(fg[i], ours[i])).fold(0.0, f64::max);
    assert!(g0 > 1e-4, "Coriolis effect {g0:.2e}");
    // The offsets matter here (the same blade without them).
    let bare = Blade::from_parts(
        Tapered::R,
        Tapered::E,
        sec,
        SectionExtras::none(),
        vec![],
        ModeCounts::new(14, 14, 12),
        Basis::Cantilever,
    )
    .unwrap();
    let b = clamped_undamped(&bare, rpm, coll, cone);
    assert!((0..8).map(|i| rel(b[i], f160[i])).fold(0.0, f64::max) > 1e-2);
}

#[test]
fn each_offset_term_is_seen_by_the_fe_model() {
    // One offset at a time (c.g., tension centre, shear centre), each
    // against the FE model: a term missing or mis-signed in either would
    // show here as well as in the combined test.
    let t = Tapered::new();
    let sec = t.sections();
    let (rpm, coll, cone): (f64, f64, f64) = (350.0, 5.0, 3.0);
    for which in 0..3 {
        let mut x = SectionExtras::none();
        let col = t.lin(0.08, 0.15);
        match which {
            0 => x.cg_offset = col.clone(),
            1 => x.tension_offset = col.clone(),
            _ => x.shear_offset = col.clone(),
        }
        let blade = |m: ModeCounts| {
            Blade::from_parts(Tapered::R, Tapered::E, sec.clone(), x.clone(), vec![], m, Basis::Cantilever).unwrap()
        };
        let coarse = clamped_undamped(&blade(ModeCounts::new(14, 14, 12)), rpm, coll, cone);
        let ours = clamped_undamped(&blade(ModeCounts::new(28, 28, 24)), rpm, coll, cone);
        let c = |v: Vec<f64>| {
            let span = t.span.clone();
            move |s: f64| interp(&span, &v, s)
        };
        let zero = |_: f64| 0.0;
        let off = c(col);
        let (m, icc, inn, ef, el, gj) = (
            c(sec.mass.clone()),
            c(sec.i_yy.clone()),
            c(sec.i_zz.clone()),
            c(sec.ei_flap.clone()),
            c(sec.ei_lag.clone()),
            c(sec.gj.clone()),
        );
        let tw = c(sec.twist_deg.clone());
        let pitch = move |s: f64| (coll + tw(s)).to_radians();
        let pick = |k: usize| -> &dyn Fn(f64) -> f64 {
            if k == which {
                &off
            } else {
                &zero
            }
        };
        let fe = CoupledBeam {
            length: Tapered::R - Tapered::E,
            hub: Tapered::E,
            mass: &m,
            i_cc: &icc,
            i_nn: &inn,
            ei_flap: &ef,
            ei_lag: &el,
            gj: &gj,
            pitch: &pitch,
            cg: pick(0),
            tc: pick(1),
            sc: pick(2),
            omega: rpm * PI / 30.0,
            coning: cone.to_radians(),
            breaks: &t.span,
        };
        let f = fe.frequencies(120);
        let worst = |o: &[f64]| (0..8).map(|i| rel(o[i], f[i])).fold(0.0, f64::max);
        let (c, w) = (worst(&coarse), worst(&ours));
        eprintln!("offset {which}: worst of 8 modes {c:.2e} with (14, 14, 12), {w:.2e} with (28, 28, 24)");
        assert!(w < 1.5e-5 && w < c / 4.0, "offset {which}: {:?} vs {:?}", &ours[..8], &f[..8]);
        // The offset moves the modes by far more than that.
        let plain = clamped_undamped(
            &Blade::from_parts(
                Tapered::R,
                Tapered::E,
                sec.clone(),
                SectionExtras::none(),
                vec![],
                ModeCounts::new(14, 14, 12),
                Basis::Cantilever,
            )
            .unwrap(),
            rpm,
            coll,
            cone,
        );
        assert!(worst(&plain) > 1e-3, "offset {which}: effect {:.2e}", worst(&plain));
    }
}

#[test]
fn coinciding_offsets_describe_the_same_blade_from_another_axis() {
    // A blade whose c.g., tension centre and shear centre all lie 0.15 m
    // ahead of its reference axis is, clamped, the blade without offsets
    // on that line (its inertia about the reference axis adding m e²):
    // rotating, pitched, coned, every root of the full solve.
    let (r, e, m, iyy, izz) = (7.0, 0.6, 9.0, 0.01, 0.25);
    let off = 0.15;
    let modes = ModeCounts::new(6, 6, 4);
    let plain = Blade::uniform(r, e, m, iyy, izz, 1.5e5, 2e6, 4e4, vec![], modes).unwrap();
    let sec = Sections::uniform(r - e, m, iyy, izz + m * off * off, 1.5e5, 2e6, 4e4);
    let shifted =
        Blade::from_parts(r, e, sec, extras(&[off], &[off], &[off]), vec![], modes, Basis::Cantilever).unwrap();
    for o in [op(0.0, 0.0, 0.0), op(320.0, 12.0, 0.0), op(320.0, 12.0, 6.0)] {
        let a = Rotor::new(plain.clone(), Retention::clamped()).modes(&o, Method::Lagrange).unwrap();
        let b = Rotor::new(shifted.clone(), Retention::clamped()).modes(&o, Method::Lagrange).unwrap();
        for (x, y) in a.eigenvalues.iter().zip(&b.eigenvalues) {
            assert!((x - y).norm() < 1e-9 * x.norm(), "{o:?}: {x} vs {y}");
        }
    }
}

/// Frequencies of `(K − ω²M + iωG) x = 0` for 2 × 2 `M`, `K` and skew `G`
/// (`G₁₂ = g`): `(K₁₁ − ω²M₁₁)(K₂₂ − ω²M₂₂) − (K₁₂ − ω²M₁₂)² − ω²g² = 0`,
/// a quadratic in `ω²`.
fn two_dof(m: [[f64; 2]; 2], k: [[f64; 2]; 2], g: f64) -> [f64; 2] {
    let a = m[0][0] * m[1][1] - m[0][1] * m[0][1];
    let b = -(k[0][0] * m[1][1] + k[1][1] * m[0][0] - 2.0 * k[0][1] * m[0][1]) - g * g;
    let c = k[0][0] * k[1][1] - k[0][1] * k[0][1];
    let d = (b * b - 4.0 * a * c).sqrt();
    let (x1, x2) = ((-b - d) / (2.0 * a), (-b + d) / (2.0 * a));
    [x1.sqrt(), x2.sqrt()]
}

/// A rigid blade (rigidities 1e13) on a flap hinge at the rotor centre
/// with a pitch spring `k_theta`: lag and translations held.
fn flap_pitch_rotor(blade: Blade, k_theta: f64) -> Rotor {
    let mut r = Retention::free();
    r.add(None, RootSprings { k_y: INF, k_z: INF, k_xi: INF, k_beta: 0.0, k_theta }).unwrap();
    Rotor::new(blade, r)
}

#[test]
fn rigid_blade_on_a_flap_hinge_with_a_cg_offset_flaps_at_one_per_rev() {
    // The classical rigid blade hinged at the centre, with a feathering
    // spring and its c.g. e_g ahead of the feathering axis: with
    // I_β = mL³/3, S = m e_g cos θ L²/2, I_θ = I_p L,
    //   M = [[I_β, S], [S, I_θ]],  K = [[Ω²I_β, Ω²S], [Ω²S, k_θ + Ω²(I_zz − I_yy) L cos 2θ]],
    // so K − Ω²M = diag(0, ·): the flap mode stays exactly at Ω and pure,
    // the pitch mode at ω² = (I_β K₂₂ − Ω²S²)/(I_β I_θ − S²) (the c.g.
    // offset's inertial coupling and the centrifugal force on the offset
    // mass through the flap slope, Ω² m x e_g w' φ). A rigid blade has no
    // curvature: its tension and shear centres change nothing.
    let (len, m, iyy, izz, eg, th): (f64, f64, f64, f64, f64, f64) = (6.0, 10.0, 0.02, 0.4, 0.08, 10f64.to_radians());
    let (rpm, k_theta) = (300.0, 2.2e4);
    let om = rpm * PI / 30.0;
    let ib = m * len.powi(3) / 3.0;
    let s = m * eg * th.cos() * len * len / 2.0;
    let ith = (iyy + izz) * len;
    let k22 = k_theta + om * om * (izz - iyy) * len * (2.0 * th).cos();
    let pitch = ((ib * k22 - om * om * s * s) / (ib * ith - s * s)).sqrt();
    for (tc, sc) in [(0.0, 0.0), (0.05, -0.03), (-0.1, 0.12)] {
        let sec = Sections::uniform(len, m, iyy, izz, 1e13, 1e13, 1e13);
        let blade = Blade::from_parts(
            len,
            0.0,
            sec,
            extras(&[eg], &[tc], &[sc]),
            vec![],
            ModeCounts::new(4, 4, 2),
            Basis::Cantilever,
        )
        .unwrap();
        let f = flap_pitch_rotor(blade, k_theta)
            .modes(&op(rpm, th.to_degrees(), 0.0), Method::Lagrange)
            .unwrap()
            .frequency();
        eprintln!("tc {tc}, sc {sc}: {} {} (closed form {om} {pitch})", f[0], f[1]);
        // To the residual flexibility of the rigidized blade, (ω/ω₁)² ~ 1e-8.
        assert!(rel(f[0], om) < 1e-7, "flap {} vs Ω = {om}", f[0]);
        assert!(rel(f[1], pitch) < 1e-7, "pitch {} vs {pitch}", f[1]);
    }
    // Without the offset the pitch mode is k₂₂/I_θ: off by percent.
    assert!(rel((k22 / ith).sqrt(), pitch) > 1e-2);
}

#[test]
fn typical_section_with_a_cg_offset_matches_the_closed_form() {
    // A rigid blade on root springs is the two-DOF typical section
    // (Bisplinghoff, Ashley & Halfman, Aeroelasticity, 1955, §7-2): plunge
    // spring K_h, pitch spring K_α, mass m L, static unbalance S = m e_g L,
    // inertia about the elastic axis I = I_p L:
    //   (m I − S²) ω⁴ − (m K_α + I K_h) ω² + K_h K_α = 0.
    // Pitched by θ the unbalance has an in-plane part too: with a lateral
    // spring K_y the three DOFs (v₀, w₀, φ₀) have
    //   M = [[mL, 0, −S sin θ], [0, mL, S cos θ], [−S sin θ, S cos θ, I]].
    let (len, m, iyy, izz, eg): (f64, f64, f64, f64, f64) = (5.0, 10.0, 0.05, 1.0, 0.2);
    let (kh, ka, ky): (f64, f64, f64) = (5.0e3, 2.1e3, 9.0e3);
    let ml = m * len;
    let s = m * eg * len;
    let ip = (iyy + izz) * len;
    let disc = ((ml * ka + ip * kh).powi(2) - 4.0 * (ml * ip - s * s) * kh * ka).sqrt();
    let closed = [
        ((ml * ka + ip * kh - disc) / (2.0 * (ml * ip - s * s))).sqrt(),
        ((ml * ka + ip * kh + disc) / (2.0 * (ml * ip - s * s))).sqrt(),
    ];
    let sec = Sections::uniform(len, m, iyy, izz, 1e13, 1e13, 1e13);
    let blade =
        Blade::from_parts(len, 0.0, sec, extras(&[eg], &[], &[]), vec![], ModeCounts::new(4, 4, 2), Basis::Cantilever)
            .unwrap();
    let springs = |k_y: f64| {
        let mut r = Retention::free();
        r.add(None, RootSprings { k_y, k_z: kh, k_xi: INF, k_beta: INF, k_theta: ka }).unwrap();
        r
    };
    let f = Rotor::new(blade.clone(), springs(INF)).modes(&op(0.0, 0.0, 0.0), Method::Lagrange).unwrap().frequency();
    for i in 0..2 {
        assert!(rel(f[i], closed[i]) < 1e-8, "mode {i}: {} vs {}", f[i], closed[i]);
    }
    // Pitched 25°: the 3-DOF section, solved here as its own eigenproblem.
    let th = 25f64.to_radians();
    let mm = Mat::<f64>::from_fn(3, 3, |i, j| {
        [[ml, 0.0, -s * th.sin()], [0.0, ml, s * th.cos()], [-s * th.sin(), s * th.cos(), ip]][i][j]
    });
    let kk = Mat::<f64>::from_fn(3, 3, |i, j| if i == j { [ky, kh, ka][i] } else { 0.0 });
    let want = symmetric_frequencies(&kk, &mm);
    let f = Rotor::new(blade, springs(ky)).modes(&op(0.0, 25.0, 0.0), Method::Lagrange).unwrap().frequency();
    for i in 0..3 {
        assert!(rel(f[i], want[i]) < 1e-8, "pitched mode {i}: {} vs {}", f[i], want[i]);
    }
    // The uncoupled section (no offset) is off by percent.
    assert!(rel((kh / ml).sqrt(), closed[0]) > 1e-2);
}

/// The rotating-frame kinetic energy of a rigid body (mass `mass`, centre at
/// `c` in the blade's section axes, principal inertia `j` there) carried
/// by a rigid blade on a flap hinge at the rotor centre with its pitch
/// bearing outboard: orientation `R_y(−β) R_x(θ₀ + φ)` (flap, then feather).
fn tip_body_energy(mass: f64, c: [f64; 3], j: [f64; 3], th0: f64, om: f64, q: [f64; 2], qd: [f64; 2]) -> f64 {
    type M3 = [[f64; 3]; 3];
    let mul = |a: &M3, b: &M3| -> M3 {
        std::array::from_fn(|i| std::array::from_fn(|k| (0..3).map(|l| a[i][l] * b[l][k]).sum()))
    };
    let rot = |q: [f64; 2]| -> M3 {
        let (sb, cb) = (-q[0]).sin_cos();
        let ry: M3 = [[cb, 0.0, sb], [0.0, 1.0, 0.0], [-sb, 0.0, cb]];
        let (sp, cp) = (th0 + q[1]).sin_cos();
        let rx: M3 = [[1.0, 0.0, 0.0], [0.0, cp, -sp], [0.0, sp, cp]];
        mul(&ry, &rx)
    };
    let h = 1e-6;
    let qp = [q[0] + h * qd[0], q[1] + h * qd[1]];
    let qm = [q[0] - h * qd[0], q[1] - h * qd[1]];
    let (r0, rp, rm) = (rot(q), rot(qp), rot(qm));
    // The centre: at (x, 0, 0) along the flapped blade axis, the section
    // offset (0, y, z) turned by the feathering.
    let pos = |q: [f64; 2]| -> [f64; 3] {
        let rr = rot(q);
        let (sb, cb) = (-q[0]).sin_cos();
        let ax = [cb * c[0], 0.0, -sb * c[0]];
        std::array::from_fn(|i| ax[i] + rr[i][1] * c[1] + rr[i][2] * c[2])
    };
    let (x0, xp, xm) = (pos(q), pos(qp), pos(qm));
    let v: [f64; 3] = std::array::from_fn(|i| (xp[i] - xm[i]) / (2.0 * h));
    let vi = [v[0] - om * x0[1], v[1] + om * x0[0], v[2]];
    let rd: M3 = std::array::from_fn(|i| std::array::from_fn(|k| (rp[i][k] - rm[i][k]) / (2.0 * h)));
    let rt: M3 = std::array::from_fn(|i| std::array::from_fn(|k| r0[k][i]));
    let w = mul(&rd, &rt);
    let wv = [w[2][1], w[0][2], w[1][0] + om];
    let jd: M3 = [[j[0], 0.0, 0.0], [0.0, j[1], 0.0], [0.0, 0.0, j[2]]];
    let jh = mul(&r0, &mul(&jd, &rt));
    let rot_e: f64 = (0..3).map(|i| (0..3).map(|k| wv[i] * jh[i][k] * wv[k]).sum::<f64>()).sum();
    0.5 * mass * vi.iter().map(|x| x * x).sum::<f64>() + 0.5 * rot_e
}

#[test]
fn tip_body_with_offsets_and_inertias_on_a_rigid_blade_matches_its_exact_lagrangian() {
    // The rigid blade of the flap-pitch test with a tip body: its mass
    // matrix, gyroscopic and centrifugal terms in (β, φ) are the Hessians
    // of its exact rotating-frame kinetic energy (finite rotations, flap
    // then feather), differentiated numerically; the blade's own are the
    // closed forms above. The two-DOF quadratic then gives both roots.
    let (len, m, iyy, izz, th): (f64, f64, f64, f64, f64) = (6.0, 10.0, 0.02, 0.4, 12f64.to_radians());
    let (rpm, k_theta) = (300.0, 3.0e4);
    let om = rpm * PI / 30.0;
    let tip = PointMass { s: len, mass: 4.0, chordwise: 0.09, normal: -0.04, axial: 0.25, inertia: [0.6, 0.9, 1.3] };
    let c = [len + tip.axial, tip.chordwise, tip.normal];
    let e = |q: [f64; 2], qd: [f64; 2]| tip_body_energy(tip.mass, c, tip.inertia, th, om, q, qd);
    let (eps, z) = (1e-4, [0.0; 2]);
    let unit = |i: usize| -> [f64; 2] { std::array::from_fn(|k| if k == i { 1.0 } else { 0.0 }) };
    let mut mb = [[0.0; 2]; 2];
    let mut kb = [[0.0; 2]; 2];
    let mut nb = [[0.0; 2]; 2];
    for i in 0..2 {
        for k in 0..2 {
            let comb = |a: f64, b: f64| -> [f64; 2] { std::array::from_fn(|l| a * unit(i)[l] + b * unit(k)[l]) };
            mb[i][k] =
                (e(z, comb(1.0, 1.0)) - e(z, comb(1.0, -1.0)) - e(z, comb(-1.0, 1.0)) + e(z, comb(-1.0, -1.0))) / 4.0;
            kb[i][k] = -(e(comb(eps, eps), z) - e(comb(eps, -eps), z) - e(comb(-eps, eps), z) + e(comb(-eps, -eps), z))
                / (4.0 * eps * eps);
            let t =
                |a: f64, s: f64| e(std::array::from_fn(|l| s * unit(k)[l]), std::array::from_fn(|l| a * unit(i)[l]));
            nb[i][k] = (t(1.0, eps) - t(1.0, -eps) - t(-1.0, eps) + t(-1.0, -eps)) / (4.0 * eps);
        }
    }
    let g = nb[0][1] - nb[1][0];
    // The blade (first test's closed forms), plus the body; q = (β, φ).
    let ib = m * len.powi(3) / 3.0;
    let ith = (iyy + izz) * len;
    let mm = [[ib + mb[0][0], mb[0][1]], [mb[1][0], ith + mb[1][1]]];
    let kk = [
        [om * om * ib + kb[0][0], kb[0][1]],
        [kb[1][0], k_theta + om * om * (izz - iyy) * len * (2.0 * th).cos() + kb[1][1]],
    ];
    let want = two_dof(mm, kk, g);
    let sec = Sections::uniform(len, m, iyy, izz, 1e13, 1e13, 1e13);
    let blade =
        Blade::from_parts(len, 0.0, sec, SectionExtras::none(), vec![tip], ModeCounts::new(4, 4, 2), Basis::Cantilever)
            .unwrap();
    let f =
        flap_pitch_rotor(blade, k_theta).modes(&op(rpm, th.to_degrees(), 0.0), Method::Lagrange).unwrap().frequency();
    eprintln!("tip body: {:?} vs {want:?} (gyroscopic {g:.4})", &f[..2]);
    for i in 0..2 {
        assert!(rel(f[i], want[i]) < 1e-6, "mode {i}: {} vs {}", f[i], want[i]);
    }
    // Each part of the geometry matters at this tolerance.
    let bare = flap_pitch_rotor(
        Blade::from_parts(
            len,
            0.0,
            Sections::uniform(len, m, iyy, izz, 1e13, 1e13, 1e13),
            SectionExtras::none(),
            vec![PointMass::at(len, tip.mass)],
            ModeCounts::new(4, 4, 2),
            Basis::Cantilever,
        )
        .unwrap(),
        k_theta,
    );
    let b = bare.modes(&op(rpm, th.to_degrees(), 0.0), Method::Lagrange).unwrap().frequency();
    assert!(rel(b[1], want[1]) > 1e-2 && rel(b[0], want[0]) > 1e-4, "{b:?} vs {want:?}");
}

#[test]
fn first_moments_carry_the_cg_offset() {
    // Uniform blade, c.g. e_g ahead of the reference axis, pitch θ, coning
    // β_c: the rigid pitch φ₀ moves the c.g. by (−e_g sin θ, e_g cos θ), so
    // its lead first moment is −m e_g sin θ L and its radial one
    // −sin β_c m e_g cos θ L; the rigid lag ξ moves the c.g. radially by
    // −e_g cos θ ξ (the c.g. swings about the reference axis), adding
    // −cos β_c m e_g cos θ L to the radial row.
    let (r, e, m, eg) = (6.0, 0.5, 10.0, 0.07);
    let (th, bc) = (9f64.to_radians(), 4f64.to_radians());
    let sec = Sections::uniform(r - e, m, 0.01, 0.2, 1e5, 1e6, 4e4);
    let blade =
        Blade::from_parts(r, e, sec, extras(&[eg], &[], &[]), vec![], ModeCounts::new(4, 4, 2), Basis::Cantilever)
            .unwrap();
    let (lead, radial) = blade.first_moment_rows_at(th, bc);
    let [v0, xi, w0, beta, phi0] = blade.layout().root();
    let l = r - e;
    let close = |a: f64, b: f64| (a - b).abs() < 1e-10 * (1.0 + b.abs());
    assert!(close(lead[phi0], -m * eg * th.sin() * l), "{} ", lead[phi0]);
    assert!(close(radial[phi0], -bc.sin() * m * eg * th.cos() * l), "{}", radial[phi0]);
    assert!(close(radial[xi], -bc.cos() * m * eg * th.cos() * l), "{}", radial[xi]);
    assert!(close(lead[v0], m * l) && close(radial[w0], -bc.sin() * m * l));
    assert!(
        close(lead[xi], m * l * l / 2.0)
            && close(radial[beta], -bc.sin() * m * l * l / 2.0 - bc.cos() * m * eg * th.sin() * l)
    );
}

/// Inertias about the reference axis hold the c.g. offset's parallel-axis
/// share, `I_yy + I_zz ≥ m e_g²` (a section's polar inertia about an axis
/// is its inertia about the c.g. plus `m e²`, the parallel-axis theorem):
/// less (inertias given about the c.g., say) is refused by name before any
/// solve, instead of a mass matrix that is not positive definite.
#[test]
fn inertia_below_the_cg_offsets_parallel_axis_share_is_refused() {
    let sec = |i_zz: f64| {
        let mut s = Sections::uniform(5.0, 10.0, 0.01, i_zz, 1e5, 1e6, 1e4);
        s.twist_deg = vec![0.0; s.span.len()];
        s
    };
    let cg = extras(&[0.25], &[], &[]);
    // m e² = 10 · 0.25² = 0.625 kg·m.
    let err = Blade::from_parts(5.5, 0.5, sec(0.5), cg.clone(), vec![], ModeCounts::new(3, 3, 2), Basis::Cantilever)
        .unwrap_err();
    let text = err.to_string();
    assert!(text.contains("i_yy[0] + i_zz[0]") && text.contains("0.51"), "{text}");
    // At the share exactly plus the c.g.'s own inertia it builds and solves.
    let blade =
        Blade::from_parts(5.5, 0.5, sec(0.625), cg, vec![], ModeCounts::new(3, 3, 2), Basis::Cantilever).unwrap();
    let f = clamped_undamped(&blade, 0.0, 0.0, 0.0);
    assert!(f.iter().all(|x| x.is_finite() && *x > 0.0), "{f:?}");
}
