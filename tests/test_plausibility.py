"""Values orders of magnitude outside what rotor blades have warn, once and
in one line, naming the field and the usual range; real blades of any size
(1-300 m radius, the NREL 5-MW deck pybmodes ships, the paper's cases) do
not."""

import warnings

import numpy as np
import pytest

import rotormodes as rm

# A wind-turbine-like blade scaled from the NREL 5-MW (Jonkman et al. 2009,
# NREL/TP-500-38060: R = 63 m, 17,740 kg over 61.5 m, root EI ~1.8e10 N·m²,
# 12.1 rpm) by geometric similarity: mass per length ∝ R², stiffness ∝ R⁴,
# speed ∝ 1/R (the same frequencies per rev and tip speed at any size).
M63, EI63, GJ63, RPM63 = 17740.0 / 61.5, 1.8e10, 5.6e9, 12.1


def scaled(radius, **over):
    k = radius / 63.0
    kw = dict(
        radius=radius,
        attachment=0.025 * radius,
        mass=M63 * k**2,
        i_yy=0.5 * M63 * k**4,
        i_zz=5.0 * M63 * k**4,
        ei_flap=EI63 * k**4,
        ei_lag=2 * EI63 * k**4,
        gj=GJ63 * k**4,
    )
    return rm.Blade.uniform(**{**kw, **over})


def quiet(f):
    with warnings.catch_warnings():
        warnings.simplefilter("error", rm.PlausibilityWarning)
        return f()


@pytest.mark.parametrize("radius", [1.0, 3.0, 10.0, 30.0, 63.0, 100.0, 300.0])
def test_wind_turbine_blades_of_1_to_300_m_do_not_warn(radius):
    blade = quiet(lambda: scaled(radius))
    quiet(lambda: rm.Rotor(blade).modes(rpm=RPM63 * 63.0 / radius))


def test_real_decks_and_the_paper_cases_do_not_warn():
    for name in rm.paper.CASES:
        rotor = quiet(lambda name=name: rm.load(rm.io.example_path(name)))
        quiet(lambda rotor=rotor: rotor.campbell(np.linspace(0, 400, 5), n_modes=3))
    pybmodes = pytest.importorskip("pybmodes", reason="pybmodes (its decks) is not installed")
    from test_formats import ED_5MW, NREL5MW

    assert pybmodes
    rotor = quiet(lambda: rm.Rotor.from_bmodes(NREL5MW, ignore=("axial_stff",)))
    quiet(lambda: rotor.modes(rpm=rotor.operating["rpm"]))
    quiet(
        lambda: rm.Blade.from_elastodyn(
            ED_5MW,
            gj=1e9,
            i_yy=10.0,
            i_zz=100.0,
            ignore=("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)"),
        )
    )


@pytest.mark.parametrize(
    "over, field, usual",
    [
        (dict(mass=1e4, radius=6.096, attachment=0.3), "mass", (1e-3 * 6.096**2, 100 * 6.096**2)),
        (dict(radius=5500.0, attachment=10.0, mass=1e5), "radius", (0.01, 1000.0)),
        (dict(ei_flap=1e20), "ei_flap", (1e-5, 1e15)),
        (dict(gj=1e-9), "gj", (1e-5, 1e15)),
    ],
)
def test_a_value_far_outside_warns_naming_the_field_and_range(over, field, usual):
    over = dict(over)
    radius = over.pop("radius", 10.0)
    with pytest.warns(rm.PlausibilityWarning) as w:
        scaled(radius, **over)
    mine = [x for x in w if x.message.field == field]
    assert len(mine) == 1, [str(x.message) for x in w]
    msg = mine[0].message
    assert "\n" not in str(msg) and str(msg).startswith(f"`{field}` = ")
    assert "rotor blades" in str(msg)
    np.testing.assert_allclose(msg.usual, usual, rtol=1e-4)
    assert isinstance(msg, UserWarning) and msg.unit in str(msg)


def test_a_tip_faster_than_three_times_sound_warns_naming_rpm():
    rotor = rm.paper.case("II")  # radius 6.096 m: 1,000 m/s at 1,566.5 rpm
    quiet(lambda: rotor.modes(rpm=1500.0))
    with pytest.warns(rm.PlausibilityWarning, match=r"^`rpm` = 20000 rpm \(a tip speed of") as w:
        rotor.modes(rpm=2e4)
    assert w[0].message.field == "rpm" and w[0].message.usual[1] == pytest.approx(1566.5, abs=0.1)
    for call in (
        lambda: rotor.campbell([0.0, 2e4], n_modes=2),
        lambda: rotor.batch([286.0, 2e4], n_modes=2),
        lambda: rotor.sweep("rpm", [286.0, 2e4], n_modes=2),
        lambda: rotor.with_operating(rpm=2e4),
    ):
        with pytest.warns(rm.PlausibilityWarning, match="`rpm`"):
            call()


def test_the_warning_can_be_silenced_or_made_an_error():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        warnings.filterwarnings("ignore", category=rm.PlausibilityWarning)
        scaled(10.0, mass=1e6)
    with warnings.catch_warnings():
        warnings.simplefilter("error", rm.PlausibilityWarning)
        with pytest.raises(rm.PlausibilityWarning):
            scaled(10.0, mass=1e6)


def test_files_warn_when_read_and_pickles_do_not(tmp_path):
    import pickle

    with pytest.warns(rm.PlausibilityWarning, match="`radius`"):
        blade = scaled(5500.0)
    rotor = rm.Rotor(blade)
    rm.save(rotor, tmp_path / "big.toml")
    with pytest.warns(rm.PlausibilityWarning, match="`radius`") as w:
        rm.load(tmp_path / "big.toml")
    # Named on the file, attributed to the line that read it.
    assert all(str(x.message).startswith(f"{tmp_path / 'big.toml'}: `") for x in w)
    assert {x.filename for x in w} == {__file__}
    quiet(lambda: pickle.loads(pickle.dumps(rotor)))


def test_the_documented_filter_silences_it():
    import pathlib
    import re

    doc = pathlib.Path(__file__).resolve().parents[1] / "docs" / "input-format.md"
    text = doc.read_text()
    block = re.findall(r"```python\n(.*?)```", text[text.index("## Plausibility") :], re.S)[0]
    with warnings.catch_warnings(record=True) as seen:
        warnings.simplefilter("always")
        exec(block, {})
        scaled(10.0, mass=1e6)
    assert [w for w in seen if issubclass(w.category, rm.PlausibilityWarning)] == []


def test_a_deck_that_warns_names_its_file(tmp_path):
    pytest.importorskip("pybmodes", reason="pybmodes (its decks) is not installed")
    from test_formats import deck_copy

    bmi = deck_copy(
        tmp_path, edit_bmi=lambda s: s.replace("1.0       sec_mass_mult", "1e6 sec_mass_mult")
    )
    with pytest.warns(rm.PlausibilityWarning, match="uniform_blade_sec_props.dat: `mass`") as w:
        rm.Blade.from_bmodes(bmi, ignore=("axial_stff",))
    assert w[0].filename == __file__
