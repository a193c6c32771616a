"""The Python API contract (names, types, units, errors)."""

import doctest
import math

import numpy as np
import pytest

import rotormodes as rm


def test_docstring_examples_run():
    for mod in (rm, rm.paper):
        result = doctest.testmod(mod, optionflags=doctest.ELLIPSIS)
        assert result.failed == 0


def test_native_docstring_examples_run():
    # doctest.testmod skips the native module's classes (their methods are
    # not Python functions): their examples are run here.
    parser = doctest.DocTestParser()
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    ran = []
    for cls in (rm.Blade, rm.Retention, rm.Rotor, rm.Modes):
        for name in [None, *dir(cls)]:
            doc = cls.__doc__ if name is None else getattr(getattr(cls, name), "__doc__", None)
            if doc and ">>>" in doc:
                label = cls.__name__ if name is None else f"{cls.__name__}.{name}"
                runner.run(parser.get_doctest(doc, {}, label, None, 0))
                ran.append(label)
    assert "Retention.add" in ran
    assert runner.failures == 0, ran


def test_modes_contract_and_units(bir):
    # Bir's blade at Ω = 6 rad/s; first flap 7.3604 rad/s (Wright et al. 1982).
    rotor = rm.Rotor(rm.Blade.uniform(**bir, modes=(8, 8, 2)))
    m = rotor.modes(rpm=6.0 * 30.0 / math.pi)
    assert isinstance(m.frequency, np.ndarray) and m.frequency.dtype == np.float64
    assert m.kind[0] == "flap 1"
    assert m.frequency[0] == pytest.approx(7.3604, rel=1e-4)
    np.testing.assert_allclose(m.frequency_hz, m.frequency / (2 * math.pi))
    np.testing.assert_allclose(m.per_rev, m.frequency / 6.0)
    np.testing.assert_allclose(m.damped_frequency, m.eigenvalues.imag)
    np.testing.assert_allclose(m.damping_ratio, -m.eigenvalues.real / np.abs(m.eigenvalues))
    assert np.all(np.diff(m.frequency) >= 0)
    assert m.real_roots.size == 0
    assert "flap 1" in m.table()
    v, w, phi = m.shape(np.linspace(0, 31.623, 5))
    assert v.shape == w.shape == phi.shape == (len(m), 5)
    # normalized: largest tip component is exactly 1 + 0i
    tips = np.stack([v[:, -1], w[:, -1], phi[:, -1]], axis=1)
    big = tips[np.arange(len(m)), np.argmax(np.abs(tips), axis=1)]
    np.testing.assert_allclose(big, 1.0, atol=1e-12)
    # clamped root: zero at s = 0
    assert np.max(np.abs(w[:, 0])) < 1e-12


def test_per_rev_is_none_at_rest(bir):
    assert rm.Rotor(rm.Blade.uniform(**bir)).modes(rpm=0.0).per_rev is None


def test_cantilever_frequencies_and_from_frequencies():
    # Table 2 style: first frequencies in, the same frequencies out.
    b = rm.Blade.from_frequencies(
        radius=6.096,
        attachment=1.6383,
        mass=14.34,
        i_yy=0.8421e-2,
        i_zz=0.1768,
        lag_rad_s=33.1,
        flap_rad_s=7.2,
        torsion_rad_s=160.4,
    )
    f = b.cantilever_frequencies()
    assert f["lag"][0] == pytest.approx(33.1, rel=1e-12)
    assert f["flap"][0] == pytest.approx(7.2, rel=1e-12)
    assert f["torsion"][0] == pytest.approx(160.4, rel=1e-12)
    # Table 2 second lag 207.2 rad/s, to its rounding.
    assert f["lag"][1] == pytest.approx(207.2, rel=2e-3)
    assert b.n_dof == 15 and b.modes == (4, 4, 2)


def test_tabulated_blade_with_point_mass():
    span = np.linspace(0, 5.0, 6)
    b = rm.Blade(
        radius=6.0,
        attachment=1.0,
        span=span,
        mass=np.full(6, 10.0),
        i_yy=[0.01] * 6,
        i_zz=[0.1] * 6,
        ei_flap=np.full(6, 2e5),
        ei_lag=np.full(6, 2e6),
        gj=np.full(6, 5e4),
        twist_deg=np.linspace(8, 0, 6),
        point_masses=[(5.0, 2.0)],
    )
    assert b.total_mass == pytest.approx(52.0)
    assert len(rm.Rotor(b).modes(rpm=300).frequency) == 10  # N = 15 less 5 clamped root DOFs


@pytest.mark.parametrize(
    "change, field",
    [
        (dict(mass=-1.0), "mass"),
        (dict(ei_flap=0.0), "ei_flap"),
        (dict(gj=float("nan")), "gj"),
        (dict(radius=float("inf")), "radius"),
        (dict(attachment=40.0), "attachment"),
        (dict(modes=(0, 4, 2)), "modes.lag"),
    ],
)
def test_bad_values_raise_input_error_naming_the_field(bir, change, field):
    with pytest.raises(rm.InputError, match=field) as info:
        rm.Blade.uniform(**{**bir, **change})
    assert isinstance(info.value, ValueError)


def test_bad_types_raise_input_type_error(bir):
    with pytest.raises(rm.InputTypeError, match="mass") as info:
        rm.Blade.uniform(**{**bir, "mass": "heavy"})
    assert isinstance(info.value, TypeError)
    with pytest.raises(rm.InputTypeError, match="blade"):
        rm.Rotor("not a blade")


def test_tabulated_errors():
    good = dict(
        radius=6.0,
        attachment=1.0,
        span=[0, 2.0, 5.0],
        mass=[10.0] * 3,
        i_yy=[0.01] * 3,
        i_zz=[0.1] * 3,
        ei_flap=[2e5] * 3,
        ei_lag=[2e6] * 3,
        gj=[5e4] * 3,
    )
    rm.Blade(**good)
    with pytest.raises(rm.InputError, match=r"span\[2\].*increasing"):
        rm.Blade(**{**good, "span": [0, 3.0, 2.0]})
    with pytest.raises(rm.InputError, match="gj"):
        rm.Blade(**{**good, "gj": [5e4] * 2})
    with pytest.raises(rm.InputError, match="radius - attachment"):
        rm.Blade(**{**good, "span": [0, 2.0, 4.0]})


def test_negative_rpm_is_an_error(bir):
    rotor = rm.Rotor(rm.Blade.uniform(**bir))
    with pytest.raises(rm.InputError, match="rpm"):
        rotor.modes(rpm=-10.0)
    with pytest.raises(rm.InputError, match="method"):
        rotor.modes(rpm=10.0, method="magic")
