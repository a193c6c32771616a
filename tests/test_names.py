"""One name per concept: the builder spells the retention as the TOML does,
and the earlier spellings keep working (the API is a contract)."""

import numpy as np

import rotormodes as rm

CANTILEVER_TOML = """
[blade]
radius = 6.096
attachment = 0.3048

[blade.frequencies]
mass = 11.36
i_yy = 0.6671e-2
i_zz = 0.1401
lag_rad_s = 37.1
flap_rad_s = 8.1
torsion_rad_s = 180.2

[[retention]]
type = "clamp"
"""


def test_clamp_is_the_tomls_clamp_and_clamped_is_kept():
    from_file = rm.Rotor.from_toml(CANTILEVER_TOML)
    blade = from_file.blade
    a = rm.Rotor(blade, rm.Retention.clamp()).modes(rpm=286)
    b = rm.Rotor(blade, rm.Retention.clamped()).modes(rpm=286)
    c = from_file.modes(rpm=286)
    assert len(rm.Retention.clamp()) == len(rm.Retention.clamped()) == 1
    np.testing.assert_array_equal(a.frequency, b.frequency)
    np.testing.assert_array_equal(a.frequency, c.frequency)


def test_every_error_class_has_the_structured_attributes():
    # InputError, InputTypeError and SolverError all carry field, value and
    # line (None where an error has none), so a caller reads them the same way.
    for cls in (rm.InputError, rm.InputTypeError, rm.SolverError):
        for attr in ("field", "value", "line"):
            assert getattr(cls, attr) is None, (cls, attr)


def test_errors_pickle_and_name_their_importable_module():
    # Named rotormodes._core.X: a Dask worker's error pickles back to the
    # client, and a warning from a pytest-xdist worker is found by its module.
    import importlib
    import pickle

    for cls in (rm.InputError, rm.InputTypeError, rm.SolverError, rm.PlausibilityWarning):
        assert getattr(importlib.import_module(cls.__module__), cls.__name__) is cls
    try:
        rm.Rotor.from_toml("[blade]\nradius = -1.0\n")
    except rm.InputError as e:
        back = pickle.loads(pickle.dumps(e))
        assert type(back) is rm.InputError and str(back) == str(e)
    else:
        raise AssertionError("a negative radius was accepted")
