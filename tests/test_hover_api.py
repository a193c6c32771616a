"""The hover API (docs/hover.md): inputs and their errors, the TOML table,
the sweeps, the plot, the CLI and the sensitivities' wrapper."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.cli import main

INF = float("inf")


def articulated():
    blade = rm.Blade.uniform(
        radius=6.0,
        attachment=0.3,
        mass=8.0,
        i_yy=0.001,
        i_zz=0.02,
        ei_flap=2e5,
        ei_lag=2e6,
        gj=5e4,
        modes=(3, 3, 2),
    )
    ret = (
        rm.Retention()
        .hinge(at=0.0, kind="both")
        .pitch_link(k_c=1e6, e_theta=0.2, delta3_deg=15.0)
        .lag_damper(c_xi=2e5, eps_xi=0.1)
    )
    return rm.Rotor(blade, ret)


def test_aerodynamics_inputs_and_errors():
    a = rm.Aerodynamics(chord=0.3)
    assert (a.blades, a.chord, a.lift_slope, a.drag_coefficient, a.air_density, a.root_cutout) == (
        4,
        0.3,
        5.73,
        0.01,
        1.225,
        None,
    )
    t = rm.Aerodynamics(blades=3, chord=[[0.0, 0.4], [5.7, 0.2]], root_cutout=1.0)
    assert t.chord.shape == (2, 2)
    with pytest.raises(rm.InputError) as e:
        rm.Aerodynamics(chord=-0.3)
    assert e.value.field == "aerodynamics.chord"
    with pytest.raises(rm.InputError, match="aerodynamics.blades"):
        rm.Aerodynamics(blades=0, chord=0.3)
    with pytest.raises(rm.InputTypeError):
        rm.Aerodynamics(blades=True, chord=0.3)
    with pytest.raises(rm.InputError, match="increasing"):
        rm.Aerodynamics(chord=[[1.0, 0.4], [0.5, 0.2]])
    with pytest.raises(rm.InputError, match="lift_slope"):
        rm.Aerodynamics(chord=0.3, lift_slope=0.0)
    rotor = articulated()
    # The chord table must cover the lifting span; the cutout inside the blade.
    with pytest.raises(rm.InputError, match="aerodynamics.chord"):
        rotor.hover(
            rpm=300.0,
            collective_deg=5.0,
            aerodynamics=rm.Aerodynamics(chord=[[0.0, 0.4], [3.0, 0.3]]),
        )
    with pytest.raises(rm.InputError, match="root_cutout"):
        rotor.hover(
            rpm=300.0, collective_deg=5.0, aerodynamics=rm.Aerodynamics(chord=0.3, root_cutout=7.0)
        )
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.hover(rpm=0.0, collective_deg=5.0, aerodynamics=a)
    with pytest.raises(rm.InputTypeError):
        rotor.hover(rpm=300.0, collective_deg=5.0, aerodynamics="air")
    # Lock number and solidity: γ = ρacR⁴/I_β, σ = N_b c/(πR).
    assert math.isclose(a.solidity(rotor.blade), 4 * 0.3 / (math.pi * 6.0), rel_tol=1e-12)
    i_beta = 8.0 * 5.7**3 / 3
    assert math.isclose(
        a.lock_number(rotor.blade), 1.225 * 5.73 * 0.3 * 6.0**4 / i_beta, rel_tol=1e-12
    )


def test_toml_table_round_trip_and_errors():
    text = rm.io.example_text("bearingless")
    air = rm.Aerodynamics.from_toml(text)
    assert air is not None and air.blades == 4 and air.root_cutout == 1.0
    again = rm.Aerodynamics.from_toml(air.to_toml())
    assert again.to_toml() == air.to_toml()
    assert rm.Aerodynamics.from_toml(rm.io.example_text("II")) is None
    bad = text.replace("chord = 0.3", "chord = -0.3")
    with pytest.raises(rm.InputError) as e:
        rm.Rotor.from_toml(bad)
    assert e.value.field == "aerodynamics.chord" and e.value.line is not None
    with pytest.raises(rm.InputError, match="spam"):
        rm.Aerodynamics.from_toml(text.replace("air_density = 1.225", "spam = 1"))


def test_hover_result_and_sweeps(tmp_path):
    rotor = articulated()
    air = rm.Aerodynamics(chord=0.35)
    h = rotor.hover(rpm=300.0, collective_deg=8.0, aerodynamics=air)
    eq = h.equilibrium
    assert {"coning_deg", "lag_deg", "inflow", "thrust_coefficient"} <= set(eq)
    # Momentum theory: λ|λ| = C_T/2.
    assert math.isclose(eq["inflow"] ** 2, eq["thrust_coefficient"] / 2, rel_tol=1e-10)
    # δ3 = 15°, a stiff link: the steady pitch is about θ₀ − tan δ3 · β₀.
    assert abs(eq["pitch_deg"] - (8.0 - math.tan(math.radians(15.0)) * eq["root_flap_deg"])) < 0.05
    assert eq["lag_deg"] < 0.0 < eq["coning_deg"]
    assert len(h.frequency) == len(h.damping_ratio) == len(h.kind) == len(h.eigenvalues)
    assert np.allclose(h.frequency, np.abs(h.eigenvalues))
    assert "coning" in h.table() and h.is_stable
    s = rotor.hover_stability(
        rpm=300.0, collective_deg=np.linspace(0, 12, 7), aerodynamics=air, n_modes=4
    )
    assert s.frequency.shape == s.damping_ratio.shape == (7, 4)
    assert s.swept == "collective_deg" and np.allclose(s.collective_deg, np.linspace(0, 12, 7))
    # The point at 8° is the single solve.
    k = s.kind.index("lag 1")
    i = [j for j, n in enumerate(h.kind) if n == "lag 1"][0]
    s8 = rotor.hover_stability(rpm=300.0, collective_deg=[8.0], aerodynamics=air, n_modes=4)
    assert math.isclose(s8.damping_ratio[0, k], h.damping_ratio[i], rel_tol=1e-9)
    ax = s.plot(path=tmp_path / "lag.png")
    assert (tmp_path / "lag.png").stat().st_size > 1000 and ax is not None
    c = rotor.hover_campbell(
        rpm=[200.0, 250.0, 300.0], collective_deg=8.0, aerodynamics=air, n_modes=4
    )
    assert c.swept == "rpm" and c.frequency.shape == (3, 4)
    assert math.isclose(
        c.damping_ratio[-1, c.kind.index("lag 1")], h.damping_ratio[i], rel_tol=1e-9
    )


def test_hover_sensitivities_wrapper():
    """Rotor.hover_sensitivities against central differences of Rotor.hover
    (the Rust tests check every parameter kind; here the wrapper)."""
    rotor = articulated()
    air = rm.Aerodynamics(chord=0.35)
    with pytest.warns(UserWarning, match="central differences"):
        s = rotor.hover_sensitivities(
            rpm=300.0,
            collective_deg=8.0,
            aerodynamics=air,
            parameters=["c_xi", "delta3_deg", "drag_coefficient"],
        )
    assert isinstance(s, rm.Sensitivities) and s.d_damping_ratio.shape[1] == 3
    h = rotor.hover(rpm=300.0, collective_deg=8.0, aerodynamics=air)
    k = h.kind.index("lag 1")
    for j, (name, step) in enumerate((("c_xi", 20.0), ("delta3_deg", 1e-3))):
        up = rotor.with_params(**{name: s.values[j] + step}).hover(
            rpm=300.0, collective_deg=8.0, aerodynamics=air
        )
        dn = rotor.with_params(**{name: s.values[j] - step}).hover(
            rpm=300.0, collective_deg=8.0, aerodynamics=air
        )
        fd = (up.damping_ratio[k] - dn.damping_ratio[k]) / (2 * step)
        assert abs(s.d_damping_ratio[k, j] - fd) < 1e-5 * abs(fd) + 1e-12, (
            name,
            s.d_damping_ratio[k, j],
            fd,
        )
    up = rotor.hover(
        rpm=300.0, collective_deg=8.0, aerodynamics=air.with_params(drag_coefficient=0.0101)
    )
    dn = rotor.hover(
        rpm=300.0, collective_deg=8.0, aerodynamics=air.with_params(drag_coefficient=0.0099)
    )
    fd = (up.damping_ratio[k] - dn.damping_ratio[k]) / 2e-4
    assert abs(s.d_damping_ratio[k, 2] - fd) < 1e-4 * abs(fd)
    with pytest.raises(rm.InputError, match="hover sensitivity parameter"):
        rotor.hover_sensitivities(
            rpm=300.0, collective_deg=8.0, aerodynamics=air, parameters=["nope"]
        )


def test_cli_hover(tmp_path, capsys):
    path = rm.io.example_path("bearingless")
    png = tmp_path / "lag_damping.png"
    assert main(["hover", str(path), "--collective", "0:12:4", "--plot", str(png)]) == 0
    out = capsys.readouterr().out
    assert "collective" in out.lower() and png.stat().st_size > 1000
    assert main(["hover", str(path), "--collective", "0,6", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["collective_deg"] == [0.0, 6.0] and len(data["damping_ratio"]) == 2
    # A file without [aerodynamics]: a one-line error, exit 2.
    other = tmp_path / "ii.toml"
    other.write_text(rm.io.example_text("II"))
    assert main(["hover", str(other)]) == 2
    assert "aerodynamics" in capsys.readouterr().err


def test_the_stored_coning_is_the_default_precone():
    """A rotor that stores an operating state flies at its coning unless
    the call overrides it (as every in-vacuo entry point does)."""
    air = rm.Aerodynamics(blades=4, chord=0.3)
    plain = articulated()
    stored = plain.with_operating(rpm=300.0, collective_deg=0.0, coning_deg=3.0)
    a = stored.hover(rpm=300.0, collective_deg=6.0, aerodynamics=air)
    b = plain.hover(rpm=300.0, collective_deg=6.0, aerodynamics=air, precone_deg=3.0)
    c = plain.hover(rpm=300.0, collective_deg=6.0, aerodynamics=air)
    np.testing.assert_array_equal(a.eigenvalues, b.eigenvalues)
    assert a.equilibrium["coning_deg"] == b.equilibrium["coning_deg"]
    assert abs(a.equilibrium["coning_deg"] - c.equilibrium["coning_deg"]) > 1e-3
    over = stored.hover(rpm=300.0, collective_deg=6.0, aerodynamics=air, precone_deg=0.0)
    np.testing.assert_array_equal(over.eigenvalues, c.eigenvalues)
    s = stored.hover_stability(rpm=300.0, collective_deg=[6.0], aerodynamics=air)
    np.testing.assert_allclose(s.damping_ratio[0], a.damping_ratio[: s.damping_ratio.shape[1]])
