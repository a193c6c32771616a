//! The paper's cases (Tables 1 and 2) as docs/theory.md §6 reads them.
//!
//! | case | blade (Table 2) | retention (Table 1) |
//! |---|---|---|
//! | `I` | `e_a = 1.6383` m, ν = 14.34 kg/m | root springs `k_y, k_z, k_ξ, k_β, k_θ` at the attachment, pitch link, lag and flap snubbers at lever `e`, lag damper |
//! | `II` | `e_a = 0.3048` m, ν = 11.36 kg/m | `k_y = k_z = ∞` (hinge at the attachment), `k_θ`, pitch link, lag snubber, lag damper |
//! | `III` | as I | flexstrap (`ℓ_f = 1.6383` m) with pitch link, snubbers and damper of Case I |
//! | `I-special` | as I | combined hinge at the rotor centre, pitch link and lag snubber (lever 0) there |
//!
//! Blade rigidities follow from Table 2's first cantilever frequencies
//! with `L = R − e_a` per case: `EI = (ω₁/(β₁L)²)² m L⁴`,
//! `GJ = (2ω₁/π)² I_p L²`.

use crate::blade::{Blade, ModeCounts};
use crate::error::{Error, Result};
use crate::retention::{params, HingeKind, PartKind, Retention};
use crate::retention::{FlapSnubber, Flexstrap, Hinge, LagDamper, LagSnubber, PitchLink, RootSprings};
use crate::rotor::Rotor;

/// Rotor radius of all cases (m).
pub const RADIUS: f64 = 6.096;
/// Attachment (= hinge offset) of Cases I and III (m).
pub const E_I: f64 = 1.6383;
/// Attachment (= hinge offset) of Case II (m).
pub const E_II: f64 = 0.3048;
/// Damper offset `ε_ξ` (m).
pub const EPS_XI: f64 = 0.1270;
/// Pitch horn arm `e_θ` (m).
pub const E_THETA: f64 = 0.1715;
/// Snubber offset `h` (m).
pub const H: f64 = 0.0508;
/// Control spring `k_c` (N/m).
pub const K_C: f64 = 0.1749e7;
/// Root torsional spring `k_θ` (N·m/rad), Cases I and II.
pub const K_THETA: f64 = 0.3804e5;
/// Lag snubber `k_sξ` (N/m).
pub const K_SXI: f64 = 0.1751e6;
/// Flap snubber `k_sβ` (N/m), Cases I and III.
pub const K_SBETA: f64 = 0.1833e8;
/// Lag damper `C_ξ` (N·s/m).
pub const C_XI: f64 = 0.1500e6;
/// Case I linear springs and angular springs.
pub const K_Y_I: f64 = 0.67900e6;
/// Case I vertical spring (N/m).
pub const K_Z_I: f64 = 0.4730e6;
/// Case I lag spring (N·m/rad).
pub const K_XI_I: f64 = 0.5020e6;
/// Case I flap spring (N·m/rad).
pub const K_BETA_I: f64 = 0.3160e6;
/// Case III flexstrap lag rigidity `EI_zz,f` (N·m²).
pub const EI_LAG_F: f64 = 0.1850e6;
/// Case III flexstrap flap rigidity `EI_yy,f` (N·m²).
pub const EI_FLAP_F: f64 = 0.6200e5;
/// Case III flexstrap torsional rigidity `GJ_f` (N·m²).
pub const GJ_F: f64 = 0.6232e5;
/// The rotor speed at which Case I simulates Case III (rpm).
pub const RPM: f64 = 286.0;

/// Table 2 blade properties: `(ν, I_zz, I_yy, ω_ξ1, ω_β1, ω_φ1)`.
pub fn table2(case_ii: bool) -> (f64, f64, f64, f64, f64, f64) {
    if case_ii {
        (11.36, 0.1401, 0.6671e-2, 37.1, 8.1, 180.2)
    } else {
        (14.34, 0.1768, 0.8421e-2, 33.1, 7.2, 160.4)
    }
}

/// Table 2's tabulated cantilever frequencies (rad/s), modes 1-5:
/// `(lag, flap, torsion)`.
pub fn table2_frequencies(case_ii: bool) -> ([f64; 5], [f64; 5], [f64; 5]) {
    if case_ii {
        ([37.1, 232.7, 651.9, 1277.1, 2111.1], [8.1, 50.7, 142.1, 278.5, 460.3], [180.2, 540.6, 900.9, 1261.3, 1621.7])
    } else {
        ([33.1, 207.2, 580.1, 1136.7, 1879.0], [7.2, 45.2, 126.5, 247.8, 409.7], [160.4, 481.1, 801.9, 1122.7, 1443.4])
    }
}

/// The blade of a case (`"II"` or any other), Table 2.
pub fn blade(case_ii: bool, modes: ModeCounts) -> Result<Blade> {
    let (nu, izz, iyy, wl, wf, wt) = table2(case_ii);
    let e = if case_ii { E_II } else { E_I };
    Blade::from_frequencies(RADIUS, e, nu, iyy, izz, wl, wf, wt, vec![], modes)
}

/// Names accepted by [`case`].
pub const CASES: [&str; 4] = ["I", "II", "III", "I-special"];

/// The retention of a case, Table 1.
pub fn retention(name: &str) -> Result<Retention> {
    let mut r = Retention::free();
    let inf = f64::INFINITY;
    match name {
        "I" | "II" => {
            let (e, ky, kz, kxi, kb, ksb) = if name == "I" {
                (E_I, K_Y_I, K_Z_I, K_XI_I, K_BETA_I, K_SBETA)
            } else {
                (E_II, inf, inf, 0.0, 0.0, 0.0)
            };
            r.add(
                None,
                PartKind::RootSprings(RootSprings { k_y: ky, k_z: kz, k_xi: kxi, k_beta: kb, k_theta: K_THETA }),
            )?;
            common(&mut r, e, ksb, 0.0)?;
        }
        "III" => {
            r.add(
                None,
                PartKind::Flexstrap(Flexstrap {
                    length_f: E_I,
                    ei_lag_f: EI_LAG_F,
                    ei_flap_f: EI_FLAP_F,
                    gj_f: GJ_F,
                    ea: f64::INFINITY,
                }),
            )?;
            common(&mut r, E_I, K_SBETA, 0.0)?;
        }
        "I-special" => {
            let xh = -E_I;
            r.add(None, PartKind::Hinge(Hinge { at: xh, kind: HingeKind::Both }))?;
            r.add(None, PartKind::PitchLink(PitchLink { k_c: K_C, e_theta: E_THETA, delta3_deg: 0.0, hinge: xh }))?;
            r.add(None, PartKind::LagSnubber(LagSnubber { k_sxi: K_SXI, lever: 0.0, h: H, hinge: xh, c: 0.0 }))?;
        }
        _ => {
            return Err(Error::UnknownName { what: "paper case".into(), name: name.into(), expected: CASES.join(", ") })
        }
    }
    Ok(r)
}

/// The cases Table 1 lists.
pub const TABLE1_CASES: [&str; 3] = ["I", "II", "III"];

/// Table 1's base values of a case (SI; `∞` is rigid), in the order of its
/// parts: the attachment `e`, then every parameter of [`retention`] except
/// the placements (`lever`, `hinge`) and the study variable `delta3_deg`,
/// each once.
pub fn table1(name: &str) -> Result<Vec<(&'static str, f64)>> {
    if !TABLE1_CASES.contains(&name) {
        return Err(Error::UnknownName {
            what: "Table 1 case".into(),
            name: name.into(),
            expected: TABLE1_CASES.join(", "),
        });
    }
    let mut out = vec![("e", if name == "II" { E_II } else { E_I })];
    for part in retention(name)?.parts() {
        for (n, v) in params(&part.kind) {
            let table1 = part.kind.element().shares(n) && !matches!(n, "lever" | "hinge" | "delta3_deg");
            if table1 && out.iter().all(|(m, _)| *m != n) {
                out.push((n, v));
            }
        }
    }
    Ok(out)
}

fn common(r: &mut Retention, e: f64, k_sbeta: f64, hinge: f64) -> Result<()> {
    r.add(None, PartKind::PitchLink(PitchLink { k_c: K_C, e_theta: E_THETA, delta3_deg: 0.0, hinge }))?;
    r.add(None, PartKind::LagSnubber(LagSnubber { k_sxi: K_SXI, lever: e, h: H, hinge, c: 0.0 }))?;
    r.add(None, PartKind::FlapSnubber(FlapSnubber { k_sbeta, lever: e, h: H, hinge, c: 0.0 }))?;
    r.add(None, PartKind::LagDamper(LagDamper { c_xi: C_XI, eps_xi: EPS_XI, k: 0.0, loss_factor: 0.0 }))?;
    Ok(())
}

/// A paper case as a [`Rotor`], with Table 1 parameters overridden by name.
pub fn case(name: &str, modes: ModeCounts, overrides: &[(&str, f64)]) -> Result<Rotor> {
    let ret = retention(name)?.with_params(overrides)?;
    Ok(Rotor::new(blade(name == "II", modes)?, ret))
}
