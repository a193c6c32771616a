"""BModes decks and ElastoDyn blade files, side by side with pybmodes (PyPI
1.19.1, a finite-element port of NREL's BModes) on the decks it ships.

Frequencies are compared for the first six modes within 1e-3, each program
checked converged: ours by raising the mode counts, pybmodes' by running our
written deck with three times its element count. pybmodes ignores
``precone`` and ``bl_thp`` in 1.19.1 (see tests/test_peer_pybmodes.py), so
the comparisons use ``Blade.from_bmodes`` with a rotor at the deck's speed.
"""

import pathlib
import shutil

import numpy as np
import pytest

import rotormodes as rm

pybmodes = pytest.importorskip("pybmodes", reason="pybmodes (the peer program) is not installed")

from pybmodes_deck import pybmodes_frequencies, write_deck  # noqa: E402

PKG = pathlib.Path(pybmodes.__file__).parent / "_examples"
SAMPLES = PKG / "sample_inputs"
UNIFORM = SAMPLES / "01_uniform_blade" / "uniform_blade.bmi"
ROTATING = SAMPLES / "03_rotating_uniform_blade" / "rotating_blade.bmi"
NREL5MW = SAMPLES / "reference_turbines" / "01_nrel5mw_land" / "01_nrel5mw_land_blade.bmi"
ED_5MW = PKG / "reference_decks" / "nrel5mw_land" / "NRELOffshrBsline5MW_Onshore_ElastoDyn.dat"
ED_IEA34 = PKG / "reference_decks" / "iea34_land" / "IEA-3.4-130-RWT_Blade.dat"
AXIAL = ("axial_stff",)
SECTION_KEYS = ("span", "mass", "i_yy", "i_zz", "ei_flap", "ei_lag", "gj", "twist_deg")
HI = (16, 16, 10)


def ours(rotor_or_blade, rpm, modes):
    rotor = rotor_or_blade if isinstance(rotor_or_blade, rm.Rotor) else rm.Rotor(rotor_or_blade)
    return rotor.with_modes(modes).modes(rpm=rpm).frequency[:6]


def check_against_pybmodes(bmi, rpm, tmp_path, modes=(14, 14, 8), rotor=None, n_el=60):
    blade = rm.Blade.from_bmodes(bmi, modes=modes, ignore=AXIAL)
    rotor = rotor or rm.Rotor(blade)
    f = ours(rotor, rpm, modes)
    # Converged: more modes change nothing at this tolerance.
    np.testing.assert_allclose(ours(rotor, rpm, HI), f, rtol=2e-4)
    # The written deck is the same deck to pybmodes: at the shipped deck's
    # (evenly spaced) mesh it gives the shipped deck's frequencies.
    shipped = pybmodes_frequencies(bmi, 10)[0][:6]
    same = blade.to_bmodes(tmp_path / "same.bmi", rpm=rpm, n_el=20)
    np.testing.assert_allclose(pybmodes_frequencies(same, 10)[0][:6], shipped, rtol=1e-9)
    # pybmodes converged: n_el and 2 n_el elements agree.
    fine = [
        pybmodes_frequencies(blade.to_bmodes(tmp_path / f"f{n}.bmi", rpm=rpm, n_el=n), 10)[0][:6]
        for n in (n_el, 2 * n_el)
    ]
    np.testing.assert_allclose(fine[0], fine[1], rtol=3e-4)
    np.testing.assert_allclose(f, fine[1], rtol=1e-3)
    return f, fine[1]


@pytest.mark.peer
def test_uniform_sample_matches_pybmodes_and_the_closed_form(tmp_path):
    f, _ = check_against_pybmodes(UNIFORM, 0.0, tmp_path)
    # pybmodes' README for this deck: Euler-Bernoulli cantilever, ω = (β L)²
    # with β L = 1.87510, 4.69409 (flap; √(EI/mL⁴) = 1 rad/s).
    np.testing.assert_allclose(f[[0, 2]], [1.87510**2, 4.69409**2], rtol=2e-4)


@pytest.mark.peer
def test_rotating_sample_matches_pybmodes(tmp_path):
    rotor = rm.Rotor.from_bmodes(ROTATING, modes=(14, 14, 8), ignore=AXIAL)
    assert rotor.operating["rpm"] == pytest.approx(57.29578)
    check_against_pybmodes(ROTATING, rotor.operating["rpm"], tmp_path, rotor=rotor)


@pytest.mark.peer
def test_nrel5mw_blade_matches_pybmodes(tmp_path):
    # The shipped deck's 20 elements are not converged on this blade's
    # 49 stations (pybmodes moves by 1-3 % from 20 to 120 elements), so
    # the comparison is at 120 and 240 elements.
    check_against_pybmodes(NREL5MW, 12.1, tmp_path, modes=(14, 14, 8), n_el=120)


@pytest.mark.peer
def test_pinned_root_matches_pybmodes(tmp_path):
    text = ROTATING.read_text().replace("1         hub_conn:", "4         hub_conn:")
    deck = tmp_path / "pinned.bmi"
    deck.write_text(text)
    shutil.copy(ROTATING.with_name("rotating_blade_sec_props.dat"), tmp_path)
    rotor = rm.Rotor.from_bmodes(deck, modes=(14, 14, 8), ignore=AXIAL)
    f = rotor.modes(rpm=rotor.operating["rpm"]).frequency[:6]
    theirs = pybmodes_frequencies(deck, 10)[0]
    # A lag hinge without offset has no restoring moment: a zero root, which
    # pybmodes lists first and we count in n_zero_roots (a double root).
    assert theirs[0] < 1e-4 and rotor.modes(rpm=rotor.operating["rpm"]).n_zero_roots == 2
    np.testing.assert_allclose(f[:5], theirs[1:6], rtol=1e-3)
    # The rigid flap mode of a hinged blade without offset turns at Ω.
    assert f[0] == pytest.approx(6.0, rel=1e-6)


def test_deck_fields_reach_the_rotor():
    rotor = rm.Rotor.from_bmodes(NREL5MW, ignore=AXIAL)
    op = rotor.operating
    assert op["rpm"] == pytest.approx(12.1)
    assert op["coning_deg"] == pytest.approx(-2.5)
    assert op["collective_deg"] == 0.0
    b = rotor.blade
    assert (b.radius, b.attachment) == (63.0, 1.5)
    from pybmodes.io.sec_props import read_sec_props

    theirs = read_sec_props(NREL5MW.with_name("01_nrel5mw_land_blade_sec_props.dat"))
    s = b.sections
    np.testing.assert_allclose(s["span"], theirs.span_loc * 61.5)
    np.testing.assert_allclose(s["mass"], theirs.mass_den)
    np.testing.assert_allclose(s["ei_flap"], theirs.flp_stff)
    np.testing.assert_allclose(s["ei_lag"], theirs.edge_stff)
    np.testing.assert_allclose(s["gj"], theirs.tor_stff)
    np.testing.assert_allclose(s["i_yy"], theirs.flp_iner)
    np.testing.assert_allclose(s["twist_deg"], theirs.str_tw)


def test_round_trip_through_a_written_deck(tmp_path):
    blade = rm.Blade.from_bmodes(NREL5MW, ignore=AXIAL)
    back = rm.Blade.from_bmodes(blade.to_bmodes(tmp_path / "b.bmi"), ignore=AXIAL)
    for k, v in blade.sections.items():
        np.testing.assert_allclose(back.sections[k], v, rtol=1e-10, err_msg=k)
    assert (back.radius, back.attachment) == (blade.radius, blade.attachment)


def test_tip_mass_is_a_point_mass_at_the_tip(tmp_path):
    text = UNIFORM.read_text().replace("0.        tip_mass", "250.0     tip_mass")
    (tmp_path / "t.bmi").write_text(text)
    shutil.copy(UNIFORM.with_name("uniform_blade_sec_props.dat"), tmp_path)
    blade = rm.Blade.from_bmodes(tmp_path / "t.bmi", ignore=AXIAL)
    assert blade.total_mass == pytest.approx(100.0 * 31.623 + 250.0)
    # Written back as the deck's tip mass, read back the same.
    back = rm.Blade.from_bmodes(blade.to_bmodes(tmp_path / "back.bmi"))
    assert back.point_masses == blade.point_masses
    with pytest.raises(rm.InputError) as e:
        rm.Blade(
            **{k: v for k, v in blade.sections.items() if k in SECTION_KEYS},
            radius=blade.radius,
            attachment=blade.attachment,
            point_masses=[(10.0, 5.0)],
        ).to_bmodes(tmp_path / "mid.bmi")
    assert e.value.field == "point_masses"


@pytest.mark.peer
@pytest.mark.parametrize("source", [ED_5MW, ED_IEA34], ids=["nrel5mw-main", "iea34-blade"])
def test_elastodyn_blade_matches_pybmodes(source, tmp_path):
    from pybmodes.io.elastodyn_reader import read_elastodyn_blade, read_elastodyn_main

    kw = {}
    if source == ED_IEA34:
        # The IEA 3.4-MW RWT: TipRad 65.0 m, HubRad 2.0 m (its ElastoDyn main file).
        main = read_elastodyn_main(source.with_name("IEA-3.4-130-RWT_ElastoDyn.dat"))
        kw = dict(radius=main.tip_rad, attachment=main.hub_rad)
        ed = read_elastodyn_blade(source)
        radius, hub = main.tip_rad, main.hub_rad
    else:
        main = read_elastodyn_main(source)
        ed = read_elastodyn_blade(source.with_name("NRELOffshrBsline5MW_Blade.dat"))
        radius, hub = main.tip_rad, main.hub_rad
    n = len(ed.bl_fract)
    mass = ed.b_mass_den * ed.adj_bl_ms
    flap, edge = ed.flp_stff * ed.adj_fl_st, ed.edg_stff * ed.adj_ed_st
    gj, i_yy, i_zz = 0.2 * flap, 1e-3 * mass, 1e-2 * mass
    drop = ("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)")
    blade = rm.Blade.from_elastodyn(
        source, gj=gj, i_yy=i_yy, i_zz=i_zz, modes=(14, 14, 8), ignore=drop, **kw
    )
    assert (blade.radius, blade.attachment) == (radius, hub)
    s = blade.sections
    np.testing.assert_allclose(s["span"], ed.bl_fract * (radius - hub))
    np.testing.assert_allclose(s["mass"], mass)
    np.testing.assert_allclose(s["ei_flap"], flap)
    np.testing.assert_allclose(s["ei_lag"], edge)
    np.testing.assert_allclose(s["twist_deg"], ed.strc_twst)
    rpm = 10.0
    f = rm.Rotor(blade).modes(rpm=rpm).frequency[:6]
    np.testing.assert_allclose(ours(blade, rpm, HI), f, rtol=2e-4)
    bmi = write_deck(
        tmp_path,
        radius=radius,
        hub_rad=hub,
        rpm=rpm,
        span_frac=ed.bl_fract,
        twist_deg=ed.strc_twst,
        mass=mass,
        flp_iner=i_yy,
        edge_iner=i_zz,
        flp_stff=flap,
        edge_stff=edge,
        tor_stff=gj,
        n_el=240,  # pybmodes converged on these tables (1-3 % off at 20)
    )
    assert n == len(s["span"])
    np.testing.assert_allclose(f, pybmodes_frequencies(bmi, 10)[0][:6], rtol=1e-3)


# Bad input -------------------------------------------------------------------


def deck_copy(tmp_path, edit_sec=None, edit_bmi=None):
    bmi = tmp_path / "u.bmi"
    text = UNIFORM.read_text()
    bmi.write_text(edit_bmi(text) if edit_bmi else text)
    sec = UNIFORM.with_name("uniform_blade_sec_props.dat").read_text()
    (tmp_path / "uniform_blade_sec_props.dat").write_text(edit_sec(sec) if edit_sec else sec)
    return bmi


def raises(path, **kw):
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_bmodes(path, **{"ignore": AXIAL, **kw})
    return e.value


def test_missing_section_file(tmp_path):
    bmi = deck_copy(tmp_path)
    (tmp_path / "uniform_blade_sec_props.dat").unlink()
    e = raises(bmi)
    assert (e.file, e.field, e.line) == (str(bmi), "sec_props_file", 31)
    assert "uniform_blade_sec_props.dat" in str(e)


def test_truncated_table(tmp_path):
    bmi = deck_copy(tmp_path, edit_sec=lambda s: "\n".join(s.splitlines()[:6]))
    e = raises(bmi)
    assert e.field == "n_secs" and e.file.endswith("uniform_blade_sec_props.dat")
    assert e.line == 6 and "truncated" in str(e)


def test_truncated_main_file(tmp_path):
    bmi = deck_copy(tmp_path, edit_bmi=lambda s: "\n".join(s.splitlines()[:20]))
    e = raises(bmi)
    assert e.file == str(bmi) and e.field == "cm_axial" and e.line == 20


def test_non_increasing_station(tmp_path):
    bmi = deck_copy(tmp_path, edit_sec=lambda s: s.replace("\n1.0      0.0", "\n0.0      0.0"))
    e = raises(bmi)
    assert (e.field, e.line, e.value) == ("sec_loc", 7, "0.0")


def test_negative_mass(tmp_path):
    bmi = deck_copy(tmp_path, edit_sec=lambda s: s.replace("100.0", "-100.0", 1))
    e = raises(bmi)
    assert (e.field, e.line, e.value) == ("mass_den", 6, "-100.0")


def test_decks_are_read_whole_and_what_is_left_refused(tmp_path):
    # The axial stiffness is carried, not refused.
    assert np.all(rm.Blade.from_bmodes(UNIFORM).sections["ea"] == 1e10)
    bmi = deck_copy(
        tmp_path,
        edit_sec=lambda s: s.replace("0.0       0.0      0.0\n", "0.002     0.0      0.0\n", 1),
    )
    assert rm.Blade.from_bmodes(bmi).sections["cg_offset"][0] == 0.002
    # A c.g. offset whose parallel-axis share m e² (100 kg/m · 0.02² m²)
    # exceeds the inertias about the reference axis (0.001 + 0.001 kg·m) is
    # not a section: refused by name, with the file.
    bmi = deck_copy(
        tmp_path,
        edit_sec=lambda s: s.replace("0.0       0.0      0.0\n", "0.02      0.0      0.0\n", 1),
    )
    with pytest.raises(rm.InputError, match=r"i_yy\[0\] \+ i_zz\[0\]") as e:
        rm.Blade.from_bmodes(bmi)
    assert "sec_props" in str(e.value)
    # Tip-mass geometry without a tip mass is refused, at its line.
    bmi = deck_copy(
        tmp_path, edit_bmi=lambda s: s.replace("0.        cm_axial", "0.3       cm_axial")
    )
    e = raises(bmi)
    assert (e.field, e.value, e.line) == ("cm_axial", "0.3", 21)


def test_tower_decks_and_other_roots_are_refused():
    tower = SAMPLES / "02_tower_topmass" / "tower_topmass.bmi"
    e = raises(tower)
    assert (e.field, e.value) == ("beam_type", "2")
    assert e.file == str(tower)


def test_elastodyn_bad_input(tmp_path):
    src = ED_IEA34.read_text().splitlines()
    rows = [i for i, x in enumerate(src) if x.split() and x.split()[0][:1].isdigit()]
    first = next(i for i in rows if len(src[i].split()) == 6)
    bad = list(src)
    bad[first + 1] = bad[first + 1].replace(bad[first + 1].split()[3], "-1.0", 1)
    p = tmp_path / "b.dat"
    p.write_text("\n".join(bad))
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(
            p,
            gj=1e9,
            i_yy=1.0,
            i_zz=1.0,
            radius=65.0,
            attachment=2.0,
            ignore=("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)"),
        )
    assert (e.value.field, e.value.line, e.value.file) == ("BMassDen", first + 2, str(p))
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(ED_IEA34, gj=1e9, i_yy=1.0, i_zz=1.0, radius=65.0, attachment=2.0)
    assert e.value.field == "BldFlDmp(1)"
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(ED_IEA34, gj=1e9, i_yy=1.0, i_zz=1.0)
    assert e.value.field == "radius"
