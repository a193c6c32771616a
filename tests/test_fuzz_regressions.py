"""Every input the fuzzer (fuzz/fuzz_inputs.py) ever crashed on, replayed:
each must now end in one of our own errors or a valid result."""

import pathlib

import pytest

pytest.importorskip("atheris", reason="atheris (the fuzzer) is not installed")

import fuzz_inputs  # noqa: E402

CASES = sorted((pathlib.Path(__file__).parents[1] / "fuzz" / "regressions").glob("*"))


@pytest.mark.parametrize("path", CASES, ids=[p.name for p in CASES])
def test_regression(path):
    fuzz_inputs.one_input(path.read_bytes())


def test_seed_inputs_run():
    # Always at least these: a valid case file, a garbage file, a float mix.
    fuzz_inputs.one_input(
        b"\x00"
        + (
            pathlib.Path(__file__).parents[1]
            / "python"
            / "rotormodes"
            / "examples"
            / "case_II.toml"
        ).read_bytes()
    )
    fuzz_inputs.one_input(b"\x00[blade]\nradius = nan\n")
    fuzz_inputs.one_input(bytes(range(256)))
