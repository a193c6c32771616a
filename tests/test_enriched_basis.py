"""The enriched basis from Python (docs/theory.md §2, "The enriched basis"):
keyword arguments on every Blade constructor, input files, the accuracy
estimate and `rotormodes modes --check`."""

import json
import pickle
import subprocess
import sys

import numpy as np
import pytest

import rotormodes as rm

CASE_I = dict(  # paper Table 2, Case I
    radius=6.096,
    attachment=1.6383,
    mass=14.34,
    i_yy=0.8421e-2,
    i_zz=0.1768,
    lag_rad_s=33.1,
    flap_rad_s=7.2,
    torsion_rad_s=160.4,
)


def frequencies(blade, case="I", rpm=286.0):
    return rm.Rotor(blade, rm.paper.case(case).retention).modes(rpm=rpm).frequency[:6]


def test_every_constructor_takes_the_basis():
    f = rm.Blade.from_frequencies(**CASE_I, modes=(5, 6, 2), basis="enriched")
    ei = f.sections["ei_flap"][0]
    u = rm.Blade.uniform(
        radius=6.096,
        attachment=1.6383,
        mass=14.34,
        i_yy=0.8421e-2,
        i_zz=0.1768,
        ei_flap=ei,
        ei_lag=f.sections["ei_lag"][0],
        gj=f.sections["gj"][0],
        modes=(5, 6, 2),
        basis="enriched",
        reference_rpm=350,
    )
    t = rm.Blade(
        **{k: v for k, v in f.sections.items()},
        radius=6.096,
        attachment=1.6383,
        modes=(5, 6, 2),
        reference_rpm=350.0,
    )
    for b in (f, u, t):
        assert (b.basis, b.reference_rpm, b.n_dof) == ("enriched", 350.0, 18)
    np.testing.assert_allclose(frequencies(u), frequencies(f), rtol=1e-10)
    np.testing.assert_allclose(frequencies(t), frequencies(f), rtol=1e-10)
    assert rm.Blade.from_frequencies(**CASE_I).basis == "cantilever"


def test_enriched_is_closer_to_the_converged_answer():
    # Paper Case I at 286 rpm, against a (30, 30, 20) cantilever basis: the
    # enriched (5, 6, 2) at least 10x closer than the cantilever (5, 6, 2).
    ref = rm.paper.case("I", modes=(30, 30, 20)).modes(rpm=286).frequency[:6]
    cant = rm.Blade.from_frequencies(**CASE_I, modes=(5, 6, 2))
    err_c = np.max(np.abs(frequencies(cant) / ref - 1))
    err_e = np.max(np.abs(frequencies(cant.with_basis("enriched")) / ref - 1))
    assert err_e < 1e-4 and err_e < err_c / 10, (err_e, err_c)


def test_basis_travels_through_toml_and_pickle(tmp_path):
    blade = rm.Blade.from_frequencies(
        **CASE_I, modes=(4, 5, 2), basis="enriched", reference_rpm=300
    )
    rotor = rm.Rotor(blade, rm.paper.case("III").retention)
    text = rotor.to_toml()
    assert 'basis = "enriched"' in text and "reference_rpm = 300.0" in text
    back = rm.Rotor.from_toml(text)
    assert (back.blade.basis, back.blade.reference_rpm) == ("enriched", 300.0)
    np.testing.assert_array_equal(back.modes(rpm=200).eigenvalues, rotor.modes(rpm=200).eigenvalues)
    b = pickle.loads(pickle.dumps(blade))
    assert (b.basis, b.reference_rpm) == ("enriched", 300.0)
    assert rotor.with_modes((5, 6, 2)).blade.basis == "enriched"


@pytest.mark.parametrize(
    "kwargs, error, text",
    [
        (dict(basis="galerkin"), rm.InputError, "basis"),
        (dict(basis=3), rm.InputTypeError, "basis"),
        (dict(basis="enriched", reference_rpm=0.0), rm.InputError, "reference_rpm"),
        (dict(basis="enriched", reference_rpm=float("nan")), rm.InputError, "reference_rpm"),
        (dict(reference_rpm="fast"), rm.InputTypeError, "reference_rpm"),
        (dict(basis="cantilever", reference_rpm=300.0), rm.InputError, "reference_rpm"),
    ],
)
def test_bad_basis_arguments(kwargs, error, text):
    with pytest.raises(error, match=text):
        rm.Blade.from_frequencies(**CASE_I, **kwargs)


def test_bad_basis_in_an_input_file():
    text = (
        rm.paper.case("II")
        .to_toml()
        .replace('basis = "cantilever"', 'basis = "enriched"\nreference_rpm = -3.0')
    )
    with pytest.raises(rm.InputError, match=r"blade\.reference_rpm` \(line \d+\)"):
        rm.Rotor.from_toml(text)


def test_accuracy_estimate_against_the_converged_basis():
    # The estimate (twice the shapes plus two) is within a factor 2 of the
    # error against (30, 30, 20) cantilever modes, Case III at 200 rpm.
    rotor = rm.paper.case("III", modes=(4, 4, 2))
    ref = rm.paper.case("III", modes=(30, 30, 20)).modes(rpm=200)
    acc = rotor.blade.accuracy(200, retention=rotor.retention)
    assert acc["richer"] == (10, 10, 6) and len(acc["frequency"]) == 6
    true = np.max(np.abs(acc["frequency"] / ref.frequency[:6] - 1))
    assert true / 2 < acc["worst_frequency_error"] < 2 * true
    dz = np.max(np.abs(acc["damping_ratio"] - ref.damping_ratio[:6]))
    assert acc["worst_damping_error"] < 2 * dz + 1e-9
    with pytest.raises(rm.InputTypeError, match="retention"):
        rotor.blade.accuracy(200, retention="clamped")
    with pytest.raises(rm.InputError, match="n_modes"):
        rotor.blade.accuracy(200, n_modes=0)


def test_cli_check_prints_the_estimate():
    def run(*args):
        p = subprocess.run(
            [sys.executable, "-m", "rotormodes.cli", "modes", "--case", "I", "--rpm", "286", *args],
            capture_output=True,
            text=True,
            timeout=300,
        )
        assert p.returncode == 0, p.stderr
        return p.stdout

    out = run("--check", "--n-modes", "6")
    assert "estimated error of the lowest 6 modes against (10, 10, 6)" in out
    data = json.loads(run("--check", "--json"))
    assert data["basis"] == "cantilever" and len(data["frequency_error_estimate"]) == 6
    assert "frequency_error_estimate" not in json.loads(run("--json"))


def test_enriched_shapes_at_the_operating_point_and_the_warning():
    # docs/theory.md §2, "The enriched basis at the operating point": Case I
    # at 300 rpm, 10 deg collective, 4 deg coning, enriched (4, 7, 2): built
    # at zero pitch about 2e-3 off the converged cantilever (30, 30, 20),
    # built at the operating point (the rotor's or the explicit reference)
    # within 1e-5; Blade.accuracy and --check warn far from the point.
    op = {"rpm": 300.0, "collective_deg": 10.0, "coning_deg": 4.0}
    case = rm.paper.case("I", modes=(4, 7, 2))
    blade = case.blade.with_basis("enriched")
    assert (blade.reference_collective_deg, blade.reference_coning_deg) == (0.0, 0.0)
    explicit = blade.with_basis("enriched", reference_collective_deg=10.0, reference_coning_deg=4.0)
    assert (explicit.reference_collective_deg, explicit.reference_coning_deg) == (10.0, 4.0)
    follows = rm.Rotor(blade, case.retention).with_operating(**op)
    assert follows.blade.reference_collective_deg == 10.0
    ref = rm.paper.case("I", modes=(30, 30, 20)).modes(**op).frequency[:6]

    def err(b):
        f = rm.Rotor(b, case.retention).modes(**op).frequency[:6]
        return np.max(np.abs(f / ref - 1.0))

    assert err(blade) > 3e-4
    assert err(explicit) < 1e-5 and err(follows.blade) < 1e-5
    far = blade.accuracy(300.0, retention=case.retention, collective_deg=10.0, coning_deg=4.0)
    assert len(far["warnings"]) == 1 and "collective 10° (shapes at 0°)" in far["warnings"][0]
    near = explicit.accuracy(300.0, retention=case.retention, collective_deg=10.0, coning_deg=4.0)
    assert near["warnings"] == []
    with pytest.raises(rm.InputError, match="reference_coning_deg"):
        blade.with_basis("enriched", reference_coning_deg=95.0)
    with pytest.raises(rm.InputError, match="reference_collective_deg"):
        blade.with_basis("cantilever", reference_collective_deg=5.0)


def test_cli_check_warns_far_from_the_reference_point(tmp_path):
    case = rm.paper.case("I", modes=(4, 7, 2))
    rotor = rm.Rotor(
        case.blade.with_basis("enriched", reference_collective_deg=0.0, reference_coning_deg=0.0),
        case.retention,
    )
    path = tmp_path / "rotor.toml"
    path.write_text(rotor.to_toml())
    assert "reference_collective_deg = 0.0" in path.read_text()
    args = [sys.executable, "-m", "rotormodes.cli", "modes", str(path), "--rpm", "300"]
    p = subprocess.run(
        [*args, "--collective-deg", "10", "--check"], capture_output=True, text=True, timeout=300
    )
    assert p.returncode == 0, p.stderr
    assert "warning: the solve is far from the enriched basis's reference point" in p.stderr
    p = subprocess.run([*args, "--check"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and "far from" not in p.stderr, p.stderr
