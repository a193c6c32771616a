"""A bearingless design study end to end, through the API and the command
line (the shipped bearingless example, docs/bearingless-example.md):
tables a person reads, "did you mean" for a misspelt keyword, the hub's
mass with the root hardware, the default lag damping element, and the
``sensitivities`` and ``solve-for`` subcommands.

References this project did not write:

- the hub's added mass is the blade's ``m (R - e_a)`` (a uniform blade,
  the file's numbers) plus the cuff's point mass, by hand;
- each derivative the CLI prints is checked against a fourth-order central
  difference of the solve through the public API (any numerical-analysis
  text: its error is ``O(h⁴)``);
- ``solve-for``'s value is checked by solving the rotor again with it.
"""

import csv
import json
import re
import subprocess
import sys

import numpy as np
import pytest

import rotormodes as rm
from rotormodes.ground_resonance import lag_damping_parameter


def _file(tmp_path):
    f = tmp_path / "bearingless.toml"
    f.write_text(rm.io.example_text("bearingless"))
    return str(f)


def _cli(*args, check=True):
    p = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", *args], capture_output=True, text=True, timeout=300
    )
    if check:
        assert p.returncode == 0, p.stderr
    return p


@pytest.fixture(scope="module")
def rotor():
    return rm.io.load_example("bearingless")


def _mode_rows(table):
    return [ln for ln in table.splitlines() if re.match(r"^\s*\d+  ", ln)]


def test_modes_table_defaults_to_the_converged_modes(rotor):
    m = rotor.modes(rpm=400.0)
    n_conv = int(np.argmin(m.converged)) if not m.converged.all() else len(m)
    assert 0 < n_conv < len(m)  # the example has modes beyond the basis
    t = m.table()
    rows = _mode_rows(t)
    assert len(rows) == n_conv and not any(r.endswith("*") for r in rows)
    assert f"{len(m) - n_conv} mode(s) above the basis's highest retained frequency" in t
    full = _mode_rows(m.table(all_modes=True))
    assert len(full) == len(m) and full[-1].endswith("*")
    assert len(_mode_rows(m.table(n_modes=3))) == 3
    # Long names ("torsion 3 (torsion 48%, flap 45%, lag 7%)") keep the
    # columns aligned: every row's numbers end where the header's do.
    header = t.splitlines()[1]
    assert max(len(k) for k in m.labels[:n_conv]) > 10
    for r in rows:
        assert len(r) == len(header), (r, header)
    assert repr(m) == t


def test_sensitivities_table_takes_n_modes(rotor):
    s = rotor.sensitivities(400.0, ["k_c", "snubber_damper.k"])
    rows = _mode_rows(s.table(n_modes=2))
    assert len(rows) == 4 and rows[0].split()[1:3] == ["lag", "1"]
    n_conv = int(np.argmin(s.converged)) if not s.converged.all() else len(s.kind)
    default = s.table()
    assert len(_mode_rows(default)) == 2 * n_conv
    assert n_conv < len(s.kind) and "not shown" in default
    assert len(_mode_rows(s.table(all_modes=True))) == 2 * len(s.kind)
    widths = {len(r) for r in _mode_rows(default)}
    assert len(widths) == 1, widths
    with pytest.raises(rm.InputError, match="n_modes"):
        s.table(n_modes=0)


def test_a_misspelt_keyword_answers_did_you_mean(rotor):
    cases = [
        (lambda: rotor.modes(rmp=300.0), "Rotor.modes", "rpm"),
        (lambda: rotor.modes(300.0, colective_deg=2.0), "Rotor.modes", "collective_deg"),
        (lambda: rotor.campbell([100.0, 200.0], n_mode=3), "Rotor.campbell", "n_modes"),
        (lambda: rotor.sensitivities(300.0, ["k_c"], methd="lagrange"), "", "method"),
        (lambda: rm.Blade.uniform(radius=1.0, atachment=0.0), "Blade.uniform", "attachment"),
        (
            lambda: rm.GroundResonance(rotor, 4, rm.ground_resonance.EXAMPLE_HUB, blade_mode=2),
            "GroundResonance",
            "blade_modes",
        ),
    ]
    for call, where, right in cases:
        with pytest.raises(TypeError, match=rf"did you mean `{right}`\?") as e:
            call()
        assert where in str(e.value)
    # nothing near: Python's own message, unchanged
    with pytest.raises(TypeError, match="unexpected keyword argument 'zzz'$"):
        rotor.modes(300.0, zzz=1.0)
    # the methods keep their signatures and docs
    import inspect

    assert "rpm" in inspect.signature(rm.Rotor.modes).parameters
    assert rm.Rotor.modes.__doc__


def test_unknown_parameter_lists_what_exists_nearest_first(rotor):
    with pytest.raises(rm.InputError) as e:
        rotor.sweep("flexbeam.ei_lg", [1.0, 2.0], rpm=300.0)
    listed = str(e.value).split("nearest first): ")[1].split(", ")
    assert set(listed) >= set(rotor.retention.params) and listed[0].startswith("flexbeam.")


def test_hub_masses_include_the_cuff(rotor):
    # The file: a uniform blade of 7 kg/m from e_a = 0.8 m to R = 5 m and a
    # 4 kg cuff; the flexbeam has no mass. By hand: 29.4 + 4 = 33.4 kg.
    per_blade = 7.0 * (5.0 - 0.8) + 4.0
    hub = dict(m_x=300.0, m_y=250.0, k_x=1.0e6, k_y=0.8e6, c_x=0.0, c_y=0.0)
    gr = rm.GroundResonance(rotor, 4, hub)
    np.testing.assert_allclose(gr.hub_masses, (300 + 4 * per_blade, 250 + 4 * per_blade))
    assert gr.blade_model(300.0)["blade_mass"] == pytest.approx(per_blade)
    np.testing.assert_allclose(
        gr.hub_frequencies, np.sqrt(np.array([1.0e6, 0.8e6]) / np.array(gr.hub_masses))
    )


def test_default_lag_damping_element():
    b = rm.io.load_example("bearingless")
    assert lag_damping_parameter(b)[0] == "snubber_damper.c"
    assert "N·s/m" == lag_damping_parameter(b)[2]
    assert lag_damping_parameter(rm.paper.case("II"))[0] == "c_xi"  # Table 1's name
    with pytest.raises(rm.InputError, match="no lag damping element"):
        lag_damping_parameter(rm.Rotor(b.blade, rm.Retention.clamped()))


HUB = dict(m_x=300.0, m_y=300.0, k_x=5.0e4, k_y=5.0e4, c_x=500.0, c_y=500.0)


def test_cli_study_end_to_end(tmp_path):
    """The study of docs/bearingless-example.md from the command line: the
    modes, the sensitivities, a retention value solved for, and the lag
    damping the hub needs, each against the API or an independent check."""
    f = _file(tmp_path)
    rotor = rm.load(f)
    # modes: the converged ones by default, --all for every one
    out = _cli("modes", f).stdout
    m = rotor.modes(rpm=400.0, collective_deg=6.0)
    assert out == m.table()
    assert len(_mode_rows(_cli("modes", f, "--all").stdout)) == len(m)

    # sensitivities: JSON equals the API and a central difference
    names = ["snubber_damper.k", "pitch_link.k_c"]
    data = json.loads(_cli("sensitivities", f, "--param", ",".join(names), "--json").stdout)
    s = rotor.sensitivities(400.0, names, collective_deg=6.0)
    assert data["parameters"] == names and data["rpm"] == 400.0
    assert data["kind"] == s.kind[: len(data["kind"])] and all(data["converged"])
    rows = {(r["mode"], r["parameter"]): r for r in data["rows"]}
    for i in range(len(data["kind"])):
        for j, p in enumerate(names):
            assert rows[(i + 1, p)]["d_frequency"] == pytest.approx(s.d_frequency[i, j], rel=1e-12)
    p0 = rotor.retention.params["snubber_damper.k"]
    h = 3e-4 * p0

    def lag1(value):
        return (
            rotor.with_params(**{"snubber_damper.k": value})
            .modes(rpm=400.0, collective_deg=6.0)
            .frequency[0]
        )

    fd = (-lag1(p0 + 2 * h) + 8 * lag1(p0 + h) - 8 * lag1(p0 - h) + lag1(p0 - 2 * h)) / (12 * h)
    assert rows[(1, "snubber_damper.k")]["d_frequency"] == pytest.approx(fd, rel=1e-6)
    text = _cli("sensitivities", f, "--param", "snubber_damper.k", "--n-modes", "2").stdout
    assert len(_mode_rows(text)) == 2 and "lag 1" in text
    path = tmp_path / "s.csv"
    _cli("sensitivities", f, "--param", "snubber_damper.k", "--param", "k_c", "--csv", str(path))
    table = list(csv.DictReader(path.open()))
    assert len(table) == 2 * len(data["kind"]) and table[0]["parameter"] == "snubber_damper.k"

    # solve-for: the snubber rate that puts lag 1 at 0.7/rev, checked by a solve
    out = json.loads(
        _cli(
            "solve-for",
            f,
            "--param",
            "snubber_damper.k",
            "--mode",
            "lag 1",
            "--per-rev",
            "0.7",
            "--bounds",
            "1e5:5e5",
            "--json",
        ).stdout
    )
    k = out["value"]
    again = rotor.with_params(**{"snubber_damper.k": k}).modes(rpm=400.0, collective_deg=6.0)
    i = again.kind.index("lag 1")
    assert again.frequency[i] / (400.0 * np.pi / 30.0) == pytest.approx(0.7, rel=1e-9)
    text = _cli(
        "solve-for",
        f,
        "--param",
        "snubber_damper.k",
        "--damping-ratio",
        "0.03",
        "--bounds",
        "1e5:5e5",
        "--rpm",
        "400",
    ).stdout
    assert text.startswith("snubber_damper.k = ") and "damping_ratio 0.03" in text
    path = tmp_path / "f.csv"
    _cli(
        "solve-for",
        f,
        "--param",
        "snubber_damper.k",
        "--frequency",
        "29.0",
        "--bounds",
        "1e5:5e5",
        "--csv",
        str(path),
    )
    (row,) = csv.DictReader(path.open())
    assert float(row["achieved"]) == pytest.approx(29.0, rel=1e-9)

    # bad input: one line, exit 2
    bad = _cli("sensitivities", f, "--param", "flexbeam.ei_lg", check=False)
    assert bad.returncode == 2 and "nearest first" in bad.stderr and "Traceback" not in bad.stderr
    bad = _cli("solve-for", f, "--param", "k_c", "--frequency", "1", "--bounds", "1", check=False)
    assert bad.returncode == 2 and "LO:HI" in bad.stderr


def test_required_damping_defaults_to_the_lag_element(tmp_path):
    """``--required-damping`` without a value on the bearingless rotor
    varies its in-plane snubber-damper and says so, in N·s/m at its point;
    the value found leaves the least damped mode at the margin (checked by
    the Coleman diagram just above and below it)."""
    f = tmp_path / "bare.toml"
    bare = rm.io.load_example("bearingless").with_params(
        **{"snubber_damper.c": 0.0, "snubber_damper.loss_factor": 0.0}
    )
    rm.save(bare, f)
    hub = tmp_path / "hub.toml"
    hub.write_text("[hub]\n" + "".join(f"{k} = {v!r}\n" for k, v in HUB.items()))
    args = ["ground-resonance", str(f), "--blades", "4", "--hub", str(hub), "--rpm", "200:450:11"]
    out = _cli(*args, "--required-damping", "--json").stdout
    need = json.loads(out)["required_damping"]
    assert need["parameter"] == "snubber_damper.c" and need["unit"] == "N·s/m"
    assert "point damper `snubber_damper`" in need["element"]
    text = _cli(*args, "--required-damping").stdout
    assert f"snubber_damper.c = {need['value']:.6g} N·s/m" in text
    assert f"M_x = {300 + 4 * 33.4:.1f} kg" in text  # the cuff counted

    def worst(c):
        gr = rm.GroundResonance(bare.with_params(**{"snubber_damper.c": c}), 4, HUB)
        return gr.coleman(np.linspace(200.0, 450.0, 11)).damping_ratio.min()

    assert worst(0.0) < 0.0
    assert worst(1.02 * need["value"]) >= 0.0 > worst(0.9 * need["value"])


def _uniform(e, ei):
    return rm.Blade.uniform(
        radius=5.0,
        attachment=e,
        mass=10.0,
        i_yy=1e-4,
        i_zz=1e-3,
        ei_flap=ei,
        ei_lag=10 * ei,
        gj=1e3 * ei,
    )


def test_equivalent_hinges_give_back_an_articulated_blades_offset():
    """A uniform blade hinged in flap and lag at e = 0.3 m: for a rigid
    blade ``ν_β² = 1 + 3e/(2(R−e))`` and ``ν_ζ² = 3e/(2(R−e))`` exactly
    (Coleman & Feingold, NACA Report 1351, ``ν² = e S_b/I_b`` with a uniform
    blade's ``S_b``, ``I_b``), so the offsets come back as e; the elastic
    blade's error falls with its stiffness (about as 1/EI)."""
    e = 0.3
    ret = rm.Retention().hinge(at=0.0, kind="both").pitch_link(k_c=1e9, e_theta=0.2)
    errors = []
    for ei in (1e8, 1e10):
        h = rm.Rotor(_uniform(e, ei), ret).equivalent_hinges(rpm=300.0)
        errors.append(max(abs(h["flap_offset"] - e), abs(h["lag_offset"] - e)) / e)
        nu2 = 1 + 1.5 * e / (5.0 - e)
        assert h["flap_per_rev"] ** 2 == pytest.approx(nu2, rel=10 * errors[-1] + 1e-12)
    assert errors[1] < 1e-5 and errors[1] < errors[0] / 30, errors


def test_equivalent_springs_give_back_a_hinge_springs_rates():
    """A uniform blade on flap and lag springs at the rotor axis (e = 0):
    ``ν_β² = 1 + K_β/(I_b Ω²)``, ``ν_ζ² = K_ζ/(I_b Ω²)``, ``I_b = mR³/3``
    (a rigid blade, the same references), so the springs come back."""
    kb, kz = 2.0e5, 5.0e5
    inf = float("inf")
    ret = (
        rm.Retention()
        .root_springs(k_y=inf, k_z=inf, k_xi=kz, k_beta=kb)
        .pitch_link(k_c=1e9, e_theta=0.2)
    )
    h = rm.Rotor(_uniform(0.0, 1e10), ret).equivalent_hinges(rpm=300.0)
    assert h["inertia"] == pytest.approx(10.0 * 5.0**3 / 3, rel=1e-12)
    assert h["flap_spring"] == pytest.approx(kb, rel=1e-4)
    assert h["lag_spring"] == pytest.approx(kz, rel=1e-4)


def test_equivalent_hinges_of_the_bearingless_rotor(rotor):
    # The inversion of the uniform-blade relations, by hand, from the solve's
    # own per-rev frequencies.
    h = rotor.equivalent_hinges(rpm=400.0)
    m = rotor.modes(rpm=400.0)
    nb = m.per_rev[m.kind.index("flap 1")]
    nz = m.per_rev[m.kind.index("lag 1")]
    assert (h["flap_per_rev"], h["lag_per_rev"]) == pytest.approx((nb, nz), rel=1e-12)
    assert h["flap_offset"] == pytest.approx(10 * (nb**2 - 1) / (2 * nb**2 + 1), rel=1e-12)
    assert h["lag_offset"] == pytest.approx(10 * nz**2 / (2 * nz**2 + 3), rel=1e-12)
    assert 0.0 < h["flap_offset"] < h["lag_offset"] < 5.0
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.equivalent_hinges(rpm=0.0)


def test_coleman_warns_where_a_blade_modes_real_shape_leaves_much_out(rotor):
    """The Coleman diagram keeps what each blade mode's real shape leaves
    out of its complex mode at every speed (the blade model's own
    ``imag_fraction`` there) and warns, naming the speed, where it passes
    0.01."""
    gr = rm.GroundResonance(rotor, 4, HUB)
    rpm = np.linspace(100.0, 450.0, 8)
    import warnings

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        c = gr.coleman(rpm)
    for i, r in enumerate(rpm):
        model = gr.blade_model(r, count=len(c.blade_kind))
        np.testing.assert_array_equal(c.left_out[i], model["imag_fraction"])
    worst = c.left_out.max()
    assert (worst > 0.01) == bool(c.warnings)
    assert [str(w.message) for w in caught if "real shape" in str(w.message)] == c.warnings
    for w in caught:
        assert w.filename == __file__  # attributed to the caller's line


def test_cli_sweeps_and_differentiates_tables(tmp_path):
    """Tabulated properties as parameters from the command line
    (docs/theory.md §8, "Table scales"): a sweep over the flexbeam's lag
    rigidity scale against the flexbeam built with its table multiplied by
    hand, and the sensitivities and ``solve-for`` of the blade's scales
    against a central difference and a re-solve."""
    f = _file(tmp_path)
    rotor = rm.load(f)
    values = [0.5, 1.0, 2.0]
    data = json.loads(
        _cli(
            "sweep",
            f,
            "--param",
            "flexbeam.ei_lag_scale",
            "--values",
            ",".join(map(str, values)),
            "--n-modes",
            "3",
            "--json",
        ).stdout
    )
    assert data["parameter"] == "flexbeam.ei_lag_scale" and data["values"] == values
    text = rm.io.example_text("bearingless")
    table = "ei_lag = [1.6e5, 1.2e5, 1.0e5]"
    assert table in text
    for i, v in enumerate(values):
        new = f"ei_lag = [{1.6e5 * v!r}, {1.2e5 * v!r}, {1.0e5 * v!r}]"
        by_hand = rm.Rotor.from_toml(text.replace(table, new))
        m = by_hand.modes(rpm=400.0, collective_deg=6.0)
        for j, kind in enumerate(data["kind"]):
            k = m.kind.index(kind)
            assert data["frequency_rad_s"][i][j] == pytest.approx(m.frequency[k], rel=1e-10)
            assert data["damping_ratio"][i][j] == pytest.approx(m.damping_ratio[k], abs=1e-12)
    # A stiffer lag flexbeam raises the lag mode.
    lag = data["kind"].index("lag 1")
    assert data["frequency_rad_s"][0][lag] < data["frequency_rad_s"][2][lag]

    names = ["blade.ei_lag_scale", "blade.mass_scale", "flexbeam.ei_lag_scale"]
    s = json.loads(_cli("sensitivities", f, "--param", ",".join(names), "--json").stdout)
    rows = {(r["mode"], r["parameter"]): r for r in s["rows"]}
    for p in names:
        h = 1e-4

        def lag1(value, p=p):
            m = rotor.with_params(**{p: value}).modes(rpm=400.0, collective_deg=6.0)
            return m.frequency[m.kind.index("lag 1")]

        fd = (-lag1(1 + 2 * h) + 8 * lag1(1 + h) - 8 * lag1(1 - h) + lag1(1 - 2 * h)) / (12 * h)
        assert rows[(1, p)]["d_frequency"] == pytest.approx(fd, rel=1e-6), p
    out = json.loads(
        _cli(
            "solve-for",
            f,
            "--param",
            "blade.ei_lag_scale",
            "--mode",
            "lag 1",
            "--frequency",
            "28.6",
            "--bounds",
            "0.5:3",
            "--json",
        ).stdout
    )
    again = rotor.with_params(**{"blade.ei_lag_scale": out["value"]}).modes(
        rpm=400.0, collective_deg=6.0
    )
    assert again.frequency[again.kind.index("lag 1")] == pytest.approx(28.6, rel=1e-9)
    # A sweep over a blade scale: each point the blade rebuilt with it.
    data = json.loads(
        _cli("sweep", f, "--param", "blade.ei_lag_scale", "--values", "0.8,1.25", "--json").stdout
    )
    for i, v in enumerate(data["values"]):
        m = rotor.with_params(**{"blade.ei_lag_scale": v}).modes(rpm=400.0, collective_deg=6.0)
        k = m.kind.index("lag 1")
        j = data["kind"].index("lag 1")
        assert data["frequency_rad_s"][i][j] == pytest.approx(m.frequency[k], rel=1e-10)
    # Every name a study takes, with its value and unit.
    assert rotor.params["blade.ei_lag_scale"] == 1.0 and rotor.params["flexbeam.gj_scale"] == 1.0
    assert rotor.param_units["blade.mass_scale"] == "1"
    assert set(rotor.retention.params) < set(rotor.params)
    bad = _cli("sweep", f, "--param", "blade.ei_lag_scal", "--values", "1,2", check=False)
    assert bad.returncode == 2 and "blade.ei_lag_scale" in bad.stderr


def test_coleman_keeps_both_modes_of_a_flap_lag_veer(rotor):
    """Through the flap-lag veer near 245 rpm (docs/theory.md §7, "Blade
    modes"): the lowest two blade modes exchange character (flap 1 is the
    lower below the veer, lag 1 above), and both are kept on both sides,
    at one speed and over a Coleman diagram's range wherever it starts; they
    carry the blade's in-plane first moment below 3/rev, so nothing warns."""
    import warnings

    gr = rm.GroundResonance(rotor, 4, HUB)
    below, above = gr.blade_model(240.0), gr.blade_model(250.0)
    assert below["kind"][:2] == ["flap 1", "lag 1"] and above["kind"][:2] == ["lag 1", "flap 1"]
    assert min(below["represented"], above["represented"]) > 0.99
    # the first moment the pair shares at 240 rpm is the lag mode's alone far
    # from the veer (4.83 at 450 rpm), within 1 %
    assert np.hypot(*below["s_t"][:2]) == pytest.approx(gr.blade_model(450.0)["s_t"][0], rel=1e-2)
    for start in (200.0, 250.0):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            c = gr.coleman(np.arange(start, 451.0, 10.0))
        assert "regressing lag" in c.labels and "regressing flap 1" in c.labels
        assert c.represented.min() > 0.99
        assert not [w for w in caught if "raise blade_modes" in str(w.message)]
