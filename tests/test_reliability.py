"""Bad input at every public entry point, and property tests."""

import math
import os

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import rotormodes as rm

# Hypothesis examples per property: CI's count, more on demand
# (ROTORMODES_HYPOTHESIS_EXAMPLES; docs/developing.md).
EXAMPLES = int(os.environ.get("ROTORMODES_HYPOTHESIS_EXAMPLES", "30"))

NAN, INF = math.nan, math.inf
BLADE = dict(
    radius=6.0, attachment=0.5, mass=10.0, i_yy=0.01, i_zz=0.1, ei_flap=2e5, ei_lag=2e6, gj=5e4
)
FREQ = dict(
    radius=6.0,
    attachment=0.5,
    mass=10.0,
    i_yy=0.01,
    i_zz=0.1,
    lag_rad_s=30.0,
    flap_rad_s=7.0,
    torsion_rad_s=150.0,
)
TAB = dict(
    radius=6.0,
    attachment=1.0,
    span=[0.0, 2.0, 5.0],
    mass=[10.0] * 3,
    i_yy=[0.01] * 3,
    i_zz=[0.1] * 3,
    ei_flap=[2e5] * 3,
    ei_lag=[2e6] * 3,
    gj=[5e4] * 3,
)


def rotor():
    return rm.paper.case("II")


# (callable, expected exception, text the message must contain)
BAD = [
    *[
        (lambda k=k, v=v: rm.Blade.uniform(**{**BLADE, k: v}), rm.InputError, k)
        for k in BLADE
        for v in (NAN, INF, -1.0)
    ],
    *[
        (lambda k=k: rm.Blade.uniform(**{**BLADE, k: 0.0}), rm.InputError, k)
        for k in ("radius", "mass", "ei_flap", "ei_lag", "gj")
    ],
    *[(lambda k=k: rm.Blade.uniform(**{**BLADE, k: "x"}), rm.InputTypeError, k) for k in BLADE],
    *[
        (lambda k=k, v=v: rm.Blade.from_frequencies(**{**FREQ, k: v}), rm.InputError, k)
        for k in FREQ
        for v in (NAN, -1.0)
    ],
    *[
        (lambda k=k: rm.Blade(**{**TAB, k: TAB[k][:2]}), rm.InputError, k)
        for k in ("mass", "i_yy", "i_zz", "ei_flap", "ei_lag", "gj")
    ],
    *[(lambda k=k: rm.Blade(**{**TAB, k: []}), rm.InputError, k) for k in ("span", "mass")],
    *[
        (lambda k=k: rm.Blade(**{**TAB, k: [1.0, NAN, 1.0]}), rm.InputError, k)
        for k in ("span", "mass", "gj")
    ],
    (lambda: rm.Blade(**{**TAB, "span": "abc"}), rm.InputTypeError, "span"),
    (lambda: rm.Blade(**{**TAB, "twist_deg": [0.0, 1.0]}), rm.InputError, "twist_deg"),
    (lambda: rm.Blade.uniform(**BLADE, modes=(4, 4)), rm.InputError, "modes"),
    (lambda: rm.Blade.uniform(**BLADE, modes=(4, 0, 2)), rm.InputError, "modes.flap"),
    (lambda: rm.Blade.uniform(**BLADE, modes=(4, 4.5, 2)), rm.InputTypeError, "modes.flap"),
    (lambda: rm.Blade.uniform(**BLADE, point_masses=[(3.0, -1.0)]), rm.InputError, "point_masses"),
    (lambda: rm.Blade.uniform(**BLADE, point_masses=[(99.0, 1.0)]), rm.InputError, "point_masses"),
    (lambda: rm.Blade.uniform(**BLADE, point_masses=[(1.0,)]), rm.InputError, "point_masses"),
    (lambda: rotor().modes(rpm=NAN), rm.InputError, "rpm"),
    (lambda: rotor().modes(rpm=-5.0), rm.InputError, "rpm"),
    (lambda: rotor().modes(rpm="fast"), rm.InputTypeError, "rpm"),
    (lambda: rotor().modes(rpm=286, coning_deg=95.0), rm.InputError, "coning_deg"),
    (lambda: rotor().modes(rpm=286, collective_deg=INF), rm.InputError, "collective_deg"),
    (lambda: rotor().campbell([0.0, NAN]), rm.InputError, "rpm"),
    (lambda: rotor().campbell([0.0, 100.0], n_modes=500), rm.InputError, "n_modes"),
    (lambda: rotor().sweep("k_c", [1e5, NAN], rpm=286), rm.InputError, "k_c"),
    (lambda: rotor().sweep("nope", [1.0], rpm=286), rm.InputError, "nope"),
    (lambda: rotor().with_params(k_c=-1.0), rm.InputError, "k_c"),
    (lambda: rotor().with_params(k_c="x"), rm.InputTypeError, "k_c"),
    (lambda: rotor().with_modes((1, 2)), rm.InputError, "modes"),
    (lambda: rotor().batch(286.0, {"k_c": [1e5, INF * 0]}), rm.InputError, "k_c"),
    (lambda: rotor().modes(rpm=286).shape([0.0, 99.0]), rm.InputError, "s[1]"),
    (lambda: rotor().modes(rpm=286).shape([NAN]), rm.InputError, "s[0]"),
    (lambda: rm.Rotor.from_toml("[blade]\nradius = 1"), rm.InputError, "attachment"),
    (lambda: rm.Retention().point(at=(0, 0, 0), direction=(0, 1, 0), k=NAN), rm.InputError, "k"),
    (lambda: rm.Retention().angular("xi", k=-1.0), rm.InputError, "angular.k"),
    (lambda: rm.Retention().root_springs(k_y=NAN), rm.InputError, "k_y"),
    (lambda: rm.Retention().root_stiffness(-np.eye(5)), rm.InputError, "semi-definite"),
    (lambda: rm.Retention().root_stiffness([[NAN] * 5] * 5), rm.InputError, "K[0][0]"),
    (
        lambda: rm.Retention().flexstrap(length=0.0, ei_lag=1, ei_flap=1, gj=1),
        rm.InputError,
        "`flexstrap.length`",  # the argument as the caller spelt it
    ),
    (lambda: rm.Retention().pitch_link(k_c=1e6, e_theta=0.0), rm.InputError, "e_theta"),
    (lambda: rm.Retention().lag_snubber(k_sxi=1e5, lever=NAN, h=0.05), rm.InputError, "lever"),
    (lambda: rm.Retention().flap_snubber(k_sbeta=-1, lever=0.3, h=0.05), rm.InputError, "k_sbeta"),
    (lambda: rm.Retention().lag_damper(c_xi=NAN, eps_xi=0.1), rm.InputError, "c_xi"),
    (lambda: rm.Retention().hinge(at=NAN), rm.InputError, "hinge.at"),
    (
        lambda: (
            rm.Retention()
            .point(at=(0, 0, 0), direction=(0, 1, 0), name="a")
            .angular("xi", name="a")
        ),
        rm.InputError,
        "name",
    ),
    (lambda: rm.paper.case("I", k_y=NAN), rm.InputError, "k_y"),
    (lambda: rm.paper.case("I", modes=(0, 4, 2)), rm.InputError, "modes"),
]


@pytest.mark.parametrize("call, exc, needle", BAD, ids=[f"bad{i}" for i in range(len(BAD))])
def test_every_entry_point_rejects_bad_input(call, exc, needle):
    with pytest.raises(exc) as info:
        call()
    assert needle in str(info.value), str(info.value)
    assert isinstance(info.value, ValueError if exc is rm.InputError else TypeError)


@settings(max_examples=EXAMPLES * 4 // 3, deadline=None)
@given(
    radius=st.floats(1.0, 20.0),
    frac=st.floats(0.0, 0.5),
    mass=st.floats(0.5, 200.0),
    ei=st.floats(1e3, 1e9),
    ratio=st.floats(1.0, 50.0),
    gj=st.floats(1e2, 1e7),
    rpm=st.floats(0.0, 600.0),
    cone=st.floats(0.0, 10.0),
)
def test_valid_blades_always_solve(radius, frac, mass, ei, ratio, gj, rpm, cone):
    blade = rm.Blade.uniform(
        radius=radius,
        attachment=frac * radius,
        mass=mass,
        i_yy=0.01,
        i_zz=0.2,
        ei_flap=ei,
        ei_lag=ei * ratio,
        gj=gj,
        modes=(3, 3, 2),
    )
    m = rm.Rotor(blade).modes(rpm=rpm, coning_deg=cone, check=True)
    assert m.residual <= 1e-8
    assert np.all(np.isfinite(m.frequency)) and np.all(m.frequency > 0)
    assert np.all(np.abs(m.damping_ratio) < 1e-8)  # conservative: gyroscopic only


@settings(max_examples=EXAMPLES, deadline=None)
@given(k=st.floats(1e-3, 1e12), rpm=st.floats(0.0, 400.0))
def test_stiffness_range_is_correct_or_a_clear_error(k, rpm):
    # Stiffnesses from 1e-3 to 1e12 on every root spring of Case I.
    r = rm.paper.case("I", k_y=k, k_z=k, k_xi=k, k_beta=k, k_theta=k)
    try:
        m = r.modes(rpm=rpm, check=True)
    except rm.SolverError as e:
        assert "condition" in str(e)
        return
    assert m.residual <= 1e-8 and np.all(np.isfinite(m.frequency))


def test_speeds_past_divergence_and_large_bases():
    # Up to 3x the divergence speed: the divergent lag root is reported as a
    # positive real root, never as noise; 60 modes per family still solve.
    r = rm.paper.case("I", k_y=0.679e6 / 4)
    d = r.divergence_rpm()
    for f in (1.5, 2.0, 3.0):
        m = r.modes(rpm=f * d, check=True)
        assert m.real_roots.max() > 0
    big = rm.paper.case("II", modes=(60, 60, 60)).modes(rpm=286, check=True)
    ref = rm.paper.case("II", modes=(30, 30, 20)).modes(rpm=286)
    np.testing.assert_allclose(big.frequency[:6], ref.frequency[:6], rtol=1e-5)
    assert big.condition > 1e3


def test_element_order_and_determinism():
    a = rm.paper.case("I").modes(rpm=286)
    b = rm.paper.case("I").modes(rpm=286)
    np.testing.assert_array_equal(a.eigenvalues, b.eigenvalues)
