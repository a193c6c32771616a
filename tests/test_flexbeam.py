"""The flexbeam and parallel tension paths from Python (docs/theory.md §3,
"Flexbeam" and "Load paths")."""

import math
import subprocess
import sys

import numpy as np
import pytest
import scipy.linalg

import rotormodes as rm

T1 = rm.paper.TABLE1["III"]
E_A = T1["e"]
EI_LAG, EI_FLAP, GJ = T1["ei_lag_f"], T1["ei_flap_f"], T1["gj_f"]
RPM = 286.0


def case_iii(*tension_paths):
    """Case III's blade, pitch link, snubbers and damper, its strap replaced
    by the given tension paths."""
    r = rm.Retention()
    for add in tension_paths:
        r = add(r)
    return rm.paper.case("III").with_retention(_with_case_iii_rest(r))


def alone(*tension_paths):
    """Case III's blade on the given tension paths only."""
    r = rm.Retention()
    for add in tension_paths:
        r = add(r)
    return rm.paper.case("III").with_retention(r)


def _with_case_iii_rest(r):
    # The case's other parts, as Table 1 gives them (docs/theory.md §6).
    return (
        r.pitch_link(k_c=T1["k_c"], e_theta=T1["e_theta"])
        .lag_snubber(k_sxi=T1["k_sxi"], lever=E_A, h=T1["h"])
        .flap_snubber(k_sbeta=T1["k_sbeta"], lever=E_A, h=T1["h"])
        .lag_damper(c_xi=T1["c_xi"], eps_xi=T1["eps_xi"])
    )


def tension_beam(ei, length, t):
    """End stiffness of a massless beam clamped at its far end under tension
    t: the exact solution of EI u'''' - T u'' = 0 (e.g. Przemieniecki,
    Theory of Matrix Structural Analysis, §5.4, beam-column element)."""
    k = math.sqrt(t / ei)
    a = k * length
    d = a * math.sinh(a) - 2 * (math.cosh(a) - 1)
    return (
        ei * k**3 * math.sinh(a) / d,
        -ei * k**2 * (math.cosh(a) - 1) / d,
        ei * k * (a * math.cosh(a) - math.sinh(a)) / d,
    )


def t0_at(rotor, rpm):
    return (rpm * math.pi / 30) ** 2 * rotor.blade.matrices()["tension_root"]


def closed_form(paths, t0):
    """Root stiffness of uniform straps (ei_lag, ei_flap, share) at t0."""
    k = np.zeros((5, 5))
    for ei_l, ei_f, share in paths:
        for (a, b), ei in (((0, 1), ei_l), ((2, 3), ei_f)):
            k11, k12, k22 = tension_beam(ei, E_A, share * t0)
            k[a, a] += k11
            k[a, b] += k12
            k[b, a] += k12
            k[b, b] += k22
        k[4, 4] += GJ / E_A
    return k


def test_uniform_flexbeam_is_the_closed_form_strap():
    rotor = case_iii(
        lambda r: r.flexbeam(span=[0, 0.5, E_A], ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ)
    )
    strap = case_iii(lambda r: r.flexstrap(length=E_A, ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ))
    bare = alone(lambda r: r.flexbeam(span=[0, 0.5, E_A], ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ))
    for rpm in (0.0, 150.0, RPM, 400.0):
        k = bare.root_stiffness(rpm)
        want = closed_form([(EI_LAG, EI_FLAP, 1.0)], t0_at(rotor, rpm)) if rpm else None
        if want is not None:
            scale = np.sqrt(np.outer(np.diag(want), np.diag(want)))
            assert np.max(np.abs(k[:5, :5] - want) / scale) < 1e-10
        a = rotor.modes(rpm=rpm).frequency[:10]
        b = strap.modes(rpm=rpm).frequency[:10]
        np.testing.assert_allclose(a, b, rtol=1e-10)


def test_flexbeam_from_a_hub_radius_is_the_shorter_strap():
    """Clamped at a hub radius r_h > 0 a uniform flexbeam is the tension
    beam of length e_a - r_h (closed form above) and the flexstrap of that
    length, at rest and at speed (docs/theory.md §3, "Hub radius")."""
    hub = 0.3 * E_A
    beam = alone(
        lambda r: r.flexbeam(span=[hub, 0.7 * E_A, E_A], ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ)
    )
    strap = alone(lambda r: r.flexstrap(length=E_A - hub, ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ))
    for rpm in (0.0, 150.0, RPM):
        k = beam.root_stiffness(rpm)[:5, :5]
        t = t0_at(beam, rpm)
        want = np.zeros((5, 5))
        for (a, b), ei in (((0, 1), EI_LAG), ((2, 3), EI_FLAP)):
            if t > 0:
                k11, k12, k22 = tension_beam(ei, E_A - hub, t)
            else:
                ell = E_A - hub
                k11, k12, k22 = 12 * ei / ell**3, -6 * ei / ell**2, 4 * ei / ell
            want[a, a], want[a, b], want[b, a], want[b, b] = k11, k12, k12, k22
        want[4, 4] = GJ / (E_A - hub)
        scale = np.sqrt(np.outer(np.diag(want), np.diag(want)))
        assert np.max(np.abs(k - want) / scale) < 1e-9, rpm
        a = beam.modes(rpm=rpm).frequency[:8]
        b = strap.modes(rpm=rpm).frequency[:8]
        np.testing.assert_allclose(a, b, rtol=1e-9)


def fe_compliance(span, ei_lag, ei_flap, twist_deg, t, n_el):
    """End compliance over (v, v', w, w') of a hub-clamped tension beam by a
    plain cubic-Hermite FE model (Przemieniecki ch. 5 and 11: bending
    N''^T E N'', geometric T N'^T N'), E = R diag(EI_lag, EI_flap) R^T at the
    section pitch, solved for unit end loads."""
    length = span[-1]
    h = length / n_el
    xg, wg = np.polynomial.legendre.leggauss(4)
    n = 4 * (n_el + 1)
    k = np.zeros((n, n))
    for e in range(n_el):
        ke = np.zeros((8, 8))
        for xq, wq in zip(0.5 * (xg + 1), 0.5 * h * wg, strict=True):
            x = e * h + xq * h
            th = math.radians(np.interp(x, span, twist_deg))
            c, s = math.cos(th), math.sin(th)
            a, b = np.interp(x, span, ei_lag), np.interp(x, span, ei_flap)
            em = np.array(
                [[a * c * c + b * s * s, (a - b) * s * c], [(a - b) * s * c, a * s * s + b * c * c]]
            )
            d1 = np.array(
                [
                    (6 * xq**2 - 6 * xq) / h,
                    3 * xq**2 - 4 * xq + 1,
                    (6 * xq - 6 * xq**2) / h,
                    3 * xq**2 - 2 * xq,
                ]
            )
            d2 = np.array(
                [(12 * xq - 6) / h**2, (6 * xq - 4) / h, (6 - 12 * xq) / h**2, (6 * xq - 2) / h]
            )
            idx = [[(i // 2) * 4 + f * 2 + i % 2 for i in range(4)] for f in range(2)]
            for fa in range(2):
                for fb in range(2):
                    blk = em[fa, fb] * np.outer(d2, d2) + (t * np.outer(d1, d1) if fa == fb else 0)
                    ke[np.ix_(idx[fa], idx[fb])] += wq * blk
        g = np.arange(4 * e, 4 * e + 8)
        k[np.ix_(g, g)] += ke
    free = k[4:, 4:]
    loads = np.zeros((n - 4, 4))
    loads[-4:, :] = np.eye(4)
    x = scipy.linalg.solve(free, loads, assume_a="pos")
    return x[-4:, :]


@pytest.mark.parametrize("rpm", [0.0, RPM])
def test_tapered_twisted_flexbeam_against_a_numpy_fe_beam(rpm):
    # Taper and a built-in twist varying along the span (zero collective):
    # the condensed stiffness's inverse against the FE compliance,
    # Richardson-extrapolated from 40 and 80 elements (h^4 convergence).
    span = [0.0, 0.3 * E_A, 0.7 * E_A, E_A]
    ei_lag = [3.0e5, 2.2e5, 1.4e5, 1.0e5]
    ei_flap = [4.0e4, 2.5e4, 1.5e4, 1.2e4]
    twist = [0.0, 6.0, -4.0, 10.0]
    gj = [9.0e4, 7.0e4, 5.0e4, 4.0e4]
    rotor = alone(
        lambda r: r.flexbeam(span=span, ei_lag=ei_lag, ei_flap=ei_flap, gj=gj, twist_deg=twist)
    )
    t = t0_at(rotor, rpm)
    f1 = fe_compliance(span, ei_lag, ei_flap, twist, t, 40)
    f2 = fe_compliance(span, ei_lag, ei_flap, twist, t, 80)
    fe = (16 * f2 - f1) / 15
    k = rotor.root_stiffness(rpm)
    ours = np.linalg.inv(k[:4, :4])
    scale = np.sqrt(np.outer(np.diag(fe), np.diag(fe)))
    assert np.max(np.abs(ours - fe) / scale) < 1e-8
    # Torsion: 1/∫ds/GJ with GJ linear per interval, by scipy's quadrature.
    from scipy.integrate import quad

    comp = sum(
        quad(lambda x: 1 / np.interp(x, span, gj), a, b)[0]
        for a, b in zip(span[:-1], span[1:], strict=True)
    )
    assert k[4, 4] == pytest.approx(1 / comp, rel=1e-12)


def test_parallel_flexbeams_share_tension_by_axial_stiffness():
    # Paths in parallel stretch alike: tension in proportion to EA/l
    # (springs in parallel). EA ratio 3 -> shares 3/4 and 1/4.
    rotor = case_iii(
        lambda r: r.flexbeam(span=[0, E_A], ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ, ea=6e8).flexbeam(
            span=[0, E_A], ei_lag=0.5 * EI_LAG, ei_flap=2 * EI_FLAP, gj=GJ, ea=2e8
        )
    )
    paths = [(EI_LAG, EI_FLAP, 0.75), (0.5 * EI_LAG, 2 * EI_FLAP, 0.25)]
    for rpm in (150.0, RPM):
        ref = rotor.with_retention(
            _with_case_iii_rest(
                rm.Retention().root_stiffness(closed_form(paths, t0_at(rotor, rpm)))
            )
        )
        np.testing.assert_allclose(
            rotor.modes(rpm=rpm).frequency[:8], ref.modes(rpm=rpm).frequency[:8], rtol=1e-9
        )
    # Two identical flexstraps: T0/2 each, no longer T0 each.
    two = alone(
        lambda r: r.flexstrap(length=E_A, ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ).flexstrap(
            length=E_A, ei_lag=EI_LAG, ei_flap=EI_FLAP, gj=GJ
        )
    )
    k = two.root_stiffness(RPM)
    want = closed_form([(EI_LAG, EI_FLAP, 0.5)] * 2, t0_at(two, RPM))
    np.testing.assert_allclose(k, want, rtol=1e-10, atol=1e-12 * np.abs(want).max())


def test_flexbeam_errors_name_the_field():
    with pytest.raises(rm.InputError, match=r"flexbeam\.span\[0\]"):
        rm.Retention().flexbeam(span=[-0.1, E_A], ei_lag=1e5, ei_flap=1e4, gj=1e4)
    with pytest.raises(rm.InputError, match=r"flexbeam\.gj"):
        rm.Retention().flexbeam(span=[0, 1, E_A], ei_lag=1e5, ei_flap=1e4, gj=[1e4, 2e4])
    with pytest.raises(rm.InputError, match=r"flexbeam\.mass"):
        rm.Retention().flexbeam(span=[0, E_A], ei_lag=1e5, ei_flap=1e4, gj=1e4, mass=-3.0)
    with pytest.raises(rm.InputTypeError, match="span"):
        rm.Retention().flexbeam(span="x", ei_lag=1e5, ei_flap=1e4, gj=1e4)
    # The span must end at the blade's attachment e_a.
    with pytest.raises(rm.InputError, match=r"flexbeam\.span\[1\]"):
        case_iii(lambda r: r.flexbeam(span=[0, 1.5], ei_lag=1e5, ei_flap=1e4, gj=1e4)).modes(
            rpm=RPM
        )


def test_flexbeam_toml_round_trip():
    r = rm.Retention().flexbeam(
        span=[0, 0.8, E_A], ei_lag=[3e5, 2e5, 1.2e5], ei_flap=2e4, gj=5e4, twist_deg=4.0, ea=2e8
    )
    back = rm.Retention.from_toml(r.to_toml())
    assert back.to_toml() == r.to_toml()
    assert back.params["flexbeam.ea"] == 2e8 and back.params["flexbeam.twist_deg"] == 4.0


def test_input_format_flexbeam_example_parses():
    # The flexbeam block of docs/input-format.md reads and solves on a blade
    # whose attachment is its last station.
    import pathlib
    import re

    text = (pathlib.Path(__file__).parents[1] / "docs" / "input-format.md").read_text()
    block = next(
        b for b in re.findall(r"```toml\n(.*?)```", text, flags=re.S) if 'type = "flexbeam"' in b
    )
    r = rm.Retention.from_toml(block)
    assert r.part_names == ["flexbeam"]
    m = (
        rm.paper.case("III")
        .with_retention(_with_case_iii_rest(r))
        .modes(rpm=RPM, collective_deg=8.0)
    )
    assert np.all(m.frequency[:6] > 0)


def test_flexbeam_with_mass_from_python():
    """A flexbeam with mass (docs/theory.md §3, "Flexbeam with mass"),
    checked against an FE model of flexbeam + blade in tests/suite/flexbeam_mass.rs;
    here: the API, the input file and the energy balance of §5."""

    def beam(mass):
        return lambda r: r.flexbeam(
            span=[0, E_A],
            ei_lag=EI_LAG,
            ei_flap=EI_FLAP,
            gj=GJ,
            mass=mass,
            i_zz=0.01,
            modes=(3, 3, 1),
        )

    heavy, light = case_iii(beam([6.0, 4.0])), case_iii(beam(0.0))
    m = heavy.modes(rpm=RPM)
    assert m.vectors.shape[0] == heavy.blade.n_dof
    assert not np.allclose(m.frequency[:6], light.modes(rpm=RPM).frequency[:6], rtol=1e-4)
    again = rm.Rotor.from_toml(heavy.to_toml())
    np.testing.assert_allclose(again.modes(rpm=RPM).frequency, m.frequency, rtol=1e-12)
    # Energy method (first order in the damping): with a light damper the
    # predicted damping ratio, from the strain energy including the
    # flexbeam's own coordinates, matches the solved one.
    soft = heavy.with_retention(
        heavy.retention.with_params(**{"lag_damper.c_xi": 0.01 * T1["c_xi"]})
    )
    sm = soft.modes(rpm=RPM)
    e = sm.energy_by_part()
    np.testing.assert_allclose(e.strain.sum(axis=1), 1.0, atol=1e-12)
    lag = sm.kind.index("lag 1")
    assert e.strain[lag, e.parts.index("flexbeam")] > 0.0
    assert abs(e.predicted_damping_ratio[lag] / sm.damping_ratio[lag] - 1.0) < 1e-2
    # Sensitivities by differences of the solve (checked against the
    # analytic ones in tests/suite/flexbeam_mass.rs), said in a warning.
    with pytest.warns(UserWarning, match="central differences"):
        sens = heavy.sensitivities(rpm=RPM, parameters=["lag_damper.c_xi", "pitch_link.k_c"])
    assert any("central differences" in w for w in sens.warnings)
    assert np.isfinite(sens.d_frequency[:6]).all()


def test_bearingless_divergence_stops_at_the_string_limit(tmp_path):
    """A stiffening flexbeam has no divergence; the search says how far it
    looked (docs/theory.md §3, "Flexbeam"); the eigen-solve agrees."""
    rotor = rm.load(rm.io.example_path("bearingless"))
    d = rotor.divergence()
    assert d["rpm"] is None and d["searched_to_rpm"] > 2000.0
    m = rotor.modes(rpm=0.9 * d["searched_to_rpm"])
    assert len(m.divergent_roots) == 0
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "rotormodes.cli",
            "divergence",
            str(rm.io.example_path("bearingless")),
        ],
        capture_output=True,
        text=True,
        check=True,
    ).stdout
    assert "none up to" in out and "string" in out


def test_ground_resonance_takes_a_flexbeam_with_mass():
    """The flexbeam's mass moves with the hub and couples through its first
    moments (docs/theory.md §7; tested in tests/suite/flexbeam_mass.rs): a
    negligible mass gives the massless result, a real one changes it."""
    base = rm.load(rm.io.example_path("bearingless"))
    hub = dict(m_x=800.0, m_y=800.0, k_x=2.0e6, k_y=2.0e6, c_x=5e3, c_y=5e3)

    def regressing(mass):
        rotor = base.with_retention(base.retention.with_params(**{"flexbeam.mass": mass}))
        m = rm.GroundResonance(rotor, blades=4, hub=hub, blade_modes=1).modes(rpm=300)
        return m.frequency[m.kind.index("regressing lag")]

    bare, light, heavy = regressing(0.0), regressing(1e-9), regressing(4.0)
    assert abs(light / bare - 1.0) < 1e-6
    assert abs(heavy / bare - 1.0) > 1e-4
