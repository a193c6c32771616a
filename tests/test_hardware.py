"""Root hardware mass in the Python API and the input file, the worked
bearingless example (docs/bearingless-example.md) and its shipped TOML."""

import math
import pathlib
import re
import subprocess
import sys

import pytest

import rotormodes as rm

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _rigid_blade():
    # Uniform blade made rigid (rigidities 1e11): its rigid-body modes only.
    return rm.Blade.uniform(
        radius=6.0, attachment=1.0, mass=10.0, i_yy=1e-6, i_zz=1e-6,
        ei_flap=1e11, ei_lag=1e11, gj=1e11,
    )  # fmt: skip


def test_hinged_rigid_blade_with_cuff_mass_matches_johnson():
    # W. Johnson, Helicopter Theory (1980), ch. 9 (rigid flap and lag): a
    # rigid blade on a hinge at radius e flaps at ν² = 1 + eS/I and lags at
    # ν² = eS/I, S and I the first and second mass moments about the hinge
    # of all that is outboard of it (blade and cuff mass), pitch held.
    ell, xh, mh = 0.6, -0.3, 15.0
    e, rh = 1.0 - ell, 1.0 + xh
    r = rm.Retention().hinge(at=-ell).angular("phi", k=math.inf).mass(at=(xh, 0.0, 0.0), mass=mh)
    m = rm.Rotor(_rigid_blade(), r).modes(rpm=300)
    s = 10.0 * ((6.0 - e) ** 2 - (1.0 - e) ** 2) / 2 + mh * (rh - e)
    i = 10.0 * ((6.0 - e) ** 3 - (1.0 - e) ** 3) / 3 + mh * (rh - e) ** 2
    om = 300 * math.pi / 30
    assert m.frequency[m.kind.index("flap 1")] == pytest.approx(
        om * math.sqrt(1 + e * s / i), rel=1e-6
    )
    assert m.frequency[m.kind.index("lag 1")] == pytest.approx(om * math.sqrt(e * s / i), rel=1e-6)


def test_mass_part_parameters_and_toml_round_trip():
    r = (
        rm.Retention()
        .hinge(at=-0.5)
        .mass(at=(-0.2, 0.01, -0.03), mass=4.0, inertia=(0.1, 0.2, 0.3), name="cuff")
    )
    p = r.params
    assert (p["cuff.x"], p["cuff.mass"], p["cuff.i_zz"]) == (-0.2, 4.0, 0.3)
    text = r.to_toml()
    assert 'type = "mass"' in text
    back = rm.Retention.from_toml(text)
    assert back.to_toml() == text
    assert r.with_params(**{"cuff.mass": 6.0}).params["cuff.mass"] == 6.0
    # Without inertia it defaults to zero, in the builder and the file.
    assert rm.Retention().mass(at=(0, 0, 0), mass=1.0).params["mass.i_xx"] == 0.0
    t = rm.Retention.from_toml('[[retention]]\ntype = "mass"\nat = [0.0, 0.0, 0.0]\nmass = 2.0\n')
    assert t.params["mass.i_yy"] == 0.0


@pytest.mark.parametrize(
    "kw, field",
    [
        (dict(mass=-1.0), "cuff.mass"),
        (dict(mass=1.0, inertia=(0.1, -0.2, 0.0)), "cuff.i_yy"),
        (dict(mass=1.0, inertia=(0.1, 0.2, math.nan)), "cuff.i_zz"),
    ],
)
def test_negative_mass_or_inertia_is_an_input_error_naming_the_field(kw, field):
    with pytest.raises(rm.InputError, match=re.escape(field)):
        rm.Retention().mass(at=(0.0, 0.0, 0.0), name="cuff", **kw)


def test_shipped_bearingless_example_loads_and_solves():
    rotor = rm.load(rm.io.example_path("bearingless"))
    assert rotor.retention.part_names == [
        "flexbeam",
        "cuff",
        "pitch_link",
        "snubber_damper",
        "snubber_flap",
    ]
    m = rotor.modes(rpm=400, collective_deg=6)
    lag = m.kind.index("lag 1")
    assert m.is_stable and 0 < m.frequency[lag] < 400 * math.pi / 30
    assert m.damping_ratio[lag] > 0.02
    out = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", "example", "bearingless"],
        capture_output=True, text=True, timeout=120, check=True,
    ).stdout  # fmt: skip
    assert out == rm.io.example_text("bearingless")


def test_bearingless_doc_python_blocks_run():
    path = ROOT / "docs" / "bearingless-example.md"
    blocks = re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.S)
    assert len(blocks) >= 3
    for code in blocks:
        exec(compile(code, str(path), "exec"), {"print": lambda *a, **k: None})
