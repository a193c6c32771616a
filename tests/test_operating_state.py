"""A rotor's stored operating point (``with_operating``, an input file's
``[operating]``, a BModes deck's pitch and precone) is the default of every
entry point: each call that does not give ``collective_deg``/``coning_deg``
(or ``rpm`` where it is optional) solves there, and a value given overrides
it (docs/theory.md §6, "Operating point").

The reference of each check is the same entry point called with the
operating point spelled out; a second check shows that the stored state
matters (the answer at zero collective and coning differs), so none of
these can pass by ignoring it.
"""

import contextlib
import io
import warnings

import numpy as np
import pytest

import rotormodes as rm

RPM, COLLECTIVE, CONING = 286.0, 10.0, 3.0
HUB = {"m_x": 800.0, "m_y": 800.0, "k_x": 2.0e6, "k_y": 2.0e6, "c_x": 2.0e4, "c_y": 2.0e4}


@pytest.fixture(scope="module")
def stored():
    """Paper Case II (a coned, pitched rotor changes every family) with a
    stored operating point."""
    return rm.paper.case("II").with_operating(rpm=RPM, collective_deg=COLLECTIVE, coning_deg=CONING)


@pytest.fixture(scope="module")
def bare():
    return rm.paper.case("II")


def _quiet(f, *a, **k):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return f(*a, **k)


def test_modes_use_the_stored_collective_and_coning(stored, bare):
    m = stored.modes(rpm=RPM)
    ref = bare.modes(rpm=RPM, collective_deg=COLLECTIVE, coning_deg=CONING)
    np.testing.assert_array_equal(m.frequency, ref.frequency)
    np.testing.assert_array_equal(m.damping_ratio, ref.damping_ratio)
    assert (m.collective_deg, m.coning_deg) == pytest.approx((COLLECTIVE, CONING))
    flat = bare.modes(rpm=RPM)
    i = m.kind.index("lag 1")
    assert abs(m.frequency[i] / flat.frequency[flat.kind.index("lag 1")] - 1) > 1e-3
    # An override wins, argument by argument.
    over = stored.modes(rpm=RPM, coning_deg=0.0)
    ref = bare.modes(rpm=RPM, collective_deg=COLLECTIVE, coning_deg=0.0)
    np.testing.assert_array_equal(over.frequency, ref.frequency)


def test_table_header_states_the_operating_point(stored):
    head = stored.modes(rpm=RPM).table().splitlines()[0]
    assert "collective 10.00 deg" in head and "coning 3.00 deg" in head, head
    html = stored.modes(rpm=RPM)._repr_html_()
    assert "collective 10 deg, coning 3 deg" in html


def test_campbell_and_sweep(stored, bare):
    rpm = np.linspace(100.0, 300.0, 5)
    c = _quiet(stored.campbell, rpm, n_modes=5)
    ref = _quiet(
        bare.campbell,
        rpm,
        n_modes=5,
        collective_deg=COLLECTIVE,
        coning_deg=CONING,
        operating_rpm=RPM,
    )
    np.testing.assert_array_equal(c.frequency, ref.frequency)
    s = _quiet(stored.sweep, "k_c", [1e6, 2e6], n_modes=4)
    ref = _quiet(
        bare.sweep,
        "k_c",
        [1e6, 2e6],
        rpm=RPM,
        n_modes=4,
        collective_deg=COLLECTIVE,
        coning_deg=CONING,
    )
    np.testing.assert_array_equal(s.frequency, ref.frequency)
    flat = _quiet(bare.sweep, "k_c", [1e6, 2e6], rpm=RPM, n_modes=4)
    assert not np.array_equal(s.frequency, flat.frequency)


def test_batch_and_batch_divergence(stored, bare):
    b = stored.batch(RPM, {"k_c": [1e6, 2e6]}, n_modes=4)
    ref = bare.batch(
        RPM, {"k_c": [1e6, 2e6]}, n_modes=4, collective_deg=COLLECTIVE, coning_deg=CONING
    )
    np.testing.assert_array_equal(b["frequency"], ref["frequency"])
    d = stored.batch_divergence({"k_y": [1e5, 2e5]})
    ref = bare.batch_divergence({"k_y": [1e5, 2e5]}, collective_deg=COLLECTIVE, coning_deg=CONING)
    np.testing.assert_array_equal(d, ref)


def test_sensitivities_and_solve_for(stored, bare):
    s = _quiet(stored.sensitivities, RPM, ["k_c", "delta3_deg"])
    ref = _quiet(
        bare.sensitivities,
        RPM,
        ["k_c", "delta3_deg"],
        collective_deg=COLLECTIVE,
        coning_deg=CONING,
    )
    np.testing.assert_array_equal(s.d_frequency, ref.d_frequency)
    assert (s.collective_deg, s.coning_deg) == (COLLECTIVE, CONING)
    got = stored.solve_for("c_xi", mode="lag 1", damping_ratio=0.1, rpm=RPM, bounds=(1e4, 4e5))
    ref = bare.solve_for(
        "c_xi",
        mode="lag 1",
        damping_ratio=0.1,
        rpm=RPM,
        bounds=(1e4, 4e5),
        collective_deg=COLLECTIVE,
        coning_deg=CONING,
    )
    assert got.value == ref.value


def test_couplings_divergence_and_root_quantities(stored, bare):
    kw = {"collective_deg": COLLECTIVE, "coning_deg": CONING}
    r = stored.with_params(delta3_deg=-30.0)
    rb = bare.with_params(delta3_deg=-30.0)
    assert r.effective_delta3_ratio(RPM) == rb.effective_delta3_ratio(RPM, **kw)
    assert stored.effective_alpha2_ratio(RPM) == bare.effective_alpha2_ratio(RPM, **kw)
    assert stored.divergence() == bare.divergence(**kw)
    assert stored.divergence_rpm() == bare.divergence_rpm(**kw)
    np.testing.assert_array_equal(
        stored.convergence([(3, 3, 1), (4, 4, 2)], RPM),
        bare.convergence([(3, 3, 1), (4, 4, 2)], RPM, **kw),
    )
    # rpm=None takes the stored speed.
    np.testing.assert_array_equal(stored.root_stiffness(), bare.root_stiffness(RPM))
    assert stored.restraint_ratios() == bare.restraint_ratios(RPM)


def test_ground_resonance(stored, bare):
    gr = rm.GroundResonance(stored, 4, HUB)
    ref = rm.GroundResonance(bare, 4, HUB, collective_deg=COLLECTIVE, coning_deg=CONING)
    np.testing.assert_array_equal(gr.modes(RPM).frequency, ref.modes(RPM).frequency)
    flat = rm.GroundResonance(bare, 4, HUB)
    assert not np.array_equal(gr.modes(RPM).frequency, flat.modes(RPM).frequency)


def test_input_file_and_cli(stored, tmp_path):
    from rotormodes.cli import main

    path = tmp_path / "case.toml"
    rm.save(stored, path)
    back = rm.load(path)
    np.testing.assert_array_equal(back.modes(rpm=RPM).frequency, stored.modes(rpm=RPM).frequency)
    buf = io.StringIO()
    with contextlib.redirect_stdout(buf):
        main(["modes", str(path)])
    assert "collective 10.00 deg, coning 3.00 deg" in buf.getvalue().splitlines()[0]


def test_cli_campbell_and_sweep_use_the_files_operating_point(stored, tmp_path):
    """The CLI's campbell and sweep on a file with an ``[operating]`` table
    equal the same commands with the operating point spelled out, and
    differ from them at zero collective and coning."""
    import json

    from rotormodes.cli import main

    path = tmp_path / "case.toml"
    rm.save(stored, path)

    def run(*args):
        buf = io.StringIO()
        with contextlib.redirect_stdout(buf), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            main([*args, "--json"])
        return json.loads(buf.getvalue())

    for cmd in (
        ["campbell", str(path), "--rpm", "100:286:3"],
        ["sweep", str(path), "--param", "k_c", "--values", "1e5,1e6"],
    ):
        implicit = run(*cmd)
        spelled = run(*cmd, "--collective-deg", "10", "--coning-deg", "3")
        flat = run(*cmd, "--collective-deg", "0", "--coning-deg", "0")
        assert implicit["frequency_rad_s"] == spelled["frequency_rad_s"], cmd[0]
        assert implicit["frequency_rad_s"] != flat["frequency_rad_s"], cmd[0]
