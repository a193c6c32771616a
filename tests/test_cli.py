"""The command line and input files."""

import json
import pathlib
import subprocess
import sys

import numpy as np
import pytest

import rotormodes as rm
from rotormodes import io, report

CASES = list(io.EXAMPLES)


def run(*args, check=True):
    p = subprocess.run(
        [sys.executable, "-m", "rotormodes.cli", *args], capture_output=True, text=True, timeout=300
    )
    if check:
        assert p.returncode == 0, p.stderr
    return p


@pytest.mark.parametrize("name", CASES)
def test_example_files_are_the_paper_cases(name):
    a = io.load(io.example_path(name)).modes(rpm=286)
    b = rm.paper.case(name).modes(rpm=286)
    np.testing.assert_allclose(a.eigenvalues, b.eigenvalues, rtol=1e-12)


@pytest.mark.parametrize("name", CASES)
def test_toml_round_trip(name, tmp_path):
    rotor = rm.paper.case(name, modes=(5, 5, 3), delta3_deg=-20.0)
    path = tmp_path / "r.toml"
    rm.save(rotor, path)
    back = rm.load(path)
    assert back.to_toml() == rotor.to_toml()
    np.testing.assert_array_equal(back.modes(rpm=300).eigenvalues, rotor.modes(rpm=300).eigenvalues)


@pytest.mark.parametrize("name", CASES)
def test_every_command_on_every_example(name, tmp_path):
    f = str(io.example_path(name))
    out = run("modes", f).stdout
    assert "lag 1" in out and "rad/s" in out
    data = json.loads(run("modes", f, "--json", "--rpm", "300").stdout)
    assert data["rpm"] == 300 and len(data["frequency_rad_s"]) == len(data["kind"])
    csv, png = tmp_path / "c.csv", tmp_path / "c.png"
    run("campbell", f, "--rpm", "0:400:9", "--n-modes", "4", "--csv", str(csv), "--plot", str(png))
    assert csv.read_text().count("\n") == 10 and png.stat().st_size > 10_000
    data = json.loads(run("campbell", f, "--rpm", "100,200", "--json").stdout)
    assert np.array(data["frequency_rad_s"]).shape == (2, 8)
    param = "delta3_deg"
    data = json.loads(
        run("sweep", f, "--param", param, "--values", "0:40:5", "--n-modes", "3", "--json").stdout
    )
    assert len(data["values"]) == 5
    d = json.loads(run("divergence", f, "--json").stdout)
    assert set(d) == {"divergence_rpm", "rigid_eq15_rpm", "neutral_directions", "searched_to_rpm"}
    assert "divergence" in run("divergence", f).stdout


def test_case_option_and_example_command():
    assert run("modes", "--case", "II").stdout.startswith("rotor speed 29.95")
    text = run("example", "III").stdout
    assert rm.Rotor.from_toml(text).retention.part_names[0] == "flexstrap"


def test_malformed_files_give_one_message_and_exit_2(tmp_path):
    good = io.example_text("II")

    def line(key):
        return 1 + next(i for i, t in enumerate(good.splitlines()) if t.startswith(key))

    cases = {
        "neg.toml": (
            good.replace("mass = 11.36", "mass = -11.36"),
            ["blade.mass", f"line {line('mass = 11.36')}"],
        ),
        "type.toml": (
            good.replace("k_c = 0.1749e7", 'k_c = "stiff"'),
            [f"line {line('k_c =')}", "k_c"],
        ),
        "key.toml": (good.replace("[operating]", "[operating]\nrpmm = 3"), ["rpmm"]),
        "syntax.toml": (good.replace("radius = 6.096", "radius = = 6"), [f"line {line('radius')}"]),
    }
    for fname, (text, needles) in cases.items():
        path = tmp_path / fname
        path.write_text(text)
        p = run("modes", str(path), check=False)
        assert p.returncode == 2, p.stderr
        assert "Traceback" not in p.stderr and p.stderr.count("\n") >= 1
        for n in needles:
            assert n in p.stderr, (fname, p.stderr)
    p = run("modes", str(tmp_path / "missing.toml"), check=False)
    assert p.returncode == 2 and "missing.toml" in p.stderr
    p = run("sweep", "--case", "I", "--param", "k_nope", "--values", "1,2", check=False)
    assert p.returncode == 2 and "k_nope" in p.stderr
    p = run("modes", check=False)
    assert p.returncode == 2 and "FILE" in p.stderr


def test_help_explains_each_option():
    for cmd in ("paper", "modes", "campbell", "sweep", "divergence", "example"):
        h = run(cmd, "--help").stdout
        assert "usage" in h
    assert "start:stop:count" in run("campbell", "--help").stdout


def test_paper_report_produces_every_promised_file(paper_report):
    out, stdout = paper_report
    assert "report written" in stdout
    for f in report.FIGURES:
        assert (out / f).stat().st_size > 10_000, f
    csvs = sorted(pathlib.Path(out).glob("*.csv"))
    assert len(csvs) >= 14
    html = (out / "index.html").read_text()
    md = (out / "index.md").read_text()
    for needle in ("389.8", "326", "30.46", "23.77", "126.8", "Fig. 10", "Fig. 11"):
        assert needle in md, needle
    for f in report.FIGURES:
        assert f in html
