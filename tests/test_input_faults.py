"""Count and text fields, multipliers, units and counts of the API: each bad
value is a typed error naming the field, the value as given and, from a
file, the file and its line (never a MemoryError, a numpy error, a silent
truncation, a traceback or an error that blames another field)."""

import re

import pytest

import rotormodes as rm
from rotormodes import cli

pytest.importorskip("pybmodes", reason="pybmodes (its sample decks) is not installed")

from test_formats import ED_IEA34, deck_copy  # noqa: E402

ED_KW = dict(
    gj=1e9,
    i_yy=1.0,
    i_zz=1.0,
    radius=65.0,
    attachment=2.0,
    ignore=("BldFlDmp(1)", "BldFlDmp(2)", "BldEdDmp(1)"),
)


def _bmodes_error(path):
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_bmodes(path, ignore=("axial_stff",))
    return e.value


def _elastodyn_error(path):
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_elastodyn(path, **ED_KW)
    return e.value


# ---- Station counts --------------------------------------------------------
@pytest.mark.parametrize(
    "count, says",
    [
        ("1e12", "the table ends after 2 stations"),
        ("-1", "at least two stations"),
        ("5.5", "expected an integer"),
        ("0", "at least two stations"),
    ],
)
def test_n_secs_count(tmp_path, count, says):
    bmi = deck_copy(
        tmp_path, edit_sec=lambda s: s.replace("\n2         n_secs", f"\n{count} n_secs")
    )
    e = _bmodes_error(bmi)
    assert (e.field, e.value) == ("n_secs", count)
    assert e.file.endswith("uniform_blade_sec_props.dat") and says in str(e)
    # The count's own line (2) is named; a count beyond the table is
    # reported where the table ends (line 7), saying where the count is.
    assert e.line == (7 if count == "1e12" else 2)
    assert count in str(e) and "line 2" in str(e)


def _nblinpst(tmp_path, count):
    text = ED_IEA34.read_text().replace("\n30                     NBlInpSt", f"\n{count} NBlInpSt")
    assert text != ED_IEA34.read_text()
    p = tmp_path / "b.dat"
    p.write_text(text)
    line = 1 + text[: text.index(" NBlInpSt")].count("\n")
    return p, line


@pytest.mark.parametrize(
    "count, says",
    [
        ("1e12", "the table ends after 30 stations"),
        ("-1", "at least two stations"),
        ("5.5", "expected an integer"),
        ("0", "at least two stations"),
    ],
)
def test_nblinpst_count(tmp_path, count, says):
    p, line = _nblinpst(tmp_path, count)
    e = _elastodyn_error(p)
    assert (e.field, e.value, e.file) == ("NBlInpSt", count, str(p))
    assert says in str(e) and f"line {line}" in str(e)
    if count != "1e12":
        assert e.line == line


def test_nblinpst_below_the_table_reads_that_many_stations(tmp_path):
    # A count below the table's length is a shorter table (as ElastoDyn reads it).
    p, _ = _nblinpst(tmp_path, "29")
    text = p.read_text().splitlines()
    head = next(i for i, x in enumerate(text) if x.split()[:1] == ["BlFract"])
    text[head + 2 + 28] = text[head + 2 + 28].replace(text[head + 2 + 28].split()[0], "1.0", 1)
    p.write_text("\n".join(text[: head + 2 + 29]))
    blade = rm.Blade.from_elastodyn(p, **ED_KW)
    assert len(blade.sections["span"]) == 29


# ---- Text files ------------------------------------------------------------
def test_non_utf8_toml_is_an_input_error_naming_the_file_and_line(tmp_path, capsys):
    text = rm.io.example_text("I").replace("# ", "# caf\u00e9 ", 1)
    p = tmp_path / "latin1.toml"
    p.write_bytes(text.encode("latin-1"))
    line = 1 + text[: text.index("caf")].count("\n")
    with pytest.raises(rm.InputError) as e:
        rm.load(p)
    assert (e.value.file, e.value.line, e.value.value) == (str(p), line, "0xe9")
    assert str(p) in str(e.value) and "not UTF-8" in str(e.value)
    # The command line: exit 2 and one line.
    assert cli.main(["modes", str(p), "--rpm", "286"]) == 2
    err = capsys.readouterr().err
    assert len(err.splitlines()) == 1 and err.startswith("rotormodes: error: ")
    assert str(p) in err and f"line {line}" in err


def test_hub_file_not_utf8_is_an_input_error(tmp_path):
    p = tmp_path / "hub.toml"
    p.write_bytes("[hub]\n# r\u00e9glage\nm_x = 2000.0\n".encode("latin-1"))
    with pytest.raises(rm.InputError, match=re.escape(f"{p}: line 2: byte 0xe9")):
        rm.ground_resonance.load_hub(p)


def test_load_of_a_missing_file_is_an_input_error(tmp_path):
    p = tmp_path / "none.toml"
    with pytest.raises(rm.InputError) as e:
        rm.load(p)
    assert (e.value.file, e.value.field) == (str(p), "path")
    assert "cannot read the file" in str(e.value) and str(p) in str(e.value)


# ---- Multipliers and units -----------------------------------------------------
@pytest.mark.parametrize("field, value", [("sec_mass_mult", "-1"), ("flp_stff_mult", "0")])
def test_multiplier_is_reported_on_the_main_file_with_its_line(tmp_path, field, value):
    bmi = deck_copy(
        tmp_path, edit_bmi=lambda s: s.replace(f"1.0       {field}", f"{value} {field}")
    )
    text = bmi.read_text()
    line = 1 + text[: text.index(f" {field}")].count("\n")
    e = _bmodes_error(bmi)
    assert (e.file, e.line, e.field, e.value) == (str(bmi), line, field, value)
    assert f"`{field}` = {value}" in str(e)


def test_elastodyn_multiplier_is_reported_with_its_line(tmp_path):
    text = ED_IEA34.read_text().replace("\n1.0                    AdjBlMs", "\n-2.0 AdjBlMs")
    p = tmp_path / "b.dat"
    p.write_text(text)
    e = _elastodyn_error(p)
    assert (e.field, e.value) == ("AdjBlMs", "-2.0")
    assert e.line == 1 + text[: text.index(" AdjBlMs")].count("\n")


def test_section_value_is_reported_at_its_station_line(tmp_path):
    # A value the blade refuses (zero torsion stiffness at the tip) is named
    # at its line in the section file.
    bmi = deck_copy(
        tmp_path, edit_sec=lambda s: s.replace("1.0e5      1.0e10", "0.0        1.0e10")
    )
    with pytest.raises(rm.InputError) as e:
        rm.Blade.from_bmodes(bmi, ignore=("axial_stff",))
    assert e.value.file.endswith("uniform_blade_sec_props.dat") and e.value.line == 6


@pytest.mark.parametrize(
    "units, field",
    [
        ("(-) (-) (deg) (lbm/ft) (lbf-ft^2) (lbf-ft^2)", "BMassDen"),
        ("(-) (-) (rad) (kg/m) (Nm^2) (Nm^2)", "StrcTwst"),
        ("(-) (-) (deg) (kg/m) (Nmm^2) (Nm^2)", "FlpStff"),
        ("(lbm/ft) (lbf-ft^2)", "units"),
    ],
)
def test_elastodyn_units_other_than_si_are_refused(tmp_path, units, field):
    src = ED_IEA34.read_text().splitlines()
    head = next(i for i, x in enumerate(src) if x.split()[:1] == ["BlFract"])
    src[head + 1] = units
    p = tmp_path / "b.dat"
    p.write_text("\n".join(src))
    e = _elastodyn_error(p)
    assert (e.field, e.line) == (field, head + 2)
    assert "SI units" in str(e) and (e.value in units)


def test_elastodyn_si_spellings_are_accepted(tmp_path):
    src = ED_IEA34.read_text().splitlines()
    head = next(i for i, x in enumerate(src) if x.split()[:1] == ["BlFract"])
    src[head + 1] = "(-) () (degrees) (kg/m) (N-m^2) (Nm2)"
    p = tmp_path / "b.dat"
    p.write_text("\n".join(src))
    assert len(rm.Blade.from_elastodyn(p, **ED_KW).sections["span"]) == 30


# ---- Counts and speeds of the API ---------------------------------------------
@pytest.mark.parametrize("n", [-1, 0, 10**30])
def test_campbell_n_modes(n):
    rotor = rm.paper.case("I")
    with pytest.raises(rm.InputError) as e:
        rotor.campbell([0.0, 286.0], n_modes=n)
    assert "`n_modes`" in str(e.value)
    assert e.value.field == "n_modes"
    if n in (-1, 0):
        assert f": {n} (" in str(e.value)
    for call in (
        lambda: rotor.batch(286.0, n_modes=n),
        lambda: rotor.sweep("k_c", [1e6], rpm=286.0, n_modes=n),
        lambda: rotor.convergence([(4, 4, 2)], 286.0, n_modes=n),
    ):
        with pytest.raises(rm.InputError, match="`n_modes`"):
            call()
    with pytest.raises(rm.InputTypeError, match="n_modes") as e:
        rotor.campbell([0.0, 286.0], n_modes=2.5)
    assert e.value.field == "n_modes" and e.value.value == "2.5"


def test_sweep_over_no_values_names_the_values():
    rotor = rm.paper.case("I")
    with pytest.raises(rm.InputError, match=r"`values`.*`delta3_deg`") as e:
        rotor.sweep("delta3_deg", [], rpm=286.0)
    assert e.value.field == "values" and "rpm" not in str(e.value)
    with pytest.raises(rm.InputError, match=r"`values2`.*`k_c`"):
        rotor.sweep("delta3_deg", [0.0], rpm=286.0, parameter2="k_c", values2=[])
    with pytest.raises(rm.InputError, match=r"`rpm`"):
        rotor.campbell([])


@pytest.mark.parametrize("rpm", [1e154, 1.1e7, -1.0])
def test_absurd_rpm_names_rpm(rpm):
    rotor = rm.paper.case("II")
    with pytest.raises(rm.InputError) as e:
        rotor.modes(rpm=rpm)
    assert e.value.field == "rpm" and float(e.value.value) == rpm
    with pytest.raises(rm.InputError, match=r"`rpm\[1\]`"):
        rotor.campbell([0.0, rpm])
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.batch([286.0, rpm])
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.sweep("rpm", [286.0, rpm])
